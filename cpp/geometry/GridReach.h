#pragma once
// Exact reachability on a lattice, for when the roadmap leaves a site
// unconnected: a sampled roadmap can miss a narrow way, a grid search over
// the whole free space cannot (at its resolution). If the search finds a
// way, the roadmap is connected along it; if it proves there is none, the
// site is unreachable and the message says how it was proved.

#include <cstddef>
#include <string>
#include <vector>

#include "geometry/Point2.h"
#include "geometry/Roadmap.h"
#include "geometry/RoadmapBuilder.h"
#include "geometry/Workspace.h"

namespace missionplan::geometry {

struct GridReach {
    bool reachable = false;
    /// Searched every lattice node reachable from the start (so `reachable`
    /// false is a proof at this resolution), rather than stopping at maxNodes.
    bool exhausted = false;
    /// from ... to, each step a valid motion for the robot's disc (shortened
    /// where a straight motion is valid), when reachable.
    std::vector<Point2> path;
    std::size_t nodes = 0;  ///< lattice nodes found valid
    double cell = 0.0;
};

/// A* over the lattice from + cell * (i, j), 8-connected: a node counts when
/// the robot's disc is valid there, a step when the straight motion is
/// valid; the goal is reached from any node with a valid motion to `to`.
/// Stops (exhausted = false) after maxNodes valid nodes.
GridReach gridReach(const Workspace& ws, Point2 from, Point2 to, double cell, std::size_t maxNodes);

/// The roadmap with each required point (i >= 1) that is not in the start's
/// component connected to required[0] along a gridReach path, where one
/// exists; stats.unconnected then lists only the others, and `reasons[name]`
/// (same order as stats.unconnected) says why each is unreachable.
Roadmap connectByGrid(const Roadmap& roadmap, const Workspace& ws, const std::vector<NamedPoint>& required, double cell,
                      std::size_t maxNodes, std::vector<std::string>& reasons);

}  // namespace missionplan::geometry
