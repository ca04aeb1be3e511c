// --set KEY=VALUE on the parsed scenario tree, the resolved scenario as YAML,
// and SHA-256; see overrides.hpp.
#include "overrides.hpp"

#include "yaml_reader.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>

namespace nsnt::sim::detail {

namespace {

// One step of a key path: a map key, or a list index.
struct Step {
    std::string key; // empty for an index
    std::size_t index = 0;
};

// Returns the steps of path ("a.b[2].c"), or sets problem.
bool split_path(const std::string &path, std::vector<Step> &steps, std::string &problem) {
    std::size_t at = 0;
    while (at <= path.size()) {
        const std::size_t end = path.find_first_of(".[]", at);
        const std::string name = path.substr(at, end == std::string::npos ? std::string::npos : end - at);
        if (name.empty()) {
            problem = "an empty key name in '" + path + "'";
            return false;
        }
        steps.push_back(Step{name, 0});
        at = end;
        while (at != std::string::npos && path[at] == '[') {
            const std::size_t close = path.find(']', at);
            const std::string digits = close == std::string::npos ? "" : path.substr(at + 1, close - at - 1);
            if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) {
                problem = "a list index must be [N] with N a whole number from 0, in '" + path + "'";
                return false;
            }
            steps.push_back(Step{"", static_cast<std::size_t>(std::stoul(digits))});
            at = close + 1 < path.size() ? close + 1 : std::string::npos;
        }
        if (at == std::string::npos) {
            return true;
        }
        if (path[at] != '.') {
            problem = "unexpected '" + path.substr(at, 1) + "' in '" + path + "'";
            return false;
        }
        ++at;
    }
    problem = "a key path must not end with '.'";
    return false;
}

// Returns the error about setting s: "--set KEY=VALUE: key: message".
ScenarioError setting_error(const Setting &s, const std::string &key, const std::string &message) {
    return ScenarioError{"--set " + s.argument, 0, key, message};
}

// Returns true after applying s to root; else sets error. supplied: the path
// of the topmost node s put in the tree.
bool apply_one(const Setting &s, YAML::Node &root, std::string &supplied, ScenarioError &error) {
    std::vector<Step> steps;
    std::string problem;
    if (!split_path(s.key, steps, problem)) {
        error = setting_error(s, "", problem);
        return false;
    }
    YAML::Node value;
    try {
        value = YAML::Load(s.value);
    } catch (const YAML::ParserException &e) {
        error = setting_error(s, s.key, "the value is not valid YAML: " + e.msg);
        return false;
    }
    YAML::Node node; // rebound with reset(): Node's operator= would overwrite the tree
    node.reset(root);
    std::string path;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const Step &step = steps[i];
        const bool last = i + 1 == steps.size();
        const std::string parent = path.empty() ? "the scenario" : path;
        if (!step.key.empty()) {
            path += (path.empty() ? "" : ".") + step.key;
            if (!node.IsMap()) {
                error = setting_error(s, s.key,
                                      parent + " is " + describe(node) + ", not a map with key '" + step.key + "'");
                return false;
            }
            const YAML::Node &view = node; // const access does not add the key
            const bool present = view[step.key].IsDefined();
            if (!present && supplied.empty()) {
                supplied = path;
            }
            if (last) {
                node[step.key] = value;
            } else if (!present) {
                node[step.key] = YAML::Node(YAML::NodeType::Map);
            }
            if (!last) {
                YAML::Node next = node[step.key];
                node.reset(next);
            }
        } else {
            path += "[" + std::to_string(step.index) + "]";
            if (!node.IsSequence()) {
                error = setting_error(s, s.key, parent + " is " + describe(node) + ", not a list");
                return false;
            }
            if (step.index >= node.size()) {
                error = setting_error(s, s.key,
                                      "index " + std::to_string(step.index) + " out of range: " + parent + " has " +
                                          std::to_string(node.size()) + " entries" +
                                          (node.size() > 0 ? " (0.." + std::to_string(node.size() - 1) + ")" : ""));
                return false;
            }
            if (last) {
                node[step.index] = value;
            } else {
                YAML::Node next = node[step.index];
                node.reset(next);
            }
        }
    }
    if (supplied.empty()) {
        supplied = path;
    }
    return true;
}

// Returns true when key is path or lies under it ("a.b" under "a", "a[1]" under "a").
bool under(const std::string &key, const std::string &path) {
    return key.compare(0, path.size(), path) == 0 &&
           (key.size() == path.size() || key[path.size()] == '.' || key[path.size()] == '[');
}

// Sets every collection under node to block style.
void set_block_style(YAML::Node node) {
    if (node.IsMap() || node.IsSequence()) {
        node.SetStyle(YAML::EmitterStyle::Block);
        for (auto it = node.begin(); it != node.end(); ++it) {
            set_block_style(node.IsMap() ? it->second : *it);
        }
    }
}

// SHA-256's round constants (FIPS 180-4, 4.2.2).
constexpr std::array<std::uint32_t, 64> kRound = {
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};

// Returns x rotated right by n bits.
std::uint32_t rotr(std::uint32_t x, unsigned n) {
    return (x >> n) | (x << (32U - n));
}

// Mixes one 64-byte block into h.
void sha256_block(const unsigned char *block, std::array<std::uint32_t, 8> &h) {
    std::array<std::uint32_t, 64> w{};
    for (std::size_t t = 0; t < 16; ++t) {
        w[t] = static_cast<std::uint32_t>(block[4 * t]) << 24 | static_cast<std::uint32_t>(block[4 * t + 1]) << 16 |
               static_cast<std::uint32_t>(block[4 * t + 2]) << 8 | static_cast<std::uint32_t>(block[4 * t + 3]);
    }
    for (std::size_t t = 16; t < 64; ++t) {
        const std::uint32_t s0 = rotr(w[t - 15], 7) ^ rotr(w[t - 15], 18) ^ (w[t - 15] >> 3);
        const std::uint32_t s1 = rotr(w[t - 2], 17) ^ rotr(w[t - 2], 19) ^ (w[t - 2] >> 10);
        w[t] = w[t - 16] + s0 + w[t - 7] + s1;
    }
    std::uint32_t a = h[0], b = h[1], c = h[2], d = h[3], e = h[4], f = h[5], g = h[6], k = h[7];
    for (std::size_t t = 0; t < 64; ++t) {
        const std::uint32_t t1 = k + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) + kRound[t] + w[t];
        const std::uint32_t t2 = (rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
        k = g;
        g = f;
        f = e;
        e = d + t1;
        d = c;
        c = b;
        b = a;
        a = t1 + t2;
    }
    h[0] += a;
    h[1] += b;
    h[2] += c;
    h[3] += d;
    h[4] += e;
    h[5] += f;
    h[6] += g;
    h[7] += k;
}

} // namespace

bool parse_setting(const std::string &argument, Setting &setting, std::string &problem) {
    const std::size_t eq = argument.find('=');
    if (eq == std::string::npos || eq == 0) {
        problem = "--set needs KEY=VALUE, got '" + argument + "'";
        return false;
    }
    setting = Setting{argument.substr(0, eq), argument.substr(eq + 1), argument};
    return true;
}

bool apply_settings(const std::vector<Setting> &settings, ResolvedTree &tree, ScenarioError &error) {
    for (const Setting &s : settings) {
        std::string supplied;
        if (!apply_one(s, tree.root, supplied, error)) {
            return false;
        }
        tree.supplied_paths.push_back(supplied);
        tree.supplied_by.push_back("--set " + s.argument);
    }
    return true;
}

ScenarioError attribute_error(const ScenarioError &error, const ResolvedTree &tree) {
    for (std::size_t i = tree.supplied_paths.size(); i-- > 0;) {
        if (!error.key.empty() && under(error.key, tree.supplied_paths[i])) {
            return ScenarioError{tree.supplied_by[i], 0, error.key, error.message};
        }
    }
    return error;
}

std::string resolved_yaml(const YAML::Node &root) {
    const YAML::Node copy = YAML::Clone(root);
    set_block_style(copy);
    YAML::Emitter emitter;
    emitter << copy;
    return std::string(emitter.c_str()) + "\n";
}

std::string sha256_hex(const std::string &bytes) {
    std::array<std::uint32_t, 8> h = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                      0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
    std::string padded = bytes;
    padded.push_back(static_cast<char>(0x80));
    while (padded.size() % 64 != 56) {
        padded.push_back('\0');
    }
    const std::uint64_t bits = static_cast<std::uint64_t>(bytes.size()) * 8U;
    for (int shift = 56; shift >= 0; shift -= 8) {
        padded.push_back(static_cast<char>((bits >> shift) & 0xFFU));
    }
    for (std::size_t at = 0; at < padded.size(); at += 64) {
        sha256_block(reinterpret_cast<const unsigned char *>(padded.data() + at), h);
    }
    std::string hex;
    for (const std::uint32_t word : h) {
        char text[9];
        std::snprintf(text, sizeof text, "%08x", static_cast<unsigned>(word));
        hex += text;
    }
    return hex;
}

ResolvedScenario resolve_scenario(const std::vector<std::string> &set_arguments, const std::string &file,
                                  const ReadScenarioText &read, const ParseOptions &options) {
    ResolvedScenario out;
    std::vector<Setting> settings;
    for (const std::string &argument : set_arguments) {
        Setting setting;
        if (!parse_setting(argument, setting, out.error)) {
            return out;
        }
        settings.push_back(setting);
    }
    std::string text;
    ScenarioError error;
    if (!read(text, error)) {
        out.error = error.str();
        return out;
    }
    ResolvedTree tree;
    ParseResult parsed = parse_scenario_with(text, file, options, settings, tree);
    if (!parsed.ok()) {
        out.error = parsed.error.str();
        return out;
    }
    out.scenario = std::move(parsed.scenario);
    out.yaml = resolved_yaml(tree.root);
    out.provenance = Provenance{kResolvedName, sha256_hex(out.yaml)};
    return out;
}

} // namespace nsnt::sim::detail
