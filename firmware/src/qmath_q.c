/* qmath_q.c - saturating fixed-point arithmetic, square root and trigonometry
 * of the fixed core, in integers only (formats: nsnt/fixed/qmath.h). */
#include "nsnt/fixed/qmath.h"

#include <stddef.h>

int32_t nsnt_q_div64(int64_t num, int64_t den, uint16_t shift)
{
    /* Long division in two parts, so that num 2^shift never overflows:
     * the whole quotient, then the remainder (|rem| < |den| < 2^47)
     * scaled by 2^shift. */
    const int16_t negative = (int16_t)((num < 0) != (den < 0));
    const uint64_t n = (num < 0) ? (uint64_t)(-num) : (uint64_t)num;
    const uint64_t d = (den < 0) ? (uint64_t)(-den) : (uint64_t)den;
    uint64_t whole;
    uint64_t rem;
    uint64_t frac;
    if (d == 0u) {
        return (n == 0u) ? 0 : (negative ? -(int32_t)NSNT_Q_MAX : (int32_t)NSNT_Q_MAX);
    }
    whole = n / d;
    rem = n - whole * d;
    if (whole > ((uint64_t)NSNT_Q_MAX >> shift)) {
        return negative ? -(int32_t)NSNT_Q_MAX : (int32_t)NSNT_Q_MAX;
    }
    frac = ((rem << shift) + (d >> 1u)) / d; /* rounded to nearest */
    {
        const int64_t q = (int64_t)((whole << shift) + frac);
        return nsnt_q_sat(negative ? -q : q);
    }
}

int32_t nsnt_q_div(int32_t num, int32_t den, uint16_t shift)
{
    const uint32_t n = (num < 0) ? 0u - (uint32_t)num : (uint32_t)num;
    const uint32_t d = (den < 0) ? 0u - (uint32_t)den : (uint32_t)den;
    if (d != 0u && n < ((uint32_t)1u << (31u - shift))) {
        /* num 2^shift < 2^31 and d / 2 < 2^31: the division in 32 bits,
         * the same rounding as the long division below. */
        const uint32_t q = ((n << shift) + (d >> 1u)) / d;
        return ((num < 0) != (den < 0)) ? -(int32_t)q : (int32_t)q;
    }
    return nsnt_q_div64((int64_t)num, (int64_t)den, shift);
}

uint32_t nsnt_q_isqrt64(uint64_t v)
{
    /* Bit by bit, from the highest even power of two down. */
    uint64_t rem = v;
    uint64_t root = 0u;
    uint64_t bit = (uint64_t)1u << 62u;
    while (bit > rem) {
        bit >>= 2u;
    }
    while (bit != 0u) {
        if (rem >= root + bit) {
            rem -= root + bit;
            root = (root >> 1u) + bit;
        } else {
            root >>= 1u;
        }
        bit >>= 2u;
    }
    return (uint32_t)root;
}

nsnt_q16_t nsnt_q16_sqrt(nsnt_q16_t x)
{
    uint64_t v;
    uint32_t r;
    if (x <= 0) {
        return 0;
    }
    /* sqrt(x 2^-16) 2^16 = sqrt(x 2^16); rounded to nearest. */
    v = (uint64_t)x << 16u;
    r = nsnt_q_isqrt64(v);
    if (v - (uint64_t)r * (uint64_t)r > (uint64_t)r) {
        ++r;
    }
    return (nsnt_q16_t)r;
}

/* 2^8 / (2 pi) in Q6.26: Q8.24 radians to turns of 2^32. */
#define Q24_RAD_TO_TURNS_Q26 2734261102LL

nsnt_turn_t nsnt_q24_to_turns(nsnt_q24_t angle_rad)
{
    /* |angle| < 2^31 and the factor < 2^32: the product fits 63 bits. The
     * conversion to 32 unsigned bits keeps the fraction of a turn (modulo
     * 2^32 by the C rules). */
    return (nsnt_turn_t)(uint64_t)nsnt_q_round_shift64((int64_t)angle_rad * Q24_RAD_TO_TURNS_Q26, 26u);
}

/* pi in Q2.30, as a 64-bit constant (it exceeds 2^31), and pi / 2. */
#define PI_Q30      3373259426LL
#define HALF_PI_Q30 1686629713LL
/* pi in Q3.29: a fraction of a quarter turn (2^30) to radians in Q0.31. */
#define PI_Q29 1686629713LL

/* Returns a b 2^-31 of two Q0.31 values (or a b 2^-30 of Q2.30 ones with
 * shift 30), rounded to nearest (ties up): one 32 x 32 -> 64-bit product.
 * |a b| < 2^62, so the product plus 2^62 is not negative and is shifted
 * unsigned (no shift of a negative value), the offset taken off after. */
static int32_t mul_q(int32_t a, int32_t b, uint16_t shift)
{
    const uint64_t biased =
        (uint64_t)((int64_t)a * (int64_t)b) + ((uint64_t)1u << 62u) + ((uint64_t)1u << (shift - 1u));
    return (int32_t)((int64_t)(biased >> shift) - ((int64_t)1 << (62u - shift)));
}

/* sin x = x + x^3 (S3 + S5 x^2 + S7 x^4) and cos x - 1 = x^2 (C2 + C4 x^2 +
 * C6 x^4 + C8 x^6) on x in [-pi/4, pi/4]: polynomials in x^2
 * interpolated at the Chebyshev nodes (near the Taylor coefficients -1/6,
 * 1/120, ...), within 1e-8 of sin and cos with the rounding, Q0.31. */
#define S3 ((int32_t)-357913898)
#define S5 ((int32_t)17894441)
#define S7 ((int32_t)-420647)
#define C2 ((int32_t)-1073741823)
#define C4 ((int32_t)89478451)
#define C6 ((int32_t)-2982337)
#define C8 ((int32_t)52536)
/* The Taylor coefficients of sinc for |x| < 0.5 (-1/3!, 1/5!, -1/7!), Q0.31. */
#define SINC3 ((int32_t)-357913941)
#define SINC5 ((int32_t)17895697)
#define SINC7 ((int32_t)-426088)

/* Returns x 2^-7 rounded to nearest (ties up) for |x| <= 2^31 - 2^6: x +
 * 2^31 + 2^6 in 32 unsigned bits is not negative and does not wrap, and
 * is shifted unsigned, the offset 2^24 taken off after. */
static nsnt_q24_t q31_to_q24(int32_t x)
{
    return (nsnt_q24_t)(((uint32_t)x + 0x80000040u) >> 7u) - (nsnt_q24_t)0x1000000;
}

void nsnt_q_sincos_turns(nsnt_turn_t turns, nsnt_q24_t *sin_out, nsnt_q24_t *cos_out)
{
    /* Octant reduction: shifted by 1/8 turn, the top two bits are the
     * quadrant k and the rest, less 1/8 turn, the offset x in [-pi/4, pi/4)
     * from k quarter turns. There the polynomials above, in Q0.31 with
     * 32-bit operands. */
    const uint32_t shifted = turns + 0x20000000u;
    const uint32_t quadrant = shifted >> 30u;
    const int32_t r = (int32_t)(shifted & 0x3FFFFFFFu) - (int32_t)0x20000000; /* |r| <= 2^29 */
    const int32_t x = (int32_t)(((int64_t)r * PI_Q29) / ((int64_t)1 << 29));  /* r pi / 2^31 rad, Q0.31 */
    const int32_t x2 = mul_q(x, x, 31u);
    const int32_t s = x + mul_q(mul_q(x, x2, 31u), S3 + mul_q(x2, S5 + mul_q(x2, S7, 31u), 31u), 31u);
    const int32_t c_less_1 = mul_q(x2, C2 + mul_q(x2, C4 + mul_q(x2, C6 + mul_q(x2, C8, 31u), 31u), 31u), 31u);
    const nsnt_q24_t s24 = q31_to_q24(s);
    const nsnt_q24_t c24 = (nsnt_q24_t)NSNT_Q24_ONE + q31_to_q24(c_less_1);
    switch (quadrant) {
    case 0u:
        *sin_out = s24;
        *cos_out = c24;
        break;
    case 1u:
        *sin_out = c24;
        *cos_out = -s24;
        break;
    case 2u:
        *sin_out = -s24;
        *cos_out = -c24;
        break;
    default:
        *sin_out = -c24;
        *cos_out = s24;
        break;
    }
}

void nsnt_q_sincos(nsnt_q24_t angle_rad, nsnt_q24_t *sin_out, nsnt_q24_t *cos_out)
{
    nsnt_q_sincos_turns(nsnt_q24_to_turns(angle_rad), sin_out, cos_out);
}

nsnt_q24_t nsnt_q_sinc(nsnt_q24_t x_rad)
{
    if (x_rad < (NSNT_Q24_ONE / 2) && x_rad > -(NSNT_Q24_ONE / 2)) {
        /* |x| < 0.5: 1 - x^2/6 + x^4/120 - x^6/5040 (next term < 1.1e-8),
         * x in Q0.31, the sum less its 1. */
        const int32_t x = x_rad * 128;
        const int32_t x2 = mul_q(x, x, 31u);
        const int32_t less_1 = mul_q(x2, SINC3 + mul_q(x2, SINC5 + mul_q(x2, SINC7, 31u), 31u), 31u);
        return (nsnt_q24_t)NSNT_Q24_ONE + (nsnt_q24_t)nsnt_q_round_shift64(less_1, 7u);
    }
    {
        nsnt_q24_t s;
        nsnt_q24_t c;
        nsnt_q_sincos(x_rad, &s, &c);
        return nsnt_q_div(s, x_rad, 24u);
    }
}

/* atan(t) = t P(t^2) on t in [0, 1]: P of degree 9, interpolated at the
 * Chebyshev nodes (within 4e-9 of atan, rounding included), Q2.30. */
static const int32_t atan_p_q30[10] = {1073741821L, -357913329L, 214727698L, -153115757L, 117385123L,
                                       -89654489L,  61299444L,   -32590067L, 11261028L,   -1826617L};

/* sqrt(1 + s) on s in [0, 1]: degree 8, the same way (relative error
 * below 6e-9), Q2.30. */
static const int32_t hypot_p_q30[9] = {1073741829L, 536870126L, -134196226L, 66877229L, -40653483L,
                                       25129501L,   -13170364L, 4709207L,    -807571L};

/* Returns p(s) by Horner's rule, s and the coefficients in Q2.30. */
static int32_t horner_q30(const int32_t *p, uint16_t degree, int32_t s)
{
    int32_t acc = p[degree];
    uint16_t k = degree;
    while (k > 0u) {
        --k;
        acc = p[k] + mul_q(s, acc, 30u);
    }
    return acc;
}

void nsnt_q_polar(int32_t y, int32_t x, nsnt_q24_t *angle_rad, int32_t *magnitude)
{
    /* Reduced to the first octant: t = min / max of |x|, |y| in [0, 1],
     * one division, then the polynomials; the octant restores the angle. */
    const uint32_t ax = (x < 0) ? 0u - (uint32_t)x : (uint32_t)x;
    const uint32_t ay = (y < 0) ? 0u - (uint32_t)y : (uint32_t)y;
    const uint32_t hi = (ay > ax) ? ay : ax;
    const uint32_t lo = (ay > ax) ? ax : ay;
    int32_t t;
    int32_t s;
    int64_t a;
    if (hi == 0u) {
        *angle_rad = 0;
        if (magnitude != NULL) {
            *magnitude = 0;
        }
        return;
    }
    t = (int32_t)((((uint64_t)lo << 30u) + (hi >> 1u)) / hi); /* Q2.30, <= 2^30 */
    s = mul_q(t, t, 30u);
    a = nsnt_q_round_shift64((int64_t)t * horner_q30(atan_p_q30, 9u, s), 30u); /* [0, pi/4] */
    if (ay > ax) {
        a = HALF_PI_Q30 - a;
    }
    if (x < 0) {
        a = PI_Q30 - a;
    }
    if (y < 0) {
        a = -a;
    }
    *angle_rad = nsnt_q_round_shift(a, 6u);
    if (magnitude != NULL) {
        /* max sqrt(1 + t^2): hi < 2^32 times a factor < 2^31. */
        *magnitude = nsnt_q_sat((int64_t)nsnt_q_round_shift64(
            (int64_t)((uint64_t)hi * (uint64_t)(uint32_t)horner_q30(hypot_p_q30, 8u, s)), 30u));
    }
}

nsnt_q24_t nsnt_q24_unwrap_near(nsnt_q24_t angle_rad, nsnt_q24_t near_rad)
{
    /* turns = floor((near - angle + pi) / 2 pi), a floor division. */
    const int64_t d = (int64_t)near_rad - (int64_t)angle_rad + NSNT_Q24_PI;
    int64_t turns;
    if (d >= 0 && d < NSNT_Q24_TWO_PI) {
        return angle_rad; /* already within pi of near: no division */
    }
    turns = d / NSNT_Q24_TWO_PI;
    if (d < 0 && turns * NSNT_Q24_TWO_PI != d) {
        --turns;
    }
    return nsnt_q_sat((int64_t)angle_rad + turns * NSNT_Q24_TWO_PI);
}

/* The boundary: float in and out, at init and at a period's entry and
 * exit. The conversions work on the IEEE-754 single bit pattern (sign, 8
 * exponent bits biased by 127, 23 mantissa bits) with integer operations,
 * so that a part without an FPU calls no soft-float routine. */

/* A float and its bit pattern (reading the member not last written is
 * defined in C99 TC3, 6.5.2.3: the bytes reinterpreted); a union instead of
 * memcpy, which a freestanding build does not expand inline. */
typedef union {
    float f;
    uint32_t bits;
} float_pun_t;

static uint32_t float_bits(float x)
{
    float_pun_t p;
    p.f = x;
    return p.bits;
}

/* The largest magnitude below 2^31 a float holds, 2^31 - 2^7: at shift 7
 * (the mantissa times 2^7), the mantissa 2^24 - 1 reaches it. */
#define MANT_ALL_ONES 0xFFFFFFu

/* Returns the shift that makes the mantissa (with its hidden 1) the value
 * x 2^frac_bits: mant 2^shift. */
static int32_t value_shift(uint32_t bits, uint16_t frac_bits)
{
    return (int32_t)((bits >> 23u) & 0xFFu) - 150 + (int32_t)frac_bits;
}

int16_t nsnt_q_float_finite(float x)
{
    return (int16_t)(((float_bits(x) >> 23u) & 0xFFu) != 0xFFu);
}

/* Returns x 2^frac_bits rounded to nearest (ties away from zero), saturated
 * at and beyond 2^31 - 2^7; NaN gives 0. */
static int32_t from_float(float x, uint16_t frac_bits)
{
    const uint32_t bits = float_bits(x);
    const uint32_t biased = (bits >> 23u) & 0xFFu;
    const uint32_t mant = (bits & 0x7FFFFFu) | 0x800000u;
    const int32_t shift = value_shift(bits, frac_bits);
    int32_t mag;
    if (biased == 0xFFu && (bits & 0x7FFFFFu) != 0u) {
        return 0; /* NaN */
    }
    if (biased == 0u || shift < -24) {
        mag = 0; /* zero, subnormal, or below half an LSB */
    } else if (shift > 7 || (shift == 7 && mant == MANT_ALL_ONES)) {
        mag = (int32_t)NSNT_Q_MAX; /* infinite, or at or beyond the bound */
    } else if (shift >= 0) {
        mag = (int32_t)(mant << (uint32_t)shift);
    } else {
        const uint32_t right = (uint32_t)(-shift);
        mag = (int32_t)((mant + ((uint32_t)1u << (right - 1u))) >> right);
    }
    return ((bits >> 31u) != 0u) ? -mag : mag;
}

/* Returns 1 when |x| 2^frac_bits is below 2^31 - 2^7 (finite, unsaturated). */
static int16_t holds(float x, uint16_t frac_bits)
{
    const uint32_t bits = float_bits(x);
    const uint32_t biased = (bits >> 23u) & 0xFFu;
    const int32_t shift = value_shift(bits, frac_bits);
    if (biased == 0u) {
        return 1;
    }
    return (int16_t)(biased != 0xFFu &&
                     (shift < 7 || (shift == 7 && ((bits & 0x7FFFFFu) | 0x800000u) != MANT_ALL_ONES)));
}

/* Returns (float)x 2^-frac_bits, bit for bit: the magnitude rounded to 24
 * significant bits, to nearest, ties to even, as the int to float
 * conversion rounds; the scaling by 2^-frac_bits is exact. */
static float to_float(int32_t x, uint16_t frac_bits)
{
    uint32_t mag = (x < 0) ? 0u - (uint32_t)x : (uint32_t)x;
    uint32_t top = 0u; /* the index of the highest set bit */
    uint32_t bits;
    float_pun_t p;
    if (mag == 0u) {
        return 0.0f;
    }
    if (mag >= ((uint32_t)0x10000u << top)) {
        top += 16u;
    }
    if (mag >= ((uint32_t)0x100u << top)) {
        top += 8u;
    }
    if (mag >= ((uint32_t)0x10u << top)) {
        top += 4u;
    }
    if (mag >= ((uint32_t)0x4u << top)) {
        top += 2u;
    }
    if (mag >= ((uint32_t)0x2u << top)) {
        top += 1u;
    }
    if (top > 23u) {
        const uint32_t drop = top - 23u;
        const uint32_t rest = mag & (((uint32_t)1u << drop) - 1u);
        const uint32_t half = (uint32_t)1u << (drop - 1u);
        mag >>= drop;
        if (rest > half || (rest == half && (mag & 1u) != 0u)) {
            ++mag;
            if (mag == 0x1000000u) {
                mag >>= 1u;
                ++top;
            }
        }
    } else {
        mag <<= 23u - top;
    }
    bits = ((top + 127u - (uint32_t)frac_bits) << 23u) | (mag & 0x7FFFFFu);
    if (x < 0) {
        bits |= 0x80000000u;
    }
    p.bits = bits;
    return p.f;
}

nsnt_q16_t nsnt_q16_from_float(float x)
{
    return from_float(x, 16u);
}

nsnt_q24_t nsnt_q24_from_float(float x)
{
    return from_float(x, 24u);
}

float nsnt_q16_to_float(nsnt_q16_t x)
{
    return to_float(x, 16u);
}

float nsnt_q24_to_float(nsnt_q24_t x)
{
    return to_float(x, 24u);
}

int16_t nsnt_q16_holds(float x)
{
    return holds(x, 16u);
}

int16_t nsnt_q24_holds(float x)
{
    return holds(x, 24u);
}
