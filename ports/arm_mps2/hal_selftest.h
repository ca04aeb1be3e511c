/* hal_selftest.h - a HAL backend for the port's images (self-test, bench):
 * the world is a small float model of the vehicle, stepped by the image.
 * It measures exactly: joint angles and pose of the model, wheel speeds equal
 * to the last command, and (once switched on) a camera pose of the guidance
 * segment every camera period, read as taken. */
#ifndef NSNT_HAL_SELFTEST_H
#define NSNT_HAL_SELFTEST_H

#include "nsnt/hal.h"
#include "nsnt/vehicle.h"

/* Sets the vehicle the HAL pretends to measure, and its start. */
void hal_selftest_reset(const nsnt_chain_t *chain, const nsnt_tractor_t *tractor, const float *beta_rad,
                        const nsnt_pose_t *q_N);

/* Switches the camera on: it takes the model's guidance pose now and then
 * every period_us of model time (a multiple of the advance steps). 0: off,
 * the state after reset. */
void hal_selftest_camera(uint32_t period_us);

/* Advances the model by dt_s with the last wheel command, in n_sub Euler steps. */
void hal_selftest_advance(float dt_s, uint16_t n_sub);

/* Returns the model's guidance pose. */
nsnt_pose_t hal_selftest_pose(void);

#endif
