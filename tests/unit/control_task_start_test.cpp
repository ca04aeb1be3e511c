// control_task_start_test.cpp - the task's reference time after the
// operator's start (nsnt_control_task_start: t = 0 at start_at_us, a start
// ahead held until then, a stale or far one refused, across the clock's
// wrap) and a running task's tuning (nsnt_control_task_tune: the next
// command uses the value; a refused value changes nothing).
#include <gtest/gtest.h>

#include <cmath>

extern "C" {
#include "nsnt/control_task.h"
#include "nsnt/hal_host.h"
#include "nsnt/reference.h"
#include "nsnt_ea_scenario.h"
}

namespace {

const float kBeta[3] = {0.05f, -0.02f, 0.01f};

class TaskStart : public ::testing::Test {
protected:
    void SetUp() override
    {
        nsnt_hal_host_reset();
        ASSERT_EQ(nsnt_control_task_init(&task_, &nsnt_ea_controller).status, NSNT_OK);
    }

    // One period at HAL time now_us, the guidance pose q. Returns the record.
    const nsnt_telemetry_t &period(uint32_t now_us, const nsnt_pose_t &q = {0.0f, 0.03f, -0.02f})
    {
        nsnt_hal_host_set_time_us(now_us);
        nsnt_hal_host_set_joint_angles(kBeta, 3, 1);
        nsnt_hal_host_set_guidance_pose(&q, 1);
        (void)nsnt_control_task_step(&task_);
        return task_.telemetry;
    }

    // The trajectory's reference at t_s, from a fresh generator.
    nsnt_ref_sample_t reference_at(float t_s)
    {
        nsnt_ref_gen_t gen{};
        nsnt_ref_sample_t r{};
        EXPECT_EQ(nsnt_ref_init(&gen, &nsnt_ea_controller.reference), NSNT_OK);
        EXPECT_EQ(nsnt_ref_sample(&gen, t_s, &r), NSNT_OK);
        return r;
    }

    void expect_pose_near(const nsnt_pose_t &got, const nsnt_pose_t &want, const char *what)
    {
        EXPECT_NEAR(got.x_m, want.x_m, 1e-5f) << what;
        EXPECT_NEAR(got.y_m, want.y_m, 1e-5f) << what;
        EXPECT_NEAR(got.theta_rad, want.theta_rad, 1e-5f) << what;
    }

    nsnt_control_task_t task_{};
};

float wheel_abs(const nsnt_telemetry_t &tm)
{
    return std::fabs(tm.wheel_right_radps) + std::fabs(tm.wheel_left_radps);
}

TEST_F(TaskStart, AStartLongAfterBootBeginsTheReferenceAtItsTimeZero)
{
    // Free-running first: the reference is 0.49 s along after 50 periods.
    for (uint32_t k = 0; k < 50; ++k) {
        (void)period(k * 10000u);
    }
    EXPECT_NEAR(task_.telemetry.t_s, 0.49f, 1e-5f);
    // 60 s after boot the operator starts, t = 0 at the next period's time.
    const uint32_t t0_us = 60000000u;
    nsnt_hal_host_set_time_us(t0_us - 10000u);
    ASSERT_EQ(nsnt_control_task_start(&task_, t0_us), NSNT_TASK_START_TAKEN);
    EXPECT_EQ(nsnt_control_task_started(&task_), 0);
    const nsnt_telemetry_t &first = period(t0_us);
    EXPECT_EQ(nsnt_control_task_started(&task_), 1);
    EXPECT_EQ(first.step, 0u);
    EXPECT_NEAR(first.t_s, 0.0f, 1e-6f);
    expect_pose_near(first.ref.pose, reference_at(0.0f).pose, "the trajectory's t = 0 pose");
    EXPECT_GT(wheel_abs(first), 0.0f) << "it drives from this period on";
    for (uint32_t k = 1; k <= 3; ++k) {
        const nsnt_telemetry_t &tm = period(t0_us + k * 10000u);
        EXPECT_NEAR(tm.t_s, 0.01f * static_cast<float>(k), 1e-5f) << "one period per step from there";
        expect_pose_near(tm.ref.pose, reference_at(0.01f * static_cast<float>(k)).pose, "along the trajectory");
    }
}

TEST_F(TaskStart, AStartInThePastBeginsPartWayAlong)
{
    (void)period(0u);
    const uint32_t now_us = 30000000u;
    nsnt_hal_host_set_time_us(now_us);
    ASSERT_EQ(nsnt_control_task_start(&task_, now_us - 500000u), NSNT_TASK_START_TAKEN);
    const nsnt_telemetry_t &tm = period(now_us + 10000u);
    EXPECT_EQ(tm.step, 51u) << "0.51 s since t = 0";
    EXPECT_NEAR(tm.t_s, 0.51f, 1e-5f);
}

TEST_F(TaskStart, AStartAheadHoldsTheReferenceAtZeroThenReleasesAtItsPeriod)
{
    const uint32_t now_us = 5000000u;
    nsnt_hal_host_set_time_us(now_us);
    ASSERT_EQ(nsnt_control_task_start(&task_, now_us + 50000u), NSNT_TASK_START_TAKEN);
    const nsnt_pose_t ref0 = reference_at(0.0f).pose;
    for (uint32_t k = 1; k <= 4; ++k) {
        const nsnt_telemetry_t &tm = period(now_us + k * 10000u);
        EXPECT_EQ(nsnt_control_task_started(&task_), 0) << "period " << k;
        EXPECT_EQ(tm.step, 0u);
        expect_pose_near(tm.ref.pose, ref0, "held at t = 0");
        EXPECT_FLOAT_EQ(wheel_abs(tm), 0.0f) << "standing until start_at_us, period " << k;
    }
    const nsnt_telemetry_t &at = period(now_us + 50000u);
    EXPECT_EQ(nsnt_control_task_started(&task_), 1) << "the period of start_at_us";
    EXPECT_EQ(at.step, 0u);
    expect_pose_near(at.ref.pose, ref0, "the trajectory's t = 0");
    EXPECT_GT(wheel_abs(at), 0.0f) << "released: the law's command goes out";
    EXPECT_NEAR(period(now_us + 60000u).t_s, 0.01f, 1e-6f);
}

TEST_F(TaskStart, AStaleOrFarAheadStartIsRefusedAndChangesNothing)
{
    const uint32_t now_us = 20000000u;
    (void)period(now_us);
    EXPECT_EQ(nsnt_control_task_start(&task_, now_us - 1000001u), NSNT_TASK_START_TOO_OLD);
    EXPECT_EQ(nsnt_control_task_start(&task_, now_us + 10000001u), NSNT_TASK_START_TOO_FAR_AHEAD);
    EXPECT_EQ(nsnt_control_task_start(&task_, now_us - 1000000u), NSNT_TASK_START_TAKEN) << "the bound itself";
    nsnt_control_task_t fresh{};
    EXPECT_EQ(nsnt_control_task_start(&fresh, now_us), NSNT_TASK_START_NOT_INITIALISED);
    EXPECT_EQ(nsnt_control_task_start(nullptr, now_us), NSNT_TASK_START_NOT_INITIALISED);
    // After the refusals alone the reference runs on from boot.
    ASSERT_EQ(nsnt_control_task_init(&task_, &nsnt_ea_controller).status, NSNT_OK);
    (void)period(now_us);
    (void)nsnt_control_task_start(&task_, now_us - 2000000u);
    EXPECT_EQ(period(now_us + 10000u).step, 1u) << "refused: the period counter goes on";
}

TEST_F(TaskStart, AStartAcrossTheClocksWrapIsMeasuredWrapSafe)
{
    const uint32_t now_us = 0xFFFFFFFFu - 25000u; // 25 ms before the 32-bit clock wraps
    nsnt_hal_host_set_time_us(now_us);
    const uint32_t t0_us = now_us + 40000u; // wraps to 14999
    ASSERT_EQ(nsnt_control_task_start(&task_, t0_us), NSNT_TASK_START_TAKEN) << "15 ms after the wrap: ahead";
    (void)period(now_us + 10000u);
    (void)period(now_us + 20000u);
    (void)period(now_us + 30000u); // after the wrap, still ahead
    EXPECT_EQ(nsnt_control_task_started(&task_), 0);
    const nsnt_telemetry_t &tm = period(t0_us);
    EXPECT_EQ(nsnt_control_task_started(&task_), 1);
    EXPECT_EQ(tm.step, 0u);
}

// --- tuning ---

TEST_F(TaskStart, ATunedGainIsTheOneTheNextCommandUses)
{
    ASSERT_EQ(nsnt_ea_controller.outer.law, NSNT_LAW_SAMSON);
    nsnt_control_task_t twin{};
    ASSERT_EQ(nsnt_control_task_init(&twin, &nsnt_ea_controller).status, NSNT_OK);
    const float k0 = nsnt_ea_controller.outer.samson.k0_pm2;
    ASSERT_EQ(nsnt_control_task_tune(&task_, NSNT_TUNE_OUTER_K0, 2.0f * k0), NSNT_TUNE_APPLIED);
    EXPECT_FLOAT_EQ(task_.cfg.outer.samson.k0_pm2, 2.0f * k0);
    const nsnt_telemetry_t tuned = period(0u);
    std::swap(task_, twin);
    const nsnt_telemetry_t untuned = period(0u);
    EXPECT_GT(std::fabs(tuned.phi.omega_radps - untuned.phi.omega_radps), 1e-4f)
        << "the outer loop's output follows k0";
    EXPECT_GT(std::fabs(tuned.wheel_right_radps - untuned.wheel_right_radps), 1e-4f) << "and so does the command";
}

TEST_F(TaskStart, ARefusedTuningChangesNothing)
{
    const nsnt_controller_cfg_t before = task_.cfg;
    EXPECT_EQ(nsnt_control_task_tune(&task_, NSNT_TUNE_OUTER_K0, -1.0f), NSNT_TUNE_NOT_ADMISSIBLE);
    EXPECT_EQ(nsnt_control_task_tune(&task_, NSNT_TUNE_OUTER_XI, NAN), NSNT_TUNE_NOT_ADMISSIBLE);
    EXPECT_EQ(nsnt_control_task_tune(&task_, static_cast<nsnt_tunable_t>(NSNT_TUNABLE_COUNT), 1.0f), NSNT_TUNE_UNKNOWN);
    EXPECT_EQ(nsnt_control_task_tune(&task_, NSNT_TUNE_ESTIMATOR_GAIN_POSITION, 0.5f), NSNT_TUNE_NOT_IN_USE)
        << "no estimator";
    EXPECT_EQ(nsnt_control_task_tune(nullptr, NSNT_TUNE_OUTER_K0, 1.0f), NSNT_TUNE_NOT_INITIALISED);
    EXPECT_FLOAT_EQ(task_.cfg.outer.samson.k0_pm2, before.outer.samson.k0_pm2);
    EXPECT_FLOAT_EQ(task_.cfg.outer.samson.xi, before.outer.samson.xi);
    // A task on another law has no k0 to tune.
    nsnt_controller_cfg_t kanayama = nsnt_ea_controller;
    kanayama.outer.law = NSNT_LAW_KANAYAMA;
    kanayama.outer.kanayama.kx_ps = 1.0f;
    kanayama.outer.kanayama.ky_pm2 = 1.0f;
    kanayama.outer.kanayama.ktheta_pm = 1.0f;
    ASSERT_EQ(nsnt_control_task_init(&task_, &kanayama).status, NSNT_OK);
    EXPECT_EQ(nsnt_control_task_tune(&task_, NSNT_TUNE_OUTER_K0, 10.0f), NSNT_TUNE_NOT_IN_USE);
}

TEST_F(TaskStart, EstimatorValuesAreTunedAndCheckedLikeInit)
{
    const nsnt_estimator_cfg_t e = nsnt_ea_estimator;
    ASSERT_EQ(nsnt_control_task_use_estimator(&task_, &e, 0.5f).status, NSNT_OK);
    EXPECT_EQ(nsnt_control_task_tune(&task_, NSNT_TUNE_ESTIMATOR_GAIN_POSITION, 0.25f), NSNT_TUNE_APPLIED);
    EXPECT_EQ(nsnt_control_task_tune(&task_, NSNT_TUNE_ESTIMATOR_GAIN_HEADING, 0.75f), NSNT_TUNE_APPLIED);
    EXPECT_EQ(nsnt_control_task_tune(&task_, NSNT_TUNE_ESTIMATOR_GATE_POSITION, 0.3f), NSNT_TUNE_APPLIED);
    EXPECT_EQ(nsnt_control_task_tune(&task_, NSNT_TUNE_ESTIMATOR_GATE_HEADING, 0.4f), NSNT_TUNE_APPLIED);
    EXPECT_FLOAT_EQ(task_.estimator.cfg.gain_position, 0.25f);
    EXPECT_FLOAT_EQ(task_.estimator.cfg.gain_heading, 0.75f);
    EXPECT_FLOAT_EQ(task_.estimator.cfg.gate_position_m, 0.3f);
    EXPECT_FLOAT_EQ(task_.estimator.cfg.gate_heading_rad, 0.4f);
    EXPECT_EQ(nsnt_control_task_tune(&task_, NSNT_TUNE_ESTIMATOR_GAIN_POSITION, 1.5f), NSNT_TUNE_NOT_ADMISSIBLE)
        << "a gain outside (0, 1]";
    EXPECT_EQ(nsnt_control_task_tune(&task_, NSNT_TUNE_ESTIMATOR_GATE_HEADING, 0.0f), NSNT_TUNE_NOT_ADMISSIBLE);
    EXPECT_FLOAT_EQ(task_.estimator.cfg.gain_position, 0.25f) << "unchanged";
    EXPECT_FLOAT_EQ(task_.estimator.cfg.gate_heading_rad, 0.4f) << "unchanged";
}

} // namespace

namespace {

// With the estimator: a start under the latched camera-silence stop is
// refused (the operator re-arms first), and taken once re-armed.
TEST(TaskStartEstimator, AStartUnderTheCameraSilenceStopIsRefused)
{
    nsnt_hal_host_reset();
    nsnt_control_task_t task{};
    ASSERT_EQ(nsnt_control_task_init(&task, &nsnt_ea_controller).status, NSNT_OK);
    nsnt_estimator_cfg_t e = nsnt_ea_estimator;
    e.silence_timeout_s = 0.2f;
    ASSERT_EQ(nsnt_control_task_use_estimator(&task, &e, 0.5f).status, NSNT_OK);
    nsnt_hal_host_set_joint_angles(kBeta, 3, 1);
    nsnt_hal_host_set_wheel_speeds(0.0f, 0.0f, 1);
    uint32_t k = 0;
    auto period = [&](bool camera) {
        nsnt_hal_host_set_time_us(k * 10000u);
        if (camera) {
            const nsnt_pose_t z{-2.297f, 0.0f, 0.0f};
            nsnt_hal_host_push_camera_pose(&z, k * 10000u);
        }
        ++k;
        return nsnt_control_task_step(&task);
    };
    (void)period(true);
    nsnt_status_t s = NSNT_OK;
    for (int i = 0; i < 40 && s != NSNT_ERR_CAMERA_SILENT; ++i) {
        s = period(false);
    }
    ASSERT_EQ(s, NSNT_ERR_CAMERA_SILENT) << "the stop latched";
    EXPECT_EQ(nsnt_control_task_start(&task, nsnt_hal_time_us()), NSNT_TASK_START_STOPPING);
    EXPECT_EQ(task.clock, NSNT_TASK_CLOCK_FREE) << "nothing changed";
    (void)period(true); // the camera is back
    ASSERT_EQ(nsnt_control_task_rearm(&task), NSNT_OK);
    EXPECT_EQ(nsnt_control_task_start(&task, nsnt_hal_time_us()), NSNT_TASK_START_TAKEN);
}

} // namespace
