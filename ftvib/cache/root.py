"""The cache folder: where it is, who may write it, the marker that makes it ftvib's.

No equation of the paper is implemented here.  The cache folder is ``$FTVIB_CACHE_DIR`` if
set, else ``$XDG_CACHE_HOME/ftvib``, else ``~/.cache/ftvib``.  Generated kernels in it are
imported, so it is trusted only if nobody else can write it, and it is checked the way
ssh checks its keys: the root and every sub-folder used (:func:`cache_folder`) must be a
folder owned by the user running ftvib and not writable by group or others, else
:class:`CacheError` (exit status 2) and nothing in it is read.  Folders ftvib creates get
mode 0700.

A root created by ftvib (or an empty folder it starts to use) gets the marker
:data:`MARKER_NAME`, a standard cache directory tag (backup tools skip such folders)
carrying ftvib's cache format.  :func:`clear_cache` deletes only a folder with that
marker, so a mistyped ``FTVIB_CACHE_DIR`` (a git repository, a home folder) is never
deleted; a cache made by an ftvib older than the marker is refused too and must be
deleted by hand.
"""

from __future__ import annotations

import errno
import os
import shutil
import stat
from pathlib import Path

from ftvib.cache.files import atomic_write_text

#: The marker file in the cache root.
MARKER_NAME = "CACHEDIR.TAG"
#: The layout version written into the marker.
CACHE_FORMAT = 1
#: The formats :func:`clear_cache` recognises as ftvib's.
KNOWN_FORMATS = (1,)
_SIGNATURE = "Signature: 8a477f597d28d172789f06886806bc55"
MARKER_TEXT = (
    f"{_SIGNATURE}\n"
    "# This file is a cache directory tag created by ftvib (https://bford.info/cachedir/).\n"
    f"# ftvib-cache-format: {CACHE_FORMAT}\n"
)


class CacheError(OSError):
    """A cache folder ftvib refuses to use or delete (an environment error: exit status 2).

    ``filename`` names the cache (:func:`location_name`) and ``strerror`` the problem, so
    the command line prints ``ftvib: error: FTVIB_CACHE_DIR: <problem>``.
    """

    def __init__(self, problem: str) -> None:
        super().__init__(errno.EPERM, problem, location_name())


def cache_root() -> Path:
    """Return the cache directory (not created)."""
    env = os.environ.get("FTVIB_CACHE_DIR")
    if env:
        return Path(env)
    xdg = os.environ.get("XDG_CACHE_HOME")
    base = Path(xdg) if xdg else Path.home() / ".cache"
    return base / "ftvib"


def location_name() -> str:
    """How an error names the cache: ``FTVIB_CACHE_DIR`` if that is set, else the folder."""
    return "FTVIB_CACHE_DIR" if os.environ.get("FTVIB_CACHE_DIR") else str(cache_root())


def check_folder(path: Path, info: os.stat_result) -> None:
    """Raise :class:`CacheError` unless ``info`` (of ``path``) is a safe folder.

    Safe means a folder of this user that group and others cannot write.
    """
    if not stat.S_ISDIR(info.st_mode):
        raise CacheError(f"{path} is not a folder")
    uid = os.geteuid() if hasattr(os, "geteuid") else info.st_uid
    if info.st_uid != uid:
        raise CacheError(
            f"{path} is owned by another user (uid {info.st_uid}, not {uid}); refusing to use it"
        )
    if info.st_mode & (stat.S_IWGRP | stat.S_IWOTH):
        mode = stat.S_IMODE(info.st_mode)
        raise CacheError(
            f"{path} is writable by group or others (mode {mode:04o}); "
            f"refusing to use it (chmod go-w {path})"
        )


def cache_folder(*parts: str, create: bool) -> Path | None:
    """Return the cache sub-folder ``root/parts...``, every level checked.

    Every level from the root down is checked (:func:`check_folder`).

    With ``create``, missing levels are made (mode 0700; a new or empty root gets the
    marker); without, a missing level gives None.

    Raises
    ------
    CacheError
        For a level that is not a folder, is another user's, or others can write.
    """
    root = cache_root()
    for depth in range(len(parts) + 1):
        path = root.joinpath(*parts[:depth])
        try:
            info = os.stat(path)
        except FileNotFoundError:
            if not create:
                return None
            _make_folder(path, is_root=depth == 0)
            info = os.stat(path)
        except NotADirectoryError:
            raise CacheError(f"{path.parent} is not a folder") from None
        check_folder(path, info)
        if depth == 0 and create:
            _adopt(path)
    return root.joinpath(*parts)


def check_cache() -> None:
    """Check the root and every folder directly in it (:func:`check_folder`).

    For a caller about to use several entries (the report); a missing root passes.

    Raises
    ------
    CacheError
        For the first unsafe folder.
    """
    root = cache_folder(create=False)
    if root is None:
        return
    with os.scandir(root) as entries:
        folders = [Path(e.path) for e in entries if e.is_dir()]
    for folder in sorted(folders):
        check_folder(folder, os.stat(folder))


def _make_folder(path: Path, is_root: bool) -> None:
    if is_root:
        path.parent.mkdir(parents=True, exist_ok=True)
    try:
        os.mkdir(path, 0o700)
    except FileExistsError:  # made by a concurrent run
        return
    os.chmod(path, 0o700)  # exactly 0700, whatever the umask


def _adopt(root: Path) -> None:
    """Give the root its marker if it has none and is empty (just made, or a fresh folder)."""
    marker = root / MARKER_NAME
    if os.path.lexists(marker):
        return
    with os.scandir(root) as entries:
        if any(True for _ in entries):
            return  # a folder of something else, or an old cache: not ours to mark
    atomic_write_text(marker, MARKER_TEXT)


def has_marker(root: Path) -> bool:
    """Whether ``root`` holds ftvib's marker with a known format (a regular file)."""
    marker = root / MARKER_NAME
    try:
        if not stat.S_ISREG(os.lstat(marker).st_mode):
            return False
        with open(marker, encoding="utf-8", errors="replace") as fh:
            lines = fh.read(4096).splitlines()
    except OSError:
        return False
    formats = {f"# ftvib-cache-format: {n}" for n in KNOWN_FORMATS}
    return bool(lines) and lines[0] == _SIGNATURE and any(line in formats for line in lines)


def clear_cache() -> int:
    """Remove the whole cache directory; return the number of files removed.

    Raises
    ------
    CacheError
        If the folder is not ftvib's (no marker), not a folder, a symbolic link, another
        user's or writable by others: nothing is deleted.
    """
    root = cache_root()
    try:
        info = os.lstat(root)
    except FileNotFoundError:
        return 0
    if stat.S_ISLNK(info.st_mode):
        raise CacheError(f"{root} is a symbolic link; not deleted (clear its target by hand)")
    check_folder(root, info)
    if not has_marker(root):
        raise CacheError(
            f"{root} is not an ftvib cache (no marker {MARKER_NAME} with a known format); "
            "not deleted"
        )
    count = sum(1 for p in root.rglob("*") if p.is_file())
    shutil.rmtree(root)
    return count
