"""Every derived object, computed once and cached on disk.

:func:`load` returns a :class:`Derived` holding the SymPy objects of the derivation (keyed by
name, see :data:`NAMES`) and the equation audit; :func:`equations` (or ``load().equations``)
hands them on as a typed :class:`DerivedEquations`, one named field per object (Eqs. 5-19
and the energies), which is what the kernel specs of :mod:`ftvib.codegen.specs` read.  The cache key is a SHA-256 of the
derivation's source files, the SymPy version, the ftvib version and the version of the
stored format, so any change to the derivation or the format invalidates it.  The entry is
JSON: each object as a tree of class names and arguments (:mod:`ftvib.derivation.exprjson`),
read back by building only a fixed whitelist of SymPy classes, so no text of the cache is
ever evaluated.  It goes through the cache protocol (:mod:`ftvib.cache.entry`: atomic
write, SHA-256 sidecar written last and checked on reading); a corrupt or foreign entry is
reported on stderr and rebuilt.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass, field, fields
from importlib import metadata
from pathlib import Path
from typing import TypeAlias

import sympy as sp

from ftvib.cache import entry_path, read_entry, source_hash, write_entry
from ftvib.derivation import (
    boundary,
    damped,
    elimination,
    energy,
    exprjson,
    forced,
    member,
    modal,
    motion,
    overdamped,
)


def _builders() -> dict[str, Callable[[], object]]:
    return {
        "U": energy.strain_energy_density,
        "T": energy.kinetic_energy_density,
        "W": energy.load_work_density,
        "eom5": lambda: tuple(motion.equations_of_motion(loaded=False)),
        "eom16": lambda: tuple(motion.equations_of_motion(loaded=True)),
        "v8": elimination.v_from_theta,
        "eq9": elimination.eighth_order_equation,
        "coeffs10": lambda: tuple(elimination.coefficients().values()),
        "charpoly11": elimination.characteristic_polynomial,
        "bc12": lambda: tuple(boundary.boundary_conditions()),
        "bc_operators": lambda: tuple(boundary.operator_symbols()),
        "bc_matrix": lambda: sp.ImmutableMatrix(boundary.boundary_matrix()),
        "bc_col_left": lambda: sp.ImmutableMatrix(boundary.scaled_columns()[0]),
        "bc_col_right": lambda: sp.ImmutableMatrix(boundary.scaled_columns()[1]),
        "omega_k2": modal.vertical_frequency_squared,
        "K_n": lambda: sp.ImmutableMatrix(modal.modal_matrices()[0]),
        "M_n": lambda: sp.ImmutableMatrix(modal.modal_matrices()[1]),
        "freq_quadratic": lambda: tuple(modal.frequency_quadratic().all_coeffs()),
        "omega2_lower": lambda: modal.coupled_frequencies_squared()[0],
        "omega2_upper": lambda: modal.coupled_frequencies_squared()[1],
        "ratio_r": modal.lateral_per_rotation,
        "torsion_S": modal.shear_centre_torsion_stiffness,
        "torque_flex": lambda: tuple(modal.torque_flexibility()),
        "modal18": lambda: tuple(forced.modal_equations()),
        "duhamel": forced.duhamel_integral,
        "duhamel_resonant": forced.duhamel_resonant,
        "duhamel_stable": forced.duhamel_stable,
        "duhamel_rate_stable": forced.duhamel_rate_stable,
        "duhamel_free": forced.duhamel_free,
        "amp_vertical": forced.vertical_amplitude,
        "amp_coupled": forced.coupled_amplitude,
        "duhamel_damped_exact": damped.damped_exact,
        "duhamel_damped": damped.damped_stable,
        "duhamel_damped_rate": damped.damped_rate_stable,
        "duhamel_damped_free": damped.damped_free,
        "duhamel_damped_free_rate": damped.damped_free_rate,
        "duhamel_heavy": lambda: overdamped.heavy_forced()[0],
        "duhamel_heavy_rate": lambda: overdamped.heavy_forced()[1],
        "duhamel_heavy_free": lambda: overdamped.heavy_free()[0],
        "duhamel_heavy_free_rate": lambda: overdamped.heavy_free()[1],
        "member_A": member.state_matrix,
        "member_D": lambda: member.end_matrices()[0],
        "member_F": lambda: member.end_matrices()[1],
    }


Expr: TypeAlias = sp.Expr
Exprs: TypeAlias = tuple[sp.Expr, ...]
Equations: TypeAlias = tuple[sp.Equality, ...]
Matrix: TypeAlias = sp.ImmutableMatrix


@dataclass(frozen=True)
class DerivedEquations:
    """The derivation's SymPy objects, one named field each: the stage-1 -> stage-2 hand-off.

    Attributes
    ----------
    U, T, W : sympy.Expr
        Strain energy, kinetic energy and load work densities (Sec. 2).
    eom5, eom16 : tuple of sympy.Equality
        Equations of motion, free (5a-c) and loaded (16a-c).
    v8, eq9 : sympy.Expr
        ``v`` in terms of ``theta`` (8) and the eighth-order equation (9).
    coeffs10 : tuple of sympy.Expr
        ``alpha, beta, gamma, delta, epsilon`` of Eq. (10).
    charpoly11 : sympy.Expr
        The characteristic polynomial (11).
    bc12 : tuple of sympy.Equality
        The boundary conditions (12)-(13).
    bc_operators : tuple of sympy.Expr
        The boundary operators of one exponential ``exp(rho x)``.
    bc_matrix, bc_col_left, bc_col_right : sympy.ImmutableMatrix
        The 8x8 boundary matrix and one column of it in the bases ``exp(rho x)`` and
        ``exp(rho (x - l))``.
    omega_k2 : sympy.Expr
        omega_kn^2 of the vertical modes (7), in ``k``.
    K_n, M_n : sympy.ImmutableMatrix
        Modal stiffness and mass matrices of the coupled modes (energies with ``sin k x``).
    freq_quadratic : tuple of sympy.Expr
        Coefficients of the quadratic in omega^2 (11) at ``rho = i k``.
    omega2_lower, omega2_upper : sympy.Expr
        Its two roots omega_sigma_n^2.
    ratio_r : sympy.Expr
        ``Z_n / Psi_n`` (5b).
    torsion_S : sympy.Expr
        ``K22 - K12^2 / K11``, the shear-centre torsional stiffness.
    torque_flex : tuple of sympy.Expr
        ``(v, theta)`` per unit modal torque, ``K_n^-1 (0, 1)``.
    modal18 : tuple of sympy.Equality
        The modal equations (18a-b).
    duhamel, duhamel_resonant, duhamel_stable, duhamel_rate_stable, duhamel_free : sympy.Expr
        The Duhamel integral of Eq. (19): general, at resonance, the form stable at
        resonance, its rate, and the free vibration after the load left at ``t_e``.
    amp_vertical, amp_coupled : sympy.Expr
        Modal amplitudes (19a), (19b).
    duhamel_damped_exact, duhamel_damped, duhamel_damped_rate : sympy.Expr
        With modal damping ratio ``zeta < 1``: exact, stable form and its rate.
    duhamel_damped_free, duhamel_damped_free_rate : sympy.Expr
        Damped free vibration after the load left, and its rate.
    duhamel_heavy, duhamel_heavy_rate, duhamel_heavy_free, duhamel_heavy_free_rate : sympy.Expr
        The same for any ``zeta > 0`` (critical and overdamped included).
    member_A, member_D, member_F : sympy.ImmutableMatrix
        A member in harmonic free vibration (:mod:`~ftvib.derivation.member`): the 12 x 12
        state matrix ``A(omega)`` of ``y' = A y``, and the 6 x 12 end displacements ``D`` and
        conjugate end forces ``F`` (boundary terms of the energy) over the state.
    """

    U: Expr
    T: Expr
    W: Expr
    eom5: Equations
    eom16: Equations
    v8: Expr
    eq9: Expr
    coeffs10: Exprs
    charpoly11: Expr
    bc12: Equations
    bc_operators: Exprs
    bc_matrix: Matrix
    bc_col_left: Matrix
    bc_col_right: Matrix
    omega_k2: Expr
    K_n: Matrix
    M_n: Matrix
    freq_quadratic: Exprs
    omega2_lower: Expr
    omega2_upper: Expr
    ratio_r: Expr
    torsion_S: Expr
    torque_flex: Exprs
    modal18: Equations
    duhamel: Expr
    duhamel_resonant: Expr
    duhamel_stable: Expr
    duhamel_rate_stable: Expr
    duhamel_free: Expr
    amp_vertical: Expr
    amp_coupled: Expr
    duhamel_damped_exact: Expr
    duhamel_damped: Expr
    duhamel_damped_rate: Expr
    duhamel_damped_free: Expr
    duhamel_damped_free_rate: Expr
    duhamel_heavy: Expr
    duhamel_heavy_rate: Expr
    duhamel_heavy_free: Expr
    duhamel_heavy_free_rate: Expr
    member_A: Matrix
    member_D: Matrix
    member_F: Matrix


#: The names of the derived objects: the fields of :class:`DerivedEquations` (the keys of
#: :attr:`Derived.expr`, of the cache file and of the builders).
NAMES: tuple[str, ...] = tuple(f.name for f in fields(DerivedEquations))
#: Version of the cache entry's layout (with the tree format of the expressions).
FORMAT = f"results-1/exprjson-{exprjson.FORMAT}"


@dataclass
class Derived:
    """The derivation's results.

    Attributes
    ----------
    expr : dict
        Name -> SymPy object (see :data:`NAMES`).
    audit : list of dict
        One entry per audited equation: ``label, title, latex, expression, status, note``.
    latex : dict
        Name -> LaTeX of ``expr[name]`` (SymPy's printer).
    """

    expr: dict[str, object]
    audit: list[dict[str, str]]
    latex: dict[str, str] = field(default_factory=dict)

    @property
    def equations(self) -> DerivedEquations:
        """The derived objects as a :class:`DerivedEquations` (named, typed fields)."""
        return DerivedEquations(**self.expr)  # type: ignore[arg-type]


def cache_key() -> str:
    """SHA-256 of the derivation sources, SymPy's and ftvib's versions and the format's."""
    here = Path(__file__).parent
    files = sorted(here.glob("*.py"))
    try:
        version = metadata.version("ftvib")
    except metadata.PackageNotFoundError:  # pragma: no cover - running from a source tree
        version = "unknown"
    return source_hash(*files, extra=f"sympy={sp.__version__};ftvib={version};format={FORMAT}")


def derive_all(progress: Callable[[str], None] | None = None) -> Derived:
    """Run the whole derivation (slow: SymPy), without the cache."""
    from ftvib.derivation.compare_printed import audit_equations

    expr: dict[str, object] = {}
    for name, build in _builders().items():
        if progress:
            progress(f"deriving {name}")
        expr[name] = build()
    if progress:
        progress("auditing the printed equations")
    audit = [
        {
            "label": a.label,
            "title": a.title,
            "latex": _latex(a.derived),
            "expression": str(a.derived),
            "status": a.status,
            "note": a.note,
        }
        for a in audit_equations()
    ]
    latex = {name: _latex(obj) for name, obj in expr.items()}
    return Derived(expr=expr, audit=audit, latex=latex)


def _latex(obj: object) -> str:
    if isinstance(obj, tuple):
        return r" \\ ".join(sp.latex(o) for o in obj)
    return sp.latex(obj)


def _path() -> Path:
    return entry_path("derivation", f"{cache_key()[:32]}.json")


_MEMO: dict[Path, Derived] = {}


def load(progress: Callable[[str], None] | None = None) -> Derived:
    """Return the derivation's results from the cache, deriving and caching them if needed.

    The result is also kept in memory for the rest of the process.
    """
    path = _path()
    if path not in _MEMO:
        _MEMO[path] = _load(path, progress)
    return _MEMO[path]


def equations(progress: Callable[[str], None] | None = None) -> DerivedEquations:
    """Return the derived objects (from the cache, deriving them if needed), as named fields."""
    return load(progress).equations


def to_json(derived: Derived) -> str:
    """Return the cache entry's text for ``derived`` (see :mod:`ftvib.derivation.exprjson`)."""
    payload = {
        "format": FORMAT,
        "key": cache_key(),
        "expr": {name: exprjson.encode(obj) for name, obj in derived.expr.items()},
        "audit": derived.audit,
        "latex": derived.latex,
    }
    return json.dumps(payload, indent=None, sort_keys=True, separators=(",", ":"))


def from_json(data: bytes) -> Derived | None:
    """Return the results stored by :func:`to_json`, or None if they are another version's.

    Raises
    ------
    ValueError
        For a payload that is not one (not JSON, a tree :func:`exprjson.decode` rejects).
    """
    payload = json.loads(data.decode("utf-8"))
    if payload.get("format") != FORMAT or payload.get("key") != cache_key():
        return None
    if set(payload["expr"]) != set(NAMES):
        return None
    expr = {name: exprjson.decode(tree) for name, tree in payload["expr"].items()}
    audit, latex = payload["audit"], payload["latex"]
    if not isinstance(audit, list) or not isinstance(latex, dict):
        return None
    return Derived(expr=expr, audit=audit, latex=latex)


def _load(path: Path, progress: Callable[[str], None] | None) -> Derived:
    cached = read_entry(path, "derivation", from_json)
    if cached is not None:
        return cached
    derived = derive_all(progress)
    write_entry(path, to_json(derived).encode("utf-8"))
    return derived
