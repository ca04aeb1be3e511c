// pc_frame.hpp - encodes the frames a PC sends, for the tests of the DSP
// side of the link (hal/can/link) and of the backends that run it.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <utility>

#include <gtest/gtest.h>

extern "C" {
#include "nsnt/can/codec.h"
#include "nsnt/can/messages.h"
}

// Encodes a PC frame of message mi with counter (taken modulo the counter
// signal's range, as a sender's counter wraps) and the given raw signals.
inline nsnt_can_frame_t frame(uint16_t mi, uint16_t counter, std::initializer_list<std::pair<uint16_t, int64_t>> raws)
{
    nsnt_can_values_t v{};
    v.message = mi;
    v.raw[NSNT_CAN_SIG_COUNTER] = counter % (nsnt_can_messages[mi].signals[NSNT_CAN_SIG_COUNTER].raw_max + 1);
    for (const auto &r : raws) {
        v.raw[r.first] = r.second;
    }
    nsnt_can_frame_t f{};
    const nsnt_can_result_t r = nsnt_can_encode(&v, &f);
    EXPECT_EQ(r.error, NSNT_CAN_OK) << nsnt_can_messages[mi].name << ": " << nsnt_can_error_str(r.error);
    return f;
}
