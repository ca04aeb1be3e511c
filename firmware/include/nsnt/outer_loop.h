/*
 * nsnt/outer_loop.h - exchangeable unicycle tracking laws Phi(e_N, t) for the
 * guidance segment (the outer loop of Fig. 2), chosen at run time.
 *
 * Every law here has the paper's properties P1-P3: bounded, Phi = u_Nr on the
 * reference, and it makes e_N = 0 asymptotically stable for a unicycle.
 */
#ifndef NSNT_OUTER_LOOP_H
#define NSNT_OUTER_LOOP_H

#include "nsnt/status.h"
#include "nsnt/trig.h"
#include "nsnt/types.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
    NSNT_LAW_SAMSON = 0,   /* Phi^S of Sec. VI (Samson; Canudas de Wit et al.) */
    NSNT_LAW_KANAYAMA = 1, /* Kanayama et al. 1990, heading gain made sign-safe for v_r < 0 */
    NSNT_LAW_COUNT
} nsnt_law_t;

/* Gains of Phi^S: k1 = k2 = 2 xi sqrt(omega_Nr^2 + k0 v_Nr^2). */
typedef struct {
    float k0_pm2; /* k0 > 0 [1/m^2] (paper: 90) */
    float xi;     /* xi > 0, damping-like [-] (paper: 1.0) */
} nsnt_samson_gains_t;

/* Gains of the Kanayama law:
 *   v = v_r cos(e_th) + kx e_xl,  omega = omega_r + v_r ky e_yl + |v_r| kth sin(e_th),
 * with (e_xl, e_yl) the position error in the guidance segment's frame. */
typedef struct {
    float kx_ps;     /* kx > 0 [1/s] */
    float ky_pm2;    /* ky > 0 [1/m^2] */
    float ktheta_pm; /* ktheta > 0 [1/m] */
} nsnt_kanayama_gains_t;

typedef struct {
    nsnt_law_t law;
    nsnt_samson_gains_t samson;     /* used when law == NSNT_LAW_SAMSON */
    nsnt_kanayama_gains_t kanayama; /* used when law == NSNT_LAW_KANAYAMA */
} nsnt_outer_loop_cfg_t;

/* Returns NSNT_ERR_LAW for an unknown law, NSNT_ERR_GAIN for a gain of the
 * chosen law that is not finite and positive. */
nsnt_check_t nsnt_outer_loop_check(const nsnt_outer_loop_cfg_t *cfg);

/* Returns e_N = q_Nr - q_N (eq. 9); the heading error is not wrapped. */
nsnt_guidance_error_t nsnt_guidance_error(const nsnt_pose_t *q_Nr, const nsnt_pose_t *q_N);

/* Returns Phi(e_N, t) of the configured law for reference ref and measured q_N. */
nsnt_twist_t nsnt_outer_loop(const nsnt_outer_loop_cfg_t *cfg, const nsnt_ref_sample_t *ref, const nsnt_pose_t *q_N);

/* nsnt_outer_loop given the sine and cosine of the reference heading
 * theta_Nr (nsnt_ref_sample_sc gives them): the law then reduces one angle,
 * the heading of q_N, and takes those of e_theta from the two pairs. */
nsnt_twist_t nsnt_outer_loop_sc(const nsnt_outer_loop_cfg_t *cfg, const nsnt_ref_sample_t *ref,
                                nsnt_sincos_t ref_heading_sc, const nsnt_pose_t *q_N);

/* Returns Phi^S (Sec. VI). */
nsnt_twist_t nsnt_phi_samson(const nsnt_samson_gains_t *gains, const nsnt_ref_sample_t *ref, const nsnt_pose_t *q_N);

/* Returns the Kanayama et al. (1990) law, see nsnt_kanayama_gains_t. */
nsnt_twist_t nsnt_phi_kanayama(const nsnt_kanayama_gains_t *gains, const nsnt_ref_sample_t *ref,
                               const nsnt_pose_t *q_N);

/* Returns the law's name as used in scenario files ("samson", "kanayama"), or "?". */
const char *nsnt_law_name(nsnt_law_t law);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_OUTER_LOOP_H */
