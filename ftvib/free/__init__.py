"""Free vibration: natural frequencies and modes (the paper's Eqs. 7-15).

* :mod:`~ftvib.free.sine_modes`: the closed form with sine modes, Eqs. (7), (11), (14);
* :mod:`~ftvib.free.closed_form`: its guarded double-precision evaluation;
* :mod:`~ftvib.free.frequencies`: frequency tables in mpmath (closed form or determinant);
* :mod:`~ftvib.free.determinant`: the 8x8 determinant of Eqs. (12)-(13), its roots and modes;
* :mod:`~ftvib.free.orthogonality`: Eq. (15);
* :mod:`~ftvib.free.parametric`: the parametric study of Sec. 3.1 (Fig. 3).

Imports the model and the generated kernels.
"""
