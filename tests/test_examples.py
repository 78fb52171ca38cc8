"""The teaching labs (examples/lab_*.py, jupytext percent scripts) run without errors with the Agg backend and a
temporary output directory (their cost is listed by `pytest -v`; speed is judged in benchmarks/, not here), print
the physics they teach and write their figures; they explain the physics in markdown cells with equation
references and pose exercises."""

import pathlib
import re
import sys

import pytest

from . import background

ROOT = pathlib.Path(__file__).resolve().parents[1]
LABS = sorted((ROOT / "examples").glob("lab_*.py"))


def test_there_are_at_least_three_labs():
    names = [p.name for p in LABS]
    assert len(names) >= 3, names
    for topic in ("theodorsen_to_cascade", "flutter", "forced_response"):
        assert any(topic in n for n in names), topic


@pytest.mark.parametrize("lab", LABS, ids=[p.stem for p in LABS])
def test_lab_is_a_documented_percent_script(lab):
    text = lab.read_text()
    assert "format_name: percent" in text
    cells = re.findall(r"^# %%(.*)$", text, re.M)
    markdown = [c for c in cells if "[markdown]" in c]
    assert len(cells) >= 8 and len(markdown) >= 4
    assert "## Exercises" in text
    assert re.search(r"\(\d-\d+\)", text), "equation references like (3-27)"


#: What each lab must print: the physics it teaches, not only that it ran (a lab computing a wrong number
#: would otherwise pass). Numbers as the labs print them; the documents' values where they have one.
EXPECTED = {
    "lab_1_theodorsen_to_cascade": [
        "k =  0.1: C(k) = 0.8319-0.1723j",                       # report 001 Table 2: .832-.172i
        "Dugundji's m_alpha = 84.179-18.071j",                    # report 001 Table 4: 84.2-18.0i
        "s/c =   100: largest |A_cascade - A_Theodorsen| at k = 0.5: 0.0000",   # large gaps -> Theodorsen
    ],
    "lab_2_flutter_as_pole_analysis": [
        "isolated airfoil up to u_bar = 4: stable",                # Section 3.1
        "1 nodal diameter forward wave (beta = +40 deg)",          # Section 3.2: 40 deg forward first
        "dominant beta = +80 deg",                                 # Section 3.4: one blade, 80 deg
    ],
    "lab_3_forced_response_and_disk": [
        "nodal diameter 1: engine orders [1, 8, 10, 17, 19]",      # Table 8
        "engine order 1 excites nodal diameter 1, backward wave",  # (4-11), (4-12)
        "same poles as rs.blades_on_disk: True",                   # interconnect = the model's own assembly
    ],
    "lab_4_compressibility_and_acoustic_resonance": [
        "M = 0.5: A_B(k = 0) = 1.1547 (Prandtl-Glauert 1.1547)",   # (C12): loads / sqrt(1 - M^2) at k = 0
        "40 deg wave: mode m = 0 resonates at k = 0.4062",          # (C16), DESIGN.md
        "cut-on modes at k = 0.40: [], at k = 0.41: [0]",          # the mode radiates above its resonance
        "crosses +40 deg at k = 0.4062; -40 deg at k = 0.8999",     # both waves of the standing-wave pair
        "fit_transient warned: True",                               # AcousticResonanceWarning (issue 11)
        "frequency domain u_bar = 3.4792 (80 deg, k = 0.2660), state space u_bar = 3.4792",   # two routes
    ],
}


def _lab_job(lab):
    """The lab as a script (as `python lab.py` runs it; in the scripts' shared interpreter), in a folder of its own,
    Agg backend."""
    return background.Job((sys.executable, str(lab)), timeout=180, script=True,
                          env={"MPLBACKEND": "Agg", "ROTOR_SS_OUTPUT": "{folder}/figures", "ROTOR_SS_PROGRESS": "0"})


def background_jobs(items):
    """The selected labs, run beside the other tests (tests/background.py)."""
    labs = {item.callspec.params["lab"] for item in items if item.originalname == "test_lab_runs"}
    return {f"lab {lab.stem}": _lab_job(lab) for lab in LABS if lab in labs}


@pytest.mark.parametrize("lab", LABS, ids=[p.stem for p in LABS])
def test_lab_runs(lab):
    done = background.result(f"lab {lab.stem}", _lab_job(lab))
    res, tmp_path = done.process, done.folder          # its cost is listed by `pytest -v` (background jobs)
    print(res.stdout[-3000:])
    assert res.returncode == 0, res.stderr[-3000:]
    assert "Traceback" not in res.stderr
    figures = sorted((tmp_path / "figures").glob("*.png"))
    assert len(figures) >= 3, figures
    assert all(f.stat().st_size > 5000 for f in figures)
    for line in EXPECTED.get(lab.stem, []):
        assert line in res.stdout, line
