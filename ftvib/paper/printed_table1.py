"""Table 1 of the paper as printed, with the rounding of its printed digits.

The table (package data ``ftvib/data/table1.csv``, a transcription of the paper's Table 1)
lists, for 18 load cases ``(P_z, e, v)``, the maximum midspan ``w``, the extreme (negative)
``v`` and the maximum ``theta``.  Every number is printed to a fixed number of decimals; the
true value lies within half a unit of the last printed digit, which is the interval every
audit step works with.  An entry that is not legible in the source is empty in the CSV and
is held here as NaN (with NaN half-unit): it takes part in no check and no fit.
"""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass
from importlib import resources

import numpy as np

from ftvib.model.errors import InputError

#: The printed columns, in the table's order.
COLUMNS: tuple[str, ...] = ("w", "v", "theta")

#: CSV header of each printed column.
_CSV_COLUMNS = {"w": "w_m", "v": "v_m", "theta": "theta_rad"}

#: The package-data file holding Table 1.
TABLE1_RESOURCE = "data/table1.csv"


def _half_unit(text: str) -> float:
    """Half a unit of the last printed digit of a decimal number (``"0.00031"`` -> 5e-6)."""
    mantissa = text.strip().lower().split("e")[0]
    decimals = len(mantissa.split(".")[1]) if "." in mantissa else 0
    exponent = int(text.strip().lower().split("e")[1]) if "e" in text.lower() else 0
    return 0.5 * 10.0 ** (exponent - decimals)


@dataclass(frozen=True)
class PrintedTable:
    """A printed table of midspan extremes.

    Attributes
    ----------
    P_kp, e, speed : ndarray, shape (R,)
        Load magnitude in kp (as printed), eccentricity in m, speed in m/s.
    values : dict of str to ndarray
        ``"w"`` (m), ``"v"`` (m, signed as printed), ``"theta"`` (rad); NaN where the entry
        is missing or illegible.
    half_units : dict of str to ndarray
        Half a unit of the last printed digit of each entry (NaN where missing).
    texts : dict of str to tuple of str
        Each entry exactly as printed (``""`` where missing), for showing it verbatim.
    """

    P_kp: np.ndarray
    e: np.ndarray
    speed: np.ndarray
    values: dict[str, np.ndarray]
    half_units: dict[str, np.ndarray]
    texts: dict[str, tuple[str, ...]]

    def __len__(self) -> int:
        """Return the number of rows."""
        return int(self.P_kp.size)

    def row(self, i: int) -> dict[str, float]:
        """Return the load case of row ``i`` as ``{"P": kp, "e": m, "speed": m/s}``."""
        return {"P": float(self.P_kp[i]), "e": float(self.e[i]), "speed": float(self.speed[i])}

    def present(self, column: str) -> np.ndarray:
        """Boolean mask of the entries of ``column`` that are printed (legible)."""
        return np.isfinite(self.values[column])

    def with_values(self, column: str, values: np.ndarray) -> PrintedTable:
        """Return a copy with one column replaced.

        The half-units are kept; the replaced column's texts become the new values'
        ``repr``, as they were not printed.
        """
        new = dict(self.values)
        new[column] = np.asarray(values, dtype=float)
        texts = dict(self.texts)
        texts[column] = tuple(repr(float(v)) if np.isfinite(v) else "" for v in new[column])
        return PrintedTable(self.P_kp, self.e, self.speed, new, dict(self.half_units), texts)


def parse_table(text: str, source: str = "table") -> PrintedTable:
    """Parse a CSV table in the format of ``ftvib/data/table1.csv`` (``#`` lines are comments).

    Raises
    ------
    InputError
        If a column is missing or a number cannot be read.
    """
    lines = [ln for ln in text.splitlines() if ln.strip() and not ln.lstrip().startswith("#")]
    reader = csv.DictReader(io.StringIO("\n".join(lines)))
    needed = ["P_kp", "e_m", "speed_m_s", *_CSV_COLUMNS.values()]
    missing = [c for c in needed if c not in (reader.fieldnames or [])]
    if missing:
        raise InputError(source, f"missing column(s) {', '.join(missing)}")
    P, e, speed = [], [], []
    values: dict[str, list[float]] = {c: [] for c in COLUMNS}
    halves: dict[str, list[float]] = {c: [] for c in COLUMNS}
    texts: dict[str, list[str]] = {c: [] for c in COLUMNS}
    for number, rec in enumerate(reader, start=1):
        try:
            P.append(float(rec["P_kp"]))
            e.append(float(rec["e_m"]))
            speed.append(float(rec["speed_m_s"]))
            for col, key in _CSV_COLUMNS.items():
                cell = (rec[key] or "").strip()
                values[col].append(float(cell) if cell else float("nan"))
                halves[col].append(_half_unit(cell) if cell else float("nan"))
                texts[col].append(cell)
        except ValueError as exc:
            raise InputError(source, f"row {number}: {exc}") from None
    return PrintedTable(
        P_kp=np.array(P),
        e=np.array(e),
        speed=np.array(speed),
        values={c: np.array(v) for c, v in values.items()},
        half_units={c: np.array(h) for c, h in halves.items()},
        texts={c: tuple(t) for c, t in texts.items()},
    )


def load_table1() -> PrintedTable:
    """Return the paper's Table 1 as printed (package data, read with :mod:`importlib.resources`)."""
    text = resources.files("ftvib").joinpath(TABLE1_RESOURCE).read_text(encoding="utf-8")
    return parse_table(text, source="ftvib/data/table1.csv")
