#include "solve/LowerBound.h"

#include <algorithm>
#include <limits>
#include <map>
#include <tuple>
#include <utility>

namespace missionplan::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Keeps rounding in the bound's sums from putting it above a plan's cost.
constexpr double kSafety = 1.0 - 1e-9;
// Work caps, so that one expansion (which may meet hundreds of new
// residuals) stays cheap enough for the time limit: a residual's tree is
// computed only over at most kResidualTreeClauses clauses (a task's first
// residual, computed once, up to kTaskTreeClauses), a link only when it
// takes at most kLinkPairs distances. Beyond them the part counts 0, which
// is still a lower bound; such problems are far beyond the exact search
// anyway.
constexpr std::size_t kResidualTreeClauses = 64;
constexpr std::size_t kTaskTreeClauses = 512;
constexpr std::size_t kLinkPairs = 1u << 16;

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
    learned_.resize(static_cast<std::size_t>(k));
    std::vector<std::vector<int>> completing(static_cast<std::size_t>(k));
    for (int t = 0; t < k; ++t) {
        if (model.completedAfter(t - 1) != t) continue;  // holds on the empty segment
        const std::uint32_t init = model.initialOf(t);
        if (init == ResidualModel::kDead || init == ResidualModel::kGoal) continue;
        ResidualModel::Necessary nec = model.necessary(init);
        TaskPart& part = tasks_[static_cast<std::size_t>(t)];
        std::tie(part.begin, part.end) = store(nec);
        const Trees tr = trees(part.begin, part.end, t, true);
        part.tree = std::max(tr.tree, tr.free);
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

LowerBound::Trees LowerBound::trees(std::uint32_t begin, std::uint32_t end, int task, bool first) {
    const std::size_t m = end - begin;
    pi_.resize(clause_.size() - 1, 0.0);
    Trees out;
    if (m < 2 || m > (first ? kTaskTreeClauses : kResidualTreeClauses)) return out;
    // The distances between clauses: the least w between their sites.
    between_.assign(m * m, 0.0);
    for (std::size_t i = 0; i < m; ++i)
        for (std::size_t j = i + 1; j < m; ++j) {
            double best = kInf;
            const std::uint32_t ci = begin + static_cast<std::uint32_t>(i), cj = begin + static_cast<std::uint32_t>(j);
            for (std::uint32_t x = clause_[ci]; x < clause_[ci + 1]; ++x)
                for (std::uint32_t y = clause_[cj]; y < clause_[cj + 1]; ++y)
                    best = std::min(best, w(sites_[x], sites_[y]));
            between_[i * m + j] = between_[j * m + i] = best;
        }
    // Prim under the weights D + pi_i + pi_j; fills degree_ (tree edges).
    penalty_.assign(m, 0.0);
    auto prim = [&] {
        key_.assign(m, kInf);
        parent_.assign(m, -1);
        degree_.assign(m, 0);
        in_.assign(m, 0);
        std::size_t cur = 0;
        in_[0] = 1;
        double total = 0.0;
        for (std::size_t added = 1; added < m; ++added) {
            std::size_t best = m;
            for (std::size_t j = 0; j < m; ++j) {
                if (in_[j]) continue;
                const double v = between_[cur * m + j] + penalty_[cur] + penalty_[j];
                if (v < key_[j]) {
                    key_[j] = v;
                    parent_[j] = static_cast<int>(cur);
                }
                if (best == m || key_[j] < key_[best]) best = j;
            }
            in_[best] = 1;
            total += key_[best];
            ++degree_[best];
            ++degree_[static_cast<std::size_t>(parent_[best])];
            cur = best;
        }
        return total;
    };
    out.tree = prim();
    out.base = out.free = out.tree;
    bestPi_.assign(m, 0.0);
    // Subgradient ascent on the free-ends path bound; deterministic (fixed
    // steps), and any penalties give a valid bound, so a short one will do.
    // A task's first residual gets a long one; a later residual starts from
    // the penalties its clauses got there (most of its clauses are among
    // them) and takes a few short steps.
    std::map<std::vector<int>, double>& learned = learned_[static_cast<std::size_t>(task)];
    if (!first)
        for (std::size_t i = 0; i < m; ++i) {
            const std::uint32_t c = begin + static_cast<std::uint32_t>(i);
            const auto found =
                learned.find(std::vector<int>(sites_.begin() + clause_[c], sites_.begin() + clause_[c + 1]));
            if (found != learned.end()) penalty_[i] = found->second;
        }
    const int iterations = first ? 40 : 8;
    const double decay = first ? 0.9 : 0.7;
    double step = (first ? 0.1 : 0.02) * out.tree / static_cast<double>(m - 1);
    for (int it = 0; it < iterations && step > 0.0; ++it, step *= decay) {
        double sum = 0.0, low = kInf, low2 = kInf;
        for (double v : penalty_) {
            sum += v;
            if (v < low) {
                low2 = low;
                low = v;
            } else if (v < low2) {
                low2 = v;
            }
        }
        const double mst = it == 0 && first ? out.tree : prim();
        const double free = mst - 2.0 * sum + low + low2;
        if (free > out.free) {
            out.free = free;
            out.base = mst - 2.0 * sum + low;
            bestPi_ = penalty_;
        }
        // The path's ends attach where the penalties are least (the two
        // cheapest edges of the free ends' node): they count as one more edge.
        std::size_t a = 0;
        for (std::size_t i = 1; i < m; ++i)
            if (penalty_[i] < penalty_[a]) a = i;
        std::size_t b = a == 0 ? 1 : 0;
        for (std::size_t i = 0; i < m; ++i)
            if (i != a && penalty_[i] < penalty_[b]) b = i;
        ++degree_[a];
        ++degree_[b];
        bool tour = true;
        for (std::size_t i = 0; i < m; ++i) {
            penalty_[i] += step * (degree_[i] - 2);
            tour &= degree_[i] == 2;
        }
        if (tour) break;  // the tree is a path: the bound is tight
    }
    std::copy(bestPi_.begin(), bestPi_.end(), pi_.begin() + begin);
    if (first)
        for (std::size_t i = 0; i < m; ++i) {
            const std::uint32_t c = begin + static_cast<std::uint32_t>(i);
            learned[std::vector<int>(sites_.begin() + clause_[c], sites_.begin() + clause_[c + 1])] = bestPi_[i];
        }
    return out;
}

double LowerBound::link(const std::vector<int>& from, std::uint32_t begin, std::uint32_t end) const {
    if (begin == end || from.empty()) return 0.0;
    if (from.size() * (clause_[end] - clause_[begin]) > kLinkPairs) return 0.0;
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
        const Trees tr = trees(begin, end, t, false);
        const std::uint64_t m = end - begin;
        work_ += 16 + nec.sites.size() + nec.changing.size() + (m <= kResidualTreeClauses ? 9 * m * m : 0);
        slot.tree = tr.tree;
        slot.base = tr.base;
        slot.tail = tail;
        slot.ready = true;
    }
    const Cached& s = cache_[r];
    if (s.begin == s.end) return s.tail * kSafety;
    work_ += clause_[s.end] - clause_[s.begin];
    double entry = kInf, entryPi = kInf, reach = 0.0;
    for (std::uint32_t i = s.begin; i < s.end; ++i) {
        double m = kInf;
        for (std::uint32_t x = clause_[i]; x < clause_[i + 1]; ++x) m = std::min(m, d(last, sites_[x]));
        entry = std::min(entry, m);
        entryPi = std::min(entryPi, m + pi_[i]);
        reach = std::max(reach, m);
    }
    return (std::max({entry + s.tree, entryPi + s.base, reach}) + s.tail) * kSafety;
}

std::size_t LowerBound::bytes() const noexcept {
    return dist_.capacity() * sizeof(double) + tasks_.capacity() * sizeof(TaskPart) + pi_.capacity() * sizeof(double) +
           sites_.capacity() * sizeof(int) + clause_.capacity() * sizeof(std::uint32_t) +
           cache_.capacity() * sizeof(Cached);
}

}  // namespace missionplan::detail
