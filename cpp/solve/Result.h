#pragma once
// What a solver returns.

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace missionplan {

/// One line of the convergence history / one progress report.
struct Progress {
    int generation = 0;                                         ///< GA generation, or exact solver's report number
    double bestCost = std::numeric_limits<double>::infinity();  ///< best valid cost so far (inf if none)
    int bestTasksCompleted = 0;                                 ///< tasks completed by the best individual
    int validCount = 0;                                         ///< valid individuals in the population (GA)
    double elapsed = 0.0;                                       ///< seconds since the start of the solve
    std::uint64_t evaluations = 0;                              ///< plan evaluations (GA) or states expanded (exact)
};

/// Every solver calls it as it goes (once per GA generation, every so many
/// states of the exact searches); return false to stop the run (the best
/// plan so far is returned, with Result::interrupted set).
using ProgressCallback = std::function<bool(const Progress&)>;

struct Result {
    std::string solver;                                     ///< "ga", "exact" or "ucs"
    bool valid = false;                                     ///< a valid plan was found
    double cost = std::numeric_limits<double>::infinity();  ///< its cost (inf when invalid)
    std::vector<int> plan;                                  ///< the trimmed plan (site indices)
    bool optimal = false;                                   ///< proved optimal by the solver
    bool provedInfeasible = false;                          ///< proved that no valid plan exists
    int tasksCompleted = 0;                                 ///< tasks the returned plan completes
    std::uint64_t seed = 0;
    double timeS = 0.0;
    /// Seconds from the start to the first valid plan the solver held
    /// (negative when it found none); the GA's is usually within its first
    /// population.
    double firstValidS = -1.0;
    std::uint64_t evaluations = 0;  ///< plan evaluations (GA) or states expanded (exact, ucs)
    std::uint64_t states = 0;       ///< states stored (exact, ucs)
    int generations = 0;            ///< generations run (GA)
    bool interrupted = false;       ///< stopped by the user (Ctrl-C or the callback)
    std::string stopReason;         ///< why the search stopped, in words
    std::string selectedBy;         ///< "auto" when solver="auto" chose `solver`, else empty
    /// Per generation (GA), at most limits::kMaxHistory entries: a longer run
    /// keeps every 2nd, 4th, ... generation, every improvement and the last.
    std::vector<Progress> history;
};

}  // namespace missionplan
