// Tests of a task's formula tree and the rest of a mission after a prefix of
// visits (cpp/mission/Formula.h, Mission::restAfter).

#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "mission/Compiler.h"
#include "mission/Formula.h"
#include "mission/Mission.h"

using namespace missionplan;

namespace {

const std::vector<std::string> kSites{"L1", "L2", "L3", "R1", "R2", "A", "B", "C", "H", "L"};

int site(const std::string& name) {
    for (std::size_t i = 0; i < kSites.size(); ++i)
        if (kSites[i] == name) return static_cast<int>(i);
    ADD_FAILURE() << "no site " << name;
    return -1;
}

std::vector<int> sites(const std::vector<std::string>& names) {
    std::vector<int> out;
    for (const std::string& n : names) out.push_back(site(n));
    return out;
}

// The residual of task 0 of `text` after the named sites were seen, as text
// ("true" / "false" for a constant).
std::string residual(const std::string& text, const std::vector<std::string>& seenNames) {
    const Mission m = compileMission(text, kSites);
    const Task& t = m.task(0);
    std::vector<std::uint8_t> seen(static_cast<std::size_t>(t.numAtoms()), 0);
    for (const std::string& n : seenNames) {
        const int li = m.localAtom(0, site(n));
        if (li >= 0) seen[static_cast<std::size_t>(li)] = 1;
    }
    return Formula::residual(t, seen).text(kSites);
}

std::string rest(const Mission& m, const std::vector<std::string>& visits) {
    return m.restAfter(sites(visits)).text(kSites);
}

}  // namespace

TEST(Formula, TreeMirrorsTheProgram) {
    const Mission m = compileMission("(L1 | L2) & !L & atleast(2, A, B, C)", kSites);
    const Formula f = Formula::of(m.task(0));
    const Formula::Node& root = f.node(f.root());
    ASSERT_EQ(root.kind, Formula::Kind::And);
    ASSERT_EQ(root.count, 2);
    // Left-associative `&`: ((L1 | L2) & !L) & atleast(...).
    const Formula::Node& left = f.node(*f.operandsBegin(f.root()));
    EXPECT_EQ(left.kind, Formula::Kind::And);
    const Formula::Node& right = f.node(*(f.operandsBegin(f.root()) + 1));
    EXPECT_EQ(right.kind, Formula::Kind::AtLeast);
    EXPECT_EQ(right.value, 2);
    EXPECT_EQ(right.count, 3);
    EXPECT_EQ(f.node(*f.operandsBegin(*(f.operandsBegin(f.root()) + 1))).value, site("A"));
    EXPECT_EQ(f.text(kSites), "(((<>L1 | <>L2) & !<>L) & atleast(2, <>A, <>B, <>C))");
}

TEST(Formula, TextCompilesBackToTheSameProgram) {
    for (const char* text : {"L1", "!L1", "L1 & (L2 & L3)", "L1 | L2 & L3", "!atleast(2, A, B, C) | !(A & B)",
                             "atleast(1, L1) & !!L2", "A -> B", "A <-> B", "atleast(2, A & B, !C, H | L)"}) {
        const Mission m = compileMission(text, kSites);
        const std::string again = Formula::of(m.task(0)).text(kSites);
        const Mission m2 = compileMission(again, kSites);
        EXPECT_EQ(m2.task(0).postfixString(kSites), m.task(0).postfixString(kSites)) << text << " -> " << again;
    }
}

TEST(Formula, ResidualFoldsTheSeenAtoms) {
    EXPECT_EQ(residual("A & B | C", {"A"}), "(<>B | <>C)");
    EXPECT_EQ(residual("A & B | C", {"A", "B"}), "true");
    EXPECT_EQ(residual("!A & B", {"A"}), "false");
    EXPECT_EQ(residual("atleast(2, A, B, C)", {"B"}), "(<>A | <>C)");
    EXPECT_EQ(residual("atleast(3, A, B, C, H)", {"B"}), "atleast(2, <>A, <>C, <>H)");
    EXPECT_EQ(residual("atleast(3, A, B, C)", {"B"}), "(<>A & <>C)");
    EXPECT_EQ(residual("atleast(2, A, B, C, H)", {}), "atleast(2, <>A, <>B, <>C, <>H)");
    EXPECT_EQ(residual("!atleast(2, A, B, C)", {}), "!(atleast(2, <>A, <>B, <>C))");
    EXPECT_EQ(residual("!atleast(2, A, B, C)", {"A"}), "!(<>B | <>C)");
    EXPECT_EQ(residual("atleast(2, A, !B, C)", {"B"}), "(<>A & <>C)");
    EXPECT_EQ(residual("L1 & L2 & L3 & !L", {"L1", "L3"}), "(<>L2 & !<>L)");
}

// Exactness: the task holds on seen + later iff the residual holds on later,
// for random tasks, seen sets and later sets (the residual recompiled from
// its text, so the text is checked too).
TEST(Formula, ResidualIsExact) {
    std::mt19937 rng(7);
    const std::vector<std::string> atoms{"A", "B", "C", "H"};
    std::function<std::string(int)> expr = [&](int depth) -> std::string {
        const int r = static_cast<int>(rng() % 10);
        if (depth == 0 || r < 3) return atoms[rng() % atoms.size()];
        if (r < 4) return "!" + expr(depth - 1);
        if (r < 6) return "(" + expr(depth - 1) + " & " + expr(depth - 1) + ")";
        if (r < 8) return "(" + expr(depth - 1) + " | " + expr(depth - 1) + ")";
        const int n = 1 + static_cast<int>(rng() % 3);
        std::string s = "atleast(" + std::to_string(rng() % (n + 2)) + "";
        for (int i = 0; i < n; ++i) s += ", " + expr(depth - 1);
        return s + ")";
    };
    int checked = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const std::string text = expr(3);
        Mission m;
        try {
            m = compileMission(text, kSites);
        } catch (const std::exception&) {
            continue;  // atleast(0, ...) and the like are rejected by the compiler
        }
        const Task& t = m.task(0);
        const auto n = static_cast<unsigned>(t.numAtoms());
        for (unsigned seenMask = 0; seenMask < (1u << n); ++seenMask) {
            std::vector<std::uint8_t> seen(n);
            for (unsigned i = 0; i < n; ++i) seen[i] = (seenMask >> i) & 1;
            const Formula r = Formula::residual(t, seen);
            const std::string rt = r.text(kSites);
            std::unique_ptr<Mission> rm;
            if (!r.isTrue() && !r.isFalse()) rm = std::make_unique<Mission>(compileMission(rt, kSites));
            for (unsigned laterMask = 0; laterMask < (1u << n); ++laterMask) {
                std::vector<std::uint8_t> all(n);
                for (unsigned i = 0; i < n; ++i) all[i] = ((seenMask | laterMask) >> i) & 1;
                bool expected = t.evaluate(all), got;
                if (r.isTrue() || r.isFalse()) {
                    got = r.isTrue();
                } else {
                    const Task& rtask = rm->task(0);
                    std::vector<std::uint8_t> later(static_cast<std::size_t>(rtask.numAtoms()), 0);
                    for (int i = 0; i < rtask.numAtoms(); ++i) {
                        const int li = m.localAtom(0, rtask.atoms()[static_cast<std::size_t>(i)]);
                        later[static_cast<std::size_t>(i)] = (laterMask >> li) & 1;
                    }
                    got = rtask.evaluate(later);
                }
                ASSERT_EQ(got, expected) << text << " seen " << seenMask << " -> " << rt << " later " << laterMask;
                ++checked;
            }
        }
    }
    EXPECT_GT(checked, 1000);
}

TEST(Formula, DeepChainsDoNotRecurse) {
    // 20,000 sites in one conjunction: a left-deep tree 20,000 levels deep.
    std::vector<std::string> names;
    std::string text;
    for (int i = 0; i < 20000; ++i) {
        names.push_back("s" + std::to_string(i));
        text += (i ? " & " : "") + names.back();
    }
    const Mission m = compileMission(text, names);
    const std::string t = Formula::of(m.task(0)).text(names);
    EXPECT_EQ(t.substr(t.size() - 12), " & <>s19999)");
    std::vector<std::uint8_t> seen(20000, 1);
    seen[12345] = 0;
    EXPECT_EQ(Formula::residual(m.task(0), seen).text(names), "<>s12345");
}

TEST(MissionRest, AfterAPrefixOfVisits) {
    const Mission m = compileMission("<>((L1 & L2 & L3 & !L) & <>((R1 | R2) & <>(atleast(2, A, B, C) & H)))", kSites);
    EXPECT_EQ(rest(m, {}), "(((<>L1 & <>L2) & <>L3) & !<>L) ; (<>R1 | <>R2) ; (atleast(2, <>A, <>B, <>C) & <>H)");
    EXPECT_EQ(rest(m, {"L1", "L3"}), "(<>L2 & !<>L) ; (<>R1 | <>R2) ; (atleast(2, <>A, <>B, <>C) & <>H)");
    EXPECT_EQ(rest(m, {"L1", "L2", "L3"}), "(<>R1 | <>R2) ; (atleast(2, <>A, <>B, <>C) & <>H)");
    // The site that completes a task does not count for the next one.
    const MissionRest r = m.restAfter(sites({"L1", "L2", "L3", "R2", "A"}));
    EXPECT_EQ(r.current, 2);
    EXPECT_EQ(r.seen, sites({"A"}));
    EXPECT_EQ(r.text(kSites), "((<>B | <>C) & <>H)");
    EXPECT_TRUE(r.remaining.empty());
    EXPECT_FALSE(r.impossible());
    const MissionRest all = m.restAfter(sites({"L1", "L2", "L3", "R2", "A", "H", "C"}));
    EXPECT_TRUE(all.done);
    EXPECT_EQ(all.current, 3);
    EXPECT_EQ(all.text(kSites), "");
}

TEST(MissionRest, ImpossibleAfterAForbiddenVisit) {
    const Mission m = compileMission("(L1 & !L) ; H", kSites);
    const MissionRest r = m.restAfter(sites({"L"}));
    EXPECT_TRUE(r.impossible());
    EXPECT_TRUE(r.residual.isFalse());
    EXPECT_EQ(r.current, 0);
    EXPECT_FALSE(m.restAfter(sites({"H"})).impossible());
}

TEST(MissionRest, TasksTrueOnTheEmptySegmentAreDoneAtOnce) {
    const Mission m = compileMission("!L ; A ; !B ; C", kSites);
    EXPECT_EQ(m.restAfter({}).current, 1);
    EXPECT_EQ(rest(m, {}), "<>A ; !<>B ; <>C");
    // A completes task 1; task 2 (!B) holds at once; C is the current task.
    EXPECT_EQ(m.restAfter(sites({"A"})).current, 3);
    EXPECT_EQ(rest(m, {"A"}), "<>C");
}

TEST(MissionRest, AnAvoidedVisitStopsTheCompletions) {
    const Mission m = compileMission("A ; B", kSites, {site("L")});
    const MissionRest r = m.restAfter(sites({"L", "A", "B"}));
    EXPECT_EQ(r.current, 0);  // as the verifier: no task completes after L
    // The current task's seen sites are all those after the last completion
    // (as sim/replan's rest has always counted them).
    EXPECT_EQ(r.seen, sites({"A"}));
    EXPECT_EQ(r.text(kSites), "<>B");
    EXPECT_THROW(m.restAfter({42}), std::invalid_argument);
}
