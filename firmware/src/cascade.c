/* cascade.c - the inner loop of the cascade-like controller (paper eq. 20, 29). */
#include "nsnt/cascade.h"

void nsnt_cascade_chain(const nsnt_chain_t *model, const float *beta_rad, nsnt_twist_t phi, nsnt_twist_t *u_out)
{
    nsnt_chain_coeffs_t k;
    nsnt_sincos_t beta_sc[NSNT_MAX_TRAILERS];
    nsnt_chain_coeffs_init(model, &k);
    nsnt_sincosf_array(beta_rad, beta_sc, model->n_trailers);
    nsnt_cascade_chain_sc(&k, beta_sc, phi, u_out);
}

void nsnt_cascade_chain_sc(const nsnt_chain_coeffs_t *k, const nsnt_sincos_t *beta_sc, nsnt_twist_t phi,
                           nsnt_twist_t *u_out)
{
    /* Right to left: u_N = phi, u_{i-1} = J^_i^-1(beta_i) u_i down to u_0.
     * Each step is one 2x2 mat-vec: O(N), and no product matrix whose
     * entries grow like prod(L_i/|Lh_i|) is ever formed. */
    uint16_t i = k->n_trailers;
    u_out[i] = phi;
    while (i > 0u) {
        const uint16_t j = (uint16_t)(i - 1u);
        u_out[j] = nsnt_hitch_apply_sc(k->L_over_Lh[j], k->inv_Lh_pm[j], k->L_m[j], beta_sc[j], u_out[i]);
        --i;
    }
}

nsnt_twist_t nsnt_cascade(const nsnt_chain_t *model, const float *beta_rad, nsnt_twist_t phi)
{
    nsnt_twist_t u[NSNT_MAX_TRAILERS + 1];
    nsnt_cascade_chain(model, beta_rad, phi, u);
    return u[0];
}
