#pragma once
// Local search on plans (the default preset): 2-opt, or-opt (move a run of 1
// to 3 sites, possibly reversed, also across task boundaries), swap, replace a
// site by another site of the same task, delete a visit, and insert a site
// that shortens a leg (only where the costs break the triangle inequality).
// A move is verified (by the PrefixVerifier, from the segment of its first
// change) only when its cost delta is negative; it is kept when the new plan
// is valid and its trimmed cost is lower.
//
// On large missions (kLargeSites sites or more) the moves look only at
// candidate neighbours (CandidateLists: 2-opt and or-opt create an edge from
// a site to one of its k nearest, as in Johnson and McGeoch's neighbour-list
// 2-opt and 3-opt; a sequential 3-opt move, Lin-Kernighan's search to depth
// 3, two, and on to 5 removed edges past it, LKH's basic move), cost deltas
// come from prefix sums of the plan's legs in O(1), and a queue of sites
// (don't-look bits: a site leaves the queue when no move at it improves, and
// the ends of every kept move go back in) replaces the full passes; after a
// perturbation only the sites whose neighbours changed are queued. A pass
// then costs O(n k) instead of O(n^2), and a perturbed plan's repair
// O(changes k). Small missions keep the full scans (and so their results).

#include <algorithm>
#include <cstdint>
#include <vector>

#include <memory>

#include "common/CostMatrix.h"
#include "mission/Mission.h"
#include "solve/Candidates.h"
#include "solve/Deadline.h"
#include "solve/PrefixVerifier.h"

namespace missionplan {

class LocalSearch {
public:
    /// On large missions `candidates` (built for these costs and the
    /// mission's avoided sites, e.g. by another island's search) is used
    /// instead of building the lists again.
    LocalSearch(const Mission& mission, const CostMatrix& costs,
                std::shared_ptr<const CandidateLists> candidates = nullptr);

    /// Improves a valid, trimmed plan of cost `cost` until no move improves it
    /// (first improvement, scanning on after each kept move). Deterministic.
    /// Returns whether the plan changed. When `deadline` expires it stops
    /// between two moves: the plan is then valid and no worse, but perhaps
    /// not locally optimal.
    bool improve(std::vector<int>& plan, double& cost, Deadline* deadline = nullptr);
    /// The same for a plan made from `reference` (a locally optimal plan) by
    /// a perturbation: on large missions only the sites whose neighbours
    /// differ from those in `reference` are queued at first.
    bool improve(std::vector<int>& plan, double& cost, Deadline* deadline, const std::vector<int>& reference);

    /// Sites from which a mission counts as large (candidate moves).
    static constexpr int kLargeSites = 256;
    /// Candidate neighbours per site on large missions.
    static constexpr int kCandidates = 10;
    /// Whether this search uses the candidate moves (see above).
    bool large() const noexcept { return cand_ != nullptr; }
    /// The candidate lists (large missions only, else nullptr).
    const CandidateLists* candidates() const noexcept { return cand_.get(); }
    const std::shared_ptr<const CandidateLists>& sharedCandidates() const noexcept { return cand_; }

    /// Plans verified so far.
    std::uint64_t evaluations() const noexcept { return evaluations_; }

private:
    double leg(int from, int to) const noexcept { return costs_->leg(from, to); }
    bool better(double delta) const noexcept { return delta < -tolerance_; }
    /// Verifies buf_, which differs from the plan only in positions
    /// [first, last] (and is shifted after them); keeps it when valid and
    /// cheaper (or, for a free move, not dearer).
    /// `permutation`: buf_ reorders the plan's positions [first, last] (2-opt,
    /// or-opt, swap); on large missions such a move inside one segment of a
    /// conjunction of sites (a tour's) is valid with the same completions,
    /// so it is priced and adopted in O(last - first) without a verification.
    bool accept(std::size_t first, long last, bool freeMove = false, bool permutation = false);
    bool keepsCompletions(std::size_t first, std::size_t last) const;
    bool acceptPermutation(std::size_t first, std::size_t last);
    bool deleteAt(std::size_t i);
    bool replaceAt(std::size_t i);
    /// Replaces the visit at i by site s (`out`: the legs into and out of i)
    /// when cheaper and valid.
    bool tryReplace(std::size_t i, int s, double out);
    bool insertAt(std::size_t i);
    /// The segment p[i .. i+len-1] taken out of the plan, for or-opt: its
    /// last position, the site before it (-1: the start), whether a visit
    /// follows, its inner legs forwards and reversed, and the cost saved by
    /// taking it out (its legs in and out, less the leg that closes the gap).
    struct SegmentOut {
        std::size_t last = 0;
        int pp = -1;
        bool hasNext = false;
        double inner = 0.0, innerRev = 0.0, removeGain = 0.0;
    };
    SegmentOut segmentOut(std::size_t i, std::size_t len) const;
    bool orOptAt(std::size_t i);
    bool twoOptAt(std::size_t i);
    bool swapAt(std::size_t i);
    // Large missions: the queue-driven search and its candidate moves.
    bool improveQueued(const std::vector<int>* reference, Deadline* deadline);
    bool movesAtLarge(std::size_t i);
    bool mayDelete(std::size_t i) const;
    bool replaceLarge(std::size_t i);
    bool orOptLarge(std::size_t i);
    bool twoOptLarge(std::size_t i);
    /// Sequential 3-opt (Lin-Kernighan's search to depth 3) from the site at
    /// i: the four pure reconnections of three removed edges (segment
    /// insertion, with either segment reversed, and both reversed in place).
    bool threeOptLarge(std::size_t i);
    /// Tries the pure 3-opt reconnection `type` (0: A C B D, 1: A C' B D,
    /// 2: A C B' D, 3: A B' C' D) of the cuts x < y < z (a cut q lies
    /// between positions q - 1 and q; B = [x, y), C = [y, z)).
    bool tryThreeOpt(std::size_t x, std::size_t y, std::size_t z, int type);
    /// Appends the plan's positions [l, r) to buf_, reversed or not.
    void appendRun(std::size_t l, std::size_t r, bool rev);
    /// Lin-Kernighan's sequential search continued past depth 3, to
    /// kDeepest removed edges (LKH's basic move is a sequential 5-opt one):
    /// deepEnd_[0 .. 2 level) holds the endpoints t1 .. t(2 level) of the
    /// edges removed so far (t(2q - 1), t(2q) the ends of the q-th; the
    /// edges (t2, t3), (t4, t5), ... added), `gain` the removed less the
    /// added cost. From t(2 level) the next edge is the one of greatest
    /// gain (Lin and Kernighan's greedy choice past the first levels); the
    /// move is closed with (t(2 level + 2), t1) and, failing that, searched on.
    bool deepen(int level, double gain);
    /// The move that removes the `k` edges of deepEnd_ and adds (t2, t3),
    /// ..., (t(2k), t1), when that gives a plan (not a plan and a cycle) and
    /// is cheaper and valid.
    bool closeDeep(int k);
    static constexpr int kDeepest = 5;
    std::size_t deepEnd_[2 * kDeepest] = {};
    /// The site at endpoint e of a cut (2 q: the left end of cut q, the
    /// start when q = 0; 2 q + 1: its right end, kNoSite when q = L).
    int endSite(std::size_t e) const noexcept {
        const std::size_t q = e / 2;
        const std::vector<int>& p = *plan_;
        return e % 2 == 0 ? (q == 0 ? -1 : p[q - 1]) : (q < p.size() ? p[q] : kNoSite);
    }
    static constexpr int kNoSite = -4;
    /// The cost of the leg a cut removes (none at the plan's open end).
    double cutLeg(std::size_t q) const noexcept {
        const std::vector<int>& p = *plan_;
        return q < p.size() ? leg(q == 0 ? -1 : p[q - 1], p[q]) : 0.0;
    }
    /// The cheaper direction of an added edge (the start only leaves).
    double addedLeg(int u, int v) const noexcept { return u < 0 ? leg(-1, v) : near(u, v); }
    /// Reverses positions [l, r] (l < r) when that is cheaper and valid.
    bool tryReverse(std::size_t l, std::size_t r);
    /// Moves the run [i, i + len) to gap g of the plan without it (between
    /// its positions g - 1 and g), reversed or not, when cheaper and valid.
    bool tryRunMove(std::size_t i, std::size_t len, std::size_t g, bool rev, double removeGain, double inner,
                    double innerRev);
    void buildRunMove(std::size_t i, std::size_t len, std::size_t g, bool rev);
    double forward(std::size_t l, std::size_t r) const noexcept { return fwd_[r] - fwd_[l]; }
    double backward(std::size_t l, std::size_t r) const noexcept { return rev_[r] - rev_[l]; }
    double near(int a, int b) const noexcept { return std::min(costs_->at(a, b), costs_->at(b, a)); }
    void pend(int site) noexcept {
        if (site >= 0 && pending_ < kPending) pend_[pending_++] = site;
    }
    void push(int site);
    static constexpr int kPending = 2 * kDeepest;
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
    std::vector<int> via_;  // (n + 1) x n x kVias, -2 = not computed (small missions)
    int viaScratch_[kVias] = {};
    // Large missions.
    std::shared_ptr<const CandidateLists> cand_;
    std::vector<int> posHead_, posNext_;  // positions of each site: first, then a chain
    std::vector<int> count_;              // visits to each site
    // Tasks that are conjunctions of groups (an AND of sites and of ORs of
    // sites, each site in one group: a tour's, a GTSP's): per task, the first
    // group id of its local atoms' groups, or -1; per local atom its group.
    std::vector<int> groupBase_;
    std::vector<std::vector<int>> groupOf_;       // per task, per local atom: global group id
    std::vector<std::vector<int>> groupMembers_;  // per global group id: its sites (not avoided)
    std::vector<int> groupVisits_;                // per global group id: visits in its task's segment
    void findGroups();
    int groupOfSite(int t, int site) const noexcept {
        const int li = mission_->localAtom(t, site);
        return li < 0 ? -1 : groupOf_[static_cast<std::size_t>(t)][static_cast<std::size_t>(li)];
    }
    bool replaceInGroup(std::size_t i, int group);
    /// The group's only visit, at i, taken out and another site of the group
    /// put in next to one of that site's candidates elsewhere (GLNS's removal
    /// and reinsertion of a cluster with its best node, among the
    /// candidates); `removeGain`: the cost saved by taking i out. Verified.
    bool relocateInGroup(std::size_t i, int group, double removeGain);
    std::vector<double> fwd_, rev_;  // prefix sums of the legs, forwards and backwards
    std::vector<int> queue_;         // sites to look at (a ring of capacity n)
    std::size_t queueHead_ = 0, queueSize_ = 0;
    std::vector<std::uint8_t> queued_;
    std::vector<int> refPred_, refSucc_;  // the reference plan's neighbours (-3: several)
    int pend_[kPending] = {};
    int pending_ = 0;
    std::uint64_t evaluations_ = 0;
};

}  // namespace missionplan
