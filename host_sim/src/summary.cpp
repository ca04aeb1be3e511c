// summary.json and the text summary; see nsnt/sim/io/summary.hpp.
#include "nsnt/sim/io/summary.hpp"

extern "C" {
#include "nsnt/can/codec.h"
#include "nsnt/can/messages.h"
#include "nsnt/outer_loop.h"
}

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#ifndef NSNT_SIM_VERSION
#define NSNT_SIM_VERSION "0.0.0"
#endif

namespace nsnt::sim {

namespace {

// Keys stay in the order they are written (docs/scenarios.md lists them so).
using Json = nlohmann::ordered_json;

// Returns a chain as [{"L": .., "Lh": ..}, ...].
Json chain_json(const Chain &chain) {
    Json list = Json::array();
    for (const Trailer &t : chain) {
        list.push_back({{"L", t.L_m}, {"Lh", t.Lh_m}});
    }
    return list;
}

// Returns printf-style text.
template <typename... Args>
std::string format(const char *fmt, Args... args) {
    char text[512];
    std::snprintf(text, sizeof text, fmt, args...);
    return text;
}

// Returns the hexadecimal text of a CAN identifier ("0x020").
std::string can_id_text(std::uint32_t id) {
    return format("0x%03X", static_cast<unsigned>(id));
}

// Returns the DBC name of identifier id, or its hexadecimal text.
std::string can_message_name(std::uint32_t id) {
    const int16_t mi = nsnt_can_message_index(id);
    return mi >= 0 ? nsnt_can_messages[mi].name : can_id_text(id);
}

// Adds the CAN link's section (can.enabled only).
void add_can(Json &j, const Scenario &s, const CanRunStats &c) {
    if (!c.enabled) {
        j["can"] = {{"enabled", false}};
        return;
    }
    Json messages = Json::object();
    for (const auto &[id, m] : c.bus.by_id) {
        messages[can_message_name(id)] = {
            {"id", can_id_text(id)},
            {"sent", m.sent},
            {"transmitted", m.transmitted},
            {"delivered", m.delivered},
            {"lost", m.lost},
            {"corrupted", m.corrupted},
            {"replayed", m.replayed},
            {"outage_dropped", m.outage_dropped},
            {"max_wait_s", m.max_wait_s},
            {"max_frame_s", m.max_frame_s},
        };
    }
    Json dsp_refused = Json::object();
    for (const auto &[reason, n] : c.dsp_refused) {
        dsp_refused[reason] = n;
    }
    // Keys for the codec's errors, in the order of nsnt_can_error_t.
    static const char *const kErrorKeys[] = {
        "ok",  "null",  "extended_id",    "unknown_id",    "dlc",     "byte",     "crc",
        "mux", "range", "counter_repeat", "counter_stale", "message", "nonfinite"};
    static_assert(sizeof kErrorKeys / sizeof kErrorKeys[0] == NSNT_CAN_ERROR_COUNT, "a key per codec error");
    Json pc_refused = Json::object();
    for (int e = 1; e < NSNT_CAN_ERROR_COUNT; ++e) {
        pc_refused[kErrorKeys[e]] = c.pc.refused[e];
    }
    const CanBusConfig &b = s.realistic.can.bus;
    j["can"] = {
        {"enabled", true},
        {"bitrate_bps", b.bitrate_bps},
        {"loss_rate", b.loss_rate},
        {"corruption_rate", b.corruption_rate},
        {"replay_rate", b.replay_rate},
        {"bus_load", c.bus.load()},
        {"messages", messages},
        {"dsp",
         {{"received", c.dsp_received},
          {"decoded", c.dsp_decoded},
          {"sent", c.dsp_sent},
          {"tx_dropped", c.dsp_tx_dropped},
          {"refused", dsp_refused}}},
        {"pc",
         {{"camera_sent", c.pc.camera_sent},
          {"camera_unsendable", c.pc.camera_unsendable},
          {"heartbeats_sent", c.pc.heartbeats_sent},
          {"commands_sent", c.pc.commands_sent},
          {"received", c.pc.received},
          {"decoded", c.pc.decoded},
          {"refused", pc_refused},
          {"dsp_heartbeats", c.pc.dsp_heartbeats},
          {"last_dsp_state", c.pc.last_dsp_state},
          {"telemetry_rejects",
           {{"crc", c.pc.dsp_rejected_crc},
            {"counter", c.pc.dsp_rejected_counter},
            {"range", c.pc.dsp_rejected_range},
            {"format", c.pc.dsp_rejected_format}}}}},
    };
}

// Returns the DSP's refusals of a run, summed over reasons.
long dsp_refusals(const CanRunStats &c) {
    long n = 0;
    for (const auto &r : c.dsp_refused) {
        n += r.second;
    }
    return n;
}

// Adds the realistic mode's sections: estimation, camera, drives, stop, pacing, can.
void add_realistic(Json &j, const Scenario &s, const RealisticStats &st) {
    j["estimation"] = {
        {"first_fix_t_s", st.first_fix_t_s},
        {"periods", st.estimate_periods},
        {"position_rms_m", st.estimate_position_rms_m},
        {"position_max_m", st.estimate_position_max_m},
        {"heading_rms_rad", st.estimate_heading_rms_rad},
        {"heading_max_rad", st.estimate_heading_max_rad},
        {"latency_compensation", s.realistic.estimator.latency_compensation},
    };
    const CameraStats &c = st.camera;
    j["camera"] = {
        {"captured", c.captured},
        {"delivered", c.delivered},
        {"dropped_window", c.dropped_window},
        {"dropped_random", c.dropped_random},
        {"dropped_overflow", c.dropped_overflow},
        {"outliers_generated", c.outliers},
        {"accepted", st.camera_accepted},
        {"rejected", st.camera_rejected},
        {"reacquired", st.camera_reacquired},
    };
    j["drives"] = {
        {"max_current_A", st.max_current_A},
        {"current_limit_A", s.realistic.drives.current_limit_A},
        {"pi_saturation_fraction", st.saturation_fraction},
        {"supply_voltage_V", s.realistic.drives.supply_voltage_V},
    };
    j["stop"] = {
        {"camera_silent", st.camera_silent},
        {"camera_silent_t_s", st.camera_silent_t_s},
        {"stopped_t_s", st.stopped_t_s},
        {"final_tractor_speed_mps", st.final_tractor_speed_mps},
        {"final_tractor_omega_radps", st.final_tractor_omega_radps},
    };
    j["pacing"] = {{"late_periods", st.pacer_late_periods}, {"overruns", st.pacer_overruns}};
    add_can(j, s, st.can);
}

// Adds the initial state, the reference and the sensor settings the run started from.
void add_inputs(Json &j, const Scenario &s) {
    j["initial"] = {{"beta_rad", s.initial_beta_rad},
                    {"pose_offset",
                     {{"theta_rad", s.pose_offset.theta_rad}, {"x_m", s.pose_offset.x_m}, {"y_m", s.pose_offset.y_m}}}};
    const Reference &ref = s.reference;
    Json &reference = j["reference"] = {
        {"kind", ref.kind == NSNT_REF_LINE ? "line" : "lissajous"},
        {"direction", ref.direction == NSNT_DIR_BACKWARD ? "backward" : "forward"},
    };
    if (ref.kind == NSNT_REF_LINE) {
        reference["line"] = {{"x0_m", ref.line.x0_m},
                             {"y0_m", ref.line.y0_m},
                             {"heading_rad", ref.line.heading_rad},
                             {"speed_mps", ref.line.speed_mps}};
    } else {
        const LissajousRef &l = ref.lissajous;
        reference["lissajous"] = {{"ax_m", l.ax_m},         {"ay_m", l.ay_m},     {"wx_radps", l.wx_radps},
                                  {"wy_radps", l.wy_radps}, {"px_rad", l.px_rad}, {"py_rad", l.py_rad},
                                  {"cx_m", l.cx_m},         {"cy_m", l.cy_m}};
    }
    const SensorConfig &sensors = s.realistic.sensors;
    const CameraConfig &cam = sensors.camera;
    Json dropouts = Json::array();
    for (const CameraDropout &d : cam.dropouts) {
        dropouts.push_back({{"start_s", d.start_s}, {"duration_s", d.duration_s}});
    }
    j["sensors"] = {
        {"seed", sensors.seed},
        {"wheel_counts_per_rev", sensors.wheel_counts_per_rev},
        {"joint_bits", sensors.joint_bits},
        {"joint_offsets_rad", sensors.joint_offsets_rad},
        {"camera",
         {{"rate_hz", cam.rate_hz},
          {"latency_s", cam.latency_s},
          {"jitter_s", cam.jitter_s},
          {"jitter_distribution", cam.jitter_distribution == JitterDistribution::gaussian ? "gaussian" : "uniform"},
          {"sigma_position_m", cam.sigma_position_m},
          {"sigma_heading_rad", cam.sigma_heading_rad},
          {"dropout_probability", cam.dropout_probability},
          {"dropouts", dropouts},
          {"outlier_probability", cam.outlier_probability},
          {"outlier_magnitude_m", cam.outlier_magnitude_m},
          {"outlier_heading_rad", cam.outlier_heading_rad}}},
    };
}

// Returns a time of a fault report for JSON: null when it did not happen (-1).
Json time_or_null(double t_s) {
    return t_s < 0.0 ? Json(nullptr) : Json(t_s);
}

// Returns the hexadecimal text of fault bits ("0x0010").
std::string bits_text(std::uint16_t bits) {
    return format("0x%04X", static_cast<unsigned>(bits));
}

// Adds what became of each entry of faults: (only when the scenario has some).
void add_fault_reports(Json &j, const std::vector<FaultReport> &reports) {
    Json list = Json::array();
    for (const FaultReport &r : reports) {
        const FaultInjection &f = r.fault;
        Json e = {{"kind", fault_kind_name(f.kind)}, {"at_s", f.at_s}};
        e["duration_s"] = std::isfinite(f.duration_s) ? Json(f.duration_s) : Json(nullptr);
        if (f.kind == FaultKind::wheel_encoder) {
            e["wheel"] = wheel_side_name(f.wheel);
        }
        if (f.kind == FaultKind::joint_encoder) {
            e["joint"] = f.joint + 1;
        }
        if (f.kind == FaultKind::wheel_encoder || f.kind == FaultKind::joint_encoder) {
            e["mode"] = encoder_fault_name(f.mode);
        }
        if (f.kind == FaultKind::clock_step) {
            e["step_us"] = f.clock_step_us;
        }
        if (f.kind == FaultKind::can_corruption) {
            e["rate"] = f.rate;
        }
        if (f.kind == FaultKind::camera_silent) {
            e["frames_withheld"] = r.camera_frames_withheld;
        }
        e["injected_t_s"] = time_or_null(r.injected_t_s);
        e["detected_t_s"] = time_or_null(r.detected_t_s);
        e["detected_status"] =
            r.detected_t_s < 0.0 ? Json(nullptr) : Json(nsnt_status_str(static_cast<nsnt_status_t>(r.detected_status)));
        e["at_rest_t_s"] = time_or_null(r.at_rest_t_s);
        e["core_faults"] = bits_text(r.core_bits);
        e["target_faults"] = bits_text(r.target_bits);
        list.push_back(e);
    }
    j["injected_faults"] = list;
}

// Returns the text summary's line of one fault report.
std::string fault_line(const FaultReport &r) {
    const std::string detected = r.detected_t_s < 0.0
                                     ? std::string("not detected")
                                     : format("detected at t = %.6g s (%s)", r.detected_t_s,
                                              nsnt_status_str(static_cast<nsnt_status_t>(r.detected_status)));
    const std::string rest =
        r.at_rest_t_s < 0.0 ? std::string("never at rest") : format("at rest from t = %.6g s", r.at_rest_t_s);
    return format("fault      %s at t = %.6g s: %s, %s; bits core %s, target %s\n", fault_kind_name(r.fault.kind),
                  r.injected_t_s < 0.0 ? r.fault.at_s : r.injected_t_s, detected.c_str(), rest.c_str(),
                  bits_text(r.core_bits).c_str(), bits_text(r.target_bits).c_str());
}

} // namespace

const char *sim_version() {
    return NSNT_SIM_VERSION;
}

std::string summary_json(const Scenario &s, const RunResult &r, const Provenance *provenance) {
    const Metrics &m = r.metrics;
    Json j;
    j["nsnt_sim_version"] = sim_version();
    j["scenario"] = {{"name", s.name}, {"file", s.file}};
    if (provenance != nullptr) {
        j["scenario"]["resolved"] = provenance->resolved_file;
        j["scenario"]["sha256"] = provenance->sha256;
    }
    j["mode"] = mode_name(r.mode);
    if (r.mode == Mode::realistic) {
        j["seed"] = r.realistic.seed;
    }
    j["core"] = core_name(r.core);
    j["duration_s"] = s.duration_s;
    j["rate_hz"] = s.rate_hz;
    j["plant_step_s"] = r.plant_step_s;
    j["n_trailers"] = s.vehicle.size();
    Json &law = j["outer_loop"] = {{"law", nsnt_law_name(s.outer_loop.law)}};
    if (s.outer_loop.law == NSNT_LAW_SAMSON) {
        law["k0"] = s.outer_loop.samson.k0_pm2;
        law["xi"] = s.outer_loop.samson.xi;
    } else {
        law["kx"] = s.outer_loop.kanayama.kx_ps;
        law["ky"] = s.outer_loop.kanayama.ky_pm2;
        law["ktheta"] = s.outer_loop.kanayama.ktheta_pm;
    }
    j["vehicle"] = {
        {"trailers", chain_json(s.vehicle)},
        {"tractor",
         {{"wheel_radius", s.tractor.wheel_radius_m},
          {"track_width", s.tractor.track_width_m},
          {"max_wheel_speed", s.tractor.max_wheel_speed_radps}}},
    };
    j["model"] = {{"trailers", chain_json(s.model)}};
    add_inputs(j, s);
    j["warnings"] = s.warnings;
    j["completed"] = r.completed;
    j["periods"] = r.periods;
    j["errors"] = {
        {"steady_from_s", m.steady_from_s},
        {"position_rms_m", m.position_rms_m},
        {"position_max_m", m.position_max_m},
        {"position_final_m", m.position_final_m},
        {"heading_rms_rad", m.heading_rms_rad},
        {"heading_max_rad", m.heading_max_rad},
        {"heading_final_rad", m.heading_final_rad},
        {"position_rms_steady_m", m.position_rms_steady_m},
        {"position_max_steady_m", m.position_max_steady_m},
        {"heading_max_steady_rad", m.heading_max_steady_rad},
    };
    j["max_abs_beta_rad"] = m.max_abs_beta_rad;
    j["jackknife"] = {{"events", m.jackknife_events},
                      {"periods", m.jackknife_periods},
                      {"steady_periods", m.jackknife_steady_periods}};
    j["scaling"] = {{"active_fraction", m.scaling_active_fraction}, {"max_scale", m.max_scale}};
    j["amplification"] = {{"max", m.amplification_max}, {"final", m.amplification_final}};
    j["max_abs_command"] = {{"omega_0_radps", m.max_abs_omega_0_radps}, {"v_0_mps", m.max_abs_v_0_mps}};
    j["faults"] = {{"periods", m.fault_periods}, {"bits", m.fault_bits}};
    if (r.mode == Mode::realistic) {
        add_realistic(j, s, r.realistic);
        if (!r.realistic.faults.empty()) {
            add_fault_reports(j, r.realistic.faults);
        }
    }
    if (r.pil.enabled) {
        const PilStats &p = r.pil;
        Json &pil = j["pil"] = {{"target", p.target},
                                {"machine", p.machine},
                                {"image", p.image},
                                {"periods", p.periods},
                                {"round_trip_mean_s", p.round_trip_mean_s},
                                {"round_trip_max_s", p.round_trip_max_s}};
        // Instructions per period between the image's markers (QEMU's plugin):
        // null when they were not counted (no plugin, or the run was cut off).
        pil["instructions"] = p.instructions_counted ? Json{{"periods", p.counted_periods},
                                                            {"mean", p.instructions_mean},
                                                            {"max", p.instructions_max},
                                                            {"min", p.instructions_min}}
                                                     : Json(nullptr);
        pil["error"] = p.error.empty() ? Json(nullptr) : Json(p.error);
    }
    j["wall_time_s"] = r.wall_time_s;
    j["real_time_factor"] = r.real_time_factor;
    j["verdict"] = verdict_name(m.verdict);
    j["verdict_reason"] = m.verdict_reason;
    j["verdict_thresholds"] = {{"converged_position_m", m.thresholds.converged_position_m},
                               {"bounded_position_m", m.thresholds.bounded_position_m}};
    const VerdictTests &v = m.tests;
    // The times are null when no such period occurred.
    const auto time_or_null = [](double t_s) {
        return t_s < 0.0 ? Json(nullptr) : Json(t_s);
    };
    j["verdict_tests"] = {{"no_fault", v.no_fault},
                          {"no_jackknife_steady", v.no_jackknife_steady},
                          {"bounded", v.bounded},
                          {"converged", v.converged},
                          {"split_s", v.split_s},
                          {"position_max_early_m", v.position_max_early_m},
                          {"position_max_late_m", v.position_max_late_m},
                          {"position_growth_m", v.position_growth_m},
                          {"first_fault_t_s", time_or_null(v.first_fault_t_s)},
                          {"first_jackknife_steady_t_s", time_or_null(v.first_jackknife_steady_t_s)}};
    // Non-finite numbers become null (JSON has none). A string that is not
    // UTF-8 (the scenario path comes from the command line and may be any
    // bytes; the scenario's own strings were checked when it was read) has each
    // bad sequence replaced by U+FFFD, so that the file is always valid JSON.
    return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

bool write_summary_json(const std::string &path, const Scenario &scenario, const RunResult &result, std::string &error,
                        const Provenance *provenance) {
    const std::string text = summary_json(scenario, result, provenance);
    std::FILE *f = std::fopen(path.c_str(), "wb");
    if (f == nullptr) {
        error = "cannot create " + path + ": " + std::strerror(errno);
        return false;
    }
    const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    const bool closed = std::fclose(f) == 0;
    if (!written || !closed) {
        error = "cannot write " + path + ": " + std::strerror(errno);
        return false;
    }
    return true;
}

std::string summary_text(const Scenario &s, const RunResult &r, const std::string &out_dir, bool with_trace) {
    const Metrics &m = r.metrics;
    std::string t;
    t += format("scenario   %s (%s)\n", s.name.c_str(), s.file.c_str());
    t += format("mode       %s, %zu trailers, %.6g Hz control, RK4 step %.3g ms, %.6g s simulated\n", mode_name(r.mode),
                s.vehicle.size(), s.rate_hz, r.plant_step_s * 1e3, static_cast<double>(r.periods) / s.rate_hz);
    if (r.mode == Mode::realistic) {
        const RealisticStats &st = r.realistic;
        t += format("sensors    seed %llu; camera %ld frames delivered, %ld dropped (%ld scheduled), %ld outliers; "
                    "firmware accepted %lu, rejected %lu\n",
                    static_cast<unsigned long long>(st.seed), st.camera.delivered,
                    st.camera.dropped_window + st.camera.dropped_random + st.camera.dropped_overflow,
                    st.camera.dropped_window, st.camera.outliers, static_cast<unsigned long>(st.camera_accepted),
                    static_cast<unsigned long>(st.camera_rejected));
        if (st.camera_reacquired > 0u) {
            t += format("           the estimate restarted %lu time(s) from agreeing gated-out samples "
                        "(controller.estimator.reacquire_fixes)\n",
                        static_cast<unsigned long>(st.camera_reacquired));
        }
        t += format("estimate   from the first fix at t = %.3g s: position rms %.3f mm, max %.3f mm; heading rms "
                    "%.2f mrad, max %.2f mrad\n",
                    st.first_fix_t_s, st.estimate_position_rms_m * 1e3, st.estimate_position_max_m * 1e3,
                    st.estimate_heading_rms_rad * 1e3, st.estimate_heading_max_rad * 1e3);
        t += format("drives     max current %.2f A (limit %.3g A), PI at the supply %.2f %% of ticks\n",
                    st.max_current_A, s.realistic.drives.current_limit_A, st.saturation_fraction * 100.0);
        if (st.can.enabled) {
            const CanRunStats &c = st.can;
            long lost = 0, corrupted = 0, replayed = 0, frames = 0;
            for (const auto &[id, m] : c.bus.by_id) {
                frames += m.transmitted;
                lost += m.lost;
                corrupted += m.corrupted;
                replayed += m.replayed;
            }
            t += format("can        %.4g kbit/s, load %.1f %%, %ld frames (%ld lost, %ld corrupted, %ld replayed); "
                        "DSP refused %ld, PC refused %ld\n",
                        s.realistic.can.bus.bitrate_bps * 1e-3, c.bus.load() * 100.0, frames, lost, corrupted, replayed,
                        dsp_refusals(c), c.pc.received - c.pc.decoded);
        }
        for (const FaultReport &fr : st.faults) {
            t += fault_line(fr);
        }
        if (st.camera_silent) {
            t += format(
                "stop       camera silent at t = %.6g s; %s; final tractor speed %.2g m/s\n", st.camera_silent_t_s,
                st.stopped_t_s >= 0.0 ? format("standing from t = %.6g s", st.stopped_t_s).c_str() : "not yet at rest",
                st.final_tractor_speed_mps);
        }
    }
    for (const std::string &w : s.warnings) {
        t += "warning    " + w + "\n";
    }
    if (!r.completed) {
        t += "stopped    " + r.stop_reason + "\n";
    }
    t += format("position   rms %.3f mm, max %.3f mm, final %.4f mm\n", m.position_rms_m * 1e3, m.position_max_m * 1e3,
                m.position_final_m * 1e3);
    t += format("heading    rms %.3f mrad, max %.3f mrad, final %.4f mrad\n", m.heading_rms_rad * 1e3,
                m.heading_max_rad * 1e3, m.heading_final_rad * 1e3);
    t += format("steady     from t = %.6g s: position rms %.4f mm, max %.4f mm; heading max %.3f mrad\n",
                m.steady_from_s, m.position_rms_steady_m * 1e3, m.position_max_steady_m * 1e3,
                m.heading_max_steady_rad * 1e3);
    t += "max |beta| ";
    for (std::size_t i = 0; i < m.max_abs_beta_rad.size(); ++i) {
        t += format("%s%.3f", i == 0 ? "" : ", ", m.max_abs_beta_rad[i]);
    }
    t += " rad\n";
    t += format("jackknife  %ld events, %ld periods (%ld in the steady window)\n", m.jackknife_events,
                m.jackknife_periods, m.jackknife_steady_periods);
    t += format("scaling    active %.1f %% of periods, max s = %.3g; max |omega_0| = %.3g rad/s, |v_0| = %.3g m/s\n",
                m.scaling_active_fraction * 100.0, m.max_scale, m.max_abs_omega_0_radps, m.max_abs_v_0_mps);
    t += format("amplify    ||J^-1 product|| max %.4g, final %.4g\n", m.amplification_max, m.amplification_final);
    t += format("faults     %ld periods, bits 0x%04x\n", m.fault_periods, static_cast<unsigned>(m.fault_bits));
    if (r.pil.enabled) {
        t += format("pil        %s on %s, %ld periods, round trip %.3g ms mean", r.pil.target.c_str(),
                    r.pil.machine.c_str(), r.pil.periods, r.pil.round_trip_mean_s * 1e3);
        t += r.pil.instructions_counted
                 ? format(", %.1f instructions per period mean, %llu max\n", r.pil.instructions_mean,
                          static_cast<unsigned long long>(r.pil.instructions_max))
                 : std::string(", instructions not counted\n");
    }
    t += format("wall time  %.3f s (x%.1f real time)\n", r.wall_time_s, r.real_time_factor);
    t += format("verdict    %s: %s\n", verdict_name(m.verdict), m.verdict_reason.c_str());
    if (!out_dir.empty()) {
        t += "files      " + (with_trace ? out_dir + "/trace.csv, " : std::string()) + out_dir + "/summary.json\n";
    }
    return t;
}

} // namespace nsnt::sim
