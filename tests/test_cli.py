"""The rotor-ss command: the main job (demo), the DESIGN.md contract of `rotor-ss flutter --json`, the other
subcommands, --help in the documents' terms, and errors (one line, exit status 2, nothing half-written)."""

import copy
import json
import math
import os
import pathlib
import signal
import sys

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


_TUNED_FLUTTER = []


def tuned_flutter_json(capsys):
    """`rotor-ss flutter --json` of the thesis's rotor (the defaults), run once for the tests that read it: the
    same command gives the same output, and each test gets its own copy."""
    if not _TUNED_FLUTTER:
        _TUNED_FLUTTER.append(run_json(capsys, "flutter"))
    return copy.deepcopy(_TUNED_FLUTTER[0])


# ------------------------------------------------------------------------------------ demo
CONSOLE_SCRIPT = pathlib.Path(sys.executable).with_name("rotor-ss")
#: `rotor-ss demo` as the README runs it: the installed entry point (or, without one, the same main()), in a
#: fresh interpreter and a folder of its own
CLI_MAIN = ROOT / "tests" / "cli_main.py"
DEMO_JOB = background.Job(((str(CONSOLE_SCRIPT),) if CONSOLE_SCRIPT.exists() else (sys.executable, str(CLI_MAIN)))
                          + ("demo", "--out", "{folder}/out"), timeout=180)


def test_demo_prints_the_flutter_table_and_writes_its_figures():
    """The README's main job: tuned, one blade and alternate 5 % flutter of the thesis's rotor, with figures, run
    as the README runs it (the installed console script, a fresh interpreter, beside the other tests)."""
    done = background.result("rotor-ss demo", DEMO_JOB)
    status, out, err, out_dir = done.process.returncode, done.process.stdout, done.process.stderr, done.folder / "out"
    print(out)
    assert status == 0, err
    assert "Traceback" not in err
    for name in ("tuned", "one blade", "alternate"):
        assert name in out
    assert "u_bar" in out and "k" in out
    # the tuned flutter point of the least-squares model, 1 nodal diameter forward, and the thesis's changes
    # beside the toolkit's
    tuned = next(line for line in out.splitlines() if line.startswith("tuned ")).split()
    assert tuned[1][:5] == "2.478" and tuned[2][:5] == "0.393" and tuned[4:7] == ["1", "forward", "+40"], tuned
    assert "+19%/-18%" in out and "+61%/-40%" in out
    figures = sorted(p.name for p in out_dir.iterdir())
    assert figures == sorted(["flutter_locus_tuned.png", "flutter_locus_one_blade.png", "flutter_locus_alternate.png",
                              "flutter_modes.png", "flutter_vs_alternate_mistuning.png"])
    for name in figures:
        data = (out_dir / name).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000
    assert not [p for p in done.folder.iterdir() if p.name.startswith(".rotor_ss_")]      # no temporary left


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


def test_demo_with_divergence_instead_of_flutter():
    """Regression: Theodorsen's isolated airfoils about midchord diverge (frequency zero, k = 0) near
    u_bar = sqrt(nu / (2 A_D(0))) = 9.28; the demo's change of k against the tuned rotor is then undefined
    (it divided by k = 0 and crashed), and is reported as null / '-'."""
    d = background_json("demo", "--no-figures", "--aero", "theodorsen", "--json")
    rows = {r["case"]: r for r in d["flutter"]}
    assert all(r["kind"] == "divergence" and r["k_change"] is None for r in rows.values())
    assert rows["tuned"]["u_bar"] == pytest.approx(np.sqrt(86.2 / (2 * 0.5)), rel=2e-3)
    assert rows["one blade"]["u_bar_change"] == pytest.approx(0.0, abs=1e-9)   # stiffness unchanged (3-24)
    status, out, err, _ = background_run("demo", "--no-figures", "--aero", "theodorsen")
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


#: The slower commands of some tests, run beside the other tests (tests/background.py) in the scripts' shared
#: interpreter as `rotor-ss ...` runs them (tests/cli_main.py); each test reads its runs with ``background_run``.
BACKGROUND_RUNS = {
    "test_demo_with_divergence_instead_of_flutter": [("demo", "--no-figures", "--aero", "theodorsen", "--json"),
                                                     ("demo", "--no-figures", "--aero", "theodorsen")],
    "test_flutter_blades_option_and_exact_check": [("flutter", "--blades", "5", "--mistuning", "one", "--exact",
                                                    "--figure", "{folder}/locus.png", "--json"),
                                                   ("flutter", "--mistuning", "alternate")],
    "test_flutter_mach_json_carries_mach_and_the_side_of_the_nearest_resonance": [
        ("flutter", "--mach", "0.5", "--u-min", "2", "--u-max", "5", "--json")],
    "test_forced_and_impulse_mach_fit_the_window_about_their_frequency": [
        ("forced", "--mach", "0.5", "--u-bar", "4", "--points", "101", "--json"),
        ("forced", "--mach", "0.5", "--u-bar", "3.3", "--points", "401", "--json"),
        ("impulse", "--mach", "0.5", "--u-bar", "4", "--points", "200", "--tau-max", "100", "--json"),
        ("impulse", "--mach", "0.5", "--u-bar", "3.3", "--points", "200", "--tau-max", "100", "--json"),
        ("forced", "--mach", "0.5", "--u-bar", "2.4")],
    "test_demo_mach_tuned_and_mistuned_by_both_routes": [
        ("demo", "--mach", "0.5", "--blades", "3", "--no-figures", "--u-min", "2", "--u-max", "8", "--json")],
    "test_flutter_exact_divergence_tells_one_story": [("flutter", "--stagger", "0", "--exact")],
    "test_figure_path_written_is_the_path_printed": [
        ("impulse", "--points", "200", "--tau-max", "50", "--figure", "{folder}/adir"),
        ("impulse", "--points", "200", "--tau-max", "50", "--figure", "{folder}/b.svg", "--json"),
        ("impulse", "--figure", "{folder}")],
}
FIGURE_RUNS = BACKGROUND_RUNS["test_figure_path_written_is_the_path_printed"]


def _cli_job(argv):
    return background.Job((sys.executable, str(CLI_MAIN), *argv),
                          env={"ROTOR_SS_PROGRESS": "0"}, timeout=300, script=True)


def background_run(*argv):
    """`rotor-ss argv...` as run in the background: (exit status, stdout, stderr, its folder)."""
    done = background.result("rotor-ss " + " ".join(argv), _cli_job(argv))
    return done.process.returncode, done.process.stdout, done.process.stderr, done.folder


def background_json(*argv):
    """The one JSON object of a background run (``--json`` given), parsed strictly, its status 0."""
    status, out, err, _ = background_run(*argv)
    assert status == 0, err
    return json.loads(out, parse_constant=_no_nan)


def background_jobs(items):
    """The README's main job, the signalled reports and the slower commands, beside the other tests
    (tests/background.py)."""
    names = {item.originalname for item in items}
    jobs = {}
    if "test_demo_prints_the_flutter_table_and_writes_its_figures" in names:
        jobs["rotor-ss demo"] = DEMO_JOB
    if "test_signals_during_reproduce_leave_no_debris" in names:
        jobs["signals during reproduce"] = SIGNAL_JOB
    for test, runs in BACKGROUND_RUNS.items():
        if test in names:
            jobs.update({"rotor-ss " + " ".join(argv): _cli_job(argv) for argv in runs})
    return jobs


# ------------------------------------------------------------------------------------ flutter
def test_flutter_json_contract_defaults_are_the_thesis_rotor(capsys):
    """DESIGN.md: `rotor-ss flutter --json` prints one JSON object with at least u_bar, k, nodal_diameter,
    direction; defaults the thesis's nine-blade case (first mode to flutter: 40 deg forward, Section 3.2)."""
    d = tuned_flutter_json(capsys)
    for key in ("u_bar", "k", "nodal_diameter", "direction"):
        assert key in d
    assert d["nodal_diameter"] == 1 and d["direction"] == "forward"
    assert d["u_bar"] == pytest.approx(2.4782, abs=2e-3) and d["k"] == pytest.approx(d["frequency"] / d["u_bar"])
    assert d["config"]["rotor"]["blades"] == 9 and d["config"]["aero"]["stagger_deg"] == 45.0
    assert d["warnings"] == []                                   # every --json output carries its warnings


@pytest.mark.parametrize("mistuning, nd", [("one", 2), ("alternate", 1)])
def test_flutter_mistuning_options(capsys, mistuning, nd):
    tuned = tuned_flutter_json(capsys)
    d = run_json(capsys, "flutter", "--mistuning", mistuning, "--level", "0.05")
    assert d["nodal_diameter"] == nd and d["direction"] == "forward"
    assert d["u_bar"] > tuned["u_bar"] and d["k"] < tuned["k"]


def test_flutter_blades_option_and_exact_check():
    argv = ("flutter", "--blades", "5", "--mistuning", "one", "--exact", "--figure", "{folder}/locus.png", "--json")
    d = background_json(*argv)
    assert d["config"]["rotor"]["blades"] == 5
    assert abs(d["u_bar"] / d["exact"]["u_bar"] - 1) < 0.003
    assert (background_run(*argv)[3] / "locus.png").read_bytes()[:4] == b"\x89PNG"
    status, out, err, _ = background_run("flutter", "--mistuning", "alternate")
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
    assert tuned["stable"] is True and tuned["unstable_reason"] is None and tuned["warnings"] == []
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


# ------------------------------------------------------------------------------------ issue 14: honest command line
def _one_error_line(err, command):
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith(f"rotor-ss {command}: error:"), lines[0]
    return lines[0]


def _bad_values(sub, action, tmp_path):
    """Values of one option that must be refused: not a number, a negative count, NaN, an unknown choice, a
    file that is not there, a figure format that does not exist, a range that runs backwards."""
    if action.choices:
        return ["bogus"]
    if action.type is int:
        return ["x", "1.5", "-5"]
    if action.type is float:
        return ["x", "nan"]
    blocker = tmp_path / "a_file"
    blocker.write_text("not a folder")
    by_dest = {"config": ["no/such/rotor.toml"], "check": ["no/such/rotor.toml"],
               "figure": [str(tmp_path / "new" / "f.xyz"), str(blocker / "f.png")],
               "csv": [str(blocker / "t.csv")], "out": [str(blocker / "out")], "types": ["Q"]}
    if action.dest.startswith("map_"):
        return ["2:1:0.1", "a:b"]
    return by_dest[action.dest]


def _options():
    """(subcommand, option action) for every option that takes a value, of every subcommand."""
    import argparse
    parser = cli.build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    for name, p in sub.choices.items():
        for action in p._actions:
            if action.option_strings and action.nargs != 0:
                yield name, action


def test_every_bad_option_value_gives_one_line_and_status_2(capsys, tmp_path):
    """Issue 14: argparse printed a usage block of 4-11 lines before the error. For every option of every
    subcommand a bad value (and a missing one) prints exactly one line on stderr, nothing on stdout, exits 2
    and writes nothing."""
    checked = set()
    for sub, action in _options():
        option = action.option_strings[0]
        argv_list = [[sub, option, value] for value in _bad_values(sub, action, tmp_path)] + [[sub, option]]
        if sub == "coefficients" and option == "--k":
            argv_list.append([sub, "--k", "0.1", "nan"])
        for argv in argv_list:
            status, out, err = run(capsys, *argv)
            assert status == 2 and out == "", (argv, status, out[:200])
            _one_error_line(err, sub)
            checked.add((sub, option))
        assert sorted(p.name for p in tmp_path.iterdir()) == ["a_file"], argv   # nothing written
    subs = {s for s, _ in checked}
    assert subs == {"demo", "coefficients", "fit", "flutter", "forced", "impulse", "map", "reproduce", "config"}
    assert len(checked) > 60


def test_every_warning_reaches_stderr_and_json_with_a_stability_flag(capsys):
    """Issue 14: `forced --u-bar 4` (above the flutter speed 2.48) printed a peak and a half-power damping and
    dropped the library's warning. Now the warning is on stderr (category: message) and in --json, the output
    says "stable": false with the reason, no half-power damping is given, and the exit status is 1 (a result
    printed that is not a valid answer; cli module docstring)."""
    status, out, err = run(capsys, "forced", "--u-bar", "4", "--points", "41", "--json")
    d = json.loads(out)
    assert status == 1
    assert d["stable"] is False and "flutters at u_bar = 4" in d["unstable_reason"]
    assert "half_power_damping" not in d
    assert any(w["category"] == "RuntimeWarning" and "no steady state" in w["message"] for w in d["warnings"])
    lines = err.strip().splitlines()
    assert lines and all(ln.startswith("rotor-ss forced: warning: ") for ln in lines)
    assert len(lines) == len(d["warnings"])                       # one line each, no repeats
    status, out, err = run(capsys, "forced", "--u-bar", "4", "--points", "41")
    assert status == 1 and "NOT A STEADY STATE" in out and "half-power damping: not available" in out
    # below the flutter speed: stable, status 0
    status, out, err = run(capsys, "forced", "--u-bar", "2", "--points", "41")
    assert status == 0 and "NOT A STEADY STATE" not in out


def test_impulse_above_flutter_is_flagged_but_valid(capsys):
    """A growing ring-down is a correct time response: flagged (stable false, a warning), status 0."""
    status, out, err = run(capsys, "impulse", "--u-bar", "4", "--points", "200", "--tau-max", "50", "--json")
    d = json.loads(out)
    assert status == 0 and d["stable"] is False and d["decay_rate"] < 0
    assert "response grows" in err and len(err.strip().splitlines()) == 1


def test_a_convergence_warning_changes_the_exit_status(capsys, monkeypatch):
    """Unconverged numbers (a ConvergenceWarning, e.g. Whitehead's series) are printed with the warning and
    exit status 1, never silently with 0."""
    import warnings

    import rotor_ss as rs
    real = rs.find_flutter

    def unconverged(*args, **kwargs):
        warnings.warn("series not converged: estimated error 1e-2", rs.ConvergenceWarning)
        warnings.warn("series not converged: estimated error 1e-2", rs.ConvergenceWarning)   # shown once
        return real(*args, **kwargs)
    monkeypatch.setattr(rs, "find_flutter", unconverged)
    status, out, err = run(capsys, "flutter", "--json")
    assert status == 1
    assert json.loads(out)["warnings"] == [{"category": "ConvergenceWarning",
                                            "message": "series not converged: estimated error 1e-2"}]
    assert err.strip() == "rotor-ss flutter: warning: series not converged: estimated error 1e-2 [ConvergenceWarning]"


@pytest.mark.parametrize("argv, fragment", [
    (["forced", "--points", "1000000000"], "--points"),                 # was killed at 24 GB
    (["impulse", "--points", "3000000"], "GB of memory"),                # GB of states (--force, or not at all)
    (["flutter", "--blades", "100000"], "--blades"),
    (["flutter", "--blades", "200"], "pass --force"),                   # 1000 states: hours of eigenvalues
    (["demo", "--blades", "100", "--no-figures"], "pass --force"),
    (["coefficients", "--k", "5000"], "k must be at most"),             # the library's bound, in one line
    (["coefficients", "--blades", "9999", "--k", *["0.5"] * 20], "pass --force"),
    (["map", "--stagger", "0:60:5", "--workers", "100000"], "--workers"),   # a fork bomb before
])
def test_work_beyond_sane_limits_is_refused_before_it_starts(capsys, argv, fragment):
    """Issue 14: no upper bounds. Each of these is refused at once, in one line, with status 2."""
    status, out, err = run(capsys, *argv)
    assert status == 2 and out == ""
    assert fragment in _one_error_line(err, argv[0])


def test_limits_force_and_the_machine_bound():
    """--force lifts the soft limits, never the memory of the machine."""
    from rotor_ss.app import limits
    big_time = limits.Work(1e6, 1e6, "test")
    with pytest.raises(limits.WorkError, match="--force"):
        limits.check(big_time)
    limits.check(big_time, force=True)
    with pytest.raises(limits.WorkError, match="more than this machine can hold"):
        limits.check(limits.Work(1.0, 10 * limits.hard_bytes(), "test"), force=True)
    from rotor_ss.app.config import default_case
    base = limits.estimate("flutter", default_case(), None)
    assert base.seconds < 10                                             # the default jobs are not refused
    bigger = limits.estimate("flutter", default_case().replace({"rotor.blades": 90}), None)
    assert bigger.seconds > 100 * base.seconds                          # n^3 growth of the eigenvalues


def test_config_check_refuses_absurd_sizes(capsys, tmp_path):
    path = tmp_path / "rotor.toml"
    path.write_text("[rotor]\nblades = 100000000000000000000\n")
    status, out, err = run(capsys, "config", "--check", str(path))
    assert status == 2 and f"{path}:2: key 'rotor.blades' must be <= 10000" in _one_error_line(err, "config")


def test_figure_path_written_is_the_path_printed():
    """`--figure adir` wrote adir.png but said adir: the printed (and --json) path is the file written."""
    status, out, err, folder = background_run(*FIGURE_RUNS[0])
    assert status == 0, err
    assert f"figure written to {folder / 'adir'}.png" in out
    assert (folder / "adir.png").read_bytes()[:4] == b"\x89PNG" and not (folder / "adir").exists()
    d = background_json(*FIGURE_RUNS[1])
    folder = background_run(*FIGURE_RUNS[1])[3]
    assert d["figure"] == str(folder / "b.svg") and (folder / "b.svg").exists()
    status, out, err, _ = background_run(*FIGURE_RUNS[2])                        # a directory
    assert status == 2 and "is a directory" in _one_error_line(err, "impulse")


def test_a_failing_figure_leaves_no_folder_and_no_temporary(capsys, tmp_path, monkeypatch):
    """A failing `--figure new/sub/x.xyz` left an empty new/: an unknown format is refused before the work,
    and a figure that fails while drawn leaves neither the folders it would have made nor a temporary file."""
    status, out, err = run(capsys, "impulse", "--figure", str(tmp_path / "new" / "sub" / "x.xyz"))
    assert status == 2 and "'.xyz' is not a figure format" in _one_error_line(err, "impulse")
    from rotor_ss import plot

    def broken(*args, **kwargs):
        raise ValueError("broken figure")
    monkeypatch.setattr(plot, "impulse_plot", broken)
    status, out, err = run(capsys, "impulse", "--points", "100", "--tau-max", "20",
                           "--figure", str(tmp_path / "new" / "sub" / "x.png"))
    assert status == 2 and "broken figure" in _one_error_line(err, "impulse")
    assert list(tmp_path.iterdir()) == []


def test_a_demo_failing_half_way_leaves_nothing(capsys, tmp_path, monkeypatch):
    """`demo --out rep` failing at its fourth figure left three figures in rep/: the figures are written into a
    hidden directory beside rep/ and moved into place in one step only when all are written."""
    from rotor_ss import plot

    def broken(*args, **kwargs):
        raise ValueError("broken flutter-mode figure")
    monkeypatch.setattr(plot, "flutter_mode_plot", broken)
    status, out, err = run(capsys, "demo", "--blades", "3", "--out", str(tmp_path / "new" / "rep"))
    assert status == 2 and "broken flutter-mode figure" in _one_error_line(err, "demo")
    assert list(tmp_path.iterdir()) == []                              # no rep/, no new/, no temporary


def test_atomic_directory_all_or_nothing(tmp_path, monkeypatch):
    """rotor_ss.app.output.AtomicDirectory: into a new directory in one rename; into an existing one the
    files that were replaced come back when a move fails half way."""
    from rotor_ss.app import output
    target = tmp_path / "a" / "b"
    with pytest.raises(RuntimeError):
        with output.AtomicDirectory(target) as out:
            for name in ("1.txt", "2.txt", "3.txt"):
                out.path(name).write_text(name)
            raise RuntimeError("half way")
    assert list(tmp_path.iterdir()) == []
    with output.AtomicDirectory(target) as out:
        for name in ("1.txt", "2.txt"):
            out.path(name).write_text("old " + name)
    assert sorted(p.name for p in target.iterdir()) == ["1.txt", "2.txt"]
    assert oct(target.stat().st_mode & 0o777) != oct(0o700)           # not the temporary's private mode
    real, calls = os.replace, []

    def failing(src, dst):
        calls.append(dst)
        if len(calls) == 4:                                            # after two files were moved in
            raise OSError("disk full")
        return real(src, dst)
    monkeypatch.setattr(output.os, "replace", failing)
    with pytest.raises(OSError, match="disk full"):
        with output.AtomicDirectory(target) as out:
            for name in ("1.txt", "2.txt", "3.txt"):
                out.path(name).write_text("new " + name)
    monkeypatch.undo()
    assert sorted(p.name for p in target.iterdir()) == ["1.txt", "2.txt"]
    assert [(target / n).read_text() for n in ("1.txt", "2.txt")] == ["old 1.txt", "old 2.txt"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a"] and sorted(p.name for p in (tmp_path / "a").iterdir()) == ["b"]


_SIGNAL_DRIVER = """
import json, os, pathlib, signal, sys, time, traceback
# a shell that started the suite in the background set SIGINT to ignored, and children inherit that (the CLI
# then rightly leaves Ctrl-C alone); a handler here is reset to the default in the children
signal.signal(signal.SIGINT, signal.default_int_handler)
os.environ.update(MPLBACKEND="Agg", ROTOR_SS_PROGRESS="0")
from rotor_ss.app import cli          # imported once: each report runs in a forked copy of this interpreter
base = pathlib.Path(sys.argv[1])
jobs = {}
for name in ("SIGTERM", "SIGHUP", "SIGINT"):
    folder = base / name
    folder.mkdir()
    err = base / (name + ".stderr")
    pid = os.fork()
    if pid == 0:                      # the child: `rotor-ss reproduce --out folder/report` run in folder
        code = 1
        try:
            os.chdir(folder)
            os.dup2(os.open(os.devnull, os.O_WRONLY), 1)
            os.dup2(os.open(err, os.O_WRONLY | os.O_CREAT), 2)
            code = cli.main(["reproduce", "--out", str(folder / "report")])
        except SystemExit as exc:
            code = exc.code if isinstance(exc.code, int) else 1
        except BaseException:
            traceback.print_exc()
        finally:
            sys.stderr.flush()
            os._exit(code)
    jobs[name] = (folder, pid, err)
pending, early, status, deadline = dict(jobs), {}, {}, time.monotonic() + 150
while pending and time.monotonic() < deadline:
    for name, (folder, pid, err) in list(pending.items()):
        if any(p.name.startswith(".rotor_ss_") for p in folder.iterdir()):
            os.kill(pid, getattr(signal, name))              # once the report's temporary directory exists
            del pending[name]
        else:
            done, st = os.waitpid(pid, os.WNOHANG)
            if done:
                early[name], status[name] = True, os.waitstatus_to_exitcode(st)
                del pending[name]
    time.sleep(0.05)
result = {}
for name, (folder, pid, err) in jobs.items():
    if name in pending:
        os.kill(pid, signal.SIGKILL)
    if name not in status:
        status[name] = os.waitstatus_to_exitcode(os.waitpid(pid, 0)[1])
    result[name] = {"signalled": name not in pending and name not in early, "status": status[name],
                    "stderr": err.read_text()[-3000:], "left": sorted(p.name for p in folder.iterdir())}
print(json.dumps(result))
"""
SIGNAL_JOB = background.Job((sys.executable, "-c", _SIGNAL_DRIVER, "{folder}"), timeout=300)


def test_signals_during_reproduce_leave_no_debris():
    """SIGTERM or SIGHUP during `reproduce` left a hidden temporary directory beside the output, and SIGINT
    printed a long traceback. Each now prints one line, exits with 128 + the signal number and leaves the
    folder as it was (three copies of one interpreter that imported the CLI, forked and signalled once the
    report's temporary directory exists; run beside the other tests, tests/background.py)."""
    done = background.result("signals during reproduce", SIGNAL_JOB).process
    assert done.returncode == 0, done.stderr[-3000:]
    result = json.loads(done.stdout)
    for name, r in result.items():
        sig = getattr(signal, name)
        assert r["signalled"], (name, r["stderr"])
        assert r["status"] == 128 + sig, (name, r)
        assert r["stderr"].strip() == f"rotor-ss reproduce: interrupted ({name}); no output written", r["stderr"]
        assert r["left"] == [], (name, r["left"])


# ------------------------------------------------------------------------------------ compressible (issue 11)
AERO_SUBCOMMANDS = ("demo", "coefficients", "fit", "flutter", "forced", "impulse")


def _k_res(beta_deg, mach=0.5, gap_chord=1.0, stagger_deg=45.0):
    """DESIGN.md / docs/theory.md (C16): the resonance of the wave beta, typed here independently of the code."""
    xi, beta = math.radians(stagger_deg), math.radians(beta_deg)
    r = math.sqrt(1 - mach ** 2 * math.cos(xi) ** 2)
    return max(beta / (2 * mach * gap_chord) * (-mach * math.sin(xi) + s * r) for s in (1, -1))


@pytest.mark.parametrize("sub", AERO_SUBCOMMANDS)
def test_mach_option_on_every_subcommand_that_takes_aerodynamics(capsys, sub):
    """--mach on every subcommand with aerodynamics (and only there), validated before any work:
    0 <= M < 1, one line naming --mach and what is allowed, status 2."""
    with pytest.raises(SystemExit):
        cli.main([sub, "--help"])
    assert "--mach" in capsys.readouterr().out
    extra = ["--no-figures"] if sub == "demo" else []
    for bad, fragment in (("1.2", "must be < 1: only subsonic flow is covered"), ("-0.1", "must be >= 0"),
                          ("nan", "must be finite")):
        status, out, err = run(capsys, sub, "--mach", bad, *extra)
        lines = err.strip().splitlines()
        assert status == 2 and out == "" and len(lines) == 1, err
        assert lines[0].startswith(f"rotor-ss {sub}: error: --mach (key 'aero.mach')") and fragment in lines[0]


def test_mach_option_is_not_offered_without_aerodynamics(capsys):
    for sub in ("reproduce", "config"):
        with pytest.raises(SystemExit):
            cli.main([sub, "--help"])
        assert "--mach" not in capsys.readouterr().out


def test_flutter_mach_json_carries_mach_and_the_side_of_the_nearest_resonance():
    """`rotor-ss flutter --mach 0.5 --json` (issue 11): the thesis rotor at M = 0.5 flutters in the 80 deg
    forward wave at u_bar 3.479 (the frequency-domain route with the exact coefficients), below that wave's
    resonance k = 0.8124 of (C16); the StateSpace route (windowed fit, error <= 1e-3) agrees within 0.5 %."""
    d = background_json("flutter", "--mach", "0.5", "--u-min", "2", "--u-max", "5", "--json")
    assert d["mach"] == 0.5 and d["kind"] == "flutter" and d["method"] == "frequency-domain"
    assert d["interblade_phase_deg"] == pytest.approx(80.0) and d["direction"] == "forward"
    assert d["resonance"]["beta_deg"] == pytest.approx(80.0) and d["resonance"]["mode"] == 0
    assert d["resonance"]["k"] == pytest.approx(_k_res(80.0), rel=1e-10)
    assert d["resonance_side"] == "below" and d["k"] < d["resonance"]["k"]
    assert 3.4 < d["u_bar"] < 3.6
    assert d["state_space_fit"]["max_error"] <= 1e-3
    assert abs(d["state_space"]["u_bar"] / d["u_bar"] - 1) < 5e-3 and abs(d["state_space_vs_persistent"]) < 5e-3
    assert d["config"]["aero"]["mach"] == 0.5


def test_coefficients_mach_is_prandtl_glauert_at_k_0(capsys):
    """--mach selects the subsonic cascade: at k = 0 its loads are Whitehead's for the stretched row
    s' sin xi' = s sin xi, s' cos xi' = sqrt(1 - M^2) s cos xi, divided by sqrt(1 - M^2) (issue 11)."""
    import rotor_ss as rs
    d = run_json(capsys, "coefficients", "--mach", "0.5", "--k", "0", "--blades", "3")
    assert d["model"] == "subsonic" and d["mach"] == 0.5
    b = math.sqrt(1 - 0.25)
    xi = math.radians(45.0)
    s_sin, s_cos = math.sin(xi), b * math.cos(xi)
    stretched = rs.WhiteheadCascade(math.hypot(s_sin, s_cos), math.degrees(math.atan2(s_sin, s_cos)))
    A = np.asarray(d["A_plus"])[0, 1, ..., 0] + 1j * np.asarray(d["A_plus"])[0, 1, ..., 1]
    np.testing.assert_allclose(A, stretched.coefficients(0.0, 2 * np.pi / 3, axis=0.0) / b, atol=1e-6)


def test_fit_mach_names_the_resonances_it_crosses_on_stderr(capsys):
    """The fit over 0 <= k <= 1 at M = 0.5 (here the three-point one) crosses the cusps of +-40 and 80 deg (C16): the JSON lists them
    and the AcousticResonanceWarning reaches stderr."""
    status, out, err = run(capsys, "fit", "--mach", "0.5", "--fit", "three-point", "--json")
    assert status == 0
    d = json.loads(out, parse_constant=_no_nan)
    crossed = {round(r["beta_deg"]): r["k"] for r in d["resonances"]}
    assert set(crossed) == {40, -40, 80}
    for beta, k in crossed.items():
        assert k == pytest.approx(_k_res(beta), rel=1e-10)
    assert all(r["fit_error"] > 1e-3 for r in d["resonances"])
    assert "warning: the transient fit over k = [0, 1] crosses acoustic resonances" in err
    assert "beta = 40 deg, mode m = 0 resonates at k = 0.406216" in err


def test_forced_and_impulse_mach_fit_the_window_about_their_frequency():
    """forced / impulse at M = 0.5 fit on the resonance-free window about k = omega / u_bar (docs/theory.md
    (C23)): the window holds k and keeps 25 % from every resonance of the rotor's waves; the half-power
    damping (4-15) matches the eigenvalue damping of the forced mode. Where k sits on a cusp the error
    names the resonance and the nearest --u-bar that keeps clear. The impulse ring-down decays below the
    flutter speed of M = 0.5 (u_bar 3.479) and grows above it."""
    status, out, err, _ = background_run("forced", "--mach", "0.5", "--u-bar", "4", "--points", "101", "--json")
    d = json.loads(out, parse_constant=_no_nan)
    assert status == 1 and d["stable"] is False       # above the flutter speed 3.479: no steady state (issue 14)
    lo, hi = d["fit"]["k_range"]
    assert d["mach"] == 0.5 and lo <= 0.25 <= hi and d["fit"]["max_error"] <= 1e-3
    assert hi <= 0.75 * _k_res(40.0) + 1e-12
    d = background_json("forced", "--mach", "0.5", "--u-bar", "3.3", "--points", "401", "--json")    # below it
    assert d["stable"] is True and abs(d["half_power_damping"] / d["eigenvalue_damping"] - 1) < 0.15
    # the ring-down decays below the flutter speed 3.479 of M = 0.5 and grows above it
    d = background_json("impulse", "--mach", "0.5", "--u-bar", "4", "--points", "200", "--tau-max", "100", "--json")
    assert d["mach"] == 0.5 and d["fit"]["k_range"] == [lo, hi] and d["decay_rate"] < 0
    d = background_json("impulse", "--mach", "0.5", "--u-bar", "3.3", "--points", "200", "--tau-max", "100",
                        "--json")
    assert d["fit"]["k_range"][0] <= 1 / 3.3 <= d["fit"]["k_range"][1] and d["decay_rate"] > 0
    status, out, err, _ = background_run("forced", "--mach", "0.5", "--u-bar", "2.4")
    assert status == 2 and out == "" and len(err.strip().splitlines()) == 1
    assert "acoustic resonance beta = 40 deg" in err and "nearest --u-bar" in err


def test_demo_mach_tuned_and_mistuned_by_both_routes():
    """demo --mach: the three rotors at M = 0.5 (here N = 3, whose waves 0, +-120 deg flutter in the forward
    120 deg one); the frequency-domain and StateSpace routes agree within 0.5 % and mistuning raises the flutter
    speed (thesis Section 3.3)."""
    d = background_json("demo", "--mach", "0.5", "--blades", "3", "--no-figures", "--u-min", "2", "--u-max", "8",
                        "--json")
    rows = {r["case"]: r for r in d["flutter"]}
    assert d["mach"] == 0.5 and set(rows) == {"tuned", "one blade", "alternate"}
    for r in rows.values():
        assert r["kind"] == "flutter" and r["mach"] == 0.5 and r["resonance_side"] in ("below", "above")
        assert abs(r["state_space_u_bar"] / r["persistent_u_bar"] - 1) < 5e-3
    assert rows["tuned"]["interblade_phase_deg"] == pytest.approx(120.0)
    assert rows["one blade"]["u_bar"] > rows["tuned"]["u_bar"]


def test_flutter_exact_divergence_tells_one_story():
    """`flutter --stagger 0 --exact`: both routes find the divergence (k = 0); the text compared the two k by
    dividing by the exact k = 0 (a ZeroDivisionError after half the output). The changes are '-' where undefined."""
    status, out, err, _ = background_run("flutter", "--stagger", "0", "--exact")
    assert status == 0, err
    assert "divergence (frequency zero) at u_bar" in out
    line = next(ln for ln in out.splitlines() if "exact coefficients" in ln)
    assert "divergence at u_bar = " in line and line.endswith(", -)")
