// nsnt/sim/realistic_config.hpp - what the realistic mode simulates beside the
// kinematics: the wheel drives (drives:), the sensors (sensors:), the wheel
// speed loops and the pose estimator of the firmware (controller.wheel_loop,
// controller.estimator). docs/scenarios.md lists the keys; docs/realistic_mode.md says
// where every default comes from. The defaults are the paper's testbed
// (Michalek, Sec. VI) where it says something and marked assumptions where not.
#pragma once

#include "nsnt/sim/model/chain.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace nsnt::sim {

// One brushless motor at its shaft. Defaults: maxon EC 45 flat 50 W, 24 V
// winding (maxon catalogue, "EC 45 flat 43.5 mm, brushless, 50 watt", 24 V column).
struct MotorParams {
    double resistance_ohm = 0.942;        // terminal resistance phase to phase [ohm]
    double inductance_H = 0.363e-3;       // terminal inductance phase to phase [H]
    double torque_constant_NmpA = 0.0360; // k_t [N m/A]; also the back-EMF constant [V s/rad]
    double rotor_inertia_kgm2 = 135e-7;   // 135 g cm^2 [kg m^2]
    double no_load_current_A = 0.238;     // at nominal voltage; sets the motor's viscous friction [A]
    double nominal_voltage_V = 24.0;      // where the no-load current was measured [V]
};

// The planetary gearbox between motor and wheel.
struct GearboxParams {
    double ratio = 47.0;          // motor turns per wheel turn (paper: 47:1)
    double efficiency = 0.75;     // (0, 1]; assumption: 3-stage planetary class
    double inertia_kgm2 = 9.1e-7; // at the motor shaft [kg m^2]; assumption
};

// What each wheel drives. Assumptions for a ~4 kg laboratory vehicle.
struct LoadParams {
    double mass_kg = 4.0;             // whole vehicle; each wheel accelerates half of it [kg]
    double rolling_resistance = 0.02; // c_rr [-]: force c_rr m g / 2 per wheel, against the motion
    double wheel_inertia_kgm2 = 5e-5; // wheel and hub about the axle [kg m^2]
};

struct DriveConfig {
    MotorParams motor;
    GearboxParams gearbox;
    LoadParams load;
    double supply_voltage_V = 24.0; // the drives' supply = wheel PI output limit [V]
    double current_limit_A = 5.0;   // the drives' current limit, |i| <= this [A]
    double wheel_loop_hz = 1000.0;  // fast loop rate; an integer multiple of controller.rate_hz [Hz]
};

struct CameraDropout {
    double start_s = 0.0;    // capture times in [start, start + duration) give no frame [s]
    double duration_s = 0.0; // [s], > 0
};

enum class JitterDistribution {
    uniform,
    gaussian
};

struct CameraConfig {
    double rate_hz = 25.0;    // frames per second (paper: 25 Hz) [Hz]
    double latency_s = 0.080; // mean capture-to-delivery delay [s]
    double jitter_s = 0.004;  // uniform: half-width; gaussian: sigma (clipped at 3 sigma) [s]
    JitterDistribution jitter_distribution = JitterDistribution::uniform;
    double sigma_position_m = 0.0007; // per axis [m]
    double sigma_heading_rad = 0.010; // [rad]
    double dropout_probability = 0.0; // per frame, in [0, 1]
    std::vector<CameraDropout> dropouts;
    double outlier_probability = 0.0;  // per delivered frame, in [0, 1]
    double outlier_magnitude_m = 0.05; // an outlier's position is off by this, random direction [m]
    double outlier_heading_rad = 0.3;  // and its heading by up to this, uniform [rad]
};

struct SensorConfig {
    long wheel_counts_per_rev = 94000;     // wheel encoder counts per WHEEL revolution
    int joint_bits = 14;                   // absolute joint encoders (paper: 14-bit Hengstler AD36)
    std::vector<double> joint_offsets_rad; // fixed error per joint, N entries (zeros by default) [rad]
    CameraConfig camera;
    std::uint64_t seed = 1; // every random stream is derived from it; --seed replaces it
};

struct WheelLoopConfig {
    double kp_V_per_radps = 4.0; // proportional gain [V/(rad/s)] of the wheel speed error
    double ki_V_per_rad = 330.0; // integral gain [V/rad]
};

struct EstimatorConfig {
    double gain_position = 0.05;    // K_p in (0, 1]
    double gain_heading = 0.03;     // K_theta in (0, 1]
    double gate_position_m = 0.03;  // [m]
    double gate_heading_rad = 0.15; // [rad]
    double gate_growth_mps = 0.01;  // gate widening per second without a fix [m/s]
    double silence_timeout_s = 5.0; // camera silent after this long without an accepted fix [s]
    int reacquire_fixes =
        0; // restart from K consecutive agreeing gated-out samples; 0: never (default, see docs/estimator.md)
    bool latency_compensation = true;
    double stop_ramp_s = 1.0;      // the controlled stop's ramp [s]
    std::optional<Chain> trailers; // the predictor's geometry; the true vehicle when absent
};

struct CanOutage {
    double start_s = 0.0;    // frames whose transmission would start in [start, start + duration)
    double duration_s = 0.0; // are not transmitted (a pulled cable) [s], > 0
};

struct CanCorruptionWindow {
    double start_s = 0.0;    // frames whose transmission ends in [start, start + duration)
    double duration_s = 0.0; // are corrupted with probability rate [s], > 0 (may be +infinity)
    double rate = 0.0;       // per frame, in [0, 1]
};

// The faults and the rate of the simulated bus.
struct CanBusConfig {
    double bitrate_bps = 1e6;     // the robot's bus: 1 Mbit/s
    double loss_rate = 0.0;       // per frame: on the wire, but lost at its receiver, in [0, 1]
    double corruption_rate = 0.0; // per frame: one data bit flipped where the bus CRC does not see it, in [0, 1]
    double replay_rate = 0.0;     // per frame: the same bytes delivered once more right after, in [0, 1]
    std::vector<CanOutage> outages;
    std::vector<CanCorruptionWindow> corruption_windows; // replace corruption_rate inside each window
};

// What the operator sends (operator_command and parameter_write, docs/can.md).
enum class OperatorCommand {
    arm,
    start,
    stop,
    emergency_stop,
    rearm,
    parameter
};

struct OperatorAction {
    double at_s = 0.0; // when the PC sends it [s]
    OperatorCommand command = OperatorCommand::arm;
    int trajectory_id = 0;   // start
    double start_at_s = 0.0; // start: the trajectory's t = 0 on the DSP clock [s]
    std::string parameter;   // parameter: its scenario key (the link's parameter table)
    double value = 0.0;      // parameter: in its unit
};

// The CAN link of the realistic mode: camera poses, operator commands and
// telemetry as frames over a simulated bus (docs/can.md, "The SIL on the bus").
struct CanConfig {
    bool enabled = true; // false: camera poses go straight to the firmware (no bus)
    CanBusConfig bus;
    double heartbeat_timeout_s = 0.3; // the DSP's PC heartbeat timeout (3 heartbeat_pc periods)
    // The operator's script; by default arm and start at t = 0 (start_at 0).
    std::vector<OperatorAction> operator_script = {
        OperatorAction{0.0, OperatorCommand::arm, 0, 0.0, "", 0.0},
        OperatorAction{0.0, OperatorCommand::start, 0, 0.0, "", 0.0},
    };
};

// What an injected fault does (faults: in docs/scenarios.md), realistic mode only.
enum class FaultKind {
    camera_silent, // no camera frame reaches the DSP from at_s on
    wheel_encoder, // one wheel encoder stuck (its count frozen) or garbled (random counts)
    joint_encoder, // one joint encoder stale (its reading frozen) or invalid (no reading: NaN)
    clock_step,    // the DSP's HAL clock jumps by clock_step_us at at_s, for good
    task_overrun,  // the deadline monitor raises NSNT_TARGET_FAULT_TASK_OVERRUN once at at_s
    can_corruption // the bus flips one payload bit of a frame with probability rate
};

// The kinds, for iterating over them.
constexpr FaultKind kFaultKinds[] = {FaultKind::camera_silent, FaultKind::wheel_encoder, FaultKind::joint_encoder,
                                     FaultKind::clock_step,    FaultKind::task_overrun,  FaultKind::can_corruption};

// Returns the name of kind in a scenario's faults: ("camera_silent", ...).
const char *fault_kind_name(FaultKind kind);

enum class WheelSide {
    right,
    left
};

enum class EncoderFault {
    stuck,   // wheel: the count stays at its value at at_s
    garbled, // wheel: each reading is the true count plus a random offset
    stale,   // joint: the reading stays at its value at at_s
    invalid  // joint: the reading is not a number
};

// Returns the name of side in faults: ("right", "left").
const char *wheel_side_name(WheelSide side);

// Returns the name of mode in faults: ("stuck", "garbled", "stale", "invalid").
const char *encoder_fault_name(EncoderFault mode);

// One entry of faults:. Active over [at_s, at_s + duration_s); for good when
// duration_s is absent (infinity). A clock step and an overrun happen once.
struct FaultInjection {
    FaultKind kind = FaultKind::camera_silent;
    double at_s = 0.0;                       // when it begins [s]
    double duration_s = 0.0;                 // how long it lasts [s], > 0; +infinity: for good
    WheelSide wheel = WheelSide::right;      // wheel_encoder
    EncoderFault mode = EncoderFault::stuck; // wheel_encoder, joint_encoder
    std::size_t joint = 0;                   // joint_encoder: 0-based index (the scenario's "joint" is 1-based)
    std::int64_t clock_step_us = 0;          // clock_step: the jump, != 0 [us]
    double rate = 0.0;                       // can_corruption: per frame, in (0, 1]
    // Returns true when the fault acts at time t_s.
    bool active_at(double t_s) const { return t_s >= at_s && t_s - at_s < duration_s; }
};

// Everything the realistic mode adds to a scenario.
struct RealisticConfig {
    DriveConfig drives;
    SensorConfig sensors;
    WheelLoopConfig wheel_loop;
    EstimatorConfig estimator;
    CanConfig can;
    std::vector<FaultInjection> faults; // faults:, in the file's order
};

} // namespace nsnt::sim
