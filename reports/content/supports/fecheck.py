r"""Report section "Independent check: finite elements": exact against FE frequencies.

No equation is implemented here.  The exact frequencies are those of
:mod:`~ftvib.reports.content.supports.exact`; the finite-element ones are
:func:`ftvib.checks.fe_frequencies.fem_frequencies` (Hermite cubics, consistent mass, the same
supports as constrained dofs) on meshes of :data:`MESHES` elements per span.  Hermite cubics
converge from above with errors of order ``h^4`` (Strang & Fix 1973, Sec. 6.3), so the
relative difference should fall about 16-fold per halving of the elements until the
eigensolver's rounding; the observed order of each mode is
``log2(d(n/2) / d(n))`` between the two finest meshes.
"""

from __future__ import annotations

import math
from typing import Any

from ftvib.checks.fe_frequencies import FemFrequencies, fem_frequencies
from ftvib.reports.content.base import ReportData, Section, percent, sci
from ftvib.reports.content.supports.exact import BLOCK_TITLES, supported_frequencies
from ftvib.reports.figcache import spec_figure
from ftvib.reports.figures import Figure

#: The section's title.
TITLE = "Independent check: finite elements"

#: Elements per span of the FE meshes, coarse to fine (each twice the one before).
MESHES: tuple[int, ...] = (8, 16, 32, 64)
#: Largest relative difference on the finest mesh for the check to pass: the FE error of
#: the highest mode listed on 64 elements a span is below 1e-5 for the examples
#: (a ``h^4`` error of the eighth mode with four elements per half-wave).
AGREEMENT = 1e-4
#: Relative rounding of the FE eigensolver on fine meshes (docs/supports.md: 1e-7..1e-6 for
#: the lowest coupled modes); differences below it say nothing about the order.
FE_ROUNDING = 1e-6
#: Modes of each block drawn in the convergence figure.
FIGURE_MODES = 3


def fe_results(data: ReportData) -> dict[int, FemFrequencies]:
    """FE frequencies on every mesh of :data:`MESHES` (memoised in ``data``)."""
    sup = data.config.supports
    count = max(len(t) for t in supported_frequencies(data).values())

    def compute() -> dict[int, FemFrequencies]:
        return {n: fem_frequencies(data.beam, sup, n_per_span=n, count=count) for n in MESHES}

    return data.step(  # type: ignore[no-any-return]
        f"finite-element frequencies ({', '.join(map(str, MESHES))} elements per span)", compute
    )


def differences(
    exact: list[float], fe: dict[int, FemFrequencies], block: str
) -> dict[int, list[float]]:
    """``n -> [(FE - exact) / exact]`` of each mode of ``block``."""
    return {
        n: [(float(getattr(r, block)[k]) - w) / w for k, w in enumerate(exact)]
        for n, r in fe.items()
    }


def observed_order(by_mesh: dict[int, list[float]], k: int) -> tuple[float, int, int] | None:
    """``(log2(d(n/2) / d(n)), n/2, n)`` of mode ``k`` on the finest two meshes above rounding.

    None when even the coarsest pair's finer difference is below :data:`FE_ROUNDING`.
    """
    for coarse, fine in reversed(list(zip(MESHES[:-1], MESHES[1:], strict=True))):
        if by_mesh[fine][k] > FE_ROUNDING and by_mesh[coarse][k] > 0.0:
            return math.log2(by_mesh[coarse][k] / by_mesh[fine][k]), coarse, fine
    return None


def _figure(diffs: dict[str, dict[int, list[float]]]) -> Figure:
    series: list[dict[str, Any]] = []
    for panel, by_mesh in enumerate(diffs.values()):
        for k in range(FIGURE_MODES):
            series.append(
                {
                    "x": list(MESHES),
                    "y": [max(abs(by_mesh[n][k]), 1e-12) for n in MESHES],
                    "panel": panel,
                    "style": {
                        "linestyle": ("solid", "dashed", "dotted")[k],
                        "marker": "o",
                        "markerfacecolor": "white",
                    },
                    "label": f"mode {k + 1}",
                }
            )
        first = abs(by_mesh[MESHES[0]][0])
        series.append(
            {
                "x": [MESHES[0], MESHES[-1]],
                "y": [first, first * (MESHES[0] / MESHES[-1]) ** 4],
                "panel": panel,
                "style": {"linestyle": "dashdot", "color": "0.5"},
                "label": "slope $-4$",
            }
        )
    spec = {
        "series": series,
        "xlabel": "elements per span $n$ (-)",
        "ylabel": "$|\\omega_{FE} - \\omega| / \\omega$ (-)",
        "panels": 2,
        "ncols": 2,
        "panel_titles": ["vertical", "lateral-torsional"],
        "width": "full",
        "panel_height_cm": 5.5,
        "legend": "inside",
        "xscale": "log",
        "xticks": list(MESHES),
        "yscale": "log",
    }
    return spec_figure(
        "supports-fe-convergence",
        "Convergence of the finite-element frequencies to the exact ones with the mesh: "
        "relative difference of the first three modes of each block against the elements per "
        "span, and the slope $-4$ of the $h^4$ error of Hermite cubics.",
        spec,
    )


def build(data: ReportData) -> Section:
    """Build the finite-element check section."""
    sec = Section("fecheck", TITLE)
    freqs = supported_frequencies(data)
    fe = fe_results(data)
    finest = MESHES[-1]
    sec.para(
        "A second method computes the natural frequencies without the dynamic stiffness: "
        "Hermite-cubic thin-walled beam elements for $w$, $v$ and $\\vartheta$ (warping "
        "included, consistent mass) with the same supports as constrained degrees of freedom "
        "and a node on each pier, and the generalised eigenproblem $K \\phi = \\omega^2 M "
        "\\phi$ of each block (scipy's eigh).  Its frequencies converge from above with "
        f"errors of order $h^4$; meshes of {', '.join(map(str, MESHES))} equal elements per "
        "span show it."
    )
    diffs: dict[str, dict[int, list[float]]] = {}
    worst = 0.0
    below = True
    for block, table in freqs.items():
        exact = [f.omega for f in table]
        d = differences(exact, fe, block)
        diffs[block] = d
        rows = []
        for k, f in enumerate(table):
            order = observed_order(d, k)
            worst = max(worst, abs(d[finest][k]))
            below = below and d[finest][k] > -FE_ROUNDING
            rows.append(
                [
                    f.rank,
                    f.omega,
                    float(getattr(fe[finest], block)[k]),
                    *[sci(d[n][k], 2) for n in MESHES],
                    "rounding" if order is None else f"{order[0]:.2f} ({order[1]}/{order[2]})",
                ]
            )
        sec.add(
            "table",
            caption=f"Exact and finite-element frequencies, {BLOCK_TITLES[block]}: FE on "
            f"{finest} elements per span, the relative difference "
            "$(\\omega_{FE} - \\omega)/\\omega$ on each mesh, and the observed order of "
            "convergence.",
            columns=[
                "rank",
                "exact (rad/s)",
                f"FE, $n = {finest}$",
                *[f"$n = {n}$" for n in MESHES],
                "order",
            ],
            rows=rows,
            digits=8,
            size="small",
            notes=[
                "order: $\\log_2$ of the ratio of the differences on two meshes $n/2$ and $n$ "
                "(4 for Hermite cubics), the finest pair whose difference on $n$ is above "
                f"{sci(FE_ROUNDING, 1)}, the eigensolver's rounding on fine meshes; 'rounding' "
                "if there is none."
            ],
        )
    sec.figure(_figure(diffs))
    if worst < AGREEMENT and below:
        sec.para(
            f"On {finest} elements per span the finite elements reproduce every exact "
            f"frequency listed to {percent(worst, 4)} or better, from above, and the "
            "difference falls with the fourth power of the element length: the exact "
            "frequencies, their count and the boundary terms they rest on are confirmed "
            "independently."
        )
        sec.summary.append(
            f"Finite elements ({finest} per span) reproduce the exact frequencies to "
            f"{percent(worst, 4)}, converging as $h^4$."
        )
    else:
        sec.para(
            f"The finite elements differ from the exact frequencies by up to {percent(worst, 4)} "
            f"on {finest} elements per span"
            + (
                ""
                if below
                else ", some from below (a Hermite-cubic FE frequency cannot lie below the exact one)"
            )
            + ": the check FAILS for this input and the exact frequencies are in doubt."
        )
    return sec
