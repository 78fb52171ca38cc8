"""Fixtures shared by the test modules: the cascades of the thesis's tables."""

import pytest

import rotor_ss as rs

from .shared import CASCADE45


@pytest.fixture(scope="session")
def cascade45():
    """The thesis's cascade: s/c = 1, stagger 45 deg (Tables 2, 4, 11; the nine-blade rotor)."""
    return CASCADE45


@pytest.fixture(scope="session")
def cascade0():
    """s/c = 1, stagger 0 (Tables 1, 3d)."""
    return rs.WhiteheadCascade(gap_chord=1.0, stagger_deg=0.0)
