/* hal_host_can.c - the DSP's end of the CAN link in the SIL (nsnt/hal_host_can.h):
 * frames in through the link layer, camera poses out to the core, telemetry
 * and heartbeats out as frames. */
#include "nsnt/hal_host_can.h"

#include <math.h>
#include <stddef.h>

#include "nsnt/can/messages.h"
#include "nsnt/can/operator.h"
#include "nsnt/hal_host.h"

typedef struct {
    nsnt_hal_host_can_cfg_t cfg;
    nsnt_can_link_t link;
    nsnt_can_operator_t op;
    nsnt_can_frame_t tx[NSNT_HAL_HOST_CAN_TX_QUEUE];
    uint16_t tx_head, tx_count;
    uint32_t slow_periods; /* control periods per heartbeat_dsp (the DBC's period) */
    uint32_t periods;      /* control periods since enable */
    const nsnt_telemetry_t *telemetry;
    nsnt_hal_host_can_stats_t stats;
} hal_host_can_t;

static hal_host_can_t g_can;

/* Queues f for the bus, or counts it dropped. */
static void send(const nsnt_can_frame_t *f)
{
    if (g_can.tx_count == NSNT_HAL_HOST_CAN_TX_QUEUE) {
        ++g_can.stats.tx_dropped;
        return;
    }
    g_can.tx[(g_can.tx_head + g_can.tx_count) % NSNT_HAL_HOST_CAN_TX_QUEUE] = *f;
    ++g_can.tx_count;
    ++g_can.stats.frames_sent;
}

/* Returns 1 while the measured wheels stand still (parameter writes are taken only then). */
static int16_t standstill(void)
{
    float right_radps = 0.0f, left_radps = 0.0f;
    const float t = g_can.cfg.moving_threshold_radps;
    if (nsnt_hal_read_wheel_speeds(&right_radps, &left_radps) != NSNT_OK) {
        return 0; /* unknown counts as moving */
    }
    return (int16_t)(fabsf(right_radps) <= t && fabsf(left_radps) <= t);
}

/* The camera source of the host backend: the link's paired poses. */
static nsnt_status_t pop_camera(nsnt_pose_t *z, uint32_t *capture_us)
{
    return nsnt_can_link_pop_camera_pose(&g_can.link, z, capture_us);
}

/* Returns the NSNT_TARGET_FAULT_* bits telemetry reports: latched, and held for the next tick. */
static uint16_t target_faults(void)
{
    const nsnt_fast_loop_t *fl = nsnt_hal_host_fast_loop();
    return (uint16_t)(fl->latched_target | nsnt_hal_host_held_target_faults());
}

/* The telemetry sink of the host backend: one period's frames. */
static void publish(const nsnt_telemetry_t *t)
{
    nsnt_can_frame_t frames[NSNT_CAN_LINK_TELEMETRY_MAX_FRAMES];
    uint16_t n = 0u, k;
    /* The SIL measures no run time and misses no deadline. */
    const nsnt_can_link_timing_t timing = {
        .target_faults = target_faults(), .task_exec_us = 0u, .fast_exec_max_us = 0u, .deadline_misses = 0u};
    g_can.telemetry = t;
    if (nsnt_can_link_build_telemetry(&g_can.link, t, &timing, frames, NSNT_CAN_LINK_TELEMETRY_MAX_FRAMES, &n).error !=
        NSNT_CAN_OK) {
        ++g_can.stats.telemetry_failed;
        return;
    }
    for (k = 0u; k < n; ++k) {
        send(&frames[k]);
    }
}

void nsnt_hal_host_can_enable(const nsnt_hal_host_can_cfg_t *cfg)
{
    static const hal_host_can_t off;
    const uint32_t period_ms = nsnt_can_messages[NSNT_CAN_MSG_HEARTBEAT_DSP].period_ms;
    g_can = off;
    g_can.cfg = *cfg;
    nsnt_can_link_init(&g_can.link, cfg->heartbeat_timeout_us);
    /* As on the robot: the drives wait for arm and start. */
    nsnt_can_operator_init(&g_can.op, 1);
    nsnt_hal_host_hold_target_faults(NSNT_TARGET_FAULT_NOT_ARMED);
    g_can.slow_periods = 1u;
    if (cfg->control_period_s > 0.0f) {
        const float periods = ((float)period_ms * 1e-3f) / cfg->control_period_s;
        g_can.slow_periods = periods >= 1.0f ? (uint32_t)(periods + 0.5f) : 1u;
    }
    nsnt_hal_host_set_camera_source(pop_camera);
    nsnt_hal_host_set_telemetry_sink(publish);
}

nsnt_can_result_t nsnt_hal_host_can_receive(const nsnt_can_frame_t *frame, uint32_t arrival_us)
{
    const nsnt_can_result_t r = nsnt_can_link_receive(&g_can.link, frame, arrival_us, standstill());
    ++g_can.stats.frames_received;
    if (r.error == NSNT_CAN_OK) {
        ++g_can.stats.frames_accepted;
    }
    return r;
}

/* Returns what the operator module needs to see. */
static nsnt_can_operator_in_t operator_inputs(void)
{
    const uint16_t others = (uint16_t)~NSNT_TARGET_FAULT_NOT_ARMED;
    const nsnt_fast_loop_t *fl = nsnt_hal_host_fast_loop();
    uint16_t core = 0u, target = 0u;
    nsnt_can_operator_in_t in;
    nsnt_hal_host_pending_faults(&core, &target);
    in.now_us = nsnt_hal_time_us();
    in.standstill = standstill();
    in.latched = (int16_t)(fl->latched_core != 0u || (fl->latched_target & others) != 0u);
    /* Only faults that will latch a stop stand in the way (not a lost reading). */
    in.pending = (int16_t)((target & others) != 0u || nsnt_fault_latching(NSNT_FAULT_SOURCE_CORE, core) != 0u);
    in.stopping = fl->stopping;
    return in;
}

/* Does what the operator module decided, in its order: raise, release, re-arm. */
static void apply_operator(const nsnt_can_operator_out_t *out)
{
    nsnt_hal_host_hold_target_faults(out->raise_faults);
    if (out->release_hold) {
        nsnt_hal_host_release_hold();
    }
    if (out->rearm) {
        nsnt_hal_host_rearm();
    }
}

void nsnt_hal_host_can_after_step(nsnt_control_task_t *task)
{
    nsnt_can_frame_t f;
    nsnt_can_operator_in_t in = operator_inputs();
    nsnt_can_operator_out_t out = nsnt_can_operator_tick(&g_can.op, &g_can.link, task, &in);
    apply_operator(&out);
    for (;;) {
        in = operator_inputs();
        if (!nsnt_can_operator_command(&g_can.op, &g_can.link, task, &in, &out)) {
            break;
        }
        apply_operator(&out);
    }
    if (g_can.periods % g_can.slow_periods == 0u) {
        in = operator_inputs();
        if (nsnt_can_link_build_heartbeat(&g_can.link, nsnt_can_operator_state(&g_can.op, &in), in.now_us, &f).error ==
            NSNT_CAN_OK) {
            send(&f);
        }
        if (g_can.telemetry != NULL &&
            nsnt_can_link_build_board(&g_can.link, g_can.telemetry, 0u, &f).error == NSNT_CAN_OK) {
            send(&f);
        }
    }
    ++g_can.periods;
}

int16_t nsnt_hal_host_can_take_tx(nsnt_can_frame_t *out)
{
    if (g_can.tx_count == 0u) {
        return 0;
    }
    *out = g_can.tx[g_can.tx_head];
    g_can.tx_head = (uint16_t)((g_can.tx_head + 1u) % NSNT_HAL_HOST_CAN_TX_QUEUE);
    --g_can.tx_count;
    return 1;
}

const nsnt_can_link_t *nsnt_hal_host_can_link(void)
{
    return &g_can.link;
}

const nsnt_can_operator_t *nsnt_hal_host_can_operator(void)
{
    return &g_can.op;
}

nsnt_hal_host_can_stats_t nsnt_hal_host_can_stats(void)
{
    return g_can.stats;
}
