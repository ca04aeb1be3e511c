// echo.hpp - user text quoted back in an error message (a scenario value, a
// command-line word), cut to a length a terminal line can hold, so that a
// megabyte-long value gives a one-line message. Internal to nsnt_sim.
#pragma once

#include "utf8.hpp"

#include <cstddef>
#include <string>
#include <string_view>

namespace nsnt::sim::detail {

// The most characters of user text a message quotes; longer text is cut there and "..." appended.
inline constexpr std::size_t kEchoMaxChars = 80;

// Returns text cut after kEchoMaxChars characters (a character: one well-formed
// UTF-8 sequence, or one stray byte), with "..." appended when it was cut.
inline std::string echo_cut(std::string_view text) {
    std::size_t at = 0;
    for (std::size_t chars = 0; at < text.size(); ++chars) {
        if (chars == kEchoMaxChars) {
            return std::string(text.substr(0, at)) + "...";
        }
        const std::size_t n = utf8_sequence_length(text, at);
        at += n == 0 ? 1 : n;
    }
    return std::string(text);
}

// Returns echo_cut(text) in single quotes: 'text'.
inline std::string echo_quoted(std::string_view text) {
    return "'" + echo_cut(text) + "'";
}

} // namespace nsnt::sim::detail
