"""The documentation site: every public name has its page, and a browser shows the pages.

Coverage:

* every public name of ``ftvib`` (``ftvib.__all__``) is documented by an autodoc directive
  of ``docs/api.md`` (the build's numpydoc validation then checks its docstring), and every
  example of ``examples/`` has a gallery page (sphinx-gallery runs them all);
* on the site built by ``.ci/run`` (``sphinx-build -W``, its folder in ``FTVIB_DOCS_HTML``):
  each example's gallery page shows its own figure (a PNG that is not blank), and a
  real-browser screenshot (headless Chromium) of the index and of one gallery page is
  checked as the report's screenshot is (``test_report_external.py``): enough dark pixels
  for a page of text, the page's own links, no script error text.

Outside CI, without a built site, the browser tests skip (build it with
``sphinx-build -W docs docs/_build/html`` and set ``FTVIB_DOCS_HTML=docs/_build/html``).
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from docs_tools import built_site
from PIL import Image
from report_tools import chromium, dark_fraction, ink_box, screenshot

import ftvib

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = sorted(p.stem for p in (ROOT / "examples").glob("*.py"))


def test_every_public_name_has_an_api_entry() -> None:
    page = (ROOT / "docs" / "api.md").read_text(encoding="utf-8")
    documented = set(re.findall(r"^\.\. auto(?:function|class|exception):: ([\w.]+)", page, re.M))
    short = {name.rsplit(".", 1)[1] for name in documented}
    public = set(ftvib.__all__) - {"__version__"}
    assert public - short == set()
    for name in documented:  # each directive names an object that exists
        module, _, attr = name.rpartition(".")
        assert getattr(__import__(module, fromlist=[attr]), attr) is not None


def test_every_example_has_a_gallery_page_with_its_figure() -> None:
    site = built_site()
    index = (site / "auto_examples" / "index.html").read_text(encoding="utf-8")
    assert "<h1>Gallery of examples" in index  # the header, not examples/README.md as rST
    for name in EXAMPLES:
        assert f'href="{name}.html' in index, name
        page = (site / "auto_examples" / f"{name}.html").read_text(encoding="utf-8")
        images = re.findall(rf'src="(\.\./_images/sphx_glr_{name}_\d+\.png)"', page)
        assert images, name
        for src in images:
            img = Image.open(site / "auto_examples" / src).convert("L")
            assert img.width > 300 and ink_box(img) is not None, src
            assert dark_fraction(img) > 0.002, src  # axes, ticks and curves, not a blank


@pytest.mark.browser
@pytest.mark.parametrize(
    ("page", "links"),
    [
        ("index.html", ["guide/install.html", "api.html", "derivation.html", "auto_examples/"]),
        ("auto_examples/paper_bridge.html", ["../api.html", "sphx_glr_paper_bridge_001.png"]),
    ],
)
def test_site_page_renders_in_chromium(tmp_path: Path, page: str, links: list[str]) -> None:
    path = built_site() / page
    img = screenshot(tmp_path, path, Path(page).stem)
    # A blank or unstyled-error page has (almost) no dark pixels; these pages are full of
    # text (and the gallery page of figures): 0.5 % is far below what text covers (~5 %).
    assert dark_fraction(img) > 0.005
    box = ink_box(img)
    assert box is not None and box[2] - box[0] > img.width // 2  # the layout spans the page
    dom = chromium(tmp_path, path, "--dump-dom").stdout
    for link in links:
        assert link in dom, link
    assert "Traceback" not in dom and "Error" not in re.sub(r"<[^>]+>", " ", dom).split()
