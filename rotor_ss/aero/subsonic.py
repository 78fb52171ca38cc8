"""The subsonic compressible flat-plate cascade (Smith's problem; Whitehead's LINSUB in the literature).

A row of flat plates, gap s, stagger xi, in a uniform subsonic stream (Mach number M < 1, zero
mean incidence), vibrating in a traveling wave: blade j moves as exp(i(omega t + j beta)). The
conventions are those of :class:`rotor_ss.WhiteheadCascade` (lengths in semichords b, k = omega b / U,
blade j + 1 at s (sin xi, cos xi) from blade j, h up, alpha nose up, lift up, moment nose up,
l = 2 pi rho U^2 b (A_A h/b + A_B alpha), m/b = 2 pi rho U^2 b (A_C h/b + A_D alpha)).

Method (docs/theory.md, section 7, (C13)-(C20))
-----------------------------------------------
The unknown is the pressure jump on the reference blade, a Glauert series with the Kutta
condition built in; blade j carries it with the phase e^{i j beta}. The upwash it induces on the
reference chord is int Delta p(xi) K_row(x - xi) dxi, and the row kernel is split as

    K_row(r) = K_iso(r) + K_others(r).

*K_iso* is Possio's kernel of the blade itself (:mod:`rotor_ss.aero.possio`): its Cauchy part
-beta_M / (2 pi r) and its logarithm A(r) ln|r| are integrated exactly, the analytic rest by the
midpoint rule.

*K_others* (every other blade and every other wake) is analytic on the chord, within the distance
beta_M s cos xi of the neighbours' images in the Prandtl-Glauert plane. It is sampled at
Chebyshev nodes on [-2, 2] and interpolated. At a node r != 0 the whole row's kernel is the sum
over the acoustic modes m of the row (Poisson summation along the cascade line, (C17)):

    K_row(r) = sum_m h(alpha_m) e^{i alpha_m r} / q_m  +  W(r),
    h(alpha) = [-(1 - M^2)(k + alpha) + 2 k - k^2 / (k + alpha)] / (2 g),

alpha_m the root of the mode on the side of the row line r lies on (downstream root for r > 0,
upstream for r < 0; (C15) gives the radiation branch) and W the convected wake of all blades, a
sum of Lorentzians in closed form, W(r) = -(k/2) e^{-ikr} sinh(g k C) / (cosh(g k C) - cos(beta + g k S))
for r > 0 (0 upstream). The slowly converging part of the mode sum (|m| large, the blade's own
singularity) is exactly K_iso: it is subtracted in closed form, K_others = K_row - K_iso, and
the modes are summed until they are below 6e-16 at each node: mode m decays like
exp(-C sqrt(-Delta_m) |r| / B) ~ exp(-2 pi beta_M C |m| |r| / (g B)), so a node at distance r from
0 needs about 35 g B / (pi beta_M C r) modes (a few hundred at s/c = 1; nodes are grouped by |r|).

*Acoustic resonance.* Where q_m -> 0 (a mode exactly cut off) that mode's kernel
h e^{i alpha r} / q_m grows without bound, but its divergent part is the rank-one kernel
h(alpha_bar) e^{i alpha_bar (x - xi)} / q_m. Near a resonance (|q_m| < 0.05) it is taken out and
the system is bordered, [[K_reg, u], [v^T, -q_m]] [a; z] = [w; 0] (C19): nothing is divided by
q_m, the loads are finite at the resonance and have the square-root cusp there.

*k -> 0 at beta = 0.* The m = 0 mode is a plane wave that is cut on for every k > 0 and the
in-phase row's wake keeps a uniform far field; ``coefficients`` returns the k -> 0+ limit there
(as :class:`rotor_ss.WhiteheadCascade` does). That plane wave is also why the in-phase row of a
staggered cascade departs from the incompressible one at first order in M (its kernel is
-M sin^2 xi / (2 g) + O(M^2)): every other phase angle, and the unstaggered row, at O(M^2). For
beta != 0, k = 0 is the steady row, which Prandtl-Glauert maps exactly to an incompressible one.

*M = 0.* ``coefficients`` returns :class:`rotor_ss.WhiteheadCascade`'s values; the formulation
above evaluated at M = 0 (used by ``gust_coefficients``) agrees with them to 5e-13.

*Resolution.* Glauert modes n = max(24, 16 / (beta_M s cos xi)) + the frequency part of the
isolated airfoil (k_eff + 3 k_eff^(1/3) + 12 - 24, k_eff = k max(1, M / (1 - M)): the wake and the
upstream acoustic wavelength); Chebyshev nodes max(2 n, 2 k / (1 - M) + 10 (2 k / (1 - M))^(1/3) + 24).
``tests/test_subsonic.py`` shows that doubling every resolution changes no coefficient by more
than 1e-7 (measured at most 2e-11). Work per point is estimated before solving, and inputs that
would need more than ``MAX_MODES`` Glauert modes or ``MAX_ROW_TERMS`` mode terms are refused.
"""

from __future__ import annotations

import math
import warnings

import numpy as np

from .._validate import integer, positive_scalar, real_array
from .._warnings import AcousticResonanceWarning
from ._acoustic import RowModes
from ._glauert import glauert_grid, stacked_times_real
from .base import prepare_arguments
from .notation import transfer_axis
from .possio import (K_TINY, MAX_MODES, check_mach, isolated_resolution, loads, motion_rhs, possio_kernel,
                     possio_resolvable)
from .whitehead import WhiteheadCascade

__all__ = ["SubsonicCascade"]

TWO_PI = 2.0 * np.pi
#: |q_m| below which a mode's rank-one part is bordered out of the kernel (C19).
Q_BORDER = 0.05
#: Relative distance to an acoustic resonance within which a warning is issued.
RESONANCE_WARN = 1e-3
_DECAY = 35.0               # e^-35 ~ 6e-16: modes summed at a node until they are this small
_BLOCK = 2 ** 20            # complex entries per temporary array


def _phi1(x):
    """expm1(x) / x, 1 at x = 0."""
    out = np.ones(np.shape(x), dtype=complex)
    nz = x != 0
    out[nz] = np.expm1(x[nz]) / x[nz]
    return out


class SubsonicCascade:
    """Linearized subsonic compressible flow through a cascade of oscillating flat plates.

    Parameters
    ----------
    gap_chord : float
        Gap-to-chord ratio s/c, > 0.
    stagger_deg : float
        Stagger angle xi in degrees, |xi| < 90. With x along the chord and y normal to it,
        blade j + 1 sits at (s sin xi, s cos xi) from blade j.
    mach : float
        Free-stream Mach number, 0 <= M < 1 (supersonic rows are not covered). ``mach = 0`` is
        :class:`rotor_ss.WhiteheadCascade` (its coefficients are returned; the gust comes from
        this formulation at M = 0).
    n_modes : int, optional
        Glauert modes used at every k (convergence studies); by default they follow the
        geometry and k (module docstring).

    Examples
    --------
    >>> import numpy as np, rotor_ss as rs
    >>> sub = rs.SubsonicCascade(gap_chord=1.0, stagger_deg=45.0, mach=0.5)
    >>> sub.coefficients(np.array([0.1, 0.5])[:, None], np.deg2rad([36.0, 72.0])).shape
    (2, 2, 2, 2)
    """

    MIN_MODES = 24
    MAX_MODES = MAX_MODES
    #: Most acoustic modes summed at one node (a very wide gap, or neighbours nearly on the chord line).
    MAX_ROW_MODES = 200000
    #: Most acoustic-mode terms per point (about 2 s).
    MAX_ROW_TERMS = 2e7

    def __init__(self, gap_chord, stagger_deg, mach, n_modes=None):
        for name, value in (("gap_chord", gap_chord), ("stagger_deg", stagger_deg)):
            if isinstance(value, (bool, np.bool_)):
                raise TypeError(f"{name} must be a real number, not a bool; got {value!r}")
        self.gap_chord = positive_scalar("gap_chord", gap_chord,
                                         allowed="finite and > 0 (gap-to-chord ratio s/c)")
        self.stagger_deg = float(real_array("stagger_deg", stagger_deg, ndim=0, minimum=-90.0, strict=True,
                                            maximum=90.0, allowed="finite and strictly between -90 and 90 "
                                            "(stagger angle in degrees)"))
        if abs(self.stagger_deg) >= 90.0:
            raise ValueError(f"stagger_deg must be strictly between -90 and 90 degrees; got {stagger_deg!r}")
        self.mach = check_mach(mach)
        xi = np.deg2rad(self.stagger_deg)
        self._xi = xi
        self._g = 2.0 * self.gap_chord
        self._beta_m = math.sqrt(1.0 - self.mach ** 2)
        self._modes = RowModes(self._g, xi, self.mach)
        normal = self._g * math.cos(xi)
        self._fixed = n_modes is not None
        if n_modes is None:
            n_geom = max(self.MIN_MODES, math.ceil(16.0 / (self._beta_m * normal)))
            if n_geom > self.MAX_MODES:
                raise ValueError(
                    f"SubsonicCascade(gap_chord={self.gap_chord:g}, stagger_deg={self.stagger_deg:g}, "
                    f"mach={self.mach:g}): the neighbouring blades pass {normal:.3g} semichords from the chord "
                    f"line and need {n_geom} Glauert modes, more than MAX_MODES = {self.MAX_MODES}; "
                    "use a larger gap_chord or a smaller |stagger_deg|")
            self.n_modes = n_geom
        else:
            self.n_modes = integer("n_modes", n_modes, minimum=8, maximum=self.MAX_MODES)
        self._incompressible = (WhiteheadCascade(self.gap_chord, self.stagger_deg, n_modes=n_modes)
                                if self.mach == 0.0 else None)
        # the work of the mode sum at the node nearest 0 (checked here, where it is known)
        n_ch = max(2 * self.n_modes, isolated_resolution(0.0, self.mach)[1])
        r_min = 2.0 * math.sin(np.pi / (2 * (n_ch + n_ch % 2)))
        per_node = self._modes_at(0.0, r_min)
        if per_node > self.MAX_ROW_MODES:
            raise ValueError(
                f"SubsonicCascade(gap_chord={self.gap_chord:g}, stagger_deg={self.stagger_deg:g}, "
                f"mach={self.mach:g}) would sum about {per_node:.3g} acoustic modes per point "
                f"(more than MAX_ROW_MODES = {self.MAX_ROW_MODES}): gap_chord must be below about "
                f"{self.gap_chord * self.MAX_ROW_MODES / per_node:.3g} at this stagger (a wider row is "
                "close to rs.IsolatedAirfoil(mach=...), but compressible neighbours fade only like "
                "distance^-1/2)")
        self._cache = None
        self._scale = 1          # resolution multiplier (convergence studies: doubling every resolution)

    def __repr__(self):
        return (f"SubsonicCascade(gap_chord={self.gap_chord:g}, stagger_deg={self.stagger_deg:g}, "
                f"mach={self.mach:g})")

    # ------------------------------------------------------------ modes
    def _modes_at(self, k, r):
        """Acoustic modes summed at a node |r| from 0 at frequency k."""
        rate = _DECAY * self._modes.B / (self._modes.C * np.asarray(r, dtype=float))
        lo, hi = self._modes.sigma_range(k, rate)
        return self._g * (hi - lo) / TWO_PI + 2

    def acoustic_resonances(self, beta, k_max, modes=False):
        """Reduced frequencies in (0, k_max] where a mode of phase angle ``beta`` is exactly cut off.

        k_res = (sigma_m / (2 M s_c)) (-M sin xi +- sqrt(1 - M^2 cos^2 xi)) for
        sigma_m = beta + 2 pi m, the positive root (docs/theory.md (C16)).

        Parameters
        ----------
        beta : float
            Interblade phase angle, radians.
        k_max : float
            Largest reduced frequency, >= 0.
        modes : bool
            Also return the mode m of each resonance (sigma_m = beta + 2 pi m, beta as given).

        Returns
        -------
        ndarray of float
            Sorted; empty for ``mach = 0``. With ``modes=True`` a pair (k_res, m), m an int array.
        """
        beta = float(real_array("beta", _no_bool("beta", beta), ndim=0,
                                allowed="finite (interblade phase angle in radians)"))
        k_max = float(real_array("k_max", _no_bool("k_max", k_max), ndim=0, minimum=0.0,
                                 allowed="finite and >= 0 (largest reduced frequency)"))
        if self._modes_count(beta, k_max) > 10 ** 6:
            raise ValueError(f"k_max = {k_max:g} would list more than a million resonances; ask for a smaller k_max")
        if not isinstance(modes, (bool, np.bool_)):
            raise TypeError(f"modes must be True or False; got {modes!r}")
        k_res, m = self._modes.resonances(beta, k_max)
        return (k_res, m.astype(int)) if modes else k_res

    def _modes_count(self, beta, k_max):
        if self.mach == 0.0:
            return 0
        return self._g * k_max * self.mach * (1 / self._modes.f_plus + 1 / self._modes.f_minus) / TWO_PI

    def cut_on_modes(self, k, beta):
        """The acoustic modes that propagate (are cut on) at reduced frequency k and phase angle beta.

        Mode m has the phase sigma_m = beta + 2 pi m per blade along the cascade (beta as given,
        not reduced to [0, 2 pi)). It propagates, carrying energy away from the row on both sides,
        when q_m^2 = M^2 k^2 + 2 M^2 k sigma S - (1 - M^2) sigma^2 > 0 with sigma = sigma_m / (2 s/c)
        (docs/theory.md (C14)); otherwise it decays away from the row. At a resonance
        (:meth:`acoustic_resonances`) q_m = 0 and the mode is counted as cut off.

        Parameters
        ----------
        k : float
            Reduced frequency, >= 0.
        beta : float
            Interblade phase angle, radians.

        Returns
        -------
        ndarray of int
            The mode numbers m, sorted (empty for ``mach = 0`` or k = 0).
        """
        k = float(real_array("k", _no_bool("k", k), ndim=0, minimum=0.0,
                             allowed="finite and >= 0 (reduced frequency omega b / U)"))
        beta = float(real_array("beta", _no_bool("beta", beta), ndim=0,
                                allowed="finite (interblade phase angle in radians)"))
        if self._modes_count(beta, k) > 10 ** 6:
            raise ValueError(f"k = {k:g} has more than a million cut-on modes; ask for a smaller k")
        return self._modes.cut_on(k, beta)

    # ------------------------------------------------------------ resolution
    def _resolution(self, k):
        """(Glauert modes, Chebyshev nodes) at each k (sorted 1-d); refuses work beyond the limits."""
        if k.size and k[-1] > self._k_limit():
            raise ValueError(f"k = {k[-1]:.6g} at mach = {self.mach:g} is beyond what {self!r} resolves "
                             f"(k <= {self._k_limit():.4g} within MAX_MODES = {self.MAX_MODES} Glauert modes: the "
                             "wake and the upstream acoustic wavelength 2 pi (1 - M) / (k M) set the resolution)")
        out = np.empty((k.size, 2), dtype=int)
        for i, kv in enumerate(k):
            n_iso, nc_iso = isolated_resolution(kv, self.mach)
            if self._fixed:
                n = self.n_modes
            else:
                n = 8 * math.ceil((self.n_modes + n_iso - self.MIN_MODES) / 8.0)
            out[i] = self._scale * n, self._scale * max(2 * n, nc_iso)
        if k.size:
            n, n_ch = out[-1]
            terms = self._row_work(float(k[-1]), n_ch + n_ch % 2)
            if terms > self.MAX_ROW_TERMS:
                raise ValueError(
                    f"{self!r} at k = {k[-1]:.6g} would sum about {terms:.3g} acoustic-mode terms per point "
                    f"(more than MAX_ROW_TERMS = {self.MAX_ROW_TERMS:g}): the modes a point needs grow like "
                    f"s/c / (sqrt(1 - M^2) cos xi) and the Chebyshev nodes with k / (1 - M); reduce k or mach, "
                    "or use a narrower, less staggered row")
        return out

    def _row_work(self, k, n_ch):
        """Acoustic-mode terms summed at the n_ch Chebyshev nodes at frequency k (nodes grouped in octaves
        of |r| cost up to twice the exact count)."""
        r = np.abs(2.0 * np.cos(np.pi * (np.arange(n_ch) + 0.5) / n_ch))
        return 2.0 * float(np.sum(self._modes_at(k, r)))

    def _k_limit(self):
        """Largest k the default resolution covers within MAX_MODES."""
        if self._fixed:
            return np.inf
        return possio_resolvable(self.mach, self.MAX_MODES - self.n_modes + self.MIN_MODES)

    # ------------------------------------------------------------ row kernel
    def _row_nodes(self, grid, k, beta):
        """The whole row's kernel at the Chebyshev nodes and the bordered (near-resonant) modes.

        Returns (K_row (nk, n_ch), border) with border None or (U (nk, n, nb), V (nk, nb, n), q (nk, nb)).
        """
        modes = self._modes
        g, S, C, B = self._g, modes.S, modes.C, modes.B
        b2 = 1.0 - self.mach ** 2
        u = grid.cheb_nodes
        nk = k.size
        out = np.zeros((nk, u.size), dtype=complex)
        # wake of every blade, closed form (Lorentzian sum), downstream of each node's row line
        x = beta + g * k * S
        y = g * k * C
        with np.errstate(over="ignore"):
            big = y > 40.0
            ratio = np.where(big, 1.0, np.sinh(np.minimum(y, 40.0))
                             / (2.0 * np.sinh(np.minimum(y, 40.0) / 2.0) ** 2 + 2.0 * np.sin(x / 2.0) ** 2))
        down = u > 0
        out[:, down] = -(k[:, None] / 2.0) * np.exp(-1j * k[:, None] * u[None, down]) * ratio[:, None]
        # modes: the widest range any node group needs
        order = np.argsort(np.abs(u))
        au = np.abs(u[order])
        r0 = au[0]
        groups = []
        start = 0
        while start < u.size:
            stop = np.searchsorted(au, 2.0 * au[start], side="left")
            stop = max(stop, start + 1)
            groups.append((order[start:stop], au[start]))
            start = stop
        rate0 = _DECAY * B / (C * r0)
        lo, hi = modes.sigma_range(k, rate0)
        m_all = np.arange(math.floor((g * lo.min() - beta) / TWO_PI), math.ceil((g * hi.max() - beta) / TWO_PI) + 1)
        sig = modes.sigma(beta, m_all)
        abar, q = modes.roots(k[:, None], sig[None, :])                      # (nk, nm)
        kk = k[:, None]

        def h(alpha):
            return (-b2 * (kk + alpha) + 2.0 * kk - kk * kk / (kk + alpha)) / (2.0 * g)

        # sigma = 0 (beta = 0, m = 0) is the in-phase plane wave, q = +-M k: never a resonance
        # (h = O(k) as well); at M = 0 its term vanishes (it is O(M))
        bordered = (np.abs(q) < Q_BORDER) & (sig[None, :] != 0)
        zero = q == 0
        with np.errstate(divide="ignore", invalid="ignore"):
            amp_u = np.where(bordered | zero, 0.0, h(abar + C * q / B) / np.where(zero, 1.0, q))
            amp_d = np.where(bordered | zero, 0.0, h(abar - C * q / B) / np.where(zero, 1.0, q))
        # e^{i alpha r} = e^{i C^2 M^2 k r / B} e^{i sigma_m S r / B} e^{i C q_m |r| / B} on either side (the
        # downstream root for r > 0, the upstream one for r < 0): the middle factor is the same for every k,
        # the last is a real decay for the cut-off modes (all but a few)
        shift = np.exp(1j * (C * C * self.mach ** 2 / B) * k[:, None] * u[None, :])        # (nk, n_ch)
        for idx, rg in groups:
            lo, hi = modes.sigma_range(k, _DECAY * B / (C * rg))
            m1 = math.floor((g * lo.min() - beta) / TWO_PI) - m_all[0]
            m2 = math.ceil((g * hi.max() - beta) / TWO_PI) - m_all[0] + 1
            sl = slice(max(m1, 0), min(m2, m_all.size))
            decay = (C / B) * q[:, sl].imag
            wave = (C / B) * q[:, sl].real
            cut_on = np.flatnonzero(np.any(wave != 0, axis=0))
            for nodes, amp in ((idx[u[idx] > 0], amp_u[:, sl]), (idx[u[idx] < 0], amp_d[:, sl])):
                if nodes.size == 0:
                    continue
                ar = np.abs(u[nodes])
                phase = np.exp(1j * (S / B) * u[nodes][:, None] * sig[None, sl])                # (N_g, nm)
                step = max(1, _BLOCK // max(1, nodes.size * phase.shape[1]))
                for i in range(0, nk, step):
                    j = slice(i, i + step)
                    w = np.exp(-decay[j, None, :] * ar[None, :, None]) * amp[j, None, :]        # (nk, N_g, nm)
                    if cut_on.size:
                        w[:, :, cut_on] *= np.exp(1j * wave[j][:, None, cut_on] * ar[None, :, None])
                    total = np.matmul(w.transpose(1, 0, 2), phase[:, :, None])[:, :, 0]          # (N_g, nk)
                    out[j, nodes] += shift[j][:, nodes] * total.T
        if not np.any(bordered):
            return out, None
        # near-resonant modes: the regular part R(r) = [h(alpha*) e^{i alpha* r} - h(abar) e^{i abar r}] / q
        # at the nodes, the rank-one part h(abar) e^{i abar (x - xi)} / q bordered (C19)
        nb = int(bordered.sum(axis=1).max())
        U = np.zeros((nk, grid.n, nb), dtype=complex)
        V = np.zeros((nk, nb, grid.n), dtype=complex)
        qb = np.ones((nk, nb), dtype=complex)
        for i in range(nk):
            js = np.flatnonzero(bordered[i])
            for col, j in enumerate(js):
                ab, qq, kv = abar[i, j], q[i, j], k[i]
                hb = (-b2 * (kv + ab) + 2.0 * kv - kv * kv / (kv + ab)) / (2.0 * g)
                s = np.where(u > 0, 1.0, -1.0)
                delta = s * C * qq / B
                dh = (s * C / B) * (-b2 + kv * kv / ((kv + ab) * (kv + ab + delta))) / (2.0 * g)
                reg = dh * np.exp(1j * (ab + delta) * u) + hb * np.exp(1j * ab * u) * (s * C / B) * 1j * u \
                    * _phi1(1j * delta * u)
                out[i] += reg
                U[i, :, col] = hb * np.exp(1j * ab * grid.xc)
                V[i, col, :] = grid.wq * (np.exp(-1j * ab * grid.xq) @ grid.basis_q)
                qb[i, col] = qq
        return out, (U, V, qb)

    # ------------------------------------------------------------ solver
    def _solve_block(self, grid, k, iso, beta):
        """Loads about the leading edge, (nk, 2, 3) = [lift, moment] x [plunge, pitch, gust], for one
        beta in [0, 2 pi) and a block of k, given the isolated blade's part ``iso`` = (matrix, nodes)."""
        mat, iso_nodes = iso
        # the row's k -> 0+ limit at beta = 0 (the in-phase plane wave and the uniform far wake)
        k_row = np.where(k <= K_TINY, K_TINY if beta == 0.0 else 0.0, k)
        row, border = self._row_nodes(grid, k_row, beta)
        vals = grid.series_at_zeta(grid.coefficients(row - iso_nodes))          # K_others at zeta
        mat = mat + grid.wq * stacked_times_real(vals, grid.basis_q)
        rhs = motion_rhs(grid, k)
        if border is None:
            a = np.linalg.solve(mat, rhs)
        else:
            U, V, qb = border
            n, nb = grid.n, qb.shape[1]
            big = np.zeros((k.size, n + nb, n + nb), dtype=complex)
            big[:, :n, :n] = mat
            big[:, :n, n:] = U
            big[:, n:, :n] = V
            big[:, n:, n:] = -qb[:, :, None] * np.eye(nb)[None]
            rhs_b = np.concatenate([rhs, np.zeros((k.size, nb, 3), dtype=complex)], axis=1)
            a = np.linalg.solve(big, rhs_b)
        return loads(grid, a)

    def _loads(self, k, beta):
        """(A (N, 2, 2), G (N, 2)) about the leading edge at the broadcast (k, beta), flattened.

        One solve gives both (three right-hand sides). The isolated blade's part depends on k
        alone: it is built once per block of frequencies and shared by every beta.
        """
        key = (k.shape, k.tobytes(), beta.tobytes())
        if self._cache is not None and self._cache[0] == key:
            return self._cache[1]
        kf = k.ravel()
        bf = np.mod(beta.ravel(), TWO_PI)
        bf = np.where(np.isclose(bf, TWO_PI, rtol=0, atol=1e-13) | np.isclose(bf, 0, rtol=0, atol=1e-13), 0.0, bf)
        uk, ki = np.unique(kf, return_inverse=True)
        ub, bi = np.unique(bf, return_inverse=True)
        res = self._resolution(uk)                     # refuses an unresolvable k before any work
        self._warn_resonances(kf, bf)
        need = np.zeros((uk.size, ub.size), dtype=bool)
        need[ki, bi] = True
        table = {}
        keys = res[:, 0] * 100000 + res[:, 1]
        for key_ in np.unique(keys):
            idx = np.flatnonzero(keys == key_)
            grid = glauert_grid(int(res[idx[0], 0]), int(res[idx[0], 1]))
            step = max(1, _BLOCK // (grid.zeta.size * 8))
            for i in range(0, idx.size, step):
                sel = idx[i:i + step]
                mat, nodes = possio_kernel(grid, uk[sel], self.mach)
                for j in np.flatnonzero(need[sel].any(axis=0)):
                    sub = need[sel, j]
                    out = self._solve_block(grid, uk[sel][sub], (mat[sub], nodes[sub]), float(ub[j]))
                    for kk, o in zip(sel[sub], out):
                        table[kk, j] = o
        out = np.array([table[a, b] for a, b in zip(ki, bi)]).reshape(-1, 2, 3)
        A = out[:, :, :2]
        G = out[:, :, 2]
        self._cache = (key, (A, G))
        return A, G

    def _warn_resonances(self, k, beta):
        """AcousticResonanceWarning for points within a relative 1e-3 of a resonance of their beta."""
        if self.mach == 0.0 or k.size == 0:
            return
        hits = []
        for b in np.unique(beta):
            kb = k[beta == b]
            kr, m = self._modes.resonances(float(b), float(kb.max()) * (1 + RESONANCE_WARN))
            if kr.size == 0:
                continue
            j = np.clip(np.searchsorted(kr, kb), 1, kr.size) - 1
            for cand in (j, np.minimum(j + 1, kr.size - 1)):
                near = np.abs(kb - kr[cand]) <= RESONANCE_WARN * kr[cand]
                for kv, c in zip(kb[near], cand[near]):
                    hits.append((kv, b, int(m[c]), kr[c]))
        if hits:
            hits = sorted(set(hits))
            # beta is shown in (-180, 180] deg and m counted from it (sigma_m = beta + 2 pi m)
            text = "; ".join(f"k = {kv:.6g}, beta = {_deg(b):.6g} deg: mode m = {m + (b > np.pi)} "
                             f"(phase {_deg(b) + 360.0 * (m + (b > np.pi)):.6g} deg per blade) resonates at "
                             f"k = {kr:.6g}" for kv, b, m, kr in hits[:5])
            more = f" (and {len(hits) - 5} more)" if len(hits) > 5 else ""
            warnings.warn(f"{self!r}: within a relative {RESONANCE_WARN:g} of an acoustic resonance "
                          f"(a mode exactly cut off; the loads are finite there, with a square-root cusp): "
                          f"{text}{more}", AcousticResonanceWarning, stacklevel=4)

    # ------------------------------------------------------------ public
    def coefficients(self, k, beta=0.0, axis=0.0):
        """Cascade coefficients [[A_A, A_B], [A_C, A_D]] about the axis eta.

        Parameters
        ----------
        k : array_like
            Reduced frequency omega b / U, >= 0.
        beta : array_like
            Interblade phase angle, radians (any real value; periodic in 2 pi); 0 < beta < pi is
            a forward wave.
        axis : float
            Axis eta, fraction of chord aft of the leading edge.

        Returns
        -------
        ndarray of complex, shape broadcast(k, beta).shape + (2, 2)
            At beta = 0 (mod 2 pi) and k = 0 the k -> 0+ limit (module docstring). Within a
            relative 1e-3 of an acoustic resonance an :class:`AcousticResonanceWarning` is issued
            (the values there are finite).
        """
        k, beta, eta = prepare_arguments(_no_bool("k", k), _no_bool("beta", beta), axis)
        if self._incompressible is not None:
            return self._incompressible.coefficients(k, beta, axis=eta)
        A, _ = self._loads(k, beta)
        out = A.reshape(k.shape + (2, 2))
        return transfer_axis(out, eta, 0.0) if eta != 0.0 else out.copy()

    def gust_coefficients(self, k, beta=0.0, axis=0.0):
        """Loads of a transverse gust convected with the flow, [G_L, G_M].

        The gust's upwash is w0 exp(i(omega t - k x / b)) with x from midchord; blade j meets it
        with the phase exp(i j beta). l = 2 pi rho U b w0 G_L (up), m / b = 2 pi rho U b w0 G_M
        (nose up about the axis eta; G_M moves as G_M + 2 eta G_L). It is the integral equation
        of :meth:`coefficients` with the right-hand side -w0 exp(-i k x), solved in the same
        factorization. At k = 0 (beta != 0) a gust is an incidence change: G_L = A_B, G_M = A_D
        about the leading edge.

        Returns
        -------
        ndarray of complex, shape broadcast(k, beta).shape + (2,)
        """
        k, beta, eta = prepare_arguments(_no_bool("k", k), _no_bool("beta", beta), axis)
        _, G = self._loads(k, beta)
        out = G.reshape(k.shape + (2,)).copy()
        if eta != 0.0:
            out[..., 1] += 2.0 * eta * out[..., 0]
        return out


def _deg(beta):
    """beta in [0, 2 pi) as degrees in (-180, 180]."""
    d = float(np.rad2deg(beta))
    return d - 360.0 if d > 180.0 else d


def _no_bool(name, value):
    """Refuse True/False (and arrays of them) where a number is meant."""
    if isinstance(value, (bool, np.bool_)) or (isinstance(value, np.ndarray) and value.dtype == bool):
        raise TypeError(f"{name} must be real numbers, not bool; got {value!r}")
    return value
