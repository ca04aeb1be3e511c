/* hal_f28335.c - nsnt/hal.h on the TMS320F28335: the fast loop, the
 * control-step brackets, CAN receive, and the HAL functions the core calls. */
#include "nsnt/f28335/hal_f28335.h"

#include <math.h>
#include <stddef.h>

#include "nsnt/f28335/clock.h"
#include "nsnt/f28335/cpu_timer.h"
#include "nsnt/f28335/gpio.h"
#include "nsnt/f28335/protect.h"
#include "nsnt/f28335/regs/cpu_timer_regs.h"
#include "nsnt/f28335/regs/epwm_regs.h"
#include "nsnt/f28335/regs/eqep_regs.h"
#include "nsnt/f28335/ssi_spi.h"
#include "nsnt/f28335/stack_use.h"
#include "nsnt/can/messages.h"
#include "nsnt/mathf.h"

nsnt_f28_hal_t g_nsnt_f28_hal;

void nsnt_f28_hal_init(const nsnt_f28_hal_cfg_t *cfg, uint32_t now_cycles)
{
    static const nsnt_f28_hal_t zero_state; /* drives off, queues empty, counters at 0 */
    nsnt_f28_hal_t *h = &g_nsnt_f28_hal;
    const nsnt_f28_hal_cfg_t c = *cfg; /* before the reset: cfg may point into the state */
    uint16_t i;
    *h = zero_state;
    h->cfg = c;
    if (h->cfg.n_joints > NSNT_F28_MAX_JOINTS) {
        h->cfg.n_joints = NSNT_F28_MAX_JOINTS;
    }
    nsnt_f28_time_us_init(&h->clock, c.cycles_per_us, now_cycles);
    /* The eQEP states are made by nsnt_f28_eqep_setup(), which needs the
     * registers; here only the configuration, with no valid speed. */
    h->eqep_right.cfg = c.eqep_right;
    h->eqep_left.cfg = c.eqep_left;
    for (i = 0u; i < NSNT_F28_MAX_JOINTS; ++i) {
        nsnt_f28_ssi_init(&h->joint[i], &c.ssi);
    }
    {
        const nsnt_fast_loop_cfg_t fast = {.pi = c.pi, .stop_ramp_s = c.stop_ramp_s};
        nsnt_fast_loop_init(&h->fast, &fast);
    }
    h->stop_factor = 1.0f;
    nsnt_f28_deadline_init(&h->deadline, &c.deadline);
    nsnt_f28_perf_init(&h->perf_task, c.deadline.task_budget_cycles);
    nsnt_f28_perf_init(&h->perf_fast, c.deadline.fast_budget_cycles);
    nsnt_f28_can_queue_init(&h->camera_rx);
    nsnt_f28_can_queue_init(&h->operator_rx);
    h->can_rx_mask = nsnt_f28_can_mailbox_mask(c.camera_mailbox, c.camera_mailboxes) |
                     nsnt_f28_can_mailbox_mask(c.operator_mailbox, c.operator_mailboxes);
    nsnt_can_link_init(&h->link, c.heartbeat_timeout_us);
    nsnt_can_operator_init(&h->op, c.hold_until_started);
    if (h->op.holding) {
        h->operator_faults = NSNT_TARGET_FAULT_NOT_ARMED;
    }
}

float nsnt_f28_joint_angle_rad(uint16_t position, uint16_t zero_counts, uint16_t bits, int16_t negate)
{
    const uint32_t full = (uint32_t)1u << bits;
    /* Offset in 0..full-1, then into -full/2 .. full/2-1: the short way round. */
    int32_t d = (int32_t)(((uint32_t)position + full - zero_counts) % full);
    float angle;
    if (d > (int32_t)(full / 2u)) {
        d -= (int32_t)full;
    }
    angle = (float)d * (NSNT_TWO_PI_F / (float)full);
    return negate ? -angle : angle;
}

/* Returns 1 while either wheel turns faster than the threshold. */
static int16_t vehicle_moving(const nsnt_f28_hal_t *h)
{
    const float t = h->cfg.moving_threshold_radps;
    return (int16_t)(h->eqep_right.valid && h->eqep_left.valid &&
                     (fabsf(h->eqep_right.speed_radps) > t || fabsf(h->eqep_left.speed_radps) > t));
}

/* Collects the SSI frame of the current encoder, then starts the next one. */
static void ssi_round_robin(nsnt_f28_hal_t *h)
{
    uint16_t i;
    uint32_t raw;
    const uint16_t n = h->cfg.n_joints;
    if (n == 0u) {
        return;
    }
    for (i = 0u; i < n; ++i) {
        nsnt_f28_ssi_tick(&h->joint[i]);
    }
    if (h->ssi_started) {
        if (nsnt_f28_ssi_spi_collect(&raw)) {
            (void)nsnt_f28_ssi_accept(&h->joint[h->ssi_current], raw, vehicle_moving(h));
        } else {
            ++h->ssi_missing;
        }
    }
    /* Switch the RS-422 receiver to the next encoder, then clock its frame:
     * it arrives while the CPU does other work and is read next tick. */
    nsnt_f28_gpio_write((uint16_t)(NSNT_F28_PIN_SSI_SEL0 + h->ssi_current), 0);
    h->ssi_current = (uint16_t)((h->ssi_current + 1u) % n);
    nsnt_f28_gpio_write((uint16_t)(NSNT_F28_PIN_SSI_SEL0 + h->ssi_current), 1);
    nsnt_f28_ssi_spi_start();
    h->ssi_started = 1;
}

/* Returns the measured speed of wheel e, NaN when it cannot be trusted
 * (the PI loop then outputs 0 V and resets). */
static float measured_speed(const nsnt_f28_eqep_t *e)
{
    return e->valid ? e->speed_radps : NAN;
}

/* Writes one wheel's drive outputs (PWM compare and DIR pin). */
static void drive_wheel(volatile nsnt_f28_epwm_regs_t *pwm, uint16_t dir_pin, int16_t reverse,
                        const nsnt_f28_pwm_cmd_t *cmd)
{
    nsnt_f28_gpio_write(dir_pin, reverse ? (int16_t)!cmd->forward : cmd->forward);
    nsnt_f28_pwm_write(pwm, cmd);
}

void nsnt_f28_hal_fast_step(uint32_t now_cycles)
{
    nsnt_f28_hal_t *h = &g_nsnt_f28_hal;
    nsnt_fast_loop_in_t in;
    nsnt_fast_loop_out_t out;
    uint32_t now_us;
    nsnt_f28_perf_begin(&h->perf_fast, now_cycles);
    ++h->fast_ticks;
    now_us = nsnt_f28_time_us_update(&h->clock, now_cycles);
    nsnt_f28_watchdog_key_arm(); /* 0x55 here, 0xAA at the end of the control step (or below) */

    /* The speeds over the time measured since the previous tick: the
     * counters are read right after the clock's stamp of this entry. */
    (void)nsnt_f28_eqep_update(&nsnt_f28_eqep1_regs, &h->eqep_right, now_us);
    (void)nsnt_f28_eqep_update(&nsnt_f28_eqep2_regs, &h->eqep_left, now_us);
    ssi_round_robin(h);

    /* Nothing preempts this interrupt: the setpoints and the pending core
     * faults are read and cleared without a critical section. */
    in.setpoint_right_radps = h->setpoint_right_radps;
    in.setpoint_left_radps = h->setpoint_left_radps;
    in.measured_right_radps = measured_speed(&h->eqep_right);
    in.measured_left_radps = measured_speed(&h->eqep_left);
    in.drive_limit_right = 0; /* no limit input on the board */
    in.drive_limit_left = 0;
    in.core_faults = h->core_pending;
    in.target_faults = (uint16_t)(nsnt_f28_deadline_fast_tick(&h->deadline) | h->operator_faults);
    /* A trip has already forced the outputs low; raised every tick it holds,
     * so that a re-arm while the line is still active latches it again. */
    h->drives_tripped =
        (int16_t)(nsnt_f28_pwm_tripped(&nsnt_f28_epwm1_regs) || nsnt_f28_pwm_tripped(&nsnt_f28_epwm2_regs));
    if (h->drives_tripped) {
        in.target_faults = (uint16_t)(in.target_faults | NSNT_F28_FAULT_DRIVE);
    }
    h->core_pending = 0u;
    out = nsnt_fast_loop_step(&h->fast, &in);
    h->voltage_right_V = out.voltage_right_V;
    h->voltage_left_V = out.voltage_left_V;
    h->stop_factor = out.stop_factor;
    /* While a latched stop ramps or holds the drives cut, the fast loop is
     * in control and the control task may be the one that died: the fast
     * loop completes the watchdog's key sequence itself, so the ramp runs to
     * its end. The watchdog then resets the chip only when the fast loop
     * itself stalls (no 0x55 is written any more). */
    if (h->fast.stopping || h->fast.cut) {
        nsnt_f28_watchdog_key_reset();
        ++h->watchdog_fast_clears;
    }
    if (!out.drives_enabled) {
        nsnt_f28_pwm_force_low(&nsnt_f28_epwm1_regs);
        nsnt_f28_pwm_force_low(&nsnt_f28_epwm2_regs);
        nsnt_f28_gpio_write(NSNT_F28_PIN_DRIVE_EN, 0);
        h->drives_enabled = 0;
        return;
    }
    h->pwm_right = nsnt_f28_pwm_from_voltage(&h->cfg.pwm, h->cfg.pwm_tbprd, h->voltage_right_V);
    h->pwm_left = nsnt_f28_pwm_from_voltage(&h->cfg.pwm, h->cfg.pwm_tbprd, h->voltage_left_V);
    drive_wheel(&nsnt_f28_epwm1_regs, NSNT_F28_PIN_DIR_RIGHT, h->cfg.motor_reverse_right, &h->pwm_right);
    drive_wheel(&nsnt_f28_epwm2_regs, NSNT_F28_PIN_DIR_LEFT, h->cfg.motor_reverse_left, &h->pwm_left);
    nsnt_f28_gpio_write(NSNT_F28_PIN_DRIVE_EN, 1);
    h->drives_enabled = 1;
}

void nsnt_f28_hal_fast_done(uint32_t now_cycles)
{
    nsnt_f28_hal_t *h = &g_nsnt_f28_hal;
    nsnt_f28_deadline_fast_done(&h->deadline, nsnt_f28_perf_end(&h->perf_fast, now_cycles));
}

void nsnt_f28_hal_control_begin(uint32_t now_cycles)
{
    nsnt_f28_perf_begin(&g_nsnt_f28_hal.perf_task, now_cycles);
}

/* Queues frame f on transmit mailbox offset k (NSNT_F28_TX_*). */
static void send_frame(nsnt_f28_hal_t *h, uint16_t k, const nsnt_can_frame_t *f)
{
    if (nsnt_f28_can_send((uint16_t)(h->cfg.telemetry_mailbox + k), f) == NSNT_F28_OK) {
        ++h->telemetry_sent;
    } else {
        ++h->telemetry_busy;
    }
}

/* Returns what the operator module needs to see, read in one piece against the fast loop. */
static nsnt_can_operator_in_t operator_inputs(const nsnt_f28_hal_t *h)
{
    const uint16_t others = (uint16_t)~NSNT_TARGET_FAULT_NOT_ARMED;
    nsnt_can_operator_in_t in;
    uint16_t saved;
    in.now_us = nsnt_hal_time_us();
    NSNT_F28_CRITICAL_BEGIN(saved);
    in.standstill = (int16_t)!vehicle_moving(h);
    in.latched = (int16_t)(h->fast.latched_core != 0u || (h->fast.latched_target & others) != 0u);
    /* A core fault that only zeroes its period (a lost reading) does not
     * stand in the way: only those that will latch a stop. */
    in.pending = (int16_t)((h->operator_faults & others) != 0u || h->deadline.faults != 0u ||
                           nsnt_fault_latching(NSNT_FAULT_SOURCE_CORE, h->core_pending) != 0u || h->drives_tripped);
    in.stopping = h->fast.stopping;
    NSNT_F28_CRITICAL_END(saved);
    return in;
}

void nsnt_f28_hal_control_end(uint32_t now_cycles)
{
    nsnt_f28_hal_t *h = &g_nsnt_f28_hal;
    nsnt_can_frame_t f;
    uint16_t saved;
    const uint32_t elapsed = nsnt_f28_perf_end(&h->perf_task, now_cycles);

    /* The fast loop reads the deadline state too: change it atomically. */
    NSNT_F28_CRITICAL_BEGIN(saved);
    nsnt_f28_deadline_task_done(&h->deadline, elapsed);
    NSNT_F28_CRITICAL_END(saved);
    nsnt_f28_watchdog_key_reset();
    if (h->stack_base != NULL) {
        h->stack_used_words = nsnt_f28_stack_used_words(h->stack_base, h->stack_end);
    }
    /* heartbeat_dsp and telemetry_board every 100 ms (docs/can.md). */
    if (h->control_periods % NSNT_F28_SLOW_PERIODS == 0u) {
        const nsnt_can_operator_in_t in = operator_inputs(h);
        if (nsnt_can_link_build_heartbeat(&h->link, nsnt_can_operator_state(&h->op, &in), in.now_us, &f).error ==
            NSNT_CAN_OK) {
            send_frame(h, NSNT_F28_TX_HEARTBEAT, &f);
        }
        if (h->telemetry != NULL &&
            nsnt_can_link_build_board(&h->link, h->telemetry, h->stack_used_words, &f).error == NSNT_CAN_OK) {
            send_frame(h, NSNT_F28_TX_BOARD, &f);
        }
    }
    ++h->control_periods;
}

/* Moves the frames waiting in mailboxes first + n - 1 down to first into q.
 * The module fills same-id mailboxes from the highest number down: drain
 * them in that order to keep a burst in arrival order. */
static void drain_mailboxes(nsnt_f28_hal_t *h, uint16_t first, uint16_t n, nsnt_f28_can_queue_t *q, uint32_t now_us)
{
    nsnt_f28_can_frame_t f;
    int16_t lost = 0;
    uint16_t k;
    for (k = n; k > 0u; --k) {
        if (nsnt_f28_can_receive((uint16_t)(first + k - 1u), &f, &lost)) { /* one frame per mailbox */
            if (lost) {
                ++h->can_lost;
            }
            (void)nsnt_f28_can_queue_push(q, &f, now_us);
        }
    }
}

void nsnt_f28_hal_can_rx(void)
{
    nsnt_f28_hal_t *h = &g_nsnt_f28_hal;
    const uint32_t now_us = nsnt_hal_time_us();
    const uint16_t max_passes =
        (uint16_t)(NSNT_F28_CAN_RX_PASSES_PER_MAILBOX * (h->cfg.camera_mailboxes + h->cfg.operator_mailboxes));
    uint16_t pass;
    /* A frame may land in a mailbox already passed while the others are
     * read: pass again until no receive-pending bit of ours is set, or it
     * would wait (the interrupt line stays up for it, but a frame arriving
     * after the last check of its mailbox would sit there until the next
     * one). Bounded, so that a babbling bus cannot hold the CPU here. */
    for (pass = 0u; nsnt_f28_can_pending(h->can_rx_mask) != 0u; ++pass) {
        if (pass == max_passes) {
            ++h->can_rx_pass_limit;
            return;
        }
        drain_mailboxes(h, h->cfg.camera_mailbox, h->cfg.camera_mailboxes, &h->camera_rx, now_us);
        drain_mailboxes(h, h->cfg.operator_mailbox, h->cfg.operator_mailboxes, &h->operator_rx, now_us);
    }
}

void nsnt_f28_hal_rearm(void)
{
    nsnt_f28_hal_t *h = &g_nsnt_f28_hal;
    uint16_t saved;
    /* All at once: clearing only the fast loop's latch would let the next
     * fast tick latch the deadline's or the stale core faults again. The
     * setpoints go to zero too: after a dead task they are stale, and a live
     * task rewrites them within one period. */
    NSNT_F28_CRITICAL_BEGIN(saved);
    h->core_pending = 0u;
    /* The operator's stops and the lost link clear; not being started does
     * not: only a start releases it (nsnt/can/operator.h). */
    h->operator_faults = (uint16_t)(h->operator_faults & NSNT_TARGET_FAULT_NOT_ARMED);
    h->setpoint_right_radps = 0.0f;
    h->setpoint_left_radps = 0.0f;
    nsnt_f28_deadline_rearm(&h->deadline);
    /* The trip goes only once the drives no longer pull their fault line
     * low; while they do it stays, and the next fast tick latches again. */
    if (h->drives_tripped && nsnt_f28_gpio_read(NSNT_F28_PIN_DRIVE_FAULT)) {
        nsnt_f28_pwm_trip_clear(&nsnt_f28_epwm1_regs);
        nsnt_f28_pwm_trip_clear(&nsnt_f28_epwm2_regs);
        h->drives_tripped = 0;
    }
    nsnt_fast_loop_rearm(&h->fast);
    NSNT_F28_CRITICAL_END(saved);
}

void nsnt_f28_hal_unexpected_interrupt(void)
{
    nsnt_f28_deadline_latch(&g_nsnt_f28_hal.deadline, NSNT_F28_FAULT_UNEXPECTED_ISR);
}

void nsnt_f28_hal_illegal_trap(void)
{
    nsnt_f28_hal_t *h = &g_nsnt_f28_hal;
    /* The outputs first, straight to the registers: nothing else here is
     * trusted once the CPU has executed something that is not code. */
    nsnt_f28_pwm_force_low(&nsnt_f28_epwm1_regs);
    nsnt_f28_pwm_force_low(&nsnt_f28_epwm2_regs);
    nsnt_f28_gpio_write(NSNT_F28_PIN_DRIVE_EN, 0);
    h->drives_enabled = 0;
    ++h->illegal_traps;
    nsnt_f28_deadline_latch(&h->deadline, NSNT_F28_FAULT_ILLEGAL_INSTR);
}

void nsnt_f28_hal_set_stack(const volatile uint16_t *base, const volatile uint16_t *end)
{
    nsnt_f28_hal_t *h = &g_nsnt_f28_hal;
    h->stack_base = base;
    h->stack_end = end;
    h->stack_words = (uint16_t)(end > base ? end - base : 0);
    h->stack_used_words = nsnt_f28_stack_used_words(base, end);
}

/* Returns 1 when the vehicle stands still, read in one piece against the fast loop. */
static int16_t standstill(const nsnt_f28_hal_t *h)
{
    uint16_t saved;
    int16_t moving;
    NSNT_F28_CRITICAL_BEGIN(saved);
    moving = vehicle_moving(h);
    NSNT_F28_CRITICAL_END(saved);
    return (int16_t)!moving;
}

/* Moves the frames of queue q into the link, each with its arrival time. */
static void feed_queue(nsnt_f28_hal_t *h, nsnt_f28_can_queue_t *q, int16_t still)
{
    nsnt_can_frame_t frame;
    uint32_t arrival_us;
    while (nsnt_f28_can_queue_pop(q, &frame, &arrival_us)) {
        (void)nsnt_can_link_receive(&h->link, &frame, arrival_us, still); /* refusals are counted by the link */
    }
}

/* The link is fed here, in the control-task context, and not in the receive
 * interrupt: the link does no locking, and its strict decode (CRC, ranges,
 * counters, pairing) would lengthen an interrupt that preempts the control
 * task. The interrupt only moves mailboxes into the lock-free frame queues;
 * the task, the queues' only consumer, is then also the link's only user,
 * so nothing needs masking. */
static void feed_link(nsnt_f28_hal_t *h)
{
    const int16_t still = standstill(h);
    feed_queue(h, &h->camera_rx, still);
    feed_queue(h, &h->operator_rx, still);
}

/* Does what the operator module decided, in its order: raise, release, re-arm. */
static void apply_operator(nsnt_f28_hal_t *h, const nsnt_can_operator_out_t *out)
{
    uint16_t saved;
    NSNT_F28_CRITICAL_BEGIN(saved);
    h->operator_faults = (uint16_t)(h->operator_faults | out->raise_faults);
    if (out->release_hold) {
        /* Nothing else is latched (the module checked): only NOT_ARMED goes,
         * and the setpoints the live task has just written stand. */
        h->operator_faults = (uint16_t)(h->operator_faults & (uint16_t)~NSNT_TARGET_FAULT_NOT_ARMED);
        nsnt_fast_loop_rearm(&h->fast);
    }
    NSNT_F28_CRITICAL_END(saved);
    if (out->rearm) {
        nsnt_f28_hal_rearm();
    }
}

nsnt_can_operator_result_t nsnt_f28_hal_operator_step(nsnt_control_task_t *task)
{
    nsnt_f28_hal_t *h = &g_nsnt_f28_hal;
    nsnt_can_operator_result_t result = NSNT_CAN_OPERATOR_IDLE;
    nsnt_can_operator_in_t in;
    nsnt_can_operator_out_t out;
    feed_link(h);
    in = operator_inputs(h);
    out = nsnt_can_operator_tick(&h->op, &h->link, task, &in);
    apply_operator(h, &out);
    for (;;) {
        in = operator_inputs(h);
        if (!nsnt_can_operator_command(&h->op, &h->link, task, &in, &out)) {
            break;
        }
        apply_operator(h, &out);
        result = out.result;
    }
    return result;
}

/* --- nsnt/hal.h --- */

uint32_t nsnt_hal_time_us(void)
{
    uint16_t saved;
    uint32_t t;
    /* The fast loop updates the same clock: mask it for the few cycles here. */
    NSNT_F28_CRITICAL_BEGIN(saved);
    t = nsnt_f28_time_us_update(&g_nsnt_f28_hal.clock, nsnt_f28_timer_cycles(&nsnt_f28_cpu_timer2_regs));
    NSNT_F28_CRITICAL_END(saved);
    return t;
}

nsnt_status_t nsnt_hal_read_joint_angles(float *beta_rad, uint16_t n)
{
    const nsnt_f28_hal_t *h = &g_nsnt_f28_hal;
    uint16_t position[NSNT_F28_MAX_JOINTS];
    int16_t ok = 1;
    uint16_t saved;
    uint16_t i;
    if (n > h->cfg.n_joints) {
        return NSNT_ERR_SENSOR;
    }
    /* A consistent snapshot: all angles from the same fast-loop tick. */
    NSNT_F28_CRITICAL_BEGIN(saved);
    for (i = 0u; i < n; ++i) {
        position[i] = h->joint[i].position;
        ok = (int16_t)(ok && nsnt_f28_ssi_valid(&h->joint[i]));
    }
    NSNT_F28_CRITICAL_END(saved);
    if (!ok) {
        return NSNT_ERR_SENSOR;
    }
    for (i = 0u; i < n; ++i) {
        beta_rad[i] = nsnt_f28_joint_angle_rad(position[i], h->cfg.joint_zero_counts[i], h->cfg.ssi.fmt.data_bits,
                                               h->cfg.joint_negate[i]);
    }
    return NSNT_OK;
}

nsnt_status_t nsnt_hal_read_wheel_speeds(float *right_radps, float *left_radps)
{
    /* The mean over the control period since the last read (what the
     * predictor integrates), not the fast loop's latest 1 ms sample. */
    nsnt_f28_hal_t *h = &g_nsnt_f28_hal;
    const uint32_t now_us = nsnt_hal_time_us();
    int16_t ok;
    uint16_t saved;
    NSNT_F28_CRITICAL_BEGIN(saved);
    ok = (int16_t)(h->eqep_right.valid && h->eqep_left.valid);
    ok = (int16_t)(nsnt_f28_eqep_mean_speed(&nsnt_f28_eqep1_regs, &h->eqep_right, now_us, right_radps) && ok);
    ok = (int16_t)(nsnt_f28_eqep_mean_speed(&nsnt_f28_eqep2_regs, &h->eqep_left, now_us, left_radps) && ok);
    NSNT_F28_CRITICAL_END(saved);
    return ok ? NSNT_OK : NSNT_ERR_SENSOR;
}

nsnt_status_t nsnt_hal_read_guidance_pose(nsnt_pose_t *q_N)
{
    /* The robot has no external pose: the core's estimator makes it. */
    (void)q_N;
    return NSNT_ERR_SENSOR;
}

nsnt_status_t nsnt_hal_read_camera_pose(nsnt_pose_t *z, uint32_t *capture_us)
{
    nsnt_f28_hal_t *h = &g_nsnt_f28_hal;
    feed_link(h);
    return nsnt_can_link_pop_camera_pose(&h->link, z, capture_us);
}

void nsnt_hal_write_wheel_speeds(float right_radps, float left_radps)
{
    uint16_t saved;
    /* Both or neither: the fast loop must not pair a new right with an old left. */
    NSNT_F28_CRITICAL_BEGIN(saved);
    g_nsnt_f28_hal.setpoint_right_radps = right_radps;
    g_nsnt_f28_hal.setpoint_left_radps = left_radps;
    NSNT_F28_CRITICAL_END(saved);
}

void nsnt_hal_publish_telemetry(const nsnt_telemetry_t *telemetry)
{
    nsnt_f28_hal_t *h = &g_nsnt_f28_hal;
    nsnt_can_frame_t frames[NSNT_F28_TX_BOARD];
    nsnt_can_link_timing_t timing;
    uint16_t n = 0u;
    uint16_t k;
    uint16_t saved;
    const uint32_t cpu = h->cfg.cycles_per_us > 0u ? h->cfg.cycles_per_us : 1u;
    h->telemetry = telemetry;
    NSNT_F28_CRITICAL_BEGIN(saved);
    timing.target_faults = (uint16_t)(h->deadline.faults | h->fast.latched_target | h->operator_faults |
                                      (h->fast.latched_core != 0u ? NSNT_F28_FAULT_CORE : 0u));
    NSNT_F28_CRITICAL_END(saved);
    timing.task_exec_us = h->perf_task.last_cycles / cpu;
    timing.fast_exec_max_us = h->perf_fast.max_cycles / cpu;
    timing.deadline_misses = h->deadline.task_overruns + h->deadline.missed_slots;
    /* The frames come in the order of the transmit mailboxes: status ..
     * rejects, then the joint groups (more than the board's joints do not
     * fit: nothing is built then, counted as busy). */
    if (nsnt_can_link_build_telemetry(&h->link, telemetry, &timing, frames, NSNT_F28_TX_BOARD, &n).error !=
        NSNT_CAN_OK) {
        ++h->telemetry_busy;
        return;
    }
    for (k = 0u; k < n; ++k) {
        send_frame(h, (uint16_t)(NSNT_F28_TX_TELEMETRY + k), &frames[k]);
    }
}

void nsnt_hal_report_fault(uint16_t fault_bits)
{
    uint16_t saved;
    /* The next fast tick applies the fault policy to them (nsnt/fast_loop.h). */
    NSNT_F28_CRITICAL_BEGIN(saved);
    g_nsnt_f28_hal.core_pending = (uint16_t)(g_nsnt_f28_hal.core_pending | fault_bits);
    NSNT_F28_CRITICAL_END(saved);
}
