"""The small API contract of shared/DESIGN.md, called exactly as it is written there."""

import pathlib
import sys

import control
import numpy as np
import pytest

import rotor_ss as rs

from . import background

N9 = 2 * np.pi * np.arange(9) / 9


@pytest.fixture(scope="module")
def cas(cascade45):
    return cascade45


@pytest.fixture(scope="module")
def fit(cas):
    return rs.fit_transient(cas, N9[:5], axis=0.5, method="least-squares", lags=2, k_max=1.0)


def test_coefficients_broadcast_k_and_beta(cas):
    k = np.linspace(0.0, 1.0, 4)
    A = cas.coefficients(k[:, None], N9[None, :], axis=0.0)
    assert A.shape == (4, 9, 2, 2) and np.iscomplexobj(A)
    iso = rs.IsolatedAirfoil()
    assert iso.coefficients(k, beta=0.0, axis=0.0).shape == (4, 2, 2)
    assert abs(rs.theodorsen_laplace(0.3j) - rs.theodorsen(0.3)) < 1e-12


@pytest.mark.parametrize("method,options", [("three-point", {}), ("least-squares", {"lags": 1, "k_max": 1.0})])
def test_fit_transient_shapes(cas, method, options):
    beta = np.deg2rad([0.0, 36.0, 72.0, 108.0, 144.0, 180.0])
    fit = rs.fit_transient(cas, beta, axis=0.0, method=method, **options)
    n = beta.size
    for name in ("B2", "B1", "B0", "B2_tilde", "B1_tilde", "B0_tilde"):
        arr = getattr(fit, name)
        assert arr.shape == (n, 2, 2) and np.isrealobj(arr), name
    assert fit.G.shape == (n, fit.n_lag, 2, 2) and fit.G_tilde.shape == fit.G.shape
    assert fit.g.shape == (n, fit.n_lag)
    k = np.array([0.0, 0.5, 1.0])
    A_plus, A_minus = fit.approximate(k)
    assert A_plus.shape == A_minus.shape == (n, 3, 2, 2)


def test_fit_transient_defaults_to_the_converged_least_squares_fit(cas, fit):
    """fit_transient(aero, beta, axis=...) with no method is the least-squares fit with 3 lags over 0 <= k <= 1
    (the thesis's three-point rule only by name); its options are keywords of the signature."""
    import inspect
    default = rs.fit_transient(cas, N9[:5], axis=0.5)
    assert default.method == "least-squares" and default.n_lag == 3 and default.k_range == (0.0, 1.0)
    assert default.max_error < 1e-3
    params = inspect.signature(rs.fit_transient).parameters
    assert params["method"].default == "least-squares"
    assert not any(p.kind is inspect.Parameter.VAR_KEYWORD for p in params.values())
    for name in ("lags", "k_max", "k_points", "g0", "b2_from", "weights", "C"):
        assert name in params and params[name].kind is inspect.Parameter.KEYWORD_ONLY, name
        assert f"    {name} :" in rs.fit_transient.__doc__ or f", {name}" in rs.fit_transient.__doc__, name


def test_fit_of_all_rotor_angles_keeps_their_number(cas):
    fit = rs.fit_transient(cas, N9, axis=0.5, method="three-point")
    assert fit.n_beta == 9 and fit.B2.shape == (9, 2, 2)


def test_from_table_and_cascade_ss(fit):
    table = rs.TransientAero.from_table(fit.beta, B2=fit.B2, B1=fit.B1, B0=fit.B0, G=fit.G, g=fit.g,
                                        B2_tilde=fit.B2_tilde, B1_tilde=fit.B1_tilde, B0_tilde=fit.B0_tilde,
                                        G_tilde=fit.G_tilde, axis=0.5)
    rotor = rs.Rotor(9, 86.2, frequency_ratio=1.0, damping_ratio=0.0)
    sys = rs.cascade_ss(rotor, table, 2.0)
    assert isinstance(sys, control.StateSpace)
    assert sys.input_labels == [f"m[{j}]" for j in range(9)]
    assert sys.output_labels == [f"alpha[{j}]" for j in range(9)]
    assert np.isrealobj(sys.A) and sys.nstates > 18            # lag states on top of q, q'
    assert np.allclose(sys.poles(), rs.cascade_ss(rotor, fit, 2.0).poles())


def test_find_flutter_result(fit):
    rotor = rs.Rotor(9, 86.2)
    res = rs.find_flutter(rotor, fit, (0.5, 6.0))
    for name in ("u_bar", "k", "eigenvalue", "mode", "nodal_diameter", "direction"):
        assert hasattr(res, name), name
    assert res.nodal_diameter == 1 and res.direction == "forward"
    assert abs(res.k - abs(res.eigenvalue.imag) / res.u_bar) < 1e-9       # k = gamma / u_bar (3-35)


def test_aerodynamic_damping(cas):
    z_t = rs.aerodynamic_damping(cas, 0.4, np.deg2rad(40.0), dof="torsion", inertia_ratio=86.2, axis=0.5)
    A_D = cas.coefficients(0.4, np.deg2rad(40.0), axis=0.5)[1, 1]
    assert np.isclose(z_t, -A_D.imag / (86.2 * 0.4**2))                  # thesis (B8)
    z_b = rs.aerodynamic_damping(cas, 0.4, np.deg2rad(40.0), dof="bending", mass_ratio=50.0, axis=0.5)
    l_h = 2 * cas.coefficients(0.4, np.deg2rad(40.0), axis=0.5)[0, 0] / 0.4**2
    assert np.isclose(z_b, -l_h.imag / (2 * 50.0))                       # report 001 (49)


#: The RESULT names shared/DESIGN.md promises per benchmark, and the accuracy figures that must hold.
BENCHMARK_RESULTS = {"aero.py": ("seconds_per_point", "max_error", "compressible_seconds_per_point",
                                 "compressible_max_error"),
                     "gust.py": ("kussner_seconds_per_value", "kussner_max_error", "kussner_speedup"),
                     "mistuning.py": ("speedup", "floor_ratio", "max_rel_diff"),
                     "tuned.py": ("speedup", "max_abs_diff"),
                     "fits.py": ("three_point_max_error", "lsq3_max_error", "ratio"),
                     "map.py": ("speedup_batched", "worker_scaling", "max_rel_diff"),
                     "compressible_fits.py": ("thesis_mach05_rel_diff", "thesis_mach05_window_error",
                                              "window_margin0.25_lags3_max_error")}
BENCHMARK_LIMITS = {"max_rel_diff": 1e-9, "max_abs_diff": 1e-9, "lsq3_max_error": 1e-3, "max_error": 1e-6,
                    "compressible_max_error": 1e-6, "kussner_max_error": 1e-8,
                    "thesis_mach05_rel_diff": 5e-3, "thesis_mach05_window_error": 1e-3}
BENCHMARKS = pathlib.Path(__file__).resolve().parents[1] / "benchmarks"
SCRIPTS = sorted(p.name for p in BENCHMARKS.glob("[!_]*.py"))
QUICK = [name for name in SCRIPTS if "--quick" in (BENCHMARKS / name).read_text()]      # with a quick mode


def _benchmark_job(name):
    return background.Job((sys.executable, name, "--quick"), cwd=BENCHMARKS,
                          env={"ROTOR_SS_PROGRESS": "0", "OPENBLAS_NUM_THREADS": "1"}, script=True)


def background_jobs(items):
    """The selected benchmarks' quick runs, beside the other tests (tests/background.py)."""
    names = {item.callspec.params["name"] for item in items
             if item.originalname == "test_benchmarks_run_and_print_their_result_line"}
    return {f"benchmark {name}": _benchmark_job(name) for name in QUICK if name in names}


@pytest.mark.parametrize("name", SCRIPTS)
def test_benchmarks_run_and_print_their_result_line(name):
    """Every benchmark script runs (its --quick mode: seconds) and ends with one line RESULT name=value ...
    holding the names shared/DESIGN.md promises; the agreement figures it reports hold (batched against
    one-at-a-time results to 1e-9; the 3-lag fit's error below 1e-3 and 3 times below the three-point
    fit's). Timings of the quick mode mean little and are not judged. A script without a quick mode fails."""
    assert {"aero.py", "fits.py", "gust.py", "mistuning.py", "tuned.py"} <= set(QUICK)
    assert name in QUICK, f"benchmarks/{name} has no --quick mode (a test must be able to run it)"
    proc = background.result(f"benchmark {name}", _benchmark_job(name)).process
    out, err = proc.stdout, proc.stderr
    assert proc.returncode == 0, (name, err[-2000:])
    last = out.strip().splitlines()[-1]
    assert last.startswith("RESULT "), (name, last)
    values = dict(item.split("=", 1) for item in last.split()[1:])
    for key in BENCHMARK_RESULTS.get(name, ()):
        assert key in values, (name, key)
        float(values[key])
    for key, limit in BENCHMARK_LIMITS.items():
        if key in values:
            assert float(values[key]) <= limit, (name, key, values[key])
    if name == "fits.py":
        assert float(values["ratio"]) >= 3


def test_engine_order_response_and_impulse_response(fit):
    rotor = rs.Rotor.one_blade_mistuned(9, 86.2)
    omega = np.linspace(0.9, 1.1, 50)
    fr = rs.engine_order_response(rotor, fit, 2.0, 1, omega)
    assert fr.blade_amplitude.shape == (50, 9) and np.isrealobj(fr.blade_amplitude)
    assert fr.blade_phase.shape == (50, 9) and np.isrealobj(fr.blade_phase)
    resp = rs.blade_impulse_response(rs.Rotor(9, 86.2), fit, 2.0, blade=0, timepts=np.linspace(0, 50, 201))
    assert isinstance(resp, control.TimeResponseData)
    assert resp.outputs.shape[0] == 9 and resp.outputs.shape[-1] == 201
