/*
 * nsnt/fixed/cascade_q.h - the inner loop, eq. (20)/(29), in fixed point:
 * twin of nsnt/cascade.h.
 *
 * Phi comes in Q8.24; every intermediate u_i is carried in 64 bits as
 * Q32.32, bounded at +-2^15 (32768 rad/s or m/s): the velocities grow by up
 * to ||prod J^-1|| (623 for EA, ~1e4 for EC's model), so |u_0| up to 32767
 * is held, and a rounding of 2^-32 at a stage reaches u_0 amplified by at
 * most that gain (2e-6 for EC). The outputs are rounded to Q16.16
 * (docs/fixed-point.md). A stage at the bound is reported, never wrapped:
 * the controller then commands zero with a fault.
 */
#ifndef NSNT_FIXED_CASCADE_Q_H
#define NSNT_FIXED_CASCADE_Q_H

#include <stdint.h>

#include "nsnt/fixed/kinematics_q.h"

#ifdef __cplusplus
extern "C" {
#endif

/* As nsnt_cascade_chain: u_out[N] = phi, u_out[i-1] = J^_i^-1(beta_i)
 * u_out[i]. Returns 1 when any u_i saturated (u_out then holds the
 * saturated values, which are no command). */
int16_t nsnt_cascade_chain_q(const nsnt_chain_q_t *model, const nsnt_q24_t *beta_rad, nsnt_twist_q24_t phi,
                             nsnt_twist_q_t *u_out);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_FIXED_CASCADE_Q_H */
