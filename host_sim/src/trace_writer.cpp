// trace.csv writer; see nsnt/sim/io/trace_writer.hpp. The columns are the lines of
// NSNT_PERIOD_RECORD (nsnt/sim/run/record.hpp; listed in docs/trace_columns.md).
#include "nsnt/sim/io/trace_writer.hpp"

#include "nsnt/sim/run/record.hpp"

#include "number_format.hpp"

#include <cerrno>
#include <cstring>

namespace nsnt::sim {

namespace {

// The widest field: %.9g of a double is at most 16 chars ("-1.23456789e-308"),
// an integer column (long) at most 20; plus its separator.
constexpr std::size_t kFieldBytes = 24;

// A row of the most columns the record can have: every line at N = NSNT_MAX_TRAILERS, realistic mode.
constexpr std::size_t kRowBytes = kFieldBytes * trace_column_count(NSNT_MAX_TRAILERS, true);

} // namespace

std::string trace_header(std::size_t n_trailers, bool realistic) {
    std::string h;
    for (const RecordField &field : kRecordFields) {
        if (!is_trace_column(field, realistic)) {
            continue;
        }
        if (field.kind == FieldKind::real_per_trailer) {
            for (std::size_t i = 1; i <= n_trailers; ++i) {
                h += h.empty() ? "" : ",";
                h += field.column;
                h += "_" + std::to_string(i);
            }
        } else {
            h += h.empty() ? "" : ",";
            h += field.column;
        }
    }
    return h;
}

TraceWriter::~TraceWriter() {
    if (file_ != nullptr) {
        std::fclose(file_);
    }
}

bool TraceWriter::open(const std::string &path, std::size_t n_trailers, std::string &error, bool realistic,
                       long every_k) {
    path_ = path;
    realistic_ = realistic;
    if (every_k < 1) {
        error = "cannot write " + path + ": a row every " + std::to_string(every_k) + " periods, it needs >= 1";
        return false;
    }
    every_k_ = every_k;
    if (n_trailers > NSNT_MAX_TRAILERS) {
        error = "cannot write " + path + ": " + std::to_string(n_trailers) + " trailers, at most " +
                std::to_string(NSNT_MAX_TRAILERS);
        return false;
    }
    n_trailers_ = n_trailers;
    file_ = std::fopen(path.c_str(), "wb");
    if (file_ == nullptr) {
        error = "cannot create " + path + ": " + std::strerror(errno);
        return false;
    }
    // One large buffer: the per-period write is a memcpy, a syscall every ~1 MiB.
    buffer_.resize(1u << 20);
    std::setvbuf(file_, buffer_.data(), _IOFBF, buffer_.size());
    const std::string header = trace_header(n_trailers, realistic) + "\n";
    failed_ = std::fwrite(header.data(), 1, header.size(), file_) != header.size();
    return true;
}

// One statement per line of NSNT_PERIOD_RECORD, in the order trace_header
// lists the columns: straight-line code with no indirect call or kind switch
// per field. Per-trailer lines write the n_trailers_ columns the header has.
#define NSNT_TRACE_real(value)                                                                                         \
    p = detail::format_g9(p, end, (value));                                                                            \
    *p++ = ',';
#define NSNT_TRACE_integer(value)                                                                                      \
    p = std::to_chars(p, end, static_cast<long>(value)).ptr;                                                           \
    *p++ = ',';
#define NSNT_TRACE_real_per_trailer(value)                                                                             \
    for (std::size_t i = 0; i < n_trailers_; ++i) {                                                                    \
        NSNT_TRACE_real(value)                                                                                         \
    }
#define NSNT_TRACE_both(write)                                                                                         \
    { write }
#define NSNT_TRACE_realistic(write)                                                                                    \
    if (realistic_) {                                                                                                  \
        write                                                                                                          \
    }
#define NSNT_TRACE_lcm_only(write)
#define NSNT_TRACE_FIELD(column, kind, mode, unit, meaning, value, lcm_type, lcm_field)                                \
    NSNT_TRACE_##mode(NSNT_TRACE_##kind(value))

void TraceWriter::on_period(const PeriodSample &s) {
    if (file_ == nullptr || failed_ || s.k % every_k_ != 0) {
        return;
    }
    if (s.n_trailers != n_trailers_) {
        // A row of another width would not match the header: the trace is not written.
        failed_ = true;
        failure_ =
            "a period has " + std::to_string(s.n_trailers) + " trailers, the header " + std::to_string(n_trailers_);
        return;
    }
    // Sized for the most columns at the widest field each, so no write below can pass end.
    char row[kRowBytes];
    char *p = row;
    char *const end = row + sizeof row;
    NSNT_PERIOD_RECORD(NSNT_TRACE_FIELD)
    p[-1] = '\n'; // the last separator ends the row
    const std::size_t len = static_cast<std::size_t>(p - row);
    if (std::fwrite(row, 1, len, file_) != len) {
        failed_ = true;
    }
}

#undef NSNT_TRACE_FIELD
#undef NSNT_TRACE_lcm_only
#undef NSNT_TRACE_realistic
#undef NSNT_TRACE_both
#undef NSNT_TRACE_real_per_trailer
#undef NSNT_TRACE_integer
#undef NSNT_TRACE_real

bool TraceWriter::close(std::string &error) {
    if (file_ == nullptr) {
        return !failed_;
    }
    const bool flushed = std::fflush(file_) == 0;
    const bool closed = std::fclose(file_) == 0;
    file_ = nullptr;
    if (failed_ || !flushed || !closed) {
        error = "cannot write " + path_ + ": " + (failure_.empty() ? std::strerror(errno) : failure_);
        return false;
    }
    return true;
}

} // namespace nsnt::sim
