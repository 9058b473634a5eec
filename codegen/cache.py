"""Generate, cache and import kernels (see :mod:`ftvib.codegen`).

No equation of the paper is implemented here.  A kernel is a generated ``.py`` module in
``<cache>/kernels/`` stored through the cache protocol (:mod:`ftvib.cache.entry`: written
atomically, SHA-256 sidecar last).  Importing it runs it, so it is trusted only because
only the user can write the cache folder (:mod:`ftvib.cache.root` refuses any other) and
only after its digest matched: the module executed is the verified bytes, and a file
that does not name its own cache key is not executed at all.  A corrupt, foreign or
failing module is reported on stderr and regenerated.
"""

from __future__ import annotations

import hashlib
import importlib.util
import sys
from collections.abc import Callable
from functools import cache, lru_cache
from importlib import metadata
from pathlib import Path
from typing import Any

from ftvib.cache import entry_path, read_entry, source_hash, write_entry
from ftvib.codegen.source import BACKENDS
from ftvib.codegen.specs import spec as kernel_spec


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
    spec = kernel_spec(name)
    key = hashlib.sha256(
        f"{_base_key()}|{name}|{','.join(spec.args)}|{backend}".encode()
    ).hexdigest()[:24]
    return entry_path("kernels", f"{name}_{backend}_{key}.py")


def _source(name: str, backend: str, path: Path) -> bytes:
    from ftvib.codegen.source import kernel_source
    from ftvib.derivation.results import equations

    spec = kernel_spec(name)
    scalar_args, outputs = spec.build(equations())
    text = kernel_source(name, spec.doc, spec.args, scalar_args, outputs, backend, path.stem)
    return text.encode("utf-8")


def _import(path: Path, data: bytes) -> Any:
    """Run the verified source ``data`` of ``path`` as a module; None if it is not ours.

    Source that does not name its own cache key is not executed; a module without a
    callable ``kernel`` is not used.  Any failure (even ``sys.exit``) propagates to the
    cache protocol, which regenerates the kernel.
    """
    if f"Cache key: {path.stem}".encode() not in data:
        return None
    spec = importlib.util.spec_from_file_location(f"ftvib_kernel_{path.stem}", path)
    if spec is None:  # pragma: no cover
        return None
    module = importlib.util.module_from_spec(spec)
    exec(compile(data, str(path), "exec"), module.__dict__)
    return module if callable(getattr(module, "kernel", None)) else None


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
    kernel_spec(name)  # KeyError for an unknown kernel
    if backend not in BACKENDS:
        raise ValueError(f"unknown backend {backend!r}; known: {', '.join(BACKENDS)}")
    path = kernel_path(name, backend)
    module = read_entry(path, "kernel", lambda data: _import(path, data))
    if module is None:
        data = _source(name, backend, path)
        write_entry(path, data)
        module = _import(path, data)
        if module is None:  # pragma: no cover - a generator bug, not a cache problem
            raise ImportError(f"cannot import the freshly generated kernel {path}")
    return module.kernel
