"""Figures (rotor_ss.plot): every function returns a python-control ControlPlot, draws through
python-control where it has a plot (pole_zero_plot on PoleZeroData, bode_plot, time_response_plot), labels
its axes in the documents' terms, and shows the physics (checked on the drawn data)."""


import matplotlib

matplotlib.use("Agg")

import sys  # noqa: E402

import control  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import rotor_ss as rs  # noqa: E402
from rotor_ss import plot  # noqa: E402

from . import background  # noqa: E402
from .shared import CASCADE45, thesis_fit  # noqa: E402

NU = 86.2
CASCADE = CASCADE45


def fit():
    return thesis_fit(2)


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def _labels(cplt):
    return [(a.get_xlabel(), a.get_ylabel()) for a in cplt.axes.flat]


def test_stability_locus_plot_is_pole_zero_plot_of_the_structural_branches():
    """Figures 7, 9, 10: the lag branches are left out; the branch drawn furthest right is the 40 deg
    forward wave, which is the one that crosses Re p = 0 first."""
    u = np.linspace(0.0, 4.0, 81)
    tuned = rs.stability_locus(rs.Rotor(9, NU), fit(), u)
    cplt = plot.stability_locus_plot(tuned, title="Figure 7")
    assert isinstance(cplt, control.ControlPlot)
    ax = cplt.axes[0, 0]
    assert "Re p" in ax.get_xlabel() and "gamma" in ax.get_ylabel()
    assert "decay" not in ax.get_xlabel() and "> 0: flutter" in ax.get_xlabel()   # Re p > 0 grows
    locus_lines = [ln for ln in ax.get_lines() if len(ln.get_xdata()) == u.size and ln.get_linestyle() == "-"]
    assert len(locus_lines) == 9                                       # upper half-plane, one per pair
    crossing = {}
    for ln in locus_lines:
        x = np.asarray(ln.get_xdata())[1:]                              # u_bar = 0: Re p = 0
        if np.any(x > 1e-9):
            crossing[ln.get_label()] = u[1:][np.argmax(x > 1e-9)]
    first = min(crossing, key=crossing.get)
    assert "1 ND forward" in first and "+40" in first
    legend = [t.get_text() for t in cplt.legend.get_texts()]
    assert any("forward" in t for t in legend) and any("backward" in t for t in legend)
    # the legend states the u_bar range readably (it printed 'u_bar = 0..5.01182' for an odd end point)
    odd = rs.stability_locus(rs.Rotor(9, NU), fit(), np.linspace(0.0, 1.3 * 3.85523, 21))
    title = plot.stability_locus_plot(odd).legend.get_title().get_text()
    assert title.startswith("u_bar = 0..5.01\n")


def test_mistuned_locus_with_tuned_reference_and_isolated_airfoil():
    u = np.linspace(0.0, 5.0, 51)
    tuned = rs.stability_locus(rs.Rotor(9, NU), fit(), u)
    alt = rs.stability_locus(rs.Rotor.alternate_mistuned(9, NU, 1.05), fit(), u)
    iso_fit = rs.fit_transient(rs.IsolatedAirfoil(), [0.0], axis=0.5, method="least-squares", lags=2)
    iso = rs.stability_locus(rs.Rotor(1, NU), iso_fit, np.linspace(0.0, 4.0, 41))
    cplt = plot.stability_locus_plot(alt, reference=tuned, isolated=iso)
    ax = cplt.axes[0, 0]
    dashed = [ln for ln in ax.get_lines() if ln.get_linestyle() == "--"]
    assert len(dashed) == 9 + 1                                        # tuned branches and the isolated airfoil
    # the mistuned loci approach the tuned ones at large u_bar (thesis, Section 3.3)
    a_end = np.sort_complex(alt.loci[-1][alt.loci[-1].imag > 0.5])
    t_end = np.sort_complex(tuned.loci[-1][tuned.loci[-1].imag > 0.5])
    a_start = np.sort_complex(alt.loci[1][alt.loci[1].imag > 0.5])
    t_start = np.sort_complex(tuned.loci[1][tuned.loci[1].imag > 0.5])
    assert np.abs(a_end - t_end).max() < np.abs(a_start - t_start).max()


def test_eigenvalue_plot_leaves_out_the_lag_poles():
    systems = {"tuned": rs.cascade_ss(rs.Rotor(9, NU), fit(), 3.5),
               "alternate": rs.cascade_ss(rs.Rotor.alternate_mistuned(9, NU), fit(), 3.5)}
    cplt = plot.eigenvalue_plot(systems)
    assert isinstance(cplt, control.ControlPlot)
    xs = [np.asarray(ln.get_ydata()) for ln in cplt.axes[0, 0].get_lines() if ln.get_marker() == "x"]
    assert all(np.all(y > 0.5) for y in xs) and sum(y.size for y in xs) == 18


def test_flutter_mode_and_sweep_plots():
    res = {"tuned": rs.find_flutter(rs.Rotor(9, NU), fit(), (0.5, 10)),
           "one blade": rs.find_flutter(rs.Rotor.one_blade_mistuned(9, NU), fit(), (0.5, 10))}
    cplt = plot.flutter_mode_plot(res)
    assert cplt.axes.shape == (2, 2)
    phases = cplt.axes[1, 0].get_lines()[0].get_ydata()
    np.testing.assert_allclose(phases, 40.0 * np.arange(9), atol=1e-6)     # tuned: 40 deg steps (Figure 13)
    levels = [0.0, 0.05, 0.1]
    patterns = np.stack([rs.alternate_frequencies(9, 1 + lv) for lv in levels])
    sweep = rs.flutter_sweep(rs.Rotor(9, NU), fit(), patterns, (0.5, 10))    # the FlutterSweep itself is drawn
    cplt = plot.flutter_sweep_plot(sweep, marks={"thesis": (0.05, 4.0)})
    assert cplt.axes.shape == (2, 1) and "u_bar" in cplt.axes[0, 0].get_ylabel()
    u = cplt.axes[0, 0].get_lines()[0].get_ydata()
    np.testing.assert_allclose(cplt.axes[0, 0].get_lines()[0].get_xdata(), 100 * np.array(levels), atol=1e-9)
    assert np.all(np.diff(u) > 0)                                          # Figure 12 rises
    listed = [rs.find_flutter(rs.Rotor.alternate_mistuned(9, NU, 1 + lv), fit(), (0.5, 10)) for lv in levels]
    np.testing.assert_allclose(plot.flutter_sweep_plot(listed, levels=levels).axes[0, 0].get_lines()[0].get_ydata(),
                               u, atol=1e-9)                              # a list of FlutterResult draws the same


def test_flutter_mode_plot_compares_with_the_rotors_own_waves():
    """Regression: the reference waves were always 40 and 80 deg (N = 9); a five-bladed rotor flutters in a
    72 deg wave, and the default reference is now the results' own dominant phase angle."""
    fit5 = rs.fit_transient(CASCADE, rs.interblade_phase_angles(5), axis=0.5, method="least-squares", lags=2)
    res = rs.find_flutter(rs.Rotor(5, NU), fit5, (0.5, 10))
    assert res.interblade_phase_deg == pytest.approx(72.0)
    lines = plot.flutter_mode_plot({"tuned": res}).axes[1, 0].get_lines()
    labels = [ln.get_label() for ln in lines]
    assert labels == ["blade phase", "pure 72 deg wave"]
    np.testing.assert_allclose(lines[0].get_ydata(), lines[1].get_ydata(), atol=1e-6)


def test_coefficient_plot():
    fits = {"three-point": rs.fit_transient(CASCADE, np.deg2rad([36.0, 72.0]), method="three-point")}
    comp = plot.coefficient_comparison(CASCADE, fits, np.deg2rad([36.0, 72.0]), entry=(1, 1), part="dbar")
    assert comp.name == "A-double-bar_D" and comp.exact.shape == (2, 51)
    assert np.abs(comp.approx["three-point"] - comp.exact).max() < 0.05
    cplt = plot.coefficient_plot(comp)
    assert cplt.axes.shape == (1, 2) and "k = omega b / U" in cplt.axes[0, 0].get_xlabel()


def test_damping_plots():
    v = np.linspace(0.5, 8.0, 16)
    blade = rs.Rotor(9, NU, elastic_axis=0.5)
    sweep = rs.damping_sweep(blade, CASCADE, v, np.deg2rad(np.arange(0, 360, 45)), dof="torsion")
    cplt = plot.damping_sweep_plot({"stagger 45": sweep})
    assert len(cplt.axes[0, 0].get_lines()) == 8 + 1
    fine = rs.damping_sweep(blade, CASCADE, [3.0, 5.0], np.deg2rad(np.arange(0, 360, 15)), dof="torsion")
    cplt = plot.damping_vs_phase_plot(fine, [3.0, 5.0])
    x = cplt.axes[0, 0].get_lines()[0].get_xdata()
    assert x[0] == 0 and x[-1] == 360                                      # closed periodic curve
    u = np.linspace(0.5, 3.0, 6)
    beta, p = rs.traveling_wave_eigenvalues(rs.Rotor(9, NU), fit(), u)
    req = rs.aerodynamic_damping(CASCADE, p[:, 1].imag / u, beta[1], inertia_ratio=NU, axis=0.5)
    cplt = plot.decay_rate_plot(u, [req], [-p[:, 1].real], ["40 deg"])
    assert len(cplt.axes[0, 0].get_lines()) == 3


def test_static_unbalance_and_kussner_plots():
    rotor = rs.Rotor.bending_torsion(6, 100.0, 0.5, 0.5, elastic_axis=0.5)
    sweep = rs.static_unbalance_sweep(rotor, CASCADE, [0.0, 0.2], k=np.geomspace(0.1, 1.5, 12))
    cplt = plot.static_unbalance_plot(sweep)
    assert "x_alpha" in cplt.axes[0, 0].get_xlabel()
    np.testing.assert_allclose(cplt.axes[0, 0].get_lines()[0].get_ydata(), sweep.u_bar)
    pts = rs.traveling_wave_flutter(rotor, CASCADE, k=np.geomspace(0.1, 1.5, 12))
    cplt = plot.flutter_points_plot(pts)
    star = [ln for ln in cplt.axes[0, 0].get_lines() if ln.get_marker() == "*"][0]
    assert star.get_ydata()[0] == pytest.approx(pts.critical.u_bar)
    assert star.get_xdata()[0] == pytest.approx(pts.critical.interblade_phase_deg)
    s = np.linspace(0.0, 30.0, 31)
    cplt = plot.kussner_plot({"exact": rs.step_gust_response(s), "jones": rs.step_gust_response(s, method="jones")})
    psi = cplt.axes[0, 0].get_lines()[0].get_ydata()
    assert psi[0] < 0.6 and 0.9 < psi[20] < 1.0                           # most of the final value by s = 20


def test_frequency_response_plots_are_bode_plots():
    omega = np.linspace(0.95, 1.03, 81)
    tuned = rs.engine_order_response(rs.Rotor(9, NU), fit(), 2.0, 1, omega)
    one = rs.engine_order_response(rs.Rotor.one_blade_mistuned(9, NU), fit(), 2.0, 1, omega)
    cplt = plot.frequency_response_plot({"tuned": tuned, "one blade": one}, outputs=["alpha[0]", "alpha[1]"])
    assert isinstance(cplt, control.ControlPlot) and cplt.axes.shape == (2, 1)
    assert cplt.axes[0, 0].get_yscale() == "linear" and cplt.axes[0, 0].get_xscale() == "linear"
    top = max(np.max(ln.get_ydata()) for ln in cplt.axes[0, 0].get_lines())
    assert top == pytest.approx(max(tuned.blade_amplitude[:, :2].max(), one.blade_amplitude[:, :2].max()), rel=1e-9)
    # the same through python-control's own data (frequency_response of the engine-order model)
    frd = control.frequency_response(rs.engine_order_ss(rs.Rotor(9, NU), fit(), 2.0, 1, outputs="blade"), omega)
    assert plot.frequency_response_plot(frd, outputs=["alpha[0]"], plot_phase=False).axes.shape == (1, 1)
    cplt = plot.modal_response_plot({"tuned": tuned, "one blade": one})
    assert cplt.axes.shape == (2, 1)
    # tuned: only the forced pair (r = 1) responds (4-11)
    amp = {ln.get_label(): np.max(ln.get_ydata()) for ln in cplt.axes[0, 0].get_lines() if ln.get_label()[0] == "q"}
    assert amp["q_c[1]"] > 0.1 and max(v for k, v in amp.items() if "[1]" not in k) < 1e-9


def test_impulse_plot():
    tau = np.linspace(0.0, 200.0, 801)
    resp = rs.blade_impulse_response(rs.Rotor(9, NU), fit(), 2.0, blade=0, timepts=tau)
    cplt = plot.impulse_plot(resp)
    assert cplt.axes.shape == (2, 1) and "tau" in cplt.axes[1, 0].get_xlabel()
    env = cplt.axes[1, 0].get_lines()[0].get_ydata()
    assert env[0] == pytest.approx(np.max(env)) and env[-1] < env[0]     # blade 0 rings down
    raw = control.impulse_response(rs.cascade_ss(rs.Rotor(9, NU), fit(), 2.0), tau, input_indices=[0])
    assert plot.impulse_plot(raw, envelope=False).axes.shape == (1, 1)


def test_save_writes_png_and_closes(tmp_path):
    cplt = plot.eigenvalue_plot({"tuned": rs.cascade_ss(rs.Rotor(3, NU), rs.fit_transient(
        CASCADE, rs.interblade_phase_angles(3), axis=0.5, method="three-point"), 1.0)})
    path = plot.save(cplt, tmp_path / "e.png")
    assert path.read_bytes()[:4] == b"\x89PNG" and not plt.get_fignums()


def test_save_crops_as_savefig_tight_does(tmp_path):
    """plot.save finds the tight extent from the layout and draws once; the file has the pixels savefig's
    bbox_inches="tight" (which draws twice) gives, for a figure whose legend lies outside the axes and the
    figure (the stability locus)."""
    import matplotlib.image
    locus = rs.stability_locus(rs.Rotor(3, NU), rs.fit_transient(CASCADE, rs.interblade_phase_angles(3), axis=0.5,
                                                                method="three-point"), np.linspace(0.0, 4.0, 21))
    cplt = plot.stability_locus_plot(locus, title="a title")
    cplt.figure.savefig(tmp_path / "tight.png", dpi=110, bbox_inches="tight")
    plot.save(cplt, tmp_path / "save.png")
    want, got = (matplotlib.image.imread(tmp_path / f) for f in ("tight.png", "save.png"))
    assert got.shape == want.shape and np.array_equal(got, want)
    assert want.shape[1] > 110 * cplt.figure.get_size_inches()[0] + 100     # the legend lies beyond the right edge
    assert not plt.get_fignums()


def test_flutter_result_plots_its_own_mode():
    """FlutterResult.plot() draws Figure 13 for that result (amplitudes, phases in 40 deg steps)."""
    res = rs.find_flutter(rs.Rotor(9, NU), fit(), (0.5, 6.0))
    cplt = res.plot()
    assert isinstance(cplt, control.ControlPlot)
    phases = cplt.axes[1, 0].lines[0].get_ydata()
    assert np.allclose(np.diff(phases), 40.0, atol=1.0)


def _module_names():
    """Every rotor_ss module but the figures module."""
    import pkgutil
    return sorted(m.name for m in pkgutil.walk_packages(rs.__path__, "rotor_ss.") if m.name != "rotor_ss.plot")


def _import_spy_job():
    names = _module_names()
    code = f"""
import builtins, importlib, importlib.util, sys, control
seen, real = [], builtins.__import__
def spy(name, globals=None, locals=None, fromlist=(), level=0):
    g = globals or {{}}
    caller = g.get("__name__", "")
    if caller.split(".")[0] == "rotor_ss":
        full = importlib.util.resolve_name("." * level + name, g.get("__package__")) if level else name
        for t in [full] + [full + "." + f for f in (fromlist or ())]:
            if t.split(".")[0] == "matplotlib" or t == "rotor_ss.plot":
                seen.append((caller, t))
    return real(name, globals, locals, fromlist, level)
builtins.__import__ = spy
for name in {names!r}:
    importlib.import_module(name)
print(seen)
print("rotor_ss.plot" in sys.modules)
"""
    return background.Job((sys.executable, "-c", code), timeout=120)


def background_jobs(items):
    """The fresh interpreter of the import check, beside the other tests (tests/background.py)."""
    if any(item.originalname == "test_only_the_figures_module_imports_matplotlib" for item in items):
        return {"import spy": _import_spy_job()}
    return {}


def test_only_the_figures_module_imports_matplotlib():
    """Issue 13: no module outside rotor_ss.plot imports matplotlib or the figures module at import time.
    python-control itself imports matplotlib.pyplot, so a fresh interpreter imports control first and then
    every rotor_ss module but plot with the import statement spied on: none of them may import matplotlib or
    rotor_ss.plot (the result objects' .plot() methods do, when called)."""
    names = _module_names()
    assert len(names) > 30 and "rotor_ss.app.cli" in names and "rotor_ss.mistuning.montecarlo" in names
    res = background.result("import spy", _import_spy_job()).process
    assert res.returncode == 0, res.stderr[-2000:]
    seen, plot_loaded = res.stdout.strip().splitlines()
    assert seen == "[]", seen
    assert plot_loaded == "False"


# ------------------------------------------------------------------ issue 14: readable figures
def test_stability_locus_explains_its_markers_and_marks_the_flutter_crossing():
    """The x markers are explained in the legend (poles at the first u_bar), the first crossing into Re p > 0
    is starred at the u_bar where the locus crosses (between the points around it, and beside find_flutter's
    2.478 for the thesis's tuned rotor), and the u_bar labels do not overlap."""
    u = np.linspace(0.0, 4.0, 81)
    rotor = rs.Rotor(9, NU)
    cplt = plot.stability_locus_plot(rs.stability_locus(rotor, fit(), u))
    legend = [t.get_text() for t in cplt.legend.get_texts()]
    assert any(t.startswith("x: poles at the first u_bar = 0") for t in legend)
    ax = cplt.axes[0, 0]
    stars = [ln for ln in ax.get_lines() if ln.get_marker() == "*"]
    assert len(stars) == 1 and abs(stars[0].get_xdata()[0]) < 1e-3          # on Re p = 0
    flutter = rs.find_flutter(rotor, fit(), (0.5, 10.0))
    label = next(t for t in legend if t.startswith("flutter: Re p = 0 at u_bar = "))
    assert abs(float(label.rsplit("= ", 1)[1]) - flutter.u_bar) < 0.05 * (u[1] - u[0]) + 2e-3
    assert stars[0].get_ydata()[0] == pytest.approx(flutter.frequency, abs=2e-3)
    # labels: dense marks along a short branch are thinned so that no two overlap (display pixels)
    cplt = plot.stability_locus_plot(rs.stability_locus(rotor, fit(), u), u_marks=np.arange(0.5, 4.0, 0.1))
    ax = cplt.axes[0, 0]
    pos = np.array([ax.transData.transform(t.xy) for t in ax.texts])
    assert 0 < len(pos) < 35
    gaps = np.hypot(*(pos[:, None] - pos[None, :]).transpose(2, 0, 1)) + 1e9 * np.eye(len(pos))
    assert gaps.min() >= 14.0
    # a stable locus has no star
    stable = plot.stability_locus_plot(rs.stability_locus(rotor, fit(), np.linspace(0.0, 2.0, 21)))
    assert not [ln for ln in stable.axes[0, 0].get_lines() if ln.get_marker() == "*"]


def test_bode_plots_say_omega_over_omega_0_and_offer_log_axes():
    """python-control labels the frequency axis rad/s; the models are nondimensional: omega / omega_0."""
    omega = np.linspace(0.9, 1.1, 41)
    resp = rs.engine_order_response(rs.Rotor(9, NU), fit(), 2.0, 1, omega)
    for make in (lambda **kw: plot.frequency_response_plot(resp, **kw), lambda **kw: plot.modal_response_plot(resp, **kw)):
        cplt = make()
        labels = [a.get_xlabel() for a in cplt.axes.flat]
        assert labels[-1] == "forcing frequency omega / omega_0" and not any("rad" in t for t in labels)
        cplt = make(xscale="log", yscale="log")
        assert cplt.axes[0, 0].get_xscale() == "log" and cplt.axes[0, 0].get_yscale() == "log"
    with pytest.raises(ValueError, match="xscale"):
        plot.frequency_response_plot(resp, xscale="logarithmic")


def test_ring_down_highlights_the_struck_blade():
    tau = np.linspace(0.0, 100.0, 401)
    resp = rs.blade_impulse_response(rs.Rotor(9, NU), fit(), 2.0, blade=3, timepts=tau)
    cplt = plot.impulse_plot(resp)
    for a in cplt.axes.flat:
        lines = a.get_lines()[:9]
        colours = [ln.get_color() for ln in lines]
        assert colours[3] == "C3" and all(c == "0.55" for j, c in enumerate(colours) if j != 3)
        assert lines[3].get_linewidth() > 2 * lines[0].get_linewidth()
    legend = [t.get_text() for t in cplt.axes[-1, 0].get_legend().get_texts()]
    assert legend == ["alpha[3] (struck)", "other blades"]


def test_indicial_response_plots_itself():
    """IndicialResponse.plot() hands off to plot.indicial_plot (it raised NotImplementedError): the drawn
    lift is the response's, its final value the steady lift."""
    from rotor_ss.aero.indicial import indicial_gust_response
    s = np.linspace(0.0, 20.0, 41)
    r = indicial_gust_response(rs.IsolatedAirfoil(), s)
    cplt = r.plot()
    assert isinstance(cplt, control.ControlPlot) and cplt.axes.shape == (2, 1)
    lift = cplt.axes[0, 0].get_lines()[0]
    np.testing.assert_array_equal(lift.get_ydata(), np.real(r.lift))
    assert cplt.axes[0, 0].get_lines()[1].get_ydata()[0] == pytest.approx(np.real(r.final[0]))
    assert "s = U t / b" in cplt.axes[1, 0].get_xlabel()
