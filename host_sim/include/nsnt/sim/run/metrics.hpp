// nsnt/sim/run/metrics.hpp - the statistics summary.json reports, accumulated per
// period without allocating, and the verdict drawn from them.
#pragma once

#include "nsnt/sim/run/sample.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace nsnt::sim {

enum class Verdict {
    converged,
    bounded,
    poor
};

// Returns "converged", "bounded" or "poor".
const char *verdict_name(Verdict verdict);

// The position-error thresholds of the verdict (the scenario's
// metrics.verdict; docs/scenarios.md, "The verdict"), with their defaults.
struct VerdictThresholds {
    // The late half's max plus its growth must stay below it for "converged" [m].
    double converged_position_m = 1.0e-3;
    // The steady window's max must stay below it for "bounded" [m].
    double bounded_position_m = 10.0e-3;
};

// The steady window from steady_from_s to end_s and the thresholds the verdict uses.
struct VerdictWindow {
    double steady_from_s = 0.0; // start of the steady window [s]
    double end_s = 0.0;         // end of the run [s]; the window's halves meet at (steady_from_s + end_s) / 2
    VerdictThresholds thresholds;
};

// The tests the verdict is drawn from, each evaluated on every run; the
// verdict_reason names the first that failed.
struct VerdictTests {
    bool no_fault = true;                     // no fault bit in any period of the run
    bool no_jackknife_steady = true;          // no articulation jackknifes in the steady window
    bool bounded = false;                     // steady max < bounded_position_m
    bool converged = false;                   // late max + growth < converged_position_m
    double split_s = 0.0;                     // where the window's early half ends and its late half begins [s]
    double position_max_early_m = 0.0;        // max |e_pos| over [steady_from, split)
    double position_max_late_m = 0.0;         // max |e_pos| over [split, end]
    double position_growth_m = 0.0;           // max(0, late max - early max)
    long early_periods = 0;                   // periods in the early half
    double first_fault_t_s = -1.0;            // first period with a fault bit; -1: none
    double first_jackknife_steady_t_s = -1.0; // first jackknifing period in the window; -1: none
};

struct Metrics {
    long periods = 0;            // periods simulated
    double steady_from_s = 0.0;  // start of the steady window [s]
    long steady_periods = 0;     // periods in it
    double position_rms_m = 0.0; // over the whole run
    double position_max_m = 0.0;
    double position_final_m = 0.0; // at the last period
    double heading_rms_rad = 0.0;  // of |e_theta|
    double heading_max_rad = 0.0;
    double heading_final_rad = 0.0;     // e_theta at the last period, signed, not wrapped
    double position_rms_steady_m = 0.0; // over t_k >= steady_from
    double position_max_steady_m = 0.0;
    double heading_max_steady_rad = 0.0;
    std::vector<double> max_abs_beta_rad; // per joint, true plant
    long jackknife_events = 0;            // rising edges of "some articulation jackknifes"
    long jackknife_periods = 0;           // periods with at least one
    long jackknife_steady_periods = 0;    // of those, in the steady window
    double scaling_active_fraction = 0.0; // share of periods with s > 1
    double max_scale = 1.0;
    double amplification_max = 0.0;
    double amplification_final = 0.0;
    double max_abs_omega_0_radps = 0.0; // applied command
    double max_abs_v_0_mps = 0.0;
    long fault_periods = 0;
    std::uint16_t fault_bits = 0; // OR over the run
    VerdictThresholds thresholds;
    VerdictTests tests;
    Verdict verdict = Verdict::poor;
    std::string verdict_reason;
};

class MetricsAccumulator {
public:
    // Returns an accumulator for n_trailers joints over the steady window and thresholds of window.
    MetricsAccumulator(std::size_t n_trailers, const VerdictWindow &window);

    // Adds one period.
    void add(const PeriodSample &sample);

    // Returns the statistics so far, verdict included.
    Metrics finish() const;

private:
    Metrics m_;
    double sum_pos2_ = 0.0, sum_head2_ = 0.0, sum_pos2_steady_ = 0.0;
    long scaled_periods_ = 0;
    bool jackknife_before_ = false;
};

} // namespace nsnt::sim
