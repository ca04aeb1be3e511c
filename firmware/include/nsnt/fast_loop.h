/*
 * nsnt/fast_loop.h - the wheel speed loop of the tractor (1 kHz on the
 * robot, stepped by the host backend in the SIL) and the fault policy it
 * enforces.
 *
 * One step: take the faults raised since the last step and react as the
 * policy table says, then run the two wheel PI loops on the latest setpoints
 * of the control task (scaled by the stop ramp while a stop runs) and return
 * the motor voltages and whether the drives may be enabled. The backend
 * supplies the measurements and writes the outputs (registers, PWM, GPIO on
 * the robot; the simulated drives in the SIL): both run this code.
 *
 * Faults come from two sources: the control core (NSNT_FAULT_* of
 * telemetry.h, reported through nsnt_hal_report_fault) and the target that
 * runs it (NSNT_TARGET_FAULT_* below: timing, watchdog, interrupts, clock).
 * The reaction to each is declared once, in nsnt_fault_policy[]
 * (docs/architecture.md, "Fault policy"). The caller owns the state.
 */
#ifndef NSNT_FAST_LOOP_H
#define NSNT_FAST_LOOP_H

#include <stdint.h>

#include "nsnt/config.h"
#include "nsnt/fixed/core.h"
#include "nsnt/status.h"
#include "nsnt/wheel_pi.h"
#if NSNT_WITH_FIXED_CORE
#include "nsnt/fixed/wheel_pi_q.h"
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Target-side fault bits: what the board running the core detects. */
#define NSNT_TARGET_FAULT_TASK_OVERRUN   0x0001u /* a control step exceeded its budget */
#define NSNT_TARGET_FAULT_TASK_MISSED    0x0002u /* no control step completed in time (software watchdog) */
#define NSNT_TARGET_FAULT_FAST_OVERRUN   0x0004u /* a fast-loop run exceeded its budget */
#define NSNT_TARGET_FAULT_WATCHDOG_RESET 0x0008u /* the hardware watchdog reset the device */
#define NSNT_TARGET_FAULT_UNEXPECTED_ISR 0x0020u /* an interrupt without a handler fired */
#define NSNT_TARGET_FAULT_CLOCK          0x0040u /* start-up: the clock did not come up as configured */
#define NSNT_TARGET_FAULT_ILLEGAL_INSTR  0x0080u /* the CPU trapped an illegal instruction */
#define NSNT_TARGET_FAULT_OPERATOR_ESTOP 0x0100u /* the operator sent emergency stop */
#define NSNT_TARGET_FAULT_OPERATOR_STOP  0x0200u /* the operator sent controlled stop */
#define NSNT_TARGET_FAULT_LINK_LOST      0x0400u /* the PC heartbeat timed out while the vehicle moved */
#define NSNT_TARGET_FAULT_NOT_ARMED      0x0800u /* since boot: no arm and start from the operator yet */
#define NSNT_TARGET_FAULT_DRIVE_FAULT    0x1000u /* a motor drive signalled a fault (its fault line tripped the PWM) */

/* What the vehicle does when a fault is raised. */
typedef enum {
    /* The core zeroes the command of the period that raised it (the wheel
     * loops track zero); the next good period drives again. Nothing latches. */
    NSNT_REACT_ZERO_PERIOD = 0,
    /* The control task ramps its command to zero over its stop ramp and holds
     * zero with the drives on; latched in the task until
     * nsnt_control_task_rearm(). The fast loop passes the ramped setpoints on. */
    NSNT_REACT_TASK_RAMP_HOLD = 1,
    /* The fast loop ramps both setpoints to zero over stop_ramp_s (one factor:
     * the tractor keeps its curvature), then cuts the drives; latched until
     * nsnt_fast_loop_rearm(). */
    NSNT_REACT_RAMP_CUT = 2,
    /* The fast loop cuts the drives at once; latched until nsnt_fast_loop_rearm(). */
    NSNT_REACT_CUT = 3
} nsnt_fault_reaction_t;

/* Where a fault bit comes from. */
typedef enum {
    NSNT_FAULT_SOURCE_CORE = 0,  /* NSNT_FAULT_* */
    NSNT_FAULT_SOURCE_TARGET = 1 /* NSNT_TARGET_FAULT_* */
} nsnt_fault_source_t;

typedef struct {
    nsnt_fault_source_t source;
    uint16_t bit;
    nsnt_fault_reaction_t reaction;
} nsnt_fault_policy_row_t;

/* The fault policy: one row per fault bit of either source. */
extern const nsnt_fault_policy_row_t nsnt_fault_policy[];
extern const uint16_t nsnt_fault_policy_rows;

/* Returns the reaction to one fault bit of source. A bit the table does not
 * list gets NSNT_REACT_RAMP_CUT: an unknown fault stops the vehicle. */
nsnt_fault_reaction_t nsnt_fault_reaction(nsnt_fault_source_t source, uint16_t bit);

/* Returns those of the fault bits of source whose reaction latches a stop
 * in the fast loop (ramp, cut or cut); the others pass with their period
 * or are held by the control task. */
uint16_t nsnt_fault_latching(nsnt_fault_source_t source, uint16_t bits);

/* Returns the stop ramp's factor after elapsed_steps steps of dt_s: linear
 * from 1 to 0 over ramp_s, then 0. Used by every controlled stop, in the
 * control task and in the fast loop. */
float nsnt_stop_ramp_factor(uint32_t elapsed_steps, float dt_s, float ramp_s);

/* Returns NSNT_ERR_STOP_RAMP unless ramp_s (the duration of a controlled
 * stop, in the task or the fast loop) is finite and > 0, NSNT_OK otherwise. */
nsnt_check_t nsnt_stop_ramp_check(float ramp_s);

typedef struct {
    nsnt_wheel_pi_cfg_t pi; /* both wheel loops; pi.dt_s is the fast-loop period */
    float stop_ramp_s;      /* duration of the fast loop's controlled stop [s], > 0 */
} nsnt_fast_loop_cfg_t;

typedef struct {
    float setpoint_right_radps; /* latest setpoints of the control task [rad/s] */
    float setpoint_left_radps;
    float measured_right_radps; /* measured wheel speeds [rad/s]; NaN when not trusted */
    float measured_left_radps;
    int16_t drive_limit_right; /* +1 / -1 while the drive limits torque that way, 0 otherwise
                                    (0 for a drive without a limit output) */
    int16_t drive_limit_left;
    uint16_t core_faults;   /* NSNT_FAULT_* reported since the last step */
    uint16_t target_faults; /* NSNT_TARGET_FAULT_* raised since the last step (raising one again is harmless) */
} nsnt_fast_loop_in_t;

typedef struct {
    float voltage_right_V; /* motor voltages [V]; 0 while the drives are cut */
    float voltage_left_V;
    int16_t drives_enabled; /* 0: drives off (outputs low, ENABLE low) */
    float stop_factor;      /* 1 normally; ramps to 0 in the fast loop's stop */
} nsnt_fast_loop_out_t;

typedef struct {
    nsnt_fast_loop_cfg_t cfg;
    nsnt_wheel_pi_t pi_right;
    nsnt_wheel_pi_t pi_left;
    uint16_t latched_core;   /* NSNT_FAULT_* bits that latched a stop */
    uint16_t latched_target; /* NSNT_TARGET_FAULT_* bits that latched a stop */
    int16_t stopping;        /* 1 while the ramp of a latched stop runs or has run */
    uint32_t stop_steps;     /* steps since the ramp began */
    int16_t cut;             /* 1: the drives are off until re-armed */
    nsnt_core_t core;        /* which wheel PI runs (nsnt_fast_loop_use_core) */
#if NSNT_WITH_FIXED_CORE
    nsnt_wheel_pi_cfg_q_t pi_cfg_q; /* cfg.pi in the fixed core's formats */
    nsnt_wheel_pi_q_t pi_q_right;
    nsnt_wheel_pi_q_t pi_q_left;
#endif
} nsnt_fast_loop_t;

/* Returns the PI check's error (NSNT_ERR_WHEEL_PI), NSNT_ERR_STOP_RAMP unless
 * stop_ramp_s is finite and > 0, NSNT_ERR_NULL for a NULL cfg. */
nsnt_check_t nsnt_fast_loop_check(const nsnt_fast_loop_cfg_t *cfg);

/* Resets fl with cfg: integrators zero, nothing latched, drives allowed,
 * the default core's PI (the float one when built; a fixed-only build
 * whose formats cannot hold cfg.pi keeps the drives cut). */
void nsnt_fast_loop_init(nsnt_fast_loop_t *fl, const nsnt_fast_loop_cfg_t *cfg);

/* Chooses the wheel PI's numeric core after init (integrators zero): the
 * fixed core converts cfg.pi once. Returns NSNT_ERR_Q_RANGE when its
 * formats cannot hold the gains, NSNT_ERR_CORE_UNAVAILABLE for a core this
 * build lacks; the loop then keeps its core. */
nsnt_check_t nsnt_fast_loop_use_core(nsnt_fast_loop_t *fl, nsnt_core_t core);

/* Runs one step of the fast loop on in and returns its outputs. */
nsnt_fast_loop_out_t nsnt_fast_loop_step(nsnt_fast_loop_t *fl, const nsnt_fast_loop_in_t *in);

/* Writes whether each wheel's PI clipped its last output (of the loop's core). */
void nsnt_fast_loop_saturated(const nsnt_fast_loop_t *fl, int16_t *right, int16_t *left);

/* Clears every latched stop of the fast loop (the operator's deliberate
 * re-arm only). A fault still present latches again when it is next raised.
 * The backend's re-arm zeroes, with it, the setpoints it hands in: they may
 * be those of a task that stopped, and a live task rewrites them within one
 * period. */
void nsnt_fast_loop_rearm(nsnt_fast_loop_t *fl);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_FAST_LOOP_H */
