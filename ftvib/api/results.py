"""The notebook API's result records: named fields, ``to_dict()``, HTML tables, figures.

Each ``to_dict()`` is the content of the command's ``--json``, built by the command's own
function (:func:`ftvib.cli.frequencies.as_json`, ``Response.summary``, ``SpeedSweep.as_json``,
:func:`ftvib.cli.derive.as_json`) and passed through :func:`ftvib.cli.options.json_data`, so
it equals ``json.loads`` of the command's output.  No equation is implemented here.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from ftvib.api import plots, tables
from ftvib.cli import derive as derive_cmd
from ftvib.cli import frequencies as frequencies_cmd
from ftvib.cli.moving_options import UNITS
from ftvib.cli.options import json_data
from ftvib.forced.damping import describe
from ftvib.free.frequencies import frequency_hz

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from ftvib.forced.response import Response
    from ftvib.forced.speed_sweep import SpeedSweep
    from ftvib.model.supports import Supports

#: The field named when a moving-load result is not finite (as the commands name it).
LOAD_FIELD = "load"


@dataclass(frozen=True)
class FrequencyResult:
    """Natural frequencies of a beam, as ``ftvib frequencies`` computes them.

    Attributes
    ----------
    source : str
        Where the beam came from (an input file's path, ``"<python>"``, or the default).
    method : str
        ``"closed-form"`` (Eq. 11 with sine modes), ``"determinant"`` (Eqs. 12-13) or
        ``"exact"`` (any supports: the exact dynamic stiffness, :mod:`ftvib.free.supports`).
    digits : int
        Significant digits of ``omega_digits`` (mpmath).
    digits_true : int
        How many of them are true to the input as written.
    vertical : tuple of VerticalFrequency or SupportedFrequency
        Vertical bending frequencies: ``omega_kn`` (Eq. 7), ``n = 1, 2, ...``, or with
        ``"exact"`` ranked and certified by the Wittrick-Williams count.
    coupled : tuple of CoupledFrequency or SupportedFrequency
        Coupled lateral-torsional frequencies ranked over all ``n`` and both branches (with
        ``"exact"``: ranked and certified, no ``n`` or branch).
    supports : Supports or None
        The supports solved by ``"exact"``; ``None`` for the sine-mode methods (forks).
    """

    source: str
    method: str
    digits: int
    digits_true: int
    vertical: tuple[Any, ...]
    coupled: tuple[Any, ...]
    supports: Supports | None = None

    def to_dict(self) -> dict[str, Any]:
        """Return the content of ``ftvib frequencies --json``.

        Returns
        -------
        dict
            ``vertical``, ``coupled`` (lists of records) and ``digits_true``; with
            ``"exact"`` also ``supports`` and ``certified``.
        """
        if self.supports is not None:
            blocks = {"vertical": list(self.vertical), "coupled": list(self.coupled)}
            return json_data(
                frequencies_cmd.exact_json(self.supports, blocks, self.digits_true), "beam"
            )
        data = frequencies_cmd.as_json(list(self.vertical), list(self.coupled), self.digits_true)
        return json_data(data, "beam")

    def _repr_html_(self) -> str:
        """Return the two frequency tables as HTML."""
        if self.supports is not None:
            return self._exact_html(self.supports)
        vertical = tables.table(
            f"Vertical bending frequencies omega_kn, Eq. (7) - {self.source}",
            ["n", "omega [rad/s]", "f [Hz]"],
            [(v.n, v.omega, frequency_hz(v.omega)) for v in self.vertical],
        )
        coupled = tables.table(
            f"Coupled lateral-torsional frequencies ({self.method}), "
            f"{self.digits} digits, {self.digits_true} true to the input",
            ["rank", "n", "branch", "omega [rad/s]", "f [Hz]", "Z/Psi [m/rad]"],
            [
                (
                    c.rank,
                    c.n,
                    c.branch,
                    c.omega_digits,
                    frequency_hz(c.omega),
                    c.lateral_per_rotation if math.isfinite(c.lateral_per_rotation) else "inf",
                )
                for c in self.coupled
            ],
        )
        return tables.block(vertical, coupled)

    def _exact_html(self, supports: Supports) -> str:
        """Return the certified frequencies of any supports as HTML."""
        parts = [
            tables.table(
                f"{title} frequencies on {supports.describe()} (exact dynamic stiffness, "
                f"Wittrick-Williams count), {self.digits} digits, {self.digits_true} true "
                f"to the input - {self.source}",
                ["rank", "omega [rad/s]", "f [Hz]"],
                [(f.rank, f.omega_digits, frequency_hz(f.omega)) for f in block],
            )
            for title, block in (("Vertical bending", self.vertical), ("Coupled", self.coupled))
        ]
        return tables.block(*parts)

    def plot(self) -> Figure:
        """Draw omega against the half-wave number ``n`` (with ``"exact"``: against the rank).

        Returns
        -------
        matplotlib.figure.Figure
            The figure (one axes).
        """
        if self.supports is not None:
            return plots.ranked_frequencies(
                self.vertical, self.coupled, f"{self.supports.describe()} ({self.source})"
            )
        return plots.frequencies(self.vertical, self.coupled, self.source)


@dataclass(frozen=True)
class ResponseResult:
    """The response at a section to one passage of the load, as ``ftvib response`` gives it.

    Attributes
    ----------
    source : str
        Where the beam came from.
    response : Response
        The solver's record: the time history ``t, x_load, w, v, theta, phase``, the
        refined extremes and the truncation estimate
        (:class:`ftvib.forced.response.Response`).
    """

    source: str
    response: Response

    def to_dict(self) -> dict[str, Any]:
        """Return the content of ``ftvib response --json``.

        Returns
        -------
        dict
            The extremes of ``w``, ``v``, ``theta``, ``modes``, the truncation estimate, the damping.
        """
        return json_data(self.response.summary(), LOAD_FIELD)

    def _repr_html_(self) -> str:
        """Return the extremes of ``w, v, theta`` with their times and phases as HTML."""
        r = self.response
        ld = r.load
        rows = []
        for q, unit in UNITS.items():
            for kind in ("max", "min"):
                ex = r.extremes[q].of(kind)
                change = r.truncation_estimate.changes[q].of(kind).relative
                rows.append((f"{kind} {q} [{unit}]", ex.value, ex.t, ex.x_load, ex.phase, change))
        caption = (
            f"Response at x = {r.x:g} m to P = {ld.P:.6g} N, e = {ld.e:g} m, "
            f"{ld.speed:g} m/s; modes n = 1..{r.modes}; {describe(r.damping)} - {self.source}"
        )
        warn = (
            [f"the change from {r.modes // 2} to {r.modes} modes exceeds the tolerance"]
            if r.truncation_estimate.warning
            else []
        )
        header = ["extreme", "value", "t [s]", "x_load [m]", "phase", "change N/2->N"]
        return tables.block(tables.table(caption, header, rows), tables.notes(warn))

    def plot(self) -> Figure:
        """Draw the time histories of ``w``, ``v`` and ``theta`` with their extremes.

        Returns
        -------
        matplotlib.figure.Figure
            The figure (three axes, shared time).
        """
        return plots.response(self.response, self.source)


@dataclass(frozen=True)
class SpeedSweepResult:
    """Extreme responses and dynamic amplification over speeds (``ftvib speed-sweep``).

    Attributes
    ----------
    source : str
        Where the beam came from.
    sweep : SpeedSweep
        The solver's record: speeds, extremes, static reference, amplification, resonant
        speeds, refined peaks and warnings (:class:`ftvib.forced.speed_sweep.SpeedSweep`).
    """

    source: str
    sweep: SpeedSweep

    def to_dict(self) -> dict[str, Any]:
        """Return the content of ``ftvib speed-sweep --json``.

        Returns
        -------
        dict
            Speeds, extremes, static reference, amplification, resonances, peaks, warnings.
        """
        return json_data(self.sweep.as_json(), LOAD_FIELD)

    def _repr_html_(self) -> str:
        """Return the amplification peaks and the resonant speeds as HTML."""
        sw = self.sweep
        rows = []
        for q in UNITS:
            amp = sw.amplification[q]
            if amp is None:
                rows.append((q, "static response is zero", "-", "-"))
                continue
            for p in sw.peaks[q] or [None]:
                rows.append(
                    (q, "peak", "-", "-")
                    if p is None
                    else (q, "peak", p["speed"], p["amplification"])
                )
        caption = (
            f"Speed sweep {float(sw.speeds[0]):g}..{float(sw.speeds[-1]):g} m/s "
            f"({sw.speeds.size} speeds): P = {sw.P:.6g} N, e = {sw.e:g} m, x = {sw.x:g} m; "
            f"{describe(sw.damping)} - {self.source}"
        )
        peaks = tables.table(caption, ["response", "what", "speed [m/s]", "amplification"], rows)
        resonant = tables.table(
            "Resonant speeds (n pi c / l = omega_n)",
            ["mode", "n", "omega [rad/s]", "speed [m/s]"],
            [(r["mode"], r["n"], r["omega"], r["speed"]) for r in sw.resonant_speeds],
        )
        return tables.block(peaks, resonant, tables.notes(sw.warnings))

    def plot(self) -> Figure:
        """Draw the amplification of ``w``, ``v``, ``theta`` against the speed.

        Returns
        -------
        matplotlib.figure.Figure
            The figure (one axes); the resonant speeds are dotted lines.
        """
        return plots.speed_sweep(self.sweep, self.source)


@dataclass(frozen=True)
class Equation:
    """One audited equation of the paper, derived with SymPy (``ftvib derive``).

    Attributes
    ----------
    label : str
        The paper's equation number (``"5"``, ``"18b"``, ...).
    title : str
        What it is.
    latex : str
        The derived equation in LaTeX (SymPy's printer).
    expression : str
        The derived equation as SymPy text.
    status : str
        The audit's verdict on the printed form: ``identical``, ``equivalent`` or ``differs``.
    note : str
        What the audit found.
    """

    label: str
    title: str
    latex: str
    expression: str
    status: str
    note: str

    def _repr_latex_(self) -> str:
        """Return the equation as display LaTeX, numbered as in the paper."""
        return f"$$ {self.latex} \\tag{{{self.label}}} $$"

    def _repr_html_(self) -> str:
        """Return the equation's audit as an HTML table (the LaTeX as text)."""
        return Equations((self,))._repr_html_()


@dataclass(frozen=True)
class Equations:
    """The paper's equations derived from Vlasov's energy, with the audit's verdicts.

    Attributes
    ----------
    equations : tuple of Equation
        In the paper's order.
    derived : object
        The derivation's SymPy objects (:class:`ftvib.derivation.results.DerivedEquations`:
        one named field per equation, energy and kernel expression), for further work.
    """

    equations: tuple[Equation, ...]
    derived: Any = field(default=None, compare=False, repr=False)

    def __getitem__(self, label: str) -> Equation:
        """Return the equation numbered ``label`` (``"11"``)."""
        for eq in self.equations:
            if eq.label == label:
                return eq
        raise KeyError(label)

    def to_dict(self) -> dict[str, Any]:
        """Return the content of ``ftvib derive --json``.

        Returns
        -------
        dict
            ``{"equations": [{label, latex, expression, status, note}, ...]}``.
        """
        return json_data(derive_cmd.as_json([dataclasses.asdict(e) for e in self.equations]))

    def _repr_latex_(self) -> str:
        """Return every equation as display LaTeX, numbered as in the paper."""
        return "\n".join(eq._repr_latex_() for eq in self.equations)

    def _repr_html_(self) -> str:
        """Return the audit table as HTML: label, title, status, note and LaTeX (as text)."""
        return tables.block(
            tables.table(
                "Equations of the paper derived with SymPy, and the audit of the printed ones",
                ["Eq.", "what", "status", "note", "LaTeX"],
                [(e.label, e.title, e.status, e.note, e.latex) for e in self.equations],
            )
        )
