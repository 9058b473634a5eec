"""Atomic file writes, the litter of killed writers, and SHA-256 digests.

No equation of the paper is implemented here.  A file is written to a temporary file in
the same folder, created exclusively (``O_EXCL``, never following a symbolic link) under
the name ``.<name>.ftvib-<pid>-<random>.tmp``, and renamed over the target, so a reader
never sees half a file and a failing or interrupted run leaves the previous file intact
and no temporary file.  A process killed between creating the temporary file and renaming
it (``kill -9``, a power cut) cannot clean up; the next write into the same folder removes
such temporaries (:func:`remove_stale_temporaries`): those whose creating process is gone,
or that are older than :data:`STALE_AFTER` seconds (the process number was reused).
"""

from __future__ import annotations

import hashlib
import os
import re
import secrets
import shutil
import stat
import time
from pathlib import Path

#: The digest sidecar of a cached file ``name`` is ``name + DIGEST_SUFFIX``.
DIGEST_SUFFIX = ".sha256"
#: A temporary file older than this (seconds) is stale even if its process number is in use.
STALE_AFTER = 3600.0

_TEMPORARY = re.compile(r"\.(?P<name>.+)\.ftvib-(?P<pid>\d+)-[0-9a-f]{8}\.tmp")
_FLAGS = os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0)


def _umask_mode() -> int:
    """Return the mode ``open()`` would give a new file (0o666 less the umask)."""
    mask = os.umask(0)
    os.umask(mask)
    return 0o666 & ~mask


def _name_the_file(exc: BaseException, path: Path) -> None:
    """Let an OSError without a file name (e.g. a full disk) name the file being written."""
    if isinstance(exc, OSError) and exc.filename is None:
        exc.filename = str(path)


def atomic_write_bytes(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` atomically (see the module docstring).

    Missing parent folders are created.  The file gets the usual mode (0o666 less the umask).
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    remove_stale_temporaries(path.parent, path.name)
    tmp = path.with_name(f".{path.name}.ftvib-{os.getpid()}-{secrets.token_hex(4)}.tmp")
    try:
        fd = os.open(tmp, _FLAGS, 0o600)
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.chmod(tmp, _umask_mode())
        os.replace(tmp, path)
    except BaseException as exc:
        tmp.unlink(missing_ok=True)
        _name_the_file(exc, path)
        raise


def atomic_write_text(path: Path, text: str) -> None:
    r"""Write ``text`` to ``path`` atomically, as UTF-8 with ``\n`` line ends."""
    atomic_write_bytes(path, text.encode("utf-8"))  # text that cannot be encoded: nothing written


def _running(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:  # exists, but belongs to someone else
        return True
    return True


def remove_stale_temporaries(folder: Path, name: str | None = None) -> int:
    """Remove ftvib's temporary files in ``folder`` that no running writer owns.

    Only those of target ``name`` if given; returns how many were removed.

    A temporary file is stale when the process that created it (its number is in the
    name) is not running, or when it is older than :data:`STALE_AFTER`.  Other files,
    and temporaries of this process, are left alone.
    """
    removed = 0
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return 0
    for entry in entries:
        match = _TEMPORARY.fullmatch(entry.name)
        if match is None or (name is not None and match["name"] != name):
            continue
        pid = int(match["pid"])
        try:
            info = entry.stat(follow_symlinks=False)
        except OSError:
            continue
        if pid == os.getpid() or not stat.S_ISREG(info.st_mode):
            continue
        if _running(pid) and time.time() - info.st_mtime < STALE_AFTER:
            continue
        try:
            os.unlink(entry.path)
            removed += 1
        except OSError:
            pass
    return removed


def remove_foreign(path: Path) -> None:
    """Remove whatever occupies one of the cache's own file names.

    A stale or foreign file, or a folder, is removed so that the file can be written there.
    Only used on cache paths.
    """
    path = Path(path)
    if path.is_dir() and not path.is_symlink():
        shutil.rmtree(path)
    else:
        path.unlink(missing_ok=True)


def digest_path(path: Path) -> Path:
    """Return the digest sidecar of the cached file ``path``."""
    return path.with_name(path.name + DIGEST_SUFFIX)


def digest_line(data: bytes, name: str) -> str:
    """Return the sidecar text of file ``name`` holding ``data``.

    It is in ``sha256sum``'s format, so ``sha256sum -c`` checks a cache folder by hand.
    """
    return f"{hashlib.sha256(data).hexdigest()}  {name}\n"


def source_hash(*paths: Path, extra: str = "") -> str:
    """Return a SHA-256 hex digest of the given files' bytes (in order) plus ``extra``."""
    h = hashlib.sha256()
    for p in paths:
        h.update(Path(p).name.encode())
        h.update(Path(p).read_bytes())
    h.update(extra.encode())
    return h.hexdigest()
