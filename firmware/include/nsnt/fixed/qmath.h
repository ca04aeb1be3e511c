/*
 * nsnt/fixed/qmath.h - the fixed-point number formats of the fixed core and
 * their saturating arithmetic, square root and trigonometry, in integers only.
 *
 * Two formats, both in int32_t (docs/fixed-point.md gives every signal's):
 *   Q16.16 (nsnt_q16_t): 16 integer bits, resolution 2^-16 = 1.5e-5, range
 *     +-32768 - gains, the omega row of J^-1, the cascade's output u_0,
 *     wheel speeds;
 *   Q8.24 (nsnt_q24_t, TI's IQ24): resolution 2^-24 = 6.0e-8, range +-128 -
 *     angles [rad], positions [m], the reference, Phi, sin and cos,
 *     fractions, the wheel PI's voltage.
 * Every operation rounds to nearest and SATURATES at +-(2^31 - 1) LSB
 * instead of wrapping; a result at that bound is taken as saturated
 * (nsnt_q_saturated) by the stages that must report it. Angles as fractions
 * of a turn (nsnt_turn_t, 2^32 to the turn) wrap by design: that is the
 * reduction modulo 2 pi.
 *
 * The float conversions at the end are for the boundary only (configuration
 * at init, the inputs and outputs of a period): no kernel of the fixed core
 * calls them. They work on the float's bit pattern in integers (no
 * soft-float call on a part without an FPU); float to Q rounds to nearest,
 * Q to float is bit for bit the C conversion (float)x 2^-frac.
 */
#ifndef NSNT_FIXED_QMATH_H
#define NSNT_FIXED_QMATH_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef int32_t nsnt_q16_t;   /* Q16.16 */
typedef int32_t nsnt_q24_t;   /* Q8.24 (IQ24) */
typedef uint32_t nsnt_turn_t; /* an angle as a fraction of a turn, 2^32 to the turn, modulo one turn */

#define NSNT_Q16_ONE    65536L      /* 1.0 in Q16.16 */
#define NSNT_Q24_ONE    16777216L   /* 1.0 in Q8.24 */
#define NSNT_Q_MAX      2147483647L /* the saturation bound of both formats [LSB] */
#define NSNT_Q24_PI     52707179L   /* pi in Q8.24 */
#define NSNT_Q24_TWO_PI 105414357L  /* 2 pi in Q8.24 */

/* The arithmetic of every kernel is inline: a call would cost more than
 * the operation on a 32-bit core. */

/* Returns v saturated to +-NSNT_Q_MAX. */
static inline int32_t nsnt_q_sat(int64_t v)
{
    if (v > (int64_t)NSNT_Q_MAX) {
        return (int32_t)NSNT_Q_MAX;
    }
    if (v < -(int64_t)NSNT_Q_MAX) {
        return -(int32_t)NSNT_Q_MAX;
    }
    return (int32_t)v;
}

/* Returns 1 when x lies at the saturation bound (the stage that made it saturated). */
static inline int16_t nsnt_q_saturated(int32_t x)
{
    return (int16_t)(x >= (int32_t)NSNT_Q_MAX || x <= -(int32_t)NSNT_Q_MAX);
}

/* Returns a + b, a - b, saturated. Any format, the same for both operands. */
static inline int32_t nsnt_q_add(int32_t a, int32_t b)
{
    return nsnt_q_sat((int64_t)a + (int64_t)b);
}

static inline int32_t nsnt_q_sub(int32_t a, int32_t b)
{
    return nsnt_q_sat((int64_t)a - (int64_t)b);
}

/* Returns |a| (saturated: |INT32_MIN| is NSNT_Q_MAX). */
static inline int32_t nsnt_q_abs(int32_t a)
{
    return nsnt_q_sat((a < 0) ? -(int64_t)a : (int64_t)a);
}

/* Returns v 2^-shift rounded to nearest, ties away from zero, in 64 bits:
 * the magnitude is shifted, so the rounding is symmetric. shift in 1..62. */
static inline int64_t nsnt_q_round_shift64(int64_t v, uint16_t shift)
{
    const uint64_t half = (uint64_t)1u << (shift - 1u);
    if (v < 0) {
        return -(int64_t)(((uint64_t)(-v) + half) >> shift);
    }
    return (int64_t)(((uint64_t)v + half) >> shift);
}

/* Returns v 2^-shift rounded to nearest (v any int64_t product), saturated. */
static inline int32_t nsnt_q_round_shift(int64_t v, uint16_t shift)
{
    return nsnt_q_sat(nsnt_q_round_shift64(v, shift));
}

/* Returns (a b) 2^-shift rounded to nearest, saturated: a in Qa, b in Qb
 * give Q(a + b - shift). shift in 1..62. */
static inline int32_t nsnt_q_mul(int32_t a, int32_t b, uint16_t shift)
{
    return nsnt_q_round_shift((int64_t)a * (int64_t)b, shift);
}

/* Returns num 2^shift / den rounded to nearest, saturated; den == 0
 * saturates with the sign of num (0 for 0 / 0). shift in 0..30. */
int32_t nsnt_q_div(int32_t num, int32_t den, uint16_t shift);

/* As nsnt_q_div for 64-bit operands: num 2^shift / den, exact for any
 * |den| < 2^47. */
int32_t nsnt_q_div64(int64_t num, int64_t den, uint16_t shift);

/* Returns floor(sqrt(v)) of an unsigned 64-bit integer. */
uint32_t nsnt_q_isqrt64(uint64_t v);

/* Returns sqrt(x) in Q16.16 for x in Q16.16 (0 for x <= 0). */
nsnt_q16_t nsnt_q16_sqrt(nsnt_q16_t x);

/* Returns an angle [rad, Q8.24] as a fraction of a turn (modulo one turn). */
nsnt_turn_t nsnt_q24_to_turns(nsnt_q24_t angle_rad);

/* Writes sin and cos (Q8.24) of the angle turns. */
void nsnt_q_sincos_turns(nsnt_turn_t turns, nsnt_q24_t *sin_out, nsnt_q24_t *cos_out);

/* Writes sin and cos (Q8.24) of angle_rad (Q8.24, any value of the format). */
void nsnt_q_sincos(nsnt_q24_t angle_rad, nsnt_q24_t *sin_out, nsnt_q24_t *cos_out);

/* Returns sin(x)/x (Q8.24) of x [rad, Q8.24], 1 at x = 0. */
nsnt_q24_t nsnt_q_sinc(nsnt_q24_t x_rad);

/* Writes atan2(y, x) [rad, Q8.24] in (-pi, pi] and, when magnitude is not
 * NULL, sqrt(x^2 + y^2) in the format of x and y (saturated), of two values
 * of one format: one division min/max, then a polynomial each for the
 * angle and the magnitude (docs/fixed-point.md). atan2(0, 0) = 0. */
void nsnt_q_polar(int32_t y, int32_t x, nsnt_q24_t *angle_rad, int32_t *magnitude);

/* Returns angle shifted by whole turns to lie within pi of near (Q8.24), saturated. */
nsnt_q24_t nsnt_q24_unwrap_near(nsnt_q24_t angle_rad, nsnt_q24_t near_rad);

/* Boundary conversions. A float to Q rounds to nearest and saturates; NaN
 * gives 0 (the caller checks finiteness first). */
nsnt_q16_t nsnt_q16_from_float(float x);
nsnt_q24_t nsnt_q24_from_float(float x);
float nsnt_q16_to_float(nsnt_q16_t x);
float nsnt_q24_to_float(nsnt_q24_t x);
/* Returns 1 when x is neither NaN nor infinite, from its bit pattern. */
int16_t nsnt_q_float_finite(float x);
/* Returns 1 when |x| is below the format's bound (x converts unsaturated). */
int16_t nsnt_q16_holds(float x);
int16_t nsnt_q24_holds(float x);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_FIXED_QMATH_H */
