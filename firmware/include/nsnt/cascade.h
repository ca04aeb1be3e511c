/*
 * nsnt/cascade.h - the inner loop of the cascade-like controller, eq. (20)/(29).
 */
#ifndef NSNT_CASCADE_H
#define NSNT_CASCADE_H

#include "nsnt/kinematics.h"
#include "nsnt/trig.h"
#include "nsnt/types.h"
#include "nsnt/vehicle.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Returns u_0 = J^_1^-1(beta_1) ... J^_N^-1(beta_N) phi, with the J^ built from
 * the controller's model of the chain (eq. 29). Evaluated right to left as N
 * matrix-vector products, so the cost is O(N) and no matrix is formed. With an
 * exact model, propagating the result down the true chain gives back phi
 * (Theorem 1: u_N = Phi). */
nsnt_twist_t nsnt_cascade(const nsnt_chain_t *model, const float *beta_rad, nsnt_twist_t phi);

/* As nsnt_cascade(), keeping every step: u_out[N] = phi, u_out[i-1] =
 * J^_i^-1(beta_i) u_out[i], so u_out[0] is the tractor command and u_out[i]
 * the velocity the model expects of segment i under it (u_out holds N+1
 * entries). Every u_i is linear in u_0, so under a scaled command u_0/s the
 * segments move at u_out[i]/s: the jackknife monitor needs no second pass. */
void nsnt_cascade_chain(const nsnt_chain_t *model, const float *beta_rad, nsnt_twist_t phi, nsnt_twist_t *u_out);

/* nsnt_cascade_chain with the model's constants k (nsnt_chain_coeffs_init)
 * and the sine and cosine of each joint angle, beta_sc[i-1] for joint i. */
void nsnt_cascade_chain_sc(const nsnt_chain_coeffs_t *k, const nsnt_sincos_t *beta_sc, nsnt_twist_t phi,
                           nsnt_twist_t *u_out);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_CASCADE_H */
