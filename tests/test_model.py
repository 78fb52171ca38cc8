"""Blade rows as control.StateSpace models: thesis (3-1)-(3-34), (2-28)-(2-42), Appendix C."""

import control
import numpy as np
import pytest

import rotor_ss as rs

from .data.thesis_tables import NU, SECTION_3_1_MIDCHORD, TABLE_2, table_11_arrays, transient_arrays

FIT_11 = rs.TransientAero.from_table(**table_11_arrays(), axis=0.5)
FIT_2 = rs.TransientAero.from_table(**transient_arrays(TABLE_2))          # leading edge, all four types


def fit_2_at(n_blades, axis=0.5):
    """Table 2 interpolated to the angles of N blades and moved to the axis (how Table 11 was made)."""
    return FIT_2.transfer_axis(axis).interpolate(rs.interblade_phase_angles(n_blades))


def isolated_fit():
    """Thesis Section 3.1: Table 5 (fitted Theodorsen) moved to midchord, type D."""
    s = SECTION_3_1_MIDCHORD
    return rs.TransientAero.from_table([0.0], B2=[s["B2"]], B1=[s["B1"]], B0=[s["B0"]], G=[s["G"]],
                                       g=[s["g0"]], axis=0.5)


def direct_response(rotor, fit, u_bar, gamma):
    """Blade receptance from a direct complex solve: [-gamma^2 M + i gamma C + K - 2 u^2 E(k)]^-1, with
    E = F diag(A(beta_r)) F^-1 built from the fit's harmonic coefficients A+ (A- for r > N/2), (2-4)."""
    n, d = rotor.n_blades, rotor.n_dof
    k = gamma / u_bar
    A_plus, A_minus = fit.select(rs.interblade_phase_angles(n)).approximate([k], warn=False)
    dofs = [1] if d == 1 else [0, 1]
    A = np.empty((n, d, d), dtype=complex)
    for r in range(n):
        rr = r if 2 * r <= n else n - r
        src = A_plus if 2 * r <= n else A_minus
        A[r] = src[rr, 0][np.ix_(dofs, dofs)]
    E = rs.blade_operator(A, matrix=True)
    Ms, Cs, Ks = rotor.structural_matrices()
    Z = -2 * u_bar**2 * E
    for j in range(n):
        sl = slice(j * d, (j + 1) * d)
        Z[sl, sl] += -gamma**2 * Ms[j] + 1j * gamma * Cs[j] + Ks[j]
    return np.linalg.inv(Z)


def assert_same_set(actual, expected, atol):
    """Two sets of eigenvalues equal up to order (optimal matching, robust to ties)."""
    from scipy.optimize import linear_sum_assignment
    actual, expected = np.ravel(actual), np.ravel(expected)
    assert actual.shape == expected.shape
    rows, cols = linear_sum_assignment(np.abs(actual[:, None] - expected[None, :]))
    np.testing.assert_allclose(actual[rows], expected[cols], atol=atol, rtol=0)


def grouped(H, n, d):
    """Reorder an interleaved blade matrix to the grouped order of the StateSpace signals."""
    order = np.array([j * d + a for a in range(d) for j in range(n)])
    return H[np.ix_(order, order)]


def test_state_space_signals_and_sizes():
    """N = 9, Table 11: 9 coordinates, 9 rates and 8 lag states (the beta = 0 lag has no residue)."""
    sys = rs.cascade_ss(rs.Rotor(9, NU), FIT_11, u_bar=2.0)
    assert isinstance(sys, control.StateSpace) and sys.isctime() and sys.dt == 0
    assert sys.nstates == 26 and sys.ninputs == 9 and sys.noutputs == 9
    assert np.isrealobj(sys.A) and np.isrealobj(sys.B)
    assert sys.input_labels[0] == "m[0]" and sys.output_labels[8] == "alpha[8]"
    assert sys.state_labels[:3] == ["q_c[0]", "q_c[1]", "q_s[1]"]
    assert "q_c_dot[1]" in sys.state_labels and "Y0_q_s[4]" in sys.state_labels
    assert "Y0_q_c[0]" not in sys.state_labels
    assert all("." not in name for name in sys.state_labels + sys.input_labels + sys.output_labels)
    both = rs.cascade_ss(rs.Rotor(9, NU), FIT_11, 2.0, outputs=("blade", "blade_rate", "modal"))
    assert both.output_labels[9] == "alpha_dot[0]" and both.output_labels[18] == "q_c[0]"


def test_isolated_airfoil_poles_are_roots_of_the_cubic_3_8():
    """Thesis (3-8) with coefficient C corrected (seeds/README): gamma^2 nu, not 2 gamma^2 nu."""
    s = SECTION_3_1_MIDCHORD
    B2, B1, B0, G1, g0 = s["B2"], s["B1"], s["B0"], s["G"], s["g0"]
    nu, gam, zeta = NU, 1.0, 0.02
    rotor = rs.Rotor(1, nu, gam, zeta)
    for u in (0.5, 2.0, 4.0):
        A = nu - 2 * B2
        B = nu * g0 * u + 2 * zeta * nu * gam - 2 * B2 * g0 * u - 2 * B1 * u
        C = 2 * u * zeta * gam * nu * g0 + gam**2 * nu - 2 * (B1 * g0 + B0 + G1) * u**2
        D = nu * u * g0 * gam**2 - 2 * B0 * g0 * u**3
        roots = np.sort_complex(np.roots([A, B, C, D]))
        poles = np.sort_complex(rs.cascade_ss(rotor, isolated_fit(), u).poles())
        np.testing.assert_allclose(poles, roots, rtol=1e-10, atol=1e-12)
    # with the printed 2 gamma^2 nu the zero-speed frequency would be sqrt(2) instead of 1
    printed = np.roots([nu - 2 * B2, 0.0, 2 * nu, 0.0])
    assert np.isclose(np.abs(printed).max(), np.sqrt(2 * nu / (nu - 2 * B2)))


def test_zero_speed_eigenvalues_are_the_blade_frequencies():
    """u_bar = 0: +-i gamma_j; damped -zeta gamma +- i gamma sqrt(1 - zeta^2). The fit's apparent mass
    B2 still acts at u_bar = 0 (still air); without it the roots are the bare blade frequencies."""
    gamma = np.array([1.03, 0.98, 1.0, 1.05, 0.94])
    zeta = np.array([0.0, 0.01, 0.02, 0.0, 0.05])
    no_mass = FIT_2.replace(B2=np.zeros_like(FIT_2.B2), B2_tilde=np.zeros_like(FIT_2.B2))
    fit = no_mass.transfer_axis(0.5).interpolate(rs.interblade_phase_angles(5))
    rotor = rs.Rotor(5, NU / gamma**2, gamma, zeta)
    poles = rs.cascade_ss(rotor, fit, 0.0).poles()
    osc = np.sort_complex(poles[np.abs(poles) > 1e-9])
    expected = np.concatenate([-zeta * gamma + 1j * s * gamma * np.sqrt(1 - zeta**2) for s in (1, -1)])
    assert_same_set(osc, expected, 1e-12)
    # with the apparent mass: tuned, p = +-i gamma sqrt(nu / (nu - 2 B2_r)) per nodal diameter
    tuned = rs.cascade_matrices(rs.Rotor(9, NU), FIT_11)
    lam = tuned.eigenvalues(0.0)
    w = np.sort(lam.imag[lam.imag > 1e-9])
    B2 = FIT_11.B2[:, 1, 1]
    expected = np.sort(np.sqrt(NU / (NU - 2 * B2[[0, 1, 1, 2, 2, 3, 3, 4, 4]])))
    np.testing.assert_allclose(w, expected, rtol=1e-12)


@pytest.mark.parametrize("case", ["tuned9", "one9", "alt9", "random5_bt", "even4", "even6_bt", "two", "single"])
def test_frequency_response_equals_direct_complex_solve(case):
    """The StateSpace transfer function at s = i gamma equals the direct solve of the harmonic blade
    equations with the fit's traveling-wave coefficients (2-4), (C-10): it checks the standing-wave
    assembly, the tilde signs of (2-23) and the lag states at once."""
    if case == "tuned9":
        rotor, fit = rs.Rotor(9, NU, damping_ratio=0.01), FIT_11
    elif case == "one9":
        rotor, fit = rs.Rotor.one_blade_mistuned(9, NU), FIT_11
    elif case == "alt9":
        rotor, fit = rs.Rotor.alternate_mistuned(9, NU, damping_ratio=0.005), FIT_11
    elif case == "random5_bt":
        rotor = rs.Rotor.bending_torsion(5, 40.0, 0.5, 0.6, static_unbalance=0.15, damping_ratio=0.01)
        rotor = rotor.mistune(rs.random_frequencies(5, 0.03, seed=3))
        fit = fit_2_at(5, 0.4)
    elif case == "even4":
        rotor, fit = rs.Rotor.alternate_mistuned(4, NU), fit_2_at(4)
    elif case == "even6_bt":
        rotor = rs.Rotor.bending_torsion(6, 30.0, 0.6, 0.5, static_unbalance=-0.1, bending_damping_ratio=0.01)
        fit = fit_2_at(6, 0.35)
    elif case == "two":
        rotor, fit = rs.Rotor(2, [NU, 0.9 * NU], [1.0, 1.04], 0.01), fit_2_at(2)
    else:
        rotor, fit = rs.Rotor(1, NU, 1.0, 0.01), isolated_fit()
    u, gamma = 2.3, 0.93
    sys = rs.cascade_ss(rotor, fit, u)
    H = sys(1j * gamma)
    H = H.reshape(sys.noutputs, sys.ninputs)
    direct = grouped(direct_response(rotor, fit, u, gamma), rotor.n_blades, rotor.n_dof)
    np.testing.assert_allclose(H, direct, rtol=1e-9, atol=1e-12 * np.abs(direct).max())


def test_cyclic_relabeling_leaves_eigenvalues_unchanged():
    """A mistuned rotor relabelled j -> j + s has the same eigenvalues (odd and even N)."""
    for n, fit in ((9, FIT_11), (6, fit_2_at(6))):
        rotor = rs.Rotor.random_mistuned(n, NU, std=0.03, seed=11, damping_ratio=0.01)
        base = np.sort_complex(rs.cascade_matrices(rotor, fit).eigenvalues(3.0))
        for shift in (1, 4):
            other = np.sort_complex(rs.cascade_matrices(rotor.cyclic_shift(shift), fit).eigenvalues(3.0))
            assert_same_set(other, base, 1e-10)


@pytest.mark.parametrize("n, fit", [(9, FIT_11), (6, None), (1, None)])
def test_nodal_diameter_blocks_carry_the_full_models_eigenvalues(n, fit):
    """(3-15)-(3-21): the tuned rotor decouples by nodal diameter; the union of the blocks' poles is the
    full model's set."""
    fit = fit or (fit_2_at(n) if n > 1 else isolated_fit())
    rotor = rs.Rotor(n, NU, damping_ratio=0.003)
    u = 3.1
    full = np.sort_complex(rs.cascade_ss(rotor, fit, u).poles())
    blocks = [rs.nodal_diameter_ss(rotor, fit, u, r) for r in range(n // 2 + 1)]
    assert blocks[0].state_labels[0] == "q_c[0]"
    if n > 2:
        assert blocks[1].output_labels == ["q_c[1]", "q_s[1]"]
    parts = np.sort_complex(np.concatenate([b.poles() for b in blocks]))
    assert_same_set(parts, full, 1e-10)
    with pytest.raises(ValueError, match="tuned"):
        rs.nodal_diameter_ss(rs.Rotor.one_blade_mistuned(max(n, 2), NU), fit if n > 1 else FIT_11, u, 0)


def test_standing_waves_reduce_to_traveling_waves_appendix_c():
    """Appendix C: q_c = a, q_s = +-i a turns the standing-wave pair into the forward and backward
    traveling-wave systems; their eigenvalues together are the pair's, and the forward system's
    harmonic response carries A+(k) of (C-10)."""
    rotor = rs.Rotor(9, NU)
    u = 2.7
    for r in range(1, 5):
        block = np.sort_complex(rs.nodal_diameter_ss(rotor, FIT_11, u, r).poles())
        fwd = np.linalg.eigvals(rs.traveling_wave_matrices(rotor, FIT_11, u, r, +1))
        bwd = np.linalg.eigvals(rs.traveling_wave_matrices(rotor, FIT_11, u, r, -1))
        assert_same_set(np.concatenate([fwd, bwd]), block, 1e-10)
        assert_same_set(bwd, np.conj(fwd), 1e-12)
    # harmonic response of the forward system of r = 2 (states a, a', Y): a = m / Z(gamma)
    gamma = 0.9
    A = rs.traveling_wave_matrices(rotor, FIT_11, u, 2, +1)
    B = np.zeros(A.shape[0])
    B[1] = 1.0 / (NU - 2 * FIT_11.B2[2, 1, 1])
    a = np.linalg.solve(1j * gamma * np.eye(A.shape[0]) - A, B)[0]
    A_plus, _ = FIT_11.approximate([gamma / u])
    np.testing.assert_allclose(1 / a, NU * (1 - gamma**2) - 2 * u**2 * A_plus[2, 0, 1, 1], rtol=1e-12)


def test_physical_time_with_omega_0():
    """With omega_0 the model runs in t: poles scale by omega_0, rates are d/dt."""
    rotor = rs.Rotor.one_blade_mistuned(9, NU)
    w0 = 2 * np.pi * 150.0
    tau = rs.cascade_ss(rotor, FIT_11, 2.0, outputs=("blade", "blade_rate"))
    t = rs.cascade_ss(rotor, FIT_11, 2.0, outputs=("blade", "blade_rate"), omega_0=w0)
    assert_same_set(t.poles(), w0 * tau.poles(), 1e-8 * w0)
    Ht = t(1j * w0 * 0.95).reshape(18, 9)
    Htau = tau(1j * 0.95).reshape(18, 9)
    np.testing.assert_allclose(Ht[:9], Htau[:9], rtol=1e-7, atol=1e-8 * np.abs(Htau[:9]).max())
    np.testing.assert_allclose(Ht[9:], w0 * Htau[9:], rtol=1e-7, atol=1e-8 * w0 * np.abs(Htau[9:]).max())


def test_any_number_of_lags_only_active_ones_make_states():
    """Two lags; the second carries residues only at beta = 80 deg: 2 + 2 + 2 x 8 ... states."""
    a = table_11_arrays()
    G = np.stack([a["G"], np.where(np.isclose(np.rad2deg(a["beta"]), 80), 0.02, 0.0)], axis=1)
    g = np.stack([a["g"], np.where(a["g"] > 0, 1.5, 0.0)], axis=1)
    Gt = np.stack([a["G_tilde"], np.zeros(5)], axis=1)
    fit = rs.TransientAero.from_table(a["beta"], a["B2"], a["B1"], a["B0"], G=G, g=g, B2_tilde=a["B2_tilde"],
                                      B1_tilde=a["B1_tilde"], B0_tilde=a["B0_tilde"], G_tilde=Gt, axis=0.5)
    cm = rs.cascade_matrices(rs.Rotor(9, NU), fit)
    assert cm.n_lag_states == 8 + 2
    assert "Y1_q_c[2]" in cm.lag_names and "Y1_q_c[1]" not in cm.lag_names
    rotor = rs.Rotor.one_blade_mistuned(9, NU)
    sys = rs.cascade_ss(rotor, fit, 1.7)
    H = sys(1j * 0.97).reshape(9, 9)
    np.testing.assert_allclose(H, direct_response(rotor, fit, 1.7, 0.97), rtol=1e-9)


def test_batched_state_matrices_equal_one_at_a_time():
    """(3-29), (3-32)-(3-34) for many u_bar at once equal the StateSpace model built at each u_bar."""
    cm = rs.cascade_matrices(rs.Rotor.alternate_mistuned(9, NU), FIT_11)
    u = np.linspace(0.0, 5.0, 7)
    A = cm.state_matrix(u)
    assert A.shape == (7, 26, 26)
    for i, ui in enumerate(u):
        np.testing.assert_allclose(A[i], rs.cascade_ss(rs.Rotor.alternate_mistuned(9, NU), FIT_11, ui).A,
                                   atol=1e-14)
    M, C, K, G, H = cm.second_order(u)
    assert M.shape == (9, 9) and C.shape == K.shape == (7, 9, 9) and G.shape == (7, 9, 8)


def test_many_rotors_stacked_in_one_array():
    """Issue 8: the state matrices of many rotors (and u_bar values) in one array, equal to one at a time."""
    rotors = [rs.Rotor.random_mistuned(9, NU, 0.02, seed=s, damping_ratio=0.004) for s in range(6)]
    A, cm = rs.batch_state_matrices(rotors, FIT_11, [1.0, 2.5, 4.0])
    assert A.shape == (6, 3, 26, 26)
    A1, _ = rs.batch_state_matrices(rotors, FIT_11, 2.5)
    assert A1.shape == (6, 26, 26)
    B = cm.input_matrix(structure=cm.structure_of(rotors))
    for i, rotor in enumerate(rotors):
        sys = rs.cascade_ss(rotor, FIT_11, 2.5)
        np.testing.assert_allclose(A[i, 1], sys.A, atol=1e-13)
        np.testing.assert_allclose(A1[i], sys.A, atol=1e-13)
        np.testing.assert_allclose(B[i], sys.B, atol=1e-13)
    with pytest.raises(ValueError, match="N = 9"):
        rs.batch_state_matrices([rs.Rotor(9, NU), rs.Rotor(5, NU)], FIT_11, 1.0)


def test_blade_space_aero_influence_coefficients():
    """(5-7)-(5-14): in blade coordinates the airload operators are circulant (cyclic symmetry) and at
    harmonic motion rebuild E(k) = F diag(A(beta_r)) F^-1."""
    fit = fit_2_at(5, 0.5)
    rotor = rs.Rotor.bending_torsion(5, 40.0, 0.5, 0.6, static_unbalance=0.1)
    aero = rs.cascade_matrices(rotor, fit).blade_space_aero()
    shift = np.roll(np.eye(10), 2, axis=0)                        # blade j -> j + 1 (2 dofs per blade)
    for name in ("E2", "E1", "E0"):
        np.testing.assert_allclose(shift @ aero[name] @ shift.T, aero[name], atol=1e-12)
    u, gamma = 2.0, 0.9
    p = 1j * gamma / u
    lag = aero["J"] @ np.diag(p / (p + aero["lag_roots"])) @ aero["L_x"]
    E = aero["E2"] * p**2 + aero["E1"] * p + aero["E0"] + lag
    Ms, Cs, Ks = rotor.structural_matrices()
    Z = -2 * u**2 * E
    for j in range(5):
        Z[2 * j:2 * j + 2, 2 * j:2 * j + 2] += -gamma**2 * Ms[j] + Ks[j]
    np.testing.assert_allclose(np.linalg.inv(Z), direct_response(rotor, fit, u, gamma), rtol=1e-9)


def test_interconnect_by_signal_names():
    """Blade angles and rates as outputs, moments as inputs: closing m[j] = -2 zeta gamma nu alpha_dot[j]
    through control.interconnect gives the poles of the rotor with structural damping zeta."""
    zeta = 0.02
    rotor = rs.Rotor.one_blade_mistuned(9, NU)
    blades = rs.cascade_ss(rotor, FIT_11, 2.5, outputs=("blade", "blade_rate"), name="blades")
    gain = np.diag(-2 * zeta * rotor.frequency_ratio * rotor.inertia_ratio)
    damper = control.ss([], [], [], gain, inputs=[f"alpha_dot[{j}]" for j in range(9)],
                        outputs=[f"m[{j}]" for j in range(9)], name="damper")
    closed = control.interconnect([blades, damper], inputs=[], outputs=[f"alpha[{j}]" for j in range(9)])
    damped = rs.cascade_ss(rotor.replace(damping_ratio=zeta), FIT_11, 2.5)
    assert_same_set(closed.poles(), damped.poles(), 1e-10)


def test_engine_order_inputs_4_6():
    """(4-6), (4-7): the inputs eo_cos, eo_sin act as the blade moments m* = T (eo_cos, eo_sin)."""
    sys = rs.cascade_ss(rs.Rotor(9, NU), FIT_11, 2.0, engine_order=1)
    assert sys.input_labels[-2:] == ["eo_cos", "eo_sin"]
    T = rs.engine_order_matrix(9, 1)
    np.testing.assert_allclose(sys.B[:, -2:], sys.B[:, :9] @ T, atol=1e-14)


def test_bending_torsion_with_torsion_only_aerodynamics_decouples():
    """A torsion-only fit (Table 11) and no static unbalance: the torsion poles equal the torsion model's
    and the bending dof keeps its structural roots +-i omega_h/omega_0."""
    bt = rs.Rotor.bending_torsion(9, mass_ratio=NU / 0.25, radius_of_gyration=0.5, bending_frequency_ratio=0.4)
    u = 3.0
    poles = np.sort_complex(rs.cascade_ss(bt, FIT_11, u).poles())
    torsion = rs.cascade_ss(rs.Rotor(9, NU), FIT_11, u).poles()
    expected = np.sort_complex(np.concatenate([torsion, np.full(9, 0.4j), np.full(9, -0.4j)]))
    assert_same_set(poles, expected, 1e-9)
    sys = rs.cascade_ss(bt, FIT_11, u)
    assert sys.input_labels[:2] == ["f[0]", "f[1]"] and sys.input_labels[9] == "m[0]"
    assert sys.output_labels[0] == "h[0]" and sys.output_labels[9] == "alpha[0]"
    assert "alpha_c[1]" in sys.state_labels and "h_s[4]" in sys.state_labels


def test_bending_torsion_zero_speed_coupled_frequencies():
    """u_bar = 0 without apparent mass: det(K - w^2 M) = 0 of the blade with static unbalance."""
    bt = rs.Rotor.bending_torsion(3, 40.0, 0.5, 0.6, static_unbalance=0.2)
    fit = FIT_2.replace(B2=np.zeros_like(FIT_2.B2), B2_tilde=np.zeros_like(FIT_2.B2)).interpolate(
        rs.interblade_phase_angles(3))
    poles = rs.cascade_ss(bt, fit, 0.0).poles()
    w = np.sort(poles.imag[poles.imag > 1e-9])
    M, _, K = bt.structural_matrices()
    w2 = np.sort(np.linalg.eigvals(np.linalg.solve(M[0], K[0])).real)
    np.testing.assert_allclose(w, np.repeat(np.sqrt(w2), 3), rtol=1e-10)


def test_bad_input_raises_clear_errors():
    rotor = rs.Rotor(9, NU)
    with pytest.raises(ValueError, match="u_bar"):
        rs.cascade_ss(rotor, FIT_11, -1.0)
    with pytest.raises(ValueError, match="72"):
        rs.cascade_ss(rs.Rotor(5, NU), FIT_11, 1.0)          # Table 11 holds 0, 40, ..., 160 deg
    with pytest.raises(TypeError, match="TransientAero"):
        rs.cascade_ss(rotor, rs.WhiteheadCascade(1.0, 45.0), 1.0)
    with pytest.raises(TypeError, match="Rotor"):
        rs.cascade_ss(9, FIT_11, 1.0)
    with pytest.raises(ValueError, match="outputs"):
        rs.cascade_ss(rotor, FIT_11, 1.0, outputs="velocity")
    with pytest.raises(ValueError, match="omega_0"):
        rs.cascade_ss(rotor, FIT_11, 1.0, omega_0=-3.0)
    with pytest.raises(TypeError, match="elastic_axis"):         # float('abc') used to speak for it
        rs.Rotor(9, NU, elastic_axis="abc")
    with pytest.raises(ValueError, match="r must be"):
        rs.nodal_diameter_ss(rotor, FIT_11, 1.0, 5)
    with pytest.raises(ValueError, match=r"nodal_diameters must be integers 0..4 for N = 9; got \[7\]"):
        rs.cascade_matrices(rotor, FIT_11, nodal_diameters=[7])


def test_the_rotor_owns_the_elastic_axis():
    """Issue 13: the elastic axis is given once, with the structure. A fit about another axis is moved there
    exactly (the transfer formulas after thesis (2-33) are algebraic: the same model as the fit transferred by
    hand); without an axis the rotor takes the fit's, as the contract's cascade_ss(rotor, fit, u) always did."""
    fit_le = FIT_2.interpolate(rs.interblade_phase_angles(9))                  # Table 2: about the leading edge
    assert fit_le.axis == 0.0
    moved = rs.cascade_ss(rs.Rotor(9, NU, elastic_axis=0.5), fit_le, 2.0)
    by_hand = rs.cascade_ss(rs.Rotor(9, NU), fit_le.transfer_axis(0.5), 2.0)
    for name in "ABCD":
        np.testing.assert_allclose(getattr(moved, name), getattr(by_hand, name), atol=1e-13)
    as_given = rs.cascade_ss(rs.Rotor(9, NU), fit_le, 2.0)                       # no axis: the fit's
    assert not np.allclose(as_given.A, moved.A)
    assert rs.cascade_matrices(rs.Rotor(9, NU, elastic_axis=0.5), fit_le).axis == 0.5
    assert rs.cascade_matrices(rs.Rotor(9, NU), fit_le).axis == 0.0
    # mistuning keeps the axis; so does the tuned twin
    rotor = rs.Rotor.alternate_mistuned(9, NU, 1.05, elastic_axis=0.35)
    assert rotor.elastic_axis == 0.35 and rs.tuned_twin(rotor).elastic_axis == 0.35
    assert "elastic_axis=0.35" in repr(rotor)
