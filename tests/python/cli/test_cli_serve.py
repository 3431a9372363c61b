"""``missionplan serve``: what a user sees when starting and stopping it."""

from __future__ import annotations

import os
import re
import signal
import socket
import subprocess
import sys
import urllib.error
import urllib.request

import pytest
from prop_support import EXAMPLES

SCENARIO = EXAMPLES / "office_mission9.mission"

needs_web = pytest.mark.skipif(
    any(__import__("importlib").util.find_spec(m) is None for m in ("starlette", "uvicorn")),
    reason="the web extra is not installed: pip install 'missionplan[web]'",
)


def test_without_the_web_extra_it_says_how_to_install_it(cli, monkeypatch):
    monkeypatch.setitem(sys.modules, "starlette", None)  # import starlette fails
    status, _, err = cli("serve", SCENARIO, "--no-browser")
    assert status == 2
    assert "pip install 'missionplan[web]'" in err and "starlette" in err
    assert "Traceback" not in err


def test_a_missing_scenario_is_bad_input(cli, tmp_path):
    status, _, err = cli("serve", tmp_path / "nope.mission", "--no-browser")
    assert status == 2
    assert (
        err.strip() == f"missionplan: error: {tmp_path / 'nope.mission'}: scenario file not found"
    )


@needs_web
def test_a_port_that_is_taken_is_reported(cli):
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        status, out, err = cli("serve", SCENARIO, "--port", port, "--no-browser")
    assert status == 2
    assert f"--port: port {port} on 127.0.0.1 is taken" in err
    assert out == ""


@needs_web
def test_bad_port_number(cli):
    status, _, err = cli("serve", SCENARIO, "--port", "70000", "--no-browser")
    assert status == 2 and "--port: must be from 0 to 65535" in err


@needs_web
def test_a_bad_settings_file_is_reported_before_serving(cli, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[solver]\nsed = 1\n")
    status, out, err = cli("serve", SCENARIO, "--config", bad, "--no-browser", "--port", "0")
    assert status == 2 and out == ""
    assert "bad.toml: [solver] sed: unknown solver setting; did you mean 'seed'?" in err
    status, _, err = cli("serve", SCENARIO, "--config", tmp_path / "none.toml", "--no-browser")
    assert status == 2 and "none.toml" in err and "Traceback" not in err


@needs_web
def test_opens_the_browser_at_the_address_it_prints(cli, monkeypatch):
    import webbrowser

    import uvicorn

    opened = []
    monkeypatch.setattr(webbrowser, "open", lambda url: opened.append(url))

    def interrupted(self, sockets=None):
        raise KeyboardInterrupt

    monkeypatch.setattr(uvicorn.Server, "run", interrupted)
    status, out, err = cli("serve", SCENARIO, "--port", "0")
    assert status == 130 and err.strip() == "missionplan: stopped"
    (url,) = re.findall(
        r"at (http://127\.0\.0\.1:\d+/\?file=office_mission9\.mission)$", out, re.MULTILINE
    )
    assert opened == [url]
    assert "token" not in url  # loopback: no token


def _start(*args, env):
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "missionplan",
            "serve",
            *map(str, args),
            "--port",
            "0",
            "--no-browser",
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )
    line = proc.stdout.readline()
    m = re.search(r"at (http://\S+)", line)
    assert m, (line, proc.stderr.read() if proc.poll() is not None else "")
    return proc, m.group(1)


def _stop(proc) -> tuple[int, str]:
    proc.send_signal(signal.SIGINT)
    try:
        _, err = proc.communicate(timeout=20)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        raise
    return proc.returncode, err


def _get(url, headers=None):
    req = urllib.request.Request(url, headers=headers or {})
    try:
        with urllib.request.urlopen(req, timeout=10) as r:
            return r.status, r.read()
    except urllib.error.HTTPError as e:
        with e:
            return e.code, e.read()


@needs_web
def test_ctrl_c_stops_it_cleanly(tmp_path):
    env = dict(os.environ, MISSIONPLAN_CACHE_DIR=str(tmp_path / "cache"))
    proc, url = _start(SCENARIO, env=env)
    base = url.split("?")[0]
    status, body = _get(base + "api/files")
    assert status == 200 and b"office_mission9.mission" in body
    rc, err = _stop(proc)
    assert rc == 130, err
    assert "Traceback" not in err and err.strip().endswith("missionplan: stopped")


@needs_web
def test_beyond_loopback_every_request_needs_the_token(tmp_path):
    env = dict(os.environ, MISSIONPLAN_CACHE_DIR=str(tmp_path / "cache"))
    proc, url = _start(SCENARIO, "--host", "0.0.0.0", env=env)
    try:
        token = re.search(r"token=([\w-]+)", url).group(1)
        port = re.search(r":(\d+)/", url).group(1)
        base = f"http://127.0.0.1:{port}/"
        assert _get(base)[0] == 403
        assert _get(base + "api/files")[0] == 403
        assert _get(base + "static/app.js")[0] == 403
        assert _get(base + "api/files", {"X-Missionplan-Token": "guess"})[0] == 403
        assert _get(base + "api/files", {"X-Missionplan-Token": token})[0] == 200
        status, body = _get(base + f"?token={token}")
        assert status == 200 and b"leaflet.js" in body
    finally:
        rc, err = _stop(proc)
    assert rc == 130, err


@needs_web
def test_loopback_refuses_other_host_names(tmp_path):
    env = dict(os.environ, MISSIONPLAN_CACHE_DIR=str(tmp_path / "cache"))
    proc, url = _start(SCENARIO, env=env)
    try:
        base = url.split("?")[0]
        assert _get(base + "api/files", {"Host": "attacker.example"})[0] == 403
        assert _get(base + "api/files", {"Host": "localhost"})[0] == 200
    finally:
        _stop(proc)
