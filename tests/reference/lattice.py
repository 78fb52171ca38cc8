r"""The doublet-lattice discretization of the upwash integral equation and its Richardson extrapolation.

The blade, -1 <= x <= 1 (semichords), is cut into N equal panels of width h = 2 / N. Panel j
carries a concentrated lift l_j at its 1/4 point xi_j = -1 + (j + 1/4) h; the upwash is collocated at
the 3/4 points x_i = -1 + (i + 3/4) h (the classical rule, exact for the steady flat plate):

    (R9)   sum_j K(x_i - xi_j) l_j = v(x_i),     x_i - xi_j = (i - j + 1/2) h,

a Toeplitz system whose 2N - 1 distinct kernel values are computed once (:mod:`.possio`,
:mod:`.cascade`). Right-hand sides (DESIGN.md conventions: h up, alpha nose up about the axis
x_a = 2 eta - 1; the blade's induced upwash cancels the motion's or the gust's normal velocity):

    (R10)  plunge h = b:      v = i k
           pitch alpha = 1:   v = -(1 + i k (x - x_a))
           gust w0 = U:       v = -exp(-i k x)           (x from midchord)

Loads: lift L = sum l_j, moment about the axis (nose up) m = -sum l_j (xi_j - x_a); the
coefficients are A = [[L_h, L_alpha], [m_h, m_alpha]] / (2 pi), G = [L_gust, m_gust] / (2 pi)
(l = 2 pi rho U^2 b (A_A h/b + A_B alpha), thesis (2-26); l = 2 pi rho U b w0 G_L).

Extrapolation. The loads of (R9) converge only like h (the logarithmic part of the kernel and
the square-root load at the leading edge), but with a regular expansion. Measured on Theodorsen's
exact solution (``tests/test_reference_incompressible.py``), the error is

    (R11)  A(h) - A = c1 h + c2 h^2 + c3 h^3 ln h + c4 h^3 + c5 h^4 ln h + c6 h^4 + ...

(no h^2 ln h term). With n levels N0, 2 N0, ..., 2^(n-1) N0 the first n functions of
(1, h, h^2, h^3 ln h, h^3, h^4 ln h, h^4) are fitted exactly; the error estimate is the change
from the same fit without the coarsest level (one function fewer).
"""

from __future__ import annotations

import numpy as np
from scipy import linalg

__all__ = ["collocation_offsets", "solve_levels"]

TWO_PI = 2.0 * np.pi
_BASIS = (lambda h: np.ones_like(h), lambda h: h, lambda h: h ** 2, lambda h: h ** 3 * np.log(h),
          lambda h: h ** 3, lambda h: h ** 4 * np.log(h), lambda h: h ** 4)


def collocation_offsets(n):
    """The 2n - 1 distinct x_i - xi_j = (m + 1/2) h of (R9), m = -(n-1)..(n-1)."""
    h = 2.0 / n
    return (np.arange(-(n - 1), n) + 0.5) * h


def _solve_one(kernel_values, n, k, axis):
    """Loads of (R9)-(R10) for one N: (A 2x2, G 2)."""
    h = 2.0 / n
    i = np.arange(n)
    column, row = kernel_values[n - 1:], kernel_values[n - 1::-1]
    xi = -1.0 + (i + 0.25) * h
    x = -1.0 + (i + 0.75) * h
    xa = 2.0 * axis - 1.0
    rhs = np.stack([np.full(n, 1j * k), -(1.0 + 1j * k * (x - xa)), -np.exp(-1j * k * x)], axis=1)
    loads = _toeplitz_solve(column, row, rhs)
    lift = loads.sum(axis=0)
    moment = -((xi - xa)[:, None] * loads).sum(axis=0)
    A = np.array([[lift[0], lift[1]], [moment[0], moment[1]]]) / TWO_PI
    G = np.array([lift[2], moment[2]]) / TWO_PI
    return A, G


def _toeplitz_solve(column, row, rhs):
    """Levinson solve of the Toeplitz system (R9), checked by its residual; dense LU if it fails."""
    loads = linalg.solve_toeplitz((column, row), rhs)
    residual = linalg.matmul_toeplitz((column, row), loads) - rhs
    if not np.all(np.isfinite(loads)) or np.max(np.abs(residual)) > 1e-10 * np.max(np.abs(rhs)):
        n = len(column)
        i = np.arange(n)
        values = np.concatenate([row[::-1], column[1:]])
        loads = np.linalg.solve(values[(i[:, None] - i[None, :]) + (n - 1)], rhs)
    return loads


def _fit(ns, values):
    h = 2.0 / np.asarray(ns, dtype=float)
    basis = np.stack([b(h) for b in _BASIS[:len(ns)]], axis=1)
    return np.linalg.solve(basis, values)[0]


def solve_levels(kernel, k, axis, levels):
    """Solve (R9) at each N in ``levels`` and extrapolate with (R11).

    Parameters
    ----------
    kernel : callable
        kernel(r) -> K(r) for an array of offsets r (one call for all levels).
    k : float
        Reduced frequency.
    axis : float
        Axis eta (fraction of chord aft of the leading edge) of pitch and moments.
    levels : sequence of int
        Panel numbers N0, 2 N0, 4 N0, ... (at most 7).

    Returns
    -------
    A : ndarray (2, 2) complex
    G : ndarray (2,) complex
    error : float
        Estimated absolute error (max over the six coefficients).
    raw : list of (A, G)
        The unextrapolated solutions, level by level.
    """
    levels = list(levels)
    if not 2 <= len(levels) <= len(_BASIS):
        raise ValueError(f"levels: 2..{len(_BASIS)} panel numbers; got {levels!r}")
    offsets = [collocation_offsets(n) for n in levels]
    values = kernel(np.concatenate(offsets))
    raw = []
    start = 0
    for n, r in zip(levels, offsets):
        raw.append(_solve_one(values[start:start + len(r)], n, k, axis))
        start += len(r)
    flat = np.array([np.concatenate([A.ravel(), G]) for A, G in raw])
    best = _fit(levels, flat)
    previous = _fit(levels[1:], flat[1:])
    error = float(np.max(np.abs(best - previous)))
    return best[:4].reshape(2, 2), best[4:], error, raw
