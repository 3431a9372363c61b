#include "solve/SolverOptions.h"

#include <climits>

#include "common/Limits.h"

namespace missionplan {

const std::vector<SolverOption>& solverOptions() {
    using K = SolverOptionKind;
    constexpr auto kInt = static_cast<std::uint64_t>(INT_MAX);
    static const std::vector<SolverOption> table = {
        {"solver", "--solver", K::Choice, {"auto", "ga", "exact", "ucs"}, "auto", 0, false, 0, "", "",
         "solver (default: auto, the exact solver when its state space fits the time limit "
         "or a default budget, else ga)",
         &SolveOptions::solver},
        {"seed", "--seed", K::Integer, {}, "1", 0, false, limits::kMaxSeed, "", "",
         "random seed, an integer >= 0 (default: 1)", &SolveOptions::seed},
        {"time_limit", "--time-limit", K::Number, {}, "", 0, true, 0, "seconds", "S",
         "time limit in seconds (default: none)", &SolveOptions::timeLimit},
        {"generations", "--generations", K::Integer, {}, "", 0, false, kInt, "", "N",
         "generations (ga; default: the preset's)", &SolveOptions::generations},
        {"population", "--population", K::Integer, {}, "", 1, false, kInt, "", "N",
         "population size (ga; default: the preset's; 1 = local search alone)", &SolveOptions::population},
        {"preset", "--preset", K::Choice, {"default", "paper"}, "default", 0, false, 0, "", "",
         "GA preset (default: default)", &SolveOptions::preset},
        {"genome_length", "--genome-length", K::Integer, {}, "", 0, false, kInt, "", "N",
         "genome length (ga; 0 or default: the number of distinct sites the mission names)",
         &SolveOptions::genomeLength},
        {"no_improvement", "--no-improvement", K::Integer, {}, "", 1, false, kInt, "", "N",
         "stop after N generations without improvement (ga)", &SolveOptions::noImprovement},
        {"max_states", "--max-states", K::Integer, {}, "", 1, false, UINT64_MAX, "", "N",
         "give up after storing N states (exact, ucs)", &SolveOptions::maxStates},
        {"threads", "--threads", K::Integer, {}, "", 1, false, 1024, "", "N",
         "parallel islands of the default GA (same seed and thread count: same plan)", &SolveOptions::threads},
    };
    return table;
}

const SolverOption* findSolverOption(std::string_view keyword) {
    for (const SolverOption& o : solverOptions())
        if (o.keyword == keyword) return &o;
    return nullptr;
}

std::string solverOptionFlag(const std::string& field) {
    const SolverOption* o = findSolverOption(field);
    return o ? o->flag : field;
}

}  // namespace missionplan
