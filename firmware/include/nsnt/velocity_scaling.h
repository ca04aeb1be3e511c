/*
 * nsnt/velocity_scaling.h - the Velocity Scaling Block (Michalek & Kozlowski)
 * in series with the cascade, and the tractor's wheel kinematics.
 *
 * omega_R = (v0 + omega0 b/2)/r, omega_L = (v0 - omega0 b/2)/r,
 * s = max(1, |omega_R|/omega_m, |omega_L|/omega_m), u0s = u0/s.
 * Every u_i is linear in u0, so dividing u0 by s keeps every segment's
 * curvature omega_i/v_i: the vehicle slows down along the same paths.
 */
#ifndef NSNT_VELOCITY_SCALING_H
#define NSNT_VELOCITY_SCALING_H

#include "nsnt/types.h"
#include "nsnt/vehicle.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Wheel angular speeds of the tractor. */
typedef struct {
    float right_radps; /* [rad/s], positive drives the vehicle forward */
    float left_radps;  /* [rad/s] */
} nsnt_wheel_speeds_t;

typedef struct {
    nsnt_twist_t u0s;           /* scaled tractor command u0/s */
    nsnt_wheel_speeds_t wheels; /* wheel speeds that realise u0s */
    float scale;                /* s >= 1; exactly 1 when no wheel exceeds omega_m */
} nsnt_scaled_command_t;

/* The tractor's constants for one period, derived once from its geometry
 * (nsnt_tractor_coeffs_init) so that a period multiplies instead of dividing. */
typedef struct {
    float half_track_m;          /* b / 2 [m] */
    float inv_radius_pm;         /* 1 / r [1/m] */
    float half_radius_m;         /* r / 2 [m] */
    float radius_over_track;     /* r / b */
    float inv_max_wheel_speed_s; /* 1 / omega_m [s/rad]; 0 when omega_m == 0 (no scaling) */
} nsnt_tractor_coeffs_t;

/* Fills k from a tractor that passed nsnt_tractor_check. */
void nsnt_tractor_coeffs_init(const nsnt_tractor_t *tractor, nsnt_tractor_coeffs_t *k);

/* Returns the wheel speeds that realise tractor velocity u0. */
nsnt_wheel_speeds_t nsnt_wheels_from_twist(const nsnt_tractor_t *tractor, nsnt_twist_t u0);

/* Returns the tractor velocity the wheel speeds produce (inverse of the above). */
nsnt_twist_t nsnt_twist_from_wheels(const nsnt_tractor_t *tractor, nsnt_wheel_speeds_t wheels);

/* Returns u0 scaled so that no wheel exceeds omega_m (off when omega_m == 0:
 * the ideal SIL only; a vehicle's configuration needs omega_m > 0,
 * nsnt_tractor_check_limited). When |omega_wheel| / omega_m overflows float,
 * scale is +inf and u0s, wheels are zeros (or NaN) that are no command: the
 * caller checks scale (nsnt_controller_compute reports NSNT_ERR_SCALE_OVERFLOW). */
nsnt_scaled_command_t nsnt_velocity_scale(const nsnt_tractor_t *tractor, nsnt_twist_t u0);

/* nsnt_twist_from_wheels with the tractor's constants k. */
nsnt_twist_t nsnt_twist_from_wheels_k(const nsnt_tractor_coeffs_t *k, nsnt_wheel_speeds_t wheels);

/* nsnt_velocity_scale with the tractor's constants k. */
nsnt_scaled_command_t nsnt_velocity_scale_k(const nsnt_tractor_coeffs_t *k, nsnt_twist_t u0);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_VELOCITY_SCALING_H */
