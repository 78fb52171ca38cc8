"""Running integrals of smooth complex functions by Chebyshev panels.

F(r) = int_{b_0}^{r} f(u) du at many points r: f is sampled at the Chebyshev-Gauss points of each
panel [b_i, b_{i+1}], its Chebyshev series is integrated exactly (numpy's ``chebint``), and the panel
totals are accumulated. For f analytic in a strip of half-width d about the real axis and panels of
width w <= d, degree n gives an error of order (1 + 2 d / w)^(-n) (Bernstein ellipse).
"""

from __future__ import annotations

import numpy as np
from numpy.polynomial import chebyshev as C

__all__ = ["panels", "running_integral"]


def panels(a, b, width):
    """Breakpoints a = b_0 < ... < b_P = b with panels no wider than ``width``."""
    n = max(1, int(np.ceil((b - a) / width - 1e-12)))
    return np.linspace(a, b, n + 1)


def running_integral(f, breaks, r, degree=32):
    """int_{breaks[0]}^{r} f(u) du for every r in [breaks[0], breaks[-1]].

    Parameters
    ----------
    f : callable
        Vectorized f(u) for real u (complex values). Never called at the breakpoints.
    breaks : ndarray
        Increasing panel breakpoints.
    r : ndarray
        Points where the running integral is wanted.
    degree : int
        Chebyshev points per panel.

    Returns
    -------
    ndarray of complex, shape of ``r``
    """
    breaks = np.asarray(breaks, dtype=float)
    r = np.asarray(r, dtype=float)
    n_panel = len(breaks) - 1
    j = np.arange(degree)
    t = np.cos(np.pi * (j + 0.5) / degree)                 # Chebyshev-Gauss points in (-1, 1)
    mid = 0.5 * (breaks[1:] + breaks[:-1])
    half = 0.5 * (breaks[1:] - breaks[:-1])
    u = mid[:, None] + half[:, None] * t[None, :]          # (panel, point)
    values = np.asarray(f(u.ravel()), dtype=complex).reshape(n_panel, degree)
    # Chebyshev coefficients from values at the Gauss points (discrete cosine transform)
    cos = np.cos(np.pi * np.outer(np.arange(degree), j + 0.5) / degree)
    coef = (2.0 / degree) * values @ cos.T                 # (panel, degree)
    coef[:, 0] *= 0.5
    # antiderivative in t, zero at t = -1, scaled to u
    anti = C.chebint(coef.T, lbnd=-1, axis=0).T * half[:, None]   # (panel, degree + 1)
    totals = C.chebval(1.0, anti.T)                        # integral over each panel
    offset = np.concatenate([[0.0], np.cumsum(totals)])
    idx = np.clip(np.searchsorted(breaks, r, side="right") - 1, 0, n_panel - 1)
    tr = (r - mid[idx]) / half[idx]
    out = _clenshaw(anti[idx], tr) + offset[idx]
    return out


def _clenshaw(coef, t):
    """sum_k coef[p, k] T_k(t[p]) for every p (one coefficient row per point)."""
    b1 = np.zeros(t.shape, dtype=complex)
    b2 = np.zeros(t.shape, dtype=complex)
    for k in range(coef.shape[1] - 1, 0, -1):
        b1, b2 = 2.0 * t * b1 - b2 + coef[:, k], b1
    return t * b1 - b2 + coef[:, 0]
