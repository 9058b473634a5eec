"""The determinant route to the coupled frequencies and modes: Eqs. (9)-(14) solved as written.

* :mod:`~ftvib.free.determinant.matrix`: the 8x8 boundary-condition matrix of Eqs. (12)-(13)
  at a trial omega, scaled, and its real normalised determinant;
* :mod:`~ftvib.free.determinant.roots`: its roots in omega, found by a double-precision scan
  and refined and certified in mpmath, with the completeness check;
* :mod:`~ftvib.free.determinant.modes`: the null vector of the matrix at a root as a mode
  shape (Eqs. 8, 13, 14) and the test that accepts a root as an eigenvalue.

Imports :mod:`ftvib.free` (closed form, sine modes), :mod:`ftvib.model` and the kernels.
"""
