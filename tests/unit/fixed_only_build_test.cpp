// fixed_only_build_test.cpp - the core built with NSNT_WITH_FLOAT_CORE=0 (an
// integer-only part): tasks and fast loops start on the fixed core, init
// refuses what its formats cannot hold, and the float core is unavailable.
#include <gtest/gtest.h>

#include <cmath>

extern "C" {
#include "nsnt/control_task.h"
#include "nsnt/fast_loop.h"
#include "nsnt/hal_host.h"
}

static_assert(NSNT_WITH_FLOAT_CORE == 0, "this test is built without the float core");

namespace {

// EA's vehicle, law and reference (scenarios/EA.yaml).
nsnt_controller_cfg_t ea_cfg()
{
    nsnt_controller_cfg_t c{};
    c.model.n_trailers = 3;
    const float Lh[3] = {0.048f, 0.048f, 0.032f};
    for (int i = 0; i < 3; ++i) {
        c.model.L_m[i] = 0.229f;
        c.model.Lh_m[i] = Lh[i];
    }
    c.tractor = {0.05f, 0.3f, 10.0f};
    c.outer.law = NSNT_LAW_SAMSON;
    c.outer.samson = {90.0f, 1.0f};
    c.reference.kind = NSNT_REF_LISSAJOUS;
    c.reference.direction = NSNT_DIR_BACKWARD;
    c.reference.lissajous = {0.4f, 0.3f, 0.1f, 0.15f, 0.0f, 0.0f, 0.0f, 0.0f};
    c.rate_hz = 100.0f;
    return c;
}

TEST(FixedOnlyBuild, TheTaskStartsOnTheFixedCoreAndCommands)
{
    static nsnt_control_task_t task;
    const nsnt_controller_cfg_t cfg = ea_cfg();
    nsnt_hal_host_reset();
    ASSERT_EQ(nsnt_control_task_init(&task, &cfg).status, NSNT_OK);
    EXPECT_EQ(task.core, NSNT_CORE_FIXED);
    EXPECT_EQ(nsnt_control_task_use_core(&task, NSNT_CORE_FLOAT).status, NSNT_ERR_CORE_UNAVAILABLE);
    EXPECT_EQ(task.core, NSNT_CORE_FIXED);
    const float beta[3] = {0.0f, 0.0f, 0.0f};
    nsnt_hal_host_set_joint_angles(beta, 3, 1);
    const nsnt_pose_t q{3.2f, 0.05f, -0.05f}; // near EA's start, backward
    nsnt_hal_host_set_guidance_pose(&q, 1);
    nsnt_hal_host_set_time_us(0u);
    EXPECT_EQ(nsnt_control_task_step(&task), NSNT_OK);
    EXPECT_TRUE(std::isfinite(task.telemetry.wheel_right_radps));
    EXPECT_GT(std::fabs(task.telemetry.wheel_right_radps) + std::fabs(task.telemetry.wheel_left_radps), 0.0f)
        << "a tracking command";
}

TEST(FixedOnlyBuild, InitRefusesWhatTheFormatsCannotHold)
{
    static nsnt_control_task_t task;
    nsnt_controller_cfg_t cfg = ea_cfg();
    cfg.model.Lh_m[2] = 1.0e-5f; // 1 / Lh = 1e5: beyond Q16.16
    const nsnt_check_t c = nsnt_control_task_init(&task, &cfg);
    EXPECT_EQ(c.status, NSNT_ERR_Q_RANGE);
    EXPECT_EQ(c.trailer_index, 3u);
    EXPECT_EQ(task.initialised, 0);
}

TEST(FixedOnlyBuild, TheFastLoopRunsTheFixedPiOrStaysCut)
{
    static nsnt_fast_loop_t fl;
    nsnt_fast_loop_cfg_t cfg{};
    cfg.pi = {4.0f, 330.0f, 24.0f, 0.001f};
    cfg.stop_ramp_s = 1.0f;
    nsnt_fast_loop_init(&fl, &cfg);
    EXPECT_EQ(fl.core, NSNT_CORE_FIXED);
    nsnt_fast_loop_in_t in{};
    in.setpoint_right_radps = 2.0f;
    in.measured_right_radps = 1.0f;
    const nsnt_fast_loop_out_t out = nsnt_fast_loop_step(&fl, &in);
    EXPECT_EQ(out.drives_enabled, 1);
    EXPECT_NEAR(out.voltage_right_V, 4.0f * 1.0f + 330.0f * 1.0f * 0.001f, 1e-4f);
    cfg.pi.ki_V_per_rad = 1000.0f; // ki dt = 1: beyond Q0.32
    nsnt_fast_loop_init(&fl, &cfg);
    EXPECT_EQ(nsnt_fast_loop_step(&fl, &in).drives_enabled, 0) << "no PI to run: the drives stay cut";
}

} // namespace
