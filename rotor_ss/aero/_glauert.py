"""Glauert collocation and Chebyshev machinery for thin-airfoil integral equations on the chord [-1, 1].

Shared by the compressible solvers (:mod:`rotor_ss.aero.possio`, :mod:`rotor_ss.aero.subsonic`);
the discretization of :mod:`rotor_ss.aero.whitehead` (:class:`GlauertCollocation`, shared), generalized so
that the logarithmic part of a kernel may have any smooth coefficient and the Chebyshev resolution
on [-2, 2] is chosen apart from the number of Glauert modes.

Unknown: the pressure jump Delta p(x) = 2 [a0 cot(theta/2) + sum_{j>=1} a_j sin(j theta)],
x = -cos theta (leading edge x = -1, Kutta condition at x = 1 built in). Collocation at the n
points theta_i = (i - 1/2) pi / n, quadrature at the 2n midpoints theta'_q in theta. A kernel
written as K(r) = c / r + A(r) ln|r| + B(r), r = x - xi, A and B smooth, gives the matrix of
int Delta p_j(xi) K(x_i - xi) dxi as (docs/theory.md (C10))

    c (-2 pi) iso + sum_q W_iq A(r_iq) basis_qj + (pi / 2n) sum_q B(r_iq) basis_qj,

with ``iso`` the thin-airfoil (Cauchy) integral of each mode, exact; W the product-integration
weights of ln|x_i - xi| for functions sampled at the quadrature points (exact for cosine
polynomials of degree < 2n, through ln|cos t - cos t'| = -ln 2 - 2 sum cos(p t) cos(p t') / p);
basis_qj = Delta p_j sin(theta'_q).
"""

from __future__ import annotations

import functools
import math

import numpy as np

__all__ = ["GlauertCollocation", "GlauertGrid", "glauert_grid", "real_matmul", "stacked_times_real"]

_BLOCK = 2 ** 20        # complex entries per temporary array (16 MB)
_KEEP_VANDER = 2 ** 22  # largest Chebyshev table a grid keeps (32 MB)


class GlauertCollocation:
    """Collocation points, quadrature and the blade's own (Cauchy and logarithmic) integrals for ``n``
    Glauert modes: what every thin-airfoil solver of the package shares (docs/theory.md (C10));
    :class:`GlauertGrid` and the incompressible cascade's grid (:mod:`rotor_ss.aero.whitehead`) extend it.
    """

    def __init__(self, n):
        self.n = n                             # unknowns a_0..a_{n-1} of the pressure series
        theta_c = (np.arange(1, n + 1) - 0.5) * np.pi / n
        self.xc = -np.cos(theta_c)             # collocation points
        q = 2 * n
        theta_q = (np.arange(1, q + 1) - 0.5) * np.pi / q
        self.xq = -np.cos(theta_q)
        self.wq = np.pi / q
        modes = np.arange(n)
        # Delta p(theta) sin(theta) for each Glauert mode at the quadrature points (q x n)
        basis = 2.0 * np.sin(modes[None, :] * theta_q[:, None]) * np.sin(theta_q)[:, None]
        basis[:, 0] = 2.0 * (1.0 + np.cos(theta_q))
        self.basis_q = basis
        # 1/zeta part of the kernel: -(1/2pi) int Dp/(x - t) dt = -a0 + sum a_n cos(n theta)
        iso = np.cos(modes[None, :] * theta_c[:, None])
        iso[:, 0] = -1.0
        self.iso = iso
        # log|x - t| part: int_0^pi H(t) log|x - t| dtheta' = -pi log2 H_0 - pi sum_p H_p cos(p theta)/p,
        # H_p the cosine coefficients of H from its midpoint samples (exact below degree q)
        p = np.arange(q)
        dct = (2.0 / q) * np.cos(p[:, None] * theta_q[None, :])
        dct[0] /= 2.0
        weights = np.empty(q)
        weights[0] = -np.pi * np.log(2.0)
        weights[1:] = -np.pi / p[1:]
        self.log_map = (np.cos(p[None, :] * theta_c[:, None]) * weights[None, :]) @ dct   # (n, q)
        # load moments mu_p = int x^p Dp dx, exact by the midpoint rule (cosine polynomials)
        self.moments = self.wq * (self.xq[None, :] ** np.arange(2)[:, None]) @ basis      # (2, n)
        self.zeta = self.xc[:, None] - self.xq[None, :]                                    # (n, q)
        self.abs_zeta = np.abs(self.zeta)
        self.log_abs_zeta = np.log(self.abs_zeta)


class GlauertGrid(GlauertCollocation):
    """Collocation, quadrature and Chebyshev tables for ``n`` Glauert modes and ``n_cheb`` nodes on [-2, 2].

    Everything here depends on the resolution alone, so one grid serves every geometry, Mach
    number and frequency; :func:`glauert_grid` caches them.
    """

    def __init__(self, n, n_cheb):
        super().__init__(n)
        # Chebyshev nodes of the first kind on [-2, 2] (n_cheb even: none at 0, where the row part
        # of a kernel is summed most slowly); samples -> coefficients, and -> the antiderivative from -2
        n_cheb += n_cheb % 2
        self.n_cheb = n_cheb
        angles = np.pi * (np.arange(n_cheb) + 0.5) / n_cheb
        self.cheb_nodes = 2.0 * np.cos(angles)
        cdct = (2.0 / n_cheb) * np.cos(np.arange(n_cheb)[:, None] * angles[None, :])
        cdct[0] /= 2.0
        self.to_coef = cdct                                                                # (n_ch, n_ch)
        integ = np.polynomial.chebyshev.chebint(np.eye(n_cheb), lbnd=-1, scl=2.0, axis=0)  # (n_ch+1, n_ch)
        self.to_antiderivative = integ @ cdct                                              # (n_ch+1, n_ch)
        # values of a series with n_ch + 1 terms at the nodes and at 0
        self.at_nodes = np.cos(np.arange(n_cheb + 1)[None, :] * angles[:, None])          # (n_ch, n_ch+1)
        self.at_zero = np.cos(np.arange(n_cheb + 1) * np.pi / 2)
        z = self.zeta.ravel() / 2.0
        self._vander = (np.polynomial.chebyshev.chebvander(z, n_cheb)
                        if z.size * (n_cheb + 1) <= _KEEP_VANDER else None)
        self._panels = None

    def series_at_zeta(self, coef):
        """Chebyshev series (..., n_cheb + 1 or fewer terms) on [-2, 2] at every zeta = x_c - x_q.

        Returns (..., n, q). Small grids keep the Chebyshev table of the zeta points and use one
        product; large ones evaluate through local Chebyshev panels in theta (:meth:`_panel_eval`),
        O(29) work per point instead of O(n_cheb).
        """
        lead = coef.shape[:-1]
        c = coef.reshape(-1, coef.shape[-1])
        if c.shape[1] < self.n_cheb + 1:
            c = np.concatenate([c, np.zeros((c.shape[0], self.n_cheb + 1 - c.shape[1]), c.dtype)], axis=1)
        if self._vander is not None:
            out = real_matmul(c, self._vander.T)
        else:
            out = self._panel_eval(c)
        return out.reshape(lead + self.zeta.shape)

    #: Local panels: degree of the local Chebyshev series and panels per degree of the global one.
    PANEL_DEGREE = 28
    PANELS_PER_DEGREE = 0.25

    def _panel_eval(self, c):
        """Series c (ns, N + 1) at the zeta points through local expansions in theta (u = 2 cos theta).

        g(theta) = sum_p c_p cos(p theta) is a trigonometric polynomial of degree N; on a panel of
        half-width h = pi / (2 P) its Chebyshev coefficients in the local variable decay like
        J_m(N h), below 1e-16 from m = 28 when N h <= 2 pi (P = N / 4 panels).
        """
        N = c.shape[1] - 1
        P = max(1, math.ceil(self.PANELS_PER_DEGREE * N))
        d = self.PANEL_DEGREE
        if self._panels is None or self._panels[0] != P:
            z = np.clip(self.zeta.ravel() / 2.0, -1.0, 1.0)
            theta = np.arccos(z)
            width = np.pi / P
            idx = np.minimum((theta / width).astype(np.int64), P - 1)
            local = (theta - (idx + 0.5) * width) / (0.5 * width)
            self._panels = (P, idx, local)
        _, idx, local = self._panels
        width = np.pi / P
        nodes = np.cos(np.pi * (np.arange(d + 1) + 0.5) / (d + 1))             # local Chebyshev nodes
        theta_n = ((np.arange(P)[:, None] + 0.5) + 0.5 * nodes[None, :]) * width  # (P, d + 1)
        vals = np.polynomial.chebyshev.chebval(np.cos(theta_n).ravel(), c.T)     # (ns, P (d + 1))
        ldct = (2.0 / (d + 1)) * np.cos(np.arange(d + 1)[:, None] * np.pi * (np.arange(d + 1)[None, :] + 0.5) / (d + 1))
        ldct[0] /= 2.0
        lc = real_matmul(vals.reshape(c.shape[0], P, d + 1), ldct.T)          # (ns, P, d + 1)
        out = np.empty((c.shape[0], idx.size), dtype=complex)
        step = max(1, _BLOCK // (4 * c.shape[0]))
        for i in range(0, idx.size, step):
            sl = slice(i, i + step)
            ii = idx[sl]
            x2 = 2.0 * local[sl]
            b1 = np.zeros((c.shape[0], ii.size), dtype=complex)
            b2 = np.zeros_like(b1)
            for m in range(d, 0, -1):                                          # Clenshaw
                b1, b2 = lc[:, ii, m] + x2 * b1 - b2, b1
            out[:, sl] = lc[:, ii, 0] + 0.5 * x2 * b1 - b2
        return out

    def antiderivative(self, samples):
        """Chebyshev coefficients (..., n_cheb + 1) of int_{-2}^{u} f, from samples of f at the nodes."""
        return real_matmul(samples, self.to_antiderivative.T)

    def coefficients(self, samples):
        """Chebyshev coefficients (..., n_cheb) of the interpolant of samples at the nodes."""
        return real_matmul(samples, self.to_coef.T)

    def matrix(self, c, A, B):
        """The collocation matrix of c / r + A(r) ln|r| + B(r) (see the module docstring).

        c : (nk,) ; A, B : (nk, n, q) complex or None. Returns (nk, n, n) complex.
        """
        nk = len(c)
        out = (-2.0 * np.pi) * np.asarray(c, dtype=complex)[:, None, None] * self.iso[None]
        if A is not None:
            out = out + stacked_times_real(self.log_map[None] * A, self.basis_q)
        if B is not None:
            out = out + self.wq * stacked_times_real(B, self.basis_q)
        return out.reshape(nk, self.n, self.n)


@functools.lru_cache(maxsize=8)
def glauert_grid(n, n_cheb):
    """The :class:`GlauertGrid` of ``n`` modes and ``n_cheb`` Chebyshev nodes (the last few are kept)."""
    return GlauertGrid(n, n_cheb)


def stacked_times_real(a, b):
    """a @ b for a complex stack a (..., m, q) and a real matrix b (q, n), as two real BLAS products."""
    return real_matmul(a.reshape(-1, a.shape[-1]), b).reshape(a.shape[:-1] + (b.shape[1],))


def real_matmul(a, b):
    """a @ b where one factor is real: two real products instead of a complex one."""
    if np.iscomplexobj(a) and not np.iscomplexobj(b):
        return (a.real @ b) + 1j * (a.imag @ b)
    if np.iscomplexobj(b) and not np.iscomplexobj(a):
        return (a @ b.real) + 1j * (a @ b.imag)
    return a @ b
