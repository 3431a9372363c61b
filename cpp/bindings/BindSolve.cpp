// Stopping criteria, progress reports, results and solve().
//
// solve() runs with the GIL released. The progress callback takes the GIL,
// calls the Python callable (if any) and checks for signals, so Ctrl-C (a
// KeyboardInterrupt, from the signal or raised by the callable) stops the run
// and returns the best plan so far with interrupted set. Any other exception
// from the callable also stops the run and is re-raised once solve() returns.

#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <sstream>

#include "bindings/Bind.h"
#include "bindings/Convert.h"
#include "common/Error.h"
#include "solve/ResultIO.h"
#include "solve/Solve.h"
#include "solve/SolverOptions.h"
#include "solve/StoppingCriterion.h"

namespace py = pybind11;

namespace missionplan::bindings {

namespace {

using CriterionPtr = std::shared_ptr<StoppingCriterion>;

/// State shared by the progress callback and the binding; Python objects in it
/// are only touched with the GIL held.
struct CallbackState {
    py::object callable;        // None or a callable taking a Progress
    bool watchSignals = false;  // on the main thread: PyErr_CheckSignals can raise
    bool stop = false;          // once set, every later report says stop at once
    bool keyboardInterrupt = false;
    bool callableSaidStop = false;
    std::optional<py::error_already_set> error;

    // Called with the GIL held and a Python error set.
    void takeError() {
        py::error_already_set e;
        if (e.matches(PyExc_KeyboardInterrupt))
            keyboardInterrupt = true;
        else
            error = std::move(e);
        stop = true;
    }

    bool report(const Progress& p) {
        if (stop) return false;
        py::gil_scoped_acquire gil;
        if (!callable.is_none()) {
            try {
                py::object r = callable(p);
                if (r.ptr() == Py_False) {
                    callableSaidStop = true;
                    stop = true;
                    return false;
                }
            } catch (py::error_already_set& e) {
                e.restore();
                takeError();
                return false;
            }
        }
        if (watchSignals && PyErr_CheckSignals() != 0) {
            takeError();
            return false;
        }
        return true;
    }

    // The interrupt check inside a generation (on the calling thread only):
    // a Ctrl-C, without calling the callable.
    bool interrupted() {
        if (stop) return true;
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) takeError();
        return stop;
    }
};

bool onMainThread() {
    py::module_ threading = py::module_::import("threading");
    py::object mainIdent = threading.attr("main_thread")().attr("ident");
    py::object ident = threading.attr("get_ident")();
    return mainIdent.equal(ident);
}

Result solveFromPython(const Problem& problem, const SolveOptions& options, const py::object& progress,
                       const std::optional<CriterionPtr>& stop) {
    if (!progress.is_none() && !PyCallable_Check(progress.ptr()))
        throw InputError("progress", "must be a callable taking a Progress, or None");
    CallbackState state;
    state.callable = progress;
    state.watchSignals = onMainThread();
    ProgressCallback callback;
    if (!progress.is_none() || state.watchSignals) callback = [&state](const Progress& p) { return state.report(p); };
    InterruptCheck interrupted;
    if (state.watchSignals) interrupted = [&state] { return state.interrupted(); };

    Result r;
    {
        py::gil_scoped_release release;
        if (stop && *stop) {
            // A criterion object replaces the one the options would build;
            // everything else is exactly what solve() does.
            options.validate();
            if (options.solver != "ga") throw InputError("stop", "only the ga solver takes a stopping criterion");
            checkSatisfiable(problem);
            r = GeneticAlgorithm(problem, options.gaParams()).run(**stop, options.seed, callback, interrupted);
            r.seed = options.seed;
        } else {
            r = solve(problem, options, callback, interrupted);
        }
    }
    if (state.error) throw *state.error;
    // A Ctrl-C that arrived after the last report still counts: the caller
    // gets the finished result, marked interrupted, instead of losing it.
    if (state.watchSignals && !state.keyboardInterrupt && PyErr_CheckSignals() != 0) state.takeError();
    if (state.error) throw *state.error;
    if (state.keyboardInterrupt) {
        r.interrupted = true;
        r.stopReason = "interrupted (Ctrl-C)";
    } else if (state.callableSaidStop) {
        r.interrupted = true;
        r.stopReason = "stopped by the progress callback";
    }
    return r;
}

std::string costRepr(double c) { return std::isfinite(c) ? py::repr(py::float_(c)).cast<std::string>() : "inf"; }

void bindCriteria(py::module_& m) {
    py::class_<SearchStatus>(m, "SearchStatus", "What a stopping criterion looks at, once per generation.")
        .def(py::init([](int generation, std::uint64_t evaluations, double elapsed, int withoutImprovement) {
                 return SearchStatus{generation, evaluations, elapsed, withoutImprovement};
             }),
             py::arg("generation") = 0, py::arg("evaluations") = 0, py::arg("elapsed") = 0.0,
             py::arg("generations_without_improvement") = 0)
        .def_readwrite("generation", &SearchStatus::generation)
        .def_readwrite("evaluations", &SearchStatus::evaluations)
        .def_readwrite("elapsed", &SearchStatus::elapsed)
        .def_readwrite("generations_without_improvement", &SearchStatus::generationsWithoutImprovement);

    py::class_<StoppingCriterion, CriterionPtr>(m, "StoppingCriterion",
                                                "Base class of the stopping criteria; `a | b` stops when either does.")
        .def("should_stop", &StoppingCriterion::shouldStop, py::arg("status"))
        .def("__call__", &StoppingCriterion::shouldStop, py::arg("status"))
        .def("describe", &StoppingCriterion::describe)
        .def_property_readonly("uses_clock", &StoppingCriterion::usesClock,
                               "Whether the plan then depends on the machine's speed.")
        .def("__or__",
             [](const CriterionPtr& a, const CriterionPtr& b) -> CriterionPtr {
                 return std::make_shared<AnyOf>(std::vector<StoppingCriterionPtr>{a, b});
             })
        .def("__str__", &StoppingCriterion::describe)
        .def("__repr__", [](const StoppingCriterion& c) { return "<StoppingCriterion: " + c.describe() + ">"; });

    py::class_<MaxGenerations, StoppingCriterion, std::shared_ptr<MaxGenerations>>(m, "MaxGenerations")
        .def(py::init<int>(), py::arg("max_generations"))
        .def_property_readonly("max_generations", &MaxGenerations::limit);
    py::class_<MaxEvaluations, StoppingCriterion, std::shared_ptr<MaxEvaluations>>(m, "MaxEvaluations")
        .def(py::init([](long long n) {
                 if (n < 0) throw InputError("max_evaluations", "must be >= 0");
                 return std::make_shared<MaxEvaluations>(static_cast<std::uint64_t>(n));
             }),
             py::arg("max_evaluations"));
    py::class_<MaxRuntime, StoppingCriterion, std::shared_ptr<MaxRuntime>>(m, "MaxRuntime")
        .def(py::init<double>(), py::arg("max_runtime"))
        .def_property_readonly("max_runtime", &MaxRuntime::seconds);
    py::class_<NoImprovement, StoppingCriterion, std::shared_ptr<NoImprovement>>(m, "NoImprovement")
        .def(py::init<int>(), py::arg("max_generations"));
    py::class_<AnyOf, StoppingCriterion, std::shared_ptr<AnyOf>>(m, "AnyOf")
        .def(py::init([](const std::vector<CriterionPtr>& criteria) {
                 return std::make_shared<AnyOf>(std::vector<StoppingCriterionPtr>(criteria.begin(), criteria.end()));
             }),
             py::arg("criteria"))
        .def("reason", &AnyOf::reason, py::arg("status"), "The description of the first criterion that says stop.");
}

}  // namespace

void bindSolve(py::module_& m) {
    bindCriteria(m);

    py::class_<Progress>(m, "Progress", "One progress report / one line of the convergence history.")
        .def_readonly("generation", &Progress::generation, "GA generation, or the exact solver's report number.")
        .def_readonly("best_cost", &Progress::bestCost, "Best valid cost so far (inf when none).")
        .def_readonly("best_tasks_completed", &Progress::bestTasksCompleted)
        .def_readonly("valid_count", &Progress::validCount, "Valid individuals in the population (GA).")
        .def_readonly("elapsed", &Progress::elapsed, "Seconds since the start of the solve.")
        .def_readonly("evaluations", &Progress::evaluations, "Plan evaluations (GA) or states expanded (exact).")
        .def("__repr__", [](const Progress& p) {
            std::ostringstream os;
            os << "Progress(generation=" << p.generation << ", best_cost=" << costRepr(p.bestCost)
               << ", valid_count=" << p.validCount
               << ", elapsed=" << py::repr(py::float_(p.elapsed)).cast<std::string>()
               << ", evaluations=" << p.evaluations << ")";
            return os.str();
        });

    py::class_<Result>(m, "SolverResult", "What a solver returns (plan as site indices; cost inf when invalid).")
        .def_readonly("solver", &Result::solver)
        .def_readonly("valid", &Result::valid)
        .def_readonly("cost", &Result::cost)
        .def_readonly("plan", &Result::plan)
        .def_readonly("optimal", &Result::optimal)
        .def_readonly("proved_infeasible", &Result::provedInfeasible)
        .def_readonly("tasks_completed", &Result::tasksCompleted)
        .def_readonly("seed", &Result::seed)
        .def_readonly("time_s", &Result::timeS)
        .def_readonly("first_valid_s", &Result::firstValidS,
                      "Seconds to the first valid plan the solver held (negative when none).")
        .def_readonly("evaluations", &Result::evaluations)
        .def_readonly("states", &Result::states)
        .def_readonly("generations", &Result::generations)
        .def_readonly("interrupted", &Result::interrupted)
        .def_readonly("stop_reason", &Result::stopReason)
        .def_readonly("history", &Result::history)
        .def("__repr__", [](const Result& r) {
            return "<SolverResult " + r.solver + ": " +
                   (r.valid ? "cost " + costRepr(r.cost) : std::string("no valid plan")) + ">";
        });

    py::class_<SolveOptions>(m, "SolveOptions",
                             "Options of solve(), the one entry point both command lines and Python call.")
        .def(py::init([](std::string solver, std::string preset, std::uint64_t seed, double timeLimit, int generations,
                         int population, int genomeLength, int noImprovement, std::uint64_t maxStates, int threads) {
                 SolveOptions o;
                 o.solver = std::move(solver);
                 o.preset = std::move(preset);
                 o.seed = seed;
                 o.timeLimit = timeLimit;
                 o.generations = generations;
                 o.population = population;
                 o.genomeLength = genomeLength;
                 o.noImprovement = noImprovement;
                 o.maxStates = maxStates;
                 o.threads = threads;
                 return o;
             }),
             py::arg("solver") = "auto", py::arg("preset") = "default", py::arg("seed") = 1,
             py::arg("time_limit") = std::numeric_limits<double>::infinity(), py::arg("generations") = -1,
             py::arg("population") = -1, py::arg("genome_length") = -1, py::arg("no_improvement") = -1,
             py::arg("max_states") = 0, py::arg("threads") = 1)
        .def_readwrite("solver", &SolveOptions::solver)
        .def_readwrite("preset", &SolveOptions::preset)
        .def_readwrite("seed", &SolveOptions::seed)
        .def_readwrite("time_limit", &SolveOptions::timeLimit)
        .def_readwrite("generations", &SolveOptions::generations)
        .def_readwrite("population", &SolveOptions::population)
        .def_readwrite("genome_length", &SolveOptions::genomeLength)
        .def_readwrite("no_improvement", &SolveOptions::noImprovement)
        .def_readwrite("max_states", &SolveOptions::maxStates)
        .def_readwrite("threads", &SolveOptions::threads)
        .def("validate", &SolveOptions::validate,
             "Raises InputError naming the option by its keyword ('seed', 'time_limit', ...).")
        .def(
            "stopping_criterion",
            [](const SolveOptions& o) { return std::const_pointer_cast<StoppingCriterion>(o.stoppingCriterion()); },
            "The GA's stopping criterion from generations / time limit / no-improvement.");

    // The one table of solver options (solve/SolverOptions.h): Python builds
    // its argparse flags and checks solve()'s keywords from it.
    py::class_<SolverOption>(m, "SolverOption",
                             "One solver option: keyword, flag, kind, choices, default, range and help.")
        .def_readonly("keyword", &SolverOption::keyword)
        .def_readonly("flag", &SolverOption::flag)
        .def_property_readonly("kind",
                               [](const SolverOption& o) {
                                   switch (o.kind) {
                                       case SolverOptionKind::Choice:
                                           return "choice";
                                       case SolverOptionKind::Integer:
                                           return "integer";
                                       case SolverOptionKind::Number:
                                           break;
                                   }
                                   return "number";
                               })
        .def_property_readonly("choices",
                               [](const SolverOption& o) {
                                   py::tuple t(o.choices.size());
                                   for (std::size_t i = 0; i < o.choices.size(); ++i) t[i] = py::str(o.choices[i]);
                                   return t;
                               })
        .def_property_readonly("default",
                               [](const SolverOption& o) -> py::object {
                                   if (o.defaultValue.empty()) return py::none();
                                   if (o.kind == SolverOptionKind::Choice) return py::str(o.defaultValue);
                                   if (o.kind == SolverOptionKind::Integer) return py::int_(py::str(o.defaultValue));
                                   return py::float_(std::stod(o.defaultValue));
                               })
        .def_property_readonly("minimum",
                               [](const SolverOption& o) -> py::object {
                                   if (o.kind == SolverOptionKind::Choice) return py::none();
                                   if (o.kind == SolverOptionKind::Integer)
                                       return py::int_(static_cast<long long>(o.minimum));
                                   return py::float_(o.minimum);
                               })
        .def_readonly("exclusive_minimum", &SolverOption::exclusiveMinimum)
        .def_property_readonly("maximum",
                               [](const SolverOption& o) -> py::object {
                                   if (o.kind != SolverOptionKind::Integer) return py::none();
                                   return py::int_(o.maximum);
                               })
        .def_readonly("unit", &SolverOption::unit)
        .def_property_readonly("metavar",
                               [](const SolverOption& o) -> py::object {
                                   return o.metavar.empty() ? py::object(py::none()) : py::str(o.metavar);
                               })
        .def_readonly("help", &SolverOption::help)
        .def("__repr__", [](const SolverOption& o) { return "<SolverOption " + o.keyword + " " + o.flag + ">"; });
    m.def(
        "solver_options", [] { return std::vector<SolverOption>(solverOptions()); },
        "Every solver option, in the order the command lines list them (cpp/solve/SolverOptions.h).");

    m.def(
        "result_to_dict",
        [](const py::object& result) {
            // A missionplan.Result: cost and first_valid_s are None when absent,
            // selected_by None unless "auto" chose, plan the site names.
            Result r;
            r.valid = result.attr("valid").cast<bool>();
            const py::object cost = result.attr("cost");
            if (!cost.is_none()) r.cost = cost.cast<double>();
            r.solver = result.attr("solver").cast<std::string>();
            r.optimal = result.attr("optimal").cast<bool>();
            r.provedInfeasible = result.attr("proved_infeasible").cast<bool>();
            r.tasksCompleted = result.attr("tasks_completed").cast<int>();
            r.seed = result.attr("seed").cast<std::uint64_t>();
            r.timeS = result.attr("time_s").cast<double>();
            const py::object firstValid = result.attr("first_valid_s");
            if (!firstValid.is_none()) r.firstValidS = firstValid.cast<double>();
            r.evaluations = result.attr("evaluations").cast<std::uint64_t>();
            r.states = result.attr("states").cast<std::uint64_t>();
            r.generations = result.attr("generations").cast<int>();
            r.interrupted = result.attr("interrupted").cast<bool>();
            r.stopReason = result.attr("stop_reason").cast<std::string>();
            const py::object selectedBy = result.attr("selected_by");
            if (!selectedBy.is_none()) r.selectedBy = selectedBy.cast<std::string>();
            const auto plan = result.attr("plan").cast<std::vector<std::string>>();
            return pythonFromJson(resultToJson(r, plan));
        },
        py::arg("result"),
        "The result JSON (missionplan.result/1) of a missionplan.Result as a dict: the core's writer, the keys "
        "in the spec's order, exactly as missionplan-cli writes them.");

    m.def("solve", &solveFromPython, py::arg("problem"), py::arg("options") = SolveOptions{},
          py::arg("progress") = py::none(), py::arg("stop") = py::none(),
          "Runs the solver with the GIL released. `progress(Progress)` is called once per report; returning False "
          "or raising KeyboardInterrupt stops the run (the best plan so far is returned, interrupted=True). "
          "`stop` replaces the GA's stopping criterion.");
}

}  // namespace missionplan::bindings
