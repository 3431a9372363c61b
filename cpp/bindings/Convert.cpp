#include "bindings/Convert.h"

#include <algorithm>

#include "common/Error.h"
#include "common/Suggest.h"

namespace py = pybind11;

namespace missionplan::bindings {

namespace {

// The compiler's rule (common/Suggest.h), so every front end suggests alike.
std::string unknownSite(const std::string& name, const std::vector<std::string>& siteNames) {
    return "unknown site '" + name + "'" + didYouMean(name, siteNames);
}

}  // namespace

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
