#pragma once
// Private to the exact solvers: the priority queue's entries and the per-state
// bookkeeping of a Dijkstra (or A*) search with lazy deletion, and of a tree
// search that pushes every node once (BestFirstSearch.h).

#include <cstdint>

#include "solve/KeyTable.h"

namespace missionplan::detail {

constexpr std::uint32_t kNoParent = KeyTable::npos;

/// A queue entry; lazy deletion, so a state may appear more than once.
struct Entry {
    double cost;        ///< the priority: cost so far (plus the bound, for A*)
    std::uint64_t seq;  ///< insertion order, breaks ties so plans are reproducible
    std::uint32_t id;
};

/// Per state: best known cost, the state it was reached from, settled or not.
struct Node {
    double dist;
    std::uint32_t parent;
    std::uint32_t closed;
};

/// A tree search's queue entry: every node is pushed exactly once, so its id
/// is its insertion order and breaks ties as Entry::seq does.
struct TreeEntry {
    double cost;  ///< the cost so far
    std::uint32_t id;
};

/// A tree search's node: its cost is in its one entry.
struct TreeNode {
    std::uint32_t parent;
};

/// The heap order: least cost first, then first inserted.
struct Later {
    bool operator()(const Entry& a, const Entry& b) const noexcept {
        return a.cost > b.cost || (a.cost == b.cost && a.seq > b.seq);
    }
    bool operator()(const TreeEntry& a, const TreeEntry& b) const noexcept {
        return a.cost > b.cost || (a.cost == b.cost && a.id > b.id);
    }
};

}  // namespace missionplan::detail
