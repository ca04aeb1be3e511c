// Run statistics and the verdict; see nsnt/sim/run/metrics.hpp.
#include "nsnt/sim/run/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace nsnt::sim {

const char *verdict_name(Verdict verdict) {
    switch (verdict) {
    case Verdict::converged:
        return "converged";
    case Verdict::bounded:
        return "bounded";
    case Verdict::poor:
        break;
    }
    return "poor";
}

MetricsAccumulator::MetricsAccumulator(std::size_t n_trailers, const VerdictWindow &window) {
    m_.steady_from_s = window.steady_from_s;
    m_.thresholds = window.thresholds;
    m_.tests.split_s = 0.5 * (window.steady_from_s + window.end_s);
    m_.max_abs_beta_rad.assign(n_trailers, 0.0);
}

void MetricsAccumulator::add(const PeriodSample &s) {
    const double head = std::fabs(s.e_theta_rad);
    ++m_.periods;
    sum_pos2_ += s.e_pos_m * s.e_pos_m;
    sum_head2_ += head * head;
    m_.position_max_m = std::max(m_.position_max_m, s.e_pos_m);
    m_.heading_max_rad = std::max(m_.heading_max_rad, head);
    m_.position_final_m = s.e_pos_m;
    m_.heading_final_rad = s.e_theta_rad;
    if (s.t_s >= m_.steady_from_s) {
        ++m_.steady_periods;
        sum_pos2_steady_ += s.e_pos_m * s.e_pos_m;
        m_.position_max_steady_m = std::max(m_.position_max_steady_m, s.e_pos_m);
        m_.heading_max_steady_rad = std::max(m_.heading_max_steady_rad, head);
        VerdictTests &v = m_.tests;
        if (s.t_s < v.split_s) {
            ++v.early_periods;
            v.position_max_early_m = std::max(v.position_max_early_m, s.e_pos_m);
        } else {
            v.position_max_late_m = std::max(v.position_max_late_m, s.e_pos_m);
        }
        if (s.jackknife > 0 && v.first_jackknife_steady_t_s < 0.0) {
            v.first_jackknife_steady_t_s = s.t_s;
        }
    }
    if (s.faults != 0 && m_.tests.first_fault_t_s < 0.0) {
        m_.tests.first_fault_t_s = s.t_s;
    }
    for (std::size_t i = 0; i < m_.max_abs_beta_rad.size() && i < s.n_trailers; ++i) {
        m_.max_abs_beta_rad[i] = std::max(m_.max_abs_beta_rad[i], std::fabs(s.beta_rad[i]));
    }
    const bool jackknife = s.jackknife > 0;
    m_.jackknife_periods += jackknife ? 1 : 0;
    m_.jackknife_steady_periods += (jackknife && s.t_s >= m_.steady_from_s) ? 1 : 0;
    m_.jackknife_events += (jackknife && !jackknife_before_) ? 1 : 0;
    jackknife_before_ = jackknife;
    // s is exactly 1 when no wheel saturates; anything above counts as scaling.
    scaled_periods_ += s.scale > 1.0 ? 1 : 0;
    m_.max_scale = std::max(m_.max_scale, s.scale);
    m_.amplification_max = std::max(m_.amplification_max, s.amplification);
    m_.amplification_final = s.amplification;
    m_.max_abs_omega_0_radps = std::max(m_.max_abs_omega_0_radps, std::fabs(s.omega_0_radps));
    m_.max_abs_v_0_mps = std::max(m_.max_abs_v_0_mps, std::fabs(s.v_0_mps));
    m_.fault_periods += s.faults != 0 ? 1 : 0;
    m_.fault_bits = static_cast<std::uint16_t>(m_.fault_bits | s.faults);
}

namespace {

// Returns x [m] in mm as text, three significant digits.
std::string mm_text(double x_m) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g mm", x_m * 1e3);
    return text;
}

// Returns t [s] as text.
std::string s_text(double t_s) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g s", t_s);
    return text;
}

// Evaluates the verdict's tests on the statistics of m and sets its verdict
// and reason: the reason names the test that decided, with its numbers.
void decide(Metrics &m) {
    VerdictTests &v = m.tests;
    const VerdictThresholds &th = m.thresholds;
    v.no_fault = m.fault_periods == 0;
    v.no_jackknife_steady = m.jackknife_steady_periods == 0;
    v.bounded = m.steady_periods > 0 && m.position_max_steady_m < th.bounded_position_m;
    v.position_growth_m = std::max(0.0, v.position_max_late_m - v.position_max_early_m);
    const double late_plus_growth_m = v.position_max_late_m + v.position_growth_m;
    v.converged = v.bounded && v.early_periods > 0 && m.steady_periods > v.early_periods &&
                  late_plus_growth_m < th.converged_position_m;

    if (m.periods == 0) {
        m.verdict = Verdict::poor;
        m.verdict_reason = "no control period was simulated";
        return;
    }
    if (m.steady_periods == 0) {
        m.verdict = Verdict::poor;
        m.verdict_reason = "the steady window from steady_from = " + s_text(m.steady_from_s) + " is empty";
        return;
    }
    if (!v.no_fault) {
        char bits[16];
        std::snprintf(bits, sizeof bits, "0x%04x", static_cast<unsigned>(m.fault_bits));
        m.verdict = Verdict::poor;
        m.verdict_reason = "fault at t = " + s_text(v.first_fault_t_s) + " (bits " + bits + " over the run, " +
                           std::to_string(m.fault_periods) + " periods)";
        return;
    }
    if (!v.no_jackknife_steady) {
        m.verdict = Verdict::poor;
        m.verdict_reason = "jackknife at t = " + s_text(v.first_jackknife_steady_t_s) +
                           ", after steady_from = " + s_text(m.steady_from_s) + " (" +
                           std::to_string(m.jackknife_steady_periods) + " periods in the steady window)";
        return;
    }
    const std::string transient_note = m.jackknife_periods > 0 ? "; jackknife only in the transient (" +
                                                                     std::to_string(m.jackknife_periods) + " periods)"
                                                               : std::string();
    const std::string steady = "steady max " + mm_text(m.position_max_steady_m);
    if (!v.bounded) {
        m.verdict = Verdict::poor;
        m.verdict_reason = steady + " >= bounded " + mm_text(th.bounded_position_m) +
                           " after steady_from = " + s_text(m.steady_from_s) + transient_note;
        return;
    }
    const std::string halves = " (late half from t = " + s_text(v.split_s) + ": max " + mm_text(v.position_max_late_m) +
                               "; early half: max " + mm_text(v.position_max_early_m) + ")";
    if (v.converged) {
        m.verdict = Verdict::converged;
        m.verdict_reason = "late max + growth " + mm_text(late_plus_growth_m) + " < converged " +
                           mm_text(th.converged_position_m) + halves + transient_note;
        return;
    }
    m.verdict = Verdict::bounded;
    const std::string not_converged =
        v.early_periods == 0 || m.steady_periods == v.early_periods
            ? "not converged: a half of the steady window holds no period, so no decay can be seen"
            : "not converged: late max + growth " + mm_text(late_plus_growth_m) + " >= converged " +
                  mm_text(th.converged_position_m) + halves;
    m.verdict_reason = steady + " < bounded " + mm_text(th.bounded_position_m) + "; " + not_converged + transient_note;
}

} // namespace

Metrics MetricsAccumulator::finish() const {
    Metrics m = m_;
    if (m.periods > 0) {
        m.position_rms_m = std::sqrt(sum_pos2_ / static_cast<double>(m.periods));
        m.heading_rms_rad = std::sqrt(sum_head2_ / static_cast<double>(m.periods));
        m.scaling_active_fraction = static_cast<double>(scaled_periods_) / static_cast<double>(m.periods);
    }
    if (m.steady_periods > 0) {
        m.position_rms_steady_m = std::sqrt(sum_pos2_steady_ / static_cast<double>(m.steady_periods));
    }

    decide(m);
    return m;
}

} // namespace nsnt::sim
