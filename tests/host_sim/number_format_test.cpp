// The trace's %.9g formatter (host_sim/src/number_format.hpp) against
// std::to_chars, the reference it must match byte for byte.
#include "number_format.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace {

using nsnt::sim::detail::format_g9;

// Returns value as std::to_chars writes it with 9 significant digits.
std::string reference_g9(double value) {
    char text[64];
    return std::string(text, std::to_chars(text, text + sizeof text, value, std::chars_format::general, 9).ptr);
}

// Returns value as format_g9 writes it.
std::string fast_g9(double value) {
    char text[64];
    return std::string(text, format_g9(text, text + sizeof text, value));
}

TEST(NumberFormat, RandomDoublesOfEveryMagnitudeMatchToChars) {
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> mantissa(1.0, 10.0);
    long checked = 0;
    for (int decade = -25; decade <= 12; ++decade) {
        for (int i = 0; i < 20000; ++i) {
            const double v = mantissa(rng) * std::pow(10.0, decade) * ((i & 1) != 0 ? -1.0 : 1.0);
            ASSERT_EQ(fast_g9(v), reference_g9(v)) << "value " << reference_g9(v) << " decade " << decade;
            ++checked;
        }
    }
    EXPECT_EQ(checked, 38L * 20000L);
}

// Mostly magnitudes outside the fast range (std::to_chars' path), every sign and exponent.
TEST(NumberFormat, RandomBitPatternsMatchToChars) {
    std::mt19937_64 rng(777);
    for (int i = 0; i < 200000; ++i) {
        const std::uint64_t bits = rng();
        double v = 0.0;
        std::memcpy(&v, &bits, sizeof v);
        if (!std::isfinite(v)) {
            continue; // format_g9 writes "nan" for every NaN; the last test checks them
        }
        ASSERT_EQ(fast_g9(v), reference_g9(v)) << "bits " << std::hex << bits;
    }
}

TEST(NumberFormat, TiesDecadesAndSpecialValuesMatchToChars) {
    // Exact ties at the 9th digit (rounded to even), values that round up a
    // decade, the edges of the fast range, zeros, integers and non-finite values.
    const std::vector<double> values = {123456789.5,
                                        123456788.5,
                                        999999999.5,
                                        999999999.4,
                                        99999999.95,
                                        9.999999995,
                                        9.9999999949,
                                        0.5,
                                        0.25,
                                        0.125,
                                        1e-4,
                                        9.9999999996e-5,
                                        1e-5,
                                        1e-21,
                                        9.99999999e-22,
                                        1e9,
                                        999999999.0,
                                        1e-20,
                                        0.0,
                                        -0.0,
                                        1.0,
                                        -10.0,
                                        16.0,
                                        427.492157,
                                        0.0707106781,
                                        1.122755316866063e-05,
                                        0.01,
                                        std::numeric_limits<double>::min(),
                                        std::numeric_limits<double>::denorm_min(),
                                        std::numeric_limits<double>::max(),
                                        -std::numeric_limits<double>::max(),
                                        2.5e15,
                                        1e300};
    for (const double v : values) {
        EXPECT_EQ(fast_g9(v), reference_g9(v)) << v;
        EXPECT_EQ(fast_g9(std::nextafter(v, 2e300)), reference_g9(std::nextafter(v, 2e300))) << v;
        EXPECT_EQ(fast_g9(std::nextafter(v, -2e300)), reference_g9(std::nextafter(v, -2e300))) << v;
    }
    EXPECT_EQ(fast_g9(std::numeric_limits<double>::quiet_NaN()), "nan");
    EXPECT_EQ(fast_g9(std::numeric_limits<double>::infinity()), "inf");
    EXPECT_EQ(fast_g9(-std::numeric_limits<double>::infinity()), "-inf");
}

} // namespace
