// fuzz_frames.hpp - a CAN frame from the fuzzer's bytes, for the codec and
// link targets. Frames of any identifier, length and cell value are possible;
// flag bits steer part of them to a known message with its length and a
// correct CRC, so that the fuzzer reaches the range, multiplexer and counter
// checks behind the CRC without having to guess a CRC-8.
#ifndef NSNT_FUZZ_FRAMES_HPP
#define NSNT_FUZZ_FRAMES_HPP

#include "fuzz_input.hpp"

extern "C" {
#include "nsnt/can/codec.h"
}

namespace nsnt::fuzz {

// Bytes one frame takes from the input (the seed corpus is made of these).
inline constexpr size_t kFrameRecordBytes = 12;

// Flag bits of a frame record's third byte; its high nibble is the DLC (0..15).
inline constexpr uint32_t kFrameExtended = 0x01u; // a 29-bit identifier (the set refuses it)
inline constexpr uint32_t kFrameKnownId = 0x02u;  // the identifier and DLC of message (id mod count)
inline constexpr uint32_t kFrameFixCrc = 0x04u;   // data[0] set to the frame's correct CRC
inline constexpr uint32_t kFrameWideCell = 0x08u; // data[7] above 255 (a cell that is not a byte)

// Returns the frame of the next record: u16 id, u8 flags|dlc<<4, u8 high
// identifier bits (extended only), 8 data bytes.
inline nsnt_can_frame_t read_frame(Input &in)
{
    nsnt_can_frame_t f{};
    const uint32_t id16 = in.u16();
    const uint32_t flags = in.u8();
    const uint32_t id_high = in.u8();
    for (uint16_t &cell : f.data) {
        cell = static_cast<uint16_t>(in.u8());
    }
    f.dlc = static_cast<uint16_t>(flags >> 4);
    if ((flags & kFrameKnownId) != 0u) {
        const nsnt_can_message_t &m = nsnt_can_messages[id16 % NSNT_CAN_MESSAGE_COUNT];
        f.id = m.id;
        f.dlc = m.dlc;
    } else if ((flags & kFrameExtended) != 0u) {
        f.id = (id16 | (id_high << 16)) & 0x1FFFFFFFu;
        f.extended = 1;
    } else {
        f.id = id16 & NSNT_CAN_STD_ID_MAX;
    }
    if ((flags & kFrameWideCell) != 0u) {
        f.data[7] = static_cast<uint16_t>(f.data[7] + 256u);
    }
    if ((flags & kFrameFixCrc) != 0u) {
        f.data[0] = nsnt_can_frame_crc(f.id, f.data);
    }
    return f;
}

// Appends f as a frame record that read_frame() gives back unchanged (an
// 11-bit identifier, no flag: the seed corpus's frames).
template <typename Bytes>
void write_frame(const nsnt_can_frame_t &f, Bytes &out)
{
    out.push_back(static_cast<uint8_t>(f.id & 0xFFu));
    out.push_back(static_cast<uint8_t>((f.id >> 8) & 0xFFu));
    out.push_back(static_cast<uint8_t>(f.dlc << 4));
    out.push_back(0u);
    for (uint16_t cell : f.data) {
        out.push_back(static_cast<uint8_t>(cell));
    }
}

// Returns true when a decoded message's values are the frame's message and
// every present signal lies within the DBC's range.
inline bool values_in_range(const nsnt_can_frame_t &f, const nsnt_can_values_t &v)
{
    if (v.message >= NSNT_CAN_MESSAGE_COUNT || nsnt_can_messages[v.message].id != f.id) {
        return false;
    }
    const nsnt_can_message_t &m = nsnt_can_messages[v.message];
    for (uint16_t i = 0; i < m.n_signals; ++i) {
        if ((v.present & (1uL << i)) != 0u && (v.raw[i] < m.signals[i].raw_min || v.raw[i] > m.signals[i].raw_max)) {
            return false;
        }
    }
    return true;
}

} // namespace nsnt::fuzz

#endif // NSNT_FUZZ_FRAMES_HPP
