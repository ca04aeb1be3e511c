/* cascade_q.c - the inner loop (eq. 20, 29) in fixed point. */
#include "nsnt/fixed/cascade_q.h"

int16_t nsnt_cascade_chain_q(const nsnt_chain_q_t *model, const nsnt_q24_t *beta_rad, nsnt_twist_q_t phi,
                             nsnt_twist_q_t *u_out)
{
    /* Right to left, one 2x2 mat-vec per trailer, as the float twin. A
     * saturated stage is carried on (it stays at the bound or shrinks) and
     * reported: the caller must not command it. */
    uint16_t i = model->n_trailers;
    int16_t saturated = nsnt_twist_saturated_q(phi);
    u_out[i] = phi;
    while (i > 0u) {
        u_out[i - 1u] = nsnt_mat2_apply_q(nsnt_hitch_matrix_q(&model->inv[i - 1u], beta_rad[i - 1u]), u_out[i]);
        saturated = (int16_t)(saturated || nsnt_twist_saturated_q(u_out[i - 1u]));
        --i;
    }
    return saturated;
}
