/* cascade_q.c - the inner loop (eq. 20, 29) in fixed point. */
#include "nsnt/fixed/cascade_q.h"

/* The bound of a Q32.32 velocity: 2^47 LSB = 32768 [rad/s, m/s]. */
#define CASCADE_Q32_MAX ((int64_t)0x7FFFFFFFFFFFLL)

typedef struct {
    int64_t omega_radps; /* Q32.32 */
    int64_t v_mps;       /* Q32.32 */
} twist_q32_t;

static int64_t sat_q32(int64_t v)
{
    if (v > CASCADE_Q32_MAX) {
        return CASCADE_Q32_MAX;
    }
    if (v < -CASCADE_Q32_MAX) {
        return -CASCADE_Q32_MAX;
    }
    return v;
}

/* Returns a u 2^-frac_bits for a matrix entry a (Q frac_bits, 16 or 24) and
 * |u| <= 2^47 in Q32.32, without a 128-bit product: u = hi 2^32 + lo with
 * |hi| <= 2^15 and 0 <= lo < 2^32, so a hi 2^(32 - frac) < 2^62 and a lo
 * < 2^63. The low part is truncated (an error below 2^-32). */
static int64_t mul_entry(int32_t a, int64_t u, uint16_t frac_bits)
{
    const int64_t hi = (u - (int64_t)(uint32_t)(u & 0xFFFFFFFFLL)) / 4294967296LL; /* exact */
    const int64_t lo = (int64_t)(uint32_t)(u & 0xFFFFFFFFLL);
    const int64_t high_part = (int64_t)a * hi * ((int64_t)1 << (32u - frac_bits));
    const int64_t low_part = ((int64_t)a * lo) / ((int64_t)1 << frac_bits);
    return high_part + low_part;
}

static twist_q32_t apply_q32(nsnt_mat2_q_t m, twist_q32_t u, int16_t *saturated)
{
    twist_q32_t r;
    /* Each sum of two products below 2^63: |a u| 2^-frac <= 2^31 2^47 2^-16. */
    r.omega_radps = sat_q32(mul_entry(m.a11, u.omega_radps, 16u) + mul_entry(m.a12, u.v_mps, 16u));
    r.v_mps = sat_q32(mul_entry(m.a21, u.omega_radps, 24u) + mul_entry(m.a22, u.v_mps, 24u));
    if (r.omega_radps >= CASCADE_Q32_MAX || r.omega_radps <= -CASCADE_Q32_MAX || r.v_mps >= CASCADE_Q32_MAX ||
        r.v_mps <= -CASCADE_Q32_MAX) {
        *saturated = 1;
    }
    return r;
}

static nsnt_twist_q_t to_q16(twist_q32_t u)
{
    nsnt_twist_q_t r;
    r.omega_radps = nsnt_q_round_shift(u.omega_radps, 16u);
    r.v_mps = nsnt_q_round_shift(u.v_mps, 16u);
    return r;
}

int16_t nsnt_cascade_chain_q(const nsnt_chain_q_t *model, const nsnt_q24_t *beta_rad, nsnt_twist_q24_t phi,
                             nsnt_twist_q_t *u_out)
{
    /* Right to left, one 2x2 mat-vec per trailer, as the float twin. A
     * saturated stage is carried on and reported: the caller must not
     * command it. */
    uint16_t i = model->n_trailers;
    int16_t saturated = (int16_t)(nsnt_q_saturated(phi.omega_radps) || nsnt_q_saturated(phi.v_mps));
    twist_q32_t u;
    u.omega_radps = (int64_t)phi.omega_radps * 256;
    u.v_mps = (int64_t)phi.v_mps * 256;
    u_out[i] = to_q16(u);
    while (i > 0u) {
        u = apply_q32(nsnt_hitch_matrix_q(&model->inv[i - 1u], beta_rad[i - 1u]), u, &saturated);
        u_out[i - 1u] = to_q16(u);
        --i;
    }
    return saturated;
}
