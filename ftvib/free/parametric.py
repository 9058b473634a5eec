"""Parametric study of the coupled frequencies (the paper's Sec. 3.1 and Fig. 3).

The first ``count`` (default 3) coupled frequencies ``omega_sigma_i``, ranked by ``omega``
over all ``n`` and both branches, as one beam parameter varies and the others keep their
basic values.  Evaluated with the closed form (Eq. 11 at ``rho = i n pi / l``, kernel
``omega2_coupled``) vectorised over all parameter values at once; the ``count`` lowest
modes always have ``n <= count`` (the lower branch increases with ``n`` and lies below the
upper one), so ``n = 1..count`` is enough.

Ranges of the paper's study (:func:`default_range`).  The paper's Fig. 3 axes are not in
its text; it states only that ``m`` varies "from 2000 to 2740" (kp s^2/m^2).  Here ``m``
uses that range and ``Jz``, ``Jd``, ``CM`` and ``ThetaM`` vary from 0.5 to 2 times their
basic values (:data:`RANGE_FACTORS`).

``hold``: by default the other nine fields are held, in particular ``CM`` (the warping
constant about the shear centre, a field of :class:`~ftvib.model.beam.Beam`).  With
``hold="CS"`` a sweep of ``Jz`` or ``zM`` holds the warping constant about the centroid,
``CS = CM + zM^2 Jz``, instead, by setting ``CM = CS - zM^2 Jz`` (the paper lists ``CM``
among the held values, but Eq. (4c) is written with ``CS``).
"""

from __future__ import annotations

import csv
import io
import json
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ftvib.free.closed_form import coupled
from ftvib.model.beam import BEAM_FIELDS, NON_NEGATIVE_FIELDS, POSITIVE_FIELDS, Beam, paper_beam
from ftvib.model.errors import InputError
from ftvib.model.units import SI_UNITS, registry
from ftvib.model.validate import check_int

#: The five parameters of the paper's Fig. 3.
FIG3_PARAMETERS = ("Jz", "Jd", "CM", "m", "ThetaM")

#: Parameters a sweep accepts (every beam field).
SWEEP_PARAMETERS = tuple(BEAM_FIELDS)

#: Default range as multiples of the basic value (all parameters but ``m``).
RANGE_FACTORS = (0.5, 2.0)

#: The paper's range of ``m`` (Sec. 3.1), in kp s^2/m^2.
PAPER_M_RANGE = (2000.0, 2740.0)

#: Largest number of sweep points.
MAX_STEPS = 1_000_000

#: Largest number of ranked frequencies per point.
MAX_COUNT = 100


def to_unit(value_si: Any, parameter: str) -> Any:
    """Convert SI magnitudes of ``parameter`` to the paper's unit (:data:`BEAM_FIELDS`)."""
    kind, unit, _ = BEAM_FIELDS[parameter]
    return registry().Quantity(value_si, SI_UNITS[kind]).to(unit).magnitude


def from_unit(value: Any, parameter: str) -> Any:
    """Convert magnitudes in the paper's unit of ``parameter`` to SI."""
    kind, unit, _ = BEAM_FIELDS[parameter]
    return registry().Quantity(value, unit).to(SI_UNITS[kind]).magnitude


def check_parameter(parameter: str) -> str:
    """Return ``parameter`` if it is a beam field, else raise :class:`InputError`."""
    if parameter not in SWEEP_PARAMETERS:
        raise InputError(
            "parameter",
            f"unknown parameter {parameter!r}; choose one of {', '.join(SWEEP_PARAMETERS)}",
        )
    return parameter


def default_range(parameter: str, beam: Beam | None = None) -> tuple[float, float]:
    """Return the default sweep range of ``parameter`` in SI (see the module docstring)."""
    check_parameter(parameter)
    beam = paper_beam() if beam is None else beam
    if parameter == "m":
        lo, hi = PAPER_M_RANGE
        return float(from_unit(lo, "m")), float(from_unit(hi, "m"))
    basic = getattr(beam, parameter)
    if basic == 0.0:
        raise InputError(parameter, "basic value is 0: give the range explicitly")
    lo, hi = sorted((basic * RANGE_FACTORS[0], basic * RANGE_FACTORS[1]))
    return lo, hi


#: Frequencies (parameter sets x count) ranked per block by :func:`ranked_coupled_batch`:
#: one block of :func:`ftvib.free.closed_form.coupled` (see its ``BLOCK``).
BATCH_BLOCK = 1 << 11


def ranked_coupled_batch(
    args: tuple[Any, ...], count: int = 3
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Return the ``count`` lowest coupled frequencies for arrays of beam parameters.

    Parameters
    ----------
    args
        Packed beam tuple (:func:`ftvib.free.sine_modes.beam_args` order) whose entries are floats
        or arrays broadcasting to a common shape ``(P,)``.
    count
        Number of ranked frequencies.

    Returns
    -------
    omega : ndarray, shape (P, count)
        Ranked circular frequencies (rad/s).
    n : ndarray of int, shape (P, count)
        Half-wave numbers.
    lateral : ndarray of bool, shape (P, count)
        True for lateral-dominant modes (``M11 Z^2 > M22 Psi^2``).
    """
    shape = np.broadcast(*[np.asarray(a) for a in args]).shape or (1,)
    if len(shape) != 1:
        raise ValueError("ranked_coupled_batch: parameters must be scalars or 1-D arrays")
    full = tuple(np.broadcast_to(np.asarray(a, dtype=float), shape) for a in args)
    omega = np.empty((shape[0], count))
    n_out = np.empty((shape[0], count), dtype=int)
    lateral = np.empty((shape[0], count), dtype=bool)
    step = max(1, BATCH_BLOCK // count)
    for i in range(0, shape[0], step):  # blocks: the temporaries stay small
        part = tuple(a[i : i + step][None, :] for a in full)
        omega[i : i + step], n_out[i : i + step], lateral[i : i + step] = _ranked_block(part, count)
    return omega, n_out, lateral


def _ranked_block(
    args: tuple[np.ndarray, ...], count: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`ranked_coupled_batch` for one block of parameter sets (entries shaped (1, P))."""
    n = np.arange(1, count + 1, dtype=float)[:, None]
    w2, v_part, theta_part = coupled(n, args)  # (count, P, 2), guarded (ftvib.free.closed_form)
    # Candidates along axis 0: n = 1..count on the lower branch, then on the upper one.
    candidates = lambda q: np.concatenate([q[..., 0], q[..., 1]])  # noqa: E731
    omega2 = candidates(w2)
    order = np.argsort(omega2, axis=0, kind="stable")[:count]
    pick = lambda q: np.take_along_axis(q, order, axis=0).T  # noqa: E731
    Z, Psi = pick(candidates(v_part)), pick(candidates(theta_part))
    M11, M22 = np.ravel(args[8]), np.ravel(args[9])  # m and ThetaM: M11/M22 = m/ThetaM (modal_KM)
    lateral = M11[:, None] * Z**2 > M22[:, None] * Psi**2
    return np.sqrt(pick(omega2)), order.T % count + 1, lateral


@dataclass(frozen=True)
class Sweep:
    """The result of one parameter sweep.

    Attributes
    ----------
    parameter : str
        The varied beam field.
    values_si : ndarray, shape (P,)
        Its values in SI.
    omega : ndarray, shape (P, count)
        Ranked coupled frequencies (rad/s).
    n : ndarray of int, shape (P, count)
        Their half-wave numbers.
    lateral : ndarray of bool, shape (P, count)
        True for lateral-dominant modes.
    hold : str
        ``"CM"`` or ``"CS"`` (which warping constant is held; see the module docstring).
    basic_si : float
        The basic value of the parameter (SI).
    """

    parameter: str
    values_si: np.ndarray
    omega: np.ndarray
    n: np.ndarray
    lateral: np.ndarray
    hold: str
    basic_si: float
    beam: Beam = field(repr=False)

    @property
    def unit(self) -> str:
        """The paper's unit of the parameter."""
        return BEAM_FIELDS[self.parameter][1]

    @property
    def values(self) -> np.ndarray:
        """The parameter values in :attr:`unit`."""
        return np.asarray(to_unit(self.values_si, self.parameter), dtype=float)

    def relative_change(self) -> np.ndarray:
        """``omega_i(last) / omega_i(first) - 1`` for each rank (shape (count,))."""
        return self.omega[-1] / self.omega[0] - 1.0

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready dict (floats and lists only)."""
        values = self.values
        return {
            "parameter": self.parameter,
            "unit": self.unit,
            "si_unit": SI_UNITS[BEAM_FIELDS[self.parameter][0]],
            "hold": self.hold,
            "basic": float(to_unit(self.basic_si, self.parameter)),
            "count": int(self.omega.shape[1]),
            "rows": [
                {
                    "value": float(values[p]),
                    "value_si": float(self.values_si[p]),
                    "omega": [float(w) for w in self.omega[p]],
                    "n": [int(k) for k in self.n[p]],
                    "branch": ["lateral" if b else "torsional" for b in self.lateral[p]],
                }
                for p in range(len(values))
            ],
        }

    def to_csv(self) -> str:
        """CSV text: value (paper unit), value_si, then omega_i, n_i, branch_i per rank."""
        buf = io.StringIO()
        out = csv.writer(buf, lineterminator="\n")
        count = self.omega.shape[1]
        head = [f"{self.parameter} [{self.unit}]", f"{self.parameter}_si"]
        for i in range(1, count + 1):
            head += [f"omega_sigma_{i} [rad/s]", f"n_{i}", f"branch_{i}"]
        out.writerow(head)
        for p, value in enumerate(self.values):
            row = [repr(float(value)), repr(float(self.values_si[p]))]
            for i in range(count):
                row += [
                    repr(float(self.omega[p, i])),
                    str(int(self.n[p, i])),
                    "lateral" if self.lateral[p, i] else "torsional",
                ]
            out.writerow(row)
        return buf.getvalue()


def sweep(
    parameter: str,
    values_si: Any,
    beam: Beam | None = None,
    count: int = 3,
    hold: str = "CM",
) -> Sweep:
    """Return the ``count`` lowest coupled frequencies as ``parameter`` takes ``values_si``.

    Raises
    ------
    InputError
        For an unknown parameter or ``hold``, a bad ``count``, a non-finite value, a value
        that must be positive and is not, or (``hold="CS"``) a value making ``CM <= 0``.
    """
    check_parameter(parameter)
    check_int(count, "count", 1, MAX_COUNT)
    beam = paper_beam() if beam is None else beam
    values = np.atleast_1d(np.asarray(values_si, dtype=float))
    if values.ndim != 1 or values.size == 0:
        raise InputError(parameter, "values must be a non-empty 1-D sequence")
    if not np.all(np.isfinite(values)):
        raise InputError(parameter, "values must be finite")
    # a sweep stays inside the sections of the paper's kind (degenerate ones are single points)
    if parameter in (*POSITIVE_FIELDS, *NON_NEGATIVE_FIELDS) and np.any(values <= 0):
        raise InputError(parameter, "values must be positive")
    fields: dict[str, Any] = dict(beam.as_dict())
    fields[parameter] = values
    if hold == "CS":
        if parameter not in ("Jz", "zM"):
            raise InputError("hold", "CS can only be held in a sweep of Jz or zM")
        fields["CM"] = beam.CS - np.asarray(fields["zM"]) ** 2 * np.asarray(fields["Jz"])
        if np.any(fields["CM"] <= 0):
            limit = (
                f"Jz < CS/zM^2 = {beam.CS / beam.zM**2:.6g} m^4"
                if parameter == "Jz" and beam.zM != 0.0
                else f"|zM| < sqrt(CS/Jz) = {(beam.CS / beam.Jz) ** 0.5:.6g} m"
            )
            raise InputError(
                parameter,
                f"holding CS = {beam.CS:.6g} m^6 makes CM <= 0 in this range (needs {limit})",
            )
    elif hold != "CM":
        raise InputError("hold", f"unknown value {hold!r}; choose CM or CS")
    args = tuple(fields[k] for k in BEAM_FIELDS)  # BEAM_FIELDS is in beam_args order
    omega, n, lateral = ranked_coupled_batch(args, count)
    return Sweep(
        parameter=parameter,
        values_si=values,
        omega=omega,
        n=n,
        lateral=lateral,
        hold=hold,
        basic_si=float(getattr(beam, parameter)),
        beam=beam,
    )


def fig3_study(beam: Beam | None = None, steps: int = 41, count: int = 3) -> dict[str, Sweep]:
    """Return the paper's Fig. 3: one sweep per parameter of :data:`FIG3_PARAMETERS`.

    Each sweep is over the parameter's :func:`default_range` with ``steps`` evenly spaced
    values.
    """
    check_int(steps, "steps", 2, MAX_STEPS)
    beam = paper_beam() if beam is None else beam
    out = {}
    for p in FIG3_PARAMETERS:
        lo, hi = default_range(p, beam)
        out[p] = sweep(p, np.linspace(lo, hi, steps), beam, count)
    return out


def study_as_dict(study: dict[str, Sweep]) -> dict[str, Any]:
    """JSON-ready dict of a :func:`fig3_study` result, keyed by parameter."""
    return {p: s.as_dict() for p, s in study.items()}


def study_to_json(study: dict[str, Sweep]) -> str:
    """JSON text of a :func:`fig3_study` result."""
    return json.dumps(study_as_dict(study), indent=2, allow_nan=False) + "\n"
