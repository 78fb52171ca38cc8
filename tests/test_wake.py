"""Wake and distortion forcing (rotor_ss.wake): engine order -> (beta, k), gust loads, the quasi-steady map.

Oracles: the engine-order matrix T of thesis (4-7) and Table 8 (typed in below), the quasi-steady criterion
(4-2) of rotor_ss.aero.kussner, the incidence coefficients A(0, beta) (a frozen gust is an incidence change),
Sears' closed form, and the k -> 0 rate.
"""

import warnings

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
    with pytest.warns(rs.UnitWarning, match="flow_angle = 5 is in radians .* looks like degrees"):
        gust_forcing(cascade45, flow_angle=5.0)                  # 5 deg given to the radian parameter
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        gust_forcing(cascade45, flow_angle=np.deg2rad(5.0))      # a small angle in radians: no warning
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


# ------------------------------------------------------------------------ forced response (gust)
@pytest.fixture(scope="module")
def fit45():
    """The thesis rotor's 3-lag least-squares fit about midchord: the default case's (cached, shared with the
    command-line tests)."""
    from rotor_ss.app.config import default_case
    fit = default_case().fit()
    assert fit.method == "least-squares" and fit.n_lag == 3 and fit.axis == 0.5
    return fit


def _direct_blade_solve(rotor, fit, u, omega, loads):
    """Blade equations in blade coordinates, solved directly per frequency (no StateSpace, no multiblade basis):
    [-w^2 nu + i w 2 zeta gamma nu + nu gamma^2 - 2 u^2 E(k)] alpha = m, E = F diag(A(k, beta_r)) F^-1 from the
    fit's traveling-wave coefficients (thesis (2-4), (3-10))."""
    N = rotor.n_blades
    nu, g, z = rotor.inertia_ratio, rotor.frequency_ratio, rotor.damping_ratio
    out = []
    for w, m in zip(omega, loads):
        Ap, Am = fit.approximate([w / u], warn=False)                      # (n_beta, 1, 2, 2), beta_r r <= N/2
        r = np.arange(N)
        A = np.where(r <= N // 2, Ap[np.minimum(r, N - r), 0, 1, 1], Am[np.minimum(r, N - r), 0, 1, 1])
        E = rs.blade_operator(A)
        Z = np.diag(-w ** 2 * nu + 1j * w * 2 * z * g * nu + nu * g ** 2) - 2 * u ** 2 * E
        out.append(np.linalg.solve(Z, m))
    return np.array(out)


def test_gust_forced_response_equals_direct_blade_solve(fit45, gust45):
    """forcing_model='gust' (StateSpace, engine-order inputs scaled per frequency by the exact gust moment) equals
    a direct complex solve of the blade equations with the same forcing (the exact gust moments per blade), 1e-10."""
    rotor = rs.Rotor.one_blade_mistuned(9, 86.2)
    u, n = 2.0, 2
    omega = np.linspace(0.9, 1.1, 7)
    fr = rs.engine_order_response(rotor, fit45, u, n, omega, forcing_model="gust", gust=gust45)
    assert fr.forcing_model == "gust" and fr.moment_axis == 0.5
    loads = gust45.blade_loads(omega, u, 9, n, axis=0.5)
    direct = _direct_blade_solve(rotor, fit45, u, omega, loads)
    np.testing.assert_allclose(fr.blade_response, direct, rtol=1e-10, atol=1e-10 * np.abs(direct).max())
    np.testing.assert_allclose(fr.evaluate(omega), fr.blade_response, rtol=1e-10)
    qs = rs.engine_order_response(rotor, fit45, u, n, omega)
    assert qs.forcing_model == "quasi-steady" and fr.nodal_diameter == qs.nodal_diameter == 2
    assert fr.direction == qs.direction == "backward"


def test_gust_over_quasi_steady_response_is_the_map_ratio(cascade45, fit45, gust45):
    """Torsion blades, tuned or mistuned: the gust response over the quasi-steady response of the same gust frozen
    (f_bar = 2 u^2 w_hat G_M(0, beta)) is rho = G_M(k, beta) / G_M(0, beta) of the map at R / b = n u / omega, at
    every frequency and blade; at large R / b (k = omega / u small) it tends to 1 like k: |rho - 1| < 4 k (3 % at k = 0.01, R / b = 200 for n = 1; 39 % on the (4-2) line)."""
    u, n = 2.0, 1
    omega = np.array([0.02, 0.05, 0.2, 1.0])
    for rotor in (rs.Rotor(9, 86.2), rs.Rotor.alternate_mistuned(9, 86.2)):
        fr = rs.engine_order_response(rotor, fit45, u, n, omega, forcing_model="gust", gust=gust45)
        f_bar = gust45.quasi_steady_forcing(u, 9, n, 0.5)
        qs = rs.engine_order_response(rotor, fit45, u, n, omega, forcing=f_bar)
        ratio = fr.blade_response / qs.blade_response
        m = quasi_steady_map(cascade45, 9, n, n * u / omega)
        np.testing.assert_allclose(ratio, np.broadcast_to(m.ratio[0][:, None], ratio.shape), rtol=1e-9)
    k = omega / u
    assert np.all(np.abs(m.ratio[0][:2] - 1) < 4 * k[:2])
    assert abs(m.ratio[0][-1]) < 0.5                                      # thesis forced case: R / b = 2


def test_gust_response_bending_torsion_has_the_lift(cascade45, gust45):
    """Bending-torsion blades: the gust's lift enters the bending dof too; the direct solve with the exact lift and
    moment on every blade (fit's 2x2 coefficients) agrees to 1e-10."""
    N = 4
    fit = rs.fit_transient(cascade45, rs.interblade_phase_angles(N), axis=0.4, method="least-squares", lags=1,
                           k=np.linspace(0.0, 1.0, 11))
    rotor = rs.Rotor.bending_torsion(N, 60.0, 0.5, 0.6)
    u, n = 1.5, 1
    omega = np.array([0.5, 0.8])
    fr = rs.engine_order_response(rotor, fit, u, n, omega, forcing_model="gust", gust=gust45)
    assert fr.system.input_labels == ["eo_cos", "eo_sin", "eo_f_cos", "eo_f_sin"]
    loads = gust45.blade_loads(omega, u, N, n, axis=0.4, n_dof=2)          # interleaved f_j, m_j
    sys = rs.cascade_ss(rotor, fit, u)
    B = sys.B
    names = list(sys.input_labels)
    order = [names.index(f"{'f' if i % 2 == 0 else 'm'}[{i // 2}]") for i in range(2 * N)]
    x = np.array([np.linalg.solve(1j * w * np.eye(sys.nstates) - sys.A, B[:, order] @ l) for w, l in zip(omega, loads)])
    C = sys.C[[sys.output_labels.index(f"alpha[{j}]") for j in range(N)]]
    np.testing.assert_allclose(fr.blade_response, x @ C.T, rtol=1e-10)


def test_gust_forcing_bad_input(fit45, gust45):
    rotor = rs.Rotor(9, 86.2)
    w = np.array([1.0])
    with pytest.raises(ValueError, match="forcing_model"):
        rs.engine_order_response(rotor, fit45, 2.0, 1, w, forcing_model="wake")
    with pytest.raises(ValueError, match="gust"):
        rs.engine_order_response(rotor, fit45, 2.0, 1, w, forcing_model="gust")
    with pytest.raises(TypeError, match="gust"):
        rs.engine_order_response(rotor, fit45, 2.0, 1, w, forcing_model="gust", gust=fit45)
    with pytest.raises(ValueError, match="forcing_model"):
        rs.engine_order_response(rotor, fit45, 2.0, 1, w, gust=gust45)
    with pytest.raises(ValueError, match="forcing"):
        rs.engine_order_response(rotor, fit45, 2.0, 1, w, forcing=2.0, forcing_model="gust", gust=gust45)
    with pytest.raises(ValueError, match="u_bar"):
        rs.engine_order_response(rotor, fit45, 0.0, 1, w, forcing_model="gust", gust=gust45)


# ----------------------------------------------------------------------- command line, file, figure
def test_cli_forced_gust_json_has_the_quasi_steady_keys(capsys, fit45):
    """`rotor-ss forced --forcing gust --json`: the keys of the quasi-steady forcing plus forcing_model and the
    amplitude; its peak is the library's gust response of the thesis's rotor (1 deg, u_bar 2, n = 1)."""
    import json

    from rotor_ss.app import cli

    def run(*argv):
        assert cli.main(list(argv) + ["--json"]) == 0
        return json.loads(capsys.readouterr()[0])

    qs = run("forced", "--points", "41")
    gust = run("forced", "--points", "41", "--forcing", "gust", "--flow-angle-deg", "0.5")
    assert set(qs) <= set(gust) and qs["forcing_model"] == "quasi-steady" and gust["forcing_model"] == "gust"
    assert gust["flow_angle_deg"] == 0.5 and gust["nodal_diameter"] == 1 and gust["direction"] == "backward"
    omega = np.linspace(0.9, 1.1, 41)
    lib = rs.engine_order_response(rs.Rotor(9, 86.2, elastic_axis=0.5), fit45, 2.0, 1, omega, forcing_model="gust",
                                   gust=gust_forcing(rs.WhiteheadCascade(1.0, 45.0), flow_angle_deg=0.5))
    np.testing.assert_allclose(gust["blade_amplitude"], lib.blade_amplitude, rtol=1e-9)   # the same fit
    assert cli.main(["forced", "--forcing", "unsteady"]) == 2   # the unknown forcing name: one line, status 2
    assert "--forcing" in capsys.readouterr()[1]


def test_config_forcing_keys(tmp_path):
    from rotor_ss.app.config import ConfigError, default_case, example_toml, load_case
    assert 'forcing = "quasi-steady"' in example_toml() and "flow_angle_deg = 1.0" in example_toml()
    case = default_case()
    assert case["forced.forcing"] == "quasi-steady" and case["forced.flow_angle_deg"] == 1.0
    np.savez(tmp_path / "x.npz", k=np.linspace(0, 1, 3), beta_deg=np.array([0.0, 180.0]),
             A=np.zeros((3, 2, 2, 2), complex))
    path = tmp_path / "rotor.toml"
    path.write_text('[forced]\nforcing = "gust"\nflow_angle_deg = 2.0\n')
    case = load_case(path)
    assert case["forced.forcing"] == "gust" and case["forced.flow_angle_deg"] == 2.0
    for text, key in (('[forced]\nforcing = "wake"\n', "forced.forcing"),
                      ("[forced]\nflow_angle_deg = nan\n", "forced.flow_angle_deg"),
                      ("[forced]\nflow_angle_deg = -1.0\n", "forced.flow_angle_deg"),
                      ('[aero]\nmodel = "table"\nfile = "x.npz"\n[forced]\nforcing = "gust"\n', "forced.forcing")):
        path.write_text(text)
        with pytest.raises(ConfigError, match=key.replace(".", r"\.")):
            load_case(path)


def test_quasi_steady_map_plot_draws_the_4_2_line(cascade45):
    import control

    from rotor_ss import plot
    plot.use_agg()
    m = quasi_steady_map(cascade45, 9, np.arange(1, 5), np.geomspace(3, 60, 6))
    cplt = m.plot()
    assert isinstance(cplt, control.ControlPlot)
    line = [ln for ln in cplt.axes[0, 0].get_lines() if "(4-2)" in str(ln.get_label())][0]
    np.testing.assert_allclose(line.get_xdata(), 20 * np.arange(1, 5) / np.pi)
    plot._plt().close(cplt.figure)
