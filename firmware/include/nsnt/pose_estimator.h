/*
 * nsnt/pose_estimator.h - the guidance pose estimate: a 100 Hz predictor
 * (odometry through the trailer chain) fused with delayed camera poses.
 *
 * Prediction (paper eq. 2-3): u0 from the measured wheel speeds, u_N = J_N
 * ... J_1 u0 at the measured joint angles, q_N integrated over the period.
 * The forward product of J is well conditioned (it contracts), so encoder
 * quantisation drifts the estimate slowly; the camera removes the drift.
 *
 * Fusion: a complementary filter with latency compensation. Every predicted
 * pose is kept for NSNT_EST_HISTORY periods. A camera pose taken at t_c is
 * compared with the estimate interpolated at t_c (not with the estimate now,
 * which has moved on by the latency); a fraction K of the innovation corrects
 * the pose at t_c, and that correction is carried forward to now as a rigid
 * transform of every later pose, so odometry since t_c is kept. A gate that
 * widens with the time since the last accepted fix rejects outliers. See
 * docs/estimator.md for why this and not an EKF.
 *
 * Re-acquisition: a wrong estimate (an outlier taken as the first fix, drift
 * through a long dark spell) puts every later, correct sample outside the
 * gate for ever. Outliers are rare and mutually inconsistent; correct samples
 * agree with each other. So a gated-out sample is kept as a candidate, and
 * the next gated-out one is compared with it carried forward by the odometry
 * between their capture times, against the gate of that interval; when
 * reacquire_fixes consecutive gated-out samples agree so, the estimate
 * restarts from the newest, moved rigidly with its whole history.
 */
#ifndef NSNT_POSE_ESTIMATOR_H
#define NSNT_POSE_ESTIMATOR_H

#include <stdint.h>

#include "nsnt/kinematics.h"
#include "nsnt/status.h"
#include "nsnt/trig.h"
#include "nsnt/types.h"
#include "nsnt/vehicle.h"
#include "nsnt/velocity_scaling.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Predicted poses kept for latency compensation: 64 periods = 0.64 s at
 * 100 Hz, the oldest camera sample that can still be fused. */
#ifndef NSNT_EST_HISTORY
#define NSNT_EST_HISTORY 64
#endif

/* The most consecutive agreeing gated-out samples a re-acquisition may be
 * configured to wait for: 40 s of a 25 Hz camera, far beyond any silence
 * timeout worth having. */
#define NSNT_EST_REACQUIRE_MAX 1000u

typedef struct {
    nsnt_chain_t chain;         /* geometry for prediction: the best-known TRUE vehicle,
                                    not the controller's deliberately altered model (eq. 29) */
    nsnt_tractor_t tractor;     /* wheel radius and track width */
    float gain_position;        /* K_p in (0, 1]: share of a position innovation applied */
    float gain_heading;         /* K_theta in (0, 1] */
    float gate_position_m;      /* position innovation gate right after a fix [m] */
    float gate_heading_rad;     /* heading innovation gate right after a fix [rad] */
    float gate_growth_mps;      /* gate widening per second without a fix [m/s] (bound on drift) */
    float silence_timeout_s;    /* no accepted fix for longer than this: camera silent */
    uint16_t reacquire_fixes;   /* K: after K consecutive gated-out samples that agree among themselves
                                   the estimate restarts from the newest; 0: never (the gate alone);
                                   1 is refused (it would accept every outlier), at most
                                   NSNT_EST_REACQUIRE_MAX */
    int16_t compensate_latency; /* 1: fuse at the capture time (normal); 0: as if taken now */
    uint32_t period_us;         /* the least a prediction adds to the silence [us]: the control task
                                   sets its period (nsnt_control_task_use_estimator); 0: the clock's
                                   advance alone */
} nsnt_estimator_cfg_t;

typedef enum {
    NSNT_FUSE_ACCEPTED = 0, /* innovation inside the gate: applied */
    NSNT_FUSE_FIRST_FIX,    /* the first sample: the estimate starts from it */
    NSNT_FUSE_GATED,        /* outlier: innovation outside the gate, ignored */
    NSNT_FUSE_TOO_OLD,      /* taken before the oldest kept pose, ignored */
    NSNT_FUSE_FROM_FUTURE,  /* stamped after the newest prediction, ignored */
    NSNT_FUSE_BAD_SAMPLE,   /* not finite, ignored */
    NSNT_FUSE_REACQUIRED    /* outside the gate, but the reacquire_fixes-th consecutive one to agree
                               with the one before: the estimate restarts from it */
} nsnt_fuse_result_t;

typedef struct {
    uint32_t t_us; /* time of the pose [us], HAL clock */
    nsnt_pose_t pose;
} nsnt_stamped_pose_t;

typedef struct {
    nsnt_estimator_cfg_t cfg;
    nsnt_chain_coeffs_t chain_k;                   /* constants of cfg.chain, derived at init */
    nsnt_tractor_coeffs_t tractor_k;               /* constants of cfg.tractor, derived at init */
    nsnt_stamped_pose_t history[NSNT_EST_HISTORY]; /* ring of predicted (and corrected) poses */
    uint16_t newest;                               /* index of the newest entry (the current estimate) */
    uint16_t count;                                /* entries in use */
    uint32_t quiet_us;             /* since the capture of the last accepted camera sample (before the first
                           fix: since init), up to the newest prediction [us]; counted from the
                           advances of the predictions, never from a difference of distant stamps,
                           so a wrapping or stepping clock cannot hide a silence; saturates */
    int16_t has_fix;               /* 0 until the first camera sample */
    uint32_t accepted;             /* camera samples applied (first fix and re-acquisitions included) */
    uint32_t rejected;             /* camera samples ignored (gate, age, non-finite) */
    nsnt_stamped_pose_t candidate; /* the newest gated-out sample, its heading continued near the estimate's */
    nsnt_pose_t candidate_at;      /* the estimate at the candidate's capture time */
    uint16_t agreeing;             /* consecutive gated-out samples agreeing, the candidate the newest;
                                      0: no candidate (after init, a fix, an accepted sample) */
    uint32_t reacquired;           /* restarts from agreeing gated-out samples (NSNT_FUSE_REACQUIRED) */
} nsnt_estimator_t;

/* Returns NSNT_ERR_ESTIMATOR for gains outside (0, 1], non-positive gates or
 * timeout, reacquire_fixes of 1 or above NSNT_EST_REACQUIRE_MAX, and the
 * chain/tractor checks otherwise. */
nsnt_check_t nsnt_estimator_check(const nsnt_estimator_cfg_t *cfg);

/* Resets the estimator at time t_us, with no fix yet, and derives the
 * constants of its chain and tractor (a later change of est->cfg.chain or
 * est->cfg.tractor needs a new init). */
void nsnt_estimator_init(nsnt_estimator_t *est, const nsnt_estimator_cfg_t *cfg, uint32_t t_us);

/* Advances the estimate to t_us with the wheel speeds measured over the
 * period that just ended and the joint angles measured now. Before the first
 * fix only the time advances. Returns NSNT_ERR_SENSOR (estimate unchanged but
 * re-stamped) for a non-finite input or a t_us before the newest prediction.
 * The predictor checks its own output: a pose that is not finite (an absurd
 * but finite odometry sample overflows it) is not kept; the estimate drops
 * its fix, keeps the last finite pose, starts again from the next camera
 * sample (NSNT_FUSE_FIRST_FIX) and this returns NSNT_ERR_ESTIMATE_NONFINITE. */
nsnt_status_t nsnt_estimator_predict(nsnt_estimator_t *est, uint32_t t_us, nsnt_wheel_speeds_t wheels,
                                     const float *beta_rad);

/* nsnt_estimator_predict given the sine and cosine of each joint angle,
 * beta_sc[i-1] for beta_rad[i-1], computed once per period and shared with
 * the controller's cascade. */
nsnt_status_t nsnt_estimator_predict_sc(nsnt_estimator_t *est, uint32_t t_us, nsnt_wheel_speeds_t wheels,
                                        const float *beta_rad, const nsnt_sincos_t *beta_sc);

/* Fuses one camera pose z taken at capture_us (see the header comment):
 * NSNT_FUSE_ACCEPTED, NSNT_FUSE_REACQUIRED and NSNT_FUSE_FIRST_FIX apply it,
 * the others ignore it. */
nsnt_fuse_result_t nsnt_estimator_fuse(nsnt_estimator_t *est, const nsnt_pose_t *z, uint32_t capture_us);

/* Shifts every heading of the estimate by the multiple of 2 pi that brings
 * the current one within pi of near_rad. The camera reports wrapped
 * headings; after the first fix the control task aligns the estimate with
 * the (continuous) reference heading, so that e_theta starts within pi. */
void nsnt_estimator_align_heading(nsnt_estimator_t *est, float near_rad);

/* Returns the current estimate of q_N. */
nsnt_pose_t nsnt_estimator_pose(const nsnt_estimator_t *est);

/* Returns 1 when there is a fix. */
int16_t nsnt_estimator_has_fix(const nsnt_estimator_t *est);

/* Returns 1 when no camera sample was accepted within silence_timeout_s before now_us
 * (before the first fix: since init). The silence is quiet_us (the advances of
 * the predictions) plus the time from the newest prediction to now_us when
 * that is ahead of it: a clock that steps back or forward by any amount,
 * 2^31 us and more included, can make the silence come sooner, never later. */
int16_t nsnt_estimator_silent(const nsnt_estimator_t *est, uint32_t now_us);

/* Moves every time stamp of the estimate by one amount so that the newest
 * prediction is stamped newest_us, keeping the poses, quiet_us and the
 * spacing of the history: after the HAL clock stepped (the control task's
 * clock check), the next prediction then spans one period of the new clock
 * instead of the step, and camera samples stamped by the new clock are
 * fused at the right place. */
void nsnt_estimator_rebase(nsnt_estimator_t *est, uint32_t newest_us);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_POSE_ESTIMATOR_H */
