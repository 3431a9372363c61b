#include "geometry/Workspace.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "common/Error.h"
#include "common/Limits.h"
#include "geometry/ConvexDecomposition.h"

namespace missionplan::geometry {

using Object = fcl::CollisionObjectd;

struct Workspace::Fcl {
    // Obstacles are prisms z in [-halfHeight, halfHeight]; the robot's sphere
    // lies within z in [-r, r], so any contact is a contact in the plane z = 0.
    double halfHeight;
    double probeRadius = 1e-9;  // clearance queries use a near-point sphere
    std::vector<std::unique_ptr<Object>> objects;
    fcl::DynamicAABBTreeCollisionManagerd manager;

    void add(std::vector<std::unique_ptr<Object>> fresh) {
        std::vector<Object*> raw;
        raw.reserve(fresh.size());
        for (auto& o : fresh) {
            o->computeAABB();
            raw.push_back(o.get());
            objects.push_back(std::move(o));
        }
        manager.registerObjects(raw);
        manager.setup();
    }

    bool collides(Object& query) const {
        if (objects.empty()) return false;
        query.computeAABB();
        fcl::DefaultCollisionData<double> data;
        manager.collide(&query, &data, fcl::DefaultCollisionFunction<double>);
        return data.result.isCollision();
    }
};

namespace {

fcl::Transform3d at(double x, double y, double angle = 0.0) {
    fcl::Transform3d t = fcl::Transform3d::Identity();
    t.translation() = fcl::Vector3d(x, y, 0.0);
    if (angle != 0.0) t.linear() = Eigen::AngleAxisd(angle, fcl::Vector3d::UnitZ()).toRotationMatrix();
    return t;
}

// A convex polygon (counter-clockwise) as a prism between z = -h and z = h.
std::shared_ptr<fcl::Convexd> prism(const std::vector<Point2>& poly, double h) {
    const int n = static_cast<int>(poly.size());
    auto vertices = std::make_shared<std::vector<fcl::Vector3d>>();
    for (const Point2& p : poly) vertices->emplace_back(p.x, p.y, -h);
    for (const Point2& p : poly) vertices->emplace_back(p.x, p.y, h);
    auto faces = std::make_shared<std::vector<int>>();
    faces->push_back(n);  // top, counter-clockwise seen from above
    for (int i = 0; i < n; ++i) faces->push_back(n + i);
    faces->push_back(n);  // bottom, counter-clockwise seen from below
    for (int i = n - 1; i >= 0; --i) faces->push_back(i);
    for (int i = 0; i < n; ++i) {  // sides, counter-clockwise seen from outside
        const int k = (i + 1) % n;
        faces->insert(faces->end(), {4, i, k, n + k, n + i});
    }
    return std::make_shared<fcl::Convexd>(vertices, n + 2, faces);
}

std::string fmt(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", v);
    return buf;
}

}  // namespace

Workspace::Workspace(Rect bounds, double robotRadius) : bounds_(bounds), radius_(robotRadius) {
    if (!std::isfinite(bounds.xmin) || !std::isfinite(bounds.xmax) || !std::isfinite(bounds.ymin) ||
        !std::isfinite(bounds.ymax) || !(bounds.xmin < bounds.xmax) || !(bounds.ymin < bounds.ymax))
        throw InputError("bounds", "must be finite with xmin < xmax and ymin < ymax");
    if (!(robotRadius > 0.0) || !std::isfinite(robotRadius))
        throw InputError("robot radius", "must be a positive number of metres");
    if (2.0 * robotRadius >= bounds.xmax - bounds.xmin || 2.0 * robotRadius >= bounds.ymax - bounds.ymin)
        throw InputError("robot radius", "the robot (radius " + fmt(robotRadius) + ") does not fit in the map");
    fcl_ = std::make_unique<Fcl>();
    fcl_->halfHeight = 2.0 * robotRadius + 1.0;
}

Workspace::~Workspace() = default;
Workspace::Workspace(Workspace&&) noexcept = default;
Workspace& Workspace::operator=(Workspace&&) noexcept = default;

std::size_t Workspace::numObstacleShapes() const noexcept { return fcl_->objects.size(); }

std::size_t Workspace::addOccupancyGrid(const OccupancyGrid& grid) {
    const std::vector<CellBlock> blocks = grid.mergeIntoBlocks();
    // Each shape costs about 700 bytes in FCL: a fragmented map (noise, a
    // checkerboard) within the pixel limit could otherwise need gigabytes.
    if (boxes_.size() + blocks.size() > limits::kMaxObstacleShapes)
        throw InputError("map", "the map's occupied cells make " + std::to_string(blocks.size()) +
                                    " separate obstacle blocks (a very fragmented map); the limit is " +
                                    std::to_string(limits::kMaxObstacleShapes) +
                                    " (docs/limits.md): clean the map or lower its resolution");
    std::vector<std::unique_ptr<Object>> fresh;
    fresh.reserve(blocks.size());
    for (const CellBlock& b : blocks) {
        const Rect r = grid.blockRect(b);
        boxes_.push_back(r);
        auto box = std::make_shared<fcl::Boxd>(r.xmax - r.xmin, r.ymax - r.ymin, 2.0 * fcl_->halfHeight);
        fresh.push_back(std::make_unique<Object>(box, at(0.5 * (r.xmin + r.xmax), 0.5 * (r.ymin + r.ymax))));
    }
    fcl_->add(std::move(fresh));
    return blocks.size();
}

void Workspace::addBox(const Rect& r) {
    if (!std::isfinite(r.xmin) || !std::isfinite(r.xmax) || !std::isfinite(r.ymin) || !std::isfinite(r.ymax) ||
        !(r.xmin < r.xmax) || !(r.ymin < r.ymax))
        throw InputError("box", "must be finite with xmin < xmax and ymin < ymax");
    boxes_.push_back(r);
    auto box = std::make_shared<fcl::Boxd>(r.xmax - r.xmin, r.ymax - r.ymin, 2.0 * fcl_->halfHeight);
    std::vector<std::unique_ptr<Object>> fresh;
    fresh.push_back(std::make_unique<Object>(box, at(0.5 * (r.xmin + r.xmax), 0.5 * (r.ymin + r.ymax))));
    fcl_->add(std::move(fresh));
}

std::size_t Workspace::addPolygon(const std::vector<Point2>& polygon) {
    const auto pieces = ConvexDecomposition::decompose(polygon);
    std::vector<std::unique_ptr<Object>> fresh;
    for (const auto& piece : pieces)
        fresh.push_back(std::make_unique<Object>(prism(piece, fcl_->halfHeight), fcl::Transform3d::Identity()));
    fcl_->add(std::move(fresh));
    return pieces.size();
}

bool Workspace::insideBounds(Point2 p) const noexcept {
    return p.x - radius_ >= bounds_.xmin && p.x + radius_ <= bounds_.xmax && p.y - radius_ >= bounds_.ymin &&
           p.y + radius_ <= bounds_.ymax;
}

bool Workspace::isValid(Point2 p) const {
    if (!insideBounds(p)) return false;
    // A fresh geometry per query: FCL's CollisionObject constructor writes the
    // geometry's local AABB, so sharing one across threads would race.
    Object query(std::make_shared<fcl::Sphered>(radius_), at(p.x, p.y));
    return !fcl_->collides(query);
}

double Workspace::clearance(Point2 p) const {
    if (fcl_->objects.empty()) return std::numeric_limits<double>::infinity();
    Object query(std::make_shared<fcl::Sphered>(fcl_->probeRadius), at(p.x, p.y));
    query.computeAABB();
    fcl::DefaultDistanceData<double> data;
    fcl_->manager.distance(&query, &data, fcl::DefaultDistanceFunction<double>);
    const double d = data.result.min_distance;
    return d <= 0.0 ? 0.0 : d + fcl_->probeRadius;
}

bool Workspace::segmentFree(Point2 a, Point2 b) const {
    const double len = distance(a, b);
    if (len <= 1e-12) return true;
    // The swept rectangle, in pieces of bounded length: a long diagonal box has
    // a huge bounding box that overlaps most of the broad-phase tree; pieces
    // keep the candidate sets small (their union is the same rectangle).
    const double maxPiece = std::max(1.0, 4.0 * radius_);
    const int pieces = static_cast<int>(std::ceil(len / maxPiece));
    const double angle = std::atan2(b.y - a.y, b.x - a.x);
    for (int k = 0; k < pieces; ++k) {
        auto rect = std::make_shared<fcl::Boxd>(len / pieces, 2.0 * radius_, 2.0 * radius_);
        const double t = (k + 0.5) / pieces;
        const Point2 c = a + t * (b - a);
        Object query(rect, at(c.x, c.y, angle));
        if (fcl_->collides(query)) return false;
    }
    return true;
}

bool Workspace::motionValid(Point2 a, Point2 b) const { return isValid(a) && isValid(b) && segmentFree(a, b); }

double Workspace::lastValidFraction(Point2 a, Point2 b) const {
    if (motionValid(a, b)) return 1.0;
    const double len = distance(a, b);
    double lo = 0.0, hi = 1.0;  // motion to lo is valid, to hi is not
    while ((hi - lo) * len > 1e-6) {
        const double mid = 0.5 * (lo + hi);
        const Point2 m = a + mid * (b - a);
        if (isValid(m) && segmentFree(a, m))
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

void Workspace::requireValid(const std::string& name, const std::string& what, Point2 p) const {
    const std::string where = what + " at (" + fmt(p.x) + ", " + fmt(p.y) + ")";
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw InputError(name, what + " has non-finite coordinates");
    if (!insideBounds(p))
        throw InputError(name, where + " is off the map (the robot's disc of radius " + fmt(radius_) +
                                   " must lie within [" + fmt(bounds_.xmin) + ", " + fmt(bounds_.xmax) + "] x [" +
                                   fmt(bounds_.ymin) + ", " + fmt(bounds_.ymax) + "])");
    if (!isValid(p))
        throw InputError(name, where + " is inside an obstacle (clearance " + fmt(clearance(p)) + " < robot radius " +
                                   fmt(radius_) + ")");
}

}  // namespace missionplan::geometry
