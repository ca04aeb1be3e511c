/* hal_selftest.c - HAL backend of the port's images: exact measurements
 * from a float vehicle model that uses the core's own kinematics.
 * (The independent double-precision plant is the host simulator's job; here
 * the point is that the core runs, in single precision, on a bare target.) */
#include "hal_selftest.h"

#include <math.h>

#include "nsnt/kinematics.h"
#include "nsnt/velocity_scaling.h"

static nsnt_chain_t g_chain;
static nsnt_tractor_t g_tractor;
static float g_beta_rad[NSNT_MAX_TRAILERS];
static nsnt_pose_t g_q_N;
static nsnt_wheel_speeds_t g_cmd;
static uint32_t g_time_us;
static uint32_t g_camera_period_us; /* 0: camera off */
static int16_t g_camera_waiting;    /* 1: a pose taken and not read yet */
static nsnt_pose_t g_camera_pose;
static uint32_t g_camera_capture_us;

/* The camera takes the model's pose at the current time. */
static void camera_take(void)
{
    g_camera_pose = g_q_N;
    g_camera_capture_us = g_time_us;
    g_camera_waiting = 1;
}

void hal_selftest_reset(const nsnt_chain_t *chain, const nsnt_tractor_t *tractor, const float *beta_rad,
                        const nsnt_pose_t *q_N)
{
    uint16_t i;
    g_chain = *chain;
    g_tractor = *tractor;
    for (i = 0u; i < chain->n_trailers; ++i) {
        g_beta_rad[i] = beta_rad[i];
    }
    g_q_N = *q_N;
    g_cmd.right_radps = 0.0f;
    g_cmd.left_radps = 0.0f;
    g_time_us = 0u;
    g_camera_period_us = 0u;
    g_camera_waiting = 0;
}

void hal_selftest_camera(uint32_t period_us)
{
    g_camera_period_us = period_us;
    g_camera_waiting = 0;
    if (period_us > 0u) {
        camera_take();
    }
}

void hal_selftest_advance(float dt_s, uint16_t n_sub)
{
    const nsnt_twist_t u0 = nsnt_twist_from_wheels(&g_tractor, g_cmd);
    const float h = dt_s / (float)n_sub;
    nsnt_twist_t u[NSNT_MAX_TRAILERS + 1];
    float rates[NSNT_MAX_TRAILERS];
    uint16_t k, i;
    for (k = 0u; k < n_sub; ++k) {
        nsnt_chain_propagate(&g_chain, g_beta_rad, u0, u);
        nsnt_shape_rates(g_chain.n_trailers, u, rates);
        {
            const nsnt_twist_t uN = u[g_chain.n_trailers];
            const float theta_mid = g_q_N.theta_rad + 0.5f * h * uN.omega_radps;
            g_q_N.x_m += h * uN.v_mps * cosf(theta_mid);
            g_q_N.y_m += h * uN.v_mps * sinf(theta_mid);
            g_q_N.theta_rad += h * uN.omega_radps;
        }
        for (i = 0u; i < g_chain.n_trailers; ++i) {
            g_beta_rad[i] += h * rates[i];
        }
    }
    g_time_us += (uint32_t)(dt_s * 1.0e6f + 0.5f);
    if (g_camera_period_us > 0u && g_time_us % g_camera_period_us == 0u) {
        camera_take();
    }
}

nsnt_pose_t hal_selftest_pose(void)
{
    return g_q_N;
}

uint32_t nsnt_hal_time_us(void)
{
    return g_time_us;
}

nsnt_status_t nsnt_hal_read_joint_angles(float *beta_rad, uint16_t n)
{
    uint16_t i;
    for (i = 0u; i < n; ++i) {
        beta_rad[i] = g_beta_rad[i];
    }
    return NSNT_OK;
}

nsnt_status_t nsnt_hal_read_wheel_speeds(float *right_radps, float *left_radps)
{
    *right_radps = g_cmd.right_radps;
    *left_radps = g_cmd.left_radps;
    return NSNT_OK;
}

nsnt_status_t nsnt_hal_read_guidance_pose(nsnt_pose_t *q_N)
{
    *q_N = g_q_N;
    return NSNT_OK;
}

nsnt_status_t nsnt_hal_read_camera_pose(nsnt_pose_t *z, uint32_t *capture_us)
{
    if (!g_camera_waiting) {
        return NSNT_ERR_NO_DATA;
    }
    *z = g_camera_pose;
    *capture_us = g_camera_capture_us;
    g_camera_waiting = 0;
    return NSNT_OK;
}

void nsnt_hal_write_wheel_speeds(float right_radps, float left_radps)
{
    g_cmd.right_radps = right_radps;
    g_cmd.left_radps = left_radps;
}

void nsnt_hal_publish_telemetry(const nsnt_telemetry_t *telemetry)
{
    (void)telemetry;
}

void nsnt_hal_report_fault(uint16_t fault_bits)
{
    (void)fault_bits;
}
