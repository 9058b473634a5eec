"""``ftvib.boundary_terms()``: the boundary terms of Vlasov's energy in the notebook API.

Coverage:

* the six pairs are :func:`ftvib.derivation.boundary_terms.conjugate_pairs` of the energy,
  in the order of the end displacements; each support kind splits them into kinematic and
  natural, disjoint and complete (``clamped``: all kinematic, ``free``: all natural);
* limits (Vlasov 1961, *Thin-walled elastic beams*, Ch. 1): with ``z_M = 0`` the force
  conjugate to ``theta'`` is ``E C_M theta''`` (minus the bimoment) and the torque
  ``G J_d theta' - E C_M theta'''``; with ``C_M = 0`` a fork has one independent condition
  fewer (the bimoment about S is ``z_M`` times the lateral moment);
* ``_repr_latex_`` holds six aligned rows; ``_repr_html_`` is one well-formed element;
  a bad ``zero`` raises an ``InputError`` naming ``zero``.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import pytest
import sympy as sp

import ftvib
from ftvib.derivation import boundary_terms as terms
from ftvib.derivation.symbols import CM, E, G, Jd, theta, x
from ftvib.model.errors import InputError

DISPLACEMENTS = ("w", "w'", "v", "v'", "theta", "theta'")


def test_pairs_are_the_derivation_and_kinds_split_them() -> None:
    b = ftvib.boundary_terms()
    assert tuple(p.displacement for p in b.pairs) == DISPLACEMENTS
    for mine, derived in zip(b.pairs, terms.conjugate_pairs(), strict=True):
        assert sp.expand(mine.force - derived.force) == 0
    data = b.to_dict()
    for kind, split in data["kinds"].items():
        assert set(split["kinematic"]).isdisjoint(split["natural"]), kind
        assert sorted(split["kinematic"] + split["natural"]) == sorted(DISPLACEMENTS), kind
    assert data["kinds"]["clamped"]["natural"] == []
    assert data["kinds"]["free"]["kinematic"] == []
    assert data["kinds"]["fork"]["kinematic"] == ["w", "v", "theta"]
    forces = {p.displacement: p.force for p in b.pairs}
    assert b.conditions("free") == tuple(forces[d] for d in DISPLACEMENTS)
    assert len(b.independent("clamped")) == 6


def test_vlasov_limits() -> None:
    forces = {p.displacement: p.force for p in ftvib.boundary_terms(zero=["zM"]).pairs}
    bimoment = E * CM * sp.diff(theta, x, 2)
    torque = G * Jd * sp.diff(theta, x) - E * CM * sp.diff(theta, x, 3)
    assert sp.expand(forces["theta'"] - bimoment) == 0
    assert sp.expand(forces["theta"] - torque) == 0
    assert len(ftvib.boundary_terms().independent("fork")) == 6
    assert len(ftvib.boundary_terms(zero=["CM"]).independent("fork")) == 5


def test_display() -> None:
    b = ftvib.boundary_terms()
    latex = b._repr_latex_()
    assert latex.startswith("$$") and latex.count("&=") == 6
    root = ET.fromstring(b._repr_html_())
    assert root.tag == "div" and len(root.findall(".//tbody/tr")) == 6


@pytest.mark.parametrize("zero", [["Jz"], ["CM", "Jd"]])
def test_bad_zero(zero: list[str]) -> None:
    with pytest.raises(InputError) as exc:
        ftvib.boundary_terms(zero=zero)
    assert exc.value.field == "zero"
