#pragma once
// Greedy cheapest insertion for the default preset: completes a partial plan
// task by task, inserting for the first unfinished task the site that helps it
// most cheaply, until the plan is valid. Builds plans from nothing (the
// initial population) and rebuilds them after a ruin (large-neighbourhood
// search).

#include <cstdint>
#include <vector>

#include "common/CostMatrix.h"
#include "mission/Mission.h"
#include "mission/TaskCircuit.h"
#include "solve/Candidates.h"
#include "solve/Deadline.h"
#include "solve/Rng.h"

namespace missionplan {

class Construction {
public:
    Construction(const Mission& mission, const CostMatrix& costs);

    /// Makes `plan` valid by insertions (and, when a negation has made the
    /// first unfinished task impossible on the rest of the plan, by cutting the
    /// plan there), then trims it. `owner[i]` is the task position i worked for
    /// before the ruin (same length as plan, kept in step); a site for task t
    /// is inserted only where the plan still works for tasks up to t, so the
    /// structure of later tasks survives. `noise` >= 0 randomises the choice
    /// (0: always the cheapest insertion). Returns whether the plan is valid;
    /// `insertions` counts the sites inserted. When `deadline` expires the
    /// repair stops and returns false, the plan left unfinished.
    bool repair(std::vector<int>& plan, std::vector<int>& owner, Rng& rng, double noise, Deadline* deadline = nullptr);

    /// A plan built from nothing.
    bool build(std::vector<int>& plan, Rng& rng, double noise, Deadline* deadline = nullptr);

    /// A plan built from nothing fast: each site for the first unfinished
    /// task goes at the end of its segment (the nearest neighbour of the last
    /// visit, for a tour), so a round costs one pass over the task's sites
    /// instead of one per position. A first valid plan in milliseconds on
    /// thousands of sites, for a run that has to stop before the first
    /// cheapest-insertion plan is finished.
    bool buildFast(std::vector<int>& plan);

    /// Task of each position of a valid or partial plan (the task whose
    /// segment holds it; positions after the last completed task belong to
    /// the first unfinished one).
    void owners(const std::vector<int>& plan, std::vector<int>& owner);

    std::uint64_t insertions() const noexcept { return insertions_; }

    /// On large missions: a site is tried only at the segment's ends and
    /// next to its candidate neighbours (not at every position), so an
    /// insertion costs O(k) per site instead of O(plan length). The lists
    /// must outlive this object; nullptr (the default) tries every position.
    void useCandidates(const CandidateLists* candidates) noexcept { cand_ = candidates; }

private:
    /// Reads the plan; returns the first unfinished task (numTasks() when
    /// valid, after trimming), with `segmentStart_` and circuit_ left on its
    /// segment. Removes visits to avoided sites on the way.
    int scan(std::vector<int>& plan, std::vector<int>& owner);
    bool stillPossible(int t, int extraAtom) const;
    bool insert(std::vector<int>& plan, std::vector<int>& owner, Rng* rng, double noise, Deadline* deadline);

    const Mission* mission_;
    const CostMatrix* costs_;
    TaskCircuit circuit_;
    std::vector<std::uint8_t> monotone_;  // per task: no negation
    std::vector<std::vector<std::uint8_t>> forcedFalse_;
    std::size_t segmentStart_ = 0;
    std::uint64_t insertions_ = 0;
    mutable std::vector<std::uint8_t> seenScratch_;
    const CandidateLists* cand_ = nullptr;
    std::vector<int> posOf_;  // a position of each site, -1 if none (with cand_)
    std::vector<int> open_;   // the task's atoms not yet seen (with cand_)
};

}  // namespace missionplan
