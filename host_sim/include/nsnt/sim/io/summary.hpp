// nsnt/sim/io/summary.hpp - the end-of-run reports: summary.json (machine
// readable, keys in docs/scenarios.md) and the one-screen text summary.
#pragma once

#include "nsnt/sim/run/runner.hpp"
#include "nsnt/sim/scenario.hpp"

#include <string>

namespace nsnt::sim {

// Returns the version string written to summary.json.
const char *sim_version();

// Where the run's resolved scenario was written, and its hash (summary.json's scenario.resolved, scenario.sha256).
struct Provenance {
    std::string resolved_file; // the resolved scenario's name inside the output folder
    std::string sha256;        // SHA-256 of that file's bytes, lowercase hexadecimal
};

// Returns the summary.json document of a run (provenance: nullptr when no resolved scenario was written).
std::string summary_json(const Scenario &scenario, const RunResult &result, const Provenance *provenance = nullptr);

// Returns true when summary.json was written to path; else sets error.
bool write_summary_json(const std::string &path, const Scenario &scenario, const RunResult &result, std::string &error,
                        const Provenance *provenance = nullptr);

// Returns the human-readable summary (out_dir: where files went, "" for none).
std::string summary_text(const Scenario &scenario, const RunResult &result, const std::string &out_dir,
                         bool with_trace = true);

} // namespace nsnt::sim
