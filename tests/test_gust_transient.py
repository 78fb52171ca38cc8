"""Rational gust fit and gust input signals (rotor_ss.gust_transient).

Oracles: the exact gust coefficients (``gust_coefficients``) at frequencies off the fit grid, the cascade Kussner
function of ``indicial_gust_response`` (an inverse Fourier transform, not a rational model), and the blade row's
own StateSpace driven through its load inputs (series connection done by hand, by control.series).
"""

import control
import numpy as np
import pytest

import rotor_ss as rs
from rotor_ss.gust_transient import GustTransient, fit_gust, gust_cascade_ss

N = 9


@pytest.fixture(scope="module")
def gust_fit(cascade45):
    return fit_gust(cascade45, rs.interblade_phase_angles(N), axis=0.5, lags=4, k_max=1.0, n_k=32)


@pytest.fixture(scope="module")
def motion_fit():
    """The thesis rotor's 3-lag least-squares motion fit about midchord (the default case's, cached)."""
    from rotor_ss.app.config import default_case
    return default_case().fit()


def test_fit_error_is_small_and_stated(gust_fit):
    """4 lags over 0 <= k <= 1 (33 frequencies): the largest error of G+- (|G| ~ 0.2..0.6) is 1.5e-3 (checked
    against the exact values here and, off the grid, below); the k = 0 value is exact."""
    assert gust_fit.max_error < 2e-3
    assert gust_fit.max_error_per_beta.shape == (N // 2 + 1,)
    k = gust_fit.info["k"]
    fp, fm = gust_fit.approximate(k)
    err = np.maximum(np.abs(fp - gust_fit.info["exact_plus"]), np.abs(fm - gust_fit.info["exact_minus"])).max()
    assert err == pytest.approx(gust_fit.max_error, rel=1e-9)
    np.testing.assert_allclose(fp[:, 0], gust_fit.info["exact_plus"][:, 0], atol=1e-13)
    assert np.all(gust_fit.g > 0)
    with pytest.raises(ValueError):
        gust_fit.C[0, 0, 0] = 1.0                                  # a result is read-only
    with pytest.raises(TypeError):
        gust_fit.info["k"] = None


def test_leading_edge_reference_is_what_makes_the_fit_work(cascade45, gust_fit):
    """The same 4 lags fitted to the midchord-referenced loads (phase winding exp(ik)) would be 5x worse: checked
    by fitting G exp(+ik) instead, i.e. a model whose 'leading edge' is one semichord upstream of the gust's."""

    class Advanced:
        has_gust_data = True

        def coefficients(self, k, beta=0.0, axis=0.0):
            return cascade45.coefficients(k, beta, axis)

        def gust_coefficients(self, k, beta=0.0, axis=0.0):
            return cascade45.gust_coefficients(k, beta, axis) * np.exp(1j * np.asarray(k))[..., None]

    worse = fit_gust(Advanced(), [2 * np.pi / 9], axis=0.5, lags=4, k_max=1.0, n_k=24)
    assert worse.max_error > 5 * gust_fit.max_error_per_beta[1]


def test_load_ss_frequency_response_equals_exact_within_the_fit_error(cascade45, gust_fit):
    """Frequency response of the gust StateSpace (inputs w_g[j] at the leading edges) at k off the fit grid:
    blade j's lift and moment for the traveling pattern e^{i j beta} equal 2 u^2 G_LE(k, beta) e^{i j beta}."""
    u = 2.0
    sys = gust_fit.load_ss(N, u)
    k = np.array([0.013, 0.37, 0.83, 0.99])
    H = np.asarray(control.frequency_response(sys, k * u).complex)           # (2N, N, n_k)
    j = np.arange(N)
    for r in (0, 1, 4, 5, 8):
        beta = 2 * np.pi * r / N
        pattern = np.exp(1j * j * beta)
        loads = np.einsum("oiw,i->ow", H, pattern).reshape(N, 2, k.size) / (2 * u ** 2)
        G = cascade45.gust_coefficients(k, beta, axis=0.5) * np.exp(-1j * k)[:, None]        # (n_k, 2)
        want = pattern[:, None, None] * G.T[None, :, :]
        assert np.abs(loads - want).max() <= gust_fit.max_error * 1.05


def test_sharp_edged_gust_approaches_the_indicial_response(cascade45, gust_fit):
    """control.forced_response of the gust StateSpace (u_bar = 1: tau = s) to a step of the pattern cos(j beta)
    against the cascade Kussner function of rs.indicial_gust_response (Re: the cos pattern; its own error 1e-5):
    within 1.5e-3 from s = 2 on (the gust front has left the trailing edge; the fit holds k <= 1), within 2e-4
    from s = 5. (beta = 80 deg: a complex pattern; beta = 0 behaves alike, 8e-4 and 4e-5.)"""
    s = np.linspace(0.0, 30.0, 301)
    sys = gust_fit.load_ss(N, 1.0)
    for r in (2,):
        beta = 2 * np.pi * r / N
        step = np.outer(np.cos(beta * np.arange(N)), np.ones_like(s))
        y = np.asarray(control.forced_response(sys, s, step).outputs)[:2] / 2.0
        exact = rs.indicial_gust_response(cascade45, s, beta=beta, axis=0.5, k_max=20.0)
        ref = np.stack([exact.lift.real, exact.moment.real])
        late, later = s >= 2.0, s >= 5.0
        assert np.abs(y[:, late] - ref[:, late]).max() < 1.5e-3
        assert np.abs(y[:, later] - ref[:, later]).max() < 2e-4
        assert abs(y[0, 0]) < 1e-12                            # no feedthrough: psi(0) = 0


def test_shared_roots_and_axis_transfer(cascade45, motion_fit, gust_fit):
    """Roots taken from the motion fit (3 lags): only residues fitted, and the stated error is the true one
    (0.12: the motion's roots do not suit the gust; fitted anew, 4 lags give 1.5e-3); moving the fit's axis is
    the exact rule G_M + 2 (eta - eta0) G_L."""
    with pytest.warns(rs.ConvergenceWarning, match="roots fitted anew"):
        shared = fit_gust(cascade45, rs.interblade_phase_angles(N), axis=0.5, roots=motion_fit, n_k=24)
    idx, _ = motion_fit.index_of(shared.beta)
    np.testing.assert_array_equal(shared.g, motion_fit.g[idx])
    k = np.linspace(0.0, 1.0, 41)
    exact = cascade45.gust_coefficients(k[None, :], shared.beta[:, None], axis=0.5)
    fitted = shared.approximate(k)[0]
    true_error = np.abs(fitted - exact).max()
    assert shared.info["roots"] == "shared"
    assert true_error <= shared.max_error * 1.01 and true_error > 0.8 * shared.max_error
    assert shared.max_error > 10 * gust_fit.max_error
    moved = gust_fit.transfer_axis(0.0)
    k = np.array([0.2, 0.6])
    p0, m0 = gust_fit.approximate(k)
    p1, m1 = moved.approximate(k)
    np.testing.assert_allclose(p1, rs.transfer_gust_axis(p0, 0.0, 0.5), atol=1e-14)
    np.testing.assert_allclose(m1, rs.transfer_gust_axis(m0, 0.0, 0.5), atol=1e-14)


def test_gust_cascade_ss_is_the_series_connection(gust_fit, motion_fit):
    """The joined model equals control.series of the gust loads and the blade row (torsion: moments only),
    compared through their frequency responses; inputs m[j] stay."""
    rotor = rs.Rotor.one_blade_mistuned(N, 86.2)
    u = 2.0
    joined = gust_cascade_ss(rotor, motion_fit, gust_fit, u, outputs=("blade", "gust_load"), engine_order=2)
    assert [f"m[{j}]" for j in range(N)] == list(joined.input_labels[:N])
    assert "wg_cos" in joined.input_labels and "m_g[0]" in joined.output_labels
    row = rs.cascade_ss(rotor, motion_fit, u)
    loads = gust_fit.load_ss(N, u, dofs=("alpha",))
    series = control.series(loads, row)
    w = np.array([0.5, 0.97, 1.3])
    H = np.asarray(control.frequency_response(joined, w).complex)
    Hs = np.asarray(control.frequency_response(series, w).complex)
    gust_in = [joined.input_labels.index(f"w_g[{j}]") for j in range(N)]
    alpha_out = [joined.output_labels.index(f"alpha[{j}]") for j in range(N)]
    np.testing.assert_allclose(H[np.ix_(alpha_out, gust_in)], Hs, rtol=1e-9, atol=1e-12 * np.abs(Hs).max())


def test_a_fit_that_cannot_follow_warns():
    """Compressible row, M = 0.5: acoustic resonances (square-root cusps) inside 0 <= k <= 1 at beta = 40, 80 deg;
    four lags are 40 % of |G| off there, and fit_gust says so (ConvergenceWarning naming the angle)."""
    sub = rs.SubsonicCascade(1.0, 45.0, 0.5)
    assert sub.acoustic_resonances(2 * np.pi / 9, 1.0).size > 0
    with pytest.warns(rs.ConvergenceWarning, match="beta = "):
        fit = fit_gust(sub, [2 * np.pi / 9], axis=0.5, lags=4, n_k=16)
    assert fit.max_error > 0.05


def test_bad_input(cascade45, gust_fit, motion_fit):
    table = rs.TabulatedAero(np.linspace(0, 1, 3), [0.0, 1.0], np.zeros((3, 2, 2, 2)))
    with pytest.raises(TypeError, match="aero"):
        fit_gust(table, [0.0])
    with pytest.raises(TypeError, match="aero"):
        fit_gust(motion_fit, [0.0])
    with pytest.raises(ValueError, match="lags"):
        fit_gust(cascade45, [0.0], lags=0)
    with pytest.raises(ValueError, match="k_max"):
        fit_gust(cascade45, [0.0], k_max=float("nan"))
    with pytest.raises(ValueError, match="interblade phase angle"):
        gust_fit.load_ss(7, 1.0)
    with pytest.raises(ValueError, match="u_bar"):
        gust_fit.load_ss(N, 0.0)
    with pytest.raises(TypeError, match="gust_fit"):
        gust_cascade_ss(rs.Rotor(N, 86.2), motion_fit, motion_fit, 2.0)
    assert isinstance(gust_fit, GustTransient)


def test_time_domain_gust_model_agrees_with_the_exact_gust_forced_response(cascade45, gust_fit, motion_fit):
    """The joined model's frequency response from the engine-order gust inputs (leading-edge amplitude w_hat e^{ik})
    equals engine_order_response(forcing_model='gust') (exact G at each k) within the fit's relative error, and
    cascade_ss(..., gust=fit) is the same model."""
    rotor = rs.Rotor(N, 86.2)
    u, n = 2.0, 1
    omega = np.array([0.6, 0.98, 1.02, 1.5])
    gust = rs.gust_forcing(cascade45, flow_angle_deg=1.0)
    exact = rs.engine_order_response(rotor, motion_fit, u, n, omega, forcing_model="gust", gust=gust)
    sys = rs.cascade_ss(rotor, motion_fit, u, engine_order=n, gust=gust_fit)
    H = np.asarray(control.frequency_response(sys, omega).complex)
    i_c, i_s = sys.input_labels.index("wg_cos"), sys.input_labels.index("wg_sin")
    rows = [sys.output_labels.index(f"alpha[{j}]") for j in range(N)]
    le = gust.upwash * np.exp(1j * omega / u)
    approx = ((H[rows, i_c] - 1j * H[rows, i_s]) * le).T
    rel = np.abs(approx - exact.blade_response).max(axis=1) / np.abs(exact.blade_response).max(axis=1)
    G0 = np.abs(cascade45.gust_coefficients(omega / u, -2 * np.pi / N, axis=0.5)[:, 1])
    assert np.all(rel < 1.5 * gust_fit.max_error / G0)
    assert rel.max() < 1e-2
