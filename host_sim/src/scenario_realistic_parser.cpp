// The realistic-mode sections of a scenario; see scenario_realistic_parser.hpp and
// docs/scenarios.md. Every value is range-checked here so that the models and
// the firmware never see one they cannot use.
#include "scenario_realistic_parser.hpp"

#include "echo.hpp"
#include "nsnt/sim/model/angles.hpp"
#include "number_format.hpp"
#include "numbers.hpp"

extern "C" {
#include "nsnt/can/link.h"
#include "nsnt/pose_estimator.h"
}

#include <array>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <string>
#include <utility>

namespace nsnt::sim::detail {

namespace {

// Returns the number under key (or fallback), checked to lie in [lo, hi].
double in_range_or(const MapReader &m, const char *key, double fallback, double lo, double hi) {
    if (!m.has(key)) {
        return fallback;
    }
    const double value = m.number(key);
    if (value < lo || value > hi) {
        fail_at(m.file(), m.require(key), m.path_of(key),
                "must lie in [" + g9_text(lo) + ", " + g9_text(hi) + "], got " + g9_text(value));
    }
    return value;
}

// Returns the number under key (or fallback), checked to be >= 0.
double non_negative_or(const MapReader &m, const char *key, double fallback) {
    if (!m.has(key)) {
        return fallback;
    }
    const double value = m.number(key);
    if (value < 0.0) {
        fail_at(m.file(), m.require(key), m.path_of(key), "must be >= 0, got " + g9_text(value));
    }
    return value;
}

// Returns the whole number under key (or fallback), checked to lie in [lo, hi].
long integer_or(const MapReader &m, const char *key, long fallback, long lo, long hi) {
    return m.has(key) ? m.whole(key, lo, hi) : fallback;
}

// Returns the plain YAML boolean under key (or fallback); "yes", "on" and quoted text are rejected.
bool boolean_or(const MapReader &m, const char *key, bool fallback) {
    if (!m.has(key)) {
        return fallback;
    }
    const YAML::Node &node = m.require(key);
    const bool plain = node.Tag() == "?" || node.Tag() == "tag:yaml.org,2002:bool"; // not "!" (quoted), not !!str
    if (node.IsScalar() && plain && (node.Scalar() == "true" || node.Scalar() == "false")) {
        return node.Scalar() == "true";
    }
    fail_at(m.file(), m.where(key), m.path_of(key), "expected true or false, got " + describe(node));
}

// Returns the windows of list key (start >= 0, duration > 0) of map m.
template <typename Window>
std::vector<Window> read_windows(const MapReader &m, const char *key) {
    std::vector<Window> out;
    const YAML::Node &list = expect_sequence(m.file(), m.require(key), m.path_of(key), m.key_node(key));
    for (std::size_t i = 0; i < list.size(); ++i) {
        const MapReader w(m.file(), list[i], m.path_of(key) + "[" + std::to_string(i) + "]",
                          where(list[i], m.key_node(key)));
        w.restrict({"start", "duration"});
        Window d;
        d.start_s = w.number("start");
        if (d.start_s < 0.0) {
            fail_at(m.file(), w.require("start"), w.path_of("start"), "must be >= 0, got " + g9_text(d.start_s));
        }
        d.duration_s = w.positive("duration");
        out.push_back(d);
    }
    return out;
}

// Returns the motor map.
MotorParams read_motor(const MapReader &m) {
    m.restrict({"resistance", "inductance", "torque_constant", "rotor_inertia", "no_load_current", "nominal_voltage"});
    MotorParams p;
    p.resistance_ohm = m.ranged_or("resistance", p.resistance_ohm, kResistanceOhm);
    p.inductance_H = m.ranged_or("inductance", p.inductance_H, kInductanceH);
    p.torque_constant_NmpA = m.ranged_or("torque_constant", p.torque_constant_NmpA, kTorqueConstantNmpA);
    p.rotor_inertia_kgm2 = m.ranged_or("rotor_inertia", p.rotor_inertia_kgm2, kRotorInertiaKgm2);
    p.no_load_current_A = m.ranged_or("no_load_current", p.no_load_current_A, kNoLoadCurrentA);
    p.nominal_voltage_V = m.ranged_or("nominal_voltage", p.nominal_voltage_V, kVoltageV);
    if (p.no_load_current_A * p.resistance_ohm >= p.nominal_voltage_V) {
        const char *key = m.has("no_load_current") ? "no_load_current" : "resistance";
        fail_at(m.file(), m.has(key) ? m.require(key) : m.anchor(), m.path_of(key),
                "R * no_load_current = " + g9_text(p.no_load_current_A * p.resistance_ohm) +
                    " V must be below nominal_voltage = " + g9_text(p.nominal_voltage_V) +
                    " V (the motor would not turn unloaded)");
    }
    return p;
}

// Returns the gearbox map.
GearboxParams read_gearbox(const MapReader &m) {
    m.restrict({"ratio", "efficiency", "inertia"});
    GearboxParams g;
    g.ratio = m.ranged_or("ratio", g.ratio, kGearRatio);
    g.efficiency = m.ranged_or("efficiency", g.efficiency, kGearEfficiency);
    g.inertia_kgm2 = m.ranged_or("inertia", g.inertia_kgm2, kGearInertiaKgm2);
    return g;
}

// Returns the load map.
LoadParams read_load(const MapReader &m) {
    m.restrict({"mass", "rolling_resistance", "wheel_inertia"});
    LoadParams l;
    l.mass_kg = m.ranged_or("mass", l.mass_kg, kMassKg);
    l.rolling_resistance = in_range_or(m, "rolling_resistance", l.rolling_resistance, 0.0, 1.0);
    l.wheel_inertia_kgm2 = m.ranged_or("wheel_inertia", l.wheel_inertia_kgm2, kWheelInertiaKgm2);
    return l;
}

// Returns the camera map.
CameraConfig read_camera(const MapReader &m, double wheel_loop_hz) {
    m.restrict({"rate_hz", "latency", "jitter", "jitter_distribution", "sigma_position", "sigma_heading",
                "dropout_probability", "dropouts", "outlier_probability", "outlier_magnitude", "outlier_heading"});
    CameraConfig c;
    c.rate_hz = m.positive_or("rate_hz", c.rate_hz);
    if (c.rate_hz > wheel_loop_hz) {
        fail_at(m.file(), m.require("rate_hz"), m.path_of("rate_hz"),
                "must not exceed drives.wheel_loop_hz = " + g9_text(wheel_loop_hz) +
                    " Hz (frames are taken on its ticks)");
    }
    if (c.rate_hz < kMinCameraRateHz) {
        fail_at(m.file(), m.require("rate_hz"), m.path_of("rate_hz"),
                "must lie in [" + g9_text(kMinCameraRateHz) + ", drives.wheel_loop_hz] Hz, got " + g9_text(c.rate_hz));
    }
    c.latency_s = non_negative_or(m, "latency", c.latency_s);
    c.jitter_s = non_negative_or(m, "jitter", c.jitter_s);
    if (m.has("jitter_distribution")) {
        const std::string d = m.string("jitter_distribution");
        if (d == "uniform") {
            c.jitter_distribution = JitterDistribution::uniform;
        } else if (d == "gaussian") {
            c.jitter_distribution = JitterDistribution::gaussian;
        } else {
            fail_at(m.file(), m.require("jitter_distribution"), m.path_of("jitter_distribution"),
                    "must be uniform or gaussian, got " + echo_quoted(d));
        }
    }
    const double jitter_reach_s = c.jitter_distribution == JitterDistribution::uniform ? c.jitter_s : 3.0 * c.jitter_s;
    if (jitter_reach_s > c.latency_s) {
        fail_at(m.file(), m.has("jitter") ? m.require("jitter") : m.anchor(), m.path_of("jitter"),
                "the jitter's reach (" + g9_text(jitter_reach_s) + " s) exceeds the latency (" + g9_text(c.latency_s) +
                    " s): a frame would arrive before it was taken");
    }
    c.sigma_position_m = m.ranged_or("sigma_position", c.sigma_position_m, kCameraSigmaM);
    c.sigma_heading_rad = m.ranged_or("sigma_heading", c.sigma_heading_rad, kCameraSigmaRad);
    c.dropout_probability = in_range_or(m, "dropout_probability", c.dropout_probability, 0.0, 1.0);
    c.outlier_probability = in_range_or(m, "outlier_probability", c.outlier_probability, 0.0, 1.0);
    c.outlier_magnitude_m = m.ranged_or("outlier_magnitude", c.outlier_magnitude_m, kOutlierMagnitudeM);
    c.outlier_heading_rad = in_range_or(m, "outlier_heading", c.outlier_heading_rad, 0.0, kPi);
    if (m.has("dropouts")) {
        c.dropouts = read_windows<CameraDropout>(m, "dropouts");
    }
    return c;
}

} // namespace

DriveConfig read_drives_section(const MapReader &m, double rate_hz) {
    m.restrict({"motor", "gearbox", "load", "supply_voltage", "current_limit", "wheel_loop_hz"});
    DriveConfig p;
    if (m.has("motor")) {
        p.motor = read_motor(m.child("motor"));
    }
    if (m.has("gearbox")) {
        p.gearbox = read_gearbox(m.child("gearbox"));
    }
    if (m.has("load")) {
        p.load = read_load(m.child("load"));
    }
    p.supply_voltage_V = m.ranged_or("supply_voltage", p.supply_voltage_V, kVoltageV);
    p.current_limit_A = m.ranged_or("current_limit", p.current_limit_A, kCurrentLimitA);
    p.wheel_loop_hz = in_range_or(m, "wheel_loop_hz", p.wheel_loop_hz, 1e-3, 100000.0);
    const double ratio = p.wheel_loop_hz / rate_hz;
    if (ratio < 1.0 - 1e-9 || std::fabs(ratio - std::round(ratio)) > 1e-9 * ratio) {
        fail_at(m.file(), m.has("wheel_loop_hz") ? m.require("wheel_loop_hz") : m.anchor(), m.path_of("wheel_loop_hz"),
                "must be a whole multiple of controller.rate_hz = " + g9_text(rate_hz) + " Hz, got " +
                    g9_text(p.wheel_loop_hz));
    }
    return p;
}

SensorConfig default_sensors(std::size_t n_trailers) {
    SensorConfig s;
    s.joint_offsets_rad.assign(n_trailers, 0.0);
    return s;
}

SensorConfig read_sensors_section(const MapReader &m, std::size_t n_trailers, double wheel_loop_hz) {
    m.restrict({"wheel_encoder", "joint_encoder", "camera", "seed"});
    SensorConfig s = default_sensors(n_trailers);
    if (m.has("wheel_encoder")) {
        const MapReader w = m.child("wheel_encoder");
        w.restrict({"counts_per_rev"});
        s.wheel_counts_per_rev = integer_or(w, "counts_per_rev", s.wheel_counts_per_rev, 1, 1000000000L);
    }
    if (m.has("joint_encoder")) {
        const MapReader j = m.child("joint_encoder");
        j.restrict({"bits", "offsets"});
        s.joint_bits = static_cast<int>(integer_or(j, "bits", s.joint_bits, 1, 24));
        if (j.has("offsets")) {
            const YAML::Node &list =
                expect_sequence(j.file(), j.require("offsets"), j.path_of("offsets"), j.key_node("offsets"));
            if (list.size() != n_trailers) {
                fail_at(j.file(), j.key_node("offsets"), j.path_of("offsets"),
                        "has " + std::to_string(list.size()) + " entries, the vehicle has " +
                            std::to_string(n_trailers) + " trailers");
            }
            for (std::size_t i = 0; i < list.size(); ++i) {
                const std::string key = j.path_of("offsets") + "[" + std::to_string(i) + "]";
                const double offset = read_number(j.file(), list[i], key, j.key_node("offsets"));
                if (std::fabs(offset) > 0.5) {
                    fail_at(j.file(), list[i], key, "|offset| must be <= 0.5 rad, got " + g9_text(offset));
                }
                s.joint_offsets_rad[i] = offset;
            }
        }
    }
    if (m.has("camera")) {
        s.camera = read_camera(m.child("camera"), wheel_loop_hz);
    }
    s.seed = static_cast<std::uint64_t>(integer_or(m, "seed", static_cast<long>(s.seed), 0, kSeedMax));
    return s;
}

WheelLoopConfig read_wheel_loop_section(const MapReader &m) {
    m.restrict({"kp", "ki"});
    WheelLoopConfig w;
    w.kp_V_per_radps = m.ranged_or("kp", w.kp_V_per_radps, kWheelKpVperRadps);
    w.ki_V_per_rad = m.ranged_or("ki", w.ki_V_per_rad, kWheelKiVperRad);
    return w;
}

EstimatorConfig read_estimator_section(const MapReader &m) {
    m.restrict({"gain_position", "gain_heading", "gate_position", "gate_heading", "gate_growth", "silence_timeout",
                "reacquire_fixes", "latency_compensation", "stop_ramp", "trailers"});
    EstimatorConfig e;
    for (const char *key : {"gain_position", "gain_heading"}) {
        if (m.has(key)) {
            const double k = m.positive(key);
            if (k > 1.0) {
                fail_at(m.file(), m.require(key), m.path_of(key), "must lie in (0, 1], got " + g9_text(k));
            }
        }
    }
    e.gain_position = m.has("gain_position") ? m.number("gain_position") : e.gain_position;
    e.gain_heading = m.has("gain_heading") ? m.number("gain_heading") : e.gain_heading;
    e.gate_position_m = m.ranged_or("gate_position", e.gate_position_m, kGatePositionM);
    e.gate_heading_rad = m.ranged_or("gate_heading", e.gate_heading_rad, kGateHeadingRad);
    e.gate_growth_mps = m.ranged_or("gate_growth", e.gate_growth_mps, kGateGrowthMps);
    e.silence_timeout_s = m.ranged_or("silence_timeout", e.silence_timeout_s, kEstimatorTimeS);
    e.reacquire_fixes =
        static_cast<int>(integer_or(m, "reacquire_fixes", e.reacquire_fixes, 0, NSNT_EST_REACQUIRE_MAX));
    if (e.reacquire_fixes == 1) {
        fail_at(m.file(), m.require("reacquire_fixes"), m.path_of("reacquire_fixes"),
                "must be 0 (never) or at least 2, got 1: a single gated-out sample would restart the estimate, "
                "so the gate would reject nothing");
    }
    e.latency_compensation = boolean_or(m, "latency_compensation", e.latency_compensation);
    e.stop_ramp_s = m.ranged_or("stop_ramp", e.stop_ramp_s, kEstimatorTimeS);
    return e;
}

namespace {

// Returns one entry of can.operator.
OperatorAction read_operator_action(const MapReader &a, double duration_s) {
    static const struct {
        const char *name;
        OperatorCommand command;
    } kCommands[] = {{"arm", OperatorCommand::arm},     {"start", OperatorCommand::start},
                     {"stop", OperatorCommand::stop},   {"emergency_stop", OperatorCommand::emergency_stop},
                     {"rearm", OperatorCommand::rearm}, {"parameter", OperatorCommand::parameter}};
    OperatorAction out;
    const std::string name = a.string("command");
    bool known = false;
    for (const auto &c : kCommands) {
        if (name == c.name) {
            out.command = c.command;
            known = true;
        }
    }
    if (!known) {
        fail_at(a.file(), a.require("command"), a.path_of("command"),
                "must be arm, start, stop, emergency_stop, rearm or parameter, got " + echo_quoted(name));
    }
    switch (out.command) {
    case OperatorCommand::start:
        a.restrict({"at", "command", "trajectory", "start_at"}, "for command start");
        break;
    case OperatorCommand::parameter:
        a.restrict({"at", "command", "name", "value"}, "for command parameter");
        break;
    default:
        a.restrict({"at", "command"}, "for this command");
        break;
    }
    out.at_s = in_range_or(a, "at", 0.0, 0.0, duration_s);
    if (!a.has("at")) {
        fail_at(a.file(), a.anchor(), a.path_of("at"), "is required (when the PC sends the command) [s]");
    }
    if (out.command == OperatorCommand::start) {
        out.trajectory_id = static_cast<int>(integer_or(a, "trajectory", 0, 0, 255));
        // The DSP clock is 32-bit microseconds: it wraps after 4294.967295 s.
        out.start_at_s = in_range_or(a, "start_at", out.at_s, 0.0, 4294.967295);
    }
    if (out.command == OperatorCommand::parameter) {
        out.parameter = a.string("name");
        const nsnt_can_link_parameter_t *p = nullptr;
        std::string names;
        for (const nsnt_can_link_parameter_t &q : nsnt_can_link_parameters) {
            names += names.empty() ? "" : ", ";
            names += q.name;
            if (out.parameter == q.name) {
                p = &q;
            }
        }
        if (p == nullptr) {
            fail_at(a.file(), a.require("name"), a.path_of("name"),
                    "is not a writable parameter (" + names + "), got " + echo_quoted(out.parameter));
        }
        // The DSP's table holds the bounds; a write outside them is sent anyway (the DSP refuses
        // and counts it), but one the frame cannot carry is refused here.
        out.value = in_range_or(a, "value", 0.0, -2147.483647, 2147.483647);
        if (!a.has("value")) {
            fail_at(a.file(), a.anchor(), a.path_of("value"), std::string("is required (in ") + p->unit + ")");
        }
    }
    return out;
}

} // namespace

CanConfig read_can_section(const MapReader &m, double duration_s) {
    m.restrict({"enabled", "bitrate", "loss_rate", "corruption_rate", "replay_rate", "outages", "heartbeat_timeout",
                "operator"});
    CanConfig c;
    c.enabled = boolean_or(m, "enabled", c.enabled);
    // 125 kbit/s is the slowest rate a camera at 25 Hz and telemetry at 100 Hz fit in; 1 Mbit/s is classic CAN's top.
    c.bus.bitrate_bps = in_range_or(m, "bitrate", c.bus.bitrate_bps, 125000.0, 1000000.0);
    c.bus.loss_rate = in_range_or(m, "loss_rate", c.bus.loss_rate, 0.0, 1.0);
    c.bus.corruption_rate = in_range_or(m, "corruption_rate", c.bus.corruption_rate, 0.0, 1.0);
    c.bus.replay_rate = in_range_or(m, "replay_rate", c.bus.replay_rate, 0.0, 1.0);
    if (m.has("outages")) {
        c.bus.outages = read_windows<CanOutage>(m, "outages");
    }
    c.heartbeat_timeout_s = in_range_or(m, "heartbeat_timeout", c.heartbeat_timeout_s, 0.1, 2147.0);
    if (m.has("operator")) {
        const YAML::Node &list =
            expect_sequence(m.file(), m.require("operator"), m.path_of("operator"), m.key_node("operator"));
        c.operator_script.clear();
        for (std::size_t i = 0; i < list.size(); ++i) {
            const MapReader a(m.file(), list[i], m.path_of("operator") + "[" + std::to_string(i) + "]",
                              where(list[i], m.key_node("operator")));
            c.operator_script.push_back(read_operator_action(a, duration_s));
        }
    }
    return c;
}

std::string camera_history_problem(const CameraConfig &camera, double rate_hz) {
    const double reach_s =
        camera.jitter_distribution == JitterDistribution::uniform ? camera.jitter_s : 3.0 * camera.jitter_s;
    // The estimator keeps NSNT_EST_HISTORY poses one period apart; a frame older
    // than the oldest (less a period of slack for the reading) is never fused.
    const double history_s = static_cast<double>(NSNT_EST_HISTORY - 2) / rate_hz;
    if (camera.latency_s + reach_s < history_s) {
        return "";
    }
    return "latency + jitter = " + g9_text(camera.latency_s + reach_s) + " s reaches past the estimator's history (" +
           g9_text(history_s) + " s = NSNT_EST_HISTORY - 2 control periods): no frame could be fused";
}

namespace {

// Returns the value of key, which must be one of the names of table, or fails naming them.
template <typename Table>
auto one_of(const MapReader &m, const char *key, const Table &table) -> decltype(std::begin(table)->second) {
    const std::string name = m.string(key);
    std::string names;
    for (const auto &entry : table) {
        if (name == entry.first) {
            return entry.second;
        }
        names += names.empty() ? "" : ", ";
        names += entry.first;
    }
    fail_at(m.file(), m.require(key), m.path_of(key), "must be one of " + names + ", got '" + name + "'");
}

// Returns one entry of faults:.
FaultInjection read_fault(const MapReader &f, double duration_s, std::size_t n_trailers, bool can_enabled) {
    static const auto kKinds = [] {
        std::array<std::pair<const char *, FaultKind>, std::size(kFaultKinds)> table{};
        for (std::size_t i = 0; i < table.size(); ++i) {
            table[i] = {fault_kind_name(kFaultKinds[i]), kFaultKinds[i]};
        }
        return table;
    }();
    static const std::pair<const char *, WheelSide> kWheels[] = {{wheel_side_name(WheelSide::right), WheelSide::right},
                                                                 {wheel_side_name(WheelSide::left), WheelSide::left}};
    static const std::pair<const char *, EncoderFault> kWheelModes[] = {
        {encoder_fault_name(EncoderFault::stuck), EncoderFault::stuck},
        {encoder_fault_name(EncoderFault::garbled), EncoderFault::garbled}};
    static const std::pair<const char *, EncoderFault> kJointModes[] = {
        {encoder_fault_name(EncoderFault::stale), EncoderFault::stale},
        {encoder_fault_name(EncoderFault::invalid), EncoderFault::invalid}};
    FaultInjection out;
    out.kind = one_of(f, "kind", kKinds);
    switch (out.kind) {
    case FaultKind::camera_silent:
        f.restrict({"kind", "at", "duration"}, "for kind camera_silent");
        break;
    case FaultKind::wheel_encoder:
        f.restrict({"kind", "at", "duration", "wheel", "mode"}, "for kind wheel_encoder");
        out.wheel = one_of(f, "wheel", kWheels);
        out.mode = one_of(f, "mode", kWheelModes);
        break;
    case FaultKind::joint_encoder:
        f.restrict({"kind", "at", "duration", "joint", "mode"}, "for kind joint_encoder");
        out.joint = static_cast<std::size_t>(f.whole("joint", 1, static_cast<long>(n_trailers)) - 1);
        out.mode = one_of(f, "mode", kJointModes);
        break;
    case FaultKind::clock_step: {
        f.restrict({"kind", "at", "step_us"}, "for kind clock_step (it happens once)");
        // Within half the 32-bit microsecond clock's range: a larger jump is a smaller one the other way.
        const long step_us = f.whole("step_us", -2147483647L, 2147483647L);
        if (step_us == 0) {
            fail_at(f.file(), f.require("step_us"), f.path_of("step_us"), "must not be 0 (no step)");
        }
        out.clock_step_us = step_us;
        break;
    }
    case FaultKind::task_overrun:
        f.restrict({"kind", "at"}, "for kind task_overrun (it happens once)");
        break;
    case FaultKind::can_corruption:
        f.restrict({"kind", "at", "duration", "rate"}, "for kind can_corruption");
        if (!can_enabled) {
            fail_at(f.file(), f.require("kind"), f.path_of("kind"),
                    "needs the CAN link (can.enabled is false: camera poses bypass the bus)");
        }
        out.rate = in_range_or(f, "rate", 0.0, 0.0, 1.0);
        if (!f.has("rate") || out.rate <= 0.0) {
            fail_at(f.file(), f.has("rate") ? f.require("rate") : f.anchor(), f.path_of("rate"),
                    "is required, in (0, 1] (the probability a frame is corrupted)");
        }
        break;
    }
    if (!f.has("at")) {
        fail_at(f.file(), f.anchor(), f.path_of("at"), "is required (when the fault begins) [s]");
    }
    out.at_s = in_range_or(f, "at", 0.0, 0.0, duration_s);
    out.duration_s = f.has("duration") ? f.positive("duration") : HUGE_VAL;
    return out;
}

} // namespace

std::vector<FaultInjection> read_faults_section(const MapReader &top, double duration_s, std::size_t n_trailers,
                                                bool can_enabled) {
    std::vector<FaultInjection> out;
    const YAML::Node &list =
        expect_sequence(top.file(), top.require("faults"), top.path_of("faults"), top.key_node("faults"));
    for (std::size_t i = 0; i < list.size(); ++i) {
        const MapReader f(top.file(), list[i], top.path_of("faults") + "[" + std::to_string(i) + "]",
                          where(list[i], top.key_node("faults")));
        out.push_back(read_fault(f, duration_s, n_trailers, can_enabled));
    }
    return out;
}

} // namespace nsnt::sim::detail

namespace nsnt::sim {

const char *fault_kind_name(FaultKind kind) {
    switch (kind) {
    case FaultKind::camera_silent:
        return "camera_silent";
    case FaultKind::wheel_encoder:
        return "wheel_encoder";
    case FaultKind::joint_encoder:
        return "joint_encoder";
    case FaultKind::clock_step:
        return "clock_step";
    case FaultKind::task_overrun:
        return "task_overrun";
    case FaultKind::can_corruption:
        return "can_corruption";
    }
    return "unknown";
}

const char *wheel_side_name(WheelSide side) {
    return side == WheelSide::right ? "right" : "left";
}

const char *encoder_fault_name(EncoderFault mode) {
    switch (mode) {
    case EncoderFault::stuck:
        return "stuck";
    case EncoderFault::garbled:
        return "garbled";
    case EncoderFault::stale:
        return "stale";
    case EncoderFault::invalid:
        return "invalid";
    }
    return "unknown";
}

} // namespace nsnt::sim
