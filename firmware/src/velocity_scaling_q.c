/* velocity_scaling_q.c - wheel kinematics and the Velocity Scaling Block in fixed point. */
#include "nsnt/fixed/velocity_scaling_q.h"

#include <stddef.h>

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
    nsnt_q16_t s = (nsnt_q16_t)NSNT_Q16_ONE;
    out.saturated = (int16_t)(nsnt_q_saturated(w.right_radps) || nsnt_q_saturated(w.left_radps));
    if (w_max > 0) {
        const nsnt_q16_t sr = nsnt_q_div(nsnt_q_abs(w.right_radps), w_max, 16u);
        const nsnt_q16_t sl = nsnt_q_div(nsnt_q_abs(w.left_radps), w_max, 16u);
        s = (sr > s) ? sr : s;
        s = (sl > s) ? sl : s;
        out.saturated = (int16_t)(out.saturated || nsnt_q_saturated(s));
    }
    out.scale = s;
    out.u0s.omega_radps = nsnt_q_div(u0.omega_radps, s, 16u);
    out.u0s.v_mps = nsnt_q_div(u0.v_mps, s, 16u);
    out.wheels.right_radps = nsnt_q_div(w.right_radps, s, 16u);
    out.wheels.left_radps = nsnt_q_div(w.left_radps, s, 16u);
    return out;
}
