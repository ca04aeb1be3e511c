// command_line.hpp - CLI11's parse failures as plain sentences, for the three
// commands (nsnt-sim, nsnt-config-gen, nsnt-trace-columns). Internal to nsnt_sim.
#pragma once

#include <CLI/CLI.hpp>

#include <cstddef>
#include <string>

namespace nsnt::sim::detail {

// Gives app the commands' help: "-h,--help"; --help prints the synopsis
// ("usage: NAME ARGUMENTS", wrapped at kHelpWidth columns), the description,
// the arguments and options in an 18-column list, and the footer. arguments
// empty: the synopsis lists app's arguments and options in the order they were
// added, each optional one in brackets ("[--seed N]"), help itself left out.
void set_help_style(CLI::App &app, const std::string &arguments = "");

// Makes every option of app (help aside) an error when given twice, flags
// included (CLI11 lets a second flag pass): a repeated option is a mistake in
// a script more often than a deliberate override.
void options_at_most_once(CLI::App &app);

// The width the synopsis is wrapped at.
constexpr std::size_t kHelpWidth = 100;

// Returns why parsing app failed (e, thrown by app.parse) as a sentence that
// names the option with its dashes, or the argument: "unknown option '--x'
// (try --help)", "unexpected argument 'x' (try --help)", "SCENARIO.yaml given
// twice ('a.yaml', 'b.yaml'), at most once", "--duration needs a value (S)",
// "--lcm-log given twice ('a', 'b'), at most once", "--ideal given twice, at
// most once", "--quiet takes no value";
// CLI11's own text for any other failure ("SCENARIO.yaml is required",
// "--out is required").
std::string parse_error_sentence(const CLI::App &app, const CLI::ParseError &e);

} // namespace nsnt::sim::detail
