"""The web page of ``missionplan serve``: load a scenario, edit its sites,
start and mission on the map, plan, simulate, save (docs/web.md).

Needs the optional extra ``web`` (Starlette and uvicorn):
``pip install 'missionplan[web]'``. Every script and style the page uses is
in ``static/`` (Leaflet and CodeMirror 5 under ``static/vendor/``), so it
works offline.
"""

from __future__ import annotations

__all__ = ["WebUnavailable", "require_web"]

INSTALL_HINT = "pip install 'missionplan[web]'"


class WebUnavailable(ImportError):
    """Starlette or uvicorn is not installed."""


def require_web() -> None:
    """Raises :class:`WebUnavailable` naming what is missing and how to install it."""
    missing = []
    for module in ("starlette", "uvicorn"):
        try:
            __import__(module)
        except ImportError:
            missing.append(module)
    if missing:
        raise WebUnavailable(
            f"the web page needs {' and '.join(missing)}, which {'is' if len(missing) == 1 else 'are'} "
            f"not installed: {INSTALL_HINT}"
        )
