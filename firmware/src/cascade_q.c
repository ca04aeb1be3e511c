/* cascade_q.c - the inner loop (eq. 20, 29) in fixed point. */
#include "nsnt/fixed/cascade_q.h"

/* A Q32.32 velocity is kept below 2^46 LSB (16384 rad/s or m/s) before a
 * stage: beyond it the pair is halved and its exponent raised. */
#define CASCADE_Q32_LIMIT ((int64_t)1 << 46)

/* Returns a u 2^-frac_bits for a matrix entry a (Q frac_bits, 16 or 24) and
 * |u| < 2^46 in Q32.32, without a 128-bit product: u = hi 2^32 + lo with
 * |hi| <= 2^14 and 0 <= lo < 2^32, so a hi 2^(32 - frac) < 2^61 and a lo
 * < 2^63. The low part is truncated (an error below 2^-32). */
static int64_t mul_entry(int32_t a, int64_t u, uint16_t frac_bits)
{
    const int32_t hi = (int32_t)((u - (int64_t)(uint32_t)(u & 0xFFFFFFFFLL)) / 4294967296LL); /* exact */
    const int64_t lo = (int64_t)(uint32_t)(u & 0xFFFFFFFFLL);
    const int64_t high_part = (int64_t)a * hi * ((int64_t)1 << (32u - frac_bits)); /* a 32 x 32 product */
    const int64_t low_part = ((int64_t)a * lo) / ((int64_t)1 << frac_bits);
    return high_part + low_part;
}

static int64_t abs64(int64_t v)
{
    return (v < 0) ? -v : v;
}

/* m u: each sum of two products below 2^62 (|a u| 2^-frac < 2^31 2^46
 * 2^-16), then halved, with the exponent raised, until both are below
 * the limit again. */
static void apply_wide(nsnt_mat2_q_t m, nsnt_twist_wide_q_t *u)
{
    int64_t omega = mul_entry(m.a11, u->omega_radps, 16u) + mul_entry(m.a12, u->v_mps, 16u);
    int64_t v = mul_entry(m.a21, u->omega_radps, 24u) + mul_entry(m.a22, u->v_mps, 24u);
    while (abs64(omega) >= CASCADE_Q32_LIMIT || abs64(v) >= CASCADE_Q32_LIMIT) {
        omega /= 2;
        v /= 2;
        ++u->exp2;
    }
    u->omega_radps = omega;
    u->v_mps = v;
}

int16_t nsnt_cascade_chain_q(const nsnt_chain_q_t *model, const nsnt_q24_t *beta_rad, nsnt_twist_q24_t phi,
                             nsnt_twist_q_t *u_out, nsnt_twist_wide_q_t *u0_wide)
{
    /* Right to left, one 2x2 mat-vec per trailer, as the float twin. No
     * stage saturates: the pair shares an exponent that grows with it. */
    uint16_t i = model->n_trailers;
    nsnt_twist_wide_q_t u;
    u.omega_radps = (int64_t)phi.omega_radps * 256;
    u.v_mps = (int64_t)phi.v_mps * 256;
    u.exp2 = 0u;
    u_out[i] = nsnt_twist_narrow_q(&u);
    while (i > 0u) {
        apply_wide(nsnt_hitch_matrix_q(&model->inv[i - 1u], beta_rad[i - 1u]), &u);
        u_out[i - 1u] = nsnt_twist_narrow_q(&u);
        --i;
    }
    *u0_wide = u;
    return (int16_t)(nsnt_q_saturated(phi.omega_radps) || nsnt_q_saturated(phi.v_mps));
}
