"""The independent reference solver at 0 < M < 1 (Possio, the subsonic cascade), and the production
compressible aerodynamics against it.

Checks of the reference itself come from physics (no printed compressible table was found in the
literature available to the project): its kernel against direct quadrature of its defining integral,
M -> 0 (Theodorsen, O(M^2)), k = 0 (Prandtl-Glauert, against the incompressible production solver at
the mapped geometry), the piston limit, the large-gap rate and the acoustic resonances' cusps.
Then ``SubsonicCascade`` and ``IsolatedAirfoil(mach=...)`` are compared with the stored reference
values at points no document tabulates (``tests/data/reference_points.json``).
"""

import json
import math
import pathlib

import numpy as np
import pytest
from scipy import integrate, special

import rotor_ss as rs

from .reference import CascadeReference, IsolatedReference
from .reference.generate import resonances
from .reference.possio import _f_regular, _f_singular, _h, flow_constants

DATA = pathlib.Path(__file__).parent / "data"
TOL = 1e-6          # production vs reference, times max(1, |A|): 20x the reference's worst self-convergence
                    # (5e-8) and 100x below acceptance (1e-4); measured worst 2.7e-9 (SubsonicCascade)
FAST = (16, 32, 64, 128)   # lattice levels for live solves where 1e-7 is plenty
CUSP = (16, 32, 64)        # 1e-6: plenty beside the 1e-3 changes a cusp makes


def _unpack(a):
    a = np.asarray(a)
    return a[..., 0] + 1j * a[..., 1]


@pytest.fixture(scope="session")
def points():
    return json.loads((DATA / "reference_points.json").read_text())["points"]


# ------------------------------------------------------------------ the reference's own checks

@pytest.mark.parametrize("k, mach", [(1.0, 0.8), (0.1, 0.3)])
def test_possio_kernel_matches_direct_quadrature(k, mach):
    """(R5)-(R8): F(r) = int_{-inf}^{r} exp(i nu u) h(u) du by QUADPACK's Fourier-integral rule along
    the real axis (r < 0), and its regular part across the load point u = 0 by adaptive quadrature
    (r < 0 < r'), against the module's closed forms, contour tail and Chebyshev/Taylor rules: 1e-9."""
    bm, _, K, nu = flow_constants(k, mach)
    c = nu + K / bm
    g = lambda w: 0.25j * K * special.hankel2e(1, K * w / bm) / w   # exp(-i nu w) h(-w) = exp(-i c w) g(w)
    r = -0.6
    direct = 0.0
    for part, unit in ((np.real, 1.0), (np.imag, 1j)):
        cos = integrate.quad(lambda w: part(g(w)), -r, np.inf, weight="cos", wvar=c, limlst=200)[0]
        sin = integrate.quad(lambda w: part(g(w)), -r, np.inf, weight="sin", wvar=c, limlst=200)[0]
        direct += unit * (cos - 1j * sin)
    mine = _f_singular(r, k, mach) + _f_regular(np.array([r]), k, mach)[0]
    assert abs(mine - direct) < 1e-9

    def regular(u):
        return np.exp(1j * nu * u) * (_h(np.atleast_1d(u), k, mach)[0] + bm / (2 * np.pi * u * u))
    a, b = -0.7, 1.3
    across = sum(unit * integrate.quad(lambda u: part(regular(u)), a, b, points=[0.0], limit=200,
                                       epsabs=1e-13)[0] for part, unit in ((np.real, 1.0), (np.imag, 1j)))
    F = _f_regular(np.array([a, b]), k, mach)
    assert abs((F[1] - F[0]) - across) < 1e-9


def test_possio_small_mach_tends_to_theodorsen_as_mach_squared_log_mach():
    """M -> 0: the isolated airfoil's coefficients approach Theodorsen's (the reference's M = 0, itself
    Theodorsen to 1e-12) as M^2 (a ln M + b), not as a pure M^2: the kernel's K^2 ln K term
    (K = k M / bm, (R6)) gives the logarithm. With M halved twice, (A(M) - A(0)) / M^2 steps by the
    same amount (a ln 2, measured 0.038 for A_A) each time: second difference < 5 % of the first."""
    k = 0.6
    A0 = IsolatedReference(0.0).solve(k, axis=0.3, levels=FAST).coefficients
    c = [(IsolatedReference(M).solve(k, axis=0.3, levels=FAST).coefficients - A0) / M ** 2
         for M in (0.025, 0.05, 0.1)]
    first = np.max(np.abs(c[1] - c[0]))
    assert first > 0.01                                   # the logarithm is there ...
    assert np.max(np.abs(c[2] - 2 * c[1] + c[0])) < 0.05 * first   # ... and nothing slower than M^2
    assert np.max(np.abs(c[0])) < 1.0


@pytest.mark.parametrize("gap_chord, stagger, mach, beta_deg", [(1.0, 45.0, 0.5, 60.0), (0.8, -30.0, 0.7, 150.0)])
def test_prandtl_glauert_at_k0(gap_chord, stagger, mach, beta_deg):
    """k = 0, beta != 0: A(M; s, xi) sqrt(1 - M^2) = A_incompressible(s', xi') with
    s' sin xi' = s sin xi, s' cos xi' = sqrt(1 - M^2) s cos xi (DESIGN.md), against the production
    incompressible solver at the mapped geometry (independent of the reference) to 1e-8; the isolated
    airfoil's quasi-steady loads are the incompressible ones / sqrt(1 - M^2) exactly."""
    bm = math.sqrt(1 - mach ** 2)
    xi = math.radians(stagger)
    s_sin, s_cos = gap_chord * math.sin(xi), bm * gap_chord * math.cos(xi)
    mapped = rs.WhiteheadCascade(math.hypot(s_sin, s_cos), math.degrees(math.atan2(s_sin, s_cos)))
    beta = math.radians(beta_deg)
    A = CascadeReference(gap_chord, stagger, mach).solve(0.0, beta, axis=0.4).coefficients
    assert np.max(np.abs(A * bm - mapped.coefficients(0.0, beta, axis=0.4))) < 1e-8
    iso = IsolatedReference(mach).solve(0.0, levels=FAST)
    assert np.max(np.abs(iso.coefficients * bm - np.array([[0, 1], [0, -0.5]]))) < 1e-12


def test_possio_piston_limit():
    """High frequency, M = 0.5: 2 pi A_A -> -4 i k / M (each face a piston); the relative distance
    falls from 0.16 (k = 5) to 0.045 (k = 10) and 0.028 (k = 20)."""
    mach = 0.5
    dist = []
    for k in (5.0, 10.0, 20.0):
        A = IsolatedReference(mach).solve(k, levels=(32, 64, 128, 256, 512, 1024)).coefficients
        dist.append(abs(2 * np.pi * A[0, 0] / (-4j * k / mach) - 1))
    assert dist[0] > dist[1] > dist[2]
    assert dist[2] < 0.035


def test_large_gap_coupling_decays_like_inverse_square_root():
    """M = 0.5, k = 0.5, beta = 120 deg, stagger 30: the distance from the isolated airfoil times
    sqrt(s/c) is about constant (0.130 at s/c = 16, 0.120 at 64): acoustic coupling decays like
    the inverse square root of distance, not like the incompressible 1 / s^2."""
    k, beta, mach = 0.5, math.radians(120.0), 0.5
    iso = IsolatedReference(mach).solve(k, levels=FAST).coefficients
    d = {s: np.max(np.abs(CascadeReference(s, 30.0, mach).solve(k, beta, levels=FAST).coefficients - iso))
         for s in (16.0, 64.0)}
    assert 1.5 < d[16.0] / d[64.0] < 2.7      # sqrt(4) = 2; the incompressible rate would give 16


@pytest.mark.parametrize("gap_chord, stagger, mach, beta_deg", [(1.0, 45.0, 0.5, 40.0), (0.8, -30.0, 0.7, -100.0)])
def test_cusp_sits_at_the_predicted_resonance(gap_chord, stagger, mach, beta_deg):
    """DESIGN.md's cut-off frequency k_res = (sigma / 2 M s)(-M sin xi + sqrt(1 - M^2 cos^2 xi)):
    the reference's loads have a square-root cusp there (the centred slope grows like delta^(-1/2):
    ratio ~ sqrt(10) from delta = 1e-2 to 1e-3, measured 5.1 and 3.2), and are smooth 5 % away
    (ratio 1.0). The first case is issue 11's (40 deg wave at k = 0.41)."""
    beta = math.radians(beta_deg)
    k_res = resonances(gap_chord, stagger, mach, beta, 3.0)[0]
    ref = CascadeReference(gap_chord, stagger, mach)

    def slope(k, delta):
        up = ref.solve(k * (1 + delta), beta, levels=CUSP).coefficients
        down = ref.solve(k * (1 - delta), beta, levels=CUSP).coefficients
        return np.max(np.abs(up - down)) / (2 * delta * k)

    assert slope(k_res, 1e-3) / slope(k_res, 1e-2) > 2.5
    assert slope(1.05 * k_res, 1e-3) / slope(1.05 * k_res, 1e-2) < 1.2


def test_stored_compressible_reference_is_the_live_solution(points):
    """Two stored compressible points (one with a cut-on mode) and one isolated point are what the
    committed solver computes at its default resolution."""
    chosen = [p for p in points if p["name"] in ("compressible-2", "compressible-16", "isolated-1")]
    assert len(chosen) == 3
    for p in chosen:
        if p["gap_chord"] is None:
            res = IsolatedReference(p["mach"]).solve(p["k"], axis=p["axis"])
        else:
            res = CascadeReference(p["gap_chord"], p["stagger_deg"], p["mach"]).solve(
                p["k"], math.radians(p["beta_deg"]), p["axis"])
        tol = 10 * p["self_convergence"] + 1e-10
        assert np.max(np.abs(res.coefficients - _unpack(p["A"]))) < tol, p["name"]
        assert np.max(np.abs(res.gust - _unpack(p["G"]))) < tol, p["name"]


def test_stored_points_cover_cut_on_and_cut_off(points):
    """The comparison set holds cut-off points and points with one, two and three propagating modes,
    all at least 2e-2 (relative) from a resonance."""
    cascade = [p for p in points if p["mach"] > 0 and p["gap_chord"] is not None]
    counts = {len(p["cut_on_modes"]) for p in cascade}
    assert {0, 1, 2, 3} <= counts
    assert min(p["resonance_distance"] for p in cascade) >= 2e-2


# ------------------------------------------------------------------ production against the reference

def _scale(p):
    return max(1.0, float(np.max(np.abs(_unpack(p["A"])))))


def test_subsonic_cascade_matches_reference_at_untabulated_points(points):
    """``SubsonicCascade(s, xi, M).coefficients`` and ``.gust_coefficients`` at 25 compressible points
    (s/c 0.6..2, stagger -50..60, M 0.3..0.8, k 0.05..3, beta forward/backward/0/180, axes 0..0.6, zero
    to three cut-on modes) and the 14 incompressible ones (mach = 0), within 1e-6 max(1, |A|)."""
    cascade = [p for p in points if p["gap_chord"] is not None]
    worst = {}
    for p in cascade:
        sub = rs.SubsonicCascade(p["gap_chord"], p["stagger_deg"], p["mach"])
        beta = math.radians(p["beta_deg"])
        A = sub.coefficients(p["k"], beta, axis=p["axis"])
        G = sub.gust_coefficients(p["k"], beta, axis=p["axis"])
        worst[p["name"]] = max(np.max(np.abs(A - _unpack(p["A"]))), np.max(np.abs(G - _unpack(p["G"]))))
    bad = {n: e for n, e in worst.items() if e > TOL * _scale(next(p for p in cascade if p["name"] == n))}
    assert not bad, bad


def test_subsonic_cascade_matches_live_reference():
    """One live point: s/c 1.1, stagger 35, M 0.65, k 0.8, beta -135 deg, axis 0.45 (motion and gust)."""
    beta = math.radians(-135.0)
    assert min(abs(0.8 - r) / r for r in resonances(1.1, 35.0, 0.65, beta, 20.0)) > 2e-2
    ref = CascadeReference(1.1, 35.0, 0.65).solve(0.8, beta, 0.45)
    sub = rs.SubsonicCascade(1.1, 35.0, 0.65)
    assert np.max(np.abs(sub.coefficients(0.8, beta, axis=0.45) - ref.coefficients)) < TOL
    assert np.max(np.abs(sub.gust_coefficients(0.8, beta, axis=0.45) - ref.gust)) < TOL


def test_subsonic_cascade_matches_live_reference_at_random_points():
    """Three random (seeded) points of the whole range, s/c 0.5..2, stagger -60..60, M 0.1..0.85,
    k 0.05..2, any beta, any axis, at least 2e-2 (relative) from a resonance: motion and gust."""
    rng = np.random.default_rng(20261215)
    done = 0
    while done < 3:
        s, xi, M = rng.uniform(0.5, 2.0), rng.uniform(-60.0, 60.0), rng.uniform(0.1, 0.85)
        k, beta, axis = rng.uniform(0.05, 2.0), rng.uniform(-math.pi, math.pi), rng.uniform(0.0, 1.0)
        if min((abs(k - r) / r for r in resonances(s, xi, M, beta, 20.0)), default=1.0) < 2e-2:
            continue
        ref = CascadeReference(s, xi, M).solve(k, beta, axis)
        sub = rs.SubsonicCascade(s, xi, M)
        tol = TOL * max(1.0, float(np.max(np.abs(ref.coefficients))))
        assert np.max(np.abs(sub.coefficients(k, beta, axis=axis) - ref.coefficients)) < tol, (s, xi, M, k, beta)
        assert np.max(np.abs(sub.gust_coefficients(k, beta, axis=axis) - ref.gust)) < tol, (s, xi, M, k, beta)
        done += 1


def test_possio_production_matches_reference(points):
    """``IsolatedAirfoil(mach=M).coefficients`` and ``.gust_coefficients`` at six (M, k, axis) points,
    M 0.3..0.8, k 0.05..3, within 1e-6 max(1, |A|)."""
    for p in (p for p in points if p["gap_chord"] is None):
        iso = rs.IsolatedAirfoil(mach=p["mach"])
        A = iso.coefficients(p["k"], axis=p["axis"])
        G = iso.gust_coefficients(p["k"], axis=p["axis"])
        assert np.max(np.abs(A - _unpack(p["A"]))) < TOL * _scale(p), p["name"]
        assert np.max(np.abs(G - _unpack(p["G"]))) < TOL * _scale(p), p["name"]


@pytest.mark.parametrize("gap_chord, stagger, mach, beta_deg", [(1.0, 45.0, 0.5, 40.0), (0.8, -30.0, 0.7, -100.0)])
def test_production_resonances_are_the_reference_cusps(gap_chord, stagger, mach, beta_deg):
    """``SubsonicCascade.acoustic_resonances`` lists the k where the reference has its cusp (previous
    test), to 1e-6 relative, and the production loads 1 % on either side of it match the reference."""
    beta = math.radians(beta_deg)
    k_res = resonances(gap_chord, stagger, mach, beta, 3.0)[0]
    sub = rs.SubsonicCascade(gap_chord, stagger, mach)
    listed = np.asarray(sub.acoustic_resonances(beta, 1.5 * k_res))
    assert np.min(np.abs(listed - k_res)) < 1e-6 * k_res
    ref = CascadeReference(gap_chord, stagger, mach)
    for k in (0.99 * k_res, 1.01 * k_res):
        assert np.max(np.abs(sub.coefficients(k, beta) - ref.solve(k, beta).coefficients)) < TOL
