"""The paper's symbols, defined once for every derivation module.

Names follow the paper (Sec. 2): ``E, G`` moduli; ``Jy, Jz`` principal second moments of
area (``Jy`` for the vertical deflection ``w``, ``Jz`` for the lateral deflection ``v``);
``Jd`` Saint-Venant torsion constant; ``CM`` warping constant about the shear centre M;
``zM`` the distance between centroid S and shear centre M; ``m`` mass per unit length;
``ThetaM`` polar mass moment of inertia per unit length; ``l`` the span.

One deliberate renaming: the paper uses ``v`` both for the lateral deflection and for the
load's speed.  Here the speed is ``c`` and ``v`` is only the deflection.
"""

from __future__ import annotations

import sympy as sp

x, t, tau = sp.symbols("x t tau", real=True)
l = sp.Symbol("l", positive=True)  # span (the paper's script l)
E, G = sp.symbols("E G", positive=True)
Jy, Jz, Jd = sp.symbols("J_y J_z J_d", positive=True)
CM = sp.Symbol("C_M", positive=True)
CS = sp.Symbol("C_S", positive=True)  # warping constant about the centroid S
zM = sp.Symbol("z_M", real=True)
m = sp.Symbol("m", positive=True)
ThetaM = sp.Symbol("Theta_M", positive=True)

P = sp.Symbol("P", real=True)  # the moving load's magnitude (the paper's P_z)
e = sp.Symbol("e", real=True)  # its eccentricity
c = sp.Symbol("c", positive=True)  # its speed (the paper's v)

omega = sp.Symbol("omega", positive=True)  # a circular frequency (omega_k or omega_sigma)
Omega = sp.Symbol("Omega", positive=True)  # circular frequency of the load, n pi c / l
rho = sp.Symbol("rho")  # a root of the characteristic polynomial (11)
n = sp.Symbol("n", positive=True, integer=True)  # mode number
k = sp.Symbol("k", positive=True)  # wavenumber n pi / l

#: Displacement fields (paper Fig. 1): vertical w, lateral v of S, rotation theta.
w = sp.Function("w")(x, t)
v = sp.Function("v")(x, t)
theta = sp.Function("vartheta")(x, t)

#: Shape functions of the free vibration, Eq. (6): w-bar, v-bar, theta-bar.
wb = sp.Function("wbar")(x)
vb = sp.Function("vbar")(x)
thb = sp.Function("varthetabar")(x)

#: Modal amplitudes, Eq. (17).
T_n = sp.Function("T_n")(t)
Phi_n = sp.Function("Phi_n")(t)

#: The eight characteristic roots rho_1..rho_8 and the coefficients k_1..k_8 of Eq. (13).
rhos = sp.symbols("rho_1:9")
ks = sp.symbols("k_1:9")

#: The beam's parameters in the order every generated kernel takes them.
BEAM_SYMBOLS = (l, E, G, Jy, Jz, Jd, CM, zM, m, ThetaM)
#: Their names in :class:`ftvib.model.beam.Beam` (``span`` for ``l``).
BEAM_NAMES = ("span", "E", "G", "Jy", "Jz", "Jd", "CM", "zM", "m", "ThetaM")

#: Data of the optional energy terms of :mod:`ftvib.derivation.terms` (``[model]`` input):
#: ``zG`` the height of the mass centre G above S (along the axis of ``zM``), ``N`` a
#: constant axial force through S (tension positive), ``A`` the area of the section,
#: ``varrho`` the density of its material (not ``rho``, the characteristic root).
zG = sp.Symbol("z_G", real=True)
N = sp.Symbol("N", real=True)
A = sp.Symbol("A", positive=True)
varrho = sp.Symbol("varrho", positive=True)
#: The data of the optional terms in the order every model kernel takes them after the beam's
#: (the packed ``beam_model`` argument of :mod:`ftvib.codegen.specs`), and their names in
#: :meth:`ftvib.model.terms.ModelTerms.args`.
MODEL_SYMBOLS = (zG, N, A, varrho)
MODEL_NAMES = ("zG", "N", "A", "varrho")
