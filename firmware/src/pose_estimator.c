/* pose_estimator.c - odometry predictor through the trailer chain, fused with
 * delayed camera poses by a latency-compensated complementary filter. */
#include "nsnt/pose_estimator.h"

#include <stddef.h>

#include "nsnt/kinematics.h"
#include "nsnt/mathf.h"

static int16_t in_unit_interval(float k)
{
    return (int16_t)(nsnt_isfinite(k) && k > 0.0f && k <= 1.0f);
}

static int16_t positive(float x)
{
    return (int16_t)(nsnt_isfinite(x) && x > 0.0f);
}

nsnt_check_t nsnt_estimator_check(const nsnt_estimator_cfg_t *cfg)
{
    nsnt_check_t c;
    if (cfg == NULL) {
        return nsnt_check_make(NSNT_ERR_NULL, 0u, NSNT_WARN_NONE);
    }
    c = nsnt_chain_check(&cfg->chain);
    if (c.status != NSNT_OK) {
        return c;
    }
    if (nsnt_tractor_check(&cfg->tractor).status != NSNT_OK) {
        return nsnt_tractor_check(&cfg->tractor);
    }
    if (!in_unit_interval(cfg->gain_position) || !in_unit_interval(cfg->gain_heading) ||
        !positive(cfg->gate_position_m) || !positive(cfg->gate_heading_rad) || !nsnt_isfinite(cfg->gate_growth_mps) ||
        cfg->gate_growth_mps < 0.0f || !positive(cfg->silence_timeout_s) || (cfg->reacquire_fixes == 1u) ||
        (cfg->reacquire_fixes > NSNT_EST_REACQUIRE_MAX)) {
        return nsnt_check_make(NSNT_ERR_ESTIMATOR, 0u, c.warnings);
    }
    return c;
}

static uint16_t ring_prev(uint16_t i)
{
    return (uint16_t)((i == 0u) ? (NSNT_EST_HISTORY - 1u) : (i - 1u));
}

static uint16_t ring_next(uint16_t i)
{
    return (uint16_t)((i + 1u == NSNT_EST_HISTORY) ? 0u : (i + 1u));
}

static void push(nsnt_estimator_t *est, uint32_t t_us, nsnt_pose_t pose)
{
    est->newest = ring_next(est->newest);
    est->history[est->newest].t_us = t_us;
    est->history[est->newest].pose = pose;
    if (est->count < NSNT_EST_HISTORY) {
        ++est->count;
    }
}

void nsnt_estimator_init(nsnt_estimator_t *est, const nsnt_estimator_cfg_t *cfg, uint32_t t_us)
{
    static const nsnt_estimator_t zero_state; /* no fix, pose at the origin */
    const nsnt_estimator_cfg_t c = *cfg;      /* before the reset: cfg may point into est */
    *est = zero_state;
    est->cfg = c;
    nsnt_chain_coeffs_init(&c.chain, &est->chain_k);
    nsnt_tractor_coeffs_init(&c.tractor, &est->tractor_k);
    est->count = 1u;
    est->history[0].t_us = t_us;
}

/* Returns a + b, or UINT32_MAX when the sum does not fit. */
static uint32_t add_saturated(uint32_t a, uint32_t b)
{
    return (a > 0xFFFFFFFFuL - b) ? 0xFFFFFFFFuL : a + b;
}

static int16_t pose_finite(const nsnt_pose_t *p)
{
    return (int16_t)(nsnt_isfinite(p->theta_rad) && nsnt_isfinite(p->x_m) && nsnt_isfinite(p->y_m));
}

nsnt_status_t nsnt_estimator_predict(nsnt_estimator_t *est, uint32_t t_us, nsnt_wheel_speeds_t wheels,
                                     const float *beta_rad)
{
    nsnt_sincos_t beta_sc[NSNT_MAX_TRAILERS];
    nsnt_sincosf_array(beta_rad, beta_sc, est->cfg.chain.n_trailers);
    return nsnt_estimator_predict_sc(est, t_us, wheels, beta_rad, beta_sc);
}

nsnt_status_t nsnt_estimator_predict_sc(nsnt_estimator_t *est, uint32_t t_us, nsnt_wheel_speeds_t wheels,
                                        const float *beta_rad, const nsnt_sincos_t *beta_sc)
{
    const nsnt_stamped_pose_t *now = &est->history[est->newest];
    const int32_t dt_us = nsnt_clock_elapsed(t_us, now->t_us);
    const float dt_s = 1.0e-6f * (float)dt_us;
    nsnt_pose_t next = now->pose;
    nsnt_twist_t u[NSNT_MAX_TRAILERS + 1];
    uint16_t i;
    int16_t finite = (int16_t)(nsnt_isfinite(wheels.right_radps) && nsnt_isfinite(wheels.left_radps));

    for (i = 0u; i < est->cfg.chain.n_trailers; ++i) {
        if (!nsnt_isfinite(beta_rad[i])) {
            finite = 0;
        }
    }
    /* The silence grows by the clock's advance, and by at least one
     * control period per prediction (one per task step): a clock that
     * stands, runs slow or steps back cannot hold the silence stop off. */
    est->quiet_us =
        add_saturated(est->quiet_us, (dt_us > (int32_t)est->cfg.period_us) ? (uint32_t)dt_us : est->cfg.period_us);
    if (!finite || dt_s < 0.0f) {
        push(est, t_us, next);
        return NSNT_ERR_SENSOR;
    }
    if (est->has_fix) {
        nsnt_chain_propagate_sc(&est->chain_k, beta_sc, nsnt_twist_from_wheels_k(&est->tractor_k, wheels), u);
        {
            const nsnt_twist_t uN = u[est->cfg.chain.n_trailers];
            /* Midpoint heading: exact for the heading, second order for
             * the position, over a 10 ms period. */
            const float theta_mid = next.theta_rad + 0.5f * uN.omega_radps * dt_s;
            const nsnt_sincos_t mid = nsnt_sincosf(theta_mid);
            next.theta_rad += uN.omega_radps * dt_s;
            next.x_m += uN.v_mps * dt_s * mid.cosine;
            next.y_m += uN.v_mps * dt_s * mid.sine;
        }
        if (!pose_finite(&next)) {
            /* A NaN estimate would pass every innovation gate (comparisons
             * with NaN are false) and read as a sensor fault for ever: keep
             * the last finite pose and start again from the next camera fix. */
            est->has_fix = 0;
            push(est, t_us, now->pose);
            return NSNT_ERR_ESTIMATE_NONFINITE;
        }
    }
    push(est, t_us, next);
    return NSNT_OK;
}

/* Returns the estimate interpolated at t_us between entries older and newer. */
static nsnt_pose_t interpolate(const nsnt_stamped_pose_t *older, const nsnt_stamped_pose_t *newer, uint32_t t_us)
{
    const int32_t span_us = nsnt_clock_elapsed(newer->t_us, older->t_us);
    const float f = (span_us > 0) ? (float)nsnt_clock_elapsed(t_us, older->t_us) / (float)span_us : 1.0f;
    nsnt_pose_t p;
    p.theta_rad = older->pose.theta_rad + f * (newer->pose.theta_rad - older->pose.theta_rad);
    p.x_m = older->pose.x_m + f * (newer->pose.x_m - older->pose.x_m);
    p.y_m = older->pose.y_m + f * (newer->pose.y_m - older->pose.y_m);
    return p;
}

static void start_from(nsnt_estimator_t *est, const nsnt_pose_t *z, uint32_t capture_us)
{
    uint16_t i;
    nsnt_pose_t p = *z;
    /* Continue the camera's wrapped heading near zero; the estimate is
     * continuous from here on. */
    p.theta_rad = nsnt_unwrap_near(z->theta_rad, 0.0f);
    for (i = 0u; i < NSNT_EST_HISTORY; ++i) {
        est->history[i].pose = p;
    }
    est->has_fix = 1;
    est->quiet_us = nsnt_clock_elapsed(est->history[est->newest].t_us, capture_us) > 0
                        ? (uint32_t)nsnt_clock_elapsed(est->history[est->newest].t_us, capture_us)
                        : 0u;
    est->agreeing = 0u;
    ++est->accepted;
}

/* Returns 1 when the innovation (dx, dy, d_theta) lies outside the gate
 * since_s after the last fix: the position gate widens by gate_growth_mps,
 * the heading gate in the same proportion. */
static int16_t outside_gate(const nsnt_estimator_cfg_t *cfg, float dx, float dy, float d_theta, float since_s)
{
    const float gate_m = cfg->gate_position_m + (cfg->gate_growth_mps * since_s);
    const float gate_rad = cfg->gate_heading_rad * (gate_m / cfg->gate_position_m);
    return (int16_t)((((dx * dx) + (dy * dy)) > (gate_m * gate_m)) || (nsnt_fabsf(d_theta) > gate_rad));
}

/* Moves the poses of the history from index first to the newest by the
 * rigid transform that turns the pose at by dth about itself and puts it at
 * (cx, cy): the odometry between those poses is kept. */
static void move_rigidly(nsnt_estimator_t *est, uint16_t first, const nsnt_pose_t *at, float dth, float cx, float cy)
{
    const nsnt_sincos_t sc = nsnt_sincosf(dth);
    const float c = sc.cosine;
    const float s = sc.sine;
    uint16_t k = first;
    for (;;) {
        nsnt_pose_t *p = &est->history[k].pose;
        const float rx = p->x_m - at->x_m;
        const float ry = p->y_m - at->y_m;
        p->x_m = (cx + (c * rx)) - (s * ry); /* the association of the sums is part of the result */
        p->y_m = (cy + (s * rx)) + (c * ry);
        p->theta_rad += dth;
        if (k == est->newest) {
            break;
        }
        k = ring_next(k);
    }
}

/* Returns 1 when the gated-out sample z (heading continued near at, the
 * estimate at its capture time capture_us) agrees with the candidate: the
 * candidate carried forward to capture_us by the odometry between the two
 * captures (the estimate's motion from candidate_at to at, turned into the
 * candidate's frame) lies within the gate of that interval. The estimate is
 * not corrected between the two (an accepted sample drops the candidate), so
 * that motion is odometry alone. */
static int16_t agrees_with_candidate(const nsnt_estimator_t *est, const nsnt_pose_t *z, const nsnt_pose_t *at,
                                     uint32_t capture_us)
{
    const nsnt_pose_t *cz = &est->candidate.pose;
    const nsnt_pose_t *ca = &est->candidate_at;
    const int32_t gap_us = nsnt_clock_elapsed(capture_us, est->candidate.t_us);
    int16_t agrees = 0;
    if ((est->agreeing > 0u) && (gap_us > 0)) {
        const nsnt_sincos_t sc = nsnt_sincosf(cz->theta_rad - ca->theta_rad);
        const float ox = at->x_m - ca->x_m;
        const float oy = at->y_m - ca->y_m;
        const float px = (cz->x_m + (sc.cosine * ox)) - (sc.sine * oy);
        const float py = (cz->y_m + (sc.sine * ox)) + (sc.cosine * oy);
        const float ptheta = cz->theta_rad + (at->theta_rad - ca->theta_rad);
        agrees = (int16_t)(outside_gate(&est->cfg, z->x_m - px, z->y_m - py,
                                        nsnt_unwrap_near(z->theta_rad, ptheta) - ptheta, 1.0e-6f * (float)gap_us) == 0);
    }
    return agrees;
}

nsnt_fuse_result_t nsnt_estimator_fuse(nsnt_estimator_t *est, const nsnt_pose_t *z, uint32_t capture_us)
{
    const nsnt_stamped_pose_t *newest = &est->history[est->newest];
    uint16_t j = est->newest;
    uint16_t walked = 1u;
    uint32_t at_us = capture_us;
    nsnt_pose_t at;
    uint32_t age_us;
    float d_theta, dx, dy, since_s;
    nsnt_fuse_result_t result = NSNT_FUSE_ACCEPTED;

    if (!nsnt_isfinite(z->theta_rad) || !nsnt_isfinite(z->x_m) || !nsnt_isfinite(z->y_m)) {
        ++est->rejected;
        return NSNT_FUSE_BAD_SAMPLE;
    }
    if (nsnt_clock_elapsed(capture_us, newest->t_us) > 0) {
        ++est->rejected;
        return NSNT_FUSE_FROM_FUTURE;
    }
    if (!est->has_fix) {
        /* A first fix older than the silence timeout says nothing about the
         * camera being live now: started from it, the estimate would be
         * silent at once and the task would ramp down from the full command
         * on a stale pose. Wait for a fresh one. */
        const int32_t first_age_us = nsnt_clock_elapsed(newest->t_us, capture_us);
        if (1.0e-6f * (float)first_age_us > est->cfg.silence_timeout_s) {
            ++est->rejected;
            return NSNT_FUSE_TOO_OLD;
        }
        start_from(est, z, capture_us);
        return NSNT_FUSE_FIRST_FIX;
    }
    if (!est->cfg.compensate_latency) {
        at_us = newest->t_us; /* the uncompensated filter: pretend the image is fresh */
    }
    /* Newest kept pose at or before the capture time. */
    while (nsnt_clock_elapsed(est->history[j].t_us, at_us) > 0) {
        if (walked >= est->count) {
            ++est->rejected;
            return NSNT_FUSE_TOO_OLD;
        }
        j = ring_prev(j);
        ++walked;
    }
    at = (j == est->newest) ? est->history[j].pose : interpolate(&est->history[j], &est->history[ring_next(j)], at_us);

    d_theta = nsnt_unwrap_near(z->theta_rad, at.theta_rad) - at.theta_rad;
    dx = z->x_m - at.x_m;
    dy = z->y_m - at.y_m;
    /* The sample's age (newest - capture) lies within the history's span,
     * so the time from the last fix to this capture is quiet_us less it. */
    age_us = (uint32_t)nsnt_clock_elapsed(newest->t_us, capture_us);
    since_s = (est->quiet_us > age_us) ? 1.0e-6f * (float)(est->quiet_us - age_us) : 0.0f;
    if (outside_gate(&est->cfg, dx, dy, d_theta, since_s) != 0) {
        nsnt_pose_t zc = *z;
        zc.theta_rad = at.theta_rad + d_theta;
        if (agrees_with_candidate(est, &zc, &at, capture_us) == 0) {
            est->agreeing = 1u;
        } else if (est->agreeing < NSNT_EST_REACQUIRE_MAX) {
            ++est->agreeing; /* saturates: with re-acquisition off the run may go on for ever */
        } else {
            /* saturated */
        }
        est->candidate.t_us = capture_us;
        est->candidate.pose = zc;
        est->candidate_at = at;
        if ((est->cfg.reacquire_fixes == 0u) || (est->agreeing < est->cfg.reacquire_fixes)) {
            ++est->rejected;
            return NSNT_FUSE_GATED;
        }
        /* Restart from z: the whole history moves by the transform that
         * puts the estimate at the capture time onto z, so the odometry
         * since the capture is kept and older samples still in flight are
         * compared in the new frame. */
        move_rigidly(est, ring_next(est->newest), &at, d_theta, z->x_m, z->y_m);
        ++est->reacquired;
        result = NSNT_FUSE_REACQUIRED;
    } else {
        /* Correct the pose at the capture time and move every later pose by
         * the same rigid transform, which keeps the odometry since then. */
        move_rigidly(est, (j == est->newest) ? j : ring_next(j), &at, est->cfg.gain_heading * d_theta,
                     at.x_m + (est->cfg.gain_position * dx), at.y_m + (est->cfg.gain_position * dy));
    }
    est->agreeing = 0u;
    if (age_us < est->quiet_us) {
        est->quiet_us = age_us;
    }
    ++est->accepted;
    return result;
}

void nsnt_estimator_align_heading(nsnt_estimator_t *est, float near_rad)
{
    const float now_rad = est->history[est->newest].pose.theta_rad;
    const float shift_rad = nsnt_unwrap_near(now_rad, near_rad) - now_rad;
    uint16_t i;
    for (i = 0u; i < NSNT_EST_HISTORY; ++i) {
        est->history[i].pose.theta_rad += shift_rad;
    }
    est->candidate.pose.theta_rad += shift_rad; /* the candidate stays in the estimate's frame */
    est->candidate_at.theta_rad += shift_rad;
}

nsnt_pose_t nsnt_estimator_pose(const nsnt_estimator_t *est)
{
    return est->history[est->newest].pose;
}

int16_t nsnt_estimator_has_fix(const nsnt_estimator_t *est)
{
    return est->has_fix;
}

int16_t nsnt_estimator_silent(const nsnt_estimator_t *est, uint32_t now_us)
{
    const int32_t ahead_us = nsnt_clock_elapsed(now_us, est->history[est->newest].t_us);
    const uint32_t quiet_us = ahead_us > 0 ? add_saturated(est->quiet_us, (uint32_t)ahead_us) : est->quiet_us;
    const float quiet_s = 1.0e-6f * (float)quiet_us;
    return (int16_t)(quiet_s > est->cfg.silence_timeout_s);
}

void nsnt_estimator_rebase(nsnt_estimator_t *est, uint32_t newest_us)
{
    const uint32_t shift_us = newest_us - est->history[est->newest].t_us; /* modulo 2^32 */
    uint16_t i;
    for (i = 0u; i < NSNT_EST_HISTORY; ++i) {
        est->history[i].t_us += shift_us;
    }
    est->candidate.t_us += shift_us;
}
