"""TOML rotor files (rotor_ss.app.config): documented defaults, every pattern, and errors that name the file,
the line and the key (unknown key, wrong type, missing value, bad bounds); the command exits with status 2
and writes nothing."""

import tomllib

import numpy as np
import pytest

import rotor_ss as rs
from rotor_ss.app import cli
from rotor_ss.app.config import ConfigError, default_case, example_toml, key_lines, load_case, parse_case


def test_example_file_is_valid_toml_and_holds_the_defaults():
    text = example_toml()
    tomllib.loads(text)
    case = parse_case(text, "example.toml")
    assert case.as_dict() == default_case().as_dict()
    d = default_case()
    assert d["rotor.blades"] == 9 and d["rotor.inertia_ratio"] == 86.2 and d["aero.stagger_deg"] == 45.0
    assert d["aero.gap_chord"] == 1.0 and d["aero.axis"] == 0.5 and d["rotor.damping_ratio"] == 0.0
    # every key is documented in the printed file
    from rotor_ss.app.config import SCHEMA
    for table, keys in SCHEMA.items():
        assert f"[{table}]" in text
        for key in keys:
            assert key in text


def test_optional_keys_are_shown_with_example_values_that_work():
    """The printed file shows the optional bending-torsion keys commented out with example values (it
    showed '...', which is not TOML); uncommented, they make a valid bending-torsion rotor."""
    text = example_toml()
    assert "= ..." not in text
    lines = [ln[2:] if ln.startswith(("# mass_ratio", "# bending_frequency_ratio")) else ln
             for ln in text.splitlines()]
    rotor = parse_case("\n".join(lines), "example.toml").rotor()
    assert rotor.n_dof == 2


def test_patterns_build_the_thesis_rotors():
    """Section 3.3 through the file: (3-23)-(3-25), mistuned through the inertias."""
    one = parse_case('[mistuning]\npattern = "one"\nlevel = 0.05\n').rotor()
    ref = rs.Rotor.one_blade_mistuned(9, 86.2, 1.05)
    np.testing.assert_allclose(one.frequency_ratio, ref.frequency_ratio)
    np.testing.assert_allclose(one.inertia_ratio, ref.inertia_ratio)
    alt = parse_case('[mistuning]\npattern = "alternate"\n').rotor()
    np.testing.assert_allclose(alt.frequency_ratio, rs.Rotor.alternate_mistuned(9, 86.2, 1.05).frequency_ratio)
    stiff = parse_case('[mistuning]\npattern = "one"\nthrough = "stiffness"\n').rotor()
    np.testing.assert_allclose(stiff.inertia_ratio, 86.2)
    r1 = parse_case('[mistuning]\npattern = "random"\nlevel = 0.02\nseed = 3\n').rotor()
    r2 = parse_case('[mistuning]\npattern = "random"\nlevel = 0.02\nseed = 3\n').rotor()
    np.testing.assert_array_equal(r1.frequency_ratio, r2.frequency_ratio)
    assert abs(np.mean(r1.frequency_ratio) - 1) < 1e-12 and np.ptp(r1.frequency_ratio) > 0


def test_per_blade_values_bending_torsion_and_theodorsen():
    case = parse_case("[rotor]\nblades = 3\nfrequency_ratio = [1.0, 1.02,\n  0.98]\ndamping_ratio = 0.01\n")
    np.testing.assert_allclose(case.rotor().frequency_ratio, [1.0, 1.02, 0.98])
    bt = parse_case("[rotor]\nblades = 5\ninertia_ratio = 12.5\nmass_ratio = 50\nstatic_unbalance = 0.2\n"
                    "bending_frequency_ratio = 0.5\n[aero]\naxis = 0.35\n")
    rotor = bt.rotor()
    assert rotor.n_dof == 2 and rotor.radius_of_gyration[0] == pytest.approx(0.5)
    res = rs.find_flutter(rotor, bt.fit(), (0.1, 20.0))
    assert res.kind == "flutter"
    iso = parse_case('[rotor]\nblades = 1\n[aero]\nmodel = "theodorsen"\n')
    assert isinstance(iso.aero(), rs.IsolatedAirfoil)
    assert rs.find_flutter(iso.rotor(), iso.fit(), (0.0, 4.0)).kind == "stable"     # Section 3.1


def test_key_lines_finds_tables_dotted_keys_and_multiline_arrays():
    text = ('# comment [not a table]\n[rotor]\nblades = 9   # N\nfrequency_ratio = [\n  1.0, "]", 1.0,\n]\n'
            'inertia_ratio = 86.2\n\n[aero]\n"stagger_deg" = 45\nfit.lags = 2\n')
    lines = key_lines(text)
    assert lines[("rotor",)] == 2 and lines[("rotor", "blades")] == 3
    assert lines[("rotor", "frequency_ratio")] == 4 and lines[("rotor", "inertia_ratio")] == 7
    assert lines[("aero", "stagger_deg")] == 10 and lines[("aero", "fit", "lags")] == 11


BAD = [
    # unknown key
    ("[rotor]\nblades = 9\nnu = 86.2\n", 3, "unknown key 'rotor.nu'"),
    ("[rotor]\nblades = 9\n[fit]\nlag = 2\n", 4, "unknown key 'fit.lag' (did you mean 'fit.lags'?)"),
    ("[rotr]\nblades = 9\n", 1, "unknown table '[rotr]' (did you mean '[rotor]'?)"),
    # wrong type
    ("[rotor]\nblades = 9.0\n", 2, "key 'rotor.blades' must be an integer; got 9.0"),
    ('[rotor]\ninertia_ratio = "heavy"\n', 2, "key 'rotor.inertia_ratio' must be a number or a list of numbers"),
    ("[aero]\nmodel = 3\n", 2, "key 'aero.model' must be a string"),
    ("[flutter]\nu_bar_max = true\n", 2, "key 'flutter.u_bar_max' must be a number; got true"),
    ("rotor = 3\n", 1, "'rotor' must be a table"),
    ("blades = 9\n[rotor]\n", 1, "key 'blades' stands outside any table; it belongs under [rotor]"),
    ("blade = 2\n", 1, "key 'blade' stands outside any table; it belongs under [mistuning] or [impulse]"),
    # missing value
    ("[rotor]\nblades = 9\n\ninertia_ratio =\n", 4,
     "key 'rotor.inertia_ratio' has no value (write e.g. inertia_ratio = 86.2)"),
    ("[rotor]\nblades =\n", 2, "key 'rotor.blades' has no value (write e.g. blades = 9)"),
    ("[rotor]\nmass_ratio = 50\n", 2, "key 'rotor.bending_frequency_ratio' is missing"),
    # bounds and consistency
    ("[rotor]\nblades = 9\n\n\n\n\ninertia_ratio = -3\n", 7, "key 'rotor.inertia_ratio' must be > 0; got -3"),
    ("[rotor]\nfrequency_ratio = [1, 1]\n", 2, "key 'rotor.frequency_ratio' must be one number or a list of "
                                              "rotor.blades = 9 numbers"),
    ("[aero]\nstagger_deg = 90\n", 2, "key 'aero.stagger_deg' must be < 90"),
    ('[aero]\nmodel = "cfd"\n', 2, "key 'aero.model' must be one of 'whitehead', 'subsonic', 'theodorsen', 'table'; "
                                  "got 'cfd'"),
    # the Mach number (issue 11): subsonic only, a number, not for a table
    ("[aero]\nmach = 1.0\n", 2, "key 'aero.mach' must be < 1: only subsonic flow is covered (supersonic rows"),
    ("[aero]\nmach = -0.2\n", 2, "key 'aero.mach' must be >= 0; got -0.2"),
    ("[aero]\nmach = true\n", 2, "key 'aero.mach' must be a number; got true"),
    ('[aero]\nmodel = "table"\nmach = 0.3\n', 3, "key 'aero.mach' does not apply to aero.model = 'table'"),
    ("[fit]\nlags = 7\n", 2, "key 'fit.lags' must be <= 6"),
    ("[flutter]\nu_bar_min = 3\nu_bar_max = 2\n", 3, "key 'flutter.u_bar_max' must exceed flutter.u_bar_min"),
    ("[mistuning]\nblade = 9\n", 2, "key 'mistuning.blade' must be a blade 0..8"),
    ('[mistuning]\npattern = "one"\n[rotor]\nfrequency_ratio = 1.1\n', 4, "cannot be combined"),
    ("[rotor]\nstatic_unbalance = 0.1\n", 2, "key 'rotor.static_unbalance' needs rotor.mass_ratio"),
    ("[rotor]\nblades = [9\n", 2, "not valid TOML"),
    # sizes (issue 14): Python internals without file and line before, or accepted
    ("[rotor]\nblades = 9\ninertia_ratio = " + "9" * 5000 + "\n", 3, "a number of 5000 digits"),
    ("[rotor]\n\nfrequency_ratio = " + "[" * 2000 + "]" * 2000 + "\n", 3, "brackets nested deeper than 50"),
    ("[rotor]\nblades = 100000000000000000000\n", 2, "key 'rotor.blades' must be <= 10000"),
    ("[forced]\npoints = 1000000000\n", 2, "key 'forced.points' must be <= 1e+07"),
]


@pytest.mark.parametrize("text, line, message", BAD)
def test_errors_name_the_file_the_line_and_the_key(text, line, message):
    with pytest.raises(ConfigError) as exc:
        parse_case(text, "rotor.toml")
    text_of = str(exc.value)
    assert text_of.startswith(f"rotor.toml:{line}: "), text_of
    assert message in text_of, text_of
    assert "\n" not in text_of
    assert exc.value.line == line


@pytest.mark.parametrize("text, line, message", BAD[::3])
def test_command_prints_one_line_exits_2_and_writes_nothing(tmp_path, capsys, text, line, message):
    path = tmp_path / "rotor.toml"
    path.write_text(text)
    out_dir = tmp_path / "figures"
    for argv in (["flutter", "--config", str(path), "--figure", str(out_dir / "locus.png")],
                 ["demo", "--config", str(path), "--out", str(out_dir)],
                 ["config", "--check", str(path)]):
        assert cli.main(argv) == 2
        out, err = capsys.readouterr()
        lines = err.strip().splitlines()
        assert len(lines) == 1 and f"{path}:{line}: " in lines[0] and message in lines[0]
        assert out == ""
        assert not out_dir.exists()
    assert [p.name for p in tmp_path.iterdir()] == ["rotor.toml"]


def test_command_line_options_override_the_file_and_are_named_in_errors(tmp_path, capsys):
    path = tmp_path / "rotor.toml"
    path.write_text('[rotor]\nblades = 5\n[mistuning]\npattern = "one"\n')
    assert cli.main(["flutter", "--config", str(path), "--json", "--mistuning", "none"]) == 0
    import json
    d = json.loads(capsys.readouterr().out)
    assert d["config"]["rotor"]["blades"] == 5 and d["config"]["mistuning"]["pattern"] == "none"
    assert cli.main(["flutter", "--config", str(path), "--mistuned-blade", "7"]) == 2
    err = capsys.readouterr().err
    assert "--mistuned-blade (key 'mistuning.blade') must be a blade 0..4; got 7" in err


def test_load_case_missing_file():
    with pytest.raises(ConfigError, match="no such file"):
        load_case("/nonexistent/rotor.toml")


def test_tabulated_coefficients_from_a_file(tmp_path, capsys):
    """[aero] model = "table": the user's (CFD, test) coefficients on a (k, beta) grid, from an .npz file next
    to the TOML file; the same flutter point as the model the table was made from."""
    cas = rs.WhiteheadCascade(1.0, 45.0)
    k = np.linspace(0.0, 1.2, 49)
    beta = np.arange(0.0, 360.0, 10.0)
    A = cas.coefficients(np.where(k == 0, 1e-9, k)[:, None], np.deg2rad(beta)[None, :], axis=0.5)
    np.savez(tmp_path / "cfd.npz", k=k, beta_deg=beta, A=A, axis=0.5, periodic=True)
    path = tmp_path / "rotor.toml"
    path.write_text('[aero]\nmodel = "table"\nfile = "cfd.npz"\n')
    case = load_case(path)
    assert isinstance(case.aero(), rs.TabulatedAero) and case["aero.file"] == str(tmp_path / "cfd.npz")
    res = rs.find_flutter(case.rotor(), case.fit(), case.u_bar_range)
    ref = rs.find_flutter(default_case().rotor(), default_case().fit(), (0.5, 10.0))
    assert abs(res.u_bar / ref.u_bar - 1) < 1e-3 and res.nodal_diameter == 1
    assert cli.main(["flutter", "--config", str(path), "--json"]) == 0
    capsys.readouterr()
    # the text output names the table as the aerodynamics (fit and demo called it 'Theodorsen')
    for sub in (["fit"], ["demo", "--no-figures"], ["coefficients", "--k", "0.5"]):
        assert cli.main(sub + ["--config", str(path)]) == 0
        out = capsys.readouterr().out
        assert "tabulated coefficients cfd.npz" in out and "Theodorsen" not in out, sub
    np.savez(tmp_path / "bad.npz", k=k, A=A)
    for text, line, message in (('[aero]\nmodel = "table"\n', 2, "key 'aero.file' is missing"),
                                ('[aero]\nmodel = "table"\nfile = "none.npz"\n', 3, "key 'aero.file': no such file"),
                                ('[aero]\nmodel = "table"\nfile = "bad.npz"\n', 3, "lacks the array(s) beta_deg"),
                                ('[aero]\nfile = "cfd.npz"\n', 2, "used only with aero.model = 'table'")):
        path.write_text(text)
        assert cli.main(["flutter", "--config", str(path)]) == 2
        err = capsys.readouterr().err.strip()
        assert f"{path}:{line}: " in err and message in err and "\n" not in err


def test_mach_selects_the_compressible_models():
    """aero.mach (issue 11): > 0 makes the cascade the subsonic one and the isolated airfoil Possio's;
    model 'subsonic' is the compressible cascade at any M (0 included); the default stays incompressible."""
    case = parse_case("")
    assert case.mach == 0.0 and not case.compressible and type(case.aero()) is rs.WhiteheadCascade
    case = parse_case("[aero]\nmach = 0.5\ngap_chord = 0.8\nstagger_deg = 30\n")
    aero = case.aero()
    assert case.compressible and isinstance(aero, rs.SubsonicCascade) and aero.mach == 0.5
    assert "M = 0.5" in case.describe_aero()
    A = aero.coefficients(0.3, 1.0, axis=0.5)
    np.testing.assert_allclose(A, rs.SubsonicCascade(0.8, 30.0, 0.5).coefficients(0.3, 1.0, axis=0.5), rtol=1e-12)
    case = parse_case('[aero]\nmodel = "subsonic"\n')
    assert case.compressible and isinstance(case.aero(), rs.SubsonicCascade) and case.aero().mach == 0.0
    case = parse_case('[aero]\nmodel = "theodorsen"\nmach = 0.3\n')
    assert isinstance(case.aero(), rs.IsolatedAirfoil) and case.aero().mach == 0.3
    assert "Possio" in case.describe_aero()
