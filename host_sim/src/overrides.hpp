// overrides.hpp - nsnt-sim's --set KEY=VALUE: edits of the parsed YAML tree of
// a scenario before the scenario parser reads it, the resolved scenario as
// YAML text, and its SHA-256. Internal to nsnt_sim.
#pragma once

#include "nsnt/sim/io/summary.hpp"
#include "nsnt/sim/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace nsnt::sim::detail {

// The resolved scenario's file in nsnt-sim's --out DIR (summary.json's scenario.resolved).
inline constexpr const char *kResolvedName = "scenario.yaml";

// One --set: the key path as given ("vehicle.trailers[2].Lh"), its value as
// YAML text, and the whole argument for messages.
struct Setting {
    std::string key;
    std::string value;
    std::string argument; // "KEY=VALUE" as on the command line
};

// Returns the setting in argument ("KEY=VALUE"), or sets problem (why not).
bool parse_setting(const std::string &argument, Setting &setting, std::string &problem);

// The scenario tree after the settings, and which parts of it they supplied.
struct ResolvedTree {
    YAML::Node root;
    // For each setting that applied: the key path of the topmost node it
    // supplied (the key itself, or the first map it had to create on the way).
    std::vector<std::string> supplied_paths;
    std::vector<std::string> supplied_by; // the "--set KEY=VALUE" of each
};

// Applies settings to root in order (a later one wins). A key in a map may be
// new (the parser then judges it); a list index must exist; a path through a
// scalar or a list index into a map is refused. Returns false and sets error
// (naming the --set and the key) on the first that cannot apply.
bool apply_settings(const std::vector<Setting> &settings, ResolvedTree &tree, ScenarioError &error);

// Returns error rewritten for a tree with settings: an error at or under a
// supplied path is reported as "--set KEY=VALUE: key: message" (no file line,
// the value came from the command line).
ScenarioError attribute_error(const ScenarioError &error, const ResolvedTree &tree);

// Returns root as block-style YAML (comments and layout of the file dropped,
// so that two files differing only in formatting give the same text).
std::string resolved_yaml(const YAML::Node &root);

// Returns the SHA-256 of bytes as 64 lowercase hexadecimal digits (FIPS 180-4).
std::string sha256_hex(const std::string &bytes);

// Returns true and fills text with the bytes of the scenario file at path
// (the checks of load_scenario: a regular file of at most kMaxScenarioBytes);
// else sets error.
bool read_scenario_text(const std::string &path, std::string &text, ScenarioError &error);

// Returns true and fills text with all of in (at most kMaxScenarioBytes); else sets error for file.
bool read_stream_text(std::istream &in, const std::string &file, std::string &text, ScenarioError &error);

// Returns the scenario after settings (tree: the resolved tree, for
// resolved_yaml), or the first problem, reported as parse_scenario does but
// with errors in what a --set supplied attributed to it.
ParseResult parse_scenario_with(const std::string &yaml_text, const std::string &file, const ParseOptions &options,
                                const std::vector<Setting> &settings, ResolvedTree &tree);

// A run's scenario as nsnt-sim and nsnt.run resolve it: the text, the --set
// arguments applied in order, the parse.
struct ResolvedScenario {
    std::optional<Scenario> scenario; // the scenario, when it resolved
    std::string yaml;                 // the resolved tree (resolved_yaml), --out DIR's kResolvedName
    Provenance provenance;            // kResolvedName and the SHA-256 of yaml
    std::string error;                // else the first problem, as nsnt-sim prints it after "nsnt-sim: "
};

// Fills text with the scenario's bytes and returns true; else sets error.
using ReadScenarioText = std::function<bool(std::string &text, ScenarioError &error)>;

// Returns the scenario that read gives (file names it in messages) after
// set_arguments ("KEY=VALUE" each), judged as the scenario file is: a
// malformed argument first, then the text, then the parse with options.
ResolvedScenario resolve_scenario(const std::vector<std::string> &set_arguments, const std::string &file,
                                  const ReadScenarioText &read, const ParseOptions &options);

} // namespace nsnt::sim::detail
