// The paper's uniform-cost search over partial plans: a node is a sequence of
// sites, there is no duplicate detection over states (that is what makes it
// stop scaling near 12 sites), and the goal test is made when a node is
// popped. Each node carries the verifier's state (current task, atoms seen in
// the current segment) so the test and the pruning are O(1) per child.

#include <algorithm>
#include <vector>

#include "solve/ExactSolver.h"
#include "solve/KeyTable.h"
#include "solve/ProductModel.h"
#include "solve/SearchLimits.h"

namespace missionplan {

namespace {

using detail::KeyTable;
using detail::ProductModel;
using detail::SearchLimits;

constexpr std::uint32_t kNoParent = KeyTable::npos;

// Every node is pushed exactly once, so its id is its insertion order.
struct Entry {
    double cost;
    std::uint32_t id;
};

struct Later {
    bool operator()(const Entry& a, const Entry& b) const noexcept {
        return a.cost > b.cost || (a.cost == b.cost && a.id > b.id);
    }
};

}  // namespace

UniformCostSearch::UniformCostSearch(const Problem& problem, ExactParams params) : problem_(&problem), params_(params) {
    params_.validate();
}

Result UniformCostSearch::solve(const ProgressCallback& progress) const {
    const Mission& mission = problem_->mission();
    const CostMatrix& costs = problem_->costs();
    const int k = mission.numTasks();
    SearchLimits limits(params_, progress);
    const std::uint64_t maxNodes = limits.maxStates();

    std::vector<int> moves;
    for (int s = 0; s < problem_->numSites(); ++s)
        if (!mission.isAvoided(s)) moves.push_back(s);

    ProductModel model(mission);
    const std::size_t W = model.keyWords();
    std::vector<std::uint64_t> keys;  // node i's verifier state: keys[i*W .. i*W+W)
    std::vector<std::uint32_t> parent;
    std::vector<Entry> heap;
    std::vector<std::uint64_t> cur(W), child(W);
    std::uint64_t expanded = 0;
    int bestTask = 0;

    Result r;
    r.solver = "ucs";
    auto bytes = [&] {
        return keys.capacity() * sizeof(std::uint64_t) + parent.capacity() * sizeof(std::uint32_t) +
               heap.capacity() * sizeof(Entry) + model.bytes();
    };
    auto finish = [&](Result& res) -> Result& {
        res.evaluations = expanded;
        res.states = parent.size();
        res.timeS = limits.elapsed();
        return res;
    };
    auto giveUp = [&](SearchLimits::Stop stop) -> Result {
        r.valid = false;
        r.optimal = false;
        r.interrupted = stop == SearchLimits::Stop::Interrupted;
        r.tasksCompleted = bestTask;
        r.stopReason = limits.reason(stop, parent.size());
        return finish(r);
    };

    if (model.initial(cur.data())) {
        keys.insert(keys.end(), cur.begin(), cur.end());
        parent.push_back(kNoParent);
        heap.push_back({0.0, 0});
    }
    // Tasks true on the empty segment count as completed even when the
    // first task that is not can never hold.
    bestTask = ProductModel::task(cur.data());

    while (!heap.empty()) {
        std::pop_heap(heap.begin(), heap.end(), Later{});
        const Entry e = heap.back();
        heap.pop_back();
        std::copy(keys.begin() + static_cast<std::ptrdiff_t>(e.id * W),
                  keys.begin() + static_cast<std::ptrdiff_t>(e.id * W + W), cur.begin());
        const int last = ProductModel::position(cur.data());

        if (ProductModel::task(cur.data()) == k) {
            // Popped in cost order: with non-negative costs the first valid
            // plan popped is optimal.
            for (std::uint32_t id = e.id; parent[id] != kNoParent; id = parent[id])
                r.plan.push_back(ProductModel::position(keys.data() + std::size_t{id} * W));
            std::reverse(r.plan.begin(), r.plan.end());
            r.valid = true;
            r.optimal = true;
            r.cost = e.cost;
            r.tasksCompleted = k;
            r.stopReason = "optimal plan found";
            return finish(r);
        }

        ++expanded;
        for (int s : moves) {
            std::copy(cur.begin(), cur.end(), child.begin());
            const auto visit = model.visit(child.data(), s);
            // A plan whose next task is dead still completed the tasks before it.
            bestTask = std::max(bestTask, ProductModel::task(child.data()));
            if (visit == ProductModel::Visit::Dead) continue;
            // Driving nowhere (the same site again, changing nothing) only
            // makes a copy of the parent at the same cost.
            if (s == last && visit == ProductModel::Visit::Same) continue;
            if (parent.size() >= maxNodes) return giveUp(SearchLimits::Stop::States);
            const auto id = static_cast<std::uint32_t>(parent.size());
            keys.insert(keys.end(), child.begin(), child.end());
            parent.push_back(e.id);
            heap.push_back({e.cost + costs.leg(last, s), id});
            std::push_heap(heap.begin(), heap.end(), Later{});
        }
        const auto stop = limits.afterExpansion(expanded, e.cost, bytes(), moves.size());
        if (stop != SearchLimits::Stop::None) return giveUp(stop);
    }

    detail::markProvedInfeasible(r, bestTask);
    return finish(r);
}

}  // namespace missionplan
