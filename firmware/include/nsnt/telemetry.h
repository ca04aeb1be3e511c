/*
 * nsnt/telemetry.h - the record the control task fills every period.
 */
#ifndef NSNT_TELEMETRY_H
#define NSNT_TELEMETRY_H

#include <stdint.h>

#include "nsnt/config.h"
#include "nsnt/status.h"
#include "nsnt/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Fault bits (nsnt_telemetry_t.faults; 16 bits on CAN). The task zeroes the
 * period's wheel command on each, except NSNT_FAULT_CAMERA_SILENT, which it
 * ramps to zero, and NSNT_FAULT_CLOCK_STEP and NSNT_FAULT_JOINT_LIMIT, whose
 * command the fast loop ramps to zero; what the fast loop does beyond that is
 * the fault policy (nsnt/fast_loop.h). */
#define NSNT_FAULT_NONE          0x0000u
#define NSNT_FAULT_SENSOR        0x0001u /* a joint angle or the pose estimate was not finite or missing */
#define NSNT_FAULT_REFERENCE     0x0002u /* the reference broke C2 at this instant */
#define NSNT_FAULT_NONFINITE_CMD 0x0004u /* the law produced a non-finite command (replaced by zero) */
#define NSNT_FAULT_NOT_INIT      0x0008u /* step before a successful init */
#define NSNT_FAULT_CAMERA_SILENT 0x0010u /* no camera fix within the timeout: controlled stop, latched */
#define NSNT_FAULT_CLOCK_STEP                                                                                          \
    0x0020u /* the HAL clock did not advance one period (+- half a period) since the last step */
#define NSNT_FAULT_ESTIMATE    0x0040u /* the pose estimate became non-finite: it restarts from the next camera fix */
#define NSNT_FAULT_JOINT_LIMIT 0x0080u /* a joint angle reached its configured limit |beta_i| >= joint_limit_rad[i] */

typedef struct {
    uint32_t step;         /* control period index k */
    float t_s;             /* k / rate [s] */
    nsnt_ref_sample_t ref; /* q_Nr(t), u_Nr(t) */
    nsnt_pose_t q_N;       /* guidance pose used (estimate) */
    uint16_t n_trailers;
    float beta_rad[NSNT_MAX_TRAILERS]; /* joint angles used (measured) */
    nsnt_guidance_error_t e_N;         /* q_Nr - q_N */
    nsnt_twist_t phi;                  /* outer-loop output Phi(e_N, t) */
    nsnt_twist_t u0_raw;               /* cascade output (eq. 20), before scaling */
    nsnt_twist_t u0_cmd;               /* command after the scaling block */
    float scale;                       /* scaling factor s >= 1 */
    float wheel_right_radps;           /* wheel speed commands [rad/s] */
    float wheel_left_radps;
    uint16_t jackknife_joints;  /* articulations with v_{i-1} v_i < 0 in the model's prediction */
    uint16_t faults;            /* NSNT_FAULT_* bits of this period */
    int16_t estimated;          /* 1: q_N is the firmware's estimate; 0: the HAL's pose */
    uint16_t camera_fused;      /* camera samples accepted in this period */
    uint32_t camera_accepted;   /* camera samples accepted since init */
    uint32_t camera_rejected;   /* camera samples rejected since init (gate, age, NaN) */
    uint32_t camera_reacquired; /* restarts of the estimate from agreeing gated-out samples since init */
    float stop_factor;          /* 1 normally; ramps to 0 in a controlled stop */
    nsnt_status_t status;       /* NSNT_OK, or the reason for a zero command */
} nsnt_telemetry_t;

#ifdef __cplusplus
}
#endif

#endif /* NSNT_TELEMETRY_H */
