// nsnt/sim/run/record.hpp - the per-period record, declared once: every signal a
// PeriodSample carries to trace.csv and to LCM is one line of
// NSNT_PERIOD_RECORD below. From it come the trace header and row
// (trace_writer.cpp), the LCM fill (lcm_publisher.cpp), the column list
// (kRecordFields: nsnt-trace-columns, tools/nsnt_plot_lib/trace_columns.json,
// docs/trace_columns.md) and the size of the row buffer. docs/architecture.md,
// "The per-period record", says why it is an X-macro.
//
// One line: X(column, kind, mode, unit, meaning, value, lcm_type, lcm_field)
//   column     trace.csv column name (per-trailer: the stem, "_1".."_N" appended)
//   kind       real             one %.9g number
//              integer          one integer (bools as 0/1)
//              real_per_trailer one %.9g number per trailer i = 0..N-1
//   mode       both       a column in ideal and realistic mode
//              realistic  a column in realistic mode only, after every `both` column
//              lcm_only   streamed on LCM, not a trace column
//   unit       SI unit as text ("1": dimensionless)
//   meaning    one line for the docs
//   value      expression of `s` (const PeriodSample &) and, per trailer, of `i`
//   lcm_type   the nsnt LCM type it is published in (lcmtypes/nsnt/*.lcm), or none
//   lcm_field  the field of that type (an array for per-trailer lines), or none
// Trace columns come in table order, `both` lines first; a new signal is one
// line here (plus its .lcm field when it is streamed).
#pragma once

#include "nsnt/sim/run/sample.hpp"

#include <cstddef>

// clang-format off
#define NSNT_PERIOD_RECORD(X) \
    X(t,           real, both, "s",     "t_k = k / rate", \
      s.t_s, state_t, t_s) \
    X(theta_r,     real, both, "rad",   "heading of q_Nr(t_k), the reference the firmware used", \
      s.ref.theta_rad, reference_t, theta_Nr_rad) \
    X(x_r,         real, both, "m",     "x of q_Nr(t_k)", \
      s.ref.x_m, reference_t, x_Nr_m) \
    X(y_r,         real, both, "m",     "y of q_Nr(t_k)", \
      s.ref.y_m, reference_t, y_Nr_m) \
    X(theta_N,     real, both, "rad",   "heading of the TRUE guidance pose q_N(t_k)", \
      s.q_N.theta_rad, state_t, theta_N_rad) \
    X(x_N,         real, both, "m",     "x of the TRUE q_N(t_k)", \
      s.q_N.x_m, state_t, x_N_m) \
    X(y_N,         real, both, "m",     "y of the TRUE q_N(t_k)", \
      s.q_N.y_m, state_t, y_N_m) \
    X(beta,        real_per_trailer, both, "rad", "TRUE joint angle beta_i at t_k", \
      s.beta_rad[i], state_t, beta_rad) \
    X(omega_0,     real, both, "rad/s", "tractor command applied over [t_k, t_k+1), after scaling (from the wheel setpoints)", \
      s.omega_0_radps, command_t, omega_0_radps) \
    X(v_0,         real, both, "m/s",   "tractor speed command applied over [t_k, t_k+1), after scaling", \
      s.v_0_mps, command_t, v_0_mps) \
    X(omega_Nr,    real, both, "rad/s", "u_Nr(t_k), angular", \
      s.omega_Nr_radps, reference_t, omega_Nr_radps) \
    X(v_Nr,        real, both, "m/s",   "u_Nr(t_k), linear", \
      s.v_Nr_mps, reference_t, v_Nr_mps) \
    X(e_theta,     real, both, "rad",   "theta_r - theta_N, not wrapped", \
      s.e_theta_rad, run_status_t, e_theta_rad) \
    X(e_x,         real, both, "m",     "x_r - x_N", \
      s.e_x_m, run_status_t, e_x_m) \
    X(e_y,         real, both, "m",     "y_r - y_N", \
      s.e_y_m, run_status_t, e_y_m) \
    X(e_pos,       real, both, "m",     "hypot(e_x, e_y)", \
      s.e_pos_m, run_status_t, e_pos_m) \
    X(omega_0_raw, real, both, "rad/s", "cascade output (eq. 20) before scaling, angular", \
      s.omega_0_raw_radps, command_t, omega_0_raw_radps) \
    X(v_0_raw,     real, both, "m/s",   "cascade output (eq. 20) before scaling, linear", \
      s.v_0_raw_mps, command_t, v_0_raw_mps) \
    X(scale,       real, both, "1",     "velocity scaling factor s >= 1", \
      s.scale, command_t, scale) \
    X(wheel_right, real, both, "rad/s", "right wheel setpoint", \
      s.wheel_right_radps, command_t, wheel_right_radps) \
    X(wheel_left,  real, both, "rad/s", "left wheel setpoint", \
      s.wheel_left_radps, command_t, wheel_left_radps) \
    X(jackknife,   integer, both, "1",  "articulations of the true plant with v_{i-1} v_i < 0 at t_k (footnote 1); realistic mode: under the true wheel speeds", \
      s.jackknife, run_status_t, jackknife) \
    X(fault,       integer, both, "1",  "NSNT_FAULT_* telemetry bits of the period", \
      s.faults, run_status_t, faults) \
    X(amplification, real, lcm_only, "1", "||J^_1^-1 ... J^_N^-1||_2 of the model at the true beta", \
      s.amplification, run_status_t, amplification) \
    X(theta_N_est, real, realistic, "rad", "heading of the firmware's estimate of q_N the controller used at t_k (the origin before the first fix)", \
      s.q_N_est.theta_rad, estimate_t, theta_N_rad) \
    X(x_N_est,     real, realistic, "m", "x of that estimate", \
      s.q_N_est.x_m, estimate_t, x_N_m) \
    X(y_N_est,     real, realistic, "m", "y of that estimate", \
      s.q_N_est.y_m, estimate_t, y_N_m) \
    X(beta_meas,   real_per_trailer, realistic, "rad", "joint angle beta_i as the encoders reported it at t_k", \
      s.beta_meas_rad[i], estimate_t, beta_meas_rad) \
    X(wheel_meas_right, real, realistic, "rad/s", "right wheel speed the predictor got: counts over [t_{k-1}, t_k]", \
      s.wheel_meas_right_radps, estimate_t, wheel_meas_right_radps) \
    X(wheel_meas_left,  real, realistic, "rad/s", "left wheel speed the predictor got", \
      s.wheel_meas_left_radps, estimate_t, wheel_meas_left_radps) \
    X(wheel_true_right, real, realistic, "rad/s", "true right wheel speed at t_k", \
      s.wheel_true_right_radps, state_t, wheel_right_radps) \
    X(wheel_true_left,  real, realistic, "rad/s", "true left wheel speed at t_k", \
      s.wheel_true_left_radps, state_t, wheel_left_radps) \
    X(voltage_right, real, realistic, "V", "right wheel PI output at the end of the period", \
      s.voltage_right_V, command_t, voltage_right_V) \
    X(voltage_left,  real, realistic, "V", "left wheel PI output at the end of the period", \
      s.voltage_left_V, command_t, voltage_left_V) \
    X(current_right, real, realistic, "A", "right motor current at the end of the period", \
      s.current_right_A, state_t, current_right_A) \
    X(current_left,  real, realistic, "A", "left motor current at the end of the period", \
      s.current_left_A, state_t, current_left_A) \
    X(camera,      integer, realistic, "1", "camera frames sent to the firmware since the previous period (read in this one)", \
      s.camera_samples, vision_t, samples_in_period) \
    X(camera_theta, real, realistic, "rad", "heading of the last frame sent, as measured and carried (over CAN: at the DBC resolution; held between frames)", \
      s.camera_pose.theta_rad, vision_t, theta_rad) \
    X(camera_x,    real, realistic, "m", "x of the last frame sent, as measured and carried", \
      s.camera_pose.x_m, vision_t, x_m) \
    X(camera_y,    real, realistic, "m", "y of the last frame sent, as measured and carried", \
      s.camera_pose.y_m, vision_t, y_m) \
    X(camera_capture_t, real, realistic, "s", "when the image of that frame was taken", \
      s.camera_capture_t_s, vision_t, capture_t_s) \
    X(camera_outlier, integer, realistic, "1", "1 when that frame was generated as an outlier (sensor ground truth)", \
      s.camera_outlier, vision_t, outlier) \
    X(camera_accepted, integer, realistic, "1", "camera poses the firmware accepted since start", \
      s.camera_accepted, estimate_t, camera_accepted) \
    X(camera_rejected, integer, realistic, "1", "camera poses the firmware rejected since start", \
      s.camera_rejected, estimate_t, camera_rejected) \
    X(status,      integer, realistic, "1", "nsnt_status_t of the control step (e.g. waiting for the first fix, camera silent)", \
      s.status, run_status_t, status) \
    X(stop_factor, real, realistic, "1", "the controlled stop's ramp, 1 normally", \
      s.stop_factor, run_status_t, stop_factor) \
    X(target_fault, integer, realistic, "1", "NSNT_TARGET_FAULT_* bits the fast loop holds latched at t_k (operator stop, link lost, not armed, ...)", \
      s.target_faults, run_status_t, target_faults) \
    X(drive_factor, real, realistic, "1", "the fast loop's stop ramp at t_k: 1 drives as commanded, 0 cut", \
      s.drive_factor, run_status_t, drive_factor)
// clang-format on

namespace nsnt::sim {

// How a record field is written (the `kind` of its line).
enum class FieldKind {
    real,
    integer,
    real_per_trailer
};

// Where a record field appears (the `mode` of its line).
enum class FieldMode {
    both,
    realistic,
    lcm_only
};

// One line of NSNT_PERIOD_RECORD, as data.
struct RecordField {
    const char *column;
    FieldKind kind;
    FieldMode mode;
    const char *unit;
    const char *meaning;
    const char *lcm_type;  // "none" when not streamed
    const char *lcm_field; // "none" when not streamed
};

#define NSNT_RECORD_DESCRIBE(column, kind, mode, unit, meaning, value, lcm_type, lcm_field)                            \
    RecordField{#column, FieldKind::kind, FieldMode::mode, unit, meaning, #lcm_type, #lcm_field},
inline constexpr RecordField kRecordFields[] = {NSNT_PERIOD_RECORD(NSNT_RECORD_DESCRIBE)};
#undef NSNT_RECORD_DESCRIBE

// Returns true when field is a trace.csv column in the given mode.
constexpr bool is_trace_column(const RecordField &field, bool realistic) {
    return field.mode == FieldMode::both || (realistic && field.mode == FieldMode::realistic);
}

// Returns how many trace.csv columns a row has for n_trailers joints.
constexpr std::size_t trace_column_count(std::size_t n_trailers, bool realistic) {
    std::size_t count = 0;
    for (const RecordField &field : kRecordFields) {
        if (is_trace_column(field, realistic)) {
            count += field.kind == FieldKind::real_per_trailer ? n_trailers : 1;
        }
    }
    return count;
}

// Returns true when every `realistic` trace column follows every `both` one,
// so that a realistic row is an ideal row with columns appended.
constexpr bool realistic_columns_come_last() {
    bool seen_realistic = false;
    for (const RecordField &field : kRecordFields) {
        if (field.mode == FieldMode::realistic) {
            seen_realistic = true;
        } else if (field.mode == FieldMode::both && seen_realistic) {
            return false;
        }
    }
    return true;
}
static_assert(realistic_columns_come_last(),
              "NSNT_PERIOD_RECORD: list every `both` column before the `realistic` ones");

} // namespace nsnt::sim
