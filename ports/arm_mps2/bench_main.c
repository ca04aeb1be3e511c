/* bench_main.c - the 100 Hz control task on a bare Cortex-M as it runs on the
 * robot: the core's pose estimator on (nsnt_control_task_use_estimator),
 * wheel speeds and joint angles measured every period, a camera fix every
 * 40 ms (25 Hz). The configuration is EA's (scenarios/EA.yaml); for
 * NSNT_BENCH_N other than EA's three trailers its chain, in the controller's
 * model and in the estimator, is replaced by NSNT_BENCH_N equal trailers
 * (L = 0.3 m, Lh = 0.15 m, as bench/step_bench.c does).
 *
 * Each of the NSNT_BENCH_PERIODS steps runs between the two period markers
 * (bench_markers.h), the instruction-count plugin's bounds of a period. The
 * console says the target, N, the core, the periods run and the final
 * tracking error; exit status 0 when every step returned NSNT_OK with finite
 * wheel commands, 1 otherwise (and which step first did not), 2 when the
 * configuration is refused. */
#include <math.h>
#include <stdint.h>

#include "bench_markers.h"
#include "hal_selftest.h"
#include "nsnt/control_task.h"
#include "nsnt_ea_scenario.h" /* generated from scenarios/EA.yaml */
#include "semihost.h"

#ifndef NSNT_BENCH_N
#error "NSNT_BENCH_N (number of trailers) is set by ports/arm_mps2/CMakeLists.txt"
#endif
#ifndef NSNT_BENCH_PERIODS
#error "NSNT_BENCH_PERIODS is set by ports/arm_mps2/CMakeLists.txt"
#endif
#ifndef NSNT_BENCH_CORE_FIXED
#define NSNT_BENCH_CORE_FIXED 0
#endif

#define BENCH_PERIOD_S         0.01f  /* the task's 100 Hz */
#define BENCH_CAMERA_PERIOD_US 40000u /* 25 Hz */
#define BENCH_MODEL_SUBSTEPS   2u     /* Euler steps of the vehicle model per period */

static nsnt_control_task_t g_task; /* static storage, as on the robot */

/* Replaces chain by n equal trailers when n is not EA's own length. */
static void bench_chain(nsnt_chain_t *chain, uint16_t n)
{
    uint16_t i;
    if (n == chain->n_trailers) {
        return;
    }
    chain->n_trailers = n;
    for (i = 0u; i < n; ++i) {
        chain->L_m[i] = 0.3f;
        chain->Lh_m[i] = 0.15f;
    }
}

static void say(const char *label, uint32_t value)
{
    semihost_write0(label);
    semihost_write_u32(value);
    semihost_write0("\n");
}

int main(void)
{
    static nsnt_controller_cfg_t cfg;
    static nsnt_estimator_cfg_t est;
    const float beta0[NSNT_MAX_TRAILERS] = {0.0f};
    nsnt_ref_gen_t gen;
    nsnt_ref_sample_t r0;
    nsnt_pose_t q;
    uint32_t k, failed_at = 0u, failures = 0u;

    cfg = nsnt_ea_controller;
    est = nsnt_ea_estimator;
    bench_chain(&cfg.model, (uint16_t)NSNT_BENCH_N);
    bench_chain(&est.chain, (uint16_t)NSNT_BENCH_N);

    semihost_write0("nsnt bench (" NSNT_ARM_TARGET ")\n");
    say("n_trailers ", (uint32_t)NSNT_BENCH_N);
    semihost_write0(NSNT_BENCH_CORE_FIXED ? "core fixed\n" : "core float\n");

    (void)nsnt_ref_init(&gen, &cfg.reference);
    (void)nsnt_ref_sample(&gen, 0.0f, &r0);
    q.theta_rad = r0.pose.theta_rad + 0.1f;
    q.x_m = r0.pose.x_m + 0.05f;
    q.y_m = r0.pose.y_m - 0.05f;
    hal_selftest_reset(&est.chain, &est.tractor, beta0, &q);
    hal_selftest_camera(BENCH_CAMERA_PERIOD_US);
    if (nsnt_control_task_init(&g_task, &cfg).status != NSNT_OK) {
        semihost_write0("FAIL: the controller configuration is refused\n");
        return 2;
    }
#if NSNT_BENCH_CORE_FIXED
    if (nsnt_control_task_use_core(&g_task, NSNT_CORE_FIXED).status != NSNT_OK) {
        semihost_write0("FAIL: the fixed-point core is refused\n");
        return 2;
    }
#endif
    if (nsnt_control_task_use_estimator(&g_task, &est, NSNT_EA_STOP_RAMP_S).status != NSNT_OK) {
        semihost_write0("FAIL: the estimator configuration is refused\n");
        return 2;
    }

    for (k = 0u; k < (uint32_t)NSNT_BENCH_PERIODS; ++k) {
        nsnt_status_t status;
        nsnt_bench_period_begin();
        status = nsnt_control_task_step(&g_task);
        nsnt_bench_period_end();
        if (status != NSNT_OK || !isfinite(g_task.telemetry.wheel_right_radps) ||
            !isfinite(g_task.telemetry.wheel_left_radps)) {
            if (failures == 0u) {
                failed_at = k;
            }
            ++failures;
        }
        q = hal_selftest_pose(); /* the pose this step saw (the model moves next) */
        hal_selftest_advance(BENCH_PERIOD_S, BENCH_MODEL_SUBSTEPS);
    }

    say("periods ", k);
    say("final_error_um ",
        (uint32_t)(1.0e6f * hypotf(g_task.telemetry.ref.pose.x_m - q.x_m, g_task.telemetry.ref.pose.y_m - q.y_m)));
    if (failures > 0u) {
        say("FAIL: steps not NSNT_OK or with a non-finite command: ", failures);
        say("first at period ", failed_at);
        return 1;
    }
    semihost_write0("nsnt bench: done\n");
    return 0;
}
