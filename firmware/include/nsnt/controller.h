/*
 * nsnt/controller.h - one evaluation of the whole control law, free of I/O:
 * reference -> guidance error -> Phi (outer loop) -> cascade (eq. 20/29) ->
 * velocity scaling -> wheel speeds. The 100 Hz task (control_task.h) wraps it
 * with the HAL; tests and the simulator may call it directly.
 */
#ifndef NSNT_CONTROLLER_H
#define NSNT_CONTROLLER_H

#include <stdint.h>

#include "nsnt/kinematics.h"
#include "nsnt/outer_loop.h"
#include "nsnt/reference.h"
#include "nsnt/status.h"
#include "nsnt/telemetry.h"
#include "nsnt/trig.h"
#include "nsnt/types.h"
#include "nsnt/vehicle.h"
#include "nsnt/velocity_scaling.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Everything the controller is configured with. */
typedef struct {
    nsnt_chain_t model;          /* the controller's belief of the chain (eq. 29) */
    nsnt_tractor_t tractor;      /* wheel radius, track width, omega_m */
    nsnt_outer_loop_cfg_t outer; /* which Phi, and its gains */
    nsnt_ref_cfg_t reference;    /* guidance reference */
    float rate_hz;               /* control rate (paper: 100 Hz) */
    /* Joint limit of trailer i+1 [rad]: a measured |beta| at or beyond it is
     * NSNT_FAULT_JOINT_LIMIT (a controlled stop, the fault policy). The stop
     * begins at the limit itself, so set it below the mechanical stop by
     * what the joint turns during the stop ramp. 0: no limit; else in (0, pi]. */
    float joint_limit_rad[NSNT_MAX_TRAILERS];
} nsnt_controller_cfg_t;

/* Returns the first error over model, tractor, outer loop, reference, rate
 * and joint limits (NSNT_ERR_JOINT_LIMIT_CFG naming the trailer); warnings
 * of all parts are or-ed together. */
nsnt_check_t nsnt_controller_cfg_check(const nsnt_controller_cfg_t *cfg);

/* The constants a period of the controller uses, derived once from its
 * configuration (nsnt_controller_coeffs_init): the model's ratios of
 * J^_i^-1 and the tractor's reciprocals. */
typedef struct {
    nsnt_chain_coeffs_t model;
    nsnt_tractor_coeffs_t tractor;
} nsnt_controller_coeffs_t;

/* Fills k from a configuration that passed nsnt_controller_cfg_check. */
void nsnt_controller_coeffs_init(const nsnt_controller_cfg_t *cfg, nsnt_controller_coeffs_t *k);

/* What one control period measures. */
typedef struct {
    float beta_rad[NSNT_MAX_TRAILERS]; /* measured joint angles beta_1..beta_N [rad] */
    nsnt_pose_t q_N;                   /* guidance pose estimate */
} nsnt_controller_input_t;

/* Sets the command part of tm to a standstill: u0 zero, scale 1, wheels
 * zero, no jackknife predicted. */
void nsnt_controller_command_zero(nsnt_telemetry_t *tm);

/* Computes one control period at time t_s into tm (every field set, the
 * command always finite). On a non-finite input, a reference that breaks
 * C2, or a command the scaling block cannot make finite (non-finite, or a
 * scale that overflows: NSNT_ERR_SCALE_OVERFLOW) the command is zero and
 * tm->status and tm->faults say why. A joint at its limit keeps the
 * command (the fast loop ramps it down) and returns NSNT_ERR_JOINT_LIMIT
 * with NSNT_FAULT_JOINT_LIMIT. gen carries the reference heading from one
 * period to the next. */
nsnt_status_t nsnt_controller_compute(const nsnt_controller_cfg_t *cfg, nsnt_ref_gen_t *gen, float t_s,
                                      const nsnt_controller_input_t *in, nsnt_telemetry_t *tm);

/* nsnt_controller_compute at period step, t = step / rate: the reference
 * from nsnt_ref_sample_step (gen needs nsnt_ref_set_rate), whose phase keeps
 * its precision over any run time. What the control task calls. */
nsnt_status_t nsnt_controller_compute_step(const nsnt_controller_cfg_t *cfg, nsnt_ref_gen_t *gen, uint32_t step,
                                           const nsnt_controller_input_t *in, nsnt_telemetry_t *tm);

/* nsnt_controller_compute_step with the constants k of cfg
 * (nsnt_controller_coeffs_init) and the sine and cosine of each measured
 * joint angle, beta_sc[i-1] for in->beta_rad[i-1], computed once per period
 * and shared with the predictor. */
nsnt_status_t nsnt_controller_compute_step_sc(const nsnt_controller_cfg_t *cfg, const nsnt_controller_coeffs_t *k,
                                              nsnt_ref_gen_t *gen, uint32_t step, const nsnt_controller_input_t *in,
                                              const nsnt_sincos_t *beta_sc, nsnt_telemetry_t *tm);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_CONTROLLER_H */
