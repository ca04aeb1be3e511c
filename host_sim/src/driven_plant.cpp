// The realistic mode's plant: the kinematic chain driven by its wheel drives; see nsnt/sim/model/driven_plant.hpp.
#include "nsnt/sim/model/driven_plant.hpp"

#include "nsnt/sim/model/diff_drive.hpp"

namespace nsnt::sim {

DrivenPlant::DrivenPlant(const Scenario &scenario)
    // One RK4 step per fast tick: the Plant's rate is the fast loop's.
    : plant_(scenario.vehicle, scenario.realistic.drives.wheel_loop_hz),
      right_(scenario.realistic.drives, scenario.tractor.wheel_radius_m),
      left_(scenario.realistic.drives, scenario.tractor.wheel_radius_m),
      wheel_radius_m_(scenario.tractor.wheel_radius_m), track_width_m_(scenario.tractor.track_width_m) {}

void DrivenPlant::reset(const std::vector<double> &beta_rad, const Pose &q_N) {
    plant_.reset(beta_rad, q_N);
    right_.reset();
    left_.reset();
}

Twist DrivenPlant::twist_of(double right_radps, double left_radps) const {
    return twist_from_wheels(wheel_radius_m_, track_width_m_, right_radps, left_radps);
}

Twist DrivenPlant::tractor_twist() const {
    return twist_of(right_.wheel_speed_radps(), left_.wheel_speed_radps());
}

void DrivenPlant::step(double voltage_right_V, double voltage_left_V, double dt_s) {
    const double right_before_rad = right_.wheel_angle_rad();
    const double left_before_rad = left_.wheel_angle_rad();
    WheelDrive::step_both(right_, voltage_right_V, left_, voltage_left_V, dt_s);
    const Twist u0 = twist_of((right_.wheel_angle_rad() - right_before_rad) / dt_s,
                              (left_.wheel_angle_rad() - left_before_rad) / dt_s);
    plant_.advance(u0, dt_s, 1);
}

} // namespace nsnt::sim
