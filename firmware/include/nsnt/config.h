/*
 * nsnt/config.h - compile-time limits and feature defaults of the control core.
 *
 * Every flag has a default here; a build overrides it with -D, never by
 * editing this file. The core uses static storage only, so these limits size
 * every array in it.
 */
#ifndef NSNT_CONFIG_H
#define NSNT_CONFIG_H

/* Largest number of trailers N the core is built for. 20 is the robot
 * image's; the CMake build of the tree sets it with its cache variable
 * NSNT_MAX_TRAILERS (64 for the SIL). Storage grows linearly (a few floats per
 * trailer; the F28335's RAM per N is in bench/README.md); the practical
 * limit on N is the gain of the J^-1 product, not memory or CPU. */
#ifndef NSNT_MAX_TRAILERS
#define NSNT_MAX_TRAILERS 20
#endif

/* Reference speed below which condition C2 (||u_Nr|| != 0) counts as broken
 * [m/s]. Below it the heading of a path-defined reference is undefined and
 * omega_Nr = curvature * speed blows up. */
#ifndef NSNT_REF_MIN_SPEED_MPS
#define NSNT_REF_MIN_SPEED_MPS 1.0e-4f
#endif

/* Which numeric cores the firmware contains (docs/fixed-point.md): the
 * float core, its fixed-point twin for parts without an FPU, or both (the
 * SIL, which chooses per task: nsnt_control_task_use_core). */
#ifndef NSNT_WITH_FLOAT_CORE
#define NSNT_WITH_FLOAT_CORE 1
#endif
#ifndef NSNT_WITH_FIXED_CORE
#define NSNT_WITH_FIXED_CORE 1
#endif

#if !NSNT_WITH_FLOAT_CORE && !NSNT_WITH_FIXED_CORE
#error "at least one of NSNT_WITH_FLOAT_CORE and NSNT_WITH_FIXED_CORE must be 1"
#endif

#if NSNT_MAX_TRAILERS < 1
#error "NSNT_MAX_TRAILERS must be at least 1"
#endif

#endif /* NSNT_CONFIG_H */
