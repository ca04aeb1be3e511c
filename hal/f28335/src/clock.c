/* clock.c - PLL to 150 MHz, peripheral clock enables, watchdog control.
 * Register facts: SPRUFB0 "Clocking" and "Watchdog Block"; sysctrl_regs.h. */
#include "nsnt/f28335/clock.h"

#include "nsnt/f28335/protect.h"
#include "nsnt/f28335/regs/sysctrl_regs.h"
#include "nsnt/f28335/wait.h"

/* LOSPCP value for LSPCLK = SYSCLKOUT / 4 (the reset value, set explicitly). */
#define LOSPCP_DIV4 2u

nsnt_f28_status_t nsnt_f28_clock_init(uint16_t pll_div)
{
    volatile nsnt_f28_sysctrl_regs_t *sc = &nsnt_f28_sysctrl_regs;
    if (pll_div < 1u || pll_div > 10u) {
        return NSNT_F28_ERR_RANGE;
    }
    /* In limp mode the PLL must not be touched (SPRUFB0): report instead. */
    if ((sc->PLLSTS & NSNT_F28_PLLSTS_MCLKSTS) != 0u) {
        return NSNT_F28_ERR_LIMP;
    }
    NSNT_F28_EALLOW();
    /* DIVSEL must be /4 before PLLCR changes, so that SYSCLKOUT never exceeds 150 MHz in between. */
    sc->PLLSTS = (uint16_t)(sc->PLLSTS & (uint16_t)~NSNT_F28_PLLSTS_DIVSEL_MASK);
    if ((uint16_t)(sc->PLLCR & NSNT_F28_PLLCR_DIV_MASK) != pll_div) {
        /* The missing-clock detector must be off while the PLL relocks. */
        sc->PLLSTS = (uint16_t)(sc->PLLSTS | NSNT_F28_PLLSTS_MCLKOFF);
        sc->PLLCR = pll_div;
        NSNT_F28_EDIS();
        if (!nsnt_f28_wait16(&sc->PLLSTS, NSNT_F28_PLLSTS_PLLLOCKS, NSNT_F28_PLLSTS_PLLLOCKS,
                             NSNT_F28_PLL_LOCK_POLLS)) {
            return NSNT_F28_ERR_TIMEOUT;
        }
        NSNT_F28_EALLOW();
        sc->PLLSTS = (uint16_t)(sc->PLLSTS & (uint16_t)~NSNT_F28_PLLSTS_MCLKOFF);
    }
    sc->PLLSTS = (uint16_t)((sc->PLLSTS & (uint16_t)~NSNT_F28_PLLSTS_DIVSEL_MASK) |
                            (uint16_t)(NSNT_F28_PLLSTS_DIVSEL_BY2 << NSNT_F28_PLLSTS_DIVSEL_SHIFT));
    sc->LOSPCP = LOSPCP_DIV4;
    NSNT_F28_EDIS();
    return NSNT_F28_OK;
}

void nsnt_f28_clock_enable_peripherals(void)
{
    volatile nsnt_f28_sysctrl_regs_t *sc = &nsnt_f28_sysctrl_regs;
    NSNT_F28_EALLOW();
    /* TBCLKSYNC stays 0 while the ePWMs are configured (SPRUG04). */
    sc->PCLKCR0 = (uint16_t)((sc->PCLKCR0 | NSNT_F28_PCLKCR0_SPIAENCLK | NSNT_F28_PCLKCR0_ECANAENCLK) &
                             (uint16_t)~NSNT_F28_PCLKCR0_TBCLKSYNC);
    sc->PCLKCR1 = (uint16_t)(sc->PCLKCR1 | NSNT_F28_PCLKCR1_EPWM1ENCLK | NSNT_F28_PCLKCR1_EPWM2ENCLK |
                             NSNT_F28_PCLKCR1_EQEP1ENCLK | NSNT_F28_PCLKCR1_EQEP2ENCLK);
    sc->PCLKCR3 = (uint16_t)(sc->PCLKCR3 | NSNT_F28_PCLKCR3_CPUTIMER0ENCLK | NSNT_F28_PCLKCR3_CPUTIMER1ENCLK |
                             NSNT_F28_PCLKCR3_CPUTIMER2ENCLK | NSNT_F28_PCLKCR3_GPIOINENCLK);
    NSNT_F28_EDIS();
}

void nsnt_f28_clock_start_pwm_timebase(void)
{
    NSNT_F28_EALLOW();
    nsnt_f28_sysctrl_regs.PCLKCR0 = (uint16_t)(nsnt_f28_sysctrl_regs.PCLKCR0 | NSNT_F28_PCLKCR0_TBCLKSYNC);
    NSNT_F28_EDIS();
}

void nsnt_f28_watchdog_disable(void)
{
    NSNT_F28_EALLOW();
    /* WDCHK must read 101b in every write, or the device resets at once. */
    nsnt_f28_sysctrl_regs.WDCR = (uint16_t)(NSNT_F28_WDCR_WDCHK | NSNT_F28_WDCR_WDDIS);
    NSNT_F28_EDIS();
}

void nsnt_f28_watchdog_enable(uint16_t wdps)
{
    NSNT_F28_EALLOW();
    /* Reset mode, not the WAKEINT interrupt: a CPU stuck with interrupts
     * masked would never run an interrupt, but is always reset. */
    nsnt_f28_sysctrl_regs.SCSR = 0u; /* WDENINT = 0; writing 0 leaves WDOVERRIDE as it is */
    nsnt_f28_sysctrl_regs.WDKEY = NSNT_F28_WDKEY_ENABLE_RESET;
    NSNT_F28_WDKEY_WRITTEN(NSNT_F28_WDKEY_ENABLE_RESET);
    nsnt_f28_sysctrl_regs.WDKEY = NSNT_F28_WDKEY_RESET;
    NSNT_F28_WDKEY_WRITTEN(NSNT_F28_WDKEY_RESET);
    nsnt_f28_sysctrl_regs.WDCR = (uint16_t)(NSNT_F28_WDCR_WDCHK | (wdps & NSNT_F28_WDCR_WDPS_MASK));
    NSNT_F28_EDIS();
}

void nsnt_f28_watchdog_key_arm(void)
{
    NSNT_F28_EALLOW();
    nsnt_f28_sysctrl_regs.WDKEY = NSNT_F28_WDKEY_ENABLE_RESET;
    NSNT_F28_WDKEY_WRITTEN(NSNT_F28_WDKEY_ENABLE_RESET);
    NSNT_F28_EDIS();
}

void nsnt_f28_watchdog_key_reset(void)
{
    NSNT_F28_EALLOW();
    nsnt_f28_sysctrl_regs.WDKEY = NSNT_F28_WDKEY_RESET;
    NSNT_F28_WDKEY_WRITTEN(NSNT_F28_WDKEY_RESET);
    NSNT_F28_EDIS();
}

int16_t nsnt_f28_watchdog_caused_reset(void)
{
    const uint16_t wdcr = nsnt_f28_sysctrl_regs.WDCR;
    if ((wdcr & NSNT_F28_WDCR_WDFLAG) == 0u) {
        return 0;
    }
    NSNT_F28_EALLOW();
    /* Write 1 to WDFLAG to clear it; keep the prescaler and the enable as they are. */
    nsnt_f28_sysctrl_regs.WDCR = (uint16_t)(NSNT_F28_WDCR_WDCHK | NSNT_F28_WDCR_WDFLAG |
                                            (wdcr & (uint16_t)(NSNT_F28_WDCR_WDDIS | NSNT_F28_WDCR_WDPS_MASK)));
    NSNT_F28_EDIS();
    return 1;
}

uint32_t nsnt_f28_watchdog_timeout_us(uint32_t oscclk_hz, uint16_t wdps)
{
    /* WDPS 0 and 1 divide by 1, k by 2^(k-1); 256 WDCLK counts to overflow. */
    const uint32_t prescale = (wdps <= 1u) ? (uint32_t)1u : ((uint32_t)1u << (wdps - 1u));
    const uint32_t cycles = 512uL * 256uL * prescale; /* OSCCLK cycles, <= 8.4e6 */
    /* oscclk_hz is a whole number of MHz for every crystal the F28335 takes. */
    return cycles / (oscclk_hz / 1000000uL);
}
