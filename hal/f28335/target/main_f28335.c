/* main_f28335.c - the robot image: the RAM functions' copy, flash wait
 * states, the stack paint, start-up, the interrupt wrappers, real-time
 * debug mode and the idle loop (target only: cl2000 keywords and CPU
 * registers; every body it calls is host-tested). */
#include <stdint.h>

#include "nsnt/can/messages.h"
#include "nsnt/control_task.h"
#include "nsnt/f28335/board.h"
#include "nsnt/f28335/cpu_timer.h"
#include "nsnt/f28335/pie.h"
#include "nsnt/f28335/protect.h"
#include "nsnt/f28335/regs/cpu_timer_regs.h"
#include "nsnt/f28335/regs/flash_regs.h"
#include "nsnt/f28335/robot_config.h"
#include "nsnt/f28335/stack_use.h"

#if defined(__TI_COMPILER_VERSION__)
extern __cregister volatile unsigned int IER;
extern __cregister volatile unsigned int IFR;
#define NSNT_F28_INTERRUPT        __interrupt
#define NSNT_F28_EINT()           __asm(" clrc INTM")
#define NSNT_F28_DINT()           __asm(" setc INTM")
#define NSNT_F28_FLUSH_PIPELINE() __asm(" RPT #7 || NOP")
/* Real-time debug mode: DBGM (ST1 bit 1) cleared lets the debugger read and
 * write memory while the CPU runs, so CCS watches g_nsnt_f28_hal live. */
#define NSNT_F28_ENABLE_REALTIME_DEBUG() __asm(" CLRC DBGM")
/* The wait-state set-up must run from RAM (it changes the flash's own
 * timing) and must stay a function there: inlined into main(), which runs
 * from flash, its body would run from flash too. */
#pragma CODE_SECTION(flash_wait_states, ".TI.ramfunc")
#pragma FUNC_CANNOT_INLINE(flash_wait_states)
#else /* host syntax check only: this file is never linked on the host */
static volatile unsigned int IER;
static volatile unsigned int IFR;
#define NSNT_F28_INTERRUPT
#define NSNT_F28_EINT()                  ((void)0)
#define NSNT_F28_DINT()                  ((void)0)
#define NSNT_F28_FLUSH_PIPELINE()        ((void)0)
#define NSNT_F28_ENABLE_REALTIME_DEBUG() ((void)0)
#endif

/* Defined by F28335.cmd: where .TI.ramfunc is loaded (flash) and runs (L0/L1),
 * and its size (the address of the size symbol is its value, in words); the
 * stack's bounds. */
extern uint16_t nsnt_f28_ramfunc_load_start[];
extern uint16_t nsnt_f28_ramfunc_load_size[];
extern uint16_t nsnt_f28_ramfunc_run_start[];
extern uint16_t nsnt_f28_stack_start[];
extern uint16_t nsnt_f28_stack_end[];

static nsnt_control_task_t g_task; /* the 100 Hz task (watch g_task.telemetry in CCS) */

/* Copies the RAM functions from their flash load image to L0/L1: before
 * the first call of any of them. */
static void copy_ramfuncs(void)
{
    const uint16_t *from = nsnt_f28_ramfunc_load_start;
    uint16_t *to = nsnt_f28_ramfunc_run_start;
    const uintptr_t words = (uintptr_t)nsnt_f28_ramfunc_load_size;
    uintptr_t i;
    for (i = 0u; i < words; ++i) {
        to[i] = from[i];
    }
}

/* Sets the flash wait states for 150 MHz and the pipeline; runs from RAM. */
static void flash_wait_states(void)
{
    NSNT_F28_EALLOW();
    nsnt_f28_flash_regs.FOPT = NSNT_F28_FOPT_ENPIPE;
    nsnt_f28_flash_regs.FBANKWAIT = NSNT_F28_FBANKWAIT_150MHZ;
    nsnt_f28_flash_regs.FOTPWAIT = NSNT_F28_FOTPWAIT_150MHZ;
    nsnt_f28_flash_regs.FSTDBYWAIT = NSNT_F28_FLASH_STANDBY_WAIT;
    nsnt_f28_flash_regs.FACTIVEWAIT = NSNT_F28_FLASH_STANDBY_WAIT;
    NSNT_F28_EDIS();
    /* The pipeline must be flushed before the next flash fetch: 8 cycles. */
    NSNT_F28_FLUSH_PIPELINE();
}

/* CPU Timer 0, 100 Hz: the control task, preemptible by the fast loop and CAN. */
static NSNT_F28_INTERRUPT void control_isr(void)
{
    const unsigned int saved_ier = IER;
    nsnt_f28_timer_clear_flag(&nsnt_f28_cpu_timer0_regs);
    nsnt_f28_pie_ack(1u);
    /* C28x interrupts do not nest by themselves: allow INT13 and INT9 only. */
    IER = NSNT_F28_IER_FAST_LOOP | NSNT_F28_IER_CAN;
    NSNT_F28_EINT();
    nsnt_f28_hal_control_begin(nsnt_f28_timer_cycles(&nsnt_f28_cpu_timer2_regs));
    (void)nsnt_control_task_step(&g_task);
    (void)nsnt_f28_hal_operator_step(&g_task); /* the task's context: re-arm must not preempt a step */
    nsnt_f28_hal_control_end(nsnt_f28_timer_cycles(&nsnt_f28_cpu_timer2_regs));
    NSNT_F28_DINT();
    IER = saved_ier;
}

/* CPU Timer 1, 1 kHz: wheel loops; not preempted. */
static NSNT_F28_INTERRUPT void fast_loop_isr(void)
{
    nsnt_f28_timer_clear_flag(&nsnt_f28_cpu_timer1_regs); /* INT13 has no PIE group to ack */
    nsnt_f28_hal_fast_step(nsnt_f28_timer_cycles(&nsnt_f28_cpu_timer2_regs));
    nsnt_f28_hal_fast_done(nsnt_f28_timer_cycles(&nsnt_f28_cpu_timer2_regs));
}

/* eCAN-A line 0: receive mailboxes into the queues. */
static NSNT_F28_INTERRUPT void can_rx_isr(void)
{
    nsnt_f28_hal_can_rx();
    nsnt_f28_pie_ack(9u);
}

/* Illegal-instruction trap: the outputs low and the fault latched, then no
 * return (the instruction that trapped would run again, and nothing the CPU
 * computes is trusted now): the watchdog, whose keys no one writes any more,
 * resets the device within 17.5 ms, and the start-up then keeps the drives
 * off (NSNT_F28_FAULT_WATCHDOG_RESET) until re-armed. */
static NSNT_F28_INTERRUPT void illegal_isr(void)
{
    nsnt_f28_hal_illegal_trap();
    for (;;) {
        /* Wait for the watchdog reset. */
    }
}

/* Every other vector: latch the fault, acknowledge everything, carry on stopping. */
static NSNT_F28_INTERRUPT void unexpected_isr(void)
{
    nsnt_f28_hal_unexpected_interrupt();
    nsnt_f28_pie_ctrl_regs.PIEACK = 0x0FFFu;
}

/* Returns never: start-up, then idle while the interrupts run the robot. */
int main(void)
{
    const nsnt_f28_isr_set_t isrs = {control_isr, fast_loop_isr, can_rx_isr, illegal_isr, unexpected_isr};
    volatile uint16_t frame_mark = 0u; /* a word of main()'s frame: the stack in use ends near it */
    NSNT_F28_DINT();
    IER = 0u;
    IFR = 0u;
    /* Paint the stack above main()'s frame, leaving a margin for that frame
     * and the painting call's own (the C28x stack grows up). */
    nsnt_f28_stack_paint(
        (volatile uint16_t *)((uintptr_t)&frame_mark + NSNT_F28_STACK_PAINT_MARGIN_WORDS * sizeof(uint16_t)),
        nsnt_f28_stack_end);
    copy_ramfuncs();
    flash_wait_states();
    (void)nsnt_f28_board_init(&nsnt_f28_robot_hal, &isrs, NSNT_CAN_ID_CAMERA_POSE, NSNT_CAN_ID_OPERATOR_COMMAND);
    nsnt_f28_hal_set_stack(nsnt_f28_stack_start, nsnt_f28_stack_end);
    /* A bad configuration leaves the task uninitialised: it then commands
     * zero. The robot's also needs a wheel speed limit (no limit, 0, is for
     * the ideal SIL only). */
    if (nsnt_tractor_check_limited(&nsnt_f28_robot_controller.tractor).status == NSNT_OK) {
        (void)nsnt_control_task_init(&g_task, &nsnt_f28_robot_controller);
    }
    (void)nsnt_control_task_use_estimator(&g_task, &nsnt_f28_robot_estimator, NSNT_F28_ROBOT_STOP_RAMP_S);
    IER = NSNT_F28_IER_CONTROL | NSNT_F28_IER_CAN | NSNT_F28_IER_FAST_LOOP;
    NSNT_F28_ENABLE_REALTIME_DEBUG();
    NSNT_F28_EINT();
    for (;;) {
        /* Idle: everything happens in the interrupts. */
    }
}
