#pragma once
// Private to the exact solver: an admissible lower bound on the cost still to
// pay from a product state (residual r of task t, robot at `last`), which
// turns the Dijkstra into A*.
//
// Distances. The search moves along the matrix's legs, including detours
// through sites that change nothing (DetourTable.h), so the bound is computed
// on d, the shortest-path closure of the legs over the non-avoided sites
// (the matrix itself when it has no detour worth taking, i.e. when it obeys
// the triangle inequality): whatever the search does between two visits
// costs at least d between them. w(a, b) = min(d(a, b), d(b, a)) is used
// where the direction is not known.
//
// The bound is the largest of several lower bounds (each admissible, so the
// largest is too), built from these parts:
//
// 1. Trees (the first bound): h = max(entry + tree, reach) + link + later,
// where
// - the residual's necessary clauses C_1..C_m (ResidualModel::necessary: every
//   completion of the task visits a site of each) are each hit at a first
//   site q_i, all in the rest of the current segment. The path from `last`
//   through the q_i costs at least d(last, first q) plus a path through the
//   q_i, which is a spanning tree over the clauses when the distance between
//   two clauses is the least w between their sites (q_i shared by two
//   clauses: distance 0). So it costs at least entry = min over the clauses'
//   sites of d(last, q) plus tree = the minimum spanning tree over the clauses
//   with those distances, and at least reach = max over clauses of min over
//   its sites of d(last, q);
// - the next task's segment begins where the current task is completed, at a
//   site e whose visit changes r (ResidualModel::Necessary::changing), and
//   visits a site of each of the next task's first-residual clauses: at least
//   link = min over e and those sites q of d(e, q), plus that task's tree;
// - every later task likewise: its tree, plus the least d from any of the
//   previous task's atoms (where that one is completed) to its clauses.
// The segments of a plan are disjoint stretches of it (the visit completing
// a task does not count for the next), so these parts add up.
//
// Copies. A clause that lies in an `atleast(k, ...)` gate over distinct
// atoms, with only ANDs above it (the task needs the gate), must be hit at
// k - (the gate's non-avoided sites outside the clause) distinct sites
// (visitsNeeded: at most that many of its other sites can have been seen).
// It is stored as that many copies, and two copies are at least the least w
// between two distinct sites of the clause apart.
//
// 2. Degree (per task, the larger of it and the tree part): every hit has
// a leg in and, but for the task's last, a leg out, to other hits of the
// task (the first hit's in from `last`, or for a later task from where the
// task before it was completed: a site whose visit changes that one's first
// residual; its own part ends at its last hit, no later). Halving each leg
// between its two hits, a task's legs cost at least half the sum over its
// disjoint clauses (keepDisjoint) of the cheapest way in and out of each
// through one site: m1 + m2, the two least w from that
// site to other clauses (for a clause's copies, the r-th copy the r-th least
// over its sites), with the first hit's leg in counted whole and the last
// hit's leg out dropped (pathLegs: the best first and distinct last clause).
// Here the cheapest way into an either-group and out again goes through one
// of its sites, not the nearest site to each neighbour.
//
// 3. Exact tasks: each task after the first whose residuals are few
// (ResidualModel::residualBound <= kTaskResiduals) is solved exactly, last
// task first, by dynamic programming over its residuals (they form a DAG: a
// step sees one more atom): the cost to go after a step's visit at q into
// residual r' is min over r''s steps (q', r'') of d(q, q') + their cost,
// and a step that completes the task costs the bound after it (exitCost:
// the next task's first residual, with the robot at q: exact again where
// that task was solved). Over d this relaxes the product graph's moves, so
// it is a lower bound (the optimum on a metric matrix). For any residual r,
// the tail is also at least the least over the sites e whose visit changes
// r of exitCost(e) (the visit completing the task is one of them).
//
// 4. Patterns: each task not solved (the first always) keeps up to
// kPatternGroups of its first residual's disjoint clauses (the most
// isolated: largest m1 + m2), one per set of copies, and visits them in the
// best order, by dynamic programming over their subsets and the site last
// visited, then pays d to a site e where the task can be completed and the
// bound after it. A residual must still visit the groups in which one of
// its necessary clauses lies; visiting only those (in any order) costs no
// more than a completion, so the pattern's value is a lower bound.
//
// h is admissible (never above the true cost to go) and 0 at the goal. It
// is not always consistent (a visit may leave a residual whose clauses this
// conservative analysis sees fewer of), so the search re-opens a settled
// state reached more cheaply: A* with an admissible bound and re-opening
// still settles the goal at the optimum. h is scaled by (1 - 1e-9) so that
// rounding in its sums can never put it above a plan's cost computed in
// another order; values kept as floats are rounded down. Where no completion
// is left (an infinite exact or pattern value) the finite parts are used.
//
// The tree is strengthened as in Held and Karp's 1-trees: for any numbers
// pi_i on the clauses, a path from `last` through clause sites c_1 .. c_m
// (first hits, in time order; D the clause distance above) costs
//   d(last, c_1) + sum D(c_j, c_j+1)
//     = [d(last, c_1) + pi_1] + sum [D(c_j, c_j+1) + pi_j + pi_j+1] - 2 sum pi + pi_m
//     >= min_i (d(last, C_i) + pi_i) + MST_pi - 2 sum pi + min_i pi_i,
// MST_pi being the spanning tree under the weights D + pi_i + pi_j (the
// clause path is a spanning tree; its ends have one edge, the others two).
// This holds for every pi, so pi is chosen once per residual by a short,
// deterministic subgradient ascent (on the path with free ends: pushing up
// clauses with more than two tree edges) and the larger of the two bounds
// is used. A later task's tree is bounded the same way with free ends:
// MST_pi - 2 sum pi + 2 min pi.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <vector>

#include "common/CostMatrix.h"
#include "mission/Mission.h"
#include "solve/ResidualModel.h"

namespace missionplan::detail {

/// Which parts of the bound LowerBound uses (all by default; the others are
/// for tests and measurements).
struct BoundParts {
    bool degree = true;      ///< the degree bound next to the trees
    bool exactTasks = true;  ///< small tasks solved exactly over their residuals
    bool patterns = true;    ///< the others bounded by a few of their clauses visited exactly
};

class LowerBound {
public:
    /// `moves`: the non-avoided sites; `metric`: the detour table is empty
    /// (then d is the matrix). Otherwise the closure costs O(n^3): `expired`
    /// is asked after each intermediate site, and when it says stop the
    /// bound is incomplete (complete() false; not to be used).
    LowerBound(const CostMatrix& costs, const std::vector<int>& moves, bool metric, ResidualModel& model,
               const std::function<bool()>& expired = {}, BoundParts parts = {});

    bool complete() const noexcept { return complete_; }

    /// The bound for residual r (not kGoal) with the robot at `last` (-1 =
    /// the start). Computed per residual on first use and cached.
    double operator()(std::uint32_t r, int last);

    std::size_t bytes() const noexcept;
    /// Work done so far, in units of about one distance looked up, so the
    /// search can read the clock often enough when bounds are costly.
    std::uint64_t work() const noexcept { return work_; }

private:
    double d(int from, int to) const noexcept {
        return dist_.empty() ? costs_->leg(from, to)
                             : dist_[static_cast<std::size_t>(from + 1) * stride_ + static_cast<std::size_t>(to)];
    }
    double w(int a, int b) const noexcept { return std::min(d(a, b), d(b, a)); }
    // The minimum spanning tree over the clauses [begin, end) of clauses_
    // (`tree`), and with the best penalties the ascent found (stored in pi_
    // for those clauses): `base` = MST_pi - 2 sum pi + min pi (a path from a
    // given start) and `free` = MST_pi - 2 sum pi + 2 min pi (free ends).
    struct Trees {
        double tree = 0.0, base = 0.0, free = 0.0;
    };
    // `first`: the clauses of task `task`'s first residual.
    Trees trees(std::uint32_t begin, std::uint32_t end, int task, bool first);
    // Least d from any of `from` to any site of the clauses [begin, end).
    double link(const std::vector<int>& from, std::uint32_t begin, std::uint32_t end) const;
    // Appends the clauses of `n` (of task `task`) to clauses_, each as many
    // times as it needs distinct visits (visitsNeeded); returns their range.
    std::pair<std::uint32_t, std::uint32_t> store(const ResidualModel::Necessary& n, int task);
    // The gates of each task that count distinct visits (countGates).
    void countGates(const Mission& mission);
    // How many distinct sites of the clause [first, last) (sorted sites of
    // task `task`) every completion visits: at least 1.
    int visitsNeeded(int task, const int* first, const int* last) const;

    struct Cached {
        double tree = 0.0;
        double base = 0.0;
        double tail = 0.0;  // link + later
        std::uint32_t begin = 0, end = 0;
        bool ready = false;
        bool degree = false;        // the degree bound applies (kept clauses, sites' parts filled)
        std::ptrdiff_t kept = 0;    // its kept clauses' parts in bothOf_, finalOf_ from here
        std::uint32_t pattern = 0;  // the groups of its task's pattern still to visit
        int task = 0;
    };
    // Keeps (keep_) a family of pairwise disjoint clauses of [begin, end),
    // taking a clause's copies together.
    void keepDisjoint(std::uint32_t begin, std::uint32_t end);
    // For each site of a kept clause of [begin, end): the two least w to
    // other kept clauses (each clause's least), in m1_, m2_ (from clause_[begin]).
    void neighbours(std::uint32_t begin, std::uint32_t end);
    // Least w from q to any of `to` (infinity when empty).
    double nearest(int q, const std::vector<int>& to) const;
    // The degree bound's part of a task's kept clauses [begin, end) (0 when
    // unknown): the legs from where the task before was completed (one of
    // `pred`) to the first hit and between the hits.
    double degreeOf(std::uint32_t begin, std::uint32_t end, const std::vector<int>& pred);
    // Twice a path's legs from its clauses' parts: `both` (two legs to other
    // hits), `first` (the first hit's), `final` (the last hit's); `single`
    // when there is one clause. Infinity when unknown.
    static double pathLegs(const std::vector<double>& both, const std::vector<double>& first,
                           const std::vector<double>& final, double single);
    // The bound after task `task` is completed at `site` (the next task's
    // first residual there), cached per task and site.
    double exitCost(int task, int site);
    // Solves task t exactly: the least cost to go of each of its residuals'
    // steps (exact_), when it has few enough residuals and the work fits
    // `budget` (which it then uses up). False when not solved.
    bool solveTask(int t, const std::function<bool()>& expired, std::uint64_t& budget);
    // The pattern bound of task t: up to kPatternGroups disjoint clauses of
    // its first residual, visited in the best order (dynamic programming
    // over the subsets), then the completion at a site of `completing` and
    // the bound after it. Its work comes out of `budget`.
    void buildPattern(int t, const std::vector<int>& completing, const std::function<bool()>& expired,
                      std::uint64_t& budget);
    // The groups of task t's pattern that residual r (necessary clauses n)
    // must still visit: those a clause of n lies in.
    std::uint32_t patternMask(int t, const ResidualModel::Necessary& n) const;
    double patternValue(int t, std::uint32_t mask, int last) const;
    std::size_t patternBytes() const noexcept;  // patterns_ and exit_
    // Fills slot's degree parts and the per-site values of its kept clauses.
    void degreeSites(Cached& slot);

    const CostMatrix* costs_;
    ResidualModel* model_;
    std::vector<double> dist_;  // (n + 1) x n closure, row 0 the start; empty when metric
    std::size_t stride_ = 0;
    bool complete_ = true;
    // Per task: the first residual's clauses and tree, the sum of the later
    // tasks' parts, and the atoms where the task can be completed.
    struct TaskPart {
        std::uint32_t begin = 0, end = 0;
        double tree = 0.0;
        double later = 0.0;   // the part of every nontrivial task after the next one
        double degree = 0.0;  // the degree bound's part of this task (legs into it and within)
    };
    std::vector<TaskPart> tasks_;
    std::vector<int> sites_;             // clause sites
    std::vector<std::uint32_t> clause_;  // clause i is sites_[clause_[i] .. clause_[i + 1])
    std::vector<std::uint32_t> group_;   // per clause, its first copy (copies need distinct sites)
    // Per task, the gates that count distinct visits: not negated, over
    // distinct atoms only, threshold >= 2, every gate above an AND.
    struct CountGate {
        int threshold = 0;
        std::vector<int> sites;  // its non-avoided atoms' sites, sorted
    };
    struct TaskCounts {
        std::vector<CountGate> gates;
        std::vector<std::pair<int, int>> bySite;  // (site, gate), sorted
    };
    std::vector<TaskCounts> counts_;
    std::vector<double> pi_;  // per clause, its penalty
    // Per task, the penalties its first residual's clauses got (by sites).
    std::vector<std::map<std::vector<int>, double>> learned_;
    // Scratch for trees().
    std::vector<double> between_, key_, penalty_, bestPi_;
    std::vector<int> parent_, degree_;
    std::vector<char> in_;
    std::vector<Cached> cache_;  // per residual id
    bool useDegree_ = true;      // the degree bound is used
    // Tasks solved exactly: per residual id, its steps' range + 1 in
    // exactSite_ / exactCost_ (0: not solved), and per task and site the
    // bound after completing it there (exitCost; -1: not yet computed).
    std::vector<std::pair<std::uint32_t, std::uint32_t>> exact_;
    std::vector<int> exactSite_;
    std::vector<double> exactCost_;
    std::vector<std::vector<double>> exit_;
    // Per task, its pattern bound (groups == 0: none).
    struct Pattern {
        int groups = 0;
        std::vector<int> sites;                   // the groups' sites, group by group
        std::vector<int> groupOf;                 // per site (index in sites), its group
        std::vector<std::pair<int, int>> bySite;  // (site, index in sites), sorted
        std::vector<float> value;                 // (1 << groups) x sites
    };
    std::vector<Pattern> patterns_;
    std::vector<char> keep_;  // per clause
    std::vector<std::uint32_t> used_;
    std::uint32_t round_ = 0;
    std::vector<double> m1_, m2_;           // scratch for neighbours()
    std::vector<float> m1Site_;             // per clause site of a residual: m1
    std::vector<double> bothOf_, finalOf_;  // per kept clause of a residual: m1 + m2 (inner hit), m1 (last)
    std::vector<double> first_, both_, final_, members_;  // scratch
    std::uint64_t work_ = 0;
};

}  // namespace missionplan::detail
