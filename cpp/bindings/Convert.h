#pragma once
// Conversions shared by the binding files: plans and site lists given from
// Python as names or indices, and JSON documents to and from Python objects
// (so the core's readers and writers serve Python dicts too).

#include <pybind11/pybind11.h>

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace missionplan::bindings {

/// Site indices from a sequence of site names or indices. Errors are
/// InputError naming `field` and the position, e.g. "plan[2]: unknown site 'X'".
std::vector<int> sitesFromPython(const pybind11::handle& seq, const std::vector<std::string>& siteNames,
                                 const std::string& field);

/// The names of the given sites.
std::vector<std::string> namesOf(const std::vector<std::string>& siteNames, const std::vector<int>& sites);

/// A JSON value from Python: None, bool, int, float, str, a list or tuple, a
/// Mapping with str keys, a numpy array or scalar. Nothing is validated here
/// beyond what JSON cannot hold; the core's reader checks the rest and names
/// the field. Errors are InputError naming the place (`field`, then
/// "field[i]", or the key of a top-level mapping): a key that is not a
/// string ("keys must be strings"), text with a lone surrogate, nesting
/// deeper than limits::kMaxJsonDepth, an object of another type. A Python
/// int too large for a 64-bit integer becomes a double (+-inf when it
/// overflows one, as float() would).
///
/// `skip`, when given, is asked about each key of the top-level mapping: a
/// key it accepts is kept with the value null (its value is not converted).
nlohmann::json jsonFromPython(const pybind11::handle& obj, const std::string& field = "",
                              const std::function<bool(const std::string&)>& skip = {});

/// Python objects (dict, list, str, int, float, bool, None) from JSON; an
/// ordered_json's objects keep their key order.
pybind11::object pythonFromJson(const nlohmann::json& j);
pybind11::object pythonFromJson(const nlohmann::ordered_json& j);

}  // namespace missionplan::bindings
