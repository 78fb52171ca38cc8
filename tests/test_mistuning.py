"""Mistuning at scale (issue 8): batched kernels against the StateSpace path, Whitehead's bound in its
two regimes, the thesis rotor's forced response (Section 4.1), Monte Carlo statistics that do not depend
on the executor or the chunking."""

import concurrent.futures as cf

import control
import numpy as np
import pytest

import rotor_ss as rs

from .data.thesis_tables import NU, SECTION_4_1, table_11_arrays

FIT_11 = rs.TransientAero.from_table(**table_11_arrays(), axis=0.5)     # thesis Table 11, midchord
THESIS = rs.Rotor(9, NU)                                                # stagger 45, s/c 1, no damping
U_FORCED = 2.0          # backward r = 1 wave damping ~0.008 here (Section 4.1: 0.0079 / 0.0086), below flutter


def ring(kappa=0.01, zeta=0.001):
    return rs.coupled_blade_ring(9, coupling=kappa, damping_ratio=zeta)


def statespace_response(sys, omega):
    """Engine-order response 'eo_cos' - i 'eo_sin' (4-9) of a StateSpace model, (n_w, N)."""
    fr = control.frequency_response(sys, omega).complex           # (outputs, inputs, n_w)
    i_cos, i_sin = sys.input_labels.index("eo_cos"), sys.input_labels.index("eo_sin")
    out = [i for i, name in enumerate(sys.output_labels) if name.startswith("alpha[")]
    return (fr[out, i_cos] - 1j * fr[out, i_sin]).T


# ------------------------------------------------------------ batched kernels
def test_batched_forced_response_equals_the_statespace_path():
    """(4-13)-(4-14) from each rotor's eigendecomposition = control.frequency_response of cascade_ss, 1e-9."""
    g = rs.mistuning_samples(9, 0.02, 4, seed=3)
    omega = np.linspace(0.95, 1.02, 60)
    H = rs.batched_frequency_response(THESIS, FIT_11, U_FORCED, 1, g, omega)
    assert H.shape == (4, 60, 9)
    model = rs.MistuningModel(THESIS, FIT_11)
    for i in range(4):
        sys = rs.cascade_ss(THESIS.mistune(g[i]), FIT_11, U_FORCED, engine_order=1)
        ref = statespace_response(sys, omega)
        assert np.max(np.abs(H[i] - ref) / np.abs(ref)) < 1e-9
        # and a direct complex solve of the second-order equations (3-27), (3-28)
        direct = model.direct_response(g[i:i + 1], U_FORCED, 1, omega[17])
        np.testing.assert_allclose(direct[0], H[i, 17], rtol=1e-9)


def test_same_numbers_as_engine_order_response_and_amplification_factor():
    """The batched kernel and sweep give the numbers of rotor_ss.response (StateSpace path, one rotor at a time)."""
    rotor = rs.Rotor.one_blade_mistuned(9, NU, 1.05)
    omega = np.linspace(0.95, 1.02, 40)
    fr = rs.engine_order_response(rotor, FIT_11, U_FORCED, 1, omega)
    H = rs.batched_frequency_response(THESIS, FIT_11, U_FORCED, 1, rotor.frequency_ratio[None], omega)
    np.testing.assert_allclose(np.abs(H[0]), fr.blade_amplitude, rtol=1e-9)
    g = np.vstack([rotor.frequency_ratio, rs.mistuning_samples(9, 0.01, 2, seed=4)])
    sweep = rs.forced_response_sweep(THESIS, FIT_11, U_FORCED, 1, g)
    for i in range(3):
        ref = rs.amplification_factor(THESIS.mistune(g[i]), FIT_11, U_FORCED, 1, sweep.omega)
        assert sweep.amplification[i] == pytest.approx(ref.factor, rel=1e-9)
        assert sweep.peak_blade[i] == ref.blade


def test_model_state_space_is_cascade_ss_of_the_member():
    model = rs.MistuningModel(THESIS, FIT_11)
    g = rs.mistuning_samples(9, 0.03, 1, seed=0)[0]
    mine = model.state_space(g, 1.5, engine_order=2)
    ref = rs.cascade_ss(model.member(g), FIT_11, 1.5, engine_order=2)
    for name in "ABCD":
        np.testing.assert_allclose(getattr(mine, name), getattr(ref, name), atol=1e-13)
    assert mine.input_labels == ref.input_labels and mine.output_labels == ref.output_labels
    A = model.state_matrices(np.vstack([g, g]), [1.0, 1.5])
    assert A.shape == (2, 2) + mine.A.shape
    np.testing.assert_allclose(A[1, 1], ref.A, atol=1e-13)


def test_bending_torsion_members_equal_their_rotors():
    """Per-blade blocks of mistuned bending-torsion rotors (vectorized Rotor.mistune) = structure_of."""
    rotor = rs.Rotor.bending_torsion(5, 40.0, 0.5, 0.6, static_unbalance=0.1, damping_ratio=0.01)
    fit = rs.TransientAero.from_table(rs.interblade_phase_angles(5), B2=np.zeros((3, 2, 2)),
                                      B1=np.zeros((3, 2, 2)), B0=np.zeros((3, 2, 2)))
    model = rs.MistuningModel(rotor, fit)
    g = rs.mistuning_samples(5, 0.05, 3, seed=1)
    mine = model.structure(g)
    ref = model.matrices.structure_of([rotor.mistune(x) for x in g])
    for a, b in zip(mine, ref):
        np.testing.assert_allclose(a, b, atol=1e-12)


@pytest.mark.parametrize("n_blades", [1, 2, 3, 9])
def test_coupled_ring_modes(n_blades):
    """Tuned ring: gamma_r^2 = 1 + 2 kappa (1 - cos beta_r), every mode decays at zeta (uniform damping); N = 2
    has a spring on either side of each blade, N = 1 none."""
    kappa, zeta = 0.05, 0.002
    model = rs.coupled_blade_ring(n_blades, coupling=kappa, damping_ratio=zeta)
    lam = model.eigenvalues(np.ones((1, n_blades)), 0.0)[0]
    beta = 2 * np.pi * np.arange(n_blades) / n_blades
    expected = -zeta + 1j * np.sqrt(1 + 2 * kappa * (1 - np.cos(beta)) - zeta**2)
    up = lam[lam.imag > 0]
    np.testing.assert_allclose(up[np.argsort(up.imag)], expected[np.argsort(expected.imag)], atol=1e-12)
    regime = rs.damping_regime(model, None, 0.0, 2)
    assert regime.regime == "uniform" and regime.spread == pytest.approx(1.0)


def test_flutter_sweep_equals_find_flutter():
    """Batched scan + vectorized Illinois refinement = find_flutter (bracketing + brentq) per rotor."""
    g = np.vstack([rs.mistuning_samples(9, 0.02, 3, seed=5), rs.Rotor.one_blade_mistuned(9, NU).frequency_ratio,
                   rs.Rotor.alternate_mistuned(9, NU).frequency_ratio])
    sweep = rs.flutter_sweep(THESIS, FIT_11, g, (0.5, 10.0), chunk_size=2)
    for i in range(g.shape[0]):
        ref = rs.find_flutter(THESIS.mistune(g[i]), FIT_11, (0.5, 10.0))
        assert sweep.kind[i] == ref.kind
        assert abs(sweep.u_bar[i] - ref.u_bar) < 1e-9
        assert abs(sweep.eigenvalue[i] - ref.eigenvalue) < 1e-7
    assert sweep.tuned_u_bar == pytest.approx(rs.find_flutter(THESIS, FIT_11, (0.5, 10.0)).u_bar, abs=1e-9)
    # Section 3.3: one blade 5 % up raises the flutter speed 19 %, alternate mistuning 61 % (Table 11 fit)
    assert sweep.relative[3] > 1.1 and sweep.relative[4] > 1.3


def test_flutter_sweep_is_not_fooled_by_neutral_modes():
    """Bending-torsion blades without static unbalance under the torsion-only Table 11: the bending modes keep
    Re p = 0 up to round-off at every u_bar (as in find_flutter's regression test); the batched sweep, which
    brackets max Re p - 1e-12, finds the torsion rotor's flutter points for every member."""
    bt = rs.Rotor.bending_torsion(9, mass_ratio=NU / 0.25, radius_of_gyration=0.5, bending_frequency_ratio=0.4)
    g = np.vstack([np.ones(9), rs.mistuning_samples(9, 0.02, 3, seed=1)])
    mixed = rs.flutter_sweep(bt, FIT_11, g, (0.5, 10.0))
    torsion = rs.flutter_sweep(THESIS, FIT_11, g, (0.5, 10.0))
    assert list(mixed.kind) == ["flutter"] * 4
    np.testing.assert_allclose(mixed.u_bar, torsion.u_bar, rtol=0, atol=1e-9)


# ------------------------------------------------------------ Whitehead's bound
def test_whitehead_bound_holds_with_uniform_damping():
    """Spring-coupled ring, the same damping in every mode (N = 9, zeta = 0.001): neither random samples nor
    the worst-case search exceed (1 + sqrt N)/2, and the search comes close to it."""
    model = ring()
    bound = rs.whitehead_bound(9)
    assert bound == 2.0
    mc = rs.monte_carlo_forced_response(model, None, 0.0, 4, std=0.01, n_samples=300, seed=11)
    assert mc.regime.regime == "uniform"
    assert np.all(mc.values <= bound) and mc.statistics.mean > 1.0
    wc = rs.worst_case_mistuning(model, None, 0.0, 4, max_deviation=0.01, n_starts=3, n_screen=128, seed=0)
    print(f"\nuniform damping, N = 9, zeta = 0.001, kappa = 0.01, +-1 %: Monte Carlo max "
          f"{mc.values.max():.3f} ({mc.fraction_of_bound:.3f} of the bound), worst case {wc.amplification:.4f} "
          f"= {wc.fraction_of_bound:.3f} of Whitehead's bound {bound}")
    assert wc.amplification <= bound
    assert wc.fraction_of_bound > 0.8
    assert np.all(np.abs(wc.deviation) <= 0.01 + 1e-12)
    # the energy argument behind the bound, frequency by frequency: max_j |alpha_j| <= (1 + sqrt N)/2 / (w c)
    omega = mc.sweep.omega
    H = np.abs(model.frequency_response(np.vstack([mc.frequency_ratios[:20], wc.frequency_ratios]), 0.0, 4, omega))
    c = 2 * 0.001                                    # dashpot 2 zeta nu with nu = 1; force modulus 1
    assert np.all(H.max(axis=2) <= bound / (omega * c) * (1 + 1e-9))


def test_thesis_rotor_backward_wave_forced_response_worsens():
    """Section 4.1, Figures 16-19: the nine-blade rotor forced in the backward n = 1 wave; mistuning (one blade
    5 % high, alternate 5 %, random) raises the largest blade response above the tuned one. Aerodynamic
    damping differs between the waves (forward r = 1 near flutter), so this rotor is in the non-uniform
    regime and the worst case exceeds Whitehead's bound (Martel & Sanchez-Alvarez 2017)."""
    regime = rs.damping_regime(THESIS, FIT_11, U_FORCED, 1)
    assert regime.forced_wave == 8                                     # beta = -40 deg, backward
    assert SECTION_4_1["zeta_eigenvalue"] - 0.0005 < regime.damping_ratio[8] < SECTION_4_1["zeta_half_power"]
    assert regime.regime == "non-uniform" and regime.spread > 5
    patterns = np.vstack([rs.Rotor.one_blade_mistuned(9, NU).frequency_ratio,
                          rs.Rotor.alternate_mistuned(9, NU).frequency_ratio])
    sweep = rs.forced_response_sweep(THESIS, FIT_11, U_FORCED, 1, patterns)
    assert np.all(sweep.amplification > 1.0)
    mc = rs.monte_carlo_forced_response(THESIS, FIT_11, U_FORCED, 1, std=0.01, n_samples=100, seed=4)
    assert np.all(mc.values > 1.0)
    wc = rs.worst_case_mistuning(THESIS, FIT_11, U_FORCED, 1, max_deviation=0.01, n_starts=2, n_screen=64)
    print(f"\nthesis rotor, u_bar = {U_FORCED}, backward n = 1: one blade {sweep.amplification[0]:.3f}, alternate "
          f"{sweep.amplification[1]:.3f}, random 1 % {mc.statistics}; worst case +-1 % {wc.amplification:.3f} "
          f"= {wc.fraction_of_bound:.3f} of the bound; {regime.description}")
    assert wc.amplification > rs.whitehead_bound(9)
    assert wc.amplification < regime.energy_bound


# ------------------------------------------------------------ Monte Carlo, executors
def test_samples_are_seeded_and_do_not_depend_on_their_number():
    a = rs.mistuning_samples(9, 0.02, 50, seed=7)
    b = rs.mistuning_samples(9, 0.02, 80, seed=7)
    np.testing.assert_array_equal(a, b[:50])
    np.testing.assert_allclose(a.mean(axis=1), 1.0, rtol=1e-14)
    u = rs.mistuning_samples(9, 0.02, 4000, seed=1, distribution="uniform", keep_mean=False)
    assert np.abs(u - 1).max() <= np.sqrt(3) * 0.02 and abs(u.std() - 0.02) < 1e-3
    with pytest.raises(ValueError, match="distribution"):
        rs.mistuning_samples(9, 0.02, 4, distribution="lognormal")


def test_chunking_and_a_process_pool_give_the_same_statistics():
    kwargs = dict(std=0.01, n_samples=24, seed=42)
    local = rs.monte_carlo_forced_response(THESIS, FIT_11, U_FORCED, 1, chunk_size=32, **kwargs)
    chunked = rs.monte_carlo_forced_response(THESIS, FIT_11, U_FORCED, 1, chunk_size=5, **kwargs)
    with cf.ProcessPoolExecutor(max_workers=2) as pool:
        pooled = rs.monte_carlo_forced_response(THESIS, FIT_11, U_FORCED, 1, chunk_size=7, executor=pool, **kwargs)
        flutter_pool = rs.monte_carlo_flutter(THESIS, FIT_11, u_bar_range=(0.5, 10.0), chunk_size=5, executor=pool,
                                              **kwargs)
    flutter_local = rs.monte_carlo_flutter(THESIS, FIT_11, u_bar_range=(0.5, 10.0), **kwargs)
    for other in (chunked, pooled):
        np.testing.assert_allclose(other.values, local.values, rtol=1e-12)
        assert other.statistics.mean == pytest.approx(local.statistics.mean, rel=1e-12)
        assert other.statistics.percentiles == pytest.approx(local.statistics.percentiles, rel=1e-12)
    # flutter points agree to the root finder's tolerance (xtol 1e-10): the last bits of an eigenvalue depend
    # on where its matrix sits in memory (BLAS kernels), and that can steer the bracketing iterations
    np.testing.assert_allclose(flutter_pool.values, flutter_local.values, rtol=0, atol=1e-9)
    assert flutter_local.statistics.mean > flutter_local.tuned            # mistuning raises flutter (Section 3.3)


def test_dask_distributed_through_the_executor_interface():
    distributed = pytest.importorskip("distributed", reason="dask.distributed is not installed "
                                                            "(pip install 'rotor_ss[distributed]')")
    kwargs = dict(std=0.01, n_samples=12, seed=3, chunk_size=4)
    local = rs.monte_carlo_forced_response(THESIS, FIT_11, U_FORCED, 1, **kwargs)
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False, dashboard_address=None) \
            as cluster, distributed.Client(cluster) as client:
        remote = rs.monte_carlo_forced_response(THESIS, FIT_11, U_FORCED, 1, executor=client.get_executor(),
                                                **kwargs)
    np.testing.assert_allclose(remote.values, local.values, rtol=1e-12)


def test_progress_callback_and_histogram():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    seen = []
    mc = rs.monte_carlo_forced_response(ring(), None, 0.0, 4, std=0.01, n_samples=10, seed=0, chunk_size=4,
                                        progress=lambda done, total: seen.append((done, total)))
    assert seen == [(4, 10), (8, 10), (10, 10)]
    cplt = mc.plot()                                          # a control.ControlPlot, drawn by rotor_ss.plot
    ax = cplt.axes[0, 0]
    assert isinstance(cplt, control.ControlPlot)
    assert ax.get_xlabel().startswith("amplification") and len(ax.lines) == 3
    plt.close(cplt.figure)
    mcf = rs.monte_carlo_flutter(THESIS, FIT_11, std=0.01, n_samples=4, seed=0, u_bar_range=(0.5, 10.0),
                                 progress=False)
    cplt = mcf.plot()
    assert cplt.axes[0, 0].get_xlabel().startswith("flutter reduced velocity")
    plt.close(cplt.figure)
    assert "mean" in str(mc.statistics) and mc.statistics.n == 10


def test_validation():
    model = rs.MistuningModel(THESIS, FIT_11)
    with pytest.raises(ValueError, match="one column per blade"):
        model.state_matrices(np.ones((2, 8)), 1.0)
    with pytest.raises(ValueError, match="tuned"):
        rs.MistuningModel(rs.Rotor.one_blade_mistuned(9, NU), FIT_11)
    with pytest.raises(TypeError, match="Executor"):
        rs.monte_carlo_forced_response(THESIS, FIT_11, U_FORCED, 1, 0.01, n_samples=2, executor=object())
    with pytest.raises(ValueError, match="max_deviation"):
        rs.worst_case_mistuning(THESIS, FIT_11, U_FORCED, 1, max_deviation=0.0)
    with pytest.raises(ValueError, match=r"omega must be one frequency or one per member, shape \(2,\)"):
        model.direct_response(np.ones((2, 9)), 1.0, 1, [0.9, 1.0, 1.1])
    with pytest.raises(ValueError, match="u_bar must be finite"):
        model.direct_response(np.ones((2, 9)), -1.0, 1, 1.0)
    with pytest.raises(ValueError, match="rtol must be finite and >= 0"):
        rs.damping_regime(THESIS, FIT_11, U_FORCED, 1, rtol=-0.1)


def test_unstable_members_are_flagged():
    """Above the tuned flutter point (u_bar = 2.43) the harmonic response is no steady state: warn and flag."""
    g = np.vstack([np.ones(9), rs.Rotor.alternate_mistuned(9, NU).frequency_ratio])
    with pytest.warns(RuntimeWarning, match="unstable"):
        sweep = rs.forced_response_sweep(THESIS, FIT_11, 2.6, 1, g)
    assert sweep.unstable.tolist() == [True, False]           # alternate mistuning stabilizes (Section 3.3)
