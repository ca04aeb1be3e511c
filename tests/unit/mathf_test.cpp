// mathf_test.cpp - the core's pi constants, the wrapping clock difference
// every HAL backend and the pose estimator use, its floor and sin(x)/x.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

extern "C" {
#include "nsnt/mathf.h"
}

namespace {

TEST(ClockElapsed, CountsForwardAcrossTheWrap)
{
    EXPECT_EQ(nsnt_clock_elapsed(0x00000010u, 0xFFFFFFF0u), 32);
    EXPECT_EQ(nsnt_clock_elapsed(1000u, 400u), 600);
    EXPECT_EQ(nsnt_clock_elapsed(7u, 7u), 0);
}

TEST(ClockElapsed, IsNegativeWhenThenIsLaterAndExactUpTo2To31)
{
    EXPECT_EQ(nsnt_clock_elapsed(0xFFFFFFF0u, 0x00000010u), -32);
    EXPECT_EQ(nsnt_clock_elapsed(400u, 1000u), -600);
    EXPECT_EQ(nsnt_clock_elapsed(0x7FFFFFFFu + 100u, 100u), INT32_MAX);
    EXPECT_EQ(nsnt_clock_elapsed(100u, 0x80000000u + 100u), INT32_MIN);
}

TEST(PiConstants, AreTheNearestFloats)
{
    EXPECT_NEAR(static_cast<double>(NSNT_PI_F), M_PI, 0.5 * std::ldexp(1.0, -22)) << "within half an ulp at pi";
    EXPECT_NEAR(static_cast<double>(NSNT_TWO_PI_F), 2.0 * M_PI, 0.5 * std::ldexp(1.0, -21));
    EXPECT_FLOAT_EQ(NSNT_TWO_PI_F, 2.0f * NSNT_PI_F);
}

TEST(Floor, MatchesFloorForFractionsWholeNumbersAndLargeValues)
{
    for (float x : {0.0f, 0.5f, -0.5f, 1.0f, -1.0f, 2.75f, -2.75f, -3.0f, 1e-30f, -1e-30f, 8388607.5f, -8388607.5f,
                    8388608.0f, -8388609.0f, 1e20f, -1e20f}) {
        EXPECT_FLOAT_EQ(nsnt_floorf(x), std::floor(x)) << x;
    }
    EXPECT_TRUE(std::isnan(nsnt_floorf(std::nanf(""))));
}

TEST(Sinc, GivenTheSineMatchesSinOverXOnBothSidesOfTheSeries)
{
    EXPECT_FLOAT_EQ(nsnt_sinc_given_sin(0.0f, 0.0f), 1.0f) << "no 0/0";
    for (float x : {1e-6f, -0.005f, 0.0101f, -0.3f, 0.4999f, -0.5001f, 2.0f}) {
        const double want = std::sin(static_cast<double>(x)) / x;
        EXPECT_NEAR(nsnt_sinc_given_sin(x, std::sin(x)), want, 2e-7) << x;
    }
}

TEST(Sinc, ASineWithAnAbsoluteErrorIsNotDividedBySmallAngles)
{
    // The outer loop's sin(e_theta) comes from the difference formula, off
    // by about 1e-7 absolute: at e_theta = 0.01 a quotient would be 1e-5 off.
    for (float x : {0.01f, -0.02f, 0.2f, -0.45f}) {
        const double want = std::sin(static_cast<double>(x)) / x;
        EXPECT_NEAR(nsnt_sinc_given_sin(x, std::sin(x) + 1.5e-7f), want, 2e-7) << x;
    }
}

} // namespace
