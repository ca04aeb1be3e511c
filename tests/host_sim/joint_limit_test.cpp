// joint_limit_test.cpp - the joint limit in closed loop (realistic mode): EB
// driven forward is a jackknife (forward motion with Lh > 0 breaks the S-P
// condition (18)); without a limit the joints wind far past a quarter turn,
// with vehicle.trailers[i].joint_limit the firmware raises
// NSNT_FAULT_JOINT_LIMIT at the limit and the fast loop's controlled stop
// brings the wheels to rest with the joints close to it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "nsnt/sim/run/runner.hpp"
#include "nsnt/sim/scenario.hpp"

extern "C" {
#include "nsnt/fast_loop.h"
#include "nsnt/telemetry.h"
}

namespace {

using namespace nsnt::sim;

constexpr double kLimitRad = 1.2;

// EB driven forward for 40 s: the trailers jackknife.
Scenario forward_eb() {
    const ParseResult p = load_scenario(std::string(NSNT_SCENARIO_DIR) + "/EB.yaml");
    if (!p.ok()) {
        ADD_FAILURE() << p.error.str();
        return {};
    }
    Scenario s = *p.scenario;
    s.reference.direction = NSNT_DIR_FORWARD;
    s.duration_s = 40.0;
    s.steady_from_s = 20.0;
    return s;
}

RunResult run_kept(const Scenario &s) {
    RunOptions o;
    o.mode = Mode::realistic;
    o.keep_samples = true;
    return run(s, o);
}

// Returns the largest true |beta_i| over the run.
double max_joint(const RunResult &r) {
    double m = 0.0;
    for (const PeriodSample &p : r.samples) {
        for (std::size_t i = 0; i < p.n_trailers; ++i) {
            m = std::max(m, std::fabs(p.beta_rad[i]));
        }
    }
    return m;
}

// Returns EA.yaml with the text from replaced by to.
std::string ea_with(const std::string &from, const std::string &to) {
    std::ifstream f(std::string(NSNT_SCENARIO_DIR) + "/EA.yaml");
    std::ostringstream text;
    text << f.rdbuf();
    std::string s = text.str();
    const std::size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) {
        s.replace(at, from.size(), to);
    }
    return s;
}

constexpr const char *kThirdTrailer = "- {L: 0.229, Lh: 0.032}";

} // namespace

TEST(JointLimit, TheScenarioKeyReachesTheControllerConfiguration) {
    const ParseResult p =
        parse_scenario(ea_with(kThirdTrailer, "- {L: 0.229, Lh: 0.032, joint_limit: 1.25}"), "j.yaml");
    ASSERT_TRUE(p.ok()) << p.error.str();
    const nsnt_controller_cfg_t c = controller_cfg(*p.scenario);
    EXPECT_FLOAT_EQ(c.joint_limit_rad[2], 1.25f);
    EXPECT_FLOAT_EQ(c.joint_limit_rad[0], 0.0f) << "optional: no limit";
    const ParseResult pi =
        parse_scenario(ea_with(kThirdTrailer, "- {L: 0.229, Lh: 0.032, joint_limit: 3.141592653589793}"), "j.yaml");
    EXPECT_TRUE(pi.ok()) << "pi itself is allowed: " << pi.error.str();
}

TEST(JointLimit, AJointLimitOutsideZeroToPiIsRefusedNamingTheKey) {
    for (const char *bad : {"0", "-0.5", "3.2"}) {
        const ParseResult p = parse_scenario(
            ea_with(kThirdTrailer, std::string("- {L: 0.229, Lh: 0.032, joint_limit: ") + bad + "}"), "j.yaml");
        ASSERT_FALSE(p.ok()) << bad;
        EXPECT_EQ(p.error.key, "vehicle.trailers[2].joint_limit") << bad;
        EXPECT_NE(p.error.str().find("(0, pi]"), std::string::npos) << p.error.str();
    }
}

TEST(JointLimit, OnlyTheVehicleHasJointLimits) {
    const ParseResult p = parse_scenario(ea_with("  # no model: the controller uses the exact vehicle",
                                                 "  model: {trailers: [{L: 0.229, Lh: 0.048}, {L: 0.229, Lh: 0.048}, "
                                                 "{L: 0.229, Lh: 0.032, joint_limit: 1.0}]}\n"
                                                 "  # no model: the controller uses the exact vehicle"),
                                         "j.yaml");
    ASSERT_FALSE(p.ok());
    EXPECT_NE(p.error.key.find("controller.model.trailers[2]"), std::string::npos) << p.error.str();
}

TEST(JointLimit, WithoutALimitForwardEbWindsPastIt) {
    const RunResult r = run_kept(forward_eb());
    ASSERT_FALSE(r.samples.empty()) << r.stop_reason;
    const double m = max_joint(r);
    std::printf("[ figures ] forward EB without a joint limit: max |beta| = %.2f rad\n", m);
    EXPECT_GT(m, 2.0 * kLimitRad) << "the scenario must jackknife for the limit test to mean anything";
    for (const PeriodSample &p : r.samples) {
        ASSERT_EQ(p.faults & NSNT_FAULT_JOINT_LIMIT, 0u) << "no limit configured, t = " << p.t_s;
    }
}

TEST(JointLimit, AtTheLimitTheFastLoopStopsTheVehicle) {
    Scenario s = forward_eb();
    for (Trailer &t : s.vehicle) {
        t.joint_limit_rad = kLimitRad;
    }
    const RunResult r = run_kept(s);
    ASSERT_FALSE(r.samples.empty()) << r.stop_reason;
    const auto first = std::find_if(r.samples.begin(), r.samples.end(),
                                    [](const PeriodSample &p) { return (p.faults & NSNT_FAULT_JOINT_LIMIT) != 0u; });
    ASSERT_NE(first, r.samples.end()) << "the limit was never reached";
    // Raised at the limit, not before: the measured angle that tripped it is at the limit.
    double at_trip = 0.0;
    for (std::size_t i = 0; i < first->n_trailers; ++i) {
        at_trip = std::max(at_trip, std::fabs(first->beta_meas_rad[i]));
    }
    EXPECT_GE(at_trip, kLimitRad - 1e-6);
    EXPECT_EQ(first->status, NSNT_ERR_JOINT_LIMIT);
    // After the stop ramp (1 s) and a margin of 0.5 s, the drives are cut and the wheels rest.
    const double ramp_s = s.realistic.estimator.stop_ramp_s;
    const double trip_s = first->t_s;
    double beta_after = 0.0;
    for (const PeriodSample &p : r.samples) {
        if (p.t_s < trip_s + ramp_s + 0.5) {
            continue;
        }
        EXPECT_NEAR(p.drive_factor, 0.0, 1e-12) << "drives cut, t = " << p.t_s;
        EXPECT_LT(std::fabs(p.wheel_true_right_radps) + std::fabs(p.wheel_true_left_radps), 1e-3)
            << "wheels at rest, t = " << p.t_s;
        for (std::size_t i = 0; i < p.n_trailers; ++i) {
            beta_after = std::max(beta_after, std::fabs(p.beta_rad[i]));
        }
    }
    std::printf("[ figures ] forward EB with joint_limit %.2f rad: tripped at t = %.2f s, "
                "|beta| at rest %.3f rad\n",
                kLimitRad, trip_s, beta_after);
    // The joint turns on during the 1 s ramp: 0.53 rad beyond the limit
    // measured; bound with a 50 % margin, short of the 2.73 rad of the run
    // without a limit.
    EXPECT_LT(beta_after, kLimitRad + 0.8) << "the stop held the joint near its limit";
}
