"""Property tests of every input surface, run by test_fuzz.py in a child
process under an address-space limit (so a case that would allocate without
bound fails as MemoryError here instead of taking the machine).

    python fuzz_child.py SURFACE [EXAMPLES]

Each case must either work or be refused cleanly: exit status 0 or 2 (or,
in-process, an InputError), never 1, never a traceback. Prints one line per
surface and exits 1 at the first failure, with the case that failed.
"""

from __future__ import annotations

import contextlib
import io
import json
import math
import os
import subprocess
import sys
import tempfile
from pathlib import Path

os.environ.setdefault("SKBUILD_EDITABLE_VERBOSE", "0")

from conftest import SPEC_EXAMPLE
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import missionplan as mp
from missionplan import InputError
from missionplan.cli.main import main

ROOT = Path(__file__).resolve().parents[2]
TMP = Path(tempfile.mkdtemp(prefix="mp-fuzz-"))
CLI = os.environ.get("MISSIONPLAN_CLI") or str(Path(sys.executable).parent / "missionplan-cli")

SPEC = SPEC_EXAMPLE  # the spec's example problem (conftest.py)

# Values a hostile user would try: wrong types, huge and tiny numbers, long
# and odd strings, deep structures.
scalars = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(min_value=-(2**70), max_value=2**70),
    st.sampled_from([0, 1, -1, 2**31, 2**63, 2**64, 10**9, 10**15, 1e300, -1e300, 1e-300, 0.5]),
    st.floats(allow_nan=False, allow_infinity=False),
    st.text(max_size=20),
    st.sampled_from(["A1", "A2", "R1", "ZZ", "", "A1 | A2", "A1 & !A1", "(((", "1e3", "inf"]),
)
json_values = st.recursive(
    scalars,
    lambda c: st.lists(c, max_size=4) | st.dictionaries(st.text(max_size=5), c, max_size=3),
    max_leaves=12,
)
flag_values = st.one_of(
    st.sampled_from(
        [
            "0",
            "1",
            "-1",
            "2",
            "150",
            "100000",
            "100001",
            "1000000000",
            "2147483648",
            "18446744073709551615",
            "18446744073709551616",
            "36893488147419103232",
            "1e3",
            "0.5",
            "inf",
            "-inf",
            "nan",
            "",
            "abc",
            " 3",
            "0x10",
        ]
    ),
    st.integers(min_value=-(2**66), max_value=2**66).map(str),
)
SOLVE_FLAGS = [
    "--seed",
    "--population",
    "--genome-length",
    "--generations",
    "--no-improvement",
    "--max-states",
    "--threads",
    "--time-limit",
    "--solver",
    "--preset",
]


class Failure(Exception):
    pass


def run_main(*args: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            status = main([str(a) for a in args])
        except SystemExit as e:  # argparse
            status = e.code if isinstance(e.code, int) else 1
    return status, out.getvalue(), err.getvalue()


def expect_clean(what: str, status: int, err: str) -> None:
    if status not in (0, 2) or "Traceback" in err or "internal error" in err:
        raise Failure(f"{what}: exit status {status}\n{err[-2000:]}")


def run_cpp(*args: str) -> tuple[int, str]:
    r = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, timeout=60)
    return r.returncode, r.stderr


def both_clis(path: Path, *flags: str) -> None:
    """Both command lines end cleanly, and both accept or both refuse."""
    what = f"solve {path.name} {' '.join(flags)}"
    s1, _, e1 = run_main("solve", path, *flags)
    expect_clean(f"missionplan {what}", s1, e1)
    s2, e2 = run_cpp("solve", path, *flags)
    expect_clean(f"missionplan-cli {what}", s2, e2)
    if s1 != s2:
        text = path.read_text(errors="replace")[:300]
        raise Failure(f"the command lines disagree on {what} ({text}): {s1} vs {s2}\n{e1}\n{e2}")


# -- surfaces ---------------------------------------------------------------------


def problem_json(n: int) -> None:
    fields = sorted(SPEC) + ["start", "coordinates", "name", "x-extra", "nosuch"]

    @settings(
        max_examples=n, deadline=None, derandomize=True, suppress_health_check=list(HealthCheck)
    )
    @given(st.dictionaries(st.sampled_from(fields), json_values, max_size=3), st.booleans())
    def case(changes: dict, drop: bool) -> None:
        doc = dict(SPEC)
        for k, v in changes.items():
            if drop and k in doc:
                del doc[k]
            else:
                doc[k] = v
        path = TMP / "p.json"
        path.write_text(json.dumps(doc))
        both_clis(path, "--time-limit", "1")

    case()


def solve_flags(n: int) -> None:
    path = TMP / "spec.json"
    path.write_text(json.dumps(SPEC))

    @settings(
        max_examples=n, deadline=None, derandomize=True, suppress_health_check=list(HealthCheck)
    )
    @given(st.dictionaries(st.sampled_from(SOLVE_FLAGS), flag_values, max_size=3))
    def case(flags: dict) -> None:
        # A long time limit is legal and would only make the case long.
        with contextlib.suppress(ValueError):
            if 1 < float(flags.get("--time-limit", "x")) < math.inf:
                flags["--time-limit"] = "1"
        argv = [x for k, v in flags.items() for x in (k, v)]
        if "--time-limit" not in flags:
            argv += ["--time-limit", "1"]
        both_clis(path, *argv)

    case()


def api_kwargs(n: int) -> None:
    problem = mp.Problem.from_dict(SPEC)
    names = [
        "solver",
        "seed",
        "time_limit",
        "generations",
        "population",
        "preset",
        "genome_length",
        "no_improvement",
        "max_states",
        "threads",
    ]

    @settings(
        max_examples=n, deadline=None, derandomize=True, suppress_health_check=list(HealthCheck)
    )
    @given(st.dictionaries(st.sampled_from(names), scalars, max_size=3))
    def case(kwargs: dict) -> None:
        kwargs.setdefault("time_limit", 1.0)
        t = kwargs["time_limit"]
        if isinstance(t, int | float) and not isinstance(t, bool) and 1 < t < math.inf:
            kwargs["time_limit"] = 1.0  # legal, and only long
        try:
            mp.solve(problem, **kwargs)
        except InputError:
            pass

    case()


def map_yaml(n: int) -> None:
    from missionplan.maps import load_map

    image = ROOT / "examples" / "maps" / "office.pgm"
    keys = [
        "image",
        "resolution",
        "origin",
        "negate",
        "occupied_thresh",
        "free_thresh",
        "mode",
        "extra",
    ]
    yaml_scalars = st.one_of(
        st.sampled_from(
            [
                "0.05",
                "5e-2",
                "1E3",
                ".5",
                "-1",
                "0",
                "1e400",
                "nan",
                ".inf",
                "yes",
                "[0, 0, 0]",
                "[0, 0]",
                "[1, 2, 3, 4]",
                "[a, b]",
                "{}",
                "''",
                "trinary",
                "raw",
                "scale",
                "x",
                str(image),
                "office.pgm",
                "/dev/null",
                "'[', ']'",
                "!!binary AAAA",
                "&a [*a]",
            ]
        ),
        st.text(alphabet=st.characters(blacklist_categories=("Cs",)), max_size=12).map(json.dumps),
    )

    @settings(
        max_examples=n, deadline=None, derandomize=True, suppress_health_check=list(HealthCheck)
    )
    @given(st.dictionaries(st.sampled_from(keys), yaml_scalars, max_size=4))
    def case(changes: dict) -> None:
        doc = {"image": str(image), "resolution": "0.05", "origin": "[0, 0, 0]"}
        doc.update(changes)
        path = TMP / "m.yaml"
        path.write_text("".join(f"{k}: {v}\n" for k, v in doc.items()))
        try:
            load_map(path)
        except InputError:
            pass

    case()


def scenario_text(n: int) -> None:
    from missionplan.scenario import load_scenario

    base = (ROOT / "tests" / "python" / "planning_worlds.py").read_text()
    two_rooms = base.split('TWO_ROOMS = """\\\n', 1)[1].split('"""', 1)[0]
    lines = two_rooms.splitlines()
    junk = st.sampled_from(
        [
            "milestones: 100000000",
            "milestones: 1e3",
            "neighbors: 0",
            "seed: -1",
            "seed: 99999999999",
            "robot radius: 0",
            "robot radius: 1e300",
            "start: 1e300 1",
            "site Z: 1 1",
            "site A: 3 6",
            "bounds: 0 0 0 0",
            "bounds: 0 0 1e9 1e9",
            "box: 1 1 1 1",
            "mission: Z",
            "mission:",
            "avoid: A",
            "keepout radius: -1",
            "map: nosuch.yaml",
            "[planner]",
            "shortcut: maybe",
            "sampler: bridge 1",
            "expansion: 300000",
            "attach: 5000",
            "\t",
            "\ufeff",
            "site é: 1 1",
            "mission: A | (B",
        ]
    )

    @settings(
        max_examples=n, deadline=None, derandomize=True, suppress_health_check=list(HealthCheck)
    )
    @given(st.lists(st.tuples(st.integers(0, len(lines)), junk), max_size=3))
    def case(edits: list) -> None:
        text = list(lines)
        for at, line in edits:
            text.insert(min(at, len(text)), line)
        path = TMP / "s.mission"
        path.write_text("\n".join(text) + "\n")
        try:
            load_scenario(path)
        except InputError:
            pass

    case()


def json_text(n: int) -> None:
    """Raw text near a problem file: both command lines (one reader, the
    core's) refuse the same inputs, cleanly."""
    good = json.dumps(SPEC)
    edits = st.sampled_from(
        [
            '{"a": 1, "a": 2}',
            "[" * 70 + "]" * 70,
            "\x00",
            "\ufeff",
            '"\\ud800"',
            "1e999",
            "NaN",
            ",",
            "}",
            "{",
            '"mission": 1',
            "\xff",
        ]
    )

    @settings(
        max_examples=n, deadline=None, derandomize=True, suppress_health_check=list(HealthCheck)
    )
    @given(st.integers(0, len(good)), edits)
    def case(at: int, edit: str) -> None:
        path = TMP / "t.json"
        path.write_text(good[:at] + edit + good[at:], encoding="utf-8", errors="surrogatepass")
        s1, _, e1 = run_main("solve", path, "--time-limit", "1")
        s2, e2 = run_cpp("solve", path, "--time-limit", "1")
        expect_clean("missionplan", s1, e1)
        expect_clean("missionplan-cli", s2, e2)
        if s1 != s2:
            raise Failure(
                f"the readers disagree on {path.read_bytes()[:200]!r}: {s1} vs {s2}\n{e1}\n{e2}"
            )

    case()


def _two_rooms_text() -> str:
    base = (ROOT / "tests" / "python" / "sim_worlds.py").read_text()
    return base.split('TWO_ROOMS = """\\\n', 1)[1].split('"""', 1)[0]


def sim_toml(n: int) -> None:
    """Simulation settings files: every field with hostile TOML values."""
    from dataclasses import fields

    from missionplan.sim import SimConfig

    names = [f.name for f in fields(SimConfig)] + ["nosuch"]
    values = st.sampled_from(
        [
            "0",
            "1",
            "-1",
            "0.5",
            "1e9",
            "1e300",
            "-1e300",
            "nan",
            "inf",
            "true",
            "false",
            '"no"',
            '"yes"',
            '""',
            '"walkers"',
            '"social-force"',
            "[]",
            "[1, 2]",
            "[0.5, 1.5]",
            '["wait"]',
            '["wait", "dance"]',
            "{}",
            "{ A = 0 }",
            "{ ZZ = 0 }",
            "[{ points = [[1, 1]] }]",
            '"x"',
            "100000000",
            "2147483648",
            "18446744073709551616",
        ]
    )

    @settings(
        max_examples=n, deadline=None, derandomize=True, suppress_health_check=list(HealthCheck)
    )
    @given(st.dictionaries(st.sampled_from(names), values, max_size=4), st.booleans())
    def case(entries: dict, table: bool) -> None:
        path = TMP / "sim.toml"
        body = "".join(f"{k} = {v}\n" for k, v in entries.items())
        path.write_text(("[simulation]\n" if table else "") + body)
        try:
            SimConfig.from_toml(path)
        except InputError:
            pass

    case()


SIM_FLAGS = [
    "--people",
    "--robots",
    "--seed",
    "--dt",
    "--max-time",
    "--dwell",
    "--max-speed",
    "--robot-radius",
    "--people-model",
    "--inattentive",
    "--unavailable",
    "--plan-seed",
    "--solver",
    "--roadmap-seed",
]


def simulate_flags(n: int) -> None:
    """simulate's flags on a small scenario: exit 0 (carried out), 1 (not
    carried out: a legal outcome of a run) or 2 (refused); never a traceback.
    Runs are capped at 60 simulated seconds so that each case is short."""
    path = TMP / "two.mission"
    path.write_text(_two_rooms_text())
    values = st.one_of(
        flag_values,
        st.sampled_from(["walkers", "social-force", "A@3", "Z@1", "A", "@", "ga", "exact"]),
    )

    @settings(
        max_examples=n, deadline=None, derandomize=True, suppress_health_check=list(HealthCheck)
    )
    @given(st.dictionaries(st.sampled_from(SIM_FLAGS), values, max_size=3))
    def case(flags: dict) -> None:
        with contextlib.suppress(ValueError):
            if float(flags.get("--max-time", "x")) > 60:
                flags["--max-time"] = "60"
            if float(flags.get("--people", "x")) > 30:
                flags["--people"] = "30"
            if float(flags.get("--robots", "x")) > 5:
                flags["--robots"] = "5"
            if 0 < float(flags.get("--dt", "x")) < 0.05:
                flags["--dt"] = "0.05"
        argv = [x for k, v in flags.items() for x in (k, v)]
        if "--max-time" not in flags:
            argv += ["--max-time", "60"]
        status, _, err = run_main("simulate", path, *argv)
        if status not in (0, 1, 2) or "Traceback" in err or "internal error" in err:
            raise Failure(f"simulate {' '.join(argv)}: exit status {status}\n{err[-2000:]}")

    case()


def map_image(n: int) -> None:
    """Map images: PGM headers and bytes, truncated or hostile (sizes that
    would not fit in memory among them): loaded or refused with InputError."""
    from missionplan.maps import load_map

    headers = st.sampled_from(
        [
            b"P5\n4 4\n255\n",
            b"P5\n100000 100000\n255\n",
            b"P5\n0 0\n255\n",
            b"P5\n4 4\n0\n",
            b"P5\n4 4\n65535\n",
            b"P2\n4 4\n255\n",
            b"P5 4 4 255 ",
            b"P6\n4 4\n255\n",
            b"",
            b"\x89PNG\r\n\x1a\n",
            b"P5\n# comment\n4 4\n255\n",
            b"P5\n-4 4\n255\n",
            b"P5\n4294967296 1\n255\n",
        ]
    )

    @settings(
        max_examples=n, deadline=None, derandomize=True, suppress_health_check=list(HealthCheck)
    )
    @given(headers, st.binary(max_size=64), st.sampled_from(["m.pgm", "m.png"]))
    def case(header: bytes, body: bytes, name: str) -> None:
        (TMP / name).write_bytes(header + body)
        (TMP / "img.yaml").write_text(
            f"image: {name}\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\n"
        )
        try:
            load_map(TMP / "img.yaml")
        except InputError:
            pass

    case()


# Flags whose legal values would only make a case long, and the cap used.
_CAPS = {
    "--time-limit": 1.0,
    "--max-time": 30.0,
    "--people": 20,
    "--robots": 3,
    "--generations": 200,
    "--population": 300,
    "--sites": 60,
    "--max-states": 100000,
    "--no-improvement": 200,
    "--genome-length": 200,
    "--threads": 2,
}


def every_flag(n: int) -> None:
    """Every flag of plan, export, simulate, generate and verify (read from
    the command line's own parser), with hostile values and hostile output
    paths: exit 0 or 2 (simulate also 1: a run that did not carry the
    mission out), never a traceback. (solve's flags: solve_flags.)"""
    import argparse

    from missionplan.cli.main import build_parser

    sub = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    scenario = TMP / "two.mission"
    scenario.write_text(_two_rooms_text())
    problem = TMP / "spec.json"
    problem.write_text(json.dumps(SPEC))
    (TMP / "adir").mkdir(exist_ok=True)
    positional = {
        "plan": [scenario],
        "export": [scenario],
        "simulate": [scenario],
        "generate": [],
        "verify": [problem, "A1", "R1"],
    }
    flags = {}
    for name in positional:
        parser = sub.choices[name]
        flags[name] = [
            (o, a.nargs == 0, a.choices)
            for a in parser._actions
            for o in a.option_strings[-1:]
            if o.startswith("--") and o != "--help"
        ]
    paths = st.sampled_from(
        [
            str(TMP / f)
            for f in (
                "o.png",
                "o.gif",
                "o.json",
                "o.csv",
                "o.yaml",
                "o.mcap",
                "o.xyz",
                "adir",
                "no/such/o.png",
                "two.mission",
                "spec.json",
            )
        ]
        + ["/dev/full", ""]
    )

    @settings(
        max_examples=n, deadline=None, derandomize=True, suppress_health_check=list(HealthCheck)
    )
    @given(st.sampled_from(sorted(positional)), st.data())
    def case(command: str, data) -> None:
        chosen = data.draw(
            st.lists(st.sampled_from(flags[command]), max_size=3, unique_by=lambda f: f[0])
        )
        argv: list[str] = [command, *map(str, positional[command])]
        for flag, bare, choices in chosen:
            argv.append(flag)
            if bare:
                continue
            if choices:
                value = data.draw(st.one_of(st.sampled_from(list(choices)), flag_values))
            elif flag in (
                "--plot",
                "--animate",
                "--log",
                "--bag",
                "--output",
                "--out",
                "--config",
                "--map",
            ):
                value = data.draw(paths)
            elif flag == "--cache-dir":
                value = data.draw(
                    st.sampled_from([str(TMP / "cache"), "", str(TMP / "two.mission")])
                )
            else:
                value = data.draw(flag_values)
            with contextlib.suppress(ValueError):
                if flag in _CAPS and float(value) > _CAPS[flag]:
                    value = str(_CAPS[flag])
            argv.append(str(value))
        if command in ("plan", "export") and "--time-limit" not in argv:
            argv += ["--time-limit", "1"]
        if command == "simulate" and "--max-time" not in argv:
            argv += ["--max-time", "30"]
        status, _, err = run_main(*argv)
        legal = (0, 1, 2) if command == "simulate" else (0, 2)
        if status not in legal or "Traceback" in err or "internal error" in err:
            raise Failure(f"{' '.join(argv)}: exit status {status}\n{err[-2000:]}")

    case()


SURFACES = {
    f.__name__: f
    for f in (
        problem_json,
        solve_flags,
        api_kwargs,
        map_yaml,
        scenario_text,
        json_text,
        sim_toml,
        simulate_flags,
        map_image,
        every_flag,
    )
}

if __name__ == "__main__":
    name = sys.argv[1]
    examples = int(sys.argv[2]) if len(sys.argv) > 2 else 40
    try:
        SURFACES[name](examples)
    except Failure as e:
        print(f"FAILED {name}: {e}", flush=True)
        sys.exit(1)
    print(f"ok {name}: {examples} cases", flush=True)
