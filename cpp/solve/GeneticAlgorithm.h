#pragma once
// The paper's memetic genetic algorithm (Kala et al., CEC 2018, Sec. III-D).

#include <cstdint>
#include <functional>
#include <string>

#include "problem/Problem.h"
#include "solve/Deadline.h"
#include "solve/Result.h"
#include "solve/StoppingCriterion.h"

namespace missionplan {

/// GA parameters. validate() throws InputError naming the bad field. The
/// member defaults are the default preset (GaParams::defaults()); the rates,
/// elite count, local search iterations and repeats apply to the genome GA
/// (the paper preset, or a fixed genome length) only.
struct GaParams {
    int populationSize = 12;
    /// Genome length G; 0 means the number of distinct sites the mission names.
    int genomeLength = 0;
    double crossoverRate = 0.9;
    double swapMutationRate = 0.3;     ///< per individual: swap two genes
    double replaceMutationRate = 0.3;  ///< per individual: replace a gene by another site
    int eliteCount = 1;
    /// Memetic local search iterations per generation (on the best individual).
    int localSearchIterations = 20;
    /// Graded order for invalid genomes (spec); false = the paper's plain infinity.
    bool gradedFitness = true;
    /// Post-process the final best plan with swap, replace and delete moves.
    bool postProcess = true;
    /// Decode a genome as itself, then repeated twice, then three times.
    int maxRepeats = 3;
    /// The default preset's search (GaPlanSearch): individuals are valid plans
    /// of any length, improved by crossover at task boundaries, ruin and
    /// recreate, and local search. Used only with genomeLength 0 (a fixed
    /// genome length asks for the genome GA); the paper preset sets it false.
    bool planSearch = true;
    /// Plan search: islands run in parallel threads (1 = no threads). The
    /// same seed and thread count give the same plan.
    int threads = 1;
    /// Plan search: generations between migrations of the islands' best plans.
    int migrationInterval = 10;
    /// Plan search: generations without improvement after which an individual
    /// (not the best) is rebuilt from scratch.
    int restartAfter = 30;
    /// Plan search on large missions (LocalSearch::kLargeSites sites or
    /// more): the population when none was given (SolveOptions sets it to
    /// the population given), and the generations without improvement before
    /// a restart. There a child changes a few dozen visits of hundreds, most
    /// children do not improve, and a rebuilt individual needs thousands of
    /// generations to catch up: fewer, longer-lived individuals do better at
    /// the same time (benchmarks/large_quality.py; docs/benchmarks.md).
    int largePopulation = 4;
    int largeRestartAfter = 3000;

    /// The paper's configuration: population 150, plain infinity for invalid genomes.
    static GaParams paper();
    /// The documented default configuration.
    static GaParams defaults();
    /// Number of generations each preset runs when no other criterion is given.
    static int presetGenerations(const std::string& preset);

    void validate() const;
    /// Sites the populations hold: population x genome length (the
    /// mission's distinct sites when automatic) x threads; at most
    /// limits::kMaxGenomeCells.
    std::int64_t genomeCells(const Problem& problem) const;
};

class GeneticAlgorithm {
public:
    GeneticAlgorithm(const Problem& problem, GaParams params);

    /// Runs until `stop` says so (or the callback returns false). `stop`'s
    /// time limit (StoppingCriterion::timeLimit) and `interrupted` are also
    /// checked inside generations, the first population and the
    /// post-processing, so the run returns soon after the limit or the
    /// interrupt with the best plan so far (see Deadline).
    Result run(const StoppingCriterion& stop, std::uint64_t seed, const ProgressCallback& progress = {},
               const InterruptCheck& interrupted = {}) const;

    const GaParams& params() const noexcept { return params_; }

private:
    const Problem* problem_;
    GaParams params_;
};

}  // namespace missionplan
