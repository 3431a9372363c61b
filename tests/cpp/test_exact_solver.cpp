// The exact solvers (`exact`: Dijkstra over product states, `ucs`: the
// paper's uniform-cost search over partial plans): hand-checked optima, the
// spec's satisfaction rule, limits, determinism, agreement with a brute
// force over all plans on a few hundred random tiny problems, and agreement
// of the residual-keyed search with the seen-set-keyed one on larger ones.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "common/Error.h"
#include "mission/Verifier.h"
#include "problem/Problem.h"
#include "solve/ExactSolver.h"
#include "solve/Solve.h"
#include "solve/StoppingCriterion.h"

using namespace missionplan;

namespace {

// Sites on the x axis at the given positions, the start at 0 (Euclidean costs).
Problem onLine(const std::vector<std::string>& sites, const std::vector<double>& x, const std::string& mission,
               const std::vector<std::string>& avoid = {}) {
    std::vector<std::array<double, 2>> coords;
    for (double v : x) coords.push_back({v, 0.0});
    return Problem::fromCoordinates(sites, {0.0, 0.0}, coords, mission, avoid);
}

std::vector<std::string> names(const Problem& p, const std::vector<int>& plan) { return p.names(plan); }

// "A1 & A2 & ... & An" for prefix "A".
std::string allOf(const std::string& prefix, int n) {
    std::string mission;
    for (int i = 1; i <= n; ++i) mission += (i > 1 ? " & " : "") + prefix + std::to_string(i);
    return mission;
}

// Sites A1..An on a line, out of order, all to be visited: a small TSP.
Problem staggeredLine(int n) {
    std::vector<std::string> sites;
    std::vector<double> x;
    for (int i = 1; i <= n; ++i) {
        sites.push_back("A" + std::to_string(i));
        x.push_back(i * 1.5 - (i % 3));
    }
    return onLine(sites, x, allOf("A", n));
}

ExactParams withoutBound() {
    ExactParams p;
    p.heuristic = false;
    return p;
}

// The plan checks out with the verifier: valid, trimmed at v_k, at the
// reported cost.
void expectVerified(const Problem& p, const Result& r) {
    const Verification check = Verifier(p.mission(), p.costs()).verify(r.plan);
    EXPECT_TRUE(check.valid);
    EXPECT_EQ(check.length, r.plan.size()) << "the plan is trimmed at v_k";
    EXPECT_DOUBLE_EQ(check.cost, r.cost);
}

// Two searches of one problem reach the same outcome: the same optimum, or
// infeasibility proved after the same tasks.
void expectSameOutcome(const Result& a, const Result& b) {
    EXPECT_EQ(a.valid, b.valid);
    EXPECT_EQ(a.provedInfeasible, b.provedInfeasible);
    EXPECT_EQ(a.tasksCompleted, b.tasksCompleted);
    if (a.valid && b.valid) {
        EXPECT_NEAR(a.cost, b.cost, 1e-9 * (1.0 + b.cost));
    }
}

// Both solvers, checking what every result must satisfy.
Result solveWith(const std::string& solver, const Problem& p, ExactParams params = {}) {
    Result r = solver == "exact" ? ExactSolver(p, params).solve() : UniformCostSearch(p, params).solve();
    EXPECT_EQ(r.solver, solver);
    if (r.valid) {
        EXPECT_TRUE(r.optimal);
        expectVerified(p, r);
        EXPECT_EQ(r.tasksCompleted, p.mission().numTasks());
    } else {
        EXPECT_FALSE(r.optimal);
    }
    return r;
}

class BothSolvers : public ::testing::TestWithParam<std::string> {};

}  // namespace

INSTANTIATE_TEST_SUITE_P(Exact, BothSolvers, ::testing::Values("exact", "ucs"));

TEST(ExactParams, ValidateNamesTheField) {
    ExactParams p;
    EXPECT_NO_THROW(p.validate());
    p.maxStates = 0;
    try {
        p.validate();
        FAIL() << "max_states = 0 accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "max_states");
    }
    p = {};
    p.memoryLimitMb = -1;
    EXPECT_THROW(p.validate(), InputError);
    p.memoryLimitMb = std::nan("");
    EXPECT_THROW(p.validate(), InputError);
    p = {};
    p.timeLimit = 0;
    EXPECT_THROW(p.validate(), InputError);
    p.timeLimit = -3;
    EXPECT_THROW(p.validate(), InputError);
    Problem prob = onLine({"A"}, {1}, "A");
    ExactParams bad;
    bad.maxStates = 0;
    EXPECT_THROW(ExactSolver(prob, bad), InputError);
    EXPECT_THROW(UniformCostSearch(prob, bad), InputError);
}

TEST_P(BothSolvers, TspOnALine) {
    // Start at 0; the only optimum visits the sites left to right.
    Problem p = onLine({"A3", "A1", "A4", "A2"}, {3, 1, 4, 2}, "A1 & A2 & A3 & A4");
    Result r = solveWith(GetParam(), p);
    ASSERT_TRUE(r.valid);
    EXPECT_DOUBLE_EQ(r.cost, 4.0);
    EXPECT_EQ(names(p, r.plan), (std::vector<std::string>{"A1", "A2", "A3", "A4"}));
    EXPECT_GT(r.states, 0u);
    EXPECT_GT(r.evaluations, 0u);
    EXPECT_EQ(r.stopReason, "optimal plan found");
}

TEST_P(BothSolvers, DisjunctionTakesTheCheaperSite) {
    Problem p = onLine({"A", "B", "C"}, {5, 1, -2}, "A | C ; B");
    Result r = solveWith(GetParam(), p);
    ASSERT_TRUE(r.valid);
    // C then B: 2 + 3 = 5; A then B: 5 + 4 = 9.
    EXPECT_EQ(names(p, r.plan), (std::vector<std::string>{"C", "B"}));
    EXPECT_DOUBLE_EQ(r.cost, 5.0);
}

TEST_P(BothSolvers, NegationForbidsTheShortcut) {
    // c(S,A)=1, c(S,B)=5, c(A,B)=1: "B" goes through the unnamed site A
    // (non-metric matrix); "B & !A" may not.
    std::vector<std::vector<double>> c = {{0, 1}, {1, 0}};
    Problem viaA({"A", "B"}, {1, 5}, c, "B");
    Result r = solveWith(GetParam(), viaA);
    ASSERT_TRUE(r.valid);
    EXPECT_EQ(names(viaA, r.plan), (std::vector<std::string>{"A", "B"}));
    EXPECT_DOUBLE_EQ(r.cost, 2.0);

    Problem notA({"A", "B"}, {1, 5}, c, "B & !A");
    r = solveWith(GetParam(), notA);
    ASSERT_TRUE(r.valid);
    EXPECT_EQ(names(notA, r.plan), (std::vector<std::string>{"B"}));
    EXPECT_DOUBLE_EQ(r.cost, 5.0);
}

TEST_P(BothSolvers, UnnamedSiteShortcutInALongerMission) {
    // Hub H is named by no task but every leg through it is cheap.
    std::vector<std::vector<double>> c = {
        // A   B   C   H
        {0, 10, 10, 1},
        {10, 0, 10, 1},
        {10, 10, 0, 1},
        {1, 1, 1, 0},
    };
    Problem p({"A", "B", "C", "H"}, {10, 10, 10, 1}, c, "A ; B ; C");
    Result r = solveWith(GetParam(), p);
    ASSERT_TRUE(r.valid);
    EXPECT_EQ(names(p, r.plan), (std::vector<std::string>{"H", "A", "H", "B", "H", "C"}));
    EXPECT_DOUBLE_EQ(r.cost, 6.0);
}

TEST_P(BothSolvers, AtLeast) {
    Problem p = onLine({"A", "B", "C", "D"}, {1, 2, 10, -1.5}, "atleast(2, A, B, C, D)");
    Result r = solveWith(GetParam(), p);
    ASSERT_TRUE(r.valid);
    // A, B costs 2; D, A costs 1.5 + 2.5 = 4.
    EXPECT_EQ(names(p, r.plan), (std::vector<std::string>{"A", "B"}));
    EXPECT_DOUBLE_EQ(r.cost, 2.0);
}

TEST_P(BothSolvers, SeveralTasksInOrder) {
    Problem p = onLine({"A", "B"}, {1, 2}, "A ; B ; A");
    Result r = solveWith(GetParam(), p);
    ASSERT_TRUE(r.valid);
    EXPECT_EQ(names(p, r.plan), (std::vector<std::string>{"A", "B", "A"}));
    EXPECT_DOUBLE_EQ(r.cost, 3.0);
}

TEST_P(BothSolvers, CompletingSiteDoesNotCountForNextTask) {
    // B completes task 1, so task 2 needs B again in a new segment: B, B
    // (c(B, B) = 0), not the plan A, B alone.
    Problem p = onLine({"A", "B"}, {1, 2}, "A & B ; B");
    Result r = solveWith(GetParam(), p);
    ASSERT_TRUE(r.valid);
    EXPECT_EQ(names(p, r.plan), (std::vector<std::string>{"A", "B", "B"}));
    EXPECT_DOUBLE_EQ(r.cost, 2.0);

    // The spec's motivating case: visit C, then B while avoiding C.
    Problem q = onLine({"B", "C"}, {1, 2}, "C ; B & !C");
    r = solveWith(GetParam(), q);
    ASSERT_TRUE(r.valid);
    EXPECT_EQ(names(q, r.plan), (std::vector<std::string>{"C", "B"}));
    EXPECT_DOUBLE_EQ(r.cost, 3.0);
}

TEST_P(BothSolvers, TaskTrueOnEmpty) {
    Problem empty = onLine({"A", "L"}, {1, 2}, "!L");
    Result r = solveWith(GetParam(), empty);
    ASSERT_TRUE(r.valid);
    EXPECT_TRUE(r.plan.empty());
    EXPECT_DOUBLE_EQ(r.cost, 0.0);

    // The middle task holds at once after A and costs no visit.
    Problem middle = onLine({"A", "B"}, {1, 2}, "A ; !A ; B");
    r = solveWith(GetParam(), middle);
    ASSERT_TRUE(r.valid);
    EXPECT_EQ(names(middle, r.plan), (std::vector<std::string>{"A", "B"}));
    EXPECT_DOUBLE_EQ(r.cost, 2.0);
}

TEST_P(BothSolvers, GlobalAvoidance) {
    // Through B is cheapest, but B is avoided: through A instead.
    std::vector<std::vector<double>> c = {{0, 5, 3}, {5, 0, 1}, {3, 1, 0}};
    Problem free({"A", "B", "C"}, {1, 1, 10}, c, "C");
    Result r = solveWith(GetParam(), free);
    EXPECT_EQ(names(free, r.plan), (std::vector<std::string>{"B", "C"}));
    Problem avoided({"A", "B", "C"}, {1, 1, 10}, c, "C", {"B"});
    r = solveWith(GetParam(), avoided);
    ASSERT_TRUE(r.valid);
    EXPECT_EQ(names(avoided, r.plan), (std::vector<std::string>{"A", "C"}));
    EXPECT_DOUBLE_EQ(r.cost, 4.0);
}

TEST_P(BothSolvers, ProvesInfeasible) {
    // The second task needs the avoided site B. (If the compiler ever rejects
    // such missions up front, this test must build its case differently.)
    Problem p = onLine({"A", "B"}, {1, 2}, "A ; B", {"B"});
    Result r = solveWith(GetParam(), p);
    EXPECT_FALSE(r.valid);
    EXPECT_TRUE(r.provedInfeasible);
    EXPECT_EQ(r.tasksCompleted, 1);
    EXPECT_TRUE(r.plan.empty());
    EXPECT_TRUE(std::isinf(r.cost));

    // Leading tasks true on the empty segment count as completed.
    Problem q = onLine({"A", "L"}, {1, 2}, "!L ; L", {"L"});
    r = solveWith(GetParam(), q);
    EXPECT_TRUE(r.provedInfeasible);
    EXPECT_EQ(r.tasksCompleted, 1);
}

TEST_P(BothSolvers, StateLimitGivesUp) {
    Problem p = staggeredLine(12);
    ExactParams params = withoutBound();  // on a line the bound is exact and needs 13 states
    params.maxStates = 1000;
    Result r = solveWith(GetParam(), p, params);
    EXPECT_FALSE(r.valid);
    EXPECT_FALSE(r.optimal);
    EXPECT_FALSE(r.provedInfeasible);
    EXPECT_TRUE(r.plan.empty());
    EXPECT_EQ(r.states, 1000u);
    EXPECT_EQ(r.stopReason, "gave up after 1000 states (limit: max_states = 1000)");
}

// The exact searches' limits are the GA's kind of stopping criteria: the
// state limit they store up to, the time limit of the work before a search,
// and the option named in "gave up after N states (limit: ...)".
TEST(ExactParams, LimitsAreStoppingCriteria) {
    ExactParams p;
    p.maxStates = 50;
    p.memoryLimitMb = 2;
    p.timeLimit = 3;
    const StoppingCriterionPtr stop = p.stoppingCriterion();
    EXPECT_EQ(stop->stateLimit(), 50u);
    EXPECT_DOUBLE_EQ(stop->timeLimit(), 3.0);
    EXPECT_TRUE(stop->usesClock());
    const auto* any = dynamic_cast<const AnyOf*>(stop.get());
    ASSERT_NE(any, nullptr);
    SearchStatus s;
    s.states = 49;
    s.bytes = 2 * 1048576;
    s.elapsed = 2.9;
    EXPECT_FALSE(stop->shouldStop(s));
    s.bytes += 1;
    ASSERT_TRUE(stop->shouldStop(s));
    EXPECT_EQ(any->firing(s)->setting(), "memory_limit_mb = 2 MiB");
    s.bytes = 0;
    s.elapsed = 3;
    EXPECT_EQ(any->firing(s)->setting(), "time_limit = 3 s");
    s.states = 50;
    EXPECT_EQ(any->firing(s)->setting(), "max_states = 50");

    // No memory limit (0) and no time limit (infinity): only the states.
    p.memoryLimitMb = 0;
    p.timeLimit = std::numeric_limits<double>::infinity();
    const StoppingCriterionPtr states = p.stoppingCriterion();
    EXPECT_FALSE(states->usesClock());
    EXPECT_EQ(states->timeLimit(), std::numeric_limits<double>::infinity());
    SearchStatus big;
    big.bytes = std::size_t{1} << 40;
    big.elapsed = 1e9;
    EXPECT_FALSE(states->shouldStop(big));
}

TEST_P(BothSolvers, MemoryAndTimeLimitsGiveUp) {
    Problem p = staggeredLine(14);
    ExactParams mem = withoutBound();  // on a line the bound is exact: nothing to give up on
    mem.memoryLimitMb = 0.01;
    Result r = solveWith(GetParam(), p, mem);
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(r.stopReason.rfind("gave up after ", 0), 0u) << r.stopReason;
    EXPECT_NE(r.stopReason.find("memory_limit_mb"), std::string::npos) << r.stopReason;

    ExactParams time = withoutBound();
    time.timeLimit = 1e-9;
    r = solveWith(GetParam(), p, time);
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(r.stopReason.rfind("gave up after ", 0), 0u) << r.stopReason;
    EXPECT_NE(r.stopReason.find("time_limit"), std::string::npos) << r.stopReason;
}

TEST_P(BothSolvers, ProgressCallbackCanInterrupt) {
    // 16 sites on a circle: far more than 3 * 2^14 expansions before the optimum.
    std::vector<std::string> sites;
    std::vector<std::array<double, 2>> xy;
    for (int i = 1; i <= 16; ++i) {
        sites.push_back("A" + std::to_string(i));
        const double a = 2.0 * 3.14159265358979 * i / 16.0;
        xy.push_back({10.0 * std::cos(a), 10.0 * std::sin(a) + 10.0});
    }
    Problem p = Problem::fromCoordinates(sites, {0.0, 0.0}, xy, allOf("A", 16));
    std::vector<Progress> seen;
    auto stopAtThird = [&](const Progress& pr) {
        seen.push_back(pr);
        return seen.size() < 3;
    };
    // Without the bound: it makes the circle easy.
    Result r = GetParam() == "exact" ? ExactSolver(p, withoutBound()).solve(stopAtThird)
                                     : UniformCostSearch(p).solve(stopAtThird);
    ASSERT_EQ(seen.size(), 3u);
    EXPECT_EQ(seen[0].generation, 1);
    EXPECT_EQ(seen[2].generation, 3);
    EXPECT_EQ(seen[0].evaluations, 1u << 14);
    EXPECT_LE(seen[0].bestCost, seen[2].bestCost) << "the frontier cost never decreases";
    EXPECT_TRUE(r.interrupted);
    EXPECT_FALSE(r.valid);
    EXPECT_FALSE(r.optimal);
    EXPECT_EQ(r.stopReason, "interrupted");
}

TEST_P(BothSolvers, Deterministic) {
    // A square of sites around the start: several optimal plans tie.
    std::vector<std::array<double, 2>> xy = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}, {2, 0}};
    Problem p =
        Problem::fromCoordinates({"A", "B", "C", "D", "E"}, {0, 0}, xy, "(A | B | C | D) ; atleast(2, A, B, C, D)");
    Result first = solveWith(GetParam(), p);
    for (int i = 0; i < 3; ++i) {
        Result again = solveWith(GetParam(), p);
        EXPECT_EQ(again.plan, first.plan);
        EXPECT_EQ(again.states, first.states);
        EXPECT_EQ(again.evaluations, first.evaluations);
    }
}

TEST_P(BothSolvers, TasksWithMoreThan64Atoms) {
    // 70 sites; task 1 is any of them but s3 and s5, while s3 stays unvisited
    // (a negation, so the dead-state check runs on two-word atom sets).
    std::vector<std::string> sites;
    std::vector<double> x;
    std::string any;
    for (int i = 0; i < 70; ++i) {
        sites.push_back("s" + std::to_string(i));
        x.push_back(i == 69 ? 0.5 : i == 68 ? 1.0 : 2.0 + i);
        if (i != 3 && i != 5) any += (any.empty() ? "s" : " | s") + std::to_string(i);
    }
    Problem p = onLine(sites, x, "(" + any + ") & !s3 ; s69 & s68");
    Result r = solveWith(GetParam(), p);
    ASSERT_TRUE(r.valid);
    // s69 (at 0.5) completes task 1; task 2 needs s69 again, then s68 (at 1).
    EXPECT_EQ(names(p, r.plan), (std::vector<std::string>{"s69", "s69", "s68"}));
    EXPECT_DOUBLE_EQ(r.cost, 1.0);
}

// ---------------------------------------------------------------------------
// Random tiny problems against a brute force over all plans up to length L.

namespace {

std::string randomFormula(std::mt19937& rng, const std::vector<std::string>& atoms, int depth) {
    auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
    if (depth == 0 || pick(10) < 3) {
        const std::string& a = atoms[static_cast<std::size_t>(pick(static_cast<int>(atoms.size())))];
        return pick(4) == 0 ? "<>" + a : a;
    }
    switch (pick(4)) {
        case 0:
            return "!" + randomFormula(rng, atoms, depth - 1);
        case 1:
            return "(" + randomFormula(rng, atoms, depth - 1) + " & " + randomFormula(rng, atoms, depth - 1) + ")";
        case 2:
            return "(" + randomFormula(rng, atoms, depth - 1) + " | " + randomFormula(rng, atoms, depth - 1) + ")";
        default: {
            int m = 2 + pick(2);
            int k = 1 + pick(m);
            std::string s = "atleast(" + std::to_string(k);
            for (int i = 0; i < m; ++i) s += ", " + randomFormula(rng, atoms, depth - 1);
            return s + ")";
        }
    }
}

struct Brute {
    bool valid = false;
    double cost = std::numeric_limits<double>::infinity();
};

// All plans of length 0..L over all sites, checked with the paper's
// Algorithm 2 (the reference verifier), independent of the solvers' model.
Brute bruteForce(const Problem& p, int L) {
    const int n = p.numSites();
    Brute best;
    std::vector<int> plan;
    for (int len = 0; len <= L; ++len) {
        plan.assign(static_cast<std::size_t>(len), 0);
        while (true) {
            Verification v = verifyReference(p.mission(), p.costs(), plan);
            if (v.valid && v.cost < best.cost) {
                best.valid = true;
                best.cost = v.cost;
            }
            int i = len - 1;
            while (i >= 0 && plan[static_cast<std::size_t>(i)] == n - 1) plan[static_cast<std::size_t>(i--)] = 0;
            if (i < 0) break;
            ++plan[static_cast<std::size_t>(i)];
        }
    }
    return best;
}

// Sites "A", "B", ...
std::vector<std::string> letters(int n) {
    std::vector<std::string> sites;
    for (int i = 0; i < n; ++i) sites.push_back(std::string(1, static_cast<char>('A' + i)));
    return sites;
}

// One to three random tasks over the atoms.
std::string randomMission(std::mt19937& rng, const std::vector<std::string>& atoms) {
    const int tasks = 1 + static_cast<int>(rng() % 3);
    std::string mission;
    for (int t = 0; t < tasks; ++t) mission += (t ? " ; " : "") + randomFormula(rng, atoms, 3);
    return mission;
}

// One avoided site, one time in five.
std::vector<std::string> randomAvoid(std::mt19937& rng, const std::vector<std::string>& sites) {
    std::vector<std::string> avoid;
    if (rng() % 5 == 0) avoid.push_back(sites[rng() % static_cast<unsigned>(sites.size())]);
    return avoid;
}

// A random (non-metric, asymmetric) matrix of integer costs below `below`,
// and start costs; legs into and out of `hub` (if any) cost below 3.
struct Matrix {
    std::vector<double> start;
    std::vector<std::vector<double>> costs;
};
Matrix randomMatrix(std::mt19937& rng, int n, unsigned below, int hub = -1) {
    const auto N = static_cast<std::size_t>(n);
    Matrix m{std::vector<double>(N), std::vector<std::vector<double>>(N, std::vector<double>(N))};
    for (std::size_t a = 0; a < N; ++a) {
        m.start[a] = static_cast<double>(rng() % below);
        for (std::size_t b = 0; b < N; ++b) {
            const bool viaHub = static_cast<int>(a) == hub || static_cast<int>(b) == hub;
            m.costs[a][b] = a == b ? 0.0 : static_cast<double>(rng() % (viaHub ? 3u : below));
        }
    }
    return m;
}

}  // namespace

TEST(ExactSolverRandom, AgreesWithBruteForceAndUcs) {
    std::mt19937 rng(20180708);
    int built = 0, feasible = 0, ucsCompared = 0, exactLonger = 0;
    for (int round = 0; round < 400; ++round) {
        const int n = 3 + static_cast<int>(rng() % 3);
        const std::vector<std::string> sites = letters(n);
        // The last site is usually named by no task: a possible shortcut.
        std::vector<std::string> atoms(sites.begin(), sites.end() - (rng() % 4 == 0 ? 0 : 1));
        const std::string mission = randomMission(rng, atoms);
        const Matrix m = randomMatrix(rng, n, 10);
        const std::vector<std::string> avoid = randomAvoid(rng, sites);

        std::optional<Problem> p;
        try {
            p.emplace(sites, m.start, m.costs, mission, avoid);
        } catch (const InputError&) {
            continue;  // e.g. a task the compiler rejects up front
        }
        ++built;
        SCOPED_TRACE("mission: " + mission + (avoid.empty() ? "" : "  avoid " + avoid[0]));
        const int L = n == 3 ? 7 : n == 4 ? 6 : 5;
        Brute brute = bruteForce(*p, L);
        Result exact = solveWith("exact", *p);
        ASSERT_TRUE(exact.valid || exact.provedInfeasible);
        if (brute.valid) {
            ASSERT_TRUE(exact.valid);
            // Exact may only find something cheaper by a plan longer than L.
            EXPECT_LE(exact.cost, brute.cost);
            if (exact.plan.size() <= static_cast<std::size_t>(L)) {
                EXPECT_EQ(exact.cost, brute.cost);
            } else {
                ++exactLonger;
            }
        }
        if (exact.valid) {
            ++feasible;
            if (exact.plan.size() <= static_cast<std::size_t>(L)) {
                EXPECT_TRUE(brute.valid);
            }
        }
        expectSameOutcome(solveWith("exact", *p, withoutBound()), exact);
        ExactParams small;
        small.maxStates = 200'000;
        Result ucs = solveWith("ucs", *p, small);
        if (ucs.valid || ucs.provedInfeasible) {
            ++ucsCompared;
            EXPECT_EQ(ucs.valid, exact.valid);
            EXPECT_EQ(ucs.provedInfeasible, exact.provedInfeasible);
            if (ucs.valid) {
                EXPECT_EQ(ucs.cost, exact.cost);
            }
        }
    }
    EXPECT_GE(built, 300);
    EXPECT_GE(feasible, 200);
    EXPECT_GE(ucsCompared, 250);
    RecordProperty("exact_plans_longer_than_L", exactLonger);
    RecordProperty("problems", built);
    RecordProperty("feasible", feasible);
    RecordProperty("ucs_compared", ucsCompared);
}

// ---------------------------------------------------------------------------
// Residual keys (the default) against the raw seen-set keys with moves to
// every site (residualKeys = false), on problems too long for the brute force.

namespace {

ExactParams seenSetKeys() {
    ExactParams p;
    p.residualKeys = false;
    p.maxStates = 2'000'000;
    return p;
}

// m groups of 3 sites on a circle around the start, then home (a site on the
// start): the GTSP as a mission.
Problem groupsOnACircle(int m) {
    std::vector<std::string> sites;
    std::vector<std::array<double, 2>> xy;
    std::string mission;
    for (int g = 0; g < m; ++g) {
        mission += g ? " & (" : "(";
        for (int i = 0; i < 3; ++i) {
            const std::string name = "g" + std::to_string(g) + "_" + std::to_string(i);
            sites.push_back(name);
            const double a = 2.0 * 3.14159265358979 * (3 * g + i) / (3.0 * m);
            const double radius = 10.0 + 3.0 * ((g * 7 + i * 3) % 5);
            xy.push_back({radius * std::cos(a), radius * std::sin(a)});
            mission += (i ? " | " : "") + name;
        }
        mission += ")";
    }
    sites.push_back("home");
    xy.push_back({0.0, 0.0});
    return Problem::fromCoordinates(sites, {0.0, 0.0}, xy, mission + " ; home");
}

}  // namespace

TEST(ExactSolverRandom, ResidualKeysAgreeWithSeenSetKeys) {
    std::mt19937 rng(20240611);
    int compared = 0, feasible = 0, metric = 0;
    for (int round = 0; round < 300; ++round) {
        const int n = 4 + static_cast<int>(rng() % 5);
        const std::vector<std::string> sites = letters(n);
        std::vector<std::string> atoms(sites.begin(), sites.end() - (rng() % 3 == 0 ? 0 : 1));
        const std::string mission = randomMission(rng, atoms);
        const std::vector<std::string> avoid = randomAvoid(rng, sites);
        std::optional<Problem> p;
        try {
            if (rng() % 3 == 0) {
                // Euclidean: metric, so the residual search takes no detour.
                std::vector<std::array<double, 2>> xy;
                for (int i = 0; i < n; ++i)
                    xy.push_back({static_cast<double>(rng() % 20), static_cast<double>(rng() % 20)});
                p.emplace(Problem::fromCoordinates(sites, {10.0, 10.0}, xy, mission, avoid));
                ++metric;
            } else {
                const Matrix m = randomMatrix(rng, n, 10);
                p.emplace(sites, m.start, m.costs, mission, avoid);
            }
        } catch (const InputError&) {
            continue;
        }
        SCOPED_TRACE("mission: " + mission + (avoid.empty() ? "" : "  avoid " + avoid[0]));
        Result seen = solveWith("exact", *p, seenSetKeys());
        if (!seen.valid && !seen.provedInfeasible) continue;  // too big for the old keys
        Result residual = solveWith("exact", *p);
        ASSERT_TRUE(residual.valid || residual.provedInfeasible) << residual.stopReason;
        ++compared;
        feasible += seen.valid;
        expectSameOutcome(residual, seen);
    }
    EXPECT_GE(compared, 250);
    EXPECT_GE(feasible, 150);
    EXPECT_GE(metric, 50);
    RecordProperty("compared", compared);
    RecordProperty("feasible", feasible);
    RecordProperty("metric", metric);
}

TEST(ExactSolver, ResidualKeysShrinkTheStateSpace) {
    Problem p = groupsOnACircle(6);
    Result seen = solveWith("exact", p, seenSetKeys());
    Result residual = solveWith("exact", p);
    ASSERT_TRUE(seen.valid);
    ASSERT_TRUE(residual.valid);
    EXPECT_DOUBLE_EQ(residual.cost, seen.cost);
    // 2^6 residuals instead of 2^18 seen sets, and only the moves that change
    // a residual (a Euclidean matrix has no detour worth taking).
    EXPECT_LT(residual.states * 50, seen.states) << residual.states << " vs " << seen.states;
}

TEST(ExactSolver, EstimateCountsResidualsWithoutSearching) {
    Problem p = groupsOnACircle(6);
    ExactSolver solver(p);
    ExactEstimate e = solver.estimate(1u << 20);
    EXPECT_TRUE(e.complete);
    // 2^6 - 1 residuals of the first task (all groups done completes it) and
    // the one of "home".
    EXPECT_EQ(e.residuals, 64u);
    Result r = solver.solve();
    ASSERT_TRUE(r.valid);
    EXPECT_GE(e.states, r.states) << "the estimate bounds the states";
    EXPECT_GE(e.moves, e.states);
    ExactEstimate capped = ExactSolver(p).estimate(e.moves - 1);
    EXPECT_FALSE(capped.complete);
    EXPECT_TRUE(ExactSolver(p).estimate(e.moves).complete);
    // The same problem always gives the same estimate (it counts, never times).
    ExactEstimate again = ExactSolver(p).estimate(1u << 20);
    EXPECT_EQ(again.states, e.states);
    EXPECT_EQ(again.moves, e.moves);
}

TEST(ExactSolver, GtspLikeMissionWithDetours) {
    // A rounded (non-metric) copy of the circle: the detours let the search
    // take shortcuts exactly as the seen-set search does.
    Problem base = groupsOnACircle(5);
    const int n = base.numSites();
    std::vector<double> start(static_cast<std::size_t>(n));
    std::vector<std::vector<double>> c(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(n)));
    for (int a = 0; a < n; ++a) {
        start[static_cast<std::size_t>(a)] = std::floor(base.costs().startCost(a) * 0.7);
        for (int b = 0; b < n; ++b)
            c[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] = std::floor(base.costs().at(a, b) * 0.7);
    }
    Problem p(base.sites(), start, c, base.missionText());
    Result seen = solveWith("exact", p, seenSetKeys());
    Result residual = solveWith("exact", p);
    ASSERT_TRUE(seen.valid);
    ASSERT_TRUE(residual.valid);
    EXPECT_DOUBLE_EQ(residual.cost, seen.cost);
}

// ---------------------------------------------------------------------------
// solver="auto" (the default): exact when its estimate fits, else the GA.

TEST(SolveAuto, IsTheDefaultAndPicksExactWhenSmall) {
    EXPECT_EQ(SolveOptions{}.solver, "auto");
    Problem p = groupsOnACircle(5);
    Result r = solve(p, SolveOptions{});
    EXPECT_EQ(r.solver, "exact");
    EXPECT_EQ(r.selectedBy, "auto");
    EXPECT_TRUE(r.valid);
    EXPECT_TRUE(r.optimal);
    SolveOptions exact;
    exact.solver = "exact";
    Result direct = solve(p, exact);
    EXPECT_EQ(direct.selectedBy, "");
    EXPECT_EQ(direct.plan, r.plan);
    EXPECT_DOUBLE_EQ(direct.cost, r.cost);
}

TEST(SolveAuto, PicksTheGaWhenTheStateSpaceIsTooLarge) {
    // 30 groups of 3: 2^30 residuals, far beyond the default budget.
    Problem p = groupsOnACircle(30);
    SolveOptions o;
    Result r = solve(p, o);
    EXPECT_EQ(r.solver, "ga");
    EXPECT_EQ(r.selectedBy, "auto");
    EXPECT_FALSE(r.optimal);
    // Same seed, same plan: the choice counts, it never times.
    Result again = solve(p, o);
    EXPECT_EQ(again.plan, r.plan);
}

TEST(SolveAuto, GaSettingsSelectTheGa) {
    Problem p = groupsOnACircle(3);
    SolveOptions o;
    o.generations = 4;
    Result r = solve(p, o);
    EXPECT_EQ(r.solver, "ga");
    EXPECT_EQ(r.selectedBy, "auto");
    EXPECT_EQ(r.generations, 4);
    SolveOptions paper;
    paper.preset = "paper";
    EXPECT_EQ(solve(p, paper).solver, "ga");
}

TEST(SolveAuto, FallsBackToTheGaWhenExactGivesUp) {
    Problem p = groupsOnACircle(6);
    SolveOptions o;
    o.maxStates = 50;
    Result r = solve(p, o);
    EXPECT_EQ(r.solver, "ga");
    EXPECT_EQ(r.selectedBy, "auto");
    EXPECT_FALSE(r.optimal);
    EXPECT_EQ(
        r.stopReason.rfind("exact gave up after 50 states (limit: max_states = 50); then the genetic algorithm: ", 0),
        0u)
        << r.stopReason;
}

// ---------------------------------------------------------------------------
// The lower bound (A*, ExactParams::heuristic) and the incumbent against the
// plain Dijkstra, on random problems of every shape: tours, and / or / not /
// atleast tasks in sequences, avoided sites, Euclidean, non-metric and
// asymmetric matrices.

namespace {

// A random problem of n sites: a tour (every site, then back to the site on
// the start) or random formulas; Euclidean, or a random (non-metric,
// asymmetric) matrix, sometimes with a cheap unnamed hub.
std::optional<Problem> randomShapedProblem(std::mt19937& rng, int n, bool tour) {
    std::vector<std::string> sites;
    for (int i = 0; i < n; ++i) sites.push_back("s" + std::to_string(i));
    std::string mission;
    std::vector<std::string> avoid;
    if (tour) {
        mission = allOf("s", n - 1) + " ; s0";
    } else {
        std::vector<std::string> atoms(sites.begin(), sites.end() - (rng() % 3 == 0 ? 0 : 1));
        mission = randomMission(rng, atoms);
        avoid = randomAvoid(rng, sites);
    }
    try {
        const int kind = static_cast<int>(rng() % 3);
        if (kind == 0) {
            std::vector<std::array<double, 2>> xy;
            for (int i = 0; i < n; ++i)
                xy.push_back({static_cast<double>(rng() % 50) / 2.0, static_cast<double>(rng() % 50) / 2.0});
            if (tour) xy[0] = {10.0, 10.0};
            return Problem::fromCoordinates(sites, {10.0, 10.0}, xy, mission, avoid);
        }
        const Matrix m = randomMatrix(rng, n, 20, kind == 2 ? n - 1 : -1);
        return Problem(sites, m.start, m.costs, mission, avoid);
    } catch (const InputError&) {
        return std::nullopt;
    }
}

}  // namespace

TEST(ExactSolverBound, AgreesWithDijkstraOnRandomProblems) {
    std::mt19937 rng(20261218);
    int compared = 0, feasible = 0, tours = 0, fewer = 0, withIncumbent = 0;
    for (int round = 0; round < 500; ++round) {
        const bool tour = round % 4 == 0;
        const int n = tour ? 5 + static_cast<int>(rng() % 5) : 4 + static_cast<int>(rng() % 5);
        std::optional<Problem> p = randomShapedProblem(rng, n, tour);
        if (!p) continue;
        SCOPED_TRACE("mission: " + p->missionText());
        Result plain = solveWith("exact", *p, withoutBound());
        ASSERT_TRUE(plain.valid || plain.provedInfeasible) << plain.stopReason;
        Result astar = solveWith("exact", *p);
        ASSERT_TRUE(astar.valid || astar.provedInfeasible) << astar.stopReason;
        ++compared;
        tours += tour;
        expectSameOutcome(astar, plain);
        if (!plain.valid) continue;
        ++feasible;
        fewer += astar.evaluations < plain.evaluations;
        // An incumbent: the optimum itself, or a worse valid plan (a site
        // visited first). Either way the optimum comes back, proven.
        std::vector<std::vector<int>> incumbents = {plain.plan};
        std::vector<int> worse = plain.plan;
        worse.insert(worse.begin(), static_cast<int>(rng() % static_cast<unsigned>(n)));
        incumbents.push_back(worse);
        for (const std::vector<int>& plan : incumbents) {
            Verification v = Verifier(p->mission(), p->costs()).verify(plan);
            if (!v.valid) continue;
            Result known;
            known.valid = true;
            known.plan = plan;
            known.cost = v.cost;
            for (const ExactParams& params : {ExactParams{}, withoutBound()}) {
                Result r = ExactSolver(*p, params).solve(known);
                ASSERT_TRUE(r.valid) << r.stopReason;
                EXPECT_TRUE(r.optimal);
                EXPECT_NEAR(r.cost, plain.cost, 1e-9 * (1.0 + plain.cost));
                expectVerified(*p, r);
                ++withIncumbent;
            }
        }
    }
    EXPECT_GE(compared, 400);
    EXPECT_GE(feasible, 250);
    EXPECT_GE(tours, 100);
    EXPECT_GE(withIncumbent, 600);
    EXPECT_GE(fewer, feasible / 2) << "the bound should usually save expansions";
    RecordProperty("compared", compared);
    RecordProperty("feasible", feasible);
    RecordProperty("fewer", fewer);
    RecordProperty("with_incumbent", withIncumbent);
}

TEST(ExactSolverBound, ExpandsFarFewerStatesOnATour) {
    // 14 sites on a circle of varying radius, then back to the one on the
    // start: Dijkstra settles most of the 14 * 2^13 states, A* a few hundred.
    std::vector<std::string> sites = {"home"};
    std::vector<std::array<double, 2>> xy = {{0.0, 0.0}};
    for (int i = 1; i <= 14; ++i) {
        sites.push_back("r" + std::to_string(i));
        const double a = 2.0 * 3.14159265358979 * i / 14.0;
        const double radius = 10.0 + 4.0 * ((i * 5) % 7);
        xy.push_back({radius * std::cos(a), radius * std::sin(a)});
    }
    Problem p = Problem::fromCoordinates(sites, {0.0, 0.0}, xy, allOf("r", 14) + " ; home");
    Result plain = solveWith("exact", p, withoutBound());
    Result astar = solveWith("exact", p);
    ASSERT_TRUE(plain.valid);
    ASSERT_TRUE(astar.valid);
    EXPECT_NEAR(astar.cost, plain.cost, 1e-9 * plain.cost);
    EXPECT_LT(astar.evaluations * 20, plain.evaluations) << astar.evaluations << " vs " << plain.evaluations;
    // Deterministic: the same plan and counts every time.
    Result again = solveWith("exact", p);
    EXPECT_EQ(again.plan, astar.plan);
    EXPECT_EQ(again.evaluations, astar.evaluations);
    // With the optimum as incumbent nothing is cheaper: it comes back, proven.
    Result proven = ExactSolver(p).solve(astar);
    EXPECT_TRUE(proven.optimal);
    EXPECT_EQ(proven.plan, astar.plan);
    EXPECT_LE(proven.states, astar.states);
    // An invalid incumbent is ignored.
    Result bogus;
    bogus.valid = true;
    bogus.plan = {1};
    bogus.cost = 1.0;
    Result ignored = ExactSolver(p).solve(bogus);
    EXPECT_NEAR(ignored.cost, plain.cost, 1e-9 * plain.cost);
}

TEST(SolveAuto, SeedsTheExactSearchWithTheGaPlanOnLargerProblems) {
    // A 16-site tour: its estimate passes kAutoIncumbentMoves, so auto runs
    // a short GA and then the exact search below the GA's cost.
    std::vector<std::string> sites = {"home"};
    std::vector<std::array<double, 2>> xy = {{0.0, 0.0}};
    for (int i = 1; i <= 15; ++i) {
        sites.push_back("r" + std::to_string(i));
        xy.push_back({static_cast<double>((i * 37) % 23), static_cast<double>((i * 53) % 29)});
    }
    Problem p = Problem::fromCoordinates(sites, {0.0, 0.0}, xy, allOf("r", 15) + " ; home");
    ASSERT_GT(ExactSolver(p).estimate(1u << 30).moves, kAutoIncumbentMoves);
    Result r = solve(p, SolveOptions{});
    EXPECT_EQ(r.solver, "exact");
    EXPECT_EQ(r.selectedBy, "auto");
    ASSERT_TRUE(r.valid);
    EXPECT_TRUE(r.optimal);
    SolveOptions exact;
    exact.solver = "exact";
    Result direct = solve(p, exact);
    EXPECT_NEAR(r.cost, direct.cost, 1e-9 * direct.cost);
    EXPECT_LT(r.states, direct.states) << "the incumbent keeps states that cannot beat it out";
    expectVerified(p, r);
    EXPECT_EQ(solve(p, SolveOptions{}).plan, r.plan) << "same options, same plan";
}
