"""Exact free vibration on any end supports and spans, with a certified count of the roots.

* :mod:`~ftvib.free.supports.member`: a member's exact dynamic stiffness from the derived
  state-space form (``derivation.member``) and the boundary terms of the energy;
* :mod:`~ftvib.free.supports.count`: the assembled dynamic stiffness of the beam and the
  Wittrick-Williams count of the natural frequencies below a trial frequency;
* :mod:`~ftvib.free.supports.roots`: the k-th natural frequency, isolated by the count and
  refined in double precision or in mpmath;
* :mod:`~ftvib.free.supports.modes`: the exact mode shapes from the null vectors, with unit
  modal mass in the derived mass operator, and their orthogonality matrices.

Imports :mod:`ftvib.model` and the generated kernels; it sits beside the closed form in
:mod:`ftvib.free` because it is the same free-vibration problem on other supports.
"""
