"""Computed report sections on disk: serialisation and a cache keyed by code and input.

No equation of the paper is implemented here.  A :class:`~ftvib.reports.content.base.Section`
is plain data (blocks of strings and numbers, figures as ``line_figure`` specs), so it is
stored as JSON, with tuples tagged so that they come back as tuples (matplotlib dash
patterns and axis limits need them).  The cache key (:func:`section_key`) is a SHA-256 of
every source and data file of the installed ftvib stages (so any change of code, template
or data invalidates it), the versions of Python and the numerical libraries, the input
file's text and name, and the section's name; the same key therefore means the same
section, byte for byte.  Files live in ``<cache>/report/`` and go through the cache
protocol (:mod:`ftvib.cache.entry`: atomic, with a SHA-256 sidecar checked on reading);
``FTVIB_REPORT_CACHE=off`` turns the cache off.
"""

from __future__ import annotations

import hashlib
import json
import platform
from functools import lru_cache
from importlib import metadata
from pathlib import Path
from typing import Any

import ftvib
import ftvib.codegen
import ftvib.derivation  # the package only (no SymPy): its folder enters the key
import ftvib.reports
import ftvib.templates
from ftvib.cache import check_cache, entry_path, read_entry, write_entry
from ftvib.input.config import Config
from ftvib.reports.content.base import Section
from ftvib.reports.figcache import enabled, spec_figure

#: Distributions whose versions enter the key.
KEY_DISTRIBUTIONS = ("numpy", "sympy", "mpmath", "matplotlib", "pint", "jinja2", "latex2mathml")
#: File suffixes of the package that enter the key.
KEY_SUFFIXES = (".py", ".j2", ".css", ".toml", ".csv")


def _encode(obj: Any) -> Any:
    if isinstance(obj, tuple):
        return {"__tuple__": [_encode(v) for v in obj]}
    if isinstance(obj, list):
        return [_encode(v) for v in obj]
    if isinstance(obj, dict):
        if "__tuple__" in obj:
            raise ValueError("a section may not hold the key '__tuple__'")
        return {str(k): _encode(v) for k, v in obj.items()}
    if hasattr(obj, "tolist"):
        return _encode(obj.tolist())
    if obj is None or isinstance(obj, bool | int | float | str):
        return obj
    raise TypeError(f"a section holds a {type(obj).__name__}, which is not plain data")


def _decode(obj: Any) -> Any:
    if isinstance(obj, list):
        return [_decode(v) for v in obj]
    if isinstance(obj, dict):
        if set(obj) == {"__tuple__"}:
            return tuple(_decode(v) for v in obj["__tuple__"])
        return {k: _decode(v) for k, v in obj.items()}
    return obj


def section_to_json(sec: Section) -> str:
    """JSON text of a section (its figures by spec)."""
    figs = []
    for f in sec.figures:
        if f.spec is None:
            raise ValueError(f"figure {f.name!r} has no spec and cannot be stored")
        figs.append({"name": f.name, "caption": f.caption, "spec": f.spec})
    doc = {
        "id": sec.id,
        "title": sec.title,
        "blocks": sec.blocks,
        "figures": figs,
        "summary": sec.summary,
        "failures": sec.failures,
    }
    return json.dumps(_encode(doc), sort_keys=True, separators=(",", ":"))


def section_from_json(text: str) -> Section:
    """Return the section stored by :func:`section_to_json`."""
    doc = _decode(json.loads(text))
    figs = [spec_figure(f["name"], f["caption"], f["spec"]) for f in doc["figures"]]
    return Section(
        id=doc["id"],
        title=doc["title"],
        blocks=doc["blocks"],
        figures=figs,
        summary=doc["summary"],
        failures=doc.get("failures", []),
    )


def _stage_dirs() -> list[Path]:
    mods = (ftvib, ftvib.derivation, ftvib.codegen, ftvib.reports, ftvib.templates)
    return sorted({Path(m.__file__).resolve().parent for m in mods})  # type: ignore[arg-type]


@lru_cache(maxsize=1)
def code_hash() -> str:
    """SHA-256 of the stages' source and data files and of the library versions."""
    h = hashlib.sha256()
    for root in _stage_dirs():
        for path in sorted(root.rglob("*")):
            if path.suffix in KEY_SUFFIXES and "__pycache__" not in path.parts:
                h.update(str(path.relative_to(root.parent)).encode())
                h.update(b"\0")
                h.update(path.read_bytes())
    versions = {"python": platform.python_version()}
    for dist in ("ftvib", *KEY_DISTRIBUTIONS):
        try:
            versions[dist] = metadata.version(dist)
        except metadata.PackageNotFoundError:
            versions[dist] = "-"
    h.update(json.dumps(versions, sort_keys=True).encode())
    return h.hexdigest()


def section_key(config: Config, name: str) -> str:
    """Return the cache key of section ``name`` of the report of ``config``."""
    doc = {
        "code": code_hash(),
        "input": config.source_text,
        "input_name": config.source_name,
        "section": name,
    }
    return hashlib.sha256(json.dumps(doc, sort_keys=True).encode()).hexdigest()


def _path(key: str) -> Path:
    return entry_path("report", key[:2], f"{key}.json")


def load_section(config: Config, name: str) -> Section | None:
    """Return the cached section, or None (missing, damaged, or the cache is off).

    The cache folder and its sub-folders are checked first, even with the report cache
    off: the sections import kernels from it, and a folder others can write is refused
    here (exit status 2) rather than in each section.

    Raises
    ------
    ftvib.cache.CacheError
        For a cache folder others can write or another user's.
    """
    check_cache()
    if not enabled():
        return None
    path = _path(section_key(config, name))
    return read_entry(path, "report section", lambda data: section_from_json(data.decode("utf-8")))


def store_section(config: Config, name: str, sec: Section) -> None:
    """Cache a computed section (skipped silently if the cache is off or not writable).

    A section that failed is not cached, so the next run tries again.
    """
    if not enabled() or sec.failures:
        return
    data = section_to_json(sec).encode("utf-8")
    write_entry(_path(section_key(config, name)), data, required=False)
