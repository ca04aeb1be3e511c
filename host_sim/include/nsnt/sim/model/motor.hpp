// nsnt/sim/model/motor.hpp - one brushless DC motor as its drive sees it: the
// winding (resistance, inductance, back EMF), the drive's current limit and
// the shaft (inertia, viscous friction). Brushless with six-step or FOC
// commutation behaves at the terminals like a DC motor with the phase-to-phase
// data of the catalogue, which is the model used here (docs/realistic_mode.md).
#pragma once

#include "nsnt/sim/realistic_config.hpp"

#include <limits>

namespace nsnt::sim {

class Motor {
public:
    // Returns a motor at rest; extra_inertia_kgm2 is what the shaft drives
    // (gearbox, reflected wheel and vehicle share); |current| <= current_limit_A.
    Motor(const MotorParams &params, double extra_inertia_kgm2, double current_limit_A);

    // Brings the motor to rest, current zero, angle zero.
    void reset();

    // Advances by dt_s with the terminal voltage and the load torque at the
    // shaft held: the current follows its exact first-order response at the
    // present speed (then the drive clamps it), the shaft a semi-implicit Euler
    // step. Keep dt_s well below the mechanical time constant (~10 ms).
    void step(double voltage_V, double load_torque_Nm, double dt_s);

    // Returns the shaft speed [rad/s].
    double speed_radps() const { return speed_radps_; }
    // Returns the winding current [A].
    double current_A() const { return current_A_; }
    // Returns +1 (-1) while the drive holds the current at its positive
    // (negative) limit, else 0: the drive's "current limit active" output.
    int limit_sign() const { return current_A_ >= current_limit_A_ ? 1 : (current_A_ <= -current_limit_A_ ? -1 : 0); }
    // Returns the shaft angle since reset [rad].
    double angle_rad() const { return angle_rad_; }
    // Returns the viscous friction coefficient derived from the no-load current [N m s/rad].
    double viscous_Nms() const { return viscous_Nms_; }
    // Returns the total inertia at the shaft [kg m^2].
    double inertia_kgm2() const { return inertia_kgm2_; }
    // Returns the steady unloaded speed at voltage_V that the model settles to [rad/s].
    double no_load_speed_radps(double voltage_V) const;

private:
    MotorParams p_;
    double inertia_kgm2_;    // rotor + what it drives [kg m^2]
    double current_limit_A_; // [A]
    double viscous_Nms_;     // b: friction torque b * speed [N m s/rad]
    double speed_radps_ = 0.0;
    double current_A_ = 0.0;
    double angle_rad_ = 0.0;
    // step()'s factors for the step length cached_dt_s_ [s] (NaN: none yet):
    // decay_ = exp(-dt R / L), the current's decay over one step, and
    // friction_divisor_ = 1 + dt b / J, the implicit friction's divisor.
    double cached_dt_s_ = std::numeric_limits<double>::quiet_NaN();
    double decay_ = 0.0;
    double friction_divisor_ = 0.0;
};

} // namespace nsnt::sim
