"""Report 001, Section 2: the single-degree-of-freedom traveling-wave criterion, eq. (4), (4a)-(4e)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._frozen import ReadOnly
from .._validate import complex_array, n_blades_of_wave_analysis, nonnegative_scalar, positive_scalar, real_array
from ..multiblade import nodal_diameter, wave_direction, wave_index

__all__ = ["SingleDofCriterion", "single_dof_criterion"]




@dataclass(frozen=True, eq=False)
class SingleDofCriterion(ReadOnly):
    """Report 001, eq. (4): the real and imaginary traveling-wave equations of one blade mode.

    Attributes
    ----------
    real : ndarray
        -omega^2 m + k - A_R (zero at flutter).
    imag : ndarray
        omega c - A_I: mechanical plus aerodynamic damping; = 0 flutter (4b),
        > 0 stable (4c), < 0 unstable (4d).
    frequency : ndarray
        omega^2 = k/m - A_R/m, eq. (4a) (NaN where k - A_R < 0: divergence).
    status : ndarray of int
        +1 stable, 0 flutter, -1 unstable (sign of ``imag`` with tolerance ``tol``).
    beta : ndarray or None
        Interblade phase angles along the last axis of the inputs.
    most_unstable : int or ndarray of int or None
        Index (last axis) of the phase angle that makes omega c - A_I most
        negative: the one that flutters first.
    wave_index : int or ndarray of int or None
        n = N beta / (2 pi) mod N of ``most_unstable``, eq. (4e) (needs n_blades).
    nodal_diameter : int or ndarray of int or None
        Its nodal diameter min(n, N - n); ``direction`` "forward", "backward" or "standing".
    """

    real: np.ndarray
    imag: np.ndarray
    frequency: np.ndarray
    status: np.ndarray
    beta: np.ndarray | None = None
    most_unstable: object = None
    wave_index: object = None
    n_blades: int | None = None

    @property
    def nodal_diameter(self):
        """min(n, N - n) of the most unstable phase angle (None without n_blades)."""
        return None if self.wave_index is None else nodal_diameter(self.beta[self.most_unstable], self.n_blades)

    @property
    def direction(self):
        """Direction of the most unstable phase angle's wave (None without beta)."""
        return None if self.most_unstable is None else wave_direction(self.beta[self.most_unstable])

    @property
    def stable(self):
        """True where omega c - A_I > 0 (report 001, (4c))."""
        return self.status > 0

    @property
    def unstable(self):
        """True where omega c - A_I < 0 (report 001, (4d))."""
        return self.status < 0


def single_dof_criterion(A, omega, mass, damping, stiffness, beta=None, n_blades=None, tol=0.0):
    """Single-degree-of-freedom traveling-wave flutter criterion (report 001, Section 2, eq. (4)).

    The blade equation m w'' + c w' + k w = f_j, eq. (1), with w_j = w0
    exp(i(omega t + j beta)), eq. (2), and airforce f_j = (A_R + i A_I) w0
    exp(i(omega t + j beta)), eq. (3), splits into

        real:  -omega^2 m + k - A_R = 0,      imag:  omega c - A_I = 0,

    so omega^2 = k/m - A_R/m (4a), and omega c - A_I = 0, > 0, < 0 is flutter,
    stable, unstable (4b)-(4d). The phase angle making omega c - A_I most
    negative flutters first, the wave n = N beta / (2 pi) of (4e) (nodal diameter min(n, N - n)).

    Parameters
    ----------
    A : array_like of complex
        Airforce coefficient A_R + i A_I per unit displacement (force units),
        for instance from cascade tests; any aerodynamic model gives it as
        pi rho omega^2 b^2 l l_h (bending, eq. (45)) or pi rho omega^2 b^4 l m_alpha
        (torsion, eq. (54)). If ``beta`` is given, its last axis runs over ``beta``.
    omega : array_like
        Frequency of oscillation (rad/s), > 0, broadcasting with ``A``.
    mass, damping, stiffness : float
        Blade m > 0, c >= 0, k > 0 of eq. (1).
    beta : array_like, optional
        Interblade phase angles (radians) along the last axis of ``A``.
    n_blades : int, optional
        Number of blades, for the nodal diameter of eq. (4e).
    tol : float
        |omega c - A_I| <= tol counts as the flutter boundary (4b).

    Returns
    -------
    SingleDofCriterion
    """
    A = complex_array("A", A)
    omega = real_array("omega", omega, minimum=0.0, strict=True, allowed="finite frequencies > 0 (rad/s)")
    m = positive_scalar("mass", mass)
    c = nonnegative_scalar("damping", damping)
    k = positive_scalar("stiffness", stiffness)
    tol = nonnegative_scalar("tol", tol)
    try:
        A, omega = np.broadcast_arrays(A, omega)
    except ValueError:
        raise ValueError(f"A and omega must broadcast together; got shapes {A.shape} and {omega.shape}") from None
    real = -omega**2 * m + k - A.real
    imag = omega * c - A.imag
    with np.errstate(invalid="ignore"):
        frequency = np.sqrt(np.where(k - A.real >= 0, (k - A.real) / m, np.nan))
    status = np.where(np.abs(imag) <= tol, 0, np.sign(imag)).astype(int)
    most = nd = None
    n_blades = n_blades_of_wave_analysis(n_blades)
    if beta is not None:
        beta = real_array("beta", beta, ndim=1, allowed="a 1-d array of interblade phase angles (radians)")
        if A.ndim == 0 or A.shape[-1] != beta.size:
            raise ValueError(f"the last axis of A must run over beta ({beta.size} angles); got A of shape {A.shape}")
        most = np.argmin(imag, axis=-1)
        most = int(most) if np.ndim(most) == 0 else most
        if n_blades is not None:
            nd = wave_index(beta[most], n_blades)
    return SingleDofCriterion(real=real, imag=imag, frequency=frequency, status=status, beta=beta,
                              most_unstable=most, wave_index=nd, n_blades=n_blades)
