#pragma once
// Private to the exact solver: the visits that can pay off without changing
// any task. A visit to q from p that changes no residual only moves the robot;
// it can be part of an optimal plan only if some leg q -> r is then cheaper
// than going p -> r directly (a matrix that breaks the triangle inequality,
// for example through an unnamed hub or TSPLIB's rounded distances). Any
// other such visit can be dropped from a plan without raising its cost, so an
// optimal plan exists that uses only the detours listed here. On a metric
// matrix the table is empty and the search moves only to sites that change
// the current task's residual.

#include <cstddef>
#include <functional>
#include <vector>

#include "common/CostMatrix.h"

namespace missionplan::detail {

class DetourTable {
public:
    /// `moves` are the sites the robot may visit (the non-avoided ones).
    /// Building costs O(n^3) (seconds on 1,500 sites): `expired`, when
    /// given, is asked after each row, and when it says stop the table is
    /// left incomplete (complete() false; not to be used).
    DetourTable(const CostMatrix& costs, const std::vector<int>& moves, const std::function<bool()>& expired = {}) {
        const int n = costs.numSites();
        start_.assign(static_cast<std::size_t>(n) + 2, 0);
        std::vector<double> from(moves.size());
        std::vector<char> anySite(static_cast<std::size_t>(n), 0);
        for (int p = -1; p < n; ++p) {
            if (expired && expired()) {
                complete_ = false;
                return;
            }
            for (std::size_t j = 0; j < moves.size(); ++j) from[j] = costs.leg(p, moves[j]);
            for (int q : moves) {
                if (q == p) continue;
                const double pq = costs.leg(p, q);
                const double* row = costs.costs().data() + static_cast<std::size_t>(q) * static_cast<std::size_t>(n);
                bool pays = false;
                for (std::size_t j = 0; j < moves.size(); ++j)
                    pays |= pq + row[static_cast<std::size_t>(moves[j])] < from[j];
                if (pays) {
                    sites_.push_back(q);
                    anySite[static_cast<std::size_t>(q)] = 1;
                }
            }
            start_[static_cast<std::size_t>(p) + 2] = sites_.size();
        }
        for (char c : anySite) distinct_ += c != 0;
    }

    /// The detours worth taking from position p (-1 = the start).
    const int* begin(int p) const noexcept { return sites_.data() + start_[static_cast<std::size_t>(p) + 1]; }
    const int* end(int p) const noexcept { return sites_.data() + start_[static_cast<std::size_t>(p) + 2]; }
    /// Whether every row was built (see the constructor).
    bool complete() const noexcept { return complete_; }
    /// Pairs (p, q) listed, and distinct sites q among them.
    std::size_t size() const noexcept { return sites_.size(); }
    std::size_t distinctSites() const noexcept { return distinct_; }
    std::size_t bytes() const noexcept {
        return sites_.capacity() * sizeof(int) + start_.capacity() * sizeof(std::size_t);
    }

private:
    std::vector<int> sites_;
    std::vector<std::size_t> start_;  // sites of p are [start_[p + 1], start_[p + 2])
    std::size_t distinct_ = 0;
    bool complete_ = true;
};

}  // namespace missionplan::detail
