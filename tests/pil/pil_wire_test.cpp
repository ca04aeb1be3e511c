// The PIL protocol's frames and records (ports/arm_mps2/pil_wire.h): every
// field survives the trip, and a damaged or malformed frame is refused.
#include <gtest/gtest.h>

extern "C" {
#include "pil_wire.h"
}

#include <cmath>
#include <cstring>
#include <vector>

namespace {

std::vector<unsigned char> buffer()
{
    return std::vector<unsigned char>(PIL_WIRE_MAX_FRAME);
}

pil_config_t sample_config(std::uint16_t n)
{
    pil_config_t c{};
    c.core = NSNT_CORE_FIXED;
    c.controller.model.n_trailers = n;
    for (std::uint16_t i = 0; i < n; ++i) {
        c.controller.model.L_m[i] = 0.3f + 0.01f * i;
        c.controller.model.Lh_m[i] = -0.1f - 0.001f * i;
        c.controller.joint_limit_rad[i] = 1.5f + 0.002f * i;
    }
    c.controller.tractor = {0.05f, 0.4f, 12.5f};
    c.controller.outer.law = NSNT_LAW_KANAYAMA;
    c.controller.outer.samson = {90.0f, 1.0f};
    c.controller.outer.kanayama = {1.5f, 25.0f, 3.25f};
    c.controller.reference.kind = NSNT_REF_LINE;
    c.controller.reference.direction = NSNT_DIR_BACKWARD;
    c.controller.reference.lissajous = {1.0f, 2.0f, 0.1f, 0.2f, 0.3f, 0.4f, -5.0f, 6.0f};
    c.controller.reference.line = {1.5f, -2.5f, 0.75f, 0.2f};
    c.controller.rate_hz = 100.0f;
    return c;
}

// Seals what w holds and returns a reader of the frame, checked.
pil_reader_t sealed(std::vector<unsigned char> &frame, pil_writer_t &w, pil_frame_type_t type, std::uint32_t seq)
{
    const std::uint32_t n = pil_frame_seal(&w, type, seq);
    EXPECT_EQ(n, PIL_WIRE_HEADER_BYTES + w.length + PIL_WIRE_CHECK_BYTES);
    std::uint16_t got_type = 0;
    std::uint32_t got_seq = 0, length = 0;
    EXPECT_EQ(pil_frame_header(frame.data(), &got_type, &got_seq, &length), 1);
    EXPECT_EQ(got_type, type);
    EXPECT_EQ(got_seq, seq);
    EXPECT_EQ(length, w.length);
    EXPECT_EQ(pil_frame_check(frame.data(), length), 1);
    return pil_payload_reader(frame.data(), length);
}

TEST(PilWire, ConfigRoundTripsEveryField)
{
    auto frame = buffer();
    const pil_config_t c = sample_config(NSNT_MAX_TRAILERS);
    pil_writer_t w = pil_payload_writer(frame.data(), static_cast<std::uint32_t>(frame.size()));
    pil_encode_config(&w, &c);
    ASSERT_EQ(w.overflow, 0);
    pil_reader_t r = sealed(frame, w, PIL_FRAME_CONFIG, 7);
    pil_config_t d{};
    ASSERT_EQ(pil_decode_config(&r, &d, PIL_WIRE_MAX_TRAILERS), 1);
    // The records are plain data filled field by field: equal bytes, equal records.
    EXPECT_EQ(std::memcmp(&c, &d, sizeof c), 0);
}

TEST(PilWire, InputsAndOutputsRoundTrip)
{
    auto frame = buffer();
    pil_inputs_t in{};
    in.time_us = 4294967290u;
    in.valid = PIL_VALID_JOINTS | PIL_VALID_WHEELS;
    in.n_beta = 3;
    in.beta_rad[0] = 0.1f;
    in.beta_rad[1] = -0.2f;
    in.beta_rad[2] = std::nanf("");
    in.q_N = {3.0f, -1.0f, 2.0f};
    in.wheel_right_radps = 5.5f;
    in.wheel_left_radps = -4.25f;
    pil_writer_t w = pil_payload_writer(frame.data(), static_cast<std::uint32_t>(frame.size()));
    pil_encode_inputs(&w, &in);
    pil_reader_t r = sealed(frame, w, PIL_FRAME_INPUTS, 1);
    pil_inputs_t d{};
    ASSERT_EQ(pil_decode_inputs(&r, &d, NSNT_MAX_TRAILERS), 1);
    EXPECT_EQ(std::memcmp(&in, &d, sizeof in), 0); // the NaN's bits too

    pil_outputs_t out{};
    out.status = NSNT_ERR_SENSOR;
    out.command_right_radps = 1.25f;
    out.command_left_radps = -1.5f;
    nsnt_telemetry_t &t = out.telemetry;
    t.step = 123456u;
    t.t_s = 1234.56f;
    t.ref = {{0.5f, 1.5f, 2.5f}, {0.25f, -0.75f}};
    t.q_N = {0.4f, 1.4f, 2.4f};
    t.n_trailers = 2;
    t.beta_rad[0] = 0.01f;
    t.beta_rad[1] = 0.02f;
    t.e_N = {0.1f, 0.2f, 0.3f};
    t.phi = {1.0f, 2.0f};
    t.u0_raw = {3.0f, 4.0f};
    t.u0_cmd = {5.0f, 6.0f};
    t.scale = 1.75f;
    t.wheel_right_radps = 7.0f;
    t.wheel_left_radps = 8.0f;
    t.jackknife_joints = 1;
    t.faults = NSNT_FAULT_SENSOR | NSNT_FAULT_JOINT_LIMIT;
    t.estimated = 1;
    t.camera_fused = 2;
    t.camera_accepted = 99;
    t.camera_rejected = 3;
    t.stop_factor = 0.5f;
    t.status = NSNT_ERR_SENSOR;
    w = pil_payload_writer(frame.data(), static_cast<std::uint32_t>(frame.size()));
    pil_encode_outputs(&w, &out);
    r = sealed(frame, w, PIL_FRAME_OUTPUTS, 2);
    pil_outputs_t e{};
    ASSERT_EQ(pil_decode_outputs(&r, &e, NSNT_MAX_TRAILERS), 1);
    EXPECT_EQ(std::memcmp(&out, &e, sizeof out), 0);
}

TEST(PilWire, ReadyRoundTrips)
{
    auto frame = buffer();
    pil_ready_t ready{};
    ready.stage = PIL_STAGE_INIT;
    ready.check = {NSNT_ERR_GAIN, 3, NSNT_WARN_A2_MIXED_SIGNS};
    ready.max_trailers = 20;
    ready.begin_marker = 0x12345u;
    pil_writer_t w = pil_payload_writer(frame.data(), static_cast<std::uint32_t>(frame.size()));
    pil_encode_ready(&w, &ready);
    pil_reader_t r = sealed(frame, w, PIL_FRAME_READY, 0);
    pil_ready_t d{};
    ASSERT_EQ(pil_decode_ready(&r, &d), 1);
    EXPECT_EQ(d.stage, PIL_STAGE_INIT);
    EXPECT_EQ(d.check.status, NSNT_ERR_GAIN);
    EXPECT_EQ(d.check.trailer_index, 3);
    EXPECT_EQ(d.check.warnings, NSNT_WARN_A2_MIXED_SIGNS);
    EXPECT_EQ(d.max_trailers, 20u);
    EXPECT_EQ(d.begin_marker, 0x12345u);
}

TEST(PilWire, EveryFlippedBitIsCaught)
{
    auto frame = buffer();
    const pil_config_t c = sample_config(3);
    pil_writer_t w = pil_payload_writer(frame.data(), static_cast<std::uint32_t>(frame.size()));
    pil_encode_config(&w, &c);
    const std::uint32_t n = pil_frame_seal(&w, PIL_FRAME_CONFIG, 0);
    for (std::uint32_t byte = 0; byte < n; ++byte) {
        for (int bit = 0; bit < 8; ++bit) {
            auto copy = frame;
            copy[byte] ^= static_cast<unsigned char>(1u << bit);
            std::uint16_t type = 0;
            std::uint32_t seq = 0, length = 0;
            const bool header_ok = pil_frame_header(copy.data(), &type, &seq, &length) == 1;
            const bool accepted = header_ok && length == w.length && pil_frame_check(copy.data(), length) == 1;
            EXPECT_FALSE(accepted) << "byte " << byte << " bit " << bit;
        }
    }
}

TEST(PilWire, MalformedRecordsAreRefused)
{
    auto frame = buffer();
    pil_writer_t w = pil_payload_writer(frame.data(), static_cast<std::uint32_t>(frame.size()));
    const pil_config_t c = sample_config(3);
    pil_encode_config(&w, &c);
    pil_config_t d{};
    // Cut short by one byte.
    pil_reader_t r = pil_payload_reader(frame.data(), w.length - 1);
    EXPECT_EQ(pil_decode_config(&r, &d, PIL_WIRE_MAX_TRAILERS), 0);
    // One byte too many.
    r = pil_payload_reader(frame.data(), w.length + 1);
    EXPECT_EQ(pil_decode_config(&r, &d, PIL_WIRE_MAX_TRAILERS), 0);
    // More trailers than the decoder takes, told without decoding.
    r = pil_payload_reader(frame.data(), w.length);
    EXPECT_EQ(pil_config_trailers(&r), 3);
    EXPECT_EQ(pil_decode_config(&r, &d, 2), 0);
    r = pil_payload_reader(frame.data(), 5); // too short to hold the count
    EXPECT_EQ(pil_config_trailers(&r), 0);
    // An unknown law (the word after core (4 bytes), n (2), 2n floats and the tractor's 3).
    auto bad = frame;
    bad[PIL_WIRE_HEADER_BYTES + 6 + 4 * (2 * 3 + 3)] = 7;
    r = pil_payload_reader(bad.data(), w.length);
    EXPECT_EQ(pil_decode_config(&r, &d, PIL_WIRE_MAX_TRAILERS), 0);
    // No trailers.
    pil_inputs_t in{};
    in.n_beta = 0;
    w = pil_payload_writer(frame.data(), static_cast<std::uint32_t>(frame.size()));
    pil_encode_inputs(&w, &in);
    r = pil_payload_reader(frame.data(), w.length);
    pil_inputs_t di{};
    EXPECT_EQ(pil_decode_inputs(&r, &di, NSNT_MAX_TRAILERS), 0);
}

TEST(PilWire, HeaderRefusesBadMagicAndLength)
{
    auto frame = buffer();
    pil_writer_t w = pil_payload_writer(frame.data(), static_cast<std::uint32_t>(frame.size()));
    ASSERT_GT(pil_frame_seal(&w, PIL_FRAME_END, 5), 0u);
    std::uint16_t type = 0;
    std::uint32_t seq = 0, length = 0;
    ASSERT_EQ(pil_frame_header(frame.data(), &type, &seq, &length), 1);
    auto bad = frame;
    bad[0] = 'n'; // console text, not a frame
    EXPECT_EQ(pil_frame_header(bad.data(), &type, &seq, &length), 0);
    bad = frame;
    bad[11] = 0x7F; // a payload far longer than any record
    EXPECT_EQ(pil_frame_header(bad.data(), &type, &seq, &length), 0);
    // A writer whose payload does not fit is not sealed.
    std::vector<unsigned char> small(PIL_WIRE_HEADER_BYTES + PIL_WIRE_CHECK_BYTES + 8);
    w = pil_payload_writer(small.data(), static_cast<std::uint32_t>(small.size()));
    const pil_config_t c = sample_config(3);
    pil_encode_config(&w, &c);
    EXPECT_EQ(w.overflow, 1);
    EXPECT_EQ(pil_frame_seal(&w, PIL_FRAME_CONFIG, 0), 0u);
}

} // namespace
