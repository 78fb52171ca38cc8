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
# # Lab 2 - Tuned and mistuned flutter as pole analysis
#
# *rotor_ss teaching lab. Run it as a script (`python examples/lab_2_flutter_as_pole_analysis.py`) or open
# it as a notebook with jupytext. Figures go to `$ROTOR_SS_OUTPUT` (default `./lab_output`).*
#
# Reference: the thesis report, Chapter 3 ((3-1)-(3-40)) and Appendix B.
#
# **Goals.** Build a blade row as a `control.StateSpace` whose extra states are the aerodynamic lag
# states; find flutter as the reduced velocity where a pole crosses into the right half-plane; see why
# the tuned rotor flutters in a forward traveling wave, and how mistuning the blade frequencies delays
# flutter.
#
# **The model.** Each blade is a typical section in torsion. In nondimensional time tau = omega_0 t
# (3-11):
#
# nu_j alpha_j'' + nu_j gamma_j^2 alpha_j = m_j*,   nu_j = I_j / (pi rho b^4), gamma_j = omega_j / omega_0,
#
# with the airload m_j* of the transient standing-wave form (2-40) and reduced velocity
# u_bar = U / (omega_0 b). In the multiblade coordinates alpha = P q ((3-26), P of Table 10) this becomes
# (3-27)-(3-29): M q'' + C q' + K q + G Y = P^T m_D, Y' + u_bar g Y = q', linear in the state
# (q, q', Y). Flutter: an eigenvalue p = a / omega_0 + i gamma with a = 0; the reduced frequency is then
# k = gamma / u_bar (3-35).

# %%
import os
import pathlib
import sys

import matplotlib

if "ipykernel" not in sys.modules:          # a script: draw into files only
    matplotlib.use("Agg")
import numpy as np

import rotor_ss as rs
from rotor_ss import plot

OUT = pathlib.Path(os.environ.get("ROTOR_SS_OUTPUT", "lab_output"))
OUT.mkdir(parents=True, exist_ok=True)


def show(figure, name):
    """Save a figure into OUT; display it in a notebook."""
    plot.show(figure, OUT / name)


# %% [markdown]
# ## 1. The isolated airfoil (Section 3.1)
#
# One blade with Theodorsen's airloads. With the thesis's one lag state the characteristic equation is
# the cubic (3-8); the two-lag fit used here adds one more (real) root. The zero-speed roots are +-i gamma,
# and as u_bar grows the aerodynamic damping pulls them into the left half-plane. For nu = 86.2 (NASA Test
# Rotor 12) about midchord there is no flutter up to u_bar = 4 (Figure 7, dashed).

# %%
N, NU = 9, 86.2
iso_fit = rs.fit_transient(rs.IsolatedAirfoil(), [0.0], axis=0.5, method="least-squares", lags=2)
blade = rs.Rotor(1, NU)
sys1 = rs.cascade_ss(blade, iso_fit, u_bar=2.0)
print(f"states {sys1.state_labels}, inputs {sys1.input_labels}, outputs {sys1.output_labels}")
print("poles at u_bar = 2:", np.round(sys1.poles(), 4))
print("isolated airfoil up to u_bar = 4:", rs.find_flutter(blade, iso_fit, (0.0, 4.0)).kind)

# %% [markdown]
# ## 2. The tuned nine-bladed rotor (Section 3.2)
#
# The thesis's rotor: N = 9, Whitehead's cascade with s/c = 1 and stagger 45 deg, elastic axis at
# midchord, nu = 86.2, no structural damping. The elastic axis belongs to the blades: `Rotor(...,
# elastic_axis=0.5)`; a fit about another axis would be moved there exactly. The fit needs the rotor's
# interblade phase angles beta_r = 2 pi r / N, r = 0..4; the backward waves are carried by the tilde terms.

# %%
cascade = rs.WhiteheadCascade(gap_chord=1.0, stagger_deg=45.0)
fit = rs.fit_transient(cascade, rs.interblade_phase_angles(N), axis=0.5, method="least-squares", lags=3)
tuned = rs.Rotor(N, NU, elastic_axis=0.5)
sys9 = rs.cascade_ss(tuned, fit, u_bar=2.0)
print(f"{sys9.nstates} states: {2 * N} structural (q, q'), {sys9.nstates - 2 * N} lag states")
print("inputs", sys9.input_labels[:3], "... outputs", sys9.output_labels[:3], "...")

# %% [markdown]
# A tuned rotor decouples into nodal diameters r (3-15)-(3-21): each standing-wave pair (q_c[r], q_s[r])
# is its own small StateSpace, and its poles are those of the full model that belong to r. Each pair
# holds one forward and one backward traveling wave (Appendix C).

# %%
full = np.sort_complex(sys9.poles())
parts = np.sort_complex(np.concatenate([rs.nodal_diameter_ss(tuned, fit, 2.0, r).poles() for r in range(5)]))
print(f"largest difference between the full model's poles and the nodal-diameter blocks': "
      f"{np.abs(full - parts).max():.1e}")

# %% [markdown]
# ### The stability locus (Figure 7)
#
# `rs.stability_locus` stacks the state matrices of many u_bar values into one `numpy.linalg.eig` call,
# sorts the eigenvalues into continuous branches and returns a python-control `PoleZeroData`;
# `rotor_ss.plot.stability_locus_plot` draws it with `control.pole_zero_plot`.

# %%
u = np.linspace(0.0, 5.0, 201)
locus_tuned = rs.stability_locus(tuned, fit, u)
locus_iso = rs.stability_locus(blade, iso_fit, np.linspace(0.0, 4.0, 161))
res_tuned = rs.find_flutter(tuned, fit, (0.5, 10.0))
show(plot.stability_locus_plot(locus_tuned, isolated=locus_iso, title="Tuned rotor and isolated airfoil"),
     "lab2_locus_tuned.png")
print(res_tuned)
print(f"flutter: u_bar = {res_tuned.u_bar:.4f}, k = {res_tuned.k:.4f}, {res_tuned.nodal_diameter} nodal diameter "
      f"{res_tuned.direction} wave (beta = {res_tuned.interblade_phase_deg:+.0f} deg)")
print("unstable eigenvalues at u_bar = 5:", np.round(locus_tuned.unstable(), 4))

# %% [markdown]
# ### Appendix B: the decay rate is the aerodynamic damping
#
# For a tuned rotor each traveling wave is a single-degree-of-freedom system, and without structural
# damping the decay rate -Re p of its eigenvalue is close to the aerodynamic damping zeta_A of (B8)
# computed from the exact coefficients at k = gamma / u_bar ("approximately equal", the thesis says of
# Figure 8). They cross zero together at the flutter point.

# %%
uu = np.linspace(0.5, 3.0, 11)
beta, p = rs.traveling_wave_eigenvalues(tuned, fit, uu)
zeta_exact = rs.aerodynamic_damping(cascade, p[:, 1].imag / uu, beta[1], inertia_ratio=NU, axis=0.5)
for ui, z1, z2 in zip(uu[::2], -p[::2, 1].real, zeta_exact[::2]):
    print(f"u_bar = {ui:4.2f}: 40 deg forward wave, decay rate {z1:+.5f}, zeta_A (B8) {z2:+.5f}")

# %% [markdown]
# ## 3. Mistuning (Section 3.3)
#
# Give blade 0 a 5 % higher frequency ("one blade"), or alternate high and low blades ("alternate"),
# keeping the mean frequency omega_0 and the blade springs (the inertias change, (3-24)). The standing
# waves no longer decouple: every mode contains several traveling waves, and the waves that fluttered
# first now share their energy with well-damped ones.

# %%
rotors = {"tuned": tuned, "one blade": rs.Rotor.one_blade_mistuned(N, NU, 1.05, elastic_axis=0.5),
          "alternate": rs.Rotor.alternate_mistuned(N, NU, 1.05, elastic_axis=0.5)}
results = {name: rs.find_flutter(r, fit, (0.5, 10.0)) for name, r in rotors.items()}
for name, res in results.items():
    print(f"{name:10s} u_bar = {res.u_bar:.4f} ({100 * (res.u_bar / res_tuned.u_bar - 1):+5.1f} %), "
          f"k = {res.k:.4f} ({100 * (res.k / res_tuned.k - 1):+5.1f} %), dominant beta = "
          f"{res.interblade_phase_deg:+.0f} deg")
for name in ("one blade", "alternate"):
    locus = rs.stability_locus(rotors[name], fit, u)
    show(plot.stability_locus_plot(locus, reference=locus_tuned, title=f"{name} 5 % (solid) and tuned (dashed)"),
         f"lab2_locus_{name.replace(' ', '_')}.png")
show(plot.flutter_mode_plot(results, title="Flutter modes (Figure 13)"), "lab2_modes.png")

# %% [markdown]
# The thesis reports +19 % (one blade) and +61 % (alternate) in flutter speed with its one-lag
# coefficients (Table 11). The converged model here gives somewhat less. The frequency-domain solution
# with the *exact* coefficients - the blade equations with A(k, beta) at k = gamma / u_bar must be
# singular - involves no fit at all and agrees with the three-lag StateSpace model:

# %%
for name, r in rotors.items():
    exact = rs.frequency_domain_flutter(r, cascade)          # Whitehead's coefficients about the rotor's axis
    print(f"{name:10s} exact u_bar = {exact.u_bar:.4f}, StateSpace {results[name].u_bar:.4f} "
          f"({100 * (results[name].u_bar / exact.u_bar - 1):+.3f} %)")

# %% [markdown]
# ### How much mistuning? (Figure 12)

# %%
levels = np.linspace(0.0, 0.10, 6)
patterns = np.stack([rs.alternate_frequencies(N, 1 + lv) for lv in levels])   # blade frequencies per level
sweep = rs.flutter_sweep(rotors["tuned"], fit, patterns, (0.5, 10.0), progress=False)   # all levels at once
show(plot.flutter_sweep_plot(sweep, levels=levels, title="Alternate mistuning"), "lab2_sweep.png")

# %% [markdown]
# ### Eigenvalues at one speed (Figure 11)
#
# `control.pole_zero_plot` of the three models at u_bar = 3.5: the tuned rotor has two unstable
# eigenvalues; one mistuned blade moves them left and leaves one high-frequency eigenvalue; alternate
# mistuning splits a high and a low group, all stable.

# %%
systems = {name: rs.cascade_ss(r, fit, 3.5) for name, r in rotors.items()}
show(plot.eigenvalue_plot(systems, title="Eigenvalues at u_bar = 3.5"), "lab2_eigenvalues.png")
print({name: int(np.sum(s.poles().real > 0) // 2) for name, s in systems.items()}, "unstable pairs")

# %% [markdown]
# ## Exercises
#
# 1. Add structural damping (`rs.Rotor(9, 86.2, damping_ratio=0.005)`). How much does the tuned flutter
#    speed rise? Compare with the decay-rate curve of Appendix B: where does zeta_A = -0.005?
# 2. Repeat Section 3 for N = 5 (the thesis: +33 % in u_bar for one blade 5 % high). Why does one
#    mistuned blade matter less in a rotor with many blades?
# 3. Draw 20 randomly mistuned rotors (`rs.Rotor.random_mistuned(9, 86.2, std=0.02, seed=s)`) and plot a
#    histogram of their flutter u_bar. Is the tuned rotor the worst case?
# 4. Fit with one lag instead of three (`lags=1`). How far does the tuned flutter point move, and how does
#    this compare with `fit.max_error`?
# 5. Verify (3-35) by hand from `res_tuned.eigenvalue` and explain why the flutter frequency gamma is
#    below 1 although the blades are tuned to omega_0 (hint: B2, the apparent mass).
