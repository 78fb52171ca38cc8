"""Fixtures shared by the test modules: the cascades of the thesis's tables; the background jobs (slow checks run
as subprocesses, tests/background.py) started when collection ends."""

import os
import resource

# One BLAS thread per process: the suite runs the in-process tests and a background job side by side on a
# 2-core machine, and the small matrices of these tests lose more to oversubscribed BLAS threads than they
# gain (set before numpy is first imported; the background jobs inherit it).
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import pytest  # noqa: E402  (after the BLAS setting)

import rotor_ss as rs  # noqa: E402

from . import background  # noqa: E402
from .shared import CASCADE45  # noqa: E402


def _consumes_background(item):
    """Whether ``item`` reads a background job: its module's ``background_jobs`` names one for it alone."""
    jobs = getattr(getattr(item, "module", None), "background_jobs", None)
    return bool(jobs and jobs([item]))


def pytest_collection_modifyitems(session, config, items):
    """The tests that read background jobs run last, so that the in-process tests keep one core busy while
    the jobs (tests/background.py) run on the other, and the results are ready when they are read."""
    items.sort(key=_consumes_background)                 # stable: each group keeps its order


def _no_deselection(config):
    """Whether every collected test will run: no -k, -m, --deselect, --lf or --sw (which drop tests after
    collection) and no --collect-only; not a pytest-xdist worker."""
    o = config.option
    return not (os.environ.get("PYTEST_XDIST_WORKER") or o.collectonly or o.keyword or o.markexpr
                or getattr(o, "deselect", None) or getattr(o, "lf", False) or getattr(o, "stepwise", False)
                or getattr(o, "stepwise_skip", False))


def pytest_itemcollected(item):
    """When every collected test will run, the background jobs of an item that need a fresh process of their
    own (the README's demo, the import checks, the signalled reports) start as soon as it is collected: the
    second core is idle while the rest of the suite is collected. The scripts that share an interpreter wait
    for the whole collection (they run as one batch)."""
    if not _no_deselection(item.config):
        return
    jobs = getattr(getattr(item, "module", None), "background_jobs", None)
    for name, job in (jobs([item]) if jobs else {}).items():
        if not job.script:
            background.submit(name, job)


def pytest_collection_finish(session):
    """Submit, in the order the tests will ask for them, the background jobs the selected tests need.

    Under pytest-xdist every worker collects every test but runs a share of them: there the jobs run when
    their test asks."""
    if os.environ.get("PYTEST_XDIST_WORKER") or session.config.option.collectonly:
        return
    by_module = {}
    for item in session.items:
        module = getattr(item, "module", None)
        if module is not None:
            by_module.setdefault(module, []).append(item)
    wanted = {}
    for module, items in by_module.items():
        jobs = getattr(module, "background_jobs", None)
        wanted.update(jobs(items) if jobs else {})
    background.submit_all(wanted)


def pytest_terminal_summary(terminalreporter, exitstatus, config):
    """With -v: what each background job and this process cost (the suite's time budget is shared by them)."""
    if config.option.verbose > 0:
        jobs = background.finished()
        if jobs:
            terminalreporter.section("background jobs")
            for name, done in jobs:
                terminalreporter.write_line(f"{done.cpu_seconds:7.1f} s CPU {done.seconds:7.1f} s wall  "
                                            + ("  " if done.shared else "") + name)
            terminalreporter.write_line(f"{sum(d.cpu_seconds for _, d in jobs if not d.shared):7.1f} s CPU in all")
        own = resource.getrusage(resource.RUSAGE_SELF)
        terminalreporter.write_line(f"{own.ru_utime + own.ru_stime:7.1f} s CPU in this process (the tests run here)")


def pytest_sessionfinish(session):
    background.shutdown()


@pytest.fixture(scope="session")
def cascade45():
    """The thesis's cascade: s/c = 1, stagger 45 deg (Tables 2, 4, 11; the nine-blade rotor)."""
    return CASCADE45


@pytest.fixture(scope="session")
def cascade0():
    """s/c = 1, stagger 0 (Tables 1, 3d)."""
    return rs.WhiteheadCascade(gap_chord=1.0, stagger_deg=0.0)


# ---------------------------------------------------------------- compressible chain (issue 11)
@pytest.fixture(scope="session")
def subsonic45():
    """The thesis's cascade at M = 0.5 (s/c = 1, stagger 45 deg): the 40 deg wave resonates at k = 0.406."""
    return rs.SubsonicCascade(gap_chord=1.0, stagger_deg=45.0, mach=0.5)


@pytest.fixture(scope="session")
def thesis_rotor_mach05(subsonic45):
    """The thesis's tuned rotor (N = 9, nu = 86.2, midchord) at M = 0.5 by both routes:
    (frequency-domain result, state-space result with its windowed fit)."""
    rotor = rs.Rotor(9, inertia_ratio=86.2, elastic_axis=0.5)
    exact = rs.mach_flutter(rotor, subsonic45, 0.5, k_range=(0.1, 1.5), n_k=60)
    ss = rs.mach_flutter(rotor, subsonic45, 0.5, method="state-space", seed=exact)
    return exact, ss
