/* control_task.c - the periodic control task: HAL in, control law, HAL out. */
#include "nsnt/control_task.h"

#include <math.h>
#include <stddef.h>

#include "nsnt/fast_loop.h"
#include "nsnt/hal.h"
#include "nsnt/mathf.h"

/* The numeric kernels the task calls, each dispatched to the core the task
 * runs (nsnt_control_task_use_core); everything around them is one code
 * path. The fixed core's inputs and outputs cross the float boundary here. */

#if NSNT_WITH_FIXED_CORE
static int16_t fixed_core(const nsnt_control_task_t *task)
{
    return (int16_t)(task->core == NSNT_CORE_FIXED);
}
#endif

/* Writes the sines and cosines of the joint angles that the float core's
 * predictor and cascade share; the fixed core forms its own in integers. */
static void kernel_joint_trig(const nsnt_control_task_t *task, const float *beta_rad, nsnt_sincos_t *beta_sc,
                              uint16_t n)
{
#if NSNT_WITH_FIXED_CORE
    if (fixed_core(task)) {
        return;
    }
#else
    (void)task;
#endif
    nsnt_sincosf_array(beta_rad, beta_sc, n);
}

/* Predicts the estimate to now_us with the wheel speeds and joint angles
 * read (beta_sc: their sines and cosines, for the float core). */
static nsnt_status_t kernel_predict(nsnt_control_task_t *task, uint32_t now_us, nsnt_wheel_speeds_t wheels,
                                    const float *beta_rad, const nsnt_sincos_t *beta_sc)
{
#if NSNT_WITH_FIXED_CORE
    if (fixed_core(task)) {
        const uint16_t n = task->cfg.model.n_trailers;
        nsnt_q24_t beta_q[NSNT_MAX_TRAILERS];
        nsnt_wheel_speeds_q_t w;
        uint16_t i;
        int16_t finite = (int16_t)(nsnt_q_float_finite(wheels.right_radps) && nsnt_q_float_finite(wheels.left_radps));
        for (i = 0u; i < n; ++i) {
            finite = (int16_t)(finite && nsnt_q_float_finite(beta_rad[i]));
            beta_q[i] = nsnt_q24_from_float(beta_rad[i]);
        }
        w.right_radps = nsnt_q16_from_float(wheels.right_radps);
        w.left_radps = nsnt_q16_from_float(wheels.left_radps);
        return nsnt_estimator_predict_q(&task->estimator_q, now_us, w, beta_q, finite);
    }
#endif
    return nsnt_estimator_predict_sc(&task->estimator, now_us, wheels, beta_rad, beta_sc);
}

static nsnt_fuse_result_t kernel_fuse(nsnt_control_task_t *task, const nsnt_pose_t *z, uint32_t capture_us)
{
#if NSNT_WITH_FIXED_CORE
    if (fixed_core(task)) {
        const nsnt_pose_q_t zq = nsnt_pose_to_q(z);
        const int16_t finite =
            (int16_t)(nsnt_q_float_finite(z->theta_rad) && nsnt_q_float_finite(z->x_m) && nsnt_q_float_finite(z->y_m));
        return nsnt_estimator_fuse_q(&task->estimator_q, &zq, capture_us, finite);
    }
#endif
    return nsnt_estimator_fuse(&task->estimator, z, capture_us);
}

/* Brings the estimate's heading within pi of the reference's at the task's
 * period (a sample of the same instant the controller samples). */
static void kernel_align_to_reference(nsnt_control_task_t *task)
{
#if NSNT_WITH_FIXED_CORE
    if (fixed_core(task)) {
        nsnt_ref_sample_q_t ref;
        if (nsnt_ref_sample_step_q(&task->ref_gen_q, task->step, &ref) == NSNT_OK) {
            nsnt_estimator_align_heading_q(&task->estimator_q, ref.pose.theta_rad);
        }
        return;
    }
#endif
    {
        nsnt_ref_sample_t ref;
        if (nsnt_ref_sample_step(&task->ref_gen, task->step, &ref) == NSNT_OK) {
            nsnt_estimator_align_heading(&task->estimator, ref.pose.theta_rad);
        }
    }
}

static nsnt_pose_t kernel_pose(const nsnt_control_task_t *task)
{
#if NSNT_WITH_FIXED_CORE
    if (fixed_core(task)) {
        const nsnt_pose_q_t p = nsnt_estimator_pose_q(&task->estimator_q);
        return nsnt_pose_from_q(&p);
    }
#endif
    return nsnt_estimator_pose(&task->estimator);
}

static int16_t kernel_has_fix(const nsnt_control_task_t *task)
{
#if NSNT_WITH_FIXED_CORE
    if (fixed_core(task)) {
        return nsnt_estimator_has_fix_q(&task->estimator_q);
    }
#endif
    return nsnt_estimator_has_fix(&task->estimator);
}

static int16_t kernel_silent(const nsnt_control_task_t *task, uint32_t now_us)
{
#if NSNT_WITH_FIXED_CORE
    if (fixed_core(task)) {
        return nsnt_estimator_silent_q(&task->estimator_q, now_us);
    }
#endif
    return nsnt_estimator_silent(&task->estimator, now_us);
}

static void kernel_rebase(nsnt_control_task_t *task, uint32_t newest_us)
{
#if NSNT_WITH_FIXED_CORE
    if (fixed_core(task)) {
        nsnt_estimator_rebase_q(&task->estimator_q, newest_us);
        return;
    }
#endif
    nsnt_estimator_rebase(&task->estimator, newest_us);
}

/* Writes the estimator's camera counters into the telemetry record. */
static void kernel_camera_counts(const nsnt_control_task_t *task, nsnt_telemetry_t *tm)
{
#if NSNT_WITH_FIXED_CORE
    if (fixed_core(task)) {
        tm->camera_accepted = task->estimator_q.accepted;
        tm->camera_rejected = task->estimator_q.rejected;
        tm->camera_reacquired = task->estimator_q.reacquired;
        return;
    }
#endif
    tm->camera_accepted = task->estimator.accepted;
    tm->camera_rejected = task->estimator.rejected;
    tm->camera_reacquired = task->estimator.reacquired;
}

/* Takes whole turns off the reference heading past its window, and as many
 * off the estimate's; returns the turns. */
static int32_t kernel_rebase_heading(nsnt_control_task_t *task)
{
    int32_t turns;
#if NSNT_WITH_FIXED_CORE
    if (fixed_core(task)) {
        turns = nsnt_ref_rebase_heading_q(&task->ref_gen_q);
        if (turns != 0 && task->use_estimator) {
            const nsnt_q24_t theta_rad = nsnt_estimator_pose_q(&task->estimator_q).theta_rad;
            nsnt_estimator_align_heading_q(&task->estimator_q,
                                           nsnt_q_sat((int64_t)theta_rad - (int64_t)turns * NSNT_Q24_TWO_PI));
        }
        return turns;
    }
#endif
    turns = nsnt_ref_rebase_heading(&task->ref_gen);
    if (turns != 0 && task->use_estimator) {
        const float theta_rad = nsnt_estimator_pose(&task->estimator).theta_rad;
        nsnt_estimator_align_heading(&task->estimator, theta_rad - (float)turns * NSNT_TWO_PI_F);
    }
    return turns;
}

/* One period of the control law into tm. The fixed core takes the
 * estimate's own pose (no float round trip) when the estimator supplies it. */
static nsnt_status_t kernel_compute(nsnt_control_task_t *task, const nsnt_controller_input_t *in,
                                    const nsnt_sincos_t *beta_sc, int16_t inputs_ok, nsnt_telemetry_t *tm)
{
#if NSNT_WITH_FIXED_CORE
    if (fixed_core(task)) {
        const uint16_t n = task->cfg.model.n_trailers;
        nsnt_controller_input_q_t in_q;
        nsnt_controller_out_q_t out;
        nsnt_controller_input_to_q(n, in->beta_rad, &in->q_N, &in_q);
        if (task->use_estimator && inputs_ok) {
            in_q.q_N = nsnt_estimator_pose_q(&task->estimator_q);
        }
        (void)nsnt_controller_compute_step_q(&task->cfg_q, &task->ref_gen_q, task->step, &in_q, &out);
        nsnt_controller_out_q_to_telemetry(&out, task->step, task->dt_s, n, in->beta_rad, &in_q.q_N, tm);
        if (!in_q.finite) {
            tm->q_N = in->q_N; /* the reading as it was: missing or not finite */
        }
        return out.status;
    }
#endif
    (void)inputs_ok;
    return nsnt_controller_compute_step_sc(&task->cfg, &task->coeffs, &task->ref_gen, task->step, in, beta_sc, tm);
}

#if NSNT_WITH_FIXED_CORE
/* Forms the fixed core's configuration, reference and (when used)
 * estimator from the task's float ones, the estimator started at now_us.
 * Changes nothing unless all of them convert. */
static nsnt_check_t fixed_core_setup(nsnt_control_task_t *task)
{
    static nsnt_controller_cfg_q_t cfg_q;
    static nsnt_ref_gen_q_t gen_q;
    static nsnt_estimator_cfg_q_t est_q;
    nsnt_check_t check = nsnt_controller_cfg_to_q(&task->cfg, &cfg_q);
    if (check.status == NSNT_OK) {
        check = nsnt_ref_gen_to_q(&task->ref_gen, &gen_q);
    }
    if (check.status == NSNT_OK && task->use_estimator) {
        check = nsnt_estimator_cfg_to_q(&task->estimator.cfg, &est_q);
    }
    if (check.status != NSNT_OK) {
        return check;
    }
    task->cfg_q = cfg_q;
    task->ref_gen_q = gen_q;
    if (task->use_estimator) {
        nsnt_estimator_init_q(&task->estimator_q, &est_q, nsnt_hal_time_us());
    }
    return check;
}
#endif

nsnt_check_t nsnt_control_task_use_core(nsnt_control_task_t *task, nsnt_core_t core)
{
    if (task == NULL) {
        return nsnt_check_make(NSNT_ERR_NULL, 0u, NSNT_WARN_NONE);
    }
    if (!task->initialised) {
        return nsnt_check_make(NSNT_ERR_NOT_INITIALISED, 0u, NSNT_WARN_NONE);
    }
#if NSNT_WITH_FLOAT_CORE
    if (core == NSNT_CORE_FLOAT) {
        task->core = NSNT_CORE_FLOAT;
        return nsnt_check_make(NSNT_OK, 0u, NSNT_WARN_NONE);
    }
#endif
#if NSNT_WITH_FIXED_CORE
    if (core == NSNT_CORE_FIXED) {
        const nsnt_check_t check = fixed_core_setup(task);
        if (check.status == NSNT_OK) {
            task->core = NSNT_CORE_FIXED;
        }
        return check;
    }
#endif
    return nsnt_check_make(NSNT_ERR_CORE_UNAVAILABLE, 0u, NSNT_WARN_NONE);
}

nsnt_check_t nsnt_control_task_init(nsnt_control_task_t *task, const nsnt_controller_cfg_t *cfg)
{
    static const nsnt_control_task_t zero_state; /* uninitialised, counters at 0, no stop ramp */
    nsnt_controller_cfg_t c;
    nsnt_check_t check;
    if (task == NULL || cfg == NULL) {
        return nsnt_check_make(NSNT_ERR_NULL, 0u, NSNT_WARN_NONE);
    }
    c = *cfg; /* before the reset: cfg may point into task */
    *task = zero_state;
    check = nsnt_controller_cfg_check(&c);
    if (check.status != NSNT_OK) {
        return check;
    }
    task->cfg = c;
    nsnt_controller_coeffs_init(&task->cfg, &task->coeffs);
    task->dt_s = 1.0f / c.rate_hz;
    task->period_us = (uint32_t)(1.0e6f / c.rate_hz + 0.5f);
    (void)nsnt_ref_init(&task->ref_gen, &task->cfg.reference); /* already checked above */
    (void)nsnt_ref_set_rate(&task->ref_gen, c.rate_hz);
    task->initialised = 1;
    task->core = NSNT_CORE_FLOAT;
#if !NSNT_WITH_FLOAT_CORE
    {
        /* The fixed core alone: the configuration must convert. */
        const nsnt_check_t fixed = nsnt_control_task_use_core(task, NSNT_CORE_FIXED);
        if (fixed.status != NSNT_OK) {
            task->initialised = 0;
            return nsnt_check_make(fixed.status, fixed.trailer_index, check.warnings);
        }
    }
#endif
    return check;
}

nsnt_check_t nsnt_control_task_use_estimator(nsnt_control_task_t *task, const nsnt_estimator_cfg_t *cfg,
                                             float stop_ramp_s)
{
    nsnt_check_t check;
    if (task == NULL || cfg == NULL) {
        return nsnt_check_make(NSNT_ERR_NULL, 0u, NSNT_WARN_NONE);
    }
    if (!task->initialised) {
        return nsnt_check_make(NSNT_ERR_NOT_INITIALISED, 0u, NSNT_WARN_NONE);
    }
    check = nsnt_estimator_check(cfg);
    if (check.status == NSNT_OK && nsnt_stop_ramp_check(stop_ramp_s).status != NSNT_OK) {
        check = nsnt_check_make(NSNT_ERR_STOP_RAMP, 0u, check.warnings);
    }
    if (check.status != NSNT_OK) {
        return check;
    }
    if (cfg->chain.n_trailers != task->cfg.model.n_trailers) {
        return nsnt_check_make(NSNT_ERR_N_RANGE, 0u, check.warnings);
    }
    {
        /* Each step counts at least one period of silence, whatever the clock says. */
        nsnt_estimator_cfg_t own = *cfg;
        own.period_us = task->period_us;
#if NSNT_WITH_FIXED_CORE
        if (fixed_core(task)) {
            static nsnt_estimator_cfg_q_t own_q;
            const nsnt_check_t fixed = nsnt_estimator_cfg_to_q(&own, &own_q);
            if (fixed.status != NSNT_OK) {
                return nsnt_check_make(fixed.status, fixed.trailer_index, check.warnings);
            }
            nsnt_estimator_init_q(&task->estimator_q, &own_q, nsnt_hal_time_us());
        }
#endif
        nsnt_estimator_init(&task->estimator, &own, nsnt_hal_time_us());
    }
    task->stop_ramp_s = stop_ramp_s;
    task->use_estimator = 1;
    return check;
}

/* Largest number of camera samples fused in one period: 25 Hz into 100 Hz
 * gives at most one, jitter two; more means a backlog not worth the time. */
#define NSNT_CAMERA_SAMPLES_PER_PERIOD 4u

/* Runs the estimator for this period at HAL time now_us: predict with
 * odometry, fuse what the camera sent. Returns NSNT_OK, NSNT_ERR_SENSOR,
 * NSNT_ERR_ESTIMATE_NONFINITE, NSNT_ERR_NO_FIX or NSNT_ERR_CAMERA_SILENT, and
 * writes the estimate to q_N. */
static nsnt_status_t estimate_pose(nsnt_control_task_t *task, uint32_t now_us, const float *beta_rad,
                                   const nsnt_sincos_t *beta_sc, int16_t joint_angles_ok, nsnt_pose_t *q_N)
{
    nsnt_wheel_speeds_t wheels;
    nsnt_pose_t z;
    uint32_t capture_us;
    uint16_t n = 0u;
    uint16_t fused = 0u;
    nsnt_status_t status = NSNT_OK;

    if (!joint_angles_ok || nsnt_hal_read_wheel_speeds(&wheels.right_radps, &wheels.left_radps) != NSNT_OK) {
        wheels.right_radps = NAN; /* the predictor keeps its pose and says so */
        wheels.left_radps = NAN;
    }
    status = kernel_predict(task, now_us, wheels, beta_rad, beta_sc);
    while (n < NSNT_CAMERA_SAMPLES_PER_PERIOD && nsnt_hal_read_camera_pose(&z, &capture_us) == NSNT_OK) {
        const nsnt_fuse_result_t r = kernel_fuse(task, &z, capture_us);
        if (r == NSNT_FUSE_ACCEPTED || r == NSNT_FUSE_FIRST_FIX || r == NSNT_FUSE_REACQUIRED) {
            ++fused;
        }
        if (r == NSNT_FUSE_FIRST_FIX) {
            /* The camera's heading is wrapped, the reference's continuous:
             * start the estimate on the reference's side of +-pi, or Phi^S
             * (not 2pi-periodic in e_theta) would turn a full circle.
             * Sampling the reference at this period here changes nothing
             * for the controller, which samples the same instant. A
             * re-acquisition needs none: it continues the estimate's own
             * heading (the camera's unwrapped near it). */
            kernel_align_to_reference(task);
        }
        ++n;
    }
    task->telemetry.camera_fused = fused;
    kernel_camera_counts(task, &task->telemetry);
    *q_N = kernel_pose(task);
    if (status != NSNT_OK && kernel_has_fix(task) && kernel_silent(task, now_us) && !task->stopping) {
        /* A sensor fault zeroes this period, but must not hide the camera's
         * silence: the stop starts at the timeout, so that the ramp has run
         * on when the readings come back, not begun at the full command. */
        task->stopping = 1;
        task->stop_step = task->step;
    }
    if (status != NSNT_OK) {
        /* NSNT_ERR_SENSOR: without odometry the estimate freezes while the
         * vehicle moves; the caller treats it like a missing reading (zero
         * command). NSNT_ERR_ESTIMATE_NONFINITE: the estimate dropped its
         * fix (even if a camera sample of this period restarted it, this
         * period's command is zero). */
        return status;
    }
    if (!kernel_has_fix(task)) {
        return NSNT_ERR_NO_FIX;
    }
    if (kernel_silent(task, now_us)) {
        return NSNT_ERR_CAMERA_SILENT;
    }
    return status;
}

/* Scales the command of tm by the controlled-stop ramp (the reaction
 * NSNT_REACT_TASK_RAMP_HOLD of the fault policy, nsnt/fast_loop.h). */
static void apply_stop_ramp(const nsnt_control_task_t *task, nsnt_telemetry_t *tm)
{
    const float f = nsnt_stop_ramp_factor(task->step - task->stop_step, task->dt_s, task->stop_ramp_s);
    /* Scaling u0 keeps every segment on its current curvature (the same
     * argument as for the velocity scaling block): a stop along the path. */
    tm->stop_factor = f;
    tm->u0_cmd.omega_radps *= f;
    tm->u0_cmd.v_mps *= f;
    tm->wheel_right_radps *= f;
    tm->wheel_left_radps *= f;
    tm->faults |= NSNT_FAULT_CAMERA_SILENT;
}

nsnt_status_t nsnt_control_task_rearm(nsnt_control_task_t *task)
{
    /* Clearing the stop while the camera is still silent would restart the
     * ramp at factor 1: the full tracking command, on odometry alone, with
     * the large error of a reference that ran on. The stop stays latched
     * (its ramp goes on, then holds zero) until a re-arm finds the camera
     * live again. */
    if (task->use_estimator && kernel_has_fix(task) && kernel_silent(task, nsnt_hal_time_us())) {
        return NSNT_ERR_CAMERA_SILENT;
    }
    task->stopping = 0;
    task->stop_step = 0u;
    return NSNT_OK;
}

nsnt_task_start_t nsnt_control_task_start(nsnt_control_task_t *task, uint32_t start_at_us)
{
    int32_t elapsed_us;
    if (task == NULL || !task->initialised) {
        return NSNT_TASK_START_NOT_INITIALISED;
    }
    /* Restarting the reference under a latched stop would restart its ramp
     * from the step counter: the operator re-arms first. */
    if (task->stopping) {
        return NSNT_TASK_START_STOPPING;
    }
    elapsed_us = nsnt_clock_elapsed(nsnt_hal_time_us(), start_at_us);
    if (elapsed_us > NSNT_TASK_START_MAX_PAST_US) {
        return NSNT_TASK_START_TOO_OLD;
    }
    if (elapsed_us < -NSNT_TASK_START_MAX_FUTURE_US) {
        return NSNT_TASK_START_TOO_FAR_AHEAD;
    }
    task->start_at_us = start_at_us;
    task->clock = NSNT_TASK_CLOCK_WAITING;
    return NSNT_TASK_START_TAKEN;
}

int16_t nsnt_control_task_started(const nsnt_control_task_t *task)
{
    return (int16_t)(task != NULL && task->clock == NSNT_TASK_CLOCK_STARTED);
}

nsnt_tune_result_t nsnt_control_task_tune(nsnt_control_task_t *task, nsnt_tunable_t which, float value)
{
    if (task == NULL || !task->initialised) {
        return NSNT_TUNE_NOT_INITIALISED;
    }
    if (which == NSNT_TUNE_OUTER_K0 || which == NSNT_TUNE_OUTER_XI) {
        nsnt_controller_cfg_t c = task->cfg;
        if (c.outer.law != NSNT_LAW_SAMSON) {
            return NSNT_TUNE_NOT_IN_USE;
        }
        if (which == NSNT_TUNE_OUTER_K0) {
            c.outer.samson.k0_pm2 = value;
        } else {
            c.outer.samson.xi = value;
        }
        if (nsnt_controller_cfg_check(&c).status != NSNT_OK) {
            return NSNT_TUNE_NOT_ADMISSIBLE;
        }
#if NSNT_WITH_FIXED_CORE
        if (fixed_core(task)) {
            nsnt_outer_loop_q_t outer_q;
            if (nsnt_outer_loop_to_q(&c.outer, &outer_q).status != NSNT_OK) {
                return NSNT_TUNE_NOT_ADMISSIBLE; /* beyond the fixed core's formats */
            }
            task->cfg_q.outer = outer_q;
        }
#endif
        task->cfg = c;
        return NSNT_TUNE_APPLIED;
    }
    if (which == NSNT_TUNE_ESTIMATOR_GAIN_POSITION || which == NSNT_TUNE_ESTIMATOR_GAIN_HEADING ||
        which == NSNT_TUNE_ESTIMATOR_GATE_POSITION || which == NSNT_TUNE_ESTIMATOR_GATE_HEADING) {
        nsnt_estimator_cfg_t e = task->estimator.cfg;
        if (!task->use_estimator) {
            return NSNT_TUNE_NOT_IN_USE;
        }
        if (which == NSNT_TUNE_ESTIMATOR_GAIN_POSITION) {
            e.gain_position = value;
        } else if (which == NSNT_TUNE_ESTIMATOR_GAIN_HEADING) {
            e.gain_heading = value;
        } else if (which == NSNT_TUNE_ESTIMATOR_GATE_POSITION) {
            e.gate_position_m = value;
        } else {
            e.gate_heading_rad = value;
        }
        if (nsnt_estimator_check(&e).status != NSNT_OK) {
            return NSNT_TUNE_NOT_ADMISSIBLE;
        }
#if NSNT_WITH_FIXED_CORE
        if (fixed_core(task)) {
            static nsnt_estimator_cfg_q_t e_q;
            if (nsnt_estimator_cfg_to_q(&e, &e_q).status != NSNT_OK) {
                return NSNT_TUNE_NOT_ADMISSIBLE;
            }
            task->estimator_q.cfg = e_q;
        }
#endif
        task->estimator.cfg = e; /* the estimator reads its configuration at every predict and fuse */
        return NSNT_TUNE_APPLIED;
    }
    return NSNT_TUNE_UNKNOWN;
}

/* Checks the HAL clock now_us against the previous step's (the clock check
 * of nsnt/control_task.h). Returns 1 when it stepped, after re-stamping the
 * estimate to the new clock. */
static int16_t clock_stepped(nsnt_control_task_t *task, uint32_t now_us)
{
    const uint32_t slack_us = (uint32_t)((float)task->period_us * NSNT_TASK_CLOCK_TOLERANCE_PERIODS);
    /* The task relies on the clock with its estimator (odometry, camera
     * stamps, silence) and while it aligns a start; the SIL's ideal mode,
     * on the HAL's pose and the period counter, does not. */
    const int16_t in_use = (int16_t)(task->use_estimator || task->clock == NSNT_TASK_CLOCK_WAITING ||
                                     task->clock == NSNT_TASK_CLOCK_HOLDING);
    int16_t stepped = 0;
    if (task->has_clock && in_use) {
        /* Unsigned and modulo 2^32: exact across the wrap; a step back
         * reads as a huge advance. */
        const uint32_t advanced_us = now_us - task->last_clock_us;
        if (advanced_us < task->period_us - slack_us || advanced_us > task->period_us + slack_us) {
            stepped = 1;
            if (task->use_estimator) {
                kernel_rebase(task, now_us - task->period_us);
            }
        }
    }
    task->last_clock_us = now_us;
    task->has_clock = 1;
    return stepped;
}

/* Returns the periods of dt_s nearest to elapsed_us >= 0. */
static uint32_t periods_in(int32_t elapsed_us, float dt_s)
{
    return (uint32_t)((float)elapsed_us * 1e-6f / dt_s + 0.5f);
}

/* Takes a pending start at the beginning of a step (see
 * nsnt_control_task_start). Returns 1 while the reference is held at t = 0. */
static int16_t take_start(nsnt_control_task_t *task)
{
    const int32_t elapsed_us = nsnt_clock_elapsed(nsnt_hal_time_us(), task->start_at_us);
    const uint32_t step = elapsed_us > 0 ? periods_in(elapsed_us, task->dt_s) : 0u;
    if (task->clock == NSNT_TASK_CLOCK_WAITING) {
        /* The reference afresh: its heading continued from t = 0, not from
         * where the free-running one had turned to. */
        (void)nsnt_ref_init(&task->ref_gen, &task->cfg.reference); /* checked at init */
        (void)nsnt_ref_set_rate(&task->ref_gen, task->cfg.rate_hz);
#if NSNT_WITH_FIXED_CORE
        if (fixed_core(task)) {
            (void)nsnt_ref_gen_to_q(&task->ref_gen, &task->ref_gen_q); /* converted at nsnt_control_task_use_core */
        }
#endif
        task->heading_turns = 0;
        task->step = step;
        /* The estimate was aligned to the free-running reference's heading:
         * bring it within pi of the new one (whole turns, the same pose). */
        if (task->use_estimator && kernel_has_fix(task)) {
            kernel_align_to_reference(task);
        }
    }
    task->step = step;
    if (elapsed_us < 0) {
        task->clock = NSNT_TASK_CLOCK_HOLDING;
        return 1;
    }
    task->clock = NSNT_TASK_CLOCK_STARTED;
    return 0;
}

nsnt_status_t nsnt_control_task_step(nsnt_control_task_t *task)
{
    nsnt_controller_input_t in;
    nsnt_sincos_t beta_sc[NSNT_MAX_TRAILERS]; /* of the joint angles: predictor and cascade */
    nsnt_telemetry_t *tm = &task->telemetry;
    nsnt_status_t status;
    nsnt_status_t pose_status = NSNT_OK;
    const uint16_t n = task->cfg.model.n_trailers;
    int16_t inputs_ok;
    int16_t holding = 0;
    int16_t clock_step;
    int32_t turns;
    uint32_t now_us;

    tm->step = task->step;
    tm->stop_factor = 1.0f;
    tm->estimated = task->use_estimator;
    tm->camera_fused = 0u;
    if (!task->initialised) {
        tm->faults = NSNT_FAULT_NOT_INIT;
        tm->status = NSNT_ERR_NOT_INITIALISED;
        nsnt_hal_write_wheel_speeds(0.0f, 0.0f);
        nsnt_hal_report_fault(tm->faults);
        return NSNT_ERR_NOT_INITIALISED;
    }
    now_us = nsnt_hal_time_us();
    clock_step = clock_stepped(task, now_us);
    if (task->clock == NSNT_TASK_CLOCK_WAITING || task->clock == NSNT_TASK_CLOCK_HOLDING) {
        holding = take_start(task);
        tm->step = task->step;
    }

    /* Long runs: whole turns off the reference heading, and as many off
     * every heading compared with it (the estimate now, the HAL's pose from
     * here on), so that no float heading grows with run time. */
    turns = kernel_rebase_heading(task);
    if (turns != 0) {
        task->heading_turns += turns;
    }

    /* inputs_ok: the joint angles, the wheel speeds (with the estimator) and
     * the pose were all read. */
    inputs_ok = (int16_t)(nsnt_hal_read_joint_angles(in.beta_rad, n) == NSNT_OK);
    kernel_joint_trig(task, in.beta_rad, beta_sc, n);
    if (task->use_estimator) {
        pose_status = estimate_pose(task, now_us, in.beta_rad, beta_sc, inputs_ok, &in.q_N);
        if (pose_status == NSNT_ERR_SENSOR) {
            inputs_ok = 0;
        }
    } else if (nsnt_hal_read_guidance_pose(&in.q_N) != NSNT_OK) {
        inputs_ok = 0;
    } else if (task->heading_turns != 0) {
        in.q_N.theta_rad -= (float)task->heading_turns * NSNT_TWO_PI_F;
    }
    if (!inputs_ok) {
        /* A missing reading is treated like a non-finite one: the law
         * sees NaN, commands zero and flags NSNT_FAULT_SENSOR. */
        in.q_N.theta_rad = NAN;
        in.q_N.x_m = NAN;
        in.q_N.y_m = NAN;
    }

    /* Reference time from the period counter, not the clock: it cannot
     * drift or jump; its phase is taken from the counter in integers
     * (nsnt_ref_sample_step), so it keeps its precision however long the run. */
    status = kernel_compute(task, &in, beta_sc, inputs_ok, tm);
    if (pose_status == NSNT_ERR_CAMERA_SILENT && !task->stopping) {
        task->stopping = 1;
        task->stop_step = task->step;
    }
    if (pose_status == NSNT_ERR_ESTIMATE_NONFINITE) {
        /* The estimate restarts from the next camera fix; stand still until then. */
        nsnt_controller_command_zero(tm);
        tm->faults |= NSNT_FAULT_ESTIMATE;
        status = NSNT_ERR_ESTIMATE_NONFINITE;
    }
    if (task->stopping) {
        apply_stop_ramp(task, tm);
        status = NSNT_ERR_CAMERA_SILENT;
    } else if (pose_status == NSNT_ERR_NO_FIX) {
        /* Stand still until the estimate has its (first or new) fix. */
        nsnt_controller_command_zero(tm);
        if (status == NSNT_OK || status == NSNT_ERR_JOINT_LIMIT) {
            status = NSNT_ERR_NO_FIX;
        }
    }
    if (clock_step) {
        /* The command stands; the fast loop ramps it to zero (fault policy). */
        tm->faults |= NSNT_FAULT_CLOCK_STEP;
        if (status == NSNT_OK) {
            status = NSNT_ERR_CLOCK_STEP;
        }
    }
    if (holding) {
        /* The operator's t = 0 lies ahead: stand, the reference at t = 0. */
        nsnt_controller_command_zero(tm);
    }
    tm->status = status;
    nsnt_hal_write_wheel_speeds(tm->wheel_right_radps, tm->wheel_left_radps);
    if (tm->faults != NSNT_FAULT_NONE) {
        nsnt_hal_report_fault(tm->faults);
    }
    nsnt_hal_publish_telemetry(tm);
    if (!holding) {
        ++task->step;
    }
    return status;
}
