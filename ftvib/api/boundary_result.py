"""The notebook API's boundary terms: the end forces of the energy and the support conditions.

:class:`BoundaryTerms` holds what :mod:`ftvib.derivation.boundary_terms` derives from the
Lagrangian density of :mod:`ftvib.derivation.energy`: the six end displacements with their
conjugate generalised forces (the boundary terms of the first variation), and per support
kind (:data:`ftvib.derivation.cases.SUPPORT_KINDS`) which pairs are kinematic and which are
natural.  Displayed as LaTeX and as an HTML table.  No equation is implemented here.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from ftvib.api import tables


@dataclass(frozen=True)
class ConjugateForce:
    """One end displacement and the generalised force conjugate to it.

    Attributes
    ----------
    displacement : str
        ``w``, ``w'``, ``v``, ``v'``, ``theta`` or ``theta'``.
    force_name : str
        What the force is (Vlasov's shear force, moment, torque, bimoment about S).
    force : sympy.Expr
        The force in the fields and their ``x``-derivatives.
    latex : str
        ``force`` in LaTeX (SymPy's printer).
    """

    displacement: str
    force_name: str
    force: Any
    latex: str


@dataclass(frozen=True)
class BoundaryTerms:
    """The boundary terms of Vlasov's energy and the end conditions of each support kind.

    Attributes
    ----------
    lagrangian : sympy.Expr
        The Lagrangian density ``T - U + W`` varied (:mod:`ftvib.derivation.energy`).
    pairs : tuple of ConjugateForce
        The six conjugate pairs: the action's boundary term is ``-[sum F_d delta d]_0^l``.
    kinds : mapping of str to tuple of str
        Support kind -> its kinematic end displacements; every other pair is natural
        (its force vanishes at the end).
    zero : tuple of str
        Section parameters set to zero in the energy before the variation (``CM``, ``Jd``,
        ``zM``): a degenerate section; empty for the paper's model.
    """

    lagrangian: Any
    pairs: tuple[ConjugateForce, ...]
    kinds: Mapping[str, tuple[str, ...]]
    zero: tuple[str, ...] = field(default=())

    def conditions(self, kind: str) -> tuple[Any, ...]:
        """Return the six conditions (each ``= 0``) of one end with a support of ``kind``.

        Parameters
        ----------
        kind : str
            A support kind (a key of :attr:`kinds`).

        Returns
        -------
        tuple of sympy.Expr
            Per pair, the displacement (kinematic) or its force (natural), in the order of
            :attr:`pairs` (:func:`ftvib.derivation.boundary_terms.end_conditions`).
        """
        from ftvib.derivation.boundary_terms import end_conditions

        return end_conditions(kind, _symbols(self.zero))

    def independent(self, kind: str) -> tuple[Any, ...]:
        """Return the independent conditions of :meth:`conditions`, in the same order.

        Parameters
        ----------
        kind : str
            A support kind.

        Returns
        -------
        tuple of sympy.Expr
            Without the conditions that vanish identically or repeat earlier ones
            (:func:`ftvib.derivation.boundary_terms.independent_end_conditions`).
        """
        from ftvib.derivation.boundary_terms import independent_end_conditions

        return independent_end_conditions(kind, _symbols(self.zero))

    def to_dict(self) -> dict[str, Any]:
        """Return the pairs and the kinds as plain data (SymPy text and LaTeX).

        Returns
        -------
        dict
            ``{"zero": [...], "pairs": [{displacement, force_name, force, latex}, ...],
            "kinds": {kind: {"kinematic": [...], "natural": [...]}}}``.
        """
        return {
            "zero": list(self.zero),
            "pairs": [
                {
                    "displacement": p.displacement,
                    "force_name": p.force_name,
                    "force": str(p.force),
                    "latex": p.latex,
                }
                for p in self.pairs
            ],
            "kinds": {
                kind: {
                    "kinematic": list(fixed),
                    "natural": [p.displacement for p in self.pairs if p.displacement not in fixed],
                }
                for kind, fixed in self.kinds.items()
            },
        }

    def _repr_latex_(self) -> str:
        """Return the six generalised end forces as display LaTeX."""
        rows = " \\\\ ".join(f"F_{{{_tex_name(p.displacement)}}} &= {p.latex}" for p in self.pairs)
        return f"$$ \\begin{{aligned}} {rows} \\end{{aligned}} $$"

    def _repr_html_(self) -> str:
        """Return the pairs and, per support kind, which condition each end gets, as HTML."""
        kinds = list(self.kinds)
        rows = [
            (
                p.displacement,
                p.force_name,
                p.latex,
                *(
                    f"{p.displacement} = 0" if p.displacement in self.kinds[k] else "force = 0"
                    for k in kinds
                ),
            )
            for p in self.pairs
        ]
        zero = f" with {', '.join(self.zero)} = 0" if self.zero else ""
        caption = (
            f"Boundary terms of the first variation of Vlasov's energy{zero}: end "
            "displacement, conjugate force, and the condition of each support kind"
        )
        return tables.block(tables.table(caption, ["displacement", "force", "LaTeX", *kinds], rows))


def _tex_name(displacement: str) -> str:
    r"""Return ``theta'`` as ``\vartheta'`` for a LaTeX subscript."""
    return displacement.replace("theta", "\\vartheta")


def _symbols(zero: tuple[str, ...]) -> tuple[Any, ...]:
    """Return the SymPy symbols of the Beam field names in ``zero``."""
    from ftvib.derivation import symbols

    return tuple(getattr(symbols, name) for name in zero)
