#include "solve/SolverOptions.h"

#include <climits>

#include "common/Limits.h"

namespace missionplan {

namespace {

using Member = decltype(SolverOption::member);

SolverOption choice(std::string keyword, std::string flag, std::vector<std::string> choices, std::string byDefault,
                    std::string help, Member member) {
    SolverOption o;
    o.keyword = std::move(keyword);
    o.flag = std::move(flag);
    o.kind = SolverOptionKind::Choice;
    o.choices = std::move(choices);
    o.defaultValue = std::move(byDefault);
    o.help = std::move(help);
    o.member = member;
    return o;
}

// A whole number in [minimum, maximum]; byDefault "" = not set.
SolverOption integer(std::string keyword, std::string flag, std::string byDefault, double minimum,
                     std::uint64_t maximum, std::string metavar, std::string help, Member member) {
    SolverOption o;
    o.keyword = std::move(keyword);
    o.flag = std::move(flag);
    o.kind = SolverOptionKind::Integer;
    o.defaultValue = std::move(byDefault);
    o.minimum = minimum;
    o.maximum = maximum;
    o.metavar = std::move(metavar);
    o.help = std::move(help);
    o.member = member;
    return o;
}

// A finite number above `minimum` (not set by default).
SolverOption numberAbove(std::string keyword, std::string flag, double minimum, std::string unit, std::string metavar,
                         std::string help, Member member) {
    SolverOption o;
    o.keyword = std::move(keyword);
    o.flag = std::move(flag);
    o.kind = SolverOptionKind::Number;
    o.minimum = minimum;
    o.exclusiveMinimum = true;
    o.unit = std::move(unit);
    o.metavar = std::move(metavar);
    o.help = std::move(help);
    o.member = member;
    return o;
}

}  // namespace

const std::vector<SolverOption>& solverOptions() {
    constexpr auto kInt = static_cast<std::uint64_t>(INT_MAX);
    static const std::vector<SolverOption> table = {
        choice("solver", "--solver", {"auto", "ga", "exact", "ucs"}, "auto",
               "solver (default: auto, the exact solver when its state space fits the time limit "
               "or a default budget, else ga)",
               &SolveOptions::solver),
        integer("seed", "--seed", "1", 0, limits::kMaxSeed, "", "random seed, an integer >= 0 (default: 1)",
                &SolveOptions::seed),
        numberAbove("time_limit", "--time-limit", 0, "seconds", "S", "time limit in seconds (default: none)",
                    &SolveOptions::timeLimit),
        integer("generations", "--generations", "", 0, kInt, "N", "generations (ga; default: the preset's)",
                &SolveOptions::generations),
        integer("population", "--population", "", 1, kInt, "N",
                "population size (ga; default: the preset's; 1 = local search alone)", &SolveOptions::population),
        choice("preset", "--preset", {"default", "paper"}, "default", "GA preset (default: default)",
               &SolveOptions::preset),
        integer("genome_length", "--genome-length", "", 0, kInt, "N",
                "genome length (ga; 0 or default: the number of distinct sites the mission names)",
                &SolveOptions::genomeLength),
        integer("no_improvement", "--no-improvement", "", 1, kInt, "N",
                "stop after N generations without improvement (ga)", &SolveOptions::noImprovement),
        integer("max_states", "--max-states", "", 1, UINT64_MAX, "N", "give up after storing N states (exact, ucs)",
                &SolveOptions::maxStates),
        integer("threads", "--threads", "", 1, 1024, "N",
                "parallel islands of the default GA (same seed and thread count: same plan)", &SolveOptions::threads),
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
