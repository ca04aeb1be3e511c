// lcm_options.hpp - the --lcm and --lcm-log options of nsnt-sim, registered on
// the command's CLI11 app beside the others. They live apart from cli.cpp
// because they are the LCM output's: which URLs liblcm takes, and where --lcm
// streams without one. Internal to nsnt_sim.
#pragma once

#include "nsnt/sim/io/lcm_publisher.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace nsnt::sim::detail {

// Adds --lcm URL and --lcm-log FILE to app; parsing fills options.
void add_lcm_options(CLI::App &app, LcmOptions &options);

// Returns args (argv without the program name) with each bare --lcm that is not
// followed by a URL (an argument containing "://") given the default URL as
// --lcm=URL, so that the argument after it stays a scenario or an option;
// words after "--" (the end of the options) are left as they are.
std::vector<std::string> with_default_lcm_url(std::vector<std::string> args);

// Returns why args (argv without the program name) cannot be parsed for --lcm,
// or "": "--lcm=" with nothing after the '=' names no URL, and CLI11 would take
// the next argument as its value (words after "--" are arguments, not options).
std::string empty_lcm_url_problem(const std::vector<std::string> &args);

} // namespace nsnt::sim::detail
