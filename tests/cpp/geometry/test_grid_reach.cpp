// gridReach / connectByGrid: exact reachability on a lattice, used before a
// site is called unreachable (issue 15).
#include <gtest/gtest.h>

#include "geometry/GridReach.h"
#include "geometry/RoadmapCheck.h"
#include "geometry/Workspace.h"

using namespace missionplan::geometry;

namespace {

// A 10 m square with a wall at x = 5 from the floor up to `top`.
Workspace walled(double top) {
    Workspace ws({0, 0, 10, 10}, 0.3);
    ws.addBox({4.9, 0, 5.1, top});
    return ws;
}

void expectValidPath(const Workspace& ws, const GridReach& r, Point2 from, Point2 to) {
    ASSERT_TRUE(r.reachable);
    ASSERT_GE(r.path.size(), 2u);
    EXPECT_EQ(r.path.front().x, from.x);
    EXPECT_EQ(r.path.front().y, from.y);
    EXPECT_EQ(r.path.back().x, to.x);
    EXPECT_EQ(r.path.back().y, to.y);
    for (std::size_t k = 1; k < r.path.size(); ++k) EXPECT_TRUE(ws.motionValid(r.path[k - 1], r.path[k])) << k;
}

}  // namespace

TEST(GridReach, FindsTheWayThroughANarrowGap) {
    // The gap above the wall is 0.65 m for a 0.6 m robot: a few milestones
    // would rarely land in it, the grid always does.
    const Workspace ws = walled(9.35);
    const GridReach r = gridReach(ws, {1, 1}, {9, 1}, 0.05, 1000000);
    expectValidPath(ws, r, {1, 1}, {9, 1});
    bool over = false;
    for (const Point2& p : r.path) over = over || p.y > 9.35;
    EXPECT_TRUE(over);
    EXPECT_LT(r.path.size(), 12u);  // shortened to a few straight moves
}

TEST(GridReach, ProvesThereIsNoWay) {
    const Workspace ws = walled(10);
    const GridReach r = gridReach(ws, {1, 1}, {9, 1}, 0.1, 1000000);
    EXPECT_FALSE(r.reachable);
    EXPECT_TRUE(r.exhausted);
    EXPECT_GT(r.nodes, 1000u);  // the whole west half was searched
    const GridReach capped = gridReach(ws, {1, 1}, {9, 1}, 0.1, 100);
    EXPECT_FALSE(capped.reachable);
    EXPECT_FALSE(capped.exhausted);  // gave up: no proof either way
}

TEST(GridReach, ConnectsTheRoadmapOnlyWhereThereIsAWay) {
    const Workspace open = walled(9.35), closed = walled(10);
    RoadmapStats stats;
    stats.unconnected = {"B"};
    const Roadmap rm({{1, 1}, {9, 1}}, {}, stats);
    const std::vector<NamedPoint> req{{"start", {1, 1}}, {"B", {9, 1}}};
    std::vector<std::string> reasons;
    const Roadmap joined = connectByGrid(rm, open, req, 0.05, 1000000, reasons);
    EXPECT_TRUE(joined.stats().unconnected.empty());
    EXPECT_TRUE(reasons.empty());
    EXPECT_EQ(checkRoadmap(joined, open, 0, req), "");
    const std::vector<int> label = joined.componentLabels();
    EXPECT_EQ(label[0], label[1]);
    const Roadmap same = connectByGrid(rm, closed, req, 0.1, 1000000, reasons);
    ASSERT_EQ(same.stats().unconnected, std::vector<std::string>{"B"});
    ASSERT_EQ(reasons.size(), 1u);
    EXPECT_NE(reasons[0].find("0.1 m grid over the whole free space"), std::string::npos) << reasons[0];
    EXPECT_EQ(same.numEdges(), 0u);
}
