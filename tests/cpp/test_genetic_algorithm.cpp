// The genetic algorithm: each operator on its own (GaOperators.h), then whole
// runs (determinism, optimum on a small problem, graded vs plain fitness,
// stopping and the progress callback). Operator tests build missions from
// postfix programs directly; run tests go through Problem and the compiler.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <thread>

#include "common/Error.h"
#include "common/Limits.h"
#include "mission/Verifier.h"
#include "mission_support.h"
#include "problem/Problem.h"
#include "solve/GaOperators.h"
#include "solve/GeneticAlgorithm.h"
#include "solve/Rng.h"
#include "solve/StoppingCriterion.h"

using namespace missionplan;
using namespace missionplan::test_support;

namespace {

// A single-site task per site in `order`: s_order[0] ; s_order[1] ; ...
Mission sequence(const std::vector<int>& order, int numSites) {
    std::vector<Task> tasks;
    for (int s : order) tasks.emplace_back(std::vector<Instr>{atom(0)}, std::vector<int>{s}, "s" + std::to_string(s));
    return Mission(std::move(tasks), {}, names(numSites));
}

// Random Euclidean problem: n sites in a 100 x 100 square, start at the
// centre, and a mission of `tasks` tasks over all sites (each task an AND or
// an OR of 1-3 sites, each site used once).
Problem randomProblem(int n, int tasks, std::uint64_t seed) {
    Rng rng(seed);
    std::vector<std::array<double, 2>> xy;
    for (int i = 0; i < n; ++i) xy.push_back({rng.uniform() * 100.0, rng.uniform() * 100.0});
    std::vector<int> sites(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) sites[static_cast<std::size_t>(i)] = i;
    rng.shuffle(sites);
    std::string text;
    std::size_t next = 0;
    for (int t = 0; t < tasks && next < sites.size(); ++t) {
        const std::size_t left = sites.size() - next;
        std::size_t k = t + 1 == tasks ? left : std::min<std::size_t>(left, 1 + rng.below(3));
        const char* op = rng.uniform() < 0.5 ? " & " : " | ";
        if (!text.empty()) text += " ; ";
        for (std::size_t q = 0; q < k; ++q) text += (q ? op : "") + ("s" + std::to_string(sites[next++]));
    }
    return Problem::fromCoordinates(names(n), {50.0, 50.0}, xy, text);
}

Result runGa(const Problem& p, GaParams params, const StoppingCriterion& stop, std::uint64_t seed,
             const ProgressCallback& cb = {}) {
    return GeneticAlgorithm(p, params).run(stop, seed, cb);
}

}  // namespace

// ---------------------------------------------------------------------------
// Operators

TEST(GaOperators, SusPicksProportionallyToWeights) {
    // With integral expected counts, SUS picks each index exactly that often.
    Rng rng(3);
    std::vector<int> picked;
    const std::vector<double> w{1, 2, 3, 4};
    for (int trial = 0; trial < 50; ++trial) {
        stochasticUniversalSampling(w, 10, rng, picked);
        ASSERT_EQ(picked.size(), 10u);
        std::vector<int> count(4, 0);
        for (int i : picked) ++count[static_cast<std::size_t>(i)];
        EXPECT_EQ(count, (std::vector<int>{1, 2, 3, 4}));
        EXPECT_TRUE(std::is_sorted(picked.begin(), picked.end()));
    }
    // Otherwise floor or ceil of the expected count, and right on average.
    const std::vector<double> v{0.5, 3.0, 0.0, 1.5};
    std::vector<double> total(4, 0.0);
    const int trials = 20000;
    for (int trial = 0; trial < trials; ++trial) {
        stochasticUniversalSampling(v, 3, rng, picked);
        std::vector<int> count(4, 0);
        for (int i : picked) ++count[static_cast<std::size_t>(i)];
        for (std::size_t i = 0; i < 4; ++i) {
            const double expected = 3.0 * v[i] / 5.0;
            EXPECT_GE(count[i], std::floor(expected));
            EXPECT_LE(count[i], std::ceil(expected));
            total[i] += count[i];
        }
    }
    for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(total[i] / trials, 3.0 * v[i] / 5.0, 0.02);
}

TEST(GaOperators, RankWeightsFollowTheOrderAndShareTies) {
    GaFitness valid5{true, 2, 5.0, 1, 3}, valid3{true, 2, 3.0, 1, 2};
    GaFitness inv1{false, 1, 2.0, 3, 1}, inv0{false, 0, 0.0, 1, 0}, inv1b{false, 1, 9.0, 3, 1};
    const std::vector<GaFitness> pop{inv0, valid5, inv1, valid3, inv1b};
    std::vector<double> w;
    std::vector<int> order;
    rankWeights(pop, true, w, order);
    EXPECT_EQ(order, (std::vector<int>{3, 1, 2, 4, 0}));
    EXPECT_EQ(w, (std::vector<double>{1, 4, 3, 5, 2}));
    // Plain infinity: the three invalid ones tie and share (3 + 2 + 1) / 3.
    rankWeights(pop, false, w, order);
    EXPECT_EQ(order, (std::vector<int>{3, 1, 0, 2, 4}));
    EXPECT_EQ(w, (std::vector<double>{2, 4, 2, 5, 2}));
}

TEST(GaOperators, FitnessOrderGradedAndPlain) {
    GaFitness valid{true, 3, 100.0, 1, 4}, cheapValid{true, 3, 1.0, 2, 4};
    GaFitness moreTasks{false, 2, 50.0, 3, 2}, fewer{false, 1, 1.0, 3, 1}, fewerDearer{false, 1, 7.0, 3, 1};
    for (bool graded : {true, false}) {
        EXPECT_TRUE(fitterThan(valid, moreTasks, graded));
        EXPECT_FALSE(fitterThan(moreTasks, valid, graded));
        EXPECT_TRUE(fitterThan(cheapValid, valid, graded));
        EXPECT_FALSE(fitterThan(valid, valid, graded));
    }
    EXPECT_TRUE(fitterThan(moreTasks, fewer, true));
    EXPECT_TRUE(fitterThan(fewer, fewerDearer, true));
    EXPECT_FALSE(fitterThan(moreTasks, fewer, false));
    EXPECT_FALSE(fitterThan(fewer, moreTasks, false));
    EXPECT_FALSE(fitterThan(fewer, fewerDearer, false));
}

TEST(GaOperators, CrossoverAtTheMiddle) {
    const std::vector<int> a{0, 1, 2, 3, 4}, b{5, 6, 7, 8, 9};
    std::vector<int> ca(5), cb(5);
    crossoverMiddle(a.data(), b.data(), 5, ca.data(), cb.data());
    EXPECT_EQ(ca, (std::vector<int>{0, 1, 7, 8, 9}));
    EXPECT_EQ(cb, (std::vector<int>{5, 6, 2, 3, 4}));
    const std::vector<int> c{1, 2, 3, 4}, d{5, 6, 7, 8};
    std::vector<int> cc(4), cd(4);
    crossoverMiddle(c.data(), d.data(), 4, cc.data(), cd.data());
    EXPECT_EQ(cc, (std::vector<int>{1, 2, 7, 8}));
    EXPECT_EQ(cd, (std::vector<int>{5, 6, 3, 4}));
}

TEST(GaOperators, SwapExchangesTwoDistinctPositions) {
    Rng rng(5);
    std::map<std::pair<int, int>, int> pairs;
    for (int trial = 0; trial < 2000; ++trial) {
        std::vector<int> g{0, 1, 2, 3, 4, 5};
        swapMutation(g.data(), g.size(), rng);
        std::vector<int> diff;
        for (int i = 0; i < 6; ++i)
            if (g[static_cast<std::size_t>(i)] != i) diff.push_back(i);
        ASSERT_EQ(diff.size(), 2u);
        EXPECT_EQ(g[static_cast<std::size_t>(diff[0])], diff[1]);
        EXPECT_EQ(g[static_cast<std::size_t>(diff[1])], diff[0]);
        ++pairs[{diff[0], diff[1]}];
    }
    EXPECT_EQ(pairs.size(), 15u);  // every pair can occur
    std::vector<int> one{7};
    swapMutation(one.data(), 1, rng);
    EXPECT_EQ(one, std::vector<int>{7});
}

TEST(GaOperators, ReplaceStaysWithinTheAlphabet) {
    Rng rng(6);
    const std::vector<int> alphabet{2, 5, 7, 11};
    std::map<int, int> values;
    for (int trial = 0; trial < 4000; ++trial) {
        std::vector<int> g{2, 5, 7, 11, 2};
        const std::vector<int> before = g;
        replaceMutation(g.data(), g.size(), alphabet, rng);
        int changed = 0;
        for (std::size_t i = 0; i < g.size(); ++i)
            if (g[i] != before[i]) {
                ++changed;
                EXPECT_NE(std::find(alphabet.begin(), alphabet.end(), g[i]), alphabet.end());
                if (i == 0) ++values[g[i]];
            }
        EXPECT_EQ(changed, 1);  // always a different site
    }
    // Position 0 held site 2: the other three are equally likely.
    EXPECT_EQ(values.size(), 3u);
    for (const auto& [site, n] : values) EXPECT_NEAR(n / 800.0, 1.0 / 3.0, 0.1) << site;
    std::vector<int> g{4, 4};
    replaceMutation(g.data(), 2, {4}, rng);  // one-site alphabet: nothing else to pick
    EXPECT_EQ(g, (std::vector<int>{4, 4}));
}

TEST(GaOperators, InitialPopulationHalfShufflesHalfRandom) {
    const std::vector<int> alphabet{1, 3, 4, 8, 9, 12};
    Rng rng(7);
    std::vector<int> pop;
    for (std::size_t len : {6u, 4u, 10u}) {
        initialPopulation(9, len, alphabet, rng, pop);
        ASSERT_EQ(pop.size(), 9 * len);
        bool someRepeat = false;
        for (std::size_t p = 0; p < 9; ++p) {
            std::vector<int> g(pop.begin() + static_cast<long>(p * len),
                               pop.begin() + static_cast<long>((p + 1) * len));
            for (int x : g) EXPECT_NE(std::find(alphabet.begin(), alphabet.end(), x), alphabet.end());
            std::vector<int> head(g.begin(), g.begin() + static_cast<long>(std::min(len, alphabet.size())));
            std::sort(head.begin(), head.end());
            const bool distinct = std::adjacent_find(head.begin(), head.end()) == head.end();
            if (p < 5) {
                // Shuffles: no repeated site among the first |alphabet| genes;
                // a full-length one is a permutation of the alphabet.
                EXPECT_TRUE(distinct) << "genome " << p;
                if (len == alphabet.size()) {
                    EXPECT_EQ(head, alphabet);
                }
            } else if (!distinct) {
                someRepeat = true;
            }
        }
        if (len == 6) {
            EXPECT_TRUE(someRepeat);  // 4 random genomes of 6 from 6 sites: repeats (seeded)
        }
    }
}

TEST(GaOperators, DecodingRepeatsTheGenome) {
    // Mission s0 ; s1 ; s0 ; s1: the genome [s0, s1] is valid only repeated twice.
    Mission m = sequence({0, 1, 0, 1}, 3);
    CostMatrix c = lineCosts(3);
    Verifier v(m, c);
    Verification scratch;
    const std::vector<int> g{0, 1};
    GaFitness f = evaluateGenome(v, g.data(), 2, 3, scratch);
    EXPECT_TRUE(f.valid);
    EXPECT_EQ(f.repeats, 2);
    EXPECT_EQ(f.length, 4u);
    EXPECT_DOUBLE_EQ(f.cost, 1.0 + 1.5 + 1.5 + 1.5);
    std::vector<int> plan;
    decodedPlan(g.data(), 2, f, plan);
    EXPECT_EQ(plan, (std::vector<int>{0, 1, 0, 1}));

    GaFitness once = evaluateGenome(v, g.data(), 2, 1, scratch);
    EXPECT_FALSE(once.valid);
    EXPECT_EQ(once.tasksCompleted, 2);
    EXPECT_DOUBLE_EQ(once.cost, 2.5);

    // Six single-site tasks over a genome of two: three copies are needed,
    // and the plan is trimmed after the last task.
    Mission m6 = sequence({0, 1, 0, 1, 0, 1}, 3);
    Verifier v6(m6, c);
    const std::vector<int> g3{0, 1, 2};
    f = evaluateGenome(v6, g3.data(), 3, 3, scratch);
    EXPECT_TRUE(f.valid);
    EXPECT_EQ(f.repeats, 3);
    EXPECT_EQ(f.length, 8u);
    decodedPlan(g3.data(), 3, f, plan);
    EXPECT_EQ(plan, (std::vector<int>{0, 1, 2, 0, 1, 2, 0, 1}));
}

TEST(GaOperators, EarlyStopInDecodingMatchesTheLargestRepeatCount) {
    // Invalid genomes: the fitness equals the verification at 3 repeats,
    // whatever shortcut evaluateGenome takes.
    const int n = 5;
    std::vector<Task> tasks;
    tasks.emplace_back(std::vector<Instr>{atom(0), atom(1), OR}, std::vector<int>{0, 1}, "s0 | s1");
    tasks.emplace_back(std::vector<Instr>{atom(0), NOT}, std::vector<int>{3}, "!s3");
    tasks.emplace_back(std::vector<Instr>{atom(0), atom(1), AND}, std::vector<int>{2, 0}, "s2 & s0");
    tasks.emplace_back(std::vector<Instr>{atom(0), atom(1), NOT, AND}, std::vector<int>{1, 2}, "s1 & !s2");
    tasks.emplace_back(std::vector<Instr>{atom(0)}, std::vector<int>{0}, "s0");
    Mission m(std::move(tasks), {4}, names(n));
    CostMatrix c = lineCosts(n);
    Verifier v(m, c);
    Verification scratch;
    Rng rng(11);
    int valid = 0, invalid = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        std::vector<int> g(1 + rng.below(4));
        for (int& x : g) x = rng.index(n);
        const GaFitness f = evaluateGenome(v, g.data(), g.size(), 3, scratch);
        int firstValid = 0;
        for (int r = 1; r <= 3 && !firstValid; ++r)
            if (v.verify(g.data(), g.size(), scratch, r, false), scratch.valid) firstValid = r;
        if (firstValid) {
            ++valid;
            v.verify(g.data(), g.size(), scratch, firstValid, false);
            EXPECT_TRUE(f.valid);
            EXPECT_EQ(f.repeats, firstValid);
            EXPECT_DOUBLE_EQ(f.cost, scratch.cost);
        } else {
            ++invalid;
            v.verify(g.data(), g.size(), scratch, 3, false);
            EXPECT_FALSE(f.valid);
            EXPECT_EQ(f.tasksCompleted, scratch.tasksCompleted);
            EXPECT_DOUBLE_EQ(f.cost, scratch.cost);
            EXPECT_EQ(f.length, scratch.length);
        }
    }
    EXPECT_GT(valid, 50);
    EXPECT_GT(invalid, 50);
}

TEST(GaOperators, PostProcessingRemovesDetoursAndReorders) {
    // One task s0 & s1 & s2 on the line costs: the best plan is s0 s1 s2 (cost 4).
    const int n = 5;
    Mission m({Task({atom(0), atom(1), AND, atom(2), AND}, {0, 1, 2}, "s0 & s1 & s2")}, {}, names(n));
    CostMatrix c = lineCosts(n);
    Verifier v(m, c);
    std::vector<int> plan{2, 4, 0, 1, 0};
    Verification start = v.verify(plan);
    ASSERT_TRUE(start.valid);
    plan.resize(start.length);
    double cost = start.cost;
    const std::size_t evals = postProcessPlan(v, {0, 1, 2}, plan, cost);
    EXPECT_GT(evals, 0u);
    EXPECT_EQ(plan, (std::vector<int>{0, 1, 2}));
    EXPECT_DOUBLE_EQ(cost, 4.0);
    // A plan no move improves is left alone.
    postProcessPlan(v, {0, 1, 2}, plan, cost);
    EXPECT_EQ(plan, (std::vector<int>{0, 1, 2}));
}

TEST(GaOperators, PostProcessingKeepsPlansValid) {
    // s2 ; s0 ; s2: the middle visit cannot be deleted even though it costs.
    Mission m = sequence({2, 0, 2}, 3);
    CostMatrix c = lineCosts(3);
    Verifier v(m, c);
    std::vector<int> plan{1, 2, 1, 0, 2};
    Verification start = v.verify(plan);
    ASSERT_TRUE(start.valid);
    double cost = start.cost;
    postProcessPlan(v, {0, 1, 2}, plan, cost);
    EXPECT_EQ(plan, (std::vector<int>{2, 0, 2}));
    EXPECT_DOUBLE_EQ(cost, 3.0 + 2.5 + 2.5);
    EXPECT_TRUE(v.verify(plan).valid);
}

TEST(GaOperators, PostProcessingDropsVisitsThatCostNothing) {
    // s0 ; s1 with the plan s0 s0 s1: the repeated s0 costs 0 (c(a, a) = 0)
    // and does nothing, so no move lowers the cost, yet it must go.
    Mission m = sequence({0, 1}, 3);
    CostMatrix c = lineCosts(3);
    Verifier v(m, c);
    std::vector<int> plan{0, 0, 1};
    Verification start = v.verify(plan);
    ASSERT_TRUE(start.valid);
    double cost = start.cost;
    postProcessPlan(v, {0, 1, 2}, plan, cost);
    EXPECT_EQ(plan, (std::vector<int>{0, 1}));
    EXPECT_DOUBLE_EQ(cost, start.cost);
}

// ---------------------------------------------------------------------------
// Parameters and presets

TEST(GaParams, PresetsAndValidation) {
    const GaParams paper = GaParams::paper();
    EXPECT_EQ(paper.populationSize, 150);
    EXPECT_FALSE(paper.gradedFitness);
    EXPECT_EQ(paper.eliteCount, 1);
    EXPECT_GT(paper.localSearchIterations, 0);
    EXPECT_TRUE(paper.postProcess);
    EXPECT_EQ(paper.maxRepeats, 3);
    EXPECT_EQ(GaParams::presetGenerations("paper"), 100);
    EXPECT_TRUE(GaParams::defaults().gradedFitness);
    EXPECT_GT(GaParams::presetGenerations("default"), 0);
    EXPECT_NO_THROW(paper.validate());
    EXPECT_NO_THROW(GaParams::defaults().validate());
    try {
        GaParams::presetGenerations("fast");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "preset");
    }
    auto fieldOf = [](const std::function<void(GaParams&)>& change) {
        GaParams p = GaParams::defaults();
        change(p);
        try {
            p.validate();
        } catch (const InputError& e) {
            return e.field();
        }
        return std::string("(accepted)");
    };
    EXPECT_EQ(fieldOf([](GaParams& p) { p.populationSize = 0; }), "population_size");
    EXPECT_EQ(fieldOf([](GaParams& p) { p.genomeLength = -1; }), "genome_length");
    EXPECT_EQ(fieldOf([](GaParams& p) { p.crossoverRate = 1.5; }), "crossover_rate");
    EXPECT_EQ(fieldOf([](GaParams& p) { p.swapMutationRate = -0.1; }), "swap_mutation_rate");
    EXPECT_EQ(fieldOf([](GaParams& p) { p.replaceMutationRate = std::nan(""); }), "replace_mutation_rate");
    EXPECT_EQ(fieldOf([](GaParams& p) { p.eliteCount = p.populationSize; }), "elite_count");
    EXPECT_EQ(fieldOf([](GaParams& p) { p.eliteCount = -1; }), "elite_count");
    EXPECT_EQ(fieldOf([](GaParams& p) { p.localSearchIterations = -1; }), "local_search_iterations");
    EXPECT_EQ(fieldOf([](GaParams& p) { p.maxRepeats = 0; }), "max_repeats");
    EXPECT_EQ(fieldOf([](GaParams& p) { p.maxRepeats = 4; }), "max_repeats");
    EXPECT_EQ(fieldOf([](GaParams& p) { p.eliteCount = 0; }), "(accepted)");
}

// ---------------------------------------------------------------------------
// Whole runs

namespace {

// On a line: S and H at 0, A at 4, B at -2, C at 5, D at 9.
// Mission (A | B) & !D ; C & D ; H. A valid plan visits A or B, then C and D
// in some order, then H, and with Euclidean costs extra visits only add cost:
// A C D H = 4 + 1 + 4 + 9 = 18, A D C H = 4 + 5 + 4 + 5 = 18,
// B C D H = 2 + 7 + 4 + 9 = 22, B D C H = 2 + 11 + 4 + 5 = 22. Optimum 18.
Problem handProblem() {
    return Problem::fromCoordinates({"H", "A", "B", "C", "D"}, {0.0, 0.0},
                                    {{0.0, 0.0}, {4.0, 0.0}, {-2.0, 0.0}, {5.0, 0.0}, {9.0, 0.0}},
                                    "(A | B) & !D ; C & D ; H");
}

}  // namespace

TEST(GeneticAlgorithm, ReachesTheHandComputedOptimum) {
    const Problem p = handProblem();
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        for (const GaParams& params : {GaParams::defaults(), GaParams::paper()}) {
            const Result r = runGa(p, params, MaxGenerations(30), seed);
            ASSERT_TRUE(r.valid) << "seed " << seed;
            EXPECT_NEAR(r.cost, 18.0, 1e-9) << "seed " << seed;
            EXPECT_EQ(r.solver, "ga");
            EXPECT_FALSE(r.optimal);
            EXPECT_EQ(r.seed, seed);
            EXPECT_EQ(r.tasksCompleted, 3);
            EXPECT_EQ(r.generations, 30);
            EXPECT_EQ(r.history.size(), 30u);
            // The reported plan is trimmed and really costs what is reported.
            Verifier v(p.mission(), p.costs());
            const Verification check = v.verify(r.plan);
            EXPECT_TRUE(check.valid);
            EXPECT_EQ(check.length, r.plan.size());
            EXPECT_NEAR(check.cost, r.cost, 1e-9);
        }
    }
}

TEST(GeneticAlgorithm, PopulationOfOneIsLocalSearchAlone) {
    // No selection, crossover or plain mutation: each generation is the
    // memetic step alone on the one genome, localSearchIterations evaluations.
    const Problem p = handProblem();
    GaParams paper = GaParams::paper();
    paper.populationSize = 1;
    paper.validate();
    int optimal = 0;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        const Result r = runGa(p, paper, MaxGenerations(40), seed);
        ASSERT_EQ(r.history.size(), 40u);
        for (std::size_t g = 0; g < r.history.size(); ++g) {
            EXPECT_EQ(r.history[g].evaluations, 1u + (g + 1) * static_cast<std::uint64_t>(paper.localSearchIterations));
            EXPECT_LE(r.history[g].validCount, 1);
            if (g > 0) {
                EXPECT_LE(r.history[g].bestCost, r.history[g - 1].bestCost);
            }
        }
        if (r.valid && std::abs(r.cost - 18.0) < 1e-9) ++optimal;
    }
    EXPECT_GE(optimal, 5);
    // The default preset's plan search with one plan: iterated local search.
    GaParams def = GaParams::defaults();
    def.populationSize = 1;
    const Result d = runGa(p, def, MaxGenerations(20), 1);
    EXPECT_TRUE(d.valid);
    EXPECT_NEAR(d.cost, 18.0, 1e-9);
}

TEST(GeneticAlgorithm, SameSeedSamePlan) {
    const Problem p = randomProblem(40, 15, 21);
    GaParams params = GaParams::defaults();
    const Result a = runGa(p, params, MaxGenerations(40), 7);
    const Result b = runGa(p, params, MaxGenerations(40), 7);
    EXPECT_EQ(a.plan, b.plan);
    EXPECT_EQ(a.cost, b.cost);
    EXPECT_EQ(a.evaluations, b.evaluations);
    ASSERT_EQ(a.history.size(), b.history.size());
    for (std::size_t i = 0; i < a.history.size(); ++i) {
        EXPECT_EQ(a.history[i].bestCost, b.history[i].bestCost);
        EXPECT_EQ(a.history[i].validCount, b.history[i].validCount);
        EXPECT_EQ(a.history[i].evaluations, b.history[i].evaluations);
    }
    // Also with the paper's preset and a stop by evaluations.
    const Result c = runGa(p, GaParams::paper(), MaxEvaluations(3000), 3);
    const Result d = runGa(p, GaParams::paper(), MaxEvaluations(3000), 3);
    EXPECT_EQ(c.plan, d.plan);
    EXPECT_EQ(c.evaluations, d.evaluations);
}

TEST(GeneticAlgorithm, DifferentSeedsGenerallyDiffer) {
    // The genome GA (the default preset's plan search tends to agree on one
    // optimal plan, whatever the seed).
    const Problem p = randomProblem(60, 25, 5);
    GaParams params = GaParams::paper();
    params.postProcess = false;
    std::vector<std::vector<int>> plans;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) plans.push_back(runGa(p, params, MaxGenerations(10), seed).plan);
    std::sort(plans.begin(), plans.end());
    EXPECT_GE(std::unique(plans.begin(), plans.end()) - plans.begin(), 3);
}

TEST(GeneticAlgorithm, RunsInParallelThreadsLikeSequentially) {
    const Problem p = randomProblem(30, 12, 8);
    const GaParams params = GaParams::defaults();
    const MaxGenerations stop(25);
    Result seq[4], par[4];
    for (int i = 0; i < 4; ++i) seq[i] = runGa(p, params, stop, static_cast<std::uint64_t>(i + 1));
    std::vector<std::thread> threads;
    for (int i = 0; i < 4; ++i)
        threads.emplace_back([&, i] { par[i] = runGa(p, params, stop, static_cast<std::uint64_t>(i + 1)); });
    for (auto& t : threads) t.join();
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(seq[i].plan, par[i].plan);
        EXPECT_EQ(seq[i].evaluations, par[i].evaluations);
    }
}

TEST(GeneticAlgorithm, GradedFitnessClimbsWherePlainInfinityIsBlind) {
    // Same budget, same everything but the order of invalid genomes, on
    // missions of 15 tasks over 40 sites where valid plans are rare: the
    // graded order completes far more tasks.
    GaParams graded = GaParams::paper();
    graded.gradedFitness = true;
    GaParams plain = GaParams::paper();
    int gradedValid = 0, plainValid = 0, gradedTasks = 0, plainTasks = 0;
    const int runs = 8;
    for (std::uint64_t seed = 1; seed <= runs; ++seed) {
        const Problem p = randomProblem(40, 15, 1000 + seed);
        const Result g = runGa(p, graded, MaxGenerations(60), seed);
        const Result q = runGa(p, plain, MaxGenerations(60), seed);
        gradedValid += g.valid;
        plainValid += q.valid;
        gradedTasks += g.tasksCompleted;
        plainTasks += q.tasksCompleted;
        // The graded best never loses tasks from one generation to the next.
        for (std::size_t i = 1; i < g.history.size(); ++i)
            EXPECT_GE(g.history[i].bestTasksCompleted, g.history[i - 1].bestTasksCompleted);
    }
    EXPECT_GE(gradedValid, plainValid);
    EXPECT_GE(gradedTasks, plainTasks + 2 * runs);  // at least 2 more tasks per run on average
}

TEST(GeneticAlgorithm, CallbackStopReturnsTheBestSoFar) {
    const Problem p = randomProblem(30, 12, 2);
    std::vector<Progress> seen;
    const Result r = runGa(p, GaParams::defaults(), MaxGenerations(1000), 1, [&](const Progress& pr) {
        seen.push_back(pr);
        return pr.generation < 4;
    });
    EXPECT_TRUE(r.interrupted);
    EXPECT_EQ(r.stopReason, "interrupted");
    EXPECT_EQ(r.generations, 4);
    ASSERT_EQ(seen.size(), 4u);
    ASSERT_EQ(r.history.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(seen[i].generation, static_cast<int>(i + 1));
        EXPECT_EQ(r.history[i].bestCost, seen[i].bestCost);
        if (i > 0) {
            EXPECT_LE(seen[i].bestCost, seen[i - 1].bestCost);
            EXPECT_GE(seen[i].evaluations, seen[i - 1].evaluations);
        }
        EXPECT_GE(seen[i].validCount, 0);
        EXPECT_LE(seen[i].validCount, GaParams::defaults().populationSize);
    }
    if (r.valid) {
        EXPECT_LE(r.cost, seen.back().bestCost);  // post-processing only improves
    }
    EXPECT_EQ(r.valid, std::isfinite(seen.back().bestCost));
}

TEST(GeneticAlgorithm, StoppingCriteriaAreHonoured) {
    const Problem p = randomProblem(20, 8, 9);
    const GaParams params = GaParams::defaults();

    const Result gens = runGa(p, params, MaxGenerations(7), 1);
    EXPECT_EQ(gens.generations, 7);
    EXPECT_EQ(gens.stopReason, "7 generations");
    EXPECT_FALSE(gens.interrupted);

    const Result none = runGa(p, params, MaxGenerations(0), 1);
    EXPECT_EQ(none.generations, 0);
    EXPECT_TRUE(none.history.empty());

    // The plan search spends many evaluations on its initial population:
    // the limit is set one past the count after the first generation.
    const std::uint64_t limit = gens.history.front().evaluations + 1;
    const Result evals = runGa(p, params, MaxEvaluations(limit), 1);
    EXPECT_EQ(evals.stopReason, std::to_string(limit) + " evaluations");
    ASSERT_GE(evals.history.size(), 2u);
    EXPECT_GE(evals.history.back().evaluations, limit);
    EXPECT_LT(evals.history[evals.history.size() - 2].evaluations, limit);
    const Result paperEvals = runGa(p, GaParams::paper(), MaxEvaluations(1000), 1);
    EXPECT_EQ(paperEvals.stopReason, "1000 evaluations");
    ASSERT_GE(paperEvals.history.size(), 2u);
    EXPECT_GE(paperEvals.history.back().evaluations, 1000u);
    EXPECT_LT(paperEvals.history[paperEvals.history.size() - 2].evaluations, 1000u);

    const Result timed = runGa(p, params, MaxRuntime(0.0), 1);
    EXPECT_EQ(timed.generations, 0);
    EXPECT_EQ(timed.stopReason, "time limit of 0 s");

    AnyOf any({std::make_shared<MaxGenerations>(5000), std::make_shared<NoImprovement>(6)});
    const Result stale = runGa(p, params, any, 1);
    EXPECT_EQ(stale.stopReason, "no improvement for 6 generations");
    EXPECT_LT(stale.generations, 5000);
    // The last 6 generations did not improve (the plan search may already
    // start from its best plan, so there may be only those 6).
    ASSERT_GE(stale.history.size(), 6u);
    const std::size_t last = stale.history.size() - 1;
    for (std::size_t i = last - 5; i < last; ++i) EXPECT_EQ(stale.history[i].bestCost, stale.history[last].bestCost);
}

TEST(GeneticAlgorithm, GenomeLengthIsConfigurable) {
    // A genome of 2 for the 4-task mission s0 ; s1 ; s0 ; s1 needs two copies.
    const Problem p({"s0", "s1", "s2"}, {1, 2, 3}, {{0, 1, 2}, {1, 0, 1}, {2, 1, 0}}, "s0 ; s1 ; s0 ; s1");
    GaParams params = GaParams::defaults();
    params.genomeLength = 2;
    const Result r = runGa(p, params, MaxGenerations(20), 1);
    ASSERT_TRUE(r.valid);
    EXPECT_EQ(r.plan, (std::vector<int>{0, 1, 0, 1}));
    EXPECT_DOUBLE_EQ(r.cost, 4.0);
    // With one copy only, two genes can never do it.
    params.maxRepeats = 1;
    params.postProcess = false;
    const Result once = runGa(p, params, MaxGenerations(20), 1);
    EXPECT_FALSE(once.valid);
    EXPECT_EQ(once.tasksCompleted, 2);
    EXPECT_TRUE(std::isinf(once.cost));
}

TEST(GeneticAlgorithm, MissionWithNothingToVisit) {
    // The only named site is avoided and the task holds on the empty plan.
    const Problem p({"s0", "s1"}, {1, 2}, {{0, 1}, {1, 0}}, "!s0", {"s0"});
    const Result r = runGa(p, GaParams::defaults(), MaxGenerations(10), 1);
    EXPECT_TRUE(r.valid);
    EXPECT_EQ(r.cost, 0.0);
    EXPECT_TRUE(r.plan.empty());
}

// Issue 15: a long run of a tiny population used to keep one history entry
// per generation (2 million in a second, 3 GB through Python).
TEST(GeneticAlgorithm, HistoryIsBounded) {
    const Problem p = handProblem();
    GaParams paper = GaParams::paper();
    paper.populationSize = 1;
    const int generations = 3 * static_cast<int>(limits::kMaxHistory) + 7;
    const Result r = runGa(p, paper, MaxGenerations(generations), 3);
    EXPECT_EQ(r.generations, generations);
    EXPECT_LE(r.history.size(), limits::kMaxHistory + 1);
    EXPECT_GE(r.history.size(), limits::kMaxHistory / 4);
    EXPECT_EQ(r.history.front().generation, 1);
    EXPECT_EQ(r.history.back().generation, generations);  // ends at the last generation
    for (std::size_t g = 1; g < r.history.size(); ++g) {
        EXPECT_LT(r.history[g - 1].generation, r.history[g].generation);
        EXPECT_LE(r.history[g].bestCost, r.history[g - 1].bestCost);
    }
    // Every improvement is kept: the best cost of the run is in the history
    // at the generation it was first reached.
    EXPECT_EQ(r.history.back().bestCost, r.cost);
    const Result shorter = runGa(p, paper, MaxGenerations(100), 3);
    EXPECT_EQ(shorter.history.size(), 100u);  // short runs: one entry per generation, as before
}
