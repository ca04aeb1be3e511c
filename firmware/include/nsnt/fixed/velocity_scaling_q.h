/*
 * nsnt/fixed/velocity_scaling_q.h - wheel kinematics and the Velocity
 * Scaling Block in fixed point, twin of nsnt/velocity_scaling.h. Wheel
 * speeds and the scale s in Q16.16.
 */
#ifndef NSNT_FIXED_VELOCITY_SCALING_Q_H
#define NSNT_FIXED_VELOCITY_SCALING_Q_H

#include <stdint.h>

#include "nsnt/fixed/types_q.h"
#include "nsnt/status.h"
#include "nsnt/vehicle.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    nsnt_q24_t half_track_m;          /* b / 2 [m], Q8.24 */
    nsnt_q16_t inv_radius_pm;         /* 1 / r [1/m], Q16.16 */
    nsnt_q24_t half_radius_m;         /* r / 2 [m], Q8.24 */
    nsnt_q16_t radius_per_track;      /* r / b [-], Q16.16 */
    nsnt_q16_t max_wheel_speed_radps; /* omega_m, Q16.16; 0: no scaling */
} nsnt_tractor_q_t;

typedef struct {
    nsnt_q16_t right_radps; /* Q16.16 */
    nsnt_q16_t left_radps;  /* Q16.16 */
} nsnt_wheel_speeds_q_t;

typedef struct {
    nsnt_twist_q_t u0s;           /* u0 / s */
    nsnt_wheel_speeds_q_t wheels; /* wheel speeds of u0s */
    nsnt_q16_t scale;             /* s >= 1, Q16.16 */
    int16_t saturated;            /* 1: a wheel speed or s saturated: no usable command */
} nsnt_scaled_command_q_t;

/* Converts a checked tractor (nsnt_tractor_check). Returns NSNT_ERR_Q_RANGE
 * when r, b, 1/r, r/b or omega_m does not fit its format. Boundary. */
nsnt_check_t nsnt_tractor_to_q(const nsnt_tractor_t *tractor, nsnt_tractor_q_t *out);

/* Returns the wheel speeds of u0 (saturated). */
nsnt_wheel_speeds_q_t nsnt_wheels_from_twist_q(const nsnt_tractor_q_t *tractor, nsnt_twist_q_t u0);

/* Returns the tractor velocity of the wheel speeds. */
nsnt_twist_q_t nsnt_twist_from_wheels_q(const nsnt_tractor_q_t *tractor, nsnt_wheel_speeds_q_t wheels);

/* Returns u0 scaled so that no wheel exceeds omega_m, like nsnt_velocity_scale. */
nsnt_scaled_command_q_t nsnt_velocity_scale_q(const nsnt_tractor_q_t *tractor, nsnt_twist_q_t u0);

/* As nsnt_velocity_scale_q for u0 as the cascade leaves it (wide, beyond
 * Q16.16's range when its exponent is not 0): the command is scaled before
 * it is narrowed, so a u0 of any size gives the wheel-limited command of
 * the float twin; the scale s saturates at 32768 (its format), the command
 * does not. saturated only when the wheels cannot be formed (no wheel
 * limit, or a wheel beyond Q16.16 at 20 bits of u0). */
nsnt_scaled_command_q_t nsnt_velocity_scale_wide_q(const nsnt_tractor_q_t *tractor, const nsnt_twist_wide_q_t *u0);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_FIXED_VELOCITY_SCALING_Q_H */
