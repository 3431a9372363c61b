// Time limits that hold (issue 12): the clock is read inside the first
// population's construction and local search, not only between generations.
// On 1,500 random Euclidean sites the first population alone took more than
// ten seconds; a 50 ms limit must now return in well under two (a generous
// bound, so that a loaded 2-core machine cannot make it flake), with a valid
// plan. Not a benchmark: benchmarks/time_limits.py measures the overshoot.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "mission/Verifier.h"
#include "problem/Problem.h"
#include "solve/Construction.h"
#include "solve/Deadline.h"
#include "solve/GeneticAlgorithm.h"
#include "solve/LocalSearch.h"
#include "solve/Rng.h"
#include "solve/Solve.h"
#include "solve/StoppingCriterion.h"

using namespace missionplan;

namespace {

// Visit all n sites (a tour), then the dock: the TSP as a mission.
Problem randomTour(int n, std::uint64_t seed) {
    Rng rng(seed);
    std::vector<std::string> sites;
    std::vector<std::array<double, 2>> xy;
    std::string mission;
    for (int i = 0; i < n; ++i) {
        sites.push_back("s" + std::to_string(i));
        xy.push_back({rng.uniform() * 1000.0, rng.uniform() * 1000.0});
        mission += (i ? " & " : "") + sites.back();
    }
    sites.push_back("dock");
    xy.push_back({500.0, 500.0});
    return Problem::fromCoordinates(sites, {500.0, 500.0}, xy, mission + " ; dock");
}

double seconds(std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

void expectValidPlan(const Problem& p, const Result& r) {
    ASSERT_TRUE(r.valid) << r.stopReason;
    Verifier v(p.mission(), p.costs());
    const Verification check = v.verify(r.plan);
    EXPECT_TRUE(check.valid);
    EXPECT_NEAR(check.cost, r.cost, 1e-6 * r.cost);
    EXPECT_GE(r.firstValidS, 0.0);
    EXPECT_LE(r.firstValidS, r.timeS);
}

const Problem& large() {
    static const Problem p = randomTour(1500, 7);
    return p;
}

}  // namespace

TEST(TimeLimits, TinyLimitOnALargeProblemReturnsAValidPlanInTime) {
    for (const char* solver : {"ga", "auto"}) {
        SolveOptions options;
        options.solver = solver;
        options.timeLimit = 0.05;
        const auto start = std::chrono::steady_clock::now();
        const Result r = solve(large(), options);
        const double wall = seconds(start);
        EXPECT_LT(wall, 2.0) << solver;
        EXPECT_EQ(r.generations, 0) << solver;  // stopped inside the first population
        expectValidPlan(large(), r);
    }
}

TEST(TimeLimits, TwoIslandsStopTogether) {
    SolveOptions options;
    options.solver = "ga";
    options.threads = 2;
    options.timeLimit = 0.05;
    const auto start = std::chrono::steady_clock::now();
    const Result r = solve(large(), options);
    EXPECT_LT(seconds(start), 2.0);
    expectValidPlan(large(), r);
}

TEST(TimeLimits, InterruptCheckStopsTheFirstPopulation) {
    // The Ctrl-C path: the check is polled inside the generation.
    const auto start = std::chrono::steady_clock::now();
    int polls = 0;
    const InterruptCheck interrupted = [&] {
        ++polls;
        return seconds(start) > 0.05;
    };
    const Result r = GeneticAlgorithm(large(), GaParams::defaults()).run(MaxGenerations(100), 1, {}, interrupted);
    EXPECT_LT(seconds(start), 2.0);
    EXPECT_TRUE(r.interrupted);
    EXPECT_EQ(r.stopReason, "interrupted");
    EXPECT_GT(polls, 0);
    expectValidPlan(large(), r);
}

TEST(TimeLimits, ExpiredDeadlineStopsConstructionAndLocalSearch) {
    const Problem& p = large();
    Rng rng(1);
    Deadline gone(Deadline::Clock::now(), 0.0);
    std::vector<int> plan;
    EXPECT_FALSE(Construction(p.mission(), p.costs()).build(plan, rng, 0.0, &gone));
    EXPECT_TRUE(gone.expired());
    // The fast construction needs no deadline: a valid tour at once.
    ASSERT_TRUE(Construction(p.mission(), p.costs()).buildFast(plan));
    Verifier v(p.mission(), p.costs());
    const Verification check = v.verify(plan);
    ASSERT_TRUE(check.valid);
    double cost = check.cost;
    const std::vector<int> before = plan;
    LocalSearch(p.mission(), p.costs()).improve(plan, cost, &gone);
    EXPECT_EQ(plan, before);  // stopped before the first move
}

TEST(TimeLimits, StoppingCriteriaReportTheirTimeLimit) {
    EXPECT_TRUE(std::isinf(MaxGenerations(5).timeLimit()));
    EXPECT_EQ(MaxRuntime(2.5).timeLimit(), 2.5);
    const AnyOf any(
        {std::make_shared<MaxGenerations>(5), std::make_shared<MaxRuntime>(3.0), std::make_shared<MaxRuntime>(1.5)});
    EXPECT_EQ(any.timeLimit(), 1.5);
}

TEST(TimeLimits, ExactSolverGivesUpInTimeOnALargeProblem) {
    // Its table of detours alone costs O(n^3): seconds on 1,500 sites.
    SolveOptions options;
    options.solver = "exact";
    options.timeLimit = 0.05;
    const auto start = std::chrono::steady_clock::now();
    const Result r = solve(large(), options);
    EXPECT_LT(seconds(start), 2.0);
    EXPECT_FALSE(r.valid);
    EXPECT_NE(r.stopReason.find("time_limit"), std::string::npos) << r.stopReason;
}
