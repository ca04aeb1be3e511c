// The PC's end of the CAN link in the SIL (nsnt/sim/can/pc_node.hpp).
#include "nsnt/sim/can/pc_node.hpp"

#include "nsnt/sim/model/angles.hpp"

extern "C" {
#include "nsnt/can/link.h"
}

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace nsnt::sim {

namespace {

// Returns the DSP's 32-bit microsecond clock at simulation time t_us (lockstep, it wraps).
std::int64_t dsp_clock(std::int64_t t_us) {
    return static_cast<std::int64_t>(static_cast<std::uint64_t>(t_us) & 0xFFFFFFFFu);
}

// Returns the operator_command.command value of c (docs/can.md).
std::int64_t command_code(OperatorCommand c) {
    switch (c) {
    case OperatorCommand::arm:
        return 1;
    case OperatorCommand::start:
        return 2;
    case OperatorCommand::stop:
        return 3;
    case OperatorCommand::emergency_stop:
        return 4;
    case OperatorCommand::rearm:
        return 5;
    case OperatorCommand::parameter:
        break;
    }
    return 0;
}

} // namespace

nsnt_can_values_t can_values(std::uint16_t mi) {
    nsnt_can_values_t v{};
    v.message = mi;
    return v;
}

PcNode::PcNode(const CanConfig &cfg)
    : script_(cfg.operator_script),
      heartbeat_period_us_(static_cast<std::int64_t>(nsnt_can_messages[NSNT_CAN_MSG_HEARTBEAT_PC].period_ms) * 1000) {
    std::stable_sort(script_.begin(), script_.end(),
                     [](const OperatorAction &a, const OperatorAction &b) { return a.at_s < b.at_s; });
    nsnt_can_rx_state_init(&rx_);
}

bool PcNode::set(nsnt_can_values_t &v, std::uint16_t signal, double physical) const {
    int64_t raw = 0;
    const nsnt_can_signal_t *s = &nsnt_can_messages[v.message].signals[signal];
    if (nsnt_can_from_phys(s, static_cast<float>(physical), &raw) != NSNT_CAN_OK) {
        return false;
    }
    v.raw[signal] = raw;
    return true;
}

bool PcNode::send(nsnt_can_values_t &v, CanBus &bus, std::int64_t ready_us) {
    v.raw[NSNT_CAN_SIG_COUNTER] = tx_counter_[v.message];
    nsnt_can_frame_t f{};
    if (nsnt_can_encode(&v, &f).error != NSNT_CAN_OK) {
        return false;
    }
    tx_counter_[v.message] = static_cast<std::uint16_t>((tx_counter_[v.message] + 1u) % NSNT_CAN_COUNTER_MODULO);
    bus.send(CanNode::pc, f, ready_us);
    return true;
}

bool PcNode::send_camera(const CameraFrame &frame, CanBus &bus, Pose *on_wire) {
    // The two halves go out with the same counter, so the DSP can pair them:
    // both messages' counters move together.
    nsnt_can_values_t pose = can_values(NSNT_CAN_MSG_CAMERA_POSE);
    nsnt_can_values_t time = can_values(NSNT_CAN_MSG_CAMERA_POSE_TIME);
    const bool encodable = set(pose, NSNT_CAN_SIG_CAMERA_POSE_X, frame.pose.x_m) &&
                           set(pose, NSNT_CAN_SIG_CAMERA_POSE_Y, frame.pose.y_m) &&
                           set(pose, NSNT_CAN_SIG_CAMERA_POSE_HEADING, wrap_pi(frame.pose.theta_rad));
    if (!encodable) {
        ++stats_.camera_unsendable;
        return false;
    }
    time.raw[NSNT_CAN_SIG_CAMERA_POSE_TIME_CAPTURE_TIME_US] = dsp_clock(frame.capture_us);
    tx_counter_[NSNT_CAN_MSG_CAMERA_POSE_TIME] = tx_counter_[NSNT_CAN_MSG_CAMERA_POSE];
    if (!send(pose, bus, frame.delivery_us) || !send(time, bus, frame.delivery_us)) {
        ++stats_.camera_unsendable;
        return false;
    }
    ++stats_.camera_sent;
    const nsnt_can_signal_t *sig = nsnt_can_messages[NSNT_CAN_MSG_CAMERA_POSE].signals;
    const auto phys = [&](std::uint16_t i) {
        return static_cast<double>(nsnt_can_to_phys(&sig[i], pose.raw[i]));
    };
    *on_wire = Pose{phys(NSNT_CAN_SIG_CAMERA_POSE_HEADING), phys(NSNT_CAN_SIG_CAMERA_POSE_X),
                    phys(NSNT_CAN_SIG_CAMERA_POSE_Y)};
    return true;
}

void PcNode::send_action(const OperatorAction &a, CanBus &bus, std::int64_t ready_us) {
    if (a.command == OperatorCommand::parameter) {
        const nsnt_can_link_parameter_t *p = nullptr;
        for (const nsnt_can_link_parameter_t &q : nsnt_can_link_parameters) {
            if (a.parameter == q.name) {
                p = &q;
            }
        }
        nsnt_can_values_t v = can_values(NSNT_CAN_MSG_PARAMETER_WRITE);
        // The scenario parser refuses unknown names; an unknown one here is a programming error.
        if (p == nullptr) {
            throw std::logic_error("operator script: no writable parameter " + a.parameter);
        }
        v.raw[NSNT_CAN_SIG_PARAMETER_WRITE_PARAMETER_ID] = p->id;
        v.raw[NSNT_CAN_SIG_PARAMETER_WRITE_VALUE] = static_cast<int64_t>(std::llround(a.value * 1e6));
        if (send(v, bus, ready_us)) {
            ++stats_.commands_sent;
        }
        return;
    }
    nsnt_can_values_t v = can_values(NSNT_CAN_MSG_OPERATOR_COMMAND);
    v.raw[NSNT_CAN_SIG_OPERATOR_COMMAND_COMMAND] = command_code(a.command);
    if (a.command == OperatorCommand::start) {
        v.raw[NSNT_CAN_SIG_OPERATOR_COMMAND_TRAJECTORY_ID] = a.trajectory_id;
        v.raw[NSNT_CAN_SIG_OPERATOR_COMMAND_START_AT_US] =
            dsp_clock(static_cast<std::int64_t>(std::llround(a.start_at_s * 1e6)));
    }
    if (send(v, bus, ready_us)) {
        ++stats_.commands_sent;
    }
}

void PcNode::tick(std::int64_t t_us, CanBus &bus) {
    while (next_heartbeat_us_ <= t_us) {
        nsnt_can_values_t v = can_values(NSNT_CAN_MSG_HEARTBEAT_PC);
        if (send(v, bus, next_heartbeat_us_)) {
            ++stats_.heartbeats_sent;
        }
        next_heartbeat_us_ += heartbeat_period_us_;
    }
    while (next_action_ < script_.size()) {
        const OperatorAction &a = script_[next_action_];
        const std::int64_t at_us = static_cast<std::int64_t>(std::llround(a.at_s * 1e6));
        if (at_us > t_us) {
            break;
        }
        send_action(a, bus, at_us);
        ++next_action_;
    }
}

void PcNode::receive(const nsnt_can_frame_t &f, std::int64_t arrival_us) {
    ++stats_.received;
    nsnt_can_values_t v{};
    const nsnt_can_result_t r = nsnt_can_decode(&f, &rx_, &v);
    if (r.error != NSNT_CAN_OK) {
        ++stats_.refused[r.error];
        return;
    }
    ++stats_.decoded;
    switch (v.message) {
    case NSNT_CAN_MSG_HEARTBEAT_DSP:
        ++stats_.dsp_heartbeats;
        stats_.last_dsp_heartbeat_s = static_cast<double>(arrival_us) * 1e-6;
        stats_.last_dsp_state = static_cast<int>(v.raw[NSNT_CAN_SIG_HEARTBEAT_DSP_STATE]);
        break;
    case NSNT_CAN_MSG_TELEMETRY_STATUS:
        stats_.last_faults = static_cast<std::uint32_t>(v.raw[NSNT_CAN_SIG_TELEMETRY_STATUS_FAULTS]);
        stats_.last_target_faults = static_cast<std::uint32_t>(v.raw[NSNT_CAN_SIG_TELEMETRY_STATUS_TARGET_FAULTS]);
        break;
    case NSNT_CAN_MSG_TELEMETRY_REJECTS:
        stats_.dsp_rejected_crc = static_cast<std::uint32_t>(v.raw[NSNT_CAN_SIG_TELEMETRY_REJECTS_REJECTED_CRC]);
        stats_.dsp_rejected_counter =
            static_cast<std::uint32_t>(v.raw[NSNT_CAN_SIG_TELEMETRY_REJECTS_REJECTED_COUNTER]);
        stats_.dsp_rejected_range = static_cast<std::uint32_t>(v.raw[NSNT_CAN_SIG_TELEMETRY_REJECTS_REJECTED_RANGE]);
        stats_.dsp_rejected_format = static_cast<std::uint32_t>(v.raw[NSNT_CAN_SIG_TELEMETRY_REJECTS_REJECTED_FORMAT]);
        break;
    default:
        break;
    }
}

} // namespace nsnt::sim
