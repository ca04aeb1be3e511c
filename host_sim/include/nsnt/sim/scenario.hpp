// nsnt/sim/scenario.hpp - what one simulation run is: the true vehicle, the
// controller's configuration and model of it (eq. 29), the guidance reference,
// the initial state and the metric window. docs/scenarios.md describes the file.
#pragma once

#include "nsnt/sim/model/chain.hpp"
#include "nsnt/sim/realistic_config.hpp"
#include "nsnt/sim/run/metrics.hpp"

extern "C" {
#include "nsnt/controller.h"
#include "nsnt/pose_estimator.h"
#include "nsnt/wheel_pi.h"
}

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace nsnt::sim {

// The tractor's drive geometry. The paper gives no wheel radius or track
// width: the defaults are assumptions (docs/scenarios.md).
struct Tractor {
    double wheel_radius_m = 0.05;        // r [m], > 0
    double track_width_m = 0.3;          // b [m], > 0
    double max_wheel_speed_radps = 10.0; // omega_m [rad/s], >= 0; 0 disables scaling (paper: 10)
};

struct SamsonGains {
    double k0_pm2 = 90.0; // k0 [1/m^2], > 0 (paper: 90)
    double xi = 1.0;      // xi [-], > 0 (paper: 1.0)
};

struct KanayamaGains {
    double kx_ps = 0.5;      // [1/s], > 0 (docs/scenarios.md: how these were chosen)
    double ky_pm2 = 200.0;   // [1/m^2], > 0
    double ktheta_pm = 28.0; // [1/m], > 0; about 2 sqrt(ky): critically damped lateral loop
};

struct OuterLoop {
    nsnt_law_t law = NSNT_LAW_SAMSON;
    SamsonGains samson;
    KanayamaGains kanayama;
};

struct LissajousRef {
    double ax_m = 0.0, ay_m = 0.0;         // amplitudes [m]
    double wx_radps = 0.0, wy_radps = 0.0; // angular frequencies [rad/s]
    double px_rad = 0.0, py_rad = 0.0;     // phases [rad]
    double cx_m = 0.0, cy_m = 0.0;         // centre [m]
};

struct LineRef {
    double x0_m = 0.0, y0_m = 0.0; // position at t = 0 [m]
    double heading_rad = 0.0;      // direction of travel of the path [rad]
    double speed_mps = 0.0;        // path speed [m/s], > 0
};

struct Reference {
    nsnt_ref_kind_t kind = NSNT_REF_LISSAJOUS;
    nsnt_direction_t direction = NSNT_DIR_FORWARD;
    LissajousRef lissajous;
    LineRef line;
};

// Limits the parser enforces so that every run has a countable, castable
// number of periods (docs/scenarios.md): 1 <= round(duration * rate_hz) <= kMaxPeriods.
inline constexpr double kMinRateHz = 1.0;     // controller.rate_hz lower bound [Hz]
inline constexpr double kMaxRateHz = 10000.0; // controller.rate_hz upper bound [Hz]
inline constexpr double kMaxPeriods = 1e9;    // control periods per run (also bounds the C2 scan)

struct Scenario {
    std::string name;
    std::string file;        // where it was read from (for messages and the summary)
    double duration_s = 0.0; // simulated time [s], > 0
    Chain vehicle;           // the true chain
    Tractor tractor;
    double rate_hz = 100.0; // control rate [Hz], in [kMinRateHz, kMaxRateHz]
    OuterLoop outer_loop;
    Chain model; // the controller's belief (eq. 29); a copy of vehicle by default
    Reference reference;
    std::vector<double> initial_beta_rad; // beta(0) [rad], N entries
    Pose pose_offset;                     // q_N(0) - q_Nr(0) [rad, m, m]
    double steady_from_s = 0.0;           // start of the "after the transient" window [s]
    VerdictThresholds verdict;            // metrics.verdict: the verdict's position thresholds
    RealisticConfig realistic;            // wheel drives, sensors, wheel loops, estimator (realistic mode)
    std::vector<std::string> warnings;    // assumption warnings (A2, S-P condition), kept for the summary
};

// Why a scenario was rejected: "file:line: key: message".
struct ScenarioError {
    std::string file;
    int line = 0;    // 1-based; 0 when no line applies (e.g. a command-line override)
    std::string key; // key path, e.g. "vehicle.trailers[2].Lh"; empty for the whole file
    std::string message;

    // Returns the error as one line: "file:line: key: message".
    std::string str() const;
};

// The outcome of reading a scenario: a scenario, or the first error found.
struct ParseResult {
    std::optional<Scenario> scenario;
    ScenarioError error;

    // Returns true when a scenario was read.
    bool ok() const { return scenario.has_value(); }
};

struct ParseOptions {
    // Replaces the file's duration before any check that depends on it (--duration).
    std::optional<double> duration_override_s;
    // Replaces sensors.seed, the seed of the sensor noise (--seed).
    std::optional<std::uint64_t> seed_override;
};

// Returns the scenario in yaml_text (file names it in messages), or the first error.
// Never throws for bad input.
ParseResult parse_scenario(const std::string &yaml_text, const std::string &file, const ParseOptions &options = {});

// The largest scenario file load_scenario reads [bytes]: the paper's files are
// under 2 kB and a twenty-trailer scenario with long operator and fault lists
// stays under 100 kB; yaml-cpp holds the whole tree in memory at tens of bytes
// per input byte, so the limit keeps a wrong file (a log, /dev/zero) from
// taking gigabytes.
inline constexpr std::size_t kMaxScenarioBytes = 1024 * 1024;

// Returns the scenario read from path, or the first error: an unreadable file,
// one that is not a regular file (a directory, a FIFO, a device) or one larger
// than kMaxScenarioBytes included.
ParseResult load_scenario(const std::string &path, const ParseOptions &options = {});

// Returns the firmware chain struct for a chain (float, as the controller sees it).
nsnt_chain_t to_nsnt_chain(const Chain &chain);

// Returns the firmware reference configuration of the scenario.
nsnt_ref_cfg_t to_nsnt_ref(const Reference &reference);

// Returns the controller configuration the scenario gives the control task.
nsnt_controller_cfg_t controller_cfg(const Scenario &scenario);

// Returns the pose estimator's configuration (realistic mode): the predictor's
// geometry is controller.estimator.trailers, else the TRUE vehicle.
nsnt_estimator_cfg_t estimator_cfg(const Scenario &scenario);

// Returns the wheel PI configuration: the gains of controller.wheel_loop, the
// supply voltage as the output limit, one fast-loop tick as the period.
nsnt_wheel_pi_cfg_t wheel_pi_cfg(const Scenario &scenario);

// Returns the number of control periods K = round(duration * rate); a parsed
// scenario has 1 <= K <= kMaxPeriods.
long period_count(const Scenario &scenario);

// Returns the steady window the verdict judges, from steady_from to the end of
// the run (duration), with the scenario's thresholds.
VerdictWindow verdict_window(const Scenario &scenario);

} // namespace nsnt::sim
