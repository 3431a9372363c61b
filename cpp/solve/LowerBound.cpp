#include "solve/LowerBound.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>
#include <utility>

namespace missionplan::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Keeps rounding in the bound's sums from putting it above a plan's cost.
constexpr double kSafety = 1.0 - 1e-9;
// Work caps, so that one expansion (which may meet hundreds of new
// residuals) stays cheap enough for the time limit: a residual's tree is
// computed only over at most kResidualTreeClauses clauses (a task's first
// residual, computed once, up to kTaskTreeClauses), a link only when it
// takes at most kLinkPairs distances. Beyond them the part counts 0, which
// is still a lower bound; such problems are far beyond the exact search
// anyway.
constexpr std::size_t kResidualTreeClauses = 64;
constexpr std::size_t kTaskTreeClauses = 512;
constexpr std::size_t kLinkPairs = 1u << 16;
// Tasks are solved exactly (solveTask) when they have at most this many
// residuals, within this much work in all (about a distance looked up each).
constexpr std::size_t kTaskResiduals = 1u << 16;
constexpr std::uint64_t kTaskWork = std::uint64_t{1} << 29;
// A pattern bound (buildPattern) keeps at most this many groups of a task.
constexpr std::size_t kPatternGroups = 16;

// x as a float no larger than x (infinity stays infinity).
float down(double x) {
    auto f = static_cast<float>(x);
    if (static_cast<double>(f) > x) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
    return f;
}

}  // namespace

LowerBound::LowerBound(const CostMatrix& costs, const std::vector<int>& moves, bool metric, ResidualModel& model,
                       const std::function<bool()>& expired, BoundParts parts)
    : costs_(&costs), model_(&model) {
    useDegree_ = parts.degree;
    clause_.push_back(0);
    const int n = costs.numSites();
    if (!metric) {
        // Floyd-Warshall over the non-avoided sites as intermediates; the
        // start is only ever left, so its row is closed at the end.
        stride_ = static_cast<std::size_t>(n);
        dist_.assign((static_cast<std::size_t>(n) + 1) * stride_, 0.0);
        for (int p = -1; p < n; ++p)
            for (int q = 0; q < n; ++q)
                dist_[static_cast<std::size_t>(p + 1) * stride_ + static_cast<std::size_t>(q)] = costs.leg(p, q);
        double* site = dist_.data() + stride_;  // rows of the sites
        for (int k : moves) {
            if (expired && expired()) {
                complete_ = false;
                return;
            }
            const double* rowK = site + static_cast<std::size_t>(k) * stride_;
            for (int p = -1; p < n; ++p) {
                double* rowP = dist_.data() + static_cast<std::size_t>(p + 1) * stride_;
                const double pk = rowP[k];
                for (int q = 0; q < n; ++q) rowP[q] = std::min(rowP[q], pk + rowK[q]);
            }
        }
    }
    countGates(model.mission());
    // The tasks' first residuals, last task first: each one's clauses and
    // tree, the link into it from the task before, and the later parts.
    const int k = model.numTasks();
    tasks_.assign(static_cast<std::size_t>(k), {});
    learned_.resize(static_cast<std::size_t>(k));
    std::vector<std::vector<int>> completing(static_cast<std::size_t>(k));
    for (int t = 0; t < k; ++t) {
        if (model.completedAfter(t - 1) != t) continue;  // holds on the empty segment
        const std::uint32_t init = model.initialOf(t);
        if (init == ResidualModel::kDead || init == ResidualModel::kGoal) continue;
        ResidualModel::Necessary nec = model.necessary(init);
        TaskPart& part = tasks_[static_cast<std::size_t>(t)];
        std::tie(part.begin, part.end) = store(nec, t);
        const Trees tr = trees(part.begin, part.end, t, true);
        part.tree = std::max(tr.tree, tr.free);
        completing[static_cast<std::size_t>(t)] = std::move(nec.changing);
    }
    // The degree bound's part of each task, from its first residual: the
    // predecessors of its first hit are the relevant sites of the tasks back
    // to the last one with hits (a clause kept).
    int prev = -1;  // the previous nontrivial task
    for (int t = model.completedAfter(-1); t < k && useDegree_; prev = t, t = model.completedAfter(t)) {
        TaskPart& part = tasks_[static_cast<std::size_t>(t)];
        if (part.end - part.begin > kTaskTreeClauses) {
            useDegree_ = false;  // too large to be worth it; the tree bound alone
            break;
        }
        keepDisjoint(part.begin, part.end);
        if (prev >= 0) part.degree = degreeOf(part.begin, part.end, completing[static_cast<std::size_t>(prev)]);
    }
    // Each task's part: the larger of the tree's (its tree and the link into
    // it) and the degree bound's; summed over the tasks after the next one.
    for (int t = k - 1; t >= 0; --t) {
        const int next = model.completedAfter(t);
        if (next >= k) continue;
        const TaskPart& n = tasks_[static_cast<std::size_t>(next)];
        const int after = model.completedAfter(next);
        if (after >= k) continue;
        const TaskPart& a = tasks_[static_cast<std::size_t>(after)];
        const double tree = a.tree + link(completing[static_cast<std::size_t>(next)], a.begin, a.end);
        tasks_[static_cast<std::size_t>(t)].later = n.later + std::max(tree, a.degree);
    }
    // Whole tasks after the first solved exactly, last first (each one's
    // completions then lead into exact costs where the next one was solved
    // too). Not the first: the search itself does that one, from the start.
    // The tasks not solved, the first among them, get a pattern bound.
    std::vector<int> order;
    for (int t = model.completedAfter(-1); t < k; t = model.completedAfter(t)) order.push_back(t);
    std::uint64_t budget = kTaskWork;
    for (std::size_t i = order.size(); i-- > 0;) {
        if (expired && expired()) break;
        const int t = order[i];
        const bool solved = parts.exactTasks && i > 0 && solveTask(t, expired, budget);
        if (!solved && parts.patterns) buildPattern(t, completing[static_cast<std::size_t>(t)], expired, budget);
    }
}

void LowerBound::buildPattern(int t, const std::vector<int>& completing, const std::function<bool()>& expired,
                              std::uint64_t& budget) {
    const TaskPart& part = tasks_[static_cast<std::size_t>(t)];
    if (part.end - part.begin > kTaskTreeClauses) return;
    // Groups: the first residual's disjoint clauses (one per set of copies),
    // the most isolated first (the largest least two legs to other clauses).
    keepDisjoint(part.begin, part.end);
    neighbours(part.begin, part.end);
    const std::uint32_t base = clause_[part.begin];
    std::vector<std::pair<double, std::uint32_t>> groups;
    for (std::uint32_t c = part.begin; c < part.end; ++c) {
        if (!keep_[c] || group_[c] != c) continue;
        double both = kInf;
        for (std::uint32_t x = clause_[c]; x < clause_[c + 1]; ++x)
            both = std::min(both, m1_[x - base] + m2_[x - base]);
        groups.push_back({both == kInf ? 0.0 : both, c});
    }
    if (groups.size() < 2) return;
    std::stable_sort(groups.begin(), groups.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    if (groups.size() > kPatternGroups) groups.resize(kPatternGroups);
    Pattern pat;
    pat.groups = static_cast<int>(groups.size());
    for (std::size_t g = 0; g < groups.size(); ++g) {
        const std::uint32_t c = groups[g].second;
        for (std::uint32_t x = clause_[c]; x < clause_[c + 1]; ++x) {
            pat.sites.push_back(sites_[x]);
            pat.groupOf.push_back(static_cast<int>(g));
        }
    }
    const std::size_t S = pat.sites.size();
    const std::size_t masks = std::size_t{1} << pat.groups;
    const std::uint64_t work = masks * S * S + S * completing.size();
    if (work > budget) return;
    budget -= work;
    for (std::size_t i = 0; i < S; ++i) pat.bySite.push_back({pat.sites[i], static_cast<int>(i)});
    std::sort(pat.bySite.begin(), pat.bySite.end());
    std::vector<float> between(S * S);
    for (std::size_t i = 0; i < S; ++i)
        for (std::size_t j = 0; j < S; ++j) between[i * S + j] = down(d(pat.sites[i], pat.sites[j]));
    // value[mask * S + i]: the least cost to go with the robot at site i and
    // the groups in mask still to visit: each of them, then the task's
    // completion at a site e and the bound after it (exitCost).
    pat.value.assign(masks * S, std::numeric_limits<float>::infinity());
    for (std::size_t i = 0; i < S; ++i) {
        double best = kInf;
        for (int e : completing) best = std::min(best, d(pat.sites[i], e) + exitCost(t, e));
        pat.value[i] = down(best);
    }
    for (std::size_t mask = 1; mask < masks; ++mask) {
        if ((mask & 255) == 0 && expired && expired()) return;
        float* row = pat.value.data() + mask * S;
        for (std::size_t i = 0; i < S; ++i) {
            if (mask >> pat.groupOf[i] & 1) continue;  // never needed: i's group is done
            // In double, then rounded down: a float sum could round up.
            double best = kInf;
            const float* from = between.data() + i * S;
            for (std::size_t j = 0; j < S; ++j) {
                const std::size_t g = static_cast<std::size_t>(pat.groupOf[j]);
                if (!(mask >> g & 1)) continue;
                best = std::min(best, static_cast<double>(from[j]) +
                                          static_cast<double>(pat.value[(mask & ~(std::size_t{1} << g)) * S + j]));
            }
            row[i] = down(best);
        }
    }
    if (patterns_.size() < tasks_.size()) patterns_.resize(tasks_.size());
    patterns_[static_cast<std::size_t>(t)] = std::move(pat);
}

std::uint32_t LowerBound::patternMask(int t, const ResidualModel::Necessary& n) const {
    if (static_cast<std::size_t>(t) >= patterns_.size()) return 0;
    const Pattern& pat = patterns_[static_cast<std::size_t>(t)];
    if (pat.groups == 0) return 0;
    // A group is still to visit when a clause of the residual lies in it.
    std::uint32_t mask = 0;
    for (std::size_t c = 0; c + 1 < n.start.size(); ++c) {
        int group = -1;
        for (std::uint32_t x = n.start[c]; x < n.start[c + 1]; ++x) {
            const auto it = std::lower_bound(pat.bySite.begin(), pat.bySite.end(), std::pair<int, int>{n.sites[x], -1});
            const int g = it != pat.bySite.end() && it->first == n.sites[x]
                              ? pat.groupOf[static_cast<std::size_t>(it->second)]
                              : -1;
            if (g < 0 || (group >= 0 && g != group)) {
                group = -2;
                break;
            }
            group = g;
        }
        if (group >= 0) mask |= std::uint32_t{1} << group;
    }
    return mask;
}

double LowerBound::patternValue(int t, std::uint32_t mask, int last) const {
    const Pattern& pat = patterns_[static_cast<std::size_t>(t)];
    const std::size_t S = pat.sites.size();
    double best = kInf;
    for (std::size_t j = 0; j < S; ++j) {
        const auto g = static_cast<std::uint32_t>(pat.groupOf[j]);
        if (!(mask >> g & 1)) continue;
        best = std::min(
            best, d(last, pat.sites[j]) + static_cast<double>(pat.value[(mask & ~(std::uint32_t{1} << g)) * S + j]));
    }
    return best;
}

double LowerBound::exitCost(int task, int site) {
    // The bound at the next task's first residual, with the robot at `site`.
    const int next = model_->completedAfter(task);
    if (next >= model_->numTasks()) return 0.0;
    if (exit_.size() < tasks_.size()) exit_.resize(tasks_.size());
    std::vector<double>& e = exit_[static_cast<std::size_t>(task)];
    if (e.empty()) e.assign(static_cast<std::size_t>(costs_->numSites()), -1.0);
    double& v = e[static_cast<std::size_t>(site)];
    if (v < 0.0) {
        const std::uint32_t first = model_->initialOf(next);
        v = first == ResidualModel::kDead ? kInf : first == ResidualModel::kGoal ? 0.0 : (*this)(first, site);
    }
    return v;
}

bool LowerBound::solveTask(int t, const std::function<bool()>& expired, std::uint64_t& budget) {
    if (model_->residualBound(t) > static_cast<double>(kTaskResiduals)) return false;
    const std::uint32_t init = model_->initialOf(t);
    if (init == ResidualModel::kDead || init == ResidualModel::kGoal) return false;
    // The task's residuals (breadth first) and their steps.
    std::vector<std::uint32_t> nodes{init};
    std::vector<std::uint32_t> local;  // by residual id: index in nodes + 1 (0: not this task's yet)
    std::vector<std::uint32_t> start{0};
    std::vector<ResidualModel::Step> steps;
    auto indexOf = [&](std::uint32_t r) -> std::uint32_t& {
        if (local.size() <= r) local.resize(std::max<std::size_t>(r + 1, local.size() * 2), 0);
        return local[r];
    };
    indexOf(init) = 1;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        if ((i & 1023) == 1023 && expired && expired()) return false;
        const auto [b, e] = model_->steps(nodes[i]);
        for (const ResidualModel::Step* s = b; s != e; ++s) steps.push_back(*s);
        start.push_back(static_cast<std::uint32_t>(steps.size()));
        for (std::size_t j = start[i]; j < steps.size(); ++j) {
            const std::uint32_t target = steps[j].target;
            if (target >= ResidualModel::kGoal || model_->task(target) != t) continue;
            std::uint32_t& slot = indexOf(target);
            if (slot == 0) {
                nodes.push_back(target);
                slot = static_cast<std::uint32_t>(nodes.size());
            }
        }
        if (nodes.size() > kTaskResiduals || steps.size() > budget) return false;
    }
    // Successors before predecessors (depth first, post-order); a cycle
    // (never expected: a step only ever sees one more atom) gives up.
    std::vector<std::uint32_t> post;
    std::vector<std::uint8_t> colour(nodes.size(), 0);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> stack{{0, start[0]}};
    colour[0] = 1;
    while (!stack.empty()) {
        auto& [v, j] = stack.back();
        if (j == start[v + 1]) {
            colour[v] = 2;
            post.push_back(v);
            stack.pop_back();
            continue;
        }
        const std::uint32_t target = steps[j++].target;
        if (target >= ResidualModel::kGoal || model_->task(target) != t) continue;
        const std::uint32_t u = local[target] - 1;
        if (colour[u] == 1) return false;
        if (colour[u] == 0) {
            colour[u] = 1;
            stack.push_back({u, start[u]});
        }
    }
    // cost[j]: the least cost to go after step j's visit (within the task
    // over d, then the bound after its completion).
    std::vector<double> cost(steps.size(), kInf);
    std::uint64_t work = 0;
    for (std::uint32_t v : post) {
        for (std::uint32_t j = start[v]; j < start[v + 1]; ++j) {
            const std::uint32_t target = steps[j].target;
            const int q = steps[j].site;
            if (target == ResidualModel::kDead || target == ResidualModel::kDeadNext) continue;
            if (target == ResidualModel::kGoal) {
                cost[j] = 0.0;
            } else if (model_->task(target) != t) {
                cost[j] = exitCost(t, q);
            } else {
                const std::uint32_t u = local[target] - 1;
                double best = kInf;
                for (std::uint32_t i = start[u]; i < start[u + 1]; ++i)
                    best = std::min(best, d(q, steps[i].site) + cost[i]);
                cost[j] = best;
                work += start[u + 1] - start[u];
            }
        }
        if (work > budget || ((v & 1023) == 1023 && expired && expired())) return false;
    }
    budget -= std::min(budget, work + steps.size());
    // Kept: per residual, its steps with a finite cost to go.
    if (exact_.size() < model_->size()) exact_.resize(model_->size(), {0, 0});
    for (std::size_t v = 0; v < nodes.size(); ++v) {
        const auto b = static_cast<std::uint32_t>(exactSite_.size());
        for (std::uint32_t j = start[v]; j < start[v + 1]; ++j)
            if (cost[j] < kInf) {
                exactSite_.push_back(steps[j].site);
                exactCost_.push_back(cost[j]);
            }
        exact_[nodes[v]] = {b + 1, static_cast<std::uint32_t>(exactSite_.size()) + 1};
    }
    return true;
}

void LowerBound::keepDisjoint(std::uint32_t begin, std::uint32_t end) {
    keep_.resize(clause_.size() - 1, 0);
    const auto n = static_cast<std::size_t>(costs_->numSites());
    if (used_.size() < n) used_.assign(n, 0);
    ++round_;
    if (round_ == 0) {
        std::fill(used_.begin(), used_.end(), 0);
        round_ = 1;
    }
    for (std::uint32_t c = begin; c < end;) {
        std::uint32_t g = c;
        while (g < end && group_[g] == group_[c]) ++g;
        bool free = true;
        for (std::uint32_t x = clause_[c]; x < clause_[c + 1]; ++x)
            free &= used_[static_cast<std::size_t>(sites_[x])] != round_;
        for (std::uint32_t y = c; y < g; ++y) keep_[y] = free;
        if (free)
            for (std::uint32_t x = clause_[c]; x < clause_[c + 1]; ++x)
                used_[static_cast<std::size_t>(sites_[x])] = round_;
        c = g;
    }
}

void LowerBound::neighbours(std::uint32_t begin, std::uint32_t end) {
    const std::uint32_t base = clause_[begin];
    const std::size_t n = clause_[end] - base;
    m1_.assign(n, kInf);
    m2_.assign(n, kInf);
    std::vector<double>& own = between_;  // scratch: w to the other sites of q's own clause, sorted
    for (std::uint32_t ci = begin; ci < end; ++ci) {
        if (!keep_[ci]) continue;
        for (std::uint32_t x = clause_[ci]; x < clause_[ci + 1]; ++x) {
            const int q = sites_[x];
            double a = kInf, b = kInf;
            auto offer = [&](double v) {
                if (v < a) {
                    b = a;
                    a = v;
                } else if (v < b) {
                    b = v;
                }
            };
            // The other copies of q's clause are hit at distinct other sites:
            // the r-th of them at least the r-th least w.
            own.clear();
            std::size_t copies = 0;
            for (std::uint32_t cj = begin; cj < end; ++cj) {
                if (cj == ci || !keep_[cj]) continue;
                if (group_[cj] == group_[ci]) {
                    ++copies;
                    continue;
                }
                double best = kInf;
                for (std::uint32_t y = clause_[cj]; y < clause_[cj + 1]; ++y) best = std::min(best, w(q, sites_[y]));
                offer(best);
            }
            if (copies > 0) {
                for (std::uint32_t y = clause_[ci]; y < clause_[ci + 1]; ++y)
                    if (sites_[y] != q) own.push_back(w(q, sites_[y]));
                std::sort(own.begin(), own.end());
                for (std::size_t r = 0; r < std::min<std::size_t>(copies, 2); ++r)
                    offer(r < own.size() ? own[r] : kInf);
            }
            m1_[x - base] = a;
            m2_[x - base] = b;
        }
    }
    work_ += n * n;
}

double LowerBound::nearest(int q, const std::vector<int>& to) const {
    double best = kInf;
    for (int s : to) best = std::min(best, w(q, s));
    return best;
}

double LowerBound::degreeOf(std::uint32_t begin, std::uint32_t end, const std::vector<int>& pred) {
    neighbours(begin, end);
    const std::uint32_t base = clause_[begin];
    // Per kept clause, twice its hit's share (see pathLegs): `both` legs to
    // other hits of the task (a clause's copies are hit at distinct sites:
    // the r-th copy gets the r-th least over the sites), `first` the leg in
    // from a predecessor twice and one to a hit, `final` one leg in only.
    std::vector<double> both, first, final, members;
    double single = kInf;
    for (std::uint32_t c = begin; c < end; ++c) {
        if (!keep_[c]) continue;
        double in = kInf, out = kInf;
        const bool firstCopy = c == begin || group_[c - 1] != group_[c];
        if (firstCopy) members.clear();
        for (std::uint32_t x = clause_[c]; x < clause_[c + 1]; ++x) {
            const double m1 = m1_[x - base], m2 = m2_[x - base];
            const double p = nearest(sites_[x], pred);
            if (firstCopy) members.push_back(m1 + m2);
            in = std::min(in, 2.0 * p + m1);
            out = std::min(out, m1);
            single = std::min(single, 2.0 * p);
        }
        if (firstCopy) std::sort(members.begin(), members.end());
        const std::size_t r = c - group_[c];
        both.push_back(r < members.size() ? members[r] : kInf);
        first.push_back(in);
        final.push_back(out);
        work_ += (clause_[c + 1] - clause_[c]) * pred.size();
    }
    const double v = pathLegs(both, first, final, single);
    return v == kInf ? 0.0 : 0.5 * v;
}

double LowerBound::pathLegs(const std::vector<double>& both, const std::vector<double>& first,
                            const std::vector<double>& final, double single) {
    const std::size_t m = both.size();
    if (m == 0) return 0.0;
    if (m == 1) return single;
    if (m == 2) return std::min(first[0] + final[1], first[1] + final[0]);
    // Sum of `both`, less the best savings of a first clause and a distinct
    // last one (the two best of each).
    double sum = 0.0;
    std::size_t a1 = m, a2 = m, b1 = m, b2 = m;
    auto saveA = [&](std::size_t i) { return both[i] - first[i]; };
    auto saveB = [&](std::size_t i) { return both[i] - final[i]; };
    for (std::size_t i = 0; i < m; ++i) {
        sum += both[i];
        if (a1 == m || saveA(i) > saveA(a1)) {
            a2 = a1;
            a1 = i;
        } else if (a2 == m || saveA(i) > saveA(a2)) {
            a2 = i;
        }
        if (b1 == m || saveB(i) > saveB(b1)) {
            b2 = b1;
            b1 = i;
        } else if (b2 == m || saveB(i) > saveB(b2)) {
            b2 = i;
        }
    }
    if (sum == kInf) return kInf;
    if (a1 != b1) return sum - saveA(a1) - saveB(b1);
    return sum - std::max(saveA(a1) + saveB(b2), saveA(a2) + saveB(b1));
}

void LowerBound::countGates(const Mission& mission) {
    counts_.assign(static_cast<std::size_t>(mission.numTasks()), {});
    for (int t = 0; t < mission.numTasks(); ++t) {
        const Task& task = mission.task(t);
        const std::vector<Gate>& gates = task.gates();
        if (gates.empty()) continue;
        // Per gate: its inputs (atoms with multiplicity, and gates), and the
        // atoms feeding it.
        std::vector<int> inputs(gates.size(), 0), gateInputs(gates.size(), 0);
        std::vector<std::vector<int>> atoms(gates.size());
        for (std::size_t g = 0; g < gates.size(); ++g)
            if (gates[g].parent >= 0) {
                ++inputs[static_cast<std::size_t>(gates[g].parent)];
                ++gateInputs[static_cast<std::size_t>(gates[g].parent)];
            }
        for (int a = 0; a < task.numAtoms(); ++a)
            for (const int* g = task.atomGatesBegin(a); g != task.atomGatesEnd(a); ++g) {
                ++inputs[static_cast<std::size_t>(*g)];
                atoms[static_cast<std::size_t>(*g)].push_back(a);
            }
        TaskCounts& tc = counts_[static_cast<std::size_t>(t)];
        for (std::size_t g = 0; g < gates.size(); ++g) {
            const Gate& gate = gates[g];
            if (gate.negate || gate.threshold < 2 || gateInputs[g] != 0) continue;
            std::vector<int> a = atoms[g];
            std::sort(a.begin(), a.end());
            if (std::adjacent_find(a.begin(), a.end()) != a.end()) continue;  // an atom counted twice
            // Needed: every gate above is an AND (needs all its inputs) and not negated.
            bool needed = true;
            for (int p = gate.parent; p >= 0 && needed; p = gates[static_cast<std::size_t>(p)].parent) {
                const Gate& up = gates[static_cast<std::size_t>(p)];
                needed = !up.negate && up.threshold >= inputs[static_cast<std::size_t>(p)];
            }
            if (!needed) continue;
            CountGate cg;
            cg.threshold = gate.threshold;
            for (int x : a) {
                const int site = task.atoms()[static_cast<std::size_t>(x)];
                if (!mission.isAvoided(site)) cg.sites.push_back(site);
            }
            std::sort(cg.sites.begin(), cg.sites.end());
            for (int site : cg.sites) tc.bySite.push_back({site, static_cast<int>(tc.gates.size())});
            tc.gates.push_back(std::move(cg));
        }
        std::sort(tc.bySite.begin(), tc.bySite.end());
    }
}

int LowerBound::visitsNeeded(int task, const int* first, const int* last) const {
    const TaskCounts& tc = counts_[static_cast<std::size_t>(task)];
    const auto size = static_cast<int>(last - first);
    if (size < 2 || tc.gates.empty()) return 1;
    int need = 1;
    auto it = std::lower_bound(tc.bySite.begin(), tc.bySite.end(), std::pair<int, int>{*first, -1});
    for (; it != tc.bySite.end() && it->first == *first; ++it) {
        const CountGate& cg = tc.gates[static_cast<std::size_t>(it->second)];
        if (!std::includes(cg.sites.begin(), cg.sites.end(), first, last)) continue;
        // The clause's sites are unseen; at most the gate's other sites were seen.
        need = std::max(need, cg.threshold - (static_cast<int>(cg.sites.size()) - size));
    }
    return std::min(need, size);
}

std::pair<std::uint32_t, std::uint32_t> LowerBound::store(const ResidualModel::Necessary& n, int task) {
    if (clause_.empty()) clause_.push_back(0);
    const auto begin = static_cast<std::uint32_t>(clause_.size() - 1);
    for (std::size_t i = 0; i + 1 < n.start.size(); ++i) {
        const int* first = n.sites.data() + n.start[i];
        const int* last = n.sites.data() + n.start[i + 1];
        const int copies = visitsNeeded(task, first, last);
        const auto group = static_cast<std::uint32_t>(clause_.size() - 1);
        for (int c = 0; c < copies; ++c) {
            sites_.insert(sites_.end(), first, last);
            clause_.push_back(static_cast<std::uint32_t>(sites_.size()));
            group_.push_back(group);
        }
    }
    return {begin, static_cast<std::uint32_t>(clause_.size() - 1)};
}

LowerBound::Trees LowerBound::trees(std::uint32_t begin, std::uint32_t end, int task, bool first) {
    const std::size_t m = end - begin;
    pi_.resize(clause_.size() - 1, 0.0);
    Trees out;
    if (m < 2 || m > (first ? kTaskTreeClauses : kResidualTreeClauses)) return out;
    // The distances between clauses: the least w between their sites.
    between_.assign(m * m, 0.0);
    for (std::size_t i = 0; i < m; ++i)
        for (std::size_t j = i + 1; j < m; ++j) {
            double best = kInf;
            const std::uint32_t ci = begin + static_cast<std::uint32_t>(i), cj = begin + static_cast<std::uint32_t>(j);
            const bool copies = group_[ci] == group_[cj];  // distinct sites of one clause
            for (std::uint32_t x = clause_[ci]; x < clause_[ci + 1]; ++x)
                for (std::uint32_t y = clause_[cj]; y < clause_[cj + 1]; ++y)
                    if (!copies || sites_[x] != sites_[y]) best = std::min(best, w(sites_[x], sites_[y]));
            between_[i * m + j] = between_[j * m + i] = best;
        }
    // Prim under the weights D + pi_i + pi_j; fills degree_ (tree edges).
    penalty_.assign(m, 0.0);
    auto prim = [&] {
        key_.assign(m, kInf);
        parent_.assign(m, -1);
        degree_.assign(m, 0);
        in_.assign(m, 0);
        std::size_t cur = 0;
        in_[0] = 1;
        double total = 0.0;
        for (std::size_t added = 1; added < m; ++added) {
            std::size_t best = m;
            for (std::size_t j = 0; j < m; ++j) {
                if (in_[j]) continue;
                const double v = between_[cur * m + j] + penalty_[cur] + penalty_[j];
                if (v < key_[j]) {
                    key_[j] = v;
                    parent_[j] = static_cast<int>(cur);
                }
                if (best == m || key_[j] < key_[best]) best = j;
            }
            in_[best] = 1;
            total += key_[best];
            ++degree_[best];
            ++degree_[static_cast<std::size_t>(parent_[best])];
            cur = best;
        }
        return total;
    };
    out.tree = prim();
    out.base = out.free = out.tree;
    bestPi_.assign(m, 0.0);
    // Subgradient ascent on the free-ends path bound; deterministic (fixed
    // steps), and any penalties give a valid bound, so a short one will do.
    // A task's first residual gets a long one; a later residual starts from
    // the penalties its clauses got there (most of its clauses are among
    // them) and takes a few short steps.
    std::map<std::vector<int>, double>& learned = learned_[static_cast<std::size_t>(task)];
    if (!first)
        for (std::size_t i = 0; i < m; ++i) {
            const std::uint32_t c = begin + static_cast<std::uint32_t>(i);
            const auto found =
                learned.find(std::vector<int>(sites_.begin() + clause_[c], sites_.begin() + clause_[c + 1]));
            if (found != learned.end()) penalty_[i] = found->second;
        }
    const int iterations = first ? 40 : 8;
    const double decay = first ? 0.9 : 0.7;
    double step = (first ? 0.1 : 0.02) * out.tree / static_cast<double>(m - 1);
    for (int it = 0; it < iterations && step > 0.0; ++it, step *= decay) {
        double sum = 0.0, low = kInf, low2 = kInf;
        for (double v : penalty_) {
            sum += v;
            if (v < low) {
                low2 = low;
                low = v;
            } else if (v < low2) {
                low2 = v;
            }
        }
        const double mst = it == 0 && first ? out.tree : prim();
        const double free = mst - 2.0 * sum + low + low2;
        if (free > out.free) {
            out.free = free;
            out.base = mst - 2.0 * sum + low;
            bestPi_ = penalty_;
        }
        // The path's ends attach where the penalties are least (the two
        // cheapest edges of the free ends' node): they count as one more edge.
        std::size_t a = 0;
        for (std::size_t i = 1; i < m; ++i)
            if (penalty_[i] < penalty_[a]) a = i;
        std::size_t b = a == 0 ? 1 : 0;
        for (std::size_t i = 0; i < m; ++i)
            if (i != a && penalty_[i] < penalty_[b]) b = i;
        ++degree_[a];
        ++degree_[b];
        bool tour = true;
        for (std::size_t i = 0; i < m; ++i) {
            penalty_[i] += step * (degree_[i] - 2);
            tour &= degree_[i] == 2;
        }
        if (tour) break;  // the tree is a path: the bound is tight
    }
    std::copy(bestPi_.begin(), bestPi_.end(), pi_.begin() + begin);
    if (first)
        for (std::size_t i = 0; i < m; ++i) {
            const std::uint32_t c = begin + static_cast<std::uint32_t>(i);
            learned[std::vector<int>(sites_.begin() + clause_[c], sites_.begin() + clause_[c + 1])] = bestPi_[i];
        }
    return out;
}

double LowerBound::link(const std::vector<int>& from, std::uint32_t begin, std::uint32_t end) const {
    if (begin == end || from.empty()) return 0.0;
    if (from.size() * (clause_[end] - clause_[begin]) > kLinkPairs) return 0.0;
    double best = kInf;
    for (int e : from)
        for (std::uint32_t x = clause_[begin]; x < clause_[end]; ++x) best = std::min(best, d(e, sites_[x]));
    return best;
}

double LowerBound::operator()(std::uint32_t r, int last) {
    if (r == ResidualModel::kGoal) return 0.0;
    if (r < exact_.size() && exact_[r].first != 0) {
        // A task solved exactly: the least over the visits that change r.
        double best = kInf;
        for (std::uint32_t j = exact_[r].first - 1; j < exact_[r].second - 1; ++j)
            best = std::min(best, d(last, exactSite_[j]) + exactCost_[j]);
        work_ += exact_[r].second - exact_[r].first;
        if (best < kInf) return best * kSafety;
    }
    if (cache_.size() <= r) cache_.resize(std::max<std::size_t>(r + 1, cache_.size() * 3 / 2));
    if (!cache_[r].ready) {
        ResidualModel::Necessary nec = model_->necessary(r);
        const int t = model_->task(r);
        const auto [begin, end] = store(nec, t);
        const int next = model_->completedAfter(t);
        double tail = 0.0;
        if (next < model_->numTasks()) {
            const TaskPart& n = tasks_[static_cast<std::size_t>(next)];
            tail = std::max(link(nec.changing, n.begin, n.end) + n.tree, n.degree) +
                   tasks_[static_cast<std::size_t>(t)].later;
            // The task is completed by a visit that changes r; after it, the
            // next task's bound from there.
            double least = kInf;
            for (int e : nec.changing) least = std::min(least, exitCost(t, e));
            if (least < kInf) tail = std::max(tail, least);
        }
        Cached& slot = cache_[r];
        slot.begin = begin;
        slot.end = end;
        const Trees tr = trees(begin, end, t, false);
        const std::uint64_t m = end - begin;
        work_ += 16 + nec.sites.size() + nec.changing.size() + (m <= kResidualTreeClauses ? 9 * m * m : 0);
        slot.tree = tr.tree;
        slot.base = tr.base;
        slot.tail = tail;
        slot.ready = true;
        if (useDegree_ && m <= kResidualTreeClauses) degreeSites(slot);
        slot.pattern = patternMask(t, nec);
        slot.task = t;
    }
    const Cached& s = cache_[r];
    if (s.begin == s.end) return s.tail * kSafety;
    if (s.pattern != 0) work_ += patterns_[static_cast<std::size_t>(s.task)].sites.size();
    work_ += clause_[s.end] - clause_[s.begin];
    double entry = kInf, entryPi = kInf, reach = 0.0, single = kInf;
    first_.clear();
    for (std::uint32_t i = s.begin; i < s.end; ++i) {
        double m = kInf, in = kInf;
        const bool kept = s.degree && keep_[i];
        for (std::uint32_t x = clause_[i]; x < clause_[i + 1]; ++x) {
            const double dl = d(last, sites_[x]);
            m = std::min(m, dl);
            if (kept) in = std::min(in, 2.0 * dl + m1Site_[x]);
        }
        entry = std::min(entry, m);
        entryPi = std::min(entryPi, m + pi_[i]);
        reach = std::max(reach, m);
        if (kept) {
            first_.push_back(in);
            single = std::min(single, 2.0 * m);
        }
    }
    double part = std::max({entry + s.tree, entryPi + s.base, reach});
    if (s.degree) {
        // The degree bound's part of this task (see degreeOf), from `last`.
        const auto b = bothOf_.begin() + s.kept;
        const auto f = finalOf_.begin() + s.kept;
        both_.assign(b, b + static_cast<std::ptrdiff_t>(first_.size()));
        final_.assign(f, f + static_cast<std::ptrdiff_t>(first_.size()));
        const double v = pathLegs(both_, first_, final_, single);
        if (v < kInf) part = std::max(part, 0.5 * v);
    }
    double total = part + s.tail;
    if (s.pattern != 0) {
        // Infinite when no completion is left: the search then gets the
        // finite parts (any value is a lower bound there, and the search
        // still expands such states, as it must to say how far plans get).
        const double pattern = patternValue(s.task, s.pattern, last);
        if (pattern < kInf) total = std::max(total, pattern);
    }
    return total * kSafety;
}

void LowerBound::degreeSites(Cached& slot) {
    keepDisjoint(slot.begin, slot.end);
    bool any = false;
    for (std::uint32_t c = slot.begin; c < slot.end; ++c) any |= keep_[c] != 0;
    if (!any) return;
    neighbours(slot.begin, slot.end);
    const std::uint32_t base = clause_[slot.begin];
    m1Site_.resize(sites_.size(), 0.0f);
    slot.kept = static_cast<std::ptrdiff_t>(bothOf_.size());
    for (std::uint32_t c = slot.begin; c < slot.end; ++c) {
        if (!keep_[c]) continue;
        double out = kInf;
        const bool firstCopy = c == slot.begin || group_[c - 1] != group_[c];
        if (firstCopy) members_.clear();
        for (std::uint32_t x = clause_[c]; x < clause_[c + 1]; ++x) {
            const double m1 = m1_[x - base], m2 = m2_[x - base];
            m1Site_[x] = down(m1);
            if (firstCopy) members_.push_back(m1 + m2);
            out = std::min(out, m1);
        }
        if (firstCopy) std::sort(members_.begin(), members_.end());
        const std::size_t r = c - group_[c];
        bothOf_.push_back(r < members_.size() ? members_[r] : kInf);
        finalOf_.push_back(out);
    }
    slot.degree = true;
}

std::size_t LowerBound::patternBytes() const noexcept {
    std::size_t b = 0;
    for (const Pattern& p : patterns_)
        b += p.value.capacity() * sizeof(float) + (p.sites.capacity() + p.groupOf.capacity()) * sizeof(int) +
             p.bySite.capacity() * sizeof(std::pair<int, int>);
    for (const std::vector<double>& e : exit_) b += e.capacity() * sizeof(double);
    return b;
}

std::size_t LowerBound::bytes() const noexcept {
    return dist_.capacity() * sizeof(double) + tasks_.capacity() * sizeof(TaskPart) + pi_.capacity() * sizeof(double) +
           sites_.capacity() * sizeof(int) + clause_.capacity() * sizeof(std::uint32_t) +
           cache_.capacity() * sizeof(Cached) + exact_.capacity() * sizeof(std::pair<std::uint32_t, std::uint32_t>) +
           exactSite_.capacity() * sizeof(int) + exactCost_.capacity() * sizeof(double) +
           group_.capacity() * sizeof(std::uint32_t) + keep_.capacity() + m1Site_.capacity() * sizeof(float) +
           (bothOf_.capacity() + finalOf_.capacity()) * sizeof(double) + patternBytes();
}

}  // namespace missionplan::detail
