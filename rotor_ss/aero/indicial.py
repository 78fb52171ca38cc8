"""Indicial responses: the loads after a sharp-edged gust (Kussner) or a step of incidence (Wagner).

Both are step responses of an aerodynamic model, computed from its frequency
response by a numerical inverse Fourier transform (docs/theory.md (I4)-(I6)).
Lengths are in semichords b, s = U t / b is the distance travelled, loads per
2 pi rho U b w0 (= 2 pi rho U^2 b alpha0 for w0 = U alpha0), lift up, moment
nose up about the axis eta.

*Gust (Kussner).* At s = 0 the front of a sharp-edged transverse gust reaches
the leading edge of every blade; behind the front the upwash on blade j is
w0 e^{i j beta}. Its frequency response is the gust coefficients referred to
the leading edge, F(k) = [G_L, G_M](k, beta) e^{-ik}. The isolated airfoil's
lift is Kussner's function psi(s) (thesis (4-1), Figure 15), acting at the
quarter chord.

*Incidence (Wagner).* At s = 0 the incidence of blade j changes by
alpha0 e^{i j beta} at once over the whole chord (the upwash U alpha0
e^{i j beta} everywhere, as a sudden plunge velocity h' = -U alpha0): the
frequency response is F(k) = -[A_A, A_C](k, beta) / (i k), and F(0) =
[A_B, A_D](0, beta) (the uniform upwash is the pitch's right-hand side at
k = 0). The loads are m delta(s) + phi(s): an impulse ``impulse`` = m in the
nondimensional time s (the non-circulatory, apparent-mass part: the limit of
F(k) / (i k) as k -> inf, 1/2 for the isolated airfoil's lift, -1/2 for its
moment about the leading edge) returned apart, and the rest phi(s), bounded,
which for the isolated airfoil is Wagner's function (phi(0+) = 1/2,
phi(inf) = 1), acting at the quarter chord.

*Interblade phase.* Blade j's forcing e^{i j beta} is complex unless beta is
0 or pi. Each real pattern is a real causal system: cos(j beta) has the
frequency response (F(k, beta) + F(k, -beta)) / 2 and sin(j beta) the response
(F(k, beta) - F(k, -beta)) / (2 i) (the response at negative frequency is
conj F(|k|, -beta), the reality of blade j's forcing). What is returned is the
response of blade 0 to the complex pattern, r = r_cos + i r_sin: complex for
beta not 0 or pi; r(beta) and r(-beta) = conj-pattern combine to the real
response r_cos of the pattern cos(j beta).

*Numerics.* The isolated airfoil's exact response (:func:`kussner_function`,
:func:`wagner_function`) is taken out; the rest of F, per real pattern, is
transformed by the sine transform r(s) = (2/pi) int_0^inf Re F(k) sin(k s) / k dk,
F sampled at Gauss-Legendre points of panels (geometric from k = 1e-3 to 1,
width 2 up to ``k_max``), interpolated per panel onto a grid fine enough for
sin(k s), and beyond ``k_max`` an asymptotic tail fitted to the samples on
[k_max/2, k_max] (gust: (ik)^(-1/2), (ik)^-1, (ik)^(-3/2), each also times
e^{-2ik}, the gust front leaving the trailing edge at s = 2; incidence:
i k (the impulse), 1, (ik)^-1, (ik)^-2) and integrated exactly (Fresnel and
exponential integrals). The estimated error is the larger of the changes
from (a) the cosine transform of Im F (equal to the sine transform for a
causal response) and (b) ``k_max`` cut to 65 %; a result whose estimate
exceeds ``tol`` warns (:class:`~rotor_ss.ConvergenceWarning`). Measured: the
isolated airfoil's psi and phi from their frequency responses to 6e-8 and
1e-8 at k_max = 30 (estimate 3e-6); cascades change by 1e-7 to 1e-5 from
k_max = 30 to 60 (estimates 3e-6 to 3e-5). A model with mach > 0 is refused
(its singular times differ from 0 and 2: the tail would not fit).

Nothing here imports matplotlib.
"""

from __future__ import annotations

import functools
import math
import warnings
from dataclasses import dataclass

import numpy as np
from scipy import special

from .._validate import choice, real_array
from .._warnings import ConvergenceWarning
from .base import check_axis, require_gust_model
from .kussner import kussner_function, sears
from .theodorsen import theodorsen

__all__ = ["wagner_function", "wagner_approximation", "WAGNER_JONES", "IndicialResponse",
           "indicial_gust_response", "indicial_incidence_response"]

#: R. T. Jones's approximation of Wagner's function, phi(s) ~ 1 - sum a_i exp(-b_i s): (a_i, b_i).
WAGNER_JONES = ((0.165, 0.0455), (0.335, 0.3))
#: From this s on, :func:`wagner_function` is 1 - 1/s (the next term is O(ln s / s^2), 4e-15 there).
WAGNER_ASYMPTOTIC_S = 1e8

_NODES = 12             # Gauss-Legendre samples of F per panel
_FINE = 16              # Gauss-Legendre points per sub-interval of the fine rule for sin(k s), cos(k s)
_PANEL = 2.0            # panel width above k = 1 (F turns as e^{-2ik} there: 2 radians per half-width)
_FIRST = 1e-3           # first panel [0, 1e-3], then geometric (ratio 2) up to 1
_MAX_K = 200.0
_MAX_S = 2000.0
_MAX_WORK = 5e7         # fine quadrature points times values of s
_BLOCK = 2 ** 20


# ------------------------------------------------------------------------------------------- Wagner
@functools.lru_cache(maxsize=1)
def _wagner_rule():
    """Nodes x and weights w g(x) of phi(s) = 1 - int_0^inf e^{-x s} g(x) dx, g = 1 / (x^2 [(K0 - K1)^2 +
    pi^2 (I0 + I1)^2]); geometric Gauss-Legendre panels (ratio 2, 10 points) from 1e-13 to 30."""
    t, w = np.polynomial.legendre.leggauss(10)
    edges = np.concatenate([[0.0], np.geomspace(1e-13, 30.0, 50)])
    half = 0.5 * np.diff(edges)
    x = ((edges[:-1] + half)[:, None] + half[:, None] * t[None, :]).ravel()
    weight = (half[:, None] * w[None, :]).ravel()
    i_sum = special.i0e(x) + special.i1e(x)                     # e^{-x} (I0 + I1)
    k_diff = special.k0e(x) - special.k1e(x)                    # e^{x} (K0 - K1)
    g = np.exp(-2.0 * x) / (x * x * (k_diff ** 2 * np.exp(-4.0 * x) + np.pi ** 2 * i_sum ** 2))
    return x, weight * g


def wagner_function(s):
    """Wagner's function phi(s): circulatory lift growth after a step of incidence, from Theodorsen's C.

    phi is the inverse Laplace transform of C(p) / p, C(p) = K1(p) / (K0(p) + K1(p))
    (Theodorsen's function, thesis notation list), equivalently
    phi(s) = (2 / pi) int_0^inf Re C(k) sin(k s) / k dk. Closing the Bromwich
    contour around the cut of C along the negative real axis gives the
    non-oscillatory form (docs/theory.md (I2))

        phi(s) = 1 - int_0^inf e^{-x s} dx / (x^2 [(K0(x) - K1(x))^2 + pi^2 (I0(x) + I1(x))^2]),

    evaluated by Gauss-Legendre on geometric panels (about 1e-13), and 1 - 1/s
    from s = 1e8 on. phi(0) = 1/2 (the value at 0+: the circulatory lift
    starts at half its final value), phi -> 1, 1 - phi ~ 1/s; phi = 0 for
    s < 0. The lift after a step alpha0 is 2 pi rho U^2 b alpha0 [phi(s) +
    delta(s) / 2] at the quarter chord and the impulse at midchord.

    Parameters
    ----------
    s : array_like
        Semichords travelled since the step, U t / b.

    Returns
    -------
    ndarray or float
    """
    s = real_array("s", s, allowed="finite (distance travelled in semichords, U t / b)")
    if s.size > 10 ** 7:
        raise ValueError(f"s has {s.size} values; wagner_function evaluates at most 10**7 per call")
    values, inverse = np.unique(s.ravel(), return_inverse=True)
    out = np.zeros(values.shape)
    out[values == 0.0] = 0.5
    mid = (values > 0.0) & (values < WAGNER_ASYMPTOTIC_S)
    x, wg = _wagner_rule()
    v = values[mid]
    res = np.empty(v.shape)
    step = max(1, _BLOCK // x.size)
    for i in range(0, v.size, step):
        res[i:i + step] = 1.0 - np.exp(-np.outer(v[i:i + step], x)) @ wg
    out[mid] = res
    far = values >= WAGNER_ASYMPTOTIC_S
    out[far] = 1.0 - 1.0 / values[far]
    flat = out[inverse]
    return flat.reshape(s.shape) if s.ndim else float(flat[0])


def wagner_approximation(s, kind="jones"):
    """R. T. Jones's approximation of Wagner's function, 1 - 0.165 e^{-0.0455 s} - 0.335 e^{-0.3 s}.

    Its Laplace transform is the two-lag rational C(p) of ``rotor_ss.JONES_THEODORSEN``; it starts at
    phi(0) = 1/2 and lies within 0.01 of :func:`wagner_function` for s >= 0 (9.6e-3 measured) (``tests/test_gust.py``).

    Parameters
    ----------
    s : array_like
        Semichords travelled, U t / b (phi = 0 for s < 0).
    kind : {"jones"}
    """
    choice("kind", kind, ("jones",))
    s = real_array("s", s)
    phi = 1.0 - sum(a * np.exp(-b * np.maximum(s, 0.0)) for a, b in WAGNER_JONES)
    return np.where(s < 0, 0.0, phi)


# ------------------------------------------------------------------------------------------ results
@dataclass(frozen=True, eq=False)
class IndicialResponse:
    """Loads of blade 0 after a sharp-edged gust or a step of incidence (module docstring).

    Attributes
    ----------
    s : ndarray
        Semichords travelled, U t / b (the values asked for).
    lift, moment : ndarray
        Lift and moment about ``axis`` per 2 pi rho U b w0 (gust) or 2 pi rho U^2 b alpha0
        (incidence), shape of ``s``; complex for beta not 0 or pi (the response to the pattern
        e^{i j beta}), else real. 0 for s < 0; at s = 0 the value at 0+.
    impulse : ndarray, shape (2,)
        Coefficients m of m delta(s) in lift and moment (incidence: the apparent-mass impulse, 1/2 and
        -1/2 + eta for the isolated airfoil; gust: zero).
    final : ndarray, shape (2,)
        The values for s -> infinity: F(0), the steady (k -> 0+) loads [A_B, A_D](0, beta) about the axis
        (the same for the gust: a frozen gust is an incidence change).
    error : ndarray
        Estimated absolute error of lift and moment at each s (module docstring).
    kind : str
        "gust" or "incidence".
    beta, axis : float
        Interblade phase angle (radians) and moment axis eta.
    k_max : float
        Highest reduced frequency sampled.
    n_k : int
        Number of reduced frequencies at which the model was evaluated (per phase angle).
    model : str
        repr of the aerodynamic model.
    """

    s: np.ndarray
    lift: np.ndarray
    moment: np.ndarray
    impulse: np.ndarray
    final: np.ndarray
    error: np.ndarray
    kind: str
    beta: float
    axis: float
    k_max: float
    n_k: int
    model: str

    def __post_init__(self):
        for name in ("s", "lift", "moment", "impulse", "final", "error"):
            value = np.array(getattr(self, name))             # an own copy, read-only: results are not shared state
            value.setflags(write=False)
            object.__setattr__(self, name, value)

    @property
    def max_error(self):
        """Largest estimated error over s, lift and moment."""
        return float(np.max(self.error)) if self.error.size else 0.0

    def plot(self, ax=None, title=None):
        """Lift and moment against s (:func:`rotor_ss.plot.indicial_plot`, lazily imported)."""
        from .. import plot
        if not hasattr(plot, "indicial_plot"):
            raise NotImplementedError("rotor_ss.plot.indicial_plot is not there yet; plot .s against .lift, "
                                      ".moment")
        return plot.indicial_plot(self, ax=ax, title=title)


# ------------------------------------------------------------------------------------------ public
def indicial_gust_response(aero, s, beta=0.0, axis=0.0, k_max=30.0, tol=1e-3):
    """Loads after a sharp-edged gust: the cascade Kussner function (thesis Figure 15 for the isolated airfoil).

    At s = 0 the gust front reaches every blade's leading edge, blade j's upwash behind it being
    w0 e^{i j beta} (module docstring); the loads of blade 0 are l = 2 pi rho U b w0 psi_L(s),
    m / b = 2 pi rho U b w0 psi_M(s), from ``aero.gust_coefficients`` by a numerical inverse Fourier
    transform. For the isolated airfoil psi_L is :func:`kussner_function`; psi -> G(0, beta) = A_B(0, beta)
    as s -> inf.

    Parameters
    ----------
    aero : aerodynamic model with ``gust_coefficients`` (``WhiteheadCascade``, ``TabulatedAero`` with a G
        table covering [0, k_max], ...)
    s : array_like, 1-d
        Semichords travelled, |s| <= 2000.
    beta : float
        Interblade phase angle of the gust pattern, radians.
    axis : float
        Moment axis eta (fraction of chord aft of the leading edge).
    k_max : float
        Highest reduced frequency sampled (4 .. 200); the model is evaluated at about 6 k_max + 130
        frequencies per phase angle.
    tol : float
        Estimated error above which a :class:`~rotor_ss.ConvergenceWarning` is issued.

    Returns
    -------
    IndicialResponse
    """
    require_gust_model(aero)
    return _indicial(aero, "gust", s, beta, axis, k_max, tol)


def indicial_incidence_response(aero, s, beta=0.0, axis=0.0, k_max=30.0, tol=1e-3):
    """Loads after a step of incidence: the cascade Wagner function (impulse apart).

    At s = 0 the incidence of blade j changes by alpha0 e^{i j beta} over the whole chord at once
    (module docstring); the loads of blade 0 are 2 pi rho U^2 b alpha0 [impulse delta(s) + phi(s)] (lift,
    moment about the axis), from ``aero.coefficients`` (F = -[A_A, A_C] / (i k)) by a numerical inverse
    Fourier transform. For the isolated airfoil the lift's phi is :func:`wagner_function` and the impulse
    1/2; phi -> [A_B, A_D](0, beta) as s -> inf. A_A / (ik) magnifies an error of A_A near k = 0 by 1/k:
    tabulated data must hold A_A to O(k) there (a cubic table at spacing 0.025 was 1e-2 off at late times,
    and its error estimate said so).

    Parameters
    ----------
    aero : aerodynamic model with ``coefficients`` valid on [0, k_max]
    s, beta, axis, k_max, tol
        As :func:`indicial_gust_response`.

    Returns
    -------
    IndicialResponse
    """
    if isinstance(aero, type) or not callable(getattr(aero, "coefficients", None)):
        raise TypeError(f"aero must be an aerodynamic model with coefficients(k, beta, axis); got {aero!r}")
    return _indicial(aero, "incidence", s, beta, axis, k_max, tol)


# ---------------------------------------------------------------------------------------- machinery
def _indicial(aero, kind, s, beta, axis, k_max, tol):
    mach = getattr(aero, "mach", 0.0)
    if isinstance(mach, (int, float)) and mach > 0.0:
        raise ValueError(f"aero = {aero!r}: indicial responses are computed for incompressible models (mach = 0; "
                         f"got mach = {mach:g}): the transform's tail has the incompressible singular times s = 0 "
                         "and 2, and a compressible row has others (sound crossing the chord, acoustic resonances)")
    s = real_array("s", s, ndim=(0, 1), minimum=-_MAX_S, maximum=_MAX_S,
                   allowed=f"finite semichords travelled, |s| <= {_MAX_S:g}")
    s1 = np.atleast_1d(s)
    beta = float(real_array("beta", beta, ndim=0, allowed="a finite interblade phase angle in radians"))
    eta = check_axis(axis)
    k_max = float(real_array("k_max", k_max, ndim=0, minimum=4.0, maximum=_MAX_K,
                             allowed=f"a reduced frequency between 4 and {_MAX_K:g}"))
    tol = float(real_array("tol", tol, ndim=0, minimum=0.0, strict=True, allowed="> 0 (absolute error)"))
    k_nodes, panels = _panels(k_max)
    s_pos = s1[s1 > 0.0]
    work = _fine_size(panels, s_pos.max() if s_pos.size else 0.0) * max(1, s_pos.size)
    if work > _MAX_WORK:
        raise ValueError(f"s: {s_pos.size} values up to s = {s_pos.max():g} with k_max = {k_max:g} would need "
                         f"about {work:.2g} quadrature terms (more than {_MAX_WORK:.2g}); ask for fewer values "
                         "of s or a smaller k_max")
    real_pattern = math.isclose(math.cos(beta) ** 2, 1.0, rel_tol=0.0, abs_tol=1e-26)
    F_plus, F_minus = _frequency_response(aero, kind, k_nodes, beta, real_pattern)
    F_iso = _isolated_response(kind, k_nodes)
    # the real patterns cos(j beta) and sin(j beta); the isolated airfoil's exact response taken out of the first
    patterns = [0.5 * (F_plus + F_minus) - F_iso] + ([] if real_pattern else [(F_plus - F_minus) / 2j])
    results = [_transform(H, k_nodes, panels, s_pos, kind) for H in patterns]

    out = np.zeros((2, s1.size), dtype=float if real_pattern else complex)
    impulse = np.zeros(2, dtype=out.dtype)
    error = np.zeros((2, s1.size))
    at_zero = s1 == 0.0
    for n, (r, r0, m, err) in enumerate(results):
        unit = 1.0 if n == 0 else 1j
        out[:, s1 > 0.0] += unit * r
        out[:, at_zero] += unit * r0[:, None]
        impulse += unit * m
        error[:, s1 > 0.0] += err
    # the isolated airfoil's exact response (lift at the quarter chord, impulse at midchord)
    arm = np.array([1.0, -0.5])
    if kind == "gust":
        iso = kussner_function(s_pos)
        iso0 = 0.0
    else:
        iso = wagner_function(s_pos)
        iso0 = 0.5
        impulse += 0.5 * np.array([1.0, -1.0])
    out[:, s1 > 0.0] += arm[:, None] * iso[None, :]
    out[:, at_zero] += arm[:, None] * iso0
    final = F_plus[0]                       # the pattern's response to a frozen (k = 0) step
    # about the axis: m_eta = m_LE + 2 eta l
    out[1] += 2.0 * eta * out[0]
    impulse[1] += 2.0 * eta * impulse[0]
    final = np.array([final[0], final[1] + 2.0 * eta * final[0]])
    error[1] += 2.0 * abs(eta) * error[0]
    result = IndicialResponse(
        s=s, lift=out[0].reshape(s.shape), moment=out[1].reshape(s.shape), impulse=impulse,
        final=final if not real_pattern else final.real, error=error.reshape((2,) + s.shape).max(axis=0),
        kind=kind, beta=beta, axis=eta, k_max=float(panels[-1][1]), n_k=k_nodes.size + 1, model=repr(aero))
    if result.max_error > tol:
        warnings.warn(f"{kind} indicial response of {aero!r} at beta = {beta:g}: estimated error "
                      f"{result.max_error:.2g} above tol = {tol:g} (raise k_max = {k_max:g}, or tol)",
                      ConvergenceWarning, stacklevel=3)
    return result


def _frequency_response(aero, kind, k, beta, real_pattern):
    """[lift, moment about the LE] per unit step at k = 0 and the nodes, for +beta and -beta: (n + 1, 2) each.

    gust: G e^{-ik} (the front at the leading edge); incidence: -[A_A, A_C] / (ik), [A_B, A_D] at k = 0.
    """
    kk = np.concatenate([[0.0], k])
    if real_pattern:
        kb, bb = kk, np.full(kk.shape, beta)
    else:
        kb, bb = np.concatenate([kk, kk]), np.concatenate([np.full(kk.shape, beta), np.full(kk.shape, -beta)])
    if kind == "gust":
        F = np.asarray(aero.gust_coefficients(kb, bb, axis=0.0)) * np.exp(-1j * kb)[:, None]
    else:
        A = np.asarray(aero.coefficients(kb, bb, axis=0.0))
        F = np.empty((kb.size, 2), dtype=complex)
        pos = kb > 0.0
        F[pos] = -A[pos, :, 0] / (1j * kb[pos, None])
        F[~pos] = A[~pos, :, 1]
    if not np.all(np.isfinite(F)):
        raise ValueError(f"{aero!r} returned non-finite coefficients for k in [0, {k.max():g}]")
    n = kk.size
    return F[:n], (F[:n] if real_pattern else F[n:])


def _isolated_response(kind, k):
    """The isolated airfoil's F at k = 0 and the nodes, [lift, moment about the LE]: gust S e^{-ik} [1, -1/2]
    (Sears, at the quarter chord); incidence -[A_A, A_C] / (ik) of (2-48) = [C + ik/2, -C/2 - ik/2] (the
    circulatory lift at the quarter chord, the apparent-mass impulse at midchord)."""
    kk = np.concatenate([[0.0], k])
    if kind == "gust":
        return (sears(kk) * np.exp(-1j * kk))[:, None] * np.array([1.0, -0.5])[None, :]
    C = np.asarray(theodorsen(kk))
    return np.stack([C + 0.5j * kk, -0.5 * C - 0.5j * kk], axis=1)


@functools.lru_cache(maxsize=8)
def _panels(k_max):
    """Gauss-Legendre nodes of the panels on [0, k_max] and the panels (lo, hi)."""
    edges = [0.0] + list(_FIRST * 2.0 ** np.arange(11))                    # 0, 1e-3, ..., 1.024
    n_wide = max(1, math.ceil((k_max - edges[-1]) / _PANEL))
    edges += list(np.linspace(edges[-1], k_max, n_wide + 1)[1:])           # widths <= _PANEL, ending at k_max
    t, _ = np.polynomial.legendre.leggauss(_NODES)
    lo, hi = np.array(edges[:-1]), np.array(edges[1:])
    nodes = (0.5 * (lo + hi))[:, None] + (0.5 * (hi - lo))[:, None] * t[None, :]
    return nodes.ravel(), tuple(zip(lo, hi))


def _fine_count(width, s_max):
    """Sub-intervals (of _FINE Gauss points each) per panel for the product with sin(k s) up to s_max:
    about six points per oscillation."""
    return max(1, int(math.ceil(width * s_max * 3.0 / (np.pi * _FINE))))


def _fine_size(panels, s_max):
    return _FINE * sum(_fine_count(hi - lo, s_max) for lo, hi in panels)


@functools.lru_cache(maxsize=64)
def _interpolation(n_sub):
    """Lagrange interpolation from the _NODES Gauss-Legendre points of [-1, 1] to the composite Gauss-Legendre
    rule of ``n_sub`` equal sub-intervals (_FINE points each): (matrix, points, weights)."""
    t, _ = np.polynomial.legendre.leggauss(_NODES)
    g, gw = np.polynomial.legendre.leggauss(_FINE)
    edges = np.linspace(-1.0, 1.0, n_sub + 1)
    half = 0.5 * np.diff(edges)
    x = ((edges[:-1] + half)[:, None] + half[:, None] * g[None, :]).ravel()
    w = (half[:, None] * gw[None, :]).ravel()
    diff = t[:, None] - t[None, :]
    np.fill_diagonal(diff, 1.0)
    bary = 1.0 / diff.prod(axis=1)                                      # barycentric weights
    c = bary[None, :] / (x[:, None] - t[None, :])
    return c / c.sum(axis=1, keepdims=True), x, w


def _tail_basis(kind):
    """(nu, tau) of the tail functions (ik)^(-nu) e^{-i tau k}; nu = -1 is the impulse i k."""
    if kind == "gust":
        return [(nu, tau) for tau in (0.0, 2.0) for nu in (0.5, 1.0, 1.5)]
    return [(-1.0, 0.0), (0.0, 0.0), (1.0, 0.0), (2.0, 0.0)]


def _transform(H, k_nodes, panels, s, kind, cut=0.65):
    """Step response of one real pattern: (r (2, n_s), r(0+) (2,), impulse (2,), error (2, n_s)).

    H : (1 + n_nodes, 2) complex, the frequency response at k = 0 and the nodes (a real causal system).
    The sine transform with the full k range is the answer; the error is the larger change from the cosine
    transform and from the range cut to ``cut`` k_max.
    """
    r_sin, r0, m = _transform_range(H, k_nodes, panels, s, kind, len(panels), "sin")
    r_cos = _transform_range(H, k_nodes, panels, s, kind, len(panels), "cos")[0]
    n_cut = next(i for i, (lo, hi) in enumerate(panels) if hi >= cut * panels[-1][1]) + 1
    r_short = _transform_range(H, k_nodes, panels, s, kind, n_cut, "sin")[0]
    return r_sin, r0, m, np.maximum(np.abs(r_sin - r_cos), np.abs(r_sin - r_short))


def _transform_range(H, k_nodes, panels, s, kind, n_panels, form):
    """One transform with the first ``n_panels`` panels and the tail fitted on the upper half of their range."""
    H0 = H[0].real                                                      # F(0) of a real system is real
    Hk = H[1:1 + n_panels * _NODES]
    k = k_nodes[:n_panels * _NODES]
    K = panels[n_panels - 1][1]
    basis = _tail_basis(kind)
    # tail: real coefficients (a real system's F(p) has real expansion coefficients in p = ik)
    fit = k >= 0.5 * K
    B = np.stack([(1j * k[fit]) ** (-nu) * np.exp(-1j * tau * k[fit]) for nu, tau in basis], axis=1)
    lhs = np.concatenate([B.real, B.imag])
    coef = np.linalg.lstsq(lhs, np.concatenate([Hk[fit].real, Hk[fit].imag]), rcond=None)[0]   # (n_basis, 2)
    impulse = np.zeros(2)
    jump = np.zeros(2)
    if kind == "incidence":
        impulse = coef[0]
        Hk = Hk - 1j * k[:, None] * impulse[None, :]
        jump = coef[1]                                                  # r(0+) = F_reg(infinity)
    # the range [0, K]: u = (Re H - H(0)) / k (sin) or Im H / k (cos), interpolated per panel to a fine grid
    g = (Hk.real - H0[None, :]) if form == "sin" else Hk.imag
    u = g / k[:, None]
    s_max = s.max() if s.size else 0.0
    kf, wf, uf = [], [], []
    for p, (lo, hi) in enumerate(panels[:n_panels]):
        interp, x, w = _interpolation(_fine_count(hi - lo, s_max))
        half = 0.5 * (hi - lo)
        kf.append(0.5 * (lo + hi) + half * x)
        wf.append(half * w)
        uf.append(interp @ u[p * _NODES:(p + 1) * _NODES])
    kf, wf, uf = np.concatenate(kf), np.concatenate(wf), np.concatenate(uf)
    trig = np.sin if form == "sin" else np.cos
    body = np.empty((2, s.size))
    step = max(1, _BLOCK // kf.size)
    for i in range(0, s.size, step):
        body[:, i:i + step] = (uf * wf[:, None]).T @ trig(np.outer(kf, s[i:i + step]))
    tail = np.zeros((2, s.size))
    for j, (nu, tau) in enumerate(basis):
        if nu < 0:
            continue                                                    # the impulse: delta(s), apart
        tail += coef[j][:, None] * _tail_integral(nu, tau, K, s, form)[None, :]
    if form == "sin":
        r = (2.0 / np.pi) * (H0[:, None] * special.sici(K * s)[0][None, :] + body + tail)
    else:
        r = H0[:, None] + (2.0 / np.pi) * (body + tail)
    return r, jump, impulse


def _tail_integral(nu, tau, K, s, form):
    """int_K^inf Re[b] sin(ks)/k dk (form "sin") or int_K^inf Im[b] cos(ks)/k dk ("cos"), b = (ik)^-nu e^{-i tau k}.

    With sin(ks) = (e^{iks} - e^{-iks}) / 2i these are J(nu + 1, +-s - tau), J(a, w) = int_K^inf k^-a e^{iwk} dk:
    Fresnel integrals (a = 3/2, 5/2) or the exponential integral E1 (a = 2, 3) and integration by parts.
    """
    if nu == 0.0:                                                       # the constant: Re 1 = 1, Im 1 = 0
        return (0.5 * np.pi - special.sici(K * s)[0]) if form == "sin" else np.zeros(s.shape)
    a = nu + 1.0
    jp, jm = _J(a, s - tau, K), _J(a, -s - tau, K)
    phase = 1j ** (-nu)
    if form == "sin":
        return (phase * (jp - jm) / 2j).real
    return (phase * (jp + jm) / 2.0).imag


def _J(a, w, K):
    """J(a, w) = int_K^inf k^-a e^{i w k} dk for a in {3/2, 5/2, 2, 3} and real w (array)."""
    w = np.asarray(w, dtype=float)
    out = np.empty(w.shape, dtype=complex)
    zero = w == 0.0
    out[zero] = K ** (1.0 - a) / (a - 1.0)
    wn = w[~zero]
    e = np.exp(1j * wn * K)
    if a in (1.5, 2.5):
        z = np.sqrt(2.0 * np.abs(wn) * K / np.pi)
        fs, fc = special.fresnel(z)
        j = np.sqrt(2.0 * np.pi / np.abs(wn)) * ((0.5 - fc) + 1j * np.sign(wn) * (0.5 - fs))    # a = 1/2
        b = 0.5
    else:
        j = special.exp1(-1j * wn * K)                                                          # a = 1
        b = 1.0
    while b < a:                                     # J(b + 1) = K^-b e^{iwK} / b + (i w / b) J(b)
        j = K ** (-b) * e / b + (1j * wn / b) * j
        b += 1.0
    out[~zero] = j
    return out
