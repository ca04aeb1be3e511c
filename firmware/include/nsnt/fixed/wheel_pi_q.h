/*
 * nsnt/fixed/wheel_pi_q.h - the PI speed loop of one wheel in fixed point,
 * twin of nsnt/wheel_pi.h (the same conditional-integration anti-windup).
 * Speeds in Q16.16, kp in Q16.16 [V/(rad/s)], ki dt in Q0.32 [V/(rad/s)]
 * (< 0.5), the integrator and the output in Q8.24 [V] (|V| < 128).
 */
#ifndef NSNT_FIXED_WHEEL_PI_Q_H
#define NSNT_FIXED_WHEEL_PI_Q_H

#include <stdint.h>

#include "nsnt/fixed/qmath.h"
#include "nsnt/status.h"
#include "nsnt/wheel_pi.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    nsnt_q16_t kp_V_per_radps; /* Q16.16 */
    int32_t ki_dt_q32;         /* ki dt [V/(rad/s)], Q0.32, < 2^31 */
    nsnt_q24_t out_max_V;      /* Q8.24 */
} nsnt_wheel_pi_cfg_q_t;

typedef struct {
    nsnt_wheel_pi_cfg_q_t cfg;
    nsnt_q24_t integrator_V; /* Q8.24 */
    int16_t saturated;
} nsnt_wheel_pi_q_t;

/* Converts a configuration that passed nsnt_wheel_pi_check. Returns
 * NSNT_ERR_Q_RANGE when kp does not fit Q16.16 (or rounds to 0), ki dt is
 * 0.5 or more, or out_max_V is 128 V or more. Boundary. */
nsnt_check_t nsnt_wheel_pi_cfg_to_q(const nsnt_wheel_pi_cfg_t *cfg, nsnt_wheel_pi_cfg_q_t *out);

/* Resets the loop with cfg (integrator zero). */
void nsnt_wheel_pi_init_q(nsnt_wheel_pi_q_t *pi, const nsnt_wheel_pi_cfg_q_t *cfg);

/* Returns the motor voltage (Q8.24) for one step, like
 * nsnt_wheel_pi_step_limited; finite = 0 for a non-finite setpoint or
 * measurement (0 V, integrator reset). */
nsnt_q24_t nsnt_wheel_pi_step_limited_q(nsnt_wheel_pi_q_t *pi, nsnt_q16_t setpoint_radps, nsnt_q16_t measured_radps,
                                        int16_t drive_limit_sign, int16_t finite);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_FIXED_WHEEL_PI_Q_H */
