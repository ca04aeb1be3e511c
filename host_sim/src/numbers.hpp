// numbers.hpp - how a number written by the user is read and checked, for the
// scenario file and the command line alike, so that `duration: -3` and
// `--duration -3` (or `sensors.seed` and `--seed`) follow the same rules and
// get the same words. Internal to nsnt_sim.
//
// Each function returns the value, or nothing and sets problem to what is
// wrong with the text, quoting it as written ("must be > 0, got '-3'"); the
// caller prefixes the key or option that the text belongs to.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace nsnt::sim::detail {

// 2^53: every whole number up to it is exact in a double.
inline constexpr long kExactWholeMax = 9007199254740992L;

// The largest seed (sensors.seed, --seed), so that a seed reads back as written.
inline constexpr long kSeedMax = kExactWholeMax;

// The largest --trace-every: a period count that fits any long.
inline constexpr long kTraceEveryMax = 2147483647L;

// Returns text as a finite number within the controller's float range.
// Accepted: decimal and exponent forms with an optional sign; YAML's .inf/.nan
// spellings and nan/inf are read so that the finiteness rule names them.
std::optional<double> parse_number(std::string_view text, std::string &problem);

// Returns parse_number(text), checked to be > 0.
std::optional<double> parse_positive(std::string_view text, std::string &problem);

// Returns text as a whole number in [lo, hi] ("3" and "3.0" are whole; a text
// beyond 2^53 is never rounded into the range).
std::optional<long> parse_whole(std::string_view text, long lo, long hi, std::string &problem);

} // namespace nsnt::sim::detail
