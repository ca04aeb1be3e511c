// nsnt/sim/can/bus.hpp - a classic CAN bus at a given bit rate, as the SIL's
// link between the PC and the DSP (docs/can.md, "The SIL on the bus"): one
// frame on the wire at a time, each for its exact length in bits (stuff bits
// included), arbitration by identifier when the bus goes idle (the lowest
// waiting identifier wins), and the faults a scenario asks for (can: in
// docs/scenarios.md): frames lost at their receiver, a payload bit flipped
// past the bus's own CRC (at a rate, or another rate in a window), a frame
// replayed, outage windows with no traffic.
// Every frame on the wire can be written in candump's log format.
#pragma once

#include "nsnt/sim/realistic_config.hpp"
#include "nsnt/sim/sensors/rng.hpp"

extern "C" {
#include "nsnt/can/codec.h"
}

#include <cstdint>
#include <functional>
#include <map>
#include <ostream>
#include <vector>

namespace nsnt::sim {

// Who sends a frame; it goes to the other node.
enum class CanNode {
    pc,
    dsp
};

// Counts of one identifier.
struct CanIdStats {
    long sent = 0;            // handed to the bus
    long transmitted = 0;     // put on the wire
    long delivered = 0;       // to the receiving node (replays included)
    long lost = 0;            // lost at the receiver
    long corrupted = 0;       // delivered with a flipped bit
    long replayed = 0;        // delivered twice
    long outage_dropped = 0;  // not sent: an outage window
    double max_wait_s = 0.0;  // longest time from ready to the start of transmission [s]
    double max_frame_s = 0.0; // longest frame on the wire [s]
};

struct CanBusStats {
    std::map<std::uint32_t, CanIdStats> by_id;
    double busy_s = 0.0; // time the wire carried frames [s]
    double end_s = 0.0;  // the time the bus was run to [s]
    // Returns busy_s / end_s (0 before any time passed).
    double load() const { return end_s > 0.0 ? busy_s / end_s : 0.0; }
};

// Returns the CAN CRC-15 (polynomial 0x4599, initial value 0) of bits (each 0 or 1).
std::uint32_t can_crc15(const std::vector<int> &bits);

// Returns the number of bits frame f (11-bit identifier, data frame) takes on
// the wire: SOF to CRC with their stuff bits, then the 13 fixed bits (CRC
// and ACK delimiters, ACK slot, end of frame, intermission).
int can_frame_bits(const nsnt_can_frame_t &f);

class CanBus {
public:
    // Called with each frame that reaches node `to`, at arrival time [us].
    using Deliver = std::function<void(CanNode to, const nsnt_can_frame_t &frame, std::int64_t arrival_us)>;

    CanBus(const CanBusConfig &cfg, std::uint64_t seed);

    // Writes every frame on the wire to out in candump's log format
    // "(seconds) iface ID#DATA" (nullptr: none).
    void log_to(std::ostream *out, const char *iface = "can0");

    // Hands frame f from node `from` to the bus, ready at ready_us; frames of
    // one node go out in the order sent when their identifiers tie.
    void send(CanNode from, const nsnt_can_frame_t &f, std::int64_t ready_us);

    // Runs the bus up to t_us: starts every transmission that begins before
    // t_us and delivers every frame that ends by t_us. Send everything ready
    // before t_us first: arbitration sees only what was sent.
    void run_until(std::int64_t t_us, const Deliver &deliver);

    const CanBusStats &stats() const { return stats_; }

private:
    struct Pending {
        CanNode from;
        nsnt_can_frame_t frame;
        std::int64_t ready_ns;
        long order; // sending order, the tie-break
    };

    bool in_outage(std::int64_t t_ns) const;
    // Returns the corruption probability of a frame that ends at t_ns: the
    // first corruption window holding it, else corruption_rate.
    double corruption_rate_at(std::int64_t t_ns) const;
    void finish(const Pending &p, std::int64_t end_ns, const Deliver &deliver);
    void log_frame(const nsnt_can_frame_t &f, std::int64_t end_ns);

    CanBusConfig cfg_;
    Rng loss_, corruption_, replay_;
    std::vector<Pending> pending_;
    bool busy_ = false;
    Pending on_wire_{};
    std::int64_t on_wire_end_ns_ = 0;
    std::int64_t idle_from_ns_ = 0;
    long order_ = 0;
    CanBusStats stats_;
    std::ostream *log_ = nullptr;
    const char *iface_ = "can0";
};

} // namespace nsnt::sim
