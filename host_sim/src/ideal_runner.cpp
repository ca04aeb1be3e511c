// The closed loop of one run in ideal mode: exact state feedback, ideal
// wheels (nsnt/sim/run/runner.hpp; run.cpp holds the mode switch).
#include "run_book.hpp"

#include "nsnt/sim/model/plant.hpp"

extern "C" {
#include "nsnt/control_task.h"
#include "nsnt/hal_host.h"
}

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace nsnt::sim {

RunResult detail::run_ideal(const Scenario &scenario, const RunOptions &options) {
    RunResult result;
    const std::size_t n = scenario.vehicle.size();
    const long K = period_count(scenario);
    const nsnt_controller_cfg_t cfg = controller_cfg(scenario);

    nsnt_hal_host_reset();
    nsnt_control_task_t task{};
    result.init_check = nsnt_control_task_init(&task, &cfg);
    if (result.init_check.status != NSNT_OK) {
        result.stop_reason = std::string("nsnt_control_task_init: ") + nsnt_status_str(result.init_check.status);
        return result;
    }
    result.core = options.core;
    result.init_check = nsnt_control_task_use_core(&task, options.core);
    if (result.init_check.status != NSNT_OK) {
        result.stop_reason = std::string("nsnt_control_task_use_core: ") + nsnt_status_str(result.init_check.status);
        return result;
    }

    Plant plant(scenario.vehicle, scenario.rate_hz);
    plant.reset(scenario.initial_beta_rad, initial_guidance_pose(scenario));
    result.plant_step_s = plant.step_s();

    RunBook book(scenario, options, result);

    // Everything the loop touches is sized here, so a period never allocates.
    std::array<float, NSNT_MAX_TRAILERS> beta_f{};
    std::vector<Twist> twists(n + 1, Twist::Zero());
    float wheel_right_radps = 0.0f;
    float wheel_left_radps = 0.0f;
    PeriodSample s;
    s.n_trailers = n;

    result.completed = true;
    for (long k = 0; k < K; ++k) {
        const double t_s = static_cast<double>(k) / scenario.rate_hz;
        if (options.pacer != nullptr) {
            options.pacer->pace(t_s);
        }

        // Measurements: the true state (ideal mode). The clock wraps in uint32 like the DSP's.
        const auto t_us = static_cast<std::uint64_t>(std::llround(t_s * 1e6));
        nsnt_hal_host_set_time_us(static_cast<std::uint32_t>(t_us & 0xFFFFFFFFu));
        const double *beta = plant.beta_rad();
        for (std::size_t i = 0; i < n; ++i) {
            beta_f[i] = static_cast<float>(beta[i]);
        }
        nsnt_hal_host_set_joint_angles(beta_f.data(), static_cast<uint16_t>(n), 1);
        const Pose q_N = plant.guidance_pose();
        const nsnt_pose_t q_N_f{static_cast<float>(q_N.theta_rad), static_cast<float>(q_N.x_m),
                                static_cast<float>(q_N.y_m)};
        nsnt_hal_host_set_guidance_pose(&q_N_f, 1);
        // Ideal wheel loops: the wheels turn at the last setpoint.
        nsnt_hal_host_set_wheel_speeds(wheel_right_radps, wheel_left_radps, 1);

        nsnt_control_task_step(&task);
        nsnt_hal_host_wheel_command(&wheel_right_radps, &wheel_left_radps);
        const nsnt_telemetry_t &tm = task.telemetry;

        // The applied tractor twist: the wheel setpoints, realised exactly.
        const Twist u0 = fill_common_sample(s, k, t_s, tm, q_N, beta, n, scenario.tractor);
        fill_articulation(s, plant, u0, twists.data(), scenario.model);

        book.record(k, t_s, s);

        plant.step_period(u0);
        if (book.stopped_diverged(plant, t_s)) {
            break;
        }
    }
    book.finish();
    return result;
}

} // namespace nsnt::sim
