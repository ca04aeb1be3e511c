/* outer_loop.c - unicycle tracking laws for the guidance segment.
 *
 * Phi^S: C. Samson, "Time-varying feedback stabilization of car-like wheeled
 * mobile robots", IJRR 1993, in the form of Canudas de Wit et al. and of the
 * paper's Sec. VI. Kanayama: Y. Kanayama, Y. Kimura, F. Miyazaki, T. Noguchi,
 * "A stable tracking control method for an autonomous mobile robot", ICRA 1990.
 */
#include "nsnt/outer_loop.h"

#include <stddef.h>

#include "nsnt/mathf.h"

static int16_t gain_ok(float k)
{
    return (int16_t)(nsnt_isfinite(k) && k > 0.0f);
}

nsnt_check_t nsnt_outer_loop_check(const nsnt_outer_loop_cfg_t *cfg)
{
    if (cfg == NULL) {
        return nsnt_check_make(NSNT_ERR_NULL, 0u, NSNT_WARN_NONE);
    }
    switch (cfg->law) {
    case NSNT_LAW_SAMSON:
        if (!gain_ok(cfg->samson.k0_pm2) || !gain_ok(cfg->samson.xi)) {
            return nsnt_check_make(NSNT_ERR_GAIN, 0u, NSNT_WARN_NONE);
        }
        break;
    case NSNT_LAW_KANAYAMA:
        if (!gain_ok(cfg->kanayama.kx_ps) || !gain_ok(cfg->kanayama.ky_pm2) || !gain_ok(cfg->kanayama.ktheta_pm)) {
            return nsnt_check_make(NSNT_ERR_GAIN, 0u, NSNT_WARN_NONE);
        }
        break;
    case NSNT_LAW_COUNT:
    default:
        return nsnt_check_make(NSNT_ERR_LAW, 0u, NSNT_WARN_NONE);
    }
    return nsnt_check_make(NSNT_OK, 0u, NSNT_WARN_NONE);
}

nsnt_guidance_error_t nsnt_guidance_error(const nsnt_pose_t *q_Nr, const nsnt_pose_t *q_N)
{
    nsnt_guidance_error_t e;
    e.theta_rad = q_Nr->theta_rad - q_N->theta_rad;
    e.x_m = q_Nr->x_m - q_N->x_m;
    e.y_m = q_Nr->y_m - q_N->y_m;
    return e;
}

/* The guidance error with its position part in the guidance segment's frame. */
typedef struct {
    float theta_rad;  /* e_theta, not wrapped */
    nsnt_sincos_t th; /* sin(e_theta), cos(e_theta) */
    float along_m;    /* along the segment's axis (e~2 of Sec. VI, e_x of Kanayama) */
    float across_m;   /* to its left (e~3 of Sec. VI, e_y of Kanayama) */
} body_error_t;

/* The body-frame error, from one reduction (the heading of q_N): the sine
 * and cosine of e_theta = theta_Nr - theta_N follow from those of the two
 * headings by the difference formulas, to within 2e-7 of direct ones. */
static body_error_t body_error(const nsnt_ref_sample_t *ref, nsnt_sincos_t ref_sc, const nsnt_pose_t *q_N)
{
    const nsnt_guidance_error_t e = nsnt_guidance_error(&ref->pose, q_N);
    const nsnt_sincos_t q = nsnt_sincosf(q_N->theta_rad);
    body_error_t b;
    b.theta_rad = e.theta_rad;
    b.th.sine = ref_sc.sine * q.cosine - ref_sc.cosine * q.sine;
    b.th.cosine = ref_sc.cosine * q.cosine + ref_sc.sine * q.sine;
    b.along_m = e.x_m * q.cosine + e.y_m * q.sine;
    b.across_m = -e.x_m * q.sine + e.y_m * q.cosine;
    return b;
}

static nsnt_twist_t samson(const nsnt_samson_gains_t *gains, const nsnt_ref_sample_t *ref, nsnt_sincos_t ref_sc,
                           const nsnt_pose_t *q_N)
{
    const body_error_t e = body_error(ref, ref_sc, q_N);
    const float w_r = ref->u.omega_radps;
    const float v_r = ref->u.v_mps;
    /* k1 = k2 = 2 xi sqrt(omega_r^2 + k0 v_r^2): the gain scheduling of Sec. VI. */
    const float k_ps = 2.0f * gains->xi * nsnt_sqrtf(w_r * w_r + gains->k0_pm2 * v_r * v_r);
    nsnt_twist_t phi;
    /* Phi^S is not 2pi-periodic in e_theta; the reference heading must be
     * continuous (reference.c keeps it so), or e_theta jumps by 2pi. */
    phi.omega_radps =
        w_r + gains->k0_pm2 * v_r * e.across_m * nsnt_sinc_given_sin(e.theta_rad, e.th.sine) + k_ps * e.theta_rad;
    phi.v_mps = v_r * e.th.cosine + k_ps * e.along_m;
    return phi;
}

static nsnt_twist_t kanayama(const nsnt_kanayama_gains_t *gains, const nsnt_ref_sample_t *ref, nsnt_sincos_t ref_sc,
                             const nsnt_pose_t *q_N)
{
    const body_error_t e = body_error(ref, ref_sc, q_N);
    const float w_r = ref->u.omega_radps;
    const float v_r = ref->u.v_mps;
    nsnt_twist_t phi;
    /* The original law multiplies the heading term by v_r, which makes
     * V_dot = -kx ex^2 - v_r ktheta sin^2(e_th)/ky indefinite when driving
     * backward (v_r < 0). With |v_r| it stays negative semi-definite in both
     * directions, and the law is unchanged for v_r > 0. */
    phi.omega_radps = w_r + v_r * gains->ky_pm2 * e.across_m + nsnt_fabsf(v_r) * gains->ktheta_pm * e.th.sine;
    phi.v_mps = v_r * e.th.cosine + gains->kx_ps * e.along_m;
    return phi;
}

nsnt_twist_t nsnt_phi_samson(const nsnt_samson_gains_t *gains, const nsnt_ref_sample_t *ref, const nsnt_pose_t *q_N)
{
    return samson(gains, ref, nsnt_sincosf(ref->pose.theta_rad), q_N);
}

nsnt_twist_t nsnt_phi_kanayama(const nsnt_kanayama_gains_t *gains, const nsnt_ref_sample_t *ref, const nsnt_pose_t *q_N)
{
    return kanayama(gains, ref, nsnt_sincosf(ref->pose.theta_rad), q_N);
}

nsnt_twist_t nsnt_outer_loop_sc(const nsnt_outer_loop_cfg_t *cfg, const nsnt_ref_sample_t *ref,
                                nsnt_sincos_t ref_heading_sc, const nsnt_pose_t *q_N)
{
    nsnt_twist_t zero = {0.0f, 0.0f};
    switch (cfg->law) {
    case NSNT_LAW_SAMSON:
        return samson(&cfg->samson, ref, ref_heading_sc, q_N);
    case NSNT_LAW_KANAYAMA:
        return kanayama(&cfg->kanayama, ref, ref_heading_sc, q_N);
    case NSNT_LAW_COUNT:
    default:
        break;
    }
    return zero;
}

nsnt_twist_t nsnt_outer_loop(const nsnt_outer_loop_cfg_t *cfg, const nsnt_ref_sample_t *ref, const nsnt_pose_t *q_N)
{
    return nsnt_outer_loop_sc(cfg, ref, nsnt_sincosf(ref->pose.theta_rad), q_N);
}

const char *nsnt_law_name(nsnt_law_t law)
{
    switch (law) {
    case NSNT_LAW_SAMSON:
        return "samson";
    case NSNT_LAW_KANAYAMA:
        return "kanayama";
    case NSNT_LAW_COUNT:
    default:
        break;
    }
    return "?";
}
