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
# # Auditing a paper: a transposed entry, a misprinted input and two unstated ones
#
# **Learning goal.** After this notebook you can audit a published table of results before
# you trust it or blame your own code: check the table against *itself* with the laws the
# theory guarantees (here linearity in the load), in interval arithmetic on the printed
# digits so that rounding is never mistaken for an error; find which inputs each column
# depends on; and fit one input at a time to see which single change explains a column —
# which is how a one-digit misprint in the printed inputs shows itself.  You also see what
# inputs the paper does not state (`E`, `G`) can and cannot be blamed for.
#
# The paper is Michaltsos, Sarantithou & Sophianopoulos, J. Sound Vib. 280 (2005) 479-494;
# Table 1 gives the maximum midspan deflections `w`, `v` and rotation `theta` of the 50 m
# bridge for 18 load cases.  Everything below is computed by `ftvib.paper_audit()`, the
# same audit as `ftvib audit` (its `to_dict()` is `ftvib audit --json`).

# %%
import math

import ftvib

audit = ftvib.paper_audit()  # about 15 s: five steps, one of them dozens of fits
report = audit.report
table = report.table
print(f"{len(table)} rows; columns w [m], v [m], theta [rad]")
for i in range(len(table)):
    row = table.row(i)
    texts = "  ".join(f"{c}={table.texts[c][i] or '(illegible)':>9}" for c in ("w", "v", "theta"))
    print(f"P={row['P']:>6g} kp  e={row['e']:g} m  {row['speed']:>3g} m/s   {texts}")

# %% [markdown]
# ## 1. The table against itself
#
# Eqs. (19a-b) make every modal amplitude proportional to `P` (for `w`) or to `e P` (for
# `v` and `theta`); nothing else in the response depends on the load.  So at one speed
# `w / P`, `v / (e P)` and `theta / (e P)` are the same for every row.  A printed
# `0.00025` stands for any value in `[0.000245, 0.000255]`: each entry gives an *interval*
# of the ratio, and two entries agree when their intervals overlap.
#
# ### Your turn: the four `theta` entries at 25 m/s
#
# Compute the interval of `theta / (e P)` for each of them (half a unit of the last printed
# digit either side) and see which one does not overlap the others.  (The teacher's version
# is filled in.)

# %%
rows = [i for i in range(len(table)) if table.speed[i] == 25 and table.texts["theta"][i]]
intervals = {}
for i in rows:
    text = table.texts["theta"][i]
    decimals = len(text.split(".")[1])
    half = 0.5 * 10.0**-decimals
    scale = table.e[i] * table.P_kp[i]
    intervals[i] = ((float(text) - half) / scale, (float(text) + half) / scale)
    print(
        f"e={table.e[i]:g} m, P={table.P_kp[i]:>6g} kp: theta/(eP) in "
        f"[{intervals[i][0]:.5e}, {intervals[i][1]:.5e}]"
    )

# %% [markdown]
# Three intervals overlap, the fourth (P = 50 000 kp, e = 2 m, printed 0.01560) lies
# apart.  The audit checks all 50 such relations of the table and blames an entry by
# majority; it also notices that the value the others imply has the *same digits*:

# %%
for violation in report.consistency.violations:
    print(violation.note)
for missing in report.consistency.missing:
    print(missing.note)

# %% [markdown]
# A transposition `0.01650 -> 0.01560` is a typesetting slip, found without computing a
# single response: the table contradicts itself.  The blamed entry is left out of every fit
# below, so that it cannot pull the fits towards a transcription error.
#
# ## 2. Which inputs each column depends on
#
# From the free symbols of the derived expressions (and confirmed by perturbing each input):
# `w` depends only on the span, `E`, `Jy` and `m`, so nothing about the cross-section's
# torsion can explain an error in `w`.

# %%
audit.to_dict()["dependencies"]

# %% [markdown]
# ## 3. The computation against the table, and single-input fits
#
# The dots are this project's result at the printed inputs, over the printed value; the
# crosses are the same with the one change the audit ends up making (below); the ring marks
# the entry step 1 blamed.  `v` and `theta` agree to 2-3 %, but the computed `w` is about
# 20 % below the printed one everywhere: too uniform to be noise, too large to be rounding.

# %%
figure = audit.plot()  # shown inline once (a figure as the last value would show twice)

# %% [markdown]
# Fit each column against each input it depends on, one at a time, the others at their
# printed values; an input *explains* a column when the residual drops to what the printed
# digits' rounding alone would leave.  For `w`:

# %%
for fit in report.fits:
    if fit.column == "w":
        status = "explains" if fit.explains else "does not explain"
        print(
            f"{fit.parameter:>5}: {fit.printed:.4g} -> {fit.fitted:.4g} (x{fit.ratio:.4f}), "
            f"rms {fit.rms_before:.2%} -> {fit.rms_after:.2%}: {status}"
        )

# %% [markdown]
# `E` and `Jy` fit equally well: `w` depends on them only through the product `E Jy`.
# They are told apart by the *other* columns: `v` and `theta` depend on `E` but not on `Jy`,
# and `E` at the fitted value spoils them.  So `Jy` is the one input that explains `w` and
# leaves everything else as it was — and a numeral one digit away from the printed `0.277`,
# namely `0.227`, gives the fitted value to within its uncertainty:

# %%
verdict = next(v for v in report.fit_verdicts if v.column == "w")
print(verdict.text)

# %% [markdown]
# ## 4. The unstated inputs
#
# The paper prints neither `E` nor `G`; ftvib assumes the usual steel values (marked
# `ASSUMPTION` in the input file).  Could they be the problem?  The fits answer: `E`
# explains `w` only by spoiling `v` and `theta`; `G` enters `v` and `theta` only as
# `G Jd` (a fit of `G` is indistinguishable from one of `Jd`) and brings them to their
# rounding level only at 3-4 times the steel value, where `zM`, `CM` or the span do it
# with changes of 1-2 %.  No single input stands out for `v` or `theta`, so the audit
# changes none of them, and the assumed moduli stay.  An assumption is acceptable when no
# column asks for it to change *and* spares the others:

# %%
beam = ftvib.paper_beam()
kp_per_m2 = 9.80665
print(f"assumed E = {beam.E / kp_per_m2:.3g} kp/m^2, G = {beam.G / kp_per_m2:.3g} kp/m^2")
for fit in report.fits:
    if fit.assumed:
        print(
            f"{fit.column:>5} {fit.parameter}: x{fit.ratio:.3f}, "
            f"rms {fit.rms_before:.2%} -> {fit.rms_after:.2%}"
        )

# %% [markdown]
# ## 5. The whole audit
#
# The claims of Sec. 3.1, 3.2 and the Conclusions with verdicts, and Table 1 under other
# readings of the text, are the last two parts; the result shows them all as tables:

# %%
audit

# %% [markdown]
# ## Exercises
#
# 1. For a static load at midspan `w = P l^3 / (48 E Jy)`.  By what factor does `w` grow
#    when `Jy` goes from the printed 0.277 to 0.227 m^4?  Store it in `answer_1` and
#    compare it with the ratio the fit of `w` against `Jy` found.
# 2. The `theta` entry at P = 50 000 kp, e = 2 m, 10 m/s is illegible in the source.  From
#    the one legible `theta` entry at 10 m/s and the linearity in `e P`, what should it be?
#    Store the value (rad) in `answer_2`.
# 3. Which input(s) explain the `w` column *and* leave the other columns as they are?
#    Store the list of names in `answer_3`.
#
# (The teacher's answers are filled in; a hidden cell below checks them.)

# %%
answer_1 = 0.277 / 0.227
ten = [i for i in range(len(table)) if table.speed[i] == 10 and table.texts["theta"][i]]
(known,) = ten
answer_2 = float(table.texts["theta"][known]) * (2 * 50000) / (table.e[known] * table.P_kp[known])
answer_3 = [fit.parameter for fit in verdict.consistent]
answer_1, answer_2, answer_3

# %% tags=["remove-cell"]
# Hidden check.  1: w is proportional to 1/Jy, so the factor is 0.277/0.227; the fit of w
# against Jy (relative least squares on Table 1) found the reciprocal ratio, equal to it
# within the fit's uncertainty (+-0.00045 m^4 on 0.2269, about 0.2 %).  2: the audit's value
# for the missing entry (midpoint of its rounding interval; the interval's half-width, one
# part in 3000, bounds the difference).  3: the audit's verdict on the w column.  And the
# by-hand intervals: exactly one of the four at 25 m/s overlaps none of the others.
(w_jy,) = [f for f in report.fits if f.column == "w" and f.parameter == "Jy"]
assert math.isclose(answer_1, 1 / w_jy.ratio, rel_tol=2 * w_jy.uncertainty / w_jy.fitted)
(gap,) = report.consistency.missing
assert gap.implied_range is not None
assert gap.implied_range[0] <= answer_2 <= gap.implied_range[1], (answer_2, gap.implied_range)
assert answer_3 == ["Jy"], answer_3


def overlaps(a: tuple[float, float], b: tuple[float, float]) -> bool:
    return a[0] <= b[1] and b[0] <= a[1]


apart = [i for i in rows if not any(overlaps(intervals[i], intervals[j]) for j in rows if j != i)]
(blamed,) = [v for v in report.consistency.violations if v.decided]
assert apart == [blamed.row] and blamed.column == "theta"
assert "transposed" in blamed.note
assert audit.to_dict()["consistency"][0]["implied"] == blamed.implied
