/* wheel_pi_q.c - PI wheel speed loop with saturation and anti-windup, in fixed point. */
#include "nsnt/fixed/wheel_pi_q.h"

#include <stddef.h>

nsnt_check_t nsnt_wheel_pi_cfg_to_q(const nsnt_wheel_pi_cfg_t *cfg, nsnt_wheel_pi_cfg_q_t *out)
{
    const float ki_dt = cfg->ki_V_per_rad * cfg->dt_s;
    if (!nsnt_q16_holds(cfg->kp_V_per_radps) || nsnt_q16_from_float(cfg->kp_V_per_radps) == 0 || !(ki_dt < 0.5f) ||
        !nsnt_q24_holds(cfg->out_max_V) || nsnt_q24_from_float(cfg->out_max_V) == 0) {
        return nsnt_check_make(NSNT_ERR_Q_RANGE, 0u, NSNT_WARN_NONE);
    }
    out->kp_V_per_radps = nsnt_q16_from_float(cfg->kp_V_per_radps);
    out->ki_dt_q32 = (int32_t)(ki_dt * 4294967296.0f + 0.5f); /* < 2^31 */
    out->out_max_V = nsnt_q24_from_float(cfg->out_max_V);
    return nsnt_check_make(NSNT_OK, 0u, NSNT_WARN_NONE);
}

void nsnt_wheel_pi_init_q(nsnt_wheel_pi_q_t *pi, const nsnt_wheel_pi_cfg_q_t *cfg)
{
    static const nsnt_wheel_pi_q_t zero_state;
    const nsnt_wheel_pi_cfg_q_t c = *cfg;
    *pi = zero_state;
    pi->cfg = c;
}

static nsnt_q24_t clamp(nsnt_q24_t x, nsnt_q24_t limit)
{
    if (x > limit) {
        return limit;
    }
    if (x < -limit) {
        return -limit;
    }
    return x;
}

nsnt_q24_t nsnt_wheel_pi_step_limited_q(nsnt_wheel_pi_q_t *pi, nsnt_q16_t setpoint_radps, nsnt_q16_t measured_radps,
                                        int16_t drive_limit_sign, int16_t finite)
{
    const nsnt_q24_t limit = pi->cfg.out_max_V;
    nsnt_q16_t error;
    nsnt_q24_t candidate_V;
    nsnt_q24_t p_V;
    nsnt_q24_t unclipped_V;

    if (!finite) {
        pi->integrator_V = 0;
        pi->saturated = 0;
        return 0;
    }
    error = nsnt_q_sub(setpoint_radps, measured_radps);
    /* ki dt e: Q0.32 x Q16.16 = Q48, to Q24. */
    candidate_V = clamp(nsnt_q_add(pi->integrator_V, nsnt_q_mul(pi->cfg.ki_dt_q32, error, 24u)), limit);
    p_V = nsnt_q_mul(pi->cfg.kp_V_per_radps, error, 8u); /* Q16 x Q16 = Q32, to Q24 */
    unclipped_V = nsnt_q_add(p_V, candidate_V);
    /* Conditional integration, as the float twin (wheel_pi.c). */
    if (!((unclipped_V > limit && error > 0) || (unclipped_V < -limit && error < 0) ||
          (drive_limit_sign > 0 && error > 0) || (drive_limit_sign < 0 && error < 0))) {
        pi->integrator_V = candidate_V;
    }
    unclipped_V = nsnt_q_add(p_V, pi->integrator_V);
    pi->saturated = (int16_t)(unclipped_V > limit || unclipped_V < -limit);
    return clamp(unclipped_V, limit);
}
