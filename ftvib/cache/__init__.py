"""On-disk cache and atomic file writes (the lowest layer; used by every stage).

No equation of the paper is implemented here.  Three modules, lowest first:

* :mod:`ftvib.cache.files`: atomic writes (a temporary file in the same folder, created
  exclusively, then renamed), removal of the temporaries a killed writer left, digests;
* :mod:`ftvib.cache.root`: the cache folder (``$FTVIB_CACHE_DIR``, else
  ``$XDG_CACHE_HOME/ftvib``, else ``~/.cache/ftvib``), the ownership and mode checks that
  make it trusted, its marker and :func:`clear_cache`;
* :mod:`ftvib.cache.entry`: the protocol every cache user goes through (the derivation,
  the kernels, the report's figures and sections): :func:`write_entry` (file, then its
  SHA-256 sidecar) and :func:`read_entry` (verified, or reported and rebuilt).
"""

from __future__ import annotations

from ftvib.cache.entry import entry_path, read_entry, write_entry
from ftvib.cache.files import (
    DIGEST_SUFFIX,
    atomic_write_bytes,
    atomic_write_text,
    remove_foreign,
    remove_stale_temporaries,
    source_hash,
)
from ftvib.cache.root import (
    MARKER_NAME,
    CacheError,
    cache_folder,
    cache_root,
    check_cache,
    clear_cache,
    has_marker,
    location_name,
)

__all__ = [
    "DIGEST_SUFFIX",
    "MARKER_NAME",
    "CacheError",
    "atomic_write_bytes",
    "atomic_write_text",
    "cache_folder",
    "cache_root",
    "check_cache",
    "clear_cache",
    "entry_path",
    "has_marker",
    "location_name",
    "read_entry",
    "remove_foreign",
    "remove_stale_temporaries",
    "source_hash",
    "write_entry",
]
