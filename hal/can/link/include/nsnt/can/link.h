/*
 * nsnt/can/link.h - the DSP side of the CAN link (hal/can/nsnt.dbc): what a
 * backend feeds with received frames and asks for frames to send.
 *
 * Portable C99 for the C28x and the host: all state in nsnt_can_link_t,
 * owned by the caller, no heap; bytes in 16-bit cells (nsnt_can_frame_t).
 * Every received frame goes through the codec's strict decode (identifier,
 * DLC, cells, CRC, ranges, then the counter window of its message); what the
 * codec accepts the link then judges by meaning (camera pairing, parameter
 * table, standstill). Every refusal is counted by reason
 * (nsnt_can_link_refusal_t) and reported in telemetry_rejects.
 *
 * Contexts: nsnt_can_link_receive() and the builders may run in the CAN
 * path (interrupt or the control task) and the pops in the control task; the
 * link does no locking, so a backend that receives in an interrupt calls the
 * pops with that interrupt masked (or receives from a mailbox poll in the task).
 */
#ifndef NSNT_CAN_LINK_H
#define NSNT_CAN_LINK_H

#include <stdint.h>

#include "nsnt/can/codec.h"
#include "nsnt/control_task.h"
#include "nsnt/status.h"
#include "nsnt/telemetry.h"
#include "nsnt/types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define NSNT_CAN_LINK_PAIR_WINDOW_US       20000u  /* a camera half waits this long for its twin [us] */
#define NSNT_CAN_LINK_HEARTBEAT_TIMEOUT_US 300000u /* default: 3 heartbeat_pc periods without one [us] */
#define NSNT_CAN_LINK_CAMERA_QUEUE         4u      /* paired camera poses waiting for the control task */
#define NSNT_CAN_LINK_COMMAND_QUEUE        4u      /* operator commands waiting for the control task */
#define NSNT_CAN_LINK_PARAMETER_COUNT      6u
#define NSNT_CAN_LINK_JOINT_GROUP_SIZE     3u /* joint angles per telemetry_joints frame */
#define NSNT_CAN_LINK_JOINT_GROUPS         7u /* groups the DBC declares (21 joints) */
/* Frames of one period: the 8 single telemetry frames and the joint groups. */
#define NSNT_CAN_LINK_TELEMETRY_MAX_FRAMES (8u + NSNT_CAN_LINK_JOINT_GROUPS)

/* Why a frame was refused. Each has its own count. */
typedef enum {
    NSNT_CAN_LINK_REFUSED_CRC = 0,               /* the CRC did not match */
    NSNT_CAN_LINK_REFUSED_COUNTER_REPEAT = 1,    /* the counter did not move: a replayed frame */
    NSNT_CAN_LINK_REFUSED_COUNTER_STALE = 2,     /* the counter jumped beyond the window */
    NSNT_CAN_LINK_REFUSED_RANGE = 3,             /* a signal (or the multiplexer) outside its range */
    NSNT_CAN_LINK_REFUSED_DLC = 4,               /* the length is not the message's */
    NSNT_CAN_LINK_REFUSED_FORMAT = 5,            /* unknown or extended identifier, a cell over 8 bits */
    NSNT_CAN_LINK_REFUSED_NOT_FOR_DSP = 6,       /* a frame the DSP itself sends (telemetry, heartbeat_dsp) */
    NSNT_CAN_LINK_REFUSED_UNKNOWN_PARAMETER = 7, /* parameter_write: the id is not in the table */
    NSNT_CAN_LINK_REFUSED_PARAMETER_BOUNDS = 8,  /* parameter_write: the value outside the parameter's bounds */
    NSNT_CAN_LINK_REFUSED_NOT_STANDSTILL = 9,    /* parameter_write while the vehicle moves */
    NSNT_CAN_LINK_REFUSED_QUEUE_FULL = 10,       /* a command or camera pose found its queue full (dropped) */
    NSNT_CAN_LINK_REFUSED_CAMERA_UNPAIRED = 11,  /* a camera half whose twin did not come in the window */
    NSNT_CAN_LINK_REFUSAL_COUNT = 12
} nsnt_can_link_refusal_t;

/* What the control context is asked to do. */
typedef enum {
    NSNT_CAN_LINK_CMD_ARM = 1,
    NSNT_CAN_LINK_CMD_START = 2,          /* trajectory_id from start_at_us (DSP clock) */
    NSNT_CAN_LINK_CMD_STOP = 3,           /* controlled stop */
    NSNT_CAN_LINK_CMD_EMERGENCY_STOP = 4, /* cut the drives */
    NSNT_CAN_LINK_CMD_REARM = 5,          /* nsnt_control_task_rearm() and nsnt_fast_loop_rearm(), from the task */
    NSNT_CAN_LINK_CMD_PARAMETER = 6       /* parameter_id := value (checked against the table, at standstill) */
} nsnt_can_link_command_kind_t;

typedef struct {
    nsnt_can_link_command_kind_t kind;
    uint16_t trajectory_id; /* START */
    uint32_t start_at_us;   /* START: DSP clock time of the trajectory's t = 0 [us] */
    uint16_t parameter_id;  /* PARAMETER: an id of nsnt_can_link_parameters */
    float value;            /* PARAMETER: in the parameter's unit */
} nsnt_can_link_command_t;

/* A parameter the PC may write: its id on the bus, its scenario key, its
 * bounds, and the core's tunable it changes (nsnt_control_task_tune). */
typedef struct {
    uint16_t id;
    const char *name; /* the scenario key (docs/scenarios.md) */
    const char *unit;
    nsnt_tunable_t tunable;
    int32_t min_micro; /* the bounds, inclusive, in 1e-6 of unit (parameter_write.value's raw unit) */
    int32_t max_micro;
} nsnt_can_link_parameter_t;

/* The writable parameters (hal/can/link/src/parameters.c). */
extern const nsnt_can_link_parameter_t nsnt_can_link_parameters[NSNT_CAN_LINK_PARAMETER_COUNT];

/* Returns the table entry with this id, or NULL. */
const nsnt_can_link_parameter_t *nsnt_can_link_parameter(uint16_t id);

/* State of the PC heartbeat. */
typedef enum {
    NSNT_CAN_LINK_PC_NONE = 0,  /* no heartbeat_pc since init */
    NSNT_CAN_LINK_PC_ALIVE = 1, /* the last one is at most the timeout old */
    NSNT_CAN_LINK_PC_LOST = 2   /* it is older: the caller stops the vehicle */
} nsnt_can_link_pc_state_t;

/* A camera half (camera_pose or camera_pose_time) waiting for its twin. */
typedef struct {
    int16_t waiting;      /* 1: this half holds a frame */
    uint16_t counter;     /* its counter */
    uint32_t received_us; /* DSP clock when it came */
    nsnt_pose_t pose;     /* camera_pose only */
    uint32_t capture_us;  /* camera_pose_time only */
} nsnt_can_link_camera_half_t;

typedef struct {
    nsnt_pose_t pose;
    uint32_t capture_us;
} nsnt_can_link_camera_sample_t;

typedef struct {
    nsnt_can_rx_state_t rx;                        /* the codec's counter state per message */
    uint32_t heartbeat_timeout_us;                 /* > 0 */
    uint16_t refused[NSNT_CAN_LINK_REFUSAL_COUNT]; /* counts by reason, each saturating at 65535 */
    uint16_t tx_counter[NSNT_CAN_MESSAGE_COUNT];   /* the next counter of each message sent */

    nsnt_can_link_camera_half_t pose_half;
    nsnt_can_link_camera_half_t time_half;
    nsnt_can_link_camera_sample_t camera[NSNT_CAN_LINK_CAMERA_QUEUE];
    uint16_t camera_head, camera_count;

    nsnt_can_link_command_t commands[NSNT_CAN_LINK_COMMAND_QUEUE];
    uint16_t command_head, command_count;

    int16_t pc_heard;    /* 1 once a heartbeat_pc was accepted */
    uint32_t pc_last_us; /* DSP clock of the last one */
    nsnt_can_link_pc_state_t pc_state;
} nsnt_can_link_t;

/* Board values telemetry carries beside nsnt_telemetry_t. */
typedef struct {
    uint16_t target_faults;    /* NSNT_TARGET_FAULT_* bits (nsnt/fast_loop.h) */
    uint32_t task_exec_us;     /* the last control step's run time [us] */
    uint32_t fast_exec_max_us; /* the longest fast-loop run [us] */
    uint32_t deadline_misses;  /* control steps over budget or missed, since boot */
} nsnt_can_link_timing_t;

/* Clears the link: no counter state, no pending frame, no refusal, heartbeat
 * timeout heartbeat_timeout_us (0: NSNT_CAN_LINK_HEARTBEAT_TIMEOUT_US; at
 * most 2^31 - 1 us, the span nsnt_clock_elapsed measures). */
void nsnt_can_link_init(nsnt_can_link_t *link, uint32_t heartbeat_timeout_us);

/* Takes one received frame at DSP time now_us. standstill: 1 when the vehicle
 * stands still (parameter writes are taken only then). Returns the codec's
 * verdict on the frame (NSNT_CAN_OK when it decoded) and counts a refusal by
 * reason; a frame that decoded may still be refused by meaning (counted).
 * A message the DSP sends itself answers NSNT_CAN_ERR_UNKNOWN_ID (no PC
 * message has that identifier) and is not decoded. */
nsnt_can_result_t nsnt_can_link_receive(nsnt_can_link_t *link, const nsnt_can_frame_t *frame, uint32_t now_us,
                                        int16_t standstill);

/* Drops camera halves that waited longer than the pair window (counted) and
 * returns the PC heartbeat's state at now_us (LOST for a NULL link). Call
 * once per control period. */
nsnt_can_link_pc_state_t nsnt_can_link_tick(nsnt_can_link_t *link, uint32_t now_us);

/* Takes the oldest paired camera pose not read yet, with its capture time
 * (DSP clock, us): the contract of nsnt_hal_read_camera_pose. Returns NSNT_OK,
 * NSNT_ERR_NO_DATA when none is waiting, NSNT_ERR_NULL. */
nsnt_status_t nsnt_can_link_pop_camera_pose(nsnt_can_link_t *link, nsnt_pose_t *z, uint32_t *capture_us);

/* Takes the oldest operator command, for the control-task context. Returns
 * NSNT_OK, NSNT_ERR_NO_DATA when none is waiting, NSNT_ERR_NULL. */
nsnt_status_t nsnt_can_link_pop_command(nsnt_can_link_t *link, nsnt_can_link_command_t *cmd);

/* Builds heartbeat_dsp (state: NSNT_CAN_STATE_*, now_us: the DSP clock). */
nsnt_can_result_t nsnt_can_link_build_heartbeat(nsnt_can_link_t *link, uint16_t state, uint32_t now_us,
                                                nsnt_can_frame_t *out);

/* Builds one period's telemetry frames into out[0..capacity): status,
 * estimate, reference, error, command, wheels, timing, rejects, then
 * telemetry_joints for groups 0..ceil(N/3)-1. Values beyond a signal's range
 * are saturated, non-finite ones sent as a limit (docs/can.md). *n_out is the
 * number written. Returns NSNT_CAN_OK, or the first error (NSNT_CAN_ERR_NULL,
 * NSNT_CAN_ERR_DLC when capacity is short: nothing is written then). */
nsnt_can_result_t nsnt_can_link_build_telemetry(nsnt_can_link_t *link, const nsnt_telemetry_t *t,
                                                const nsnt_can_link_timing_t *timing, nsnt_can_frame_t *out,
                                                uint16_t capacity, uint16_t *n_out);

/* Builds telemetry_board (every 100 ms): stack high-water mark [words] and
 * the estimator's camera counts of t (saturated). */
nsnt_can_result_t nsnt_can_link_build_board(nsnt_can_link_t *link, const nsnt_telemetry_t *t,
                                            uint32_t stack_used_max_words, nsnt_can_frame_t *out);

/* Returns a short static English description of a refusal reason. */
const char *nsnt_can_link_refusal_str(nsnt_can_link_refusal_t reason);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_CAN_LINK_H */
