"""Open thin-walled sections as straight plates: validation and normalisation of the geometry.

A section is a set of straight plates, each the rectangle of thickness ``t`` around the
centre-line segment from ``a`` to ``b`` (coordinates ``(y, z)`` in m: ``y`` lateral, ``z``
vertical and **upward**, as in a drawing).  :func:`normalise` checks what the thin-walled
open-section theory of :mod:`ftvib.crosssection.plates` needs and returns the plates split
at every junction:

* every plate has a positive length and thickness;
* plates meet only at end points (an end point on the inside of another plate, a
  T-junction, splits that plate there; crossing plates and overlapping collinear plates
  are refused);
* the plates form one connected tree (an *open* section: no closed cell);
* the section is symmetric about a vertical axis (the paper's monosymmetric section,
  Sec. 2.1): the mirror image of every plate about the vertical line through the centroid
  is a plate of the same thickness.

No equation of the paper is implemented here: the normalised plates are the input from
which :mod:`ftvib.crosssection.plates` computes ``Jy, Jz, Jd, CM, zM`` (coefficients of the
paper's Eqs. 4a-c and 5a-c) and :mod:`ftvib.crosssection.mass` ``m`` and ``ThetaM``
(Eqs. 5a-c); the monosymmetry check is the paper's assumption behind ``zM`` being the only
offset between S and M (Eqs. 2-3).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ftvib.model.errors import InputError

#: Largest number of plates of one section.
MAX_PLATES = 200

#: Relative tolerance (of the section's size) for coincident points and the symmetry check.
REL_TOL = 1e-9

#: Range of a section's size (largest extent) in m, and the thinnest plate relative to it:
#: outside it the sixth powers of ``CM`` or the cubes of ``Jd`` under- or overflow.
SIZE_RANGE = (1e-4, 1e4)
MIN_RELATIVE_THICKNESS = 1e-7

Point = tuple[float, float]


@dataclass(frozen=True)
class Plate:
    """A straight plate: centre line from ``a`` to ``b`` (``(y, z)`` in m), thickness ``t`` (m)."""

    a: Point
    b: Point
    t: float

    @property
    def length(self) -> float:
        """Length of the centre line in m."""
        return math.hypot(self.b[0] - self.a[0], self.b[1] - self.a[1])

    def mirrored(self, axis_y: float) -> Plate:
        """Return the mirror image about the vertical line ``y = axis_y``."""
        return Plate(
            (2 * axis_y - self.a[0], self.a[1]), (2 * axis_y - self.b[0], self.b[1]), self.t
        )


def _size(plates: list[Plate]) -> float:
    ys = [p[0] for pl in plates for p in (pl.a, pl.b)]
    zs = [p[1] for pl in plates for p in (pl.a, pl.b)]
    return max(max(ys) - min(ys), max(zs) - min(zs), max(pl.t for pl in plates))


def check_plates(plates: list[Plate], field: str = "section.plate") -> None:
    """Refuse an empty list, too many plates, non-finite values, zero lengths or thicknesses."""
    if not plates:
        raise InputError(field, "a section needs at least one plate")
    if len(plates) > MAX_PLATES:
        raise InputError(field, f"{len(plates)} plates; at most {MAX_PLATES} are allowed")
    for i, pl in enumerate(plates, 1):
        values = (*pl.a, *pl.b, pl.t)
        if not all(math.isfinite(v) for v in values):
            raise InputError(f"{field}[{i}]", "coordinates and thickness must be finite")
        if pl.t <= 0:
            raise InputError(f"{field}[{i}].t", "must be positive")
    size = _size(plates)
    if not SIZE_RANGE[0] <= size <= SIZE_RANGE[1]:
        raise InputError(
            field,
            f"the section's size {size:.3g} m is outside {SIZE_RANGE[0]:g} to {SIZE_RANGE[1]:g} m",
        )
    for i, pl in enumerate(plates, 1):
        if pl.t < MIN_RELATIVE_THICKNESS * size:
            raise InputError(
                f"{field}[{i}].t",
                f"is too thin (below {MIN_RELATIVE_THICKNESS:g} of the section's size)",
            )
        if pl.length <= REL_TOL * size:
            raise InputError(f"{field}[{i}]", "has zero length (its two ends coincide)")


def _param_on(pl: Plate, p: Point, tol: float) -> float | None:
    """Parameter ``s`` in (0, 1) of ``p`` on the inside of ``pl``, or None if not on it."""
    dy, dz = pl.b[0] - pl.a[0], pl.b[1] - pl.a[1]
    L2 = dy * dy + dz * dz
    s = ((p[0] - pl.a[0]) * dy + (p[1] - pl.a[1]) * dz) / L2
    dist = abs((p[0] - pl.a[0]) * dz - (p[1] - pl.a[1]) * dy) / math.sqrt(L2)
    end_tol = tol / math.sqrt(L2)
    if dist <= tol and end_tol < s < 1 - end_tol:
        return s
    return None


def _split(plates: list[Plate], points: list[Point], tol: float) -> list[Plate]:
    """Split every plate at each of ``points`` that lies on its inside."""
    out = []
    for pl in plates:
        cuts = sorted({s for p in points if (s := _param_on(pl, p, tol)) is not None})
        ends = [0.0, *cuts, 1.0]
        pts = [(pl.a[0] + s * (pl.b[0] - pl.a[0]), pl.a[1] + s * (pl.b[1] - pl.a[1])) for s in ends]
        out += [Plate(pts[k], pts[k + 1], pl.t) for k in range(len(pts) - 1)]
    return out


def _crosses(p: Plate, q: Plate, tol: float) -> bool:
    """Whether the insides of two segments intersect at one point."""

    def orient(a: Point, b: Point, c: Point) -> float:
        return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])

    d1, d2 = orient(p.a, p.b, q.a), orient(p.a, p.b, q.b)
    d3, d4 = orient(q.a, q.b, p.a), orient(q.a, q.b, p.b)
    eps = tol * max(p.length, q.length)
    return d1 * d2 < 0 and d3 * d4 < 0 and min(abs(d) for d in (d1, d2, d3, d4)) > eps


class _Nodes:
    """Coincident end points merged into numbered nodes (within a tolerance)."""

    def __init__(self, tol: float) -> None:
        self.tol = tol
        self.points: list[Point] = []

    def index(self, p: Point) -> int:
        for k, q in enumerate(self.points):
            if math.hypot(p[0] - q[0], p[1] - q[1]) <= self.tol:
                return k
        self.points.append(p)
        return len(self.points) - 1


def normalise(plates: list[Plate], field: str = "section.plate") -> list[Plate]:
    """Check an open monosymmetric section and return its plates split at every junction.

    The end points of the returned plates are snapped to shared nodes, so that plates that
    meet have bit-identical end points.

    Raises
    ------
    InputError
        Naming ``field`` (and the plate number, from 1) for every violation listed in the
        module docstring.
    """
    check_plates(plates, field)
    tol = REL_TOL * _size(plates)
    for i, p in enumerate(plates):
        for j in range(i + 1, len(plates)):
            if _crosses(p, plates[j], tol):
                raise InputError(
                    field,
                    f"plates {i + 1} and {j + 1} cross; give their junction as an end point "
                    "of both",
                )
    ends = [e for pl in plates for e in (pl.a, pl.b)]
    split = _split(plates, ends, tol)
    # Symmetry axis: the vertical line through the centroid of the centre-line area.
    area = sum(pl.length * pl.t for pl in split)
    axis = sum(pl.length * pl.t * (pl.a[0] + pl.b[0]) / 2 for pl in split) / area
    mirrored_ends = [(2 * axis - e[0], e[1]) for e in ends]
    split = _split(split, mirrored_ends, tol)
    nodes = _Nodes(tol)
    edges: dict[tuple[int, int], Plate] = {}
    for pl in split:
        ia, ib = nodes.index(pl.a), nodes.index(pl.b)
        key = (min(ia, ib), max(ia, ib))
        if key in edges:
            raise InputError(field, "two plates overlap (the same centre line is given twice)")
        edges[key] = Plate(nodes.points[ia], nodes.points[ib], pl.t)
    _check_tree(len(nodes.points), list(edges), field)
    out = list(edges.values())
    _check_symmetric(out, axis, tol, field)
    return out


def _check_tree(n_nodes: int, edges: list[tuple[int, int]], field: str) -> None:
    parent = list(range(n_nodes))

    def find(k: int) -> int:
        while parent[k] != k:
            parent[k] = parent[parent[k]]
            k = parent[k]
        return k

    for a, b in edges:
        ra, rb = find(a), find(b)
        if ra == rb:
            raise InputError(
                field,
                "the plates form a closed cell; only open sections are covered (the "
                "thin-walled open-section theory does not apply to closed cells)",
            )
        parent[ra] = rb
    if len({find(k) for k in range(n_nodes)}) > 1:
        raise InputError(field, "the plates are not all connected; a section must be one piece")


def _check_symmetric(plates: list[Plate], axis: float, tol: float, field: str) -> None:
    def key(pl: Plate) -> tuple[Point, Point]:
        a, b = sorted((pl.a, pl.b))
        return a, b

    def same(p: Plate, q: Plate) -> bool:
        (a1, b1), (a2, b2) = key(p), key(q)
        close = all(
            math.hypot(u[0] - w[0], u[1] - w[1]) <= 10 * tol for u, w in ((a1, a2), (b1, b2))
        )
        return close and abs(p.t - q.t) <= REL_TOL * max(p.t, q.t)

    for pl in plates:
        image = pl.mirrored(axis)
        if not any(same(image, q) for q in plates):
            raise InputError(
                field,
                f"the section is not symmetric about a vertical axis (the plate from "
                f"{_pt(pl.a)} to {_pt(pl.b)} has no mirror image about y = {axis:.6g} m); "
                "the paper's theory (Eqs. 1-5) needs a section monosymmetric about z",
            )


def _pt(p: Point) -> str:
    return f"({p[0]:.6g}, {p[1]:.6g}) m"
