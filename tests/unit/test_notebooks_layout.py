"""The teaching notebooks' layout (they are executed by ``.ci/run`` with nbmake).

Coverage: every ``notebooks/*.py`` is a Jupytext percent script that states its learning
goal, ends with exercises, and checks the answers in a hidden cell (tag ``remove-cell``)
with at least one assertion; ``notebooks/README.md`` lists every notebook.
"""

from __future__ import annotations

from pathlib import Path

import pytest

NOTEBOOKS = Path(__file__).resolve().parents[2] / "notebooks"
NAMES = sorted(p.name for p in NOTEBOOKS.glob("*.py"))


def test_there_are_notebooks() -> None:
    assert len(NAMES) >= 2


@pytest.mark.parametrize("name", NAMES)
def test_notebook_states_its_goal_and_checks_its_exercises(name: str) -> None:
    text = (NOTEBOOKS / name).read_text(encoding="utf-8")
    assert "formats: py:percent" in text
    assert "**Learning goal.**" in text
    exercises = text.index("## Exercises")
    hidden = text.index('# %% tags=["remove-cell"]')
    assert exercises < hidden
    assert "assert " in text[hidden:]
    assert f"`{name}`" in (NOTEBOOKS / "README.md").read_text(encoding="utf-8")
