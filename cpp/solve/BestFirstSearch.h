#pragma once
// Private to the exact solvers: the one best-first driver of `exact` (A* or
// Dijkstra over residual states, ExactSolver.cpp), its seen-set form
// (SeenSetSearch.cpp) and `ucs` (UniformCostSearch.cpp). The driver owns the
// queue, the parent links, the limits and the words of the result; each
// search brings a small state space that knows its states (their keys and
// how they are stored), the goal test and the moves out of a state.

#include <algorithm>
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "solve/Result.h"
#include "solve/SearchLimits.h"
#include "solve/SearchQueue.h"

namespace missionplan::detail {

/// What an expansion tells the driver: the moves it tried (counted towards
/// reading the clock, SearchLimits::afterExpansion) or that it stopped the
/// search (the state limit, met while storing a child).
struct Expansion {
    SearchLimits::Stop stop = SearchLimits::Stop::None;
    std::uint64_t moves = 0;
};

/// The loop of a best-first search with lazy deletion: pop the cheapest
/// entry, skip it if stale, test the goal when popped, expand, then the
/// limits; the plan by walking the parent links from the goal; the result's
/// words for a goal, a give-up, an incumbent proved optimal and an
/// exhausted queue (proved infeasible).
///
/// With `kGraph` (`exact` and its seen-set form) states are looked up by
/// their keys, so one may be reached again more cheaply: a node holds its
/// best known cost and whether it is settled (Node), an entry whose cost
/// is above the node's (plus its bound) is stale, and ties in the queue go
/// to the first pushed (Entry::seq). Without it (`ucs`, a tree search) each
/// node is pushed exactly once, so it holds its parent only (TreeNode), its
/// cost lives in its one entry, and its id is its push order (TreeEntry).
///
/// A search's state space is a class with
///
///     void start(BestFirstSearch& search);        // open the initial state, if live
///     double lowerBound(std::uint32_t id) const;  // kGraph: the bound stored with id (0 for Dijkstra)
///     bool isGoal(std::uint32_t id) const;
///     int site(std::uint32_t id) const;           // the site the move into id visits
///     Expansion expand(std::uint32_t id, double g, BestFirstSearch& search);
///     int tasksCompleted() const;                 // the most tasks any plan reached completed
///     int numTasks() const;
///     std::size_t bytes() const;                  // its own data, for the memory limit
///
/// expand() opens the children of state `id` (reached at cost `g`) with
/// open() and, for kGraph, queues known ones again with reopen(). The ids
/// are the nodes' indices, in the order they were opened, so a space keeps
/// per-state data of its own (the key, the bound) in vectors or tables
/// beside them.
template <bool kGraph>
class BestFirstSearch {
public:
    using Node = std::conditional_t<kGraph, detail::Node, TreeNode>;
    using Entry = std::conditional_t<kGraph, detail::Entry, TreeEntry>;

    /// `solver` names the result's solver ("exact", "ucs").
    BestFirstSearch(SearchLimits& limits, std::string solver) : limits_(limits) { result_.solver = std::move(solver); }

    /// Stores a new state (its id is the number of states before) and queues
    /// it at `priority`.
    std::uint32_t open(const Node& node, double priority) {
        const auto id = static_cast<std::uint32_t>(nodes_.size());
        nodes_.push_back(node);
        push(priority, id);
        return id;
    }

    /// kGraph: state `id` reached more cheaply, at `dist` from `parent`:
    /// queued again at `priority` (unsettled if it was settled); its old
    /// entry goes stale.
    void reopen(std::uint32_t id, double dist, std::uint32_t parent, double priority) {
        static_assert(kGraph, "a tree search never reaches a node twice");
        Node& n = nodes_[id];
        n.dist = dist;
        n.parent = parent;
        n.closed = 0;
        push(priority, id);
    }

    const Node& node(std::uint32_t id) const noexcept { return nodes_[id]; }
    void prefetchNode(std::uint32_t id) const noexcept { __builtin_prefetch(nodes_.data() + id); }

    /// States stored so far (Result::states).
    std::uint64_t states() const noexcept { return nodes_.size(); }

    /// The driver's own data: the nodes and the queue.
    std::size_t bytes() const noexcept { return nodes_.capacity() * sizeof(Node) + heap_.capacity() * sizeof(Entry); }

    /// The result of a search stopped early (stopReason in SearchLimits'
    /// words), which completed `tasksCompleted` tasks at best.
    Result giveUp(SearchLimits::Stop stop, int tasksCompleted) {
        result_.valid = false;
        result_.optimal = false;
        result_.interrupted = stop == SearchLimits::Stop::Interrupted;
        result_.tasksCompleted = tasksCompleted;
        result_.stopReason = limits_.reason(stop, states());
        return finish();
    }

    /// Runs the search to the goal, a limit or the end of the queue. With an
    /// incumbent (a valid plan that the space only lets cheaper states
    /// through), an exhausted queue proves it optimal and it is returned.
    template <class Space>
    Result run(Space& space, const Result* incumbent = nullptr) {
        space.start(*this);
        // The largest priority settled so far: a lower bound on the optimum
        // (every one settled is at most the optimum), reported as progress.
        double frontier = 0.0;
        while (!heap_.empty()) {
            std::pop_heap(heap_.begin(), heap_.end(), Later{});
            const Entry e = heap_.back();
            heap_.pop_back();
            double g = e.cost;
            if constexpr (kGraph) {
                Node& n = nodes_[e.id];
                if (n.closed || e.cost > n.dist + space.lowerBound(e.id)) continue;  // stale entry
                n.closed = 1;
                g = n.dist;
            }
            frontier = std::max(frontier, e.cost);
            if (space.isGoal(e.id)) return found(space, e.id, g);

            ++expanded_;
            const Expansion x = space.expand(e.id, g, *this);
            if (x.stop != SearchLimits::Stop::None) return giveUp(x.stop, space.tasksCompleted());
            const auto stop = limits_.afterExpansion(expanded_, frontier, space.bytes() + bytes(), x.moves);
            if (stop != SearchLimits::Stop::None) return giveUp(stop, space.tasksCompleted());
        }
        if (incumbent) {
            // Nothing cheaper than the incumbent: it is optimal.
            result_.valid = true;
            result_.optimal = true;
            result_.cost = incumbent->cost;
            result_.plan = incumbent->plan;
            result_.tasksCompleted = space.numTasks();
            result_.stopReason = "optimal plan found";
            return finish();
        }
        markProvedInfeasible(result_, space.tasksCompleted());
        return finish();
    }

private:
    void push(double priority, std::uint32_t id) {
        if constexpr (kGraph)
            heap_.push_back({priority, seq_++, id});
        else
            heap_.push_back({priority, id});
        std::push_heap(heap_.begin(), heap_.end(), Later{});
    }

    /// The goal `id` popped at cost `g`: the plan, from the parent links.
    template <class Space>
    Result found(const Space& space, std::uint32_t id, double g) {
        for (; nodes_[id].parent != kNoParent; id = nodes_[id].parent) result_.plan.push_back(space.site(id));
        std::reverse(result_.plan.begin(), result_.plan.end());
        result_.valid = true;
        result_.optimal = true;
        result_.cost = g;
        result_.tasksCompleted = space.numTasks();
        result_.stopReason = "optimal plan found";
        return finish();
    }

    Result finish() {
        result_.evaluations = expanded_;
        result_.states = states();
        result_.timeS = limits_.elapsed();
        return std::move(result_);
    }

    SearchLimits& limits_;
    Result result_;
    std::vector<Node> nodes_;
    std::vector<Entry> heap_;
    std::uint64_t seq_ = 0;
    std::uint64_t expanded_ = 0;
};

/// `exact` and its seen-set form.
using GraphSearch = BestFirstSearch<true>;
/// `ucs`.
using TreeSearch = BestFirstSearch<false>;

}  // namespace missionplan::detail
