/*
 * nsnt/hal_host.h - the host (SIL) backend of nsnt/hal.h, and the setters the
 * simulator uses to play the world. One static instance: one vehicle per
 * process, which is how the simulator runs; call nsnt_hal_host_reset()
 * between runs in one process (tests).
 */
#ifndef NSNT_HAL_HOST_H
#define NSNT_HAL_HOST_H

#include <stdint.h>

#include "nsnt/fast_loop.h"
#include "nsnt/hal.h"
#include "nsnt/wheel_pi.h"

#ifdef __cplusplus
extern "C" {
#endif

#define NSNT_HAL_HOST_CAMERA_QUEUE 8u

/* Returns the backend to its power-on state: time 0, no readings, zero commands. */
void nsnt_hal_host_reset(void);

/* Sets the clock nsnt_hal_time_us() reports (simulation time, lockstep). */
void nsnt_hal_host_set_time_us(uint32_t t_us);

/* Sets the joint angles the next reads return; valid = 0 makes them fail. */
void nsnt_hal_host_set_joint_angles(const float *beta_rad, uint16_t n, int16_t valid);

/* Sets the wheel speeds the next reads return. */
void nsnt_hal_host_set_wheel_speeds(float right_radps, float left_radps, int16_t valid);

/* Sets the guidance pose estimate the next reads return. */
void nsnt_hal_host_set_guidance_pose(const nsnt_pose_t *q_N, int16_t valid);

/* Queues one camera pose taken at capture_us for nsnt_hal_read_camera_pose().
 * Returns 0 when the queue (NSNT_HAL_HOST_CAMERA_QUEUE deep) was full and the
 * oldest sample was dropped to make room, as a receive FIFO would. */
int16_t nsnt_hal_host_push_camera_pose(const nsnt_pose_t *z, uint32_t capture_us);

/* Where nsnt_hal_read_camera_pose() takes its samples from, instead of the
 * queue of nsnt_hal_host_push_camera_pose(): the contract of that function. */
typedef nsnt_status_t (*nsnt_hal_host_camera_source_t)(nsnt_pose_t *z, uint32_t *capture_us);

/* Called with each record nsnt_hal_publish_telemetry() publishes. */
typedef void (*nsnt_hal_host_telemetry_sink_t)(const nsnt_telemetry_t *telemetry);

/* Sets the camera source (NULL: the push queue, the power-on default). The
 * CAN link of the SIL (nsnt/hal_host_can.h) plugs in here. */
void nsnt_hal_host_set_camera_source(nsnt_hal_host_camera_source_t source);

/* Sets the telemetry sink (NULL: none, the power-on default). */
void nsnt_hal_host_set_telemetry_sink(nsnt_hal_host_telemetry_sink_t sink);

/* Configures the two wheel PI speed loops the fast loop runs (both wheels
 * the same gains), keeping the stop ramp. Returns the check of cfg. */
nsnt_check_t nsnt_hal_host_configure_wheel_loops(const nsnt_wheel_pi_cfg_t *cfg);

/* Chooses the numeric core of the wheel PI loops (float after reset),
 * kept across nsnt_hal_host_configure_wheel_loops; the control task's is
 * nsnt_control_task_use_core. Returns nsnt_fast_loop_use_core's check once
 * the loops are configured (then also from configure). */
nsnt_check_t nsnt_hal_host_use_core(nsnt_core_t core);

/* Sets the duration [s] of the fast loop's controlled stop (the ramp of
 * NSNT_REACT_RAMP_CUT faults), > 0; until set, such a fault cuts the drives
 * at the first step. Returns NSNT_ERR_STOP_RAMP for a bad duration. */
nsnt_check_t nsnt_hal_host_set_stop_ramp(float stop_ramp_s);

/* Tells the fast loop whether each drive is at its current limit (+1, -1 in
 * that direction, 0 not), as a drive's "limit active" output would. */
void nsnt_hal_host_set_drive_limits(int16_t right_sign, int16_t left_sign);

/* Raises NSNT_TARGET_FAULT_* bits for the next fast step, as the robot's
 * deadline monitor, watchdog or interrupt handlers would (the SIL has none). */
void nsnt_hal_host_raise_target_fault(uint16_t fault_bits);

/* Raises NSNT_TARGET_FAULT_* bits at every fast step from now on, as the
 * robot's backend raises the operator's stops and its hold until started
 * (nsnt/can/operator.h), until a re-arm or a release clears them. */
void nsnt_hal_host_hold_target_faults(uint16_t fault_bits);

/* Returns the bits nsnt_hal_host_hold_target_faults() holds. */
uint16_t nsnt_hal_host_held_target_faults(void);

/* Writes the faults waiting for the next fast step: NSNT_FAULT_* the core
 * reported and NSNT_TARGET_FAULT_* raised or held. */
void nsnt_hal_host_pending_faults(uint16_t *core, uint16_t *target);

/* Ends the hold until started: stops holding NSNT_TARGET_FAULT_NOT_ARMED and
 * clears the fast loop's latch of it, keeping the setpoints the live task
 * wrote (the operator module releases only when nothing else is latched). */
void nsnt_hal_host_release_hold(void);

/* Clears every latched stop of the fast loop, the pending faults and the
 * held ones but NOT_ARMED, and sets both wheel setpoints to zero until the
 * control task writes new ones (the operator's re-arm). */
void nsnt_hal_host_rearm(void);

/* Writes 1 to each flag whose PI output was clipped at the supply in the
 * last fast step. */
void nsnt_hal_host_wheel_loop_saturated(int16_t *right, int16_t *left);

/* One step of the fast loop (nsnt/fast_loop.h), as the 1 kHz interrupt runs
 * it on the robot: the fault policy on the faults reported since the last
 * step, then the firmware PI loops on the core's last setpoints and the
 * measured wheel speeds; returns the motor voltages [V] (0 V with the drives
 * cut). Before the wheel loops are configured it returns 0 V. */
void nsnt_hal_host_fast_step(float measured_right_radps, float measured_left_radps, float *voltage_right_V,
                             float *voltage_left_V);

/* Returns the last fast step's outputs (voltages, drives enabled, stop factor). */
nsnt_fast_loop_out_t nsnt_hal_host_fast_output(void);

/* Returns the fast loop's state (latched faults, ramp), for tests and logs. */
const nsnt_fast_loop_t *nsnt_hal_host_fast_loop(void);

/* Returns the last wheel speed setpoints written by the core. */
void nsnt_hal_host_wheel_command(float *right_radps, float *left_radps);

/* Returns the last telemetry record published, and how many were published. */
const nsnt_telemetry_t *nsnt_hal_host_last_telemetry(uint32_t *count);

/* Returns the OR of every fault reported since the last reset. */
uint16_t nsnt_hal_host_faults(void);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_HAL_HOST_H */
