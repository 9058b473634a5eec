"""The one protocol of every cached file: written atomically, digest last, verified on read.

No equation of the paper is implemented here.  A cache entry is a file in a cache
sub-folder (:func:`entry_path`) and its SHA-256 sidecar (``<name>.sha256``, in
``sha256sum`` format).  :func:`write_entry` removes the old sidecar, writes the file
atomically, then writes the new sidecar: the sidecar is the ready-marker, and it exists
only beside a complete file.  :func:`read_entry` checks the folders first
(:func:`ftvib.cache.root.cache_folder`: nothing is read from a folder others can write),
then the digest, then lets the caller parse the bytes; a truncated, corrupt, incomplete or
foreign entry, or one the caller rejects, is reported once on stderr
(``ftvib: cached <what> <name> was <problem>; regenerating it``) and the caller rebuilds
it.  Other files in the cache folders are left alone; temporaries left by a killed writer
are removed on the first write into their folder.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Callable
from pathlib import Path
from typing import TypeVar

from ftvib.cache.files import (
    atomic_write_bytes,
    atomic_write_text,
    digest_line,
    digest_path,
    remove_foreign,
    remove_stale_temporaries,
)
from ftvib.cache.root import CacheError, cache_folder, cache_root

T = TypeVar("T")


def entry_path(*parts: str) -> Path:
    """Return the path of the cache entry ``root/parts...`` (nothing is created or checked)."""
    return cache_root().joinpath(*parts)


def _folder_parts(path: Path) -> tuple[str, ...]:
    try:
        return Path(path).parent.relative_to(cache_root()).parts
    except ValueError:
        raise ValueError(f"{path} is not in the cache folder {cache_root()}") from None


def read_entry(
    path: Path, what: str, parse: Callable[[bytes], T | None], notice: bool = True
) -> T | None:
    """Return the cached entry at ``path``, parsed, or None if it must be built.

    Parameters
    ----------
    path
        The entry (from :func:`entry_path`).
    what
        What it is, for the notice (``derivation``, ``kernel``, ``figure``, ...).
    parse
        Turns the verified bytes into the value; returns None (or raises any exception,
        even ``SystemExit``) for content that is not a valid entry.
    notice
        Whether an entry that is there but not valid is reported on stderr (False for
        caches that only save time, read while another process may be writing them).

    Raises
    ------
    CacheError
        If a folder on the way is unsafe (:func:`ftvib.cache.root.check_folder`).
    """
    if cache_folder(*_folder_parts(path), create=False) is None:
        return None
    side = digest_path(path)
    if not os.path.lexists(path) and not os.path.lexists(side):
        return None
    try:
        data = path.read_bytes()
        recorded = side.read_text(encoding="ascii", errors="replace")
    except OSError:  # one of the two missing, a folder in its place, unreadable
        problem = "incomplete or unreadable"
    else:
        if recorded != digest_line(data, path.name):
            problem = "corrupt (its SHA-256 does not match)"
        else:
            try:
                value = parse(data)
            except (Exception, SystemExit):  # foreign content of any shape
                value = None
            if value is not None:
                return value
            problem = "foreign or failed to load"
    if notice:
        sys.stderr.write(f"ftvib: cached {what} {path.name} was {problem}; regenerating it\n")
    return None


def write_entry(path: Path, data: bytes, required: bool = True) -> bool:
    """Store ``data`` as the entry at ``path``; return whether it was written.

    With ``required=False`` an entry that cannot be written (read-only or full disk) is
    skipped silently (for caches that only save time); an unsafe folder is still refused.

    Raises
    ------
    CacheError
        If a folder on the way is unsafe.
    OSError
        If the entry cannot be written and ``required``.
    """
    try:
        folder = cache_folder(*_folder_parts(path), create=True)
        assert folder is not None
        remove_stale_temporaries(folder)
        side = digest_path(path)
        remove_foreign(side)
        remove_foreign(path)
        atomic_write_bytes(path, data)
        atomic_write_text(side, digest_line(data, path.name))
    except CacheError:
        raise
    except OSError:
        if required:
            raise
        return False
    return True
