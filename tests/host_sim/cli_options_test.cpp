// The command line's parts: the number rules shared with the scenario file
// (numbers.hpp), the LCM options on a CLI11 app (lcm_options.hpp), and
// cli_main's verdict on malformed arguments (exit status 2, the culprit named).
#include "command_line.hpp"
#include "lcm_options.hpp"
#include "numbers.hpp"

#include "nsnt/sim/io/cli.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

using nsnt::sim::LcmOptions;
namespace detail = nsnt::sim::detail;

TEST(Numbers, ReadsDecimalExponentAndSignedForms) {
    std::string problem;
    for (const auto &[text, want] :
         {std::pair{"2.5", 2.5}, {"-3", -3.0}, {"+0.5", 0.5}, {"1e-3", 1e-3}, {".25", 0.25}, {"7.", 7.0}}) {
        const std::optional<double> v = detail::parse_number(text, problem);
        ASSERT_TRUE(v) << text << ": " << problem;
        EXPECT_DOUBLE_EQ(*v, want) << text;
    }
    // Below a double's range is what the float controller reads as 0 anyway.
    const std::optional<double> tiny = detail::parse_number("1e-400", problem);
    ASSERT_TRUE(tiny) << problem;
    EXPECT_LT(*tiny, 1e-300);
}

TEST(Numbers, NamesWhatIsWrong) {
    const auto problem_of = [](const char *text) {
        std::string problem;
        EXPECT_FALSE(detail::parse_number(text, problem)) << text;
        return problem;
    };
    EXPECT_EQ(problem_of("abc"), "expected a number, got 'abc'");
    EXPECT_EQ(problem_of(""), "expected a number, got ''");
    EXPECT_EQ(problem_of("1.5s"), "expected a number, got '1.5s'");
    EXPECT_EQ(problem_of("+-1"), "expected a number, got '+-1'");
    EXPECT_EQ(problem_of("0x10"), "expected a number, got '0x10'");
    EXPECT_EQ(problem_of("nan"), "must be a finite number, got 'nan'");
    EXPECT_EQ(problem_of(".inf"), "must be a finite number, got '.inf'");
    EXPECT_EQ(problem_of("-.inf"), "must be a finite number, got '-.inf'");
    EXPECT_EQ(problem_of("1e39"), "is out of the controller's float range: '1e39'");
    EXPECT_EQ(problem_of("1e999"), "is out of the controller's float range: '1e999'");
    std::string problem;
    EXPECT_FALSE(detail::parse_positive("0", problem));
    EXPECT_EQ(problem, "must be > 0, got '0'");
    EXPECT_FALSE(detail::parse_positive("-3", problem));
    EXPECT_EQ(problem, "must be > 0, got '-3'");
}

TEST(Numbers, WholeNumbersAreExactUpTo2To53) {
    std::string problem;
    const auto whole = [&problem](const char *text) {
        return detail::parse_whole(text, 0, detail::kSeedMax, problem);
    };
    EXPECT_EQ(whole("0"), 0L);
    EXPECT_EQ(whole("3.0"), 3L) << "a whole number written as a float";
    EXPECT_EQ(whole("1e3"), 1000L);
    EXPECT_EQ(whole("9007199254740992"), 9007199254740992L);
    EXPECT_EQ(whole("9007199254740991"), 9007199254740991L) << "read exactly, not through a double";
    const std::string range = "must be a whole number in [0, 9007199254740992], got ";
    for (const char *bad :
         {"9007199254740993", "9007199254740993.0", "9.007199254740993e15", "-1", "1.5", "99999999999999999999999"}) {
        EXPECT_FALSE(whole(bad)) << bad;
        EXPECT_EQ(problem, range + "'" + bad + "'") << bad;
    }
    EXPECT_FALSE(whole("1e300"));
    EXPECT_EQ(problem, "is out of the controller's float range: '1e300'");
    EXPECT_FALSE(whole("seven"));
    EXPECT_EQ(problem, "expected a number, got 'seven'");
}

// Returns the LCM options that words (a command line without the program
// name) parse into on an app holding a scenario positional and --quiet, and the
// scenario; error: CLI11's message, "" when it parsed.
LcmOptions parse_lcm(std::vector<std::string> words, std::string &scenario, std::string &error) {
    CLI::App app;
    LcmOptions options;
    bool quiet = false;
    app.add_option("SCENARIO.yaml", scenario);
    app.add_flag("--quiet", quiet);
    detail::add_lcm_options(app, options);
    words = detail::with_default_lcm_url(std::move(words));
    std::reverse(words.begin(), words.end());
    error.clear();
    try {
        app.parse(words);
    } catch (const CLI::ParseError &e) {
        error = detail::parse_error_sentence(app, e);
    }
    return options;
}

TEST(LcmOptions, TheUrlIsOptionalAndOnlyAUrlIsTakenAsOne) {
    const std::string kDefault = "udpm://239.255.76.67:7667?ttl=0";
    std::string scenario, error;

    LcmOptions o = parse_lcm({"--lcm", "memq://", "--lcm-log=run.lcm", "a.yaml"}, scenario, error);
    EXPECT_EQ(error, "");
    EXPECT_EQ(o.url, "memq://");
    EXPECT_EQ(o.log_path, "run.lcm");
    EXPECT_EQ(scenario, "a.yaml");

    o = parse_lcm({"a.yaml", "--lcm=memq://", "--lcm-log", "run.lcm"}, scenario, error);
    EXPECT_EQ(error, "");
    EXPECT_EQ(o.url, "memq://");
    EXPECT_EQ(o.log_path, "run.lcm");

    o = parse_lcm({"a.yaml", "--lcm"}, scenario, error);
    EXPECT_EQ(error, "");
    EXPECT_EQ(o.url, kDefault) << "last on the line";

    o = parse_lcm({"--lcm", "--quiet", "a.yaml"}, scenario, error);
    EXPECT_EQ(error, "");
    EXPECT_EQ(o.url, kDefault) << "an option after --lcm is not its URL";
    EXPECT_EQ(scenario, "a.yaml");

    o = parse_lcm({"--lcm", "a.yaml", "--quiet"}, scenario, error);
    EXPECT_EQ(error, "");
    EXPECT_EQ(o.url, kDefault) << "the scenario after --lcm is not its URL";
    EXPECT_EQ(scenario, "a.yaml");
    EXPECT_TRUE(o.log_path.empty());
}

TEST(LcmOptions, RejectsBadValuesNamingTheOption) {
    std::string scenario, error;
    for (const char *url : {"--lcm=239.255.76.67:7667", "--lcm=udp://x"}) {
        parse_lcm({"a.yaml", url}, scenario, error);
        EXPECT_NE(error.find("--lcm"), std::string::npos) << error;
        EXPECT_NE(error.find("is not an LCM URL"), std::string::npos) << error;
    }
    parse_lcm({"a.yaml", "--lcm-log"}, scenario, error);
    EXPECT_EQ(error, "--lcm-log needs a value (FILE)");
    parse_lcm({"a.yaml", "--lcm-log="}, scenario, error);
    EXPECT_EQ(error, "--lcm-log needs a value (FILE)");
    parse_lcm({"a.yaml", "--lcm-log", "a.lcm", "--lcm-log", "b.lcm"}, scenario, error);
    EXPECT_EQ(error, "--lcm-log given twice ('a.lcm', 'b.lcm'), at most once");
    parse_lcm({"a.yaml", "--lcm", "memq://", "--lcm=memq://"}, scenario, error);
    EXPECT_EQ(error, "--lcm given twice ('memq://', 'memq://'), at most once");
}

// Returns cli_main's exit status for nsnt-sim words..., and what it wrote.
int run_cli(std::initializer_list<const char *> words, std::string &out, std::string &err) {
    std::vector<const char *> argv = {"nsnt-sim"};
    argv.insert(argv.end(), words.begin(), words.end());
    std::ostringstream o, e;
    const int status = nsnt::sim::cli_main(static_cast<int>(argv.size()), argv.data(), o, e, false);
    out = o.str();
    err = e.str();
    return status;
}

TEST(Cli, MalformedArgumentsExit2NamingTheCulprit) {
    const std::string ea = std::string(NSNT_SCENARIO_DIR) + "/EA.yaml";
    struct Case {
        std::vector<std::string> words;
        std::string message; // what stderr must hold
    };
    const std::vector<Case> cases = {
        {{ea, "--frobnicate"}, "nsnt-sim: unknown option '--frobnicate' (try --help)\n"},
        {{"--frobnicate=3", ea}, "unknown option '--frobnicate=3'"},
        {{"-x", ea}, "unknown option '-x'"},
        {{ea, "--duration", "abc"}, "--duration: expected a number, got 'abc'"},
        {{ea, "--duration=-3"}, "--duration: must be > 0, got '-3'"},
        {{ea, "--duration", "inf"}, "--duration: must be a finite number, got 'inf'"},
        {{ea, "--duration"}, "nsnt-sim: --duration needs a value (S)\n"},
        {{ea, "--seed", "1.5"}, "--seed: must be a whole number in [0, 9007199254740992], got '1.5'"},
        {{ea, "--seed=9007199254740993"}, "--seed: must be a whole number in [0, 9007199254740992]"},
        {{ea, "--seed=x"}, "--seed: expected a number, got 'x'"},
        {{ea, "--core", "fast"}, "--core: must be float or fixed, not \"fast\""},
        {{ea, "--seed"}, "nsnt-sim: --seed needs a value (N)\n"},
        {{ea, "--out"}, "nsnt-sim: --out needs a value (DIR)\n"},
        {{ea, "--out="}, "nsnt-sim: --out needs a value (DIR)\n"},
        {{ea, "--ideal=1"}, "nsnt-sim: --ideal takes no value\n"},
        {{ea, "--quiet=1"}, "nsnt-sim: --quiet takes no value\n"},
        {{ea, "--realtime=0"}, "nsnt-sim: --realtime takes no value\n"},
        {{ea, "--lcm-log", "a.lcm", "--lcm-log=b.lcm"},
         "nsnt-sim: --lcm-log given twice ('a.lcm', 'b.lcm'), at most once\n"},
        {{ea, "--lcm="}, "nsnt-sim: --lcm= needs a URL (or give --lcm alone for the default)\n"},
        {{"--lcm=", ea}, "nsnt-sim: --lcm= needs a URL (or give --lcm alone for the default)\n"},
        {{ea, ea}, "nsnt-sim: SCENARIO.yaml given twice ('" + ea + "', '" + ea + "'), at most once\n"},
        {{"--quiet"}, "nsnt-sim: SCENARIO.yaml is required\n"},
    };
    for (const Case &c : cases) {
        std::vector<const char *> argv = {"nsnt-sim"};
        for (const std::string &w : c.words) {
            argv.push_back(w.c_str());
        }
        std::ostringstream out, err;
        EXPECT_EQ(nsnt::sim::cli_main(static_cast<int>(argv.size()), argv.data(), out, err, false),
                  nsnt::sim::kExitBadInput)
            << c.message;
        EXPECT_NE(err.str().find(c.message), std::string::npos) << "want '" << c.message << "' in: " << err.str();
        EXPECT_EQ(out.str(), "") << c.message;
    }
}

TEST(Cli, HelpExits0WithTheExplanations) {
    std::string out, err;
    for (const char *flag : {"-h", "--help"}) {
        EXPECT_EQ(run_cli({flag}, out, err), nsnt::sim::kExitOk) << flag;
        EXPECT_EQ(err, "") << flag;
        for (const char *line : {"usage: nsnt-sim", "SCENARIO.yaml", "without\n", "it the run is realistic",
                                 "--lcm [URL]", "udpm://239.255.76.67:7667?ttl=0", "exit status: 0 the run completed",
                                 "1 the outputs could not be\nwritten (or, with --pil, the link to the target failed "
                                 "during the run), 2 bad\narguments or a bad scenario",
                                 "3 with --fail-on: the\nrun completed with that verdict or a worse one"}) {
            EXPECT_NE(out.find(line), std::string::npos) << flag << " lacks '" << line << "':\n" << out;
        }
        // The synopsis first, then what the command does; no CLI11 "REQUIRED" marks.
        EXPECT_EQ(
            out.rfind("usage: nsnt-sim SCENARIO.yaml [--ideal] [--core float|fixed] [--seed N] [--realtime] "
                      "[--duration S]\n"
                      "                [--out DIR] [--no-trace] [--trace-every K] [--can-log FILE] [--quiet]\n"
                      "                [--set KEY=VALUE] [--lcm [URL]] [--lcm-log FILE] [--pil m4f] [--pil-image ELF]\n"
                      "                [--pil-plugin SO] [--fail-on poor|bounded]\n\nRuns the nsnt controller",
                      0),
            0u)
            << out;
        EXPECT_EQ(out.find("REQUIRED"), std::string::npos) << out;
    }
}

} // namespace
