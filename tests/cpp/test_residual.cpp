// The residual formulas the exact solver keys its states by (ResidualModel)
// and the detours it still takes (DetourTable): residual counts of the shapes
// the issue names, the sentinels, and, on random formulas, that one residual
// means one future (the key is a congruence) and that a visit changes the
// residual exactly when the model lists it as a step.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <string>
#include <vector>

#include "common/CostMatrix.h"
#include "mission/Compiler.h"
#include "solve/DetourTable.h"
#include "solve/ResidualModel.h"

using namespace missionplan;
using detail::DetourTable;
using detail::ResidualModel;

namespace {

std::vector<std::string> siteNames(int n) {
    std::vector<std::string> s;
    for (int i = 0; i < n; ++i) s.push_back("s" + std::to_string(i));
    return s;
}

// "(s0 | s1 | s2) & (s3 | s4 | s5) & ..." with m groups of `size`.
std::string andOfOrs(int m, int size) {
    std::string text;
    for (int g = 0; g < m; ++g) {
        text += g ? " & (" : "(";
        for (int i = 0; i < size; ++i) text += (i ? " | s" : "s") + std::to_string(g * size + i);
        text += ")";
    }
    return text;
}

std::uint32_t residualOfSites(ResidualModel& model, const Mission& mission, int t, const std::vector<int>& sites) {
    std::vector<std::uint8_t> seen(static_cast<std::size_t>(mission.task(t).numAtoms()), 0);
    for (int s : sites) seen[static_cast<std::size_t>(mission.localAtom(t, s))] = 1;
    return model.residualOf(t, seen);
}

std::string randomFormula(std::mt19937& rng, int atoms, int depth) {
    auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
    if (depth == 0 || pick(10) < 3) return "s" + std::to_string(pick(atoms));
    switch (pick(4)) {
        case 0:
            return "!" + randomFormula(rng, atoms, depth - 1);
        case 1:
            return "(" + randomFormula(rng, atoms, depth - 1) + " & " + randomFormula(rng, atoms, depth - 1) + ")";
        case 2:
            return "(" + randomFormula(rng, atoms, depth - 1) + " | " + randomFormula(rng, atoms, depth - 1) + ")";
        default: {
            const int m = 2 + pick(3);
            std::string s = "atleast(" + std::to_string(1 + pick(m));
            for (int i = 0; i < m; ++i) s += ", " + randomFormula(rng, atoms, depth - 1);
            return s + ")";
        }
    }
}

}  // namespace

TEST(ResidualModel, AndOfOrGroupsHasTwoToTheM) {
    for (int m = 1; m <= 8; ++m) {
        const Mission mission = compileMission(andOfOrs(m, 3), siteNames(3 * m));
        ResidualModel model(mission);
        ASSERT_TRUE(model.enumerate(1u << 20));
        // Every subset of satisfied groups but the full one (that completes the task).
        EXPECT_EQ(model.size(), (std::size_t{1} << m) - 1) << m << " groups";
        EXPECT_EQ(model.residualBound(0), static_cast<double>((1u << m) - 1)) << "the bound is exact here";
    }
}

TEST(ResidualModel, ConjunctionAndAtLeast) {
    // A & B & C & D: the subsets of seen atoms but the full one.
    Mission all = compileMission("s0 & s1 & s2 & s3", siteNames(4));
    ResidualModel a(all);
    ASSERT_TRUE(a.enumerate(1000));
    EXPECT_EQ(a.size(), 15u);
    // atleast(3, ...) of 5: the seen sets of size 0, 1 or 2.
    Mission three = compileMission("atleast(3, s0, s1, s2, s3, s4)", siteNames(5));
    ResidualModel b(three);
    ASSERT_TRUE(b.enumerate(1000));
    EXPECT_EQ(b.size(), 1u + 5u + 10u);
    EXPECT_EQ(b.residualBound(0), 16.0);
    // The cap is honoured.
    ResidualModel c(three);
    EXPECT_FALSE(c.enumerate(4));
}

TEST(ResidualModel, SatisfiedGroupDisappears) {
    const Mission mission = compileMission("(s0 | s1) & (s2 | s3)", siteNames(4));
    ResidualModel model(mission);
    const std::uint32_t first = model.initial();
    EXPECT_EQ(residualOfSites(model, mission, 0, {}), first);
    // Either site of the first group leaves the same residual, (s2 | s3).
    const std::uint32_t left = residualOfSites(model, mission, 0, {0});
    EXPECT_NE(left, first);
    EXPECT_EQ(residualOfSites(model, mission, 0, {1}), left);
    EXPECT_EQ(residualOfSites(model, mission, 0, {0, 1}), left);
    // From there only s2 and s3 change anything, and both complete the task.
    auto [b, e] = model.steps(left);
    ASSERT_EQ(e - b, 2);
    EXPECT_EQ(b[0].site, 2);
    EXPECT_EQ(b[1].site, 3);
    EXPECT_EQ(b[0].target, ResidualModel::kGoal);
    EXPECT_EQ(model.task(left), 0);
}

TEST(ResidualModel, NegationAndSequence) {
    // s1 completes "s1 & !s2" (s2 unseen counts as false); s2 kills it. The
    // next task starts from its own first residual.
    const Mission mission = compileMission("s1 & !s2 ; s0 | s2", siteNames(3));
    ResidualModel model(mission);
    const std::uint32_t first = model.initial();
    auto [b, e] = model.steps(first);
    ASSERT_EQ(e - b, 2);
    EXPECT_EQ(b[0].site, 1);
    EXPECT_EQ(model.task(b[0].target), 1);
    EXPECT_EQ(b[1].site, 2);
    EXPECT_EQ(b[1].target, ResidualModel::kDead);
    EXPECT_EQ(model.completedAfter(0), 1);
    EXPECT_EQ(model.completedAfter(1), 2);

    // A next task that can never hold (its only site is avoided).
    const Mission dead = compileMission("s0 ; s1", siteNames(2), {1});
    ResidualModel d(dead);
    auto [db, de] = d.steps(d.initial());
    ASSERT_EQ(de - db, 1);
    EXPECT_EQ(db[0].target, ResidualModel::kDeadNext);

    // Leading tasks true on the empty segment are done at once.
    const Mission trivial = compileMission("!s0 ; !s1", siteNames(2));
    ResidualModel t(trivial);
    EXPECT_EQ(t.initial(), ResidualModel::kGoal);
    EXPECT_EQ(t.task(ResidualModel::kGoal), 2);
}

TEST(ResidualModel, OneResidualMeansOneFuture) {
    // On random formulas over up to 5 atoms: two seen sets with one residual
    // agree on the task's value after any further visits, and a visit changes
    // the residual exactly when steps() lists it.
    std::mt19937 rng(4242);
    int checked = 0, merged = 0;
    for (int round = 0; round < 1000; ++round) {
        const int n = 2 + static_cast<int>(rng() % 4);
        const std::string text = randomFormula(rng, n, 3);
        std::vector<int> avoid;
        if (rng() % 4 == 0) avoid.push_back(static_cast<int>(rng() % static_cast<unsigned>(n)));
        Mission mission;
        try {
            mission = compileMission(text, siteNames(n), avoid);
        } catch (const std::exception&) {
            continue;
        }
        const Task& task = mission.task(0);
        if (task.trueOnEmpty()) continue;
        SCOPED_TRACE(text);
        ResidualModel model(mission);
        const int A = task.numAtoms();
        ResidualModel all(mission);
        ASSERT_TRUE(all.enumerate(1u << 20));
        EXPECT_LE(static_cast<double>(all.size()), all.residualBound(0)) << "residualBound() bounds";
        const std::vector<std::uint8_t> forced = mission.forcedFalse(0);
        auto toSeen = [&](unsigned mask) {
            std::vector<std::uint8_t> s(static_cast<std::size_t>(A));
            for (int a = 0; a < A; ++a) s[static_cast<std::size_t>(a)] = (mask >> a) & 1;
            return s;
        };
        // The seen sets a plan can reach: no avoided atom, task not yet true.
        unsigned forbidden = 0;
        for (int a = 0; a < A; ++a) forbidden |= forced[static_cast<std::size_t>(a)] ? 1u << a : 0u;
        std::vector<unsigned> reachable;
        for (unsigned mask = 0; mask < (1u << A); ++mask) {
            if (!(mask & forbidden) && !task.evaluate(toSeen(mask))) reachable.push_back(mask);
        }
        std::vector<std::uint32_t> id(1u << A, ResidualModel::kDead);
        for (unsigned mask : reachable) id[mask] = model.residualOf(0, toSeen(mask));
        for (unsigned x : reachable)
            for (unsigned y : reachable) {
                if (x >= y || id[x] != id[y] || id[x] == ResidualModel::kDead) continue;
                ++merged;
                for (unsigned more = 0; more < (1u << A); ++more) {
                    if (!(more & forbidden)) {
                        ASSERT_EQ(task.evaluate(toSeen(x | more)), task.evaluate(toSeen(y | more)))
                            << "seen " << x << " and " << y << " share a residual, differ after " << more;
                    }
                }
            }
        for (unsigned mask : reachable) {
            if (id[mask] == ResidualModel::kDead) {
                EXPECT_FALSE(task.canStillHold(toSeen(mask), forced));
                continue;
            }
            EXPECT_TRUE(task.canStillHold(toSeen(mask), forced));
            std::set<int> listed;
            auto [b, e] = model.steps(id[mask]);
            for (const auto* s = b; s != e; ++s) listed.insert(mission.localAtom(0, s->site));
            for (int a = 0; a < A; ++a) {
                if (((mask >> a) & 1) || forced[static_cast<std::size_t>(a)]) {
                    EXPECT_EQ(listed.count(a), 0u);
                    continue;
                }
                const unsigned next = mask | (1u << a);
                const bool changes = task.evaluate(toSeen(next)) || model.residualOf(0, toSeen(next)) != id[mask];
                EXPECT_EQ(listed.count(a) == 1, changes) << "atom " << a << " from " << mask;
            }
        }
        ++checked;
    }
    RecordProperty("checked", checked);
    RecordProperty("merged", merged);
    EXPECT_GE(checked, 600);
    EXPECT_GE(merged, 150) << "the residuals should merge many seen sets";
}

TEST(DetourTable, EmptyOnAMetricMatrixListsShortcutsOtherwise) {
    // Points on a line: metric, so no detour ever pays.
    CostMatrix line({1, 2, 3}, {0, 1, 2, 1, 0, 1, 2, 1, 0});
    DetourTable none(line, {0, 1, 2});
    EXPECT_EQ(none.size(), 0u);
    EXPECT_EQ(none.begin(-1), none.end(-1));

    // A hub (site 3) every leg through which is cheap.
    CostMatrix hub({10, 10, 10, 1}, {0, 10, 10, 1, 10, 0, 10, 1, 10, 10, 0, 1, 1, 1, 1, 0});
    DetourTable via(hub, {0, 1, 2, 3});
    EXPECT_EQ(via.distinctSites(), 1u);
    for (int p = -1; p < 3; ++p) {
        ASSERT_EQ(via.end(p) - via.begin(p), 1) << p;
        EXPECT_EQ(*via.begin(p), 3);
    }
    EXPECT_EQ(via.begin(3), via.end(3));
    // An avoided hub is never a detour.
    DetourTable avoided(hub, {0, 1, 2});
    EXPECT_EQ(avoided.size(), 0u);
}
