/*
 * hal_f28335.h - the TMS320F28335 backend of nsnt/hal.h, and the bodies of
 * its interrupts.
 *
 * Two loops share this state:
 *  - the fast loop (CPU Timer 1, 1 kHz, highest effective priority):
 *    nsnt_f28_hal_fast_step() updates the clock, writes watchdog key 0x55,
 *    reads both eQEP position counters (the speed over the clock time since
 *    the previous tick), collects one SSI frame and starts the next, runs the
 *    deadline monitor, then the core's fast loop (nsnt/fast_loop.h: the
 *    fault policy, the stop ramp and the two wheel PI loops, the same code
 *    the SIL's host backend runs) and writes its outputs to the ePWMs, DIR
 *    and ENABLE. A one-shot trip of either ePWM (the drives' fault line on
 *    TZ1, which forces both outputs low in hardware) raises
 *    NSNT_F28_FAULT_DRIVE every tick it holds (cut; a re-arm clears the
 *    trip once the line is inactive again). While a latched stop ramps or holds the drives cut, it
 *    also writes watchdog key 0xAA (see nsnt_f28_hal_fast_step). The board has no "current limit active" input from the
 *    drives, so the fast loop gets drive-limit sign 0 on both wheels;
 *  - the control task (CPU Timer 0, 100 Hz, preemptible by the fast loop
 *    and CAN receive): nsnt_f28_hal_control_begin(), nsnt_control_task_step()
 *    (which calls the nsnt_hal_* functions below), nsnt_f28_hal_control_end()
 *    which times it, enforces its budget and writes watchdog key 0xAA.
 * The eCAN receive interrupt (nsnt_f28_hal_can_rx()) fills the frame queues;
 * the control-task context feeds them to the CAN link (nsnt/can/link.h) in
 * nsnt_hal_read_camera_pose() and nsnt_f28_hal_operator_step().
 *
 * Cycle stamps come from the caller (the interrupt wrappers read CPU Timer
 * 2), so that host tests can drive every path with a fake clock.
 */
#ifndef NSNT_F28335_HAL_F28335_H
#define NSNT_F28335_HAL_F28335_H

#include <stdint.h>

#include "nsnt/can/link.h"
#include "nsnt/can/operator.h"
#include "nsnt/control_task.h"
#include "nsnt/f28335/can_queue.h"
#include "nsnt/f28335/deadline.h"
#include "nsnt/f28335/ecan.h"
#include "nsnt/f28335/eqep.h"
#include "nsnt/f28335/perf.h"
#include "nsnt/f28335/pwm.h"
#include "nsnt/f28335/ssi_encoder.h"
#include "nsnt/f28335/time_us.h"
#include "nsnt/fast_loop.h"
#include "nsnt/hal.h"
#include "nsnt/wheel_pi.h"

#ifdef __cplusplus
extern "C" {
#endif

#define NSNT_F28_MAX_JOINTS 4u /* SSI select lines on the board */

/* The transmit mailboxes, offsets from cfg.telemetry_mailbox, one per DBC
 * message (a mailbox's identifier is fixed at start-up): the 8 single
 * telemetry frames in the link's order (telemetry_status .. _rejects), the
 * telemetry_joints groups of NSNT_F28_MAX_JOINTS joints, telemetry_board and
 * heartbeat_dsp. */
#define NSNT_F28_TX_TELEMETRY 0u
#define NSNT_F28_TX_SINGLES   8u
#define NSNT_F28_TX_JOINTS    NSNT_F28_TX_SINGLES
#define NSNT_F28_TX_GROUPS                                                                                             \
    ((NSNT_F28_MAX_JOINTS + NSNT_CAN_LINK_JOINT_GROUP_SIZE - 1u) / NSNT_CAN_LINK_JOINT_GROUP_SIZE)
#define NSNT_F28_TX_BOARD     (NSNT_F28_TX_JOINTS + NSNT_F28_TX_GROUPS)
#define NSNT_F28_TX_HEARTBEAT (NSNT_F28_TX_BOARD + 1u)
#define NSNT_F28_TX_MAILBOXES (NSNT_F28_TX_HEARTBEAT + 1u)
#define NSNT_F28_SLOW_PERIODS 10u /* heartbeat_dsp and telemetry_board: every 10th control period (100 ms) */

/* Set in telemetry_status.target_faults (docs/can.md) beside the
 * NSNT_TARGET_FAULT_* bits while a core fault holds a latched stop of the
 * fast loop (latched_core). It exists only in the frame: the fault policy
 * never sees it. */
#define NSNT_F28_FAULT_CORE 0x0010u
#if (NSNT_F28_FAULT_CORE &                                                                                             \
     (NSNT_TARGET_FAULT_TASK_OVERRUN | NSNT_TARGET_FAULT_TASK_MISSED | NSNT_TARGET_FAULT_FAST_OVERRUN |                \
      NSNT_TARGET_FAULT_WATCHDOG_RESET | NSNT_TARGET_FAULT_UNEXPECTED_ISR | NSNT_TARGET_FAULT_CLOCK |                  \
      NSNT_TARGET_FAULT_ILLEGAL_INSTR | NSNT_TARGET_FAULT_OPERATOR_ESTOP | NSNT_TARGET_FAULT_OPERATOR_STOP |           \
      NSNT_TARGET_FAULT_LINK_LOST | NSNT_TARGET_FAULT_NOT_ARMED | NSNT_TARGET_FAULT_DRIVE_FAULT)) != 0
#error "NSNT_F28_FAULT_CORE shares a bit with a target fault in the status frame"
#endif

typedef struct {
    nsnt_wheel_pi_cfg_t pi; /* both wheel loops; dt_s = 1 ms */
    nsnt_f28_eqep_cfg_t eqep_right;
    nsnt_f28_eqep_cfg_t eqep_left;
    int16_t motor_reverse_right; /* 1: DIR low drives the wheel forward */
    int16_t motor_reverse_left;
    nsnt_f28_pwm_cfg_t pwm;
    uint16_t pwm_tbprd; /* from nsnt_f28_pwm_period() */
    nsnt_f28_ssi_cfg_t ssi;
    uint16_t n_joints;                               /* encoders fitted, 1..NSNT_F28_MAX_JOINTS */
    uint16_t joint_zero_counts[NSNT_F28_MAX_JOINTS]; /* reading at beta = 0 */
    int16_t joint_negate[NSNT_F28_MAX_JOINTS];       /* 1: encoder counts against beta */
    float moving_threshold_radps;                    /* |wheel speed| above it: the vehicle moves */
    nsnt_f28_deadline_cfg_t deadline;
    float stop_ramp_s;         /* the fast loop's controlled stop [s], > 0 */
    uint16_t camera_mailbox;   /* first receive mailbox of camera frames */
    uint16_t camera_mailboxes; /* how many */
    uint16_t operator_mailbox; /* first receive mailbox of operator frames */
    uint16_t operator_mailboxes;
    uint16_t telemetry_mailbox;    /* first of NSNT_F28_TX_MAILBOXES transmit mailboxes */
    uint32_t cycles_per_us;        /* 150 */
    uint32_t heartbeat_timeout_us; /* PC heartbeat timeout (0: NSNT_CAN_LINK_HEARTBEAT_TIMEOUT_US) */
    int16_t hold_until_started;    /* 1: drives cut (NSNT_TARGET_FAULT_NOT_ARMED) until arm, then start */
} nsnt_f28_hal_cfg_t;

typedef struct {
    nsnt_f28_hal_cfg_t cfg;
    nsnt_f28_time_us_t clock;
    nsnt_f28_eqep_t eqep_right;
    nsnt_f28_eqep_t eqep_left;
    nsnt_f28_ssi_t joint[NSNT_F28_MAX_JOINTS];
    uint16_t ssi_current;       /* encoder whose frame is being clocked */
    int16_t ssi_started;        /* 1 once a frame was started */
    uint32_t ssi_missing;       /* ticks whose frame did not arrive */
    nsnt_fast_loop_t fast;      /* wheel PI pair, stop ramp, latched stops */
    float setpoint_right_radps; /* from the control task */
    float setpoint_left_radps;
    float voltage_right_V; /* last PI outputs */
    float voltage_left_V;
    float stop_factor; /* the fast loop's stop ramp, 1 normally */
    nsnt_f28_pwm_cmd_t pwm_right;
    nsnt_f28_pwm_cmd_t pwm_left;
    int16_t drives_enabled; /* level written to ENABLE */
    int16_t drives_tripped; /* 1 while a one-shot trip (the drives' fault line, TZ1) holds either ePWM */
    nsnt_f28_deadline_t deadline;
    nsnt_f28_perf_t perf_task; /* the control step, preemptions included */
    nsnt_f28_perf_t perf_fast; /* one fast-loop run */
    nsnt_f28_can_queue_t camera_rx;
    nsnt_f28_can_queue_t operator_rx;
    nsnt_can_link_t link;       /* the PC link (nsnt/can/link.h), fed and popped in the control-task context */
    nsnt_can_operator_t op;     /* arm, start, hold, the commands' counts, the PC heartbeat (nsnt/can/operator.h) */
    uint16_t operator_faults;   /* NSNT_TARGET_FAULT_* the task context raised; each fast tick passes them on */
    uint32_t can_lost;          /* receive mailboxes overwritten before read */
    uint32_t can_rx_mask;       /* CANRMP bits of the camera and operator mailboxes */
    uint32_t can_rx_pass_limit; /* receive interrupts that left at the pass limit, frames still pending */
    uint16_t core_pending;      /* NSNT_FAULT_* reported since the last fast step */
    uint32_t telemetry_sent;    /* telemetry frames queued */
    uint32_t telemetry_busy;    /* telemetry frames dropped (mailbox still busy, or not built) */
    uint32_t control_periods;   /* control steps closed (the 100 ms frames go every NSNT_F28_SLOW_PERIODS) */
    const nsnt_telemetry_t *telemetry; /* the task's record last published (the board frame's camera counts) */
    uint32_t fast_ticks;
    uint32_t watchdog_fast_clears;       /* fast ticks that wrote key 0xAA during a latched stop */
    uint32_t illegal_traps;              /* illegal-instruction traps taken (the last one stops the CPU) */
    const volatile uint16_t *stack_base; /* the painted stack (NULL: not measured) */
    const volatile uint16_t *stack_end;
    uint16_t stack_words;      /* its size [words] */
    uint16_t stack_used_words; /* its high-water mark [words], updated at every control-step end */
} nsnt_f28_hal_t;

/* The one instance (watch it in CCS: g_nsnt_f28_hal). */
extern nsnt_f28_hal_t g_nsnt_f28_hal;

/* Resets the backend state with cfg at cycle stamp now_cycles: clock 0,
 * no readings, zero setpoints, drives disabled until the first fast step. */
void nsnt_f28_hal_init(const nsnt_f28_hal_cfg_t *cfg, uint32_t now_cycles);

/* Body of the 1 kHz interrupt, begun at cycle stamp now_cycles. Writes
 * watchdog key 0x55 every tick and, while the fast loop holds a latched stop
 * (ramping or cut), key 0xAA after it: the control task may be dead then,
 * and the hardware watchdog must not reset the chip in the middle of the
 * controlled stop. Only a stalled fast loop lets the watchdog expire. */
void nsnt_f28_hal_fast_step(uint32_t now_cycles);

/* Closes the fast-loop run at now_cycles (timing and its budget). */
void nsnt_f28_hal_fast_done(uint32_t now_cycles);

/* Opens the control step at now_cycles (call before nsnt_control_task_step). */
void nsnt_f28_hal_control_begin(uint32_t now_cycles);

/* Closes the control step at now_cycles: budget check, watchdog key 0xAA,
 * the stack's high-water mark (when nsnt_f28_hal_set_stack() named it),
 * every NSNT_F28_SLOW_PERIODS periods heartbeat_dsp and telemetry_board. */
void nsnt_f28_hal_control_end(uint32_t now_cycles);

/* Clears every latched stop (the fast loop's, the deadline monitor's and
 * the core's reported faults) and sets both wheel setpoints to zero, in one
 * critical section, so the drives may run again on what the control task
 * writes next, never on the setpoints of a task that had stopped. The
 * operator's re-arm command calls it, with nsnt_control_task_rearm() for a
 * camera-silence stop. Both must be called from the control-task context
 * (between two control steps), not from the CAN receive interrupt: the
 * interrupt only queues the operator frame, and a re-arm there could
 * preempt a control step halfway and have its stale setpoints written
 * after the zeroing. A fault still present latches again when it is next
 * raised; so does a PWM trip, which is cleared only when the drives' fault
 * line reads inactive (high) again. */
void nsnt_f28_hal_rearm(void);

/* Passes of the receive interrupt over its mailboxes, per receive mailbox:
 * the bound of its loop. */
#define NSNT_F28_CAN_RX_PASSES_PER_MAILBOX 2u

/* Body of the eCAN receive interrupt: drains the receive mailboxes into the
 * queues, pass after pass until none of them has its receive-pending bit
 * set, at most NSNT_F28_CAN_RX_PASSES_PER_MAILBOX x (camera + operator
 * mailboxes) passes (can_rx_pass_limit counts the interrupts that hit it). */
void nsnt_f28_hal_can_rx(void);

/* Body of every unused interrupt vector: latches NSNT_F28_FAULT_UNEXPECTED_ISR
 * (the fault policy ramps the wheels to a stop and cuts the drives). */
void nsnt_f28_hal_unexpected_interrupt(void);

/* Body of the illegal-instruction trap (ILLEGAL): forces both PWM outputs
 * low and ENABLE low at once, then latches NSNT_F28_FAULT_ILLEGAL_INSTR (the
 * fault policy cuts the drives; docs/architecture.md). The target's wrapper
 * does not return from the trap: it waits for the watchdog, whose keys no
 * one writes any more, to reset the device. */
void nsnt_f28_hal_illegal_trap(void);

/* Names the stack [base, end) whose high-water mark the control-step end
 * measures (stack_use.h; painted at start-up by the caller) and takes a
 * first reading. */
void nsnt_f28_hal_set_stack(const volatile uint16_t *base, const volatile uint16_t *end);

/* Once per control period, in the control-task context after
 * nsnt_control_task_step(task) (task may be NULL on a host test that runs no
 * task): feeds the received frames to the link, then runs the operator
 * module (nsnt/can/operator.h) on what the backend sees and applies what it
 * decides: the target faults it raises (OPERATOR_ESTOP: cut; OPERATOR_STOP
 * and LINK_LOST, a PC heartbeat lost while the vehicle moves: ramp, cut),
 * its release of the NOT_ARMED hold (at the period the task reaches the
 * start's start_at_us; at once without a task), and its re-arm
 * (nsnt_f28_hal_rearm, after nsnt_control_task_rearm). Parameter writes are
 * applied to task at standstill (nsnt_control_task_tune) and counted in
 * op.parameters_applied / op.parameters_refused (docs/can.md). Returns the
 * result of the period's last command. */
nsnt_can_operator_result_t nsnt_f28_hal_operator_step(nsnt_control_task_t *task);

/* Returns the joint angle [rad] in (-pi, pi] of a reading with zero offset
 * zero_counts on a 2^bits-count encoder. */
float nsnt_f28_joint_angle_rad(uint16_t position, uint16_t zero_counts, uint16_t bits, int16_t negate);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_F28335_HAL_F28335_H */
