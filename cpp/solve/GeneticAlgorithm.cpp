#include "solve/GeneticAlgorithm.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "common/Error.h"
#include "common/Limits.h"
#include "solve/Deadline.h"
#include "solve/GaOperators.h"
#include "solve/Islands.h"
#include "solve/LocalSearch.h"
#include "solve/Rng.h"

namespace missionplan {

namespace {

// The default preset's generation count (see GaParams::defaults()).
constexpr int kDefaultGenerations = 150;
constexpr int kPaperGenerations = 100;

void checkRate(double rate, const char* field) {
    if (!(rate >= 0.0 && rate <= 1.0)) throw InputError(field, "must be in [0, 1], got " + std::to_string(rate));
}

}  // namespace

GaParams GaParams::paper() {
    GaParams p;
    p.populationSize = 150;
    p.genomeLength = 0;
    p.crossoverRate = 0.9;
    p.swapMutationRate = 0.1;
    p.replaceMutationRate = 0.1;
    p.eliteCount = 1;
    p.localSearchIterations = 5;
    p.gradedFitness = false;
    p.postProcess = true;
    p.maxRepeats = 3;
    p.planSearch = false;
    p.threads = 1;
    return p;
}

GaParams GaParams::defaults() {
    // Chosen by measurement on random Euclidean problems (10 to 100 sites,
    // sequences of AND/OR tasks of 1-3 sites; 15-40 seeds per size): the
    // graded order lets the search climb towards validity (at 40 sites, 14
    // of 15 tasks completed on average against 7 with plain infinity); a
    // population of 150 found valid plans most often (33/40 at 20 sites
    // against 28/40 with 100); stronger mutation (0.3 / 0.3) and 20 local
    // search steps gave lower costs than 0.1 / 0.1 and 5 steps, at about twice
    // the paper configuration's run time (still tens of milliseconds).
    GaParams p;
    p.populationSize = 12;
    p.genomeLength = 0;
    p.crossoverRate = 0.9;
    p.swapMutationRate = 0.3;
    p.replaceMutationRate = 0.3;
    p.eliteCount = 1;
    p.localSearchIterations = 20;
    p.gradedFitness = true;
    p.postProcess = true;
    p.maxRepeats = 3;
    // The plan search (see docs/solvers.md, "The default preset"), measured
    // with benchmarks/quality/quality.py.
    p.planSearch = true;
    p.threads = 1;
    p.migrationInterval = 10;
    p.restartAfter = 30;
    p.largePopulation = 4;
    p.largeRestartAfter = 3000;
    return p;
}

int GaParams::presetGenerations(const std::string& preset) {
    if (preset == "paper") return kPaperGenerations;
    if (preset == "default") return kDefaultGenerations;
    throw InputError("preset", "unknown preset '" + preset + "' (expected 'default' or 'paper')");
}

void GaParams::validate() const {
    if (populationSize < 1) throw InputError("population_size", "must be at least 1");
    if (populationSize > limits::kMaxPopulation)
        throw InputError("population_size", "must be at most " + std::to_string(limits::kMaxPopulation));
    if (genomeLength < 0) throw InputError("genome_length", "must be >= 0 (0 = automatic)");
    if (genomeLength > limits::kMaxGenomeLength)
        throw InputError("genome_length", "must be at most " + std::to_string(limits::kMaxGenomeLength));
    checkRate(crossoverRate, "crossover_rate");
    checkRate(swapMutationRate, "swap_mutation_rate");
    checkRate(replaceMutationRate, "replace_mutation_rate");
    // A population of one is local search alone (no selection or crossover),
    // whatever the elite count.
    if (eliteCount < 0 || (populationSize > 1 && eliteCount >= populationSize))
        throw InputError("elite_count", "must be >= 0 and less than population_size");
    if (localSearchIterations < 0) throw InputError("local_search_iterations", "must be >= 0");
    if (maxRepeats < 1 || maxRepeats > 3) throw InputError("max_repeats", "must be 1, 2 or 3");
    if (threads < 1 || threads > 1024) throw InputError("threads", "must be between 1 and 1024");
    if (migrationInterval < 1) throw InputError("migration_interval", "must be at least 1");
    if (restartAfter < 1) throw InputError("restart_after", "must be at least 1");
    if (largeRestartAfter < 1) throw InputError("large_restart_after", "must be at least 1");
    if (largePopulation < 1 || largePopulation > limits::kMaxPopulation)
        throw InputError("large_population", "must be between 1 and " + std::to_string(limits::kMaxPopulation));
}

std::int64_t GaParams::genomeCells(const Problem& problem) const {
    const std::int64_t g =
        genomeLength > 0 ? genomeLength
                         : std::max<std::int64_t>(static_cast<std::int64_t>(problem.mission().namedSites().size()), 1);
    return static_cast<std::int64_t>(populationSize) * g * std::max(threads, 1);
}

GeneticAlgorithm::GeneticAlgorithm(const Problem& problem, GaParams params) : problem_(&problem), params_(params) {
    params_.validate();
    if (params_.genomeCells(problem) > limits::kMaxGenomeCells)
        throw InputError("population_size", "population x genome length x threads is " +
                                                std::to_string(params_.genomeCells(problem)) + "; the limit is " +
                                                std::to_string(limits::kMaxGenomeCells));
}

namespace {

/// One run's state: the population in flat buffers reused every generation,
/// so the generation loop does not allocate.
class GaRun {
public:
    GaRun(const Problem& problem, const GaParams& params, std::uint64_t seed)
        : params_(params),
          alphabet_(problem.mission().namedSites()),
          verifier_(problem.mission(), problem.costs()),
          rng_(seed),
          n_(static_cast<std::size_t>(params.populationSize)),
          g_(params.genomeLength > 0 ? static_cast<std::size_t>(params.genomeLength)
                                     : std::max<std::size_t>(alphabet_.size(), 1)) {}

    std::size_t genomeLength() const noexcept { return g_; }
    const std::vector<int>& alphabet() const noexcept { return alphabet_; }
    Verifier& verifier() noexcept { return verifier_; }
    std::uint64_t evaluations() const noexcept { return evaluations_; }
    const GaFitness& best() const noexcept { return best_; }
    const std::vector<int>& bestGenome() const noexcept { return bestGenome_; }

    int validCount() const {
        return static_cast<int>(std::count_if(fit_.begin(), fit_.end(), [](const GaFitness& f) { return f.valid; }));
    }

    void initialise() {
        initialPopulation(n_, g_, alphabet_, rng_, pop_);
        next_.assign(n_ * g_, 0);
        fit_.resize(n_);
        nextFit_.resize(n_);
        child_.assign(g_, 0);
        bestGenome_.assign(g_, 0);
        for (std::size_t p = 0; p < n_; ++p) fit_[p] = evaluate(genome(pop_, p));
        bestIndex_ = n_;
        updateBest();
    }

    /// One generation; returns whether the best-so-far improved.
    bool generation() {
        // A population of one: local search alone, the memetic step on the
        // one genome (the "local search" of the paper's Fig. 6).
        if (n_ == 1) {
            localSearch();
            return updateBest();
        }
        const bool graded = params_.gradedFitness;
        rankWeights(fit_, graded, weights_, order_);

        // Elites, copied unchanged.
        const std::size_t elites = static_cast<std::size_t>(params_.eliteCount);
        for (std::size_t e = 0; e < elites; ++e) copyIndividual(static_cast<std::size_t>(order_[e]), e);

        // Parents by SUS, mated in random order (SUS returns them sorted).
        const std::size_t children = n_ - elites;
        stochasticUniversalSampling(weights_, children, rng_, parents_);
        rng_.shuffle(parents_);
        for (std::size_t k = 0; k < children; k += 2) {
            const std::size_t a = static_cast<std::size_t>(parents_[k]);
            const std::size_t b = static_cast<std::size_t>(parents_[k + 1 < children ? k + 1 : 0]);
            int* ca = genome(next_, elites + k);
            int* cb = k + 1 < children ? genome(next_, elites + k + 1) : child_.data();
            const bool crossed = rng_.uniform() < params_.crossoverRate;
            if (crossed)
                crossoverMiddle(genome(pop_, a), genome(pop_, b), g_, ca, cb);
            else {
                std::copy_n(genome(pop_, a), g_, ca);
                std::copy_n(genome(pop_, b), g_, cb);
            }
            finishChild(elites + k, a, crossed);
            if (k + 1 < children) finishChild(elites + k + 1, b, crossed);
        }
        pop_.swap(next_);
        fit_.swap(nextFit_);

        localSearch();
        return updateBest();
    }

private:
    int* genome(std::vector<int>& buffer, std::size_t p) noexcept { return buffer.data() + p * g_; }

    GaFitness evaluate(const int* genome) {
        ++evaluations_;
        return evaluateGenome(verifier_, genome, g_, params_.maxRepeats, scratch_);
    }

    void copyIndividual(std::size_t from, std::size_t to) {
        std::copy_n(genome(pop_, from), g_, genome(next_, to));
        nextFit_[to] = fit_[from];
    }

    // Mutates child `slot` of the next population and evaluates it; a child
    // identical to its parent (no crossover, no mutation) keeps the parent's
    // fitness without a new evaluation.
    void finishChild(std::size_t slot, std::size_t parent, bool crossed) {
        int* c = genome(next_, slot);
        bool changed = crossed;
        if (rng_.uniform() < params_.swapMutationRate) {
            swapMutation(c, g_, rng_);
            changed = true;
        }
        if (rng_.uniform() < params_.replaceMutationRate) {
            replaceMutation(c, g_, alphabet_, rng_);
            changed = true;
        }
        nextFit_[slot] = changed ? evaluate(c) : fit_[parent];
    }

    // Memetic step: mutate a copy of the current best with both operators and
    // keep it only if it is better, localSearchIterations times.
    void localSearch() {
        if (params_.localSearchIterations == 0) return;
        std::size_t best = 0;
        for (std::size_t p = 1; p < n_; ++p)
            if (fitterThan(fit_[p], fit_[best], params_.gradedFitness)) best = p;
        int* g = genome(pop_, best);
        for (int it = 0; it < params_.localSearchIterations; ++it) {
            std::copy_n(g, g_, child_.data());
            swapMutation(child_.data(), g_, rng_);
            replaceMutation(child_.data(), g_, alphabet_, rng_);
            const GaFitness f = evaluate(child_.data());
            if (fitterThan(f, fit_[best], params_.gradedFitness)) {
                std::copy_n(child_.data(), g_, g);
                fit_[best] = f;
            }
        }
    }

    // Tracks the best individual ever seen; true when it improved.
    bool updateBest() {
        std::size_t best = 0;
        for (std::size_t p = 1; p < n_; ++p)
            if (fitterThan(fit_[p], fit_[best], params_.gradedFitness)) best = p;
        // Under the paper's plain order, progress among invalid genomes is
        // invisible to the search but still reported (tasks completed).
        const bool first = bestIndex_ == n_;
        const bool better = first || fitterThan(fit_[best], best_, params_.gradedFitness) ||
                            (!best_.valid && !fit_[best].valid && fit_[best].tasksCompleted > best_.tasksCompleted);
        bestIndex_ = best;
        if (!better) return false;
        best_ = fit_[best];
        std::copy_n(genome(pop_, best), g_, bestGenome_.data());
        return !first;
    }

    const GaParams& params_;
    std::vector<int> alphabet_;
    Verifier verifier_;
    Rng rng_;
    std::size_t n_;
    std::size_t g_;
    std::vector<int> pop_, next_, child_, bestGenome_, parents_, order_;
    std::vector<GaFitness> fit_, nextFit_;
    std::vector<double> weights_;
    Verification scratch_;
    GaFitness best_;
    std::size_t bestIndex_ = 0;
    std::uint64_t evaluations_ = 0;
};

std::string stopDescription(const StoppingCriterion& stop, const SearchStatus& status) {
    if (const auto* any = dynamic_cast<const AnyOf*>(&stop)) return any->reason(status);
    return stop.describe();
}

}  // namespace

namespace {

bool improves(const Progress& a, const Progress& before) {
    return a.bestCost < before.bestCost || a.bestTasksCompleted > before.bestTasksCompleted;
}

// Halves a full history: keeps the generations that are multiples of
// `stride` and every improvement; if improvements alone fill it, every
// other entry.
void thinHistory(std::vector<Progress>& h, int stride) {
    std::vector<Progress> kept;
    kept.reserve(h.size() / 2 + 1);
    for (std::size_t i = 0; i < h.size(); ++i)
        if (i == 0 || h[i].generation % stride == 0 || improves(h[i], h[i - 1])) kept.push_back(h[i]);
    if (kept.size() > h.size() / 2 + 1) {
        std::vector<Progress> half;
        for (std::size_t i = 0; i < kept.size(); i += 2) half.push_back(kept[i]);
        kept.swap(half);
    }
    h.swap(kept);
}

/// The generation loop shared by both searches: stopping criteria, history
/// and the progress callback. `Engine` has generation(), validCount(),
/// evaluations() and bestProgress(double& cost, int& tasks).
template <class Engine, class Clock>
void generationLoop(Engine& engine, const StoppingCriterion& stop, const ProgressCallback& progress, Result& result,
                    const Clock& elapsed) {
    SearchStatus status;
    int withoutImprovement = 0;
    // The history has one entry per generation up to limits::kMaxHistory;
    // beyond, every stride-th generation and every improvement (a
    // time-limited run of a tiny population makes millions of generations).
    int stride = 1;
    Progress last;
    bool lastRecorded = true;
    for (int gen = 0;;) {
        status.generation = gen;
        status.evaluations = engine.evaluations();
        status.elapsed = elapsed();
        status.generationsWithoutImprovement = withoutImprovement;
        if (stop.shouldStop(status)) {
            result.stopReason = stopDescription(stop, status);
            break;
        }
        // Stopped inside the last generation (or the first population) by
        // the interrupt check; a time limit was caught just above.
        if (engine.expired()) {
            result.interrupted = engine.interrupted();
            result.stopReason = result.interrupted ? "interrupted" : stopDescription(stop, status);
            break;
        }
        withoutImprovement = engine.generation() ? 0 : withoutImprovement + 1;
        ++gen;
        result.generations = gen;

        Progress p;
        p.generation = gen;
        engine.bestProgress(p.bestCost, p.bestTasksCompleted);
        p.validCount = engine.validCount();
        p.elapsed = elapsed();
        p.evaluations = engine.evaluations();
        if (result.firstValidS < 0.0 && std::isfinite(p.bestCost)) result.firstValidS = p.elapsed;
        const bool improved = result.history.empty() || improves(p, result.history.back());
        lastRecorded = improved || gen % stride == 0;
        if (lastRecorded) {
            if (result.history.size() >= limits::kMaxHistory) {
                stride *= 2;
                thinHistory(result.history, stride);
            }
            result.history.push_back(p);
        }
        last = p;
        if (progress && !progress(p)) {
            result.interrupted = true;
            result.stopReason = "interrupted";
            break;
        }
    }
    if (!lastRecorded) result.history.push_back(last);  // the history ends at the last generation
}

/// GaRun as a loop engine.
struct GenomeEngine {
    GaRun& ga;
    Deadline& deadline;  // generations are short: read between them
    bool generation() { return ga.generation(); }
    bool expired() { return deadline.check(); }
    bool interrupted() const { return deadline.interrupted(); }
    int validCount() const { return ga.validCount(); }
    std::uint64_t evaluations() const { return ga.evaluations(); }
    void bestProgress(double& cost, int& tasks) const {
        cost = ga.best().valid ? ga.best().cost : std::numeric_limits<double>::infinity();
        tasks = ga.best().tasksCompleted;
    }
};

/// Islands as a loop engine.
struct PlanEngine {
    Islands& islands;
    bool generation() { return islands.generation(); }
    bool expired() const { return islands.expired(); }
    bool interrupted() const { return islands.interrupted(); }
    int validCount() const { return islands.validCount(); }
    std::uint64_t evaluations() const { return islands.evaluations(); }
    void bestProgress(double& cost, int& tasks) const {
        const PlanIndividual& b = islands.best();
        cost = b.valid ? b.cost : std::numeric_limits<double>::infinity();
        tasks = b.tasksCompleted;
    }
};

}  // namespace

Result GeneticAlgorithm::run(const StoppingCriterion& stop, std::uint64_t seed, const ProgressCallback& progress,
                             const InterruptCheck& interrupted) const {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };

    const Problem& problem = *problem_;
    const Mission& mission = problem.mission();
    const double limit = stop.timeLimit();
    Result result;
    result.solver = "ga";
    result.seed = seed;

    GaRun ga(problem, params_, seed);
    if (ga.alphabet().empty()) {
        // The mission names no site that may be visited: the empty plan is
        // the only candidate (valid when every task holds on the empty segment).
        Verification v;
        ga.verifier().verify(nullptr, 0, v, 1, false);
        result.valid = v.valid;
        result.cost = v.valid ? 0.0 : std::numeric_limits<double>::infinity();
        result.tasksCompleted = v.tasksCompleted;
        result.evaluations = 1;
        result.stopReason = "the mission names no site to visit";
        result.timeS = elapsed();
        if (v.valid) result.firstValidS = result.timeS;
        return result;
    }

    std::uint64_t evaluations = 0;
    bool valid = false;
    double cost = std::numeric_limits<double>::infinity();
    int tasksCompleted = 0;
    if (params_.planSearch && params_.genomeLength == 0) {
        Islands islands(problem, params_, seed);
        islands.setDeadline(start, limit, interrupted);
        islands.initialise();
        PlanEngine engine{islands};
        generationLoop(engine, stop, progress, result, elapsed);
        if (islands.firstValidS() >= 0.0) result.firstValidS = islands.firstValidS();
        const PlanIndividual& best = islands.best();
        evaluations = islands.evaluations();
        result.plan = best.plan;
        if (!best.valid) {
            // The prefix up to the last task completed, as for genomes.
            Verification v;
            ga.verifier().verify(result.plan.data(), result.plan.size(), v, 1, false);
            result.plan.resize(v.length);
        }
        valid = best.valid;
        cost = best.cost;
        tasksCompleted = best.tasksCompleted;
    } else {
        ga.initialise();
        if (ga.best().valid) result.firstValidS = elapsed();
        Deadline deadline(start, limit, interrupted);
        GenomeEngine engine{ga, deadline};
        generationLoop(engine, stop, progress, result, elapsed);
        const GaFitness& best = ga.best();
        evaluations = ga.evaluations();
        decodedPlan(ga.bestGenome().data(), ga.genomeLength(), best, result.plan);
        valid = best.valid;
        cost = best.cost;
        tasksCompleted = best.tasksCompleted;
    }
    if (valid) {
        if (params_.postProcess) {
            // Until the time limit, but at least min(2 % of it, 50 ms) when
            // the search used it all (post-processing a small plan takes
            // microseconds; on thousands of sites a pass takes seconds).
            const double budget = std::max(limit, elapsed() + std::min(0.02 * limit, 0.05));
            Deadline deadline(start, budget, interrupted);
            const bool large = problem_->numSites() >= LocalSearch::kLargeSites;
            evaluations += postProcessPlan(ga.verifier(), ga.alphabet(), result.plan, cost, &deadline, !large);
        }
        result.valid = true;
        result.cost = cost;
        result.tasksCompleted = mission.numTasks();
    } else {
        // No valid plan: the plan returned is the decoded prefix up to the
        // last task completed (the progress the best genome made).
        result.valid = false;
        result.cost = std::numeric_limits<double>::infinity();
        result.tasksCompleted = tasksCompleted;
    }
    result.optimal = false;
    result.evaluations = evaluations;
    result.timeS = elapsed();
    return result;
}

}  // namespace missionplan
