"""Every derived object, computed once and cached on disk.

:func:`load` returns a :class:`Derived` holding the SymPy objects of the derivation (keyed by
name, see :data:`NAMES`) and the equation audit.  The cache key is a SHA-256 of the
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
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path

import sympy as sp

from ftvib.cache import entry_path, read_entry, source_hash, write_entry
from ftvib.derivation import (
    boundary,
    damped,
    elimination,
    energy,
    exprjson,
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


def to_json(derived: Derived) -> str:
    """The cache entry's text for ``derived`` (see :mod:`ftvib.derivation.exprjson`)."""
    payload = {
        "format": FORMAT,
        "key": cache_key(),
        "expr": {name: exprjson.encode(obj) for name, obj in derived.expr.items()},
        "audit": derived.audit,
        "latex": derived.latex,
    }
    return json.dumps(payload, indent=None, sort_keys=True, separators=(",", ":"))


def from_json(data: bytes) -> Derived | None:
    """The results stored by :func:`to_json`, or None if they are another version's.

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
