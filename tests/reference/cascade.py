r"""Reference solutions of the flat-plate cascade and the isolated airfoil (0 <= M < 1).

Conventions (shared/DESIGN.md): semichord b, k = omega b / U, blade j moves and is loaded with
phase exp(i j beta); blade j + 1 sits at (s sin xi, s cos xi) from blade j (x along the chord,
downstream; y normal to it); h up, alpha nose up, lift up, moment nose up about the axis
eta (fraction of chord aft of the leading edge); A = [[A_A, A_B], [A_C, A_D]] with
l = 2 pi rho U^2 b (A_A h/b + A_B alpha), m/b = 2 pi rho U^2 b (A_C h/b + A_D alpha); gust upwash
w0 exp(i (omega t - k x / b)), x from midchord, met by blade j with phase exp(i j beta):
l = 2 pi rho U b w0 G_L, m/b = 2 pi rho U b w0 G_M.

The row kernel
--------------
In semichords blade j sits at j (dx, dy) = j 2 (s/c) (sin xi, cos xi). The upwash on blade 0 per
unit lift at xi on blade 0 (and exp(i j beta) at xi + j dx on blade j) is, from (R3),

    (R18)  K(r) = K_iso(r) - exp(-i k r) [ int_{-inf}^{r} exp(i k u) q_rest(u) du ],   r = x - xi,
           q_rest(u) = (1 / bm) exp(i mu u) conj( d_YY G_L(u / bm, 0) - own term ),

with K_iso of :mod:`.possio` (R5) and d_YY G_L of :mod:`.ewald` (R14)-(R16), lattice
D = (dx / bm, dy), Linton phase theta = -(beta - mu dx). The integral is split at u = -L, far enough
upstream that the line is |n| E >= 6.5 away from the row:

    (R19)  int_{-inf}^{r} = [ T_L - F_iso(-L) ] + int_{-L}^{r} exp(i k u) q_rest(u) du,
           T_L = (1 / bm) conj( sum_m C_m exp(-lambda_m L) / (2 d lambda_m) ),   lambda_m = kappa_m / bm - i nu,

where T_L integrates the whole row's field (R17) mode by mode (cut-on modes in the Abel sense of
the causal k -> k - i0, under which every term decays) and F_iso(-L) (R8) removes the own blade's
share of it. The last integral has a smooth integrand (the nearest singularities are the
neighbours' dipoles at complex distance bm dy) and is done by Chebyshev panels of width
<= bm dy / 2. The kernel values at the 2N - 1 offsets of every lattice level go to
:func:`.lattice.solve_levels` (R9)-(R11).

    (R20)  Resolution: levels N0 2^i, i = 0..5, N0 = 16 2^p with the smallest p such that
           N0 >= 6 k / (1 - M) (at most a third of a radian of the fastest phase k / (1 - M) of
           the kernel, the upstream acoustic wave, per panel of the coarsest level) and
           N0 >= 8 / (bm dy) (the neighbours' dipoles, bm dy away in the Lorentz frame).

Measured accuracy (``tests/test_reference_*.py``, ``generate.py``): Theodorsen and Sears to
1e-12 at k <= 1 and 5e-9 at k = 3 (default levels); where the truth is known the error estimate
of (R11) is 1.5 to 10 times the true error; on the stored points, whose levels are doubled until the
estimate is below 2e-9 max(1, |A|), the estimate is below 2e-8 and the change in the last
doubling below 5e-8. Cost at the default levels: 0.04-0.2 s per (k, beta) on one core, up to
1.5 s at k = 3, M = 0.8 (finest N = 4096).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from . import possio
from .ewald import RowGreen
from .lattice import solve_levels
from .quadrature import panels, running_integral

__all__ = ["CascadeReference", "IsolatedReference", "ReferenceResult"]

N_LEVELS = 6
MAX_N0 = 512


@dataclass(frozen=True)
class ReferenceResult:
    """One reference solution: motion coefficients A (2, 2) and gust coefficients G (2,) about ``axis``."""

    coefficients: np.ndarray
    gust: np.ndarray
    error: float
    levels: tuple
    k: float
    beta: float
    axis: float
    details: dict = field(default_factory=dict, compare=False)


def _check(name, value, low=None, high=None, strict_low=False, strict_high=True):
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
        raise TypeError(f"{name} must be a real number; got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite; got {value!r}")
    if low is not None and (value < low or (strict_low and value == low)):
        raise ValueError(f"{name} must be {'>' if strict_low else '>='} {low}; got {value!r}")
    if high is not None and (value > high or (strict_high and value == high)):
        raise ValueError(f"{name} must be {'<' if strict_high else '<='} {high}; got {value!r}")
    return value


def _levels(k, mach, dy_lorentz=None):
    need = 6.0 * k / (1.0 - mach)
    if dy_lorentz is not None:
        need = max(need, 8.0 / dy_lorentz)
    n0 = 16
    while n0 < need and n0 < MAX_N0:
        n0 *= 2
    return tuple(n0 * 2 ** i for i in range(N_LEVELS))


class IsolatedReference:
    """Possio's isolated airfoil (Theodorsen and Sears at M = 0) by the doublet lattice of (R9)-(R11).

    Parameters
    ----------
    mach : float
        0 <= M < 1.
    """

    def __init__(self, mach=0.0):
        self.mach = _check("mach", mach, 0.0, 1.0)

    def kernel(self, r, k, beta=0.0):
        """K_iso(r) of (R5); ``beta`` is ignored (no neighbours)."""
        return possio.own_kernel(r, k, self.mach)

    def solve(self, k, beta=0.0, axis=0.0, levels=None):
        """Coefficients A, G at one (k, axis); ``levels`` overrides (R20)."""
        k = _check("k", k, 0.0)
        axis = _check("axis", axis)
        levels = tuple(levels) if levels is not None else _levels(k, self.mach)
        A, G, err, raw = solve_levels(lambda r: self.kernel(r, k), k, axis, levels)
        return ReferenceResult(A, G, err, levels, k, float(beta), axis, {"raw": raw})


class CascadeReference:
    """The linearized flat-plate cascade at 0 <= M < 1 (zero mean incidence), by (R18)-(R20).

    Parameters
    ----------
    gap_chord : float
        s/c > 0.
    stagger_deg : float
        Stagger xi in degrees, |xi| < 90.
    mach : float
        0 <= M < 1.
    ewald : float, optional
        Ewald parameter E of (R13) (default: :class:`.ewald.RowGreen`'s); the result must not depend on it.
    """

    def __init__(self, gap_chord, stagger_deg, mach=0.0, ewald=None):
        self.gap_chord = _check("gap_chord", gap_chord, 0.0, None, strict_low=True)
        self.stagger_deg = _check("stagger_deg", stagger_deg, -90.0, 90.0, strict_low=True)
        self.mach = _check("mach", mach, 0.0, 1.0)
        self.ewald = ewald
        xi = math.radians(self.stagger_deg)
        self.dx = 2.0 * self.gap_chord * math.sin(xi)
        self.dy = 2.0 * self.gap_chord * math.cos(xi)

    def row_green(self, k, beta):
        """The :class:`.ewald.RowGreen` of (R18) at (k, beta)."""
        bm, mu, K, _ = possio.flow_constants(k, self.mach)
        return RowGreen(self.dx / bm, self.dy, -(beta - mu * self.dx), K, self.ewald)

    def kernel(self, r, k, beta):
        """K(r) of (R18) at the offsets r (|r| < 2)."""
        bm, mu, K, nu = possio.flow_constants(k, self.mach)
        if k == 0.0 and math.cos(beta) == 1.0:
            raise ValueError("k = 0 with beta = 0 (the steady in-phase row) is not covered; use k > 0")
        green = self.row_green(k, beta)
        if K > 0 and np.min(np.abs(green.gamma_m)) < 1e-9 * K:
            raise ValueError(f"k = {k!r}, beta = {beta!r} is at an acoustic resonance (a mode exactly cut off)")
        L = max(3.0, green.far_distance(bm) + 0.5)
        width = min(0.5, 0.5 * bm * self.dy, 6.0 / (nu + K / bm + 1e-300))

        def integrand(u):
            rest = np.conj(green.d2y_rest(u / bm))
            return np.exp(1j * (k + mu) * u) * rest / bm

        row = running_integral(integrand, panels(-L, 2.0, width), r)
        tail = np.conj(green.upstream_tail(L, nu, bm)) / bm - possio.upstream_integral(L, k, self.mach)
        return possio.own_kernel(r, k, self.mach) - np.exp(-1j * k * r) * (tail + row)

    def solve(self, k, beta, axis=0.0, levels=None):
        """Coefficients A (2, 2) and G (2,) at one (k, beta), about ``axis``; ``levels`` overrides (R20)."""
        k = _check("k", k, 0.0)
        beta = _check("beta", beta)
        axis = _check("axis", axis)
        bm = math.sqrt(1.0 - self.mach ** 2)
        levels = tuple(levels) if levels is not None else _levels(k, self.mach, bm * self.dy)
        A, G, err, raw = solve_levels(lambda r: self.kernel(r, k, beta), k, axis, levels)
        return ReferenceResult(A, G, err, levels, k, beta, axis, {"raw": raw})
