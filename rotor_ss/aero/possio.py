"""Possio's oscillating flat plate in subsonic compressible flow: the kernel and the isolated airfoil.

Linearized potential flow about a flat plate of chord 2 (lengths in semichords b, time in b / U,
harmonic motion exp(i k t), k = omega b / U, Mach number M < 1, beta_M = sqrt(1 - M^2)). The
pressure p (units rho U^2) obeys M^2 (ik + d/dx)^2 p = p_xx + p_yy, the upwash follows from the
y-momentum equation, v(x) = -int_{-inf}^{x} e^{-ik(x - u)} p_y(u) du (the wake is in this
integral). For a pressure jump Delta p (lift density, up) on the chord the upwash on the chord is
v(x) = int Delta p(xi) K(x - xi) dxi with the kernel (docs/theory.md (C4)-(C6))

    K(r) = (i beta_M / 4 pi) e^{i mu r} [pi K sgn(r) H1(K|r|) - k' I0(r) + (k^2 / beta_M^2) J3(r)],
    I0(r) = -i pi H0(K|r|),   J3(r) = i int_{-inf}^{r} e^{-ik'(r - u)} I0(u) du,

H = Hankel functions of the second kind, K = k M / beta_M^2, mu = k M^2 / beta_M^2,
k' = k / beta_M^2 (the Prandtl-Glauert-Lorentz reduction to the Helmholtz equation). Its exact
singular structure (C7)-(C8) is

    K(r) = -beta_M / (2 pi r) + A(r) ln|r| + B(r),        A(0) = i k / (2 pi beta_M),

with A and B analytic: the Cauchy part is integrated exactly, the logarithm by product
integration (the Glauert expansion of ln|cos t - cos t'|), B by the midpoint rule in theta
(:mod:`rotor_ss.aero._glauert`). The running integrals in A and B (of e^{ik'u} J0(Ku) and of the
analytic part of H0) are Chebyshev series on [-2, 2]; the wake tail from -infinity to -2 is one
number per k, a Hankel-function integral along the ray u = -2 - i tau (where it decays like
e^{-(k' + K) tau}) by Gauss-Legendre panels. At M = 0 the same formulas are Theodorsen's kernel
(the tail in closed form through E1).

``IsolatedAirfoil(mach=M)`` (:mod:`rotor_ss.aero.theodorsen`) solves with this kernel alone;
:class:`rotor_ss.SubsonicCascade` adds the neighbouring blades.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import special

from .._validate import real_array
from ._glauert import glauert_grid

__all__ = ["possio_kernel", "possio_solve", "isolated_resolution", "possio_resolvable", "check_mach"]

#: Most Glauert modes a solve uses (the work grows like their cube, the memory like their square).
MAX_MODES = 768

TWO_PI = 2.0 * np.pi
#: Below this k the steady kernel -beta_M / (2 pi r) is used (the difference is O(k ln k)).
K_TINY = 1e-12
_SERIES_Z = 1.0                       # below this argument the Bessel Y's analytic parts are series
_GL_X, _GL_W = np.polynomial.legendre.leggauss(16)
_M_SER = np.arange(1, 21)
_HARM = np.cumsum(1.0 / _M_SER)       # H_1..H_20
_Y0S_C = (2 / np.pi) * (-1.0) ** (_M_SER + 1) * _HARM / special.factorial(_M_SER) ** 2
_M1 = np.arange(0, 20)
_PSI_SUM = (np.concatenate([[0.0], _HARM[:19]]) + _HARM[:20]) - 2 * np.euler_gamma   # psi(m+1) + psi(m+2)
_Y1S_C = -(1 / np.pi) * (-1.0) ** _M1 * _PSI_SUM / (special.factorial(_M1) * special.factorial(_M1 + 1))


def check_mach(mach):
    """Validate a subsonic free-stream Mach number 0 <= M < 1 (TypeError for bool, str, None)."""
    if isinstance(mach, (bool, np.bool_)):
        raise TypeError(f"mach must be a real number (free-stream Mach number), not a bool; got {mach!r}")
    m = float(real_array("mach", mach, ndim=0, allowed="finite, 0 <= mach < 1 (free-stream Mach number)"))
    if m < 0.0:
        raise ValueError(f"mach must be >= 0 (free-stream Mach number); got {mach!r}")
    if m >= 1.0:
        raise ValueError(f"mach must be < 1: only subsonic flow is covered (supersonic rows, mach >= 1, are "
                         f"not); got {mach!r}")
    return m


def _y0s(z):
    """Y0(z) - (2/pi)(ln(z/2) + gamma) J0(z), the analytic (even) part of Y0, for z >= 0."""
    z = np.asarray(z, dtype=float)
    out = np.empty(z.shape)
    small = z < _SERIES_Z
    zs = (z[small] / 2.0) ** 2
    out[small] = np.polynomial.polynomial.polyval(zs, np.concatenate([[0.0], _Y0S_C]))
    zb = z[~small]
    out[~small] = special.y0(zb) - (2 / np.pi) * (np.log(zb / 2) + np.euler_gamma) * special.j0(zb)
    return out


def _y1s(z):
    """Y1(z) - (2/pi) J1(z) ln(z/2) + 2/(pi z), the analytic (odd) part of Y1, for z >= 0."""
    z = np.asarray(z, dtype=float)
    out = np.empty(z.shape)
    small = z < _SERIES_Z
    h = z[small] / 2.0
    out[small] = h * np.polynomial.polynomial.polyval(h * h, _Y1S_C)
    zb = z[~small]
    out[~small] = special.y1(zb) - (2 / np.pi) * special.j1(zb) * np.log(zb / 2) + 2 / (np.pi * zb)
    return out


def _hankel_tail(k, K, kp):
    """T = int_{-inf}^{-2} e^{ik'u} (-i pi) H0(K|u|) du for one k > 0, K > 0 (docs/theory.md (C9)).

    With v = -u = 2 - i tau the integrand decays like e^{-(k'+K) tau}:
    T = -pi e^{-2i(k'+K)} int_0^inf e^{-(k'+K) tau} H0e(K(2 - i tau)) d tau (H0e the exponentially
    scaled Hankel function), on Gauss-Legendre panels doubling from length 1 up to 4 / (k'+K).
    """
    kappa = kp + K
    tau_max = 40.0 / kappa
    cap = 4.0 / kappa
    edges = [0.0]
    length = min(1.0, cap)
    while edges[-1] < tau_max:
        edges.append(edges[-1] + length)
        length = min(max(length, edges[-1]), cap)
    edges = np.asarray(edges)
    half = 0.5 * np.diff(edges)
    mid = 0.5 * (edges[1:] + edges[:-1])
    tau = (mid[:, None] + half[:, None] * _GL_X[None, :]).ravel()
    w = (half[:, None] * _GL_W[None, :]).ravel()
    vals = np.exp(-kappa * tau) * special.hankel2e(0, K * (2.0 - 1j * tau))
    return -np.pi * np.exp(-2j * kappa) * np.dot(w, vals)


def _tail_primed(k, mach, F_m2):
    """T' = int_{-inf}^{-2} e^{ik'u} [I0(u) - c_K J0(Ku)] du (the part of the wake tail that stays
    finite as M -> 0), for an array of k > 0; F_m2 = int_0^{-2} e^{ik'u} J0(Ku) du."""
    b2 = 1.0 - mach * mach
    b = math.sqrt(b2)
    kp = k / b2
    if mach == 0.0:
        # int_2^inf e^{-ikv} (-2 ln v - i pi) dv
        e2 = np.exp(-2j * k)
        return (-2.0 * (e2 * np.log(2.0) + special.exp1(2j * k)) - 1j * np.pi * e2) / (1j * k)
    K = k * mach / b2
    cK = -2.0 * (np.log(K / 2.0) + np.euler_gamma)
    T = np.array([_hankel_tail(kv, Kv, kpv) for kv, Kv, kpv in zip(k, K, kp)])
    return T - cK * (-1j * b / k + F_m2)


class _Constants:
    """The k-dependent constants of the kernel for a block of k (arrays (nk,))."""

    def __init__(self, k, mach):
        b2 = 1.0 - mach * mach
        self.mach = mach
        self.b = math.sqrt(b2)
        self.k = k
        self.K = k * mach / b2
        self.mu = k * mach * mach / b2
        self.kp = k / b2
        if mach > 0.0:
            self.lnK2 = np.log(self.K / 2.0)
            self.cK = -2.0 * (self.lnK2 + np.euler_gamma)
        else:
            self.lnK2 = np.zeros_like(k)
            self.cK = np.zeros_like(k)


def _parts(r, c, F, P, Q, Tp, F_m2):
    """A(r) and B(r) of docs/theory.md (C7), (C8) at points r (nk, ...) for the constants c.

    F, P, Q: the running integrals at r (same shape); Tp, F_m2: (nk,).
    """
    ex = (slice(None),) + (None,) * (r.ndim - 1)
    k, K, mu, kp, b = c.k[ex], c.K[ex], c.mu[ex], c.kp[ex], c.b
    lnK2, cK = c.lnK2[ex], c.cK[ex]
    e_mu = np.exp(1j * mu * r)
    e_k = np.exp(-1j * k * r)
    Kr = K * r
    J0 = special.j0(Kr)
    J1 = special.j1(Kr)
    A = (b * K / TWO_PI) * e_mu * J1 + (1j * b * kp / TWO_PI) * e_mu * J0 + (k * k / (TWO_PI * b)) * e_k * F
    Kar = np.abs(Kr)
    I0s = -1j * np.pi * J0 - np.pi * _y0s(Kar)
    Y1 = np.sign(r) * _y1s(Kar)
    term1 = (1j * b * K / 4.0) * e_mu * (J1 - 1j * Y1) + (b * K * lnK2 / TWO_PI) * e_mu * J1
    Z = (-(1j * k / (2 * TWO_PI * b)) * e_mu * J0 + (1j * k / (2 * TWO_PI)) * e_k
         - (k * k / (2 * TWO_PI * b)) * e_k * F)
    B = (-b * np.expm1(1j * mu * r) / (TWO_PI * r) + term1
         - (1j * b * kp / (2 * TWO_PI)) * e_mu * I0s + cK * Z
         - (k * k / (2 * TWO_PI * b)) * e_k * (Tp[ex] + 2.0 * F_m2[ex] * np.log(2.0) + P + 2.0 * Q))
    return A, B


def possio_kernel(grid, k, mach, at_nodes=True):
    """The isolated blade's collocation matrix and its kernel at the Chebyshev nodes.

    Parameters
    ----------
    grid : GlauertGrid
    k : ndarray (nk,)
        Reduced frequencies (> ``K_TINY`` or treated as steady).
    mach : float
        0 <= M < 1.

    Returns
    -------
    matrix : (nk, n, n) complex
        int Delta p_j(xi) K(x_i - xi) dxi, docs/theory.md (C10).
    nodes : (nk, n_cheb) complex or None
        K(u) at ``grid.cheb_nodes`` (the full kernel, singular part included).
    """
    k = np.asarray(k, dtype=float)
    nk = k.size
    b = math.sqrt(1.0 - mach * mach)
    u = grid.cheb_nodes
    mat = np.empty((nk, grid.n, grid.n), dtype=complex)
    nodes = np.empty((nk, u.size), dtype=complex) if at_nodes else None
    steady = k <= K_TINY
    if np.any(steady):
        mat[steady] = b * grid.iso[None]
        if at_nodes:
            nodes[steady] = -b / (TWO_PI * u)[None, :]
    live = ~steady
    if not np.any(live):
        return mat, nodes
    kl = k[live]
    c = _Constants(kl, mach)
    # running integrals on [-2, 2]: F = int_0^u e^{ik'v} J0(Kv) dv, P = int_{-2}^u e^{ik'v} I0s(v) dv,
    # Q = int_{-2}^u F(v)/v dv (F(v)/v is analytic: F(0) = 0)
    Ku = c.K[:, None] * u[None, :]
    e_kp = np.exp(1j * c.kp[:, None] * u[None, :])
    f1 = e_kp * special.j0(Ku)
    f2 = e_kp * (-1j * np.pi * special.j0(Ku) - np.pi * _y0s(np.abs(Ku)))
    G1 = grid.antiderivative(f1)
    G1_0 = G1 @ grid.at_zero
    F_nodes = G1 @ grid.at_nodes.T - G1_0[:, None]
    G3 = grid.antiderivative(F_nodes / u[None, :])
    G2 = grid.antiderivative(f2)
    F_m2 = -G1_0
    Tp = _tail_primed(kl, mach, F_m2)
    z = grid.series_at_zeta(np.stack([G1, G2, G3], axis=1))          # (nk, 3, n, q)
    A, B = _parts(np.broadcast_to(grid.zeta, (kl.size,) + grid.zeta.shape),
                  c, z[:, 0] - G1_0[:, None, None], z[:, 1], z[:, 2], Tp, F_m2)
    mat[live] = grid.matrix(np.full(kl.size, -b / TWO_PI), A, B)
    if at_nodes:
        un = np.broadcast_to(u, (kl.size, u.size))
        An, Bn = _parts(un, c, F_nodes, G2 @ grid.at_nodes.T, G3 @ grid.at_nodes.T, Tp, F_m2)
        nodes[live] = -b / (TWO_PI * un) + An * np.log(np.abs(un)) + Bn
    return mat, nodes


def isolated_resolution(k_max, mach):
    """Glauert modes and Chebyshev nodes that resolve k up to ``k_max`` at Mach number ``mach``.

    The kernel carries the wake wavenumber k and the upstream acoustic one k M / (1 - M); its
    running integrals on [-2, 2] the wavenumber k / (1 - M).
    """
    k_eff = k_max * max(1.0, mach / (1.0 - mach))
    n = max(24, 8 * math.ceil((k_eff + 3.0 * np.cbrt(k_eff) + 12.0) / 8.0))
    w = 2.0 * k_max / (1.0 - mach)
    n_cheb = max(2 * n, 8 * math.ceil((w + 10.0 * np.cbrt(w) + 24.0) / 8.0))
    return n, n_cheb


def possio_resolvable(mach, max_modes=MAX_MODES):
    """Largest k whose default resolution stays within ``max_modes`` Glauert modes."""
    room = max_modes - 12.0
    k_eff = room - 3.0 * np.cbrt(room)                 # k_eff + 3 k_eff^(1/3) + 12 <= max_modes
    return k_eff / max(1.0, mach / (1.0 - mach))


def motion_rhs(grid, k):
    """Right-hand sides (upwash the blade's loading must induce), (nk, n, 3), docs/theory.md (C11).

    Plunge h/b = 1 (up): v = i k. Pitch alpha = 1 about the leading edge (nose up):
    v = -1 - i k (x + 1). Gust w0 = U exp(-i k x) (x from midchord): v = -exp(-i k x).
    """
    xc = grid.xc[None, :]
    k = np.asarray(k, dtype=float)[:, None]
    rhs = np.empty((k.shape[0], grid.n, 3), dtype=complex)
    rhs[:, :, 0] = 1j * k
    rhs[:, :, 1] = -1.0 - 1j * k * (xc + 1.0)
    rhs[:, :, 2] = -np.exp(-1j * k * xc)
    return rhs


def loads(grid, a):
    """Lift and moment about the leading edge, / 2 pi, from Glauert coefficients a (nk, n, m).

    Returns (nk, 2, m): [lift, moment] (thesis (2-26): A = l / 2 pi, m / 2 pi).
    """
    mu = grid.moments @ a[:, :grid.n]
    out = np.empty((a.shape[0], 2, a.shape[2]), dtype=complex)
    out[:, 0] = mu[:, 0] / TWO_PI
    out[:, 1] = -(mu[:, 0] + mu[:, 1]) / TWO_PI
    return out


def possio_solve(k, mach, n_modes=None, n_cheb=None):
    """Possio's isolated airfoil: [[A_A, A_B], [A_C, A_D]] and [G_L, G_M] about the leading edge.

    Parameters
    ----------
    k : ndarray (nk,), sorted, >= 0
    mach : float, 0 <= M < 1
    n_modes, n_cheb : int, optional
        Resolution used for every k (convergence studies); by default :func:`isolated_resolution`
        per block of k.

    Returns
    -------
    A : (nk, 2, 2) complex, G : (nk, 2) complex
    """
    k = np.asarray(k, dtype=float)
    A = np.empty((k.size, 2, 2), dtype=complex)
    G = np.empty((k.size, 2), dtype=complex)
    if n_modes is None:
        res = np.array([isolated_resolution(kv, mach) for kv in k]).reshape(-1, 2)
    else:
        res = np.tile([n_modes, n_cheb or 2 * n_modes], (k.size, 1))
    keys = res[:, 0] * 100000 + res[:, 1]
    for key in np.unique(keys):
        idx = np.flatnonzero(keys == key)
        grid = glauert_grid(int(res[idx[0], 0]), int(res[idx[0], 1]))
        step = max(1, 2 ** 19 // (grid.zeta.size * 4))
        for i in range(0, idx.size, step):
            sel = idx[i:i + step]
            mat, _ = possio_kernel(grid, k[sel], mach, at_nodes=False)
            a = np.linalg.solve(mat, motion_rhs(grid, k[sel]))
            out = loads(grid, a)
            A[sel] = out[:, :, :2]
            G[sel] = out[:, :, 2]
    return A, G
