/*
 * nsnt/status.h - status codes and the result of a parameter check.
 *
 * A check reports the first error it finds and names the culprit (a trailer
 * index where there is one); warnings do not stop anything but are reported
 * as bits beside the status.
 *
 * Every code has an explicit value: the number travels in telemetry (CAN,
 * trace files), so a new code is appended before NSNT_STATUS_COUNT and no
 * existing value changes.
 */
#ifndef NSNT_STATUS_H
#define NSNT_STATUS_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
    NSNT_OK = 0,
    NSNT_ERR_NULL = 1,                /* a required pointer was NULL */
    NSNT_ERR_NONFINITE = 2,           /* a parameter or input is NaN or infinite */
    NSNT_ERR_N_RANGE = 3,             /* number of trailers outside 1..NSNT_MAX_TRAILERS */
    NSNT_ERR_LENGTH = 4,              /* a trailer length L_i <= 0 */
    NSNT_ERR_A1_ZERO_OFFSET = 5,      /* assumption A1 broken: L_hi == 0 (J_i^-1 does not exist) */
    NSNT_ERR_A3_OFFSET_TOO_LONG = 6,  /* assumption A3 broken: L_hi < 0 and |L_hi| >= L_i */
    NSNT_ERR_TRACTOR = 7,             /* wheel radius or track width <= 0, or omega_m < 0 */
    NSNT_ERR_RATE = 8,                /* control rate <= 0 */
    NSNT_ERR_GAIN = 9,                /* an outer-loop gain outside its admissible range */
    NSNT_ERR_LAW = 10,                /* unknown outer-loop law */
    NSNT_ERR_REF_PARAM = 11,          /* a reference parameter outside its range */
    NSNT_ERR_REF_SPEED_ZERO = 12,     /* condition C2 broken: the reference speed vanishes */
    NSNT_ERR_SENSOR = 13,             /* a sensor reading is missing or not finite */
    NSNT_ERR_NOT_INITIALISED = 14,    /* a step was called before a successful init */
    NSNT_ERR_NO_DATA = 15,            /* no new sample is waiting (not an error for a poll) */
    NSNT_ERR_NO_FIX = 16,             /* the pose estimate waits for its first camera fix */
    NSNT_ERR_CAMERA_SILENT = 17,      /* no camera fix for too long: controlled stop (latched) */
    NSNT_ERR_WHEEL_PI = 18,           /* a wheel PI gain, output limit or period outside its range */
    NSNT_ERR_ESTIMATOR = 19,          /* an estimator gain, gate or silence timeout outside its range */
    NSNT_ERR_STOP_RAMP = 20,          /* the controlled stop's ramp duration is not finite and > 0 */
    NSNT_ERR_CLOCK_STEP = 21,         /* the HAL clock stepped: not one period (+- half) since the last step */
    NSNT_ERR_ESTIMATE_NONFINITE = 22, /* the predicted pose was not finite: the estimate waits for a new fix */
    NSNT_ERR_SCALE_OVERFLOW = 23,     /* a wheel speed over omega_m overflowed float: no usable command */
    NSNT_ERR_JOINT_LIMIT_CFG = 24,    /* a joint limit is neither 0 (none) nor in (0, pi] */
    NSNT_ERR_JOINT_LIMIT = 25,        /* a joint angle reached its limit: controlled stop */
    NSNT_ERR_NO_WHEEL_LIMIT = 26,     /* a vehicle image needs a finite wheel speed limit omega_m > 0 */
    NSNT_ERR_Q_RANGE = 27,            /* a configuration value the fixed core's formats cannot hold */
    NSNT_ERR_Q_SATURATED = 28,        /* a fixed-point stage saturated: no usable command */
    NSNT_ERR_CORE_UNAVAILABLE = 29,   /* the numeric core asked for is not built in (nsnt/config.h) */
    NSNT_STATUS_COUNT = 30
} nsnt_status_t;

/* Warning bits (nsnt_check_t.warnings). */
#define NSNT_WARN_NONE           0x0000u
#define NSNT_WARN_A2_MIXED_SIGNS 0x0001u /* A2 broken: offsets of both signs (S-P condition (19) cannot hold) */

typedef struct {
    nsnt_status_t status;   /* first error found; NSNT_OK if none */
    uint16_t trailer_index; /* 1-based trailer that caused it; 0 if not trailer-specific */
    uint16_t warnings;      /* NSNT_WARN_* bits, reported even when status is NSNT_OK */
} nsnt_check_t;

/* Returns a check result made of its three parts. */
nsnt_check_t nsnt_check_make(nsnt_status_t status, uint16_t trailer_index, uint16_t warnings);

/* Returns a short static English description of a status code. */
const char *nsnt_status_str(nsnt_status_t status);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_STATUS_H */
