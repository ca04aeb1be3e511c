/* operator.c - the operator state machine (nsnt/can/operator.h). */
#include "nsnt/can/operator.h"

#include <stddef.h>

#include "nsnt/can/messages.h"
#include "nsnt/fast_loop.h"

void nsnt_can_operator_init(nsnt_can_operator_t *op, int16_t hold_until_started)
{
    static const nsnt_can_operator_t zero_state; /* not armed, nothing counted */
    *op = zero_state;
    op->holding = (int16_t)(hold_until_started != 0);
    op->pc_state = NSNT_CAN_LINK_PC_NONE;
}

/* Returns an output that changes nothing. */
static nsnt_can_operator_out_t no_action(void)
{
    nsnt_can_operator_out_t out;
    out.raise_faults = 0u;
    out.release_hold = 0;
    out.rearm = 0;
    out.result = NSNT_CAN_OPERATOR_IDLE;
    return out;
}

/* Returns 1 when nothing but NOT_ARMED is latched or waits to latch. */
static int16_t clean(const nsnt_can_operator_in_t *in)
{
    return (int16_t)(!in->latched && !in->pending);
}

/* Lets the drives run: the hold goes (when there is one) and the start is done. */
static void release(nsnt_can_operator_t *op, nsnt_can_operator_out_t *out)
{
    out->release_hold = op->holding;
    op->holding = 0;
    op->start_pending = 0;
    op->started = 1;
}

nsnt_can_operator_out_t nsnt_can_operator_tick(nsnt_can_operator_t *op, nsnt_can_link_t *link,
                                               const nsnt_control_task_t *task, const nsnt_can_operator_in_t *in)
{
    nsnt_can_operator_out_t out = no_action();
    op->pc_state = nsnt_can_link_tick(link, in->now_us);
    if (op->pc_state == NSNT_CAN_LINK_PC_LOST && !in->standstill) {
        out.raise_faults = NSNT_TARGET_FAULT_LINK_LOST;
    }
    if (op->start_pending && nsnt_control_task_started(task)) {
        /* The task has run its first period from the operator's t = 0:
         * the drives follow it from this period on, unless a fault came
         * while the start waited. */
        if (clean(in) && out.raise_faults == 0u) {
            release(op, &out);
        } else {
            op->start_pending = 0;
            ++op->starts_cancelled;
        }
    }
    return out;
}

/* Returns what a start makes of cmd. */
static nsnt_can_operator_result_t start(nsnt_can_operator_t *op, nsnt_control_task_t *task,
                                        const nsnt_can_link_command_t *cmd, const nsnt_can_operator_in_t *in,
                                        nsnt_can_operator_out_t *out)
{
    /* A start restarts the reference at its t = 0: only from standstill,
     * armed, with nothing but NOT_ARMED in the way, and for a trajectory
     * this image has. */
    int16_t taken =
        (int16_t)(op->armed && in->standstill && clean(in) && cmd->trajectory_id < NSNT_CAN_OPERATOR_TRAJECTORIES);
    if (taken && task != NULL) {
        taken = (int16_t)(nsnt_control_task_start(task, cmd->start_at_us) == NSNT_TASK_START_TAKEN);
    }
    if (!taken) {
        ++op->starts_refused;
        return NSNT_CAN_OPERATOR_REFUSED;
    }
    op->trajectory_id = cmd->trajectory_id;
    op->start_at_us = cmd->start_at_us;
    if (task == NULL) {
        release(op, out); /* no reference to align */
    } else {
        op->start_pending = 1;
    }
    return NSNT_CAN_OPERATOR_DONE;
}

/* Returns what a parameter write makes of cmd. */
static nsnt_can_operator_result_t parameter(nsnt_can_operator_t *op, nsnt_control_task_t *task,
                                            const nsnt_can_link_command_t *cmd, const nsnt_can_operator_in_t *in)
{
    const nsnt_can_link_parameter_t *p = nsnt_can_link_parameter(cmd->parameter_id);
    /* The link took it at standstill; the vehicle may have moved off since,
     * and a gain must not change under a fault or a start in progress. */
    if (p == NULL || task == NULL || !in->standstill || !clean(in) || op->start_pending ||
        nsnt_control_task_tune(task, p->tunable, cmd->value) != NSNT_TUNE_APPLIED) {
        ++op->parameters_refused;
        return NSNT_CAN_OPERATOR_REFUSED;
    }
    ++op->parameters_applied;
    return NSNT_CAN_OPERATOR_DONE;
}

int16_t nsnt_can_operator_command(nsnt_can_operator_t *op, nsnt_can_link_t *link, nsnt_control_task_t *task,
                                  const nsnt_can_operator_in_t *in, nsnt_can_operator_out_t *out)
{
    nsnt_can_link_command_t cmd;
    *out = no_action();
    if (nsnt_can_link_pop_command(link, &cmd) != NSNT_OK) {
        return 0;
    }
    switch (cmd.kind) {
    case NSNT_CAN_LINK_CMD_EMERGENCY_STOP:
        out->raise_faults = NSNT_TARGET_FAULT_OPERATOR_ESTOP;
        op->start_pending = 0; /* a stop ends a start still waiting for its time */
        out->result = NSNT_CAN_OPERATOR_DONE;
        break;
    case NSNT_CAN_LINK_CMD_STOP:
        out->raise_faults = NSNT_TARGET_FAULT_OPERATOR_STOP;
        op->start_pending = 0;
        out->result = NSNT_CAN_OPERATOR_DONE;
        break;
    case NSNT_CAN_LINK_CMD_REARM:
        /* The task first: while the camera is silent it refuses, and the
         * drives then stay latched too. */
        if (task != NULL && nsnt_control_task_rearm(task) != NSNT_OK) {
            out->result = NSNT_CAN_OPERATOR_REFUSED;
        } else {
            out->rearm = 1;
            out->result = NSNT_CAN_OPERATOR_DONE;
        }
        break;
    case NSNT_CAN_LINK_CMD_ARM:
        op->armed = 1;
        out->result = NSNT_CAN_OPERATOR_DONE;
        break;
    case NSNT_CAN_LINK_CMD_START:
        out->result = start(op, task, &cmd, in, out);
        break;
    case NSNT_CAN_LINK_CMD_PARAMETER:
        out->result = parameter(op, task, &cmd, in);
        break;
    default:
        out->result = NSNT_CAN_OPERATOR_REFUSED;
        break;
    }
    if (out->result == NSNT_CAN_OPERATOR_REFUSED) {
        ++op->commands_refused;
    } else {
        ++op->commands_taken;
    }
    return 1;
}

uint16_t nsnt_can_operator_state(const nsnt_can_operator_t *op, const nsnt_can_operator_in_t *in)
{
    if (in->stopping) {
        return NSNT_CAN_STATE_STOPPING;
    }
    if (in->latched) {
        return NSNT_CAN_STATE_LATCHED;
    }
    if (op->holding) {
        return op->armed ? NSNT_CAN_STATE_ARMED : NSNT_CAN_STATE_DISARMED;
    }
    return NSNT_CAN_STATE_RUNNING;
}
