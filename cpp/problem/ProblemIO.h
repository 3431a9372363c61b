#pragma once
// Reading and writing the problem JSON (`missionplan.problem/1`) and the
// result JSON (`missionplan.result/1`) exactly as docs/semantics.md gives them.
//
// Writers return nlohmann::ordered_json so the keys come out in the spec's
// order (nlohmann::json would sort them). An ordered_json converts implicitly
// to nlohmann::json, so the readers accept either.

#include <string>

#include <nlohmann/json.hpp>

#include "problem/Problem.h"
#include "solve/Result.h"

namespace missionplan {

/// Schema tags.
inline constexpr const char* kProblemSchema = "missionplan.problem/1";
inline constexpr const char* kResultSchema = "missionplan.result/1";

/// Builds a Problem from a parsed `missionplan.problem/1` document.
///
/// Keys: "schema" (required, exactly kProblemSchema), "sites" (array of
/// strings), either "start_costs" + "costs" or "start" + "coordinates" (never
/// a mix), "mission" (string), optional "avoid" (array of strings, default
/// []). Metadata keys "name", "description", "comment" and any key starting
/// with "x-" are allowed and ignored; any other key is rejected, naming it
/// (a typo like "start_cost" must not pass silently).
///
/// Throws InputError naming the field precisely ("costs[2][1]", "sites[0]",
/// "start[1]") and the reason: missing, wrong type (null included), wrong
/// length, non-finite (a huge literal such as 1e400 parses to infinity),
/// negative, plus everything Problem's constructor checks.
Problem problemFromJson(const nlohmann::json& j);

/// Reads and parses a problem file. Errors are InputError whose message
/// starts with the path:
///   "PATH: cannot open file: No such file or directory"
///   "PATH: line L, column C: <reason>"     (JSON syntax; C counts code points)
///   "PATH: costs[2][1]: cost must be >= 0 ..."   (field()= "PATH: costs[2][1]")
Problem readProblemFile(const std::string& path);

/// The problem in the spec's format: schema, sites, start_costs, costs (or
/// start, coordinates when the problem was built from coordinates), mission,
/// avoid.
nlohmann::ordered_json problemToJson(const Problem& problem);

/// The spec's result JSON. Key order (the Python writer uses the same keys in
/// the same order; spec keys first, then extensions):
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
///   interrupted        bool
///   stop_reason        string
nlohmann::ordered_json resultToJson(const Result& result, const Problem& problem);

/// Reads a result JSON back (for round trips). Plan site names are looked up
/// in `problem`. Spec keys are required; extension keys are optional.
/// Throws InputError naming the field.
Result resultFromJson(const nlohmann::json& j, const Problem& problem);

}  // namespace missionplan
