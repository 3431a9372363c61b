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
#include "mission/Formula.h"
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

/// One node of a formula seen from Python: it keeps the formula and its
/// mission (for the site names) alive.
struct FormulaRef {
    std::shared_ptr<const Mission> mission;
    std::shared_ptr<const Formula> formula;
    int node;
    const Formula::Node& get() const { return formula->node(node); }
};

FormulaRef rootOf(const std::shared_ptr<const Mission>& mission, Formula f) {
    auto shared = std::make_shared<const Formula>(std::move(f));
    const int root = shared->root();
    return {mission, std::move(shared), root};
}

const char* kindName(Formula::Kind k) {
    switch (k) {
        case Formula::Kind::Atom:
            return "atom";
        case Formula::Kind::Not:
            return "not";
        case Formula::Kind::And:
            return "and";
        case Formula::Kind::Or:
            return "or";
        case Formula::Kind::AtLeast:
            return "atleast";
        case Formula::Kind::Const:
            return "const";
    }
    return "?";
}

/// The rest of a mission seen from Python.
struct RestRef {
    std::shared_ptr<const Mission> mission;
    MissionRest rest;
};

std::vector<std::string> atomNames(const TaskRef& t) {
    std::vector<std::string> out;
    for (int s : t.task().atoms()) out.push_back(t.mission->siteNames()[static_cast<std::size_t>(s)]);
    return out;
}

}  // namespace

void bindMission(py::module_& m) {
    py::class_<FormulaRef>(m, "Formula",
                           "A task's formula (or what is left of it) as a tree: kind, site, k, value, operands.")
        .def_property_readonly(
            "kind", [](const FormulaRef& f) { return kindName(f.get().kind); },
            "'atom', 'not', 'and', 'or', 'atleast' or 'const'.")
        .def_property_readonly(
            "site",
            [](const FormulaRef& f) -> py::object {
                if (f.get().kind != Formula::Kind::Atom) return py::none();
                return py::str(f.mission->siteNames()[static_cast<std::size_t>(f.get().value)]);
            },
            "An atom's site name, else None.")
        .def_property_readonly(
            "site_index",
            [](const FormulaRef& f) -> py::object {
                return f.get().kind == Formula::Kind::Atom ? py::object(py::int_(f.get().value)) : py::none();
            },
            "An atom's site index, else None.")
        .def_property_readonly(
            "k",
            [](const FormulaRef& f) -> py::object {
                return f.get().kind == Formula::Kind::AtLeast ? py::object(py::int_(f.get().value)) : py::none();
            },
            "An atleast's threshold, else None.")
        .def_property_readonly(
            "value",
            [](const FormulaRef& f) -> py::object {
                return f.get().kind == Formula::Kind::Const ? py::object(py::bool_(f.get().value != 0)) : py::none();
            },
            "A constant's value, else None.")
        .def_property_readonly(
            "operands",
            [](const FormulaRef& f) {
                std::vector<FormulaRef> out;
                for (const int* it = f.formula->operandsBegin(f.node); it != f.formula->operandsEnd(f.node); ++it)
                    out.push_back({f.mission, f.formula, *it});
                return out;
            },
            "The operands (empty for an atom or a constant).")
        .def_property_readonly(
            "text", [](const FormulaRef& f) { return f.formula->text(f.mission->siteNames(), f.node); },
            "In the mission language, fully parenthesised, e.g. '((<>A1 & <>A2) | !<>L)'.")
        .def("__str__", [](const FormulaRef& f) { return f.formula->text(f.mission->siteNames(), f.node); })
        .def("__repr__", [](const FormulaRef& f) {
            return "Formula(" + py::repr(py::str(f.formula->text(f.mission->siteNames(), f.node))).cast<std::string>() +
                   ")";
        });

    py::class_<RestRef>(m, "MissionRest", "What is left of a mission after a prefix of visits (Mission.rest_after).")
        .def_property_readonly(
            "current", [](const RestRef& r) { return r.rest.current; },
            "Index of the current task = tasks completed (the number of tasks when all are done).")
        .def_property_readonly(
            "done", [](const RestRef& r) { return r.rest.done; }, "Every task is completed.")
        .def_property_readonly(
            "seen", [](const RestRef& r) { return namesOf(r.mission->siteNames(), r.rest.seen); },
            "Sites of the current task visited since the previous task was completed (by site index).")
        .def_property_readonly(
            "residual",
            [](const RestRef& r) -> py::object {
                if (r.rest.done) return py::none();
                return py::cast(rootOf(r.mission, r.rest.residual));
            },
            "The current task with the seen sites folded in as true (None when done).")
        .def_property_readonly(
            "remaining",
            [](const RestRef& r) {
                std::vector<FormulaRef> out;
                for (const Formula& f : r.rest.remaining) out.push_back(rootOf(r.mission, f));
                return out;
            },
            "The tasks after the current one.")
        .def_property_readonly(
            "impossible", [](const RestRef& r) { return r.rest.impossible(); },
            "The current task (or a later one) can no longer be made true.")
        .def_property_readonly(
            "text",
            [](const RestRef& r) -> py::object {
                std::string t = r.rest.text(r.mission->siteNames());
                return t.empty() ? py::none() : py::object(py::str(t));
            },
            "The rest as a mission text ('A ; B'), tasks already true left out; None when nothing is left or the "
            "rest is impossible.")
        .def("__repr__", [](const RestRef& r) {
            const std::string t = r.rest.text(r.mission->siteNames());
            return "MissionRest(current=" + std::to_string(r.rest.current) +
                   ", text=" + (t.empty() ? std::string("None") : py::repr(py::str(t)).cast<std::string>()) + ")";
        });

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
            "formula", [](const TaskRef& t) { return rootOf(t.mission, Formula::of(t.task())); },
            "The compiled program as a tree (Formula): one two-operand 'and'/'or' per '&'/'|', as compiled.")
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
        .def(
            "rest_after",
            [](const std::shared_ptr<Mission>& self, const py::object& visits) {
                const std::vector<int> idx = sitesFromPython(visits, self->siteNames(), "visits");
                return RestRef{self, self->restAfter(idx)};
            },
            py::arg("visits"),
            "What is left of the mission after the robot visited these sites (names or indices), in order: "
            "the current task, its residual formula, the later tasks.")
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
