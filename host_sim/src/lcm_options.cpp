// The --lcm and --lcm-log options of nsnt-sim; see lcm_options.hpp.
// Built with and without LCM, so that the command line is the same in both.
#include "lcm_options.hpp"

#include "echo.hpp"

#include <array>
#include <string_view>

namespace nsnt::sim::detail {

namespace {

// The providers liblcm 1.5 knows; any other is rejected before LCM sees it,
// so that a typo is a bad argument (exit 2), not an I/O failure.
constexpr std::array<std::string_view, 5> kProviders = {"udpm", "mpudpm", "memq", "file", "tcpq"};

// What --lcm streams to when no URL follows it: LCM's default multicast group
// with ttl=0, so that nothing leaves this host.
constexpr const char *kDefaultUrl = "udpm://239.255.76.67:7667?ttl=0";

// Returns "" when url looks like PROVIDER://... with a known provider; else why not.
std::string url_problem(const std::string &url) {
    const std::size_t sep = url.find("://");
    const std::string_view provider =
        sep == std::string::npos ? std::string_view() : std::string_view(url).substr(0, sep);
    for (const std::string_view known : kProviders) {
        if (provider == known) {
            return "";
        }
    }
    return echo_quoted(url) +
           " is not an LCM URL (expected PROVIDER://..., PROVIDER one of udpm, mpudpm, memq, file, tcpq; "
           "e.g. " +
           kDefaultUrl + ")";
}

} // namespace

void add_lcm_options(CLI::App &app, LcmOptions &options) {
    app.add_option("--lcm", options.url,
                   std::string("stream every period live over LCM (docs/lcm.md); without a URL\n") + kDefaultUrl +
                       " (ttl=0: never leaves this host)")
        ->type_name("[URL]")
        ->check(CLI::Validator(url_problem, ""));
    app.add_option("--lcm-log", options.log_path,
                   "write the same messages to an LCM event log (lcm-logplayer, lcm.EventLog)")
        ->type_name("FILE");
}

std::vector<std::string> with_default_lcm_url(std::vector<std::string> args) {
    // After "--" every word is an argument: a scenario may be named --lcm.
    for (std::size_t i = 0; i < args.size() && args[i] != "--"; ++i) {
        const bool url_follows = i + 1 < args.size() && args[i + 1].find("://") != std::string::npos;
        if (args[i] == "--lcm" && !url_follows) {
            args[i] = std::string("--lcm=") + kDefaultUrl;
        }
    }
    return args;
}

std::string empty_lcm_url_problem(const std::vector<std::string> &args) {
    for (const std::string &arg : args) {
        if (arg == "--") {
            break;
        }
        if (arg == "--lcm=") {
            return "--lcm= needs a URL (or give --lcm alone for the default)";
        }
    }
    return "";
}

} // namespace nsnt::sim::detail
