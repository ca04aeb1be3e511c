/*
 * nsnt/fixed/cascade_q.h - the inner loop, eq. (20)/(29), in fixed point:
 * twin of nsnt/cascade.h.
 *
 * Every u_i is Q16.16: the cascade's intermediate velocities grow by up to
 * ||prod J^-1|| (623 for EA), so |u_0| up to 32767 rad/s or m/s is held;
 * the resolution 1.5e-5 is lost relative to the small |Phi| at the last
 * stages (docs/fixed-point.md). A stage that saturates is reported, never
 * wrapped: the controller then commands zero with a fault.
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
int16_t nsnt_cascade_chain_q(const nsnt_chain_q_t *model, const nsnt_q24_t *beta_rad, nsnt_twist_q_t phi,
                             nsnt_twist_q_t *u_out);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_FIXED_CASCADE_Q_H */
