/* pose_estimator_q.c - odometry predictor and latency-compensated camera
 * fusion in fixed point (the method: pose_estimator.c, docs/estimator.md). */
#include "nsnt/fixed/pose_estimator_q.h"

#include <stddef.h>

#include "nsnt/mathf.h"

nsnt_check_t nsnt_estimator_cfg_to_q(const nsnt_estimator_cfg_t *cfg, nsnt_estimator_cfg_q_t *out)
{
    nsnt_check_t c;
    if (cfg == NULL || out == NULL) {
        return nsnt_check_make(NSNT_ERR_NULL, 0u, NSNT_WARN_NONE);
    }
    c = nsnt_chain_to_q(&cfg->chain, &out->chain);
    if (c.status != NSNT_OK) {
        return c;
    }
    c = nsnt_tractor_to_q(&cfg->tractor, &out->tractor);
    if (c.status != NSNT_OK) {
        return c;
    }
    /* Gains lie in (0, 1] and Q8.24 holds them; a gate, its growth and the
     * timeout must fit theirs and not round to 0. */
    if (!nsnt_q24_holds(cfg->gate_position_m) || nsnt_q24_from_float(cfg->gate_position_m) == 0 ||
        !nsnt_q24_holds(cfg->gate_heading_rad) || nsnt_q24_from_float(cfg->gate_heading_rad) == 0 ||
        !nsnt_q16_holds(cfg->gate_growth_mps) || nsnt_q24_from_float(cfg->gain_position) == 0 ||
        nsnt_q24_from_float(cfg->gain_heading) == 0 || !(cfg->silence_timeout_s < 4294.0f)) {
        return nsnt_check_make(NSNT_ERR_Q_RANGE, 0u, NSNT_WARN_NONE);
    }
    out->gain_position = nsnt_q24_from_float(cfg->gain_position);
    out->gain_heading = nsnt_q24_from_float(cfg->gain_heading);
    out->gate_position_m = nsnt_q24_from_float(cfg->gate_position_m);
    out->gate_heading_rad = nsnt_q24_from_float(cfg->gate_heading_rad);
    out->gate_growth_mps = nsnt_q16_from_float(cfg->gate_growth_mps);
    out->silence_timeout_us = (uint32_t)(cfg->silence_timeout_s * 1.0e6f + 0.5f);
    out->reacquire_fixes = cfg->reacquire_fixes;
    out->compensate_latency = cfg->compensate_latency;
    out->period_us = cfg->period_us;
    return nsnt_check_make(NSNT_OK, 0u, NSNT_WARN_NONE);
}

static uint16_t ring_prev(uint16_t i)
{
    return (uint16_t)((i == 0u) ? (NSNT_EST_HISTORY - 1u) : (i - 1u));
}

static uint16_t ring_next(uint16_t i)
{
    return (uint16_t)((i + 1u == NSNT_EST_HISTORY) ? 0u : (i + 1u));
}

static void push(nsnt_estimator_q_t *est, uint32_t t_us, nsnt_pose_q_t pose)
{
    est->newest = ring_next(est->newest);
    est->history[est->newest].t_us = t_us;
    est->history[est->newest].pose = pose;
    if (est->count < NSNT_EST_HISTORY) {
        ++est->count;
    }
}

void nsnt_estimator_init_q(nsnt_estimator_q_t *est, const nsnt_estimator_cfg_q_t *cfg, uint32_t t_us)
{
    static const nsnt_estimator_q_t zero_state; /* no fix, pose at the origin */
    const nsnt_estimator_cfg_q_t c = *cfg;      /* before the reset: cfg may point into est */
    *est = zero_state;
    est->cfg = c;
    est->count = 1u;
    est->history[0].t_us = t_us;
}

/* Returns a + b, or UINT32_MAX when the sum does not fit. */
static uint32_t add_saturated(uint32_t a, uint32_t b)
{
    return (a > 0xFFFFFFFFuL - b) ? 0xFFFFFFFFuL : a + b;
}

/* 2^60 / 10^6: microseconds to seconds in Q4.28, with 32 more bits. */
#define US_TO_S_Q60 1152921504606LL

/* Returns dt [s] in Q4.28 of dt_us in 0..NSNT_EST_Q_MAX_STEP_US (< 2^22,
 * so dt_us 2^60 / 10^6 < 2^63), rounded: an error below 2^-29 s, with a
 * multiplication instead of a division by 10^6. */
static int32_t dt_s_q28(int32_t dt_us)
{
    return (int32_t)(((uint64_t)dt_us * (uint64_t)US_TO_S_Q60 + 0x80000000uLL) >> 32u);
}

/* Returns x dt (x in Q16.16 per second, dt in Q4.28 s < 2^31) in Q8.24, saturated. */
static int32_t times_dt_q24(int32_t x, int32_t dt_q28)
{
    return nsnt_q_round_shift((int64_t)x * dt_q28, 20u);
}

static int16_t pose_saturated(const nsnt_pose_q_t *p)
{
    return (int16_t)(nsnt_q_saturated(p->theta_rad) || nsnt_q_saturated(p->x_m) || nsnt_q_saturated(p->y_m));
}

nsnt_status_t nsnt_estimator_predict_q(nsnt_estimator_q_t *est, uint32_t t_us, nsnt_wheel_speeds_q_t wheels,
                                       const nsnt_q24_t *beta_rad, int16_t finite)
{
    const nsnt_stamped_pose_q_t *now = &est->history[est->newest];
    const int32_t dt_us = nsnt_clock_elapsed(t_us, now->t_us);
    nsnt_pose_q_t next = now->pose;
    nsnt_twist_q_t u[NSNT_MAX_TRAILERS + 1];

    est->quiet_us =
        add_saturated(est->quiet_us, (dt_us > (int32_t)est->cfg.period_us) ? (uint32_t)dt_us : est->cfg.period_us);
    if (!finite || dt_us < 0) {
        push(est, t_us, next);
        return NSNT_ERR_SENSOR;
    }
    if (est->has_fix) {
        const int32_t step_us = (dt_us > NSNT_EST_Q_MAX_STEP_US) ? (int32_t)NSNT_EST_Q_MAX_STEP_US : dt_us;
        const int32_t step_q28 = dt_s_q28(step_us);
        int16_t saturated =
            nsnt_chain_propagate_q(&est->cfg.chain, beta_rad, nsnt_twist_from_wheels_q(&est->cfg.tractor, wheels), u);
        {
            const nsnt_twist_q_t uN = u[est->cfg.chain.n_trailers];
            const nsnt_q24_t d_theta = times_dt_q24(uN.omega_radps, step_q28);
            const nsnt_q24_t dist_m = times_dt_q24(uN.v_mps, step_q28); /* Q8.24 */
            /* Midpoint heading, as the float twin. */
            const nsnt_q24_t theta_mid = nsnt_q_add(next.theta_rad, d_theta / 2);
            nsnt_q24_t s;
            nsnt_q24_t c;
            nsnt_q_sincos(theta_mid, &s, &c);
            next.theta_rad = nsnt_q_add(next.theta_rad, d_theta);
            next.x_m = nsnt_q_add(next.x_m, nsnt_q_mul(dist_m, c, 24u)); /* Q24 x Q24 -> Q24 */
            next.y_m = nsnt_q_add(next.y_m, nsnt_q_mul(dist_m, s, 24u));
            saturated = (int16_t)(saturated || nsnt_q_saturated(d_theta) || nsnt_q_saturated(dist_m));
        }
        if (saturated || pose_saturated(&next)) {
            /* The float twin's non-finite pose: keep the last pose, start
             * again from the next camera fix. */
            est->has_fix = 0;
            push(est, t_us, now->pose);
            return NSNT_ERR_ESTIMATE_NONFINITE;
        }
    }
    push(est, t_us, next);
    return NSNT_OK;
}

/* Returns the estimate interpolated at t_us between entries older and newer. */
static nsnt_pose_q_t interpolate(const nsnt_stamped_pose_q_t *older, const nsnt_stamped_pose_q_t *newer, uint32_t t_us)
{
    const int32_t span_us = nsnt_clock_elapsed(newer->t_us, older->t_us);
    const nsnt_q24_t f =
        (span_us > 0) ? nsnt_q_div(nsnt_clock_elapsed(t_us, older->t_us), span_us, 24u) : (nsnt_q24_t)NSNT_Q24_ONE;
    nsnt_pose_q_t p;
    p.theta_rad =
        nsnt_q_add(older->pose.theta_rad, nsnt_q_mul(f, nsnt_q_sub(newer->pose.theta_rad, older->pose.theta_rad), 24u));
    p.x_m = nsnt_q_add(older->pose.x_m, nsnt_q_mul(f, nsnt_q_sub(newer->pose.x_m, older->pose.x_m), 24u));
    p.y_m = nsnt_q_add(older->pose.y_m, nsnt_q_mul(f, nsnt_q_sub(newer->pose.y_m, older->pose.y_m), 24u));
    return p;
}

static void start_from(nsnt_estimator_q_t *est, const nsnt_pose_q_t *z, uint32_t capture_us)
{
    uint16_t i;
    nsnt_pose_q_t p = *z;
    const int32_t since_us = nsnt_clock_elapsed(est->history[est->newest].t_us, capture_us);
    p.theta_rad = nsnt_q24_unwrap_near(z->theta_rad, 0);
    for (i = 0u; i < NSNT_EST_HISTORY; ++i) {
        est->history[i].pose = p;
    }
    est->has_fix = 1;
    est->quiet_us = (since_us > 0) ? (uint32_t)since_us : 0u;
    est->agreeing = 0u;
    ++est->accepted;
}

/* Returns the position gate [m, Q8.24] since_us after the last fix: gate + growth t. */
static nsnt_q24_t position_gate(const nsnt_estimator_cfg_q_t *cfg, uint32_t since_us)
{
    /* growth [Q16.16 m/s] x since [ms] x 256 / 1000, to Q8.24: 2^31 x 2^22 x 2^8 fits 64 bits. */
    const int64_t grown = ((int64_t)cfg->gate_growth_mps * (int64_t)(since_us / 1000u) * 256 + 500) / 1000;
    return nsnt_q_sat((int64_t)cfg->gate_position_m + grown);
}

/* Returns 1 when the innovation (dx, dy, d_theta) lies outside the gate
 * since_us after the last fix (pose_estimator.c). */
static int16_t outside_gate_q(const nsnt_estimator_cfg_q_t *cfg, nsnt_q24_t dx, nsnt_q24_t dy, nsnt_q24_t d_theta,
                              uint32_t since_us)
{
    const nsnt_q24_t gate_m = position_gate(cfg, since_us);
    const nsnt_q24_t gate_rad = nsnt_q_mul(cfg->gate_heading_rad, nsnt_q_div(gate_m, cfg->gate_position_m, 16u), 16u);
    /* Squares in Q16.48, each below 2^62: their sum fits 64 unsigned bits. */
    const uint64_t distance2 = (uint64_t)((int64_t)dx * dx) + (uint64_t)((int64_t)dy * dy);
    return (int16_t)((distance2 > (uint64_t)((int64_t)gate_m * gate_m)) || (nsnt_q_abs(d_theta) > gate_rad));
}

/* Moves the poses of the history from index first to the newest by the
 * rigid transform that turns the pose at by dth about itself and puts it at
 * (cx, cy) (pose_estimator.c). */
static void move_rigidly_q(nsnt_estimator_q_t *est, uint16_t first, const nsnt_pose_q_t *at, nsnt_q24_t dth,
                           nsnt_q24_t cx, nsnt_q24_t cy)
{
    uint16_t k = first;
    nsnt_q24_t s;
    nsnt_q24_t c;
    nsnt_q_sincos(dth, &s, &c);
    for (;;) {
        nsnt_pose_q_t *p = &est->history[k].pose;
        const int64_t rx = (int64_t)p->x_m - at->x_m;
        const int64_t ry = (int64_t)p->y_m - at->y_m;
        p->x_m = nsnt_q_add(cx, nsnt_q_round_shift((c * rx) - (s * ry), 24u));
        p->y_m = nsnt_q_add(cy, nsnt_q_round_shift((s * rx) + (c * ry), 24u));
        p->theta_rad = nsnt_q_add(p->theta_rad, dth);
        if (k == est->newest) {
            break;
        }
        k = ring_next(k);
    }
}

/* Returns 1 when the gated-out sample z (heading continued near at, the
 * estimate at its capture time) agrees with the candidate carried forward
 * by the odometry between the two captures (pose_estimator.c). */
static int16_t agrees_with_candidate_q(const nsnt_estimator_q_t *est, const nsnt_pose_q_t *z, const nsnt_pose_q_t *at,
                                       uint32_t capture_us)
{
    const nsnt_pose_q_t *cz = &est->candidate.pose;
    const nsnt_pose_q_t *ca = &est->candidate_at;
    const int32_t gap_us = nsnt_clock_elapsed(capture_us, est->candidate.t_us);
    int16_t agrees = 0;
    if ((est->agreeing > 0u) && (gap_us > 0)) {
        nsnt_q24_t s;
        nsnt_q24_t c;
        nsnt_q_sincos(nsnt_q_sub(cz->theta_rad, ca->theta_rad), &s, &c);
        {
            const int64_t ox = (int64_t)at->x_m - ca->x_m;
            const int64_t oy = (int64_t)at->y_m - ca->y_m;
            const nsnt_q24_t px = nsnt_q_add(cz->x_m, nsnt_q_round_shift((c * ox) - (s * oy), 24u));
            const nsnt_q24_t py = nsnt_q_add(cz->y_m, nsnt_q_round_shift((s * ox) + (c * oy), 24u));
            const nsnt_q24_t ptheta = nsnt_q_add(cz->theta_rad, nsnt_q_sub(at->theta_rad, ca->theta_rad));
            agrees = (int16_t)(outside_gate_q(&est->cfg, nsnt_q_sub(z->x_m, px), nsnt_q_sub(z->y_m, py),
                                              nsnt_q_sub(nsnt_q24_unwrap_near(z->theta_rad, ptheta), ptheta),
                                              (uint32_t)gap_us) == 0);
        }
    }
    return agrees;
}

nsnt_fuse_result_t nsnt_estimator_fuse_q(nsnt_estimator_q_t *est, const nsnt_pose_q_t *z, uint32_t capture_us,
                                         int16_t finite)
{
    const nsnt_stamped_pose_q_t *newest = &est->history[est->newest];
    uint16_t j = est->newest;
    uint16_t walked = 1u;
    uint32_t at_us = capture_us;
    nsnt_pose_q_t at;
    uint32_t age_us;
    nsnt_q24_t d_theta;
    nsnt_q24_t dx;
    nsnt_q24_t dy;
    nsnt_fuse_result_t result = NSNT_FUSE_ACCEPTED;

    if (!finite) {
        ++est->rejected;
        return NSNT_FUSE_BAD_SAMPLE;
    }
    if (nsnt_clock_elapsed(capture_us, newest->t_us) > 0) {
        ++est->rejected;
        return NSNT_FUSE_FROM_FUTURE;
    }
    if (!est->has_fix) {
        /* A stale first fix would start a silent estimate (pose_estimator.c). */
        const int32_t first_age_us = nsnt_clock_elapsed(newest->t_us, capture_us);
        if (first_age_us > 0 && (uint32_t)first_age_us > est->cfg.silence_timeout_us) {
            ++est->rejected;
            return NSNT_FUSE_TOO_OLD;
        }
        start_from(est, z, capture_us);
        return NSNT_FUSE_FIRST_FIX;
    }
    if (!est->cfg.compensate_latency) {
        at_us = newest->t_us;
    }
    while (nsnt_clock_elapsed(est->history[j].t_us, at_us) > 0) {
        if (walked >= est->count) {
            ++est->rejected;
            return NSNT_FUSE_TOO_OLD;
        }
        j = ring_prev(j);
        ++walked;
    }
    at = (j == est->newest) ? est->history[j].pose : interpolate(&est->history[j], &est->history[ring_next(j)], at_us);

    d_theta = nsnt_q_sub(nsnt_q24_unwrap_near(z->theta_rad, at.theta_rad), at.theta_rad);
    dx = nsnt_q_sub(z->x_m, at.x_m);
    dy = nsnt_q_sub(z->y_m, at.y_m);
    age_us = (uint32_t)nsnt_clock_elapsed(newest->t_us, capture_us);
    if (outside_gate_q(&est->cfg, dx, dy, d_theta, (est->quiet_us > age_us) ? (est->quiet_us - age_us) : 0u) != 0) {
        nsnt_pose_q_t zc = *z;
        zc.theta_rad = nsnt_q_add(at.theta_rad, d_theta);
        if (agrees_with_candidate_q(est, &zc, &at, capture_us) == 0) {
            est->agreeing = 1u;
        } else if (est->agreeing < NSNT_EST_REACQUIRE_MAX) {
            ++est->agreeing;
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
        /* Restart from z, the whole history moved rigidly (pose_estimator.c). */
        move_rigidly_q(est, ring_next(est->newest), &at, d_theta, z->x_m, z->y_m);
        ++est->reacquired;
        result = NSNT_FUSE_REACQUIRED;
    } else {
        /* The correction at the capture time, carried to every later pose
         * as one rigid transform (pose_estimator.c). */
        move_rigidly_q(est, (j == est->newest) ? j : ring_next(j), &at, nsnt_q_mul(est->cfg.gain_heading, d_theta, 24u),
                       nsnt_q_add(at.x_m, nsnt_q_mul(est->cfg.gain_position, dx, 24u)),
                       nsnt_q_add(at.y_m, nsnt_q_mul(est->cfg.gain_position, dy, 24u)));
    }
    est->agreeing = 0u;
    if (age_us < est->quiet_us) {
        est->quiet_us = age_us;
    }
    ++est->accepted;
    return result;
}

void nsnt_estimator_align_heading_q(nsnt_estimator_q_t *est, nsnt_q24_t near_rad)
{
    const nsnt_q24_t now_rad = est->history[est->newest].pose.theta_rad;
    const nsnt_q24_t shift_rad = nsnt_q_sub(nsnt_q24_unwrap_near(now_rad, near_rad), now_rad);
    uint16_t i;
    for (i = 0u; i < NSNT_EST_HISTORY; ++i) {
        est->history[i].pose.theta_rad = nsnt_q_add(est->history[i].pose.theta_rad, shift_rad);
    }
    est->candidate.pose.theta_rad = nsnt_q_add(est->candidate.pose.theta_rad, shift_rad);
    est->candidate_at.theta_rad = nsnt_q_add(est->candidate_at.theta_rad, shift_rad);
}

nsnt_pose_q_t nsnt_estimator_pose_q(const nsnt_estimator_q_t *est)
{
    return est->history[est->newest].pose;
}

int16_t nsnt_estimator_has_fix_q(const nsnt_estimator_q_t *est)
{
    return est->has_fix;
}

int16_t nsnt_estimator_silent_q(const nsnt_estimator_q_t *est, uint32_t now_us)
{
    const int32_t ahead_us = nsnt_clock_elapsed(now_us, est->history[est->newest].t_us);
    const uint32_t quiet_us = ahead_us > 0 ? add_saturated(est->quiet_us, (uint32_t)ahead_us) : est->quiet_us;
    return (int16_t)(quiet_us > est->cfg.silence_timeout_us);
}

void nsnt_estimator_rebase_q(nsnt_estimator_q_t *est, uint32_t newest_us)
{
    const uint32_t shift_us = newest_us - est->history[est->newest].t_us; /* modulo 2^32 */
    uint16_t i;
    for (i = 0u; i < NSNT_EST_HISTORY; ++i) {
        est->history[i].t_us += shift_us;
    }
    est->candidate.t_us += shift_us;
}
