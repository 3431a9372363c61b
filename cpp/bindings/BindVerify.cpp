// verify and verify_reference: the spec's satisfaction rule, incremental and
// the paper's Algorithm 2 (direct), on plans given by names or indices.

#include <pybind11/stl.h>

#include <optional>

#include "bindings/Bind.h"
#include "bindings/Convert.h"
#include "common/Error.h"
#include "mission/Verifier.h"
#include "problem/Problem.h"

namespace py = pybind11;

namespace missionplan::bindings {

namespace {

std::vector<std::optional<long>> completionOf(const Verification& v) {
    std::vector<std::optional<long>> out;
    out.reserve(v.completion.size());
    for (long c : v.completion) out.push_back(c < 0 ? std::nullopt : std::optional<long>(c));
    return out;
}

}  // namespace

void bindVerify(py::module_& m) {
    py::class_<Verification>(m, "Verification", "What the verifier found for a plan.")
        .def_readonly("valid", &Verification::valid, "v_k is finite and no avoided site occurs up to v_k.")
        .def_property_readonly(
            "cost",
            [](const Verification& v) -> std::optional<double> {
                return v.valid ? std::optional(v.cost) : std::nullopt;
            },
            "The cost of the trimmed plan, or None when the plan is not valid.")
        .def_readonly("progress_cost", &Verification::cost,
                      "Valid: the cost. Invalid: the cost up to where the last completed task finished.")
        .def_readonly("tasks_completed", &Verification::tasksCompleted,
                      "Tasks completed in order (only those finished before any visit to an avoided site).")
        .def_readonly("length", &Verification::length, "Valid: v_k, the trimmed length. Invalid: v_{tasks_completed}.")
        .def_readonly("visited_avoided", &Verification::visitedAvoided)
        .def_property_readonly("completion", &completionOf,
                               "v_i per task: 1-based plan position, 0 = done before any visit, None = never.")
        .def("__repr__", [](const Verification& v) {
            std::string s = "Verification(valid=" + std::string(v.valid ? "True" : "False");
            s += ", cost=" + (v.valid ? py::repr(py::float_(v.cost)).cast<std::string>() : std::string("None"));
            s += ", tasks_completed=" + std::to_string(v.tasksCompleted) + ", length=" + std::to_string(v.length) + ")";
            return s;
        });

    m.def(
        "verify",
        [](const Problem& problem, const py::object& plan, int repeats) {
            const std::vector<int> idx = sitesFromPython(plan, problem.sites(), "plan");
            if (repeats < 1) throw InputError("repeats", "must be >= 1");
            Verifier verifier(problem.mission(), problem.costs());
            return verifier.verify(idx, repeats);
        },
        py::arg("problem"), py::arg("plan"), py::arg("repeats") = 1,
        "Verifies a plan (site names or indices), optionally repeated (the GA's genome decoding).");
    m.def(
        "verify_reference",
        [](const Problem& problem, const py::object& plan) {
            const std::vector<int> idx = sitesFromPython(plan, problem.sites(), "plan");
            return verifyReference(problem.mission(), problem.costs(), idx);
        },
        py::arg("problem"), py::arg("plan"), "The paper's Algorithm 2, implemented directly (for tests).");
}

}  // namespace missionplan::bindings
