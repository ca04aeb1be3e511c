// trig_test.cpp - the core's sine/cosine pair and arctangent (nsnt/trig.h)
// against double precision, over the whole range each claims its bound for.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <limits>

extern "C" {
#include "nsnt/trig.h"
}

namespace {

// Largest |error| of nsnt_sincosf at x against double sin and cos.
double sincos_error(float x)
{
    const nsnt_sincos_t sc = nsnt_sincosf(x);
    const double xd = static_cast<double>(x);
    return std::fmax(std::fabs(static_cast<double>(sc.sine) - std::sin(xd)),
                     std::fabs(static_cast<double>(sc.cosine) - std::cos(xd)));
}

float next_up(float x)
{
    return std::nextafter(x, std::numeric_limits<float>::infinity());
}
float next_down(float x)
{
    return std::nextafter(x, -std::numeric_limits<float>::infinity());
}

TEST(Trig, SincosWithinItsBoundOnADenseGridOfTheFastRange)
{
    const double limit = static_cast<double>(NSNT_SINCOS_FAST_MAX_RAD);
    const int n = 4000000;
    double worst = 0.0;
    float worst_x = 0.0f;
    for (int i = 0; i <= n; ++i) {
        const float x = static_cast<float>(-limit + 2.0 * limit * i / n);
        const double e = sincos_error(x);
        if (e > worst) {
            worst = e;
            worst_x = x;
        }
    }
    std::printf("nsnt_sincosf on the fast range: worst error %.3g at x = %.9g (bound %.3g)\n", worst,
                static_cast<double>(worst_x), static_cast<double>(NSNT_SINCOS_MAX_ERR));
    EXPECT_LE(worst, static_cast<double>(NSNT_SINCOS_MAX_ERR)) << "at x = " << worst_x;
    EXPECT_GT(worst, 0.0) << "a float result is never exact everywhere";
}

TEST(Trig, SincosWithinItsBoundAroundEveryMultipleOfAQuarterTurn)
{
    // The reduction is hardest next to k pi/2 (the remainder cancels) and at
    // the switch between quadrants, pi/4 off them: 16 floats either side of
    // each, for every k of the fast range.
    const int k_max = static_cast<int>(static_cast<double>(NSNT_SINCOS_FAST_MAX_RAD) / (M_PI / 2.0));
    double worst = 0.0;
    for (int k = -k_max; k <= k_max; ++k) {
        for (double offset : {0.0, M_PI / 4.0}) {
            float x = static_cast<float>(k * (M_PI / 2.0) + offset);
            for (int j = 0; j < 16; ++j) {
                x = next_down(x);
            }
            for (int j = 0; j < 33; ++j, x = next_up(x)) {
                if (std::fabs(x) <= NSNT_SINCOS_FAST_MAX_RAD) {
                    worst = std::fmax(worst, sincos_error(x));
                }
            }
        }
    }
    EXPECT_LE(worst, static_cast<double>(NSNT_SINCOS_MAX_ERR));
}

TEST(Trig, SincosOfEveryFloatOfOneTurnWithinItsBound)
{
    // Every 61st float bit pattern in [0, 2 pi] (all 1.1e9 would take
    // minutes), and their negatives.
    const float top = 6.2831855f;
    std::uint32_t bits = 0u;
    std::uint32_t top_bits = 0u;
    std::memcpy(&top_bits, &top, sizeof top);
    double worst = 0.0;
    for (bits = 0u; bits <= top_bits; bits += 61u) {
        float x = 0.0f;
        std::memcpy(&x, &bits, sizeof x);
        worst = std::fmax(worst, std::fmax(sincos_error(x), sincos_error(-x)));
    }
    EXPECT_LE(worst, static_cast<double>(NSNT_SINCOS_MAX_ERR));
}

TEST(Trig, SincosIsExactAtZeroAndOddInSine)
{
    const nsnt_sincos_t z = nsnt_sincosf(0.0f);
    EXPECT_FLOAT_EQ(z.sine, 0.0f);
    EXPECT_FLOAT_EQ(z.cosine, 1.0f);
    for (float x : {1e-30f, 1e-7f, 0.3f, 1.0f, 2.5f, 100.0f, 5999.0f}) {
        const nsnt_sincos_t p = nsnt_sincosf(x);
        const nsnt_sincos_t m = nsnt_sincosf(-x);
        EXPECT_FLOAT_EQ(m.sine, -p.sine) << x;
        EXPECT_FLOAT_EQ(m.cosine, p.cosine) << x;
    }
    EXPECT_FLOAT_EQ(nsnt_sincosf(1e-30f).sine, 1e-30f) << "tiny angles keep their sine";
}

TEST(Trig, SincosBeyondTheFastRangeIsLibmsAndNaNStaysNaN)
{
    for (float x : {6000.5f, -7000.0f, 1.0e6f, -3.0e9f, 1.0e30f}) {
        const nsnt_sincos_t sc = nsnt_sincosf(x);
        EXPECT_NEAR(sc.sine, std::sin(static_cast<double>(x)), 1e-6) << x;
        EXPECT_NEAR(sc.cosine, std::cos(static_cast<double>(x)), 1e-6) << x;
    }
    const nsnt_sincos_t n = nsnt_sincosf(std::numeric_limits<float>::quiet_NaN());
    EXPECT_TRUE(std::isnan(n.sine));
    EXPECT_TRUE(std::isnan(n.cosine));
    const nsnt_sincos_t i = nsnt_sincosf(std::numeric_limits<float>::infinity());
    EXPECT_TRUE(std::isnan(i.sine)) << "sin(inf) has no value";
}

TEST(Trig, SincosArrayFillsEachAngle)
{
    const float a[3] = {0.1f, -2.0f, 3.0f};
    nsnt_sincos_t sc[3];
    nsnt_sincosf_array(a, sc, 3u);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(sc[i].sine, std::sin(static_cast<double>(a[i])), 1.5e-7) << i;
        EXPECT_NEAR(sc[i].cosine, std::cos(static_cast<double>(a[i])), 1.5e-7) << i;
    }
}

double atan2_error(float y, float x)
{
    return std::fabs(static_cast<double>(nsnt_atan2f(y, x)) -
                     std::atan2(static_cast<double>(y), static_cast<double>(x)));
}

TEST(Trig, Atan2WithinItsBoundAllRoundTheCircleAndOverMagnitudes)
{
    const int n = 400000;
    double worst = 0.0;
    for (double r : {1e-30, 1e-6, 0.37, 1.0, 3.0, 1e5, 1e30}) {
        for (int i = 0; i <= n; ++i) {
            const double phi = -M_PI + 2.0 * M_PI * i / n;
            const float x = static_cast<float>(r * std::cos(phi));
            const float y = static_cast<float>(r * std::sin(phi));
            worst = std::fmax(worst, atan2_error(y, x));
        }
    }
    std::printf("nsnt_atan2f round the circle: worst error %.3g rad (bound %.3g)\n", worst,
                static_cast<double>(NSNT_ATAN2_MAX_ERR));
    EXPECT_LE(worst, static_cast<double>(NSNT_ATAN2_MAX_ERR));
    EXPECT_GT(worst, 0.0);
}

TEST(Trig, Atan2WithinItsBoundForEveryRatioStep)
{
    // The polynomial's argument a = min/max over [0, 1] in fine steps, in
    // all eight octants (the folds add their own rounding).
    double worst = 0.0;
    for (int i = 0; i <= 1000000; ++i) {
        const float a = static_cast<float>(i / 1.0e6);
        for (float sx : {1.0f, -1.0f}) {
            for (float sy : {1.0f, -1.0f}) {
                worst = std::fmax(worst, atan2_error(sy * a, sx * 1.0f));
                worst = std::fmax(worst, atan2_error(sy * 1.0f, sx * a));
            }
        }
    }
    EXPECT_LE(worst, static_cast<double>(NSNT_ATAN2_MAX_ERR));
}

TEST(Trig, Atan2AxesSignedZerosAndNonFiniteFollowAtan2)
{
    EXPECT_FLOAT_EQ(nsnt_atan2f(0.0f, 2.0f), 0.0f);
    EXPECT_NEAR(nsnt_atan2f(2.0f, 0.0f), M_PI / 2.0, 1e-7);
    EXPECT_NEAR(nsnt_atan2f(-2.0f, 0.0f), -M_PI / 2.0, 1e-7);
    EXPECT_NEAR(nsnt_atan2f(0.0f, -2.0f), M_PI, 2e-7);
    EXPECT_NEAR(nsnt_atan2f(-0.0f, -2.0f), -M_PI, 2e-7) << "the sign of a zero y picks -pi";
    EXPECT_TRUE(std::signbit(nsnt_atan2f(-0.0f, 2.0f)));
    EXPECT_FLOAT_EQ(nsnt_atan2f(0.0f, 0.0f), std::atan2(0.0f, 0.0f));
    EXPECT_FLOAT_EQ(nsnt_atan2f(0.0f, -0.0f), std::atan2(0.0f, -0.0f));
    const float inf = std::numeric_limits<float>::infinity();
    EXPECT_FLOAT_EQ(nsnt_atan2f(inf, inf), std::atan2(inf, inf));
    EXPECT_FLOAT_EQ(nsnt_atan2f(1.0f, -inf), std::atan2(1.0f, -inf));
    EXPECT_TRUE(std::isnan(nsnt_atan2f(std::numeric_limits<float>::quiet_NaN(), 1.0f)));
    EXPECT_TRUE(std::isnan(nsnt_atan2f(1.0f, std::numeric_limits<float>::quiet_NaN())));
}

} // namespace
