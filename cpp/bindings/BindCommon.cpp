// Exceptions. The classes live in missionplan/errors.py (so Python code can
// raise them with a field too); the core's exceptions are translated into them
// with their field, reason and column.

#include "bindings/Bind.h"
#include "common/Error.h"
#include "common/Limits.h"

namespace py = pybind11;

namespace missionplan::bindings {

namespace {

// Borrowed for the life of the interpreter (the module keeps them alive too).
PyObject* inputErrorType = nullptr;
PyObject* syntaxErrorType = nullptr;
PyObject* limitReachedType = nullptr;

void raise(PyObject* type, const py::object& instance) { PyErr_SetObject(type, instance.ptr()); }

}  // namespace

void bindCommon(py::module_& m) {
    py::module_ errors = py::module_::import("missionplan.errors");
    py::object inputError = errors.attr("InputError");
    py::object syntaxError = errors.attr("MissionSyntaxError");
    py::object limitReached = errors.attr("LimitReached");
    m.attr("InputError") = inputError;
    m.attr("MissionSyntaxError") = syntaxError;
    m.attr("LimitReached") = limitReached;
    inputErrorType = inputError.inc_ref().ptr();
    syntaxErrorType = syntaxError.inc_ref().ptr();
    limitReachedType = limitReached.inc_ref().ptr();

    // The input limits (cpp/common/Limits.h), for the checks Python makes
    // itself and for docs/limits.md's test.
    py::dict lim;
    lim["mission_bytes"] = limits::kMaxMissionBytes;
    lim["mission_nesting"] = limits::kMaxMissionNesting;
    lim["tasks"] = limits::kMaxTasks;
    lim["sites"] = limits::kMaxSites;
    lim["population"] = limits::kMaxPopulation;
    lim["genome_length"] = limits::kMaxGenomeLength;
    lim["genome_cells"] = limits::kMaxGenomeCells;
    lim["milestones"] = limits::kMaxMilestones;
    lim["k_neighbors"] = limits::kMaxNeighbors;
    lim["map_pixels"] = limits::kMaxMapPixels;
    lim["obstacle_blocks"] = limits::kMaxObstacleShapes;
    lim["json_depth"] = limits::kMaxJsonDepth;
    lim["history"] = limits::kMaxHistory;
    lim["seed"] = limits::kMaxSeed;
    m.attr("limits") = py::module_::import("types").attr("MappingProxyType")(lim);

    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const SyntaxError& e) {
            py::object cls = py::reinterpret_borrow<py::object>(syntaxErrorType);
            raise(syntaxErrorType, cls(e.what(), e.field(), e.reason(), py::none(), e.column()));
        } catch (const InputError& e) {
            py::object cls = py::reinterpret_borrow<py::object>(inputErrorType);
            raise(inputErrorType, cls(e.what(), e.field(), e.reason()));
        } catch (const LimitReached& e) {
            PyErr_SetString(limitReachedType, e.what());
        }
    });
}

}  // namespace missionplan::bindings
