#pragma once
// Travel costs between the start and the sites over a roadmap.
//
// The start and each site are attached to their k nearest roadmap vertices
// with collision-free edges; one single-source Dijkstra runs from the start
// and from each site (n + 1 runs); each leg's roadmap path is then shortened
// against the collision checker (greedy shortcutting, then tightening), and
// the shortened length is the leg's cost. Costs are symmetric by
// construction: leg i -> j (i < j) is computed once and j -> i is its reverse.
//
// Keep-out: the search skips roadmap and attachment edges that enter a
// keep-out region of the workspace or the keep-out disc (options.avoidRadius)
// of an avoided site (and options.keepoutDiscs), and shortening never cuts
// into them either.
//
// Avoided sites are never visited by a valid plan, so their own entries are
// informative only: a leg to or from an avoided site A is searched with A's
// own disc lifted (the other regions still apply), so it is normally finite.
// Entries that are still unreachable (e.g. between two avoided sites whose
// discs overlap) are +infinity with an empty path; `reachable` says which, and
// the caller decides (a Problem needs finite costs: substitute a large one).

#include <string>
#include <vector>

#include "common/CostMatrix.h"
#include "geometry/Path.h"
#include "geometry/Roadmap.h"
#include "geometry/RoadmapBuilder.h"
#include "geometry/Workspace.h"

namespace missionplan::geometry {

struct CostOptions {
    /// Roadmap vertices each point is attached to.
    int kAttach = 10;
    /// Shorten each leg's path (else the cost is the roadmap path's length).
    bool shortcut = true;
    /// Also pull the shortcut path's corners tight (needs shortcut).
    bool tighten = true;
    /// Names of sites to avoid (the spec's `avoid`) and the keep-out radius
    /// around each of them, metres.
    std::vector<std::string> avoid;
    double avoidRadius = 0.0;
    /// Further keep-out discs that are not sites (for example a passage the
    /// simulated robot found blocked and routes around). They are never lifted.
    std::vector<Disc> keepoutDiscs;
    /// Threads for the searches and legs (0: one per hardware thread, at most
    /// 8). The result does not depend on it.
    int threads = 0;
};

struct CostMatrixResult {
    std::vector<std::string> names;    ///< the sites, in input order
    std::vector<double> startCosts;    ///< n: c(S, i)
    std::vector<double> costs;         ///< n*n row-major: c(i, j), 0 on the diagonal
    std::vector<Path> startPaths;      ///< n: S -> i
    std::vector<Path> paths;           ///< n*n row-major: i -> j (the diagonal holds one point)
    std::vector<bool> avoided;         ///< n
    std::vector<bool> startReachable;  ///< n
    std::vector<bool> reachable;       ///< n*n
    double seconds = 0.0;

    int numSites() const noexcept { return static_cast<int>(names.size()); }
    /// The costs as the solvers' container (infinite entries are kept as they are).
    CostMatrix toCostMatrix() const { return CostMatrix(startCosts, costs); }
};

class CostMatrixBuilder {
public:
    /// Throws InputError for bad options.
    CostMatrixBuilder(const Workspace& workspace, const Roadmap& roadmap, CostOptions options);

    /// Throws InputError naming the point: the start or a site off the map,
    /// inside an obstacle, or (unless avoided) inside a keep-out region; a
    /// site that is not avoided and cannot be reached from the start
    /// ("R2 is unreachable from the start"); an unknown or repeated name.
    CostMatrixResult compute(Point2 start, const std::vector<NamedPoint>& sites) const;

private:
    const Workspace& workspace_;
    const Roadmap& roadmap_;
    CostOptions options_;
};

}  // namespace missionplan::geometry
