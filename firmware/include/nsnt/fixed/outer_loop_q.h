/*
 * nsnt/fixed/outer_loop_q.h - the unicycle tracking laws Phi(e_N, t) in
 * fixed point, twin of nsnt/outer_loop.h. Gains in Q16.16.
 */
#ifndef NSNT_FIXED_OUTER_LOOP_Q_H
#define NSNT_FIXED_OUTER_LOOP_Q_H

#include "nsnt/fixed/types_q.h"
#include "nsnt/outer_loop.h"
#include "nsnt/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    nsnt_law_t law;
    nsnt_q16_t k0_pm2;    /* Samson k0 [1/m^2] */
    nsnt_q16_t two_xi;    /* Samson 2 xi [-] */
    nsnt_q16_t kx_ps;     /* Kanayama kx [1/s] */
    nsnt_q16_t ky_pm2;    /* Kanayama ky [1/m^2] */
    nsnt_q16_t ktheta_pm; /* Kanayama ktheta [1/m] */
} nsnt_outer_loop_q_t;

/* Converts a checked configuration (nsnt_outer_loop_check). Returns
 * NSNT_ERR_Q_RANGE for a gain of the chosen law that Q16.16 cannot hold
 * (32768 or more, or one that rounds to 0). Boundary: float in. */
nsnt_check_t nsnt_outer_loop_to_q(const nsnt_outer_loop_cfg_t *cfg, nsnt_outer_loop_q_t *out);

/* Returns e_N = q_Nr - q_N (saturated). */
nsnt_guidance_error_q_t nsnt_guidance_error_q(const nsnt_pose_q_t *q_Nr, const nsnt_pose_q_t *q_N);

/* Returns Phi(e_N, t) of the configured law, like nsnt_outer_loop, in
 * Q8.24 (saturated at +-128: the cascade then reports it). */
nsnt_twist_q24_t nsnt_outer_loop_q(const nsnt_outer_loop_q_t *cfg, const nsnt_ref_sample_q_t *ref,
                                   const nsnt_pose_q_t *q_N);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_FIXED_OUTER_LOOP_Q_H */
