// Roadmap building: reproducibility, the narrow door, save/load, errors.
#include <gtest/gtest.h>

#include <cstdio>

#include "common/Error.h"
#include "geometry/RoadmapBuilder.h"

using namespace missionplan;
using namespace missionplan::geometry;

namespace {

// Two 10 x 10 rooms side by side, split by a wall x in [9.8, 10.2] with a door
// of width `door` centred at y = 5.
Workspace twoRooms(double door, double radius = 0.3) {
    Workspace ws({0, 0, 20, 10}, radius);
    ws.addBox({9.8, 0, 10.2, 5 - door / 2});
    ws.addBox({9.8, 5 + door / 2, 10.2, 10});
    return ws;
}

const std::vector<NamedPoint> kRooms{{"start", {2, 2}}, {"A", {17, 8}}, {"B", {4, 8}}};

bool sameRoadmap(const Roadmap& a, const Roadmap& b) {
    if (a.numVertices() != b.numVertices() || a.numEdges() != b.numEdges()) return false;
    for (std::size_t i = 0; i < a.numVertices(); ++i)
        if (!(a.vertices()[i] == b.vertices()[i])) return false;
    for (std::size_t i = 0; i < a.numEdges(); ++i)
        if (a.edges()[i].a != b.edges()[i].a || a.edges()[i].b != b.edges()[i].b ||
            a.edges()[i].length != b.edges()[i].length)
            return false;
    return true;
}

}  // namespace

TEST(Roadmap, SameSeedSameRoadmap) {
    const Workspace ws = twoRooms(0.8);
    RoadmapParams p;
    p.milestones = 300;
    p.seed = 42;
    const Roadmap a = RoadmapBuilder(ws, p).build(kRooms);
    const Roadmap b = RoadmapBuilder(ws, p).build(kRooms);
    EXPECT_GE(a.numVertices(), 300u + kRooms.size());
    EXPECT_TRUE(sameRoadmap(a, b));
    p.seed = 43;
    const Roadmap c = RoadmapBuilder(ws, p).build(kRooms);
    EXPECT_FALSE(sameRoadmap(a, c));
    // Every vertex is valid and every edge collision-free.
    for (const Point2& v : a.vertices()) EXPECT_TRUE(ws.isValid(v));
    for (const RoadmapEdge& e : a.edges()) {
        EXPECT_TRUE(
            ws.segmentFree(a.vertices()[static_cast<std::size_t>(e.a)], a.vertices()[static_cast<std::size_t>(e.b)]));
        EXPECT_DOUBLE_EQ(e.length, distance(a.vertices()[static_cast<std::size_t>(e.a)],
                                            a.vertices()[static_cast<std::size_t>(e.b)]));
    }
}

TEST(Roadmap, NarrowDoorNeedsExpansionOrBridgeSampling) {
    // The door leaves the robot's centre a gap of 0.06 m: uniform sampling
    // alone rarely finds it.
    const Workspace ws = twoRooms(0.66);
    RoadmapParams uniform;
    uniform.milestones = 200;
    uniform.uniformWeight = 1;
    uniform.bridgeWeight = uniform.gaussianWeight = uniform.obstacleWeight = 0;
    uniform.expansionMilestones = 0;
    uniform.bridgeAttempts = 0;
    int disconnected = 0;
    for (std::uint32_t seed = 1; seed <= 10; ++seed) {
        uniform.seed = seed;
        const Roadmap r = RoadmapBuilder(ws, uniform).build(kRooms);
        if (!r.stats().unconnected.empty()) {
            ++disconnected;
            EXPECT_EQ(r.stats().unconnected, std::vector<std::string>{"A"});
        }
    }
    EXPECT_GE(disconnected, 8);

    RoadmapParams hybrid;  // the defaults: mixture sampling plus expansion
    hybrid.milestones = 200;
    for (std::uint32_t seed = 1; seed <= 10; ++seed) {
        hybrid.seed = seed;
        const Roadmap r = RoadmapBuilder(ws, hybrid).build(kRooms);
        EXPECT_TRUE(r.stats().unconnected.empty()) << "seed " << seed;
        const std::vector<int> label = r.componentLabels();
        // The required points are the last vertices added before expansion.
        const std::size_t first = static_cast<std::size_t>(r.stats().sampledMilestones);
        EXPECT_EQ(label[first], label[first + 1]);
        EXPECT_EQ(label[first], label[first + 2]);
    }
}

TEST(Roadmap, ExpansionConnectsTheDoorAfterUniformSampling) {
    const Workspace ws = twoRooms(0.7);
    RoadmapParams p;
    p.milestones = 300;
    p.uniformWeight = 1;
    p.bridgeWeight = p.gaussianWeight = p.obstacleWeight = 0;
    p.bridgeAttempts = 0;
    p.expansionMilestones = 3000;
    int connected = 0;
    for (std::uint32_t seed = 1; seed <= 5; ++seed) {
        p.seed = seed;
        const Roadmap r = RoadmapBuilder(ws, p).build(kRooms);
        connected += r.stats().unconnected.empty();
    }
    EXPECT_GE(connected, 4);
}

TEST(Roadmap, PrmStarConnection) {
    const Workspace ws = twoRooms(1.2);
    RoadmapParams p;
    p.milestones = 300;
    p.star = true;
    const Roadmap a = RoadmapBuilder(ws, p).build(kRooms);
    const Roadmap b = RoadmapBuilder(ws, p).build(kRooms);
    EXPECT_TRUE(sameRoadmap(a, b));
    EXPECT_TRUE(a.stats().unconnected.empty());
    // k grows like e (1 + 1/2) log n: about 4 log 300, i.e. more edges than 10 per milestone would give.
    EXPECT_GT(a.numEdges(), 300u * 10u / 2u);
}

TEST(Roadmap, ClosedRoomStaysUnconnected) {
    Workspace ws({0, 0, 10, 10}, 0.3);
    ws.addBox({6, 6, 9, 6.2});
    ws.addBox({6, 8.8, 9, 9});
    ws.addBox({6, 6, 6.2, 9});
    ws.addBox({8.8, 6, 9, 9});
    RoadmapParams p;
    p.milestones = 200;
    p.expansionMilestones = 300;
    const Roadmap r = RoadmapBuilder(ws, p).build({{"start", {1, 1}}, {"R2", {7.5, 7.5}}, {"A", {2, 8}}});
    EXPECT_EQ(r.stats().unconnected, std::vector<std::string>{"R2"});
}

TEST(Roadmap, SaveAndLoadRoundTrip) {
    const Workspace ws = twoRooms(1.2);
    RoadmapParams p;
    p.milestones = 150;
    const Roadmap a = RoadmapBuilder(ws, p).build(kRooms);
    const std::string path = ::testing::TempDir() + "/roadmap_roundtrip.txt";
    a.save(path);
    const Roadmap b = Roadmap::load(path);
    std::remove(path.c_str());
    EXPECT_TRUE(sameRoadmap(a, b));
    EXPECT_EQ(a.stats().sampledMilestones, b.stats().sampledMilestones);
    EXPECT_THROW(Roadmap::deserialize("not a roadmap"), InputError);
    EXPECT_THROW(Roadmap::load(path), InputError);
    EXPECT_THROW(Roadmap({{0, 0}}, {{0, 1, 1.0}}), InputError);
}

TEST(Roadmap, RequiredPointInsideAnObstacleIsNamed) {
    const Workspace ws = twoRooms(0.8);
    RoadmapParams p;
    p.milestones = 50;
    try {
        RoadmapBuilder(ws, p).build({{"start", {2, 2}}, {"R2", {10.0, 2.0}}});
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "R2");
        EXPECT_EQ(e.reason(), "site R2 at (10.00, 2.00) is inside an obstacle (clearance 0.00 < robot radius 0.30)");
    }
    p.kNeighbors = 0;
    EXPECT_THROW(RoadmapBuilder(ws, p), InputError);
}
