// can_link_fuzz.cpp - libFuzzer target: the DSP side of the CAN link
// (hal/can/link) on an arbitrary sequence of received frames, clock steps,
// ticks and queue reads, then one period's telemetry from arbitrary values.
//
// Properties: every verdict is a known error code; refusal counts never go
// down; a camera pose taken from the link is finite; a command taken from it
// is a known kind, and a parameter write names a parameter of the table with
// a value within its bounds; the heartbeat state is a known one; every frame
// of the telemetry, heartbeat and board builders decodes with the codec,
// whatever the telemetry record holds (NaN and infinities included).
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fuzz_frames.hpp"
#include "fuzz_records.hpp"

extern "C" {
#include "nsnt/can/link.h"
}

namespace {

constexpr const char *kTarget = "can_link_fuzz";
using nsnt::fuzz::require;

// Returns the sum of the link's refusal counts.
uint32_t refusals(const nsnt_can_link_t &link)
{
    uint32_t sum = 0;
    for (uint16_t count : link.refused) {
        sum += count;
    }
    return sum;
}

// Takes every waiting camera pose and command, checking each.
void pop_all(nsnt_can_link_t &link)
{
    nsnt_pose_t z{};
    uint32_t capture_us = 0;
    while (nsnt_can_link_pop_camera_pose(&link, &z, &capture_us) == NSNT_OK) {
        require(std::isfinite(z.theta_rad) && std::isfinite(z.x_m) && std::isfinite(z.y_m), kTarget,
                "a camera pose taken from the link is finite");
    }
    nsnt_can_link_command_t cmd{};
    while (nsnt_can_link_pop_command(&link, &cmd) == NSNT_OK) {
        require(cmd.kind >= NSNT_CAN_LINK_CMD_ARM && cmd.kind <= NSNT_CAN_LINK_CMD_PARAMETER, kTarget,
                "a command is a known kind");
        if (cmd.kind == NSNT_CAN_LINK_CMD_PARAMETER) {
            const nsnt_can_link_parameter_t *p = nsnt_can_link_parameter(cmd.parameter_id);
            require(p != nullptr, kTarget, "a parameter write names a parameter of the table");
            const double value = static_cast<double>(cmd.value);
            const double slack = 1e-6 * (1.0 + std::fabs(value)); // float rounding of the micro-unit raw value
            require(std::isfinite(value) && value >= 1e-6 * p->min_micro - slack &&
                        value <= 1e-6 * p->max_micro + slack,
                    kTarget, "a parameter write's value lies within the parameter's bounds");
        }
    }
}

// Returns a telemetry record filled from the input (any float bit pattern).
nsnt_telemetry_t read_telemetry(nsnt::fuzz::Input &in)
{
    nsnt_telemetry_t t{};
    t.step = in.u32();
    t.t_s = in.any_float();
    t.ref.pose = {in.any_float(), in.any_float(), in.any_float()};
    t.ref.u = {in.any_float(), in.any_float()};
    t.q_N = {in.any_float(), in.any_float(), in.any_float()};
    t.n_trailers = static_cast<uint16_t>(in.u8() % (NSNT_MAX_TRAILERS + 1u));
    for (uint16_t i = 0; i < t.n_trailers; ++i) {
        t.beta_rad[i] = in.any_float();
    }
    t.e_N = {in.any_float(), in.any_float(), in.any_float()};
    t.phi = {in.any_float(), in.any_float()};
    t.u0_raw = {in.any_float(), in.any_float()};
    t.u0_cmd = {in.any_float(), in.any_float()};
    t.scale = in.any_float();
    t.wheel_right_radps = in.any_float();
    t.wheel_left_radps = in.any_float();
    t.jackknife_joints = static_cast<uint16_t>(in.u16());
    t.faults = static_cast<uint16_t>(in.u16());
    t.estimated = static_cast<int16_t>(in.u8() & 1u);
    t.camera_fused = static_cast<uint16_t>(in.u16());
    t.camera_accepted = in.u32();
    t.camera_rejected = in.u32();
    t.stop_factor = in.any_float();
    t.status = static_cast<nsnt_status_t>(in.u8() % NSNT_STATUS_COUNT);
    return t;
}

// Checks that a frame the DSP built decodes (they are periodic: no counter state).
void require_decodes(const nsnt_can_frame_t &f, const char *what)
{
    nsnt_can_values_t v{};
    require(nsnt_can_decode(&f, nullptr, &v).error == NSNT_CAN_OK, kTarget, what);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    nsnt::fuzz::Input in(data, size);
    static nsnt_can_link_t link; // large: kept off the stack, cleared by init for every input
    nsnt_can_link_init(&link, in.u32() & 0x7FFFFFFFu);
    uint32_t now_us = in.u32();
    const uint32_t records = in.u8();
    for (uint32_t k = 0; k < records && in.more(); ++k) {
        const uint32_t op = in.u8() % nsnt::fuzz::kLinkOpCount;
        now_us += in.u16();
        const uint32_t before = refusals(link);
        if (op == nsnt::fuzz::kLinkReceive || op == nsnt::fuzz::kLinkReceiveMoving) {
            const nsnt_can_frame_t f = nsnt::fuzz::read_frame(in);
            const int16_t standstill = op == nsnt::fuzz::kLinkReceive ? 1 : 0;
            const nsnt_can_result_t r = nsnt_can_link_receive(&link, &f, now_us, standstill);
            require(r.error < NSNT_CAN_ERROR_COUNT, kTarget, "the verdict is a known error code");
        } else if (op == nsnt::fuzz::kLinkTick) {
            const nsnt_can_link_pc_state_t pc = nsnt_can_link_tick(&link, now_us);
            require(pc == NSNT_CAN_LINK_PC_NONE || pc == NSNT_CAN_LINK_PC_ALIVE || pc == NSNT_CAN_LINK_PC_LOST, kTarget,
                    "the heartbeat state is a known one");
        } else {
            pop_all(link);
        }
        require(refusals(link) >= before, kTarget, "refusal counts never go down");
    }
    pop_all(link);

    const nsnt_telemetry_t t = read_telemetry(in);
    const nsnt_can_link_timing_t timing{static_cast<uint16_t>(in.u16()), in.u32(), in.u32(), in.u32()};
    nsnt_can_frame_t out[NSNT_CAN_LINK_TELEMETRY_MAX_FRAMES];
    uint16_t n_out = 0;
    require(nsnt_can_link_build_telemetry(&link, &t, &timing, out, NSNT_CAN_LINK_TELEMETRY_MAX_FRAMES, &n_out).error ==
                NSNT_CAN_OK,
            kTarget, "telemetry builds from any record");
    require(n_out >= 8u && n_out <= NSNT_CAN_LINK_TELEMETRY_MAX_FRAMES, kTarget, "telemetry is 8 frames and joints");
    for (uint16_t i = 0; i < n_out; ++i) {
        require_decodes(out[i], "every telemetry frame decodes");
    }
    nsnt_can_frame_t beat{};
    const uint16_t state = static_cast<uint16_t>(in.u8() % (NSNT_CAN_STATE_LATCHED + 1u));
    require(nsnt_can_link_build_heartbeat(&link, state, now_us, &beat).error == NSNT_CAN_OK, kTarget,
            "heartbeat_dsp builds for every state");
    require_decodes(beat, "heartbeat_dsp decodes");
    nsnt_can_frame_t board{};
    require(nsnt_can_link_build_board(&link, &t, in.u32(), &board).error == NSNT_CAN_OK, kTarget,
            "telemetry_board builds from any record");
    require_decodes(board, "telemetry_board decodes");
    return 0;
}
