#include "geometry/CostMatrixBuilder.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <queue>
#include <thread>
#include <unordered_map>

#include "common/Error.h"
#include "common/Suggest.h"

namespace missionplan::geometry {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kIgnoreKeepout = -2;  // a search that ignores every keep-out region
constexpr int kNoDisc = -1;         // a search that lifts no avoided site's disc

std::string fmt(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", v);
    return buf;
}

struct Edge {
    int a = 0;
    int b = 0;
    double length = 0.0;
    bool keepout = false;  // enters a keep-out region of the workspace
    int discBegin = 0;     // the avoided sites' discs it enters: discHits[discBegin, discEnd)
    int discEnd = 0;
};

// The roadmap plus the start and sites ("terminals", nodes N..N+T-1) and their
// attachment edges, with what keep-out each edge enters.
class SearchGraph {
public:
    SearchGraph(const Workspace& ws, const std::vector<Disc>& discs) : ws_(ws), discs_(discs) {}

    int addEdge(int a, int b, Point2 pa, Point2 pb) {
        Edge e{a, b, distance(pa, pb), ws_.keepout().segmentEnters(pa, pb), static_cast<int>(discHits_.size()), 0};
        for (std::size_t d = 0; d < discs_.size(); ++d)
            if (segmentPointDistance(pa, pb, discs_[d].center) < discs_[d].radius)
                discHits_.push_back(static_cast<int>(d));
        e.discEnd = static_cast<int>(discHits_.size());
        edges_.push_back(e);
        return static_cast<int>(edges_.size()) - 1;
    }

    // May a search that lifts disc `own` use edge e?
    bool usable(int e, int own) const {
        if (own == kIgnoreKeepout) return true;
        const Edge& x = edges_[static_cast<std::size_t>(e)];
        if (x.keepout) return false;
        for (int k = x.discBegin; k < x.discEnd; ++k)
            if (discHits_[static_cast<std::size_t>(k)] != own) return false;
        return true;
    }

    // May a path of a search lifting disc `own` go straight from a to b?
    bool visible(Point2 a, Point2 b, int own) const {
        if (!ws_.segmentFree(a, b)) return false;
        if (own == kIgnoreKeepout) return true;
        if (ws_.keepout().segmentEnters(a, b)) return false;
        for (std::size_t d = 0; d < discs_.size(); ++d)
            if (static_cast<int>(d) != own && segmentPointDistance(a, b, discs_[d].center) < discs_[d].radius)
                return false;
        return true;
    }

    void finish(int numNodes) {
        start_.assign(static_cast<std::size_t>(numNodes) + 1, 0);
        for (const Edge& e : edges_) {
            ++start_[static_cast<std::size_t>(e.a) + 1];
            ++start_[static_cast<std::size_t>(e.b) + 1];
        }
        std::partial_sum(start_.begin(), start_.end(), start_.begin());
        adj_.assign(2 * edges_.size(), 0);
        std::vector<int> fill(start_.begin(), start_.end() - 1);
        for (std::size_t i = 0; i < edges_.size(); ++i) {
            adj_[static_cast<std::size_t>(fill[static_cast<std::size_t>(edges_[i].a)]++)] = static_cast<int>(i);
            adj_[static_cast<std::size_t>(fill[static_cast<std::size_t>(edges_[i].b)]++)] = static_cast<int>(i);
        }
    }

    struct Tree {
        std::vector<double> dist;
        std::vector<int> prevEdge;
    };

    Tree dijkstra(int source, int own) const {
        const std::size_t n = start_.size() - 1;
        Tree t{std::vector<double>(n, kInf), std::vector<int>(n, -1)};
        using Item = std::pair<double, int>;
        std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
        t.dist[static_cast<std::size_t>(source)] = 0.0;
        open.emplace(0.0, source);
        while (!open.empty()) {
            const auto [d, u] = open.top();
            open.pop();
            if (d > t.dist[static_cast<std::size_t>(u)]) continue;
            for (int k = start_[static_cast<std::size_t>(u)]; k < start_[static_cast<std::size_t>(u) + 1]; ++k) {
                const int e = adj_[static_cast<std::size_t>(k)];
                if (!usable(e, own)) continue;
                const Edge& x = edges_[static_cast<std::size_t>(e)];
                const int v = x.a == u ? x.b : x.a;
                const double nd = d + x.length;
                if (nd < t.dist[static_cast<std::size_t>(v)]) {
                    t.dist[static_cast<std::size_t>(v)] = nd;
                    t.prevEdge[static_cast<std::size_t>(v)] = e;
                    open.emplace(nd, v);
                }
            }
        }
        return t;
    }

    // Nodes from the tree's source to `target`.
    std::vector<int> nodePath(const Tree& t, int target) const {
        std::vector<int> nodes{target};
        for (int v = target; t.prevEdge[static_cast<std::size_t>(v)] >= 0;) {
            const Edge& x = edges_[static_cast<std::size_t>(t.prevEdge[static_cast<std::size_t>(v)])];
            v = x.a == v ? x.b : x.a;
            nodes.push_back(v);
        }
        std::reverse(nodes.begin(), nodes.end());
        return nodes;
    }

private:
    const Workspace& ws_;
    const std::vector<Disc>& discs_;
    std::vector<Edge> edges_;
    std::vector<int> discHits_;
    std::vector<int> start_;  // CSR offsets
    std::vector<int> adj_;    // CSR edge ids
};

// Runs fn(0), ..., fn(count - 1) on up to `threads` threads, taking indices in
// order from a shared counter. fn must not throw.
template <class Fn>
void parallelFor(std::size_t count, int threads, Fn fn) {
    const std::size_t workers = std::min<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), count);
    if (workers <= 1) {
        for (std::size_t i = 0; i < count; ++i) fn(i);
        return;
    }
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (std::size_t i; (i = next.fetch_add(1)) < count;) fn(i);
    };
    std::vector<std::thread> pool;
    for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
}

/// The sites' names in res.names and the avoided ones in res.avoided;
/// a name given twice or an unknown avoided site is an InputError.
void nameSites(const std::vector<NamedPoint>& sites, const std::vector<std::string>& avoid, CostMatrixResult& res) {
    std::unordered_map<std::string, int> index;
    for (std::size_t i = 0; i < sites.size(); ++i) {
        res.names.push_back(sites[i].name);
        if (!index.emplace(sites[i].name, static_cast<int>(i)).second)
            throw InputError(sites[i].name, "site " + sites[i].name + " is given twice");
    }
    res.avoided.assign(sites.size(), false);
    for (const std::string& a : avoid) {
        auto it = index.find(a);
        if (it == index.end()) throw InputError("avoid", "unknown site '" + a + "'" + didYouMean(a, res.names));
        res.avoided[static_cast<std::size_t>(it->second)] = true;
    }
}

/// Terminal t (0 the start, 1 + i site i) that is not avoided must not lie
/// in a keep-out region or within the keep-out radius of an avoided site.
void requireOutsideKeepouts(const Workspace& ws, const std::vector<Point2>& pts, const std::vector<NamedPoint>& sites,
                            const std::vector<bool>& avoided, double avoidRadius) {
    for (std::size_t t = 0; t < pts.size(); ++t) {
        if (t > 0 && avoided[t - 1]) continue;
        const std::string what = t == 0 ? "the start" : "site " + sites[t - 1].name;
        const std::string name = t == 0 ? "start" : sites[t - 1].name;
        const std::string where = what + " at (" + fmt(pts[t].x) + ", " + fmt(pts[t].y) + ")";
        if (ws.keepout().contains(pts[t])) throw InputError(name, where + " is inside a keep-out region");
        for (std::size_t i = 0; i < sites.size(); ++i)
            if (avoided[i] && distance(pts[t], pts[i + 1]) < avoidRadius)
                throw InputError(name, where + " is within the keep-out radius (" + fmt(avoidRadius) +
                                           ") of the avoided site " + sites[i].name);
    }
}

/// Each terminal's attachment edges (nodes N + t): straight, collision-free
/// edges to its nearest roadmap vertices until k of them are usable by the
/// terminal's own search (looking past the shortlist of the nearest
/// max(4k, 50) only until a first usable one).
void attachTerminals(SearchGraph& graph, const Workspace& ws, const std::vector<Point2>& verts,
                     const std::vector<Point2>& pts, const std::vector<int>& own, int k) {
    const int N = static_cast<int>(verts.size());
    const std::size_t shortlist = std::min<std::size_t>(verts.size(), static_cast<std::size_t>(std::max(4 * k, 50)));
    std::vector<int> order(verts.size());
    for (std::size_t t = 0; t < pts.size(); ++t) {
        const Point2 p = pts[t];
        std::iota(order.begin(), order.end(), 0);
        auto closer = [&](int a, int b) {
            const double da = distance(p, verts[static_cast<std::size_t>(a)]),
                         db = distance(p, verts[static_cast<std::size_t>(b)]);
            return da < db || (da == db && a < b);
        };
        std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(shortlist), order.end(), closer);
        bool sorted = false;
        int usable = 0;
        for (std::size_t c = 0; c < order.size() && usable < k; ++c) {
            if (c == shortlist) {
                if (usable > 0) break;  // beyond the shortlist only until a first usable edge
                if (!sorted) std::sort(order.begin() + static_cast<std::ptrdiff_t>(shortlist), order.end(), closer);
                sorted = true;
            }
            const Point2 q = verts[static_cast<std::size_t>(order[c])];
            if (!ws.segmentFree(p, q)) continue;
            const int e = graph.addEdge(N + static_cast<int>(t), order[c], p, q);
            if (graph.usable(e, own[t])) ++usable;
        }
    }
}

/// Every site that is not avoided is reachable from the start (node N;
/// `fromStart` its search); else an InputError naming the first that is not,
/// and whether the keep-outs are the cause (`keepouts`: there are some).
void requireReachable(const SearchGraph& graph, std::size_t N, const SearchGraph::Tree& fromStart,
                      const std::vector<NamedPoint>& sites, const std::vector<bool>& avoided, bool keepouts) {
    for (std::size_t i = 0; i < sites.size(); ++i) {
        if (avoided[i] || std::isfinite(fromStart.dist[N + 1 + i])) continue;
        const std::string& name = sites[i].name;
        const bool keepoutIsCause =
            keepouts && std::isfinite(graph.dijkstra(static_cast<int>(N), kIgnoreKeepout).dist[N + 1 + i]);
        throw InputError(name, name + " is unreachable from the start" +
                                   std::string(keepoutIsCause ? " without entering a keep-out region" : ""));
    }
}

/// The matrices from the legs computed once each (S -> i, and i -> j for
/// i < j): j -> i is the reverse of i -> j, i -> i costs 0.
void fillSymmetric(CostMatrixResult& res, const std::vector<Point2>& pts, const std::vector<char>& ok) {
    const std::size_t un = res.names.size();
    res.reachable.assign(un * un, false);
    for (std::size_t i = 0; i < un; ++i) {
        res.costs[i * un + i] = 0.0;
        res.paths[i * un + i] = Path({pts[i + 1]});
        res.reachable[i * un + i] = true;
        for (std::size_t j = i + 1; j < un; ++j) {
            res.costs[j * un + i] = res.costs[i * un + j];
            res.paths[j * un + i] = res.paths[i * un + j].reversed();
            res.reachable[i * un + j] = res.reachable[j * un + i] = ok[i * un + j] != 0;
        }
    }
}

}  // namespace

CostMatrixBuilder::CostMatrixBuilder(const Workspace& workspace, const Roadmap& roadmap, CostOptions options)
    : workspace_(workspace), roadmap_(roadmap), options_(std::move(options)) {
    if (options_.kAttach < 1) throw InputError("k_attach", "must be at least 1");
    if (!(options_.avoidRadius >= 0.0) || !std::isfinite(options_.avoidRadius))
        throw InputError("avoid_radius", "must be finite and >= 0");
    for (const Disc& d : options_.keepoutDiscs)
        if (!std::isfinite(d.center.x) || !std::isfinite(d.center.y) || !(d.radius >= 0.0) || !std::isfinite(d.radius))
            throw InputError("keepout_discs", "expected finite (x, y, radius) with radius >= 0");
    if (options_.threads < 0) throw InputError("threads", "must be >= 0");
    if (options_.threads == 0)
        options_.threads = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 8u));
}

CostMatrixResult CostMatrixBuilder::compute(Point2 start, const std::vector<NamedPoint>& sites) const {
    const auto t0 = std::chrono::steady_clock::now();
    const Workspace& ws = workspace_;
    const int n = static_cast<int>(sites.size());
    const auto un = static_cast<std::size_t>(n);

    CostMatrixResult res;
    nameSites(sites, options_.avoid, res);

    // Points: terminal 0 is the start, 1 + i is site i.
    std::vector<Point2> pts{start};
    for (const NamedPoint& s : sites) pts.push_back(s.point);
    ws.requireValid("start", "the start", start);
    for (const NamedPoint& s : sites) ws.requireValid(s.name, "site " + s.name, s.point);

    std::vector<Disc> discs;
    std::vector<int> own(un + 1, kNoDisc);  // the disc a search from each terminal lifts
    for (std::size_t i = 0; i < un; ++i)
        if (res.avoided[i]) {
            own[i + 1] = static_cast<int>(discs.size());
            discs.push_back({pts[i + 1], options_.avoidRadius});
        }
    discs.insert(discs.end(), options_.keepoutDiscs.begin(), options_.keepoutDiscs.end());
    requireOutsideKeepouts(ws, pts, sites, res.avoided, options_.avoidRadius);

    // The graph: roadmap edges, then each terminal's attachment edges.
    const std::vector<Point2>& verts = roadmap_.vertices();
    const int N = static_cast<int>(verts.size());
    SearchGraph graph(ws, discs);
    for (const RoadmapEdge& e : roadmap_.edges())
        graph.addEdge(e.a, e.b, verts[static_cast<std::size_t>(e.a)], verts[static_cast<std::size_t>(e.b)]);
    attachTerminals(graph, ws, verts, pts, own, options_.kAttach);
    graph.finish(N + n + 1);

    std::vector<SearchGraph::Tree> trees(un + 1);
    parallelFor(un + 1, options_.threads,
                [&](std::size_t t) { trees[t] = graph.dijkstra(N + static_cast<int>(t), own[t]); });

    requireReachable(graph, verts.size(), trees[0], sites, res.avoided, !ws.keepout().empty() || !discs.empty());

    // A leg a -> b (terminals) taken from the search of terminal `from` (a or b).
    auto leg = [&](std::size_t a, std::size_t b, std::size_t from, double& cost, Path& path) {
        const std::size_t to = from == a ? b : a;
        const SearchGraph::Tree& tree = trees[from];
        if (!std::isfinite(tree.dist[static_cast<std::size_t>(N) + to])) {
            cost = kInf;
            path = Path();
            return false;
        }
        std::vector<Point2> pp;
        for (int v : graph.nodePath(tree, N + static_cast<int>(to)))
            pp.push_back(v >= N ? pts[static_cast<std::size_t>(v - N)] : verts[static_cast<std::size_t>(v)]);
        path = Path(std::move(pp));
        if (options_.shortcut) {
            const int lifted = own[from];
            auto visible = [&graph, lifted](Point2 x, Point2 y) { return graph.visible(x, y, lifted); };
            path = path.shortcut(visible);
            if (options_.tighten) path = path.tighten(visible).shortcut(visible);
        }
        if (from != a) path = path.reversed();
        cost = path.length();
        return true;
    };
    auto isAvoided = [&](std::size_t t) { return t > 0 && res.avoided[t - 1]; };

    res.startCosts.assign(un, kInf);
    res.startPaths.assign(un, Path());
    res.costs.assign(un * un, kInf);
    res.paths.assign(un * un, Path());
    std::vector<char> startOk(un, 0), ok(un * un, 0);  // not vector<bool>: written from several threads
    // Legs: S -> i for each i, then i -> j for i < j (j -> i is the reverse).
    std::vector<std::pair<std::size_t, std::size_t>> legs;
    for (std::size_t i = 0; i < un; ++i) legs.emplace_back(0, i + 1);
    for (std::size_t i = 0; i < un; ++i)
        for (std::size_t j = i + 1; j < un; ++j) legs.emplace_back(i + 1, j + 1);
    parallelFor(legs.size(), options_.threads, [&](std::size_t k) {
        const auto [a, b] = legs[k];
        const std::size_t from = isAvoided(b) && !isAvoided(a) ? b : a;
        if (a == 0) {
            startOk[b - 1] = leg(a, b, from, res.startCosts[b - 1], res.startPaths[b - 1]);
            return;
        }
        const std::size_t i = a - 1, j = b - 1;
        ok[i * un + j] = leg(a, b, from, res.costs[i * un + j], res.paths[i * un + j]);
    });
    res.startReachable.assign(startOk.begin(), startOk.end());
    fillSymmetric(res, pts, ok);
    res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
}

}  // namespace missionplan::geometry
