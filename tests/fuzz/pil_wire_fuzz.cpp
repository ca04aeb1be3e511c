// pil_wire_fuzz.cpp - libFuzzer target: the PIL protocol's frames and records
// (ports/arm_mps2/pil_wire.h), which both ends of nsnt-sim --pil decode.
//
// The first byte picks what the rest is: a whole frame for the header and
// checksum readers, or a record's payload for one of the four decoders (the
// target seals it into a frame itself, so the decoders are reached without
// guessing a checksum). Properties: the header reader accepts only payload
// lengths up to PIL_WIRE_MAX_PAYLOAD; a payload a decoder accepts encodes
// again into a payload that decodes and encodes to the same bytes; a sealed
// frame's header gives back its type, sequence and length, its checksum
// holds, and a change of any one payload byte breaks it.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "fuzz_input.hpp"
#include "pil_wire.h"

namespace {

constexpr const char *kTarget = "pil_wire_fuzz";

using Bytes = std::vector<unsigned char>;

// Returns the payload that encode writes (encode: a function of a writer).
template <typename Encode>
Bytes encoded(Encode encode)
{
    Bytes frame(PIL_WIRE_MAX_FRAME);
    pil_writer_t w = pil_payload_writer(frame.data(), static_cast<uint32_t>(frame.size()));
    encode(&w);
    nsnt::fuzz::require(w.overflow == 0, kTarget, "an accepted record fits the largest frame again");
    return Bytes(w.bytes, w.bytes + w.length);
}

// Returns a reader of payload (which outlives it).
pil_reader_t reader_of(const Bytes &payload)
{
    pil_reader_t r{};
    r.bytes = payload.data();
    r.length = static_cast<uint32_t>(payload.size());
    return r;
}

// Checks decode/encode of one record type on payload: decode(payload) -> R,
// then encode(R) must decode and encode to the same bytes.
template <typename Record, typename Decode, typename Encode>
void check_record(const Bytes &payload, Decode decode, Encode encode)
{
    Record first{};
    pil_reader_t r = reader_of(payload);
    if (decode(&r, &first) == 0) {
        return;
    }
    const Bytes again = encoded([&](pil_writer_t *w) { encode(w, &first); });
    Record second{};
    pil_reader_t r2 = reader_of(again);
    nsnt::fuzz::require(decode(&r2, &second) == 1, kTarget, "an encoded accepted record decodes");
    const Bytes third = encoded([&](pil_writer_t *w) { encode(w, &second); });
    nsnt::fuzz::require(third == again, kTarget, "decode and encode are each other's inverse on encoded records");
}

// Checks the frame readers on raw bytes.
void check_raw_frame(const Bytes &bytes)
{
    if (bytes.size() < PIL_WIRE_HEADER_BYTES) {
        return;
    }
    uint16_t type = 0u;
    uint32_t sequence = 0u, length = 0u;
    if (pil_frame_header(bytes.data(), &type, &sequence, &length) == 0) {
        return;
    }
    nsnt::fuzz::require(length <= PIL_WIRE_MAX_PAYLOAD, kTarget, "an accepted header's payload fits a frame");
    if (bytes.size() >= PIL_WIRE_HEADER_BYTES + length + PIL_WIRE_CHECK_BYTES) {
        (void)pil_frame_check(bytes.data(), length);
    }
}

// Seals payload as a frame of type and checks what the readers give back.
void check_sealed(const Bytes &payload, pil_frame_type_t type, uint32_t sequence, uint32_t flip)
{
    Bytes frame(PIL_WIRE_MAX_FRAME);
    pil_writer_t w = pil_payload_writer(frame.data(), static_cast<uint32_t>(frame.size()));
    if (payload.size() > PIL_WIRE_MAX_PAYLOAD) {
        return;
    }
    if (!payload.empty()) {
        std::memcpy(frame.data() + PIL_WIRE_HEADER_BYTES, payload.data(), payload.size());
    }
    w.length += static_cast<uint32_t>(payload.size());
    const uint32_t total = pil_frame_seal(&w, type, sequence);
    nsnt::fuzz::require(total == PIL_WIRE_HEADER_BYTES + payload.size() + PIL_WIRE_CHECK_BYTES, kTarget,
                        "a sealed frame is header, payload and checksum");
    uint16_t got_type = 0u;
    uint32_t got_sequence = 0u, got_length = 0u;
    nsnt::fuzz::require(pil_frame_header(frame.data(), &got_type, &got_sequence, &got_length) == 1, kTarget,
                        "a sealed frame's header is accepted");
    nsnt::fuzz::require(got_type == static_cast<uint16_t>(type) && got_sequence == sequence &&
                            got_length == payload.size(),
                        kTarget, "a sealed frame's header gives back its type, sequence and length");
    nsnt::fuzz::require(pil_frame_check(frame.data(), got_length) == 1, kTarget, "a sealed frame's checksum holds");
    if (!payload.empty()) {
        frame[PIL_WIRE_HEADER_BYTES + flip % payload.size()] ^= 0x01u;
        nsnt::fuzz::require(pil_frame_check(frame.data(), got_length) == 0, kTarget,
                            "a change of one payload byte breaks the checksum");
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size == 0u) {
        return 0;
    }
    const uint32_t selector = data[0];
    const Bytes rest(data + 1, data + size);
    // A target built for fewer trailers than the host: 1..NSNT_MAX_TRAILERS.
    const uint32_t max_trailers = 1u + (selector >> 3) % NSNT_MAX_TRAILERS;
    switch (selector % 5u) {
    case 0u:
        check_raw_frame(rest);
        break;
    case 1u:
        check_record<pil_config_t>(
            rest, [&](pil_reader_t *r, pil_config_t *c) { return pil_decode_config(r, c, max_trailers); },
            pil_encode_config);
        break;
    case 2u:
        check_record<pil_ready_t>(rest, pil_decode_ready, pil_encode_ready);
        break;
    case 3u:
        check_record<pil_inputs_t>(
            rest, [&](pil_reader_t *r, pil_inputs_t *in) { return pil_decode_inputs(r, in, max_trailers); },
            pil_encode_inputs);
        break;
    default:
        check_record<pil_outputs_t>(
            rest, [&](pil_reader_t *r, pil_outputs_t *out) { return pil_decode_outputs(r, out, max_trailers); },
            pil_encode_outputs);
        break;
    }
    check_sealed(rest, static_cast<pil_frame_type_t>(1u + selector % 6u), static_cast<uint32_t>(size) * 2654435761u,
                 selector);
    return 0;
}
