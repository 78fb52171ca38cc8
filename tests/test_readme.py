"""The README's first two commands are the ones CI runs (.ci/run), so that a missing install step
fails in CI and not on a user's machine."""

import json
import pathlib
import re
import sys

from . import background

ROOT = pathlib.Path(__file__).resolve().parents[1]


def readme_commands():
    text = (ROOT / "README.md").read_text()
    block = re.search(r"```bash\n(.*?)```", text, re.S)
    assert block, "README must start with a bash block holding the set-up and test commands"
    return [line.strip() for line in block.group(1).splitlines() if line.strip()]


def test_ci_runs_the_readme_commands():
    commands = readme_commands()
    assert len(commands) == 2
    ci = [line.strip() for line in (ROOT / ".ci" / "run").read_text().splitlines()
          if line.strip() and not line.lstrip().startswith("#")]
    assert ci[-2:] == commands


def test_readme_commands_come_first():
    """The set-up and test commands stand before the first section heading (a README without headings, or
    with the commands further down, fails)."""
    text = (ROOT / "README.md").read_text()
    assert "\n## " in text, "README must have sections (## headings)"
    assert "```bash" in text and text.index("```bash") < text.index("\n## ")


def test_first_command_installs_and_runs_the_demo():
    first = readme_commands()[0]
    assert "pip install -e" in first and first.endswith(".venv/bin/rotor-ss demo")


def test_readme_sections_and_docs():
    text = (ROOT / "README.md").read_text()
    for heading in ("## Quickstart", "## What the toolkit computes", "## Theory", "## API", "## Teaching labs"):
        assert heading in text, heading
    for link in re.findall(r"\]\(((?:docs|examples)/[^)]+)\)", text):
        assert (ROOT / link).exists(), link
    figure = re.search(r"!\[[^\]]*\]\((docs/[^)]+\.png)\)", text)
    assert figure and (ROOT / figure.group(1)).read_bytes()[:4] == b"\x89PNG"
    theory = (ROOT / "docs" / "theory.md").read_text()
    assert len(re.findall(r"\(\d-\d+\)", theory)) > 30 and "(B4)" in theory and "R001 (57)" in theory
    api = (ROOT / "docs" / "api.md").read_text()
    import rotor_ss as rs
    for name in re.findall(r"`rs\.([A-Za-z_]+)", api):
        assert hasattr(rs, name), name


#: The README's Python example run as a script in its own folder, beside the other tests (tests/background.py)
EXAMPLE_JOB = background.Job((sys.executable, str(ROOT / "tests" / "readme_example.py")), timeout=120,
                             env={"MPLBACKEND": "Agg", "ROTOR_SS_PROGRESS": "0"}, script=True)


def background_jobs(items):
    wanted = any(item.originalname == "test_readme_python_example_runs" for item in items)
    return {"README's Python example": EXAMPLE_JOB} if wanted else {}


def test_readme_python_example_runs():
    done = background.result("README's Python example", EXAMPLE_JOB)
    assert done.process.returncode == 0, done.process.stderr[-3000:]
    res = json.loads(done.process.stdout.strip().splitlines()[-1])
    assert res["nodal_diameter"] == 1 and res["direction"] == "forward" and abs(res["u_bar"] - 3.855) < 1e-3
    assert (done.folder / "locus.png").exists()
