// kernels_q_test.cpp - every kernel of the control core against double
// precision, one test body run for the float core and for its fixed-point
// twin, each with its format's bound (docs/fixed-point.md, "Tested bounds").
// The double expectations are the paper's formulas evaluated here.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "chain_fixtures.hpp"

extern "C" {
#include "nsnt/cascade.h"
#include "nsnt/fixed/cascade_q.h"
#include "nsnt/fixed/controller_q.h"
#include "nsnt/fixed/outer_loop_q.h"
#include "nsnt/fixed/pose_estimator_q.h"
#include "nsnt/fixed/reference_q.h"
#include "nsnt/fixed/velocity_scaling_q.h"
#include "nsnt/fixed/wheel_pi_q.h"
#include "nsnt/outer_loop.h"
#include "nsnt/pose_estimator.h"
#include "nsnt/reference.h"
#include "nsnt/velocity_scaling.h"
#include "nsnt/wheel_pi.h"
}

namespace {

struct Twist {
    double w, v;
};

// The float core behind double in and out.
struct FloatCore {
    static constexpr const char *name = "float";
    // Bounds per kernel (absolute unless named relative).
    // |u0 - u0_exact| <= ||prod J^-1|| (cascade_abs + cascade_rel |phi|)
    static constexpr double cascade_abs = 0.0;
    static constexpr double cascade_rel = 2.0e-6;
    static constexpr double phi = 2.0e-6;         // [rad/s, m/s]
    static constexpr double wheels = 2.0e-5;      // [rad/s]
    static constexpr double ref_pos = 2.0e-6;     // [m]
    static constexpr double ref_theta = 1.0e-6;   // heading error x speed [rad m/s]
    static constexpr double ref_vel = 1.0e-6;     // v error, omega error x speed [m/s, rad m/s^2]
    static constexpr double pi_volt = 1.0e-4;     // [V] after 2000 steps
    static constexpr double predict_pos = 1.0e-5; // [m] after 100 predictions

    static void cascade(const nsnt_chain_t &c, const float *beta, Twist phi, Twist *out)
    {
        nsnt_twist_t u[NSNT_MAX_TRAILERS + 1];
        nsnt_cascade_chain(&c, beta, {static_cast<float>(phi.w), static_cast<float>(phi.v)}, u);
        for (uint16_t i = 0; i <= c.n_trailers; ++i)
            out[i] = {u[i].omega_radps, u[i].v_mps};
    }
    static Twist outer(const nsnt_outer_loop_cfg_t &cfg, const nsnt_ref_sample_t &ref, const nsnt_pose_t &q)
    {
        const nsnt_twist_t p = nsnt_outer_loop(&cfg, &ref, &q);
        return {p.omega_radps, p.v_mps};
    }
    static void scale(const nsnt_tractor_t &t, Twist u0, Twist *u0s, double *s, double *wr, double *wl)
    {
        const nsnt_scaled_command_t c = nsnt_velocity_scale(&t, {static_cast<float>(u0.w), static_cast<float>(u0.v)});
        *u0s = {c.u0s.omega_radps, c.u0s.v_mps};
        *s = c.scale;
        *wr = c.wheels.right_radps;
        *wl = c.wheels.left_radps;
    }
    // Samples the reference at steps [0, n) into theta/x/y/v/w arrays.
    static bool reference(const nsnt_ref_cfg_t &cfg, float rate, uint32_t step, double *q, double *u)
    {
        static nsnt_ref_gen_t gen;
        if (step == 0u) {
            nsnt_ref_init(&gen, &cfg);
            nsnt_ref_set_rate(&gen, rate);
        }
        nsnt_ref_sample_t s;
        if (nsnt_ref_sample_step(&gen, step, &s) != NSNT_OK)
            return false;
        q[0] = s.pose.theta_rad;
        q[1] = s.pose.x_m;
        q[2] = s.pose.y_m;
        u[0] = s.u.omega_radps;
        u[1] = s.u.v_mps;
        return true;
    }
    static double pi_run(const nsnt_wheel_pi_cfg_t &cfg, const double *sp, const double *meas, int n)
    {
        nsnt_wheel_pi_t pi;
        nsnt_wheel_pi_init(&pi, &cfg);
        double v = 0.0;
        for (int k = 0; k < n; ++k)
            v = nsnt_wheel_pi_step_limited(&pi, static_cast<float>(sp[k]), static_cast<float>(meas[k]), 0);
        return v;
    }
    static void predict(const nsnt_estimator_cfg_t &cfg, const nsnt_pose_t &start, double wr, double wl,
                        const float *beta, int n, double *pose)
    {
        static nsnt_estimator_t est;
        nsnt_estimator_init(&est, &cfg, 0u);
        nsnt_estimator_fuse(&est, &start, 0u);
        for (int k = 1; k <= n; ++k)
            nsnt_estimator_predict(&est, static_cast<uint32_t>(k) * 10000u,
                                   {static_cast<float>(wr), static_cast<float>(wl)}, beta);
        const nsnt_pose_t p = nsnt_estimator_pose(&est);
        pose[0] = p.theta_rad;
        pose[1] = p.x_m;
        pose[2] = p.y_m;
    }
    // First fix at start, one still period, then z fused at the newest stamp.
    static nsnt_fuse_result_t fuse(const nsnt_estimator_cfg_t &cfg, const nsnt_pose_t &start, const nsnt_pose_t &z,
                                   double *pose)
    {
        static nsnt_estimator_t est;
        nsnt_estimator_init(&est, &cfg, 0u);
        nsnt_estimator_fuse(&est, &start, 0u);
        const float beta[NSNT_MAX_TRAILERS] = {};
        nsnt_estimator_predict(&est, 10000u, {0.0f, 0.0f}, beta);
        const nsnt_fuse_result_t r = nsnt_estimator_fuse(&est, &z, 10000u);
        const nsnt_pose_t p = nsnt_estimator_pose(&est);
        pose[0] = p.theta_rad;
        pose[1] = p.x_m;
        pose[2] = p.y_m;
        return r;
    }
    // One estimator driven step by step (init, fuse, predict with beta = 0, pose, re-acquisitions).
    static nsnt_estimator_t &drive_state()
    {
        static nsnt_estimator_t est;
        return est;
    }
    static void drive_init(const nsnt_estimator_cfg_t &cfg) { nsnt_estimator_init(&drive_state(), &cfg, 0u); }
    static nsnt_fuse_result_t drive_fuse(const nsnt_pose_t &z, uint32_t capture_us)
    {
        return nsnt_estimator_fuse(&drive_state(), &z, capture_us);
    }
    static void drive_predict(uint32_t t_us, float wheel_radps)
    {
        const float beta[NSNT_MAX_TRAILERS] = {};
        EXPECT_EQ(nsnt_estimator_predict(&drive_state(), t_us, {wheel_radps, wheel_radps}, beta), NSNT_OK);
    }
    static void drive_pose(double *pose)
    {
        const nsnt_pose_t p = nsnt_estimator_pose(&drive_state());
        pose[0] = p.theta_rad;
        pose[1] = p.x_m;
        pose[2] = p.y_m;
    }
    static uint32_t drive_reacquired() { return drive_state().reacquired; }
};

// The fixed core: configuration converted at init, inputs and outputs at the call.
struct FixedCore {
    static constexpr const char *name = "fixed";
    // One LSB of Q16.16 per stage, amplified by the stages ahead of it, and
    // the Q16.16 rounding of the omega row's entries (2^-16 of the grown u_i).
    static constexpr double cascade_abs = 1.0 / 65536.0;
    static constexpr double cascade_rel = 1.0 / 65536.0;
    // Q8.24 poses and reference (6e-8) times the law's gains (k0 |v_r| up to 27 1/(m s) here).
    static constexpr double phi = 1.0e-5;
    // Q16.16 wheel speeds after a Q16.16 division by s.
    static constexpr double wheels = 1.0e-3;
    static constexpr double ref_pos = 5.0e-6;
    static constexpr double ref_theta = 1.0e-6;
    static constexpr double ref_vel = 1.0e-6;
    static constexpr double pi_volt = 5.0e-4;
    static constexpr double predict_pos = 2.0e-4;

    static void cascade(const nsnt_chain_t &c, const float *beta, Twist phi, Twist *out)
    {
        nsnt_chain_q_t cq;
        ASSERT_EQ(nsnt_chain_to_q(&c, &cq).status, NSNT_OK);
        nsnt_q24_t bq[NSNT_MAX_TRAILERS];
        for (uint16_t i = 0; i < c.n_trailers; ++i)
            bq[i] = nsnt_q24_from_float(beta[i]);
        nsnt_twist_q_t u[NSNT_MAX_TRAILERS + 1];
        const nsnt_twist_q24_t p{nsnt_q24_from_float(static_cast<float>(phi.w)),
                                 nsnt_q24_from_float(static_cast<float>(phi.v))};
        nsnt_twist_wide_q_t u0_wide;
        ASSERT_EQ(nsnt_cascade_chain_q(&cq, bq, p, u, &u0_wide), 0);
        for (uint16_t i = 0; i <= c.n_trailers; ++i)
            out[i] = {u[i].omega_radps / 65536.0, u[i].v_mps / 65536.0};
    }
    static Twist outer(const nsnt_outer_loop_cfg_t &cfg, const nsnt_ref_sample_t &ref, const nsnt_pose_t &q)
    {
        nsnt_outer_loop_q_t g;
        EXPECT_EQ(nsnt_outer_loop_to_q(&cfg, &g).status, NSNT_OK);
        nsnt_ref_sample_q_t r;
        r.pose = nsnt_pose_to_q(&ref.pose);
        r.u = {nsnt_q24_from_float(ref.u.omega_radps), nsnt_q24_from_float(ref.u.v_mps)};
        const nsnt_pose_q_t pq = nsnt_pose_to_q(&q);
        const nsnt_twist_q24_t p = nsnt_outer_loop_q(&g, &r, &pq);
        return {p.omega_radps / 16777216.0, p.v_mps / 16777216.0};
    }
    static void scale(const nsnt_tractor_t &t, Twist u0, Twist *u0s, double *s, double *wr, double *wl)
    {
        nsnt_tractor_q_t tq;
        ASSERT_EQ(nsnt_tractor_to_q(&t, &tq).status, NSNT_OK);
        const nsnt_scaled_command_q_t c = nsnt_velocity_scale_q(
            &tq, {nsnt_q16_from_float(static_cast<float>(u0.w)), nsnt_q16_from_float(static_cast<float>(u0.v))});
        ASSERT_EQ(c.saturated, 0);
        *u0s = {nsnt_q16_to_float(c.u0s.omega_radps), nsnt_q16_to_float(c.u0s.v_mps)};
        *s = nsnt_q16_to_float(c.scale);
        *wr = nsnt_q16_to_float(c.wheels.right_radps);
        *wl = nsnt_q16_to_float(c.wheels.left_radps);
    }
    static bool reference(const nsnt_ref_cfg_t &cfg, float rate, uint32_t step, double *q, double *u)
    {
        static nsnt_ref_gen_q_t gen;
        if (step == 0u) {
            nsnt_ref_gen_t f;
            nsnt_ref_init(&f, &cfg);
            nsnt_ref_set_rate(&f, rate);
            EXPECT_EQ(nsnt_ref_gen_to_q(&f, &gen).status, NSNT_OK);
        }
        nsnt_ref_sample_q_t s;
        if (nsnt_ref_sample_step_q(&gen, step, &s) != NSNT_OK)
            return false;
        q[0] = nsnt_q24_to_float(s.pose.theta_rad);
        q[1] = s.pose.x_m / 16777216.0;
        q[2] = s.pose.y_m / 16777216.0;
        u[0] = s.u.omega_radps / 16777216.0;
        u[1] = s.u.v_mps / 16777216.0;
        return true;
    }
    static double pi_run(const nsnt_wheel_pi_cfg_t &cfg, const double *sp, const double *meas, int n)
    {
        nsnt_wheel_pi_cfg_q_t cq;
        EXPECT_EQ(nsnt_wheel_pi_cfg_to_q(&cfg, &cq).status, NSNT_OK);
        nsnt_wheel_pi_q_t pi;
        nsnt_wheel_pi_init_q(&pi, &cq);
        nsnt_q24_t v = 0;
        for (int k = 0; k < n; ++k)
            v = nsnt_wheel_pi_step_limited_q(&pi, nsnt_q16_from_float(static_cast<float>(sp[k])),
                                             nsnt_q16_from_float(static_cast<float>(meas[k])), 0, 1);
        return v / 16777216.0;
    }
    static void predict(const nsnt_estimator_cfg_t &cfg, const nsnt_pose_t &start, double wr, double wl,
                        const float *beta, int n, double *pose)
    {
        nsnt_estimator_cfg_q_t cq;
        ASSERT_EQ(nsnt_estimator_cfg_to_q(&cfg, &cq).status, NSNT_OK);
        static nsnt_estimator_q_t est;
        nsnt_estimator_init_q(&est, &cq, 0u);
        const nsnt_pose_q_t z = nsnt_pose_to_q(&start);
        nsnt_estimator_fuse_q(&est, &z, 0u, 1);
        nsnt_q24_t bq[NSNT_MAX_TRAILERS];
        for (uint16_t i = 0; i < cfg.chain.n_trailers; ++i)
            bq[i] = nsnt_q24_from_float(beta[i]);
        const nsnt_wheel_speeds_q_t w{nsnt_q16_from_float(static_cast<float>(wr)),
                                      nsnt_q16_from_float(static_cast<float>(wl))};
        for (int k = 1; k <= n; ++k)
            nsnt_estimator_predict_q(&est, static_cast<uint32_t>(k) * 10000u, w, bq, 1);
        const nsnt_pose_q_t p = nsnt_estimator_pose_q(&est);
        pose[0] = nsnt_q24_to_float(p.theta_rad);
        pose[1] = p.x_m / 16777216.0;
        pose[2] = p.y_m / 16777216.0;
    }
    static nsnt_fuse_result_t fuse(const nsnt_estimator_cfg_t &cfg, const nsnt_pose_t &start, const nsnt_pose_t &z,
                                   double *pose)
    {
        nsnt_estimator_cfg_q_t cq;
        EXPECT_EQ(nsnt_estimator_cfg_to_q(&cfg, &cq).status, NSNT_OK);
        static nsnt_estimator_q_t est;
        nsnt_estimator_init_q(&est, &cq, 0u);
        const nsnt_pose_q_t s0 = nsnt_pose_to_q(&start);
        nsnt_estimator_fuse_q(&est, &s0, 0u, 1);
        const nsnt_q24_t beta[NSNT_MAX_TRAILERS] = {};
        nsnt_estimator_predict_q(&est, 10000u, {0, 0}, beta, 1);
        const nsnt_pose_q_t zq = nsnt_pose_to_q(&z);
        const nsnt_fuse_result_t r = nsnt_estimator_fuse_q(&est, &zq, 10000u, 1);
        const nsnt_pose_q_t p = nsnt_estimator_pose_q(&est);
        pose[0] = p.theta_rad / 16777216.0;
        pose[1] = p.x_m / 16777216.0;
        pose[2] = p.y_m / 16777216.0;
        return r;
    }
    static nsnt_estimator_q_t &drive_state()
    {
        static nsnt_estimator_q_t est;
        return est;
    }
    static void drive_init(const nsnt_estimator_cfg_t &cfg)
    {
        nsnt_estimator_cfg_q_t cq;
        ASSERT_EQ(nsnt_estimator_cfg_to_q(&cfg, &cq).status, NSNT_OK);
        EXPECT_EQ(cq.reacquire_fixes, cfg.reacquire_fixes);
        nsnt_estimator_init_q(&drive_state(), &cq, 0u);
    }
    static nsnt_fuse_result_t drive_fuse(const nsnt_pose_t &z, uint32_t capture_us)
    {
        const nsnt_pose_q_t zq = nsnt_pose_to_q(&z);
        return nsnt_estimator_fuse_q(&drive_state(), &zq, capture_us, 1);
    }
    static void drive_predict(uint32_t t_us, float wheel_radps)
    {
        const nsnt_q24_t beta[NSNT_MAX_TRAILERS] = {};
        const nsnt_q16_t w = nsnt_q16_from_float(wheel_radps);
        EXPECT_EQ(nsnt_estimator_predict_q(&drive_state(), t_us, {w, w}, beta, 1), NSNT_OK);
    }
    static void drive_pose(double *pose)
    {
        const nsnt_pose_q_t p = nsnt_estimator_pose_q(&drive_state());
        pose[0] = p.theta_rad / 16777216.0;
        pose[1] = p.x_m / 16777216.0;
        pose[2] = p.y_m / 16777216.0;
    }
    static uint32_t drive_reacquired() { return drive_state().reacquired; }
};

template <typename Core>
class Kernels : public ::testing::Test {};
using Cores = ::testing::Types<FloatCore, FixedCore>;
TYPED_TEST_SUITE(Kernels, Cores);

// u_{i-1} = J_i^-1(beta_i) u_i in double (eq. 4).
Twist j_inv_d(double L, double Lh, double beta, Twist u)
{
    const double c = std::cos(beta), s = std::sin(beta);
    return {-(L / Lh) * c * u.w + s / Lh * u.v, L * s * u.w + c * u.v};
}

TYPED_TEST(Kernels, CascadeMatchesDoubleWithinItsFormatTimesTheGain)
{
    std::mt19937 rng(21);
    std::uniform_real_distribution<float> beta_d(-1.2f, 1.2f);
    std::uniform_real_distribution<float> phi_d(-0.5f, 0.5f);
    double worst = 0.0, worst_gain = 0.0;
    for (uint16_t n = 1; n <= 8; ++n) {
        for (int trial = 0; trial < 200; ++trial) {
            const nsnt_chain_t c = nsnt_test::random_chain(rng, n, (trial % 2) ? 1.0f : -1.0f, 0.1f, 0.9f);
            float beta[NSNT_MAX_TRAILERS];
            for (uint16_t i = 0; i < n; ++i)
                beta[i] = beta_d(rng);
            const Twist phi{phi_d(rng), phi_d(rng)};
            Twist u[NSNT_MAX_TRAILERS + 1];
            TypeParam::cascade(c, beta, phi, u);
            // The double cascade and its gain ||prod J^-1|| (the worst
            // amplification of an error at any stage is at most this).
            Twist e = phi;
            nsnt_test::Mat2d p{1, 0, 0, 1};
            for (uint16_t i = n; i > 0; --i) {
                e = j_inv_d(c.L_m[i - 1], c.Lh_m[i - 1], beta[i - 1], e);
                const double cb = std::cos(beta[i - 1]), sb = std::sin(beta[i - 1]);
                const double L = c.L_m[i - 1], Lh = c.Lh_m[i - 1];
                p = nsnt_test::mul({-(L / Lh) * cb, sb / Lh, L * sb, cb}, p);
            }
            const double gain = std::max(1.0, nsnt_test::norm2(p));
            // A rounding at stage k reaches u_0 through J_1^-1 ... J_k^-1:
            // the sum of those partial gains bounds the absolute part.
            nsnt_test::Mat2d left{1, 0, 0, 1};
            double partial_sum = 1.0;
            for (uint16_t i = 0; i < n; ++i) {
                const double cb = std::cos(beta[i]), sb = std::sin(beta[i]);
                const double L = c.L_m[i], Lh = c.Lh_m[i];
                left = nsnt_test::mul(left, {-(L / Lh) * cb, sb / Lh, L * sb, cb});
                partial_sum += nsnt_test::norm2(left);
            }
            const double bound =
                partial_sum * TypeParam::cascade_abs + gain * TypeParam::cascade_rel * std::hypot(phi.w, phi.v);
            const double err = std::max(std::fabs(u[0].w - e.w), std::fabs(u[0].v - e.v)) / bound;
            worst = std::max(worst, err);
            worst_gain = std::max(worst_gain, gain);
        }
    }
    std::printf("%s cascade: worst |u0 - u0_double| is %.3g of its bound (sum of partial gains) %.3g + gain %.3g "
                "|phi|, gains up to %.0f\n",
                TypeParam::name, worst, TypeParam::cascade_abs, TypeParam::cascade_rel, worst_gain);
    EXPECT_LT(worst, 1.0);
}

// Chains of large gain (N equal trailers of L = 2 Lh, u_0 up to ~1e6): the
// fixed cascade carries them with its shared exponent and the wide Velocity
// Scaling Block gives the wheel-limited command of double, never saturated.
TEST(FixedCascade, ALargeGainChainIsScaledLikeDouble)
{
    const nsnt_tractor_t t{0.05f, 0.3f, 10.0f};
    nsnt_tractor_q_t tq;
    ASSERT_EQ(nsnt_tractor_to_q(&t, &tq).status, NSNT_OK);
    std::mt19937 rng(27);
    std::uniform_real_distribution<float> beta_d(-0.5f, 0.5f);
    std::uniform_real_distribution<float> phi_d(-0.5f, 0.5f);
    double worst = 0.0;
    int beyond_q16 = 0;
    for (uint16_t n : {3, 10, 15, 20}) {
        nsnt_chain_t c{};
        c.n_trailers = n;
        for (uint16_t i = 0; i < n; ++i) {
            c.L_m[i] = 0.3f;
            c.Lh_m[i] = 0.15f;
        }
        nsnt_chain_q_t cq;
        ASSERT_EQ(nsnt_chain_to_q(&c, &cq).status, NSNT_OK);
        for (int trial = 0; trial < 200; ++trial) {
            float beta[NSNT_MAX_TRAILERS];
            nsnt_q24_t bq[NSNT_MAX_TRAILERS];
            for (uint16_t i = 0; i < n; ++i) {
                beta[i] = beta_d(rng);
                bq[i] = nsnt_q24_from_float(beta[i]);
            }
            const nsnt_twist_q24_t p{nsnt_q24_from_float(phi_d(rng)), nsnt_q24_from_float(phi_d(rng))};
            Twist e{p.omega_radps / 16777216.0, p.v_mps / 16777216.0};
            for (uint16_t i = n; i > 0; --i)
                e = j_inv_d(c.L_m[i - 1], c.Lh_m[i - 1], beta[i - 1], e);
            const double r = t.wheel_radius_m, b = t.track_width_m;
            const double wr_d = (e.v + e.w * b / 2) / r, wl_d = (e.v - e.w * b / 2) / r;
            const double s_d = std::max({1.0, std::fabs(wr_d) / 10.0, std::fabs(wl_d) / 10.0});
            beyond_q16 += (std::fabs(e.w) > 32768.0 || std::fabs(e.v) > 32768.0) ? 1 : 0;

            nsnt_twist_q_t u[NSNT_MAX_TRAILERS + 1];
            nsnt_twist_wide_q_t u0;
            ASSERT_EQ(nsnt_cascade_chain_q(&cq, bq, p, u, &u0), 0);
            const nsnt_scaled_command_q_t cmd = nsnt_velocity_scale_wide_q(&tq, &u0);
            ASSERT_EQ(cmd.saturated, 0) << "N = " << n << ", trial " << trial;
            // The omega row's entries are Q16.16 (-(L/Lh) cos, sin/Lh): a
            // relative 2^-16 per stage, to the command of at most omega_m.
            const double bound = 1.0e-3 + 2.0 * n * std::ldexp(1.0, -16) * 10.0;
            const double err = std::max({std::fabs(cmd.wheels.right_radps / 65536.0 - wr_d / s_d),
                                         std::fabs(cmd.wheels.left_radps / 65536.0 - wl_d / s_d),
                                         std::fabs(cmd.u0s.omega_radps / 65536.0 - e.w / s_d),
                                         std::fabs(cmd.u0s.v_mps / 65536.0 - e.v / s_d)});
            worst = std::max(worst, err / bound);
        }
    }
    std::printf("fixed cascade of large gain (N up to 20): worst command error %.3g of its bound 1e-3 + 2 N 2^-16 "
                "omega_m; %d of 800 u0 beyond Q16.16\n",
                worst, beyond_q16);
    EXPECT_GT(beyond_q16, 100); // the wide path is exercised
    EXPECT_LT(worst, 1.0);
}

// Phi^S and Kanayama in double (outer_loop.h).
Twist phi_d(const nsnt_outer_loop_cfg_t &g, const nsnt_ref_sample_t &r, const nsnt_pose_t &q)
{
    const double et = static_cast<double>(r.pose.theta_rad) - q.theta_rad;
    const double ex = static_cast<double>(r.pose.x_m) - q.x_m, ey = static_cast<double>(r.pose.y_m) - q.y_m;
    const double c = std::cos(static_cast<double>(q.theta_rad)), s = std::sin(static_cast<double>(q.theta_rad));
    const double along = ex * c + ey * s, across = -ex * s + ey * c;
    const double wr = r.u.omega_radps, vr = r.u.v_mps;
    if (g.law == NSNT_LAW_SAMSON) {
        const double k0 = g.samson.k0_pm2;
        const double k = 2.0 * g.samson.xi * std::sqrt(wr * wr + k0 * vr * vr);
        const double sinc = (et == 0.0) ? 1.0 : std::sin(et) / et;
        return {wr + k0 * vr * across * sinc + k * et, vr * std::cos(et) + k * along};
    }
    return {wr + vr * g.kanayama.ky_pm2 * across + std::fabs(vr) * g.kanayama.ktheta_pm * std::sin(et),
            vr * std::cos(et) + g.kanayama.kx_ps * along};
}

TYPED_TEST(Kernels, OuterLoopsMatchDouble)
{
    std::mt19937 rng(23);
    std::uniform_real_distribution<float> err(-0.1f, 0.1f);
    std::uniform_real_distribution<float> head(-3.0f, 3.0f);
    std::uniform_real_distribution<float> speed(-0.3f, 0.3f);
    nsnt_outer_loop_cfg_t cfgs[2]{};
    cfgs[0].law = NSNT_LAW_SAMSON;
    cfgs[0].samson = {90.0f, 1.0f};
    cfgs[1].law = NSNT_LAW_KANAYAMA;
    cfgs[1].kanayama = {2.0f, 40.0f, 5.0f};
    double worst = 0.0;
    for (const auto &cfg : cfgs) {
        for (int k = 0; k < 20000; ++k) {
            nsnt_ref_sample_t r{{head(rng), 1.0f + err(rng) * 10.0f, -0.5f + err(rng) * 10.0f},
                                {speed(rng), speed(rng)}};
            const nsnt_pose_t q{r.pose.theta_rad + err(rng) * 3.0f, r.pose.x_m + err(rng), r.pose.y_m + err(rng)};
            const Twist got = TypeParam::outer(cfg, r, q);
            const Twist want = phi_d(cfg, r, q);
            worst = std::max(worst, std::max(std::fabs(got.w - want.w), std::fabs(got.v - want.v)));
        }
    }
    std::printf("%s outer loops: worst |phi - phi_double| = %.3g (bound %.3g)\n", TypeParam::name, worst,
                TypeParam::phi);
    EXPECT_LT(worst, TypeParam::phi);
}

TYPED_TEST(Kernels, VelocityScalingMatchesDouble)
{
    const nsnt_tractor_t t{0.05f, 0.3f, 10.0f};
    std::mt19937 rng(25);
    std::uniform_real_distribution<float> w(-20.0f, 20.0f);
    std::uniform_real_distribution<float> v(-3.0f, 3.0f);
    double worst = 0.0;
    for (int k = 0; k < 20000; ++k) {
        const Twist u0{w(rng), v(rng)};
        Twist u0s{};
        double s = 0, wr = 0, wl = 0;
        TypeParam::scale(t, u0, &u0s, &s, &wr, &wl);
        const double r = t.wheel_radius_m, b = t.track_width_m;
        const double wr_d = (u0.v + u0.w * b / 2) / r, wl_d = (u0.v - u0.w * b / 2) / r;
        const double s_d = std::max({1.0, std::fabs(wr_d) / 10.0, std::fabs(wl_d) / 10.0});
        worst = std::max({worst, std::fabs(wr - wr_d / s_d), std::fabs(wl - wl_d / s_d),
                          std::fabs(u0s.w - u0.w / s_d) * 10.0, std::fabs(u0s.v - u0.v / s_d) * 10.0});
        EXPECT_LE(std::max(std::fabs(wr), std::fabs(wl)), 10.0 + TypeParam::wheels);
    }
    std::printf("%s velocity scaling: worst wheel error %.3g rad/s (bound %.3g)\n", TypeParam::name, worst,
                TypeParam::wheels);
    EXPECT_LT(worst, TypeParam::wheels);
}

TYPED_TEST(Kernels, ReferenceMatchesDoubleOverAThousandSeconds)
{
    // EA's Lissajous, backward, at 100 Hz; and a line.
    nsnt_ref_cfg_t liss{};
    liss.kind = NSNT_REF_LISSAJOUS;
    liss.direction = NSNT_DIR_BACKWARD;
    liss.lissajous = {0.4f, 0.3f, 0.1f, 0.15f, 0.0f, 0.0f, 0.0f, 0.0f};
    double worst_pos = 0, worst_th = 0, worst_vel = 0;
    double q[3], u[2];
    double theta_prev = 0.0;
    for (uint32_t k = 0; k < 100000u; k += 1u) {
        ASSERT_TRUE(TypeParam::reference(liss, 100.0f, k, q, u));
        const double t = k / 100.0;
        const double x = 0.4 * std::sin(0.1 * t), y = 0.3 * std::sin(0.15 * t);
        const double dx = 0.04 * std::cos(0.1 * t), dy = 0.045 * std::cos(0.15 * t);
        const double ddx = -0.004 * std::sin(0.1 * t), ddy = -0.00675 * std::sin(0.15 * t);
        const double sp = std::hypot(dx, dy);
        double th = std::atan2(dy, dx) + 3.14159265358979323846;
        th += 2.0 * 3.14159265358979323846 * std::round((theta_prev - th) / (2.0 * 3.14159265358979323846));
        theta_prev = q[0];
        worst_pos = std::max({worst_pos, std::fabs(q[1] - x), std::fabs(q[2] - y)});
        // Near the slowest points the heading is ill-conditioned (an error
        // of the velocity vector over the speed): weighted by the speed.
        worst_th = std::max(worst_th, std::fabs(q[0] - th) * sp);
        worst_vel =
            std::max({worst_vel, std::fabs(u[1] + sp), std::fabs(u[0] - (dx * ddy - dy * ddx) / (sp * sp)) * sp});
    }
    std::printf("%s reference (EA, 1000 s): worst position %.3g m, heading x speed %.3g, velocity %.3g\n",
                TypeParam::name, worst_pos, worst_th, worst_vel);
    EXPECT_LT(worst_pos, TypeParam::ref_pos);
    EXPECT_LT(worst_th, TypeParam::ref_theta);
    EXPECT_LT(worst_vel, TypeParam::ref_vel);
}

TYPED_TEST(Kernels, LineReferenceMatchesDoubleOverAThousandSeconds)
{
    nsnt_ref_cfg_t line{};
    line.kind = NSNT_REF_LINE;
    line.direction = NSNT_DIR_FORWARD;
    line.line = {-2.0f, 1.0f, 0.3f, 0.07f};
    double worst_pos = 0, worst_th = 0;
    double q[3], u[2];
    for (uint32_t k = 0; k < 100000u; k += 7u) {
        ASSERT_TRUE(TypeParam::reference(line, 100.0f, k == 0u ? 0u : k, q, u));
        const double t = k / 100.0;
        const double x = -2.0 + 0.07 * t * std::cos(0.3), y = 1.0 + 0.07 * t * std::sin(0.3);
        worst_pos = std::max({worst_pos, std::fabs(q[1] - x), std::fabs(q[2] - y)});
        worst_th = std::max(worst_th, std::fabs(q[0] - 0.3));
        EXPECT_NEAR(u[1], 0.07, 1e-6);
        EXPECT_NEAR(u[0], 0.0, 1e-6);
    }
    std::printf("%s line reference (70 m, 1000 s): worst position %.3g m, heading %.3g rad\n", TypeParam::name,
                worst_pos, worst_th);
    // Float: t = k dt in float (24 bits of 1000 s); fixed: the advance per period in Q32.32.
    EXPECT_LT(worst_pos, 2.0e-5);
    EXPECT_LT(worst_th, 1.0e-6);
}

TYPED_TEST(Kernels, WheelPiMatchesDoubleOverTwoSeconds)
{
    const nsnt_wheel_pi_cfg_t cfg{4.0f, 330.0f, 24.0f, 0.001f};
    const int n = 2000;
    std::vector<double> sp(n), meas(n);
    for (int k = 0; k < n; ++k) {
        sp[k] = 8.0 * std::sin(0.003 * k);
        meas[k] = 8.0 * std::sin(0.003 * k - 0.05) + 0.01 * std::cos(0.7 * k);
    }
    const double got = TypeParam::pi_run(cfg, sp.data(), meas.data(), n);
    // The PI in double, with the same conditional integration.
    double integ = 0.0, out = 0.0;
    for (int k = 0; k < n; ++k) {
        const double e = static_cast<float>(sp[k]) - static_cast<double>(static_cast<float>(meas[k]));
        const double cand = std::clamp(integ + 330.0 * 0.001 * e, -24.0, 24.0);
        const double unc = 4.0 * e + cand;
        if (!((unc > 24.0 && e > 0) || (unc < -24.0 && e < 0)))
            integ = cand;
        out = std::clamp(4.0 * e + integ, -24.0, 24.0);
    }
    std::printf("%s wheel PI: |V - V_double| after %d steps = %.3g V (bound %.3g)\n", TypeParam::name, n,
                std::fabs(got - out), TypeParam::pi_volt);
    EXPECT_LT(std::fabs(got - out), TypeParam::pi_volt);
}

nsnt_estimator_cfg_t ea_estimator_cfg()
{
    nsnt_estimator_cfg_t cfg{};
    cfg.chain.n_trailers = 3;
    const float L[3] = {0.229f, 0.229f, 0.229f}, Lh[3] = {0.048f, 0.048f, 0.032f};
    for (int i = 0; i < 3; ++i) {
        cfg.chain.L_m[i] = L[i];
        cfg.chain.Lh_m[i] = Lh[i];
    }
    cfg.tractor = {0.05f, 0.3f, 10.0f};
    cfg.gain_position = 0.05f;
    cfg.gain_heading = 0.03f;
    cfg.gate_position_m = 0.03f;
    cfg.gate_heading_rad = 0.15f;
    cfg.gate_growth_mps = 0.01f;
    cfg.silence_timeout_s = 5.0f;
    cfg.compensate_latency = 1;
    cfg.period_us = 10000u;
    return cfg;
}

TYPED_TEST(Kernels, FusionAppliesTheGainsAndTheGateLikeDouble)
{
    const nsnt_estimator_cfg_t cfg = ea_estimator_cfg();
    const nsnt_pose_t start{0.5f, 0.1f, -0.2f};
    std::mt19937 rng(27);
    std::uniform_real_distribution<float> d(-0.03f, 0.03f);
    double worst = 0.0;
    int accepted = 0, gated = 0;
    for (int k = 0; k < 200; ++k) {
        const nsnt_pose_t z{start.theta_rad + 5.0f * d(rng), start.x_m + d(rng), start.y_m + d(rng)};
        double pose[3] = {0.0, 0.0, 0.0};
        const nsnt_fuse_result_t r = TypeParam::fuse(cfg, start, z, pose);
        const double dx = static_cast<double>(z.x_m) - start.x_m, dy = static_cast<double>(z.y_m) - start.y_m;
        const double dth = static_cast<double>(z.theta_rad) - start.theta_rad;
        // The gate 10 ms after the fix: 0.03 m + 0.01 m/s x 0.01 s, heading scaled alike.
        const double gate_m = 0.03 + 0.01 * 0.01, gate_rad = 0.15 * gate_m / 0.03;
        const bool inside = std::hypot(dx, dy) <= gate_m && std::fabs(dth) <= gate_rad;
        if (std::fabs(std::hypot(dx, dy) - gate_m) < 1e-6 || std::fabs(std::fabs(dth) - gate_rad) < 1e-6)
            continue; // on the gate's edge either answer is right
        ASSERT_EQ(r, inside ? NSNT_FUSE_ACCEPTED : NSNT_FUSE_GATED) << k;
        ++(inside ? accepted : gated);
        // Accepted at the newest pose: a share K of the innovation, nothing moved otherwise.
        const double kp = inside ? 0.05 : 0.0, kt = inside ? 0.03 : 0.0;
        worst = std::max({worst, std::fabs(pose[0] - (start.theta_rad + kt * dth)),
                          std::fabs(pose[1] - (start.x_m + kp * dx)), std::fabs(pose[2] - (start.y_m + kp * dy))});
    }
    std::printf("%s fusion: worst pose error %.3g (bound %.3g)\n", TypeParam::name, worst,
                TypeParam::predict_pos / 20.0);
    EXPECT_LT(worst, TypeParam::predict_pos / 20.0);
    EXPECT_GT(accepted, 20);
    EXPECT_GT(gated, 20);
}

TYPED_TEST(Kernels, PredictorMatchesDoubleOverOneSecond)
{
    const nsnt_estimator_cfg_t cfg = ea_estimator_cfg();
    const float L[3] = {0.229f, 0.229f, 0.229f}, Lh[3] = {0.048f, 0.048f, 0.032f};
    const float beta[3] = {0.2f, -0.1f, 0.3f};
    const nsnt_pose_t start{0.5f, 0.1f, -0.2f};
    const double wr = 3.0, wl = 2.0;
    double pose[3] = {0.0, 0.0, 0.0};
    TypeParam::predict(cfg, start, wr, wl, beta, 100, pose);
    // Double: u0 from the wheels, u_N = J_N ... J_1 u0, midpoint integration.
    Twist u{0.05 * (wr - wl) / 0.3, 0.5 * 0.05 * (wr + wl)};
    for (int i = 0; i < 3; ++i) {
        const double c = std::cos(static_cast<double>(beta[i])), s = std::sin(static_cast<double>(beta[i]));
        u = {-(static_cast<double>(Lh[i]) / L[i]) * c * u.w + s / L[i] * u.v,
             static_cast<double>(Lh[i]) * s * u.w + c * u.v};
    }
    double th = start.theta_rad, x = start.x_m, y = start.y_m;
    for (int k = 0; k < 100; ++k) {
        const double mid = th + 0.5 * u.w * 0.01;
        th += u.w * 0.01;
        x += u.v * 0.01 * std::cos(mid);
        y += u.v * 0.01 * std::sin(mid);
    }
    const double err = std::max(std::fabs(pose[1] - x), std::fabs(pose[2] - y));
    std::printf("%s predictor: position error after 100 periods %.3g m, heading %.3g rad (bound %.3g m)\n",
                TypeParam::name, err, std::fabs(pose[0] - th), TypeParam::predict_pos);
    EXPECT_LT(err, TypeParam::predict_pos);
    EXPECT_LT(std::fabs(pose[0] - th), TypeParam::predict_pos * 10.0);
}

// The chain drives straight (beta = 0, both wheels 2 rad/s: 0.1 m/s) along
// heading 0.5 from (0.1, -0.2); every 40 ms the camera sends the pose taken
// 80 ms earlier, sample i offset by offsets[i] (theta, x, y). Writes each
// sample's result and the final |estimate - truth| (position, heading).
template <typename Core>
void drive_straight(const nsnt_estimator_cfg_t &cfg, const std::vector<std::array<float, 3>> &offsets,
                    std::vector<nsnt_fuse_result_t> *results, double *position_error_m, double *heading_error_rad)
{
    const double theta = 0.5, v = 0.1;
    auto truth = [&](uint32_t t_us, double *q) {
        q[0] = theta;
        q[1] = 0.1 + v * 1e-6 * t_us * std::cos(theta);
        q[2] = -0.2 + v * 1e-6 * t_us * std::sin(theta);
    };
    Core::drive_init(cfg);
    uint32_t now_us = 80000u;
    for (const auto &o : offsets) {
        const uint32_t taken_us = now_us - 80000u;
        double q[3];
        truth(taken_us, q);
        const nsnt_pose_t z{static_cast<float>(q[0]) + o[0], static_cast<float>(q[1]) + o[1],
                            static_cast<float>(q[2]) + o[2]};
        results->push_back(Core::drive_fuse(z, taken_us));
        for (int k = 0; k < 4; ++k) {
            now_us += 10000u;
            Core::drive_predict(now_us, 2.0f);
        }
    }
    double q[3], p[3];
    truth(now_us, q);
    Core::drive_pose(p);
    *position_error_m = std::hypot(p[1] - q[1], p[2] - q[2]);
    *heading_error_rad = std::fabs(p[0] - q[0]);
}

TYPED_TEST(Kernels, AnOutlierFirstFixIsReplacedAfterThreeAgreeingSamples)
{
    nsnt_estimator_cfg_t cfg = ea_estimator_cfg();
    cfg.reacquire_fixes = 3;
    // The first sample off as EA seed 90's: 0.24 rad (gate 0.15) and 5 cm; then the truth.
    std::vector<std::array<float, 3>> offsets(40, {0.0f, 0.0f, 0.0f});
    offsets[0] = {0.24f, 0.03f, 0.04f};
    std::vector<nsnt_fuse_result_t> r;
    double pos_err = 0.0, head_err = 0.0;
    drive_straight<TypeParam>(cfg, offsets, &r, &pos_err, &head_err);
    ASSERT_EQ(r.size(), offsets.size());
    EXPECT_EQ(r[0], NSNT_FUSE_FIRST_FIX);
    EXPECT_EQ(r[1], NSNT_FUSE_GATED);
    EXPECT_EQ(r[2], NSNT_FUSE_GATED);
    EXPECT_EQ(r[3], NSNT_FUSE_REACQUIRED);
    for (std::size_t i = 4; i < r.size(); ++i) {
        EXPECT_EQ(r[i], NSNT_FUSE_ACCEPTED) << i;
    }
    EXPECT_EQ(TypeParam::drive_reacquired(), 1u);
    std::printf("%s re-acquisition: position error %.3g m, heading %.3g rad after 1.6 s (bound %.3g m)\n",
                TypeParam::name, pos_err, head_err, TypeParam::predict_pos);
    EXPECT_LT(pos_err, TypeParam::predict_pos);
    EXPECT_LT(head_err, TypeParam::predict_pos);

    // Off (K = 0): the same samples lock the gate out.
    cfg.reacquire_fixes = 0;
    r.clear();
    drive_straight<TypeParam>(cfg, offsets, &r, &pos_err, &head_err);
    for (std::size_t i = 1; i < r.size(); ++i) {
        EXPECT_EQ(r[i], NSNT_FUSE_GATED) << i;
    }
    EXPECT_EQ(TypeParam::drive_reacquired(), 0u);
}

TYPED_TEST(Kernels, AlternatingOutliersDoNotRestart)
{
    nsnt_estimator_cfg_t cfg = ea_estimator_cfg();
    cfg.reacquire_fixes = 3;
    // Two fit samples, then 12 outliers 6-10 cm off on alternate sides, then fit ones.
    std::vector<std::array<float, 3>> offsets(30, {0.0f, 0.0f, 0.0f});
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> mag(0.06f, 0.1f), head(-0.1f, 0.1f);
    for (int i = 2; i < 14; ++i) {
        offsets[static_cast<std::size_t>(i)] = {head(rng), 0.0f, (i % 2 == 0 ? 1.0f : -1.0f) * mag(rng)};
    }
    std::vector<nsnt_fuse_result_t> r;
    double pos_err = 0.0, head_err = 0.0;
    drive_straight<TypeParam>(cfg, offsets, &r, &pos_err, &head_err);
    for (std::size_t i = 2; i < 14; ++i) {
        EXPECT_EQ(r[i], NSNT_FUSE_GATED) << i;
    }
    for (std::size_t i = 14; i < r.size(); ++i) {
        EXPECT_EQ(r[i], NSNT_FUSE_ACCEPTED) << i;
    }
    EXPECT_EQ(TypeParam::drive_reacquired(), 0u);
    EXPECT_LT(pos_err, TypeParam::predict_pos);
}

} // namespace
