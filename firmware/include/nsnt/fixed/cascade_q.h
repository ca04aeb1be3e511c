/*
 * nsnt/fixed/cascade_q.h - the inner loop, eq. (20)/(29), in fixed point:
 * twin of nsnt/cascade.h.
 *
 * Phi comes in Q8.24; every intermediate u_i is carried in 64 bits as
 * Q32.32 with an exponent the pair shares (u 2^exp2): the velocities grow
 * by up to ||prod J^-1|| (623 for EA, ~1e4 for EC's model, ~1e6 for 20
 * trailers of L = 2 Lh), and a stage whose pair reaches 2^46 (16384 rad/s
 * or m/s) halves it and raises the exponent instead of saturating. While
 * the exponent is 0, a rounding of 2^-32 at a stage reaches u_0 amplified
 * by at most that gain (2e-6 for EC). The u_i of u_out are rounded to
 * Q16.16 and saturate at its bound (docs/fixed-point.md); u_0 also leaves
 * wide, for the Velocity Scaling Block to scale before it is narrowed.
 */
#ifndef NSNT_FIXED_CASCADE_Q_H
#define NSNT_FIXED_CASCADE_Q_H

#include <stdint.h>

#include "nsnt/fixed/kinematics_q.h"

#ifdef __cplusplus
extern "C" {
#endif

/* As nsnt_cascade_chain: u_out[N] = phi, u_out[i-1] = J^_i^-1(beta_i)
 * u_out[i] (Q16.16, saturated), and u_0 unnarrowed in u0_wide. Returns 1
 * when phi is saturated (no command then). */
int16_t nsnt_cascade_chain_q(const nsnt_chain_q_t *model, const nsnt_q24_t *beta_rad, nsnt_twist_q24_t phi,
                             nsnt_twist_q_t *u_out, nsnt_twist_wide_q_t *u0_wide);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_FIXED_CASCADE_Q_H */
