/* selftest_main.c - the control core on a bare Cortex-M (NSNT_ARM_TARGET): the cascade
 * identity of Theorem 1 on a 20-trailer chain, and experiment EA closed
 * through the 100 Hz task. Exit status 0 when both hold, and the figures on
 * the semihosting console. */
#include <math.h>
#include <stdint.h>

#include "hal_selftest.h"
#include "nsnt/cascade.h"
#include "nsnt/control_task.h"
#include "nsnt/kinematics.h"
#include "nsnt_ea_scenario.h" /* generated from scenarios/EA.yaml */
#include "semihost.h"

/* Writes "label value unit" with value printed as an integer. */
static void report(const char *label, uint32_t value, const char *unit)
{
    semihost_write0(label);
    semihost_write_u32(value);
    semihost_write0(unit);
}

/* Returns the worst relative |u_N - Phi| through a 20-trailer chain, in ppm. */
static uint32_t cascade_identity_ppm(void)
{
    nsnt_chain_t c;
    float beta[NSNT_MAX_TRAILERS];
    nsnt_twist_t u[NSNT_MAX_TRAILERS + 1];
    const nsnt_twist_t phi = {0.3f, -0.2f};
    uint16_t i;
    float err;
    c.n_trailers = NSNT_MAX_TRAILERS;
    for (i = 0u; i < NSNT_MAX_TRAILERS; ++i) {
        c.L_m[i] = 0.2f + 0.01f * (float)(i % 7u);
        c.Lh_m[i] = 0.6f * c.L_m[i];
        beta[i] = 0.05f * (float)((int16_t)(i % 5u) - 2);
    }
    nsnt_chain_propagate(&c, beta, nsnt_cascade(&c, beta, phi), u);
    err = hypotf(u[c.n_trailers].omega_radps - phi.omega_radps, u[c.n_trailers].v_mps - phi.v_mps) /
          hypotf(phi.omega_radps, phi.v_mps);
    return (uint32_t)(err * 1.0e6f);
}

static nsnt_control_task_t g_task; /* static storage, as on the robot */

/* Runs EA of Table I (scenarios/EA.yaml) for 120 s; returns the final
 * position error in um. */
static uint32_t experiment_ea_um(int16_t *finite)
{
    const nsnt_controller_cfg_t *cfg = &nsnt_ea_controller;
    const float beta0[3] = {0.0f, 0.0f, 0.0f};
    nsnt_ref_gen_t gen;
    nsnt_ref_sample_t r0;
    nsnt_pose_t q;
    uint32_t k;

    (void)nsnt_ref_init(&gen, &cfg->reference);
    (void)nsnt_ref_sample(&gen, 0.0f, &r0);
    q.theta_rad = r0.pose.theta_rad + 0.1f;
    q.x_m = r0.pose.x_m + 0.05f;
    q.y_m = r0.pose.y_m - 0.05f;
    hal_selftest_reset(&cfg->model, &cfg->tractor, beta0, &q);
    if (nsnt_control_task_init(&g_task, cfg).status != NSNT_OK) {
        *finite = 0;
        return UINT32_MAX;
    }
    *finite = 1;
    for (k = 0u; k < 12000u; ++k) {
        q = hal_selftest_pose(); /* the state the step at t_k sees */
        (void)nsnt_control_task_step(&g_task);
        if (!isfinite(g_task.telemetry.wheel_right_radps) || !isfinite(g_task.telemetry.wheel_left_radps)) {
            *finite = 0;
        }
        hal_selftest_advance(0.01f, 10u);
    }
    /* Reference and pose of the last period, both at t = 119.99 s. */
    return (uint32_t)(1.0e6f * hypotf(g_task.telemetry.ref.pose.x_m - q.x_m, g_task.telemetry.ref.pose.y_m - q.y_m));
}

int main(void)
{
    int16_t finite = 0;
    const uint32_t identity_ppm = cascade_identity_ppm();
    const uint32_t ea_um = experiment_ea_um(&finite);
    int32_t failures = 0;
    semihost_write0("nsnt self-test (" NSNT_ARM_TARGET ")\n");
    report("nsnt self-test: cascade identity N=20: ", identity_ppm, " ppm\n");
    report("nsnt self-test: EA final guidance position error after 120 s: ", ea_um, " um\n");
    if (identity_ppm > 100u) {
        semihost_write0("FAIL: u_N differs from Phi by more than 100 ppm\n");
        ++failures;
    }
    if (!finite || ea_um >= 1000u) {
        semihost_write0("FAIL: EA did not converge below 1 mm with finite commands\n");
        ++failures;
    }
    if (failures == 0) {
        semihost_write0("nsnt self-test: PASS\n");
    }
    return failures;
}
