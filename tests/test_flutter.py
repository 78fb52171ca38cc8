"""Flutter as pole analysis: thesis Sections 3.1-3.4, Figures 7-13, Appendix B; and the exact
frequency-domain flutter solution that no fit can bias."""

import functools
import warnings

import numpy as np
import pytest

import rotor_ss as rs

from .shared import CASCADE45, thesis_fit
from .data.thesis_tables import NU, SECTION_3_1_MIDCHORD, SECTION_3_3, TABLE_2, table_11_arrays, transient_arrays

FIT_11 = rs.TransientAero.from_table(**table_11_arrays(), axis=0.5)      # the thesis's own coefficients
CASCADE = CASCADE45
RANGE = (0.5, 10.0)


def isolated_fit():
    s = SECTION_3_1_MIDCHORD
    return rs.TransientAero.from_table([0.0], B2=[s["B2"]], B1=[s["B1"]], B0=[s["B0"]], G=[s["G"]],
                                       g=[s["g0"]], axis=0.5)


def fit_table_2(n_blades):
    """Table 2 interpolated to the angles of N blades and moved to midchord (as Table 11 was made)."""
    return rs.TransientAero.from_table(**transient_arrays(TABLE_2)).transfer_axis(0.5).interpolate(
        rs.interblade_phase_angles(n_blades))


def least_squares_fit():
    """The project's least-squares fit of the exact Whitehead coefficients (3 lags), midchord, 0 <= k <= 1."""
    return thesis_fit(3)


ROTORS = {"tuned": lambda: rs.Rotor(9, NU, elastic_axis=0.5),
          "one blade": lambda: rs.Rotor.one_blade_mistuned(9, NU, 1.05, elastic_axis=0.5),
          "alternate": lambda: rs.Rotor.alternate_mistuned(9, NU, 1.05, elastic_axis=0.5)}


def state_space_flutter(name, fit="table 11"):
    """find_flutter with Table 11's coefficients, or (any other ``fit``) the least-squares fit; made once."""
    return _state_space_flutter(name, fit == "table 11")


@functools.lru_cache(maxsize=None)
def _state_space_flutter(name, table_11):
    return rs.find_flutter(ROTORS[name](), FIT_11 if table_11 else least_squares_fit(), RANGE)


@functools.lru_cache(maxsize=None)
def exact_flutter(name):
    return rs.frequency_domain_flutter(ROTORS[name](), CASCADE)


@functools.lru_cache(maxsize=None)
def traveling_wave_points(stagger=45.0):
    """The exact per-wave flutter points (B4) of the tuned rotor (midchord) on the s/c = 1 cascade."""
    cascade = CASCADE if stagger == 45.0 else rs.WhiteheadCascade(1.0, stagger)
    return rs.traveling_wave_flutter(ROTORS["tuned"](), cascade)


def change(a, b):
    return a / b - 1.0


# ------------------------------------------------------------------ Section 3.1
def test_isolated_airfoil_does_not_flutter_up_to_u_bar_4():
    """Section 3.1, Figure 7 (dashed): nu = 86.2, midchord, no damping; still a damped vibration at 4."""
    rotor = rs.Rotor(1, NU)
    res = rs.find_flutter(rotor, isolated_fit(), (0.0, 4.0))
    assert res.kind == "stable"
    locus = rs.stability_locus(rotor, isolated_fit(), np.linspace(0.0, 4.0, 81))
    structural = locus.structural()
    assert structural.shape[1] == 2 and locus.lag_branch.sum() == 1
    assert np.all(structural[1:].real < 0)
    assert np.all(np.abs(structural[-1].imag) > 0.1)           # still vibratory at u_bar = 4


def test_isolated_airfoil_diverges_where_the_cubic_constant_vanishes():
    """Beyond the overdamped range the real root reaches the origin (Section 3.1): divergence where
    D = nu u g0 gamma^2 - 2 B0 g0 u^3 of (3-8) is zero, u_bar = sqrt(nu / (2 B0))."""
    res = rs.find_flutter(rs.Rotor(1, NU), isolated_fit(), (0.0, 15.0))
    assert res.kind == "divergence" and res.divergence and res.k == 0
    np.testing.assert_allclose(res.u_bar, np.sqrt(NU / (2 * SECTION_3_1_MIDCHORD["B0"])), rtol=1e-8)


# ------------------------------------------------------------------ Section 3.2
def test_tuned_first_mode_to_flutter_is_the_40_degree_forward_wave():
    """Section 3.2, Figure 7: N = 9, stagger 45, s/c 1, midchord, nu = 86.2, zeta = 0."""
    res = state_space_flutter("tuned")
    print(f"tuned flutter (Table 11): u_bar = {res.u_bar:.4f}, k = {res.k:.4f}, gamma = {res.frequency:.4f}")
    assert res.kind == "flutter"
    assert res.nodal_diameter == 1 and res.direction == "forward"
    np.testing.assert_allclose(res.interblade_phase_deg, 40.0)
    np.testing.assert_allclose(res.k, res.frequency / res.u_bar)                # (3-35)
    assert abs(res.eigenvalue.real) < 1e-9 and res.eigenvalue.imag > 0
    assert res.traveling_wave_content[1] > 0.999
    import json
    summary = json.loads(json.dumps(res.as_dict()))
    assert summary["nodal_diameter"] == 1 and summary["direction"] == "forward"
    assert rs.find_flutter(rs.Rotor(1, NU), isolated_fit(), (0.0, 4.0)).as_dict()["u_bar"] is None


def test_three_forward_modes_are_unstable_at_u_bar_5():
    """Section 3.2: 'The three modes that flutter are forward traveling waves' (Figure 7, u_bar = 5)."""
    beta, p = rs.traveling_wave_eigenvalues(rs.Rotor(9, NU), FIT_11, [5.0])
    unstable = np.flatnonzero(p[0].real > 0)
    np.testing.assert_array_equal(unstable, [1, 2, 3])                 # 40, 80, 120 deg forward
    locus = rs.stability_locus(rs.Rotor(9, NU), FIT_11, np.linspace(0.0, 5.0, 51))
    assert locus.unstable().size == 3
    up = locus.loci[-1].real > 0
    assert set(locus.direction[up]) == {"forward"} and sorted(set(locus.nodal_diameter[up])) == [1, 2, 3]


def test_batched_nodal_diameter_eigenvalues_equal_the_full_model():
    """(3-15)-(3-21), issue 8: the per-nodal-diameter blocks, stacked and solved per block size, carry the
    full model's eigenvalues (odd and even N)."""
    from scipy.optimize import linear_sum_assignment
    for rotor, fit in ((rs.Rotor(9, NU, damping_ratio=0.002), FIT_11), (rs.Rotor(6, NU), fit_table_2(6))):
        u = np.linspace(0.0, 5.0, 11)
        per_r = rs.nodal_diameter_eigenvalues(rotor, fit, u)
        assert sorted(per_r) == list(range(rotor.n_blades // 2 + 1))
        joined = np.concatenate(list(per_r.values()), axis=1)
        full = rs.cascade_matrices(rotor, fit).eigenvalues(u)
        for i in range(u.size):
            rows, cols = linear_sum_assignment(np.abs(joined[i][:, None] - full[i][None, :]))
            assert np.abs(joined[i][rows] - full[i][cols]).max() < 1e-9


def test_stability_locus_is_a_sorted_pole_zero_data():
    """Figure 9 (one blade 5 % high, Table 11): the locus is a control.PoleZeroData whose rows are the model's
    eigenvalues, sorted into continuous branches; 8 lag branches (the beta = 0 lag has no residue)."""
    import control
    u = np.linspace(0.0, 5.0, 101)
    rotor = rs.Rotor.one_blade_mistuned(9, NU)
    locus = rs.stability_locus(rotor, FIT_11, u)
    assert isinstance(locus, control.PoleZeroData)
    np.testing.assert_array_equal(locus.gains, u)
    assert locus.loci.shape == (101, 26) and locus.lag_branch.sum() == 8
    # every row is the eigenvalue set of the model at that u_bar (batched solve == one at a time)
    from scipy.optimize import linear_sum_assignment
    for i in (0, 37, 100):
        row, poles = locus.loci[i], rs.cascade_ss(rotor, FIT_11, u[i]).poles()
        rows, cols = linear_sum_assignment(np.abs(row[:, None] - poles[None, :]))
        np.testing.assert_allclose(row[rows], poles[cols], atol=1e-9)          # the same complex values
    # continuous branches: steps are small compared with the spacing of the eigenvalues
    assert np.abs(np.diff(locus.structural(), axis=0)).max() < 0.01
    without = rs.stability_locus(rotor, FIT_11, u, include_lags=False)
    assert without.loci.shape == (101, 18)


def test_stability_locus_plots():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    locus = rs.stability_locus(rs.Rotor.alternate_mistuned(9, NU), FIT_11, np.linspace(0.0, 5.0, 41))
    cplt = locus.plot()
    assert cplt is not None
    plt.close("all")


# ------------------------------------------------------------------ Section 3.3
def test_one_blade_mistuned_5_percent_table_11():
    """Section 3.3: one blade 5 % high (through inertia): flutter u_bar +19 %, k -18 % (within 2 points)."""
    ref = SECTION_3_3["one_blade_N9"]
    du = change(state_space_flutter("one blade").u_bar, state_space_flutter("tuned").u_bar)
    dk = change(state_space_flutter("one blade").k, state_space_flutter("tuned").k)
    print(f"one blade 5 %, Table 11: u_bar {du:+.1%} (thesis {ref['flutter_u_bar_change']:+.0%}), "
          f"k {dk:+.1%} (thesis {ref['flutter_k_change']:+.0%})")
    assert abs(du - ref["flutter_u_bar_change"]) <= 0.02
    assert abs(dk - ref["flutter_k_change"]) <= 0.02


def test_one_blade_mistuned_5_percent_five_blades_table_2():
    """Section 3.3: N = 5 (Table 2 at 0, 72, 144 deg, moved to midchord): +33 % and -26 % (within 3 points)."""
    ref = SECTION_3_3["one_blade_N5"]
    fit = fit_table_2(5)
    tuned = rs.find_flutter(rs.Rotor(5, NU), fit, RANGE)
    one = rs.find_flutter(rs.Rotor.one_blade_mistuned(5, NU, 1.05), fit, RANGE)
    du, dk = change(one.u_bar, tuned.u_bar), change(one.k, tuned.k)
    print(f"N = 5 one blade 5 %, Table 2: u_bar {du:+.1%} (thesis +33 %), k {dk:+.1%} (thesis -26 %)")
    assert abs(du - ref["flutter_u_bar_change"]) <= 0.03
    assert abs(dk - ref["flutter_k_change"]) <= 0.03


def test_alternate_mistuned_5_percent_table_11():
    """Section 3.3, Figure 10: alternate 5 %: +61 % in u_bar and -40 % in k (within 3 points)."""
    ref = SECTION_3_3["alternate_N9"]
    du = change(state_space_flutter("alternate").u_bar, state_space_flutter("tuned").u_bar)
    dk = change(state_space_flutter("alternate").k, state_space_flutter("tuned").k)
    print(f"alternate 5 %, Table 11: u_bar {du:+.1%} (thesis +61 %), k {dk:+.1%} (thesis -40 %)")
    assert abs(du - ref["flutter_u_bar_change"]) <= 0.03
    assert abs(dk - ref["flutter_k_change"]) <= 0.03


def test_alternate_mistuning_sweep_rises_monotonically_figure_12():
    """Figure 12: alternate mistuning 0..10 %: the flutter u_bar rises monotonically."""
    levels = np.linspace(0.0, 0.10, 11)
    u = np.array([rs.find_flutter(rs.Rotor.alternate_mistuned(9, NU, 1 + lv), FIT_11, RANGE).u_bar
                  for lv in levels])
    print("Figure 12, u_bar:", np.round(u, 3))
    assert np.all(np.diff(u) > 0)


# ------------------------------------------------------------------ Section 3.4
def test_tuned_flutter_mode_equal_amplitudes_40_degree_steps():
    """Section 3.4, Figure 13: tuned, equal amplitudes and 40 deg phase steps (blade j leads j - 1)."""
    res = state_space_flutter("tuned")
    np.testing.assert_allclose(res.blade_amplitude, 1.0, atol=1e-9)
    np.testing.assert_allclose(np.rad2deg(res.blade_phase), 40.0 * np.arange(9), atol=1e-7)


def test_one_blade_flutter_mode_dead_spot_and_80_degrees():
    """Section 3.4: a 'dead spot' at the mistuned blade 0 and the blades after it; the blade before it
    (8) moves most; the dominant interblade phase angle is 80 deg (forward)."""
    res = state_space_flutter("one blade")
    amp = res.blade_amplitude
    print("one blade mode, amplitudes:", np.round(amp, 3), "phases:", np.round(np.rad2deg(res.blade_phase)))
    assert np.argmax(amp) == 8
    assert set(np.argsort(amp)[:3]) == {0, 1, 2}               # the mistuned blade and those after it
    assert np.all(amp[:3] < 0.3) and np.all(np.diff(amp[1:]) > 0)
    assert res.nodal_diameter == 2 and res.direction == "forward"
    np.testing.assert_allclose(res.interblade_phase_deg, 80.0)
    print("Table 7 (traveling-wave content, r = 0..8):", np.round(res.traveling_wave_content, 3))


def test_alternate_flutter_mode_pairs_in_phase_and_40_degrees():
    """Section 3.4: alternate mistuning: high-frequency blades (even j) move most; pairs (2m, 2m + 1)
    vibrate nearly in phase, the low blade lagging slightly; dominant 40 deg."""
    res = state_space_flutter("alternate")
    amp, ph = res.blade_amplitude, np.rad2deg(np.unwrap(res.blade_phase))
    print("alternate mode, amplitudes:", np.round(amp, 3), "phases:", np.round(ph))
    assert amp[::2].min() > amp[1::2].max() - 0.1 and amp[::2].mean() > amp[1::2].mean()
    within = ph[1::2] - ph[0:-1:2]                     # low blade after its high partner
    between = ph[2::2] - ph[1::2]                      # next pair
    assert np.all((within < 0) & (within > -30))
    assert np.all(between > 50)
    assert res.nodal_diameter == 1 and res.direction == "forward"
    np.testing.assert_allclose(res.interblade_phase_deg, 40.0)
    assert res.standing_wave_content is not None and res.coordinate_names[1] == "q_c[1]"


# ------------------------------------------- exact frequency-domain flutter points
@pytest.mark.parametrize("name", ["tuned", "one blade", "alternate"])
def test_state_space_with_least_squares_fit_matches_exact_frequency_domain_flutter(name):
    """The StateSpace flutter point with the project's least-squares fit (3 lags, 0 <= k <= 1) agrees
    within 0.2 % in u_bar and k with the exact frequency-domain solution (Whitehead coefficients at
    k = gamma / u_bar, blade equations singular). The thesis's own Table 11 (three-point fit, one lag,
    interpolated in beta) gives other numbers; both are printed."""
    exact = exact_flutter(name)
    ss = state_space_flutter(name, fit="least squares")
    thesis = state_space_flutter(name)
    print(f"{name}: exact u_bar = {exact.u_bar:.5f}, k = {exact.k:.5f}; least squares u_bar = {ss.u_bar:.5f}, "
          f"k = {ss.k:.5f}; Table 11 u_bar = {thesis.u_bar:.5f}, k = {thesis.k:.5f}")
    assert exact.kind == ss.kind == "flutter"
    assert abs(change(ss.u_bar, exact.u_bar)) < 0.002
    assert abs(change(ss.k, exact.k)) < 0.002
    assert exact.nodal_diameter == ss.nodal_diameter and exact.direction == ss.direction
    # the modes agree too
    np.testing.assert_allclose(exact.blade_amplitude, ss.blade_amplitude, atol=0.02)


def test_converged_mistuning_effects_beside_the_thesis():
    """The converged (exact) mistuning effects, printed beside Section 3.3's: the thesis's numbers come
    from Table 11 (a three-point fit with one lag, Table 2 interpolated in beta), which overstates the
    benefit of mistuning by a few points; the least-squares StateSpace model reproduces the exact ones."""
    for name, key in (("one blade", "one_blade_N9"), ("alternate", "alternate_N9")):
        ref = SECTION_3_3[key]
        du = change(exact_flutter(name).u_bar, exact_flutter("tuned").u_bar)
        dk = change(exact_flutter(name).k, exact_flutter("tuned").k)
        du_ss = change(state_space_flutter(name, "ls").u_bar, state_space_flutter("tuned", "ls").u_bar)
        dk_ss = change(state_space_flutter(name, "ls").k, state_space_flutter("tuned", "ls").k)
        print(f"{name}: exact u_bar {du:+.1%}, k {dk:+.1%}; least squares {du_ss:+.1%}, {dk_ss:+.1%}; "
              f"thesis {ref['flutter_u_bar_change']:+.0%}, {ref['flutter_k_change']:+.0%}")
        assert abs(du_ss - du) < 0.004 and abs(dk_ss - dk) < 0.004
        assert du > 0 and dk < 0


def test_tuned_exact_flutter_per_wave_equals_the_tuned_solution_of_b4():
    """(B4) per traveling wave: zero damping means Im A_D(k, beta) = 0 and
    u_bar = gamma_a / sqrt(k^2 + 2 Re A_D / nu) at the flutter k; the first wave is 40 deg forward; the
    mistuned solver on the tuned rotor finds the same point."""
    per_wave = traveling_wave_points()
    r = per_wave.critical_index
    assert r == 1 and per_wave.direction[r] == "forward" and per_wave.critical.direction == "forward"
    for i in np.flatnonzero(~np.isnan(per_wave.u_bar)):
        A = CASCADE.coefficients(per_wave.k[i], per_wave.beta[i], axis=0.5)[1, 1]
        assert abs(A.imag) < 1e-9
        np.testing.assert_allclose(per_wave.u_bar[i], 1 / np.sqrt(per_wave.k[i]**2 + 2 * A.real / NU), rtol=1e-9)
    # every flutter onset travels forward; the one static onset (beta = 0, k = 0: divergence, (D1)) lies far above
    found = ~np.isnan(per_wave.u_bar)
    assert all(per_wave.direction[i] == "forward" for i in np.flatnonzero(found & ~per_wave.divergence))
    assert np.array_equal(np.flatnonzero(per_wave.divergence), [0]) and per_wave.u_bar[0] > 5 * per_wave.u_bar[r]
    np.testing.assert_allclose(exact_flutter("tuned").u_bar, per_wave.u_bar[r], rtol=1e-9)
    # per-wave flutter speeds of the StateSpace model (least-squares fit) agree with the exact ones
    u = np.linspace(1.0, 8.0, 141)
    _, p = rs.traveling_wave_eigenvalues(rs.Rotor(9, NU), least_squares_fit(), u)
    for i in (1, 2, 3):
        j = int(np.argmax(p[:, i].real > 0))
        u_cross = np.interp(0.0, p[j - 1:j + 1, i].real, u[j - 1:j + 1])
        assert abs(change(u_cross, per_wave.u_bar[i])) < 0.005
    print("exact flutter u_bar per wave (deg, u_bar, k):",
          [(round(np.rad2deg(b)), round(x, 4), round(y, 4)) for b, x, y in
           zip(per_wave.beta, per_wave.u_bar, per_wave.k) if not np.isnan(x)])


def test_damped_frequency_domain_flutter_matches_state_space():
    """With structural damping the harmonic condition is a quadratic eigenproblem in gamma; it agrees
    with the StateSpace flutter point (least-squares fit) to 0.2 %."""
    for rotor in (rs.Rotor(9, NU, damping_ratio=0.003), rs.Rotor.one_blade_mistuned(9, NU, damping_ratio=0.003)):
        exact = rs.frequency_domain_flutter(rotor.replace(elastic_axis=0.5), CASCADE)
        ss = rs.find_flutter(rotor, least_squares_fit(), RANGE)
        assert abs(change(ss.u_bar, exact.u_bar)) < 0.002 and abs(change(ss.k, exact.k)) < 0.002
        assert exact.u_bar > exact_flutter("tuned").u_bar          # damping raises the flutter speed


def test_bending_torsion_flutter_state_space_matches_frequency_domain():
    """Bending-torsion blades (mu = 50, r_alpha = 0.5, x_alpha = 0.2, omega_h/omega_alpha = 0.5, axis at
    35 % chord): the isolated airfoil with Theodorsen's coefficients flutters (report 001, Section 8);
    N = 5 cascade with Whitehead's. StateSpace (least-squares fits, all four types) against the exact
    frequency-domain solution."""
    iso_fit = rs.fit_transient(rs.IsolatedAirfoil(), [0.0], axis=0.35, method="least-squares", lags=3, k_max=1.5)
    blade = rs.Rotor.bending_torsion(1, 50.0, 0.5, 0.5, static_unbalance=0.2, elastic_axis=0.35)
    ss = rs.find_flutter(blade, iso_fit, (0.1, 20.0))
    exact = rs.frequency_domain_flutter(blade, rs.IsolatedAirfoil())
    print(f"isolated bending-torsion: exact u_bar = {exact.u_bar:.4f}, k = {exact.k:.4f}; "
          f"StateSpace {ss.u_bar:.4f}, {ss.k:.4f}")
    assert abs(change(ss.u_bar, exact.u_bar)) < 0.005 and abs(change(ss.k, exact.k)) < 0.005
    assert ss.blade_motion.shape == (1, 2)
    fit5 = rs.fit_transient(CASCADE, rs.interblade_phase_angles(5), axis=0.35, method="least-squares", lags=3)
    rotor = rs.Rotor.bending_torsion(5, 50.0, 0.5, 0.5, static_unbalance=0.2, elastic_axis=0.35)
    ss = rs.find_flutter(rotor, fit5, (0.1, 20.0))
    exact = rs.frequency_domain_flutter(rotor, CASCADE)
    print(f"N = 5 bending-torsion: exact u_bar = {exact.u_bar:.4f}, k = {exact.k:.4f}; "
          f"StateSpace {ss.u_bar:.4f}, {ss.k:.4f}")
    assert abs(change(ss.u_bar, exact.u_bar)) < 0.002 and abs(change(ss.k, exact.k)) < 0.002
    assert ss.nodal_diameter == exact.nodal_diameter and ss.direction == exact.direction


def test_neutral_modes_do_not_pose_as_the_flutter_crossing():
    """Bending-torsion blades, no static unbalance, with the torsion-only Table 11: the bending modes keep
    Re p = 0 (up to round-off) at every u_bar, so the flutter point is the torsion rotor's (Section 3.2,
    beta = 40 deg forward). Regression: bracketing max Re p over all eigenvalues stopped on a scan point
    where the round-off was 0 and reported u_bar = 2.4 with a bending mode."""
    bt = rs.Rotor.bending_torsion(9, mass_ratio=NU / 0.25, radius_of_gyration=0.5, bending_frequency_ratio=0.4)
    res = rs.find_flutter(bt, FIT_11, RANGE)
    torsion = state_space_flutter("tuned")
    assert res.kind == "flutter" and res.nodal_diameter == 1 and res.direction == "forward"
    np.testing.assert_allclose([res.u_bar, res.k], [torsion.u_bar, torsion.k], rtol=1e-9)
    np.testing.assert_allclose(np.abs(res.blade_motion[:, 0]), 0.0, atol=1e-9)     # no bending in the mode


class UncoupledAero:
    """A user model whose lift and moment do not couple h and alpha: A_A = A_D = (k^2 / 2)(1 + 2 i (0.5 - k))
    (both go unstable below k = 0.5), A_B = A_C = 0."""

    def coefficients(self, k, beta=0.0, axis=0.0):
        k, beta = np.broadcast_arrays(np.asarray(k, float), np.asarray(beta, float))
        A = np.zeros(k.shape + (2, 2), complex)
        A[..., 0, 0] = A[..., 1, 1] = 0.5 * k**2 * (1 + 2j * (0.5 - k))
        return A


def test_a_pure_bending_flutter_mode_is_scaled_by_its_bending():
    """(3-37)-(3-40) for a flutter mode without torsion: a blade without static unbalance whose damped
    bending (omega_h / omega_alpha = 0.5) flutters first. The mode is h alone; it is scaled and phased by
    h / b (regression: scaling by max |alpha| ~ 1e-19 gave |h| ~ 5e18 and a phase of round-off)."""
    blade = rs.Rotor.bending_torsion(1, 10.0, 0.5, 0.5, bending_damping_ratio=0.2 / 21, elastic_axis=0.5)
    res = rs.frequency_domain_flutter(blade, UncoupledAero())
    assert res.kind == "flutter" and res.frequency == pytest.approx(0.4767, abs=1e-4)     # the bending branch
    np.testing.assert_allclose(res.blade_motion, [[1.0, 0.0]], atol=1e-9)
    np.testing.assert_allclose(res.blade_amplitude, 1.0)
    np.testing.assert_allclose(res.blade_phase, 0.0, atol=1e-12)
    # a torsion-carrying mode still refers to alpha (Section 3.4)
    assert np.abs(state_space_flutter("tuned").blade_motion).max() == pytest.approx(1.0)


# ----------------------------------------------------------------- Appendix B
def test_aerodynamic_damping_b8_beside_the_transient_decay_rate_figure_8():
    """Appendix B, Figure 8 (Table 9 is lost): zeta_A = -Im(A_D) / (nu k^2) (B8) from the exact
    coefficients at k = gamma / u_bar against the decay rate -Re p of the tuned rotor's traveling waves
    (no structural damping). 'For the important region below the flutter point the two values are
    hardly distinguishable'; they cross zero together."""
    rotor = rs.Rotor(9, NU)
    u = np.linspace(0.5, 3.0, 11)
    for fit, tol in ((least_squares_fit(), 1.5e-4), (FIT_11, 4e-4)):
        beta, p = rs.traveling_wave_eigenvalues(rotor, fit, u)
        for r in (1, 2, 3):                               # the three least stable waves
            k = p[:, r].imag / u
            zeta_exact = rs.aerodynamic_damping(CASCADE, k, beta[r], inertia_ratio=NU, axis=0.5)
            np.testing.assert_allclose(-p[:, r].real, zeta_exact, atol=tol)
    per_wave = traveling_wave_points()                  # rotor.replace(elastic_axis=0.5)
    z = rs.aerodynamic_damping(CASCADE, per_wave.k[1], per_wave.beta[1], inertia_ratio=NU, axis=0.5)
    assert abs(z) < 1e-10


def test_aerodynamic_damping_from_a_fit_is_b9_b10():
    """(B9), (B10): zeta_A of the transient coefficients (Table 11 has B2~ = 0), forward and backward."""
    k = np.array([0.2, 0.4, 0.8])
    for i, b in enumerate(FIT_11.beta):
        B1, G, g = FIT_11.B1[i, 1, 1], FIT_11.G[i, 0, 1, 1], FIT_11.g[i, 0]
        B0t, Gt = FIT_11.B0_tilde[i, 1, 1], FIT_11.G_tilde[i, 0, 1, 1]
        b9 = -(B1 * k - B0t + (k * g * G - k**2 * Gt) / (k**2 + g**2)) / (NU * k**2)
        b10 = -(B1 * k + B0t + (k * g * G + k**2 * Gt) / (k**2 + g**2)) / (NU * k**2)
        np.testing.assert_allclose(rs.aerodynamic_damping(FIT_11, k, b, inertia_ratio=NU, axis=0.5), b9,
                                   atol=1e-14)
        if b > 0:
            np.testing.assert_allclose(rs.aerodynamic_damping(FIT_11, k, 2 * np.pi - b, inertia_ratio=NU,
                                                              axis=0.5), b10, atol=1e-14)


def test_aerodynamic_damping_bending_theodorsen():
    """Report 001 (49): zeta_A = -l_hI / (2 mu) = -Im(A_A) / (mu k^2) = F(k) / (mu k) for Theodorsen."""
    k = np.array([0.1, 0.5, 1.0])
    zeta = rs.aerodynamic_damping(rs.IsolatedAirfoil(), k, 0.0, dof="bending", mass_ratio=20.0)
    np.testing.assert_allclose(zeta, np.real(rs.theodorsen(k)) / (20.0 * k), rtol=1e-12)
    with pytest.raises(ValueError, match="inertia_ratio"):
        rs.aerodynamic_damping(CASCADE, k, 0.0)
    with pytest.raises(ValueError, match="dof"):
        rs.aerodynamic_damping(CASCADE, k, 0.0, dof="plunge", inertia_ratio=NU)


# ---------------------------------------------------------------- warnings, bad input
def test_fit_range_warning_when_flutter_k_is_outside_the_fit():
    """Issue 4: a FitRangeWarning when the flutter k = gamma / u_bar (3-35) lies outside the fit's k range
    (Table 11 holds 0 <= k <= 1; the tuned flutter k = 0.40 lies outside a range cut to 0.3)."""
    narrow = FIT_11.replace(k_range=(0.0, 0.3))
    with pytest.warns(rs.FitRangeWarning, match="flutter reduced frequency"):
        rs.find_flutter(rs.Rotor(9, NU), narrow, RANGE)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        rs.find_flutter(rs.Rotor(9, NU), FIT_11, RANGE)
    # divergence happens at k = 0: a fit that does not reach down there is extrapolated (it did not warn)
    with pytest.warns(rs.FitRangeWarning, match="divergence reduced frequency"):
        rs.find_flutter(rs.Rotor(1, NU), isolated_fit().replace(k_range=(0.1, 1.0)), (0.0, 15.0))


def test_fit_range_warning_when_the_damping_of_a_fit_is_asked_outside_its_range():
    """(B9), (B10) evaluate the fit at k: outside the range it was fitted over they warn (they did not)."""
    with pytest.warns(rs.FitRangeWarning, match="k = 1.5"):
        rs.aerodynamic_damping(FIT_11, [0.5, 1.5], FIT_11.beta[1], inertia_ratio=NU, axis=0.5)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        z = rs.aerodynamic_damping(FIT_11, [[0.2], [0.9]], FIT_11.beta[[1, 2, 1]], inertia_ratio=NU, axis=0.5)
    assert z.shape == (2, 3) and z[0, 0] == z[0, 2]


def test_bad_input_raises_clear_errors():
    rotor = rs.Rotor(9, NU)
    with pytest.raises(ValueError, match="u_bar_range"):
        rs.find_flutter(rotor, FIT_11, (3.0, 1.0))
    with pytest.raises(ValueError, match="u_bar_range"):
        rs.find_flutter(rotor, FIT_11, (-1.0, 4.0))
    with pytest.raises(ValueError, match="u_bar"):
        rs.stability_locus(rotor, FIT_11, [-1.0, 2.0])
    with pytest.raises(ValueError, match="increasing"):
        rs.stability_locus(rotor, FIT_11, [2.0, 1.0])
    with pytest.raises(ValueError, match="72"):
        rs.find_flutter(rs.Rotor(5, NU), FIT_11, RANGE)
    with pytest.raises(ValueError, match="tuned"):
        rs.traveling_wave_flutter(rs.Rotor.one_blade_mistuned(9, NU, elastic_axis=0.5), CASCADE)
    with pytest.raises(ValueError, match=r"elastic_axis=eta"):                 # an exact model needs the axis
        rs.frequency_domain_flutter(rotor, CASCADE)
    rotor = rotor.replace(elastic_axis=0.5)
    # the frequency-domain solvers check their ranges too (a reversed or one-ended range was accepted, or
    # failed with an IndexError)
    for bad in ((5.0, 1.0), (1.0,), (-1.0, np.inf), (np.inf, np.inf)):
        with pytest.raises(ValueError, match="u_bar_range"):
            rs.frequency_domain_flutter(rotor, CASCADE, u_bar_range=bad)
    with pytest.raises(ValueError, match="u_bar_range"):
        rs.traveling_wave_flutter(rotor, CASCADE, u_bar_range=(2.0, 1.0))
    with pytest.raises(ValueError, match="k must be"):
        rs.frequency_domain_flutter(rotor, CASCADE, k=(0.0, 1.0))
    with pytest.raises(TypeError, match="coefficients"):
        rs.frequency_domain_flutter(rotor, FIT_11)
    with pytest.raises(TypeError, match="cm must be"):
        rs.flutter_mode(rotor, 2.0)
    with pytest.raises(ValueError, match="u_bar"):
        rs.flutter_mode(rs.cascade_matrices(rotor, FIT_11), -2.0)
    # unstable at the lower end (the 40 and 80 deg waves flutter below u_bar = 3): flagged and named, and the
    # search goes on to the genuine onset above it, the 120 deg wave's (Section 3.2: three forward waves by 5)
    with pytest.warns(RuntimeWarning, match=r"unstable already at u_bar = 3.*1 ND forward.*2 ND forward"):
        res = rs.find_flutter(rotor, FIT_11, (3.0, 6.0))
    assert res.kind == "flutter" and res.unstable_at_start and res.nodal_diameter == 3
    assert not state_space_flutter("tuned").unstable_at_start
    _, p = rs.traveling_wave_eigenvalues(rotor, FIT_11, [res.u_bar - 1e-6, res.u_bar + 1e-6])
    assert p[0, 3].real < 0 < p[1, 3].real                         # the onset of the 120 deg forward wave
    with pytest.warns(RuntimeWarning, match="unstable already"):
        assert rs.find_flutter(rotor, FIT_11, (5.0, 6.0)).kind == "unstable"      # no onset left in the range


def test_stability_locus_tells_lag_branches_from_structural_ones():
    """An isolated airfoil with three lags: 2 structural branches (+-i gamma at small u_bar) and 3 lag
    branches near -u_bar g (2-16), however many lag states outnumber the structural ones."""
    fit = rs.fit_transient(rs.IsolatedAirfoil(), [0.0], axis=0.5, method="least-squares", lags=3)
    locus = rs.stability_locus(rs.Rotor(1, NU), fit, np.linspace(0.1, 4.0, 20))
    assert locus.lag_branch.sum() == 3 and (~locus.lag_branch).sum() == 2
    assert np.all(np.abs(locus.loci[0, ~locus.lag_branch].imag) > 0.9)


# ------------------------------------------------- the lowest onset on any branch (issue 13, issue 14)
@functools.lru_cache(maxsize=None)
def fit_axis_075():
    """The converged fit (3 lags) about 75 % chord, 0 <= k <= 1."""
    return rs.fit_transient(CASCADE, rs.interblade_phase_angles(9), axis=0.75, method="least-squares", lags=3)


def test_a_wave_unstable_at_low_speed_hides_no_later_onset_every_route():
    """s/c = 1, stagger 45 deg, axis 0.75, N = 9, nu = 86.2: the 40 deg forward wave is very weakly unstable at
    low speed (zeta_A ~ -5e-6 for k > 2.2), restabilizes and flutters at u_bar = 1.848. Skipping the wave because
    it was unstable at the start of the k scan reported 2.848 at 80 deg -- non-conservative by 54 %. Every route
    gives 1.848 at 40 deg: the exact per-wave determinant (B4) (flagging the wave unstable at its start, with a
    warning), the exact mistuned-form determinant, and the StateSpace model with the converged fit over a u_bar
    range where the fit is valid (k <= 1). The determinant's crossing is checked against its equations (B8)."""
    rotor = rs.Rotor(9, NU, elastic_axis=0.75)
    with pytest.warns(RuntimeWarning, match=r"beta = 40 deg \(1 nodal diameter forward\) wave is unstable already"):
        pts = rs.traveling_wave_flutter(rotor, CASCADE)
    tw = pts.critical
    assert tw.interblade_phase_deg == pytest.approx(40.0) and pts.unstable_at_start[pts.critical_index]
    assert tw.unstable_at_start and tw.nodal_diameter == 1 and tw.direction == "forward"
    assert tw.u_bar == pytest.approx(1.848, abs=5e-4)
    onsets = [p for p in tw.neutral_points if p["beta"] == pts.beta[1]]     # restabilized, then its onset
    assert [p["onset"] for p in onsets][-1] and not onsets[0]["onset"] and onsets[0]["u_bar"] < tw.u_bar
    k, gamma = tw.k, tw.frequency
    assert abs(rs.aerodynamic_damping(CASCADE, k, tw.beta, inertia_ratio=NU, axis=0.75)) < 1e-10   # (B8)
    A_D = CASCADE.coefficients(k, tw.beta, axis=0.75)[1, 1]
    assert NU * (1 - gamma**2) == pytest.approx(2 * A_D.real / k**2 * gamma**2, rel=1e-8)     # real part of (B4)
    with pytest.warns(RuntimeWarning, match="unstable already at the lowest speed"):
        fd = rs.frequency_domain_flutter(rotor, CASCADE)
    assert fd.unstable_at_start
    for name in ("u_bar", "k", "frequency", "interblade_phase"):
        assert getattr(fd, name) == pytest.approx(getattr(tw, name), rel=1e-7), name
    assert (fd.kind, fd.nodal_diameter, fd.direction) == ("flutter", 1, "forward")
    ss = rs.find_flutter(rotor, fit_axis_075(), (1.0, 10.0))
    assert ss.u_bar == pytest.approx(tw.u_bar, rel=0.005) and ss.nodal_diameter == 1
    assert ss.direction == "forward" and not ss.unstable_at_start
    assert ss.k <= fit_axis_075().k_range[1]


def _torsion_onsets_per_wave(cascade, n_blades, nu, axis, k_lo=1e-7, k_hi=3.0):
    """Oracle for tuned torsion blades without structural damping, wave by wave: the flutter onsets are the
    zeros of Im A_D(k, beta) with negative damping (Im A_D > 0) on the low-k (high-speed) side, at
    u_bar^2 (nu k^2 + 2 Re A_D) = nu (thesis (B4) and (B8)); brentq on a fine log grid. [(u_bar, beta_deg, k)]"""
    from scipy.optimize import brentq
    ks = np.geomspace(k_lo, k_hi, 300)
    out = []
    for r in range(n_blades):
        b = 2 * np.pi * r / n_blades
        im = cascade.coefficients(ks, b, axis=axis)[:, 1, 1].imag
        for i in np.flatnonzero((im[:-1] > 0) & (im[1:] <= 0)):
            k = brentq(lambda kk: cascade.coefficients(kk, b, axis=axis)[1, 1].imag, ks[i], ks[i + 1], xtol=1e-14,
                       rtol=1e-13)
            re = cascade.coefficients(k, b, axis=axis)[1, 1].real
            if nu * k * k + 2 * re > 0:
                out.append((np.sqrt(nu / (nu * k * k + 2 * re)), 360.0 * r / n_blades, k))
    return sorted(out)


@pytest.mark.parametrize("gap_chord,stagger,n_blades,nu,axis", [(5.0, 30.0, 6, 50.0, 0.3),
                                                                 (1.82, 1.2, 11, 199.1, 0.708)])
def test_low_frequency_flutter_far_below_the_default_grid_is_found(gap_chord, stagger, n_blades, nu, axis):
    """A wrong flutter speed fixed: a forward wave whose steady moment lags its motion (Im A_D(0+, beta) > 0) flutters
    at a reduced frequency below the default grid's lowest (0.02), next to its zero-frequency limit: k = 0.0143 at
    s/c = 5, and k = 7.3e-4 at s/c = 1.82, stagger 1.2 deg. The scans stopped at k = 0.02 and reported the in-phase
    wave's divergence, 3 % and 46 % too high. The exact routes (blade space and per wave) now follow every wave down
    to k = 1e-8 and equal the wave-by-wave oracle (Im A_D = 0, thesis (B4), (B8)) to 1e-8; the StateSpace route,
    which never had a grid, agrees to its fit's 0.5 %; so does the exact flutter map."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rs.UnitWarning)               # 1.2 deg is meant: it looks like radians
        cas = rs.WhiteheadCascade(gap_chord, stagger)
    rotor = rs.Rotor(n_blades, nu, elastic_axis=axis)
    u_star, beta_star, k_star = _torsion_onsets_per_wave(cas, n_blades, nu, axis)[0]
    assert k_star < 0.02
    fd = rs.frequency_domain_flutter(rotor, cas)
    tw = rs.traveling_wave_flutter(rotor, cas).critical
    for res in (fd, tw):
        assert res.kind == "flutter" and res.direction == "forward"
        assert res.u_bar == pytest.approx(u_star, rel=1e-8) and res.k == pytest.approx(k_star, rel=1e-6)
        assert res.interblade_phase_deg == pytest.approx(beta_star)
    if n_blades == 6:
        grid = {"gap_chord": [gap_chord], "stagger_deg": [stagger]}
        assert rs.flutter_map(rotor, grid, route="exact", u_bar_range=(0.0, 30.0)).u_bar[0, 0] == pytest.approx(
            u_star, rel=1e-8)
        fit = rs.fit_transient(cas, rs.interblade_phase_angles(n_blades), axis=axis)
        ss = rs.find_flutter(rotor, fit, (1.0, 30.0))
        assert ss.u_bar == pytest.approx(u_star, rel=5e-3) and ss.interblade_phase_deg == pytest.approx(beta_star)


@pytest.mark.parametrize("stagger,axis", [(45.0, 0.25), (30.0, 0.6), (60.0, 0.4)])
def test_traveling_and_standing_wave_routes_agree_at_sampled_axes_and_staggers(stagger, axis):
    """Beyond the thesis's case (no document tabulates these): the exact per-wave determinant (report 001 /
    thesis (B4), traveling waves), its mistuned blade-space form and the standing-wave StateSpace model with a
    converged fit give the same flutter point and wave; the exact routes to 1e-7, the fitted one to the fit's
    0.5 %. Sampled staggers 30-60 deg and axes 0.25-0.6, s/c = 1, N = 6, nu = 86.2."""
    cas = rs.WhiteheadCascade(1.0, stagger)
    rotor = rs.Rotor(6, NU, elastic_axis=axis)
    kk = np.geomspace(0.05, 2.0, 60)
    tw = rs.traveling_wave_flutter(rotor, cas, k=kk).critical
    fd = rs.frequency_domain_flutter(rotor, cas, k=kk)
    fit = rs.fit_transient(cas, rs.interblade_phase_angles(6), axis=axis, method="least-squares", lags=3, n_k=21)
    ss = rs.find_flutter(rotor, fit, (0.3, 10.0))
    assert tw.kind == fd.kind == ss.kind == "flutter"
    for name in ("u_bar", "k", "frequency", "interblade_phase"):
        assert getattr(fd, name) == pytest.approx(getattr(tw, name), rel=1e-7), name
        assert getattr(ss, name) == pytest.approx(getattr(tw, name), rel=0.005), name
    assert (ss.nodal_diameter, ss.direction) == (fd.nodal_diameter, fd.direction) == (tw.nodal_diameter, tw.direction)


def test_a_coarse_scan_does_not_pick_the_wrong_mode():
    """Issue 14: find_flutter(..., n_scan=8) returned the 80 deg wave's crossing (u_bar 2.53, 2 nodal diameters)
    for the tuned rotor whose flutter is the 40 deg wave's at 2.478: the coarse grid mixed the two branches,
    which go unstable 0.05 apart between two scan points. The kernel refines such intervals; every n_scan gives
    the fine scan's answer, and so does the batched sweep."""
    fit = least_squares_fit()
    fine = rs.find_flutter(rs.Rotor(9, NU), fit, (0.5, 10.0), n_scan=201)
    assert fine.nodal_diameter == 1 and fine.direction == "forward"
    for n_scan in (3, 5, 8, 12):
        coarse = rs.find_flutter(rs.Rotor(9, NU), fit, (0.5, 10.0), n_scan=n_scan)
        assert coarse.u_bar == pytest.approx(fine.u_bar, abs=1e-8), n_scan
        assert coarse.nodal_diameter == 1
    sweep = rs.flutter_sweep(rs.Rotor(9, NU), fit, np.ones((1, 9)), (0.5, 10.0), n_scan=8)
    assert sweep.u_bar[0] == pytest.approx(fine.u_bar, abs=1e-8)
    # the neutral points list the 80 deg wave's onset right above
    onsets = [p["u_bar"] for p in fine.neutral_points if p["onset"]]
    assert onsets[0] == pytest.approx(fine.u_bar) and 0 < onsets[1] - onsets[0] < 0.1


@functools.lru_cache(maxsize=None)
def mirrored_fit():
    """The converged fit of the mirrored cascade, stagger -45 deg (midchord, N = 9)."""
    return rs.fit_transient(rs.WhiteheadCascade(1.0, -45.0), rs.interblade_phase_angles(9), axis=0.5,
                            method="least-squares", lags=3)


@pytest.mark.parametrize("stagger,direction", [(45.0, "forward"), (-45.0, "backward")])
def test_one_result_type_the_same_fields_and_values_from_every_route(stagger, direction):
    """Issue 13: the same tuned rotor through the standing-wave StateSpace analysis (find_flutter), the exact
    traveling-wave determinant (traveling_wave_flutter) and its blade-space form (frequency_domain_flutter)
    gives one FlutterResult with the same fields and values: nodal diameter, direction, interblade phase,
    wave index, blade motion. Stagger -45 deg mirrors the thesis's cascade (A(k, beta; -xi) = A(k, -beta; xi)):
    the backward 40 deg wave flutters, at the same speed."""
    rotor = rs.Rotor(9, NU, elastic_axis=0.5)
    if stagger > 0:                                     # the same calls the other tests make, made once
        ss, fd = state_space_flutter("tuned", "least squares"), exact_flutter("tuned")
    else:
        ss = rs.find_flutter(rotor, mirrored_fit(), RANGE)
        fd = rs.frequency_domain_flutter(rotor, rs.WhiteheadCascade(1.0, stagger))
    tw = traveling_wave_points(stagger).critical
    assert type(ss) is type(tw) is type(fd) is rs.FlutterResult
    assert ss.as_dict().keys() == tw.as_dict().keys() == fd.as_dict().keys()
    for r in (ss, tw, fd):
        assert (r.kind, r.nodal_diameter, r.direction, r.unstable_at_start) == ("flutter", 1, direction, False)
        assert r.wave_index == (1 if stagger > 0 else 8)
        assert r.interblade_phase_deg == pytest.approx(40.0 if stagger > 0 else -40.0)
    for name in ("u_bar", "k", "frequency"):
        assert getattr(fd, name) == pytest.approx(getattr(tw, name), rel=1e-9), name
        assert getattr(ss, name) == pytest.approx(getattr(tw, name), rel=0.002), name       # the fit's error
    for a, b in ((ss, tw), (fd, tw)):
        np.testing.assert_allclose(a.blade_amplitude, b.blade_amplitude, atol=1e-8)
        np.testing.assert_allclose(np.exp(1j * a.blade_phase), np.exp(1j * b.blade_phase), atol=1e-8)
    assert ss.method == "state-space" and tw.method == "traveling-wave" and fd.method == "frequency-domain"
    # the mirror image flutters at the same speed (exact routes)
    other = traveling_wave_points(-stagger).critical
    assert other.u_bar == pytest.approx(tw.u_bar, rel=1e-10)
    assert other.interblade_phase == pytest.approx(-tw.interblade_phase, abs=1e-12)


@pytest.mark.parametrize("n_blades", [8, 9])
def test_tuned_rotors_solved_by_nodal_diameter_blocks_match_the_full_state_matrix(n_blades):
    """find_flutter solves a tuned rotor nodal diameter by nodal diameter (the state matrix is block diagonal,
    thesis (3-15)-(3-21)); the crossing kernel on the full matrix's eigenvalues finds the same onset (odd N, and
    even N with its standing N/2 wave), and the blocks' eigenvalues are the full matrix's."""
    from rotor_ss.flutter import block_eigenvalues, state_space_crossings
    from rotor_ss.model import cascade_matrices
    rotor = rs.Rotor(n_blades, NU, elastic_axis=0.5)
    fit = rs.fit_transient(CASCADE45, rs.interblade_phase_angles(n_blades), axis=0.5, method="three-point")
    res = rs.find_flutter(rotor, fit)
    cm = cascade_matrices(rotor, fit)
    grid = np.linspace(0.01, 10.0, 41)
    full = state_space_crossings(cm, grid)["crossings"]
    onset = full["x"][full["onset"]].min()
    assert res.found and res.u_bar == pytest.approx(onset, rel=1e-9)
    A = cm.state_matrix(np.array([0.5, res.u_bar]))
    blocks = np.sort_complex(block_eigenvalues(cm)(A))
    whole = np.sort_complex(np.linalg.eigvals(A))
    assert np.allclose(blocks, whole, atol=1e-9)


def test_a_wide_speed_range_still_finds_the_flutter_at_low_speed():
    """A wrong flutter speed fixed: u_bar_range (0, 1e4) scanned 41 linear points from u_bar = 10 in steps of 250,
    and the thesis rotor (flutter at 2.478, Section 3.2) came back as divergence at 13.3; (0, 1e6) as unstable.
    find_flutter, flutter_sweep and flutter_map now give the flutter of the default range for any u_max."""
    rotor = rs.Rotor(9, NU, elastic_axis=0.5)
    fit = thesis_fit()
    want = rs.find_flutter(rotor, fit, (0.0, 10.0))
    for u_max in (1e4, 1e6):
        res = rs.find_flutter(rotor, fit, (0.0, u_max))
        assert res.kind == "flutter" and res.u_bar == pytest.approx(want.u_bar, rel=1e-9)
    sweep = rs.flutter_sweep(rotor, fit, np.ones((1, 9)), u_bar_range=(0.0, 1e4))
    assert sweep.u_bar[0] == pytest.approx(want.u_bar, rel=1e-9)
    with pytest.raises(ValueError, match=r"xtol must be a tolerance within"):
        rs.frequency_domain_flutter(rotor, CASCADE, xtol=1e300)
