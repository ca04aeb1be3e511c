/*
 * nsnt/control_task.h - the periodic control task (100 Hz on the robot).
 *
 * One step reads the joint angles and the guidance pose through the HAL,
 * runs nsnt_controller_compute(), writes the wheel speed commands and hands
 * the telemetry record to the HAL. The caller owns the task struct (declare
 * it static); nothing is allocated.
 *
 * Two sources of the guidance pose q_N:
 *  - the HAL's pose (nsnt_hal_read_guidance_pose): exact state feedback in
 *    the SIL's ideal mode; the default after init;
 *  - the core's own estimator (pose_estimator.h), switched on by
 *    nsnt_control_task_use_estimator(): odometry from the measured wheel
 *    speeds and joint angles, fused with camera poses. The vehicle stands
 *    still until the first camera fix; when the camera stays silent past the
 *    timeout the command ramps down to zero and stays there (latched fault,
 *    NSNT_REACT_TASK_RAMP_HOLD of the fault policy in nsnt/fast_loop.h).
 *
 * The reference's time: after init the reference runs from the task's own
 * period counter, t = step / rate, from the first step on (the SIL's runs).
 * On the robot the operator's start names the clock time of the
 * trajectory's t = 0 (nsnt_control_task_start); from the next step on the
 * period counter counts from that instant instead. Between steps a running
 * task's configuration may be tuned one value at a time
 * (nsnt_control_task_tune), re-checked as init checks it.
 */
#ifndef NSNT_CONTROL_TASK_H
#define NSNT_CONTROL_TASK_H

#include <stdint.h>

#include "nsnt/config.h"
#include "nsnt/controller.h"
#include "nsnt/fixed/core.h"
#include "nsnt/pose_estimator.h"
#include "nsnt/telemetry.h"
#if NSNT_WITH_FIXED_CORE
#include "nsnt/fixed/controller_q.h"
#include "nsnt/fixed/pose_estimator_q.h"
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Where the task's reference time comes from. */
typedef enum {
    NSNT_TASK_CLOCK_FREE = 0,    /* since init: t = step / rate from the first step */
    NSNT_TASK_CLOCK_WAITING = 1, /* a start was taken: the next step aligns t = 0 with start_at_us */
    NSNT_TASK_CLOCK_HOLDING = 2, /* start_at_us lies ahead: reference held at t = 0, command zero */
    NSNT_TASK_CLOCK_STARTED = 3  /* t = (clock - start_at_us) at the aligning step, + 1 / rate per step */
} nsnt_task_clock_t;

/* A start that lies further from the clock than these is refused: one more
 * than a second in the past is a stale command (the PC sends start_at_us a
 * little ahead of its own send time), more than 10 s ahead is a clock
 * mix-up, not a plan. Within them, a past start begins the reference part
 * way along (at most 1 s), a future one holds it at t = 0 until then. */
#define NSNT_TASK_START_MAX_PAST_US   1000000
#define NSNT_TASK_START_MAX_FUTURE_US 10000000

/* What nsnt_control_task_start() made of a start. */
typedef enum {
    NSNT_TASK_START_TAKEN = 0,          /* the next step aligns the reference (or holds it until start_at_us) */
    NSNT_TASK_START_TOO_OLD = 1,        /* start_at_us more than NSNT_TASK_START_MAX_PAST_US ago: nothing changed */
    NSNT_TASK_START_TOO_FAR_AHEAD = 2,  /* more than NSNT_TASK_START_MAX_FUTURE_US ahead: nothing changed */
    NSNT_TASK_START_STOPPING = 3,       /* the camera-silence stop is latched: re-arm first; nothing changed */
    NSNT_TASK_START_NOT_INITIALISED = 4 /* NULL task or no successful init */
} nsnt_task_start_t;

/* The values of a running task's configuration that may be changed one at a
 * time (nsnt_control_task_tune). */
typedef enum {
    NSNT_TUNE_OUTER_K0 = 0,                /* cfg.outer.samson.k0_pm2 [1/m^2] */
    NSNT_TUNE_OUTER_XI = 1,                /* cfg.outer.samson.xi [-] */
    NSNT_TUNE_ESTIMATOR_GAIN_POSITION = 2, /* estimator gain_position [-] */
    NSNT_TUNE_ESTIMATOR_GAIN_HEADING = 3,  /* estimator gain_heading [-] */
    NSNT_TUNE_ESTIMATOR_GATE_POSITION = 4, /* estimator gate_position_m [m] */
    NSNT_TUNE_ESTIMATOR_GATE_HEADING = 5,  /* estimator gate_heading_rad [rad] */
    NSNT_TUNABLE_COUNT = 6
} nsnt_tunable_t;

/* What nsnt_control_task_tune() made of a change. */
typedef enum {
    NSNT_TUNE_APPLIED = 0,         /* the next step uses the new value */
    NSNT_TUNE_NOT_INITIALISED = 1, /* NULL task or no successful init */
    NSNT_TUNE_UNKNOWN = 2,         /* which is not an nsnt_tunable_t */
    NSNT_TUNE_NOT_IN_USE = 3,      /* the task does not use it (k0, xi of another law; no estimator) */
    NSNT_TUNE_NOT_ADMISSIBLE = 4   /* the check of init refuses the changed configuration: nothing changed */
} nsnt_tune_result_t;

typedef struct {
    nsnt_controller_cfg_t cfg;
    nsnt_controller_coeffs_t coeffs; /* constants of cfg (model, tractor), derived at init */
    nsnt_ref_gen_t ref_gen;
    float dt_s;                 /* 1 / rate [s] */
    uint32_t step;              /* index of the next period */
    int16_t initialised;        /* 1 after a successful init */
    nsnt_telemetry_t telemetry; /* the last period's record */
    int16_t use_estimator;      /* 1: q_N from the estimator, 0: from the HAL */
    nsnt_estimator_t estimator;
    float stop_ramp_s;       /* controlled stop: command ramps to zero over this time [s] */
    int16_t stopping;        /* 1 once the camera went silent (latched until re-armed or init) */
    uint32_t stop_step;      /* period at which the stop began */
    nsnt_task_clock_t clock; /* where the reference's time comes from */
    uint32_t start_at_us;    /* HAL clock of the reference's t = 0, after a start */
    uint32_t period_us;      /* 1 / rate in HAL clock ticks [us], for the clock check */
    uint32_t last_clock_us;  /* HAL clock at the previous step */
    int16_t has_clock;       /* 1 once a step has read the clock */
    int32_t heading_turns;   /* whole turns taken off the reference heading (nsnt_ref_rebase_heading)
                                 since init or the start: the HAL's pose is moved by as many */
    nsnt_core_t core;        /* which numeric core runs the kernels (nsnt_control_task_use_core) */
#if NSNT_WITH_FIXED_CORE
    nsnt_controller_cfg_q_t cfg_q;  /* cfg in the fixed core's formats */
    nsnt_ref_gen_q_t ref_gen_q;     /* the fixed core's reference generator */
    nsnt_estimator_q_t estimator_q; /* the fixed core's estimator */
#endif
} nsnt_control_task_t;

/* The clock check, while the task relies on the HAL clock (with its
 * estimator, and while a start is pending or held): from one step to the
 * next the clock must advance one period, give or take half a period (5 ms
 * at 100 Hz). A step that runs
 * later than that is also the target's missed-slot fault (TASK_MISSED, the
 * software watchdog, after 1.5 periods); a clock that steps back, jumps
 * ahead (2^31 us and more included) or stands still is NSNT_FAULT_CLOCK_STEP
 * in that period: the law's command goes on for the fast loop's controlled
 * stop, and the estimate is re-stamped (nsnt_estimator_rebase) so that it
 * predicts one period and fuses camera samples of the new clock. */
#define NSNT_TASK_CLOCK_TOLERANCE_PERIODS 0.5f

/* Checks cfg and, when it has no error, resets the task to period 0. Returns
 * the check (warnings included); on an error the task stays uninitialised
 * and every step commands zero. */
nsnt_check_t nsnt_control_task_init(nsnt_control_task_t *task, const nsnt_controller_cfg_t *cfg);

/* Switches the task to its own pose estimator (after init, before the first
 * step). stop_ramp_s > 0 is the duration of the controlled stop. Returns the
 * estimator check, NSNT_ERR_STOP_RAMP for a bad stop_ramp_s, NSNT_ERR_N_RANGE
 * when the estimator's chain differs in length from the model's, or
 * NSNT_ERR_NOT_INITIALISED. */
nsnt_check_t nsnt_control_task_use_estimator(nsnt_control_task_t *task, const nsnt_estimator_cfg_t *cfg,
                                             float stop_ramp_s);

/* Chooses the numeric core whose kernels the task runs (after init and,
 * when used, nsnt_control_task_use_estimator, before the first step): the
 * controller's compute, the estimator's predict, fuse, align, pose, silence
 * and rebase, and the reference's heading rebase. The sequencing (clock,
 * start, stop ramp, faults) is the same code for both. The fixed core
 * converts the configuration here, once; it refuses one its formats cannot
 * hold with NSNT_ERR_Q_RANGE naming the part (the trailer where there is
 * one), and a core this build does not contain with
 * NSNT_ERR_CORE_UNAVAILABLE; the task then keeps its core. Returns
 * NSNT_ERR_NOT_INITIALISED before a successful init. */
nsnt_check_t nsnt_control_task_use_core(nsnt_control_task_t *task, nsnt_core_t core);

/* Clears the latched controlled stop of a camera silence (the operator's
 * deliberate re-arm, together with the backend's), but only when the camera
 * is live again at the HAL's current time: a re-arm during the silence
 * changes nothing, so the command stays on its ramp and then at zero.
 * Returns NSNT_OK when the stop was cleared (or none was latched),
 * NSNT_ERR_CAMERA_SILENT when the camera is still silent. Call it from the
 * control-task context, between two steps, not from an interrupt. */
nsnt_status_t nsnt_control_task_rearm(nsnt_control_task_t *task);

/* Makes the HAL clock time start_at_us the reference's t = 0, checked
 * against the HAL's current time (wrap-safe on the 32-bit us clock): at
 * most NSNT_TASK_START_MAX_PAST_US behind it, at most
 * NSNT_TASK_START_MAX_FUTURE_US ahead. The next step then sets the period
 * counter to the periods elapsed since start_at_us (rounded to the nearest)
 * and the reference starts afresh there (its heading continued from t = 0,
 * not from where the free-running reference had got to); the estimate's
 * heading is moved by whole turns to lie within pi of it, which changes no
 * physical pose. While start_at_us lies ahead each step holds the reference
 * at t = 0 and commands zero, the estimator running as always; the first
 * step at or after start_at_us commands the reference from t = 0 on.
 * A start while one is pending replaces it. Call it from the control-task
 * context, between two steps. */
nsnt_task_start_t nsnt_control_task_start(nsnt_control_task_t *task, uint32_t start_at_us);

/* Returns 1 once a step has run at or after the start's start_at_us (the
 * reference runs from the operator's t = 0), 0 before a start and while it
 * is pending or held. */
int16_t nsnt_control_task_started(const nsnt_control_task_t *task);

/* Sets one tunable value of a running task's configuration, checked by the
 * same checks as init (nsnt_controller_cfg_check for the outer loop's gains,
 * nsnt_estimator_check for the estimator's): a refused value changes
 * nothing. The next step uses the value. Meant for a vehicle at standstill
 * (the caller's check: the task does not know the wheels), between two
 * steps, from the control-task context. */
nsnt_tune_result_t nsnt_control_task_tune(nsnt_control_task_t *task, nsnt_tunable_t which, float value);

/* Runs one control period at t = step / rate. Returns its status. */
nsnt_status_t nsnt_control_task_step(nsnt_control_task_t *task);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_CONTROL_TASK_H */
