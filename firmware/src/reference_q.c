/* reference_q.c - the guidance reference in fixed point. */
#include "nsnt/fixed/reference_q.h"

#include <stddef.h>

#include <math.h>

#include "nsnt/config.h"

/* The fastest path the formats hold: its velocity in Q8.24 [m/s]. */
#define REF_Q_MAX_SPEED_MPS 127.0f

/* Returns 1 when every value converts to Q16.16 unsaturated. Boundary. */
static int16_t all_q16(const float *v, uint16_t n)
{
    uint16_t i;
    for (i = 0u; i < n; ++i) {
        if (!nsnt_q16_holds(v[i])) {
            return 0;
        }
    }
    return 1;
}

/* Returns x (|x| < 32768) in Q32.32: its Q16.16 part and the remainder's,
 * each through 32 bits (a float to 64-bit conversion takes a double
 * routine on some targets). Boundary. */
static int64_t q32_from_float(float x)
{
    const nsnt_q16_t high = nsnt_q16_from_float(x);
    const float rest = x - nsnt_q16_to_float(high); /* |rest| <= 2^-17 */
    return (int64_t)high * 65536 + (int64_t)nsnt_q16_from_float(rest * 65536.0f);
}

nsnt_check_t nsnt_ref_gen_to_q(const nsnt_ref_gen_t *gen, nsnt_ref_gen_q_t *out)
{
    static const nsnt_ref_gen_q_t zero_state;
    const nsnt_ref_cfg_t *c;
    if (gen == NULL || out == NULL) {
        return nsnt_check_make(NSNT_ERR_NULL, 0u, NSNT_WARN_NONE);
    }
    c = &gen->cfg;
    *out = zero_state;
    out->kind = c->kind;
    out->backward = (int16_t)(c->direction == NSNT_DIR_BACKWARD);
    out->min_speed_mps = nsnt_q24_from_float(NSNT_REF_MIN_SPEED_MPS);
    if (c->kind == NSNT_REF_LISSAJOUS) {
        const nsnt_lissajous_t *l = &c->lissajous;
        /* Every value in Q8.24: x256 tested against Q16.16's bound. */
        const float v[10] = {256.0f * (fabsf(l->cx_m) + fabsf(l->ax_m)),
                             256.0f * (fabsf(l->cy_m) + fabsf(l->ay_m)),
                             0.0f,
                             0.0f,
                             256.0f * l->ax_m * l->wx_radps,
                             256.0f * l->ay_m * l->wy_radps,
                             256.0f * l->ax_m * l->wx_radps * l->wx_radps,
                             256.0f * l->ay_m * l->wy_radps * l->wy_radps,
                             l->px_rad * 256.0f,
                             l->py_rad * 256.0f};
        const float speed2 = (v[4] * v[4] + v[5] * v[5]) * (1.0f / 65536.0f);
        /* The phases go through Q8.24 (|p| < 128 rad: the x16 above tests
         * it against the Q16.16 bound). */
        if (!all_q16(v, 10u) || !(speed2 < REF_Q_MAX_SPEED_MPS * REF_Q_MAX_SPEED_MPS)) {
            return nsnt_check_make(NSNT_ERR_Q_RANGE, 0u, NSNT_WARN_NONE);
        }
        out->cx_m = nsnt_q24_from_float(l->cx_m);
        out->cy_m = nsnt_q24_from_float(l->cy_m);
        out->ax_m = nsnt_q24_from_float(l->ax_m);
        out->ay_m = nsnt_q24_from_float(l->ay_m);
        out->ax_wx = nsnt_q24_from_float(l->ax_m * l->wx_radps);
        out->ay_wy = nsnt_q24_from_float(l->ay_m * l->wy_radps);
        out->ax_wx2 = nsnt_q24_from_float(l->ax_m * l->wx_radps * l->wx_radps);
        out->ay_wy2 = nsnt_q24_from_float(l->ay_m * l->wy_radps * l->wy_radps);
        out->px_turns = nsnt_q24_to_turns(nsnt_q24_from_float(l->px_rad));
        out->py_turns = nsnt_q24_to_turns(nsnt_q24_from_float(l->py_rad));
        out->step_turns_x = gen->step_turns_x;
        out->step_turns_y = gen->step_turns_y;
    } else {
        const nsnt_line_t *l = &c->line;
        const nsnt_path_point_t p0 = nsnt_ref_path(c, 0.0f); /* its start and velocity */
        const float v[4] = {256.0f * l->x0_m, 256.0f * l->y0_m, 256.0f * p0.dx_mps, 256.0f * p0.dy_mps};
        const float step_x_m = p0.dx_mps * gen->dt_s;
        const float step_y_m = p0.dy_mps * gen->dt_s;
        if (!all_q16(v, 4u) || !(l->speed_mps < REF_Q_MAX_SPEED_MPS) || !(gen->dt_s > 0.0f) ||
            !nsnt_q16_holds(step_x_m) || !nsnt_q16_holds(step_y_m)) {
            return nsnt_check_make(NSNT_ERR_Q_RANGE, 0u, NSNT_WARN_NONE);
        }
        out->x0_m = nsnt_q24_from_float(l->x0_m);
        out->y0_m = nsnt_q24_from_float(l->y0_m);
        out->line_dx_mps = nsnt_q24_from_float(p0.dx_mps);
        out->line_dy_mps = nsnt_q24_from_float(p0.dy_mps);
        out->line_dx_q32 = q32_from_float(step_x_m);
        out->line_dy_q32 = q32_from_float(step_y_m);
    }
    return nsnt_check_make(NSNT_OK, 0u, NSNT_WARN_NONE);
}

/* Returns the phase at period step: step_turns k modulo one turn, plus the phase. */
static nsnt_turn_t phase_turns(uint64_t step_turns, uint32_t step, nsnt_turn_t phase)
{
    const uint64_t turns = step_turns * (uint64_t)step; /* modulo 2^64: the fraction of a turn */
    return (nsnt_turn_t)(turns >> 32u) + phase;         /* modulo 2^32 */
}

nsnt_status_t nsnt_ref_sample_step_q(nsnt_ref_gen_q_t *gen, uint32_t step, nsnt_ref_sample_q_t *out)
{
    nsnt_q24_t x_m;
    nsnt_q24_t y_m;
    nsnt_q24_t dx;
    nsnt_q24_t dy;
    nsnt_q24_t ddx = 0;
    nsnt_q24_t ddy = 0;
    nsnt_q24_t path_rad;
    nsnt_q24_t speed_mps;
    int64_t num;
    int64_t den;
    nsnt_q24_t theta_rad;

    if (gen->kind == NSNT_REF_LISSAJOUS) {
        nsnt_q24_t sx;
        nsnt_q24_t cx;
        nsnt_q24_t sy;
        nsnt_q24_t cy;
        nsnt_q_sincos_turns(phase_turns(gen->step_turns_x, step, gen->px_turns), &sx, &cx);
        nsnt_q_sincos_turns(phase_turns(gen->step_turns_y, step, gen->py_turns), &sy, &cy);
        x_m = nsnt_q_add(gen->cx_m, nsnt_q_mul(gen->ax_m, sx, 24u));
        y_m = nsnt_q_add(gen->cy_m, nsnt_q_mul(gen->ay_m, sy, 24u));
        dx = nsnt_q_mul(gen->ax_wx, cx, 24u);
        dy = nsnt_q_mul(gen->ay_wy, cy, 24u);
        ddx = -nsnt_q_mul(gen->ax_wx2, sx, 24u);
        ddy = -nsnt_q_mul(gen->ay_wy2, sy, 24u);
    } else {
        /* Q32.32 advance x step, to Q8.24; beyond +-128 m it saturates (the
         * line has left the frame the formats hold). */
        x_m = nsnt_q_add(gen->x0_m, nsnt_q_round_shift(gen->line_dx_q32 * (int64_t)step, 8u));
        y_m = nsnt_q_add(gen->y0_m, nsnt_q_round_shift(gen->line_dy_q32 * (int64_t)step, 8u));
        dx = gen->line_dx_mps;
        dy = gen->line_dy_mps;
    }
    nsnt_q_polar(dy, dx, &path_rad, &speed_mps);
    if (speed_mps < gen->min_speed_mps) {
        return NSNT_ERR_REF_SPEED_ZERO;
    }
    theta_rad = gen->backward ? nsnt_q_add(path_rad, NSNT_Q24_PI) : path_rad;
    /* Continued from the previous sample: Phi^S is not 2 pi-periodic. */
    theta_rad = nsnt_q24_unwrap_near(theta_rad, gen->has_last ? gen->theta_last_rad : 0);
    gen->theta_last_rad = theta_rad;
    gen->has_last = 1;

    out->pose.theta_rad = theta_rad;
    out->pose.x_m = x_m;
    out->pose.y_m = y_m;
    out->u.v_mps = gen->backward ? -speed_mps : speed_mps;
    /* (x' y'' - y' x'') / |p'|^2, both in Q16.48 (each product below 2^62);
     * halved together until |p'|^2 < 2^39, where nsnt_q_div64 is exact
     * with 24 fraction bits. */
    num = (int64_t)dx * ddy - (int64_t)dy * ddx;
    den = (int64_t)speed_mps * speed_mps;
    while (den >= ((int64_t)1 << 39)) {
        num /= 2;
        den /= 2;
    }
    out->u.omega_radps = nsnt_q_div64(num, den, 24u);
    return NSNT_OK;
}

int32_t nsnt_ref_rebase_heading_q(nsnt_ref_gen_q_t *gen)
{
    const int64_t window = (int64_t)NSNT_REF_HEADING_WINDOW_RAD * NSNT_Q24_ONE;
    int64_t turns = 0;
    if (gen->has_last && (gen->theta_last_rad > window || gen->theta_last_rad < -window)) {
        /* floor((theta + pi) / 2 pi) */
        const int64_t d = (int64_t)gen->theta_last_rad + NSNT_Q24_PI;
        turns = d / NSNT_Q24_TWO_PI;
        if (d < 0 && turns * NSNT_Q24_TWO_PI != d) {
            --turns;
        }
        gen->theta_last_rad = nsnt_q_sat((int64_t)gen->theta_last_rad - turns * NSNT_Q24_TWO_PI);
    }
    return (int32_t)turns;
}
