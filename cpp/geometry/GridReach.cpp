#include "geometry/GridReach.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <queue>
#include <unordered_map>

#include "common/Error.h"

namespace missionplan::geometry {

namespace {

std::uint64_t keyOf(long i, long j) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32) | static_cast<std::uint32_t>(j);
}

struct Node {
    long i, j;
    std::uint64_t parent;
    double g;
    bool valid;
    bool closed;
};

// Fewer points along the same way: from each point, the farthest later one
// (within a window) reachable by one valid straight motion.
std::vector<Point2> shorten(const Workspace& ws, const std::vector<Point2>& p) {
    if (p.size() <= 2) return p;
    std::vector<Point2> out{p.front()};
    std::size_t i = 0;
    while (i + 1 < p.size()) {
        std::size_t next = i + 1;
        for (std::size_t j = std::min(p.size() - 1, i + 256); j > i + 1; --j)
            if (ws.segmentFree(p[i], p[j])) {
                next = j;
                break;
            }
        out.push_back(p[next]);
        i = next;
    }
    return out;
}

std::string metres(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

}  // namespace

GridReach gridReach(const Workspace& ws, Point2 from, Point2 to, double cell, std::size_t maxNodes) {
    if (!(cell > 0.0) || !std::isfinite(cell)) throw InputError("cell", "must be a positive number of metres");
    GridReach out;
    out.cell = cell;
    if (!ws.isValid(from) || !ws.isValid(to)) {
        out.exhausted = true;
        return out;
    }
    if (ws.segmentFree(from, to)) {
        out.reachable = out.exhausted = true;
        out.path = {from, to};
        return out;
    }
    const Rect& b = ws.bounds();
    const long iMin = static_cast<long>(std::floor((b.xmin - from.x) / cell)) - 1;
    const long iMax = static_cast<long>(std::ceil((b.xmax - from.x) / cell)) + 1;
    const long jMin = static_cast<long>(std::floor((b.ymin - from.y) / cell)) - 1;
    const long jMax = static_cast<long>(std::ceil((b.ymax - from.y) / cell)) + 1;
    auto point = [&](long i, long j) {
        return Point2{from.x + static_cast<double>(i) * cell, from.y + static_cast<double>(j) * cell};
    };

    std::unordered_map<std::uint64_t, Node> nodes;
    using Entry = std::pair<double, std::uint64_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    const std::uint64_t start = keyOf(0, 0);
    nodes[start] = {0, 0, start, 0.0, true, false};
    open.push({distance(from, to), start});
    out.nodes = 1;
    std::uint64_t goalParent = 0;
    bool found = false;
    static const int di[8] = {1, -1, 0, 0, 1, 1, -1, -1};
    static const int dj[8] = {0, 0, 1, -1, 1, -1, 1, -1};
    while (!open.empty()) {
        const std::uint64_t k = open.top().second;
        open.pop();
        Node& n = nodes[k];
        if (n.closed) continue;
        n.closed = true;
        const Point2 p = point(n.i, n.j);
        if (distance(p, to) <= 2.0 * cell && ws.segmentFree(p, to)) {
            goalParent = k;
            found = true;
            break;
        }
        const long ni = n.i, nj = n.j;
        const double ng = n.g;
        for (int d = 0; d < 8; ++d) {
            const long i = ni + di[d], j = nj + dj[d];
            if (i < iMin || i > iMax || j < jMin || j > jMax) continue;
            const std::uint64_t key = keyOf(i, j);
            auto it = nodes.find(key);
            if (it == nodes.end()) {
                const bool valid = ws.isValid(point(i, j));
                it = nodes.emplace(key, Node{i, j, 0, INFINITY, valid, false}).first;
                if (valid && ++out.nodes > maxNodes) return out;  // gave up: neither way proved
            }
            Node& m = it->second;
            if (!m.valid || m.closed) continue;
            const Point2 q = point(i, j);
            const double g = ng + distance(p, q);
            if (g >= m.g) continue;
            if (!ws.segmentFree(p, q)) continue;
            m.g = g;
            m.parent = k;
            open.push({g + distance(q, to), key});
        }
    }
    out.exhausted = true;
    if (!found) return out;
    std::vector<Point2> path{to};
    for (std::uint64_t k = goalParent;; k = nodes[k].parent) {
        const Node& n = nodes[k];
        path.push_back(point(n.i, n.j));
        if (k == start) break;
    }
    path.back() = from;  // exactly the start (point(0, 0) is from)
    std::reverse(path.begin(), path.end());
    out.path = shorten(ws, path);
    out.reachable = true;
    return out;
}

Roadmap connectByGrid(const Roadmap& roadmap, const Workspace& ws, const std::vector<NamedPoint>& required, double cell,
                      std::size_t maxNodes, std::vector<std::string>& reasons) {
    reasons.clear();
    const RoadmapStats& st = roadmap.stats();
    if (st.unconnected.empty() || required.empty()) return roadmap;
    std::vector<Point2> vertices = roadmap.vertices();
    std::vector<RoadmapEdge> edges = roadmap.edges();
    auto vertexOf = [&](Point2 p) {
        for (std::size_t v = 0; v < vertices.size(); ++v)
            if (vertices[v].x == p.x && vertices[v].y == p.y) return static_cast<int>(v);
        vertices.push_back(p);
        return static_cast<int>(vertices.size()) - 1;
    };
    RoadmapStats stats = st;
    stats.unconnected.clear();
    const int startVertex = vertexOf(required[0].point);
    for (const std::string& name : st.unconnected) {
        auto it =
            std::find_if(required.begin() + 1, required.end(), [&](const NamedPoint& p) { return p.name == name; });
        if (it == required.end()) {
            stats.unconnected.push_back(name);
            reasons.push_back("");
            continue;
        }
        const GridReach r = gridReach(ws, required[0].point, it->point, cell, maxNodes);
        if (r.reachable) {
            int prev = startVertex;
            for (std::size_t k = 1; k < r.path.size(); ++k) {
                const int v = k + 1 == r.path.size() ? vertexOf(it->point) : static_cast<int>(vertices.size());
                if (k + 1 != r.path.size()) vertices.push_back(r.path[k]);
                edges.push_back(
                    {prev, v,
                     distance(vertices[static_cast<std::size_t>(prev)], vertices[static_cast<std::size_t>(v)])});
                prev = v;
            }
            ++stats.bridgeEdges;
            continue;
        }
        stats.unconnected.push_back(name);
        reasons.push_back(r.exhausted ? "no way for the robot's disc from the start on a " + metres(cell) +
                                            " m grid over the whole free space (" + std::to_string(r.nodes) +
                                            " free grid points reachable from the start)"
                                      : "");
    }
    return Roadmap(std::move(vertices), std::move(edges), std::move(stats));
}

}  // namespace missionplan::geometry
