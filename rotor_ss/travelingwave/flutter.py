"""Report 001's traveling-wave flutter points: the per-wave flutter determinant of a tuned rotor.

One blade degree of freedom (report 001, eqs. (4), (46)-(57)), bending and torsion on a rigid disk
(Section 8, eqs. (58)-(62)) and the tuned form of the thesis's (B4) are one problem: for every interblade
phase angle beta, blade j moving as x exp(i(omega t + j beta)) with x = (h / b, alpha),

    [-gamma^2 M + i gamma C + K - 2 u_bar^2 A(k, beta)] x = 0,      k = gamma / u_bar,

with M, C, K the blade's nondimensional structure (thesis (3-11); report 001 (58) divided by
pi rho b^4 l omega_0^2) and A the coefficients [[A_A, A_B], [A_C, A_D]] about the elastic axis. Divided by
gamma^2, with lam = 1 / gamma: [lam^2 K + i lam C - M - (2 / k^2) A] x = 0, the determinant of report 001
(61)-(62) in Dugundji's coefficients (2 / k^2) A. :func:`traveling_wave_flutter` solves it for the dofs
asked; :func:`static_unbalance_sweep` is Figure 8.

Sign convention: h = w / b and lift positive up, alpha and moment nose up (the aerodynamic core's, thesis
(2-26)); x_alpha = S / (m b) is the centre of gravity *aft* of the elastic axis, so the inertial coupling of
the h-up equations is -S alpha'' (report 001 prints +S alpha'', the form of h positive down).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

import warnings

from .._determinant import dugundji_matrix, scan_flutter, static_coefficients, static_divergence
from .._frozen import ReadOnly
from .._validate import (aero_model, axis_of, check_coefficient_points, check_u_bar_range, interblade_phases,
                         k_grid, real_array, tolerance)
from ..multiblade import traveling_wave_angles
from ._common import aero_entries, blade_dofs, blade_structure, selection, tuned_rotor
from .points import build_points

__all__ = ["traveling_wave_flutter", "bending_torsion_determinant", "UnbalanceSweep", "static_unbalance_sweep"]


def _angles(rotor, beta):
    """The rotor's traveling-wave angles 2 pi r / N (r = 0..N-1) by default."""
    return traveling_wave_angles(rotor.n_blades) if beta is None else interblade_phases(beta)


def traveling_wave_flutter(rotor, aero, beta=None, *, dofs=None, k=None, u_bar_range=(0.0, np.inf), xtol=1e-12):
    """The flutter point of every traveling wave of a tuned rotor (report 001, eqs. (4), (46)-(62); thesis (B4)).

    For each interblade phase angle the determinant of the module docstring is solved in both parts
    (no omega ~ omega_n): the roots lam = omega_0 / omega are followed over the k grid and every zero of
    Im lam refined; the wave's flutter point is its lowest-speed onset on any branch (docs/theory.md
    (K1)), u_bar = 1 / (k lam). A wave unstable already at the largest k (the lowest speed) is flagged
    and named in a RuntimeWarning; its later onset is kept. Pure torsion (``dofs="alpha"``, report 001
    (56)-(57)), pure bending (``dofs="h"``, (46)-(49); a bending-torsion rotor with the torsion locked)
    and bending-torsion (both, (58)-(62)) are the same call.

    Parameters
    ----------
    rotor : Rotor
        A tuned rotor (blade 0 stands for all): torsion blades, or bending-torsion blades (mass ratio,
        static unbalance, bending frequency). Its ``elastic_axis`` is the axis the coefficients are
        evaluated about (required for a model that computes any axis; a table gives its own).
    aero : AeroModel
        Whitehead's cascade, Theodorsen's isolated airfoil, a table, ...
    beta : array_like, optional
        Interblade phase angles (radians); default the rotor's 2 pi r / N, r = 0..N-1.
    dofs : str or sequence of str, optional
        The blade degrees of freedom kept: "alpha" (or "torsion"), "h" (or "bending"); default all of
        the rotor's.
    k : array_like, optional
        Increasing reduced-frequency grid > 0 (default 100 points log-spaced over 0.02..3); below its
        lowest point the scan continues on a sparse logarithmic tail down to k = 1e-8 (docs/theory.md (K2)).
    u_bar_range : (float, float)
        Keep the crossings within this range (u_max may be inf).
    xtol : float
        Relative tolerance on k.

    Returns
    -------
    FlutterPoints
        Per angle ``u_bar``, ``k``, ``frequency`` (omega / omega_0); ``.critical`` the rotor's flutter
        point as a :class:`~rotor_ss.FlutterResult` (``method="traveling-wave"``).
    """
    rotor = tuned_rotor(rotor, "traveling_wave_flutter")
    aero = aero_model(aero)
    axis = axis_of(rotor, aero)
    beta = _angles(rotor, beta)
    keep = blade_dofs(rotor, dofs)
    entries = aero_entries(rotor, keep)
    M, C, K = (X[None, None] for X in blade_structure(rotor, keep))
    grid = k_grid(k, aero=aero, beta=beta)
    check_coefficient_points("traveling_wave_flutter", grid.size, beta.size)
    lo, hi = check_u_bar_range(u_bar_range, infinite_max=True)
    xtol = tolerance("xtol", xtol)
    scan = scan_flutter(lambda b, kk: dugundji_matrix(aero, b, kk, axis)[..., entries, :][..., :, entries],
                        beta, grid, M, C, K, tol=xtol)
    names = tuple(rotor.dof_names[i] for i in keep)
    return build_points(scan, beta, grid, coordinate_names=names, dof_names=rotor.dof_names,
                        blade_map=selection(rotor, keep), n_blades=rotor.n_blades, method="traveling-wave",
                        parameters={"aero": repr(aero), "rotor": repr(rotor), "axis": axis, "dofs": names},
                        u_bar_range=(lo, hi), static=_wave_divergence(aero, beta, axis, entries, K[0, 0]))


def _wave_divergence(aero, beta, axis, entries, K):
    """Lowest static divergence speed of every traveling wave (nan where none) and its mode: K - 2 u^2 A(0+, beta)
    singular (docs/theory.md (D1)); a wave whose A(0+, beta) is complex (a staggered row, beta not 0 or pi) has
    none. None when the model gives no k = 0 coefficients (a RuntimeWarning says so)."""
    A0, reason = static_coefficients(aero, beta, axis)
    if A0 is None:
        warnings.warn(f"static divergence not checked: the model gives no coefficients at k = 0 ({reason})",
                      RuntimeWarning, stacklevel=3)
        return None
    A0 = A0[..., entries, :][..., :, entries]
    u, x = static_divergence(np.broadcast_to(K, A0.shape), 2.0 * A0)
    return u[:, 0], x[:, :, 0]


def _bending_torsion(rotor, what):
    rotor = tuned_rotor(rotor, what)
    if rotor.mass_ratio is None:
        raise ValueError(f"{what} needs bending-torsion blades: a Rotor with mass_ratio (Rotor.bending_torsion)")
    return rotor


def bending_torsion_determinant(rotor, aero, k, beta, frequency):
    """The complex flutter determinant of report 001, eqs. (58)-(62), at (k, omega / omega_0).

    Eqs. (58) with traveling waves (59) and airforces (61) give, divided by
    pi rho b^4 l omega^2 (h = w / b positive up, alpha nose up, x_alpha the
    centre of gravity aft of the elastic axis in semichords, lam = omega_0 / omega),

        | mu (gamma_h^2 lam^2 + 2 i zeta_h gamma_h lam - 1) - l_h     mu x_alpha - l_alpha                          |
        | mu x_alpha - m_h                                  nu (gamma^2 lam^2 + 2 i zeta gamma lam - 1) - m_alpha |

    with gamma_h = omega_h / omega_0, gamma = omega_alpha / omega_0 (1 for the reference blade) and
    nu = mu r_alpha^2. Flutter is where both parts vanish.

    Parameters
    ----------
    rotor : Rotor
        Tuned bending-torsion blades (and their elastic axis, as :func:`traveling_wave_flutter`).
    aero : AeroModel
    k : array_like
        Reduced frequency omega b / V > 0.
    beta : array_like
        Interblade phase angle (radians).
    frequency : array_like
        omega / omega_0 > 0.

    Returns
    -------
    ndarray of complex, shape broadcast(k, beta, frequency)
    """
    rotor = _bending_torsion(rotor, "bending_torsion_determinant")
    aero = aero_model(aero)
    axis = axis_of(rotor, aero)
    k = real_array("k", k, minimum=0.0, strict=True, allowed="finite reduced frequencies > 0")
    beta = real_array("beta", beta)
    w = real_array("frequency", frequency, minimum=0.0, strict=True, allowed="finite omega / omega_0 > 0")
    M, C, K = blade_structure(rotor, [0, 1])
    k, beta, w = np.broadcast_arrays(k, beta, w)
    L = dugundji_matrix(aero, beta, k, axis)
    lam = (1.0 / w)[..., None, None]
    return np.linalg.det(lam**2 * K + 1j * lam * C - M - L)


@dataclass(frozen=True, eq=False)
class UnbalanceSweep(ReadOnly):
    """Bending-torsion flutter speed against static unbalance (report 001, Figure 8).

    Attributes
    ----------
    static_unbalance : ndarray (n_x,)
        x_alpha = S / (m b), centre of gravity aft of the elastic axis (semichords).
    u_bar : ndarray (n_x,)
        Flutter speed V / (b omega_0) of each (the lowest over the waves); nan where none.
    interblade_phase : ndarray (n_x,)
        Its wave, radians in (-pi, pi].
    frequency : ndarray (n_x,)
        omega / omega_0 at flutter.
    torsion_u_bar : float
        The pure torsion flutter speed of the same blade (the bending locked), lowest over the waves.
    points : tuple of FlutterPoints
        Per x_alpha, every wave.
    parameters : dict
    """

    static_unbalance: np.ndarray
    u_bar: np.ndarray
    interblade_phase: np.ndarray
    frequency: np.ndarray
    torsion_u_bar: float
    points: tuple
    parameters: dict = field(default_factory=dict)

    @property
    def speed_ratio(self):
        """Flutter speed over the pure torsion flutter speed."""
        return self.u_bar / self.torsion_u_bar

    def plot(self, ax=None, title=None):
        """Flutter speed against x_alpha with the pure-torsion level: :func:`rotor_ss.plot.static_unbalance_plot`."""
        from ..plot import static_unbalance_plot
        return static_unbalance_plot(self, ax=ax, title=title)


def static_unbalance_sweep(rotor, aero, static_unbalance, beta=None, *, k=None, u_bar_range=(0.0, np.inf)):
    """Effect of static unbalance on bending-torsion flutter (report 001, Section 8, Figure 8).

    :func:`traveling_wave_flutter` of the rotor with each static unbalance x_alpha in one batched scan
    (one ``coefficients`` call for the (beta, k) grid serves every x_alpha), and the pure torsion
    flutter of the same blade (``dofs="alpha"``) for reference.

    Parameters
    ----------
    rotor : Rotor
        Tuned bending-torsion blades; their static unbalance is replaced by each value.
    aero : AeroModel
    static_unbalance : array_like
        x_alpha = S / (m b) values (centre of gravity aft of the elastic axis positive); each must keep
        the blade mass matrix positive definite (x_alpha^2 < r_alpha^2).
    beta, k, u_bar_range :
        As :func:`traveling_wave_flutter`.

    Returns
    -------
    UnbalanceSweep
    """
    rotor = _bending_torsion(rotor, "static_unbalance_sweep")
    aero = aero_model(aero)
    axis = axis_of(rotor, aero)
    x = np.atleast_1d(real_array("static_unbalance", static_unbalance, ndim=(0, 1),
                                 allowed="finite static unbalances x_alpha = S / (m b)"))
    rotors = [rotor.replace(static_unbalance=float(v)) for v in x]       # validates x_alpha^2 < r_alpha^2
    beta = _angles(rotor, beta)
    grid = k_grid(k, aero=aero, beta=beta)
    check_coefficient_points("traveling_wave_flutter", grid.size, beta.size)
    lo, hi = check_u_bar_range(u_bar_range, infinite_max=True)
    M = np.stack([blade_structure(r, [0, 1])[0] for r in rotors])[:, None]
    _, C, K = blade_structure(rotor, [0, 1])
    A = dugundji_matrix(aero, beta[:, None], grid[None, :], axis)          # one call serves every x_alpha
    scan = scan_flutter(lambda b, kk: dugundji_matrix(aero, b, kk, axis), beta, grid, M, C[None, None],
                        K[None, None], grid=A)
    params = {"aero": repr(aero), "rotor": repr(rotor), "axis": axis}
    pts = tuple(build_points(scan, beta, grid, i, coordinate_names=("h", "alpha"), dof_names=rotor.dof_names,
                             blade_map=np.eye(2), n_blades=rotor.n_blades, method="traveling-wave",
                             parameters={**params, "static_unbalance": float(x[i])}, u_bar_range=(lo, hi))
                for i in range(x.size))
    # pure torsion of the same blade: the torsion entry of the same coefficients alone
    Mt, Ct, Kt = (X[None, None] for X in blade_structure(rotor, [1]))
    tscan = scan_flutter(lambda b, kk: dugundji_matrix(aero, b, kk, axis)[..., 1:, 1:], beta, grid, Mt, Ct, Kt,
                         grid=A[..., 1:, 1:])
    torsion = build_points(tscan, beta, grid, coordinate_names=("alpha",), dof_names=rotor.dof_names,
                           blade_map=np.array([[0.0], [1.0]]), n_blades=rotor.n_blades, method="traveling-wave",
                           parameters=params, u_bar_range=(lo, hi))
    crit = [p.critical for p in pts]
    return UnbalanceSweep(static_unbalance=x, u_bar=np.array([c.u_bar for c in crit]),
                          interblade_phase=np.array([np.nan if c.interblade_phase is None else c.interblade_phase
                                                     for c in crit]),
                          frequency=np.array([c.frequency for c in crit]), torsion_u_bar=torsion.critical.u_bar,
                          points=pts, parameters=params)
