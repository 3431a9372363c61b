// missionplan-cli: the thin C++ command line. It parses arguments, calls the
// same library entry points as Python, and prints JSON.
//
// Exit status: 0 success (also when no valid plan was found: the JSON says
// "valid": false), 2 any bad input (flags, file, JSON, fields, an
// unsatisfiable task) or output that could not be written (a full disk),
// 1 an internal error, 130 stopped by Ctrl-C (the best plan so far is
// printed first, marked "interrupted": true; the same as `missionplan`).

#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/Output.h"
#include "cli/SolveCommand.h"
#include "cli/VerifyCommand.h"
#include "common/Error.h"
#include "common/Suggest.h"

namespace {

/// "unknown command 'slove'; did you mean 'solve'?" or "unknown option
/// '--time-limt'; did you mean '--time-limit'?" for the first argument that
/// names no command or no flag of the command given; "" when every name is
/// known (the error is about something else: a value, a missing argument).
std::string unknownNameHint(CLI::App& app, int argc, char** argv) {
    if (argc < 2) return "";
    const std::string first = argv[1];
    if (first.empty() || first[0] == '-') return "";
    std::vector<std::string> commands;
    CLI::App* cmd = nullptr;
    for (CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
        commands.push_back(sub->get_name());
        if (sub->get_name() == first) cmd = sub;
    }
    if (cmd == nullptr) {
        std::string all;
        for (const auto& c : commands) all += (all.empty() ? "" : ", ") + c;
        return "unknown command '" + first + "'" + missionplan::didYouMean(first, commands) + " (commands: " + all +
               ")";
    }
    std::vector<std::string> flags;
    for (const CLI::Option* opt : cmd->get_options())
        for (const std::string& name : opt->get_lnames()) flags.push_back("--" + name);
    for (int i = 2; i < argc; ++i) {
        std::string arg = argv[i];
        if (arg == "--") break;
        if (arg.rfind("--", 0) != 0 || arg.size() < 3) continue;
        arg = arg.substr(0, arg.find('='));
        if (std::find(flags.begin(), flags.end(), arg) != flags.end()) continue;
        return "unknown option '" + arg + "'" + missionplan::didYouMean(arg, flags) + " (see missionplan-cli " + first +
               " --help)";
    }
    return "";
}

}  // namespace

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
            // An unknown command or flag: say which one was meant (the rule of
            // common/Suggest.h, as `missionplan` does).
            if (const std::string hint = unknownNameHint(app, argc, argv); !hint.empty()) {
                printError(hint);
                return kExitBadInput;
            }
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
