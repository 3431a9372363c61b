#include "solve/Candidates.h"

#include <algorithm>
#include <utility>

namespace missionplan {

CandidateLists::CandidateLists(const CostMatrix& costs, int k, const std::vector<std::uint8_t>& skip) {
    const int n = costs.numSites();
    k_ = std::max(1, std::min(k, n));
    list_.assign(static_cast<std::size_t>(n + 1) * static_cast<std::size_t>(k_), -1);
    count_.assign(static_cast<std::size_t>(n + 1), 0);
    std::vector<std::pair<double, int>> row;
    row.reserve(static_cast<std::size_t>(n));
    for (int a = -1; a < n; ++a) {
        row.clear();
        for (int b = 0; b < n; ++b) {
            if (b == a || (!skip.empty() && skip[static_cast<std::size_t>(b)])) continue;
            const double d = a < 0 ? costs.startCost(b) : std::min(costs.at(a, b), costs.at(b, a));
            row.emplace_back(d, b);
        }
        const std::size_t m = std::min(row.size(), static_cast<std::size_t>(k_));
        std::partial_sort(row.begin(), row.begin() + static_cast<std::ptrdiff_t>(m), row.end());
        int* out = list_.data() + static_cast<std::size_t>(a + 1) * static_cast<std::size_t>(k_);
        for (std::size_t q = 0; q < m; ++q) out[q] = row[q].second;
        count_[static_cast<std::size_t>(a + 1)] = static_cast<int>(m);
    }
}

}  // namespace missionplan
