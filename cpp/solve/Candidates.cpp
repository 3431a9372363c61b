#include "solve/Candidates.h"

#include <algorithm>
#include <limits>

namespace missionplan {

namespace {

// Inserts (d, b) into the sorted arrays cost[0..m), site[0..m) of capacity
// `cap` (ordered by cost, then site); m grows up to cap, beyond it the
// largest falls out.
void insertSorted(double d, int b, double* cost, int* site, int& m, int cap) {
    if (m == cap && !(d < cost[m - 1] || (d == cost[m - 1] && b < site[m - 1]))) return;
    int q = m < cap ? m++ : m - 1;
    for (; q > 0 && (d < cost[q - 1] || (d == cost[q - 1] && b < site[q - 1])); --q) {
        cost[q] = cost[q - 1];
        site[q] = site[q - 1];
    }
    cost[q] = d;
    site[q] = b;
}

}  // namespace

CandidateLists::CandidateLists(const CostMatrix& costs, int k, const std::vector<std::uint8_t>& skip) {
    const int n = costs.numSites();
    k_ = std::max(1, std::min(k, n));
    const std::size_t K = static_cast<std::size_t>(k_);
    const auto usable = [&](int b) { return skip.empty() || !skip[static_cast<std::size_t>(b)]; };
    // Each site's row of min(c(a, b), c(b, a)) is read once: for its k
    // nearest and, in the same pass, for Prim's minimum spanning tree over
    // the usable sites (O(n^2)), whose edges link clusters of sites whose k
    // nearest all lie inside the cluster (TSPLIB's fl1577) to the rest.
    std::vector<double> nearCost(static_cast<std::size_t>(n) * K);
    std::vector<int> nearSite(static_cast<std::size_t>(n) * K), nearCount(static_cast<std::size_t>(n), 0);
    std::vector<double> row(static_cast<std::size_t>(n));
    // (Raw reads of the matrix: this is the set-up's O(n^2) part, and
    // unoptimised builds do not inline CostMatrix::at.)
    const double* matrix = costs.costs().data();
    const std::size_t N = static_cast<std::size_t>(n);
    const auto readRow = [&](int a) {
        const std::size_t A = static_cast<std::size_t>(a);
        double* nc = nearCost.data() + A * K;
        int* ns = nearSite.data() + A * K;
        const double* out = matrix + A * N;
        int m = 0;
        for (std::size_t B = 0; B < N; ++B) {
            const int b = static_cast<int>(B);
            if (b == a || !usable(b)) continue;
            const double d = std::min(out[B], matrix[B * N + A]);
            row[B] = d;
            // Sites come in increasing order: an equal cost never displaces.
            if (m == k_ && !(d < nc[m - 1])) continue;
            insertSorted(d, b, nc, ns, m, k_);
        }
        nearCount[A] = m;
    };
    std::vector<std::vector<int>> tree(static_cast<std::size_t>(n));
    std::vector<double> best(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
    std::vector<int> from(static_cast<std::size_t>(n), -1);
    std::vector<std::uint8_t> done(static_cast<std::size_t>(n), 0);
    int cur = -1;
    for (int b = 0; b < n && cur < 0; ++b)
        if (usable(b)) cur = b;
    while (cur >= 0) {
        const std::size_t C = static_cast<std::size_t>(cur);
        done[C] = 1;
        if (from[C] >= 0) {
            tree[C].push_back(from[C]);
            tree[static_cast<std::size_t>(from[C])].push_back(cur);
        }
        readRow(cur);
        int next = -1;
        for (int b = 0; b < n; ++b) {
            const std::size_t B = static_cast<std::size_t>(b);
            if (done[B] || !usable(b)) continue;
            if (row[B] < best[B]) {
                best[B] = row[B];
                from[B] = cur;
            }
            if (next < 0 || best[B] < best[static_cast<std::size_t>(next)]) next = b;
        }
        cur = next;
    }
    for (int a = 0; a < n; ++a)
        if (!done[static_cast<std::size_t>(a)]) readRow(a);  // sites outside the tree (skipped ones)

    offset_.assign(static_cast<std::size_t>(n + 2), 0);
    list_.clear();
    list_.reserve(static_cast<std::size_t>(n + 1) * (K + 2));
    std::vector<double> cost(K + 8);
    std::vector<int> site(K + 8);
    {
        // The start: its k nearest.
        int m = 0;
        for (int b = 0; b < n; ++b)
            if (usable(b)) insertSorted(costs.startCost(b), b, cost.data(), site.data(), m, k_);
        list_.insert(list_.end(), site.begin(), site.begin() + m);
        offset_[1] = static_cast<int>(list_.size());
    }
    for (int a = 0; a < n; ++a) {
        const std::size_t A = static_cast<std::size_t>(a);
        int m = nearCount[A];
        std::copy(nearCost.begin() + static_cast<std::ptrdiff_t>(A * K),
                  nearCost.begin() + static_cast<std::ptrdiff_t>(A * K) + m, cost.begin());
        std::copy(nearSite.begin() + static_cast<std::ptrdiff_t>(A * K),
                  nearSite.begin() + static_cast<std::ptrdiff_t>(A * K) + m, site.begin());
        // The tree's neighbours beyond the k nearest, in order of cost (up
        // to 8 more).
        for (int b : tree[A]) {
            if (std::find(site.begin(), site.begin() + m, b) != site.begin() + m) continue;
            insertSorted(std::min(costs.at(a, b), costs.at(b, a)), b, cost.data(), site.data(), m,
                         static_cast<int>(site.size()));
        }
        list_.insert(list_.end(), site.begin(), site.begin() + m);
        offset_[A + 2] = static_cast<int>(list_.size());
    }
}

}  // namespace missionplan
