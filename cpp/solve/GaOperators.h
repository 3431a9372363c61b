#pragma once
// The genetic algorithm's building blocks as free functions, so each can be
// tested on its own (as PyVRP exposes its crossover and search operators).
// Every stochastic operator takes the run's Rng explicitly; nothing here keeps
// state between calls, so concurrent runs never share anything.

#include <cstddef>
#include <limits>
#include <vector>

#include "mission/Verifier.h"
#include "solve/Deadline.h"
#include "solve/Rng.h"

namespace missionplan {

/// How good a genome is (spec: "Genome decoding").
struct GaFitness {
    bool valid = false;
    /// Tasks completed by the decoding used (all of them when valid).
    int tasksCompleted = 0;
    /// Valid: the trimmed cost of the first valid decoding. Invalid:
    /// Verification::cost at the largest repeat count tried.
    double cost = std::numeric_limits<double>::infinity();
    /// Repeat count of the decoding (1..maxRepeats); for invalid genomes, the
    /// largest one that was needed to know the outcome.
    int repeats = 1;
    /// Valid: the trimmed plan's length (may exceed the genome length).
    std::size_t length = 0;
};

/// Strict order of the spec: valid before invalid; valid by lower cost.
/// Invalid, graded: more tasks completed, then lower cost. Invalid, plain
/// (the paper): all invalid genomes are equal (cost infinity).
bool fitterThan(const GaFitness& a, const GaFitness& b, bool graded) noexcept;

/// Decodes genome[0..len) as itself, then repeated twice, ..., up to
/// `maxRepeats` times, and returns the fitness of the first valid decoding.
/// `scratch` is reused between calls (no allocation once warm).
GaFitness evaluateGenome(Verifier& verifier, const int* genome, std::size_t len, int maxRepeats, Verification& scratch);

/// Writes the decoded plan of a valid fitness (genome repeated, then trimmed
/// to fit.length) into `plan`.
void decodedPlan(const int* genome, std::size_t len, const GaFitness& fit, std::vector<int>& plan);

/// Linear ranking weights for selection: the population sorted by
/// fitterThan, the best gets weight n, the next n-1, ..., the worst 1; tied
/// individuals (e.g. all invalid ones under the paper's plain infinity) share
/// the average of their ranks' weights. Ranks, unlike raw costs, are
/// meaningful with infinite costs and with the graded order. `order` receives
/// the indices from best to worst (stable, so ties keep population order).
void rankWeights(const std::vector<GaFitness>& fitness, bool graded, std::vector<double>& weights,
                 std::vector<int>& order);

/// Stochastic universal sampling: `count` equally spaced pointers over the
/// cumulative weights, from one random offset. Each index i is picked
/// floor or ceil of count * w_i / sum(w) times. Weights must be >= 0 with a
/// positive sum (otherwise every index is equally likely). `picked` receives
/// indices in ascending order.
void stochasticUniversalSampling(const std::vector<double>& weights, std::size_t count, Rng& rng,
                                 std::vector<int>& picked);

/// One-point crossover at the middle h = len / 2: childA = a[0..h) + b[h..len),
/// childB = b[0..h) + a[h..len).
void crossoverMiddle(const int* a, const int* b, std::size_t len, int* childA, int* childB) noexcept;

/// Swaps two genes at distinct random positions (no-op when len < 2).
void swapMutation(int* genome, std::size_t len, Rng& rng) noexcept;

/// Replaces the gene at a random position by a different site of `alphabet`
/// (uniform among the others; no-op when the alphabet has one site).
void replaceMutation(int* genome, std::size_t len, const std::vector<int>& alphabet, Rng& rng) noexcept;

/// Fills genome[0..len) with a shuffle of `alphabet` without repetition,
/// truncated to len; when len exceeds the alphabet, the rest is uniformly random.
void shuffledGenome(int* genome, std::size_t len, const std::vector<int>& alphabet, Rng& rng,
                    std::vector<int>& scratch);

/// Fills genome[0..len) with sites drawn uniformly from `alphabet`, with repetition.
void randomGenome(int* genome, std::size_t len, const std::vector<int>& alphabet, Rng& rng) noexcept;

/// Initial population of `count` genomes of length len, stored row after row in
/// `genomes` (count * len): the first (count + 1) / 2 from shuffledGenome, the
/// rest from randomGenome.
void initialPopulation(std::size_t count, std::size_t len, const std::vector<int>& alphabet, Rng& rng,
                       std::vector<int>& genomes);

/// Post-processing of a valid trimmed plan (GaPostProcess.cpp): delete, swap
/// and replace moves (replace by any site of `alphabet`), first improvement,
/// scanned in a fixed order until no move improves the plan. A move is kept
/// only when the new plan is valid and its trimmed cost is lower; the plan is
/// then trimmed again. Moves that lower the untrimmed cost are verified
/// first; when none is left, one exact pass verifies every other move that
/// could still improve (by finishing the mission earlier). Deterministic (no
/// randomness). `plan` must be valid and trimmed on entry; `cost` is its
/// cost and is updated. Returns the number of plans verified. When
/// `deadline` expires it stops between two moves (the plan stays valid).
/// `exactPhase` false skips the exact pass: it verifies O(n^2) moves of
/// O(n) each (8 s on a 1,002-site tour, minutes on 2,392) and on large
/// missions the local search's deletes have looked at early finishes already.
std::size_t postProcessPlan(Verifier& verifier, const std::vector<int>& alphabet, std::vector<int>& plan, double& cost,
                            Deadline* deadline = nullptr, bool exactPhase = true);

}  // namespace missionplan
