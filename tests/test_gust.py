"""Gust loads of the incompressible cascade (WhiteheadCascade.gust_coefficients, TabulatedAero's G table) and
the indicial responses (rotor_ss.aero.indicial): Sears, Kussner and Wagner limits, k -> 0, convergence, causality.

Oracles: Sears' function in its Wronskian form 2 i / (pi k [H1(k) + i H0(k)]) (Hankel functions of the second
kind, a closed form independent of rs.sears), the incidence coefficients A_B(0, beta), A_D(0, beta) (a frozen gust
is an incidence change), a solve with twice the Glauert modes, the mirror symmetry of the cascade, and for the
time domain Kussner's and Wagner's classical values and R. T. Jones's approximation, the Laplace transform of
the response, and the StateSpace step response of a fitted model.
"""

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from scipy import special

import rotor_ss as rs


def sears_wronskian(k):
    """S(k) = 2 i / (pi k [H1(k) + i H0(k)]): Sears' function by the Wronskian J1 Y0 - J0 Y1 = 2 / (pi k)."""
    return 2j / (np.pi * k * (special.hankel2(1, k) + 1j * special.hankel2(0, k)))


# ----------------------------------------------------------------------------------------- frequency domain
def test_sears_is_the_closed_form():
    """rs.sears is the closed form C(k) (J0 - i J1) + i J1, equal to its Wronskian form to rounding."""
    k = np.array([1e-3, 0.1, 0.5, 1.0, 3.0, 10.0, 50.0])
    assert np.allclose(rs.sears(k), sears_wronskian(k), rtol=1e-13, atol=0)


@pytest.mark.parametrize("stagger", [0.0, 30.0, -30.0, 60.0])
def test_wide_gap_tends_to_sears(stagger):
    """Large gap: G_L -> Sears S(k), G_M about the leading edge -> -S/2 (the isolated airfoil's gust lift acts at
    the quarter chord). The difference is the neighbours' dipole field, falling like 1/(s/c)^2 for k s/c >> 1, as
    for the motion coefficients: measured 3.0e-3 (s/c 20) and 1.2e-4 (s/c 100) at stagger 0, k in [0.3, 1]."""
    k = np.linspace(0.3, 1.0, 6)[:, None]
    beta = np.deg2rad(np.arange(0.0, 360.0, 30.0))[None, :]
    S = sears_wronskian(k)
    worst = []
    for gap_chord in (20.0, 100.0):
        G = rs.WhiteheadCascade(gap_chord, stagger).gust_coefficients(k, beta)
        worst.append(max(np.abs(G[..., 0] - S).max(), 2 * np.abs(G[..., 1] + S / 2).max()))
    print(f"stagger {stagger}: max |G - Sears| at s/c 20, 100 = {worst[0]:.2e}, {worst[1]:.2e}")
    assert worst[0] < 4e-3 and worst[0] / worst[1] > 12.0            # about (100/20)^2 = 25
    # beyond ISOLATED_GAP_CHORD the row is the isolated airfoil (Sears exactly); about midchord the moment is S/2
    far = rs.WhiteheadCascade(2e8, stagger)
    assert np.allclose(far.gust_coefficients(k, beta, axis=0.5), np.stack([S, S / 2], -1) + 0 * beta[..., None],
                       rtol=1e-12, atol=1e-14)


def test_isolated_airfoil_gust_is_sears():
    """IsolatedAirfoil().gust_coefficients is Sears' function (Wronskian form) to 1e-8 at the quarter chord, the
    same as the cascade beyond ISOLATED_GAP_CHORD; it answers gusts."""
    k = np.array([0.0, 0.05, 0.3, 1.0, 4.0, 30.0])
    S = np.where(k > 0, sears_wronskian(np.maximum(k, 1e-300)), 1.0)
    G = rs.IsolatedAirfoil().gust_coefficients(k, axis=0.25)
    assert np.abs(G[:, 0] - S).max() < 1e-8 and np.abs(G[:, 1]).max() < 1e-8
    far = rs.WhiteheadCascade(1e9, 20.0)
    assert np.allclose(far.gust_coefficients(k, 0.7), rs.IsolatedAirfoil().gust_coefficients(k), rtol=0, atol=1e-15)
    assert rs.has_gust_coefficients(rs.IsolatedAirfoil())


@pytest.mark.parametrize("gap_chord,stagger", [(1.0, 45.0), (0.6, -25.0), (1.7, 65.0)])
def test_compressible_solver_at_mach_zero_gives_the_same_gust_loads(gap_chord, stagger):
    """SubsonicCascade at mach = 0 solves the gust with its own formulation (not Whitehead's solver): the two agree
    to 1e-8 at untabulated geometries, k and beta (an independent check of the gust definition and sign)."""
    k = np.array([0.0, 0.07, 0.6, 1.5, 4.0])[:, None]
    beta = np.deg2rad([0.0, 25.0, 140.0, 230.0])[None, :]
    G = rs.WhiteheadCascade(gap_chord, stagger).gust_coefficients(k, beta, axis=0.35)
    G_sub = rs.SubsonicCascade(gap_chord, stagger, mach=0.0).gust_coefficients(k, beta, axis=0.35)
    print(f"s/c={gap_chord} stagger={stagger}: max |Whitehead - Subsonic(M=0)| = {np.abs(G - G_sub).max():.1e}")
    assert np.abs(G - G_sub).max() < 1e-8


@pytest.mark.parametrize("gap_chord,stagger", [(1.0, 45.0), (0.7, -20.0), (1.6, 62.0), (0.4, 10.0)])
def test_frozen_gust_is_an_incidence_change(gap_chord, stagger):
    """k -> 0: a frozen gust w0 = U alpha is the incidence alpha, G_L(0, beta) = A_B(0, beta), G_M(0, beta) =
    A_D(0, beta) about the leading edge (and about any axis, since A_A = A_C = 0 at k = 0). Checked at k = 1e-9,
    through the full solver (wake integrals and all), to 1e-8; the difference is O(k)."""
    cas = rs.WhiteheadCascade(gap_chord, stagger)
    beta = np.deg2rad([20.0, 90.0, 170.0, 250.0])
    A0 = cas.coefficients(0.0, beta)
    for axis in (0.0, 0.37):
        G = cas.gust_coefficients(1e-9, beta, axis=axis)
        A = rs.transfer_axis(A0, axis)
        assert np.abs(G[:, 0] - A[:, 0, 1]).max() < 1e-8
        assert np.abs(G[:, 1] - A[:, 1, 1]).max() < 1e-8
    assert np.allclose(cas.gust_coefficients(0.0, beta), A0[:, :, 1], atol=1e-15)


def test_beta_zero_k_zero_is_the_limit_k_to_zero_plus():
    """beta = 0, k = 0: the k -> 0+ limit is returned (the in-phase row's wake keeps its Abel term), as for the
    motion coefficients; it is continuous with k > 0 (the approach is O(k log k): 1e-6 gives about 1e-5)."""
    for stagger in (0.0, 30.0, -45.0):
        cas = rs.WhiteheadCascade(0.8, stagger)
        G0 = cas.gust_coefficients(0.0, 0.0)
        assert np.allclose(G0, cas.coefficients(0.0, 0.0)[:, 1], atol=1e-15)
        steps = [np.abs(cas.gust_coefficients(k, 0.0) - G0).max() for k in (1e-4, 1e-6, 1e-8)]
        assert steps[0] > steps[1] > steps[2] and steps[2] < 1e-6


@pytest.mark.parametrize("gap_chord,stagger", [(1.0, 45.0), (0.3, 60.0), (2.5, -40.0)])
def test_gust_converges_by_doubling_the_resolution(gap_chord, stagger):
    """Doubling the Glauert modes changes no real or imaginary part of G_L, G_M by more than 1e-7 (issue 12),
    from k = 0 to 12, at geometries no document tabulates (measured below 5e-15)."""
    k = np.array([0.0, 0.03, 0.4, 1.0, 2.5, 6.0, 12.0])[:, None]
    beta = np.deg2rad([0.0, 7.5, 135.0, 180.0, 310.0])[None, :]
    cas = rs.WhiteheadCascade(gap_chord, stagger)
    n = int(cas._modes_for(np.array([12.0]))[0])
    fine = rs.WhiteheadCascade(gap_chord, stagger, n_modes=2 * n)
    err = np.abs(cas.gust_coefficients(k, beta) - fine.gust_coefficients(k, beta)).max()
    print(f"s/c={gap_chord} stagger={stagger}: max change {err:.1e} ({2 * n} modes)")
    assert err < 1e-7


def test_gust_and_motion_share_one_solve(monkeypatch):
    """coefficients and gust_coefficients of the same (k, beta) share the factorization: one solve per beta,
    kept: a repeated call of either method solves nothing again, and its results are new arrays."""
    from rotor_ss.aero import whitehead
    whitehead.clear_caches()
    cas = rs.WhiteheadCascade(1.0, 30.0)
    calls = []
    solve = cas._solve_beta
    monkeypatch.setattr(cas, "_solve_beta", lambda k, beta: calls.append(beta) or solve(k, beta))
    k = np.array([0.1, 0.5])[:, None]
    beta = np.array([0.3, 2.0])[None, :]
    A = cas.gust_coefficients(k, beta)
    G = cas.coefficients(k, beta, axis=0.5)
    assert len(calls) == 2                        # two distinct beta, solved once each
    A[...] = 0.0                                  # the results are copies: the kept solve is not shared state
    A = cas.coefficients(k, beta)
    G = cas.gust_coefficients(k, beta, axis=0.5)
    assert np.abs(A).max() > 0 and np.abs(G).min() > 0 and len(calls) == 2
    whitehead.clear_caches()
    assert np.array_equal(G, rs.WhiteheadCascade(1.0, 30.0).gust_coefficients(k, beta, axis=0.5))


@settings(max_examples=15, deadline=None)
@given(st.floats(0.4, 3.0), st.floats(-70.0, 70.0), st.floats(0.0, 3.0), st.floats(-7.0, 7.0))
def test_gust_mirror_symmetry_and_periodicity(gap_chord, stagger, k, beta):
    """The cascade seen upside down is the cascade of opposite stagger with the blades numbered the other way:
    upwash, lift and moment all change sign, so G(k, beta; xi) = G(k, -beta; -xi); and G is 2 pi periodic
    (not at k = 0 within 1e-9 of beta = 0, where the limits do not commute: tests/test_whitehead.py)."""
    assume(not (k == 0.0 and abs(np.angle(np.exp(1j * beta))) < 1e-9))
    G = rs.WhiteheadCascade(gap_chord, stagger).gust_coefficients(k, beta)
    assert G.shape == (2,)
    assert np.allclose(G, rs.WhiteheadCascade(gap_chord, -stagger).gust_coefficients(k, -beta), atol=1e-9)
    assert np.allclose(G, rs.WhiteheadCascade(gap_chord, stagger).gust_coefficients(k, beta + 2 * np.pi),
                       atol=1e-10)


def test_gust_table_broadcasts_like_coefficients():
    cas = rs.WhiteheadCascade(1.0, 45.0)
    k = np.linspace(0, 1, 4)
    beta = np.deg2rad([0, 40, 80])
    table = cas.gust_coefficients(k[:, None], beta[None, :], axis=0.5)
    assert table.shape == (4, 3, 2) and table.dtype == complex
    for i, kv in enumerate(k):
        for j, bv in enumerate(beta):
            assert np.allclose(table[i, j], cas.gust_coefficients(kv, bv, axis=0.5), atol=1e-13)
    G0 = cas.gust_coefficients(k, 0.3)
    assert np.allclose(cas.gust_coefficients(k, 0.3, axis=0.6), rs.transfer_gust_axis(G0, 0.6), atol=1e-15)
    assert np.allclose(rs.transfer_gust_axis(G0, 0.6)[:, 1], G0[:, 1] + 1.2 * G0[:, 0])


def test_tabulated_gust_data():
    """TabulatedAero carries user gust data with the same interface: exact at the grid points, linear between,
    moved between axes; without a G table a TypeError names what is missing; has_gust_coefficients says which."""
    cas = rs.WhiteheadCascade(1.0, 30.0)
    k = np.linspace(0.0, 1.0, 6)
    beta = 2 * np.pi * np.arange(8) / 8
    A = cas.coefficients(k[:, None], beta[None, :])
    G = cas.gust_coefficients(k[:, None], beta[None, :], axis=0.5)
    table = rs.TabulatedAero(k, beta, A, G=G, gust_axis=0.5, periodic=True)
    assert rs.has_gust_coefficients(table) and table.has_gust_data
    assert np.allclose(table.gust_coefficients(k[2], beta[3], axis=0.5), G[2, 3], atol=1e-14)
    assert np.allclose(table.gust_coefficients(k[2], beta[3] - 2 * np.pi), rs.transfer_gust_axis(G[2, 3], 0.0, 0.5))
    mid = table.gust_coefficients(0.5 * (k[1] + k[2]), beta[1], axis=0.5)
    assert np.allclose(mid, 0.5 * (G[1, 1] + G[2, 1]), atol=1e-14)
    assert table.gust_coefficients(k[:, None], beta[None, :]).shape == (6, 8, 2)
    plain = rs.TabulatedAero(k, beta, A, periodic=True)
    assert not rs.has_gust_coefficients(plain)
    with pytest.raises(TypeError, match="no gust data.*G="):
        plain.gust_coefficients(0.5, 0.0)
    with pytest.raises(TypeError, match="aero .* carries no gust data"):
        rs.require_gust_model(plain)
    with pytest.raises(ValueError, match="G must have shape"):
        rs.TabulatedAero(k, beta, A, G=G[:, :, :1])
    bad = G.copy()
    bad[2, 1, 0] = np.nan
    with pytest.raises(ValueError, match="G must be finite"):
        rs.TabulatedAero(k, beta, A, G=bad)
    with pytest.raises(ValueError, match="k must lie in the table"):
        table.gust_coefficients(1.5, 0.0)


def test_which_models_answer_gusts():
    assert rs.has_gust_coefficients(rs.WhiteheadCascade(1.0, 0.0))
    assert not rs.has_gust_coefficients(None) and not rs.has_gust_coefficients(rs.WhiteheadCascade)
    assert isinstance(rs.WhiteheadCascade(1.0, 0.0), rs.GustModel)
    with pytest.raises(TypeError, match="wake_model must be an aerodynamic model with gust_coefficients"):
        rs.require_gust_model(object(), name="wake_model")


@pytest.mark.parametrize("args,error,match", [
    ((np.nan, 0.0), ValueError, "k must be finite"),
    ((-0.1, 0.0), ValueError, "k must be"),
    ((True, 0.0), TypeError, "k must be real numbers, not booleans"),
    (("0.5", 0.0), TypeError, "k must be"),
    ((0.5, np.inf), ValueError, "beta must be finite"),
    ((0.5, False), TypeError, "beta must be real numbers, not booleans"),
    ((np.ones(3), np.ones(4)), ValueError, "broadcast"),
])
def test_bad_gust_arguments_are_refused(args, error, match):
    cas = rs.WhiteheadCascade(1.0, 45.0)
    with pytest.raises(error, match=match):
        cas.gust_coefficients(*args)
    with pytest.raises(ValueError, match="axis"):
        cas.gust_coefficients(0.5, 0.0, axis=np.nan)


# ------------------------------------------------------------------------------------------- time domain
def test_wagner_function_classical_values():
    """Wagner's function from Theodorsen's C (branch-cut integral): phi(0) = 1/2, phi -> 1 with 1 - phi ~ 1/s,
    monotonic; equal to the sine transform (2/pi) int Re C(k) sin(ks)/k dk by adaptive quadrature (3e-11
    measured) and to the Laplace transform C(p)/p at p = 1; R. T. Jones's 1 - 0.165 e^{-0.0455 s} - 0.335 e^{-0.3 s}
    within 0.01 (largest 9.6e-3 near s = 80, where the exact 1 - phi ~ 1/s outlasts its exponentials), and it
    is the two-lag C(p) of rs.JONES_THEODORSEN."""
    from scipy import integrate
    assert rs.wagner_function(0.0) == 0.5 and rs.wagner_function(-1.0) == 0.0
    assert rs.wagner_function(1e-12) == pytest.approx(0.5, abs=1e-10)
    assert 1.0 - rs.wagner_function(1e4) == pytest.approx(1e-4, rel=3e-3)
    assert rs.wagner_function(1e9) == pytest.approx(1.0 - 1e-9, abs=1e-15)
    s = np.linspace(0.0, 100.0, 2001)
    phi = rs.wagner_function(s)
    assert np.all(np.diff(phi) > 0)
    jones = rs.wagner_approximation(s)
    assert jones[0] == 0.5 and np.abs(phi - jones).max() < 0.01

    def low(k):
        return (complex(rs.theodorsen(k)).real - 1.0) / max(k, 1e-300)

    for sv in (0.5, 2.0, 10.0):
        sine = (special.sici(sv)[0] + integrate.quad(low, 0.0, 1.0, weight="sin", wvar=sv, limit=200)[0]
                + integrate.quad(lambda k: complex(rs.theodorsen(k)).real / k, 1.0, np.inf, weight="sin",
                                 wvar=sv, limlst=200)[0]) * 2.0 / np.pi
        assert rs.wagner_function(sv) == pytest.approx(sine, abs=1e-10)
    # int_0^inf phi(s) e^{-s} ds = C(1): Gauss-Laguerre on the smooth phi
    x, w = np.polynomial.laguerre.laggauss(60)
    assert np.sum(w * rs.wagner_function(x)) == pytest.approx(rs.theodorsen_laplace(1.0).real, abs=1e-8)
    # Jones's phi <-> C(p) = 1 - sum a p / (p + b): the same polynomials as rs.JONES_THEODORSEN
    (a1, b1), (a2, b2) = rs.WAGNER_JONES
    den = np.polymul([1, b1], [1, b2])
    num = np.polysub(den, np.polyadd(np.polymul([a1, 0], [1, b2]), np.polymul([a2, 0], [1, b1])))
    assert np.allclose(num, rs.JONES_THEODORSEN[0]) and np.allclose(den, rs.JONES_THEODORSEN[1])


def test_fourier_route_reproduces_kussner_and_wagner():
    """The numerical inverse Fourier transform that the cascade responses use, applied to the isolated airfoil's
    own frequency responses (Sears e^{-ik}, C(k) + ik/2; nothing subtracted), gives Kussner's psi (its own
    four exact forms) and Wagner's phi (branch cut) to 1e-7, the impulse 1/2 and the jump phi(0+) = 1/2; the
    estimated error bounds the actual one."""
    from rotor_ss.aero import indicial
    s = np.array([0.05, 0.3, 1.0, 1.9, 2.1, 4.0, 10.0, 30.0, 100.0])
    k, panels = indicial._panels(30.0)
    for kind, exact in (("gust", rs.kussner_function(s)), ("incidence", rs.wagner_function(s))):
        H = indicial._isolated_response(kind, k)
        r, jump, impulse, err = indicial._transform(H, k, panels, s, kind)
        actual = max(np.abs(r[0] - exact).max(), np.abs(r[1] + exact / 2).max())
        print(f"{kind}: actual error {actual:.1e}, estimated {err.max():.1e}")
        assert actual < 1e-7 and np.all(err >= np.abs(r[0] - exact))
        if kind == "incidence":
            assert np.allclose(impulse, [0.5, -0.5], atol=1e-6) and np.allclose(jump, [0.5, -0.25], atol=1e-5)


def test_cascade_kussner_function_tends_to_the_isolated_one():
    """Wide gap: the cascade Kussner function (gust lift, moment about the LE) tends to psi, -psi/2. Over
    s in [0, 50] the largest difference is 4.0e-2 at s/c = 20 (5.7e-3 for s <= 10), 7.3e-3 at s/c = 50, 4.2e-4 at
    200 (stagger 30, beta = 0): about 1/(s/c)^2 over a fixed time, while the final values differ by about
    (pi/2)/(s/c) (the steady in-phase row), reached only after a travel of the order of the gap."""
    s = np.linspace(0.0, 50.0, 101)
    psi = rs.kussner_function(s)
    worst = {}
    for gap_chord in (20.0, 50.0, 200.0):
        r = rs.indicial_gust_response(rs.WhiteheadCascade(gap_chord, 30.0), s, beta=0.0, k_max=20.0)
        worst[gap_chord] = max(np.abs(r.lift - psi).max(), np.abs(r.moment + psi / 2).max())
        if gap_chord == 20.0:
            assert np.abs(r.lift - psi)[s <= 10].max() < 1e-2
    print("max |psi_cascade - psi| on [0, 50]:", worst)
    assert worst[50.0] < 1e-2 and worst[20.0] / worst[200.0] > 50.0


def test_incidence_response_equals_statespace_step_response_of_a_fit():
    """The cascade's step-of-incidence response against control.step_response of the transient fit
    (rs.fit_transient, least squares, 3 lags, k <= 1): for the pattern cos(j beta), -A_A(p)/p = -(B2 p + B1 +
    sum G/(p + g)), the impulse -B2 and the StateSpace (A = -diag(g), B = 1, C = -G, D = -B1); for sin(j beta)
    the tilde terms with the opposite sign (A-dbar = -i P~). Agreement limited by the fit (k <= 1 fitted, so not
    at the earliest times): measured 7e-4 at beta = 0 (4e-6 from s = 2 on), 8e-3 at beta = 80 deg (7e-4 from
    s = 2; the fit's own error is 1.1e-4 there); the impulses to 3e-3 (7e-5 at beta = 0, 2.1e-3 at 80 deg)."""
    control = pytest.importorskip("control")
    cas = rs.WhiteheadCascade(1.0, 45.0)
    s = np.linspace(0.0, 40.0, 401)
    for beta, tol_all, tol_late in ((0.0, 2e-3, 2e-5), (2 * np.pi * 2 / 9, 2e-2, 2e-3)):
        fit = rs.fit_transient(cas, [beta], axis=0.0, method="least-squares", lags=3)
        exact = rs.indicial_incidence_response(cas, s, beta=beta, k_max=20.0)
        parts = []
        for B2, B1, G, sign in ((fit.B2, fit.B1, fit.G, -1.0), (fit.B2_tilde, fit.B1_tilde, fit.G_tilde, 1.0)):
            g = fit.g[0]
            sys = control.ss(np.diag(-g), np.ones((g.size, 1)), sign * G[0, :, :, 0].T, sign * B1[0, :, 0][:, None])
            y = np.asarray(control.step_response(sys, T=s).outputs).reshape(2, -1)
            parts.append((y, sign * B2[0, :, 0]))
        y = parts[0][0] + 1j * parts[1][0]
        impulse = parts[0][1] + 1j * parts[1][1]
        late = s >= 2.0
        for row, value in ((0, exact.lift), (1, exact.moment)):
            assert np.abs(y[row] - value).max() < tol_all, (beta, row)
            assert np.abs(y[row] - value)[late].max() < tol_late, (beta, row)
        assert np.abs(impulse - exact.impulse).max() < 3e-3
        assert exact.max_error < 1e-4


def test_negative_frequency_continuation_is_causal():
    """For beta not 0 or pi the response at negative frequency is conj F(|k|, -beta): the real patterns
    cos(j beta), sin(j beta) with (F(beta) + F(-beta))/2 and (F(beta) - F(-beta))/2i are causal, so their sine
    transform (of Re F) and cosine transform (of Im F) agree (Kramers-Kronig). Taking F(k, beta) alone as a real
    system's response (negative frequency conj F(|k|, beta)) breaks that: the two transforms then differ by more
    than 1e-2. The public result is r_cos + i r_sin, and beta, -beta combine to the real response of cos(j beta)."""
    from rotor_ss.aero import indicial
    cas = rs.WhiteheadCascade(1.0, 45.0)
    beta = 1.0
    s = np.linspace(0.2, 30.0, 60)
    k, panels = indicial._panels(20.0)
    F_plus, F_minus = indicial._frequency_response(cas, "gust", k, beta, False)
    for H in (0.5 * (F_plus + F_minus), (F_plus - F_minus) / 2j):
        r_sin = indicial._transform_range(H, k, panels, s, "gust", len(panels), "sin")[0]
        r_cos = indicial._transform_range(H, k, panels, s, "gust", len(panels), "cos")[0]
        assert np.abs(r_sin - r_cos).max() < 1e-5
    wrong_sin = indicial._transform_range(F_plus, k, panels, s, "gust", len(panels), "sin")[0]
    wrong_cos = indicial._transform_range(F_plus, k, panels, s, "gust", len(panels), "cos")[0]
    assert np.abs(wrong_sin - wrong_cos).max() > 1e-2
    plus = rs.indicial_gust_response(cas, s, beta=beta, k_max=20.0)
    minus = rs.indicial_gust_response(cas, s, beta=-beta, k_max=20.0)
    assert np.iscomplexobj(plus.lift) and np.abs(plus.lift.imag).max() > 1e-2
    assert np.allclose(plus.lift, np.conj(minus.lift), atol=1e-12)


def test_indicial_limits_and_final_values():
    """s = 0: the gust response starts at 0 (psi ~ sqrt(s)), the incidence response at its jump phi(0+); s -> inf:
    both reach the steady loads F(0) = G(0, beta) = [A_B, A_D](0, beta) about the axis (a frozen gust is an
    incidence change); s < 0: nothing."""
    cas = rs.WhiteheadCascade(0.8, -20.0)
    s = np.array([-1.0, 0.0, 1e-4, 100.0])
    for beta in (2.0,):
        A0 = cas.coefficients(0.0, beta, axis=0.3)
        for fn in (rs.indicial_gust_response, rs.indicial_incidence_response):
            r = fn(cas, s, beta=beta, axis=0.3, k_max=20.0)
            with pytest.raises(ValueError, match="read-only"):
                r.lift[0] = 1.0
            assert np.allclose(r.final, A0[:, 1], atol=1e-12)
            assert r.lift[0] == 0 and r.moment[0] == 0
            assert abs(r.lift[3] - r.final[0]) < 1e-4 and abs(r.moment[3] - r.final[1]) < 1e-4
            if r.kind == "gust":
                assert r.lift[1] == 0 and abs(r.lift[2]) < 0.01 and np.all(r.impulse == 0)
            else:
                assert abs(r.lift[2] - r.lift[1]) < 1e-3 and 0.3 < abs(r.impulse[0]) < 0.7


def test_indicial_response_of_the_isolated_airfoil_is_exact():
    """IsolatedAirfoil(): the responses are Kussner's and Wagner's functions exactly (the reference the cascade
    responses take out), the gust lift and the circulatory lift at the quarter chord, the impulse at midchord."""
    s = np.array([0.0, 0.3, 2.5, 40.0])
    gust = rs.indicial_gust_response(rs.IsolatedAirfoil(), s, axis=0.25, k_max=10.0)
    step = rs.indicial_incidence_response(rs.IsolatedAirfoil(), s, k_max=10.0)
    assert np.allclose(gust.lift, rs.kussner_function(s), rtol=0, atol=1e-15)
    assert np.allclose(gust.moment, 0.0, atol=1e-15)
    assert np.allclose(step.lift, rs.wagner_function(s), rtol=0, atol=1e-15)
    assert np.allclose(step.moment, -rs.wagner_function(s) / 2, rtol=0, atol=1e-15)
    assert np.allclose(step.impulse, [0.5, -0.5]) and np.allclose(step.final, [1.0, -0.5])


def test_indicial_bad_input_and_convergence_warning():
    cas = rs.WhiteheadCascade(1.0, 45.0)
    with pytest.raises(ValueError, match="incompressible models .*mach = 0.5"):
        rs.indicial_gust_response(rs.IsolatedAirfoil(mach=0.5), [1.0])
    plain = rs.TabulatedAero([0.0, 1.0], [0.0, 2 * np.pi], np.zeros((2, 2, 2, 2)))
    with pytest.raises(TypeError, match="aero .* carries no gust data"):
        rs.indicial_gust_response(plain, [1.0])
    with pytest.raises(TypeError, match="aero must be an aerodynamic model"):
        rs.indicial_incidence_response(None, [1.0])
    with pytest.raises(ValueError, match="s must be"):
        rs.indicial_gust_response(cas, [np.nan])
    with pytest.raises(ValueError, match="s must be"):
        rs.indicial_gust_response(cas, [1e4])
    with pytest.raises(ValueError, match="k_max"):
        rs.indicial_gust_response(cas, [1.0], k_max=1e4)
    with pytest.raises(TypeError, match="beta must be real numbers, not booleans"):
        rs.indicial_gust_response(cas, [1.0], beta=True)
    with pytest.raises(ValueError, match="k must lie in the table"):
        rs.indicial_incidence_response(plain, [1.0])
    with pytest.warns(rs.ConvergenceWarning, match="estimated error"):
        rs.indicial_incidence_response(rs.WhiteheadCascade(1e3, 0.0), [1.0, 5.0], k_max=10.0, tol=1e-12)


def test_indicial_response_of_tabulated_data():
    """A TabulatedAero built from the cascade on [0, k_max] (a user's CFD table, say) gives the cascade's gust
    response to the table's interpolation error (2e-5 measured with a cubic table at spacing 0.025). The step of
    incidence needs A_A / (ik), which magnifies the table's error near k = 0 by 1/k (2.4e-2 k there): the result
    is 1e-2 off at late times, and the error estimate (4e-2) says so with a ConvergenceWarning."""
    cas = rs.WhiteheadCascade(1.0, 45.0)
    k = np.linspace(0.0, 12.0, 481)
    beta = np.pi * np.arange(4) / 2
    table = rs.TabulatedAero(k, beta, cas.coefficients(k[:, None], beta[None, :]),
                             G=cas.gust_coefficients(k[:, None], beta[None, :]), method="cubic", periodic=True)
    s = np.array([0.5, 2.0, 10.0, 30.0])
    direct = rs.indicial_gust_response(cas, s, beta=np.pi, k_max=12.0)
    tabulated = rs.indicial_gust_response(table, s, beta=np.pi, k_max=12.0)
    assert np.abs(tabulated.lift - direct.lift).max() < 1e-4 and tabulated.k_max == 12.0
    direct = rs.indicial_incidence_response(cas, s, beta=np.pi, k_max=12.0)
    with pytest.warns(rs.ConvergenceWarning, match="estimated error"):
        tabulated = rs.indicial_incidence_response(table, s, beta=np.pi, k_max=12.0)
    assert np.all(tabulated.error >= np.abs(tabulated.lift - direct.lift))
