"""The scenario language: one text file holding the map (or inline
obstacles), the robot, its start, the sites and the mission.

>>> from missionplan.scenario import load_scenario
>>> sc = load_scenario("examples/office_mission7.mission")   # doctest: +SKIP
>>> sc.sites[0]                                               # doctest: +SKIP
Site(name='L1', x=4.0, y=12.0, heading=None)

The syntax is in docs/scenarios.md. Errors are :class:`ScenarioError`,
located ``FILE:LINE:COLUMN``; several in one file are one
:class:`ScenarioErrors` (its ``errors``, in file order).
"""

from .errors import Location, ScenarioError, ScenarioErrors
from .loader import load_scenario, parse_scenario
from .model import Box, PlannerSettings, Polygon, Scenario, Site, TaskLine

__all__ = [
    "Box",
    "Location",
    "PlannerSettings",
    "Polygon",
    "Scenario",
    "ScenarioError",
    "ScenarioErrors",
    "Site",
    "TaskLine",
    "load_scenario",
    "parse_scenario",
]
