"""Every derived object, computed once and cached on disk.

:func:`load` returns a :class:`Derived` holding the SymPy objects of the derivation (keyed by
name, see :data:`NAMES`) and the equation audit.  The cache key is a SHA-256 of the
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
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path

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


#: The names of the derived objects held by :class:`Derived`.
NAMES: tuple[str, ...] = tuple(_builders())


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
