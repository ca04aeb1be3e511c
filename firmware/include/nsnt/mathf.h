/*
 * nsnt/mathf.h - single-precision helpers the control laws and the HAL
 * backends need: pi, sinc, angle unwrapping, finiteness, and the difference
 * of a wrapping 32-bit clock; nsnt_sqrtf and nsnt_fabsf, which GCC and Clang
 * expand inline (vsqrt.f32 and vabs.f32 on the Cortex-M4F, with
 * -fno-math-errno: cmake/) even in a freestanding build, where the plain
 * names are calls.
 */
#ifndef NSNT_MATHF_H
#define NSNT_MATHF_H

#include <float.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define NSNT_PI_F     3.14159265358979f /* pi as the nearest float */
#define NSNT_TWO_PI_F 6.28318530717959f /* 2 pi as the nearest float: one turn [rad] */

#if defined(__GNUC__) && !defined(__TI_COMPILER_VERSION__)
#define nsnt_sqrtf(x) __builtin_sqrtf(x) /* sqrt(x), correctly rounded either way */
#define nsnt_fabsf(x) __builtin_fabsf(x) /* |x| */
#else
#include <math.h>
#define nsnt_sqrtf(x) sqrtf(x)
#define nsnt_fabsf(x) fabsf(x)
#endif

/* Returns sin(x)/x, with a Taylor series near 0 so that it is exact to float
 * precision there and never divides by zero. */
float nsnt_sincf(float x);

/* Returns sin(x)/x given sin_x = sin(x): a series for |x| < 0.5, which does
 * not read sin_x (so an absolute error in it is not divided by a small x),
 * else the quotient. */
float nsnt_sinc_given_sin(float x, float sin_x);

/* Returns the largest whole number <= x. */
float nsnt_floorf(float x);

/* Returns angle shifted by a multiple of 2*pi so that it lies within pi of
 * near_rad: the continuous continuation of a wrapped angle. */
float nsnt_unwrap_near(float angle_rad, float near_rad);

/* Returns 1 when x is neither NaN nor infinite: |x| <= FLT_MAX is false for
 * both. Inline, as the core tests every input and output of a period. */
static inline int16_t nsnt_isfinite(float x)
{
    return (int16_t)(nsnt_fabsf(x) <= FLT_MAX);
}

/* Returns now - then in the ticks of a free-running 32-bit clock that wraps
 * (the HAL's microseconds, a CPU cycle counter): exact across the wrap while
 * the two stamps are less than 2^31 ticks apart; negative when then is
 * later than now. */
static inline int32_t nsnt_clock_elapsed(uint32_t now, uint32_t then)
{
    /* The unsigned difference is exact modulo 2^32; read as two's complement
     * it is the signed distance. */
    return (int32_t)(now - then);
}

#ifdef __cplusplus
}
#endif

#endif /* NSNT_MATHF_H */
