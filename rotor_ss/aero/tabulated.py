"""Aerodynamic coefficients (and, optionally, gust loads) from a user table (CFD or cascade-test data)."""

from __future__ import annotations

import numpy as np
from scipy.interpolate import RegularGridInterpolator

from .._validate import choice, flag, real_array
from .base import check_axis, prepare_arguments, transfer_gust_axis
from .notation import transfer_axis

__all__ = ["TabulatedAero"]

TWO_PI = 2.0 * np.pi


class TabulatedAero:
    """Coefficients interpolated on a (k, beta) grid.

    Parameters
    ----------
    k : array_like, shape (n_k,)
        Strictly increasing reduced frequencies, >= 0.
    beta : array_like, shape (n_beta,)
        Strictly increasing interblade phase angles (radians). If the grid
        spans a whole period (``beta[-1] - beta[0] >= 2 pi`` within 1e-9, or
        ``periodic=True`` with the last point one period minus a step), any
        beta is accepted; otherwise beta is reduced modulo 2 pi into the grid's
        range and must fall inside it.
    A : array_like of complex, shape (n_k, n_beta, 2, 2)
        Coefficients [[A_A, A_B], [A_C, A_D]] about ``axis``.
    axis : float
        Axis eta of the table (fraction of chord aft of the leading edge).
    method : {"linear", "cubic"}
        Interpolation in k and beta (``scipy.interpolate.RegularGridInterpolator``).
    periodic : bool
        Treat the beta grid as one period sampled without its end point
        (e.g. 0, 2 pi/N, ..., 2 pi (N-1)/N); the first column is repeated at
        beta[0] + 2 pi.
    G : array_like of complex, shape (n_k, n_beta, 2), optional
        Gust loads [G_L, G_M] on the same grid (a transverse gust convected
        with the flow, upwash w0 exp(i(omega t - k x / b) + i j beta) with x
        from midchord; l = 2 pi rho U b w0 G_L, m / b = 2 pi rho U b w0 G_M,
        moment about ``gust_axis``), interpolated like ``A``. Without it
        :meth:`gust_coefficients` raises a TypeError and ``has_gust_data`` is
        False.
    gust_axis : float, optional
        Axis eta of the G table's moment; default ``axis``.

    Examples
    --------
    >>> import numpy as np, rotor_ss as rs
    >>> k = np.linspace(0, 1, 11); beta = np.linspace(0, 2*np.pi, 13)
    >>> table = rs.IsolatedAirfoil().coefficients(k[:, None], beta[None, :])
    >>> aero = rs.TabulatedAero(k, beta, table)
    >>> aero.coefficients(0.55, 1.0).shape
    (2, 2)
    """

    def __init__(self, k, beta, A, axis=0.0, method="linear", periodic=False, G=None, gust_axis=None):
        k = real_array("k", k, minimum=0.0, ndim=1, allowed="a 1-d grid of finite reduced frequencies >= 0")
        beta = real_array("beta", beta, ndim=1, allowed="a 1-d grid of finite phase angles in radians")
        for name, grid in (("k", k), ("beta", beta)):
            if grid.size < 2 or np.any(np.diff(grid) <= 0):
                raise ValueError(f"{name} must be strictly increasing with at least 2 points; got {grid!r}")
        A = np.asarray(A, dtype=complex)
        if A.shape != (k.size, beta.size, 2, 2):
            raise ValueError(f"A must have shape (len(k), len(beta), 2, 2) = {(k.size, beta.size, 2, 2)}; "
                             f"got {A.shape}")
        if not np.all(np.isfinite(A)):
            raise ValueError("A must be finite; the table holds NaN or infinite entries")
        self.method = choice("method", method, ("linear", "cubic"))
        if method == "cubic" and min(k.size, beta.size) < 4:
            raise ValueError(f"method='cubic' needs at least 4 points in k and in beta; the grid has {k.size} "
                             f"and {beta.size}. Use method='linear' or a finer grid")
        self.axis = check_axis(axis)
        if G is not None:
            if isinstance(G, (str, bytes)):
                raise TypeError(f"G must be an array of complex gust loads [G_L, G_M]; got {G!r}")
            try:
                G = np.asarray(G, dtype=complex)
            except (TypeError, ValueError):
                raise TypeError(f"G must be an array of complex gust loads [G_L, G_M]; got {G!r}") from None
            if G.shape != (k.size, beta.size, 2):
                raise ValueError(f"G must have shape (len(k), len(beta), 2) = {(k.size, beta.size, 2)} "
                                 f"([G_L, G_M] per grid point); got {G.shape}")
            if not np.all(np.isfinite(G)):
                raise ValueError("G must be finite; the gust table holds NaN or infinite entries")
        self.gust_axis = self.axis if gust_axis is None else check_axis(gust_axis)
        if flag("periodic", periodic):
            beta = np.append(beta, beta[0] + TWO_PI)
            A = np.concatenate([A, A[:, :1]], axis=1)
            if G is not None:
                G = np.concatenate([G, G[:, :1]], axis=1)
            if np.any(np.diff(beta) <= 0):
                raise ValueError("periodic=True needs the beta grid to span less than one period")
        self.k = k
        self.beta = beta
        self.full_period = beta[-1] - beta[0] >= TWO_PI - 1e-9
        self._interp = RegularGridInterpolator((k, beta), A.reshape(k.size, beta.size, 4),
                                               method=method, bounds_error=False, fill_value=None)
        self._gust_interp = (None if G is None else
                             RegularGridInterpolator((k, beta), G, method=method, bounds_error=False,
                                                     fill_value=None))
        self._resonances = None          # the source model's acoustic_resonances (from_model)

    @classmethod
    def from_model(cls, aero, k, beta, axis=0.0, method="linear", periodic=False, refine_resonances=True,
                   n_refine=6, gust=False):
        """Tabulate an aerodynamic model on a (k, beta) grid, refined near its acoustic resonances.

        A compressible row's coefficients have a square-root cusp in k at every acoustic resonance
        (docs/theory.md (C16), (C19)); a table interpolates it well only with points close to it.
        With ``refine_resonances`` the k grid gets, for every resonance k_r of every grid angle
        (``aero.acoustic_resonances``), the points k_r and k_r (1 +- d) for ``n_refine``
        relative distances d from 1e-4 to 0.1 (geometric), within the grid's range. The table
        keeps the model's ``acoustic_resonances``, so that fits of it know where the cusps are.

        Parameters
        ----------
        aero : AeroModel
            Any model with ``coefficients(k, beta, axis)``.
        k, beta, axis, method, periodic
            As the constructor (the table is made about ``axis``).
        refine_resonances : bool
        n_refine : int
            Relative distances per side of each resonance (1..20).
        gust : bool
            Also tabulate the model's ``gust_coefficients`` (the table then answers them too).

        Returns
        -------
        TabulatedAero
        """
        import warnings

        from .._validate import aero_model, integer
        from .._warnings import AcousticResonanceWarning
        aero = aero_model(aero)
        k = np.unique(real_array("k", k, minimum=0.0, ndim=1, allowed="a 1-d grid of finite reduced frequencies >= 0"))
        beta = real_array("beta", beta, ndim=1, allowed="a 1-d grid of finite phase angles in radians")
        n_refine = integer("n_refine", n_refine, minimum=1, maximum=20)
        if not isinstance(refine_resonances, (bool, np.bool_)):
            raise TypeError(f"refine_resonances must be True or False; got {refine_resonances!r}")
        finder = getattr(aero, "acoustic_resonances", None)
        if refine_resonances and finder is not None and k.size >= 2:
            d = np.geomspace(1e-4, 0.1, n_refine)
            extra = []
            for b in beta:
                for kr in np.atleast_1d(finder(float(b), float(k[-1]))):
                    extra.append(kr * np.concatenate([1.0 - d, [1.0], 1.0 + d]))
            if extra:
                pts = np.concatenate(extra)
                k = np.unique(np.concatenate([k, pts[(pts >= k[0]) & (pts <= k[-1])]]))
        if not isinstance(gust, (bool, np.bool_)):
            raise TypeError(f"gust must be True or False; got {gust!r}")
        if gust and not callable(getattr(aero, "gust_coefficients", None)):
            raise TypeError(f"gust=True needs a model with gust_coefficients(k, beta, axis); {aero!r} has none")
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", AcousticResonanceWarning)    # the cusps are sampled on purpose
            A = np.asarray(aero.coefficients(k[:, None], beta[None, :], axis=axis))
            G = np.asarray(aero.gust_coefficients(k[:, None], beta[None, :], axis=axis)) if gust else None
        table = cls(k, beta, A, axis=axis, method=method, periodic=periodic, G=G)
        table._resonances = finder
        return table

    def acoustic_resonances(self, beta, k_max, modes=False):
        """The source model's acoustic resonances (:meth:`from_model`); none for a user table."""
        if self._resonances is None:
            return (np.empty(0), np.empty(0, dtype=int)) if modes else np.empty(0)
        try:
            return self._resonances(beta, k_max, modes=modes)
        except TypeError:
            if modes:
                raise
            return self._resonances(beta, k_max)

    @property
    def has_gust_data(self):
        """Whether the table carries gust loads (a ``G`` table); see :func:`rotor_ss.has_gust_coefficients`."""
        return self._gust_interp is not None

    def _points(self, k, beta):
        """Grid points (k, beta wrapped into the table's range) for the interpolators, checked."""
        lo, hi = self.k[0], self.k[-1]
        outside = (k < lo - 1e-12) | (k > hi + 1e-12)
        if np.any(outside):
            raise ValueError(f"k must lie in the table's range [{lo:g}, {hi:g}]; got {_outside(k[outside])}")
        b0 = self.beta[0]
        beta_w = b0 + np.mod(beta - b0, TWO_PI)
        # points a hair below b0 wrap to b0 + 2 pi; bring them back
        beta_w = np.where(np.isclose(beta_w, b0 + TWO_PI, atol=1e-12, rtol=0) & ~self.full_period, b0, beta_w)
        outside = beta_w > self.beta[-1] + 1e-12
        if np.any(outside):
            raise ValueError(f"beta (mod 2 pi) must lie in the table's range [{b0:g}, {self.beta[-1]:g}] rad; "
                             f"got {_outside(beta[outside])} rad")
        return np.stack([np.clip(k, lo, hi), np.clip(beta_w, b0, self.beta[-1])], axis=-1).reshape(-1, 2)

    def coefficients(self, k, beta=0.0, axis=0.0):
        """Interpolated coefficients, shape broadcast(k, beta).shape + (2, 2).

        Raises
        ------
        ValueError
            If a k lies outside the table's k range or a beta (reduced modulo
            2 pi) outside its beta range.
        """
        k, beta, eta = prepare_arguments(k, beta, axis)
        out = self._interp(self._points(k, beta)).reshape(k.shape + (2, 2))
        if eta != self.axis:
            out = transfer_axis(out, eta, self.axis)
        return out

    def gust_coefficients(self, k, beta=0.0, axis=0.0):
        """Interpolated gust loads [G_L, G_M] about ``axis``, shape broadcast(k, beta).shape + (2,).

        Raises
        ------
        TypeError
            If the table was built without a ``G`` table.
        ValueError
            If a k or beta lies outside the table's range.
        """
        if self._gust_interp is None:
            raise TypeError(f"{self!r} carries no gust data: build it with TabulatedAero(k, beta, A, G=...), "
                            "G of shape (len(k), len(beta), 2) holding [G_L, G_M]")
        k, beta, eta = prepare_arguments(k, beta, axis)
        out = self._gust_interp(self._points(k, beta)).reshape(k.shape + (2,))
        return transfer_gust_axis(out, eta, self.gust_axis)

    def __repr__(self):
        gust = ", with gust data" if self.has_gust_data else ""
        return (f"TabulatedAero(k=[{self.k[0]:g}..{self.k[-1]:g}] ({self.k.size}), "
                f"beta=[{self.beta[0]:g}..{self.beta[-1]:g}] ({self.beta.size}), axis={self.axis:g}{gust})")


def _outside(values):
    """The values outside a table's range, for an error message."""
    if values.size == 1:
        return f"{values[0]:g}"
    return f"{values.size} values outside it, from {values.min():g} to {values.max():g}"
