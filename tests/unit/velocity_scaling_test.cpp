// velocity_scaling_test.cpp - the Velocity Scaling Block keeps every segment's
// curvature and never exceeds omega_m.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "chain_fixtures.hpp"

extern "C" {
#include "nsnt/kinematics.h"
#include "nsnt/velocity_scaling.h"
}

namespace {

const nsnt_tractor_t kTractor{0.05f, 0.3f, 10.0f};

TEST(VelocityScaling, WheelsAndTwistAreInverses)
{
    const nsnt_twist_t u{0.7f, -0.3f};
    const nsnt_wheel_speeds_t w = nsnt_wheels_from_twist(&kTractor, u);
    EXPECT_NEAR(w.right_radps, (-0.3 + 0.7 * 0.15) / 0.05, 1e-5);
    EXPECT_NEAR(w.left_radps, (-0.3 - 0.7 * 0.15) / 0.05, 1e-5);
    const nsnt_twist_t back = nsnt_twist_from_wheels(&kTractor, w);
    EXPECT_NEAR(back.omega_radps, u.omega_radps, 1e-6);
    EXPECT_NEAR(back.v_mps, u.v_mps, 1e-6);
}

TEST(VelocityScaling, ThePreparedBlockMatchesTheDefinitionInDouble)
{
    // s = max(1, |w_R| / w_m, |w_L| / w_m), u0s = u0 / s, with the
    // reciprocals taken once at init (nsnt_tractor_coeffs_init).
    nsnt_tractor_coeffs_t k;
    nsnt_tractor_coeffs_init(&kTractor, &k);
    for (const nsnt_twist_t u : {nsnt_twist_t{0.7f, -0.3f}, nsnt_twist_t{4.0f, 0.2f}, nsnt_twist_t{-0.1f, 0.9f}}) {
        const double wr = (u.v_mps + u.omega_radps * 0.15) / 0.05;
        const double wl = (u.v_mps - u.omega_radps * 0.15) / 0.05;
        const double s = std::fmax(1.0, std::fmax(std::fabs(wr), std::fabs(wl)) / 10.0);
        const nsnt_scaled_command_t c = nsnt_velocity_scale_k(&k, u);
        EXPECT_NEAR(c.scale, s, 1e-5 * s);
        EXPECT_NEAR(c.u0s.omega_radps, u.omega_radps / s, 1e-6);
        EXPECT_NEAR(c.u0s.v_mps, u.v_mps / s, 1e-6);
        EXPECT_NEAR(c.wheels.right_radps, wr / s, 1e-5);
        EXPECT_NEAR(c.wheels.left_radps, wl / s, 1e-5);
        const nsnt_twist_t back = nsnt_twist_from_wheels_k(&k, c.wheels);
        EXPECT_NEAR(back.omega_radps, c.u0s.omega_radps, 1e-6);
        EXPECT_NEAR(back.v_mps, c.u0s.v_mps, 1e-6);
    }
    const nsnt_tractor_t unlimited{0.05f, 0.3f, 0.0f};
    nsnt_tractor_coeffs_init(&unlimited, &k);
    EXPECT_FLOAT_EQ(nsnt_velocity_scale_k(&k, nsnt_twist_t{40.0f, 9.0f}).scale, 1.0f) << "omega_m = 0: no scaling";
}

TEST(VelocityScaling, KeepsEverySegmentsCurvatureAndNeverExceedsTheWheelLimit)
{
    std::mt19937 rng(6);
    std::uniform_real_distribution<float> cmd(-30.0f, 30.0f);
    std::uniform_real_distribution<float> beta_d(-1.2f, 1.2f);
    int scaled_cases = 0;
    for (int k = 0; k < 5000; ++k) {
        const nsnt_chain_t c = nsnt_test::random_chain(rng, 4, 1.0f, 0.1f, 0.9f);
        float beta[4];
        for (float &b : beta)
            b = beta_d(rng);
        const nsnt_twist_t u0{cmd(rng), 0.1f * cmd(rng)};
        const nsnt_scaled_command_t s = nsnt_velocity_scale(&kTractor, u0);

        EXPECT_GE(s.scale, 1.0f);
        const float limit = kTractor.max_wheel_speed_radps * (1.0f + 1e-6f);
        EXPECT_LE(std::fabs(s.wheels.right_radps), limit);
        EXPECT_LE(std::fabs(s.wheels.left_radps), limit);
        if (s.scale > 1.0f) {
            ++scaled_cases;
            // One wheel sits exactly on the limit: the block slows no more than needed.
            EXPECT_NEAR(std::max(std::fabs(s.wheels.right_radps), std::fabs(s.wheels.left_radps)),
                        kTractor.max_wheel_speed_radps, 1e-4);
        }

        nsnt_twist_t u_raw[5], u_s[5];
        nsnt_chain_propagate(&c, beta, u0, u_raw);
        nsnt_chain_propagate(&c, beta, s.u0s, u_s);
        for (int i = 0; i <= 4; ++i) {
            // Same curvature omega_i / v_i, written cross-multiplied so v_i = 0 is fine.
            const double cross = static_cast<double>(u_raw[i].omega_radps) * u_s[i].v_mps -
                                 static_cast<double>(u_raw[i].v_mps) * u_s[i].omega_radps;
            const double mag =
                std::hypot(u_raw[i].omega_radps, u_raw[i].v_mps) * std::hypot(u_s[i].omega_radps, u_s[i].v_mps);
            EXPECT_LE(std::fabs(cross), 1e-5 * mag + 1e-12) << "segment " << i;
            // ... and the same direction of travel.
            EXPECT_GE(static_cast<double>(u_raw[i].v_mps) * u_s[i].v_mps, 0.0);
        }
    }
    EXPECT_GT(scaled_cases, 1000) << "the random commands should often exceed the limit";
}

TEST(VelocityScaling, PassesCommandsWithinTheLimitAndSwitchesOffAtZero)
{
    const nsnt_twist_t small{0.1f, 0.05f};
    const nsnt_scaled_command_t s = nsnt_velocity_scale(&kTractor, small);
    EXPECT_FLOAT_EQ(s.scale, 1.0f);
    EXPECT_FLOAT_EQ(s.u0s.omega_radps, small.omega_radps);
    EXPECT_FLOAT_EQ(s.u0s.v_mps, small.v_mps);

    nsnt_tractor_t off = kTractor;
    off.max_wheel_speed_radps = 0.0f;
    const nsnt_twist_t big{450.0f, 29.0f}; // what EA asks for without the block
    const nsnt_scaled_command_t o = nsnt_velocity_scale(&off, big);
    EXPECT_FLOAT_EQ(o.scale, 1.0f);
    EXPECT_FLOAT_EQ(o.u0s.omega_radps, big.omega_radps);
    EXPECT_FLOAT_EQ(o.u0s.v_mps, big.v_mps);
}

TEST(VelocityScaling, AWheelSpeedThatOverflowsOverTheLimitGivesAnInfiniteScale)
{
    // A finite command whose wheel speed over omega_m is beyond float: the
    // scale says so (the controller reports it), the zeros are no command.
    const nsnt_tractor_t t{0.05f, 0.3f, 1e-10f};
    const nsnt_scaled_command_t s = nsnt_velocity_scale(&t, nsnt_twist_t{0.0f, 1e30f});
    EXPECT_TRUE(std::isinf(s.scale));
}

} // namespace
