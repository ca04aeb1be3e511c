// pose_estimator_test.cpp - the odometry predictor through the chain and its
// latency-compensated fusion with camera poses.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

extern "C" {
#include "nsnt/pose_estimator.h"
}

namespace {

nsnt_estimator_cfg_t cfg_one_trailer()
{
    nsnt_estimator_cfg_t c{};
    c.chain.n_trailers = 1;
    c.chain.L_m[0] = 0.229f;
    c.chain.Lh_m[0] = 0.048f;
    c.tractor = {0.05f, 0.3f, 10.0f};
    c.gain_position = 0.2f;
    c.gain_heading = 0.2f;
    c.gate_position_m = 0.1f;
    c.gate_heading_rad = 0.3f;
    c.gate_growth_mps = 0.05f;
    c.silence_timeout_s = 1.0f;
    c.compensate_latency = 1;
    return c;
}

constexpr uint32_t kPeriodUs = 10000;

TEST(PoseEstimator, ChecksGainsGatesAndChain)
{
    nsnt_estimator_cfg_t c = cfg_one_trailer();
    EXPECT_EQ(nsnt_estimator_check(&c).status, NSNT_OK);
    c.gain_position = 1.5f;
    EXPECT_EQ(nsnt_estimator_check(&c).status, NSNT_ERR_ESTIMATOR);
    c = cfg_one_trailer();
    c.gate_position_m = 0.0f;
    EXPECT_EQ(nsnt_estimator_check(&c).status, NSNT_ERR_ESTIMATOR);
    c = cfg_one_trailer();
    c.chain.Lh_m[0] = 0.0f;
    EXPECT_EQ(nsnt_estimator_check(&c).status, NSNT_ERR_A1_ZERO_OFFSET);
}

TEST(PoseEstimator, PredictsAStraightLineExactlyAfterTheFirstFix)
{
    const nsnt_estimator_cfg_t c = cfg_one_trailer();
    nsnt_estimator_t est;
    nsnt_estimator_init(&est, &c, 0);
    EXPECT_FALSE(nsnt_estimator_has_fix(&est));
    const nsnt_pose_t start{0.5f, 1.0f, 2.0f};
    EXPECT_EQ(nsnt_estimator_fuse(&est, &start, 0), NSNT_FUSE_FIRST_FIX);
    const float beta[1] = {0.0f};
    // Both wheels at -2 rad/s: the tractor reverses at 0.1 m/s, and with
    // beta = 0 the trailer moves with it (row 2 of J: v1 = v0).
    for (uint32_t k = 1; k <= 100; ++k) {
        ASSERT_EQ(nsnt_estimator_predict(&est, k * kPeriodUs, nsnt_wheel_speeds_t{-2.0f, -2.0f}, beta), NSNT_OK);
    }
    const nsnt_pose_t p = nsnt_estimator_pose(&est);
    EXPECT_NEAR(p.theta_rad, 0.5, 1e-6);
    EXPECT_NEAR(p.x_m, 1.0 - 0.1 * std::cos(0.5), 1e-5);
    EXPECT_NEAR(p.y_m, 2.0 - 0.1 * std::sin(0.5), 1e-5);
}

TEST(PoseEstimator, PredictsTheTrailerTurningThroughTheChain)
{
    // Tractor turning on the spot (v0 = 0, omega0 = 1 rad/s) with beta = pi/2:
    // the joint Lh behind the tractor axle moves sideways at Lh * omega0,
    // which for trailer 1 is pure forward motion v1 = Lh sin(beta) omega0 and
    // no rotation (-Lh/L cos(beta) omega0 = 0).
    const nsnt_estimator_cfg_t c = cfg_one_trailer();
    nsnt_estimator_t est;
    nsnt_estimator_init(&est, &c, 0);
    const nsnt_pose_t start{0.0f, 0.0f, 0.0f};
    nsnt_estimator_fuse(&est, &start, 0);
    const float beta[1] = {static_cast<float>(M_PI / 2)};
    const float w_wheel = 1.0f * 0.15f / 0.05f; // omega0 b/2 / r
    for (uint32_t k = 1; k <= 100; ++k) {
        nsnt_estimator_predict(&est, k * kPeriodUs, nsnt_wheel_speeds_t{w_wheel, -w_wheel}, beta);
    }
    const nsnt_pose_t p = nsnt_estimator_pose(&est);
    EXPECT_NEAR(p.theta_rad, 0.0, 1e-5);
    EXPECT_NEAR(p.x_m, 0.048, 1e-5);
    EXPECT_NEAR(p.y_m, 0.0, 1e-5);
}

// Runs the trailer straight along x at 0.1 m/s (truth x = x0 + v t), starting
// the estimate 5 cm off, with camera poses of the truth delayed by latency_us.
// Returns the final |estimate - truth| [m].
double fused_error_with_latency(int16_t compensate, uint32_t latency_us)
{
    nsnt_estimator_cfg_t c = cfg_one_trailer();
    c.compensate_latency = compensate;
    nsnt_estimator_t est;
    nsnt_estimator_init(&est, &c, 0);
    const nsnt_pose_t wrong_start{0.0f, 0.05f, 0.0f};
    nsnt_estimator_fuse(&est, &wrong_start, 0);
    const float beta[1] = {0.0f};
    const double v = 0.1;
    const uint32_t camera_period_us = 40000; // 25 Hz
    for (uint32_t k = 1; k <= 1000; ++k) {
        const uint32_t now = k * kPeriodUs;
        nsnt_estimator_predict(&est, now, nsnt_wheel_speeds_t{2.0f, 2.0f}, beta);
        if (now % camera_period_us == 0 && now > latency_us) {
            const uint32_t taken = now - latency_us;
            const nsnt_pose_t z{0.0f, static_cast<float>(v * taken * 1e-6), 0.0f};
            nsnt_estimator_fuse(&est, &z, taken);
        }
    }
    const nsnt_pose_t p = nsnt_estimator_pose(&est);
    return std::hypot(p.x_m - v * 10.0, p.y_m);
}

TEST(PoseEstimator, LatencyCompensationRemovesTheLagThatPlainFusionLeaves)
{
    const double compensated = fused_error_with_latency(1, 120000);
    const double plain = fused_error_with_latency(0, 120000);
    std::printf("[ figures ] 120 ms latency at 0.1 m/s: error %.3g m compensated, %.3g m plain\n", compensated, plain);
    EXPECT_LT(compensated, 1e-4);
    // Plain fusion settles where the estimate equals the stale image: v * latency behind.
    EXPECT_NEAR(plain, 0.1 * 0.12, 2e-3);
}

TEST(PoseEstimator, GateRejectsOutliersAndOldFutureOrNaNSamples)
{
    const nsnt_estimator_cfg_t c = cfg_one_trailer();
    nsnt_estimator_t est;
    nsnt_estimator_init(&est, &c, 0);
    const nsnt_pose_t origin{0.0f, 0.0f, 0.0f};
    nsnt_estimator_fuse(&est, &origin, 0);
    const float beta[1] = {0.0f};
    for (uint32_t k = 1; k <= 100; ++k) {
        nsnt_estimator_predict(&est, k * kPeriodUs, nsnt_wheel_speeds_t{0.0f, 0.0f}, beta);
    }
    const nsnt_pose_t far{0.0f, 1.0f, 0.0f};
    EXPECT_EQ(nsnt_estimator_fuse(&est, &far, 990000), NSNT_FUSE_GATED);
    const nsnt_pose_t turned{1.0f, 0.0f, 0.0f};
    EXPECT_EQ(nsnt_estimator_fuse(&est, &turned, 990000), NSNT_FUSE_GATED);
    const nsnt_pose_t near{0.0f, 0.01f, 0.0f};
    EXPECT_EQ(nsnt_estimator_fuse(&est, &near, 2000000), NSNT_FUSE_FROM_FUTURE);
    EXPECT_EQ(nsnt_estimator_fuse(&est, &near, 100000), NSNT_FUSE_TOO_OLD) << "0.9 s ago, history is 0.64 s";
    const nsnt_pose_t nan_pose{NAN, 0.0f, 0.0f};
    EXPECT_EQ(nsnt_estimator_fuse(&est, &nan_pose, 990000), NSNT_FUSE_BAD_SAMPLE);
    EXPECT_NEAR(nsnt_estimator_pose(&est).x_m, 0.0, 1e-9) << "nothing rejected moved the estimate";
    EXPECT_EQ(nsnt_estimator_fuse(&est, &near, 990000), NSNT_FUSE_ACCEPTED);
    EXPECT_NEAR(nsnt_estimator_pose(&est).x_m, 0.2 * 0.01, 1e-6) << "K_p of the innovation";
    EXPECT_EQ(est.rejected, 5u);
    EXPECT_EQ(est.accepted, 2u);
}

TEST(PoseEstimator, GateWidensWithoutFixesSoARealDriftIsReacquired)
{
    const nsnt_estimator_cfg_t c = cfg_one_trailer();
    nsnt_estimator_t est;
    nsnt_estimator_init(&est, &c, 0);
    const nsnt_pose_t origin{0.0f, 0.0f, 0.0f};
    nsnt_estimator_fuse(&est, &origin, 0);
    const float beta[1] = {0.0f};
    for (uint32_t k = 1; k <= 400; ++k) {
        nsnt_estimator_predict(&est, k * kPeriodUs, nsnt_wheel_speeds_t{0.0f, 0.0f}, beta);
    }
    // 0.15 m off: outside the fresh gate (0.1 m), inside after 4 s (0.1 + 0.05*4).
    const nsnt_pose_t drifted{0.0f, 0.15f, 0.0f};
    EXPECT_EQ(nsnt_estimator_fuse(&est, &drifted, 3990000), NSNT_FUSE_ACCEPTED);
}

TEST(PoseEstimator, SilenceIsFlaggedAfterTheTimeout)
{
    const nsnt_estimator_cfg_t c = cfg_one_trailer();
    nsnt_estimator_t est;
    nsnt_estimator_init(&est, &c, 0);
    EXPECT_FALSE(nsnt_estimator_silent(&est, 900000));
    EXPECT_TRUE(nsnt_estimator_silent(&est, 1100000)) << "no fix within 1 s of start";
    const nsnt_pose_t origin{0.0f, 0.0f, 0.0f};
    nsnt_estimator_fuse(&est, &origin, 0);
    const float beta[1] = {0.0f};
    nsnt_estimator_predict(&est, 1100000, nsnt_wheel_speeds_t{0.0f, 0.0f}, beta);
    nsnt_estimator_fuse(&est, &origin, 1050000);
    EXPECT_FALSE(nsnt_estimator_silent(&est, 2000000));
    EXPECT_TRUE(nsnt_estimator_silent(&est, 2100000));
}

TEST(PoseEstimator, NonFiniteOdometryKeepsTheEstimate)
{
    const nsnt_estimator_cfg_t c = cfg_one_trailer();
    nsnt_estimator_t est;
    nsnt_estimator_init(&est, &c, 0);
    const nsnt_pose_t origin{0.0f, 0.3f, 0.0f};
    nsnt_estimator_fuse(&est, &origin, 0);
    const float beta[1] = {NAN};
    EXPECT_EQ(nsnt_estimator_predict(&est, kPeriodUs, nsnt_wheel_speeds_t{1.0f, 1.0f}, beta), NSNT_ERR_SENSOR);
    EXPECT_FLOAT_EQ(nsnt_estimator_pose(&est).x_m, 0.3f);
}

TEST(PoseEstimator, APredictionThatIsNotFiniteDropsTheFixAndKeepsTheLastPose)
{
    const nsnt_estimator_cfg_t c = cfg_one_trailer();
    nsnt_estimator_t est;
    nsnt_estimator_init(&est, &c, 0);
    const nsnt_pose_t start{0.2f, 0.3f, -0.1f};
    ASSERT_EQ(nsnt_estimator_fuse(&est, &start, 0), NSNT_FUSE_FIRST_FIX);
    const float beta[1] = {0.0f};
    // Finite but absurd wheel speeds: v0 overflows to inf, the pose to inf or NaN.
    EXPECT_EQ(nsnt_estimator_predict(&est, kPeriodUs, nsnt_wheel_speeds_t{3e38f, 3e38f}, beta),
              NSNT_ERR_ESTIMATE_NONFINITE);
    EXPECT_FALSE(nsnt_estimator_has_fix(&est));
    const nsnt_pose_t kept = nsnt_estimator_pose(&est);
    EXPECT_FLOAT_EQ(kept.x_m, 0.3f);
    EXPECT_FLOAT_EQ(kept.y_m, -0.1f);
    EXPECT_FLOAT_EQ(kept.theta_rad, 0.2f);
    // The next camera sample restarts the estimate, wherever it is.
    ASSERT_EQ(nsnt_estimator_predict(&est, 2 * kPeriodUs, nsnt_wheel_speeds_t{0.0f, 0.0f}, beta), NSNT_OK);
    const nsnt_pose_t z{0.1f, 2.0f, 1.0f};
    EXPECT_EQ(nsnt_estimator_fuse(&est, &z, 2 * kPeriodUs), NSNT_FUSE_FIRST_FIX);
    EXPECT_FLOAT_EQ(nsnt_estimator_pose(&est).x_m, 2.0f);
    // And the gate judges the next samples against a finite estimate.
    const nsnt_pose_t outlier{0.1f, 3.0f, 1.0f};
    EXPECT_EQ(nsnt_estimator_fuse(&est, &outlier, 2 * kPeriodUs), NSNT_FUSE_GATED);
}

// Predicts from t0_us in steps of one period for n periods; returns the clock after the last.
uint32_t predict_standing(nsnt_estimator_t *est, uint32_t t0_us, int n)
{
    const float beta[1] = {0.0f};
    uint32_t t = t0_us;
    for (int i = 0; i < n; ++i) {
        t += kPeriodUs;
        (void)nsnt_estimator_predict(est, t, nsnt_wheel_speeds_t{0.0f, 0.0f}, beta);
    }
    return t;
}

TEST(PoseEstimator, SilenceCountsTheAdvancesOfThePredictionsWhateverTheClockDoes)
{
    const nsnt_estimator_cfg_t c = cfg_one_trailer(); // timeout 1 s
    const nsnt_pose_t origin{0.0f, 0.0f, 0.0f};
    const float beta[1] = {0.0f};
    // No jump, 2^31 us and more ahead, 3 s back: the last three read as a
    // clock going back (a prediction that spans nothing).
    for (const uint32_t jump_us : {0u, 0x80000000u, 0x80000000u + 1000000u, 0u - 3000000u}) {
        SCOPED_TRACE(jump_us);
        nsnt_estimator_t est;
        nsnt_estimator_init(&est, &c, 5000000u);
        ASSERT_EQ(nsnt_estimator_fuse(&est, &origin, 5000000u), NSNT_FUSE_FIRST_FIX);
        uint32_t t = predict_standing(&est, 5000000u, 50); // 0.5 s quiet
        t += jump_us + kPeriodUs;
        const nsnt_status_t s = nsnt_estimator_predict(&est, t, nsnt_wheel_speeds_t{0.0f, 0.0f}, beta);
        EXPECT_EQ(s, jump_us == 0u ? NSNT_OK : NSNT_ERR_SENSOR);
        const int counted = jump_us == 0u ? 51 : 50; // periods of quiet so far
        t = predict_standing(&est, t, 96 - counted);
        EXPECT_FALSE(nsnt_estimator_silent(&est, t)) << "0.96 s of predictions after the fix";
        t = predict_standing(&est, t, 6);
        EXPECT_TRUE(nsnt_estimator_silent(&est, t)) << "silent after 1 s of predictions, not delayed by the jump";
    }
    // A jump ahead by less than 2^31 us reads as time that passed: silent at once, the safe side.
    nsnt_estimator_t est;
    nsnt_estimator_init(&est, &c, 5000000u);
    ASSERT_EQ(nsnt_estimator_fuse(&est, &origin, 5000000u), NSNT_FUSE_FIRST_FIX);
    const uint32_t t = predict_standing(&est, 5000000u, 50) + 1000000u;
    EXPECT_EQ(nsnt_estimator_predict(&est, t, nsnt_wheel_speeds_t{0.0f, 0.0f}, beta), NSNT_OK);
    EXPECT_TRUE(nsnt_estimator_silent(&est, t));
}

TEST(PoseEstimator, ARebaseMovesTheStampsAndKeepsThePosesAndTheSilence)
{
    const nsnt_estimator_cfg_t c = cfg_one_trailer();
    nsnt_estimator_t est;
    nsnt_estimator_init(&est, &c, 0);
    const nsnt_pose_t start{0.0f, 0.0f, 0.0f};
    ASSERT_EQ(nsnt_estimator_fuse(&est, &start, 0), NSNT_FUSE_FIRST_FIX);
    const float beta[1] = {0.0f};
    uint32_t t = 0;
    for (int i = 0; i < 30; ++i) {
        t += kPeriodUs;
        ASSERT_EQ(nsnt_estimator_predict(&est, t, nsnt_wheel_speeds_t{2.0f, 2.0f}, beta), NSNT_OK);
    }
    const float x_before = nsnt_estimator_pose(&est).x_m;
    const uint32_t quiet_before = est.quiet_us;
    // The clock stepped by 2^31 + 12345 us: the task re-stamps one period before the new time.
    const uint32_t now = t + 0x80000000u + 12345u;
    nsnt_estimator_rebase(&est, now - kPeriodUs);
    EXPECT_FLOAT_EQ(nsnt_estimator_pose(&est).x_m, x_before);
    EXPECT_EQ(est.quiet_us, quiet_before);
    ASSERT_EQ(nsnt_estimator_predict(&est, now, nsnt_wheel_speeds_t{2.0f, 2.0f}, beta), NSNT_OK);
    // 0.1 m/s over one period, not over the step.
    EXPECT_NEAR(nsnt_estimator_pose(&est).x_m - x_before, 0.001f, 1e-6f);
    // A sample of the new clock, taken 5 periods ago at the pose of then, is fused.
    const nsnt_pose_t then{0.0f, x_before - 0.004f, 0.0f};
    EXPECT_EQ(nsnt_estimator_fuse(&est, &then, now - 5u * kPeriodUs), NSNT_FUSE_ACCEPTED);
}

// The trailer drives straight along the heading truth_theta_rad at 0.1 m/s from
// the origin (both wheels 2 rad/s, beta = 0); every 40 ms the camera sends a
// pose taken 80 ms earlier. The test chooses each sample (the truth or not).
class Drive {
public:
    static constexpr uint32_t kCameraUs = 40000, kLatencyUs = 80000;
    static constexpr float kTheta = 0.3f;

    explicit Drive(uint16_t reacquire_fixes)
    {
        nsnt_estimator_cfg_t c = cfg_one_trailer();
        c.gate_growth_mps = 0.01f; // slower than a 0.4 rad heading error drives the odometry off (0.04 m/s)
        c.reacquire_fixes = reacquire_fixes;
        EXPECT_EQ(nsnt_estimator_check(&c).status, NSNT_OK);
        nsnt_estimator_init(&est, &c, 0);
        now_us = kLatencyUs; // the first sample, taken at 0, arrives now
    }
    static nsnt_pose_t truth(uint32_t t_us)
    {
        const double d = 0.1 * 1e-6 * t_us;
        return {kTheta, static_cast<float>(d * std::cos(kTheta)), static_cast<float>(d * std::sin(kTheta))};
    }
    // Fuses the sample taken at the newest camera instant, truth plus
    // (d_theta, dx, dy), then predicts on to the next camera period.
    nsnt_fuse_result_t sample(float d_theta, float dx, float dy)
    {
        const uint32_t taken = now_us - kLatencyUs;
        nsnt_pose_t z = truth(taken);
        z.theta_rad += d_theta;
        z.x_m += dx;
        z.y_m += dy;
        const nsnt_fuse_result_t r = nsnt_estimator_fuse(&est, &z, taken);
        const float beta[1] = {0.0f};
        for (uint32_t k = 0; k < kCameraUs / kPeriodUs; ++k) {
            now_us += kPeriodUs;
            EXPECT_EQ(nsnt_estimator_predict(&est, now_us, nsnt_wheel_speeds_t{2.0f, 2.0f}, beta), NSNT_OK);
        }
        return r;
    }
    nsnt_fuse_result_t truth_sample() { return sample(0.0f, 0.0f, 0.0f); }
    // |estimate - truth| now [m] and the heading error [rad].
    double position_error_m() const
    {
        const nsnt_pose_t p = nsnt_estimator_pose(&est), t = truth(now_us);
        return std::hypot(p.x_m - t.x_m, p.y_m - t.y_m);
    }
    double heading_error_rad() const { return std::fabs(nsnt_estimator_pose(&est).theta_rad - kTheta); }

    nsnt_estimator_t est{};
    uint32_t now_us = 0;
};

TEST(PoseEstimator, ChecksTheReacquisitionCount)
{
    nsnt_estimator_cfg_t c = cfg_one_trailer();
    for (const uint16_t k : {0, 2, 3, static_cast<int>(NSNT_EST_REACQUIRE_MAX)}) {
        c.reacquire_fixes = k;
        EXPECT_EQ(nsnt_estimator_check(&c).status, NSNT_OK) << k;
    }
    for (const uint16_t k : {1, static_cast<int>(NSNT_EST_REACQUIRE_MAX) + 1}) {
        c.reacquire_fixes = k;
        EXPECT_EQ(nsnt_estimator_check(&c).status, NSNT_ERR_ESTIMATOR) << k;
    }
}

TEST(PoseEstimator, AnOutlierFirstFixIsReplacedAfterKAgreeingSamples)
{
    Drive d(3);
    // The first sample is an outlier: 0.4 rad (gate 0.3) and 5 cm off.
    ASSERT_EQ(d.sample(0.4f, 0.03f, -0.04f), NSNT_FUSE_FIRST_FIX);
    EXPECT_EQ(d.truth_sample(), NSNT_FUSE_GATED);
    EXPECT_EQ(d.truth_sample(), NSNT_FUSE_GATED);
    EXPECT_EQ(d.est.agreeing, 2u);
    EXPECT_GT(d.position_error_m(), 0.03) << "centimetres off";
    EXPECT_EQ(d.truth_sample(), NSNT_FUSE_REACQUIRED) << "the third agreeing sample restarts the estimate";
    EXPECT_EQ(d.est.reacquired, 1u);
    EXPECT_EQ(d.est.agreeing, 0u);
    // Restarted from the sample taken 80 ms ago, with the odometry since:
    // at the truth now, not 8 mm behind it.
    EXPECT_LT(d.position_error_m(), 1e-4);
    EXPECT_LT(d.heading_error_rad(), 1e-5);
    for (int i = 0; i < 20; ++i) {
        ASSERT_EQ(d.truth_sample(), NSNT_FUSE_ACCEPTED) << i;
    }
    EXPECT_EQ(d.est.rejected, 2u);
    EXPECT_EQ(d.est.accepted, 22u) << "first fix, re-acquisition, 20 accepted";
    EXPECT_EQ(d.est.reacquired, 1u);
}

TEST(PoseEstimator, WithoutReacquisitionAnOutlierFirstFixLocksTheGateOut)
{
    Drive d(0);
    ASSERT_EQ(d.sample(0.4f, 0.03f, -0.04f), NSNT_FUSE_FIRST_FIX);
    for (int i = 0; i < 50; ++i) {
        ASSERT_EQ(d.truth_sample(), NSNT_FUSE_GATED) << i;
    }
    EXPECT_EQ(d.est.reacquired, 0u);
    EXPECT_NEAR(d.heading_error_rad(), 0.4, 1e-5) << "still the outlier's heading after 2 s";
}

TEST(PoseEstimator, KMinusOneAgreeingSamplesThenAFitOneDoNotRestart)
{
    Drive d(3);
    ASSERT_EQ(d.truth_sample(), NSNT_FUSE_FIRST_FIX);
    ASSERT_EQ(d.truth_sample(), NSNT_FUSE_ACCEPTED);
    // Two samples biased alike (agreeing with each other), then a fit one.
    EXPECT_EQ(d.sample(0.0f, 0.0f, 0.2f), NSNT_FUSE_GATED);
    EXPECT_EQ(d.sample(0.0f, 0.0f, 0.2f), NSNT_FUSE_GATED);
    EXPECT_EQ(d.est.agreeing, 2u);
    EXPECT_EQ(d.truth_sample(), NSNT_FUSE_ACCEPTED);
    EXPECT_EQ(d.est.agreeing, 0u) << "an accepted sample drops the candidate";
    // Two more biased ones count from one again.
    EXPECT_EQ(d.sample(0.0f, 0.0f, 0.2f), NSNT_FUSE_GATED);
    EXPECT_EQ(d.sample(0.0f, 0.0f, 0.2f), NSNT_FUSE_GATED);
    EXPECT_EQ(d.est.reacquired, 0u);
    EXPECT_LT(d.position_error_m(), 1e-3) << "nothing gated moved the estimate";
    // A third in a row: the camera now consistently says otherwise.
    EXPECT_EQ(d.sample(0.0f, 0.0f, 0.2f), NSNT_FUSE_REACQUIRED);
    EXPECT_NEAR(d.position_error_m(), 0.2, 1e-3);
    EXPECT_EQ(d.est.reacquired, 1u);
}

TEST(PoseEstimator, MutuallyInconsistentOutliersNeverRestart)
{
    Drive d(3);
    ASSERT_EQ(d.truth_sample(), NSNT_FUSE_FIRST_FIX);
    ASSERT_EQ(d.truth_sample(), NSNT_FUSE_ACCEPTED);
    // 20 outliers in a row (0.8 s: the gate grows to 0.14 m), each 0.2-0.4 m
    // off on alternate sides, heading within +-0.2 rad: consecutive ones lie
    // 0.4 m or more apart, far outside the gate between them.
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> mag(0.2f, 0.4f), head(-0.2f, 0.2f), along(-0.05f, 0.05f);
    for (int i = 0; i < 20; ++i) {
        const float side = (i % 2 == 0) ? 1.0f : -1.0f;
        ASSERT_EQ(d.sample(head(rng), along(rng), side * mag(rng)), NSNT_FUSE_GATED) << i;
        EXPECT_EQ(d.est.agreeing, 1u) << i;
    }
    EXPECT_EQ(d.est.reacquired, 0u);
    EXPECT_EQ(d.truth_sample(), NSNT_FUSE_ACCEPTED);
    EXPECT_LT(d.position_error_m(), 1e-3);
    // Outliers between fit samples, as the shipped scenarios have them.
    for (int i = 0; i < 30; ++i) {
        EXPECT_EQ(d.sample(0.0f, 0.0f, 0.3f), NSNT_FUSE_GATED) << i;
        EXPECT_EQ(d.truth_sample(), NSNT_FUSE_ACCEPTED) << i;
    }
    EXPECT_EQ(d.est.reacquired, 0u);
}

TEST(PoseEstimator, TheCounterCountsEachReacquisition)
{
    Drive d(2);
    ASSERT_EQ(d.sample(0.5f, 0.0f, 0.0f), NSNT_FUSE_FIRST_FIX);
    EXPECT_EQ(d.truth_sample(), NSNT_FUSE_GATED);
    EXPECT_EQ(d.truth_sample(), NSNT_FUSE_REACQUIRED);
    EXPECT_EQ(d.truth_sample(), NSNT_FUSE_ACCEPTED);
    // Mid-run the camera is moved 0.25 m: after two agreeing samples the estimate follows.
    EXPECT_EQ(d.sample(0.0f, 0.25f, 0.0f), NSNT_FUSE_GATED);
    EXPECT_EQ(d.sample(0.0f, 0.25f, 0.0f), NSNT_FUSE_REACQUIRED);
    EXPECT_EQ(d.sample(0.0f, 0.25f, 0.0f), NSNT_FUSE_ACCEPTED);
    EXPECT_EQ(d.est.reacquired, 2u);
    EXPECT_EQ(d.est.rejected, 2u);
}

TEST(PoseEstimator, TheCandidateFollowsARebaseOfTheClock)
{
    Drive d(3);
    ASSERT_EQ(d.sample(0.4f, 0.0f, 0.0f), NSNT_FUSE_FIRST_FIX);
    EXPECT_EQ(d.truth_sample(), NSNT_FUSE_GATED);
    EXPECT_EQ(d.truth_sample(), NSNT_FUSE_GATED);
    // The clock steps by 2^31 us; the task re-stamps the history, and the
    // candidate with it, so the next sample (of the new clock) still agrees.
    const uint32_t shift_us = 0x80000000u;
    const uint32_t newest_us = d.now_us;
    nsnt_estimator_rebase(&d.est, newest_us + shift_us);
    const uint32_t taken = newest_us - Drive::kLatencyUs;
    const nsnt_pose_t z = Drive::truth(taken);
    EXPECT_EQ(nsnt_estimator_fuse(&d.est, &z, taken + shift_us), NSNT_FUSE_REACQUIRED);
}

} // namespace
