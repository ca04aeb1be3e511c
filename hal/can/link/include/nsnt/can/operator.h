/*
 * nsnt/can/operator.h - the DSP's operator state machine: what arm, start,
 * controlled stop, emergency stop, re-arm and parameter write from the PC,
 * and the loss of its heartbeat, do to the vehicle. One copy for every
 * backend that runs the CAN link (the F28335 board, the SIL), so that both
 * act alike on the same frames.
 *
 * Portable C99 for the C28x and the host: the caller owns the state, no heap.
 *
 * The module owns the armed / started / drive-hold state, pops the link's
 * commands and decides; the backend keeps its hardware and tells the module
 * what it sees (nsnt_can_operator_in_t). The module answers with plain
 * outputs (nsnt_can_operator_out_t: target faults to raise, "release the
 * hold", "re-arm the backend") rather than calling backend callbacks: the
 * backend applies them in its own critical sections and in a fixed order,
 * a host test reads them without fakes, and the module never touches
 * anything a backend's interrupt shares. Commands are taken one per call
 * (nsnt_can_operator_command) with fresh inputs each time, so that a stop
 * and a re-arm in one period act in the order they came.
 *
 * Once per control period, in the control-task context after
 * nsnt_control_task_step():
 *   out = nsnt_can_operator_tick(op, link, task, &in);  apply out
 *   while (nsnt_can_operator_command(op, link, task, &in, &out)) apply out
 * (the backend refreshes in before each call). task may be NULL where no
 * control task runs (a host test of the backend alone): start then releases
 * at once and parameter writes are refused.
 */
#ifndef NSNT_CAN_OPERATOR_H
#define NSNT_CAN_OPERATOR_H

#include <stdint.h>

#include "nsnt/can/link.h"
#include "nsnt/control_task.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The trajectories an image runs: one, the reference of the scenario its
 * configuration was generated from, id 0. A start naming another id is
 * refused (starts_refused): the vehicle must not run one trajectory while
 * the operator believes it runs another. */
#define NSNT_CAN_OPERATOR_TRAJECTORIES 1u

/* What came of one operator command. */
typedef enum {
    NSNT_CAN_OPERATOR_IDLE = 0,   /* no command waited */
    NSNT_CAN_OPERATOR_DONE = 1,   /* acted on (commands_taken) */
    NSNT_CAN_OPERATOR_REFUSED = 2 /* refused, nothing changed (commands_refused) */
} nsnt_can_operator_result_t;

/* What the backend sees, read afresh before each call. */
typedef struct {
    uint32_t now_us;    /* the DSP clock (nsnt_hal_time_us) */
    int16_t standstill; /* 1: both wheels below the moving threshold */
    int16_t latched;    /* 1: a latched stop other than NOT_ARMED holds (fast loop) */
    int16_t pending;    /* 1: a fault other than NOT_ARMED waits for the next fast tick and will latch a stop
                           (nsnt_fault_latching: a core fault that only zeroes its period does not count) */
    int16_t stopping;   /* 1: the fast loop's stop ramp runs or has run */
} nsnt_can_operator_in_t;

/* What the backend does, in this order. */
typedef struct {
    uint16_t raise_faults; /* NSNT_TARGET_FAULT_* to raise (the fast loop's policy latches them) */
    int16_t release_hold;  /* 1: stop raising NOT_ARMED and clear the fast loop's latch of it (nothing else
                              is latched then; the setpoints the live task just wrote stand) */
    int16_t rearm;         /* 1: re-arm the backend (its latches cleared, setpoints zero) */
    nsnt_can_operator_result_t result;
} nsnt_can_operator_out_t;

typedef struct {
    int16_t holding;                   /* 1: the backend raises NOT_ARMED (drives cut) until a start releases it */
    int16_t armed;                     /* 1 after arm */
    int16_t start_pending;             /* 1: a start waits for the task to reach its t = 0 */
    int16_t started;                   /* 1 once a start released the hold (or took effect without one) */
    uint16_t trajectory_id;            /* of the last start taken */
    uint32_t start_at_us;              /* of the last start taken: the DSP clock of the reference's t = 0 */
    nsnt_can_link_pc_state_t pc_state; /* the PC heartbeat at the last tick */
    uint32_t commands_taken;
    uint32_t commands_refused;   /* every refusal below included */
    uint32_t starts_refused;     /* start without arm, moving, with a fault, or at a time the task refused */
    uint32_t starts_cancelled;   /* a start whose t = 0 came while a fault was latched or pending */
    uint32_t parameters_applied; /* parameter writes the task took */
    uint32_t parameters_refused; /* moving, a fault or a start pending, no task, or the task's check refused */
} nsnt_can_operator_t;

/* Resets op: not armed, nothing counted; hold_until_started 1 makes the
 * drives wait for arm and start (the backend raises NOT_ARMED while
 * op->holding). */
void nsnt_can_operator_init(nsnt_can_operator_t *op, int16_t hold_until_started);

/* Once per control period, before the commands: ticks the link at
 * in->now_us and raises NSNT_TARGET_FAULT_LINK_LOST when the PC heartbeat is
 * lost while the vehicle moves (standing still a lost PC is only reported).
 * A pending start is finished here once the task has reached its t = 0: the
 * hold is released when nothing but NOT_ARMED is latched or pending, and the
 * start is cancelled (counted) otherwise. */
nsnt_can_operator_out_t nsnt_can_operator_tick(nsnt_can_operator_t *op, nsnt_can_link_t *link,
                                               const nsnt_control_task_t *task, const nsnt_can_operator_in_t *in);

/* Takes the link's oldest command and decides (docs/can.md, "Operator
 * commands"): emergency stop raises OPERATOR_ESTOP, stop OPERATOR_STOP
 * (each also cancels a pending start); re-arm re-arms the task
 * (nsnt_control_task_rearm, refused while the camera is silent) and then
 * the backend; arm arms; start, when armed, at standstill and with nothing
 * but NOT_ARMED latched or pending, hands start_at_us to nsnt_control_task_start() (a
 * time it refuses refuses the start) and releases the hold once the task
 * reaches it (at once without a task); a parameter write is applied through
 * nsnt_control_task_tune() at standstill with no fault and no start
 * pending, and refused otherwise. Returns 0 when no command waited (out is
 * then a no-op), 1 otherwise. */
int16_t nsnt_can_operator_command(nsnt_can_operator_t *op, nsnt_can_link_t *link, nsnt_control_task_t *task,
                                  const nsnt_can_operator_in_t *in, nsnt_can_operator_out_t *out);

/* Returns the NSNT_CAN_STATE_* that heartbeat_dsp reports. */
uint16_t nsnt_can_operator_state(const nsnt_can_operator_t *op, const nsnt_can_operator_in_t *in);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_CAN_OPERATOR_H */
