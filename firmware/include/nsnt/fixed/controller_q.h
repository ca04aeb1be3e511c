/*
 * nsnt/fixed/controller_q.h - one evaluation of the control law in fixed
 * point, twin of nsnt/controller.h: reference -> guidance error -> Phi ->
 * cascade -> velocity scaling -> wheel speeds, with the same statuses and
 * faults, plus NSNT_ERR_Q_SATURATED (a zero command and
 * NSNT_FAULT_NONFINITE_CMD) when a stage saturated.
 *
 * The configuration is converted once (nsnt_controller_cfg_to_q); the
 * period's inputs and outputs cross the float boundary in the control task
 * (nsnt_controller_input_to_q, nsnt_controller_out_q_to_telemetry).
 */
#ifndef NSNT_FIXED_CONTROLLER_Q_H
#define NSNT_FIXED_CONTROLLER_Q_H

#include <stdint.h>

#include "nsnt/controller.h"
#include "nsnt/fixed/kinematics_q.h"
#include "nsnt/fixed/outer_loop_q.h"
#include "nsnt/fixed/reference_q.h"
#include "nsnt/fixed/velocity_scaling_q.h"
#include "nsnt/telemetry.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    nsnt_chain_q_t model;
    nsnt_tractor_q_t tractor;
    nsnt_outer_loop_q_t outer;
    nsnt_q24_t joint_limit_rad[NSNT_MAX_TRAILERS]; /* Q8.24; 0: no limit */
} nsnt_controller_cfg_q_t;

typedef struct {
    nsnt_q24_t beta_rad[NSNT_MAX_TRAILERS]; /* Q8.24 */
    nsnt_pose_q_t q_N;
    int16_t finite; /* 0: a reading was missing or not finite (the float twin's NaN) */
} nsnt_controller_input_q_t;

typedef struct {
    nsnt_ref_sample_q_t ref;
    nsnt_guidance_error_q_t e_N;
    nsnt_twist_q24_t phi; /* Q8.24 */
    nsnt_twist_q_t u0_raw;
    nsnt_twist_q_t u0_cmd;
    nsnt_q16_t scale;
    nsnt_wheel_speeds_q_t wheels;
    uint16_t jackknife_joints;
    uint16_t faults;
    nsnt_status_t status;
} nsnt_controller_out_q_t;

/* Converts a configuration that passed nsnt_controller_cfg_check. Returns
 * NSNT_ERR_Q_RANGE naming the part (the trailer where there is one) that
 * the formats cannot hold. Boundary: float in. */
nsnt_check_t nsnt_controller_cfg_to_q(const nsnt_controller_cfg_t *cfg, nsnt_controller_cfg_q_t *out);

/* Converts one period's float inputs (boundary): saturating, finite = 0
 * when any is not finite. */
void nsnt_controller_input_to_q(uint16_t n_trailers, const float *beta_rad, const nsnt_pose_t *q_N,
                                nsnt_controller_input_q_t *out);

/* Computes one control period at period step into out, like
 * nsnt_controller_compute_step (every field set; the command zero on any
 * error). */
nsnt_status_t nsnt_controller_compute_step_q(const nsnt_controller_cfg_q_t *cfg, nsnt_ref_gen_q_t *gen, uint32_t step,
                                             const nsnt_controller_input_q_t *in, nsnt_controller_out_q_t *out);

/* Fills the telemetry record from a period's result (boundary: float out):
 * what nsnt_controller_compute_step writes, t_s = step dt_s, the joint
 * angles as measured (beta_rad) and the pose used. */
void nsnt_controller_out_q_to_telemetry(const nsnt_controller_out_q_t *out, uint32_t step, float dt_s,
                                        uint16_t n_trailers, const float *beta_rad, const nsnt_pose_q_t *q_N,
                                        nsnt_telemetry_t *tm);

/* Converts a pose to float and back (boundary). */
nsnt_pose_t nsnt_pose_from_q(const nsnt_pose_q_t *p);
nsnt_pose_q_t nsnt_pose_to_q(const nsnt_pose_t *p);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_FIXED_CONTROLLER_Q_H */
