// Workspace: grid merging, validity near walls, clearance, swept motion
// checks, polygons, keep-out regions, named placement errors.
#include <gtest/gtest.h>

#include <random>

#include "common/Error.h"
#include "geometry/ConvexDecomposition.h"
#include "geometry/OccupancyGrid.h"
#include "geometry/Workspace.h"

using namespace missionplan;
using namespace missionplan::geometry;

namespace {

// Cells as rows of text, the FIRST string being the TOP row ('#' occupied).
OccupancyGrid gridFromText(const std::vector<std::string>& rowsTopFirst, double res, Point2 origin = {0, 0}) {
    const int rows = static_cast<int>(rowsTopFirst.size()), cols = static_cast<int>(rowsTopFirst[0].size());
    std::vector<std::uint8_t> cells(static_cast<std::size_t>(rows * cols));
    for (int i = 0; i < rows; ++i)
        for (int j = 0; j < cols; ++j)
            cells[static_cast<std::size_t>(i * cols + j)] =
                rowsTopFirst[static_cast<std::size_t>(rows - 1 - i)][static_cast<std::size_t>(j)] == '#';
    return OccupancyGrid(cells, rows, cols, res, origin);
}

void expectExactCover(const OccupancyGrid& g) {
    std::vector<int> count(static_cast<std::size_t>(g.rows() * g.cols()), 0);
    for (const CellBlock& b : g.mergeIntoBlocks()) {
        ASSERT_GT(b.rows, 0);
        ASSERT_GT(b.cols, 0);
        for (int i = b.row; i < b.row + b.rows; ++i)
            for (int j = b.col; j < b.col + b.cols; ++j) {
                ASSERT_LT(i, g.rows());
                ASSERT_LT(j, g.cols());
                ++count[static_cast<std::size_t>(i * g.cols() + j)];
            }
    }
    for (int i = 0; i < g.rows(); ++i)
        for (int j = 0; j < g.cols(); ++j)
            ASSERT_EQ(count[static_cast<std::size_t>(i * g.cols() + j)], g.occupied(i, j) ? 1 : 0) << i << "," << j;
}

}  // namespace

TEST(OccupancyGrid, MergedBlocksCoverOccupiedCellsExactly) {
    const OccupancyGrid g =
        gridFromText({"##########", "#........#", "#..##....#", "#..##..#.#", "#......#.#", "##########"}, 0.5);
    expectExactCover(g);
    // The frame and two blocks need far fewer boxes than the 34 cells.
    EXPECT_LE(g.mergeIntoBlocks().size(), 8u);

    std::mt19937 rng(7);
    for (int trial = 0; trial < 50; ++trial) {
        const int rows = 1 + static_cast<int>(rng() % 30), cols = 1 + static_cast<int>(rng() % 30);
        std::vector<std::uint8_t> cells(static_cast<std::size_t>(rows * cols));
        const unsigned density = rng() % 10;
        for (auto& c : cells) c = (rng() % 10) < density;
        expectExactCover(OccupancyGrid(cells, rows, cols, 0.1, {-1, 2}));
    }
}

TEST(OccupancyGrid, RowZeroIsAtTheBottom) {
    const OccupancyGrid g = gridFromText({"..", "#."}, 1.0, {10, 20});
    EXPECT_TRUE(g.occupied(0, 0));
    EXPECT_TRUE(g.occupiedAt({10.5, 20.5}));
    EXPECT_FALSE(g.occupiedAt({10.5, 21.5}));
    const auto blocks = g.mergeIntoBlocks();
    ASSERT_EQ(blocks.size(), 1u);
    const Rect r = g.blockRect(blocks[0]);
    EXPECT_DOUBLE_EQ(r.xmin, 10);
    EXPECT_DOUBLE_EQ(r.ymin, 20);
    EXPECT_DOUBLE_EQ(r.xmax, 11);
    EXPECT_DOUBLE_EQ(r.ymax, 21);
}

TEST(OccupancyGrid, RejectsSizeMismatch) {
    EXPECT_THROW(OccupancyGrid(std::vector<std::uint8_t>(5), 2, 3, 0.1, {0, 0}), InputError);
    EXPECT_THROW(OccupancyGrid(std::vector<std::uint8_t>(6), 2, 3, 0.0, {0, 0}), InputError);
}

TEST(Workspace, ValidityNearAWall) {
    // A wall x in [5, 5.2) over the full height of a 10 x 10 map.
    Workspace ws({0, 0, 10, 10}, 0.3);
    std::vector<std::uint8_t> cells(100 * 100, 0);
    for (int i = 0; i < 100; ++i)
        cells[static_cast<std::size_t>(i * 100 + 50)] = cells[static_cast<std::size_t>(i * 100 + 51)] = 1;
    EXPECT_EQ(ws.addOccupancyGrid(OccupancyGrid(cells, 100, 100, 0.1, {0, 0})), 1u);
    EXPECT_TRUE(ws.isValid({4.69, 5}));
    EXPECT_FALSE(ws.isValid({4.71, 5}));
    EXPECT_FALSE(ws.isValid({5.1, 5}));
    EXPECT_FALSE(ws.isValid({5.49, 5}));
    EXPECT_TRUE(ws.isValid({5.51, 5}));
    EXPECT_NEAR(ws.clearance({4.0, 5}), 1.0, 1e-6);
    EXPECT_NEAR(ws.clearance({6.2, 3}), 1.0, 1e-6);
    EXPECT_EQ(ws.clearance({5.1, 5}), 0.0);
    // The map's edge: the disc must stay inside.
    EXPECT_FALSE(ws.isValid({0.29, 5}));
    EXPECT_TRUE(ws.isValid({0.31, 5}));
    // Motion: across the wall no, along it yes, grazing it no.
    EXPECT_FALSE(ws.motionValid({2, 5}, {8, 5}));
    EXPECT_TRUE(ws.motionValid({4.6, 1}, {4.6, 9}));
    EXPECT_FALSE(ws.motionValid({4.0, 1}, {4.75, 9}));
    EXPECT_NEAR(ws.lastValidFraction({2, 5}, {8, 5}), (4.7 - 2.0) / 6.0, 1e-6);
}

TEST(Workspace, ThinWallIsNotTunnelledThrough) {
    // A swept check catches a wall much thinner than the robot, anywhere on a long segment.
    Workspace ws({0, 0, 100, 10}, 0.5);
    ws.addBox({50.0, 0.0, 50.01, 10.0});
    EXPECT_FALSE(ws.motionValid({1, 5}, {99, 5}));
    EXPECT_TRUE(ws.motionValid({1, 5}, {49.4, 5}));
}

TEST(Workspace, PolygonsAsConvexPieces) {
    // An L-shaped (non-convex) polygon.
    const std::vector<Point2> L{{2, 2}, {6, 2}, {6, 3}, {3, 3}, {3, 6}, {2, 6}};
    EXPECT_EQ(ConvexDecomposition::decompose(L).size(), 4u);
    double area = 0;
    for (const auto& piece : ConvexDecomposition::decompose(L)) area += ConvexDecomposition::signedArea2(piece) / 2;
    EXPECT_NEAR(area, 7.0, 1e-12);
    Workspace ws({0, 0, 10, 10}, 0.25);
    ws.addPolygon(L);
    EXPECT_FALSE(ws.isValid({2.5, 5}));
    EXPECT_FALSE(ws.isValid({5, 2.5}));
    EXPECT_TRUE(ws.isValid({4.5, 4.5}));   // in the L's notch
    EXPECT_FALSE(ws.isValid({3.2, 4.5}));  // too close to the inner side
    EXPECT_NEAR(ws.clearance({4.5, 4.5}), 1.5, 1e-4);
    EXPECT_FALSE(ws.motionValid({4.5, 4.5}, {1, 1}));
    EXPECT_TRUE(ws.motionValid({4.5, 4.5}, {8, 8}));
    // A convex polygon stays whole; clockwise input is accepted.
    EXPECT_EQ(ConvexDecomposition::decompose({{0, 0}, {0, 1}, {1, 1}, {1, 0}}).size(), 1u);
    EXPECT_THROW(ConvexDecomposition::decompose({{0, 0}, {1, 1}, {2, 2}}), InputError);
}

TEST(Workspace, KeepoutRegions) {
    Workspace ws({0, 0, 10, 10}, 0.3);
    ws.addKeepoutDisc({5, 5}, 1.0);
    std::vector<std::uint8_t> cells(4, 0);
    cells[3] = 1;  // cell (1, 1): x, y in [1, 2)
    ws.addKeepoutGrid(OccupancyGrid(cells, 2, 2, 1.0, {0, 0}));
    EXPECT_TRUE(ws.keepout().contains({5.5, 5}));
    EXPECT_TRUE(ws.keepout().contains({1.5, 1.5}));
    EXPECT_FALSE(ws.keepout().contains({0.5, 1.5}));
    EXPECT_TRUE(ws.keepout().segmentEnters({3, 5.9}, {7, 5.9}));
    EXPECT_FALSE(ws.keepout().segmentEnters({3, 6.1}, {7, 6.1}));
    EXPECT_TRUE(ws.keepout().segmentEnters({0.5, 0.5}, {2.5, 2.5}));
    EXPECT_FALSE(ws.keepout().segmentEnters({0.5, 0.5}, {0.9, 2.5}));
    // Keep-out is not an obstacle.
    EXPECT_TRUE(ws.isValid({5, 5}));
}

TEST(Workspace, NamedPlacementErrors) {
    Workspace ws({0, 0, 10, 10}, 0.3);
    ws.addBox({3, 7, 4, 8});
    try {
        ws.requireValid("R2", "site R2", {3.5, 7.25});
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "R2");
        EXPECT_EQ(e.reason(), "site R2 at (3.50, 7.25) is inside an obstacle (clearance 0.00 < robot radius 0.30)");
    }
    try {
        ws.requireValid("R2", "site R2", {4.18, 7.5});
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.reason(), "site R2 at (4.18, 7.50) is inside an obstacle (clearance 0.18 < robot radius 0.30)");
    }
    try {
        ws.requireValid("start", "the start", {12, 1});
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(e.reason().find("the start at (12.00, 1.00) is off the map"), std::string::npos) << e.reason();
    }
    EXPECT_NO_THROW(ws.requireValid("A", "site A", {1, 1}));
}
