/*
 * nsnt/fixed/pose_estimator_q.h - the guidance pose estimate in fixed point,
 * twin of nsnt/pose_estimator.h: the same predictor (odometry through the
 * chain, midpoint heading), the same latency-compensated complementary
 * filter with its widening gate, the same re-acquisition from agreeing
 * gated-out samples, the same silence bookkeeping in integer microseconds. Poses as nsnt_pose_q_t (Q8.24), gains in Q8.24, the
 * position gate in Q8.24 and its growth in Q16.16.
 */
#ifndef NSNT_FIXED_POSE_ESTIMATOR_Q_H
#define NSNT_FIXED_POSE_ESTIMATOR_Q_H

#include <stdint.h>

#include "nsnt/fixed/kinematics_q.h"
#include "nsnt/fixed/velocity_scaling_q.h"
#include "nsnt/pose_estimator.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The longest prediction step [us] (4.2 s): a longer clock advance is
 * integrated as this long, which keeps v dt in 64 bits. The control task's
 * clock check faults any advance beyond 1.5 periods long before. */
#define NSNT_EST_Q_MAX_STEP_US 4194304L

typedef struct {
    nsnt_chain_q_t chain;
    nsnt_tractor_q_t tractor;
    nsnt_q24_t gain_position;    /* K_p, Q8.24 */
    nsnt_q24_t gain_heading;     /* K_theta, Q8.24 */
    nsnt_q24_t gate_position_m;  /* Q8.24 */
    nsnt_q24_t gate_heading_rad; /* Q8.24 */
    nsnt_q16_t gate_growth_mps;  /* Q16.16 */
    uint32_t silence_timeout_us; /* [us] */
    uint16_t reacquire_fixes;    /* as nsnt_estimator_cfg_t.reacquire_fixes */
    int16_t compensate_latency;
    uint32_t period_us;
} nsnt_estimator_cfg_q_t;

typedef struct {
    uint32_t t_us;
    nsnt_pose_q_t pose;
} nsnt_stamped_pose_q_t;

typedef struct {
    nsnt_estimator_cfg_q_t cfg;
    nsnt_stamped_pose_q_t history[NSNT_EST_HISTORY];
    uint16_t newest;
    uint16_t count;
    uint32_t quiet_us; /* as nsnt_estimator_t.quiet_us */
    int16_t has_fix;
    uint32_t accepted;
    uint32_t rejected;
    nsnt_stamped_pose_q_t candidate; /* as nsnt_estimator_t.candidate */
    nsnt_pose_q_t candidate_at;
    uint16_t agreeing;
    uint32_t reacquired;
} nsnt_estimator_q_t;

/* Converts a configuration that passed nsnt_estimator_check. Returns
 * NSNT_ERR_Q_RANGE (naming the trailer for the chain) for a value the
 * formats cannot hold, a silence timeout of 4294 s or more included. Boundary. */
nsnt_check_t nsnt_estimator_cfg_to_q(const nsnt_estimator_cfg_t *cfg, nsnt_estimator_cfg_q_t *out);

/* As nsnt_estimator_init. */
void nsnt_estimator_init_q(nsnt_estimator_q_t *est, const nsnt_estimator_cfg_q_t *cfg, uint32_t t_us);

/* As nsnt_estimator_predict; finite = 0 stands for a non-finite wheel speed
 * or joint angle (the boundary's test). A prediction that saturates is the
 * float twin's non-finite one (NSNT_ERR_ESTIMATE_NONFINITE). */
nsnt_status_t nsnt_estimator_predict_q(nsnt_estimator_q_t *est, uint32_t t_us, nsnt_wheel_speeds_q_t wheels,
                                       const nsnt_q24_t *beta_rad, int16_t finite);

/* As nsnt_estimator_fuse; finite = 0 for a non-finite sample. */
nsnt_fuse_result_t nsnt_estimator_fuse_q(nsnt_estimator_q_t *est, const nsnt_pose_q_t *z, uint32_t capture_us,
                                         int16_t finite);

/* As nsnt_estimator_align_heading. */
void nsnt_estimator_align_heading_q(nsnt_estimator_q_t *est, nsnt_q24_t near_rad);

/* As nsnt_estimator_pose, nsnt_estimator_has_fix, nsnt_estimator_silent, nsnt_estimator_rebase. */
nsnt_pose_q_t nsnt_estimator_pose_q(const nsnt_estimator_q_t *est);
int16_t nsnt_estimator_has_fix_q(const nsnt_estimator_q_t *est);
int16_t nsnt_estimator_silent_q(const nsnt_estimator_q_t *est, uint32_t now_us);
void nsnt_estimator_rebase_q(nsnt_estimator_q_t *est, uint32_t newest_us);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_FIXED_POSE_ESTIMATOR_Q_H */
