#include "bindings/Convert.h"

#include <pybind11/numpy.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <limits>

#include "common/Error.h"
#include "common/Limits.h"
#include "common/Suggest.h"

namespace py = pybind11;

namespace missionplan::bindings {

namespace {

// The compiler's rule (common/Suggest.h), so every front end suggests alike.
std::string unknownSite(const std::string& name, const std::vector<std::string>& siteNames) {
    return "unknown site '" + name + "'" + didYouMean(name, siteNames);
}

std::string typeName(const py::handle& obj) { return py::str(py::type::of(obj).attr("__name__")).cast<std::string>(); }

// A str as UTF-8. A lone surrogate (JSON allows the escape "\ud800", which
// is not text) cannot be: the core's parser refuses it in a file, this names
// the field and the character.
// Where a value is, for messages: its name ("costs[2][1]", or a key of a
// top-level mapping) is only made for one (a matrix has n^2 entries).
struct Place {
    const std::string* field = nullptr;  // the top level's name
    const Place* parent = nullptr;
    const std::string* key = nullptr;  // a member of an object, or
    std::size_t index = 0;             // an entry of an array
    std::string name() const {
        if (!parent) return *field;
        const std::string up = parent->name();
        if (key) return up.empty() ? *key : up + "." + *key;
        return up + "[" + std::to_string(index) + "]";
    }
};

std::string utf8(const py::handle& s, const Place& place) {
    Py_ssize_t size = 0;
    if (const char* text = PyUnicode_AsUTF8AndSize(s.ptr(), &size))
        return std::string(text, static_cast<std::size_t>(size));
    PyErr_Clear();
    const Py_ssize_t n = PyUnicode_GetLength(s.ptr());
    for (Py_ssize_t i = 0; i < n; ++i) {
        const Py_UCS4 c = PyUnicode_ReadChar(s.ptr(), i);
        if (c >= 0xD800 && c <= 0xDFFF) {
            char hex[16];
            std::snprintf(hex, sizeof hex, "%04x", static_cast<unsigned>(c));
            throw InputError(place.name(), std::string("invalid text: a lone surrogate \\u") + hex + " at character " +
                                               std::to_string(i + 1));
        }
    }
    throw InputError(place.name(), "invalid text: not encodable as UTF-8");
}

nlohmann::json integer(const py::handle& obj) {
    int overflow = 0;
    const long long v = PyLong_AsLongLongAndOverflow(obj.ptr(), &overflow);
    if (overflow == 0) {
        if (v == -1 && PyErr_Occurred()) throw py::error_already_set();
        return static_cast<std::int64_t>(v);
    }
    if (overflow > 0) {
        const unsigned long long u = PyLong_AsUnsignedLongLong(obj.ptr());
        if (!PyErr_Occurred()) return static_cast<std::uint64_t>(u);
        PyErr_Clear();
    }
    double d = PyLong_AsDouble(obj.ptr());
    if (d == -1.0 && PyErr_Occurred()) {
        PyErr_Clear();
        d = overflow > 0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
    }
    return d;
}

// Types looked up once (kept for the life of the interpreter).
PyObject* numpyGeneric() {
    static PyObject* type = py::object(py::module_::import("numpy").attr("generic")).release().ptr();
    return type;
}

PyObject* mappingType() {
    static PyObject* type = py::object(py::module_::import("collections.abc").attr("Mapping")).release().ptr();
    return type;
}

bool isInstance(PyObject* o, PyObject* type) {
    const int r = PyObject_IsInstance(o, type);
    if (r < 0) throw py::error_already_set();
    return r == 1;
}

[[noreturn]] void tooDeep() {
    throw InputError("", "JSON nested deeper than " + std::to_string(limits::kMaxJsonDepth) + " levels");
}

nlohmann::json convert(const py::handle& obj, const Place& place, int depth,
                       const std::function<bool(const std::string&)>* skip);

nlohmann::json fromArray(const py::handle& obj, const Place& place, int depth) {
    const auto arr = py::reinterpret_borrow<py::array>(obj);
    const char kind = arr.dtype().kind();
    if ((kind == 'f' || kind == 'i' || kind == 'u') && (arr.ndim() == 1 || arr.ndim() == 2)) {
        // A cost matrix without a Python float per entry.
        if (depth + arr.ndim() - 1 > limits::kMaxJsonDepth) tooDeep();
        const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
        if (!a) throw py::error_already_set();
        const double* data = a.data();
        if (a.ndim() == 1) return nlohmann::json(std::vector<double>(data, data + a.shape(0)));
        const auto rows = static_cast<std::size_t>(a.shape(0)), cols = static_cast<std::size_t>(a.shape(1));
        nlohmann::json out = nlohmann::json::array();
        out.get_ref<nlohmann::json::array_t&>().reserve(rows);
        for (std::size_t i = 0; i < rows; ++i)
            out.push_back(std::vector<double>(data + i * cols, data + (i + 1) * cols));
        return out;
    }
    return convert(arr.attr("tolist")(), place, depth - 1, nullptr);
}

nlohmann::json convert(const py::handle& obj, const Place& place, int depth,
                       const std::function<bool(const std::string&)>* skip) {
    PyObject* o = obj.ptr();
    if (o == Py_None) return nullptr;
    if (PyBool_Check(o)) return o == Py_True;
    if (PyLong_Check(o)) return integer(obj);
    if (PyFloat_Check(o)) return PyFloat_AS_DOUBLE(o);
    if (PyUnicode_Check(o)) return utf8(obj, place);
    const bool sequence = PyList_Check(o) || PyTuple_Check(o);
    if (!sequence && !PyDict_Check(o)) {
        if (py::isinstance<py::array>(obj)) return fromArray(obj, place, depth + 1);
        // numpy scalars (np.float64 is a float, np.int64 is not an int).
        if (isInstance(o, numpyGeneric())) return convert(obj.attr("item")(), place, depth, nullptr);
    }
    const bool mapping = !sequence && (PyDict_Check(o) || isInstance(o, mappingType()));
    if (!sequence && !mapping) {
        throw InputError(place.name(),
                         "expected a JSON value (null, true or false, a number, a string, an array or an "
                         "object), got " +
                             typeName(obj));
    }
    if (depth + 1 > limits::kMaxJsonDepth) tooDeep();
    if (sequence) {
        const auto items = py::reinterpret_borrow<py::sequence>(obj);
        const std::size_t n = items.size();
        nlohmann::json out = nlohmann::json::array();
        out.get_ref<nlohmann::json::array_t&>().reserve(n);
        for (std::size_t i = 0; i < n; ++i)
            out.push_back(convert(items[i], Place{nullptr, &place, nullptr, i}, depth + 1, nullptr));
        return out;
    }
    nlohmann::json out = nlohmann::json::object();
    for (const py::handle item : py::reinterpret_borrow<py::iterable>(obj.attr("items")())) {
        const auto pair = py::reinterpret_borrow<py::tuple>(item);
        const py::handle key = pair[0];
        if (!PyUnicode_Check(key.ptr())) {
            const std::string name = py::str(key).cast<std::string>();
            throw InputError(Place{nullptr, &place, &name, 0}.name(), "keys must be strings");
        }
        const std::string name = utf8(key, place);
        if (skip && *skip && (*skip)(name))
            out[name] = nullptr;
        else
            out[name] = convert(pair[1], Place{nullptr, &place, &name, 0}, depth + 1, nullptr);
    }
    return out;
}

template <class Json>
py::object toPython(const Json& j) {
    using value_t = nlohmann::detail::value_t;
    switch (j.type()) {
        case value_t::null:
            return py::none();
        case value_t::boolean:
            return py::bool_(j.template get<bool>());
        case value_t::number_integer:
            return py::int_(j.template get<std::int64_t>());
        case value_t::number_unsigned:
            return py::int_(j.template get<std::uint64_t>());
        case value_t::number_float:
            return py::float_(j.template get<double>());
        case value_t::string:
            return py::str(j.template get_ref<const std::string&>());
        case value_t::array: {
            py::list out(j.size());
            Py_ssize_t i = 0;
            for (const auto& v : j) PyList_SET_ITEM(out.ptr(), i++, toPython(v).release().ptr());  // steals
            return std::move(out);
        }
        case value_t::object: {
            py::dict out;
            for (auto it = j.begin(); it != j.end(); ++it) out[py::str(it.key())] = toPython(it.value());
            return std::move(out);
        }
        case value_t::binary: {
            const auto& b = j.get_binary();
            return py::bytes(reinterpret_cast<const char*>(b.data()), b.size());
        }
        default:
            return py::none();
    }
}

}  // namespace

nlohmann::json jsonFromPython(const py::handle& obj, const std::string& field,
                              const std::function<bool(const std::string&)>& skip) {
    return convert(obj, Place{&field}, 0, &skip);
}

py::object pythonFromJson(const nlohmann::json& j) { return toPython(j); }
py::object pythonFromJson(const nlohmann::ordered_json& j) { return toPython(j); }

std::vector<int> sitesFromPython(const py::handle& seq, const std::vector<std::string>& siteNames,
                                 const std::string& field) {
    if (py::isinstance<py::str>(seq) || py::isinstance<py::bytes>(seq) || !py::isinstance<py::sequence>(seq))
        throw InputError(field, "expected a sequence of site names or indices");
    std::vector<int> out;
    const auto items = py::reinterpret_borrow<py::sequence>(seq);
    const std::size_t len = items.size();
    out.reserve(len);
    const int n = static_cast<int>(siteNames.size());
    for (std::size_t i = 0; i < len; ++i) {
        const std::string f = field + "[" + std::to_string(i) + "]";
        py::object item = items[i];
        if (py::isinstance<py::str>(item)) {
            const auto name = item.cast<std::string>();
            const auto it = std::find(siteNames.begin(), siteNames.end(), name);
            if (it == siteNames.end()) throw InputError(f, unknownSite(name, siteNames));
            out.push_back(static_cast<int>(it - siteNames.begin()));
        } else if (!py::isinstance<py::bool_>(item) && PyIndex_Check(item.ptr())) {
            // Python ints and anything with __index__ (numpy integers).
            auto index = py::reinterpret_steal<py::object>(PyNumber_Index(item.ptr()));
            if (!index) throw py::error_already_set();
            int overflow = 0;
            const long long v = PyLong_AsLongLongAndOverflow(index.ptr(), &overflow);
            if (overflow != 0 || v < 0 || v >= n)
                throw InputError(f, "site index " + py::str(index).cast<std::string>() + " out of range (0 to " +
                                        std::to_string(n - 1) + ")");
            out.push_back(static_cast<int>(v));
        } else {
            throw InputError(f, "expected a site name or index, got " +
                                    py::str(py::type::of(item).attr("__name__")).cast<std::string>());
        }
    }
    return out;
}

std::vector<std::string> namesOf(const std::vector<std::string>& siteNames, const std::vector<int>& sites) {
    std::vector<std::string> out;
    out.reserve(sites.size());
    for (int s : sites) out.push_back(siteNames.at(static_cast<std::size_t>(s)));
    return out;
}

}  // namespace missionplan::bindings
