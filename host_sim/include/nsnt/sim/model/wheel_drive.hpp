// nsnt/sim/model/wheel_drive.hpp - one tractor wheel's drive train: motor, planetary
// gearbox and the load the wheel carries (its share of the vehicle's mass and
// rolling resistance). No wheel slip: the wheel's rim speed is the ground speed.
#pragma once

#include "nsnt/sim/model/motor.hpp"
#include "nsnt/sim/realistic_config.hpp"

namespace nsnt::sim {

class WheelDrive {
public:
    // Returns a drive at rest for a wheel of radius wheel_radius_m.
    WheelDrive(const DriveConfig &drives, double wheel_radius_m);

    // Brings the drive to rest.
    void reset();

    // Advances by dt_s with the drive's input voltage held (clipped to the
    // supply), in sub-steps of at most kMaxSubstepS.
    void step(double voltage_V, double dt_s);

    // Advances a and b by dt_s as a.step(voltage_a_V, dt_s) and
    // b.step(voltage_b_V, dt_s) do, to the same bits: their sub-steps taken
    // in turn, so that the CPU overlaps the two drives' chains of divisions.
    static void step_both(WheelDrive &a, double voltage_a_V, WheelDrive &b, double voltage_b_V, double dt_s);

    // Returns the wheel speed [rad/s].
    double wheel_speed_radps() const { return motor_.speed_radps() / ratio_; }
    // Returns the wheel angle since reset [rad].
    double wheel_angle_rad() const { return motor_.angle_rad() / ratio_; }
    // Returns the motor current [A].
    double current_A() const { return motor_.current_A(); }
    // Returns the motor.
    const Motor &motor() const { return motor_; }
    // Returns the rolling resistance torque at the motor shaft at shaft speed
    // motor_radps [N m]: rolling torque * tanh(wheel speed / 0.05 rad/s) /
    // (efficiency * ratio), to the bit; what step() applies.
    double load_torque_at_Nm(double motor_radps) const;
    // Returns the shaft speed from which the rolling resistance is saturated
    // (its tanh is +-1 to the last bit) [rad/s]; NaN for none.
    double saturation_speed_radps() const { return saturation_speed_radps_; }

    // Longest integration sub-step [s]: a tenth of a 1 kHz tick, ~1/4 of the
    // electrical time constant and ~1/100 of the mechanical one.
    static constexpr double kMaxSubstepS = 1.0e-4;

private:
    // Returns the rolling resistance torque at the motor shaft for the present speed [N m].
    double load_torque_Nm() const;
    // Returns the tanh's argument of the rolling resistance at shaft speed motor_radps:
    // the wheel speed over the smoothing speed.
    double rolling_argument(double motor_radps) const;
    // Returns the sub-steps step() splits dt_s into.
    static int substeps_for(double dt_s);

    double ratio_;                  // gearbox ratio
    double efficiency_;             // gearbox efficiency
    double supply_V_;               // |voltage| <= supply
    double rolling_torque_Nm_;      // rolling resistance torque at the wheel [N m]
    double efficiency_times_ratio_; // efficiency * ratio: the torque at the shaft is the wheel's over it
    Motor motor_;
    // Where the tanh is +-1: from |shaft speed| >= saturation_speed_radps_ on
    // (NaN: nowhere) the torque is saturated_load_Nm_ forwards and
    // saturated_negative_load_Nm_ backwards [rad/s, N m].
    double saturation_speed_radps_ = 0.0;
    double saturated_load_Nm_ = 0.0;
    double saturated_negative_load_Nm_ = 0.0;
};

// Returns the inertia one motor shaft sees: gearbox, wheel and half the
// vehicle's mass reflected through the gearbox [kg m^2] (without the rotor).
double reflected_inertia_kgm2(const DriveConfig &drives, double wheel_radius_m);

} // namespace nsnt::sim
