/* hal_pil.h - the HAL backend of the PIL image (nsnt_pil_m4f.elf): the
 * readings are the ones the host's plant sent for the period, the wheel
 * command is kept for the reply. No camera (ideal mode). */
#ifndef NSNT_HAL_PIL_H
#define NSNT_HAL_PIL_H

#include "nsnt/hal.h"
#include "pil_wire.h"

/* Makes inputs the readings of the coming period. */
void hal_pil_set_inputs(const pil_inputs_t *inputs);

/* Returns the last wheel command the task wrote (0, 0 before the first). */
void hal_pil_wheel_command(float *right_radps, float *left_radps);

#endif
