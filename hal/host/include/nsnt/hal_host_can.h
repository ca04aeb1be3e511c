/*
 * nsnt/hal_host_can.h - the DSP's end of the CAN link in the SIL: the host
 * backend (nsnt/hal_host.h) takes its camera poses and operator commands from
 * received frames and sends telemetry and heartbeats as frames, through the
 * same link layer (nsnt/can/link.h) and codec the F28335 backend runs. The
 * simulator carries the frames over its simulated bus (host_sim, docs/can.md
 * "The SIL on the bus").
 *
 * One static instance, like the host backend; nsnt_hal_host_reset() turns it
 * off (the camera source and telemetry sink go back to their defaults), so
 * enable it after each reset.
 */
#ifndef NSNT_HAL_HOST_CAN_H
#define NSNT_HAL_HOST_CAN_H

#include <stdint.h>

#include "nsnt/can/codec.h"
#include "nsnt/can/link.h"
#include "nsnt/can/operator.h"
#include "nsnt/control_task.h"

#ifdef __cplusplus
extern "C" {
#endif

#define NSNT_HAL_HOST_CAN_TX_QUEUE 32u /* frames waiting for the bus (two periods of telemetry and more) */

typedef struct {
    uint32_t heartbeat_timeout_us; /* PC heartbeat timeout (0: the link's default) */
    float moving_threshold_radps;  /* |measured wheel speed| above it: the vehicle moves (no parameter writes) */
    float control_period_s;        /* the task's period: heartbeat_dsp and telemetry_board every DBC period */
} nsnt_hal_host_can_cfg_t;

/* What the DSP end counted since it was enabled. */
typedef struct {
    uint32_t frames_received;  /* every frame handed in */
    uint32_t frames_accepted;  /* of those, what the codec decoded (the link may still refuse it by meaning) */
    uint32_t frames_sent;      /* queued for the bus */
    uint32_t tx_dropped;       /* not queued: the transmit queue was full */
    uint32_t telemetry_failed; /* periods whose telemetry could not be built */
} nsnt_hal_host_can_stats_t;

/* Switches the host backend to the link: camera poses from camera_pose /
 * camera_pose_time frames, telemetry out as frames, and the operator state
 * machine: the drives are held (NSNT_TARGET_FAULT_NOT_ARMED) until arm and
 * start come, as on the robot. Clears the link. */
void nsnt_hal_host_can_enable(const nsnt_hal_host_can_cfg_t *cfg);

/* Takes one frame that arrived at DSP time arrival_us (as the eCAN
 * interrupt would). Returns the codec's verdict; refusals are counted by the
 * link (nsnt_hal_host_can_link()->refused). */
nsnt_can_result_t nsnt_hal_host_can_receive(const nsnt_can_frame_t *frame, uint32_t arrival_us);

/* The end of a control period, after nsnt_control_task_step(task) in the
 * task's context, as the F28335 backend's operator step: the operator
 * module's tick (heartbeat loss) and every waiting command, applied to the
 * host backend (held faults, release, re-arm); every DBC period
 * heartbeat_dsp (the module's state) and telemetry_board. */
void nsnt_hal_host_can_after_step(nsnt_control_task_t *task);

/* Takes the oldest frame the DSP end has queued for the bus. Returns 1 and
 * writes *out, or 0 when none waits. */
int16_t nsnt_hal_host_can_take_tx(nsnt_can_frame_t *out);

/* Returns the link's state (refusal counts, PC heartbeat), for logs and tests. */
const nsnt_can_link_t *nsnt_hal_host_can_link(void);

/* Returns the operator state machine (armed, started, its counts). */
const nsnt_can_operator_t *nsnt_hal_host_can_operator(void);

/* Returns the DSP end's counts. */
nsnt_hal_host_can_stats_t nsnt_hal_host_can_stats(void);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_HAL_HOST_CAN_H */
