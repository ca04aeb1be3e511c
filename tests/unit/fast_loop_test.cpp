// fast_loop_test.cpp - the fast-loop module on its own: the policy table
// against the written policy (read from docs/architecture.md, "Fault policy"), every
// row's reaction, the stop ramp, the drive-limit PI step, bad input and the
// configuration check.
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fault_policy_rows.hpp"

extern "C" {
#include "nsnt/fast_loop.h"
#include "nsnt/telemetry.h"
}

namespace {

nsnt_fast_loop_cfg_t cfg()
{
    nsnt_fast_loop_cfg_t c{};
    c.pi.kp_V_per_radps = 1.0f;
    c.pi.ki_V_per_rad = 20.0f;
    c.pi.out_max_V = 22.8f;
    c.pi.dt_s = 0.001f;
    c.stop_ramp_s = 0.2f;
    return c;
}

// The module itself as a backend: no registers, the caller's state.
class ModuleBackend : public nsnt_test::FastLoopBackend {
public:
    void reset() override
    {
        const nsnt_fast_loop_cfg_t c = cfg();
        nsnt_fast_loop_init(&fl_, &c);
        in_ = nsnt_fast_loop_in_t{};
    }
    void write_setpoints(float r, float l) override
    {
        in_.setpoint_right_radps = r;
        in_.setpoint_left_radps = l;
    }
    void report_core(uint16_t bits) override { in_.core_faults = static_cast<uint16_t>(in_.core_faults | bits); }
    void raise_target(uint16_t bit) override { in_.target_faults = static_cast<uint16_t>(in_.target_faults | bit); }
    nsnt_fast_loop_out_t tick() override
    {
        const nsnt_fast_loop_out_t o = nsnt_fast_loop_step(&fl_, &in_);
        in_.core_faults = 0u; // raised since the last step: handed over once
        in_.target_faults = 0u;
        return o;
    }
    void rearm() override
    {
        // What a backend's re-arm does (nsnt/fast_loop.h): the latches and
        // the setpoints it hands in, which may be a stopped task's.
        nsnt_fast_loop_rearm(&fl_);
        in_.setpoint_right_radps = 0.0f;
        in_.setpoint_left_radps = 0.0f;
    }
    float dt_s() const override { return cfg().pi.dt_s; }
    float stop_ramp_s() const override { return cfg().stop_ramp_s; }

    nsnt_fast_loop_t fl_{};
    nsnt_fast_loop_in_t in_{};
};

struct WrittenRow {
    nsnt_fault_source_t source;
    uint16_t bit;
    nsnt_fault_reaction_t reaction;
};

// Returns the bit named in a table row's first cell (`NSNT_FAULT_X` for a
// core fault, `X` for a target fault), or false.
bool bit_of(const std::string &cell, nsnt_fault_source_t &source, uint16_t &bit)
{
    static const std::map<std::string, uint16_t> core = {
        {"NSNT_FAULT_SENSOR", NSNT_FAULT_SENSOR},
        {"NSNT_FAULT_REFERENCE", NSNT_FAULT_REFERENCE},
        {"NSNT_FAULT_NONFINITE_CMD", NSNT_FAULT_NONFINITE_CMD},
        {"NSNT_FAULT_NOT_INIT", NSNT_FAULT_NOT_INIT},
        {"NSNT_FAULT_CAMERA_SILENT", NSNT_FAULT_CAMERA_SILENT},
        {"NSNT_FAULT_CLOCK_STEP", NSNT_FAULT_CLOCK_STEP},
        {"NSNT_FAULT_ESTIMATE", NSNT_FAULT_ESTIMATE},
        {"NSNT_FAULT_JOINT_LIMIT", NSNT_FAULT_JOINT_LIMIT},
    };
    static const std::map<std::string, uint16_t> target = {
        {"TASK_OVERRUN", NSNT_TARGET_FAULT_TASK_OVERRUN},     {"TASK_MISSED", NSNT_TARGET_FAULT_TASK_MISSED},
        {"FAST_OVERRUN", NSNT_TARGET_FAULT_FAST_OVERRUN},     {"WATCHDOG_RESET", NSNT_TARGET_FAULT_WATCHDOG_RESET},
        {"UNEXPECTED_ISR", NSNT_TARGET_FAULT_UNEXPECTED_ISR}, {"CLOCK", NSNT_TARGET_FAULT_CLOCK},
        {"ILLEGAL_INSTR", NSNT_TARGET_FAULT_ILLEGAL_INSTR},   {"OPERATOR_ESTOP", NSNT_TARGET_FAULT_OPERATOR_ESTOP},
        {"OPERATOR_STOP", NSNT_TARGET_FAULT_OPERATOR_STOP},   {"LINK_LOST", NSNT_TARGET_FAULT_LINK_LOST},
        {"NOT_ARMED", NSNT_TARGET_FAULT_NOT_ARMED},           {"DRIVE_FAULT", NSNT_TARGET_FAULT_DRIVE_FAULT},
    };
    const std::size_t open = cell.find('`');
    const std::size_t close = open == std::string::npos ? open : cell.find('`', open + 1);
    if (close == std::string::npos) {
        return false;
    }
    const std::string name = cell.substr(open + 1, close - open - 1);
    if (core.count(name) != 0) {
        source = NSNT_FAULT_SOURCE_CORE;
        bit = core.at(name);
        return true;
    }
    if (target.count(name) != 0) {
        source = NSNT_FAULT_SOURCE_TARGET;
        bit = target.at(name);
        return true;
    }
    return false;
}

// Returns the reaction a table row's second cell names, or false.
bool reaction_of(const std::string &cell, nsnt_fault_reaction_t &reaction)
{
    static const std::map<std::string, nsnt_fault_reaction_t> words = {
        {"zero", NSNT_REACT_ZERO_PERIOD},
        {"zero, then ramp, cut", NSNT_REACT_RAMP_CUT}, // the core zeroes that period; the fast loop latches
        {"ramp, cut", NSNT_REACT_RAMP_CUT},
        {"cut", NSNT_REACT_CUT},
        {"task ramp, hold", NSNT_REACT_TASK_RAMP_HOLD},
    };
    const auto it = words.find(cell);
    if (it == words.end()) {
        return false;
    }
    reaction = it->second;
    return true;
}

// Returns the trimmed cells of a Markdown table row.
std::vector<std::string> cells(const std::string &line)
{
    std::vector<std::string> out;
    std::stringstream row(line.substr(1));
    std::string cell;
    while (std::getline(row, cell, '|')) {
        const std::size_t first = cell.find_first_not_of(' ');
        const std::size_t last = cell.find_last_not_of(' ');
        out.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
    }
    return out;
}

// Reads the fault-policy table of docs/architecture.md: the written policy
// the firmware's table must match. A row it cannot read fails the test.
std::vector<WrittenRow> documented_policy()
{
    std::ifstream doc(NSNT_ARCHITECTURE_MD);
    EXPECT_TRUE(doc.good()) << "cannot read " << NSNT_ARCHITECTURE_MD;
    std::vector<WrittenRow> rows;
    std::string line;
    bool in_section = false;
    while (std::getline(doc, line)) {
        if (line.rfind("## ", 0) == 0) {
            in_section = line == "## Fault policy";
            continue;
        }
        if (!in_section || line.rfind("| ", 0) != 0 || line.rfind("| fault |", 0) == 0) {
            continue;
        }
        const std::vector<std::string> c = cells(line);
        WrittenRow w{};
        const bool ok = c.size() >= 2 && bit_of(c[0], w.source, w.bit) && reaction_of(c[1], w.reaction);
        EXPECT_TRUE(ok) << "docs/architecture.md, Fault policy: cannot read the row: " << line;
        if (ok) {
            rows.push_back(w);
        }
    }
    return rows;
}

} // namespace

TEST(FaultPolicy, TheTableIsTheWrittenPolicy)
{
    const std::vector<WrittenRow> written = documented_policy();
    ASSERT_EQ(nsnt_fault_policy_rows, written.size()) << "one row per fault bit, no more, in code and in the docs";
    for (const WrittenRow &w : written) {
        EXPECT_EQ(nsnt_fault_reaction(w.source, w.bit), w.reaction)
            << (w.source == NSNT_FAULT_SOURCE_CORE ? "core" : "target") << " bit 0x" << std::hex << w.bit;
    }
}

TEST(FaultPolicy, AnUnknownFaultStopsTheVehicle)
{
    EXPECT_EQ(nsnt_fault_reaction(NSNT_FAULT_SOURCE_CORE, 0x8000u), NSNT_REACT_RAMP_CUT);
    EXPECT_EQ(nsnt_fault_reaction(NSNT_FAULT_SOURCE_TARGET, 0x0010u), NSNT_REACT_RAMP_CUT);
    ModuleBackend b;
    b.reset();
    b.write_setpoints(5.0f, 5.0f);
    b.report_core(0x8000u);
    const nsnt_fast_loop_out_t o = b.tick();
    EXPECT_LT(o.stop_factor, 1.0f) << "the ramp began";
    EXPECT_EQ(b.fl_.latched_core, 0x8000u);
}

TEST(FaultPolicy, EveryRowOnTheModule)
{
    ModuleBackend b;
    nsnt_test::check_every_row(b);
}

TEST(StopRamp, LinearFromOneToZeroThenZero)
{
    EXPECT_NEAR(nsnt_stop_ramp_factor(0u, 0.01f, 1.0f), 1.0f, 1e-7f);
    EXPECT_NEAR(nsnt_stop_ramp_factor(25u, 0.01f, 1.0f), 0.75f, 1e-6f);
    EXPECT_NEAR(nsnt_stop_ramp_factor(50u, 0.01f, 1.0f), 0.5f, 1e-6f);
    EXPECT_NEAR(nsnt_stop_ramp_factor(100u, 0.01f, 1.0f), 0.0f, 1e-9f);
    EXPECT_NEAR(nsnt_stop_ramp_factor(100000u, 0.01f, 1.0f), 0.0f, 1e-9f) << "never below zero";
}

TEST(StopRamp, TheCheckWantsAFinitePositiveDuration)
{
    EXPECT_EQ(nsnt_stop_ramp_check(0.5f).status, NSNT_OK);
    EXPECT_EQ(nsnt_stop_ramp_check(0.0f).status, NSNT_ERR_STOP_RAMP);
    EXPECT_EQ(nsnt_stop_ramp_check(-0.5f).status, NSNT_ERR_STOP_RAMP);
    EXPECT_EQ(nsnt_stop_ramp_check(NAN).status, NSNT_ERR_STOP_RAMP);
    EXPECT_EQ(nsnt_stop_ramp_check(INFINITY).status, NSNT_ERR_STOP_RAMP);
}

namespace {
// Returns the input of a fresh loop fl: both setpoints 2 rad/s, both wheels stalled.
nsnt_fast_loop_in_t start_stalled(nsnt_fast_loop_t *fl)
{
    const nsnt_fast_loop_cfg_t c = cfg();
    nsnt_fast_loop_init(fl, &c);
    nsnt_fast_loop_in_t in{};
    in.setpoint_right_radps = 2.0f;
    in.setpoint_left_radps = 2.0f;
    return in;
}
} // namespace

TEST(FastLoop, RunsTheLimitedPiStep)
{
    // A stalled wheel below its setpoint: the integrator grows, unless the
    // drive reports its limit in that direction.
    nsnt_fast_loop_t fl;
    nsnt_fast_loop_in_t in = start_stalled(&fl);
    in.drive_limit_right = 1;
    in.drive_limit_left = 0;
    for (int i = 0; i < 10; ++i) {
        (void)nsnt_fast_loop_step(&fl, &in);
    }
    EXPECT_NEAR(fl.pi_right.integrator_V, 0.0f, 1e-9f) << "frozen by the drive's limit";
    EXPECT_NEAR(fl.pi_left.integrator_V, 10.0f * 20.0f * 2.0f * 0.001f, 1e-5f) << "ki e dt per step";
    // The other direction is free: a setpoint below the wheel speed integrates down.
    in.setpoint_right_radps = -2.0f;
    const nsnt_fast_loop_out_t o = nsnt_fast_loop_step(&fl, &in);
    EXPECT_LT(fl.pi_right.integrator_V, 0.0f);
    EXPECT_LT(o.voltage_right_V, 0.0f);
}

TEST(FastLoop, AnUntrustedMeasurementGivesZeroVoltsWithoutALatch)
{
    nsnt_fast_loop_t fl;
    nsnt_fast_loop_in_t in = start_stalled(&fl);
    in.measured_right_radps = NAN;
    nsnt_fast_loop_out_t o = nsnt_fast_loop_step(&fl, &in);
    EXPECT_NEAR(o.voltage_right_V, 0.0f, 1e-9f);
    EXPECT_GT(o.voltage_left_V, 0.0f);
    EXPECT_EQ(o.drives_enabled, 1);
    in.measured_right_radps = 0.0f;
    o = nsnt_fast_loop_step(&fl, &in);
    EXPECT_GT(o.voltage_right_V, 0.0f) << "back at the next good sample";
    EXPECT_EQ(fl.latched_core | fl.latched_target, 0u);
}

TEST(FastLoop, AFaultStillRaisedAfterTheRearmLatchesAgain)
{
    ModuleBackend b;
    b.reset();
    b.write_setpoints(5.0f, 5.0f);
    b.raise_target(NSNT_TARGET_FAULT_WATCHDOG_RESET);
    EXPECT_EQ(b.tick().drives_enabled, 0);
    b.rearm();
    b.raise_target(NSNT_TARGET_FAULT_WATCHDOG_RESET);
    EXPECT_EQ(b.tick().drives_enabled, 0);
    EXPECT_EQ(b.fl_.latched_target, NSNT_TARGET_FAULT_WATCHDOG_RESET);
}

TEST(FastLoop, CheckNamesABadRampOrBadGains)
{
    nsnt_fast_loop_cfg_t c = cfg();
    EXPECT_EQ(nsnt_fast_loop_check(&c).status, NSNT_OK);
    EXPECT_EQ(nsnt_fast_loop_check(nullptr).status, NSNT_ERR_NULL);
    c.stop_ramp_s = 0.0f;
    EXPECT_EQ(nsnt_fast_loop_check(&c).status, NSNT_ERR_STOP_RAMP);
    c.stop_ramp_s = NAN;
    EXPECT_EQ(nsnt_fast_loop_check(&c).status, NSNT_ERR_STOP_RAMP);
    c = cfg();
    c.pi.kp_V_per_radps = -1.0f;
    EXPECT_EQ(nsnt_fast_loop_check(&c).status, NSNT_ERR_WHEEL_PI);
}

TEST(FaultPolicy, OnlyTheFaultsThatLatchAStopAreLatching)
{
    EXPECT_EQ(nsnt_fault_latching(NSNT_FAULT_SOURCE_CORE, NSNT_FAULT_SENSOR | NSNT_FAULT_NONFINITE_CMD),
              NSNT_FAULT_NONFINITE_CMD)
        << "a lost reading zeroes its period only";
    EXPECT_EQ(nsnt_fault_latching(NSNT_FAULT_SOURCE_CORE, NSNT_FAULT_CAMERA_SILENT), 0u) << "held by the task";
    EXPECT_EQ(
        nsnt_fault_latching(NSNT_FAULT_SOURCE_TARGET, NSNT_TARGET_FAULT_DRIVE_FAULT | NSNT_TARGET_FAULT_LINK_LOST),
        NSNT_TARGET_FAULT_DRIVE_FAULT | NSNT_TARGET_FAULT_LINK_LOST);
    EXPECT_EQ(nsnt_fault_latching(NSNT_FAULT_SOURCE_CORE, 0x8000u), 0x8000u) << "an unknown fault stops the vehicle";
    EXPECT_EQ(nsnt_fault_latching(NSNT_FAULT_SOURCE_CORE, 0u), 0u);
}
