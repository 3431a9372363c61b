"""missionplan: mission planning for service robots.

A mission is a sequence of tasks, each a Boolean formula over "eventually
visit site X"; a plan is the sequence of sites the robot drives to. The C++
core compiles missions, verifies plans and runs the memetic genetic algorithm
(Kala et al., CEC 2018) and the exact solvers.

>>> import missionplan as mp
>>> p = mp.Problem.from_json("examples/office.json")      # doctest: +SKIP
>>> r = mp.solve(p, seed=1)                               # doctest: +SKIP
>>> print(r.summary())                                    # doctest: +SKIP
"""

from ._core import Progress, SolveOptions, SolverResult
from .config import Config, load_config
from .errors import InputError, LimitReached, MissionSyntaxError
from .mission import Formula, Mission, MissionRest, Task, compile_mission
from .planning import PlannedMission, RoadmapCache, ScenarioPlanner, plan_scenario
from .poses import Pose, Visit
from .problem import Problem
from .result import HistoryEntry, Result
from .scenario import Scenario, ScenarioError, load_scenario
from .solve import solve
from .stop import (
    AnyOf,
    MaxEvaluations,
    MaxGenerations,
    MaxRuntime,
    NoImprovement,
    SearchStatus,
    StoppingCriterion,
)
from .verify import Verification, verify, verify_reference

try:
    from ._core import __version__
except ImportError:  # pragma: no cover
    __version__ = "0.0.0"

__all__ = [
    "AnyOf",
    "Config",
    "Formula",
    "HistoryEntry",
    "InputError",
    "LimitReached",
    "MaxEvaluations",
    "MaxGenerations",
    "MaxRuntime",
    "Mission",
    "MissionRest",
    "MissionSyntaxError",
    "NoImprovement",
    "PlannedMission",
    "Pose",
    "Problem",
    "Progress",
    "Result",
    "RoadmapCache",
    "Scenario",
    "ScenarioError",
    "ScenarioPlanner",
    "SearchStatus",
    "SolveOptions",
    "SolverResult",
    "StoppingCriterion",
    "Task",
    "Verification",
    "Visit",
    "__version__",
    "compile_mission",
    "load_config",
    "load_scenario",
    "plan_scenario",
    "solve",
    "verify",
    "verify_reference",
]
