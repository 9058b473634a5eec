"""Several sequential searches run side by side, their model evaluations gathered into batches.

Each of the audit's fits is a sequential search (:func:`ftvib.audit.minimise.scan_then_refine`,
SciPy's bounded Brent method): the next point depends on the values before it, so one fit
evaluates the model one beam at a time.  The fits are independent of each other, though,
so :func:`run_in_lockstep` runs each in its own thread; a search that needs values it does not
have yet asks for them (:meth:`Lockstep.need`) and waits, and when every running search is
waiting, the values they all asked for are computed in one batch (by the caller's
``evaluate_batch``, e.g. :func:`ftvib.audit.fits.prefetch`) and the searches go on.

Threads here only take turns: exactly one of them computes at any time (the batch runs while
the others wait), so each search does the same arithmetic in the same order as alone, and
since the batch gives every value with the arithmetic of a single evaluation, every search
ends where it ends alone.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Hashable, Iterable, Sequence
from typing import Any, TypeVar

R = TypeVar("R")


class Lockstep:
    """The requests of the searches of one :func:`run_in_lockstep`, answered in batches.

    Parameters
    ----------
    evaluate_batch : callable
        ``evaluate_batch(keys)`` computes (and stores where the searches read them) the
        values of a list of keys.  An exception it raises is raised in the searches that
        waited for the batch, and so in :func:`run_in_lockstep`.
    running : int
        Number of searches (each calls :meth:`finished` when it ends).
    """

    def __init__(self, evaluate_batch: Callable[[list[Any]], None], running: int) -> None:
        self._evaluate_batch = evaluate_batch
        self._running = running
        self._waiting = 0
        self._pending: dict[Hashable, None] = {}  # insertion-ordered set
        self._done: set[Hashable] = set()
        self._cond = threading.Condition()
        self._error: Exception | None = None

    def need(self, keys: Iterable[Hashable]) -> None:
        """Wait until the values of ``keys`` are computed (with those the other searches need)."""
        with self._cond:
            missing = [k for k in keys if k not in self._done]
            if not missing:
                return
            self._pending.update(dict.fromkeys(missing))
            self._waiting += 1
            self._run_if_all_wait()
            while not all(k in self._done for k in missing):
                self._cond.wait()
            if self._error is not None:
                raise self._error

    def finished(self) -> None:
        """Mark one search as ended (it asks for nothing more)."""
        with self._cond:
            self._running -= 1
            self._run_if_all_wait()

    def _run_if_all_wait(self) -> None:
        if self._pending and self._waiting == self._running:
            keys = list(self._pending)
            self._pending.clear()
            try:
                self._evaluate_batch(keys)
            except Exception as exc:  # raised in every search that waited for it
                self._error = exc
            self._done.update(keys)
            self._waiting = 0
            self._cond.notify_all()


def run_in_lockstep(searches: Sequence[Callable[[], R]], lockstep: Lockstep) -> list[R]:
    """Run ``searches`` side by side, each asking for its values by ``lockstep.need``.

    Parameters
    ----------
    searches : list of callable
        Each is called once, without arguments, in its own thread.
    lockstep : Lockstep
        The searches' shared requests, made for ``len(searches)`` searches.

    Returns
    -------
    list
        The searches' results, in order.  An exception of a search is raised here (the
        first one, in order).
    """
    results: list[R | None] = [None] * len(searches)
    errors: list[BaseException | None] = [None] * len(searches)

    def work(i: int) -> None:
        try:
            results[i] = searches[i]()
        except BaseException as exc:  # re-raised in the caller's thread below
            errors[i] = exc
        finally:
            lockstep.finished()

    threads = [threading.Thread(target=work, args=(i,), daemon=True) for i in range(len(searches))]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    for exc in errors:
        if exc is not None:
            raise exc
    return results  # type: ignore[return-value]
