// The runner's bookkeeping and the output writers: metrics and verdict from
// known samples, the trace header, and a short library run (summary.json:
// summary_json_test.cpp).
#include "nsnt/sim/io/summary.hpp"
#include "nsnt/sim/io/trace_writer.hpp"
#include "nsnt/sim/model/diff_drive.hpp"
#include "nsnt/sim/run/metrics.hpp"
#include "nsnt/sim/run/runner.hpp"
#include "nsnt/sim/scenario.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <string>

namespace {

using nsnt::sim::MetricsAccumulator;
using nsnt::sim::PeriodSample;
using nsnt::sim::Verdict;
using nsnt::sim::VerdictWindow;

// Returns the window [steady_from_s, end_s] with the default thresholds.
VerdictWindow window(double steady_from_s, double end_s) {
    VerdictWindow w;
    w.steady_from_s = steady_from_s;
    w.end_s = end_s;
    return w;
}

// Returns a sample at t_s with position error e_pos_m and the given jackknife count.
PeriodSample sample(double t_s, double e_pos_m, int jackknife = 0) {
    PeriodSample s;
    s.t_s = t_s;
    s.e_pos_m = e_pos_m;
    s.e_theta_rad = -2.0 * e_pos_m;
    s.n_trailers = 2;
    s.beta_rad[0] = -t_s;
    s.beta_rad[1] = 0.5;
    s.jackknife = jackknife;
    return s;
}

TEST(Metrics, StatisticsAndWindows) {
    MetricsAccumulator acc(2, window(2.0, 3.0));
    acc.add(sample(0.0, 0.03));
    acc.add(sample(1.0, 0.04));
    acc.add(sample(2.0, 0.003));
    acc.add(sample(3.0, 0.0005));
    const auto m = acc.finish();
    EXPECT_EQ(m.periods, 4);
    EXPECT_EQ(m.steady_periods, 2);
    EXPECT_NEAR(m.position_max_m, 0.04, 1e-15);
    EXPECT_NEAR(m.position_final_m, 0.0005, 1e-15);
    EXPECT_NEAR(m.position_max_steady_m, 0.003, 1e-15);
    EXPECT_NEAR(m.position_rms_steady_m, std::sqrt((0.003 * 0.003 + 0.0005 * 0.0005) / 2), 1e-15);
    EXPECT_NEAR(m.heading_final_rad, -0.001, 1e-15); // signed, as is
    EXPECT_NEAR(m.heading_max_rad, 0.08, 1e-15);
    EXPECT_NEAR(m.max_abs_beta_rad[0], 3.0, 1e-15);
    EXPECT_EQ(m.verdict, Verdict::converged);
}

TEST(Metrics, JackknifeEventsAreRisingEdgesAndSpoilTheVerdictAfterTheTransient) {
    MetricsAccumulator acc(2, window(0.0, 5.0));
    const int jk[] = {0, 1, 1, 0, 2, 0};
    for (int k = 0; k < 6; ++k) {
        acc.add(sample(k, 0.0001, jk[k]));
    }
    const auto m = acc.finish();
    EXPECT_EQ(m.jackknife_events, 2);
    EXPECT_EQ(m.jackknife_periods, 3);
    EXPECT_EQ(m.jackknife_steady_periods, 3);
    EXPECT_EQ(m.verdict, Verdict::poor);
    EXPECT_EQ(m.verdict_reason.rfind("jackknife at t = 1 s, after steady_from = 0 s", 0), 0u) << m.verdict_reason;
}

TEST(Metrics, AJackknifeOnlyInTheTransientIsReportedButDoesNotSpoilConvergence) {
    MetricsAccumulator acc(2, window(3.0, 5.0));
    const int jk[] = {0, 1, 1, 0, 0, 0};
    for (int k = 0; k < 6; ++k) {
        acc.add(sample(k, 0.0001, jk[k]));
    }
    const auto m = acc.finish();
    EXPECT_EQ(m.jackknife_steady_periods, 0);
    EXPECT_EQ(m.verdict, Verdict::converged);
    EXPECT_NE(m.verdict_reason.find("transient (2 periods)"), std::string::npos) << m.verdict_reason;
}

TEST(Metrics, PoorWhenTheSteadyErrorIsLarge) {
    MetricsAccumulator acc(2, window(1.0, 1.0));
    acc.add(sample(0.0, 0.001));
    acc.add(sample(1.0, 0.02));
    const auto m = acc.finish();
    EXPECT_EQ(m.verdict, Verdict::poor);
    EXPECT_EQ(m.verdict_reason.rfind("steady max 20 mm >= bounded 10 mm", 0), 0u) << m.verdict_reason;
}

// The verdict's tests on synthetic error sequences: e_pos_m(t) sampled at
// 100 Hz over [0, 20] s, the steady window from 10 s (halves meet at 15 s).
struct Synthetic {
    double steady_from_s = 10.0;
    double end_s = 20.0;
    nsnt::sim::VerdictThresholds thresholds;
    double jackknife_at_s = -1.0; // a one-period jackknife there; -1: none
    double fault_at_s = -1.0;     // a fault bit from there on; -1: none
};

// Returns the metrics of the sequence e_pos_m(t) under spec.
template <class Error>
nsnt::sim::Metrics judge(const Synthetic &spec, Error e_pos_m) {
    VerdictWindow w = window(spec.steady_from_s, spec.end_s);
    w.thresholds = spec.thresholds;
    MetricsAccumulator acc(2, w);
    const long K = std::lround(spec.end_s * 100.0) + 1;
    for (long k = 0; k < K; ++k) {
        const double t = static_cast<double>(k) / 100.0;
        PeriodSample s = sample(t, e_pos_m(t), std::fabs(t - spec.jackknife_at_s) < 1e-9 ? 1 : 0);
        s.faults = static_cast<std::uint16_t>(spec.fault_at_s >= 0.0 && t >= spec.fault_at_s ? 4 : 0);
        acc.add(s);
    }
    return acc.finish();
}

TEST(Verdict, ADecayingErrorConverges) {
    const auto m = judge(Synthetic{}, [](double t) { return 0.05 * std::exp(-0.5 * t); });
    EXPECT_EQ(m.verdict, Verdict::converged) << m.verdict_reason;
    EXPECT_TRUE(m.tests.converged && m.tests.bounded && m.tests.no_fault && m.tests.no_jackknife_steady);
    EXPECT_NEAR(m.tests.split_s, 15.0, 1e-12);
    EXPECT_NEAR(m.tests.position_max_early_m, 0.05 * std::exp(-5.0), 1e-15);
    EXPECT_NEAR(m.tests.position_max_late_m, 0.05 * std::exp(-7.5), 1e-15);
    EXPECT_EQ(m.tests.position_growth_m, 0.0);
    EXPECT_EQ(m.verdict_reason, "late max + growth 0.0277 mm < converged 1 mm (late half from t = 15 s: max "
                                "0.0277 mm; early half: max 0.337 mm)");
}

TEST(Verdict, AConstantThreeMillimetresIsBoundedNotConverged) {
    const auto m = judge(Synthetic{}, [](double) { return 0.003; });
    EXPECT_EQ(m.verdict, Verdict::bounded) << m.verdict_reason;
    EXPECT_TRUE(m.tests.bounded);
    EXPECT_FALSE(m.tests.converged);
    EXPECT_EQ(m.verdict_reason, "steady max 3 mm < bounded 10 mm; not converged: late max + growth 3 mm >= converged "
                                "1 mm (late half from t = 15 s: max 3 mm; early half: max 3 mm)");
}

TEST(Verdict, AnErrorGrowingInsideTheConvergedBoundDoesNotConverge) {
    // 0.2 mm at t = 10 s to 0.8 mm at 20 s: every sample is below 1 mm, but
    // the late max (0.8) plus its growth over the early max (0.5) is 1.1 mm.
    const auto m = judge(Synthetic{}, [](double t) { return 0.2e-3 + 0.06e-3 * std::max(0.0, t - 10.0); });
    EXPECT_LT(m.position_max_steady_m, 1e-3);
    EXPECT_EQ(m.verdict, Verdict::bounded) << m.verdict_reason;
    EXPECT_NEAR(m.tests.position_growth_m, 0.3e-3, 1e-6);
    EXPECT_NE(m.verdict_reason.find("not converged: late max + growth 1.1 mm >= converged 1 mm"), std::string::npos)
        << m.verdict_reason;
}

TEST(Verdict, AnErrorAtAFloorThatWobblesStillConverges) {
    // A noise floor: the late half's max a little above the early half's
    // (0.45 against 0.4 mm), as in half of EA's realistic seeds.
    const auto m = judge(Synthetic{}, [](double t) { return (t < 15.0 ? 0.4e-3 : 0.45e-3) * std::fabs(std::sin(t)); });
    EXPECT_EQ(m.verdict, Verdict::converged) << m.verdict_reason;
    EXPECT_NEAR(m.tests.position_growth_m, 0.05e-3, 1e-6);
}

TEST(Verdict, AJackknifeInTheWindowIsPoorWhateverTheError) {
    Synthetic spec;
    spec.jackknife_at_s = 17.25;
    const auto m = judge(spec, [](double t) { return 0.05 * std::exp(-0.5 * t); });
    EXPECT_EQ(m.verdict, Verdict::poor);
    EXPECT_FALSE(m.tests.no_jackknife_steady);
    EXPECT_TRUE(m.tests.converged) << "the error test alone passes; the jackknife decides";
    EXPECT_EQ(m.verdict_reason, "jackknife at t = 17.25 s, after steady_from = 10 s (1 periods in the steady window)");
}

TEST(Verdict, AFaultIsPoorAndNamedFirst) {
    Synthetic spec;
    spec.fault_at_s = 4.5;
    spec.jackknife_at_s = 12.0;
    const auto m = judge(spec, [](double) { return 0.02; });
    EXPECT_EQ(m.verdict, Verdict::poor);
    EXPECT_EQ(m.verdict_reason.rfind("fault at t = 4.5 s (bits 0x0004 over the run, 1551 periods)", 0), 0u)
        << m.verdict_reason;
    EXPECT_NEAR(m.tests.first_fault_t_s, 4.5, 1e-12);
    EXPECT_NEAR(m.tests.first_jackknife_steady_t_s, 12.0, 1e-12);
}

TEST(Verdict, TheThresholdsComeFromTheWindow) {
    Synthetic loose;
    loose.thresholds.converged_position_m = 5e-3;
    loose.thresholds.bounded_position_m = 20e-3;
    const auto three_mm = [](double) {
        return 0.003;
    };
    const auto a = judge(loose, three_mm);
    EXPECT_EQ(a.verdict, Verdict::converged) << a.verdict_reason;
    EXPECT_NE(a.verdict_reason.find("< converged 5 mm"), std::string::npos) << a.verdict_reason;
    EXPECT_EQ(a.thresholds.converged_position_m, 5e-3);
    EXPECT_EQ(a.thresholds.bounded_position_m, 20e-3);
    Synthetic tight;
    tight.thresholds.converged_position_m = 1e-3;
    tight.thresholds.bounded_position_m = 2e-3;
    const auto b = judge(tight, three_mm);
    EXPECT_EQ(b.verdict, Verdict::poor);
    EXPECT_EQ(b.verdict_reason, "steady max 3 mm >= bounded 2 mm after steady_from = 10 s");
}

TEST(Verdict, AWindowOfOneSampleCannotShowADecay) {
    Synthetic spec;
    spec.steady_from_s = 20.0;
    const auto m = judge(spec, [](double) { return 1e-6; });
    EXPECT_EQ(m.steady_periods, 1);
    EXPECT_EQ(m.verdict, Verdict::bounded) << m.verdict_reason;
    EXPECT_NE(m.verdict_reason.find("no decay can be seen"), std::string::npos) << m.verdict_reason;
}

TEST(Trace, HeaderForThreeTrailers) {
    EXPECT_EQ(nsnt::sim::trace_header(3),
              "t,theta_r,x_r,y_r,theta_N,x_N,y_N,beta_1,beta_2,beta_3,omega_0,v_0,omega_Nr,v_Nr,e_theta,e_x,e_y,"
              "e_pos,omega_0_raw,v_0_raw,scale,wheel_right,wheel_left,jackknife,fault");
}

TEST(Run, StartsAtTheOffsetReferenceAndRespectsTheWheelLimit) {
    nsnt::sim::ParseOptions o;
    o.duration_override_s = 3.0;
    const auto parsed = nsnt::sim::load_scenario(std::string(NSNT_SCENARIO_DIR) + "/EA.yaml", o);
    ASSERT_TRUE(parsed.ok()) << parsed.error.str();
    const auto &sc = *parsed.scenario;
    nsnt::sim::RunOptions ro;
    ro.keep_samples = true;
    const auto r = nsnt::sim::run(sc, ro);
    ASSERT_TRUE(r.completed) << r.stop_reason;
    ASSERT_EQ(r.samples.size(), 300u);
    EXPECT_EQ(r.metrics.periods, 300);
    // q_N(0) = q_Nr(0) + offset, so e_N(0) = -offset.
    const auto &s0 = r.samples.front();
    EXPECT_NEAR(s0.e_theta_rad, -0.1, 1e-6);
    EXPECT_NEAR(s0.e_x_m, -0.05, 1e-6);
    EXPECT_NEAR(s0.e_y_m, 0.05, 1e-6);
    EXPECT_NEAR(s0.t_s, 0.0, 1e-15);
    EXPECT_NEAR(r.samples[299].t_s, 2.99, 1e-12);
    // The applied command, seen as wheel speeds, stays within omega_m (float slack).
    for (const auto &s : r.samples) {
        const nsnt::sim::WheelSpeeds w = nsnt::sim::wheels_from_twist(
            sc.tractor.wheel_radius_m, sc.tractor.track_width_m, nsnt::sim::Twist(s.omega_0_radps, s.v_0_mps));
        const double wr = w.right_radps, wl = w.left_radps;
        EXPECT_LE(std::fabs(wr), 10.0 * (1 + 1e-5));
        EXPECT_LE(std::fabs(wl), 10.0 * (1 + 1e-5));
        EXPECT_NEAR(wr, s.wheel_right_radps, 1e-9);
    }
    EXPECT_GT(r.metrics.max_scale, 1.0) << "EA's transient saturates the wheels";
    EXPECT_NEAR(r.plant_step_s, 1e-3, 1e-15);
}

TEST(Run, IsRepeatableInOneProcess) {
    // The host HAL is process-wide: a second run must start from a clean reset.
    nsnt::sim::ParseOptions o;
    o.duration_override_s = 2.0;
    const auto parsed = nsnt::sim::load_scenario(std::string(NSNT_SCENARIO_DIR) + "/EB.yaml", o);
    ASSERT_TRUE(parsed.ok()) << parsed.error.str();
    const auto a = nsnt::sim::run(*parsed.scenario);
    const auto b = nsnt::sim::run(*parsed.scenario);
    EXPECT_NEAR(a.metrics.position_final_m, b.metrics.position_final_m, 1e-15);
    EXPECT_NEAR(a.metrics.heading_rms_rad, b.metrics.heading_rms_rad, 1e-15);
}

} // namespace

// Counts every operator new in this test binary, so that a test can check that
// a stretch of code does not allocate.
namespace {
std::size_t g_allocations = 0;
} // namespace

void *operator new(std::size_t size) {
    ++g_allocations;
    if (void *p = std::malloc(size == 0 ? 1 : size)) {
        return p;
    }
    throw std::bad_alloc();
}

void operator delete(void *p) noexcept {
    std::free(p);
}

void operator delete(void *p, std::size_t) noexcept {
    std::free(p);
}

namespace {

// Records the allocation count at the first and the last period it sees.
class AllocationProbe final : public nsnt::sim::PeriodObserver {
public:
    void on_period(const PeriodSample &) override {
        if (first_ == 0) {
            first_ = g_allocations + 1; // +1 so that 0 means "not seen"
        }
        last_ = g_allocations;
    }
    std::size_t allocations_in_loop() const { return first_ == 0 ? 0 : last_ - (first_ - 1); }
    bool saw_periods() const { return first_ != 0; }

private:
    std::size_t first_ = 0, last_ = 0;
};

TEST(Run, PeriodLoopDoesNotAllocate) {
    nsnt::sim::ParseOptions o;
    o.duration_override_s = 5.0;
    const auto parsed = nsnt::sim::load_scenario(std::string(NSNT_SCENARIO_DIR) + "/EA.yaml", o);
    ASSERT_TRUE(parsed.ok()) << parsed.error.str();
    AllocationProbe probe;
    nsnt::sim::RunOptions ro;
    ro.observer = &probe;
    const auto r = nsnt::sim::run(*parsed.scenario, ro);
    ASSERT_TRUE(r.completed);
    ASSERT_TRUE(probe.saw_periods());
    EXPECT_EQ(probe.allocations_in_loop(), 0u);
}

} // namespace
