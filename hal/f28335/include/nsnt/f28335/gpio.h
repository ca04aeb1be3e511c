/*
 * gpio.h - pin multiplexing of the tractor board, and the GPIO outputs.
 *
 * Pin map (SPRS439 "GPIO MUX" tables; the board must match it):
 *   GPIO0  EPWM1A  (mux 1)  right drive PWM
 *   GPIO1  output           right drive DIR (1 = forward)
 *   GPIO2  EPWM2A  (mux 1)  left drive PWM
 *   GPIO3  output           left drive DIR (1 = forward)
 *   GPIO4  output           drive ENABLE of both drives (1 = enabled; the board
 *                           pulls it low, so a reset or a blank chip disables them)
 *   GPIO8..11 outputs       SSI data-line select of joint encoders 1..4 (1 = selected)
 *   GPIO12 TZ1      (mux 1) the drives' fault line, active low: the open-drain
 *                           fault outputs of both drives wired together, so the
 *                           internal pull-up holds it high while neither pulls;
 *                           asynchronous input (no qualification), so a trip
 *                           acts even without SYSCLKOUT; both ePWMs trip on it
 *   GPIO16 SPISIMOA (mux 1) unused by SSI (the encoders only talk)
 *   GPIO17 SPISOMIA (mux 1) SSI data (via the selected RS-422 receiver)
 *   GPIO18 SPICLKA  (mux 1) SSI clock to all encoders (RS-422 driver)
 *   GPIO24 EQEP2A, GPIO25 EQEP2B, GPIO26 EQEP2I (mux 2)  left wheel encoder
 *   GPIO30 CANRXA, GPIO31 CANTXA (mux 1)
 *   GPIO50 EQEP1A, GPIO51 EQEP1B, GPIO53 EQEP1I (mux 1)  right wheel encoder
 *     (eQEP1 is not on GPIO20..23 because those carry McBSP-A on other boards)
 */
#ifndef NSNT_F28335_GPIO_H
#define NSNT_F28335_GPIO_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define NSNT_F28_PIN_DIR_RIGHT   1u
#define NSNT_F28_PIN_DIR_LEFT    3u
#define NSNT_F28_PIN_DRIVE_EN    4u
#define NSNT_F28_PIN_DRIVE_FAULT 12u /* TZ1 at mux 1 */
#define NSNT_F28_DRIVE_FAULT_TZ  1u  /* the trip-zone input on that pin */
#define NSNT_F28_PIN_SSI_SEL0    8u  /* encoder k on pin 8 + k */
#define NSNT_F28_SSI_SELECTS     4u

typedef struct {
    uint16_t pin;   /* GPIO number 0..63 */
    uint16_t mux;   /* 0 = GPIO, 1..3 = peripheral function */
    int16_t output; /* 1 = GPIO output (mux 0 only), driven low first */
    int16_t pullup; /* 1 = internal pull-up on */
} nsnt_f28_pin_t;

/* The board's pin table, and its length. */
extern const nsnt_f28_pin_t nsnt_f28_board_pins[];
extern const uint16_t nsnt_f28_board_pin_count;

/* Applies pins[0..count-1]: outputs are driven low before they become
 * outputs (no glitch on ENABLE), then mux and pull-ups. Returns 0 if a pin
 * number or mux value is out of range (nothing after it is applied), else 1. */
int16_t nsnt_f28_gpio_apply(const nsnt_f28_pin_t *pins, uint16_t count);

/* Makes input pin (0..63) asynchronous: no qualification by SYSCLKOUT
 * (GPxQSELn field 11b), as a trip-zone input should be. */
void nsnt_f28_gpio_async(uint16_t pin);

/* Returns the level (0 or 1) GPxDAT reads on pin (0..63), whatever its mux. */
int16_t nsnt_f28_gpio_read(uint16_t pin);

/* Drives GPIO pin (0..63) high (level 1) or low. */
void nsnt_f28_gpio_write(uint16_t pin, int16_t level);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_F28335_GPIO_H */
