// Problem: sites, travel costs and a compiled mission. Costs come out as
// numpy arrays (copies: the core's matrix is immutable).
//
// The problem JSON (missionplan.problem/1) is read and written by the core
// (problem/ProblemIO.h) for every front end: from a file's text, from a
// Python dict (converted to a JSON document at this boundary, see
// Convert.h), and back to a dict. Metadata keys ("name", "description",
// "comment", "x-...") are the front end's to keep: the readers return them
// beside the Problem.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <memory>
#include <optional>

#include "bindings/Bind.h"
#include "bindings/Convert.h"
#include "common/Error.h"
#include "problem/Problem.h"
#include "problem/ProblemIO.h"

namespace py = pybind11;

namespace missionplan::bindings {

namespace {

// The document's metadata keys and their values, in the document's order.
py::dict metadataOf(const py::handle& data) {
    py::dict out;
    for (const py::handle item : py::reinterpret_borrow<py::iterable>(data.attr("items")())) {
        const auto pair = py::reinterpret_borrow<py::tuple>(item);
        if (py::isinstance<py::str>(pair[0]) && isProblemMetadataKey(pair[0].cast<std::string>()))
            out[pair[0]] = pair[1];
    }
    return out;
}

// The metadata of a parsed file, in the file's order (nlohmann::json sorts
// the keys of its objects: the metadata is parsed again, alone, as
// ordered_json; the other values are discarded as they are read).
py::dict metadataOf(const nlohmann::json& j, const std::string& text) {
    if (!j.is_object() ||
        std::none_of(j.items().begin(), j.items().end(), [](const auto& kv) { return isProblemMetadataKey(kv.key()); }))
        return py::dict();
    using ordered = nlohmann::ordered_json;
    const ordered metadata = ordered::parse(text, [](int depth, ordered::parse_event_t event, ordered& parsed) {
        return !(depth == 1 && event == ordered::parse_event_t::key) || isProblemMetadataKey(parsed.get<std::string>());
    });
    return pythonFromJson(metadata);
}

}  // namespace

void bindProblem(py::module_& m) {
    m.def(
        "problem_from_dict",
        [](const py::object& data) {
            // Metadata values are not converted: the reader ignores them, and
            // they are given back as they are.
            const nlohmann::json j = jsonFromPython(data, "", isProblemMetadataKey);
            Problem problem = problemFromJson(j);
            py::dict metadata = j.is_object() ? metadataOf(data) : py::dict();
            return py::make_tuple(std::move(problem), std::move(metadata));
        },
        py::arg("data"),
        "(Problem, metadata) from a parsed missionplan.problem/1 document (a Mapping; numpy arrays and scalars "
        "are taken as JSON arrays and numbers). Raises InputError naming the field.");
    m.def(
        "problem_from_json_text",
        [](const py::bytes& text, const std::string& path) {
            const std::string bytes = text;
            nlohmann::json j;
            std::optional<Problem> problem;
            {
                py::gil_scoped_release release;
                j = parseProblemText(bytes, path);
                problem.emplace(problemFromJson(j));
            }
            return py::make_tuple(std::move(*problem), metadataOf(j, bytes));
        },
        py::arg("text"), py::arg("path"),
        "(Problem, metadata) from the bytes of a problem file named path. Raises InputError without the path: "
        "'line L, column C: reason' for JSON syntax, else naming the field.");

    py::class_<Problem>(m, "Problem", "A matrix-level mission problem: sites, travel costs and a compiled mission.")
        .def(py::init<std::vector<std::string>, std::vector<double>, std::vector<std::vector<double>>, std::string,
                      std::vector<std::string>>(),
             py::arg("sites"), py::arg("start_costs"), py::arg("costs"), py::arg("mission"),
             py::arg("avoid") = std::vector<std::string>{},
             "Validates everything and compiles the mission; raises InputError naming the field.")
        .def_static(
            "from_matrix",
            [](std::vector<std::string> sites,
               const py::array_t<double, py::array::c_style | py::array::forcecast>& startCosts,
               const py::array_t<double, py::array::c_style | py::array::forcecast>& costs, std::string mission,
               std::vector<std::string> avoid) {
                // A 5,000-site matrix from numpy without 25 million Python floats.
                if (startCosts.ndim() != 1) throw InputError("start_costs", "expected a 1-D array");
                if (costs.ndim() != 2) throw InputError("costs", "expected an n x n array");
                std::vector<double> sc(startCosts.data(), startCosts.data() + startCosts.size());
                const auto rows = static_cast<std::size_t>(costs.shape(0)),
                           cols = static_cast<std::size_t>(costs.shape(1));
                std::vector<std::vector<double>> c(rows);
                for (std::size_t i = 0; i < rows; ++i)
                    c[i].assign(costs.data() + i * cols, costs.data() + (i + 1) * cols);
                return Problem(std::move(sites), std::move(sc), std::move(c), std::move(mission), std::move(avoid));
            },
            py::arg("sites"), py::arg("start_costs"), py::arg("costs"), py::arg("mission"),
            py::arg("avoid") = std::vector<std::string>{}, "As the constructor, from numpy arrays.")
        .def_static("from_coordinates", &Problem::fromCoordinates, py::arg("sites"), py::arg("start"),
                    py::arg("coordinates"), py::arg("mission"), py::arg("avoid") = std::vector<std::string>{},
                    "Euclidean costs from the start point and the sites' coordinates.")
        .def_property_readonly("sites", &Problem::sites)
        .def_property_readonly("num_sites", &Problem::numSites)
        .def_property_readonly("start_costs",
                               [](const Problem& p) {
                                   const auto& s = p.costs().startCosts();
                                   return py::array_t<double>(static_cast<py::ssize_t>(s.size()), s.data());
                               })
        .def_property_readonly("costs",
                               [](const Problem& p) {
                                   const auto n = static_cast<py::ssize_t>(p.numSites());
                                   return py::array_t<double>({n, n}, p.costs().costs().data());
                               })
        .def_property_readonly(
            "mission", [](const Problem& p) { return std::make_shared<Mission>(p.mission()); },
            "The compiled mission (a copy).")
        .def_property_readonly("mission_text", &Problem::missionText)
        .def_property_readonly("avoid", &Problem::avoidNames)
        .def_property_readonly("start", &Problem::start, "(x, y) when built from coordinates, else None.")
        .def_property_readonly("coordinates", &Problem::coordinates,
                               "Site coordinates when built from coordinates, else [].")
        .def_property_readonly("warnings", [](const Problem& p) { return p.mission().warnings(); })
        .def(
            "to_dict", [](const Problem& p) { return pythonFromJson(problemToJson(p)); },
            "The problem in the spec's format (missionplan.problem/1, keys in the spec's order).")
        .def(
            "site_index",
            [](const Problem& p, const std::string& name) -> std::optional<int> {
                const int i = p.siteIndex(name);
                if (i < 0) return std::nullopt;
                return i;
            },
            py::arg("name"), "Index of a site by name, or None.")
        .def(
            "plan_indices",
            [](const Problem& p, const py::object& plan) { return sitesFromPython(plan, p.sites(), "plan"); },
            py::arg("plan"), "Site indices of a plan given by names or indices (InputError for unknown sites).")
        .def(
            "leg_costs",
            [](const Problem& p, const py::object& plan) {
                std::vector<double> legs;
                int prev = -1;
                for (int s : sitesFromPython(plan, p.sites(), "plan")) {
                    legs.push_back(p.costs().leg(prev, s));
                    prev = s;
                }
                return legs;
            },
            py::arg("plan"), "The cost of each leg of driving S, plan[0], plan[1], ...")
        .def(
            "plan_cost",
            [](const Problem& p, const py::object& plan) {
                const auto idx = sitesFromPython(plan, p.sites(), "plan");
                return p.costs().planCost(idx.data(), idx.size());
            },
            py::arg("plan"), "The cost of driving S, plan[0], plan[1], ... (0 for an empty plan).")
        .def("__repr__", [](const Problem& p) {
            return "<Problem with " + std::to_string(p.numSites()) + " site(s), mission " +
                   py::repr(py::str(p.missionText())).cast<std::string>() + ">";
        });
}

}  // namespace missionplan::bindings
