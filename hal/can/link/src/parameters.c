/*
 * The parameters the PC may write over parameter_write, named after their
 * scenario keys (docs/scenarios.md). The bounds are tighter than the core's
 * admissibility checks (outer_loop.c, pose_estimator.c): a write is a tuning
 * step at standstill, not a new configuration, so it stays within a range a
 * bench run has shown to be sane. Bounds are inclusive, in the value
 * signal's raw unit (1e-6 of the parameter's unit), so the check is exact.
 * Each names the core's tunable it sets; the operator applies a write
 * through nsnt_control_task_tune(), which checks it again as init does.
 */
#include <stddef.h>

#include "nsnt/can/link.h"

const nsnt_can_link_parameter_t nsnt_can_link_parameters[NSNT_CAN_LINK_PARAMETER_COUNT] = {
    {.id = 1u,
     .name = "controller.outer_loop.k0",
     .unit = "1/m^2",
     .tunable = NSNT_TUNE_OUTER_K0,
     .min_micro = 1000000,
     .max_micro = 1000000000},
    {.id = 2u,
     .name = "controller.outer_loop.xi",
     .unit = "-",
     .tunable = NSNT_TUNE_OUTER_XI,
     .min_micro = 100000,
     .max_micro = 10000000},
    {.id = 3u,
     .name = "controller.estimator.gain_position",
     .unit = "-",
     .tunable = NSNT_TUNE_ESTIMATOR_GAIN_POSITION,
     .min_micro = 1000,
     .max_micro = 1000000},
    {.id = 4u,
     .name = "controller.estimator.gain_heading",
     .unit = "-",
     .tunable = NSNT_TUNE_ESTIMATOR_GAIN_HEADING,
     .min_micro = 1000,
     .max_micro = 1000000},
    {.id = 5u,
     .name = "controller.estimator.gate_position",
     .unit = "m",
     .tunable = NSNT_TUNE_ESTIMATOR_GATE_POSITION,
     .min_micro = 1000,
     .max_micro = 1000000},
    {.id = 6u,
     .name = "controller.estimator.gate_heading",
     .unit = "rad",
     .tunable = NSNT_TUNE_ESTIMATOR_GATE_HEADING,
     .min_micro = 10000,
     .max_micro = 3140000},
};

const nsnt_can_link_parameter_t *nsnt_can_link_parameter(uint16_t id)
{
    uint16_t i;
    for (i = 0u; i < NSNT_CAN_LINK_PARAMETER_COUNT; ++i) {
        if (nsnt_can_link_parameters[i].id == id) {
            return &nsnt_can_link_parameters[i];
        }
    }
    return NULL;
}
