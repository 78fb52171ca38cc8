"""Run several Python scripts one after another in this one interpreter, each as ``python script args...`` would
(``__name__ == "__main__"``, ``sys.argv``, ``sys.path[0]`` its folder, its own working folder and environment
variables, its own warning filters), its file descriptors 1 and 2 sent to files; write each one's exit status.

Used by tests/background.py for the labs, the example and the benchmarks' quick modes: every fresh interpreter
pays about 3 s to import control, scipy and matplotlib, which is most of what a quick run costs.

    python tests/run_scripts.py spec.json

``spec.json`` holds a list of ``{"argv": [script, args...], "cwd", "env", "stdout", "stderr", "status"}``;
``status`` receives ``{"returncode", "seconds", "cpu_seconds"}`` once the script has ended.
"""

import json
import os
import resource
import runpy
import sys
import time
import traceback
import warnings


def _cpu():
    return sum(getattr(resource.getrusage(who), f) for who in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN)
               for f in ("ru_utime", "ru_stime"))


def _exit_code(exc):
    """The exit status ``python script`` gives for a SystemExit (its message printed, as Python does)."""
    if exc.code is None:
        return 0
    if isinstance(exc.code, int):
        return exc.code
    print(exc.code, file=sys.stderr)
    return 1


def run(entry):
    """Run one script of the spec; returns its exit status."""
    argv, cwd = [str(a) for a in entry["argv"]], entry["cwd"]
    saved_env, saved_cwd, saved_argv, saved_path0 = dict(os.environ), os.getcwd(), sys.argv, sys.path[0]
    sys.stdout.flush()
    sys.stderr.flush()
    saved_fds = os.dup(1), os.dup(2)
    out = os.open(entry["stdout"], os.O_WRONLY | os.O_CREAT | os.O_TRUNC)
    err = os.open(entry["stderr"], os.O_WRONLY | os.O_CREAT | os.O_TRUNC)
    os.dup2(out, 1)
    os.dup2(err, 2)
    saved_streams = sys.stdout, sys.stderr           # (they may not write to fds 1 and 2: under pytest, say)
    sys.stdout = open(1, "w", buffering=1, closefd=False)
    sys.stderr = open(2, "w", buffering=1, closefd=False)
    t0, c0 = time.perf_counter(), _cpu()
    try:
        os.environ.update(entry["env"])
        os.chdir(cwd)
        sys.argv = argv
        sys.path[0] = os.path.dirname(os.path.abspath(argv[0]))
        with warnings.catch_warnings():
            try:
                runpy.run_path(argv[0], run_name="__main__")
                code = 0
            except SystemExit as exc:
                code = _exit_code(exc)
            except BaseException:                          # what `python script` prints, and its status 1
                traceback.print_exc()
                code = 1
    finally:
        if "matplotlib.pyplot" in sys.modules:
            sys.modules["matplotlib.pyplot"].close("all")
        sys.stdout.close()
        sys.stderr.close()
        sys.stdout, sys.stderr = saved_streams
        os.dup2(saved_fds[0], 1)
        os.dup2(saved_fds[1], 2)
        for fd in (out, err) + saved_fds:
            os.close(fd)
        os.environ.clear()
        os.environ.update(saved_env)
        os.chdir(saved_cwd)
        sys.argv, sys.path[0] = saved_argv, saved_path0
    with open(entry["status"], "w") as f:
        json.dump({"returncode": code, "seconds": time.perf_counter() - t0, "cpu_seconds": _cpu() - c0}, f)
    return code


if __name__ == "__main__":
    with open(sys.argv[1]) as f:
        for entry in json.load(f):
            run(entry)
