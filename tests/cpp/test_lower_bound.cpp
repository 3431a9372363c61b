// The exact solver's lower bound (cpp/solve/LowerBound.h) on its own: never
// above the cost still to pay, checked at every state of every valid plan of
// random tiny problems (a brute force over all plans), for each combination
// of its parts; exact where it solves a later task exactly; and the same
// optimum with and without it on staged missions of 10-20 sites.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "common/Error.h"
#include "mission/Verifier.h"
#include "problem/Problem.h"
#include "solve/DetourTable.h"
#include "solve/ExactSolver.h"
#include "solve/LowerBound.h"
#include "solve/ResidualModel.h"

using namespace missionplan;
using detail::BoundParts;
using detail::DetourTable;
using detail::LowerBound;
using detail::ResidualModel;

namespace {

std::string randomFormula(std::mt19937& rng, const std::vector<std::string>& atoms, int depth) {
    auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
    if (depth == 0 || pick(10) < 3) return atoms[static_cast<std::size_t>(pick(static_cast<int>(atoms.size())))];
    switch (pick(5)) {
        case 0:
            return "!" + randomFormula(rng, atoms, depth - 1);
        case 1:
        case 2:
            return "(" + randomFormula(rng, atoms, depth - 1) + " & " + randomFormula(rng, atoms, depth - 1) + ")";
        case 3:
            return "(" + randomFormula(rng, atoms, depth - 1) + " | " + randomFormula(rng, atoms, depth - 1) + ")";
        default: {
            const int m = 2 + pick(3);
            const int k = 1 + pick(m);
            std::string s = "atleast(" + std::to_string(k);
            // Over distinct atoms most of the time (the shape the bound counts).
            for (int i = 0; i < m; ++i)
                s += ", " + (pick(3) ? atoms[static_cast<std::size_t>((i + pick(2)) % static_cast<int>(atoms.size()))]
                                     : randomFormula(rng, atoms, depth - 1));
            return s + ")";
        }
    }
}

// Euclidean, random non-metric, or non-metric with a cheap unnamed hub.
std::optional<Problem> randomProblem(std::mt19937& rng, int n) {
    std::vector<std::string> sites;
    for (int i = 0; i < n; ++i) sites.push_back("s" + std::to_string(i));
    std::vector<std::string> atoms(sites.begin(), sites.end() - (rng() % 3 == 0 ? 0 : 1));
    std::string mission;
    const int tasks = 1 + static_cast<int>(rng() % 3);
    for (int t = 0; t < tasks; ++t) mission += (t ? " ; " : "") + randomFormula(rng, atoms, 3);
    std::vector<std::string> avoid;
    if (rng() % 6 == 0) avoid.push_back(sites[rng() % static_cast<unsigned>(n)]);
    try {
        const int kind = static_cast<int>(rng() % 3);
        if (kind == 0) {
            std::vector<std::array<double, 2>> xy;
            for (int i = 0; i < n; ++i)
                xy.push_back({static_cast<double>(rng() % 50) / 2.0, static_cast<double>(rng() % 50) / 2.0});
            return Problem::fromCoordinates(sites, {10.0, 10.0}, xy, mission, avoid);
        }
        std::vector<double> start(static_cast<std::size_t>(n));
        std::vector<std::vector<double>> c(static_cast<std::size_t>(n),
                                           std::vector<double>(static_cast<std::size_t>(n)));
        const int hub = kind == 2 ? n - 1 : -1;
        for (int a = 0; a < n; ++a) {
            start[static_cast<std::size_t>(a)] = static_cast<double>(rng() % 20);
            for (int b = 0; b < n; ++b)
                c[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] = a == b ? 0.0
                                                                              : (a == hub || b == hub)
                                                                                  ? static_cast<double>(rng() % 3)
                                                                                  : static_cast<double>(rng() % 20);
        }
        return Problem(sites, start, c, mission, avoid);
    } catch (const InputError&) {
        return std::nullopt;
    }
}

// The bound as the exact solver builds it, with the given parts.
struct Bound {
    Bound(const Problem& p, BoundParts parts) : model(p.mission()) {
        for (int s = 0; s < p.numSites(); ++s)
            if (!p.mission().isAvoided(s)) moves.push_back(s);
        const DetourTable detours(p.costs(), moves);
        bound = std::make_unique<LowerBound>(p.costs(), moves, detours.size() == 0, model, nullptr, parts);
    }
    std::vector<int> moves;
    ResidualModel model;
    std::unique_ptr<LowerBound> bound;
};

const BoundParts kAllParts[] = {{true, true, true},   {false, true, true},  {true, false, true},
                                {true, true, false},  {false, false, true}, {false, true, false},
                                {true, false, false}, {false, false, false}};

// Calls check(residual, last, cost still to pay) at every state of `plan`
// (a valid plan, trimmed), from the start to the last visit.
template <class Check>
void statesOf(const Problem& p, ResidualModel& model, const std::vector<int>& plan, const Check& check) {
    std::uint32_t r = model.initial();
    int last = -1;
    for (std::size_t i = 0; i <= plan.size() && r != ResidualModel::kGoal; ++i) {
        double rest = 0.0;
        for (std::size_t j = i; j < plan.size(); ++j) rest += p.costs().leg(j == i ? last : plan[j - 1], plan[j]);
        check(r, last, rest);
        if (i == plan.size()) break;
        const int site = plan[i];
        auto [b, e] = model.steps(r);
        for (const auto* s = b; s != e; ++s)
            if (s->site == site) {
                r = s->target;
                break;
            }
        last = site;
    }
}

}  // namespace

TEST(LowerBound, NeverAboveTheCostToGoOnAnyPlan) {
    // Every valid plan of length <= L over n sites: at each of its states the
    // bound is at most what the plan still pays (so at most the optimum from
    // there), for every combination of the bound's parts.
    std::mt19937 rng(20261224);
    int problems = 0, states = 0, tight = 0;
    for (int round = 0; round < 320; ++round) {
        const int n = 3 + static_cast<int>(rng() % 3);
        const int L = n <= 4 ? 6 : 5;
        std::optional<Problem> p = randomProblem(rng, n);
        if (!p) continue;
        SCOPED_TRACE("mission: " + p->missionText());
        std::vector<std::vector<int>> valid;
        double optimum = std::numeric_limits<double>::infinity();
        std::vector<int> plan;
        for (int len = 0; len <= L; ++len) {
            plan.assign(static_cast<std::size_t>(len), 0);
            while (true) {
                const Verification v = verifyReference(p->mission(), p->costs(), plan);
                if (v.valid && v.length == plan.size()) {
                    valid.push_back(plan);
                    optimum = std::min(optimum, v.cost);
                }
                int i = len - 1;
                while (i >= 0 && plan[static_cast<std::size_t>(i)] == n - 1) plan[static_cast<std::size_t>(i--)] = 0;
                if (i < 0) break;
                ++plan[static_cast<std::size_t>(i)];
            }
        }
        if (valid.empty()) continue;
        ++problems;
        for (const BoundParts& parts : kAllParts) {
            Bound b(*p, parts);
            const std::uint32_t first = b.model.initial();
            if (first != ResidualModel::kGoal && first != ResidualModel::kDead) {
                const double h0 = (*b.bound)(first, -1);
                EXPECT_LE(h0, optimum + 1e-9) << "at the start";
                tight += h0 >= optimum * (1.0 - 1e-6);
            }
            for (const std::vector<int>& v : valid)
                statesOf(*p, b.model, v, [&](std::uint32_t r, int last, double rest) {
                    ++states;
                    EXPECT_LE((*b.bound)(r, last), rest + 1e-9)
                        << "degree " << parts.degree << " exact " << parts.exactTasks << " patterns " << parts.patterns
                        << " at " << last;
                });
        }
    }
    EXPECT_GE(problems, 200);
    EXPECT_GE(states, 100000);
    EXPECT_GT(tight, 0);
}

namespace {

// A staged mission like the generator's (missionplan.bench.generator,
// shape "staged"): tasks that are conjunctions of sites, either-groups and
// atleast groups, sometimes with a negated site of another task, then the dock.
Problem stagedProblem(std::mt19937& rng, int n) {
    auto pick = [&](int k) { return static_cast<int>(rng() % static_cast<unsigned>(k)); };
    std::vector<std::string> sites;
    for (int i = 0; i < n; ++i) sites.push_back(i + 1 == n ? "dock" : "s" + std::to_string(i));
    const int stages = 2 + pick(2);
    std::vector<std::string> tasks(static_cast<std::size_t>(stages));
    std::vector<std::vector<int>> named(static_cast<std::size_t>(stages));
    int next = 0;
    for (int t = 0; t < stages; ++t) {
        const int share = t + 1 == stages ? n - 1 - next : (n - 1) / stages;
        const int end = next + share;
        std::string text;
        while (next < end) {
            const int left = end - next;
            const int kind = pick(4);
            std::string part;
            auto site = [&] {
                named[static_cast<std::size_t>(t)].push_back(next);
                return sites[static_cast<std::size_t>(next++)];
            };
            if (kind == 1 && left >= 2) {
                const int k = 2 + pick(std::min(2, left - 1));
                part = "(" + site();
                for (int i = 1; i < k; ++i) part += " | " + site();
                part += ")";
            } else if (kind == 2 && left >= 3) {
                const int m = 3 + pick(std::min(2, left - 2));
                part = "atleast(" + std::to_string(2 + pick(m - 2));
                for (int i = 0; i < m; ++i) part += ", " + site();
                part += ")";
            } else {
                part = site();
            }
            text += (text.empty() ? "" : " & ") + part;
        }
        if (pick(3) == 0 && t > 0) {
            const auto& other = named[static_cast<std::size_t>(t - 1)];
            text +=
                " & !" +
                sites[static_cast<std::size_t>(other[static_cast<std::size_t>(pick(static_cast<int>(other.size())))])];
        }
        tasks[static_cast<std::size_t>(t)] = text;
    }
    std::string mission;
    for (const std::string& t : tasks) mission += t + " ; ";
    mission += "dock";
    std::vector<std::array<double, 2>> xy;
    for (int i = 0; i < n; ++i)
        xy.push_back({static_cast<double>(pick(1000)) / 10.0, static_cast<double>(pick(1000)) / 10.0});
    xy.back() = {50.0, 50.0};
    return Problem::fromCoordinates(sites, {50.0, 50.0}, xy, mission);
}

ExactParams withoutBound() {
    ExactParams p;
    p.heuristic = false;
    return p;
}

}  // namespace

TEST(LowerBound, StagedMissionsKeepTheirOptimum) {
    // 10-20 sites: the A* with the bound and the plain Dijkstra agree, and the
    // bound at the start is at most the optimum for every combination of parts.
    std::mt19937 rng(60);
    int solved = 0, fewer = 0;
    for (int round = 0; round < 66; ++round) {
        const int n = 10 + round % 11;
        const Problem p = stagedProblem(rng, n);
        SCOPED_TRACE("mission: " + p.missionText());
        const Result plain = ExactSolver(p, withoutBound()).solve();
        const Result astar = ExactSolver(p).solve();
        ASSERT_TRUE(plain.optimal) << plain.stopReason;
        ASSERT_TRUE(astar.optimal) << astar.stopReason;
        EXPECT_NEAR(astar.cost, plain.cost, 1e-9 * plain.cost);
        const Verification v = Verifier(p.mission(), p.costs()).verify(astar.plan);
        EXPECT_TRUE(v.valid);
        EXPECT_DOUBLE_EQ(v.cost, astar.cost);
        fewer += astar.states < plain.states;
        ++solved;
        for (const BoundParts& parts : kAllParts) {
            Bound b(p, parts);
            EXPECT_LE((*b.bound)(b.model.initial(), -1), plain.cost * (1.0 + 1e-12));
            // Along the optimal plan too.
            statesOf(p, b.model, plain.plan,
                     [&](std::uint32_t r, int last, double rest) { EXPECT_LE((*b.bound)(r, last), rest + 1e-9); });
        }
    }
    EXPECT_EQ(solved, 66);
    EXPECT_GE(fewer, 60);
}

TEST(LowerBound, MixedShapesKeepTheirOptimum) {
    // Random formulas (negations, atleast, nesting, avoided sites) on 6-10
    // sites, Euclidean and non-metric: the same optimum with and without it.
    std::mt19937 rng(4711);
    int compared = 0, feasible = 0;
    for (int round = 0; round < 300; ++round) {
        std::optional<Problem> p = randomProblem(rng, 6 + round % 5);
        if (!p) continue;
        SCOPED_TRACE("mission: " + p->missionText());
        const Result plain = ExactSolver(*p, withoutBound()).solve();
        const Result astar = ExactSolver(*p).solve();
        ASSERT_TRUE(plain.optimal || plain.provedInfeasible) << plain.stopReason;
        ASSERT_EQ(astar.optimal, plain.optimal) << astar.stopReason;
        ++compared;
        if (!plain.optimal) continue;
        ++feasible;
        EXPECT_NEAR(astar.cost, plain.cost, 1e-9 * (1.0 + plain.cost));
        for (const BoundParts& parts : kAllParts) {
            Bound b(*p, parts);
            const std::uint32_t first = b.model.initial();
            if (first != ResidualModel::kGoal && first != ResidualModel::kDead) {
                EXPECT_LE((*b.bound)(first, -1), plain.cost + 1e-9);
            }
        }
    }
    EXPECT_GE(compared, 250);
    EXPECT_GE(feasible, 150);
}

TEST(LowerBound, LaterTasksSolvedExactlyGiveTheirOptimum) {
    // When the second task starts with the robot at site e, the bound is the
    // optimum of the rest of the mission from e (Euclidean costs: the tasks
    // after the first are small enough to be solved over their residuals).
    std::mt19937 rng(7);
    int checked = 0;
    for (int round = 0; round < 40; ++round) {
        const Problem p = stagedProblem(rng, 10 + round % 5);
        const Mission& mission = p.mission();
        Bound b(p, {});
        const int second = b.model.completedAfter(b.model.completedAfter(-1));
        if (second >= mission.numTasks()) continue;
        const std::uint32_t first = b.model.initialOf(second);
        if (first == ResidualModel::kGoal || first == ResidualModel::kDead) continue;
        // The rest of the mission from site e, as a problem of its own.
        std::string rest;
        const std::string text = p.missionText();
        std::size_t cut = 0;
        for (int t = 0; t < second; ++t) cut = text.find(';', cut) + 1;
        rest = text.substr(cut);
        for (int e : mission.task(0).atoms()) {
            std::vector<double> start(static_cast<std::size_t>(p.numSites()));
            std::vector<std::vector<double>> c(static_cast<std::size_t>(p.numSites()),
                                               std::vector<double>(static_cast<std::size_t>(p.numSites())));
            for (int a = 0; a < p.numSites(); ++a) {
                start[static_cast<std::size_t>(a)] = p.costs().leg(e, a);
                for (int q = 0; q < p.numSites(); ++q)
                    c[static_cast<std::size_t>(a)][static_cast<std::size_t>(q)] = p.costs().leg(a, q);
            }
            const Problem from(p.sites(), start, c, rest);
            const Result opt = ExactSolver(from, withoutBound()).solve();
            ASSERT_TRUE(opt.optimal);
            const double h = (*b.bound)(first, e);
            EXPECT_LE(h, opt.cost + 1e-9);
            EXPECT_GE(h, opt.cost * (1.0 - 1e-6)) << "from " << e << ": " << rest;
            ++checked;
        }
    }
    EXPECT_GE(checked, 100);
}
