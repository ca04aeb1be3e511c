// --set on the scenario tree, error attribution, and SHA-256 (host_sim/src/overrides.hpp).
#include "overrides.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace nsnt::sim::detail {
namespace {

// Returns the text of scenarios/NAME.yaml.
std::string scenario_text(const std::string &name) {
    std::ifstream in(std::string(NSNT_SCENARIO_DIR) + "/" + name + ".yaml");
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// Returns the settings of arguments ("KEY=VALUE" each).
std::vector<Setting> settings_of(const std::vector<std::string> &arguments) {
    std::vector<Setting> settings;
    for (const std::string &argument : arguments) {
        Setting s;
        std::string problem;
        EXPECT_TRUE(parse_setting(argument, s, problem)) << problem;
        settings.push_back(s);
    }
    return settings;
}

TEST(Sha256, MatchesTheFipsExamplesAcrossBlockBoundaries) {
    EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    // 56 bytes: the length no longer fits the first block.
    EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
              "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    EXPECT_EQ(sha256_hex(std::string(1000000, 'a')),
              "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Settings, ReplaceANestedKeyAndAListEntryAsTheFileWould) {
    ResolvedTree tree;
    const ParseResult r = parse_scenario_with(
        scenario_text("EA"), "EA.yaml", ParseOptions{},
        settings_of({"controller.outer_loop.k0=50", "vehicle.trailers[2].Lh=0.02", "initial.pose_offset={x: 0.1}"}),
        tree);
    ASSERT_TRUE(r.ok()) << r.error.str();
    EXPECT_DOUBLE_EQ(r.scenario->outer_loop.samson.k0_pm2, 50.0);
    EXPECT_DOUBLE_EQ(r.scenario->vehicle[2].Lh_m, 0.02);
    EXPECT_DOUBLE_EQ(r.scenario->vehicle[1].Lh_m, 0.048);
    EXPECT_DOUBLE_EQ(r.scenario->pose_offset.x_m, 0.1);
    EXPECT_DOUBLE_EQ(r.scenario->pose_offset.y_m, 0.0); // the whole map was replaced
    const std::string yaml = resolved_yaml(tree.root);
    EXPECT_NE(yaml.find("k0: 50\n"), std::string::npos) << yaml;
    EXPECT_EQ(yaml.find('#'), std::string::npos) << "comments kept: " << yaml;
}

TEST(Settings, ErrorsInWhatASetSuppliedNameIt) {
    ResolvedTree tree;
    const ParseResult r = parse_scenario_with(scenario_text("EA"), "EA.yaml", ParseOptions{},
                                              settings_of({"controller.outer_loop.xi=-1"}), tree);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error.file, "--set controller.outer_loop.xi=-1");
    EXPECT_EQ(r.error.line, 0);
    EXPECT_EQ(r.error.key, "controller.outer_loop.xi");
}

TEST(Settings, ErrorsElsewhereKeepTheFileAndLine) {
    const ScenarioError from_file{"EA.yaml", 9, "vehicle.trailers", "the chain's gain"};
    ResolvedTree tree;
    tree.supplied_paths = {"vehicle.trailers[2].Lh", "vehicle.trailer"};
    tree.supplied_by = {"--set vehicle.trailers[2].Lh=5", "--set vehicle.trailer=1"};
    const ScenarioError kept = attribute_error(from_file, tree);
    EXPECT_EQ(kept.file, "EA.yaml");
    EXPECT_EQ(kept.line, 9);
    const ScenarioError under{"EA.yaml", 1, "vehicle.trailers[2].Lh", "out of range"};
    EXPECT_EQ(attribute_error(under, tree).file, "--set vehicle.trailers[2].Lh=5");
}

TEST(Settings, AnIndexOutOfRangeIsRefusedBeforeTheParser) {
    ResolvedTree tree;
    const ParseResult r = parse_scenario_with(scenario_text("EA"), "EA.yaml", ParseOptions{},
                                              settings_of({"vehicle.trailers[7].L=1"}), tree);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error.str(), "--set vehicle.trailers[7].L=1: vehicle.trailers[7].L: index 7 out of range: "
                             "vehicle.trailers has 3 entries (0..2)");
}

TEST(Settings, AKeyWithoutValueIsRefused) {
    Setting s;
    std::string problem;
    EXPECT_FALSE(parse_setting("=3", s, problem));
    EXPECT_EQ(problem, "--set needs KEY=VALUE, got '=3'");
    ASSERT_TRUE(parse_setting("a.b=x=y", s, problem));
    EXPECT_EQ(s.key, "a.b");
    EXPECT_EQ(s.value, "x=y");
}

} // namespace
} // namespace nsnt::sim::detail
