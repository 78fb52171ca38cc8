"""The crossing kernel (rotor_ss._crossings, docs/theory.md (K1)) on branches whose crossings are known in
closed form: the rule (lowest onset on any branch; a branch unstable at the start hides nothing) and the
adaptive refinement a coarse grid needs."""

import numpy as np
import pytest

from rotor_ss._crossings import scan_crossings


def _roots(x, case=None):
    """Two branches: A with growth 0.01 - 0.02 (x - 5)^2 (unstable only for |x - 5| < 1 / sqrt 2, between the
    grid points 4 and 6), B with growth 0.2 - 0.1 x (unstable below x = 2, from the start) ."""
    x = np.asarray(x, dtype=float)
    a = (0.01 - 0.02 * (x - 5.0) ** 2) + 1j * (1.0 + 0.01 * x)
    b = (0.2 - 0.1 * x) + 1j * (3.0 - 0.02 * x)
    return np.stack([a, b], axis=-1)


def _growth(v, x):
    return v.real


def test_an_instability_between_two_grid_points_is_found():
    """Branch A is stable at every point of the grid 0, 2, ..., 10 and unstable between 4 and 6: the local
    maximum close to zero is refined and both crossings found (onset 5 - 1/sqrt 2, restabilization 5 + 1/sqrt 2).
    Branch B is unstable at the start (x = 0) and restabilizes at 2: flagged, and it hides nothing."""
    x = np.linspace(0.0, 10.0, 6)
    scan = scan_crossings(x, _roots(x)[None], lambda xq, c: _roots(xq), _growth, xtol=1e-13)
    cr = scan["crossings"]
    assert scan["unstable_at_start"][0].tolist() == [False, True]
    found = sorted(zip(cr["x"], cr["onset"], cr["branch"]))
    assert [o for _, o, _ in found] == [False, True, False]
    np.testing.assert_allclose([u for u, _, _ in found], [2.0, 5 - 2**-0.5, 5 + 2**-0.5], rtol=1e-10)
    assert [b for _, _, b in found] == [1, 0, 0]
    assert cr["resolved"].all()
    onsets = cr["x"][cr["onset"]]
    assert onsets.min() == pytest.approx(5 - 2**-0.5)            # the flutter point: the lowest onset


def test_a_grid_that_sorts_branches_wrongly_is_refined():
    """Two branches that pass close to each other between two coarse points, one of them crossing zero there:
    a sorting that swapped them would put the crossing on the wrong branch; the kernel refines until the
    sorting is unambiguous and follows the right one. Branch P: growth x - 3, frequency 1 + 0.05 x; branch Q:
    growth -0.5, frequency 1.3 - 0.05 x (they meet in frequency at x = 3)."""
    def roots(xq, case=None):
        xq = np.asarray(xq, dtype=float)
        return np.stack([(xq - 3.0) + 1j * (1 + 0.05 * xq), -0.5 + 0j + 1j * (1.3 - 0.05 * xq)], axis=-1)
    for n in (3, 4, 7, 41):
        x = np.linspace(0.0, 8.0, n)
        scan = scan_crossings(x, roots(x)[None], lambda xq, c: roots(xq), _growth, xtol=1e-13)
        cr = scan["crossings"]
        assert cr["x"].size == 1 and cr["onset"][0], n
        assert cr["x"][0] == pytest.approx(3.0, abs=1e-10), n
        assert cr["value"][0] == pytest.approx(0.0 + 1.15j, abs=1e-9), n     # the crossing root is P's


def test_the_direction_of_speed_decides_onset_or_restabilization():
    """On a k grid the speed falls as k grows: a branch unstable at small k (high speed) and stable at large k
    has an onset (stable -> unstable with increasing speed), reported as such; unstable_at_start refers to the
    lowest speed, the largest k."""
    k = np.geomspace(0.1, 2.0, 9)

    def roots(kq, case=None):
        kq = np.asarray(kq, dtype=float)
        return np.stack([1.0 + 1j * (0.5 - kq)], axis=-1)              # unstable (Im > 0) below k = 0.5

    def speed(v, kq):
        return 1.0 / (np.asarray(kq)[..., None] * v.real)

    scan = scan_crossings(k, roots(k)[None], lambda kq, c: roots(kq), lambda v, kq: v.imag, speed=speed,
                          lowest_speed_at="last", xtol=1e-13)
    cr = scan["crossings"]
    assert cr["onset"].tolist() == [True] and cr["x"][0] == pytest.approx(0.5, rel=1e-12)
    assert not scan["unstable_at_start"].any()
