r"""The row of images: the quasi-periodic Helmholtz Green's function by Ewald's method.

In the Lorentz frame of :mod:`.possio` (X = x / bm, Y = y) blade j sits at j D, D = (DX, DY) =
(dx / bm, dy), and its pressure dipole carries the phase exp(i j psi), psi = beta - mu dx (the
factor exp(i mu x) of the substitution shifts the interblade phase). The row's field needs

    (R12)  G_q(X, Y) = sum_j exp(i j psi) g(|(X, Y) - j D|),   g(R) = -(i/4) H0^(2)(K R),

a conditionally convergent (acoustic) lattice sum. Because g is the complex conjugate of Linton's
(i/4) H0^(1)(K R) for real K, G_q(psi) = conj(G_L(theta = -psi)), where G_L is the e^{-i omega t}
sum of C. M. Linton, "The Green's function for the two-dimensional Helmholtz equation in periodic
domains", J. Eng. Math. 33 (1998) 377-402. This module evaluates G_L (any K with Im K >= 0, real
K being the limit from above, which makes every cut-on mode outgoing) and
:mod:`.cascade` conjugates.

Ewald's split (Linton's (2.18)-(2.20), rederived here with the lattice along the unit vector
a = D / d, d = |D|; coordinates t = a . (X, Y) along the row, n = (-a_y, a_x) . (X, Y) across it):

    (R13)  G_L = G1 + G2,
           G1 = (1 / 4d) sum_m exp(i beta_m t) B_m(n) / gamma_m,
                B_m = exp(-gamma_m |n|) erfc(gamma_m / 2E - |n| E) + exp(gamma_m |n|) erfc(gamma_m / 2E + |n| E),
           G2 = (1 / 4 pi) sum_j exp(i j theta) sum_q c_q E_{q+1}(R_j^2 E^2),   c_q = (K / 2E)^(2q) / q!,

with beta_m = (theta + 2 pi m) / d, gamma_m = sqrt(beta_m^2 - K^2) (= -i sqrt(K^2 - beta_m^2) for a
cut-on mode), E_q the exponential integrals and E the splitting parameter (default
max(pi / d, |K| / 2, 0.8): the q-series has no large terms, and a wide row needs no long range
before (R17) holds; the result does not depend on E, which a test checks). Only the second derivative in Y on the chord line Y = 0 is needed,
d_Y = a_y d_t + a_x d_n:

    (R14)  d_YY G1 = (1 / 4d) sum_m e^{i beta_m t} [ -a_y^2 (beta_m^2 / gamma_m) B_m
                      + 2 i a_y a_x beta_m (B_m' / gamma_m) + a_x^2 (gamma_m B_m - 2 S_m) ],
           B_m' / gamma_m = sgn(n) [exp(gamma |n|) erfc(gamma/2E + |n|E) - exp(-gamma |n|) erfc(gamma/2E - |n|E)],
           S_m = (2E / sqrt(pi)) exp(-gamma_m^2 / 4E^2 - n^2 E^2),
    (R15)  d_YY [f(R)] = f'/R + (Y'/R)^2 (f'' - f'/R):  for G2,
           d_YY G2_j = -(E^2 / 2 pi) sum_q c_q E_q(x) + (E^4 Y'^2 / pi) sum_q c_q E_{q-1}(x),   x = R^2 E^2,

(E_0(x) = e^{-x}/x, E_{-1}(x) = e^{-x} (1/x + 1/x^2)). The blade's own term j = 0 is the isolated
kernel of :mod:`.possio`; here it is removed: on Y = 0 the remainder of the j = 0 term,

    (R16)  D(R) = d_YY [G2_0 - (i/4) H0^(1)(K R)] = -(E^2 / 2 pi) sum_q c_q E_q(x) + (i K / 4) H1^(1)(K R) / R,

is smooth; for x < 1 it is evaluated from the series of E_q (Abramowitz-Stegun 5.1.12) and of Y1,
in which the 1 / R^2 and ln R terms cancel exactly:

    D = (E^2 / 2 pi)(1 - e^{-x}) / x + (K^2 / 2 pi) ln(2E / K) J1(z)/z + (i K^2 / 4) J1(z)/z - (K^2 / 4) Y1reg(z)/z
        - (E^2 / 2 pi) sum_{q >= 1} c_q [psi(q) (-x)^(q-1) / (q-1)! - sum_{p != q-1} (-x)^p / ((p - q + 1) p!)],  z = K R.

Far from the row (|n| E >~ 6.5) G2 and the erfc corrections vanish below 1e-18 and

    (R17)  d_YY G_L = (1 / 2d) sum_m C_m exp(i beta_m t - gamma_m |n|),   C_m = (i beta_m a_y - sgn(n) gamma_m a_x)^2 / gamma_m,

the acoustic-mode form, used only there (far upstream of the blade, :mod:`.cascade`).
"""

from __future__ import annotations

import math

import numpy as np
from scipy import special

from .possio import bessel_series

__all__ = ["RowGreen"]

TWO_PI = 2.0 * np.pi
FAR = 6.5                 # |n| E beyond which (R17) replaces (R13) (erfc(6.5) ~ 4e-20)
_SPECTRAL_REACH = 14.0    # modes with |beta_m| <= |K| + 14 E (exp(-beta^2 / 4E^2) < 1e-21 beyond)
E_MIN = 0.8              # a wide row needs no splitting finer than this (shorter upstream range L)
_Q_TERMS = 28
_SERIES_POWERS = 36


class RowGreen:
    """Linton's quasi-periodic Green's function G_L of (R13) and its d_YY on the line Y = 0.

    Parameters
    ----------
    DX, DY : float
        Lattice vector D (Lorentz frame), DY > 0.
    theta : float
        Phase per lattice step in Linton's sum (theta = -psi for the exp(+i k t) problem).
    K : complex
        Wavenumber, Im K >= 0 (real K: the limit from above).
    E : float, optional
        Ewald splitting parameter; default max(pi / d, |K| / 2, 0.8).
    """

    def __init__(self, DX, DY, theta, K, E=None):
        self.DX, self.DY = float(DX), float(DY)
        self.d = math.hypot(self.DX, self.DY)
        self.ax, self.ay = self.DX / self.d, self.DY / self.d
        self.theta = float(theta)
        self.K = complex(K)
        self.E = float(E) if E is not None else max(np.pi / self.d, abs(self.K) / 2.0, E_MIN)
        reach = (abs(self.K) + _SPECTRAL_REACH * self.E) * self.d
        m = np.arange(math.floor((-reach - self.theta) / TWO_PI), math.ceil((reach - self.theta) / TWO_PI) + 1)
        self.beta_m = (self.theta + TWO_PI * m) / self.d
        self.gamma_m = self._gamma(self.beta_m)
        # beta_m^2 / gamma_m and the far-field amplitude C_m of (R17); the mode beta_m = gamma_m = 0
        # (K = 0 and theta = 0: the incompressible in-phase row) is the constant that d_Y kills
        zero = (self.beta_m == 0) & (self.gamma_m == 0)
        safe = np.where(zero, 1.0, self.gamma_m)
        self._b2_over_g = np.where(zero, 0.0, self.beta_m ** 2 / safe)
        self._far_amplitude = np.where(zero, 0.0, (1j * self.beta_m * self.ay - self.gamma_m * self.ax) ** 2 / safe)
        q = np.arange(_Q_TERMS)
        c_q = (self.K / (2.0 * self.E)) ** (2 * q) / special.factorial(q)
        # E_q(x) <= 1 for q >= 2: terms below 1e-18 are dropped
        keep = max(2, int(np.nonzero(np.abs(c_q) >= 1e-18)[0].max()) + 1)
        self.c_q = c_q[:keep]
        self._series = self._d_series_coefficients()

    def _gamma(self, beta):
        if self.K.imag == 0.0:
            K = self.K.real
            out = np.sqrt(np.abs(beta * beta - K * K)).astype(complex)
            return np.where(np.abs(beta) >= K, out, -1j * out)
        return np.sqrt(beta * beta - self.K * self.K + 0j)   # principal branch: Re gamma > 0

    # ---------------------------------------------------------------- spectral part (R14)
    def _spectral(self, U):
        E = self.E
        t = U * self.ax
        n = -U * self.ay
        an = np.abs(n)[:, None]
        sg = np.sign(n)[:, None]
        g = self.gamma_m[None, :]
        b = self.beta_m[None, :]
        gauss = np.exp(-g * g / (4 * E * E) - an * an * E * E)
        a_plus = g / (2 * E) + an * E
        a_minus = g / (2 * E) - an * E
        T2 = gauss * special.erfcx(a_plus)
        T1 = np.where(a_minus.real >= 0, gauss * special.erfcx(a_minus),
                      2.0 * np.exp(-g * an) - gauss * special.erfcx(-a_minus))
        B = T1 + T2
        Bp = sg * (T2 - T1)
        S = (2 * E / math.sqrt(math.pi)) * gauss
        bracket = (-self.ay ** 2 * self._b2_over_g[None, :] * B + 2j * self.ay * self.ax * b * Bp
                   + self.ax ** 2 * (g * B - 2 * S))
        return (np.exp(1j * b * t[:, None]) * bracket).sum(axis=1) / (4 * self.d)

    # ---------------------------------------------------------------- spatial part (R15)
    def _spatial_sums(self, x):
        """sum_q c_q E_q(x) and sum_q c_q E_{q-1}(x) for x > 0 (same shape as x)."""
        s0 = np.zeros(x.shape, dtype=complex)
        s1 = np.zeros(x.shape, dtype=complex)
        em1 = np.exp(-x) * (1.0 / x + 1.0 / (x * x))
        prev = em1
        for q, c in enumerate(self.c_q):
            eq = special.expn(q, x)
            s0 += c * eq
            s1 += c * prev
            prev = eq
        return s0, s1

    def _neighbours(self, U):
        E = self.E
        J = int(math.ceil(FAR * 1.2 / (E * self.DY)))
        out = np.zeros(U.shape, dtype=complex)
        for j in range(-J, J + 1):
            if j == 0:
                continue
            yp = -j * self.DY
            x = ((U - j * self.DX) ** 2 + yp * yp) * E * E
            near = x < (FAR * 1.2) ** 2
            if not np.any(near):
                continue
            s0, s1 = self._spatial_sums(x[near])
            out[near] += np.exp(1j * j * self.theta) * (-(E * E / TWO_PI) * s0 + (E ** 4 * yp * yp / np.pi) * s1)
        return out

    # ---------------------------------------------------------------- own remainder (R16)
    def _d_series_coefficients(self):
        """Coefficients of x^p in the last sum of the small-x form of (R16) (without -(E^2/2 pi))."""
        coef = np.zeros(_SERIES_POWERS, dtype=complex)
        for q in range(1, len(self.c_q)):
            c = self.c_q[q]
            for p in range(_SERIES_POWERS):
                if p == q - 1:
                    coef[p] += c * special.digamma(q) * (-1) ** p / math.factorial(p)
                else:
                    coef[p] -= c * (-1) ** p / ((p - q + 1) * math.factorial(p))
        return coef

    def _own_remainder(self, R):
        E, K = self.E, self.K
        out = np.empty(R.shape, dtype=complex)
        x = R * R * E * E
        small = x < 1.0
        xs = x[small]
        if np.any(small):
            poly = np.polynomial.polynomial.polyval(xs, self._series)
            part = (E * E / TWO_PI) * (-np.expm1(-xs) / xs) - (E * E / TWO_PI) * poly
            if K != 0:
                jz, yz = bessel_series(K * R[small])
                part = part + (K * K / TWO_PI) * np.log(2 * E / K) * jz + 0.25j * K * K * jz - 0.25 * K * K * yz
            out[small] = part
        big = ~small
        if np.any(big):
            xb, Rb = x[big], R[big]
            s0, _ = self._spatial_sums(xb)
            own = 1.0 / (TWO_PI * Rb * Rb) if K == 0 else 0.25j * K * special.hankel1(1, K * Rb) / Rb
            out[big] = -(E * E / TWO_PI) * s0 + own
        return out

    # ---------------------------------------------------------------- public
    def d2y_rest(self, U):
        """d_YY [G_L - own term] at the points (U, 0): (R14) + (R15) over j != 0 + (R16)."""
        U = np.asarray(U, dtype=float)
        return self._spectral(U) + self._neighbours(U) + self._own_remainder(np.abs(U))

    def d2y_far(self, U):
        """(R17) at the points (U, 0) with U < 0 far upstream (n = -U a_y > 0)."""
        U = np.asarray(U, dtype=float)
        b, g = self.beta_m, self.gamma_m
        C = self._far_amplitude
        kappa = 1j * b * self.ax + g * self.ay            # exponent per unit U on Y = 0, n > 0
        return (C[None, :] * np.exp(kappa[None, :] * U[:, None])).sum(axis=1) / (2 * self.d)

    def upstream_tail(self, L, nu, bm):
        """int_{-inf}^{-L} exp(-i nu u) d_YY G_L(u / bm, 0) du from (R17) (Abel limit for cut-on modes)."""
        b, g = self.beta_m, self.gamma_m
        C = self._far_amplitude
        lam = (1j * b * self.ax + g * self.ay) / bm - 1j * nu
        return complex(np.sum(C * np.exp(-lam * L) / lam) / (2 * self.d))

    def far_distance(self, bm):
        """The L beyond which (R17) holds on the line u = -L (u = bm U)."""
        return FAR * bm / (self.E * self.ay)

    def d2y_direct(self, U, n_images):
        """Direct image sum of d_YY (i/4) H0^(1) over 0 < |j| <= n_images (checks; needs Im K > 0)."""
        U = np.asarray(U, dtype=float)
        K = self.K
        out = np.zeros(U.shape, dtype=complex)
        for j in range(-n_images, n_images + 1):
            if j == 0:
                continue
            xp, yp = U - j * self.DX, -j * self.DY
            R = np.hypot(xp, yp)
            f1 = -0.25j * K * special.hankel1(1, K * R)                      # f'(R)
            f2 = -0.25j * K * K * (special.hankel1(0, K * R) - special.hankel1(1, K * R) / (K * R))
            out += np.exp(1j * j * self.theta) * (f1 / R + (yp / R) ** 2 * (f2 - f1 / R))
        return out
