#pragma once
// Checking a roadmap against the workspace it is meant for: what a roadmap
// read back from a cache must pass before it is used (a file can be edited,
// corrupted or copied from another map and still parse).

#include <cstddef>
#include <string>

#include "geometry/Roadmap.h"
#include "geometry/RoadmapBuilder.h"
#include "geometry/Workspace.h"

namespace missionplan::geometry {

/// Empty when the roadmap passes, else the first reason it does not:
/// a vertex off the map or inside an obstacle, an edge whose length is not
/// the distance between its ends, or (for `edgeSamples` edges spread evenly
/// over the list, all of them when 0 or more than there are) an edge along
/// which the robot would touch an obstacle. Every vertex and every length
/// is checked; the motion check, the costly part, may be sampled (checking
/// all of a 17,000-edge roadmap takes about 15 ms). Each of `required` (the
/// start and the sites the roadmap was built for) must be a vertex, exactly.
std::string checkRoadmap(const Roadmap& roadmap, const Workspace& workspace, std::size_t edgeSamples,
                         const std::vector<NamedPoint>& required = {});

}  // namespace missionplan::geometry
