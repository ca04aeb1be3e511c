// can_decode_fuzz.cpp - libFuzzer target: nsnt_can_decode on arbitrary frames,
// without a counter state and with one (a fresh state per input, then every
// frame of the input through it, so replays and counter jumps are reached).
//
// Properties: every verdict is a known error code with a description; a frame
// that decodes is its message, with every signal in range, and it encodes
// again into a frame that decodes to the same values; a refusal counted by a
// state moves exactly one of its refusal counts, a decoded frame none.
// (Values, not bytes: the crc signal is recomputed by the encoder.)
#include <cstddef>
#include <cstdint>

#include "fuzz_frames.hpp"

namespace {

constexpr const char *kTarget = "can_decode_fuzz";

// Returns the sum of a state's refusal counts (each wraps at 2^16).
uint32_t refusals(const nsnt_can_rx_state_t &s)
{
    return static_cast<uint32_t>(s.rejected_crc) + s.rejected_counter + s.rejected_range + s.rejected_format;
}

// Checks the properties of one decode of f (with or without a state).
void check_decode(const nsnt_can_frame_t &f, nsnt_can_rx_state_t *state)
{
    using nsnt::fuzz::require;
    const uint32_t before = state != nullptr ? refusals(*state) : 0u;
    nsnt_can_values_t v{};
    const nsnt_can_result_t r = nsnt_can_decode(&f, state, &v);
    require(r.error < NSNT_CAN_ERROR_COUNT, kTarget, "the verdict is a known error code");
    require(nsnt_can_error_str(r.error) != nullptr, kTarget, "every verdict has a description");
    if (state != nullptr) {
        const uint32_t moved = (refusals(*state) - before) & 0xFFFFu;
        require(moved == (r.error == NSNT_CAN_OK ? 0u : 1u), kTarget,
                "a state counts each refusal once and a decoded frame not at all");
    }
    if (r.error != NSNT_CAN_OK) {
        return;
    }
    require(nsnt::fuzz::values_in_range(f, v), kTarget, "a decoded frame is its message, every signal in range");
    nsnt_can_frame_t again{};
    require(nsnt_can_encode(&v, &again).error == NSNT_CAN_OK, kTarget, "decoded values encode again");
    require(again.id == f.id && again.dlc == f.dlc, kTarget, "the encoded frame has the identifier and length");
    nsnt_can_values_t w{};
    require(nsnt_can_decode(&again, nullptr, &w).error == NSNT_CAN_OK || nsnt_can_messages[v.message].is_command,
            kTarget, "the encoded frame of a periodic message decodes without a state");
    if (!nsnt_can_messages[v.message].is_command) {
        // The crc is the encoder's own: it covers the frame's unused bits,
        // which the decoder does not require to be zero and the encoder clears.
        for (uint16_t i = NSNT_CAN_SIG_CRC + 1u; i < nsnt_can_messages[v.message].n_signals; ++i) {
            require(w.raw[i] == v.raw[i] || (v.present & (1uL << i)) == 0u, kTarget,
                    "decode(encode(values)) gives the values back");
        }
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    nsnt::fuzz::Input in(data, size);
    nsnt_can_rx_state_t state;
    nsnt_can_rx_state_init(&state);
    do {
        const nsnt_can_frame_t f = nsnt::fuzz::read_frame(in);
        check_decode(f, nullptr);
        check_decode(f, &state);
    } while (in.more());
    return 0;
}
