#include "solve/Solve.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "common/Error.h"
#include "common/Limits.h"
#include "solve/SolverOptions.h"

namespace missionplan {

namespace {

// The table's choices of an option, and how a message lists them
// ("auto, ga, exact or ucs").
const std::vector<std::string>& choicesOf(const char* keyword) { return findSolverOption(keyword)->choices; }
bool isChoice(const char* keyword, const std::string& value) {
    const auto& c = choicesOf(keyword);
    return std::find(c.begin(), c.end(), value) != c.end();
}
std::string listChoices(const char* keyword) {
    const auto& c = choicesOf(keyword);
    std::string out;
    for (std::size_t i = 0; i < c.size(); ++i) out += (i == 0 ? "" : i + 1 == c.size() ? " or " : ", ") + c[i];
    return out;
}
// The table's minimum of an integer option.
int minimumOf(const char* keyword) { return static_cast<int>(findSolverOption(keyword)->minimum); }

}  // namespace

// The ranges are the table's (solve/SolverOptions.cpp); -1 is "not set" for
// the int options without a default.
void SolveOptions::validate() const {
    if (!isChoice("solver", solver))
        throw InputError("solver", "unknown solver '" + solver + "' (choose " + listChoices("solver") + ")");
    if (!isChoice("preset", preset))
        throw InputError("preset", "unknown preset '" + preset + "' (choose " + listChoices("preset") + ")");
    // Infinity is how the API says "no limit"; the command lines refuse "inf".
    if (!(timeLimit > findSolverOption("time_limit")->minimum))
        throw InputError("time_limit", "must be a positive number of seconds");
    if (generations != -1 && generations < minimumOf("generations"))
        throw InputError("generations", "must be >= " + std::to_string(minimumOf("generations")));
    if (population != -1 && population < minimumOf("population"))
        throw InputError("population", "must be at least " + std::to_string(minimumOf("population")));
    if (population > limits::kMaxPopulation)
        throw InputError("population", "must be at most " + std::to_string(limits::kMaxPopulation) + " (got " +
                                           std::to_string(population) + ")");
    if (genomeLength != -1 && genomeLength < minimumOf("genome_length"))
        throw InputError("genome_length",
                         "must be >= " + std::to_string(minimumOf("genome_length")) + " (0 = automatic)");
    if (genomeLength > limits::kMaxGenomeLength)
        throw InputError("genome_length", "must be at most " + std::to_string(limits::kMaxGenomeLength) + " (got " +
                                              std::to_string(genomeLength) + ")");
    if (noImprovement != -1 && noImprovement < minimumOf("no_improvement"))
        throw InputError("no_improvement", "must be at least " + std::to_string(minimumOf("no_improvement")));
    const std::uint64_t maxThreads = findSolverOption("threads")->maximum;
    if (threads < minimumOf("threads") || static_cast<std::uint64_t>(threads) > maxThreads)
        throw InputError("threads", "must be between " + std::to_string(minimumOf("threads")) + " and " +
                                        std::to_string(maxThreads));
    gaParams().validate();
    exactParams().validate();
}

GaParams SolveOptions::gaParams() const {
    GaParams p = preset == "paper" ? GaParams::paper() : GaParams::defaults();
    if (population >= 0) p.populationSize = p.largePopulation = population;
    if (genomeLength >= 0) p.genomeLength = genomeLength;
    p.threads = threads;
    return p;
}

StoppingCriterionPtr SolveOptions::stoppingCriterion() const {
    // With only a time limit, the run lasts until the clock says stop; with
    // neither, the preset's generation count applies.
    std::vector<StoppingCriterionPtr> c;
    const bool timed = std::isfinite(timeLimit);
    if (generations >= 0)
        c.push_back(std::make_shared<MaxGenerations>(generations));
    else if (!timed)
        c.push_back(std::make_shared<MaxGenerations>(GaParams::presetGenerations(preset)));
    if (timed) c.push_back(std::make_shared<MaxRuntime>(timeLimit));
    if (noImprovement >= 1) c.push_back(std::make_shared<NoImprovement>(noImprovement));
    if (c.size() == 1) return c.front();
    return std::make_shared<AnyOf>(std::move(c));
}

bool SolveOptions::gaSettingsGiven() const {
    return generations >= 0 || population >= 0 || genomeLength >= 0 || noImprovement >= 1 || preset != "default";
}

ExactParams SolveOptions::exactParams() const {
    ExactParams p;
    if (maxStates > 0) p.maxStates = maxStates;
    p.timeLimit = timeLimit;
    return p;
}

void checkSatisfiable(const Problem& problem) {
    const Mission& m = problem.mission();
    const int t = m.firstUnsatisfiableTask();
    if (t < 0) return;
    const Task& task = m.task(t);
    std::string why = "no choice of sites to visit can make it true";
    int column = task.column();  // at the first avoided site it names, else at the task
    for (std::size_t i = 0; i < task.atoms().size(); ++i)
        if (m.isAvoided(task.atoms()[i])) {
            why += " (avoided sites count as never visited, and it names the avoided site " +
                   m.siteNames()[static_cast<std::size_t>(task.atoms()[i])] + ")";
            if (i < task.atomColumns().size()) column = task.atomColumns()[i];
            break;
        }
    const std::string reason = "task " + std::to_string(t + 1) + " (" + task.text() + ") is unsatisfiable: " + why;
    if (column > 0) throw SyntaxError(column, reason);
    throw InputError("mission", reason);
}

namespace {

Result runGa(const Problem& problem, const SolveOptions& options, const ProgressCallback& progress,
             const InterruptCheck& interrupted) {
    GeneticAlgorithm ga(problem, options.gaParams());
    return ga.run(*options.stoppingCriterion(), options.seed, progress, interrupted);
}

// solver="auto": exact when its estimate fits the budget, else the GA; the
// choice depends on counts only, so it is the same on every machine unless a
// time limit is given.
Result solveAuto(const Problem& problem, const SolveOptions& options, const ProgressCallback& progress,
                 const InterruptCheck& interrupted) {
    if (options.gaSettingsGiven()) {
        Result r = runGa(problem, options, progress, interrupted);
        r.selectedBy = "auto";
        return r;
    }
    // The clock of the whole call: building the exact solver and its
    // estimate count against the time limit too.
    const auto start = std::chrono::steady_clock::now();
    const auto since = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
    const bool timed = std::isfinite(options.timeLimit);
    const double budget = timed ? kExactMovesPerSecond * options.timeLimit : static_cast<double>(kExactDefaultMoves);
    ExactParams params = options.exactParams();
    // Keep part of a time limit for the GA in case the exact solver gives up.
    if (timed) params.timeLimit = 0.8 * options.timeLimit;
    ExactSolver exact(problem, params);
    const ExactEstimate e = exact.estimate(static_cast<std::uint64_t>(std::min(budget, 1e18)),
                                           [&] { return timed && since() > params.timeLimit; });
    // A max_states the user gave is a limit to give up at (then the GA runs),
    // not a reason to skip the exact solver.
    const bool fits = e.complete && (options.maxStates > 0 || e.states <= params.maxStates) &&
                      (params.memoryLimitMb <= 0 ||
                       static_cast<double>(e.states) * kExactBytesPerState <= params.memoryLimitMb * 1048576.0);
    // The GA for what is left of the time; its first valid plan on this clock.
    const auto gaForTheRest = [&] {
        SolveOptions rest = options;
        const double before = since();
        if (timed) rest.timeLimit = std::max(options.timeLimit - before, 1e-3);
        Result ga = runGa(problem, rest, progress, interrupted);
        if (ga.firstValidS >= 0.0) ga.firstValidS += before;
        // The stop reason names the limit the user gave.
        if (timed && ga.stopReason == MaxRuntime(rest.timeLimit).describe())
            ga.stopReason = MaxRuntime(options.timeLimit).describe();
        return ga;
    };
    Result r;
    if (!fits) {
        r = gaForTheRest();
    } else {
        Result incumbent;
        if (e.moves > kAutoIncumbentMoves) {
            // A plan to beat: the exact search then stores no state that
            // cannot lead to a cheaper one, and returns this plan, proven
            // optimal, when nothing is cheaper.
            SolveOptions quick = options;
            quick.generations = kAutoIncumbentGenerations;
            if (timed) quick.timeLimit = std::max(params.timeLimit - since(), 1e-3);
            incumbent = runGa(problem, quick, {}, interrupted);
            if (incumbent.interrupted) {
                incumbent.timeS = since();
                incumbent.selectedBy = "auto";
                return incumbent;
            }
        }
        r = exact.solve(incumbent, progress);
        if (!r.valid && !r.provedInfeasible && !r.interrupted) {
            // Gave up at a limit: the GA gets what is left of the time.
            Result ga = gaForTheRest();
            ga.stopReason = "exact " + r.stopReason + "; then the genetic algorithm: " + ga.stopReason;
            r = std::move(ga);
        }
    }
    r.timeS = since();
    r.selectedBy = "auto";
    return r;
}

}  // namespace

Result solve(const Problem& problem, const SolveOptions& options, const ProgressCallback& progress,
             const InterruptCheck& interrupted) {
    options.validate();
    if (options.solver != "exact" && options.solver != "ucs") {
        const std::int64_t cells = options.gaParams().genomeCells(problem);
        if (cells > limits::kMaxGenomeCells)
            throw InputError(options.genomeLength > 0 ? "genome_length" : "population",
                             "population x genome length x threads is " + std::to_string(cells) +
                                 " sites, above the limit of " + std::to_string(limits::kMaxGenomeCells) +
                                 "; use a smaller population or genome length");
    }
    checkSatisfiable(problem);
    Result r;
    if (options.solver == "auto") {
        r = solveAuto(problem, options, progress, interrupted);
    } else if (options.solver == "ga") {
        r = runGa(problem, options, progress, interrupted);
    } else if (options.solver == "exact") {
        r = ExactSolver(problem, options.exactParams()).solve(progress);
    } else {
        r = UniformCostSearch(problem, options.exactParams()).solve(progress);
    }
    r.seed = options.seed;
    // The exact solvers hold their first valid plan at the end.
    if (r.valid && r.firstValidS < 0.0) r.firstValidS = r.timeS;
    return r;
}

}  // namespace missionplan
