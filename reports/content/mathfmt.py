r"""Paper-style LaTeX for the derivation's SymPy objects, with line breaking.

No equation of the paper is implemented or retyped here: every formula of the report is
printed from a SymPy object of :mod:`ftvib.derivation` by :class:`PaperLatexPrinter`, a
:class:`sympy.printing.latex.LatexPrinter` that writes derivatives the way the paper does
(primes for ``x``, dots for ``t``: ``\vartheta''''``, ``\ddot{w}``; ``\bar\vartheta^{(8)}``
beyond the fourth), drops the arguments ``(x, t)`` of the fields, prints the span ``l`` as
``\ell`` and the Dirac load as ``\delta(x - c t)``.

:func:`equation_latex` lays out one equation or a system of equations as an ``aligned``
block, breaking a side that is wider than a line after a ``+`` or ``-`` of its sum (the
width is estimated from the LaTeX source by :func:`visual_width`).
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import Any

import sympy as sp
from sympy.core.function import AppliedUndef
from sympy.printing.conventions import split_super_sub
from sympy.printing.latex import LatexPrinter

from ftvib.derivation import symbols as dsym

#: Estimated width (in characters of math) above which a side of an equation is broken.
LINE_WIDTH = 56.0

_PRIMES = {1: "'", 2: "''", 3: "'''", 4: "''''"}
_DOTS = {1: r"\dot", 2: r"\ddot", 3: r"\dddot"}
_SPACE_ARGS = {(dsym.x, dsym.t), (dsym.x,), (dsym.t,)}


class PaperLatexPrinter(LatexPrinter):
    """SymPy's LaTeX printer with the paper's notation for fields and derivatives."""

    def __init__(self, settings: dict[str, Any] | None = None) -> None:
        super().__init__({"mul_symbol": None, **(settings or {})})

    # -- names -------------------------------------------------------------------------------

    def _head(self, name: str) -> tuple[str, str]:
        """Return ``(base, subscript)`` LaTeX of a function name such as ``T_n`` or ``varthetabar``."""
        base, _sup, subs = split_super_sub(name)
        head = self._print(sp.Symbol(base))
        sub = ",".join(self._print(sp.Symbol(s)) for s in subs)
        return head, sub

    @staticmethod
    def _with_sub(head: str, sub: str) -> str:
        return f"{head}_{{{sub}}}" if sub else head

    def _args(self, args: tuple[Any, ...]) -> str:
        if tuple(args) in _SPACE_ARGS:
            return ""
        return r"\left(" + ", ".join(self._print(a) for a in args) + r"\right)"

    def _print_Symbol(self, expr: sp.Symbol, style: str = "plain") -> str:  # noqa: D102
        if expr == dsym.l:
            return r"\ell"
        return super()._print_Symbol(expr, style=style)

    def _print_Function(self, expr: Any, exp: str | None = None) -> str:  # noqa: D102
        if isinstance(expr, AppliedUndef):
            head, sub = self._head(type(expr).__name__)
            out = self._with_sub(head, sub) + self._args(expr.args)
            return f"{out}^{{{exp}}}" if exp else out
        return super()._print_Function(expr, exp)

    # -- derivatives -------------------------------------------------------------------------

    def _derivative(self, f: Any, counts: dict[Any, int], at: str = "") -> str | None:
        if not isinstance(f, AppliedUndef):
            return None
        head, sub = self._head(type(f).__name__)
        args = tuple(f.args)
        space = [a for a in args if a != dsym.t]
        n_t = counts.pop(dsym.t, 0)
        n_x = 0
        for var in list(counts):
            if var in space or (len(args) == 1 and var == args[0]):
                n_x += counts.pop(var)
        if counts or n_t > 3:
            return None
        base = f"{_DOTS[n_t]}{{{head}}}" if n_t else head
        base = self._with_sub(base, sub)
        if n_x:
            base += _PRIMES[n_x] if n_x in _PRIMES else f"^{{({n_x})}}"
        if at:
            return base + at
        point = args if len(args) == 1 and args[0] not in (dsym.x, dsym.t) else None
        return base + (self._args(point) if point else self._args(args))

    def _print_Derivative(self, expr: sp.Derivative) -> str:  # noqa: D102
        counts = {v: int(c) for v, c in expr.variable_count}
        out = self._derivative(expr.expr, counts)
        return out if out is not None else super()._print_Derivative(expr)

    def _print_Subs(self, subs: sp.Subs) -> str:  # noqa: D102
        expr, old, new = subs.args
        if isinstance(expr, sp.Derivative) and len(old) == 1:
            counts = {v: int(c) for v, c in expr.variable_count}
            at = r"\left(" + self._print(new[0]) + r"\right)"
            out = self._derivative(expr.expr, counts, at=at)
            if out is not None:
                return out
        return super()._print_Subs(subs)

    def _print_DiracDelta(self, expr: Any, exp: str | None = None) -> str:  # noqa: D102
        arg = expr.args[0]
        inner = self._print(arg)
        if arg.is_Add and arg.coeff(dsym.x) == 1:
            rest = arg - dsym.x
            if rest.could_extract_minus_sign():
                inner = self._print(dsym.x) + " - " + self._print(-rest)
            else:
                inner = self._print(dsym.x) + " + " + self._print(rest)
        out = r"\delta\left(" + inner + r"\right)"
        return f"{out}^{{{exp}}}" if exp else out


_PRINTER = PaperLatexPrinter()

#: Content that needs growing delimiters: ``\left( ... \right)`` is kept around these.
_TALL = ("\\frac", "\\sum", "\\int", "\\begin", "\\sqrt", "\\left")


def plain_parentheses(latex: str) -> str:
    r"""Write ``\left( ... \right)`` as ``( ... )`` where the content is one line high."""
    while True:
        simpler = _plain_once(latex)
        if simpler == latex:
            return latex
        latex = simpler


def _plain_once(latex: str) -> str:
    out, i = [], 0
    while True:
        j = latex.find("\\left(", i)
        if j < 0:
            out.append(latex[i:])
            return "".join(out)
        depth, k = 1, j + 6
        while k < len(latex) and depth:
            if latex.startswith("\\left", k):
                depth += 1
                k += 5
            elif latex.startswith("\\right", k):
                depth -= 1
                if depth == 0:
                    break
                k += 6
            k += 1
        inner = latex[j + 6 : k]
        if depth == 0 and latex.startswith("\\right)", k) and not any(t in inner for t in _TALL):
            out.append(latex[i:j] + "(" + inner.strip() + ")")
            i = k + 7
        else:
            out.append(latex[i : j + 6])
            i = j + 6


def paper_latex(expr: Any) -> str:
    """LaTeX of a SymPy object in the paper's notation (see :class:`PaperLatexPrinter`)."""
    return plain_parentheses(_PRINTER.doprint(expr))


# -- width estimate --------------------------------------------------------------------------

_CMD = re.compile(r"\\([A-Za-z]+|.)")
_ZERO_WIDTH = {"left", "right", "quad", "qquad", "displaystyle", "limits", ",", ";", "!", " "}
_WORD_CMDS = {"sin": 3, "cos": 3, "tan": 3, "exp": 3, "log": 3, "operatorname": 0}


def _group(s: str, i: int) -> tuple[str, int]:
    """Return the brace group starting at ``s[i] == '{'``: its content and the index after it."""
    depth, j = 0, i
    while j < len(s):
        if s[j] == "\\":
            j += 2
            continue
        if s[j] == "{":
            depth += 1
        elif s[j] == "}":
            depth -= 1
            if depth == 0:
                return s[i + 1 : j], j + 1
        j += 1
    return s[i + 1 :], len(s)


def visual_width(latex: str) -> float:
    r"""Rough printed width of LaTeX math, in average characters.

    Fractions count as their wider part, scripts as 0.6 of their content, commands as one
    character (``\sin`` as three), ``\left``/``\right`` and spacing as nothing.
    """
    width, i = 0.0, 0
    s = latex
    while i < len(s):
        ch = s[i]
        if ch == "\\":
            m = _CMD.match(s, i)
            assert m is not None
            name = m.group(1)
            i = m.end()
            if name in ("frac", "dfrac", "tfrac") and i < len(s) and s[i] == "{":
                num, i = _group(s, i)
                den, i = _group(s, i) if i < len(s) and s[i] == "{" else ("", i)
                width += max(visual_width(num), visual_width(den)) + 0.4
            elif name in ("bar", "dot", "ddot", "dddot", "hat", "tilde", "mathrm", "text"):
                if i < len(s) and s[i] == "{":
                    inner, i = _group(s, i)
                    width += visual_width(inner)
            elif name in ("begin", "end") and i < len(s) and s[i] == "{":
                _env, i = _group(s, i)
            elif name not in _ZERO_WIDTH:
                width += _WORD_CMDS.get(name, 1.0)
        elif ch in "^_":
            i += 1
            if i < len(s) and s[i] == "{":
                inner, i = _group(s, i)
                width += 0.6 * visual_width(inner)
            else:
                width += 0.6
                i += 1
        elif ch in "{} &":
            i += 1
        elif ch in "+-=<>":
            width += 1.6
            i += 1
        else:
            width += 1.0
            i += 1
    return width


# -- layout ----------------------------------------------------------------------------------


def _terms(expr: Any) -> list[str]:
    """Signed LaTeX terms of a sum in the printer's order: ``["a", "+ b", "- c"]``."""
    if not isinstance(expr, sp.Add):
        return [paper_latex(expr)]
    out = []
    for k, term in enumerate(_PRINTER._as_ordered_terms(expr)):
        text = paper_latex(term)
        if text.startswith("-"):
            out.append(("- " if k else "-") + text[1:].lstrip())
        else:
            out.append(("+ " if k else "") + text)
    return out


def _lines(expr: Any, width: float) -> list[str]:
    """``expr`` printed and cut after whole terms so that each piece fits in ``width``."""
    whole = paper_latex(expr)
    if visual_width(whole) <= width or not isinstance(expr, sp.Add):
        return [whole]
    lines: list[str] = []
    current = ""
    for term in _terms(expr):
        trial = f"{current} {term}".strip()
        if current and visual_width(trial) > width:
            lines.append(current)
            current = term
        else:
            current = trial
    lines.append(current)
    return lines


def _relation_rows(eq: Any, width: float) -> list[str]:
    """Rows ``lhs &= rhs`` of an aligned block; a long side continues on further rows."""
    if isinstance(eq, sp.Equality):
        lhs, rhs = eq.lhs, eq.rhs
    else:
        lhs, rhs = eq, None
    if rhs is None:
        parts = _lines(lhs, width)
        return ["& " + parts[0], *(r"& \quad " + p for p in parts[1:])]
    left = _lines(lhs, width)
    right = _lines(rhs, width)
    if len(left) == 1:
        rows = [f"{left[0]} &= {right[0]}"]
        rows += [r"& \quad " + p for p in right[1:]]
        return rows
    # A long left side: its pieces end at the alignment point, the relation on the last.
    rows = [left[0], *(r"\qquad " + p for p in left[1:-1])]
    rows.append(r"\qquad " + left[-1] + " &= " + right[0])
    rows += [r"& \quad " + p for p in right[1:]]
    return rows


def equation_latex(
    eqs: Any | Sequence[Any], width: float = LINE_WIDTH, punctuate: bool = True
) -> str:
    """Lay out one SymPy equation (or expression) or a sequence of them.

    Parameters
    ----------
    eqs
        A :class:`sympy.Eq`, an expression, or a sequence of them (one row each).
    width
        Estimated line width (see :func:`visual_width`) above which a side is broken.
    punctuate
        Put commas between the rows of a system.

    Returns
    -------
    str
        One line of LaTeX, or an ``aligned`` block when there are several rows.
    """
    items = list(eqs) if isinstance(eqs, (list, tuple)) else [eqs]
    if len(items) == 1:
        rows = _relation_rows(items[0], width)
        if len(rows) == 1:
            return rows[0].replace(" &= ", " = ").removeprefix("& ")
    groups = [_relation_rows(it, width) for it in items]
    if punctuate:
        for g in groups[:-1]:
            g[-1] += ","
    rows = [r for g in groups for r in g]
    return r"\begin{aligned} " + r" \\ ".join(rows) + r" \end{aligned}"
