"""Fixtures shared by the test modules: the cascades of the thesis's tables; the background jobs (slow checks in
a fresh interpreter, tests/background.py) started when collection ends."""

import pytest

import rotor_ss as rs

from . import background
from .shared import CASCADE45


def pytest_collection_finish(session):
    """Submit, in the order the tests will ask for them, the background jobs the selected tests need."""
    by_module = {}
    for item in session.items:
        module = getattr(item, "module", None)
        if module is not None:
            by_module.setdefault(module, []).append(item)
    for module, items in by_module.items():
        jobs = getattr(module, "background_jobs", None)
        for name, job in (jobs(items) if jobs else {}).items():
            background.submit(name, job)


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
