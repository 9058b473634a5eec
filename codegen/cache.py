"""Generate, cache and import kernels (see :mod:`ftvib.codegen`)."""

from __future__ import annotations

import hashlib
import importlib.util
import sys
from collections.abc import Callable
from functools import cache, lru_cache
from importlib import metadata
from pathlib import Path
from typing import Any

from ftvib.cache import atomic_write_text, cache_root, remove_foreign, source_hash
from ftvib.codegen.source import BACKENDS
from ftvib.codegen.specs import SPECS


@lru_cache(maxsize=1)
def _base_key() -> str:
    here = Path(__file__).parent
    deriv = here.parent / "derivation" if (here.parent / "derivation").is_dir() else None
    files = sorted(here.glob("*.py"))
    import ftvib.derivation as dpkg

    files += sorted(Path(dpkg.__file__).parent.glob("*.py"))
    del deriv
    try:
        version = metadata.version("ftvib")
    except metadata.PackageNotFoundError:  # pragma: no cover
        version = "unknown"
    try:
        sympy_version = metadata.version("sympy")
    except metadata.PackageNotFoundError:  # pragma: no cover
        sympy_version = "unknown"
    abi = f"{sys.implementation.cache_tag}"
    return source_hash(*files, extra=f"ftvib={version};sympy={sympy_version};abi={abi}")


def kernel_path(name: str, backend: str = "numpy") -> Path:
    """Where the generated module of kernel ``name`` lives in the cache."""
    spec = SPECS[name]
    key = hashlib.sha256(
        f"{_base_key()}|{name}|{','.join(spec.args)}|{backend}".encode()
    ).hexdigest()[:24]
    return cache_root() / "kernels" / f"{name}_{backend}_{key}.py"


def _generate(name: str, backend: str, path: Path) -> None:
    from ftvib.codegen.source import kernel_source
    from ftvib.derivation.results import equations

    spec = SPECS[name]
    scalar_args, outputs = spec.build(equations())
    text = kernel_source(name, spec.doc, spec.args, scalar_args, outputs, backend, path.stem)
    marker = path.with_suffix(".ready")
    remove_foreign(marker)
    remove_foreign(path)
    atomic_write_text(path, text)
    atomic_write_text(marker, hashlib.sha256(text.encode()).hexdigest())


def _is_valid(path: Path) -> bool:
    marker = path.with_suffix(".ready")
    try:
        digest = hashlib.sha256(path.read_bytes()).hexdigest()
        return marker.read_text(encoding="utf-8", errors="replace").strip() == digest
    except OSError:  # missing, a folder, unreadable: not a valid cached kernel
        return False


def _import(path: Path) -> Any:
    """Import the generated module at ``path``; None if it is not one of ours."""
    spec = importlib.util.spec_from_file_location(f"ftvib_kernel_{path.stem}", path)
    if spec is None or spec.loader is None:  # pragma: no cover
        return None
    module = importlib.util.module_from_spec(spec)
    try:
        spec.loader.exec_module(module)
    except (Exception, SystemExit):  # any failure to import (even sys.exit) means: regenerate
        return None
    ours = f"Cache key: {path.stem}" in (module.__doc__ or "")
    return module if ours and callable(getattr(module, "kernel", None)) else None


@cache
def kernel(name: str, backend: str = "numpy") -> Callable[..., Any]:
    """Return kernel ``name`` for ``backend`` (``numpy`` or ``mpmath``), generating it if needed.

    Raises
    ------
    KeyError
        For an unknown kernel name.
    ValueError
        For an unknown backend.
    """
    if name not in SPECS:
        raise KeyError(f"unknown kernel {name!r}; known: {', '.join(SPECS)}")
    if backend not in BACKENDS:
        raise ValueError(f"unknown backend {backend!r}; known: {', '.join(BACKENDS)}")
    path = kernel_path(name, backend)
    if not _is_valid(path):
        if path.exists() or path.with_suffix(".ready").exists():
            sys.stderr.write(f"ftvib: cached kernel {path.name} was corrupt; regenerating it\n")
        _generate(name, backend, path)
    module = _import(path)
    if module is None:
        sys.stderr.write(
            f"ftvib: cached kernel {path.name} was foreign or failed to import; regenerating it\n"
        )
        _generate(name, backend, path)
        module = _import(path)
        if module is None:  # pragma: no cover - a generator bug, not a cache problem
            raise ImportError(f"cannot import the freshly generated kernel {path}")
    return module.kernel
