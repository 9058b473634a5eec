"""ftvib.codegen: numeric kernels generated from the derivation (second stage).

:func:`kernel` returns a callable generated from the SymPy expressions of
:mod:`ftvib.derivation` (see :mod:`ftvib.codegen.specs` for the list, their argument
order and the paper's equation each implements).  The generated modules are readable
``.py`` files in ``<cache>/kernels/``; a run that finds them imports them without loading
SymPy.  The cache key hashes the derivation's sources, the codegen sources, the kernel's
name, argument order and backend, the SymPy, ftvib and Python versions.  Files go through
the cache protocol (:mod:`ftvib.cache.entry`: written atomically, SHA-256 sidecar written
last and checked before the module runs); a corrupt or foreign file is detected, reported
on stderr and regenerated.
"""

from __future__ import annotations

from ftvib.codegen.cache import kernel, kernel_path

__all__ = ["kernel", "kernel_path"]
