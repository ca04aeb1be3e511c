// control_task_test.cpp - the 100 Hz task behind the host HAL backend: config
// errors, one period end to end, and bad sensor input -> zero command and a
// fault, never a non-finite command.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

extern "C" {
#include "nsnt/control_task.h"
#include "nsnt/fast_loop.h"
#include "nsnt/hal_host.h"
#include "nsnt/mathf.h"
#include "nsnt_ea_scenario.h"
}

namespace {

// EA's controller (scenarios/EA.yaml, generated at build time).
nsnt_controller_cfg_t ea_cfg()
{
    return nsnt_ea_controller;
}

class ControlTask : public ::testing::Test {
protected:
    void SetUp() override { nsnt_hal_host_reset(); }

    void feed(const float *beta, const nsnt_pose_t &q, int16_t valid = 1)
    {
        nsnt_hal_host_set_joint_angles(beta, 3, valid);
        nsnt_hal_host_set_guidance_pose(&q, valid);
    }

    nsnt_control_task_t task_{};
};

TEST_F(ControlTask, InitRejectsAModelThatBreaksA1AndNamesTheTrailer)
{
    nsnt_controller_cfg_t c = ea_cfg();
    c.model.Lh_m[2] = 0.0f;
    const nsnt_check_t r = nsnt_control_task_init(&task_, &c);
    EXPECT_EQ(r.status, NSNT_ERR_A1_ZERO_OFFSET);
    EXPECT_EQ(r.trailer_index, 3u);
    // An uninitialised task commands a standstill and says why.
    EXPECT_EQ(nsnt_control_task_step(&task_), NSNT_ERR_NOT_INITIALISED);
    float r_cmd = 1, l_cmd = 1;
    nsnt_hal_host_wheel_command(&r_cmd, &l_cmd);
    EXPECT_FLOAT_EQ(r_cmd, 0.0f);
    EXPECT_FLOAT_EQ(l_cmd, 0.0f);
    EXPECT_NE(nsnt_hal_host_faults() & NSNT_FAULT_NOT_INIT, 0u);
}

TEST_F(ControlTask, InitReportsTheA2WarningButRuns)
{
    nsnt_controller_cfg_t c = ea_cfg();
    c.model.Lh_m[2] = -0.008f;
    const nsnt_check_t r = nsnt_control_task_init(&task_, &c);
    EXPECT_EQ(r.status, NSNT_OK);
    EXPECT_EQ(r.warnings, NSNT_WARN_A2_MIXED_SIGNS);
    c.rate_hz = 0.0f;
    EXPECT_EQ(nsnt_control_task_init(&task_, &c).status, NSNT_ERR_RATE);
}

TEST_F(ControlTask, OnePeriodReadsTheHalComputesAndWritesTheWheels)
{
    const nsnt_controller_cfg_t c = ea_cfg();
    ASSERT_EQ(nsnt_control_task_init(&task_, &c).status, NSNT_OK);
    const float beta[3] = {0.05f, -0.02f, 0.01f};
    // Off the reference so the law has work to do: q_Nr(0) = (theta0, 0, 0).
    const nsnt_pose_t q{0.0f, 0.03f, -0.02f};
    for (uint32_t k = 0; k < 3; ++k) {
        feed(beta, q);
        ASSERT_EQ(nsnt_control_task_step(&task_), NSNT_OK);
        uint32_t count = 0;
        const nsnt_telemetry_t *tm = nsnt_hal_host_last_telemetry(&count);
        EXPECT_EQ(count, k + 1);
        EXPECT_EQ(tm->step, k);
        EXPECT_NEAR(tm->t_s, 0.01 * k, 1e-6);
        float r_cmd, l_cmd;
        nsnt_hal_host_wheel_command(&r_cmd, &l_cmd);
        EXPECT_FLOAT_EQ(r_cmd, tm->wheel_right_radps);
        EXPECT_FLOAT_EQ(l_cmd, tm->wheel_left_radps);
        EXPECT_GT(std::fabs(r_cmd) + std::fabs(l_cmd), 0.0f);
        EXPECT_LE(std::fabs(r_cmd), 10.0f * (1 + 1e-6f));
        EXPECT_LE(std::fabs(l_cmd), 10.0f * (1 + 1e-6f));
        // The command is the scaled cascade output.
        EXPECT_NEAR(tm->u0_cmd.omega_radps * tm->scale, tm->u0_raw.omega_radps,
                    1e-5f * std::fabs(tm->u0_raw.omega_radps) + 1e-7f);
        EXPECT_EQ(tm->faults, NSNT_FAULT_NONE);
    }
    EXPECT_EQ(nsnt_hal_host_faults(), 0u);
}

TEST_F(ControlTask, InitFromItsOwnConfigurationRestartsWithIt)
{
    const nsnt_controller_cfg_t c = ea_cfg();
    ASSERT_EQ(nsnt_control_task_init(&task_, &c).status, NSNT_OK);
    const float beta[3] = {0.0f, 0.0f, 0.0f};
    const nsnt_pose_t q{0.0f, 0.01f, 0.0f};
    feed(beta, q);
    ASSERT_EQ(nsnt_control_task_step(&task_), NSNT_OK);
    ASSERT_EQ(task_.step, 1u);
    // cfg points into the task being reset.
    EXPECT_EQ(nsnt_control_task_init(&task_, &task_.cfg).status, NSNT_OK);
    EXPECT_EQ(task_.step, 0u);
    EXPECT_FLOAT_EQ(task_.cfg.rate_hz, c.rate_hz);
    EXPECT_EQ(task_.cfg.model.n_trailers, c.model.n_trailers);
    EXPECT_FLOAT_EQ(task_.cfg.model.L_m[2], c.model.L_m[2]);
    EXPECT_EQ(task_.cfg.reference.kind, c.reference.kind);
    EXPECT_NEAR(task_.dt_s, 1.0f / c.rate_hz, 1e-9f);
    feed(beta, q);
    EXPECT_EQ(nsnt_control_task_step(&task_), NSNT_OK);
    EXPECT_EQ(task_.telemetry.step, 0u);
}

TEST_F(ControlTask, NaNJointAngleOrMissingPoseGivesZeroCommandAndSensorFault)
{
    const nsnt_controller_cfg_t c = ea_cfg();
    ASSERT_EQ(nsnt_control_task_init(&task_, &c).status, NSNT_OK);
    const float good[3] = {0.0f, 0.0f, 0.0f};
    const nsnt_pose_t q{0.0f, 0.01f, 0.0f};
    feed(good, q);
    ASSERT_EQ(nsnt_control_task_step(&task_), NSNT_OK);

    const float bad[3] = {0.0f, NAN, 0.0f};
    feed(bad, q);
    EXPECT_EQ(nsnt_control_task_step(&task_), NSNT_ERR_SENSOR);
    float r_cmd = 1, l_cmd = 1;
    nsnt_hal_host_wheel_command(&r_cmd, &l_cmd);
    EXPECT_FLOAT_EQ(r_cmd, 0.0f);
    EXPECT_FLOAT_EQ(l_cmd, 0.0f);
    EXPECT_NE(task_.telemetry.faults & NSNT_FAULT_SENSOR, 0u);

    feed(good, q, 0); // the readings are missing altogether
    EXPECT_EQ(nsnt_control_task_step(&task_), NSNT_ERR_SENSOR);
    nsnt_hal_host_wheel_command(&r_cmd, &l_cmd);
    EXPECT_FLOAT_EQ(r_cmd, 0.0f);
    EXPECT_NE(nsnt_hal_host_faults() & NSNT_FAULT_SENSOR, 0u);

    feed(good, q); // and recovery when readings come back
    EXPECT_EQ(nsnt_control_task_step(&task_), NSNT_OK);
}

TEST_F(ControlTask, ReferenceThatStopsIsAFaultNotANaN)
{
    nsnt_controller_cfg_t c = ea_cfg();
    c.reference.lissajous.wy_radps = 0.1f; // wx = wy, px = py: stops at t = 5 pi
    ASSERT_EQ(nsnt_control_task_init(&task_, &c).status, NSNT_OK);
    const float beta[3] = {0.0f, 0.0f, 0.0f};
    // t = 15.71 s, 2e-3 s past 5 pi: |p'| = 0.05 * 2e-4 = 1e-5 m/s < 1e-4 m/s.
    task_.step = 1571;
    const nsnt_pose_t q{0.0f, 0.4f, 0.3f};
    feed(beta, q);
    EXPECT_EQ(nsnt_control_task_step(&task_), NSNT_ERR_REF_SPEED_ZERO);
    float r_cmd = 1, l_cmd = 1;
    nsnt_hal_host_wheel_command(&r_cmd, &l_cmd);
    EXPECT_FLOAT_EQ(r_cmd, 0.0f);
    EXPECT_FLOAT_EQ(l_cmd, 0.0f);
    EXPECT_NE(task_.telemetry.faults & NSNT_FAULT_REFERENCE, 0u);
    // A second later the reference moves again and so does the vehicle.
    task_.step = 1671;
    feed(beta, q);
    EXPECT_EQ(nsnt_control_task_step(&task_), NSNT_OK);
}

TEST_F(ControlTask, NeverCommandsANonFiniteValueWhateverComesIn)
{
    nsnt_controller_cfg_t c = ea_cfg();
    c.model.Lh_m[0] = 1e-30f; // legal for A1, but J^-1 entries reach 1e29
    c.tractor.max_wheel_speed_radps = 0.0f;
    ASSERT_EQ(nsnt_control_task_init(&task_, &c).status, NSNT_OK);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> any(-1e6f, 1e6f);
    std::uniform_int_distribution<int> pick(0, 9);
    const float specials[4] = {NAN, INFINITY, -INFINITY, 3e38f};
    int nonfinite_faults = 0;
    for (int k = 0; k < 20000; ++k) {
        float beta[3];
        for (float &b : beta)
            b = pick(rng) == 0 ? specials[pick(rng) % 4] : any(rng);
        nsnt_pose_t q{any(rng), any(rng), any(rng)};
        if (pick(rng) == 0)
            q.x_m = specials[pick(rng) % 4];
        feed(beta, q);
        (void)nsnt_control_task_step(&task_);
        float r_cmd, l_cmd;
        nsnt_hal_host_wheel_command(&r_cmd, &l_cmd);
        ASSERT_TRUE(std::isfinite(r_cmd) && std::isfinite(l_cmd)) << "period " << k;
        ASSERT_TRUE(std::isfinite(task_.telemetry.u0_cmd.omega_radps) && std::isfinite(task_.telemetry.u0_cmd.v_mps));
        if (task_.telemetry.faults & NSNT_FAULT_NONFINITE_CMD)
            ++nonfinite_faults;
    }
    EXPECT_GT(nonfinite_faults, 0) << "the overflow path was exercised";
}

} // namespace

namespace {

// EA's estimator (scenarios/EA.yaml) with a 1 s silence timeout instead of
// EA's 5 s, so that the dropout tests below stay short.
nsnt_estimator_cfg_t estimator_cfg()
{
    nsnt_estimator_cfg_t e = nsnt_ea_estimator;
    e.silence_timeout_s = 1.0f;
    return e;
}

class ControlTaskEstimator : public ::testing::Test {
protected:
    void SetUp() override
    {
        nsnt_hal_host_reset();
        const nsnt_controller_cfg_t c = ea_cfg();
        ASSERT_EQ(nsnt_control_task_init(&task_, &c).status, NSNT_OK);
        const nsnt_estimator_cfg_t e = estimator_cfg();
        ASSERT_EQ(nsnt_control_task_use_estimator(&task_, &e, 0.5f).status, NSNT_OK);
        const float beta[3] = {0.0f, 0.0f, 0.0f};
        nsnt_hal_host_set_joint_angles(beta, 3, 1);
        nsnt_hal_host_set_wheel_speeds(0.0f, 0.0f, 1);
    }

    // Steps one period at k; a camera pose near the reference start is queued
    // when camera is true. Returns the status and the wheel command magnitude.
    nsnt_status_t period(uint32_t k, bool camera, float *wheel_abs) { return period_at(k * 10000u, camera, wheel_abs); }

    // Steps one period with the HAL clock at t_us; a camera pose stamped t_us
    // is queued when camera is true. Returns the status.
    nsnt_status_t period_at(uint32_t t_us, bool camera, float *wheel_abs)
    {
        nsnt_hal_host_set_time_us(t_us);
        if (camera) {
            const nsnt_pose_t z{-2.297f, 0.0f, 0.0f};
            nsnt_hal_host_push_camera_pose(&z, t_us);
        }
        const nsnt_status_t s = nsnt_control_task_step(&task_);
        float r, l;
        nsnt_hal_host_wheel_command(&r, &l);
        *wheel_abs = std::fabs(r) + std::fabs(l);
        return s;
    }

    nsnt_control_task_t task_{};
};

TEST_F(ControlTaskEstimator, StandsStillUntilTheFirstFixThenDrives)
{
    float w = 0;
    EXPECT_EQ(period(0, false, &w), NSNT_ERR_NO_FIX);
    EXPECT_FLOAT_EQ(w, 0.0f);
    EXPECT_EQ(period(1, true, &w), NSNT_OK);
    EXPECT_GT(w, 0.0f);
    EXPECT_TRUE(task_.telemetry.estimated);
    EXPECT_EQ(task_.telemetry.camera_fused, 1u);
}

TEST_F(ControlTaskEstimator, ShortDropoutKeepsDrivingLongSilenceStopsAlongARampAndLatches)
{
    float w = 0;
    uint32_t k = 0;
    for (; k < 100; ++k)
        ASSERT_EQ(period(k, k % 4 == 0, &w), NSNT_OK);
    for (; k < 180; ++k)
        ASSERT_EQ(period(k, false, &w), NSNT_OK) << "a 0.8 s dropout is tolerated";
    float before = 0;
    for (; k < 200; ++k)
        period(k, false, &before);
    // Silent for more than 1 s now: the ramp (0.5 s) starts.
    nsnt_status_t s = period(k++, false, &w);
    EXPECT_EQ(s, NSNT_ERR_CAMERA_SILENT);
    EXPECT_NE(task_.telemetry.faults & NSNT_FAULT_CAMERA_SILENT, 0u);
    EXPECT_GT(task_.telemetry.stop_factor, 0.9f);
    float last_factor = task_.telemetry.stop_factor;
    for (int i = 0; i < 60; ++i, ++k) {
        period(k, false, &w);
        EXPECT_LE(task_.telemetry.stop_factor, last_factor) << "the ramp only goes down";
        last_factor = task_.telemetry.stop_factor;
    }
    EXPECT_FLOAT_EQ(w, 0.0f) << "stopped after the ramp";
    EXPECT_FLOAT_EQ(task_.telemetry.stop_factor, 0.0f);
    // The camera comes back: the stop stays latched.
    for (int i = 0; i < 20; ++i, ++k)
        EXPECT_EQ(period(k, true, &w), NSNT_ERR_CAMERA_SILENT);
    EXPECT_FLOAT_EQ(w, 0.0f);
}

} // namespace

namespace {

TEST_F(ControlTaskEstimator, ABadStopRampIsRejectedWithItsOwnCode)
{
    nsnt_hal_host_reset();
    const nsnt_controller_cfg_t c = ea_cfg();
    ASSERT_EQ(nsnt_control_task_init(&task_, &c).status, NSNT_OK);
    nsnt_estimator_cfg_t e = estimator_cfg();
    EXPECT_EQ(nsnt_control_task_use_estimator(&task_, &e, 0.0f).status, NSNT_ERR_STOP_RAMP);
    EXPECT_EQ(nsnt_control_task_use_estimator(&task_, &e, NAN).status, NSNT_ERR_STOP_RAMP);
    EXPECT_EQ(task_.use_estimator, 0) << "a rejected call leaves the task on the host's pose";
    e.silence_timeout_s = 0.0f;
    EXPECT_EQ(nsnt_control_task_use_estimator(&task_, &e, 0.5f).status, NSNT_ERR_ESTIMATOR)
        << "the estimator's own check comes first";
}

TEST_F(ControlTaskEstimator, FirstFixNearMinusPiIsAlignedWithAReferenceNearPlusPi)
{
    // A line driven forward along heading pi - 0.01: theta_Nr = 3.13 rad. The
    // camera reports the true heading wrapped, -3.13 + 0.02 = pi + 0.01 - 2pi.
    nsnt_controller_cfg_t c = ea_cfg();
    c.reference.kind = NSNT_REF_LINE;
    c.reference.direction = NSNT_DIR_FORWARD;
    c.reference.line = {0.0f, 0.0f, 3.1315927f, 0.05f};
    nsnt_hal_host_reset();
    ASSERT_EQ(nsnt_control_task_init(&task_, &c).status, NSNT_OK);
    const nsnt_estimator_cfg_t e = estimator_cfg();
    ASSERT_EQ(nsnt_control_task_use_estimator(&task_, &e, 0.5f).status, NSNT_OK);
    const float beta[3] = {0.0f, 0.0f, 0.0f};
    nsnt_hal_host_set_joint_angles(beta, 3, 1);
    nsnt_hal_host_set_wheel_speeds(0.0f, 0.0f, 1);
    const nsnt_pose_t z{-3.1315927f, 0.0f, 0.0f};
    nsnt_hal_host_push_camera_pose(&z, 0);
    ASSERT_EQ(nsnt_control_task_step(&task_), NSNT_OK);
    EXPECT_NEAR(task_.telemetry.e_N.theta_rad, 3.1315927 - (2 * M_PI - 3.1315927), 1e-5)
        << "e_theta within pi, not 2 pi off";
}

} // namespace

namespace {

TEST_F(ControlTaskEstimator, LostWheelSpeedsStopTheVehicleWithASensorFault)
{
    float w = 0;
    uint32_t k = 0;
    for (; k < 50; ++k)
        ASSERT_EQ(period(k, k % 4 == 0, &w), NSNT_OK);
    ASSERT_GT(w, 0.0f);
    // The odometry goes: the estimate would freeze while the vehicle moves on.
    nsnt_hal_host_set_wheel_speeds(0.0f, 0.0f, 0);
    EXPECT_EQ(period(k++, true, &w), NSNT_ERR_SENSOR);
    EXPECT_FLOAT_EQ(w, 0.0f);
    EXPECT_NE(task_.telemetry.faults & NSNT_FAULT_SENSOR, 0u);
    nsnt_hal_host_set_wheel_speeds(0.0f, 0.0f, 1);
    EXPECT_EQ(period(k++, true, &w), NSNT_OK) << "and drives again when they return";
}

TEST_F(ControlTask, AReferenceFaultReportsNoStaleReferenceOrError)
{
    nsnt_controller_cfg_t c = ea_cfg();
    c.reference.lissajous.wy_radps = 0.1f; // wx = wy, px = py: stops at t = 5 pi
    ASSERT_EQ(nsnt_control_task_init(&task_, &c).status, NSNT_OK);
    const float beta[3] = {0.0f, 0.0f, 0.0f};
    const nsnt_pose_t q{0.0f, 0.4f, 0.3f};
    feed(beta, q);
    ASSERT_EQ(nsnt_control_task_step(&task_), NSNT_OK);
    ASSERT_GT(std::fabs(task_.telemetry.e_N.x_m) + std::fabs(task_.telemetry.e_N.y_m), 0.0f);
    task_.step = 1571;
    feed(beta, q);
    ASSERT_EQ(nsnt_control_task_step(&task_), NSNT_ERR_REF_SPEED_ZERO);
    EXPECT_FLOAT_EQ(task_.telemetry.e_N.x_m, 0.0f);
    EXPECT_FLOAT_EQ(task_.telemetry.ref.u.v_mps, 0.0f);
    EXPECT_EQ(task_.telemetry.jackknife_joints, 0u);
}

} // namespace

namespace {

// The clock check (nsnt/control_task.h): the HAL clock advances one period
// +- half a period (5 ms at 100 Hz) from step to step, or the period raises
// NSNT_FAULT_CLOCK_STEP.
class ControlTaskClock : public ControlTaskEstimator {
protected:
    // Drives 100 periods from t0_us with the camera at 25 Hz; returns the clock of the last.
    uint32_t drive_from(uint32_t t0_us)
    {
        float w = 0;
        uint32_t t = t0_us;
        for (uint32_t k = 0; k < 100; ++k, t += 10000u) {
            EXPECT_EQ(period_at(t, k % 4 == 0, &w), NSNT_OK) << "k = " << k;
        }
        EXPECT_GT(w, 0.0f);
        return t - 10000u;
    }

    // After a clock step to t_us at which the camera goes silent: one period
    // with NSNT_FAULT_CLOCK_STEP whose command stands (the fast loop ramps
    // it), then no clock fault, and the camera-silence stop after the 1 s
    // timeout counted in periods (within two), whatever the step was.
    void expect_step_then_silence_on_time(uint32_t t_us)
    {
        float w = 0;
        EXPECT_EQ(period_at(t_us, false, &w), NSNT_ERR_CLOCK_STEP);
        EXPECT_NE(task_.telemetry.faults & NSNT_FAULT_CLOCK_STEP, 0u);
        EXPECT_NE(nsnt_hal_host_faults() & NSNT_FAULT_CLOCK_STEP, 0u) << "reported to the fast loop";
        EXPECT_GT(w, 0.0f) << "the command stands for the fast loop's ramp";
        // The last camera sample was stamped 3 periods before the step (k = 96 of drive_from).
        int periods_to_stop = -1;
        for (int i = 1; i < 400; ++i) {
            t_us += 10000u;
            const nsnt_status_t s = period_at(t_us, false, &w);
            ASSERT_EQ(task_.telemetry.faults & NSNT_FAULT_CLOCK_STEP, 0u) << "a regular clock again, period " << i;
            if (s == NSNT_ERR_CAMERA_SILENT) {
                periods_to_stop = i;
                break;
            }
        }
        // 1 s after the fix of k = 96: 100 periods, of which 4 ran up to and including the step.
        EXPECT_GE(periods_to_stop, 96 - 2);
        EXPECT_LE(periods_to_stop, 96 + 2) << "the silence stop is neither delayed nor blinded by the step";
    }
};

TEST_F(ControlTaskClock, JitterWithinHalfAPeriodIsNoFault)
{
    std::mt19937 rng(3);
    std::uniform_int_distribution<int> jitter_us(-4900, 4900);
    uint32_t t = 1000000u;
    float w = 0;
    for (uint32_t k = 0; k < 3000; ++k) {
        t += static_cast<uint32_t>(10000 + jitter_us(rng));
        ASSERT_EQ(period_at(t, k % 4 == 0, &w), NSNT_OK) << "k = " << k;
        ASSERT_EQ(task_.telemetry.faults, NSNT_FAULT_NONE) << "k = " << k;
    }
    EXPECT_EQ(nsnt_hal_host_faults() & NSNT_FAULT_CLOCK_STEP, 0u);
}

TEST_F(ControlTaskClock, AStepBackIsAFaultAndDelaysNoSilenceStop)
{
    const uint32_t t = drive_from(5000000u);
    expect_step_then_silence_on_time(t + 10000u - 3000000u); // 3 s back
}

TEST_F(ControlTaskClock, AStepForwardOf2To31UsIsAFaultAndBlindsNoSilenceStop)
{
    const uint32_t t = drive_from(5000000u);
    expect_step_then_silence_on_time(t + 10000u + 0x80000000u);
}

TEST_F(ControlTaskClock, AStepForwardBeyond2To31UsIsAFaultAndBlindsNoSilenceStop)
{
    const uint32_t t = drive_from(5000000u);
    expect_step_then_silence_on_time(t + 10000u + 0x80000000u + 1000000u);
}

TEST_F(ControlTaskClock, AStepJustOutsideTheToleranceIsAFaultAndAClockAtRestToo)
{
    const uint32_t t = drive_from(5000000u);
    float w = 0;
    EXPECT_EQ(period_at(t + 15001u, false, &w), NSNT_ERR_CLOCK_STEP) << "1.5 periods + 1 us";
    EXPECT_EQ(period_at(t + 15001u, false, &w), NSNT_ERR_CLOCK_STEP) << "standing still";
    EXPECT_EQ(period_at(t + 15001u + 5000u, false, &w), NSNT_OK) << "half a period: the edge of the tolerance";
}

TEST_F(ControlTaskClock, AfterAStepTheEstimateFusesTheNewClocksCameraSamples)
{
    const uint32_t t = drive_from(5000000u);
    const uint32_t accepted = task_.telemetry.camera_accepted;
    uint32_t t2 = t + 10000u + 0x80000000u;
    float w = 0;
    EXPECT_EQ(period_at(t2, true, &w), NSNT_ERR_CLOCK_STEP);
    for (uint32_t k = 1; k < 200; ++k) {
        t2 += 10000u;
        ASSERT_EQ(period_at(t2, k % 4 == 0, &w), NSNT_OK) << "k = " << k;
    }
    EXPECT_EQ(task_.telemetry.camera_accepted, accepted + 50u) << "every sample of the new clock fused";
    EXPECT_EQ(task_.telemetry.camera_rejected, 0u);
}

TEST_F(ControlTaskEstimator, AnAbsurdOdometrySampleRestartsTheEstimateFromTheNextFix)
{
    float w = 0;
    uint32_t k = 0;
    for (; k < 50; ++k)
        ASSERT_EQ(period(k, k % 4 == 0, &w), NSNT_OK);
    // Finite but absurd: the predicted pose overflows.
    nsnt_hal_host_set_wheel_speeds(3e38f, 3e38f, 1);
    EXPECT_EQ(period(k++, false, &w), NSNT_ERR_ESTIMATE_NONFINITE);
    EXPECT_FLOAT_EQ(w, 0.0f);
    EXPECT_EQ(task_.telemetry.faults, NSNT_FAULT_ESTIMATE) << "its own bit, not a sensor fault";
    EXPECT_TRUE(std::isfinite(task_.telemetry.q_N.x_m) && std::isfinite(task_.telemetry.q_N.y_m) &&
                std::isfinite(task_.telemetry.q_N.theta_rad));
    nsnt_hal_host_set_wheel_speeds(0.0f, 0.0f, 1);
    // Standing, as before a first fix, until the camera restarts the estimate.
    EXPECT_EQ(period(k++, false, &w), NSNT_ERR_NO_FIX);
    EXPECT_FLOAT_EQ(w, 0.0f);
    EXPECT_EQ(task_.telemetry.faults, NSNT_FAULT_NONE);
    EXPECT_EQ(period(k++, true, &w), NSNT_OK);
    EXPECT_GT(w, 0.0f);
    // The gate works again: an outlier a metre off is rejected.
    const uint32_t rejected = task_.telemetry.camera_rejected;
    nsnt_hal_host_set_time_us(k * 10000u);
    const nsnt_pose_t far{-2.297f, 1.0f, 1.0f};
    nsnt_hal_host_push_camera_pose(&far, k * 10000u);
    EXPECT_EQ(nsnt_control_task_step(&task_), NSNT_OK);
    EXPECT_EQ(task_.telemetry.camera_rejected, rejected + 1u);
}

TEST_F(ControlTask, AScaleThatOverflowsIsReportedNotASilentZero)
{
    nsnt_controller_cfg_t c = ea_cfg();
    c.model.Lh_m[0] = 1e-30f;                 // legal for A1: J^-1 entries reach 1e29
    c.tractor.max_wheel_speed_radps = 1e-10f; // a finite wheel speed of 1e30 over it is inf
    ASSERT_EQ(nsnt_controller_cfg_check(&c).status, NSNT_OK);
    nsnt_ref_gen_t gen;
    ASSERT_EQ(nsnt_ref_init(&gen, &c.reference), NSNT_OK);
    nsnt_controller_input_t in{};
    in.beta_rad[0] = 0.3f;
    in.beta_rad[1] = -0.2f;
    in.beta_rad[2] = 0.1f;
    in.q_N = {0.0f, 0.05f, -0.05f};
    nsnt_telemetry_t tm{};
    const nsnt_status_t s = nsnt_controller_compute(&c, &gen, 0.0f, &in, &tm);
    ASSERT_TRUE(std::isfinite(tm.u0_raw.omega_radps) && std::isfinite(tm.u0_raw.v_mps))
        << "the case under test: a finite cascade output";
    EXPECT_EQ(s, NSNT_ERR_SCALE_OVERFLOW);
    EXPECT_EQ(tm.status, NSNT_ERR_SCALE_OVERFLOW);
    EXPECT_NE(tm.faults & NSNT_FAULT_NONFINITE_CMD, 0u) << "the fault policy stops the vehicle";
    EXPECT_FLOAT_EQ(tm.wheel_right_radps, 0.0f);
    EXPECT_FLOAT_EQ(tm.wheel_left_radps, 0.0f);
}

TEST_F(ControlTask, JointLimitsAreCheckedAndNameTheTrailer)
{
    nsnt_controller_cfg_t c = ea_cfg();
    c.joint_limit_rad[0] = 1.0f;
    c.joint_limit_rad[2] = static_cast<float>(M_PI);
    EXPECT_EQ(nsnt_controller_cfg_check(&c).status, NSNT_OK) << "0 (none), 1 rad and pi";
    for (const float bad : {-0.5f, 3.2f, NAN, INFINITY}) {
        c.joint_limit_rad[1] = bad;
        const nsnt_check_t r = nsnt_controller_cfg_check(&c);
        EXPECT_EQ(r.status, NSNT_ERR_JOINT_LIMIT_CFG) << bad;
        EXPECT_EQ(r.trailer_index, 2u) << bad;
    }
}

TEST_F(ControlTask, AJointAtItsLimitIsAFaultWhoseCommandTheFastLoopRamps)
{
    nsnt_controller_cfg_t c = ea_cfg();
    c.joint_limit_rad[1] = 1.0f;
    ASSERT_EQ(nsnt_control_task_init(&task_, &c).status, NSNT_OK);
    const nsnt_pose_t q{0.0f, 0.03f, -0.02f};
    const float below[3] = {0.0f, -0.999f, 0.0f};
    feed(below, q);
    EXPECT_EQ(nsnt_control_task_step(&task_), NSNT_OK);
    EXPECT_EQ(task_.telemetry.faults, NSNT_FAULT_NONE);
    const float at[3] = {0.0f, -1.0f, 0.0f};
    feed(at, q);
    EXPECT_EQ(nsnt_control_task_step(&task_), NSNT_ERR_JOINT_LIMIT);
    EXPECT_EQ(task_.telemetry.faults, NSNT_FAULT_JOINT_LIMIT);
    EXPECT_NE(nsnt_hal_host_faults() & NSNT_FAULT_JOINT_LIMIT, 0u);
    EXPECT_GT(std::fabs(task_.telemetry.wheel_right_radps) + std::fabs(task_.telemetry.wheel_left_radps), 0.0f)
        << "the command stands: the fast loop's ramp stops the vehicle along it";
    EXPECT_EQ(nsnt_fault_reaction(NSNT_FAULT_SOURCE_CORE, NSNT_FAULT_JOINT_LIMIT), NSNT_REACT_RAMP_CUT);
    const float beyond[3] = {0.0f, 0.0f, 0.0f};
    const float wound[3] = {0.0f, 6.0f, 0.0f}; // a full turn and more
    feed(wound, q);
    EXPECT_EQ(nsnt_control_task_step(&task_), NSNT_ERR_JOINT_LIMIT);
    feed(beyond, q);
    EXPECT_EQ(nsnt_control_task_step(&task_), NSNT_OK) << "the core does not latch; the fast loop does";
}

} // namespace

namespace {

TEST_F(ControlTask, AHeadingBeyondTheWindowIsRebasedWithTheHalsPose)
{
    const nsnt_controller_cfg_t c = ea_cfg();
    ASSERT_EQ(nsnt_control_task_init(&task_, &c).status, NSNT_OK);
    const float beta[3] = {0.0f, 0.0f, 0.0f};
    nsnt_pose_t q{0.0f, 0.0f, 0.0f};
    feed(beta, q);
    ASSERT_EQ(nsnt_control_task_step(&task_), NSNT_OK);
    const float theta_r = task_.telemetry.ref.pose.theta_rad;
    // As if the run had gone 20 turns round: the reference's continued
    // heading and the HAL's pose both 40 pi further.
    const float turns_rad = 20.0f * NSNT_TWO_PI_F;
    task_.ref_gen.theta_last_rad += turns_rad;
    q.theta_rad = theta_r + turns_rad;
    feed(beta, q);
    ASSERT_EQ(nsnt_control_task_step(&task_), NSNT_OK);
    EXPECT_EQ(task_.heading_turns, 20);
    EXPECT_LT(std::fabs(task_.telemetry.ref.pose.theta_rad), 4.0f) << "back within a turn of zero";
    EXPECT_LT(std::fabs(task_.telemetry.e_N.theta_rad), 0.01f) << "the HAL's pose moved alike: no 2 pi error";
    EXPECT_NEAR(task_.telemetry.q_N.theta_rad, theta_r, 1e-4f);
}

} // namespace
