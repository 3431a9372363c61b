#include "problem/JsonFields.h"

#include <cmath>

#include "common/Error.h"

namespace missionplan::json_fields {

using nlohmann::json;

std::string inQuotes(const std::string& s) { return "\"" + s + "\""; }

std::string idx(const std::string& field, std::size_t i) { return field + "[" + std::to_string(i) + "]"; }

const json* find(const json& obj, const char* key) {
    auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
}

const json& required(const json& obj, const char* key) {
    const json* v = find(obj, key);
    if (!v) throw InputError(key, "missing");
    return *v;
}

void wrongType(const std::string& field, const std::string& expected, const json& got) {
    throw InputError(field, "expected " + expected + ", got " + std::string(got.type_name()));
}

// nlohmann refuses literals that overflow a double, but a document built in
// memory may still hold inf/nan, so check here too.
double number(const json& v, const std::string& field, const char* what) {
    if (!v.is_number()) wrongType(field, "a number", v);
    const double d = v.get<double>();
    if (!std::isfinite(d)) throw InputError(field, std::string(what) + " must be finite");
    return d;
}

bool boolean(const json& v, const std::string& field) {
    if (!v.is_boolean()) wrongType(field, "true or false", v);
    return v.get<bool>();
}

std::uint64_t count(const json& v, const std::string& field) {
    if (v.is_number_unsigned()) return v.get<std::uint64_t>();
    if (v.is_number_integer() && v.get<std::int64_t>() >= 0) return static_cast<std::uint64_t>(v.get<std::int64_t>());
    wrongType(field, "an integer >= 0", v);
}

std::vector<std::string> names(const json& v, const std::string& field) {
    if (!v.is_array()) wrongType(field, "an array of site names", v);
    std::vector<std::string> out;
    out.reserve(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (!v[i].is_string()) wrongType(idx(field, i), "a site name (string)", v[i]);
        out.push_back(v[i].get<std::string>());
    }
    return out;
}

void checkSchema(const json& j, const char* expected) {
    const json* s = find(j, "schema");
    if (!s) throw InputError("schema", std::string("missing (expected ") + inQuotes(expected) + ")");
    if (!s->is_string()) wrongType("schema", std::string("the string ") + inQuotes(expected), *s);
    if (s->get<std::string>() != expected)
        throw InputError("schema", "unsupported schema " + inQuotes(s->get<std::string>()) + " (expected " +
                                       inQuotes(expected) + ")");
}

}  // namespace missionplan::json_fields
