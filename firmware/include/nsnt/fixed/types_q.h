/*
 * nsnt/fixed/types_q.h - the value types of the fixed core, twins of
 * nsnt/types.h: twists in Q16.16, headings in Q8.24, positions in Q16.16.
 */
#ifndef NSNT_FIXED_TYPES_Q_H
#define NSNT_FIXED_TYPES_Q_H

#include "nsnt/fixed/qmath.h"

#ifdef __cplusplus
extern "C" {
#endif

/* u_i = [omega_i v_i] (eq. 2). */
typedef struct {
    nsnt_q16_t omega_radps; /* [rad/s], Q16.16 */
    nsnt_q16_t v_mps;       /* [m/s], Q16.16 */
} nsnt_twist_q_t;

/* q_i = [theta_i x_i y_i] (eq. 2). */
typedef struct {
    nsnt_q24_t theta_rad; /* [rad], Q8.24, continuous within +-128 rad */
    nsnt_q16_t x_m;       /* [m], Q16.16 */
    nsnt_q16_t y_m;       /* [m], Q16.16 */
} nsnt_pose_q_t;

/* One sample of the guidance reference (nsnt_ref_sample_t). */
typedef struct {
    nsnt_pose_q_t pose;
    nsnt_twist_q_t u;
} nsnt_ref_sample_q_t;

/* e_N = q_Nr - q_N (eq. 9). */
typedef struct {
    nsnt_q24_t theta_rad; /* Q8.24 */
    nsnt_q16_t x_m;       /* Q16.16 */
    nsnt_q16_t y_m;       /* Q16.16 */
} nsnt_guidance_error_q_t;

#ifdef __cplusplus
}
#endif

#endif /* NSNT_FIXED_TYPES_Q_H */
