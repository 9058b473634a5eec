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
# # A load crossing the span: resonance, cancellation and the free phase
#
# **Learning goal.** After this notebook you can say what sets the dynamic amplification of
# a bridge under one moving load (the speed parameter `alpha = c / c_cr`, with the critical
# speed `c_cr = omega_1 l / pi` at which the load crosses in half a period), why a resonance
# needs `n pi c / l = omega_n`, and why at some speeds the bridge is left *at rest* when the
# load has gone: the cancellation speeds.
#
# The beam is the paper's bridge (Michaltsos, Sarantithou & Sophianopoulos, J. Sound Vib.
# 280 (2005)); the response is the paper's modal solution, Eqs. (17)-(19).

# %%
import math

import matplotlib.pyplot as plt
import numpy as np

import ftvib

beam = ftvib.paper_beam()
omega_1 = ftvib.frequencies(beam, count=1, digits=15).vertical[0].omega
period = 2 * math.pi / omega_1
c_cr = omega_1 * beam.span / math.pi
print(f"omega_1 = {omega_1:.4f} rad/s, T_1 = {period:.4f} s, c_cr = {c_cr:.2f} m/s")

# %% [markdown]
# ## One passage and the free phase
#
# A load of 50 000 kp at 2 m eccentricity and 25 m/s (Table 1's worst case), followed by
# 2 s of free vibration after it left the span:

# %%
worst = ftvib.response(beam, load="50000 kp", eccentricity="2 m", speed="25 m/s", after_exit="2 s")
worst.plot()
worst

# %% [markdown]
# The same passage animated by `ftvib.animate_passage`: the midspan section (its motion
# magnified by the factor printed above it), the three histories traced beside it, the
# load's position on the strip below.  After the load has left, the section keeps swinging
# sideways and twisting in the coupled modes.

# %%
from IPython.display import Image

passage = ftvib.animate_passage(
    beam, load="50000 kp", eccentricity="2 m", speed="25 m/s", after_exit="2 s"
)
Image(data=passage.data)

# %% [markdown]
# ## Amplification against speed
#
# The speed sweep gives the largest response over the passage divided by the static
# response to the same load at its worst position.  The dotted lines are the resonant
# speeds `c = omega_n l / (n pi)`: there the load's passage excites mode `n` at its own
# frequency.

# %%
sweep = ftvib.speed_sweep(
    beam,
    load="50000 kp",
    eccentricity="2 m",
    from_speed="5 m/s",
    to_speed=f"{1.5 * c_cr:.6g} m/s",
    steps=120,
    modes=4,
)
sweep.plot()
sweep

# %% [markdown]
# ## Cancellation: the bridge left at rest
#
# Keep only the first vertical mode (`modes=1`, no eccentricity) and measure the amplitude
# of the free vibration after the load has gone, for speeds around `c_cr / 3`:


# %%
def free_amplitude(alpha: float) -> float:
    """Largest |w| at midspan in two periods of free vibration after exit, mode 1 only."""
    r = ftvib.response(
        beam,
        load="50000 kp",
        eccentricity="0 m",
        speed=f"{float(alpha) * c_cr!r} m/s",
        modes=1,
        after_exit=f"{2 * period!r} s",
    ).response
    return float(np.abs(r.w[r.phase == "free"]).max())


alphas = np.linspace(0.15, 0.6, 46)
amplitudes = np.array([free_amplitude(a) for a in alphas])
fig, ax = plt.subplots(layout="constrained")
ax.plot(alphas, 1e3 * amplitudes, "o-", ms=3)
ax.set_xlabel("speed parameter alpha = c / c_cr")
ax.set_ylabel("free vibration amplitude of w after exit [mm]")
for k in (1, 2):
    ax.axvline(1 / (2 * k + 1), ls=":", color="0.5")

# %% [markdown]
# The amplitude drops to zero at `alpha = 1/3` and `1/5`.  The passage time is then
# `l / c = pi / (alpha omega_1) = 3 T_1 / 2` (and `5 T_1 / 2`): the free vibration started
# by the load's entry and the one started by its exit are in opposite phase and cancel.
#
# ## Exercises
#
# 1. From the grid above, find the speed (m/s) with the smallest free amplitude near
#    `alpha = 1/3`; store it in `answer_1`.
# 2. Express the passage time at that speed in periods `T_1`; store it in `answer_2`.
#
# (The teacher's answers are filled in; a hidden cell below checks them.)

# %%
near = np.abs(alphas - 1 / 3) < 0.1
best = alphas[near][np.argmin(amplitudes[near])]
answer_1 = best * c_cr
answer_2 = beam.span / answer_1 / period
answer_1, answer_2

# %% tags=["remove-cell"]
# Hidden check: the cancellation speed c_cr / 3 to the grid's resolution (0.01 in alpha),
# a passage of 3/2 periods, and a free amplitude there below 1e-9 of the largest on the
# grid (it is zero in exact arithmetic).
assert abs(answer_1 - c_cr / 3) <= 0.006 * c_cr
assert abs(answer_2 - 1.5) <= 0.03
assert free_amplitude(1 / 3) < 1e-9 * amplitudes.max()
