#include "solve/LowerBound.h"

#include <algorithm>
#include <limits>
#include <tuple>
#include <utility>

namespace missionplan::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Keeps rounding in the bound's sums from putting it above a plan's cost.
constexpr double kSafety = 1.0 - 1e-9;

}  // namespace

LowerBound::LowerBound(const CostMatrix& costs, const std::vector<int>& moves, bool metric, ResidualModel& model,
                       const std::function<bool()>& expired)
    : costs_(&costs), model_(&model) {
    const int n = costs.numSites();
    if (!metric) {
        // Floyd-Warshall over the non-avoided sites as intermediates; the
        // start is only ever left, so its row is closed at the end.
        stride_ = static_cast<std::size_t>(n);
        dist_.assign((static_cast<std::size_t>(n) + 1) * stride_, 0.0);
        for (int p = -1; p < n; ++p)
            for (int q = 0; q < n; ++q)
                dist_[static_cast<std::size_t>(p + 1) * stride_ + static_cast<std::size_t>(q)] = costs.leg(p, q);
        double* site = dist_.data() + stride_;  // rows of the sites
        for (int k : moves) {
            if (expired && expired()) {
                complete_ = false;
                return;
            }
            const double* rowK = site + static_cast<std::size_t>(k) * stride_;
            for (int p = -1; p < n; ++p) {
                double* rowP = dist_.data() + static_cast<std::size_t>(p + 1) * stride_;
                const double pk = rowP[k];
                for (int q = 0; q < n; ++q) rowP[q] = std::min(rowP[q], pk + rowK[q]);
            }
        }
    }
    // The tasks' first residuals, last task first: each one's clauses and
    // tree, the link into it from the task before, and the later parts.
    const int k = model.numTasks();
    tasks_.assign(static_cast<std::size_t>(k), {});
    std::vector<std::vector<int>> completing(static_cast<std::size_t>(k));
    for (int t = 0; t < k; ++t) {
        if (model.completedAfter(t - 1) != t) continue;  // holds on the empty segment
        const std::uint32_t init = model.initialOf(t);
        if (init == ResidualModel::kDead || init == ResidualModel::kGoal) continue;
        ResidualModel::Necessary nec = model.necessary(init);
        TaskPart& part = tasks_[static_cast<std::size_t>(t)];
        std::tie(part.begin, part.end) = store(nec);
        part.tree = tree(part.begin, part.end);
        completing[static_cast<std::size_t>(t)] = std::move(nec.changing);
    }
    for (int t = k - 1; t >= 0; --t) {
        const int next = model.completedAfter(t);
        if (next >= k) continue;
        const TaskPart& n = tasks_[static_cast<std::size_t>(next)];
        const int after = model.completedAfter(next);
        if (after >= k) continue;
        const TaskPart& a = tasks_[static_cast<std::size_t>(after)];
        tasks_[static_cast<std::size_t>(t)].later =
            n.later + a.tree + link(completing[static_cast<std::size_t>(next)], a.begin, a.end);
    }
}

std::pair<std::uint32_t, std::uint32_t> LowerBound::store(const ResidualModel::Necessary& n) {
    if (clause_.empty()) clause_.push_back(0);
    const auto begin = static_cast<std::uint32_t>(clause_.size() - 1);
    for (std::size_t i = 0; i + 1 < n.start.size(); ++i) {
        sites_.insert(sites_.end(), n.sites.begin() + n.start[i], n.sites.begin() + n.start[i + 1]);
        clause_.push_back(static_cast<std::uint32_t>(sites_.size()));
    }
    return {begin, static_cast<std::uint32_t>(clause_.size() - 1)};
}

double LowerBound::tree(std::uint32_t begin, std::uint32_t end) const {
    // Prim on the complete graph of the clauses, the distance of two clauses
    // being the least w between their sites.
    const std::size_t m = end - begin;
    if (m < 2) return 0.0;
    auto between = [&](std::uint32_t i, std::uint32_t j) {
        double best = kInf;
        for (std::uint32_t x = clause_[i]; x < clause_[i + 1]; ++x)
            for (std::uint32_t y = clause_[j]; y < clause_[j + 1]; ++y) best = std::min(best, w(sites_[x], sites_[y]));
        return best;
    };
    std::vector<double> key(m, kInf);
    std::vector<char> in(m, 0);
    std::size_t cur = 0;
    in[0] = 1;
    double total = 0.0;
    for (std::size_t added = 1; added < m; ++added) {
        std::size_t best = m;
        for (std::size_t j = 0; j < m; ++j) {
            if (in[j]) continue;
            key[j] = std::min(key[j], between(begin + static_cast<std::uint32_t>(cur), begin + static_cast<std::uint32_t>(j)));
            if (best == m || key[j] < key[best]) best = j;
        }
        in[best] = 1;
        total += key[best];
        cur = best;
    }
    return total;
}

double LowerBound::link(const std::vector<int>& from, std::uint32_t begin, std::uint32_t end) const {
    if (begin == end || from.empty()) return 0.0;
    double best = kInf;
    for (int e : from)
        for (std::uint32_t x = clause_[begin]; x < clause_[end]; ++x) best = std::min(best, d(e, sites_[x]));
    return best;
}

double LowerBound::operator()(std::uint32_t r, int last) {
    if (r == ResidualModel::kGoal) return 0.0;
    if (cache_.size() <= r) cache_.resize(std::max<std::size_t>(r + 1, cache_.size() * 3 / 2));
    if (!cache_[r].ready) {
        ResidualModel::Necessary nec = model_->necessary(r);
        const auto [begin, end] = store(nec);
        const int t = model_->task(r);
        const int next = model_->completedAfter(t);
        double tail = 0.0;
        if (next < model_->numTasks()) {
            const TaskPart& n = tasks_[static_cast<std::size_t>(next)];
            tail = link(nec.changing, n.begin, n.end) + n.tree + tasks_[static_cast<std::size_t>(t)].later;
        }
        Cached& slot = cache_[r];
        slot.begin = begin;
        slot.end = end;
        slot.tree = tree(begin, end);
        slot.tail = tail;
        slot.ready = true;
    }
    const Cached& s = cache_[r];
    double entry = s.begin == s.end ? 0.0 : kInf, reach = 0.0;
    for (std::uint32_t i = s.begin; i < s.end; ++i) {
        double m = kInf;
        for (std::uint32_t x = clause_[i]; x < clause_[i + 1]; ++x) m = std::min(m, d(last, sites_[x]));
        entry = std::min(entry, m);
        reach = std::max(reach, m);
    }
    return (std::max(entry + s.tree, reach) + s.tail) * kSafety;
}

std::size_t LowerBound::bytes() const noexcept {
    return dist_.capacity() * sizeof(double) + tasks_.capacity() * sizeof(TaskPart) +
           sites_.capacity() * sizeof(int) + clause_.capacity() * sizeof(std::uint32_t) +
           cache_.capacity() * sizeof(Cached);
}

}  // namespace missionplan::detail
