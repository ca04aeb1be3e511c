// The host end of the PIL link (host_sim/src/pil_link.cpp) against stand-ins
// for qemu-system-arm: every failure of the link ends with a PilError that
// says what was wrong, QEMU's stderr included, and leaves no process behind.
// The image is a minimal ELF32 written here with the two period markers, so
// no cross toolchain or QEMU is needed.
#include <gtest/gtest.h>

#include "nsnt/sim/run/task_endpoint.hpp"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

namespace {

using nsnt::sim::make_pil_task;
using nsnt::sim::PilError;
using nsnt::sim::PilOptions;
using nsnt::sim::PilStats;

void put16(std::vector<unsigned char> &b, std::size_t at, std::uint32_t v)
{
    b[at] = static_cast<unsigned char>(v & 0xFFu);
    b[at + 1] = static_cast<unsigned char>((v >> 8) & 0xFFu);
}

void put32(std::vector<unsigned char> &b, std::size_t at, std::uint32_t v)
{
    put16(b, at, v & 0xFFFFu);
    put16(b, at + 2, v >> 16);
}

// Returns an ELF32 file with a symbol table holding name -> value for each symbol.
std::vector<unsigned char> tiny_elf(const std::vector<std::pair<std::string, std::uint32_t>> &symbols)
{
    std::string strtab(1, '\0');
    std::vector<std::uint32_t> names;
    for (const auto &s : symbols) {
        names.push_back(static_cast<std::uint32_t>(strtab.size()));
        strtab += s.first + '\0';
    }
    const std::size_t symtab_at = 52, sym_size = 16 * (symbols.size() + 1);
    const std::size_t strtab_at = symtab_at + sym_size;
    const std::size_t sh_at = (strtab_at + strtab.size() + 3) & ~std::size_t{3};
    std::vector<unsigned char> elf(sh_at + 3 * 40, 0);
    elf[0] = 0x7F;
    elf[1] = 'E';
    elf[2] = 'L';
    elf[3] = 'F';
    elf[4] = 1; // 32-bit
    elf[5] = 1; // little-endian
    elf[6] = 1;
    put16(elf, 16, 2);  // executable
    put16(elf, 18, 40); // ARM
    put32(elf, 32, static_cast<std::uint32_t>(sh_at));
    put16(elf, 40, 52);
    put16(elf, 46, 40);
    put16(elf, 48, 3); // null, .symtab, .strtab
    for (std::size_t i = 0; i < symbols.size(); ++i) {
        const std::size_t at = symtab_at + 16 * (i + 1);
        put32(elf, at, names[i]);
        put32(elf, at + 4, symbols[i].second);
    }
    std::copy(strtab.begin(), strtab.end(), elf.begin() + static_cast<std::ptrdiff_t>(strtab_at));
    const std::size_t sym_sh = sh_at + 40, str_sh = sh_at + 80;
    put32(elf, sym_sh + 4, 2); // SHT_SYMTAB
    put32(elf, sym_sh + 16, static_cast<std::uint32_t>(symtab_at));
    put32(elf, sym_sh + 20, static_cast<std::uint32_t>(sym_size));
    put32(elf, sym_sh + 24, 2); // its strings: section 2
    put32(elf, sym_sh + 36, 16);
    put32(elf, str_sh + 4, 3); // SHT_STRTAB
    put32(elf, str_sh + 16, static_cast<std::uint32_t>(strtab_at));
    put32(elf, str_sh + 20, static_cast<std::uint32_t>(strtab.size()));
    return elf;
}

class PilLinkTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        char dir[] = "/tmp/nsnt-pil-link-test-XXXXXX";
        ASSERT_NE(mkdtemp(dir), nullptr);
        dir_ = dir;
        image_ = dir_ + "/image.elf";
        const auto elf = tiny_elf({{"nsnt_bench_period_begin", 0x1001u}, {"nsnt_bench_period_end", 0x1011u}});
        std::ofstream(image_, std::ios::binary)
            .write(reinterpret_cast<const char *>(elf.data()), static_cast<std::streamsize>(elf.size()));
    }
    void TearDown() override
    {
        for (const char *f : {"image.elf", "qemu.sh", "pid"}) {
            std::remove((dir_ + "/" + f).c_str());
        }
        rmdir(dir_.c_str());
    }

    // Writes a stand-in for qemu-system-arm that runs body (sh), its pid in dir/pid.
    std::string fake_qemu(const std::string &body)
    {
        const std::string path = dir_ + "/qemu.sh";
        std::ofstream(path) << "#!/bin/sh\necho $$ > " << dir_ << "/pid\n" << body << "\n";
        chmod(path.c_str(), 0755);
        return path;
    }

    // Returns the message of the PilError that init (with a default configuration) throws.
    std::string init_failure(const std::string &qemu, double timeout_s = 5.0)
    {
        PilOptions options;
        options.image = image_;
        options.qemu = qemu;
        options.timeout_s = timeout_s;
        PilStats stats;
        try {
            auto task = make_pil_task(options, stats);
            nsnt_controller_cfg_t cfg{};
            cfg.model.n_trailers = 1;
            (void)task->init(cfg, NSNT_CORE_FLOAT);
        } catch (const PilError &e) {
            EXPECT_EQ(stats.error, e.what());
            return e.what();
        }
        ADD_FAILURE() << "init did not fail";
        return "";
    }

    // Returns true when the stand-in's process is gone.
    bool fake_gone()
    {
        std::ifstream in(dir_ + "/pid");
        long pid = 0;
        if (!(in >> pid) || pid <= 0) {
            return true; // it never ran
        }
        return kill(static_cast<pid_t>(pid), 0) != 0;
    }

    std::string dir_, image_;
};

TEST_F(PilLinkTest, SilentTargetTimesOutAndIsKilled)
{
    // The stand-in would sleep far beyond ctest's timeout: it is gone only when killed.
    const std::string what = init_failure(fake_qemu("echo 'qemu stand-in: waiting' >&2\nexec sleep 3000"), 0.5);
    EXPECT_NE(what.find("pil: no answer from the target within 0.5"), std::string::npos) << what;
    EXPECT_NE(what.find("waiting for READY 0"), std::string::npos) << what;
    EXPECT_NE(what.find("its stderr: qemu stand-in: waiting"), std::string::npos) << what;
    EXPECT_TRUE(fake_gone());
}

TEST_F(PilLinkTest, TextInsteadOfAFrameIsQuoted)
{
    const std::string what = init_failure(fake_qemu("echo 'nsnt: hard fault'\nexec sleep 3000"));
    EXPECT_NE(what.find("pil: bad frame header from the target waiting for READY 0"), std::string::npos) << what;
    EXPECT_NE(what.find("it sent: \"nsnt: hard fault\""), std::string::npos) << what;
    EXPECT_TRUE(fake_gone());
}

TEST_F(PilLinkTest, AnEchoIsTheWrongFrame)
{
    // cat sends the CONFIG frame back: well formed, but not the READY that is due.
    const std::string what = init_failure(fake_qemu("exec cat"));
    EXPECT_NE(what.find("pil: the target sent CONFIG 0 when READY 0 was due"), std::string::npos) << what;
    EXPECT_TRUE(fake_gone());
}

TEST_F(PilLinkTest, EndOfOutputSaysTheExitStatus)
{
    const std::string what = init_failure(fake_qemu("echo 'qemu stand-in: no such board' >&2\nexit 1"));
    // Gone before CONFIG was sent, or after: either is said.
    const bool at_send = what.find("pil: cannot send CONFIG to qemu-system-arm") != std::string::npos;
    const bool at_read = what.find("pil: the target's output ended while waiting for READY 0") != std::string::npos;
    EXPECT_TRUE(at_send || at_read) << what;
    EXPECT_NE(what.find("qemu-system-arm exited with status 1"), std::string::npos) << what;
    EXPECT_NE(what.find("its stderr: qemu stand-in: no such board"), std::string::npos) << what;
}

TEST_F(PilLinkTest, ADeathBySignalIsNamed)
{
    const std::string what = init_failure(fake_qemu("kill -9 $$"));
    EXPECT_NE(what.find("qemu-system-arm was killed by signal 9"), std::string::npos) << what;
}

TEST_F(PilLinkTest, MissingQemuIsNamed)
{
    const std::string what = init_failure(dir_ + "/no-such-qemu");
    EXPECT_NE(what.find("cannot run " + dir_ + "/no-such-qemu"), std::string::npos) << what;
}

TEST_F(PilLinkTest, ImageWithoutMarkersIsRefused)
{
    const auto elf = tiny_elf({{"main", 0x2001u}});
    std::ofstream(image_, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char *>(elf.data()), static_cast<std::streamsize>(elf.size()));
    PilOptions options;
    options.image = image_;
    PilStats stats;
    try {
        (void)make_pil_task(options, stats);
        ADD_FAILURE() << "an image without markers was taken";
    } catch (const PilError &e) {
        EXPECT_NE(std::string(e.what()).find("no symbol nsnt_bench_period_begin"), std::string::npos) << e.what();
    }
    std::ofstream(image_, std::ios::trunc) << "not an ELF";
    try {
        (void)make_pil_task(options, stats);
        ADD_FAILURE() << "a text file was taken";
    } catch (const PilError &e) {
        EXPECT_NE(std::string(e.what()).find("not a little-endian 32-bit ELF image"), std::string::npos) << e.what();
    }
}

} // namespace
