// control_task_fuzz.cpp - libFuzzer target: the 100 Hz control task (EA's
// configuration, scenarios/EA.yaml) behind the host HAL, every sensor fed
// from the fuzzer: joint angles, wheel speeds, the HAL's guidance pose,
// camera poses and their capture times, the clock, and the operator's re-arm
// and start between steps. Either pose source (the HAL's or the estimator's)
// is chosen by the input's first byte.
//
// Property, after every step: both wheel commands the task wrote are finite
// and within the configured wheel-speed limit omega_m (the scaling block
// divides by s = max(1, |w|/omega_m), so a float rounding of a few ulps is all
// that may pass it: kLimitSlack).
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "fuzz_records.hpp"

extern "C" {
#include "nsnt/control_task.h"
#include "nsnt/hal_host.h"
#include "nsnt_ea_scenario.h"
}

namespace {

constexpr const char *kTarget = "control_task_fuzz";
constexpr float kLimitSlack = 1e-5f;    // relative: float rounding of u0 / s and the wheel map
constexpr float kStopRamp_s = 0.5f;     // controlled stop of the estimator mode
constexpr uint32_t kPeriod_us = 10000u; // EA: 100 Hz

using nsnt::fuzz::require;

using namespace nsnt::fuzz; // the record format: fuzz_records.hpp

// Returns a reading: any float, or a small value around centre (16 bits over +-span).
float reading(nsnt::fuzz::Input &in, bool any, float centre, float span)
{
    if (any) {
        return in.any_float();
    }
    const auto q = static_cast<int16_t>(static_cast<uint16_t>(in.u16()));
    return centre + span * (static_cast<float>(q) / 32768.0f);
}

// Returns the reference's pose at t = 0 of cfg.
nsnt_pose_t reference_start(const nsnt_controller_cfg_t &cfg)
{
    nsnt_ref_gen_t gen{};
    nsnt_ref_sample_t r{};
    require(nsnt_ref_init(&gen, &cfg.reference) == NSNT_OK && nsnt_ref_sample(&gen, 0.0f, &r) == NSNT_OK, kTarget,
            "EA's reference samples at t = 0");
    return r.pose;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    nsnt::fuzz::Input in(data, size);
    nsnt_hal_host_reset();
    static nsnt_control_task_t task; // large: off the stack; init resets it for every input
    const nsnt_controller_cfg_t &cfg = nsnt_ea_controller;
    require(nsnt_control_task_init(&task, &cfg).status == NSNT_OK, kTarget, "EA's controller initialises");
    const bool estimator = (in.u8() & 1u) != 0u;
    if (estimator) {
        require(nsnt_control_task_use_estimator(&task, &nsnt_ea_estimator, kStopRamp_s).status == NSNT_OK, kTarget,
                "EA's estimator is taken");
    }
    const uint16_t n = cfg.model.n_trailers;
    require(cfg.tractor.max_wheel_speed_radps > 0.0f, kTarget, "EA's wheel-speed limit is on");
    const float limit_radps = cfg.tractor.max_wheel_speed_radps * (1.0f + kLimitSlack);
    // "Near the path" readings centre on the reference's pose at t = 0.
    const nsnt_pose_t start = reference_start(cfg);
    uint32_t now_us = 0;
    while (in.more()) {
        const uint32_t flags = in.u8();
        const bool any = (flags & kTaskAnyFloat) != 0u;
        now_us += (flags & kTaskClockJump) != 0u ? in.u32() : kPeriod_us;
        nsnt_hal_host_set_time_us(now_us);

        float beta_rad[NSNT_MAX_TRAILERS] = {};
        for (uint16_t i = 0; i < n; ++i) {
            beta_rad[i] = reading(in, any, 0.0f, 1.6f);
        }
        nsnt_hal_host_set_joint_angles(beta_rad, n, (flags & kTaskJointsValid) != 0u ? 1 : 0);
        const float right = reading(in, any, 0.0f, 12.0f);
        const float left = reading(in, any, 0.0f, 12.0f);
        nsnt_hal_host_set_wheel_speeds(right, left, (flags & kTaskWheelsValid) != 0u ? 1 : 0);
        const nsnt_pose_t q{reading(in, any, start.theta_rad, 0.5f), reading(in, any, start.x_m, 0.2f),
                            reading(in, any, start.y_m, 0.2f)};
        nsnt_hal_host_set_guidance_pose(&q, (flags & kTaskPoseValid) != 0u ? 1 : 0);
        if ((flags & kTaskCamera) != 0u) {
            const nsnt_pose_t z{reading(in, any, start.theta_rad, 0.5f), reading(in, any, start.x_m, 0.2f),
                                reading(in, any, start.y_m, 0.2f)};
            const uint32_t age_us = in.u16() * 4u; // up to 0.26 s in the past, or (wrapped) in the future
            (void)nsnt_hal_host_push_camera_pose(&z, now_us - age_us);
        }
        if ((flags & kTaskRearm) != 0u) {
            (void)nsnt_control_task_rearm(&task);
            nsnt_hal_host_rearm();
        }
        if ((flags & kTaskStart) != 0u) {
            const auto offset_us = static_cast<int32_t>(in.u32());
            (void)nsnt_control_task_start(&task, now_us + static_cast<uint32_t>(offset_us));
        }

        (void)nsnt_control_task_step(&task);
        float right_cmd = 0.0f;
        float left_cmd = 0.0f;
        nsnt_hal_host_wheel_command(&right_cmd, &left_cmd);
        require(std::isfinite(right_cmd) && std::isfinite(left_cmd), kTarget, "every wheel command is finite");
        require(std::fabs(right_cmd) <= limit_radps && std::fabs(left_cmd) <= limit_radps, kTarget,
                "every wheel command is within the wheel-speed limit omega_m");
    }
    return 0;
}
