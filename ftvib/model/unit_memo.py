"""Quantity texts pint has read before, remembered across runs (a hit imports no pint).

No equation of the paper is implemented here.  Importing pint and building its registry
costs more than the rest of a light command (``benchmarks/bench_startup.py``).
:func:`ftvib.model.units.parse_quantity` and :func:`~ftvib.model.units.exact_quantity` are
pure functions of the text and the kind of quantity, so what pint computed for a text it
accepted is kept in one cache entry (``<cache>/units/``, written through the cache protocol
of :mod:`ftvib.cache.entry`) and returned as is the next time: the same double, the same
fraction.  The entry's name hashes what the results depend on: the source of
:mod:`ftvib.model.units`, the accepted units (``ftvib/data/units.txt``) and the installed pint
(the size and modification time of its ``__init__.py`` and of its folder); any
change starts an empty memo.  Texts pint refused are never kept (their error is rebuilt by
pint each time).  The memo holds at most :data:`MAX_ENTRIES` texts; it only saves time, so
a cache that cannot be read or written is ignored here (the kernels report it).
"""

from __future__ import annotations

import hashlib
import importlib.util
import json
from functools import cache
from pathlib import Path

from ftvib.cache import CacheError, entry_path, read_entry, write_entry

#: Most texts remembered (the rest are parsed by pint each time).
MAX_ENTRIES = 2000

_HERE = Path(__file__).resolve().parent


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


@cache
def _path() -> Path:
    return entry_path("units", f"quantities_{_key()}.json")


def _parse(data: bytes) -> dict[str, str] | None:
    value = json.loads(data)
    ok = isinstance(value, dict) and all(isinstance(v, str) for v in value.values())
    return value if ok else None


@cache
def _memo() -> dict[str, str]:
    try:
        return dict(read_entry(_path(), "unit memo", _parse) or {})
    except (CacheError, OSError):
        return {}


def lookup(kind: str, text: str, exact: bool = False) -> str | None:
    """Return what was remembered for ``text`` as a quantity of ``kind``, or None.

    A float is remembered as its ``repr``, an exact value (``exact=True``) as
    ``"numerator/denominator"``.
    """
    return _memo().get(f"{'exact' if exact else 'float'}|{kind}|{text}")


def remember(kind: str, text: str, value: str, exact: bool = False) -> None:
    """Keep ``value`` (see :func:`lookup`) for ``text`` and write the memo (if there is room)."""
    memo = _memo()
    name = f"{'exact' if exact else 'float'}|{kind}|{text}"
    if memo.get(name) == value or len(memo) >= MAX_ENTRIES:
        return
    memo[name] = value
    try:
        write_entry(_path(), json.dumps(memo, sort_keys=True).encode("utf-8"), required=False)
    except CacheError:
        pass
