// number_format.hpp - numbers as text, locale-independent (std::to_chars):
// "%.9g" for trace.csv, the generated C literals and the numbers quoted in
// messages, and fixed decimals for the progress line. Internal to nsnt_sim.
#pragma once

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

namespace nsnt::sim::detail {

// A 128-bit unsigned integer (GCC and Clang; __extension__: outside ISO C++).
__extension__ typedef unsigned __int128 Uint128;

// 5^k for k = 0..30 (5^30 < 2^70).
inline constexpr std::array<Uint128, 31> kPowersOf5 = [] {
    std::array<Uint128, 31> powers{};
    Uint128 p = 1u;
    for (Uint128 &entry : powers) {
        entry = p;
        p *= 5u;
    }
    return powers;
}();

// Returns the 9 significant digits of |value| > 0, correctly rounded (ties to
// even, as printf), in digits (10^8 <= digits < 10^9) and its decimal exponent
// in exponent (|value| ~ digits * 10^(exponent - 8)); false when |value| is
// outside [1e-21, 1e9), where the exact product below could overflow 128 bits.
// Exact integer arithmetic: |value| = m 2^q, so |value| 10^(8-e) =
// m 5^(8-e) 2^(q+8-e), a 128-bit product shifted right, whose remainder
// decides the rounding.
inline bool g9_digits(double value, std::uint64_t &digits, int &exponent) {
    const double a = std::fabs(value);
    if (!(a >= 1e-21 && a < 1e9)) {
        return false;
    }
    std::uint64_t bits = 0;
    std::memcpy(&bits, &a, sizeof bits);
    const int biased = static_cast<int>(bits >> 52); // a > 0 and normal here
    const std::uint64_t m = (bits & ((std::uint64_t{1} << 52) - 1u)) | (std::uint64_t{1} << 52);
    const int q = biased - 1075;          // a = m 2^q
    const int log2_floor = biased - 1023; // floor(log2(a))
    // floor(log2_floor log10(2)) (78913 / 2^18 ~ log10(2)): floor(log10(a)) or one
    // less; corrected below.
    int e = (log2_floor * 78913) >> 18;
    for (int attempt = 0; attempt < 3; ++attempt) {
        const int k = 8 - e; // 0..30 over the range above
        if (k < 0 || k > 30) {
            return false;
        }
        const Uint128 x = static_cast<Uint128>(m) * kPowersOf5[static_cast<std::size_t>(k)]; // < 2^53 5^30 < 2^123
        const int shift = -(q + k);                                                          // > 0 over the range above
        if (shift <= 0 || shift >= 127) {
            return false;
        }
        auto d = static_cast<std::uint64_t>(x >> shift);
        const Uint128 rest = x & ((static_cast<Uint128>(1) << shift) - 1u);
        const Uint128 half = static_cast<Uint128>(1) << (shift - 1);
        if (d < 100000000u) {
            --e; // the guess was one high
            continue;
        }
        if (d >= 1000000000u) {
            ++e; // one low
            continue;
        }
        if (rest > half || (rest == half && (d & 1u) != 0)) {
            ++d;
        }
        if (d == 1000000000u) {
            d = 100000000u; // 999999999.5 rounds up a decade
            ++e;
        }
        digits = d;
        exponent = e;
        return true;
    }
    return false;
}

// "00", "01", ..., "99" back to back: two digits per look-up.
inline constexpr std::array<char, 200> kDigitPairs = [] {
    std::array<char, 200> pairs{};
    for (std::size_t i = 0; i < 100u; ++i) {
        pairs[2u * i] = static_cast<char>('0' + i / 10u);
        pairs[2u * i + 1u] = static_cast<char>('0' + i % 10u);
    }
    return pairs;
}();

// Returns a pointer past the last char written: value as %.9g, or "nan"/"inf"/"-inf".
// The trace's hot path: digits by g9_digits, laid out by printf's %g rules (fixed
// notation for exponents -4..8, else d.dddde+XX; trailing zeros dropped); other
// magnitudes by std::to_chars, which gives the same text more slowly.
inline char *format_g9(char *first, char *last, double value) {
    if (!std::isfinite(value)) {
        const char *text = std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
        const std::size_t len = std::strlen(text);
        std::memcpy(first, text, len);
        return first + len;
    }
    if (value == 0.0) {
        if (std::signbit(value)) {
            *first++ = '-';
        }
        *first++ = '0';
        return first;
    }
    std::uint64_t d = 0;
    int e = 0;
    if (last - first < 24 || !g9_digits(value, d, e)) {
        return std::to_chars(first, last, value, std::chars_format::general, 9).ptr;
    }
    // The nine digits: the first alone, then four pairs from a table of "00".."99".
    char text[9];
    const auto first_digit = static_cast<std::uint32_t>(d / 100000000u);
    const auto rest = static_cast<std::uint32_t>(d % 100000000u);
    text[0] = static_cast<char>('0' + first_digit);
    const std::uint32_t high = rest / 10000u;
    const std::uint32_t low = rest % 10000u;
    std::memcpy(text + 1, &kDigitPairs[2u * (high / 100u)], 2);
    std::memcpy(text + 3, &kDigitPairs[2u * (high % 100u)], 2);
    std::memcpy(text + 5, &kDigitPairs[2u * (low / 100u)], 2);
    std::memcpy(text + 7, &kDigitPairs[2u * (low % 100u)], 2);
    int n = 9; // significant digits left once trailing zeros are dropped
    while (n > 1 && text[n - 1] == '0') {
        --n;
    }
    char *p = first;
    if (value < 0.0) {
        *p++ = '-';
    }
    if (e >= 0 && e <= 8) {
        // ddd.ddd: e + 1 digits before the point
        for (int i = 0; i <= e; ++i) {
            *p++ = text[i];
        }
        if (n > e + 1) {
            *p++ = '.';
            for (int i = e + 1; i < n; ++i) {
                *p++ = text[i];
            }
        }
    } else if (e >= -4 && e < 0) {
        // 0.000ddd: -e - 1 zeros after the point
        *p++ = '0';
        *p++ = '.';
        for (int i = 0; i < -e - 1; ++i) {
            *p++ = '0';
        }
        for (int i = 0; i < n; ++i) {
            *p++ = text[i];
        }
    } else {
        // d.ddde-XX, or 1e+09 from a rounding up (the range of g9_digits keeps |e| < 100)
        *p++ = text[0];
        if (n > 1) {
            *p++ = '.';
            for (int i = 1; i < n; ++i) {
                *p++ = text[i];
            }
        }
        const int x = e < 0 ? -e : e;
        *p++ = 'e';
        *p++ = e < 0 ? '-' : '+';
        *p++ = static_cast<char>('0' + x / 10);
        *p++ = static_cast<char>('0' + x % 10);
    }
    return p;
}

// Returns value as %.9g text (C locale), or "nan"/"inf"/"-inf".
inline std::string g9_text(double value) {
    char text[32]; // format_g9 writes at most 16 chars
    return std::string(text, format_g9(text, text + sizeof text, value));
}

// Returns value with `decimals` digits after the point (C locale "%.*f"), or "nan"/"inf"/"-inf".
inline std::string fixed_text(double value, int decimals) {
    if (!std::isfinite(value)) {
        return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
    }
    char text[400]; // DBL_MAX has 309 digits before the point
    const std::to_chars_result end = std::to_chars(text, text + sizeof text, value, std::chars_format::fixed, decimals);
    return end.ec == std::errc() ? std::string(text, end.ptr) : g9_text(value);
}

} // namespace nsnt::sim::detail
