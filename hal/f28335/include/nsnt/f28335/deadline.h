/*
 * deadline.h - the 100 Hz slot is enforced, not only measured (after
 * ODrive: a missed slot sets an error and disarms the motor).
 *
 * The fast loop (1 kHz) calls nsnt_f28_deadline_fast_tick() every tick, the
 * control task calls nsnt_f28_deadline_task_done() at the end of every step.
 * A fault latches when
 *  - a control step took longer than its budget (overrun), or
 *  - no control step completed for late_ticks fast ticks (the task is stuck,
 *    starved or its timer died: the "software watchdog"), or
 *  - a fast-loop run took longer than its own budget, or
 *  - another source latched one (a watchdog reset or a clock failure at
 *    boot, an unexpected interrupt, an illegal-instruction trap:
 *    nsnt_f28_deadline_latch()).
 * The monitor only detects and latches; what the vehicle does about each
 * fault is the core's fault policy (nsnt/fast_loop.h), which the fast loop
 * applies to these bits. Only nsnt_f28_deadline_rearm() clears the latch.
 *
 * The hardware watchdog covers what this cannot: a fast loop that stops
 * running (see clock.h: the 0x55/0xAA keys are split between the loops, and
 * the fast loop writes both while it holds a latched stop).
 */
#ifndef NSNT_F28335_DEADLINE_H
#define NSNT_F28335_DEADLINE_H

#include <stdint.h>

#include "nsnt/fast_loop.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Target fault bits (nsnt_f28_deadline_t.faults), reported in telemetry:
 * the core's target-side fault classes, so that the fault policy applies to
 * them as they are. */
#define NSNT_F28_FAULT_TASK_OVERRUN   NSNT_TARGET_FAULT_TASK_OVERRUN
#define NSNT_F28_FAULT_TASK_MISSED    NSNT_TARGET_FAULT_TASK_MISSED
#define NSNT_F28_FAULT_FAST_OVERRUN   NSNT_TARGET_FAULT_FAST_OVERRUN
#define NSNT_F28_FAULT_WATCHDOG_RESET NSNT_TARGET_FAULT_WATCHDOG_RESET
#define NSNT_F28_FAULT_UNEXPECTED_ISR NSNT_TARGET_FAULT_UNEXPECTED_ISR
#define NSNT_F28_FAULT_CLOCK          NSNT_TARGET_FAULT_CLOCK
#define NSNT_F28_FAULT_ILLEGAL_INSTR  NSNT_TARGET_FAULT_ILLEGAL_INSTR
#define NSNT_F28_FAULT_DRIVE          NSNT_TARGET_FAULT_DRIVE_FAULT /* the trip zone, see hal_f28335.h */

typedef struct {
    uint32_t task_budget_cycles; /* longest acceptable control step [cycles] */
    uint32_t fast_budget_cycles; /* longest acceptable fast-loop run [cycles] */
    uint16_t late_ticks;         /* fast ticks without a completed step before the fault */
} nsnt_f28_deadline_cfg_t;

typedef struct {
    nsnt_f28_deadline_cfg_t cfg;
    uint16_t ticks_since_task; /* fast ticks since the last completed step */
    uint16_t faults;           /* latched NSNT_F28_FAULT_* bits */
    uint32_t task_overruns;    /* steps over budget (counted even while latched) */
    uint32_t missed_slots;     /* late_ticks expiries */
    uint32_t fast_overruns;    /* fast runs over budget */
} nsnt_f28_deadline_t;

/* Resets d: no fault. */
void nsnt_f28_deadline_init(nsnt_f28_deadline_t *d, const nsnt_f28_deadline_cfg_t *cfg);

/* Records a completed control step that took elapsed_cycles. */
void nsnt_f28_deadline_task_done(nsnt_f28_deadline_t *d, uint32_t elapsed_cycles);

/* Records a fast-loop run of elapsed_cycles (0 when not measured). */
void nsnt_f28_deadline_fast_done(nsnt_f28_deadline_t *d, uint32_t elapsed_cycles);

/* Advances one fast tick (the missed-slot check) and returns the latched faults. */
uint16_t nsnt_f28_deadline_fast_tick(nsnt_f28_deadline_t *d);

/* Latches fault bits from another source (a watchdog reset or a clock
 * failure at start-up, an unexpected interrupt). */
void nsnt_f28_deadline_latch(nsnt_f28_deadline_t *d, uint16_t fault_bits);

/* Clears the latch (an operator's deliberate re-arm only). */
void nsnt_f28_deadline_rearm(nsnt_f28_deadline_t *d);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_F28335_DEADLINE_H */
