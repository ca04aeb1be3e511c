// CLI11's parse failures as plain sentences; see command_line.hpp.
#include "command_line.hpp"

#include "echo.hpp"

#include <cstddef>
#include <cstdlib>
#include <memory>
#include <utility>
#include <vector>

namespace nsnt::sim::detail {

namespace {

// Returns true when text ends with suffix.
bool ends_with(const std::string &text, const std::string &suffix) {
    return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Returns "once", "twice" or "N times".
std::string times(std::size_t n) {
    return n == 1 ? "once" : n == 2 ? "twice" : std::to_string(n) + " times";
}

// Returns values quoted and comma separated ("'a', 'b'"), or "".
std::string quoted_list(const std::vector<std::string> &values) {
    std::string list;
    for (const std::string &value : values) {
        list += (list.empty() ? "" : ", ") + echo_quoted(value);
    }
    return list;
}

// Returns the positional argument of app that already has a value, or nullptr.
const CLI::Option *filled_positional(const CLI::App &app) {
    for (const CLI::Option *option : app.get_options()) {
        if (!option->nonpositional() && option->count() > 0) {
            return option;
        }
    }
    return nullptr;
}

// Returns how many times a name was given, its values and the limit, as
// "NAME given twice ('a', 'b'), at most once".
std::string given_too_often(const std::string &name, const std::vector<std::string> &values, std::size_t allowed) {
    return name + " given " + times(values.size()) + " (" + quoted_list(values) + "), at most " + times(allowed);
}

// Returns the option name of a flag as CLI11 reports it (without dashes), with them.
std::string flag_with_dashes(const CLI::App &app, const std::string &name) {
    for (const std::string &dashed : {"--" + name, "-" + name}) {
        if (app.get_option_no_throw(dashed) != nullptr) {
            return dashed;
        }
    }
    return name;
}

// CLI11's help layout with the synopsis first and no "REQUIRED" marks (the
// synopsis shows what is optional).
class HelpFormatter final : public CLI::Formatter {
public:
    explicit HelpFormatter(std::string arguments) : arguments_(std::move(arguments)) {}

    // Returns the synopsis, the description, the arguments, the options and the footer.
    std::string make_help(const CLI::App *app, std::string name, CLI::AppFormatMode mode) const override {
        return make_usage(app, name) + "\n" + make_description(app) + make_positionals(app) + make_groups(app, mode) +
               "\n" + make_footer(app);
    }

    // Returns "usage: NAME ARGUMENTS\n", wrapped at kHelpWidth under the first argument.
    std::string make_usage(const CLI::App *app, std::string name) const override {
        std::string text = "usage: " + name;
        const std::string indent(text.size(), ' ');
        std::size_t line_length = text.size();
        bool line_has_units = false;
        for (const std::string &unit : synopsis_units(app)) {
            if (line_has_units && line_length + 1 + unit.size() > kHelpWidth) {
                text += "\n" + indent;
                line_length = indent.size();
            }
            text += " " + unit;
            line_length += 1 + unit.size();
            line_has_units = true;
        }
        return text + "\n";
    }

    // Returns CLI11's text after an option's name ("FILE.c"), without " REQUIRED".
    std::string make_option_opts(const CLI::Option *option) const override {
        std::string opts = CLI::Formatter::make_option_opts(option);
        const std::string kRequired = " REQUIRED";
        if (ends_with(opts, kRequired)) {
            opts.erase(opts.size() - kRequired.size());
        }
        return opts;
    }

private:
    // Returns the synopsis' words: arguments_ whole, else one per argument or
    // option of app ("SCENARIO.yaml", "[--seed N]", "--out FILE.c").
    std::vector<std::string> synopsis_units(const CLI::App *app) const {
        if (!arguments_.empty()) {
            return {arguments_};
        }
        std::vector<std::string> units;
        for (const CLI::Option *option : app->get_options()) {
            if (option == app->get_help_ptr() || option->get_group().empty()) {
                continue;
            }
            const bool positional = !option->nonpositional();
            std::string unit = option->get_name(positional);
            if (!positional && option->get_type_size() != 0 && !option->get_type_name().empty()) {
                unit += " " + option->get_type_name();
            }
            units.push_back(option->get_required() ? unit : "[" + unit + "]");
        }
        return units;
    }

    std::string arguments_;
};

} // namespace

void set_help_style(CLI::App &app, const std::string &arguments) {
    app.formatter(std::make_shared<HelpFormatter>(arguments));
    app.get_formatter()->column_width(18);
    app.set_help_flag("-h,--help", "this text");
}

void options_at_most_once(CLI::App &app) {
    for (CLI::Option *option : app.get_options()) {
        if (option != app.get_help_ptr()) {
            option->multi_option_policy(CLI::MultiOptionPolicy::Throw);
        }
    }
}

std::string parse_error_sentence(const CLI::App &app, const CLI::ParseError &e) {
    const std::vector<std::string> extra = app.remaining();
    if (!extra.empty() && extra.front().size() > 1 && extra.front()[0] == '-') {
        return "unknown option " + echo_quoted(extra.front()) + " (try --help)";
    }
    if (!extra.empty()) {
        // A word CLI11 could not place after the positional argument took its own.
        const CLI::Option *positional = filled_positional(app);
        if (positional == nullptr) {
            return "unexpected argument " + echo_quoted(extra.front()) + " (try --help)";
        }
        std::vector<std::string> values = positional->results();
        for (const std::string &word : extra) {
            if (word.rfind("-", 0) != 0) {
                values.push_back(word);
            }
        }
        return given_too_often(positional->get_name(true), values, positional->results().size());
    }
    const std::string what = e.what();
    if (dynamic_cast<const CLI::ArgumentMismatch *>(&e) == nullptr) {
        return what;
    }
    // CLI11 2.x words these as "NAME: 1 required TYPE missing",
    // "NAME: At Most 1 required but received 2" and "NAME was given a
    // disallowed flag override", NAME being the option's.
    const std::string kOverride = " was given a disallowed flag override";
    if (ends_with(what, kOverride)) {
        return flag_with_dashes(app, what.substr(0, what.size() - kOverride.size())) + " takes no value";
    }
    const std::size_t colon = what.find(": ");
    if (colon == std::string::npos) {
        return what;
    }
    const std::string name = what.substr(0, colon);
    const std::string rest = what.substr(colon + 2);
    const std::string kRequired = " required ", kMissing = " missing";
    const std::size_t missing = rest.find(kRequired);
    if (missing != std::string::npos && ends_with(rest, kMissing) &&
        rest.size() >= missing + kRequired.size() + kMissing.size()) {
        const std::size_t type_at = missing + kRequired.size();
        const std::string type = rest.substr(type_at, rest.size() - type_at - kMissing.size());
        return name + " needs a value" + (type.empty() ? "" : " (" + type + ")");
    }
    const std::string kAtMost = "At Most ";
    if (rest.rfind(kAtMost, 0) == 0) {
        const std::size_t allowed = std::strtoul(rest.c_str() + kAtMost.size(), nullptr, 10);
        const CLI::Option *option = app.get_option_no_throw(name);
        const std::size_t count = option != nullptr ? option->results().size() : 0;
        if (count > allowed && option->get_expected_max() == 0) {
            return name + " given " + times(count) + ", at most " + times(allowed == 0 ? 1 : allowed);
        }
        if (count > allowed) {
            return given_too_often(name, option->results(), allowed);
        }
        return name + " given too often, at most " + times(allowed);
    }
    return what;
}

} // namespace nsnt::sim::detail
