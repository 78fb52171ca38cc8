"""The independent reference solver (tests/reference) at M = 0, and the production code against it.

The reference (doublet lattice + Richardson, Ewald row kernel, :mod:`tests.reference`) shares no code
with ``rotor_ss.aero``. Its own accuracy is checked first against closed forms (Theodorsen, Sears)
and the printed thesis tables; then ``WhiteheadCascade`` is compared with it at points no document
tabulates (``tests/data/reference_points.json``, made by ``python -m tests.reference.generate``).
"""

import json
import math
import pathlib

import numpy as np
import pytest
from scipy import special

import rotor_ss as rs

from .data.thesis_tables import K_TABLE, TABLE_3D, TABLE_4, TABLE_4_LAST_DIGIT, TYPE_INDEX, c
from .reference import CascadeReference, IsolatedReference
from .reference.ewald import RowGreen
from .reference.lattice import solve_levels
from .reference.possio import own_kernel

DATA = pathlib.Path(__file__).parent / "data"
TOL_MOTION = 2e-7   # production vs reference, incompressible (reference <= 2e-8 here, production ~1e-8;
TOL_GUST = 2e-7     # measured worst 1.2e-9 motion, 4e-11 gust; acceptance: 5e-4 for gusts)


def _unpack(a):
    a = np.asarray(a)
    return a[..., 0] + 1j * a[..., 1]


@pytest.fixture(scope="session")
def stored_points():
    return json.loads((DATA / "reference_points.json").read_text())


@pytest.fixture(scope="session")
def incompressible_points(stored_points):
    return [p for p in stored_points["points"] if p["mach"] == 0.0 and p["gap_chord"] is not None]


@pytest.fixture(scope="session")
def thesis_reference():
    """Reference A at the thesis's table points, keyed (stagger, beta_deg, k)."""
    data = json.loads((DATA / "reference_thesis.json").read_text())
    return {(p["stagger_deg"], p["beta_deg"], p["k"]): _unpack(p["A"]) for p in data["points"]}


def _theodorsen_matrix(k, eta):
    """Thesis (2-48) from C(k) = H1(k) / (H1(k) + i H0(k)) (Hankel functions of the second kind)."""
    C = special.hankel2(1, k) / (special.hankel2(1, k) + 1j * special.hankel2(0, k))
    a = 2 * eta - 1
    return np.array([[0.5 * k * k - 1j * k * C, 0.5 * a * k * k + 0.5j * k + C * (1 + 1j * (0.5 - a) * k)],
                     [0.5 * a * k * k - 1j * k * (a + 0.5) * C,
                      0.5 * (0.125 + a * a) * k * k - 0.5j * (0.5 - a) * k + (a + 0.5) * C * (1 + 1j * k * (0.5 - a))]])


def _sears(k):
    C = special.hankel2(1, k) / (special.hankel2(1, k) + 1j * special.hankel2(0, k))
    return C * (special.j0(k) - 1j * special.j1(k)) + 1j * special.j1(k)


# ------------------------------------------------------------------ the reference's own accuracy

@pytest.mark.parametrize("k", [0.3, 1.0, 3.0])
def test_reference_isolated_is_theodorsen_and_sears(k):
    """M = 0 isolated airfoil: thesis (2-48) and the Sears function, moment about eta = 0.35
    (Sears lift acts at the quarter chord: G_M = (2 eta - 1/2) G_L). Measured: 1e-12 at k <= 1,
    5e-9 at k = 3; the extrapolation's error estimate bounds the true error."""
    res = IsolatedReference(0.0).solve(k, axis=0.35)
    S = _sears(k)
    err_A = np.max(np.abs(res.coefficients - _theodorsen_matrix(k, 0.35)))
    err_G = np.max(np.abs(res.gust - np.array([S, (2 * 0.35 - 0.5) * S])))
    assert max(err_A, err_G) < 3e-8
    assert max(err_A, err_G) <= max(res.error, 1e-12)


def test_lattice_error_expansion_R11():
    """The doublet lattice alone converges only like h (raw error * N about constant); the fit of
    (R11) on six levels (16..512) removes it to 1e-9 (Theodorsen, k = 1, leading edge; measured 9e-10)."""
    k = 1.0
    exact = _theodorsen_matrix(k, 0.0)
    levels = (16, 32, 64, 128, 256, 512)
    A, _, _, raw = solve_levels(lambda r: own_kernel(r, k, 0.0), k, 0.0, levels)
    first_order = [np.max(np.abs(Ai - exact)) * n for n, (Ai, _) in zip(levels, raw)]
    assert first_order[-1] == pytest.approx(first_order[-2], rel=0.01)
    assert first_order[-1] > 0.1                 # raw error 1e-3 at N = 512 (measured 0.57 / N)
    assert np.max(np.abs(A - exact)) < 2e-9


@pytest.mark.parametrize("DX, DY, theta, K", [(1.0, 1.2, 0.7, 1.5 + 0.4j), (2.5, 0.8, -2.0, 3.0 + 0.5j),
                                              (0.0, 2.0, 1.0, 0.8 + 0.3j)])
def test_ewald_row_sum_equals_direct_image_sum(DX, DY, theta, K):
    """(R13)-(R16): Ewald's d_YY of the row's Green's function (own term removed) equals the direct
    image sum of Hankel functions where that converges (Im K > 0), for any splitting parameter E."""
    U = np.linspace(-3.0, 2.5, 7) + 0.013
    direct = RowGreen(DX, DY, theta, K).d2y_direct(U, 400)
    for E in (None, 1.5, 3.0):
        assert np.max(np.abs(RowGreen(DX, DY, theta, K, E).d2y_rest(U) - direct)) < 1e-13


def test_ewald_far_field_is_the_mode_sum_and_real_k_is_the_causal_limit():
    """(R17): far upstream of the row the Ewald sum (plus the own term) is the acoustic-mode sum the
    upstream tail (R19) integrates, cut-on and cut-off modes included (real K); and real K is the
    limit of K + i eps (the causal side: exp(+i k t) with k -> k - i0, every cut-on mode outgoing),
    so the branch of the cut-on gamma_m is the one the direct sum above fixes."""
    g = RowGreen(1.7, 1.0, 2.5, 4.0)
    U = -g.far_distance(1.0) * np.array([1.0, 1.5])
    own = -0.25j * 4.0 * special.hankel1(1, 4.0 * np.abs(U)) / np.abs(U)
    assert np.max(np.abs(g.d2y_far(U) - (g.d2y_rest(U) + own))) < 1e-14
    assert np.any(g.gamma_m.imag != 0)        # some modes propagate here
    near = np.linspace(-3.0, 2.5, 7) + 0.013
    assert np.max(np.abs(g.d2y_rest(near) - RowGreen(1.7, 1.0, 2.5, 4.0 + 1e-9j).d2y_rest(near))) < 1e-7


def test_reference_result_does_not_depend_on_ewald_parameter():
    """A split-independent result (R13): E = default, 1.0 and 2.5 agree to 1e-12 (M = 0.5 cascade)."""
    A = [CascadeReference(1.0, 45.0, 0.5, ewald=E).solve(0.8, math.radians(-60.0), levels=(16, 32, 64, 128))
         for E in (None, 1.0, 2.5)]
    for r in A[1:]:
        assert np.max(np.abs(r.coefficients - A[0].coefficients)) < 1e-12
        assert np.max(np.abs(r.gust - A[0].gust)) < 1e-12


def test_reference_large_gap_tends_to_theodorsen():
    """Incompressible, the neighbours' dipoles act like 1 / s^2: at s/c = 20 and 40 (stagger 20,
    k = .5, beta = 100 deg) the cascade is within 5e-4 of Theodorsen and the distance falls by 4.5 when
    s doubles (measured d s^2 = 0.35, 0.20, 0.156, 0.140, 0.132 at s/c = 5, 10, 20, 40, 80)."""
    k, beta = 0.5, math.radians(100.0)
    exact = _theodorsen_matrix(k, 0.0)
    d = [np.max(np.abs(CascadeReference(s, 20.0).solve(k, beta, levels=(16, 32, 64, 128)).coefficients - exact))
         for s in (20.0, 40.0)]
    assert d[0] < 5e-4
    assert 3.5 < d[0] / d[1] < 5.0


def test_stored_reference_is_the_live_solution(incompressible_points):
    """The stored values are what the committed solver computes (two points, default resolution)."""
    for p in (incompressible_points[1], incompressible_points[-1]):
        res = CascadeReference(p["gap_chord"], p["stagger_deg"]).solve(p["k"], math.radians(p["beta_deg"]), p["axis"])
        tol = 10 * p["self_convergence"] + 1e-10
        assert np.max(np.abs(res.coefficients - _unpack(p["A"]))) < tol
        assert np.max(np.abs(res.gust - _unpack(p["G"]))) < tol


def test_stored_reference_self_convergence(stored_points):
    """Every stored point: doubling every lattice level changed no coefficient by more than 1e-7, and
    the extrapolation's own error estimate is below 1e-7 (so the tolerances of the comparisons are
    the production code's, not the reference's)."""
    for p in stored_points["points"]:
        assert p["self_convergence"] < 1e-7, p["name"]
        assert p["error_estimate"] < 1e-7, p["name"]


def test_reference_plunge_is_damped(stored_points):
    """Energy: pure plunge does negative work on the blade, Im A_A < 0, at every stored point (all Mach)."""
    for p in stored_points["points"]:
        assert _unpack(p["A"])[0, 0].imag < 0, p["name"]


# ------------------------------------------------------------------ printed tables

def test_reference_matches_thesis_table_3d(thesis_reference):
    """Thesis Table 3d (stagger 0, s/c 1, A_D about the leading edge, exact column) within half a
    unit of the printed third decimal. The entry typed in corrected (beta = 144, k = .1, printed
    -0.686-i0.035, seeds README) is -0.085 here; the printed value is off by 0.05."""
    checked = 0
    for beta_deg, (exact, _) in TABLE_3D.items():
        for n, entry in enumerate(exact):
            if entry is None:
                continue
            k = K_TABLE[n]
            value = 0.5 * (thesis_reference[(0.0, beta_deg, k)] + thesis_reference[(0.0, -beta_deg if beta_deg not in (0, 180) else beta_deg, k)])[1, 1]
            assert abs(value.real - c(entry).real) <= 5e-4 and abs(value.imag - c(entry).imag) <= 5e-4, (beta_deg, k, value)
            checked += 1
    assert checked == 28
    assert abs(thesis_reference[(0.0, 144.0, 0.1)][1, 1] - c("-0.686-0.035")) > 0.04


def test_reference_matches_thesis_tables_4(thesis_reference):
    """Thesis Tables 4a-4h (stagger 45, s/c 1, leading edge): every surviving exact entry of A-bar and
    A-double-bar (2-10) within 0.0006 (three decimals); the last-digit entry (A_B-bar, 36 deg, k = .1,
    imaginary 0.047) is 0.0456 here, within 0.0015; the sign-corrected entry (A_C double-bar, 108 deg,
    k = .5, printed -0.002+i0.026) is +0.0021 here."""
    checked = 0
    for (t, beta_deg, part), (exact, _) in TABLE_4.items():
        for n, entry in enumerate(exact):
            if entry is None:
                continue
            k = K_TABLE[n]
            if k == 0.0 and beta_deg == 0:
                continue                    # the steady in-phase row: zero by symmetry, not solved
            plus = thesis_reference[(45.0, float(beta_deg), k)]
            minus = thesis_reference[(45.0, -float(beta_deg) if beta_deg not in (0, 180) else float(beta_deg), k)]
            value = (0.5 * (plus + minus) if part == "bar" else 0.5 * (plus - minus))[TYPE_INDEX[t]]
            tol = 1.5e-3 if (t, beta_deg, part, n) in TABLE_4_LAST_DIGIT else 6e-4
            assert abs(value.real - c(entry).real) <= tol and abs(value.imag - c(entry).imag) <= tol, (t, beta_deg, part, k, value)
            checked += 1
    assert checked >= 140
    A = thesis_reference
    assert abs(0.5 * (A[(45.0, 36.0, 0.1)] + A[(45.0, -36.0, 0.1)])[0, 1].imag - 0.0456) < 1e-4
    assert 0.5 * (A[(45.0, 108.0, 0.5)] - A[(45.0, -108.0, 0.5)])[1, 0].real > 0.001


# ------------------------------------------------------------------ production against the reference

def test_whitehead_matches_reference_at_untabulated_points(incompressible_points):
    """``WhiteheadCascade.coefficients`` at 14 points no document tabulates (s/c 0.6..2, stagger
    -50..60, k 0.05..3, forward and backward waves and beta = 0, 180, axes 0..0.6) within 2e-7
    (measured worst 1.2e-9, at k = 3)."""
    worst = 0.0
    for p in incompressible_points:
        A = rs.WhiteheadCascade(p["gap_chord"], p["stagger_deg"]).coefficients(
            p["k"], math.radians(p["beta_deg"]), axis=p["axis"])
        worst = max(worst, float(np.max(np.abs(A - _unpack(p["A"])))))
        assert np.max(np.abs(A - _unpack(p["A"]))) < TOL_MOTION, p["name"]
    assert len(incompressible_points) >= 12


def test_whitehead_matches_live_reference():
    """One live point (s/c 0.9, stagger -35, k 0.45, beta -120 deg, axis 0.42) to 2e-7."""
    ref = CascadeReference(0.9, -35.0).solve(0.45, math.radians(-120.0), 0.42)
    A = rs.WhiteheadCascade(0.9, -35.0).coefficients(0.45, math.radians(-120.0), axis=0.42)
    assert np.max(np.abs(A - ref.coefficients)) < TOL_MOTION


def test_whitehead_gust_matches_reference_at_untabulated_points(incompressible_points):
    """``WhiteheadCascade.gust_coefficients`` (DESIGN.md: upwash exp(i(omega t - k x/b)), x from
    midchord, blade j phase exp(i j beta); [G_L, G_M] about the axis) within 2e-7 of the reference
    (measured worst 4e-11)."""
    for p in incompressible_points:
        G = rs.WhiteheadCascade(p["gap_chord"], p["stagger_deg"]).gust_coefficients(
            p["k"], math.radians(p["beta_deg"]), axis=p["axis"])
        assert np.max(np.abs(G - _unpack(p["G"]))) < TOL_GUST, p["name"]


def test_isolated_gust_is_sears_against_reference():
    """``IsolatedAirfoil().gust_coefficients`` (Sears) against the reference's isolated gust, axis 0.3."""
    for k in (0.2, 1.3):
        ref = IsolatedReference(0.0).solve(k, axis=0.3)
        G = rs.IsolatedAirfoil().gust_coefficients(k, axis=0.3)
        assert np.max(np.abs(G - ref.gust)) < 1e-8
