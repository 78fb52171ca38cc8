"""Possio's compressible isolated airfoil (rotor_ss.aero.possio, IsolatedAirfoil(mach=...)).

Oracles: an independent evaluation of the kernel (branch-cut integral of its Fourier
representation, by quadrature), Theodorsen and Sears (M -> 0), Prandtl-Glauert (k = 0), piston
theory (k -> infinity), energy (pure plunge is damped) and the resolution (doubling it).
"""

import numpy as np
import pytest
from scipy import integrate

import rotor_ss as rs
from rotor_ss.aero._glauert import glauert_grid
from rotor_ss.aero.possio import isolated_resolution, possio_kernel, possio_solve


def _cquad(f, a, b):
    opts = dict(limit=200, epsabs=1e-14, epsrel=1e-12)
    return (integrate.quad(lambda t: f(t).real, a, b, **opts)[0]
            + 1j * integrate.quad(lambda t: f(t).imag, a, b, **opts)[0])


def _kernel_by_branch_cut(r, k, M):
    """K(r) = (i b / 4 pi) e^{i mu r} int e^{i lam r} sqrt(lam^2 - K^2) / (lam + k') dlam (docs/theory.md (C4)),
    the contour passing above +K and below -K (causality), closed upward for r > 0 (the wake pole
    lam = -k' and the cut from -K) and downward for r < 0 (the cut from +K)."""
    b = np.sqrt(1 - M * M)
    K, mu, kp = k * M / b ** 2, k * M * M / b ** 2, k / b ** 2

    def sq_down(w):                      # sqrt with its cut along the negative imaginary axis
        return np.exp(1j * np.pi / 4) * np.sqrt(w * np.exp(-1j * np.pi / 2) + 0j)

    def sq_up(w):                        # sqrt with its cut along the positive imaginary axis
        return np.exp(-1j * np.pi / 4) * np.sqrt(w * np.exp(1j * np.pi / 2) + 0j)

    if r > 0:
        lam = -kp
        residue = np.exp(1j * lam * r) * sq_down(lam - K) * sq_up(lam + K)
        jump = lambda t: 2 * np.exp(-1j * np.pi / 4) * 1j * np.sqrt(t)
        f = lambda t: np.exp(1j * (-K + 1j * t) * r) * sq_down(-K + 1j * t - K) * jump(t) / (-K + 1j * t + kp)
        val = 2j * np.pi * residue + 1j * _cquad(f, 0, np.inf)
    else:
        jump = lambda t: 2 * np.exp(1j * np.pi / 4) * 1j * np.sqrt(t)
        f = lambda t: np.exp(1j * (K - 1j * t) * r) * sq_up(K - 1j * t + K) * jump(t) / (K - 1j * t + kp)
        val = 1j * _cquad(f, 0, np.inf)
    return (1j * b / (4 * np.pi)) * np.exp(1j * mu * r) * val


@pytest.mark.parametrize("k, mach", [(0.5, 0.5), (2.0, 0.3), (1.0, 0.8)])
def test_kernel_equals_its_branch_cut_integral(k, mach):
    """Two formulations of Possio's kernel agree: the Hankel-function form with its exact split
    -beta/(2 pi r) + A ln|r| + B (docs/theory.md (C6)-(C9)) and the Fourier integral of (C4)
    evaluated around its branch cuts by quadrature. Measured: 2e-15."""
    grid = glauert_grid(24, 48)
    _, nodes = possio_kernel(grid, np.array([k]), mach)
    for j in (0, 7, 20, 27, 40, 47):
        r = grid.cheb_nodes[j]
        assert abs(nodes[0, j] - _kernel_by_branch_cut(r, k, mach)) < 1e-12


@pytest.fixture(scope="module")
def theodorsen_k():
    return np.array([0.0, 0.05, 0.3, 1.0, 3.0, 10.0])


def test_mach_zero_formulation_is_theodorsen_and_sears(theodorsen_k):
    """The compressible formulation evaluated at M = 0 (its own limit formulas, not a delegation)
    reproduces Theodorsen, thesis (2-48), and Sears' function with the lift at the quarter chord.
    Measured: 9e-13 on coefficients of size up to 50 (k = 10)."""
    k = theodorsen_k
    A, G = possio_solve(k, 0.0)
    T = rs.IsolatedAirfoil().coefficients(k)
    assert np.all(np.abs(A - T) <= 1e-12 * (1 + np.abs(T)))
    assert np.allclose(G[:, 0], rs.sears(k), rtol=0, atol=1e-12)
    assert np.allclose(G[:, 1], -0.5 * G[:, 0], rtol=0, atol=1e-12)
    assert np.array_equal(rs.IsolatedAirfoil(mach=0.0).coefficients(k), T)        # mach = 0 stays Theodorsen
    assert np.allclose(rs.IsolatedAirfoil().gust_coefficients(k)[:, 0], rs.sears(k), atol=1e-15)


def test_small_mach_tends_to_theodorsen_as_mach_squared(theodorsen_k):
    """M -> 0: the loads differ from Theodorsen's by O(M^2) times a slowly varying log (the kernel's
    K^2 ln K terms, K = k M / (1 - M^2)): measured log-log slope 1.85-1.90 between M = 1e-3 and 1e-2
    for k <= 3, and at M = 1e-4 a relative difference of 5e-9 (k = 0.05) to 2e-7 (k = 3), below
    3e-8 (1 + k^2). (The expansion is in M k: at k = 10 it is 2e-6.)"""
    k = theodorsen_k[1:5]
    T = rs.IsolatedAirfoil().coefficients(k)
    scale = np.abs(T).max(axis=(-2, -1))

    def rel(m):
        return np.abs(rs.IsolatedAirfoil(mach=m).coefficients(k) - T).max(axis=(-2, -1)) / scale

    slope = np.log10(rel(1e-2) / rel(1e-3))
    assert np.all((slope > 1.8) & (slope < 2.0))
    assert np.all(rel(1e-4) < 3e-8 * (1 + k ** 2))


@pytest.mark.parametrize("mach", [0.3, 0.7])
def test_steady_loads_are_prandtl_glauert(mach):
    """k = 0: the compressible steady airfoil is the incompressible one with loads / sqrt(1 - M^2)."""
    A = rs.IsolatedAirfoil(mach=mach).coefficients(0.0, axis=0.25)
    T = rs.IsolatedAirfoil().coefficients(0.0, axis=0.25) / np.sqrt(1 - mach ** 2)
    assert np.allclose(A, T, rtol=0, atol=1e-13)


@pytest.mark.parametrize("mach, k", [(0.5, (5.0, 10.0, 20.0)), (0.8, (2.5, 5.0, 10.0))])
def test_plunge_lift_tends_to_piston_theory(mach, k):
    """High frequency: each face acts as a piston, 2 pi A_A -> -4 i k / M (h up, lift up). The
    relative distance falls like 1/k (measured |ratio - 1| k = 0.82, 0.46, 0.56 at M = 0.5 for
    k = 5, 10, 20; 0.32, 0.18, 0.24 at M = 0.8 for k = 2.5, 5, 10)."""
    k = np.array(k)
    A = rs.IsolatedAirfoil(mach=mach).coefficients(k)
    error = np.abs(2 * np.pi * A[:, 0, 0] / (-4j * k / mach) - 1.0)
    assert np.all(error * k < 1.0)
    assert error[2] < error[0]


def test_pure_plunge_is_damped():
    """Energy: a plunging isolated airfoil does work on the flow at every subsonic M and k > 0."""
    for mach in (0.1, 0.5, 0.85):
        A = rs.IsolatedAirfoil(mach=mach).coefficients(np.array([0.01, 0.2, 1.0, 4.0]))
        assert np.all(A[:, 0, 0].imag < 0)


def test_frozen_gust_is_an_incidence_change():
    """k = 0: a uniform upwash w0 is the incidence w0 / U: G_L = A_B, G_M = A_D about the leading edge."""
    iso = rs.IsolatedAirfoil(mach=0.6)
    A = iso.coefficients(0.0)
    G = iso.gust_coefficients(0.0)
    assert np.allclose(G, A[:, 1] if A.ndim == 3 else A[..., 1], atol=1e-14)
    G1 = iso.gust_coefficients([0.0, 0.7], axis=0.3)
    G0 = iso.gust_coefficients([0.0, 0.7])
    assert np.allclose(G1[:, 1], G0[:, 1] + 0.6 * G0[:, 0], atol=1e-15)


@pytest.mark.parametrize("k, mach", [(0.5, 0.3), (5.0, 0.8), (20.0, 0.5)])
def test_doubling_the_resolution_changes_nothing(k, mach):
    """Glauert modes and Chebyshev nodes doubled: the coefficients change by < 1e-10 (measured 1e-13)."""
    n, n_cheb = isolated_resolution(k, mach)
    A1, G1 = possio_solve(np.array([k]), mach)
    A2, G2 = possio_solve(np.array([k]), mach, n_modes=2 * n, n_cheb=2 * n_cheb)
    assert np.abs(A1 - A2).max() < 1e-10 * max(1.0, np.abs(A1).max())
    assert np.abs(G1 - G2).max() < 1e-10


@pytest.mark.parametrize("mach, kind, match", [
    (-0.1, ValueError, "mach must be >= 0"), (1.0, ValueError, "supersonic"), (1.5, ValueError, "supersonic"),
    (float("nan"), ValueError, "mach must be finite"), (True, TypeError, "mach"), ("0.5", TypeError, "mach"),
    (None, TypeError, "mach"),
])
def test_bad_mach_is_refused(mach, kind, match):
    with pytest.raises(kind, match=match):
        rs.IsolatedAirfoil(mach=mach)


def test_extreme_frequencies_give_finite_values_or_name_k():
    """k large: finite coefficients growing like k^2 (Theodorsen up to 1e150), else a ValueError
    naming k -- also for mach > 0, where the solver's resolution ends (issue 14)."""
    A = rs.IsolatedAirfoil().coefficients(1e149)
    assert np.all(np.isfinite(A)) and abs(A[0, 0].real - 0.5e298) < 1e284
    for mach in (0.0, 0.5):
        with pytest.raises(ValueError, match="k"):
            rs.IsolatedAirfoil(mach=mach).coefficients(1e300)
    for bad in (True, None):
        with pytest.raises(TypeError, match="k"):
            rs.theodorsen(bad)
        with pytest.raises(TypeError, match="p must"):
            rs.theodorsen_laplace(bad)
        with pytest.raises(TypeError, match="k"):
            rs.IsolatedAirfoil(mach=0.5).coefficients(bad)
