// The incremental verifier against the spec's satisfaction rule, by hand and
// against the paper's Algorithm 2 on random plans. Missions are built from
// postfix programs directly so these tests do not depend on the compiler.
#include <gtest/gtest.h>

#include <limits>

#include "mission/Verifier.h"
#include "mission_support.h"
#include "solve/Rng.h"

using namespace missionplan;
using namespace missionplan::test_support;

TEST(Verifier, SequenceOfSingleSites) {
    // s0 ; s1 : the plan s0 s1 is valid, s1 s0 is not.
    Mission m({Task({atom(0)}, {0}, "s0"), Task({atom(0)}, {1}, "s1")}, {}, names(3));
    CostMatrix c = lineCosts(3);
    Verifier v(m, c);
    Verification ok = v.verify({0, 1});
    EXPECT_TRUE(ok.valid);
    EXPECT_EQ(ok.completion, (std::vector<long>{1, 2}));
    EXPECT_DOUBLE_EQ(ok.cost, 1.0 + 1.5);
    Verification bad = v.verify({1, 0});
    EXPECT_FALSE(bad.valid);
    EXPECT_EQ(bad.tasksCompleted, 1);
    EXPECT_EQ(bad.completion, (std::vector<long>{2, -1}));
}

TEST(Verifier, CompletingSiteDoesNotCountForNextTask) {
    // s0 ; s0 : visiting s0 once completes only the first task (Algorithm 2).
    Mission m({Task({atom(0)}, {0}, "s0"), Task({atom(0)}, {0}, "s0")}, {}, names(2));
    CostMatrix c = lineCosts(2);
    Verifier v(m, c);
    EXPECT_FALSE(v.verify({0}).valid);
    EXPECT_TRUE(v.verify({0, 0}).valid);
    EXPECT_TRUE(v.verify({0, 1, 0}).valid);
}

TEST(Verifier, TrimsAfterLastTaskAndCostsTrimmedPlan) {
    Mission m({Task({atom(0), atom(1), AND}, {0, 1}, "s0 & s1")}, {}, names(4));
    CostMatrix c = lineCosts(4);
    Verifier v(m, c);
    Verification r = v.verify({1, 3, 0, 2, 2});
    EXPECT_TRUE(r.valid);
    EXPECT_EQ(r.length, 3u);
    EXPECT_DOUBLE_EQ(r.cost, c.planCost(std::vector<int>{1, 3, 0}.data(), 3));
}

TEST(Verifier, TaskTrueOnEmptySegmentIsDoneAtOnce) {
    // !s2 ; s0 : the first task holds with nothing visited, so s2 s0 is valid
    // (s2 lies in the second task's segment, which does not forbid it).
    Mission m({Task({atom(0), NOT}, {2}, "!s2"), Task({atom(0)}, {0}, "s0")}, {}, names(3));
    CostMatrix c = lineCosts(3);
    Verifier v(m, c);
    Verification r = v.verify({2, 0});
    EXPECT_TRUE(r.valid);
    EXPECT_EQ(r.completion, (std::vector<long>{0, 2}));
    // Only trivial tasks: the empty plan is valid with cost 0.
    Mission trivial({Task({atom(0), NOT}, {1}, "!s1")}, {}, names(2));
    Verifier vt(trivial, c);
    Verification e = vt.verify(std::vector<int>{});
    EXPECT_TRUE(e.valid);
    EXPECT_EQ(e.length, 0u);
    EXPECT_DOUBLE_EQ(e.cost, 0.0);
}

TEST(Verifier, NegationInsideTaskRuinsTheSegment) {
    // (s0 & !s1) : s1 s0 never satisfies it within the first segment... the
    // segment grows, so s1 seen means false forever.
    Mission m({Task({atom(0), atom(1), NOT, AND}, {0, 1}, "s0 & !s1")}, {}, names(3));
    CostMatrix c = lineCosts(3);
    Verifier v(m, c);
    EXPECT_FALSE(v.verify({1, 0}).valid);
    EXPECT_TRUE(v.verify({0, 1}).valid);  // true at position 1, trimmed there
    EXPECT_EQ(v.verify({0, 1}).length, 1u);
}

TEST(Verifier, GlobalAvoidanceInvalidatesAndCountsOnlyEarlierTasks) {
    Mission m({Task({atom(0)}, {0}, "s0"), Task({atom(0)}, {1}, "s1")}, {2}, names(3));
    CostMatrix c = lineCosts(3);
    Verifier v(m, c);
    Verification r = v.verify({0, 2, 1});
    EXPECT_FALSE(r.valid);
    EXPECT_TRUE(r.visitedAvoided);
    EXPECT_EQ(r.tasksCompleted, 1);
    // After the mission is done the rest is dropped, avoided or not.
    EXPECT_TRUE(v.verify({0, 1, 2}).valid);
}

TEST(Verifier, Repetitions) {
    // s0 ; s1 ; s0 ; s1 with plan s0 s1: valid only repeated twice.
    Mission m({Task({atom(0)}, {0}, "s0"), Task({atom(0)}, {1}, "s1"), Task({atom(0)}, {0}, "s0"),
               Task({atom(0)}, {1}, "s1")},
              {}, names(2));
    CostMatrix c = lineCosts(2);
    Verifier v(m, c);
    std::vector<int> plan{0, 1};
    Verification r;
    v.verify(plan.data(), plan.size(), r, 1);
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(r.tasksCompleted, 2);
    v.verify(plan.data(), plan.size(), r, 2);
    EXPECT_TRUE(r.valid);
    EXPECT_EQ(r.length, 4u);
    EXPECT_DOUBLE_EQ(r.cost, 1.0 + 1.5 + 1.5 + 1.5);
}

TEST(Verifier, AtLeast) {
    // atleast(2, s0, s1, s2)
    Mission m({Task({atom(0), atom(1), atom(2), Instr{Op::AtLeast, 2, 3}}, {0, 1, 2}, "atleast(2, s0, s1, s2)")}, {},
              names(4));
    CostMatrix c = lineCosts(4);
    Verifier v(m, c);
    EXPECT_FALSE(v.verify({0, 3, 0}).valid);
    Verification r = v.verify({3, 2, 3, 0, 1});
    EXPECT_TRUE(r.valid);
    EXPECT_EQ(r.length, 4u);
}

// Random tasks over up to 4 atoms, random plans: incremental == Algorithm 2.
TEST(Verifier, AgreesWithAlgorithm2OnRandomPlans) {
    Rng rng(12345);
    const int n = 5;
    CostMatrix c = lineCosts(n);
    for (int trial = 0; trial < 3000; ++trial) {
        std::vector<Task> tasks;
        int k = 1 + rng.index(3);
        for (int t = 0; t < k; ++t) {
            // Random formula as postfix: build a random tree of depth <= 3.
            std::vector<int> atoms;
            std::vector<int> pool{0, 1, 2, 3, 4};
            rng.shuffle(pool);
            int m = 1 + rng.index(3);
            atoms.assign(pool.begin(), pool.begin() + m);
            std::vector<Instr> prog;
            int depth = 0;
            prog.push_back(atom(rng.index(static_cast<std::size_t>(m))));
            depth = 1;
            int ops = rng.index(4);
            for (int o = 0; o < ops; ++o) {
                int kind = rng.index(4);
                if (kind == 0) {
                    prog.push_back(NOT);
                } else if (kind == 3) {
                    prog.push_back(atom(rng.index(static_cast<std::size_t>(m))));
                    prog.push_back(atom(rng.index(static_cast<std::size_t>(m))));
                    prog.push_back(Instr{Op::AtLeast, 1 + rng.index(3), 3});
                } else {
                    prog.push_back(atom(rng.index(static_cast<std::size_t>(m))));
                    if (rng.index(3) == 0) prog.push_back(NOT);
                    prog.push_back(kind == 1 ? AND : OR);
                }
            }
            (void)depth;
            // Atoms the program never references are fine; duplicates are not.
            tasks.emplace_back(prog, atoms, "random");
        }
        std::vector<int> avoid;
        if (rng.index(4) == 0) avoid.push_back(rng.index(static_cast<std::size_t>(n)));
        Mission mission(tasks, avoid, names(n));
        Verifier v(mission, c);
        std::vector<int> plan(static_cast<std::size_t>(rng.index(9)));
        for (int& s : plan) s = rng.index(static_cast<std::size_t>(n));
        Verification a = v.verify(plan);
        Verification b = verifyReference(mission, c, plan);
        ASSERT_EQ(a.valid, b.valid) << "trial " << trial;
        ASSERT_EQ(a.completion, b.completion) << "trial " << trial;
        ASSERT_EQ(a.tasksCompleted, b.tasksCompleted);
        ASSERT_EQ(a.length, b.length);
        ASSERT_EQ(a.visitedAvoided, b.visitedAvoided);
        ASSERT_DOUBLE_EQ(a.cost, b.cost);
    }
}

TEST(Task, ThreeValuedSatisfiability) {
    // s0 & !s0 can never hold; s0 | !s1 holds on empty.
    Task contradiction({atom(0), atom(0), NOT, AND}, {0}, "s0 & !s0");
    EXPECT_FALSE(contradiction.satisfiable({0}));
    Task t({atom(0), atom(1), NOT, OR}, {0, 1}, "s0 | !s1");
    EXPECT_TRUE(t.trueOnEmpty());
    // s0 with s0 forced false (avoided) cannot hold.
    Task single({atom(0)}, {0}, "s0");
    EXPECT_FALSE(single.satisfiable({1}));
    EXPECT_TRUE(single.satisfiable({0}));
    // s0 & !s1 after s1 was seen can no longer hold.
    Task ruin({atom(0), atom(1), NOT, AND}, {0, 1}, "s0 & !s1");
    EXPECT_FALSE(ruin.canStillHold({0, 1}, {}));
    EXPECT_TRUE(ruin.canStillHold({0, 0}, {}));
}

TEST(Task, RejectsMalformedPrograms) {
    EXPECT_THROW(Task({atom(0), AND}, {0}, "x"), std::invalid_argument);
    EXPECT_THROW(Task({atom(1)}, {0}, "x"), std::invalid_argument);
    EXPECT_THROW(Task({atom(0), atom(0)}, {0}, "x"), std::invalid_argument);
}

// The flattened circuit agrees with the postfix program on every assignment.
TEST(Task, CircuitAgreesWithPostfixOnAllAssignments) {
    Rng rng(7);
    const int n = 5;
    CostMatrix c = lineCosts(n);
    for (int trial = 0; trial < 500; ++trial) {
        // A random postfix program over 4 atoms with nested And/Or/Not/AtLeast.
        std::vector<Instr> prog;
        int depth = 0;
        int len = 1 + rng.index(12);
        for (int i = 0; i < len || depth != 1; ++i) {
            int choice = depth == 0 ? 0 : rng.index(5);
            if (choice == 0 || (choice >= 2 && depth < 2) || (choice == 4 && depth < 3)) {
                prog.push_back(atom(rng.index(4)));
                ++depth;
            } else if (choice == 1) {
                prog.push_back(NOT);
            } else if (choice == 4) {
                prog.push_back(Instr{Op::AtLeast, 1 + rng.index(3), 3});
                depth -= 2;
            } else {
                prog.push_back(choice == 2 ? AND : OR);
                --depth;
            }
            if (i > 40) {
                while (depth > 1) {
                    prog.push_back(AND);
                    --depth;
                }
            }
        }
        Task task(prog, {0, 1, 2, 3}, "random");
        Mission m({task}, {}, names(n));
        Verifier v(m, c);
        // Every order of visiting a random subset: the verifier's first true
        // position must match re-evaluating the program after each visit.
        std::vector<int> plan{0, 1, 2, 3};
        rng.shuffle(plan);
        plan.resize(static_cast<std::size_t>(rng.index(5)));
        long expected = task.trueOnEmpty() ? 0 : -1;
        std::vector<std::uint8_t> seen(4, 0);
        for (std::size_t p = 0; p < plan.size() && expected < 0; ++p) {
            seen[static_cast<std::size_t>(plan[p])] = 1;
            if (task.evaluate(seen)) expected = static_cast<long>(p + 1);
        }
        Verification r = v.verify(plan);
        ASSERT_EQ(r.completion[0], expected) << task.postfixString(names(n));
    }
}
