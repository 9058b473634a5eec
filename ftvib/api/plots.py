"""Figures of the notebook API's results (``plot()``): matplotlib, one figure per call.

Drawn with :mod:`matplotlib.pyplot` so that Jupyter shows them inline and sphinx-gallery
collects them; each function returns the :class:`~matplotlib.figure.Figure`.  No equation
is implemented here.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from ftvib.cli.moving_options import UNITS

if TYPE_CHECKING:
    from matplotlib.figure import Figure

#: Marker of each family of modes.
MARKERS = {"vertical": "s", "lateral": "o", "torsional": "^"}


def _pyplot() -> Any:
    import matplotlib.pyplot as plt

    return plt


def frequencies(vertical: Sequence[Any], coupled: Sequence[Any], source: str) -> Figure:
    """Draw omega against ``n``: the vertical modes and the two coupled branches."""
    fig, ax = _pyplot().subplots(figsize=(6.4, 4.0), layout="constrained")
    ax.plot(
        [v.n for v in vertical],
        [v.omega for v in vertical],
        MARKERS["vertical"] + "-",
        label="vertical w, Eq. (7)",
    )
    for branch in ("lateral", "torsional"):
        modes = sorted((c for c in coupled if c.branch == branch), key=lambda c: c.n)
        if modes:
            ax.plot(
                [c.n for c in modes],
                [c.omega for c in modes],
                MARKERS[branch] + "--",
                label=f"coupled, {branch} branch",
            )
    return _finish(fig, ax, "half-wave number n", f"({source})")


def ranked_frequencies(vertical: Sequence[Any], coupled: Sequence[Any], source: str) -> Figure:
    """Draw omega against the rank: the certified vertical and coupled frequencies."""
    fig, ax = _pyplot().subplots(figsize=(6.4, 4.0), layout="constrained")
    for name, block, marker in (
        ("vertical w", vertical, MARKERS["vertical"]),
        ("coupled v, theta", coupled, MARKERS["lateral"]),
    ):
        ax.plot([f.rank for f in block], [f.omega for f in block], marker + "-", label=name)
    return _finish(fig, ax, "rank", f", {source}")


def _finish(fig: Figure, ax: Any, xlabel: str, title: str) -> Figure:
    """Label a frequency plot: integer abscissa ``xlabel``, omega, the title, the legend."""
    ax.xaxis.get_major_locator().set_params(integer=True)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("omega [rad/s]")
    ax.set_title(f"Natural frequencies{title}", fontsize="medium")
    ax.legend()
    return fig


def response(resp: Any, source: str) -> Figure:
    """Draw ``w``, ``v`` and ``theta`` against time, the extremes marked, the exit shown."""
    fig, axes = _pyplot().subplots(3, 1, sharex=True, figsize=(6.4, 6.0), layout="constrained")
    t_exit = resp.beam.span / resp.load.speed
    for ax, (q, unit) in zip(axes, UNITS.items(), strict=True):
        ax.plot(resp.t, getattr(resp, q), "-", lw=1.0)
        for kind in ("max", "min"):
            ex = resp.extremes[q].of(kind)
            ax.plot([ex.t], [ex.value], "o", ms=4, label=f"{kind} {ex.value:.4g} {unit}")
        if resp.t_after_exit:
            ax.axvline(t_exit, color="0.5", ls=":", lw=1.0)
        ax.set_ylabel(f"{q} [{unit}]")
        ax.legend(fontsize="small", loc="best")
    axes[-1].set_xlabel("t [s]")
    axes[0].set_title(
        f"Response at x = {resp.x:g} m, {resp.load.speed:g} m/s ({source})", fontsize="medium"
    )
    return fig


def speed_sweep(sw: Any, source: str) -> Figure:
    """Draw the dynamic amplification of each response against speed, resonances marked."""
    fig, ax = _pyplot().subplots(figsize=(6.4, 4.0), layout="constrained")
    for q in UNITS:
        amp = sw.amplification[q]
        if amp is not None:
            ax.plot(sw.speeds, amp, "-", label=q)
    lo, hi = float(sw.speeds[0]), float(sw.speeds[-1])
    for r in sw.resonant_speeds:
        if lo <= r["speed"] <= hi:
            ax.axvline(r["speed"], color="0.6", ls=":", lw=1.0)
    ax.set_xlabel("speed c [m/s]")
    ax.set_ylabel("dynamic / static")
    ax.set_title(f"Dynamic amplification, x = {sw.x:g} m ({source})", fontsize="medium")
    ax.legend()
    return fig
