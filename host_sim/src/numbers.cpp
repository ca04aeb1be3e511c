// Reading and checking numbers written by the user; see numbers.hpp.
#include "numbers.hpp"

#include "echo.hpp"

#include <cfloat>
#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

namespace nsnt::sim::detail {

namespace {

// Returns text quoted for a message (cut to kEchoMaxChars).
std::string quoted(std::string_view text) {
    return echo_quoted(text);
}

// Returns true when text is a plain whole number literal: an optional sign and digits only.
bool is_integer_literal(std::string_view text) {
    if (!text.empty() && (text.front() == '+' || text.front() == '-')) {
        text.remove_prefix(1);
    }
    if (text.empty()) {
        return false;
    }
    for (const char c : text) {
        if (c < '0' || c > '9') {
            return false;
        }
    }
    return true;
}

// How a text read as a double came out.
enum class Read {
    kOk,
    kNotANumber,
    kHuge
};

// Reads the whole of text into value (correctly rounded, locale-independent).
Read to_double(std::string_view text, double &value) {
    bool negative = false;
    std::string_view body = text;
    if (!body.empty() && (body.front() == '+' || body.front() == '-')) {
        negative = body.front() == '-';
        body.remove_prefix(1);
    }
    if (body.empty() || body.front() == '+' || body.front() == '-') {
        return Read::kNotANumber;
    }
    // YAML's spellings of the infinities and of NaN (NaN takes no sign there).
    if (body == ".inf" || body == ".Inf" || body == ".INF") {
        value = negative ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
        return Read::kOk;
    }
    if (text == ".nan" || text == ".NaN" || text == ".NAN") {
        value = std::numeric_limits<double>::quiet_NaN();
        return Read::kOk;
    }
    const char *end = body.data() + body.size();
    double magnitude = 0.0;
    auto [ptr, ec] = std::from_chars(body.data(), end, magnitude);
    if (ec == std::errc::result_out_of_range && ptr == end) {
        // Beyond a double either way: huge is an error, tiny is what the
        // float controller would read as 0 anyway.
        long double wide = 0.0L;
        const auto [wide_ptr, wide_ec] = std::from_chars(body.data(), end, wide);
        if (wide_ec != std::errc() || wide_ptr != end || std::fabs(wide) > 1.0L) {
            return Read::kHuge;
        }
        magnitude = static_cast<double>(wide);
        ec = std::errc();
    }
    if (ec != std::errc() || ptr != end) {
        return Read::kNotANumber;
    }
    value = negative ? -magnitude : magnitude;
    return Read::kOk;
}

} // namespace

std::optional<double> parse_number(std::string_view text, std::string &problem) {
    double value = 0.0;
    const Read read = to_double(text, value);
    if (read == Read::kNotANumber) {
        problem = "expected a number, got " + quoted(text);
        return std::nullopt;
    }
    if (read == Read::kOk && !std::isfinite(value)) {
        problem = "must be a finite number, got " + quoted(text);
        return std::nullopt;
    }
    // The controller works in float: a value that overflows it is out of range.
    if (read == Read::kHuge || std::fabs(value) > static_cast<double>(FLT_MAX)) {
        problem = "is out of the controller's float range: " + quoted(text);
        return std::nullopt;
    }
    return value;
}

std::optional<double> parse_positive(std::string_view text, std::string &problem) {
    const std::optional<double> value = parse_number(text, problem);
    if (value && !(*value > 0.0)) {
        problem = "must be > 0, got " + quoted(text);
        return std::nullopt;
    }
    return value;
}

std::optional<long> parse_whole(std::string_view text, long lo, long hi, std::string &problem) {
    const std::string range_problem =
        "must be a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + quoted(text);
    if (is_integer_literal(text)) {
        // Read exactly: no rounding through a double.
        const std::string_view digits = text.front() == '+' ? text.substr(1) : text;
        long value = 0;
        const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
        if (ec != std::errc() || ptr != digits.data() + digits.size() || value < lo || value > hi) {
            problem = range_problem;
            return std::nullopt;
        }
        return value;
    }
    const std::optional<double> value = parse_number(text, problem);
    if (!value) {
        return std::nullopt;
    }
    // From 2^53 on, the double may have rounded the text into the range.
    const bool exact = std::fabs(*value) < static_cast<double>(kExactWholeMax);
    if (!exact || *value != std::floor(*value) || *value < static_cast<double>(lo) ||
        *value > static_cast<double>(hi)) {
        problem = range_problem;
        return std::nullopt;
    }
    return static_cast<long>(*value);
}

} // namespace nsnt::sim::detail
