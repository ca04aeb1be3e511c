// scenario_realistic_parser.hpp - the realistic-mode sections of a scenario file
// (drives:, sensors:, can:, faults:, controller.wheel_loop, controller.estimator), read as
// strictly as the rest. Internal to nsnt_sim; scenario_parser.cpp calls them.
#pragma once

#include "nsnt/sim/realistic_config.hpp"
#include "yaml_reader.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace nsnt::sim::detail {

// Returns the drives: section (every key optional); rate_hz is the control rate
// the fast loop must be an integer multiple of.
DriveConfig read_drives_section(const MapReader &drives, double rate_hz);

// Returns the sensors: section for n_trailers joints; wheel_loop_hz bounds the camera rate.
SensorConfig read_sensors_section(const MapReader &sensors, std::size_t n_trailers, double wheel_loop_hz);

// Returns the defaults of the sensors: section for n_trailers joints.
SensorConfig default_sensors(std::size_t n_trailers);

// Returns controller.wheel_loop.
WheelLoopConfig read_wheel_loop_section(const MapReader &wheel_loop);

// Returns controller.estimator except its trailers (the caller reads that chain).
EstimatorConfig read_estimator_section(const MapReader &estimator);

// Returns the can: section; duration_s bounds the operator's times.
CanConfig read_can_section(const MapReader &can, double duration_s);

// Returns why the camera's delay reaches past what the estimator keeps (it could
// never fuse a frame) at control rate rate_hz, or "" when it fits.
std::string camera_history_problem(const CameraConfig &camera, double rate_hz);

// Returns the list faults: of top (each entry checked: its kind's keys only,
// at in [0, duration_s], joint in 1..n_trailers, can_corruption only when
// can_enabled).
std::vector<FaultInjection> read_faults_section(const MapReader &top, double duration_s, std::size_t n_trailers,
                                                bool can_enabled);

} // namespace nsnt::sim::detail
