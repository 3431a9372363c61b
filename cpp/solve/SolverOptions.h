#pragma once
// Every solver option, declared once: its keyword (Python's solve() keyword,
// the settings file's [solver] key, and the field the core's InputErrors
// name), its flag (both command lines), its type, default, range and help.
// missionplan-cli builds its flags from this table, the bindings hand it to
// Python (missionplan._core.solver_options()), which builds the argparse
// flags of every solving subcommand and checks solve()'s keywords from it.
// SolveOptions (solve/Solve.h) holds the values; tests/cpp/test_solver_options.cpp
// checks its defaults against the table.

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "solve/Solve.h"

namespace missionplan {

enum class SolverOptionKind {
    Choice,   ///< a string, one of `choices`
    Integer,  ///< a whole number in [minimum, maximum]
    Number,   ///< a finite number > minimum (exclusiveMinimum) or >= minimum
};

struct SolverOption {
    std::string keyword;  ///< "time_limit"
    std::string flag;     ///< "--time-limit"
    SolverOptionKind kind = SolverOptionKind::Integer;
    std::vector<std::string> choices;  ///< Choice: the values accepted
    /// The default as a front end shows it ("auto", "1"); empty: not set
    /// (None in Python, the flag not given on a command line).
    std::string defaultValue;
    double minimum = 0;  ///< Integer and Number
    bool exclusiveMinimum = false;
    std::uint64_t maximum = 0;  ///< Integer: the largest value
    std::string unit;           ///< Number: what it counts ("seconds")
    std::string metavar;        ///< the value's name in --help ("N", "S"), or empty
    std::string help;           ///< one help text for every front end
    /// Where SolveOptions keeps the value.
    std::variant<std::string SolveOptions::*, std::uint64_t SolveOptions::*, int SolveOptions::*,
                 double SolveOptions::*>
        member;
};

/// The table, in the order the command lines list the flags.
const std::vector<SolverOption>& solverOptions();
/// The option with this keyword, or nullptr.
const SolverOption* findSolverOption(std::string_view keyword);
/// Its flag ("--seed" for "seed"), or `field` itself when it names no option:
/// how a command line renames the core's InputError field.
std::string solverOptionFlag(const std::string& field);

}  // namespace missionplan
