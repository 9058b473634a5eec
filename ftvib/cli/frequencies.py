"""``ftvib frequencies``: vertical and coupled natural frequencies of the beam.

Prints the first ``--count`` vertical bending frequencies ``omega_kn`` (Eq. 7) and the
first ``--count`` coupled lateral-torsional frequencies ``omega_sigma`` ranked by omega
over all ``n`` and both branches, from the closed form (Eq. 11 with sine modes) or from
the roots of the 8x8 boundary-condition determinant (Eqs. 12-13; for a degenerate section
with ``zM``, ``CM`` or ``Jd`` zero, the determinants of its reduced problems), with
``--digits`` significant digits computed in mpmath.

``--json`` prints exactly::

    {"vertical": [{"n": 1, "omega": <rad/s>}, ...],
     "coupled": [{"rank": 1, "n": 1, "branch": "lateral|torsional", "omega": <rad/s>,
                  "omega_digits": "<D significant digits>",
                  "lateral_per_rotation": <m/rad>}, ...],
     "digits_true": <int>}

with ``count`` entries in each list; ``lateral_per_rotation`` is ``null`` for a pure
lateral mode of a beam with ``zM = 0`` (no rotation).  ``digits_true`` says how many of
the ``omega_digits`` are true to the input as written: all ``D`` when every beam value
has its exact decimal input (:attr:`ftvib.model.beam.Beam.exact`; the mpmath routes compute
from it), else at most :data:`DOUBLE_DIGITS` (values computed in double precision, e.g.
from a ``[section]`` table, are known to about that many digits).
"""

from __future__ import annotations

import argparse
import math
import sys
from typing import Any

from ftvib.cli import cost
from ftvib.cli.options import (
    finish_parser,
    integer,
    load_from_args,
    print_json,
)
from ftvib.model.beam import Beam
from ftvib.model.errors import InputError

#: Defaults of the options.
DEFAULT_COUNT = 10
DEFAULT_DIGITS = 30
DEFAULT_METHOD = "closed-form"
#: The method for any supports (the only one without sine modes).
EXACT = "exact"


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``frequencies`` parser."""
    p = sub.add_parser(
        "frequencies",
        help="vertical and coupled lateral-torsional natural frequencies",
        description=__doc__.splitlines()[0].split(": ", 1)[1],
    )
    p.add_argument(
        "--count",
        default=str(DEFAULT_COUNT),
        metavar="K",
        help=f"number of modes in each table (default {DEFAULT_COUNT})",
    )
    p.add_argument(
        "--method",
        default=None,
        metavar="METHOD",
        help="coupled frequencies from 'closed-form' (Eq. 11, sine modes) or 'determinant' "
        f"(roots of the 8x8 determinant, Eqs. 12-13, or of the reduced problems of a section with "
        f"zM, CM or Jd zero); default {DEFAULT_METHOD}; "
        "with [supports] other than forks on one span only 'exact' (the default then: "
        "certified roots of the exact dynamic stiffness)",
    )
    p.add_argument(
        "--digits",
        default=str(DEFAULT_DIGITS),
        metavar="D",
        help=f"significant digits of omega_digits, computed with mpmath (default {DEFAULT_DIGITS})",
    )
    finish_parser(p, run)


#: Significant digits a value computed from double-precision inputs is known to.
DOUBLE_DIGITS = 15


def run(args: argparse.Namespace) -> int:
    """Compute and print the tables; return 0."""
    from ftvib.free.determinant.problems import describe

    if args.method is not None:
        check_method(args.method)
    config = load_from_args(args, any_supports=True, any_model=True)
    supports = config.supports
    model = config.model
    exact = args.method == EXACT or (supports is not None and not supports.is_paper)
    if exact and model is not None and model.names:
        raise InputError(
            "model",
            "the exact route (any [supports], --method exact) does not yet take [model] terms; "
            "use forks on one span with --method closed-form or determinant",
        )
    if supports is not None and not supports.is_paper:
        if args.method not in (None, EXACT):
            raise InputError(
                "--method",
                f"{args.method} needs sine modes, i.e. fork supports on one span; "
                f"[supports] is {supports.describe()}: use --method exact (the default)",
            )
        return _run_exact(args, config)
    if args.method == EXACT:
        return _run_exact(args, config)
    method = args.method or DEFAULT_METHOD
    count, digits = check_options(args.count, args.digits, method)
    beam = config.beam
    vertical, coupled, digits_true = table(beam, count, digits, method, model)
    if args.json:
        out = as_json(vertical, coupled, digits_true)
        if model is not None:
            out["model"] = model.as_dict()
        print_json(out, "beam")
    else:
        in_force = model is not None and bool(model.names)
        route = (
            "closed form, Eq. (11) with sin(n pi x/l)"
            + (" and the model's terms" if in_force else "")
            if method == "closed-form"
            else describe(beam, model)
        )
        text = _as_text(vertical, coupled, route, digits, digits_true)
        sys.stdout.write(text if model is None else _model_lines(model) + text)
    return 0


def _model_lines(model: Any) -> str:
    """Return the text's heading lines on the energy terms of ``[model]`` in force."""
    names = model.as_dict()["terms"]
    taken = f"; from [section]: {', '.join(model.from_section)}" if model.from_section else ""
    terms = ", ".join(names) if names else "none (the paper's model)"
    return f"Energy terms beyond the paper's model: {terms}{taken}\n\n"


def check_method(method: str) -> None:
    """Refuse a ``--method`` that is none of closed-form, determinant and exact.

    Raises
    ------
    InputError
        Naming ``--method``.
    """
    from ftvib.free.frequencies import METHODS

    if method not in (*METHODS, EXACT):
        raise InputError(
            "--method", f"unknown method {method!r}; choose {' or '.join((*METHODS, EXACT))}"
        )


def check_options(count: object, digits: object, method: str) -> tuple[int, int]:
    """Check ``--method``, ``--count`` and ``--digits`` (in this order) and the cost guard.

    Parameters
    ----------
    count, digits : int or str
        ``--count`` and ``--digits`` (read by :func:`~ftvib.cli.options.integer`).
    method : str
        ``--method``: ``"closed-form"`` or ``"determinant"``.

    Returns
    -------
    tuple of int
        ``count`` and ``digits``.

    Raises
    ------
    InputError
        Naming the option that is out of range, or ``--count`` when the determinant's
        cost guard (:func:`ftvib.cli.cost.check_determinant`) refuses the pair.
    """
    from ftvib.free.determinant.roots import MAX_COUNT as DET_MAX_COUNT
    from ftvib.free.determinant.roots import MAX_DIGITS as DET_MAX_DIGITS
    from ftvib.free.frequencies import MAX_COUNT, MAX_DIGITS

    check_method(method)
    if method == EXACT:
        raise InputError(
            "--method", "'exact' (certified roots for any supports) is computed by the command only"
        )
    det = method == "determinant"
    n = integer(count, "--count", 1, DET_MAX_COUNT if det else MAX_COUNT)
    d = integer(digits, "--digits", 1, DET_MAX_DIGITS if det else MAX_DIGITS)
    if det:
        cost.check_determinant(n, d)
    return n, d


def table(
    beam: Beam, count: int, digits: int, method: str, model: Any = None
) -> tuple[list[Any], list[Any], int]:
    """Compute both tables of ``ftvib frequencies`` (options checked by :func:`check_options`).

    ``model`` is the :class:`~ftvib.model.terms.ModelTerms` of ``[model]`` (None: the paper's).

    Returns
    -------
    vertical : list of VerticalFrequency
        The first ``count`` vertical bending frequencies (Eq. 7).
    coupled : list of CoupledFrequency
        The first ``count`` coupled frequencies, ranked over all ``n`` and both branches.
    digits_true : int
        How many of the ``digits`` are true to the input as written.
    """
    from ftvib.free.frequencies import coupled_frequencies, vertical_frequencies

    exact = beam.all_exact and (model is None or not model.from_section)
    digits_true = digits if exact else min(digits, DOUBLE_DIGITS)
    return (
        vertical_frequencies(beam, count, model=model),
        coupled_frequencies(beam, count, digits, method, model),
        digits_true,
    )


def as_json(vertical: list[Any], coupled: list[Any], digits_true: int) -> dict[str, Any]:
    """Return the content of ``ftvib frequencies --json`` (the module docstring's layout)."""
    return {
        "vertical": [{"n": v.n, "omega": v.omega} for v in vertical],
        "coupled": [
            {
                "rank": c.rank,
                "n": c.n,
                "branch": c.branch,
                "omega": c.omega,
                "omega_digits": c.omega_digits,
                "lateral_per_rotation": _finite_or_none(c.lateral_per_rotation),
            }
            for c in coupled
        ],
        "digits_true": digits_true,
    }


def _run_exact(args: argparse.Namespace, config: Any) -> int:
    """Print the certified exact frequencies of any supports (:mod:`ftvib.free.supports`)."""
    from ftvib.free.supports.roots import MAX_COUNT, MAX_DIGITS, certified_frequencies
    from ftvib.model.supports import Supports

    count = integer(args.count, "--count", 1, MAX_COUNT)
    digits = integer(args.digits, "--digits", 1, MAX_DIGITS)
    beam = config.beam
    supports = config.supports or Supports(spans=(beam.span,))
    exact_spans = len(supports.spans) == 1  # several spans: mpmath takes their doubles
    digits_true = digits if beam.all_exact and exact_spans else min(digits, DOUBLE_DIGITS)
    tables = {
        block: certified_frequencies(beam, supports, block, count, digits)
        for block in ("vertical", "coupled")
    }
    if args.json:
        print_json(
            {
                "supports": {
                    "left": supports.left,
                    "right": supports.right,
                    "spans_m": list(supports.spans),
                },
                **{
                    block: [
                        {
                            "rank": f.rank,
                            "n": None,
                            **({"branch": None} if block == "coupled" else {}),
                            "omega": f.omega,
                            "omega_digits": f.omega_digits,
                            **({"lateral_per_rotation": None} if block == "coupled" else {}),
                        }
                        for f in table
                    ]
                    for block, table in tables.items()
                },
                "digits_true": digits_true,
                "certified": "Wittrick-Williams count of the exact dynamic stiffness",
            },
            "beam",
        )
        return 0
    two_pi = 2.0 * math.pi
    width = max(
        len("omega [rad/s]"), *(len(f.omega_digits or "") for t in tables.values() for f in t)
    )
    lines = [
        f"Supports: {supports.describe()}",
        "Exact frequencies of the dynamic stiffness (derived state-space form, boundary terms "
        "of the energy); each rank certified by the Wittrick-Williams count",
        f"omega to {digits} significant digits, "
        + (
            "all true to the input as written"
            if digits_true == digits
            else f"about {digits_true} of them true to the input (double-precision values)"
        ),
    ]
    for block, title in (
        ("vertical", "Vertical bending"),
        ("coupled", "Coupled lateral-torsional"),
    ):
        lines += [
            "",
            f"{title} frequencies",
            f"{'rank':>4}  {'omega [rad/s]':>{width}}  {'f [Hz]':>12}",
        ]
        for f in tables[block]:
            lines.append(f"{f.rank:>4}  {f.omega_digits:>{width}}  {f.omega / two_pi:>12.6g}")
    sys.stdout.write("\n".join(lines) + "\n")
    return 0


def _finite_or_none(x: float) -> float | None:
    return x if math.isfinite(x) else None


def _as_text(
    vertical: list[Any], coupled: list[Any], route: str, digits: int, digits_true: int
) -> str:
    two_pi = 2.0 * math.pi
    lines = [
        "Vertical bending frequencies omega_kn, Eq. (7)",
        f"{'n':>4}  {'omega [rad/s]':>16}  {'f [Hz]':>12}  {'T [s]':>12}",
    ]
    for v in vertical:
        lines.append(
            f"{v.n:>4}  {v.omega:>16.10g}  {v.omega / two_pi:>12.6g}  {two_pi / v.omega:>12.6g}"
        )
    width = max(len("omega [rad/s]"), *(len(c.omega_digits) for c in coupled))
    lines += [
        "",
        f"Coupled lateral-torsional frequencies omega_sigma ({route}), ranked over all n and both branches",
        f"omega to {digits} significant digits, "
        + (
            "all true to the input as written (computed from its exact decimal values)"
            if digits_true == digits
            else f"about {digits_true} of them true to the input (double-precision input values)"
        ),
        "Z/Psi = lateral deflection of S per unit rotation",
        f"{'rank':>4}  {'n':>4}  {'branch':<9}  {'omega [rad/s]':>{width}}  {'f [Hz]':>12}  {'Z/Psi [m/rad]':>14}",
    ]
    for c in coupled:
        ratio = (
            f"{c.lateral_per_rotation:>14.6g}"
            if math.isfinite(c.lateral_per_rotation)
            else f"{'inf':>14}"
        )
        lines.append(
            f"{c.rank:>4}  {c.n:>4}  {c.branch:<9}  {c.omega_digits:>{width}}  {c.omega / two_pi:>12.6g}  {ratio}"
        )
    return "\n".join(lines) + "\n"
