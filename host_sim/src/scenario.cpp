// Scenario helpers: error text, file loading, and the conversion to the
// firmware's float configuration structs.
#include "nsnt/sim/scenario.hpp"

#include "overrides.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <istream>

namespace nsnt::sim {

std::string ScenarioError::str() const {
    std::string text = file;
    if (line > 0) {
        text += ":" + std::to_string(line);
    }
    text += ": ";
    if (!key.empty()) {
        text += key + ": ";
    }
    return text + message;
}

namespace {

// Returns false after setting error to the message about the file at path as a whole.
bool file_error(const std::string &path, const std::string &message, ScenarioError &error) {
    error = ScenarioError{path, 0, "", message};
    return false;
}

// Closes a descriptor when it goes out of scope.
struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
};

} // namespace

bool detail::read_scenario_text(const std::string &path, std::string &text, ScenarioError &error) {
    // Non-blocking, so that a FIFO without a writer is refused below rather than waited on.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        return file_error(path, std::string("cannot read the file: ") + std::strerror(errno), error);
    }
    const FdCloser closer{fd};
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
        return file_error(path, std::string("cannot read the file: ") + std::strerror(errno), error);
    }
    // A directory reads as nothing, a FIFO or a device (/dev/zero) may never end.
    if (S_ISDIR(st.st_mode)) {
        return file_error(path, "cannot read the file: is a directory", error);
    }
    if (!S_ISREG(st.st_mode)) {
        return file_error(path,
                          std::string("cannot read the file: not a regular file (") +
                              (S_ISFIFO(st.st_mode)   ? "a FIFO"
                               : S_ISCHR(st.st_mode)  ? "a character device"
                               : S_ISBLK(st.st_mode)  ? "a block device"
                               : S_ISSOCK(st.st_mode) ? "a socket"
                                                      : "not a file") +
                              ")",
                          error);
    }
    const std::string too_big = "the file is larger than " + std::to_string(kMaxScenarioBytes) +
                                " bytes (kMaxScenarioBytes; a scenario is a few kilobytes)";
    if (st.st_size > static_cast<off_t>(kMaxScenarioBytes)) {
        return file_error(path, too_big, error);
    }
    // Read at most one byte past the limit: a file that grows while it is read is refused too.
    text.clear();
    char buffer[65536];
    for (;;) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n < 0) {
            return file_error(path, std::string("cannot read the file: ") + std::strerror(errno), error);
        }
        if (n == 0) {
            break;
        }
        text.append(buffer, static_cast<std::size_t>(n));
        if (text.size() > kMaxScenarioBytes) {
            return file_error(path, too_big, error);
        }
    }
    return true;
}

bool detail::read_stream_text(std::istream &in, const std::string &file, std::string &text, ScenarioError &error) {
    text.clear();
    char buffer[65536];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
        text.append(buffer, static_cast<std::size_t>(in.gcount()));
        if (text.size() > kMaxScenarioBytes) {
            return file_error(file,
                              "the input is larger than " + std::to_string(kMaxScenarioBytes) +
                                  " bytes (kMaxScenarioBytes; a scenario is a few kilobytes)",
                              error);
        }
    }
    if (in.bad()) {
        return file_error(file, "cannot read the input", error);
    }
    return true;
}

ParseResult load_scenario(const std::string &path, const ParseOptions &options) {
    std::string text;
    ParseResult result;
    if (!detail::read_scenario_text(path, text, result.error)) {
        return result;
    }
    return parse_scenario(text, path, options);
}

nsnt_chain_t to_nsnt_chain(const Chain &chain) {
    nsnt_chain_t c{};
    c.n_trailers = static_cast<uint16_t>(chain.size());
    for (std::size_t i = 0; i < chain.size() && i < NSNT_MAX_TRAILERS; ++i) {
        c.L_m[i] = static_cast<float>(chain[i].L_m);
        c.Lh_m[i] = static_cast<float>(chain[i].Lh_m);
    }
    return c;
}

nsnt_ref_cfg_t to_nsnt_ref(const Reference &reference) {
    nsnt_ref_cfg_t r{};
    r.kind = reference.kind;
    r.direction = reference.direction;
    const LissajousRef &l = reference.lissajous;
    r.lissajous.ax_m = static_cast<float>(l.ax_m);
    r.lissajous.ay_m = static_cast<float>(l.ay_m);
    r.lissajous.wx_radps = static_cast<float>(l.wx_radps);
    r.lissajous.wy_radps = static_cast<float>(l.wy_radps);
    r.lissajous.px_rad = static_cast<float>(l.px_rad);
    r.lissajous.py_rad = static_cast<float>(l.py_rad);
    r.lissajous.cx_m = static_cast<float>(l.cx_m);
    r.lissajous.cy_m = static_cast<float>(l.cy_m);
    r.line.x0_m = static_cast<float>(reference.line.x0_m);
    r.line.y0_m = static_cast<float>(reference.line.y0_m);
    r.line.heading_rad = static_cast<float>(reference.line.heading_rad);
    r.line.speed_mps = static_cast<float>(reference.line.speed_mps);
    return r;
}

nsnt_controller_cfg_t controller_cfg(const Scenario &scenario) {
    nsnt_controller_cfg_t cfg{};
    cfg.model = to_nsnt_chain(scenario.model);
    cfg.tractor.wheel_radius_m = static_cast<float>(scenario.tractor.wheel_radius_m);
    cfg.tractor.track_width_m = static_cast<float>(scenario.tractor.track_width_m);
    cfg.tractor.max_wheel_speed_radps = static_cast<float>(scenario.tractor.max_wheel_speed_radps);
    cfg.outer.law = scenario.outer_loop.law;
    cfg.outer.samson.k0_pm2 = static_cast<float>(scenario.outer_loop.samson.k0_pm2);
    cfg.outer.samson.xi = static_cast<float>(scenario.outer_loop.samson.xi);
    cfg.outer.kanayama.kx_ps = static_cast<float>(scenario.outer_loop.kanayama.kx_ps);
    cfg.outer.kanayama.ky_pm2 = static_cast<float>(scenario.outer_loop.kanayama.ky_pm2);
    cfg.outer.kanayama.ktheta_pm = static_cast<float>(scenario.outer_loop.kanayama.ktheta_pm);
    cfg.reference = to_nsnt_ref(scenario.reference);
    cfg.rate_hz = static_cast<float>(scenario.rate_hz);
    for (std::size_t i = 0; i < scenario.vehicle.size() && i < NSNT_MAX_TRAILERS; ++i) {
        cfg.joint_limit_rad[i] = static_cast<float>(scenario.vehicle[i].joint_limit_rad);
    }
    return cfg;
}

nsnt_estimator_cfg_t estimator_cfg(const Scenario &scenario) {
    const EstimatorConfig &e = scenario.realistic.estimator;
    nsnt_estimator_cfg_t cfg{};
    cfg.chain = to_nsnt_chain(e.trailers ? *e.trailers : scenario.vehicle);
    cfg.tractor.wheel_radius_m = static_cast<float>(scenario.tractor.wheel_radius_m);
    cfg.tractor.track_width_m = static_cast<float>(scenario.tractor.track_width_m);
    cfg.tractor.max_wheel_speed_radps = static_cast<float>(scenario.tractor.max_wheel_speed_radps);
    cfg.gain_position = static_cast<float>(e.gain_position);
    cfg.gain_heading = static_cast<float>(e.gain_heading);
    cfg.gate_position_m = static_cast<float>(e.gate_position_m);
    cfg.gate_heading_rad = static_cast<float>(e.gate_heading_rad);
    cfg.gate_growth_mps = static_cast<float>(e.gate_growth_mps);
    cfg.silence_timeout_s = static_cast<float>(e.silence_timeout_s);
    cfg.reacquire_fixes = static_cast<uint16_t>(e.reacquire_fixes);
    cfg.compensate_latency = e.latency_compensation ? 1 : 0;
    return cfg;
}

nsnt_wheel_pi_cfg_t wheel_pi_cfg(const Scenario &scenario) {
    nsnt_wheel_pi_cfg_t cfg{};
    cfg.kp_V_per_radps = static_cast<float>(scenario.realistic.wheel_loop.kp_V_per_radps);
    cfg.ki_V_per_rad = static_cast<float>(scenario.realistic.wheel_loop.ki_V_per_rad);
    cfg.out_max_V = static_cast<float>(scenario.realistic.drives.supply_voltage_V);
    cfg.dt_s = static_cast<float>(1.0 / scenario.realistic.drives.wheel_loop_hz);
    return cfg;
}

long period_count(const Scenario &scenario) {
    return std::lround(scenario.duration_s * scenario.rate_hz);
}

VerdictWindow verdict_window(const Scenario &scenario) {
    VerdictWindow w;
    w.steady_from_s = scenario.steady_from_s;
    w.end_s = scenario.duration_s;
    w.thresholds = scenario.verdict;
    return w;
}

} // namespace nsnt::sim
