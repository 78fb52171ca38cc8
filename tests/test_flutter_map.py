"""Flutter maps (issue 15): a map is find_flutter at every point (the same fit, the same solver, to 1e-9), the
exact and StateSpace routes agree where the fits converge, the physics of the structural axes, determinism
whatever executor runs it (a process pool, a dask local cluster), exports, the chart, and bad input."""

import concurrent.futures as cf
import json
import sys

import numpy as np
import pytest

import rotor_ss as rs
from rotor_ss.maps import FlutterMapWarning

NU = 86.2                                # the thesis's rotor: N = 9, nu = 86.2, midchord (Section 3.2)
ROTOR = rs.Rotor(9, NU)
BETA = rs.interblade_phase_angles(9)
# a cheap three-point fit (Appendix A needs k = 0, .1, 1 only; its error is checked on the same points)
CHEAP = {"method": "three-point", "k_check": [0.0, 0.1, 1.0]}
K40 = np.geomspace(0.05, 2.0, 40)           # a coarse k grid for the exact route (its crossings are refined)
GRID = {"gap_chord": np.array([0.75, 1.0]), "stagger_deg": np.array([30.0, 45.0]),
        "elastic_axis": np.array([0.4, 0.5])}


@pytest.fixture(scope="session")
def thesis_map():
    return rs.flutter_map(ROTOR, GRID, fit_options=CHEAP, u_bar_design=2.5)


# ----------------------------------------------------------------------------- the same numbers as find_flutter
def test_map_is_find_flutter_at_every_grid_point(thesis_map):
    """Thesis rotor over s/c x stagger x axis: every point equals find_flutter of the fit the user would make there,
    fit_transient(WhiteheadCascade(s/c, xi), beta_r, axis=eta), to 1e-9 (u_bar, k, frequency), and the same nodal
    diameter and direction. The map solved each cascade once and moved it to the two axes."""
    m = thesis_map
    assert m.shape == (2, 2, 2) and m.names == ("gap_chord", "stagger_deg", "elastic_axis")
    for idx in np.ndindex(*m.shape):
        sc, st, eta = (m.coordinates[n][i] for n, i in zip(m.names, idx))
        fit = rs.fit_transient(rs.WhiteheadCascade(sc, st), BETA, axis=eta, **CHEAP)
        ref = rs.find_flutter(ROTOR, fit)
        assert ref.kind == m.kind[idx] == "flutter"
        for field in ("u_bar", "k", "frequency"):
            assert getattr(m, field)[idx] == pytest.approx(getattr(ref, field), rel=1e-9, abs=0), (idx, field)
        assert (m.nodal_diameter[idx], m.direction[idx]) == (ref.nodal_diameter, ref.direction)
        assert m.interblade_phase[idx] == pytest.approx(ref.interblade_phase, abs=1e-12)
        assert m.fit_error[idx] == pytest.approx(fit.max_error, rel=1e-9)
    # the thesis's case (s/c 1, stagger 45, midchord): forward 1-nodal-diameter flutter (Section 3.2, Figure 7)
    i = m.index(gap_chord=1.0, stagger_deg=45.0, elastic_axis=0.5)
    assert (m.nodal_diameter[i], m.direction[i]) == (1, "forward")


def test_one_fit_moved_to_every_axis_is_find_flutter_of_the_moved_fit():
    """fit_axis: each geometry is fitted once (about midchord here) and the fit moved exactly to the other axes
    (TransientAero.transfer_axis, after (2-33)); every point is find_flutter of that moved fit."""
    grid = {"gap_chord": 1.0, "stagger_deg": np.array([30.0, 45.0]), "elastic_axis": np.array([0.35, 0.5])}
    m = rs.flutter_map(ROTOR, grid, fit_options=CHEAP, fit_axis=0.5)
    for j, st in enumerate(grid["stagger_deg"]):
        fit = rs.fit_transient(rs.WhiteheadCascade(1.0, st), BETA, axis=0.5, **CHEAP)
        for i, eta in enumerate(grid["elastic_axis"]):
            ref = rs.find_flutter(ROTOR, fit.transfer_axis(eta))
            assert m.u_bar[j, i] == pytest.approx(ref.u_bar, rel=1e-9)
            assert m.fit_error[j, i] == fit.max_error
    with pytest.raises(ValueError, match="StateSpace route only"):
        rs.flutter_map(ROTOR, grid, route="exact", fit_axis=0.5)


def test_least_stable_damping_changes_sign_on_the_flutter_boundary(thesis_map):
    """Two formulations of one boundary: the damping ratio of the least-stable mode at the design speed (the
    eigenvalues of the same model at one u_bar) is negative exactly where the crossing search finds flutter below
    the design speed."""
    m = thesis_map
    below = m.u_bar < m.u_bar_design
    assert below.any() and (~below).any()                # the design speed cuts the map
    assert np.array_equal(m.least_stable_damping < 0, below)
    assert np.array_equal(m.margin < 0, below)


def test_structural_axes_obey_the_scaling_of_the_equations():
    """Without structural damping the torsion equations in tau = omega_0 t scale: gamma -> s gamma, u_bar -> s u_bar
    at the same k, so u_bar / gamma and k are constant along a frequency-ratio axis; along an inertia-ratio axis the
    flutter k is where Im A_D(k) of the fit vanishes, the same for every nu (thesis (B4) with zeta = 0), and the
    frequency follows from the real part. One cascade and one fit serve all six points."""
    grid = {"gap_chord": 1.0, "stagger_deg": 45.0, "elastic_axis": 0.5,
            "frequency_ratio": np.array([0.8, 1.0, 1.25]), "inertia_ratio": np.array([50.0, 400.0])}
    m = rs.flutter_map(ROTOR, grid, fit_options=CHEAP)
    assert m.names == ("frequency_ratio", "inertia_ratio")
    gamma = m.coordinates["frequency_ratio"][:, None]
    # (to 1e-7: the crossing kernel puts the zero of Re p at its round-off level 1e-10 max |p|, which does not scale)
    np.testing.assert_allclose(m.u_bar / gamma, np.broadcast_to((m.u_bar / gamma)[1], m.shape), rtol=1e-7)
    np.testing.assert_allclose(m.k, m.k[1, 0], rtol=1e-7)
    fit = rs.fit_transient(rs.WhiteheadCascade(1.0, 45.0), BETA, axis=0.5, **CHEAP)
    for j, nu in enumerate(m.coordinates["inertia_ratio"]):
        ref = rs.find_flutter(rs.Rotor(9, nu, 1.25), fit)
        assert m.u_bar[2, j] == pytest.approx(ref.u_bar, rel=1e-9)
    # and the frequency: gamma_F^-2 = 1 + 2 Re A_D(k_F) / (nu k_F^2) at the same k_F, so nu (gamma_F^-2 - 1) is one number
    shift = m.coordinates["inertia_ratio"] * (m.frequency[1] ** -2 - 1)
    assert shift[0] == pytest.approx(shift[1], rel=1e-6) and abs(shift[0]) > 0.1


def test_a_mistuned_pattern_is_kept_at_every_point():
    """The reference rotor's pattern (alternate 5 %, thesis (3-25)) is the pattern of every point: the map equals
    find_flutter of the mistuned rotor, and differs from the tuned one."""
    alt = rs.Rotor.alternate_mistuned(9, NU, 1.05)
    grid = {"gap_chord": 1.0, "stagger_deg": np.array([40.0, 45.0]), "elastic_axis": 0.5}
    m = rs.flutter_map(alt, grid, fit_options=CHEAP)
    tuned = rs.flutter_map(ROTOR, grid, fit_options=CHEAP)
    for j, st in enumerate(grid["stagger_deg"]):
        fit = rs.fit_transient(rs.WhiteheadCascade(1.0, st), BETA, axis=0.5, **CHEAP)
        assert m.u_bar[j] == pytest.approx(rs.find_flutter(alt, fit).u_bar, rel=1e-9)
    assert np.all(m.u_bar > tuned.u_bar * 1.01)          # alternate mistuning raises the flutter speed (Fig. 12)


# ----------------------------------------------------------------------------- two routes
@pytest.fixture(scope="module")
def two_routes():
    """The thesis's cascade at two elastic axes by both routes (each solves the cascade once for both axes; the
    StateSpace route fits once, about midchord, and moves the fit to 0.4)."""
    grid = {"gap_chord": 1.0, "stagger_deg": 45.0, "elastic_axis": np.array([0.4, 0.5])}
    ss = rs.flutter_map(ROTOR, grid, fit_options={"method": "least-squares", "lags": 3}, fit_axis=0.5, u_bar_design=2.0)
    ex = rs.flutter_map(ROTOR, grid, route="exact", k=K40, u_bar_design=2.0)
    return ss, ex


def test_exact_and_state_space_maps_agree_where_the_fits_converge(two_routes):
    """The exact frequency-domain map (no fit, thesis (B4)) and the StateSpace map with the converged fit (least
    squares, 3 lags; max fit error ~3e-4) agree within 0.5 % in u_bar and k and give the same mode, and so do their
    least-stable dampings at the design speed. Points are excluded from such a comparison where the fit is not
    converged (fit_error > 1e-3), where the StateSpace route finds divergence (k = 0: outside the k method of the
    exact route) and where the fit is spuriously unstable at low speed (unstable_at_start)."""
    ss, ex = two_routes
    assert np.all(ss.fit_error < 1e-3) and np.all(np.isnan(ex.fit_error))
    assert list(ss.kind) == list(ex.kind) == ["flutter", "flutter"]
    rel = np.abs(ss.u_bar / ex.u_bar - 1)
    print(f"\nexact vs StateSpace (LS 3 lags), axes 0.4, 0.5: u_bar {ex.u_bar} vs {ss.u_bar}, rel {rel}; least-stable "
          f"damping at u_bar = 2: {ex.least_stable_damping} vs {ss.least_stable_damping}")
    assert np.all(rel < 5e-3) and np.all(np.abs(ss.k / ex.k - 1) < 5e-3)
    assert np.array_equal(ss.nodal_diameter, ex.nodal_diameter) and np.array_equal(ss.direction, ex.direction)
    np.testing.assert_allclose(ss.least_stable_damping, ex.least_stable_damping, rtol=0.05)
    # the exact route is frequency_domain_flutter itself
    ref = rs.frequency_domain_flutter(rs.Rotor(9, NU, elastic_axis=0.4), rs.WhiteheadCascade(1.0, 45.0), k=K40)
    assert ex.u_bar[0] == pytest.approx(ref.u_bar, rel=1e-9)


def test_exact_least_stable_damping_vanishes_at_the_exact_flutter_speed(two_routes):
    """The p-k damping (thesis (B4) iterated on k = Re gamma / u_bar) is zero where the k method puts the flutter
    point, positive below it, negative above it: the exact route's boundary is one boundary."""
    from rotor_ss.maps import _least_stable_exact
    _, ex = two_routes
    cascade = rs.WhiteheadCascade(1.0, 45.0)
    u_f = float(ex.u_bar[1])
    assert abs(_least_stable_exact(ROTOR, cascade, 0.5, u_f)) < 1e-8
    assert _least_stable_exact(ROTOR, cascade, 0.5, 0.95 * u_f) > 1e-5
    assert _least_stable_exact(ROTOR, cascade, 0.5, 1.05 * u_f) < -1e-5
    # bending-torsion blades (report 001 (58), x_alpha = 0.1): the 2 x 2 p-k iteration, the same zero
    bt = rs.Rotor.bending_torsion(5, mass_ratio=300.0, radius_of_gyration=0.5, bending_frequency_ratio=0.5,
                                  static_unbalance=0.1)
    u_bt = rs.frequency_domain_flutter(bt.replace(elastic_axis=0.4), cascade, k=K40).u_bar
    assert abs(_least_stable_exact(bt, cascade, 0.4, u_bt)) < 1e-8
    assert _least_stable_exact(bt, cascade, 0.4, 0.95 * u_bt) > 1e-4 > -1e-4 > _least_stable_exact(bt, cascade, 0.4,
                                                                                                1.05 * u_bt)


# ----------------------------------------------------------------------------- executors
def test_a_process_pool_and_any_chunking_give_the_same_map(thesis_map):
    with cf.ProcessPoolExecutor(max_workers=2) as pool:
        pooled = rs.flutter_map(ROTOR, GRID, fit_options=CHEAP, u_bar_design=2.5, executor=pool, chunk_size=1)
    chunked = rs.flutter_map(ROTOR, GRID, fit_options=CHEAP, u_bar_design=2.5, chunk_size=3)
    for other in (pooled, chunked):
        for field in ("u_bar", "k", "frequency", "nodal_diameter", "direction", "kind", "least_stable_damping",
                      "fit_error"):
            assert np.array_equal(getattr(other, field), getattr(thesis_map, field), equal_nan=field != "direction" and
                                  field != "kind"), field


def test_a_dask_local_cluster_gives_the_serial_map_exactly():
    """dask.distributed: the client itself is the executor (its get_executor() is used). The cluster's workers are
    threads here (processes take 10-20 s to start on a busy machine; the process pool test above covers pickling)."""
    distributed = pytest.importorskip("dask.distributed")
    grid = {"gap_chord": np.array([0.75, 1.0]), "stagger_deg": 45.0, "elastic_axis": 0.5}
    serial = rs.flutter_map(ROTOR, grid, fit_options=CHEAP)
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False, dashboard_address=None,
                                  silence_logs=40) as cluster, distributed.Client(cluster) as client:
        remote = rs.flutter_map(ROTOR, grid, fit_options=CHEAP, executor=client)
    for field in ("u_bar", "k", "frequency", "fit_error"):
        assert np.array_equal(getattr(remote, field), getattr(serial, field)), field
    assert np.array_equal(remote.nodal_diameter, serial.nodal_diameter)


# ----------------------------------------------------------------------------- results
def test_exports_and_read_only_arrays(thesis_map, tmp_path):
    m = thesis_map
    data = json.loads(m.to_json(tmp_path / "map.json"))
    assert data["names"] == list(m.names) and np.allclose(data["u_bar"], m.u_bar)
    assert json.loads((tmp_path / "map.json").read_text())["route"] == "state-space"
    lines = m.to_csv(tmp_path / "map.csv").splitlines()
    assert lines[0].split(",")[:4] == ["gap_chord", "stagger_deg", "elastic_axis", "kind"]
    assert len(lines) == 1 + m.u_bar.size
    row = dict(zip(lines[0].split(","), lines[1].split(",")))
    assert float(row["u_bar"]) == m.u_bar[0, 0, 0] and row["direction"] == m.direction[0, 0, 0]
    rec = m.point(gap_chord=1.0, stagger_deg=45.0, elastic_axis=0.5)
    assert rec["u_bar"] == m.u_bar[1, 1, 1] and rec["nodal_diameter"] == 1
    with pytest.raises(ValueError, match="stagger_deg = 50"):
        m.point(gap_chord=1.0, stagger_deg=50.0, elastic_axis=0.5)
    with pytest.raises(ValueError):
        m.u_bar[0, 0, 0] = 1.0
    with pytest.raises(ValueError):
        m.coordinates["gap_chord"][0] = 2.0
    with pytest.raises(TypeError):
        m.coordinates["gap_chord"] = np.ones(2)
    import pickle
    again = pickle.loads(pickle.dumps(m))                 # a map travels (dask results, files)
    assert np.array_equal(again.u_bar, m.u_bar) and again.coordinates["stagger_deg"].tolist() == [30.0, 45.0]


def test_to_dataframe_needs_pandas_and_says_so(thesis_map, monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)
    with pytest.raises(ImportError, match="pandas"):
        thesis_map.to_dataframe()


def test_plot_draws_the_contour_chart_with_the_boundary(thesis_map):
    import matplotlib
    matplotlib.use("Agg")
    import control
    from rotor_ss import plot
    cplt = thesis_map.plot(select={"elastic_axis": 0.5})
    assert isinstance(cplt, control.ControlPlot)
    assert "flutter boundary u_bar = 2.5" in cplt.axes[0, 0].get_title()
    plot.save(cplt, "/dev/null") if sys.platform != "win32" else None
    with pytest.raises(ValueError, match="select"):
        thesis_map.plot()                                 # three free axes
    line = plot.flutter_map_plot(thesis_map, select={"gap_chord": 1.0, "elastic_axis": 0.5}, field="k")
    assert line.axes[0, 0].get_lines()
    matplotlib.pyplot.close("all")


# ----------------------------------------------------------------------------- bad input
@pytest.mark.parametrize("grid, match", [
    ({"gap_chord": [], "stagger_deg": 45.0, "elastic_axis": 0.5}, "grid\\['gap_chord'\\] is empty"),
    ({"gap_chord": [1.0, np.nan], "stagger_deg": 45.0, "elastic_axis": 0.5}, "gap_chord.*finite"),
    ({"gap_chord": [1.0, 0.5], "stagger_deg": 45.0, "elastic_axis": 0.5}, "strictly increasing"),
    ({"gap_chord": [1.0, 1.0], "stagger_deg": 45.0, "elastic_axis": 0.5}, "strictly increasing"),
    ({"gap_chord": [-1.0, 1.0], "stagger_deg": 45.0, "elastic_axis": 0.5}, "gap-to-chord"),
    ({"gap_chord": 1.0, "stagger_deg": [0.0, 90.0], "elastic_axis": 0.5}, "stagger"),
    ({"gap_chord": 1.0, "stagger_deg": [0.0, 30.0], "elastic_axis": 0.5, "mach": [0.0, 1.0]}, "Mach"),
    ({"gap_chord": 1.0, "stagger": [0.0, 30.0], "elastic_axis": 0.5}, "unknown grid parameter 'stagger'"),
    ({"gap_chord": 1.0, "stagger_deg": 45.0, "elastic_axis": 0.5}, "no axis"),
    ({"gap_chord": [1.0, 2.0], "stagger_deg": 45.0}, "elastic axis"),
    ({"gap_chord": [1.0, 2.0], "elastic_axis": 0.5}, "needs stagger_deg"),
    ({"gap_chord": [[1.0, 2.0]], "stagger_deg": 45.0, "elastic_axis": 0.5}, "dimension"),
])
def test_bad_grids_are_refused_naming_the_parameter(grid, match):
    with pytest.raises(ValueError, match=match):
        rs.flutter_map(ROTOR, grid)


def test_bad_types_and_options_are_refused():
    ok = {"gap_chord": [1.0, 2.0], "stagger_deg": 45.0, "elastic_axis": 0.5}
    with pytest.raises(TypeError, match="grid\\['stagger_deg'\\]"):
        rs.flutter_map(ROTOR, {**ok, "stagger_deg": True})
    with pytest.raises(TypeError, match="gap_chord"):
        rs.flutter_map(ROTOR, {**ok, "gap_chord": "0.5:2:0.1"})
    with pytest.raises(TypeError, match="grid must be a dict"):
        rs.flutter_map(ROTOR, [("gap_chord", [1.0, 2.0])])
    with pytest.raises(TypeError, match="rotor"):
        rs.flutter_map("rotor", ok)
    with pytest.raises(ValueError, match="route"):
        rs.flutter_map(ROTOR, ok, route="fast")
    with pytest.raises(ValueError, match="fit_options may not set 'axis'"):
        rs.flutter_map(ROTOR, ok, fit_options={"axis": 0.3})
    with pytest.raises(ValueError, match="StateSpace route only"):
        rs.flutter_map(ROTOR, ok, route="exact", fit_options={"lags": 2})
    with pytest.raises(ValueError, match="u_bar_range"):
        rs.flutter_map(ROTOR, ok, u_bar_range=(5.0, 1.0))
    with pytest.raises(ValueError, match="u_bar_design"):
        rs.flutter_map(ROTOR, ok, u_bar_design=-1.0)
    with pytest.raises(TypeError, match="n_scan"):
        rs.flutter_map(ROTOR, ok, n_scan=True)
    with pytest.raises(ValueError, match="a model .* not a factory"):
        rs.flutter_map(ROTOR, ok, aero=rs.IsolatedAirfoil())
    with pytest.raises(TypeError, match="aero must be a factory"):
        rs.flutter_map(ROTOR, ok, aero=3.0)


def test_an_absurd_grid_is_refused_with_its_work_estimate():
    big = {"gap_chord": np.linspace(0.5, 2.0, 300), "stagger_deg": np.linspace(0.0, 60.0, 300), "elastic_axis": 0.5}
    with pytest.raises(ValueError, match=r"90000 geometries .*CPU-hours.*max_geometries=20000"):
        rs.flutter_map(ROTOR, big)
    points = {"gap_chord": 1.0, "stagger_deg": 45.0, "elastic_axis": 0.5,
              "inertia_ratio": np.linspace(10, 100, 2000), "frequency_ratio": np.linspace(0.5, 1.5, 2000)}
    with pytest.raises(ValueError, match="4000000 flutter points"):
        rs.flutter_map(ROTOR, points)


def test_a_failing_factory_is_named_with_its_geometry():
    def broken(gap_chord, stagger_deg):
        if gap_chord > 1.5:
            raise RuntimeError("mesh generation failed")
        return rs.WhiteheadCascade(gap_chord, stagger_deg)
    grid = {"gap_chord": [1.0, 2.0], "stagger_deg": 45.0, "elastic_axis": 0.5}
    with pytest.raises(ValueError, match="factory .*broken failed at gap_chord=2, stagger_deg=45: RuntimeError: mesh"):
        rs.flutter_map(ROTOR, grid, aero=broken, fit_options=CHEAP)
    with pytest.raises(TypeError, match="no coefficients"):
        rs.flutter_map(ROTOR, grid, aero=lambda gap_chord, stagger_deg: None)


def test_a_mach_axis_uses_the_subsonic_cascade_and_mach_zero_is_whitehead():
    """mach is one more axis of the default factory: M = 0 is Whitehead's cascade (the same numbers as the
    incompressible map), M > 0 the subsonic cascade (the map equals find_flutter of SubsonicCascade's fit). The
    compressible row flutters later and in the 2-ND wave at M = 0.3 (the exact route agrees: 2.85, 2 ND)."""
    grid = {"gap_chord": 1.0, "stagger_deg": 45.0, "elastic_axis": 0.5, "mach": np.array([0.0, 0.3])}
    m = rs.flutter_map(ROTOR, grid, fit_options=CHEAP)
    incompressible = rs.flutter_map(ROTOR, {"gap_chord": 1.0, "stagger_deg": np.array([45.0]), "elastic_axis": 0.5},
                                    fit_options=CHEAP)
    assert m.u_bar[0] == incompressible.u_bar[0]
    fit = rs.fit_transient(rs.SubsonicCascade(1.0, 45.0, 0.3), BETA, axis=0.5, **CHEAP)
    ref = rs.find_flutter(ROTOR, fit)
    assert m.u_bar[1] == pytest.approx(ref.u_bar, rel=1e-9) and m.nodal_diameter[1] == ref.nodal_diameter == 2
    assert m.u_bar[1] > m.u_bar[0]


def test_an_aero_model_serves_a_structural_map():
    """Theodorsen's isolated airfoil (N = 1, no geometry): the map over the inertia ratio is find_flutter's."""
    iso = rs.IsolatedAirfoil()
    fit = rs.fit_transient(iso, [0.0], axis=0.5, **CHEAP)
    m = rs.flutter_map(rs.Rotor(1, 30.0), {"elastic_axis": 0.5, "inertia_ratio": np.array([30.0, 60.0])},
                       aero=iso, fit_options=CHEAP)
    for j, nu in enumerate((30.0, 60.0)):
        ref = rs.find_flutter(rs.Rotor(1, nu), fit)
        assert m.kind[j] == ref.kind
        np.testing.assert_allclose(m.u_bar[j], ref.u_bar, rtol=1e-9, equal_nan=True)


# ----------------------------------------------------------------------------- command line and rotor file
def test_rotor_ss_map_prints_the_map_as_json_and_draws_it(capsys, tmp_path):
    """`rotor-ss map --axis ... --gap-chord ... --figure map.png --json`: the map's arrays, the chart, a CSV; the
    numbers are find_flutter's with the same fit (the case's least-squares default replaced by --fit three-point)."""
    from rotor_ss.app import cli
    png, csv = tmp_path / "map.png", tmp_path / "map.csv"
    status = cli.main(["map", "--axis", "0.4,0.5", "--gap-chord", "0.75", "--fit", "three-point", "--u-design",
                       "2.2", "--figure", str(png), "--csv", str(csv), "--json"])
    out, err = capsys.readouterr()
    assert status == 0, err
    data = json.loads(out)
    assert data["names"] == ["elastic_axis"] and data["coordinates"]["elastic_axis"] == [0.4, 0.5]
    assert data["fixed"]["stagger_deg"] == 45.0 and data["fixed"]["gap_chord"] == 0.75
    fit = rs.fit_transient(rs.WhiteheadCascade(0.75, 45.0), BETA, axis=0.5, method="three-point")
    ref = rs.find_flutter(ROTOR, fit, (0.5, 10.0))
    assert data["u_bar"][1] == pytest.approx(ref.u_bar, rel=1e-9)
    assert (data["nodal_diameter"][1], data["direction"][1]) == (ref.nodal_diameter, ref.direction)
    assert png.stat().st_size > 1000 and len(csv.read_text().splitlines()) == 3
    status = cli.main(["map", "--gap-chord", "2:0.5:0.1", "--stagger", "45"])
    _, err = capsys.readouterr()
    assert status == 2 and "--gap-chord: the range '2:0.5:0.1' runs backwards" in err
    status = cli.main(["map", "--stagger", "45"])
    _, err = capsys.readouterr()
    assert status == 2 and "give at least one range" in err


def test_map_table_of_the_rotor_file():
    """[map] keys: ranges 'start:stop:step' (stop included), lists, values; the other parameters from [aero] and
    [rotor]; errors name the file, line and key."""
    from rotor_ss.app import config
    case = config.parse_case('[aero]\naxis = 0.4\n[map]\ngap_chord = "0.5:2:0.1"\nstagger_deg = "0:60:5"\n'
                             'inertia_ratio = [50, 100]\nroute = "exact"\n', path="r.toml")
    grid = config.map_grid(case)
    assert grid["gap_chord"].size == 16 and grid["gap_chord"][-1] == 2.0 and grid["gap_chord"][1] == 0.6
    assert grid["stagger_deg"].tolist() == list(range(0, 61, 5))
    assert grid["inertia_ratio"].tolist() == [50.0, 100.0] and grid["elastic_axis"] == 0.4
    assert case["map.route"] == "exact"
    for text, match in [('[map]\ngap_chord = "1:0.5:0.1"\n', "r.toml:2: key 'map.gap_chord'.*backwards"),
                        ('[map]\nstagger_deg = "0:90:5"\n', "r.toml:2: key 'map.stagger_deg' values must be < 90"),
                        ('[map]\ngap_chord = "0.5:2"\n', "three numbers"),
                        ('[map]\ngap_chord = "0.5:2:0"\n', "step .* must be > 0"),
                        ('[map]\ngap_chord = "a:2:0.1"\n', "'a' is not a number"),
                        ('[map]\ngap_chord = true\n', "map.gap_chord"),
                        ('[map]\nroute = "fast"\n', "map.route"),
                        ('[map]\ngap = 1\n', "unknown key 'map.gap'")]:
        with pytest.raises(config.ConfigError, match=match):
            config.parse_case(text, path="r.toml")
    assert "[map]" in config.example_toml()
    config.parse_case(config.example_toml())             # the printed file is valid


def test_ranges_hold_start_and_stop_and_step_property():
    """parse_range('start:stop:step'): strictly increasing, starts at start, ends at stop when stop is on the grid
    (within rounding) and never beyond it, equal steps; the grid check of flutter_map accepts every such axis."""
    from hypothesis import given, settings, strategies as st
    from rotor_ss.app.config import parse_range
    from rotor_ss.maps import _grid_values

    @settings(max_examples=60, deadline=None)
    @given(st.floats(0.05, 5.0), st.integers(0, 40), st.floats(0.01, 1.0))
    def check(start, count, step):
        start, step = round(start, 3), round(step, 3)
        stop = round(start + count * step, 6)
        v = parse_range(f"{start}:{stop}:{step}", "x")
        assert v[0] == pytest.approx(start) and v.size == count + 1
        assert v[-1] == pytest.approx(stop, rel=1e-9) and v[-1] <= stop * (1 + 1e-12)
        np.testing.assert_allclose(np.diff(v), step, rtol=1e-6) if v.size > 1 else None
        assert np.array_equal(_grid_values("gap_chord", v), v)
    check()
