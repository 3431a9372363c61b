// The table of solver options (solve/SolverOptions.h) against SolveOptions:
// the defaults it states are SolveOptions' own, and the core's checks name
// an option by the table's keyword (a front end renames it).
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <variant>

#include "common/Error.h"
#include "solve/Solve.h"
#include "solve/SolverOptions.h"

using namespace missionplan;

namespace {

// SolveOptions' default value of the option, as the table writes it ("" = not set).
std::string defaultOf(const SolverOption& o) {
    const SolveOptions d;
    return std::visit(
        [&](auto member) -> std::string {
            const auto& v = d.*member;
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, std::string>) {
                return v;
            } else if constexpr (std::is_same_v<T, double>) {
                return std::isfinite(v) ? std::to_string(v) : "";
            } else if constexpr (std::is_same_v<T, int>) {
                // -1 means "the preset's / off"; threads has its own default of 1.
                return v < 0 ? "" : std::to_string(v);
            } else {
                return std::to_string(v);
            }
        },
        o.member);
}

std::string fieldOf(SolveOptions o) {
    try {
        o.validate();
    } catch (const InputError& e) {
        return e.field();
    }
    return "";
}

}  // namespace

TEST(SolverOptions, KeywordsAndFlagsAreUnique) {
    std::set<std::string> keywords, flags;
    for (const SolverOption& o : solverOptions()) {
        EXPECT_TRUE(keywords.insert(o.keyword).second) << o.keyword;
        EXPECT_TRUE(flags.insert(o.flag).second) << o.flag;
        EXPECT_EQ(o.flag.rfind("--", 0), 0u) << o.flag;
        EXPECT_FALSE(o.help.empty()) << o.keyword;
        EXPECT_EQ(o.kind == SolverOptionKind::Choice, !o.choices.empty()) << o.keyword;
        EXPECT_EQ(findSolverOption(o.keyword), &o);
        EXPECT_EQ(solverOptionFlag(o.keyword), o.flag);
    }
    EXPECT_EQ(findSolverOption("--seed"), nullptr);
    EXPECT_EQ(solverOptionFlag("mission"), "mission");
}

TEST(SolverOptions, DefaultsAreSolveOptionsDefaults) {
    for (const SolverOption& o : solverOptions()) {
        if (o.keyword == "threads") {
            EXPECT_EQ(defaultOf(o), "1");  // SolveOptions' one thread; the table: not set
            EXPECT_EQ(o.defaultValue, "");
            continue;
        }
        if (o.keyword == "max_states") {
            EXPECT_EQ(SolveOptions{}.maxStates, 0u);  // 0 = ExactParams' default: not set
            EXPECT_EQ(o.defaultValue, "");
            continue;
        }
        EXPECT_EQ(defaultOf(o), o.defaultValue) << o.keyword;
    }
}

TEST(SolverOptions, ChoicesAreWhatValidateAccepts) {
    for (const SolverOption& o : solverOptions()) {
        if (o.kind != SolverOptionKind::Choice) continue;
        for (const std::string& c : o.choices) {
            SolveOptions s;
            std::get<std::string SolveOptions::*>(o.member) == & SolveOptions::solver ? s.solver = c : s.preset = c;
            EXPECT_EQ(fieldOf(s), "") << o.keyword << "=" << c;
        }
        SolveOptions bad;
        bad.*std::get<std::string SolveOptions::*>(o.member) = "nonsense";
        EXPECT_EQ(fieldOf(bad), o.keyword);
    }
}

TEST(SolverOptions, ValidateNamesTheKeyword) {
    SolveOptions o;
    o.timeLimit = 0;
    EXPECT_EQ(fieldOf(o), "time_limit");
    o = {};
    o.generations = -2;
    EXPECT_EQ(fieldOf(o), "generations");
    o = {};
    o.population = 0;
    EXPECT_EQ(fieldOf(o), "population");
    o = {};
    o.genomeLength = -2;
    EXPECT_EQ(fieldOf(o), "genome_length");
    o = {};
    o.noImprovement = 0;
    EXPECT_EQ(fieldOf(o), "no_improvement");
    o = {};
    o.threads = static_cast<int>(findSolverOption("threads")->maximum) + 1;
    EXPECT_EQ(fieldOf(o), "threads");
    o.threads = static_cast<int>(findSolverOption("threads")->maximum);
    EXPECT_EQ(fieldOf(o), "");
}

TEST(SolverOptions, MessagesListTheTablesChoicesAndMinima) {
    auto messageOf = [](SolveOptions o) -> std::string {
        try {
            o.validate();
        } catch (const InputError& e) {
            return e.what();
        }
        return "";
    };
    SolveOptions o;
    o.solver = "fast";
    EXPECT_EQ(messageOf(o), "solver: unknown solver 'fast' (choose auto, ga, exact or ucs)");
    o = {};
    o.preset = "fast";
    EXPECT_EQ(messageOf(o), "preset: unknown preset 'fast' (choose default or paper)");
    o = {};
    o.generations = -2;
    EXPECT_EQ(messageOf(o), "generations: must be >= 0");
    o = {};
    o.population = 0;
    EXPECT_EQ(messageOf(o), "population: must be at least 1");
    o = {};
    o.genomeLength = -2;
    EXPECT_EQ(messageOf(o), "genome_length: must be >= 0 (0 = automatic)");
    o = {};
    o.noImprovement = 0;
    EXPECT_EQ(messageOf(o), "no_improvement: must be at least 1");
    o = {};
    o.threads = 0;
    EXPECT_EQ(messageOf(o), "threads: must be between 1 and 1024");
}
