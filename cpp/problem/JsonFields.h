#pragma once
// Typed fields of a parsed JSON document, with errors that name the field:
// what the problem reader (problem/ProblemIO) and the result reader
// (solve/ResultIO) share. Each throws InputError(field, reason) on a value of
// the wrong type or range.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace missionplan::json_fields {

/// "s" in double quotes, for messages.
std::string inQuotes(const std::string& s);
/// "field[i]".
std::string idx(const std::string& field, std::size_t i);

/// The member `key` of an object, or nullptr.
const nlohmann::json* find(const nlohmann::json& obj, const char* key);
/// The member `key`, or InputError(key, "missing").
const nlohmann::json& required(const nlohmann::json& obj, const char* key);

/// InputError(field, "expected <expected>, got <type>").
[[noreturn]] void wrongType(const std::string& field, const std::string& expected, const nlohmann::json& got);

/// A finite number (`what` names it in the message: "cost must be finite").
double number(const nlohmann::json& v, const std::string& field, const char* what);
/// true or false.
bool boolean(const nlohmann::json& v, const std::string& field);
/// An integer >= 0.
std::uint64_t count(const nlohmann::json& v, const std::string& field);
/// An array of strings (site names); an entry of another type is named field[i].
std::vector<std::string> names(const nlohmann::json& v, const std::string& field);

/// "schema" is present and is exactly `expected`.
void checkSchema(const nlohmann::json& j, const char* expected);

}  // namespace missionplan::json_fields
