"""``missionplan serve [SCENARIO] [--port N] [--host H] [--no-browser]``: the
web page (docs/web.md) on a local server, opened in the default browser.

Exit status: 2 for bad input (a missing scenario, a port that is taken, the
web extra not installed), 130 when stopped with Ctrl-C (the usual way to
stop it), as the other commands."""

from __future__ import annotations

import argparse
import errno
import ipaddress
import os
import secrets
import socket
import sys
import webbrowser
from urllib.parse import quote

from ..errors import InputError
from .common import EXIT_INTERNAL, EXIT_INTERRUPTED, PROG, add_config_flags, integer

DEFAULT_PORT = 8765
LOOPBACK_NAMES = ["127.0.0.1", "localhost", "::1"]


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "serve",
        help="the web page: edit a scenario on its map, plan, simulate, save",
        description="Serve the web page on a local address and open it in the browser: load a "
        "scenario (or a map), place and drag the start and the sites, write the mission with "
        "live errors, plan and compare plans, play a simulated run, save the file and "
        "download the problem, the plan and the exports (docs/web.md). Files are served only "
        "from the scenario's folder. Needs pip install 'missionplan[web]'.",
    )
    p.add_argument(
        "scenario",
        metavar="SCENARIO",
        nargs="?",
        help="scenario file to open, or a folder to serve (default: this folder)",
    )
    p.add_argument(
        "--port",
        type=integer,
        default=DEFAULT_PORT,
        help=f"TCP port (default: {DEFAULT_PORT}; 0: any free port)",
    )
    p.add_argument(
        "--host",
        default="127.0.0.1",
        help="address to listen on (default: 127.0.0.1, this machine only); any other "
        "address requires the token printed in the page's address",
    )
    p.add_argument("--no-browser", action="store_true", help="do not open the browser")
    p.add_argument("--cache-dir", metavar="DIR", help="roadmap cache (as for plan)")
    p.add_argument(
        "--no-cache", action="store_true", help="build roadmaps afresh, do not store them"
    )
    add_config_flags(p)
    p.set_defaults(run=run)


def is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


def bind(host: str, port: int) -> socket.socket:
    """A listening socket, or InputError saying why not (port taken, ...)."""
    if not 0 <= port <= 65535:
        raise InputError.of("--port", f"must be from 0 to 65535 (got {port})")
    try:
        infos = socket.getaddrinfo(host, port, type=socket.SOCK_STREAM)
    except socket.gaierror as e:
        raise InputError.of("--host", f"cannot listen on {host!r}: {e.strerror or e}") from None
    family = infos[0][0]
    try:
        return socket.create_server((host, port), family=family, backlog=64)
    except OSError as e:
        if e.errno == errno.EADDRINUSE:
            raise InputError.of(
                "--port",
                f"port {port} on {host} is taken (another server is using it): "
                "give another with --port N, or --port 0 for any free port",
            ) from None
        raise InputError.of(
            "--host", f"cannot listen on {host} port {port}: {e.strerror or e}"
        ) from None


def run(args: argparse.Namespace) -> int:
    from ..web import WebUnavailable, require_web

    try:
        require_web()
    except WebUnavailable as e:
        raise InputError.of("serve", str(e)) from None
    scenario_rel = None
    if args.scenario is None:
        root = os.getcwd()
    elif os.path.isdir(args.scenario):
        root = args.scenario
    elif os.path.isfile(args.scenario):
        root = os.path.dirname(os.path.abspath(args.scenario))
        scenario_rel = os.path.basename(args.scenario)
    else:
        raise InputError.of(args.scenario, "scenario file not found")
    if args.cache_dir is not None and not args.cache_dir.strip():
        raise InputError.of("--cache-dir", "is empty (give a directory, or --no-cache)")
    if args.config is not None:
        # Checked now (exit 2 naming the file), not at the first request.
        from ..config import load_config

        load_config(args.config)
        args.config = os.path.abspath(args.config)
    loopback = is_loopback(args.host)
    token = None if loopback else secrets.token_urlsafe(18)
    sock = bind(args.host, args.port)

    import uvicorn

    from ..web.app import create_app

    app = create_app(
        root,
        scenario_rel,
        token=token,
        allowed_hosts=LOOPBACK_NAMES if loopback else None,
        cache_dir=args.cache_dir,
        use_cache=not args.no_cache,
        config=args.config,
        discover_config=not args.no_config,
    )
    port = sock.getsockname()[1]
    shown = args.host if ":" not in args.host else f"[{args.host}]"
    if args.host in ("0.0.0.0", "::"):
        shown = socket.gethostname()
    url = f"http://{shown}:{port}/"
    query = []
    if scenario_rel:
        query.append(f"file={quote(scenario_rel)}")
    if token:
        query.append(f"token={token}")
    if query:
        url += "?" + "&".join(query)
    print(f"{PROG}: serving {os.path.abspath(root)} at {url}", flush=True)
    if token:
        print(
            f"{PROG}: listening beyond this machine: every request needs the token in that address",
            flush=True,
        )
    print(f"{PROG}: press Ctrl-C to stop", flush=True)
    server = uvicorn.Server(
        uvicorn.Config(app, log_level="warning", access_log=False, lifespan="off")
    )
    if not args.no_browser:
        try:
            webbrowser.open(url)
        except webbrowser.Error:
            pass
    interrupted = False
    try:
        server.run(sockets=[sock])
    except KeyboardInterrupt:
        interrupted = True
    finally:
        sock.close()
    if not (interrupted or server.started):
        print(f"{PROG}: error: the server did not start", file=sys.stderr, flush=True)
        return EXIT_INTERNAL
    print(f"{PROG}: stopped", file=sys.stderr, flush=True)
    return EXIT_INTERRUPTED
