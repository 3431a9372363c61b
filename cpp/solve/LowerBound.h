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
// The bound, h = max(entry + tree, reach) + link + later, where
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
// a task does not count for the next), so these parts add up. Each part is
// a lower bound, hence h is admissible (never above the true cost to go),
// and it is 0 at the goal. It is not always consistent (a visit may leave a
// residual whose clauses this conservative analysis sees fewer of), so the
// search re-opens a settled state reached more cheaply: A* with an
// admissible bound and re-opening still settles the goal at the optimum.
// h is scaled by (1 - 1e-9) so that rounding in its sums can never put it
// above a plan's cost computed in another order.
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
#include "solve/ResidualModel.h"

namespace missionplan::detail {

class LowerBound {
public:
    /// `moves`: the non-avoided sites; `metric`: the detour table is empty
    /// (then d is the matrix). Otherwise the closure costs O(n^3): `expired`
    /// is asked after each intermediate site, and when it says stop the
    /// bound is incomplete (complete() false; not to be used).
    LowerBound(const CostMatrix& costs, const std::vector<int>& moves, bool metric, ResidualModel& model,
               const std::function<bool()>& expired = {});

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
    // Appends the clauses of `n` to clauses_; returns their range.
    std::pair<std::uint32_t, std::uint32_t> store(const ResidualModel::Necessary& n);

    struct Cached {
        double tree = 0.0;
        double base = 0.0;
        double tail = 0.0;  // link + later
        std::uint32_t begin = 0, end = 0;
        bool ready = false;
    };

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
        double later = 0.0;  // tree and link of every nontrivial task after the next one
    };
    std::vector<TaskPart> tasks_;
    std::vector<int> sites_;             // clause sites
    std::vector<std::uint32_t> clause_;  // clause i is sites_[clause_[i] .. clause_[i + 1])
    std::vector<double> pi_;             // per clause, its penalty
    // Per task, the penalties its first residual's clauses got (by sites).
    std::vector<std::map<std::vector<int>, double>> learned_;
    // Scratch for trees().
    std::vector<double> between_, key_, penalty_, bestPi_;
    std::vector<int> parent_, degree_;
    std::vector<char> in_;
    std::vector<Cached> cache_;  // per residual id
    std::uint64_t work_ = 0;
};

}  // namespace missionplan::detail
