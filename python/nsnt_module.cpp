// _nsnt: the Python extension module behind the nsnt package (python/nsnt/):
// one SIL run in-process, through the same parser, runner and summary.json
// writer as nsnt-sim (host_sim/src/cli.cpp), so its numbers are nsnt-sim's.
#include "numbers.hpp"
#include "overrides.hpp"

#include "nsnt/sim/io/summary.hpp"
#include "nsnt/sim/io/trace_writer.hpp"
#include "nsnt/sim/run/record.hpp"
#include "nsnt/sim/run/runner.hpp"
#include "nsnt/sim/scenario.hpp"

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace py = pybind11;

namespace nsnt::sim {

namespace {

// A scenario or run option nsnt-sim would refuse with exit status 2; what()
// is nsnt-sim's message without its "nsnt-sim: " prefix. Raised in Python
// as nsnt.ScenarioError (a ValueError).
class BadInput final : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Every trace column of every period, as numbers: the columns of trace.csv
// (trace_header), filled from the same NSNT_PERIOD_RECORD lines as its rows.
class ColumnCollector final : public PeriodObserver {
public:
    ColumnCollector(std::size_t n_trailers, bool realistic, long periods)
        : n_trailers_(n_trailers), realistic_(realistic)
    {
        for (const RecordField &field : kRecordFields) {
            if (!is_trace_column(field, realistic)) {
                continue;
            }
            const std::size_t width = field.kind == FieldKind::real_per_trailer ? n_trailers : 1u;
            for (std::size_t i = 0; i < width; ++i) {
                integer_.push_back(field.kind == FieldKind::integer);
            }
        }
        columns_.resize(integer_.size());
        for (std::vector<double> &column : columns_) {
            column.reserve(static_cast<std::size_t>(periods > 0 ? periods : 0));
        }
    }

    void on_period(const PeriodSample &s) override;

    // Returns column i (in trace_header's order); integer columns hold whole numbers.
    const std::vector<double> &column(std::size_t i) const { return columns_[i]; }
    bool is_integer(std::size_t i) const { return integer_[i]; }
    std::size_t size() const { return columns_.size(); }

private:
    std::size_t n_trailers_;
    bool realistic_;
    std::vector<bool> integer_;
    std::vector<std::vector<double>> columns_;
};

// One statement per line of NSNT_PERIOD_RECORD, in trace_header's column
// order (as trace_writer.cpp writes a row). Integers up to 2^53 are exact in a double.
#define NSNT_PY_real(value)    columns_[c++].push_back(static_cast<double>(value));
#define NSNT_PY_integer(value) columns_[c++].push_back(static_cast<double>(value));
#define NSNT_PY_real_per_trailer(value)                                                                                \
    for (std::size_t i = 0; i < n_trailers_; ++i) {                                                                    \
        NSNT_PY_real(value)                                                                                            \
    }
#define NSNT_PY_both(write)                                                                                            \
    {                                                                                                                  \
        write                                                                                                          \
    }
#define NSNT_PY_realistic(write)                                                                                       \
    if (realistic_) {                                                                                                  \
        write                                                                                                          \
    }
#define NSNT_PY_lcm_only(write)
#define NSNT_PY_FIELD(column, kind, mode, unit, meaning, value, lcm_type, lcm_field)                                   \
    NSNT_PY_##mode(NSNT_PY_##kind(value))

void ColumnCollector::on_period(const PeriodSample &s)
{
    if (s.n_trailers != n_trailers_) {
        return; // the runner gives every period the scenario's width
    }
    std::size_t c = 0;
    NSNT_PERIOD_RECORD(NSNT_PY_FIELD)
}

#undef NSNT_PY_FIELD
#undef NSNT_PY_lcm_only
#undef NSNT_PY_realistic
#undef NSNT_PY_both
#undef NSNT_PY_real_per_trailer
#undef NSNT_PY_integer
#undef NSNT_PY_real

// Hands every period to two observers (either may be null).
class BothObservers final : public PeriodObserver {
public:
    BothObservers(PeriodObserver *first, PeriodObserver *second) : first_(first), second_(second) {}
    void on_period(const PeriodSample &s) override
    {
        if (first_ != nullptr) {
            first_->on_period(s);
        }
        if (second_ != nullptr) {
            second_->on_period(s);
        }
    }

private:
    PeriodObserver *first_;
    PeriodObserver *second_;
};

// A directory of its own under the system's temporary directory, removed with its contents at the end of scope.
class TemporaryDirectory {
public:
    TemporaryDirectory()
    {
        std::string pattern = (std::filesystem::temp_directory_path() / "nsnt-py-XXXXXX").string();
        if (mkdtemp(pattern.data()) == nullptr) {
            throw std::runtime_error("cannot create a temporary directory for trace.csv under " +
                                     std::filesystem::temp_directory_path().string());
        }
        path_ = pattern;
    }
    TemporaryDirectory(const TemporaryDirectory &) = delete;
    TemporaryDirectory &operator=(const TemporaryDirectory &) = delete;
    ~TemporaryDirectory()
    {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    const std::string &path() const { return path_; }

private:
    std::string path_;
};

// One run at a time per process: the SIL's host HAL (hal/host/, the firmware's
// hal.h) is one static state, which a run sets and reads every period, so two
// runs at once would read each other's sensors. Runs in parallel need processes.
std::mutex g_run_mutex;

// Returns the whole file at path (it was just written by this process).
std::string read_text(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in) {
        throw std::runtime_error("cannot read back " + path);
    }
    return text.str();
}

// The options of one run, as nsnt-sim's command line spells them (text, so
// that the same parsers check them).
struct RunRequest {
    std::string scenario;                // a path, or YAML text when from_text
    bool from_text = false;              // scenario is YAML text named text_name
    std::string text_name;               // the file name messages give YAML text
    std::optional<std::string> seed;     // --seed N
    std::optional<std::string> duration; // --duration S
    bool ideal = false;                  // --ideal
    std::string core = "float";          // --core
    bool trace = true;                   // collect the trace columns (false: nsnt-sim --no-trace)
    bool trace_csv = false;              // also return trace.csv's text
    std::vector<std::string> settings;   // --set KEY=VALUE, in order
};

// Returns what the Python layer turns into nsnt.Result: summary.json's text,
// the trace columns (none without request.trace), trace.csv's text (or None)
// and the scenario's warnings.
py::dict run_request(const RunRequest &request)
{
    if (!request.trace && request.trace_csv) {
        throw BadInput("trace_csv: trace.csv's text needs the trace (trace=False excludes trace_csv=True)");
    }
    ParseOptions parse_options;
    if (request.duration) {
        std::string problem;
        parse_options.duration_override_s = detail::parse_positive(*request.duration, problem);
        if (!parse_options.duration_override_s) {
            throw BadInput("duration: " + problem);
        }
    }
    if (request.seed) {
        std::string problem;
        const std::optional<long> seed = detail::parse_whole(*request.seed, 0, detail::kSeedMax, problem);
        if (!seed) {
            throw BadInput("seed: " + problem);
        }
        parse_options.seed_override = static_cast<std::uint64_t>(*seed);
    }
    RunOptions options;
    if (request.core == "float") {
        options.core = NSNT_CORE_FLOAT;
    } else if (request.core == "fixed") {
        options.core = NSNT_CORE_FIXED;
    } else {
        throw BadInput("core: must be float or fixed, not \"" + request.core + "\"");
    }
    options.mode = request.ideal ? Mode::ideal : Mode::realistic;

    // As nsnt-sim (cli.cpp): the settings, the text, then the parse of the text with them.
    const std::string file = request.from_text ? request.text_name : request.scenario;
    const detail::ResolvedScenario resolved = detail::resolve_scenario(
        request.settings, file,
        [&request, &file](std::string &text, ScenarioError &error) {
            if (request.from_text) {
                text = request.scenario;
                return true;
            }
            return detail::read_scenario_text(file, text, error);
        },
        parse_options);
    if (!resolved.scenario) {
        throw BadInput(resolved.error);
    }
    const Provenance &provenance = resolved.provenance;
    const Scenario &scenario = *resolved.scenario;

    // Without the trace no observer is installed at all, as nsnt-sim --no-trace: the run builds no record.
    std::optional<ColumnCollector> columns;
    if (request.trace) {
        columns.emplace(scenario.vehicle.size(), !request.ideal, period_count(scenario));
    }
    TraceWriter trace;
    std::optional<TemporaryDirectory> trace_dir;
    std::string trace_path;
    if (request.trace_csv) {
        trace_dir.emplace();
        trace_path = trace_dir->path() + "/trace.csv";
        std::string error;
        if (!trace.open(trace_path, scenario.vehicle.size(), error, !request.ideal)) {
            throw std::runtime_error(error);
        }
    }
    BothObservers observers(columns ? &*columns : nullptr, request.trace_csv ? &trace : nullptr);
    options.observer = request.trace ? &observers : nullptr;

    RunResult result;
    {
        py::gil_scoped_release release; // the run touches no Python object; other Python threads go on
        const std::lock_guard<std::mutex> one_run(g_run_mutex);
        result = run(scenario, options);
    }
    if (!result.completed && result.periods == 0) {
        // As nsnt-sim: the parser accepted it but the task refused it.
        throw BadInput(scenario.file + ": " + result.stop_reason);
    }

    py::dict out;
    out["summary_json"] = summary_json(scenario, result, &provenance);
    out["scenario_yaml"] = resolved.yaml;
    py::list names;
    if (columns) {
        const std::string header = trace_header(scenario.vehicle.size(), !request.ideal);
        std::size_t start = 0;
        for (std::size_t comma = header.find(',');; comma = header.find(',', start)) {
            names.append(header.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
            if (comma == std::string::npos) {
                break;
            }
            start = comma + 1;
        }
    }
    // Each column as the bytes of a native float64 or int64 array, which the
    // package wraps with numpy.frombuffer: no NumPy C API here, so the module
    // does not depend on the NumPy version it is imported with.
    py::list arrays;
    py::list integer;
    for (std::size_t i = 0; columns && i < columns->size(); ++i) {
        const std::vector<double> &values = columns->column(i);
        if (columns->is_integer(i)) {
            std::vector<std::int64_t> whole(values.size());
            for (std::size_t k = 0; k < values.size(); ++k) {
                whole[k] = static_cast<std::int64_t>(values[k]);
            }
            arrays.append(py::bytes(reinterpret_cast<const char *>(whole.data()), whole.size() * sizeof(std::int64_t)));
        } else {
            arrays.append(py::bytes(reinterpret_cast<const char *>(values.data()), values.size() * sizeof(double)));
        }
        integer.append(columns->is_integer(i));
    }
    out["columns"] = names;
    out["arrays"] = arrays;
    out["integer"] = integer;
    if (request.trace_csv) {
        std::string error;
        if (!trace.close(error)) {
            throw std::runtime_error(error);
        }
        out["trace_csv"] = read_text(trace_path);
    } else {
        out["trace_csv"] = py::none();
    }
    py::list warnings;
    for (const std::string &w : scenario.warnings) {
        warnings.append(scenario.file + ": " + w);
    }
    out["warnings"] = warnings;
    return out;
}

} // namespace

} // namespace nsnt::sim

PYBIND11_MODULE(_nsnt, m)
{
    using nsnt::sim::RunRequest;
    m.doc() = "nsnt's SIL in-process (use the nsnt package, not this module)";
    py::register_exception<nsnt::sim::BadInput>(m, "ScenarioError", PyExc_ValueError);
    m.attr("version") = nsnt::sim::sim_version();
    m.def(
        "run",
        [](const std::string &scenario, bool from_text, const std::string &text_name, std::optional<std::string> seed,
           std::optional<std::string> duration, bool ideal, const std::string &core, bool trace, bool trace_csv,
           std::vector<std::string> settings) {
            RunRequest request;
            request.scenario = scenario;
            request.from_text = from_text;
            request.text_name = text_name;
            request.seed = std::move(seed);
            request.duration = std::move(duration);
            request.ideal = ideal;
            request.core = core;
            request.trace = trace;
            request.trace_csv = trace_csv;
            request.settings = std::move(settings);
            return nsnt::sim::run_request(request);
        },
        py::arg("scenario"), py::arg("from_text"), py::arg("text_name"), py::arg("seed"), py::arg("duration"),
        py::arg("ideal"), py::arg("core"), py::arg("trace"), py::arg("trace_csv"), py::arg("settings"),
        "One SIL run; returns summary.json's text, the trace columns and arrays (none without trace), "
        "trace.csv's text or None, "
        "the warnings. Raises ScenarioError on input nsnt-sim refuses.");
}
