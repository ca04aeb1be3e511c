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
    /* Below |x| = 0.5 the series 1 - x^2/3! + x^4/5! - x^6/7! + x^8/9!
     * (next term x^10/11! < 2.5e-11) is exact to float precision and needs
     * no sin_x: a sine formed from a difference of angles (the outer loop's
     * e_theta) carries an absolute error near 1e-7 that sin_x / x would
     * turn into a relative error of 1e-7 / |x|. Above it sin_x / x loses
     * nothing. Avoids 0/0 at e_theta = 0 in Phi^S. */
    const float x2 = x * x;
    if (x2 < 0.25f) {
        return 1.0f + x2 * (-1.0f / 6.0f + x2 * (1.0f / 120.0f + x2 * (-1.0f / 5040.0f + x2 * (1.0f / 362880.0f))));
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
