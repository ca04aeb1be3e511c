// nsnt-sim: parse arguments, load the scenario, run, write the outputs.
#include "nsnt/sim/io/cli.hpp"

#include "command_line.hpp"
#include "lcm_options.hpp"
#include "number_format.hpp"
#include "numbers.hpp"
#include "overrides.hpp"

#include "nsnt/sim/io/lcm_publisher.hpp"
#include "nsnt/sim/io/summary.hpp"
#include "nsnt/sim/io/trace_writer.hpp"
#include "nsnt/sim/run/runner.hpp"
#include "nsnt/sim/scenario.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <ostream>
#include <string>
#include <system_error>
#include <vector>

namespace nsnt::sim {

namespace {

// What the run does, first in --help.
constexpr const char *kDescription =
    "Runs the nsnt controller (firmware core, host HAL) in closed loop with a simulated\n"
    "N-trailer vehicle and reports how well the last trailer tracks its reference.";

// Last in --help.
constexpr const char *kExitStatus =
    "exit status: 0 the run completed (see the verdict), 1 the outputs could not be\n"
    "written (or, with --pil, the link to the target failed during the run), 2 bad\n"
    "arguments or a bad scenario (the message names the culprit), 3 with --fail-on: the\n"
    "run completed with that verdict or a worse one.";

struct Args {
    std::string scenario;
    std::optional<double> duration_s;   // --duration
    std::string out_dir;                // --out
    bool no_trace = false;              // --no-trace
    long trace_every = 1;               // --trace-every: write every K-th period to trace.csv
    bool trace_every_given = false;     // --trace-every was on the command line
    bool quiet = false;                 // --quiet
    bool ideal = false;                 // --ideal
    nsnt_core_t core = NSNT_CORE_FLOAT; // --core
    bool realtime = false;              // --realtime
    std::optional<std::uint64_t> seed;  // --seed
    LcmOptions lcm;                     // --lcm, --lcm-log
    std::string can_log;                // --can-log
    std::vector<std::string> settings;  // --set KEY=VALUE, in order
    std::string pil;                    // --pil TARGET ("" in this process)
    std::string pil_image;              // --pil-image
    std::string pil_plugin;             // --pil-plugin
    std::optional<Verdict> fail_on;     // --fail-on: exit 3 at this verdict or a worse one
};

// The name messages and summary.json give a scenario read from stdin ("-").
constexpr const char *kStdinName = "<stdin>";

// Returns "" when text is a usable --out directory; else why not.
std::string out_dir_problem(const std::string &text) {
    return text.empty() ? "needs a directory" : "";
}

// Returns "" when text can name a file to write; else why not.
std::string file_name_problem(const std::string &text) {
    return text.empty() ? "needs a file name" : "";
}

// Adds every option of nsnt-sim to app; parsing fills args. Numbers follow the
// scenario file's rules (numbers.hpp): --seed those of sensors.seed, --duration
// those of duration.
void add_options(CLI::App &app, Args &args) {
    detail::set_help_style(app);
    app.add_option("SCENARIO.yaml", args.scenario,
                   "scenario file (docs/scenarios.md), e.g. scenarios/EA.yaml; - reads it from stdin")
        ->required()
        ->type_name("");
    app.add_flag("--ideal", args.ideal,
                 "exact state feedback and ideal wheels (the kinematic plant alone); without\n"
                 "it the run is realistic: wheel drives under PI loops, encoders, a\n"
                 "camera and the firmware's pose estimator (docs/realistic_mode.md)")
        ->disable_flag_override();
    app.add_option_function<std::string>(
           "--core",
           [&args](const std::string &text) {
               if (text == "float") {
                   args.core = NSNT_CORE_FLOAT;
               } else if (text == "fixed") {
                   args.core = NSNT_CORE_FIXED;
               } else {
                   throw CLI::ValidationError("--core", "must be float or fixed, not \"" + text + "\"");
               }
           },
           "the firmware's numeric core: float (default) or fixed, its fixed-point twin\n"
           "(docs/fixed-point.md); the control task and, realistic, the wheel loops")
        ->type_name("float|fixed");
    app.add_option_function<std::string>(
           "--seed",
           [&args](const std::string &text) {
               std::string problem;
               const std::optional<long> seed = detail::parse_whole(text, 0, detail::kSeedMax, problem);
               if (!seed) {
                   throw CLI::ValidationError("--seed", problem);
               }
               args.seed = static_cast<std::uint64_t>(*seed);
           },
           "seed of the sensor noise (replaces sensors.seed; 0..2^53)")
        ->type_name("N");
    app.add_flag("--realtime", args.realtime, "pace the run to the wall clock (default: as fast as possible)")
        ->disable_flag_override();
    app.add_option_function<std::string>(
           "--duration",
           [&args](const std::string &text) {
               std::string problem;
               args.duration_s = detail::parse_positive(text, problem);
               if (!args.duration_s) {
                   throw CLI::ValidationError("--duration", problem);
               }
           },
           "simulate S seconds instead of the scenario's duration")
        ->type_name("S");
    app.add_option("--out", args.out_dir, "write DIR/trace.csv and DIR/summary.json (DIR is created)")
        ->type_name("DIR")
        ->check(CLI::Validator(out_dir_problem, ""));
    app.add_flag("--no-trace", args.no_trace, "with --out: write DIR/summary.json only, no trace.csv")
        ->disable_flag_override();
    app.add_option_function<std::string>(
           "--trace-every",
           [&args](const std::string &text) {
               std::string problem;
               const std::optional<long> every = detail::parse_whole(text, 1, detail::kTraceEveryMax, problem);
               if (!every) {
                   throw CLI::ValidationError("--trace-every", problem);
               }
               args.trace_every = *every;
               args.trace_every_given = true;
           },
           "with --out: trace.csv gets the periods 0, K, 2K, ... only (K in\n"
           "1..2^31-1; summary.json is unchanged)")
        ->type_name("K");
    app.add_option("--can-log", args.can_log,
                   "write every frame of the simulated CAN bus to FILE in candump's log format "
                   "(realistic mode with can.enabled)")
        ->type_name("FILE")
        ->check(CLI::Validator(file_name_problem, ""));
    app.add_flag("--quiet", args.quiet, "no progress line, no summary on stdout")->disable_flag_override();
    CLI::Option *set = app.add_option("--set", args.settings,
                                      "replace the scenario's KEY with VALUE (YAML), checked as in the file;\n"
                                      "KEY a path such as vehicle.trailers[2].Lh (lists from 0); repeatable")
                           ->type_name("KEY=VALUE")
                           ->allow_extra_args(false);
    detail::add_lcm_options(app, args.lcm);
    app.add_option_function<std::string>(
           "--pil",
           [&args](const std::string &text) {
               if (text != "m4f") {
                   throw CLI::ValidationError("--pil",
                                              "must be m4f (the Cortex-M4F of mps2-an386), not \"" + text + "\"");
               }
               args.pil = text;
           },
           "processor in the loop: the control task runs on the emulated Cortex-M4F\n"
           "(qemu-system-arm, mps2-an386) in lockstep with the plant; ideal mode only\n"
           "(docs/pil.md)")
        ->type_name("m4f");
    app.add_option("--pil-image", args.pil_image, "with --pil: the image (default: the build's nsnt_pil_m4f.elf)")
        ->type_name("ELF");
    app.add_option("--pil-plugin", args.pil_plugin,
                   "with --pil: QEMU's instruction-count plugin (default: the build's\n"
                   "libnsnt_insn_count.so); none counts no instructions")
        ->type_name("SO");
    app.add_option_function<std::string>(
           "--fail-on",
           [&args](const std::string &text) {
               if (text == "poor") {
                   args.fail_on = Verdict::poor;
               } else if (text == "bounded") {
                   args.fail_on = Verdict::bounded;
               } else {
                   throw CLI::ValidationError("--fail-on", "must be poor or bounded, not \"" + text + "\"");
               }
           },
           "exit with status 3 when the verdict is that or worse: poor on poor only,\n"
           "bounded on bounded or poor (the outputs are written all the same); for CI")
        ->type_name("poor|bounded");
    detail::options_at_most_once(app);
    set->multi_option_policy(CLI::MultiOptionPolicy::TakeAll); // each --set is one more edit
    app.footer(kExitStatus);
}

// Returns true after writing text to path; else sets error.
bool write_text_file(const std::string &path, const std::string &text, std::string &error) {
    std::ofstream file(path, std::ios::out | std::ios::trunc | std::ios::binary);
    file << text;
    file.close();
    if (!file) {
        error = "cannot write " + path + ": " + std::strerror(errno);
        return false;
    }
    return true;
}

// Returns "" when the trace options of args go together; else why not, naming them.
std::string trace_options_problem(const Args &args) {
    if (args.no_trace && args.trace_every_given) {
        return "--no-trace and --trace-every exclude each other (no trace, or every K-th period of one)";
    }
    if (args.out_dir.empty() && (args.no_trace || args.trace_every_given)) {
        return std::string(args.no_trace ? "--no-trace" : "--trace-every") +
               " needs --out DIR (without it no file is written)";
    }
    return "";
}

// Returns true when no file is left at trace_path (a trace of an earlier run
// would not match the new summary); else sets error.
bool remove_stale_trace(const std::string &trace_path, std::string &error) {
    std::error_code ec;
    std::filesystem::remove(trace_path, ec);
    if (ec) {
        error = "--no-trace: cannot remove the earlier " + trace_path + ": " + ec.message();
        return false;
    }
    return true;
}

// Returns the path rel from the folder of the running executable (the build
// tree's layout: build/host_sim/nsnt-sim), "" when it cannot be told.
std::string beside_executable(const std::string &rel) {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::string() : (exe.parent_path() / rel).lexically_normal().string();
}

// Fills pil from the --pil options of args; returns "" or why they do not go
// together or what is missing, naming the option.
std::string pil_options_problem(const Args &args, PilOptions &pil) {
    if (args.pil.empty()) {
        if (!args.pil_image.empty() || !args.pil_plugin.empty()) {
            return std::string(args.pil_image.empty() ? "--pil-plugin" : "--pil-image") + " needs --pil m4f";
        }
        return "";
    }
    if (!args.ideal) {
        return "--pil m4f runs ideal mode only: add --ideal (the realistic mode's wheel loops, sensors and "
               "CAN link are not split from the task yet; docs/pil.md)";
    }
    const std::string how = " (ctest --test-dir build -R timing.build_images builds it; docs/pil.md)";
    pil.image = args.pil_image.empty() ? beside_executable("../timing/cortex-m4f/nsnt_pil_m4f.elf") : args.pil_image;
    if (!std::filesystem::is_regular_file(pil.image)) {
        return "--pil m4f: no image " + pil.image + (args.pil_image.empty() ? how : std::string());
    }
    if (args.pil_plugin != "none") {
        pil.plugin =
            args.pil_plugin.empty() ? beside_executable("../bench/qemu_insn/libnsnt_insn_count.so") : args.pil_plugin;
        if (!std::filesystem::is_regular_file(pil.plugin)) {
            return "--pil m4f: no instruction-count plugin " + pil.plugin +
                   " (cmake --build build --target nsnt_insn_count; or --pil-plugin none)";
        }
    }
    return "";
}

// How reading the command line went.
enum class Parsed {
    kRun,
    kHelp,
    kBad
};

// Returns kRun when argv parsed into args, kHelp when help was asked for (help:
// the text), kBad when it is malformed (why: on err).
Parsed parse_args(int argc, const char *const *argv, Args &args, std::string &help, std::ostream &err) {
    CLI::App app(kDescription, "nsnt-sim");
    add_options(app, args);
    std::vector<std::string> words(argv + std::min(argc, 1), argv + argc);
    const std::string lcm_problem = detail::empty_lcm_url_problem(words);
    if (!lcm_problem.empty()) {
        err << "nsnt-sim: " << lcm_problem << "\n";
        return Parsed::kBad;
    }
    words = detail::with_default_lcm_url(std::move(words));
    std::reverse(words.begin(), words.end()); // CLI11 takes them last first
    try {
        app.parse(words);
    } catch (const CLI::CallForHelp &) {
        help = app.help();
        return Parsed::kHelp;
    } catch (const CLI::ParseError &e) {
        err << "nsnt-sim: " << detail::parse_error_sentence(app, e) << "\n";
        return Parsed::kBad;
    }
    return Parsed::kRun;
}

} // namespace

int cli_main(int argc, const char *const *argv, std::ostream &out, std::ostream &err, bool err_is_tty) {
    Args args;
    std::string help;
    switch (parse_args(argc, argv, args, help, err)) {
    case Parsed::kBad:
        return kExitBadInput;
    case Parsed::kHelp:
        out << help;
        return kExitOk;
    case Parsed::kRun:
        break;
    }

    const std::string trace_problem = trace_options_problem(args);
    if (!trace_problem.empty()) {
        err << "nsnt-sim: " << trace_problem << "\n";
        return kExitBadInput;
    }

    PilOptions pil;
    const std::string pil_problem = pil_options_problem(args, pil);
    if (!pil_problem.empty()) {
        err << "nsnt-sim: " << pil_problem << "\n";
        return kExitBadInput;
    }

    const bool from_stdin = args.scenario == "-";
    const std::string file = from_stdin ? kStdinName : args.scenario;
    ParseOptions parse_options;
    parse_options.duration_override_s = args.duration_s;
    parse_options.seed_override = args.seed;
    const detail::ResolvedScenario resolved = detail::resolve_scenario(
        args.settings, file,
        [&](std::string &text, ScenarioError &error) {
            return from_stdin ? detail::read_stream_text(std::cin, file, text, error)
                              : detail::read_scenario_text(file, text, error);
        },
        parse_options);
    if (!resolved.scenario) {
        err << "nsnt-sim: " << resolved.error << "\n";
        return kExitBadInput;
    }
    const Scenario &scenario = *resolved.scenario;
    const Provenance &provenance = resolved.provenance;
    if (!args.quiet) {
        for (const std::string &w : scenario.warnings) {
            err << "nsnt-sim: warning: " << scenario.file << ": " << w << "\n";
        }
    }

    TraceWriter trace;
    std::string trace_path, summary_path;
    if (!args.out_dir.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(args.out_dir, ec);
        if (ec || !std::filesystem::is_directory(args.out_dir)) {
            err << "nsnt-sim: cannot create directory " << args.out_dir << ": "
                << (ec ? ec.message() : std::string("not a directory")) << "\n";
            return kExitIoError;
        }
        trace_path = args.out_dir + "/trace.csv";
        summary_path = args.out_dir + "/summary.json";
        std::string error;
        if (!write_text_file(args.out_dir + "/" + detail::kResolvedName, resolved.yaml, error)) {
            err << "nsnt-sim: " << error << "\n";
            return kExitIoError;
        }
        if (args.no_trace && !remove_stale_trace(trace_path, error)) {
            err << "nsnt-sim: " << error << "\n";
            return kExitIoError;
        }
        if (!args.no_trace && !trace.open(trace_path, scenario.vehicle.size(), error, !args.ideal, args.trace_every)) {
            err << "nsnt-sim: " << error << "\n";
            return kExitIoError;
        }
    }

    std::ofstream can_log;
    if (!args.can_log.empty()) {
        if (args.ideal || !scenario.realistic.can.enabled) {
            err << "nsnt-sim: --can-log needs the CAN link: realistic mode (no --ideal) and can.enabled: true in "
                << scenario.file << "\n";
            return kExitBadInput;
        }
        can_log.open(args.can_log, std::ios::out | std::ios::trunc);
        if (!can_log) {
            err << "nsnt-sim: --can-log: cannot create " << args.can_log << ": " << std::strerror(errno) << "\n";
            return kExitIoError;
        }
    }

    RunOptions options;
    options.can_log = args.can_log.empty() ? nullptr : &can_log;
    options.observer = args.out_dir.empty() || args.no_trace ? nullptr : &trace;
    options.mode = args.ideal ? Mode::ideal : Mode::realistic;
    options.core = args.core;
    options.pil = args.pil.empty() ? nullptr : &pil;
    SteadyWallClock wall_clock;
    Pacer pacer(wall_clock);
    options.pacer = args.realtime ? &pacer : nullptr;
    LcmPublisher lcm(scenario.vehicle);
    if (args.lcm.any()) {
        std::string error;
        const LcmOpenResult opened = lcm.open(args.lcm, error);
        if (opened != LcmOpenResult::kOk) {
            err << "nsnt-sim: " << error << "\n";
            return opened == LcmOpenResult::kBadArgument ? kExitBadInput : kExitIoError;
        }
        lcm.forward_to(options.observer); // the trace (if any) still gets every period
        options.observer = &lcm;
    }
    const bool show_progress = err_is_tty && !args.quiet;
    if (show_progress) {
        options.progress = [&err](const Progress &p) {
            err << "\r  t = " << detail::fixed_text(p.t_s, 1) << "/" << detail::fixed_text(p.duration_s, 1)
                << " s  |e| = " << detail::fixed_text(p.e_pos_m * 1e3, 1) << " mm  x"
                << detail::fixed_text(p.real_time_factor, 1) << " real time   " << std::flush;
        };
    }
    const RunResult result = run(scenario, options);
    if (show_progress) {
        err << "\r" << std::string(60, ' ') << "\r" << std::flush;
    }
    if (!result.completed && result.periods == 0) {
        // The parser accepted it but the task refused it: a bad input the checks missed.
        err << "nsnt-sim: " << scenario.file << ": " << result.stop_reason << "\n";
        return kExitBadInput;
    }

    if (!args.out_dir.empty()) {
        std::string error;
        if (!trace.close(error) || !write_summary_json(summary_path, scenario, result, error, &provenance)) {
            err << "nsnt-sim: " << error << "\n";
            return kExitIoError;
        }
    }
    if (!args.can_log.empty()) {
        can_log.close();
        if (!can_log) {
            err << "nsnt-sim: --can-log: writing " << args.can_log << " failed\n";
            return kExitIoError;
        }
    }
    if (args.lcm.any()) {
        std::string error;
        if (!lcm.close(error)) {
            err << "nsnt-sim: " << error << "\n";
            return kExitIoError;
        }
    }
    if (!args.quiet) {
        out << summary_text(scenario, result, args.out_dir, !args.no_trace);
    }
    if (!result.pil.error.empty()) {
        err << "nsnt-sim: " << result.pil.error << "\n";
        return kExitIoError;
    }
    // Verdicts are ordered converged < bounded < poor.
    if (args.fail_on && result.metrics.verdict >= *args.fail_on) {
        err << "nsnt-sim: --fail-on " << verdict_name(*args.fail_on) << ": the verdict is "
            << verdict_name(result.metrics.verdict) << " (" << result.metrics.verdict_reason << ")\n";
        return kExitVerdict;
    }
    return kExitOk;
}

} // namespace nsnt::sim
