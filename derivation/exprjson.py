"""SymPy objects as JSON trees, read back without evaluating any text.

No equation of the paper is implemented here.  The derivation's results are cached on disk
(:mod:`ftvib.derivation.results`); ``srepr`` text read back with ``sympify`` would evaluate
Python, so a planted cache file could run code.  Instead :func:`encode` walks an object (a
SymPy expression, an immutable matrix, or a tuple of them) into nested lists
``[tag, ...]``:

* ``["Symbol", name, assumptions]`` (the assumptions the symbol was created with),
* ``["Integer", n]``, ``["Rational", p, q]``, ``["Float", sign, mantissa_hex, exponent,
  bits, precision]`` (the exact mpf value), ``["S", name]`` for SymPy's singletons
  (:data:`SINGLETONS`: ``Half``, ``Pi``, ``true``, ...),
* ``["Function", name, assumptions, args]`` for an undefined function applied to ``args``,
* ``[class name, args]`` for the classes of :data:`CLASSES` (``Add``, ``Mul``, ``Pow``,
  ``Derivative``, ``Subs``, ``Tuple``, relations, ``Piecewise``, ``sin``, ``exp``, ...),
* ``["Matrix", rows, cols, entries]`` and ``["tuple", items]``.

:func:`decode` builds only these, from a fixed whitelist, checking the type of every
field; anything else (an unknown tag or class, a malformed field) raises ``ValueError``.
The objects are rebuilt as ``cls(*args)``, SymPy's invariant ``expr.func(*expr.args) ==
expr``, so a round trip gives back the same tree (the tests compare ``srepr``).
"""

from __future__ import annotations

from typing import Any

import sympy as sp
from sympy.codegen.cfunctions import expm1, log1p
from sympy.core.function import AppliedUndef
from sympy.functions.elementary.piecewise import ExprCondPair

#: Version of the tree format; it enters the derivation's cache key.
FORMAT = 1

_OPERATORS = (
    sp.Add, sp.Mul, sp.Pow, sp.Derivative, sp.Subs, sp.Integral, sp.Tuple,
    sp.Equality, sp.Unequality, sp.StrictLessThan, sp.StrictGreaterThan, sp.LessThan,
    sp.GreaterThan, sp.Piecewise, ExprCondPair, sp.And, sp.Or, sp.Not,
)  # fmt: skip
_FUNCTIONS = (
    sp.sin, sp.cos, sp.tan, sp.sinh, sp.cosh, sp.tanh, sp.exp, sp.log, sp.sinc,
    sp.asin, sp.acos, sp.atan, sp.atan2, sp.Abs, sp.sign, sp.re, sp.im, sp.conjugate,
    sp.DiracDelta, sp.Heaviside, sp.Min, sp.Max, expm1, log1p,
)  # fmt: skip
#: The classes rebuilt from ``[name, args]``, by class name.
CLASSES: dict[str, type] = {cls.__name__: cls for cls in (*_OPERATORS, *_FUNCTIONS)}

#: SymPy's singleton numbers and truth values, stored by name.
SINGLETONS: dict[str, sp.Basic] = {
    "Zero": sp.S.Zero, "One": sp.S.One, "NegativeOne": sp.S.NegativeOne, "Half": sp.S.Half,
    "Pi": sp.S.Pi, "E": sp.S.Exp1, "I": sp.S.ImaginaryUnit, "oo": sp.S.Infinity,
    "-oo": sp.S.NegativeInfinity, "zoo": sp.S.ComplexInfinity, "nan": sp.S.NaN,
    "true": sp.S.true, "false": sp.S.false,
}  # fmt: skip
_SINGLETON_NAMES = {id(v): k for k, v in SINGLETONS.items()}

#: The assumptions a stored symbol or undefined function may carry (values are booleans).
ASSUMPTIONS = frozenset(
    "commutative complex real extended_real integer rational irrational algebraic "
    "transcendental positive negative nonnegative nonpositive nonzero zero extended_positive "
    "extended_negative extended_nonnegative extended_nonpositive extended_nonzero finite "
    "infinite even odd prime composite imaginary hermitian antihermitian noninteger".split()
)


def encode(obj: Any) -> Any:
    """Return the JSON tree of ``obj`` (see the module docstring).

    Raises
    ------
    TypeError
        For an object outside the format (a class not in :data:`CLASSES`), so that a
        derivation using a new class fails when it is cached, not when it is read.
    """
    if isinstance(obj, tuple):
        return ["tuple", [encode(o) for o in obj]]
    if isinstance(obj, sp.ImmutableDenseMatrix):
        return ["Matrix", obj.rows, obj.cols, [encode(o) for o in obj]]
    if not isinstance(obj, sp.Basic):
        raise TypeError(f"cannot store a {type(obj).__name__} (not a SymPy object)")
    if id(obj) in _SINGLETON_NAMES:
        return ["S", _SINGLETON_NAMES[id(obj)]]
    cls = type(obj)
    if cls is sp.Integer:
        return ["Integer", int(obj)]
    if cls is sp.Rational:
        return ["Rational", int(obj.p), int(obj.q)]
    if cls is sp.Float:
        sign, man, exp, bits = obj._mpf_
        return ["Float", int(sign), format(int(man), "x"), int(exp), int(bits), int(obj._prec)]
    if cls is sp.Symbol:
        return ["Symbol", obj.name, dict(obj._assumptions_orig)]
    if isinstance(obj, AppliedUndef):
        return ["Function", cls.__name__, dict(getattr(cls, "_kwargs", {})), _args(obj)]
    if CLASSES.get(cls.__name__) is cls:
        return [cls.__name__, _args(obj)]
    raise TypeError(f"cannot store a {cls.__name__} (not in the whitelist of exprjson)")


def _args(obj: sp.Basic) -> list[Any]:
    return [encode(a) for a in obj.args]


def decode(node: Any) -> Any:
    """Return the object of the JSON tree ``node`` (the inverse of :func:`encode`).

    Raises
    ------
    ValueError
        For any tree :func:`encode` cannot have written: an unknown tag or class name, a
        field of the wrong type or an unknown assumption.  No text is ever evaluated.
    """
    if not isinstance(node, list) or not node or not isinstance(node[0], str):
        raise ValueError(f"not a tree node: {str(node)[:60]!r}")
    tag, rest = node[0], node[1:]
    if tag == "tuple":
        return tuple(decode(o) for o in _list(_field(rest, 1)[0]))
    if tag == "Matrix":
        rows, cols, items = _field(rest, 3)
        entries = [decode(o) for o in _list(items)]
        if _int(rows) < 0 or _int(cols) < 0 or len(entries) != rows * cols:
            raise ValueError("matrix shape does not match its entries")
        return sp.ImmutableMatrix(rows, cols, entries)
    if tag == "S":
        (name,) = _field(rest, 1)
        if not isinstance(name, str) or name not in SINGLETONS:
            raise ValueError(f"unknown singleton {str(name)[:40]!r}")
        return SINGLETONS[name]
    if tag == "Integer":
        return sp.Integer(_int(_field(rest, 1)[0]))
    if tag == "Rational":
        p, q = _field(rest, 2)
        if _int(q) <= 0:
            raise ValueError("a rational's denominator must be positive")
        return sp.Rational(_int(p), q)
    if tag == "Float":
        sign, man, exp, bits, prec = _field(rest, 5)
        if sign not in (0, 1) or not _is_hex(man) or _int(prec) <= 0:
            raise ValueError("malformed Float")
        return sp.Float((sign, man, _int(exp), _int(bits)), precision=prec)
    if tag == "Symbol":
        name, assumptions = _field(rest, 2)
        return sp.Symbol(_str(name), **_assumptions(assumptions))
    if tag == "Function":
        name, assumptions, args = _field(rest, 3)
        func = sp.Function(_str(name), **_assumptions(assumptions))
        return func(*(decode(a) for a in _list(args)))
    cls = CLASSES.get(tag)
    if cls is None:
        raise ValueError(f"unknown class {tag[:40]!r}")
    return cls(*(decode(a) for a in _list(_field(rest, 1)[0])))


def _field(rest: list[Any], count: int) -> list[Any]:
    if len(rest) != count:
        raise ValueError(f"a node needs {count} fields, not {len(rest)}")
    return rest


def _list(value: Any) -> list[Any]:
    if not isinstance(value, list):
        raise ValueError("expected a list")
    return value


def _int(value: Any) -> int:
    if type(value) is not int:
        raise ValueError(f"expected an integer, not {type(value).__name__}")
    return value


def _str(value: Any) -> str:
    if not isinstance(value, str) or not value:
        raise ValueError("expected a non-empty name")
    return value


def _is_hex(value: Any) -> bool:
    return isinstance(value, str) and value != "" and all(c in "0123456789abcdef" for c in value)


def _assumptions(value: Any) -> dict[str, bool]:
    if not isinstance(value, dict):
        raise ValueError("assumptions must be a mapping")
    for key, flag in value.items():
        if key not in ASSUMPTIONS or not isinstance(flag, bool):
            raise ValueError(f"unknown assumption {str(key)[:40]!r}={str(flag)[:10]!r}")
    return value
