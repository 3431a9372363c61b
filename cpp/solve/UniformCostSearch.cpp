// The paper's uniform-cost search over partial plans: a node is a sequence of
// sites, there is no duplicate detection over states (that is what makes it
// stop scaling near 12 sites), and the goal test is made when a node is
// popped. Each node carries the verifier's state (current task, atoms seen in
// the current segment) so the test and the pruning are O(1) per child. The
// loop is BestFirstSearch's (a tree search); this file holds the nodes' keys
// and the moves.

#include <algorithm>
#include <vector>

#include "solve/BestFirstSearch.h"
#include "solve/ExactSolver.h"
#include "solve/ProductModel.h"
#include "solve/SearchLimits.h"

namespace missionplan {

namespace {

using detail::Expansion;
using detail::kNoParent;
using detail::ProductModel;
using detail::SearchLimits;
using detail::TreeSearch;

// Partial plans, each node keyed by its verifier state.
class PartialPlans {
public:
    PartialPlans(const Problem& problem, std::uint64_t maxNodes)
        : costs_(problem.costs()),
          k_(problem.mission().numTasks()),
          maxNodes_(maxNodes),
          model_(problem.mission()),
          W_(model_.keyWords()),
          cur_(W_),
          child_(W_) {
        for (int s = 0; s < problem.numSites(); ++s)
            if (!problem.mission().isAvoided(s)) moves_.push_back(s);
    }

    void start(TreeSearch& search) {
        if (model_.initial(cur_.data())) {
            keys_.insert(keys_.end(), cur_.begin(), cur_.end());
            search.open({kNoParent}, 0.0);
        }
        // Tasks true on the empty segment count as completed even when the
        // first task that is not can never hold.
        bestTask_ = ProductModel::task(cur_.data());
    }

    // Popped in cost order: with non-negative costs the first valid plan
    // popped is optimal.
    bool isGoal(std::uint32_t id) const { return ProductModel::task(key(id)) == k_; }
    int site(std::uint32_t id) const { return ProductModel::position(key(id)); }

    Expansion expand(std::uint32_t id, double g, TreeSearch& search) {
        std::copy(key(id), key(id) + W_, cur_.begin());
        const int last = ProductModel::position(cur_.data());
        for (int s : moves_) {
            std::copy(cur_.begin(), cur_.end(), child_.begin());
            const auto visit = model_.visit(child_.data(), s);
            // A plan whose next task is dead still completed the tasks before it.
            bestTask_ = std::max(bestTask_, ProductModel::task(child_.data()));
            if (visit == ProductModel::Visit::Dead) continue;
            // Driving nowhere (the same site again, changing nothing) only
            // makes a copy of the parent at the same cost.
            if (s == last && visit == ProductModel::Visit::Same) continue;
            if (search.states() >= maxNodes_) return {SearchLimits::Stop::States, 0};
            keys_.insert(keys_.end(), child_.begin(), child_.end());
            search.open({id}, g + costs_.leg(last, s));
        }
        return {SearchLimits::Stop::None, moves_.size()};
    }

    int tasksCompleted() const { return bestTask_; }
    int numTasks() const { return k_; }
    std::size_t bytes() const { return keys_.capacity() * sizeof(std::uint64_t) + model_.bytes(); }

private:
    const std::uint64_t* key(std::uint32_t id) const { return keys_.data() + std::size_t{id} * W_; }

    const CostMatrix& costs_;
    const int k_;
    const std::uint64_t maxNodes_;
    std::vector<int> moves_;  // every non-avoided site
    ProductModel model_;
    const std::size_t W_;
    std::vector<std::uint64_t> keys_;  // node i's verifier state: keys_[i*W .. i*W+W)
    std::vector<std::uint64_t> cur_, child_;
    int bestTask_ = 0;
};

}  // namespace

UniformCostSearch::UniformCostSearch(const Problem& problem, ExactParams params) : problem_(&problem), params_(params) {
    params_.validate();
}

Result UniformCostSearch::solve(const ProgressCallback& progress) const {
    SearchLimits limits(params_.stoppingCriterion(), progress);
    TreeSearch search(limits, "ucs");
    PartialPlans space(*problem_, limits.maxStates());
    return search.run(space);
}

}  // namespace missionplan
