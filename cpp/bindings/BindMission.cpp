// Task, Mission and compile_mission. Formulas are compiled here, by the core,
// never by a second parser in Python.

#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "bindings/Bind.h"
#include "bindings/Convert.h"
#include "common/Error.h"
#include "common/Suggest.h"
#include "mission/Compiler.h"
#include "mission/Mission.h"

namespace py = pybind11;

namespace missionplan::bindings {

namespace {

/// A task seen from Python: it keeps its mission alive and knows the site
/// names, so atoms and the postfix program read as names.
struct TaskRef {
    std::shared_ptr<const Mission> mission;
    int index;
    const Task& task() const { return mission->task(index); }
};

std::vector<std::string> atomNames(const TaskRef& t) {
    std::vector<std::string> out;
    for (int s : t.task().atoms()) out.push_back(t.mission->siteNames()[static_cast<std::size_t>(s)]);
    return out;
}

}  // namespace

void bindMission(py::module_& m) {
    py::class_<TaskRef>(m, "Task", "One task of a mission: a Boolean formula over 'eventually visit site X'.")
        .def_property_readonly(
            "index", [](const TaskRef& t) { return t.index; }, "0-based position in the mission.")
        .def_property_readonly(
            "text", [](const TaskRef& t) { return t.task().text(); }, "The task's source text.")
        .def_property_readonly("atoms", &atomNames, "Distinct sites the task names, in order of first appearance.")
        .def_property_readonly("atom_indices", [](const TaskRef& t) { return t.task().atoms(); })
        .def_property_readonly(
            "column", [](const TaskRef& t) { return t.task().column(); },
            "1-based column of the task's first character in the mission text (0 if unknown).")
        .def_property_readonly(
            "atom_columns", [](const TaskRef& t) { return t.task().atomColumns(); },
            "1-based column of each atom's first occurrence in the mission text.")
        .def_property_readonly(
            "postfix", [](const TaskRef& t) { return t.task().postfixString(t.mission->siteNames()); },
            "The compiled postfix program, e.g. 'A1 A2 | R1 &'.")
        .def_property_readonly(
            "true_on_empty", [](const TaskRef& t) { return t.task().trueOnEmpty(); },
            "Whether the task already holds with nothing visited (then it is done at once).")
        .def_property_readonly(
            "satisfiable", [](const TaskRef& t) { return t.task().satisfiable(t.mission->forcedFalse(t.index)); },
            "Whether some choice of visited sites makes the task true (avoided sites count as never visited).")
        .def("__repr__",
             [](const TaskRef& t) { return "Task(" + py::repr(py::str(t.task().text())).cast<std::string>() + ")"; });

    py::class_<Mission, std::shared_ptr<Mission>>(m, "Mission",
                                                  "A sequence of tasks done in order, plus globally avoided sites.")
        .def_property_readonly("num_tasks", &Mission::numTasks)
        .def_property_readonly("tasks",
                               [](const std::shared_ptr<Mission>& self) {
                                   std::vector<TaskRef> out;
                                   for (int i = 0; i < self->numTasks(); ++i) out.push_back({self, i});
                                   return out;
                               })
        .def(
            "task",
            [](const std::shared_ptr<Mission>& self, int i) {
                if (i < 0) i += self->numTasks();
                if (i < 0 || i >= self->numTasks()) throw py::index_error("task index out of range");
                return TaskRef{self, i};
            },
            py::arg("index"))
        .def("__len__", &Mission::numTasks)
        .def_property_readonly("site_names", &Mission::siteNames)
        .def_property_readonly("num_sites", &Mission::numSites)
        .def_property_readonly(
            "avoid", [](const Mission& self) { return namesOf(self.siteNames(), self.avoid()); },
            "Names of the globally avoided sites.")
        .def_property_readonly("avoid_indices", &Mission::avoid)
        .def_property_readonly(
            "named_sites", [](const Mission& self) { return namesOf(self.siteNames(), self.namedSites()); },
            "Distinct sites named by any task, by index, without the avoided ones.")
        .def_property_readonly("named_site_indices", &Mission::namedSites)
        .def_property_readonly("warnings", &Mission::warnings, "Warnings from compilation.")
        .def_property_readonly(
            "first_unsatisfiable_task",
            [](const Mission& self) -> py::object {
                const int t = self.firstUnsatisfiableTask();
                return t < 0 ? py::none() : py::object(py::int_(t));
            },
            "0-based index of the first task that can never be true, or None.")
        .def("__repr__", [](const Mission& self) {
            return "<Mission with " + std::to_string(self.numTasks()) + " task(s) over " +
                   std::to_string(self.numSites()) + " site(s)>";
        });

    m.def(
        "closest_name",
        [](const std::string& name, const std::vector<std::string>& candidates) -> py::object {
            const std::string guess = closestName(name, candidates);
            return guess.empty() ? py::none() : py::object(py::str(guess));
        },
        py::arg("name"), py::arg("candidates"),
        "The candidate closest to name (case, transpositions, edit distance; the rule of the mission compiler's "
        "'did you mean'), or None when none is reasonably close.");

    m.def(
        "compile_mission",
        [](const std::string& text, const std::vector<std::string>& sites, const py::object& avoid) {
            std::vector<int> avoidIdx = sitesFromPython(avoid, sites, "avoid");
            py::gil_scoped_release release;
            return std::make_shared<Mission>(compileMission(text, sites, avoidIdx));
        },
        py::arg("text"), py::arg("sites"), py::arg("avoid") = py::tuple(),
        "Compiles a mission formula over the given site names. Raises MissionSyntaxError or InputError.");
}

}  // namespace missionplan::bindings
