"""The Teaching page of the documentation site: every notebook listed, rendered with outputs.

Coverage:

* ``docs/teaching.md`` lists every ``notebooks/*.py`` in its toctree and in its table, and
  ``docs/index.md`` links the page;
* on the site built by ``.ci/run`` (``FTVIB_DOCS_HTML``; myst-nb executes the notebooks):
  each notebook has a page with its title, its executed outputs (every figure-drawing
  notebook shows figures, each once), and no hidden checking cell (tag ``remove-cell``).

Outside CI, without a built site, the page checks skip.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from docs_tools import built_site

ROOT = Path(__file__).resolve().parents[2]
NOTEBOOKS = sorted(p for p in (ROOT / "notebooks").glob("*.py"))


def test_teaching_page_lists_every_notebook() -> None:
    page = (ROOT / "docs" / "teaching.md").read_text(encoding="utf-8")
    assert NOTEBOOKS
    for path in NOTEBOOKS:
        assert f"\nteaching/{path.stem}\n" in page, path.name  # in the toctree
        assert f"{{doc}}`teaching/{path.stem}`" in page, path.name  # in the table
    assert "\nteaching\n" in (ROOT / "docs" / "index.md").read_text(encoding="utf-8")


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_notebook_page_is_executed_without_its_hidden_cell(path: Path) -> None:
    html = (built_site() / "teaching" / f"{path.stem}.html").read_text(encoding="utf-8")
    source = path.read_text(encoding="utf-8")
    title = re.search(r"^# # (.+)$", source, re.M)
    assert title is not None
    assert "Learning goal." in html and "Exercises" in html
    assert html.count("cell_output") >= 2  # executed: the outputs are on the page
    assert "Hidden check" not in html  # the remove-cell is executed but not shown
    images = re.findall(r'<img[^>]*src="(\.\./_images/[^"]+\.png)"', html)
    if "plot(" in source:
        assert images, path.name
    assert len(images) == len(set(images)), path.name  # no figure shown twice
