// The closed loop of one run in realistic mode (docs/realistic_mode.md): the
// firmware's control task, estimator and wheel PI loops, unchanged, behind the
// host HAL; the host simulates the vehicle (DrivenPlant: the kinematic chain
// driven by its wheel drives) and what its sensors report (Sensors: encoders +
// camera). Lockstep: the HAL clock is simulation time. Order within control
// period k (t_k = k T):
//   1. the HAL gets the joint angles measured at t_k and the wheel speeds
//      counted over [t_{k-1}, t_k]; camera frames delivered by t_k wait in its queue;
//   2. the control task runs (estimate, law, setpoints);
//   3. M = wheel_loop_hz / rate fast ticks: encoder speeds -> firmware PI ->
//      voltages -> drives -> chain; after each tick the camera takes what is
//      due and delivers what has arrived.
// Over the CAN link (can.enabled, the default), "delivers" means: the PC node
// sends the frame's two halves on the simulated bus, with its heartbeats and
// the operator's script; the bus runs to the tick and hands the DSP end
// (nsnt/hal_host_can.h) what has arrived; after step 2 the DSP end's
// telemetry and heartbeats go on the bus (docs/can.md, "The SIL on the bus").
#include "run_book.hpp"

#include "nsnt/sim/model/diff_drive.hpp"
#include "nsnt/sim/model/driven_plant.hpp"
#include "nsnt/sim/sensors/sensors.hpp"

extern "C" {
#include "nsnt/control_task.h"
#include "nsnt/hal_host.h"
#include "nsnt/hal_host_can.h"
}

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace nsnt::sim::detail {

namespace {

// Wheel speed above which the DSP end counts the vehicle as moving (no
// parameter writes) [rad/s]: the robot's threshold (robot_config.c).
constexpr float kMovingThresholdRadps = 0.5f;

// Tractor speed below which the vehicle counts as standing [m/s] and [rad/s]:
// a few percent of the paper's path speeds (~4 cm/s), above the limit cycle
// of a wheel loop that holds zero on quantised encoder speeds (~0.3 mm/s).
constexpr double kAtRestMps = 1e-3;
constexpr double kAtRestRadps = 1e-2;

// Returns the HAL clock for simulation time t_us (it wraps like the DSP's timer).
std::uint32_t hal_clock(std::int64_t t_us) {
    return static_cast<std::uint32_t>(static_cast<std::uint64_t>(t_us) & 0xFFFFFFFFu);
}

// Returns a float pose for the firmware.
nsnt_pose_t to_float(const Pose &p) {
    return nsnt_pose_t{static_cast<float>(p.theta_rad), static_cast<float>(p.x_m), static_cast<float>(p.y_m)};
}

// Running statistics of the estimation error and of the drives.
class RealisticAccumulator {
public:
    // Adds one period's estimate against the truth (only after the first fix).
    void add_estimate(const Pose &est, const Pose &truth) {
        const double pos_m = std::hypot(est.x_m - truth.x_m, est.y_m - truth.y_m);
        const double head_rad = std::fabs(wrap_pi(est.theta_rad - truth.theta_rad));
        ++stats_.estimate_periods;
        sum_pos2_ += pos_m * pos_m;
        sum_head2_ += head_rad * head_rad;
        stats_.estimate_position_max_m = std::max(stats_.estimate_position_max_m, pos_m);
        stats_.estimate_heading_max_rad = std::max(stats_.estimate_heading_max_rad, head_rad);
    }

    // Adds one fast tick's drive outputs.
    void add_tick(double i_right_A, double i_left_A) {
        // The firmware PI's own flag: its output was clipped at the supply.
        int16_t sat_right = 0, sat_left = 0;
        nsnt_hal_host_wheel_loop_saturated(&sat_right, &sat_left);
        saturated_ += sat_right + sat_left;
        outputs_ += 2;
        stats_.max_current_A = std::max({stats_.max_current_A, std::fabs(i_right_A), std::fabs(i_left_A)});
    }

    // Returns the statistics.
    RealisticStats &stats() { return stats_; }

    // Finishes the means.
    void finish() {
        if (stats_.estimate_periods > 0) {
            const double n = static_cast<double>(stats_.estimate_periods);
            stats_.estimate_position_rms_m = std::sqrt(sum_pos2_ / n);
            stats_.estimate_heading_rms_rad = std::sqrt(sum_head2_ / n);
        }
        stats_.saturation_fraction =
            outputs_ > 0 ? static_cast<double>(saturated_) / static_cast<double>(outputs_) : 0.0;
    }

private:
    RealisticStats stats_;
    double sum_pos2_ = 0.0, sum_head2_ = 0.0;
    long saturated_ = 0, outputs_ = 0;
};

// Plays the scenario's faults: into the loop and watches what the firmware
// makes of each (docs/scenarios.md, "faults:").
class FaultPlayer {
public:
    explicit FaultPlayer(const std::vector<FaultInjection> &faults) : held_rad_(faults.size()), raised_(faults.size()) {
        for (const FaultInjection &f : faults) {
            FaultReport r;
            r.fault = f;
            reports_.push_back(r);
        }
    }

    // Returns the bus configuration with the can_corruption faults as its corruption windows.
    static CanBusConfig bus_config(const CanBusConfig &bus, const std::vector<FaultInjection> &faults) {
        CanBusConfig out = bus;
        for (const FaultInjection &f : faults) {
            if (f.kind == FaultKind::can_corruption) {
                out.corruption_windows.push_back(CanCorruptionWindow{f.at_s, f.duration_s, f.rate});
            }
        }
        return out;
    }

    // Returns how far the DSP's clock is off simulation time at t_us [us]: the clock steps so far.
    std::int64_t clock_offset_us(std::int64_t t_us) {
        std::int64_t offset_us = 0;
        for (FaultReport &r : reports_) {
            if (r.fault.kind == FaultKind::clock_step && seconds(t_us) >= r.fault.at_s) {
                offset_us += r.fault.clock_step_us;
                mark_injected(r, t_us);
            }
        }
        return offset_us;
    }

    // Returns true when a camera frame delivered at t_us is withheld (camera_silent), counting it.
    bool camera_withheld(std::int64_t t_us) {
        for (FaultReport &r : reports_) {
            if (r.fault.kind == FaultKind::camera_silent && r.fault.active_at(seconds(t_us))) {
                mark_injected(r, t_us);
                ++r.camera_frames_withheld;
                return true;
            }
        }
        return false;
    }

    // Sets the wheel encoder faults of sensors that act at t_us.
    void apply_wheel_faults(std::int64_t t_us, Sensors &sensors) {
        std::optional<EncoderFault> right, left;
        for (FaultReport &r : reports_) {
            if (r.fault.kind == FaultKind::wheel_encoder && r.fault.active_at(seconds(t_us))) {
                mark_injected(r, t_us);
                (r.fault.wheel == WheelSide::right ? right : left) = r.fault.mode;
            }
        }
        sensors.set_wheel_fault(WheelSide::right, right);
        sensors.set_wheel_fault(WheelSide::left, left);
    }

    // Applies the joint encoder faults that act at t_us to the readings beta_rad.
    void apply_joint_faults(std::int64_t t_us, double *beta_rad) {
        for (std::size_t i = 0; i < reports_.size(); ++i) {
            FaultReport &r = reports_[i];
            if (r.fault.kind != FaultKind::joint_encoder || !r.fault.active_at(seconds(t_us))) {
                held_rad_[i].reset();
                continue;
            }
            mark_injected(r, t_us);
            double &beta = beta_rad[r.fault.joint];
            if (r.fault.mode == EncoderFault::invalid) {
                beta = std::nan("");
            } else {
                if (!held_rad_[i]) {
                    held_rad_[i] = beta;
                }
                beta = *held_rad_[i];
            }
        }
    }

    // Returns the target fault bits the robot's deadline monitor raises at t_us (task_overrun, once).
    std::uint16_t target_faults_due(std::int64_t t_us) {
        std::uint16_t bits = 0;
        for (std::size_t i = 0; i < reports_.size(); ++i) {
            FaultReport &r = reports_[i];
            if (r.fault.kind == FaultKind::task_overrun && raised_[i] == 0 && seconds(t_us) >= r.fault.at_s) {
                raised_[i] = 1;
                mark_injected(r, t_us);
                bits = static_cast<std::uint16_t>(bits | NSNT_TARGET_FAULT_TASK_OVERRUN);
            }
        }
        return bits;
    }

    // Marks every fault that has begun by t_us as injected (a tick's time).
    void note_time(std::int64_t t_us) {
        for (FaultReport &r : reports_) {
            if (seconds(t_us) >= r.fault.at_s) {
                mark_injected(r, t_us);
            }
        }
    }

    // Watches period t_s (sample s; at_rest: the true tractor stands) for every fault injected by then.
    void observe(double t_s, const PeriodSample &s, bool at_rest) {
        for (FaultReport &r : reports_) {
            if (r.injected_t_s < 0.0 || t_s < r.injected_t_s) {
                continue;
            }
            r.core_bits = static_cast<std::uint16_t>(r.core_bits | s.faults);
            r.target_bits = static_cast<std::uint16_t>(r.target_bits | s.target_faults);
            if (r.detected_t_s < 0.0 && (s.faults != 0u || s.target_faults != 0u || s.status != NSNT_OK)) {
                r.detected_t_s = t_s;
                r.detected_status = s.status;
            }
            if (r.at_rest_t_s < 0.0 && at_rest) {
                r.at_rest_t_s = t_s;
            }
        }
    }

    const std::vector<FaultReport> &reports() const { return reports_; }

private:
    static double seconds(std::int64_t t_us) { return static_cast<double>(t_us) * 1e-6; }

    static void mark_injected(FaultReport &r, std::int64_t t_us) {
        if (r.injected_t_s < 0.0) {
            r.injected_t_s = seconds(t_us);
        }
    }

    std::vector<FaultReport> reports_;
    std::vector<std::optional<double>> held_rad_; // joint_encoder stale: the reading it froze at, per fault
    std::vector<char> raised_;                    // task_overrun: 1 once raised, per fault
};

// The realistic closed loop; one instance per run, everything sized in the constructor.
class RealisticLoop {
public:
    RealisticLoop(const Scenario &scenario, std::uint64_t seed, std::ostream *can_log)
        : s_(scenario), driven_(scenario), sensors_(scenario, seed), n_(scenario.vehicle.size()),
          ticks_per_period_(static_cast<int>(std::lround(scenario.realistic.drives.wheel_loop_hz / scenario.rate_hz))),
          period_s_(1.0 / scenario.rate_hz), tick_s_(1.0 / scenario.realistic.drives.wheel_loop_hz),
          twists_(scenario.vehicle.size() + 1, Twist::Zero()), faults_(scenario.realistic.faults) {
        sample_.n_trailers = n_;
        sample_.realistic = true;
        if (scenario.realistic.can.enabled) {
            bus_ = std::make_unique<CanBus>(
                FaultPlayer::bus_config(scenario.realistic.can.bus, scenario.realistic.faults), seed);
            bus_->log_to(can_log);
            pc_ = std::make_unique<PcNode>(scenario.realistic.can);
        }
    }

    // Returns "" after setting up the firmware, the driven plant and the sensors, or why it failed.
    std::string start(nsnt_control_task_t &task, nsnt_core_t core, RunResult &result) {
        nsnt_hal_host_reset();
        const nsnt_controller_cfg_t cfg = controller_cfg(s_);
        result.init_check = nsnt_control_task_init(&task, &cfg);
        if (result.init_check.status != NSNT_OK) {
            return std::string("nsnt_control_task_init: ") + nsnt_status_str(result.init_check.status);
        }
        const nsnt_estimator_cfg_t est = estimator_cfg(s_);
        const nsnt_check_t est_check =
            nsnt_control_task_use_estimator(&task, &est, static_cast<float>(s_.realistic.estimator.stop_ramp_s));
        if (est_check.status != NSNT_OK) {
            return std::string("nsnt_control_task_use_estimator: ") + nsnt_status_str(est_check.status);
        }
        result.core = core;
        const nsnt_check_t core_check = nsnt_control_task_use_core(&task, core);
        if (core_check.status != NSNT_OK) {
            result.init_check = core_check;
            return std::string("nsnt_control_task_use_core: ") + nsnt_status_str(core_check.status);
        }
        if (nsnt_hal_host_use_core(core).status != NSNT_OK) {
            return "nsnt_hal_host_use_core: refused the core";
        }
        const nsnt_wheel_pi_cfg_t pi = wheel_pi_cfg(s_);
        if (nsnt_hal_host_configure_wheel_loops(&pi).status != NSNT_OK) {
            return "nsnt_hal_host_configure_wheel_loops: rejected the wheel loop gains";
        }
        // The fast loop's controlled stop takes as long as the task's.
        if (nsnt_hal_host_set_stop_ramp(static_cast<float>(s_.realistic.estimator.stop_ramp_s)).status != NSNT_OK) {
            return "nsnt_hal_host_set_stop_ramp: rejected estimator.stop_ramp";
        }
        if (bus_) {
            const nsnt_hal_host_can_cfg_t can = {
                static_cast<uint32_t>(std::llround(s_.realistic.can.heartbeat_timeout_s * 1e6)), kMovingThresholdRadps,
                static_cast<float>(period_s_)};
            nsnt_hal_host_can_enable(&can);
        }
        driven_.reset(s_.initial_beta_rad, initial_guidance_pose(s_));
        sensors_.reset(driven_);
        result.plant_step_s = tick_s_;
        // The first image is taken at t = 0, before the first period.
        after_tick(0);
        return "";
    }

    // Runs control period k (steps 1 and 2 of the file comment) and fills the sample.
    void control(nsnt_control_task_t &task, long k) {
        const std::int64_t t_us = time_us(k * ticks_per_period_);
        nsnt_hal_host_set_time_us(dsp_clock(t_us));
        const double *beta = driven_.plant().beta_rad();
        sensors_.read_joints(beta, sample_.beta_meas_rad.data());
        faults_.apply_joint_faults(t_us, sample_.beta_meas_rad.data());
        faults_.apply_wheel_faults(t_us, sensors_);
        for (std::size_t i = 0; i < n_; ++i) {
            beta_f_[i] = static_cast<float>(sample_.beta_meas_rad[i]);
        }
        nsnt_hal_host_set_joint_angles(beta_f_.data(), static_cast<uint16_t>(n_), 1);
        const WheelSpeeds w = k == 0 ? WheelSpeeds{} : sensors_.period_wheel_speeds(driven_, period_s_);
        nsnt_hal_host_set_wheel_speeds(static_cast<float>(w.right_radps), static_cast<float>(w.left_radps), 1);

        nsnt_control_task_step(&task);
        if (bus_) {
            nsnt_hal_host_can_after_step(&task);
            nsnt_can_frame_t f;
            while (nsnt_hal_host_can_take_tx(&f) != 0) {
                bus_->send(CanNode::dsp, f, t_us);
            }
        }
        fill_sample(task.telemetry, k, beta, w);
    }

    // Runs the fast ticks of period k (step 3).
    void fast_ticks(long k, RealisticAccumulator &acc) {
        for (int j = 0; j < ticks_per_period_; ++j) {
            const std::int64_t t_us = time_us(k * ticks_per_period_ + j);
            faults_.apply_wheel_faults(t_us, sensors_);
            const WheelSpeeds m = sensors_.fast_wheel_speeds(driven_, tick_s_);
            float v_right_V = 0.0f, v_left_V = 0.0f;
            nsnt_hal_host_set_time_us(dsp_clock(t_us));
            const std::uint16_t overrun = faults_.target_faults_due(t_us);
            if (overrun != 0u) {
                nsnt_hal_host_raise_target_fault(overrun);
            }
            nsnt_hal_host_set_drive_limits(static_cast<int16_t>(driven_.right().motor().limit_sign()),
                                           static_cast<int16_t>(driven_.left().motor().limit_sign()));
            nsnt_hal_host_fast_step(static_cast<float>(m.right_radps), static_cast<float>(m.left_radps), &v_right_V,
                                    &v_left_V);
            voltage_right_V_ = v_right_V;
            voltage_left_V_ = v_left_V;
            driven_.step(voltage_right_V_, voltage_left_V_, tick_s_);
            acc.add_tick(driven_.right().current_A(), driven_.left().current_A());
            after_tick(k * ticks_per_period_ + j + 1);
        }
        // The sample reports the drive outputs at the end of its period.
        sample_.voltage_right_V = voltage_right_V_;
        sample_.voltage_left_V = voltage_left_V_;
        sample_.current_right_A = driven_.right().current_A();
        sample_.current_left_A = driven_.left().current_A();
    }

    // Returns the sample of the last control period.
    PeriodSample &sample() { return sample_; }
    FaultPlayer &faults() { return faults_; }
    const DrivenPlant &driven() const { return driven_; }
    const Sensors &sensors() const { return sensors_; }

    // Returns what the CAN link did (enabled = false without it).
    CanRunStats can_stats() const {
        CanRunStats c;
        if (!bus_) {
            return c;
        }
        c.enabled = true;
        c.bus = bus_->stats();
        c.pc = pc_->stats();
        const nsnt_hal_host_can_stats_t d = nsnt_hal_host_can_stats();
        c.dsp_received = d.frames_received;
        c.dsp_decoded = d.frames_accepted;
        c.dsp_sent = d.frames_sent;
        c.dsp_tx_dropped = d.tx_dropped;
        const nsnt_can_link_t *link = nsnt_hal_host_can_link();
        // Keys for summary.json, in the order of nsnt_can_link_refusal_t.
        static const char *const kRefusalKeys[] = {
            "crc",         "counter_repeat",    "counter_stale",    "range",          "dlc",        "format",
            "not_for_dsp", "unknown_parameter", "parameter_bounds", "not_standstill", "queue_full", "camera_unpaired"};
        static_assert(sizeof kRefusalKeys / sizeof kRefusalKeys[0] == NSNT_CAN_LINK_REFUSAL_COUNT,
                      "a key per refusal reason");
        for (int r = 0; r < NSNT_CAN_LINK_REFUSAL_COUNT; ++r) {
            c.dsp_refused.emplace_back(kRefusalKeys[r], link->refused[r]);
        }
        return c;
    }

private:
    // Returns simulation time of fast tick index f [us].
    std::int64_t time_us(long f) const {
        return static_cast<std::int64_t>(
            std::llround(static_cast<double>(f) * 1e6 / s_.realistic.drives.wheel_loop_hz));
    }

    // Returns the DSP's HAL clock at simulation time t_us: its clock steps (faults:) added.
    std::uint32_t dsp_clock(std::int64_t t_us) { return hal_clock(t_us + faults_.clock_offset_us(t_us)); }

    // The camera takes what is due at tick f and hands over what has arrived.
    void after_tick(long f) {
        const std::int64_t t_us = time_us(f);
        sensors_.camera().capture(t_us, driven_.plant().guidance_pose());
        CameraFrame frame;
        while (sensors_.camera().pop_delivered(t_us, frame)) {
            if (faults_.camera_withheld(t_us)) {
                continue;
            }
            if (bus_) {
                // The pose at the DBC's resolution, as the frame carries it;
                // the sample takes it when the DSP end has paired its halves.
                if (pc_->send_camera(frame, *bus_, &frame.pose)) {
                    on_bus_.push_back(frame);
                }
                continue;
            }
            const nsnt_pose_t z = to_float(frame.pose);
            nsnt_hal_host_push_camera_pose(&z, hal_clock(frame.capture_us));
            ++frames_since_control_;
            last_frame_ = frame;
        }
        faults_.note_time(t_us);
        if (bus_) {
            pc_->tick(t_us, *bus_);
            bus_->run_until(t_us, [this](CanNode to, const nsnt_can_frame_t &f, std::int64_t arrival_us) {
                if (to == CanNode::dsp) {
                    dsp_receive(f, arrival_us);
                } else {
                    pc_->receive(f, arrival_us);
                }
            });
        }
    }

    // Hands frame f to the DSP end; when it completes a camera pose, that
    // frame is the sample's last (frames lost on the way are passed over).
    void dsp_receive(const nsnt_can_frame_t &f, std::int64_t arrival_us) {
        const nsnt_can_link_t *link = nsnt_hal_host_can_link();
        const std::uint16_t before = link->camera_count;
        (void)nsnt_hal_host_can_receive(&f, dsp_clock(arrival_us));
        if (link->camera_count <= before) {
            return;
        }
        const std::uint32_t capture_us =
            link->camera[(link->camera_head + link->camera_count - 1u) % NSNT_CAN_LINK_CAMERA_QUEUE].capture_us;
        while (!on_bus_.empty()) {
            const CameraFrame sent = on_bus_.front();
            on_bus_.pop_front();
            if (hal_clock(sent.capture_us) == capture_us) {
                ++frames_since_control_;
                last_frame_ = sent;
                break;
            }
        }
    }

    // Fills the sample of period k: truth, firmware telemetry, measurements.
    void fill_sample(const nsnt_telemetry_t &tm, long k, const double *beta, const WheelSpeeds &w) {
        PeriodSample &s = sample_;
        // The command as in ideal mode: what the setpoints ask of the tractor;
        // the jackknife test on what the wheels really do.
        (void)fill_common_sample(s, k, static_cast<double>(k) * period_s_, tm, driven_.plant().guidance_pose(), beta,
                                 n_, s_.tractor);
        fill_articulation(s, driven_.plant(), driven_.tractor_twist(), twists_.data(), s_.model);

        s.q_N_est = Pose{tm.q_N.theta_rad, tm.q_N.x_m, tm.q_N.y_m};
        s.wheel_meas_right_radps = w.right_radps;
        s.wheel_meas_left_radps = w.left_radps;
        s.wheel_true_right_radps = driven_.right().wheel_speed_radps();
        s.wheel_true_left_radps = driven_.left().wheel_speed_radps();
        s.camera_samples = frames_since_control_;
        frames_since_control_ = 0;
        s.camera_pose = last_frame_.pose;
        s.camera_capture_t_s = static_cast<double>(last_frame_.capture_us) * 1e-6;
        s.camera_outlier = last_frame_.outlier;
        // The fast loop's state at t_k, before this period's ticks.
        const nsnt_fast_loop_out_t fast = nsnt_hal_host_fast_output();
        s.target_faults = nsnt_hal_host_fast_loop()->latched_target;
        s.drive_factor = fast.drives_enabled ? static_cast<double>(fast.stop_factor) : 0.0;
    }

    const Scenario &s_;
    DrivenPlant driven_;
    Sensors sensors_;
    std::size_t n_;
    int ticks_per_period_;
    double period_s_, tick_s_;
    std::vector<Twist> twists_;
    std::array<float, NSNT_MAX_TRAILERS> beta_f_{};
    PeriodSample sample_;
    double voltage_right_V_ = 0.0, voltage_left_V_ = 0.0;
    int frames_since_control_ = 0;
    CameraFrame last_frame_;
    std::unique_ptr<CanBus> bus_; // the CAN link; null when can.enabled is false
    std::unique_ptr<PcNode> pc_;
    std::deque<CameraFrame> on_bus_; // camera frames sent, not yet paired by the DSP end
    FaultPlayer faults_;
};

// Writes the verdict of a run that the camera's silence stopped.
void explain_stop(const Scenario &s, RunResult &r) {
    const RealisticStats &st = r.realistic;
    char text[320];
    std::snprintf(text, sizeof text,
                  "stopped: camera silent (no accepted fix for %.3g s) at t = %.6g s, controlled stop over %.3g s; "
                  "%s (final tractor speed %.2g m/s)",
                  s.realistic.estimator.silence_timeout_s, st.camera_silent_t_s, s.realistic.estimator.stop_ramp_s,
                  st.stopped_t_s >= 0.0 ? "the vehicle stands" : "the vehicle had not come to rest",
                  st.final_tractor_speed_mps);
    r.metrics.verdict = Verdict::poor;
    r.metrics.verdict_reason = text;
}

} // namespace

RunResult run_realistic(const Scenario &scenario, const RunOptions &options) {
    RunResult result;
    result.mode = Mode::realistic;
    const std::uint64_t seed = scenario.realistic.sensors.seed;
    const long K = period_count(scenario);
    nsnt_control_task_t task{};
    RealisticLoop loop(scenario, seed, options.can_log);
    const std::string failure = loop.start(task, options.core, result);
    if (!failure.empty()) {
        result.stop_reason = failure;
        result.realistic.seed = seed;
        return result;
    }

    RunBook book(scenario, options, result);
    RealisticAccumulator acc;
    result.completed = true;
    for (long k = 0; k < K; ++k) {
        const double t_s = static_cast<double>(k) / scenario.rate_hz;
        if (options.pacer != nullptr) {
            options.pacer->pace(t_s);
        }
        loop.control(task, k);
        loop.fast_ticks(k, acc);
        const PeriodSample &s = loop.sample();
        RealisticStats &st = acc.stats();
        if (s.camera_accepted > 0) {
            if (st.first_fix_t_s < 0.0) {
                st.first_fix_t_s = t_s;
            }
            acc.add_estimate(s.q_N_est, s.q_N);
        }
        if ((s.faults & NSNT_FAULT_CAMERA_SILENT) != 0u && !st.camera_silent) {
            st.camera_silent = true;
            st.camera_silent_t_s = t_s;
        }
        // At rest: the true wheels at t_k (s.wheel_true_*), before this period's ticks.
        const Twist u0_true = twist_from_wheels(scenario.tractor.wheel_radius_m, scenario.tractor.track_width_m,
                                                s.wheel_true_right_radps, s.wheel_true_left_radps);
        const bool at_rest = std::fabs(u0_true(1)) < kAtRestMps && std::fabs(u0_true(0)) < kAtRestRadps;
        if (st.camera_silent && st.stopped_t_s < 0.0 && at_rest) {
            st.stopped_t_s = t_s;
        }
        loop.faults().observe(t_s, s, at_rest);
        book.record(k, t_s, s);

        if (book.stopped_diverged(loop.driven().plant(), t_s)) {
            break;
        }
    }
    book.finish();
    acc.finish();
    result.realistic = acc.stats();
    result.realistic.seed = seed;
    result.realistic.camera = loop.sensors().camera().stats();
    result.realistic.camera_accepted = task.telemetry.camera_accepted;
    result.realistic.camera_rejected = task.telemetry.camera_rejected;
    result.realistic.camera_reacquired = task.telemetry.camera_reacquired;
    result.realistic.can = loop.can_stats();
    result.realistic.faults = loop.faults().reports();
    const Twist u0_end = loop.driven().tractor_twist();
    result.realistic.final_tractor_speed_mps = std::fabs(u0_end(1));
    result.realistic.final_tractor_omega_radps = std::fabs(u0_end(0));
    if (options.pacer != nullptr) {
        result.realistic.pacer_late_periods = options.pacer->late_periods();
        result.realistic.pacer_overruns = options.pacer->overruns();
    }
    if (result.completed && result.realistic.camera_silent) {
        explain_stop(scenario, result);
    }
    return result;
}

} // namespace nsnt::sim::detail
