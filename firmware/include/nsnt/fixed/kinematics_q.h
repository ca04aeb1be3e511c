/*
 * nsnt/fixed/kinematics_q.h - J_i and J_i^-1 along the trailer chain in
 * fixed point, twin of nsnt/kinematics.h (paper eq. 3-5).
 *
 * The chain's coefficients are formed once, at init, from the float chain:
 * the lengths in Q8.24 (|L| < 128 m), the ratios L/Lh, Lh/L and the
 * inverses 1/L, 1/Lh in Q16.16 (< 32768). A matrix has its first row
 * (omega) in Q16.16 and its second (v) in Q8.24, where |L sin| and |cos|
 * fit: the v row keeps the full resolution of sin and cos.
 */
#ifndef NSNT_FIXED_KINEMATICS_Q_H
#define NSNT_FIXED_KINEMATICS_Q_H

#include <stdint.h>

#include "nsnt/fixed/types_q.h"
#include "nsnt/status.h"
#include "nsnt/vehicle.h"

#ifdef __cplusplus
extern "C" {
#endif

/* One hitch in one direction: the matrix [ -(a/b) c  s/b ; a s  c ]. */
typedef struct {
    nsnt_q16_t ratio; /* a / b, Q16.16 */
    nsnt_q16_t inv_m; /* 1 / b [1/m], Q16.16 */
    nsnt_q24_t len_m; /* a [m], Q8.24 */
} nsnt_hitch_q_t;

typedef struct {
    uint16_t n_trailers;
    nsnt_hitch_q_t fwd[NSNT_MAX_TRAILERS]; /* J_i: (a, b) = (Lh_i, L_i) */
    nsnt_hitch_q_t inv[NSNT_MAX_TRAILERS]; /* J_i^-1: (a, b) = (L_i, Lh_i) */
} nsnt_chain_q_t;

/* A 2x2 matrix on [omega v]: row 1 in Q16.16, row 2 in Q8.24. */
typedef struct {
    nsnt_q16_t a11, a12;
    nsnt_q24_t a21, a22;
} nsnt_mat2_q_t;

/* Converts a checked chain (nsnt_chain_check) to out. Returns
 * NSNT_ERR_Q_RANGE naming the trailer whose length, ratio or inverse the
 * formats cannot hold (a length of 128 m or more, a ratio or inverse of
 * 32768 or more, or one that rounds to 0). Boundary: float in. */
nsnt_check_t nsnt_chain_to_q(const nsnt_chain_t *chain, nsnt_chain_q_t *out);

/* Returns the matrix of hitch h at joint angle beta_rad (Q8.24). */
nsnt_mat2_q_t nsnt_hitch_matrix_q(const nsnt_hitch_q_t *h, nsnt_q24_t beta_rad);

/* Returns m u, saturated. */
nsnt_twist_q_t nsnt_mat2_apply_q(nsnt_mat2_q_t m, nsnt_twist_q_t u);

/* Fills u_out[0..N] like nsnt_chain_propagate. Returns 1 when a stage saturated. */
int16_t nsnt_chain_propagate_q(const nsnt_chain_q_t *chain, const nsnt_q24_t *beta_rad, nsnt_twist_q_t u0,
                               nsnt_twist_q_t *u_out);

/* Returns how many articulations have v_{i-1} v_i < 0, like nsnt_jackknife_count. */
uint16_t nsnt_jackknife_count_q(uint16_t n_trailers, const nsnt_twist_q_t *u);

/* Returns u in Q16.16, rounded, saturated. */
nsnt_twist_q_t nsnt_twist_narrow_q(const nsnt_twist_wide_q_t *u);

/* Returns 1 when either component lies at the saturation bound. */
int16_t nsnt_twist_saturated_q(nsnt_twist_q_t u);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_FIXED_KINEMATICS_Q_H */
