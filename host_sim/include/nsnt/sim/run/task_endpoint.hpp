// nsnt/sim/run/task_endpoint.hpp - where the firmware's 100 Hz control task
// runs for a closed loop: in this process through the host HAL, or on the
// emulated Cortex-M4F under QEMU (processor in the loop, docs/pil.md). The
// runner hands it one period's readings and gets the period's command and
// telemetry back, the same for both.
#pragma once

extern "C" {
#include "nsnt/controller.h"
#include "nsnt/fixed/core.h"
#include "nsnt/telemetry.h"
}

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

namespace nsnt::sim {

// One period's readings as the HAL reports them (all valid).
struct TaskInputs {
    std::uint32_t time_us = 0;       // HAL clock
    const float *beta_rad = nullptr; // n_beta joint angles
    std::uint16_t n_beta = 0;
    nsnt_pose_t q_N{};              // guidance pose
    float wheel_right_radps = 0.0f; // measured wheel speeds
    float wheel_left_radps = 0.0f;
};

// One period's results.
struct TaskOutputs {
    nsnt_status_t status = NSNT_OK;   // of nsnt_control_task_step
    float command_right_radps = 0.0f; // the wheel command the task wrote to the HAL
    float command_left_radps = 0.0f;
    nsnt_telemetry_t telemetry{}; // the task's record of the period
};

// What set-up returned: the check, and which call made it ("" when OK).
struct TaskSetup {
    nsnt_check_t check{};
    std::string stage; // e.g. "nsnt_control_task_init"
};

// A link failure of the processor in the loop: a bad or missing frame,
// QEMU gone, a timeout. what() names what was wrong.
class PilError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The task, wherever it runs.
class TaskEndpoint {
public:
    virtual ~TaskEndpoint() = default;
    // Sets the task up with cfg on the numeric core; throws PilError.
    virtual TaskSetup init(const nsnt_controller_cfg_t &cfg, nsnt_core_t core) = 0;
    // Runs one period; throws PilError.
    virtual void step(const TaskInputs &inputs, TaskOutputs &outputs) = 0;
};

// Returns the task in this process on the host HAL (which it resets).
std::unique_ptr<TaskEndpoint> make_in_process_task();

// Where the processor in the loop comes from (nsnt-sim --pil m4f).
struct PilOptions {
    std::string image;  // nsnt_pil_m4f.elf
    std::string plugin; // libnsnt_insn_count.so; "" counts no instructions
    std::string qemu = "qemu-system-arm";
    std::string machine = "mps2-an386";
    double timeout_s = 10.0; // the longest wait for one answer of the target [s]
};

// What a PIL run measured.
struct PilStats {
    bool enabled = false;
    std::string target = "m4f";
    std::string machine;
    std::string image;
    long periods = 0; // OUTPUTS frames received
    bool instructions_counted = false;
    long counted_periods = 0;       // periods the plugin counted
    double instructions_mean = 0.0; // per period, between the markers
    std::uint64_t instructions_max = 0;
    std::uint64_t instructions_min = 0;
    double round_trip_mean_s = 0.0; // wall time of one INPUTS-OUTPUTS exchange
    double round_trip_max_s = 0.0;
    std::string error; // the link failure that ended the run, "" when none
};

// Returns the task on the emulated MCU: starts QEMU with options.image (and
// the instruction-count plugin) at once; stats is filled as the run goes and
// completed (instructions) when the endpoint is destroyed, which ends QEMU.
// Throws PilError when QEMU cannot be started.
std::unique_ptr<TaskEndpoint> make_pil_task(const PilOptions &options, PilStats &stats);

} // namespace nsnt::sim
