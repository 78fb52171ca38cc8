"""Intentional mistuning (issue 15): the pattern search against alternate mistuning at equal strength (thesis
Section 3.3), the amplification it reports against the StateSpace path; the refined amplification bound for
non-uniform damping (Martel & Sanchez-Alvarez 2017; docs/theory.md (M1)-(M6)) beside Whitehead's, in the cases where
each is reached."""

import numpy as np
import pytest

import rotor_ss as rs
from rotor_ss.data.thesis_tables import NU, SECTION_3_3, table_11_arrays

FIT_11 = rs.TransientAero.from_table(**table_11_arrays(), axis=0.5)     # thesis Table 11, midchord
THESIS = rs.Rotor(9, NU)                                                # stagger 45, s/c 1, no damping
U_FORCED = 2.0                                                          # below flutter (2.43 with Table 11)
# the thesis's alternate 5 % (high / low = 1.05, mean 1, (3-25)): low blades 9 / 9.25 = 0.973, the peak deviation
ALT_STRENGTH = 1.0 - rs.alternate_frequencies(9, 1.05).min()


@pytest.fixture(scope="module")
def search():
    return rs.intentional_mistuning(THESIS, FIT_11, ALT_STRENGTH, u_bar_forced=U_FORCED, engine_orders=[1, 2],
                                    n_random=6, phases=2, max_sweeps=2)


def test_the_search_beats_alternate_mistuning_at_equal_strength(search):
    """Section 3.3: alternate 5 % raises the flutter speed by 61 % (thesis; within 3 points). The search holds that
    pattern (the thesis's frequencies exactly) and reports a best pattern at least as good; the alternate margin is
    checked against find_flutter of Rotor.alternate_mistuned, one rotor at a time (StateSpace path)."""
    alt = int(np.flatnonzero(search.family == "alternate")[0])
    np.testing.assert_allclose(search.frequency_ratios[alt], rs.alternate_frequencies(9, 1.05), rtol=1e-12)
    tuned = rs.find_flutter(THESIS, FIT_11, (0.0, 10.0))
    ref = rs.find_flutter(rs.Rotor.alternate_mistuned(9, NU, 1.05), FIT_11, (0.0, 10.0))
    assert search.tuned_u_bar == pytest.approx(tuned.u_bar, rel=1e-8)
    assert search.u_bar[alt] == pytest.approx(ref.u_bar, rel=1e-8)
    assert abs(search.margin[alt] - SECTION_3_3["alternate_N9"]["flutter_u_bar_change"]) <= 0.03
    best = search.best
    print("\n" + search.summary())
    assert best is not None and search.margin[best] >= search.margin[alt]
    assert search.family[best] == "refined" and search.margin[best] > search.margin[alt] + 1e-4
    assert np.abs(search.deviations).max() <= ALT_STRENGTH * (1 + 1e-12)
    np.testing.assert_allclose(search.frequency_ratios.mean(axis=1), 1.0, rtol=1e-12)     # omega_0 kept (3-23)


def test_every_reported_pattern_carries_its_amplification(search):
    """The amplification reported at each engine order is the StateSpace path's amplification_factor (one rotor,
    thesis (4-13), (4-14)) for the alternate and the best pattern, and the summary prints it for every row."""
    for i in (int(np.flatnonzero(search.family == "alternate")[0]), search.best):
        rotor = THESIS.mistune(search.frequency_ratios[i])
        for c, n in enumerate(search.engine_orders):
            sweep = rs.forced_response_sweep(THESIS, FIT_11, U_FORCED, n, search.frequency_ratios[i][None])
            ref = rs.amplification_factor(rotor, FIT_11, U_FORCED, n, sweep.omega)
            assert search.amplification_by_order[i, c] == pytest.approx(ref.factor, rel=1e-6)
    assert np.array_equal(search.amplification, search.amplification_by_order.max(axis=1))
    rows = search.summary().splitlines()[2:]
    assert len(rows) == len(search.front()) + (search.best not in search.front())
    for line, i in zip(rows, list(search.front()) + [search.best]):
        assert f"{search.amplification[i]:7.4f}" in line


def test_pareto_front_is_the_set_of_non_dominated_patterns(search):
    m, a = search.margin, search.amplification
    for i in range(m.size):
        dominated = np.any((m >= m[i]) & (a <= a[i]) & ((m > m[i]) | (a < a[i])))
        assert search.pareto[i] == (not dominated), i
    front = search.front()
    assert np.all(np.diff(a[front]) >= 0) and np.all(np.diff(m[front]) >= 0)


def test_a_cap_on_the_amplification_is_respected():
    """With a cap below alternate's amplification the best pattern stays within the cap."""
    res = rs.intentional_mistuning(THESIS, FIT_11, ALT_STRENGTH, u_bar_forced=U_FORCED, engine_orders=1,
                                   amplification_cap=1.4, families=("alternate", "harmonic"), phases=1, max_sweeps=2,
                                   patterns=[np.zeros(9)])
    alt = int(np.flatnonzero(res.family == "alternate")[0])
    assert res.amplification[alt] > 1.4 and not res.feasible[alt]
    assert res.best is not None and res.amplification[res.best] <= 1.4
    assert res.family[-0] == "alternate" and "user #0" in list(res.family)
    user = list(res.family).index("user #0")
    assert res.margin[user] == pytest.approx(0.0, abs=1e-9) and res.amplification[user] == pytest.approx(1.0, abs=1e-6)


def test_patterns_of_a_strength():
    dev, labels = rs.mistuning_patterns(9, 0.02, seed=1, n_random=5, phases=2)
    assert dev.shape == (1 + 4 * 2 + 5, 9) and labels[0] == "alternate" and labels[-1] == "random #4"
    np.testing.assert_allclose(np.abs(dev).max(axis=1), 0.02, rtol=1e-12)
    np.testing.assert_allclose(dev.mean(axis=1), 0.0, atol=1e-15)
    again, _ = rs.mistuning_patterns(9, 0.02, seed=1, n_random=5, phases=2)
    assert np.array_equal(dev, again)
    rms, _ = rs.mistuning_patterns(8, 0.01, families="harmonic", norm="rms")
    np.testing.assert_allclose(np.sqrt(np.mean(rms**2, axis=1)), 0.01, rtol=1e-12)


def test_bad_input_is_refused():
    kw = dict(u_bar_forced=U_FORCED, engine_orders=[1])
    with pytest.raises(ValueError, match="strength"):
        rs.intentional_mistuning(THESIS, FIT_11, 0.0, **kw)
    with pytest.raises(ValueError, match="strength"):
        rs.intentional_mistuning(THESIS, FIT_11, 1.5, **kw)
    with pytest.raises(TypeError, match="strength"):
        rs.intentional_mistuning(THESIS, FIT_11, True, **kw)
    with pytest.raises(ValueError, match="engine_orders"):
        rs.intentional_mistuning(THESIS, FIT_11, 0.02, u_bar_forced=U_FORCED, engine_orders=[])
    with pytest.raises(TypeError, match="engine_orders"):
        rs.intentional_mistuning(THESIS, FIT_11, 0.02, u_bar_forced=U_FORCED, engine_orders=[1.5])
    with pytest.raises(ValueError, match="not below the tuned flutter speed"):
        rs.intentional_mistuning(THESIS, FIT_11, 0.02, u_bar_forced=3.0, engine_orders=1, families="alternate")
    with pytest.raises(ValueError, match="patterns must have one column per blade"):
        rs.intentional_mistuning(THESIS, FIT_11, 0.02, patterns=np.zeros((2, 8)), **kw)
    with pytest.raises(ValueError, match="beyond the strength"):
        rs.intentional_mistuning(THESIS, FIT_11, 0.02, patterns=np.full((1, 9), 0.05), **kw)
    with pytest.raises(ValueError, match="needs aerodynamics"):
        rs.intentional_mistuning(THESIS, None, 0.02, **kw)
    with pytest.raises(ValueError, match="families"):
        rs.mistuning_patterns(9, 0.02, families=("alternating",))


def test_pareto_plot_is_a_control_plot(search):
    import matplotlib
    matplotlib.use("Agg")
    import control
    cplt = search.plot()
    assert isinstance(cplt, control.ControlPlot) and "Pareto front" in [t.get_text() for t in cplt.legend.get_texts()]
    matplotlib.pyplot.close("all")


# ----------------------------------------------------------------------------- the refined bound
def test_uniform_damping_gives_whiteheads_bound_and_the_worst_case_reaches_it():
    """Spring-coupled ring with the same damping in every wave (Whitehead's setting): the refined bound is exactly
    (1 + sqrt N)/2, the worst-case search comes close to it and never exceeds it."""
    ring = rs.coupled_blade_ring(9, coupling=0.01, damping_ratio=0.001)
    b = rs.martel_bound(ring, None, 0.0, 4)
    assert b.regime == "uniform"
    assert b.bound == pytest.approx(rs.whitehead_bound(9), rel=1e-9)
    np.testing.assert_allclose(b.ratio, 1.0, rtol=1e-6)
    wc = rs.worst_case_mistuning(ring, None, 0.0, 4, max_deviation=0.01, n_starts=2, n_screen=64, seed=0)
    assert 0.8 * b.bound < wc.amplification <= b.bound
    # the frequency-by-frequency version carries only the frequency factor omega_m / omega of viscous damping
    assert b.bound <= b.band_bound < 1.02 * b.bound


def test_aerodynamic_damping_lifts_the_bound_and_the_thesis_rotor_exceeds_whitehead_within_it():
    """The thesis rotor forced in the backward 1-ND wave at u_bar = 2 (Section 4.1): the forward waves near flutter
    dissipate ten times less than the forced one, the refined bound rises above Whitehead's, the worst case
    exceeds Whitehead's bound (by about 10 %) and stays within the refined one."""
    b = rs.martel_bound(THESIS, FIT_11, U_FORCED, 1, max_deviation=0.01)
    assert b.regime == "non-uniform" and b.forced_wave == 8
    assert b.bound > 1.4 * b.whitehead
    wc = rs.worst_case_mistuning(THESIS, FIT_11, U_FORCED, 1, max_deviation=0.01, n_starts=2, n_screen=64)
    print(f"\n{b.description}; worst case +-1 %: {wc.amplification:.3f} = {wc.amplification / b.whitehead:.3f} of "
          f"Whitehead's, {wc.amplification / b.bound:.3f} of the refined bound")
    assert 1.05 * b.whitehead < wc.amplification <= b.bound
    assert wc.amplification / b.bound > 0.65


def test_a_least_damped_forced_wave_keeps_the_amplification_below_whitehead():
    """Forced in the least-dissipative wave (engine order 8 forces beta = 40 deg, the forward 1-ND wave near
    flutter): the refined bound lies below Whitehead's and the worst case below it."""
    b = rs.martel_bound(THESIS, FIT_11, U_FORCED, 8, max_deviation=0.01)
    assert b.regime == "forced least damped" and b.bound < b.whitehead
    wc = rs.worst_case_mistuning(THESIS, FIT_11, U_FORCED, 8, max_deviation=0.01, n_starts=2, n_screen=64)
    assert wc.amplification <= b.bound


def test_the_dissipations_are_the_decay_rates_of_the_tuned_waves():
    """Two routes to the damping of each wave: the dissipation Im z_k of the tuned forced response (M1) and the
    decay rate of the tuned eigenvalues (damping_regime): for light damping d_k = 2 nu omega sigma_k, so the
    ratios d_m / d_k agree with sigma_m / sigma_k to the size of the damping (1 %)."""
    b = rs.martel_bound(THESIS, FIT_11, U_FORCED, 1)
    reg = rs.damping_regime(THESIS, FIT_11, U_FORCED, 1)
    sigma = reg.decay_rate
    np.testing.assert_allclose(b.ratio, sigma[8] / sigma, rtol=0.03)
    np.testing.assert_allclose(b.dissipation, 2 * NU * b.frequency * sigma, rtol=0.03)


def test_the_energy_argument_holds_frequency_by_frequency():
    """max_j |alpha_j(omega)| <= B(omega) at every frequency for random mistuned rotors (M6): the inequality the bound
    is made of, checked on the batched forced response."""
    b = rs.martel_bound(THESIS, FIT_11, U_FORCED, 1, max_deviation=0.02)
    g = rs.mistuning_samples(9, 0.01, 24, seed=5)
    H = np.abs(rs.batched_frequency_response(THESIS, FIT_11, U_FORCED, 1, g, b.omega))
    assert np.all(H.max(axis=2) <= b.band_amplitude * (1 + 1e-9))
    assert (H.max(axis=(1, 2)) / b.tuned_peak).max() > 1.2                   # the samples do amplify


def test_bound_bad_input():
    with pytest.raises(ValueError, match="torsion blades only"):
        rs.martel_bound(rs.Rotor.bending_torsion(9, 300.0, 0.5, 0.4), FIT_11, U_FORCED, 1)
    with pytest.raises(ValueError, match="max_deviation"):
        rs.martel_bound(rs.Rotor(9, NU, damping_ratio=0.01), FIT_11, U_FORCED, 1)
    with pytest.raises(TypeError, match="engine_order"):
        rs.martel_bound(THESIS, FIT_11, U_FORCED, 1.0)
    with pytest.raises(ValueError, match="max_deviation"):
        rs.martel_bound(THESIS, FIT_11, U_FORCED, 1, max_deviation=2.0)
    b = rs.martel_bound(rs.Rotor(9, NU, damping_ratio=0.01), FIT_11, U_FORCED, 1, max_deviation=0.01)
    assert b.bound >= 1.0
