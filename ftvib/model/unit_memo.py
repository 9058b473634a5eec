"""Quantity texts pint has read before, remembered across runs (a hit imports no pint).

No equation of the paper is implemented here.  Importing pint and building its registry
costs more than the rest of a light command (``benchmarks/bench_startup.py``).
:func:`ftvib.model.units.parse_quantity` and :func:`~ftvib.model.units.exact_quantity` are
pure functions of the text and the kind of quantity, so what pint computed for a text it
accepted is kept in a cache entry of its own (``<cache>/units/quantities_<key>/``, one file
per text named by the SHA-256 of the text, written once through the cache protocol of
:mod:`ftvib.cache.entry`, so that processes running at the same time never overwrite each
other's texts) and returned as is the next time: the same double, the same fraction.  The
folder's name hashes what the results depend on: the source of
:mod:`ftvib.model.units`, the accepted units (``ftvib/data/units.txt``) and the installed pint
(the size and modification time of its ``__init__.py`` and of its folder); any
change starts an empty memo.  Texts pint refused are never kept (their error is rebuilt by
pint each time).  The memo only saves time, so a cache that cannot be read or written is ignored here (the kernels report it).
"""

from __future__ import annotations

import hashlib
import importlib.util
import json
from collections.abc import Callable
from functools import cache
from pathlib import Path

from ftvib.cache import CacheError, entry_path, read_entry, write_entry

_HERE = Path(__file__).resolve().parent


@cache
def _key() -> str:
    digest = hashlib.sha256()
    for path in (_HERE / "units.py", _HERE.parent / "data" / "units.txt"):
        digest.update(path.read_bytes())
    spec = importlib.util.find_spec("pint")
    origin = Path(spec.origin) if spec is not None and spec.origin else None
    if origin is not None:
        for path in (origin, origin.parent):
            info = path.stat()
            digest.update(f"{path}|{info.st_size}|{info.st_mtime_ns}".encode())
    return digest.hexdigest()[:24]


def _folder() -> Path:  # not cached: the cache root may change (FTVIB_CACHE_DIR)
    return entry_path("units", f"quantities_{_key()}")


def _path(name: str) -> Path:
    return _folder() / f"{hashlib.sha256(name.encode('utf-8')).hexdigest()[:32]}.json"


def _name(kind: str, text: str, exact: bool) -> str:
    return f"{'exact' if exact else 'float'}|{kind}|{text}"


def _parser(name: str) -> Callable[[bytes], str | None]:
    def parse(data: bytes) -> str | None:
        entry = json.loads(data)
        ok = isinstance(entry, dict) and entry.get("text") == name
        value = entry.get("value") if ok else None
        return value if isinstance(value, str) else None

    return parse


def lookup(kind: str, text: str, exact: bool = False) -> str | None:
    """Return what was remembered for ``text`` as a quantity of ``kind``, or None.

    A float is remembered as its ``repr``, an exact value (``exact=True``) as
    ``"numerator/denominator"``.
    """
    name = _name(kind, text, exact)
    try:
        return read_entry(_path(name), "unit memo", _parser(name), notice=False)
    except (CacheError, OSError, ValueError):
        return None


def remember(kind: str, text: str, value: str, exact: bool = False) -> None:
    """Keep ``value`` (see :func:`lookup`) for ``text``: one entry per text, written once."""
    name = _name(kind, text, exact)
    path = _path(name)
    try:
        if not path.exists():
            data = json.dumps({"text": name, "value": value}, sort_keys=True).encode("utf-8")
            write_entry(path, data, required=False)
    except (CacheError, OSError):
        pass
