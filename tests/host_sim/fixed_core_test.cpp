// fixed_core_test.cpp - the fixed-point core (docs/fixed-point.md) in closed
// loop: EA, EB, EC in ideal mode against the float core, and its
// configuration checks through the control task.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "nsnt/sim/run/runner.hpp"
#include "nsnt/sim/scenario.hpp"
#include "paper_scenario.hpp"

extern "C" {
#include "nsnt/control_task.h"
#include "nsnt/hal_host.h"
}

namespace {

using namespace nsnt::sim;

Scenario load(const std::string &name) {
    return nsnt_test::load_paper_scenario(name);
}

RunResult run_ideal(const Scenario &s, nsnt_core_t core) {
    RunOptions o;
    o.mode = Mode::ideal;
    o.core = core;
    o.keep_samples = true;
    return run(s, o);
}

// Ideal mode, after the transient (t >= duration / 2, the window of the
// paper's figures): the fixed core's guidance point stays within 1 mm of the
// float core's, period by period.
class IdealAgainstFloat : public ::testing::TestWithParam<const char *> {};

INSTANTIATE_TEST_SUITE_P(Experiments, IdealAgainstFloat, ::testing::Values("EA", "EB", "EC"),
                         [](const ::testing::TestParamInfo<const char *> &info) { return std::string(info.param); });

TEST_P(IdealAgainstFloat, GuidancePointWithinOneMillimetreAfterTheTransient) {
    const Scenario s = load(std::string(GetParam()) + ".yaml");
    const RunResult f = run_ideal(s, NSNT_CORE_FLOAT);
    const RunResult q = run_ideal(s, NSNT_CORE_FIXED);
    ASSERT_TRUE(f.completed);
    ASSERT_TRUE(q.completed);
    EXPECT_EQ(q.core, NSNT_CORE_FIXED);
    ASSERT_EQ(f.samples.size(), q.samples.size());
    const double from_s = 0.5 * s.duration_s;
    double max_diff_m = 0.0;
    double max_diff_all_m = 0.0;
    for (std::size_t k = 0; k < f.samples.size(); ++k) {
        const double d =
            std::hypot(f.samples[k].q_N.x_m - q.samples[k].q_N.x_m, f.samples[k].q_N.y_m - q.samples[k].q_N.y_m);
        max_diff_all_m = std::max(max_diff_all_m, d);
        if (f.samples[k].t_s >= from_s) {
            max_diff_m = std::max(max_diff_m, d);
        }
    }
    std::printf("[ figures ] %s ideal: |p_fixed - p_float| max %.4f mm for t >= %.0f s (%.3f mm over the whole run); "
                "steady max error float %.4f mm, fixed %.4f mm; final float %.4f mm, fixed %.4f mm\n",
                GetParam(), max_diff_m * 1e3, from_s, max_diff_all_m * 1e3, f.metrics.position_max_steady_m * 1e3,
                q.metrics.position_max_steady_m * 1e3, f.metrics.position_final_m * 1e3,
                q.metrics.position_final_m * 1e3);
    EXPECT_LT(max_diff_m, 1.0e-3);
    EXPECT_EQ(q.metrics.fault_periods, 0);
    EXPECT_EQ(q.metrics.verdict, f.metrics.verdict);
}

// The control task refuses a configuration the fixed formats cannot hold,
// naming the part, and keeps its core.
TEST(FixedCoreTask, RefusesWhatTheFormatsCannotHoldAndNamesTheTrailer) {
    const Scenario s = load("EA.yaml");
    nsnt_controller_cfg_t cfg = controller_cfg(s);
    cfg.model.Lh_m[1] = 1.0e-5f; // L / Lh = 22900: fits float, not Q16.16's 32768 for 1 / Lh = 1e5
    nsnt_hal_host_reset();
    static nsnt_control_task_t task;
    ASSERT_EQ(nsnt_control_task_init(&task, &cfg).status, NSNT_OK);
    const nsnt_check_t c = nsnt_control_task_use_core(&task, NSNT_CORE_FIXED);
    EXPECT_EQ(c.status, NSNT_ERR_Q_RANGE);
    EXPECT_EQ(c.trailer_index, 2u);
    EXPECT_EQ(task.core, NSNT_CORE_FLOAT);
    EXPECT_EQ(nsnt_control_task_use_core(&task, static_cast<nsnt_core_t>(7)).status, NSNT_ERR_CORE_UNAVAILABLE);
    cfg = controller_cfg(s);
    ASSERT_EQ(nsnt_control_task_init(&task, &cfg).status, NSNT_OK);
    EXPECT_EQ(nsnt_control_task_use_core(&task, NSNT_CORE_FIXED).status, NSNT_OK);
    EXPECT_EQ(task.core, NSNT_CORE_FIXED);
}

// One period of EA's task on the given core, from pose (x, y) with bent joints.
static nsnt_status_t far_step(const nsnt_controller_cfg_t &cfg, nsnt_core_t core, nsnt_control_task_t *task, float x_m,
                              float y_m) {
    nsnt_hal_host_reset();
    EXPECT_EQ(nsnt_control_task_init(task, &cfg).status, NSNT_OK);
    EXPECT_EQ(nsnt_control_task_use_core(task, core).status, NSNT_OK);
    const float beta[3] = {0.3f, 0.3f, 0.3f};
    nsnt_hal_host_set_joint_angles(beta, 3, 1);
    const nsnt_pose_t far{0.0f, x_m, y_m};
    nsnt_hal_host_set_guidance_pose(&far, 1);
    nsnt_hal_host_set_time_us(0u);
    return nsnt_control_task_step(task);
}

// A gain near 1e3 per stage takes u_0 far beyond Q16.16: the fixed core
// scales it before narrowing, to the float core's wheel-limited command.
TEST(FixedCoreTask, AU0BeyondQ16IsScaledLikeTheFloatCore) {
    const Scenario s = load("EA.yaml");
    nsnt_controller_cfg_t cfg = controller_cfg(s);
    cfg.model.Lh_m[0] = 2.0e-4f;
    cfg.model.Lh_m[1] = 2.0e-4f;
    static nsnt_control_task_t fl;
    static nsnt_control_task_t fx;
    ASSERT_EQ(far_step(cfg, NSNT_CORE_FLOAT, &fl, 1.0f, -1.0f), NSNT_OK);
    ASSERT_EQ(far_step(cfg, NSNT_CORE_FIXED, &fx, 1.0f, -1.0f), NSNT_OK);
    EXPECT_GT(std::fabs(fl.telemetry.u0_raw.omega_radps), 32768.0f); // beyond Q16.16
    EXPECT_GT(fl.telemetry.scale, 1.0f);
    EXPECT_NEAR(fx.telemetry.wheel_right_radps, fl.telemetry.wheel_right_radps, 1.0e-3);
    EXPECT_NEAR(fx.telemetry.wheel_left_radps, fl.telemetry.wheel_left_radps, 1.0e-3);
    EXPECT_NEAR(fx.telemetry.u0_cmd.omega_radps, fl.telemetry.u0_cmd.omega_radps, 1.0e-3);
    EXPECT_NEAR(fx.telemetry.u0_cmd.v_mps, fl.telemetry.u0_cmd.v_mps, 1.0e-3);
}

// A Phi beyond Q8.24 (a heading gain of 1e3 on a 141 m error) saturates the
// fixed core: the command is zero, finite, and flagged, never a wrapped number.
TEST(FixedCoreTask, SaturationEndsInAZeroCommandAndAFault) {
    const Scenario s = load("EA.yaml");
    nsnt_controller_cfg_t cfg = controller_cfg(s);
    cfg.outer.samson.xi = 1000.0f;
    static nsnt_control_task_t task;
    const nsnt_status_t st = far_step(cfg, NSNT_CORE_FIXED, &task, 100.0f, -100.0f);
    EXPECT_EQ(st, NSNT_ERR_Q_SATURATED);
    EXPECT_NE(task.telemetry.faults & NSNT_FAULT_NONFINITE_CMD, 0u);
    EXPECT_TRUE(std::isfinite(task.telemetry.wheel_right_radps));
    EXPECT_FLOAT_EQ(task.telemetry.wheel_right_radps, 0.0f);
    EXPECT_FLOAT_EQ(task.telemetry.wheel_left_radps, 0.0f);
}

} // namespace
