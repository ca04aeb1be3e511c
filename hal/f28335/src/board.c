/* board.c - start-up sequence of the tractor board (see board.h). */
#include "nsnt/f28335/board.h"

#include "nsnt/f28335/clock.h"
#include "nsnt/f28335/cpu_timer.h"
#include "nsnt/f28335/ecan.h"
#include "nsnt/f28335/eqep.h"
#include "nsnt/f28335/gpio.h"
#include "nsnt/f28335/pie.h"
#include "nsnt/f28335/pwm.h"
#include "nsnt/f28335/regs/cpu_timer_regs.h"
#include "nsnt/f28335/regs/epwm_regs.h"
#include "nsnt/f28335/regs/eqep_regs.h"
#include "nsnt/f28335/ssi_spi.h"

/* Returns the DBC identifier of transmit mailbox offset k (NSNT_F28_TX_*). */
static uint32_t transmit_id(uint16_t k)
{
    if (k < NSNT_F28_TX_SINGLES) {
        return NSNT_CAN_ID_TELEMETRY_STATUS + k; /* the DBC numbers status .. rejects in a row */
    }
    if (k < NSNT_F28_TX_BOARD) {
        return NSNT_CAN_ID_TELEMETRY_JOINTS;
    }
    return k == NSNT_F28_TX_BOARD ? NSNT_CAN_ID_TELEMETRY_BOARD : NSNT_CAN_ID_HEARTBEAT_DSP;
}

uint16_t nsnt_f28_board_mailboxes(const nsnt_f28_hal_cfg_t *cfg, uint32_t camera_id, uint32_t operator_id,
                                  nsnt_f28_can_mailbox_cfg_t *out)
{
    uint16_t n = 0u;
    uint16_t k;
    for (k = 0u; k < cfg->camera_mailboxes && n < NSNT_F28_BOARD_MAILBOXES; ++k, ++n) {
        out[n].mailbox = (uint16_t)(cfg->camera_mailbox + k);
        out[n].receive = 1;
        out[n].id = camera_id;
        out[n].extended = 0;
        out[n].accept_mask = NSNT_F28_CAMERA_ACCEPT_MASK;
        out[n].priority = 0u;
        /* Several mailboxes, one id: all but the lowest (searched last) are
         * overwrite-protected, so a burst fills them in turn instead of
         * overwriting one. */
        out[n].protect = (int16_t)(k > 0u);
    }
    for (k = 0u; k < cfg->operator_mailboxes && n < NSNT_F28_BOARD_MAILBOXES; ++k, ++n) {
        out[n].mailbox = (uint16_t)(cfg->operator_mailbox + k);
        out[n].receive = 1;
        out[n].id = operator_id;
        out[n].extended = 0;
        out[n].accept_mask = NSNT_F28_OPERATOR_ACCEPT_MASK;
        out[n].priority = 0u;
        out[n].protect = (int16_t)(k > 0u);
    }
    for (k = 0u; k < NSNT_F28_TX_MAILBOXES && n < NSNT_F28_BOARD_MAILBOXES; ++k, ++n) {
        out[n].mailbox = (uint16_t)(cfg->telemetry_mailbox + k);
        out[n].receive = 0;
        out[n].id = transmit_id(k);
        out[n].extended = 0;
        out[n].accept_mask = 0u;
        out[n].priority = (uint16_t)(NSNT_F28_TX_MAILBOXES - k); /* TPL: the link's order */
        out[n].protect = 0;
    }
    return n;
}

uint16_t nsnt_f28_board_init(const nsnt_f28_hal_cfg_t *cfg, const nsnt_f28_isr_set_t *isrs, uint32_t camera_id,
                             uint32_t operator_id)
{
    nsnt_f28_can_mailbox_cfg_t mailboxes[NSNT_F28_BOARD_MAILBOXES];
    nsnt_f28_can_timing_t can_timing;
    uint16_t faults = 0u;
    uint16_t n_mailboxes;
    uint16_t brr;
    uint32_t prd_control = 0u;
    uint32_t prd_fast = 0u;

    /* Read the flag before anything else writes WDCR. */
    if (nsnt_f28_watchdog_caused_reset()) {
        faults |= NSNT_F28_FAULT_WATCHDOG_RESET;
    }
    nsnt_f28_watchdog_disable();
    if (nsnt_f28_clock_init(NSNT_F28_PLL_DIV) != NSNT_F28_OK) {
        faults |= NSNT_F28_FAULT_CLOCK;
    }
    nsnt_f28_clock_enable_peripherals();
    (void)nsnt_f28_gpio_apply(nsnt_f28_board_pins, nsnt_f28_board_pin_count);
    nsnt_f28_gpio_async(NSNT_F28_PIN_DRIVE_FAULT);

    nsnt_f28_pie_init(isrs->unexpected);
    nsnt_f28_pie_set_vector(NSNT_F28_VEC_TINT0, isrs->control);
    nsnt_f28_pie_set_vector(NSNT_F28_VEC_TINT1, isrs->fast_loop);
    nsnt_f28_pie_set_vector(NSNT_F28_VEC_ECAN0INTA, isrs->can_rx);
    nsnt_f28_pie_set_vector(NSNT_F28_VEC_ILLEGAL, isrs->illegal);

    (void)nsnt_f28_timer_period(NSNT_F28_SYSCLK_HZ, NSNT_F28_CONTROL_RATE_HZ, &prd_control);
    (void)nsnt_f28_timer_period(NSNT_F28_SYSCLK_HZ, NSNT_F28_FAST_RATE_HZ, &prd_fast);
    nsnt_f28_timer_setup(&nsnt_f28_cpu_timer0_regs, prd_control, 1);
    nsnt_f28_timer_setup(&nsnt_f28_cpu_timer1_regs, prd_fast, 1);
    nsnt_f28_timer_setup(&nsnt_f28_cpu_timer2_regs, NSNT_F28_FREE_RUN_PRD, 0);
    nsnt_f28_hal_init(cfg, nsnt_f28_timer_cycles(&nsnt_f28_cpu_timer2_regs));

    nsnt_f28_eqep_setup(&nsnt_f28_eqep1_regs, &g_nsnt_f28_hal.eqep_right, &cfg->eqep_right);
    nsnt_f28_eqep_setup(&nsnt_f28_eqep2_regs, &g_nsnt_f28_hal.eqep_left, &cfg->eqep_left);
    {
        /* Start the odometry's mean-speed window now, so that the first
         * control period already reads a speed (the wheels stand still). */
        float unused_radps;
        const uint32_t now_us = nsnt_hal_time_us();
        (void)nsnt_f28_eqep_mean_speed(&nsnt_f28_eqep1_regs, &g_nsnt_f28_hal.eqep_right, now_us, &unused_radps);
        (void)nsnt_f28_eqep_mean_speed(&nsnt_f28_eqep2_regs, &g_nsnt_f28_hal.eqep_left, now_us, &unused_radps);
    }
    nsnt_f28_pwm_setup(&nsnt_f28_epwm1_regs, cfg->pwm_tbprd);
    nsnt_f28_pwm_setup(&nsnt_f28_epwm2_regs, cfg->pwm_tbprd);
    /* The drives' fault line forces both outputs low in hardware; the fast
     * loop sees the trip and latches NSNT_F28_FAULT_DRIVE. */
    (void)nsnt_f28_pwm_trip_setup(&nsnt_f28_epwm1_regs, NSNT_F28_DRIVE_FAULT_TZ);
    (void)nsnt_f28_pwm_trip_setup(&nsnt_f28_epwm2_regs, NSNT_F28_DRIVE_FAULT_TZ);
    nsnt_f28_clock_start_pwm_timebase();
    if (nsnt_f28_spi_brr(NSNT_F28_LSPCLK_HZ, NSNT_F28_SSI_BAUD_HZ, &brr) == NSNT_F28_OK) {
        nsnt_f28_ssi_spi_setup(brr);
    }
    n_mailboxes = nsnt_f28_board_mailboxes(cfg, camera_id, operator_id, mailboxes);
    if (nsnt_f28_can_bit_timing(NSNT_F28_CAN_CLK_HZ, NSNT_F28_CAN_BITRATE, &can_timing) == NSNT_F28_OK) {
        /* A CAN failure is not a reason to stop: no camera fix means no motion anyway. */
        (void)nsnt_f28_can_init(&can_timing, mailboxes, n_mailboxes);
    }

    if (faults != 0u) {
        /* The fault policy cuts the drives at once for these: they stay off until re-armed. */
        nsnt_f28_deadline_latch(&g_nsnt_f28_hal.deadline, faults);
    }

    nsnt_f28_watchdog_enable(NSNT_F28_WDPS);
    nsnt_f28_timer_start(&nsnt_f28_cpu_timer2_regs);
    nsnt_f28_timer_start(&nsnt_f28_cpu_timer1_regs);
    nsnt_f28_timer_start(&nsnt_f28_cpu_timer0_regs);
    nsnt_f28_pie_enable(1u, 7u); /* TINT0 */
    nsnt_f28_pie_enable(9u, 5u); /* ECAN0INTA */
    return faults;
}
