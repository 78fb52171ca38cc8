"""Sharp-edged gust: Sears' and Kussner's functions, the moment after a step in angle of attack, (4-1), (4-2).

Thesis Section 4.1 treats engine-order forcing as quasi-steady: a blade meeting
a step change in inflow angle alpha_0 (a sharp-edged gust w_0 = U alpha_0
whose front reaches the leading edge at s = 0) carries the lift and the moment
about midchord

    L = 2 pi rho U b w_0 psi(s),      M = 2 pi rho U^2 b^2 alpha_0 [psi(s) / 2]          (4-1)

with Kussner's function psi(s) and s = U t / b the distance travelled in
semichords; the gust lift acts at the quarter chord, so about an axis a
semichords aft of midchord (a = 2 eta - 1) the moment factor is (a + 1/2) psi.
"About 20 semichords" of travel bring psi near its final value 1, so the
forcing is quasi-steady when a blade travels 20 b per half-cycle of the
inflow variation, R / b >= 20 n / pi (4-2) for engine order n.

psi(s) is the indicial response whose frequency response is the Sears
function referred to the leading edge,

    S(k) = [J0(k) - i J1(k)] C(k) + i J1(k)   (gust referred to midchord, exp(i omega t))
    S_LE(k) = S(k) exp(-i k)                   (gust front at the leading edge)
    psi(s) = (2 / pi) int_0^inf Re S_LE(k) sin(k s) / k dk,

evaluated exactly (to about 1e-10) and vectorized, by one of four forms
(docs/theory.md (I3)):

- 0 < s <= 1: the small-s series psi = sqrt(s) sum_n d_n s^n, psi ~ sqrt(2 s) / pi:
  the inverse Laplace transform, term by term, of the large-p expansion of
  S_LE(p) / p = e^{-p} [(I0 - I1) C(p) + I1] / p in powers of p^(-n - 3/2)
  (Hankel's expansions of I0, I1, K0, K1; the e^{-2p} parts act only from
  s = 2 on, when the gust front leaves the trailing edge). The series
  converges for s < 2; 64 terms below s = 1.
- 1 < s <= 2: sqrt(s) times a Chebyshev interpolant of psi / sqrt(s) (analytic
  there), built once from the sine transform above by ``scipy.integrate.quad``
  (QAWO/QAWF with a sine weight) at 24 points.
- 2 < s < 2e4: the branch-cut integral: closing the inverse Laplace transform
  around the cut of C(p) along the negative real axis (the arcs vanish once
  s > 2, where e^{p (s - 2)} decays),

      psi(s) = 1 - int_0^inf e^{-x (s - 1)} [I0(x) + I1(x)] dx
                     / (x^2 [(K0(x) - K1(x))^2 + pi^2 (I0(x) + I1(x))^2]),

  by Gauss-Legendre on geometric panels.
- s >= 2e4: the large-s expansion 1 - 1/s - (2 ln s + 2 ln 2 - 1/2)/s^2
  (:func:`kussner_asymptote`).

The two classical exponential approximations (Sears and Sparks 1941; R. T.
Jones) are available for comparison (:func:`kussner_approximation`).

Nothing here imports matplotlib.
"""

from __future__ import annotations

import cmath
import functools
import warnings
from dataclasses import dataclass

import numpy as np
from scipy import integrate, special

from .._validate import choice, integer, real_array
from .._warnings import QuasiSteadyWarning
from .base import check_axis
from .theodorsen import theodorsen

__all__ = [
    "sears",
    "kussner_function",
    "kussner_asymptote",
    "kussner_approximation",
    "step_gust_response",
    "StepGustResponse",
    "quasi_steady_radius",
    "quasi_steady_check",
    "QuasiSteadyCheck",
    "KUSSNER_SEARS_SPARKS",
    "KUSSNER_JONES",
]

#: psi(s) ~ 1 - sum a_i exp(-b_i s), Sears and Sparks (1941): (a_i, b_i)
KUSSNER_SEARS_SPARKS = ((0.236, 0.058), (0.513, 0.364), (0.171, 2.42))
#: R. T. Jones's two-term approximation: (a_i, b_i)
KUSSNER_JONES = ((0.5, 0.13), (0.5, 1.0))

TWO_PI = 2.0 * np.pi

#: Semichords of travel the thesis allows per half-cycle of forcing, Section 4.1 and (4-2).
SEMICHORDS_PER_HALF_CYCLE = 20.0
#: From this s on, :func:`kussner_function` is the large-s expansion :func:`kussner_asymptote`.
ASYMPTOTIC_S = 2e4
#: Up to this s, :func:`kussner_function` is its small-s series.
SERIES_S = 1.0
#: Most values one :func:`kussner_function` call evaluates (about 10 us each).
MAX_POINTS = 10 ** 7
_SERIES_TERMS = 64
_MID_POINTS = 24
_BLOCK = 2 ** 20


def sears(k):
    """Sears' function S(k) for a sinusoidal gust referred to midchord, exp(i omega t).

    S(k) = [J0(k) - i J1(k)] C(k) + i J1(k), C(k) Theodorsen's function; the
    lift is 2 pi rho U b w_0 S(k) exp(i omega t) for the upwash w_0
    exp(i omega t) at midchord. S(0) = 1 and |S| ~ 1 / sqrt(2 pi k) for large k.

    Parameters
    ----------
    k : array_like
        Reduced frequency omega b / U >= 0.

    Returns
    -------
    ndarray of complex
    """
    k = real_array("k", k, minimum=0.0, allowed="finite and >= 0 (reduced frequency omega b / U)")
    C = theodorsen(k)
    return (special.j0(k) - 1j * special.j1(k)) * C + 1j * special.j1(k)


def _re_sears_le(k):
    """Re S_LE(k) = Re[S(k) exp(-i k)] for one k > 0: the integrand of the sine transform.

    The same function as ``sears(k) * exp(-1j * k)`` without its validation and array handling
    (QUADPACK calls this some 600 times per psi(s); the checked path cost 47 us a call, this 3 us).
    """
    h1 = complex(special.hankel2e(1, k))
    h0 = complex(special.hankel2e(0, k))
    C = h1 / (h1 + 1j * h0)                         # Theodorsen's C(k), as in theodorsen()
    j0 = float(special.j0(k))
    j1 = float(special.j1(k))
    return (((j0 - 1j * j1) * C + 1j * j1) * cmath.exp(-1j * k)).real


def _re_sears_le_minus_one_over_k(k):
    k = max(k, 1e-300)
    return (_re_sears_le(k) - 1.0) / k


def _re_sears_le_over_k(k):
    return _re_sears_le(k) / k


def _psi_quad(s, split=1.0):
    """psi(s) for one s > 0 by the sine transform (QAWO on [0, split], QAWF beyond; about 2 ms).

    Kept for the interpolant on [1, 2] and as the tests' reference; below s ~ 1e-16 QUADPACK's
    Chebyshev moments break down, so :func:`kussner_function` never calls it there.
    """
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", integrate.IntegrationWarning)
        low = integrate.quad(_re_sears_le_minus_one_over_k, 0.0, split, weight="sin", wvar=s, limit=200)[0]
        high = integrate.quad(_re_sears_le_over_k, split, np.inf, weight="sin", wvar=s, limlst=200)[0]
    return 2.0 / np.pi * (special.sici(split * s)[0] + low + high)


def _hankel_coefficients(nu, n):
    """a_m(nu), m < n, of Hankel's expansions K_nu(p) ~ sqrt(pi / 2p) e^{-p} sum a_m p^-m and
    I_nu(p) ~ e^p / sqrt(2 pi p) sum (-1)^m a_m p^-m: a_m = prod_{j<=m} (4 nu^2 - (2j - 1)^2) / (8 j)."""
    a = np.ones(n)
    for m in range(1, n):
        a[m] = a[m - 1] * (4.0 * nu * nu - (2 * m - 1) ** 2) / (8.0 * m)
    return a


@functools.lru_cache(maxsize=1)
def _small_s_series(n=_SERIES_TERMS):
    """d_m with psi(s) = sqrt(s) sum_m d_m s^m for s < 2 (module docstring).

    In z = 1/p: sqrt(2 pi p) S_LE(p) = B(z) C(z) + E(z) with B = sum (-1)^m (a_m(0) - a_m(1)) z^m
    (e^{-p} (I0 - I1)), E = sum (-1)^m a_m(1) z^m (e^{-p} I1) and C = K1 / (K0 + K1) =
    A1(z) / (A0(z) + A1(z)), A_nu = sum a_m(nu) z^m; then p^(-m - 3/2) inverts to
    s^(m + 1/2) / Gamma(m + 3/2).
    """
    a0, a1 = _hankel_coefficients(0.0, n), _hankel_coefficients(1.0, n)
    sign = (-1.0) ** np.arange(n)
    denominator = a0 + a1
    C = np.empty(n)
    for m in range(n):                                   # power-series division A1 / (A0 + A1)
        C[m] = (a1[m] - np.dot(denominator[1:m + 1], C[m - 1::-1] if m else C[:0])) / denominator[0]
    c = np.convolve(sign * (a0 - a1), C)[:n] + sign * a1
    return c / special.gamma(np.arange(n) + 1.5) / np.sqrt(TWO_PI)


@functools.lru_cache(maxsize=1)
def _mid_interpolant():
    """Chebyshev coefficients of psi(s) / sqrt(s) on [1, 2] (s = 1.5 + x / 2), from :func:`_psi_quad`."""
    x = np.cos(np.pi * (np.arange(_MID_POINTS) + 0.5) / _MID_POINTS)
    s = 1.5 + 0.5 * x
    h = np.array([_psi_quad(v) for v in s]) / np.sqrt(s)
    return np.polynomial.chebyshev.chebfit(x, h, _MID_POINTS - 1)


@functools.lru_cache(maxsize=1)
def _branch_cut_rule():
    """Nodes x and weights w * g(x) of the branch-cut integral of psi (module docstring), s > 2.

    Geometric Gauss-Legendre panels (ratio 2, 10 points) from 1e-13 (the part below adds about
    1e-13) to 24 (e^{-2 x} < 1e-20 beyond). Scaled Bessel functions keep e^{+-x} apart.
    """
    t, w = np.polynomial.legendre.leggauss(10)
    edges = np.concatenate([[0.0], np.geomspace(1e-13, 24.0, 49)])
    half = 0.5 * np.diff(edges)
    x = ((edges[:-1] + half)[:, None] + half[:, None] * t[None, :]).ravel()
    weight = (half[:, None] * w[None, :]).ravel()
    i_sum = special.i0e(x) + special.i1e(x)                          # e^{-x} (I0 + I1)
    k_diff = special.k0e(x) - special.k1e(x)                         # e^{x} (K0 - K1)
    # e^{x} (I0 + I1) / (x^2 [(K0 - K1)^2 + pi^2 (I0 + I1)^2]), times e^{-x s} in the sum
    g = i_sum / (x * x * (k_diff ** 2 * np.exp(-4.0 * x) + np.pi ** 2 * i_sum ** 2))
    return x, weight * g


def _psi_branch_cut(s):
    """psi(s) for s > 2 (1-d array) by the branch-cut integral."""
    x, wg = _branch_cut_rule()
    out = np.empty(s.shape)
    step = max(1, _BLOCK // x.size)
    for i in range(0, s.size, step):
        out[i:i + step] = 1.0 - np.exp(-np.outer(s[i:i + step], x)) @ wg
    return out


def _psi(s):
    """psi at a 1-d float array of finite s (0 for s <= 0)."""
    out = np.zeros(s.shape)
    small = (s > 0.0) & (s <= SERIES_S)
    out[small] = np.sqrt(s[small]) * np.polynomial.polynomial.polyval(s[small], _small_s_series())
    mid = (s > SERIES_S) & (s <= 2.0)
    if np.any(mid):
        out[mid] = np.sqrt(s[mid]) * np.polynomial.chebyshev.chebval(2.0 * s[mid] - 3.0, _mid_interpolant())
    cut = (s > 2.0) & (s < ASYMPTOTIC_S)
    out[cut] = _psi_branch_cut(s[cut])
    far = s >= ASYMPTOTIC_S
    out[far] = kussner_asymptote(s[far])
    return out


def kussner_asymptote(s):
    """Kussner's function for large s: psi(s) = 1 - 1/s - (2 ln s + 2 ln 2 - 1/2) / s^2 + O(ln^2 s / s^3).

    From the small-p expansion of the gust response in the Laplace variable, S_LE(p) = e^{-p}
    [(I0 - I1) C(p) + I1] = 1 + p (L - 1) + p^2 (L^2 - 3L/2 + 3/4) + ..., L = ln(p/2) + gamma (C(p) =
    1 + pL + p^2 L^2, I0 - I1 = 1 - p/2 + p^2/4): 1 - psi is the inverse transform of (1 - S_LE(p))/p,
    and ln p, p ln p, p ln^2 p invert to -1/s, 1/s^2, 2 (1 - gamma - ln s)/s^2. The next term is
    about 6 ln^2 s / s^3 (7e-11 at s = 2e4, where :func:`kussner_function` switches to this form).

    Parameters
    ----------
    s : float or ndarray
        Semichords travelled, > 0 (meant for s of a few hundred and more).
    """
    s = np.asarray(s, dtype=float)
    inv = 1.0 / s                                   # no s**2: it overflows for s beyond 1e154
    return 1.0 - inv * (1.0 + (2.0 * np.log(s) + 2.0 * np.log(2.0) - 0.5) * inv)


def kussner_function(s):
    """Kussner's function psi(s): lift growth after a sharp-edged gust, thesis (4-1), Figure 15.

    Exact thin-airfoil value, the inverse sine transform of the Sears function
    referred to the leading edge, evaluated by the small-s series, a
    Chebyshev interpolant, the branch-cut integral or the large-s expansion
    (module docstring): psi(0) = 0, psi ~ sqrt(2 s) / pi for small s,
    psi -> 1 as s -> inf (psi(20) = 0.931). Accurate to about 1e-10;
    vectorized (about 10 us per value beyond s = 2, less below).

    Parameters
    ----------
    s : array_like
        Distance travelled since the gust front reached the leading edge, in
        semichords, s = U t / b. psi = 0 for s <= 0. At most ``MAX_POINTS``
        values.

    Returns
    -------
    ndarray or float
        psi(s), shape of ``s``.
    """
    s = real_array("s", s, allowed="finite (distance travelled in semichords, U t / b)")
    if s.size > MAX_POINTS:
        raise ValueError(f"s has {s.size} values; kussner_function evaluates at most MAX_POINTS = {MAX_POINTS} "
                         "per call (split the array)")
    values, inverse = np.unique(s.ravel(), return_inverse=True)
    flat = _psi(values)[inverse]
    return flat.reshape(s.shape) if s.ndim else float(flat[0])


def kussner_approximation(s, kind="sears-sparks"):
    """Exponential approximations of Kussner's function psi(s) = 1 - sum a_i exp(-b_i s).

    Parameters
    ----------
    s : array_like
        Semichords travelled, U t / b (psi = 0 for s < 0).
    kind : {"sears-sparks", "jones"}
        Sears and Sparks (1941), three terms (:data:`KUSSNER_SEARS_SPARKS`;
        within 0.015 of the exact value for s >= 0.5, but not zero at s = 0),
        or R. T. Jones's two terms (:data:`KUSSNER_JONES`, psi(0) = 0).

    Returns
    -------
    ndarray
    """
    choice("kind", kind, ("sears-sparks", "jones"))
    s = real_array("s", s)
    terms = KUSSNER_SEARS_SPARKS if kind == "sears-sparks" else KUSSNER_JONES
    psi = 1.0 - sum(a * np.exp(-b * np.maximum(s, 0.0)) for a, b in terms)
    return np.where(s < 0, 0.0, psi)


@dataclass(frozen=True, eq=False)
class StepGustResponse:
    """Airloads after a step in angle of attack (sharp-edged gust), thesis (4-1), Figure 15.

    Attributes
    ----------
    s : ndarray
        Semichords travelled, U t / b.
    psi : ndarray
        Kussner's function; the lift is 2 pi rho U^2 b alpha_0 psi(s).
    moment : ndarray
        Moment about the axis per 2 pi rho U^2 b^2 alpha_0, nose up:
        (a + 1/2) psi(s) (psi / 2 about midchord, (4-1)).
    quasi_steady_moment : float
        Its final (quasi-steady) value a + 1/2.
    axis : float
        Axis eta (fraction of chord aft of the leading edge).
    method : str
        "exact", "sears-sparks" or "jones".
    """

    s: np.ndarray
    psi: np.ndarray
    moment: np.ndarray
    quasi_steady_moment: float
    axis: float
    method: str

    def __post_init__(self):
        for name in ("s", "psi", "moment"):
            value = np.array(getattr(self, name))             # an own copy, read-only: results are not shared state
            value.setflags(write=False)
            object.__setattr__(self, name, value)

    @property
    def moment_error(self):
        """Quasi-steady minus unsteady moment, relative to the quasi-steady one: 1 - psi (Section 4.1)."""
        return 1.0 - self.psi

    def plot(self, ax=None, title=None):
        """psi(s), the moment over its quasi-steady value (thesis Figure 15): :func:`rotor_ss.plot.kussner_plot`.

        Returns
        -------
        control.ControlPlot
        """
        from ..plot import kussner_plot
        return kussner_plot(self, ax=ax, title=title)


def step_gust_response(s, axis=0.5, method="exact"):
    """Lift and moment after a step change in angle of attack, thesis (4-1), Figure 15.

    Parameters
    ----------
    s : array_like
        Semichords travelled, U t / b.
    axis : float
        Moment axis eta (fraction of chord aft of the leading edge); the
        thesis's (4-1) is about midchord, eta = 0.5.
    method : {"exact", "sears-sparks", "jones"}
        Kussner's function from :func:`kussner_function` or an approximation.

    Returns
    -------
    StepGustResponse
    """
    choice("method", method, ("exact", "sears-sparks", "jones"))
    eta = check_axis(axis)
    s = real_array("s", s, ndim=(0, 1))
    psi = np.asarray(kussner_function(s) if method == "exact" else kussner_approximation(s, method), dtype=float)
    arm = (2.0 * eta - 1.0) + 0.5                # gust lift acts at the quarter chord
    return StepGustResponse(s=s, psi=psi, moment=arm * psi, quasi_steady_moment=arm, axis=eta, method=method)


def quasi_steady_radius(engine_order, semichords=SEMICHORDS_PER_HALF_CYCLE):
    """Smallest radius over semichord R / b for quasi-steady engine-order forcing, thesis (4-2).

    A blade moves Omega R per unit time and a half-cycle of engine order n
    lasts pi / (n Omega), so R / b >= (20 / pi) n for 20 semichords of travel
    per half-cycle: 6.4 for n = 1 and 12.7 for n = 2 (Section 4.1).

    Parameters
    ----------
    engine_order : int or array_like of int
        n >= 0.
    semichords : float
        Semichords of travel required per half-cycle (thesis: 20).

    Returns
    -------
    float or ndarray
    """
    n = np.asarray(engine_order)
    if n.ndim == 0:
        n = integer("engine_order", engine_order, minimum=0)
    elif n.dtype.kind not in "iu" or np.any(n < 0):
        raise ValueError(f"engine_order must be integers >= 0; got {engine_order!r}")
    travel = real_array("semichords", semichords, minimum=0.0, strict=True, ndim=0)
    return float(travel) / np.pi * n


@dataclass(frozen=True)
class QuasiSteadyCheck:
    """Result of :func:`quasi_steady_check`: (4-2) for one engine order.

    Attributes
    ----------
    radius_over_semichord : float
        R / b of the reference section.
    engine_order : int
    minimum_radius_over_semichord : float
        (20 / pi) n.
    semichords_per_half_cycle : float
        pi R / (n b): semichords a blade travels per half-cycle (inf for n = 0).
    psi_at_half_cycle : float or None
        Kussner's function after that travel (None unless computed).
    valid : bool
        R / b >= (20 / pi) n.
    """

    radius_over_semichord: float
    engine_order: int
    minimum_radius_over_semichord: float
    semichords_per_half_cycle: float
    psi_at_half_cycle: float | None
    valid: bool


def quasi_steady_check(radius_over_semichord, engine_order, warn=True, with_psi=False):
    """Check the quasi-steady forcing assumption R / b >= 20 n / pi, thesis (4-2), Section 4.1.

    For NASA Test Rotor 12, R / b = 11 at the reference section (three-quarter
    span): the minimum is 6.4 for n = 1 (valid) and 12.7 for n = 2 (not valid).

    Parameters
    ----------
    radius_over_semichord : float
        R / b of the reference section, > 0.
    engine_order : int
        n >= 0.
    warn : bool
        Issue a :class:`~rotor_ss.QuasiSteadyWarning` when the criterion fails.
    with_psi : bool
        Also evaluate Kussner's function after the travel per half-cycle.

    Returns
    -------
    QuasiSteadyCheck
    """
    rb = float(real_array("radius_over_semichord", radius_over_semichord, minimum=0.0, strict=True, ndim=0,
                          allowed="finite and > 0 (radius of the reference section over the semichord)"))
    n = integer("engine_order", engine_order, minimum=0)
    minimum = quasi_steady_radius(n)
    travel = np.inf if n == 0 else np.pi * rb / n
    psi = None
    if with_psi:
        psi = 1.0 if n == 0 else float(kussner_function(travel))
    valid = rb >= minimum
    if warn and not valid:
        warnings.warn(f"engine order {n} at R/b = {rb:g}: a blade travels only {travel:.3g} semichords per "
                      f"half-cycle (< {SEMICHORDS_PER_HALF_CYCLE:g}), R/b must be >= 20 n / pi = {minimum:.3g} "
                      "for quasi-steady forcing (thesis (4-2)); the unsteady gust response (Kussner, Sears) is "
                      "not modelled", QuasiSteadyWarning, stacklevel=2)
    return QuasiSteadyCheck(radius_over_semichord=rb, engine_order=n, minimum_radius_over_semichord=minimum,
                            semichords_per_half_cycle=travel, psi_at_half_cycle=psi, valid=valid)
