// outer_loop_test.cpp - the exchangeable unicycle laws: P2 (Phi = u_Nr on the
// reference), P3 (a unicycle driven by Phi converges, forward and backward),
// the safe sin(x)/x, and gain checks.
#include <gtest/gtest.h>

#include <cmath>

extern "C" {
#include "nsnt/mathf.h"
#include "nsnt/outer_loop.h"
}

namespace {

nsnt_outer_loop_cfg_t samson_cfg()
{
    nsnt_outer_loop_cfg_t c{};
    c.law = NSNT_LAW_SAMSON;
    c.samson = {90.0f, 1.0f};
    return c;
}

nsnt_outer_loop_cfg_t kanayama_cfg()
{
    nsnt_outer_loop_cfg_t c{};
    c.law = NSNT_LAW_KANAYAMA;
    c.kanayama = {3.0f, 200.0f, 20.0f};
    return c;
}

TEST(Sinc, MatchesSinOverXAndIsOneAtZero)
{
    EXPECT_FLOAT_EQ(nsnt_sincf(0.0f), 1.0f);
    for (double x : {1e-8, 1e-5, 3e-3, 9.99e-3, 1.001e-2, 0.1, 1.0, -2.5, 3.0}) {
        EXPECT_NEAR(nsnt_sincf(static_cast<float>(x)), std::sin(x) / x, 2e-7) << "x = " << x;
    }
}

TEST(OuterLoop, OnTheReferenceEveryLawReturnsTheReferenceVelocity)
{
    nsnt_ref_sample_t ref{};
    ref.pose = {2.0f, 0.3f, -0.1f};
    ref.u = {0.05f, -0.04f};
    for (const nsnt_outer_loop_cfg_t &cfg : {samson_cfg(), kanayama_cfg()}) {
        const nsnt_twist_t phi = nsnt_outer_loop(&cfg, &ref, &ref.pose);
        EXPECT_FLOAT_EQ(phi.omega_radps, ref.u.omega_radps) << nsnt_law_name(cfg.law);
        EXPECT_FLOAT_EQ(phi.v_mps, ref.u.v_mps) << nsnt_law_name(cfg.law);
    }
}

TEST(OuterLoop, SamsonMatchesThePaperFormulaAtAnOffReferencePoint)
{
    // Sec. VI, written out here in double from the paper.
    const double k0 = 90, xi = 1, wr = 0.07, vr = -0.05;
    const double thr = 0.4, xr = 0.1, yr = 0.2, th = 0.3, x = 0.12, y = 0.17;
    const double et = thr - th, ex = xr - x, ey = yr - y;
    const double e2 = ex * std::cos(th) + ey * std::sin(th);
    const double e3 = -ex * std::sin(th) + ey * std::cos(th);
    const double k = 2 * xi * std::sqrt(wr * wr + k0 * vr * vr);
    const double w = wr + k0 * vr * e3 * std::sin(et) / et + k * et;
    const double v = vr * std::cos(et) + k * e2;

    nsnt_ref_sample_t ref{};
    ref.pose = {0.4f, 0.1f, 0.2f};
    ref.u = {0.07f, -0.05f};
    const nsnt_pose_t q{0.3f, 0.12f, 0.17f};
    const nsnt_outer_loop_cfg_t cfg = samson_cfg();
    const nsnt_twist_t phi = nsnt_outer_loop(&cfg, &ref, &q);
    EXPECT_NEAR(phi.omega_radps, w, 1e-6);
    EXPECT_NEAR(phi.v_mps, v, 1e-6);
}

TEST(OuterLoop, GivenTheReferenceHeadingsSineAndCosineEachLawMatchesThePaperFormula)
{
    // The laws take sin/cos(e_theta) from those of theta_Nr and theta_N
    // (the difference formulas); written out here in double directly.
    const double wr = 0.07, vr = -0.05, thr = 2.9, xr = 0.1, yr = 0.2, th = 2.5, x = 0.12, y = 0.17;
    const double et = thr - th, ex = xr - x, ey = yr - y;
    const double e2 = ex * std::cos(th) + ey * std::sin(th);
    const double e3 = -ex * std::sin(th) + ey * std::cos(th);
    nsnt_ref_sample_t ref{};
    ref.pose = {2.9f, 0.1f, 0.2f};
    ref.u = {0.07f, -0.05f};
    const nsnt_pose_t q{2.5f, 0.12f, 0.17f};
    const nsnt_sincos_t ref_sc{static_cast<float>(std::sin(thr)), static_cast<float>(std::cos(thr))};

    const nsnt_outer_loop_cfg_t s = samson_cfg();
    const double k = 2 * 1.0 * std::sqrt(wr * wr + 90.0 * vr * vr);
    const nsnt_twist_t phi_s = nsnt_outer_loop_sc(&s, &ref, ref_sc, &q);
    EXPECT_NEAR(phi_s.omega_radps, wr + 90.0 * vr * e3 * std::sin(et) / et + k * et, 1e-6);
    EXPECT_NEAR(phi_s.v_mps, vr * std::cos(et) + k * e2, 1e-6);

    const nsnt_outer_loop_cfg_t kc = kanayama_cfg();
    const nsnt_twist_t phi_k = nsnt_outer_loop_sc(&kc, &ref, ref_sc, &q);
    EXPECT_NEAR(phi_k.omega_radps, wr + vr * 200.0 * e3 + std::fabs(vr) * 20.0 * std::sin(et), 1e-6);
    EXPECT_NEAR(phi_k.v_mps, vr * std::cos(et) + 3.0 * e2, 1e-6);

    // The entry that reduces theta_Nr itself gives the same command.
    const nsnt_twist_t again = nsnt_outer_loop(&kc, &ref, &q);
    EXPECT_NEAR(again.omega_radps, phi_k.omega_radps, 1e-6);
    EXPECT_NEAR(again.v_mps, phi_k.v_mps, 1e-6);
}

// Drives a unicycle (eq. 2) with u = Phi along a circle reference and returns
// the final position error [m]; RK4 in double, Phi held per 10 ms period.
double unicycle_closed_loop(const nsnt_outer_loop_cfg_t &cfg, double v_r, double t_end_s)
{
    const double w_r = 0.2; // circle of radius |v_r / w_r|
    const double backward = v_r < 0 ? M_PI : 0.0;
    auto ref_at = [&](double t) {
        // Reference posture on the circle, heading continuous.
        const double psi = w_r * t; // direction of travel
        const double R = std::fabs(v_r) / w_r;
        nsnt_ref_sample_t r{};
        r.pose.theta_rad = static_cast<float>(psi + backward);
        r.pose.x_m = static_cast<float>(R * std::sin(psi));
        r.pose.y_m = static_cast<float>(R * (1.0 - std::cos(psi)));
        r.u = {static_cast<float>(w_r), static_cast<float>(v_r)};
        return r;
    };
    double th = backward + 0.3, x = -0.1, y = 0.08; // start off the reference
    const double dt = 0.01;
    for (double t = 0; t < t_end_s; t += dt) {
        const nsnt_ref_sample_t r = ref_at(t);
        const nsnt_pose_t q{static_cast<float>(th), static_cast<float>(x), static_cast<float>(y)};
        const nsnt_twist_t u = nsnt_outer_loop(&cfg, &r, &q);
        auto f = [&](double a, double /*unused*/, double /*unused*/, double out[3]) {
            out[0] = u.omega_radps;
            out[1] = u.v_mps * std::cos(a);
            out[2] = u.v_mps * std::sin(a);
        };
        double k1[3], k2[3], k3[3], k4[3];
        f(th, x, y, k1);
        f(th + 0.5 * dt * k1[0], 0, 0, k2);
        f(th + 0.5 * dt * k2[0], 0, 0, k3);
        f(th + dt * k3[0], 0, 0, k4);
        th += dt / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]);
        x += dt / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]);
        y += dt / 6 * (k1[2] + 2 * k2[2] + 2 * k3[2] + k4[2]);
    }
    const nsnt_ref_sample_t r = ref_at(t_end_s);
    return std::hypot(r.pose.x_m - x, r.pose.y_m - y);
}

TEST(OuterLoop, EveryLawMakesAUnicycleConvergeForwardAndBackward)
{
    for (const nsnt_outer_loop_cfg_t &cfg : {samson_cfg(), kanayama_cfg()}) {
        for (double v_r : {0.05, -0.05}) {
            const double e = unicycle_closed_loop(cfg, v_r, 120.0);
            EXPECT_LT(e, 1e-3) << nsnt_law_name(cfg.law) << " v_r = " << v_r;
        }
    }
}

TEST(OuterLoop, ChecksRejectNonPositiveOrNonFiniteGainsAndUnknownLaws)
{
    nsnt_outer_loop_cfg_t c = samson_cfg();
    EXPECT_EQ(nsnt_outer_loop_check(&c).status, NSNT_OK);
    c.samson.k0_pm2 = 0.0f;
    EXPECT_EQ(nsnt_outer_loop_check(&c).status, NSNT_ERR_GAIN);
    c = samson_cfg();
    c.samson.xi = NAN;
    EXPECT_EQ(nsnt_outer_loop_check(&c).status, NSNT_ERR_GAIN);
    c = kanayama_cfg();
    EXPECT_EQ(nsnt_outer_loop_check(&c).status, NSNT_OK);
    c.kanayama.ky_pm2 = -1.0f;
    EXPECT_EQ(nsnt_outer_loop_check(&c).status, NSNT_ERR_GAIN);
    c.law = NSNT_LAW_COUNT;
    EXPECT_EQ(nsnt_outer_loop_check(&c).status, NSNT_ERR_LAW);
    EXPECT_EQ(nsnt_outer_loop_check(nullptr).status, NSNT_ERR_NULL);
}

} // namespace
