/* trig.c - sine/cosine pair and arctangent of the core (nsnt/trig.h).
 *
 * sincos: x = k pi/2 + r with k the nearest integer to x 2/pi and r in
 * [-pi/4, pi/4]; pi/2 is split in three floats (Cody and Waite) whose first
 * two have 12 significant bits, so that k P1 and k P2 are exact for |k| <
 * 2^12 and r keeps its precision to the end of the fast range. Then one
 * odd polynomial for sin(r), one even for cos(r), and the quadrant k mod 4
 * swaps and negates them.
 *
 * atan2: a = min(|x|, |y|) / max(|x|, |y|) in [0, 1] (the one division), an
 * odd polynomial for atan(a), then the octant folds it back.
 *
 * Coefficients: tools/nsnt_trig_coeffs.py (near-minimax fits, rounded to float).
 */
#include "nsnt/trig.h"

#include <math.h>
#include <stdint.h>

#include "nsnt/mathf.h"

#define TWO_OVER_PI    0.636619772f
#define PIO2_1         1.57080078125f             /* pi/2 to 12 bits */
#define PIO2_2         (-4.45358455181121826e-6f) /* the next 12 bits */
#define PIO2_3         (-8.70551575e-10f)         /* the rest, rounded */
#define HALF_PI_HI     1.57079637e+00f            /* pi/2 as the nearest float */
#define HALF_PI_LO     (-4.37113883e-8f)          /* pi/2 less it */
#define PI_HI          3.14159274e+00f            /* pi as the nearest float */
#define PI_LO          (-8.74227766e-8f)          /* pi less it */
#define ROUNDING_SHIFT 12582912.0f                /* 1.5 2^23 */

/* sin(r) = r + r z (S0 + S1 z + S2 z^2), z = r^2: relative error 5.5e-8 on [-pi/4, pi/4]. */
#define SIN_S0 (-1.666665524e-01f)
#define SIN_S1 8.332160302e-03f
#define SIN_S2 (-1.951528247e-04f)
/* cos(r) = 1 - z/2 + z^2 (C0 + C1 z + C2 z^2): absolute error 9e-8 on [-pi/4, pi/4]. */
#define COS_C0 4.166664556e-02f
#define COS_C1 (-1.388736768e-03f)
#define COS_C2 2.443845005e-05f
/* atan(a) = a (T0 + T1 z + ... + T8 z^8), z = a^2: absolute error 8e-8 on [0, 1]. */
#define ATAN_T0 9.999998808e-01f
#define ATAN_T1 (-3.333259821e-01f)
#define ATAN_T2 1.998590678e-01f
#define ATAN_T3 (-1.416122913e-01f)
#define ATAN_T4 1.049894765e-01f
#define ATAN_T5 (-7.234858721e-02f)
#define ATAN_T6 3.978122771e-02f
#define ATAN_T7 (-1.440135669e-02f)
#define ATAN_T8 2.456723480e-03f

/* Kept out of line, so that the fast path is a leaf that saves no registers. */
#if defined(__GNUC__) && !defined(__TI_COMPILER_VERSION__)
#define TRIG_OUT_OF_LINE __attribute__((noinline, cold))
#else
#define TRIG_OUT_OF_LINE
#endif

/* Beyond the fast range, and for NaN: libm's exact reduction. */
TRIG_OUT_OF_LINE static nsnt_sincos_t sincos_libm(float x_rad)
{
    nsnt_sincos_t out;
    out.sine = sinf(x_rad);
    out.cosine = cosf(x_rad);
    return out;
}

/* The pair for one angle; static inline so that the array form loops over
 * it without a call per angle. */
static inline nsnt_sincos_t sincos_one(float x_rad)
{
    nsnt_sincos_t out;
    float kf, r, z, s, c, t;
    uint32_t q;
    if (!(nsnt_fabsf(x_rad) <= NSNT_SINCOS_FAST_MAX_RAD)) {
        return sincos_libm(x_rad);
    }
    /* Adding and taking off 1.5 2^23 rounds x 2/pi to the nearest whole
     * number (|x 2/pi| < 2^22): exact, with no conversion on the way. */
    kf = (x_rad * TWO_OVER_PI + ROUNDING_SHIFT) - ROUNDING_SHIFT;
    r = ((x_rad - kf * PIO2_1) - kf * PIO2_2) - kf * PIO2_3;
    z = r * r;
    s = r + (r * z) * (SIN_S0 + z * (SIN_S1 + z * SIN_S2));
    c = (1.0f - 0.5f * z) + (z * z) * (COS_C0 + z * (COS_C1 + z * COS_C2));
    /* Quadrant k mod 4: an odd k turns (s, c) by a quarter, (c, -s); bit 1
     * of k by a half, (-s, -c). */
    q = (uint32_t)(int32_t)kf;
    if ((q & 1u) != 0u) {
        t = s;
        s = c;
        c = -t;
    }
    if ((q & 2u) != 0u) {
        s = -s;
        c = -c;
    }
    out.sine = s;
    out.cosine = c;
    return out;
}

nsnt_sincos_t nsnt_sincosf(float x_rad)
{
    return sincos_one(x_rad);
}

void nsnt_sincosf_array(const float *angles_rad, nsnt_sincos_t *sc, uint16_t n)
{
    uint16_t i;
    for (i = 0u; i < n; ++i) {
        sc[i] = sincos_one(angles_rad[i]);
    }
}

float nsnt_atan2f(float y, float x)
{
    const float ax = nsnt_fabsf(x);
    const float ay = nsnt_fabsf(y);
    const int16_t steep = (int16_t)(ay > ax);
    const float hi = steep ? ay : ax;
    const float lo = steep ? ax : ay;
    float a, z, t;
    if (!isfinite(x) || !isfinite(y) || !(hi > 0.0f)) {
        /* Infinities, NaN and the origin: libm's conventions. */
        return atan2f(y, x);
    }
    a = lo / hi;
    z = a * a;
    t = a * (ATAN_T0 +
             z * (ATAN_T1 +
                  z * (ATAN_T2 +
                       z * (ATAN_T3 + z * (ATAN_T4 + z * (ATAN_T5 + z * (ATAN_T6 + z * (ATAN_T7 + z * ATAN_T8))))))));
    /* Back to the octant: pi/2 - t and pi/2 + t above the diagonal, pi - t
     * left of the y axis. The part of pi/2 or pi a float misses joins t
     * first, so that the result is rounded once. */
    if (steep) {
        t = HALF_PI_HI + ((x < 0.0f) ? HALF_PI_LO + t : HALF_PI_LO - t);
    } else if (x < 0.0f) {
        t = PI_HI + (PI_LO - t);
    }
    return signbit(y) ? -t : t;
}
