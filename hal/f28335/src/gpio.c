/* gpio.c - pin multiplexing and output writes (SPRUFB0 "GPIO"; register
 * layout in gpio_regs.h). */
#include "nsnt/f28335/gpio.h"

#include "nsnt/f28335/protect.h"
#include "nsnt/f28335/regs/gpio_regs.h"

const nsnt_f28_pin_t nsnt_f28_board_pins[] = {
    {.pin = 0u, .mux = 1u, .output = 0, .pullup = 0},  /* EPWM1A */
    {.pin = 1u, .mux = 0u, .output = 1, .pullup = 0},  /* DIR right */
    {.pin = 2u, .mux = 1u, .output = 0, .pullup = 0},  /* EPWM2A */
    {.pin = 3u, .mux = 0u, .output = 1, .pullup = 0},  /* DIR left */
    {.pin = 4u, .mux = 0u, .output = 1, .pullup = 0},  /* ENABLE */
    {.pin = 8u, .mux = 0u, .output = 1, .pullup = 0},  /* SSI select 1 */
    {.pin = 9u, .mux = 0u, .output = 1, .pullup = 0},  /* SSI select 2 */
    {.pin = 10u, .mux = 0u, .output = 1, .pullup = 0}, /* SSI select 3 */
    {.pin = 11u, .mux = 0u, .output = 1, .pullup = 0}, /* SSI select 4 */
    {.pin = 12u, .mux = 1u, .output = 0, .pullup = 1}, /* TZ1: the drives' open-drain fault line */
    {.pin = 16u, .mux = 1u, .output = 0, .pullup = 1}, /* SPISIMOA */
    {.pin = 17u, .mux = 1u, .output = 0, .pullup = 1}, /* SPISOMIA: a broken line reads all ones */
    {.pin = 18u, .mux = 1u, .output = 0, .pullup = 1}, /* SPICLKA */
    {.pin = 24u, .mux = 2u, .output = 0, .pullup = 1}, /* EQEP2A */
    {.pin = 25u, .mux = 2u, .output = 0, .pullup = 1}, /* EQEP2B */
    {.pin = 26u, .mux = 2u, .output = 0, .pullup = 1}, /* EQEP2I */
    {.pin = 30u, .mux = 1u, .output = 0, .pullup = 1}, /* CANRXA */
    {.pin = 31u, .mux = 1u, .output = 0, .pullup = 1}, /* CANTXA */
    {.pin = 50u, .mux = 1u, .output = 0, .pullup = 1}, /* EQEP1A */
    {.pin = 51u, .mux = 1u, .output = 0, .pullup = 1}, /* EQEP1B */
    {.pin = 53u, .mux = 1u, .output = 0, .pullup = 1}, /* EQEP1I */
};
const uint16_t nsnt_f28_board_pin_count = (uint16_t)(sizeof nsnt_f28_board_pins / sizeof nsnt_f28_board_pins[0]);

#define PINS_PER_PORT  32u
#define PINS_PER_MUX   16u
#define MUX_FIELD_MASK ((uint32_t)3u)

/* Returns the mux register of pin (port A or B, low or high half). */
static volatile uint32_t *mux_register(uint16_t pin)
{
    volatile nsnt_f28_gpio_ctrl_regs_t *g = &nsnt_f28_gpio_ctrl_regs;
    volatile uint32_t *const halves[4] = {&g->GPAMUX1, &g->GPAMUX2, &g->GPBMUX1, &g->GPBMUX2};
    return halves[pin / PINS_PER_MUX];
}

/* Returns the qualifier-select register of pin (the same halves as the mux registers). */
static volatile uint32_t *qsel_register(uint16_t pin)
{
    volatile nsnt_f28_gpio_ctrl_regs_t *g = &nsnt_f28_gpio_ctrl_regs;
    volatile uint32_t *const halves[4] = {&g->GPAQSEL1, &g->GPAQSEL2, &g->GPBQSEL1, &g->GPBQSEL2};
    return halves[pin / PINS_PER_MUX];
}

/* Applies one pin (already range-checked). */
static void apply_pin(const nsnt_f28_pin_t *p)
{
    volatile nsnt_f28_gpio_ctrl_regs_t *g = &nsnt_f28_gpio_ctrl_regs;
    const int16_t port_b = (int16_t)(p->pin >= PINS_PER_PORT);
    const uint32_t bit = (uint32_t)1u << (p->pin % PINS_PER_PORT);
    const uint16_t shift = (uint16_t)(2u * (p->pin % PINS_PER_MUX));
    volatile uint32_t *mux = mux_register(p->pin);
    volatile uint32_t *dir = port_b ? &g->GPBDIR : &g->GPADIR;
    volatile uint32_t *pud = port_b ? &g->GPBPUD : &g->GPAPUD;
    uint32_t shadow;

    if (p->output) {
        nsnt_f28_gpio_write(p->pin, 0); /* the latch first, then the direction: no glitch */
    }
    shadow = *mux;
    shadow = (shadow & ~(MUX_FIELD_MASK << shift)) | ((uint32_t)p->mux << shift);
    *mux = shadow;
    *dir = p->output ? (*dir | bit) : (*dir & ~bit);
    *pud = p->pullup ? (*pud & ~bit) : (*pud | bit); /* GPxPUD: 1 disables the pull-up */
}

int16_t nsnt_f28_gpio_apply(const nsnt_f28_pin_t *pins, uint16_t count)
{
    uint16_t i;
    int16_t ok = 1;
    NSNT_F28_EALLOW();
    for (i = 0u; i < count; ++i) {
        if (pins[i].pin >= 2u * PINS_PER_PORT || pins[i].mux > 3u || (pins[i].output && pins[i].mux != 0u)) {
            ok = 0;
            break;
        }
        apply_pin(&pins[i]);
    }
    NSNT_F28_EDIS();
    return ok;
}

#define QSEL_ASYNC ((uint32_t)3u) /* 11b: no synchronisation or qualification */

void nsnt_f28_gpio_async(uint16_t pin)
{
    volatile uint32_t *q;
    if (pin >= 2u * PINS_PER_PORT) {
        return;
    }
    q = qsel_register(pin);
    NSNT_F28_EALLOW();
    *q = *q | (QSEL_ASYNC << (2u * (pin % PINS_PER_MUX)));
    NSNT_F28_EDIS();
}

int16_t nsnt_f28_gpio_read(uint16_t pin)
{
    const volatile nsnt_f28_gpio_data_regs_t *d = &nsnt_f28_gpio_data_regs;
    const uint32_t bit = (uint32_t)1u << (pin % PINS_PER_PORT);
    if (pin >= 2u * PINS_PER_PORT) {
        return 0;
    }
    return (int16_t)(((pin < PINS_PER_PORT ? d->GPADAT : d->GPBDAT) & bit) != 0u);
}

void nsnt_f28_gpio_write(uint16_t pin, int16_t level)
{
    volatile nsnt_f28_gpio_data_regs_t *d = &nsnt_f28_gpio_data_regs;
    const uint32_t bit = (uint32_t)1u << (pin % PINS_PER_PORT);
    if (pin >= 2u * PINS_PER_PORT) {
        return;
    }
    /* SET/CLEAR registers: one write, no read-modify-write of GPxDAT that
     * could undo a change an interrupt made in between. */
    if (pin < PINS_PER_PORT) {
        if (level) {
            d->GPASET = bit;
        } else {
            d->GPACLEAR = bit;
        }
    } else if (level) {
        d->GPBSET = bit;
    } else {
        d->GPBCLEAR = bit;
    }
}
