"""Every derived object, computed once and cached on disk.

:func:`load` returns a :class:`Derived` holding the SymPy objects of the derivation and the
equation audit; :func:`equations` (or ``load().equations``) hands them on as a typed
:class:`DerivedEquations`, one named field per object (Eqs. 5-19 and the energies), which is
what the kernel specs of :mod:`ftvib.codegen.specs` read.  The cache key is a SHA-256 of the
derivation's source files, the SymPy version and the ftvib version, so any change to the
derivation invalidates it.  Entries are stored as ``srepr`` text in JSON with a SHA-256
of the payload in a separate ready-marker written last; a corrupt or foreign file is
detected, reported on stderr and rebuilt.  The cache holds only text this module wrote
(``sympify`` of it is the inverse of ``srepr``; no user text is ever evaluated).
"""

from __future__ import annotations

import hashlib
import json
import sys
from collections.abc import Callable
from dataclasses import dataclass, field, fields
from importlib import metadata
from pathlib import Path
from typing import TypeAlias

import sympy as sp

from ftvib.cache import atomic_write_text, cache_root, remove_foreign, source_hash
from ftvib.derivation import (
    boundary,
    damped,
    elimination,
    energy,
    forced,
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


#: The names of the derived objects: the fields of :class:`DerivedEquations` (the keys of
#: :attr:`Derived.expr`, of the cache file and of the builders).
NAMES: tuple[str, ...] = tuple(f.name for f in fields(DerivedEquations))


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
    """SHA-256 of the derivation sources, SymPy's and ftvib's versions."""
    here = Path(__file__).parent
    files = sorted(here.glob("*.py"))
    try:
        version = metadata.version("ftvib")
    except metadata.PackageNotFoundError:  # pragma: no cover - running from a source tree
        version = "unknown"
    return source_hash(*files, extra=f"sympy={sp.__version__};ftvib={version}")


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


def _paths() -> tuple[Path, Path]:
    folder = cache_root() / "derivation"
    key = cache_key()[:32]
    return folder / f"{key}.json", folder / f"{key}.ready"


_MEMO: dict[Path, Derived] = {}


def load(progress: Callable[[str], None] | None = None) -> Derived:
    """Return the derivation's results from the cache, deriving and caching them if needed.

    The result is also kept in memory for the rest of the process.
    """
    data_path, _ = _paths()
    if data_path not in _MEMO:
        _MEMO[data_path] = _load(progress)
    return _MEMO[data_path]


def equations(progress: Callable[[str], None] | None = None) -> DerivedEquations:
    """The derived objects (from the cache, deriving them if needed), as named fields."""
    return load(progress).equations


def _read_cached(data_path: Path, ready_path: Path) -> Derived | None:
    """The cached results if the files are complete, ours and readable; else None."""
    try:
        text = data_path.read_text(encoding="utf-8", errors="replace")
        marker = ready_path.read_text(encoding="utf-8", errors="replace").strip()
    except OSError:  # missing, a folder, unreadable
        return None
    if marker != hashlib.sha256(text.encode()).hexdigest():
        return None  # partly written, or changed since
    try:
        payload = json.loads(text)
        expr = {name: sp.sympify(s) for name, s in payload["expr"].items()}
        if set(expr) != set(NAMES):
            return None  # another version's results
        return Derived(expr=expr, audit=payload["audit"], latex=payload["latex"])
    except Exception:  # foreign content of any shape (sympify raises many types): rebuild
        return None


def _load(progress: Callable[[str], None] | None) -> Derived:
    data_path, ready_path = _paths()
    if data_path.exists() or ready_path.exists():
        cached = _read_cached(data_path, ready_path)
        if cached is not None:
            return cached
        sys.stderr.write(
            f"ftvib: cached derivation {data_path.name} was unreadable; rebuilding it\n"
        )
    derived = derive_all(progress)
    payload = {
        "key": cache_key(),
        "expr": {name: sp.srepr(obj) for name, obj in derived.expr.items()},
        "audit": derived.audit,
        "latex": derived.latex,
    }
    text = json.dumps(payload, indent=1, sort_keys=True)
    remove_foreign(ready_path)
    remove_foreign(data_path)
    atomic_write_text(data_path, text)
    atomic_write_text(ready_path, hashlib.sha256(text.encode()).hexdigest())
    return derived
