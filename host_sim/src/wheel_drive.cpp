// One wheel's drive train; see nsnt/sim/model/wheel_drive.hpp.
#include "nsnt/sim/model/wheel_drive.hpp"

#include <algorithm>
#include <cmath>

namespace nsnt::sim {

namespace {

constexpr double kGravityMps2 = 9.81;
// Below this wheel speed the rolling resistance fades out (tanh), so that the
// Coulomb-like force has no discontinuity at rest [rad/s].
constexpr double kRollingSmoothingRadps = 0.05;

// Returns tanh(x). From |x| = 22 on, tanh(x) is within 1e-19 of +-1, whose
// nearest double is +-1 itself: what std::tanh returns there too, without its
// exponential.
double smooth_sign(double x) {
    return std::fabs(x) >= 22.0 ? std::copysign(1.0, x) : std::tanh(x);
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
      motor_(drives.motor, reflected_inertia_kgm2(drives, wheel_radius_m), drives.current_limit_A) {}

void WheelDrive::reset() {
    motor_.reset();
}

double WheelDrive::load_torque_Nm() const {
    const double at_wheel = rolling_torque_Nm_ * smooth_sign(wheel_speed_radps() / kRollingSmoothingRadps);
    return at_wheel / efficiency_times_ratio_;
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
