// fuzz_input.hpp - what every fuzz target of this folder shares: a reader that
// takes typed values from the fuzzer's bytes, and the check that aborts (so
// that libFuzzer records the input as a crash) when a property fails.
#ifndef NSNT_FUZZ_INPUT_HPP
#define NSNT_FUZZ_INPUT_HPP

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace nsnt::fuzz {

// Reads little-endian values from the front of the input; past its end every
// value is zero, so a short input is a valid (if dull) one.
class Input {
public:
    Input(const uint8_t *data, size_t size) : data_(data), size_(size) {}

    // Returns true while unread bytes remain.
    bool more() const { return pos_ < size_; }

    // Returns the next byte (0 past the end).
    uint32_t u8() { return pos_ < size_ ? data_[pos_++] : 0u; }

    // Returns the next 16-bit value (two statements: the bytes are read in order).
    uint32_t u16()
    {
        const uint32_t lo = u8();
        return lo | (u8() << 8);
    }

    // Returns the next 32-bit value.
    uint32_t u32()
    {
        const uint32_t lo = u16();
        return lo | (u16() << 16);
    }

    // Returns the next 32 bits as a float, any bit pattern (NaN, infinities,
    // subnormals included).
    float any_float()
    {
        const uint32_t bits = u32();
        float f;
        std::memcpy(&f, &bits, sizeof f);
        return f;
    }

private:
    const uint8_t *data_;
    size_t size_;
    size_t pos_ = 0;
};

// Aborts with a message naming the failed property when ok is false.
inline void require(bool ok, const char *target, const char *what)
{
    if (!ok) {
        std::fprintf(stderr, "%s: property failed: %s\n", target, what);
        std::abort();
    }
}

} // namespace nsnt::fuzz

#endif // NSNT_FUZZ_INPUT_HPP
