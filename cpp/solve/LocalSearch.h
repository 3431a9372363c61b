#pragma once
// Local search on plans (the default preset): 2-opt, or-opt (move a run of 1
// to 3 sites, possibly reversed, also across task boundaries), swap, replace a
// site by another site of the same task, delete a visit, and insert a site
// that shortens a leg (only where the costs break the triangle inequality).
// A move is verified (by the PrefixVerifier, from the segment of its first
// change) only when its cost delta is negative; it is kept when the new plan
// is valid and its trimmed cost is lower.

#include <cstdint>
#include <vector>

#include "common/CostMatrix.h"
#include "mission/Mission.h"
#include "solve/Deadline.h"
#include "solve/PrefixVerifier.h"

namespace missionplan {

class LocalSearch {
public:
    LocalSearch(const Mission& mission, const CostMatrix& costs);

    /// Improves a valid, trimmed plan of cost `cost` until no move improves it
    /// (first improvement, scanning on after each kept move). Deterministic.
    /// Returns whether the plan changed. When `deadline` expires it stops
    /// between two moves: the plan is then valid and no worse, but perhaps
    /// not locally optimal.
    bool improve(std::vector<int>& plan, double& cost, Deadline* deadline = nullptr);

    /// Plans verified so far.
    std::uint64_t evaluations() const noexcept { return evaluations_; }

private:
    double leg(int from, int to) const noexcept { return costs_->leg(from, to); }
    bool better(double delta) const noexcept { return delta < -tolerance_; }
    /// Verifies buf_, which differs from the plan only in positions
    /// [first, last] (and is shifted after them); keeps it when valid and
    /// cheaper (or, for a free move, not dearer).
    bool accept(std::size_t first, long last, bool freeMove = false);
    bool deleteAt(std::size_t i);
    bool replaceAt(std::size_t i);
    bool insertAt(std::size_t i);
    bool orOptAt(std::size_t i);
    bool twoOptAt(std::size_t i);
    bool swapAt(std::size_t i);
    /// The (up to kVias) best sites to visit between `from` and `to` where
    /// that is cheaper than the direct leg, -1 terminated (cached; only for
    /// costs without the triangle inequality).
    const int* vias(int from, int to);
    static constexpr int kVias = 4;
    void markSegments();

    const Mission* mission_;
    const CostMatrix* costs_;
    PrefixVerifier prefix_;
    std::vector<int>* plan_ = nullptr;
    double cost_ = 0.0;
    double tolerance_ = 0.0;
    std::vector<int> buf_;
    std::vector<int> owner_;                      // task of each position
    std::vector<std::vector<int>> alternatives_;  // per task: its sites (not avoided)
    std::vector<std::uint8_t> inSegment_;         // tasks x sites: the site occurs in the task's segment
    std::vector<std::size_t> marked_;             // entries of inSegment_ set
    bool metric_ = true;
    std::vector<int> via_;  // (n + 1) x n x kVias, -2 = not computed
    std::uint64_t evaluations_ = 0;
};

}  // namespace missionplan
