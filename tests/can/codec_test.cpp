// The firmware CAN codec (hal/can/codec): round trips of every message, and
// every way a frame is refused, with the output left untouched.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <set>
#include <string>

extern "C" {
#include "nsnt/can/codec.h"
}

namespace {

// In-range raw values for every signal of message mi in group mux (random
// within each signal's range, reproducible).
nsnt_can_values_t random_values(uint16_t mi, int64_t mux, std::mt19937 &rng)
{
    const nsnt_can_message_t &m = nsnt_can_messages[mi];
    nsnt_can_values_t v{};
    v.message = mi;
    for (uint16_t i = 0; i < m.n_signals; ++i) {
        std::uniform_int_distribution<int64_t> d(m.signals[i].raw_min, m.signals[i].raw_max);
        v.raw[i] = d(rng);
    }
    if (m.mux_signal >= 0) {
        v.raw[m.mux_signal] = mux;
    }
    return v;
}

// Returns the groups of a message (one, 0, for a message without multiplexer).
std::set<int64_t> groups(const nsnt_can_message_t &m)
{
    std::set<int64_t> g;
    for (uint16_t i = 0; i < m.n_signals; ++i) {
        if (m.signals[i].mux_value != NSNT_CAN_MUX_ALWAYS) {
            g.insert(m.signals[i].mux_value);
        }
    }
    if (g.empty()) {
        g.insert(0);
    }
    return g;
}

// Calls check(m, g, v) with 50 random in-range value sets v of every
// message m and group g (seeded: the same sets every run).
template <class Check>
void for_random_values_of_every_group(unsigned seed, Check check)
{
    std::mt19937 rng(seed);
    for (uint16_t mi = 0; mi < NSNT_CAN_MESSAGE_COUNT; ++mi) {
        const nsnt_can_message_t &m = nsnt_can_messages[mi];
        for (int64_t g : groups(m)) {
            for (int rep = 0; rep < 50; ++rep) {
                check(m, g, random_values(mi, g, rng));
            }
        }
    }
}

nsnt_can_frame_t encoded(uint16_t mi, uint16_t counter = 1)
{
    std::mt19937 rng(7u + mi);
    nsnt_can_values_t v = random_values(mi, 0, rng);
    v.raw[NSNT_CAN_SIG_COUNTER] = counter;
    nsnt_can_frame_t f{};
    const nsnt_can_result_t r = nsnt_can_encode(&v, &f);
    EXPECT_EQ(r.error, NSNT_CAN_OK) << nsnt_can_messages[mi].name;
    return f;
}

// A sentinel output: decode must leave it as it is when it refuses a frame.
nsnt_can_values_t sentinel()
{
    nsnt_can_values_t v{};
    v.message = 99;
    v.present = 0xA5A5u;
    for (auto &r : v.raw) {
        r = -12345;
    }
    return v;
}

void expect_untouched(const nsnt_can_values_t &v)
{
    const nsnt_can_values_t s = sentinel();
    EXPECT_EQ(0, std::memcmp(&v, &s, sizeof v)) << "a refused decode wrote its output";
}

// Sets the raw bits of signal si in f and recomputes the CRC, so that only
// the range check can refuse the frame.
void set_raw_bits(nsnt_can_frame_t &f, const nsnt_can_signal_t &s, uint32_t bits)
{
    for (uint16_t i = 0; i < s.length; ++i) {
        const uint16_t bit = static_cast<uint16_t>(s.start_bit + i);
        const uint16_t mask = static_cast<uint16_t>(1u << (bit % 8u));
        f.data[bit / 8u] =
            static_cast<uint16_t>(((bits >> i) & 1u) ? (f.data[bit / 8u] | mask) : (f.data[bit / 8u] & ~mask & 0xFFu));
    }
    f.data[0] = nsnt_can_frame_crc(f.id, f.data);
}

TEST(CanCodec, CrcIsSaeJ1850OnTheStandardCheckString)
{
    // CRC-8/SAE-J1850 (poly 0x1D, init 0xFF, xorout 0xFF): check value of "123456789" is 0x4B.
    const char *text = "123456789";
    uint16_t bytes[9];
    for (int i = 0; i < 9; ++i) {
        bytes[i] = static_cast<uint16_t>(text[i]);
    }
    EXPECT_EQ(0x4Bu, nsnt_can_crc8_update(0xFFu, bytes, 9u) ^ 0xFFu);
}

// The CRC-8 register after one byte b from crc, by the definition: eight
// shifts, the polynomial 0x1D fed back at each set top bit.
uint16_t crc8_bitwise(uint16_t crc, uint16_t b)
{
    uint16_t c = static_cast<uint16_t>((crc ^ b) & 0xFFu);
    for (int k = 0; k < 8; ++k) {
        c = static_cast<uint16_t>(((c & 0x80u) != 0u ? (c << 1) ^ 0x1Du : c << 1) & 0xFFu);
    }
    return c;
}

TEST(CanCodec, CrcOfEveryByteFromEveryRegisterIsTheBitwiseDefinition)
{
    for (uint16_t crc = 0; crc < 256u; ++crc) {
        for (uint16_t b = 0; b < 256u; ++b) {
            ASSERT_EQ(crc8_bitwise(crc, b), nsnt_can_crc8_update(crc, &b, 1u)) << "crc " << crc << " byte " << b;
        }
    }
    std::mt19937 rng(5u);
    std::uniform_int_distribution<int> byte(0, 255);
    for (int rep = 0; rep < 200; ++rep) {
        uint16_t bytes[9];
        uint16_t want = 0xFFu;
        for (uint16_t &b : bytes) {
            b = static_cast<uint16_t>(byte(rng));
            want = crc8_bitwise(want, b);
        }
        EXPECT_EQ(want, nsnt_can_crc8_update(0xFFu, bytes, 9u));
    }
}

// Returns bits start..start+length-1 of f, one bit at a time (little-endian).
uint32_t read_raw_bits(const nsnt_can_frame_t &f, const nsnt_can_signal_t &s)
{
    uint32_t v = 0u;
    for (uint16_t i = 0; i < s.length; ++i) {
        const uint16_t bit = static_cast<uint16_t>(s.start_bit + i);
        v |= ((static_cast<uint32_t>(f.data[bit / 8u]) >> (bit % 8u)) & 1u) << i;
    }
    return v;
}

// Returns the two's complement pattern of raw in s.length bits.
uint32_t pattern_of(const nsnt_can_signal_t &s, int64_t raw)
{
    return static_cast<uint32_t>(static_cast<uint64_t>(raw) & ((uint64_t{1} << s.length) - 1u));
}

TEST(CanCodec, EverySignalSitsAtItsBitsReadOrWrittenOneBitAtATime)
{
    // Encode against a bit-by-bit reader, decode against a bit-by-bit writer
    // (set_raw_bits), every message and group, random in-range values.
    for_random_values_of_every_group(11u, [](const nsnt_can_message_t &m, int64_t g, const nsnt_can_values_t &v) {
        nsnt_can_frame_t f{};
        ASSERT_EQ(NSNT_CAN_OK, nsnt_can_encode(&v, &f).error) << m.name;
        nsnt_can_frame_t written{};
        written.id = m.id;
        written.dlc = m.dlc;
        for (uint16_t i = 1; i < m.n_signals; ++i) {
            const nsnt_can_signal_t &s = m.signals[i];
            if (s.mux_value == NSNT_CAN_MUX_ALWAYS || s.mux_value == g) {
                EXPECT_EQ(pattern_of(s, v.raw[i]), read_raw_bits(f, s)) << m.name << "." << s.name;
                set_raw_bits(written, s, pattern_of(s, v.raw[i]));
            }
        }
        EXPECT_EQ(0, std::memcmp(f.data, written.data, sizeof f.data)) << m.name;
        nsnt_can_rx_state_t st;
        nsnt_can_rx_state_init(&st);
        nsnt_can_values_t out{};
        ASSERT_EQ(NSNT_CAN_OK, nsnt_can_decode(&written, &st, &out).error) << m.name;
        for (uint16_t i = 1; i < m.n_signals; ++i) {
            if (((out.present >> i) & 1u) != 0u) {
                EXPECT_EQ(v.raw[i], out.raw[i]) << m.name << "." << m.signals[i].name;
            }
        }
    });
}

TEST(CanCodec, TableHoldsTheFixedHeaderAndDistinctIdentifiers)
{
    std::set<uint32_t> ids;
    for (uint16_t mi = 0; mi < NSNT_CAN_MESSAGE_COUNT; ++mi) {
        const nsnt_can_message_t &m = nsnt_can_messages[mi];
        EXPECT_TRUE(ids.insert(m.id).second) << m.name;
        EXPECT_LE(m.id, NSNT_CAN_STD_ID_MAX) << m.name;
        EXPECT_EQ(8u, m.dlc) << m.name;
        EXPECT_STREQ("crc", m.signals[NSNT_CAN_SIG_CRC].name);
        EXPECT_STREQ("counter", m.signals[NSNT_CAN_SIG_COUNTER].name);
        EXPECT_LE(m.n_signals, NSNT_CAN_MAX_SIGNALS);
        EXPECT_EQ(nsnt_can_message_index(m.id), static_cast<int16_t>(mi));
    }
    // emergency stop (operator_command) and the camera win arbitration over all telemetry
    EXPECT_LT(NSNT_CAN_ID_OPERATOR_COMMAND, NSNT_CAN_ID_CAMERA_POSE);
    EXPECT_LT(NSNT_CAN_ID_CAMERA_POSE_TIME, NSNT_CAN_ID_TELEMETRY_STATUS);
}

TEST(CanCodec, EveryMessageAndGroupRoundTrips)
{
    for_random_values_of_every_group(1u, [](const nsnt_can_message_t &m, int64_t g, const nsnt_can_values_t &v) {
        nsnt_can_frame_t f{};
        ASSERT_EQ(NSNT_CAN_OK, nsnt_can_encode(&v, &f).error) << m.name;
        EXPECT_EQ(m.id, f.id);
        EXPECT_EQ(8u, f.dlc);
        for (uint16_t c : f.data) {
            EXPECT_LE(c, 255u);
        }
        nsnt_can_rx_state_t st;
        nsnt_can_rx_state_init(&st);
        nsnt_can_values_t out = sentinel();
        ASSERT_EQ(NSNT_CAN_OK, nsnt_can_decode(&f, &st, &out).error) << m.name;
        EXPECT_EQ(v.message, out.message);
        for (uint16_t i = 1; i < m.n_signals; ++i) {
            const bool present = m.signals[i].mux_value == NSNT_CAN_MUX_ALWAYS || m.signals[i].mux_value == g;
            EXPECT_EQ(present, ((out.present >> i) & 1u) != 0u) << m.name << "." << m.signals[i].name;
            if (present) {
                EXPECT_EQ(v.raw[i], out.raw[i]) << m.name << "." << m.signals[i].name;
            }
        }
        EXPECT_EQ(static_cast<int64_t>(f.data[0]), out.raw[NSNT_CAN_SIG_CRC]);
    });
}

TEST(CanCodec, ExtremesOfEverySignalRoundTrip)
{
    for (uint16_t mi = 0; mi < NSNT_CAN_MESSAGE_COUNT; ++mi) {
        const nsnt_can_message_t &m = nsnt_can_messages[mi];
        for (uint16_t si = 1; si < m.n_signals; ++si) {
            for (int64_t raw : {m.signals[si].raw_min, m.signals[si].raw_max}) {
                std::mt19937 rng(3u);
                const int64_t g = m.signals[si].mux_value == NSNT_CAN_MUX_ALWAYS ? 0 : m.signals[si].mux_value;
                nsnt_can_values_t v = random_values(mi, g, rng);
                v.raw[si] = raw;
                if (static_cast<int16_t>(si) == m.mux_signal) {
                    continue; // the multiplexer's extremes are its groups, covered above
                }
                nsnt_can_frame_t f{};
                ASSERT_EQ(NSNT_CAN_OK, nsnt_can_encode(&v, &f).error) << m.name << "." << m.signals[si].name;
                nsnt_can_rx_state_t st;
                nsnt_can_rx_state_init(&st);
                nsnt_can_values_t out{};
                ASSERT_EQ(NSNT_CAN_OK, nsnt_can_decode(&f, &st, &out).error);
                EXPECT_EQ(raw, out.raw[si]) << m.name << "." << m.signals[si].name;
            }
        }
    }
}

TEST(CanCodec, ShortOrLongDlcIsRefusedAndCounted)
{
    for (uint16_t mi = 0; mi < NSNT_CAN_MESSAGE_COUNT; ++mi) {
        for (uint16_t dlc : {0, 1, 4, 7}) {
            nsnt_can_frame_t f = encoded(mi);
            f.dlc = dlc;
            nsnt_can_rx_state_t st;
            nsnt_can_rx_state_init(&st);
            nsnt_can_values_t out = sentinel();
            EXPECT_EQ(NSNT_CAN_ERR_DLC, nsnt_can_decode(&f, &st, &out).error) << nsnt_can_messages[mi].name;
            expect_untouched(out);
            EXPECT_EQ(1u, st.rejected_format);
        }
    }
}

TEST(CanCodec, UnknownExtendedOrOverlongIdentifierIsRefused)
{
    nsnt_can_frame_t f = encoded(NSNT_CAN_MSG_CAMERA_POSE);
    nsnt_can_values_t out = sentinel();
    f.id = 0x7FFu;
    EXPECT_EQ(NSNT_CAN_ERR_UNKNOWN_ID, nsnt_can_decode(&f, nullptr, &out).error);
    f.id = NSNT_CAN_ID_CAMERA_POSE | 0x800u; // same low 11 bits, not an 11-bit identifier
    EXPECT_EQ(NSNT_CAN_ERR_UNKNOWN_ID, nsnt_can_decode(&f, nullptr, &out).error);
    f.id = NSNT_CAN_ID_CAMERA_POSE;
    f.extended = 1;
    EXPECT_EQ(NSNT_CAN_ERR_EXTENDED_ID, nsnt_can_decode(&f, nullptr, &out).error);
    expect_untouched(out);
}

TEST(CanCodec, BadCrcIsRefusedAndCounted)
{
    for (uint16_t mi = 0; mi < NSNT_CAN_MESSAGE_COUNT; ++mi) {
        nsnt_can_frame_t f = encoded(mi);
        f.data[0] = (f.data[0] + 1u) & 0xFFu;
        nsnt_can_rx_state_t st;
        nsnt_can_rx_state_init(&st);
        nsnt_can_values_t out = sentinel();
        const nsnt_can_result_t r = nsnt_can_decode(&f, &st, &out);
        EXPECT_EQ(NSNT_CAN_ERR_CRC, r.error);
        EXPECT_EQ(NSNT_CAN_SIG_CRC, r.signal);
        EXPECT_EQ(1u, st.rejected_crc);
        expect_untouched(out);
    }
}

TEST(CanCodec, OneFlippedBitAnywhereIsRefused)
{
    for (uint16_t mi = 0; mi < NSNT_CAN_MESSAGE_COUNT; ++mi) {
        const nsnt_can_frame_t good = encoded(mi);
        for (unsigned bit = 0; bit < 64u; ++bit) {
            nsnt_can_frame_t f = good;
            f.data[bit / 8u] ^= static_cast<uint16_t>(1u << (bit % 8u));
            nsnt_can_rx_state_t st;
            nsnt_can_rx_state_init(&st);
            nsnt_can_values_t out = sentinel();
            EXPECT_NE(NSNT_CAN_OK, nsnt_can_decode(&f, &st, &out).error)
                << nsnt_can_messages[mi].name << " data bit " << bit;
            expect_untouched(out);
        }
        for (unsigned bit = 0; bit < 11u; ++bit) {
            nsnt_can_frame_t f = good;
            f.id ^= 1u << bit; // another message's identifier is caught by the CRC over the identifier
            nsnt_can_values_t out = sentinel();
            nsnt_can_rx_state_t st;
            nsnt_can_rx_state_init(&st);
            EXPECT_NE(NSNT_CAN_OK, nsnt_can_decode(&f, &st, &out).error)
                << nsnt_can_messages[mi].name << " id bit " << bit;
            expect_untouched(out);
        }
    }
}

TEST(CanCodec, CellWiderThanAByteIsRefused)
{
    nsnt_can_frame_t f = encoded(NSNT_CAN_MSG_HEARTBEAT_PC);
    f.data[5] = 0x100u;
    nsnt_can_values_t out = sentinel();
    EXPECT_EQ(NSNT_CAN_ERR_BYTE, nsnt_can_decode(&f, nullptr, &out).error);
    expect_untouched(out);
}

TEST(CanCodec, CommandCounterRefusesRepeatsAndJumpsAndIsNotMovedByARefusal)
{
    nsnt_can_rx_state_t st;
    nsnt_can_rx_state_init(&st);
    nsnt_can_values_t out{};
    const uint16_t mi = NSNT_CAN_MSG_OPERATOR_COMMAND;
    // a command needs a counter state
    nsnt_can_frame_t f = encoded(mi, 5);
    EXPECT_EQ(NSNT_CAN_ERR_NULL, nsnt_can_decode(&f, nullptr, &out).error);
    // the first frame sets the state
    EXPECT_EQ(NSNT_CAN_OK, nsnt_can_decode(&f, &st, &out).error);
    EXPECT_EQ(5, out.raw[NSNT_CAN_SIG_COUNTER]);
    out = sentinel();
    const nsnt_can_result_t rep = nsnt_can_decode(&f, &st, &out);
    EXPECT_EQ(NSNT_CAN_ERR_COUNTER_REPEAT, rep.error);
    EXPECT_EQ(NSNT_CAN_SIG_COUNTER, rep.signal);
    expect_untouched(out);
    f = encoded(mi, 5 + NSNT_CAN_COUNTER_WINDOW + 1); // beyond the window
    EXPECT_EQ(NSNT_CAN_ERR_COUNTER_STALE, nsnt_can_decode(&f, &st, &out).error);
    f = encoded(mi, 4); // one behind: a replay of an older frame
    EXPECT_EQ(NSNT_CAN_ERR_COUNTER_STALE, nsnt_can_decode(&f, &st, &out).error);
    EXPECT_EQ(3u, st.rejected_counter);
    // a corrupted frame with the next counter does not move the state
    f = encoded(mi, 6);
    nsnt_can_frame_t bad = f;
    bad.data[3] ^= 0x10u;
    EXPECT_EQ(NSNT_CAN_ERR_CRC, nsnt_can_decode(&bad, &st, &out).error);
    EXPECT_EQ(NSNT_CAN_OK, nsnt_can_decode(&f, &st, &out).error);
    // steps of 1..window are accepted, across the wrap
    uint16_t c = 6;
    for (int i = 0; i < 20; ++i) {
        c = static_cast<uint16_t>((c + 1u + static_cast<unsigned>(i) % NSNT_CAN_COUNTER_WINDOW) % 16u);
        f = encoded(mi, c);
        EXPECT_EQ(NSNT_CAN_OK, nsnt_can_decode(&f, &st, &out).error) << "counter " << c;
    }
    EXPECT_EQ(3u, st.rejected_counter);
    EXPECT_EQ(1u, st.rejected_crc);
}

TEST(CanCodec, APeriodicMessageReSyncsAfterMoreLossesThanTheWindowACommandDoesNot)
{
    nsnt_can_rx_state_t st;
    nsnt_can_rx_state_init(&st);
    nsnt_can_values_t out{};
    const uint16_t periodic = NSNT_CAN_MSG_HEARTBEAT_PC;
    nsnt_can_frame_t f = encoded(periodic, 15);
    ASSERT_EQ(NSNT_CAN_OK, nsnt_can_decode(&f, &st, &out).error);
    // 15 -> 3: three frames lost, one more than the window takes.
    f = encoded(periodic, 3);
    EXPECT_EQ(NSNT_CAN_ERR_COUNTER_STALE, nsnt_can_decode(&f, &st, &out).error);
    // A frame that does not follow the stale one does not re-sync...
    f = encoded(periodic, 9);
    EXPECT_EQ(NSNT_CAN_ERR_COUNTER_STALE, nsnt_can_decode(&f, &st, &out).error);
    // ...but the one after it does, and the stream goes on from there.
    f = encoded(periodic, 10);
    EXPECT_EQ(NSNT_CAN_OK, nsnt_can_decode(&f, &st, &out).error);
    f = encoded(periodic, 11);
    EXPECT_EQ(NSNT_CAN_OK, nsnt_can_decode(&f, &st, &out).error);
    f = encoded(periodic, 11);
    EXPECT_EQ(NSNT_CAN_ERR_COUNTER_REPEAT, nsnt_can_decode(&f, &st, &out).error) << "replays stay refused";
    EXPECT_EQ(3u, st.rejected_counter);

    const uint16_t command = NSNT_CAN_MSG_OPERATOR_COMMAND;
    f = encoded(command, 0);
    ASSERT_EQ(NSNT_CAN_OK, nsnt_can_decode(&f, &st, &out).error);
    for (uint16_t c = 8; c < 12; ++c) {
        f = encoded(command, c);
        EXPECT_EQ(NSNT_CAN_ERR_COUNTER_STALE, nsnt_can_decode(&f, &st, &out).error) << "command " << c;
    }
    f = encoded(command, 2);
    EXPECT_EQ(NSNT_CAN_OK, nsnt_can_decode(&f, &st, &out).error) << "the window from the last accepted command";
}

TEST(CanCodec, OutOfRangeFieldIsRefusedNamingIt)
{
    struct Case {
        uint16_t message;
        uint16_t signal;
        uint32_t bits;
    };
    const Case cases[] = {
        {NSNT_CAN_MSG_OPERATOR_COMMAND, NSNT_CAN_SIG_OPERATOR_COMMAND_COMMAND, 0u}, // no command 0
        {NSNT_CAN_MSG_OPERATOR_COMMAND, NSNT_CAN_SIG_OPERATOR_COMMAND_COMMAND, 6u}, // nor 6
        {NSNT_CAN_MSG_CAMERA_POSE, NSNT_CAN_SIG_CAMERA_POSE_HEADING, 31417u},       // > pi
        {NSNT_CAN_MSG_CAMERA_POSE, NSNT_CAN_SIG_CAMERA_POSE_X, 0x8000u},            // -32.768 m
        {NSNT_CAN_MSG_HEARTBEAT_DSP, NSNT_CAN_SIG_HEARTBEAT_DSP_STATE, 9u},
        {NSNT_CAN_MSG_TELEMETRY_COMMAND, NSNT_CAN_SIG_TELEMETRY_COMMAND_SCALE, 999u}, // s < 1
        {NSNT_CAN_MSG_TELEMETRY_WHEELS, NSNT_CAN_SIG_TELEMETRY_WHEELS_STOP_FACTOR, 251u},
        {NSNT_CAN_MSG_TELEMETRY_JOINTS, NSNT_CAN_SIG_TELEMETRY_JOINTS_GROUP, 7u},
    };
    for (const Case &c : cases) {
        const nsnt_can_message_t &m = nsnt_can_messages[c.message];
        nsnt_can_frame_t f = encoded(c.message, 2);
        set_raw_bits(f, m.signals[c.signal], c.bits);
        nsnt_can_rx_state_t st;
        nsnt_can_rx_state_init(&st);
        nsnt_can_values_t out = sentinel();
        const nsnt_can_result_t r = nsnt_can_decode(&f, &st, &out);
        EXPECT_EQ(NSNT_CAN_ERR_RANGE, r.error) << m.name << "." << m.signals[c.signal].name;
        EXPECT_EQ(c.signal, r.signal) << m.name;
        EXPECT_EQ(1u, st.rejected_range);
        expect_untouched(out);
    }
}

TEST(CanCodec, EncodeRefusesOutOfRangeValuesAndLeavesTheFrame)
{
    std::mt19937 rng(5u);
    nsnt_can_values_t v = random_values(NSNT_CAN_MSG_CAMERA_POSE, 0, rng);
    v.raw[NSNT_CAN_SIG_CAMERA_POSE_Y] = 40000;
    nsnt_can_frame_t f{};
    f.id = 0x123u;
    nsnt_can_result_t r = nsnt_can_encode(&v, &f);
    EXPECT_EQ(NSNT_CAN_ERR_RANGE, r.error);
    EXPECT_EQ(NSNT_CAN_SIG_CAMERA_POSE_Y, r.signal);
    EXPECT_EQ(0x123u, f.id);
    v = random_values(NSNT_CAN_MSG_CAMERA_POSE, 0, rng);
    v.raw[NSNT_CAN_SIG_COUNTER] = 16;
    EXPECT_EQ(NSNT_CAN_ERR_RANGE, nsnt_can_encode(&v, &f).error);
    v.message = NSNT_CAN_MESSAGE_COUNT;
    EXPECT_EQ(NSNT_CAN_ERR_MESSAGE, nsnt_can_encode(&v, &f).error);
    EXPECT_EQ(NSNT_CAN_ERR_NULL, nsnt_can_encode(nullptr, &f).error);
}

TEST(CanCodec, PhysicalValuesConvertWithRoundingAndRangeChecks)
{
    const nsnt_can_signal_t &x = nsnt_can_messages[NSNT_CAN_MSG_CAMERA_POSE].signals[NSNT_CAN_SIG_CAMERA_POSE_X];
    int64_t raw = 0;
    EXPECT_EQ(NSNT_CAN_OK, nsnt_can_from_phys(&x, -1.2344f, &raw));
    EXPECT_EQ(-1234, raw);
    EXPECT_EQ(NSNT_CAN_OK, nsnt_can_from_phys(&x, 1.2346f, &raw));
    EXPECT_EQ(1235, raw);
    EXPECT_NEAR(1.235, nsnt_can_to_phys(&x, raw), 1e-6);
    raw = 77;
    EXPECT_EQ(NSNT_CAN_ERR_RANGE, nsnt_can_from_phys(&x, 33.0f, &raw));
    EXPECT_EQ(NSNT_CAN_ERR_RANGE, nsnt_can_from_phys(&x, -1e30f, &raw));
    EXPECT_EQ(NSNT_CAN_ERR_NONFINITE, nsnt_can_from_phys(&x, std::numeric_limits<float>::quiet_NaN(), &raw));
    EXPECT_EQ(NSNT_CAN_ERR_NONFINITE, nsnt_can_from_phys(&x, std::numeric_limits<float>::infinity(), &raw));
    EXPECT_EQ(77, raw);
}

TEST(CanCodec, EveryErrorHasItsOwnDescription)
{
    std::set<std::string> seen;
    const std::string unknown = nsnt_can_error_str(NSNT_CAN_ERROR_COUNT);
    for (int e = 0; e < NSNT_CAN_ERROR_COUNT; ++e) {
        const std::string s = nsnt_can_error_str(static_cast<nsnt_can_error_t>(e));
        EXPECT_NE(unknown, s) << e;
        EXPECT_TRUE(seen.insert(s).second) << s;
    }
}

} // namespace
