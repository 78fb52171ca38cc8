"""Transient (Pade) standing-wave airloads, thesis (2-15)-(2-42) and Appendix A.

Per interblade phase angle beta the mean part A-bar and the half-difference
part A-double-bar of the traveling-wave coefficients (thesis (2-10)) are
represented by real coefficients and lag terms in the nondimensional Laplace
variable s = s' b / U:

    P(s)       = B2 s^2 + B1 s + B0 + sum_l G_l s / (s + g_l)
    P_tilde(s) = B2~ s^2 + B1~ s + B0~ + sum_l G~_l s / (s + g_l)

so that, by (2-19) and Appendix C (C-8)-(C-12),

    A-bar(k) = P(ik),   A-double-bar(k) = -i P_tilde(ik),
    A+(k) = P(ik) - i P_tilde(ik),   A-(k) = P(ik) + i P_tilde(ik).

Every coefficient is a real 2x2 matrix [[A, B], [C, D]] (the four types of
(2-28)-(2-33)). The lag roots g_l are shared by the four types and by the
tilde terms: each lag is one augmented state per coordinate, (2-16), (2-24).
"""

from __future__ import annotations

import dataclasses
import warnings
from dataclasses import dataclass, field

import numpy as np

from . import _fitting
from ._frozen import freeze
from ._validate import (WorkLimitError, check_axis, choice, flag, integer, nonnegative_scalar, positive_scalar,
                        real_array)
from ._warnings import AcousticResonanceWarning, FitRangeWarning
from .aero.notation import transfer_axis
from .multiblade import fold_beta, phase_angles, wrap_beta

__all__ = ["TransientAero", "fit_transient", "fit_transient_many", "transient_from_rational_theodorsen",
           "JONES_THEODORSEN", "THESIS_THEODORSEN"]

TWO_PI = 2.0 * np.pi

#: R.T. Jones's two-lag approximation C(p) = 1 - .165 p/(p + .0455) - .335 p/(p + .3), as
#: (numerator, denominator) polynomial coefficients in p, highest power first.
JONES_THEODORSEN = (tuple(float(v) for v in np.polyadd(np.polymul([1.0, 0.0455], [1.0, 0.3]),
                                     np.polyadd(np.polymul([-0.165, 0.0], [1.0, 0.3]),
                                                np.polymul([-0.335, 0.0], [1.0, 0.0455])))),
                    tuple(float(v) for v in np.polymul([1.0, 0.0455], [1.0, 0.3])))
#: The thesis's rough approximation C(p) = (.55 p + .15)/(p + .15) (Table 5, second half).
THESIS_THEODORSEN = ((0.55, 0.15), (1.0, 0.15))

_MATRIX_FIELDS = ("B2", "B1", "B0", "B2_tilde", "B1_tilde", "B0_tilde")
_LAG_FIELDS = ("G", "G_tilde")


@dataclass(frozen=True, eq=False)
class TransientAero:
    """Transient standing-wave coefficients for a set of interblade phase angles.

    Attributes
    ----------
    beta : ndarray, shape (n_beta,)
        Interblade phase angles (radians), each in [0, 2 pi). For every
        stored angle A-bar = (A(beta) + A(-beta))/2 and A-double-bar =
        (A(beta) - A(-beta))/2 (2-10), so the angles beta and 2 pi - beta hold
        the same standing-wave pair with the tilde terms of opposite sign;
        :meth:`select` finds either.
    B2, B1, B0 : ndarray, shape (n_beta, 2, 2)
        Mean-part coefficients (virtual mass, damping, stiffness), thesis (2-15).
    G : ndarray, shape (n_beta, n_lag, 2, 2)
        Lag residues of the mean part.
    g : ndarray, shape (n_beta, n_lag)
        Lag roots (> 0 for a stable lag; 0 only where the residues vanish).
    B2_tilde, B1_tilde, B0_tilde : ndarray, shape (n_beta, 2, 2)
    G_tilde : ndarray, shape (n_beta, n_lag, 2, 2)
        Half-difference (tilde) coefficients, sharing the lag roots ``g``.
    axis : float
        Axis eta the moments are taken about (fraction of chord aft of the
        leading edge).
    k_range : tuple of float
        Reduced-frequency range the coefficients were fitted over; models
        warn (:class:`FitRangeWarning`) when used outside it.
    method : str
        How the coefficients were obtained ("three-point", "least-squares",
        "table", "rational", ...).
    max_error, rms_error : float or None
        Largest and RMS absolute error of the fit over its range, where known.
    info : dict
        Anything else the fit reports (per-beta errors, the k grid, ...), read-only.

    Every array (and ``info``) is read-only: a fit can be shared (``Case.fit()`` caches them).
    """

    beta: np.ndarray
    B2: np.ndarray
    B1: np.ndarray
    B0: np.ndarray
    G: np.ndarray
    g: np.ndarray
    B2_tilde: np.ndarray
    B1_tilde: np.ndarray
    B0_tilde: np.ndarray
    G_tilde: np.ndarray
    axis: float = 0.0
    k_range: tuple = (0.0, 1.0)
    method: str = "table"
    max_error: float | None = None
    rms_error: float | None = None
    info: dict = field(default_factory=dict)

    def __post_init__(self):
        beta = wrap_beta(real_array("beta", self.beta, ndim=1,
                                    allowed="a 1-d array of finite phase angles (radians)"))
        n = beta.size
        object.__setattr__(self, "beta", beta)
        for name in _MATRIX_FIELDS:
            arr = real_array(name, getattr(self, name))
            if arr.shape != (n, 2, 2):
                raise ValueError(f"{name} must have shape (n_beta, 2, 2) = {(n, 2, 2)}; got {arr.shape}")
            object.__setattr__(self, name, arr)
        g = real_array("g", self.g, minimum=0.0, allowed="finite lag roots >= 0")
        if g.ndim != 2 or g.shape[0] != n:
            raise ValueError(f"g must have shape (n_beta, n_lag) with n_beta = {n}; got {g.shape}")
        object.__setattr__(self, "g", g)
        for name in _LAG_FIELDS:
            arr = real_array(name, getattr(self, name))
            if arr.shape != (n, g.shape[1], 2, 2):
                raise ValueError(f"{name} must have shape (n_beta, n_lag, 2, 2) = {(n, g.shape[1], 2, 2)}; "
                                 f"got {arr.shape}")
            object.__setattr__(self, name, arr)
        zero_root = (g == 0) & (self.lag_active(range(2), range(2)))
        if np.any(zero_root):
            raise ValueError("a lag with root g = 0 must have zero residues G and G_tilde (it would be a pure "
                             "integrator); check g")
        k_range = tuple(float(v) for v in real_array("k_range", self.k_range, minimum=0.0, ndim=1))
        if len(k_range) != 2 or k_range[1] < k_range[0]:
            raise ValueError(f"k_range must be (k_min, k_max) with k_min <= k_max; got {self.k_range!r}")
        object.__setattr__(self, "k_range", k_range)
        object.__setattr__(self, "axis", check_axis(self.axis, "axis"))
        freeze(self)                          # arrays and info read-only: a cached fit can be shared safely

    # ------------------------------------------------------------------ shape
    @property
    def n_beta(self):
        """Number of interblade phase angles."""
        return self.beta.size

    @property
    def n_lag(self):
        """Number of lag terms per phase angle."""
        return self.g.shape[1]

    def lag_active(self, rows=(0, 1), cols=(0, 1)):
        """Boolean (n_beta, n_lag): lag l at beta has a nonzero residue in the given entries.

        The torsion model asks ``lag_active([1], [1])`` (type D alone); a lag
        whose residues vanish there adds no state.
        """
        rows, cols = list(rows), list(cols)
        sub = lambda a: a[:, :, rows][:, :, :, cols]  # noqa: E731
        return np.any(sub(self.G) != 0, axis=(2, 3)) | np.any(sub(self.G_tilde) != 0, axis=(2, 3))

    # ----------------------------------------------------------- construction
    @classmethod
    def from_table(cls, beta, B2, B1, B0, G=None, g=None, B2_tilde=None, B1_tilde=None,
                   B0_tilde=None, G_tilde=None, *, axis=0.0, k_range=(0.0, 1.0), beta_deg=False,
                   method="table"):
        """Enter published coefficients (thesis Tables 1, 2, 5, 11).

        Parameters
        ----------
        beta : array_like, shape (n_beta,)
            Phase angles, radians (degrees with ``beta_deg=True``), in [0, pi].
        B2, B1, B0, B2_tilde, B1_tilde, B0_tilde : array_like
            Shape (n_beta, 2, 2) for all four types, or shape (n_beta,) for a
            torsion-only table (type D, as Table 11): the value fills the
            [1, 1] entry and the others are zero. Tilde terms default to zero.
        G, G_tilde : array_like, optional
            Shape (n_beta, n_lag, 2, 2) or (n_beta, 2, 2) (one lag); for a
            torsion-only table (n_beta,) or (n_beta, n_lag).
        g : array_like, optional
            Lag roots, shape (n_beta,) (one lag) or (n_beta, n_lag).
        axis : float
            Axis of the table (Tables 1, 2, 5: leading edge, 0; Table 11: 0.5).
        k_range : (float, float)
            Range the published fit covers (the thesis fits 0 <= k <= 1).
        """
        beta = real_array("beta", beta, ndim=1)
        if beta_deg:
            beta = np.deg2rad(beta)
        n = beta.size
        torsion = np.ndim(B0) == 1

        def matrix(name, value):
            if value is None:
                return np.zeros((n, 2, 2))
            arr = real_array(name, value)
            if torsion and arr.shape == (n,):
                out = np.zeros((n, 2, 2))
                out[:, 1, 1] = arr
                return out
            if arr.shape != (n, 2, 2):
                raise ValueError(f"{name} must have shape ({n},) (type D) or ({n}, 2, 2); got {arr.shape}")
            return arr

        if g is None:
            if G is not None or G_tilde is not None:
                raise ValueError("G or G_tilde given without lag roots g")
            g_arr = np.zeros((n, 0))
        else:
            g_arr = real_array("g", g, minimum=0.0)
            g_arr = g_arr.reshape(n, 1) if g_arr.shape == (n,) else g_arr
            if g_arr.ndim != 2 or g_arr.shape[0] != n:
                raise ValueError(f"g must have shape ({n},) or ({n}, n_lag); got {g_arr.shape}")
        n_lag = g_arr.shape[1]

        def lag(name, value):
            if value is None:
                return np.zeros((n, n_lag, 2, 2))
            arr = real_array(name, value)
            if torsion and arr.shape in ((n,), (n, n_lag)):
                out = np.zeros((n, n_lag, 2, 2))
                out[:, :, 1, 1] = arr.reshape(n, n_lag)
                return out
            if arr.shape == (n, 2, 2) and n_lag == 1:
                return arr[:, None]
            if arr.shape != (n, n_lag, 2, 2):
                raise ValueError(f"{name} must have shape ({n}, {n_lag}, 2, 2); got {arr.shape}")
            return arr

        return cls(beta=beta, B2=matrix("B2", B2), B1=matrix("B1", B1), B0=matrix("B0", B0),
                   G=lag("G", G), g=g_arr, B2_tilde=matrix("B2_tilde", B2_tilde),
                   B1_tilde=matrix("B1_tilde", B1_tilde), B0_tilde=matrix("B0_tilde", B0_tilde),
                   G_tilde=lag("G_tilde", G_tilde), axis=axis, k_range=k_range, method=method)

    def replace(self, **changes):
        """A copy with some fields replaced (``dataclasses.replace``)."""
        return dataclasses.replace(self, **changes)

    # ------------------------------------------------------------- evaluation
    def laplace(self, s):
        """P(s) and P_tilde(s) for complex nondimensional s = s' b / U.

        Returns
        -------
        P, P_tilde : ndarray of complex, shape (n_beta, len(s), 2, 2)
        """
        s = np.atleast_1d(np.asarray(s, dtype=complex))
        if s.ndim != 1 or not np.all(np.isfinite(s)):
            raise ValueError(f"s must be a finite 1-d array of complex numbers; got {s!r}")
        s_ = s[None, :, None, None]
        with np.errstate(invalid="ignore", divide="ignore"):
            lag = s[None, None, :] / (s[None, None, :] + self.g[:, :, None])      # (n_beta, n_lag, n_s)
        # a lag with root g = 0 has zero residues (checked in __post_init__); drop its 0/0 at s = 0
        lag = np.where(self.g[:, :, None] == 0, 0.0, lag)
        P = (self.B2[:, None] * s_**2 + self.B1[:, None] * s_ + self.B0[:, None]
             + np.einsum("blij,bls->bsij", self.G, lag))
        Pt = (self.B2_tilde[:, None] * s_**2 + self.B1_tilde[:, None] * s_ + self.B0_tilde[:, None]
              + np.einsum("blij,bls->bsij", self.G_tilde, lag))
        return P, Pt

    def standing_wave(self, k, warn=True):
        """A-bar(k) = P(ik) and A-double-bar(k) = -i P_tilde(ik), thesis (2-19).

        Returns
        -------
        A_bar, A_dbar : ndarray of complex, shape (n_beta, len(k), 2, 2)
        """
        k = real_array("k", k, minimum=0.0, ndim=(0, 1), allowed="finite and >= 0 (reduced frequency)")
        k = np.atleast_1d(k)
        if warn:
            self.check_k(k)
        P, Pt = self.laplace(1j * k)
        return P, -1j * Pt

    def approximate(self, k, warn=True):
        """Traveling-wave coefficients rebuilt from the standing-wave ones.

        A+(k) = P(ik) - i P_tilde(ik) and A-(k) = P(ik) + i P_tilde(ik),
        thesis (2-19) with (2-10) and Appendix C (C-5)-(C-12).

        Parameters
        ----------
        k : float or array_like, shape (n_k,)
            Reduced frequencies, >= 0.

        Returns
        -------
        A_plus, A_minus : ndarray of complex, shape (n_beta, len(k), 2, 2)
            Coefficients of the forward wave (+beta) and the backward wave (-beta).
        """
        A_bar, A_dbar = self.standing_wave(k, warn=warn)
        return A_bar + A_dbar, A_bar - A_dbar

    def check_k(self, k, what="reduced frequency"):
        """Warn (FitRangeWarning) if any k lies outside ``k_range``."""
        k = np.asarray(k, dtype=float)
        lo, hi = self.k_range
        tol = 1e-9 * max(1.0, hi)
        outside = (k < lo - tol) | (k > hi + tol)
        if np.any(outside):
            bad = k[outside]
            where = f"{bad.min():.4g}" if bad.min() == bad.max() else f"{bad.min():.4g}..{bad.max():.4g}"
            warnings.warn(f"{what} k = {where} lies outside the range "
                          f"[{lo:g}, {hi:g}] that the transient coefficients ({self.method}) were fitted over",
                          FitRangeWarning, stacklevel=3)
            return False
        return True

    # ----------------------------------------------------------- manipulation
    def transfer_axis(self, axis):
        """The same coefficients about another axis (formulas after thesis (2-33)).

        The transfer is linear, so it applies to B2, B1, B0, G and the tilde
        terms alike; the lag roots are unchanged.
        """
        axis = check_axis(axis, "axis")
        if axis == self.axis:
            return self
        changes = {name: transfer_axis(getattr(self, name), axis, self.axis)
                   for name in _MATRIX_FIELDS + _LAG_FIELDS}
        return self.replace(axis=axis, **changes)

    def index_of(self, beta, atol=1e-6):
        """Indices and tilde signs of the stored angles matching ``beta``.

        An angle is looked up as stored (modulo 2 pi); failing that, as
        2 pi - beta, the same standing-wave pair seen from the backward wave:
        the coefficients of 2 pi - beta with the tilde terms negated (A+ and A-
        swap).

        Returns
        -------
        index : ndarray of int
        sign : ndarray of float (+1 or -1)

        Raises
        ------
        ValueError
            If an angle is not among ``self.beta`` (within ``atol`` radians).
        """
        beta = wrap_beta(real_array("beta", beta))
        flat = np.atleast_1d(beta).ravel()

        def nearest(target):
            diff = np.abs(np.angle(np.exp(1j * (target[:, None] - self.beta[None, :]))))
            idx = np.argmin(diff, axis=1)
            return idx, diff[np.arange(target.size), idx] <= atol

        idx, same = nearest(flat)
        idx_mirror, mirror = nearest(TWO_PI - flat)
        use_mirror = ~same & mirror
        idx = np.where(use_mirror, idx_mirror, idx)
        sign = np.where(use_mirror, -1.0, 1.0)
        missing = ~same & ~mirror
        if np.any(missing):
            have = ", ".join(f"{d:g}" for d in np.rad2deg(self.beta))
            need = ", ".join(f"{d:g}" for d in np.rad2deg(flat[missing]))
            raise ValueError(f"the transient coefficients have no interblade phase angle {need} deg "
                             f"(they hold {have} deg); fit at the rotor's angles 2 pi r / N, or use "
                             f".interpolate(beta)")
        return idx.reshape(np.shape(beta)), sign.reshape(np.shape(beta))

    def select(self, beta, atol=1e-6):
        """Coefficients at the requested angles (see :meth:`index_of`), as a new object whose
        ``beta`` are the requested angles (modulo 2 pi)."""
        idx, sign = self.index_of(beta, atol)
        idx, sign = np.atleast_1d(idx), np.atleast_1d(sign)
        folded = wrap_beta(np.atleast_1d(real_array("beta", beta)).ravel())
        changes = {name: getattr(self, name)[idx] for name in ("B2", "B1", "B0", "G", "g")}
        for name in ("B2_tilde", "B1_tilde", "B0_tilde"):
            changes[name] = getattr(self, name)[idx] * sign[:, None, None]
        changes["G_tilde"] = self.G_tilde[idx] * sign[:, None, None, None]
        return self.replace(beta=folded, **changes)

    def interpolate(self, beta):
        """Linear interpolation of every coefficient and lag root in beta.

        This is how the thesis made Table 11 (N = 9 angles) from Table 2
        (multiples of 36 deg). The interpolation runs over the angles folded
        into [0, pi] (an angle beyond pi is the backward wave of 2 pi - beta,
        tilde terms negated); ``beta`` must lie within that folded range. The
        result holds the requested angles (modulo 2 pi).
        """
        beta = wrap_beta(real_array("beta", beta, ndim=1))
        folded = np.where(beta > np.pi, TWO_PI - beta, beta)
        src = self.select(fold_beta(self.beta))          # distinct stored angles in [0, pi]
        order = np.argsort(src.beta)
        grid = src.beta[order]
        if np.any(folded < grid[0] - 1e-12) or np.any(folded > grid[-1] + 1e-12):
            raise ValueError(f"beta must lie within the stored range [{np.rad2deg(grid[0]):g}, "
                             f"{np.rad2deg(grid[-1]):g}] deg (folded into [0, 180]) to interpolate; got "
                             f"{np.rad2deg(beta)!r} deg")
        sign = np.where(beta > np.pi + 1e-12, -1.0, 1.0)

        def interp(name):
            arr = getattr(src, name)[order]
            flat = arr.reshape(grid.size, -1)
            cols = [np.interp(folded, grid, flat[:, c]) for c in range(flat.shape[1])]
            out = np.stack(cols, axis=-1).reshape((folded.size,) + arr.shape[1:])
            if name.endswith("_tilde"):
                out = out * sign.reshape((-1,) + (1,) * (out.ndim - 1))
            return out

        changes = {name: interp(name) for name in _MATRIX_FIELDS + _LAG_FIELDS + ("g",)}
        return self.replace(beta=beta, method=f"{self.method}, interpolated", **changes)

    def __repr__(self):
        deg = ", ".join(f"{d:g}" for d in np.round(np.rad2deg(self.beta), 4))
        return (f"TransientAero(beta=[{deg}] deg, n_lag={self.n_lag}, axis={self.axis:g}, "
                f"k_range={self.k_range}, method={self.method!r})")


_METHODS = ("least-squares", "three-point", "rational")
#: The options of each method of :func:`fit_transient`.
_OPTIONS = {"least-squares": ("lags", "k_max", "k", "k_min", "n_k", "weights", "exact_static", "tilde_mass", "g_bounds",
                              "root_ratio", "g_init"),
            "three-point": ("k_max", "tilde_mass", "k_points", "g0", "g0_from", "g0_max", "b2_from", "k_check"),
            "rational": ("C", "k_range")}


#: Smallest top of a fitted grid: below it the grid holds no frequency a lag root could be fitted to (the
#: normal equations underflow; k_max = 1e-300 raised numpy's LinAlgError).
K_MAX_FLOOR = 1e-8


def _k_grid(options, k_max_default=1.0):
    """The reduced-frequency grid of the least-squares fit from k, or k_min, k_max, n_k."""
    k = options.pop("k", None)
    k_min = options.pop("k_min", None)
    k_max = options.pop("k_max", None)
    n_k = options.pop("n_k", None)
    if k is not None:
        if k_min is not None or k_max is not None or n_k is not None:
            raise ValueError("give either the grid k or k_min, k_max, n_k, not both")
        k = real_array("k", k, minimum=0.0, ndim=1,
                       allowed="a 1-d grid of finite reduced frequencies >= 0")
        k = np.unique(k)
        if k.size < 2 or k[-1] < K_MAX_FLOOR:
            raise ValueError(f"k must hold at least two distinct reduced frequencies, the largest >= {K_MAX_FLOOR:g}; "
                             f"got {k!r}")
        return k
    k_min = 0.0 if k_min is None else nonnegative_scalar("k_min", k_min)
    k_max = k_max_default if k_max is None else float(real_array(
        "k_max", k_max, minimum=K_MAX_FLOOR, ndim=0, allowed=f"finite and >= {K_MAX_FLOOR:g} (top of the fitted grid)"))
    if k_max <= k_min:
        raise ValueError(f"k_max must exceed k_min = {k_min:g}; got k_max = {k_max:g}")
    n_k = 41 if n_k is None else integer("n_k", n_k, minimum=2)
    return np.linspace(k_min, k_max, n_k)


def _weights(weights, n_k):
    """Weights per k (n_k,) or per k and type (n_k, 2, 2) -> (n_k, 8) (same weight for both parts)."""
    if weights is None:
        return np.ones((n_k, 8))
    w = real_array("weights", weights, minimum=0.0, strict=True,
                   allowed="finite and > 0, shape (n_k,) or (n_k, 2, 2)")
    if w.shape == (n_k,):
        return np.repeat(w[:, None], 8, axis=1)
    if w.shape == (n_k, 2, 2):
        flat = np.stack([w[:, i, j] for i, j in _fitting.TYPE_ENTRIES], axis=-1)
        return np.concatenate([flat, flat], axis=-1)
    raise ValueError(f"weights must have shape (n_k,) = ({n_k},) or (n_k, 2, 2) = ({n_k}, 2, 2); got {w.shape}")


def _build(beta, flat, axis, k_range, method, errors, info):
    """TransientAero from flattened coefficients (n_beta, 8) / (n_beta, n_lag, 8)."""
    B2, B2t = _fitting.unflatten(flat["B2"])
    B1, B1t = _fitting.unflatten(flat["B1"])
    B0, B0t = _fitting.unflatten(flat["B0"])
    G, Gt = _fitting.unflatten(flat["G"])
    info = dict(info)
    if errors is not None:
        info.update({key: value for key, value in errors.items() if key not in ("max_error", "rms_error")})
    return TransientAero(beta=beta, B2=B2, B1=B1, B0=B0, G=G, g=flat["g"], B2_tilde=B2t, B1_tilde=B1t,
                         B0_tilde=B0t, G_tilde=Gt, axis=axis, k_range=k_range, method=method,
                         max_error=None if errors is None else errors["max_error"],
                         rms_error=None if errors is None else errors["rms_error"], info=info)


def _fit_least_squares(aeros, beta, axis, options, caught=None):
    """method="least-squares" of :func:`fit_transient` for one or more models on the same grid: each model is
    sampled, the roots of all of them are optimized in one batched call (bit for bit what one model at a time
    gives: the problems are independent) and each fit is built. Returns a list of TransientAero."""
    lags = integer("lags", options.pop("lags", 3), minimum=1, maximum=6)
    k = _k_grid(options)
    weights = _weights(options.pop("weights", None), k.size)
    static = flag("exact_static", options.pop("exact_static", True))
    tilde_mass = flag("tilde_mass", options.pop("tilde_mass", True))
    k_max = float(k[-1])
    g_bounds = options.pop("g_bounds", None)
    if g_bounds is None:
        g_bounds = (0.01 * k_max, 10.0 * k_max)
    g_bounds = real_array("g_bounds", g_bounds, minimum=0.0, strict=True, ndim=1,
                          allowed="(g_min, g_max), finite and > 0")
    if g_bounds.size != 2 or not g_bounds[0] < g_bounds[1]:
        raise ValueError(f"g_bounds must be (g_min, g_max) with 0 < g_min < g_max; got {g_bounds!r}")
    ratio = float(real_array("root_ratio", options.pop("root_ratio", 1.2), minimum=1.0, strict=True, ndim=0,
                             allowed="a finite number > 1 (smallest ratio of neighbouring lag roots)"))
    g_init = options.pop("g_init", None)
    if g_init is not None:
        g_init = real_array("g_init", g_init, minimum=0.0, strict=True, allowed="finite lag roots > 0")
        g_init = np.broadcast_to(g_init, (beta.size, lags)) if g_init.ndim <= 1 else g_init
        if g_init.shape != (beta.size, lags):
            raise ValueError(f"g_init must have shape (lags,) = ({lags},) or (n_beta, lags) = "
                             f"({beta.size}, {lags}); got {g_init.shape}")
    _no_more(options, "least-squares")
    if static and not np.any(k == 0):
        raise ValueError(f"exact_static=True fixes B0 = A-bar(0) and needs k = 0 in the grid; the grid spans "
                         f"k = {k[0]:g}..{k[-1]:g}. Include k = 0 (k_min=0) or pass exact_static=False")
    # each fitted function has B2, B1, (B0) and one residue per lag; its data are the real and imaginary
    # parts at every k (the imaginary part at k = 0 is zero whatever the coefficients)
    unknowns = 2 + (not static) + lags
    equations = 2 * k.size - int(np.any(k == 0))
    if equations <= unknowns:
        raise ValueError(f"k must hold more reduced frequencies for lags={lags}: each coefficient has {unknowns} "
                         f"unknowns and the grid of {k.size} frequencies gives {equations} real equations "
                         f"(a fit without redundancy matches any data); use at least "
                         f"{(unknowns + 2 + int(np.any(k == 0))) // 2} frequencies")
    data = []
    for i, aero in enumerate(aeros):
        with warnings.catch_warnings(record=caught is not None) as record:
            if caught is not None:
                warnings.simplefilter("always")
            data.append(_fitting.flatten_parts(*_fitting.sample_standing_wave(aero, k, beta, axis)))
        if caught is not None:
            caught[i].extend(record)
    n = beta.size
    flat_all = _fitting.least_squares_fit(k, np.concatenate(data), lags, weights, tilde_mass, static,
                                          tuple(g_bounds), None if g_init is None else np.tile(g_init, (len(aeros), 1)),
                                          ratio)
    fits = []
    for i, (aero, d) in enumerate(zip(aeros, data)):
        flat = {name: value[i * n:(i + 1) * n] for name, value in flat_all.items()}
        fitted = _fitting.evaluate(k, flat["B2"], flat["B1"], flat["B0"], flat["G"], flat["g"])
        errors = _fitting.fit_errors(k, d, fitted)
        info = {"k": k, "lags": lags, "exact_static": static, "tilde_mass": tilde_mass,
                "g_bounds": tuple(float(v) for v in g_bounds), "optimizer": flat["reports"], "aero": repr(aero)}
        fits.append(_build(beta, flat, axis, (float(k[0]), k_max), "least-squares", errors, info))
    return fits


def _no_more(options, method):
    if options:
        raise TypeError(f"fit_transient(method={method!r}) got unexpected option(s) "
                        f"{', '.join(sorted(options))}")


def fit_transient(aero, beta, axis=0.0, method="least-squares", *, lags=None, k_max=None, k=None, k_min=None,
                  n_k=None, weights=None, exact_static=None, tilde_mass=None, g_bounds=None, root_ratio=None,
                  g_init=None, k_points=None, g0=None, g0_from=None, g0_max=None, b2_from=None, k_check=None, C=None,
                  k_range=None):
    """Fit transient standing-wave coefficients to an aerodynamic model, thesis (2-19).

    Per interblade phase angle the mean part A-bar and the half-difference part
    A-double-bar of the model's traveling-wave coefficients, (2-10) with A+ at +beta
    and A- at -beta, are fitted by (2-18): A-bar(k) = P(ik), A-dbar(k) = -i P~(ik),
    for all four types [[A, B], [C, D]] at once, with lag roots shared by the
    four types and by the tilde terms (one augmented state per lag and
    coordinate, (2-16), (2-24)).

    Parameters
    ----------
    aero : aerodynamic model
        Anything with ``coefficients(k, beta, axis)`` (``WhiteheadCascade``,
        ``IsolatedAirfoil``, ``TabulatedAero``, ...).
    beta : float or array_like, shape (n,)
        Interblade phase angles, radians, reduced modulo 2 pi; the fit holds
        them in the order given (n_beta = n). An angle in (pi, 2 pi) fits the
        same standing-wave pair as 2 pi - beta, with the tilde terms negated
        (A+ and A- swap); fitting the angles 2 pi r / N for r = 0..floor(N/2)
        is enough for an N-bladed rotor (``TransientAero.select`` finds the
        others).
    axis : float
        Axis eta (fraction of chord aft of the leading edge) of the moments.
    method : {"least-squares", "three-point", "rational"}
        "least-squares" (the default): a Roger-type multi-lag fit, converged
        with its default 3 lags (largest error 3e-4 for the thesis's cascade,
        against 1.7e-2 for the three-point fit, whose flutter speed is 3.7 % off);
        "three-point": the thesis's Appendix A, by name, to reproduce the thesis's
        tables; "rational": isolated airfoil only, exact coefficients from a
        rational C(p) given as ``C=(numerator, denominator)`` (see
        :func:`transient_from_rational_theodorsen`).

    Each option below belongs to one method (or two, as marked); giving an
    option of another method is a TypeError.

    lags : int, 1..6
        (least-squares) Number of lag roots per phase angle. Default 3.
    k_max : float
        (least-squares, three-point) The top of the fitted range: the grid's
        k_max (least squares), the last fit point k2 of (A7), (A9)
        (three-point, replacing the last of ``k_points``). Default 1, the
        thesis's range 0 <= k <= 1.
    k : array_like, optional
        (least-squares) The reduced-frequency grid fitted; default
        ``linspace(k_min, k_max, n_k)``.
    k_min, n_k : float, int
        (least-squares) Default 0 and 41.
    weights : array_like, shape (n_k,) or (n_k, 2, 2), optional
        (least-squares) Positive weights per frequency (and type); both parts
        of a type get the same weight. Default uniform.
    exact_static : bool
        (least-squares) Fix B0 = A-bar(0) and B0~ = Re(i A-dbar(0)) exactly
        (static stiffness exact, as (A5)); needs k = 0 in the grid. Default True.
    tilde_mass : bool
        (least-squares, three-point) Fit B2~ (least-squares default True) or
        hold it at 0 (three-point default False, as the thesis's Tables 2 and 11).
    g_bounds : (float, float)
        (least-squares) Band of the lag roots; default (0.01, 10) k_max.
    root_ratio : float
        (least-squares) Smallest ratio of neighbouring roots, default 1.2
        (coalescing roots fit a double pole with huge residues of opposite sign).
    g_init : array_like, shape (lags,) or (n, lags), optional
        (least-squares) Starting roots, tried beside the built-in multi-start
        (the lowest residual is kept, so a good guess can only help).
    k_points : (0, k1, k2)
        (three-point) Fit points; default (0, .1, 1) as the thesis.
    g0 : float or array_like, optional
        (three-point) The lag root per phase angle (0: no lag); default by the
        rule of ``g0_from``.
    g0_from : {"mean", "A", "B", "C", "D"}
        (three-point) Rule for g0 when not given: "mean" (default) averages the
        (A12) roots of the four types of A-bar that are finite and in
        (0, ``g0_max``]; a letter takes that type's (A12) root (the type then
        satisfies all of (A5)-(A9)). No admissible root: no lag (g0 = 0,
        G = 0), as the thesis's beta = 0 rows.
    g0_max : float
        (three-point) Largest admissible root, default k2: a root above the
        fitted band acts like extra B1, B2 there.
    b2_from : {"A7", "A13"}
        (three-point) "A7" (default): B2 from (A7) alone (the k2 real part
        exact, (A6) left over); this is what reproduces the printed Tables 1,
        2 and 5, and it is far more accurate for the isolated airfoil, whose
        (A12) roots differ much between types. "A13": Appendix A as printed,
        B2 from the sum of (A6) and (A7); with one root shared by four types
        the sum carries the residual of (A6), 100 [A_R(.1) - A_R(0)], into B2
        (up to 0.04 off Tables 1, 2 and 2.5 off Table 5).
    k_check : array_like
        (three-point) Grid the reported errors are measured on; default
        ``linspace(0, k2, 41)``.
    C : (numerator, denominator)
        (rational) Polynomial coefficients of the rational C(p), highest
        power first (required).
    k_range : (float, float)
        (rational) Range the user's C(p) is meant for; default (0, 1).


    Returns
    -------
    TransientAero
        With ``k_range`` the fitted range, ``max_error`` / ``rms_error`` the
        largest and RMS absolute error of the traveling-wave coefficients A+
        and A- over the fitted (three-point: ``k_check``) grid, all four
        types, and ``info`` the per-beta detail: ``max_error_per_beta``,
        ``rms_error_per_beta``, ``max_error_per_type`` (n, 2, 2),
        ``max_error_bar`` and ``max_error_dbar`` (n, 2, 2), the grid ``k``;
        three-point: the (A12) roots ``a12_roots``, ``a12_roots_tilde``
        (n, 2, 2); least-squares: the optimizer reports.

    Notes
    -----
    *three-point* (Appendix A, with the scanning errors of (A12) and (A14)
    corrected): per type B0 from (A5), G from (A11), B2 from (A7) (or (A13)),
    B1 from (A14), at one root g0 per phase angle. The thesis picked g0 "by
    trial and error"; the "mean" rule reproduces its printed roots (Tables 1
    and 2 within 0.005, Table 5's 0.130 as 0.133). The tilde part uses the
    same root (the thesis's "g0-tilde set to zero": no second lag state);
    with B2~ = 0 it has three unknowns for the five equations: B0~ from
    (A5), B1~ and G~ by least squares on (A6)-(A9).

    *least-squares*: a Roger-type fit by variable projection. For given roots
    g_l the coefficients B2, B1, (B0), G_l and their tilde counterparts of all
    eight fitted functions follow from one linear least-squares problem in the
    real and imaginary parts at s = ik; the roots, in log g, kept in
    ``g_bounds`` and ``root_ratio`` apart, minimize the weighted residual of
    that projection: a bounded Levenberg-Marquardt with Golub and Pereyra's
    Jacobian, run on every phase angle from four starting points at once (one
    batched linear-algebra call per iteration), the best start kept.
    For the thesis's cascade (s/c = 1, stagger 45 deg, midchord, N = 9,
    0 <= k <= 1) the largest error is about 6e-3 with one lag, 8e-4 with two
    and 3e-4 with three (``benchmarks/fits.py``), against 1.7e-2 for the
    three-point fit.

    Raises
    ------
    ValueError
        Bad options (lags outside 1..6, a grid without k = 0 while
        ``exact_static``, k_points not starting at 0), or a model returning
        non-finite or misshapen data.
    TypeError
        ``aero`` without a ``coefficients`` method; unknown options.

    Examples
    --------
    >>> import numpy as np, rotor_ss as rs
    >>> cas = rs.WhiteheadCascade(gap_chord=1.0, stagger_deg=45.0)
    >>> fit = rs.fit_transient(cas, 2 * np.pi * np.arange(5) / 9, axis=0.5,
    ...                        method="least-squares", lags=2)
    >>> fit.n_beta, fit.n_lag, fit.max_error < 1e-3
    (5, 2, True)
    """
    method = choice("method", method, _METHODS)
    beta = phase_angles(beta)
    axis = check_axis(axis, "axis")
    given = {name: value for name, value in (
        ("lags", lags), ("k_max", k_max), ("k", k), ("k_min", k_min), ("n_k", n_k), ("weights", weights),
        ("exact_static", exact_static), ("tilde_mass", tilde_mass), ("g_bounds", g_bounds), ("root_ratio", root_ratio),
        ("g_init", g_init), ("k_points", k_points), ("g0", g0), ("g0_from", g0_from), ("g0_max", g0_max),
        ("b2_from", b2_from), ("k_check", k_check), ("C", C), ("k_range", k_range)) if value is not None}
    foreign = sorted(set(given) - set(_OPTIONS[method]))
    if foreign:
        owners = {name: [m for m, names in _OPTIONS.items() if name in names] for name in foreign}
        raise TypeError(f"fit_transient(method={method!r}) does not take "
                        + ", ".join(f"{n} (an option of method={' or '.join(repr(m) for m in owners[n])})"
                                    for n in foreign))
    options = dict(given)
    if method in ("least-squares", "three-point"):
        with warnings.catch_warnings():
            # sampling next to a cusp is no fault of its own; whether the fit follows it is checked below
            warnings.simplefilter("ignore", AcousticResonanceWarning)
            if method == "least-squares":
                fit, = _fit_least_squares([aero], beta, axis, options)
            else:
                fit = _fit_three_point(aero, beta, axis, options)
        return _with_resonances(aero, fit)
    from .aero.theodorsen import IsolatedAirfoil
    if not isinstance(aero, IsolatedAirfoil):
        raise TypeError(f"method='rational' derives the coefficients of Theodorsen's isolated airfoil (2-48) "
                        f"from a rational C(p); it does not apply to {aero!r}. Use 'least-squares' or "
                        f"'three-point'")
    if "C" not in options:
        raise TypeError("fit_transient(method='rational') needs C=(numerator, denominator), a rational "
                        "approximation of Theodorsen's C(p); see transient_from_rational_theodorsen")
    numerator, denominator = options.pop("C")
    k_range = options.pop("k_range", (0.0, 1.0))
    return transient_from_rational_theodorsen(numerator, denominator, axis=axis, beta=beta, k_range=k_range)


MAX_MODELS = 10_000     # models per fit_transient_many call


def fit_transient_many(aeros, beta, axis=0.0, **options):
    """Least-squares transient fits of many aerodynamic models on one grid, with one batched optimizer call.

    ``fit_transient_many(models, beta, axis, **options)[i]`` is ``fit_transient(models[i], beta, axis,
    method="least-squares", **options)``, the same numbers bit for bit: the roots of every model, phase angle
    and starting point are independent least-squares problems, and the batched Levenberg-Marquardt of
    :func:`fit_transient` iterates them side by side. What a batch saves is the optimizer's per-iteration
    overhead (a flutter map over geometry fits hundreds of cascades).

    Parameters
    ----------
    aeros : sequence of aerodynamic models
        Each anything :func:`fit_transient` takes.
    beta, axis
        As :func:`fit_transient`, shared by all models.
    **options
        The options of ``fit_transient(method="least-squares")`` (``lags``, ``k``, ``weights``, ...).

    Returns
    -------
    tuple of TransientAero
        In the order of ``aeros``. Each fit's ``info["warnings"]`` holds the warnings of its own
        sampling and resonance check ("Category: message"); they are also issued, model by model.
    """
    aeros = list(aeros) if isinstance(aeros, (list, tuple)) else None
    if not aeros:
        raise TypeError("aeros must be a non-empty list or tuple of aerodynamic models")
    if len(aeros) > MAX_MODELS:
        raise WorkLimitError(f"aeros holds {len(aeros)} models, more than {MAX_MODELS} in one call; split it")
    beta = phase_angles(beta)
    axis = check_axis(axis, "axis")
    foreign = sorted(set(options) - set(_OPTIONS["least-squares"]))
    if foreign:
        raise TypeError(f"fit_transient_many does not take {', '.join(foreign)} (the options of "
                        "fit_transient(method='least-squares') only)")
    caught = [[] for _ in aeros]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", AcousticResonanceWarning)       # as fit_transient: checked below
        fits = _fit_least_squares(aeros, beta, axis, {n: v for n, v in options.items() if v is not None}, caught)
    out = []
    for aero, fit, record in zip(aeros, fits, caught):
        with warnings.catch_warnings(record=True) as more:
            warnings.simplefilter("always")
            fit = _with_resonances(aero, fit)
        record = [w for w in record if not issubclass(w.category, AcousticResonanceWarning)] + list(more)
        for w in record:
            warnings.warn(w.message, w.category, stacklevel=2)
        out.append(fit.replace(info={**fit.info, "warnings": tuple(f"{w.category.__name__}: {w.message}"
                                                                   for w in record)}))
    return tuple(out)


def _with_resonances(aero, fit):
    """The fit with ``info["resonances"]``: the acoustic resonances of the fitted standing-wave pairs inside
    its k range where its error exceeds 1e-3, each named in an AcousticResonanceWarning
    (:func:`rotor_ss.fit_resonance_check`, docs/theory.md (C22)); () for a model without resonances."""
    if getattr(aero, "acoustic_resonances", None) is None:
        return fit
    from .resonance import crossed_resonances, warn_crossed
    crossed = crossed_resonances(aero, fit)
    warn_crossed(fit, crossed, stacklevel=3)          # at the caller of fit_transient
    return fit.replace(info={**fit.info, "resonances": crossed})


def transient_from_rational_theodorsen(numerator=THESIS_THEODORSEN[0], denominator=THESIS_THEODORSEN[1], *,
                                       axis=0.0, beta=0.0, k_range=(0.0, 1.0)):
    """Isolated-airfoil transient coefficients derived exactly from a rational C(p), thesis (2-48).

    Theodorsen's airloads (2-43), (2-44) with C(k) replaced by a rational
    approximation C(p) = N(p)/D(p) of the Laplace variable p = s b / U are
    exactly of the form (2-18): B2 p^2 + B1 p + B0 + sum_l G_l p/(p + g_l), with
    one lag per root -g_l of D (partial fractions; the algebra is in
    ``rotor_ss._fitting.rational_theodorsen_coefficients``). Nothing is fitted.

    Parameters
    ----------
    numerator, denominator : sequence of float
        Polynomial coefficients of N and D in p, highest power first; deg N <=
        deg D, the roots of D real, negative and simple. Default: the thesis's
        C(p) = (.55 p + .15)/(p + .15) (Table 5, second half, ``THESIS_THEODORSEN``);
        ``JONES_THEODORSEN`` holds R.T. Jones's
        C(p) = 1 - .165 p/(p + .0455) - .335 p/(p + .3).
    axis : float
        Axis eta (fraction of chord aft of the leading edge); a = 2 eta - 1.
    beta : float or array_like
        Phase angles to label the result with (an isolated airfoil has no
        neighbours: the same coefficients at every angle, tilde terms zero).
    k_range : (float, float)
        Range the user's C(p) is meant for (used for FitRangeWarning).

    Returns
    -------
    TransientAero
        ``method="rational"``; ``info`` holds C0 = C(0) and the lag form
        C(p) = C0 + sum c_l p/(p + g_l) (``c``, ``g``).

    Examples
    --------
    >>> import rotor_ss as rs
    >>> fit = rs.transient_from_rational_theodorsen((0.55, 0.15), (1.0, 0.15))
    >>> round(float(fit.B1[0, 0, 0]), 3), round(float(fit.G[0, 0, 0, 0]), 4), float(fit.g[0, 0])
    (-0.55, -0.0675, 0.15)
    """
    num = real_array("numerator", numerator, ndim=1, allowed="polynomial coefficients of N(p), highest first")
    den = real_array("denominator", denominator, ndim=1,
                     allowed="polynomial coefficients of D(p), highest first")
    num_t, den_t = np.trim_zeros(num, "f"), np.trim_zeros(den, "f")
    if den_t.size < 2:
        raise ValueError(f"denominator must be a polynomial of degree >= 1 in p (each root is one lag); "
                         f"got {denominator!r}")
    if num_t.size > den_t.size:
        raise ValueError(f"C(p) must be proper: degree of numerator {num_t.size - 1} exceeds that of the "
                         f"denominator {den_t.size - 1}")
    axis = check_axis(axis, "axis")
    beta = phase_angles(beta)
    C0, c, g = _fitting.rational_lags(num_t, den_t)
    B2, B1, B0, G = _fitting.rational_theodorsen_coefficients(C0, c, g, axis)
    n = beta.size
    rep = lambda a: np.broadcast_to(a, (n,) + a.shape).copy()  # noqa: E731
    zeros = np.zeros((n, 2, 2))
    return TransientAero(beta=beta, B2=rep(B2), B1=rep(B1), B0=rep(B0), G=rep(G), g=rep(g),
                         B2_tilde=zeros, B1_tilde=zeros.copy(), B0_tilde=zeros.copy(),
                         G_tilde=np.zeros((n,) + G.shape), axis=axis, k_range=tuple(k_range),
                         method="rational",
                         info={"C0": C0, "c": c, "g": g, "numerator": tuple(num_t), "denominator": tuple(den_t)})


def _fit_three_point(aero, beta, axis, options):
    """method="three-point" of :func:`fit_transient` (thesis Appendix A)."""
    k_points = real_array("k_points", options.pop("k_points", (0.0, 0.1, 1.0)), minimum=0.0, ndim=1,
                          allowed="three finite reduced frequencies 0 = k0 < k1 < k2")
    if "k_max" in options:
        k_max = positive_scalar("k_max", options.pop("k_max"), allowed="finite and > 0 (the last fit point k2)")
        if k_points.size == 3 and k_max <= k_points[1]:
            raise ValueError(f"k_max (the last fit point k2 of (A7), (A9)) must exceed k1 = {k_points[1]:g}; "
                             f"got {k_max:g}")
        k_points = np.array([0.0, k_points[1], k_max]) if k_points.size == 3 else k_points
    if k_points.size != 3 or k_points[0] != 0 or not 0 < k_points[1] < k_points[2]:
        raise ValueError(f"k_points must be three reduced frequencies (0, k1, k2) with 0 < k1 < k2: (A5) "
                         f"fits B0 at k = 0; got {k_points!r}")
    k1, k2 = float(k_points[1]), float(k_points[2])
    g0 = options.pop("g0", None)
    g0_from = choice("g0_from", options.pop("g0_from", "mean"), ("mean", "A", "B", "C", "D"))
    g0_max = options.pop("g0_max", None)
    g0_max = k2 if g0_max is None else positive_scalar("g0_max", g0_max)
    tilde_mass = flag("tilde_mass", options.pop("tilde_mass", False))
    b2_from = choice("b2_from", options.pop("b2_from", "A7"), ("A7", "A13"))
    k_check = options.pop("k_check", None)
    k_check = (np.linspace(0.0, k2, 41) if k_check is None else
               np.unique(real_array("k_check", k_check, minimum=0.0, ndim=1,
                                    allowed="a 1-d grid of reduced frequencies >= 0")))
    if k_check.size == 0:
        raise ValueError("k_check must hold at least one reduced frequency (the grid the errors are measured on)")
    if g0 is not None:
        g0 = real_array("g0", g0, minimum=0.0, ndim=(0, 1),
                        allowed="a lag root >= 0 (0: no lag) or one per phase angle")
        g0 = np.broadcast_to(g0, beta.shape).copy() if g0.ndim == 0 or g0.size == 1 else g0
        if g0.shape != beta.shape:
            raise ValueError(f"g0 must be a scalar or have one root per phase angle, "
                             f"shape {beta.shape}; got {g0.shape}")
    _no_more(options, "three-point")
    k_all = np.unique(np.concatenate([k_points, k_check]))
    A_bar, A_dbar = _fitting.sample_standing_wave(aero, k_all, beta, axis)
    data_all = _fitting.flatten_parts(A_bar, A_dbar)
    pick = np.searchsorted(k_all, k_points)
    data = data_all[:, pick]
    roots = _fitting.a12_roots(data, k1, k2)
    rule = "given" if g0 is not None else g0_from
    if g0 is None:
        g0 = _fitting.choose_g0(roots, g0_from, g0_max)
    flat = _fitting.three_point_fit(data, k1, k2, g0, tilde_mass, b2_from)
    fitted = _fitting.evaluate(k_check, flat["B2"], flat["B1"], flat["B0"], flat["G"], flat["g"])
    errors = _fitting.fit_errors(k_check, data_all[:, np.searchsorted(k_all, k_check)], fitted)
    a12_bar, a12_dbar = _fitting.unflatten(roots)
    info = {"k": k_check, "k_points": tuple(float(v) for v in k_points), "g0_rule": rule,
            "a12_roots": a12_bar, "a12_roots_tilde": a12_dbar, "tilde_mass": tilde_mass, "b2_from": b2_from,
            "aero": repr(aero)}
    return _build(beta, flat, axis, (0.0, k2), "three-point", errors, info)
