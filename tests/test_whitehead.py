"""Whitehead's incompressible cascade: the thesis's exact tables, convergence and physics checks."""

import re
import warnings

import numpy as np
import pytest
from hypothesis import assume, example, given, settings
from hypothesis import strategies as st

import rotor_ss as rs
from rotor_ss.aero.base import standing_wave

from .data.thesis_tables import K_TABLE, TABLE_1, TABLE_2, TABLE_3D, TABLE_4, TABLE_4_LAST_DIGIT, TYPE_INDEX, c

TOL = 1.5e-3      # issue 2's bound for the exact Whitehead entries; the k -> 0 limits of Tables 1, 2 (B0)
TOL_3D = 5e-4     # Table 3d: three printed decimals (every entry is within half a unit of the last digit)
TOL_4 = 6e-4      # Tables 4a-4h: three decimals plus 1e-4 for Whitehead's own solution (largest 0.00058)


def _assert_close(value, printed, what, tol=TOL):
    assert abs(value.real - printed.real) <= tol, (what, value, printed)
    assert abs(value.imag - printed.imag) <= tol, (what, value, printed)


def test_whitehead_matches_thesis_table_3d():
    """Thesis Table 3d: stagger 0, s/c 1, A_D about the leading edge, exact column (A-bar; the
    half-difference vanishes at zero stagger)."""
    cas = rs.WhiteheadCascade(gap_chord=1.0, stagger_deg=0.0)
    k = np.array(K_TABLE)
    checked = 0
    for beta_deg, (exact, _) in TABLE_3D.items():
        A = cas.coefficients(k, np.deg2rad(beta_deg))
        for n, entry in enumerate(exact):
            if entry is None:           # beta = 0, k = 0 not printed; beta = 72, k = .5 lost
                continue
            _assert_close(A[n, 1, 1], c(entry), (beta_deg, K_TABLE[n]), tol=TOL_3D)
            checked += 1
    assert checked == 28


def test_whitehead_matches_thesis_tables_4a_to_4h():
    """Thesis Tables 4a-4h: stagger 45, s/c 1, leading edge, exact columns of A-bar and A-double-bar
    (every entry that survived the scan: A_A and A_B at 0, 36, 72 deg; A_C at all six angles; A_D at
    108, 144, 180 deg). Within 0.0006; the one entry off in its last printed digit (A_B-bar, 36 deg,
    k = .1, imaginary part 0.047 for 0.0456) within issue 2's 0.0015."""
    cas = rs.WhiteheadCascade(gap_chord=1.0, stagger_deg=45.0)
    k = np.array(K_TABLE)
    checked = 0
    for (t, beta_deg, part), (exact, _) in TABLE_4.items():
        A_bar, A_dbar = standing_wave(cas, k, np.deg2rad(beta_deg))
        value = (A_bar if part == "bar" else A_dbar)[:, TYPE_INDEX[t][0], TYPE_INDEX[t][1]]
        for n, entry in enumerate(exact):
            if entry is None:
                continue
            tol = TOL if (t, beta_deg, part, n) in TABLE_4_LAST_DIGIT else TOL_4
            _assert_close(value[n], c(entry), (t, beta_deg, part, K_TABLE[n]), tol=tol)
            checked += 1
    assert checked == 149


@pytest.mark.parametrize("table,stagger", [(TABLE_1, 0.0), (TABLE_2, 45.0)])
def test_k_to_zero_limit_matches_B0_column_of_tables_1_and_2(table, stagger):
    """Tables 1 and 2, column B0 = A-bar(k -> 0). At beta = 0 the thesis prints no exact k = 0 value;
    the model returns the k -> 0+ limit, and it is the B0 of the tables (Table 2's beta = 0 type D
    printed -0.134 is a scanning error for -0.184, shared/seeds/README.md)."""
    cas = rs.WhiteheadCascade(1.0, stagger)
    for beta_deg, rows in table.items():
        A = cas.coefficients(0.0, np.deg2rad(beta_deg))
        for t in ("B", "D"):
            assert abs(A[TYPE_INDEX[t]].real - rows[t][2]) <= TOL, (beta_deg, t)
        assert abs(A[0, 0]) < 1e-12 and abs(A[1, 0]) < 1e-12      # no static force from plunge


def test_beta_zero_k_zero_is_the_limit_k_to_zero_plus():
    """The documented k -> 0+ limit at beta = 0: continuous with small k > 0."""
    for stagger in (0.0, 30.0, 45.0, -20.0):
        cas = rs.WhiteheadCascade(0.8, stagger)
        A0 = cas.coefficients(0.0, 0.0)
        A1 = cas.coefficients(1e-6, 0.0)
        assert np.abs(A1 - A0).max() < 1e-4


@pytest.mark.parametrize("gap_chord,stagger", [(1.0, 45.0), (0.5, 30.0), (0.3, 60.0), (2.5, -40.0),
                                                (1.3, 0.0)])
def test_whitehead_converges_to_1e_minus_5(gap_chord, stagger):
    """Convergence study: doubling the number of Glauert modes changes no real or imaginary part by
    more than 1e-8 (the issue asks 1e-5), at geometries and frequencies the documents do not
    tabulate."""
    k = np.array([0.0, 0.03, 0.4, 1.0, 2.5, 6.0])[:, None]
    beta = np.deg2rad([0.0, 7.5, 60.0, 135.0, 180.0, 250.0, 355.0])[None, :]
    cas = rs.WhiteheadCascade(gap_chord, stagger)
    fine = rs.WhiteheadCascade(gap_chord, stagger, n_modes=2 * cas.n_modes)
    coarse = rs.WhiteheadCascade(gap_chord, stagger, n_modes=max(8, cas.n_modes // 2))
    err = np.abs(cas.coefficients(k, beta) - fine.coefficients(k, beta)).max()
    err_coarse = np.abs(coarse.coefficients(k, beta) - fine.coefficients(k, beta)).max()
    print(f"s/c={gap_chord} stagger={stagger}: n={cas.n_modes} err={err:.1e}; "
          f"n={coarse.n_modes} err={err_coarse:.1e}")
    assert err < 1e-8
    assert err <= err_coarse + 1e-14


@pytest.mark.parametrize("gap_chord,stagger", [(1.0, 45.0), (0.3, 60.0), (100.0, 30.0)])
def test_high_reduced_frequency_is_resolved(gap_chord, stagger):
    """The default resolution follows k (the wake's wavelength 2 pi / k): at k = 20..120 it agrees
    with 256 Glauert modes to 1e-9 relative (A grows like k^2). A fixed 24 modes, as for k <= 1, gave
    errors of order one at k = 20 and 1e3 at k = 50 (regression)."""
    k = np.array([20.0, 50.0, 120.0])[:, None]
    beta = np.deg2rad([0.0, 40.0, 200.0])[None, :]
    A = rs.WhiteheadCascade(gap_chord, stagger).coefficients(k, beta)
    ref = rs.WhiteheadCascade(gap_chord, stagger, n_modes=256).coefficients(k, beta)
    rel = np.abs(A - ref).max(axis=(1, 2, 3)) / np.abs(ref).max(axis=(1, 2, 3))
    print(f"s/c={gap_chord} stagger={stagger}: relative error at k = 20, 50, 120: "
          + ", ".join(f"{e:.1e}" for e in rel))
    assert np.all(rel < 1e-9)


def test_resolution_beyond_max_modes_is_refused():
    """Where the default resolution would exceed MAX_MODES (very high k, or neighbours very close to each
    other's chord lines) the call is refused with a ValueError naming k (or the geometry) and the limit,
    before any work: an unconverged value is never returned (shown with a small MAX_MODES)."""
    class Small(rs.WhiteheadCascade):
        MAX_MODES = 32

    cas = Small(1.0, 45.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        cas.coefficients(5.0, 0.3)                      # 24 modes suffice
    assert 5.0 < cas.k_limit < 40.0
    assert np.all(np.isfinite(cas.coefficients(cas.k_limit, 0.3)))
    with pytest.raises(ValueError, match=r"k = 40 needs about [\d.]+ Glauert modes .*MAX_MODES = 32"):
        cas.coefficients(np.array([5.0, 40.0]), 0.3)
    with pytest.raises(ValueError, match=r"gap_chord=0.05, stagger_deg=0.*160 Glauert modes"):
        Small(0.05, 0.0)
    with pytest.raises(ValueError, match="n_modes must be an integer <= 32"):
        Small(1.0, 0.0, n_modes=64)


def test_wide_gap_at_high_k_tends_to_theodorsen():
    """s/c = 100 and 1000 at k = 20..120: within 1e-4 and 1e-5 (relative) of the isolated airfoil (2-48),
    closer for the wider gap; also a check of the closed-form wake tail of a very wide row."""
    k = np.array([20.0, 50.0, 120.0])[:, None]
    beta = np.deg2rad([0.0, 40.0, 200.0])[None, :]
    ref = rs.IsolatedAirfoil().coefficients(k, beta)
    rel = [np.abs(rs.WhiteheadCascade(gap_chord, 30.0).coefficients(k, beta) - ref).max() / np.abs(ref).max()
           for gap_chord in (100.0, 1000.0)]
    assert rel[0] < 1e-4 and rel[1] < 1e-5 and rel[1] < rel[0] / 10


@pytest.mark.parametrize("d", [2.0 * np.exp(1j * np.deg2rad(45.0)), 2.0 * np.exp(-1j * np.deg2rad(80.0)),
                               40.0 * np.exp(1j * np.deg2rad(10.0))])
def test_wake_remainder_is_kernel_less_its_exponentials(d):
    """The tail of the wake integral: the closed-form remainder (the kernel times the first omitted
    power of the geometric series) equals the kernel minus its first m wake exponentials, on both sides
    of the lattice (d and conj(d))."""
    from rotor_ss.aero.whitehead import _RowKernel
    u = np.linspace(2.0, 30.0, 57)
    for dd in (d, np.conj(d)):
        for beta in (0.0, 0.7, 5.9):
            ker = _RowKernel(dd, beta)
            direct = ker.regular(-u) - 1.0 / u                      # K(-u)
            for m in (1, 2, 7):
                c, lam = ker.wake_exponentials(m)
                expected = direct - (c[None, :] * np.exp(-1j * lam[None, :] * u[:, None])).sum(axis=1)
                assert np.allclose(ker.wake_remainder(u, m), expected, rtol=1e-9, atol=1e-13), (dd, beta, m)


def test_large_gap_tends_to_theodorsen():
    """The cascade tends to the isolated airfoil as s/c grows (5, 20, 100).

    The leading difference is the field of the neighbours' bound vortex and wake, a dipole decaying
    like 1/s^2 (the test checks the rate from s/c = 20 to 100). At the thesis's stagger of 45 deg that
    dipole term vanishes (Re 1/d^2 = 0) and the difference at s/c = 20 is below 2e-3 for all k in
    [0.3, 1]; at other staggers it is below 2e-3 for k in [0.5, 1], and reaches about 3.3e-3 at
    k = 0.3 near beta = 0 (stagger 0), where the in-phase row's dipoles all add.
    """
    iso = rs.IsolatedAirfoil()
    k = np.linspace(0.3, 1.0, 8)[:, None]
    beta = np.deg2rad(np.arange(0.0, 360.0, 20.0))[None, :]
    ref = iso.coefficients(k, beta, axis=0.5)
    for stagger in (0.0, 30.0, 45.0, 60.0, -30.0):
        diffs = []
        for gap_chord in (5.0, 20.0, 100.0):
            A = rs.WhiteheadCascade(gap_chord, stagger).coefficients(k, beta, axis=0.5)
            diffs.append(np.abs(A - ref).max(axis=(1, 2, 3)))
        worst = [d.max() for d in diffs]
        print(f"stagger {stagger}: max |A - Theodorsen| at s/c 5, 20, 100 = "
              + ", ".join(f"{w:.2e}" for w in worst))
        assert worst[0] > worst[1] > worst[2], (stagger, worst)
        assert worst[1] / worst[2] > 12.0            # about (100/20)^2 = 25
        assert diffs[1][k[:, 0] >= 0.5].max() < 2e-3
        if stagger == 45.0:
            assert worst[1] < 2e-3


def test_zero_stagger_is_symmetric_in_beta():
    """Zero stagger: forward and backward waves see the same cascade, A(beta) = A(-beta)."""
    cas = rs.WhiteheadCascade(0.9, 0.0)
    k = np.array([0.0, 0.2, 1.0, 3.0])[:, None]
    beta = np.deg2rad([10.0, 72.0, 150.0])[None, :]
    assert np.allclose(cas.coefficients(k, beta), cas.coefficients(k, -beta), atol=1e-12)


@settings(max_examples=25, deadline=None)
@given(st.floats(0.3, 3.0), st.floats(-70.0, 70.0), st.floats(0.0, 3.0), st.floats(-7.0, 7.0))
@example(1.0, 0.0, 0.0, 1e-13)          # excluded: the non-uniform point (the assume below)
@example(1.0, 30.0, 1e-6, 1e-13)        # k > 0: snapped to beta = 0 or not, the same coefficients
def test_periodicity_and_mirror_symmetry(gap_chord, stagger, k, beta):
    """A is 2 pi periodic in beta, and the cascade seen upside down is the cascade of opposite
    stagger with the waves reversed: A(k, beta; xi) = A(k, -beta; -xi).

    Not at k = 0 within 1e-9 of beta = 0 (mod 2 pi): there the limits k -> 0 and beta -> 0 do not commute
    (the in-phase row's uniform far field), beta = 0 means the k -> 0+ limit (module docstring) and an angle
    1e-13 from it is snapped to it or not depending on how 2 pi + beta rounds (hypothesis found beta = 1e-13)."""
    assume(not (k == 0.0 and abs(np.angle(np.exp(1j * beta))) < 1e-9))
    cas = rs.WhiteheadCascade(gap_chord, stagger)
    A = cas.coefficients(k, beta)
    assert np.allclose(A, cas.coefficients(k, beta + 2 * np.pi), atol=1e-10)
    mirror = rs.WhiteheadCascade(gap_chord, -stagger).coefficients(k, -beta)
    assert np.allclose(A, mirror, atol=1e-9)


def test_vectorized_table_equals_pointwise_calls():
    cas = rs.WhiteheadCascade(1.0, 45.0)
    k = np.linspace(0, 1, 5)
    beta = np.deg2rad([0, 40, 80])
    table = cas.coefficients(k[:, None], beta[None, :], axis=0.5)
    assert table.shape == (5, 3, 2, 2)
    for i, kv in enumerate(k):
        for j, bv in enumerate(beta):
            assert np.allclose(table[i, j], cas.coefficients(kv, bv, axis=0.5), atol=1e-13)


def test_axis_transfer_applies():
    cas = rs.WhiteheadCascade(1.0, 45.0)
    A0 = cas.coefficients(0.5, 1.0)
    A5 = cas.coefficients(0.5, 1.0, axis=0.5)
    assert np.allclose(A5, rs.transfer_axis(A0, 0.5))


@pytest.mark.parametrize("kwargs,match", [
    ({"gap_chord": 0.0, "stagger_deg": 0.0}, "gap_chord"),
    ({"gap_chord": -1.0, "stagger_deg": 0.0}, "gap_chord"),
    ({"gap_chord": np.nan, "stagger_deg": 0.0}, "gap_chord"),
    ({"gap_chord": 1.0, "stagger_deg": 90.0}, "stagger_deg"),
    ({"gap_chord": 1.0, "stagger_deg": -95.0}, "stagger_deg"),
    ({"gap_chord": [1.0, 2.0], "stagger_deg": 0.0}, "gap_chord"),
])
def test_bad_geometry_is_refused(kwargs, match):
    with pytest.raises(ValueError, match=match):
        rs.WhiteheadCascade(**kwargs)


def test_bad_arguments_are_refused():
    cas = rs.WhiteheadCascade(1.0, 45.0)
    with pytest.raises(ValueError, match="k must be"):
        cas.coefficients(-0.2, 0.0)
    with pytest.raises(ValueError, match="k must be"):
        cas.coefficients(np.nan, 0.0)
    with pytest.raises(ValueError, match="beta"):
        cas.coefficients(0.1, np.inf)
    with pytest.raises(ValueError, match="broadcast"):
        cas.coefficients(np.ones(3), np.ones(4))
    with pytest.raises(TypeError, match="n_modes"):
        rs.WhiteheadCascade(1.0, 0.0, n_modes=20.5)


@pytest.mark.parametrize("kwargs,match", [
    ({"gap_chord": 1.0, "stagger_deg": 89.99}, r"gap_chord=1, stagger_deg=89.99.*gap_chord \* cos\(stagger_deg\)"),
    ({"gap_chord": 1.0, "stagger_deg": 89.9999}, r"stagger_deg=89.9999.*must be at least 0.0156"),
    ({"gap_chord": 1e-6, "stagger_deg": 0.0}, r"gap_chord=1e-06.*Glauert modes"),
    ({"gap_chord": 5e-324, "stagger_deg": 0.0}, r"gap_chord=4.94066e-324"),
    ({"gap_chord": 1e5, "stagger_deg": 89.9999}, r"gap_chord=100000, stagger_deg=89.9999.*wake sums"),
    ({"gap_chord": 1.0, "stagger_deg": 0.0, "n_modes": 100000}, r"n_modes must be an integer <= 512"),
    ({"gap_chord": True, "stagger_deg": 0.0}, r"gap_chord must be real numbers, not booleans"),
])
def test_extreme_geometry_is_refused_at_once(kwargs, match):
    """Issue 14: a stagger near 90 deg (89.99: 87 s a call; 89.9999: 10 GB), a tiny gap (1e-6 gave values near
    1e11), a huge gap at a stagger near 90 deg and n_modes = 100000 are refused in the constructor with a
    ValueError naming the parameters and the limit, before any work (type errors as TypeError)."""
    with pytest.raises((ValueError, TypeError), match=match):
        rs.WhiteheadCascade(**kwargs)             # the constructor refuses: no coefficient is ever solved


def test_huge_gap_and_huge_k_are_answered_or_refused_in_bounded_time():
    """Issue 14: s/c = 1e12 (5 GB, MemoryError) is the isolated airfoil beyond ISOLATED_GAP_CHORD (exactly
    Theodorsen and Sears); s/c = 1e7 is solved (its wake sums balanced, about sqrt(s k) terms) and within
    (pi/2)/(s/c) of the isolated airfoil; k = 5000 or 1e300 is refused naming k and the limit."""
    k = np.array([0.0, 0.01, 0.5, 3.0])
    iso = rs.IsolatedAirfoil().coefficients(k, 0.4)
    far = rs.WhiteheadCascade(1e12, 30.0)
    assert np.allclose(far.coefficients(k, 0.4), iso, rtol=0, atol=1e-15)
    assert np.allclose(far.gust_coefficients(k, 0.4)[:, 0], rs.sears(k), rtol=0, atol=1e-15)
    wide = rs.WhiteheadCascade(1e7, 0.0)
    assert np.abs(wide.coefficients(k, 0.4) - iso).max() < 0.5 * np.pi / 1e7
    cas = rs.WhiteheadCascade(1.0, 30.0)
    for bad in (5000.0, 1e300):
        with pytest.raises(ValueError, match=r"k = .* needs about .* Glauert modes.*k must be at most 47\d"):
            cas.coefficients(bad, 0.3)
    with pytest.raises(ValueError, match=r"k: 100000 frequencies .*MAX_WORK"):
        cas.gust_coefficients(np.linspace(0.0, 200.0, 100000), 0.3)
    with pytest.warns(rs.ConvergenceWarning, match="n_modes=24.*k = 100 is not resolved"):
        rs.WhiteheadCascade(1.0, 30.0, n_modes=24).coefficients(100.0, 0.3)


_ANY = st.one_of(st.floats(), st.floats(-1e3, 1e3), st.booleans(), st.none(), st.text(max_size=2),
                 st.lists(st.floats(0.1, 2.0), min_size=2, max_size=2))


@settings(max_examples=40, deadline=None)
@given(gap_chord=st.one_of(st.floats(0.05, 20.0), _ANY), stagger=st.one_of(st.floats(-80.0, 80.0), _ANY),
       n_modes=st.one_of(st.none(), st.none(), st.integers(-5, 10 ** 6), st.floats(0, 100)),
       k=st.one_of(st.floats(0.0, 3.0), st.lists(st.floats(0.0, 3.0), min_size=1, max_size=3), _ANY),
       beta=st.one_of(st.floats(-7.0, 7.0), _ANY), axis=st.one_of(st.floats(-1.0, 2.0), _ANY))
def test_any_input_ends_in_a_finite_answer_or_a_named_error(gap_chord, stagger, n_modes, k, beta, axis):
    """Issue 14 property: random finite and non-finite values (NaN, inf, huge, tiny, negative, booleans, None,
    strings, lists) for the constructor's parameters and the arguments of coefficients and gust_coefficients end
    in finite coefficients or a ValueError / TypeError naming the parameter (the work limits keep every call
    small: no time is measured here)."""
    try:
        cas = rs.WhiteheadCascade(gap_chord, stagger, n_modes=n_modes)
    except (ValueError, TypeError) as exc:
        assert re.search(r"\b(gap_chord|stagger_deg|n_modes)\b", str(exc)), str(exc)
        return
    for method, tail in ((cas.coefficients, (2, 2)), (cas.gust_coefficients, (2,))):
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", rs.ConvergenceWarning)       # an explicit n_modes far too small
                out = method(k, beta, axis=axis)
        except (ValueError, TypeError) as exc:
            assert re.search(r"\b(k|beta|axis)\b", str(exc)), str(exc)
        else:
            assert out.shape[-len(tail):] == tail and np.all(np.isfinite(out))


def test_one_cascade_shared_by_threads_gives_the_serial_coefficients():
    """The cascade keeps its row-kernel values and solutions (module caches); threads that share one cascade (a
    thread-pool executor) get exactly the coefficients of a fresh cascade solved serially from empty caches."""
    from concurrent.futures import ThreadPoolExecutor
    from rotor_ss.aero import whitehead
    k = np.linspace(0.05, 1.0, 12)
    betas = np.deg2rad(np.arange(-160.0, 180.0, 40.0))
    whitehead.clear_caches()
    shared = rs.WhiteheadCascade(0.8, 30.0)
    with ThreadPoolExecutor(4) as pool:
        got = list(pool.map(lambda b: shared.coefficients(k, b, axis=0.5), np.tile(betas, 3)))
    whitehead.clear_caches()
    fresh = rs.WhiteheadCascade(0.8, 30.0)
    want = [fresh.coefficients(k, b, axis=0.5) for b in betas]
    assert all(np.array_equal(g, want[i % betas.size]) for i, g in enumerate(got))


def test_the_blade_matrix_kept_for_all_cascades_changes_no_coefficient():
    """The blade's own collocation matrix depends on k and the resolution only, and the row kernel's values on
    the geometry, beta and the resolution, so both are kept across cascades (module caches, read-only): a solve
    with the caches emptied first gives bit for bit what a solve that found another geometry's matrices, or
    another cascade object's row values, there gives."""
    from rotor_ss.aero import whitehead
    k = np.linspace(0.0, 1.0, 9)
    betas = np.deg2rad([0.0, 40.0, -120.0])
    rs.WhiteheadCascade(2.0, -20.0).coefficients(k[:, None], betas[None])          # fills the blade cache
    rs.WhiteheadCascade(0.7, 50.0).coefficients(0.3, betas[None])                   # and the row values
    warm = rs.WhiteheadCascade(0.7, 50.0).coefficients(k[:, None], betas[None], axis=0.4)
    whitehead.clear_caches()
    cold = rs.WhiteheadCascade(0.7, 50.0).coefficients(k[:, None], betas[None], axis=0.4)
    assert np.array_equal(warm, cold)
    assert whitehead._BLADE and not any(a.flags.writeable for blade in whitehead._BLADE.values() for a in blade)
    assert whitehead._ROWS and not any(a.flags.writeable for row in whitehead._ROWS.values() for a in row
                                       if a is not None)


def test_a_repeated_question_is_answered_from_the_kept_solution():
    """The solved loads are kept per (geometry, resolution, beta, k): a repeated call, or another cascade
    of the same geometry, gets bit for bit the first answer as a new, writeable array (editing it changes
    nothing kept), and no solve runs again; a different resolution (n_modes given), geometry or k is solved
    anew. Both methods share the solve."""
    from rotor_ss.aero import whitehead
    whitehead.clear_caches()
    k = np.array([0.2, 0.7])
    beta = np.deg2rad(40.0)
    first = rs.WhiteheadCascade(1.0, 45.0)
    a = first.coefficients(k, beta, axis=0.5)
    solves = len(whitehead._SOLVES)
    a[...] = np.nan
    again = rs.WhiteheadCascade(1.0, 45.0)
    b = again.coefficients(k, beta, axis=0.5)
    again.gust_coefficients(k, beta)
    assert len(whitehead._SOLVES) == solves == 1 and b.flags.writeable and np.all(np.isfinite(b))
    whitehead.clear_caches()
    assert np.array_equal(b, rs.WhiteheadCascade(1.0, 45.0).coefficients(k, beta, axis=0.5))
    fixed = rs.WhiteheadCascade(1.0, 45.0, n_modes=first.n_modes + 8).coefficients(k, beta, axis=0.5)
    other = rs.WhiteheadCascade(1.0, 46.0).coefficients(k, beta, axis=0.5)
    first.coefficients(k[:1], beta)
    assert len(whitehead._SOLVES) == 4
    assert not np.array_equal(fixed, b) and np.allclose(fixed, b, atol=1e-7) and not np.allclose(other, b, atol=1e-4)
