/* mathf.c - single-precision helpers. */
#include "nsnt/mathf.h"

#include <math.h>

#include "nsnt/trig.h"

float nsnt_sincf(float x)
{
    return nsnt_sinc_given_sin(x, nsnt_sincosf(x).sine);
}

float nsnt_sinc_given_sin(float x, float sin_x)
{
    /* Below |x| = 1e-2 the series 1 - x^2/6 + x^4/120 is exact to float
     * precision (next term x^6/5040 < 2e-16); above it sinf(x)/x loses
     * nothing. Avoids 0/0 at e_theta = 0 in Phi^S. */
    const float x2 = x * x;
    if (x2 < 1.0e-4f) {
        return 1.0f - x2 * (1.0f / 6.0f) + x2 * x2 * (1.0f / 120.0f);
    }
    return sin_x / x;
}

float nsnt_floorf(float x)
{
    /* Within 2^23 a float converts to a 32-bit integer exactly when whole;
     * the truncation toward zero is one too high for a negative fraction. */
    float whole;
    if (!(nsnt_fabsf(x) < 8388608.0f)) {
        return floorf(x); /* already whole, or NaN */
    }
    whole = (float)(int32_t)x;
    return (whole > x) ? whole - 1.0f : whole;
}

float nsnt_unwrap_near(float angle_rad, float near_rad)
{
    const float turns = nsnt_floorf((near_rad - angle_rad + NSNT_PI_F) * (1.0f / NSNT_TWO_PI_F));
    return angle_rad + turns * NSNT_TWO_PI_F;
}
