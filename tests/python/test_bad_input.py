"""Every bad input the spec lists: Python raises InputError naming the field
(MissionSyntaxError with the column for formulas); both command lines exit
with status 2 and a message on stderr naming the field, never a traceback."""

from __future__ import annotations

import copy
import json
import re

import pytest
from prop_support import CLIS, run_cli, solve_args, write_problem

import missionplan
from missionplan import InputError, MissionSyntaxError

BASE = {
    "schema": "missionplan.problem/1",
    "sites": ["kitchen", "office", "lab"],
    "start_costs": [1.0, 2.0, 3.0],
    "costs": [[0, 1, 2], [1, 0, 1], [2, 1, 0]],
    "mission": "kitchen ; office",
    "avoid": [],
}


def mutated(**changes) -> dict:
    """BASE with keys replaced; a value of ... deletes the key."""
    d = copy.deepcopy(BASE)
    for k, v in changes.items():
        if v is ...:
            del d[k]
        else:
            d[k] = v
    return d


def with_cost(i, j, value) -> dict:
    d = copy.deepcopy(BASE)
    d["costs"][i][j] = value
    return d


# (id, problem dict, the field the message must name)
FIELD_CASES = [
    ("missing-schema", mutated(schema=...), "schema"),
    ("wrong-schema", mutated(schema="missionplan.problem/9"), "schema"),
    ("missing-sites", mutated(sites=...), "sites"),
    ("sites-not-a-list", mutated(sites="kitchen"), "sites"),
    ("missing-mission", mutated(mission=...), "mission"),
    ("mission-not-a-string", mutated(mission=["kitchen"]), "mission"),
    ("missing-costs", mutated(costs=...), "costs"),
    ("missing-start-costs", mutated(start_costs=...), "start_costs"),
    ("start-costs-too-short", mutated(start_costs=[1.0, 2.0]), "start_costs"),
    ("start-costs-too-long", mutated(start_costs=[1.0, 2.0, 3.0, 4.0]), "start_costs"),
    ("costs-too-few-rows", mutated(costs=[[0, 1, 2], [1, 0, 1]]), "costs"),
    ("costs-row-too-short", mutated(costs=[[0, 1, 2], [1, 0], [2, 1, 0]]), "costs[1]"),
    ("costs-not-a-matrix", mutated(costs=[0, 1, 2]), "costs[0]"),
    ("negative-cost", with_cost(0, 1, -1), "costs[0][1]"),
    ("negative-start-cost", mutated(start_costs=[1.0, 2.0, -0.5]), "start_costs[2]"),
    ("string-cost", with_cost(2, 0, "3"), "costs[2][0]"),
    ("null-cost", with_cost(2, 0, None), "costs[2][0]"),
    ("bool-cost", with_cost(1, 2, True), "costs[1][2]"),
    ("nonzero-diagonal", with_cost(1, 1, 0.5), "costs[1][1]"),
    ("duplicate-site", mutated(sites=["kitchen", "office", "kitchen"]), "sites[2]"),
    ("site-starting-with-digit", mutated(sites=["kitchen", "office", "9lives"]), "sites[2]"),
    ("site-with-dash", mutated(sites=["kitchen", "office", "lab-2"]), "sites[2]"),
    ("empty-site-name", mutated(sites=["", "kitchen", "office"]), "sites[0]"),
    ("non-ascii-site-name", mutated(sites=["küche", "kitchen", "office"]), "sites[0]"),
    ("site-not-a-string", mutated(sites=["kitchen", "office", 7]), "sites[2]"),
    ("unknown-site-in-avoid", mutated(avoid=["garage"]), "avoid[0]"),
    ("avoid-not-a-list", mutated(avoid="lab"), "avoid"),
    ("unknown-key", {**BASE, "start_cost": [1, 2, 3]}, "start_cost"),
    (
        "coordinates-wrong-length",
        {
            **mutated(start_costs=..., costs=...),
            "start": [0, 0],
            "coordinates": [[0, 1], [1, 1]],
        },
        "coordinates",
    ),
    (
        "start-wrong-length",
        {
            **mutated(start_costs=..., costs=...),
            "start": [0],
            "coordinates": [[0, 1], [1, 1], [2, 2]],
        },
        "start",
    ),
]

# (id, mission text, column of the offending character, text the message must contain)
SYNTAX_CASES = [
    ("double-operator", "kitchen & & office", 11, None),
    ("missing-operator", "kitchen office", 9, None),
    ("stray-close-paren", ")kitchen", 1, None),
    ("empty-parentheses-operand", "kitchen | (office & )", 21, None),
    ("unicode-columns-count-code-points", "◇kitchen ∧ ∧ office", 12, None),
    ("atleast-missing-comma", "atleast(2 kitchen, office)", 11, None),
    ("invalid-character", "kitchen $ office", 9, None),
    ("unknown-site-with-suggestion", "kitchen ; ofice", 11, "office"),
]

EMPTY_TASKS = ["kitchen ; ; office", "kitchen ;", "; kitchen", "kitchen then then office"]


def field_pattern(field: str) -> re.Pattern:
    # A file's errors may carry the path in front: "PATH: costs[2][1]".
    return re.compile(r"(^|: )" + re.escape(field) + r"$")


def assert_cli_rejects(path, flags=(), must_contain=()) -> None:
    for name in CLIS:
        out = run_cli(name, *solve_args(path, *flags))
        ctx = f"{name} {path} {flags}: exit {out.returncode}\nstderr: {out.stderr}"
        assert out.returncode == 2, ctx
        assert "Traceback" not in out.stderr, ctx
        assert out.stdout.strip() == "", ctx  # no result JSON for a rejected input
        for text in must_contain:
            assert text in out.stderr, ctx


@pytest.mark.parametrize("case", FIELD_CASES, ids=[c[0] for c in FIELD_CASES])
def test_bad_field_in_file(tmp_path, case) -> None:
    _, problem, field = case
    path = write_problem(tmp_path / "problem.json", problem)
    with pytest.raises(InputError) as err:
        missionplan.Problem.from_json(path)
    assert field_pattern(field).search(err.value.field), (err.value.field, str(err.value))
    assert field in str(err.value)
    assert_cli_rejects(path, must_contain=[field])


@pytest.mark.parametrize("case", SYNTAX_CASES, ids=[c[0] for c in SYNTAX_CASES])
def test_syntax_error_names_its_column(tmp_path, case) -> None:
    _, text, column, hint = case
    with pytest.raises(MissionSyntaxError) as err:
        missionplan.Problem(
            sites=BASE["sites"], start_costs=BASE["start_costs"], costs=BASE["costs"], mission=text
        )
    assert err.value.field == "mission"
    assert err.value.column == column, str(err.value)
    assert f"column {column}" in str(err.value)
    if hint:
        assert hint in str(err.value)
    path = write_problem(tmp_path / "problem.json", mutated(mission=text))
    with pytest.raises(MissionSyntaxError) as err:
        missionplan.Problem.from_json(path)
    assert err.value.column == column
    assert_cli_rejects(path, must_contain=[f"column {column}"] + ([hint] if hint else []))


@pytest.mark.parametrize("text", EMPTY_TASKS)
def test_empty_task_is_an_error(tmp_path, text) -> None:
    with pytest.raises(InputError) as err:
        missionplan.Problem(
            sites=BASE["sites"], start_costs=BASE["start_costs"], costs=BASE["costs"], mission=text
        )
    assert err.value.field == "mission"
    path = write_problem(tmp_path / "problem.json", mutated(mission=text))
    assert_cli_rejects(path, must_contain=["mission"])


@pytest.mark.parametrize(
    "mission, avoid, number",
    [
        ("kitchen ; office & !office", [], 2),
        ("atleast(2, kitchen, !kitchen) ; lab", [], 1),
        ("kitchen ; lab", ["lab"], 2),  # avoided sites count as never visited
        ("office ; kitchen ; lab & !kitchen & kitchen", [], 3),
    ],
)
@pytest.mark.parametrize("solver", ["ga", "exact", "ucs"])
def test_unsatisfiable_task_is_reported_by_number_before_any_search(
    tmp_path, mission, avoid, number, solver
) -> None:
    calls = []
    with pytest.raises(InputError) as err:
        problem = missionplan.Problem(
            sites=BASE["sites"],
            start_costs=BASE["start_costs"],
            costs=BASE["costs"],
            mission=mission,
            avoid=avoid,
        )
        missionplan.solve(problem, solver=solver, progress=calls.append)
    assert f"task {number}" in str(err.value)
    assert calls == []  # rejected before the first progress report
    if solver == "exact":  # the command lines, once per task list is enough
        path = write_problem(tmp_path / "p.json", mutated(mission=mission, avoid=avoid))
        assert_cli_rejects(path, ["--solver", solver], must_contain=[f"task {number}"])


def test_malformed_json_gives_line_and_column(tmp_path) -> None:
    path = tmp_path / "broken.json"
    path.write_text('{\n  "sites": @,\n  "mission": "a"\n}\n', encoding="utf-8")
    with pytest.raises(InputError) as err:
        missionplan.Problem.from_json(path)
    assert "line 2, column 12" in str(err.value)
    assert_cli_rejects(path, must_contain=["line 2, column 12"])


def test_truncated_json(tmp_path) -> None:
    text = json.dumps(BASE, indent=2)
    path = tmp_path / "truncated.json"
    path.write_text(text[: len(text) // 2], encoding="utf-8")
    with pytest.raises(InputError) as err:
        missionplan.Problem.from_json(path)
    assert re.search(r"line \d+, column \d+", str(err.value))
    assert_cli_rejects(path, must_contain=["line "])


@pytest.mark.parametrize("literal", ["1e400", "-1e400", "NaN", "Infinity"])
def test_non_finite_cost_literal(tmp_path, literal) -> None:
    # 1e400 overflows a double (a JSON decoder gives inf); NaN and Infinity are
    # not JSON. Either way the message must point at it: by its field or by
    # its line and column.
    text = json.dumps(BASE, indent=2).replace(
        '"start_costs": [\n    1.0', f'"start_costs": [\n    {literal}'
    )
    assert literal in text
    path = tmp_path / "huge.json"
    path.write_text(text, encoding="utf-8")
    at = text.index(literal)
    line = text[:at].count("\n") + 1
    first = at - text.rfind("\n", 0, at)  # 1-based column of its first character

    def points_at_it(message: str) -> bool:
        if "start_costs[0]" in message:
            return True
        m = re.search(r"line (\d+), column (\d+)", message)
        # A reader may report the column of the literal's first or last character.
        return bool(m) and int(m[1]) == line and first <= int(m[2]) <= first + len(literal)

    with pytest.raises(InputError) as err:
        missionplan.Problem.from_json(path)
    assert points_at_it(str(err.value)), str(err.value)
    for name in CLIS:
        out = run_cli(name, *solve_args(path))
        assert out.returncode == 2 and "Traceback" not in out.stderr, out.stderr
        assert points_at_it(out.stderr), (name, out.stderr)


@pytest.mark.parametrize("value", [float("inf"), float("nan"), -1.0, -1e-12])
def test_non_finite_or_negative_cost_from_python(value) -> None:
    costs = copy.deepcopy(BASE["costs"])
    costs[2][1] = value
    with pytest.raises(InputError) as err:
        missionplan.Problem(
            sites=BASE["sites"], start_costs=BASE["start_costs"], costs=costs, mission="kitchen"
        )
    assert err.value.field == "costs[2][1]"
    with pytest.raises(InputError) as err:
        missionplan.Problem(
            sites=BASE["sites"],
            start_costs=[1.0, value, 1.0],
            costs=BASE["costs"],
            mission="kitchen",
        )
    assert err.value.field == "start_costs[1]"


def test_missing_file(tmp_path) -> None:
    path = tmp_path / "nowhere.json"
    with pytest.raises((InputError, FileNotFoundError)):
        missionplan.Problem.from_json(path)
    assert_cli_rejects(path, must_contain=["nowhere.json"])


# (command-line flags, the same option for solve(), a regex the field / message must match)
FLAG_CASES = [
    (["--seed", "-1"], dict(seed=-1), r"seed"),
    (["--time-limit", "0"], dict(time_limit=0), r"time[-_]limit"),
    (["--time-limit", "-2.5"], dict(time_limit=-2.5), r"time[-_]limit"),
    (["--time-limit", "nan"], dict(time_limit=float("nan")), r"time[-_]limit"),
    (["--population", "0"], dict(population=0), r"population"),
    (["--generations", "-3"], dict(generations=-3), r"generations"),
    (["--solver", "foo"], dict(solver="foo"), r"solver"),
    (["--preset", "x"], dict(preset="x"), r"preset"),
    (["--max-states", "0"], dict(max_states=0), r"max[-_]states"),
    (["--no-improvement", "0"], dict(no_improvement=0), r"no[-_]improvement"),
]


@pytest.mark.parametrize(
    "flags, kwargs, pattern", FLAG_CASES, ids=[" ".join(c[0]) for c in FLAG_CASES]
)
def test_bad_option(tmp_path, flags, kwargs, pattern) -> None:
    problem = missionplan.Problem(**{k: v for k, v in BASE.items() if k != "schema"})
    with pytest.raises(InputError) as err:
        missionplan.solve(problem, **kwargs)
    assert re.search(pattern, err.value.field), (err.value.field, str(err.value))
    path = write_problem(tmp_path / "ok.json", BASE)
    for name in CLIS:
        out = run_cli(name, *solve_args(path, *flags))
        ctx = f"{name} {flags}: exit {out.returncode}\n{out.stderr}"
        assert out.returncode == 2, ctx
        assert "Traceback" not in out.stderr, ctx
        assert re.search(pattern, out.stderr), ctx


@pytest.mark.parametrize("flags", [["--seed", "abc"], ["--bogus"], ["--generations", "1.5"]])
def test_unparseable_flags(tmp_path, flags) -> None:
    path = write_problem(tmp_path / "ok.json", BASE)
    for name in CLIS:
        out = run_cli(name, *solve_args(path, *flags))
        ctx = f"{name} {flags}: exit {out.returncode}\n{out.stderr}"
        assert out.returncode == 2 and "Traceback" not in out.stderr, ctx
        assert flags[0].lstrip("-") in out.stderr, ctx


def test_valid_base_problem_is_accepted(tmp_path) -> None:
    # The cases above each break one thing in this problem; it is fine as is.
    path = write_problem(tmp_path / "ok.json", BASE)
    result = missionplan.solve(missionplan.Problem.from_json(path), solver="exact")
    assert result.valid and result.plan == ["kitchen", "office"] and result.cost == 2.0
    for name in CLIS:
        out = run_cli(name, *solve_args(path, "--solver", "exact"))
        assert out.returncode == 0, out.stderr
        assert json.loads(out.stdout)["plan"] == ["kitchen", "office"]


@pytest.mark.parametrize(
    "text",
    [
        "<>((kitchen) | <>(office))",  # a nested task under |
        "<>((kitchen) & !<>(office & lab))",  # under !
        "<>((kitchen) & atleast(1, <>(office & lab)))",  # under atleast
        "<>((kitchen) & <>(office) & <>(lab))",  # twice at one level
    ],
)
def test_misplaced_nested_task_is_a_syntax_error(text) -> None:
    # The spec: `<>(...)` opening the next task may appear only as a conjunct
    # of the enclosing task's group, at most once per level.
    with pytest.raises(MissionSyntaxError) as err:
        missionplan.Problem(
            sites=BASE["sites"], start_costs=BASE["start_costs"], costs=BASE["costs"], mission=text
        )
    markers = [i + 1 for i in range(len(text)) if text.startswith("<>", i)]
    assert err.value.column in markers + [m + 2 for m in markers], (text, str(err.value))


@pytest.mark.parametrize(
    "where",
    ["mission", "sites", "avoid"],
)
def test_lone_surrogate_escape_is_bad_input(tmp_path, where) -> None:
    # "\ud800" is a JSON escape for half a UTF-16 pair: no Unicode text. The
    # file is bad input like any other (InputError, exit status 2), not an
    # internal error.
    text = json.dumps(BASE)
    if where == "mission":
        text = text.replace('"kitchen ; office"', '"kitchen ; office \\ud800"')
    elif where == "sites":
        text = text.replace('"lab"', '"lab\\ud800"')
    else:
        text = text.replace('"avoid": []', '"avoid": ["lab\\ud800"]')
    assert "\\ud800" in text
    path = tmp_path / "surrogate.json"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(InputError):
        missionplan.Problem.from_json(path)
    assert_cli_rejects(path)


def test_costs_whose_sum_overflows_are_handled_consistently(tmp_path) -> None:
    # Every cost is finite, but the plan a, b costs 1e308 + 1e308 = inf in
    # doubles. Rejecting such a file (InputError, exit 2) is fine; what is not
    # is a result that is valid without a cost, optimal without being valid,
    # or a different verdict from each front end.
    problem = {
        **BASE,
        "sites": ["a", "b"],
        "start_costs": [1e308, 1e308],
        "costs": [[0, 1e308], [1e308, 0]],
        "mission": "a ; b",
    }
    path = write_problem(tmp_path / "overflow.json", problem)
    try:
        py = missionplan.solve(missionplan.Problem.from_json(path), solver="exact").to_dict()
    except InputError:
        assert_cli_rejects(path, ["--solver", "exact"])
        return
    verdicts = {"python": py}
    for name in CLIS:
        out = run_cli(name, *solve_args(path, "--solver", "exact"))
        assert out.returncode == 0, out.stderr
        verdicts[name] = json.loads(out.stdout)
    for name, d in verdicts.items():
        if d["valid"]:
            assert isinstance(d["cost"], float), (name, d)
        if d["optimal"]:
            assert d["valid"], (name, d)
    assert len({(d["valid"], d["cost"], tuple(d["plan"])) for d in verdicts.values()}) == 1, (
        verdicts
    )
