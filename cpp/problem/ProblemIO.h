#pragma once
// Reading and writing the problem JSON (`missionplan.problem/1`) exactly as
// docs/semantics.md gives it. (The result JSON is solve/ResultIO.h, next to
// the Result.)
//
// Writers return nlohmann::ordered_json so the keys come out in the spec's
// order (nlohmann::json would sort them). An ordered_json converts implicitly
// to nlohmann::json, so the readers accept either.

#include <string>

#include <nlohmann/json.hpp>

#include "problem/Problem.h"

namespace missionplan {

/// Schema tag.
inline constexpr const char* kProblemSchema = "missionplan.problem/1";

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

/// Whether `key` is a metadata key: "name", "description", "comment" or any
/// key starting with "x-". problemFromJson allows and ignores them.
bool isProblemMetadataKey(const std::string& key);

/// Parses the text of a problem file (`path` names it only in the hint for a
/// scenario file given instead). Errors are InputError with an empty field:
///   "line L, column C: <reason>"   (JSON syntax; C counts code points)
///   "JSON nested deeper than 64 levels", "duplicate key ..."
///   "this is a scenario file ..."
/// A UTF-8 byte order mark is skipped.
nlohmann::json parseProblemText(const std::string& text, const std::string& path);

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

}  // namespace missionplan
