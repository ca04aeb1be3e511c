/*
 * nsnt/fixed/types_q.h - the value types of the fixed core, twins of
 * nsnt/types.h: twists in Q16.16, headings and positions in Q8.24.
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

/* A twist in Q8.24 (|omega|, |v| < 128): the outer loop's Phi, which the
 * cascade amplifies, kept at 256 times Q16.16's resolution. */
typedef struct {
    nsnt_q24_t omega_radps; /* [rad/s], Q8.24 */
    nsnt_q24_t v_mps;       /* [m/s], Q8.24 */
} nsnt_twist_q24_t;

/* A twist as the cascade carries it, before it is narrowed to Q16.16:
 * (omega, v) 2^exp2, both Q32.32 and below 2^46 (nsnt/fixed/cascade_q.h). */
typedef struct {
    int64_t omega_radps; /* [rad/s], Q32.32, times 2^exp2 */
    int64_t v_mps;       /* [m/s], Q32.32, times 2^exp2 */
    uint16_t exp2;
} nsnt_twist_wide_q_t;

/* q_i = [theta_i x_i y_i] (eq. 2). */
typedef struct {
    nsnt_q24_t theta_rad; /* [rad], Q8.24, continuous within +-128 rad */
    nsnt_q24_t x_m;       /* [m], Q8.24: within +-128 m of the frame's origin */
    nsnt_q24_t y_m;       /* [m], Q8.24 */
} nsnt_pose_q_t;

/* One sample of the guidance reference (nsnt_ref_sample_t); u_Nr in Q8.24
 * (|u_Nr| < 128), its resolution that of the path's slow curves. */
typedef struct {
    nsnt_pose_q_t pose;
    nsnt_twist_q24_t u;
} nsnt_ref_sample_q_t;

/* e_N = q_Nr - q_N (eq. 9). */
typedef struct {
    nsnt_q24_t theta_rad; /* Q8.24 */
    nsnt_q24_t x_m;       /* Q8.24 */
    nsnt_q24_t y_m;       /* Q8.24 */
} nsnt_guidance_error_q_t;

#ifdef __cplusplus
}
#endif

#endif /* NSNT_FIXED_TYPES_Q_H */
