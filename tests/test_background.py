"""The shared interpreter of the background scripts (tests/run_scripts.py) runs each script as ``python script``
would: its output, exit status, argv, working folder and environment its own, the next script unaffected."""

import json
import os
import sys

from . import run_scripts

SCRIPT = """
import os, sys, warnings
print("argv", sys.argv[1:], "cwd", os.path.basename(os.getcwd()), "env", os.environ.get("RUN_SCRIPTS_TEST"))
print("path0", os.path.basename(sys.path[0]))
warnings.simplefilter("error")
if sys.argv[1] == "exit":
    sys.exit(3)
if sys.argv[1] == "raise":
    raise RuntimeError("boom")
print("to stderr", file=sys.stderr)
"""


def test_each_script_runs_as_python_script_would(tmp_path):
    script = tmp_path / "scripts" / "probe.py"
    script.parent.mkdir()
    script.write_text(SCRIPT)
    entries = []
    for i, arg in enumerate(("exit", "raise", "plain")):
        folder = tmp_path / f"job{i}"
        folder.mkdir()
        entries.append({"argv": [str(script), arg], "cwd": str(folder), "env": {"RUN_SCRIPTS_TEST": arg},
                        **{f: str(folder / f) for f in ("stdout", "stderr", "status")}})
    cwd, argv, path0, filters = os.getcwd(), sys.argv, sys.path[0], list(__import__("warnings").filters)
    codes = [run_scripts.run(entry) for entry in entries]
    assert codes == [3, 1, 0]
    assert (os.getcwd(), sys.argv, sys.path[0]) == (cwd, argv, path0)
    assert "RUN_SCRIPTS_TEST" not in os.environ
    assert __import__("warnings").filters == filters                     # "error" stayed inside the script
    out = [open(e["stdout"]).read() for e in entries]
    err = [open(e["stderr"]).read() for e in entries]
    assert out[0].startswith("argv ['exit'] cwd job0 env exit\npath0 scripts")
    assert "RuntimeError: boom" in err[1] and "Traceback" in err[1]
    assert out[2].startswith("argv ['plain'] cwd job2 env plain") and err[2] == "to stderr\n"
    assert [json.load(open(e["status"]))["returncode"] for e in entries] == [3, 1, 0]
