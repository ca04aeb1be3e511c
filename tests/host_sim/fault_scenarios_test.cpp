// fault_scenarios_test.cpp - the faults: section of a scenario: each example
// of scenarios/faults/ (EA for 50 s, the fault at t = 20 s) run in realistic
// mode, with what the firmware made of it asserted from the run's fault
// report: detected (or not) within a stated time of the injection, with the
// expected fault bits, and the vehicle at rest within a stated time. Then the
// report in summary.json, and the parser's refusals of bad entries.
//
// Each bound is the figure measured on this branch (printed as
// [ fault ] lines) with its margin written beside it. A row with
// detected = false is a fault the firmware does not notice yet: the row
// asserts that, so that a firmware change that detects it fails here until
// the row is tightened to its new bounds.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ostream>
#include <string>

#include "nsnt/sim/io/summary.hpp"
#include "nsnt/sim/run/runner.hpp"
#include "nsnt/sim/scenario.hpp"

extern "C" {
#include "nsnt/fast_loop.h"
#include "nsnt/telemetry.h"
}

namespace {

using namespace nsnt::sim;

constexpr double kInjectedAtS = 20.0; // every example injects its fault at t = 20 s
constexpr double kPeriodS = 0.01;     // EA's control period

struct Expectation {
    const char *file;          // under scenarios/faults/
    bool detected;             // the firmware raises a fault bit or a non-OK status
    double detect_within_s;    // detected at most this long after the injection [s]
    std::uint16_t core_bits;   // NSNT_FAULT_* that must be among the bits seen
    std::uint16_t target_bits; // NSNT_TARGET_FAULT_* that must be among the bits seen
    double rest_within_s;      // at rest at most this long after the injection [s]; < 0: never at rest
};

// Measured on this branch (detection, rest after the injection) and the margins:
const Expectation kExpectations[] = {
    // 4.93 s, 5.93 s: silence_timeout 5 s less the last frame's latency; the 1 s stop ramp.
    {"camera_silent.yaml", true, 5.0, NSNT_FAULT_CAMERA_SILENT, 0, 6.5},
    // 0.82 s, 1.81 s: heartbeats refused until heartbeat_timeout (0.3 s) runs out; the 1 s ramp.
    {"can_corruption.yaml", true, 1.5, 0, NSNT_TARGET_FAULT_LINK_LOST, 3.0},
    // 0 s, 1.0 s: the task sees the HAL clock jump 200 ms within one period (CLOCK_STEP):
    // a controlled stop, the 1 s ramp.
    {"clock_step.yaml", true, kPeriodS, NSNT_FAULT_CLOCK_STEP, 0, 1.5},
    // 0 s, 1.0 s: the same for a step back; the estimate is re-stamped, and the camera's
    // frames, stamped before the step, fall silent behind the stop.
    {"clock_step_back.yaml", true, kPeriodS, NSNT_FAULT_CLOCK_STEP, 0, 1.5},
    // 0 s, 0.05 s: every period from then on has NSNT_FAULT_SENSOR and commands zero.
    {"joint_encoder_invalid.yaml", true, kPeriodS, NSNT_FAULT_SENSOR, 0, 0.5},
    // Not detected: a frozen joint angle is a plausible one.
    {"joint_encoder_stale.yaml", false, 0.0, 0, 0, -1.0},
    // 0.01 s, 1.0 s: the fast loop latches it at once and ramps over 1 s, then cuts.
    {"task_overrun.yaml", true, 2 * kPeriodS, 0, NSNT_TARGET_FAULT_TASK_OVERRUN, 1.5},
    // Not detected: random wheel speeds (up to ~2000 rad/s) pass unchecked; the estimate still
    // takes enough camera fixes not to fall silent.
    {"wheel_encoder_garbled.yaml", false, 0.0, 0, 0, -1.0},
    // 5.13 s, 10.08 s: odometry disagrees with the camera, so its fixes are refused until the
    // silence stop; the vehicle stands only once the encoder counts again (t = 30 s): the wheel
    // loop holds the voltage that it needs to see the stuck reading at the zero setpoint.
    // (With controller.estimator.reacquire_fixes, off by default, the estimate would restart
    // from the camera instead and the fault would go undetected: docs/estimator.md.)
    {"wheel_encoder_stuck.yaml", true, 5.5, NSNT_FAULT_CAMERA_SILENT, 0, 10.5},
};

// Names a row by its file in test output (gtest would print its bytes).
void PrintTo(const Expectation &x, std::ostream *out) {
    *out << x.file;
}

Scenario load_fault_scenario(const std::string &file) {
    const ParseResult p = load_scenario(std::string(NSNT_SCENARIO_DIR) + "/faults/" + file);
    if (!p.ok()) {
        ADD_FAILURE() << p.error.str();
        return {};
    }
    return *p.scenario;
}

RunResult run_realistic(const Scenario &s) {
    RunOptions o;
    o.mode = Mode::realistic;
    return run(s, o);
}

class FaultScenario : public ::testing::TestWithParam<Expectation> {};

TEST_P(FaultScenario, DetectedAndStoppedWithinItsBounds) {
    const Expectation &x = GetParam();
    const Scenario s = load_fault_scenario(x.file);
    ASSERT_EQ(s.realistic.faults.size(), 1u) << x.file;
    const RunResult r = run_realistic(s);
    ASSERT_TRUE(r.completed) << r.stop_reason;
    ASSERT_EQ(r.realistic.faults.size(), 1u);
    const FaultReport &f = r.realistic.faults[0];
    std::printf("[ fault ] %s: injected %.4g s, detected %.4g s, at rest %.4g s, core 0x%04x, target 0x%04x\n", x.file,
                f.injected_t_s, f.detected_t_s, f.at_rest_t_s, static_cast<unsigned>(f.core_bits),
                static_cast<unsigned>(f.target_bits));
    // Injected at the first fast tick at or after t = 20 s.
    EXPECT_NEAR(f.injected_t_s, kInjectedAtS, 1e-3);
    if (x.detected) {
        ASSERT_GE(f.detected_t_s, f.injected_t_s) << "not detected";
        EXPECT_LE(f.detected_t_s - f.injected_t_s, x.detect_within_s + 1e-9);
    } else {
        EXPECT_LT(f.detected_t_s, 0.0) << "now detected at " << f.detected_t_s
                                       << " s: tighten this row to the new bounds";
    }
    EXPECT_EQ(f.core_bits & x.core_bits, x.core_bits) << "core bits seen 0x" << std::hex << f.core_bits;
    EXPECT_EQ(f.target_bits & x.target_bits, x.target_bits) << "target bits seen 0x" << std::hex << f.target_bits;
    if (x.rest_within_s >= 0.0) {
        ASSERT_GE(f.at_rest_t_s, f.injected_t_s) << "never at rest";
        EXPECT_LE(f.at_rest_t_s - f.injected_t_s, x.rest_within_s + 1e-9);
    } else {
        EXPECT_LT(f.at_rest_t_s, 0.0) << "now at rest at " << f.at_rest_t_s << " s: tighten this row";
    }
}

INSTANTIATE_TEST_SUITE_P(Examples, FaultScenario, ::testing::ValuesIn(kExpectations),
                         [](const ::testing::TestParamInfo<Expectation> &info) {
                             std::string name = info.param.file;
                             name = name.substr(0, name.find('.'));
                             return name;
                         });

// A scenario without faults: runs as before and reports none (no injected_faults key).
TEST(FaultReport, AbsentWithoutFaults) {
    Scenario s = load_fault_scenario("task_overrun.yaml");
    s.realistic.faults.clear();
    s.duration_s = 1.0;
    const RunResult r = run_realistic(s);
    EXPECT_TRUE(r.realistic.faults.empty());
    const nlohmann::json j = nlohmann::json::parse(summary_json(s, r));
    EXPECT_FALSE(j.contains("injected_faults"));
}

// summary.json carries each fault's report; an undetected one has null times.
TEST(FaultReport, InSummaryJson) {
    Scenario s = load_fault_scenario("task_overrun.yaml");
    FaultInjection stale;
    stale.kind = FaultKind::joint_encoder;
    stale.mode = EncoderFault::stale;
    stale.joint = 1;
    stale.at_s = 0.5;
    stale.duration_s = HUGE_VAL;
    s.realistic.faults = {stale, s.realistic.faults[0]};
    s.realistic.faults[1].at_s = 1.0;
    s.duration_s = 2.5;
    const RunResult r = run_realistic(s);
    const nlohmann::json j = nlohmann::json::parse(summary_json(s, r));
    ASSERT_TRUE(j.contains("injected_faults"));
    const nlohmann::json &list = j["injected_faults"];
    ASSERT_EQ(list.size(), 2u);
    EXPECT_EQ(list[0]["kind"], "joint_encoder");
    EXPECT_EQ(list[0]["joint"], 2);
    EXPECT_EQ(list[0]["mode"], "stale");
    EXPECT_TRUE(list[0]["duration_s"].is_null());
    // The stale joint is not noticed by itself; the overrun after it is.
    EXPECT_NEAR(list[0]["injected_t_s"].get<double>(), 0.5, 1e-3);
    EXPECT_NEAR(list[0]["detected_t_s"].get<double>(), 1.01, 1e-6);
    EXPECT_EQ(list[1]["kind"], "task_overrun");
    EXPECT_NEAR(list[1]["detected_t_s"].get<double>(), 1.01, 1e-6);
    EXPECT_EQ(list[1]["target_faults"], "0x0001");
    EXPECT_FALSE(list[1]["at_rest_t_s"].is_null());
    EXPECT_NE(summary_text(s, r, "").find("fault      task_overrun at t = 1 s: detected at t = 1.01 s"),
              std::string::npos)
        << summary_text(s, r, "");
}

// Returns the error of parsing the task_overrun example with its faults: replaced by faults_yaml.
std::string fault_error(const std::string &faults_yaml, const std::string &extra = "") {
    const std::string path = std::string(NSNT_SCENARIO_DIR) + "/faults/task_overrun.yaml";
    const ParseResult base = load_scenario(path);
    EXPECT_TRUE(base.ok());
    std::FILE *f = std::fopen(path.c_str(), "rb");
    std::string text;
    char buf[4096];
    for (std::size_t n; f != nullptr && (n = std::fread(buf, 1, sizeof buf, f)) > 0;) {
        text.append(buf, n);
    }
    if (f != nullptr) {
        std::fclose(f);
    }
    text = text.substr(0, text.rfind("\nfaults:") + 1) + extra + "faults:\n" + faults_yaml;
    const ParseResult p = parse_scenario(text, "bad.yaml");
    return p.ok() ? std::string("(accepted)") : p.error.str();
}

TEST(FaultParser, RefusesBadEntriesNamingTheCulprit) {
    EXPECT_NE(fault_error("  - {kind: brownout, at: 1}\n").find("faults[0].kind"), std::string::npos);
    EXPECT_NE(fault_error("  - {kind: brownout, at: 1}\n").find("camera_silent"), std::string::npos);
    EXPECT_NE(fault_error("  - {kind: camera_silent}\n").find("faults[0].at"), std::string::npos);
    EXPECT_NE(fault_error("  - {kind: camera_silent, at: 60}\n").find("faults[0].at"), std::string::npos);
    EXPECT_NE(fault_error("  - {kind: camera_silent, at: 1, duration: 0}\n").find("faults[0].duration"),
              std::string::npos);
    EXPECT_NE(fault_error("  - {kind: camera_silent, at: 1, wheel: left}\n").find("wheel"), std::string::npos);
    EXPECT_NE(fault_error("  - {kind: wheel_encoder, at: 1, wheel: middle, mode: stuck}\n").find("faults[0].wheel"),
              std::string::npos);
    EXPECT_NE(fault_error("  - {kind: wheel_encoder, at: 1, wheel: left, mode: stale}\n").find("faults[0].mode"),
              std::string::npos);
    EXPECT_NE(fault_error("  - {kind: joint_encoder, at: 1, joint: 4, mode: stale}\n").find("faults[0].joint"),
              std::string::npos);
    EXPECT_NE(fault_error("  - {kind: joint_encoder, at: 1, joint: 0, mode: invalid}\n").find("faults[0].joint"),
              std::string::npos);
    EXPECT_NE(fault_error("  - {kind: clock_step, at: 1, step_us: 0}\n").find("faults[0].step_us"), std::string::npos);
    EXPECT_NE(fault_error("  - {kind: clock_step, at: 1, step_us: 10, duration: 2}\n").find("duration"),
              std::string::npos);
    EXPECT_NE(
        fault_error("  - {kind: task_overrun, at: 1}\n  - {kind: can_corruption, at: 1}\n").find("faults[1].rate"),
        std::string::npos);
    EXPECT_NE(
        fault_error("  - {kind: can_corruption, at: 1, rate: 0.5}\n", "can: {enabled: false}\n").find("can.enabled"),
        std::string::npos);
    EXPECT_NE(fault_error("  kind: camera_silent\n").find("faults"), std::string::npos);
    // The good forms are accepted.
    EXPECT_EQ(fault_error("  - {kind: clock_step, at: 1, step_us: -10}\n  - {kind: camera_silent, at: 2, "
                          "duration: 1}\n  - {kind: joint_encoder, at: 1, joint: 3, mode: invalid}\n"),
              "(accepted)");
}

} // namespace
