// realistic_loop_test.cpp - the realistic mode in closed loop: the pose
// predictor replayed on recorded motion (drift without the camera, error with
// it, with and without latency compensation), camera dropouts and the
// controlled stop, and EA, EB, EC within measured bounds. Every threshold is
// a measured figure (printed as [ figures ]) with a stated margin.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "nsnt/sim/run/runner.hpp"
#include "nsnt/sim/scenario.hpp"
#include "paper_scenario.hpp"
#include "nsnt/sim/sensors/camera.hpp"

extern "C" {
#include "nsnt/pose_estimator.h"
#include "nsnt/telemetry.h"
}

namespace {

using namespace nsnt::sim;

Scenario load(const std::string &name) {
    return nsnt_test::load_paper_scenario(name);
}

// Returns scenario shortened to duration_s with the steady window from steady_from_s.
Scenario shortened(Scenario s, double duration_s, double steady_from_s) {
    s.duration_s = duration_s;
    s.steady_from_s = steady_from_s;
    return s;
}

RunResult run_realistic(const Scenario &s, bool keep = false, nsnt_core_t core = NSNT_CORE_FLOAT) {
    RunOptions o;
    o.mode = Mode::realistic;
    o.keep_samples = keep;
    o.core = core;
    return run(s, o);
}

// Returns the largest position error over samples with t in [from_s, to_s).
double max_error(const RunResult &r, double from_s, double to_s) {
    double m = 0.0;
    for (const PeriodSample &s : r.samples) {
        if (s.t_s >= from_s && s.t_s < to_s) {
            m = std::max(m, s.e_pos_m);
        }
    }
    return m;
}

// --- The predictor on recorded motion --------------------------------------

// One recorded EA run (70 s, seed 1): true poses, what the firmware measured, the frames.
const RunResult &recorded_ea() {
    static const RunResult r = run_realistic(shortened(load("EA.yaml"), 70.0, 35.0), true);
    return r;
}

struct Replay {
    std::vector<double> t_s;
    std::vector<double> error_m; // |p_est - p_true| per period
    std::vector<Pose> estimate;
};

// Replays the recording into a fresh estimator: predict every period, fuse
// the period's frame (a 25 Hz camera gives at most one per 10 ms period)
// when it was taken before camera_until_s; after that, odometry only.
Replay replay(const RunResult &rec, const Scenario &s, double camera_until_s, bool compensate) {
    nsnt_estimator_cfg_t cfg = estimator_cfg(s);
    cfg.compensate_latency = compensate ? 1 : 0;
    nsnt_estimator_t est{};
    nsnt_estimator_init(&est, &cfg, 0u);
    Replay out;
    float beta[NSNT_MAX_TRAILERS] = {};
    for (const PeriodSample &p : rec.samples) {
        const auto t_us = static_cast<std::uint32_t>(std::llround(p.t_s * 1e6));
        for (std::size_t i = 0; i < p.n_trailers; ++i) {
            beta[i] = static_cast<float>(p.beta_meas_rad[i]);
        }
        const nsnt_wheel_speeds_t w{static_cast<float>(p.wheel_meas_right_radps),
                                    static_cast<float>(p.wheel_meas_left_radps)};
        nsnt_estimator_predict(&est, t_us, w, beta);
        if (p.camera_samples > 0 && p.camera_capture_t_s < camera_until_s) {
            const nsnt_pose_t z{static_cast<float>(p.camera_pose.theta_rad), static_cast<float>(p.camera_pose.x_m),
                                static_cast<float>(p.camera_pose.y_m)};
            nsnt_estimator_fuse(&est, &z, static_cast<std::uint32_t>(std::llround(p.camera_capture_t_s * 1e6)));
        }
        if (!nsnt_estimator_has_fix(&est)) {
            continue;
        }
        const nsnt_pose_t q = nsnt_estimator_pose(&est);
        out.t_s.push_back(p.t_s);
        out.estimate.push_back(Pose{q.theta_rad, q.x_m, q.y_m});
        out.error_m.push_back(std::hypot(q.x_m - p.q_N.x_m, q.y_m - p.q_N.y_m));
    }
    return out;
}

// Returns the error at the first period at or after t_s.
double error_at(const Replay &r, double t_s) {
    for (std::size_t i = 0; i < r.t_s.size(); ++i) {
        if (r.t_s[i] >= t_s - 1e-9) {
            return r.error_m[i];
        }
    }
    return NAN;
}

// Returns the rms error over t >= from_s.
double rms_from(const Replay &r, double from_s) {
    double sum = 0.0;
    long n = 0;
    for (std::size_t i = 0; i < r.t_s.size(); ++i) {
        if (r.t_s[i] >= from_s) {
            sum += r.error_m[i] * r.error_m[i];
            ++n;
        }
    }
    return n > 0 ? std::sqrt(sum / static_cast<double>(n)) : NAN;
}

TEST(Predictor, ReplayReproducesTheFirmwaresEstimate) {
    // The recording holds everything the firmware saw: replaying it into a
    // fresh estimator gives the closed loop's estimate, to float rounding.
    const RunResult &rec = recorded_ea();
    ASSERT_TRUE(rec.completed);
    const Replay r = replay(rec, load("EA.yaml"), 1e9, true);
    ASSERT_FALSE(r.t_s.empty());
    std::size_t j = 0;
    double worst = 0.0;
    for (const PeriodSample &p : rec.samples) {
        if (j < r.t_s.size() && std::fabs(p.t_s - r.t_s[j]) < 1e-9) {
            worst = std::max(worst, std::hypot(p.q_N_est.x_m - r.estimate[j].x_m, p.q_N_est.y_m - r.estimate[j].y_m));
            ++j;
        }
    }
    EXPECT_EQ(j, r.t_s.size());
    EXPECT_LT(worst, 1e-9);
}

// Odometry-only drift of the EA recording 10, 30, 60 s after the camera is
// cut at t = 10 s (after the transient, from a fused estimate) [m]; measured, seed 1.
constexpr double kDrift10M = 1.08e-3;
constexpr double kDrift30M = 3.96e-3;
constexpr double kDrift60M = 4.75e-3;

TEST(Predictor, DriftsWithoutTheCamera) {
    // What is left when the camera stops: odometry through the J chain from
    // 94,000-count wheel encoders and 14-bit joints, exact geometry, no slip.
    // Asserted: within a factor 2 of the measurement, and growing from 10 to 60 s.
    const Replay r = replay(recorded_ea(), load("EA.yaml"), 10.0, true);
    const double d10 = error_at(r, 20.0), d30 = error_at(r, 40.0), d60 = error_at(r, 70.0 - 0.01);
    std::printf("[ figures ] predictor drift without camera: 10 s %.3f mm, 30 s %.3f mm, 60 s %.3f mm\n", d10 * 1e3,
                d30 * 1e3, d60 * 1e3);
    EXPECT_GT(d10, 0.5 * kDrift10M);
    EXPECT_LT(d10, 2.0 * kDrift10M);
    EXPECT_GT(d30, 0.5 * kDrift30M);
    EXPECT_LT(d30, 2.0 * kDrift30M);
    EXPECT_GT(d60, 0.5 * kDrift60M);
    EXPECT_LT(d60, 2.0 * kDrift60M);
    EXPECT_GT(d60, d10);
}

TEST(Predictor, CameraFusionBoundsTheErrorAndLatencyCompensationHelps) {
    // After the transient (t >= 10 s). Measured (seed 1): compensated
    // 0.16 mm rms, uncompensated 3.6 mm rms (x23): the 80 ms old image is
    // compared with the estimate now, which is 80 ms x ~4 cm/s = 3 mm further
    // on, so the filter keeps pulling the estimate back along the path.
    // Asserted: compensated < 0.3 mm, and the uncompensated at least 10x worse.
    const Scenario s = load("EA.yaml");
    const double with_m = rms_from(replay(recorded_ea(), s, 1e9, true), 10.0);
    const double without_m = rms_from(replay(recorded_ea(), s, 1e9, false), 10.0);
    std::printf("[ figures ] predictor rms after 10 s: latency compensated %.3f mm, not compensated %.3f mm (x%.1f)\n",
                with_m * 1e3, without_m * 1e3, without_m / with_m);
    EXPECT_LT(with_m, 0.3e-3);
    EXPECT_GT(without_m / with_m, 10.0);
}

// --- Camera dropouts and the controlled stop -------------------------------

TEST(Dropouts, AFewSecondsWithoutCameraAreRiddenThrough) {
    // 3 s without frames at t = 40 s, shorter than the 5 s silence timeout.
    // Measured (seed 1): no fault; max error 0.36 mm in [40, 50) s and after
    // (3 s of odometry drift ~0.3 mm, see the drift test, is near the noise).
    // Bounds: 3 mm in the window (10x the drift), 1 mm after (the EA bound).
    Scenario s = shortened(load("EA.yaml"), 70.0, 50.0);
    s.realistic.sensors.camera.dropouts = {CameraDropout{40.0, 3.0}};
    const RunResult r = run_realistic(s, true);
    ASSERT_TRUE(r.completed) << r.stop_reason;
    EXPECT_EQ(r.metrics.fault_bits, 0u);
    EXPECT_FALSE(r.realistic.camera_silent);
    EXPECT_EQ(r.realistic.camera.dropped_window, 75);
    const double during_m = max_error(r, 40.0, 50.0), after_m = r.metrics.position_max_steady_m;
    std::printf("[ figures ] 3 s dropout: max error %.3f mm in [40, 50) s, %.3f mm after\n", during_m * 1e3,
                after_m * 1e3);
    EXPECT_LT(during_m, 3e-3) << "a 3 s gap costs millimetres at most";
    EXPECT_LT(after_m, 1e-3);
}

TEST(Dropouts, ALongerSilenceStopsTheVehicleAndKeepsItStopped) {
    // The camera goes dark at t = 30 s for good. The last fix was taken at
    // 29.96 s, so the 5 s timeout passes at 35.0 s; the ramp takes 1 s and the
    // wheel loops ~50 ms more. Asserted: the fault, a stop by 36.5 s, and a
    // true tractor speed below 0.1 mm/s from then to the end.
    Scenario s = shortened(load("EA.yaml"), 45.0, 20.0);
    s.realistic.sensors.camera.dropouts = {CameraDropout{30.0, 100.0}};
    const RunResult r = run_realistic(s, true);
    ASSERT_TRUE(r.completed);
    EXPECT_TRUE(r.realistic.camera_silent);
    EXPECT_NE(r.metrics.fault_bits & NSNT_FAULT_CAMERA_SILENT, 0u);
    EXPECT_NEAR(r.realistic.camera_silent_t_s, 35.0, 0.05);
    ASSERT_GE(r.realistic.stopped_t_s, 0.0);
    EXPECT_LT(r.realistic.stopped_t_s, 36.5);
    std::printf("[ figures ] camera silent at %.2f s, vehicle at rest from %.2f s\n", r.realistic.camera_silent_t_s,
                r.realistic.stopped_t_s);
    // Standing: the wheel loops hold zero on quantised encoder speeds, a limit
    // cycle of measured ~0.3 mm/s that goes nowhere (the last trailer moved
    // 0.0002 mm in 8.5 s). Bounds: 1 mm/s, 0.5 mm.
    double max_after_mps = 0.0;
    const PeriodSample *first = nullptr;
    double moved_m = 0.0;
    for (const PeriodSample &p : r.samples) {
        if (p.t_s >= 36.5) {
            const double v = 0.05 * 0.5 * (p.wheel_true_right_radps + p.wheel_true_left_radps);
            max_after_mps = std::max(max_after_mps, std::fabs(v));
            EXPECT_EQ(p.stop_factor, 0.0);
            first = first == nullptr ? &p : first;
            moved_m = std::max(moved_m, std::hypot(p.q_N.x_m - first->q_N.x_m, p.q_N.y_m - first->q_N.y_m));
        }
    }
    std::printf("[ figures ] after the stop: max |v_0| %.3f mm/s, last trailer moved %.4f mm\n", max_after_mps * 1e3,
                moved_m * 1e3);
    EXPECT_LT(max_after_mps, 1e-3);
    EXPECT_LT(moved_m, 0.5e-3);
    EXPECT_EQ(r.metrics.verdict, Verdict::poor);
    EXPECT_EQ(r.metrics.verdict_reason.rfind("stopped: camera silent", 0), 0u) << r.metrics.verdict_reason;
}

// --- The paper's experiments in realistic mode -----------------------------

void print_figures(const char *name, const RunResult &r) {
    std::printf("[ figures ] %s realistic, %s core: steady max %.3f mm rms %.3f mm; estimate rms %.3f mm max %.3f mm; "
                "camera %ld delivered, %ld outliers, firmware rejected %u; max current %.2f A; PI saturated %.3f %%; "
                "RTF %.0f\n",
                name, core_name(r.core), r.metrics.position_max_steady_m * 1e3, r.metrics.position_rms_steady_m * 1e3,
                r.realistic.estimate_position_rms_m * 1e3, r.realistic.estimate_position_max_m * 1e3,
                r.realistic.camera.delivered, r.realistic.camera.outliers, r.realistic.camera_rejected,
                r.realistic.max_current_A, 100.0 * r.realistic.saturation_fraction, r.real_time_factor);
}

// Bounds: measured over seeds 1-6 (nsnt-sim scenarios/EX.yaml --seed N),
// the worst of them plus ~50 % for platform-free margin. The floor under
// them: the estimate's ~0.15-0.25 mm rms error (camera noise 0.7 mm through
// the filter gain, joint quantisation 0.38 mrad), the wheel loops' lag, and
// for EB/EC the model mismatch the ideal runs already show (6.0 / 3.1 mm).
// The fixed-point core (docs/fixed-point.md) is held to the same bounds.
class RealisticExperiments : public ::testing::TestWithParam<nsnt_core_t> {};

INSTANTIATE_TEST_SUITE_P(Cores, RealisticExperiments, ::testing::Values(NSNT_CORE_FLOAT, NSNT_CORE_FIXED),
                         [](const ::testing::TestParamInfo<nsnt_core_t> &info) {
                             return std::string(core_name(info.param));
                         });

TEST_P(RealisticExperiments, EATracksToSubMillimetre) {
    // Measured: steady max 0.37-0.62 mm, rms 0.15-0.23 mm (ideal: 0.14 / 0.035).
    const RunResult r = run_realistic(load("EA.yaml"), false, GetParam());
    print_figures("EA", r);
    ASSERT_TRUE(r.completed);
    EXPECT_LT(r.metrics.position_max_steady_m, 1.0e-3);
    EXPECT_LT(r.metrics.position_rms_steady_m, 0.35e-3);
    EXPECT_EQ(r.metrics.jackknife_steady_periods, 0);
    EXPECT_EQ(r.metrics.fault_periods, 0);
    EXPECT_LT(r.realistic.estimate_position_rms_m, 0.4e-3);
    EXPECT_EQ(r.realistic.camera_rejected, static_cast<std::uint32_t>(r.realistic.camera.outliers))
        << "the gate takes out exactly the generated outliers";
    EXPECT_EQ(r.realistic.camera_reacquired, 0u) << "independent outliers never restart the estimate";
    EXPECT_LE(r.realistic.max_current_A, 5.0);
}

TEST_P(RealisticExperiments, EBStaysBounded) {
    // Measured: steady max 6.09-6.27 mm, rms 4.2-4.3 mm.
    const RunResult r = run_realistic(load("EB.yaml"), false, GetParam());
    print_figures("EB", r);
    ASSERT_TRUE(r.completed);
    EXPECT_LT(r.metrics.position_max_steady_m, 8.0e-3);
    EXPECT_LT(r.metrics.position_rms_steady_m, 5.0e-3);
    EXPECT_EQ(r.metrics.jackknife_steady_periods, 0);
    EXPECT_EQ(r.metrics.fault_periods, 0);
}

TEST_P(RealisticExperiments, ECStaysBounded) {
    // Measured: steady max 3.64-4.14 mm, rms 2.21-2.25 mm. EC is the most
    // noise-sensitive (J^-1 gain ~1e4): with estimator gains of 0.15/0.10 the
    // tractor chattered into footnote-1 jackknifes; the defaults 0.05/0.03 do not.
    const RunResult r = run_realistic(load("EC.yaml"), false, GetParam());
    print_figures("EC", r);
    ASSERT_TRUE(r.completed);
    EXPECT_LT(r.metrics.position_max_steady_m, 6.0e-3);
    EXPECT_LT(r.metrics.position_rms_steady_m, 3.0e-3);
    EXPECT_EQ(r.metrics.jackknife_steady_periods, 0);
    EXPECT_EQ(r.metrics.fault_periods, 0);
}

// EA with seed 90: the first camera sample (t = 0.09 s) is an outlier, 0.24 rad
// and 5 cm off. Without re-acquisition every later sample is gated out and the
// silence timeout stops the vehicle at 5 s; with it (K = 3; off by default,
// docs/estimator.md) the estimate restarts from the third agreeing sample (t = 0.21 s) and EA
// converges. Measured: final position error 0.596 mm (float core), 0.592 mm
// (fixed) at 20 s.
TEST_P(RealisticExperiments, EASeed90ReacquiresAfterAnOutlierFirstFix) {
    Scenario s = shortened(load("EA.yaml"), 20.0, 15.0);
    s.realistic.sensors.seed = 90;
    ASSERT_EQ(s.realistic.estimator.reacquire_fixes, 0) << "off by default";
    s.realistic.estimator.reacquire_fixes = 3;
    const RunResult r = run_realistic(s, false, GetParam());
    print_figures("EA seed 90", r);
    std::printf("[ figures ] EA seed 90, %s core: %u re-acquisition(s), final position error %.3f mm\n",
                core_name(r.core), r.realistic.camera_reacquired, r.metrics.position_final_m * 1e3);
    ASSERT_TRUE(r.completed);
    EXPECT_EQ(r.realistic.camera_reacquired, 1u);
    EXPECT_FALSE(r.realistic.camera_silent);
    EXPECT_EQ(r.metrics.fault_periods, 0);
    EXPECT_EQ(r.metrics.verdict, Verdict::converged) << r.metrics.verdict_reason;
    EXPECT_LT(r.metrics.position_final_m, 1.0e-3);

    // The same run without the rule: the lock-out this rule removes.
    s.duration_s = 6.0;
    s.steady_from_s = 3.0;
    s.realistic.estimator.reacquire_fixes = 0;
    const RunResult off = run_realistic(s, false, GetParam());
    EXPECT_EQ(off.realistic.camera_reacquired, 0u);
    EXPECT_TRUE(off.realistic.camera_silent);
    EXPECT_NEAR(off.realistic.camera_silent_t_s, 5.0, 0.1);
}

} // namespace
