"""Where the benchmark scripts write their results: ``benchmarks/results/<name>.json``."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from ftvib.cache import atomic_write_text

#: The folder of the result files (kept in the repository).
RESULTS = Path(__file__).resolve().parent / "results"


def write_result(name: str, result: Any) -> Path:
    """Write ``result`` as indented JSON to ``results/<name>.json`` (atomically)."""
    out = RESULTS / f"{name}.json"
    atomic_write_text(out, json.dumps(result, indent=2) + "\n")
    return out
