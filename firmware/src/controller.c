/* controller.c - one period of the cascade-like control law (paper Fig. 2). */
#include "nsnt/controller.h"

#include <stddef.h>

#include "nsnt/cascade.h"
#include "nsnt/kinematics.h"
#include "nsnt/mathf.h"
#include "nsnt/velocity_scaling.h"

static uint16_t or_warnings(uint16_t acc, nsnt_check_t c)
{
    return (uint16_t)(acc | c.warnings);
}

nsnt_check_t nsnt_controller_cfg_check(const nsnt_controller_cfg_t *cfg)
{
    nsnt_check_t parts[4];
    uint16_t warnings = NSNT_WARN_NONE;
    uint16_t i;

    if (cfg == NULL) {
        return nsnt_check_make(NSNT_ERR_NULL, 0u, NSNT_WARN_NONE);
    }
    parts[0] = nsnt_chain_check(&cfg->model);
    parts[1] = nsnt_tractor_check(&cfg->tractor);
    parts[2] = nsnt_outer_loop_check(&cfg->outer);
    parts[3] = nsnt_ref_check(&cfg->reference);
    for (i = 0u; i < 4u; ++i) {
        warnings = or_warnings(warnings, parts[i]);
    }
    for (i = 0u; i < 4u; ++i) {
        if (parts[i].status != NSNT_OK) {
            return nsnt_check_make(parts[i].status, parts[i].trailer_index, warnings);
        }
    }
    if (!nsnt_isfinite(cfg->rate_hz) || !(cfg->rate_hz > 0.0f)) {
        return nsnt_check_make(NSNT_ERR_RATE, 0u, warnings);
    }
    for (i = 0u; i < cfg->model.n_trailers; ++i) {
        const float limit_rad = cfg->joint_limit_rad[i];
        const int16_t none = (int16_t)(nsnt_isfinite(limit_rad) && !(limit_rad > 0.0f) && !(limit_rad < 0.0f));
        if (!none && !(nsnt_isfinite(limit_rad) && limit_rad > 0.0f && limit_rad <= NSNT_PI_F)) {
            return nsnt_check_make(NSNT_ERR_JOINT_LIMIT_CFG, (uint16_t)(i + 1u), warnings);
        }
    }
    return nsnt_check_make(NSNT_OK, 0u, warnings);
}

/* Returns 1 when a joint angle is at or beyond its configured limit. */
static int16_t joint_limit_reached(const nsnt_controller_cfg_t *cfg, const float *beta_rad)
{
    uint16_t i;
    for (i = 0u; i < cfg->model.n_trailers; ++i) {
        if (cfg->joint_limit_rad[i] > 0.0f && nsnt_fabsf(beta_rad[i]) >= cfg->joint_limit_rad[i]) {
            return 1;
        }
    }
    return 0;
}

static int16_t inputs_finite(uint16_t n, const nsnt_controller_input_t *in)
{
    uint16_t i;
    for (i = 0u; i < n; ++i) {
        if (!nsnt_isfinite(in->beta_rad[i])) {
            return 0;
        }
    }
    return (int16_t)(nsnt_isfinite(in->q_N.theta_rad) && nsnt_isfinite(in->q_N.x_m) && nsnt_isfinite(in->q_N.y_m));
}

static int16_t twist_finite(nsnt_twist_t u)
{
    return (int16_t)(nsnt_isfinite(u.omega_radps) && nsnt_isfinite(u.v_mps));
}

void nsnt_controller_command_zero(nsnt_telemetry_t *tm)
{
    const nsnt_twist_t zero = {0.0f, 0.0f};
    tm->u0_cmd = zero;
    tm->scale = 1.0f;
    tm->wheel_right_radps = 0.0f;
    tm->wheel_left_radps = 0.0f;
    tm->jackknife_joints = 0u;
}

void nsnt_controller_coeffs_init(const nsnt_controller_cfg_t *cfg, nsnt_controller_coeffs_t *k)
{
    nsnt_chain_coeffs_init(&cfg->model, &k->model);
    nsnt_tractor_coeffs_init(&cfg->tractor, &k->tractor);
}

static nsnt_status_t compute(const nsnt_controller_cfg_t *cfg, const nsnt_controller_coeffs_t *k, nsnt_ref_gen_t *gen,
                             float t_s, const uint32_t *step, const nsnt_controller_input_t *in,
                             const nsnt_sincos_t *beta_sc, nsnt_telemetry_t *tm);

/* compute() with the constants and the joint angles' sines derived here. */
static nsnt_status_t compute_own(const nsnt_controller_cfg_t *cfg, nsnt_ref_gen_t *gen, float t_s, const uint32_t *step,
                                 const nsnt_controller_input_t *in, nsnt_telemetry_t *tm)
{
    nsnt_controller_coeffs_t k;
    nsnt_sincos_t beta_sc[NSNT_MAX_TRAILERS];
    nsnt_controller_coeffs_init(cfg, &k);
    nsnt_sincosf_array(in->beta_rad, beta_sc, cfg->model.n_trailers);
    return compute(cfg, &k, gen, t_s, step, in, beta_sc, tm);
}

nsnt_status_t nsnt_controller_compute(const nsnt_controller_cfg_t *cfg, nsnt_ref_gen_t *gen, float t_s,
                                      const nsnt_controller_input_t *in, nsnt_telemetry_t *tm)
{
    return compute_own(cfg, gen, t_s, NULL, in, tm);
}

nsnt_status_t nsnt_controller_compute_step(const nsnt_controller_cfg_t *cfg, nsnt_ref_gen_t *gen, uint32_t step,
                                           const nsnt_controller_input_t *in, nsnt_telemetry_t *tm)
{
    return compute_own(cfg, gen, (float)step * (1.0f / cfg->rate_hz), &step, in, tm);
}

nsnt_status_t nsnt_controller_compute_step_sc(const nsnt_controller_cfg_t *cfg, const nsnt_controller_coeffs_t *k,
                                              nsnt_ref_gen_t *gen, uint32_t step, const nsnt_controller_input_t *in,
                                              const nsnt_sincos_t *beta_sc, nsnt_telemetry_t *tm)
{
    /* The generator's 1 / rate once it has one: the same float as 1.0f / rate_hz. */
    const float dt_s = gen->has_rate ? gen->dt_s : 1.0f / cfg->rate_hz;
    return compute(cfg, k, gen, (float)step * dt_s, &step, in, beta_sc, tm);
}

/* One period at t_s; the reference at period *step when step is not NULL,
 * else at t_s. */
static nsnt_status_t compute(const nsnt_controller_cfg_t *cfg, const nsnt_controller_coeffs_t *k, nsnt_ref_gen_t *gen,
                             float t_s, const uint32_t *step, const nsnt_controller_input_t *in,
                             const nsnt_sincos_t *beta_sc, nsnt_telemetry_t *tm)
{
    const uint16_t n = cfg->model.n_trailers;
    const nsnt_twist_t zero = {0.0f, 0.0f};
    nsnt_twist_t u_chain[NSNT_MAX_TRAILERS + 1];
    nsnt_scaled_command_t scaled;
    nsnt_sincos_t ref_heading_sc;
    nsnt_status_t status;
    uint16_t i;

    tm->t_s = t_s;
    tm->n_trailers = n;
    for (i = 0u; i < n; ++i) {
        tm->beta_rad[i] = in->beta_rad[i];
    }
    tm->q_N = in->q_N;
    tm->phi = zero;
    tm->u0_raw = zero;
    tm->faults = NSNT_FAULT_NONE;
    nsnt_controller_command_zero(tm);

    status = (step != NULL) ? nsnt_ref_sample_step_sc(gen, *step, &tm->ref, &ref_heading_sc)
                            : nsnt_ref_sample_sc(gen, t_s, &tm->ref, &ref_heading_sc);
    if (status != NSNT_OK) {
        /* No reference at this instant: report it as zero, not as the
         * previous period's. */
        const nsnt_ref_sample_t none = {{0.0f, 0.0f, 0.0f}, {0.0f, 0.0f}};
        const nsnt_guidance_error_t no_error = {0.0f, 0.0f, 0.0f};
        tm->ref = none;
        tm->e_N = no_error;
        tm->faults |= NSNT_FAULT_REFERENCE;
        tm->status = status;
        return status;
    }
    tm->e_N = nsnt_guidance_error(&tm->ref.pose, &in->q_N);
    if (!inputs_finite(n, in)) {
        tm->faults |= NSNT_FAULT_SENSOR;
        tm->status = NSNT_ERR_SENSOR;
        return NSNT_ERR_SENSOR;
    }

    tm->phi = nsnt_outer_loop_sc(&cfg->outer, &tm->ref, ref_heading_sc, &in->q_N); /* outer loop */
    nsnt_cascade_chain_sc(&k->model, beta_sc, tm->phi, u_chain);                   /* eq. (20)/(29) */
    tm->u0_raw = u_chain[0];
    scaled = nsnt_velocity_scale_k(&k->tractor, tm->u0_raw); /* wheel limits */
    if (!twist_finite(scaled.u0s) || !nsnt_isfinite(scaled.wheels.right_radps) ||
        !nsnt_isfinite(scaled.wheels.left_radps)) {
        /* Reachable when a model offset is tiny and a joint angle huge: the
         * J^-1 product overflows. Never hand the wheels a NaN. */
        tm->faults |= NSNT_FAULT_NONFINITE_CMD;
        tm->status = NSNT_ERR_NONFINITE;
        return NSNT_ERR_NONFINITE;
    }
    if (!nsnt_isfinite(scaled.scale)) {
        /* A finite wheel speed over omega_m overflowed: u0 / inf is a zero
         * that is not a command. Reported, never passed off as one. */
        tm->faults |= NSNT_FAULT_NONFINITE_CMD;
        tm->status = NSNT_ERR_SCALE_OVERFLOW;
        return NSNT_ERR_SCALE_OVERFLOW;
    }
    tm->u0_cmd = scaled.u0s;
    tm->scale = scaled.scale;
    tm->wheel_right_radps = scaled.wheels.right_radps;
    tm->wheel_left_radps = scaled.wheels.left_radps;

    /* Jackknife monitor (footnote 1) on the model's prediction of the
     * commanded motion: the cascade's own steps, since scaling by 1/s > 0
     * changes no sign. */
    tm->jackknife_joints = nsnt_jackknife_count(n, u_chain, NULL);
    if (joint_limit_reached(cfg, in->beta_rad)) {
        tm->faults |= NSNT_FAULT_JOINT_LIMIT;
        tm->status = NSNT_ERR_JOINT_LIMIT;
        return NSNT_ERR_JOINT_LIMIT;
    }
    tm->status = NSNT_OK;
    return NSNT_OK;
}
