"""Flutter points per interblade phase angle: the one result of every per-wave flutter analysis.

The traveling-wave analyses (report 001; the tuned form of thesis (B4)) solve the flutter determinant for
each interblade phase angle beta on its own. :class:`FlutterPoints` holds the lowest-speed onset of every
angle (the crossing rule of docs/theory.md (K1)); its :attr:`~FlutterPoints.critical` is the rotor's
flutter point as a :class:`rotor_ss.FlutterResult`, with the same fields and meanings as the standing-wave
(StateSpace) route's.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numpy as np

from .._frozen import ReadOnly
from ..flutter import FlutterResult
from ..multiblade import signed_beta, wave_direction

__all__ = ["FlutterPoints"]

TWO_PI = 2.0 * np.pi


def _index(beta, n):
    """r = N beta / (2 pi) mod N (int array), -1 where beta is not a multiple of 2 pi / N (or N unknown)."""
    beta = np.asarray(beta, dtype=float)
    if n is None:
        return np.full(beta.shape, -1)
    x = beta * n / TWO_PI
    r = np.round(x)
    return np.where(np.abs(x - r) < 1e-6, np.mod(r, n), -1).astype(int)


@dataclass(frozen=True, eq=False)
class FlutterPoints(ReadOnly):
    """The flutter point of every interblade phase angle, and the rotor's (the lowest).

    Attributes
    ----------
    beta : ndarray (n_beta,)
        Interblade phase angles (radians), as given.
    u_bar, k, frequency : ndarray (n_beta,)
        The lowest-speed onset of each angle on any branch (docs/theory.md (K1)): u_bar = V / (b omega_0),
        k = omega b / V, frequency = omega / omega_0 (nan where the angle has none in range).
    mode : ndarray of complex (n_beta, n)
        The flutter mode in ``coordinate_names``, largest component 1.
    unstable_at_start : ndarray of bool (n_beta,)
        The angle is unstable already at the lowest speed of the scan (its largest k); a RuntimeWarning named
        it. Its later onset, if any, is kept.
    crossings : dict of ndarray
        Every crossing in range: ``beta_index``, ``u_bar``, ``k``, ``frequency``, ``onset`` (True where the
        motion becomes unstable with increasing speed), sorted by u_bar.
    k_grid : ndarray (n_k,)
    damping : ndarray (n_beta, n_k)
        -Im lam / Re lam of the least stable root on the grid, about the total damping ratio
        zeta_S + zeta_A of report 001, eq. (48) (negative: unstable).
    grid_u_bar : ndarray (n_beta, n_k)
        u_bar of that root on the grid.
    coordinate_names : tuple of str
        Names of the mode components ('alpha'; 'h', 'alpha'; 'q_c', 'q_s'; 'q_0', 'q_0~').
    dof_names : tuple of str
        The blade degrees of freedom of the blade motion ('alpha' or 'h', 'alpha').
    blade_map : ndarray (len(dof_names), n) or "pair"
        How a mode moves the blades: amplitudes ``blade_map @ mode`` of the traveling wave
        exp(i(omega t + j beta)); "pair" for the standing-wave coordinates q_c cos j beta + q_s sin j beta.
    n_blades : int or None
    method : str
        "traveling-wave" or "standing-wave".
    u_bar_range : tuple
    parameters : dict
        The inputs that produced the result.
    divergence : ndarray of bool (n_beta,) or None
        True where the angle's lowest onset is a static divergence (k = 0, frequency 0: the quasi-steady
        stiffness K - 2 u_bar^2 A(0+, beta) is singular, docs/theory.md (D1)) rather than flutter; None
        when divergence was not checked.
    """

    beta: np.ndarray
    u_bar: np.ndarray
    k: np.ndarray
    frequency: np.ndarray
    mode: np.ndarray
    unstable_at_start: np.ndarray
    crossings: dict
    k_grid: np.ndarray
    damping: np.ndarray
    grid_u_bar: np.ndarray
    coordinate_names: tuple
    dof_names: tuple
    blade_map: object
    n_blades: int | None = None
    method: str = "traveling-wave"
    u_bar_range: tuple = (0.0, np.inf)
    parameters: dict = field(default_factory=dict)
    divergence: np.ndarray | None = None

    # ------------------------------------------------------------------ per angle
    @property
    def interblade_phase(self):
        """beta in (-pi, pi] (radians): negative for backward waves."""
        return np.atleast_1d(signed_beta(self.beta))

    @property
    def interblade_phase_deg(self):
        return np.rad2deg(self.interblade_phase)

    @property
    def wave_index(self):
        """r = N beta / (2 pi) mod N of every angle (-1 where beta is no wave of the rotor)."""
        return _index(self.beta, self.n_blades)

    @property
    def nodal_diameter(self):
        """min(r, N - r) of every angle (-1 where beta is no wave of the rotor)."""
        r = self.wave_index
        return np.where(r >= 0, np.minimum(r, (self.n_blades or 1) - r) % max(self.n_blades or 1, 1), -1)

    @property
    def direction(self):
        """"forward", "backward" or "standing" of every angle."""
        return np.atleast_1d(wave_direction(self.beta))

    @property
    def flutters(self):
        """True where the angle has an onset in range or is unstable at the start of the scan."""
        return np.isfinite(self.u_bar) | self.unstable_at_start

    # ------------------------------------------------------------------ the rotor's
    @property
    def critical_index(self):
        """Index of the angle with the lowest flutter speed (None if none has an onset in range)."""
        return None if np.all(np.isnan(self.u_bar)) else int(np.nanargmin(self.u_bar))

    def blade_vector(self, i):
        """The blade motion of angle ``i``'s mode, (N d,) interleaved (one blade when N is unknown)."""
        n = self.n_blades or 1
        j = np.arange(n)
        b = float(self.beta[i])
        if isinstance(self.blade_map, str):                     # "pair": q_c cos j beta + q_s sin j beta
            q_c, q_s = self.mode[i]
            return q_c * np.cos(j * b) + q_s * np.sin(j * b)
        v = np.asarray(self.blade_map) @ self.mode[i]
        return (np.exp(1j * j * b)[:, None] * v[None, :]).ravel()

    @property
    def critical(self):
        """The rotor's flutter point, a :class:`rotor_ss.FlutterResult` (the same fields as every route's)."""
        i = self.critical_index
        start = bool(np.any(self.unstable_at_start))
        neutral = tuple({"u_bar": float(u), "k": float(kk), "frequency": float(f), "onset": bool(o),
                         "beta": float(self.beta[b])}
                        for u, kk, f, o, b in zip(self.crossings["u_bar"], self.crossings["k"],
                                                  self.crossings["frequency"], self.crossings["onset"],
                                                  self.crossings["beta_index"]))
        if i is None:
            nan = float("nan")
            return FlutterResult(kind="unstable" if start else "stable", u_bar=nan, k=nan, frequency=nan,
                                 eigenvalue=complex(nan, nan), mode=None, blade_motion=None,
                                 traveling_wave_content=None, standing_wave_content=None, coordinate_names=None,
                                 method=self.method, u_bar_range=tuple(self.u_bar_range), neutral_points=neutral,
                                 unstable_at_start=start)
        kind = "divergence" if self.divergence is not None and self.divergence[i] else "flutter"
        return FlutterResult.from_blade_vector(
            kind, self.u_bar[i], 1j * self.frequency[i], self.mode[i], self.blade_vector(i), len(self.dof_names),
            self.method, self.u_bar_range, coordinate_names=self.coordinate_names, neutral_points=neutral,
            unstable_at_start=start, beta=self.beta[i])

    def plot(self, ax=None, title=None):
        """Flutter speed against interblade phase angle: :func:`rotor_ss.plot.flutter_points_plot`."""
        from ..plot import flutter_points_plot
        return flutter_points_plot(self, ax=ax, title=title)

    def __repr__(self):
        c = self.critical
        return (f"FlutterPoints(n_beta={self.beta.size}, method={self.method!r}, critical: u_bar={c.u_bar:.6g}, "
                f"interblade_phase_deg={c.interblade_phase_deg}, unstable_at_start={int(self.unstable_at_start.sum())})")


def _wave_name(beta, n_blades):
    text = f"beta = {np.rad2deg(beta):.4g} deg"
    r = int(_index(beta, n_blades))
    if r >= 0:
        nd = min(r, n_blades - r)
        text += f" ({nd} nodal diameter{'s' if nd != 1 else ''} {wave_direction(beta)})"
    return text


def build_points(scan, beta, k, x=0, *, coordinate_names, dof_names, blade_map, n_blades, method, parameters,
                 u_bar_range=(0.0, np.inf), stacklevel=3, static=None):
    """:class:`FlutterPoints` of case row ``x`` of a :func:`rotor_ss._determinant.scan_flutter` result.

    Warns (RuntimeWarning) for every angle unstable at the lowest speed of the scan, naming the wave, the
    speed and the damping. ``static`` = (u, mode): the lowest static divergence speed of every angle (nan
    where none) and its mode (:func:`rotor_ss._determinant.static_divergence`); an angle's onset is the lower
    of its divergence and its flutter.
    """
    cr = scan["crossings"]
    sel = cr["x"] == x
    ib, kk, lam, mode, onset = (cr["beta_index"][sel], cr["k"][sel], cr["lam"][sel], cr["mode"][sel],
                                cr["onset"][sel])
    speed = 1.0 / (kk * lam)
    lo, hi = u_bar_range
    inside = (speed >= lo) & (speed <= hi)
    ib, kk, lam, mode, onset, speed = (a[inside] for a in (ib, kk, lam, mode, onset, speed))
    order = np.argsort(speed, kind="stable")
    ib, kk, lam, mode, onset, speed = (a[order] for a in (ib, kk, lam, mode, onset, speed))
    n_beta, n = beta.size, scan["lam"].shape[-1] // 2
    v, fr, kf = (np.full(n_beta, np.nan) for _ in range(3))
    md = np.full((n_beta, n), np.nan + 0j)
    for j in np.flatnonzero(onset)[::-1]:             # lowest speed last, so it wins (a loop over the few onsets)
        i = ib[j]
        v[i], fr[i], kf[i], md[i] = speed[j], 1.0 / lam[j], kk[j], mode[j]
    start = np.asarray(scan["unstable_at_start"][x], dtype=bool)
    for i in np.flatnonzero(start):
        p = scan["start_lam"][x, i]
        warnings.warn(f"the {_wave_name(beta[i], n_blades)} wave is unstable already at the lowest speed of the "
                      f"scan, u_bar = {1.0 / (k[-1] * p.real):.4g} (k = {k[-1]:.4g}), damping -Im lam / Re lam = "
                      f"{-p.imag / p.real:.3g}; its later onsets and those of the other waves are kept (the flutter "
                      "point is the lowest onset): raise the largest k to scan lower speeds",
                      RuntimeWarning, stacklevel=stacklevel)
    lam_c = scan["lam_c"][x]
    with np.errstate(divide="ignore", invalid="ignore"):
        damping = -lam_c.imag / lam_c.real
        grid_u = 1.0 / (k[None, :] * lam_c.real)
    crossings = {"beta_index": ib, "k": kk, "u_bar": speed, "frequency": 1.0 / lam, "onset": onset}
    divergence = None
    if static is not None:
        u_s, x_s = static
        divergence = (u_s >= lo) & (u_s <= hi) & ~(u_s >= v)            # nan flutter speed: divergence wins
        v, fr, kf = np.where(divergence, u_s, v), np.where(divergence, 0.0, fr), np.where(divergence, 0.0, kf)
        md = np.where(divergence[:, None], x_s, md)
        found = np.flatnonzero((u_s >= lo) & (u_s <= hi))
        crossings = {"beta_index": np.concatenate([ib, found]), "k": np.concatenate([kk, np.zeros(found.size)]),
                     "u_bar": np.concatenate([speed, u_s[found]]),
                     "frequency": np.concatenate([1.0 / lam, np.zeros(found.size)]),
                     "onset": np.concatenate([onset, np.ones(found.size, dtype=bool)])}
        order = np.argsort(crossings["u_bar"], kind="stable")
        crossings = {key: value[order] for key, value in crossings.items()}
    return FlutterPoints(beta=np.asarray(beta, dtype=float), u_bar=v, k=kf, frequency=fr, mode=md,
                         unstable_at_start=start, crossings=crossings, k_grid=np.asarray(k, dtype=float),
                         damping=damping, grid_u_bar=grid_u, coordinate_names=tuple(coordinate_names),
                         dof_names=tuple(dof_names), blade_map=blade_map, n_blades=n_blades, method=method,
                         u_bar_range=(float(lo), float(hi)), parameters=dict(parameters), divergence=divergence)
