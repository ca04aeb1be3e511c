// saturate.hpp - a double converted to an integer count (encoder counts,
// microseconds) with a defined result for every input: a cast of a double
// beyond the integer's range is undefined behaviour in C++, and a diverging
// run produces exactly such doubles. Internal to nsnt_sim.
#pragma once

#include <cmath>
#include <cstdint>

namespace nsnt::sim::detail {

// The magnitude a converted count saturates at: 2^53, exact in a double and
// small enough that the difference of two counts cannot overflow an int64.
inline constexpr std::int64_t kSaturatedCountMax = std::int64_t{1} << 53;

// Returns the whole number x (already floored or rounded) as an integer,
// clamped to [-kSaturatedCountMax, kSaturatedCountMax]; NaN gives 0.
inline std::int64_t saturated_count(double x) {
    constexpr double kMax = static_cast<double>(kSaturatedCountMax);
    if (std::isnan(x)) {
        return 0;
    }
    return static_cast<std::int64_t>(x < -kMax ? -kMax : (x > kMax ? kMax : x));
}

} // namespace nsnt::sim::detail
