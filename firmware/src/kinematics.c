/* kinematics.c - J_i, J_i^-1 and their use along the chain (paper eq. 3-5). */
#include "nsnt/kinematics.h"

#include <stddef.h>

/* J_i and J_i^-1 share one shape (eq. 3-4): with (a, b) = (L, Lh) it is
 * J_i^-1, with (a, b) = (Lh, L) it is J_i:
 *   [ -(a/b) cos(beta)   sin(beta)/b ]
 *   [      a sin(beta)   cos(beta)   ]  */
static nsnt_mat2_t hitch_matrix(float a_m, float b_m, float beta_rad)
{
    const nsnt_sincos_t sc = nsnt_sincosf(beta_rad);
    const float c = sc.cosine;
    const float s = sc.sine;
    nsnt_mat2_t m;
    m.a11 = -(a_m / b_m) * c;
    m.a12 = s / b_m;
    m.a21 = a_m * s;
    m.a22 = c;
    return m;
}

void nsnt_chain_coeffs_init(const nsnt_chain_t *chain, nsnt_chain_coeffs_t *k)
{
    uint16_t i;
    k->n_trailers = chain->n_trailers;
    for (i = 0u; i < chain->n_trailers; ++i) {
        const float L = chain->L_m[i];
        const float Lh = chain->Lh_m[i];
        k->L_m[i] = L;
        k->Lh_m[i] = Lh;
        k->L_over_Lh[i] = L / Lh;
        k->inv_Lh_pm[i] = 1.0f / Lh;
        k->Lh_over_L[i] = Lh / L;
        k->inv_L_pm[i] = 1.0f / L;
    }
}

nsnt_mat2_t nsnt_J(float L_m, float Lh_m, float beta_rad)
{
    return hitch_matrix(Lh_m, L_m, beta_rad);
}

nsnt_mat2_t nsnt_J_inv(float L_m, float Lh_m, float beta_rad)
{
    return hitch_matrix(L_m, Lh_m, beta_rad);
}

nsnt_twist_t nsnt_mat2_apply(nsnt_mat2_t m, nsnt_twist_t u)
{
    nsnt_twist_t r;
    r.omega_radps = m.a11 * u.omega_radps + m.a12 * u.v_mps;
    r.v_mps = m.a21 * u.omega_radps + m.a22 * u.v_mps;
    return r;
}

nsnt_twist_t nsnt_J_apply(float L_m, float Lh_m, float beta_rad, nsnt_twist_t u_prev)
{
    return nsnt_mat2_apply(nsnt_J(L_m, Lh_m, beta_rad), u_prev);
}

nsnt_twist_t nsnt_J_inv_apply(float L_m, float Lh_m, float beta_rad, nsnt_twist_t u_i)
{
    return nsnt_mat2_apply(nsnt_J_inv(L_m, Lh_m, beta_rad), u_i);
}

void nsnt_chain_propagate(const nsnt_chain_t *chain, const float *beta_rad, nsnt_twist_t u0, nsnt_twist_t *u_out)
{
    nsnt_chain_coeffs_t k;
    nsnt_sincos_t beta_sc[NSNT_MAX_TRAILERS];
    nsnt_chain_coeffs_init(chain, &k);
    nsnt_sincosf_array(beta_rad, beta_sc, chain->n_trailers);
    nsnt_chain_propagate_sc(&k, beta_sc, u0, u_out);
}

void nsnt_chain_propagate_sc(const nsnt_chain_coeffs_t *k, const nsnt_sincos_t *beta_sc, nsnt_twist_t u0,
                             nsnt_twist_t *u_out)
{
    uint16_t i;
    u_out[0] = u0;
    for (i = 0u; i < k->n_trailers; ++i) {
        u_out[i + 1u] =
            nsnt_hitch_apply_sc(k->Lh_over_L[i], k->inv_L_pm[i], k->Lh_m[i], beta_sc[i], u_out[i]); /* J_i */
    }
}

void nsnt_shape_rates(uint16_t n_trailers, const nsnt_twist_t *u, float *beta_dot_radps)
{
    uint16_t i;
    for (i = 0u; i < n_trailers; ++i) {
        beta_dot_radps[i] = u[i].omega_radps - u[i + 1u].omega_radps;
    }
}

uint16_t nsnt_jackknife_count(uint16_t n_trailers, const nsnt_twist_t *u, uint16_t *first_joint)
{
    uint16_t i;
    uint16_t count = 0u;
    uint16_t first = 0u;
    for (i = 1u; i <= n_trailers; ++i) {
        if (u[i - 1u].v_mps * u[i].v_mps < 0.0f) {
            if (count == 0u) {
                first = i;
            }
            ++count;
        }
    }
    if (first_joint != NULL) {
        *first_joint = first;
    }
    return count;
}
