// summary.json as nlohmann-json writes it: escaping, invalid UTF-8 replaced,
// non-finite numbers as null, and every value and key of a real run read back.
#include "nsnt/sim/io/summary.hpp"
#include "nsnt/sim/run/metrics.hpp"
#include "nsnt/sim/run/runner.hpp"
#include "nsnt/sim/scenario.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace {

// Returns a one-trailer scenario named name, read from file, enough for summary_json.
nsnt::sim::Scenario minimal_scenario(const std::string &name, const std::string &file) {
    nsnt::sim::Scenario s;
    s.name = name;
    s.file = file;
    s.vehicle = {{0.2, 0.05}};
    s.model = s.vehicle;
    s.rate_hz = 100.0;
    return s;
}

TEST(Json, EscapesStrings) {
    const nsnt::sim::Scenario s = minimal_scenario("quote\" back\\slash\nnew\x01", "f.yaml");
    const nsnt::sim::RunResult empty; // named: GCC 12's -Wmaybe-uninitialized misreads a RunResult{} temporary
    const std::string json = nsnt::sim::summary_json(s, empty);
    EXPECT_NE(json.find(R"("name": "quote\" back\\slash\nnew\u0001")"), std::string::npos) << json;
}

TEST(Json, ReplacesInvalidUtf8SoTheFileStaysJson) {
    // The scenario path comes from the command line and may be any bytes.
    const nsnt::sim::Scenario s =
        minimal_scenario("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x9a\x9c", // valid 2-, 3- and 4-byte sequences pass through
                         "bad\xff\xc3(\xed\xa0\x80\xc0\xaf\xe2\x82.yaml"); // stray, truncated, surrogate, overlong
    const nsnt::sim::RunResult empty; // named: GCC 12's -Wmaybe-uninitialized misreads a RunResult{} temporary
    const std::string json = nsnt::sim::summary_json(s, empty);
    // A strict parser (it throws on invalid UTF-8) reads it back.
    nlohmann::json d;
    ASSERT_NO_THROW(d = nlohmann::json::parse(json)) << json;
    EXPECT_EQ(d["scenario"]["name"], s.name);
    const std::string file = d["scenario"]["file"];
    const std::string replacement = "\xef\xbf\xbd"; // U+FFFD
    EXPECT_EQ(file.rfind("bad" + replacement, 0), 0u) << file;
    EXPECT_NE(file.find("(" + replacement), std::string::npos) << file;
    EXPECT_EQ(file.substr(file.size() - 5), ".yaml") << file;
    for (const char c : json) {
        EXPECT_LT(static_cast<unsigned char>(c), 0xF5) << "a byte never valid in UTF-8";
    }
}

TEST(Json, HoldsTheRunAsItWas) {
    // Every number round-trips: the file says what the run computed, to the last bit.
    nsnt::sim::ParseOptions o;
    o.duration_override_s = 2.0;
    const auto parsed = nsnt::sim::load_scenario(std::string(NSNT_SCENARIO_DIR) + "/EC.yaml", o);
    ASSERT_TRUE(parsed.ok()) << parsed.error.str();
    const nsnt::sim::Scenario &sc = *parsed.scenario;
    nsnt::sim::RunOptions ro;
    ro.mode = nsnt::sim::Mode::realistic;
    const auto r = nsnt::sim::run(sc, ro);
    ASSERT_TRUE(r.completed) << r.stop_reason;
    const nlohmann::json d = nlohmann::json::parse(nsnt::sim::summary_json(sc, r));
    EXPECT_EQ(d.at("mode"), "realistic");
    EXPECT_EQ(d.at("core"), "float");
    EXPECT_EQ(d.at("seed").get<std::uint64_t>(), r.realistic.seed);
    EXPECT_EQ(d.at("periods").get<long>(), r.periods);
    EXPECT_EQ(d.at("n_trailers").get<std::size_t>(), sc.vehicle.size());
    EXPECT_DOUBLE_EQ(d.at("duration_s").get<double>(), 2.0);
    EXPECT_DOUBLE_EQ(d.at("errors").at("position_rms_m").get<double>(), r.metrics.position_rms_m);
    EXPECT_DOUBLE_EQ(d.at("errors").at("heading_final_rad").get<double>(), r.metrics.heading_final_rad);
    EXPECT_DOUBLE_EQ(d.at("estimation").at("position_rms_m").get<double>(), r.realistic.estimate_position_rms_m);
    EXPECT_DOUBLE_EQ(d.at("drives").at("max_current_A").get<double>(), r.realistic.max_current_A);
    EXPECT_EQ(d.at("camera").at("delivered").get<long>(), r.realistic.camera.delivered);
    ASSERT_EQ(d.at("max_abs_beta_rad").size(), r.metrics.max_abs_beta_rad.size());
    for (std::size_t i = 0; i < r.metrics.max_abs_beta_rad.size(); ++i) {
        EXPECT_DOUBLE_EQ(d.at("max_abs_beta_rad").at(i).get<double>(), r.metrics.max_abs_beta_rad[i]) << i;
    }
    ASSERT_EQ(d.at("vehicle").at("trailers").size(), sc.vehicle.size());
    EXPECT_DOUBLE_EQ(d.at("vehicle").at("trailers").at(0).at("Lh").get<double>(), sc.vehicle[0].Lh_m);
    EXPECT_EQ(d.at("verdict"), nsnt::sim::verdict_name(r.metrics.verdict));
    EXPECT_DOUBLE_EQ(d.at("verdict_thresholds").at("converged_position_m").get<double>(),
                     sc.verdict.converged_position_m);
    EXPECT_DOUBLE_EQ(d.at("verdict_thresholds").at("bounded_position_m").get<double>(), sc.verdict.bounded_position_m);
    const nlohmann::json &tests = d.at("verdict_tests");
    EXPECT_EQ(tests.at("bounded").get<bool>(), r.metrics.tests.bounded);
    EXPECT_EQ(tests.at("converged").get<bool>(), r.metrics.tests.converged);
    EXPECT_EQ(tests.at("no_fault").get<bool>(), r.metrics.fault_periods == 0);
    EXPECT_DOUBLE_EQ(tests.at("position_max_late_m").get<double>(), r.metrics.tests.position_max_late_m);
    EXPECT_DOUBLE_EQ(tests.at("split_s").get<double>(), 0.5 * (sc.steady_from_s + 2.0));
    EXPECT_TRUE(tests.at("first_fault_t_s").is_null() == (r.metrics.fault_periods == 0));
    // The keys in the order docs/scenarios.md describes them.
    std::vector<std::string> keys;
    const nlohmann::ordered_json ordered = nlohmann::ordered_json::parse(nsnt::sim::summary_json(sc, r));
    for (const auto &item : ordered.items()) {
        keys.push_back(item.key());
    }
    const std::vector<std::string> want = {"nsnt_sim_version",
                                           "scenario",
                                           "mode",
                                           "seed",
                                           "core",
                                           "duration_s",
                                           "rate_hz",
                                           "plant_step_s",
                                           "n_trailers",
                                           "outer_loop",
                                           "vehicle",
                                           "model",
                                           "initial",
                                           "reference",
                                           "sensors",
                                           "warnings",
                                           "completed",
                                           "periods",
                                           "errors",
                                           "max_abs_beta_rad",
                                           "jackknife",
                                           "scaling",
                                           "amplification",
                                           "max_abs_command",
                                           "faults",
                                           "estimation",
                                           "camera",
                                           "drives",
                                           "stop",
                                           "pacing",
                                           "can",
                                           "wall_time_s",
                                           "real_time_factor",
                                           "verdict",
                                           "verdict_reason",
                                           "verdict_thresholds",
                                           "verdict_tests"};
    EXPECT_EQ(keys, want);
}

TEST(Json, NonFiniteNumbersBecomeNull) {
    const nsnt::sim::Scenario s = minimal_scenario("n", "f.yaml");
    nsnt::sim::RunResult r;
    r.real_time_factor = std::numeric_limits<double>::infinity();
    r.wall_time_s = std::numeric_limits<double>::quiet_NaN();
    const nlohmann::json d = nlohmann::json::parse(nsnt::sim::summary_json(s, r));
    EXPECT_TRUE(d["real_time_factor"].is_null());
    EXPECT_TRUE(d["wall_time_s"].is_null());
}

} // namespace
