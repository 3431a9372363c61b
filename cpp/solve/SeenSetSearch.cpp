// The exact solver's original search, kept behind ExactParams::residualKeys =
// false to check the residual search against: states keyed by the raw set of
// the current task's atoms seen in the current segment (ProductModel), moves
// to every non-avoided site. The loop is BestFirstSearch's (a Dijkstra); this
// file holds the states' keys and the moves.

#include <algorithm>
#include <cassert>
#include <vector>

#include "solve/BestFirstSearch.h"
#include "solve/ExactSolver.h"
#include "solve/KeyTable.h"
#include "solve/ProductModel.h"
#include "solve/SearchLimits.h"

namespace missionplan {

namespace {

using detail::Expansion;
using detail::GraphSearch;
using detail::KeyTable;
using detail::kNoParent;
using detail::ProductModel;
using detail::SearchLimits;

// Product states keyed by the seen set.
class SeenSets {
public:
    SeenSets(const Problem& problem, std::uint64_t maxStates)
        : costs_(problem.costs()),
          k_(problem.mission().numTasks()),
          maxStates_(maxStates),
          model_(problem.mission()),
          W_(model_.keyWords()),
          states_(W_),
          cur_(W_) {
        for (int s = 0; s < problem.numSites(); ++s)
            if (!problem.mission().isAvoided(s)) moves_.push_back(s);
        kids_.resize(moves_.size() * W_);
        kidHash_.resize(moves_.size());
        kidCost_.resize(moves_.size());
    }

    void start(GraphSearch& search) {
        if (model_.initial(cur_.data())) {
            states_.insert(cur_.data());
            search.open({0.0, kNoParent, 0}, 0.0);
        }
        // Tasks true on the empty segment count as completed even when the
        // first task that is not can never hold.
        bestTask_ = ProductModel::task(cur_.data());
    }

    double lowerBound(std::uint32_t) const { return 0.0; }
    bool isGoal(std::uint32_t id) const { return ProductModel::task(states_.key(id)) == k_; }
    int site(std::uint32_t id) const { return ProductModel::position(states_.key(id)); }

    Expansion expand(std::uint32_t id, double g, GraphSearch& search) {
        const std::uint64_t* key = states_.key(id);
        std::copy(key, key + W_, cur_.begin());
        const int last = ProductModel::position(cur_.data());
        // Three passes over the children so their cache misses overlap: make
        // them and prefetch their table slots; prefetch the candidate key and
        // node; then look them up for real.
        std::size_t m = 0;
        for (int s : moves_) {
            std::uint64_t* ch = kids_.data() + m * W_;
            std::copy(cur_.begin(), cur_.end(), ch);
            const auto visit = model_.visit(ch, s);
            // A plan whose next task is dead still completed the tasks before it.
            bestTask_ = std::max(bestTask_, ProductModel::task(ch));
            if (visit == ProductModel::Visit::Dead) continue;
            kidCost_[m] = g + costs_.leg(last, s);
            kidHash_[m] = states_.hash(ch);
            states_.prefetchSlot(kidHash_[m]);
            ++m;
        }
        for (std::size_t j = 0; j < m; ++j) {
            const std::uint32_t found = states_.prefetchCandidate(kidHash_[j]);
            if (found != KeyTable::npos) search.prefetchNode(found);
        }
        for (std::size_t j = 0; j < m; ++j) {
            const std::uint64_t* ch = kids_.data() + j * W_;
            const double cost = kidCost_[j];
            std::uint32_t kid;
            if (states_.size() < maxStates_) {
                auto [found, inserted] = states_.insert(ch, kidHash_[j]);
                kid = found;
                if (inserted) {
                    [[maybe_unused]] const std::uint32_t opened = search.open({cost, id, 0}, cost);
                    assert(opened == kid);  // the table's ids are the driver's
                    continue;
                }
            } else {
                kid = states_.find(ch, kidHash_[j]);
                if (kid == KeyTable::npos) return {SearchLimits::Stop::States, 0};
            }
            const auto& node = search.node(kid);
            if (!node.closed && cost < node.dist) search.reopen(kid, cost, id, cost);
        }
        return {SearchLimits::Stop::None, moves_.size()};
    }

    int tasksCompleted() const { return bestTask_; }
    int numTasks() const { return k_; }
    std::size_t bytes() const { return states_.bytes() + model_.bytes(); }

private:
    const CostMatrix& costs_;
    const int k_;
    const std::uint64_t maxStates_;
    std::vector<int> moves_;  // every non-avoided site, named by the mission or not
    ProductModel model_;
    const std::size_t W_;
    KeyTable states_;
    std::vector<std::uint64_t> cur_, kids_;
    std::vector<std::uint64_t> kidHash_;
    std::vector<double> kidCost_;
    int bestTask_ = 0;
};

}  // namespace

Result ExactSolver::solveSeenSet(const ProgressCallback& progress) const {
    SearchLimits limits(params_.stoppingCriterion(), progress);
    GraphSearch search(limits, "exact");
    SeenSets space(*problem_, limits.maxStates());
    return search.run(space);
}

}  // namespace missionplan
