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
# # Coupled modes come in pairs: what the shear-centre offset does
#
# **Learning goal.** After this notebook you can explain why a monosymmetric open section
# has its lateral and torsional modes coupled, why each half-wave number `n` gives exactly
# two coupled frequencies, and why - by Rayleigh's principle - coupling pushes the lower
# one below both uncoupled frequencies and the upper one above both.
#
# The beam is the paper's 50 m bridge (Michaltsos, Sarantithou & Sophianopoulos,
# J. Sound Vib. 280 (2005), Sec. 3.1).  With sine modes `v = Z sin(n pi x/l)`,
# `theta = Psi sin(n pi x/l)` Eq. (11) is a quadratic in `omega^2` for each `n`: two
# roots, the *lateral* and the *torsional* branch.

# %%
import ftvib

paper = ftvib.paper_beam()
result = ftvib.frequencies(paper, count=6, digits=12)
result

# %%
figure = result.plot()
# %% [markdown]
# ## Switching the coupling off
#
# The coupling term is the shear-centre offset `zM` (the distance from the centroid S to
# the shear centre M).  With `zM = 0` the lateral and torsional motions separate:
# `omega_lat^2 = E Jz (n pi/l)^4 / m` and
# `omega_tor^2 = (E CM (n pi/l)^4 + G Jd (n pi/l)^2) / ThetaM`.
# We build the same beam with the offset removed, through the keyword API (the same
# validation as an input file) - everything else as printed, `CM` held fixed.

# %%
KEYS = {
    "span": "50 m",
    "E": "2.1e10 kp/m^2",
    "G": "8.1e9 kp/m^2",
    "Jy": "0.277 m^4",
    "Jz": "1.654 m^4",
    "Jd": "6e-5 m^4",
    "CM": "0.88 m^6",
    "zM": "1.376 m",
    "m": "2512 kp*s^2/m^2",
    "ThetaM": "1476.6 kp*s^2",
}


def first_pair(zM: str) -> tuple[float, float]:
    """The two coupled frequencies of n = 1 (rad/s) for the offset ``zM``."""
    beam = ftvib.beam(**{**KEYS, "zM": zM})
    modes = ftvib.frequencies(beam, count=6, digits=12).coupled
    lateral = next(c.omega for c in modes if c.n == 1 and c.branch == "lateral")
    torsional = next(c.omega for c in modes if c.n == 1 and c.branch == "torsional")
    return lateral, torsional


uncoupled = first_pair("0 m")
coupled = first_pair("1.376 m")
print(f"zM = 0:        lateral {uncoupled[0]:.4f}, torsional {uncoupled[1]:.4f} rad/s")
print(f"zM = 1.376 m:  lateral {coupled[0]:.4f}, torsional {coupled[1]:.4f} rad/s")

# %% [markdown]
# ## Rayleigh's principle on screen
#
# In the paper's model the coupling sits in the stiffness only: the strain energy holds
# `E Jz (v'' + zM theta'')^2`, the kinetic energy `m v_t^2 + ThetaM theta_t^2` has no cross
# term (`v` is the centroid's deflection, `ThetaM` the polar inertia about S).  For one `n`
# there are two degrees of freedom, and Rayleigh's quotient
# `omega^2 = (strain energy) / (kinetic energy)` of *any* trial shape lies between the two
# coupled `omega^2`.  Three trial shapes, with `k = n pi / l`:
#
# * pure lateral motion (`theta = 0`): `E Jz k^4 / m`, the uncoupled lateral value;
# * rotation about the shear centre (M at rest, `v = -zM theta`): the `Jz` term vanishes,
#   the centroid moves, `(E CM k^4 + G Jd k^2) / (ThetaM + m zM^2)`: *below* the uncoupled
#   torsional value;
# * rotation about the centroid (`v = 0`): `(E (CM + zM^2 Jz) k^4 + G Jd k^2) / ThetaM`:
#   *above* it.

# %%
import math

b = ftvib.beam(**KEYS)
k = math.pi / b.span
trial = {
    "pure lateral": b.E * b.Jz * k**4 / b.m,
    "rotation about M": (b.E * b.CM * k**4 + b.G * b.Jd * k**2) / (b.ThetaM + b.m * b.zM**2),
    "rotation about S": (b.E * b.CS * k**4 + b.G * b.Jd * k**2) / b.ThetaM,
}
for name, omega2 in trial.items():
    print(f"{name:>17}: omega = {math.sqrt(omega2):8.4f} rad/s")
print(f"coupled pair:      {coupled[0]:.4f} and {coupled[1]:.4f} rad/s")

# %% [markdown]
# Every quotient lies between the coupled pair: the lower coupled frequency is below both
# uncoupled ones, the upper above both, and the offset widens the pair.  Sweep it:

# %%
import matplotlib.pyplot as plt

offsets = [0.0, 0.25, 0.5, 0.75, 1.0, 1.376, 1.75]
pairs = [first_pair(f"{z} m") for z in offsets]
fig, ax = plt.subplots(layout="constrained")
ax.plot(offsets, [p[0] for p in pairs], "o-", label="lower (lateral) branch, n = 1")
ax.plot(offsets, [p[1] for p in pairs], "^-", label="upper (torsional) branch, n = 1")
ax.axhline(uncoupled[0], ls=":", color="0.5")
ax.axhline(uncoupled[1], ls=":", color="0.5")
ax.set_xlabel("shear-centre offset zM [m]")
ax.set_ylabel("omega [rad/s]")
ax.legend()
# %% [markdown]
# ## Watching the pair
#
# The two modes of `n = 1` at midspan, animated by `ftvib.animate_mode`: the section moves
# as a rigid body, its centroid S by `v`, turning by `theta`, so that M moves by
# `v + zM theta`.  Both modes shift *and* turn at once: that is the coupling.  C marks the
# point of the symmetry axis that does not move sideways, at height `-Z/Psi` above S.
# Try `ftvib.animate_mode(ftvib.beam(**{**KEYS, "zM": "0 m"}))`: the torsional mode then
# turns about S and the lateral one does not turn at all.

# %%
from IPython.display import Image

Image(data=ftvib.animate_mode(paper).data)

# %% [markdown]
# ## Exercises
#
# 1. Is the lower coupled frequency of the paper's bridge (`zM = 1.376 m`) below the
#    uncoupled lateral frequency?  Store `True` or `False` in `answer_1`.
# 2. The coupled pair is the root pair of one quadratic, so the *sum of the squares*
#    `omega_1^2 + omega_2^2` is the quadratic's trace.  Does it change with `zM` when `CM`
#    is held fixed?  Compute it for `zM = 0` and `zM = 1.376 m` and store the ratio
#    (coupled over uncoupled) in `answer_2`.  Which term of the strain energy makes it
#    grow?
#
# (The teacher's answers are filled in; a hidden cell below checks them.)

# %%
answer_1 = coupled[0] < uncoupled[0]
answer_2 = (coupled[0] ** 2 + coupled[1] ** 2) / (uncoupled[0] ** 2 + uncoupled[1] ** 2)
answer_1, answer_2

# %% tags=["remove-cell"]
# Hidden check.  1: the lower coupled frequency is below both uncoupled ones, the upper
# above both, and Rayleigh's quotient of every trial shape lies between them.  2: the trace
# of Eq. (11)'s quadratic in omega^2 is the sum of the diagonal quotients (pure lateral and
# rotation about S), so the ratio follows from the inputs alone (relative tolerance 1e-9:
# the frequencies are computed to 12 digits, their squares summed in double precision).
assert answer_1 is True
assert coupled[0] < min(uncoupled) and coupled[1] > max(uncoupled)
assert all(coupled[0] ** 2 < q < coupled[1] ** 2 for q in trial.values())


def about_s(zM: float) -> float:
    return (b.E * (b.CM + zM**2 * b.Jz) * k**4 + b.G * b.Jd * k**2) / b.ThetaM


lateral = trial["pure lateral"]
expected = (lateral + about_s(b.zM)) / (lateral + about_s(0.0))
assert math.isclose(answer_2, expected, rel_tol=1e-9), (answer_2, expected)
