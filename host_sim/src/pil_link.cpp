// The control task on the emulated Cortex-M4F (nsnt/sim/run/task_endpoint.hpp,
// docs/pil.md): qemu-system-arm runs nsnt_pil_m4f.elf, which reads and
// writes the frames on the semihosting file ":tt", QEMU's own standard input
// and output (-semihosting-config target=native, no character device on
// stdio); those are one end of a socket pair here, so that a write to a QEMU
// that is gone is an error, not a SIGPIPE. QEMU's stderr, where the image's
// console text (SYS_WRITE0) goes too, is a file whose text ends up in the
// message of any failure. The instruction-count plugin of bench/qemu_insn counts the
// instructions between the image's period markers and writes its report at
// exit, read when the endpoint ends QEMU.
#include "nsnt/sim/run/task_endpoint.hpp"

extern "C" {
#include "pil_wire.h"
}

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

namespace nsnt::sim {

namespace {

constexpr const char *kBeginMarker = "nsnt_bench_period_begin";
constexpr const char *kEndMarker = "nsnt_bench_period_end";

std::uint32_t le32(const unsigned char *p) {
    return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
           static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

std::uint16_t le16(const unsigned char *p) {
    return static_cast<std::uint16_t>(p[0] | p[1] << 8);
}

// Returns the addresses of the two period markers in the ELF32 image path
// (the Thumb bit cleared); throws PilError naming what is missing.
void marker_addresses(const std::string &path, std::uint32_t &begin, std::uint32_t &end) {
    std::ifstream in(path, std::ios::binary);
    const std::vector<unsigned char> elf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto bad = [&path](const std::string &why) {
        return PilError(path + ": " + why);
    };
    if (elf.size() < 52 || std::memcmp(elf.data(), "\177ELF", 4) != 0 || elf[4] != 1 || elf[5] != 1) {
        throw bad("not a little-endian 32-bit ELF image");
    }
    const std::uint32_t shoff = le32(&elf[32]);
    const std::uint16_t shentsize = le16(&elf[46]);
    const std::uint16_t shnum = le16(&elf[48]);
    if (shentsize < 40 || static_cast<std::size_t>(shoff) + std::size_t{shnum} * shentsize > elf.size()) {
        throw bad("section headers out of the file");
    }
    const auto section = [&](std::uint32_t i) {
        return &elf[shoff + i * shentsize];
    };
    bool found_begin = false, found_end = false;
    for (std::uint32_t i = 0; i < shnum; ++i) {
        const unsigned char *sh = section(i);
        if (le32(sh + 4) != 2) { // SHT_SYMTAB
            continue;
        }
        const std::uint32_t off = le32(sh + 16), size = le32(sh + 20), link = le32(sh + 24);
        const std::uint32_t entsize = le32(sh + 36);
        if (link >= shnum || entsize < 16 || std::size_t{off} + size > elf.size()) {
            throw bad("bad symbol table");
        }
        const unsigned char *strsh = section(link);
        const std::uint32_t str_off = le32(strsh + 16), str_size = le32(strsh + 20);
        if (std::size_t{str_off} + str_size > elf.size()) {
            throw bad("bad string table");
        }
        for (std::uint32_t s = 0; s + entsize <= size; s += entsize) {
            const unsigned char *sym = &elf[off + s];
            const std::uint32_t name = le32(sym);
            if (name >= str_size) {
                continue;
            }
            const char *text = reinterpret_cast<const char *>(&elf[str_off + name]);
            const std::size_t max_len = str_size - name;
            const std::string symbol(text, strnlen(text, max_len));
            if (symbol == kBeginMarker) {
                begin = le32(sym + 4) & ~1u;
                found_begin = true;
            } else if (symbol == kEndMarker) {
                end = le32(sym + 4) & ~1u;
                found_end = true;
            }
        }
    }
    if (!found_begin || !found_end) {
        throw bad(std::string("no symbol ") + (found_begin ? kEndMarker : kBeginMarker) +
                  " (not the PIL image of ports/arm_mps2?)");
    }
}

std::string read_text(const std::string &path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// Returns text on one line: its lines joined by " | ", control bytes shown as '?'.
std::string printable(const std::string &text) {
    std::string out;
    for (const char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '\n') {
            out += " | ";
        } else {
            out += u >= 32 && u < 127 ? c : '?';
        }
    }
    while (out.size() >= 3 && out.compare(out.size() - 3, 3, " | ") == 0) {
        out.resize(out.size() - 3);
    }
    return out;
}

const char *frame_name(std::uint16_t type) {
    switch (type) {
    case PIL_FRAME_CONFIG:
        return "CONFIG";
    case PIL_FRAME_READY:
        return "READY";
    case PIL_FRAME_INPUTS:
        return "INPUTS";
    case PIL_FRAME_OUTPUTS:
        return "OUTPUTS";
    case PIL_FRAME_ERROR:
        return "ERROR";
    case PIL_FRAME_END:
        return "END";
    default:
        return "unknown";
    }
}

class PilTask final : public TaskEndpoint {
public:
    PilTask(const PilOptions &options, PilStats &stats) : options_(options), stats_(stats) {
        stats_.enabled = true;
        stats_.machine = options.machine;
        stats_.image = options.image;
        std::uint32_t begin = 0, end = 0;
        marker_addresses(options.image, begin, end);
        begin_marker_ = begin;
        char dir_template[] = "/tmp/nsnt-pil-XXXXXX";
        if (mkdtemp(dir_template) == nullptr) {
            throw PilError(std::string("cannot make a temporary directory: ") + std::strerror(errno));
        }
        dir_ = dir_template;
        stderr_path_ = dir_ + "/qemu-stderr.txt";
        report_path_ = dir_ + "/insn-report.txt";
        try {
            start_qemu(begin, end);
        } catch (const PilError &) {
            remove_files();
            throw;
        }
    }

    ~PilTask() override {
        finish();
        remove_files();
    }

    PilTask(const PilTask &) = delete;
    PilTask &operator=(const PilTask &) = delete;

    TaskSetup init(const nsnt_controller_cfg_t &cfg, nsnt_core_t core) override {
        pil_config_t config{};
        config.controller = cfg;
        config.core = core;
        pil_writer_t w = pil_payload_writer(tx_.data(), static_cast<std::uint32_t>(tx_.size()));
        pil_encode_config(&w, &config);
        send(w, PIL_FRAME_CONFIG, 0);
        pil_reader_t r = expect(PIL_FRAME_READY, 0);
        pil_ready_t ready{};
        if (!pil_decode_ready(&r, &ready)) {
            fail("bad READY record from the target");
        }
        if (ready.begin_marker != begin_marker_) {
            fail("the target's period marker is not the image's (another image is running?)");
        }
        TaskSetup setup;
        setup.check = ready.check;
        switch (ready.stage) {
        case PIL_STAGE_DONE:
            break;
        case PIL_STAGE_TRAILERS:
            setup.check.status = NSNT_ERR_N_RANGE;
            setup.stage = "the PIL image (built for at most " + std::to_string(ready.max_trailers) + " trailers)";
            break;
        case PIL_STAGE_INIT:
            setup.stage = "nsnt_control_task_init on the target";
            break;
        case PIL_STAGE_CORE:
            setup.stage = "nsnt_control_task_use_core on the target";
            break;
        }
        max_trailers_ = ready.max_trailers;
        return setup;
    }

    void step(const TaskInputs &in, TaskOutputs &out) override {
        static_assert(NSNT_MAX_TRAILERS <= PIL_WIRE_MAX_TRAILERS, "the wire carries the host's chain");
        pil_inputs_t inputs{};
        inputs.time_us = in.time_us;
        inputs.valid = PIL_VALID_JOINTS | PIL_VALID_POSE | PIL_VALID_WHEELS;
        inputs.n_beta = in.n_beta;
        for (std::uint16_t i = 0; i < in.n_beta; ++i) {
            inputs.beta_rad[i] = in.beta_rad[i];
        }
        inputs.q_N = in.q_N;
        inputs.wheel_right_radps = in.wheel_right_radps;
        inputs.wheel_left_radps = in.wheel_left_radps;
        const auto start = std::chrono::steady_clock::now();
        ++sequence_;
        pil_writer_t w = pil_payload_writer(tx_.data(), static_cast<std::uint32_t>(tx_.size()));
        pil_encode_inputs(&w, &inputs);
        send(w, PIL_FRAME_INPUTS, sequence_);
        pil_reader_t r = expect(PIL_FRAME_OUTPUTS, sequence_);
        pil_outputs_t outputs{};
        if (!pil_decode_outputs(&r, &outputs, max_trailers_)) {
            fail("bad OUTPUTS record from the target (period " + std::to_string(sequence_ - 1) + ")");
        }
        out.status = outputs.status;
        out.command_right_radps = outputs.command_right_radps;
        out.command_left_radps = outputs.command_left_radps;
        out.telemetry = outputs.telemetry;
        const double round_trip_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        ++stats_.periods;
        round_trip_sum_s_ += round_trip_s;
        stats_.round_trip_max_s = std::max(stats_.round_trip_max_s, round_trip_s);
        stats_.round_trip_mean_s = round_trip_sum_s_ / static_cast<double>(stats_.periods);
    }

private:
    void remove_files() {
        std::remove(stderr_path_.c_str());
        std::remove(report_path_.c_str());
        rmdir(dir_.c_str());
    }

    void start_qemu(std::uint32_t begin, std::uint32_t end) {
        std::vector<std::string> args = {options_.qemu,
                                         "-M",
                                         options_.machine,
                                         "-display",
                                         "none",
                                         "-monitor",
                                         "none",
                                         "-serial",
                                         "none",
                                         "-semihosting-config",
                                         "enable=on,target=native",
                                         "-kernel",
                                         options_.image};
        if (!options_.plugin.empty()) {
            char plugin[64];
            std::snprintf(plugin, sizeof plugin, ",begin=%#x,end=%#x,out=", begin, end);
            args.insert(args.end(), {"-d", "plugin", "-plugin", options_.plugin + plugin + report_path_});
        }
        int fds[2];
        if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) {
            throw PilError(std::string("socketpair: ") + std::strerror(errno));
        }
        const int err_fd = open(stderr_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
        if (err_fd < 0) {
            close(fds[0]);
            close(fds[1]);
            throw PilError("cannot create " + stderr_path_ + ": " + std::strerror(errno));
        }
        std::vector<char *> argv;
        for (std::string &a : args) {
            argv.push_back(a.data());
        }
        argv.push_back(nullptr);
        const pid_t pid = fork();
        if (pid < 0) {
            const int e = errno;
            close(fds[0]);
            close(fds[1]);
            close(err_fd);
            throw PilError(std::string("fork: ") + std::strerror(e));
        }
        if (pid == 0) {
            // The child: its stdin and stdout the socket, its stderr the file;
            // killed with nsnt-sim should nsnt-sim die without ending it.
            (void)prctl(PR_SET_PDEATHSIG, SIGKILL);
            if (dup2(fds[1], 0) < 0 || dup2(fds[1], 1) < 0 || dup2(err_fd, 2) < 0) {
                _exit(126);
            }
            execvp(argv[0], argv.data());
            const char *why = std::strerror(errno);
            (void)!write(2, "cannot run ", 11);
            (void)!write(2, argv[0], std::strlen(argv[0]));
            (void)!write(2, ": ", 2);
            (void)!write(2, why, std::strlen(why));
            _exit(127);
        }
        close(fds[1]);
        close(err_fd);
        pid_ = pid;
        fd_ = fds[0];
    }

    // Ends QEMU: END when it still runs, a short wait for its exit, then kill;
    // then reads the plugin's report.
    void finish() {
        if (pid_ > 0) {
            pil_writer_t w = pil_payload_writer(tx_.data(), static_cast<std::uint32_t>(tx_.size()));
            const std::uint32_t n = pil_frame_seal(&w, PIL_FRAME_END, sequence_ + 1);
            (void)!::send(fd_, tx_.data(), n, MSG_NOSIGNAL);
            if (!wait_exit(5.0)) {
                kill_qemu();
            }
        }
        if (fd_ >= 0) {
            close(fd_);
            fd_ = -1;
        }
        read_report();
    }

    // Kills QEMU and reaps it.
    void kill_qemu() {
        if (pid_ > 0) {
            kill(pid_, SIGKILL);
            int status = 0;
            (void)waitpid(pid_, &status, 0);
            how_it_ended_.clear(); // killed here: nothing to report of its own
            pid_ = -1;
        }
    }

    // Returns true when QEMU exited within timeout_s (reaped: pid_ is -1 then).
    bool wait_exit(double timeout_s) {
        if (pid_ <= 0) {
            return true;
        }
        const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
        for (;;) {
            int status = 0;
            const pid_t got = waitpid(pid_, &status, WNOHANG);
            if (got == pid_) {
                how_it_ended_ = WIFEXITED(status) ? "exited with status " + std::to_string(WEXITSTATUS(status))
                                                  : "was killed by signal " + std::to_string(WTERMSIG(status));
                pid_ = -1;
                return true;
            }
            if (got < 0 || std::chrono::steady_clock::now() >= until) {
                return false;
            }
            usleep(2000);
        }
    }

    void read_report() {
        if (options_.plugin.empty()) {
            return;
        }
        std::istringstream report(read_text(report_path_));
        std::string key;
        double value = 0.0;
        long unmatched = -1;
        bool have_mean = false;
        while (report >> key) {
            if (key == "func" || key == "class") {
                std::string rest;
                std::getline(report, rest);
                continue;
            }
            if (!(report >> value)) {
                break;
            }
            if (key == "periods") {
                stats_.counted_periods = static_cast<long>(value);
            } else if (key == "mean") {
                stats_.instructions_mean = value;
                have_mean = true;
            } else if (key == "max") {
                stats_.instructions_max = static_cast<std::uint64_t>(value);
            } else if (key == "min") {
                stats_.instructions_min = static_cast<std::uint64_t>(value);
            } else if (key == "unmatched") {
                unmatched = static_cast<long>(value);
            }
        }
        stats_.instructions_counted = have_mean && unmatched == 0;
    }

    [[noreturn]] void fail(const std::string &what) {
        std::string message = "pil: " + what;
        // QEMU's exit status and own words, when it has ended by itself.
        if (!wait_exit(0.2)) {
            kill_qemu();
        }
        if (!how_it_ended_.empty()) {
            message += "; qemu-system-arm " + how_it_ended_;
        }
        const std::string said = printable(read_text(stderr_path_));
        if (!said.empty()) {
            message += "; its stderr: " + said;
        }
        stats_.error = message;
        throw PilError(message);
    }

    void send(pil_writer_t &w, pil_frame_type_t type, std::uint32_t sequence) {
        const std::uint32_t n = pil_frame_seal(&w, type, sequence);
        if (n == 0) {
            fail(std::string("a ") + frame_name(static_cast<std::uint16_t>(type)) + " frame does not fit");
        }
        std::size_t sent = 0;
        while (sent < n) {
            const ssize_t k = ::send(fd_, tx_.data() + sent, n - sent, MSG_NOSIGNAL);
            if (k < 0 && errno == EINTR) {
                continue;
            }
            if (k <= 0) {
                fail(std::string("cannot send ") + frame_name(static_cast<std::uint16_t>(type)) +
                     " to qemu-system-arm: " + std::strerror(errno));
            }
            sent += static_cast<std::size_t>(k);
        }
    }

    // Returns the name of the frame due, for messages: "OUTPUTS 17".
    static std::string due(pil_frame_type_t type, std::uint32_t sequence) {
        return std::string(frame_name(static_cast<std::uint16_t>(type))) + " " + std::to_string(sequence);
    }

    // Reads n bytes into rx_ at offset within the timeout, while frame (type,
    // sequence) is due. Builds no message unless it fails: a period allocates nothing.
    void read_exact(std::size_t offset, std::size_t n, pil_frame_type_t type, std::uint32_t sequence) {
        std::size_t got = 0;
        while (got < n) {
            pollfd p{fd_, POLLIN, 0};
            const int ready = poll(&p, 1, static_cast<int>(options_.timeout_s * 1000.0));
            if (ready < 0 && errno == EINTR) {
                continue;
            }
            if (ready == 0) {
                char limit[32];
                std::snprintf(limit, sizeof limit, "%g", options_.timeout_s);
                fail(std::string("no answer from the target within ") + limit + " s, waiting for " +
                     due(type, sequence));
            }
            const ssize_t k = recv(fd_, rx_.data() + offset + got, n - got, 0);
            if (k < 0 && errno == EINTR) {
                continue;
            }
            if (k <= 0) {
                fail("the target's output ended while waiting for " + due(type, sequence) +
                     (got > 0 || offset > 0 ? " (frame cut short)" : ""));
            }
            got += static_cast<std::size_t>(k);
        }
    }

    // Reads one frame and checks it is type with sequence; returns its payload.
    pil_reader_t expect(pil_frame_type_t type, std::uint32_t sequence) {
        read_exact(0, PIL_WIRE_HEADER_BYTES, type, sequence);
        std::uint16_t got_type = 0;
        std::uint32_t got_sequence = 0, length = 0;
        if (!pil_frame_header(rx_.data(), &got_type, &got_sequence, &length)) {
            // Not a frame: the image (or whatever runs instead) wrote something else.
            std::string text(reinterpret_cast<const char *>(rx_.data()), PIL_WIRE_HEADER_BYTES);
            pollfd p{fd_, POLLIN, 0};
            char more[256];
            if (poll(&p, 1, 200) > 0) {
                const ssize_t k = recv(fd_, more, sizeof more, 0);
                if (k > 0) {
                    text.append(more, static_cast<std::size_t>(k));
                }
            }
            fail("bad frame header from the target waiting for " + due(type, sequence) + ", it sent: \"" +
                 printable(text) + "\"");
        }
        read_exact(PIL_WIRE_HEADER_BYTES, length + PIL_WIRE_CHECK_BYTES, type, sequence);
        if (!pil_frame_check(rx_.data(), length)) {
            fail("checksum mismatch in a frame from the target waiting for " + due(type, sequence));
        }
        if (got_type == PIL_FRAME_ERROR) {
            fail("the target refused frame " + std::to_string(got_sequence) + ": " +
                 printable(std::string(reinterpret_cast<const char *>(rx_.data() + PIL_WIRE_HEADER_BYTES), length)));
        }
        if (got_type != type || got_sequence != sequence) {
            fail(std::string("the target sent ") + frame_name(got_type) + " " + std::to_string(got_sequence) +
                 " when " + due(type, sequence) + " was due");
        }
        return pil_payload_reader(rx_.data(), length);
    }

    PilOptions options_;
    PilStats &stats_;
    std::string dir_, stderr_path_, report_path_;
    pid_t pid_ = -1;
    int fd_ = -1;
    std::string how_it_ended_; // "exited with status 4", "was killed by signal 9"; "" while it runs
    std::uint32_t begin_marker_ = 0;
    std::uint32_t sequence_ = 0;
    std::uint32_t max_trailers_ = NSNT_MAX_TRAILERS;
    double round_trip_sum_s_ = 0.0;
    std::vector<unsigned char> tx_ = std::vector<unsigned char>(PIL_WIRE_MAX_FRAME);
    std::vector<unsigned char> rx_ = std::vector<unsigned char>(PIL_WIRE_MAX_FRAME);
};

} // namespace

std::unique_ptr<TaskEndpoint> make_pil_task(const PilOptions &options, PilStats &stats) {
    return std::make_unique<PilTask>(options, stats);
}

} // namespace nsnt::sim
