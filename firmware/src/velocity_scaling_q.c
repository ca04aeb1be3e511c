/* velocity_scaling_q.c - wheel kinematics and the Velocity Scaling Block in fixed point. */
#include "nsnt/fixed/velocity_scaling_q.h"

#include <stddef.h>

#include "nsnt/fixed/kinematics_q.h"

nsnt_check_t nsnt_tractor_to_q(const nsnt_tractor_t *tractor, nsnt_tractor_q_t *out)
{
    const float half_track_m = 0.5f * tractor->track_width_m;
    const float inv_r = 1.0f / tractor->wheel_radius_m;
    const float half_r = 0.5f * tractor->wheel_radius_m;
    const float r_per_b = tractor->wheel_radius_m / tractor->track_width_m;
    if (!nsnt_q24_holds(half_track_m) || !nsnt_q16_holds(inv_r) || !nsnt_q24_holds(half_r) ||
        !nsnt_q16_holds(r_per_b) || !nsnt_q16_holds(tractor->max_wheel_speed_radps) ||
        nsnt_q24_from_float(half_track_m) == 0 || nsnt_q24_from_float(half_r) == 0 ||
        nsnt_q16_from_float(r_per_b) == 0 ||
        (tractor->max_wheel_speed_radps > 0.0f && nsnt_q16_from_float(tractor->max_wheel_speed_radps) == 0)) {
        return nsnt_check_make(NSNT_ERR_Q_RANGE, 0u, NSNT_WARN_NONE);
    }
    out->half_track_m = nsnt_q24_from_float(half_track_m);
    out->inv_radius_pm = nsnt_q16_from_float(inv_r);
    out->half_radius_m = nsnt_q24_from_float(half_r);
    out->radius_per_track = nsnt_q16_from_float(r_per_b);
    out->max_wheel_speed_radps = nsnt_q16_from_float(tractor->max_wheel_speed_radps);
    return nsnt_check_make(NSNT_OK, 0u, NSNT_WARN_NONE);
}

nsnt_wheel_speeds_q_t nsnt_wheels_from_twist_q(const nsnt_tractor_q_t *tractor, nsnt_twist_q_t u0)
{
    /* (v +- omega b/2) / r: the rim speed in 64 bits (Q16 x Q24 = Q40), times 1/r. */
    const int64_t turn_q40 = (int64_t)u0.omega_radps * tractor->half_track_m;
    const int64_t v_q40 = (int64_t)u0.v_mps * NSNT_Q24_ONE;
    const nsnt_q16_t right_mps = nsnt_q_round_shift(v_q40 + turn_q40, 24u);
    const nsnt_q16_t left_mps = nsnt_q_round_shift(v_q40 - turn_q40, 24u);
    nsnt_wheel_speeds_q_t w;
    w.right_radps = nsnt_q_mul(right_mps, tractor->inv_radius_pm, 16u);
    w.left_radps = nsnt_q_mul(left_mps, tractor->inv_radius_pm, 16u);
    /* A rim speed at the bound keeps it through the product. */
    if (nsnt_q_saturated(right_mps)) {
        w.right_radps = right_mps;
    }
    if (nsnt_q_saturated(left_mps)) {
        w.left_radps = left_mps;
    }
    return w;
}

nsnt_twist_q_t nsnt_twist_from_wheels_q(const nsnt_tractor_q_t *tractor, nsnt_wheel_speeds_q_t wheels)
{
    const int64_t sum = (int64_t)wheels.right_radps + wheels.left_radps;
    const int64_t diff = (int64_t)wheels.right_radps - wheels.left_radps;
    nsnt_twist_q_t u;
    u.v_mps = nsnt_q_round_shift(sum * tractor->half_radius_m, 24u);
    u.omega_radps = nsnt_q_round_shift(diff * tractor->radius_per_track, 16u);
    return u;
}

nsnt_scaled_command_q_t nsnt_velocity_scale_q(const nsnt_tractor_q_t *tractor, nsnt_twist_q_t u0)
{
    nsnt_scaled_command_q_t out;
    const nsnt_wheel_speeds_q_t w = nsnt_wheels_from_twist_q(tractor, u0);
    const nsnt_q16_t w_max = tractor->max_wheel_speed_radps;
    const nsnt_q16_t right = nsnt_q_abs(w.right_radps);
    const nsnt_q16_t left = nsnt_q_abs(w.left_radps);
    const nsnt_q16_t peak = (right > left) ? right : left;
    out.saturated = (int16_t)(nsnt_q_saturated(w.right_radps) || nsnt_q_saturated(w.left_radps));
    out.scale = (nsnt_q16_t)NSNT_Q16_ONE;
    out.u0s = u0;
    out.wheels = w;
    if (w_max > 0 && peak > w_max) {
        /* s = max(1, |w| / omega_m): only a wheel beyond its limit divides
         * (below it s is 1, and u0 / 1 is u0). */
        const nsnt_q16_t s = nsnt_q_div(peak, w_max, 16u);
        out.saturated = (int16_t)(out.saturated || nsnt_q_saturated(s));
        out.scale = s;
        out.u0s.omega_radps = nsnt_q_div(u0.omega_radps, s, 16u);
        out.u0s.v_mps = nsnt_q_div(u0.v_mps, s, 16u);
        out.wheels.right_radps = nsnt_q_div(w.right_radps, s, 16u);
        out.wheels.left_radps = nsnt_q_div(w.left_radps, s, 16u);
    }
    return out;
}

/* Returns 1 when v 2^up (v >= 0) is at most limit (>= 0). */
static int16_t at_most(int32_t v, uint16_t up, int32_t limit)
{
    return (int16_t)(up < 31u && v <= (limit >> up));
}

nsnt_scaled_command_q_t nsnt_velocity_scale_wide_q(const nsnt_tractor_q_t *tractor, const nsnt_twist_wide_q_t *u0)
{
    nsnt_scaled_command_q_t out;
    const nsnt_q16_t w_max = tractor->max_wheel_speed_radps;
    uint16_t drop = 22u;
    nsnt_twist_q_t m;
    nsnt_wheel_speeds_q_t w;
    nsnt_q16_t peak;
    uint16_t up;
    if (u0->exp2 == 0u) {
        out = nsnt_velocity_scale_q(tractor, nsnt_twist_narrow_q(u0));
        if (!out.saturated) {
            return out;
        }
    }
    /* Beyond Q16.16 (a pair halved in the cascade, or a wheel speed beyond
     * the format before the division by s): mantissas m
     * below 2^24, read as Q16.16, are u0 2^-up; the wheels are linear in
     * u0 and the scaled command u0 omega_m / max|w| is a ratio in which
     * 2^up cancels. A wheel mantissa at the bound drops 4 bits more. */
    for (;;) {
        m.omega_radps = nsnt_q_round_shift(u0->omega_radps, drop);
        m.v_mps = nsnt_q_round_shift(u0->v_mps, drop);
        w = nsnt_wheels_from_twist_q(tractor, m);
        if ((!nsnt_q_saturated(w.right_radps) && !nsnt_q_saturated(w.left_radps)) || drop >= 42u) {
            break;
        }
        drop = (uint16_t)(drop + 4u);
    }
    up = (uint16_t)(drop + u0->exp2 - 16u); /* u0 = m 2^up, both in Q16.16 */
    {
        const nsnt_q16_t right = nsnt_q_abs(w.right_radps);
        const nsnt_q16_t left = nsnt_q_abs(w.left_radps);
        peak = (right > left) ? right : left;
    }
    if (w_max > 0 && at_most(peak, up, w_max)) {
        /* No wheel beyond its limit: u0 unscaled, as far as Q16.16 holds it. */
        return nsnt_velocity_scale_q(tractor, nsnt_twist_narrow_q(u0));
    }
    out.saturated =
        (int16_t)(w_max <= 0 || peak == 0 || nsnt_q_saturated(w.right_radps) || nsnt_q_saturated(w.left_radps));
    if (out.saturated) {
        const nsnt_twist_q_t zero = {0, 0};
        const nsnt_wheel_speeds_q_t still = {0, 0};
        out.u0s = zero;
        out.wheels = still;
        out.scale = (nsnt_q16_t)NSNT_Q_MAX;
        return out;
    }
    out.u0s.omega_radps = nsnt_q_div64((int64_t)m.omega_radps * w_max, peak, 0u);
    out.u0s.v_mps = nsnt_q_div64((int64_t)m.v_mps * w_max, peak, 0u);
    out.wheels.right_radps = nsnt_q_div64((int64_t)w.right_radps * w_max, peak, 0u);
    out.wheels.left_radps = nsnt_q_div64((int64_t)w.left_radps * w_max, peak, 0u);
    /* s = max|w| / omega_m = peak 2^up / omega_m, saturated at the Q16.16
     * bound (32768): the scaled command does not depend on it. */
    {
        const nsnt_q16_t s0 = nsnt_q_div(peak, w_max, 16u);
        out.scale = (up < 31u && s0 <= ((int32_t)NSNT_Q_MAX >> up)) ? (nsnt_q16_t)(s0 * ((int32_t)1 << up))
                                                                    : (nsnt_q16_t)NSNT_Q_MAX;
    }
    return out;
}
