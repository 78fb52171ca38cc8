"""Flutter as pole analysis of the blade-row StateSpace models (thesis Chapter 3, Appendix B).

* :func:`stability_locus` - eigenvalues versus reduced velocity u_bar as a
  python-control ``PoleZeroData`` with the loci sorted into continuous branches
  (thesis Figures 7, 9, 10), from one batched eigenvalue call.
* :func:`find_flutter` - the flutter (or divergence) point by bracketing and
  root finding (``scipy.optimize.brentq``) on the real part of the eigenvalue
  branch that turns unstable, with the flutter mode: blade amplitudes and phases
  (3-36)-(3-40), the amounts of each standing and traveling wave (Table 7),
  the dominant nodal diameter and its direction.
* :func:`nodal_diameter_eigenvalues` - a tuned rotor's eigenvalues per nodal
  diameter (3-15)-(3-21), the equal-size blocks stacked in one eig call.
* :func:`traveling_wave_eigenvalues` - per traveling wave of a tuned rotor
  (Appendix C), the eigenvalue whose decay rate is the aerodynamic damping
  (Appendix B, Figure 8).
* :func:`aerodynamic_damping` - zeta_A from the frequency-domain coefficients,
  thesis (B7)-(B10), report 001 (49), (57).
* :func:`frequency_domain_flutter` - the flutter point from the exact
  (unfitted) coefficients A(k, beta): at flutter the motion is harmonic and
  the blade equations with A at k = gamma / u_bar are singular (the mistuned
  form of thesis (B4)), solved as the k method by the flutter-determinant
  solver of the traveling-wave analyses (``rotor_ss._determinant``). No fit can
  bias it. Per traveling wave of a tuned rotor the same problem is
  :func:`rotor_ss.traveling_wave_flutter`.

Every route gives a :class:`FlutterResult` and finds it by one rule, the
lowest-speed onset on any branch (the crossing kernel, docs/theory.md (K1)).
The elastic axis is the rotor's (``Rotor.elastic_axis``): fits are moved to it,
exact models evaluated about it.

Eigenvalues p are those of nondimensional time tau = omega_0 t:
p = a / omega_0 + i gamma, gamma = omega / omega_0, and k = gamma / u_bar (3-35).
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
from control import PoleZeroData
from scipy.linalg import block_diag

from ._crossings import round_off, scan_crossings, track_branches
from ._determinant import scan_flutter, static_coefficients, static_divergence
from ._validate import (MAX_GRID_POINTS, aero_model, axis_of, check_axis, check_coefficient_points, check_fit,
                        check_rotor, check_u_bar, check_u_bar_range, choice, complex_array, flag, integer,
                        k_grid, positive_scalar, real_array, tolerance)
from ._warnings import AcousticResonanceWarning
from .model import BladeRowModel, cascade_matrices, traveling_wave_matrices
from .multiblade import blade_operator, signed_beta, traveling_wave_angles, traveling_wave_basis, wave_direction
from .transient import TransientAero
from ._frozen import ReadOnly

__all__ = [
    "StabilityLocus",
    "stability_locus",
    "FlutterResult",
    "find_flutter",
    "flutter_mode",
    "traveling_wave_eigenvalues",
    "nodal_diameter_eigenvalues",
    "aerodynamic_damping",
    "frequency_domain_flutter",
]

TWO_PI = 2.0 * np.pi


# ------------------------------------------------------------- mode content
def _reference_dof(x):
    """Column of the blade motion x (N, d) that amplitudes and phases refer to: alpha (the last), or h
    when the mode holds no torsion (a pure bending mode: |alpha| at round-off level)."""
    return x.shape[1] - 1 if np.abs(x[:, -1]).max() > 1e-6 * np.abs(x).max() else 0


def _mode_content(blade_vector, n_dof):
    """Blade motion (N, d) scaled and phased by the reference dof, and its traveling-wave content (2-3)."""
    n = blade_vector.size // n_dof
    x = blade_vector.reshape(n, n_dof)
    ref_dof = np.abs(x[:, _reference_dof(x)])
    ref = 0 if ref_dof[0] > 1e-6 * ref_dof.max() else int(np.argmax(ref_dof))
    x = x * np.exp(-1j * np.angle(x[ref, _reference_dof(x)])) / ref_dof.max()
    F = traveling_wave_basis(n)
    a = (F.conj().T / n) @ x                          # traveling-wave amplitudes (2-3), (n, d)
    power = np.sum(np.abs(a) ** 2, axis=1)
    content = power / power.sum()
    return x, content


def _phase(z):
    """Phase in [0, 2 pi) (values within 1e-9 of 2 pi become 0)."""
    ph = np.mod(np.angle(z), TWO_PI)
    return np.where(ph > TWO_PI - 1e-9, 0.0, ph)


@dataclass(frozen=True, eq=False)
class FlutterResult(ReadOnly):
    """A flutter or divergence point and its mode (thesis Sections 3.2-3.4, (3-35)-(3-40), Table 7).

    Attributes
    ----------
    kind : str
        "flutter" (a complex pair crosses into the right half-plane),
        "divergence" (a real eigenvalue crosses zero: the frequency reached zero
        first), "stable" (no onset in the searched range) or "unstable"
        (already unstable at the lower end of the range and no onset in it).
    u_bar : float
        Reduced velocity U / (omega_0 b) of the crossing (nan if none).
    k : float
        Reduced frequency gamma / u_bar (3-35) (0 for divergence).
    frequency : float
        gamma = omega / omega_0 of the critical eigenvalue.
    eigenvalue : complex
        Critical eigenvalue p (tau time), with Im p >= 0.
    mode : ndarray of complex
        Its eigenvector: the state vector (q, q', Y) for the StateSpace path,
        the blade vector for the frequency-domain path.
    blade_motion : ndarray of complex (N, d)
        Blade amplitudes (h_j / b and/or alpha_j, (3-37)), scaled so that the
        largest |alpha_j| is 1 and blade 0 (or the largest blade, if blade 0
        does not move) has phase 0. A bending-torsion mode without torsion
        (|alpha| at round-off level) is scaled and phased by h_j / b instead.
    blade_amplitude, blade_phase : ndarray (N,)
        |alpha_j| and phi_j of (3-38)-(3-40) (|h_j| / b and its phase for a
        mode without torsion), phase in [0, 2 pi) relative to the reference
        blade; with a positive frequency a blade of larger phase leads.
    traveling_wave_content : ndarray (N,)
        Fraction of the mode's squared amplitude in each traveling wave
        beta_r = 2 pi r / N, r = 0..N-1 (r > N/2 backward waves).
    standing_wave_content : ndarray (n_q,) or None
        |q_j| of each multiblade coordinate, largest 1 (Table 7); None for the
        frequency-domain path.
    coordinate_names : tuple of str or None
    nodal_diameter : int
        Nodal diameter min(r, N - r) of the flutter wave (the largest traveling
        wave of the mode; the wave solved for by the per-wave routes); its index
        r (0..N-1) is ``wave_index``.
    direction : str
        "forward" (0 < beta < pi, the direction of rotation), "backward", or
        "standing" (beta = 0 or pi, and every divergence mode: a static mode
        does not travel).
    interblade_phase, interblade_phase_deg : float
        The flutter wave's beta in (-pi, pi] (radians; degrees).
    method : str
        "state-space", "frequency-domain", "traveling-wave" or "standing-wave".
    neutral_points : tuple of dict
        Every neutral crossing found in the range (u_bar, k, frequency, onset
        flag, branch), onsets and restabilizations alike.
    unstable_at_start : bool
        Some branch is unstable already at the lowest speed of the search (a
        RuntimeWarning named it); the flutter point is nevertheless the lowest
        onset in the range.
    beta : float or None
        The interblade phase angle the per-wave routes solved at (radians);
        None for the routes that find the wave from the mode (then
        ``interblade_phase`` is the dominant one of ``traveling_wave_content``).
    fit_resonances : tuple of dict
        State-space route: the acoustic resonances the fit crossed with an error above 1e-3
        (``fit.info["resonances"]``, :func:`rotor_ss.fit_resonance_check`); find_flutter then warns
        (AcousticResonanceWarning) that the result may be biased. Empty otherwise.
    """

    kind: str
    u_bar: float
    k: float
    frequency: float
    eigenvalue: complex
    mode: np.ndarray | None
    blade_motion: np.ndarray | None
    traveling_wave_content: np.ndarray | None
    standing_wave_content: np.ndarray | None
    coordinate_names: tuple | None
    method: str
    u_bar_range: tuple = ()
    neutral_points: tuple = ()
    unstable_at_start: bool = False
    beta: float | None = None
    fit_resonances: tuple = ()

    @classmethod
    def from_blade_vector(cls, kind, u_bar, eigenvalue, mode, blade_vector, n_dof, method, u_bar_range=(),
                          standing_wave_content=None, coordinate_names=None, neutral_points=(),
                          unstable_at_start=False, beta=None):
        """A result from the blade motion of a harmonic (neutral) mode: scaled and phased as
        (3-37)-(3-40), with its traveling-wave content (2-3). ``blade_vector`` is (N d,), blades
        interleaved (h_0 / b, alpha_0, h_1 / b, ...)."""
        blade_vector = np.asarray(blade_vector)
        if kind == "divergence":          # a static mode is real: the real part of its phase-aligned vector
            big = blade_vector.ravel()[np.argmax(np.abs(blade_vector))]
            blade_vector = np.real(blade_vector * np.conj(big) / abs(big)).astype(complex)
        x, content = _mode_content(blade_vector, n_dof)
        p = complex(eigenvalue)
        gamma = float(abs(p.imag)) if kind != "divergence" else 0.0
        u = float(u_bar)
        return cls(kind=kind, u_bar=u, k=gamma / u if u > 0 else np.inf, frequency=gamma, eigenvalue=p,
                   mode=mode, blade_motion=x, traveling_wave_content=content,
                   standing_wave_content=standing_wave_content, coordinate_names=coordinate_names, method=method,
                   u_bar_range=tuple(u_bar_range), neutral_points=tuple(neutral_points),
                   unstable_at_start=bool(unstable_at_start), beta=None if beta is None else float(beta))

    # ---------------------------------------- derived from blade_motion and traveling_wave_content
    @property
    def blade_amplitude(self):
        """|alpha_j| (3-38)-(3-40) (|h_j| / b for a mode without torsion); None without a mode."""
        return None if self.blade_motion is None else np.abs(self.blade_motion[:, _reference_dof(self.blade_motion)])

    @property
    def blade_phase(self):
        """phi_j (3-39) in [0, 2 pi), relative to the reference blade; None without a mode."""
        return None if self.blade_motion is None else _phase(self.blade_motion[:, _reference_dof(self.blade_motion)])

    @property
    def n_blades(self):
        """N, from the blade motion (None without a mode)."""
        return None if self.blade_motion is None else self.blade_motion.shape[0]

    @property
    def wave_index(self):
        """Index r = N beta / (2 pi) mod N of the flutter wave, 0..N-1 (None if not a wave of the rotor)."""
        if self.beta is not None:
            if self.n_blades is None:
                return None
            r = np.mod(self.beta * self.n_blades / TWO_PI, self.n_blades)
            near = np.round(r)
            return int(near) % self.n_blades if abs(r - near) < 1e-6 else None
        c = self.traveling_wave_content
        if c is None:
            return None
        r = int(np.argmax(c))
        # a static (divergence) mode is real: equal forward and backward content, the index of 0..N/2
        return min(r, c.size - r) % c.size if self.kind == "divergence" else r

    @property
    def nodal_diameter(self):
        """Nodal diameter min(r, N - r) of the flutter wave (the dominant traveling wave of the mode)."""
        r = self.wave_index
        return None if r is None else min(r, self.n_blades - r) % max(self.n_blades, 1)

    @property
    def direction(self):
        """"forward" (0 < beta < pi), "backward" or "standing" (beta = 0 or pi) of the flutter wave; "standing"
        for divergence (a static mode does not travel: its forward and backward waves are equal)."""
        beta = self.interblade_phase
        if beta is None:
            return None
        return "standing" if self.kind == "divergence" else wave_direction(beta)

    @property
    def interblade_phase(self):
        """The flutter wave's interblade phase angle beta in (-pi, pi] (radians)."""
        if self.beta is not None:
            return signed_beta(self.beta)
        r = self.wave_index
        if r is None:
            return None
        return signed_beta(TWO_PI * r / self.n_blades)

    @property
    def found(self):
        """True for a flutter or divergence point."""
        return self.kind in ("flutter", "divergence")

    @property
    def divergence(self):
        """True when the instability is divergence (zero frequency)."""
        return self.kind == "divergence"

    def plot(self, ax=None, title=None, **kwargs):
        """Blade amplitudes and phases of the mode (thesis Figure 13): :func:`rotor_ss.plot.flutter_mode_plot`."""
        from .plot import flutter_mode_plot
        return flutter_mode_plot({self.kind: self}, ax=ax, title=title, **kwargs)

    def as_dict(self):
        """JSON-friendly summary: kind, u_bar, k, frequency, eigenvalue (re, im), nodal_diameter,
        direction, interblade_phase_deg, blade_amplitude, blade_phase_deg, method."""
        def num(x):
            return None if x is None or (isinstance(x, float) and np.isnan(x)) else float(x)
        return {"kind": self.kind, "u_bar": num(self.u_bar), "k": num(self.k), "frequency": num(self.frequency),
                "eigenvalue": None if not self.found else [float(self.eigenvalue.real), float(self.eigenvalue.imag)],
                "nodal_diameter": self.nodal_diameter, "direction": self.direction,
                "interblade_phase_deg": self.interblade_phase_deg,
                "blade_amplitude": None if self.blade_amplitude is None else self.blade_amplitude.tolist(),
                "blade_phase_deg": None if self.blade_phase is None else np.rad2deg(self.blade_phase).tolist(),
                "method": self.method, "unstable_at_start": bool(self.unstable_at_start),
                "fit_resonances": [dict(c) for c in self.fit_resonances]}

    @property
    def interblade_phase_deg(self):
        """Dominant interblade phase angle in degrees."""
        return None if self.interblade_phase is None else float(np.rad2deg(self.interblade_phase))

    def __repr__(self):
        if not self.found:
            return f"FlutterResult(kind={self.kind!r}, u_bar_range={self.u_bar_range}, method={self.method!r})"
        return (f"FlutterResult(kind={self.kind!r}, u_bar={self.u_bar:.6g}, k={self.k:.6g}, "
                f"frequency={self.frequency:.6g}, nodal_diameter={self.nodal_diameter}, "
                f"direction={self.direction!r}, method={self.method!r})")




def flutter_mode(cm, u_bar, eigenvalue=None):
    """Mode content of the least stable eigenvalue (or the one nearest ``eigenvalue``) at ``u_bar``.

    Parameters
    ----------
    cm : CascadeMatrices or FlexibleDiskMatrices
        A blade-row model (any ``BladeRowModel``: the coordinates are
        multiblade q or flexible-disk normal coordinates).
    u_bar : float
    eigenvalue : complex, optional
        Pick the eigenvalue nearest this one (default: largest real part with
        Im >= 0).

    Returns
    -------
    FlutterResult
        With kind "flutter" or "divergence" according to the eigenvalue's
        frequency (the caller decides whether it is a crossing).
    """
    if not isinstance(cm, BladeRowModel):
        raise TypeError(f"cm must be a blade-row model (rotor_ss.cascade_matrices(...)); got {type(cm).__name__}")
    u = check_u_bar(u_bar)
    if u.ndim != 0:
        raise ValueError(f"u_bar must be a scalar reduced velocity; got shape {u.shape}")
    u_bar = float(u)
    A = cm.state_matrix(u_bar)
    lam, vec = np.linalg.eig(A)
    if eigenvalue is None:
        cand = np.where(lam.imag >= -1e-12, lam.real, -np.inf)
        i = int(np.argmax(cand))
    else:
        i = int(np.argmin(np.abs(lam - eigenvalue)))
    p = lam[i]
    v = vec[:, i]
    if p.imag < 0:
        p, v = np.conj(p), np.conj(v)
    kind = "divergence" if abs(p.imag) < 1e-7 else "flutter"
    n = cm.n_coordinates
    q = v[:n]
    blade = cm.blade_basis @ q
    standing = np.abs(q) / np.abs(q).max()
    return FlutterResult.from_blade_vector(kind, u_bar, p, v, blade, cm.n_dof, "state-space",
                                           standing_wave_content=standing, coordinate_names=cm.coordinate_names)


# ---------------------------------------------------------- stability locus
class StabilityLocus(PoleZeroData):
    """Eigenvalues versus reduced velocity, a ``control.PoleZeroData`` (thesis Figures 7, 9, 10).

    ``loci[i, b]`` is branch b at ``u_bar[i]`` (``gains`` is ``u_bar``), sorted
    into continuous branches; ``poles`` are the eigenvalues at the first u_bar.
    ``.plot()`` draws it with ``control.pole_zero_plot``.

    Extra attributes
    ----------------
    u_bar : ndarray
    lag_branch : ndarray of bool
        Branches that are aerodynamic lag poles (real, stable; the thesis does
        not plot them).
    nodal_diameter, direction : ndarray
        Dominant nodal diameter and wave direction of each branch, from its
        eigenvector at the first u_bar (-1 and "lag" for lag branches).
    """

    def __init__(self, u_bar, loci, lag_branch, nodal_diameter, direction, sysname=None, sys=None):
        super().__init__(loci[0], np.array([], dtype=complex), gains=u_bar, loci=loci, dt=0,
                         sysname=sysname, sys=sys, sort_loci=False)
        self.u_bar = u_bar
        self.lag_branch = lag_branch
        self.nodal_diameter = nodal_diameter
        self.direction = direction

    def plot(self, lags=False, **kwargs):
        """Plot with ``control.pole_zero_plot``; the lag branches are left out unless ``lags=True``.

        Keywords go to ``control.pole_zero_plot`` (default ``grid=False`` and a title).
        """
        from control import pole_zero_plot
        data = self
        if not lags and self.lag_branch.any():
            keep = ~self.lag_branch
            data = PoleZeroData(self.poles[keep], self.zeros, gains=self.gains, loci=self.loci[:, keep], dt=0,
                                sysname=self.sysname, sort_loci=False)
        kwargs.setdefault("grid", False)
        kwargs.setdefault("title", "Stability locus" + (f" of {self.sysname}" if self.sysname else "")
                          + f", u_bar = {self.u_bar[0]:g}..{self.u_bar[-1]:g}")
        return pole_zero_plot(data, **kwargs)

    def structural(self):
        """The loci without the lag branches, shape (n_u, n_structural)."""
        return self.loci[:, ~self.lag_branch]

    def unstable(self, index=-1):
        """Eigenvalues with a positive real part and Im >= 0 at ``u_bar[index]``."""
        row = self.loci[index]
        return row[(row.real > 0) & (row.imag >= 0)]


def stability_locus(rotor, fit, u_bar_values, include_lags=True, name=None):
    """Eigenvalues of a blade row versus reduced velocity (thesis Figures 7, 9, 10).

    The state matrices of all u_bar values are stacked and solved in one
    ``numpy.linalg.eig`` call; the loci are then sorted into continuous
    branches by optimal assignment between neighbouring u_bar values.

    Parameters
    ----------
    rotor : Rotor
    fit : TransientAero
    u_bar_values : array_like (n_u,)
        Increasing reduced velocities >= 0.
    include_lags : bool
        Keep the lag-pole branches (they stay on the negative real axis).

    Returns
    -------
    StabilityLocus
        A ``control.PoleZeroData`` with ``gains = u_bar_values``.
    """
    check_rotor(rotor)
    check_fit(fit)
    include_lags = flag("include_lags", include_lags)
    u = check_u_bar(u_bar_values)
    if u.ndim != 1 or u.size < 1:
        raise ValueError(f"u_bar_values must be a 1-d array of reduced velocities; got shape {u.shape}")
    if u.size > 1 and np.any(np.diff(u) <= 0):
        raise ValueError("u_bar_values must be strictly increasing")
    cm = cascade_matrices(rotor, fit)
    A = cm.state_matrix(u)
    lam, vec = np.linalg.eig(A)
    loci, order = track_branches(lam, u)
    vecs = np.take_along_axis(vec, order[:, None, :], axis=-1)          # (n_u, n_x, n_branch)
    n, d, nb = cm.n_coordinates, cm.n_dof, cm.n_blades
    use = u > 0 if np.any(u > 0) else np.ones(u.size, bool)            # u_bar = 0 is degenerate
    vecs = vecs[use]
    # a lag state obeys (lam + u g) Y = lam q' / ... : a lag branch sits near one of the lag poles
    # -u g_y of (2-16), a structural branch (near +-i gamma) does not
    lam_u = loci[use]
    poles = -u[use][:, None, None] * cm.lag_roots[None, None, :]                      # (n_u, 1, n_y)
    if cm.n_lag_states:
        near = np.min(np.abs(lam_u[:, :, None] - poles), axis=-1) < 0.5 * np.abs(lam_u)
    else:
        near = np.zeros(lam_u.shape, dtype=bool)
    lag = np.mean(near, axis=0) > 0.5
    # traveling-wave content of each branch, averaged over u_bar (positive-frequency member of a pair)
    q = np.where((loci[use].imag < 0)[:, None, :], np.conj(vecs[:, :n]), vecs[:, :n])
    blade = np.einsum("bq,uqk->ukb", cm.basis, q).reshape(q.shape[0], q.shape[2], nb, d)
    F = traveling_wave_basis(nb)
    a = np.einsum("rj,ukjd->ukrd", F.conj().T / nb, blade)
    power = np.sum(np.abs(a) ** 2, axis=-1)
    content = (power / power.sum(axis=-1, keepdims=True)).mean(axis=0)  # (n_branch, N)
    dominant = np.argmax(content, axis=-1)
    nd = np.where(lag, -1, np.minimum(dominant, nb - dominant))
    direction = np.array([("lag" if lag[b] else wave_direction(TWO_PI * int(dominant[b]) / nb))
                          for b in range(lag.size)], dtype=object)
    if not include_lags:
        keep = ~lag
        loci, lag, nd, direction = loci[:, keep], lag[keep], nd[keep], direction[keep]
    return StabilityLocus(u, loci, lag, nd, direction, sysname=name)


# -------------------------------------------------------------- find flutter


def block_eigenvalues(cm):
    """Eigenvalues of stacked state matrices (3-32)-(3-34) of tuned rotors, nodal diameter by nodal diameter.

    A tuned rotor's state matrix is block diagonal in its nodal diameters (thesis (3-15)-(3-21),
    ``CascadeMatrices.nodal_diameter_states``): the eigenvalues of the blocks are those of the matrix, at
    about 1/N^2 of the work (a twentieth for N = 9, a thousandth for N = 41). Blocks of one size are solved
    in one batched call. Returns ``eigenvalues(A)`` for the ``eigenvalues=`` of
    :func:`state_space_crossings`.
    """
    groups = _blocks_by_size(cm)

    def eigenvalues(A):
        parts = [np.linalg.eigvals(A[..., idx[:, :, None], idx[:, None, :]]).reshape(A.shape[:-2] + (-1,))
                 for _, idx in groups]
        return np.concatenate(parts, axis=-1)
    return eigenvalues


def _blocks_by_size(cm):
    """The nodal diameters of a tuned model grouped by block size: [(waves r, state indices (n_r, size))]."""
    groups = cm.nodal_diameter_states()
    by_size = {}
    for r, idx in groups.items():
        by_size.setdefault(idx.size, []).append(r)
    return [(rs_, np.stack([groups[r] for r in rs_])) for rs_ in by_size.values()]


def state_space_crossings(cm, grid, structure=None, xtol=1e-10, eigenvalues=None):
    """The crossing kernel on the eigenvalues of blade-row models over a u_bar grid (docs/theory.md (K1)).

    Growth rate Re p above round-off (:func:`rotor_ss._crossings.round_off`), speed u_bar itself; one case per rotor
    (``structure`` of many rotors in these coordinates, or the model's own). ``eigenvalues(A)`` computes the
    eigenvalues of stacked state matrices (default ``numpy.linalg.eigvals``; tuned rotors are solved nodal
    diameter by nodal diameter, :func:`block_eigenvalues`).

    Returns
    -------
    dict
        :func:`rotor_ss._crossings.scan_crossings`'s result; ``crossings`` keeps one member of each
        complex pair (Im p >= 0) and the real roots.
    """
    eig = np.linalg.eigvals if eigenvalues is None else eigenvalues
    if structure is None:
        lam = eig(cm.state_matrix(grid))[None]                                   # (1, n_u, n_x)

        def evaluate(u, case):
            return eig(cm.state_matrix(u))
    else:
        Ms, Cs, Ks = structure
        lam = eig(cm.state_matrix(grid[None, :], structure=(Ms[:, None], Cs[:, None], Ks[:, None])))

        def evaluate(u, case):
            return eig(cm.state_matrix(u, structure=(Ms[case], Cs[case], Ks[case])))

    def growth(v, u):
        return v.real - round_off(v)

    scan = scan_crossings(grid, lam, evaluate, growth, xtol=xtol)
    cr = scan["crossings"]
    keep = cr["value"].imag >= -1e-9 * np.maximum(1.0, np.abs(cr["value"]))
    scan["crossings"] = {key: value[keep] for key, value in cr.items()}
    up = scan["branches"][:, 0].imag >= -1e-9
    scan["unstable_at_start"] = scan["unstable_at_start"] & up
    return scan


def _start_warning(cm, grid, scan, case=0, structure=None):
    """RuntimeWarning naming the waves (nodal diameter, direction), speed and damping of the branches
    unstable at the lowest u_bar of the scan."""
    idx = np.flatnonzero(scan["unstable_at_start"][case])
    if not idx.size:
        return
    parts = []
    for b in idx:
        p = scan["branches"][case, 0, b]
        res = flutter_mode(cm, grid[0], eigenvalue=p) if structure is None else None
        wave = "" if res is None else f"{res.nodal_diameter} ND {res.direction} "
        parts.append(f"{wave}p = {p.real:.3g}{p.imag:+.4g}i (damping -Re p / |p| = {-p.real / abs(p):.3g})")
    warnings.warn(f"the rotor is unstable already at u_bar = {grid[0]:g}, the lower end of the search: "
                  + "; ".join(parts) + ". Later onsets are kept (the flutter point is the lowest onset); lower "
                  "u_bar_range[0] to see below", RuntimeWarning, stacklevel=3)


#: The scan of a u_bar range is linear up to this speed (or ten times its start), logarithmic above it.
U_BAR_LINEAR = 20.0


def u_bar_scan(lo, hi, n_scan):
    """The u_bar points of a StateSpace flutter scan over (lo, hi) (find_flutter, flutter_sweep, flutter_map).

    It starts at lo, or at 1e-3 min(hi, 10) for lo = 0 (at u_bar = 0 an undamped rotor is neutrally stable),
    and holds ``n_scan`` points linearly spaced up to max(U_BAR_LINEAR, 10 * start) (or hi); a wider range
    continues with n_scan / 2 log-spaced points to hi. A linear grid over (0, 1e4) started at 10 and stepped
    by 250: the flutter at u_bar = 2.5 lay below its first point.
    """
    start = lo if lo > 0 else 1e-3 * min(hi, 10.0)
    top = max(U_BAR_LINEAR, 10.0 * start)
    if hi <= top:
        return np.linspace(start, hi, n_scan)
    return np.concatenate([np.linspace(start, top, n_scan), np.geomspace(top, hi, n_scan // 2 + 1)[1:]])


def find_flutter(rotor, fit, u_bar_range=(0.0, 10.0), n_scan=41, xtol=1e-10, warn=True):
    """Flutter or divergence point of a blade row: the lowest onset of instability (thesis Sections 3.1-3.4).

    The eigenvalues are computed on ``n_scan`` points of ``u_bar_range`` in one batched call, sorted
    into continuous branches, and every interval where a branch changes sign, comes close to zero
    between two points or cannot be sorted unambiguously is refined adaptively (the crossing kernel,
    docs/theory.md (K1)); each zero of Re p is then refined to ``xtol`` by following its branch. The
    flutter point is the lowest-u_bar *onset* (a branch stable below, unstable above) of any branch.
    Following the branches, rather than the largest real part of all eigenvalues, keeps neutrally
    stable modes (Re p = 0 up to round-off, e.g. a degree of freedom the airloads do not reach) from
    posing as the crossing; a coarse scan cannot pick a wrong mode. A branch already unstable at the
    lower end of the range is reported (``unstable_at_start`` and a RuntimeWarning naming its wave)
    and hides no later onset. The lag poles are stable (-u_bar g). If the critical eigenvalue is real
    at the crossing the frequency reached zero first: divergence.

    Parameters
    ----------
    rotor : Rotor
        Its elastic axis is the fit's unless it gives one (then the fit is moved there).
    fit : TransientAero
    u_bar_range : (float, float)
        Search range of u_bar. The scan starts at u_min (or just above 0: at u_bar = 0 an
        undamped rotor is neutrally stable), linear up to u_bar = 20, log-spaced beyond
        (:func:`u_bar_scan`).
    n_scan : int
        Scan points (refined adaptively where needed).
    xtol : float
        Tolerance on u_bar.
    warn : bool
        Warn (FitRangeWarning) when the flutter k (0 for divergence) lies
        outside ``fit.k_range``.

    Returns
    -------
    FlutterResult
        ``.u_bar``, ``.k`` = gamma / u_bar (3-35), ``.eigenvalue``, ``.mode``,
        blade amplitudes and phases (3-36)-(3-40), modal content (Table 7),
        ``.nodal_diameter``, ``.direction``, ``.unstable_at_start``; ``.kind`` "stable" when no onset
        lies in the range, "unstable" when a branch is unstable at the lower end and none has an
        onset in the range.
    """
    check_rotor(rotor)
    check_fit(fit)
    lo, hi = check_u_bar_range(u_bar_range)
    n_scan = integer("n_scan", n_scan, minimum=3, maximum=MAX_GRID_POINTS)
    xtol = tolerance("xtol", xtol)
    warn = flag("warn", warn)
    cm = cascade_matrices(rotor, fit)
    grid = u_bar_scan(lo, hi, n_scan)
    scan = state_space_crossings(cm, grid, xtol=xtol,
                                 eigenvalues=block_eigenvalues(cm) if rotor.is_tuned else None)
    unstable_start = bool(scan["unstable_at_start"][0].any())
    if unstable_start:
        _start_warning(cm, grid, scan)
    cr = scan["crossings"]
    neutral = [{"u_bar": float(u), "k": float(abs(p.imag) / u), "frequency": float(abs(p.imag)), "onset": bool(o),
                "branch": int(b)} for u, p, o, b in zip(cr["x"], cr["value"], cr["onset"], cr["branch"])]
    onsets = np.flatnonzero(cr["onset"])
    crossed = tuple(fit.info.get("resonances", ()))         # acoustic resonances the fit could not follow
    if not onsets.size:
        res = _empty("unstable" if unstable_start else "stable", (lo, hi), neutral=neutral,
                     unstable_at_start=unstable_start)
        res = _replace(res, fit_resonances=crossed)
    else:
        i = onsets[np.argmin(cr["x"][onsets])]
        res = flutter_mode(cm, float(cr["x"][i]), eigenvalue=cr["value"][i])
        res = _replace(res, u_bar_range=(lo, hi), neutral_points=neutral, unstable_at_start=unstable_start,
                       fit_resonances=crossed)
        if warn:                                  # divergence: k = 0, the fit's quasi-steady end
            fit.check_k(res.k, what=f"{res.kind} reduced frequency")
    if warn and crossed:
        _resonance_warning(res, crossed)
    return res


def _resonance_warning(res, crossed):
    """Say that a StateSpace flutter result stands on a fit that crossed acoustic resonances (issue 11)."""
    worst = max(max(c["fit_error"], c["error_at_resonance"]) for c in crossed)
    if res.found and res.k > 0:
        near = min(crossed, key=lambda c: abs(res.k / c["k"] - 1))
        where = (f"the flutter frequency k = {res.k:.4g} lies {'beyond' if res.k > near['k'] else 'below'} the "
                 f"resonance of beta = {near['beta_deg']:.6g} deg at k = {near['k']:.6g} (relative distance "
                 f"{abs(res.k / near['k'] - 1):.2g})")
    else:
        where = f"the search found {res.kind!r}, which the fit's error may decide"
    names = ", ".join(f"{c['beta_deg']:.6g} deg at k = {c['k']:.6g}" for c in crossed[:4])
    warnings.warn(f"find_flutter: the fit crossed acoustic resonances ({names}) with errors up to {worst:.2g}; "
                  f"{where}. The StateSpace result may be biased: check it with rs.frequency_domain_flutter or "
                  f"fit the window about the flutter frequency (rs.fit_near, rs.mach_flutter(method="
                  f"'state-space'))", AcousticResonanceWarning, stacklevel=3)


def _replace(res, **changes):
    import dataclasses
    return dataclasses.replace(res, **changes)


def _empty(kind, u_range, method="state-space", neutral=(), unstable_at_start=False):
    nan = float("nan")
    return FlutterResult(kind=kind, u_bar=nan, k=nan, frequency=nan, eigenvalue=complex(nan, nan), mode=None,
                         blade_motion=None, traveling_wave_content=None, standing_wave_content=None,
                         coordinate_names=None, method=method, u_bar_range=tuple(u_range),
                         neutral_points=tuple(neutral), unstable_at_start=unstable_at_start)


# ----------------------------------------------------- tuned traveling waves
def traveling_wave_eigenvalues(rotor, fit, u_bar_values):
    """Per traveling wave of a tuned rotor, the eigenvalue of its vibration (thesis Appendix B, C; Figure 8).

    For each beta_r = 2 pi r / N, r = 0..N-1 (r > N/2 the backward waves), the
    complex traveling-wave system of :func:`~rotor_ss.model.traveling_wave_matrices`
    is solved for all u_bar at once and the eigenvalue with the largest
    imaginary part (the positive-frequency vibration, p ~ +i gamma) is kept.
    Its decay rate -Re p is the aerodynamic damping zeta_A (Appendix B:
    -a_1/omega_0 = zeta_A without structural damping).

    Returns
    -------
    beta : ndarray (N,)
        Traveling-wave angles in radians (0..2 pi).
    p : ndarray of complex (n_u, N)
    """
    check_rotor(rotor)
    check_fit(fit)
    u = np.atleast_1d(check_u_bar(u_bar_values))
    n = rotor.n_blades
    p = np.empty((u.size, n), dtype=complex)
    for r in range(n):
        rr, direction = (r, 1) if 2 * r <= n else (n - r, -1)
        A = traveling_wave_matrices(rotor, fit, u, rr, direction)
        lam = np.linalg.eigvals(A)
        p[:, r] = lam[np.arange(u.size), np.argmax(lam.imag, axis=-1)]
    return traveling_wave_angles(n), p


def nodal_diameter_eigenvalues(rotor, fit, u_bar_values):
    """Eigenvalues of each nodal diameter of a tuned rotor, (3-15)-(3-21), batched.

    The tuned state matrix is block diagonal by nodal diameter; the blocks of
    equal size (all pairs r = 1..(N-1)/2 share one) are stacked over r and
    u_bar and solved in one ``numpy.linalg.eigvals`` call per size, which is
    much cheaper than the full model's eigenvalue problem for large N.

    Returns
    -------
    dict
        {r: ndarray (n_u, n_states_r)} for r = 0..floor(N/2).
    """
    check_rotor(rotor)
    check_fit(fit)
    if not rotor.is_tuned:
        raise ValueError("nodal_diameter_eigenvalues needs a tuned rotor (mistuning couples the nodal diameters)")
    u = np.atleast_1d(check_u_bar(u_bar_values))
    cm = cascade_matrices(rotor, fit)
    A = cm.state_matrix(u)
    out = {}
    for rs_, idx in _blocks_by_size(cm):
        lam = np.linalg.eigvals(A[:, idx[:, :, None], idx[:, None, :]])   # (n_u, n_group, size)
        for i, r in enumerate(rs_):
            out[r] = lam[:, i]
    return dict(sorted(out.items()))


# ------------------------------------------------------ aerodynamic damping
def aerodynamic_damping(aero, k, beta, dof="torsion", inertia_ratio=None, mass_ratio=None, axis=0.0,
                        full_output=False):
    """Aerodynamic damping ratio zeta_A of a traveling wave (thesis (B7)-(B10); report 001 (49), (57), (88)).

    The work of the airloads on the wave's own motion u = (h / b, alpha) per cycle, divided by its
    kinetic energy: zeta_A = -Im(u^H A u) / (ratio k^2). Torsion, u = (0, 1): zeta_A = -Im(A_D) /
    (nu k^2) (thesis (B8); report 001 (57) with m_alpha = 2 A_D / k^2 and nu = mu r_alpha^2). Bending,
    u = (1, 0): zeta_A = -Im(A_A) / (mu k^2) (report 001 (49), l_h = 2 A_A / k^2). A flexible-disk mode,
    u = (h0, alpha_0 e^{-i phi}): zeta_A = -A-bar_I / (2 mu) with A-bar = u^H L u (report 001 (84)-(88)).
    The blade is unstable in that wave when zeta + zeta_A < 0 (B7), (48).

    Parameters
    ----------
    aero : AeroModel or TransientAero
        Anything with ``coefficients(k, beta, axis)`` (exact: Whitehead,
        Theodorsen, tables), or a transient fit, whose reconstruction A+ (A-
        for beta in (pi, 2 pi)) gives (B9), (B10). A fit must hold the angles;
        it is moved to ``axis`` first (pass ``axis=fit.axis`` to keep it), and
        a k outside its ``k_range`` gives a :class:`FitRangeWarning`.
    k : array_like
        Reduced frequencies > 0.
    beta : array_like
        Interblade phase angles (radians), broadcasting with ``k``.
    dof : {"torsion", "bending"} or array_like of complex (2,)
        The wave's motion: torsion, bending, or the amplitudes u = (h / b, alpha) of a mode
        (``DiskMode.vector``).
    inertia_ratio : float
        nu (torsion).
    mass_ratio : float
        mu (bending; the generalized mass ratio of a mode, report 001 (86)).
    axis : float
        Elastic axis eta the coefficients are taken about (the coefficient-level contract: the
        leading edge, 0, as the thesis's tables, unless given).
    full_output : bool
        Also return u^H A u, the coefficient whose imaginary part is the damping.

    Returns
    -------
    zeta : ndarray, shape broadcast(k, beta)
    coefficient : ndarray of complex, shape broadcast(k, beta)
        Only with ``full_output``.
    """
    if isinstance(dof, str):
        choice("dof", dof, ("torsion", "bending"))
        shape = np.array([0.0, 1.0]) if dof == "torsion" else np.array([1.0, 0.0])
    else:
        shape = complex_array("dof", dof)
        if shape.shape != (2,):
            raise ValueError(f"dof must be 'torsion', 'bending' or a mode's amplitudes (h / b, alpha), shape (2,); "
                             f"got shape {shape.shape}")
    k = real_array("k", k, minimum=0.0, strict=True, allowed="finite and > 0 (reduced frequency)")
    beta = real_array("beta", beta)
    axis = check_axis(axis, "axis")
    if isinstance(dof, str) and dof == "torsion":
        if inertia_ratio is None:
            raise ValueError("aerodynamic_damping(dof='torsion') needs inertia_ratio nu = I_alpha / (pi rho b^4)")
        scale = positive_scalar("inertia_ratio", inertia_ratio)
    else:
        if mass_ratio is None:
            raise ValueError(f"aerodynamic_damping(dof={dof!r}) needs mass_ratio mu = m / (pi rho b^2)")
        scale = positive_scalar("mass_ratio", mass_ratio)
    kb, bb = np.broadcast_arrays(k, beta)
    if not isinstance(aero, TransientAero):                   # a fit's coefficients are cheap; exact ones are not
        check_coefficient_points("aerodynamic_damping", kb.size)
    if isinstance(aero, TransientAero):
        fit = aero.transfer_axis(axis)
        fit.check_k(kb)                                          # FitRangeWarning outside the fit's k range
        angles, which = np.unique(bb.ravel(), return_inverse=True)
        A_plus, _ = fit.select(angles).approximate(kb.ravel(), warn=False)     # (n_angles, n_points, 2, 2)
        A = A_plus[which.ravel(), np.arange(kb.size)].reshape(kb.shape + (2, 2))
    else:
        A = np.asarray(aero_model(aero).coefficients(kb, bb, axis=axis))
    coefficient = np.einsum("i,...ij,j->...", shape.conj(), A, shape)
    zeta = -coefficient.imag / (scale * kb**2)
    return (zeta, coefficient) if full_output else zeta


# -------------------------------------------------- frequency-domain flutter
def _dof_entries(n_dof):
    return [1] if n_dof == 1 else [0, 1]


def _aero_blade_operator(aero, k, n_blades, n_dof, axis):
    """E(k) = F diag(A(k, beta_r)) F^-1 in blade space (interleaved), shape (n_k, N d, N d)."""
    beta = traveling_wave_angles(n_blades)
    A = np.asarray(aero.coefficients(k[:, None], beta[None, :], axis=axis))
    dofs = _dof_entries(n_dof)
    A = A[..., dofs, :][..., :, dofs]                       # (n_k, N, d, d)
    if n_dof == 1:
        return blade_operator(A[..., 0, 0], matrix=False)
    return blade_operator(A, matrix=True)


def frequency_domain_flutter(rotor, aero, u_bar_range=(0.0, np.inf), k=None, xtol=1e-12):
    """Flutter from the exact (unfitted) coefficients: the harmonic blade equations are singular.

    At the flutter point the motion is harmonic, exp(i gamma tau), and with the
    exact coefficients A(k, beta) at k = gamma / u_bar the blade equations

        [-gamma^2 M_s + i gamma C_s + K_s - 2 u_bar^2 E(k)] x = 0

    must have a solution; E(k) = F diag(A(k, beta_r)) F^-1 is the blade-space
    aerodynamic operator (traveling-wave basis F, beta_r = 2 pi r / N,
    r = 0..N-1, :func:`~rotor_ss.multiblade.blade_operator`), and M_s, C_s,
    K_s the blade structure (torsion: diag(nu_j), diag(2 zeta_j gamma_j nu_j),
    diag(nu_j gamma_j^2)). This is the mistuned form of thesis (B4). Divided by
    gamma^2, with lam = 1 / gamma and u_bar = gamma / k, it is for each k the
    quadratic eigenvalue problem

        [lam^2 K_s + i lam C_s - M_s - (2 / k^2) E(k)] x = 0

    (the k method; the determinant of report 001, (58)-(62), in the thesis's
    normalization). The roots lam are followed over the k grid and every zero of
    Im lam refined (the crossing kernel, docs/theory.md (K1)); a crossing is an onset when
    the branch is unstable (Im lam > 0, i.e. Im gamma < 0 for exp(i gamma tau))
    on its side of higher u_bar, and the flutter point is the lowest-speed
    onset. A root unstable already at the largest k (the lowest speed) is
    flagged and named in a RuntimeWarning.

    Divergence is the zero-frequency end of the same equations (k -> 0): the
    quasi-steady stiffness K_s - 2 u_bar^2 E(0+) is singular, a generalized
    eigenvalue problem for u_bar^2 (docs/theory.md (D1),
    :func:`rotor_ss._determinant.static_divergence`, E(0+) from the model's k = 0
    coefficients, at beta = 0 the k -> 0+ limit it returns). The result is the
    lower of the divergence and the flutter point (``kind`` "divergence" or
    "flutter"), the same fields as :func:`find_flutter` gives; a model without
    k = 0 coefficients (a table starting above it) is not checked for divergence
    (a RuntimeWarning says so).

    Parameters
    ----------
    rotor : Rotor
        Torsion or bending-torsion blades, tuned or mistuned; its elastic axis
        (``rotor.elastic_axis``) is the axis the coefficients are evaluated about
        (a model that computes any axis needs it; a table gives its own).
    aero : AeroModel
        ``coefficients(k, beta, axis)``, e.g. :class:`~rotor_ss.WhiteheadCascade`
        (N = 1: :class:`~rotor_ss.IsolatedAirfoil`).
    u_bar_range : (float, float)
        Keep neutral points within this range (u_max may be inf).
    k : array_like, optional
        Increasing grid of reduced frequencies > 0 (default 100 points log-spaced over 0.02..3,
        as the traveling-wave analyses). Below its lowest point the scan continues on a sparse
        logarithmic tail down to k = 1e-8 (low-frequency flutter, docs/theory.md (K2)).
    xtol : float
        Relative tolerance on k.

    Returns
    -------
    FlutterResult
        ``method="frequency-domain"``; ``eigenvalue`` = i gamma; ``mode`` the
        blade vector; ``neutral_points`` lists every crossing in the range.
    """
    check_rotor(rotor)
    aero = aero_model(aero)
    axis = axis_of(rotor, aero)
    lo, hi = check_u_bar_range(u_bar_range, infinite_max=True)
    k_grid_ = k_grid(k, aero=aero, beta=traveling_wave_angles(rotor.n_blades))
    check_coefficient_points("frequency_domain_flutter", k_grid_.size, rotor.n_blades // 2 + 1)
    xtol = tolerance("xtol", xtol)
    n, d = rotor.n_blades, rotor.n_dof
    Ms, Cs, Ks = (block_diag(*X) for X in rotor.structural_matrices())

    def blade_aero(b, kk):
        shape = np.broadcast_shapes(np.shape(b), np.shape(kk))
        kk = np.broadcast_to(np.asarray(kk, dtype=float), shape).ravel()
        E = _aero_blade_operator(aero, kk, n, d, axis)
        return ((2.0 / kk**2)[:, None, None] * E).reshape(shape + E.shape[-2:])

    scan = scan_flutter(blade_aero, np.zeros(1), k_grid_, Ms, Cs, Ks, tol=xtol)
    start = bool(scan["unstable_at_start"][0, 0])
    if start:
        p = scan["start_lam"][0, 0]
        warnings.warn(f"the rotor is unstable already at the lowest speed of the k scan, u_bar = "
                      f"{1.0 / (k_grid_[-1] * p.real):.4g} (k = {k_grid_[-1]:.4g}), damping -Im lam / Re lam = "
                      f"{-p.imag / p.real:.3g}; later onsets are kept (the flutter point is the lowest onset): "
                      "raise the largest k to scan lower speeds", RuntimeWarning, stacklevel=2)
    cr = scan["crossings"]
    u = 1.0 / (cr["k"] * cr["lam"])
    inside = np.flatnonzero((u >= lo) & (u <= hi))
    inside = inside[np.argsort(u[inside])]
    neutral = [{"u_bar": float(u[i]), "k": float(cr["k"][i]), "frequency": float(1.0 / cr["lam"][i]),
                "onset": bool(cr["onset"][i]), "branch": int(cr["branch"][i])} for i in inside]
    u_div, x_div = _blade_divergence(aero, n, d, axis, Ks)
    keep = np.flatnonzero((u_div >= lo) & (u_div <= hi))
    neutral = tuple(sorted(neutral + [{"u_bar": float(u_div[j]), "k": 0.0, "frequency": 0.0, "onset": True,
                                       "branch": -1} for j in keep], key=lambda p: p["u_bar"]))
    onsets = [i for i in inside if cr["onset"][i]]
    if keep.size and (not onsets or u_div[keep[0]] < u[onsets[0]]):
        x = x_div[:, keep[0]]
        return FlutterResult.from_blade_vector("divergence", u_div[keep[0]], 0j, x, x, d, "frequency-domain",
                                               (lo, hi), neutral_points=neutral, unstable_at_start=start)
    if not onsets:
        return _empty("unstable" if start else "stable", (lo, hi), "frequency-domain", neutral,
                      unstable_at_start=start)
    i = onsets[0]
    x = cr["mode"][i]
    return FlutterResult.from_blade_vector("flutter", u[i], 1j / cr["lam"][i], x, x, d, "frequency-domain",
                                           (lo, hi), neutral_points=neutral, unstable_at_start=start)


def _blade_divergence(aero, n_blades, n_dof, axis, Ks):
    """Static divergence of a (tuned or mistuned) rotor in blade space: speeds (sorted, nan where none) and modes.

    K_s - 2 u^2 E(0+) singular, E(0+) = F diag(A(0+, beta_r)) F^-1 (real: A(0, -beta) = conj A(0, beta));
    docs/theory.md (D1).
    """
    beta = traveling_wave_angles(n_blades)
    A0, reason = static_coefficients(aero, beta, axis)
    if A0 is None:
        warnings.warn(f"static divergence not checked: the model gives no coefficients at k = 0 ({reason})",
                      RuntimeWarning, stacklevel=3)
        m = n_blades * n_dof
        return np.full(m, np.nan), np.zeros((m, m), complex)
    dofs = _dof_entries(n_dof)
    A0 = A0[..., dofs, :][..., :, dofs]
    E0 = blade_operator(A0[..., 0, 0], matrix=False) if n_dof == 1 else blade_operator(A0, matrix=True)
    return static_divergence(Ks, 2.0 * E0.real)
