"""Slow checks that run in a fresh interpreter (the labs, the benchmarks' quick modes, the reproduction report,
the console script), started in the background as soon as collection ends and run one at a time beside the
in-process tests; each test then takes its job's result. The tests run in one process, so without this a
second core sits idle while these run.

A test module lists what its selected tests need in ``background_jobs(items) -> {name: Job}``
(``tests/conftest.py`` submits them); the test calls ``result(name)``. A job nobody submitted (the module
was imported some other way) runs when asked for. Each job gets its own empty folder under one temporary
directory, removed when the session ends.
"""

import dataclasses
import os
import pathlib
import shutil
import subprocess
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


@dataclasses.dataclass(frozen=True)
class Done:
    process: subprocess.CompletedProcess
    seconds: float              # wall time from its start to its end (not its wait in the queue)
    cpu_seconds: float          # user + system time of the process and what it waited for: its own cost,
    folder: pathlib.Path        # whatever runs beside it (what a runtime budget should judge)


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


def submit(name, job):
    """Queue ``job`` under ``name`` (once; a second submission of the name is ignored)."""
    global _pool
    if name not in _futures:
        if _pool is None:
            _pool = ThreadPoolExecutor(1, thread_name_prefix="rotor_ss_background")
        _futures[name] = _pool.submit(_run, name, job)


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
