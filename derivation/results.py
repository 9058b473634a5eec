"""Every derived object, derived when first read and cached on disk step by step.

The derivation is the graph of steps of :mod:`ftvib.derivation.steps`.  :func:`equations`
returns the stage-1 -> stage-2 hand-off, a :class:`DerivedEquations` (one named field per
object, Eqs. 5-19 and the energies) whose fields are derived only when read: reading a
field loads the step that derives it (and first the steps it uses) from its cache entry, or
derives and stores it.  So the kernel specs of :mod:`ftvib.codegen.specs` derive only what
their kernel reads.  :func:`load` returns a :class:`Derived` with the same objects by name
(``expr``), their LaTeX and the audit of the printed equations, each also on demand.

Each step has its own entry ``<cache>/derivation/<step>-<key>.json``.  Its key
(:func:`step_keys`) is a SHA-256 of the source of the step's build function, of the
derivation modules it calls and every derivation module those import (transitively, read
from their ``import`` statements), the keys of the steps it uses, the SymPy and ftvib
versions and the version of the stored format: a change to one module invalidates exactly
the steps that depend on it.  The entry is JSON: each object as a tree of class names and
arguments (:mod:`ftvib.derivation.exprjson`), read back by building only a fixed whitelist
of SymPy classes, so no text of the cache is ever evaluated.  It goes through the cache
protocol (:mod:`ftvib.cache.entry`: atomic write, SHA-256 sidecar written last and checked
on reading); a corrupt or foreign entry is reported on stderr and rebuilt.  The steps read
or derived are kept in memory for the rest of the process.
"""

from __future__ import annotations

import ast
import hashlib
import inspect
import json
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, fields
from functools import cache
from importlib import metadata
from pathlib import Path
from types import ModuleType
from typing import Any, TypeAlias

import sympy as sp

from ftvib.cache import (
    cache_folder,
    entry_path,
    read_entry,
    remove_stale_temporaries,
    write_entry,
)
from ftvib.derivation import exprjson
from ftvib.derivation.steps import BY_NAME, PRODUCER, STEPS, Step, latex

Progress: TypeAlias = Callable[[str], None] | None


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
    charpoly_CM0, charpoly_zM0_lateral, charpoly_zM0_torsion, charpoly_zM0_CM0_torsion : tuple of sympy.Expr
        Degenerate sections (:mod:`~ftvib.derivation.degenerate`): the characteristic
        polynomial of each reduced problem in ``s = rho^2``, highest power first (``C_M = 0``:
        a cubic; ``z_M = 0``: lateral and torsional quadratics; ``z_M = C_M = 0``: linear).
    bc_col_CM0, bc_col_zM0_lateral, bc_col_zM0_torsion, bc_col_zM0_CM0_torsion : sympy.ImmutableMatrix
        Their boundary-matrix column of one root (fork conditions from the boundary terms)
        in the bases ``exp(rho x)`` and ``exp(rho (x - l))``, then ``(thetabar, vbar)`` of
        the solution ``exp(rho x)``.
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
    member_mass, member_strain : sympy.ImmutableMatrix
        The kinetic and strain energy densities as 12 x 12 quadratic forms over the same state
        (:mod:`~ftvib.derivation.member_energy`): the mass and stiffness operators of the modes.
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
    charpoly_CM0: Exprs
    bc_col_CM0: Matrix
    charpoly_zM0_lateral: Exprs
    bc_col_zM0_lateral: Matrix
    charpoly_zM0_torsion: Exprs
    bc_col_zM0_torsion: Matrix
    charpoly_zM0_CM0_torsion: Exprs
    bc_col_zM0_CM0_torsion: Matrix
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
    member_mass: Matrix
    member_strain: Matrix


#: The names of the derived objects: the fields of :class:`DerivedEquations` (the keys of
#: :attr:`Derived.expr` and the outputs of the steps but ``audit``).
NAMES: tuple[str, ...] = tuple(f.name for f in fields(DerivedEquations))
#: Version of a step entry's layout (with the tree format of the expressions).
FORMAT = f"results-2/exprjson-{exprjson.FORMAT}"
#: Outputs stored as JSON data rather than SymPy trees.
PLAIN = frozenset({"audit"})

_PACKAGE = Path(exprjson.__file__).parent


# -- keys ------------------------------------------------------------------------------------


@cache
def _imports(path: Path) -> frozenset[str]:
    """Return the derivation modules ``path`` imports (``from ftvib.derivation[.x] import``)."""
    out: set[str] = set()
    for node in ast.walk(ast.parse(path.read_bytes(), str(path))):
        if isinstance(node, ast.ImportFrom) and node.module:
            if node.module == "ftvib.derivation":
                out.update(a.name for a in node.names)
            elif node.module.startswith("ftvib.derivation."):
                out.add(node.module.split(".")[2])
        elif isinstance(node, ast.Import):
            out.update(
                a.name.split(".")[2] for a in node.names if a.name.startswith("ftvib.derivation.")
            )
    return frozenset(m for m in out if (_PACKAGE / f"{m}.py").is_file())


def called_modules(step: Step) -> set[str]:
    """Return the derivation modules whose functions ``step.build`` calls (names it reads)."""
    glob = step.build.__globals__
    return {
        name
        for name in step.build.__code__.co_names
        if isinstance(glob.get(name), ModuleType)
        and glob[name].__name__.startswith("ftvib.derivation.")
    }


def source_modules(step: Step) -> list[str]:
    """``called_modules(step)`` and every derivation module they import, transitively, sorted."""
    todo, seen = list(called_modules(step)), set()
    while todo:
        name = todo.pop()
        if name not in seen:
            seen.add(name)
            todo.extend(_imports(_PACKAGE / f"{name}.py") - seen)
    return sorted(seen)


def _versions() -> str:
    try:
        version = metadata.version("ftvib")
    except metadata.PackageNotFoundError:  # pragma: no cover - running from a source tree
        version = "unknown"
    return f"sympy={sp.__version__};ftvib={version};format={FORMAT}"


def compute_keys(source: Callable[[str], bytes]) -> dict[str, str]:
    """Return step name -> key, with ``source(module)`` the bytes of derivation module ``module``.

    The key of a step hashes its name and outputs, the source of its build function, the
    source of :mod:`~ftvib.derivation.exprjson` and of :func:`source_modules`, the keys of the steps it uses (``after``) and the
    versions (SymPy, ftvib, :data:`FORMAT`).
    """
    keys: dict[str, str] = {}
    for step in STEPS:
        h = hashlib.sha256()
        h.update(f"{step.name}|{','.join(step.outputs)}|{_versions()}\n".encode())
        h.update(inspect.getsource(step.build).encode())
        for module in ["exprjson", *source_modules(step)]:  # exprjson: the stored trees
            h.update(f"\n{module}\n".encode())
            h.update(source(module))
        for dep in step.after:
            h.update(f"\nafter {dep} {keys[dep]}".encode())
        keys[step.name] = h.hexdigest()
    return keys


def step_keys() -> dict[str, str]:
    """Step name -> the key of its cache entry (:func:`compute_keys` of the installed sources)."""
    return _installed_keys(_versions())


@cache
def _installed_keys(versions: str) -> dict[str, str]:
    del versions  # part of every key; the argument keys this memo
    return compute_keys(lambda module: (_PACKAGE / f"{module}.py").read_bytes())


def cache_key() -> str:
    """SHA-256 of every step's key: the key of the whole derivation."""
    keys = step_keys()
    return hashlib.sha256("".join(f"{n}={keys[n]};" for n in keys).encode()).hexdigest()


def step_path(name: str) -> Path:
    """Return the path of the cache entry of step ``name``."""
    return entry_path("derivation", f"{name}-{step_keys()[name][:32]}.json")


# -- entries ---------------------------------------------------------------------------------


def step_to_json(name: str, values: Mapping[str, object]) -> str:
    """Return the cache entry's text of step ``name`` with ``values`` (output -> object)."""
    payload = {
        "format": FORMAT,
        "step": name,
        "key": step_keys()[name],
        "values": {
            out: obj if out in PLAIN else exprjson.encode(obj) for out, obj in values.items()
        },
    }
    return json.dumps(payload, indent=None, sort_keys=True, separators=(",", ":"))


def _plain_ok(value: object) -> bool:
    return isinstance(value, list) and all(
        isinstance(a, dict) and all(isinstance(v, str) for v in a.values()) for a in value
    )


def step_from_json(name: str, data: bytes) -> dict[str, object] | None:
    """Return the values stored by :func:`step_to_json`, or None if they are another version's.

    Raises
    ------
    ValueError
        For a payload that is not one (not JSON, a tree :func:`exprjson.decode` rejects).
    """
    payload = json.loads(data.decode("utf-8"))
    if not isinstance(payload, dict) or payload.get("format") != FORMAT:
        return None
    if payload.get("step") != name or payload.get("key") != step_keys()[name]:
        return None
    values = payload["values"]
    if not isinstance(values, dict) or set(values) != set(BY_NAME[name].outputs):
        return None
    out: dict[str, object] = {}
    for key, tree in values.items():
        if key in PLAIN:
            if not _plain_ok(tree):
                return None
            out[key] = tree
        else:
            out[key] = exprjson.decode(tree)
    return out


_MEMO: dict[Path, dict[str, object]] = {}


def load_step(name: str, progress: Progress = None) -> dict[str, object]:
    """Return the outputs of step ``name``: from memory, its cache entry, or derived and stored.

    The steps it uses are loaded first (and so derived and stored if missing).
    """
    path = step_path(name)
    if path not in _MEMO:
        _MEMO[path] = _read_or_derive(name, progress)
    return _MEMO[path]


def _read_or_derive(name: str, progress: Progress) -> dict[str, object]:
    """Step ``name`` from its cache entry, or derived (after the steps it uses) and stored."""
    path = step_path(name)
    values = read_entry(path, "derivation", lambda data: step_from_json(name, data))
    if values is None:
        step = BY_NAME[name]
        for dep in step.after:
            load_step(dep, progress)
        if progress:
            progress(f"deriving {name}")
        values = dict(step.build())
        write_entry(path, step_to_json(name, values).encode("utf-8"))
    return values


def derive_all(progress: Progress = None) -> dict[str, object]:
    """Run every step of the derivation (slow: SymPy), without the cache; output -> object."""
    out: dict[str, object] = {}
    for step in STEPS:
        if progress:
            progress(f"deriving {step.name}")
        out.update(step.build())
    return out


# -- the hand-off ----------------------------------------------------------------------------


class _Objects(Mapping[str, object]):
    """Name -> derived object (:data:`NAMES`), each loaded with its step on first access."""

    def __init__(self, progress: Progress) -> None:
        self._progress = progress

    def __getitem__(self, name: str) -> object:
        if name not in PRODUCER or name in PLAIN:
            raise KeyError(name)
        return load_step(PRODUCER[name].name, self._progress)[name]

    def __iter__(self) -> Iterator[str]:
        return iter(NAMES)

    def __len__(self) -> int:
        return len(NAMES)


class _Latex(Mapping[str, str]):
    """Name -> SymPy's LaTeX of the derived object, computed on first access."""

    def __init__(self, objects: _Objects) -> None:
        self._objects = objects
        self._memo: dict[str, str] = {}

    def __getitem__(self, name: str) -> str:
        if name not in self._memo:
            self._memo[name] = latex(self._objects[name])
        return self._memo[name]

    def __iter__(self) -> Iterator[str]:
        return iter(NAMES)

    def __len__(self) -> int:
        return len(NAMES)


class _LazyEquations(DerivedEquations):
    """A :class:`DerivedEquations` whose fields are loaded (or derived) when first read."""

    def __init__(self, objects: _Objects) -> None:  # no dataclass __init__: nothing derived
        object.__setattr__(self, "_objects", objects)

    def __getattr__(self, name: str) -> Any:
        if name.startswith("_") or name not in PRODUCER or name in PLAIN:
            raise AttributeError(name)
        value = self._objects[name]
        object.__setattr__(self, name, value)  # frozen for callers; kept for the next read
        return value


class Derived:
    """The derivation's results, each derived (or read from its step's entry) when first read.

    Attributes
    ----------
    expr : Mapping
        Name -> SymPy object (see :data:`NAMES`).
    latex : Mapping
        Name -> LaTeX of ``expr[name]`` (SymPy's printer).
    """

    def __init__(self, progress: Progress = None) -> None:
        self._progress = progress
        self.expr: Mapping[str, object] = _Objects(progress)
        self.latex: Mapping[str, str] = _Latex(self.expr)  # type: ignore[arg-type]

    @property
    def audit(self) -> list[dict[str, str]]:
        """One entry per audited equation: ``label, title, latex, expression, status, note``."""
        return load_step("audit", self._progress)["audit"]  # type: ignore[return-value]

    @property
    def equations(self) -> DerivedEquations:
        """The derived objects as a :class:`DerivedEquations` (named, typed, loaded when read)."""
        return _LazyEquations(self.expr)  # type: ignore[arg-type]

    def complete(self) -> Derived:
        """Load (or derive and store) every step; return self.

        Temporary files that killed writers left in the derivation's folder are removed
        too (a complete cache may have nothing left to write, which would remove them).
        """
        for step in STEPS:
            load_step(step.name, self._progress)
        folder = cache_folder("derivation", create=False)
        if folder is not None:
            remove_stale_temporaries(folder)
        return self


def load(progress: Progress = None) -> Derived:
    """Return the derivation's results; each step is read or derived when first used."""
    return Derived(progress)


def equations(progress: Progress = None) -> DerivedEquations:
    """Return the derived objects as named fields, each read or derived when first used."""
    return load(progress).equations
