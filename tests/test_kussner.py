"""Quasi-steady forcing of thesis Section 4.1: Kussner's function psi(s), the moment (4-1) after a step in
angle of attack (Figure 15), and the criterion R/b >= 20 n / pi (4-2)."""

import warnings

import numpy as np
import pytest

import rotor_ss as rs

from .data.thesis_tables import SECTION_4_1


def test_sears_function_limits():
    """Sears' function: S(0) = 1 and |S(k)| -> 1 / sqrt(2 pi k) for large k (the classical asymptote)."""
    assert rs.sears(0.0) == pytest.approx(1.0)
    k = np.array([50.0, 200.0])
    np.testing.assert_allclose(np.abs(rs.sears(k)), 1 / np.sqrt(2 * np.pi * k), rtol=0.01)


def test_kussner_known_values_and_limits():
    """Figure 15: psi(0) = 0, psi ~ sqrt(2 s) / pi for s -> 0 (the classical small-s limit), psi -> 1, and
    psi rises monotonically."""
    assert rs.kussner_function(0.0) == 0.0
    assert rs.kussner_function(-1.0) == 0.0
    s_small = 1e-3
    assert rs.kussner_function(s_small) == pytest.approx(np.sqrt(2 * s_small) / np.pi, rel=1e-3)
    assert rs.kussner_function(1e4) == pytest.approx(1.0 - 1e-4, abs=1e-6)      # 1 - psi ~ 1/s
    s = np.array([0.5, 1, 2, 5, 10, 20, 50, 100])
    psi = rs.kussner_function(s)
    assert psi.shape == s.shape and np.all(np.diff(psi) > 0)
    # the exponential approximations (Sears-Sparks 1941, R. T. Jones) agree with the exact transform
    mid = (s >= 0.5) & (s <= 20)
    np.testing.assert_allclose(psi[mid], rs.kussner_approximation(s[mid]), atol=0.015)
    np.testing.assert_allclose(psi[mid], rs.kussner_approximation(s[mid], "jones"), atol=0.08)
    assert rs.kussner_approximation(0.0, "jones") == 0.0


def test_kussner_large_s_expansion():
    """1 - psi(s) = 1/s + (2 ln s + 2 ln 2 - 1/2)/s^2 + O(ln^2 s / s^3): the quadrature agrees with it to
    about 6 ln^2 s / s^3 below s = 2e4, where the expansion takes over, and psi stays monotonic across
    the switch. Regression: the quadrature alone gave psi(1e5) = 1 - 7e-11 instead of 1 - 1.0e-5."""
    s = np.array([1e3, 5e3, 1.5e4])
    gap = rs.kussner_function(s) - rs.kussner_asymptote(s)
    assert np.all(np.abs(gap) < 7 * np.log(s) ** 2 / s ** 3)
    big = np.array([1.99e4, 2e4, 1e5, 1e8])
    psi = rs.kussner_function(big)
    assert np.all(np.diff(psi) > 0) and np.all(psi < 1)
    assert 1 - psi[2] == pytest.approx(1.0002e-5, rel=1e-4)


def test_kussner_function_has_the_laplace_transform_of_the_gust_response():
    """Independent check of the sine transform: int_0^inf psi(s) e^{-ps} ds = S_LE(p)/p with the gust
    response continued to real p by modified Bessel functions, S_LE(p) = e^{-p} [(I0 - I1) C(p) + I1]
    (J0(-ip) = I0(p), J1(-ip) = -i I1(p)). Gauss-Legendre in s = u^2 on [0, 2] and s = 2 + v^2 on
    [2, 6] (psi's square-root behaviour at the leading edge and where the gust front leaves the trailing
    edge), panels out to s = 60."""
    from scipy import special
    p = 1.0
    x, w = np.polynomial.legendre.leggauss(24)
    nodes, weights = [], []
    for a, b, shift in ((0.0, np.sqrt(2.0), 0.0), (0.0, 2.0, 2.0)):   # s = shift + u^2
        u = 0.5 * (b - a) * (x + 1) + a
        nodes.append(shift + u ** 2)
        weights.append(0.5 * (b - a) * w * 2 * u)
    for a in np.arange(6.0, 60.0, 6.0):
        nodes.append(a + 3.0 * (x + 1))
        weights.append(3.0 * w)
    s, ws = np.concatenate(nodes), np.concatenate(weights)
    integral = np.sum(ws * rs.kussner_function(s) * np.exp(-p * s))
    C = rs.theodorsen_laplace(p).real
    S_le = np.exp(-p) * ((special.i0(p) - special.i1(p)) * C + special.i1(p))
    assert integral == pytest.approx(S_le / p, abs=1e-10)        # 5.5e-12 measured


def test_kussner_forms_agree_with_the_sine_transform():
    """The four forms of psi (small-s series up to s = 1, Chebyshev interpolant on (1, 2], branch-cut integral on
    (2, 2e4), large-s expansion) against the sine transform by adaptive quadrature (QAWO/QAWF), to 1e-10,
    including both sides of each switch (measured 4e-11)."""
    from rotor_ss.aero.kussner import _psi_quad
    s = np.array([1e-3, 0.05, 0.3, 0.7, 0.999, 1.001, 1.3, 1.77, 1.999, 2.001, 2.4, 3.7, 8.0, 31.0, 150.0])
    reference = np.array([_psi_quad(v) for v in s])
    assert np.abs(rs.kussner_function(s) - reference).max() < 1e-10


def test_kussner_tiny_huge_and_many_s():
    """Issue 14: 0 < s <= 1e-16 crashed the interpreter inside QUADPACK; the small-s series answers there, equal to
    its leading term sqrt(2 s) / pi to rounding. Huge s is finite and below 1; an array of many distinct s is one
    vectorized evaluation (the same values as one at a time); more than MAX_POINTS values are refused."""
    for s in (1e-300, 1e-100, 1e-16, 1e-12):
        assert rs.kussner_function(s) == pytest.approx(np.sqrt(2 * s) / np.pi, rel=1e-12)
    assert rs.step_gust_response(np.array([0.0, 1e-16, 5e-17]), axis=0.25).psi[1] > 0
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert rs.kussner_function(1e300) == 1.0 and 1.0 - rs.kussner_function(1e8) == pytest.approx(1e-8)
    s = np.linspace(-1.0, 60.0, 20001)
    psi = rs.kussner_function(s)
    assert np.all(np.isfinite(psi)) and np.all(np.diff(psi[s > 0]) > 0)
    picks = [0, 331, 523, 700, 4000, 19999]
    assert np.allclose(psi[picks], [rs.kussner_function(s[i]) for i in picks], rtol=0, atol=1e-15)
    from rotor_ss.aero.kussner import MAX_POINTS
    with pytest.raises(ValueError, match="s has .* values; .*MAX_POINTS"):
        rs.kussner_function(np.zeros(MAX_POINTS + 1))


def test_lean_integrand_is_the_sears_function():
    """The integrand of the sine transform is Re[S(k) e^{-ik}] with S from :func:`rotor_ss.sears`."""
    from rotor_ss.aero.kussner import _re_sears_le
    k = np.array([1e-8, 0.01, 0.3, 1.0, 7.0, 150.0])
    assert np.allclose([_re_sears_le(v) for v in k], np.real(rs.sears(k) * np.exp(-1j * k)), rtol=0, atol=1e-15)


def test_kussner_reaches_most_of_its_final_value_by_20_semichords():
    """Section 4.1: 'the blade must travel about 20 semichords for the moment ... to reach most of its
    steady-state value'."""
    psi20 = rs.kussner_function(20.0)
    print(f"psi(20) = {psi20:.4f}, psi(10) = {rs.kussner_function(10.0):.4f}")
    assert 0.9 < psi20 < 1.0


def test_step_moment_about_midchord_is_half_psi_4_1():
    """(4-1): M = 2 pi rho U^2 b^2 alpha_0 [psi(s) / 2] about midchord; the gust lift acts at the quarter chord,
    so the moment about the quarter chord vanishes."""
    s = np.array([0.0, 1.0, 5.0, 20.0])
    mid = rs.step_gust_response(s, axis=0.5)
    np.testing.assert_allclose(mid.moment, mid.psi / 2, rtol=1e-15)
    assert mid.quasi_steady_moment == 0.5
    np.testing.assert_allclose(mid.moment_error, 1 - mid.psi)
    quarter = rs.step_gust_response(s, axis=0.25, method="jones")
    np.testing.assert_allclose(quarter.moment, 0.0, atol=1e-15)


def test_quasi_steady_criterion_section_4_1_numbers():
    """(4-2) for NASA Test Rotor 12: R/b = 11; minimum R/b 6.4 for n = 1 and 12.7 for n = 2, so n = 2 warns."""
    rb = SECTION_4_1["R_over_b"]
    for n, printed in SECTION_4_1["min_R_over_b"].items():
        assert round(rs.quasi_steady_radius(n), 1) == printed
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        one = rs.quasi_steady_check(rb, 1)
    assert one.valid and one.semichords_per_half_cycle == pytest.approx(np.pi * 11)
    with pytest.warns(rs.QuasiSteadyWarning, match="12.7"):
        two = rs.quasi_steady_check(rb, 2, with_psi=True)
    assert not two.valid
    assert two.semichords_per_half_cycle == pytest.approx(17.28, abs=0.01)
    assert 0.9 < two.psi_at_half_cycle < rs.kussner_function(20.0)
    assert rs.quasi_steady_check(rb, 0).valid
    np.testing.assert_allclose(rs.quasi_steady_radius(np.array([1, 2])), [20 / np.pi, 40 / np.pi])


def test_bad_input():
    with pytest.raises(TypeError, match="engine_order"):
        rs.quasi_steady_check(11.0, 1.5)
    with pytest.raises(ValueError, match="radius_over_semichord"):
        rs.quasi_steady_check(-1.0, 1)
    with pytest.raises(ValueError, match="s must be finite"):
        rs.kussner_function(np.nan)
    with pytest.raises(ValueError, match="kind"):
        rs.kussner_approximation(1.0, "wagner")


def test_step_gust_response_plots_figure_15():
    """StepGustResponse.plot() draws Figure 15 through rotor_ss.plot.kussner_plot (one curve per response)."""
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    cplt = rs.step_gust_response(np.linspace(0.0, 30.0, 31), method="jones").plot(title="Figure 15")
    ax = cplt.axes[0, 0]
    assert len(ax.get_lines()) >= 1 and ax.get_title() == "Figure 15"
    plt.close(cplt.figure)
