#pragma once
// The default preset's search (one island): a small population of valid,
// locally optimal plans of any length. Each generation, every individual
// produces one child: a crossover with another individual at task boundaries
// (missions of several tasks), then a ruin and greedy recreate
// (large-neighbourhood search), then local search; the child replaces its
// parent when it is at least as good (now and then when slightly worse).
// Individuals that stop improving are rebuilt from scratch (restarts keep the
// population diverse).

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "mission/Verifier.h"
#include "problem/Problem.h"
#include "solve/Construction.h"
#include "solve/LocalSearch.h"
#include "solve/Rng.h"

namespace missionplan {

struct GaParams;

/// A plan with its verification.
struct PlanIndividual {
    std::vector<int> plan;  ///< trimmed when valid
    bool valid = false;
    double cost = std::numeric_limits<double>::infinity();
    int tasksCompleted = 0;
    int stale = 0;  ///< generations without improvement
};

class GaPlanSearch {
public:
    /// `candidates`: another island's candidate lists (large missions), or
    /// nullptr to build them.
    GaPlanSearch(const Problem& problem, const GaParams& params, std::uint64_t seed,
                 std::shared_ptr<const CandidateLists> candidates = nullptr);
    const LocalSearch& localSearch() const noexcept { return localSearch_; }

    /// Counts the island's work on `deadline` (which outlives the island's
    /// use of it); when it expires, initialise() and generation() return
    /// early with the best plan so far. An active deadline also makes
    /// initialise() build a fast plan first (Construction::buildFast), which
    /// is the island's best only if the run stops before its first
    /// individual is finished; otherwise the run is the same as without.
    void setDeadline(Deadline* deadline) noexcept { deadline_ = deadline; }

    void initialise();
    /// One generation; returns whether the island's best improved.
    bool generation();
    /// Replaces the worst individual by `plan` (a migrant) unless the
    /// population holds it already.
    void immigrate(const PlanIndividual& migrant);

    const PlanIndividual& best() const noexcept { return best_; }
    int validCount() const;
    /// Seconds (on the deadline's clock) at which the island first held a
    /// valid plan; negative before that, or without a deadline.
    double firstValidS() const noexcept { return firstValid_; }
    std::uint64_t evaluations() const noexcept {
        return evaluations_ + localSearch_.evaluations() + construction_.insertions() - uncounted_;
    }

private:
    static constexpr std::size_t kBridgeWindow = 50;
    static constexpr std::size_t kLargeRuin = 30;
    /// Fills in validity, cost and tasks completed (trimming a valid plan).
    void evaluate(PlanIndividual& ind);
    void build(PlanIndividual& ind, double noise);
    void crossover(const PlanIndividual& a, const PlanIndividual& b, std::vector<int>& child);
    void ruinAndRecreate(std::vector<int>& plan);
    bool doubleBridge(std::vector<int>& plan);
    std::size_t tournament(std::size_t not_);
    bool updateBest();
    bool expired() const noexcept { return deadline_ && deadline_->expired(); }
    void noteValid();

    const Problem* problem_;
    const GaParams* params_;
    Rng rng_;
    Verifier verifier_;
    Verification check_;
    Construction construction_;
    LocalSearch localSearch_;
    std::vector<PlanIndividual> pop_;
    PlanIndividual best_;
    PlanIndividual child_;
    std::vector<int> owner_, order_;
    std::vector<double> key_;
    std::vector<std::uint8_t> removed_;
    Deadline* deadline_ = nullptr;
    double firstValid_ = -1.0;
    int segmentTasks_ = 0;  // tasks that need a visit
    std::uint64_t evaluations_ = 0;
    std::uint64_t uncounted_ = 0;  // the fast plan's local search
};

}  // namespace missionplan
