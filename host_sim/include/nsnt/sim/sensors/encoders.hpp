// nsnt/sim/sensors/encoders.hpp - the tractor's incremental wheel encoders and the
// absolute joint encoders (paper Sec. VI: 14-bit Hengstler AD36), as the
// firmware's decoders see them: whole counts and whole codes.
#pragma once

#include <cstdint>

namespace nsnt::sim {

class WheelEncoder {
public:
    // Returns an encoder of counts_per_rev counts per wheel revolution (>= 1).
    explicit WheelEncoder(long counts_per_rev);

    // Returns the counter value at wheel angle wheel_angle_rad (a quadrature
    // counter counts the edges passed: floor), saturated at +-2^53 (NaN: 0).
    std::int64_t count(double wheel_angle_rad) const;

    // Returns the angle of one count [rad].
    double rad_per_count() const { return rad_per_count_; }

private:
    double counts_per_rad_;
    double rad_per_count_;
};

class JointEncoder {
public:
    // Returns a bits-bit absolute encoder over one turn, reading offset_rad too much.
    JointEncoder(int bits, double offset_rad);

    // Returns the decoded angle for the true angle beta_rad: the centre of the
    // code's interval (error within +-LSB/2 besides the offset), continued to
    // the turn nearest the true angle, as the firmware's decoder keeps it.
    double read(double beta_rad) const;

    // Returns one code step [rad] = 2 pi / 2^bits.
    double lsb_rad() const { return lsb_rad_; }

private:
    double lsb_rad_;
    double offset_rad_;
};

} // namespace nsnt::sim
