// nsnt/sim/io/trace_writer.hpp - trace.csv: one row per control period, written
// through a large stdio buffer with locale-independent number formatting.
#pragma once

#include "nsnt/sim/run/sample.hpp"

#include <cstdio>
#include <string>
#include <vector>

namespace nsnt::sim {

// Returns the exact header row (no newline) for n_trailers joints; realistic
// appends the estimate, measurement, drive and camera columns. Columns: the
// lines of NSNT_PERIOD_RECORD (nsnt/sim/run/record.hpp, docs/trace_columns.md).
std::string trace_header(std::size_t n_trailers, bool realistic = false);

class TraceWriter final : public PeriodObserver {
public:
    TraceWriter() = default;
    TraceWriter(const TraceWriter &) = delete;
    TraceWriter &operator=(const TraceWriter &) = delete;
    ~TraceWriter() override;

    // Returns true when path was created and the header written; else sets error.
    // realistic: write the realistic mode's extra columns too. n_trailers (at
    // most NSNT_MAX_TRAILERS) is the width of every row. every_k >= 1: only the
    // periods k = 0, every_k, 2 every_k, ... get a row (the rows of the full
    // trace at those k, unchanged); every_k < 1 is refused with error.
    bool open(const std::string &path, std::size_t n_trailers, std::string &error, bool realistic = false,
              long every_k = 1);

    // Writes one row for a period the writer keeps (errors are remembered and reported by close()). A sample
    // whose n_trailers differs from open()'s is an error: no row of another
    // width is written, and close() fails naming both counts.
    void on_period(const PeriodSample &sample) override;

    // Returns true when every row reached the file; else sets error.
    bool close(std::string &error);

private:
    std::FILE *file_ = nullptr;
    std::string path_;
    std::vector<char> buffer_; // stdio buffer, owned here so it outlives the FILE
    bool failed_ = false;
    std::string failure_; // why failed_, when errno does not say
    bool realistic_ = false;
    std::size_t n_trailers_ = 0; // per-trailer columns of the header and of every row
    long every_k_ = 1;           // a row for the periods k with k % every_k_ == 0
};

} // namespace nsnt::sim
