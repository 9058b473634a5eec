"""The notebook API's computations: the commands' own functions, called with Python values.

:func:`frequencies`, :func:`response` and :func:`speed_sweep` check their options and
compute with the functions of ``ftvib frequencies``, ``ftvib response`` and
``ftvib speed-sweep`` (:mod:`ftvib.cli.frequencies`, :mod:`ftvib.cli.response`,
:mod:`ftvib.cli.speed_sweep`), so every bad value raises the command's
:class:`~ftvib.model.errors.InputError` naming its option (``--speed: must be positive``);
:func:`equations` reads the derivation as ``ftvib derive`` does, :func:`boundary_terms` the
boundary terms of its energy (:mod:`ftvib.derivation.boundary_terms`), and :func:`paper_audit`
runs the audit of ``ftvib audit`` (:func:`ftvib.audit.run_audit`).  Quantities are unit
strings (``"1500 kp"``, ``"20 m/s"``), as on the command line.  No equation is implemented here.
"""

from __future__ import annotations

import argparse
import warnings
from collections.abc import Iterable
from typing import Any

from ftvib.api.audit_result import AuditResult
from ftvib.api.beams import as_config
from ftvib.api.boundary_result import BoundaryTerms, ConjugateForce
from ftvib.api.results import (
    Equation,
    Equations,
    FrequencyResult,
    ResponseResult,
    SpeedSweepResult,
)
from ftvib.audit import run_audit
from ftvib.audit.cases import at_cases, cases_of
from ftvib.audit.tablemodel import response_model
from ftvib.cli import frequencies as frequencies_cmd
from ftvib.cli import response as response_cmd
from ftvib.cli import speed_sweep as speed_sweep_cmd
from ftvib.input.config import Config
from ftvib.input.supports import require_paper_supports
from ftvib.model.beam import Beam
from ftvib.model.errors import InputError

#: What a beam argument may be: a beam, a configuration, or ``None`` (the paper's bridge).
BeamLike = Beam | Config | None


def frequencies(
    beam: BeamLike = None,
    *,
    count: int = frequencies_cmd.DEFAULT_COUNT,
    method: str | None = None,
    digits: int = frequencies_cmd.DEFAULT_DIGITS,
) -> FrequencyResult:
    """Compute the natural frequencies of a beam (``ftvib frequencies``).

    Parameters
    ----------
    beam : Beam or Config, optional
        The beam (default: the paper's bridge); a :class:`Config` brings its ``[supports]``
        (:func:`beam` and :func:`load_beam` with ``supports=``).
    count : int
        Number of modes in each table.
    method : {"closed-form", "determinant", "exact"}, optional
        Coupled frequencies from Eq. (11) with sine modes, from the roots of the 8x8
        boundary-condition determinant of Eqs. (12)-(13), or (any supports) the certified
        roots of the exact dynamic stiffness.  Default ``"closed-form"`` on the paper's
        forks, ``"exact"`` (the only one) on other supports.
    digits : int
        Significant digits of ``omega_digits``, computed with mpmath.

    Returns
    -------
    FrequencyResult
        The vertical (Eq. 7) and coupled frequencies.

    Raises
    ------
    InputError
        Naming ``--count``, ``--digits`` or ``--method`` for a bad option.
    """
    config = as_config(beam)
    chosen = frequencies_cmd.resolve_method(method, config.supports)
    if chosen == frequencies_cmd.EXACT:
        supports, blocks, d, digits_true = frequencies_cmd.exact_table(config, count, digits)
        vertical, coupled = blocks["vertical"], blocks["coupled"]
    else:
        supports = None
        n, d = frequencies_cmd.check_options(count, digits, chosen)
        vertical, coupled, digits_true = frequencies_cmd.table(config.beam, n, d, chosen)
    return FrequencyResult(
        source=config.source_name,
        method=chosen,
        digits=d,
        digits_true=digits_true,
        vertical=tuple(vertical),
        coupled=tuple(coupled),
        supports=supports,
    )


def _options(
    load: str,
    eccentricity: str,
    at: str | None,
    after_exit: str | None,
    modes: int | None,
    damping: object,
    **more: object,
) -> argparse.Namespace:
    """Return the options of a moving-load command as its parser would (``dest`` names).

    A damping ratio given as a number becomes the option's text (``0.02``).
    """
    if isinstance(damping, (int, float)) and not isinstance(damping, bool):
        damping = repr(damping)
    return argparse.Namespace(
        load=load,
        eccentricity=eccentricity,
        at=at,
        after_exit=after_exit,
        modes=modes,
        damping=damping,
        **more,
    )


def response(
    beam: BeamLike = None,
    *,
    load: str,
    eccentricity: str,
    speed: str,
    at: str | None = None,
    after_exit: str | None = None,
    modes: int | None = None,
    damping: float | str | None = None,
) -> ResponseResult:
    """Compute the response at a section to one passage of the load (``ftvib response``).

    Parameters
    ----------
    beam : Beam or Config, optional
        The beam (default: the paper's bridge); a :class:`Config` brings its ``[damping]``.
    load : str
        The force ``P``, e.g. ``"1500 kp"``.
    eccentricity : str
        Its eccentricity ``e``, e.g. ``"1 m"``.
    speed : str
        Its speed, e.g. ``"20 m/s"``.
    at : str, optional
        The section, in ``[0, span]`` (default midspan).
    after_exit : str, optional
        Free vibration after the load left, e.g. ``"2 s"`` (default none).
    modes : int, optional
        Half-wave numbers ``n = 1..modes`` (default that of the command).
    damping : float or str, optional
        One modal damping ratio for every mode (``0.02`` or ``"2 %"``); default: the
        configuration's ``[damping]``, else undamped as in the paper.

    Returns
    -------
    ResponseResult
        The time history, its extremes and the truncation estimate (Eqs. 16-19).

    Raises
    ------
    InputError
        Naming the command's option (``--load``, ``--speed``, ...) for a bad value.
    """
    args = _options(load, eccentricity, at, after_exit, modes, damping, speed=speed)
    config = as_config(beam)
    require_paper_supports(config.supports, "the notebook API")
    return ResponseResult(config.source_name, response_cmd.compute(args, config))


def speed_sweep(
    beam: BeamLike = None,
    *,
    load: str,
    eccentricity: str,
    from_speed: str,
    to_speed: str,
    steps: int = speed_sweep_cmd.DEFAULT_STEPS,
    at: str | None = None,
    after_exit: str | None = None,
    modes: int | None = None,
    damping: float | str | None = None,
) -> SpeedSweepResult:
    """Compute extremes and amplification over evenly spaced speeds (``ftvib speed-sweep``).

    Parameters
    ----------
    beam : Beam or Config, optional
        The beam (default: the paper's bridge).
    load, eccentricity : str
        The force and its eccentricity, e.g. ``"1500 kp"`` and ``"1 m"``.
    from_speed, to_speed : str
        The first and last speed (``--from``, ``--to``), e.g. ``"5 m/s"``, ``"100 m/s"``.
    steps : int
        Number of speeds.
    at, after_exit, modes, damping
        As for :func:`response`.

    Returns
    -------
    SpeedSweepResult
        The sweep; each of its warnings (a grid too coarse for a resonance peak) is also
        issued as a :class:`UserWarning`.

    Raises
    ------
    InputError
        Naming the command's option (``--from``, ``--steps``, ...) for a bad value.
    """
    args = _options(
        load,
        eccentricity,
        at,
        after_exit,
        modes,
        damping,
        c_from=from_speed,
        c_to=to_speed,
        steps=steps,
    )
    config = as_config(beam)
    require_paper_supports(config.supports, "the notebook API")
    sweep = speed_sweep_cmd.compute(args, config)
    for text in sweep.warnings:
        warnings.warn(text, UserWarning, stacklevel=2)
    return SpeedSweepResult(config.source_name, sweep)


def equations() -> Equations:
    """Return the paper's equations derived with SymPy and audited (``ftvib derive``).

    The first call may run the derivation (about 20 s) and caches it.

    Returns
    -------
    Equations
        Displayed as LaTeX in Jupyter; ``derived`` holds the SymPy objects.
    """
    from ftvib.derivation.results import load

    derived = load()
    keys = ("label", "title", "latex", "expression", "status", "note")
    items: list[Any] = [Equation(**{k: a[k] for k in keys}) for a in derived.audit]
    return Equations(tuple(items), derived=derived.equations)


def paper_audit(beam: BeamLike = None) -> AuditResult:
    """Run the reproducibility audit of the paper (``ftvib audit``; ``ftvib.audit`` is its package).

    Table 1 against itself, the inputs each column depends on, single-input fits and the
    reconciliation, the paper's statements and Table 1 under other readings
    (:func:`ftvib.audit.run_audit`).  Takes about 15 s.

    Parameters
    ----------
    beam : Beam or Config, optional
        The beam audited (default: the paper's bridge, with the assumed ``E`` and ``G``).

    Returns
    -------
    AuditResult
        The audit, with this project's Table 1 at the printed and the reconciled inputs.

    Raises
    ------
    InputError
        With field ``supports`` for supports other than the paper's.
    """
    config = as_config(beam)
    require_paper_supports(config.supports, "audit")
    report = run_audit(config)
    at_table = at_cases(response_model(), cases_of(report.table))
    return AuditResult(
        config.source_name,
        report,
        computed=at_table(report.beam),
        reconciled=at_table(report.reconciliation.beam),
    )


def boundary_terms(zero: Iterable[str] = ()) -> BoundaryTerms:
    """Return the boundary terms of Vlasov's energy and the support kinds' end conditions.

    The first variation of the action, integrated by parts, leaves at each end one
    generalised force per end displacement ``w, w', v, v', theta, theta'``
    (:mod:`ftvib.derivation.boundary_terms`); a support makes each pair kinematic (the
    displacement vanishes) or natural (the force vanishes).  Derived by SymPy in a fraction
    of a second, not cached.

    Parameters
    ----------
    zero : iterable of str
        Section parameters set to zero in the energy before the variation (``"CM"``,
        ``"Jd"``, ``"zM"``): a degenerate section.

    Returns
    -------
    BoundaryTerms
        The Lagrangian density, the six conjugate pairs and the kinematic displacements of
        each support kind; displayed as LaTeX and as an HTML table.

    Raises
    ------
    InputError
        With field ``zero`` for a name that is not a section parameter, or ``CM`` and ``Jd``
        both zero (no torsional stiffness).
    """
    from ftvib.derivation import boundary_terms as terms
    from ftvib.derivation import cases, energy, steps, symbols

    names = tuple(dict.fromkeys(zero))
    for name in names:
        if name not in cases.ZERO_FIELDS:
            raise InputError(
                "zero",
                f"{name!r} is not one of the section parameters {', '.join(cases.ZERO_FIELDS)}",
            )
    if not cases.admissible(frozenset(names)):
        raise InputError("zero", "CM = Jd = 0 leaves the rotation without stiffness")
    zeroed = [getattr(symbols, name) for name in names]
    pairs = tuple(
        ConjugateForce(p.displacement, p.force_name, p.force, steps.latex(p.force))
        for p in terms.conjugate_pairs(zeroed)
    )
    kinds = {
        kind: tuple(d for d in cases.END_DISPLACEMENTS if d in fixed)
        for kind, fixed in cases.SUPPORT_KINDS.items()
    }
    lagrangian = energy.lagrangian_density().subs({s: 0 for s in zeroed})
    return BoundaryTerms(lagrangian, pairs, kinds, names)
