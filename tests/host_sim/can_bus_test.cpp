// The simulated CAN bus (nsnt/sim/can/bus.hpp): frame lengths, arbitration,
// the injected faults, the candump log.
#include "nsnt/sim/can/bus.hpp"

#include <gtest/gtest.h>

#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

using nsnt::sim::can_frame_bits;
using nsnt::sim::CanBus;
using nsnt::sim::CanBusConfig;
using nsnt::sim::CanNode;

nsnt_can_frame_t frame(std::uint32_t id, std::uint16_t dlc, std::uint16_t fill) {
    nsnt_can_frame_t f{};
    f.id = id;
    f.dlc = dlc;
    for (std::uint16_t i = 0; i < dlc; ++i) {
        f.data[i] = static_cast<std::uint16_t>((fill + 37u * i) & 0xFFu);
    }
    return f;
}

struct Arrival {
    CanNode to;
    nsnt_can_frame_t f;
    std::int64_t at_us;
};

// Runs bus to t_us and returns what arrived.
std::vector<Arrival> run(CanBus &bus, std::int64_t t_us) {
    std::vector<Arrival> got;
    bus.run_until(t_us, [&got](CanNode to, const nsnt_can_frame_t &f, std::int64_t at_us) {
        got.push_back(Arrival{to, f, at_us});
    });
    return got;
}

TEST(CanCrc15, MatchesTheCatalogueCheckValue) {
    // CRC-15/CAN (poly 0x4599, init 0, no reflection, no final XOR): check value 0x059E on "123456789".
    std::vector<int> bits;
    for (const char c : std::string("123456789")) {
        for (int i = 7; i >= 0; --i) {
            bits.push_back((static_cast<unsigned char>(c) >> i) & 1);
        }
    }
    EXPECT_EQ(nsnt::sim::can_crc15(bits), 0x059Eu);
}

TEST(CanFrameBits, AnEmptyFrameOfZerosHasItsStuffBits) {
    // SOF, 11 identifier bits, RTR, IDE, r0 and a DLC of 0: 19 dominant bits,
    // and the CRC-15 of zeros is zero: 34 zeros, one stuff bit after every
    // five (6), then the 13 recessive bits of the tail: 53.
    EXPECT_EQ(can_frame_bits(frame(0x000, 0, 0)), 34 + 6 + 13);
}

// Returns the frame's length on the wire from its bits one by one: SOF,
// identifier, RTR, IDE, r0, DLC, data and CRC-15 (can_crc15), a stuff bit
// after every five equal bits (which starts the next run), then the 13 fixed bits.
int frame_bits_one_by_one(const nsnt_can_frame_t &f) {
    std::vector<int> bits{0};
    const auto put = [&bits](std::uint32_t v, int k) {
        for (int i = k - 1; i >= 0; --i) {
            bits.push_back(static_cast<int>((v >> i) & 1u));
        }
    };
    put(f.id, 11);
    put(0, 3);
    put(f.dlc, 4);
    for (int i = 0; i < f.dlc; ++i) {
        put(f.data[i], 8);
    }
    put(nsnt::sim::can_crc15(bits), 15);
    int stuffed = 0, run = 0, last = -1;
    for (const int b : bits) {
        run = b == last ? run + 1 : 1;
        last = b;
        if (run == 5) {
            ++stuffed;
            last = 1 - b;
            run = 1;
        }
    }
    return static_cast<int>(bits.size()) + stuffed + 13;
}

TEST(CanFrameBits, AreTheFramesBitsCountedOneByOne) {
    std::mt19937 rng(3u);
    std::uniform_int_distribution<std::uint32_t> id(0, 0x7FF), byte(0, 255), dlc(0, 8);
    std::vector<nsnt_can_frame_t> frames{frame(0x000, 0, 0), frame(0x7FF, 8, 0xFF), frame(0x000, 8, 0)};
    for (int rep = 0; rep < 20000; ++rep) {
        nsnt_can_frame_t f{};
        f.id = id(rng);
        f.dlc = static_cast<std::uint16_t>(dlc(rng));
        for (std::uint16_t i = 0; i < f.dlc; ++i) {
            // Runs of equal bytes half the time, so long runs of equal bits occur.
            f.data[i] = static_cast<std::uint16_t>(rep % 2 == 0 ? byte(rng) : (rep % 4 == 1 ? 0x00u : 0xFFu));
        }
        frames.push_back(f);
    }
    for (const nsnt_can_frame_t &f : frames) {
        ASSERT_EQ(frame_bits_one_by_one(f), can_frame_bits(f)) << "id " << f.id << " dlc " << f.dlc;
    }
}

TEST(CanFrameBits, EightByteFramesStayWithinTheWorstCase) {
    // 98 bits exposed to stuffing plus 13: at least 111, at most 111 + 24 = 135 (docs/can.md).
    int lo = 1000, hi = 0;
    for (std::uint32_t id = 0; id < 0x800; id += 7) {
        for (std::uint16_t fill = 0; fill < 256; fill += 51) {
            const int bits = can_frame_bits(frame(id, 8, fill));
            lo = std::min(lo, bits);
            hi = std::max(hi, bits);
        }
    }
    EXPECT_GE(lo, 111);
    EXPECT_LE(hi, 135);
    EXPECT_GT(hi, lo) << "stuffing depends on the content";
}

TEST(CanBus, TheLowestWaitingIdentifierWinsAndFramesFollowBackToBack) {
    CanBus bus(CanBusConfig{}, 1);
    const nsnt_can_frame_t a = frame(0x105, 8, 1), b = frame(0x020, 8, 2), c = frame(0x100, 8, 3);
    bus.send(CanNode::dsp, a, 0);
    bus.send(CanNode::pc, b, 0);
    bus.send(CanNode::dsp, c, 0);
    const std::vector<Arrival> got = run(bus, 10000);
    ASSERT_EQ(got.size(), 3u);
    EXPECT_EQ(got[0].f.id, 0x020u);
    EXPECT_EQ(got[0].to, CanNode::dsp) << "a PC frame goes to the DSP";
    EXPECT_EQ(got[1].f.id, 0x100u);
    EXPECT_EQ(got[1].to, CanNode::pc);
    EXPECT_EQ(got[2].f.id, 0x105u);
    // At 1 Mbit/s a bit is 1 us: each arrival is the sum of the lengths so far.
    const std::int64_t t1 = can_frame_bits(b), t2 = t1 + can_frame_bits(c), t3 = t2 + can_frame_bits(a);
    EXPECT_EQ(got[0].at_us, t1);
    EXPECT_EQ(got[1].at_us, t2);
    EXPECT_EQ(got[2].at_us, t3);
    EXPECT_NEAR(bus.stats().busy_s, static_cast<double>(t3) * 1e-6, 1e-12);
}

TEST(CanBus, AFrameOnTheWireIsNotPreempted) {
    CanBus bus(CanBusConfig{}, 1);
    bus.send(CanNode::dsp, frame(0x100, 8, 1), 0);
    bus.send(CanNode::pc, frame(0x010, 8, 2), 10); // higher priority, but the bus is busy
    const std::vector<Arrival> got = run(bus, 10000);
    ASSERT_EQ(got.size(), 2u);
    EXPECT_EQ(got[0].f.id, 0x100u);
    EXPECT_EQ(got[1].f.id, 0x010u);
    EXPECT_NEAR(bus.stats().by_id.at(0x010).max_wait_s, (can_frame_bits(frame(0x100, 8, 1)) - 10) * 1e-6, 1e-12);
}

TEST(CanBus, ItDeliversOnlyWhatHasEndedAndStartsOnlyWhatWasReady) {
    CanBus bus(CanBusConfig{}, 1);
    bus.send(CanNode::pc, frame(0x020, 8, 1), 0);
    EXPECT_TRUE(run(bus, 50).empty()) << "the frame is still on the wire";
    const std::vector<Arrival> got = run(bus, 1000);
    ASSERT_EQ(got.size(), 1u);
    bus.send(CanNode::pc, frame(0x020, 8, 2), 2000);
    EXPECT_TRUE(run(bus, 2000).empty()) << "ready at 2000 us: not started before";
    EXPECT_EQ(run(bus, 3000).size(), 1u);
}

TEST(CanBus, HalfTheBitRateDoublesTheFrameTime) {
    CanBusConfig cfg;
    cfg.bitrate_bps = 500000.0;
    CanBus bus(cfg, 1);
    const nsnt_can_frame_t f = frame(0x020, 8, 1);
    bus.send(CanNode::pc, f, 0);
    const std::vector<Arrival> got = run(bus, 1000);
    ASSERT_EQ(got.size(), 1u);
    EXPECT_EQ(got[0].at_us, 2 * can_frame_bits(f));
}

TEST(CanBus, LostFramesAreOnTheWireButNeverArrive) {
    CanBusConfig cfg;
    cfg.loss_rate = 1.0;
    CanBus bus(cfg, 1);
    std::ostringstream log;
    bus.log_to(&log);
    for (int i = 0; i < 5; ++i) {
        bus.send(CanNode::pc, frame(0x020, 8, static_cast<std::uint16_t>(i)), 0);
    }
    EXPECT_TRUE(run(bus, 10000).empty());
    EXPECT_EQ(bus.stats().by_id.at(0x020).lost, 5);
    EXPECT_EQ(bus.stats().by_id.at(0x020).transmitted, 5);
    std::istringstream lines(log.str());
    std::string line;
    int n = 0;
    while (std::getline(lines, line)) {
        ++n;
    }
    EXPECT_EQ(n, 5);
}

TEST(CanBus, ACorruptedFrameDiffersInExactlyOneBit) {
    CanBusConfig cfg;
    cfg.corruption_rate = 1.0;
    CanBus bus(cfg, 7);
    for (int i = 0; i < 50; ++i) {
        bus.send(CanNode::dsp, frame(0x101, 8, static_cast<std::uint16_t>(i)), 0);
    }
    const std::vector<Arrival> got = run(bus, 100000);
    ASSERT_EQ(got.size(), 50u);
    for (std::size_t k = 0; k < got.size(); ++k) {
        const nsnt_can_frame_t sent = frame(0x101, 8, static_cast<std::uint16_t>(k));
        int flipped = 0;
        for (int i = 0; i < 8; ++i) {
            flipped += __builtin_popcount(static_cast<unsigned>(sent.data[i] ^ got[k].f.data[i]));
        }
        EXPECT_EQ(flipped, 1) << "frame " << k;
    }
    EXPECT_EQ(bus.stats().by_id.at(0x101).corrupted, 50);
}

TEST(CanBus, AReplayedFrameArrivesTwiceWithTheSameBytes) {
    CanBusConfig cfg;
    cfg.replay_rate = 1.0;
    CanBus bus(cfg, 1);
    const nsnt_can_frame_t f = frame(0x010, 8, 9);
    bus.send(CanNode::pc, f, 0);
    const std::vector<Arrival> got = run(bus, 1000);
    ASSERT_EQ(got.size(), 2u);
    for (const Arrival &a : got) {
        for (int i = 0; i < 8; ++i) {
            EXPECT_EQ(a.f.data[i], f.data[i]);
        }
    }
    EXPECT_EQ(bus.stats().by_id.at(0x010).replayed, 1);
}

TEST(CanBus, NothingIsSentDuringAnOutage) {
    CanBusConfig cfg;
    cfg.outages.push_back(nsnt::sim::CanOutage{0.001, 0.002});
    CanBus bus(cfg, 1);
    bus.send(CanNode::pc, frame(0x040, 8, 0), 500);  // before: sent
    bus.send(CanNode::pc, frame(0x040, 8, 1), 1500); // inside: dropped
    bus.send(CanNode::pc, frame(0x040, 8, 2), 3000); // after the window: sent
    const std::vector<Arrival> got = run(bus, 10000);
    ASSERT_EQ(got.size(), 2u);
    EXPECT_EQ(got[0].f.data[0], 0u);
    EXPECT_EQ(got[1].f.data[0], frame(0x040, 8, 2).data[0]);
    EXPECT_EQ(bus.stats().by_id.at(0x040).outage_dropped, 1);
}

TEST(CanBus, TheLogIsCandumpFormat) {
    CanBus bus(CanBusConfig{}, 1);
    std::ostringstream log;
    bus.log_to(&log, "vcan0");
    nsnt_can_frame_t f = frame(0x021, 8, 0);
    for (int i = 0; i < 8; ++i) {
        f.data[i] = static_cast<std::uint16_t>(0xA0 + i);
    }
    bus.send(CanNode::pc, f, 1000000);
    (void)run(bus, 2000000);
    const std::regex line(R"(\(1\.000[0-9]{3}\) vcan0 021#A0A1A2A3A4A5A6A7\n)");
    EXPECT_TRUE(std::regex_match(log.str(), line)) << log.str();
}

TEST(CanBus, TheSameSeedInjectsTheSameFaults) {
    CanBusConfig cfg;
    cfg.loss_rate = 0.3;
    cfg.corruption_rate = 0.3;
    const auto pattern = [&cfg](std::uint64_t seed) {
        CanBus bus(cfg, seed);
        for (int i = 0; i < 200; ++i) {
            bus.send(CanNode::pc, frame(0x020, 8, static_cast<std::uint16_t>(i)), 0);
        }
        std::string out;
        for (const Arrival &a : run(bus, 1000000)) {
            out += std::to_string(a.f.data[0]) + "," + std::to_string(a.f.data[7]) + ";";
        }
        return out;
    };
    EXPECT_EQ(pattern(3), pattern(3));
    EXPECT_NE(pattern(3), pattern(4));
}

} // namespace
