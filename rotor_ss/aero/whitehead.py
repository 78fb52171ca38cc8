"""Whitehead's two-dimensional incompressible flat-plate cascade.

A row of flat plates, gap s, stagger xi, vibrating with interblade phase
angle beta (blade j moves as exp(i(omega t + j beta))), each carrying bound
vorticity with phase exp(i j beta) and shedding a wake that convects at the
free-stream speed U (Whitehead, ARC R&M 3254, 1960; thesis Chapter 2, Tables
3-4; report 001, Sections 6-8).

Nondimensional variables: lengths in semichords b, velocities in U, so that
the reduced frequency is k = omega b / U and the gap is 2 s/c semichords.
With x along the chord (downstream) and y normal to it, blade j + 1 sits at
d = s (sin xi + i cos xi) from blade j.

Method
------
*Row kernel.* The normal velocity induced at x on blade 0 by clockwise
vorticity of unit strength at x' on every blade (phase exp(i n beta)) is
-(1/2 pi) k_beta(x - x') with

    k_beta(zeta) = sum_n e^{i n beta} Re[1 / (zeta - n d)]
                 = (K(zeta; d) + K(zeta; conj d)) / 2,
    K(zeta; d)   = sum_n e^{i n beta} / (zeta - n d)
                 = (2 pi i / d) e^{i beta w} / (e^{2 pi i w} - 1),  w = zeta / d,

for beta in [0, 2 pi). Writing k_beta as a sum of *real* induced velocities
times exp(i n beta) keeps the spatial i of z = x + iy apart from the
temporal i of exp(i omega t): the closed form is evaluated with a single
imaginary unit, but every term it sums is a real velocity.

*Pressure formulation.* The unknown is the pressure jump
Delta p = 2 [a0 cot(theta/2) + sum a_n sin n theta], x = -cos theta (Kutta
condition built in). Total vorticity (bound and wake) follows from
Bernoulli, gamma + i k Gamma(x) = Delta p, with Delta p = 0 in the wake, so that
the upwash is -(1/2 pi) int Delta p(t) L(x - t) dt with

    L(zeta) = k_beta(zeta) - i k int_0^inf e^{-iku} k_beta(zeta - u) du.

For the blade itself (the n = 0 term, 1/zeta) this is the classical
incompressible kernel 1/zeta - i k e^{-ik zeta} [ln|zeta| + ...]: its Cauchy part
is integrated exactly (thin-airfoil integral), its logarithm exactly through
ln|cos t - cos t'| = -ln 2 - 2 sum cos(n t) cos(n t')/n, and the smooth rest
(sine and cosine integrals) by the midpoint rule in theta. The isolated
airfoil is therefore reproduced to rounding (Theodorsen, thesis (2-48)).

For the other blades the kernel r = k_beta - 1/zeta is smooth on the chord;
its wake integral is e^{-ik zeta} [T + int_{-2}^{zeta} e^{ikv} r(v) dv], the running
integral piecewise Chebyshev on [-2, 2] (2n panels, the antiderivative per panel
exactly, summed from -2) and the tail T from -infinity split into (i) the row's
slowly decaying far field, the leading exponentials c e^{i lam v} of the
lattice sums, integrated exactly (for beta = 0 the leading term is the constant
far field of the in-phase row and its integral is the Abel limit 1 / (i k));
(ii) the -1/v that r still carries far downstream, exactly, E1(2 i k); (iii) the
rest of the geometric series in exp(2 pi i v / d), in closed form (the kernel
times the first omitted power), by Gauss-Legendre panels out to where it is
below 1e-14. As many exponentials go to (i) as make (iii) decay at least like
exp(-2 |v|) (m terms: exp(-2 pi m |v| cos xi / s)), unless a longer numerical
tail with fewer exponentials is cheaper (a wide row: about sqrt(s k) terms
instead of s^2 / (s cos xi)), so that the work per frequency stays bounded.

*Loads.* Lift l = int Delta p dx, moment about the leading edge
m = -int Delta p (x + 1) dx; A = l / 2 pi, m / 2 pi (thesis (2-26)). The same
factorization solves three right-hand sides: plunge (v = i k), pitch about the
leading edge (v = -1 - i k (x + 1)) and a convected gust (v = -e^{-ikx}, x from
midchord), so ``coefficients`` and ``gust_coefficients`` share every solve.

*Resolution.* The neighbouring blades pass at s cos xi from the chord; the
number of Glauert modes grows as that distance shrinks, and with k, for the
wavelength 2 pi / k of the wake and the pressure (about 1e-8 absolute
accuracy by default, 1e-10 relative at large k where A grows like k^2;
``tests/test_whitehead.py`` shows the convergence). Frequencies are solved in
blocks that share a resolution and keep the work arrays near 16 MB; a
resolution beyond ``MAX_MODES`` is refused, not truncated (class docstring).

*k -> 0 at beta = 0.* The steady in-phase cascade and the limit k -> 0+
differ: however slowly the row oscillates, its wake still carries the shed
circulation to infinity and the Abel term (i) stays finite. The tables of
the thesis print no exact value there; ``coefficients`` returns the k -> 0+
limit (thesis Table 1, beta = 0, column B0; e.g. A_D = -0.110 at stagger 0,
s/c = 1, leading edge).
"""

from __future__ import annotations

import functools
import math
import threading
import typing
import warnings

import numpy as np
from scipy import sparse, special

from .._validate import integer, positive_scalar, real_array
from .._warnings import ConvergenceWarning
from ._glauert import GlauertCollocation
from .base import prepare_arguments, transfer_gust_axis
from .kussner import sears
from .notation import transfer_axis
from .theodorsen import IsolatedAirfoil

__all__ = ["WhiteheadCascade"]

TWO_PI = 2.0 * np.pi
K_TINY = 1e-12
TAIL_RATE = 2.0       # slowest decay (per semichord) left to the numerical tail of the wake integral
_BLOCK = 2 ** 20      # complex entries per temporary array (16 MB); k and the tail are taken in blocks
RUN_POINTS = 14       # Chebyshev points per panel of the running integral of the row kernel


def _nbytes(entry):
    """Bytes of a kept entry: a tuple of arrays (or None in it), or an object with ``nbytes``."""
    if hasattr(entry, "nbytes"):
        return entry.nbytes
    return sum(a.nbytes for a in entry if a is not None)


class _Kept:
    """Values kept for all cascades under a byte budget, the least recently used dropped first (the newest is
    always kept), safe to share between threads. A value is a tuple of arrays, made read-only when put, or an
    object with ``nbytes`` (a grid); the byte count is kept running (a sum over thousands of entries per put
    was slow)."""

    def __init__(self, max_bytes):
        self.max_bytes = max_bytes
        self._items = {}                                   # most recent last
        self._bytes = 0
        self._lock = threading.Lock()

    def get(self, key):
        with self._lock:
            hit = self._items.pop(key, None)
            if hit is not None:
                self._items[key] = hit
            return hit

    def put(self, key, value):
        if isinstance(value, tuple):
            for a in value:
                if a is not None:
                    a.setflags(write=False)
        with self._lock:
            old = self._items.pop(key, None)               # another thread may have made it meanwhile
            self._bytes += _nbytes(value) - (0 if old is None else _nbytes(old))
            self._items[key] = value
            while len(self._items) > 1 and self._bytes > self.max_bytes:
                self._bytes -= _nbytes(self._items.pop(next(iter(self._items))))
        return value

    def values(self):
        with self._lock:
            return list(self._items.values())

    def clear(self):
        with self._lock:
            self._items.clear()
            self._bytes = 0

    def __len__(self):
        return len(self._items)


#: the row kernel's values, (d, beta, n) -> (r at zeta, r at run_nodes or None)
_ROWS = _Kept(2 ** 26)
#: the solved loads, (cascade, beta, k) -> ((n_k, 2, 3),) (WhiteheadCascade._solved)
_SOLVES = _Kept(2 ** 26)


@functools.lru_cache(maxsize=4096)
def _bernoulli_polynomials(x, n_max):
    """B_1(x)..B_n_max(x) (scipy's Bernoulli numbers, B_1 = -1/2), read-only.

    Cached: every solve builds its row kernels afresh, at the few phase angles a rotor has, and this
    sum in Python cost more than the rest of a kernel (0.65 ms a call)."""
    b = special.bernoulli(n_max)
    out = np.array([sum(math.comb(n, m) * b[m] * x ** (n - m) for m in range(n + 1))
                    for n in range(1, n_max + 1)])
    out.flags.writeable = False
    return out


@functools.lru_cache(maxsize=4)
def _series_weights(n_max):
    """(2 pi i)^(n-1) / n! for n = 1..n_max, read-only (scipy's factorial cost a tenth of a row kernel)."""
    n = np.arange(1, n_max + 1)
    out = (TWO_PI * 1j) ** (n - 1) / special.factorial(n)
    out.flags.writeable = False
    return out


@functools.lru_cache(maxsize=1)
def _gauss_legendre_16():
    """numpy's 16-point Gauss-Legendre rule, read-only: computed once (1 ms a call, one call per solve)."""
    t, w = np.polynomial.legendre.leggauss(16)
    t.flags.writeable = False
    w.flags.writeable = False
    return t, w


class _RowKernel:
    """The kernel K(zeta; d) = sum_n e^{i n beta} / (zeta - n d) for one d and beta."""

    SERIES_RADIUS = 0.2
    SERIES_TERMS = 22

    def __init__(self, d, beta):
        self.d = complex(d)
        self.beta = float(beta)
        # the wake (zeta < 0) lies where Im w > 0 when Im(1/d) < 0, else where Im w < 0
        self.upper = (-1.0 / self.d).imag > 0
        bn = _bernoulli_polynomials(self.beta / TWO_PI, self.SERIES_TERMS)
        # K - 1/zeta = (2 pi i / d) sum_n B_n(x) (2 pi i w)^(n-1) / n!   (|w| < 1)
        self._series = (TWO_PI * 1j / self.d) * bn * _series_weights(self.SERIES_TERMS)

    def regular(self, zeta):
        """K(zeta) - 1/zeta for real zeta (the blade's own 1/zeta removed)."""
        zeta = np.asarray(zeta, dtype=float)
        w = zeta / self.d
        out = np.empty(w.shape, dtype=complex)
        small = np.abs(w) < self.SERIES_RADIUS
        out[small] = np.polynomial.polynomial.polyval(w[small], self._series)
        big = ~small
        out[big] = self._full(w[big]) - 1.0 / zeta[big]
        return out

    def _full(self, w):
        """K from the closed form, in the overflow-free branch for the sign of Im w."""
        out = np.empty(w.shape, dtype=complex)
        c = TWO_PI * 1j / self.d
        up = w.imag >= 0
        wu = w[up]
        out[up] = -c * np.exp(1j * self.beta * wu) / (1.0 - np.exp(TWO_PI * 1j * wu))
        wl = w[~up]
        out[~up] = c * np.exp(1j * (self.beta - TWO_PI) * wl) / (1.0 - np.exp(-TWO_PI * 1j * wl))
        return out

    def wake_exponentials(self, n_terms):
        """The first ``n_terms`` terms c e^{i lam zeta} of K for zeta -> -infinity along the chord.

        Returns arrays (c, lam). The series in exp(2 pi i w) converges on the side of the lattice
        the wake lies on (zeta < 0): K = -c0 sum_{m>=0} e^{i(beta + 2 pi m) w} where Im w > 0,
        K = c0 sum_{m>=1} e^{i(beta - 2 pi m) w} where Im w < 0, c0 = 2 pi i / d.
        """
        c0 = TWO_PI * 1j / self.d
        if self.upper:
            m = np.arange(n_terms)
            return np.full(n_terms, -c0), (self.beta + TWO_PI * m) / self.d
        m = np.arange(1, n_terms + 1)
        return np.full(n_terms, c0), (self.beta - TWO_PI * m) / self.d

    def wake_remainder(self, u, n_terms):
        """K(-u) less its first ``n_terms`` wake exponentials, for u > 0, in closed form.

        The terms left out of the geometric series are K itself times e^{2 pi i n_terms w}
        (Im w > 0) or e^{-2 pi i n_terms w} (Im w < 0), w = -u/d: no cancellation, no overflow.
        """
        w = -np.asarray(u, dtype=float) / self.d
        c0 = TWO_PI * 1j / self.d
        if self.upper:
            return c0 * np.exp(1j * (self.beta + TWO_PI * n_terms) * w) / np.expm1(TWO_PI * 1j * w)
        return -c0 * np.exp(1j * (self.beta - TWO_PI * (n_terms + 1)) * w) / np.expm1(-TWO_PI * 1j * w)


class _Grid(GlauertCollocation):
    """Collocation, quadrature and the blade's own kernel for ``n`` Glauert modes.

    Everything here depends on the resolution alone (not on the geometry, k or beta), so one
    grid serves every cascade; :func:`_grid` caches them.
    """

    def __init__(self, n):
        super().__init__(n)
        self.sign_zeta = np.sign(self.zeta)
        # The running integral int_{-2}^{zeta} e^{ikv} r(v) dv at every zeta = x_c - x_q, piecewise Chebyshev:
        # [-2, 2] in 2n panels of half-width 1/n, RUN_POINTS Chebyshev points each (at the default resolution
        # k <= n, so e^{ikv} turns by at most 1 radian per half-width, and the row kernel's nearest pole,
        # s cos xi >= 16/n off the chord line, lies 16 half-widths away: the degree-13 series is exact to
        # rounding); per panel the antiderivative exactly, the panels' integrals summed from -2, then
        # evaluated at each zeta: about 15 operations per point and k (one global series of degree 2n cost
        # 2n per point, and lost accuracy at high k: 1.6e-7 at s/c = 0.05, k = 60).
        n_p = 2 * n
        width = 4.0 / n_p
        centers = -2.0 + width * (np.arange(n_p) + 0.5)
        x_ch = np.cos(np.pi * (np.arange(RUN_POINTS) + 0.5) / RUN_POINTS)
        self.run_nodes = (centers[:, None] + 0.5 * width * x_ch[None, :]).ravel()
        cdct = (2.0 / RUN_POINTS) * np.cos(np.arange(RUN_POINTS)[:, None] * np.pi
                                           * (np.arange(RUN_POINTS)[None, :] + 0.5) / RUN_POINTS)
        cdct[0] /= 2.0
        integ = np.polynomial.chebyshev.chebint(np.eye(RUN_POINTS), lbnd=-1, scl=0.5 * width, axis=0)
        self._run_map = integ @ cdct                      # samples -> antiderivative from the panel's left end
        z = self.zeta.ravel()
        self._run_panel = np.clip(np.floor((z + 2.0) / width).astype(int), 0, n_p - 1)
        local = (z - centers[self._run_panel]) / (0.5 * width)                # in [-1, 1]
        # T_j(local) at each point as a sparse map from the panels' antiderivative coefficients
        cols = self._run_panel[:, None] * (RUN_POINTS + 1) + np.arange(RUN_POINTS + 1)[None, :]
        self._run_eval = sparse.csr_matrix(
            (np.polynomial.chebyshev.chebvander(local, RUN_POINTS).ravel(), cols.ravel(),
             np.arange(0, z.size * (RUN_POINTS + 1) + 1, RUN_POINTS + 1)), shape=(z.size, n_p * (RUN_POINTS + 1)))
        self._n_panels = n_p
        self.nbytes = sum(v.nbytes for v in vars(self).values() if isinstance(v, np.ndarray)) + sum(
            a.nbytes for a in (self._run_eval.data, self._run_eval.indices, self._run_eval.indptr))

    def running_integral(self, e_run, r_nodes):
        """int_{-2}^{zeta} e^{ikv} r(v) dv at every zeta = x_c - x_q, from r at ``run_nodes``.

        e_run : (nk, len(run_nodes)) complex, e^{ikv} at ``run_nodes``; r_nodes : (len(run_nodes),) complex.
        Returns (nk, n, q).
        """
        nk = e_run.shape[0]
        f = e_run * r_nodes[None, :]
        coef = _real_matmul(f.reshape(nk * self._n_panels, RUN_POINTS), self._run_map.T)
        coef = coef.reshape(nk, self._n_panels, RUN_POINTS + 1)
        total = coef.sum(axis=2)                                   # each panel's integral (T_j(1) = 1)
        start = np.cumsum(total, axis=1) - total                   # from -2 to each panel's left end
        # the real sparse map applied to the real and imaginary parts at once (complex as float pairs)
        flat = np.ascontiguousarray(coef.reshape(nk, -1).T)
        inside = (self._run_eval @ flat.view(float)).view(complex)
        out = start[:, self._run_panel] + inside.T
        return out.reshape(nk, *self.zeta.shape)


_GRIDS = _Kept(2 ** 28)   # grids kept (one of 512 modes holds ~120 MB)


def _grid(n):
    """The :class:`_Grid` of ``n`` Glauert modes, from a cache bounded to 256 MB."""
    grid = _GRIDS.get(n)
    return _GRIDS.put(n, _Grid(n)) if grid is None else grid


class WhiteheadCascade:
    """Whitehead's incompressible flat-plate cascade as an aerodynamic model.

    Parameters
    ----------
    gap_chord : float
        Gap-to-chord ratio s/c, > 0.
    stagger_deg : float
        Stagger angle xi in degrees, |xi| < 90. With x along the chord and y
        normal to it, blade j + 1 sits at (s sin xi, s cos xi) from blade j.
    n_modes : int, optional
        Number of Glauert modes of the pressure jump (collocation points), used
        as given at every k (for convergence studies; it resolves k up to about
        ``n_modes - 20``; a :class:`~rotor_ss.ConvergenceWarning` where the
        default resolution would be more than three times as many),
        4 <= n_modes <= ``MAX_MODES``. By default the count
        follows the geometry (``n_modes`` = max(24, 16 / (s cos xi)) with s in
        semichords, for neighbours that come close) and, per call, the reduced
        frequency (k + 3 k^(1/3) + 12 - 24 more, for the wavelength of the
        wake): about 1e-8 absolute accuracy for k up to 10 and 1e-10 relative
        (A grows like k^2) up to k of several hundred; see
        ``tests/test_whitehead.py`` for the convergence study.

    Raises
    ------
    ValueError
        A geometry whose neighbours come so close to each other's chord lines
        (s/c cos xi below 8 / ``MAX_MODES`` = 0.0156: a tiny gap, or a stagger
        near 90 deg) that the default resolution would need more than
        ``MAX_MODES`` Glauert modes (whatever ``n_modes`` says), or whose wake
        sums would need more than ``MAX_TAIL_TERMS`` terms per frequency (a
        huge gap at a stagger near 90 deg); ``n_modes`` outside
        4..``MAX_MODES``.

    Notes
    -----
    *Limits of the work.* A call whose k needs more than ``MAX_MODES`` modes
    (k beyond about 470) or whose estimated work exceeds ``MAX_WORK`` (about a
    minute) is refused with a ValueError naming k, before any work is done;
    the class attributes may be raised by a user who means it.

    *Kept solutions.* The solved loads of each phase angle and set of
    frequencies are kept for all cascades of the same geometry and
    resolution (module caches bounded in memory): asking again, from this
    cascade or another equal one, returns the same numbers bit for bit
    without solving. :func:`rotor_ss.aero.whitehead.clear_caches` empties
    them.

    *Very wide rows.* The neighbours change the coefficients by about
    (pi/2) / (s/c) at k = 0 (the steady lattice interaction and, at beta = 0,
    the uniform far field of the in-phase row), by C(k) / (s/c)^2 once
    k s/c >> 1 (the dipole field of a neighbour and its wake): measured
    1.6e-5 and 1.2e-10 at s/c = 1e5, k = 0 and k = 2. From
    s/c cos xi >= ``ISOLATED_GAP_CHORD`` = 1e8, where that is below 1.6e-8
    (the solver's own accuracy), the coefficients are those of the isolated
    airfoil, Theodorsen (2-48) and Sears.

    Examples
    --------
    >>> import numpy as np, rotor_ss as rs
    >>> cas = rs.WhiteheadCascade(gap_chord=1.0, stagger_deg=45.0)
    >>> A = cas.coefficients(np.array([0.1, 0.5, 1.0])[:, None], np.deg2rad([0, 36, 72]))
    >>> A.shape
    (3, 3, 2, 2)
    >>> cas.gust_coefficients(0.5, np.deg2rad(36)).shape
    (2,)
    """

    #: Fewest and most Glauert modes; a resolution beyond MAX_MODES is refused (the cost grows like n^3:
    #: about 5 s per frequency at 512 modes).
    MIN_MODES = 24
    MAX_MODES = 512
    #: Most exponentials plus tail nodes of the wake sums per frequency (a huge gap at a stagger near 90 deg).
    MAX_TAIL_TERMS = 2 ** 22
    #: Largest estimated work of one call (operations, about one minute); beyond it the call is refused.
    MAX_WORK = 2e10
    #: From this s/c cos(xi) on the cascade is the isolated airfoil (the neighbours' effect below 1.6e-8).
    ISOLATED_GAP_CHORD = 1e8

    def __init__(self, gap_chord, stagger_deg, n_modes=None):
        self.gap_chord = positive_scalar("gap_chord", gap_chord,
                                         allowed="finite and > 0 (gap-to-chord ratio s/c)")
        self.stagger_deg = float(real_array("stagger_deg", stagger_deg, ndim=0, minimum=-90.0, strict=True,
                                            maximum=90.0, allowed="finite and strictly between -90 and 90 "
                                            "(stagger angle in degrees)"))
        if abs(self.stagger_deg) >= 90.0:
            raise ValueError(f"stagger_deg must be strictly between -90 and 90 degrees; got {stagger_deg!r}")
        xi = np.deg2rad(self.stagger_deg)
        self._s = 2.0 * self.gap_chord                          # gap in semichords
        with np.errstate(over="ignore", invalid="ignore"):      # a row wider than 1e308 is the isolated airfoil
            self._d = complex(self._s * np.sin(xi), self._s * np.cos(xi))   # blade j+1 relative to blade j
        self._normal_gap = self._s * np.cos(xi)                 # distance of a neighbour from the chord line
        self._fixed = n_modes is not None
        # beyond ISOLATED_GAP_CHORD the neighbours' effect is below the solver's accuracy (class docstring)
        self._isolated = self._normal_gap / 2.0 >= self.ISOLATED_GAP_CHORD
        with np.errstate(over="ignore", divide="ignore"):
            need = np.float64(16.0) / self._normal_gap          # inf for a subnormal gap
        # no resolution within MAX_MODES serves neighbours that close, whatever n_modes says
        if need > self.MAX_MODES:
            raise ValueError(
                f"WhiteheadCascade(gap_chord={self.gap_chord:g}, stagger_deg={self.stagger_deg:g}): the "
                f"neighbouring blades pass {self._normal_gap / 2:.3g} chords (gap_chord * cos(stagger_deg)) "
                f"from each other's chord lines; resolving them needs about {need:.3g} Glauert modes, more than "
                f"MAX_MODES = {self.MAX_MODES}. gap_chord * cos(stagger_deg) must be at least "
                f"{8.0 / self.MAX_MODES:.3g} (a larger gap, or a stagger further from 90 deg)")
        if n_modes is None:
            n_modes = max(self.MIN_MODES, math.ceil(need))
        else:
            n_modes = integer("n_modes", n_modes, minimum=4, maximum=self.MAX_MODES)
        self.n_modes = n_modes
        if not self._isolated:
            # refuse up front a row whose wake sums alone would be out of bounds at small k
            self._tail_plan(1.0)

    def __repr__(self):
        return f"WhiteheadCascade(gap_chord={self.gap_chord:g}, stagger_deg={self.stagger_deg:g})"

    # ------------------------------------------------------------ resolution
    def _modes_for(self, k):
        """Glauert modes used at each reduced frequency (k a sorted 1-d array)."""
        if self._fixed:
            return np.full(k.shape, self.n_modes)
        # the wavelength 2 pi / k of the wake and of the pressure: k + 3 k^(1/3) + 12 modes beyond
        # what the geometry asks (the first MIN_MODES serve both)
        extra = np.maximum(0.0, k + 3.0 * np.cbrt(k) + 12.0 - self.MIN_MODES)
        n = 8.0 * np.ceil((self.n_modes + extra) / 8.0)
        return np.minimum(n, 2.0 ** 40).astype(np.int64)          # (a huge k is refused by _check_work)

    @property
    def k_limit(self):
        """Largest reduced frequency the default resolution serves within ``MAX_MODES`` Glauert modes."""
        if self._fixed or self._isolated:
            return math.inf
        return self.k_limit_of(self.MAX_MODES)

    def k_limit_of(self, n_modes):
        """Largest k whose default resolution (geometry and k) is at most ``n_modes`` modes."""
        geometric = max(self.MIN_MODES, math.ceil(16.0 / self._normal_gap))
        lo, hi = 0.0, float(max(n_modes, 1))
        for _ in range(60):                     # bisection on the (monotone) mode count
            mid = 0.5 * (lo + hi)
            extra = max(0.0, mid + 3.0 * np.cbrt(mid) + 12.0 - self.MIN_MODES)
            lo, hi = (mid, hi) if 8.0 * math.ceil((geometric + extra) / 8.0) <= n_modes else (lo, mid)
        return lo

    def _tail_plan(self, k_max):
        """Terms of the wake sums for frequencies up to ``k_max``: (m, rate, length, panel, work per k).

        m wake exponentials of each lattice sum are integrated exactly; the remainder decays like
        exp(-rate |v|) (rate = 2 pi m s cos xi / s^2, semichords) and is integrated numerically over
        ``length`` by Gauss-Legendre panels of width ``panel``. Enough exponentials that the remainder
        decays at least like exp(-TAIL_RATE |v|), unless a longer numerical tail with fewer
        exponentials costs less (a wide gap: about sqrt(s k_max) terms instead of s^2 / (s cos xi)).
        """
        s, gn = self._s, self._normal_gap
        with np.errstate(over="ignore"):                            # floats throughout: inf is refused below
            ratio = np.float64(s) * s / gn
            m_short = max(2.0, np.ceil(TAIL_RATE * ratio / TWO_PI))
            # nodes ~ 16 * 33 / (rate * panel) with panel <= min(gn, 8 / k_max): q / m for m exponentials
            q = 16.0 * 33.0 * ratio / TWO_PI * max(1.0 / gn, max(k_max, 1e-3) / 8.0)
            m = max(2.0, min(m_short, np.ceil(np.sqrt(q))))
            rate = TWO_PI * m / ratio
            length = 33.0 / rate                                    # e^-33 ~ 5e-15
            panel = min(gn, 8.0 / max(k_max, 1e-3), 4.0 / rate, length)
            work = m + 16.0 * np.ceil(length / panel)
        if not work <= self.MAX_TAIL_TERMS:                         # also NaN, inf
            raise ValueError(
                f"WhiteheadCascade(gap_chord={self.gap_chord:g}, stagger_deg={self.stagger_deg:g}): the wake sums "
                f"of this row would need about {work:.3g} terms per frequency at k = {k_max:g} (more than "
                f"MAX_TAIL_TERMS = {self.MAX_TAIL_TERMS}): the blades lie almost on each other's chord lines "
                f"{self.gap_chord:g} chords apart. Use a stagger further from 90 deg or a smaller gap_chord "
                "(or IsolatedAirfoil for a row that wide)")
        return int(m), float(rate), float(length), float(panel), float(work)

    def _tail_nodes(self, k_max):
        """(m, nodes, weights): m exponentials and Gauss-Legendre panels on [2, 2 + length] for the far tail."""
        m, rate, length, panel, _ = self._tail_plan(k_max)
        n_panels = int(math.ceil(length / panel))
        t, w = _gauss_legendre_16()
        edges = 2.0 + np.linspace(0.0, length, n_panels + 1)
        half = 0.5 * np.diff(edges)
        mid = 0.5 * (edges[1:] + edges[:-1])
        return m, (mid[:, None] + half[:, None] * t[None, :]).ravel(), (half[:, None] * w[None, :]).ravel()

    def _check_work(self, k):
        """Refuse, before any work, a call whose k needs more than MAX_MODES modes or more than MAX_WORK."""
        if k.size == 0:
            return
        k_max = float(k.max())
        if self._isolated:
            if k_max > 1e150:
                raise ValueError(f"k = {k_max:g}: the coefficients (about k^2 / 2) overflow; k must be at most 1e150")
            return
        reach = self.k_limit_of(self.MAX_MODES)
        if k_max > reach:
            need = self.n_modes + k_max + 3.0 * np.cbrt(k_max) + 12.0 - self.MIN_MODES
            raise ValueError(
                f"k = {k_max:g} needs about {need:.4g} Glauert modes for the wavelength 2 pi / k of the wake, more "
                f"than MAX_MODES = {self.MAX_MODES} (about 5 s per frequency at 512 modes); k must be at most "
                f"{reach:.4g} at this geometry")
        if self._fixed and k_max > self.k_limit_of(3 * self.n_modes):
            served = self.k_limit_of(self.n_modes)
            least = max(self.MIN_MODES, math.ceil(16.0 / self._normal_gap))
            warnings.warn(f"WhiteheadCascade(n_modes={self.n_modes}): k = {k_max:g} is not resolved (the default "
                          "resolution there is more than three times n_modes; "
                          + (f"{self.n_modes} modes serve k up to about {served:.3g})" if served > 0 else
                             f"this geometry asks for at least {least} modes at any k)"),
                          ConvergenceWarning, stacklevel=4)
        modes = self._modes_for(k)
        tail = self._tail_plan(k_max)[4]
        n = modes.astype(float)
        work = float(np.sum(4.0 * n ** 3 + 60.0 * n ** 2 + 2.0 * tail))
        if work > self.MAX_WORK:
            raise ValueError(
                f"k: {k.size} frequencies up to k = {k_max:g} would take about {work:.2g} operations (more than "
                f"MAX_WORK = {self.MAX_WORK:.2g}, about a minute); split the call, use fewer or lower "
                "frequencies, or raise WhiteheadCascade.MAX_WORK")

    # ------------------------------------------------------------- solver
    def _solve_beta(self, k, beta):
        """Loads about the leading edge for one beta in [0, 2 pi) and a sorted array of k: (n_k, 2, 3).

        Rows lift and moment, columns plunge h/b, pitch alpha and gust w0/U (one factorization, three
        right-hand sides). The frequencies are taken in blocks that share a resolution and keep the
        temporaries (n_k x n x 2n complex) near ``_BLOCK`` entries.
        """
        kern = (_RowKernel(self._d, beta), _RowKernel(np.conj(self._d), beta))
        out = np.empty((k.size, 2, 3), dtype=complex)
        modes = self._modes_for(k)
        for n in np.unique(modes):
            grid = _grid(int(n))
            idx = np.flatnonzero(modes == n)
            r_zeta, r_nodes = self._row_values(kern, grid, beta, bool(np.any(k[idx] > K_TINY)))
            step = max(1, _BLOCK // (2 * grid.n * grid.n))
            for i in range(0, idx.size, step):
                sel = idx[i:i + step]
                out[sel] = self._solve_block(grid, kern, k[sel], beta, r_zeta, r_nodes)
        return out

    def _row_values(self, kern, grid, beta, nodes):
        """The row kernel r = k_beta - 1/zeta (independent of k) at ``grid.zeta`` and, if ``nodes``, at
        ``grid.run_nodes`` (else None), read-only. Kept per (geometry, beta, grid) for all cascades (module
        cache): a flutter search solves the same few angles at many k, a command line or a map makes the
        same cascade again, and these values are the same computation each time."""
        key = (self._d, beta, grid.n)
        hit = _ROWS.get(key)
        if hit is None:
            hit = _ROWS.put(key, (0.5 * (kern[0].regular(grid.zeta) + kern[1].regular(grid.zeta)), None))
        if nodes and hit[1] is None:
            hit = _ROWS.put(key, (hit[0], 0.5 * (kern[0].regular(grid.run_nodes) + kern[1].regular(grid.run_nodes))))
        return hit

    def _wake_tail(self, kern, k):
        """T(k) = int_{-inf}^{-2} e^{ikv} r(v) dv of the row kernel r, for k > 0 (1-d array).

        (i) the leading wake exponentials c e^{i lam v} of both lattice sums, exactly (the Abel
        limit 1/(ik) where lam = 0, the in-phase row at beta = 0); (ii) the -1/v that r carries
        far downstream, exactly, E1(2ik); (iii) the closed-form remainder by Gauss-Legendre panels.
        """
        tail = special.exp1(2j * k)
        m, u, w = self._tail_nodes(float(k.max()))
        step = max(1, _BLOCK // k.size)
        for ker in kern:
            c, lam = ker.wake_exponentials(m)
            for j in range(0, m, step):
                kl = k[:, None] + lam[None, j:j + step]
                tail += (0.5 * c[None, j:j + step] * np.exp(-2j * kl) / (1j * kl)).sum(axis=1)
        step = max(1, _BLOCK // min(u.size, _BLOCK))
        for i in range(0, u.size, _BLOCK):
            rem = 0.5 * (kern[0].wake_remainder(u[i:i + _BLOCK], m) + kern[1].wake_remainder(u[i:i + _BLOCK], m))
            ui, wi = u[i:i + _BLOCK], w[i:i + _BLOCK]
            for j in range(0, k.size, step):
                tail[j:j + step] += (wi[None, :] * np.exp(-1j * k[j:j + step, None] * ui[None, :])) @ rem
        return tail

    def _solve_block(self, grid, kern, k, beta, r_zeta, r_nodes):
        """Loads about the leading edge for one beta and a block of k, on one grid: (nk, 2, 3).

        Unknown: the pressure jump Dp = 2 [a0 cot(theta/2) + sum a_n sin(n theta)]. The upwash
        it induces, with its wake (Delta p = 0 there), is -(1/2pi) int Dp(t) L(x - t) dt with
        L(zeta) = k_beta(zeta) - i k int_0^inf e^{-iku} k_beta(zeta - u) du. ``r_zeta`` and ``r_nodes``
        are the row kernel r = k_beta - 1/zeta at ``grid.zeta`` and ``grid.run_nodes``.
        """
        n = grid.n
        nk = k.size
        zeta = grid.zeta                                           # (n, q)
        basis = grid.basis_q
        blade = _blade_matrix(grid, k)
        # below K_TINY the k -> 0+ limit is used (the difference is O(k log k)); it keeps 1/(ik) finite;
        # k is sorted, so those are the first p0
        p0 = nk - blade.e_zeta.shape[0]
        # --- the other blades: L_row(zeta) = r(zeta) - i k e^{-ik zeta} [T + int_{-2}^zeta e^{ikv} r(v) dv]
        lrow = np.empty((nk, n, zeta.shape[1]), dtype=complex)
        lrow[:p0] = r_zeta
        if p0 < nk:
            kp1 = k[p0:]
            total = grid.running_integral(blade.e_run, r_nodes)
            total += self._wake_tail(kern, kp1)[:, None, None]
            total *= blade.e_zeta
            total *= -1j * kp1[:, None, None]
            lrow[p0:] = total + r_zeta
        if beta == 0.0 and p0 > 0:
            # k -> 0+ at beta = 0: the Abel term of the in-phase row's uniform far field survives
            # (the m = 0 exponential of the lattice sum whose wake side has Im w > 0, lam = 0)
            for ker in kern:
                if ker.upper:
                    lrow[:p0] -= 0.5 * ker.wake_exponentials(1)[0][0]
        mat = blade.matrix - (grid.wq / TWO_PI) * _stacked_times_real(lrow, basis)
        # Right-hand sides: the upwash the blade's vorticity must induce (normal velocity per U).
        # plunge h/b = 1: v = i k;  pitch alpha = 1 about the LE: v = -1 - i k (x + 1);
        # gust w0/U = 1 convected from midchord, w = e^{-ikx}: the induced upwash cancels it, v = -e^{-ikx}
        # (at k = 0 the gust's -1 is the pitch's -1: a frozen gust is an incidence change)
        xc = grid.xc[None, :]
        rhs = np.empty((nk, n, 3), dtype=complex)
        rhs[:, :, 0] = 1j * k[:, None]
        rhs[:, :, 1] = -1.0 - 1j * k[:, None] * (xc + 1.0)
        rhs[:, :, 2] = -np.exp(-1j * k[:, None] * xc)
        a = np.linalg.solve(mat, rhs)                                   # (nk, n, 3), one factorization
        mu = grid.moments @ a                                           # (nk, 2, 3)
        out = np.empty((nk, 2, 3), dtype=complex)
        out[:, 0, :] = mu[:, 0, :] / TWO_PI                              # lift
        out[:, 1, :] = -(mu[:, 0, :] + mu[:, 1, :]) / TWO_PI             # moment about the LE
        return out

    # ------------------------------------------------------------- loads
    def _loads(self, k, beta):
        """Lift and moment about the leading edge for plunge, pitch and gust: shape k.shape + (2, 3).

        ``k`` and ``beta`` are validated, broadcast float arrays. Every distinct beta (mod 2 pi) is one
        batched solve over its distinct k (:meth:`_solved`), so ``coefficients`` and ``gust_coefficients``
        share every solve.
        """
        shape = k.shape
        kf = k.ravel()
        bf = np.mod(beta.ravel(), TWO_PI)
        bf = np.where(np.isclose(bf, TWO_PI, rtol=0, atol=1e-13) | np.isclose(bf, 0, rtol=0, atol=1e-13), 0.0, bf)
        self._check_work(np.unique(kf))
        if self._isolated:
            out = _isolated_loads(kf)
        else:
            out = np.empty((kf.size, 2, 3), dtype=complex)
            for b in np.unique(bf):
                sel = bf == b
                ks, inv = np.unique(kf[sel], return_inverse=True)
                out[sel] = self._solved(ks, float(b))[inv]
        if not np.all(np.isfinite(out)):
            raise ValueError(f"k up to {kf.max():g}: the coefficients overflow (they grow like k^2); k must be "
                             f"at most {min(self.k_limit, 1e150):.4g}")
        return out.reshape(shape + (2, 3))

    def _solved(self, k, beta):
        """:meth:`_solve_beta`, kept (read-only) for every cascade of the same geometry and resolution
        (module cache): a flutter search, the routes that check each other, a fit and its check, the
        tuned and mistuned rotors of one study all ask for the same angles at the same k, and the answer
        is the same computation each time. The key is the sorted k exactly: the wake tail is planned for
        the largest k of the call, so a k solved beside other frequencies may differ in the last digits."""
        key = (type(self), self._d, self.n_modes, self._fixed, self.MIN_MODES, beta, k.tobytes())
        hit = _SOLVES.get(key)
        if hit is None:
            hit = _SOLVES.put(key, (self._solve_beta(k, beta),))
        return hit[0]

    def coefficients(self, k, beta=0.0, axis=0.0):
        """Cascade coefficients [[A_A, A_B], [A_C, A_D]] about the axis eta.

        Parameters
        ----------
        k : array_like
            Reduced frequency omega b / U, >= 0.
        beta : array_like
            Interblade phase angle, radians (any real value; periodic in 2 pi).
            0 < beta < pi is a forward wave.
        axis : float
            Axis eta, fraction of chord aft of the leading edge.

        Returns
        -------
        ndarray of complex, shape broadcast(k, beta).shape + (2, 2)
            At beta = 0 (mod 2 pi) and k = 0 the k -> 0+ limit (see the module
            docstring).

        Raises
        ------
        ValueError
            Bad arguments, or a k beyond :attr:`k_limit` or a call above
            ``MAX_WORK`` (class docstring).
        """
        k, beta, eta = prepare_arguments(k, beta, axis)
        out = self._loads(k, beta)[..., :2]
        if eta != 0.0:
            out = transfer_axis(out, eta, 0.0)
        return out

    def gust_coefficients(self, k, beta=0.0, axis=0.0):
        """Loads [G_L, G_M] of a transverse gust convected with the flow, docs/theory.md (I1).

        The gust's upwash (normal velocity, positive up) on blade j is
        w0 exp(i(omega t - k x / b) + i j beta), x measured from the blade's
        midchord; its loads are

            l = 2 pi rho U b w0 G_L,      m / b = 2 pi rho U b w0 G_M,

        lift up, moment nose up about the axis eta (G_M moves to eta as
        G_M + 2 eta G_L). It is the integral equation of :meth:`coefficients`
        whose right-hand side is the upwash v the blades' own vorticity must
        induce: the blade's normal velocity less the oncoming flow's. Here the
        blade is still and the oncoming flow carries the gust, so
        v = -w(x) = -exp(-i k x) (per w0 / U), solved in the same factorization
        (a call with the same k and beta as a recent ``coefficients`` call
        reuses its solve, and the other way round).

        Sign, and k -> 0: pitch alpha nose up about the leading edge moves the
        surface z = -alpha (x + 1) (x, z in semichords), v = dz/dt + U dz/dx =
        -alpha (1 + i k (x + 1)) U; at k = 0 that is -U alpha, the right-hand
        side of the gust w0 = U alpha: a frozen gust is the incidence change
        alpha (the relative flow from below), so G_L(0, beta) = A_B(0, beta) and
        G_M(0, beta) = A_D(0, beta) about the leading edge. At beta = 0
        (mod 2 pi), k = 0 the k -> 0+ limit is returned, as :meth:`coefficients`
        does (it equals A_B, A_D there too).

        Wide gap: G_L tends to Sears' function S(k) = C(k) (J0(k) - i J1(k)) +
        i J1(k) and G_M about the leading edge to -S / 2 (the gust lift of the
        isolated airfoil acts at the quarter chord), the difference falling like
        1 / (s/c)^2 for k s/c >> 1, as for the motion coefficients.

        Parameters
        ----------
        k : array_like
            Reduced frequency omega b / U, >= 0.
        beta : array_like
            Interblade phase angle of the gust, radians (periodic in 2 pi).
        axis : float
            Axis eta of the moment, fraction of chord aft of the leading edge.

        Returns
        -------
        ndarray of complex, shape broadcast(k, beta).shape + (2,)
            [G_L, G_M].
        """
        k, beta, eta = prepare_arguments(k, beta, axis)
        out = self._loads(k, beta)[..., 2]
        return transfer_gust_axis(out, eta, 0.0)


_BLADE = _Kept(2 ** 26)    # the blade's own matrices and phase factors (all cascades)


class _Blade(typing.NamedTuple):
    """What a block of sorted k on one grid needs that depends on neither the geometry nor beta (read-only
    arrays; ``e_zeta`` and ``e_run`` for the k above K_TINY only, the last of the block)."""
    matrix: np.ndarray      # (nk, n, n) the blade's own part of the collocation matrix
    e_zeta: np.ndarray      # (nk+, n, q) e^{-ik(x - t)} at grid.zeta
    e_run: np.ndarray       # (nk+, len(grid.run_nodes)) e^{ikv} at grid.run_nodes


def _blade_matrix(grid, k):
    """The blade's own part of the collocation matrix for a block of sorted k on ``grid`` (a :class:`_Blade`).

    1/zeta (exact), A(zeta) log|zeta| (exact), B(zeta) (midpoint). It depends on the resolution and k
    alone, not on the geometry or beta, so every phase angle of a cascade, and every cascade of a map
    on the same k grid, shares it (kept by (n, k); a fit's nine angles solved it nine times before), and
    with it the phase factors of the other blades' kernel, which depend on k and the grid alone as well.
    """
    key = (grid.n, k.tobytes())
    hit = _BLADE.get(key)
    if hit is not None:
        return hit
    n, nk, basis = grid.n, k.size, grid.basis_q
    mat = np.broadcast_to(grid.iso.astype(complex), (nk, n, n)).copy()
    pos = k > K_TINY
    kp = k[pos][:, None, None]
    e_t = np.exp(1j * k[pos][:, None] * grid.xq[None, :])                # e^{ikt}, (nk, q)
    e_x = np.exp(-1j * k[pos][:, None] * grid.xc[None, :])               # e^{-ikx}, (nk, n)
    e_zeta = e_x[:, :, None] * e_t[:, None, :]                            # e^{-ik(x - t)}
    e_run = np.exp(1j * k[pos][:, None] * grid.run_nodes[None, :])
    if np.any(pos):
        logpart = _real_matmul(grid.log_map, e_t[:, :, None] * basis[None])
        mat[pos] += (1j * kp / TWO_PI) * e_x[:, :, None] * logpart
        si, ci = special.sici(kp * grid.abs_zeta[None])
        bker = -1j * kp * e_zeta * (ci - grid.log_abs_zeta[None] + 1j * (0.5 * np.pi + grid.sign_zeta[None] * si))
        mat[pos] -= (grid.wq / TWO_PI) * _stacked_times_real(bker, basis)
    return _BLADE.put(key, _Blade(mat, e_zeta, e_run))


def _isolated_loads(k):
    """Theodorsen (2-48) and Sears about the leading edge in the layout of ``_loads``: (n_k, 2, 3)."""
    out = np.empty((k.size, 2, 3), dtype=complex)
    out[:, :, :2] = IsolatedAirfoil().coefficients(k, 0.0, axis=0.0)
    S = sears(k)
    out[:, 0, 2] = S
    out[:, 1, 2] = -0.5 * S                     # the gust lift acts at the quarter chord
    return out


def _stacked_times_real(a, b):
    """a @ b for a complex stack a (..., m, q) and a real matrix b (q, n), as one real product each
    for the real and imaginary parts (numpy's stacked complex-times-real matmul does not use BLAS)."""
    return _real_matmul(a.reshape(-1, a.shape[-1]), b).reshape(a.shape[:-1] + (b.shape[1],))


def _real_matmul(a, b):
    """a @ b where one factor is real: two real products instead of a complex one."""
    if np.iscomplexobj(a) and not np.iscomplexobj(b):
        return (a.real @ b) + 1j * (a.imag @ b)
    if np.iscomplexobj(b) and not np.iscomplexobj(a):
        return (a @ b.real) + 1j * (a @ b.imag)
    return a @ b


def clear_caches():
    """Empty the values kept for all cascades: grids, blade matrices, row-kernel values and solved loads.

    They are kept so that a cascade, or another of the same geometry, answers a repeated question from
    memory; clearing frees their memory and makes the next call solve from the start (a cold timing).
    The answers do not change.
    """
    for kept in (_GRIDS, _BLADE, _ROWS, _SOLVES):
        kept.clear()
