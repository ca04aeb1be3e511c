// config_gen.cpp - writes a scenario's firmware configuration as C99
// (config_gen.hpp). The values come from the same conversions the simulator
// uses (controller_cfg, estimator_cfg), so an image built from the file runs
// the controller and estimator nsnt-sim ran.
#include "nsnt/sim/io/config_gen.hpp"

#include "command_line.hpp"
#include "number_format.hpp"

#include <CLI/CLI.hpp>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <ostream>
#include <sstream>
#include <vector>

namespace nsnt::sim {
namespace {

// What the command does, first in --help.
constexpr const char *kDescription = "Writes the firmware configuration of a scenario as C99: PREFIX_controller\n"
                                     "and PREFIX_estimator, declared in FILE.h with the macros PREFIX_N_TRAILERS\n"
                                     "and PREFIX_STOP_RAMP_S. The scenario is checked as nsnt-sim checks it.";

// Last in --help.
constexpr const char *kExitStatus =
    "exit status: 0 written, 1 a file could not be written, 2 bad arguments or scenario.";

// Returns true when a and b have the same bits (a literal must read back exactly).
bool same_bits(float a, float b) {
    std::uint32_t ua = 0, ub = 0;
    std::memcpy(&ua, &a, sizeof ua);
    std::memcpy(&ub, &b, sizeof ub);
    return ua == ub;
}

// Stands in the text for a value with no exact literal; the files are then
// not written (CConfigFiles::no_literal names the field).
const char *const kNoLiteral = "NAN";

// Returns the literal of x, or kNoLiteral after noting field in *no_literal
// (the first such field only).
std::string literal_or_note(float x, const std::string &field, std::string *no_literal) {
    const std::optional<std::string> lit = c_float_literal(x);
    if (!lit) {
        if (no_literal->empty())
            *no_literal = field;
        return kNoLiteral;
    }
    return *lit;
}

// Accumulates the designated initialisers of the source.
class Writer {
public:
    // Writes "    .field = literal,\n" at the given indent.
    void f(int indent, const char *field, float x) { line(indent, field, literal_or_note(x, field, &no_literal_)); }
    void line(int indent, const char *field, const std::string &value) {
        os_ << std::string(static_cast<std::size_t>(indent) * 4u, ' ') << '.' << field << " = " << value << ",\n";
    }
    void open(int indent, const char *field) {
        os_ << std::string(static_cast<std::size_t>(indent) * 4u, ' ') << '.' << field << " = {\n";
    }
    void close(int indent) { os_ << std::string(static_cast<std::size_t>(indent) * 4u, ' ') << "},\n"; }
    std::ostringstream &os() { return os_; }
    // The first field written without an exact literal, empty when none.
    std::string &no_literal() { return no_literal_; }

private:
    std::ostringstream os_;
    std::string no_literal_;
};

void write_floats(Writer &w, int indent, const char *field, const float *x, std::size_t n) {
    std::string list = "{";
    for (std::size_t i = 0; i < n; ++i)
        list += (i ? ", " : "") + literal_or_note(x[i], field, &w.no_literal());
    w.line(indent, field, list + "}");
}

void write_chain(Writer &w, int indent, const char *field, const nsnt_chain_t &c) {
    w.open(indent, field);
    w.line(indent + 1, "n_trailers", std::to_string(c.n_trailers) + "u");
    write_floats(w, indent + 1, "L_m", c.L_m, c.n_trailers);
    write_floats(w, indent + 1, "Lh_m", c.Lh_m, c.n_trailers);
    w.close(indent);
}

void write_tractor(Writer &w, int indent, const nsnt_tractor_t &t) {
    w.open(indent, "tractor");
    w.f(indent + 1, "wheel_radius_m", t.wheel_radius_m);
    w.f(indent + 1, "track_width_m", t.track_width_m);
    w.f(indent + 1, "max_wheel_speed_radps", t.max_wheel_speed_radps);
    w.close(indent);
}

void write_controller(Writer &w, const nsnt_controller_cfg_t &c) {
    write_chain(w, 1, "model", c.model);
    write_tractor(w, 1, c.tractor);
    w.open(1, "outer");
    w.line(2, "law", c.outer.law == NSNT_LAW_KANAYAMA ? "NSNT_LAW_KANAYAMA" : "NSNT_LAW_SAMSON");
    w.open(2, "samson");
    w.f(3, "k0_pm2", c.outer.samson.k0_pm2);
    w.f(3, "xi", c.outer.samson.xi);
    w.close(2);
    w.open(2, "kanayama");
    w.f(3, "kx_ps", c.outer.kanayama.kx_ps);
    w.f(3, "ky_pm2", c.outer.kanayama.ky_pm2);
    w.f(3, "ktheta_pm", c.outer.kanayama.ktheta_pm);
    w.close(2);
    w.close(1);
    const nsnt_ref_cfg_t &r = c.reference;
    w.open(1, "reference");
    w.line(2, "kind", r.kind == NSNT_REF_LINE ? "NSNT_REF_LINE" : "NSNT_REF_LISSAJOUS");
    w.line(2, "direction", r.direction == NSNT_DIR_BACKWARD ? "NSNT_DIR_BACKWARD" : "NSNT_DIR_FORWARD");
    w.open(2, "lissajous");
    w.f(3, "ax_m", r.lissajous.ax_m);
    w.f(3, "ay_m", r.lissajous.ay_m);
    w.f(3, "wx_radps", r.lissajous.wx_radps);
    w.f(3, "wy_radps", r.lissajous.wy_radps);
    w.f(3, "px_rad", r.lissajous.px_rad);
    w.f(3, "py_rad", r.lissajous.py_rad);
    w.f(3, "cx_m", r.lissajous.cx_m);
    w.f(3, "cy_m", r.lissajous.cy_m);
    w.close(2);
    w.open(2, "line");
    w.f(3, "x0_m", r.line.x0_m);
    w.f(3, "y0_m", r.line.y0_m);
    w.f(3, "heading_rad", r.line.heading_rad);
    w.f(3, "speed_mps", r.line.speed_mps);
    w.close(2);
    w.close(1);
    w.f(1, "rate_hz", c.rate_hz);
    write_floats(w, 1, "joint_limit_rad", c.joint_limit_rad, c.model.n_trailers);
}

void write_estimator(Writer &w, const nsnt_estimator_cfg_t &e) {
    write_chain(w, 1, "chain", e.chain);
    write_tractor(w, 1, e.tractor);
    w.f(1, "gain_position", e.gain_position);
    w.f(1, "gain_heading", e.gain_heading);
    w.f(1, "gate_position_m", e.gate_position_m);
    w.f(1, "gate_heading_rad", e.gate_heading_rad);
    w.f(1, "gate_growth_mps", e.gate_growth_mps);
    w.f(1, "silence_timeout_s", e.silence_timeout_s);
    w.line(1, "reacquire_fixes", std::to_string(e.reacquire_fixes) + "u");
    w.line(1, "compensate_latency", e.compensate_latency ? "1" : "0");
}

std::string upper(std::string s) {
    for (char &c : s)
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

// Returns text fit for a C block comment: a space splits every "*/" and
// "/*" (the one would end the comment, the other trips -Wcomment), and every
// byte outside printable ASCII becomes '?'.
std::string comment_safe(const std::string &text) {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        out += (c >= 0x20u && c < 0x7Fu) ? static_cast<char>(c) : '?';
        const char next = i + 1 < text.size() ? text[i + 1] : '\0';
        if ((c == '*' && next == '/') || (c == '/' && next == '*'))
            out += ' ';
    }
    return out;
}

// Returns the part of path after its last '/'.
std::string base_name(const std::string &path) {
    const std::size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

// Returns true when path now holds text; else says why on err.
bool write_file(const std::string &path, const std::string &text, std::ostream &err) {
    errno = 0;
    std::ofstream f(path, std::ios::binary);
    if (f) {
        f << text;
        f.close();
    }
    if (!f) {
        err << "nsnt-config-gen: cannot write " << path << ": "
            << (errno != 0 ? std::strerror(errno) : "the write failed") << "\n";
        return false;
    }
    return true;
}

} // namespace

std::optional<std::string> c_float_literal(float x) {
    if (!std::isfinite(x))
        return std::nullopt;
    std::string s = detail::g9_text(static_cast<double>(x));
    if (s.find_first_of(".e") == std::string::npos)
        s += ".0";
    // %.9g is enough digits for any float; checked, not assumed.
    if (!same_bits(std::strtof(s.c_str(), nullptr), x))
        return std::nullopt;
    return s + "f";
}

bool is_c_identifier(const std::string &name) {
    if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0])))
        return false;
    for (char c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_')
            return false;
    }
    return true;
}

CConfigFiles c_config_files(const Scenario &scenario, const std::string &name, const std::string &header_file) {
    const std::string guard = upper(name) + "_SCENARIO_H";
    const std::string ramp_macro = upper(name) + "_STOP_RAMP_S";
    const std::string n_macro = upper(name) + "_N_TRAILERS";
    const std::string from = comment_safe("scenario " + scenario.name + " (" + base_name(scenario.file) + ")");
    const std::string header_named = comment_safe(header_file);
    const float ramp_s = static_cast<float>(scenario.realistic.estimator.stop_ramp_s);
    const nsnt_controller_cfg_t controller = controller_cfg(scenario);
    Writer w;

    std::ostringstream h;
    h << "/* " << header_named << " - the firmware configuration of " << from << ",\n"
      << " * written by nsnt-config-gen at build time; edit the scenario, not this file. */\n"
      << "#ifndef " << guard << "\n#define " << guard << "\n\n"
      << "#include \"nsnt/controller.h\"\n#include \"nsnt/pose_estimator.h\"\n\n"
      << "#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n"
      << "/* The number of trailers N, as a constant expression\n"
      << " * for a board's configuration and its compile-time checks. */\n"
      << "#define " << n_macro << " " << controller.model.n_trailers << "u\n\n"
      << "/* The controlled stop's ramp [s] (controller.estimator.stop_ramp), as a\n"
      << " * constant expression for other initialisers. */\n"
      << "#define " << ramp_macro << " " << literal_or_note(ramp_s, "stop_ramp", &w.no_literal()) << "\n\n"
      << "/* The control law, reference, controller model and tractor. */\n"
      << "extern const nsnt_controller_cfg_t " << name << "_controller;\n"
      << "/* The pose estimator (controller.estimator; its geometry, else the true vehicle). */\n"
      << "extern const nsnt_estimator_cfg_t " << name << "_estimator;\n\n"
      << "#ifdef __cplusplus\n}\n#endif\n\n#endif /* " << guard << " */\n";

    w.os() << "/* The firmware configuration of " << from << ", declared in " << header_named
           << ",\n * written by nsnt-config-gen at build time; edit the scenario, not this file. */\n"
           << "#include \"" << header_file << "\"\n\n";
    w.os() << "const nsnt_controller_cfg_t " << name << "_controller = {\n";
    write_controller(w, controller);
    w.os() << "};\n\nconst nsnt_estimator_cfg_t " << name << "_estimator = {\n";
    write_estimator(w, estimator_cfg(scenario));
    w.os() << "};\n";
    CConfigFiles files;
    files.header = h.str();
    files.source = w.os().str();
    files.no_literal = w.no_literal();
    return files;
}

int config_gen_main(int argc, char **argv, std::ostream &out, std::ostream &err) {
    std::string scenario_path, out_c, out_h, name = "nsnt_scenario";
    CLI::App app(kDescription, "nsnt-config-gen");
    detail::set_help_style(app);
    app.add_option("SCENARIO.yaml", scenario_path, "scenario file (docs/scenarios.md)")->required()->type_name("");
    app.add_option("--out", out_c, "the C source to write")->required()->type_name("FILE.c");
    app.add_option("--header", out_h, "the header to write (default: FILE.c with .h)")->type_name("FILE.h");
    app.add_option("--name", name, "prefix of every symbol (default: nsnt_scenario)")->type_name("PREFIX");
    app.footer(kExitStatus);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp &) {
        out << app.help();
        return 0;
    } catch (const CLI::ParseError &e) {
        err << "nsnt-config-gen: " << detail::parse_error_sentence(app, e) << "\n";
        return 2;
    }
    if (!is_c_identifier(name)) {
        err << "nsnt-config-gen: --name " << name << ": not a C identifier\n";
        return 2;
    }
    if (out_h.empty()) {
        out_h = (out_c.size() > 2 && out_c.compare(out_c.size() - 2, 2, ".c") == 0 ? out_c.substr(0, out_c.size() - 2)
                                                                                   : out_c) +
                ".h";
    }
    const ParseResult parsed = load_scenario(scenario_path);
    if (!parsed.ok()) {
        err << "nsnt-config-gen: " << parsed.error.str() << "\n";
        return 2;
    }
    // The file configures a vehicle's firmware: "no limit" (max_wheel_speed 0)
    // is for the ideal SIL only, where nothing bounds the commanded wheel speed.
    const nsnt_controller_cfg_t controller = controller_cfg(*parsed.scenario);
    if (nsnt_tractor_check_limited(&controller.tractor).status == NSNT_ERR_NO_WHEEL_LIMIT) {
        err << "nsnt-config-gen: " << scenario_path
            << ": vehicle.tractor.max_wheel_speed: a vehicle's firmware needs a wheel speed limit > 0 "
               "(0, no limit, is for the ideal SIL only)\n";
        return 2;
    }
    const CConfigFiles files = c_config_files(*parsed.scenario, name, base_name(out_h));
    if (!files.no_literal.empty()) {
        err << "nsnt-config-gen: " << scenario_path << ": " << files.no_literal
            << ": a value has no exact float literal\n";
        return 2;
    }
    return write_file(out_h, files.header, err) && write_file(out_c, files.source, err) ? 0 : 1;
}

} // namespace nsnt::sim
