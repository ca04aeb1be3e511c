// The control task in this process on the host HAL (nsnt/sim/run/task_endpoint.hpp).
#include "nsnt/sim/run/task_endpoint.hpp"

extern "C" {
#include "nsnt/control_task.h"
#include "nsnt/hal_host.h"
}

namespace nsnt::sim {

namespace {

class InProcessTask final : public TaskEndpoint {
public:
    TaskSetup init(const nsnt_controller_cfg_t &cfg, nsnt_core_t core) override {
        nsnt_hal_host_reset();
        TaskSetup setup;
        setup.check = nsnt_control_task_init(&task_, &cfg);
        if (setup.check.status != NSNT_OK) {
            setup.stage = "nsnt_control_task_init";
            return setup;
        }
        setup.check = nsnt_control_task_use_core(&task_, core);
        if (setup.check.status != NSNT_OK) {
            setup.stage = "nsnt_control_task_use_core";
        }
        return setup;
    }

    void step(const TaskInputs &in, TaskOutputs &out) override {
        nsnt_hal_host_set_time_us(in.time_us);
        nsnt_hal_host_set_joint_angles(in.beta_rad, in.n_beta, 1);
        nsnt_hal_host_set_guidance_pose(&in.q_N, 1);
        nsnt_hal_host_set_wheel_speeds(in.wheel_right_radps, in.wheel_left_radps, 1);
        out.status = nsnt_control_task_step(&task_);
        nsnt_hal_host_wheel_command(&out.command_right_radps, &out.command_left_radps);
        out.telemetry = task_.telemetry;
    }

private:
    nsnt_control_task_t task_{};
};

} // namespace

std::unique_ptr<TaskEndpoint> make_in_process_task() {
    return std::make_unique<InProcessTask>();
}

} // namespace nsnt::sim
