// The closed loop of one run in ideal mode: exact state feedback, ideal
// wheels (nsnt/sim/run/runner.hpp; run.cpp holds the mode switch).
#include "run_book.hpp"

#include "nsnt/sim/model/plant.hpp"

extern "C" {
#include "nsnt/control_task.h"
}

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace nsnt::sim {

RunResult detail::run_ideal(const Scenario &scenario, const RunOptions &options) {
    RunResult result;
    const std::size_t n = scenario.vehicle.size();
    const long K = period_count(scenario);
    const nsnt_controller_cfg_t cfg = controller_cfg(scenario);

    result.core = options.core;
    std::unique_ptr<TaskEndpoint> task;
    TaskSetup setup;
    try {
        task = options.pil != nullptr ? make_pil_task(*options.pil, result.pil) : make_in_process_task();
        setup = task->init(cfg, options.core);
    } catch (const PilError &e) {
        result.stop_reason = e.what();
        return result;
    }
    result.init_check = setup.check;
    if (setup.check.status != NSNT_OK) {
        result.stop_reason = setup.stage + ": " + nsnt_status_str(setup.check.status);
        return result;
    }

    Plant plant(scenario.vehicle, scenario.rate_hz);
    plant.reset(scenario.initial_beta_rad, initial_guidance_pose(scenario));
    result.plant_step_s = plant.step_s();

    RunBook book(scenario, options, result);

    // Everything the loop touches is sized here, so a period never allocates.
    std::array<float, NSNT_MAX_TRAILERS> beta_f{};
    std::vector<Twist> twists(n + 1, Twist::Zero());
    TaskInputs inputs;
    inputs.beta_rad = beta_f.data();
    inputs.n_beta = static_cast<std::uint16_t>(n);
    TaskOutputs outputs; // the wheel command starts at zero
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
        inputs.time_us = static_cast<std::uint32_t>(t_us & 0xFFFFFFFFu);
        const double *beta = plant.beta_rad();
        for (std::size_t i = 0; i < n; ++i) {
            beta_f[i] = static_cast<float>(beta[i]);
        }
        const Pose q_N = plant.guidance_pose();
        inputs.q_N =
            nsnt_pose_t{static_cast<float>(q_N.theta_rad), static_cast<float>(q_N.x_m), static_cast<float>(q_N.y_m)};
        // Ideal wheel loops: the wheels turn at the last setpoint.
        inputs.wheel_right_radps = outputs.command_right_radps;
        inputs.wheel_left_radps = outputs.command_left_radps;

        try {
            task->step(inputs, outputs);
        } catch (const PilError &e) {
            result.completed = false;
            result.stop_reason = e.what();
            break;
        }
        const nsnt_telemetry_t &tm = outputs.telemetry;

        // The applied tractor twist: the wheel setpoints, realised exactly.
        const Twist u0 = fill_common_sample(s, k, t_s, tm, q_N, beta, n, scenario.tractor);
        fill_articulation(s, plant, u0, twists.data(), scenario.model);

        book.record(k, t_s, s);

        plant.step_period(u0);
        if (book.stopped_diverged(plant, t_s)) {
            break;
        }
    }
    task.reset(); // a PIL task ends QEMU here and reads its instruction counts into result.pil
    book.finish();
    return result;
}

} // namespace nsnt::sim
