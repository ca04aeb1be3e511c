/* reference.c - guidance reference generator: Lissajous curves and lines. */
#include "nsnt/reference.h"

#include <math.h>
#include <stddef.h>

#include "nsnt/mathf.h"
#include "nsnt/trig.h"

static int16_t all_finite(const float *values, uint16_t n)
{
    uint16_t i;
    for (i = 0u; i < n; ++i) {
        if (!nsnt_isfinite(values[i])) {
            return 0;
        }
    }
    return 1;
}

nsnt_check_t nsnt_ref_check(const nsnt_ref_cfg_t *cfg)
{
    if (cfg == NULL) {
        return nsnt_check_make(NSNT_ERR_NULL, 0u, NSNT_WARN_NONE);
    }
    if (cfg->direction != NSNT_DIR_FORWARD && cfg->direction != NSNT_DIR_BACKWARD) {
        return nsnt_check_make(NSNT_ERR_REF_PARAM, 0u, NSNT_WARN_NONE);
    }
    if (cfg->kind == NSNT_REF_LISSAJOUS) {
        const nsnt_lissajous_t *l = &cfg->lissajous;
        const float p[8] = {l->ax_m, l->ay_m, l->wx_radps, l->wy_radps, l->px_rad, l->py_rad, l->cx_m, l->cy_m};
        if (!all_finite(p, 8u)) {
            return nsnt_check_make(NSNT_ERR_NONFINITE, 0u, NSNT_WARN_NONE);
        }
        if (!(nsnt_fabsf(l->ax_m) > 0.0f) && !(nsnt_fabsf(l->ay_m) > 0.0f)) {
            return nsnt_check_make(NSNT_ERR_REF_PARAM, 0u, NSNT_WARN_NONE);
        }
        if (!(nsnt_fabsf(l->ax_m * l->wx_radps) > 0.0f) && !(nsnt_fabsf(l->ay_m * l->wy_radps) > 0.0f)) {
            return nsnt_check_make(NSNT_ERR_REF_SPEED_ZERO, 0u, NSNT_WARN_NONE);
        }
    } else if (cfg->kind == NSNT_REF_LINE) {
        const nsnt_line_t *l = &cfg->line;
        const float p[4] = {l->x0_m, l->y0_m, l->heading_rad, l->speed_mps};
        if (!all_finite(p, 4u)) {
            return nsnt_check_make(NSNT_ERR_NONFINITE, 0u, NSNT_WARN_NONE);
        }
        if (!(l->speed_mps > 0.0f)) {
            return nsnt_check_make(NSNT_ERR_REF_SPEED_ZERO, 0u, NSNT_WARN_NONE);
        }
    } else {
        return nsnt_check_make(NSNT_ERR_REF_PARAM, 0u, NSNT_WARN_NONE);
    }
    return nsnt_check_make(NSNT_OK, 0u, NSNT_WARN_NONE);
}

/* Returns the Lissajous point at the phases phase_x, phase_y [rad]. */
static nsnt_path_point_t lissajous_at(const nsnt_lissajous_t *l, float phase_x, float phase_y)
{
    nsnt_path_point_t p;
    const nsnt_sincos_t scx = nsnt_sincosf(phase_x);
    const nsnt_sincos_t scy = nsnt_sincosf(phase_y);
    const float sx = scx.sine;
    const float sy = scy.sine;
    p.x_m = l->cx_m + l->ax_m * sx;
    p.y_m = l->cy_m + l->ay_m * sy;
    p.dx_mps = l->ax_m * l->wx_radps * scx.cosine;
    p.dy_mps = l->ay_m * l->wy_radps * scy.cosine;
    p.ddx_mps2 = -l->ax_m * l->wx_radps * l->wx_radps * sx;
    p.ddy_mps2 = -l->ay_m * l->wy_radps * l->wy_radps * sy;
    return p;
}

nsnt_path_point_t nsnt_ref_path(const nsnt_ref_cfg_t *cfg, float t_s)
{
    nsnt_path_point_t p;
    if (cfg->kind == NSNT_REF_LINE) {
        const nsnt_line_t *l = &cfg->line;
        const nsnt_sincos_t sc = nsnt_sincosf(l->heading_rad);
        p.dx_mps = l->speed_mps * sc.cosine;
        p.dy_mps = l->speed_mps * sc.sine;
        p.x_m = l->x0_m + p.dx_mps * t_s;
        p.y_m = l->y0_m + p.dy_mps * t_s;
        p.ddx_mps2 = 0.0f;
        p.ddy_mps2 = 0.0f;
    } else {
        const nsnt_lissajous_t *l = &cfg->lissajous;
        p = lissajous_at(l, l->wx_radps * t_s + l->px_rad, l->wy_radps * t_s + l->py_rad);
    }
    return p;
}

nsnt_status_t nsnt_ref_init(nsnt_ref_gen_t *gen, const nsnt_ref_cfg_t *cfg)
{
    static const nsnt_ref_gen_t zero_state; /* no previous heading */
    const nsnt_check_t check = nsnt_ref_check(cfg);
    nsnt_ref_cfg_t c;
    if (gen == NULL) {
        return NSNT_ERR_NULL;
    }
    c = *cfg; /* before the reset: cfg may point into gen */
    *gen = zero_state;
    gen->cfg = c;
    return check.status;
}

/* 2^64 / (2 pi), rounded to the nearest integer. */
#define INV_TWO_PI_Q64 0x28BE60DB9391054Au

/* Returns the high 64 bits of the 128-bit product a * b. */
static uint64_t mul_high_u64(uint64_t a, uint64_t b)
{
    const uint64_t a_lo = a & 0xFFFFFFFFu;
    const uint64_t a_hi = a >> 32u;
    const uint64_t b_lo = b & 0xFFFFFFFFu;
    const uint64_t b_hi = b >> 32u;
    const uint64_t lo_lo = a_lo * b_lo;
    const uint64_t hi_lo = a_hi * b_lo;
    const uint64_t lo_hi = a_lo * b_hi;
    const uint64_t cross = (lo_lo >> 32u) + (hi_lo & 0xFFFFFFFFu) + (lo_hi & 0xFFFFFFFFu);
    return a_hi * b_hi + (hi_lo >> 32u) + (lo_hi >> 32u) + (cross >> 32u);
}

/* Returns frac(w_radps / (2 pi rate_hz)) in turns, times 2^64, modulo 2^64,
 * in integers from the floats' exact mantissas: w = Mw 2^(ew - 24), rate =
 * Mr 2^(er - 24), so the quotient is Mw / Mr 2^(ew - er) / (2 pi), formed
 * to about 60 bits (a phase error below 1e-15 rad per period). */
static uint64_t turns_per_step(float w_radps, float rate_hz)
{
    int ew = 0;
    int er = 0;
    const float mw = frexpf(nsnt_fabsf(w_radps), &ew); /* [0.5, 1), or 0 */
    const float mr = frexpf(rate_hz, &er);
    /* Exact 24-bit integers, converted through 32 bits: a float to 64 bits
     * takes a double routine on some targets. */
    const uint64_t m_w = (uint64_t)(uint32_t)ldexpf(mw, 24);
    const uint64_t m_r = (uint64_t)(uint32_t)ldexpf(mr, 24);
    /* m_w / m_r * 2^63 (m_w / m_r < 2): 39 bits by division, 24 more from the remainder. */
    const uint64_t q39 = (m_w << 39u) / m_r;
    const uint64_t rem = (m_w << 39u) - q39 * m_r;
    const uint64_t q63 = (q39 << 24u) + (rem << 24u) / m_r;
    const uint64_t p = mul_high_u64(q63, INV_TWO_PI_Q64); /* w / (2 pi rate) * 2^(63 - ew + er) */
    const int shift = ew - er + 1;                        /* to 2^64 per turn */
    uint64_t a = 0u;
    if (m_w == 0u || shift >= 64 || shift <= -64) {
        a = 0u; /* no motion, or whole turns per period only, or below 2^-64 turns */
    } else if (shift >= 0) {
        a = p << (unsigned)shift; /* modulo 2^64: whole turns drop out */
    } else {
        a = p >> (unsigned)(-shift);
    }
    return (w_radps < 0.0f) ? (uint64_t)0u - a : a;
}

/* Returns the phase [rad], in [0, 2 pi), of step_turns * step turns. */
static float phase_at(uint64_t step_turns, uint32_t step)
{
    const uint64_t turns = step_turns * (uint64_t)step; /* modulo 2^64: the fraction of a turn */
    return (float)(uint32_t)(turns >> 32u) * (NSNT_TWO_PI_F / 4294967296.0f);
}

nsnt_status_t nsnt_ref_set_rate(nsnt_ref_gen_t *gen, float rate_hz)
{
    if (gen == NULL || !nsnt_isfinite(rate_hz) || !(rate_hz > 0.0f)) {
        return NSNT_ERR_RATE;
    }
    gen->dt_s = 1.0f / rate_hz;
    gen->step_turns_x = turns_per_step(gen->cfg.lissajous.wx_radps, rate_hz);
    gen->step_turns_y = turns_per_step(gen->cfg.lissajous.wy_radps, rate_hz);
    gen->has_rate = 1;
    return NSNT_OK;
}

int32_t nsnt_ref_rebase_heading(nsnt_ref_gen_t *gen)
{
    int32_t turns = 0;
    if (gen->has_last && nsnt_fabsf(gen->theta_last_rad) > NSNT_REF_HEADING_WINDOW_RAD) {
        turns = (int32_t)nsnt_floorf((gen->theta_last_rad + NSNT_PI_F) / NSNT_TWO_PI_F);
        gen->theta_last_rad -= (float)turns * NSNT_TWO_PI_F;
    }
    return turns;
}

static nsnt_status_t sample_point(nsnt_ref_gen_t *gen, const nsnt_path_point_t *pp, nsnt_ref_sample_t *out,
                                  nsnt_sincos_t *heading_sc);

nsnt_status_t nsnt_ref_sample_step(nsnt_ref_gen_t *gen, uint32_t step, nsnt_ref_sample_t *out)
{
    nsnt_sincos_t heading_sc;
    return nsnt_ref_sample_step_sc(gen, step, out, &heading_sc);
}

nsnt_status_t nsnt_ref_sample(nsnt_ref_gen_t *gen, float t_s, nsnt_ref_sample_t *out)
{
    nsnt_sincos_t heading_sc;
    return nsnt_ref_sample_sc(gen, t_s, out, &heading_sc);
}

nsnt_status_t nsnt_ref_sample_step_sc(nsnt_ref_gen_t *gen, uint32_t step, nsnt_ref_sample_t *out,
                                      nsnt_sincos_t *heading_sc)
{
    nsnt_path_point_t p;
    if (!gen->has_rate) {
        return NSNT_ERR_RATE;
    }
    if (gen->cfg.kind == NSNT_REF_LISSAJOUS) {
        const nsnt_lissajous_t *l = &gen->cfg.lissajous;
        p = lissajous_at(l, phase_at(gen->step_turns_x, step) + l->px_rad,
                         phase_at(gen->step_turns_y, step) + l->py_rad);
    } else {
        p = nsnt_ref_path(&gen->cfg, (float)step * gen->dt_s);
    }
    return sample_point(gen, &p, out, heading_sc);
}

nsnt_status_t nsnt_ref_sample_sc(nsnt_ref_gen_t *gen, float t_s, nsnt_ref_sample_t *out, nsnt_sincos_t *heading_sc)
{
    const nsnt_path_point_t p = nsnt_ref_path(&gen->cfg, t_s);
    return sample_point(gen, &p, out, heading_sc);
}

/* The sample at path point p: C2, the continued heading, the velocities,
 * and the heading's sine and cosine, the unit tangent (negated backward). */
static nsnt_status_t sample_point(nsnt_ref_gen_t *gen, const nsnt_path_point_t *pp, nsnt_ref_sample_t *out,
                                  nsnt_sincos_t *heading_sc)
{
    const nsnt_path_point_t p = *pp;
    const float speed2 = p.dx_mps * p.dx_mps + p.dy_mps * p.dy_mps;
    const float speed_mps = nsnt_sqrtf(speed2);
    float inv_speed2, inv_speed, theta_rad;

    if (!(speed_mps >= NSNT_REF_MIN_SPEED_MPS)) {
        return NSNT_ERR_REF_SPEED_ZERO;
    }
    inv_speed2 = 1.0f / speed2;         /* the one division */
    inv_speed = speed_mps * inv_speed2; /* |p'| / |p'|^2 */
    heading_sc->cosine = p.dx_mps * inv_speed;
    heading_sc->sine = p.dy_mps * inv_speed;
    theta_rad = nsnt_atan2f(p.dy_mps, p.dx_mps);
    if (gen->cfg.direction == NSNT_DIR_BACKWARD) {
        theta_rad += NSNT_PI_F; /* the body faces against the direction of travel */
        heading_sc->cosine = -heading_sc->cosine;
        heading_sc->sine = -heading_sc->sine;
    }
    /* atan2 wraps; the outer loop needs a continuous heading (Phi^S is not
     * 2pi-periodic in e_theta), so continue from the previous sample. */
    theta_rad = nsnt_unwrap_near(theta_rad, gen->has_last ? gen->theta_last_rad : 0.0f);
    gen->theta_last_rad = theta_rad;
    gen->has_last = 1;

    out->pose.theta_rad = theta_rad;
    out->pose.x_m = p.x_m;
    out->pose.y_m = p.y_m;
    out->u.v_mps = (gen->cfg.direction == NSNT_DIR_BACKWARD) ? -speed_mps : speed_mps;
    out->u.omega_radps = (p.dx_mps * p.ddy_mps2 - p.dy_mps * p.ddx_mps2) * inv_speed2;
    return NSNT_OK;
}
