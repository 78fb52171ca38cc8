"""Everything that takes an aerodynamic model takes the subsonic cascade (issue 11, "Through the chain").

The thesis's row at M = 0.5 (s/c 1, stagger 45, midchord) through the traveling-wave analyses of
report 001, the aerodynamic damping (exact and from a fit), the mistuned frequency-domain solution
and its StateSpace counterpart. Oracles: two formulations of the same flutter problem (report 001's
per-wave determinant against the thesis's blade equations; a fit against the exact coefficients).
"""

import warnings

import numpy as np
import pytest

import rotor_ss as rs

DEG = np.pi / 180
NU = 86.2


def test_single_dof_traveling_wave_flutter_equals_the_blade_equations(subsonic45, thesis_rotor_mach05):
    """Report 001 eq. (4) per wave (traveling_wave_flutter, Dugundji's m_alpha) and the thesis's blade
    equations (frequency_domain_flutter) give the same tuned (persistent) flutter point at M = 0.5 (to 1e-8); the
    aerodynamic damping of report 001 (57) (damping_sweep) vanishes at the flutter frequency of the
    critical wave and is negative just below it in k (zeta_A < 0: the wave draws energy)."""
    exact, _ = thesis_rotor_mach05
    onset = [p for p in exact.neutral_points if p["onset"] and p["u_bar"] == exact.persistent_u_bar][0]
    rotor = rs.Rotor(9, NU, elastic_axis=0.5)
    k = np.geomspace(0.15, 0.6, 24)              # the persistent flutter; the bubble at k = 1.2187 lies above
    points = rs.traveling_wave_flutter(rotor, subsonic45, k=k)
    crit = points.critical
    assert crit.u_bar == pytest.approx(exact.persistent_u_bar, rel=1e-8)
    assert crit.interblade_phase_deg == pytest.approx(80.0) and crit.direction == "forward"
    sweep = rs.damping_sweep(rotor, subsonic45, 1.0 / (onset["k"] * np.array([1.0, 0.98])), beta=[80 * DEG],
                             dof="torsion")
    assert abs(sweep.zeta[0, 0]) < 1e-9 and sweep.zeta[0, 1] < 0


def test_bending_torsion_flutter_two_formulations(subsonic45):
    """Bending-torsion blades at M = 0.5 (mu = 100, r_alpha = 0.5, x_alpha = 0.1, omega_h / omega_alpha
    = 0.4, N = 3): report 001's traveling-wave determinant (58)-(62) and the blade equations of the rotor
    agree on the flutter speed (to 1e-6)."""
    rotor = rs.Rotor.bending_torsion(3, mass_ratio=100.0, radius_of_gyration=0.5, bending_frequency_ratio=0.4,
                                     static_unbalance=0.1, elastic_axis=0.5)
    k = np.geomspace(0.1, 1.0, 30)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rs.AcousticResonanceWarning)
        crit = rs.traveling_wave_flutter(rotor, subsonic45, k=k).critical
        res = rs.frequency_domain_flutter(rotor, subsonic45, k=k)
    assert res.found and crit.found
    assert crit.u_bar == pytest.approx(res.u_bar, rel=1e-6)


def test_aerodynamic_damping_exact_and_from_the_window_fit(subsonic45, thesis_rotor_mach05):
    """aerodynamic_damping takes the SubsonicCascade and a fit of it alike: over the fit's window the
    two zeta_A differ by no more than the fit's error allows, 1e-3 / (nu k^2), for every fitted wave
    (forward and backward)."""
    _, ss = thesis_rotor_mach05
    fit = ss.fit
    lo, hi = fit.k_range
    k = np.linspace(lo, hi, 9)[:, None]
    beta = np.concatenate([fit.beta, -fit.beta[1:]])[None, :]
    exact = rs.aerodynamic_damping(subsonic45, k, beta, dof="torsion", inertia_ratio=NU, axis=0.5)
    approx = rs.aerodynamic_damping(fit, k, np.mod(beta, 2 * np.pi), dof="torsion", inertia_ratio=NU, axis=0.5)
    assert np.all(np.abs(approx - exact) <= 1e-3 / (NU * k ** 2))


def test_mistuned_rotor_at_mach_05_both_routes(subsonic45):
    """Alternate 5 % mistuning (thesis (3-25)) at M = 0.5: frequency domain (the mistuned blade equations
    with the exact coefficients) and state space (the windowed fit in the mistuned StateSpace model)
    agree within 0.5 %, and mistuning raises the flutter speed above the tuned rotor's 3.479."""
    rotor = rs.Rotor.alternate_mistuned(9, NU, 1.05, elastic_axis=0.5)
    exact = rs.mach_flutter(rotor, subsonic45, 0.5, k_range=(0.15, 0.6), n_k=24)
    ss = rs.mach_flutter(rotor, subsonic45, 0.5, method="state-space", seed=exact)
    assert exact.found and ss.found
    assert abs(ss.u_bar / exact.u_bar - 1) < 5e-3
    assert exact.u_bar > 3.48
    assert ss.fit_error <= 1e-3
