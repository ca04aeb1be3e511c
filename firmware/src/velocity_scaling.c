/* velocity_scaling.c - wheel kinematics and the Velocity Scaling Block. */
#include "nsnt/velocity_scaling.h"

#include "nsnt/mathf.h"

void nsnt_tractor_coeffs_init(const nsnt_tractor_t *tractor, nsnt_tractor_coeffs_t *k)
{
    const float w_max = tractor->max_wheel_speed_radps;
    k->half_track_m = 0.5f * tractor->track_width_m;
    k->inv_radius_pm = 1.0f / tractor->wheel_radius_m;
    k->half_radius_m = 0.5f * tractor->wheel_radius_m;
    k->radius_over_track = tractor->wheel_radius_m / tractor->track_width_m;
    k->inv_max_wheel_speed_s = (w_max > 0.0f) ? 1.0f / w_max : 0.0f;
}

static nsnt_wheel_speeds_t wheels_from_twist(const nsnt_tractor_coeffs_t *k, nsnt_twist_t u0)
{
    nsnt_wheel_speeds_t w;
    w.right_radps = (u0.v_mps + u0.omega_radps * k->half_track_m) * k->inv_radius_pm;
    w.left_radps = (u0.v_mps - u0.omega_radps * k->half_track_m) * k->inv_radius_pm;
    return w;
}

nsnt_wheel_speeds_t nsnt_wheels_from_twist(const nsnt_tractor_t *tractor, nsnt_twist_t u0)
{
    nsnt_tractor_coeffs_t k;
    nsnt_tractor_coeffs_init(tractor, &k);
    return wheels_from_twist(&k, u0);
}

nsnt_twist_t nsnt_twist_from_wheels_k(const nsnt_tractor_coeffs_t *k, nsnt_wheel_speeds_t wheels)
{
    nsnt_twist_t u;
    u.v_mps = k->half_radius_m * (wheels.right_radps + wheels.left_radps);
    u.omega_radps = k->radius_over_track * (wheels.right_radps - wheels.left_radps);
    return u;
}

nsnt_twist_t nsnt_twist_from_wheels(const nsnt_tractor_t *tractor, nsnt_wheel_speeds_t wheels)
{
    nsnt_tractor_coeffs_t k;
    nsnt_tractor_coeffs_init(tractor, &k);
    return nsnt_twist_from_wheels_k(&k, wheels);
}

nsnt_scaled_command_t nsnt_velocity_scale_k(const nsnt_tractor_coeffs_t *k, nsnt_twist_t u0)
{
    nsnt_scaled_command_t out;
    const nsnt_wheel_speeds_t w = wheels_from_twist(k, u0);
    float s = 1.0f;
    float inv_s;
    if (k->inv_max_wheel_speed_s > 0.0f) {
        /* A NaN ratio leaves s as it is, as fmaxf would. */
        const float sr = nsnt_fabsf(w.right_radps) * k->inv_max_wheel_speed_s;
        const float sl = nsnt_fabsf(w.left_radps) * k->inv_max_wheel_speed_s;
        if (sr > s) {
            s = sr;
        }
        if (sl > s) {
            s = sl;
        }
    }
    inv_s = 1.0f / s; /* exactly 1 when nothing is scaled */
    out.scale = s;
    out.u0s.omega_radps = u0.omega_radps * inv_s;
    out.u0s.v_mps = u0.v_mps * inv_s;
    /* Scale the wheel speeds too rather than recompute them: the command
     * and the wheel setpoints are then the same numbers scaled once. */
    out.wheels.right_radps = w.right_radps * inv_s;
    out.wheels.left_radps = w.left_radps * inv_s;
    return out;
}

nsnt_scaled_command_t nsnt_velocity_scale(const nsnt_tractor_t *tractor, nsnt_twist_t u0)
{
    nsnt_tractor_coeffs_t k;
    nsnt_tractor_coeffs_init(tractor, &k);
    return nsnt_velocity_scale_k(&k, u0);
}
