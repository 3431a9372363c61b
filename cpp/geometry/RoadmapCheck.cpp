#include "geometry/RoadmapCheck.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <utility>
#include <vector>

namespace missionplan::geometry {

namespace {

std::string at(Point2 p) {
    char buf[80];
    std::snprintf(buf, sizeof buf, "(%.6g, %.6g)", p.x, p.y);
    return buf;
}

std::uint64_t bits(double x) {
    std::uint64_t b = 0;
    std::memcpy(&b, &x, sizeof b);
    return b;
}

}  // namespace

std::string checkRoadmap(const Roadmap& roadmap, const Workspace& workspace, std::size_t edgeSamples,
                         const std::vector<NamedPoint>& required) {
    const std::vector<Point2>& v = roadmap.vertices();
    if (!required.empty()) {
        std::vector<std::pair<std::uint64_t, std::uint64_t>> xs;
        xs.reserve(v.size());
        for (const Point2& p : v) xs.emplace_back(bits(p.x), bits(p.y));
        std::sort(xs.begin(), xs.end());
        for (const NamedPoint& r : required)
            if (!std::binary_search(xs.begin(), xs.end(), std::make_pair(bits(r.point.x), bits(r.point.y))))
                return r.name + " at " + at(r.point) +
                       " is not a vertex of the roadmap (it was built for other points)";
    }
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (!std::isfinite(v[i].x) || !std::isfinite(v[i].y)) return "vertex " + std::to_string(i) + " is not finite";
        if (!workspace.isValid(v[i]))
            return "vertex " + std::to_string(i) + " at " + at(v[i]) + " is off the map or inside an obstacle";
    }
    const std::vector<RoadmapEdge>& e = roadmap.edges();
    for (std::size_t i = 0; i < e.size(); ++i) {
        // The builder stores distance(a, b) itself, and the file keeps 17
        // digits, so a faithful file gives back the same double.
        const double d = distance(v[static_cast<std::size_t>(e[i].a)], v[static_cast<std::size_t>(e[i].b)]);
        if (std::abs(d - e[i].length) > 1e-9 * (1.0 + d))
            return "edge " + std::to_string(i) + " has length " + std::to_string(e[i].length) + " but its ends are " +
                   std::to_string(d) + " apart";
    }
    const std::size_t m = e.size();
    const std::size_t samples = edgeSamples == 0 || edgeSamples > m ? m : edgeSamples;
    for (std::size_t k = 0; k < samples; ++k) {
        const std::size_t i = samples == m ? k : k * m / samples;
        const Point2 a = v[static_cast<std::size_t>(e[i].a)], b = v[static_cast<std::size_t>(e[i].b)];
        if (!workspace.segmentFree(a, b))
            return "edge " + std::to_string(i) + " from " + at(a) + " to " + at(b) + " crosses an obstacle";
    }
    return {};
}

}  // namespace missionplan::geometry
