"""Input-file text with a ``[vehicle]`` table for the vehicle tests (the paper's bridge)."""

from __future__ import annotations

from ftvib.input.config import default_config_text

#: The paper's bridge: the package's default input file (its ``[beam]`` and ``[report]``).
BEAM = default_config_text()
GOOD = {"mass": '"20 t"', "stiffness": '"2000 kN/m"', "speed": '"72 km/h"'}


def table(**lines: str | None) -> str:
    """The bridge with a ``[vehicle]`` table: :data:`GOOD` updated by ``lines`` (None: left out)."""
    body = "\n".join(f"{k} = {v}" for k, v in {**GOOD, **lines}.items() if v is not None)
    return f"{BEAM}\n[vehicle]\n{body}\n"
