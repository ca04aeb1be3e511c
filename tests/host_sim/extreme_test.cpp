// extreme_test.cpp - scenarios with their parameters at the edges of the
// plausible ranges (host_sim/src/scenario_ranges.hpp) are accepted, and a run
// of each, in both modes, either completes with only finite values in its
// trace or ends with the diverging-plant verdict; just beyond an edge is
// refused at its key. The conversions a diverging run reaches (encoder counts,
// the run's stop) are defined for any input.
#include "nsnt/sim/io/trace_writer.hpp"
#include "nsnt/sim/run/runner.hpp"
#include "nsnt/sim/scenario.hpp"
#include "nsnt/sim/sensors/encoders.hpp"

#include "run_book.hpp"
#include "saturate.hpp"
#include "scenario_ranges.hpp"

extern "C" {
#include "nsnt/config.h"
}

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace nsnt::sim;
using detail::Range;

// Returns value as YAML text that reads back to the same double.
std::string num(double value) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, value);
    return std::string(text, end.ptr);
}

// Returns the lower edge of range: lo, or for an open lower bound a value
// nine orders of magnitude below hi (the smallest value a user would write).
double low(const Range &r) {
    return r.lo_open ? r.lo + 1e-9 * (r.hi - r.lo) : r.lo;
}

// Returns the upper edge of range.
double high(const Range &r) {
    return r.hi;
}

// Returns "[{L: l, Lh: lh}, ...]" with n entries.
std::string trailers(int n, double l, double lh) {
    std::string list = "[";
    for (int i = 0; i < n; ++i) {
        list += (i ? ", " : "") + std::string("{L: ") + num(l) + ", Lh: " + num(lh) + "}";
    }
    return list + "]";
}

// Returns a list of n copies of value.
std::string repeated(int n, double value) {
    std::string list = "[";
    for (int i = 0; i < n; ++i) {
        list += (i ? ", " : "") + num(value);
    }
    return list + "]";
}

// One extreme scenario: its name and the sections that put parameters at edges.
struct Case {
    std::string name;
    std::string text;
};

// Returns a scenario whose vehicle, controller and reference are given, one second long.
std::string scenario(const std::string &name, const std::string &vehicle, const std::string &controller,
                     const std::string &reference, const std::string &rest = "") {
    return "name: " + name + "\nduration: 10.0\nvehicle:\n" + vehicle + "controller:\n" + controller +
           "reference: " + reference + "\n" + rest;
}

const std::string kSamson = "  outer_loop: {law: samson}\n";
const std::string kEaVehicle = "  trailers: [{L: 0.229, Lh: 0.048}, {L: 0.229, Lh: 0.048}, {L: 0.229, Lh: 0.032}]\n";
const std::string kEaReference =
    "{kind: lissajous, ax: 0.4, ay: 0.3, wx: 0.1, wy: 0.15, px: 1.5707963267948966, direction: backward}";

// Returns a scenario of NSNT_MAX_TRAILERS trailers whose lengths, offsets and
// tractor sit at the upper edges of their ranges (upper) or the lower ones;
// the wheel speed limit and the initial joint angles take the other edge.
std::string geometry_case(const std::string &name, bool upper) {
    using namespace detail;
    const auto e = [upper](const Range &r) {
        return upper ? high(r) : low(r);
    };
    const auto other = [upper](const Range &r) {
        return upper ? low(r) : high(r);
    };
    const int n = NSNT_MAX_TRAILERS;
    return scenario(name,
                    "  trailers: " + trailers(n, e(kVehicleLengthM), e(kHitchOffsetM)) +
                        "\n  tractor: {wheel_radius: " + num(e(kVehicleLengthM)) + ", track_width: " +
                        num(e(kVehicleLengthM)) + ", max_wheel_speed: " + num(other(kWheelSpeedLimitRadps)) + "}\n",
                    kSamson, kEaReference, "initial: {beta: " + repeated(n, other(kJointAngleRad)) + "}\n");
}

// Returns a scenario whose wheel loop, estimator, drives and sensors sit at
// the upper edges of their ranges (upper) or the lower ones. no_load_current
// takes the other edge: R I0 must stay below the nominal voltage.
std::string drives_case(const std::string &name, bool upper) {
    using namespace detail;
    const auto e = [upper](const Range &r) {
        return num(upper ? high(r) : low(r));
    };
    const std::string controller =
        kSamson + "  wheel_loop: {kp: " + e(kWheelKpVperRadps) + ", ki: " + e(kWheelKiVperRad) +
        "}\n  estimator: {gate_position: " + e(kGatePositionM) + ", gate_heading: " + e(kGateHeadingRad) +
        ", gate_growth: " + e(kGateGrowthMps) + ", silence_timeout: " + e(kEstimatorTimeS) +
        ", stop_ramp: " + e(kEstimatorTimeS) + "}\n";
    const std::string drives = "drives:\n  motor: {resistance: " + e(kResistanceOhm) +
                               ", inductance: " + e(kInductanceH) + ", torque_constant: " + e(kTorqueConstantNmpA) +
                               ", rotor_inertia: " + e(kRotorInertiaKgm2) +
                               ", no_load_current: " + num(upper ? low(kNoLoadCurrentA) : high(kNoLoadCurrentA)) +
                               ", nominal_voltage: " + e(kVoltageV) + "}\n  gearbox: {ratio: " + e(kGearRatio) +
                               ", efficiency: " + e(kGearEfficiency) + ", inertia: " + e(kGearInertiaKgm2) +
                               "}\n  load: {mass: " + e(kMassKg) + ", rolling_resistance: " + (upper ? "1" : "0") +
                               ", wheel_inertia: " + e(kWheelInertiaKgm2) + "}\n  supply_voltage: " + e(kVoltageV) +
                               "\n  current_limit: " + e(kCurrentLimitA) + "\n";
    // The camera: at the fast loop's rate with every frame an outlier, or at its slowest, exact and on time.
    const std::string sensors =
        upper ? "sensors:\n  wheel_encoder: {counts_per_rev: 1000000000}\n"
                "  joint_encoder: {bits: 24, offsets: [0.5, -0.5, 0.5]}\n  camera: {rate_hz: 1000, sigma_position: " +
                    e(kCameraSigmaM) + ", sigma_heading: " + e(kCameraSigmaRad) +
                    ", outlier_probability: 1, outlier_magnitude: " + e(kOutlierMagnitudeM) +
                    ", outlier_heading: " + num(kPi) + "}\n"
              : "sensors:\n  wheel_encoder: {counts_per_rev: 1}\n  joint_encoder: {bits: 1}\n  camera: {rate_hz: " +
                    num(kMinCameraRateHz) + ", latency: 0, jitter: 0, sigma_position: " + e(kCameraSigmaM) +
                    ", sigma_heading: " + e(kCameraSigmaRad) + "}\n";
    return scenario(name, kEaVehicle, controller, kEaReference, drives + sensors);
}

// Returns the extreme cases; every value written here is an edge of its range.
std::vector<Case> cases() {
    using namespace detail;
    const double two_pi = high(kAngleRad);
    std::vector<Case> out;
    out.push_back({"geometry_small", geometry_case("geometry_small", false)});
    out.push_back({"geometry_large", geometry_case("geometry_large", true)});
    // The shortest offsets on the longest trailers, as far as the chain's gain allows:
    // 5e4 * 5e4 * 397 = 9.9e11 <= kMaxChainGain.
    out.push_back({"chain_gain_at_limit",
                   scenario("chain_gain_at_limit",
                            "  trailers: [{L: " + num(high(kVehicleLengthM)) + ", Lh: " + num(-low(kHitchOffsetM)) +
                                "}, {L: " + num(high(kVehicleLengthM)) + ", Lh: " + num(low(kHitchOffsetM)) +
                                "}, {L: " + num(high(kVehicleLengthM)) + ", Lh: 0.126}]\n",
                            kSamson, kEaReference)});
    out.push_back(
        {"reference_far_and_fast",
         scenario("reference_far_and_fast", kEaVehicle,
                  "  outer_loop: {law: samson, k0: " + num(high(kGainK0Pm2)) + ", xi: " + num(high(kGainXi)) + "}\n",
                  "{kind: lissajous, ax: " + num(high(kAmplitudeM)) + ", ay: " + num(high(kAmplitudeM)) +
                      ", wx: " + num(high(kPathFrequencyRadps)) + ", wy: " + num(low(kPathFrequencyRadps)) +
                      ", px: " + num(two_pi) + ", py: " + num(-two_pi) + ", cx: " + num(high(kPositionM)) +
                      ", cy: " + num(low(kPositionM)) + ", direction: backward}",
                  "initial: {pose_offset: {theta: " + num(-two_pi) + ", x: " + num(high(kPositionM)) +
                      ", y: " + num(low(kPositionM)) + "}}\n")});
    out.push_back({"line_fast_kanayama_high",
                   scenario("line_fast_kanayama_high", kEaVehicle,
                            "  outer_loop: {law: kanayama, kx: " + num(high(kGainKxPs)) +
                                ", ky: " + num(high(kGainKyPm2)) + ", ktheta: " + num(high(kGainKthetaPm)) + "}\n",
                            "{kind: line, x0: " + num(low(kPositionM)) + ", y0: " + num(high(kPositionM)) +
                                ", heading: " + num(two_pi) + ", speed: " + num(high(kPathSpeedMps)) +
                                ", direction: backward}")});
    out.push_back({"line_slow_kanayama_low",
                   scenario("line_slow_kanayama_low", kEaVehicle,
                            "  outer_loop: {law: kanayama, kx: " + num(low(kGainKxPs)) +
                                ", ky: " + num(low(kGainKyPm2)) + ", ktheta: " + num(low(kGainKthetaPm)) + "}\n",
                            "{kind: line, speed: 0.001, heading: " + num(-two_pi) + ", direction: backward}")});
    out.push_back({"drives_low", drives_case("drives_low", false)});
    out.push_back({"drives_high", drives_case("drives_high", true)});
    return out;
}

// Returns the cells of the csv file at path that do not read as a finite number ("" when none).
std::string non_finite_cells(const std::string &path, long &rows) {
    std::ifstream in(path);
    std::string line, bad;
    rows = 0;
    std::getline(in, line); // header
    while (std::getline(in, line)) {
        ++rows;
        std::stringstream cells(line);
        std::string cell;
        while (std::getline(cells, cell, ',')) {
            double value = 0.0;
            const auto [ptr, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
            const bool number = ec == std::errc() && ptr == cell.data() + cell.size();
            if ((!number || !std::isfinite(value)) && bad.size() < 200) {
                bad += "row " + std::to_string(rows) + ": '" + cell + "' ";
            }
        }
    }
    return bad;
}

class Extreme : public ::testing::TestWithParam<std::tuple<Case, Mode>> {};

TEST_P(Extreme, RunsFiniteOrEndsWithTheDivergenceVerdict) {
    const Case &c = std::get<0>(GetParam());
    const Mode mode = std::get<1>(GetParam());
    const ParseResult parsed = parse_scenario(c.text, c.name + ".yaml");
    ASSERT_TRUE(parsed.ok()) << "an edge of a range was refused: " << parsed.error.str() << "\n" << c.text;

    const std::string dir = testing::TempDir() + "extreme_" + c.name + "_" + mode_name(mode);
    std::filesystem::create_directories(dir);
    const std::string trace_path = dir + "/trace.csv";
    TraceWriter trace;
    std::string error;
    ASSERT_TRUE(trace.open(trace_path, parsed.scenario->vehicle.size(), error, mode == Mode::realistic)) << error;
    RunOptions options;
    options.mode = mode;
    options.observer = &trace;
    const RunResult result = run(*parsed.scenario, options);
    ASSERT_TRUE(trace.close(error)) << error;

    ASSERT_GT(result.periods, 0) << "the firmware refused it: " << result.stop_reason;
    if (!result.completed) {
        EXPECT_EQ(result.stop_reason.rfind("the plant diverged at t = ", 0), 0u) << result.stop_reason;
        EXPECT_EQ(result.metrics.verdict, Verdict::poor);
        EXPECT_EQ(result.metrics.verdict_reason, result.stop_reason);
    } else {
        EXPECT_EQ(result.periods, period_count(*parsed.scenario));
    }
    long rows = 0;
    EXPECT_EQ(non_finite_cells(trace_path, rows), "") << c.name;
    EXPECT_EQ(rows, result.periods);
    std::printf("[ %s %s: %ld periods, %s ]\n", c.name.c_str(), mode_name(mode), result.periods,
                result.completed ? "completed" : result.stop_reason.c_str());
}

INSTANTIATE_TEST_SUITE_P(Edges, Extreme,
                         ::testing::Combine(::testing::ValuesIn(cases()),
                                            ::testing::Values(Mode::ideal, Mode::realistic)),
                         [](const ::testing::TestParamInfo<std::tuple<Case, Mode>> &info) {
                             return std::get<0>(info.param).name + "_" + mode_name(std::get<1>(info.param));
                         });

// A scenario with one key set to value (under the path's map), the rest of the EA-like base.
std::string with(const std::string &section) {
    return scenario("beyond", kEaVehicle, kSamson, kEaReference, section);
}

TEST(Beyond, JustPastAnEdgeIsRefusedAtItsKey) {
    using namespace detail;
    struct Probe {
        std::string text;
        std::string key;
    };
    const double past_hi = 1.0 + 1e-9;
    const std::vector<Probe> probes = {
        {scenario("b", "  trailers: [{L: " + num(kVehicleLengthM.hi * past_hi) + ", Lh: 0.05}]\n", kSamson,
                  kEaReference),
         "vehicle.trailers[0].L"},
        {scenario("b", "  trailers: [{L: 0.2, Lh: " + num(kHitchOffsetM.lo / past_hi) + "}]\n", kSamson, kEaReference),
         "vehicle.trailers[0].Lh"},
        {scenario("b", "  trailers: [{L: 0.2, Lh: 0.05}]\n  tractor: {wheel_radius: 1e-30}\n", kSamson, kEaReference),
         "vehicle.tractor.wheel_radius"},
        {with("initial: {pose_offset: {x: 3e38}}\n"), "initial.pose_offset.x"},
        {scenario("b", kEaVehicle, kSamson,
                  "{kind: lissajous, ax: 1e30, ay: 0.3, wx: 0.1, wy: 0.15, direction: backward}"),
         "reference.ax"},
        {with("drives: {motor: {torque_constant: 1e-9}}\n"), "drives.motor.torque_constant"},
        {scenario("b", "  trailers: [{L: 50, Lh: 0.001}, {L: 50, Lh: 0.001}, {L: 50, Lh: 0.12}]\n", kSamson,
                  kEaReference),
         "vehicle.trailers"},
        {with("drives: {motor: {rotor_inertia: 1e30}}\n"), "drives.motor.rotor_inertia"},
        {with("initial: {beta: [0, 0, " + num(kJointAngleRad.hi * past_hi) + "]}\n"), "initial.beta[2]"},
        {with("sensors: {camera: {rate_hz: " + num(kMinCameraRateHz / past_hi) + "}}\n"), "sensors.camera.rate_hz"},
        {with("drives: {gearbox: {efficiency: " + num(kGearEfficiency.lo / past_hi) + "}}\n"),
         "drives.gearbox.efficiency"},
    };
    for (const Probe &p : probes) {
        const ParseResult r = parse_scenario(p.text, "beyond.yaml");
        ASSERT_FALSE(r.ok()) << p.key << " accepted:\n" << p.text;
        EXPECT_EQ(r.error.key, p.key) << r.error.str();
        EXPECT_GT(r.error.line, 0) << r.error.str();
        const bool range = r.error.message.find("must lie in ") != std::string::npos;
        const bool gain = r.error.message.find("the chain's gain") != std::string::npos;
        EXPECT_TRUE(range || gain) << r.error.str();
    }
}

TEST(Divergence, APlantStateBeyondTheLimitStopsTheRunNamingTheEntry) {
    const ParseResult parsed = parse_scenario(with(""), "d.yaml");
    ASSERT_TRUE(parsed.ok()) << parsed.error.str();
    const Scenario &s = *parsed.scenario;
    RunOptions options;
    RunResult result;
    result.completed = true;
    detail::RunBook book(s, options, result);
    Plant plant(s.vehicle, s.rate_hz);
    plant.reset(std::vector<double>(3, 0.0), Pose{0.0, 0.0, 0.0});
    EXPECT_FALSE(book.stopped_diverged(plant, 0.5));
    EXPECT_TRUE(result.completed);

    plant.reset(std::vector<double>(3, 0.0), Pose{0.0, 2.0 * detail::kDivergedStateMax, 0.0});
    EXPECT_TRUE(book.stopped_diverged(plant, 0.5));
    EXPECT_FALSE(result.completed);
    EXPECT_EQ(result.stop_reason.rfind("the plant diverged at t = 0.5 s: x_N = 2e+12 m", 0), 0u) << result.stop_reason;

    result.completed = true;
    plant.reset({0.0, std::numeric_limits<double>::quiet_NaN(), 0.0}, Pose{0.0, 0.0, 0.0});
    EXPECT_TRUE(book.stopped_diverged(plant, 0.25));
    EXPECT_EQ(result.stop_reason.rfind("the plant diverged at t = 0.25 s: beta_2 = nan rad", 0), 0u)
        << result.stop_reason;
}

TEST(Saturation, EncoderCountsAreDefinedForAnyAngle) {
    const WheelEncoder encoder(94000);
    const std::int64_t max = detail::kSaturatedCountMax;
    EXPECT_EQ(encoder.count(1e300), max);
    EXPECT_EQ(encoder.count(-1e300), -max);
    EXPECT_EQ(encoder.count(std::numeric_limits<double>::infinity()), max);
    EXPECT_EQ(encoder.count(-std::numeric_limits<double>::infinity()), -max);
    EXPECT_EQ(encoder.count(std::numeric_limits<double>::quiet_NaN()), 0);
    // In range the count is the floor: one count is 2 pi / 94000 rad.
    EXPECT_EQ(encoder.count(1.5 * encoder.rad_per_count()), 1);
    EXPECT_EQ(encoder.count(-0.5 * encoder.rad_per_count()), -1);
    // The difference of the two extreme counts fits an int64.
    EXPECT_GT(encoder.count(1e300) - encoder.count(-1e300), 0);
}

} // namespace
