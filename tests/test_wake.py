"""Wake and distortion forcing (rotor_ss.wake): engine order -> (beta, k), gust loads, the quasi-steady map.

Oracles: the engine-order matrix T of thesis (4-7) and Table 8 (typed in below), the quasi-steady criterion
(4-2) of rotor_ss.aero.kussner, the incidence coefficients A(0, beta) (a frozen gust is an incidence change),
Sears' closed form, and the k -> 0 rate.
"""

import numpy as np
import pytest

import rotor_ss as rs
from rotor_ss.multiblade import engine_order_matrix, standing_wave_basis, traveling_wave_basis
from rotor_ss.wake import (FORCING_MODELS, GustForcing, check_forcing_model, gust_forcing, quasi_steady_map,
                           wake_excitation)

#: Thesis Table 8 (N = 9): the engine orders that excite each structural mode r of a tuned rotor.
TABLE_8 = {0: [0, 9, 18, 27], 1: [1, 8, 10, 17, 19, 26, 28], 2: [2, 7, 11, 16, 20, 25, 29],
           3: [3, 6, 12, 15, 21, 24, 30], 4: [4, 5, 13, 14, 22, 23, 31]}


@pytest.fixture(scope="module")
def gust45(cascade45):
    return gust_forcing(cascade45, flow_angle_deg=1.0)


# --------------------------------------------------------------------------------------- signs
def test_wake_phase_is_the_engine_order_pattern_of_4_7_and_table_8():
    """beta = -2 pi n / N: blade j's exp(i j beta) is T_j {1, -i} of (4-9); r and direction as Table 8, (4-12)."""
    N = 9
    j = np.arange(N)
    for r, orders in TABLE_8.items():
        for n in orders:
            ex = wake_excitation(N, n)
            T = engine_order_matrix(N, n)
            np.testing.assert_allclose(np.exp(1j * j * ex.interblade_phase), T[:, 0] - 1j * T[:, 1], atol=1e-12)
            assert ex.nodal_diameter == r
            assert -np.pi < ex.interblade_phase <= np.pi
            m = n % N
            want = "standing" if m == 0 else ("backward" if 2 * m < N else "forward")
            assert ex.direction == want
            assert (ex.interblade_phase < 0) == (want == "backward")
            assert np.isclose(np.exp(2j * np.pi * ex.wave_index / N), np.exp(1j * ex.interblade_phase))


def test_gust_loads_excite_exactly_the_nodal_diameter_of_4_11(gust45):
    """The gust load vector has one traveling wave (r = -n mod N) and, in standing waves, only the columns
    of the nodal diameter that the quasi-steady pattern P^T T excites (4-11), (4-12), for even N too."""
    for N in (9, 8):
        P = standing_wave_basis(N)
        F = traveling_wave_basis(N)
        for n in (1, 3, 4, 7, 11, 2 * N):
            loads = gust45.blade_loads(np.array([0.8]), 2.0, N, n, axis=0.5)[0]         # (N,)
            content = np.abs(F.conj().T @ loads) / N
            wave = (-n) % N
            assert np.argmax(content) == wave
            assert np.all(np.delete(content, wave) < 1e-12 * content[wave])
            T = engine_order_matrix(N, n)
            qs = np.abs(P.T @ (T @ np.array([1.0, -1j])))
            gust = np.abs(P.T @ loads)
            np.testing.assert_array_equal(qs > 1e-9, gust > 1e-9 * gust.max())


def test_reduced_frequency_and_4_2_criterion_agree_with_quasi_steady_check():
    """k = n / (R / b) (U = Omega R as in (4-2)): pi / k semichords per half-cycle, valid iff R / b >= 20 n / pi."""
    for n in (1, 2, 5):
        for rb in (3.0, 6.4, 11.0, 12.7, 40.0):
            ex = wake_excitation(9, n, radius_over_semichord=rb)
            check = rs.quasi_steady_check(rb, n, warn=False)
            assert ex.k == pytest.approx(n / rb, rel=1e-15)
            assert ex.semichords_per_half_cycle == pytest.approx(check.semichords_per_half_cycle, rel=1e-13)
            assert ex.quasi_steady_valid == check.valid
    # thesis Section 4.1, NASA Test Rotor 12, R / b = 11: n = 1 quasi-steady, n = 2 not
    assert wake_excitation(9, 1, radius_over_semichord=11.0).quasi_steady_valid
    assert not wake_excitation(9, 2, radius_over_semichord=11.0).quasi_steady_valid
    ex = wake_excitation(9, 3, radius_over_semichord=11.0, velocity_ratio=np.sqrt(2.0))
    assert ex.k == pytest.approx(3 / (11 * np.sqrt(2.0)))
    assert ex.frequency(2.5) == pytest.approx(2.5 * ex.k)
    assert wake_excitation(9, 4, reduced_frequency=0.3).k == 0.3
    assert wake_excitation(9, 0, radius_over_semichord=5.0).k == 0.0


# ------------------------------------------------------------------------------------ the loads
def test_frozen_gust_loads_are_the_incidence_loads(cascade45, gust45):
    """k -> 0: m_j = 2 u^2 w_hat A_D(0, beta) e^{i j beta}, f_j likewise with A_B (a frozen gust is an incidence
    change; A from ``coefficients``, the gust from ``gust_coefficients``), and the quasi-steady f_bar of (4-8)."""
    N, u, axis = 9, 1.7, 0.5
    for n in (1, 2, 4, 6):
        beta = wake_excitation(N, n).interblade_phase
        A = cascade45.coefficients(0.0, beta, axis=axis)
        loads = gust45.blade_loads(np.array([1e-9]), u, N, n, axis=axis, n_dof=2)[0].reshape(N, 2)
        phase = np.exp(1j * beta * np.arange(N))
        scale = 2 * u ** 2 * gust45.upwash
        np.testing.assert_allclose(loads[:, 0], scale * A[0, 1] * phase, atol=1e-7 * abs(scale))
        np.testing.assert_allclose(loads[:, 1], scale * A[1, 1] * phase, atol=1e-7 * abs(scale))
        assert gust45.quasi_steady_forcing(u, N, n, axis) == pytest.approx(scale * A[1, 1], abs=1e-12)


def test_amplitude_forms_agree(cascade45):
    a = gust_forcing(cascade45, flow_angle_deg=2.0)
    b = gust_forcing(cascade45, flow_angle=np.deg2rad(2.0))
    c = gust_forcing(cascade45, upwash=np.deg2rad(2.0))
    assert a.upwash == pytest.approx(b.upwash) and b.upwash == c.upwash
    assert a.flow_angle_deg == pytest.approx(2.0)
    assert gust_forcing(cascade45, upwash=0.01j).upwash == 0.01j


# -------------------------------------------------------------------------------------- the map
def test_map_isolated_airfoil_is_sears_on_the_4_2_line():
    """Isolated airfoil: G_M about midchord = S(k) / 2, so the ratio is Sears' S(k) (closed form,
    ``rs.sears``); on the line R / b = 20 n / pi every n has k = pi / 20 and the same ratio,
    |S| = 0.765 at -12.7 deg: the quasi-steady moment overstates the unsteady one by 31 % there."""
    n = np.arange(1, 6)
    rb = np.array([5.0, 11.0, 100.0])
    m = quasi_steady_map(rs.IsolatedAirfoil(), 9, n, rb, axis=0.5)
    np.testing.assert_allclose(m.ratio, rs.sears(n[:, None] / rb[None, :]), rtol=1e-10)
    on_line = np.array([quasi_steady_map(rs.IsolatedAirfoil(), 9, int(i), 20 * i / np.pi).ratio[0, 0]
                        for i in n])
    np.testing.assert_allclose(on_line, rs.sears(np.pi / 20), rtol=1e-10)
    assert abs(on_line[0]) == pytest.approx(0.765, abs=5e-4)
    assert np.angle(on_line[0], deg=True) == pytest.approx(-12.67, abs=5e-3)
    np.testing.assert_allclose(m.kussner_line, 20 * n / np.pi)
    assert np.array_equal(m.quasi_steady_valid, rb[None, :] >= 20 * n[:, None] / np.pi)


def test_map_thesis_rotor_tends_to_one_at_large_radius(cascade45):
    """N = 9, s/c 1, stagger 45, midchord: |ratio - 1| -> 0 like k (times a logarithm) as R / b -> inf,
    for every engine order; on the (4-2) line the unsteady moment is 61..102 % of the quasi-steady one."""
    n = np.array([1, 2, 4, 8, 9])
    rb = np.array([1e3, 2e3, 4e3])
    m = quasi_steady_map(cascade45, 9, n, rb)
    err = m.error()
    assert np.all(err[:, -1] < 1e-2 * n / 4)
    rate = err[:, 0] / err[:, 1]                      # halving k
    assert np.all((rate > 1.6) & (rate < 2.4))
    line = np.array([quasi_steady_map(cascade45, 9, int(i), 20 * i / np.pi).magnitude[0, 0] for i in range(1, 10)])
    assert line.min() == pytest.approx(0.61, abs=0.01) and line.max() < 1.03


# ------------------------------------------------------------------------------------- bad input
def test_bad_input_names_the_parameter(cascade45):
    with pytest.raises(ValueError, match="upwash"):
        gust_forcing(cascade45, upwash=float("nan"))
    with pytest.raises(ValueError, match="flow_angle_deg"):
        gust_forcing(cascade45, flow_angle_deg=float("inf"))
    with pytest.raises(TypeError, match="upwash"):
        gust_forcing(cascade45, upwash=True)
    with pytest.raises(TypeError, match="flow_angle"):
        gust_forcing(cascade45, flow_angle=0.1j)
    with pytest.raises(ValueError, match="once"):
        gust_forcing(cascade45, upwash=0.1, flow_angle=0.1)
    with pytest.raises(ValueError, match="upwash"):
        gust_forcing(cascade45, upwash=0.0)
    k = np.linspace(0, 1, 3)
    table = rs.TabulatedAero(k, [0.0, 1.0], np.zeros((3, 2, 2, 2)))
    with pytest.raises(TypeError, match="aero"):
        gust_forcing(table, upwash=0.01)
    fit = rs.TransientAero.from_table([0.0], B2=np.zeros((1, 2, 2)), B1=np.zeros((1, 2, 2)), B0=np.zeros((1, 2, 2)))
    with pytest.raises(TypeError, match="aero"):
        gust_forcing(fit, upwash=0.01)
    with pytest.raises(TypeError, match="aero"):
        quasi_steady_map(table, 9, 1, 10.0)
    with pytest.raises(ValueError, match="forcing_model"):
        check_forcing_model("unsteady")
    with pytest.raises(TypeError, match="forcing_model"):
        check_forcing_model(None)
    assert FORCING_MODELS == ("quasi-steady", "gust")
    with pytest.raises(ValueError, match="radius_over_semichord"):
        wake_excitation(9, 1, radius_over_semichord=-1.0)
    with pytest.raises(TypeError, match="engine_order"):
        wake_excitation(9, 1.0)
    with pytest.raises(ValueError, match="engine_order"):
        quasi_steady_map(cascade45, 9, [1.5], 10.0)
    with pytest.raises(ValueError, match="radius_over_semichord"):
        quasi_steady_map(cascade45, 9, 1, [10.0, float("nan")])
    assert isinstance(gust_forcing(cascade45, upwash=0.01), GustForcing)
