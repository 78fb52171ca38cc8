"""Acoustic resonances through the chain (rotor_ss.resonance, TabulatedAero.from_model).

Oracles: the closed-form resonance condition of DESIGN.md / docs/theory.md (C16), typed here
independently of the code; the cut-on test of the aero model (``cut_on_modes``, the sign of the
dispersion relation's discriminant (C14)) on either side of each resonance; the exact coefficients
(a fit is judged against them, never against itself).
"""

import math
import warnings

import numpy as np
import pytest

import rotor_ss as rs
from rotor_ss.resonance import resonance_window

DEG = np.pi / 180


def _k_res(gap_chord, stagger_deg, mach, sigma):
    """(C16) as printed in DESIGN.md: k = (sigma / (2 M s)) (-M sin xi +- sqrt(1 - M^2 cos^2 xi)), positive root."""
    xi = math.radians(stagger_deg)
    r = math.sqrt(1 - mach ** 2 * math.cos(xi) ** 2)
    roots = [sigma / (2 * mach * gap_chord) * (-mach * math.sin(xi) + s * r) for s in (1, -1)]
    return max(roots)


@pytest.mark.parametrize("geometry", [(1.0, 45.0, 0.5), (0.8, -30.0, 0.7)])
def test_resonances_of_the_standing_wave_pair_are_those_of_the_formula(geometry):
    """Both waves of a standing-wave pair (+beta and -beta, (2-10)) are listed, each at the k of (C16)
    for its mode sigma_m = beta + 2 pi m, and the mode is cut off just below and cut on just above."""
    sub = rs.SubsonicCascade(*geometry)
    beta = np.deg2rad([40.0, 120.0])
    lists = rs.resonances_in_range(sub, beta, (0.0, 2.0))
    for b, found in zip(beta, lists):
        assert {round(r.beta, 12) for r in found} <= {round(b, 12), round(-b, 12)}
        expected = sorted(kr for w in (b, -b) for m in range(-3, 4)
                          if 0 < (kr := _k_res(*geometry, w + 2 * np.pi * m)) <= 2.0)
        assert np.allclose([r.k for r in found], expected, rtol=1e-12)
        for r in found:
            assert r.phase_deg == pytest.approx(np.rad2deg(r.beta + 2 * np.pi * r.mode))
            assert r.mode not in sub.cut_on_modes(r.k * (1 - 1e-6), r.beta)
            assert r.mode in sub.cut_on_modes(r.k * (1 + 1e-6), r.beta)


def test_resonant_phase_angles_invert_the_resonance_condition(subsonic45):
    """At fixed k the two angles of (C21) are resonances at exactly that k; a wave between them
    (on the arc through 2 (s/c) M^2 k sin xi / (1 - M^2)) has one mode cut on, a wave outside none."""
    for k in (0.3, 0.75):
        b1, b2 = rs.resonant_phase_angles(subsonic45, k)
        for b in (b1, b2):
            assert np.any(np.isclose(subsonic45.acoustic_resonances(b, 2 * k), k, rtol=1e-12))
        assert subsonic45.cut_on_modes(k, 0.5 * (b1 + b2)).size == 1
        assert subsonic45.cut_on_modes(k, b1 - 0.1).size == 0 and subsonic45.cut_on_modes(k, b2 + 0.1).size == 0
    assert rs.resonant_phase_angles(rs.WhiteheadCascade(1.0, 45.0), 0.3).size == 0


def test_nearest_resonance_and_side(subsonic45):
    """The thesis's rotor at M = 0.5 flutters in the 80 deg wave at k = 0.266: below its first
    resonance (C16) at 0.8124; the backward 40 deg wave at k = 0.95 is above its resonance at 0.8999."""
    res, side = rs.nearest_resonance(subsonic45, 0.266, 80 * DEG)
    assert side == "below" and res.k == pytest.approx(_k_res(1.0, 45.0, 0.5, 80 * DEG), rel=1e-12)
    res, side = rs.nearest_resonance(subsonic45, 0.95, -40 * DEG)
    assert side == "above" and res.k == pytest.approx(_k_res(1.0, 45.0, 0.5, -40 * DEG), rel=1e-12)
    assert res.describe().startswith("beta = -40 deg, mode m = 0")
    assert rs.nearest_resonance(rs.WhiteheadCascade(1.0, 45.0), 0.3, 0.7) == (None, None)


def test_resonance_window_keeps_its_margin(subsonic45):
    """The window around k keeps a relative margin from every resonance of the fitted waves and holds k;
    a k on a resonance is refused (no rational fit is accurate there), naming the resonance."""
    beta = 2 * np.pi * np.arange(5) / 9
    lo, hi = resonance_window(subsonic45, beta, 0.266)
    assert lo < 0.266 < hi
    for r in (r for rr in rs.resonances_in_range(subsonic45, beta, (0.0, 2.0)) for r in rr):
        assert r.k * 0.75 >= hi - 1e-12 or r.k * 1.25 <= lo + 1e-12
    with pytest.raises(ValueError, match=r"k = 0.406.*acoustic resonance beta = 40 deg"):
        resonance_window(subsonic45, beta, 0.4062)
    with pytest.raises(ValueError, match="margin"):
        resonance_window(subsonic45, beta, 0.3, margin=0.0)


@pytest.fixture(scope="module")
def fit_across_cusp(subsonic45):
    """The 40 deg standing-wave pair at M = 0.5 fitted over the thesis's range 0 <= k <= 1 with 3 lags."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        fit = rs.fit_transient(subsonic45, [40 * DEG], axis=0.5, method="least-squares", lags=3, n_k=21)
    return fit, fit.info["resonances"], caught


def test_fit_across_a_cusp_is_reported(fit_across_cusp, subsonic45):
    """Rational lags cannot follow a square-root cusp: over 0..1 the fit is off by more than 0.1 (at
    the resonance itself, against the exact coefficients). fit_transient itself names both resonances
    of the pair (40 deg at k = 0.4062, -40 deg at 0.8999, (C16)) and the error in an
    AcousticResonanceWarning and keeps them in fit.info["resonances"]; fit_resonance_check says the same."""
    fit, report, caught = fit_across_cusp
    assert [(r["beta_deg"], round(r["k"], 4), r["mode"]) for r in report] == [(40.0, 0.4062, 0), (-40.0, 0.8999, 0)]
    assert report[0]["k"] == pytest.approx(_k_res(1.0, 45.0, 0.5, 40 * DEG), rel=1e-12)
    assert report[1]["k"] == pytest.approx(_k_res(1.0, 45.0, 0.5, -40 * DEG), rel=1e-12)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rs.AcousticResonanceWarning)
        assert rs.fit_resonance_check(subsonic45, fit) == report
    assert all(r["error_at_resonance"] > 0.1 and r["fit_error"] > 1e-3 for r in report)
    text = [str(w.message) for w in caught if issubclass(w.category, rs.AcousticResonanceWarning)
            and "transient fit" in str(w.message)]
    assert text and "beta = 40 deg, mode m = 0 resonates at k = 0.406216" in text[0] and "fit_near" in text[0]
    # an incompressible model has no resonances: nothing to report, no warning
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert rs.fit_resonance_check(rs.WhiteheadCascade(1.0, 45.0), fit) == ()


def test_flutter_from_a_fit_across_a_cusp_says_so(subsonic45):
    """The thesis rotor (N = 9, nu = 86.2, midchord) at M = 0.5 with the thesis's fit range 0 <= k <= 1:
    the fit crosses the +-40 and 80 deg cusps with errors far above 1e-3, and the StateSpace flutter result
    carries them (FlutterResult.fit_resonances, also in as_dict) and find_flutter warns, naming the
    resonance nearest the flutter frequency. A window fit (no crossing) gives a result that is silent."""
    rotor = rs.Rotor(9, inertia_ratio=86.2, elastic_axis=0.5)
    beta = rs.interblade_phase_angles(9)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        fit = rs.fit_transient(subsonic45, beta, axis=0.5, lags=3, n_k=21)
        res = rs.find_flutter(rotor, fit, (0.5, 10.0))
    crossed = fit.info["resonances"]
    assert {round(c["beta_deg"]) for c in crossed} == {40, -40, 80}
    assert all(max(c["fit_error"], c["error_at_resonance"]) > 1e-3 for c in crossed)
    assert res.fit_resonances == crossed and len(res.as_dict()["fit_resonances"]) == 3
    text = [str(w.message) for w in caught if issubclass(w.category, rs.AcousticResonanceWarning)
            and "find_flutter" in str(w.message)]
    assert len(text) == 1 and "crossed acoustic resonances" in text[0] and "frequency_domain_flutter" in text[0]
    if res.found:
        assert f"k = {res.k:.4g}" in text[0]
    window = rs.fit_near(subsonic45, rs.fold_beta(beta), 0.266, axis=0.5)
    with warnings.catch_warnings():
        warnings.simplefilter("error", rs.AcousticResonanceWarning)
        res = rs.find_flutter(rotor, window, (3.0, 4.0))
    assert res.found and res.fit_resonances == ()


def test_fit_on_a_resonance_free_window_reaches_1e_3(subsonic45):
    """fit_near: the same pair fitted on the window about k = 0.3 that keeps 25 % from the cusp at
    0.406 is within 1e-3 of the exact coefficients over the whole window (measured 4.3e-4 with 3
    lags; docs/theory.md (C23) tabulates margin against error), and crosses no resonance."""
    fit = rs.fit_near(subsonic45, [40 * DEG], 0.3, axis=0.5)
    lo, hi = fit.k_range
    assert fit.info["window"] == (lo, hi) and hi == pytest.approx(0.75 * _k_res(1.0, 45.0, 0.5, 40 * DEG))
    k = np.linspace(lo, hi, 37)
    exact = subsonic45.coefficients(k, np.array([[40 * DEG], [-40 * DEG]]), axis=0.5)
    A_plus, A_minus = fit.approximate(k)
    err = max(np.abs(A_plus[0] - exact[0]).max(), np.abs(A_minus[0] - exact[1]).max())
    assert err <= 1e-3
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert rs.fit_resonance_check(subsonic45, fit) == ()


def test_tabulated_model_keeps_the_cusp_and_the_resonances(subsonic45):
    """TabulatedAero.from_model refines its k grid onto each resonance: near the 40 deg cusp the
    table interpolates the exact coefficients 10x better than the same table unrefined, and it answers
    acoustic_resonances as its source does (so that fits of the table are checked too)."""
    beta = np.array([30 * DEG, 40 * DEG])
    k = np.linspace(0.0, 1.0, 11)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rs.AcousticResonanceWarning)
        refined = rs.TabulatedAero.from_model(subsonic45, k, beta, axis=0.5, method="linear")
        plain = rs.TabulatedAero.from_model(subsonic45, k, beta, axis=0.5, refine_resonances=False)
        k_res = subsonic45.acoustic_resonances(40 * DEG, 1.0)[0]
        assert np.any(refined.k == k_res) and plain.k.size == 11
        probe = k_res * np.array([0.995, 0.999, 1.0005, 1.004])
        exact = subsonic45.coefficients(probe, 40 * DEG, axis=0.5)
    e_ref = np.abs(refined.coefficients(probe, 40 * DEG, axis=0.5) - exact).max()
    e_plain = np.abs(plain.coefficients(probe, 40 * DEG, axis=0.5) - exact).max()
    assert e_ref < 0.1 * e_plain
    assert np.array_equal(refined.acoustic_resonances(40 * DEG, 1.0), subsonic45.acoustic_resonances(40 * DEG, 1.0))
    user = rs.TabulatedAero(k, np.array([0.0, 1.0]), np.zeros((11, 2, 2, 2)))
    assert user.acoustic_resonances(0.5, 1.0).size == 0


def test_bad_input_names_the_parameter(subsonic45):
    with pytest.raises(ValueError, match="k_range"):
        rs.resonances_in_range(subsonic45, [0.5], (1.0, 0.5))
    with pytest.raises(TypeError, match="aero"):
        rs.resonances_in_range(object(), [0.5], (0.0, 1.0))
    with pytest.raises(ValueError, match="k must be"):
        rs.nearest_resonance(subsonic45, -1.0, 0.5)
    with pytest.raises(ValueError, match="ratio"):
        resonance_window(subsonic45, [0.5], 0.3, ratio=1.0)
    with pytest.raises(TypeError, match="modes"):
        subsonic45.acoustic_resonances(0.5, 1.0, modes="yes")
    with pytest.raises(TypeError, match="refine_resonances"):
        rs.TabulatedAero.from_model(subsonic45, [0.0, 0.5], [0.5, 1.0], refine_resonances=1)
