#include "solve/ResultIO.h"

#include <cmath>
#include <string>

#include "common/Error.h"
#include "common/Suggest.h"
#include "problem/JsonFields.h"

namespace missionplan {

using nlohmann::json;
using nlohmann::ordered_json;
using namespace json_fields;

ordered_json resultToJson(const Result& r, const Problem& p) { return resultToJson(r, p.names(r.plan)); }

ordered_json resultToJson(const Result& r, const std::vector<std::string>& planNames) {
    const bool hasCost = r.valid && std::isfinite(r.cost);
    ordered_json o;
    // Spec keys, in the spec's order.
    o["schema"] = kResultSchema;
    o["valid"] = r.valid;
    o["cost"] = hasCost ? ordered_json(r.cost) : ordered_json(nullptr);
    o["plan"] = planNames;
    o["solver"] = r.solver;
    o["optimal"] = r.optimal;
    o["seed"] = r.seed;
    o["time_s"] = r.timeS;
    o["evaluations"] = r.evaluations;
    o["tasks_completed"] = r.tasksCompleted;
    if (!r.valid && r.provedInfeasible) o["proved_infeasible"] = true;
    // Extensions.
    if (r.solver == "exact" || r.solver == "ucs") o["states"] = r.states;
    if (r.solver == "ga") o["generations"] = r.generations;
    if (hasCost && r.firstValidS >= 0.0) o["first_valid_s"] = r.firstValidS;
    o["interrupted"] = r.interrupted;
    o["stop_reason"] = r.stopReason;
    if (!r.selectedBy.empty()) o["selected_by"] = r.selectedBy;
    return o;
}

Result resultFromJson(const json& j, const Problem& p) {
    if (!j.is_object()) wrongType("", "a JSON object (a missionplan.result/1 document)", j);
    checkSchema(j, kResultSchema);
    Result r;
    r.valid = boolean(required(j, "valid"), "valid");
    const json& c = required(j, "cost");
    if (c.is_null()) {
        if (r.valid) throw InputError("cost", "must be a number when \"valid\" is true");
    } else {
        r.cost = number(c, "cost", "cost");
    }
    for (const std::string& name : names(required(j, "plan"), "plan")) {
        const int s = p.siteIndex(name);
        if (s < 0)
            throw InputError(idx("plan", r.plan.size()),
                             "unknown site " + inQuotes(name) + didYouMean(name, p.sites()));
        r.plan.push_back(s);
    }
    const json& solver = required(j, "solver");
    if (!solver.is_string()) wrongType("solver", "a string", solver);
    r.solver = solver.get<std::string>();
    r.optimal = boolean(required(j, "optimal"), "optimal");
    r.seed = count(required(j, "seed"), "seed");
    r.timeS = number(required(j, "time_s"), "time_s", "time_s");
    r.evaluations = count(required(j, "evaluations"), "evaluations");

    r.tasksCompleted = r.valid ? p.mission().numTasks() : 0;
    if (const json* v = find(j, "tasks_completed")) r.tasksCompleted = static_cast<int>(count(*v, "tasks_completed"));
    if (const json* v = find(j, "proved_infeasible")) r.provedInfeasible = boolean(*v, "proved_infeasible");
    if (const json* v = find(j, "states")) r.states = count(*v, "states");
    if (const json* v = find(j, "generations")) r.generations = static_cast<int>(count(*v, "generations"));
    if (const json* v = find(j, "first_valid_s")) r.firstValidS = number(*v, "first_valid_s", "first_valid_s");
    if (const json* v = find(j, "interrupted")) r.interrupted = boolean(*v, "interrupted");
    if (const json* v = find(j, "stop_reason")) {
        if (!v->is_string()) wrongType("stop_reason", "a string", *v);
        r.stopReason = v->get<std::string>();
    }
    if (const json* v = find(j, "selected_by")) {
        if (!v->is_string()) wrongType("selected_by", "a string", *v);
        r.selectedBy = v->get<std::string>();
    }
    return r;
}

}  // namespace missionplan
