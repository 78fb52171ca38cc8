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
# # Lab 1 - From Theodorsen to cascade aerodynamics
#
# *rotor_ss teaching lab. Run it as a script (`python examples/lab_1_theodorsen_to_cascade.py`) or open it
# as a notebook with jupytext. Figures go to `$ROTOR_SS_OUTPUT` (default `./lab_output`).*
#
# References: the thesis report *Flutter and forced response of mistuned rotors using standing wave
# analysis* (equation numbers (2-xx) are its Chapter 2) and Dugundji's report 001 *Flutter analysis of
# a tuned rotor with rigid and flexible disks* (equations (4), (44), (49), (52), (57)).
#
# **Goals.** (1) Evaluate Theodorsen's function and the airloads on an isolated airfoil. (2) See what
# changes when the airfoil becomes one blade of a cascade: the neighbours' motion, the interblade phase
# angle beta and the traveling waves. (3) Split the cascade coefficients into standing-wave parts and
# fit them with the transient (Pade) form that turns them into state-space models.
#
# **Notation.** Semichord b, free stream U, reduced frequency k = omega b / U. The airloads of a blade
# moving as h e^{i omega t} (plunge, positive up) and alpha e^{i omega t} (pitch, nose up) are
# (thesis (2-26))
#
# l = 2 pi rho U^2 b (A_A h/b + A_B alpha),  m/b = 2 pi rho U^2 b (A_C h/b + A_D alpha),
#
# and the toolkit stores [[A_A, A_B], [A_C, A_D]] as a complex 2 x 2 matrix.

# %%
import os
import pathlib
import sys

import matplotlib

if "ipykernel" not in sys.modules:          # a script: draw into files only
    matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import rotor_ss as rs
from rotor_ss import plot

OUT = pathlib.Path(os.environ.get("ROTOR_SS_OUTPUT", "lab_output"))
OUT.mkdir(parents=True, exist_ok=True)


def show(figure, name):
    """Save a figure into OUT; display it in a notebook."""
    plot.show(figure, OUT / name)

# %% [markdown]
# ## 1. Theodorsen's function
#
# For harmonic motion the circulatory lift of an isolated flat plate lags the quasi-steady lift by
# Theodorsen's function
#
# C(k) = H1(k) / (H1(k) + i H0(k))   (Hankel functions of the second kind; thesis notation list),
#
# with C(0) = 1 and C -> 1/2 as k -> infinity. Report 001 prints C(k) in its Tables 2 and 4.

# %%
k = np.geomspace(0.01, 10.0, 200)
C = rs.theodorsen(k)
printed = {1.0: 0.539 - 0.100j, 0.5: 0.598 - 0.151j, 0.25: 0.693 - 0.185j, 0.1: 0.832 - 0.172j}
for kk, value in printed.items():
    print(f"k = {kk:4g}: C(k) = {complex(rs.theodorsen(kk)):.4f}   report 001 prints {value:.3f}")

fig, ax = plt.subplots(figsize=(5.5, 4))
ax.plot(C.real, C.imag)
for kk in printed:
    c = complex(rs.theodorsen(kk))
    ax.plot(c.real, c.imag, "o")
    ax.annotate(f"k = {kk:g}", (c.real, c.imag), textcoords="offset points", xytext=(5, -10))
ax.set_xlabel("F(k) = Re C")
ax.set_ylabel("G(k) = Im C")
ax.set_title("Theodorsen's function C(k) = F + iG")
show(fig, "lab1_theodorsen.png")

# %% [markdown]
# ## 2. The isolated airfoil
#
# `rs.IsolatedAirfoil().coefficients(k, axis=eta)` gives the matrix of (2-48) about an axis eta
# (fraction of chord aft of the leading edge; a = 2 eta - 1 semichords aft of midchord). For pure
# torsion about the elastic axis the work done by the air per cycle is proportional to Im A_D: the
# aerodynamic damping of a blade of inertia ratio nu = I_alpha / (pi rho b^4) is
#
# zeta_A = -Im A_D / (nu k^2)   (thesis (B8); report 001 (57) with m_alpha = 2 A_D / k^2).
#
# About midchord the isolated airfoil is always damped in torsion: no single-degree-of-freedom
# torsional flutter (report 001, Section 7, Table 4).

# %%
iso = rs.IsolatedAirfoil()
kk = np.array([0.1, 0.25, 0.5, 1.0])
A = iso.coefficients(kk, axis=0.5)
for i, kv in enumerate(kk):
    m_alpha = 2 * A[i, 1, 1] / kv**2
    print(f"k = {kv:4g}: A_D = {A[i, 1, 1]:.4f}, Dugundji's m_alpha = {m_alpha:.3f}, "
          f"zeta_A(nu = 86.2) = {rs.aerodynamic_damping(iso, kv, 0.0, inertia_ratio=86.2, axis=0.5):+.5f}")

# %% [markdown]
# ## 3. A cascade of blades: Whitehead's coefficients
#
# In a blade row every blade moves, and the airload on blade 0 depends on the neighbours. For a
# *traveling wave* - blade j moves as exp(i(omega t + j beta)) - the row is periodic and the airload on
# every blade is A(k, beta) times its own motion (thesis (2-1)-(2-4)). beta is the interblade phase
# angle; an N-bladed rotor has beta_r = 2 pi r / N, and 0 < beta < 180 deg is a forward wave (traveling
# in the direction of rotation). `rs.WhiteheadCascade(gap_chord, stagger_deg)` is Whitehead's
# two-dimensional incompressible flat-plate cascade.
#
# The figure shows the torsional aerodynamic damping zeta_A against beta for the thesis's cascade
# (s/c = 1, stagger 45 deg, midchord, nu = 86.2) at several reduced velocities V/(omega b) = 1/k: for
# forward waves it turns negative above V/(omega b) ~ 3 - the cascade can flutter in torsion where the
# isolated airfoil cannot.

# %%
cascade = rs.WhiteheadCascade(gap_chord=1.0, stagger_deg=45.0)
beta = np.deg2rad(np.arange(0, 361, 15))
blade = rs.Rotor(9, inertia_ratio=86.2, elastic_axis=0.5)            # the thesis's blade: nu, midchord
sweep = rs.damping_sweep(blade, cascade, [1.5, 2.5, 3.5, 5.0], beta, dof="torsion")
cplt = plot.damping_vs_phase_plot(sweep, reduced_velocities=[1.5, 2.5, 3.5, 5.0],
                                  title="Whitehead cascade, s/c = 1, stagger 45 deg, midchord, nu = 86.2")
show(cplt, "lab1_damping_vs_beta.png")
print("first unstable phase angles at V/(omega b) = 5:",
      np.round(np.rad2deg(beta[sweep.zeta[:, -1] < 0])).astype(int), "deg")

# %% [markdown]
# ### Large gaps: the cascade becomes an isolated airfoil
#
# As the gap-to-chord ratio grows the neighbours move away and A(k, beta) tends to Theodorsen's
# value for every beta - except at low k, where the shed wake's wavelength 2 pi b / k exceeds the gap
# and the row of wakes still matters.

# %%
for sc in (1.0, 5.0, 20.0, 100.0):
    cas = rs.WhiteheadCascade(gap_chord=sc, stagger_deg=45.0)
    diff = np.abs(cas.coefficients(0.5, np.deg2rad([0.0, 90.0, 180.0]), axis=0.5)
                  - iso.coefficients(0.5, axis=0.5)).max()
    print(f"s/c = {sc:5g}: largest |A_cascade - A_Theodorsen| at k = 0.5: {diff:.4f}")

# %% [markdown]
# ## 4. Standing waves and the transient (Pade) form
#
# The thesis writes the forward (A+, at +beta) and backward (A-, at -beta) waves as a mean and a
# half-difference (2-10):
#
# A-bar = (A+ + A-)/2,   A-double-bar = (A+ - A-)/2.
#
# At zero stagger the cascade is symmetric, A(beta) = A(-beta), and A-double-bar vanishes. To use the
# airloads for *any* motion (not only harmonic), each part is fitted in the Laplace variable s = s' b/U
# (2-15)-(2-19):
#
# A-bar(k) = P(ik),  P(s) = B2 s^2 + B1 s + B0 + sum_l G_l s / (s + g_l),  A-double-bar = -i P~(ik).
#
# Each lag term G s/(s + g) is one extra state per coordinate ((2-16): (b/U) Y' + g Y = (b/U) q'). The
# thesis fitted one lag through three points k = 0, .1, 1 (Appendix A); the toolkit also fits several
# lags by least squares.

# %%
cas0 = rs.WhiteheadCascade(gap_chord=1.0, stagger_deg=0.0)
A_bar, A_dbar = rs.standing_wave(cas0, 0.5, np.deg2rad(72.0))
print(f"stagger 0, beta = 72 deg, k = 0.5: |A-double-bar| = {np.abs(A_dbar).max():.2e} (symmetry)")

angles = rs.interblade_phase_angles(9)                 # 0, 40, 80, 120, 160 deg
three = rs.fit_transient(cascade, angles, axis=0.5, method="three-point")
lsq = {n: rs.fit_transient(cascade, angles, axis=0.5, method="least-squares", lags=n) for n in (1, 2, 3)}
print(f"three-point fit (Appendix A): largest error over 0 <= k <= 1 = {three.max_error:.4f}")
for n, f in lsq.items():
    print(f"least squares, {n} lag(s): largest error = {f.max_error:.5f}")

comparison = plot.coefficient_comparison(cascade, {"three-point": three, "least squares, 3 lags": lsq[3]},
                                         angles[1:4], entry=(1, 1), part="bar", axis=0.5)
show(plot.coefficient_plot(comparison, title="A-bar_D about midchord, stagger 45 deg, s/c = 1"), "lab1_fit.png")

# %% [markdown]
# ## Exercises
#
# 1. Show that C(k) -> 1/2 as k -> infinity and that its phase lag is largest near k = 0.3 (about 15 deg;
#    G = Im C is most negative near k = 0.19). What does a phase lag of the lift mean for the work done on a
#    plunging airfoil (report 001, (49))?
# 2. Move the elastic axis from midchord to 35 % chord (`axis=0.35`). Does the isolated airfoil stay
#    damped in torsion? Does the cascade's unstable range of beta change?
# 3. Repeat the damping sweep at stagger 0 (`rs.WhiteheadCascade(1.0, 0.0)`): report 001 says no torsion
#    flutter occurs for the unstaggered cascade. Check it for V/(omega b) up to 10.
# 4. For s/c = 20, find the smallest k above which the cascade is within 2e-3 of Theodorsen for every
#    beta. Relate it to the wake wavelength 2 pi b / k and the gap s = 2 b (s/c).
# 5. Print the three-point fit's coefficients (`three.B2[:, 1, 1]`, ...) and compare them with the
#    thesis's Table 11. Why can the least-squares fit with one lag be no worse than the three-point fit in
#    the least-squares sense (hint: which family of functions does each search?), and why is it still not
#    exact?
