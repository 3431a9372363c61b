"""The web application (Starlette): the page, its static files, and the JSON
API it calls. See docs/web.md for what each endpoint does and the security
model: files only from the served folder and the package, request bodies
up to :data:`MAX_BODY_BYTES`, the Host header checked on loopback (against
DNS rebinding), and a token on every request when the server listens
beyond loopback."""

from __future__ import annotations

import hmac
import json
import os
import tempfile
from importlib import resources
from typing import Any

from starlette.applications import Starlette
from starlette.concurrency import run_in_threadpool
from starlette.requests import Request
from starlette.responses import JSONResponse, Response
from starlette.routing import Mount, Route
from starlette.staticfiles import StaticFiles

from ..errors import InputError
from . import edit
from .files import list_files, read_text, relative, resolve, write_text
from .jobs import Jobs, plan_options, sim_options
from .scenario_view import (
    check_text,
    load_scenario_text,
    map_png,
    reach,
    rename_site,
    settings_for,
    use_config,
)

__all__ = ["MAX_BODY_BYTES", "TOKEN_COOKIE", "create_app"]

MAX_BODY_BYTES = 2 * 2**20
MAX_UPLOAD_BYTES = 24 * 2**20  # an uploaded map (its image, base64) may be larger
TOKEN_COOKIE = "missionplan_token"
TOKEN_HEADER = "x-missionplan-token"
EXPORTS = {
    "problem": ("problem.json", "application/json"),
    "plan": ("plan.json", "application/json"),
    "nav2": ("nav2_goal.yaml", "application/x-yaml"),
    "vda5050": ("vda5050_order.json", "application/json"),
    "geojson": ("route_graph.geojson", "application/geo+json"),
    "rosbag2": ("plan.mcap", "application/octet-stream"),
}
_STATIC = resources.files("missionplan.web") / "static"


class BadRequest(Exception):
    def __init__(self, status: int, message: str, field: str = "") -> None:
        super().__init__(message)
        self.status = status
        self.field = field


def _bad(e: InputError | BadRequest, status: int = 400) -> JSONResponse:
    field = getattr(e, "field", "") or ""
    if isinstance(e, BadRequest):
        status = e.status
    body: dict[str, Any] = {"error": str(e), "field": field}
    if hasattr(e, "errors"):
        body["errors"] = [str(x) for x in e.errors]
    return JSONResponse(body, status_code=status)


async def _json(request: Request, limit: int = MAX_BODY_BYTES) -> dict[str, Any]:
    too_big = BadRequest(413, f"request body larger than {limit // 2**20} MiB", "body")
    length = request.headers.get("content-length")
    if length is not None and length.isdigit() and int(length) > limit:
        raise too_big
    data = b""
    async for chunk in request.stream():
        data += chunk
        if len(data) > limit:
            raise too_big
    try:
        body = json.loads(data or b"{}")
    except (ValueError, UnicodeDecodeError) as e:
        raise BadRequest(400, f"the request body is not JSON: {e}", "body") from None
    if not isinstance(body, dict):
        raise BadRequest(400, "the request body must be a JSON object", "body")
    return body


def _text(body: dict[str, Any]) -> str:
    text = body.get("text")
    if not isinstance(text, str):
        raise InputError.of("text", "expected the scenario's text (a string)")
    return text


def _name(body: dict[str, Any], default: str) -> str:
    name = body.get("path") or default
    if not isinstance(name, str):
        raise InputError.of("path", "expected a file name")
    return name


def create_app(
    root: str,
    scenario: str | None = None,
    *,
    token: str | None = None,
    allowed_hosts: list[str] | None = None,
    cache_dir: str | None = None,
    use_cache: bool = True,
    config: str | None = None,
    discover_config: bool = True,
) -> _Guard:
    """The app serving ``root`` (the scenario's folder); ``scenario`` the
    file opened first (relative to ``root``). ``token``: when given, every
    request must carry it (``?token=``, the ``X-Missionplan-Token`` header,
    or the cookie the page gets on first load), else 403. ``allowed_hosts``:
    Host header values accepted (None: any). ``config``: the settings file
    for every scenario (serve's ``--config``), else ``missionplan.toml``
    beside each unless ``discover_config`` is False (``--no-config``)."""
    root = os.path.realpath(root)
    use_config(root, config, discover_config)
    jobs = Jobs(cache_dir, use_cache)
    default_name = scenario or "untitled.mission"

    def scenario_of(body: dict[str, Any]):
        return load_scenario_text(_text(body), _name(body, default_name), root)

    def guarded(handler):
        async def endpoint(request: Request) -> Response:
            try:
                return await handler(request)
            except (InputError, BadRequest) as e:
                return _bad(e)

        return endpoint

    async def index(request: Request) -> Response:
        html = (_STATIC / "index.html").read_text(encoding="utf-8")
        response = Response(html, media_type="text/html; charset=utf-8")
        response.headers["cache-control"] = "no-store"
        if token is not None and request.query_params.get("token") == token:
            response.set_cookie(TOKEN_COOKIE, token, httponly=True, samesite="strict")
        return response

    async def api_files(request: Request) -> Response:
        return JSONResponse(
            {"root": os.path.basename(root) or root, "initial": scenario, **list_files(root)}
        )

    async def api_file(request: Request) -> Response:
        rel = request.query_params.get("path")
        text = read_text(root, rel)
        return JSONResponse(await run_in_threadpool(check_text, text, str(rel), root))

    async def api_check(request: Request) -> Response:
        body = await _json(request)
        return JSONResponse(
            await run_in_threadpool(check_text, _text(body), _name(body, default_name), root)
        )

    async def api_edit(request: Request) -> Response:
        body = await _json(request)
        text = _text(body)
        op = body.get("op")
        if not isinstance(op, dict):
            raise InputError.of("op", "expected the edit as an object with a 'kind'")
        if op.get("kind") == "site" and op.get("new_name") and op.get("new_name") != op.get("name"):
            text = await run_in_threadpool(
                rename_site,
                text,
                _name(body, default_name),
                root,
                _field(op, "name"),
                _field(op, "new_name"),
                _field(op, "x"),
                _field(op, "y"),
                _heading(op.get("heading", True)),
            )
        else:
            text = apply_edit(text, op)
        return JSONResponse(
            await run_in_threadpool(check_text, text, _name(body, default_name), root)
        )

    async def api_new(request: Request) -> Response:
        body = await _json(request)
        return await api_new_on(body.get("map"), _name(body, "untitled.mission"))

    async def api_new_on(map_rel: Any, name: str) -> Response:
        full = resolve(root, map_rel, "map")
        if not os.path.isfile(full):
            raise InputError.of("map", f"{map_rel}: no such file in the served folder")
        from .scenario_view import cached_map

        try:
            m = cached_map(full)
        except InputError as e:
            raise InputError.of("map", str(e)) from None
        x0, y0, x1, y1 = m.bounds
        base = os.path.dirname(resolve(root, name, "path"))
        rel = os.path.relpath(full, base).replace(os.sep, "/")
        text = (
            f"# A new scenario on {relative(root, full)}\n"
            f"map: {rel}\n"
            "robot radius: 0.3\n"
            f"start: {edit.num((x0 + x1) / 2)} {edit.num((y0 + y1) / 2)}\n"
            "mission:\n"
        )
        return JSONResponse(await run_in_threadpool(check_text, text, name, root))

    async def api_upload_map(request: Request) -> Response:
        body = await _json(request, MAX_UPLOAD_BYTES)
        yaml_rel = await run_in_threadpool(
            upload_map,
            root,
            body.get("yaml_name"),
            body.get("yaml_text"),
            body.get("image_name"),
            body.get("image_base64"),
        )
        return await api_new_on(yaml_rel, _name(body, "untitled.mission"))

    async def api_map_image(request: Request) -> Response:
        rel = request.query_params.get("path")
        kind = request.query_params.get("kind", "map")
        if kind not in ("map", "keepout"):
            raise InputError.of("kind", "expected map or keepout")
        full = resolve(root, rel)
        if not os.path.isfile(full):
            raise InputError.of("path", f"{rel}: no such map in the served folder")
        return Response(map_png(full, kind), media_type="image/png")

    async def api_reach(request: Request) -> Response:
        body = await _json(request)
        return JSONResponse(
            await run_in_threadpool(reach, _text(body), _name(body, default_name), root)
        )

    async def api_plan(request: Request) -> Response:
        body = await _json(request)
        options = plan_options(body, settings_for(_name(body, default_name), root))
        sc = await run_in_threadpool(scenario_of, body)
        return JSONResponse(jobs.plan(sc, options).to_dict())

    async def api_simulate(request: Request) -> Response:
        body = await _json(request)
        settings = settings_for(_name(body, default_name), root)
        options = plan_options(body, settings)
        sim = sim_options(body, settings)
        sc = await run_in_threadpool(scenario_of, body)
        planned = None
        if body.get("job"):
            planned = jobs.get(str(body["job"])).planned
        return JSONResponse(jobs.simulate(sc, options, sim, planned).to_dict())

    async def api_job(request: Request) -> Response:
        return JSONResponse(jobs.get(request.path_params["job"]).to_dict())

    async def api_job_stop(request: Request) -> Response:
        job = jobs.get(request.path_params["job"])
        job.stop.set()
        return JSONResponse(job.to_dict())

    async def api_save(request: Request) -> Response:
        body = await _json(request)
        written = write_text(root, body.get("path"), _text(body))
        view = await run_in_threadpool(check_text, _text(body), written, root)
        return JSONResponse({**view, "saved": written})

    async def api_export(request: Request) -> Response:
        body = await _json(request)
        fmt = body.get("format")
        if fmt not in EXPORTS:
            raise InputError.of("format", f"unknown download {fmt!r} (known: {', '.join(EXPORTS)})")
        filename, media = EXPORTS[fmt]
        stem = os.path.splitext(os.path.basename(_name(body, default_name)))[0] or "scenario"
        headers = {"content-disposition": f'attachment; filename="{stem}_{filename}"'}
        if fmt == "problem":

            def problem() -> str:
                return jobs.planner(scenario_of(body)).problem.to_json() + "\n"

            return Response(await run_in_threadpool(problem), media_type=media, headers=headers)
        if not body.get("job"):
            raise InputError.of("job", "plan first: this download is of a plan")
        planned = jobs.get(str(body["job"])).planned
        if planned is None:
            raise InputError.of("job", "that job has no plan (it failed or is still running)")
        if fmt == "plan":
            return Response(planned.to_json() + "\n", media_type=media, headers=headers)
        if not planned.valid:
            raise InputError.of("job", "no valid plan was found, so there is nothing to export")
        if fmt == "rosbag2":
            return Response(
                await run_in_threadpool(_bag, planned), media_type=media, headers=headers
            )
        return Response(planned.export(fmt), media_type=media, headers=headers)

    async def favicon(request: Request) -> Response:
        return Response(status_code=204)

    routes = [
        Route("/", index),
        Route("/favicon.ico", favicon),
        Route("/api/files", guarded(api_files)),
        Route("/api/file", guarded(api_file)),
        Route("/api/check", guarded(api_check), methods=["POST"]),
        Route("/api/edit", guarded(api_edit), methods=["POST"]),
        Route("/api/new", guarded(api_new), methods=["POST"]),
        Route("/api/map-image", guarded(api_map_image)),
        Route("/api/upload-map", guarded(api_upload_map), methods=["POST"]),
        Route("/api/reach", guarded(api_reach), methods=["POST"]),
        Route("/api/plan", guarded(api_plan), methods=["POST"]),
        Route("/api/simulate", guarded(api_simulate), methods=["POST"]),
        Route("/api/jobs/{job}", guarded(api_job)),
        Route("/api/jobs/{job}/stop", guarded(api_job_stop), methods=["POST"]),
        Route("/api/save", guarded(api_save), methods=["POST"]),
        Route("/api/export", guarded(api_export), methods=["POST"]),
        Mount("/static", app=StaticFiles(directory=str(_STATIC)), name="static"),
    ]
    app = Starlette(routes=routes)
    app.state.jobs = jobs
    app.state.root = root
    return _Guard(app, token, allowed_hosts)


def upload_map(root: str, yaml_name: Any, yaml_text: Any, image_name: Any, image_b64: Any) -> str:
    """Checks an uploaded map (the YAML text and its image) by reading it as
    ``missionplan plan`` would, then writes both files into the served
    folder (never over a different file); returns the YAML's path."""
    import base64
    import binascii

    from ..maps import load_map

    for field, name, suffixes in (
        ("yaml_name", yaml_name, (".yaml", ".yml")),
        ("image_name", image_name, (".pgm", ".png", ".bmp", ".jpg", ".jpeg")),
    ):
        if (
            not isinstance(name, str)
            or os.path.basename(name) != name
            or not name.endswith(suffixes)
        ):
            raise InputError.of(
                field, f"expected a file name ending in {' or '.join(suffixes)}, got {name!r}"
            )
    if not isinstance(yaml_text, str):
        raise InputError.of("yaml_text", "expected the YAML file's text")
    try:
        image = base64.b64decode(image_b64 or "", validate=True)
    except (binascii.Error, TypeError, ValueError):
        raise InputError.of("image_base64", "expected the image's bytes in base64") from None
    with tempfile.TemporaryDirectory() as tmp:
        with open(os.path.join(tmp, yaml_name), "w", encoding="utf-8") as f:
            f.write(yaml_text)
        with open(os.path.join(tmp, image_name), "wb") as f:
            f.write(image)
        try:
            load_map(os.path.join(tmp, yaml_name))
        except InputError as e:  # MapError: FILE:LINE:COLUMN: reason, named as uploaded
            message = str(e).replace(os.path.join(tmp, ""), "")
            raise InputError(message, "yaml_text", message) from None
    for name, data in ((yaml_name, yaml_text.encode("utf-8")), (image_name, image)):
        full = resolve(root, name, "yaml_name" if name == yaml_name else "image_name")
        if os.path.exists(full):
            with open(full, "rb") as f:
                if f.read() != data:
                    raise InputError.of(
                        "yaml_name" if name == yaml_name else "image_name",
                        f"{name} already exists in the served folder (and differs): "
                        "rename the file before uploading it",
                    )
    for name, data in ((yaml_name, yaml_text.encode("utf-8")), (image_name, image)):
        with open(resolve(root, name), "wb") as f:
            f.write(data)
    return yaml_name


def _bag(planned) -> bytes:
    """The plan as a ROS 2 bag (one .mcap file), read back as bytes."""
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "plan.mcap")
        planned.export("rosbag2", path)
        with open(path, "rb") as f:
            return f.read()


def apply_edit(text: str, op: dict[str, Any]) -> str:
    """One edit of the page (see :mod:`missionplan.web.edit`)."""
    kind = op.get("kind")
    heading = op.get("heading", True)
    if kind == "site":
        return edit.set_site(
            text,
            _field(op, "name"),
            _field(op, "x"),
            _field(op, "y"),
            _heading(heading),
            op.get("new_name"),
        )
    if kind == "delete_site":
        return edit.delete_site(text, _field(op, "name"))
    if kind == "start":
        return edit.set_start(text, _field(op, "x"), _field(op, "y"), _heading(heading))
    if kind == "avoid":
        names = op.get("names")
        if not isinstance(names, list):
            raise InputError.of("names", "expected a list of site names")
        return edit.set_avoid(text, names)
    if kind == "mission":
        return edit.set_mission(text, _field(op, "lines"))[0]
    if kind == "box":
        return edit.add_box(text, *(_field(op, k) for k in ("xmin", "ymin", "xmax", "ymax")))
    if kind == "delete_box":
        return edit.delete_box(text, _field(op, "index"))
    raise InputError.of(
        "kind",
        f"unknown edit {kind!r} (known: site, delete_site, start, avoid, mission, box, delete_box)",
    )


def _field(op: dict[str, Any], key: str) -> Any:
    """A field the edit needs (its type is checked by the edit itself)."""
    if op.get(key) is None:
        raise InputError.of(key, f"missing: the {op.get('kind')!r} edit needs {key!r}")
    return op[key]


def _heading(h: Any) -> Any:
    """Degrees from the page -> radians for the text; True keeps, None removes."""
    import math

    if h is True or h is None:
        return h
    if isinstance(h, bool) or not isinstance(h, (int, float)) or not math.isfinite(h):
        raise InputError.of("heading", f"expected degrees (a number), null or true, got {h!r}")
    return math.radians(float(h))


class _Guard:
    """ASGI middleware: the Host check and the token check, before anything."""

    def __init__(self, app: Starlette, token: str | None, allowed_hosts: list[str] | None) -> None:
        self.app = app
        self.token = token
        self.allowed_hosts = allowed_hosts
        self.state = app.state

    async def __call__(self, scope, receive, send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        headers = {k.decode("latin-1").lower(): v.decode("latin-1") for k, v in scope["headers"]}
        if self.allowed_hosts is not None:
            host = headers.get("host", "")
            hostname = host.rsplit(":", 1)[0] if not host.endswith("]") else host
            hostname = hostname.strip("[]")
            if hostname not in self.allowed_hosts:
                await _send(
                    send,
                    403,
                    f"host {host!r} is not served here (open the address "
                    "missionplan serve printed)",
                )
                return
        if self.token is not None and not self._has_token(scope, headers):
            await _send(
                send,
                403,
                "this server needs its token: open the address with "
                "?token=... that missionplan serve printed",
            )
            return
        await self.app(scope, receive, send)

    def _has_token(self, scope, headers: dict[str, str]) -> bool:
        from urllib.parse import parse_qs

        given = []
        qs = parse_qs(scope.get("query_string", b"").decode("latin-1"))
        given += qs.get("token", [])
        if TOKEN_HEADER in headers:
            given.append(headers[TOKEN_HEADER])
        for part in headers.get("cookie", "").split(";"):
            k, _, v = part.strip().partition("=")
            if k == TOKEN_COOKIE:
                given.append(v)
        assert self.token is not None
        return any(hmac.compare_digest(g.encode(), self.token.encode()) for g in given)


async def _send(send, status: int, message: str) -> None:
    body = json.dumps({"error": message}).encode()
    await send(
        {
            "type": "http.response.start",
            "status": status,
            "headers": [
                (b"content-type", b"application/json"),
                (b"content-length", str(len(body)).encode()),
            ],
        }
    )
    await send({"type": "http.response.body", "body": body})
