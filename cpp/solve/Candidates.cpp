#include "solve/Candidates.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace missionplan {

CandidateLists::CandidateLists(const CostMatrix& costs, int k, const std::vector<std::uint8_t>& skip) {
    const int n = costs.numSites();
    k_ = std::max(1, std::min(k, n));
    const auto usable = [&](int b) { return skip.empty() || !skip[static_cast<std::size_t>(b)]; };
    const auto dist = [&](int a, int b) {
        return a < 0 ? costs.startCost(b) : std::min(costs.at(a, b), costs.at(b, a));
    };
    // The edges of a minimum spanning tree over the usable sites (Prim,
    // O(n^2)), so that clusters of sites whose k nearest all lie inside the
    // cluster (TSPLIB's fl1577) are linked to the rest.
    std::vector<std::vector<int>> tree(static_cast<std::size_t>(n));
    {
        std::vector<double> best(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
        std::vector<int> from(static_cast<std::size_t>(n), -1);
        std::vector<std::uint8_t> in(static_cast<std::size_t>(n), 0);
        int first = -1;
        for (int b = 0; b < n && first < 0; ++b)
            if (usable(b)) first = b;
        for (int cur = first; cur >= 0;) {
            in[static_cast<std::size_t>(cur)] = 1;
            if (from[static_cast<std::size_t>(cur)] >= 0) {
                tree[static_cast<std::size_t>(cur)].push_back(from[static_cast<std::size_t>(cur)]);
                tree[static_cast<std::size_t>(from[static_cast<std::size_t>(cur)])].push_back(cur);
            }
            int next = -1;
            for (int b = 0; b < n; ++b) {
                if (in[static_cast<std::size_t>(b)] || !usable(b)) continue;
                const double d = dist(cur, b);
                if (d < best[static_cast<std::size_t>(b)]) {
                    best[static_cast<std::size_t>(b)] = d;
                    from[static_cast<std::size_t>(b)] = cur;
                }
                if (next < 0 || best[static_cast<std::size_t>(b)] < best[static_cast<std::size_t>(next)]) next = b;
            }
            cur = next;
        }
    }
    offset_.assign(static_cast<std::size_t>(n + 2), 0);
    list_.clear();
    list_.reserve(static_cast<std::size_t>(n + 1) * static_cast<std::size_t>(k_ + 2));
    std::vector<std::pair<double, int>> row;
    row.reserve(static_cast<std::size_t>(n));
    for (int a = -1; a < n; ++a) {
        row.clear();
        for (int b = 0; b < n; ++b)
            if (b != a && usable(b)) row.emplace_back(dist(a, b), b);
        const std::size_t m = std::min(row.size(), static_cast<std::size_t>(k_));
        std::partial_sort(row.begin(), row.begin() + static_cast<std::ptrdiff_t>(m), row.end());
        row.resize(m);
        // The tree's neighbours beyond the k nearest, in order of distance.
        if (a >= 0)
            for (int b : tree[static_cast<std::size_t>(a)])
                if (std::none_of(row.begin(), row.end(),
                                 [b](const std::pair<double, int>& e) { return e.second == b; }))
                    row.emplace_back(dist(a, b), b);
        std::sort(row.begin(), row.end());
        for (const auto& e : row) list_.push_back(e.second);
        offset_[static_cast<std::size_t>(a + 2)] = static_cast<int>(list_.size());
    }
}

}  // namespace missionplan
