# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # From Vlasov's energy to the equations of motion, step by step
#
# **Learning goal.** After this notebook you can derive the equations of motion of a
# thin-walled monosymmetric beam from its energy: write Vlasov's energy densities, take the
# first variation (Euler-Lagrange in the span, boundary terms at the ends), read the
# natural boundary conditions of each kind of support off the boundary terms, eliminate the
# lateral deflection to reach the eighth-order equation (9) and its characteristic
# polynomial (11), and see why sine modes solve the fork-supported beam, giving Eq. (7) and
# the frequency quadratic of the coupled modes.
#
# Every object below is the one ftvib derives and evaluates (`ftvib.equations()`,
# `ftvib.boundary_terms()`): nothing is typed twice.  You do one step by hand in SymPy and
# check it against the library.  Equation numbers are those of Michaltsos, Sarantithou &
# Sophianopoulos, J. Sound Vib. 280 (2005) 479-494.

# %%
import sympy as sp
from IPython.display import Math, display
from sympy.calculus.euler import euler_equations

import ftvib
from ftvib.derivation import symbols as s  # the paper's symbols, defined once

derived = ftvib.equations().derived  # the derivation's SymPy objects, one field each
w, v, theta, x, t = s.w, s.v, s.theta, s.x, s.t


def show(lhs: str, expr: object) -> None:
    """Display ``lhs = expr`` as LaTeX."""
    display(Math(f"{lhs} = {sp.latex(expr)}"))


# %% [markdown]
# ## 1. The energy densities
#
# `w` is the vertical deflection, `v` the lateral deflection of the centroid S and `theta`
# the rotation.  The shear centre M sits `z_M` below S, so it moves laterally by
# `v + z_M theta`: that is where the coupling enters.  Strain energy `U` (bending about
# both axes, warping, Saint-Venant torsion), kinetic energy `T` (translation of S, rotary
# inertia `Theta_M` about S) and the work density `W` of the eccentric moving load, per
# unit length:

# %%
show(r"\mathcal{U}", derived.U)
show(r"\mathcal{T}", derived.T)
show(r"\mathcal{W}", derived.W)

# %% [markdown]
# Hamilton's principle makes the action `int int (T - U + W) dx dt` stationary.  The
# density varied by the library:

# %%
terms = ftvib.boundary_terms()
L = terms.lagrangian
show(r"\mathcal{L}", L)
assert sp.expand(L - (derived.T - derived.U + derived.W)) == 0

# %% [markdown]
# ## 2. The first variation: Euler-Lagrange in the span
#
# For a density in `q, q_t, q_x, q_xx`, integrating `delta int L` by parts gives
# `int EL(q) delta q` plus end terms, with
# `EL(q) = L_q - d/dt L_{q_t} - d/dx L_{q_x} + d^2/dx^2 L_{q_xx}`.  SymPy's
# `euler_equations` applies it to each field:

# %%
euler = euler_equations(L, [w, v, theta], [x, t])
for eq in euler:
    display(eq)

# %% [markdown]
# Changing the sign (stiffness and inertia on the left, the load on the right) gives
# Eq. (16); with `P = 0` it is Eq. (5a-c).  The library's equations of motion:

# %%
for label, eq in zip(("16a", "16b", "16c"), derived.eom16, strict=True):
    display(Math(f"{sp.latex(eq)} \\tag{{{label}}}"))
for mine, library in zip(euler, derived.eom16, strict=True):
    assert sp.simplify((mine.rhs - mine.lhs) - (library.lhs - library.rhs)) == 0

# %% [markdown]
# ### Your turn: one Euler-Lagrange equation by hand
#
# Write `EL(v)` yourself from the formula above with `sp.diff` (differentiate `L` with
# respect to the derivative objects `v_t = sp.Derivative(v, t)` and
# `v_xx = sp.Derivative(v, (x, 2))`) and compare it with the library's Eq. (16b).  (The
# teacher's version is filled in.)

# %%
v_t, v_x, v_xx = sp.Derivative(v, t), sp.Derivative(v, x), sp.Derivative(v, (x, 2))
by_hand = (
    sp.diff(L, v)
    - sp.diff(sp.diff(L, v_t), t)
    - sp.diff(sp.diff(L, v_x), x)
    + sp.diff(sp.diff(L, v_xx), x, 2)
)
library_16b = derived.eom16[1].lhs - derived.eom16[1].rhs
print("EL(v) + (16b) simplifies to", sp.simplify(by_hand + library_16b))

# %% [markdown]
# ## 3. The boundary terms and the natural conditions
#
# The same integration by parts leaves, at each end, one *generalised force* `F_d` per end
# displacement `d` in `w, w', v, v', theta, theta'`: the action's end term is
# `-[sum F_d delta d]` at `x = 0` and `x = l`.  They are Vlasov's shear forces, bending
# moments, torque and bimoment, referred to the centroid S (so the lateral ones appear with
# the lever arm `z_M` in the torsional ones):

# %%
terms

# %%
for pair in terms.pairs:
    name = pair.displacement.replace("theta", r"\vartheta")
    show(f"F_{{{name}}}", pair.force)

# %% [markdown]
# A support decides, for each pair, which factor vanishes: the displacement (*kinematic*,
# imposed) or its force (*natural*, what the variation then demands).  The independent
# conditions at one end, per kind of support:

# %%
for kind in terms.kinds:
    conditions = terms.independent(kind)
    display(
        Math(rf"\text{{{kind}}}:\quad " + r",\ ".join(f"{sp.latex(c)} = 0" for c in conditions))
    )

# %% [markdown]
# On the paper's *fork* the natural conditions say that the bending moments and the
# bimoment vanish.  Solving them for the second derivatives gives Eq. (12),
# `w'' = v'' = theta'' = 0` (as long as `C_M != 0`):

# %%
second = [sp.Derivative(f, (x, 2)) for f in (w, v, theta)]
jet = sp.symbols("w2 v2 theta2")
natural = [c.subs(dict(zip(second, jet, strict=True))) for c in terms.conditions("fork")]
natural = [c for c in natural if c.free_symbols & set(jet)]
sp.solve(natural, jet, dict=True)

# %% [markdown]
# ## 4. Separating time and eliminating `v`: Eqs. (8)-(11)
#
# For harmonic motion `v = vbar(x) cos(omega t)`, `theta = thetabar(x) cos(omega t)`, the
# combination (5c) - `z_M` (5b) has no `vbar''''`, so `vbar` follows from `thetabar`
# (Eq. 8); put back into (5b) it gives one eighth-order equation in `thetabar` (Eq. 9),
# with the coefficients (10):

# %%
show(r"\bar v", derived.v8)
show("(9)", derived.eq9)
for name, coeff in zip(
    ("alpha", "beta", "gamma", "delta", "epsilon"), derived.coeffs10, strict=True
):
    show(f"\\{name}", coeff)

# %% [markdown]
# A constant-coefficient equation is solved by `thetabar = exp(rho x)`; dividing by the
# exponential leaves the characteristic polynomial (11), of degree 8 in `rho` (only even
# powers: the roots come in pairs `+-rho`):

# %%
rho = s.rho
ansatz = derived.eq9.subs(s.thb, sp.exp(rho * x)).doit() / sp.exp(rho * x)
assert sp.simplify(ansatz - derived.charpoly11) == 0
show("(11)", derived.charpoly11)

# %% [markdown]
# ## 5. Sine modes on forks: Eq. (7) and the frequency quadratic
#
# Every even derivative of `sin(k x)`, `k = n pi / l`, vanishes at `x = 0` and `x = l`, so
# `sin(k x)` meets all the fork conditions of Eq. (12) at once.  `rho = i k` in Eq. (11)
# leaves a quadratic in `omega^2` for each `n`, whose two roots are the lateral and the
# torsional coupled frequency.  For `w` the same substitution in (5a) gives Eq. (7):

# %%
show(r"\omega_{kn}^2", derived.omega_k2)
W2 = sp.Symbol("W2", positive=True)  # omega^2
quadratic = sum(c * W2 ** (2 - i) for i, c in enumerate(derived.freq_quadratic))
at_ik = sp.expand(derived.charpoly11.subs(rho, sp.I * s.k).subs(s.omega, sp.sqrt(W2)))
assert sp.expand(at_ik + quadratic) == 0  # the same quadratic (sign: leading coefficient > 0)
show("0", quadratic)

# %% [markdown]
# The numbers: the paper's bridge in the derived expressions, against `ftvib.frequencies`
# (which evaluates kernels generated from the same expressions, in mpmath):

# %%
beam = ftvib.paper_beam()
values = {sym: getattr(beam, name) for sym, name in zip(s.BEAM_SYMBOLS, s.BEAM_NAMES, strict=True)}
k1 = sp.pi / s.l
roots = sp.Poly(quadratic.subs(s.k, k1).subs(values), W2).nroots()
table = ftvib.frequencies(beam, count=2, digits=15)
print("Eq. (7), n = 1:", float(sp.sqrt(derived.omega_k2.subs(s.n, 1).subs(values))), "rad/s")
print("coupled pair, n = 1:", [float(sp.sqrt(r)) for r in roots], "rad/s")
table

# %% [markdown]
# ## Exercises
#
# 1. The energies with `v = a sin(k x)`, `theta = b sin(k x)` integrated over the span give
#    a stiffness matrix `K_n` and a mass matrix `M_n` (`derived.K_n`, `derived.M_n`).
#    Show that `det(K_n - omega^2 M_n)` is the frequency quadratic times a constant, and
#    store that constant (a SymPy expression) in `answer_1`.
# 2. Which support kinds have one independent end condition fewer when `C_M = 0`?  Use
#    `ftvib.boundary_terms(zero=["CM"])` and store the set of kind names in `answer_2`.
# 3. Evaluate Eq. (7) for `n = 2` at the paper's bridge and store `omega_k2` in rad/s (a
#    float) in `answer_3`.
#
# (The teacher's answers are filled in; a hidden cell below checks them.)

# %%
K, M = derived.K_n, derived.M_n
answer_1 = sp.factor(sp.expand((K - W2 * M).det()) / sp.expand(quadratic))
degenerate = ftvib.boundary_terms(zero=["CM"])
answer_2 = {
    kind for kind in terms.kinds if len(degenerate.independent(kind)) < len(terms.independent(kind))
}
answer_3 = float(sp.sqrt(derived.omega_k2.subs(s.n, 2).subs(values)))
answer_1, answer_2, answer_3

# %% tags=["remove-cell"]
# Hidden check.  1: det(K - W M) = (l/2)^2 [(E Jz k^4 - m W)(k^2 (E CS k^2 + G Jd) -
# ThetaM W) - (E Jz zM k^4)^2], whose W-polynomial is the quadratic: the constant is l^2/4.
# 2: with C_M = 0 the bimoment about S is z_M times the lateral moment, so the two natural
# conditions coincide wherever both are natural: on the fork and the free end (the clamped
# end and the fork with warping fixed impose theta' instead).  3: against the vertical
# table of ftvib.frequencies (mpmath, 15 digits): relative 1e-12 covers the float rounding.
import math

assert sp.simplify(answer_1 - s.l**2 / 4) == 0, answer_1
assert answer_2 == {"fork", "free"}, answer_2
reference = ftvib.frequencies(beam, count=2, digits=15).vertical[1]
assert reference.n == 2
assert math.isclose(answer_3, reference.omega, rel_tol=1e-12), (answer_3, reference.omega)
assert sp.simplify(by_hand + library_16b) == 0
