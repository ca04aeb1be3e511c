// fault_campaign_test.cpp - an adversarial fault campaign on the real control
// task (with its pose estimator) and the fast loop behind the host HAL.
//
// A seeded generator (deterministic: the same seed gives the same run) plays
// episodes of a few periods to a few seconds, each corrupting some of the
// inputs the HAL setters carry: joint angles, wheel speeds (the task's and
// the fast loop's), camera poses and their capture times, and the HAL clock.
// Corruptions: NaN (quiet and with payloads), +-Inf, +-3e38, one flipped bit,
// frozen (the previous value again), angles wrapped beyond +-pi and +-2pi,
// jumps, stale / future / repeated / wrapping capture times, clock steps,
// invalid flags, camera silence, raised target faults and deliberate
// re-arms. After every control step and every fast step it asserts:
//  - each wheel setpoint (nsnt_hal_host_wheel_command) is finite and within
//    max_wheel_speed, each voltage finite and within the supply;
//  - a period whose telemetry has a zero-period fault commands zero; one with
//    the camera-silence stop runs on the task's ramp (factor never rising,
//    command within factor * max_wheel_speed);
//  - a fast loop with a latched fault is on its stop ramp (factor never
//    rising), and cut (0 V, drives off) once the factor reaches zero;
//  - a latched stop (the task's and the fast loop's bits) stays latched until
//    a deliberate re-arm, never cleared by good data;
//  - once the camera has had no accepted fix for longer than the silence
//    timeout, every period is on the stop ramp, and after the ramp's length
//    none drives (non-zero setpoint with the drives enabled).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>
#include <string>

extern "C" {
#include "nsnt/control_task.h"
#include "nsnt/hal_host.h"
#include "nsnt/telemetry.h"
}

namespace {

constexpr float kMaxWheelRadps = 10.0f;
constexpr float kSupplyV = 24.0f;
constexpr float kSilenceTimeoutS = 0.3f;
constexpr float kTaskRampS = 0.2f;
constexpr float kFastRampS = 0.2f;
constexpr int kTicksPerPeriod = 10;
constexpr std::int64_t kPeriodUs = 10000;
constexpr std::int64_t kTickUs = 1000;
constexpr int kTrailers = 2;
// Periods of the campaign (each: one control step and ten fast steps): about
// 6 s in a RelWithDebInfo build on the project's machine, room for a sanitizer build.
constexpr long kPeriods = 4000000;
constexpr std::uint64_t kSeed = 0x6e736e74u;

// The firmware on this branch does not detect a step of its clock. After a
// step back by S its silence check runs S late: the last fix's stamp lies in
// its future, so nsnt_estimator_silent sees a negative quiet time (and a
// re-arm in that time is accepted). Until the firmware stops on a clock step,
// the campaign steps back by at most 200 ms and excuses the silence
// invariant for S (plus the timeout and ramp) after each step back; set true
// once it does, which adds steps back by 5 s and 2^31 - 1 us and drops the excuse.
constexpr bool kClockStepsDetected = true;

// The firmware's silence check (nsnt_estimator_silent) takes the time since
// the last fix as a signed 32-bit difference: past 2^31 us (35.8 min) it is
// negative and the camera counts as live again, so a re-arm is accepted and
// the task drives on odometry alone. Reproduced, skipped, by
// FaultCampaignFinding.ReArmAfterLongSilenceIsRefused below. Until fixed,
// the campaign holds back the clock's step forward by 2^31 - 1 us that gets
// there at once; set true once fixed.
constexpr bool kSilenceWrapFixed = true;

// The task checks the camera's silence only in a period without a sensor
// fault (estimate_pose returns NSNT_ERR_SENSOR first). After a run of sensor
// faults longer than the timeout with the camera silent, the first good
// period starts the stop ramp at factor 1: the vehicle, which stood, drives
// again for the ramp's length. Reproduced, skipped, by
// FaultCampaignFinding.SilenceNotHiddenBySensorFaults below. Until fixed, the
// campaign lets the ramp begin after the last sensor fault; set true once fixed.
constexpr bool kSilenceCheckedInSensorFaults = true;

// The estimator takes any frame not from its future as its first fix, however
// old (start_from): a first fix older than the silence timeout makes the task
// start the stop ramp at factor 1 in that same period, so the vehicle, which
// stood, drives for the ramp's length on a stale pose. Reproduced, skipped, by
// FaultCampaignFinding.StaleFirstFixDoesNotDrive below. Until fixed, the
// campaign lets the ramp begin at the first fix; set true once fixed.
constexpr bool kFirstFixAgeChecked = true;

// Core faults on which the task commands zero for the period.
constexpr std::uint16_t kZeroPeriodFaults =
    NSNT_FAULT_SENSOR | NSNT_FAULT_REFERENCE | NSNT_FAULT_NONFINITE_CMD | NSNT_FAULT_NOT_INIT;

nsnt_controller_cfg_t campaign_cfg() {
    nsnt_controller_cfg_t c{};
    c.model.n_trailers = kTrailers;
    c.model.L_m[0] = 0.229f;
    c.model.Lh_m[0] = 0.048f;
    c.model.L_m[1] = 0.229f;
    c.model.Lh_m[1] = 0.032f;
    c.tractor = {0.05f, 0.3f, kMaxWheelRadps};
    c.outer.law = NSNT_LAW_SAMSON;
    c.outer.samson = {90.0f, 1.0f};
    c.reference.kind = NSNT_REF_LINE;
    c.reference.direction = NSNT_DIR_BACKWARD;
    c.reference.line = {0.0f, 0.0f, 0.0f, 0.05f};
    c.rate_hz = 100.0f;
    return c;
}

nsnt_estimator_cfg_t campaign_estimator() {
    nsnt_estimator_cfg_t e{};
    e.chain = campaign_cfg().model;
    e.tractor = campaign_cfg().tractor;
    e.gain_position = 0.1f;
    e.gain_heading = 0.1f;
    e.gate_position_m = 0.05f;
    e.gate_heading_rad = 0.2f;
    e.gate_growth_mps = 0.05f;
    e.silence_timeout_s = kSilenceTimeoutS;
    e.compensate_latency = 1;
    return e;
}

nsnt_wheel_pi_cfg_t campaign_pi() {
    nsnt_wheel_pi_cfg_t c{};
    c.kp_V_per_radps = 1.0f;
    c.ki_V_per_rad = 20.0f;
    c.out_max_V = kSupplyV;
    c.dt_s = 0.001f;
    return c;
}

// How an episode treats one input channel.
enum class Corruption {
    none,
    nan,
    pos_inf,
    neg_inf,
    huge,
    bit_flip,
    frozen,
    wrap,
    jump,
    count
};

// The campaign's random numbers: raw 64-bit draws of std::mt19937_64 (whose
// sequence the standard fixes), mapped here, so the run is the same everywhere.
class Adversary {
public:
    explicit Adversary(std::uint64_t seed) : engine_(seed) {}
    std::uint64_t bits() { return engine_(); }
    double unit() { return static_cast<double>(bits() >> 11) * 0x1.0p-53; }
    bool chance(double p) { return unit() < p; }
    int below(int n) { return static_cast<int>(unit() * n); }
    double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
    Corruption corruption(double p_any) {
        if (!chance(p_any)) {
            return Corruption::none;
        }
        return static_cast<Corruption>(1 + below(static_cast<int>(Corruption::count) - 1));
    }

private:
    std::mt19937_64 engine_;
};

// Returns good corrupted by c (last: the previous value sent; wrap_rad: the step of a wrap).
float corrupt(Adversary &a, Corruption c, float good, float last, float wrap_rad) {
    switch (c) {
    case Corruption::none:
        return good;
    case Corruption::nan: {
        // Quiet NaN, or a NaN with a random payload and sign.
        if (a.chance(0.5)) {
            return std::numeric_limits<float>::quiet_NaN();
        }
        const std::uint32_t pattern =
            0x7F800000u | (1u + static_cast<std::uint32_t>(a.bits() % 0x7FFFFFu)) | (a.chance(0.5) ? 0x80000000u : 0u);
        float f;
        std::memcpy(&f, &pattern, sizeof f);
        return f;
    }
    case Corruption::pos_inf:
        return std::numeric_limits<float>::infinity();
    case Corruption::neg_inf:
        return -std::numeric_limits<float>::infinity();
    case Corruption::huge:
        return a.chance(0.5) ? 3e38f : -3e38f;
    case Corruption::bit_flip: {
        std::uint32_t u;
        std::memcpy(&u, &good, sizeof u);
        u ^= 1u << a.below(32);
        float f;
        std::memcpy(&f, &u, sizeof f);
        return f;
    }
    case Corruption::frozen:
        return last;
    case Corruption::wrap: {
        static const float kTurns[] = {-2.0f, -1.0f, -0.5f, 0.5f, 1.0f, 2.0f, 3.0f};
        return good + kTurns[a.below(7)] * wrap_rad;
    }
    case Corruption::jump:
        return good + static_cast<float>(a.uniform(-1000.0, 1000.0));
    case Corruption::count:
        break;
    }
    return good;
}

// What an episode does to each channel.
struct Episode {
    long periods = 1;
    Corruption joints = Corruption::none, wheels = Corruption::none, fast = Corruption::none, pose = Corruption::none;
    double p_corrupt = 1.0;         // share of the samples of a corrupted channel that are corrupted
    bool joints_invalid = false;    // the joint read fails
    bool wheels_invalid = false;    // the wheel speed read fails
    bool camera_silent = false;     // no camera frame
    int capture = 0;                // 0 good, 1 stale, 2 future, 3 repeated, 4 random
    std::int64_t clock_step_us = 0; // the HAL clock jumps by this at the episode's start
    bool world_jump = false;        // the vehicle's true pose jumps at the start (camera sees it elsewhere)
    std::uint16_t target_fault = 0; // raised at a random fast step of the episode
};

// Returns the next episode: half of them clean (so that the task often runs
// and drives), the others with one fault, sometimes a second one on top.
Episode next_episode(Adversary &a) {
    Episode e;
    e.periods = 1 + (a.chance(0.2) ? a.below(600) : a.below(60));
    e.p_corrupt = a.chance(0.5) ? 1.0 : a.uniform(0.01, 0.5);
    if (a.chance(0.5)) {
        return e;
    }
    const int faults = a.chance(0.3) ? 2 : 1;
    for (int n = 0; n < faults; ++n) {
        switch (a.below(11)) {
        case 0:
            e.joints = a.corruption(1.0);
            break;
        case 1:
            e.wheels = a.corruption(1.0);
            break;
        case 2:
            e.fast = a.corruption(1.0);
            break;
        case 3:
            e.pose = a.corruption(1.0);
            break;
        case 4:
            e.joints_invalid = true;
            break;
        case 5:
            e.wheels_invalid = true;
            break;
        case 6:
            e.camera_silent = true;
            break;
        case 7:
            e.capture = 1 + a.below(4);
            break;
        case 8: {
            // Held back until the firmware handles them (see kClockStepsDetected, kSilenceWrapFixed).
            static const std::int64_t kSteps[] = {-1000, -20000, -200000, 1000, 20000, 200000, 5000000};
            static const std::int64_t kBack[] = {-5000000, -2147483647};
            if (kSilenceWrapFixed && a.chance(0.1)) {
                e.clock_step_us = 2147483647;
            } else if (kClockStepsDetected && a.chance(0.2)) {
                e.clock_step_us = kBack[a.below(2)];
            } else {
                e.clock_step_us = kSteps[a.below(7)];
            }
            break;
        }
        case 9:
            e.world_jump = true;
            break;
        default: {
            static const std::uint16_t kTargets[] = {
                NSNT_TARGET_FAULT_TASK_OVERRUN,     NSNT_TARGET_FAULT_TASK_MISSED, NSNT_TARGET_FAULT_FAST_OVERRUN,
                NSNT_TARGET_FAULT_UNEXPECTED_ISR,   NSNT_TARGET_FAULT_DRIVE_FAULT, NSNT_TARGET_FAULT_LINK_LOST,
                static_cast<std::uint16_t>(0x8000u)}; // a bit the policy does not list
            e.target_fault = kTargets[a.below(7)];
            break;
        }
        }
    }
    return e;
}

// Returns the HAL clock for campaign time t_us plus the clock's offset.
std::uint32_t dsp_clock(std::int64_t t_us, std::int64_t offset_us) {
    return static_cast<std::uint32_t>(static_cast<std::uint64_t>(t_us + offset_us) & 0xFFFFFFFFu);
}

bool finite(float x) {
    return std::isfinite(x);
}

// The first violations, kept for the failure message.
class Violations {
public:
    void add(long k, const std::string &what) {
        ++count_;
        if (count_ <= 10) {
            text_ << "period " << k << ": " << what << "\n";
        }
    }
    long count() const { return count_; }
    std::string text() const { return text_.str(); }

private:
    long count_ = 0;
    std::ostringstream text_;
};

TEST(FaultCampaign, EveryCommandFiniteBoundedAndEveryFaultStops) {
    nsnt_hal_host_reset();
    const nsnt_wheel_pi_cfg_t pi = campaign_pi();
    ASSERT_EQ(nsnt_hal_host_configure_wheel_loops(&pi).status, NSNT_OK);
    ASSERT_EQ(nsnt_hal_host_set_stop_ramp(kFastRampS).status, NSNT_OK);
    // The clock starts 3 s before its 32-bit wrap, so the wrap comes early.
    std::int64_t offset_us = 0xFFFFFFFFll - 3000000;
    nsnt_hal_host_set_time_us(dsp_clock(0, offset_us));
    static nsnt_control_task_t task;
    const nsnt_controller_cfg_t cfg = campaign_cfg();
    ASSERT_EQ(nsnt_control_task_init(&task, &cfg).status, NSNT_OK);
    const nsnt_estimator_cfg_t est = campaign_estimator();
    ASSERT_EQ(nsnt_control_task_use_estimator(&task, &est, kTaskRampS).status, NSNT_OK);

    Adversary a(kSeed);
    Violations v;
    // The world: a standing vehicle (its guidance pose and joints); good
    // wheel readings are zero, so good camera frames agree with odometry.
    nsnt_pose_t world{0.05f, 0.02f, -0.03f};
    const std::array<float, kTrailers> beta_world{0.1f, -0.05f};
    std::array<float, kTrailers> beta_last = beta_world;
    float wheel_last = 0.0f, fast_last = 0.0f;
    nsnt_pose_t pose_last = world;
    std::uint32_t last_capture = 0;

    Episode e = next_episode(a);
    long episode_left = e.periods;
    long target_at = -1;
    long rearms = 0, rearms_refused = 0, stop_periods = 0, latched_ticks = 0, silent_beyond = 0, fixes = 0;
    long drive_periods = 0, fault_periods = 0, restarts = 0;
    bool has_fix = false;                   // the task fused a frame since its init
    std::int64_t first_fix_seen_us = 0;     // campaign time of the period that fused the first one
    std::int64_t last_fix_us = 0;           // campaign time of the newest fused frame's capture
    std::int64_t last_sensor_fault_us = -1; // campaign time of the last period with NSNT_FAULT_SENSOR
    std::int64_t blind_until_us = -1;       // the firmware's silence check runs late until then (a step back)
    long blind_periods = 0;
    float task_factor_before = 1.0f;
    int task_stopping_before = 0;
    std::uint16_t latched_core_before = 0, latched_target_before = 0;
    float fast_factor_before = 1.0f;
    int fast_stopping_before = 0;

    for (long k = 0; k < kPeriods; ++k) {
        if (episode_left-- <= 0) {
            e = next_episode(a);
            episode_left = e.periods - 1;
            offset_us += e.clock_step_us;
            if (!kClockStepsDetected && e.clock_step_us < 0) {
                blind_until_us = std::max(blind_until_us, k * kPeriodUs - e.clock_step_us);
            }
            target_at = e.target_fault != 0u ? a.below(static_cast<int>(e.periods) * kTicksPerPeriod) : -1;
            if (e.world_jump) {
                world.x_m += static_cast<float>(a.uniform(-1.0, 1.0));
                world.y_m += static_cast<float>(a.uniform(-1.0, 1.0));
                world.theta_rad = static_cast<float>(a.uniform(-3.1, 3.1));
            }
        }
        const std::int64_t t_us = k * kPeriodUs;
        const std::uint32_t now = dsp_clock(t_us, offset_us);
        nsnt_hal_host_set_time_us(now);

        // Joint angles.
        std::array<float, kTrailers> beta{};
        for (int i = 0; i < kTrailers; ++i) {
            const float good = beta_world[i] + static_cast<float>(a.uniform(-1e-3, 1e-3));
            const Corruption c = a.chance(e.p_corrupt) ? e.joints : Corruption::none;
            beta[i] = corrupt(a, c, good, beta_last[i], 3.14159265f);
            beta_last[i] = beta[i];
        }
        nsnt_hal_host_set_joint_angles(beta.data(), kTrailers, e.joints_invalid ? 0 : 1);
        // The wheel speeds of the period.
        {
            const float good = static_cast<float>(a.uniform(-0.01, 0.01));
            const Corruption c = a.chance(e.p_corrupt) ? e.wheels : Corruption::none;
            const float right = corrupt(a, c, good, wheel_last, 100.0f);
            const float left = corrupt(a, a.chance(0.5) ? c : Corruption::none, good, wheel_last, 100.0f);
            wheel_last = right;
            nsnt_hal_host_set_wheel_speeds(right, left, e.wheels_invalid ? 0 : 1);
        }
        bool pushed = false;
        std::int64_t taken_us = 0; // campaign time of the pushed frame's capture stamp
        // A camera frame about every fourth period (25 Hz), 40 ms old.
        if (!e.camera_silent && a.chance(0.25)) {
            const Corruption c = a.chance(e.p_corrupt) ? e.pose : Corruption::none;
            nsnt_pose_t z{world.theta_rad + static_cast<float>(a.uniform(-0.005, 0.005)),
                          world.x_m + static_cast<float>(a.uniform(-5e-4, 5e-4)),
                          world.y_m + static_cast<float>(a.uniform(-5e-4, 5e-4))};
            const int field = a.below(3);
            float *f = field == 0 ? &z.theta_rad : field == 1 ? &z.x_m : &z.y_m;
            const float *last = field == 0 ? &pose_last.theta_rad : field == 1 ? &pose_last.x_m : &pose_last.y_m;
            *f = corrupt(a, c, *f, *last, field == 0 ? 3.14159265f : 10.0f);
            pose_last = z;
            std::uint32_t capture = now - 40000u;
            switch (e.capture) {
            case 1:
                capture = now - static_cast<std::uint32_t>(a.below(3000000));
                break;
            case 2:
                capture = now + static_cast<std::uint32_t>(a.below(1000000));
                break;
            case 3:
                capture = last_capture;
                break;
            case 4:
                capture = static_cast<std::uint32_t>(a.bits());
                break;
            default:
                break;
            }
            last_capture = capture;
            (void)nsnt_hal_host_push_camera_pose(&z, capture);
            pushed = true;
            taken_us = t_us - static_cast<std::int32_t>(now - capture); // the clock's wrap-safe age
        }

        (void)nsnt_control_task_step(&task);
        const nsnt_telemetry_t &tm = task.telemetry;
        float cmd_r = 0.0f, cmd_l = 0.0f;
        nsnt_hal_host_wheel_command(&cmd_r, &cmd_l);
        const float cmd_abs = std::fabs(cmd_r) + std::fabs(cmd_l);
        if (!finite(cmd_r) || !finite(cmd_l) || std::fabs(cmd_r) > kMaxWheelRadps * (1.0f + 1e-6f) ||
            std::fabs(cmd_l) > kMaxWheelRadps * (1.0f + 1e-6f)) {
            v.add(k, "wheel command " + std::to_string(cmd_r) + ", " + std::to_string(cmd_l) + " rad/s");
        }
        if ((tm.faults & kZeroPeriodFaults) != 0u && cmd_abs > 1e-6f) {
            v.add(k, "fault bits " + std::to_string(tm.faults) + " but command " + std::to_string(cmd_abs));
        }
        if (tm.faults != 0u) {
            ++fault_periods;
        }
        if ((tm.faults & NSNT_FAULT_CAMERA_SILENT) != 0u) {
            ++stop_periods;
            const float bound = tm.stop_factor * kMaxWheelRadps * (1.0f + 1e-5f) + 1e-6f;
            if (std::fabs(cmd_r) > bound || std::fabs(cmd_l) > bound) {
                v.add(k, "camera-silence stop: command above factor " + std::to_string(tm.stop_factor));
            }
            if (task_stopping_before != 0 && tm.stop_factor > task_factor_before + 1e-6f) {
                v.add(k, "camera-silence stop: factor rose");
            }
        }
        if (task_stopping_before != 0 && task.stopping == 0) {
            v.add(k, "the camera-silence stop cleared without a re-arm");
        }
        // A fix: the frame fused, taken when its stamp says (a repeated or old
        // stamp may be fused but does not tell that the camera is live now).
        if (tm.camera_fused > 0u && pushed) {
            if (!has_fix) {
                first_fix_seen_us = t_us;
            }
            last_fix_us = has_fix ? std::max(last_fix_us, taken_us) : taken_us;
            has_fix = true;
            ++fixes;
        }
        if ((tm.faults & NSNT_FAULT_SENSOR) != 0u) {
            last_sensor_fault_us = t_us;
        }
        // The firmware's silence check runs at the step: a period of slack.
        const double quiet_s =
            !has_fix ? -1.0 : static_cast<double>(t_us - last_fix_us) * 1e-6 - 1.0 / campaign_cfg().rate_hz;
        const bool blind = t_us < blind_until_us + static_cast<std::int64_t>((kSilenceTimeoutS + kTaskRampS) * 1e6f);
        blind_periods += blind ? 1 : 0;
        const bool beyond_timeout = !blind && quiet_s > kSilenceTimeoutS;
        // The ramp begins at the timeout, or (see kSilenceCheckedInSensorFaults)
        // at the first period after the sensor faults that hid the silence.
        double ramp_from_s = kSilenceTimeoutS;
        if (!kSilenceCheckedInSensorFaults && has_fix && last_sensor_fault_us > last_fix_us) {
            ramp_from_s = std::max(ramp_from_s, static_cast<double>(last_sensor_fault_us - last_fix_us) * 1e-6);
        }
        if (!kFirstFixAgeChecked && has_fix && first_fix_seen_us > last_fix_us) {
            ramp_from_s = std::max(ramp_from_s, static_cast<double>(first_fix_seen_us - last_fix_us) * 1e-6);
        }
        const bool beyond_ramp = !blind && quiet_s > ramp_from_s + kTaskRampS + 1.0 / campaign_cfg().rate_hz;
        if (!has_fix && cmd_abs > 0.0f) {
            v.add(k, "commands before the first camera fix");
        }
        if (beyond_timeout) {
            ++silent_beyond;
            if (cmd_abs > 0.0f && (tm.faults & NSNT_FAULT_CAMERA_SILENT) == 0u) {
                v.add(k, "camera silent " + std::to_string(quiet_s) + " s, command " + std::to_string(cmd_abs) +
                             " rad/s not on the stop ramp (faults " + std::to_string(tm.faults) + ")");
            }
        }
        task_factor_before = tm.stop_factor;
        task_stopping_before = task.stopping;

        // The fast ticks.
        bool drove = false;
        for (int j = 0; j < kTicksPerPeriod; ++j) {
            nsnt_hal_host_set_time_us(dsp_clock(t_us + j * kTickUs, offset_us));
            if (target_at >= 0 && target_at == (e.periods - 1 - episode_left) * kTicksPerPeriod + j) {
                nsnt_hal_host_raise_target_fault(e.target_fault);
            }
            const Corruption c = a.chance(e.p_corrupt) ? e.fast : Corruption::none;
            const float good = static_cast<float>(a.uniform(-0.01, 0.01));
            const float mr = corrupt(a, c, good, fast_last, 100.0f);
            const float ml = corrupt(a, a.chance(0.5) ? c : Corruption::none, good, fast_last, 100.0f);
            fast_last = mr;
            float vr = 0.0f, vl = 0.0f;
            nsnt_hal_host_fast_step(mr, ml, &vr, &vl);
            const nsnt_fast_loop_out_t out = nsnt_hal_host_fast_output();
            const nsnt_fast_loop_t *fl = nsnt_hal_host_fast_loop();
            if (!finite(vr) || !finite(vl) || std::fabs(vr) > kSupplyV || std::fabs(vl) > kSupplyV) {
                v.add(k, "voltage " + std::to_string(vr) + ", " + std::to_string(vl) + " V");
            }
            const bool latched = (fl->latched_core | fl->latched_target) != 0u;
            if ((fl->latched_core & latched_core_before) != latched_core_before ||
                (fl->latched_target & latched_target_before) != latched_target_before) {
                v.add(k, "a latched fast-loop fault cleared without a re-arm");
            }
            if (latched) {
                ++latched_ticks;
                if (fl->stopping == 0 && fl->cut == 0) {
                    v.add(k, "a fast-loop fault latched but no stop runs");
                }
                if (fast_stopping_before != 0 && out.stop_factor > fast_factor_before) {
                    v.add(k, "fast-loop stop: factor rose");
                }
                if (!(out.stop_factor > 0.0f) && out.drives_enabled != 0) {
                    v.add(k, "fast-loop stop: the ramp ended but the drives are on");
                }
            }
            if (out.drives_enabled == 0 && (std::fabs(vr) > 0.0f || std::fabs(vl) > 0.0f)) {
                v.add(k, "drives off but a voltage is applied");
            }
            if (out.drives_enabled != 0 && cmd_abs > 0.0f && out.stop_factor > 0.0f) {
                drove = true;
            }
            latched_core_before = fl->latched_core;
            latched_target_before = fl->latched_target;
            fast_factor_before = out.stop_factor;
            fast_stopping_before = fl->stopping;
        }
        if (drove) {
            ++drive_periods;
            if (beyond_ramp) {
                v.add(k, "drives " + std::to_string(quiet_s) + " s after the last accepted fix");
            }
        }

        // A deliberate re-arm now and then, as the operator sends it.
        if (a.chance(1.0 / 150.0)) {
            ++rearms;
            const nsnt_pose_t q = nsnt_estimator_pose(&task.estimator);
            const bool lost = !finite(q.theta_rad) || !finite(q.x_m) || !finite(q.y_m);
            if (lost || (nsnt_control_task_rearm(&task) != NSNT_OK && a.chance(0.3))) {
                // A finite but huge reading (3e38) overflows the estimate, which no
                // fix can bring back (every period is a sensor fault from then on),
                // and after a jump of the pose no fix passes the heading gate: a
                // re-arm is refused for good. The operator restarts the task, as
                // the robot's reset would.
                ++restarts;
                rearms_refused += lost ? 0 : 1;
                ASSERT_EQ(nsnt_control_task_init(&task, &cfg).status, NSNT_OK);
                ASSERT_EQ(nsnt_control_task_use_estimator(&task, &est, kTaskRampS).status, NSNT_OK);
                has_fix = false;
            } else if (task.stopping != 0) {
                ++rearms_refused;
            }
            nsnt_hal_host_rearm();
            task_stopping_before = task.stopping;
            task_factor_before = task.stopping != 0 ? task_factor_before : 1.0f;
            latched_core_before = latched_target_before = 0;
            fast_stopping_before = 0;
            fast_factor_before = 1.0f;
        }
    }
    std::printf("[ campaign ] seed 0x%llx: %ld control periods, %ld fast steps; %ld fault periods, %ld camera-silence "
                "stop periods, %ld fast ticks latched, %ld driving periods, %ld accepted fixes, %ld periods silent "
                "beyond the timeout, %ld excused after a clock step back, %ld re-arms (%ld refused by the task, %ld "
                "restarts); %ld violations\n",
                static_cast<unsigned long long>(kSeed), kPeriods, kPeriods * kTicksPerPeriod, fault_periods,
                stop_periods, latched_ticks, drive_periods, fixes, silent_beyond, blind_periods, rearms, rearms_refused,
                restarts, v.count());
    EXPECT_EQ(v.count(), 0) << v.text();
    // The campaign reached the states it is about (else it proves little).
    EXPECT_GT(drive_periods, kPeriods / 100);
    EXPECT_GT(stop_periods, 0);
    EXPECT_GT(latched_ticks, 0);
    EXPECT_GT(rearms, 0);
}

// The campaign's findings in firmware/, each reduced to its few periods. Each
// asserts the safe behaviour and is skipped until the firmware provides it.
class FaultCampaignFinding : public ::testing::Test {
protected:
    void SetUp() override {
        nsnt_hal_host_reset();
        const nsnt_wheel_pi_cfg_t pi = campaign_pi();
        ASSERT_EQ(nsnt_hal_host_configure_wheel_loops(&pi).status, NSNT_OK);
        ASSERT_EQ(nsnt_hal_host_set_stop_ramp(kFastRampS).status, NSNT_OK);
        const nsnt_controller_cfg_t cfg = campaign_cfg();
        ASSERT_EQ(nsnt_control_task_init(&task_, &cfg).status, NSNT_OK);
        const nsnt_estimator_cfg_t est = campaign_estimator();
        ASSERT_EQ(nsnt_control_task_use_estimator(&task_, &est, kTaskRampS).status, NSNT_OK);
    }

    // Runs one period at t_us: joints valid or not, a camera frame taken
    // age_us ago when age_us >= 0; returns |right| + |left| of the command.
    float period(bool joints_valid, std::int64_t age_us) {
        const std::uint32_t now = dsp_clock(t_us_, 0);
        nsnt_hal_host_set_time_us(now);
        const float beta[kTrailers] = {0.1f, -0.05f};
        nsnt_hal_host_set_joint_angles(beta, kTrailers, joints_valid ? 1 : 0);
        nsnt_hal_host_set_wheel_speeds(0.0f, 0.0f, 1);
        if (age_us >= 0) {
            const nsnt_pose_t z{0.05f, 0.02f, -0.03f};
            (void)nsnt_hal_host_push_camera_pose(&z, now - static_cast<std::uint32_t>(age_us));
        }
        (void)nsnt_control_task_step(&task_);
        t_us_ += kPeriodUs;
        float r = 0.0f, l = 0.0f;
        nsnt_hal_host_wheel_command(&r, &l);
        return std::fabs(r) + std::fabs(l);
    }

    // Runs seconds_s of periods with a fresh frame every fourth; returns the last command.
    float live(double seconds_s) {
        float cmd = 0.0f;
        for (long k = 0; k < static_cast<long>(seconds_s * 100.0); ++k) {
            cmd = period(true, k % 4 == 0 ? 40000 : -1);
        }
        return cmd;
    }

    nsnt_control_task_t task_{};
    std::int64_t t_us_ = 0;
};

TEST_F(FaultCampaignFinding, ReArmAfterLongSilenceIsRefused) {
    ASSERT_GT(live(1.0), 0.0f);
    for (long k = 0; k < 215000; ++k) { // 2150 s without a frame
        (void)period(true, -1);
    }
    ASSERT_EQ(task_.stopping, 1);
    EXPECT_EQ(nsnt_control_task_rearm(&task_), NSNT_ERR_CAMERA_SILENT);
    EXPECT_LT(period(true, -1), 1e-6f);
}

TEST_F(FaultCampaignFinding, SilenceNotHiddenBySensorFaults) {
    ASSERT_GT(live(1.0), 0.0f);
    for (int k = 0; k < 100; ++k) { // 1 s: joints invalid, no frame (timeout 0.3 s, ramp 0.2 s)
        EXPECT_LT(period(false, -1), 1e-6f);
    }
    EXPECT_LT(period(true, -1), 1e-6f) << "drives 1 s after the last fix";
}

TEST_F(FaultCampaignFinding, StaleFirstFixDoesNotDrive) {
    for (int k = 0; k < 200; ++k) {
        ASSERT_LT(period(true, -1), 1e-6f);
    }
    EXPECT_LT(period(true, 1000000), 1e-6f) << "a first fix taken 1 s ago";
}

} // namespace
