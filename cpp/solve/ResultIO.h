#pragma once
// Reading and writing the result JSON (`missionplan.result/1`) exactly as
// docs/semantics.md gives it, next to the Result it carries.
//
// The writer returns nlohmann::ordered_json so the keys come out in the
// spec's order (nlohmann::json would sort them). An ordered_json converts
// implicitly to nlohmann::json, so the reader accepts either.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "problem/Problem.h"
#include "solve/Result.h"

namespace missionplan {

/// Schema tag.
inline constexpr const char* kResultSchema = "missionplan.result/1";

/// The spec's result JSON (every front end writes it with this function). Key
/// order (spec keys first, then extensions):
///
///   schema             "missionplan.result/1"
///   valid              bool
///   cost               number, null when not valid
///   plan               [site names], the trimmed plan
///   solver             "ga" | "exact" | "ucs"
///   optimal            bool, true only when proved
///   seed               integer
///   time_s             number (seconds)
///   evaluations        integer
///   tasks_completed    integer (always written; the spec requires it when invalid)
///   proved_infeasible  true       -- only present when the solver proved it
///   states             integer    -- only for solver "exact" / "ucs"
///   generations        integer    -- only for solver "ga"
///   first_valid_s      number     -- only with a cost and a time for it
///   interrupted        bool
///   stop_reason        string
///   selected_by        string     -- only when solver "auto" chose
nlohmann::ordered_json resultToJson(const Result& result, const Problem& problem);

/// The same, the plan given by its site names (result.plan is not used): for
/// a front end that holds the names, not the Problem (the Python Result).
nlohmann::ordered_json resultToJson(const Result& result, const std::vector<std::string>& planNames);

/// Reads a result JSON back (for round trips). Plan site names are looked up
/// in `problem`. Spec keys are required; extension keys are optional.
/// Throws InputError naming the field.
Result resultFromJson(const nlohmann::json& j, const Problem& problem);

}  // namespace missionplan
