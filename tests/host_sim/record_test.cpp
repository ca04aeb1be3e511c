// The per-period record (nsnt/sim/run/record.hpp) as trace.csv gets it: the header
// and every row of a real run have the column count the table gives, for
// N = 1 and N = 3 in both modes (the N = 1 headers spelled out), the widest
// possible row fits its buffer, and a row never disagrees with the header.
#include "nsnt/sim/io/trace_writer.hpp"
#include "nsnt/sim/run/record.hpp"
#include "nsnt/sim/run/runner.hpp"
#include "nsnt/sim/scenario.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace {

namespace fs = std::filesystem;
using nsnt::sim::PeriodSample;

// Returns the comma-separated fields of line.
std::vector<std::string> split(const std::string &line) {
    std::vector<std::string> fields;
    std::stringstream in(line);
    std::string field;
    while (std::getline(in, field, ',')) {
        fields.push_back(field);
    }
    if (!line.empty() && line.back() == ',') {
        fields.emplace_back(); // getline drops a trailing empty field
    }
    return fields;
}

// Returns the lines of the file at path.
std::vector<std::string> read_lines(const fs::path &path) {
    std::ifstream in(path, std::ios::binary);
    std::vector<std::string> lines;
    std::string line;
    while (std::getline(in, line)) {
        lines.push_back(line);
    }
    return lines;
}

// Replaces the first from in text by to; returns false when it is not there.
bool replace_once(std::string &text, const std::string &from, const std::string &to) {
    const auto at = text.find(from);
    if (at == std::string::npos) {
        return false;
    }
    text.replace(at, from.size(), to);
    return true;
}

// Returns the text of EA.yaml cut down to its last n_trailers trailers (n = 1
// or 3), or "" when the file no longer reads as this test expects.
std::string ea_text(std::size_t n_trailers) {
    std::ifstream in(std::string(NSNT_SCENARIO_DIR) + "/EA.yaml");
    std::stringstream text;
    text << in.rdbuf();
    std::string yaml = text.str();
    if (n_trailers == 1 && !(replace_once(yaml, "    - {L: 0.229, Lh: 0.048}\n    - {L: 0.229, Lh: 0.048}\n", "") &&
                             replace_once(yaml, "beta: [0.0, 0.0, 0.0]", "beta: [0.0]") &&
                             replace_once(yaml, "offsets: [0.0, 0.0, 0.0]", "offsets: [0.0]"))) {
        return "";
    }
    return yaml;
}

// Returns a fresh file path for this test case.
fs::path temp_path(const std::string &name) {
    const fs::path dir = fs::temp_directory_path() / "nsnt_record_test";
    fs::create_directories(dir);
    return dir / name;
}

class TraceRows : public ::testing::TestWithParam<std::tuple<std::size_t, bool>> {};

TEST_P(TraceRows, HeaderAndEveryRowHaveTheColumnsOfTheRecord) {
    const auto [n_trailers, realistic] = GetParam();
    const std::string yaml = ea_text(n_trailers);
    ASSERT_FALSE(yaml.empty()) << "EA.yaml no longer has the trailers this test cuts";
    nsnt::sim::ParseOptions po;
    po.duration_override_s = 2.0;
    const auto parsed = nsnt::sim::parse_scenario(yaml, "EA-cut.yaml", po);
    ASSERT_TRUE(parsed.ok()) << parsed.error.str();
    ASSERT_EQ(parsed.scenario->vehicle.size(), n_trailers);

    const fs::path path =
        temp_path("trace_n" + std::to_string(n_trailers) + (realistic ? "_realistic" : "_ideal") + ".csv");
    nsnt::sim::TraceWriter writer;
    std::string error;
    ASSERT_TRUE(writer.open(path.string(), n_trailers, error, realistic)) << error;
    nsnt::sim::RunOptions ro;
    ro.mode = realistic ? nsnt::sim::Mode::realistic : nsnt::sim::Mode::ideal;
    ro.observer = &writer;
    const auto result = nsnt::sim::run(*parsed.scenario, ro);
    ASSERT_TRUE(result.completed) << result.stop_reason;
    ASSERT_TRUE(writer.close(error)) << error;

    const std::vector<std::string> lines = read_lines(path);
    ASSERT_EQ(lines.size(), static_cast<std::size_t>(result.periods) + 1);
    const std::size_t columns = nsnt::sim::trace_column_count(n_trailers, realistic);
    const std::vector<std::string> header = split(lines[0]);
    ASSERT_EQ(header.size(), columns) << lines[0];
    if (n_trailers == 1) {
        // Spelled out here, not built from the record: what a reader of a
        // one-trailer trace finds on its first line.
        const std::string ideal =
            "t,theta_r,x_r,y_r,theta_N,x_N,y_N,beta_1,omega_0,v_0,omega_Nr,v_Nr,e_theta,e_x,e_y,e_pos,"
            "omega_0_raw,v_0_raw,scale,wheel_right,wheel_left,jackknife,fault";
        const std::string appended =
            ",theta_N_est,x_N_est,y_N_est,beta_meas_1,wheel_meas_right,wheel_meas_left,wheel_true_right,"
            "wheel_true_left,voltage_right,voltage_left,current_right,current_left,camera,camera_theta,camera_x,"
            "camera_y,camera_capture_t,camera_outlier,camera_accepted,camera_rejected,status,stop_factor,target_fault,"
            "drive_factor";
        EXPECT_EQ(lines[0], realistic ? ideal + appended : ideal);
    }
    for (std::size_t row = 1; row < lines.size(); ++row) {
        const std::vector<std::string> fields = split(lines[row]);
        ASSERT_EQ(fields.size(), columns) << "line " << row + 1 << ": " << lines[row];
        for (std::size_t c = 0; c < fields.size(); ++c) {
            ASSERT_FALSE(fields[c].empty()) << "line " << row + 1 << ", column " << header[c];
        }
    }
    fs::remove(path);
}

INSTANTIATE_TEST_SUITE_P(OneAndThreeTrailersBothModes, TraceRows,
                         ::testing::Combine(::testing::Values(std::size_t{1}, std::size_t{3}), ::testing::Bool()),
                         [](const auto &info) {
                             return "N" + std::to_string(std::get<0>(info.param)) +
                                    (std::get<1>(info.param) ? "_realistic" : "_ideal");
                         });

TEST(TraceRows, TheWidestRowAtTheMostTrailersIsWrittenWhole) {
    // Every number at its longest %.9g text, every integer at its longest.
    PeriodSample s;
    const double wide = -1.23456789e-300;
    s.n_trailers = NSNT_MAX_TRAILERS;
    s.realistic = true;
    s.t_s = s.omega_Nr_radps = s.v_Nr_mps = wide;
    s.ref = nsnt::sim::Pose{wide, wide, wide};
    s.q_N = s.q_N_est = s.camera_pose = s.ref;
    s.beta_rad.fill(wide);
    s.beta_meas_rad.fill(wide);
    s.omega_0_radps = s.v_0_mps = s.omega_0_raw_radps = s.v_0_raw_mps = s.scale = wide;
    s.wheel_right_radps = s.wheel_left_radps = s.e_theta_rad = s.e_x_m = s.e_y_m = s.e_pos_m = wide;
    s.wheel_meas_right_radps = s.wheel_meas_left_radps = s.wheel_true_right_radps = s.wheel_true_left_radps = wide;
    s.voltage_right_V = s.voltage_left_V = s.current_right_A = s.current_left_A = wide;
    s.camera_capture_t_s = s.stop_factor = s.drive_factor = wide;
    s.target_faults = std::numeric_limits<std::uint16_t>::max();
    s.jackknife = s.camera_samples = s.status = std::numeric_limits<int>::min();
    s.faults = std::numeric_limits<std::uint16_t>::max();
    s.camera_accepted = s.camera_rejected = std::numeric_limits<std::uint32_t>::max();
    s.camera_outlier = true;

    const fs::path path = temp_path("trace_widest.csv");
    nsnt::sim::TraceWriter writer;
    std::string error;
    ASSERT_TRUE(writer.open(path.string(), NSNT_MAX_TRAILERS, error, true)) << error;
    writer.on_period(s);
    ASSERT_TRUE(writer.close(error)) << error;
    const std::vector<std::string> lines = read_lines(path);
    ASSERT_EQ(lines.size(), 2u);
    const std::vector<std::string> fields = split(lines[1]);
    ASSERT_EQ(fields.size(), nsnt::sim::trace_column_count(NSNT_MAX_TRAILERS, true));
    EXPECT_EQ(fields.front(), "-1.23456789e-300");
    EXPECT_EQ(fields.back(), "-1.23456789e-300");
    const std::vector<std::string> header = split(lines[0]);
    const auto rejected = std::find(header.begin(), header.end(), "camera_rejected");
    ASSERT_NE(rejected, header.end());
    EXPECT_EQ(fields[static_cast<std::size_t>(rejected - header.begin())], "4294967295");
    fs::remove(path);
}

TEST(TraceRows, ASampleWithAnotherTrailerCountIsNotWrittenAndCloseFails) {
    const fs::path path = temp_path("trace_mismatch.csv");
    nsnt::sim::TraceWriter writer;
    std::string error;
    ASSERT_TRUE(writer.open(path.string(), 2, error, false)) << error;
    PeriodSample s;
    s.n_trailers = 3;
    writer.on_period(s);
    EXPECT_FALSE(writer.close(error));
    EXPECT_EQ(error, "cannot write " + path.string() + ": a period has 3 trailers, the header 2");
    const std::vector<std::string> lines = read_lines(path);
    ASSERT_EQ(lines.size(), 1u) << "only the header";
    EXPECT_EQ(lines[0], nsnt::sim::trace_header(2));
    fs::remove(path);
}

TEST(TraceRows, MoreTrailersThanTheRowBufferHoldsAreRefusedAtOpen) {
    nsnt::sim::TraceWriter writer;
    std::string error;
    const fs::path path = temp_path("trace_too_many.csv");
    EXPECT_FALSE(writer.open(path.string(), NSNT_MAX_TRAILERS + 1, error, true));
    EXPECT_NE(error.find(std::to_string(NSNT_MAX_TRAILERS + 1) + " trailers, at most"), std::string::npos) << error;
}

TEST(TraceRows, EveryKthPeriodOnlyAndAKBelowOneRefusedNamingIt) {
    const fs::path path = temp_path("trace_every.csv");
    std::string error;
    for (const long bad : {0L, -4L}) {
        nsnt::sim::TraceWriter writer;
        EXPECT_FALSE(writer.open(path.string(), 2, error, false, bad));
        EXPECT_NE(error.find("a row every " + std::to_string(bad) + " periods, it needs >= 1"), std::string::npos)
            << error;
    }
    nsnt::sim::TraceWriter writer;
    ASSERT_TRUE(writer.open(path.string(), 2, error, false, 4)) << error;
    nsnt::sim::PeriodSample s;
    s.n_trailers = 2;
    for (long k = 0; k < 10; ++k) {
        s.k = k;
        s.t_s = 0.01 * static_cast<double>(k);
        writer.on_period(s);
    }
    ASSERT_TRUE(writer.close(error)) << error;
    const std::vector<std::string> lines = read_lines(path);
    ASSERT_EQ(lines.size(), 4u) << "the header and the periods 0, 4, 8";
    EXPECT_EQ(lines[1].substr(0, 2), "0,");
    EXPECT_EQ(lines[2].substr(0, 5), "0.04,");
    EXPECT_EQ(lines[3].substr(0, 5), "0.08,");
    fs::remove(path);
}

} // namespace
