// Result JSON (solve/ResultIO.h): the spec's key order, round trips, a
// precise field name for every malformed field.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "common/Error.h"
#include "json_support.h"
#include "problem/ProblemIO.h"
#include "solve/ResultIO.h"

using missionplan::InputError;
using missionplan::Problem;
using missionplan::Result;
using missionplan::test_support::keys;
using missionplan::test_support::specExample;
using nlohmann::json;
using nlohmann::ordered_json;

TEST(ResultIO, ValidGaResultKeysInOrder) {
    const Problem p = missionplan::problemFromJson(specExample());
    Result r;
    r.solver = "ga";
    r.valid = true;
    r.cost = 4.5;
    r.plan = {1, 2};
    r.seed = 7;
    r.timeS = 0.25;
    r.evaluations = 15000;
    r.generations = 100;
    r.tasksCompleted = 2;
    r.stopReason = "100 generations";
    const ordered_json o = missionplan::resultToJson(r, p);
    EXPECT_EQ(keys(o), (std::vector<std::string>{"schema", "valid", "cost", "plan", "solver", "optimal", "seed",
                                                 "time_s", "evaluations", "tasks_completed", "generations",
                                                 "interrupted", "stop_reason"}));
    EXPECT_EQ(o["schema"], "missionplan.result/1");
    EXPECT_EQ(o["plan"], ordered_json({"A2", "R1"}));
    EXPECT_EQ(o["cost"], 4.5);
    EXPECT_EQ(o["seed"], 7);

    const Result back = missionplan::resultFromJson(o, p);
    EXPECT_EQ(back.solver, r.solver);
    EXPECT_EQ(back.valid, r.valid);
    EXPECT_EQ(back.cost, r.cost);
    EXPECT_EQ(back.plan, r.plan);
    EXPECT_EQ(back.seed, r.seed);
    EXPECT_EQ(back.timeS, r.timeS);
    EXPECT_EQ(back.evaluations, r.evaluations);
    EXPECT_EQ(back.generations, r.generations);
    EXPECT_EQ(back.tasksCompleted, r.tasksCompleted);
    EXPECT_EQ(back.stopReason, r.stopReason);
    EXPECT_EQ(missionplan::resultToJson(back, p), o);
}

TEST(ResultIO, InvalidExactResultHasNullCostAndProof) {
    const Problem p = missionplan::problemFromJson(specExample());
    Result r;
    r.solver = "exact";
    r.valid = false;
    r.provedInfeasible = true;
    r.tasksCompleted = 1;
    r.plan = {0};
    r.states = 12;
    r.evaluations = 9;
    r.interrupted = true;
    const ordered_json o = missionplan::resultToJson(r, p);
    EXPECT_EQ(keys(o), (std::vector<std::string>{"schema", "valid", "cost", "plan", "solver", "optimal", "seed",
                                                 "time_s", "evaluations", "tasks_completed", "proved_infeasible",
                                                 "states", "interrupted", "stop_reason"}));
    EXPECT_TRUE(o["cost"].is_null());
    EXPECT_EQ(o["proved_infeasible"], true);
    EXPECT_EQ(o["interrupted"], true);
    EXPECT_EQ(o.dump().find("Infinity"), std::string::npos);

    const Result back = missionplan::resultFromJson(o, p);
    EXPECT_FALSE(back.valid);
    EXPECT_TRUE(std::isinf(back.cost));
    EXPECT_TRUE(back.provedInfeasible);
    EXPECT_EQ(back.states, 12u);
    EXPECT_EQ(back.tasksCompleted, 1);
    EXPECT_EQ(missionplan::resultToJson(back, p), o);
}

TEST(ResultIO, ProvedInfeasibleOnlyWhenInvalid) {
    const Problem p = missionplan::problemFromJson(specExample());
    Result r;
    r.solver = "ucs";
    r.valid = false;
    const ordered_json o = missionplan::resultToJson(r, p);
    EXPECT_FALSE(o.contains("proved_infeasible"));
    EXPECT_TRUE(o.contains("states"));
    EXPECT_FALSE(o.contains("generations"));
}

TEST(ResultIO, ReadErrorsNameTheField) {
    const Problem p = missionplan::problemFromJson(specExample());
    Result r;
    r.solver = "ga";
    r.valid = true;
    r.cost = 4.5;
    r.plan = {1, 2};
    json j = missionplan::resultToJson(r, p);
    auto fieldOf = [&](const json& doc) {
        try {
            missionplan::resultFromJson(doc, p);
        } catch (const InputError& e) {
            return e.field();
        }
        return std::string("<no error>");
    };
    json bad = j;
    bad["plan"][1] = "Nowhere";
    EXPECT_EQ(fieldOf(bad), "plan[1]");
    bad = j;
    bad["cost"] = nullptr;  // valid results have a cost
    EXPECT_EQ(fieldOf(bad), "cost");
    bad = j;
    bad.erase("evaluations");
    EXPECT_EQ(fieldOf(bad), "evaluations");
    bad = j;
    bad["seed"] = -1;
    EXPECT_EQ(fieldOf(bad), "seed");
    bad = j;
    bad["schema"] = "missionplan.problem/1";
    EXPECT_EQ(fieldOf(bad), "schema");
}

TEST(ResultIO, PlanNamesGivenDirectlyWriteTheSameDocument) {
    // The Python Result holds the plan's names, not the Problem.
    const Problem p = missionplan::problemFromJson(specExample());
    Result r;
    r.solver = "exact";
    r.valid = true;
    r.cost = 4.5;
    r.plan = {1, 2};
    r.optimal = true;
    r.states = 12;
    r.firstValidS = 0.01;
    r.selectedBy = "auto";
    EXPECT_EQ(missionplan::resultToJson(r, p), missionplan::resultToJson(r, std::vector<std::string>{"A2", "R1"}));
    EXPECT_EQ(keys(missionplan::resultToJson(r, p)).back(), "selected_by");
}
