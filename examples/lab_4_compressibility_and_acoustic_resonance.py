# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Lab 4 - Compressibility and acoustic resonance
#
# *rotor_ss teaching lab. Run it as a script (`python examples/lab_4_compressibility_and_acoustic_resonance.py`)
# or open it as a notebook with jupytext. Figures go to `$ROTOR_SS_OUTPUT` (default `./lab_output`).*
#
# Reference: docs/theory.md section 7 ((C1)-(C26)); the thesis report's conclusions name compressibility as
# the next step; its Chapter 3 ((3-27)-(3-35)) and Appendix B ((B4)-(B8)) are used unchanged.
#
# **Goals.** See what a subsonic Mach number does to the airloads of an oscillating blade and of a
# cascade; meet the acoustic modes of a blade row and their resonances, where a mode is exactly cut off
# and the loads have a square-root cusp; learn why a transient (lag) fit cannot cross such a cusp and how
# to get an accurate StateSpace model anyway; find the flutter speed at a constant Mach number and along a
# rotor's operating line M = u_bar omega_0 b / a.
#
# **The physics.** In subsonic flow a disturbance travels upstream at a - U and downstream at a + U. Around a
# single airfoil this delays the airloads (Possio's airfoil; at M = 0 Theodorsen's). In a row of blades
# spaced s apart, the pressure field is a sum of acoustic modes m with the phase sigma_m = beta + 2 pi m per
# blade along the cascade. A mode either decays away from the row (cut off) or radiates sound to infinity
# (cut on, carrying energy away). The switch happens at the resonance (C16)
#
# k_res = (sigma_m / (2 M s_c)) (-M sin xi + sqrt(1 - M^2 cos^2 xi)),
#
# where the mode runs parallel to the row and the coefficients A(k) have a cusp A - A(k_res) ~ sqrt|k - k_res|.

# %%
import os
import pathlib
import sys
import warnings

import matplotlib

if "ipykernel" not in sys.modules:          # a script: draw into files only
    matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import rotor_ss as rs
from rotor_ss import plot

OUT = pathlib.Path(os.environ.get("ROTOR_SS_OUTPUT", "lab_output"))
OUT.mkdir(parents=True, exist_ok=True)
DEG = np.pi / 180
N, NU = 9, 86.2


def show(figure, name):
    """Save a figure into OUT; display it in a notebook."""
    plot.show(figure, OUT / name)


# %% [markdown]
# ## 1. One airfoil: Theodorsen, Possio and the piston limit
#
# `rs.IsolatedAirfoil(mach=M)` is Possio's airfoil. At k = 0 compressibility is Prandtl-Glauert: every load
# grows by 1 / sqrt(1 - M^2) (C12). At high frequency each face of the plate acts as a piston pushing the
# air at the speed of sound, and the plunge lift tends to 2 pi A_A = -4 i k / M (h up, lift up) - the
# unsteady loads no longer grow like k^2 (apparent mass) but like k.

# %%
k = np.array([0.0, 0.5, 5.0, 20.0])
for mach in (0.0, 0.5, 0.8):
    A = rs.IsolatedAirfoil(mach=mach).coefficients(k, axis=0.5)
    pg = rs.IsolatedAirfoil().coefficients(0.0, axis=0.5)[0, 1] / np.sqrt(1 - mach ** 2)
    piston = "" if mach == 0 else (f", 2 pi A_A / (-4 i k / M) at k = 20: "
                                   f"{(2 * np.pi * A[-1, 0, 0] / (-4j * 20 / mach)).real:.3f}")
    print(f"M = {mach:3.1f}: A_B(k = 0) = {A[0, 0, 1].real:.4f} (Prandtl-Glauert {pg.real:.4f}){piston}")

# %% [markdown]
# ## 2. The thesis's cascade at M = 0.5: modes, resonances, the cusp
#
# The row of the thesis (s/c = 1, stagger 45 deg, midchord) at M = 0.5. `acoustic_resonances(beta, k_max)`
# lists where a mode of the wave beta is cut off; `cut_on_modes(k, beta)` which modes radiate. For the nine
# blades' waves beta_r = 2 pi r / N (negative: backward waves):

# %%
sub = rs.SubsonicCascade(gap_chord=1.0, stagger_deg=45.0, mach=0.5)
for r in range(-4, 5):
    b = 2 * np.pi * r / N
    print(f"beta = {np.rad2deg(b):+5.0f} deg: resonances k = {np.round(sub.acoustic_resonances(b, 2.0), 4)}")
k40 = sub.acoustic_resonances(40 * DEG, 1.0)[0]
print(f"40 deg wave: mode m = 0 resonates at k = {k40:.4f}; cut-on modes at k = 0.40: "
      f"{sub.cut_on_modes(0.40, 40 * DEG).tolist()}, at k = 0.41: {sub.cut_on_modes(0.41, 40 * DEG).tolist()}")

# %% [markdown]
# The coefficient the torsion flutter of the thesis depends on, A_D about midchord, for the 40 deg wave:
# incompressible (Whitehead, smooth) and at M = 0.5 (a cusp at k = 0.406). The table is refined onto the
# resonance (`TabulatedAero.from_model`), as a plot of measured or computed data should be.

# %%
kk = np.linspace(0.05, 1.0, 60)
with warnings.catch_warnings():
    warnings.simplefilter("ignore", rs.AcousticResonanceWarning)     # we sample the cusp on purpose
    table = rs.TabulatedAero.from_model(sub, kk, np.array([30 * DEG, 40 * DEG]), axis=0.5)
A05 = table.coefficients(table.k, 40 * DEG, axis=0.5)[:, 1, 1]
A00 = rs.WhiteheadCascade(1.0, 45.0).coefficients(table.k, 40 * DEG, axis=0.5)[:, 1, 1]
fig, ax = plt.subplots(1, 2, figsize=(10, 4))
for a, part, name in ((ax[0], np.real, "Re A_D"), (ax[1], np.imag, "Im A_D")):
    a.plot(table.k, part(A00), label="M = 0 (Whitehead)")
    a.plot(table.k, part(A05), label="M = 0.5")
    a.axvline(k40, color="0.5", ls=":", label="resonance (C16)")
    a.set_xlabel("k")
    a.set_ylabel(f"{name}, 40 deg wave, midchord")
    a.legend(fontsize=8)
show(fig, "lab4_cusp.png")

# %% [markdown]
# ## 3. The standard picture: aerodynamic damping against interblade phase angle
#
# A tuned rotor without structural damping flutters in the wave whose aerodynamic damping zeta_A = -Im A_D /
# (nu k^2) (B8) is negative. At one reduced frequency and several Mach numbers, with the two phase angles
# where that k is a resonance (C21) marked: between them one mode is cut on.

# %%
pd = rs.damping_against_phase(sub, [0.0, 0.5, 0.7], 0.3, inertia_ratio=NU, axis=0.5)
show(pd.plot(), "lab4_damping_against_phase.png")
for m, marks, z in zip(pd.mach, pd.resonant_beta, pd.zeta):
    print(f"M = {m:3.1f}: resonant beta at k = 0.3: {np.round(np.rad2deg(marks), 1)} deg; "
          f"least damped wave zeta_A = {z.min():+.4f}")

# %% [markdown]
# ## 4. A transient fit across a cusp, and how to avoid it
#
# A lag model P(s) = B2 s^2 + B1 s + B0 + sum G_l s / (s + g_l) is smooth on the imaginary axis s = ik; a
# square-root branch point sits on it at s = i k_res. Fitted over the thesis's range 0 <= k <= 1 the 40 deg
# pair (whose -40 deg wave resonates at 0.900 too) is off by O(1), and more lags do not help (C22).
# `fit_transient` says so (an `AcousticResonanceWarning` naming the resonance and the error). `rs.fit_near`
# fits a window about the frequency that matters that keeps 25 % from every cusp (C23).

# %%
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    broad = rs.fit_transient(sub, [40 * DEG], axis=0.5, method="least-squares", lags=3, n_k=21)
print(f"fit over 0 <= k <= 1: max error {broad.max_error:.2f}; crosses "
      + "; ".join(f"{c['beta_deg']:+.0f} deg at k = {c['k']:.4f}" for c in broad.info["resonances"]))
print("fit_transient warned:", any(issubclass(w.category, rs.AcousticResonanceWarning) for w in caught))
window = rs.fit_near(sub, [40 * DEG], 0.3, axis=0.5)
print(f"window fit on k = [{window.k_range[0]:.3f}, {window.k_range[1]:.3f}]: max error {window.max_error:.1e}")
kw = np.linspace(0.05, 1.0, 96)
with warnings.catch_warnings():
    warnings.simplefilter("ignore", rs.AcousticResonanceWarning)
    exact = sub.coefficients(kw, 40 * DEG, axis=0.5)[:, 1, 1]
fig, ax = plt.subplots(figsize=(6.5, 4))
ax.plot(kw, exact.imag, "k", label="exact, M = 0.5")
ax.plot(kw, broad.approximate(kw, warn=False)[0][0, :, 1, 1].imag, "--", label="3 lags on 0..1")
kin = np.linspace(*window.k_range, 50)
ax.plot(kin, window.approximate(kin)[0][0, :, 1, 1].imag, lw=3, alpha=0.6, label="3 lags on the window")
ax.axvline(k40, color="0.5", ls=":")
ax.set_xlabel("k")
ax.set_ylabel("Im A_D, 40 deg wave")
ax.legend(fontsize=8)
show(fig, "lab4_fits.png")

# %% [markdown]
# ## 5. The thesis's rotor at M = 0.5, by two routes
#
# *Frequency domain*: with the exact coefficients the harmonic blade equations at k = gamma / u_bar must be
# singular ((B4), the k method); no fit is involved. *State space*: the nine blades with a 3-lag fit on the
# resonance-free window about that frequency, as a `control.StateSpace`; flutter where a pole crosses the
# imaginary axis (3-35). They must agree.

# %%
tuned = rs.Rotor(N, NU, elastic_axis=0.5)         # the rotor owns its elastic axis (midchord)
fd = rs.mach_flutter(tuned, sub, 0.5, k_range=(0.15, 0.6), n_k=24)
ss = rs.mach_flutter(tuned, sub, 0.5, method="state-space", seed=fd)
print(f"M = 0.5: frequency domain u_bar = {fd.u_bar:.4f} ({fd.interblade_phase_deg:.0f} deg, k = {fd.k:.4f}), "
      f"state space u_bar = {ss.u_bar:.4f} (fit error {ss.fit_error:.1e} on k = [{ss.fit.k_range[0]:.3f}, "
      f"{ss.fit.k_range[1]:.3f}])")
print(f"the flutter frequency lies {fd.resonance_side} the resonance {fd.resonance.describe()}")
sys_ss = rs.cascade_ss(tuned, ss.fit, u_bar=fd.u_bar)
print(f"the StateSpace model at the flutter point: {sys_ss.nstates} states, largest Re p = "
      f"{sys_ss.poles().real.max():+.1e}")

# %% [markdown]
# ### Bubbles next to the resonances
#
# Right at a resonance the damping of a wave can change sign in a band of a fraction of a per cent in k.
# Without structural damping that is a narrow unstable *bubble*: the rotor restabilizes a little faster.
# The frequency-domain route closes its k grid in on every resonance to find them
# (`rs.resonance_refined_grid`); with k up to 1.5 it finds one of the 120 deg wave at u_bar = 0.821 (try
# it: `rs.mach_flutter(tuned, sub, 0.5, k_range=(0.1, 1.5))`, and look at `.bubbles` and
# `.persistent_u_bar`). Its aerodynamic damping is tiny:

# %%
k120 = sub.acoustic_resonances(120 * DEG, 2.0)[0]
offsets = np.array([-1e-3, -1e-4, -1e-5, 1e-5, 1e-4])
with warnings.catch_warnings():
    warnings.simplefilter("ignore", rs.AcousticResonanceWarning)
    z120 = rs.aerodynamic_damping(sub, k120 * (1 + offsets), 120 * DEG, inertia_ratio=NU, axis=0.5)
for d, z in zip(offsets, z120):
    print(f"120 deg wave at k = k_res (1 {d:+.0e}): zeta_A = {z:+.2e}")
print("a structural damping ratio of 1e-4 outweighs the most negative of these")

# %% [markdown]
# ## 6. Flutter along the operating line
#
# A rotor at a given speed of sound a and blade frequency omega_0 cannot change U without changing M:
# M = u_bar omega_0 b / a (C24). Here a three-bladed version of the row (its one forward wave, 120 deg,
# flutters) with omega_0 b / a = 0.11: the line reaches M = 0.5 near u_bar = 4.5. The exact route scans the
# line with the k method at each Mach number and solves the crossing of the onset curve (C25); the search
# starts at u_bar = 4 (M = 0.44), where the line is still stable, to keep the lab short.

# %%
three = rs.Rotor(3, NU, elastic_axis=0.5)
line = rs.operating_line_flutter(three, sub, 0.11, u_bar_range=(4.0, 5.0), n_scan=2, xtol=1e-4,
                                 k_range=(0.12, 0.4), n_k=16)
m_const = [rs.mach_flutter(three, sub, m, k_range=(0.12, 0.4), n_k=16) for m in (0.0, 0.5)]
print(f"operating line omega_0 b / a = 0.11: flutter at u_bar = {line.u_bar:.4f}, M = {line.mach:.4f} "
      f"({line.interblade_phase_deg:.0f} deg); at constant M = 0: {m_const[0].u_bar:.4f}, M = 0.5: "
      f"{m_const[1].u_bar:.4f}")
fig, ax = plt.subplots(figsize=(6, 4))
ax.plot([0.0, 0.5], [r.u_bar for r in m_const], "o-", label="u_f(M), constant Mach number")
uu = np.linspace(2.0, 6.0, 3)
ax.plot(uu * 0.11, uu, "--", label="operating line M = 0.11 u_bar")
ax.plot([line.mach], [line.u_bar], "r*", ms=12, label="matched point")
ax.set_xlabel("Mach number M")
ax.set_ylabel("u_bar")
ax.legend(fontsize=8)
show(fig, "lab4_operating_line.png")

# %% [markdown]
# ## Exercises
#
# 1. Run `rs.mach_sweep({"tuned": tuned, "alternate": rs.Rotor.alternate_mistuned(9, NU, 1.05,
#    elastic_axis=0.5)}, sub, [0.0, 0.3, 0.5, 0.6])` and draw it (`.plot()`). The tuned rotor shows narrow
#    unstable bubbles next to resonances (`result.bubbles`). How negative is zeta_A there? Add
#    `damping_ratio=5e-4` to the rotor: what is left? What does 5 % mistuning do to them, and why?
# 2. Fit the 40 deg pair on windows with margins 0.05, 0.1 and 0.2 from the cusp (`rs.fit_near(...,
#    margin=...)`) and 2, 3, 4 lags. Reproduce the table (C23). Why can no number of lags cross the cusp?
# 3. Try the StateSpace route on the operating line (`method="state-space"`): a fit per Mach number. How
#    close is it to the exact route, and how long does it take?
# 4. With `rs.resonant_phase_angles(sub, k)` find, for k = 0.3, the range of beta in which a mode radiates.
#    How does it widen with Mach number, and which waves of a nine-bladed rotor does it reach at M = 0.7?
# 5. Prandtl-Glauert at k = 0: check that the cascade's quasi-steady loads at M = 0.6 equal those of an
#    incompressible cascade with s' sin xi' = s sin xi, s' cos xi' = sqrt(1 - M^2) s cos xi, divided by
#    sqrt(1 - M^2) (docs/theory.md (C20)).
