#include "solve/ExactSolver.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "common/Error.h"
#include "mission/Verifier.h"
#include "solve/BestFirstSearch.h"
#include "solve/DetourTable.h"
#include "solve/KeyTable.h"
#include "solve/LowerBound.h"
#include "solve/ResidualModel.h"
#include "solve/SearchLimits.h"

namespace missionplan {

void ExactParams::validate() const {
    if (maxStates < 1) throw InputError("max_states", "must be at least 1, got 0");
    if (std::isnan(memoryLimitMb) || memoryLimitMb < 0.0)
        throw InputError("memory_limit_mb", "must be >= 0 (0 = no limit), got " + std::to_string(memoryLimitMb));
    if (std::isnan(timeLimit) || timeLimit <= 0.0)
        throw InputError("time_limit", "must be positive (infinity = no limit), got " + std::to_string(timeLimit));
}

StoppingCriterionPtr ExactParams::stoppingCriterion() const {
    std::vector<StoppingCriterionPtr> c{std::make_shared<MaxStates>(maxStates)};
    if (memoryLimitMb > 0 && std::isfinite(memoryLimitMb)) c.push_back(std::make_shared<MaxMemory>(memoryLimitMb));
    if (std::isfinite(timeLimit)) c.push_back(std::make_shared<MaxRuntime>(timeLimit));
    return std::make_shared<AnyOf>(std::move(c));
}

namespace {

using detail::DetourTable;
using detail::Expansion;
using detail::GraphSearch;
using detail::KeyTable;
using detail::kNoParent;
using detail::ResidualModel;
using detail::SearchLimits;

// A product state in one word: the residual id (or kGoal) and position + 1.
std::uint64_t stateKey(std::uint32_t residual, int position) noexcept {
    return std::uint64_t{residual} << 32 | static_cast<std::uint32_t>(position + 1);
}
std::uint32_t residualOf(std::uint64_t key) noexcept { return static_cast<std::uint32_t>(key >> 32); }
int positionOf(std::uint64_t key) noexcept { return static_cast<int>(static_cast<std::uint32_t>(key)) - 1; }

// Product states (residual, position), A* with the lower bound or Dijkstra
// without it; with an incumbent, only states that may lead to a cheaper plan.
class ResidualStates {
public:
    ResidualStates(const Problem& problem, ResidualModel& model, const DetourTable& detours, detail::LowerBound* bound,
                   const Result* incumbent, std::uint64_t maxStates)
        : model_(model),
          detours_(detours),
          costs_(problem.costs()),
          bound_(bound),
          ceiling_(incumbent ? incumbent->cost : std::numeric_limits<double>::infinity()),
          pruning_(incumbent != nullptr),
          maxStates_(maxStates),
          states_(1),
          stamp_(static_cast<std::size_t>(problem.numSites()), 0),
          first_(model.initial()),
          // Tasks true on the empty segment count as completed even when the
          // first task that is not can never hold.
          bestTask_(first_ == ResidualModel::kDead ? model.completedAfter(-1) : model.task(first_)),
          boundWork_(bound ? bound->work() : 0) {}

    // A* when there is a bound: the queue is ordered by f = g + h, where h is
    // admissible but not always consistent (LowerBound.h), so a settled state
    // reached again more cheaply is re-opened; the goal is still settled at
    // the optimum. Without a bound h = 0, f = g, nothing is ever re-opened
    // and this is the plain Dijkstra. With an incumbent, a state whose f is
    // not below its cost cannot lead to a cheaper plan and is not stored.
    void start(GraphSearch& search) {
        const double h0 = first_ == ResidualModel::kDead || !bound_ ? 0.0 : (*bound_)(first_, -1);
        if (first_ != ResidualModel::kDead && h0 < ceiling_) {
            const std::uint64_t key = stateKey(first_, -1);
            states_.insert(&key);
            search.open({0.0, kNoParent, 0}, h0);
            if (bound_) lower_.push_back(h0);
        }
    }

    double lowerBound(std::uint32_t id) const { return bound_ ? lower_[id] : 0.0; }
    bool isGoal(std::uint32_t id) const { return residualOf(*states_.key(id)) == ResidualModel::kGoal; }
    int site(std::uint32_t id) const { return positionOf(*states_.key(id)); }

    Expansion expand(std::uint32_t id, double g, GraphSearch& search) {
        const std::uint64_t key = *states_.key(id);
        const std::uint32_t residual = residualOf(key);
        const int last = positionOf(key);
        ++round_;
        kids_.clear();
        // The visits that change the residual...
        auto [b, end] = model_.steps(residual);
        for (const auto* s = b; s != end; ++s) {
            stamp_[static_cast<std::size_t>(s->site)] = round_;
            if (s->target == ResidualModel::kDead) continue;
            if (s->target == ResidualModel::kDeadNext) {
                // A plan whose next task is dead still completed the tasks before it.
                bestTask_ = std::max(bestTask_, model_.completedAfter(model_.task(residual)));
                continue;
            }
            bestTask_ = std::max(bestTask_, model_.task(s->target));
            kids_.push_back({stateKey(s->target, s->site), 0, g + costs_.leg(last, s->site)});
        }
        // ...and the detours that only move the robot but may pay off.
        for (const int* q = detours_.begin(last); q != detours_.end(last); ++q)
            if (stamp_[static_cast<std::size_t>(*q)] != round_)
                kids_.push_back({stateKey(residual, *q), 0, g + costs_.leg(last, *q)});

        // Two passes so the children's cache misses overlap: hash them and
        // prefetch their table slots; then look them up for real.
        for (Kid& kid : kids_) {
            kid.hash = states_.hash(&kid.key);
            states_.prefetchSlot(kid.hash);
        }
        const double ceiling = ceiling_;
        detail::LowerBound* const bound = bound_;
        for (const Kid& kid : kids_) {
            if (kid.cost >= ceiling) continue;
            std::uint32_t found;
            double hk = -1.0;  // the new state's bound, once computed
            if (!pruning_ && states_.size() < maxStates_) {
                auto [at, inserted] = states_.insert(&kid.key, kid.hash);
                found = at;
                if (inserted) hk = bound ? (*bound)(residualOf(kid.key), positionOf(kid.key)) : 0.0;
            } else {
                found = states_.find(&kid.key, kid.hash);
                if (found == KeyTable::npos) {
                    // A new state: its bound first, as it may not be worth storing.
                    hk = bound ? (*bound)(residualOf(kid.key), positionOf(kid.key)) : 0.0;
                    if (kid.cost + hk >= ceiling) continue;
                    if (states_.size() >= maxStates_) return {SearchLimits::Stop::States, 0};
                    found = states_.insert(&kid.key, kid.hash).first;
                }
            }
            if (hk >= 0.0) {
                [[maybe_unused]] const std::uint32_t opened = search.open({kid.cost, id, 0}, kid.cost + hk);
                assert(opened == found);  // the table's ids are the driver's
                if (bound) lower_.push_back(hk);
                continue;
            }
            if (kid.cost < search.node(found).dist) {
                // Only with a bound can a settled state be reached more cheaply.
                const double hf = bound ? lower_[found] : 0.0;
                if (kid.cost + hf >= ceiling) continue;
                search.reopen(found, kid.cost, id, kid.cost + hf);
            }
        }
        // The bound's work counts as moves too (16 units about one move), so
        // the clock is read often enough when bounds are costly.
        std::uint64_t work = 0;
        if (bound) {
            work = (bound->work() - boundWork_) / 16;
            boundWork_ = bound->work();
        }
        return {SearchLimits::Stop::None, kids_.size() + work};
    }

    int tasksCompleted() const { return bestTask_; }
    int numTasks() const { return model_.numTasks(); }
    std::size_t bytes() const {
        return states_.bytes() + model_.bytes() + detours_.bytes() + kids_.capacity() * sizeof(Kid) +
               lower_.capacity() * sizeof(double) + (bound_ ? bound_->bytes() : 0);
    }

private:
    struct Kid {
        std::uint64_t key;
        std::uint64_t hash;
        double cost;
    };

    ResidualModel& model_;
    const DetourTable& detours_;
    const CostMatrix& costs_;
    detail::LowerBound* const bound_;
    // Plans must beat the incumbent's cost to be worth a state.
    const double ceiling_;
    const bool pruning_;
    const std::uint64_t maxStates_;
    KeyTable states_;
    std::vector<double> lower_;  // per state, the bound (empty without one)
    std::vector<Kid> kids_;
    // stamp_[s] == round_ marks the sites whose visit changes the residual
    // being expanded, so a detour there is not taken as a mere move.
    std::vector<std::uint32_t> stamp_;
    std::uint32_t round_ = 0;
    const std::uint32_t first_;
    int bestTask_;
    std::uint64_t boundWork_;
};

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
    SearchLimits limits(params_.stoppingCriterion(), progress);
    const auto expired = [&] { return limits.elapsed() > limits.timeLimit(); };
    bool prepared = prepareDetours(expired);
    if (prepared && params_.heuristic && (!bound_ || !bound_->complete())) {
        bound_ =
            std::make_unique<detail::LowerBound>(problem_->costs(), moves_, detours_->size() == 0, *model_, expired);
        prepared = bound_->complete();
    }
    detail::LowerBound* bound = params_.heuristic ? bound_.get() : nullptr;
    GraphSearch search(limits, "exact");
    ResidualStates space(*problem_, *model_, *detours_, bound, incumbent, limits.maxStates());
    if (!prepared) return search.giveUp(limits.checkClock(), space.tasksCompleted());
    return search.run(space, incumbent);
}

}  // namespace missionplan
