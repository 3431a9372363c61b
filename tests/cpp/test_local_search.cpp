// The default preset's building blocks: the prefix verifier against the
// Verifier, greedy construction and repair, local search, and whole runs of
// the plan search (optimum on small missions, threads, determinism).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "common/Error.h"

#include "mission/Verifier.h"
#include "problem/Problem.h"
#include "solve/Construction.h"
#include "solve/ExactSolver.h"
#include "solve/GeneticAlgorithm.h"
#include "solve/Islands.h"
#include "solve/LocalSearch.h"
#include "solve/PrefixVerifier.h"
#include "solve/Rng.h"
#include "solve/StoppingCriterion.h"

using namespace missionplan;

namespace {

std::string site(int i) { return "s" + std::to_string(i); }

// A random mission over n Euclidean sites: tasks of 1-3 sites with &, |,
// atleast, sometimes a negated site of another task; some sites avoided;
// some sites named twice (by different tasks); optionally non-metric costs.
Problem randomMission(int n, std::uint64_t seed, bool metric = true) {
    Rng rng(seed);
    std::vector<int> order(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
    rng.shuffle(order);
    const int avoided = n >= 6 ? 1 : 0;
    std::vector<std::string> avoid;
    for (int i = 0; i < avoided; ++i) avoid.push_back(site(order[static_cast<std::size_t>(n - 1 - i)]));
    const int usable = n - avoided;
    std::string text;
    int next = 0;
    while (next < usable) {
        const int k = std::min(usable - next, 1 + static_cast<int>(rng.below(3)));
        std::vector<std::string> s;
        for (int q = 0; q < k; ++q) s.push_back(site(order[static_cast<std::size_t>(next++)]));
        // Sometimes a site of an earlier task again.
        if (next > 3 && rng.uniform() < 0.25) s.push_back(site(order[rng.below(static_cast<std::uint64_t>(next - k))]));
        std::string task;
        const std::uint64_t kind = rng.below(3);
        if (s.size() >= 3 && kind == 2) {
            task = "atleast(2";
            for (const std::string& x : s) task += ", " + x;
            task += ")";
        } else {
            const char* op = kind == 0 ? " & " : " | ";
            for (std::size_t q = 0; q < s.size(); ++q) task += (q ? op : "") + s[q];
            if (s.size() > 1) task = "(" + task + ")";
        }
        if (next < usable && rng.uniform() < 0.3) task += " & !" + site(order[static_cast<std::size_t>(next)]);
        if (!avoid.empty() && rng.uniform() < 0.2) task += " & !" + avoid[0];
        text += (text.empty() ? "" : " ; ") + task;
    }
    std::vector<std::string> names;
    for (int i = 0; i < n; ++i) names.push_back(site(i));
    std::vector<double> start(static_cast<std::size_t>(n));
    std::vector<std::vector<double>> costs(static_cast<std::size_t>(n),
                                           std::vector<double>(static_cast<std::size_t>(n)));
    std::vector<std::array<double, 2>> xy;
    for (int i = 0; i < n; ++i) xy.push_back({rng.uniform() * 100.0, rng.uniform() * 100.0});
    for (int a = 0; a < n; ++a) {
        start[static_cast<std::size_t>(a)] =
            std::hypot(xy[static_cast<std::size_t>(a)][0] - 50.0, xy[static_cast<std::size_t>(a)][1] - 50.0);
        for (int b = 0; b < n; ++b) {
            double d = a == b ? 0.0
                              : std::hypot(xy[static_cast<std::size_t>(a)][0] - xy[static_cast<std::size_t>(b)][0],
                                           xy[static_cast<std::size_t>(a)][1] - xy[static_cast<std::size_t>(b)][1]);
            if (!metric && a != b) d *= 0.5 + 1.5 * rng.uniform();
            costs[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] = d;
        }
    }
    return Problem(names, start, costs, text, avoid);
}

}  // namespace

TEST(PrefixVerifier, AgreesWithTheVerifierOnLocalChanges) {
    int valid = 0, invalid = 0, synced = 0;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
        const Problem p = randomMission(6 + static_cast<int>(seed % 15), seed);
        const Mission& m = p.mission();
        Construction build(m, p.costs());
        Verifier ref(m, p.costs());
        PrefixVerifier pv(m, p.costs());
        Rng rng(seed);
        std::vector<int> plan;
        ASSERT_TRUE(build.build(plan, rng, 0.5)) << p.missionText();
        const double cost = pv.reset(plan);
        EXPECT_NEAR(cost, ref.verify(plan).cost, 1e-9);
        for (int trial = 0; trial < 300; ++trial) {
            std::vector<int> cand = plan;
            const std::size_t L = plan.size();
            // Change a window [first, last]: replace, delete or insert sites.
            std::size_t first = rng.below(L + 1);
            long last = static_cast<long>(first) - 1;
            const std::uint64_t kind = rng.below(3);
            if (kind == 0 && first < L) {
                const std::size_t w = 1 + rng.below(std::min<std::size_t>(3, L - first));
                for (std::size_t q = first; q < first + w; ++q)
                    cand[q] = rng.index(static_cast<std::size_t>(p.numSites()));
                last = static_cast<long>(first + w - 1);
            } else if (kind == 1 && first < L) {
                cand.erase(cand.begin() + static_cast<std::ptrdiff_t>(first));
            } else {
                cand.insert(cand.begin() + static_cast<std::ptrdiff_t>(first),
                            rng.index(static_cast<std::size_t>(p.numSites())));
                last = static_cast<long>(first);
            }
            double c = 0.0;
            std::size_t len = 0;
            const bool ok = pv.verify(cand.data(), cand.size(), first, last, c, len);
            const Verification v = ref.verify(cand);
            ASSERT_EQ(ok, v.valid) << p.missionText() << " trial " << trial;
            if (ok) {
                ++valid;
                EXPECT_EQ(len, v.length);
                EXPECT_NEAR(c, v.cost, 1e-9);
                synced += len == cand.size();
            } else {
                ++invalid;
            }
        }
    }
    EXPECT_GT(valid, 500);
    EXPECT_GT(invalid, 500);
}

TEST(Construction, BuildsAndRepairsValidPlans) {
    for (std::uint64_t seed = 1; seed <= 60; ++seed) {
        const Problem p = randomMission(4 + static_cast<int>(seed % 30), seed, seed % 2 == 0);
        const Mission& m = p.mission();
        Construction build(m, p.costs());
        Verifier ref(m, p.costs());
        Rng rng(seed);
        std::vector<int> plan, owner;
        ASSERT_TRUE(build.build(plan, rng, seed % 3 ? 0.5 : 0.0)) << p.missionText();
        Verification v = ref.verify(plan);
        ASSERT_TRUE(v.valid) << p.missionText();
        EXPECT_EQ(v.length, plan.size());  // trimmed
        for (int s : plan) EXPECT_FALSE(m.isAvoided(s));
        for (int trial = 0; trial < 20; ++trial) {
            std::vector<int> ruined = plan;
            build.owners(ruined, owner);
            for (int r = 0; r < 3 && !ruined.empty(); ++r) {
                const std::size_t q = rng.below(ruined.size());
                ruined.erase(ruined.begin() + static_cast<std::ptrdiff_t>(q));
                owner.erase(owner.begin() + static_cast<std::ptrdiff_t>(q));
            }
            ASSERT_TRUE(build.repair(ruined, owner, rng, 0.2)) << p.missionText();
            v = ref.verify(ruined);
            ASSERT_TRUE(v.valid) << p.missionText();
            EXPECT_EQ(v.length, ruined.size());
        }
    }
}

TEST(Construction, ChoosesTheCheapestAlternative) {
    // On a line: A1 at 1, A2 at 9, R at 10, start at 0. "A1 | A2 ; R": the
    // greedy choice for the first task is the nearer A1.
    const Problem p =
        Problem::fromCoordinates({"A1", "A2", "R"}, {0.0, 0.0}, {{1.0, 0.0}, {9.0, 0.0}, {10.0, 0.0}}, "A1 | A2 ; R");
    Construction build(p.mission(), p.costs());
    Rng rng(1);
    std::vector<int> plan;
    ASSERT_TRUE(build.build(plan, rng, 0.0));
    EXPECT_EQ(plan, (std::vector<int>{0, 2}));
}

TEST(LocalSearch, KeepsPlansValidAndNeverDearer) {
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
        const Problem p = randomMission(5 + static_cast<int>(seed % 25), seed, seed % 3 != 0);
        const Mission& m = p.mission();
        Construction build(m, p.costs());
        LocalSearch ls(m, p.costs());
        Verifier ref(m, p.costs());
        Rng rng(seed);
        std::vector<int> plan;
        ASSERT_TRUE(build.build(plan, rng, 1.0));
        double cost = ref.verify(plan).cost;
        const double before = cost;
        ls.improve(plan, cost);
        const Verification v = ref.verify(plan);
        ASSERT_TRUE(v.valid) << p.missionText();
        EXPECT_EQ(v.length, plan.size());
        EXPECT_NEAR(v.cost, cost, 1e-9);
        EXPECT_LE(cost, before + 1e-9);
        // A local optimum: a second call changes nothing.
        std::vector<int> again = plan;
        double c2 = cost;
        EXPECT_FALSE(ls.improve(again, c2));
        EXPECT_EQ(again, plan);
    }
}

TEST(LocalSearch, InsertsAHubWhereTheTriangleInequalityFails) {
    // A -> B costs 10 directly but 2 through the hub H, which no task names.
    const Problem p({"A", "B", "H"}, {1, 10, 1}, {{0, 10, 1}, {10, 0, 1}, {1, 1, 0}}, "A ; B");
    LocalSearch ls(p.mission(), p.costs());
    std::vector<int> plan{0, 1};
    double cost = 11.0;
    EXPECT_TRUE(ls.improve(plan, cost));
    EXPECT_EQ(plan, (std::vector<int>{0, 2, 1}));
    EXPECT_DOUBLE_EQ(cost, 3.0);
}

// Large missions (LocalSearch::kLargeSites sites or more) take the candidate
// moves, the queue of sites and, inside a conjunction's segment, the
// reorderings priced without a verification.
TEST(LargeLocalSearch, KeepsPlansValidAndAgreesWithTheVerifier) {
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        const Problem p = randomMission(LocalSearch::kLargeSites + 10 * static_cast<int>(seed), seed, seed % 3 != 0);
        const Mission& m = p.mission();
        Construction build(m, p.costs());
        LocalSearch ls(m, p.costs());
        ASSERT_TRUE(ls.large());
        build.useCandidates(ls.candidates());
        Verifier ref(m, p.costs());
        Rng rng(seed);
        std::vector<int> plan, owner;
        ASSERT_TRUE(build.build(plan, rng, 0.5)) << p.missionText();
        double cost = ref.verify(plan).cost;
        const double before = cost;
        ls.improve(plan, cost);
        Verification v = ref.verify(plan);
        ASSERT_TRUE(v.valid) << p.missionText();
        EXPECT_NEAR(v.cost, cost, 1e-9 * (1.0 + cost));
        EXPECT_LT(cost, before);
        // Ruin and repair, then the search from the sites that changed.
        for (int trial = 0; trial < 20; ++trial) {
            std::vector<int> child = plan;
            build.owners(child, owner);
            const std::size_t s = rng.below(child.size() - 8);
            child.erase(child.begin() + static_cast<std::ptrdiff_t>(s),
                        child.begin() + static_cast<std::ptrdiff_t>(s + 8));
            owner.erase(owner.begin() + static_cast<std::ptrdiff_t>(s),
                        owner.begin() + static_cast<std::ptrdiff_t>(s + 8));
            ASSERT_TRUE(build.repair(child, owner, rng, 0.2)) << p.missionText();
            v = ref.verify(child);
            ASSERT_TRUE(v.valid);
            double c = v.cost;
            ls.improve(child, c, nullptr, plan);
            v = ref.verify(child);
            ASSERT_TRUE(v.valid) << p.missionText();
            EXPECT_EQ(v.length, child.size());
            EXPECT_NEAR(v.cost, c, 1e-9 * (1.0 + c));
            if (c < cost) {
                plan = child;
                cost = c;
            }
        }
    }
}

namespace {

// The sites 1 .. last in order, then home (site 0): the optimum of the
// circle missions below.
std::vector<int> inOrderThenHome(int last) {
    std::vector<int> plan;
    for (int i = 1; i <= last; ++i) plan.push_back(i);
    plan.push_back(0);
    return plan;
}

// A large mission's search and Verifier, and the plan that is its optimum:
// the sites 1 .. last in order, then home.
struct InOrder {
    InOrder(const Problem& p, int last)
        : ls(p.mission(), p.costs()),
          ref(p.mission(), p.costs()),
          best(inOrderThenHome(last)),
          optimum(ref.verify(best).cost) {}
    LocalSearch ls;
    Verifier ref;
    const std::vector<int> best;
    const double optimum;
};

// The Verifier agrees with the search: the plan is valid, whole, and costs
// what the search says.
void expectVerified(Verifier& ref, const std::vector<int>& plan, double cost, const std::string& what = {}) {
    const Verification v = ref.verify(plan);
    ASSERT_TRUE(v.valid) << what;
    EXPECT_EQ(v.length, plan.size()) << what;
    EXPECT_NEAR(v.cost, cost, 1e-9 * (1.0 + cost)) << what;
}

// A tour of n sites on a circle around the start, then home (site 0): the
// optimum visits them in circular order.
Problem circleTour(int n) {
    std::vector<std::string> names;
    std::vector<std::array<double, 2>> xy;
    std::string text;
    for (int i = 0; i < n; ++i) {
        names.push_back(site(i));
        const double a = 2.0 * M_PI * i / n;
        xy.push_back({100.0 * std::cos(a), 100.0 * std::sin(a)});
        if (i > 0) text += (i > 1 ? " & " : "") + site(i);
    }
    text += " ; " + site(0);
    return Problem::fromCoordinates(names, {100.0, 0.0}, xy, text);
}

}  // namespace

TEST(LargeLocalSearch, RepairsLocalDamageToAnOptimalTour) {
    // Points in convex position: a tour without crossings is the circular
    // order. Reversed and moved runs scattered over the optimal tour are
    // undone by the candidate 2-opt and or-opt moves, each priced without a
    // verification (a reordering inside the tour's conjunction).
    const int n = 400;
    const Problem p = circleTour(n);
    InOrder c(p, n - 1);
    ASSERT_TRUE(c.ls.large());
    Rng rng(7);
    for (int trial = 0; trial < 10; ++trial) {
        std::vector<int> plan = c.best;
        for (int d = 0; d < 15; ++d) {
            const std::size_t a = rng.below(plan.size() - 12), len = 2 + rng.below(8);
            if (d % 2)
                std::reverse(plan.begin() + static_cast<std::ptrdiff_t>(a),
                             plan.begin() + static_cast<std::ptrdiff_t>(a + len));
            else
                std::rotate(plan.begin() + static_cast<std::ptrdiff_t>(a),
                            plan.begin() + static_cast<std::ptrdiff_t>(a + 1),
                            plan.begin() + static_cast<std::ptrdiff_t>(a + len));
        }
        const Verification v = c.ref.verify(plan);
        ASSERT_TRUE(v.valid);
        double cost = v.cost;
        ASSERT_GT(cost, c.optimum + 1.0);
        c.ls.improve(plan, cost, nullptr, c.best);
        expectVerified(c.ref, plan, cost);
        EXPECT_NEAR(cost, c.optimum, 1e-6 * c.optimum) << "trial " << trial;
    }
}

TEST(LargeLocalSearch, ATourFromARandomOrderComesCloseToTheOptimum) {
    // From a random order (every edge long), the queue-driven search must
    // still untangle the tour: within 10 % of the circle.
    const Problem p = circleTour(300);
    LocalSearch ls(p.mission(), p.costs());
    Verifier ref(p.mission(), p.costs());
    std::vector<int> plan;
    for (int i = 1; i < 300; ++i) plan.push_back(i);
    Rng rng(3);
    rng.shuffle(plan);
    plan.push_back(0);
    double cost = ref.verify(plan).cost;
    ls.improve(plan, cost);
    expectVerified(ref, plan, cost);
    EXPECT_LT(cost, 1.1 * 2.0 * M_PI * 100.0);
}

namespace {

// n sites on a circle of radius 100 (site i at angle 2 pi i / n, the start
// at site 0's place) where the robot can only drive anticlockwise: c(a, b)
// is the anticlockwise arc from a to b. The mission `tasks` tasks of
// consecutive sites (s1 .. s(n-1) split evenly), then home (site 0). A
// plan's cost is a lap per descent in its order plus a fixed part, so a
// reversal of two or more visits never pays and the order 1, ..., n - 1, 0
// (one lap) is the only optimum.
Problem directedCircle(int n, int tasks = 1) {
    std::vector<std::string> names;
    for (int i = 0; i < n; ++i) names.push_back(site(i));
    const double full = 2.0 * M_PI * 100.0;
    const auto arc = [&](int a, int b) {
        const int steps = ((b - a) % n + n) % n;
        return full * steps / n;
    };
    std::vector<double> start;
    std::vector<std::vector<double>> costs(static_cast<std::size_t>(n));
    for (int a = 0; a < n; ++a) {
        start.push_back(arc(0, a));
        for (int b = 0; b < n; ++b) costs[static_cast<std::size_t>(a)].push_back(arc(a, b));
    }
    std::string text;
    const int per = (n - 1 + tasks - 1) / tasks;
    for (int i = 1; i < n; ++i) {
        const bool first = (i - 1) % per == 0;
        text += (first ? (i > 1 ? " ; " : "") : " & ") + site(i);
    }
    text += " ; " + site(0);
    return Problem(names, start, costs, text);
}

}  // namespace

TEST(LargeLocalSearch, FindsASegmentExchangeThatNoTwoOptOrOrOptMoveImproves) {
    // On the directed circle, 0..9 30..49 10..29 50.. (two runs of 20 sites
    // exchanged: A C B D) has one descent, as has every plan a 2-opt move or
    // the move of a run of up to 3 visits leads to that does not add one:
    // none of those improves. The sequential 3-opt move that puts B back
    // before C (t1 = 10, t2 = 49, t3 = 50, t4 = 29, t5 = 30, t6 = 9) gives
    // the optimum, priced without a verification (a reordering inside the
    // conjunction's segment) and agreeing with the Verifier.
    const int n = 300;
    const Problem p = directedCircle(n);
    InOrder c(p, n - 1);
    ASSERT_TRUE(c.ls.large());
    const std::vector<int>& best = c.best;
    EXPECT_NEAR(c.optimum, 2.0 * M_PI * 100.0, 1e-6);
    std::vector<int> plan(best.begin(), best.begin() + 9);          // sites 1..9
    plan.insert(plan.end(), best.begin() + 29, best.begin() + 49);  // C: 30..49
    plan.insert(plan.end(), best.begin() + 9, best.begin() + 29);   // B: 10..29
    plan.insert(plan.end(), best.begin() + 49, best.end());         // D: 50.. and home
    const Verification v = c.ref.verify(plan);
    ASSERT_TRUE(v.valid);
    double cost = v.cost;
    EXPECT_NEAR(cost, 2.0 * c.optimum, 1e-6);
    EXPECT_TRUE(c.ls.improve(plan, cost));
    expectVerified(c.ref, plan, cost);
    EXPECT_EQ(plan, best);
}

TEST(LargeLocalSearch, FindsASequentialFiveOptMoveThatNoThreeOptMoveImproves) {
    // On the directed circle, the runs B = 20..39, C = 40..59, D = 60..79
    // and E = 80..99 in the order C E B D (one descent, E -> B) cannot be
    // sorted by moving one run of visits (sorting needs all four apart: no
    // two of them that follow each other here follow each other in the
    // optimum), and a 2-opt move or a cut inside a run adds a descent: the
    // plan is a local optimum of 2-opt, or-opt and 3-opt. The sequential
    // 5-opt move (Lin-Kernighan's search past depth 3) that removes the five
    // edges around the runs and adds A-B, B-C, C-D, D-E, E-F gives the
    // optimum.
    const int n = 300;
    const Problem p = directedCircle(n);
    InOrder c(p, n - 1);
    ASSERT_TRUE(c.ls.large());
    const std::vector<int>& best = c.best;
    const auto run = [&](int first) {
        return std::vector<int>(best.begin() + (first - 1), best.begin() + (first + 19));
    };
    std::vector<int> plan(best.begin(), best.begin() + 19);  // A: 1..19
    for (int first : {40, 80, 20, 60}) {
        const std::vector<int> r = run(first);
        plan.insert(plan.end(), r.begin(), r.end());
    }
    plan.insert(plan.end(), best.begin() + 99, best.end());  // F: 100.. and home
    ASSERT_EQ(plan.size(), best.size());
    const Verification v = c.ref.verify(plan);
    ASSERT_TRUE(v.valid);
    double cost = v.cost;
    EXPECT_NEAR(cost, 2.0 * c.optimum, 1e-6);
    EXPECT_TRUE(c.ls.improve(plan, cost));
    expectVerified(c.ref, plan, cost);
    EXPECT_EQ(plan, best);
}

TEST(LargeLocalSearch, ThreeOptMovesOutsideAConjunctionAreVerified) {
    // The same damage in three places, on a mission whose first task also
    // names a site it must not visit (s(n-1): not a conjunction of groups,
    // so no move is adopted unverified): each exchange is undone by a
    // verified move, from the start of the search or from a reference.
    const int n = 301;
    std::vector<std::string> names;
    for (int i = 0; i < n; ++i) names.push_back(site(i));
    const Problem circle = directedCircle(n);
    std::string text;
    for (int i = 1; i < n - 1; ++i) text += (i > 1 ? " & " : "") + site(i);
    text += " & !" + site(n - 1) + " ; " + site(0);
    std::vector<std::vector<double>> costs(static_cast<std::size_t>(n));
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) costs[static_cast<std::size_t>(a)].push_back(circle.costs().at(a, b));
    const Problem p(names, circle.costs().startCosts(), costs, text);
    InOrder c(p, n - 2);
    ASSERT_TRUE(c.ls.large());
    Rng rng(11);
    for (int trial = 0; trial < 6; ++trial) {
        std::vector<int> plan = c.best;
        for (std::size_t w = 0; w < 3; ++w) {
            // Exchange two adjacent runs of 4 to 20 visits in window w of
            // 99 visits.
            const std::size_t lb = 4 + rng.below(17), lc = 4 + rng.below(17);
            const std::size_t x = 99 * w + rng.below(99 - lb - lc);
            std::rotate(plan.begin() + static_cast<std::ptrdiff_t>(x),
                        plan.begin() + static_cast<std::ptrdiff_t>(x + lb),
                        plan.begin() + static_cast<std::ptrdiff_t>(x + lb + lc));
        }
        const Verification v = c.ref.verify(plan);
        ASSERT_TRUE(v.valid);
        double cost = v.cost;
        EXPECT_NEAR(cost, 4.0 * c.optimum, 1e-6 * c.optimum);
        const std::uint64_t before = c.ls.evaluations();
        if (trial % 2)
            c.ls.improve(plan, cost, nullptr, c.best);
        else
            c.ls.improve(plan, cost);
        EXPECT_GE(c.ls.evaluations(), before + 3);
        expectVerified(c.ref, plan, cost, "trial " + std::to_string(trial));
        EXPECT_EQ(plan, c.best) << "trial " << trial;
    }
}

TEST(LargeLocalSearch, ThreeOptOnAsymmetricCostsAgreesWithTheVerifier) {
    // Random asymmetric costs (each direction of a leg drawn on its own,
    // so a reversal changes a segment's cost): from random orders of tour
    // and staged missions (4 tasks: moves across them are verified) the
    // search's plans are valid and its costs the Verifier's.
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        const int n = LocalSearch::kLargeSites + 20;
        Rng rng(seed);
        std::vector<std::string> names;
        std::vector<std::array<double, 2>> xy;
        for (int i = 0; i < n; ++i) {
            names.push_back(site(i));
            xy.push_back({rng.uniform() * 100.0, rng.uniform() * 100.0});
        }
        std::vector<double> start;
        std::vector<std::vector<double>> costs(static_cast<std::size_t>(n));
        for (int a = 0; a < n; ++a) {
            start.push_back(std::hypot(xy[static_cast<std::size_t>(a)][0], xy[static_cast<std::size_t>(a)][1]));
            for (int b = 0; b < n; ++b) {
                const double d = std::hypot(xy[static_cast<std::size_t>(a)][0] - xy[static_cast<std::size_t>(b)][0],
                                            xy[static_cast<std::size_t>(a)][1] - xy[static_cast<std::size_t>(b)][1]);
                costs[static_cast<std::size_t>(a)].push_back(a == b ? 0.0 : d * (1.0 + rng.uniform()));
            }
        }
        std::string text;
        const int tasks = seed % 2 ? 1 : 4;
        const int per = (n - 1 + tasks - 1) / tasks;
        for (int i = 1; i < n; ++i) text += ((i - 1) % per == 0 ? (i > 1 ? " ; " : "") : " & ") + site(i);
        text += " ; " + site(0);
        const Problem p(names, start, costs, text);
        LocalSearch ls(p.mission(), p.costs());
        ASSERT_TRUE(ls.large());
        Verifier ref(p.mission(), p.costs());
        std::vector<int> plan;
        for (int i = 1; i < n; ++i) plan.push_back(i);
        // Shuffle inside each task's sites: the order of the tasks holds.
        for (int t = 0; t < tasks; ++t) {
            const std::size_t b = static_cast<std::size_t>(t * per),
                              e = std::min(static_cast<std::size_t>((t + 1) * per), plan.size());
            std::vector<int> part(plan.begin() + static_cast<std::ptrdiff_t>(b),
                                  plan.begin() + static_cast<std::ptrdiff_t>(e));
            rng.shuffle(part);
            std::copy(part.begin(), part.end(), plan.begin() + static_cast<std::ptrdiff_t>(b));
        }
        plan.push_back(0);
        Verification v = ref.verify(plan);
        ASSERT_TRUE(v.valid) << text;
        double cost = v.cost;
        const double before = cost;
        ls.improve(plan, cost);
        v = ref.verify(plan);
        ASSERT_TRUE(v.valid);
        EXPECT_EQ(v.length, plan.size());
        EXPECT_NEAR(v.cost, cost, 1e-9 * cost);
        EXPECT_LT(cost, 0.5 * before);
    }
}

TEST(PlanSearch, FindsTheProvenOptimumOnSmallMissions) {
    // Euclidean costs: every mission. Strongly non-metric random costs (where
    // optima chain detours through several sites): most of them.
    int hits[2] = {0, 0}, runs[2] = {0, 0};
    std::string misses;
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
        const bool metric = seed % 2 == 1;
        const Problem p = randomMission(5 + static_cast<int>(seed % 10), 100 + seed, metric);
        const Result exact = ExactSolver(p, ExactParams{}).solve();
        ASSERT_TRUE(exact.optimal) << p.missionText();
        const Result r = GeneticAlgorithm(p, GaParams::defaults()).run(MaxGenerations(100), seed);
        ASSERT_TRUE(r.valid) << p.missionText();
        EXPECT_GE(r.cost, exact.cost - 1e-9);
        const Verification v = Verifier(p.mission(), p.costs()).verify(r.plan);
        EXPECT_TRUE(v.valid);
        EXPECT_NEAR(v.cost, r.cost, 1e-9);
        const bool hit = r.cost <= exact.cost + 1e-9;
        hits[metric] += hit;
        ++runs[metric];
        if (!hit) {
            misses +=
                "\n  " + p.missionText() + ": " + std::to_string(r.cost) + " vs " + std::to_string(exact.cost) + " [";
            for (int x : exact.plan) misses += " " + p.sites()[static_cast<std::size_t>(x)];
            misses += " ] got [";
            for (int x : r.plan) misses += " " + p.sites()[static_cast<std::size_t>(x)];
            misses += " ]";
        }
    }
    EXPECT_EQ(hits[1], runs[1]) << misses;
    EXPECT_GE(hits[0], runs[0] * 3 / 4) << misses;
}

TEST(PlanSearch, ThreadsGiveTheSamePlanForTheSameSeedAndCount) {
    const Problem p = randomMission(35, 7);
    GaParams params = GaParams::defaults();
    params.threads = 3;
    params.migrationInterval = 2;
    const Result a = GeneticAlgorithm(p, params).run(MaxGenerations(8), 5);
    const Result b = GeneticAlgorithm(p, params).run(MaxGenerations(8), 5);
    ASSERT_TRUE(a.valid);
    EXPECT_EQ(a.plan, b.plan);
    EXPECT_EQ(a.evaluations, b.evaluations);
    ASSERT_EQ(a.history.size(), b.history.size());
    for (std::size_t i = 0; i < a.history.size(); ++i) {
        EXPECT_EQ(a.history[i].bestCost, b.history[i].bestCost);
        EXPECT_EQ(a.history[i].evaluations, b.history[i].evaluations);
    }
    // Island 0 uses the master seed; the others get their own.
    EXPECT_EQ(Islands::islandSeed(5, 0), 5u);
    EXPECT_NE(Islands::islandSeed(5, 1), Islands::islandSeed(5, 2));
    EXPECT_NE(Islands::islandSeed(5, 1), 5u);
}

TEST(PlanSearch, FixedGenomeLengthSelectsTheGenomeGa) {
    // A one-gene genome can never do "a ; b & c" (x, xx, xxx): the genome GA
    // runs, not the plan search (which would find a b c).
    const Problem p({"a", "b", "c"}, {1, 1, 1}, {{0, 1, 1}, {1, 0, 1}, {1, 1, 0}}, "a ; b & c");
    GaParams params = GaParams::defaults();
    params.genomeLength = 1;
    EXPECT_FALSE(GeneticAlgorithm(p, params).run(MaxGenerations(5), 1).valid);
    params.genomeLength = 0;
    const Result r = GeneticAlgorithm(p, params).run(MaxGenerations(5), 1);
    EXPECT_TRUE(r.valid);
    EXPECT_DOUBLE_EQ(r.cost, 3.0);
}

TEST(GaParams, ThreadsAndPlanSearchFields) {
    EXPECT_TRUE(GaParams::defaults().planSearch);
    EXPECT_FALSE(GaParams::paper().planSearch);
    EXPECT_EQ(GaParams::defaults().threads, 1);
    GaParams p = GaParams::defaults();
    p.threads = 0;
    try {
        p.validate();
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "threads");
    }
}

TEST(LargeLocalSearch, MovesAGroupsVisitToAnotherMemberElsewhere) {
    // 298 sites on a circle of radius 100, visited in order, and a group of
    // two: s298 inside the circle between s10 and s11 (visited there, a
    // detour of about 40), s299 on the circle between s100 and s101. Neither
    // putting s299 where s298 is, nor moving s298 next to s100, nor any
    // reordering is cheaper; taking s298 out and putting s299 in between s100
    // and s101 is (GLNS's reinsertion of a cluster with another node).
    const int onCircle = 298, n = onCircle + 2;
    const auto at = [&](double r, double k) {
        const double a = 2.0 * M_PI * k / onCircle;
        return std::array<double, 2>{r * std::cos(a), r * std::sin(a)};
    };
    std::vector<std::array<double, 2>> xy;
    for (int k = 0; k < onCircle; ++k) xy.push_back(at(100.0, k));
    xy.push_back(at(80.0, 10.5));
    xy.push_back(at(100.0, 100.5));
    const std::array<double, 2> home = at(100.0, -0.5);
    const auto dist = [](const std::array<double, 2>& u, const std::array<double, 2>& v) {
        return std::hypot(u[0] - v[0], u[1] - v[1]);
    };
    std::vector<std::string> names;
    std::vector<double> start;
    std::vector<std::vector<double>> costs(static_cast<std::size_t>(n));
    std::string text;
    for (int a = 0; a < n; ++a) {
        names.push_back(site(a));
        start.push_back(dist(home, xy[static_cast<std::size_t>(a)]));
        for (int b = 0; b < n; ++b)
            costs[static_cast<std::size_t>(a)].push_back(
                dist(xy[static_cast<std::size_t>(a)], xy[static_cast<std::size_t>(b)]));
        if (a < onCircle) text += site(a) + " & ";
    }
    text += "(s298 | s299)";
    const Problem p(names, start, costs, text, {});
    LocalSearch ls(p.mission(), p.costs());
    ASSERT_TRUE(ls.large());
    Verifier ref(p.mission(), p.costs());
    std::vector<int> plan, best;
    for (int k = 0; k < onCircle; ++k) {
        plan.push_back(k);
        best.push_back(k);
        if (k == 10) plan.push_back(298);
        if (k == 100) best.push_back(299);
    }
    Verification v = ref.verify(plan);
    ASSERT_TRUE(v.valid);
    double cost = v.cost;
    const double optimum = ref.verify(best).cost;
    ASSERT_GT(cost, optimum + 30.0);
    EXPECT_TRUE(ls.improve(plan, cost));
    expectVerified(ref, plan, cost);
    EXPECT_EQ(plan, best);
}
