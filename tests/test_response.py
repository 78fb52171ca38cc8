"""Engine-order forced response and transient response: thesis Chapter 4, (4-3)-(4-15), Table 8,
Section 4.1 (Figures 16-22) and Section 4.2 (Figure 23)."""

import warnings

import control
import numpy as np
import pytest
from scipy.optimize import brentq

import rotor_ss as rs

from .shared import thesis_fit
from .data.thesis_tables import NU, SECTION_4_1, TABLE_2, TABLE_8_N9, table_11_arrays, transient_arrays
from .test_model import direct_response

FIT_11 = rs.TransientAero.from_table(**table_11_arrays(), axis=0.5)
FIT_2 = rs.TransientAero.from_table(**transient_arrays(TABLE_2))
TUNED = rs.Rotor(9, NU)
OMEGA = np.linspace(0.9, 1.1, 801)          # excitation frequency n Omega / omega_0 around resonance


@pytest.fixture(scope="module")
def lsq_fit():
    """Least-squares fit (one lag) of Whitehead's cascade, s/c = 1, stagger 45 deg, midchord, N = 9."""
    return thesis_fit(1)


def fit_2_at(n_blades):
    """Table 2 moved to midchord and interpolated to the angles of N blades (as Table 11 was made)."""
    return FIT_2.transfer_axis(0.5).interpolate(rs.interblade_phase_angles(n_blades))


def backward_damping(fit, u_bar, r=1, rotor=TUNED):
    """Eigenvalue damping -Re p / |p| of the backward traveling wave of nodal diameter r (Appendix C)."""
    lam = np.linalg.eigvals(rs.traveling_wave_matrices(rotor, fit, u_bar, r, direction=-1))
    p = lam[np.argmax(lam.imag)]
    return -p.real / abs(p)


def u_bar_of_backward_damping(fit, zeta=SECTION_4_1["zeta_eigenvalue"]):
    """The u_bar where the backward r = 1 mode's eigenvalue damping is zeta (Section 4.1: 0.0079)."""
    return brentq(lambda u: backward_damping(fit, u) - zeta, 0.5, 4.0, xtol=1e-12)


# ------------------------------------------------------------------- Table 8 and aliasing (4-12)
def test_table_8_engine_orders_for_nine_blades():
    """Table 8 (cited as "Table 9" in Section 4.1): N = 9, engine orders 0..31 and the modes they excite."""
    assert rs.engine_order_table(9, 31) == TABLE_8_N9


@pytest.mark.parametrize("n_blades", [2, 3, 4, 5, 6, 7, 8, 9, 10, 12, 24])
def test_aliasing_rule_4_12_for_any_n(n_blades):
    """(4-12): engine order n excites nodal diameter r whenever n - r or n + r is a multiple of N; the pattern
    keeps the engine order's (backward) sense when n - r is, and is reversed (forward) otherwise; r = 0 and,
    for even N, r = N/2 are standing."""
    N = n_blades
    for n in range(3 * N + 2):
        r, sign = rs.aliased_nodal_diameter(N, n)
        candidates = [rr for rr in range(N // 2 + 1) if (n - rr) % N == 0 or (n + rr) % N == 0]
        assert candidates == [r]
        if r == 0 or 2 * r == N:
            assert sign == 0
        else:
            assert sign == (1 if (n - r) % N == 0 else -1)


@pytest.mark.parametrize("n_blades, engine_order", [(9, 1), (9, 8), (9, 13), (8, 3), (8, 4), (8, 5), (8, 12),
                                                    (7, 9), (10, 5), (10, 0)])
def test_tuned_rotor_responds_in_the_aliased_mode_only_4_11(n_blades, engine_order):
    """(4-11), (4-12): in a tuned rotor P^T T picks one nodal diameter, so only that standing-wave pair
    responds, in the traveling wave beta = -2 pi n / N (backward; forward after aliasing). Even N included."""
    fit = FIT_11 if n_blades == 9 else fit_2_at(n_blades)
    fr = rs.engine_order_response(rs.Rotor(n_blades, NU), fit, 1.5, engine_order, [0.5, 0.97, 1.3])
    r, sign = rs.aliased_nodal_diameter(n_blades, engine_order)
    assert fr.nodal_diameter == r
    assert fr.direction == {1: "backward", -1: "forward", 0: "standing"}[sign]
    coords = np.array([int(c[c.index("[") + 1:-1]) for c in fr.coordinate_names])
    modal = fr.modal_amplitude
    assert np.all(modal[:, coords == r].max(axis=1) > 1e-3)
    np.testing.assert_allclose(modal[:, coords != r], 0.0, atol=1e-12 * modal.max())
    wave = np.abs(fr.traveling_wave_response)
    m = engine_order % n_blades
    expected = (-m) % n_blades                        # alpha_j ~ exp(-i j 2 pi n / N)
    others = np.delete(wave, expected, axis=1)
    np.testing.assert_allclose(others, 0.0, atol=1e-12 * wave.max())


# --------------------------------------------------------------- steady state, (4-8)-(4-14)
def test_engine_order_response_equals_direct_complex_solve():
    """The StateSpace frequency response with inputs {1, -i} f_bar (4-8), (4-9) equals the direct solve of the
    blade equations with the fit's harmonic coefficients, for a mistuned rotor and f_bar = f_cn + i f_sn."""
    rotor = rs.Rotor.one_blade_mistuned(9, NU, 1.05)
    f_bar = 0.3 - 0.7j
    w = np.array([0.8, 0.99, 1.02])
    fr = rs.engine_order_response(rotor, FIT_11, 2.0, 1, w, forcing=f_bar)
    T = rs.engine_order_matrix(9, 1)
    for i, gamma in enumerate(w):
        expected = direct_response(rotor, FIT_11, 2.0, gamma) @ (T @ np.array([1.0, -1j])) * f_bar
        np.testing.assert_allclose(fr.blade_response[i], expected, rtol=1e-9)
    np.testing.assert_allclose(fr.evaluate(w), fr.blade_response, rtol=1e-10)
    assert fr.blade_amplitude.shape == (3, 9) and fr.blade_phase.shape == (3, 9)
    assert isinstance(fr.frequency_response, control.FrequencyResponseData)


def test_physical_time_and_frequency_response_data():
    """With omega_0 (rad/s) the model runs in seconds: the response at omega_0 w equals the tau-model's at w.
    to_frd gives python-control FrequencyResponseData of the blade, modal and traveling-wave responses."""
    rotor = rs.Rotor.alternate_mistuned(9, NU, 1.05)
    w = np.array([0.95, 1.0, 1.02])
    tau = rs.engine_order_response(rotor, FIT_11, 2.0, 1, w)
    sec = rs.engine_order_response(rotor, FIT_11, 2.0, 1, 400.0 * w, omega_0=400.0)
    np.testing.assert_allclose(sec.blade_response, tau.blade_response, rtol=1e-7)
    frd = tau.to_frd()
    assert isinstance(frd, control.FrequencyResponseData) and frd.output_labels[3] == "alpha[3]"
    np.testing.assert_allclose(np.asarray(frd.complex)[:, 0, :].T, tau.blade_response)
    assert tau.to_frd("modal").output_labels[1] == "q_c[1]"
    assert tau.to_frd("traveling").noutputs == 9


def test_tuned_phase_is_a_backward_wave_of_minus_40_degrees():
    """Section 4.1: 'the phase between adjacent blades is -40 degrees' for n = 1 (backward wave), and far
    below resonance the blades move in phase with the forcing."""
    fr = rs.engine_order_response(TUNED, FIT_11, 2.0, 1, np.array([0.2, 0.95, 0.99, 1.05]))
    step = np.angle(fr.blade_response[:, 1:] / fr.blade_response[:, :-1], deg=True)
    np.testing.assert_allclose(step, -40.0, atol=1e-9)
    np.testing.assert_allclose(np.abs(fr.blade_amplitude - fr.blade_amplitude[:, :1]), 0.0, atol=1e-12)
    assert abs(fr.blade_phase_deg[0, 0]) < 2.0


@pytest.mark.parametrize("which", ["table_11", "least_squares"])
def test_half_power_damping_of_the_tuned_n1_case_4_15(which, lsq_fit):
    """Section 4.1, (4-15): tuned N = 9, stagger 45, s/c 1, midchord, nu 86.2, no structural damping, n = 1:
    at the u_bar where the backward r = 1 mode's eigenvalue damping is 0.0079, the half-power damping of the
    blade response is within 15 % of it (the thesis read 0.0086 off Figure 16)."""
    fit = FIT_11 if which == "table_11" else lsq_fit
    u = u_bar_of_backward_damping(fit)
    fr = rs.engine_order_response(TUNED, fit, u, 1, OMEGA)
    hp = fr.half_power_damping()
    mode = hp.forced_mode
    print(f"\n{which}: u_bar = {u:.4f}, half-power zeta = {hp.damping_ratio:.5f}, eigenvalue zeta = "
          f"{hp.eigenvalue_damping_ratio:.5f} (thesis {SECTION_4_1['zeta_half_power']} vs "
          f"{SECTION_4_1['zeta_eigenvalue']}), peak at omega = {hp.omega_peak:.5f}, amplitude "
          f"{hp.peak_amplitude:.4f}")
    assert mode.direction == "backward" and mode.nodal_diameter == 1
    assert mode.interblade_phase == pytest.approx(-2 * np.pi / 9)
    assert mode.damping_ratio == pytest.approx(SECTION_4_1["zeta_eigenvalue"], rel=1e-9)
    assert hp.ratio == pytest.approx(1.0, abs=0.15)
    assert SECTION_4_1["zeta_half_power"] / hp.damping_ratio == pytest.approx(1.0, abs=0.15)
    assert hp.omega_low < hp.omega_peak < hp.omega_high
    assert mode.natural_frequency == pytest.approx(hp.omega_peak, rel=1e-3)
    peaks = fr.peaks()
    assert peaks.omega.size == 1 and peaks.omega[0] == pytest.approx(hp.omega_peak)


@pytest.mark.parametrize("pattern", ["one_blade", "alternate"])
def test_mistuning_amplifies_the_largest_blade_response(pattern, lsq_fit):
    """Section 4.1, Figures 16, 18, 19: with 5 % mistuning (one blade; alternate blades) the largest blade
    response to the n = 1 engine order exceeds the tuned one; the forced mode's damping is lower
    (Figure 17). Same u_bar as the half-power test."""
    for name, fit in (("table_11", FIT_11), ("least_squares", lsq_fit)):
        u = u_bar_of_backward_damping(fit)
        rotor = (rs.Rotor.one_blade_mistuned(9, NU, 1.05) if pattern == "one_blade"
                 else rs.Rotor.alternate_mistuned(9, NU, 1.05))
        amp = rs.amplification_factor(rotor, fit, u, 1, OMEGA)
        mode = amp.mistuned.forced_mode()
        print(f"\n{pattern} 5 % ({name}): amplification factor = {amp.factor:.4f} (blade {amp.blade} at omega = "
              f"{amp.omega_peak:.4f}; tuned peak at {amp.tuned_omega_peak:.4f}); forced-mode zeta "
              f"{mode.damping_ratio:.5f}; peaks at {np.round(amp.mistuned.peaks().omega, 4)}")
        assert amp.factor > 1.0
        assert amp.factor == pytest.approx(amp.mistuned.amplification(amp.tuned))
        assert mode.damping_ratio < SECTION_4_1["zeta_eigenvalue"]
        assert amp.mistuned.peaks().omega.size >= 2
        # mistuning excites every standing-wave pair (Figures 20-22), the forced one most
        modal = amp.mistuned.modal_amplitude.max(axis=0)
        assert np.all(modal > 1e-4 * modal.max())
        names = amp.mistuned.coordinate_names
        assert names[int(np.argmax(modal))] in ("q_c[1]", "q_s[1]")


def test_tuned_twin_keeps_the_mean():
    """The tuned reference of a rotor mistuned through the inertias (3-24) is the thesis's nu = 86.2."""
    one = rs.Rotor.one_blade_mistuned(9, NU, 1.05)
    twin = rs.tuned_twin(one)
    assert twin.is_tuned
    assert twin.frequency_ratio[0] == pytest.approx(1.0)
    assert twin.inertia_ratio[0] == pytest.approx(NU, rel=1e-12)
    assert rs.tuned_twin(one, keep="inertia").inertia_ratio[0] == pytest.approx(np.mean(one.inertia_ratio))
    # bending-torsion blades mistuned through their masses keep their springs mu_j gamma_j^2 = 40: the twin has
    # that spring at the mean frequency
    g = np.array([1.06, 0.99, 0.98, 0.99, 0.99])
    bt = rs.Rotor.bending_torsion(5, 40.0, 0.5, 0.6).mistune(g)
    assert rs.tuned_twin(bt).mass_ratio[0] == pytest.approx(40.0 / np.mean(g) ** 2, rel=1e-12)
    assert rs.tuned_twin(bt).inertia_ratio[0] == pytest.approx(40.0 * 0.5**2 / np.mean(g) ** 2, rel=1e-12)


def test_transient_engine_order_start_up_reaches_the_steady_state():
    """control.forced_response of the engine-order inputs (4-6) from rest: after the start-up transient has
    decayed the blade amplitude is that of the frequency response (4-13), (4-14). (Switching the forcing on
    also rings the lightly damped forward r = 1 mode a little, through the negative-frequency content of the
    step; hence the long record.)"""
    w = 0.95
    t = np.linspace(0.0, 5000.0, 100001)
    fr = rs.engine_order_response(TUNED, FIT_11, 2.0, 1, [w], forcing=0.5j)
    sim = rs.blade_forced_response(TUNED, FIT_11, 2.0, t, rs.engine_order_signal(t, w, 0.5j), engine_order=1)
    last = t > t[-1] - 2 * np.pi / w
    steady = np.real(fr.blade_response[0][:, None] * np.exp(1j * w * t[last]))
    np.testing.assert_allclose(sim.outputs[:, last], steady, atol=2e-3 * fr.max_amplitude)


# ---------------------------------------------------------- Section 4.1 quasi-steady forcing
def test_quasi_steady_warning_for_n2_at_r_over_b_11():
    """(4-2): with R/b = 11 the n = 2 engine order warns, n = 1 does not."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        rs.engine_order_response(TUNED, FIT_11, 2.0, 1, [1.0], radius_over_semichord=SECTION_4_1["R_over_b"])
    with pytest.warns(rs.QuasiSteadyWarning):
        rs.engine_order_response(TUNED, FIT_11, 2.0, 2, [1.0], radius_over_semichord=SECTION_4_1["R_over_b"])
    with pytest.warns(rs.FitRangeWarning):
        rs.engine_order_response(TUNED, FIT_11, 0.5, 1, [1.0])          # k = 2 beyond the fit's 0..1


# -------------------------------------------------------------- Section 4.2 transient response
def test_impulse_on_blade_0_rings_down_through_aerodynamic_coupling_only():
    """Figure 23: a tuned rotor after an impulse on blade 0 (control.impulse_response). The disk is rigid, so
    the other blades move only through the airloads: without them blade 0 rings alone."""
    t = np.linspace(0.0, 600.0, 6001)
    res = rs.blade_impulse_response(TUNED, FIT_11, 1.99, blade=0, timepts=t)
    assert isinstance(res, control.TimeResponseData)
    assert res.outputs.shape == (9, t.size) and res.output_labels[0] == "alpha[0]"
    peak = np.abs(res.outputs).max(axis=1)
    assert np.all(peak[1:] > 1e-2 * peak[0])
    quiet = FIT_11.replace(**{name: np.zeros_like(getattr(FIT_11, name)) for name in
                              ("B2", "B1", "B0", "G", "B2_tilde", "B1_tilde", "B0_tilde", "G_tilde")})
    alone = rs.blade_impulse_response(TUNED, quiet, 1.99, blade=0, timepts=t)
    assert np.abs(alone.outputs[1:]).max() < 1e-14 * np.abs(alone.outputs[0]).max()
    np.testing.assert_allclose(alone.outputs[0], np.sin(t) / NU, atol=1e-12)
    # another blade: the response is the cyclic relabeling of blade 0's
    res3 = rs.blade_impulse_response(TUNED, FIT_11, 1.99, blade=3, timepts=t)
    np.testing.assert_allclose(res3.outputs, np.roll(res.outputs, 3, axis=0), atol=1e-12 * peak.max())


def test_envelope_decays_at_the_rate_of_the_least_damped_mode():
    """Figure 23 (lower half, the envelopes): the modal envelope is the magnitude of the analytic signal
    (its real part is the response), the Hilbert envelope of the samples agrees away from the record's ends,
    and late in the ring-down every blade's envelope decays at the rate of the least damped mode."""
    t = np.linspace(0.0, 600.0, 6001)
    res = rs.blade_impulse_response(TUNED, FIT_11, 1.99, timepts=t)
    np.testing.assert_allclose(np.real(res.analytic_signal()), res.outputs, atol=1e-12)
    mid = (t > 50) & (t < 550)
    env, hil = res.envelope[:, mid], res.hilbert_envelope[:, mid]
    assert np.max(np.abs(hil - env) / env.max(axis=1, keepdims=True)) < 0.02
    long = rs.blade_impulse_response(TUNED, FIT_11, 2.2, timepts=np.linspace(0.0, 20000.0, 20001))
    rate = long.least_damped_rate
    print(f"\nleast damped rate {rate:.6f}; envelope decay rates "
          f"{[round(long.decay_rate(output=j), 6) for j in range(9)]}")
    for j in range(9):
        assert long.decay_rate(output=j) == pytest.approx(rate, rel=0.02)


def test_response_above_flutter_warns():
    """Above the tuned flutter point (u_bar = 2.43 with Table 11) the model has a pole with Re p > 0: its
    harmonic response (4-13), (4-14) is no steady state, and engine_order_response says so (below it, it stays
    silent: see the quasi-steady test, which turns warnings into errors at u_bar = 2)."""
    with pytest.warns(RuntimeWarning, match="unstable"):
        fr = rs.engine_order_response(TUNED, FIT_11, 2.6, 1, [0.9, 1.0])
    assert fr.poles.real.max() > 0
    with pytest.warns(RuntimeWarning, match="unstable"):                # physical time: poles scale by omega_0
        rs.engine_order_response(TUNED, FIT_11, 2.6, 1, [90.0, 100.0], omega_0=100.0)


# ------------------------------------------------------------------------------- figures
def test_plot_returns_control_plot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fr = rs.engine_order_response(rs.Rotor.one_blade_mistuned(9, NU), FIT_11, 2.0, 1, np.linspace(0.9, 1.1, 51))
    cplt = fr.plot(outputs=[0, 1, 8])
    assert isinstance(cplt, control.ControlPlot)
    fr.plot(kind="modal")
    plt.close("all")


# ------------------------------------------------------------------------------- bad input
def test_bad_input_raises_clear_errors():
    with pytest.raises(TypeError, match="engine_order must be an integer"):
        rs.engine_order_response(TUNED, FIT_11, 2.0, 1.0, OMEGA)
    with pytest.raises(ValueError, match="engine_order must be an integer >= 0"):
        rs.engine_order_response(TUNED, FIT_11, 2.0, -1, OMEGA)
    with pytest.raises(ValueError, match="omega must be finite"):
        rs.engine_order_response(TUNED, FIT_11, 2.0, 1, [0.9, np.nan])
    with pytest.raises(ValueError, match="omega"):
        rs.engine_order_response(TUNED, FIT_11, 2.0, 1, [-1.0, 1.0])
    with pytest.raises(ValueError, match="forcing"):
        rs.engine_order_response(TUNED, FIT_11, 2.0, 1, OMEGA, forcing=0.0)
    with pytest.raises(ValueError, match="blade must be an integer <= 8"):
        rs.blade_impulse_response(TUNED, FIT_11, 2.0, blade=9)
    with pytest.raises(TypeError, match="blade must be an integer"):
        rs.blade_impulse_response(TUNED, FIT_11, 2.0, blade=0.5)
    with pytest.raises(ValueError, match="timepts"):
        rs.blade_impulse_response(TUNED, FIT_11, 2.0, timepts=[0.0, 2.0, 1.0])
    with pytest.raises(ValueError, match="half-power"):
        rs.engine_order_response(TUNED, FIT_11, 2.0, 1, np.linspace(0.98, 0.99, 5)).half_power_damping()
    with pytest.raises(ValueError, match="inputs must have shape"):
        rs.blade_forced_response(TUNED, FIT_11, 2.0, [0.0, 1.0], np.zeros((3, 2)))
    with pytest.raises(ValueError, match=r"omega_0 must be finite and > 0 \(reference frequency"):
        rs.engine_order_response(TUNED, FIT_11, 2.0, 1, OMEGA, omega_0=-100.0)
    with pytest.raises(TypeError, match="forcing must be a complex number"):
        rs.engine_order_response(TUNED, FIT_11, 2.0, 1, OMEGA, forcing="1+2j")
    fr = rs.engine_order_response(TUNED, FIT_11, 2.0, 1, np.linspace(0.9, 1.1, 41))
    with pytest.raises(ValueError, match="omega must have 0 dimension"):
        fr.forced_mode(omega=[0.95, 1.0])                      # one frequency, not the first of many
    with pytest.raises(ValueError, match="min_prominence must be a fraction"):
        fr.peaks(min_prominence=5.0)
    res = rs.blade_impulse_response(TUNED, FIT_11, 2.0, timepts=np.linspace(0.0, 50.0, 501))
    with pytest.raises(ValueError, match=r"window must be two fractions \(start, end\)"):
        res.decay_rate(window=(0.9, 0.1))
    with pytest.raises(ValueError, match="fewer than 2"):
        res.decay_rate(window=(0.5, 0.5001))
    with pytest.raises(ValueError, match="output must be one of the outputs alpha"):
        res.decay_rate(output="theta[0]")
    with pytest.raises(ValueError, match="output must be an integer <= 8"):
        res.decay_rate(output=9)
    quiet = FIT_11.replace(**{name: np.zeros_like(getattr(FIT_11, name)) for name in
                              ("B2", "B1", "B0", "G", "B2_tilde", "B1_tilde", "B0_tilde", "G_tilde")})
    overdamped = rs.blade_impulse_response(TUNED.replace(damping_ratio=2.0), quiet, 2.0,
                                           timepts=np.linspace(0.0, 5.0, 51))
    with pytest.raises(ValueError, match="no oscillatory poles"):
        overdamped.least_damped_rate
