/*
 * nsnt/trig.h - the core's own single-precision sine/cosine pair and
 * arctangent: one argument reduction per angle for both its sine and cosine,
 * short polynomials, and no call into libm over the ranges the core uses.
 *
 * Error bounds, against double precision (tests/unit/trig_test.cpp checks
 * them over the whole fast range; tools/nsnt_trig_coeffs.py fits the
 * polynomials):
 *   nsnt_sincosf: |sin, cos error| <= NSNT_SINCOS_MAX_ERR for |x| <=
 *                 NSNT_SINCOS_FAST_MAX_RAD; beyond it (and for NaN) the
 *                 result is libm's sinf/cosf, which reduce exactly.
 *   nsnt_atan2f:  |error| <= NSNT_ATAN2_MAX_ERR rad for finite (y, x) not
 *                 both zero; otherwise the result is libm's atan2f.
 */
#ifndef NSNT_TRIG_H
#define NSNT_TRIG_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The largest |x| [rad] reduced by the core itself (about 955 turns: the
 * headings are rebased within 100 rad, the joint angles and phases lie
 * within a few turns). */
#define NSNT_SINCOS_FAST_MAX_RAD 6000.0f

/* Largest absolute error of either part of nsnt_sincosf within the fast range. */
#define NSNT_SINCOS_MAX_ERR 1.5e-7f

/* Largest absolute error of nsnt_atan2f [rad]. */
#define NSNT_ATAN2_MAX_ERR 3.0e-7f

/* The sine and cosine of one angle. */
typedef struct {
    float sine;
    float cosine;
} nsnt_sincos_t;

/* Returns sin(x_rad) and cos(x_rad) from one reduction of x_rad. */
nsnt_sincos_t nsnt_sincosf(float x_rad);

/* Fills sc[0..n-1] with the sine and cosine of angles_rad[0..n-1]. */
void nsnt_sincosf_array(const float *angles_rad, nsnt_sincos_t *sc, uint16_t n);

/* Returns the angle of the vector (x, y) in [-pi, pi] [rad], as atan2. */
float nsnt_atan2f(float y, float x);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_TRIG_H */
