#pragma once
// Candidate neighbour lists for the search on large missions: for the start
// and every site, its k nearest sites (by min(c(a, b), c(b, a)), ties by
// index), as routing codes keep them (LKH's candidate sets, the neighbour
// lists of Johnson and McGeoch's 2-opt and 3-opt). Moves that create an edge
// only towards a candidate cover nearly all improving moves of a good plan at
// a fraction of the cost: O(n k) per pass instead of O(n^2). Memory: about
// (n + 1) x (k + 1) ints. A minimum spanning tree's edges are added, as LKH's
// alpha-nearness would rank them first: clustered sites whose k nearest all
// lie in their own cluster still get an edge out of it.

#include <cstdint>
#include <vector>

#include "common/CostMatrix.h"

namespace missionplan {

class CandidateLists {
public:
    /// `k` nearest per row (fewer when there are fewer other sites), and the
    /// site's neighbours in a minimum spanning tree of the sites (by the same
    /// cost) when they are not among them; sites in `skip` (one byte per
    /// site, may be empty) are never candidates.
    CandidateLists(const CostMatrix& costs, int k, const std::vector<std::uint8_t>& skip = {});

    /// Candidates of `site` (-1 = the start), nearest first.
    const int* of(int site) const noexcept { return list_.data() + offset_[static_cast<std::size_t>(site + 1)]; }
    /// Number of candidates of `site`.
    int count(int site) const noexcept {
        return offset_[static_cast<std::size_t>(site + 2)] - offset_[static_cast<std::size_t>(site + 1)];
    }
    int k() const noexcept { return k_; }

private:
    int k_ = 0;
    std::vector<int> list_;    // the rows one after the other
    std::vector<int> offset_;  // row r (site r - 1) is list_[offset_[r], offset_[r + 1])
};

}  // namespace missionplan
