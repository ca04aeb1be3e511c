/* controller_q.c - one period of the control law in fixed point (paper Fig. 2). */
#include "nsnt/fixed/controller_q.h"

#include <stddef.h>

#include "nsnt/fixed/cascade_q.h"

nsnt_check_t nsnt_controller_cfg_to_q(const nsnt_controller_cfg_t *cfg, nsnt_controller_cfg_q_t *out)
{
    nsnt_check_t c;
    uint16_t i;
    if (cfg == NULL || out == NULL) {
        return nsnt_check_make(NSNT_ERR_NULL, 0u, NSNT_WARN_NONE);
    }
    c = nsnt_chain_to_q(&cfg->model, &out->model);
    if (c.status == NSNT_OK) {
        c = nsnt_tractor_to_q(&cfg->tractor, &out->tractor);
    }
    if (c.status == NSNT_OK) {
        c = nsnt_outer_loop_to_q(&cfg->outer, &out->outer);
    }
    for (i = 0u; i < NSNT_MAX_TRAILERS; ++i) {
        /* A limit is at most pi (nsnt_controller_cfg_check): Q8.24 holds it. */
        out->joint_limit_rad[i] = (i < cfg->model.n_trailers) ? nsnt_q24_from_float(cfg->joint_limit_rad[i]) : 0;
    }
    return c;
}

nsnt_pose_q_t nsnt_pose_to_q(const nsnt_pose_t *p)
{
    nsnt_pose_q_t q;
    q.theta_rad = nsnt_q24_from_float(p->theta_rad);
    q.x_m = nsnt_q24_from_float(p->x_m);
    q.y_m = nsnt_q24_from_float(p->y_m);
    return q;
}

nsnt_pose_t nsnt_pose_from_q(const nsnt_pose_q_t *q)
{
    nsnt_pose_t p;
    p.theta_rad = nsnt_q24_to_float(q->theta_rad);
    p.x_m = nsnt_q24_to_float(q->x_m);
    p.y_m = nsnt_q24_to_float(q->y_m);
    return p;
}

void nsnt_controller_input_to_q(uint16_t n_trailers, const float *beta_rad, const nsnt_pose_t *q_N,
                                nsnt_controller_input_q_t *out)
{
    uint16_t i;
    /* A pose beyond the formats (+-128 m, +-128 rad) is no reading either. */
    int16_t finite = (int16_t)(nsnt_q24_holds(q_N->theta_rad) && nsnt_q24_holds(q_N->x_m) && nsnt_q24_holds(q_N->y_m));
    for (i = 0u; i < n_trailers; ++i) {
        finite = (int16_t)(finite && nsnt_q_float_finite(beta_rad[i]));
        out->beta_rad[i] = nsnt_q24_from_float(beta_rad[i]);
    }
    out->q_N = nsnt_pose_to_q(q_N);
    out->finite = finite;
}

/* Returns 1 when a joint angle is at or beyond its configured limit. */
static int16_t joint_limit_reached(const nsnt_controller_cfg_q_t *cfg, const nsnt_q24_t *beta_rad)
{
    uint16_t i;
    for (i = 0u; i < cfg->model.n_trailers; ++i) {
        if (cfg->joint_limit_rad[i] > 0 && nsnt_q_abs(beta_rad[i]) >= cfg->joint_limit_rad[i]) {
            return 1;
        }
    }
    return 0;
}

/* Sets out to no reference, no error and a standstill, field by field (a
 * copy of a zero record would be a memcpy call every period). */
static void clear_out(nsnt_controller_out_q_t *out)
{
    const nsnt_twist_q_t zero = {0, 0};
    const nsnt_twist_q24_t zero24 = {0, 0};
    const nsnt_pose_q_t origin = {0, 0, 0};
    const nsnt_guidance_error_q_t none = {0, 0, 0};
    const nsnt_wheel_speeds_q_t still = {0, 0};
    out->ref.pose = origin;
    out->ref.u = zero24;
    out->e_N = none;
    out->phi = zero24;
    out->u0_raw = zero;
    out->faults = 0u;
    out->status = NSNT_OK;
    out->u0_cmd = zero;
    out->scale = (nsnt_q16_t)NSNT_Q16_ONE;
    out->wheels = still;
    out->jackknife_joints = 0u;
}

nsnt_status_t nsnt_controller_compute_step_q(const nsnt_controller_cfg_q_t *cfg, nsnt_ref_gen_q_t *gen, uint32_t step,
                                             const nsnt_controller_input_q_t *in, nsnt_controller_out_q_t *out)
{
    const uint16_t n = cfg->model.n_trailers;
    nsnt_twist_q_t u_chain[NSNT_MAX_TRAILERS + 1];
    nsnt_twist_wide_q_t u0_wide;
    nsnt_scaled_command_q_t scaled;
    int16_t saturated;

    clear_out(out);
    if (nsnt_ref_sample_step_q(gen, step, &out->ref) != NSNT_OK) {
        out->faults |= NSNT_FAULT_REFERENCE;
        out->status = NSNT_ERR_REF_SPEED_ZERO;
        return out->status;
    }
    out->e_N = nsnt_guidance_error_q(&out->ref.pose, &in->q_N);
    if (!in->finite) {
        /* The float twin reports the error of its NaN pose: no error here. */
        const nsnt_guidance_error_q_t none = {0, 0, 0};
        out->e_N = none;
        out->faults |= NSNT_FAULT_SENSOR;
        out->status = NSNT_ERR_SENSOR;
        return out->status;
    }

    out->phi = nsnt_outer_loop_q(&cfg->outer, &out->ref, &in->q_N);                           /* outer loop */
    saturated = nsnt_cascade_chain_q(&cfg->model, in->beta_rad, out->phi, u_chain, &u0_wide); /* eq. (20)/(29) */
    out->u0_raw = u_chain[0];                                     /* saturated beyond Q16.16 */
    scaled = nsnt_velocity_scale_wide_q(&cfg->tractor, &u0_wide); /* wheel limits, before narrowing */
    if (saturated || scaled.saturated) {
        /* Past the formats' range (a tiny model offset, a huge error): the
         * saturated numbers are no command. Zero, and the fault that stops. */
        out->faults |= NSNT_FAULT_NONFINITE_CMD;
        out->status = NSNT_ERR_Q_SATURATED;
        return out->status;
    }
    out->u0_cmd = scaled.u0s;
    out->scale = scaled.scale;
    out->wheels = scaled.wheels;
    out->jackknife_joints = nsnt_jackknife_count_q(n, u_chain);
    if (joint_limit_reached(cfg, in->beta_rad)) {
        out->faults |= NSNT_FAULT_JOINT_LIMIT;
        out->status = NSNT_ERR_JOINT_LIMIT;
        return out->status;
    }
    out->status = NSNT_OK;
    return NSNT_OK;
}

static nsnt_twist_t twist_from_q(nsnt_twist_q_t u)
{
    nsnt_twist_t f;
    f.omega_radps = nsnt_q16_to_float(u.omega_radps);
    f.v_mps = nsnt_q16_to_float(u.v_mps);
    return f;
}

void nsnt_controller_out_q_to_telemetry(const nsnt_controller_out_q_t *out, uint32_t step, float dt_s,
                                        uint16_t n_trailers, const float *beta_rad, const nsnt_pose_q_t *q_N,
                                        nsnt_telemetry_t *tm)
{
    uint16_t i;
    tm->t_s = (float)step * dt_s;
    tm->n_trailers = n_trailers;
    for (i = 0u; i < n_trailers; ++i) {
        tm->beta_rad[i] = beta_rad[i];
    }
    tm->q_N = nsnt_pose_from_q(q_N);
    tm->ref.pose = nsnt_pose_from_q(&out->ref.pose);
    tm->ref.u.omega_radps = nsnt_q24_to_float(out->ref.u.omega_radps);
    tm->ref.u.v_mps = nsnt_q24_to_float(out->ref.u.v_mps);
    tm->e_N.theta_rad = nsnt_q24_to_float(out->e_N.theta_rad);
    tm->e_N.x_m = nsnt_q24_to_float(out->e_N.x_m);
    tm->e_N.y_m = nsnt_q24_to_float(out->e_N.y_m);
    tm->phi.omega_radps = nsnt_q24_to_float(out->phi.omega_radps);
    tm->phi.v_mps = nsnt_q24_to_float(out->phi.v_mps);
    tm->u0_raw = twist_from_q(out->u0_raw);
    tm->u0_cmd = twist_from_q(out->u0_cmd);
    tm->scale = nsnt_q16_to_float(out->scale);
    tm->wheel_right_radps = nsnt_q16_to_float(out->wheels.right_radps);
    tm->wheel_left_radps = nsnt_q16_to_float(out->wheels.left_radps);
    tm->jackknife_joints = out->jackknife_joints;
    tm->faults = out->faults;
    tm->status = out->status;
}
