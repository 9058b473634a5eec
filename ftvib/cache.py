"""On-disk cache location and atomic file writes (the lowest layer; used by every stage).

The cache directory is ``$FTVIB_CACHE_DIR`` if set, else ``$XDG_CACHE_HOME/ftvib``, else
``~/.cache/ftvib``.  Files are written to a temporary name in the same directory and then
renamed, so a reader never sees half a file and an interrupted run leaves the previous file
intact.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import tempfile
from pathlib import Path


def _umask_mode() -> int:
    """The mode ``open()`` would give a new file (0o666 less the umask)."""
    mask = os.umask(0)
    os.umask(mask)
    return 0o666 & ~mask


def cache_root() -> Path:
    """Return the cache directory (not created)."""
    env = os.environ.get("FTVIB_CACHE_DIR")
    if env:
        return Path(env)
    xdg = os.environ.get("XDG_CACHE_HOME")
    base = Path(xdg) if xdg else Path.home() / ".cache"
    return base / "ftvib"


def _name_the_file(exc: BaseException, path: Path) -> None:
    """Let an OSError without a file name (e.g. a full disk) name the file being written."""
    if isinstance(exc, OSError) and exc.filename is None:
        exc.filename = str(path)


def atomic_write_text(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` atomically (temporary file in the same folder, then rename)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as fh:
            fh.write(text)
        os.chmod(tmp, _umask_mode())  # mkstemp creates 0600; give the usual mode
        os.replace(tmp, path)
    except BaseException as exc:
        Path(tmp).unlink(missing_ok=True)
        _name_the_file(exc, path)
        raise


def atomic_write_bytes(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` atomically."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.chmod(tmp, _umask_mode())
        os.replace(tmp, path)
    except BaseException as exc:
        Path(tmp).unlink(missing_ok=True)
        _name_the_file(exc, path)
        raise


def remove_foreign(path: Path) -> None:
    """Remove whatever occupies one of the cache's own file names (a stale or foreign file,
    or a folder), so that the file can be written there.  Only used on cache paths."""
    path = Path(path)
    if path.is_dir() and not path.is_symlink():
        shutil.rmtree(path)
    else:
        path.unlink(missing_ok=True)


def source_hash(*paths: Path, extra: str = "") -> str:
    """Return a SHA-256 hex digest of the given files' bytes (in order) plus ``extra``."""
    h = hashlib.sha256()
    for p in paths:
        h.update(Path(p).name.encode())
        h.update(Path(p).read_bytes())
    h.update(extra.encode())
    return h.hexdigest()


def clear_cache() -> int:
    """Remove the whole cache directory; return the number of files removed."""
    root = cache_root()
    if not root.exists():
        return 0
    count = sum(1 for p in root.rglob("*") if p.is_file())
    shutil.rmtree(root)
    return count
