"""The isolated airfoil: Theodorsen's C(k), C(p) and the coefficients of thesis (2-48); Possio's
compressible airfoil for mach > 0 (:mod:`rotor_ss.aero.possio`)."""

from __future__ import annotations

import numpy as np
from scipy import special

from .._validate import real_array
from .base import prepare_arguments
from .notation import coefficient_matrix, transfer_axis
from .possio import check_mach, possio_resolvable, possio_solve

__all__ = ["theodorsen", "theodorsen_laplace", "IsolatedAirfoil"]

#: |p| above which C(p) is its large-argument expansion (the next term is below 1e-19 there).
LARGE_P = 1e6
#: Largest k whose coefficients (growing like k^2) stay within double precision at any axis in
#: [-1e3, 1e3] chords; beyond, a ValueError names k.
K_MAX_FLOAT = 1e150


def _refuse_bool(name, value):
    if isinstance(value, (bool, np.bool_)) or (isinstance(value, np.ndarray) and value.dtype == bool):
        raise TypeError(f"{name} must be real numbers, not bool; got {value!r}")
    if value is None:
        raise TypeError(f"{name} must be real numbers; got None")
    return value


def theodorsen(k):
    """Theodorsen's function C(k) for harmonic motion exp(i omega t).

    C(k) = H1(k) / (H1(k) + i H0(k)), Hankel functions of the second kind
    (thesis report, notation list; report 001, Tables 2 and 4).

    Parameters
    ----------
    k : array_like
        Reduced frequency omega b / U, k >= 0.

    Returns
    -------
    ndarray of complex
        C(k) = F + i G, with C(0) = 1. Above k = 1e6 the large-argument
        expansion C = 1/2 - i/(8k) + 1/(16k^2) + O(k^-3) replaces the Hankel
        functions (they lose the i/(8k) to rounding there and overflow further
        out).
    """
    k = real_array("k", _refuse_bool("k", k), minimum=0.0,
                   allowed="finite and >= 0 (reduced frequency omega b / U)")
    out = np.ones(k.shape, dtype=complex)
    large = k > LARGE_P
    mid = (k > 0) & ~large
    # Exponentially scaled Hankel functions: the common factor cancels in the ratio.
    h1 = special.hankel2e(1, k[mid])
    h0 = special.hankel2e(0, k[mid])
    out[mid] = h1 / (h1 + 1j * h0)
    inv = 1.0 / k[large]
    out[large] = 0.5 + inv * inv / 16.0 - 0.125j * inv
    return out if out.ndim else complex(out)


def theodorsen_laplace(p):
    """Theodorsen's function continued to the Laplace variable p = s b / U.

    C(p) = K1(p) / (K0(p) + K1(p)), modified Bessel functions of the second
    kind on their principal branch (cut along the negative real axis), so that
    C(ik) = theodorsen(k) = H1(k) / (H1(k) + i H0(k)) and C(0) = 1.

    For |p| > 1e6 the large-argument expansion of K0 and K1 is used,
    C = 1/2 + 1/(8p) - 1/(16p^2) + O(p^-3) (the Bessel functions lose the
    1/(8p) term to rounding there and overflow further out).

    Parameters
    ----------
    p : array_like of complex
        Nondimensional Laplace variable; Re p >= 0 is the physical half plane.

    Returns
    -------
    ndarray of complex
    """
    if isinstance(p, (str, bytes)) or p is None or isinstance(p, (bool, np.bool_)) or (
            isinstance(p, np.ndarray) and p.dtype == bool):
        raise TypeError(f"p must be complex numbers (p = s b / U); got {p!r}")
    try:
        p = np.asarray(p, dtype=complex)
    except (TypeError, ValueError):
        raise TypeError(f"p must be complex numbers (p = s b / U); got {p!r}") from None
    if not np.all(np.isfinite(p)):
        raise ValueError(f"p must be finite complex numbers (p = s b / U); got {p!r}")
    out = np.ones(p.shape, dtype=complex)
    large = np.abs(p) > LARGE_P
    mid = (p != 0) & ~large
    k1 = special.kve(1, p[mid])
    k0 = special.kve(0, p[mid])
    out[mid] = k1 / (k0 + k1)
    inv = 1.0 / p[large]
    out[large] = 0.5 + inv / 8.0 - inv * inv / 16.0
    return out if out.ndim else complex(out)


class IsolatedAirfoil:
    """The isolated flat-plate airfoil as an aerodynamic model: Theodorsen (mach = 0) or Possio (mach > 0).

    ``coefficients`` returns the matrix of thesis (2-48) at ``mach = 0`` (report 001 Tables 2
    and 4 in Dugundji's notation) and Possio's compressible coefficients for 0 < mach < 1
    (:mod:`rotor_ss.aero.possio`, docs/theory.md (C4)-(C11); they tend to Theodorsen's as M -> 0
    like M^2 (times a slowly varying ln M), to Prandtl-Glauert's 1/sqrt(1 - M^2) times the incompressible steady values at
    k = 0, and at high k to piston theory, 2 pi A_A -> -4 i k / M). The interblade phase angle is
    ignored: an isolated airfoil has no neighbours.

    Parameters
    ----------
    mach : float
        Free-stream Mach number, 0 <= mach < 1 (default 0).
    """

    def __init__(self, mach=0.0):
        self.mach = check_mach(mach)

    def coefficients(self, k, beta=0.0, axis=0.0):
        """Coefficients [[A_A, A_B], [A_C, A_D]] about the axis eta.

        At mach = 0, thesis (2-48): with a = 2 eta - 1 (semichords aft of midchord), C = C(k)::

            A_A = k^2/2 - i k C
            A_B = a k^2/2 + i k/2 + C [1 + i (1/2 - a) k]
            A_C = a k^2/2 - i k (a + 1/2) C
            A_D = (1/8 + a^2) k^2/2 - i (1/2 - a) k/2 + (a + 1/2) C [1 + i k (1/2 - a)]

        For mach > 0, Possio's airfoil solved with the compressible kernel.

        Parameters
        ----------
        k : array_like
            Reduced frequency, >= 0 (at mach = 0 up to ``K_MAX_FLOAT``: the coefficients grow like
            k^2; for mach > 0 up to what the collocation resolves, see :func:`possio_resolvable`).
        beta : array_like
            Interblade phase angle (radians); ignored, but broadcast with ``k``.
        axis : float
            Elastic axis eta, fraction of chord aft of the leading edge.

        Returns
        -------
        ndarray of complex, shape broadcast(k, beta).shape + (2, 2)
        """
        k, _, eta = prepare_arguments(_refuse_bool("k", k), _refuse_bool("beta", beta), axis)
        self._check_k(k)
        if self.mach > 0.0:
            A, _ = self._possio(k)
            return transfer_axis(A, eta, 0.0) if eta != 0.0 else A
        a = 2.0 * eta - 1.0
        C = np.asarray(theodorsen(k))
        k2 = k * k
        A_A = 0.5 * k2 - 1j * k * C
        A_B = 0.5 * a * k2 + 0.5j * k + C * (1 + 1j * (0.5 - a) * k)
        A_C = 0.5 * a * k2 - 1j * k * (a + 0.5) * C
        A_D = (0.5 * (0.125 + a * a) * k2 - 0.5j * (0.5 - a) * k
               + (a + 0.5) * C * (1 + 1j * k * (0.5 - a)))
        out = coefficient_matrix(A_A, A_B, A_C, A_D)
        if not np.all(np.isfinite(out)):
            raise ValueError(f"the coefficients at k up to {np.max(k):.4g} and axis = {eta:g} overflow double "
                             "precision (they grow like k^2 and a^2 k^2): k must be smaller")
        return out

    def gust_coefficients(self, k, beta=0.0, axis=0.0):
        """Loads of a transverse gust convected with the flow, [G_L, G_M] (DESIGN.md, gusts).

        Upwash w0 exp(i(omega t - k x / b)), x from midchord; l = 2 pi rho U b w0 G_L (up),
        m / b = 2 pi rho U b w0 G_M (nose up about the axis eta, G_M moves as G_M + 2 eta G_L).
        At mach = 0, G_L is Sears' function S(k) = C(k)(J0(k) - i J1(k)) + i J1(k)
        (:func:`rotor_ss.sears`) acting at the quarter chord (G_M = -G_L / 2 about the leading
        edge); for mach > 0 the compressible (Possio) solution with the gust's right-hand side.

        Returns
        -------
        ndarray of complex, shape broadcast(k, beta).shape + (2,)
        """
        k, _, eta = prepare_arguments(_refuse_bool("k", k), _refuse_bool("beta", beta), axis)
        self._check_k(k)
        if self.mach > 0.0:
            _, G = self._possio(k)
        else:
            from .kussner import sears          # kussner imports this module: import at use
            S = sears(k)
            G = np.stack([S, -0.5 * S], axis=-1)
        G = np.array(G, dtype=complex)
        G[..., 1] += 2.0 * eta * G[..., 0]
        return G

    def _check_k(self, k):
        top = float(np.max(k)) if k.size else 0.0
        if self.mach > 0.0:
            limit = possio_resolvable(self.mach)
            if top > limit:
                raise ValueError(
                    f"k = {top:.6g} is beyond the reduced frequencies Possio's airfoil is resolved for at "
                    f"mach = {self.mach:g} (k <= {limit:.4g}: the wake and the upstream acoustic wavelength "
                    f"2 pi (1 - M) / (k M) need more Glauert modes than the solver's cap); at such k the "
                    f"loads approach piston theory, 2 pi A_A = -4 i k / M")
        elif top > K_MAX_FLOAT:
            raise ValueError(f"k must be <= {K_MAX_FLOAT:g}: the coefficients grow like k^2 and overflow double "
                             f"precision beyond; got k up to {top:.6g}")

    def _possio(self, k):
        """Possio's (A, G) about the leading edge at the array k, one solve per distinct k."""
        uk, inv = np.unique(k.ravel(), return_inverse=True)
        A, G = possio_solve(uk, self.mach)
        return A[inv].reshape(k.shape + (2, 2)), G[inv].reshape(k.shape + (2,))

    def __repr__(self):
        return "IsolatedAirfoil()" if self.mach == 0.0 else f"IsolatedAirfoil(mach={self.mach:g})"
