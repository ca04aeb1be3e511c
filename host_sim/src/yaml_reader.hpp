// yaml_reader.hpp - strict, typed access to a yaml-cpp document: every failure
// becomes a ScenarioFailure that names the key path and the 1-based line.
// Internal to nsnt_sim (the scenario parser is its only user).
#pragma once

#include "nsnt/sim/scenario.hpp"
#include "scenario_ranges.hpp"

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

namespace nsnt::sim::detail {

// Thrown inside the parser only; parse_scenario() turns it into a ParseResult.
struct ScenarioFailure {
    ScenarioError error;
};

// Returns the 1-based line of node (yaml-cpp marks are 0-based; -1 when unknown).
int line_of(const YAML::Node &node);

// Throws a ScenarioFailure at the line of node for key path key.
[[noreturn]] void fail_at(const std::string &file, const YAML::Node &node, const std::string &key,
                          const std::string &message);

// Returns the node an error about value should point at: value itself, or
// owner (its key, or its list's key) when value is null, because yaml-cpp marks
// an empty value at the NEXT token, which may be lines later.
const YAML::Node &where(const YAML::Node &value, const YAML::Node &owner);

// Returns a short description of what node holds, for "expected X, got Y".
std::string describe(const YAML::Node &node);

// Returns node as a finite double that also fits a float, or throws naming key
// (at owner's line when node is empty). The rules: numbers.hpp.
double read_number(const std::string &file, const YAML::Node &node, const std::string &key, const YAML::Node &owner);

// Returns node as a number in range, or throws naming key with the range (at owner's line when node is empty).
double read_ranged(const std::string &file, const YAML::Node &node, const std::string &key, const YAML::Node &owner,
                   const Range &range);

// Returns node as a whole number in [lo, hi], or throws naming key (at owner's line when node is empty).
long read_whole(const std::string &file, const YAML::Node &node, const std::string &key, const YAML::Node &owner,
                long lo, long hi);

// Returns node as a plain string of valid UTF-8, or throws naming key (at owner's line when node is empty).
std::string read_string(const std::string &file, const YAML::Node &node, const std::string &key,
                        const YAML::Node &owner);

// Returns node, which must be a sequence, or throws naming key (at owner's line when node is empty).
const YAML::Node &expect_sequence(const std::string &file, const YAML::Node &node, const std::string &key,
                                  const YAML::Node &owner);

// A map whose keys have been checked: it is a map, has no duplicate keys and
// (after restrict()) only allowed ones.
class MapReader {
public:
    // Returns a reader of node at key path path ("" for the document root).
    // Errors about the map as a whole (wrong type, a missing key) point at
    // anchor: the map's key in its parent, so that a block map is reported at
    // the line of its name rather than of its first entry.
    MapReader(std::string file, const YAML::Node &node, std::string path, const YAML::Node &anchor);

    // Returns a reader of node with itself as the anchor (document root, list items).
    MapReader(std::string file, const YAML::Node &node, std::string path)
        : MapReader(std::move(file), node, std::move(path), node) {}

    // Returns a reader of the map under a required key.
    MapReader child(const char *key) const;

    // Returns the key node of a present key (its line is the entry's line).
    const YAML::Node &key_node(const char *key) const;

    // Returns the node an error about the value of a present key points at:
    // the value, or the key when the value is empty.
    const YAML::Node &where(const char *key) const;

    // Throws for the first key not in allowed; context explains what decides them.
    void restrict(std::initializer_list<const char *> allowed, const std::string &context = "") const;

    // Returns true when key is present.
    bool has(const char *key) const;

    // Returns the value of key; throws "missing required key" when absent.
    const YAML::Node &require(const char *key) const;

    // Returns the number under a required key.
    double number(const char *key) const;

    // Returns the number under key, or fallback when it is absent.
    double number_or(const char *key, double fallback) const;

    // Returns the number under a required key, checked to be > 0.
    double positive(const char *key) const;

    // Returns the number under key (or fallback), checked to be > 0.
    double positive_or(const char *key, double fallback) const;

    // Returns the number under a required key, checked to lie in range.
    double ranged(const char *key, const Range &range) const;

    // Returns the number under key (or fallback), checked to lie in range.
    double ranged_or(const char *key, double fallback, const Range &range) const;

    // Returns the whole number in [lo, hi] under a required key.
    long whole(const char *key, long lo, long hi) const;

    // Returns the string under a required key.
    std::string string(const char *key) const;

    // Returns the key path of key inside this map, e.g. "vehicle.tractor.track_width".
    std::string path_of(const char *key) const;

    // Returns this map's key path.
    const std::string &path() const { return path_; }

    // Returns this map's node.
    const YAML::Node &node() const { return node_; }

    // Returns the node errors about the whole map point at.
    const YAML::Node &anchor() const { return anchor_; }

    // Returns the file name used in messages.
    const std::string &file() const { return file_; }

private:
    const YAML::Node *find(const char *key) const;

    std::string file_;
    YAML::Node node_;
    YAML::Node anchor_;
    std::string path_;
    std::vector<std::pair<std::string, YAML::Node>> entries_; // value nodes by key
    std::vector<YAML::Node> key_nodes_;                       // key nodes, same order (for lines)
};

} // namespace nsnt::sim::detail
