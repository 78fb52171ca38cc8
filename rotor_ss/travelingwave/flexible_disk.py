"""Traveling-wave flutter of report 001 (Dugundji), Part B: flexible disks, Sections 9-11.

On a flexible disk (and with shrouds) the blades are coupled structurally as
well as aerodynamically. Each nodal diameter n has two standing-wave modes
q_1, q_2 (cos and sin disk modes); at blade j (eq. (68))

    w_j / b = h0 cos(beta j) q_1 + h0 sin(beta j) q_2
    alpha_j = (alpha_c cos beta j + alpha_s sin beta j) q_1 + (alpha_c sin beta j - alpha_s cos beta j) q_2,

with h0, alpha_c, alpha_s from a vibration analysis of the blade-disk
assembly (64)-(67). The traveling wave q_1 = q_0 e^{i omega t},
q_2 = i q_0 e^{i omega t} (73) moves every blade as
w = b h0 q_0 e^{i(omega t + beta j)}, alpha = alpha_0 q_0 e^{i(omega t + beta j - phi)}
(74), (76), with the structural coupling angle phi of (75)-(77a). Its
aerodynamic coefficient A-bar (84) and damping zeta_A = -A-bar_I / (2 mu)
(88) decide flutter, zeta_S + zeta_A < 0 (48). The two-mode analysis
(90)-(94) lets the flutter mode depart from the vacuum mode (:func:`disk_mode_flutter` of one
or two modes).

Conventions as the rest of ``rotor_ss.travelingwave``: Dugundji's l_h, l_alpha, m_h, m_alpha
are (2 / k^2) times the toolkit's coefficients about the elastic axis;
h positive up, alpha nose up.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._determinant import dugundji_matrix, scan_flutter
from .._validate import (aero_model, check_axis, check_u_bar_range, finite_scalar, integer, interblade_phases, k_grid,
                         n_blades_of_wave_analysis, nonnegative_scalar, positive_scalar, real_array, scalar_or_pair)
from ..flutter import aerodynamic_damping
from .points import build_points

__all__ = [
    "DiskMode", "structural_coupling_angle", "disk_mode_shapes", "disk_mode_coefficient",
    "disk_mode_coefficient_imag", "disk_mode_damping", "disk_mode_flutter",
]


def structural_coupling_angle(alpha_c, alpha_s):
    """Twist amplitude alpha_0 and structural coupling angle phi (report 001, eqs. (75)-(77a)).

    alpha_c = alpha_0 cos phi, alpha_s = alpha_0 sin phi (75), so
    alpha_0 = sqrt(alpha_c^2 + alpha_s^2) and phi = arctan(alpha_s / alpha_c)
    in the quadrant of (77a): (+, +) 0 to 90 deg, (-, +) 90 to 180 deg,
    (+, -) 0 to -90 deg, (-, -) -90 to -180 deg (the scan lost the last two
    rows; they follow from (75)). Computed with arctan2.

    Parameters
    ----------
    alpha_c, alpha_s : array_like
        Modal twists of eq. (64).

    Returns
    -------
    alpha_0 : ndarray
    phi : ndarray
        Radians, in (-pi, pi]; 0 where alpha_0 = 0.
    """
    ac = real_array("alpha_c", alpha_c)
    as_ = real_array("alpha_s", alpha_s)
    return np.hypot(ac, as_), np.arctan2(as_, ac)


@dataclass(frozen=True)
class DiskMode:
    """One standing-wave mode pair of a nodal diameter: h0, alpha_c, alpha_s of report 001, eq. (64).

    Attributes
    ----------
    h0 : float
        Bending deflection at the elastic axis over the semichord b.
    alpha_c, alpha_s : float
        Twist in phase with cos beta j and with sin beta j per unit q_1.
    """

    h0: float
    alpha_c: float = 0.0
    alpha_s: float = 0.0

    def __post_init__(self):
        for name in ("h0", "alpha_c", "alpha_s"):
            object.__setattr__(self, name, finite_scalar(name, getattr(self, name)))
        if self.h0 == 0 and self.alpha_c == 0 and self.alpha_s == 0:
            raise ValueError("a DiskMode needs h0, alpha_c or alpha_s nonzero")

    @classmethod
    def from_polar(cls, h0, alpha_0, phi):
        """Mode from alpha_0 and the structural coupling angle phi (radians), eq. (75)."""
        a0 = finite_scalar("alpha_0", alpha_0)
        ph = finite_scalar("phi", phi)
        return cls(h0, a0 * np.cos(ph), a0 * np.sin(ph))

    @property
    def alpha_0(self):
        """sqrt(alpha_c^2 + alpha_s^2), eq. (77)."""
        return float(np.hypot(self.alpha_c, self.alpha_s))

    @property
    def phi(self):
        """Structural coupling angle (radians), eqs. (77), (77a)."""
        return float(np.arctan2(self.alpha_s, self.alpha_c))

    @property
    def vector(self):
        """Traveling-wave amplitudes (w/b, alpha) per unit q_0: (h0, alpha_0 e^{-i phi}), eqs. (74), (76), (78)."""
        return np.array([self.h0, self.alpha_c - 1j * self.alpha_s])


def _mode(value, name="mode"):
    if isinstance(value, DiskMode):
        return value
    if np.ndim(value) == 1 and np.shape(value) == (3,):
        return DiskMode(*value)
    raise TypeError(f"{name} must be a DiskMode or a tuple (h0, alpha_c, alpha_s); got {value!r}")


def disk_mode_shapes(mode, beta, n_blades):
    """Blade deflections of the two standing-wave modes of one nodal diameter (report 001, (64)-(68)).

    Parameters
    ----------
    mode : DiskMode or (h0, alpha_c, alpha_s)
    beta : float
        Interblade phase angle 2 pi n / N (radians).
    n_blades : int

    Returns
    -------
    w_over_b, alpha : ndarray, shape (2, N)
        Row 0 for q_1 (64), row 1 for q_2, the same pattern turned by 90 deg (67);
        blades j = 1..N as the report numbers them.
    """
    mode = _mode(mode)
    beta = finite_scalar("beta", beta)
    N = integer("n_blades", n_blades, minimum=3)
    bj = beta * np.arange(1, N + 1)
    c, s = np.cos(bj), np.sin(bj)
    w = mode.h0 * np.stack([c, s])
    alpha = np.stack([mode.alpha_c * c + mode.alpha_s * s, mode.alpha_c * s - mode.alpha_s * c])
    return w, alpha


def _entries(L):
    """l_h, l_alpha, m_h, m_alpha of Dugundji's matrix L (..., 2, 2), eq. (62)."""
    L = np.asarray(L)
    if L.shape[-2:] != (2, 2):
        raise ValueError(f"L must have trailing shape (2, 2) ([[l_h, l_alpha], [m_h, m_alpha]]); got {L.shape}")
    return L[..., 0, 0], L[..., 0, 1], L[..., 1, 0], L[..., 1, 1]


def disk_mode_coefficient(L, mode):
    """A-bar of report 001, eq. (84), from Dugundji's coefficients.

    A-bar = l_h h0^2 + [l_alpha e^{-i phi} + m_h e^{+i phi}] h0 alpha_0 + m_alpha alpha_0^2,
    i.e. u^H L u with u = (h0, alpha_0 e^{-i phi}) (the generalized force of the
    traveling wave on its own mode, (80)-(82)).

    Parameters
    ----------
    L : array_like of complex, shape (..., 2, 2)
        [[l_h, l_alpha], [m_h, m_alpha]] (eq. (62)).
    mode : DiskMode or (h0, alpha_c, alpha_s)

    Returns
    -------
    ndarray of complex, shape (...)
    """
    l_h, l_a, m_h, m_a = _entries(L)
    mode = _mode(mode)
    h0, a0, phi = mode.h0, mode.alpha_0, mode.phi
    return l_h * h0**2 + (l_a * np.exp(-1j * phi) + m_h * np.exp(1j * phi)) * h0 * a0 + m_a * a0**2


def disk_mode_coefficient_imag(L, mode):
    """Imaginary part of A-bar as printed in report 001, eq. (89).

    A-bar_I = l_hI h0^2 + [(l_alphaI + m_hI) cos phi + (-l_alphaR + m_hR) sin phi] h0 alpha_0
    + m_alphaI alpha_0^2; equal to ``disk_mode_coefficient(L, mode).imag``.
    """
    l_h, l_a, m_h, m_a = _entries(L)
    mode = _mode(mode)
    h0, a0, phi = mode.h0, mode.alpha_0, mode.phi
    return (l_h.imag * h0**2
            + ((l_a.imag + m_h.imag) * np.cos(phi) + (-l_a.real + m_h.real) * np.sin(phi)) * h0 * a0
            + m_a.imag * a0**2)


def disk_mode_damping(aero, k, beta, mode, *, mass_ratio=None, axis=0.0):
    """Aerodynamic damping of a flexible-disk mode, zeta_A = -A-bar_I / (2 mu) (report 001, (84)-(88)).

    :func:`rotor_ss.aerodynamic_damping` of the wave's own motion u = (h0, alpha_0 e^{-i phi}) (78):
    A-bar = u^H L u (84).

    Parameters
    ----------
    aero : AeroModel
    k : array_like
        Reduced frequency omega b / V > 0.
    beta : array_like
        Interblade phase angle (radians), broadcasting with ``k``.
    mode : DiskMode or (h0, alpha_c, alpha_s)
    mass_ratio : float, optional
        mu = M / (pi rho b^4 l N / 2) of the mode (86); without it the result is
        mu zeta_A.
    axis : float
        Axis eta the coefficients are taken about (as every coefficient-level function: the leading
        edge unless given); the mode's h0 is the motion of that axis.

    Returns
    -------
    ndarray
    """
    mode = _mode(mode)
    mu = 1.0 if mass_ratio is None else mass_ratio
    return aerodynamic_damping(aero, k, beta, dof=mode.vector, mass_ratio=mu, axis=axis)


def _modes(modes):
    """One DiskMode (or tuple) or a pair of them -> list of DiskMode."""
    if isinstance(modes, DiskMode) or (np.ndim(modes) == 1 and np.shape(modes) == (3,)
                                       and not isinstance(modes[0], (DiskMode, tuple, list, np.ndarray))):
        return [_mode(modes, "modes")]
    if np.ndim(modes) == 0 or len(modes) not in (1, 2):
        raise TypeError(f"modes must be a DiskMode (or (h0, alpha_c, alpha_s)) or a pair of them; got {modes!r}")
    return [_mode(m, f"modes[{i}]") for i, m in enumerate(modes)]


def disk_mode_flutter(aero, modes, *, mass_ratio, elastic_axis, frequency_ratio=1.0, damping_ratio=0.0,
                      beta=None, n_blades=None, k=None, u_bar_range=(0.0, np.inf)):
    """Traveling-wave flutter of one or two flexible-disk modes (report 001, Sections 10 and 11, (83)-(94)).

    One mode (Section 10): eq. (83) divided by pi rho b^4 l (N/2) omega^2 b h0 q_0 e^{i(omega t + beta k)},
    mu (lam^2 + 2 i zeta_S lam - 1) - A-bar(k, beta) = 0, lam = omega_0 / omega, both parts solved
    exactly (the real part (87) and criterion (88) are its first-order forms). With isolated-airfoil
    aerodynamics and phi near +-90 deg this flutters even at beta = 0: standing-wave flutter caused by
    the structural coupling alone (end of Section 10).

    Two mode pairs of the same nodal diameter (Section 11), (h0, alpha_c, alpha_s) and
    (h0~, alpha_c~, alpha_s~) (90), with traveling waves q_1 = q_0 e^{i omega t}, q_2 = i q_0 e^{i omega t}
    and likewise q~ (92), give the two equations (94)

        mu_r (gamma_r^2 lam^2 + 2 i zeta_r gamma_r lam - 1) q_r - sum_s A-bar_rs q_s = 0,

    A-bar_rs = u_r^H L u_s with u = (h0, alpha_0 e^{-i phi}) (A-bar_rr is (84)), gamma_r = omega_r / omega_0.
    The flutter mode mixes the pair, so the effective coupling angle may depart from the vacuum modes' phi.
    Blades on a rigid disk are the case of the blade's own two vacuum modes (alpha_s = 0). Each wave's
    flutter point is its lowest-speed onset (docs/theory.md (K1)).

    Parameters
    ----------
    aero : AeroModel
    modes : DiskMode or (h0, alpha_c, alpha_s), or a pair of them
    mass_ratio : float or pair
        mu of each mode (86).
    elastic_axis : float
        eta of the blade section (the axis h0 moves), fraction of chord aft of the leading edge: the
        disk modes' structure has no Rotor, so it is given here, with no default.
    frequency_ratio : float or pair
        omega_r / omega_0 of each mode (one mode: 1, omega_0 = its frequency).
    damping_ratio : float or pair
    beta : array_like, optional
        Interblade phase angles (radians); default 2 pi r / N with ``n_blades``.
    n_blades : int, optional
    k : array_like, optional
    u_bar_range : (float, float)

    Returns
    -------
    FlutterPoints
        Coordinates ("q_0",) or ("q_0", "q_0~"); ``u_bar`` = V / (b omega_0).
    """
    aero = aero_model(aero)
    n_blades = n_blades_of_wave_analysis(n_blades)
    beta = interblade_phases(beta, n_blades)
    ms = _modes(modes)
    n = len(ms)
    mu = scalar_or_pair("mass_ratio", mass_ratio, positive_scalar)[:n]
    gam = scalar_or_pair("frequency_ratio", frequency_ratio, positive_scalar)[:n]
    zeta = scalar_or_pair("damping_ratio", damping_ratio, nonnegative_scalar)[:n]
    axis = check_axis(elastic_axis)
    grid = k_grid(k, aero=aero, beta=beta)
    lo, hi = check_u_bar_range(u_bar_range, infinite_max=True)
    U = np.stack([m.vector for m in ms], axis=-1)                # columns u_r

    def aero_matrix(b, kk):
        return U.conj().T @ dugundji_matrix(aero, b, kk, axis) @ U

    M = np.diag(mu)[None, None]
    K = np.diag(mu * gam**2)[None, None]
    C = np.diag(2 * zeta * gam * mu)[None, None]
    scan = scan_flutter(aero_matrix, beta, grid, M, C, K)
    params = {"aero": repr(aero), "modes": tuple(ms), "mass_ratio": tuple(mu), "frequency_ratio": tuple(gam),
              "damping_ratio": tuple(zeta), "axis": axis, "phi": tuple(m.phi for m in ms)}
    return build_points(scan, beta, grid, coordinate_names=("q_0", "q_0~")[:n], dof_names=("h", "alpha"),
                        blade_map=U, n_blades=n_blades, method="traveling-wave", parameters=params,
                        u_bar_range=(lo, hi))
