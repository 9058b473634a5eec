"""The paper's qualitative statements, checked against the computation (audit step 4).

Each statement of Sec. 3.1, Sec. 3.2 and the Conclusions is transcribed once in
:data:`CLAIMS`: the section, the text quoted from the paper, the parameter it is about and
a predicate.  Statements of Conclusion (2) that repeat Sec. 3.2 are not transcribed again.
A predicate is evaluated in several *scopes* (for the frequency claims the parameter ranges
of :data:`ftvib.audit.freqstudy.RANGE_SETS`, for the forced-response claims the paper's load
cases and a finer speed grid over the same speed ranges); the verdict is the one in the
first (primary) scope, and the evidence says whether every other scope agrees.

Words are given numbers once, here: a change is *negligible* below :data:`NEGLIGIBLE`,
*considerable* from :data:`CONSIDERABLE`, and a computed change is *about* a quoted
percentage ``q`` when it lies within ``max(ABOUT_REL q, ABOUT_ABS)`` of it.  Changes are
taken from the low to the high end of a range.
"""

from __future__ import annotations

from dataclasses import dataclass

from ftvib.audit.claims_response import RESPONSE_CLAIMS, RESPONSE_SCOPES
from ftvib.audit.context import Claim, ClaimContext, Outcome
from ftvib.audit.freqstudy import CM_FLOOR, RANGE_SETS, RangeSet
from ftvib.audit.quoted import MAX_FACTOR, match_first
from ftvib.free.parametric import to_unit
from ftvib.model.beam import BEAM_FIELDS

#: Below this relative change an effect is negligible.
NEGLIGIBLE = 0.01

#: A computed change is "about" a quoted q when within max(ABOUT_REL q, ABOUT_ABS) of it.
ABOUT_REL = 0.3
ABOUT_ABS = 0.01

#: The verdict words.
HOLDS, FAILS, UNCHECKED = "holds", "does not hold", "cannot be checked"


@dataclass(frozen=True)
class ClaimResult:
    """A claim's verdict.

    Attributes
    ----------
    claim : Claim
        The claim.
    verdict : str
        ``"holds"``, ``"does not hold"`` or ``"cannot be checked"`` (primary scope).
    evidence : str
        Computed numbers and the agreement of the other scopes.
    robust : bool or None
        True if every scope gives the same verdict (None if it cannot be checked).
    outcomes : dict of str to Outcome
        Scope name -> outcome.
    """

    claim: Claim
    verdict: str
    evidence: str
    robust: bool | None
    outcomes: dict[str, Outcome]


def _pct(x: float) -> str:
    return f"{100.0 * x:+.2f}%"


def _changes(ctx: ClaimContext, parameter: str, rs: RangeSet, hold: str = "CM") -> str:
    var = ctx.study.variation(parameter, rs, hold)
    lo, hi = (float(to_unit(v, parameter)) for v in (var.values[0], var.values[-1]))
    parts = ", ".join(f"omega_sigma_{i + 1} {_pct(c)}" for i, c in enumerate(var.change))
    return f"{parameter} {lo:.4g}..{hi:.4g} {BEAM_FIELDS[parameter][1]}: {parts}"


def _about(change: float, quoted: float) -> bool:
    return abs(abs(change) - quoted) <= max(ABOUT_REL * quoted, ABOUT_ABS)


def _within(change: float, lo: float, hi: float) -> bool:
    return lo - ABOUT_ABS <= abs(change) <= hi + ABOUT_ABS


def _direction(ctx: ClaimContext, parameter: str, rs: RangeSet, idx, sign: int, hold="CM") -> bool:
    var = ctx.study.variation(parameter, rs, hold)
    return all(var.monotone(i) == sign for i in idx)


# ---------------------------------------------------------------- Sec. 3.1 predicates


def _only_jz_cm(ctx: ClaimContext, rs: RangeSet) -> Outcome:
    eff = {p: ctx.study.variation(p, rs).effect for p in ("Jz", "CM", "m", "ThetaM", "Jd")}
    holds = min(eff["Jz"], eff["CM"]) > max(eff["m"], eff["ThetaM"], eff["Jd"])
    text = "largest |change| of omega_sigma_1..3: " + ", ".join(
        f"{p} {v:.2%}" for p, v in eff.items()
    )
    return Outcome(holds, text)


def _jz_decrease(ctx: ClaimContext, rs: RangeSet) -> Outcome:
    var = ctx.study.variation("Jz", rs)
    holds = _direction(ctx, "Jz", rs, (0, 1), -1) and all(_about(c, 0.095) for c in var.change[:2])
    cs = ctx.study.variation("Jz", rs, "CS")
    cs_falls = _direction(ctx, "Jz", rs, (0, 1), -1, "CS")
    cs_about = all(_about(c, 0.095) for c in cs.change[:2])
    if cs_falls and cs_about:
        cs_word = "the statement holds"
    elif cs_falls:
        cs_word = "omega_sigma_1, omega_sigma_2 do fall, but not by about 9.5%"
    elif all(c < 0 for c in cs.change[:2]):
        cs_word = (
            "omega_sigma_1, omega_sigma_2 fall overall, but not monotonically nor by about 9.5%"
        )
    else:
        cs_word = "the statement does not hold either"
    text = (
        f"CM fixed: {_changes(ctx, 'Jz', rs)} (Jz adds stiffness and no mass: by Rayleigh's "
        f"principle no frequency can fall); CS = CM + zM^2 Jz fixed instead (CM kept above "
        f"{CM_FLOOR:.0%} of its basic value): {_changes(ctx, 'Jz', rs, 'CS')}, under which "
        f"reading {cs_word}"
    )
    return Outcome(holds, text)


def _jz_w3(ctx: ClaimContext, rs: RangeSet) -> Outcome:
    var = ctx.study.variation("Jz", rs)
    cs = ctx.study.variation("Jz", rs, "CS")
    text = (
        f"omega_sigma_3 changes {_pct(var.change[2])} with CM fixed, {_pct(cs.change[2])} with CS fixed "
        f"(negligible: below {NEGLIGIBLE:.0%})"
    )
    return Outcome(abs(var.change[2]) < NEGLIGIBLE, text)


def _cm_increase(ctx: ClaimContext, rs: RangeSet) -> Outcome:
    return Outcome(_direction(ctx, "CM", rs, (0, 1, 2), +1), _changes(ctx, "CM", rs))


def _cm_amounts(ctx: ClaimContext, rs: RangeSet) -> Outcome:
    c = ctx.study.variation("CM", rs).change
    holds = _within(c[0], 0.05, 0.07) and _within(c[1], 0.05, 0.07) and _about(c[2], 0.01)
    return Outcome(holds and abs(c[2]) < min(abs(c[0]), abs(c[1])), _changes(ctx, "CM", rs))


def _range_free(
    ctx: ClaimContext, parameter: str, quotes: tuple[float, float, float], hold: str = "CM"
) -> tuple[bool, str]:
    """Quoted changes of omega_sigma_1..3 checked at the one range that gives the first."""
    first = max(range(3), key=lambda i: quotes[i])  # match the largest quoted change
    found = match_first(ctx.beam, parameter, first, quotes[first], hold)
    if found.factor is None:
        return False, (
            f"no increase of {parameter} up to {MAX_FACTOR:g}x its basic value changes "
            f"omega_sigma_{first + 1} by {quotes[first]:.1%} (hold {hold})"
        )
    ok = all(_about(c, q) for c, q in zip(found.changes, quotes, strict=True))
    parts = ", ".join(f"omega_sigma_{i + 1} {_pct(c)}" for i, c in enumerate(found.changes))
    return ok, (
        f"range-free check: {parameter} x{found.factor:.4g} (hold {hold}) reproduces the quoted "
        f"omega_sigma_{first + 1} change and gives {parts}; the quoted "
        + "/".join(f"{q:.1%}" for q in quotes)
        + (" are then all reproduced" if ok else " are then not all reproduced")
    )


def _m_decrease(ctx: ClaimContext, rs: RangeSet) -> Outcome:
    c = ctx.study.variation("m", rs).change
    holds = _direction(ctx, "m", rs, (0, 1, 2), -1) and all(_within(x, 0.01, 0.05) for x in c)
    return Outcome(holds, _changes(ctx, "m", rs))


def _thetam_decrease(ctx: ClaimContext, rs: RangeSet) -> Outcome:
    c = ctx.study.variation("ThetaM", rs).change
    holds = (
        _direction(ctx, "ThetaM", rs, (0, 1, 2), -1)
        and _about(c[0], 0.02)
        and _about(c[1], 0.02)
        and _about(c[2], 0.07)
    )
    return Outcome(holds, _changes(ctx, "ThetaM", rs))


def _jd_insignificant(ctx: ClaimContext, rs: RangeSet) -> Outcome:
    var = ctx.study.variation("Jd", rs)
    return Outcome(
        var.effect < NEGLIGIBLE, f"{_changes(ctx, 'Jd', rs)} (negligible: below {NEGLIGIBLE:.0%})"
    )


def _conclusion_1(ctx: ClaimContext, rs: RangeSet) -> Outcome:
    eff = {p: ctx.study.variation(p, rs).effect for p in ("Jz", "CM", "m", "ThetaM", "Jd")}
    rest = max(eff["m"], eff["ThetaM"], eff["Jd"])
    holds = eff["Jz"] > eff["CM"] > rest and rest < NEGLIGIBLE
    text = (
        "the strong axis is z (Jz = 1.654 > Jy = 0.277 m^4); largest |change| of omega_sigma_1..3: "
        + ", ".join(f"{p} {v:.2%}" for p, v in eff.items())
        + f" (negligible: below {NEGLIGIBLE:.0%})"
    )
    return Outcome(holds, text)


FREQUENCY_CLAIMS: tuple[Claim, ...] = (
    Claim(
        "only-Jz-CM",
        "3.1",
        "only the variation of J_z and C_M has a considerable effect on $\\omega_{\\sigma i}$",
        None,
        _only_jz_cm,
    ),
    Claim(
        "Jz-decrease",
        "3.1",
        "as J_z increases both $\\omega_{\\sigma 1}$ and $\\omega_{\\sigma 2}$ decrease to about "
        "9.50%",
        "Jz",
        _jz_decrease,
    ),
    Claim(
        "Jz-w3", "3.1", "while the effect on $\\omega_{\\sigma 3}$ is negligible", "Jz", _jz_w3
    ),
    Claim(
        "CM-increase",
        "3.1",
        "the increase of C_M is associated with increase of all $\\omega_{\\sigma i}$",
        "CM",
        _cm_increase,
    ),
    Claim(
        "CM-amounts",
        "3.1",
        "more pronounced on $\\omega_{\\sigma 1}$ and $\\omega_{\\sigma 2}$ ($\\cong 5\\text{--}7\\%$) "
        "and less on $\\omega_{\\sigma 3}$ ($\\sim 1\\%$)",
        "CM",
        _cm_amounts,
    ),
    Claim(
        "m-decrease",
        "3.1",
        "if m is varied from 2000 to 2740 kp/m all $\\omega_{\\sigma i}$ decrease from 1% to 5%, "
        "starting from the higher mode",
        "m",
        _m_decrease,
    ),
    Claim(
        "ThetaM-decrease",
        "3.1",
        "as Θ_M increases, $\\omega_{\\sigma 1}$ and $\\omega_{\\sigma 2}$ both decrease to about "
        "2%, while $\\omega_{\\sigma 3}$ decreases by 7%",
        "ThetaM",
        _thetam_decrease,
    ),
    Claim(
        "Jd-insignificant",
        "3.1",
        "the effect of J_d on all three frequencies can be is insignificant",
        "Jd",
        _jd_insignificant,
    ),
    Claim(
        "conclusion-1",
        "4",
        "The coupled out-of-plane lateral–torsional free motions of the beam are significantly "
        "affected primarily by the change of the strong-axis moment of inertia of the "
        "cross-section, and secondarily by the change of the warping coefficient; the effect "
        "of the remaining cross-sectional and geometrical properties on the free vibration "
        "characteristics of the beam can be considered as negligible",
        None,
        _conclusion_1,
    ),
)  # fmt: skip

#: Claims quoting amounts: key -> (parameter, warping constant held in the range-free check,
#: quoted |changes| of omega_sigma_1..3, whether the verdict stands whatever the range).
#: All are also checked range-free (:mod:`ftvib.audit.quoted`).  A verdict stands when the
#: paper prints the range (m) or when it follows from a law for every range (Jz with CM
#: held, as the paper says it is: Rayleigh's principle forbids the quoted decrease; the
#: CS-held check is then evidence of what the authors may have computed).
QUOTED_AMOUNTS: dict[str, tuple[str, str, tuple[float, float, float], bool]] = {
    "Jz-decrease": ("Jz", "CS", (0.095, 0.095, 0.0), True),
    "Jz-w3": ("Jz", "CS", (0.095, 0.095, 0.0), True),
    "CM-amounts": ("CM", "CM", (0.06, 0.06, 0.01), False),
    "m-decrease": ("m", "CM", (0.05, 0.05, 0.01), True),
    "ThetaM-decrease": ("ThetaM", "CM", (0.02, 0.02, 0.07), False),
}

#: Every transcribed statement, in the paper's order.
CLAIMS: tuple[Claim, ...] = FREQUENCY_CLAIMS + RESPONSE_CLAIMS


def _word(holds: bool | None) -> str:
    return UNCHECKED if holds is None else HOLDS if holds else FAILS


def check_claim(claim: Claim, ctx: ClaimContext) -> ClaimResult:
    """Evaluate one claim in every scope of its kind; the first scope gives the verdict."""
    scopes = RANGE_SETS if claim.kind == "frequency" else RESPONSE_SCOPES
    outcomes = {s.name: claim.check(ctx, s) for s in scopes}
    first = next(iter(outcomes.values()))
    verdict = _word(first.holds)
    checked = {name: o.holds for name, o in outcomes.items() if o.holds is not None}
    if first.holds is None:
        robust = None
        tail = ""
    else:
        robust = all(h == first.holds for h in checked.values())
        names = ", ".join(checked)
        if robust:
            tail = f" Same verdict in every scope tried ({names})."
        else:
            other = "; ".join(
                f"{s.name} ({s.description}): {_word(outcomes[s.name].holds)}: "
                f"{outcomes[s.name].evidence}"
                for s in scopes[1:]
                if outcomes[s.name].holds is not None and outcomes[s.name].holds != first.holds
            )
            tail = f" Not robust: {other}."
    evidence = f"{scopes[0].name} ({scopes[0].description}): {first.evidence}.{tail}"
    if claim.key in QUOTED_AMOUNTS:
        parameter, hold, quotes, verdict_stands = QUOTED_AMOUNTS[claim.key]
        ok, text = _range_free(ctx, parameter, quotes, hold)
        evidence += " " + text + "."
        if not verdict_stands and verdict == FAILS and ok:
            # The amounts depend on a range the paper does not print, and one range does
            # reproduce them all: a verdict against the paper would not be robust.
            verdict, robust = UNCHECKED, None
            evidence += (
                " The paper does not print the range; the quoted amounts are consistent with "
                "the equations for the range found, so no verdict against them is robust."
            )
        elif not verdict_stands and verdict == FAILS:
            evidence += " No single range reproduces the quoted amounts together."
    return ClaimResult(claim, verdict, evidence, robust, outcomes)


def check_claims(ctx: ClaimContext, claims: tuple[Claim, ...] = CLAIMS) -> list[ClaimResult]:
    """Evaluate every claim (in order)."""
    return [check_claim(c, ctx) for c in claims]
