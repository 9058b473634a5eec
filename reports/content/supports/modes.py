"""Report section "Exact modes": the mode shapes on the supports, their orthogonality, the point of interest.

No equation is implemented here.  The modes are :func:`ftvib.free.supports.modes.supported_modes`
(null vectors of the assembled dynamic stiffness at the certified roots, unit modal mass in
the mass operator derived from the kinetic energy); their modal mass and stiffness matrices
are :func:`~ftvib.free.supports.modes.energy_matrices`.  The point of interest is ``[report]
at`` or, by default, the middle of the longest span (:func:`point_of_interest`).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ftvib.checks.fe_assembly import COMPONENTS
from ftvib.checks.fe_frequencies import fem_modes
from ftvib.free.supports.modes import SupportedMode, energy_matrices, supported_modes
from ftvib.input.config import Config
from ftvib.reports.content.base import ReportData, Section, sci
from ftvib.reports.figcache import spec_figure
from ftvib.reports.figures import Figure

#: The section's title.
TITLE = "Exact modes"

#: Modes of each block computed (orthogonality table) and drawn (figures).
COUNT = 6
DRAWN = 4
#: Points along the beam of the mode-shape figures.
POINTS = 401
#: Finite elements per span of the FE check of the mode shapes.
FE_ELEMENTS = 64
#: The fields of each block.
FIELDS: dict[str, tuple[str, ...]] = {"vertical": ("w",), "coupled": ("v", "theta")}


def point_of_interest(config: Config) -> float:
    """Return ``[report] at`` in m, or the middle of the longest span (the first of equal ones)."""
    if config.report_at is not None:
        return config.report_at
    sup = config.supports
    if sup is None:
        return config.beam.span / 2
    longest = max(range(len(sup.spans)), key=lambda i: (sup.spans[i], -i))
    return sum(sup.spans[:longest]) + sup.spans[longest] / 2


def exact_modes(data: ReportData) -> dict[str, list[SupportedMode]]:
    """Return the :data:`COUNT` lowest modes of each block (memoised in ``data``)."""
    sup = data.config.supports
    if sup is None:
        raise ValueError("the modes section needs a [supports] table")

    def compute() -> dict[str, list[SupportedMode]]:
        return {b: supported_modes(data.beam, sup, COUNT, b) for b in ("vertical", "coupled")}

    return data.step(f"exact modes ({COUNT} of each block)", compute)  # type: ignore[no-any-return]


def _normalised(f: np.ndarray) -> list[float]:
    peak = float(np.max(np.abs(f)))
    return (f / peak).tolist() if peak > 0 else f.tolist()


def _marks(data: ReportData, at: float, panel: int) -> list[dict[str, Any]]:
    """Return a dotted line at the point of interest and triangles on the supports."""
    sup = data.config.supports
    assert sup is not None
    held = [0.0, *sup.piers, sup.length]
    return [
        {
            "x": [at, at],
            "y": [-1.1, 1.1],
            "panel": panel,
            "style": {"linestyle": "dotted", "color": "0.5"},
        },
        {
            "x": held,
            "y": [0.0] * len(held),
            "panel": panel,
            "style": {"linestyle": "none", "marker": "^", "color": "black"},
        },
    ]


def mode_figure(data: ReportData, block: str, modes: list[SupportedMode], at: float) -> Figure:
    """Return the figure of the first :data:`DRAWN` modes of ``block``, each scaled to a peak of 1."""
    length = modes[0].length
    x = np.linspace(0.0, length, POINTS)
    series: list[dict[str, Any]] = []
    titles = []
    for panel, mode in enumerate(modes[:DRAWN]):
        w, v, theta = mode.shape(x)
        if block == "vertical":
            series.append(
                {
                    "x": x.tolist(),
                    "y": _normalised(w),
                    "panel": panel,
                    "style": "solid",
                    "label": "$w$" if panel == 0 else None,
                }
            )
        else:
            series.append(
                {
                    "x": x.tolist(),
                    "y": _normalised(v),
                    "panel": panel,
                    "style": "solid",
                    "label": "$v$" if panel == 0 else None,
                }
            )
            series.append(
                {
                    "x": x.tolist(),
                    "y": _normalised(theta),
                    "panel": panel,
                    "style": "dashed",
                    "label": "$\\vartheta$" if panel == 0 else None,
                }
            )
        series += _marks(data, at, panel)
        titles.append(f"$\\omega_{mode.rank}$ = {mode.omega:.4g} rad/s")
    for s in series:
        if s.get("label") is None:
            s.pop("label", None)
    spec = {
        "series": series,
        "xlabel": "$x$ (m)",
        "ylabel": "shape / peak (-)",
        "panels": len(titles),
        "ncols": 2,
        "panel_titles": titles,
        "width": "full",
        "panel_height_cm": 3.6,
        "ylim": (-1.15, 1.15),
        "legend": "inside",
    }
    what = (
        "vertical bending modes $w_k(x)$"
        if block == "vertical"
        else "coupled lateral-torsional modes, $v_k(x)$ (solid) and $\\vartheta_k(x)$ (dashed)"
    )
    return spec_figure(
        f"supports-modes-{block}",
        f"The first {len(titles)} exact {what}, each field scaled to a peak of 1; triangles "
        f"mark the supports, the dotted line the point of interest $x$ = {sci(at, 5)} m.",
        spec,
    )


def fe_shape_differences(
    data: ReportData, modes: dict[str, list[SupportedMode]]
) -> dict[str, list[float]]:
    """Return, per block and mode, the largest nodal difference of the FE mode from the exact one.

    Each field's difference is relative to its exact peak on the nodes; the FE mode's sign is
    that of its projection on the exact one (``eigh`` leaves it open); with unit modal mass
    on both sides no other scaling is applied.
    """
    sup = data.config.supports
    assert sup is not None
    out: dict[str, list[float]] = {}
    for block, table in modes.items():

        def compute(block: str = block, n: int = len(table)) -> Any:
            return fem_modes(data.beam, sup, block, n_per_span=FE_ELEMENTS, count=n)

        fe = data.step(f"finite-element modes, {block} ({FE_ELEMENTS} elements per span)", compute)
        diffs = []
        for k, mode in enumerate(table):
            exact = dict(zip(("w", "v", "theta"), mode.shape(fe.x), strict=True))
            approx = {f: fe.nodal[k, :, COMPONENTS.index(f)] for f in FIELDS[block]}
            dot = sum(float(np.dot(exact[f], approx[f])) for f in FIELDS[block])
            sign = 1.0 if dot >= 0 else -1.0
            diffs.append(
                max(
                    float(np.max(np.abs(sign * approx[f] - exact[f])) / np.max(np.abs(exact[f])))
                    for f in FIELDS[block]
                )
            )
        out[block] = diffs
    return out


def _at(values: np.ndarray, peak: float) -> float:
    """Return the value at the point, 0 where it is rounding (below 1e-9 of the field's peak)."""
    value = float(values)
    return 0.0 if abs(value) <= 1e-9 * peak else value


def _at_rows(modes: dict[str, list[SupportedMode]], at: float) -> list[list[Any]]:
    rows: list[list[Any]] = []
    for block, table in modes.items():
        for m in table:
            fields = m.shape(at)
            peaks = [float(np.max(np.abs(f))) for f in m.shape(np.linspace(0.0, m.length, POINTS))]
            w, v, theta = (_at(f, p) for f, p in zip(fields, peaks, strict=True))
            if block == "vertical":
                rows.append(["vertical", m.rank, m.omega, w, None, None, None])
            else:
                rows.append(
                    ["lateral-torsional", m.rank, m.omega, None, v, theta, peaks[1] / peaks[2]]
                )
    return rows


def build(data: ReportData) -> Section:
    """Build the exact-modes section."""
    sec = Section("modes", TITLE)
    sup = data.config.supports
    assert sup is not None
    at = point_of_interest(data.config)
    modes = exact_modes(data)
    sec.para(
        "At each certified frequency the assembled dynamic stiffness is singular; its null "
        "vector gives the end displacements of every member, and $y(x) = e^{A (x - x_p)} y(x_p)$ "
        "the fields between them, exactly.  Each mode is scaled to unit modal mass in the mass "
        "operator of the kinetic energy, $\\int (m w_k^2 + m v_k^2 + \\Theta_M \\vartheta_k^2)\\,dx "
        "= 1$ (derived by SymPy), and its first lobe is positive."
    )
    for block, table in modes.items():
        sec.figure(mode_figure(data, block, table, at))
    sec.add(
        "table",
        caption=f"The exact modes at the point of interest $x$ = {sci(at, 6)} m "
        + (
            "(the input's [report] at)"
            if data.config.report_at is not None
            else "(the middle of the longest span)"
        )
        + ", in unit modal mass, and the ratio of the peaks of $v$ and $\\vartheta$.",
        columns=[
            "block",
            "rank",
            "$\\omega$ (rad/s)",
            "$w_k$",
            "$v_k$",
            "$\\vartheta_k$",
            "max$|v|$ / max$|\\vartheta|$ (m)",
        ],
        rows=_at_rows(modes, at),
        digits=4,
        size="small",
        notes=[
            "Unit modal mass: $w_k$, $v_k$ in m per $\\sqrt{\\mathrm{kg}}$, $\\vartheta_k$ in rad per $\\sqrt{\\mathrm{kg\\,m^2}}$."
        ],
    )
    worst = {}
    for block, table in modes.items():
        mass, stiffness = energy_matrices(data.beam, sup, table)
        omega2 = np.array([m.omega**2 for m in table])
        off_m = float(np.max(np.abs(mass - np.eye(len(table)))))
        off_k = float(
            np.max(np.abs(stiffness / np.sqrt(np.outer(omega2, omega2)) - np.eye(len(table))))
        )
        worst[block] = max(off_m, off_k)
        if block == "coupled":
            sec.add(
                "table",
                caption="Orthogonality of the coupled modes: the modal mass matrix "
                "$\\int y_i^T M_y\\, y_j\\,dx$ (Gauss-Legendre quadrature), the identity for "
                "exact modes.",
                columns=["", *[f"$j = {m.rank}$" for m in table]],
                rows=[
                    [f"$i = {mi.rank}$", *[float(v) for v in row]]
                    for mi, row in zip(table, mass, strict=True)
                ],
                digits=3,
                size="small",
            )
    shapes = fe_shape_differences(data, modes)
    worst_fe = max(max(d) for d in shapes.values())
    sec.para(
        f"Finite elements ({FE_ELEMENTS} Hermite cubics a span, the check of the previous "
        "section) give the same mode shapes: the largest difference of their nodal values "
        f"from the exact modes, relative to each field's peak, is {sci(worst_fe, 2)} over the "
        f"first {COUNT} modes of both blocks (at most "
        + ", ".join(f"{sci(max(d), 2)} for the {b} block" for b, d in shapes.items())
        + ")."
    )
    sec.para(
        "The modal mass matrices are the identity and the modal stiffness matrices "
        "$\\mathrm{diag}(\\omega_k^2)$ to "
        f"{sci(max(worst.values()), 2)} (largest deviation of either, relative, of both blocks): "
        "the modes are orthogonal in the derived mass and stiffness operators."
    )
    sec.summary.append(
        f"The exact modes are orthogonal to {sci(max(worst.values()), 2)} in the derived mass and stiffness operators."
    )
    return sec
