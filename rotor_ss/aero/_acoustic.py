"""Acoustic modes of a row of flat plates in subsonic flow: wavenumbers, radiation branch, resonances.

Lengths in semichords, time b / U, exp(i k t). Blade j + 1 sits at g (sin xi, cos xi) from blade j
(g = 2 s/c). A field with interblade phase beta is a sum of modes m with phase
sigma_m = beta + 2 pi m per blade, i.e. wavenumber sigma = sigma_m / g along the cascade line
e = (sin xi, cos xi). The mode's x-wavenumber alpha (field ~ e^{i alpha x} on a chord line) solves
the convected dispersion relation M^2 (k + alpha)^2 = |kappa|^2, kappa . e = sigma,
(docs/theory.md (C13), (C14)):

    B alpha^2 - 2 (C^2 M^2 k + sigma S) alpha - (C^2 M^2 k^2 - sigma^2) = 0,   B = 1 - M^2 C^2,
    alpha = alpha_bar +- C q / B,   alpha_bar = (C^2 M^2 k + sigma S) / B,
    q^2 = Delta = M^2 k^2 + 2 M^2 k sigma S - (1 - M^2) sigma^2,

S = sin xi, C = cos xi. Delta < 0: the mode is cut off, q = i sqrt(-Delta) (it decays away from
the row on both sides). Delta > 0: cut on; which root belongs to which side of the row follows
from causality (k -> k - i eps, exp(ikt) growing): the root alpha_bar + C q / B moves into the
upper half plane, so it is the field downstream of the row line, when
q = -sign(k + alpha_bar) sqrt(Delta) (C15). That is the root whose energy flux points away from
the row (``tests/test_subsonic.py`` checks the energy flux). Delta = 0 is an acoustic resonance,

    k_res = (sigma_m / (2 M s_c)) (-M S +- sqrt(1 - M^2 C^2))   (the positive root)   (C16).
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["RowModes"]

TWO_PI = 2.0 * np.pi


class RowModes:
    """Acoustic modes of the row of gap ``g`` semichords, stagger ``xi`` (rad), Mach number ``mach``."""

    def __init__(self, g, xi, mach):
        self.g = float(g)
        self.S = math.sin(xi)
        self.C = math.cos(xi)
        self.mach = float(mach)
        self.B = 1.0 - mach * mach * self.C * self.C
        # k_res = |sigma| f / M with f = f_plus for sigma > 0, |f_minus| for sigma < 0
        root = math.sqrt(self.B)
        self.f_plus = -mach * self.S + root
        self.f_minus = mach * self.S + root

    def sigma(self, beta, m):
        return (beta + TWO_PI * np.asarray(m)) / self.g

    def delta(self, k, sigma):
        """Delta = q^2 of (C14)."""
        M2 = self.mach * self.mach
        return M2 * k * k + 2.0 * M2 * k * sigma * self.S - (1.0 - M2) * sigma * sigma

    def roots(self, k, sigma):
        """(alpha_bar, q) of (C14), (C15) for real k >= 0 and sigma (broadcast)."""
        M2 = self.mach * self.mach
        C, S, B = self.C, self.S, self.B
        abar = (C * C * M2 * k + sigma * S) / B
        d = self.delta(k, sigma)
        root = np.sqrt(np.abs(d))
        q = np.where(d < 0, 1j * root, -np.where(k + abar >= 0, 1.0, -1.0) * root + 0j)
        return abar, q

    def sigma_range(self, k, rate):
        """sigma_lo, sigma_hi beyond which every mode decays faster than ``rate`` (Im q > rate)."""
        M2 = self.mach * self.mach
        b2 = 1.0 - M2
        disc = np.sqrt((M2 * k * self.S) ** 2 + b2 * (M2 * k * k + rate * rate))
        return (M2 * k * self.S - disc) / b2, (M2 * k * self.S + disc) / b2

    def resonances(self, beta, k_max):
        """Cut-off frequencies k_res in (0, k_max] of the modes of phase angle beta (C16), sorted.

        Returns (k_res, m): the frequencies and the mode (sigma_m = beta + 2 pi m) of each.
        """
        if self.mach == 0.0 or k_max <= 0.0:
            return np.empty(0), np.empty(0, dtype=int)
        M = self.mach
        s_hi = k_max * M / self.f_plus          # sigma > 0: k = sigma f_plus / M
        s_lo = -k_max * M / self.f_minus        # sigma < 0: k = |sigma| f_minus / M
        m = np.arange(math.floor((self.g * s_lo - beta) / TWO_PI) - 1,
                      math.ceil((self.g * s_hi - beta) / TWO_PI) + 2)
        sig = self.sigma(beta, m)
        k = np.where(sig > 0, sig * self.f_plus / M, -sig * self.f_minus / M)
        keep = (sig != 0) & (k > 0) & (k <= k_max)
        order = np.argsort(k[keep])
        return k[keep][order], m[keep][order]

    def cut_on(self, k, beta):
        """Modes m (sigma_m = beta + 2 pi m) with Delta > 0 at (k, beta): they propagate."""
        if self.mach == 0.0:
            return np.empty(0, dtype=int)
        lo, hi = self.sigma_range(k, 0.0)
        m = np.arange(math.floor((self.g * lo - beta) / TWO_PI) - 1, math.ceil((self.g * hi - beta) / TWO_PI) + 2)
        return m[self.delta(k, self.sigma(beta, m)) > 0]
