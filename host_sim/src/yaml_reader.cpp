// Strict typed access to yaml-cpp nodes with key paths and lines; see yaml_reader.hpp.
#include "yaml_reader.hpp"

#include "echo.hpp"
#include "number_format.hpp"
#include "numbers.hpp"
#include "utf8.hpp"

#include <optional>

namespace nsnt::sim::detail {

int line_of(const YAML::Node &node) {
    const YAML::Mark mark = node.Mark();
    return mark.line >= 0 ? mark.line + 1 : -1;
}

void fail_at(const std::string &file, const YAML::Node &node, const std::string &key, const std::string &message) {
    const int line = line_of(node);
    throw ScenarioFailure{ScenarioError{file, line > 0 ? line : 0, key, message}};
}

const YAML::Node &where(const YAML::Node &value, const YAML::Node &owner) {
    return value.IsNull() ? owner : value;
}

std::string describe(const YAML::Node &node) {
    switch (node.Type()) {
    case YAML::NodeType::Null:
        return "nothing (null)";
    case YAML::NodeType::Sequence:
        return "a list";
    case YAML::NodeType::Map:
        return "a map";
    case YAML::NodeType::Scalar:
        return echo_quoted(node.Scalar());
    case YAML::NodeType::Undefined:
        break;
    }
    return "nothing";
}

namespace {

// Returns the text of node, which must be a plain scalar or one tagged as a number, or throws naming key.
const std::string &number_text(const std::string &file, const YAML::Node &node, const std::string &key,
                               const YAML::Node &owner) {
    if (!node.IsScalar()) {
        fail_at(file, where(node, owner), key, "expected a number, got " + describe(node));
    }
    // A quoted scalar ("90") has the non-specific tag "!": it is a string, not a
    // number. A plain scalar has "?"; of the explicit tags only !!int and !!float
    // say "number" (!!str 100 is the text "100").
    const std::string &tag = node.Tag();
    if (tag == "!") {
        fail_at(file, node, key, "expected a number, got " + describe(node) + " (a quoted string)");
    }
    if (tag != "?" && tag != "tag:yaml.org,2002:int" && tag != "tag:yaml.org,2002:float") {
        fail_at(file, node, key, "expected a number, got " + describe(node) + " tagged " + tag);
    }
    return node.Scalar();
}

} // namespace

double read_number(const std::string &file, const YAML::Node &node, const std::string &key, const YAML::Node &owner) {
    std::string problem;
    const std::optional<double> value = parse_number(number_text(file, node, key, owner), problem);
    if (!value) {
        fail_at(file, node, key, problem);
    }
    return *value;
}

double read_ranged(const std::string &file, const YAML::Node &node, const std::string &key, const YAML::Node &owner,
                   const Range &range) {
    const double value = read_number(file, node, key, owner);
    if (!in_range(value, range)) {
        fail_at(file, node, key,
                std::string(range.magnitude ? "|value| " : "") + "must lie in " + range_text(range) + ", got " +
                    g9_text(value));
    }
    return value;
}

long read_whole(const std::string &file, const YAML::Node &node, const std::string &key, const YAML::Node &owner,
                long lo, long hi) {
    std::string problem;
    const std::optional<long> value = parse_whole(number_text(file, node, key, owner), lo, hi, problem);
    if (!value) {
        fail_at(file, node, key, problem);
    }
    return *value;
}

std::string read_string(const std::string &file, const YAML::Node &node, const std::string &key,
                        const YAML::Node &owner) {
    if (!node.IsScalar()) {
        fail_at(file, where(node, owner), key, "expected a string, got " + describe(node));
    }
    // yaml-cpp passes invalid UTF-8 through; it would end up in summary.json.
    const std::string &text = node.Scalar();
    const std::size_t bad = utf8_invalid_at(text);
    if (bad < text.size()) {
        fail_at(file, node, key, "is not valid UTF-8 (bad byte at offset " + std::to_string(bad) + ")");
    }
    return text;
}

const YAML::Node &expect_sequence(const std::string &file, const YAML::Node &node, const std::string &key,
                                  const YAML::Node &owner) {
    if (!node.IsSequence()) {
        fail_at(file, where(node, owner), key, "expected a list, got " + describe(node));
    }
    return node;
}

MapReader::MapReader(std::string file, const YAML::Node &node, std::string path, const YAML::Node &anchor)
    : file_(std::move(file)), node_(node), anchor_(anchor), path_(std::move(path)) {
    if (!node_.IsMap()) {
        fail_at(file_, anchor_, path_.empty() ? std::string("(document)") : path_,
                "expected a map, got " + describe(node_));
    }
    for (auto it = node_.begin(); it != node_.end(); ++it) {
        const YAML::Node key_node = it->first;
        if (!key_node.IsScalar()) {
            fail_at(file_, key_node, path_.empty() ? std::string("(document)") : path_,
                    "a key must be a plain word, got " + describe(key_node));
        }
        const std::string key = key_node.Scalar();
        if (find(key.c_str()) != nullptr) {
            fail_at(file_, key_node, path_of(echo_cut(key).c_str()), "duplicate key");
        }
        entries_.emplace_back(key, it->second);
        key_nodes_.push_back(key_node);
    }
}

void MapReader::restrict(std::initializer_list<const char *> allowed, const std::string &context) const {
    for (std::size_t i = 0; i < entries_.size(); ++i) {
        bool known = false;
        std::string list;
        for (const char *a : allowed) {
            known = known || entries_[i].first == a;
            list += list.empty() ? "" : ", ";
            list += a;
        }
        if (!known) {
            std::string message = "unknown key";
            if (!context.empty()) {
                message += " " + context;
            }
            message += " (allowed: " + list + ")";
            fail_at(file_, key_nodes_[i], path_of(echo_cut(entries_[i].first).c_str()), message);
        }
    }
}

const YAML::Node *MapReader::find(const char *key) const {
    for (const auto &entry : entries_) {
        if (entry.first == key) {
            return &entry.second;
        }
    }
    return nullptr;
}

bool MapReader::has(const char *key) const {
    return find(key) != nullptr;
}

const YAML::Node &MapReader::require(const char *key) const {
    const YAML::Node *value = find(key);
    if (value == nullptr) {
        fail_at(file_, anchor_, path_of(key), "missing required key");
    }
    return *value;
}

MapReader MapReader::child(const char *key) const {
    return MapReader(file_, require(key), path_of(key), key_node(key));
}

const YAML::Node &MapReader::key_node(const char *key) const {
    for (std::size_t i = 0; i < entries_.size(); ++i) {
        if (entries_[i].first == key) {
            return key_nodes_[i];
        }
    }
    return require(key); // absent: reports "missing required key"
}

const YAML::Node &MapReader::where(const char *key) const {
    return detail::where(require(key), key_node(key));
}

double MapReader::number(const char *key) const {
    return read_number(file_, require(key), path_of(key), key_node(key));
}

double MapReader::number_or(const char *key, double fallback) const {
    return has(key) ? number(key) : fallback;
}

double MapReader::positive(const char *key) const {
    const YAML::Node &node = require(key);
    std::string problem;
    const std::optional<double> value = parse_positive(number_text(file_, node, path_of(key), key_node(key)), problem);
    if (!value) {
        fail_at(file_, node, path_of(key), problem);
    }
    return *value;
}

double MapReader::positive_or(const char *key, double fallback) const {
    return has(key) ? positive(key) : fallback;
}

double MapReader::ranged(const char *key, const Range &range) const {
    return read_ranged(file_, require(key), path_of(key), key_node(key), range);
}

double MapReader::ranged_or(const char *key, double fallback, const Range &range) const {
    return has(key) ? ranged(key, range) : fallback;
}

long MapReader::whole(const char *key, long lo, long hi) const {
    return read_whole(file_, require(key), path_of(key), key_node(key), lo, hi);
}

std::string MapReader::string(const char *key) const {
    return read_string(file_, require(key), path_of(key), key_node(key));
}

std::string MapReader::path_of(const char *key) const {
    return path_.empty() ? std::string(key) : path_ + "." + key;
}

} // namespace nsnt::sim::detail
