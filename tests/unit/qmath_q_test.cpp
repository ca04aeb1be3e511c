// qmath_q_test.cpp - the fixed-point arithmetic and trigonometry of the fixed
// core against double precision: each function over its argument range with
// the error bound docs/fixed-point.md states, and saturation instead of wrap.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>

extern "C" {
#include "nsnt/fixed/qmath.h"
}

namespace {

constexpr double kQ16 = 65536.0;
constexpr double kQ24 = 16777216.0;
constexpr double kPi = 3.14159265358979323846;

// The documented worst-case errors (docs/fixed-point.md, "Trigonometry").
constexpr double kSinCosBound = 1.0e-7;
constexpr double kAtan2Bound = 1.0e-7;
constexpr double kMagnitudeRelBound = 2.0e-8;

double q24(int32_t x)
{
    return x / kQ24;
}
double q16(int32_t x)
{
    return x / kQ16;
}

TEST(QMath, SinCosOfAnyQ24AngleWithinTheBound)
{
    double worst = 0.0;
    std::mt19937 rng(5);
    std::uniform_int_distribution<int32_t> any(-2147483647, 2147483647);
    for (int k = 0; k < 200000; ++k) {
        // A dense sweep of [-4 pi, 4 pi] and random angles over the whole format.
        const int32_t a = (k % 2) ? any(rng) : static_cast<int32_t>((k - 100000) * (4.0 * kPi / 100000.0) * kQ24);
        nsnt_q24_t s = 0, c = 0;
        nsnt_q_sincos(a, &s, &c);
        worst = std::max(worst, std::fabs(q24(s) - std::sin(q24(a))));
        worst = std::max(worst, std::fabs(q24(c) - std::cos(q24(a))));
    }
    std::printf("sin/cos Q8.24: worst error %.3g (bound %.3g)\n", worst, kSinCosBound);
    EXPECT_LT(worst, kSinCosBound);
}

TEST(QMath, SinCosOfTurnsCoversTheQuadrants)
{
    double worst = 0.0;
    for (uint64_t t = 0; t < (1ull << 32); t += 65537u) {
        nsnt_q24_t s = 0, c = 0;
        nsnt_q_sincos_turns(static_cast<nsnt_turn_t>(t), &s, &c);
        const double a = 2.0 * kPi * static_cast<double>(t) / 4294967296.0;
        worst = std::max(worst, std::max(std::fabs(q24(s) - std::sin(a)), std::fabs(q24(c) - std::cos(a))));
    }
    EXPECT_LT(worst, kSinCosBound);
}

TEST(QMath, SincIsSinOverXAndOneAtZero)
{
    double worst = 0.0;
    for (int k = -20000; k <= 20000; ++k) {
        const int32_t x = static_cast<int32_t>(k * (6.0 / 20000.0) * kQ24);
        const double xd = q24(x);
        const double expect = (x == 0) ? 1.0 : std::sin(xd) / xd;
        worst = std::max(worst, std::fabs(q24(nsnt_q_sinc(x)) - expect));
    }
    std::printf("sinc Q8.24 on [-6, 6]: worst error %.3g\n", worst);
    EXPECT_LT(worst, 2.0 * kSinCosBound + 1.0 / kQ24);
}

TEST(QMath, PolarGivesAtan2AndTheMagnitude)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> mag(-4.0, 4.0); // log10 of the magnitude [m/s]
    std::uniform_real_distribution<double> ang(-kPi, kPi);
    double worst_angle = 0.0;
    double worst_rel = 0.0;
    for (int k = 0; k < 100000; ++k) {
        const double r = std::pow(10.0, mag(rng));
        const double a = ang(rng);
        const int32_t x = static_cast<int32_t>(std::lround(r * std::cos(a) * kQ16));
        const int32_t y = static_cast<int32_t>(std::lround(r * std::sin(a) * kQ16));
        if (x == 0 && y == 0) {
            continue;
        }
        nsnt_q24_t angle = 0;
        int32_t m = 0;
        nsnt_q_polar(y, x, &angle, &m);
        const double exact_angle = std::atan2(static_cast<double>(y), static_cast<double>(x));
        const double exact_mag = std::hypot(static_cast<double>(x), static_cast<double>(y));
        double d = std::fabs(q24(angle) - exact_angle);
        d = std::min(d, std::fabs(d - 2.0 * kPi)); // +-pi are one angle
        worst_angle = std::max(worst_angle, d);
        worst_rel = std::max(worst_rel, (std::fabs(m - exact_mag) - 0.5) / exact_mag);
    }
    std::printf("atan2 Q8.24: worst error %.3g rad; magnitude: worst relative error %.3g beyond rounding\n",
                worst_angle, worst_rel);
    EXPECT_LT(worst_angle, kAtan2Bound);
    EXPECT_LT(worst_rel, kMagnitudeRelBound);
    nsnt_q24_t a = 1;
    int32_t m = 1;
    nsnt_q_polar(0, 0, &a, &m);
    EXPECT_EQ(a, 0);
    EXPECT_EQ(m, 0);
    nsnt_q_polar(0, -5, &a, &m); // the negative x axis is +pi
    EXPECT_NEAR(q24(a), kPi, kAtan2Bound);
    EXPECT_EQ(m, 5);
}

TEST(QMath, SqrtRoundsToNearest)
{
    std::mt19937 rng(9);
    std::uniform_int_distribution<int32_t> any(0, 2147483647);
    for (int k = 0; k < 100000; ++k) {
        const int32_t x = any(rng);
        const double exact = std::sqrt(q16(x)) * kQ16;
        EXPECT_LE(std::fabs(nsnt_q16_sqrt(x) - exact), 0.5 + 1e-9) << x;
    }
    EXPECT_EQ(nsnt_q16_sqrt(-5), 0);
    EXPECT_EQ(nsnt_q_isqrt64(0xFFFFFFFFFFFFFFFFull), 0xFFFFFFFFu);
}

TEST(QMath, ProductsAndQuotientsRoundAndSaturateInsteadOfWrapping)
{
    // 3.0 x 2.5 in Q16.16, and a product beyond the format.
    EXPECT_EQ(nsnt_q_mul(3 * 65536, 163840, 16), 491520);
    EXPECT_EQ(nsnt_q_mul(30000 * 65536, 30000 * 65536 / 30000 * 2, 16), NSNT_Q_MAX);
    EXPECT_EQ(nsnt_q_mul(-30000 * 65536, 2 * 65536, 16), -NSNT_Q_MAX);
    EXPECT_TRUE(nsnt_q_saturated(nsnt_q_add(NSNT_Q_MAX, 1)));
    EXPECT_TRUE(nsnt_q_saturated(nsnt_q_sub(-NSNT_Q_MAX, 1)));
    EXPECT_EQ(nsnt_q_abs(INT32_MIN), NSNT_Q_MAX);
    // Rounding is symmetric: -1.5 LSB and +1.5 LSB round away from zero.
    EXPECT_EQ(nsnt_q_round_shift(-3, 1), -2);
    EXPECT_EQ(nsnt_q_round_shift(3, 1), 2);
    // Division: 1 / 3 in Q16.16, by zero, and beyond the format.
    EXPECT_EQ(nsnt_q_div(65536, 3 * 65536, 16), 21845);
    EXPECT_EQ(nsnt_q_div(5, 0, 16), NSNT_Q_MAX);
    EXPECT_EQ(nsnt_q_div(-5, 0, 16), -NSNT_Q_MAX);
    EXPECT_EQ(nsnt_q_div(0, 0, 16), 0);
    EXPECT_EQ(nsnt_q_div(30000 * 65536, 65536 / 4, 16), NSNT_Q_MAX);
    std::mt19937 rng(11);
    std::uniform_int_distribution<int32_t> any(-2147483647, 2147483647);
    for (int k = 0; k < 100000; ++k) {
        const int32_t a = any(rng);
        const int32_t b = any(rng);
        const double exact = static_cast<double>(a) * 65536.0 / static_cast<double>(b);
        if (std::fabs(exact) < 2147483647.0) {
            EXPECT_LE(std::fabs(nsnt_q_div(a, b, 16) - exact), 0.5 + 1e-6) << a << " / " << b;
        } else {
            EXPECT_TRUE(nsnt_q_saturated(nsnt_q_div(a, b, 16)));
        }
    }
}

TEST(QMath, UnwrapLandsWithinPiOfTheNearAngle)
{
    std::mt19937 rng(13);
    std::uniform_int_distribution<int32_t> angle(-100 * 16777216, 100 * 16777216);
    for (int k = 0; k < 100000; ++k) {
        const int32_t a = angle(rng);
        const int32_t near = angle(rng);
        const int32_t u = nsnt_q24_unwrap_near(a, near);
        EXPECT_LE(std::fabs(q24(u) - q24(near)), kPi + 1e-7);
        const double turns = (q24(u) - q24(a)) / (2.0 * kPi);
        EXPECT_NEAR(turns, std::round(turns), 1e-6);
    }
}

TEST(QMath, BoundaryConversionsRoundSaturateAndMapNaNToZero)
{
    EXPECT_EQ(nsnt_q16_from_float(1.5f), 98304);
    EXPECT_EQ(nsnt_q16_from_float(-1.5f), -98304);
    EXPECT_EQ(nsnt_q16_from_float(1.0e9f), NSNT_Q_MAX);
    EXPECT_EQ(nsnt_q24_from_float(-1.0e9f), -NSNT_Q_MAX);
    EXPECT_EQ(nsnt_q16_from_float(std::nanf("")), 0);
    EXPECT_FALSE(nsnt_q16_holds(40000.0f));
    EXPECT_TRUE(nsnt_q16_holds(30000.0f));
    EXPECT_FALSE(nsnt_q24_holds(200.0f));
    EXPECT_FLOAT_EQ(nsnt_q24_to_float(nsnt_q24_from_float(0.75f)), 0.75f);
}

// The conversions work on the bit pattern: Q to float must be bit for bit
// the C conversion, float to Q the value rounded to nearest (ties away from
// zero) and saturated, over random bit patterns of every exponent.
TEST(QMath, BoundaryConversionsMatchTheArithmeticOnEveryBitPattern)
{
    std::mt19937 rng(9);
    std::uniform_int_distribution<uint32_t> any_bits;
    std::uniform_int_distribution<int32_t> any(-2147483647, 2147483647);
    auto bits_of = [](float f) {
        uint32_t b;
        std::memcpy(&b, &f, sizeof b);
        return b;
    };
    for (int k = 0; k < 200000; ++k) {
        const int32_t x = (k % 4 == 0) ? any(rng) >> (k % 31) : any(rng);
        EXPECT_EQ(bits_of(nsnt_q16_to_float(x)), bits_of(static_cast<float>(x) * (1.0f / 65536.0f))) << x;
        EXPECT_EQ(bits_of(nsnt_q24_to_float(x)), bits_of(static_cast<float>(x) * (1.0f / 16777216.0f))) << x;

        uint32_t b = any_bits(rng);
        b = (b & 0x807FFFFFu) | ((100u + b % 60u) << 23u); // exponents around the formats' range
        float f;
        std::memcpy(&f, &b, sizeof f);
        for (int frac : {16, 24}) {
            const double v = static_cast<double>(f) * std::ldexp(1.0, frac);
            const double bound = 2147483520.0; // the largest float below 2^31
            const double r = (std::fabs(v) >= bound) ? std::copysign(2147483647.0, v)
                                                     : std::copysign(std::floor(std::fabs(v) + 0.5), v);
            const int32_t q = (frac == 16) ? nsnt_q16_from_float(f) : nsnt_q24_from_float(f);
            const int16_t holds = (frac == 16) ? nsnt_q16_holds(f) : nsnt_q24_holds(f);
            EXPECT_EQ(q, static_cast<int32_t>(r)) << f << " Q" << frac;
            EXPECT_EQ(holds != 0, std::fabs(v) < bound) << f << " Q" << frac;
        }
    }
    EXPECT_EQ(nsnt_q_float_finite(1.0f), 1);
    EXPECT_EQ(nsnt_q_float_finite(-3.4e38f), 1);
    EXPECT_EQ(nsnt_q_float_finite(std::nanf("")), 0);
    EXPECT_EQ(nsnt_q_float_finite(HUGE_VALF), 0);
    EXPECT_EQ(nsnt_q_float_finite(-HUGE_VALF), 0);
    EXPECT_EQ(nsnt_q16_from_float(HUGE_VALF), NSNT_Q_MAX);
    EXPECT_EQ(nsnt_q24_from_float(-HUGE_VALF), -NSNT_Q_MAX);
    EXPECT_EQ(nsnt_q24_from_float(1.0e-30f), 0);
}

} // namespace
