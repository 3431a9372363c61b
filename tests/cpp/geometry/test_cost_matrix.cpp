// CostMatrixBuilder: bounds, symmetry, the triangle inequality, known
// shortest paths, keep-out regions and avoided sites, named errors, and the
// performance target (200 x 200 cells, 1000 milestones, 20 sites).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <random>

#include "common/Error.h"
#include "geometry/CostMatrixBuilder.h"

using namespace missionplan;
using namespace missionplan::geometry;

namespace {

struct Scene {
    Workspace ws;
    Roadmap roadmap;
};

Scene build(Workspace ws, Point2 start, const std::vector<NamedPoint>& sites, int milestones = 600,
            std::uint32_t seed = 1) {
    std::vector<NamedPoint> req{{"start", start}};
    req.insert(req.end(), sites.begin(), sites.end());
    RoadmapParams p;
    p.milestones = milestones;
    p.seed = seed;
    Roadmap r = RoadmapBuilder(ws, p).build(req);
    return {std::move(ws), std::move(r)};
}

// A 10 x 10 room with a few boxes.
Workspace clutter() {
    Workspace ws({0, 0, 10, 10}, 0.3);
    ws.addBox({2, 2, 4, 4});
    ws.addBox({6, 1, 7, 6});
    ws.addBox({3, 6.5, 8, 7.5});
    ws.addPolygon({{1, 8}, {2, 9.5}, {0.5, 9.5}});
    return ws;
}

const std::vector<NamedPoint> kClutterSites{{"A", {1, 1}},   {"B", {5, 5}},   {"C", {9, 2}},
                                            {"D", {8.5, 9}}, {"E", {1.5, 5}}, {"F", {5, 8.5}}};

void expectPathValid(const Workspace& ws, const Path& path, Point2 from, Point2 to) {
    ASSERT_FALSE(path.empty());
    EXPECT_EQ(path.points().front(), from);
    EXPECT_EQ(path.points().back(), to);
    for (std::size_t k = 1; k < path.points().size(); ++k)
        EXPECT_TRUE(ws.motionValid(path.points()[k - 1], path.points()[k]));
}

}  // namespace

TEST(CostMatrix, BoundsSymmetryTriangleInequality) {
    const Point2 start{0.5, 5};
    const Scene s = build(clutter(), start, kClutterSites);
    const CostMatrixResult m = CostMatrixBuilder(s.ws, s.roadmap, {}).compute(start, kClutterSites);
    const std::size_t n = kClutterSites.size();
    ASSERT_EQ(m.costs.size(), n * n);
    for (std::size_t i = 0; i < n; ++i) {
        const Point2 pi = kClutterSites[i].point;
        EXPECT_GE(m.startCosts[i], distance(start, pi) - 1e-9);
        expectPathValid(s.ws, m.startPaths[i], start, pi);
        EXPECT_NEAR(m.startPaths[i].length(), m.startCosts[i], 1e-9);
        EXPECT_EQ(m.costs[i * n + i], 0.0);
        for (std::size_t j = 0; j < n; ++j) {
            if (i == j) continue;
            const Point2 pj = kClutterSites[j].point;
            EXPECT_EQ(m.costs[i * n + j], m.costs[j * n + i]);
            EXPECT_GE(m.costs[i * n + j], distance(pi, pj) - 1e-9);
            expectPathValid(s.ws, m.paths[i * n + j], pi, pj);
            for (std::size_t k = 0; k < n; ++k)
                EXPECT_LE(m.costs[i * n + k], 1.05 * (m.costs[i * n + j] + m.costs[j * n + k]) + 1e-9)
                    << i << " " << j << " " << k;
        }
    }
    // Where the straight line is free, the cost is the straight line.
    EXPECT_TRUE(s.ws.motionValid(kClutterSites[0].point, kClutterSites[4].point));
    EXPECT_NEAR(m.costs[0 * n + 4], distance(kClutterSites[0].point, kClutterSites[4].point), 1e-9);
    // The result does not depend on the number of threads.
    for (int threads : {1, 3}) {
        CostOptions o;
        o.threads = threads;
        const CostMatrixResult t = CostMatrixBuilder(s.ws, s.roadmap, o).compute(start, kClutterSites);
        EXPECT_EQ(t.costs, m.costs);
        EXPECT_EQ(t.startCosts, m.startCosts);
    }
    // Without shortening, costs are roadmap path lengths: never shorter.
    CostOptions raw;
    raw.shortcut = false;
    const CostMatrixResult r = CostMatrixBuilder(s.ws, s.roadmap, raw).compute(start, kClutterSites);
    for (std::size_t i = 0; i < n * n; ++i) EXPECT_GE(r.costs[i] + 1e-9, m.costs[i]);
}

TEST(CostMatrix, AroundAWallCloseToTheTrueShortestPath) {
    // A thin wall x in [4.95, 5.05], y in [0, 6]: the disc's centre must pass
    // over its top end at distance >= r. The true shortest length lies between
    // the path through (5, 6) and the one through (5, 6 + r) plus a sliver.
    Workspace ws({0, 0, 10, 10}, 0.3);
    ws.addBox({4.95, 0, 5.05, 6});
    const Point2 start{2, 2};
    const std::vector<NamedPoint> sites{{"A", {8, 2}}};
    const Scene s = build(std::move(ws), start, sites, 500);
    const CostMatrixResult m = CostMatrixBuilder(s.ws, s.roadmap, {}).compute(start, sites);
    const double lower = 2 * std::hypot(3.0, 4.0);
    const double upper = 2 * std::hypot(3.05, 4.3);
    EXPECT_GE(m.startCosts[0], lower);
    EXPECT_LE(m.startCosts[0], 1.03 * upper) << "true length at most " << upper;
}

TEST(CostMatrix, KeepoutDiscForcesALongerPathAroundIt) {
    Workspace ws({0, 0, 10, 10}, 0.3);
    const Point2 start{1, 5};
    const std::vector<NamedPoint> sites{{"A", {9, 5}}, {"L", {5, 5}}};
    Scene s = build(std::move(ws), start, sites, 500);
    CostOptions plain;
    const CostMatrixResult free = CostMatrixBuilder(s.ws, s.roadmap, plain).compute(start, sites);
    EXPECT_NEAR(free.startCosts[0], 8.0, 1e-9);

    // Avoiding site L with a keep-out radius of 1.5.
    CostOptions avoid;
    avoid.avoid = {"L"};
    avoid.avoidRadius = 1.5;
    const CostMatrixResult m = CostMatrixBuilder(s.ws, s.roadmap, avoid).compute(start, sites);
    const double around = 2 * std::sqrt(16 - 2.25) + 1.5 * (M_PI - 2 * std::acos(1.5 / 4.0));  // tangents + arc
    EXPECT_GE(m.startCosts[0], around - 1e-6);
    EXPECT_LE(m.startCosts[0], 1.08 * around);
    const Path& p = m.startPaths[0];
    for (std::size_t k = 1; k < p.points().size(); ++k)
        EXPECT_GE(segmentPointDistance(p.points()[k - 1], p.points()[k], {5, 5}), 1.5);
    EXPECT_TRUE(m.avoided[1]);
    // The avoided site's own entries are still computed (its disc lifted).
    EXPECT_TRUE(m.startReachable[1]);
    EXPECT_NEAR(m.startCosts[1], 4.0, 1e-9);
    EXPECT_NEAR(m.costs[0 * 2 + 1], 4.0, 1e-9);

    // The same through a keep-out disc on the workspace (e.g. a keepout mask).
    s.ws.addKeepoutDisc({5, 5}, 1.5);
    const CostMatrixResult k = CostMatrixBuilder(s.ws, s.roadmap, plain).compute(start, {sites[0]});
    EXPECT_NEAR(k.startCosts[0], m.startCosts[0], 0.05 * around);
    const Path& q = k.startPaths[0];
    for (std::size_t i = 1; i < q.points().size(); ++i)
        EXPECT_GE(segmentPointDistance(q.points()[i - 1], q.points()[i], {5, 5}), 1.5);
    // A site inside a keep-out region is an error, named.
    try {
        CostMatrixBuilder(s.ws, s.roadmap, plain).compute(start, sites);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "L");
        EXPECT_EQ(e.reason(), "site L at (5.00, 5.00) is inside a keep-out region");
    }
}

TEST(CostMatrix, PerCallKeepoutDiscsAreNeverLiftedAndAreChecked) {
    // CostOptions::keepoutDiscs: discs for one computation (the simulator's
    // reroute around a blocked passage), kept out by every path, the start's
    // included; unlike an avoided site's disc they belong to no site.
    Workspace ws({0, 0, 10, 10}, 0.3);
    const Point2 start{1, 5};
    const std::vector<NamedPoint> sites{{"A", {9, 5}}};
    Scene s = build(std::move(ws), start, sites, 500);
    CostOptions opts;
    opts.keepoutDiscs = {{{5, 5}, 1.5}};
    const CostMatrixResult m = CostMatrixBuilder(s.ws, s.roadmap, opts).compute(start, sites);
    const double around = 2 * std::sqrt(16 - 2.25) + 1.5 * (M_PI - 2 * std::acos(1.5 / 4.0));
    EXPECT_GE(m.startCosts[0], around - 1e-6);
    EXPECT_LE(m.startCosts[0], 1.08 * around);
    const Path& p = m.startPaths[0];
    for (std::size_t k = 1; k < p.points().size(); ++k)
        EXPECT_GE(segmentPointDistance(p.points()[k - 1], p.points()[k], {5, 5}), 1.5);
    CostOptions bad;
    bad.keepoutDiscs = {{{5, 5}, std::nan("")}};
    EXPECT_THROW(CostMatrixBuilder(s.ws, s.roadmap, bad), InputError);
    bad.keepoutDiscs = {{{5, 5}, -1.0}};
    EXPECT_THROW(CostMatrixBuilder(s.ws, s.roadmap, bad), InputError);
}

TEST(CostMatrix, KeepoutGridClosingTheOnlyDoor) {
    // Two rooms joined by a 2 m door at y in [4, 6]; a keep-out mask (1 m
    // cells) over the door's cells leaves no way through.
    Workspace ws({0, 0, 20, 10}, 0.3);
    ws.addBox({9.8, 0, 10.2, 4});
    ws.addBox({9.8, 6, 10.2, 10});
    const Point2 start{2, 5};
    const std::vector<NamedPoint> sites{{"A", {18, 5}}, {"B", {3, 8}}};
    RoadmapParams p;
    p.milestones = 400;
    const Roadmap roadmap = RoadmapBuilder(ws, p).build({{"start", start}, sites[0], sites[1]});
    const CostMatrixResult open = CostMatrixBuilder(ws, roadmap, {}).compute(start, sites);
    EXPECT_NEAR(open.startCosts[0], 16.0, 1e-9);
    // Mask: 20 x 10 cells of 1 m, marking x in [9, 11), y in [3, 7).
    std::vector<std::uint8_t> mask(200, 0);
    for (int i = 3; i < 7; ++i)
        for (int j = 9; j < 11; ++j) mask[static_cast<std::size_t>(i * 20 + j)] = 1;
    ws.addKeepoutGrid(OccupancyGrid(mask, 10, 20, 1.0, {0, 0}));
    try {
        CostMatrixBuilder(ws, roadmap, {}).compute(start, sites);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "A");
        EXPECT_EQ(e.reason(), "A is unreachable from the start without entering a keep-out region");
    }
    // Avoiding A instead: B's legs stay finite, A's are not reachable.
    CostOptions avoid;
    avoid.avoid = {"A"};
    const CostMatrixResult m = CostMatrixBuilder(ws, roadmap, avoid).compute(start, sites);
    EXPECT_TRUE(std::isfinite(m.startCosts[1]));
    EXPECT_FALSE(m.startReachable[0]);
    EXPECT_FALSE(m.reachable[0 * 2 + 1]);
    EXPECT_TRUE(std::isinf(m.costs[1 * 2 + 0]));
}

TEST(CostMatrix, NamedErrors) {
    Workspace ws({0, 0, 10, 10}, 0.3);
    // A closed room around R2.
    ws.addBox({6, 6, 9, 6.2});
    ws.addBox({6, 8.8, 9, 9});
    ws.addBox({6, 6, 6.2, 9});
    ws.addBox({8.8, 6, 9, 9});
    ws.addBox({3, 1, 4, 2});
    const Point2 start{1, 1};
    const std::vector<NamedPoint> sites{{"A", {2, 8}}, {"R2", {7.5, 7.5}}};
    const Scene s = build(std::move(ws), start, sites, 300);
    try {
        CostMatrixBuilder(s.ws, s.roadmap, {}).compute(start, sites);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "R2");
        EXPECT_EQ(e.reason(), "R2 is unreachable from the start");
    }
    try {
        CostMatrixBuilder(s.ws, s.roadmap, {}).compute(start, {{"A", {2, 8}}, {"R2", {3.5, 1.1}}});
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "R2");
        EXPECT_EQ(e.reason(), "site R2 at (3.50, 1.10) is inside an obstacle (clearance 0.00 < robot radius 0.30)");
    }
    try {
        CostMatrixBuilder(s.ws, s.roadmap, {}).compute({-1, 1}, {{"A", {2, 8}}});
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "start");
    }
    CostOptions bad;
    bad.avoid = {"Z"};
    EXPECT_THROW(CostMatrixBuilder(s.ws, s.roadmap, bad).compute(start, {{"A", {2, 8}}}), InputError);
    EXPECT_THROW(CostMatrixBuilder(s.ws, s.roadmap, {}).compute(start, {{"A", {2, 8}}, {"A", {3, 8}}}), InputError);
    // Avoiding the enclosed site: no error, and its entries are +infinity.
    CostOptions avoid;
    avoid.avoid = {"R2"};
    const CostMatrixResult m = CostMatrixBuilder(s.ws, s.roadmap, avoid).compute(start, sites);
    EXPECT_FALSE(m.startReachable[1]);
    EXPECT_TRUE(std::isinf(m.startCosts[1]));
    EXPECT_TRUE(std::isfinite(m.startCosts[0]));
}

TEST(CostMatrix, PerformanceOnA200x200GridWith20Sites) {
    // 10 x 10 m at 5 cm: an outer wall, and rooms along a corridor with doors.
    const int N = 200;
    std::vector<std::uint8_t> cells(static_cast<std::size_t>(N * N), 0);
    auto set = [&](int i, int j) { cells[static_cast<std::size_t>(i * N + j)] = 1; };
    for (int k = 0; k < N; ++k) {
        for (int t = 0; t < 4; ++t) {
            set(t, k);
            set(N - 1 - t, k);
            set(k, t);
            set(k, N - 1 - t);
        }
    }
    // Corridor walls at rows 90 and 110 with doors; room walls every 40 columns.
    for (int j = 0; j < N; ++j)
        for (int t = 0; t < 3; ++t) {
            if (j % 40 < 20 || j % 40 > 38) set(90 + t, j);
            if ((j + 20) % 40 < 20 || (j + 20) % 40 > 38) set(110 + t, j);
        }
    for (int c = 40; c < N; c += 40)
        for (int i = 0; i < N; ++i)
            if (i < 90 || i > 112)
                for (int t = 0; t < 3; ++t) set(i, c + t);
    // Some clutter: random pillars of 3 x 3 cells, at least 0.6 m from
    // anything else so that no room gets closed off.
    std::mt19937 rng(3);
    for (int k = 0; k < 400; ++k) {
        const int i = 16 + static_cast<int>(rng() % 166), j = 16 + static_cast<int>(rng() % 166);
        bool clear = true;
        for (int a = -12; a < 15 && clear; ++a)
            for (int b = -12; b < 15 && clear; ++b) clear = !cells[static_cast<std::size_t>((i + a) * N + j + b)];
        if (!clear) continue;
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) set(i + a, j + b);
    }
    Workspace ws({0, 0, 10, 10}, 0.25);
    const OccupancyGrid grid(cells, N, N, 0.05, {0, 0});
    const std::size_t boxes = ws.addOccupancyGrid(grid);
    std::vector<NamedPoint> sites;
    for (int k = 0; sites.size() < 20; ++k) {
        const Point2 p{0.5 + 9.0 * (rng() % 1000) / 1000.0, 0.5 + 9.0 * (rng() % 1000) / 1000.0};
        if (ws.isValid(p) && ws.clearance(p) > 0.4) sites.push_back({"S" + std::to_string(k), p});
    }
    const Point2 start{5.0, 5.0};
    ASSERT_TRUE(ws.isValid(start));
    std::vector<NamedPoint> req{{"start", start}};
    req.insert(req.end(), sites.begin(), sites.end());

    RoadmapParams p;
    p.milestones = 1000;
    const auto t0 = std::chrono::steady_clock::now();
    const Roadmap roadmap = RoadmapBuilder(ws, p).build(req);
    const auto t1 = std::chrono::steady_clock::now();
    const CostMatrixResult m = CostMatrixBuilder(ws, roadmap, {}).compute(start, sites);
    const auto t2 = std::chrono::steady_clock::now();
    const double build = std::chrono::duration<double>(t1 - t0).count();
    const double costs = std::chrono::duration<double>(t2 - t1).count();
    std::printf(
        "[perf] %zu boxes; roadmap %zu vertices, %zu edges (+%d expansion, %d bridges) in %.3f s; "
        "cost matrix for %zu sites in %.3f s\n",
        boxes, roadmap.numVertices(), roadmap.numEdges(), roadmap.stats().expansionMilestones,
        roadmap.stats().bridgeEdges, build, sites.size(), costs);
    EXPECT_TRUE(roadmap.stats().unconnected.empty());
    EXPECT_LT(build + costs, 10.0);  // the target is ~2 s; the bound leaves room for a loaded machine
}
