"""Transient (Pade) standing-wave airloads: thesis (2-10), (2-18), (2-19), (2-48), Appendix A (A5)-(A14),
Tables 1, 2, 3d, 4a-4h, 5, 6, 11."""

import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import rotor_ss as rs
from rotor_ss import FitRangeWarning
from rotor_ss.multiblade import fold_beta
from tests.shared import thesis_fit
from tests.data.thesis_tables import (K_TABLE, TABLE_1, TABLE_11, TABLE_2, TABLE_3D, TABLE_4, TABLE_5_FITTED,
                                      TABLE_5_RATIONAL, TABLE_5_RATIONAL_C, TABLE_6, TYPE_INDEX, TYPES, c,
                                      table_11_arrays, transient_arrays)

N9 = 2 * np.pi * np.arange(5) / 9            # the thesis's N = 9 angles, r = 0..4 (Table 11)
TABLE_BETAS = np.deg2rad([0, 36, 72, 108, 144, 180])
FIELDS = ("B2", "B1", "B0", "G", "B2_tilde", "B1_tilde", "B0_tilde", "G_tilde")


# ------------------------------------------------------------------------------------ fixtures
@pytest.fixture(scope="module")
def lsq_fits():
    """Least-squares fits of the thesis case (midchord, N = 9, 0 <= k <= 1) with 1, 2, 3 lags."""
    return {n: thesis_fit(n) for n in (1, 2, 3)}      # all nine angles: the same fits at N9, each angle fitted alone


@pytest.fixture(scope="module")
def table_2():
    return rs.TransientAero.from_table(**transient_arrays(TABLE_2))


class FromTransient:
    """An aerodynamic model whose coefficients are exactly those of a TransientAero (for recovery tests)."""

    def __init__(self, fit):
        self.fit = fit

    def coefficients(self, k, beta=0.0, axis=0.0):
        k, beta = np.broadcast_arrays(np.asarray(k, float), np.asarray(beta, float))
        idx, sign = self.fit.index_of(beta.ravel())
        A_bar, A_dbar = self.fit.standing_wave(k.ravel(), warn=False)
        n = np.arange(k.size)
        A = A_bar[idx, n] + sign[:, None, None] * A_dbar[idx, n]
        return rs.transfer_axis(A, axis, self.fit.axis).reshape(k.shape + (2, 2))


def random_transient(rng, betas, g):
    """Random coefficients with lag roots g (n_beta, n_lag); tilde terms zero where beta is 0 or pi."""
    n, n_lag = g.shape
    tilde = ~(np.isclose(betas, 0) | np.isclose(betas, np.pi))
    m = lambda: rng.normal(size=(n, 2, 2))                                      # noqa: E731
    t = lambda a: a * tilde.reshape((-1,) + (1,) * (a.ndim - 1))                # noqa: E731
    return rs.TransientAero(beta=betas, B2=m(), B1=m(), B0=m(), G=rng.normal(size=(n, n_lag, 2, 2)), g=g,
                            B2_tilde=t(m()), B1_tilde=t(m()), B0_tilde=t(m()),
                            G_tilde=t(rng.normal(size=(n, n_lag, 2, 2))))


def print_table_differences(title, fit, arrays):
    """Print the largest |fit - table| per coefficient and phase angle."""
    print(f"\n{title}: max |fit - table| per beta " + " ".join(f"{d:g}" for d in np.rad2deg(arrays["beta"])))
    out = {}
    for name in FIELDS + ("g",):
        d = np.abs(getattr(fit, name) - arrays[name]).reshape(len(arrays["beta"]), -1)
        per_beta = np.nanmax(d, axis=1)
        out[name] = float(np.nanmax(per_beta))
        print(f"  {name:9s} {out[name]:.4f}  [" + " ".join(f"{v:.4f}" for v in per_beta) + "]")
    return out


# ----------------------------------------------------------------- printed tables, approximate()
def test_table_2_reproduces_table_4_approx_columns(table_2):
    """Tables 4a-4h approx columns (stagger 45, leading edge) from Table 2 through (2-19), within 0.003.

    Printed to three decimals, so 0.0005 each; the coefficients themselves carry 0.0005, which
    (2-19) multiplies by up to k^2 + k + 1 ~ 3 at k = 1. One row disagrees with its own table
    (found here, not a scanning error of a single digit): type C, beta = 36, A-double-bar, whose
    approx column follows from B1~ = 0.042, G~ = -0.030 instead of the printed 0.034, -0.034
    (checked below to 0.001); it is compared with 0.011.
    """
    A_bar, A_dbar = table_2.standing_wave(K_TABLE)
    betas = list(np.round(np.rad2deg(table_2.beta)).astype(int))
    worst = 0.0
    for (typ, b, part), (_, approx) in TABLE_4.items():
        i, (r, s) = betas.index(b), TYPE_INDEX[typ]
        ours = (A_bar if part == "bar" else A_dbar)[i, :, r, s]
        printed = np.array([np.nan if v is None else c(v) for v in approx])
        diff = np.nanmax(np.abs(ours - printed))
        if (typ, b, part) == ("C", 36, "dbar"):
            assert diff < 0.011
            alt = table_2.replace(B1_tilde=_with(table_2.B1_tilde, (1, 1, 0), 0.042),
                                  G_tilde=_with(table_2.G_tilde, (1, 0, 1, 0), -0.030))
            assert np.nanmax(np.abs(alt.standing_wave(K_TABLE)[1][1, :, 1, 0] - printed)) < 0.001
            continue
        worst = max(worst, diff)
        assert diff < 0.003, (typ, b, part, diff)
    print(f"\nTable 2 -> Tables 4a-4h approx columns: max difference {worst:.4f}")


def _with(arr, index, value):
    out = arr.copy()
    out[index] = value
    return out


def test_table_1_reproduces_table_3d_approx_column():
    """Table 3d approx column (stagger 0, A_D about the leading edge) from Table 1 through (2-19), 0.003."""
    arrays = transient_arrays(TABLE_1)
    arrays = {key: np.nan_to_num(value) for key, value in arrays.items()}    # only type A B1 at 144 is lost
    fit = rs.TransientAero.from_table(**arrays)
    A_bar, A_dbar = fit.standing_wave(K_TABLE)
    assert np.all(A_dbar == 0)                                                 # stagger 0: no tilde terms
    betas = list(np.round(np.rad2deg(fit.beta)).astype(int))
    worst = 0.0
    for b, (_, approx) in TABLE_3D.items():
        diff = np.max(np.abs(A_bar[betas.index(b), :, 1, 1] - np.array([c(v) for v in approx])))
        worst = max(worst, diff)
        assert diff < 0.003, (b, diff)
    print(f"\nTable 1 -> Table 3d approx column: max difference {worst:.4f}")


def test_table_5_reproduces_table_6_approx_columns():
    """Table 6 approx columns (Theodorsen, leading edge) from Table 5's fitted coefficients (g0 = .130)
    through (2-19), within 0.003 as Table 2 -> Tables 4 (three-decimal coefficients, multiplied by up to
    k^2 + k + 1 at k = 1). The k = .5 A_A entry is compared as corrected (+0.050, noted in the data)."""
    arrays = {name: np.zeros((1, 2, 2)) for name in ("B2", "B1", "B0", "G")}
    for typ, (B2, B1, B0, G, _) in TABLE_5_FITTED.items():
        for name, value in zip(("B2", "B1", "B0", "G"), (B2, B1, B0, G)):
            arrays[name][(0,) + TYPE_INDEX[typ]] = value
    fit = rs.TransientAero.from_table([0.0], g=[TABLE_5_FITTED["A"][4]], **arrays)
    A_bar, A_dbar = fit.standing_wave(K_TABLE)
    assert np.all(A_dbar == 0)
    worst = 0.0
    for typ, (_, approx) in TABLE_6.items():
        diff = np.max(np.abs(A_bar[0, :, TYPE_INDEX[typ][0], TYPE_INDEX[typ][1]] - np.array([c(v) for v in approx])))
        worst = max(worst, diff)
        assert diff < 0.003, (typ, diff)
    print(f"\nTable 5 -> Table 6 approx columns: max difference {worst:.4f}")


def test_table_11_is_table_2_interpolated_and_moved_to_midchord(table_2):
    """Table 11 (type D, N = 9, midchord) = Table 2 interpolated linearly in beta, axis moved to eta = .5.

    Table 11 prints three decimals (0.0005); linear interpolation of three-decimal inputs adds no
    more; the axis transfer multiplies B's of types B, C by 2 e = 1 and A by 4 e^2 = 1: within 0.003.
    """
    ours = table_2.interpolate(N9).transfer_axis(0.5)
    printed = table_11_arrays()
    for name in FIELDS + ("g",):
        value = getattr(ours, name)
        value = value[:, 0] if name == "g" else (value[:, 0, 1, 1] if value.ndim == 4 else value[:, 1, 1])
        assert np.max(np.abs(value - printed[name])) < 0.003, name
    assert np.allclose(np.rad2deg(ours.beta), sorted(TABLE_11))
    # Table 11 has g0 = 0 at beta = 0 (no lag): the model evaluates there, k = 0 included
    t11 = rs.TransientAero.from_table(**printed, axis=0.5)
    A_plus, A_minus = t11.approximate([0.0, 0.5])
    assert np.all(np.isfinite(A_plus)) and np.all(np.isfinite(A_minus))
    assert np.allclose(A_plus[:, 0], t11.B0 - 1j * t11.B0_tilde)


# ----------------------------------------------------------------------- rational C(p), Table 5
def test_table_5_second_half_from_rational_C():
    """Table 5, second half: C(p) = (.55 p + .15)/(p + .15) expanded exactly, within 0.001 (3 decimals)."""
    fit = rs.transient_from_rational_theodorsen(*TABLE_5_RATIONAL_C, axis=0.0)
    assert fit.method == "rational" and fit.n_lag == 1
    for typ in TYPES:
        i, j = TYPE_INDEX[typ]
        ours = (fit.B2[0, i, j], fit.B1[0, i, j], fit.B0[0, i, j], fit.G[0, 0, i, j], fit.g[0, 0])
        assert np.allclose(ours, TABLE_5_RATIONAL[typ], atol=0.001, rtol=0), (typ, ours)
    # the algebra of the brief: A_A = -p^2/2 - p C(p), C = 1 - .45 p/(p + .15)
    assert np.allclose((fit.B2[0, 0, 0], fit.B1[0, 0, 0], fit.G[0, 0, 0, 0]), (-0.5, -0.55, -0.0675), atol=1e-14)
    # the same through fit_transient
    same = rs.fit_transient(rs.IsolatedAirfoil(), 0.0, method="rational", C=TABLE_5_RATIONAL_C)
    assert np.allclose(same.G, fit.G) and np.allclose(same.B1, fit.B1)


@pytest.mark.parametrize("C", [TABLE_5_RATIONAL_C, rs.JONES_THEODORSEN], ids=["thesis", "jones"])
@pytest.mark.parametrize("axis", [0.0, 0.25, 0.5, 1.0])
def test_rational_coefficients_are_exact(C, axis):
    """(2-48) with C(ik) -> C(p) rational is exactly B2 p^2 + B1 p + B0 + sum G p/(p + g), for any axis."""
    fit = rs.transient_from_rational_theodorsen(*C, axis=axis)
    k = np.linspace(0, 3, 31)
    p = 1j * k
    Cp = np.polyval(C[0], p) / np.polyval(C[1], p)
    a = 2 * axis - 1
    A = rs.coefficient_matrix(0.5 * k**2 - 1j * k * Cp,
                              0.5 * a * k**2 + 0.5j * k + Cp * (1 + 1j * (0.5 - a) * k),
                              0.5 * a * k**2 - 1j * k * (a + 0.5) * Cp,
                              0.5 * (0.125 + a * a) * k**2 - 0.5j * (0.5 - a) * k
                              + (a + 0.5) * Cp * (1 + 1j * k * (0.5 - a)))
    A_plus, A_minus = fit.approximate(k, warn=False)
    assert np.allclose(A_plus[0], A, atol=1e-12, rtol=0)
    assert np.array_equal(A_plus, A_minus)
    assert np.allclose(fit.info["c"].sum() + fit.info["C0"], np.polyval(C[0], 1e9j) / np.polyval(C[1], 1e9j))


def test_jones_lag_form():
    """R.T. Jones: C(p) = 1 - .165 p/(p + .0455) - .335 p/(p + .3) comes back as two lags."""
    fit = rs.transient_from_rational_theodorsen(*rs.JONES_THEODORSEN)
    assert np.allclose(fit.info["g"], [0.0455, 0.3]) and np.allclose(fit.info["c"], [-0.165, -0.335])
    assert np.isclose(fit.info["C0"], 1.0)
    k = np.linspace(0.0, 1, 51)
    info = fit.info
    C_jones = info["C0"] + (info["c"] * 1j * k[:, None] / (1j * k[:, None] + info["g"])).sum(axis=1)
    # Jones's form is within 0.015 of Theodorsen's C(k) for 0 <= k <= 1, and the airloads within
    # 0.015 |1 + 1.5 i k| < 0.03 (about the leading edge)
    assert np.max(np.abs(C_jones - rs.theodorsen(k))) < 0.015
    assert np.max(np.abs(fit.approximate(k)[0][0] - rs.IsolatedAirfoil().coefficients(k))) < 0.03


@pytest.mark.parametrize("num, den, match", [
    ((1.0, 0.0, 1.0), (1.0, 0.15), "proper"),
    ((1.0,), (1.0, 0.0, 1.0), "real negative"),
    ((1.0,), (1.0, 0.2, 0.01), "simple roots"),
    ((1.0,), (1.0, -0.15), "real negative"),
    ((1.0,), (2.0,), "degree"),
])
def test_rational_bad_input(num, den, match):
    with pytest.raises(ValueError, match=match):
        rs.transient_from_rational_theodorsen(num, den)


# ------------------------------------------------------------------------- three-point fit
def _a_lhs_rhs(fit, data_fn, k1=0.1, k2=1.0):
    """Both sides of (A5)-(A9) for every phase angle, part and type: dict equation -> (lhs, rhs)."""
    k = np.array([0.0, k1, k2])
    A_bar, A_dbar = data_fn(k)
    out = {}
    for part, data, (B2, B1, B0, G) in (
            ("bar", A_bar, (fit.B2, fit.B1, fit.B0, fit.G[:, 0])),
            ("dbar", 1j * A_dbar, (fit.B2_tilde, fit.B1_tilde, fit.B0_tilde, fit.G_tilde[:, 0]))):
        R, I = data.real, data.imag
        g = fit.g[:, 0][:, None, None]
        with np.errstate(invalid="ignore", divide="ignore"):
            lagr = lambda kk: np.where(g > 0, G / (g**2 + kk**2), 0.0)          # noqa: E731
        out[part] = {
            "A5": (R[:, 0], B0),
            "A6": ((R[:, 1] - R[:, 0]) / k1**2, -B2 + lagr(k1)),
            "A7": ((R[:, 2] - R[:, 0]) / k2**2, -B2 + lagr(k2)),
            "A8": (I[:, 1] / k1, B1 + g * lagr(k1)),
            "A9": (I[:, 2] / k2, B1 + g * lagr(k2)),
        }
    return out


@pytest.mark.parametrize("b2_from", ["A13", "A7"])
def test_three_point_satisfies_appendix_a(cascade45, b2_from):
    """(A5)-(A9): the fit satisfies its defining equations to rounding.

    Every type: (A5), (A8), (A9) exactly (G from (A11), B1 from (A14)); with (A13) the sum of
    (A6) and (A7), with b2_from="A7" (A7) itself. The type whose (A12) root is the shared g0
    (g0_from="D") satisfies all five. Tilde part with B2~ = 0: (A5) exactly and the normal
    equations of the least-squares solution of (A6)-(A9).
    """
    fit = rs.fit_transient(cascade45, TABLE_BETAS, method="three-point", g0_from="D", b2_from=b2_from)
    eq = _a_lhs_rhs(fit, lambda k: rs.standing_wave(cascade45, k[None, :], fit.beta[:, None]))
    bar = eq["bar"]
    lag = fit.g[:, 0] > 0
    tol = dict(atol=1e-12, rtol=1e-12)
    assert np.allclose(*bar["A5"], **tol)
    assert np.allclose(bar["A8"][0][lag], bar["A8"][1][lag], **tol)
    assert np.allclose(bar["A9"][0][lag], bar["A9"][1][lag], **tol)
    if b2_from == "A13":
        assert np.allclose(bar["A6"][0] + bar["A7"][0], bar["A6"][1] + bar["A7"][1], **tol)
        # type D: g0 is its own (A12) root, so (A6) and (A7) hold singly
        for e in ("A6", "A7"):
            assert np.allclose(bar[e][0][lag, 1, 1], bar[e][1][lag, 1, 1], **tol)
        assert np.allclose(fit.g[lag, 0], fit.info["a12_roots"][lag, 1, 1], **tol)
    else:
        assert np.allclose(*bar["A7"], **tol)
    # without a lag (beta = 0, the (A12) root above k2) the averages of (A8), (A9) give B1
    assert not lag[0] and fit.info["a12_roots"][0, 1, 1] > 1.0
    assert np.allclose(bar["A8"][0][0] + bar["A9"][0][0], 2 * fit.B1[0], **tol)
    # tilde part: B2~ = 0, B0~ = (A5), and the residuals of (A6)-(A9) in function units orthogonal
    # to the B1~, G~ columns (normal equations)
    assert np.all(fit.B2_tilde == 0)
    dbar = eq["dbar"]
    assert np.allclose(*dbar["A5"], **tol)
    k = np.array([0.1, 1.0])
    s = 1j * k
    r6 = (dbar["A6"][0] - dbar["A6"][1]) * 0.01
    r7 = dbar["A7"][0] - dbar["A7"][1]
    r8 = (dbar["A8"][0] - dbar["A8"][1]) * 0.1
    r9 = dbar["A9"][0] - dbar["A9"][1]
    for b in np.flatnonzero(lag & (np.abs(fit.beta - np.pi) > 1e-9)):
        lagcol = s / (s + fit.g[b, 0])
        for col in (s, lagcol):
            normal = col.real[0] * r6[b] + col.real[1] * r7[b] + col.imag[0] * r8[b] + col.imag[1] * r9[b]
            assert np.allclose(normal, 0, atol=1e-12)


def test_a12_is_a10_equal_to_a11(cascade45):
    """(A12), scanning error corrected (last denominator term A_R(1)), is where (A10) = (A11)."""
    fit = rs.fit_transient(cascade45, TABLE_BETAS[1:5], method="three-point", g0_from="B")
    k = np.array([0.0, 0.1, 1.0])
    A_bar, _ = rs.standing_wave(cascade45, k[None, :], fit.beta[:, None])
    R, I = A_bar.real, A_bar.imag
    g = fit.info["a12_roots"]
    D = 1 / (g**2 + 0.01) - 1 / (g**2 + 1)
    a10 = (100 * R[:, 1] - 99 * R[:, 0] - R[:, 2]) / D
    a11 = (10 * I[:, 1] - I[:, 2]) / (g * D)
    assert np.allclose(a10, a11, rtol=1e-10)
    # the printed (A12), denominator "... - A_R(.1)", gives other roots: the scan is wrong
    printed = (10 * I[:, 1] - I[:, 2]) / (100 * R[:, 1] - 99 * R[:, 0] - R[:, 1])
    assert np.max(np.abs(printed - g)) > 0.01


def test_three_point_recovers_a_one_lag_model():
    """Data exactly of the fitted form (one shared root, B2~ = 0): Appendix A gives it back exactly."""
    rng = np.random.default_rng(3)
    betas = np.deg2rad([20.0, 75.0, 130.0])
    truth = random_transient(rng, betas, g=np.array([[0.15], [0.3], [0.45]]))
    truth = truth.replace(B2_tilde=np.zeros_like(truth.B2_tilde))
    for b2_from in ("A13", "A7"):
        fit = rs.fit_transient(FromTransient(truth), betas, method="three-point", b2_from=b2_from)
        for name in FIELDS + ("g",):
            assert np.allclose(getattr(fit, name), getattr(truth, name), atol=1e-9), (b2_from, name)
        assert fit.max_error < 1e-10
    fit = rs.fit_transient(FromTransient(truth.replace(B2_tilde=truth.B2)), betas, method="three-point",
                           tilde_mass=True)
    assert np.allclose(fit.B2_tilde, truth.B2, atol=1e-9) and fit.max_error < 1e-10


@pytest.fixture(scope="module")
def three_point_tables(cascade0, cascade45):
    fits = {}
    for name, aero in (("1", cascade0), ("2", cascade45)):
        for b2_from in ("A13", "A7"):
            fits[name, b2_from] = rs.fit_transient(aero, TABLE_BETAS, method="three-point", b2_from=b2_from)
    return fits


# Tolerances for comparing the three-point fit with the printed tables. The thesis fitted Whitehead's
# three-decimal tables and picked g0 "by trial and error" (printed to 0.005) and adjusted by hand,
# so its numbers cannot be re-derived to the last digit. Rounding alone moves B0 by 0.0005 (A5), G by
# ~0.002 ((A11) divides 10 A_I(.1) - A_I(1), with 0.005 of rounding, by g0 (D1 - D2) ~ 4), B1 by the
# same, and the g0 rule moves g0 by up to 0.005; G and B2 are sensitive to g0 (dG/dg0 ~ -G / g0).
# The bounds below are the measured differences (printed by the test) rounded up.
TOL_TABLES = {"B2": 0.008, "B1": 0.004, "B0": 0.0015, "G": 0.006, "g": 0.006, "B2_tilde": 1e-12,
              "B1_tilde": 0.006, "B0_tilde": 0.0015, "G_tilde": 0.016}


@pytest.mark.parametrize("table", ["1", "2"])
def test_three_point_compared_with_tables_1_and_2(three_point_tables, table):
    """Three-point fit (g0 by the "mean" rule) against Table 1 (stagger 0) and Table 2 (stagger 45).

    b2_from="A7" reproduces the tables within TOL_TABLES; Appendix A as printed (B2 from (A13))
    differs only in B2, by up to 0.04 (B2 from (A13) weights the k = .1 real part, 100 [A_R(.1) -
    A_R(0)], as much as the k = 1 one; the printed B2 match (A7), the k = 1 real part).
    """
    arrays = transient_arrays(TABLE_1 if table == "1" else TABLE_2)
    arrays["g"] = arrays["g"][:, None]
    a7 = print_table_differences(f"Table {table}, three-point, b2_from='A7'", three_point_tables[table, "A7"], arrays)
    a13 = print_table_differences(f"Table {table}, three-point, Appendix A as printed (A13)",
                                  three_point_tables[table, "A13"], arrays)
    for name, tol in TOL_TABLES.items():
        assert a7[name] < tol, (name, a7[name])
        if name != "B2":
            assert a13[name] < tol, (name, a13[name])
    assert a13["B2"] < 0.045


def test_three_point_isolated_airfoil_compared_with_table_5_first_half():
    """Table 5, first half (Theodorsen, leading edge, g0 = .130): three-point fit of IsolatedAirfoil.

    The "mean" rule gives g0 = 0.133 (the (A12) roots are .180 for types A, C and .085 for B, D).
    With b2_from="A7" every printed coefficient is reproduced within 0.014; the largest error of
    that fit over 0 <= k <= 1 is 0.053, as the printed coefficients' own (0.054, Table 6).
    Appendix A as printed ((A13)) gives B2 far off (up to 2.5): the isolated airfoil's k ln k
    behaviour near k = 0 makes 100 [A_R(.1) - A_R(0)] disagree with the k = 1 point.
    """
    iso = rs.IsolatedAirfoil()
    fits = {b: rs.fit_transient(iso, 0.0, method="three-point", b2_from=b) for b in ("A7", "A13")}
    print("\nTable 5 (fitted): type, (B2, B1, B0, G) printed / three-point A7 / A13")
    for typ in TYPES:
        i, j = TYPE_INDEX[typ]
        printed = np.array(TABLE_5_FITTED[typ][:4])
        ours = {b: np.array([f.B2[0, i, j], f.B1[0, i, j], f.B0[0, i, j], f.G[0, 0, i, j]]) for b, f in fits.items()}
        print(f"  {typ}: {printed} / {np.round(ours['A7'], 4)} / {np.round(ours['A13'], 4)}")
        assert np.allclose(ours["A7"], printed, atol=0.014, rtol=0)
        assert np.allclose(ours["A13"][1:], printed[1:], atol=0.014, rtol=0)
    assert abs(fits["A7"].g[0, 0] - TABLE_5_FITTED["A"][4]) < 0.005
    print(f"  g0 = {fits['A7'].g[0, 0]:.4f} (printed 0.130); max error A7 {fits['A7'].max_error:.4f}, "
          f"A13 {fits['A13'].max_error:.4f}")
    assert fits["A7"].max_error < 0.06


# ------------------------------------------------------------------------- least-squares fit
def test_least_squares_goal_thesis_case(cascade45, lsq_fits):
    """Issue 3 goal, thesis case (s/c 1, stagger 45, midchord, N = 9, 0 <= k <= 1): every coefficient
    within 1e-3 with at most three lags, and at least 3x better than the three-point fit on the same grid."""
    grid = lsq_fits[1].info["k"]
    three = {b: rs.fit_transient(cascade45, N9, axis=0.5, method="three-point", b2_from=b, k_check=grid)
             for b in ("A13", "A7")}
    line = " ".join([f"three_point_A13={three['A13'].max_error:.3e}", f"three_point_A7={three['A7'].max_error:.3e}"]
                    + [f"lsq{n}={fit.max_error:.3e}" for n, fit in lsq_fits.items()])
    print(f"\nRESULT {line}")
    best = min(fit.max_error for fit in lsq_fits.values())
    assert best < 1e-3
    assert lsq_fits[2].max_error < 1e-3 and lsq_fits[3].max_error < 1e-3
    assert 3 * best <= min(f.max_error for f in three.values())
    for fit in lsq_fits.values():
        assert fit.method == "least-squares" and fit.k_range == (0.0, 1.0)
        assert np.all(fit.g > 0) and np.all(np.diff(fit.g, axis=1) > 0)
        assert fit.B0.shape == (5, 2, 2) and fit.G.shape == (5, fit.n_lag, 2, 2)
        assert fit.info["max_error_per_beta"].shape == (5,)
        assert np.isclose(fit.max_error, fit.info["max_error_per_type"].max())
        assert fit.rms_error <= fit.max_error
        # the residues stay moderate (no near-cancelling pairs of lags)
        assert np.abs(fit.G).max() < 5 and np.abs(fit.G_tilde).max() < 5
    # errors checked on a grid twice as fine as the fitted one (the fit does not ring between points)
    k_fine = np.linspace(0, 1, 81)
    A_bar, A_dbar = rs.standing_wave(cascade45, k_fine[None, :], N9[:, None], axis=0.5)
    P, Pd = lsq_fits[3].standing_wave(k_fine)
    assert max(np.abs(P - A_bar).max(), np.abs(Pd - A_dbar).max()) < 1e-3


def test_least_squares_static_stiffness_exact(cascade45, lsq_fits):
    """exact_static: B0 = A-bar(0) and approximate(0) = A(0) (the k -> 0+ limit at beta = 0)."""
    A0_plus = cascade45.coefficients(0.0, N9, axis=0.5)
    A0_minus = cascade45.coefficients(0.0, -N9, axis=0.5)
    for fit in lsq_fits.values():
        A_plus, A_minus = fit.approximate([0.0])
        assert np.allclose(A_plus[:, 0], A0_plus, atol=1e-14)
        assert np.allclose(A_minus[:, 0], A0_minus, atol=1e-14)
        assert np.array_equal(fit.B0, (0.5 * (A0_plus + A0_minus)).real)
    # beta = 0 at stagger 45 (k -> 0 limit): fitted as well as the other angles
    assert lsq_fits[1].info["max_error_per_beta"][0] < 1e-4


def test_least_squares_recovers_a_two_lag_model():
    """Data exactly of the form (2-18) with two roots: variable projection finds the roots and residues."""
    rng = np.random.default_rng(7)
    betas = np.deg2rad([0.0, 50.0, 180.0])
    truth = random_transient(rng, betas, g=np.array([[0.08, 0.5], [0.12, 0.9], [0.2, 0.6]]))
    fit = rs.fit_transient(FromTransient(truth), betas, method="least-squares", lags=2, n_k=31)
    assert fit.max_error < 1e-8
    assert np.allclose(fit.g, truth.g, rtol=1e-6)
    for name in FIELDS:
        assert np.allclose(getattr(fit, name), getattr(truth, name), atol=1e-6), name
    free = rs.fit_transient(FromTransient(truth), betas, method="least-squares", lags=2, n_k=31,
                            exact_static=False)
    assert np.allclose(free.B0, truth.B0, atol=1e-6)


def _thesis_projection(cascade45, weights=None):
    """The variable projection of the thesis case's default fit: grid, data and the problem object."""
    from rotor_ss import _fitting
    k = np.linspace(0.0, 1.0, 41)
    data = _fitting.flatten_parts(*_fitting.sample_standing_wave(cascade45, k, N9, 0.5))
    w = np.ones((k.size, 8)) if weights is None else weights
    return _fitting, k, data, _fitting._VarPro(k, data, w, True, True, np.log(10.0))


@pytest.mark.parametrize("uniform", [True, False], ids=["shared weights", "weights per type"])
def test_variable_projection_derivatives_are_those_of_the_residual(cascade45, uniform):
    """The Gauss-Newton products of Golub and Pereyra's Jacobian (docs/theory.md, the least-squares fit),
    formed without the Jacobian, against central differences of the projected residual: the cost is
    0.5 |r|^2, the gradient J^T r and the Hessian J^T J of the differenced Jacobian J, for the shared design of
    the default weights and for one design per type; with a root above the bound (the penalty) as well."""
    rng = np.random.default_rng(3)
    weights = None if uniform else rng.uniform(0.5, 2.0, (41, 8))
    _, _, _, vp = _thesis_projection(cascade45, weights)
    x = np.array([[np.log(0.15), 0.4, 1.1], [np.log(0.05), 0.9, 0.7], [np.log(0.8), 1.2, 1.5]])
    rows = np.array([1, 3, 2])
    cost, grad, hess = vp.gauss_newton(x, rows)
    r = vp.residual(x, rows)
    assert np.allclose(cost, 0.5 * np.sum(r ** 2, axis=1), rtol=1e-12)
    h = 1e-6
    J = np.stack([(vp.residual(x + h * e, rows) - vp.residual(x - h * e, rows)) / (2 * h) for e in np.eye(3)],
                 axis=-1)
    assert r[2, -1] > 0                                     # the third point's last root is penalized
    assert np.allclose(grad, np.einsum("nmp,nm->np", J, r), rtol=1e-5, atol=1e-9 * np.abs(grad).max())
    assert np.allclose(hess, np.einsum("nmp,nmq->npq", J, J), rtol=1e-5, atol=1e-9 * np.abs(hess).max())


def test_least_squares_roots_are_a_minimum_an_independent_optimizer_cannot_improve(cascade45):
    """The batched Levenberg-Marquardt answer is converged: scipy's trust-region least squares
    (finite-difference Jacobian), started from it, lowers no phase angle's cost by more than 1e-6 of it,
    and its cost is the projection's residual at the fitted roots."""
    from scipy import optimize
    _fitting, k, data, vp = _thesis_projection(cascade45)
    flat = _fitting.least_squares_fit(k, data, 3, np.ones((k.size, 8)), True, True, (0.01, 10.0))
    lower = np.r_[np.log(0.01), np.full(2, np.log(1.2))]
    upper = np.r_[np.log(10.0), np.full(2, np.log(1000.0))]
    for b, report in enumerate(flat["reports"]):
        u = np.log(flat["g"][b])
        x = np.clip(np.r_[u[0], np.diff(u)], lower, upper)
        fun = lambda z, b=b: vp.residual(z[None], np.array([b]))[0]     # noqa: E731
        assert 0.5 * np.sum(fun(x) ** 2) == pytest.approx(report["cost"], rel=1e-9, abs=1e-30)
        polished = optimize.least_squares(fun, x, bounds=(lower, upper), method="trf", xtol=1e-14, ftol=1e-14,
                                          gtol=1e-14)
        assert polished.cost >= report["cost"] * (1 - 1e-6) - 1e-20, b
        assert report["converged"], b


def test_batched_levenberg_marquardt_matches_scipy_on_a_bounded_problem():
    """The optimizer itself on a problem with a known answer: exponential decay rates fitted to noisy data,
    one rate bounded away from its unconstrained optimum (the bound is active), batch of three problems."""
    from scipy import optimize
    from rotor_ss._fitting import bounded_levenberg_marquardt
    t = np.linspace(0, 4, 40)
    rng = np.random.default_rng(11)
    ys = [np.exp(-a * t) + 0.5 * np.exp(-c * t) + 1e-3 * rng.standard_normal(t.size)
          for a, c in ((0.5, 2.0), (0.8, 3.0), (0.6, 2.2))]
    lower, upper = np.array([0.0, 0.0]), np.array([5.0, 2.5])     # the second problem wants c = 3 > 2.5

    def res(x, y):
        return np.exp(-x[0] * t) + 0.5 * np.exp(-x[1] * t) - y

    def fun(x, rows):
        r = np.stack([res(x[i], ys[j]) for i, j in enumerate(rows)])
        J = np.stack([np.stack([-t * np.exp(-x[i, 0] * t), -0.5 * t * np.exp(-x[i, 1] * t)], axis=-1)
                      for i in range(len(rows))])
        return 0.5 * np.sum(r ** 2, axis=1), np.einsum("nmp,nm->np", J, r), np.einsum("nmp,nmq->npq", J, J)

    x, cost, iterations, converged = bounded_levenberg_marquardt(fun, np.full((3, 2), [1.0, 1.2]), lower, upper)
    assert np.all(converged) and np.all(iterations < 200)
    for i, y in enumerate(ys):
        ref = optimize.least_squares(res, [1.0, 1.2], args=(y,), bounds=(lower, upper), xtol=1e-14, ftol=1e-14)
        assert cost[i] == pytest.approx(ref.cost, rel=1e-8)
        assert np.allclose(x[i], ref.x, rtol=1e-5, atol=1e-8)
    assert x[1, 1] == upper[1]


def test_least_squares_options(cascade45):
    """Weights, k grid, tilde_mass and g_init are honoured."""
    k = np.linspace(0, 1, 21)
    beta = N9[1:2]
    plain = rs.fit_transient(cascade45, beta, axis=0.5, method="least-squares", lags=1, k=k)
    w = np.where(k > 0.5, 10.0, 1.0)
    heavy = rs.fit_transient(cascade45, beta, axis=0.5, method="least-squares", lags=1, k=k, weights=w,
                             g_init=plain.g[0])
    A_bar, A_dbar = rs.standing_wave(cascade45, k[None, :], beta[:, None], axis=0.5)
    top = k > 0.5
    err = lambda f: np.abs(f.standing_wave(k)[0] - A_bar)[:, top].max()    # noqa: E731
    assert err(heavy) < err(plain)
    per_type = np.ones((k.size, 2, 2))
    same = rs.fit_transient(cascade45, beta, axis=0.5, method="least-squares", lags=1, k=k, weights=per_type)
    assert np.allclose(same.G, plain.G, atol=1e-6)
    no_mass = rs.fit_transient(cascade45, beta, axis=0.5, method="least-squares", lags=1, k=k, tilde_mass=False)
    assert np.all(no_mass.B2_tilde == 0) and np.any(plain.B2_tilde != 0)
    assert plain.info["k"].size == 21 and plain.k_range == (0.0, 1.0)
    high = rs.fit_transient(cascade45, beta, axis=0.5, method="least-squares", lags=1, k_min=0.2, k_max=2.0,
                            exact_static=False)
    assert high.k_range == (0.2, 2.0)


def test_isolated_airfoil_fits():
    """Both fits work on Theodorsen (2-48); more lags, smaller error (the k ln k of C(k) needs several)."""
    iso = rs.IsolatedAirfoil()
    errors = [rs.fit_transient(iso, 0.0, method="least-squares", lags=n).max_error for n in (1, 2, 3, 4)]
    print("\nIsolated airfoil, least squares, max error for 1..4 lags:", " ".join(f"{e:.2e}" for e in errors))
    assert all(b < a for a, b in zip(errors, errors[1:]))
    assert errors[3] < 2e-3
    tp = rs.fit_transient(iso, 0.0, method="three-point", b2_from="A7")
    assert errors[0] < tp.max_error and np.all(tp.B0_tilde == 0)


# ----------------------------------------------------------------- physics and API properties
@settings(max_examples=25, deadline=None)
@given(axis=st.floats(-0.5, 1.5), seed=st.integers(0, 2**32 - 1))
def test_transfer_axis_commutes_with_approximate(axis, seed):
    """Moving the transient coefficients (B2, B1, B0, G alike, text after (2-33)) = moving A+, A-."""
    rng = np.random.default_rng(seed)
    fit = random_transient(rng, np.deg2rad([0.0, 40.0, 100.0]), g=rng.uniform(0.05, 1.0, size=(3, 2)))
    k = np.linspace(0, 1, 7)
    moved = fit.transfer_axis(axis)
    for ours, ref in zip(moved.approximate(k), fit.approximate(k)):
        assert np.allclose(ours, rs.transfer_axis(ref, axis, fit.axis), atol=1e-12)
    assert np.array_equal(moved.g, fit.g)


def test_three_point_with_given_g0_commutes_with_axis_transfer(cascade45):
    """With g0 given the three-point fit is linear in the data, so fitting about midchord = fitting
    about the leading edge and moving the coefficients."""
    g0 = [0.0, 0.19, 0.31, 0.39, 0.43]
    mid = rs.fit_transient(cascade45, N9, axis=0.5, method="three-point", g0=g0)
    le = rs.fit_transient(cascade45, N9, axis=0.0, method="three-point", g0=g0).transfer_axis(0.5)
    for name in FIELDS:
        assert np.allclose(getattr(mid, name), getattr(le, name), atol=1e-11), name


def test_backward_waves_fold(cascade45):
    """beta in (pi, 2 pi) is the backward wave of 2 pi - beta: one set of coefficients serves both."""
    all9 = 2 * np.pi * np.arange(9) / 9
    assert np.allclose(fold_beta(all9), N9)
    assert np.allclose(fold_beta([np.deg2rad(200.0), -np.deg2rad(160.0), 3 * np.pi]), [np.deg2rad(160.0), np.pi])
    fit = rs.fit_transient(cascade45, all9[[1, 8]], axis=0.5, method="three-point")
    assert fit.n_beta == 2 and np.allclose(fit.beta, all9[[1, 8]])    # the angles as given
    mirror = fit.select(all9[[1]]).select(all9[[8]])                   # found through 2 pi - beta
    for name in FIELDS:
        assert np.allclose(getattr(mirror, name), getattr(fit, name)[1:], atol=1e-12), name
    fit = fit.select(all9[[1]])
    back = fit.select(all9[8])
    A_plus, A_minus = back.approximate([0.3])
    ref_plus, ref_minus = fit.approximate([0.3])
    assert np.allclose(A_plus, ref_minus) and np.allclose(A_minus, ref_plus)


def test_approximate_takes_a_1d_grid(table_2):
    """approximate(k) and standing_wave(k) return (n_beta, len(k), 2, 2): k is a scalar or 1-d, and a 2-d k
    is refused naming k (it reached the Laplace evaluation and was reported as 's')."""
    assert table_2.approximate(0.3)[0].shape == (6, 1, 2, 2)
    with pytest.raises(ValueError, match="^k must have"):
        table_2.approximate([[0.1, 0.2]])


def test_fit_range_warning(lsq_fits):
    """A fit used outside its k_range warns (FitRangeWarning); inside, it does not."""
    fit = lsq_fits[1]
    with pytest.warns(FitRangeWarning):
        fit.approximate([0.5, 1.5])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        fit.approximate([0.0, 0.5, 1.0])


class _Bad:
    def __init__(self, kind):
        self.kind = kind

    def coefficients(self, k, beta=0.0, axis=0.0):
        A = rs.IsolatedAirfoil().coefficients(k, beta, axis)
        if self.kind == "nan":
            A = A.copy()
            A[..., 0, 0] = np.nan
            return A
        return A[..., 0]                                                          # wrong shape


@pytest.mark.parametrize("kwargs, error, match", [
    (dict(method="least-squares", lags=0), ValueError, "lags"),
    (dict(method="least-squares", lags=7), ValueError, "lags"),
    (dict(method="least-squares", lags=2.0), TypeError, "lags"),
    (dict(method="least-squares", k_min=0.1), ValueError, "k = 0"),
    (dict(method="least-squares", k=[0.1, 0.5, 1.0]), ValueError, "exact_static"),
    (dict(method="least-squares", k=[0.0, np.nan, 1.0]), ValueError, "k must be finite"),
    (dict(method="least-squares", weights=[1.0, 2.0]), ValueError, "weights"),
    (dict(method="least-squares", weights=-np.ones(41)), ValueError, "weights"),
    (dict(method="least-squares", g_bounds=(1.0, 0.5)), ValueError, "g_bounds"),
    (dict(method="least-squares", root_ratio=1.0), ValueError, "root_ratio"),
    (dict(method="least-squares", bogus=1), TypeError, "bogus"),
    (dict(method="least-squares", lags=3, n_k=3), ValueError, "more reduced frequencies"),
    (dict(method="least-squares", lags=1, k=[0.0, 1.0]), ValueError, "more reduced frequencies"),
    (dict(method="three-point", k_max=0.05), ValueError, "k_max"),
    (dict(method="three-point", k_points=(0.1, 0.2, 1.0)), ValueError, "k_points"),
    (dict(method="three-point", k_points=(0.0, 1.0, 0.1)), ValueError, "k_points"),
    (dict(method="three-point", g0=[0.1, 0.2, 0.3]), ValueError, "g0"),
    (dict(method="three-point", g0=-0.1), ValueError, "g0"),
    (dict(method="three-point", g0_from="E"), ValueError, "g0_from"),
    (dict(method="three-point", b2_from="A6"), ValueError, "b2_from"),
    (dict(method="pade"), ValueError, "method"),
    (dict(method="three-point", lags=3), TypeError, r"does not take lags \(an option of method='least-squares'\)"),
    (dict(b2_from="A7"), TypeError, r"method='least-squares'\) does not take b2_from"),       # the default method
    (dict(method="least-squares", C=(1.0, 1.0)), TypeError, "C"),
    (dict(method="rational"), TypeError, "C="),
])
def test_bad_options(kwargs, error, match):
    """Bad input names the parameter, the value and what is allowed."""
    with pytest.raises(error, match=match):
        rs.fit_transient(rs.IsolatedAirfoil(), [0.0, 1.0], **kwargs)


@pytest.mark.parametrize("method", ["three-point", "least-squares"])
def test_bad_models_and_angles(method):
    with pytest.raises(ValueError, match="non-finite"):
        rs.fit_transient(_Bad("nan"), [0.5], method=method)
    with pytest.raises(ValueError, match="shape"):
        rs.fit_transient(_Bad("shape"), [0.5], method=method)
    with pytest.raises(TypeError, match="coefficients"):
        rs.fit_transient(object(), [0.5], method=method)
    with pytest.raises(TypeError, match="isolated airfoil"):
        rs.fit_transient(_Bad("nan"), [0.5], method="rational", C=TABLE_5_RATIONAL_C)
    with pytest.raises(ValueError, match="beta"):
        rs.fit_transient(rs.IsolatedAirfoil(), [0.0, np.inf], method=method)
    with pytest.raises(ValueError, match="beta"):
        rs.fit_transient(rs.IsolatedAirfoil(), [], method=method)
    with pytest.raises(ValueError, match="beta"):
        rs.fit_transient(rs.IsolatedAirfoil(), [[0.0, 1.0]], method=method)


def test_fit_transient_many_is_fit_transient_of_each_model_bit_for_bit(cascade45, subsonic45):
    """One batched optimizer call for many models gives each model's own fit_transient fit exactly (the
    problems are independent); each fit names its own warnings (the compressible row crosses resonances)."""
    models = [cascade45, rs.WhiteheadCascade(0.6, 10.0), subsonic45]
    with pytest.warns(rs.AcousticResonanceWarning):
        many = rs.fit_transient_many(models, N9, axis=0.5, lags=2, n_k=31)
    for model, fit in zip(models, many):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", rs.AcousticResonanceWarning)
            one = rs.fit_transient(model, N9, axis=0.5, lags=2, n_k=31)
        for name in FIELDS + ("g",):
            assert np.array_equal(getattr(fit, name), getattr(one, name)), name
        assert fit.max_error == one.max_error and fit.info.get("resonances", ()) == one.info.get("resonances", ())
    assert many[0].info["warnings"] == () and "AcousticResonanceWarning" in many[2].info["warnings"][0]
    with pytest.raises(TypeError, match="aeros must be a non-empty list"):
        rs.fit_transient_many([], N9)
    with pytest.raises(TypeError, match="aeros must be a non-empty list"):
        rs.fit_transient_many(cascade45, N9)
    with pytest.raises(TypeError, match="does not take k_points"):
        rs.fit_transient_many([cascade45], N9, k_points=(0, 0.1, 1.0))
    # bad input is refused before any work, naming the parameter (or warned, for a unit)
    for kwargs, error, match in (({"beta": [np.nan]}, ValueError, "^beta must be finite"),
                                 ({"axis": -5.0}, ValueError, "^axis must be"),
                                 ({"lags": 10 ** 9}, ValueError, "^lags must be"),
                                 ({"k": [0.0, np.nan, 1.0]}, ValueError, "^k must be finite")):
        with pytest.raises(error, match=match):
            rs.fit_transient_many([cascade45], **{"beta": N9, **kwargs})
    with pytest.raises(TypeError, match="^aero must be an aerodynamic model"):
        rs.fit_transient_many(["whitehead"], N9)
    with pytest.raises(rs.WorkLimitError, match="more than 10000"):
        rs.fit_transient_many([cascade45] * 10001, N9)
    with pytest.warns(rs.UnitWarning, match="beta .* looks like degrees"):
        rs.fit_transient_many([cascade45], np.arange(0.0, 360.0, 40.0), lags=1, n_k=11)
