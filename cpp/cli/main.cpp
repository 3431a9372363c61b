// missionplan-cli: the thin C++ command line. It parses arguments, calls the
// same library entry points as Python, and prints JSON.
//
// Exit status: 0 success (also when no valid plan was found: the JSON says
// "valid": false), 2 any bad input (flags, file, JSON, fields, an
// unsatisfiable task) or output that could not be written (a full disk),
// 1 an internal error, 130 stopped by Ctrl-C (the best plan so far is
// printed first, marked "interrupted": true; the same as `missionplan`).

#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "cli/Output.h"
#include "cli/SolveCommand.h"
#include "cli/VerifyCommand.h"
#include "common/Error.h"

int main(int argc, char** argv) {
    using namespace missionplan::cli;
    try {
        CLI::App app{"missionplan-cli: mission planning for service robots (matrix-level problems)", "missionplan-cli"};
        app.set_version_flag("--version", std::string("missionplan-cli ") + MISSIONPLAN_VERSION);
        app.require_subcommand(1);
        SolveCommand solve(app);
        VerifyCommand verify(app);
        try {
            app.parse(argc, argv);
        } catch (const CLI::ParseError& e) {
            // CLI11's own codes (105, 106, 109, ...) all mean "bad input" here.
            return app.exit(e) == 0 ? kExitOk : kExitBadInput;
        }
        if (solve.selected()) return solve.run();
        if (verify.selected()) return verify.run();
        return kExitBadInput;  // unreachable: require_subcommand(1)
    } catch (const missionplan::InputError& e) {
        printError(e.what());
        return kExitBadInput;
    } catch (const missionplan::LimitReached& e) {
        printError(e.what());
        return kExitInternal;
    } catch (const std::exception& e) {
        std::cerr << "missionplan-cli: internal error: " << e.what() << '\n';
        return kExitInternal;
    } catch (...) {
        std::cerr << "missionplan-cli: internal error: unknown exception\n";
        return kExitInternal;
    }
}
