// nsnt-config-gen: float literals that read back to the same bits, the EA
// file compiled into this test equal to what the simulator gives the
// firmware, and the command's exit codes and messages.
#include "nsnt/sim/io/config_gen.hpp"

#include <gtest/gtest.h>

extern "C" {
#include "nsnt_ea_scenario.h"
}

#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace {

using nsnt::sim::c_float_literal;
using nsnt::sim::config_gen_main;
using nsnt::sim::load_scenario;

namespace fs = std::filesystem;

std::uint32_t bits(float x) {
    std::uint32_t u = 0;
    std::memcpy(&u, &x, sizeof u);
    return u;
}

TEST(ConfigGen, FloatLiteralsReadBackToTheSameBits) {
    const std::vector<float> values = {0.0f,        -0.0f,
                                       1.0f,        0.1f,
                                       0.229f,      1.0f / 3.0f,
                                       330.0f,      1e-5f,
                                       12345678.0f, std::nextafter(1.0f, 2.0f),
                                       FLT_MIN,     FLT_MAX,
                                       -FLT_MAX,    std::numeric_limits<float>::denorm_min()};
    for (float x : values) {
        const std::optional<std::string> lit = c_float_literal(x);
        ASSERT_TRUE(lit.has_value()) << x;
        ASSERT_EQ(lit->back(), 'f') << *lit;
        EXPECT_NE(lit->find_first_of(".e"), std::string::npos) << *lit << " would be an integer constant";
        const std::string digits = lit->substr(0, lit->size() - 1);
        EXPECT_EQ(bits(std::strtof(digits.c_str(), nullptr)), bits(x)) << *lit;
    }
    EXPECT_EQ(*c_float_literal(1.0f), "1.0f");
}

TEST(ConfigGen, NonFiniteValuesHaveNoLiteral) {
    EXPECT_FALSE(c_float_literal(std::numeric_limits<float>::quiet_NaN()).has_value());
    EXPECT_FALSE(c_float_literal(std::numeric_limits<float>::infinity()).has_value());
}

// Expects the float fields a and b, n of them from each pointer, to be bit-identical.
void expect_same_bits(const float *a, const float *b, std::size_t n, const char *what) {
    for (std::size_t i = 0; i < n; ++i)
        EXPECT_EQ(bits(a[i]), bits(b[i])) << what << "[" << i << "]";
}

void expect_same_chain(const nsnt_chain_t &a, const nsnt_chain_t &b) {
    ASSERT_EQ(a.n_trailers, b.n_trailers);
    expect_same_bits(a.L_m, b.L_m, a.n_trailers, "L_m");
    expect_same_bits(a.Lh_m, b.Lh_m, a.n_trailers, "Lh_m");
}

// The generated file compiled into this binary, against the scenario parsed now.
TEST(ConfigGen, CompiledEaFileEqualsTheSimulatorsConfigurationBitForBit) {
    const auto parsed = load_scenario(NSNT_SCENARIO_DIR "/EA.yaml");
    ASSERT_TRUE(parsed.ok()) << parsed.error.str();
    const nsnt_controller_cfg_t c = nsnt::sim::controller_cfg(*parsed.scenario);
    const nsnt_controller_cfg_t &g = nsnt_ea_controller;
    expect_same_chain(g.model, c.model);
    expect_same_bits(&g.tractor.wheel_radius_m, &c.tractor.wheel_radius_m, 1, "wheel_radius_m");
    expect_same_bits(&g.tractor.track_width_m, &c.tractor.track_width_m, 1, "track_width_m");
    expect_same_bits(&g.tractor.max_wheel_speed_radps, &c.tractor.max_wheel_speed_radps, 1, "max_wheel_speed");
    EXPECT_EQ(g.outer.law, c.outer.law);
    expect_same_bits(&g.outer.samson.k0_pm2, &c.outer.samson.k0_pm2, 1, "k0");
    expect_same_bits(&g.outer.samson.xi, &c.outer.samson.xi, 1, "xi");
    expect_same_bits(&g.outer.kanayama.kx_ps, &c.outer.kanayama.kx_ps, 1, "kx");
    expect_same_bits(&g.outer.kanayama.ky_pm2, &c.outer.kanayama.ky_pm2, 1, "ky");
    expect_same_bits(&g.outer.kanayama.ktheta_pm, &c.outer.kanayama.ktheta_pm, 1, "ktheta");
    EXPECT_EQ(g.reference.kind, c.reference.kind);
    EXPECT_EQ(g.reference.direction, c.reference.direction);
    expect_same_bits(&g.reference.lissajous.ax_m, &c.reference.lissajous.ax_m, 8, "lissajous");
    expect_same_bits(&g.reference.line.x0_m, &c.reference.line.x0_m, 4, "line");
    expect_same_bits(&g.rate_hz, &c.rate_hz, 1, "rate_hz");
    expect_same_bits(g.joint_limit_rad, c.joint_limit_rad, NSNT_MAX_TRAILERS, "joint_limit_rad");

    const nsnt_estimator_cfg_t e = nsnt::sim::estimator_cfg(*parsed.scenario);
    const nsnt_estimator_cfg_t &ge = nsnt_ea_estimator;
    expect_same_chain(ge.chain, e.chain);
    expect_same_bits(&ge.tractor.wheel_radius_m, &e.tractor.wheel_radius_m, 1, "est wheel_radius_m");
    expect_same_bits(&ge.tractor.track_width_m, &e.tractor.track_width_m, 1, "est track_width_m");
    expect_same_bits(&ge.gain_position, &e.gain_position, 1, "gain_position");
    expect_same_bits(&ge.gain_heading, &e.gain_heading, 1, "gain_heading");
    expect_same_bits(&ge.gate_position_m, &e.gate_position_m, 1, "gate_position_m");
    expect_same_bits(&ge.gate_heading_rad, &e.gate_heading_rad, 1, "gate_heading_rad");
    expect_same_bits(&ge.gate_growth_mps, &e.gate_growth_mps, 1, "gate_growth_mps");
    expect_same_bits(&ge.silence_timeout_s, &e.silence_timeout_s, 1, "silence_timeout_s");
    EXPECT_EQ(ge.reacquire_fixes, e.reacquire_fixes);
    EXPECT_EQ(ge.reacquire_fixes, 0u) << "EA takes the documented default (off)";
    EXPECT_EQ(ge.compensate_latency, e.compensate_latency);

    const float ramp_s = static_cast<float>(parsed.scenario->realistic.estimator.stop_ramp_s);
    const float generated_ramp_s = NSNT_EA_STOP_RAMP_S;
    expect_same_bits(&generated_ramp_s, &ramp_s, 1, "stop_ramp_s");
    static_assert(NSNT_EA_N_TRAILERS > 0u, "a constant expression");
    EXPECT_EQ(NSNT_EA_N_TRAILERS, c.model.n_trailers);
    EXPECT_EQ(NSNT_EA_N_TRAILERS, parsed.scenario->vehicle.size());
}

// Runs nsnt-config-gen with args; returns its exit code, with its outputs in out and err.
int run(std::vector<std::string> args, std::string *out, std::string *err) {
    args.insert(args.begin(), "nsnt-config-gen");
    std::vector<char *> argv;
    for (std::string &a : args)
        argv.push_back(a.data());
    std::ostringstream o, e;
    const int code = config_gen_main(static_cast<int>(argv.size()), argv.data(), o, e);
    *out = o.str();
    *err = e.str();
    return code;
}

std::string read(const fs::path &path) {
    std::ifstream f(path);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

fs::path fresh_dir(const std::string &name) {
    const fs::path dir = fs::temp_directory_path() / ("nsnt_config_gen_test_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

TEST(ConfigGen, WritesTheHeaderBesideTheSourceUnderTheGivenPrefix) {
    const fs::path dir = fresh_dir("writes");
    std::string out, err;
    ASSERT_EQ(run({NSNT_SCENARIO_DIR "/EB.yaml", "--out", (dir / "eb.c").string(), "--name", "robot_eb"}, &out, &err),
              0)
        << err;
    const std::string h = read(dir / "eb.h");
    const std::string c = read(dir / "eb.c");
    EXPECT_NE(h.find("extern const nsnt_controller_cfg_t robot_eb_controller;"), std::string::npos) << h;
    EXPECT_NE(h.find("extern const nsnt_estimator_cfg_t robot_eb_estimator;"), std::string::npos) << h;
    EXPECT_NE(h.find("#define ROBOT_EB_STOP_RAMP_S "), std::string::npos) << h;
    const auto eb = load_scenario(NSNT_SCENARIO_DIR "/EB.yaml");
    ASSERT_TRUE(eb.ok()) << eb.error.str();
    EXPECT_NE(h.find("#define ROBOT_EB_N_TRAILERS " + std::to_string(eb.scenario->vehicle.size()) + "u\n"),
              std::string::npos)
        << h;
    EXPECT_NE(c.find("#include \"eb.h\""), std::string::npos) << c;
    // The board brings its wheel PI gains; the stop ramp is the macro only.
    EXPECT_EQ(h.find("wheel_pi"), std::string::npos) << h;
    EXPECT_EQ(c.find("wheel_pi"), std::string::npos) << c;
    EXPECT_EQ(c.find("stop_ramp_s"), std::string::npos) << c;
    EXPECT_EQ(c.find("NAN"), std::string::npos) << c;
}

// Writes EA.yaml under dir as file_name with its name: line set to name; returns the path.
std::string ea_copy(const fs::path &dir, const std::string &file_name, const std::string &name) {
    std::istringstream in(read(NSNT_SCENARIO_DIR "/EA.yaml"));
    std::ostringstream out;
    std::string line;
    bool renamed = false;
    while (std::getline(in, line)) {
        if (line.rfind("name:", 0) == 0) {
            line = "name: " + name;
            renamed = true;
        }
        out << line << "\n";
    }
    EXPECT_TRUE(renamed) << "EA.yaml has a top-level name: line";
    const fs::path path = dir / file_name;
    std::ofstream(path) << out.str();
    return path.string();
}

TEST(ConfigGen, ANameThatSpellsNanIsWritten) {
    const fs::path dir = fresh_dir("banana");
    const std::string yaml = ea_copy(dir, "BANANA.yaml", "BANANA");
    std::string out, err;
    ASSERT_EQ(run({yaml, "--out", (dir / "banana.c").string()}, &out, &err), 0) << err;
    const std::string h = read(dir / "banana.h");
    EXPECT_NE(h.find("scenario BANANA (BANANA.yaml)"), std::string::npos) << h;
}

TEST(ConfigGen, ANameCannotEndOrNestTheComment) {
    const fs::path dir = fresh_dir("comment");
    const std::string yaml = ea_copy(dir, "EA.yaml", "\"x */ int y; /* z\"");
    const auto parsed = load_scenario(yaml);
    ASSERT_TRUE(parsed.ok()) << parsed.error.str();
    ASSERT_EQ(parsed.scenario->name, "x */ int y; /* z");
    const nsnt::sim::CConfigFiles files = nsnt::sim::c_config_files(*parsed.scenario, "p", "p.h");
    for (const std::string *text : {&files.header, &files.source}) {
        // The first comment ends where the generator ends it, and holds no "/*".
        const std::string end = "not this file. */";
        const std::size_t first_close = text->find("*/");
        ASSERT_NE(text->find(end), std::string::npos) << *text;
        EXPECT_EQ(first_close, text->find(end) + end.size() - 2) << *text;
        EXPECT_EQ(text->find("/*", 2), text->find("/*", first_close)) << *text;
        EXPECT_NE(text->find("x * / int y; / * z"), std::string::npos) << *text;
    }
}

TEST(ConfigGen, NonPrintableBytesOfTheNameBecomeQuestionMarks) {
    nsnt::sim::Scenario s = *load_scenario(NSNT_SCENARIO_DIR "/EA.yaml").scenario;
    s.name = std::string("a\x01"
                         "b\xc3\xa9");
    const nsnt::sim::CConfigFiles files = nsnt::sim::c_config_files(s, "p", "p.h");
    EXPECT_NE(files.header.find("scenario a?b?? ("), std::string::npos) << files.header;
}

TEST(ConfigGen, ANonFiniteValueIsFoundByItsValueAndNamed) {
    nsnt::sim::Scenario s = *load_scenario(NSNT_SCENARIO_DIR "/EA.yaml").scenario;
    EXPECT_EQ(nsnt::sim::c_config_files(s, "p", "p.h").no_literal, "");
    s.realistic.estimator.stop_ramp_s = std::numeric_limits<double>::infinity();
    EXPECT_EQ(nsnt::sim::c_config_files(s, "p", "p.h").no_literal, "stop_ramp");
}

TEST(ConfigGen, BadScenarioExitsTwoWithTheParsersMessageAndWritesNothing) {
    const fs::path dir = fresh_dir("bad");
    const std::string bad = NSNT_BAD_SCENARIO_DIR "/a1_zero_offset.yaml";
    const auto parsed = load_scenario(bad);
    ASSERT_FALSE(parsed.ok());
    std::string out, err;
    EXPECT_EQ(run({bad, "--out", (dir / "x.c").string()}, &out, &err), 2);
    EXPECT_EQ(err, "nsnt-config-gen: " + parsed.error.str() + "\n");
    EXPECT_FALSE(fs::exists(dir / "x.c"));
    EXPECT_FALSE(fs::exists(dir / "x.h"));
}

TEST(ConfigGen, BadArgumentsExitTwoNamingTheCulprit) {
    struct Case {
        std::vector<std::string> words;
        std::string message; // all of stderr
    };
    const std::string ea = NSNT_SCENARIO_DIR "/EA.yaml";
    const std::string eb = NSNT_SCENARIO_DIR "/EB.yaml";
    const std::vector<Case> cases = {
        {{ea, "--out", "x.c", "--name", "9lives"}, "nsnt-config-gen: --name 9lives: not a C identifier\n"},
        {{ea}, "nsnt-config-gen: --out is required\n"},
        {{"--out", "x.c"}, "nsnt-config-gen: SCENARIO.yaml is required\n"},
        {{ea, "--out"}, "nsnt-config-gen: --out needs a value (FILE.c)\n"},
        {{ea, "--out", "a.c", "--out", "b.c"}, "nsnt-config-gen: --out given twice ('a.c', 'b.c'), at most once\n"},
        {{ea, "--out", "x.c", "--frobnicate"}, "nsnt-config-gen: unknown option '--frobnicate' (try --help)\n"},
        {{ea, eb, "--out", "x.c"},
         "nsnt-config-gen: SCENARIO.yaml given twice ('" + ea + "', '" + eb + "'), at most once\n"},
    };
    for (const Case &c : cases) {
        std::string out, err;
        EXPECT_EQ(run(c.words, &out, &err), 2) << c.message;
        EXPECT_EQ(err, c.message);
        EXPECT_EQ(out, "") << c.message;
    }
}

TEST(ConfigGen, HelpExitsZeroWithUsageOptionsAndExitStatuses) {
    for (const char *flag : {"--help", "-h"}) {
        std::string out, err;
        EXPECT_EQ(run({flag}, &out, &err), 0) << flag;
        EXPECT_EQ(out.rfind("usage: nsnt-config-gen SCENARIO.yaml --out FILE.c [--header FILE.h] [--name PREFIX]\n\n"
                            "Writes the firmware configuration",
                            0),
                  0u)
            << out;
        EXPECT_EQ(out.find("REQUIRED"), std::string::npos) << out;
        EXPECT_NE(out.find("--header FILE.h"), std::string::npos) << out;
        EXPECT_NE(out.find("exit status: 0 written, 1 a file could not be written, 2 bad arguments"), std::string::npos)
            << out;
        EXPECT_EQ(err, "") << flag;
    }
}

TEST(ConfigGen, UnwritableOutputExitsOneNamingThePath) {
    std::string out, err;
    const std::string path = "/nonexistent-dir/x.c";
    EXPECT_EQ(run({NSNT_SCENARIO_DIR "/EA.yaml", "--out", path}, &out, &err), 1);
    EXPECT_EQ(err, "nsnt-config-gen: cannot write /nonexistent-dir/x.h: " + std::string(std::strerror(ENOENT)) + "\n");
}

} // namespace

namespace {

// Writes EA.yaml into dir with the text from replaced by to; returns its path.
fs::path ea_with(const fs::path &dir, const std::string &from, const std::string &to) {
    std::string text = read(NSNT_SCENARIO_DIR "/EA.yaml");
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos)
        text.replace(at, from.size(), to);
    const fs::path path = dir / "s.yaml";
    std::ofstream(path) << text;
    return path;
}

} // namespace

TEST(ConfigGen, AScenarioWithoutAWheelLimitIsRefusedForTheFirmware) {
    const fs::path dir = fresh_dir("no_limit");
    const fs::path scenario = ea_with(dir, "max_wheel_speed: 10.0", "max_wheel_speed: 0");
    ASSERT_TRUE(load_scenario(scenario.string()).ok()) << "the ideal SIL takes it";
    std::string out, err;
    EXPECT_EQ(run({scenario.string(), "--out", (dir / "x.c").string()}, &out, &err), 2);
    EXPECT_NE(err.find("vehicle.tractor.max_wheel_speed"), std::string::npos) << err;
    EXPECT_NE(err.find("ideal SIL only"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(dir / "x.c"));
}

TEST(ConfigGen, JointLimitsAreWrittenPerTrailer) {
    const fs::path dir = fresh_dir("joint_limit");
    const fs::path scenario = ea_with(dir, "- {L: 0.229, Lh: 0.048}\n    - {L: 0.229, Lh: 0.048}",
                                      "- {L: 0.229, Lh: 0.048, joint_limit: 1.5}\n    - {L: 0.229, Lh: 0.048}");
    std::string out, err;
    ASSERT_EQ(run({scenario.string(), "--out", (dir / "x.c").string()}, &out, &err), 0) << err;
    EXPECT_NE(read(dir / "x.c").find(".joint_limit_rad = {1.5f, 0.0f, 0.0f},"), std::string::npos) << read(dir / "x.c");
}
