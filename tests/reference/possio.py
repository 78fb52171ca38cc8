r"""The isolated blade's kernel: upwash per unit concentrated lift, compressible (Possio) and incompressible.

Nondimensional variables: lengths in semichords b, velocities in U, time in b/U, pressure in
rho U^2; harmonic time factor exp(i k t), k = omega b / U; Mach number M, bm = sqrt(1 - M^2).

Derivation
----------
Linearized inviscid flow past a flat plate on y = 0. A concentrated lift L at the origin (force -L
in y on the fluid) makes the pressure solve

    (R1)  M^2 (i k + d/dx)^2 p - (p_xx + p_yy) = L d/dy [delta(x) delta(y)],

so that the jump p(x, 0-) - p(x, 0+) is the lift density. The Prandtl-Glauert-Lorentz substitution
p = exp(i mu x) P(X, Y), X = x / bm, Y = y, mu = k M^2 / bm^2 turns (R1) into the Helmholtz equation

    (R2)  P_XX + P_YY + K^2 P = -(L / bm) d/dY [delta(X) delta(Y)],   K = k M / bm,

whose causal (outgoing for exp(+i k t), k -> k - i0) solution is P = (L / bm) dG/dY with
G = -(i/4) H0^(2)(K R), R = sqrt(X^2 + Y^2). The y-momentum equation (i k + d/dx) v = -p_y,
integrated from undisturbed flow far upstream, gives the upwash on the chord line

    (R3)  v(x) = -exp(-i k x) fp int_{-inf}^{x} exp(i k u) p_y(u, 0) du,

the finite part (fp) taken where the path crosses the load; the wake is contained in (R3). On
y = 0, p_y = L exp(i mu u) h(u) with

    (R4)  h(u) = (i K / 4) H1^(2)(K |u| / bm) / |u|,

so the kernel (upwash at x per unit lift at xi, r = x - xi) is

    (R5)  K_iso(r) = -exp(-i k r) F(r),   F(r) = fp int_{-inf}^{r} exp(i nu u) h(u) du,   nu = k / bm^2.

Its pieces
----------
With H1^(2) = J1 - i Y1 and Y1(z) = -2/(pi z) + (2/pi) ln(z/2) J1(z) + Y1reg(z) (Y1reg odd, entire),

    (R6)  h(u) = -bm / (2 pi u^2) + P(u) ln(K |u| / (2 bm)) + Q(u),
          P = (K / 2 pi)(K / bm) J1(z)/z,   Q = (i K / 4)(K / bm) [J1(z)/z - i Y1reg(z)/z],   z = K|u|/bm,

P and Q even entire functions. The first term is integrated in closed form,

    (R7)  F_s(r) = -(bm / 2 pi) [ -exp(i nu r) / r + i nu (i pi H(r) - E1(-i nu r)) ],

(H the unit step, E1 the exponential integral; fp int_{-inf}^{inf} exp(i nu u) / u^2 du = -pi nu).
Expanding exp(i nu u) (R7) shows the singular part -bm / (2 pi r) + (i k / (2 pi bm)) ln|r| of the
kernel. The rest, F - F_s = int_{-inf}^{r} exp(i nu u) (h + bm / (2 pi u^2)) du, is computed as

* far upstream, u < -a: by rotating the path to u = -a + i T, T > 0, where both exp(i nu u) and
  H1^(2)(-K u / bm) decay like exp(-(nu + K / bm) T):

      (R8)  int_{-inf}^{-a} exp(i nu u) h(u) du = -i int_0^inf exp(i nu u) h(u) |_{u = -a + i T} dT

  (composite Gauss-Legendre on geometrically growing panels), minus F_s(-a);
* on [-a, r], |u| > delta: Chebyshev panels of the smooth integrand (:mod:`.quadrature`);
* on |u| < delta: exp(i nu u) P(u) ln|u| by its Taylor series integrated term by term,
  int_0^r u^n ln|u| du = r^(n+1) [ln|r| / (n+1) - 1 / (n+1)^2], and the smooth remainder by Chebyshev
  panels.

At M = 0 (K = 0) the kernel is exactly (R7) with bm = 1, the incompressible kernel
(1 / 2 pi) [-1/r - i k exp(-i k r) (E1(-i k r) - i pi H(r))]; at k = 0 it is -bm / (2 pi r), the
Prandtl-Glauert kernel.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import special

from .quadrature import panels, running_integral

__all__ = ["bessel_series", "flow_constants", "own_kernel", "upstream_integral"]

TWO_PI = 2.0 * np.pi
_SERIES_TERMS = 40
_GL_NODES, _GL_WEIGHTS = np.polynomial.legendre.leggauss(20)


def flow_constants(k, mach):
    """bm = sqrt(1 - M^2), mu = k M^2 / bm^2, K = k M / bm, nu = k / bm^2 of (R2), (R5)."""
    bm = math.sqrt(1.0 - mach * mach)
    return bm, k * mach * mach / bm ** 2, k * mach / bm, k / bm ** 2


def _f_singular(r, k, mach):
    """F_s(r) of (R7), the closed-form integral of the dipole part -bm / (2 pi u^2)."""
    bm, _, _, nu = flow_constants(k, mach)
    r = np.asarray(r, dtype=float)
    if nu == 0.0:
        return (bm / TWO_PI) / r + 0j
    step = (r > 0).astype(float)
    return -(bm / TWO_PI) * (-np.exp(1j * nu * r) / r + 1j * nu * (1j * np.pi * step - special.exp1(-1j * nu * r)))


def _h(u, k, mach):
    """h(u) of (R4) for real u != 0."""
    bm, _, K, _ = flow_constants(k, mach)
    au = np.abs(u)
    return 0.25j * K * special.hankel2(1, K * au / bm) / au


def upstream_integral(a, k, mach):
    """int_{-inf}^{-a} exp(i nu u) h(u) du (a > 0): F(-a) of (R5), by the rotated path (R8)."""
    bm, _, K, nu = flow_constants(k, mach)
    if K == 0.0:
        return complex(_f_singular(-a, k, mach))
    c = nu + K / bm
    t_max = max(60.0 / c, 200.0 * a)
    edges = [0.0]
    step = a / 8.0
    while edges[-1] < t_max:
        edges.append(edges[-1] + step)
        step *= 1.6
    edges = np.array(edges)
    mid = 0.5 * (edges[1:] + edges[:-1])
    half = 0.5 * (edges[1:] - edges[:-1])
    T = (mid[:, None] + half[:, None] * _GL_NODES[None, :]).ravel()
    w = np.repeat(half, len(_GL_NODES)) * np.tile(_GL_WEIGHTS, len(mid))
    z = (K / bm) * (a - 1j * T)                     # argument -K u / bm of H1^(2) at u = -a + i T
    # -i exp(i nu u) h(u) with h = (i K / 4) H1^(2)(z) / (-u); exponentials combined (hankel2e scaling)
    f = 0.25 * K * special.hankel2e(1, z) * np.exp(-c * (1j * a + T)) / (a - 1j * T)
    return complex(np.sum(w * f))


def bessel_series(z):
    """J1(z)/z and Y1reg(z)/z of (R6) by their power series (|z| <~ 4; real or complex z)."""
    z2 = (0.5 * np.asarray(z)) ** 2
    j_sum = np.zeros_like(z2)
    y_sum = np.zeros_like(z2)
    term = np.ones_like(z2)             # (z/2)^(2n) / (n! (n+1)!)
    for n in range(_SERIES_TERMS):
        if n:
            term = term * (-z2) / (n * (n + 1))
        j_sum = j_sum + term
        y_sum = y_sum + term * (special.digamma(n + 1) + special.digamma(n + 2))
    return 0.5 * j_sum, -y_sum / TWO_PI


def _log_taylor(k, mach):
    """Taylor coefficients phi_n of exp(i nu u) P(u), n = 0.._SERIES_TERMS-1."""
    bm, _, K, nu = flow_constants(k, mach)
    n = _SERIES_TERMS
    p = np.zeros(n, dtype=complex)
    for j in range(n // 2):
        p[2 * j] = (K * K / (2 * TWO_PI * bm)) * (-1) ** j * (K / (2 * bm)) ** (2 * j) / (
            math.factorial(j) * math.factorial(j + 1))
    e = np.array([(1j * nu) ** m / math.factorial(m) for m in range(n)])
    return np.convolve(p, e)[:n]


def _log_integral(r, phi):
    """int_0^r (sum_n phi_n u^n) ln|u| du, term by term."""
    r = np.asarray(r, dtype=float)
    out = np.zeros(r.shape, dtype=complex)
    nz = r != 0
    rr = r[nz]
    lr = np.log(np.abs(rr))
    power = rr.copy()
    acc = np.zeros(rr.shape, dtype=complex)
    for n, c in enumerate(phi):
        acc += c * power * (lr / (n + 1) - 1.0 / (n + 1) ** 2)
        power = power * rr
    out[nz] = acc
    return out


def _f_regular(r, k, mach, a=2.0):
    """F(r) - F_s(r) for -a < r < a: tail (R8), Chebyshev panels and the Taylor product rule."""
    bm, _, K, nu = flow_constants(k, mach)
    r = np.asarray(r, dtype=float)
    if K == 0.0:
        return np.zeros(r.shape, dtype=complex)
    c = nu + K / bm
    delta = min(0.5, 3.0 / c)
    width = min(0.5, 6.0 / c)
    log_k = math.log(K / (2.0 * bm))

    def integrand(u):
        out = np.empty(u.shape, dtype=complex)
        far = np.abs(u) >= delta
        uf = u[far]
        out[far] = np.exp(1j * nu * uf) * (_h(uf, k, mach) + bm / (TWO_PI * uf * uf))
        un = u[~far]
        j_z, y_z = bessel_series(K * np.abs(un) / bm)
        P = (K / TWO_PI) * (K / bm) * j_z
        Q = 0.25j * K * (K / bm) * (j_z - 1j * y_z)
        out[~far] = np.exp(1j * nu * un) * (P * log_k + Q)
        return out

    breaks = np.concatenate([panels(-a, -delta, width), panels(-delta, delta, width)[1:],
                             panels(delta, a, width)[1:]])
    start = upstream_integral(a, k, mach) - complex(_f_singular(-a, k, mach))
    phi = _log_taylor(k, mach)
    near = np.clip(r, -delta, delta)
    return (start + running_integral(integrand, breaks, r)
            + _log_integral(near, phi) - _log_integral(np.array([-delta]), phi)[0])


def own_kernel(r, k, mach):
    """K_iso(r) of (R5): upwash at x on the isolated blade per unit lift at xi, r = x - xi.

    Parameters
    ----------
    r : array_like
        x - xi in semichords, 0 < |r| < 2.
    k : float
        Reduced frequency, >= 0.
    mach : float
        0 <= M < 1.

    Returns
    -------
    ndarray of complex
    """
    r = np.asarray(r, dtype=float)
    F = _f_singular(r, k, mach) + _f_regular(r, k, mach)
    return -np.exp(-1j * k * r) * F
