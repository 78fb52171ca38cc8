"""Flutter of compressible rows: constant Mach number, operating line, Mach sweep (rotor_ss.compressible).

Oracles: the two routes against each other (exact frequency-domain coefficients, no fit; a
StateSpace fit judged against the exact coefficients, not against itself); for the operating-line
machinery a row whose coefficients scale as 1 / sqrt(1 - M^2) with Mach number, for which the
tuned torsion rotor's flutter speed is a closed form (below) that the test solves with its own
scalar root finder; physics (pure plunge is damped at every Mach number and phase angle).
"""

import math
import warnings

import numpy as np
import pytest
from scipy.optimize import brentq

import rotor_ss as rs
from rotor_ss import plot

DEG = np.pi / 180
NU = 86.2


# ------------------------------------------------------------------ the thesis's rotor at M = 0.5
def test_thesis_rotor_at_mach_05_exact_and_state_space_agree(thesis_rotor_mach05, subsonic45):
    """Issue 11: the tuned thesis rotor (N = 9, nu = 86.2, midchord, s/c 1, stagger 45) at M = 0.5.
    The frequency-domain route (exact coefficients) and the StateSpace route (3 lags fitted on the
    window about the flutter frequency that keeps 25 % from every acoustic resonance of the fitted
    waves) agree on the persistent flutter point within 0.5 % (measured 2e-6). The fit is within 1e-3
    of the exact coefficients over its whole window, for all five fitted phase angles and all four
    types (checked here against the exact coefficients; measured 3.9e-4). Compressibility moves the
    flutter from the 40 deg wave at u_bar 2.48 (incompressible) to the 80 deg wave at 3.48, below that
    wave's first resonance (C16)."""
    exact, ss = thesis_rotor_mach05
    assert exact.found and ss.found and exact.method == "frequency-domain" and ss.method == "state-space"
    assert abs(ss.u_bar / exact.persistent_u_bar - 1) < 5e-3
    assert 3.4 < exact.persistent_u_bar < 3.6
    onset = [p for p in exact.neutral_points if p["onset"] and p["u_bar"] == exact.persistent_u_bar][0]
    assert abs(ss.k / onset["k"] - 1) < 5e-3
    assert ss.interblade_phase_deg == pytest.approx(80.0) and ss.direction == "forward"
    assert exact.mach == ss.mach == 0.5
    # the fit, against the exact coefficients over its window
    fit = ss.fit
    lo, hi = fit.k_range
    assert lo < ss.k < hi
    k = np.linspace(lo, hi, 25)
    beta = fit.beta
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rs.AcousticResonanceWarning)
        A = subsonic45.coefficients(k[None, :], np.concatenate([beta, -beta])[:, None], axis=0.5)
    A_plus, A_minus = fit.approximate(k)
    err = max(np.abs(A_plus - A[:beta.size]).max(), np.abs(A_minus - A[beta.size:]).max())
    assert err <= 1e-3
    assert ss.fit_error <= 1e-3
    assert rs.fit_resonance_check(subsonic45, fit, warn=False) == ()
    # which resonance the flutter frequency is near, and on which side (DESIGN.md formula (C16))
    xi = math.radians(45.0)
    k_res = (80 * DEG / (2 * 0.5)) * (-0.5 * math.sin(xi) + math.sqrt(1 - 0.25 * math.cos(xi) ** 2))
    assert ss.resonance.k == pytest.approx(k_res, rel=1e-12) and ss.resonance_side == "below"
    d = ss.as_dict()
    assert d["mach"] == 0.5 and d["resonance"]["beta_deg"] == pytest.approx(80.0) and d["resonance_side"] == "below"


def test_thesis_rotor_at_mach_05_has_a_bubble_at_the_120_deg_resonance(thesis_rotor_mach05, subsonic45):
    """Without structural damping the tuned rotor at M = 0.5 is also unstable in a bubble: u_bar in
    [0.8207, 0.8212], the 120 deg wave within 2e-4 (in k) below its resonance (C16), where Im A_D turns
    positive (the resonance grid of the k method finds it; a plain log grid steps over it). Its
    aerodynamic damping is about -7e-5: a structural damping ratio of 1e-4 removes it. It is the
    lowest onset (the conservative flutter point of the frequency-domain route); no lag fit can follow
    the cusp it sits on, and the StateSpace route says so."""
    exact, ss = thesis_rotor_mach05
    (lo, hi), = exact.bubbles
    assert exact.u_bar == lo and 0.81 < lo < hi < 0.83 and hi / lo - 1 < 1e-3
    assert exact.interblade_phase_deg == pytest.approx(120.0)
    k_res = subsonic45.acoustic_resonances(120 * DEG, 2.0)[0]
    assert abs(exact.k / k_res - 1) < 2e-4
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rs.AcousticResonanceWarning)
        zeta = rs.aerodynamic_damping(subsonic45, exact.k * (1 - 5e-5), 120 * DEG, inertia_ratio=NU, axis=0.5)
    assert -1e-4 < zeta < 0
    assert any("0.820744" in n and "no lag fit" in n for n in ss.notes)


# ------------------------------------------------------------------ operating line, against a closed form
class ScaledRow:
    """A row whose coefficients are those of one table divided by sqrt(1 - M^2).

    For the tuned torsion rotor without damping the blade equation of wave r,
    nu (1 - gamma^2) = 2 u^2 A_D(k) / sqrt(1 - M^2) with gamma = k u (thesis (B4)), is neutral where
    Im A_D(k_r) = 0 and then u^2 (nu k_r^2 + 2 Re A_D(k_r) / sqrt(1 - M^2)) = nu: on the line
    M = u fm a scalar equation in u.
    """

    table = None

    def __init__(self, mach):
        self.mach = mach
        self.scale = 1.0 / math.sqrt(1.0 - mach * mach)

    def coefficients(self, k, beta=0.0, axis=0.0):
        return self.scale * self.table.coefficients(k, beta, axis=axis)


@pytest.fixture(scope="module")
def scaled_row(cascade45):
    """ScaledRow on a cubic table of Whitehead's cascade (s/c 1, stagger 45, midchord) at the N = 9 angles."""
    beta = 2 * np.pi * np.arange(9) / 9
    k = np.linspace(0.0, 2.0, 41)
    ScaledRow.table = rs.TabulatedAero(k, beta, cascade45.coefficients(k[:, None], beta[None, :], axis=0.5),
                                       axis=0.5, method="cubic", periodic=True)
    return ScaledRow


def _oracle(row, n_blades, fm, u_max=20.0):
    """Lowest matched-point flutter speed of the tuned torsion rotor on M = u fm, every onset of every wave."""
    speeds = []
    for r in range(1, n_blades):
        b = 2 * np.pi * r / n_blades
        im = lambda k: row.table.coefficients(k, b, axis=0.5)[1, 1].imag   # noqa: E731
        ks = np.linspace(0.05, 1.9, 200)
        v = row.table.coefficients(ks, b, axis=0.5)[:, 1, 1].imag
        for i in np.flatnonzero((v[:-1] < 0) & (v[1:] > 0) | (v[:-1] > 0) & (v[1:] < 0)):
            if not v[i] > 0:          # an onset: Im A_D > 0 (negative damping) on the low-k (high-speed) side
                continue
            k_r = brentq(im, ks[i], ks[i + 1], xtol=1e-15)
            re = row.table.coefficients(k_r, b, axis=0.5)[1, 1].real
            g = lambda u: u * u * (NU * k_r ** 2 + 2 * re / math.sqrt(1 - (u * fm) ** 2)) - NU   # noqa: E731
            if g(0.05) < 0 < g(min(u_max, 0.999 / fm)):
                speeds.append((brentq(g, 0.05, min(u_max, 0.999 / fm), xtol=1e-14), r))
    return min(speeds)


@pytest.mark.parametrize("n_blades, fm", [(3, 0.1), (9, 0.15)])
def test_operating_line_both_routes_match_the_closed_form(scaled_row, n_blades, fm):
    """The matched point on M = u_bar fm: the exact route (k method per Mach number, brentq on the onset
    curve) and the StateSpace route (a fit per Mach number, growth rate of the poles) equal the closed
    form of ScaledRow to 1e-8 and 1e-5 (measured 1e-14 and 1.3e-6); N = 9 has several waves crossing the
    line (40 and 80 deg within 2 %): the lowest is reported. M = u_bar fm at the point."""
    rotor = rs.Rotor(n_blades, inertia_ratio=NU, elastic_axis=0.5)
    u_star, r_star = _oracle(scaled_row, n_blades, fm)
    for method in ("frequency-domain", "state-space"):
        res = rs.operating_line_flutter(rotor, scaled_row, fm, method=method, u_bar_range=(1.0, 6.0),
                                        n_scan=4, xtol=1e-9, k_range=(0.1, 1.5), n_k=40)
        assert res.kind == "flutter" and res.method == method
        # exact: the k method's root; state space: the fit's error (about 1e-5 of the coefficients) moves it
        assert res.u_bar == pytest.approx(u_star, rel=1e-8 if method == "frequency-domain" else 1e-5), method
        assert res.mach == pytest.approx(res.u_bar * fm, rel=1e-9) and res.frequency_mach == fm
        assert res.interblade_phase_deg == pytest.approx(360.0 * r_star / n_blades)
        assert res.line[-1]["unstable"] and not res.line[-2]["unstable"]


def test_operating_line_stops_and_says_why(scaled_row):
    """No crossing in the range: "stable" with limit "u_bar"; a line that reaches mach_max first:
    "stable" with limit "mach" and a note that supersonic rows are not covered (fm = 0.5 reaches
    M = 0.95 at u_bar = 1.9, below the flutter speed 3.7 of the N = 3 rotor); unstable at its first point:
    "unstable"."""
    rotor = rs.Rotor(3, inertia_ratio=NU, elastic_axis=0.5)
    opts = dict(n_scan=3, k_range=(0.1, 1.5), n_k=40)
    res = rs.operating_line_flutter(rotor, scaled_row, 0.1, u_bar_range=(1.0, 3.0), **opts)
    assert res.kind == "stable" and res.limit == "u_bar" and not res.found
    res = rs.operating_line_flutter(rotor, scaled_row, 0.5, u_bar_range=(0.5, 10.0), **opts)
    assert res.kind == "stable" and res.limit == "mach" and res.mach == pytest.approx(0.95)
    assert "supersonic rows are not covered" in res.notes[0] and res.as_dict()["limit"] == "mach"
    res = rs.operating_line_flutter(rotor, scaled_row, 0.1, u_bar_range=(4.0, 6.0), **opts)
    assert res.kind == "unstable"


def test_mach_sweep_and_its_figure(scaled_row):
    """mach_sweep: the constant-Mach flutter speed of the tuned and alternately mistuned N = 3 rotors at
    M = 0 and 0.6; the tuned one equals the closed form nu / (nu k^2 + 2 Re A_D / sqrt(1 - M^2)), and
    mistuning raises it (thesis Section 3.3). The figure is a ControlPlot."""
    rotors = {"tuned": rs.Rotor(3, NU, elastic_axis=0.5),
              "alternate 5 %": rs.Rotor.alternate_mistuned(3, NU, 1.05, elastic_axis=0.5)}
    sweep = rs.mach_sweep(rotors, scaled_row, [0.0, 0.6], k_range=(0.1, 1.5), n_k=40)
    assert sweep.u_bar.shape == (2, 2) and sweep.names == ("tuned", "alternate 5 %")
    b = 2 * np.pi / 3                                 # the N = 3 rotor flutters in its forward wave
    im = lambda k: scaled_row.table.coefficients(k, b, axis=0.5)[1, 1].imag   # noqa: E731
    k_r = brentq(im, 0.2, 0.3, xtol=1e-15)
    re = scaled_row.table.coefficients(k_r, b, axis=0.5)[1, 1].real
    for j, m in enumerate((0.0, 0.6)):
        u_star = math.sqrt(NU / (NU * k_r ** 2 + 2 * re / math.sqrt(1 - m * m)))
        assert sweep.u_bar[0, j] == pytest.approx(u_star, rel=1e-6)
        assert sweep.u_bar[1, j] > sweep.u_bar[0, j]
    assert sweep.interblade_phase_deg[0, 0] == pytest.approx(120.0)
    cplt = sweep.plot()
    assert len(cplt.axes[0, 0].get_lines()) >= 2
    import matplotlib.pyplot as plt
    plt.close("all")


# ------------------------------------------------------------------ aerodynamic damping against phase
def test_damping_against_phase_marks_the_resonances_and_plunge_is_damped(subsonic45):
    """The standard picture: zeta_A(beta) at several Mach numbers. At M = 0 it is Whitehead's
    -Im A_D / (nu k^2) (thesis (B8)); the marked angles are resonances at that k; pure plunge is damped
    (Im A_A < 0, zeta_A > 0) at every sampled phase angle and Mach number, next to the cusps too
    (energy: a plunging flat plate only loses energy to the flow)."""
    k = 0.3
    beta = np.deg2rad(np.linspace(-180, 180, 25))
    res = rs.damping_against_phase(subsonic45, [0.0, 0.5], k, beta=beta, inertia_ratio=NU)
    A = rs.WhiteheadCascade(1.0, 45.0).coefficients(k, np.sort(beta), axis=0.5)[..., 1, 1]
    assert np.allclose(res.zeta[0], -A.imag / (NU * k * k), rtol=1e-12, atol=1e-15)
    assert res.resonant_beta[0].size == 0 and res.resonant_beta[1].size == 2
    for b in res.resonant_beta[1]:
        assert np.any(np.isclose(subsonic45.acoustic_resonances(b, 1.0), k, rtol=1e-12))
    plunge = rs.damping_against_phase(subsonic45, [0.3, 0.7], k, dof="bending", mass_ratio=50.0)
    assert plunge.beta.shape[1] > 121 and np.all(plunge.zeta > 0)
    cplt = plunge.plot()
    assert len(cplt.axes[0, 0].get_lines()) >= 2
    import matplotlib.pyplot as plt
    plt.close("all")


# ------------------------------------------------------------------ bad input
def test_bad_input_names_the_parameter(subsonic45):
    rotor = rs.Rotor(3, NU, elastic_axis=0.5)
    for bad in (0.0, -1.0, float("nan")):
        with pytest.raises(ValueError, match="frequency_mach"):
            rs.operating_line_flutter(rotor, subsonic45, bad)
    with pytest.raises(TypeError, match="frequency_mach"):
        rs.operating_line_flutter(rotor, subsonic45, True)
    with pytest.raises(ValueError, match="mach must be < 1.*supersonic"):
        rs.mach_flutter(rotor, subsonic45, 1.0)
    with pytest.raises(TypeError, match="mach"):
        rs.mach_flutter(rotor, subsonic45, True)
    with pytest.raises(ValueError, match="method"):
        rs.mach_flutter(rotor, subsonic45, 0.5, method="p-k")
    with pytest.raises(TypeError, match="either as k or as k_range and n_k"):
        rs.mach_flutter(rotor, subsonic45, 0.5, k=np.linspace(0.1, 1.0, 8), n_k=20)
    with pytest.raises(TypeError, match="either as k or as k_range and n_k"):
        rs.mach_flutter(rotor, subsonic45, 0.5, k=np.linspace(0.1, 1.0, 8), k_range=np.array([0.02, 2.0]))
    with pytest.raises(ValueError, match=r"\bk\b"):
        rs.mach_flutter(rotor, subsonic45, 0.5, k=[0.0, 0.2, 0.3])
    with pytest.raises(TypeError, match="aero"):
        rs.aero_at_mach(object(), 0.5)
    with pytest.raises(ValueError, match="mach_max"):
        rs.operating_line_flutter(rotor, subsonic45, 0.1, mach_max=1.2)
    with pytest.raises(ValueError, match="rotors"):
        rs.mach_sweep({}, subsonic45, [0.5])
    assert isinstance(rs.aero_at_mach(rs.WhiteheadCascade(1.0, 45.0), 0.3), rs.SubsonicCascade)
    assert rs.aero_at_mach(rs.IsolatedAirfoil(), 0.3).mach == 0.3


def test_operating_line_of_the_subsonic_cascade_by_both_routes(subsonic45):
    """The matched point of an N = 3 rotor (nu = 86.2, midchord) on the line M = 0.11 u_bar (C24) with the
    subsonic cascade itself: the frequency-domain route (C25, exact coefficients at each M) and the
    StateSpace route (C26, a windowed fit per M) agree within 1e-4 (measured 1.3e-6), and the matched point
    is a fixed point of the constant-M flutter speed: u_f(M(u*)) = u* (to 1e-6), M(u*) = 0.11 u*."""
    rotor = rs.Rotor(3, inertia_ratio=NU, elastic_axis=0.5)
    opts = dict(u_bar_range=(4.4, 4.8), n_scan=2, xtol=1e-7, k_range=(0.12, 0.4), n_k=16)
    exact = rs.operating_line_flutter(rotor, subsonic45, 0.11, **opts)
    ss = rs.operating_line_flutter(rotor, subsonic45, 0.11, method="state-space", **opts)
    assert exact.kind == ss.kind == "flutter" and exact.interblade_phase_deg == pytest.approx(120.0)
    assert abs(ss.u_bar / exact.u_bar - 1) < 1e-4 and ss.fit_error <= 1e-3
    assert exact.mach == pytest.approx(0.11 * exact.u_bar, rel=1e-12) and 0.45 < exact.mach < 0.55
    const = rs.mach_flutter(rotor, subsonic45, exact.mach, k_range=(0.12, 0.4), n_k=16)
    assert const.u_bar == pytest.approx(exact.u_bar, rel=1e-6)


def test_unstable_ranges_from_neutral_points():
    """unstable_ranges: each branch unstable from an onset to its next restabilization (inf: to the end),
    the union sorted; a branch whose first neutral point restabilizes counts from u_bar = 0 (conservative),
    and when the scan started stable a note says the k method found no onset before it (seen next to the
    160 deg cusp at M = 0.8, docs/theory.md section 7)."""
    from rotor_ss.compressible import _unpaired_restabilizations, unstable_ranges
    p = lambda u, onset, branch: {"u_bar": u, "k": 1.0 / u, "onset": onset, "branch": branch}  # noqa: E731
    pts = [p(0.8, True, 1), p(0.9, False, 1), p(3.0, True, 2), p(2.0, False, 3), p(1.0, True, 4), p(1.1, False, 4)]
    assert unstable_ranges(pts) == [(0.0, 2.0), (3.0, np.inf)]
    assert unstable_ranges(pts[:2] + pts[4:]) == [(0.8, 0.9), (1.0, 1.1)]
    notes = _unpaired_restabilizations(pts)
    assert len(notes) == 1 and "u_bar = 2" in notes[0] and "no onset" in notes[0]


def test_mach_flutter_takes_the_k_grid_of_frequency_domain_flutter(subsonic45):
    """One vocabulary (issue 13): ``k`` is the frequency-domain grid in mach_flutter as in
    frequency_domain_flutter and flutter_map; the same grid gives the same flutter point."""
    rotor = rs.Rotor(3, NU, elastic_axis=0.5)
    k = rs.resonance_refined_grid(subsonic45, rs.traveling_wave_angles(3), (0.05, 1.5), 40)
    via_mach = rs.mach_flutter(rotor, subsonic45, 0.5, k=k)
    direct = rs.frequency_domain_flutter(rotor, subsonic45, k=k)
    assert via_mach.found and direct.found
    for name in ("u_bar", "k", "nodal_diameter", "direction"):
        assert getattr(via_mach, name) == getattr(direct, name), name
    assert via_mach.mach == 0.5
