// realistic_models_test.cpp - the realistic mode's models one by one: motor and
// gearbox against the catalogue, the firmware's wheel PI loop on the drive,
// encoder quantisation, the camera's statistics and seeding, the pacer's
// deadline logic on a fake clock.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <set>
#include <vector>

#include "nsnt/sim/model/motor.hpp"
#include "nsnt/sim/model/wheel_drive.hpp"
#include "nsnt/sim/run/pacer.hpp"
#include "nsnt/sim/sensors/camera.hpp"
#include "nsnt/sim/sensors/encoders.hpp"
#include "nsnt/sim/sensors/rng.hpp"

extern "C" {
#include "nsnt/hal_host.h"
}

namespace {

using namespace nsnt::sim;

constexpr double kRpmPerRadps = 60.0 / (2.0 * M_PI);
// maxon catalogue, EC 45 flat 50 W, 24 V winding: no-load speed at 24 V [rpm].
constexpr double kCatalogueNoLoadRpm = 6250.0;

// Prints the overshoot and the 2 % settling time of a step response (1 ms ticks).
void print_step(const char *name, const std::vector<double> &w) {
    const double target = w.back();
    std::size_t settled = w.size();
    while (settled > 0 && std::fabs(w[settled - 1] - target) <= 0.02 * std::fabs(target)) {
        --settled;
    }
    std::printf("[ figures ] wheel step %s: overshoot %.1f %%, within 2 %% after %zu ms\n", name,
                100.0 * (*std::max_element(w.begin(), w.end()) / target - 1.0), settled);
}

// Returns the speed a free motor settles to at voltage_V after 1 s [rad/s].
double settle_free(Motor &m, double voltage_V) {
    for (int i = 0; i < 10000; ++i) {
        m.step(voltage_V, 0.0, 1e-4);
    }
    return m.speed_radps();
}

TEST(Motor, NoLoadSpeedFollowsTheCatalogueRelation) {
    // The catalogue relation n0(V) = n0(24 V) * V / 24 V (no-load speed is
    // proportional to the voltage up to the small R*I0 drop). The model takes
    // k_t = 36.0 mNm/A, whose k_n = 265.3 rpm/V gives 6367 rpm minus the
    // friction drop: 6306 rpm at 24 V, 0.9 % above the catalogue's 6250 rpm
    // (which rounds its constants). 2 % is that rounding plus margin.
    const MotorParams p;
    Motor m(p, 0.0, 100.0);
    for (const double v : {24.0, 12.0, 6.0}) {
        m.reset();
        const double rpm = settle_free(m, v) * kRpmPerRadps;
        EXPECT_NEAR(rpm, kCatalogueNoLoadRpm * v / 24.0, 0.02 * kCatalogueNoLoadRpm * v / 24.0) << v << " V";
        EXPECT_NEAR(m.speed_radps(), m.no_load_speed_radps(v), 1e-6 * m.speed_radps());
        if (v == 24.0) {
            // The no-load current comes back at 24 V: the friction was derived from it.
            EXPECT_NEAR(m.current_A(), p.no_load_current_A, 1e-3);
        }
    }
}

TEST(Motor, CurrentLimitHoldsDuringTheInrush) {
    // 24 V on a motor at rest would draw 24 / 0.942 = 25 A; the drive holds 5 A.
    Motor m(MotorParams{}, 0.0, 5.0);
    double peak_A = 0.0;
    for (int i = 0; i < 2000; ++i) {
        m.step(24.0, 0.0, 1e-4);
        peak_A = std::max(peak_A, std::fabs(m.current_A()));
    }
    EXPECT_LE(peak_A, 5.0);
    EXPECT_GT(peak_A, 4.999) << "the limit is reached, so it is what acts";
    Motor reverse(MotorParams{}, 0.0, 5.0);
    reverse.step(-24.0, 0.0, 1e-3);
    EXPECT_GE(reverse.current_A(), -5.0);
}

// The firmware wheel loop through the host HAL, closed on one drive.
class WheelLoop : public ::testing::Test {
protected:
    void SetUp() override {
        nsnt_hal_host_reset();
        const nsnt_wheel_pi_cfg_t cfg{4.0f, 330.0f, 24.0f, 1e-3f};
        ASSERT_EQ(nsnt_hal_host_configure_wheel_loops(&cfg).status, NSNT_OK);
    }

    // Runs ticks 1 ms ticks at setpoint_radps on both wheels (the right one
    // simulated); returns the wheel speed after each, and the voltages in volts.
    // With report_limit the drive's current-limit flag reaches the PI (as
    // the realistic mode and a drive's "limit active" output do).
    std::vector<double> run(double setpoint_radps, int ticks, std::vector<double> *volts = nullptr,
                            bool report_limit = true) {
        nsnt_hal_write_wheel_speeds(static_cast<float>(setpoint_radps), static_cast<float>(setpoint_radps));
        std::vector<double> speeds;
        for (int i = 0; i < ticks; ++i) {
            const float w = static_cast<float>(drive.wheel_speed_radps());
            float v_r = 0.0f, v_l = 0.0f;
            const auto limit = static_cast<int16_t>(report_limit ? drive.motor().limit_sign() : 0);
            nsnt_hal_host_set_drive_limits(limit, limit);
            nsnt_hal_host_fast_step(w, w, &v_r, &v_l);
            drive.step(v_r, 1e-3);
            speeds.push_back(drive.wheel_speed_radps());
            if (volts != nullptr) {
                volts->push_back(v_r);
            }
        }
        return speeds;
    }

    DriveConfig drives;
    WheelDrive drive{drives, 0.05};
};

TEST_F(WheelLoop, StepResponseReachesTheSetpoint) {
    // A 1 rad/s step stays linear (4 V, 4.2 A < 5 A): PI zero on the drive's
    // 12.7 ms pole. Measured: no overshoot (< 0.1 %), within 2 % after
    // 18 ms. Bounds: 2 % by 40 ms, overshoot < 5 %, exact after 0.3 s.
    const std::vector<double> w = run(1.0, 300);
    print_step("1 rad/s", w);
    EXPECT_NEAR(w[39], 1.0, 0.02);
    EXPECT_LT(*std::max_element(w.begin(), w.end()), 1.05);
    EXPECT_NEAR(w.back(), 1.0, 1e-3);
}

TEST_F(WheelLoop, LargeStepIsCurrentLimitedThenSettles) {
    // 5 rad/s at once: the current limit (5 A) sets the acceleration for
    // ~25 ms. Without the drive's limit flag the integrator, which sees no
    // voltage saturation, winds up (measured: 24 % overshoot); with it the
    // integrator holds while the drive limits.
    const std::vector<double> blind = run(5.0, 300, nullptr, false);
    print_step("5 rad/s, PI blind to the current limit", blind);
    nsnt_hal_host_reset();
    const nsnt_wheel_pi_cfg_t cfg{4.0f, 330.0f, 24.0f, 1e-3f};
    ASSERT_EQ(nsnt_hal_host_configure_wheel_loops(&cfg).status, NSNT_OK);
    drive = WheelDrive{drives, 0.05};
    const std::vector<double> w = run(5.0, 300);
    print_step("5 rad/s", w);
    const double peak_blind = *std::max_element(blind.begin(), blind.end());
    const double peak = *std::max_element(w.begin(), w.end());
    EXPECT_GT(peak_blind, 5.0 * 1.15) << "the wind-up the flag is there to prevent";
    EXPECT_LT(peak, 5.0 * 1.05);
    EXPECT_NEAR(w[199], 5.0, 0.05);
    EXPECT_NEAR(w.back(), 5.0, 1e-3);
}

TEST_F(WheelLoop, SaturatesAtTheSupplyAboveTheReachableSpeed) {
    // 24 V / (k_t * 47) = 14.2 rad/s is the most the wheel can turn
    // unloaded; 20 rad/s is out of reach, so the PI sits at +24 V (exactly,
    // its clamp) and the wheel at its loaded top speed below 14.2 rad/s.
    std::vector<double> volts;
    const std::vector<double> w = run(20.0, 1000, &volts);
    // Conditional integration parks the output on the clamp: it alternates
    // between exactly +24 V and a hair below it (measured 23.95 V).
    EXPECT_FLOAT_EQ(static_cast<float>(*std::max_element(volts.begin(), volts.end())), 24.0f);
    EXPECT_GT(*std::min_element(volts.end() - 100, volts.end()), 23.5);
    EXPECT_LT(w.back(), 24.0 / (0.036 * 47.0));
    EXPECT_GT(w.back(), 13.0);
    // Anti-windup: the integrator stayed within the supply, so a lower
    // setpoint reverses the voltage on the very next tick.
    std::vector<double> down_volts;
    const std::vector<double> down = run(5.0, 300, &down_volts);
    EXPECT_LT(down_volts.front(), 0.0);
    EXPECT_NEAR(down.back(), 5.0, 1e-3);
}

// Returns the rolling resistance at the shaft by its definition: the
// wheel's share rr * m/2 * g * r, smoothed by tanh(wheel speed / 0.05 rad/s),
// over efficiency * ratio; the same operations in the same order as WheelDrive.
double rolling_load_by_definition_Nm(const DriveConfig &d, double wheel_radius_m, double motor_radps) {
    const double rolling_Nm = d.load.rolling_resistance * 0.5 * d.load.mass_kg * 9.81 * wheel_radius_m;
    const double at_wheel = rolling_Nm * std::tanh(motor_radps / d.gearbox.ratio / 0.05);
    return at_wheel / (d.gearbox.efficiency * d.gearbox.ratio);
}

TEST(WheelDrive, RollingLoadIsTheTanhFormulaToTheBitAtEverySpeed) {
    // The drive takes the saturated torque as a constant from its saturation
    // speed on; that must be what the formula gives, to the bit, on both
    // sides of that speed and everywhere else.
    DriveConfig other;
    other.gearbox.ratio = 13.7;
    other.gearbox.efficiency = 0.81;
    other.load.mass_kg = 31.0;
    for (const DriveConfig &d : {DriveConfig{}, other}) {
        const double r_m = 0.05;
        const WheelDrive drive(d, r_m);
        const double s0 = drive.saturation_speed_radps();
        ASSERT_TRUE(std::isfinite(s0));
        EXPECT_GE(std::fabs(s0 / d.gearbox.ratio / 0.05), 19.5);
        EXPECT_LT(std::fabs(std::nextafter(s0, 0.0) / d.gearbox.ratio / 0.05), 19.5) << "the least such speed";
        std::vector<double> speeds{0.0,   -0.0,    1e-300, s0, std::nextafter(s0, 0.0), std::nextafter(s0, 1e9),
                                   1e300, HUGE_VAL};
        double s = s0;
        for (int i = 0; i < 64; ++i) {
            speeds.push_back(s);
            s = std::nextafter(s, 0.0);
        }
        std::mt19937_64 rng(9u);
        std::uniform_real_distribution<double> near(0.0, 3.0 * s0);
        std::uniform_real_distribution<double> wide(0.0, 1000.0);
        for (int i = 0; i < 20000; ++i) {
            speeds.push_back(near(rng));
            speeds.push_back(wide(rng));
        }
        for (const double v : speeds) {
            for (const double w : {v, -v}) {
                ASSERT_EQ(rolling_load_by_definition_Nm(d, r_m, w), drive.load_torque_at_Nm(w))
                    << "at " << w << " rad/s";
            }
        }
        EXPECT_TRUE(std::isnan(drive.load_torque_at_Nm(std::nan(""))));
    }
}

TEST(Encoders, WheelCountsAreWholeStepsOfOneCount) {
    const WheelEncoder e(94000);
    const double q = 2.0 * M_PI / 94000.0;
    EXPECT_DOUBLE_EQ(e.rad_per_count(), q);
    for (long k = -5; k <= 5; ++k) {
        EXPECT_EQ(e.count((static_cast<double>(k) + 0.5) * q), k);
    }
    EXPECT_EQ(e.count(10.0 * 2.0 * M_PI + 0.25 * q), 940000);
}

TEST(Encoders, JointAnglesAreQuantisedTo14BitsAndOffset) {
    const JointEncoder exact(14, 0.0);
    const double lsb = 2.0 * M_PI / 16384.0;
    EXPECT_DOUBLE_EQ(exact.lsb_rad(), lsb);
    EXPECT_NEAR(lsb, 3.835e-4, 1e-7);
    std::set<long> codes;
    double worst = 0.0;
    for (int i = 0; i < 20000; ++i) {
        const double beta = -1.6 + 3.2 * i / 20000.0;
        const double r = exact.read(beta);
        worst = std::max(worst, std::fabs(r - beta));
        // Every reading is a code centre: (code + 1/2) LSB.
        const double code = r / lsb - 0.5;
        EXPECT_NEAR(code, std::round(code), 1e-6);
        codes.insert(std::lround(code));
    }
    EXPECT_LE(worst, 0.5 * lsb + 1e-12);
    EXPECT_GT(worst, 0.49 * lsb);
    EXPECT_NEAR(static_cast<double>(codes.size()), 3.2 / lsb, 2.0) << "every code on the way is met";
    const JointEncoder offset(14, 0.01);
    for (const double beta : {-1.0, 0.0, 0.7, 1.5}) {
        EXPECT_NEAR(offset.read(beta) - beta, 0.01, 0.5 * lsb + 1e-12);
    }
}

// Returns every frame a camera delivers over duration_s, ticked at 1 kHz on a still pose.
std::vector<CameraFrame> frames_of(const CameraConfig &cfg, std::uint64_t seed, double duration_s,
                                   Camera **keep = nullptr) {
    static std::vector<Camera> cameras; // keeps the camera alive for its stats
    cameras.clear();
    cameras.emplace_back(cfg, seed);
    Camera &cam = cameras.back();
    std::vector<CameraFrame> out;
    const Pose truth{0.5, 0.1, -0.2};
    CameraFrame f;
    for (long t_us = 0; t_us <= static_cast<long>(duration_s * 1e6); t_us += 1000) {
        cam.capture(t_us, truth);
        while (cam.pop_delivered(t_us, f)) {
            out.push_back(f);
        }
    }
    if (keep != nullptr) {
        *keep = &cam;
    }
    return out;
}

TEST(Camera, RateLatencyAndJitter) {
    CameraConfig cfg; // 25 Hz, 80 ms +- 4 ms uniform
    const std::vector<CameraFrame> f = frames_of(cfg, 7, 400.0);
    ASSERT_GT(f.size(), 9990u);
    // Rate: one capture every 40 ms exactly (the ticks divide the frame period).
    for (std::size_t i = 1; i < f.size(); ++i) {
        ASSERT_EQ(f[i].capture_us - f[i - 1].capture_us, 40000);
        ASSERT_GE(f[i].delivery_us, f[i - 1].delivery_us) << "delivery order";
    }
    // The stamped delivery is the drawn one (the loop hands it over at the
    // next 1 ms tick). Uniform +-4 ms has sigma 2.31 ms; over 10^4 frames the
    // mean is within 0.1 ms (4 sigma) of 80 ms.
    double sum = 0.0, lo = 1e9, hi = 0.0;
    for (const CameraFrame &x : f) {
        const double d_ms = static_cast<double>(x.delivery_us - x.capture_us) * 1e-3;
        sum += d_ms;
        lo = std::min(lo, d_ms);
        hi = std::max(hi, d_ms);
    }
    EXPECT_NEAR(sum / static_cast<double>(f.size()), 80.0, 0.1);
    EXPECT_GE(lo, 76.0);
    EXPECT_LE(hi, 84.0);
    EXPECT_LT(lo, 77.0) << "the jitter spans its range";
    EXPECT_GT(hi, 83.0);
}

TEST(Camera, NoiseHasTheConfiguredSpreadAndWrappedHeading) {
    CameraConfig cfg;
    const std::vector<CameraFrame> f = frames_of(cfg, 11, 400.0);
    double sx = 0.0, sxx = 0.0;
    for (const CameraFrame &x : f) {
        sx += x.pose.x_m - 0.1;
        sxx += (x.pose.x_m - 0.1) * (x.pose.x_m - 0.1);
        EXPECT_GT(x.pose.theta_rad, -M_PI);
        EXPECT_LE(x.pose.theta_rad, M_PI);
    }
    const double n = static_cast<double>(f.size());
    EXPECT_NEAR(sx / n, 0.0, 4.0 * cfg.sigma_position_m / std::sqrt(n));
    // The sample sigma of 10^4 normals is within ~1.4 % (2 sigma of its estimate).
    EXPECT_NEAR(std::sqrt(sxx / n), cfg.sigma_position_m, 0.03 * cfg.sigma_position_m);
    EXPECT_NEAR(wrap_pi(3.5), 3.5 - 2.0 * M_PI, 1e-12);
    EXPECT_DOUBLE_EQ(wrap_pi(-M_PI), M_PI);
}

TEST(Camera, DropoutWindowsGiveNoFramesAndOutliersComeAtTheirRate) {
    CameraConfig cfg;
    cfg.dropouts = {CameraDropout{10.0, 3.0}, CameraDropout{50.0, 0.5}};
    cfg.outlier_probability = 0.05;
    cfg.dropout_probability = 0.1;
    Camera *cam = nullptr;
    const std::vector<CameraFrame> f = frames_of(cfg, 3, 400.0, &cam);
    long outliers = 0;
    for (const CameraFrame &x : f) {
        const double t = static_cast<double>(x.capture_us) * 1e-6;
        EXPECT_FALSE(t >= 10.0 && t < 13.0) << t;
        EXPECT_FALSE(t >= 50.0 && t < 50.5) << t;
        outliers += x.outlier ? 1 : 0;
        if (x.outlier) {
            EXPECT_NEAR(std::hypot(x.pose.x_m - 0.1, x.pose.y_m + 0.2), cfg.outlier_magnitude_m, 0.005);
        }
    }
    const CameraStats &st = cam->stats();
    EXPECT_EQ(st.dropped_window, 75 + 13); // 3 s and 0.5 s at 25 Hz (frames at 50.0 .. 50.48 s)
    // Binomial: 10^4 frames at p = 0.1 and 0.05; 4 sigma bounds.
    const double n = static_cast<double>(st.captured - st.dropped_window);
    EXPECT_NEAR(static_cast<double>(st.dropped_random), 0.1 * n, 4.0 * std::sqrt(n * 0.1 * 0.9));
    const double m = static_cast<double>(f.size());
    EXPECT_NEAR(static_cast<double>(outliers), 0.05 * m, 4.0 * std::sqrt(m * 0.05 * 0.95));
    EXPECT_EQ(outliers, st.outliers);
}

TEST(Camera, SameSeedSameFramesOtherSeedOthers) {
    CameraConfig cfg;
    cfg.outlier_probability = 0.05;
    cfg.dropout_probability = 0.05;
    const std::vector<CameraFrame> a = frames_of(cfg, 42, 20.0);
    const std::vector<CameraFrame> b = frames_of(cfg, 42, 20.0);
    const std::vector<CameraFrame> c = frames_of(cfg, 43, 20.0);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].capture_us, b[i].capture_us);
        EXPECT_EQ(a[i].delivery_us, b[i].delivery_us);
        EXPECT_EQ(a[i].pose.x_m, b[i].pose.x_m); // bit for bit, on purpose
        EXPECT_EQ(a[i].pose.theta_rad, b[i].pose.theta_rad);
    }
    bool differs = a.size() != c.size();
    for (std::size_t i = 0; !differs && i < a.size(); ++i) {
        differs = a[i].pose.x_m != c[i].pose.x_m;
    }
    EXPECT_TRUE(differs);
    // Streams are independent: more outliers do not move the noise.
    CameraConfig more = cfg;
    more.outlier_probability = 0.5;
    const std::vector<CameraFrame> d = frames_of(more, 42, 20.0);
    ASSERT_EQ(d.size(), a.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (!a[i].outlier && !d[i].outlier) {
            EXPECT_EQ(a[i].pose.x_m, d[i].pose.x_m);
        }
    }
}

TEST(Rng, DerivedStreamsDiffer) {
    EXPECT_NE(derive_seed(1, RandomStream::camera_noise), derive_seed(1, RandomStream::camera_latency));
    EXPECT_NE(derive_seed(1, RandomStream::camera_noise), derive_seed(2, RandomStream::camera_noise));
    Rng r(5, RandomStream::camera_noise);
    for (int i = 0; i < 1000; ++i) {
        const double u = r.uniform01();
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
    }
}

// A clock the test advances; sleeping moves it to the target at once.
class FakeClock final : public WallClock {
public:
    double now_s() override { return t_s; }
    void sleep_until_s(double target_s) override {
        sleeps.push_back(target_s);
        t_s = std::max(t_s, target_s);
    }
    double t_s = 100.0;
    std::vector<double> sleeps;
};

TEST(Pacer, WaitsForEachPeriodsWallTime) {
    FakeClock clock;
    Pacer pacer(clock, 0.1);
    pacer.pace(0.0);    // starts the schedule: sim 0 = wall 100
    clock.t_s += 0.003; // the period's work took 3 ms
    pacer.pace(0.01);
    ASSERT_EQ(clock.sleeps.size(), 1u);
    EXPECT_DOUBLE_EQ(clock.sleeps[0], 100.01);
    EXPECT_EQ(pacer.late_periods(), 0);
}

TEST(Pacer, CountsLatePeriodsAndRestartsAfterAnOverrun) {
    FakeClock clock;
    Pacer pacer(clock, 0.1);
    pacer.pace(0.0);
    clock.t_s += 0.05; // 40 ms late for t = 0.01: late, within the allowed lag
    pacer.pace(0.01);
    EXPECT_EQ(pacer.late_periods(), 1);
    EXPECT_EQ(pacer.overruns(), 0);
    EXPECT_TRUE(clock.sleeps.empty()) << "no sleep when behind";
    clock.t_s += 0.5; // far behind: overrun, the schedule restarts at now
    pacer.pace(0.02);
    EXPECT_EQ(pacer.overruns(), 1);
    EXPECT_NEAR(pacer.max_lag_s(), 0.53, 1e-9);
    pacer.pace(0.03); // on the new schedule: wall = now + 10 ms
    ASSERT_EQ(clock.sleeps.size(), 1u);
    EXPECT_NEAR(clock.sleeps[0], 100.55 + 0.01, 1e-9);
}

} // namespace
