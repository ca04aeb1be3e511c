// The scenario file schema (docs/scenarios.md) and its assumption checks:
// A1-A3 of Sec. II via nsnt_chain_check, C2 by scanning the reference speed,
// and nsnt_controller_cfg_check on the assembled configuration. The first
// problem found is returned with its key path and line.
#include "nsnt/sim/scenario.hpp"

#include "echo.hpp"
#include "nsnt/sim/model/angles.hpp"
#include "number_format.hpp"
#include "overrides.hpp"
#include "scenario_realistic_parser.hpp"
#include "yaml_reader.hpp"

extern "C" {
#include "nsnt/config.h"
#include "nsnt/reference.h"
#include "nsnt/status.h"
#include "nsnt/pose_estimator.h"
#include "nsnt/vehicle.h"
#include "nsnt/wheel_pi.h"
}

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace nsnt::sim {

namespace {

using detail::fail_at;
using detail::g9_text;
using detail::MapReader;
using detail::ScenarioFailure;

// The YAML nodes of a trailer list, kept so that later checks can point at a line.
struct ChainNodes {
    std::string path;              // "vehicle.trailers" or "controller.model.trailers"
    YAML::Node list;               // the sequence
    std::vector<YAML::Node> items; // each {L, Lh} map
    std::vector<YAML::Node> L, Lh; // their values
};

// Returns the chain in list (1..NSNT_MAX_TRAILERS entries of {L, Lh}), recording the nodes.
// Errors about the list as a whole point at anchor (the key "trailers").
Chain read_chain(const std::string &file, const YAML::Node &list, const YAML::Node &anchor, const std::string &path,
                 ChainNodes &nodes) {
    if (!list.IsSequence()) {
        fail_at(file, anchor, path, "expected a list, got " + detail::describe(list));
    }
    nodes.path = path;
    nodes.list = anchor;
    if (list.size() == 0) {
        fail_at(file, anchor, path, "needs at least 1 trailer");
    }
    if (list.size() > NSNT_MAX_TRAILERS) {
        fail_at(file, anchor, path,
                std::to_string(list.size()) + " trailers, at most " + std::to_string(NSNT_MAX_TRAILERS) +
                    " (NSNT_MAX_TRAILERS)");
    }
    Chain chain;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string item_path = path + "[" + std::to_string(i) + "]";
        // An empty item ("-" alone) has no line of its own in yaml-cpp: cite the list's key.
        const MapReader item(file, list[i], item_path, detail::where(list[i], anchor));
        // A joint limit belongs to the vehicle (the controller's configuration reads it from there).
        const bool vehicle = path == "vehicle.trailers";
        if (vehicle) {
            item.restrict({"L", "Lh", "joint_limit"});
        } else {
            item.restrict({"L", "Lh"});
        }
        Trailer t;
        t.L_m = item.number("L");
        t.Lh_m = item.number("Lh");
        if (vehicle && item.has("joint_limit")) {
            t.joint_limit_rad = item.number("joint_limit");
            if (!(t.joint_limit_rad > 0.0 && t.joint_limit_rad <= kPi)) {
                fail_at(file, item.require("joint_limit"), item_path + ".joint_limit",
                        "joint limit must be in (0, pi] rad, got " + g9_text(t.joint_limit_rad) + " (trailer " +
                            std::to_string(i + 1) + ")");
            }
        }
        chain.push_back(t);
        nodes.items.push_back(list[i]);
        nodes.L.push_back(item.require("L"));
        nodes.Lh.push_back(item.require("Lh"));
    }
    // The plausible ranges; Lh = 0 is left to nsnt_chain_check, which names assumption A1.
    for (std::size_t i = 0; i < chain.size(); ++i) {
        const std::string item_path = path + "[" + std::to_string(i) + "]";
        detail::read_ranged(file, nodes.L[i], item_path + ".L", nodes.L[i], detail::kVehicleLengthM);
        if (chain[i].Lh_m != 0.0) {
            detail::read_ranged(file, nodes.Lh[i], item_path + ".Lh", nodes.Lh[i], detail::kHitchOffsetM);
        }
    }
    return chain;
}

// Throws unless the gain of chain (detail::kMaxChainGain) stays within its bound, pointing at its key.
void check_chain_gain(const std::string &file, const Chain &chain, const ChainNodes &nodes) {
    double gain = 1.0;
    for (const Trailer &t : chain) {
        const double ratio = t.L_m / std::fabs(t.Lh_m);
        gain *= std::fmax(1.0, std::fmax(ratio, 1.0 / ratio));
    }
    if (gain > detail::kMaxChainGain) {
        fail_at(file, nodes.list, nodes.path,
                "the chain's gain prod max(1, L/|Lh|, |Lh|/L) = " + g9_text(gain) + " exceeds " +
                    g9_text(detail::kMaxChainGain) +
                    " (every measurement error reaches the tractor multiplied by it: no vehicle drives it)");
    }
}

// Throws the error nsnt_chain_check reports for chain, or the gain's, pointing at its key; returns its warnings.
uint16_t check_chain(const std::string &file, const Chain &chain, const ChainNodes &nodes) {
    const nsnt_chain_t c = to_nsnt_chain(chain);
    const nsnt_check_t check = nsnt_chain_check(&c);
    if (check.status == NSNT_OK) {
        check_chain_gain(file, chain, nodes);
        return check.warnings;
    }
    const std::size_t i = check.trailer_index;
    if (i < 1 || i > chain.size()) {
        fail_at(file, nodes.list, nodes.path, nsnt_status_str(check.status));
    }
    const std::string item = nodes.path + "[" + std::to_string(i - 1) + "]";
    const std::string which = "trailer " + std::to_string(i);
    const Trailer &t = chain[i - 1];
    switch (check.status) {
    case NSNT_ERR_LENGTH:
        fail_at(file, nodes.L[i - 1], item + ".L",
                "trailer length must be > 0, got " + g9_text(t.L_m) + " m (" + which + ")");
    case NSNT_ERR_A1_ZERO_OFFSET:
        fail_at(file, nodes.Lh[i - 1], item + ".Lh",
                "hitching offset is 0 (assumption A1: J_" + std::to_string(i) + "^-1 must exist; " + which + ")");
    case NSNT_ERR_A3_OFFSET_TOO_LONG:
        fail_at(file, nodes.Lh[i - 1], item + ".Lh",
                "hitching offset " + g9_text(t.Lh_m) + " m is negative and |Lh| >= L = " + g9_text(t.L_m) +
                    " m (assumption A3: a negative offset must be shorter than the trailer; " + which + ")");
    default:
        fail_at(file, nodes.items[i - 1], item, std::string(nsnt_status_str(check.status)) + " (" + which + ")");
    }
}

// Returns the tractor map's values (every key optional).
Tractor read_tractor(const MapReader &m) {
    m.restrict({"wheel_radius", "track_width", "max_wheel_speed"});
    Tractor t;
    t.wheel_radius_m = m.ranged_or("wheel_radius", t.wheel_radius_m, detail::kVehicleLengthM);
    t.track_width_m = m.ranged_or("track_width", t.track_width_m, detail::kVehicleLengthM);
    // 0 disables the velocity scaling block.
    t.max_wheel_speed_radps = m.ranged_or("max_wheel_speed", t.max_wheel_speed_radps, detail::kWheelSpeedLimitRadps);
    return t;
}

// Returns the outer-loop law and the gains of that law (only its own gain keys allowed).
OuterLoop read_outer_loop(const MapReader &m) {
    OuterLoop o;
    const std::string law = m.string("law");
    if (law == "samson") {
        m.restrict({"law", "k0", "xi"}, "for law samson");
        o.law = NSNT_LAW_SAMSON;
        o.samson.k0_pm2 = m.ranged_or("k0", o.samson.k0_pm2, detail::kGainK0Pm2);
        o.samson.xi = m.ranged_or("xi", o.samson.xi, detail::kGainXi);
    } else if (law == "kanayama") {
        m.restrict({"law", "kx", "ky", "ktheta"}, "for law kanayama");
        o.law = NSNT_LAW_KANAYAMA;
        o.kanayama.kx_ps = m.ranged_or("kx", o.kanayama.kx_ps, detail::kGainKxPs);
        o.kanayama.ky_pm2 = m.ranged_or("ky", o.kanayama.ky_pm2, detail::kGainKyPm2);
        o.kanayama.ktheta_pm = m.ranged_or("ktheta", o.kanayama.ktheta_pm, detail::kGainKthetaPm);
    } else {
        fail_at(m.file(), m.require("law"), m.path_of("law"),
                "unknown law " + detail::echo_quoted(law) + " (known: samson, kanayama)");
    }
    return o;
}

// Returns the reference map's values; the keys allowed depend on its kind.
Reference read_reference(const MapReader &m) {
    Reference r;
    const std::string kind = m.string("kind");
    if (kind == "lissajous") {
        m.restrict({"kind", "direction", "ax", "ay", "wx", "wy", "px", "py", "cx", "cy"}, "for kind lissajous");
        r.kind = NSNT_REF_LISSAJOUS;
    } else if (kind == "line") {
        m.restrict({"kind", "direction", "x0", "y0", "heading", "speed"}, "for kind line");
        r.kind = NSNT_REF_LINE;
    } else {
        fail_at(m.file(), m.require("kind"), m.path_of("kind"),
                "unknown reference kind " + detail::echo_quoted(kind) + " (known: lissajous, line)");
    }
    const std::string direction = m.string("direction");
    if (direction == "forward") {
        r.direction = NSNT_DIR_FORWARD;
    } else if (direction == "backward") {
        r.direction = NSNT_DIR_BACKWARD;
    } else {
        fail_at(m.file(), m.require("direction"), m.path_of("direction"),
                "must be forward or backward, got " + detail::echo_quoted(direction));
    }
    if (r.kind == NSNT_REF_LISSAJOUS) {
        LissajousRef &l = r.lissajous;
        l.ax_m = m.ranged("ax", detail::kAmplitudeM);
        l.ay_m = m.ranged("ay", detail::kAmplitudeM);
        l.wx_radps = m.ranged("wx", detail::kPathFrequencyRadps);
        l.wy_radps = m.ranged("wy", detail::kPathFrequencyRadps);
        l.px_rad = m.ranged_or("px", 0.0, detail::kAngleRad);
        l.py_rad = m.ranged_or("py", 0.0, detail::kAngleRad);
        l.cx_m = m.ranged_or("cx", 0.0, detail::kPositionM);
        l.cy_m = m.ranged_or("cy", 0.0, detail::kPositionM);
    } else {
        LineRef &l = r.line;
        l.x0_m = m.ranged_or("x0", 0.0, detail::kPositionM);
        l.y0_m = m.ranged_or("y0", 0.0, detail::kPositionM);
        l.heading_rad = m.ranged_or("heading", 0.0, detail::kAngleRad);
        l.speed_mps = m.ranged("speed", detail::kPathSpeedMps);
    }
    return r;
}

// Throws when the reference speed drops below NSNT_REF_MIN_SPEED_MPS somewhere in
// [0, duration] (condition C2), scanned at 1/(10 rate) steps, but at most
// kMaxPeriods steps so that the scan never costs more than the run it guards.
void check_c2(const Scenario &s, const MapReader &ref_map) {
    const nsnt_ref_cfg_t cfg = to_nsnt_ref(s.reference);
    const double steps = std::fmin(std::ceil(10.0 * s.duration_s * s.rate_hz), kMaxPeriods);
    const double dt_s = std::fmax(1.0 / (10.0 * s.rate_hz), s.duration_s / steps);
    const long n = static_cast<long>(std::ceil(s.duration_s / dt_s));
    // The scan compares squared speeds: a float's square is exact in double, so
    // this is the test |p'| >= limit up to one rounding, without hypot's cost
    // at every step. A dip is then measured with hypot.
    const double limit_mps = static_cast<double>(NSNT_REF_MIN_SPEED_MPS);
    const double limit2_m2ps2 = limit_mps * limit_mps;
    for (long j = 0; j <= n; ++j) {
        const double t_s = std::fmin(static_cast<double>(j) * dt_s, s.duration_s);
        const nsnt_path_point_t p = nsnt_ref_path(&cfg, static_cast<float>(t_s));
        const double dx_mps = static_cast<double>(p.dx_mps);
        const double dy_mps = static_cast<double>(p.dy_mps);
        if (!(dx_mps * dx_mps + dy_mps * dy_mps >= limit2_m2ps2)) {
            const double speed_mps = std::hypot(dx_mps, dy_mps);
            // Follow the dip to its bottom: that is where the speed vanishes.
            double t_min_s = t_s, speed_min_mps = speed_mps;
            for (long i = j + 1; i <= n; ++i) {
                const double t_i_s = std::fmin(static_cast<double>(i) * dt_s, s.duration_s);
                const nsnt_path_point_t q = nsnt_ref_path(&cfg, static_cast<float>(t_i_s));
                const double v = std::hypot(static_cast<double>(q.dx_mps), static_cast<double>(q.dy_mps));
                if (!(v < speed_min_mps)) {
                    break;
                }
                t_min_s = t_i_s;
                speed_min_mps = v;
            }
            char limit[32];
            std::snprintf(limit, sizeof limit, "%.3g", static_cast<double>(NSNT_REF_MIN_SPEED_MPS));
            fail_at(s.file, ref_map.anchor(), "reference",
                    "the reference speed vanishes at t = " + g9_text(t_min_s) + " s (|p'| = " + g9_text(speed_min_mps) +
                        " m/s < " + limit + " m/s; condition C2 needs u_Nr != 0 at all times)");
        }
    }
}

// Throws unless rate_hz lies in [kMinRateHz, kMaxRateHz] and the run has
// 1 <= round(duration * rate_hz) <= kMaxPeriods periods, computed in double
// before anything casts it (a zero-period run would "pass" with no samples).
void check_period_count(const Scenario &s, const MapReader &top, const MapReader &controller,
                        const ParseOptions &options) {
    if (s.rate_hz < kMinRateHz || s.rate_hz > kMaxRateHz) {
        fail_at(s.file, controller.require("rate_hz"), "controller.rate_hz",
                "must lie in [" + g9_text(kMinRateHz) + ", " + g9_text(kMaxRateHz) + "] Hz, got " + g9_text(s.rate_hz));
    }
    const double periods = std::round(s.duration_s * s.rate_hz);
    if (periods >= 1.0 && periods <= kMaxPeriods) {
        return;
    }
    const std::string message =
        "gives " + g9_text(periods) + " control periods at controller.rate_hz = " + g9_text(s.rate_hz) +
        " Hz; a run needs 1 to " + g9_text(kMaxPeriods) + " (duration in [" + g9_text(0.5 / s.rate_hz) + ", " +
        g9_text((kMaxPeriods + 0.5) / s.rate_hz) + ") s), got " + g9_text(s.duration_s) + " s";
    if (options.duration_override_s) {
        throw ScenarioFailure{ScenarioError{s.file, 0, "--duration", message}};
    }
    fail_at(s.file, top.require("duration"), "duration", message);
}

// Returns the key path that a controller-configuration error is about.
std::string key_for(const nsnt_check_t &check, const Scenario &s, bool model_given) {
    switch (check.status) {
    case NSNT_ERR_N_RANGE:
    case NSNT_ERR_LENGTH:
    case NSNT_ERR_A1_ZERO_OFFSET:
    case NSNT_ERR_A3_OFFSET_TOO_LONG: {
        std::string base = model_given ? "controller.model.trailers" : "vehicle.trailers";
        if (check.trailer_index >= 1 && check.trailer_index <= s.model.size()) {
            base += "[" + std::to_string(check.trailer_index - 1) + "]";
        }
        return base;
    }
    case NSNT_ERR_TRACTOR:
        return "vehicle.tractor";
    case NSNT_ERR_RATE:
        return "controller.rate_hz";
    case NSNT_ERR_GAIN:
    case NSNT_ERR_LAW:
        return "controller.outer_loop";
    case NSNT_ERR_REF_PARAM:
    case NSNT_ERR_REF_SPEED_ZERO:
        return "reference";
    case NSNT_ERR_WHEEL_PI:
        return "controller.wheel_loop";
    case NSNT_ERR_ESTIMATOR:
        return "controller.estimator";
    case NSNT_ERR_STOP_RAMP:
        return "controller.estimator.stop_ramp";
    default:
        return "controller";
    }
}

// Returns the S-P warning (eq. 19) when some true offset has the wrong sign for the direction, or "".
std::string sp_warning(const Scenario &s) {
    const bool backward = s.reference.direction == NSNT_DIR_BACKWARD;
    std::string bad;
    for (std::size_t i = 0; i < s.vehicle.size(); ++i) {
        const bool ok = backward ? s.vehicle[i].Lh_m > 0.0 : s.vehicle[i].Lh_m < 0.0;
        if (!ok) {
            bad += bad.empty() ? "" : ", ";
            bad += std::to_string(i + 1);
        }
    }
    if (bad.empty()) {
        return "";
    }
    return std::string("reference.direction: ") + (backward ? "backward" : "forward") +
           " motion breaks the S-P condition (19) for trailer(s) " + bad + " (it needs every Lh " +
           (backward ? "> 0" : "< 0") + "); tracking then relies on robustness (Sec. V)";
}

// Reads the realistic-mode sections into s.realistic (parsed and checked in every
// mode; only the realistic mode uses them). Needs the vehicle and the rate.
void read_realistic_sections(const std::string &file, const MapReader &top, const MapReader &controller, Scenario &s) {
    RealisticConfig &realistic = s.realistic;
    const YAML::Node &rate_anchor = controller.has("rate_hz") ? controller.require("rate_hz") : controller.anchor();
    if (top.has("drives")) {
        realistic.drives = detail::read_drives_section(top.child("drives"), s.rate_hz);
    } else {
        const double ratio = realistic.drives.wheel_loop_hz / s.rate_hz;
        if (ratio < 1.0 - 1e-9 || std::fabs(ratio - std::round(ratio)) > 1e-9 * ratio) {
            fail_at(file, rate_anchor, "controller.rate_hz",
                    "the default drives.wheel_loop_hz = " + g9_text(realistic.drives.wheel_loop_hz) +
                        " Hz is not a whole multiple of it: set drives.wheel_loop_hz");
        }
    }
    if (top.has("sensors")) {
        realistic.sensors =
            detail::read_sensors_section(top.child("sensors"), s.vehicle.size(), realistic.drives.wheel_loop_hz);
    } else {
        realistic.sensors = detail::default_sensors(s.vehicle.size());
    }
    // read_camera checks a given camera rate; this catches the default one (no
    // sensors.camera.rate_hz) against a fast loop made slower than it.
    if (realistic.sensors.camera.rate_hz > realistic.drives.wheel_loop_hz) {
        YAML::Node where = rate_anchor;
        if (top.has("drives")) {
            const MapReader drives = top.child("drives");
            where = drives.has("wheel_loop_hz") ? drives.require("wheel_loop_hz") : drives.anchor();
        }
        fail_at(file, where, "drives.wheel_loop_hz",
                g9_text(realistic.drives.wheel_loop_hz) +
                    " Hz is below the default sensors.camera.rate_hz = " + g9_text(realistic.sensors.camera.rate_hz) +
                    " Hz (frames are taken on its ticks): raise it or set sensors.camera.rate_hz");
    }
    const std::string late = detail::camera_history_problem(realistic.sensors.camera, s.rate_hz);
    if (!late.empty()) {
        const YAML::Node &where = top.has("sensors") ? top.key_node("sensors") : rate_anchor;
        fail_at(file, where, "sensors.camera.latency", late);
    }
    if (controller.has("wheel_loop")) {
        realistic.wheel_loop = detail::read_wheel_loop_section(controller.child("wheel_loop"));
    }
    if (controller.has("estimator")) {
        const MapReader est = controller.child("estimator");
        realistic.estimator = detail::read_estimator_section(est);
        if (est.has("trailers")) {
            ChainNodes nodes;
            Chain chain = read_chain(file, est.require("trailers"), est.key_node("trailers"),
                                     "controller.estimator.trailers", nodes);
            if (chain.size() != s.vehicle.size()) {
                fail_at(file, est.key_node("trailers"), "controller.estimator.trailers",
                        "has " + std::to_string(chain.size()) + " trailers, the vehicle has " +
                            std::to_string(s.vehicle.size()) + " (the predictor must describe the same chain)");
            }
            check_chain(file, chain, nodes);
            realistic.estimator.trailers = std::move(chain);
        }
    }
    if (top.has("can")) {
        realistic.can = detail::read_can_section(top.child("can"), s.duration_s);
    }
    if (top.has("faults")) {
        realistic.faults = detail::read_faults_section(top, s.duration_s, s.vehicle.size(), realistic.can.enabled);
    }
    // The firmware's own checks on what it will be given, so that a run never starts with a refused config.
    const nsnt_wheel_pi_cfg_t pi = wheel_pi_cfg(s);
    if (nsnt_wheel_pi_check(&pi).status != NSNT_OK) {
        fail_at(file, controller.anchor(), "controller.wheel_loop", "rejected by nsnt_wheel_pi_check");
    }
    const nsnt_estimator_cfg_t est_cfg = estimator_cfg(s);
    const nsnt_check_t est_check = nsnt_estimator_check(&est_cfg);
    if (est_check.status != NSNT_OK) {
        fail_at(file, controller.anchor(), "controller.estimator",
                std::string(nsnt_status_str(est_check.status)) + " (nsnt_estimator_check)");
    }
}

// Returns the scenario in root, or throws the first problem.
Scenario read_scenario(const YAML::Node &root, const std::string &file, const ParseOptions &options) {
    if (!root.IsDefined() || root.IsNull()) {
        throw ScenarioFailure{ScenarioError{file, 1, "",
                                            "the file is empty (expected a map with name, duration, "
                                            "vehicle, controller, reference)"}};
    }
    const MapReader top(file, root, "");
    if (top.has("plant")) {
        fail_at(file, top.key_node("plant"), "plant",
                "not a scenario key; the wheel drives (motor, gearbox, load, supply, current limit) are configured "
                "under drives");
    }
    top.restrict({"name", "duration", "vehicle", "controller", "reference", "initial", "metrics", "drives", "sensors",
                  "can", "faults"});

    Scenario s;
    s.file = file;
    s.name = top.string("name");
    if (s.name.empty()) {
        fail_at(file, top.require("name"), "name", "must not be empty");
    }
    s.duration_s = top.positive("duration");
    if (options.duration_override_s) {
        const double d = *options.duration_override_s;
        if (!(std::isfinite(d) && d > 0.0)) {
            throw ScenarioFailure{
                ScenarioError{file, 0, "--duration", "must be a finite number > 0, got " + g9_text(d)}};
        }
        s.duration_s = d;
    }

    const MapReader vehicle = top.child("vehicle");
    vehicle.restrict({"trailers", "tractor"});
    ChainNodes vehicle_nodes;
    s.vehicle =
        read_chain(file, vehicle.require("trailers"), vehicle.key_node("trailers"), "vehicle.trailers", vehicle_nodes);
    if (vehicle.has("tractor")) {
        s.tractor = read_tractor(vehicle.child("tractor"));
    }

    const MapReader controller = top.child("controller");
    controller.restrict({"rate_hz", "outer_loop", "model", "wheel_loop", "estimator"});
    s.rate_hz = controller.positive_or("rate_hz", s.rate_hz);
    check_period_count(s, top, controller, options);
    s.outer_loop = read_outer_loop(controller.child("outer_loop"));
    ChainNodes model_nodes;
    const bool model_given = controller.has("model");
    if (model_given) {
        const MapReader model = controller.child("model");
        model.restrict({"trailers"});
        s.model = read_chain(file, model.require("trailers"), model.key_node("trailers"), "controller.model.trailers",
                             model_nodes);
        if (s.model.size() != s.vehicle.size()) {
            fail_at(file, model.key_node("trailers"), "controller.model.trailers",
                    "has " + std::to_string(s.model.size()) + " trailers, the vehicle has " +
                        std::to_string(s.vehicle.size()) + " (the model must describe the same chain)");
        }
    } else {
        s.model = s.vehicle;
    }

    const MapReader ref = top.child("reference");
    s.reference = read_reference(ref);

    s.initial_beta_rad.assign(s.vehicle.size(), 0.0);
    if (top.has("initial")) {
        const MapReader initial = top.child("initial");
        initial.restrict({"beta", "pose_offset"});
        if (initial.has("beta")) {
            const YAML::Node &beta = initial.require("beta");
            if (!beta.IsSequence()) {
                fail_at(file, initial.key_node("beta"), "initial.beta",
                        "expected a list, got " + detail::describe(beta));
            }
            if (beta.size() != s.vehicle.size()) {
                fail_at(file, initial.key_node("beta"), "initial.beta",
                        "has " + std::to_string(beta.size()) + " entries, the vehicle has " +
                            std::to_string(s.vehicle.size()) + " trailers");
            }
            for (std::size_t i = 0; i < beta.size(); ++i) {
                s.initial_beta_rad[i] = detail::read_ranged(file, beta[i], "initial.beta[" + std::to_string(i) + "]",
                                                            initial.key_node("beta"), detail::kJointAngleRad);
            }
        }
        if (initial.has("pose_offset")) {
            const MapReader offset = initial.child("pose_offset");
            offset.restrict({"theta", "x", "y"});
            s.pose_offset.theta_rad = offset.ranged_or("theta", 0.0, detail::kAngleRad);
            s.pose_offset.x_m = offset.ranged_or("x", 0.0, detail::kPositionM);
            s.pose_offset.y_m = offset.ranged_or("y", 0.0, detail::kPositionM);
        }
    }

    // Samples are taken at k / rate, k = 0..K-1: the steady window must hold the last one.
    const double last_sample_s = static_cast<double>(period_count(s) - 1) / s.rate_hz;
    s.steady_from_s = std::fmin(0.5 * s.duration_s, last_sample_s);
    if (top.has("metrics")) {
        const MapReader metrics = top.child("metrics");
        metrics.restrict({"steady_from", "verdict"});
        if (metrics.has("steady_from")) {
            s.steady_from_s = metrics.number("steady_from");
            if (s.steady_from_s < 0.0 || s.steady_from_s > last_sample_s) {
                fail_at(file, metrics.require("steady_from"), "metrics.steady_from",
                        "must lie in [0, " + g9_text(last_sample_s) +
                            "] s (the last sample is at (K - 1) / rate_hz; a later start leaves the steady "
                            "window empty), got " +
                            g9_text(s.steady_from_s));
            }
        }
        if (metrics.has("verdict")) {
            const MapReader verdict = metrics.child("verdict");
            verdict.restrict({"bounded_position", "converged_position"});
            VerdictThresholds &th = s.verdict;
            th.converged_position_m =
                verdict.ranged_or("converged_position", th.converged_position_m, detail::kVerdictPositionM);
            th.bounded_position_m =
                verdict.ranged_or("bounded_position", th.bounded_position_m, detail::kVerdictPositionM);
            if (!(th.converged_position_m < th.bounded_position_m)) {
                const char *key = verdict.has("converged_position") ? "converged_position" : "bounded_position";
                fail_at(file, verdict.where(key), verdict.path_of(key),
                        "converged_position must be below bounded_position (a converged run is bounded), got " +
                            g9_text(th.converged_position_m) + " m and " + g9_text(th.bounded_position_m) + " m");
            }
        }
    }

    // Assumptions A1 and A3 are errors, A2 a warning (Sec. II); the true vehicle first.
    if (check_chain(file, s.vehicle, vehicle_nodes) & NSNT_WARN_A2_MIXED_SIGNS) {
        s.warnings.push_back("vehicle.trailers: hitching offsets of both signs (assumption A2 broken; the S-P "
                             "condition (19) cannot hold for every trailer)");
    }
    if (model_given && (check_chain(file, s.model, model_nodes) & NSNT_WARN_A2_MIXED_SIGNS)) {
        s.warnings.push_back("controller.model.trailers: hitching offsets of both signs (assumption A2 broken "
                             "in the controller's model)");
    }
    const std::string sp = sp_warning(s);
    if (!sp.empty()) {
        s.warnings.push_back(sp);
    }

    const nsnt_ref_cfg_t ref_cfg = to_nsnt_ref(s.reference);
    const nsnt_check_t ref_check = nsnt_ref_check(&ref_cfg);
    if (ref_check.status != NSNT_OK) {
        fail_at(file, ref.anchor(), "reference", nsnt_status_str(ref_check.status));
    }
    check_c2(s, ref);

    const nsnt_controller_cfg_t cfg = controller_cfg(s);
    const nsnt_check_t cfg_check = nsnt_controller_cfg_check(&cfg);
    if (cfg_check.status != NSNT_OK) {
        fail_at(file, controller.anchor(), key_for(cfg_check, s, model_given),
                std::string(nsnt_status_str(cfg_check.status)) + " (nsnt_controller_cfg_check)");
    }
    read_realistic_sections(file, top, controller, s);
    if (options.seed_override) {
        s.realistic.sensors.seed = *options.seed_override;
    }
    return s;
}

// Returns true when line l (no newline) is the document marker m ("---"
// or "...") at column 0: the marker alone or followed by a blank.
bool is_marker(std::string_view l, std::string_view m) {
    return l.substr(0, 3) == m && (l.size() == 3 || l[3] == ' ' || l[3] == '\t' || l[3] == '\r');
}

// Returns the 1-based line where a second YAML document starts, else 0: a
// "---" after the first document began (its own "---" or its first
// content), or anything but comments after a "...". YAML forbids both
// markers at column 0 inside a scalar, so a line scan finds them exactly.
// This, and not yaml-cpp 0.7's LoadAll, which never returns on some text
// (tests/fuzz/crashes/scenario/), tells a second document; YAML::Load reads the first.
int second_document_line(const std::string &text) {
    bool started = false, ended = false;
    int line = 1;
    for (std::size_t at = 0; at < text.size(); ++line) {
        const std::size_t end = std::min(text.find('\n', at), text.size());
        const std::string_view l(text.data() + at, end - at);
        const std::size_t first = l.find_first_not_of(" \t\r");
        const bool blank = first == std::string_view::npos || l[first] == '#';
        if (is_marker(l, "---")) {
            if (started || ended) {
                return line;
            }
            started = true;
        } else if (is_marker(l, "...")) {
            ended = started;
        } else if (!blank && !(l[0] == '%' && !started)) {
            if (ended) {
                return line;
            }
            started = true;
        }
        at = end + 1;
    }
    return 0;
}

} // namespace

namespace {

// Returns true and sets document to the one YAML document in yaml_text; else sets error.
bool load_document(const std::string &yaml_text, const std::string &file, YAML::Node &document, ScenarioError &error) {
    // YAML::Load would silently drop every document after the first.
    if (const int second = second_document_line(yaml_text); second > 0) {
        error = ScenarioError{file, second, "", "a second YAML document: a scenario file holds exactly one"};
        return false;
    }
    try {
        document = YAML::Load(yaml_text);
    } catch (const YAML::ParserException &e) {
        error = ScenarioError{file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "YAML syntax error: " + e.msg};
        return false;
    }
    return true;
}

// Returns the scenario in document, or the first problem (the scenario parser's, or one it let escape).
ParseResult read_document(const YAML::Node &document, const std::string &file, const ParseOptions &options) {
    ParseResult result;
    try {
        result.scenario = read_scenario(document, file, options);
    } catch (const ScenarioFailure &f) {
        result.scenario.reset();
        result.error = f.error;
    } catch (const YAML::Exception &e) {
        // Should not happen (every access is checked), but never let one escape unformatted.
        result.scenario.reset();
        result.error = ScenarioError{file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", e.msg};
    } catch (const std::exception &e) {
        result.scenario.reset();
        result.error = ScenarioError{file, 0, "", e.what()};
    }
    return result;
}

} // namespace

ParseResult parse_scenario(const std::string &yaml_text, const std::string &file, const ParseOptions &options) {
    ParseResult result;
    YAML::Node document;
    if (!load_document(yaml_text, file, document, result.error)) {
        return result;
    }
    return read_document(document, file, options);
}

ParseResult detail::parse_scenario_with(const std::string &yaml_text, const std::string &file,
                                        const ParseOptions &options, const std::vector<Setting> &settings,
                                        ResolvedTree &tree) {
    ParseResult result;
    if (!load_document(yaml_text, file, tree.root, result.error) || !apply_settings(settings, tree, result.error)) {
        return result;
    }
    result = read_document(tree.root, file, options);
    if (!result.ok()) {
        result.error = attribute_error(result.error, tree);
        return result;
    }
    // The resolved tree holds what the run uses, so that a run can be
    // repeated from it alone: the command line's duration and seed too.
    if (options.duration_override_s) {
        tree.root["duration"] = *options.duration_override_s;
    }
    if (options.seed_override) {
        tree.root["sensors"]["seed"] = *options.seed_override;
    }
    return result;
}

} // namespace nsnt::sim
