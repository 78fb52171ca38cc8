"""The subsonic compressible cascade (rotor_ss.SubsonicCascade).

Oracles: Whitehead's incompressible cascade (M = 0, and the native compressible formulation
evaluated at M = 0 -- a different method), Prandtl-Glauert's exact steady mapping (k = 0),
the isolated airfoil (large gap), the Fourier integral of the other blades' kernel (no modes),
energy (pure plunge damped; acoustic energy flux away from the row), causality (the radiation branch is the limit of a growing oscillation), the resonance
formula of DESIGN.md (the cusp), symmetry, and the resolution (doubling it).
"""

import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import integrate

import rotor_ss as rs
from rotor_ss.aero._acoustic import RowModes
from rotor_ss.aero._glauert import glauert_grid
from rotor_ss.aero.possio import possio_kernel

DEG = np.pi / 180


def _native(cascade, k, beta):
    """The compressible formulation itself (SubsonicCascade(mach=0).coefficients delegates to Whitehead)."""
    k, beta = np.broadcast_arrays(np.asarray(k, float), np.asarray(beta, float))
    A, G = cascade._loads(k, beta)
    return A.reshape(k.shape + (2, 2)), G.reshape(k.shape + (2,))


@pytest.fixture(scope="module")
def grid_kb():
    return np.array([0.0, 0.1, 0.5, 1.0, 2.0])[:, None], np.deg2rad([0.0, 36.0, 72.0, 180.0, 300.0])[None, :]


@pytest.mark.parametrize("gap_chord, stagger", [(1.0, 45.0), (0.7, -30.0), (2.0, 0.0)])
def test_mach_zero_equals_whitehead(grid_kb, gap_chord, stagger):
    """M = 0 gives WhiteheadCascade's values: exactly through the public API, and to 1e-8 from the
    compressible formulation's own M = 0 limit (mode sum, Possio kernel at M = 0) -- two methods.
    Measured: 5e-13."""
    k, beta = grid_kb
    wh = rs.WhiteheadCascade(gap_chord, stagger).coefficients(k, beta)
    sub = rs.SubsonicCascade(gap_chord, stagger, 0.0)
    assert np.array_equal(sub.coefficients(k, beta), wh)
    A, _ = _native(sub, k, beta)
    assert np.abs(A - wh).max() < 1e-8


def test_small_mach_converges_to_whitehead(grid_kb):
    """M -> 0: O(M^2) for beta != 0 (measured rate 2.00). At beta = 0 the in-phase row radiates the
    m = 0 plane wave, cut on at every k > 0; the force component normal to the cascade line drives
    it and its velocity is M times its pressure, so the correction is O(M) times sin^2 xi (measured
    rate 1.00 at stagger 45; 2.0 at stagger 0, where that component vanishes)."""
    k, beta = grid_kb
    ref = {st_: rs.WhiteheadCascade(1.0, st_).coefficients(k, beta) for st_ in (45.0, 0.0)}
    d = {(m, st_): np.abs(rs.SubsonicCascade(1.0, st_, m).coefficients(k, beta) - ref[st_]).max(axis=(0, 2, 3))
         for m in (0.01, 0.02) for st_ in (45.0, 0.0)}
    rate45 = np.log2(d[0.02, 45.0] / d[0.01, 45.0])
    rate0 = np.log2(d[0.02, 0.0] / d[0.01, 0.0])
    assert np.all(np.abs(rate45[1:] - 2.0) < 0.05) and abs(rate45[0] - 1.0) < 0.05
    assert np.all(np.abs(rate0 - 2.0) < 0.1)


@pytest.mark.parametrize("gap_chord, stagger, mach", [(1.0, 45.0, 0.5), (0.6, -20.0, 0.8), (2.5, 60.0, 0.3),
                                                      (1.0, 0.0, 0.7)])
def test_steady_row_is_prandtl_glauert(gap_chord, stagger, mach):
    """k = 0, beta != 0: A(M; s, xi) = A_incompressible(s', xi') / sqrt(1 - M^2) with
    s' sin xi' = s sin xi, s' cos xi' = sqrt(1 - M^2) s cos xi. Measured: 1e-15 (4e-10 where
    Whitehead's own default resolution limits it, s' = 0.52)."""
    b = np.sqrt(1 - mach ** 2)
    xi = np.deg2rad(stagger)
    s2 = np.hypot(gap_chord * np.sin(xi), b * gap_chord * np.cos(xi))
    xi2 = np.rad2deg(np.arctan2(gap_chord * np.sin(xi), b * gap_chord * np.cos(xi)))
    beta = np.deg2rad([20.0, 90.0, 180.0, 250.0])
    A = rs.SubsonicCascade(gap_chord, stagger, mach).coefficients(0.0, beta, axis=0.3)
    W = rs.WhiteheadCascade(s2, xi2).coefficients(0.0, beta, axis=0.3) / b
    assert np.abs(A - W).max() < 1e-6


def test_large_gap_approaches_the_isolated_airfoil_slowly():
    """Wide rows tend to Possio's airfoil, but compressible neighbours couple through waves that
    spread cylindrically (amplitude ~ distance^-1/2), not through the 1/distance^2 dipole field of
    incompressible flow. Median over 16 phase angles of max|A - A_iso|, s/c = 2..16, k = 0.5,
    M = 0.5, stagger 30: measured log-log slope -0.88 (-0.6 to -0.85 in other cases; locally it
    wanders as resonances pass through k), against -2.5 for WhiteheadCascade -> Theodorsen. (Near an
    acoustic resonance the loads stay O(1) away from the isolated values at any gap, in a band of
    k that narrows like 1/gap^2: hence the median.)"""
    k, mach = 0.5, 0.5
    beta = np.deg2rad(np.linspace(5, 355, 16))
    gaps = np.array([2.0, 4.0, 8.0, 16.0])
    iso = rs.IsolatedAirfoil(mach=mach).coefficients(k)
    theo = rs.IsolatedAirfoil().coefficients(k)
    comp, inc = [], []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rs.AcousticResonanceWarning)
        for g in gaps:
            A = rs.SubsonicCascade(g, 30.0, mach).coefficients(k, beta)
            comp.append(np.median(np.abs(A - iso).max(axis=(1, 2))))
            inc.append(np.median(np.abs(rs.WhiteheadCascade(g, 30.0).coefficients(k, beta) - theo).max(axis=(1, 2))))
    slope = np.polyfit(np.log(gaps), np.log(comp), 1)[0]
    slope_inc = np.polyfit(np.log(gaps), np.log(inc), 1)[0]
    assert -1.0 < slope < -0.35
    assert slope_inc < -1.5
    assert comp[-1] > 10 * inc[-1]


@pytest.mark.parametrize("gap_chord, stagger, mach, beta_deg", [(1.0, 45.0, 0.5, 40.0), (0.8, -20.0, 0.7, 150.0)])
def test_cusp_sits_at_the_predicted_resonance(gap_chord, stagger, mach, beta_deg):
    """The loads have a square-root cusp exactly at the cut-off frequency of DESIGN.md,
    k_res = (sigma_m / (2 M s_c)) (-M sin xi +- sqrt(1 - M^2 cos^2 xi)): the steepest step of
    A_D(k) on a grid of spacing 1e-4 k_res ends at k_res; |A - A(k_res)| / sqrt(|k / k_res - 1|)
    tends to one finite constant from both sides; the value at k_res itself is finite. (The
    thesis's row, s/c = 1, stagger 45, M = 0.5: the 40 deg wave resonates at k = 0.4062.)"""
    sub = rs.SubsonicCascade(gap_chord, stagger, mach)
    beta = np.deg2rad(beta_deg)
    xi = np.deg2rad(stagger)
    kr = sub.acoustic_resonances(beta, 3.0)
    m = np.arange(-5, 6)
    sigma = beta + 2 * np.pi * m
    root = np.sqrt(1 - mach ** 2 * np.cos(xi) ** 2)
    design = (sigma[:, None] / (2 * mach * gap_chord)) * (-mach * np.sin(xi) + np.array([-root, root])[None, :])
    design = np.sort(design[(design > 0) & (design <= 3.0)])
    assert np.allclose(kr, design, rtol=1e-14)
    k0 = kr[0]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rs.AcousticResonanceWarning)
        kk = k0 * (1 + 1e-4 * np.arange(-8, 9))
        AD = sub.coefficients(kk, beta)[:, 1, 1]
        j = np.argmax(np.abs(np.diff(AD)))
        assert kk[j + 1] == k0
        at = sub.coefficients(k0, beta)
        assert np.all(np.isfinite(at))
        slope = [[abs(sub.coefficients(k0 * (1 + s * e), beta)[1, 1] - at[1, 1]) / np.sqrt(e)
                  for e in (1e-8, 1e-10)] for s in (1, -1)]
    slope = np.array(slope)
    assert np.all(slope > 0.1)
    assert np.allclose(slope[:, 0], slope[:, 1], rtol=0.01)
    assert np.allclose(slope[0], slope[1], rtol=0.01)


def test_resonance_warning_within_a_relative_1e_minus_3():
    """Within a relative 1e-3 of a resonance a warning names k, beta, the mode and the resonance;
    at 2e-3 there is none."""
    sub = rs.SubsonicCascade(1.0, 45.0, 0.5)
    beta = 40 * DEG
    k0 = sub.acoustic_resonances(beta, 1.0)[0]
    with pytest.warns(rs.AcousticResonanceWarning, match=r"k = 0\.406.*beta = 40 deg.*m = 0.*0\.406216"):
        sub.coefficients(k0 * (1 + 9e-4), beta)
    with warnings.catch_warnings():
        warnings.simplefilter("error", rs.AcousticResonanceWarning)
        sub.coefficients(k0 * (1 + 2e-3), beta)
        sub.coefficients(k0 * (1 - 2e-3), beta)


def test_cut_on_modes_change_at_the_resonance():
    """cut_on_modes lists the modes m (sigma_m = beta + 2 pi m) that propagate: the mode that
    resonates at k_res is cut off just below it and cut on just above (the thesis's row)."""
    sub = rs.SubsonicCascade(1.0, 45.0, 0.5)
    beta = 40 * DEG
    k0 = sub.acoustic_resonances(beta, 1.0)[0]
    assert sub.cut_on_modes(k0 * 0.999, beta).size == 0
    assert list(sub.cut_on_modes(k0 * 1.001, beta)) == [0]
    assert list(sub.cut_on_modes(0.5, beta + 2 * np.pi)) == [-1]       # the same wave, relabelled
    assert rs.SubsonicCascade(1.0, 45.0, 0.0).cut_on_modes(5.0, beta).size == 0
    assert rs.SubsonicCascade(1.0, 45.0, 0.0).acoustic_resonances(beta, 5.0).size == 0


@settings(max_examples=20, deadline=None)
@given(st.floats(0.4, 3.0), st.floats(-70.0, 70.0), st.floats(0.05, 0.9), st.floats(0.01, 4.0),
       st.floats(-np.pi, np.pi))
def test_pure_plunge_is_damped(gap_chord, stagger, mach, k, beta):
    """Energy: a plunging blade row does work on the flow at every subsonic point (no bending flutter)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rs.AcousticResonanceWarning)
        A = rs.SubsonicCascade(gap_chord, stagger, mach).coefficients(k, beta)
    assert A[0, 0].imag < 0


def test_cut_on_modes_radiate_away_from_the_row():
    """The radiation branch (docs/theory.md (C15), chosen by causality) carries acoustic energy away
    from the row on both sides: the normal component of the Blokhintsev flux
    <(p + u)(u_vec + M^2 p x)> of every cut-on mode is positive for the downstream root and
    negative for the upstream one (300 random rows, 2364 modes)."""
    rng = np.random.default_rng(3)
    count = 0
    for _ in range(300):
        g, xi, M = rng.uniform(0.3, 5), np.deg2rad(rng.uniform(-80, 80)), rng.uniform(0.05, 0.95)
        k, beta = rng.uniform(0.05, 10), rng.uniform(0, 2 * np.pi)
        rm = RowModes(g, xi, M)
        S, C = np.sin(xi), np.cos(xi)
        for m in rm.cut_on(k, beta):
            sigma = rm.sigma(beta, m)
            abar, q = rm.roots(k, sigma)
            for side, alpha in ((1, abar + C * q / rm.B), (-1, abar - C * q / rm.B)):
                alpha = float(np.real(alpha))
                ky = (sigma - alpha * S) / C
                assert abs(M * M * (k + alpha) ** 2 - alpha ** 2 - ky ** 2) < 1e-9 * (1 + k * k + sigma * sigma)
                p = 1.0
                u, v = -alpha * p / (k + alpha), -ky * p / (k + alpha)          # y-momentum, x-momentum
                flux = 0.5 * np.real(np.conj(p + u) * (C * u - S * v + C * M * M * p))
                assert np.sign(flux) == side
                count += 1
    assert count > 2000


def test_radiation_branch_is_the_limit_of_a_growing_oscillation():
    """Causality: with k -> k - i eps (exp(i k t) growing) no root sits on the real axis; the
    downstream root is the one in the upper half plane. For every mode (cut on or off) the
    production roots at real k are the eps -> 0 limits of those, found here from the quadratic by
    numpy.roots."""
    rng = np.random.default_rng(5)
    for _ in range(40):
        g, xi, M = rng.uniform(0.3, 5), np.deg2rad(rng.uniform(-80, 80)), rng.uniform(0.05, 0.95)
        k, beta = rng.uniform(0.05, 10), rng.uniform(0, 2 * np.pi)
        rm = RowModes(g, xi, M)
        S, C = np.sin(xi), np.cos(xi)
        for m in range(-6, 7):
            sigma = rm.sigma(beta, m)
            abar, q = rm.roots(k, sigma)
            kc = k - 1e-7j
            B = 1 - M * M * C * C
            roots = np.roots([B, -2 * (C * C * M * M * kc + sigma * S), -(C * C * M * M * kc * kc - sigma ** 2)])
            up = roots[np.argmax(roots.imag)]
            assert roots.imag.min() < 0 < roots.imag.max()
            assert abs(up - (abar + C * q / B)) < 1e-5 * (1 + abs(up))


def _cquad(f, a, b):
    opts = dict(limit=400, epsabs=1e-13, epsrel=1e-11)
    return (integrate.quad(lambda t: f(t).real, a, b, **opts)[0]
            + 1j * integrate.quad(lambda t: f(t).imag, a, b, **opts)[0])


def _others_by_fourier_integral(r, k, mach, gap_chord, stagger, beta):
    """The other blades' upwash kernel at r from its Fourier form (no modes, no residues):
    (1 / 2 pi) int e^{i alpha r} (i gamma / 2) (S(alpha) - 1) / (k + alpha) d alpha, S - 1 the row's
    geometric series sum_{n != 0} e^{-gamma |n| h + i n (beta - alpha a)} in closed form (docs/theory.md
    (C2), (C3)), along the real axis with small half circles round the branch points, the wake pole
    and the real poles of S (the cut-on modes), each passed on the side causality gives it
    (found here by moving k to k - 1e-8 i)."""
    g = 2 * gap_chord
    xi = np.deg2rad(stagger)
    a, h = g * np.sin(xi), g * np.cos(xi)
    b2 = 1 - mach ** 2
    mu, K = k * mach ** 2 / b2, k * mach / b2

    def f(al):
        w1 = (al - (mu + K)) * np.exp(-1j * np.pi / 2)          # cut of sqrt(al - (mu + K)) downward
        w2 = (al - (mu - K)) * np.exp(1j * np.pi / 2)           # cut of sqrt(al - (mu - K)) upward
        gam = np.sqrt(b2) * np.sqrt(w1 + 0j) * np.sqrt(w2 + 0j)
        qp = np.exp(-gam * h + 1j * (beta - al * a))
        qm = np.exp(-gam * h - 1j * (beta - al * a))
        return np.exp(1j * al * r) * (1j * gam / 2) * (qp / (1 - qp) + qm / (1 - qm)) / (k + al) / (2 * np.pi)

    up = [(mu + K, False), (mu - K, True), (-k, True)]           # (point, moves up under k -> k - i eps)
    S, C, B = np.sin(xi), np.cos(xi), 1 - mach ** 2 * np.cos(xi) ** 2
    for m in range(-60, 61):
        sig = (beta + 2 * np.pi * m) / g
        quad = lambda kk: [B, -2 * (C * C * mach ** 2 * kk + sig * S), -(C * C * mach ** 2 * kk * kk - sig * sig)]
        roots = np.roots(quad(k))
        if np.all(np.abs(roots.imag) < 1e-12):
            moved = np.roots(quad(k - 1e-8j))
            up += [(x, moved[np.argmin(np.abs(moved - x))].imag > 0) for x in roots.real]
    up.sort()
    rho = 0.3 * min(np.diff([x for x, _ in up]).min(), 0.05)
    end = 60 / (np.sqrt(b2) * h)
    total, left = 0.0, -end
    for x, moves_up in up:
        total += _cquad(f, left, x - rho)
        sign = 1 if moves_up else -1                            # pass below what moves up
        z = lambda t: x + rho * np.exp(1j * (np.pi + sign * t))
        total += _cquad(lambda t: f(z(t)) * 1j * sign * (z(t) - x), 0, np.pi)
        left = x + rho
    return total + _cquad(f, left, end), len(up) - 3


@pytest.mark.parametrize("gap_chord, stagger, mach, k, beta_deg", [(1.0, 45.0, 0.5, 1.2, 40.0),
                                                                    (1.5, -30.0, 0.7, 2.0, 200.0)])
def test_row_kernel_equals_its_fourier_integral(gap_chord, stagger, mach, k, beta_deg):
    """Two formulations of the other blades' kernel at real k with cut-on modes: the production one
    (acoustic mode sum with the radiation branch (C15), minus Possio's kernel, (C17)-(C18)) and the
    Fourier integral along the causally indented real axis. Measured: 2e-14 (1 and 3 cut-on modes)."""
    sub = rs.SubsonicCascade(gap_chord, stagger, mach)
    beta = np.deg2rad(beta_deg)
    n, n_cheb = sub._resolution(np.array([k]))[0]
    grid = glauert_grid(int(n), int(n_cheb))
    row, border = sub._row_nodes(grid, np.array([k]), beta)
    _, iso = possio_kernel(grid, np.array([k]), mach)
    assert border is None and sub.cut_on_modes(k, beta).size >= 1
    for j in (3, grid.n_cheb // 2):                            # r ~ 2 and the node nearest 0 (r < 0)
        ref, poles = _others_by_fourier_integral(grid.cheb_nodes[j], k, mach, gap_chord, stagger, beta)
        assert poles == 2 * sub.cut_on_modes(k, beta).size
        assert abs(row[0, j] - iso[0, j] - ref) < 1e-11


def test_mirror_symmetry():
    """Seen upside down, the row of stagger xi is the row of stagger -xi with the waves reversed:
    A(k, beta; xi) = A(k, -beta; -xi), every coefficient and the gust (as for WhiteheadCascade)."""
    k = np.array([0.0, 0.3, 1.7])[:, None]
    beta = np.deg2rad([0.0, 40.0, 250.0])[None, :]
    for g, st_, M in [(1.0, 45.0, 0.5), (0.7, 20.0, 0.8)]:
        a, b = rs.SubsonicCascade(g, st_, M), rs.SubsonicCascade(g, -st_, M)
        assert np.abs(a.coefficients(k, beta) - b.coefficients(k, -beta)).max() < 1e-12
        assert np.abs(a.gust_coefficients(k, beta) - b.gust_coefficients(k, -beta)).max() < 1e-12
        w = rs.WhiteheadCascade(g, st_).coefficients(k, beta)
        assert np.abs(w - rs.WhiteheadCascade(g, -st_).coefficients(k, -beta)).max() < 1e-9


def test_frozen_gust_is_an_incidence_change():
    """k = 0 (beta != 0): G_L = A_B and G_M = A_D about the leading edge; the gust moment moves as
    G_M + 2 eta G_L; at beta = 0 both return the k -> 0+ limit (within 1e-6 of k = 1e-6)."""
    sub = rs.SubsonicCascade(1.0, 45.0, 0.6)
    beta = np.deg2rad([30.0, 150.0, 270.0])
    A = sub.coefficients(0.0, beta)
    G = sub.gust_coefficients(0.0, beta)
    assert np.array_equal(G, A[..., 1])
    assert np.allclose(sub.gust_coefficients(0.4, beta, axis=0.25)[:, 1],
                       sub.gust_coefficients(0.4, beta)[:, 1] + 0.5 * sub.gust_coefficients(0.4, beta)[:, 0])
    assert np.abs(sub.coefficients(0.0, 0.0) - sub.coefficients(1e-6, 0.0)).max() < 1e-4
    assert np.abs(sub.coefficients(0.0, 0.0) - sub.coefficients(1e-9, 0.0)).max() < 1e-6
    assert np.abs(sub.gust_coefficients(0.0, 0.0) - sub.gust_coefficients(1e-9, 0.0)).max() < 1e-6


def test_incompressible_wide_row_gust_is_sears():
    """The formulation's own M = 0 gust at s/c = 30 is Sears' function within the 1/s^2 influence
    of the neighbours (measured 4e-4), lift at the quarter chord."""
    k = np.array([0.1, 0.5, 2.0])
    _, G = _native(rs.SubsonicCascade(30.0, 30.0, 0.0), k, 1.0)
    assert np.abs(G[:, 0] - rs.sears(k)).max() < 2e-3
    assert np.abs(G[:, 1] + 0.5 * G[:, 0]).max() < 2e-3


@pytest.mark.parametrize("gap_chord, stagger, mach, k, beta", [
    (1.0, 45.0, 0.5, 20.0, 0.7),                   # high k
    (0.3, 30.0, 0.6, 1.0, 2.0),                    # small gap
    (1.0, 75.0, 0.7, 1.5, 4.0),                    # large stagger
    (1.0, 45.0, 0.5, 0.4062155789 * 1.0005, 40 * DEG),   # within 5e-4 of a resonance (bordered)
    (1.0, 45.0, 0.5, 0.0, 0.0),                    # the k -> 0+ limit at beta = 0
])
def test_doubling_every_resolution_changes_nothing(gap_chord, stagger, mach, k, beta):
    """Glauert modes and Chebyshev nodes doubled (the mode sums already run to 6e-16 at every node):
    no coefficient changes by more than 1e-7 (measured at most 2e-11)."""
    sub = rs.SubsonicCascade(gap_chord, stagger, mach)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rs.AcousticResonanceWarning)
        A1, G1 = sub.coefficients(k, beta), sub.gust_coefficients(k, beta)
        sub._scale, sub._cache = 2, None
        A2, G2 = sub.coefficients(k, beta), sub.gust_coefficients(k, beta)
    assert np.abs(A1 - A2).max() < 1e-7 * max(1.0, np.abs(A1).max())
    assert np.abs(G1 - G2).max() < 1e-7


def test_shapes_axis_and_broadcasting():
    sub = rs.SubsonicCascade(1.0, 45.0, 0.5)
    k = np.array([0.1, 0.5, 1.0])[:, None]
    beta = np.deg2rad([36.0, 72.0])[None, :]
    A = sub.coefficients(k, beta)
    G = sub.gust_coefficients(k, beta)
    assert A.shape == (3, 2, 2, 2) and G.shape == (3, 2, 2)
    assert np.allclose(sub.coefficients(k, beta, axis=0.4), rs.transfer_axis(A, 0.4, 0.0))
    assert np.allclose(A[1, 0], sub.coefficients(0.5, 36 * DEG))
    assert np.allclose(sub.coefficients(0.5, 36 * DEG + 2 * np.pi), A[1, 0], atol=1e-12)


@pytest.mark.parametrize("kwargs, kind, match", [
    (dict(mach=-0.1), ValueError, "mach must be >= 0"), (dict(mach=1.0), ValueError, "supersonic"),
    (dict(mach=float("nan")), ValueError, "mach"), (dict(mach=True), TypeError, "mach"),
    (dict(mach="0.5"), TypeError, "mach"), (dict(mach=None), TypeError, "mach"),
    (dict(gap_chord=0.0), ValueError, "gap_chord"), (dict(gap_chord=True), TypeError, "gap_chord"),
    (dict(stagger_deg=90.0), ValueError, "stagger_deg"), (dict(stagger_deg=float("inf")), ValueError, "stagger_deg"),
])
def test_bad_construction_is_refused(kwargs, kind, match):
    args = dict(gap_chord=1.0, stagger_deg=45.0, mach=0.5)
    args.update(kwargs)
    with pytest.raises(kind, match=match):
        rs.SubsonicCascade(**args)


def test_bad_arguments_are_refused():
    sub = rs.SubsonicCascade(1.0, 45.0, 0.5)
    for method in (sub.coefficients, sub.gust_coefficients):
        with pytest.raises(ValueError, match="k must be"):
            method(-0.1, 0.3)
        with pytest.raises(ValueError, match="beta"):
            method(0.1, np.nan)
        with pytest.raises(TypeError, match="k"):
            method(True, 0.3)
        with pytest.raises(TypeError, match="beta"):
            method(0.3, "0.3")
    with pytest.raises(ValueError, match="k_max"):
        sub.acoustic_resonances(0.3, -1.0)


def test_extreme_inputs_are_refused_quickly():
    """Bounded work: a gap or stagger that would need millions of modes, and a k beyond the
    resolution, end in a ValueError naming the parameter, at once."""
    with pytest.raises(ValueError, match="gap_chord"):
        rs.SubsonicCascade(1e12, 45.0, 0.5)
    with pytest.raises(ValueError, match="stagger_deg"):
        rs.SubsonicCascade(1.0, 89.99, 0.5)
    with pytest.raises(ValueError, match="k = 1e"):
        rs.SubsonicCascade(1.0, 45.0, 0.5).coefficients(1e300, 0.3)
    with pytest.raises(ValueError, match="k_max"):
        rs.SubsonicCascade(1.0, 45.0, 0.5).acoustic_resonances(0.3, 1e300)
