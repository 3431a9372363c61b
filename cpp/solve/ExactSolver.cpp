#include "solve/ExactSolver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "common/Error.h"
#include "mission/Verifier.h"
#include "solve/DetourTable.h"
#include "solve/KeyTable.h"
#include "solve/LowerBound.h"
#include "solve/ResidualModel.h"
#include "solve/SearchLimits.h"
#include "solve/SearchQueue.h"

namespace missionplan {

void ExactParams::validate() const {
    if (maxStates < 1) throw InputError("max_states", "must be at least 1, got 0");
    if (std::isnan(memoryLimitMb) || memoryLimitMb < 0.0)
        throw InputError("memory_limit_mb", "must be >= 0 (0 = no limit), got " + std::to_string(memoryLimitMb));
    if (std::isnan(timeLimit) || timeLimit <= 0.0)
        throw InputError("time_limit", "must be positive (infinity = no limit), got " + std::to_string(timeLimit));
}

namespace {

using detail::DetourTable;
using detail::Entry;
using detail::KeyTable;
using detail::kNoParent;
using detail::Later;
using detail::Node;
using detail::ResidualModel;
using detail::SearchLimits;

// A product state in one word: the residual id (or kGoal) and position + 1.
std::uint64_t stateKey(std::uint32_t residual, int position) noexcept {
    return std::uint64_t{residual} << 32 | static_cast<std::uint32_t>(position + 1);
}
std::uint32_t residualOf(std::uint64_t key) noexcept { return static_cast<std::uint32_t>(key >> 32); }
int positionOf(std::uint64_t key) noexcept { return static_cast<int>(static_cast<std::uint32_t>(key)) - 1; }

}  // namespace

ExactSolver::ExactSolver(const Problem& problem, ExactParams params) : problem_(&problem), params_(params) {
    params_.validate();
}

ExactSolver::~ExactSolver() = default;
ExactSolver::ExactSolver(ExactSolver&&) noexcept = default;
ExactSolver& ExactSolver::operator=(ExactSolver&&) noexcept = default;

Result ExactSolver::solve(const ProgressCallback& progress) const {
    return params_.residualKeys ? solveResidual(progress, nullptr) : solveSeenSet(progress);
}

Result ExactSolver::solve(const Result& incumbent, const ProgressCallback& progress) const {
    if (!params_.residualKeys || !incumbent.valid) return solve(progress);
    // The bound to beat is the plan's cost as the verifier sums it (the
    // search sums legs in the same order), not as another solver reported it.
    Result checked;
    checked.plan = incumbent.plan;
    const Verification v = Verifier(problem_->mission(), problem_->costs()).verify(checked.plan);
    if (!v.valid) return solve(progress);
    checked.plan.resize(v.length);
    checked.valid = true;
    checked.cost = v.cost;
    return solveResidual(progress, &checked);
}

void ExactSolver::prepareModel() const {
    if (model_) return;
    const Mission& mission = problem_->mission();
    moves_.clear();
    for (int s = 0; s < problem_->numSites(); ++s)
        if (!mission.isAvoided(s)) moves_.push_back(s);
    model_ = std::make_unique<ResidualModel>(mission);
}

bool ExactSolver::prepareDetours(const std::function<bool()>& expired) const {
    prepareModel();
    if (!detours_ || !detours_->complete())
        detours_ = std::make_unique<DetourTable>(problem_->costs(), moves_, expired);
    return detours_->complete();
}

ExactEstimate ExactSolver::estimate(std::uint64_t moveBudget, const std::function<bool()>& expired) const {
    prepareModel();
    ExactEstimate e;
    const std::uint32_t first = model_->initial();
    if (first == ResidualModel::kGoal || first == ResidualModel::kDead) {
        e.complete = true;
        e.states = e.moves = 1;
        return e;
    }
    // Residuals in the order they are found (breadth first), each counted
    // with the positions its states can have: the sites of its task (where
    // the visits that changed it went), a detour site, or where the task
    // began. Enumerating costs about as much as the moves counted, so the
    // budget bounds the estimate's own work too.
    const Mission& mission = problem_->mission();
    const auto n = static_cast<std::uint64_t>(problem_->numSites());
    // The bound below without any detour is a lower bound of the one with
    // them: when it is already over the budget, the O(n^3) detour table is
    // not needed to say no (the same answer as with it).
    double lower = 0.0;
    for (int t = 0; t < mission.numTasks(); ++t) {
        double atoms = 0.0;
        for (int site : mission.task(t).atoms()) atoms += !mission.isAvoided(site);
        lower += model_->residualBound(t) * std::min(static_cast<double>(n) + 1.0, atoms + 1.0) * atoms;
    }
    if (lower > 4.0 * static_cast<double>(moveBudget)) return e;
    if (!prepareDetours(expired)) return e;
    const std::uint64_t detourSites = detours_->distinctSites();
    const std::uint64_t detoursPerState = (detours_->size() + n) / (n + 1);
    std::vector<std::uint64_t> positions(static_cast<std::size_t>(mission.numTasks()));
    for (int t = 0; t < mission.numTasks(); ++t) {
        std::uint64_t atoms = 0;
        for (int site : mission.task(t).atoms()) atoms += !mission.isAvoided(site);
        positions[static_cast<std::size_t>(t)] = std::min(n + 1, atoms + detourSites + 1);
    }
    // First from the circuits' shapes alone: enumerating residuals far beyond
    // the budget would cost seconds only to say no.
    double bound = 0.0;
    for (int t = 0; t < mission.numTasks(); ++t) {
        double atoms = 0.0;
        for (int site : mission.task(t).atoms()) atoms += !mission.isAvoided(site);
        bound += model_->residualBound(t) * static_cast<double>(positions[static_cast<std::size_t>(t)]) *
                 (atoms + static_cast<double>(detoursPerState));
    }
    if (bound > 4.0 * static_cast<double>(moveBudget)) return e;
    std::vector<char> begun(static_cast<std::size_t>(mission.numTasks()), 0);
    for (std::uint32_t r = 0; r < model_->size(); ++r) {
        // A task's first residual is met first: its states also sit where the
        // task before ended.
        const auto t = static_cast<std::size_t>(model_->task(r));
        const std::uint64_t p = begun[t] ? positions[t] : n + 1;
        begun[t] = 1;
        auto [b, end] = model_->steps(r);
        e.states += p;
        e.moves += p * (static_cast<std::uint64_t>(end - b) + detoursPerState);
        if (e.moves > moveBudget) {
            e.residuals = model_->size();
            return e;
        }
    }
    e.complete = true;
    e.residuals = model_->size();
    return e;
}

Result ExactSolver::solveResidual(const ProgressCallback& progress, const Result* incumbent) const {
    SearchLimits limits(params_, progress);
    const auto expired = [&] { return limits.elapsed() > params_.timeLimit; };
    bool prepared = prepareDetours(expired);
    if (prepared && params_.heuristic && (!bound_ || !bound_->complete())) {
        bound_ =
            std::make_unique<detail::LowerBound>(problem_->costs(), moves_, detours_->size() == 0, *model_, expired);
        prepared = bound_->complete();
    }
    detail::LowerBound* bound = params_.heuristic ? bound_.get() : nullptr;
    // Plans must beat the incumbent's cost to be worth a state.
    const double ceiling = incumbent ? incumbent->cost : std::numeric_limits<double>::infinity();
    const bool pruning = incumbent != nullptr;
    ResidualModel& model = *model_;
    const DetourTable& detours = *detours_;
    const CostMatrix& costs = problem_->costs();
    const std::uint64_t maxStates = limits.maxStates();

    KeyTable states(1);
    std::vector<Node> nodes;
    std::vector<double> lower;  // per state, the bound (empty without one)
    std::vector<Entry> heap;
    struct Kid {
        std::uint64_t key;
        std::uint64_t hash;
        double cost;
    };
    std::vector<Kid> kids;
    // stamp[s] == round marks the sites whose visit changes the residual
    // being expanded, so a detour there is not taken as a mere move.
    std::vector<std::uint32_t> stamp(static_cast<std::size_t>(problem_->numSites()), 0);
    std::uint32_t round = 0;
    std::uint64_t seq = 0, expanded = 0;

    Result r;
    r.solver = "exact";
    auto bytes = [&] {
        return states.bytes() + model.bytes() + detours.bytes() + nodes.capacity() * sizeof(Node) +
               heap.capacity() * sizeof(Entry) + kids.capacity() * sizeof(Kid) + lower.capacity() * sizeof(double) +
               (bound ? bound->bytes() : 0);
    };
    auto finish = [&](Result& res) -> Result& {
        res.evaluations = expanded;
        res.states = states.size();
        res.timeS = limits.elapsed();
        return res;
    };
    const std::uint32_t first = model.initial();
    // Tasks true on the empty segment count as completed even when the
    // first task that is not can never hold.
    int bestTask = first == ResidualModel::kDead ? model.completedAfter(-1) : model.task(first);
    auto giveUp = [&](SearchLimits::Stop stop) -> Result {
        r.valid = false;
        r.optimal = false;
        r.interrupted = stop == SearchLimits::Stop::Interrupted;
        r.tasksCompleted = bestTask;
        r.stopReason = limits.reason(stop, states.size());
        return finish(r);
    };
    if (!prepared) return giveUp(SearchLimits::Stop::Time);

    // A* when there is a bound: the queue is ordered by f = g + h, where h is
    // admissible but not always consistent (LowerBound.h), so a settled state
    // reached again more cheaply is re-opened; the goal is still settled at
    // the optimum. Without a bound h = 0, f = g, nothing is ever re-opened
    // and this is the plain Dijkstra. With an incumbent, a state whose f is
    // not below its cost cannot lead to a cheaper plan and is not stored.
    const double h0 = first == ResidualModel::kDead || !bound ? 0.0 : (*bound)(first, -1);
    if (first != ResidualModel::kDead && h0 < ceiling) {
        const std::uint64_t key = stateKey(first, -1);
        states.insert(&key);
        nodes.push_back({0.0, kNoParent, 0});
        if (bound) lower.push_back(h0);
        heap.push_back({h0, seq++, 0});
    }
    // The largest f settled so far: a lower bound on the optimum (every f
    // settled is at most the optimum), reported as progress.
    double frontier = 0.0;
    std::uint64_t boundWork = bound ? bound->work() : 0;

    while (!heap.empty()) {
        std::pop_heap(heap.begin(), heap.end(), Later{});
        const Entry e = heap.back();
        heap.pop_back();
        const double h = bound ? lower[e.id] : 0.0;
        if (nodes[e.id].closed || e.cost > nodes[e.id].dist + h) continue;  // stale entry
        nodes[e.id].closed = 1;
        const double g = nodes[e.id].dist;
        frontier = std::max(frontier, e.cost);
        const std::uint64_t key = *states.key(e.id);
        const std::uint32_t residual = residualOf(key);
        const int last = positionOf(key);

        if (residual == ResidualModel::kGoal) {
            for (std::uint32_t id = e.id; nodes[id].parent != kNoParent; id = nodes[id].parent)
                r.plan.push_back(positionOf(*states.key(id)));
            std::reverse(r.plan.begin(), r.plan.end());
            r.valid = true;
            r.optimal = true;
            r.cost = g;
            r.tasksCompleted = model.numTasks();
            r.stopReason = "optimal plan found";
            return finish(r);
        }

        ++expanded;
        ++round;
        kids.clear();
        // The visits that change the residual...
        auto [b, end] = model.steps(residual);
        for (const auto* s = b; s != end; ++s) {
            stamp[static_cast<std::size_t>(s->site)] = round;
            if (s->target == ResidualModel::kDead) continue;
            if (s->target == ResidualModel::kDeadNext) {
                // A plan whose next task is dead still completed the tasks before it.
                bestTask = std::max(bestTask, model.completedAfter(model.task(residual)));
                continue;
            }
            bestTask = std::max(bestTask, model.task(s->target));
            kids.push_back({stateKey(s->target, s->site), 0, g + costs.leg(last, s->site)});
        }
        // ...and the detours that only move the robot but may pay off.
        for (const int* q = detours.begin(last); q != detours.end(last); ++q)
            if (stamp[static_cast<std::size_t>(*q)] != round)
                kids.push_back({stateKey(residual, *q), 0, g + costs.leg(last, *q)});

        // Two passes so the children's cache misses overlap: hash them and
        // prefetch their table slots; then look them up for real.
        for (Kid& kid : kids) {
            kid.hash = states.hash(&kid.key);
            states.prefetchSlot(kid.hash);
        }
        for (const Kid& kid : kids) {
            if (kid.cost >= ceiling) continue;
            std::uint32_t id;
            double hk = -1.0;  // the new state's bound, once computed
            if (!pruning && states.size() < maxStates) {
                auto [found, inserted] = states.insert(&kid.key, kid.hash);
                id = found;
                if (inserted) hk = bound ? (*bound)(residualOf(kid.key), positionOf(kid.key)) : 0.0;
            } else {
                id = states.find(&kid.key, kid.hash);
                if (id == KeyTable::npos) {
                    // A new state: its bound first, as it may not be worth storing.
                    hk = bound ? (*bound)(residualOf(kid.key), positionOf(kid.key)) : 0.0;
                    if (kid.cost + hk >= ceiling) continue;
                    if (states.size() >= maxStates) return giveUp(SearchLimits::Stop::States);
                    id = states.insert(&kid.key, kid.hash).first;
                }
            }
            if (hk >= 0.0) {
                nodes.push_back({kid.cost, e.id, 0});
                if (bound) lower.push_back(hk);
                heap.push_back({kid.cost + hk, seq++, id});
                std::push_heap(heap.begin(), heap.end(), Later{});
                continue;
            }
            Node& node = nodes[id];
            if (kid.cost < node.dist) {
                // Only with a bound can a settled state be reached more cheaply.
                const double hk = bound ? lower[id] : 0.0;
                if (kid.cost + hk >= ceiling) continue;
                node.dist = kid.cost;
                node.parent = e.id;
                node.closed = 0;
                heap.push_back({kid.cost + hk, seq++, id});
                std::push_heap(heap.begin(), heap.end(), Later{});
            }
        }
        // The bound's work counts as moves too (16 units about one move), so
        // the clock is read often enough when bounds are costly.
        std::uint64_t work = 0;
        if (bound) {
            work = (bound->work() - boundWork) / 16;
            boundWork = bound->work();
        }
        const auto stop = limits.afterExpansion(expanded, frontier, bytes(), kids.size() + work);
        if (stop != SearchLimits::Stop::None) return giveUp(stop);
    }

    if (incumbent) {
        // Nothing cheaper than the incumbent: it is optimal.
        r.valid = true;
        r.optimal = true;
        r.cost = incumbent->cost;
        r.plan = incumbent->plan;
        r.tasksCompleted = model.numTasks();
        r.stopReason = "optimal plan found";
        return finish(r);
    }
    detail::markProvedInfeasible(r, bestTask);
    return finish(r);
}

}  // namespace missionplan
