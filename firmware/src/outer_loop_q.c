/* outer_loop_q.c - Phi^S (Samson) and Kanayama in fixed point; the laws
 * themselves are described in outer_loop.c. */
#include "nsnt/fixed/outer_loop_q.h"

#include <stddef.h>

/* Returns 1 when the gain converts to Q16.16 unsaturated and not to 0. Boundary. */
static int16_t gain_fits(float k)
{
    return (int16_t)(nsnt_q16_holds(k) && nsnt_q16_from_float(k) != 0);
}

nsnt_check_t nsnt_outer_loop_to_q(const nsnt_outer_loop_cfg_t *cfg, nsnt_outer_loop_q_t *out)
{
    static const nsnt_outer_loop_q_t zero_cfg;
    if (cfg == NULL || out == NULL) {
        return nsnt_check_make(NSNT_ERR_NULL, 0u, NSNT_WARN_NONE);
    }
    *out = zero_cfg;
    out->law = cfg->law;
    if (cfg->law == NSNT_LAW_SAMSON) {
        if (!gain_fits(cfg->samson.k0_pm2) || !gain_fits(2.0f * cfg->samson.xi)) {
            return nsnt_check_make(NSNT_ERR_Q_RANGE, 0u, NSNT_WARN_NONE);
        }
        out->k0_pm2 = nsnt_q16_from_float(cfg->samson.k0_pm2);
        out->two_xi = nsnt_q16_from_float(2.0f * cfg->samson.xi);
    } else {
        if (!gain_fits(cfg->kanayama.kx_ps) || !gain_fits(cfg->kanayama.ky_pm2) ||
            !gain_fits(cfg->kanayama.ktheta_pm)) {
            return nsnt_check_make(NSNT_ERR_Q_RANGE, 0u, NSNT_WARN_NONE);
        }
        out->kx_ps = nsnt_q16_from_float(cfg->kanayama.kx_ps);
        out->ky_pm2 = nsnt_q16_from_float(cfg->kanayama.ky_pm2);
        out->ktheta_pm = nsnt_q16_from_float(cfg->kanayama.ktheta_pm);
    }
    return nsnt_check_make(NSNT_OK, 0u, NSNT_WARN_NONE);
}

nsnt_guidance_error_q_t nsnt_guidance_error_q(const nsnt_pose_q_t *q_Nr, const nsnt_pose_q_t *q_N)
{
    nsnt_guidance_error_q_t e;
    e.theta_rad = nsnt_q_sub(q_Nr->theta_rad, q_N->theta_rad);
    e.x_m = nsnt_q_sub(q_Nr->x_m, q_N->x_m);
    e.y_m = nsnt_q_sub(q_Nr->y_m, q_N->y_m);
    return e;
}

/* The guidance error with its position part in the guidance segment's frame. */
typedef struct {
    nsnt_q24_t theta_rad; /* Q8.24 */
    nsnt_q24_t along_m;   /* Q8.24 */
    nsnt_q24_t across_m;  /* Q8.24 */
} body_error_q_t;

static body_error_q_t body_error(const nsnt_ref_sample_q_t *ref, const nsnt_pose_q_t *q_N)
{
    const nsnt_guidance_error_q_t e = nsnt_guidance_error_q(&ref->pose, q_N);
    nsnt_q24_t s;
    nsnt_q24_t c;
    body_error_q_t b;
    nsnt_q_sincos(q_N->theta_rad, &s, &c);
    b.theta_rad = e.theta_rad;
    b.along_m = nsnt_q_round_shift((int64_t)e.x_m * c + (int64_t)e.y_m * s, 24u);
    b.across_m = nsnt_q_round_shift((int64_t)e.y_m * c - (int64_t)e.x_m * s, 24u);
    return b;
}

static nsnt_twist_q24_t phi_samson(const nsnt_outer_loop_q_t *g, const nsnt_ref_sample_q_t *ref,
                                   const nsnt_pose_q_t *q_N)
{
    const body_error_q_t e = body_error(ref, q_N);
    const nsnt_q24_t w_r = ref->u.omega_radps;
    const nsnt_q24_t v_r = ref->u.v_mps;
    const nsnt_q24_t k0_v = nsnt_q_mul(g->k0_pm2, v_r, 16u); /* k0 v_r [1/(m s)], Q8.24 */
    /* omega_r^2 + k0 v_r^2 in Q16.48 (two terms below 2^62), its square root in Q8.24. */
    const int64_t sum_q48 = (int64_t)w_r * w_r + (int64_t)k0_v * v_r;
    const nsnt_q24_t root = nsnt_q_sat((int64_t)nsnt_q_isqrt64((uint64_t)(sum_q48 > 0 ? sum_q48 : 0)));
    const nsnt_q24_t k_ps = nsnt_q_mul(g->two_xi, root, 16u);
    nsnt_q24_t s_th;
    nsnt_q24_t c_th;
    nsnt_twist_q24_t phi;
    nsnt_q_sincos(e.theta_rad, &s_th, &c_th);
    {
        /* k0 v_r e_across sinc(e_theta): Q24 x Q24 x Q24 in two roundings. */
        const nsnt_q24_t k0_v_across = nsnt_q_mul(k0_v, e.across_m, 24u);
        const nsnt_q24_t coupling = nsnt_q_mul(k0_v_across, nsnt_q_sinc(e.theta_rad), 24u);
        const nsnt_q24_t heading = nsnt_q_mul(k_ps, e.theta_rad, 24u);
        phi.omega_radps = nsnt_q_add(nsnt_q_add(w_r, coupling), heading);
        if (nsnt_q_saturated(k0_v_across) || nsnt_q_saturated(coupling) || nsnt_q_saturated(heading)) {
            phi.omega_radps = (int32_t)NSNT_Q_MAX; /* a term beyond Q8.24: reported, never summed */
        }
    }
    {
        const nsnt_q24_t along = nsnt_q_mul(k_ps, e.along_m, 24u);
        phi.v_mps = nsnt_q_add(nsnt_q_mul(v_r, c_th, 24u), along);
        if (nsnt_q_saturated(along)) {
            phi.v_mps = (int32_t)NSNT_Q_MAX;
        }
    }
    return phi;
}

static nsnt_twist_q24_t phi_kanayama(const nsnt_outer_loop_q_t *g, const nsnt_ref_sample_q_t *ref,
                                     const nsnt_pose_q_t *q_N)
{
    const body_error_q_t e = body_error(ref, q_N);
    const nsnt_q24_t w_r = ref->u.omega_radps;
    const nsnt_q24_t v_r = ref->u.v_mps;
    nsnt_q24_t s_th;
    nsnt_q24_t c_th;
    nsnt_twist_q24_t phi;
    nsnt_q_sincos(e.theta_rad, &s_th, &c_th);
    {
        /* |v_r| on the heading term: see outer_loop.c. All terms in Q24. */
        const nsnt_q24_t lateral = nsnt_q_mul(nsnt_q_mul(v_r, g->ky_pm2, 16u), e.across_m, 24u);
        const nsnt_q24_t heading = nsnt_q_mul(nsnt_q_mul(nsnt_q_abs(v_r), g->ktheta_pm, 16u), s_th, 24u);
        phi.omega_radps = nsnt_q_add(nsnt_q_add(w_r, lateral), heading);
    }
    phi.v_mps = nsnt_q_add(nsnt_q_mul(v_r, c_th, 24u), nsnt_q_mul(g->kx_ps, e.along_m, 16u));
    return phi;
}

nsnt_twist_q24_t nsnt_outer_loop_q(const nsnt_outer_loop_q_t *cfg, const nsnt_ref_sample_q_t *ref,
                                   const nsnt_pose_q_t *q_N)
{
    const nsnt_twist_q24_t zero = {0, 0};
    switch (cfg->law) {
    case NSNT_LAW_SAMSON:
        return phi_samson(cfg, ref, q_N);
    case NSNT_LAW_KANAYAMA:
        return phi_kanayama(cfg, ref, q_N);
    case NSNT_LAW_COUNT:
    default:
        break;
    }
    return zero;
}
