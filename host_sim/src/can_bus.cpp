// The simulated CAN bus (nsnt/sim/can/bus.hpp).
#include "nsnt/sim/can/bus.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace nsnt::sim {

namespace {

constexpr int kFixedTailBits = 13; // CRC delimiter, ACK slot, ACK delimiter, 7 EOF, 3 intermission

constexpr std::uint32_t kCrc15Polynomial = 0x4599u; // x^15 + x^14 + x^10 + x^8 + x^7 + x^4 + x^3 + 1

// Returns crc after the k low bits of v, most significant first (CRC-15 of CAN 2.0).
constexpr std::uint32_t crc15_bits(std::uint32_t crc, std::uint32_t v, int k) {
    for (int i = k - 1; i >= 0; --i) {
        const std::uint32_t next = ((v >> i) & 1u) ^ ((crc >> 14) & 1u);
        crc = (crc << 1) & 0x7FFFu;
        if (next != 0u) {
            crc ^= kCrc15Polynomial;
        }
    }
    return crc;
}

// The CRC-15 register after eight bits i from zero: eight bits in one look-up.
constexpr std::array<std::uint16_t, 256> kCrc15ByteTable = [] {
    std::array<std::uint16_t, 256> table{};
    for (std::uint32_t i = 0; i < 256u; ++i) {
        table[i] = static_cast<std::uint16_t>(crc15_bits(0u, i, 8));
    }
    return table;
}();

// Returns crc after the byte b (crc15_bits(crc, b, 8), by table): the register's
// top eight bits meet b, the rest shifts on.
constexpr std::uint32_t crc15_byte(std::uint32_t crc, std::uint32_t b) {
    return ((crc << 8) & 0x7FFFu) ^ kCrc15ByteTable[((crc >> 7) ^ b) & 0xFFu];
}

// Counts the stuff bits a sender inserts into a bit stream fed to it in pieces:
// after five equal bits their complement, which itself starts the next run.
struct StuffCounter {
    int stuffed = 0;
    int run = 0;
    std::uint32_t last = 2; // no bit yet
    // Feeds the k low bits of v, most significant first.
    constexpr void feed(std::uint32_t v, int k) {
        for (int i = k - 1; i >= 0; --i) {
            const std::uint32_t bit = (v >> i) & 1u;
            if (bit == last) {
                ++run;
            } else {
                last = bit;
                run = 1;
            }
            if (run == 5) {
                ++stuffed;
                last = 1u - bit;
                run = 1;
            }
        }
    }
    // Returns the state (last bit, run) as 0..14.
    constexpr int state() const { return static_cast<int>(last) * 5 + run; }
};

// The state of a stuffing count before the frame's first bit (no bit yet).
constexpr int kNoBitState = StuffCounter{}.state();

// For each state (StuffCounter::state()) and K-bit value v: the state after
// feeding v (low 8 bits) and the stuff bits it inserted (high 8 bits). Runs
// of equal bits cross pieces, so the state carries the last bit and the run.
template <int K>
constexpr std::array<std::uint16_t, 15 * (1u << K)> kStuffTable = [] {
    std::array<std::uint16_t, 15 * (1u << K)> table{};
    for (int state = 0; state < 15; ++state) {
        for (std::uint32_t v = 0; v < (1u << K); ++v) {
            StuffCounter c;
            c.last = static_cast<std::uint32_t>(state / 5);
            c.run = state % 5;
            c.feed(v, K);
            table[static_cast<std::size_t>(state) * (1u << K) + v] =
                static_cast<std::uint16_t>(c.state() | (c.stuffed << 8));
        }
    }
    return table;
}();

// Returns the stuff bits in the bits SOF..CRC: head (19 bits: 3, then two
// bytes), data bytes data[0, n), crc (15 bits: a byte, then 7), by kStuffTable.
int stuff_bits(std::uint32_t head, const std::uint16_t *data, int n, std::uint32_t crc) {
    int state = kNoBitState;
    int stuffed = 0;
    const auto step = [&state, &stuffed](const auto &table, std::uint32_t v) {
        const std::uint16_t entry = table[static_cast<std::size_t>(state) * (table.size() / 15) + v];
        state = entry & 0xFF;
        stuffed += entry >> 8;
    };
    step(kStuffTable<3>, (head >> 16) & 0x7u);
    step(kStuffTable<8>, (head >> 8) & 0xFFu);
    step(kStuffTable<8>, head & 0xFFu);
    for (int i = 0; i < n; ++i) {
        step(kStuffTable<8>, data[i] & 0xFFu);
    }
    step(kStuffTable<8>, (crc >> 7) & 0xFFu);
    step(kStuffTable<7>, crc & 0x7Fu);
    return stuffed;
}

std::int64_t ns_of_s(double s) {
    return static_cast<std::int64_t>(std::llround(s * 1e9));
}

} // namespace

std::uint32_t can_crc15(const std::vector<int> &bits) {
    std::uint32_t crc = 0;
    for (const int bit : bits) {
        crc = crc15_bits(crc, bit != 0 ? 1u : 0u, 1);
    }
    return crc;
}

int can_frame_bits(const nsnt_can_frame_t &f) {
    // SOF (0), the 11-bit identifier, RTR, IDE and r0 (0: a data frame with an
    // 11-bit identifier) and the DLC: the frame's first 19 bits.
    const int dlc = std::min<int>(f.dlc, NSNT_CAN_MAX_DLC);
    const std::uint32_t head = ((f.id & 0x7FFu) << 7) | static_cast<std::uint32_t>(dlc);
    // Its CRC-15 covers SOF to the last data bit: 3 bits, then whole bytes.
    // The 3 bits as a byte with 5 leading zeros: zeros leave a zero register
    // as it is, so the register after them is crc15_bits(0, head >> 16, 3).
    std::uint32_t crc = crc15_byte(0u, head >> 16);
    crc = crc15_byte(crc, (head >> 8) & 0xFFu);
    crc = crc15_byte(crc, head & 0xFFu);
    for (int i = 0; i < dlc; ++i) {
        crc = crc15_byte(crc, f.data[i] & 0xFFu);
    }
    // Stuffing covers SOF to the end of the CRC.
    const int stuffed = stuff_bits(head, f.data, dlc, crc);
    return 19 + 8 * dlc + 15 + stuffed + kFixedTailBits;
}

CanBus::CanBus(const CanBusConfig &cfg, std::uint64_t seed)
    : cfg_(cfg), loss_(seed, RandomStream::can_loss), corruption_(seed, RandomStream::can_corruption),
      replay_(seed, RandomStream::can_replay) {}

void CanBus::log_to(std::ostream *out, const char *iface) {
    log_ = out;
    iface_ = iface;
}

void CanBus::send(CanNode from, const nsnt_can_frame_t &f, std::int64_t ready_us) {
    pending_.push_back(Pending{from, f, ready_us * 1000, order_++});
    ++stats_.by_id[f.id].sent;
}

bool CanBus::in_outage(std::int64_t t_ns) const {
    return std::any_of(cfg_.outages.begin(), cfg_.outages.end(), [t_ns](const CanOutage &o) {
        return t_ns >= ns_of_s(o.start_s) && t_ns < ns_of_s(o.start_s + o.duration_s);
    });
}

double CanBus::corruption_rate_at(std::int64_t t_ns) const {
    for (const CanCorruptionWindow &w : cfg_.corruption_windows) {
        const double t_s = static_cast<double>(t_ns) * 1e-9;
        if (t_s >= w.start_s && t_s - w.start_s < w.duration_s) {
            return w.rate;
        }
    }
    return cfg_.corruption_rate;
}

void CanBus::log_frame(const nsnt_can_frame_t &f, std::int64_t end_ns) {
    if (log_ == nullptr) {
        return;
    }
    char text[64];
    int n = std::snprintf(text, sizeof text, "(%lld.%06lld) %s %03X#", static_cast<long long>(end_ns / 1000000000),
                          static_cast<long long>((end_ns / 1000) % 1000000), iface_, static_cast<unsigned>(f.id));
    for (unsigned i = 0; i < f.dlc && i < NSNT_CAN_MAX_DLC && n > 0 && n < 60; ++i) {
        n += std::snprintf(text + n, sizeof text - static_cast<std::size_t>(n), "%02X", f.data[i] & 0xFFu);
    }
    *log_ << text << '\n';
}

void CanBus::finish(const Pending &p, std::int64_t end_ns, const Deliver &deliver) {
    CanIdStats &st = stats_.by_id[p.frame.id];
    nsnt_can_frame_t wire = p.frame;
    // A flipped payload bit past the bus CRC: the wire (and the log) carry it.
    const double corruption_rate = corruption_rate_at(end_ns);
    if (corruption_rate > 0.0 && corruption_.bernoulli(corruption_rate) && wire.dlc > 0) {
        const int bit = static_cast<int>(corruption_.uniform01() * 8.0 * wire.dlc);
        wire.data[bit / 8] = static_cast<uint16_t>(wire.data[bit / 8] ^ (1u << (bit % 8)));
        ++st.corrupted;
    }
    log_frame(wire, end_ns);
    const CanNode to = p.from == CanNode::pc ? CanNode::dsp : CanNode::pc;
    const std::int64_t arrival_us = end_ns / 1000;
    if (cfg_.loss_rate > 0.0 && loss_.bernoulli(cfg_.loss_rate)) {
        ++st.lost;
        return;
    }
    deliver(to, wire, arrival_us);
    ++st.delivered;
    if (cfg_.replay_rate > 0.0 && replay_.bernoulli(cfg_.replay_rate)) {
        deliver(to, wire, arrival_us);
        ++st.delivered;
        ++st.replayed;
    }
}

void CanBus::run_until(std::int64_t t_us, const Deliver &deliver) {
    const std::int64_t t_ns = t_us * 1000;
    for (;;) {
        if (busy_) {
            if (on_wire_end_ns_ > t_ns) {
                break;
            }
            busy_ = false;
            idle_from_ns_ = on_wire_end_ns_;
            finish(on_wire_, on_wire_end_ns_, deliver);
            continue;
        }
        if (pending_.empty()) {
            break;
        }
        // The next transmission starts when the bus is idle and a frame is
        // ready; among the frames ready then, the lowest identifier wins.
        const auto earliest =
            std::min_element(pending_.begin(), pending_.end(),
                             [](const Pending &a, const Pending &b) { return a.ready_ns < b.ready_ns; });
        const std::int64_t start_ns = std::max(idle_from_ns_, earliest->ready_ns);
        if (start_ns >= t_ns) {
            break;
        }
        auto winner = pending_.end();
        for (auto it = pending_.begin(); it != pending_.end(); ++it) {
            if (it->ready_ns <= start_ns && (winner == pending_.end() || it->frame.id < winner->frame.id ||
                                             (it->frame.id == winner->frame.id && it->order < winner->order))) {
                winner = it;
            }
        }
        const Pending p = *winner;
        pending_.erase(winner);
        CanIdStats &st = stats_.by_id[p.frame.id];
        if (in_outage(start_ns)) {
            ++st.outage_dropped;
            continue;
        }
        const double frame_s = can_frame_bits(p.frame) / cfg_.bitrate_bps;
        const std::int64_t frame_ns = ns_of_s(frame_s);
        ++st.transmitted;
        st.max_wait_s = std::max(st.max_wait_s, static_cast<double>(start_ns - p.ready_ns) * 1e-9);
        st.max_frame_s = std::max(st.max_frame_s, frame_s);
        stats_.busy_s += static_cast<double>(frame_ns) * 1e-9;
        busy_ = true;
        on_wire_ = p;
        on_wire_end_ns_ = start_ns + frame_ns;
    }
    stats_.end_s = std::max(stats_.end_s, static_cast<double>(t_ns) * 1e-9);
}

} // namespace nsnt::sim
