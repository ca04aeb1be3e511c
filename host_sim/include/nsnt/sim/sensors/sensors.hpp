// nsnt/sim/sensors/sensors.hpp - what the firmware measures of the driven plant (realistic mode):
// wheel speeds from encoder counts (differenced over the fast tick for the PI
// loops and over the control period for the predictor), quantised joint
// angles with their fixed offsets, and the camera's frames.
#pragma once

#include "nsnt/sim/model/diff_drive.hpp" // WheelSpeeds
#include "nsnt/sim/model/driven_plant.hpp"
#include "nsnt/sim/scenario.hpp"
#include "nsnt/sim/sensors/camera.hpp"
#include "nsnt/sim/sensors/encoders.hpp"
#include "nsnt/sim/sensors/rng.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace nsnt::sim {

class Sensors {
public:
    // Returns the sensors of scenario, seeded with seed (sensors.seed or --seed).
    Sensors(const Scenario &scenario, std::uint64_t seed);

    // Latches the encoder counts of plant as the start of both speed windows.
    void reset(const DrivenPlant &plant);

    // Returns the wheel speeds counted since the previous call (dt_s ago): the fast loop's.
    WheelSpeeds fast_wheel_speeds(const DrivenPlant &plant, double dt_s);

    // Returns the wheel speeds counted since the previous call (dt_s ago): the predictor's.
    WheelSpeeds period_wheel_speeds(const DrivenPlant &plant, double dt_s);

    // Injects a wheel encoder fault on side from now on (faults: of the
    // scenario): stuck freezes the counter (the counts it misses stay lost),
    // garbled adds a random offset to every reading; nullopt ends the fault.
    void set_wheel_fault(WheelSide side, std::optional<EncoderFault> mode);

    // Writes the joint encoders' readings of the true beta_rad[0..N-1] to out_rad.
    void read_joints(const double *beta_rad, double *out_rad) const;

    // Returns the camera.
    Camera &camera() { return camera_; }
    const Camera &camera() const { return camera_; }

private:
    // Returns the wheel speeds counted since the window's start counts right
    // and left (dt_s ago), and moves the window's start to now.
    WheelSpeeds speeds_since(const DrivenPlant &plant, double dt_s, std::int64_t &right, std::int64_t &left);

    // The counter of one wheel as the firmware reads it, with its injected fault.
    struct WheelCounter {
        std::optional<EncoderFault> fault;
        std::int64_t frozen = 0; // stuck: the value it stays at
        std::int64_t lost = 0;   // counts missed while stuck [counts]
    };

    // Returns the reading of counter c at wheel angle wheel_angle_rad.
    std::int64_t read_counter(WheelCounter &c, double wheel_angle_rad);

    WheelEncoder wheel_encoder_;
    std::vector<JointEncoder> joints_; // one per trailer, sized once
    Camera camera_;
    std::int64_t fast_right_ = 0, fast_left_ = 0;     // counts at the last fast reading
    std::int64_t period_right_ = 0, period_left_ = 0; // counts at the last period reading
    WheelCounter counter_right_, counter_left_;
    Rng garble_; // garbled readings' offsets
};

} // namespace nsnt::sim
