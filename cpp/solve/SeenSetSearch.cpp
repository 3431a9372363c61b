// The exact solver's original search, kept behind ExactParams::residualKeys =
// false to check the residual search against: states keyed by the raw set of
// the current task's atoms seen in the current segment (ProductModel), moves
// to every non-avoided site.

#include <algorithm>
#include <vector>

#include "solve/ExactSolver.h"
#include "solve/KeyTable.h"
#include "solve/ProductModel.h"
#include "solve/SearchLimits.h"
#include "solve/SearchQueue.h"

namespace missionplan {

using detail::Entry;
using detail::KeyTable;
using detail::kNoParent;
using detail::Later;
using detail::Node;
using detail::ProductModel;
using detail::SearchLimits;

Result ExactSolver::solveSeenSet(const ProgressCallback& progress) const {
    const Mission& mission = problem_->mission();
    const CostMatrix& costs = problem_->costs();
    const int k = mission.numTasks();
    SearchLimits limits(params_, progress);
    const std::uint64_t maxStates = limits.maxStates();

    std::vector<int> moves;  // every non-avoided site, named by the mission or not
    for (int s = 0; s < problem_->numSites(); ++s)
        if (!mission.isAvoided(s)) moves.push_back(s);

    ProductModel model(mission);
    const std::size_t W = model.keyWords();
    KeyTable states(W);
    std::vector<Node> nodes;
    std::vector<Entry> heap;
    std::vector<std::uint64_t> cur(W), kids(moves.size() * W);
    std::vector<std::uint64_t> kidHash(moves.size());
    std::vector<double> kidCost(moves.size());
    std::uint64_t seq = 0, expanded = 0;
    int bestTask = 0;

    Result r;
    r.solver = "exact";
    auto bytes = [&] {
        return states.bytes() + model.bytes() + nodes.capacity() * sizeof(Node) + heap.capacity() * sizeof(Entry);
    };
    auto finish = [&](Result& res) -> Result& {
        res.evaluations = expanded;
        res.states = states.size();
        res.timeS = limits.elapsed();
        return res;
    };
    auto giveUp = [&](SearchLimits::Stop stop) -> Result {
        r.valid = false;
        r.optimal = false;
        r.interrupted = stop == SearchLimits::Stop::Interrupted;
        r.tasksCompleted = bestTask;
        r.stopReason = limits.reason(stop, states.size());
        return finish(r);
    };

    if (model.initial(cur.data())) {
        states.insert(cur.data());
        nodes.push_back({0.0, kNoParent, 0});
        heap.push_back({0.0, seq++, 0});
    }
    // Tasks true on the empty segment count as completed even when the
    // first task that is not can never hold.
    bestTask = ProductModel::task(cur.data());

    while (!heap.empty()) {
        std::pop_heap(heap.begin(), heap.end(), Later{});
        const Entry e = heap.back();
        heap.pop_back();
        if (nodes[e.id].closed || e.cost > nodes[e.id].dist) continue;  // stale entry
        nodes[e.id].closed = 1;
        const std::uint64_t* key = states.key(e.id);
        std::copy(key, key + W, cur.begin());
        const int last = ProductModel::position(cur.data());

        if (ProductModel::task(cur.data()) == k) {
            for (std::uint32_t id = e.id; nodes[id].parent != kNoParent; id = nodes[id].parent)
                r.plan.push_back(ProductModel::position(states.key(id)));
            std::reverse(r.plan.begin(), r.plan.end());
            r.valid = true;
            r.optimal = true;
            r.cost = e.cost;
            r.tasksCompleted = k;
            r.stopReason = "optimal plan found";
            return finish(r);
        }

        ++expanded;
        // Three passes over the children so their cache misses overlap: make
        // them and prefetch their table slots; prefetch the candidate key and
        // node; then look them up for real.
        std::size_t m = 0;
        for (int s : moves) {
            std::uint64_t* ch = kids.data() + m * W;
            std::copy(cur.begin(), cur.end(), ch);
            const auto visit = model.visit(ch, s);
            // A plan whose next task is dead still completed the tasks before it.
            bestTask = std::max(bestTask, ProductModel::task(ch));
            if (visit == ProductModel::Visit::Dead) continue;
            kidCost[m] = e.cost + costs.leg(last, s);
            kidHash[m] = states.hash(ch);
            states.prefetchSlot(kidHash[m]);
            ++m;
        }
        for (std::size_t j = 0; j < m; ++j) {
            const std::uint32_t id = states.prefetchCandidate(kidHash[j]);
            if (id != KeyTable::npos) __builtin_prefetch(nodes.data() + id);
        }
        for (std::size_t j = 0; j < m; ++j) {
            const std::uint64_t* ch = kids.data() + j * W;
            const double cost = kidCost[j];
            std::uint32_t id;
            if (states.size() < maxStates) {
                auto [found, inserted] = states.insert(ch, kidHash[j]);
                id = found;
                if (inserted) {
                    nodes.push_back({cost, e.id, 0});
                    heap.push_back({cost, seq++, id});
                    std::push_heap(heap.begin(), heap.end(), Later{});
                    continue;
                }
            } else {
                id = states.find(ch, kidHash[j]);
                if (id == KeyTable::npos) return giveUp(SearchLimits::Stop::States);
            }
            Node& node = nodes[id];
            if (!node.closed && cost < node.dist) {
                node.dist = cost;
                node.parent = e.id;
                heap.push_back({cost, seq++, id});
                std::push_heap(heap.begin(), heap.end(), Later{});
            }
        }
        const auto stop = limits.afterExpansion(expanded, e.cost, bytes(), moves.size());
        if (stop != SearchLimits::Stop::None) return giveUp(stop);
    }

    detail::markProvedInfeasible(r, bestTask);
    return finish(r);
}

}  // namespace missionplan
