/* hal_host.c - the SIL backend of nsnt/hal.h: the simulator sets what the
 * sensors read and picks up what the core commands. Lockstep: the clock is
 * whatever the simulator last set. */
#include "nsnt/hal_host.h"

#include <stddef.h>

typedef struct {
    uint32_t time_us;
    float beta_rad[NSNT_MAX_TRAILERS];
    uint16_t n_beta;
    int16_t beta_valid;
    float wheel_right_radps;
    float wheel_left_radps;
    int16_t wheels_valid;
    nsnt_pose_t q_N;
    int16_t pose_valid;
    float cmd_right_radps;
    float cmd_left_radps;
    nsnt_pose_t camera_z[NSNT_HAL_HOST_CAMERA_QUEUE];
    uint32_t camera_us[NSNT_HAL_HOST_CAMERA_QUEUE];
    uint16_t camera_head; /* index of the oldest queued sample */
    uint16_t camera_count;
    nsnt_fast_loop_t fast;
    int16_t pi_configured;
    nsnt_core_t core; /* the wheel PIs' numeric core (nsnt_hal_host_use_core) */
    int16_t drive_limit_right;
    int16_t drive_limit_left;
    uint16_t core_pending;   /* NSNT_FAULT_* reported since the last fast step */
    uint16_t target_pending; /* NSNT_TARGET_FAULT_* raised since the last fast step */
    uint16_t target_held;    /* NSNT_TARGET_FAULT_* raised at every fast step until changed (the operator's) */
    nsnt_fast_loop_out_t fast_out;
    nsnt_telemetry_t telemetry;
    uint32_t telemetry_count;
    uint16_t faults;
    nsnt_hal_host_camera_source_t camera_source; /* NULL: the queue above */
    nsnt_hal_host_telemetry_sink_t telemetry_sink;
} hal_host_state_t;

static hal_host_state_t g_host;

void nsnt_hal_host_reset(void)
{
    static const hal_host_state_t power_on; /* all zero: nothing valid yet */
    g_host = power_on;
}

void nsnt_hal_host_set_time_us(uint32_t t_us)
{
    g_host.time_us = t_us;
}

void nsnt_hal_host_set_joint_angles(const float *beta_rad, uint16_t n, int16_t valid)
{
    uint16_t i;
    const uint16_t n_kept = (n > NSNT_MAX_TRAILERS) ? (uint16_t)NSNT_MAX_TRAILERS : n;
    for (i = 0u; i < n_kept; ++i) {
        g_host.beta_rad[i] = beta_rad[i];
    }
    g_host.n_beta = n_kept;
    g_host.beta_valid = valid;
}

void nsnt_hal_host_set_wheel_speeds(float right_radps, float left_radps, int16_t valid)
{
    g_host.wheel_right_radps = right_radps;
    g_host.wheel_left_radps = left_radps;
    g_host.wheels_valid = valid;
}

void nsnt_hal_host_set_guidance_pose(const nsnt_pose_t *q_N, int16_t valid)
{
    g_host.q_N = *q_N;
    g_host.pose_valid = valid;
}

int16_t nsnt_hal_host_push_camera_pose(const nsnt_pose_t *z, uint32_t capture_us)
{
    int16_t kept_all = 1;
    uint16_t slot;
    if (g_host.camera_count == NSNT_HAL_HOST_CAMERA_QUEUE) {
        g_host.camera_head = (uint16_t)((g_host.camera_head + 1u) % NSNT_HAL_HOST_CAMERA_QUEUE);
        --g_host.camera_count;
        kept_all = 0;
    }
    slot = (uint16_t)((g_host.camera_head + g_host.camera_count) % NSNT_HAL_HOST_CAMERA_QUEUE);
    g_host.camera_z[slot] = *z;
    g_host.camera_us[slot] = capture_us;
    ++g_host.camera_count;
    return kept_all;
}

void nsnt_hal_host_set_camera_source(nsnt_hal_host_camera_source_t source)
{
    g_host.camera_source = source;
}

void nsnt_hal_host_set_telemetry_sink(nsnt_hal_host_telemetry_sink_t sink)
{
    g_host.telemetry_sink = sink;
}

nsnt_check_t nsnt_hal_host_configure_wheel_loops(const nsnt_wheel_pi_cfg_t *cfg)
{
    const nsnt_check_t check = nsnt_wheel_pi_check(cfg);
    if (check.status == NSNT_OK) {
        nsnt_fast_loop_cfg_t fast = g_host.fast.cfg;
        fast.pi = *cfg;
        nsnt_fast_loop_init(&g_host.fast, &fast);
        g_host.pi_configured = 1;
        return nsnt_fast_loop_use_core(&g_host.fast, g_host.core);
    }
    return check;
}

nsnt_check_t nsnt_hal_host_use_core(nsnt_core_t core)
{
    const nsnt_core_t before = g_host.core;
    nsnt_check_t check = nsnt_check_make(NSNT_OK, 0u, NSNT_WARN_NONE);
    g_host.core = core;
    if (g_host.pi_configured) {
        check = nsnt_fast_loop_use_core(&g_host.fast, core);
        if (check.status != NSNT_OK) {
            g_host.core = before;
        }
    }
    return check;
}

nsnt_check_t nsnt_hal_host_set_stop_ramp(float stop_ramp_s)
{
    const nsnt_check_t check = nsnt_stop_ramp_check(stop_ramp_s);
    if (check.status == NSNT_OK) {
        g_host.fast.cfg.stop_ramp_s = stop_ramp_s;
    }
    return check;
}

void nsnt_hal_host_set_drive_limits(int16_t right_sign, int16_t left_sign)
{
    g_host.drive_limit_right = right_sign;
    g_host.drive_limit_left = left_sign;
}

void nsnt_hal_host_raise_target_fault(uint16_t fault_bits)
{
    g_host.target_pending = (uint16_t)(g_host.target_pending | fault_bits);
}

void nsnt_hal_host_hold_target_faults(uint16_t fault_bits)
{
    g_host.target_held = (uint16_t)(g_host.target_held | fault_bits);
}

uint16_t nsnt_hal_host_held_target_faults(void)
{
    return g_host.target_held;
}

void nsnt_hal_host_pending_faults(uint16_t *core, uint16_t *target)
{
    *core = g_host.core_pending;
    *target = (uint16_t)(g_host.target_pending | g_host.target_held);
}

void nsnt_hal_host_release_hold(void)
{
    g_host.target_held = (uint16_t)(g_host.target_held & (uint16_t)~NSNT_TARGET_FAULT_NOT_ARMED);
    nsnt_fast_loop_rearm(&g_host.fast);
}

void nsnt_hal_host_rearm(void)
{
    /* Stale setpoints of a task that stopped must not drive after the
     * re-arm; a live task rewrites them within one period. The operator's
     * stops clear; the hold until started does not (only a start ends it). */
    g_host.cmd_right_radps = 0.0f;
    g_host.cmd_left_radps = 0.0f;
    g_host.core_pending = 0u;
    g_host.target_pending = 0u;
    g_host.target_held = (uint16_t)(g_host.target_held & NSNT_TARGET_FAULT_NOT_ARMED);
    nsnt_fast_loop_rearm(&g_host.fast);
}

void nsnt_hal_host_wheel_loop_saturated(int16_t *right, int16_t *left)
{
    nsnt_fast_loop_saturated(&g_host.fast, right, left);
}

void nsnt_hal_host_fast_step(float measured_right_radps, float measured_left_radps, float *voltage_right_V,
                             float *voltage_left_V)
{
    nsnt_fast_loop_in_t in;
    if (!g_host.pi_configured) {
        *voltage_right_V = 0.0f;
        *voltage_left_V = 0.0f;
        return;
    }
    in.setpoint_right_radps = g_host.cmd_right_radps;
    in.setpoint_left_radps = g_host.cmd_left_radps;
    in.measured_right_radps = measured_right_radps;
    in.measured_left_radps = measured_left_radps;
    in.drive_limit_right = g_host.drive_limit_right;
    in.drive_limit_left = g_host.drive_limit_left;
    in.core_faults = g_host.core_pending;
    in.target_faults = (uint16_t)(g_host.target_pending | g_host.target_held);
    g_host.core_pending = 0u;
    g_host.target_pending = 0u;
    g_host.fast_out = nsnt_fast_loop_step(&g_host.fast, &in);
    *voltage_right_V = g_host.fast_out.voltage_right_V;
    *voltage_left_V = g_host.fast_out.voltage_left_V;
}

nsnt_fast_loop_out_t nsnt_hal_host_fast_output(void)
{
    return g_host.fast_out;
}

const nsnt_fast_loop_t *nsnt_hal_host_fast_loop(void)
{
    return &g_host.fast;
}

void nsnt_hal_host_wheel_command(float *right_radps, float *left_radps)
{
    *right_radps = g_host.cmd_right_radps;
    *left_radps = g_host.cmd_left_radps;
}

const nsnt_telemetry_t *nsnt_hal_host_last_telemetry(uint32_t *count)
{
    if (count != NULL) {
        *count = g_host.telemetry_count;
    }
    return &g_host.telemetry;
}

uint16_t nsnt_hal_host_faults(void)
{
    return g_host.faults;
}

/* --- nsnt/hal.h --- */

uint32_t nsnt_hal_time_us(void)
{
    return g_host.time_us;
}

nsnt_status_t nsnt_hal_read_joint_angles(float *beta_rad, uint16_t n)
{
    uint16_t i;
    if (!g_host.beta_valid || n > g_host.n_beta) {
        return NSNT_ERR_SENSOR;
    }
    for (i = 0u; i < n; ++i) {
        beta_rad[i] = g_host.beta_rad[i];
    }
    return NSNT_OK;
}

nsnt_status_t nsnt_hal_read_wheel_speeds(float *right_radps, float *left_radps)
{
    if (!g_host.wheels_valid) {
        return NSNT_ERR_SENSOR;
    }
    *right_radps = g_host.wheel_right_radps;
    *left_radps = g_host.wheel_left_radps;
    return NSNT_OK;
}

nsnt_status_t nsnt_hal_read_guidance_pose(nsnt_pose_t *q_N)
{
    if (!g_host.pose_valid) {
        return NSNT_ERR_SENSOR;
    }
    *q_N = g_host.q_N;
    return NSNT_OK;
}

nsnt_status_t nsnt_hal_read_camera_pose(nsnt_pose_t *z, uint32_t *capture_us)
{
    if (g_host.camera_source != NULL) {
        return g_host.camera_source(z, capture_us);
    }
    if (g_host.camera_count == 0u) {
        return NSNT_ERR_NO_DATA;
    }
    *z = g_host.camera_z[g_host.camera_head];
    *capture_us = g_host.camera_us[g_host.camera_head];
    g_host.camera_head = (uint16_t)((g_host.camera_head + 1u) % NSNT_HAL_HOST_CAMERA_QUEUE);
    --g_host.camera_count;
    return NSNT_OK;
}

void nsnt_hal_write_wheel_speeds(float right_radps, float left_radps)
{
    g_host.cmd_right_radps = right_radps;
    g_host.cmd_left_radps = left_radps;
}

void nsnt_hal_publish_telemetry(const nsnt_telemetry_t *telemetry)
{
    g_host.telemetry = *telemetry;
    ++g_host.telemetry_count;
    if (g_host.telemetry_sink != NULL) {
        g_host.telemetry_sink(&g_host.telemetry);
    }
}

void nsnt_hal_report_fault(uint16_t fault_bits)
{
    g_host.faults = (uint16_t)(g_host.faults | fault_bits);
    g_host.core_pending = (uint16_t)(g_host.core_pending | fault_bits);
}
