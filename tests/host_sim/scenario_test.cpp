// Scenario parser: every bad file in data/bad_scenarios is rejected with the
// message and line its header comments promise; the paper's scenarios parse.
#include "nsnt/sim/scenario.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

using nsnt::sim::load_scenario;
using nsnt::sim::parse_scenario;
using nsnt::sim::ParseOptions;

namespace fs = std::filesystem;

// What a bad file's first two lines promise.
struct Expectation {
    std::string substring; // from "# expect: ..."
    int line = -1;         // from "# line: N"
};

// Returns the expectation written in the header comments of path.
Expectation read_expectation(const fs::path &path) {
    std::ifstream in(path);
    Expectation e;
    std::string text;
    while (std::getline(in, text) && text.rfind("#", 0) == 0) {
        if (text.rfind("# expect: ", 0) == 0) {
            e.substring = text.substr(10);
        } else if (text.rfind("# line: ", 0) == 0) {
            e.line = std::stoi(text.substr(8));
        }
    }
    return e;
}

// Returns every bad scenario file, sorted.
std::vector<fs::path> bad_files() {
    std::vector<fs::path> files;
    for (const auto &entry : fs::directory_iterator(NSNT_BAD_SCENARIO_DIR)) {
        if (entry.path().extension() == ".yaml") {
            files.push_back(entry.path());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

// Returns the scenario text of a small valid three-trailer case, with extra appended.
std::string valid_text(const std::string &extra = "") {
    return "name: t\n"
           "duration: 20\n"
           "vehicle:\n"
           "  trailers: [{L: 0.229, Lh: 0.048}, {L: 0.229, Lh: 0.048}, {L: 0.229, Lh: 0.032}]\n"
           "controller:\n"
           "  outer_loop: {law: samson}\n"
           "reference: {kind: lissajous, ax: 0.4, ay: 0.3, wx: 0.1, wy: 0.15, direction: backward}\n" +
           extra;
}

class BadScenario : public ::testing::TestWithParam<fs::path> {};

TEST_P(BadScenario, IsRejectedWithKeyAndLine) {
    const fs::path &path = GetParam();
    const Expectation e = read_expectation(path);
    ASSERT_FALSE(e.substring.empty()) << path << " lacks its '# expect:' comment";
    ASSERT_GT(e.line, 0) << path << " lacks its '# line:' comment";

    const auto result = load_scenario(path.string());
    ASSERT_FALSE(result.ok()) << path << " was accepted";
    const std::string message = result.error.str();
    EXPECT_NE(message.find(e.substring), std::string::npos) << "got: " << message;
    EXPECT_EQ(result.error.line, e.line) << "got: " << message;
    // The message starts with file:line so that editors can jump to it.
    EXPECT_EQ(message.rfind(path.string() + ":" + std::to_string(e.line) + ": ", 0), 0u) << message;
}

INSTANTIATE_TEST_SUITE_P(AllFiles, BadScenario, ::testing::ValuesIn(bad_files()),
                         [](const ::testing::TestParamInfo<fs::path> &info) { return info.param.stem().string(); });

TEST(BadScenarioCorpus, CoversTheListedCases) {
    // A missing file would silently drop a case from the parameterised test.
    const std::vector<std::string> required = {
        "unknown_top_key", "unknown_nested_key", "wrong_type_string", "wrong_type_map_for_list", "missing_direction",
        "negative_duration", "zero_duration", "a1_zero_offset", "a3_offset_too_long", "model_count_mismatch",
        "unknown_law", "gain_zero", "unknown_kind", "bad_direction", "zero_speed_c2", "nan_value", "too_many_trailers",
        "beta_length", "syntax_error", "empty",
        // The plausible ranges, with the magnitudes that used to overflow later.
        "range_pose_offset_huge", "range_amplitude_huge", "range_offset_tiny", "range_wheel_radius_tiny",
        "range_motor_constant_tiny", "range_motor_inertia_huge", "echo_long_value_cut"};
    for (const std::string &name : required) {
        EXPECT_TRUE(fs::exists(fs::path(NSNT_BAD_SCENARIO_DIR) / (name + ".yaml"))) << name;
    }
}

TEST(PaperScenarios, ParseWithTheirTableIValues) {
    const auto ea = load_scenario(std::string(NSNT_SCENARIO_DIR) + "/EA.yaml");
    ASSERT_TRUE(ea.ok()) << ea.error.str();
    EXPECT_EQ(ea.scenario->vehicle.size(), 3u);
    EXPECT_NEAR(ea.scenario->vehicle[2].Lh_m, 0.032, 1e-15);
    EXPECT_NEAR(ea.scenario->model[2].Lh_m, 0.032, 1e-15); // exact model by default
    EXPECT_EQ(ea.scenario->reference.direction, NSNT_DIR_BACKWARD);
    EXPECT_TRUE(ea.scenario->warnings.empty());

    const auto eb = load_scenario(std::string(NSNT_SCENARIO_DIR) + "/EB.yaml");
    ASSERT_TRUE(eb.ok()) << eb.error.str();
    EXPECT_NEAR(eb.scenario->vehicle[2].Lh_m, -0.008, 1e-15);
    EXPECT_NEAR(eb.scenario->model[2].Lh_m, 0.016, 1e-15);
    EXPECT_NEAR(eb.scenario->reference.lissajous.px_rad, 1.5707963267948966, 1e-15);
    const auto &w = eb.scenario->warnings;
    EXPECT_TRUE(std::any_of(w.begin(), w.end(), [](const std::string &s) {
        return s.find("assumption A2") != std::string::npos;
    })) << "EB breaks A2 on purpose and must say so";

    const auto ec = load_scenario(std::string(NSNT_SCENARIO_DIR) + "/EC.yaml");
    ASSERT_TRUE(ec.ok()) << ec.error.str();
    EXPECT_EQ(ec.scenario->reference.direction, NSNT_DIR_FORWARD);
    EXPECT_NEAR(ec.scenario->model[0].Lh_m, -0.016, 1e-15);
    EXPECT_TRUE(ec.scenario->warnings.empty());
}

TEST(Defaults, FillEveryOptionalKey) {
    const auto r = parse_scenario(valid_text(), "mem.yaml");
    ASSERT_TRUE(r.ok()) << r.error.str();
    const auto &s = *r.scenario;
    EXPECT_NEAR(s.tractor.wheel_radius_m, 0.05, 1e-15);
    EXPECT_NEAR(s.tractor.track_width_m, 0.3, 1e-15);
    EXPECT_NEAR(s.tractor.max_wheel_speed_radps, 10.0, 1e-15);
    EXPECT_NEAR(s.rate_hz, 100.0, 1e-12);
    EXPECT_NEAR(s.outer_loop.samson.k0_pm2, 90.0, 1e-12);
    EXPECT_NEAR(s.outer_loop.samson.xi, 1.0, 1e-15);
    ASSERT_EQ(s.model.size(), 3u);
    EXPECT_NEAR(s.model[1].Lh_m, 0.048, 1e-15);
    ASSERT_EQ(s.initial_beta_rad.size(), 3u);
    EXPECT_NEAR(s.initial_beta_rad[2], 0.0, 1e-15);
    EXPECT_NEAR(s.pose_offset.x_m, 0.0, 1e-15);
    EXPECT_NEAR(s.steady_from_s, 10.0, 1e-12); // duration / 2
    EXPECT_NEAR(s.reference.lissajous.px_rad, 0.0, 1e-15);
    EXPECT_EQ(nsnt::sim::period_count(s), 2000);
}

TEST(Kanayama, TakesOnlyItsOwnGains) {
    std::string text = valid_text();
    text.replace(text.find("{law: samson}"), 13, "{law: kanayama, kx: 3, ky: 50, ktheta: 12}");
    const auto r = parse_scenario(text, "mem.yaml");
    ASSERT_TRUE(r.ok()) << r.error.str();
    EXPECT_EQ(r.scenario->outer_loop.law, NSNT_LAW_KANAYAMA);
    EXPECT_NEAR(r.scenario->outer_loop.kanayama.ky_pm2, 50.0, 1e-12);

    std::string bad = valid_text();
    bad.replace(bad.find("{law: samson}"), 13, "{law: kanayama, k0: 90}");
    const auto b = parse_scenario(bad, "mem.yaml");
    ASSERT_FALSE(b.ok());
    EXPECT_NE(b.error.str().find("controller.outer_loop.k0: unknown key for law kanayama"), std::string::npos)
        << b.error.str();
}

TEST(YamlText, TextYamlCppsLoadAllHangsOnIsRefused) {
    // yaml-cpp 0.7's LoadAll never returns on these (found by fuzz.scenario);
    // the parser reads the first document with Load and finds a second itself.
    const std::string fuzz_found = "vehicle:\n  trailers:\n    - {L: 0.229, Lh: 0.048}\n   , direction: backward}\n";
    for (const std::string &text : {std::string(","), std::string("  ,"), std::string("# note\n\n, a"), fuzz_found,
                                    valid_text() + "---\n,\n", std::string("--- ,")}) {
        const auto r = parse_scenario(text, "mem.yaml");
        ASSERT_FALSE(r.ok()) << text;
        EXPECT_EQ(r.error.file, "mem.yaml") << r.error.str();
    }
    const auto second = parse_scenario(valid_text() + "---\n,\n", "mem.yaml");
    EXPECT_NE(second.error.message.find("a second YAML document"), std::string::npos) << second.error.str();
    // Markers of one document, comments and directives are not a second one.
    EXPECT_TRUE(parse_scenario("%YAML 1.2\n--- # the scenario\n" + valid_text() + "...\n# end\n", "mem.yaml").ok());
    const auto after_end = parse_scenario(valid_text() + "...\nname: again\n", "mem.yaml");
    EXPECT_NE(after_end.error.message.find("a second YAML document"), std::string::npos) << after_end.error.str();
}

TEST(LineReference, DefaultsAndDirection) {
    std::string text = valid_text();
    text.replace(text.find("reference:"), std::string::npos,
                 "reference: {kind: line, speed: 0.05, heading: 0.5, direction: forward}\n");
    // Forward motion with positive offsets breaks (19): a warning, not an error.
    const auto r = parse_scenario(text, "mem.yaml");
    ASSERT_TRUE(r.ok()) << r.error.str();
    EXPECT_EQ(r.scenario->reference.kind, NSNT_REF_LINE);
    EXPECT_NEAR(r.scenario->reference.line.speed_mps, 0.05, 1e-15);
    EXPECT_NEAR(r.scenario->reference.line.x0_m, 0.0, 1e-15);
    ASSERT_EQ(r.scenario->warnings.size(), 1u);
    EXPECT_NE(r.scenario->warnings[0].find("S-P condition (19)"), std::string::npos);
}

TEST(DurationOverride, ReplacesDurationAndSteadyDefault) {
    ParseOptions o;
    o.duration_override_s = 4.0;
    const auto r = parse_scenario(valid_text(), "mem.yaml", o);
    ASSERT_TRUE(r.ok()) << r.error.str();
    EXPECT_NEAR(r.scenario->duration_s, 4.0, 1e-15);
    EXPECT_NEAR(r.scenario->steady_from_s, 2.0, 1e-15);
    EXPECT_EQ(nsnt::sim::period_count(*r.scenario), 400);

    o.duration_override_s = -1.0;
    const auto bad = parse_scenario(valid_text(), "mem.yaml", o);
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error.key, "--duration");
    EXPECT_EQ(bad.error.line, 0);
}

TEST(VerdictKeys, DefaultsAndValuesAreRead) {
    const auto d = parse_scenario(valid_text(), "mem.yaml");
    ASSERT_TRUE(d.ok()) << d.error.str();
    EXPECT_EQ(d.scenario->verdict.converged_position_m, 1e-3);
    EXPECT_EQ(d.scenario->verdict.bounded_position_m, 10e-3);
    const nsnt::sim::VerdictWindow w = nsnt::sim::verdict_window(*d.scenario);
    EXPECT_EQ(w.steady_from_s, 10.0);
    EXPECT_EQ(w.end_s, 20.0); // the duration
    const auto r = parse_scenario(valid_text("metrics: {steady_from: 4, verdict: {converged_position: 0.004, "
                                             "bounded_position: 0.05}}\n"),
                                  "mem.yaml");
    ASSERT_TRUE(r.ok()) << r.error.str();
    EXPECT_EQ(r.scenario->verdict.converged_position_m, 0.004);
    EXPECT_EQ(r.scenario->verdict.bounded_position_m, 0.05);
    EXPECT_EQ(nsnt::sim::verdict_window(*r.scenario).thresholds.bounded_position_m, 0.05);
    const auto one = parse_scenario(valid_text("metrics: {verdict: {bounded_position: 0.002}}\n"), "mem.yaml");
    ASSERT_TRUE(one.ok()) << one.error.str();
    EXPECT_EQ(one.scenario->verdict.converged_position_m, 1e-3) << "the other keeps its default";
}

TEST(VerdictKeys, BadValuesAreRefusedAtTheirKey) {
    struct Case {
        const char *metrics;
        const char *key;
        const char *message;
    };
    const Case cases[] = {
        {"{verdict: {converged_position: 0}}", "metrics.verdict.converged_position", "must lie in (0, 1000] m, got 0"},
        {"{verdict: {bounded_position: -0.01}}", "metrics.verdict.bounded_position",
         "must lie in (0, 1000] m, got -0.01"},
        {"{verdict: {converged_position: 0.02}}", "metrics.verdict.converged_position",
         "converged_position must be below bounded_position (a converged run is bounded), got 0.02 m and 0.01 m"},
        {"{verdict: {bounded_position: 0.001}}", "metrics.verdict.bounded_position",
         "converged_position must be below bounded_position (a converged run is bounded), got 0.001 m and 0.001 m"},
        {"{verdict: {converged_position: \"1 mm\"}}", "metrics.verdict.converged_position", "expected a number"},
        {"{verdict: {converged: 0.001}}", "metrics.verdict.converged", "unknown key"},
        {"{verdict: 0.001}", "metrics.verdict", "expected a map"},
    };
    for (const Case &c : cases) {
        const auto r = parse_scenario(valid_text("metrics:\n  " + std::string(c.metrics) + "\n"), "mem.yaml");
        ASSERT_FALSE(r.ok()) << c.metrics;
        EXPECT_EQ(r.error.key, c.key) << c.metrics << ": " << r.error.str();
        EXPECT_NE(r.error.message.find(c.message), std::string::npos) << c.metrics << ": " << r.error.str();
        EXPECT_EQ(r.error.line, 9) << c.metrics << ": " << r.error.str();
    }
}

TEST(DurationOverride, NeedsAtLeastOnePeriod) {
    // 0.004 s at 100 Hz rounds to 0 periods: a run with no samples must not "pass".
    ParseOptions o;
    o.duration_override_s = 0.004;
    const auto r = parse_scenario(valid_text(), "mem.yaml", o);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error.key, "--duration");
    EXPECT_NE(r.error.message.find("gives 0 control periods"), std::string::npos) << r.error.message;
    o.duration_override_s = 0.005; // rounds to 1 period; the steady window then starts at its sample
    const auto one = parse_scenario(valid_text(), "mem.yaml", o);
    ASSERT_TRUE(one.ok()) << one.error.str();
    EXPECT_EQ(nsnt::sim::period_count(*one.scenario), 1);
    EXPECT_EQ(one.scenario->steady_from_s, 0.0);
}

TEST(DurationOverride, ReachesTheC2Scan) {
    // wx = wy, zero phases: a back-and-forth segment whose speed vanishes at t = 5 pi.
    std::string text = valid_text();
    text.replace(text.find("wy: 0.15"), 8, "wy: 0.1");
    ParseOptions o;
    o.duration_override_s = 10.0;
    EXPECT_TRUE(parse_scenario(text, "mem.yaml", o).ok()) << "t < 15.7 s: C2 still holds";
    o.duration_override_s = 20.0;
    const auto r = parse_scenario(text, "mem.yaml", o);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error.key, "reference");
    EXPECT_NE(r.error.message.find("t = 15.70"), std::string::npos) << r.error.message;
}

TEST(ErrorText, HasFileLineKeyMessage) {
    const nsnt::sim::ScenarioError e{"scenarios/bad.yaml", 7, "vehicle.trailers[2].Lh", "hitching offset is 0"};
    EXPECT_EQ(e.str(), "scenarios/bad.yaml:7: vehicle.trailers[2].Lh: hitching offset is 0");
    const nsnt::sim::ScenarioError no_line{"x.yaml", 0, "", "cannot read the file"};
    EXPECT_EQ(no_line.str(), "x.yaml: cannot read the file");
}

TEST(Files, MissingFileIsAnErrorNotACrash) {
    const auto r = load_scenario("/nonexistent/dir/none.yaml");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error.str().find("cannot read the file"), std::string::npos);
}

TEST(Files, DirectoryIsNamedAsSuch) {
    const auto r = load_scenario(NSNT_BAD_SCENARIO_DIR);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error.str().find("cannot read the file: is a directory"), std::string::npos) << r.error.str();
}

TEST(Files, OnlyRegularFilesAreRead) {
    const auto zero = load_scenario("/dev/zero");
    ASSERT_FALSE(zero.ok());
    EXPECT_EQ(zero.error.str(), "/dev/zero: cannot read the file: not a regular file (a character device)");
    const fs::path fifo = fs::path(testing::TempDir()) / "scenario_test.fifo";
    fs::remove(fifo);
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    // No writer: a blocking open would wait for ever; the FIFO is refused instead.
    const auto r = load_scenario(fifo.string());
    fs::remove(fifo);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error.str(), fifo.string() + ": cannot read the file: not a regular file (a FIFO)");
}

TEST(Files, AFileUpToTheLimitIsReadOneByteMoreIsRefused) {
    const fs::path path = fs::path(testing::TempDir()) / "scenario_test_limit.yaml";
    // A valid scenario padded with a comment to exactly kMaxScenarioBytes.
    std::string text = valid_text() + "#";
    text.append(nsnt::sim::kMaxScenarioBytes - text.size(), 'x');
    ASSERT_EQ(text.size(), nsnt::sim::kMaxScenarioBytes);
    std::ofstream(path, std::ios::binary) << text;
    const auto at_limit = load_scenario(path.string());
    EXPECT_TRUE(at_limit.ok()) << at_limit.error.str();
    std::ofstream(path, std::ios::binary) << text << "x";
    const auto over = load_scenario(path.string());
    fs::remove(path);
    ASSERT_FALSE(over.ok());
    EXPECT_EQ(over.error.line, 0);
    EXPECT_EQ(over.error.str().rfind(path.string() + ": the file is larger than " +
                                         std::to_string(nsnt::sim::kMaxScenarioBytes) + " bytes",
                                     0),
              0u)
        << over.error.str();
}

TEST(ErrorText, AnEchoedValueIsCutAt80Characters) {
    const std::string law(5000, 'k');
    std::string text = valid_text();
    text.replace(text.find("law: samson"), 11, "law: " + law);
    const auto r = parse_scenario(text, "mem.yaml");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error.message, "unknown law '" + law.substr(0, 80) + "...' (known: samson, kanayama)");
    // A number's text too, and a cut never splits a UTF-8 character.
    std::string accents;
    for (int i = 0; i < 100; ++i) {
        accents += "\xc3\xa9";
    }
    const auto u = parse_scenario(valid_text("metrics: {steady_from: " + accents + "}\n"), "mem.yaml");
    ASSERT_FALSE(u.ok());
    std::string cut;
    for (int i = 0; i < 80; ++i) {
        cut += "\xc3\xa9";
    }
    EXPECT_EQ(u.error.message, "expected a number, got '" + cut + "...'");
    const std::string short_word = "samsonn";
    text = valid_text();
    text.replace(text.find("law: samson"), 11, "law: " + short_word);
    EXPECT_EQ(parse_scenario(text, "mem.yaml").error.message, "unknown law 'samsonn' (known: samson, kanayama)");
}

TEST(Documents, AnEmptySecondDocumentIsRejectedAtItsMarker) {
    const auto r = parse_scenario(valid_text("---\n"), "mem.yaml");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error.message.find("a second YAML document"), std::string::npos) << r.error.str();
    EXPECT_EQ(r.error.line, 8);
    EXPECT_TRUE(parse_scenario("---\n" + valid_text() + "...\n", "mem.yaml").ok()) << "markers of one document";
}

TEST(Tags, OnlyNumericTagsReadAsNumbers) {
    EXPECT_TRUE(parse_scenario(valid_text("metrics: {steady_from: !!float 3}\n"), "mem.yaml").ok());
    EXPECT_TRUE(parse_scenario(valid_text("metrics: {steady_from: !!int 3}\n"), "mem.yaml").ok());
    for (const char *tag : {"!!str", "!!bool", "!foo", "!"}) {
        const auto r = parse_scenario(valid_text(std::string("metrics: {steady_from: ") + tag + " 3}\n"), "mem.yaml");
        EXPECT_FALSE(r.ok()) << tag;
        EXPECT_EQ(r.error.key, "metrics.steady_from") << tag;
    }
    std::string text = valid_text();
    text.insert(text.find("  outer_loop"), "  estimator: {latency_compensation: !!str true}\n");
    const auto b = parse_scenario(text, "mem.yaml");
    ASSERT_FALSE(b.ok()) << "!!str true is text";
    EXPECT_EQ(b.error.key, "controller.estimator.latency_compensation");
}

TEST(Utf8, ValidNamesPassInvalidOnesAreRejected) {
    std::string text = valid_text();
    text.replace(0, 8, "name: caf\xc3\xa9\n");
    const auto ok = parse_scenario(text, "mem.yaml");
    ASSERT_TRUE(ok.ok()) << ok.error.str();
    EXPECT_EQ(ok.scenario->name, "caf\xc3\xa9");
    text.replace(0, 12, "name: caf\xe9\n"); // Latin-1
    const auto bad = parse_scenario(text, "mem.yaml");
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error.key, "name");
    EXPECT_EQ(bad.error.line, 1);
    EXPECT_NE(bad.error.message.find("not valid UTF-8"), std::string::npos) << bad.error.message;
}

TEST(Robustness, GarbageNeverThrows) {
    // Odd inputs a user could produce: none may throw or crash, all must be rejected.
    const std::vector<std::string> inputs = {"",
                                             "---",
                                             "[",
                                             "{",
                                             "name: [",
                                             "\t",
                                             "name: x\nduration: 1e999\n",
                                             "&a [*a]",
                                             "!!binary x",
                                             "name: x\nduration: 1\nvehicle: {trailers: [[1, 2]]}\n",
                                             "? [a]\n: b\n",
                                             "name: ~\n",
                                             valid_text("initial: {beta: [0, 0, {a: 1}]}\n"),
                                             valid_text("metrics: 3\n")};
    for (const std::string &text : inputs) {
        nsnt::sim::ParseResult r;
        EXPECT_NO_THROW(r = parse_scenario(text, "mem.yaml")) << text;
        EXPECT_FALSE(r.ok()) << text;
        EXPECT_FALSE(r.error.message.empty()) << text;
    }
}

} // namespace
