// nsnt/sim/can/pc_node.hpp - the PC's end of the CAN link in the SIL: what
// nsnt-can-bridge does on the lab PC, in C++ over the firmware's own codec.
// It sends each camera frame as camera_pose + camera_pose_time when the
// camera delivers it, heartbeat_pc at its DBC period and the operator's
// script; it decodes what the DSP sends (telemetry, heartbeat_dsp) and
// counts what it refuses. The SIL's clock is the DSP's (lockstep), so the
// capture time needs no sync here; the bridge's sync is tested on its own
// (docs/can.md, "Time sync").
#pragma once

#include "nsnt/sim/can/bus.hpp"
#include "nsnt/sim/realistic_config.hpp"
#include "nsnt/sim/sensors/camera.hpp"

extern "C" {
#include "nsnt/can/codec.h"
#include "nsnt/can/messages.h"
}

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace nsnt::sim {

struct PcNodeStats {
    long camera_sent = 0;                             // camera frames sent as their two halves
    long camera_unsendable = 0;                       // not encodable (outside the DBC's range): not sent
    long heartbeats_sent = 0;                         // heartbeat_pc
    long commands_sent = 0;                           // operator_command and parameter_write
    long received = 0;                                // frames from the DSP
    long decoded = 0;                                 // of those, decoded
    std::array<long, NSNT_CAN_ERROR_COUNT> refused{}; // the rest, by the codec's error
    long dsp_heartbeats = 0;
    double last_dsp_heartbeat_s = -1.0; // arrival of the last heartbeat_dsp [s]
    int last_dsp_state = -1;            // its NSNT_CAN_STATE_* (-1: none yet)
    // The last telemetry_status and telemetry_rejects decoded.
    std::uint32_t last_faults = 0, last_target_faults = 0;
    std::uint32_t dsp_rejected_crc = 0, dsp_rejected_counter = 0, dsp_rejected_range = 0, dsp_rejected_format = 0;
};

class PcNode {
public:
    explicit PcNode(const CanConfig &cfg);

    // Sends camera frame `frame` (at its delivery time) as its two halves.
    // Returns false when it cannot be encoded (not sent); else writes into
    // *on_wire the pose as the frame carries it (the DBC's resolution).
    bool send_camera(const CameraFrame &frame, CanBus &bus, Pose *on_wire);

    // Sends what is due by t_us: heartbeat_pc and the operator's script.
    void tick(std::int64_t t_us, CanBus &bus);

    // Takes a frame the DSP sent.
    void receive(const nsnt_can_frame_t &f, std::int64_t arrival_us);

    const PcNodeStats &stats() const { return stats_; }

private:
    // Encodes values of message mi with its next counter; returns false when it does not encode.
    bool send(nsnt_can_values_t &v, CanBus &bus, std::int64_t ready_us);
    bool set(nsnt_can_values_t &v, std::uint16_t signal, double physical) const;
    void send_action(const OperatorAction &a, CanBus &bus, std::int64_t ready_us);

    std::vector<OperatorAction> script_;
    std::size_t next_action_ = 0;
    std::int64_t heartbeat_period_us_;
    std::int64_t next_heartbeat_us_ = 0;
    std::array<std::uint16_t, NSNT_CAN_MESSAGE_COUNT> tx_counter_{};
    nsnt_can_rx_state_t rx_{};
    PcNodeStats stats_;
};

// Returns the values of message mi, zeroed, with no signal present.
nsnt_can_values_t can_values(std::uint16_t mi);

} // namespace nsnt::sim
