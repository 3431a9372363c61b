"""Messages that teach (issue 14): the spellings of temporal logic, "did you
mean", errors at the right line and column, every error of a scenario, and
the command to use for the other kind of file."""

from __future__ import annotations

import json

import pytest
from prop_support import CLIS, DATA, EXAMPLES, run_cli

import missionplan as mp
from missionplan.scenario import ScenarioError, ScenarioErrors, parse_scenario
from missionplan.scenario.parser import MAX_ERRORS

SITES = ["MAIL", "KITCHEN", "WET", "DOCK"]

OFFICE = """\
bounds: 0 0 10 10
robot radius: 0.2
start: 1 1
site MAIL: 2 2
site KITCHEN: 8 8
site WET: 5 5
site DOCK: 1 9
"""


def parse(text: str):
    return parse_scenario(text, "office.mission")


def syntax_error(text: str, sites=SITES) -> mp.MissionSyntaxError:
    with pytest.raises(mp.MissionSyntaxError) as e:
        mp.compile_mission(text, sites)
    return e.value


# -- spellings from temporal logic (compiled by the core) -----------------------


def test_implication_and_equivalence_are_boolean_operators_in_a_task():
    m = mp.compile_mission("MAIL -> KITCHEN", SITES)
    assert m.num_tasks == 1
    expected = mp.compile_mission("!MAIL | KITCHEN", SITES).tasks[0].postfix
    assert m.tasks[0].postfix == expected
    # Done at once (MAIL is not visited), and the user who meant "then" is told.
    assert m.tasks[0].true_on_empty
    assert m.warnings == [
        "column 6: 'MAIL -> KITCHEN' is an implication, true when MAIL is not visited, so this "
        "task is done at once, with nothing visited; to visit MAIL and then KITCHEN, write "
        "'MAIL ; KITCHEN'"
    ]
    iff = mp.compile_mission("MAIL <-> KITCHEN", SITES).tasks[0].postfix
    both = mp.compile_mission("(MAIL & KITCHEN) | (!MAIL & !KITCHEN)", SITES).tasks[0].postfix
    assert iff == both


@pytest.mark.parametrize(
    "text", ["G !WET & F MAIL", "[] !WET ; MAIL", "always not WET ; MAIL", "MAIL ; G ~WET"]
)
def test_always_not_is_avoid(text):
    m = mp.compile_mission(text, SITES)
    assert [t.atoms for t in m.tasks] == [["MAIL"]]
    assert m.avoid == ["WET"]


@pytest.mark.parametrize(
    ("text", "column", "fragment"),
    [
        (
            "!KITCHEN U MAIL",
            10,
            "'U' (until) is not part of the mission language; to reach MAIL without visiting "
            "KITCHEN on the way, write the task 'MAIL & !KITCHEN'",
        ),
        ("[]", 3, "expected a negated site after '[]' (always), as in '[] !WET'"),
        ("MAIL R KITCHEN", 6, "'R' (release) is not part of the mission language; write the"),
        ("X MAIL", 1, "'X' (next) is not part of the mission language"),
        ("MAIL | G !WET", 8, "cannot appear under '|'"),
        ("MAIL ; KITCHEN & G !WET", 18, "would mean 'from here on'"),
        ("G MAIL", 1, "'G' (always) is accepted only before negated sites"),
        ("MIAL", 1, "unknown site 'MIAL'; did you mean 'MAIL'?"),
        ("(MAIL & KITCHEN ; DOCK", 1, "this '(' is never closed: missing ')' before ';' at col"),
    ],
)
def test_errors_name_the_operator_and_what_to_write(text, column, fragment):
    e = syntax_error(text)
    assert e.column == column, str(e)
    assert fragment in str(e), str(e)


def test_closest_name_is_the_compilers_rule():
    from missionplan._core import closest_name

    assert closest_name("MIAL", SITES) == "MAIL"  # a transposition counts 1
    assert closest_name("kitchen", SITES) == "KITCHEN"
    assert closest_name("GARDEN", SITES) is None


# -- scenario files: lines, columns, every error ---------------------------------


@pytest.mark.parametrize(
    ("extra", "line", "column", "reason"),
    [
        # The cases.
        ("mission: MIAL ; KITCHEN\n", 8, 10, "unknown site 'MIAL'; did you mean 'MAIL'?"),
        ("avoid: MIAL\nmission: MAIL\n", 8, 8, "unknown site 'MIAL' in avoid; did you mean 'MAIL'"),
        ("avoid: WET\nmission: MAIL ; WET\n", 9, 17, "task 2 (WET) can never be done: it needs"),
        ("mission:\n    MAIL\n    (KITCHEN &\n    DOCK\n", 10, 5, "this '(' is never closed"),
        ("mission: !KITCHEN U MAIL\n", 8, 19, "'U' (until) is not part of the mission language"),
        ("mission: G !WET ; MAIL ; WET\n", 8, 26, "needs the avoided site WET"),
    ],
)
def test_scenario_errors_point_at_the_place(extra, line, column, reason):
    with pytest.raises(ScenarioError) as e:
        parse(OFFICE + extra)
    assert reason in str(e.value), str(e.value)
    assert (e.value.line, e.value.column) == (line, column), str(e.value)


def test_always_not_in_a_scenario_is_avoided_like_an_avoid_line():
    sc = parse(OFFICE + "mission: G !WET & MAIL ; KITCHEN\n")
    assert sc.avoid == ["WET"]  # so travel keeps out of WET's disc too
    sc2 = parse(OFFICE + "avoid: DOCK\nmission: G !WET & MAIL ; KITCHEN\n")
    assert sc2.avoid == ["DOCK", "WET"]


def test_a_scenario_reports_every_error_it_can_find():
    text = (
        "bounds: 0 0 10 10\n"
        "robot radius: -1\n"  # line 2
        "start: 1 1\n"
        "site MAIL: 2 2\n"
        "site KITCHEN: 8 x\n"  # line 5
        "avoid: MIAL\n"  # line 6 (not checked: a site line is wrong)
        "keepout radius: fast\n"  # line 7
        "mission: MAIL\n"
        "[planner]\n"
        "milestone: 10\n"  # line 10
    )
    with pytest.raises(ScenarioErrors) as e:
        parse(text)
    errs = e.value.errors
    assert [(x.line, x.column) for x in errs] == [(2, 15), (5, 17), (7, 17), (10, 1)], str(e.value)
    lines = str(e.value).splitlines()
    assert len(lines) == 4 and lines[0].startswith("office.mission:2:15: robot radius")
    assert "did you mean 'milestones'?" in lines[3]
    # The first error's place is the exception's, as for a single error.
    assert (e.value.line, e.value.column) == (2, 15)


def test_mission_and_avoid_errors_together():
    with pytest.raises(ScenarioErrors) as e:
        parse(OFFICE + "avoid: WETT\nmission: MIAL\n")
    assert [(x.line, x.column) for x in e.value.errors] == [(8, 8), (9, 10)]
    assert "did you mean 'WET'?" in str(e.value) and "did you mean 'MAIL'?" in str(e.value)


def test_errors_are_reported_up_to_a_limit():
    text = OFFICE + "".join(f"box: {i} 1 0 2\n" for i in range(1, 30)) + "mission: MAIL\n"
    with pytest.raises(ScenarioErrors) as e:
        parse(text)
    assert len(e.value.errors) == MAX_ERRORS
    assert str(e.value).splitlines()[-1] == "... and 9 more errors (fix these first)"


# -- the command for the other kind of file --------------------------------------


@pytest.mark.parametrize("cli", CLIS)
def test_solve_given_a_scenario_says_to_use_plan(cli):
    path = EXAMPLES / "depot.mission"
    r = run_cli(cli, "solve", path)
    assert r.returncode == 2, r.stderr
    assert f"plan it with 'missionplan plan {path}'" in r.stderr
    assert "Traceback" not in r.stderr


def test_plan_given_a_problem_says_to_use_solve(tmp_path):
    path = DATA / "cli_small.json"
    r = run_cli("missionplan", "plan", path)
    assert r.returncode == 2, r.stderr
    assert (
        "this is a problem file (missionplan.problem/1), not a scenario: solve it with "
        f"'missionplan solve {path}'"
    ) in r.stderr
    other = tmp_path / "other.json"
    other.write_text(json.dumps({"a": 1}))
    r = run_cli("missionplan", "plan", other)
    assert r.returncode == 2 and "this is a JSON file, not a scenario" in r.stderr


@pytest.mark.parametrize(
    ("name", "expected"),
    [
        (
            "cli_until.json",
            "mission: column 10: 'U' (until) is not part of the mission language; to reach MAIL "
            "without visiting KITCHEN on the way, write the task 'MAIL & !KITCHEN'",
        ),
        ("cli_avoided_site.json", "mission: column 8: task 2 (WET) is unsatisfiable"),
    ],
)
def test_both_command_lines_say_the_same(name, expected):
    messages = []
    for cli in CLIS:
        r = run_cli(cli, "solve", DATA / name)
        assert r.returncode == 2, (cli, r.stderr)
        assert expected in r.stderr, (cli, r.stderr)
        messages.append(r.stderr.split("error: ", 1)[1])
    assert messages[0] == messages[1]


def test_both_command_lines_plan_the_temporal_spellings():
    plans = []
    for cli in CLIS:
        r = run_cli(cli, "solve", DATA / "cli_temporal.json", "--solver", "exact", "--json")
        assert r.returncode == 0, (cli, r.stderr)
        plans.append(json.loads(r.stdout)["plan"])
        assert "is an implication" in r.stderr  # the warning, on stderr
    assert plans == [["MAIL", "KITCHEN"], ["MAIL", "KITCHEN"]]


@pytest.mark.parametrize("cli", CLIS)
def test_did_you_mean_in_a_problems_avoid_and_in_verify(cli, tmp_path):
    problem = json.loads((DATA / "cli_avoided_site.json").read_text())
    problem["avoid"] = ["WTE"]  # a transposition
    path = tmp_path / "typo.json"
    path.write_text(json.dumps(problem))
    r = run_cli(cli, "solve", path)
    assert r.returncode == 2, r.stderr
    assert "avoid[0]: unknown site 'WTE'; did you mean 'WET'?" in r.stderr, r.stderr
    r = run_cli(cli, "verify", DATA / "cli_small.json", "A1", "a2")
    assert r.returncode == 2, r.stderr
    assert "unknown site 'a2'" in r.stderr and "did you mean 'A2'?" in r.stderr, r.stderr


def test_every_error_of_the_mission_is_reported_piece_by_piece():
    # The compiler stops at its first error; the other pieces (tasks complete
    # on their lines) are checked alone, at their own lines and columns.
    text = OFFICE + "mission:\n    MIAL\n    KITCHEN & & MAIL\n    G !WET\n    (KITCHEN ; DOCK\n"
    with pytest.raises(ScenarioErrors) as e:
        parse(text)
    got = [(x.line, x.column, x.reason) for x in e.value.errors]
    assert got == [
        (9, 5, "unknown site 'MIAL'; did you mean 'MAIL'?"),
        (10, 15, "expected a site name, '(' or '!' after '&', found '&'"),
        (12, 5, "this '(' is never closed: missing ')' before ';' at column 14"),
    ], str(e.value)
