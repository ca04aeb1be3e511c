/*
 * nsnt/kinematics.h - velocity transformations along the trailer chain.
 *
 * Paper eq. (3): u_i = J_i(beta_i) u_{i-1}, eq. (4): u_{i-1} = J_i^-1(beta_i) u_i,
 * eq. (5): beta_i_dot = omega_{i-1} - omega_i, footnote 1: jackknife when
 * v_{i-1} v_i < 0. beta_i = theta_{i-1} - theta_i. Arrays of joint angles are
 * indexed [i-1] for joint i, arrays of twists [i] for segment i (0 = tractor).
 */
#ifndef NSNT_KINEMATICS_H
#define NSNT_KINEMATICS_H

#include <stdint.h>

#include "nsnt/trig.h"
#include "nsnt/types.h"
#include "nsnt/vehicle.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A 2x2 matrix acting on [omega v]^T, row-major. */
typedef struct {
    float a11, a12;
    float a21, a22;
} nsnt_mat2_t;

/* The constants of J_i and J_i^-1 along a chain, derived once from its
 * lengths (nsnt_chain_coeffs_init) so that a period multiplies instead of
 * dividing. Element [i-1] belongs to trailer i, as in nsnt_chain_t. */
typedef struct {
    uint16_t n_trailers;
    float L_m[NSNT_MAX_TRAILERS];       /* L_i [m] */
    float Lh_m[NSNT_MAX_TRAILERS];      /* L_hi [m] */
    float L_over_Lh[NSNT_MAX_TRAILERS]; /* L_i / L_hi (J_i^-1) */
    float inv_Lh_pm[NSNT_MAX_TRAILERS]; /* 1 / L_hi [1/m] (J_i^-1) */
    float Lh_over_L[NSNT_MAX_TRAILERS]; /* L_hi / L_i (J_i) */
    float inv_L_pm[NSNT_MAX_TRAILERS];  /* 1 / L_i [1/m] (J_i) */
} nsnt_chain_coeffs_t;

/* Returns the shape J_i and J_i^-1 share (eq. 3-4) applied to u, given the
 * sine and cosine of beta_i:
 *   [ -ratio cos(beta)   sin(beta) inv_b ] u
 *   [  a sin(beta)       cos(beta)       ]
 * with (ratio, inv_b, a) = (L/Lh, 1/Lh, L) for J_i^-1, (Lh/L, 1/L, Lh) for J_i. */
static inline nsnt_twist_t nsnt_hitch_apply_sc(float ratio, float inv_b_pm, float a_m, nsnt_sincos_t beta_sc,
                                               nsnt_twist_t u)
{
    nsnt_twist_t r;
    r.omega_radps = (-ratio * beta_sc.cosine) * u.omega_radps + (beta_sc.sine * inv_b_pm) * u.v_mps;
    r.v_mps = (a_m * beta_sc.sine) * u.omega_radps + beta_sc.cosine * u.v_mps;
    return r;
}

/* Fills k from a chain that passed nsnt_chain_check. */
void nsnt_chain_coeffs_init(const nsnt_chain_t *chain, nsnt_chain_coeffs_t *k);

/* Returns J_i(beta) of eq. (3) for a trailer with length L_m and offset Lh_m. */
nsnt_mat2_t nsnt_J(float L_m, float Lh_m, float beta_rad);

/* Returns J_i^-1(beta) of eq. (4); needs Lh_m != 0 (A1). det J_i = -Lh/L. */
nsnt_mat2_t nsnt_J_inv(float L_m, float Lh_m, float beta_rad);

/* Returns m * u. */
nsnt_twist_t nsnt_mat2_apply(nsnt_mat2_t m, nsnt_twist_t u);

/* Returns u_i = J_i(beta_i) u_prev: the velocity of trailer i from the one ahead. */
nsnt_twist_t nsnt_J_apply(float L_m, float Lh_m, float beta_rad, nsnt_twist_t u_prev);

/* Returns u_{i-1} = J_i^-1(beta_i) u_i: the velocity the segment ahead needs. */
nsnt_twist_t nsnt_J_inv_apply(float L_m, float Lh_m, float beta_rad, nsnt_twist_t u_i);

/* Fills u_out[0..N] with the velocity of every segment for tractor input u0:
 * u_out[0] = u0, u_out[i] = J_i(beta_i) u_out[i-1]. u_out holds N+1 entries. */
void nsnt_chain_propagate(const nsnt_chain_t *chain, const float *beta_rad, nsnt_twist_t u0, nsnt_twist_t *u_out);

/* nsnt_chain_propagate with the chain's constants k and the sine and cosine
 * of each joint angle, beta_sc[i-1] for joint i, computed once per period. */
void nsnt_chain_propagate_sc(const nsnt_chain_coeffs_t *k, const nsnt_sincos_t *beta_sc, nsnt_twist_t u0,
                             nsnt_twist_t *u_out);

/* Fills beta_dot_radps[0..N-1] with beta_i_dot = omega_{i-1} - omega_i (eq. 5)
 * from segment velocities u[0..N] as nsnt_chain_propagate gives them. */
void nsnt_shape_rates(uint16_t n_trailers, const nsnt_twist_t *u, float *beta_dot_radps);

/* Returns how many articulations i have v_{i-1} v_i < 0 (footnote 1) and, when
 * first_joint is not NULL, stores the first such i (0 if none). */
uint16_t nsnt_jackknife_count(uint16_t n_trailers, const nsnt_twist_t *u, uint16_t *first_joint);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_KINEMATICS_H */
