"""Cost guard of the commands: the work of a computation estimated before it starts.

The same approach as the vehicle's guard (:mod:`ftvib.vehicle.cost`): an estimate of the
work from the inputs, compared with a budget, and an :class:`~ftvib.model.errors.InputError`
naming the option that makes it too large (``--steps: 1000000 steps x 100 frequencies
exceeds the limit of ... evaluations; use fewer``) before anything is computed.  One module
for every command; the budgets and their calibration are in ``docs/robustness.md``.

* Closed-form histories (``response``, ``speed-sweep``, ``table1``, ``convoy`` and its
  sweep): the kernels evaluate modal terms at time samples, so the work is
  ``histories x axles x (grid modes x samples + modes x REFINE_SAMPLES)`` evaluations,
  with the samples of :func:`samples` (the passage's automatic grid and the free vibration,
  as :func:`ftvib.forced.response.time_grid` makes them), ``grid modes = modes`` for a
  single history and ``min(modes, GRID_MODES)`` for a sweep (its grid locates candidates
  only), and :data:`REFINE_SAMPLES` evaluations per extreme refinement.  Calibrated at
  1.3e-7 s per evaluation on the 2-core machine (``response --modes 1000 --after-exit
  "100 s"``: 4.1e7 evaluations, 5.2 s alone); the budget :data:`MAX_EVALUATIONS` is 13 s
  alone.
* ``sweep``: ``steps x count`` ranked frequencies (1e6 in 1.5 s and 240 MB).
* ``frequencies --method determinant``: ``count x (digits + 60)`` (about 2.5 ms each: a
  root of the 8x8 determinant refined and certified by mpmath; 40 roots at 30 digits take
  10-19 s).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from ftvib.model.errors import InputError

#: Largest number of modal-term evaluations of a closed-form command (about 13 s alone).
MAX_EVALUATIONS = 1e8
#: Evaluations per mode spent refining the extremes of one history (measured: 100 speeds
#: with 1000 modes take 2 s on a grid of 8 modes).
REFINE_SAMPLES = 200
#: Largest ``steps x count`` of ``sweep`` (about 3 s and 500 MB).
MAX_SWEEP_FREQUENCIES = 2_000_000
#: Largest ``count x (digits + DIGIT_OFFSET)`` of the 8x8 determinant (10-20 s).
MAX_ROOT_DIGITS = 4000
#: The cost of a root at zero digits, in digits (the double-precision scan and bracketing).
DIGIT_OFFSET = 60


def refuse(field: str, what: str, work: float, limit: float, unit: str) -> None:
    """Raise the one-line refusal: ``<what> exceeds the limit of <limit> <unit>; use fewer``."""
    raise InputError(
        field, f"{what} makes {work:.3g} {unit}, more than the limit of {limit:.3g}; use fewer"
    )


def samples(beam: Any, speeds: Sequence[float], t_after: float, reach: float = 0.0) -> int:
    """Time samples of one history at the slowest of ``speeds``, as the solvers make them.

    ``reach`` is the length the load group adds to the span (a convoy's length).
    """
    from ftvib.forced.response import (
        HISTORY_TIMES,
        MAX_FREE_TIMES,
        MAX_TIMES,
        MIN_TIMES,
        SAMPLES_PER_PERIOD,
    )
    from ftvib.free.sine_modes import coupled_modes, vertical_omegas

    omega = max(float(vertical_omegas(beam, 1).max()), float(coupled_modes(beam, 1).omega.max()))
    t_e = beam.span / min(speeds)
    n_single = math.ceil(SAMPLES_PER_PERIOD * t_e * omega / (2 * math.pi)) + 1
    n_single = max(min(max(n_single, MIN_TIMES), MAX_TIMES), HISTORY_TIMES)
    n_pass = math.ceil((beam.span + reach) / beam.span * (n_single - 1)) + 1
    if t_after <= 0:
        return n_pass
    dt = (beam.span + reach) / max(speeds) / (n_pass - 1)
    return n_pass + max(math.ceil(min(t_after / dt, MAX_FREE_TIMES)), 1)


def check_histories(
    beam: Any,
    speeds: Sequence[float],
    modes: int,
    t_after: float,
    *,
    histories: int = 1,
    axles: int = 1,
    reach: float = 0.0,
    field: str = "--modes",
) -> None:
    """Refuse a closed-form computation above :data:`MAX_EVALUATIONS` (module docstring).

    Parameters
    ----------
    beam : Beam
        The beam.
    speeds : sequence of float
        The speeds (one for a single passage; the range of a sweep).
    modes : int
        Half-wave numbers kept.
    t_after : float
        Free vibration after the exit, s.
    histories : int
        Histories computed (the speeds of a sweep, the 18 cases of Table 1).
    axles : int
        Loads superposed in each history.
    reach : float
        Length of the load group in m (0 for one load).
    field : str
        The option named when the modes or the steps are the larger factor.
    """
    from ftvib.forced.response import GRID_MODES
    from ftvib.loads.response import MAX_CONVOY_TIMES

    n = samples(beam, speeds, t_after, reach)
    if reach > 0 and samples(beam, speeds, 0.0, reach) > MAX_CONVOY_TIMES:
        return  # the convoy solver refuses it before computing, naming its length
    grid_modes = modes if histories == 1 else min(modes, GRID_MODES)
    work = histories * axles * (grid_modes * n + modes * REFINE_SAMPLES)
    if work <= MAX_EVALUATIONS:
        return
    parts = [f"{histories} histories"] if histories > 1 else []
    parts += [f"{axles} axles"] if axles > 1 else []
    parts += [f"{modes} modes", f"{n} time samples"]
    if t_after > 0 and histories * axles * grid_modes * n > MAX_EVALUATIONS / 2:
        field = "--after-exit"
    refuse(field, " x ".join(parts), work, MAX_EVALUATIONS, "evaluations")


def check_sweep(steps: int, count: int) -> None:
    """Refuse ``sweep`` above :data:`MAX_SWEEP_FREQUENCIES` frequencies."""
    work = steps * count
    if work > MAX_SWEEP_FREQUENCIES:
        refuse(
            "--steps",
            f"{steps} steps x {count} frequencies",
            work,
            MAX_SWEEP_FREQUENCIES,
            "frequencies",
        )


def check_determinant(count: int, digits: int) -> None:
    """Refuse the 8x8 determinant above :data:`MAX_ROOT_DIGITS` (module docstring)."""
    work = count * (digits + DIGIT_OFFSET)
    if work > MAX_ROOT_DIGITS:
        refuse(
            "--count",
            f"{count} roots x ({digits} + {DIGIT_OFFSET}) digits",
            work,
            MAX_ROOT_DIGITS,
            "root-digits",
        )
