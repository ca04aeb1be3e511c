// nsnt::sim::run(): the mode switch, and what both closed loops share (the
// period filler functions and the RunBook of run_book.hpp). The loops are
// ideal_runner.cpp and realistic_runner.cpp.
#include "nsnt/sim/run/runner.hpp"

#include "run_book.hpp"

#include "number_format.hpp"

#include "nsnt/sim/model/diff_drive.hpp"
#include "nsnt/sim/model/plant.hpp"

extern "C" {
#include "nsnt/control_task.h"
#include "nsnt/hal_host.h"
#include "nsnt/reference.h"
}

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>

namespace nsnt::sim {

namespace {

using Clock = std::chrono::steady_clock;

// Returns seconds elapsed since start.
double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

} // namespace

namespace detail {

Twist fill_common_sample(PeriodSample &s, long k, double t_s, const nsnt_telemetry_t &tm, const Pose &q_N,
                         const double *beta, std::size_t n, const Tractor &tractor) {
    const double wr = static_cast<double>(tm.wheel_right_radps);
    const double wl = static_cast<double>(tm.wheel_left_radps);
    const Twist u0 = twist_from_wheels(tractor.wheel_radius_m, tractor.track_width_m, wr, wl);
    s.k = k;
    s.t_s = t_s;
    s.ref = Pose{tm.ref.pose.theta_rad, tm.ref.pose.x_m, tm.ref.pose.y_m};
    s.omega_Nr_radps = tm.ref.u.omega_radps;
    s.v_Nr_mps = tm.ref.u.v_mps;
    s.q_N = q_N;
    for (std::size_t i = 0; i < n; ++i) {
        s.beta_rad[i] = beta[i];
    }
    s.omega_0_radps = u0(0);
    s.v_0_mps = u0(1);
    s.omega_0_raw_radps = tm.u0_raw.omega_radps;
    s.v_0_raw_mps = tm.u0_raw.v_mps;
    s.scale = tm.scale;
    s.wheel_right_radps = wr;
    s.wheel_left_radps = wl;
    s.e_theta_rad = s.ref.theta_rad - q_N.theta_rad;
    s.e_x_m = s.ref.x_m - q_N.x_m;
    s.e_y_m = s.ref.y_m - q_N.y_m;
    s.e_pos_m = std::hypot(s.e_x_m, s.e_y_m);
    s.faults = tm.faults;
    s.status = static_cast<int>(tm.status);
    s.stop_factor = tm.stop_factor;
    s.camera_accepted = tm.camera_accepted;
    s.camera_rejected = tm.camera_rejected;
    return u0;
}

void fill_articulation(PeriodSample &s, const Plant &plant, const Twist &u0, Twist *twists, const Chain &model) {
    plant.segment_twists(u0, twists);
    s.jackknife = jackknife_count(s.n_trailers, twists);
    s.amplification = amplification(model, plant.beta_rad());
}

RunBook::RunBook(const Scenario &scenario, const RunOptions &options, RunResult &result)
    : scenario_(scenario), options_(options), result_(result),
      metrics_(scenario.vehicle.size(), verdict_window(scenario)), start_(Clock::now()),
      next_progress_s_(options.progress_interval_s) {
    if (options.keep_samples) {
        const long K = period_count(scenario);
        result.samples.reserve(static_cast<std::size_t>(K > 0 ? K : 0));
    }
}

void RunBook::record(long k, double t_s, const PeriodSample &sample) {
    metrics_.add(sample);
    if (options_.observer != nullptr) {
        options_.observer->on_period(sample);
    }
    if (options_.keep_samples) {
        result_.samples.push_back(sample);
    }
    ++result_.periods;
    if (options_.progress && (k & 63) == 0) {
        const double wall_s = seconds_since(start_);
        if (wall_s >= next_progress_s_) {
            next_progress_s_ = wall_s + options_.progress_interval_s;
            options_.progress(Progress{t_s, scenario_.duration_s, sample.e_pos_m, wall_s > 0.0 ? t_s / wall_s : 0.0});
        }
    }
}

bool RunBook::stopped_diverged(const Plant &plant, double t_s) {
    const Eigen::VectorXd &q = plant.state();
    const std::size_t n = scenario_.vehicle.size();
    for (Eigen::Index i = 0; i < q.size(); ++i) {
        const double x = q(i);
        if (std::isfinite(x) && std::fabs(x) <= kDivergedStateMax) {
            continue;
        }
        // The state is beta_1..beta_N, theta_N, x_N, y_N (Plant::state()).
        const std::size_t at = static_cast<std::size_t>(i);
        const std::string name = at < n        ? "beta_" + std::to_string(at + 1)
                                 : at == n     ? std::string("theta_N")
                                 : at == n + 1 ? std::string("x_N")
                                               : std::string("y_N");
        const char *unit = at <= n ? " rad" : " m";
        result_.completed = false;
        result_.stop_reason = "the plant diverged at t = " + detail::g9_text(t_s) + " s: " + name + " = " +
                              detail::g9_text(x) + unit + " (a run stops beyond +-" +
                              detail::g9_text(kDivergedStateMax) + ")";
        return true;
    }
    return false;
}

void RunBook::finish() {
    result_.wall_time_s = seconds_since(start_);
    const double simulated_s = static_cast<double>(result_.periods) / scenario_.rate_hz;
    result_.real_time_factor = result_.wall_time_s > 0.0 ? simulated_s / result_.wall_time_s : 0.0;
    result_.metrics = metrics_.finish();
    if (!result_.completed) {
        result_.metrics.verdict = Verdict::poor;
        result_.metrics.verdict_reason = result_.stop_reason;
    }
}

} // namespace detail

Pose initial_guidance_pose(const Scenario &scenario) {
    // A fresh generator, exactly as the task will start: the firmware's q_Nr(0).
    const nsnt_ref_cfg_t cfg = to_nsnt_ref(scenario.reference);
    nsnt_ref_gen_t gen{};
    nsnt_ref_init(&gen, &cfg);
    nsnt_ref_sample_t r0{};
    nsnt_ref_sample(&gen, 0.0f, &r0);
    return Pose{static_cast<double>(r0.pose.theta_rad) + scenario.pose_offset.theta_rad,
                static_cast<double>(r0.pose.x_m) + scenario.pose_offset.x_m,
                static_cast<double>(r0.pose.y_m) + scenario.pose_offset.y_m};
}

const char *mode_name(Mode mode) {
    return mode == Mode::realistic ? "realistic" : "ideal";
}

const char *core_name(nsnt_core_t core) {
    return core == NSNT_CORE_FIXED ? "fixed" : "float";
}

RunResult run(const Scenario &scenario, const RunOptions &options) {
    if (options.pil != nullptr && options.mode == Mode::realistic) {
        RunResult refused;
        refused.mode = options.mode;
        refused.stop_reason = "the processor in the loop runs ideal mode only (docs/pil.md)";
        return refused;
    }
    return options.mode == Mode::realistic ? detail::run_realistic(scenario, options)
                                           : detail::run_ideal(scenario, options);
}

} // namespace nsnt::sim
