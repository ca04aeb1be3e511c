// nsnt/sim/io/cli.hpp - the nsnt-sim command: argument parsing and the run.
#pragma once

#include <iosfwd>

namespace nsnt::sim {

// Exit codes of nsnt-sim.
enum ExitCode : int {
    kExitOk = 0,       // the run completed (whatever its verdict, unless --fail-on)
    kExitIoError = 1,  // --out, --can-log or --lcm could not be written, or the --pil link failed
    kExitBadInput = 2, // bad arguments or a bad scenario
    kExitVerdict = 3,  // with --fail-on: the run completed with that verdict or a worse one
};

// Returns the exit code of `nsnt-sim argv...`; out gets the summary, err
// messages and progress (progress only when err_is_tty).
int cli_main(int argc, const char *const *argv, std::ostream &out, std::ostream &err, bool err_is_tty);

} // namespace nsnt::sim
