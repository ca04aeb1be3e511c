// Wheel and joint encoder quantisation; see nsnt/sim/sensors/encoders.hpp.
#include "nsnt/sim/sensors/encoders.hpp"

#include "nsnt/sim/model/angles.hpp"
#include "saturate.hpp"

#include <algorithm>
#include <cmath>

namespace nsnt::sim {

WheelEncoder::WheelEncoder(long counts_per_rev) {
    const double n = static_cast<double>(std::max(1L, counts_per_rev));
    counts_per_rad_ = n / kTwoPi;
    rad_per_count_ = kTwoPi / n;
}

std::int64_t WheelEncoder::count(double wheel_angle_rad) const {
    // Saturated: a diverging wheel still gives a count, and two counts a defined difference.
    return detail::saturated_count(std::floor(wheel_angle_rad * counts_per_rad_));
}

JointEncoder::JointEncoder(int bits, double offset_rad)
    : lsb_rad_(kTwoPi / std::ldexp(1.0, std::clamp(bits, 1, 30))), offset_rad_(offset_rad) {}

double JointEncoder::read(double beta_rad) const {
    const double seen_rad = beta_rad + offset_rad_;
    // floor(seen / LSB) modulo 2^bits is the code of the wrapped angle; its
    // centre, continued to the turn of the true angle, is the same number.
    const double code = std::floor(seen_rad / lsb_rad_);
    return (code + 0.5) * lsb_rad_;
}

} // namespace nsnt::sim
