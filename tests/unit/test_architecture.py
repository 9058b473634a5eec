"""The package's layout as a contract: no import cycles, and lazy imports only where documented.

Coverage:

* the import graph of every module of the installed layout (``ftvib`` with the stages
  ``derivation``, ``codegen``, ``reports``, ``templates`` as subpackages), built from the
  source with :mod:`ast` (imports in functions included), has no cycle;
* a project module imported inside a function is one of :data:`LAZY_EDGES`, the documented
  lazy edges of ``docs/architecture.md``;
* the solver stage's rooms (``docs/architecture.md``) are the subpackages of ``ftvib/``, and
  each says in its docstring what it holds;
* every package of the checkout (a folder with ``__init__.py``) is listed in
  ``pyproject.toml``'s ``packages``, so that ``pip install .`` installs it.

The layering itself (which room may import which) is the import-linter contract of
``pyproject.toml``, run by ``.ci/lint-imports``.
"""

from __future__ import annotations

import ast
import sys
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
#: Checkout folder -> installed package.
STAGES = {
    "ftvib": "ftvib",
    "derivation": "ftvib.derivation",
    "codegen": "ftvib.codegen",
    "reports": "ftvib.reports",
    "templates": "ftvib.templates",
}

#: ``(importer, imported, reason)``: the only function-level imports of project modules.
#: A pattern is a module name, ``prefix.*`` (the module and everything below it) or ``*``.
LAZY_EDGES: tuple[tuple[str, str, str], ...] = (
    ("*", "ftvib.derivation.*", "SymPy behind the cache: derived only when not cached"),
    ("ftvib.codegen.cache", "ftvib.codegen.source", "SymPy behind the cache: kernel source"),
    ("ftvib.cli.*", "*", "a command imports its solvers in run(): the parser stays cheap"),
    ("ftvib.reports.command", "*", "the report command, registered in the same parser"),
    ("ftvib", "ftvib.model.beam", "`import ftvib` stays cheap (ftvib.Beam on first use)"),
    ("ftvib", "ftvib.model.errors", "`import ftvib` stays cheap (ftvib.InputError on first use)"),
    ("ftvib", "ftvib.api", "`import ftvib` stays cheap (the notebook API on first use)"),
)

#: The rooms of the solver stage (``docs/architecture.md``).
ROOMS = (
    "api",
    "audit",
    "checks",
    "cli",
    "crosssection",
    "forced",
    "free",
    "input",
    "loads",
    "model",
    "paper",
    "vehicle",
)


def _matches(name: str, pattern: str) -> bool:
    if pattern == "*":
        return True
    if pattern.endswith(".*"):
        base = pattern[:-2]
        return name == base or name.startswith(base + ".")
    return name == pattern


def _modules() -> dict[str, Path]:
    out: dict[str, Path] = {}
    for folder, package in STAGES.items():
        for path in sorted((ROOT / folder).rglob("*.py")):
            parts = [p for p in path.relative_to(ROOT / folder).with_suffix("").parts]
            if parts[-1] == "__init__":
                parts = parts[:-1]
            out[".".join([package, *parts])] = path
    return out


MODULES = _modules()


def _imports(path: Path) -> list[tuple[str, bool]]:
    """``(module, at_top)`` of every project import in ``path``; ``from a import b`` gives
    ``a.b`` when that is a module, else ``a``."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    top_level = {id(node) for node in tree.body}
    for node in tree.body:  # `if TYPE_CHECKING:` blocks at the top count as top level
        if isinstance(node, ast.If):
            top_level.update(id(n) for n in node.body)
    out = []
    for node in ast.walk(tree):
        names: list[str] = []
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names = [
                f"{node.module}.{a.name}" if f"{node.module}.{a.name}" in MODULES else node.module
                for a in node.names
            ]
        for name in names:
            if name == "ftvib" or name.startswith("ftvib."):
                out.append((name, id(node) in top_level))
    return out


def test_no_import_cycles() -> None:
    graph = {m: {i for i, _ in _imports(p) if i in MODULES and i != m} for m, p in MODULES.items()}
    # A package's __init__ is imported before its submodules anyway: an edge from a
    # submodule to its own package is not a cycle the import system can hit.
    for m in graph:
        graph[m] = {i for i in graph[m] if not m.startswith(i + ".")}
    sys.setrecursionlimit(max(sys.getrecursionlimit(), 10_000))
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    cycles: list[list[str]] = []

    def connect(v: str) -> None:  # Tarjan's strongly connected components
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in graph[v]:
            if w not in index:
                connect(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                cycles.append(sorted(comp))

    for m in graph:
        if m not in index:
            connect(m)
    assert cycles == []


def test_function_level_imports_are_documented_lazy_edges() -> None:
    undocumented = [
        f"{importer} -> {imported}"
        for importer, path in MODULES.items()
        for imported, at_top in _imports(path)
        if not at_top
        and not any(_matches(importer, s) and _matches(imported, d) for s, d, _ in LAZY_EDGES)
    ]
    assert undocumented == []


def test_lazy_edges_are_in_the_architecture_page() -> None:
    page = (ROOT / "docs" / "architecture.md").read_text(encoding="utf-8")
    for importer, imported, _reason in LAZY_EDGES:
        assert f"`{importer}` -> `{imported}`" in page


@pytest.mark.parametrize("room", ROOMS)
def test_each_room_says_what_it_holds(room: str) -> None:
    init = ROOT / "ftvib" / room / "__init__.py"
    doc = ast.get_docstring(ast.parse(init.read_text(encoding="utf-8")))
    assert doc and len(doc.splitlines()) >= 3
    page = (ROOT / "docs" / "architecture.md").read_text(encoding="utf-8")
    assert f"`ftvib/{room}/`" in page


def test_rooms_are_all_the_subpackages() -> None:
    """Every subpackage of ``ftvib/`` is a room, except ``cache`` (the lowest layer)."""
    found = {p.parent.name for p in (ROOT / "ftvib").glob("*/__init__.py")} - {"cache"}
    assert found == set(ROOMS)


def test_every_package_is_installed() -> None:
    """Each folder with an ``__init__.py`` under a stage is in ``[tool.setuptools] packages``."""
    config = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    listed = set(config["tool"]["setuptools"]["packages"])
    found = set()
    for folder, package in STAGES.items():
        for init in (ROOT / folder).rglob("__init__.py"):
            parts = init.parent.relative_to(ROOT / folder).parts
            found.add(".".join((package, *parts)))
    assert found - listed == set(), "packages missing from pyproject.toml"
    assert listed - found == set(), "pyproject.toml lists packages that do not exist"
