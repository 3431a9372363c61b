#include "geometry/RoadmapBuilder.h"

#include <algorithm>
#include <chrono>
#include <mutex>
#include <queue>
#include <set>
#include <tuple>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "common/Error.h"
#include "geometry/MixtureValidStateSampler.h"

namespace missionplan::geometry {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

Point2 toPoint(const ob::State* s) {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    return {v->values[0], v->values[1]};
}

class WorkspaceValidityChecker : public ob::StateValidityChecker {
public:
    WorkspaceValidityChecker(const ob::SpaceInformationPtr& si, const Workspace& ws)
        : ob::StateValidityChecker(si), ws_(ws) {}
    bool isValid(const ob::State* s) const override { return ws_.isValid(toPoint(s)); }
    double clearance(const ob::State* s) const override { return ws_.clearance(toPoint(s)) - ws_.robotRadius(); }

private:
    const Workspace& ws_;
};

// Swept-disc motion checks; OMPL's contract: s1 is valid, s2 must be checked.
class WorkspaceMotionValidator : public ob::MotionValidator {
public:
    WorkspaceMotionValidator(const ob::SpaceInformationPtr& si, const Workspace& ws)
        : ob::MotionValidator(si), ws_(ws) {}

    bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
        const bool ok = ws_.isValid(toPoint(s2)) && ws_.segmentFree(toPoint(s1), toPoint(s2));
        ok ? ++valid_ : ++invalid_;
        return ok;
    }

    bool checkMotion(const ob::State* s1, const ob::State* s2,
                     std::pair<ob::State*, double>& lastValid) const override {
        if (checkMotion(s1, s2)) return true;
        const double t = ws_.lastValidFraction(toPoint(s1), toPoint(s2));
        lastValid.second = t;
        if (lastValid.first) si_->getStateSpace()->interpolate(s1, s2, t, lastValid.first);
        return false;
    }

private:
    const Workspace& ws_;
};

// PRM with access to its components, for bridging them.
class BridgingPrm : public og::PRM {
public:
    using og::PRM::PRM;

    Vertex addRequired(ob::State* s) { return addMilestone(s); }
    /// The valid-state sampler growRoadmap uses from now on.
    void setSampler(ob::ValidStateSamplerPtr sampler) { sampler_ = std::move(sampler); }
    Vertex component(Vertex v) { return disjointSets_.find_set(v); }
    Point2 point(Vertex v) const { return toPoint(stateProperty_[v]); }

    void addEdge(Vertex a, Vertex b) {
        boost::add_edge(a, b, ob::Cost(si_->distance(stateProperty_[a], stateProperty_[b])), g_);
        uniteComponents(a, b);
        ++successfulConnectionAttemptsProperty_[a];
        ++successfulConnectionAttemptsProperty_[b];
    }
    void countFailedAttempt(Vertex a, Vertex b) {
        ++totalConnectionAttemptsProperty_[a];
        ++totalConnectionAttemptsProperty_[b];
    }
};

using Vertex = og::PRM::Vertex;

// Tries the `attempts` closest pairs (u in component c, v in a component
// accepted by `target`), closest first; adds the first collision-free one.
template <class Target>
bool bridge(BridgingPrm& prm, const Workspace& ws, const std::vector<Vertex>& comp, Vertex c, Target target,
            int attempts) {
    if (attempts <= 0) return false;
    std::vector<Vertex> inside, outside;
    for (Vertex v = 0; v < comp.size(); ++v) {
        if (comp[v] == c)
            inside.push_back(v);
        else if (target(comp[v]))
            outside.push_back(v);
    }
    using Pair = std::tuple<double, Vertex, Vertex>;
    std::priority_queue<Pair> best;  // the closest `attempts`, farthest on top
    std::vector<Point2> out;
    out.reserve(outside.size());
    for (Vertex v : outside) out.push_back(prm.point(v));
    for (Vertex u : inside) {
        const Point2 pu = prm.point(u);
        for (std::size_t k = 0; k < outside.size(); ++k) {
            const double d = distance(pu, out[k]);
            if (static_cast<int>(best.size()) < attempts) {
                best.emplace(d, u, outside[k]);
            } else if (Pair(d, u, outside[k]) < best.top()) {
                best.pop();
                best.emplace(d, u, outside[k]);
            }
        }
    }
    std::vector<Pair> pairs;
    for (; !best.empty(); best.pop()) pairs.push_back(best.top());
    std::sort(pairs.begin(), pairs.end());
    for (const auto& [d, u, v] : pairs) {
        if (ws.segmentFree(prm.point(u), prm.point(v))) {
            prm.addEdge(u, v);
            return true;
        }
        prm.countFailedAttempt(u, v);
    }
    return false;
}

// Restores OMPL's (process-global) log level.
struct LogLevelGuard {
    ompl::msg::LogLevel saved = ompl::msg::getLogLevel();
    ~LogLevelGuard() { ompl::msg::setLogLevel(saved); }
};

}  // namespace

RoadmapBuilder::RoadmapBuilder(const Workspace& workspace, RoadmapParams params)
    : workspace_(workspace), params_(params) {
    params_.validate();
}

namespace {

/// The OMPL space of the robot's centre (the map's bounds less its radius),
/// checked against the workspace, sampled by the mixture sampler.
ob::SpaceInformationPtr makeSpaceInformation(const Workspace& ws, const RoadmapParams& params) {
    const double r = ws.robotRadius();
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, ws.bounds().xmin + r);
    bounds.setHigh(0, ws.bounds().xmax - r);
    bounds.setLow(1, ws.bounds().ymin + r);
    bounds.setHigh(1, ws.bounds().ymax - r);
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<WorkspaceValidityChecker>(si, ws));
    si->setMotionValidator(std::make_shared<WorkspaceMotionValidator>(si, ws));
    si->setValidStateSamplerAllocator([params, r](const ob::SpaceInformation* s) -> ob::ValidStateSamplerPtr {
        return std::make_shared<MixtureValidStateSampler>(s, params, 3.0 * r);
    });
    si->setup();
    return si;
}

/// A PRM (or PRM*) set up to grow a roadmap; PRM::setup() wants a problem
/// definition even when we only build a roadmap, so `start` is both ends.
std::shared_ptr<BridgingPrm> makePrm(const ob::SpaceInformationPtr& si, const RoadmapParams& params, Point2 start) {
    auto prm = std::make_shared<BridgingPrm>(si, params.star);
    if (!params.star) prm->setMaxNearestNeighbors(static_cast<unsigned>(params.kNeighbors));
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> startState(si->getStateSpace());
    startState[0] = start.x;
    startState[1] = start.y;
    pdef->setStartAndGoalStates(startState, startState);
    prm->setProblemDefinition(pdef);
    prm->setup();
    return prm;
}

/// Count-based termination: stop at the milestone count, or after a bounded
/// number of checks when the free space is (nearly) empty.
ob::PlannerTerminationCondition untilMilestones(const BridgingPrm& prm, unsigned long target, unsigned long maxChecks) {
    auto checks = std::make_shared<unsigned long>(0);
    return ob::PlannerTerminationCondition(
        [&prm, target, maxChecks, checks] { return prm.milestoneCount() >= target || ++*checks > maxChecks; });
}

/// Connects the required points (req[0] the start) to the start's
/// component: bridges first, then expansion rounds (OMPL's expansion, random
/// bounce walks from poorly connected vertices, then milestones from a
/// narrow-passage sampler, bridge test falling back to Gaussian, half the
/// step each) until every point is connected or expansionMilestones are spent;
/// `left` the indices in req still unconnected.
void connectRequired(BridgingPrm& prm, const ob::SpaceInformation& si, const Workspace& ws, const RoadmapParams& params,
                     const std::vector<Vertex>& req, RoadmapStats& stats, std::vector<std::size_t>& left) {
    auto unconnected = [&] {
        std::vector<std::size_t> out;
        const Vertex s = prm.component(req[0]);
        for (std::size_t i = 1; i < req.size(); ++i)
            if (prm.component(req[i]) != s) out.push_back(i);
        return out;
    };
    auto components = [&] {
        std::vector<Vertex> comp(prm.milestoneCount());
        for (Vertex v = 0; v < comp.size(); ++v) comp[v] = prm.component(v);
        return comp;
    };
    // Bridges each unconnected point's component: to the start's component
    // first, else to any other component.
    auto bridgeAll = [&] {
        std::set<Vertex> tried;
        for (std::size_t i : unconnected()) {
            std::vector<Vertex> comp = components();
            const Vertex c = comp[req[i]], s = comp[req[0]];
            if (c == s || !tried.insert(c).second) continue;
            if (bridge(
                    prm, ws, comp, c, [s](Vertex x) { return x == s; }, params.bridgeAttempts) ||
                bridge(
                    prm, ws, comp, c, [c](Vertex x) { return x != c; }, params.bridgeAttempts))
                ++stats.bridgeEdges;
        }
    };

    RoadmapParams narrow = params;
    narrow.uniformWeight = narrow.obstacleWeight = 0.0;
    narrow.bridgeWeight = 0.8;
    narrow.gaussianWeight = 0.2;
    narrow.samplerAttempts = 5 * params.samplerAttempts;
    const double r = ws.robotRadius();
    int spent = 0;
    while (!unconnected().empty()) {
        bridgeAll();
        if (unconnected().empty() || spent >= params.expansionMilestones) break;
        ++stats.expansionRounds;
        const int step = std::min(params.expansionStep, params.expansionMilestones - spent);
        const auto expandStep = static_cast<unsigned long>((step + 1) / 2);
        const auto growStep = static_cast<unsigned long>(step / 2);
        unsigned long before = prm.milestoneCount();
        prm.expandRoadmap(untilMilestones(prm, before + expandStep, 20 * expandStep + 100));
        if (growStep > 0) {
            if (stats.expansionRounds == 1)
                prm.setSampler(std::make_shared<MixtureValidStateSampler>(&si, narrow, 3.0 * r));
            const unsigned long mid = prm.milestoneCount();
            prm.growRoadmap(untilMilestones(prm, mid + growStep, 20 * growStep + 100));
        }
        // A round that adds nothing still costs its share, so the loop ends.
        spent += std::max(static_cast<int>(prm.milestoneCount() - before), step);
    }
    left = unconnected();
}

/// The PRM's graph as plain data, edge lengths the distances between ends.
Roadmap toRoadmap(const BridgingPrm& prm, RoadmapStats stats) {
    const og::PRM::Graph& g = prm.getRoadmap();
    std::vector<Point2> vertices(boost::num_vertices(g));
    for (Vertex v = 0; v < vertices.size(); ++v) vertices[v] = prm.point(v);
    std::vector<RoadmapEdge> edges;
    edges.reserve(boost::num_edges(g));
    for (auto [it, end] = boost::edges(g); it != end; ++it) {
        const int a = static_cast<int>(boost::source(*it, g)), b = static_cast<int>(boost::target(*it, g));
        edges.push_back({a, b, distance(vertices[static_cast<std::size_t>(a)], vertices[static_cast<std::size_t>(b)])});
    }
    return Roadmap(std::move(vertices), std::move(edges), std::move(stats));
}

}  // namespace

Roadmap RoadmapBuilder::build(const std::vector<NamedPoint>& required) const {
    if (required.empty()) throw InputError("required points", "need at least the start");
    for (std::size_t i = 0; i < required.size(); ++i)
        workspace_.requireValid(required[i].name, i == 0 ? "the start" : "site " + required[i].name, required[i].point);

    static std::mutex seedMutex;  // OMPL's seed is global; a build must not interleave with another
    std::lock_guard<std::mutex> lock(seedMutex);
    LogLevelGuard logGuard;
    const auto t0 = std::chrono::steady_clock::now();

    // Seed before any OMPL object exists, so that every RNG below (the
    // planner's, the samplers') is drawn from the same sequence each time.
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(params_.seed == 0 ? 1 : params_.seed);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

    const ob::SpaceInformationPtr si = makeSpaceInformation(workspace_, params_);
    const std::shared_ptr<BridgingPrm> prm = makePrm(si, params_, required[0].point);
    const auto milestones = static_cast<unsigned long>(params_.milestones);
    prm->growRoadmap(untilMilestones(*prm, milestones, 50 * milestones + 1000));
    RoadmapStats stats;
    stats.sampledMilestones = static_cast<int>(prm->milestoneCount());

    std::vector<Vertex> req;
    for (const NamedPoint& p : required) {
        ob::State* s = si->allocState();
        s->as<ob::RealVectorStateSpace::StateType>()->values[0] = p.point.x;
        s->as<ob::RealVectorStateSpace::StateType>()->values[1] = p.point.y;
        req.push_back(prm->addRequired(s));
    }
    std::vector<std::size_t> unconnected;
    connectRequired(*prm, *si, workspace_, params_, req, stats, unconnected);
    stats.expansionMilestones =
        static_cast<int>(prm->milestoneCount()) - stats.sampledMilestones - static_cast<int>(required.size());
    for (std::size_t i : unconnected) stats.unconnected.push_back(required[i].name);
    stats.buildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return toRoadmap(*prm, std::move(stats));
}

}  // namespace missionplan::geometry
