"""Report appendix "Reproducibility": versions, the input file with its hash, the command.

No equation of the paper is implemented here.
"""

from __future__ import annotations

import platform
import shlex
from importlib import metadata
from typing import Any

from ftvib.input.config import DEFAULT_NAME
from ftvib.reports.content.base import ReportData

#: Distributions whose versions the appendix lists, in this order.
DISTRIBUTIONS = (
    "ftvib",
    "sympy",
    "numpy",
    "mpmath",
    "scipy",
    "matplotlib",
    "jinja2",
    "latex2mathml",
    "pint",
)


def versions() -> dict[str, str]:
    """``{name: version}`` of Python and :data:`DISTRIBUTIONS` (``"not installed"`` if absent)."""
    out = {"Python": platform.python_version()}
    for dist in DISTRIBUTIONS:
        try:
            out[dist] = metadata.version(dist)
        except metadata.PackageNotFoundError:
            out[dist] = "not installed"
    return out


def rebuild_command(data: ReportData) -> str:
    """Return the command that rebuilds this report (default ``--out`` and formats).

    The formats are left out on purpose: the report's text is the same whichever formats
    are written, so the HTML and LaTeX do not depend on ``--format``.
    """
    parts = ["ftvib", "report"]
    if data.config.source_name != DEFAULT_NAME:
        parts += ["--config", data.config.source_name]
    return " ".join(shlex.quote(p) for p in parts)


def build(data: ReportData) -> dict[str, Any]:
    """Build the context's ``appendix`` dict."""
    from ftvib.derivation.results import cache_key

    name = data.config.source_name
    table = versions()
    table["derivation (cache key)"] = cache_key()
    return {
        "versions": table,
        "command": rebuild_command(data),
        "input_name": "ftvib/data/paper_bridge.toml (embedded default)"
        if name == DEFAULT_NAME
        else name,
        "input_text": data.config.source_text,
        "input_sha256": data.config.sha256,
        "notes": [
            "The report is deterministic: the same input and versions give byte-identical "
            "HTML and LaTeX (no dates; figures without metadata; fixed number formatting).",
            "The derivation's cache key is the SHA-256 of the derivation's source files and "
            "of the SymPy and ftvib versions: the same key means the same equations.",
        ],
    }
