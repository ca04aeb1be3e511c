// nsnt/sim/run/runner.hpp - one software-in-the-loop run: the firmware's control
// task (through the host HAL) closing the loop around the exact plant.
//
// Ideal mode: the true beta and q_N are the measurements, the wheel loops
// realise the command exactly, and the command is held over each period.
// Realistic mode (docs/realistic_mode.md): wheel drives under the firmware's PI loops,
// encoders, a camera, and the firmware's own pose estimator; the controller
// never sees the true state.
#pragma once

#include "nsnt/sim/can/bus.hpp"
#include "nsnt/sim/can/pc_node.hpp"
#include "nsnt/sim/run/metrics.hpp"
#include "nsnt/sim/run/pacer.hpp"
#include "nsnt/sim/run/sample.hpp"
#include "nsnt/sim/run/task_endpoint.hpp"
#include "nsnt/sim/scenario.hpp"
#include "nsnt/sim/sensors/camera.hpp"

extern "C" {
#include "nsnt/status.h"
extern "C" {
#include "nsnt/fixed/core.h"
}
}

#include <cstdint>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace nsnt::sim {

// What a progress callback is told.
struct Progress {
    double t_s = 0.0;              // simulated time reached [s]
    double duration_s = 0.0;       // simulated time of the whole run [s]
    double e_pos_m = 0.0;          // current position error [m]
    double real_time_factor = 0.0; // simulated / wall time so far
};

enum class Mode {
    ideal,
    realistic
};

// Returns "ideal" or "realistic".
const char *mode_name(Mode mode);

// Returns "float" or "fixed", the --core value and summary.json's "core".
const char *core_name(nsnt_core_t core);

struct RunOptions {
    // Ideal unless set: the exact-state loop, which needs none of the
    // realistic sections. nsnt-sim defaults to realistic (--ideal selects ideal).
    Mode mode = Mode::ideal;
    // The firmware's numeric core (--core): its control task and, in
    // realistic mode, its wheel loops.
    nsnt_core_t core = NSNT_CORE_FLOAT;
    // Paces every control period to the wall clock (--realtime); not owned; may be null.
    Pacer *pacer = nullptr;
    // Also return every period in RunResult::samples (reserved up front).
    bool keep_samples = false;
    // Called every period (e.g. the trace writer); not owned; may be null.
    PeriodObserver *observer = nullptr;
    // Called about every progress_interval_s of wall time; may be empty.
    std::function<void(const Progress &)> progress;
    double progress_interval_s = 0.25;
    // Realistic mode over the CAN link: every frame on the simulated bus in
    // candump's log format (--can-log); not owned; may be null.
    std::ostream *can_log = nullptr;
    // Runs the control task on the emulated MCU instead of in this process
    // (--pil m4f; ideal mode only, docs/pil.md); not owned; may be null.
    const PilOptions *pil = nullptr;
};

// What the CAN link of a realistic run did (can.enabled).
struct CanRunStats {
    bool enabled = false;
    CanBusStats bus;
    PcNodeStats pc;
    // The DSP end: frames handed in and decoded, and the link's refusals by reason.
    long dsp_received = 0, dsp_decoded = 0, dsp_sent = 0, dsp_tx_dropped = 0;
    std::vector<std::pair<std::string, long>> dsp_refused; // by nsnt_can_link_refusal_t: key, count
};

// What became of one entry of faults: (realistic mode). Times are control
// periods t_k = k / rate, -1 when it did not happen.
struct FaultReport {
    FaultInjection fault;          // as the scenario gave it
    double injected_t_s = -1.0;    // when it first acted (the first tick at or after fault.at_s) [s]
    double detected_t_s = -1.0;    // first period from then on with a fault bit (core or target) or a non-OK status [s]
    double at_rest_t_s = -1.0;     // first period from then on with the true tractor at rest [s]
    std::uint16_t core_bits = 0;   // NSNT_FAULT_* of the periods from the injection on, ORed
    std::uint16_t target_bits = 0; // NSNT_TARGET_FAULT_* latched in the fast loop over those periods, ORed
    int detected_status = 0;       // nsnt_status_t of the detecting period
    long camera_frames_withheld = 0; // camera_silent: frames that did not reach the DSP
};

// What the realistic mode adds to a run's results.
struct RealisticStats {
    std::uint64_t seed = 0;               // the seed the sensors ran with
    double first_fix_t_s = -1.0;          // first period with a camera fix (-1: none)
    long estimate_periods = 0;            // periods from the first fix on
    double estimate_position_rms_m = 0.0; // |p_N_est - p_N| from the first fix on
    double estimate_position_max_m = 0.0;
    double estimate_heading_rms_rad = 0.0; // |wrap(theta_N_est - theta_N)|
    double estimate_heading_max_rad = 0.0;
    CameraStats camera;                // what the camera model generated
    std::uint32_t camera_accepted = 0; // firmware counters at the end
    std::uint32_t camera_rejected = 0;
    std::uint32_t camera_reacquired = 0;    // restarts of the estimate from agreeing gated-out samples
    double max_current_A = 0.0;             // largest |motor current| at a fast tick
    double saturation_fraction = 0.0;       // share of wheel PI outputs at the supply voltage
    bool camera_silent = false;             // NSNT_FAULT_CAMERA_SILENT was raised
    double camera_silent_t_s = -1.0;        // first period with it
    double stopped_t_s = -1.0;              // first period after it with the true tractor at rest
    double final_tractor_speed_mps = 0.0;   // |true v_0| at the end
    double final_tractor_omega_radps = 0.0; // |true omega_0| at the end
    long pacer_late_periods = 0;            // --realtime: periods that started late
    long pacer_overruns = 0;
    CanRunStats can;
    std::vector<FaultReport> faults; // one per entry of faults:, in its order
};

struct RunResult {
    Mode mode = Mode::ideal;
    nsnt_core_t core = NSNT_CORE_FLOAT; // the numeric core the firmware ran
    bool completed = false;             // every period ran (false: init failed or the plant diverged)
    std::string stop_reason;            // why not, when !completed
    nsnt_check_t init_check{};          // what nsnt_control_task_init returned
    long periods = 0;                   // periods simulated
    double plant_step_s = 0.0;          // RK4 step [s]
    Metrics metrics;
    double wall_time_s = 0.0;
    double real_time_factor = 0.0;     // simulated time / wall time
    std::vector<PeriodSample> samples; // every period when RunOptions::keep_samples
    RealisticStats realistic;          // realistic mode only
    PilStats pil;                      // RunOptions::pil only
};

// Returns the guidance pose at t = 0: the firmware reference q_Nr(0) plus the offset.
Pose initial_guidance_pose(const Scenario &scenario);

// Runs scenario for period_count(scenario) periods in options.mode and returns its metrics.
// Uses the process-wide host HAL (it is reset first): one run at a time.
RunResult run(const Scenario &scenario, const RunOptions &options = {});

} // namespace nsnt::sim
