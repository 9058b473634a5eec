"""``ftvib cache``: show or clear the on-disk cache of derived equations and kernels.

The cache is ``$FTVIB_CACHE_DIR`` if set, else ``$XDG_CACHE_HOME/ftvib``, else
``~/.cache/ftvib`` (:func:`ftvib.cache.cache_root`).  ``clear`` deletes it only if it
carries ftvib's marker (``CACHEDIR.TAG``, written when ftvib creates the folder), so a
mistyped ``FTVIB_CACHE_DIR`` never deletes anything else; it also refuses ``/``, the home
folder and the current folder or its parents.  Clearing is safe: whatever is missing is
derived again on the next run.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ftvib.cache import MARKER_NAME, cache_root, clear_cache, location_name
from ftvib.model.errors import InputError

_EPILOG = (
    f"clear deletes the folder only if it holds ftvib's marker {MARKER_NAME} (written when "
    "ftvib creates the cache); any other folder, or a cache of an older ftvib without the "
    "marker, is refused and left as it is (delete such a cache by hand). The cache folder "
    "must belong to you and must not be writable by group or others, else ftvib refuses "
    "to use it."
)


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``cache`` parser."""
    p = sub.add_parser(
        "cache",
        help="show or clear the cache of derived equations and kernels",
        description="Show (path) or delete (clear) the on-disk cache "
        "($FTVIB_CACHE_DIR, else $XDG_CACHE_HOME/ftvib, else ~/.cache/ftvib).",
        epilog=_EPILOG,
    )
    p.add_argument(
        "action",
        choices=("path", "clear"),
        help="path: print the cache folder; clear: delete it (only an ftvib cache)",
    )
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Print the cache path, or clear the cache and say how many files went; return 0."""
    root = cache_root()
    if args.action == "path":
        sys.stdout.write(f"{root}\n")
        return 0
    _refuse_dangerous(root)
    existed = root.exists()
    count = clear_cache()
    suffix = "" if existed else " (it did not exist)"
    sys.stdout.write(f"removed {count} file{'s' if count != 1 else ''} from {root}{suffix}\n")
    return 0


def _refuse_dangerous(root: Path) -> None:
    """Refuse to delete a folder that cannot be a cache: ``/``, home, or an ancestor of cwd."""
    resolved = root.expanduser().resolve()
    home = Path.home().resolve()
    cwd = Path.cwd().resolve()
    if resolved == Path(resolved.anchor) or resolved == home or resolved in (cwd, *cwd.parents):
        raise InputError(
            location_name(),
            f"refusing to delete {root}: it is /, your home, or the current folder or a parent",
        )
    if resolved.exists() and not resolved.is_dir():
        raise InputError(location_name(), f"{root} is not a folder")
