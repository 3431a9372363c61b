#include "cli/SolveCommand.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <regex>
#include <string>
#include <variant>

#include "cli/Interrupt.h"
#include "cli/Output.h"
#include "cli/ProgressDisplay.h"
#include "common/Error.h"
#include "problem/ProblemIO.h"
#include "solve/ResultIO.h"
#include "solve/SolverOptions.h"

namespace missionplan::cli {

namespace {

// The spellings both command lines accept (cli/common.py has the same):
// decimal integers, and decimal numbers with an optional exponent; no hex,
// no digit separators, no spaces, no inf or nan.
bool decimalInteger(const std::string& t) { return std::regex_match(t, std::regex("-?[0-9]+")); }
bool decimalNumber(const std::string& t) {
    return std::regex_match(t, std::regex("[-+]?([0-9]+(\\.[0-9]*)?|\\.[0-9]+)([eE][-+]?[0-9]+)?"));
}

// A check on a numeric flag with a plain message ("--seed: must be an integer
// >= 0 (got -1)") instead of CLI11's range dump. CLI11 still does the
// conversion (and rejects an integer out of the option's range); 64-bit
// options are checked here, as CLI11 saturates them.
CLI::Validator numberAtLeast(double lo, bool strict, bool integer, const std::string& desc) {
    const std::string requirement = std::string(integer ? "an integer " : "a finite number ") +
                                    (strict ? "> " : ">= ") + CLI::detail::to_string(lo);
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            double v = 0;
            const std::string why = "must be " + requirement + " (got " + text + ")";
            if (!(integer ? decimalInteger(text) : decimalNumber(text))) return why;
            if (!CLI::detail::lexical_cast(text, v) || !(strict ? v > lo : v >= lo) || !std::isfinite(v)) return why;
            if (integer && text[0] != '-') {
                errno = 0;
                (void)std::strtoull(text.c_str(), nullptr, 10);
                if (errno == ERANGE) return why + "; the largest is " + std::to_string(UINT64_MAX);
            }
            return {};
        },
        desc);
}

// The seed: every integer 0 .. 2^64 - 1 and nothing else. CLI11's own
// conversion saturates (36893488147419103232 became 2^64 - 1), Python refuses.
CLI::Validator fullRange(std::uint64_t maximum) {
    return CLI::Validator(
        [maximum](std::string& text) -> std::string {
            const std::string why =
                "must be an integer between 0 and " + std::to_string(maximum) + " (got " + text + ")";
            if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return why;
            errno = 0;
            const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
            if (errno == ERANGE || v > maximum) return why;
            return {};
        },
        ">= 0");
}

}  // namespace

SolveCommand::SolveCommand(CLI::App& app) {
    cmd_ = app.add_subcommand("solve", "Solve a missionplan.problem/1 file; print the result JSON on stdout");
    cmd_->add_option("PROBLEM", path_, "Problem file (JSON, schema missionplan.problem/1)")->required();
    // Every solver option from the one table (solve/SolverOptions.h): its
    // flag, its help, and a check of its range with a plain message.
    for (const SolverOption& o : solverOptions()) {
        std::string help = o.help;
        help[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(help[0])));
        CLI::Option* opt =
            std::visit([&](auto member) { return cmd_->add_option(o.flag, options_.*member, help); }, o.member);
        const std::string atLeast = (o.exclusiveMinimum ? "> " : ">= ") + CLI::detail::to_string(o.minimum);
        switch (o.kind) {
            case SolverOptionKind::Choice:
                opt->check(CLI::IsMember(o.choices));
                break;
            case SolverOptionKind::Integer:
                // The full unsigned 64-bit range from 0 (the seed): "between".
                if (o.minimum == 0 && o.maximum == UINT64_MAX)
                    opt->check(fullRange(o.maximum));
                else
                    opt->check(numberAtLeast(o.minimum, o.exclusiveMinimum, true, atLeast));
                break;
            case SolverOptionKind::Number:
                opt->check(numberAtLeast(o.minimum, o.exclusiveMinimum, false, atLeast));
                break;
        }
    }
    cmd_->add_flag("--json", json_, "Print the result JSON (always the case; accepted like the Python CLI's flag)");
}

int SolveCommand::run() {
    const Problem problem = readProblemFile(path_);
    printWarnings(problem);
    try {
        options_.validate();
    } catch (const InputError& e) {
        throw InputError(solverOptionFlag(e.field()), e.reason());
    }

    ProgressDisplay display(options_.solver);
    installInterruptHandler();
    Result result;
    try {
        result = solve(
            problem, options_, [&display](const Progress& p) { return display(p); },
            [] { return interruptRequested(); });
    } catch (const InputError& e) {
        display.finish();
        removeInterruptHandler();
        // An unsatisfiable task is the file's fault: name it, as for every
        // other error in the file.
        if (e.field() == "mission") throw InputError(path_ + ": mission", e.reason());
        // The core names an option by its keyword; here it is a flag.
        if (findSolverOption(e.field())) throw InputError(solverOptionFlag(e.field()), e.reason());
        throw;
    } catch (...) {
        display.finish();
        removeInterruptHandler();
        throw;
    }
    display.finish();
    // The solvers mark a callback stop themselves; this only makes sure, and
    // says why in the words the Python front end uses.
    const bool interrupted = display.stopped() || (result.interrupted && interruptRequested());
    if (interrupted) {
        result.interrupted = true;
        result.stopReason = "interrupted (Ctrl-C)";
    }
    // The handler stays until the plan is out: a second Ctrl-C right after
    // the first must not lose it.
    // After a Ctrl-C it stays to the end: the process exits with 130 either way.
    try {
        printJson(resultToJson(result, problem));
    } catch (...) {
        if (!interrupted) removeInterruptHandler();
        throw;
    }
    if (!interrupted) removeInterruptHandler();
    return interrupted ? kExitInterrupted : kExitOk;
}

}  // namespace missionplan::cli
