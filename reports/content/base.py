"""Shared pieces of the report's content builders: sections, the computed data, formatting.

No equation of the paper is implemented here.  Each content module (``inputs``,
``derivation``, ``free``, ...) exposes ``build(data) -> Section``; :class:`ReportData` holds
the input and computes what several sections need once (lazily, with a progress line per
step).  A section whose solver module is not part of this build says so
(:func:`unavailable`) instead of failing the report.
"""

from __future__ import annotations

import math
import re
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from ftvib.input.config import Config
from ftvib.model.beam import Beam
from ftvib.reports.figures import Figure
from ftvib.reports.texttools import Text, plain, split_inline

#: Significant digits of computed values in tables.
DIGITS = 4


@dataclass
class Section:
    """One numbered section of the report and the figures its blocks name."""

    id: str
    title: str
    blocks: list[dict[str, Any]] = field(default_factory=list)
    figures: list[Figure] = field(default_factory=list)
    #: Findings for the abstract (texts), one sentence each.
    summary: list[Text] = field(default_factory=list)
    #: Errors that stopped the section (plain text), empty when it was computed.
    failures: list[str] = field(default_factory=list)

    def add(self, kind: str, **fields: Any) -> None:
        """Append a block ``{"kind": kind, **fields}``."""
        self.blocks.append({"kind": kind, **fields})

    def para(self, text: Text) -> None:
        """Append a paragraph: the code's markup (``$...$`` inline math) and user text."""
        self.add("paragraph", text=text)

    def not_applied(self, name: str, field_name: str, problem: str) -> Section:
        """Say that the ``[name]`` table cannot be applied to the beam (its error); return self."""
        self.para(
            [f"The {name} cannot be applied to this beam: ", plain(f"{field_name}: {problem}"), "."]
        )
        self.summary.append(f"The [{name}] table could not be applied (see the {name} section).")
        return self

    def sub(self, text: str) -> None:
        """Append a numbered subheading (plain text)."""
        self.add("subheading", text=text)

    def figure(self, fig: Figure, caption: str | None = None) -> None:
        """Register ``fig`` and place it here."""
        self.figures.append(fig)
        self.add("figure", name=fig.name, caption=caption)

    def as_context(self) -> dict[str, Any]:
        """Return the section as the dict :func:`ftvib.reports.normalize_context` expects."""
        return {"id": self.id, "title": self.title, "blocks": list(self.blocks)}


class ReportData:
    """The input and every result that more than one section needs, computed once.

    Parameters
    ----------
    config
        The validated input file.
    progress
        Called with one line per computing step (the command adds elapsed times).
    requested
        The sections the input asks for (its optional tables included), before the report
        of ``[supports]`` leaves out those that need the sine modes
        (:func:`ftvib.reports.content.supports.plan`).
    """

    def __init__(
        self,
        config: Config,
        progress: Callable[[str], None] | None = None,
        requested: tuple[str, ...] = (),
    ) -> None:
        self.config = config
        self.requested = requested
        self.beam: Beam = config.beam
        self._say = progress or (lambda _msg: None)
        self._memo: dict[str, Any] = {}
        self._failed: dict[str, Exception] = {}
        self.timings: dict[str, float] = {}

    def step(self, name: str, compute: Callable[[], Any]) -> Any:
        """Return ``compute()`` memoised under ``name``, announcing it on first use.

        An exception is memoised too: a later call raises it again instead of repeating
        the computation (two sections that need a failing step fail once).
        """
        if name in self._failed:
            raise self._failed[name]
        if name not in self._memo:
            self._say(name)
            t0 = time.perf_counter()
            try:
                self._memo[name] = compute()
            except Exception as exc:
                self._failed[name] = exc
                raise
            self.timings[name] = time.perf_counter() - t0
        return self._memo[name]

    @property
    def derived(self) -> Any:
        """The derivation's results (:func:`ftvib.derivation.results.load`)."""

        def load() -> Any:
            from ftvib.derivation.results import load

            return load()

        return self.step("loading the derivation", load)

    def audit_entry(self, label: str) -> dict[str, str] | None:
        """Return the derivation's audit entry of the paper's equation ``label``, if audited."""
        for entry in self.derived.audit:
            if entry["label"] == label:
                return entry
        return None


# -- formatting ------------------------------------------------------------------------------


def sci(x: float, digits: int = DIGITS) -> str:
    r"""``x`` with up to ``digits`` significant digits as text: ``$2.1 \times 10^{10}$``.

    Scientific notation below 1e-3 and from 1e5 (in magnitude); trailing zeros dropped.
    """
    if x == 0:
        return "0"
    if not math.isfinite(x):
        return "NaN" if math.isnan(x) else ("$-\\infty$" if x < 0 else "$\\infty$")
    mant, exp_s = f"{x:.{digits - 1}e}".split("e")
    exp = int(exp_s)
    if -3 <= exp < 5:
        text = f"{x:.{max(0, digits - 1 - exp)}f}"
        if "." in text:
            text = text.rstrip("0").rstrip(".")
        return f"${text}$" if text.startswith("-") else text
    if "." in mant:
        mant = mant.rstrip("0").rstrip(".")
    if mant in ("1", "-1"):
        return f"${'-' if mant == '-1' else ''}10^{{{exp}}}$"
    return f"${mant} \\times 10^{{{exp}}}$"


def unit_text(unit: str) -> str:
    r"""Return a pint-style unit as one piece of inline math.

    ``"kp*s^2/m^2"`` -> ``"$\mathrm{kp\,s^{2}/m^{2}}$"`` (upright, never broken across
    lines; also valid matplotlib mathtext).
    """
    out = unit.replace("**", "^").replace(" ", "").replace("*", "\\,")
    out = re.sub(r"\^(-?[0-9]+)", r"^{\1}", out)
    return "$\\mathrm{" + out + "}$"


def rel_dev(computed: float, reference: float | None) -> float | None:
    """Return ``(computed - reference) / |reference|``, or ``None`` without a reference."""
    if reference is None or reference == 0 or not math.isfinite(reference):
        return None
    return (computed - reference) / abs(reference)


def percent(x: float | None, digits: int = 1) -> str | None:
    """Return a relative deviation as signed percent text (``None`` stays ``None``).

    The text is ``"+12.3 %"`` with a no-break space.
    """
    if x is None:
        return None
    s = f"{100.0 * x:+.{digits}f}"
    return ("$-$" + s[1:] if s.startswith("-") else s) + "\u00a0%"


def agreeing_digits(a: Any, b: Any) -> int:
    """Return the number of significant decimal digits on which ``a`` and ``b`` agree (0 to 50)."""
    import mpmath

    a, b = mpmath.mpf(a), mpmath.mpf(b)
    if a == b:
        return 50
    scale = max(abs(a), abs(b))
    if scale == 0:
        return 50
    rel = abs(a - b) / scale
    return max(0, min(50, int(mpmath.floor(-mpmath.log10(rel)))))


_GREEK = {
    "alpha", "beta", "gamma", "delta", "epsilon", "theta", "vartheta", "rho", "sigma",
    "omega", "Omega", "Phi", "Psi", "Theta", "tau", "pi",
}  # fmt: skip
_UNICODE_GREEK = {
    "\u0398": "Theta", "\u03d1": "vartheta", "\u03b8": "theta", "\u03c9": "omega",
    "\u03a9": "Omega", "\u03c1": "rho", "\u03c3": "sigma", "\u03a6": "Phi",
    "\u03a8": "Psi", "\u03b4": "delta", "\u03b5": "epsilon",
}  # fmt: skip
_TOKEN = re.compile(
    r"(?<![\w$\\])([A-Za-z\u0391-\u03c9\u03d1]+(?:_[A-Za-z0-9]+)*(?:\^[0-9]+)?)(-bar)?(?![\w$])"
)


def _token_latex(token: str, bar: bool) -> str | None:
    base, _, power = token.partition("^")
    head, *subs = base.split("_")
    if head in _UNICODE_GREEK:
        head = _UNICODE_GREEK[head]
    elif not head.isascii():
        return None
    if not (subs or power or bar or head in _GREEK):
        return None
    names = [("vartheta" if p == "theta" else p) for p in [head, *subs]]
    parts = [("\\" + p if p in _GREEK or p == "vartheta" else p) for p in names]
    out = parts[0]
    if bar:
        out = f"\\bar{{{out}}}"
    if len(parts) > 1:
        out += "_{" + " ".join(parts[1:]) + "}"
    if power:
        out += f"^{{{power}}}"
    return "$" + out + "$"


def note_text(note: str) -> str:
    r"""Plain ASCII maths of a solver's note (``z_M^2``, ``omega_sigma_n``) as inline math.

    Tokens with an underscore, a power, a ``-bar`` suffix or a Greek letter's name become
    ``$...$`` (``theta`` is the paper's ``\vartheta``); everything else is kept, with any
    ``$`` protected.
    """

    def repl(m: re.Match[str]) -> str:
        latex = _token_latex(m.group(1), bool(m.group(2)))
        return latex if latex is not None else m.group(0)

    return _TOKEN.sub(repl, note.replace("$", r"\$"))


def mixed_text(text: str) -> str:
    """Like :func:`note_text`, but keep ``$...$`` math that ``text`` already has."""
    out = []
    for kind, value in split_inline(text):
        out.append("$" + value + "$" if kind == "math" else note_text(value))
    return "".join(out)
