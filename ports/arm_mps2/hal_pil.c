/* hal_pil.c - HAL backend of the PIL image: the period's readings from the
 * host, with the validity the host gives them (a reading not valid is
 * NSNT_ERR_SENSOR, as on the host HAL). */
#include "hal_pil.h"

static pil_inputs_t g_inputs; /* all zero: nothing valid before the first period */
static float g_cmd_right_radps;
static float g_cmd_left_radps;

void hal_pil_set_inputs(const pil_inputs_t *inputs)
{
    g_inputs = *inputs;
}

void hal_pil_wheel_command(float *right_radps, float *left_radps)
{
    *right_radps = g_cmd_right_radps;
    *left_radps = g_cmd_left_radps;
}

uint32_t nsnt_hal_time_us(void)
{
    return g_inputs.time_us;
}

nsnt_status_t nsnt_hal_read_joint_angles(float *beta_rad, uint16_t n)
{
    uint16_t i;
    if ((g_inputs.valid & PIL_VALID_JOINTS) == 0u || n > g_inputs.n_beta) {
        return NSNT_ERR_SENSOR;
    }
    for (i = 0u; i < n; ++i) {
        beta_rad[i] = g_inputs.beta_rad[i];
    }
    return NSNT_OK;
}

nsnt_status_t nsnt_hal_read_wheel_speeds(float *right_radps, float *left_radps)
{
    if ((g_inputs.valid & PIL_VALID_WHEELS) == 0u) {
        return NSNT_ERR_SENSOR;
    }
    *right_radps = g_inputs.wheel_right_radps;
    *left_radps = g_inputs.wheel_left_radps;
    return NSNT_OK;
}

nsnt_status_t nsnt_hal_read_guidance_pose(nsnt_pose_t *q_N)
{
    if ((g_inputs.valid & PIL_VALID_POSE) == 0u) {
        return NSNT_ERR_SENSOR;
    }
    *q_N = g_inputs.q_N;
    return NSNT_OK;
}

nsnt_status_t nsnt_hal_read_camera_pose(nsnt_pose_t *z, uint32_t *capture_us)
{
    (void)z;
    (void)capture_us;
    return NSNT_ERR_NO_DATA;
}

void nsnt_hal_write_wheel_speeds(float right_radps, float left_radps)
{
    g_cmd_right_radps = right_radps;
    g_cmd_left_radps = left_radps;
}

void nsnt_hal_publish_telemetry(const nsnt_telemetry_t *telemetry)
{
    (void)telemetry; /* the reply carries task.telemetry */
}

void nsnt_hal_report_fault(uint16_t fault_bits)
{
    (void)fault_bits; /* the reply carries the period's fault bits */
}
