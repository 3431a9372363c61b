#include "solve/GaPlanSearch.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "solve/GeneticAlgorithm.h"

namespace missionplan {

namespace {

bool fitter(const PlanIndividual& a, const PlanIndividual& b) {
    if (a.valid != b.valid) return a.valid;
    if (a.valid) return a.cost < b.cost;
    if (a.tasksCompleted != b.tasksCompleted) return a.tasksCompleted > b.tasksCompleted;
    return a.cost < b.cost;
}

}  // namespace

GaPlanSearch::GaPlanSearch(const Problem& problem, const GaParams& params, std::uint64_t seed,
                           std::shared_ptr<const CandidateLists> candidates)
    : problem_(&problem),
      params_(&params),
      rng_(seed),
      verifier_(problem.mission(), problem.costs()),
      construction_(problem.mission(), problem.costs()),
      localSearch_(problem.mission(), problem.costs(), std::move(candidates)) {
    for (const Task& t : problem.mission().tasks()) segmentTasks_ += !t.trueOnEmpty();
    construction_.useCandidates(localSearch_.candidates());
}

void GaPlanSearch::evaluate(PlanIndividual& ind) {
    ++evaluations_;
    verifier_.verify(ind.plan.data(), ind.plan.size(), check_, 1, false);
    ind.valid = check_.valid;
    ind.tasksCompleted = check_.tasksCompleted;
    if (check_.valid) {
        ind.plan.resize(check_.length);
        ind.cost = check_.cost;
    } else {
        ind.cost = std::numeric_limits<double>::infinity();
    }
}

void GaPlanSearch::noteValid() {
    if (firstValid_ < 0.0 && deadline_) firstValid_ = deadline_->elapsed();
}

void GaPlanSearch::build(PlanIndividual& ind, double noise) {
    // An expired deadline leaves the plan unfinished (invalid).
    construction_.build(ind.plan, rng_, noise, deadline_);
    evaluate(ind);
    if (ind.valid) {
        noteValid();
        localSearch_.improve(ind.plan, ind.cost, deadline_);
    }
    ind.stale = 0;
}

void GaPlanSearch::initialise() {
    const int size = localSearch_.large() ? params_->largePopulation : params_->populationSize;
    pop_.assign(static_cast<std::size_t>(size), PlanIndividual{});
    // A run that may stop early gets a valid plan in milliseconds first: the
    // cheapest insertion below costs O(n^3) on a tour of n sites (seconds at
    // 2,000), its local search more. Built by its own Construction and not
    // counted, so that it changes nothing unless the run stops before the
    // first individual is finished.
    PlanIndividual fast;
    if (deadline_ && deadline_->active()) {
        Construction quick(problem_->mission(), problem_->costs());
        quick.useCandidates(localSearch_.candidates());  // large missions: rounds without rescans
        quick.buildFast(fast.plan);
        verifier_.verify(fast.plan.data(), fast.plan.size(), check_, 1, false);
        fast.valid = check_.valid;
        fast.tasksCompleted = check_.tasksCompleted;
        if (fast.valid) {
            fast.plan.resize(check_.length);
            fast.cost = check_.cost;
            noteValid();
            // Under a time limit, improve it first: on thousands of sites the
            // first cheapest insertion may not finish within the limit. The
            // local search is deterministic (its cache only saves work), so
            // the population's search is as it was; its moves are not
            // counted either, so a run that does not reach its limit gives
            // the same plan and counts as without the limit.
            if (deadline_->timed()) {
                const std::uint64_t before = localSearch_.evaluations();
                localSearch_.improve(fast.plan, fast.cost, deadline_);
                uncounted_ += localSearch_.evaluations() - before;
            }
        }
    }
    // The first individual is the plain greedy plan; the others are greedy
    // with noise on the insertion costs, for a spread of starting points.
    for (std::size_t i = 0; i < pop_.size(); ++i) {
        if (deadline_ && deadline_->check()) break;
        build(pop_[i], i == 0 ? 0.0 : 0.5);
    }
    best_ = pop_[0];
    for (const PlanIndividual& ind : pop_)
        if (fitter(ind, best_)) best_ = ind;
    // Only a run stopped before its population was built keeps it.
    if (expired() && fitter(fast, best_)) best_ = fast;
}

int GaPlanSearch::validCount() const {
    return static_cast<int>(std::count_if(pop_.begin(), pop_.end(), [](const PlanIndividual& p) { return p.valid; }));
}

std::size_t GaPlanSearch::tournament(std::size_t not_) {
    const std::size_t n = pop_.size();
    std::size_t a = rng_.below(n - 1), b = rng_.below(n - 1);
    if (a >= not_) ++a;
    if (b >= not_) ++b;
    return fitter(pop_[b], pop_[a]) ? b : a;
}

void GaPlanSearch::crossover(const PlanIndividual& a, const PlanIndividual& b, std::vector<int>& child) {
    // Each task's segment from one parent or the other. A segment starts
    // with nothing seen, so it completes its task in the child exactly as in
    // its parent: the child is valid by construction.
    Verification va, vb;
    verifier_.verify(a.plan.data(), a.plan.size(), va, 1, true);
    verifier_.verify(b.plan.data(), b.plan.size(), vb, 1, true);
    evaluations_ += 2;
    child.clear();
    long startA = 0, startB = 0;
    const int k = problem_->mission().numTasks();
    // One or two crossing points, so long runs of tasks stay together.
    int cut1 = static_cast<int>(rng_.below(static_cast<std::uint64_t>(k))),
        cut2 = static_cast<int>(rng_.below(static_cast<std::uint64_t>(k)));
    if (cut1 > cut2) std::swap(cut1, cut2);
    for (int t = 0; t < k; ++t) {
        const long endA = va.completion[static_cast<std::size_t>(t)], endB = vb.completion[static_cast<std::size_t>(t)];
        const bool fromB = t > cut1 && t <= cut2;
        const std::vector<int>& src = fromB ? b.plan : a.plan;
        const long s = fromB ? startB : startA, e = fromB ? endB : endA;
        child.insert(child.end(), src.begin() + s, src.begin() + e);
        startA = endA;
        startB = endB;
    }
}

bool GaPlanSearch::doubleBridge(std::vector<int>& plan) {
    const std::size_t L = plan.size();
    if (L < 8) return false;
    // On large missions the three cuts lie within a window of kBridgeWindow
    // visits (a local double bridge, as for iterated 3-opt and LK on large
    // tours: a kick across the whole plan is mostly undone or wasted).
    std::size_t c[3];
    if (localSearch_.large() && L > kBridgeWindow) {
        const std::size_t base = rng_.below(L - kBridgeWindow + 1);
        for (std::size_t& x : c) x = base + 1 + rng_.below(kBridgeWindow - 1);
    } else {
        for (std::size_t& x : c) x = 1 + rng_.below(L - 1);
    }
    std::sort(c, c + 3);
    if (c[0] == c[1] || c[1] == c[2]) return false;
    std::vector<int> out;
    out.reserve(L);
    out.insert(out.end(), plan.begin(), plan.begin() + static_cast<std::ptrdiff_t>(c[0]));
    out.insert(out.end(), plan.begin() + static_cast<std::ptrdiff_t>(c[1]),
               plan.begin() + static_cast<std::ptrdiff_t>(c[2]));
    out.insert(out.end(), plan.begin() + static_cast<std::ptrdiff_t>(c[0]),
               plan.begin() + static_cast<std::ptrdiff_t>(c[1]));
    out.insert(out.end(), plan.begin() + static_cast<std::ptrdiff_t>(c[2]), plan.end());
    ++evaluations_;
    verifier_.verify(out.data(), out.size(), check_, 1, false);
    if (!check_.valid) return false;
    plan.swap(out);
    plan.resize(check_.length);
    return true;
}

void GaPlanSearch::ruinAndRecreate(std::vector<int>& plan) {
    const std::size_t L = plan.size();
    if (L == 0) return;
    construction_.owners(plan, owner_);
    // Mostly small ruins (a few sites); one in five up to half the plan.
    // On large missions ruins stay local and small (kLargeRuin at most, a
    // few times that now and then): the search then repairs them in O(ruin).
    const bool large = localSearch_.large();
    const std::size_t small = std::min<std::size_t>(L, 3 + std::min(L / 8, large ? kLargeRuin : L));
    const std::size_t big = large ? std::min(L / 2, 3 * kLargeRuin) : L / 2;
    const std::size_t maxRuin = rng_.uniform() < 0.2 ? std::max<std::size_t>(small, big) : small;
    const std::size_t k = 1 + rng_.below(std::max<std::size_t>(maxRuin, 1));
    removed_.assign(L, 0);
    const std::uint64_t kind = rng_.below(3);
    if (kind == 0) {
        // A run of consecutive visits.
        const std::size_t s = rng_.below(L - k + 1);
        for (std::size_t q = s; q < s + k; ++q) removed_[q] = 1;
    } else if (kind == 1) {
        // Visits near a random one (by travel cost either way).
        const std::size_t centre = rng_.below(L);
        const CostMatrix& c = problem_->costs();
        key_.resize(L);
        order_.resize(L);
        for (std::size_t q = 0; q < L; ++q) {
            key_[q] = std::min(c.at(plan[centre], plan[q]), c.at(plan[q], plan[centre]));
            order_[q] = static_cast<int>(q);
        }
        // (Only the k nearest are needed; the order is total, so this is the
        // full sort's prefix.)
        std::partial_sort(order_.begin(), order_.begin() + static_cast<std::ptrdiff_t>(k), order_.end(),
                          [&](int x, int y) {
                              return key_[static_cast<std::size_t>(x)] < key_[static_cast<std::size_t>(y)] ||
                                     (key_[static_cast<std::size_t>(x)] == key_[static_cast<std::size_t>(y)] && x < y);
                          });
        for (std::size_t q = 0; q < k; ++q) removed_[static_cast<std::size_t>(order_[q])] = 1;
    } else {
        // Random visits.
        for (std::size_t q = 0; q < k; ++q) removed_[rng_.below(L)] = 1;
    }
    std::size_t w = 0;
    for (std::size_t q = 0; q < L; ++q)
        if (!removed_[q]) {
            plan[w] = plan[q];
            owner_[w] = owner_[q];
            ++w;
        }
    plan.resize(w);
    owner_.resize(w);
    construction_.repair(plan, owner_, rng_, 0.2 * rng_.uniform(), deadline_);
}

void GaPlanSearch::immigrate(const PlanIndividual& migrant) {
    if (!migrant.valid) return;
    std::size_t worst = 0;
    for (std::size_t i = 0; i < pop_.size(); ++i) {
        if (pop_[i].valid && pop_[i].plan == migrant.plan) return;
        if (fitter(pop_[worst], pop_[i])) worst = i;
    }
    pop_[worst] = migrant;
    pop_[worst].stale = 0;
}

bool GaPlanSearch::updateBest() {
    bool improved = false;
    for (const PlanIndividual& ind : pop_)
        if (fitter(ind, best_)) {
            best_ = ind;
            improved = true;
        }
    if (best_.valid) noteValid();
    return improved;
}

bool GaPlanSearch::generation() {
    const std::size_t n = pop_.size();
    const int restartAfter = params_->restartAfter;  // (largeRestartAfter on large missions)
    std::size_t bestIdx = 0;
    for (std::size_t i = 1; i < n; ++i)
        if (fitter(pop_[i], pop_[bestIdx])) bestIdx = i;
    for (std::size_t i = 0; i < n && !expired(); ++i) {
        PlanIndividual& cur = pop_[i];
        if (!cur.valid) {
            build(cur, 0.5);
            continue;
        }
        if (segmentTasks_ >= 2 && n >= 2 && rng_.uniform() < params_->crossoverRate * 0.5)
            crossover(cur, pop_[tournament(i)], child_.plan);
        else
            child_.plan = cur.plan;
        if (!(rng_.uniform() < 0.25 && doubleBridge(child_.plan))) ruinAndRecreate(child_.plan);
        evaluate(child_);
        if (child_.valid) localSearch_.improve(child_.plan, child_.cost, deadline_, cur.plan);
        const double tol = 1e-10 * (1.0 + std::abs(cur.cost));
        if (child_.valid && child_.cost < cur.cost - tol) {
            cur.plan.swap(child_.plan);
            cur.cost = child_.cost;
            cur.stale = 0;
        } else {
            // Sideways moves are taken; so, now and then, is a slightly worse
            // child (never by the island's best individual), which lets the
            // individual leave a local optimum that no single ruin escapes.
            const bool sideways = child_.valid && child_.cost <= cur.cost + tol;
            const bool uphill = child_.valid && i != bestIdx && rng_.uniform() < 0.1 &&
                                child_.cost < cur.cost * (1.0 + 0.03 * rng_.uniform());
            if (sideways || uphill) {
                cur.plan.swap(child_.plan);
                cur.cost = child_.cost;
            }
            const int after = localSearch_.large() ? params_->largeRestartAfter : restartAfter;
            if (++cur.stale > after && i != bestIdx && !expired()) build(cur, 1.0 + rng_.uniform());
        }
    }
    return updateBest();
}

}  // namespace missionplan
