/* kinematics_q.c - J_i, J_i^-1 and the chain in fixed point (eq. 3-5). */
#include "nsnt/fixed/kinematics_q.h"

#include <stddef.h>

/* Returns 1 when v converts to Q16.16 without saturating and not to 0. */
static int16_t q16_fits(float v)
{
    return (int16_t)(nsnt_q16_holds(v) && nsnt_q16_from_float(v) != 0);
}

/* Fills h from (a, b) [m]; returns 1 when every coefficient fits. Boundary. */
static int16_t hitch_to_q(float a_m, float b_m, nsnt_hitch_q_t *h)
{
    const float ratio = a_m / b_m;
    const float inv_m = 1.0f / b_m;
    if (!q16_fits(ratio) || !q16_fits(inv_m) || !nsnt_q24_holds(a_m) || nsnt_q24_from_float(a_m) == 0) {
        return 0;
    }
    h->ratio = nsnt_q16_from_float(ratio);
    h->inv_m = nsnt_q16_from_float(inv_m);
    h->len_m = nsnt_q24_from_float(a_m);
    return 1;
}

nsnt_check_t nsnt_chain_to_q(const nsnt_chain_t *chain, nsnt_chain_q_t *out)
{
    uint16_t i;
    if (chain == NULL || out == NULL) {
        return nsnt_check_make(NSNT_ERR_NULL, 0u, NSNT_WARN_NONE);
    }
    out->n_trailers = chain->n_trailers;
    for (i = 0u; i < chain->n_trailers && i < NSNT_MAX_TRAILERS; ++i) {
        if (!hitch_to_q(chain->Lh_m[i], chain->L_m[i], &out->fwd[i]) ||
            !hitch_to_q(chain->L_m[i], chain->Lh_m[i], &out->inv[i])) {
            return nsnt_check_make(NSNT_ERR_Q_RANGE, (uint16_t)(i + 1u), NSNT_WARN_NONE);
        }
    }
    return nsnt_check_make(NSNT_OK, 0u, NSNT_WARN_NONE);
}

nsnt_mat2_q_t nsnt_hitch_matrix_q(const nsnt_hitch_q_t *h, nsnt_q24_t beta_rad)
{
    nsnt_q24_t s;
    nsnt_q24_t c;
    nsnt_mat2_q_t m;
    nsnt_q_sincos(beta_rad, &s, &c);
    m.a11 = -nsnt_q_mul(h->ratio, c, 24u); /* Q16 x Q24 -> Q16 */
    m.a12 = nsnt_q_mul(h->inv_m, s, 24u);  /* Q16 x Q24 -> Q16 */
    m.a21 = nsnt_q_mul(h->len_m, s, 24u);  /* Q24 x Q24 -> Q24, |a s| < 128 */
    m.a22 = c;                             /* Q24 */
    return m;
}

nsnt_twist_q_t nsnt_mat2_apply_q(nsnt_mat2_q_t m, nsnt_twist_q_t u)
{
    /* Each row's two products summed in 64 bits, rounded once. */
    nsnt_twist_q_t r;
    r.omega_radps = nsnt_q_round_shift((int64_t)m.a11 * u.omega_radps + (int64_t)m.a12 * u.v_mps, 16u);
    r.v_mps = nsnt_q_round_shift((int64_t)m.a21 * u.omega_radps + (int64_t)m.a22 * u.v_mps, 24u);
    return r;
}

int16_t nsnt_twist_saturated_q(nsnt_twist_q_t u)
{
    return (int16_t)(nsnt_q_saturated(u.omega_radps) || nsnt_q_saturated(u.v_mps));
}

int16_t nsnt_chain_propagate_q(const nsnt_chain_q_t *chain, const nsnt_q24_t *beta_rad, nsnt_twist_q_t u0,
                               nsnt_twist_q_t *u_out)
{
    uint16_t i;
    int16_t saturated = nsnt_twist_saturated_q(u0);
    u_out[0] = u0;
    for (i = 0u; i < chain->n_trailers; ++i) {
        u_out[i + 1u] = nsnt_mat2_apply_q(nsnt_hitch_matrix_q(&chain->fwd[i], beta_rad[i]), u_out[i]);
        saturated = (int16_t)(saturated || nsnt_twist_saturated_q(u_out[i + 1u]));
    }
    return saturated;
}

/* Returns x 2^exp2 (Q32.32) in Q16.16, rounded, saturated. */
static nsnt_q16_t narrow(int64_t x, uint16_t exp2)
{
    uint16_t up;
    if (exp2 < 16u) {
        return nsnt_q_round_shift(x, (uint16_t)(16u - exp2));
    }
    up = (uint16_t)(exp2 - 16u); /* x 2^up in Q16.16 */
    if (up >= 31u || ((x < 0) ? -x : x) > ((int64_t)NSNT_Q_MAX >> up)) {
        return (x < 0) ? -(int32_t)NSNT_Q_MAX : ((x > 0) ? (int32_t)NSNT_Q_MAX : 0);
    }
    return (nsnt_q16_t)(x * ((int64_t)1 << up));
}

nsnt_twist_q_t nsnt_twist_narrow_q(const nsnt_twist_wide_q_t *u)
{
    nsnt_twist_q_t r;
    r.omega_radps = narrow(u->omega_radps, u->exp2);
    r.v_mps = narrow(u->v_mps, u->exp2);
    return r;
}

uint16_t nsnt_jackknife_count_q(uint16_t n_trailers, const nsnt_twist_q_t *u)
{
    uint16_t i;
    uint16_t count = 0u;
    for (i = 1u; i <= n_trailers; ++i) {
        if ((u[i - 1u].v_mps < 0 && u[i].v_mps > 0) || (u[i - 1u].v_mps > 0 && u[i].v_mps < 0)) {
            ++count;
        }
    }
    return count;
}
