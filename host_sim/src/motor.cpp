// The brushless DC motor model; see nsnt/sim/model/motor.hpp.
#include "nsnt/sim/model/motor.hpp"

#include <algorithm>
#include <cmath>

namespace nsnt::sim {

Motor::Motor(const MotorParams &params, double extra_inertia_kgm2, double current_limit_A)
    : p_(params), inertia_kgm2_(params.rotor_inertia_kgm2 + extra_inertia_kgm2), current_limit_A_(current_limit_A) {
    // The catalogue's no-load current is what bearing and iron losses draw at
    // no-load speed; modelled as viscous friction b = k_t I0 / w0, so that the
    // model reproduces both the no-load current and the no-load speed.
    const double k = p_.torque_constant_NmpA;
    const double no_load_radps = (p_.nominal_voltage_V - p_.resistance_ohm * p_.no_load_current_A) / k;
    viscous_Nms_ = no_load_radps > 0.0 ? k * p_.no_load_current_A / no_load_radps : 0.0;
}

void Motor::reset() {
    speed_radps_ = 0.0;
    current_A_ = 0.0;
    angle_rad_ = 0.0;
}

void Motor::step(double voltage_V, double load_torque_Nm, double dt_s) {
    if (!(dt_s == cached_dt_s_)) {
        // The factors that depend on the step alone, computed once per step
        // length (a drive steps at one length): the same expressions, so the
        // same values, as computing them every step.
        cached_dt_s_ = dt_s;
        decay_ = std::exp(-dt_s * p_.resistance_ohm / p_.inductance_H);
        friction_divisor_ = 1.0 + dt_s * viscous_Nms_ / inertia_kgm2_;
    }
    const double k = p_.torque_constant_NmpA;
    // In SI units the back-EMF constant equals the torque constant.
    const double i_final_A = (voltage_V - k * speed_radps_) / p_.resistance_ohm;
    current_A_ = i_final_A + (current_A_ - i_final_A) * decay_;
    current_A_ = std::clamp(current_A_, -current_limit_A_, current_limit_A_);
    // Friction implicit: stable for any step, exact at steady state.
    const double before_radps = speed_radps_;
    speed_radps_ = (speed_radps_ + dt_s * (k * current_A_ - load_torque_Nm) / inertia_kgm2_) / friction_divisor_;
    angle_rad_ += 0.5 * (before_radps + speed_radps_) * dt_s;
}

double Motor::no_load_speed_radps(double voltage_V) const {
    const double k = p_.torque_constant_NmpA;
    return voltage_V / (k + p_.resistance_ohm * viscous_Nms_ / k);
}

} // namespace nsnt::sim
