/*
 * nsnt/fixed/core.h - which numeric core runs the control kernels: the float
 * core (nsnt/controller.h and the modules it calls) or its fixed-point twin
 * (nsnt/fixed/, docs/fixed-point.md). The build chooses which exist
 * (NSNT_WITH_FLOAT_CORE, NSNT_WITH_FIXED_CORE in nsnt/config.h); where both
 * do, a task and a fast loop choose after init.
 */
#ifndef NSNT_FIXED_CORE_H
#define NSNT_FIXED_CORE_H

#include "nsnt/config.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
    NSNT_CORE_FLOAT = 0, /* single-precision float kernels */
    NSNT_CORE_FIXED = 1  /* Q16.16 / Q8.24 kernels, integers only */
} nsnt_core_t;

/* The core a task or fast loop runs after init: the float core when built. */
#if NSNT_WITH_FLOAT_CORE
#define NSNT_CORE_DEFAULT NSNT_CORE_FLOAT
#else
#define NSNT_CORE_DEFAULT NSNT_CORE_FIXED
#endif

#ifdef __cplusplus
}
#endif

#endif /* NSNT_FIXED_CORE_H */
