"""The rotor-ss command: the main job (demo), the DESIGN.md contract of `rotor-ss flutter --json`, the other
subcommands, --help in the documents' terms, and errors (one line, exit status 2, nothing half-written)."""

import json
import pathlib
import sys
import time

import numpy as np
import pytest

from rotor_ss.app import cli

from . import background
from .data.thesis_tables import SECTION_3_3

ROOT = pathlib.Path(__file__).resolve().parents[1]


def run(capsys, *argv):
    status = cli.main(list(argv))
    out, err = capsys.readouterr()
    return status, out, err


def _no_nan(token):
    raise AssertionError(f"--json printed {token}, which is not JSON")


def run_json(capsys, *argv):
    """The one JSON object a subcommand prints, parsed strictly (NaN, Infinity are not JSON)."""
    status, out, err = run(capsys, *argv, "--json")
    assert status == 0, err
    return json.loads(out, parse_constant=_no_nan)


# ------------------------------------------------------------------------------------ demo
def test_demo_prints_the_flutter_table_and_writes_its_figures(capsys, tmp_path):
    """The README's main job: tuned, one blade and alternate 5 % flutter of the thesis's rotor, with figures."""
    out_dir = tmp_path / "out"
    t0 = time.perf_counter()
    status, out, err = run(capsys, "demo", "--out", str(out_dir))
    seconds = time.perf_counter() - t0
    print(out)
    assert status == 0, err
    assert seconds < 60
    for name in ("tuned", "one blade", "alternate"):
        assert name in out
    assert "u_bar" in out and "k" in out
    # the tuned flutter point of the least-squares model, and the thesis's changes beside the toolkit's
    assert "2.478" in out and "0.393" in out
    assert "+19%/-18%" in out and "+61%/-40%" in out
    figures = sorted(p.name for p in out_dir.iterdir())
    assert figures == sorted(["flutter_locus_tuned.png", "flutter_locus_one_blade.png", "flutter_locus_alternate.png",
                              "flutter_modes.png", "flutter_vs_alternate_mistuning.png"])
    for name in figures:
        data = (out_dir / name).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".rotor_ss_")]      # no temporary left


def test_demo_json(capsys, tmp_path):
    d = run_json(capsys, "demo", "--out", str(tmp_path), "--no-figures")
    rows = {r["case"]: r for r in d["flutter"]}
    assert set(rows) == {"tuned", "one blade", "alternate"}
    assert rows["tuned"]["nodal_diameter"] == 1 and rows["tuned"]["direction"] == "forward"
    assert rows["one blade"]["interblade_phase_deg"] == pytest.approx(80.0)
    for name, key in (("one blade", "one_blade_N9"), ("alternate", "alternate_N9")):
        # the thesis's own coefficients (Table 11) reproduce Section 3.3 within 2 points
        assert abs(rows[name]["table_11_u_bar_change"] - SECTION_3_3[key]["flutter_u_bar_change"]) < 0.02
        assert rows[name]["u_bar_change"] > 0 and rows[name]["k_change"] < 0
    assert not list(tmp_path.iterdir())                                               # --no-figures


def test_demo_with_divergence_instead_of_flutter(capsys):
    """Regression: Theodorsen's isolated airfoils about midchord diverge (frequency zero, k = 0) near
    u_bar = sqrt(nu / (2 A_D(0))) = 9.28; the demo's change of k against the tuned rotor is then undefined
    (it divided by k = 0 and crashed), and is reported as null / '-'."""
    d = run_json(capsys, "demo", "--no-figures", "--aero", "theodorsen")
    rows = {r["case"]: r for r in d["flutter"]}
    assert all(r["kind"] == "divergence" and r["k_change"] is None for r in rows.values())
    assert rows["tuned"]["u_bar"] == pytest.approx(np.sqrt(86.2 / (2 * 0.5)), rel=2e-3)
    assert rows["one blade"]["u_bar_change"] == pytest.approx(0.0, abs=1e-9)   # stiffness unchanged (3-24)
    status, out, err = run(capsys, "demo", "--no-figures", "--aero", "theodorsen")
    assert status == 0, err
    assert out.count("divergence") == 3


def test_json_stays_strict_json_without_a_result(capsys):
    """No flutter in the range: the numbers are null, never NaN (which json.loads would accept, but is not
    JSON)."""
    d = run_json(capsys, "flutter", "--u-max", "1")
    assert d["kind"] == "stable" and d["u_bar"] is None and d["k"] is None
    from rotor_ss.app.cli import _plain
    assert json.dumps(_plain({"a": float("nan"), "b": np.array([1.0, np.inf]), "c": np.array([1j])}),
                      allow_nan=False) == '{"a": null, "b": [1.0, null], "c": [[0.0, 1.0]]}'


CONSOLE_SCRIPT = pathlib.Path(sys.executable).with_name("rotor-ss")
CONSOLE_JOB = background.Job((str(CONSOLE_SCRIPT), "flutter", "--json"), timeout=120)


def background_jobs(items):
    """The console script's run, beside the other tests (tests/background.py)."""
    wanted = CONSOLE_SCRIPT.exists() and any(item.originalname == "test_console_script_runs" for item in items)
    return {"rotor-ss flutter --json": CONSOLE_JOB} if wanted else {}


def test_console_script_runs():
    """The installed entry point (what README and CI call)."""
    if not CONSOLE_SCRIPT.exists():
        pytest.skip(f"console script not installed next to {sys.executable}")
    res = background.result("rotor-ss flutter --json", CONSOLE_JOB).process
    assert res.returncode == 0, res.stderr
    d = json.loads(res.stdout)
    assert d["nodal_diameter"] == 1 and d["direction"] == "forward"


# ------------------------------------------------------------------------------------ flutter
def test_flutter_json_contract_defaults_are_the_thesis_rotor(capsys):
    """DESIGN.md: `rotor-ss flutter --json` prints one JSON object with at least u_bar, k, nodal_diameter,
    direction; defaults the thesis's nine-blade case (first mode to flutter: 40 deg forward, Section 3.2)."""
    d = run_json(capsys, "flutter")
    for key in ("u_bar", "k", "nodal_diameter", "direction"):
        assert key in d
    assert d["nodal_diameter"] == 1 and d["direction"] == "forward"
    assert d["u_bar"] == pytest.approx(2.4782, abs=2e-3) and d["k"] == pytest.approx(d["frequency"] / d["u_bar"])
    assert d["config"]["rotor"]["blades"] == 9 and d["config"]["aero"]["stagger_deg"] == 45.0


@pytest.mark.parametrize("mistuning, nd", [("one", 2), ("alternate", 1)])
def test_flutter_mistuning_options(capsys, mistuning, nd):
    tuned = run_json(capsys, "flutter")
    d = run_json(capsys, "flutter", "--mistuning", mistuning, "--level", "0.05")
    assert d["nodal_diameter"] == nd and d["direction"] == "forward"
    assert d["u_bar"] > tuned["u_bar"] and d["k"] < tuned["k"]


def test_flutter_blades_option_and_exact_check(capsys, tmp_path):
    figure = tmp_path / "locus.png"
    d = run_json(capsys, "flutter", "--blades", "5", "--mistuning", "one", "--exact", "--figure", str(figure))
    assert d["config"]["rotor"]["blades"] == 5
    assert abs(d["u_bar"] / d["exact"]["u_bar"] - 1) < 0.003
    assert figure.read_bytes()[:4] == b"\x89PNG"
    status, out, err = run(capsys, "flutter", "--mistuning", "alternate")
    assert status == 0 and "flutter at u_bar = 3.85" in out and "forward" in out


# ------------------------------------------------------------------------------------ other subcommands
def test_coefficients_table_and_json(capsys):
    status, out, err = run(capsys, "coefficients")
    assert status == 0 and "beta = +40.0 deg" in out and "beta = -40.0 deg" in out
    d = run_json(capsys, "coefficients", "--blades", "5", "--k", "0.1", "0.5")
    assert d["beta_deg"] == pytest.approx([0.0, 72.0, 144.0])
    assert np.asarray(d["A_plus"]).shape == (2, 3, 2, 2, 2)


def test_coefficients_axis_is_the_leading_edge_unless_given(capsys, tmp_path):
    """The tables are about the leading edge; --axis or the --config file's aero.axis moves the moments (the
    file's axis used to be ignored)."""
    assert run_json(capsys, "coefficients", "--k", "0.5")["axis"] == 0.0
    assert run_json(capsys, "coefficients", "--k", "0.5", "--axis", "0.25")["axis"] == 0.25
    path = tmp_path / "rotor.toml"
    path.write_text("[aero]\naxis = 0.35\n")
    d = run_json(capsys, "coefficients", "--k", "0.5", "--config", str(path))
    assert d["axis"] == 0.35
    import rotor_ss as rs
    A = rs.WhiteheadCascade(1.0, 45.0).coefficients(0.5, np.deg2rad(40.0), axis=0.35)
    np.testing.assert_allclose(np.asarray(d["A_plus"])[0, 1, ..., 0] + 1j * np.asarray(d["A_plus"])[0, 1, ..., 1],
                               A, atol=1e-12)


def test_subcommands_offer_only_the_options_they_use(capsys):
    """coefficients needs no blade structure or fit, fit no blade structure, demo runs every pattern itself."""
    def help_of(sub):
        with pytest.raises(SystemExit):
            cli.main([sub, "--help"])
        return capsys.readouterr().out
    text = help_of("coefficients")
    assert "--stagger" in text and "--inertia-ratio" not in text and "--lags" not in text
    text = help_of("fit")
    assert "--lags" in text and "--mistuning" not in text and "--u-max" not in text
    text = help_of("demo")
    assert "--level" in text and "--mistuning " not in text and "--seed" not in text
    assert "--mistuning" in help_of("flutter")


def test_fit_json_and_types(capsys):
    d = run_json(capsys, "fit", "--fit", "three-point")
    assert d["fit"]["method"] == "three-point" and d["fit"]["lags"] == 1
    assert np.asarray(d["B0"]).shape == (5, 2, 2)
    status, out, err = run(capsys, "fit", "--types", "AD", "--lags", "2")
    assert status == 0 and "type A" in out and "type D" in out and "G2" in out
    status, out, err = run(capsys, "fit")
    assert status == 0 and "-0.0000" not in out and " 0.0000" in out     # beta = 0 has no lag: zeros, unsigned
    status, out, err = run(capsys, "fit", "--types", "Q")
    assert status == 2 and "--types" in err


def test_forced_json(capsys):
    d = run_json(capsys, "forced", "--mistuning", "one", "--points", "201")
    assert d["nodal_diameter"] == 1 and d["direction"] == "backward"
    assert np.asarray(d["blade_amplitude"]).shape == (201, 9)
    assert d["amplification"] > 1.0                       # Section 4.1: mistuning worsens the forced response
    tuned = run_json(capsys, "forced", "--points", "201")
    assert tuned["amplification"] is None
    assert abs(tuned["half_power_damping"] / tuned["eigenvalue_damping"] - 1) < 0.15


def test_impulse_json(capsys, tmp_path):
    figure = tmp_path / "ring.png"
    d = run_json(capsys, "impulse", "--points", "500", "--tau-max", "200", "--figure", str(figure))
    y = np.asarray(d["alpha"])
    assert y.shape == (9, 500) and d["blade"] == 0
    assert int(np.argmax(d["envelope_peak"])) == 0          # the struck blade moves most
    assert d["decay_rate"] > 0 and figure.exists()


def test_config_prints_a_valid_documented_file(capsys, tmp_path):
    status, out, err = run(capsys, "config")
    assert status == 0 and "[rotor]" in out and "inertia_ratio = 86.2" in out
    path = tmp_path / "rotor.toml"
    path.write_text(out)
    status, out, err = run(capsys, "config", "--check", str(path))
    assert status == 0 and "valid" in out


def test_help_explains_the_options_in_the_documents_terms(capsys):
    for sub in ("demo", "flutter", "forced", "impulse", "fit", "coefficients", "reproduce", "config"):
        with pytest.raises(SystemExit) as exc:
            cli.main([sub, "--help"])
        assert exc.value.code == 0
        out = capsys.readouterr().out
        assert "--json" in out
    with pytest.raises(SystemExit):
        cli.main(["flutter", "--help"])
    out = capsys.readouterr().out
    for phrase in ("reduced velocity", "inertia ratio nu", "interblade phase", "(3-24)", "Section 3.3",
                   "--level", "--blades", "--mistuning", "--config"):
        assert phrase in out, phrase
    assert cli.main([]) == 2


# ------------------------------------------------------------------------------------ errors
@pytest.mark.parametrize("argv, fragment", [
    (["flutter", "--level", "-3"], "--level"),
    (["flutter", "--blades", "0"], "--blades"),
    (["flutter", "--u-min", "5", "--u-max", "2"], "u_bar_max"),
    (["flutter", "--stagger", "95"], "--stagger"),
    (["flutter", "--config", "does/not/exist.toml"], "no such file"),
    (["forced", "--omega-min", "-1"], "--omega-min"),
])
def test_bad_options_give_one_line_and_status_2(capsys, argv, fragment):
    status, out, err = run(capsys, *argv)
    assert status == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0] and lines[0].startswith(f"rotor-ss {argv[0]}: error:")
    assert out == ""


def test_unwritable_output_is_one_line_and_status_2(capsys, tmp_path):
    """Regression: an output path that cannot be made (here a file in the way) gave a traceback."""
    blocker = tmp_path / "taken"
    blocker.write_text("a file, not a directory")
    for argv in (["demo", "--out", str(blocker)], ["flutter", "--figure", str(blocker / "locus.png")]):
        status, out, err = run(capsys, *argv)
        lines = err.strip().splitlines()
        assert status == 2 and out == "" and len(lines) == 1, err
        assert lines[0].startswith(f"rotor-ss {argv[0]}: error:") and "taken" in lines[0]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["taken"]                  # no temporary left


def test_bad_config_writes_nothing(capsys, tmp_path):
    bad = tmp_path / "rotor.toml"
    bad.write_text("[rotor]\nblades = 9\n\n\n\n\ninertia_ratio = -3\n")
    out_dir = tmp_path / "out"
    status, out, err = run(capsys, "demo", "--config", str(bad), "--out", str(out_dir))
    assert status == 2
    assert err.strip() == f"rotor-ss demo: error: {bad}:7: key 'rotor.inertia_ratio' must be > 0; got -3"
    assert not out_dir.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["rotor.toml"]


def test_progress_bar_is_optional(monkeypatch):
    """tqdm (the 'progress' extra) when installed and wanted; the plain iterable otherwise, never an error."""
    import types

    from rotor_ss._progress import progress
    items = [1, 2, 3]
    assert progress(items, enable=False) is items
    monkeypatch.setitem(sys.modules, "tqdm", None)                 # not installed: import fails
    assert progress(items, enable=True) is items
    calls = []
    fake = types.ModuleType("tqdm")
    fake.tqdm = lambda iterable, **kw: calls.append(kw) or iterable
    monkeypatch.setitem(sys.modules, "tqdm", fake)
    assert list(progress(items, desc="sweep", enable=True)) == items and calls[0]["desc"] == "sweep"
    monkeypatch.setenv("ROTOR_SS_PROGRESS", "0")
    assert progress(items) is items
