"""An on-disk cache of rendered report figures, keyed by what the figure shows.

No equation of the paper is implemented here.  Rendering a figure (SVG for the HTML, PDF
for LaTeX) costs far more than computing its data, and the result depends only on the data,
the plotting code and the matplotlib version.  :func:`spec_key` hashes exactly these: the
canonical JSON of the figure's *spec* (the arguments of :func:`~ftvib.reports.figures.line_figure`,
floats written exactly), the source of :mod:`ftvib.reports.figures`, the print style and the
matplotlib and ftvib versions.  Files live in ``<cache>/figures/`` and go through the
cache protocol (:mod:`ftvib.cache.entry`: written atomically with a SHA-256 sidecar that
is checked on every read; a damaged file is reported and rendered again).  Renderings are
also kept in memory for the rest of the process.  Set the environment variable
``FTVIB_REPORT_CACHE=off`` to render every figure afresh (the memory copy is still used
within one run).
"""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Callable, Mapping
from importlib import metadata
from pathlib import Path
from typing import Any

import matplotlib

from ftvib.cache import entry_path, read_entry, write_entry
from ftvib.reports import figures


def _canonical(obj: Any) -> Any:
    """JSON-ready form of a spec: arrays and tuples as lists, floats exact."""
    if isinstance(obj, Mapping):
        return {str(k): _canonical(v) for k, v in sorted(obj.items(), key=lambda kv: str(kv[0]))}
    if hasattr(obj, "tolist"):
        return _canonical(obj.tolist())
    if isinstance(obj, list | tuple):
        return [_canonical(v) for v in obj]
    if isinstance(obj, bool | int | str) or obj is None:
        return obj
    if isinstance(obj, float):
        return repr(obj)  # exact, and JSON-safe for NaN and infinities
    raise TypeError(f"figure spec holds a {type(obj).__name__}, which has no canonical form")


def _environment() -> str:
    try:
        version = metadata.version("ftvib")
    except metadata.PackageNotFoundError:  # pragma: no cover - source checkout
        version = "unknown"
    source = Path(figures.__file__).read_bytes()
    return json.dumps(
        {
            "matplotlib": matplotlib.__version__,
            "ftvib": version,
            "figures.py": hashlib.sha256(source).hexdigest(),
            "rc": {k: repr(v) for k, v in sorted(figures.PAPER_RC.items())},
        },
        sort_keys=True,
    )


def spec_key(spec: Mapping[str, Any]) -> str:
    """SHA-256 hex key of a figure spec in the current plotting environment."""
    text = json.dumps(_canonical(spec), sort_keys=True, separators=(",", ":"))
    return hashlib.sha256((_environment() + "\n" + text).encode("utf-8")).hexdigest()


def _path(key: str, fmt: str) -> Path:
    return entry_path("figures", key[:2], f"{key}.{fmt}")


#: Environment variable that turns the on-disk report caches off (``off``, ``0``, ``no``).
CACHE_ENV = "FTVIB_REPORT_CACHE"

_MEMORY: dict[tuple[str, str], bytes] = {}


def enabled() -> bool:
    """Whether the on-disk report caches are used (``FTVIB_REPORT_CACHE`` is not ``off``)."""
    return os.environ.get(CACHE_ENV, "").strip().lower() not in ("off", "0", "no")


def load(key: str, fmt: str) -> bytes | None:
    """Return the cached ``fmt`` (``"svg"`` or ``"pdf"``) rendering of ``key``, or None."""
    if (key, fmt) in _MEMORY:
        return _MEMORY[(key, fmt)]
    if not enabled():
        return None
    data = read_entry(_path(key, fmt), "figure", bytes)
    if data is None:
        return None
    _MEMORY[(key, fmt)] = data
    return data


def store(key: str, fmt: str, data: bytes) -> None:
    """Cache ``data``; a cache that cannot be written is skipped silently (it is only a cache)."""
    _MEMORY[(key, fmt)] = data
    if not enabled():
        return
    write_entry(_path(key, fmt), data, required=False)


def spec_figure(name: str, caption: str, spec: Mapping[str, Any]) -> figures.Figure:
    """Return a :class:`~ftvib.reports.figures.Figure` drawn by ``line_figure(**spec)``, cached."""
    frozen = dict(spec)
    make: Callable[[], Any] = lambda: figures.line_figure(**frozen)  # noqa: E731
    return figures.Figure(name, caption, make, key=spec_key(frozen), spec=frozen)


def prerender(figs: list[figures.Figure], formats: list[str], progress: Any = None) -> None:
    """Render the keyed figures of ``figs`` in ``formats`` (``"svg"``, ``"pdf"``) into the cache."""
    for fig in figs:
        if fig.key is None:
            continue
        todo = [f for f in formats if load(fig.key, f) is None]
        if not todo:
            continue
        if progress:
            progress(f"figure {fig.name}")
        for f in todo:
            store(fig.key, f, figures.render_figure(fig, f))
