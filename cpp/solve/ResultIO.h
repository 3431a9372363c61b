#pragma once
// Reading and writing the result JSON (`missionplan.result/1`) exactly as
// docs/semantics.md gives it, next to the Result it carries.
//
// The writer returns nlohmann::ordered_json so the keys come out in the
// spec's order (nlohmann::json would sort them). An ordered_json converts
// implicitly to nlohmann::json, so the reader accepts either.

#include <nlohmann/json.hpp>

#include "problem/Problem.h"
#include "solve/Result.h"

namespace missionplan {

/// Schema tag.
inline constexpr const char* kResultSchema = "missionplan.result/1";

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
