#pragma once
// The one entry point both command lines and Python call, so the same
// options give the same plan everywhere.

#include <cstdint>
#include <limits>
#include <string>

#include "problem/Problem.h"
#include "solve/ExactSolver.h"
#include "solve/GeneticAlgorithm.h"
#include "solve/Result.h"

namespace missionplan {

/// solver="auto": the exact solver runs when its estimated size (counts of
/// residuals, positions and moves, never the clock) fits the budget: the time
/// limit times kExactMovesPerSecond, or kExactDefaultMoves without a time
/// limit. Otherwise, or when a GA setting was given (generations, population,
/// genome length, no-improvement, the paper preset), the GA runs. See
/// docs/solvers.md for the measurements.
inline constexpr double kExactMovesPerSecond = 1e7;
inline constexpr std::uint64_t kExactDefaultMoves = 100'000'000;
/// Bytes per exact state, for checking the estimate against the memory limit.
inline constexpr double kExactBytesPerState = 100.0;
/// solver="auto" with the exact solver chosen: when its estimate passes this
/// many moves, a short GA run (kAutoIncumbentGenerations generations, the
/// same seed) first gives the exact search an incumbent plan to prune with;
/// below it the exact search alone is faster than the GA run.
inline constexpr std::uint64_t kAutoIncumbentMoves = 1'000'000;
inline constexpr int kAutoIncumbentGenerations = 20;

struct SolveOptions {
    std::string solver = "auto";     ///< "auto", "ga", "exact" or "ucs"
    std::string preset = "default";  ///< "default" or "paper" (GA)
    std::uint64_t seed = 1;
    double timeLimit = std::numeric_limits<double>::infinity();  ///< seconds; inf = none
    int generations = -1;                                        ///< -1 = the preset's
    int population = -1;                                         ///< -1 = the preset's
    int genomeLength = -1;                                       ///< -1 = the preset's (auto)
    int noImprovement = -1;                                      ///< -1 = off
    std::uint64_t maxStates = 0;                                 ///< 0 = ExactParams' default
    int threads = 1;                                             ///< GA default preset: islands in parallel threads

    /// Throws InputError naming the option by its keyword ("solver", "time_limit",
    /// ...: solve/SolverOptions.h); each front end names it in its own words.
    void validate() const;
    /// GA parameters after applying the preset and the overrides.
    GaParams gaParams() const;
    /// The GA's stopping criterion from generations / time limit / no-improvement.
    StoppingCriterionPtr stoppingCriterion() const;
    ExactParams exactParams() const;
    /// Whether a GA-only setting was given (then solver="auto" runs the GA).
    bool gaSettingsGiven() const;
};

/// Checks the mission is satisfiable task by task (throws InputError
/// "task N (...) can never be true" before any search), then runs the solver.
/// With solver="auto", result.selectedBy is "auto" and result.solver says
/// which solver produced the plan; when the exact solver was chosen but gave
/// up at a limit, the GA runs for the remaining time and stopReason says both.
/// `interrupted` is polled inside the GA's generations (GeneticAlgorithm::run),
/// so a Ctrl-C stops even the first population of a large problem.
Result solve(const Problem& problem, const SolveOptions& options, const ProgressCallback& progress = {},
             const InterruptCheck& interrupted = {});

/// Throws InputError when some task can never be true; called by solve().
void checkSatisfiable(const Problem& problem);

}  // namespace missionplan
