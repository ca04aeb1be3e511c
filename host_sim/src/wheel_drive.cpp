// One wheel's drive train; see nsnt/sim/model/wheel_drive.hpp.
#include "nsnt/sim/model/wheel_drive.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace nsnt::sim {

namespace {

constexpr double kGravityMps2 = 9.81;
// Below this wheel speed the rolling resistance fades out (tanh), so that the
// Coulomb-like force has no discontinuity at rest [rad/s].
constexpr double kRollingSmoothingRadps = 0.05;
// From |x| = 19.5 on, 1 - |tanh(x)| = 2 / (e^(2|x|) + 1) < 2.4e-17, below
// half the spacing of the doubles under 1 (2^-54 = 5.6e-17): the nearest
// double is +-1, which is what std::tanh returns there too (glibc from
// |x| = 19.062 on), without its exponential.
constexpr double kTanhIsOne = 19.5;

// Returns tanh(x), as +-1 from |x| = kTanhIsOne on.
double smooth_sign(double x) {
    return std::fabs(x) >= kTanhIsOne ? std::copysign(1.0, x) : std::tanh(x);
}

// Returns the double whose bit pattern is bits.
double double_of_bits(std::uint64_t bits) {
    double d = 0.0;
    std::memcpy(&d, &bits, sizeof d);
    return d;
}

// Returns the smallest shaft speed s >= 0 [rad/s] whose tanh argument
// (argument_of(s)) is at least kTanhIsOne, or NaN if none is. Division by a
// positive number rounds monotonically, so |argument_of(s)| grows with |s|
// and the speeds at or above it are exactly those whose smooth_sign is +-1.
template <class Argument>
double first_saturated_speed_radps(Argument argument_of) {
    const auto saturated = [&argument_of](std::uint64_t bits) {
        return std::fabs(argument_of(double_of_bits(bits))) >= kTanhIsOne;
    };
    std::uint64_t lo = 0;                   // +0
    std::uint64_t hi = 0x7FF0000000000000u; // +inf
    if (saturated(lo) || !saturated(hi)) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    // Non-negative doubles order as their bit patterns: bisect on those.
    while (hi - lo > 1u) {
        const std::uint64_t mid = lo + (hi - lo) / 2u;
        (saturated(mid) ? hi : lo) = mid;
    }
    return double_of_bits(hi);
}

} // namespace

double reflected_inertia_kgm2(const DriveConfig &drives, double wheel_radius_m) {
    const LoadParams &l = drives.load;
    const GearboxParams &g = drives.gearbox;
    // Each wheel accelerates half the vehicle (a straight-line share; the yaw
    // inertia and the trailers' coupling are not modelled, docs/realistic_mode.md). The
    // efficiency loss is applied as if the motor always drives the load.
    const double at_wheel = l.wheel_inertia_kgm2 + 0.5 * l.mass_kg * wheel_radius_m * wheel_radius_m;
    return g.inertia_kgm2 + at_wheel / (g.efficiency * g.ratio * g.ratio);
}

WheelDrive::WheelDrive(const DriveConfig &drives, double wheel_radius_m)
    : ratio_(drives.gearbox.ratio), efficiency_(drives.gearbox.efficiency), supply_V_(drives.supply_voltage_V),
      rolling_torque_Nm_(drives.load.rolling_resistance * 0.5 * drives.load.mass_kg * kGravityMps2 * wheel_radius_m),
      efficiency_times_ratio_(efficiency_ * ratio_),
      motor_(drives.motor, reflected_inertia_kgm2(drives, wheel_radius_m), drives.current_limit_A) {
    // The torque where smooth_sign is +-1, by the same expression as load_torque_at_Nm.
    saturated_load_Nm_ = rolling_torque_Nm_ * 1.0 / efficiency_times_ratio_;
    saturated_negative_load_Nm_ = rolling_torque_Nm_ * -1.0 / efficiency_times_ratio_;
    saturation_speed_radps_ = ratio_ > 0.0
                                  ? first_saturated_speed_radps([this](double s) { return rolling_argument(s); })
                                  : std::numeric_limits<double>::quiet_NaN();
}

void WheelDrive::reset() {
    motor_.reset();
}

double WheelDrive::rolling_argument(double motor_radps) const {
    return motor_radps / ratio_ / kRollingSmoothingRadps;
}

double WheelDrive::load_torque_at_Nm(double motor_radps) const {
    // At or above the saturation speed (ratio_ > 0: the argument has the
    // speed's sign) smooth_sign is +-1 and the torque one of two constants:
    // no divisions and no tanh on the drive's chain from speed to speed.
    if (std::fabs(motor_radps) >= saturation_speed_radps_) {
        return motor_radps > 0.0 ? saturated_load_Nm_ : saturated_negative_load_Nm_;
    }
    const double at_wheel = rolling_torque_Nm_ * smooth_sign(rolling_argument(motor_radps));
    return at_wheel / efficiency_times_ratio_;
}

double WheelDrive::load_torque_Nm() const {
    return load_torque_at_Nm(motor_.speed_radps());
}

int WheelDrive::substeps_for(double dt_s) {
    return std::max(1, static_cast<int>(std::ceil(dt_s / kMaxSubstepS - 1e-9)));
}

void WheelDrive::step(double voltage_V, double dt_s) {
    const double v = std::clamp(voltage_V, -supply_V_, supply_V_);
    const int n = substeps_for(dt_s);
    const double h_s = dt_s / n;
    for (int i = 0; i < n; ++i) {
        motor_.step(v, load_torque_Nm(), h_s);
    }
}

void WheelDrive::step_both(WheelDrive &a, double voltage_a_V, WheelDrive &b, double voltage_b_V, double dt_s) {
    const double va = std::clamp(voltage_a_V, -a.supply_V_, a.supply_V_);
    const double vb = std::clamp(voltage_b_V, -b.supply_V_, b.supply_V_);
    const int n = substeps_for(dt_s);
    const double h_s = dt_s / n;
    for (int i = 0; i < n; ++i) {
        a.motor_.step(va, a.load_torque_Nm(), h_s);
        b.motor_.step(vb, b.load_torque_Nm(), h_s);
    }
}

} // namespace nsnt::sim
