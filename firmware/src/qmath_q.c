/* qmath_q.c - saturating fixed-point arithmetic, square root and trigonometry
 * of the fixed core, in integers only (formats: nsnt/fixed/qmath.h). */
#include "nsnt/fixed/qmath.h"

#include <stddef.h>

#include "nsnt/mathf.h"

int32_t nsnt_q_sat(int64_t v)
{
    if (v > (int64_t)NSNT_Q_MAX) {
        return (int32_t)NSNT_Q_MAX;
    }
    if (v < -(int64_t)NSNT_Q_MAX) {
        return -(int32_t)NSNT_Q_MAX;
    }
    return (int32_t)v;
}

int16_t nsnt_q_saturated(int32_t x)
{
    return (int16_t)(x >= (int32_t)NSNT_Q_MAX || x <= -(int32_t)NSNT_Q_MAX);
}

int32_t nsnt_q_add(int32_t a, int32_t b)
{
    return nsnt_q_sat((int64_t)a + (int64_t)b);
}

int32_t nsnt_q_sub(int32_t a, int32_t b)
{
    return nsnt_q_sat((int64_t)a - (int64_t)b);
}

int32_t nsnt_q_abs(int32_t a)
{
    return nsnt_q_sat((a < 0) ? -(int64_t)a : (int64_t)a);
}

/* Returns v 2^-shift rounded to nearest, ties away from zero, in 64 bits.
 * The magnitude is shifted, so the rounding is symmetric and no negative
 * value is shifted. */
static int64_t round_shift64(int64_t v, uint16_t shift)
{
    const uint64_t half = (uint64_t)1u << (shift - 1u);
    if (v < 0) {
        return -(int64_t)(((uint64_t)(-v) + half) >> shift);
    }
    return (int64_t)(((uint64_t)v + half) >> shift);
}

int32_t nsnt_q_round_shift(int64_t v, uint16_t shift)
{
    return nsnt_q_sat(round_shift64(v, shift));
}

int32_t nsnt_q_mul(int32_t a, int32_t b, uint16_t shift)
{
    return nsnt_q_sat(round_shift64((int64_t)a * (int64_t)b, shift));
}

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
    return (nsnt_turn_t)(uint64_t)round_shift64((int64_t)angle_rad * Q24_RAD_TO_TURNS_Q26, 26u);
}

/* pi in Q2.30, as a 64-bit constant (it exceeds 2^31). */
#define PI_Q30     3373259426LL
#define TWO_PI_Q30 6746518852LL

/* Taylor coefficients in Q2.30 (1/k! with its sign). */
#define S3      (-178956971LL)
#define S5      8947849LL
#define S7      (-213044LL)
#define S9      2959LL
#define C2      (-536870912LL)
#define C4      44739243LL
#define C6      (-1491308LL)
#define C8      26631LL
#define C10     (-296LL)
#define ONE_Q30 1073741824LL

/* Returns a b 2^-30 of two Q2.30 values, rounded. */
static int64_t mul_q30(int64_t a, int64_t b)
{
    return round_shift64(a * b, 30u);
}

void nsnt_q_sincos_turns(nsnt_turn_t turns, nsnt_q24_t *sin_out, nsnt_q24_t *cos_out)
{
    /* Octant reduction: shifted by 1/8 turn, the top two bits are the
     * quadrant k and the rest, less 1/8 turn, the offset x in [-pi/4, pi/4)
     * from k quarter turns. There the Taylor series to x^9 (sin) and x^10
     * (cos) is exact to 2e-9, below the Q8.24 rounding. */
    const uint32_t shifted = turns + 0x20000000u;
    const uint32_t quadrant = shifted >> 30u;
    const int64_t r = (int64_t)(shifted & 0x3FFFFFFFu) - 0x20000000LL;
    const int64_t x = round_shift64(r * PI_Q30, 31u); /* r pi / 2^31 rad in Q2.30 */
    const int64_t x2 = mul_q30(x, x);
    const int64_t s = x + mul_q30(mul_q30(x, x2), S3 + mul_q30(x2, S5 + mul_q30(x2, S7 + mul_q30(x2, S9))));
    const int64_t c =
        ONE_Q30 + mul_q30(x2, C2 + mul_q30(x2, C4 + mul_q30(x2, C6 + mul_q30(x2, C8 + mul_q30(x2, C10)))));
    int64_t sn;
    int64_t cs;
    switch (quadrant) {
    case 0u:
        sn = s;
        cs = c;
        break;
    case 1u:
        sn = c;
        cs = -s;
        break;
    case 2u:
        sn = -s;
        cs = -c;
        break;
    default:
        sn = -c;
        cs = s;
        break;
    }
    *sin_out = nsnt_q_round_shift(sn, 6u);
    *cos_out = nsnt_q_round_shift(cs, 6u);
}

void nsnt_q_sincos(nsnt_q24_t angle_rad, nsnt_q24_t *sin_out, nsnt_q24_t *cos_out)
{
    nsnt_q_sincos_turns(nsnt_q24_to_turns(angle_rad), sin_out, cos_out);
}

nsnt_q24_t nsnt_q_sinc(nsnt_q24_t x_rad)
{
    if (x_rad < (NSNT_Q24_ONE / 2) && x_rad > -(NSNT_Q24_ONE / 2)) {
        /* |x| < 0.5: 1 - x^2/6 + x^4/120 - x^6/5040 (next term < 1.1e-8), in Q2.30. */
        const int64_t x = (int64_t)x_rad * 64;
        const int64_t x2 = mul_q30(x, x);
        return nsnt_q_round_shift(ONE_Q30 + mul_q30(x2, S3 + mul_q30(x2, S5 + mul_q30(x2, S7))), 6u);
    }
    {
        nsnt_q24_t s;
        nsnt_q24_t c;
        nsnt_q_sincos(x_rad, &s, &c);
        return nsnt_q_div(s, x_rad, 24u);
    }
}

/* atan(2^-i) in Q2.30, i = 0..30. */
static const int32_t cordic_atan_q30[31] = {
    843314857, 497837829, 263043837, 133525159, 67021687, 33543516, 16775851, 8388437, 4194283, 2097149, 1048576,
    524288,    262144,    131072,    65536,     32768,    16384,    8192,     4096,    2048,    1024,    512,
    256,       128,       64,        32,        16,       8,        4,        2,       1};

/* 1 / prod sqrt(1 + 2^-2i), i = 0..30: the CORDIC gain's inverse, Q2.30. */
#define CORDIC_INV_GAIN_Q30 652032874LL

/* Inputs are scaled up to at least 2^40 before the iterations: the angle's
 * resolution is that of y over x, and 2^40 keeps it far below 2^-30. */
#define CORDIC_NORM_LOG2 40u

void nsnt_q_polar(int32_t y, int32_t x, nsnt_q24_t *angle_rad, int32_t *magnitude)
{
    int64_t X = (int64_t)x;
    int64_t Y = (int64_t)y;
    int64_t z = 0;
    uint16_t norm = 0u;
    uint16_t i;
    if (x == 0 && y == 0) {
        *angle_rad = 0;
        if (magnitude != NULL) {
            *magnitude = 0;
        }
        return;
    }
    if (X < 0) {
        /* Rotate by pi into the right half-plane, where CORDIC converges. */
        X = -X;
        Y = -Y;
        z = (y >= 0) ? PI_Q30 : -PI_Q30;
    }
    while (((X < 0) ? -X : X) < ((int64_t)1 << CORDIC_NORM_LOG2) &&
           ((Y < 0) ? -Y : Y) < ((int64_t)1 << CORDIC_NORM_LOG2)) {
        X *= 2;
        Y *= 2;
        ++norm;
    }
    /* Vectoring: rotate (X, Y) onto the positive x axis by +-atan(2^-i),
     * summing the rotations. |X|, |Y| < 2^42 throughout (gain 1.65). */
    for (i = 0u; i < 31u; ++i) {
        const int64_t dx = Y / ((int64_t)1 << i);
        const int64_t dy = X / ((int64_t)1 << i);
        if (Y > 0) {
            X += dx;
            Y -= dy;
            z += cordic_atan_q30[i];
        } else {
            X -= dx;
            Y += dy;
            z -= cordic_atan_q30[i];
        }
    }
    if (z > PI_Q30) {
        z -= TWO_PI_Q30;
    } else if (z <= -PI_Q30) {
        z += TWO_PI_Q30;
    }
    *angle_rad = nsnt_q_round_shift(z, 6u);
    if (magnitude != NULL) {
        /* X now holds the magnitude times the gain, times 2^norm. */
        const int64_t m = round_shift64(X, 12u) * CORDIC_INV_GAIN_Q30; /* X < 2^43: 2^31 x 2^30 */
        *magnitude = nsnt_q_round_shift(m, (uint16_t)(18u + norm));
    }
}

nsnt_q24_t nsnt_q24_unwrap_near(nsnt_q24_t angle_rad, nsnt_q24_t near_rad)
{
    /* turns = floor((near - angle + pi) / 2 pi), a floor division. */
    const int64_t d = (int64_t)near_rad - (int64_t)angle_rad + NSNT_Q24_PI;
    int64_t turns = d / NSNT_Q24_TWO_PI;
    if (d < 0 && turns * NSNT_Q24_TWO_PI != d) {
        --turns;
    }
    return nsnt_q_sat((int64_t)angle_rad + turns * NSNT_Q24_TWO_PI);
}

/* The boundary: float in and out, at init and at a period's entry and exit. */

/* The largest float below 2^31. */
#define Q_FLOAT_BOUND 2147483520.0f

static int32_t from_scaled_float(float v)
{
    if (!nsnt_isfinite(v) && !(v > 0.0f) && !(v < 0.0f)) {
        return 0; /* NaN */
    }
    if (v >= Q_FLOAT_BOUND) {
        return (int32_t)NSNT_Q_MAX;
    }
    if (v <= -Q_FLOAT_BOUND) {
        return -(int32_t)NSNT_Q_MAX;
    }
    return (int32_t)((v >= 0.0f) ? (v + 0.5f) : (v - 0.5f));
}

nsnt_q16_t nsnt_q16_from_float(float x)
{
    return from_scaled_float(x * 65536.0f);
}

nsnt_q24_t nsnt_q24_from_float(float x)
{
    return from_scaled_float(x * 16777216.0f);
}

float nsnt_q16_to_float(nsnt_q16_t x)
{
    return (float)x * (1.0f / 65536.0f);
}

float nsnt_q24_to_float(nsnt_q24_t x)
{
    return (float)x * (1.0f / 16777216.0f);
}

int16_t nsnt_q16_holds(float x)
{
    const float v = x * 65536.0f;
    return (int16_t)(v < Q_FLOAT_BOUND && v > -Q_FLOAT_BOUND);
}

int16_t nsnt_q24_holds(float x)
{
    const float v = x * 16777216.0f;
    return (int16_t)(v < Q_FLOAT_BOUND && v > -Q_FLOAT_BOUND);
}
