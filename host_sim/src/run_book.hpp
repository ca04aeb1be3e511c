// run_book.hpp - what the two closed loops behind nsnt::sim::run() share. Internal to nsnt_sim.
#pragma once

#include "nsnt/sim/model/plant.hpp"
#include "nsnt/sim/run/runner.hpp"

extern "C" {
#include "nsnt/telemetry.h"
}

#include <chrono>

namespace nsnt::sim::detail {

// Fills the part of sample both modes share, for period k at t_s: the
// reference, command, status and counters from the telemetry tm, the true q_N
// and beta (n joints), the applied twist from the wheel setpoints, and the
// errors. Returns the tractor twist the setpoints ask for.
Twist fill_common_sample(PeriodSample &sample, long k, double t_s, const nsnt_telemetry_t &tm, const Pose &q_N,
                         const double *beta, std::size_t n, const Tractor &tractor);

// Fills the jackknife count and the amplification of sample from the true
// plant moved by the tractor twist u0; twists: room for N + 1 segment twists.
void fill_articulation(PeriodSample &sample, const Plant &plant, const Twist &u0, Twist *twists, const Chain &model);

// The largest |entry| of a plant state (beta [rad], theta_N [rad], x_N, y_N
// [m]) that a run goes on from: 10^12 is far beyond any run the scenario
// ranges admit (50 m/s for 10^9 s is 5*10^10 m) and far below float's 3.4e38,
// so that the next period hands the firmware only floats that exist.
inline constexpr double kDivergedStateMax = 1e12;

// What both loops do with each period once it is computed: metrics, the
// observer, the optional sample list, progress, and the totals at the end.
class RunBook {
public:
    // Returns a book for scenario; reserves the samples when they are kept.
    RunBook(const Scenario &scenario, const RunOptions &options, RunResult &result);

    // Records one finished period k at t_s.
    void record(long k, double t_s, const PeriodSample &sample);

    // Returns true, and marks the run stopped with the verdict "the plant
    // diverged", when plant's state after the period at t_s is no longer
    // finite or some entry of it has left [-kDivergedStateMax, kDivergedStateMax].
    bool stopped_diverged(const Plant &plant, double t_s);

    // Fills the wall time, real-time factor and metrics of the result (and
    // the verdict of a run that did not complete).
    void finish();

private:
    using Clock = std::chrono::steady_clock;
    const Scenario &scenario_;
    const RunOptions &options_;
    RunResult &result_;
    MetricsAccumulator metrics_;
    Clock::time_point start_;
    double next_progress_s_;
};

// Returns the run in ideal mode: exact state feedback, ideal wheels (ideal_runner.cpp).
RunResult run_ideal(const Scenario &scenario, const RunOptions &options);

// Returns the run in realistic mode: drives, sensors, estimator (realistic_runner.cpp).
RunResult run_realistic(const Scenario &scenario, const RunOptions &options);

} // namespace nsnt::sim::detail
