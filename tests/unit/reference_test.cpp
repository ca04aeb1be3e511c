// reference_test.cpp - the guidance reference: derivatives against finite
// differences, C1 (q_dot_Nr = G(q_Nr) u_Nr), heading continuity over many
// revolutions, the backward convention, and C2 errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

extern "C" {
#include "nsnt/outer_loop.h"
#include "nsnt/reference.h"
}

namespace {

nsnt_ref_cfg_t lissajous(float ax, float ay, float wx, float wy, float px, float py, nsnt_direction_t dir)
{
    nsnt_ref_cfg_t c{};
    c.kind = NSNT_REF_LISSAJOUS;
    c.direction = dir;
    c.lissajous = {ax, ay, wx, wy, px, py, 0.1f, -0.2f};
    return c;
}

const nsnt_ref_cfg_t kEA = lissajous(0.4f, 0.3f, 0.1f, 0.15f, 0.0f, 0.0f, NSNT_DIR_BACKWARD);

TEST(Reference, PathDerivativesMatchFiniteDifferences)
{
    for (double t = 0.0; t < 120.0; t += 3.7) {
        // h = 50 ms: truncation error h^2/6 |x'''| < 1e-6, float rounding of
        // positions (~3e-8 m) over 2h < 1e-6; divide by the step the floats
        // really took.
        const float h = 5e-2f;
        const float ts = static_cast<float>(t);
        const float tp = ts + h, tm = ts - h;
        const double span = static_cast<double>(tp) - static_cast<double>(tm);
        const nsnt_path_point_t p = nsnt_ref_path(&kEA, ts);
        const nsnt_path_point_t pp = nsnt_ref_path(&kEA, tp);
        const nsnt_path_point_t pm = nsnt_ref_path(&kEA, tm);
        EXPECT_NEAR(p.dx_mps, (pp.x_m - pm.x_m) / span, 5e-6) << "t = " << t;
        EXPECT_NEAR(p.dy_mps, (pp.y_m - pm.y_m) / span, 5e-6) << "t = " << t;
        EXPECT_NEAR(p.ddx_mps2, (pp.dx_mps - pm.dx_mps) / span, 5e-6) << "t = " << t;
        EXPECT_NEAR(p.ddy_mps2, (pp.dy_mps - pm.dy_mps) / span, 5e-6) << "t = " << t;
    }
}

TEST(Reference, SamplesSatisfyC1AndOmegaIsTheHeadingRate)
{
    for (nsnt_direction_t dir : {NSNT_DIR_FORWARD, NSNT_DIR_BACKWARD}) {
        nsnt_ref_cfg_t cfg = kEA;
        cfg.direction = dir;
        nsnt_ref_gen_t gen;
        ASSERT_EQ(nsnt_ref_init(&gen, &cfg), NSNT_OK);
        const float dt = 0.01f;
        nsnt_ref_sample_t prev{}, cur{}, next{};
        ASSERT_EQ(nsnt_ref_sample(&gen, 0.0f, &prev), NSNT_OK);
        ASSERT_EQ(nsnt_ref_sample(&gen, dt, &cur), NSNT_OK);
        for (int k = 2; k < 12000; ++k) {
            ASSERT_EQ(nsnt_ref_sample(&gen, static_cast<float>(k) * dt, &next), NSNT_OK);
            const double dth = (next.pose.theta_rad - prev.pose.theta_rad) / (2.0 * dt);
            const double dx = (next.pose.x_m - prev.pose.x_m) / (2.0 * dt);
            const double dy = (next.pose.y_m - prev.pose.y_m) / (2.0 * dt);
            // C1: x_dot = v cos(theta), y_dot = v sin(theta); omega = theta_dot.
            EXPECT_NEAR(dx, cur.u.v_mps * std::cos(cur.pose.theta_rad), 2e-4) << "k = " << k;
            EXPECT_NEAR(dy, cur.u.v_mps * std::sin(cur.pose.theta_rad), 2e-4) << "k = " << k;
            EXPECT_NEAR(dth, cur.u.omega_radps, 2e-3 * std::max(1.0f, std::fabs(cur.u.omega_radps))) << "k = " << k;
            EXPECT_EQ(cur.u.v_mps < 0.0f, dir == NSNT_DIR_BACKWARD);
            prev = cur;
            cur = next;
        }
    }
}

TEST(Reference, HeadingStaysContinuousOverManyRevolutions)
{
    // A circle of radius 0.5 m at 1 rad/s for 100 revolutions: atan2 wraps
    // 100 times, theta_Nr must not.
    nsnt_ref_cfg_t circle = lissajous(0.5f, 0.5f, 1.0f, 1.0f, 1.5707963f, 0.0f, NSNT_DIR_FORWARD);
    nsnt_ref_gen_t gen;
    ASSERT_EQ(nsnt_ref_init(&gen, &circle), NSNT_OK);
    nsnt_ref_sample_t s{};
    ASSERT_EQ(nsnt_ref_sample(&gen, 0.0f, &s), NSNT_OK);
    const float theta0 = s.pose.theta_rad;
    float last = theta0;
    const int steps = static_cast<int>(200.0 * M_PI / 0.01);
    for (int k = 1; k <= steps; ++k) {
        ASSERT_EQ(nsnt_ref_sample(&gen, static_cast<float>(k) * 0.01f, &s), NSNT_OK);
        ASSERT_NEAR(s.pose.theta_rad - last, 0.01f, 1e-3f) << "jump at k = " << k;
        last = s.pose.theta_rad;
    }
    EXPECT_NEAR(last - theta0, static_cast<double>(steps) * 0.01, 0.05);
    EXPECT_GT(last - theta0, 2.0 * M_PI * 99.0) << "about 100 revolutions";
}

TEST(Reference, BackwardFacesAgainstTheDirectionOfTravel)
{
    nsnt_ref_cfg_t line{};
    line.kind = NSNT_REF_LINE;
    line.direction = NSNT_DIR_BACKWARD;
    line.line = {1.0f, 2.0f, 0.5f, 0.2f};
    nsnt_ref_gen_t gen;
    ASSERT_EQ(nsnt_ref_init(&gen, &line), NSNT_OK);
    nsnt_ref_sample_t s{};
    ASSERT_EQ(nsnt_ref_sample(&gen, 10.0f, &s), NSNT_OK);
    EXPECT_NEAR(s.pose.x_m, 1.0 + 2.0 * std::cos(0.5), 1e-5);
    EXPECT_NEAR(s.pose.y_m, 2.0 + 2.0 * std::sin(0.5), 1e-5);
    EXPECT_NEAR(s.u.v_mps, -0.2, 1e-7);
    EXPECT_NEAR(s.u.omega_radps, 0.0, 1e-7);
    EXPECT_NEAR(std::remainder(s.pose.theta_rad - (0.5 + M_PI), 2 * M_PI), 0.0, 1e-6);
}

TEST(Reference, TheSampledHeadingsSineAndCosineAreThoseOfThetaNr)
{
    // Forward and backward, over a whole EA period: the pair comes from the
    // path's unit tangent (no reduction), and must be that of theta_Nr.
    for (nsnt_direction_t dir : {NSNT_DIR_FORWARD, NSNT_DIR_BACKWARD}) {
        nsnt_ref_cfg_t c = kEA;
        c.direction = dir;
        nsnt_ref_gen_t gen;
        ASSERT_EQ(nsnt_ref_init(&gen, &c), NSNT_OK);
        ASSERT_EQ(nsnt_ref_set_rate(&gen, 100.0f), NSNT_OK);
        double worst = 0.0;
        for (uint32_t k = 0; k < 12600u; k += 7u) {
            nsnt_ref_sample_t s{};
            nsnt_sincos_t sc{};
            ASSERT_EQ(nsnt_ref_sample_step_sc(&gen, k, &s, &sc), NSNT_OK);
            const double th = s.pose.theta_rad;
            worst = std::max({worst, std::fabs(sc.sine - std::sin(th)), std::fabs(sc.cosine - std::cos(th))});
        }
        EXPECT_LT(worst, 1e-6) << "direction " << static_cast<int>(dir);
    }
}

TEST(Reference, VanishingSpeedIsConditionC2Error)
{
    // wx = wy and px = py: the point runs back and forth along a segment and
    // stops at both ends (t = 5 pi + 10 pi k).
    nsnt_ref_cfg_t seg = lissajous(0.4f, 0.3f, 0.1f, 0.1f, 0.0f, 0.0f, NSNT_DIR_BACKWARD);
    nsnt_ref_gen_t gen;
    ASSERT_EQ(nsnt_ref_init(&gen, &seg), NSNT_OK);
    nsnt_ref_sample_t s{};
    ASSERT_EQ(nsnt_ref_sample(&gen, 1.0f, &s), NSNT_OK);
    const nsnt_ref_sample_t before = s;
    EXPECT_EQ(nsnt_ref_sample(&gen, static_cast<float>(5.0 * M_PI), &s), NSNT_ERR_REF_SPEED_ZERO);
    EXPECT_FLOAT_EQ(s.pose.x_m, before.pose.x_m) << "output untouched on error";

    nsnt_ref_cfg_t still = lissajous(0.4f, 0.3f, 0.0f, 0.0f, 0.0f, 0.0f, NSNT_DIR_FORWARD);
    EXPECT_EQ(nsnt_ref_check(&still).status, NSNT_ERR_REF_SPEED_ZERO);
    nsnt_ref_cfg_t line{};
    line.kind = NSNT_REF_LINE;
    line.direction = NSNT_DIR_FORWARD;
    line.line = {0.0f, 0.0f, 0.0f, 0.0f};
    EXPECT_EQ(nsnt_ref_check(&line).status, NSNT_ERR_REF_SPEED_ZERO);
}

TEST(Reference, ChecksRejectBadParameters)
{
    nsnt_ref_cfg_t c = kEA;
    EXPECT_EQ(nsnt_ref_check(&c).status, NSNT_OK);
    c.lissajous.wx_radps = NAN;
    EXPECT_EQ(nsnt_ref_check(&c).status, NSNT_ERR_NONFINITE);
    c = kEA;
    c.lissajous.ax_m = 0.0f;
    c.lissajous.ay_m = 0.0f;
    EXPECT_EQ(nsnt_ref_check(&c).status, NSNT_ERR_REF_PARAM);
    c = kEA;
    c.direction = static_cast<nsnt_direction_t>(0);
    EXPECT_EQ(nsnt_ref_check(&c).status, NSNT_ERR_REF_PARAM);
    c = kEA;
    c.kind = static_cast<nsnt_ref_kind_t>(7);
    EXPECT_EQ(nsnt_ref_check(&c).status, NSNT_ERR_REF_PARAM);
}

} // namespace

namespace {

// The worst errors of a stretch of samples against the exact reference.
struct StretchError {
    double position_m = 0.0;      // |p - p_exact|
    double heading_rad = 0.0;     // |theta - theta_exact| modulo 2 pi
    double guidance_m = 0.0;      // |e_N| of a vehicle exactly on the exact reference
    double phi_radps = 0.0;       // |Phi - u_Nr| for it (Phi^S of EA's gains)
    double max_heading_rad = 0.0; // largest |theta| the generator gave
};

double wrapped(double a)
{
    return std::remainder(a, 2.0 * M_PI);
}

// Samples n periods from k0 as the control task does (rebasing the heading
// each period) and returns the worst errors against the path in double.
StretchError stretch(nsnt_ref_gen_t *gen, uint32_t k0, uint32_t n)
{
    const nsnt_lissajous_t &l = gen->cfg.lissajous;
    nsnt_outer_loop_cfg_t outer{};
    outer.law = NSNT_LAW_SAMSON;
    outer.samson.k0_pm2 = 90.0f;
    outer.samson.xi = 1.0f;
    StretchError e;
    for (uint32_t k = k0; k < k0 + n; ++k) {
        (void)nsnt_ref_rebase_heading(gen);
        nsnt_ref_sample_t s;
        EXPECT_EQ(nsnt_ref_sample_step(gen, k, &s), NSNT_OK);
        const double t = static_cast<double>(k) / 100.0;
        const double phx = static_cast<double>(l.wx_radps) * t + static_cast<double>(l.px_rad);
        const double phy = static_cast<double>(l.wy_radps) * t + static_cast<double>(l.py_rad);
        const double x = l.cx_m + static_cast<double>(l.ax_m) * std::sin(phx);
        const double y = l.cy_m + static_cast<double>(l.ay_m) * std::sin(phy);
        const double theta = std::atan2(static_cast<double>(l.ay_m) * l.wy_radps * std::cos(phy),
                                        static_cast<double>(l.ax_m) * l.wx_radps * std::cos(phx));
        e.position_m = std::max(e.position_m, std::hypot(s.pose.x_m - x, s.pose.y_m - y));
        e.heading_rad = std::max(e.heading_rad, std::fabs(wrapped(s.pose.theta_rad - theta)));
        e.max_heading_rad = std::max(e.max_heading_rad, std::fabs(static_cast<double>(s.pose.theta_rad)));
        // The vehicle exactly on the exact reference, its heading continued near the generator's.
        const nsnt_pose_t q{static_cast<float>(s.pose.theta_rad - wrapped(s.pose.theta_rad - theta)),
                            static_cast<float>(x), static_cast<float>(y)};
        const nsnt_guidance_error_t g = nsnt_guidance_error(&s.pose, &q);
        e.guidance_m = std::max(e.guidance_m, static_cast<double>(std::hypot(g.x_m, g.y_m)));
        const nsnt_twist_t phi = nsnt_outer_loop(&outer, &s, &q);
        e.phi_radps = std::max(e.phi_radps, static_cast<double>(std::fabs(phi.omega_radps - s.u.omega_radps)));
    }
    return e;
}

} // namespace

TEST(Reference, ALongRunKeepsThePrecisionOfItsFirstMinutes)
{
    // A circle of 0.5 m at 0.5 rad/s, forward: 2,400 turns in 30,000 s.
    const nsnt_ref_cfg_t c = lissajous(0.5f, 0.5f, 0.5f, 0.5f, 1.5707964f, 0.0f, NSNT_DIR_FORWARD);
    nsnt_ref_gen_t gen;
    ASSERT_EQ(nsnt_ref_init(&gen, &c), NSNT_OK);
    EXPECT_EQ(nsnt_ref_sample_step(&gen, 0u, nullptr), NSNT_ERR_RATE) << "needs the rate";
    ASSERT_EQ(nsnt_ref_set_rate(&gen, 100.0f), NSNT_OK);
    const StretchError early = stretch(&gen, 20000u, 2000u);  // 200 s on
    const StretchError late = stretch(&gen, 3000000u, 2000u); // 30,000 s on (3e6 periods)
    std::printf("[ figures ] 200 s: position %.2e m, heading %.2e rad, e_N %.2e m, Phi %.2e rad/s; "
                "30,000 s: %.2e m, %.2e rad, %.2e m, %.2e rad/s\n",
                early.position_m, early.heading_rad, early.guidance_m, early.phi_radps, late.position_m,
                late.heading_rad, late.guidance_m, late.phi_radps);
    // Within a factor of 3 of the first minutes (a floor of one float
    // resolution at the circle's 0.5 m and at the heading window's 100 rad).
    EXPECT_LE(late.position_m, 3.0 * std::max(early.position_m, 6e-8));
    EXPECT_LE(late.heading_rad, 3.0 * std::max(early.heading_rad, 8e-6));
    EXPECT_LE(late.guidance_m, 3.0 * std::max(early.guidance_m, 6e-8));
    EXPECT_LE(late.phi_radps, 3.0 * std::max(early.phi_radps, 1e-4));
    EXPECT_LE(late.max_heading_rad, NSNT_REF_HEADING_WINDOW_RAD + 2.0 * M_PI) << "the heading float stays bounded";
    // The float time the task used to pass has lost this precision by then:
    // 30,000 s has a float resolution of 2 ms, 1 mm along this circle.
    nsnt_ref_gen_t by_time;
    ASSERT_EQ(nsnt_ref_init(&by_time, &c), NSNT_OK);
    nsnt_ref_sample_t s;
    double worst_m = 0.0;
    for (uint32_t k = 3000000u; k < 3002000u; ++k) {
        ASSERT_EQ(nsnt_ref_sample(&by_time, static_cast<float>(k) * 0.01f, &s), NSNT_OK);
        const double ph = 0.5 * (static_cast<double>(k) / 100.0);
        worst_m = std::max(worst_m, std::hypot(s.pose.x_m - 0.1 - 0.5 * std::sin(ph + 1.5707964),
                                               s.pose.y_m + 0.2 - 0.5 * std::sin(ph)));
    }
    EXPECT_GT(worst_m, 10.0 * late.position_m) << "the case the step-based phase exists for";
}
