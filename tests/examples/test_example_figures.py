"""Every example draws its figures (the gallery of the documentation shows them).

Coverage: ``figure()`` of each example of ``examples/`` returns a matplotlib figure whose
axes all hold plotted lines with finite data; running the file as a script (what
sphinx-gallery does) calls it.
"""

from __future__ import annotations

import numpy as np
import pytest
from example_tools import EXAMPLES, load_example
from matplotlib.figure import Figure
from matplotlib.pyplot import close

NAMES = sorted(p.stem for p in EXAMPLES.glob("*.py"))


@pytest.mark.parametrize("name", NAMES)
def test_example_draws_its_figure(name: str) -> None:
    module = load_example(name)
    fig = module.figure()
    assert isinstance(fig, Figure)
    assert fig.axes and all(ax.lines for ax in fig.axes)
    for ax in fig.axes:
        for line in ax.lines:
            assert np.all(np.isfinite(np.asarray(line.get_ydata(), dtype=float)))
    close("all")
    source = (EXAMPLES / f"{name}.py").read_text(encoding="utf-8")
    assert "    figure()\n    plt.show()\n" in source.split('if __name__ == "__main__":')[1]
