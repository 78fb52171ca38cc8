"""Slow checks that run in a fresh interpreter (the labs, the benchmarks' quick modes, the reproduction report,
the console script), started in the background as soon as collection ends and run one at a time beside the
in-process tests; each test then takes its job's result. The tests run in one process, so without this a
second core sits idle while these run.

A test module lists what its selected tests need in ``background_jobs(items) -> {name: Job}``
(``tests/conftest.py`` submits them); the test calls ``result(name)``. A job nobody submitted (the module
was imported some other way) runs when asked for. Each job gets its own empty folder under one temporary
directory, removed when the session ends.

Scripts that need no interpreter of their own (``Job(..., script=True)``: the labs, the example, the
benchmarks' quick modes, the report and other rotor-ss commands) run one after another in one shared
interpreter (tests/run_scripts.py), each as ``python script`` would run it: a fresh interpreter costs about
3 s of imports, most of a quick run. What must start fresh (the README's demo as the README runs it, the
import checks, the signalled reports) keeps a process of its own.
"""

import dataclasses
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from concurrent.futures import ThreadPoolExecutor


@dataclasses.dataclass(frozen=True)
class Job:
    """``argv`` run in a fresh folder (``cwd``: a folder of its own unless given), the environment updated by
    ``env``; ``{folder}`` in an argument is replaced by the job's folder."""
    argv: tuple
    env: dict = dataclasses.field(default_factory=dict)
    cwd: object = None
    timeout: float = 300.0
    #: ``argv`` is ``(sys.executable, script, args...)`` and the script may share an interpreter with the other
    #: such scripts (imports done once; each still gets its own folder, environment, argv and exit status)
    script: bool = False


@dataclasses.dataclass(frozen=True)
class Done:
    process: subprocess.CompletedProcess
    seconds: float              # wall time from its start to its end (not its wait in the queue)
    cpu_seconds: float          # user + system time of the process and what it waited for: its own cost,
    folder: pathlib.Path        # whatever runs beside it (what a runtime budget should judge)
    shared: bool = False        # a script's share of the shared interpreter's run (counted in that run's cost)


_pool = None
_futures = {}
_root = None


def _folder(name):
    global _root
    if _root is None:
        _root = pathlib.Path(tempfile.mkdtemp(prefix="rotor_ss_tests_"))
    folder = _root / name.replace("/", "_").replace(" ", "_")
    folder.mkdir()
    return folder


def _run(name, job):
    folder = _folder(name)
    argv = [str(a).replace("{folder}", str(folder)) for a in job.argv]
    env = dict(os.environ, **{k: str(v).replace("{folder}", str(folder)) for k, v in job.env.items()})
    t0 = time.perf_counter()
    proc = subprocess.Popen(argv, cwd=job.cwd or folder, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)
    streams = {}
    readers = [threading.Thread(target=lambda n=n, f=f: streams.__setitem__(n, f.read()), daemon=True)
               for n, f in (("stdout", proc.stdout), ("stderr", proc.stderr))]
    for reader in readers:
        reader.start()
    timer = threading.Timer(job.timeout, proc.kill)
    timer.start()
    try:
        _, status, usage = os.wait4(proc.pid, 0)            # reaps it, with its resource usage
    finally:
        timer.cancel()
    proc.returncode = os.waitstatus_to_exitcode(status)
    for reader in readers:
        reader.join()
    proc.stdout.close()
    proc.stderr.close()
    seconds = time.perf_counter() - t0
    if seconds >= job.timeout:
        raise subprocess.TimeoutExpired(argv, job.timeout, streams["stdout"], streams["stderr"])
    completed = subprocess.CompletedProcess(argv, proc.returncode, streams["stdout"], streams["stderr"])
    return Done(completed, seconds, usage.ru_utime + usage.ru_stime, folder)


def _executor():
    global _pool
    if _pool is None:
        _pool = ThreadPoolExecutor(1, thread_name_prefix="rotor_ss_background")
    return _pool


def submit(name, job):
    """Queue ``job`` under ``name`` (once; a second submission of the name is ignored)."""
    if name not in _futures:
        _futures[name] = _executor().submit(_run, name, job)


def submit_all(jobs):
    """Queue ``jobs`` ({name: Job}) in their order; the scripts among them (``Job.script``) run in one
    interpreter, queued where the first of them is."""
    scripts = {name: job for name, job in jobs.items() if job.script and name not in _futures}
    batch = None
    for name, job in jobs.items():
        if name in scripts:
            if batch is None:
                batch = _executor().submit(_run_scripts, scripts)
                _futures[SHARED] = _Part(batch, SHARED)
            _futures[name] = _Part(batch, name)
        else:
            submit(name, job)


SHARED = "shared interpreter (start-up and the scripts below)"


class _Part:
    """One script's share of a shared-interpreter run: the future's interface that ``result`` and
    ``finished`` use."""

    def __init__(self, batch, name):
        self._batch, self._name = batch, name

    def result(self):
        return self._batch.result()[self._name]

    def done(self):
        return self._batch.done()

    def cancelled(self):
        return self._batch.cancelled()

    def exception(self):
        return self._batch.exception()


def _run_scripts(scripts):
    """Run ``scripts`` ({name: Job}) in one interpreter (tests/run_scripts.py); {name: Done}, each Done with
    the script's own exit status, output, wall and CPU time (the interpreter's start-up is in none of them)."""
    spec, folders, own = [], {}, _folder("shared interpreter")      # (the scripts' output files go in own)
    for i, (name, job) in enumerate(scripts.items()):
        folder = folders[name] = _folder(name)
        sub = {k: str(v).replace("{folder}", str(folder)) for k, v in job.env.items()}
        spec.append({"argv": [str(a).replace("{folder}", str(folder)) for a in job.argv[1:]],
                     "cwd": str(job.cwd or folder), "env": sub,
                     **{f: str(own / f"{i}.{f}") for f in ("stdout", "stderr", "status")}})
    spec_file = own / "spec.json"
    spec_file.write_text(json.dumps(spec))
    driver = Job((sys.executable, str(pathlib.Path(__file__).with_name("run_scripts.py")), str(spec_file)),
                 cwd=spec_file.parent, timeout=sum(job.timeout for job in scripts.values()),
                 env={"MPLBACKEND": "Agg"})           # (what a headless machine picks anyway) before any import
    whole = _run(SHARED, driver)
    out = {}
    for (name, job), entry in zip(scripts.items(), spec):
        status = pathlib.Path(entry["status"])
        if status.exists():
            st = json.loads(status.read_text())
        else:                                        # the interpreter died in or before this script
            st = {"returncode": whole.process.returncode or -1, "seconds": 0.0, "cpu_seconds": 0.0}
        read = {f: pathlib.Path(entry[f]).read_text() if pathlib.Path(entry[f]).exists() else "" for f in
                ("stdout", "stderr")}
        if not status.exists():
            read["stderr"] += f"\n[the shared interpreter ended with status {whole.process.returncode}]\n" + \
                whole.process.stderr
        proc = subprocess.CompletedProcess(list(job.argv), st["returncode"], read["stdout"], read["stderr"])
        out[name] = Done(proc, st["seconds"], st["cpu_seconds"], folders[name], shared=True)
    out[SHARED] = whole
    return out


def result(name, job=None):
    """The finished job ``name`` (waits for it); ``job`` runs it now if it was never submitted."""
    if name not in _futures:
        if job is None:
            raise KeyError(f"background job {name!r} was never submitted")
        submit(name, job)
    return _futures[name].result()


_finished = []


def finished():
    """(name, Done) of the jobs that finished, in submission order (kept past ``shutdown`` for the summary)."""
    return _finished or [(name, f.result()) for name, f in _futures.items() if f.done() and not f.cancelled()
                         and f.exception() is None]


def shutdown():
    """Drop queued jobs, wait for a running one, remove the folders."""
    global _pool, _root
    if _pool is not None:
        _pool.shutdown(wait=True, cancel_futures=True)
        _pool = None
    _finished[:] = finished()
    _futures.clear()
    if _root is not None:
        shutil.rmtree(_root, ignore_errors=True)
        _root = None
