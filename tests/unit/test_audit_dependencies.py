"""Unit tests of the dependency analysis (:mod:`ftvib.audit.dependencies`).

Coverage: the symbolic lists from the derivation (w has no e, Jz, CM, G, Jd, zM, ThetaM;
v and theta have everything but Jy), and the numerical check on a synthetic model whose
dependencies are known by construction.
"""

from __future__ import annotations

import numpy as np

from ftvib.audit.cases import LoadCases
from ftvib.audit.dependencies import numeric_dependencies, symbolic_dependencies
from ftvib.model.beam import Beam, paper_beam


def test_symbolic_dependencies_from_derivation() -> None:
    deps, sources = symbolic_dependencies()
    assert deps["w"] == ["span", "E", "Jy", "m", "P", "speed"]
    coupled = ["span", "E", "G", "Jz", "Jd", "CM", "zM", "m", "ThetaM", "P", "e", "speed"]
    assert deps["v"] == coupled
    assert deps["theta"] == coupled
    assert sources["w"]["P"] == ["amp_vertical"]
    assert sources["theta"]["e"] == ["amp_coupled"]


def synthetic(beam: Beam, cases: LoadCases) -> dict[str, np.ndarray]:
    """w depends on P, speed, E, Jy; v on e, P, Jz; theta on e, P, G (by construction)."""
    return {
        "w": cases.P * cases.speed / (beam.E * beam.Jy),
        "v": cases.e * cases.P / beam.Jz,
        "theta": cases.e * cases.P / beam.G,
    }


def test_numeric_dependencies_find_what_the_model_uses() -> None:
    cases = LoadCases(np.array([1.0, 2.0]), np.array([1.0, 2.0]), np.array([10.0, 20.0]))
    deps, change = numeric_dependencies(synthetic, paper_beam(), cases)
    assert deps == {"w": ["E", "Jy", "P", "speed"], "v": ["Jz", "P", "e"], "theta": ["G", "P", "e"]}
    assert change["w"]["Jz"] == 0.0
