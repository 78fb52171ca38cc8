"""Issue 14 (library part): every bad, extreme or mistaken input ends in a correct answer, a clear error naming
the parameter (its value and what is allowed) or a warning. One test per class of problem, named after it."""

import pathlib
import sys
import sysconfig
import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import rotor_ss as rs
from rotor_ss._validate import WorkLimitError

from . import background
from .data.thesis_tables import NU, table_11_arrays

FIT_11 = rs.TransientAero.from_table(**table_11_arrays(), axis=0.5)
TUNED = rs.Rotor(9, NU, elastic_axis=0.5)


def test_booleans_are_refused_where_a_number_is_meant():
    """True == 1 to numpy: every numeric parameter refuses bool and numpy.bool_ (TypeError naming it)."""
    cases = [
        ("n_blades", lambda: rs.Rotor(True, NU)),
        ("inertia_ratio", lambda: rs.Rotor(9, True)),
        ("inertia_ratio", lambda: rs.Rotor(9, [NU] * 8 + [True])),
        ("frequency_ratio", lambda: rs.Rotor(9, NU, np.bool_(True))),
        ("u_bar", lambda: rs.cascade_ss(TUNED, FIT_11, True)),
        ("u_bar_range", lambda: rs.find_flutter(TUNED, FIT_11, (0.0, True))),
        ("max_order", lambda: rs.engine_order_table(9, True)),
        ("std", lambda: rs.random_frequencies(9, True)),
        ("forcing", lambda: rs.engine_order_response(TUNED, FIT_11, 2.0, 1, [0.9, 1.0], forcing=True)),
        ("engine_order", lambda: rs.engine_order_response(TUNED, FIT_11, 2.0, True, [0.9, 1.0])),
        ("beta", lambda: rs.signed_beta(True)),
    ]
    for name, call in cases:
        with pytest.raises(TypeError, match=name):
            call()


def test_extreme_values_end_in_a_named_error_not_inf_or_nan():
    """1e300 / 1e-300 where a speed, a frequency or a ratio is meant: the allowed range, not overflow or
    an 'unstable' from round-off."""
    cases = [
        (r"u_bar must be finite, >= 0 and <= 1e\+06", lambda: rs.cascade_ss(TUNED, FIT_11, 1e300)),
        (r"u_bar_range .* 1e-06 <= u_max", lambda: rs.find_flutter(TUNED, FIT_11, (0.0, 1e-300))),
        (r"k must be <= 1e\+150", lambda: rs.IsolatedAirfoil().coefficients(1e300)),
        ("omega_0 must be", lambda: rs.cascade_ss(TUNED, FIT_11, 2.0, omega_0=1e300)),
        (r"inertia_ratio must be finite and within 1e-12\.\.1e\+12", lambda: rs.Rotor(9, 1e300)),
        (r"inertia_ratio must be finite and within", lambda: rs.Rotor(9, 1e-300)),
        ("damping_ratio must be finite and within 0..10", lambda: rs.Rotor(9, NU, damping_ratio=1e300)),
        ("ratio must be finite and within", lambda: rs.one_blade_frequencies(9, 1e300)),
    ]
    for pattern, call in cases:
        with pytest.raises(ValueError, match=pattern):
            call()


def test_work_beyond_the_limits_is_refused_before_any_work():
    """Huge tables, blade counts, grids and sample counts: WorkLimitError (a ValueError) with the estimate and
    the way out, decided before any work; rs.work_limits raises the limits."""
    with pytest.raises(WorkLimitError, match=r"engine_order_table\(9, 1000000000000\).*GB of memory"):
        rs.engine_order_table(9, 10**12)
    with pytest.raises(WorkLimitError, match="blade-row model of 100000 blades.*per wave"):
        rs.find_flutter(rs.Rotor(100000, NU), FIT_11)
    with pytest.raises(WorkLimitError, match="1000000 blades"):
        rs.cascade_ss(rs.Rotor(10**6, NU), FIT_11, 2.0)
    with pytest.raises(WorkLimitError, match="a rotor of 100000000000 blades"):
        rs.Rotor(10**11, NU)
    with pytest.raises(ValueError, match="Glauert modes"):
        rs.frequency_domain_flutter(TUNED, rs.WhiteheadCascade(1.0, 45.0), k=np.geomspace(0.02, 1e300, 20))
    with pytest.raises(WorkLimitError, match="k holds 200000 reduced frequencies"):
        rs.frequency_domain_flutter(TUNED, rs.IsolatedAirfoil(), k=np.linspace(0.01, 2.0, 200_000))
    with pytest.raises(ValueError, match=r"n_scan must be an integer <= 100000"):
        rs.find_flutter(TUNED, FIT_11, n_scan=10**9)
    # the limits are the user's: a small one refuses a moderate frequency or time grid, and lifting it allows it
    w, t = np.linspace(0.9, 1.1, 2000), np.linspace(0.0, 50.0, 2000)
    with rs.work_limits(memory_gb=1e-3):
        with pytest.raises(WorkLimitError, match="engine_order_response at 2000 points.*fewer frequencies"):
            rs.engine_order_response(TUNED, FIT_11, 2.0, 1, w)
        with pytest.raises(WorkLimitError, match="blade_impulse_response at 2000 points.*fewer times"):
            rs.blade_impulse_response(TUNED, FIT_11, 2.0, timepts=t)
    assert rs.engine_order_response(TUNED, FIT_11, 2.0, 1, w).omega.size == 2000


def test_unsorted_frequencies_are_refused_naming_omega():
    """A reversed or shuffled grid gave a wrong .peak() (peaks and half-power points are read between
    neighbours): refused naming omega; the sorted grid answers (and evaluate() takes any order)."""
    w = np.linspace(0.9, 1.1, 81)
    for bad in (w[::-1], np.random.default_rng(1).permutation(w), np.r_[w[:5], w[4:]]):
        with pytest.raises(ValueError, match="omega must be a strictly increasing frequency grid"):
            rs.engine_order_response(TUNED, FIT_11, 2.0, 1, bad)
    fr = rs.engine_order_response(TUNED, FIT_11, 2.0, 1, w)
    peak = fr.peak()
    direct = fr.evaluate(w[::-1])
    assert np.allclose(np.abs(direct.blade_response if hasattr(direct, "blade_response") else direct)[::-1].max(),
                       fr.blade_amplitude.max(), rtol=1e-12)
    assert w[0] < peak[0] < w[-1]


@pytest.fixture(scope="module")
def unstaggered():
    """The unstaggered cascade (s/c = 1, midchord) and its least-squares fit on a four-blade rotor."""
    cascade = rs.WhiteheadCascade(1.0, 0.0)
    rotor = rs.Rotor(4, NU, elastic_axis=0.5)
    return cascade, rotor, rs.fit_transient(cascade, rs.interblade_phase_angles(4), axis=0.5)


def test_divergence_is_found_by_every_route_at_stagger_0(unstaggered):
    """`rotor-ss flutter --stagger 0 --exact` printed a divergence (StateSpace) and 'stable' (exact): the exact
    routes now solve the static problem (docs/theory.md (D1)) and agree with the StateSpace route's real
    eigenvalue to the fit's accuracy; the independent oracle is the per-wave static formula
    u_D^2 = nu / (2 A(0+, beta)) of the torsion-only blade, lowest at beta = pi."""
    cascade, rotor, fit = unstaggered
    ss = rs.find_flutter(rotor, fit, (0.0, 12.0))
    exact = rs.frequency_domain_flutter(rotor, cascade, (0.0, 12.0))
    waves = rs.traveling_wave_flutter(rotor, cascade, u_bar_range=(0.0, 12.0))
    A0 = cascade.coefficients(0.0, np.pi, axis=0.5)[1, 1]
    oracle = np.sqrt(NU / (2.0 * A0.real))
    for result in (ss, exact, waves.critical):
        assert result.kind == "divergence" and result.frequency == 0.0
        assert result.nodal_diameter == 2 and result.direction == "standing"
    assert exact.u_bar == pytest.approx(oracle, rel=1e-9) and waves.critical.u_bar == pytest.approx(oracle, rel=1e-9)
    assert ss.u_bar == pytest.approx(oracle, rel=1e-4)               # the fit's accuracy at k -> 0


def test_unit_mistakes_warn_naming_the_unit():
    """Legal values that are almost surely unit mistakes warn (UnitWarning); meaningless ones are refused."""
    with pytest.warns(rs.UnitWarning, match="stagger_deg = 0.785 is in degrees but looks like radians"):
        rs.WhiteheadCascade(1.0, 0.785)
    with pytest.warns(rs.UnitWarning, match="beta = 36 is in radians but looks like degrees"):
        rs.signed_beta(36.0)
    with pytest.warns(rs.UnitWarning, match="beta = 36 is in radians but looks like degrees"):
        rs.WhiteheadCascade(1.0, 45.0).coefficients(0.3, 36.0)       # every aero model's coefficients
    with pytest.warns(rs.UnitWarning, match="60 % mistuning"):
        rs.random_frequencies(9, 0.6, seed=1)
    with pytest.raises(ValueError, match="std must be finite and within 0..1 .*0.05 for 5 %"):
        rs.random_frequencies(9, 5)                           # 500 %: non-positive blade frequencies
    with pytest.raises(ValueError, match="elastic_axis .* within -1..2 .* 50 looks like percent"):
        rs.Rotor(9, NU, elastic_axis=50)
    with pytest.warns(rs.UnitWarning, match="elastic_axis = 1.5 lies far off the chord"):
        rs.Rotor(9, NU, elastic_axis=1.5)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        rs.WhiteheadCascade(1.0, 45.0)
        rs.signed_beta(2.0 * np.pi * 4 / 9)
        rs.WhiteheadCascade(1.0, 45.0).coefficients(0.3, 2.0 * np.pi * 4 / 9)
        rs.random_frequencies(9, 0.05, seed=1)
        rs.Rotor(9, NU, elastic_axis=0.5)
        rs.Rotor(9, NU, elastic_axis=-0.1)                   # a little ahead of the leading edge: no mistake
        rs.Rotor(9, NU, elastic_axis=-1e-177)


def test_a_negative_zero_is_zero():
    """std = -0.0 passed the check "std >= 0" and then numpy's normal(0, -0.0) raised its own "scale < 0"
    (hypothesis found it): a bound of zero takes -0.0 as 0."""
    np.testing.assert_array_equal(rs.random_frequencies(9, -0.0, seed=1), np.ones(9))
    np.testing.assert_array_equal(rs.random_frequencies(9, -0.0, seed=1, distribution="uniform"), np.ones(9))


def test_errors_blame_the_parameter_that_is_wrong():
    """rotor.mistune(1e300) blamed inertia_ratio and response_envelope([]) said 'N'; a class or None where an
    aerodynamic model or a fit is meant gave an AttributeError."""
    with pytest.raises(ValueError, match="^frequency_ratio"):
        TUNED.mistune(1e300)
    with pytest.raises(ValueError, match="^frequency_ratio = 1000 changes the inertias .* inertia_ratio outside"):
        rs.Rotor(9, 1e-11).mistune(1000.0)                      # a legal ratio, but the inertias fall to 1e-17
    with pytest.raises(ValueError, match="^y must hold a signal"):
        rs.response_envelope([])
    with pytest.raises(TypeError, match="aero must be an aerodynamic model instance.*the class WhiteheadCascade"):
        rs.frequency_domain_flutter(TUNED, rs.WhiteheadCascade)
    with pytest.raises(TypeError, match="aero must be an aerodynamic model.*got None"):
        rs.traveling_wave_flutter(TUNED, None)
    with pytest.raises(TypeError, match="fit must be a rotor_ss.TransientAero.*got None"):
        rs.cascade_ss(TUNED, None, 2.0)
    with pytest.raises(TypeError, match="fit must be a rotor_ss.TransientAero.*the class TransientAero"):
        rs.find_flutter(TUNED, rs.TransientAero)
    with pytest.raises(TypeError, match="rotor must be"):
        rs.cascade_ss(rs.Rotor, FIT_11, 2.0)


def test_timepts_start_at_zero_and_increase():
    """Negative times put the impulse at t = -10 (python-control applies it at timepts[0])."""
    with pytest.raises(ValueError, match=r"timepts must start at a time >= 0.*timepts\[0\] = -10"):
        rs.blade_impulse_response(TUNED, FIT_11, 2.0, timepts=np.linspace(-10.0, 10.0, 50))
    with pytest.raises(ValueError, match=r"timepts must be strictly increasing; timepts\[2\]"):
        rs.blade_forced_response(TUNED, FIT_11, 2.0, [0.0, 1.0, 1.0], np.zeros((9, 3)))
    with pytest.raises(ValueError, match="timepts"):
        rs.engine_order_signal([-1.0, 0.0, 1.0], 1.0)
    assert rs.blade_impulse_response(TUNED, FIT_11, 2.0, timepts=np.linspace(0.0, 10.0, 50)).time[0] == 0.0


def test_shared_objects_are_read_only():
    """A cached fit or a rotor handed to two callers cannot be changed by one behind the other's back."""
    from rotor_ss.app.config import default_case
    fit = default_case().fit()
    rotor = TUNED.mistune(rs.alternate_frequencies(9))
    for arr in (fit.B0, fit.B2, FIT_11.g, rotor.inertia_ratio, rotor.frequency_ratio):
        assert not arr.flags.writeable
        with pytest.raises(ValueError, match="read-only"):
            arr[...] = 0.0
    assert default_case().fit().B0.flags.writeable is False


def test_state_space_models_have_descriptive_names():
    """python-control would call them 'sys[3]' (and plots 'sys[3]$indexed')."""
    assert rs.cascade_ss(TUNED, FIT_11, 2.0).name == "blade_row"
    assert rs.cascade_ss(TUNED, FIT_11, 2.0, engine_order=1).name == "blade_row_eo1"
    assert rs.engine_order_ss(TUNED, FIT_11, 2.0, 2).name == "blade_row_eo2"
    assert rs.nodal_diameter_ss(TUNED, FIT_11, 2.0, 1).name == "blade_row_nd1"
    assert rs.cascade_ss(TUNED, FIT_11, 2.0, name="mine").name == "mine"


_ANY_FLOAT = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.sampled_from([1e300, -1e300, 1e-300, 0.0]),
                       st.booleans())


def _mostly(lo, hi):
    """Usually a sensible value (so that the analysis itself runs), otherwise anything."""
    return st.one_of(st.floats(lo, hi), st.floats(lo, hi), st.floats(lo, hi), _ANY_FLOAT)


@settings(max_examples=60, deadline=2000, suppress_health_check=[HealthCheck.too_slow])
@given(n=st.one_of(st.just(9), st.just(9), st.integers(-3, 12), st.booleans(), st.floats(0, 12)),
       nu=_mostly(1.0, 1e4), gamma=_mostly(0.5, 2.0), zeta=_mostly(0.0, 0.1), axis=_mostly(0.0, 1.0),
       u_bar=_mostly(0.0, 20.0))
def test_property_random_inputs_give_a_finite_result_or_a_named_error(n, nu, gamma, zeta, axis, u_bar):
    """Random finite and non-finite values into the constructors and the StateSpace model: either a finite
    result or a ValueError/TypeError whose message names the parameter it refuses."""
    names = {"n_blades": n, "inertia_ratio": nu, "frequency_ratio": gamma, "damping_ratio": zeta,
             "elastic_axis": axis, "u_bar": u_bar}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            rotor = rs.Rotor(n, nu, gamma, zeta, elastic_axis=axis)
            if rotor.n_blades != 9:                          # the table's fit holds the nine-blade angles
                return
            sys = rs.cascade_ss(rotor, FIT_11, u_bar)
        except (ValueError, TypeError) as exc:
            message = str(exc)
            assert any(message.startswith(name) or f" {name}" in message for name in names), message
            return
    assert np.all(np.isfinite(sys.A)) and np.all(np.isfinite(sys.B))


_REPO = pathlib.Path(rs.__file__).resolve().parents[1]
#: Python started in a folder holding a link named rotor_ss to the repository (as a clone in ./rotor_ss/ is)
#: (import's own resolution, find_spec, without running the package: which rotor_ss ``import rotor_ss`` loads)
_IMPORT_JOB = background.Job(argv=("sh", "-c", f'ln -s "{_REPO}" rotor_ss && exec "{sys.executable}" -c '
                                               '"import importlib.util; s = importlib.util.find_spec(\'rotor_ss\'); '
                                               'print(type(s.loader).__name__, s.origin)"'), timeout=120.0)


def _finder_install():
    """True for an editable install made before pyproject.toml's package-dir (a meta-path finder)."""
    return bool(list(pathlib.Path(sysconfig.get_paths()["purelib"]).glob("__editable___rotor_ss_*_finder.py")))


def background_jobs(items):
    """The import from the clone's parent folder, beside the other tests (tests/background.py)."""
    wanted = not _finder_install() and any(
        item.originalname == "test_the_installed_package_wins_over_a_folder_named_rotor_ss" for item in items)
    return {"import from the parent folder": _IMPORT_JOB} if wanted else {}


def test_the_installed_package_wins_over_a_folder_named_rotor_ss():
    """Python started in the folder holding the clone (./rotor_ss/ is the repository) imported an empty
    namespace package (AttributeError: no attribute 'WhiteheadCascade'): pyproject.toml's package-dir makes
    the editable install a static path entry, and a regular package beats a namespace portion on sys.path."""
    if _finder_install():
        pytest.skip("the editable install predates pyproject.toml's package-dir: reinstall (pip install -e .) "
                    "to check it")
    out = background.result("import from the parent folder", _IMPORT_JOB).process
    assert out.returncode == 0, out.stderr
    loader, path = out.stdout.split()          # a namespace package has no origin ("None") and its own loader
    assert loader == "SourceFileLoader" and pathlib.Path(path).resolve() == _REPO / "rotor_ss" / "__init__.py"


def test_exact_coefficient_and_sample_counts_are_bounded():
    """damping_sweep over 1e5 speeds x 1e3 angles ran for hours, a Monte Carlo of 1e9 samples died at 67 GB:
    refused at once with the count and the way out."""
    cascade = rs.WhiteheadCascade(1.0, 45.0)
    with pytest.raises(WorkLimitError, match=r"damping_sweep .* 1e\+08 \(k, beta\) points"):
        rs.damping_sweep(rs.Rotor(9, NU, elastic_axis=0.5), cascade, np.linspace(0.1, 10, 10**5),
                         np.linspace(0.0, 6.0, 10**3))
    with pytest.raises(WorkLimitError, match="aerodynamic_damping"):
        rs.aerodynamic_damping(cascade, np.linspace(0.1, 1.0, 10**6), 0.5, inertia_ratio=NU, axis=0.5)
    with pytest.raises(WorkLimitError, match="traveling_wave_flutter"):
        rs.traveling_wave_flutter(TUNED, cascade, beta=np.linspace(0.0, 6.0, 100), k=np.geomspace(0.01, 3.0, 5000))
    with pytest.raises(WorkLimitError, match="1000000000 samples"):
        rs.mistuning_samples(9, 0.05, 10**9)
    with pytest.raises(WorkLimitError, match="1000000017 mistuning patterns of 9 blades"):
        rs.mistuning_patterns(9, 0.05, n_random=10**9)
    with pytest.raises(WorkLimitError, match="mistuned rotors.*fewer rotors"):
        rs.flutter_sweep(TUNED, FIT_11, np.broadcast_to(np.ones(9), (10**7, 9)))


_NAMED = ("beta", "B2", "B1", "B0", "G", "g", "axis", "k_range", "n_blades", "ratio", "std", "blade", "u_bar_range",
          "u_bar")


@settings(max_examples=40, deadline=3000, suppress_health_check=[HealthCheck.too_slow])
@given(scale=_mostly(0.5, 2.0), entry=st.sampled_from(["B2", "B1", "B0", "G", "g"]), axis=_mostly(0.0, 1.0),
       ratio=_mostly(0.9, 1.1), std=_mostly(0.0, 0.1), u_max=_mostly(0.5, 10.0))
def test_property_tables_mistuning_and_flutter_give_a_finite_result_or_a_named_error(scale, entry, axis, ratio, std,
                                                                                     u_max):
    """A published table with one array scaled by a random value, the mistuning constructors and find_flutter's
    speed range: a finite result, or a ValueError/TypeError naming what it refuses."""
    arrays = table_11_arrays()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            arrays[entry] = np.asarray(arrays[entry]) * scale
            fit = rs.TransientAero.from_table(**arrays, axis=axis if np.isfinite(axis) and abs(axis) < 1 else 0.5)
            freq = np.concatenate([rs.one_blade_frequencies(9, ratio), rs.random_frequencies(9, std, seed=1)])
            result = rs.find_flutter(TUNED, fit, (0.0, u_max), n_scan=5)
        except (ValueError, TypeError) as exc:
            message = str(exc)
            assert any(message.startswith(name) or f" {name}" in message or f"{name} " in message
                       for name in _NAMED), message
            return
    assert np.all(np.isfinite(fit.B0)) and np.all(np.isfinite(freq))
    assert result.kind in ("flutter", "divergence", "stable", "unstable")
    assert result.kind not in ("flutter", "divergence") or np.isfinite(result.u_bar)


def test_yes_no_options_take_only_booleans(cascade45):
    """A string is no yes/no answer: exact_static="no" acted as True (a non-empty string is truthy), and so did
    tilde_mass, periodic, keep_mean, warn and include_lags. Each now refuses it, naming the option."""
    beta = rs.interblade_phase_angles(9)
    fit = rs.fit_transient(cascade45, beta, axis=0.5, method="three-point")
    k = np.linspace(0.0, 1.0, 5)
    A = cascade45.coefficients(k[:, None], beta[None, :], axis=0.5)
    calls = {
        "exact_static": lambda: rs.fit_transient(cascade45, beta, axis=0.5, exact_static="no"),
        "tilde_mass": lambda: rs.fit_transient(cascade45, beta, axis=0.5, method="three-point", tilde_mass="no"),
        "periodic": lambda: rs.TabulatedAero(k, beta, A, axis=0.5, periodic="no"),
        "keep_mean": lambda: rs.mistuning_samples(9, 0.01, 3, keep_mean="no"),
        "warn": lambda: rs.find_flutter(rs.Rotor(9, 86.2, elastic_axis=0.5), fit, warn="no"),
        "include_lags": lambda: rs.stability_locus(rs.Rotor(9, 86.2, elastic_axis=0.5), fit, [1.0], include_lags="no"),
    }
    for name, call in calls.items():
        with pytest.raises(TypeError, match=rf"{name} must be True or False; got 'no'"):
            call()


def test_a_fit_grid_up_to_almost_nothing_is_refused(cascade45):
    """fit_transient(k_max=1e-300) raised numpy's LinAlgError (the normal equations underflow); a grid must reach
    k = 1e-8 at least, and the refusal names k_max (k_max = 1e-8 itself fits)."""
    beta = rs.interblade_phase_angles(9)
    with pytest.raises(ValueError, match=r"k_max must be finite and >= 1e-08 .*got 1e-300"):
        rs.fit_transient(cascade45, beta, axis=0.5, k_max=1e-300)
    with pytest.raises(ValueError, match=r"the largest >= 1e-08"):
        rs.fit_transient(cascade45, beta, axis=0.5, k=[0.0, 1e-300])
    assert np.isfinite(rs.fit_transient(cascade45, beta, axis=0.5, k_max=1e-8).max_error)


def test_a_k_scan_grid_below_the_floor_is_refused(cascade45):
    """k = geomspace(1e-300, 1, 20) raised numpy's LinAlgError (inf in the determinant, (2 / k^2) E); the scans
    reach down to k = 1e-8 themselves (docs/theory.md (K2)), and a grid below it is refused, naming k."""
    rotor = rs.Rotor(9, NU, elastic_axis=0.5)
    with pytest.raises(ValueError, match=r"k must be a 1-d grid of finite reduced frequencies omega b / V >= 1e-08"):
        rs.frequency_domain_flutter(rotor, cascade45, k=np.geomspace(1e-300, 1.0, 20))


def test_forcing_frequency_grids_of_the_mistuning_analyses_are_checked():
    """omega=[] gave numpy's 'argmax of an empty sequence' (monte_carlo_forced_response) and 'zero-size array'
    (martel_bound), and a decreasing grid was taken as it was; like engine_order_response, they now ask for a
    strictly increasing, non-empty grid, naming omega."""
    rotor = rs.Rotor(9, NU, elastic_axis=0.5)
    fit = FIT_11
    for call in (lambda w: rs.monte_carlo_forced_response(rotor, fit, 2.0, 1, 0.05, n_samples=2, omega=w),
                 lambda w: rs.martel_bound(rotor, fit, 2.0, 1, omega=w)):
        with pytest.raises(ValueError, match="omega must hold at least one forcing frequency"):
            call([])
        with pytest.raises(ValueError, match=r"omega must be a strictly increasing frequency grid"):
            call([1.0, 0.9, 1.1])
