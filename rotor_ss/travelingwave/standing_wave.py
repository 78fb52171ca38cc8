"""Report 001, Sections 4-5: the standing-wave form of one nodal diameter, eqs. (17), (26)-(30), its flutter
check (31)-(36), split modes (37)-(38) and forced disturbances (39)-(41)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._determinant import dugundji_matrix, scan_flutter
from .._frozen import ReadOnly
from .._validate import (aero_model, axis_of, check_rotor, check_u_bar_range, choice, complex_array, finite_scalar,
                         integer, k_grid, nonnegative_scalar, positive_scalar, real_array, scalar_or_pair)
from ._common import DOF_NAMES
from .points import build_points

DOFS = tuple(DOF_NAMES)

__all__ = ["standing_wave_coefficients", "StandingWaveRoots", "standing_wave_roots", "standing_wave_flutter",
           "StandingWaveForcedResponse", "standing_wave_forced_response"]

TWO_PI = 2.0 * np.pi


def standing_wave_coefficients(A_plus, A_minus):
    """Standing-wave coefficients A1..A4 of report 001, eq. (17).

    A1 = (A_R+ + A_R-)/2, A2 = (A_I+ + A_I-)/2, A3 = (A_R+ - A_R-)/2,
    A4 = (A_I+ - A_I-)/2, with A+ the traveling-wave coefficient at +beta and
    A- at -beta. A1 + i A2 is the thesis's A-bar and A3 + i A4 its
    A-double-bar (2-10).

    Parameters
    ----------
    A_plus, A_minus : array_like of complex

    Returns
    -------
    A1, A2, A3, A4 : ndarray (real)
    """
    Ap, Am = complex_array("A_plus", A_plus), complex_array("A_minus", A_minus)
    bar, dbar = 0.5 * (Ap + Am), 0.5 * (Ap - Am)
    return bar.real, bar.imag, dbar.real, dbar.imag


@dataclass(frozen=True, eq=False)
class StandingWaveRoots(ReadOnly):
    """Roots and mode shapes of the gyroscopically coupled pair (26)-(30) of report 001.

    Attributes
    ----------
    p : ndarray of complex, shape (..., 4)
        The four roots p = a + i omega of the characteristic determinant (28)
        (unstable where Re p > 0).
    q_s : ndarray of complex, shape (..., 4)
        Mode shapes, q_c = 1, eq. (29). For tuned modes every root has
        q_s = +i (forward wave exp(i(omega t + beta j))) or -i (backward). Where
        the pair uncouples (A3 = A4 = 0) a root of the cos-mode equation gets
        q_s = 0 (for tuned modes any standing wave: the root is double) and a
        root of the sin-mode equation alone (split modes) q_s = inf (q_c = 0).
    polynomial : ndarray, shape (..., 5)
        Coefficients of the quartic in p, highest power first; eq. (28) for tuned modes.
    A1, A2, A3, A4 : ndarray
        The standing-wave coefficients (17) used.
    omega : ndarray
        Frequency the airforces were evaluated at.
    beta : float or None
    """

    p: np.ndarray
    q_s: np.ndarray
    polynomial: np.ndarray
    A1: np.ndarray
    A2: np.ndarray
    A3: np.ndarray
    A4: np.ndarray
    omega: np.ndarray
    beta: float | None = None

    @property
    def forward_amplitude(self):
        """Amplitude of exp(i(p t + beta j)) in q_c cos beta j + q_s sin beta j: (1 - i q_s) / 2."""
        return 0.5 * (1.0 - 1j * self.q_s)

    @property
    def backward_amplitude(self):
        """Amplitude of exp(i(p t - beta j)): (1 + i q_s) / 2."""
        return 0.5 * (1.0 + 1j * self.q_s)

    def deflection(self, t, blades, root=0):
        """Physical deflection of every blade for one root, report 001, eq. (30).

        w_j(t) = Re{ exp(p t) (cos beta j + q_s sin beta j) }.

        Parameters
        ----------
        t : array_like
            Times.
        blades : array_like of int
            Blade indices j.
        root : int
            Which of the four roots (last axis of ``p``; inputs must be scalar).

        Returns
        -------
        ndarray, shape (len(t), len(blades))
        """
        if self.beta is None:
            raise ValueError("deflection needs beta (give beta to standing_wave_roots)")
        if self.p.ndim != 1:
            raise ValueError("deflection needs the roots of a single case (scalar inputs)")
        root = integer("root", root, minimum=0, maximum=3)
        t = np.atleast_1d(real_array("t", t))
        j = np.atleast_1d(real_array("blades", blades))
        p, qs = self.p[root], self.q_s[root]
        shape = np.cos(self.beta * j) + qs * np.sin(self.beta * j)
        return np.real(np.exp(p * t)[:, None] * shape[None, :])


def standing_wave_roots(mass, damping, stiffness, A_plus, A_minus, omega, beta=None):
    """The four roots and mode shapes of one nodal diameter in standing-wave form (report 001, (26)-(30), (37)).

    With w_j = q_c cos beta j + q_s sin beta j (6) and the airforces (25),
    the equations of the cos and sin modes per blade are (26)

        m q_c'' + (c - A2/omega) q_c' + (k - A1) q_c + (A3/omega) q_s' - A4 q_s = 0
        -(A3/omega) q_c' + A4 q_c + m q_s'' + (c - A2/omega) q_s' + (k - A1) q_s = 0.

    With q = q-bar exp(p t) the determinant of (27) is the quartic (28),

        [m p^2 + (c - A2/omega) p + (k - A1)]^2 + [(A3/omega) p - A4]^2 = 0,

    and the mode shape is (29) q_c = 1, q_s = [m p^2 + (c - A2/omega) p +
    (k - A1)] / [-(A3/omega) p + A4]. (The scan of (27) prints the off-diagonal
    as (A3 p - A4)/omega and (29) drops the p after (c - A2/omega); (28) and (26)
    fix both.) Split modes (37) take separate (m, c, k) for the cos and sin modes,
    and the quartic becomes the product of the two diagonal terms plus
    [(A3/omega) p - A4]^2; their modes have q_s != +-i, (38).

    The airforces are those of harmonic motion at ``omega`` (frozen); a root
    p = i omega is therefore exact, others are the usual frozen-coefficient
    estimate.

    Parameters
    ----------
    mass, damping, stiffness : float or pair
        Per-blade m > 0, c >= 0, k > 0 of the cos and sin modes (M = m N / 2
        etc., eq. (8)); a pair (cos, sin) gives split modes, eq. (37).
    A_plus, A_minus : array_like of complex
        Traveling-wave airforce coefficients A_R + i A_I (force per
        displacement) at +beta and -beta and frequency ``omega``.
    omega : array_like
        Frequency (rad/s) > 0 of the airforces; broadcasts with A_plus.
    beta : float, optional
        Interblade phase angle (radians), for :meth:`StandingWaveRoots.deflection`.

    Returns
    -------
    StandingWaveRoots
    """
    m = scalar_or_pair("mass", mass, positive_scalar)
    c = scalar_or_pair("damping", damping, nonnegative_scalar)
    kk = scalar_or_pair("stiffness", stiffness, positive_scalar)
    Ap, Am = complex_array("A_plus", A_plus), complex_array("A_minus", A_minus)
    omega = real_array("omega", omega, minimum=0.0, strict=True, allowed="finite frequencies > 0 (rad/s)")
    if beta is not None:
        beta = finite_scalar("beta", beta)
    try:
        Ap, Am, omega = np.broadcast_arrays(Ap, Am, omega)
    except ValueError:
        raise ValueError("A_plus, A_minus and omega must broadcast together; got shapes "
                         f"{np.shape(A_plus)}, {np.shape(A_minus)}, {np.shape(omega)}") from None
    A1, A2, A3, A4 = standing_wave_coefficients(Ap, Am)
    # diagonal terms m p^2 + d1 p + d0 and off-diagonal b1 p + b0 (row c), as polynomials in p
    one = np.ones_like(A1)
    dc = np.stack([m[0] * one, c[0] - A2 / omega, kk[0] - A1], axis=-1)
    ds = np.stack([m[1] * one, c[1] - A2 / omega, kk[1] - A1], axis=-1)
    off = np.stack([A3 / omega, -A4], axis=-1)
    poly = _polymul(dc, ds) + np.concatenate([np.zeros(one.shape + (2,)), _polymul(off, off)], axis=-1)
    # roots from the 2x2 matrix polynomial (companion form), robust for double roots
    Mm = np.zeros(one.shape + (2, 2))
    Mm[..., 0, 0], Mm[..., 1, 1] = m[0], m[1]
    Cm = np.zeros(one.shape + (2, 2))
    Cm[..., 0, 0], Cm[..., 1, 1] = dc[..., 1], ds[..., 1]
    Cm[..., 0, 1], Cm[..., 1, 0] = off[..., 0], -off[..., 0]
    Km = np.zeros(one.shape + (2, 2))
    Km[..., 0, 0], Km[..., 1, 1] = dc[..., 2], ds[..., 2]
    Km[..., 0, 1], Km[..., 1, 0] = off[..., 1], -off[..., 1]
    p = _matrix_polynomial_roots(Mm, Cm, Km)
    a_c = m[0] * p**2 + dc[..., 1, None] * p + dc[..., 2, None]
    a_s = m[1] * p**2 + ds[..., 1, None] * p + ds[..., 2, None]
    b = off[..., 0, None] * p + off[..., 1, None]          # row c: a_c q_c + b q_s = 0
    scale = np.abs(a_c) + np.abs(a_s) + np.abs(b) + np.abs(m[0] * p**2)
    coupled = np.abs(b) > 1e-10 * scale
    cos_root = np.abs(a_c) <= 1e-8 * scale             # uncoupled: a root of the cos-mode equation
    with np.errstate(divide="ignore", invalid="ignore"):
        q_s = np.where(coupled, -a_c / np.where(coupled, b, 1.0),       # eq. (29)
                       np.where(cos_root, 0.0, np.inf + 0j))
    return StandingWaveRoots(p=p, q_s=q_s, polynomial=poly, A1=A1, A2=A2, A3=A3, A4=A4, omega=omega,
                             beta=beta)


def _polymul(a, b):
    """Product of polynomials stored along the last axis (highest power first), batched."""
    na, nb = a.shape[-1], b.shape[-1]
    out = np.zeros(np.broadcast_shapes(a.shape[:-1], b.shape[:-1]) + (na + nb - 1,), dtype=np.result_type(a, b))
    for i in range(na):                      # loop over polynomial degree (<= 3), not over data
        out[..., i:i + nb] += a[..., i, None] * b
    return out


def _matrix_polynomial_roots(M, C, K):
    """Roots p of det(M p^2 + C p + K) = 0 for invertible M, batched over leading axes."""
    m_inv = np.linalg.inv(M)
    n = M.shape[-1]
    comp = np.zeros(M.shape[:-2] + (2 * n, 2 * n), dtype=complex)
    comp[..., :n, n:] = np.eye(n)
    comp[..., n:, :n] = -m_inv @ K
    comp[..., n:, n:] = -m_inv @ C
    return np.linalg.eigvals(comp)


def _check_open_beta(beta):
    """Standing-wave pairs need 0 < beta < pi: at 0 and pi the sin beta j mode vanishes (eq. (7) needs it)."""
    beta = np.atleast_1d(real_array("beta", beta, ndim=(0, 1), allowed="interblade phase angles (radians)"))
    if np.any(beta <= 0) or np.any(beta >= np.pi):
        raise ValueError("beta must lie strictly between 0 and pi for a standing-wave pair cos beta j, "
                         "sin beta j (at 0 and pi the sin mode vanishes and the motion is a single standing "
                         f"wave; use traveling_wave_flutter); got {beta!r}")
    return beta


def _mode_structure(rotor, dof, what):
    """(ratio, frequency, damping) of one standing-wave mode from a Rotor: nu, gamma, zeta (torsion) or
    mu, gamma_h, zeta_h (bending), blade 0."""
    check_rotor(rotor, what)
    if not rotor.is_tuned:
        raise ValueError(f"{what} must be tuned (blade 0 stands for every blade of the mode)")
    if dof == "torsion":
        return rotor.inertia_ratio[0], rotor.frequency_ratio[0], rotor.damping_ratio[0]
    if rotor.mass_ratio is None:
        raise ValueError(f"dof='bending' needs bending-torsion blades: {what} without mass_ratio")
    return rotor.mass_ratio[0], rotor.bending_frequency[0], rotor.bending_damping_ratio[0]


def standing_wave_flutter(rotor, aero, beta, *, dof="torsion", k=None, u_bar_range=(0.0, np.inf)):
    """Flutter of one nodal diameter in standing-wave form, tuned or split (report 001, (26), (31)-(38)).

    The cos and sin modes of eq. (6), with (possibly different, eq. (37))
    ratios mu_c, mu_s, natural frequencies gamma_c, gamma_s (relative to
    omega_0) and damping, carry the airforces (25). At p = i omega,
    divided by m omega^2 (I omega^2) and with a+- Dugundji's coefficient
    (l_h or m_alpha) at +-beta, a-bar = (a+ + a-)/2 and a-double-bar =
    (a+ - a-)/2 (the nondimensional A1 + i A2 and A3 + i A4 of eq. (17)),

        [mu_c (gamma_c^2 lam^2 + 2 i zeta_c gamma_c lam - 1) - a-bar] q_c + i a-double-bar q_s = 0
        -i a-double-bar q_c + [mu_s (gamma_s^2 lam^2 + 2 i zeta_s gamma_s lam - 1) - a-bar] q_s = 0,

    lam = omega_0 / omega. For tuned modes the determinant factors into the
    traveling-wave equations of +beta and -beta: the flutter point is the
    traveling-wave one (eqs. (31)-(36)) and the mode is q_s = +-i q_c. Split
    modes give q_s != +-i q_c, a combined traveling and standing wave (38).
    The flutter point of each pair is its lowest-speed onset (docs/theory.md (K1)).

    Parameters
    ----------
    rotor : Rotor or (Rotor, Rotor)
        The tuned blade row; a pair (cos mode, sin mode) for split modes (37), each mode's inertia
        ratio (or mass ratio), frequency and damping from its own rotor. The elastic axis (the same for
        both) as :func:`~rotor_ss.traveling_wave_flutter`.
    aero : AeroModel
    beta : array_like
        Phase angles (radians), each in (0, pi).
    dof : {"torsion", "bending"}
    k : array_like, optional
        Reduced-frequency grid.
    u_bar_range : (float, float)

    Returns
    -------
    FlutterPoints
        Coordinates ("q_c", "q_s") with q_c = 1 where possible (eq. (29)); ``u_bar`` = V / (b omega_0);
        ``method="standing-wave"``.
    """
    pair = (rotor, rotor) if not isinstance(rotor, (tuple, list)) else tuple(rotor)
    if len(pair) != 2:
        raise TypeError(f"rotor must be a Rotor or a pair (cos mode, sin mode) of Rotors; got {rotor!r}")
    aero = aero_model(aero)
    beta = _check_open_beta(beta)
    dof = choice("dof", dof, DOFS)
    ratio, gam, zeta = (np.array(v) for v in zip(*(_mode_structure(r, dof, f"rotor[{i}]")
                                                   for i, r in enumerate(pair))))
    axes = {axis_of(r, aero) for r in pair}
    if len(axes) != 1:
        raise ValueError(f"the cos and sin modes' rotors must have the same elastic_axis; got {sorted(axes)}")
    axis = axes.pop()
    if pair[0].n_blades != pair[1].n_blades:
        raise ValueError("the cos and sin modes' rotors must have the same number of blades")
    grid = k_grid(k, aero=aero, beta=np.r_[beta, -np.asarray(beta)])
    lo, hi = check_u_bar_range(u_bar_range, infinite_max=True)
    entry = (0, 0) if dof == "bending" else (1, 1)

    def aero_matrix(b, kk):
        b, kk = np.broadcast_arrays(b, kk)
        a = dugundji_matrix(aero, np.stack([b, -b]), np.stack([kk, kk]), axis)[..., entry[0], entry[1]]
        bar, dbar = 0.5 * (a[0] + a[1]), 0.5 * (a[0] - a[1])
        out = np.empty(b.shape + (2, 2), dtype=complex)
        out[..., 0, 0] = out[..., 1, 1] = bar
        out[..., 0, 1] = -1j * dbar
        out[..., 1, 0] = 1j * dbar
        return out

    M = np.diag(ratio)[None, None]
    K = np.diag(ratio * gam**2)[None, None]
    C = np.diag(2.0 * zeta * gam * ratio)[None, None]
    scan = scan_flutter(aero_matrix, beta, grid, M, C, K)
    # the mode with q_c = 1 where possible (eq. (29))
    mode = scan["crossings"]["mode"]
    qc = mode[:, 0]
    ok = np.abs(qc) > 1e-12
    scan["crossings"]["mode"] = np.where(ok[:, None], mode / np.where(ok, qc, 1.0)[:, None], mode)
    params = {"aero": repr(aero), "dof": dof, "ratio": tuple(ratio), "frequency": tuple(gam),
              "damping_ratio": tuple(zeta), "axis": axis}
    return build_points(scan, beta, grid, coordinate_names=("q_c", "q_s"), dof_names=(DOF_NAMES[dof],),
                        blade_map="pair", n_blades=pair[0].n_blades, method="standing-wave", parameters=params,
                        u_bar_range=(lo, hi))


@dataclass(frozen=True, eq=False)
class StandingWaveForcedResponse(ReadOnly):
    """Forced response of one nodal diameter in standing-wave form (report 001, (39)-(41)).

    Complex amplitudes of exp(i omega t), omega = m Omega (the engine order
    times the rotation speed).

    Attributes
    ----------
    omega : ndarray
        Excitation frequency m Omega.
    q_c, q_s : ndarray of complex
        Modal amplitudes.
    Q_c, Q_s : ndarray of complex
        Generalized disturbance forces sum_j f_j^D cos beta j, sum_j f_j^D sin beta j.
    blade_amplitude : ndarray of complex, shape (..., N)
        w_j = q_c cos beta j + q_s sin beta j for j = 1..N.
    beta : float
    engine_order : int
    n_blades : int
    """

    omega: np.ndarray
    q_c: np.ndarray
    q_s: np.ndarray
    Q_c: np.ndarray
    Q_s: np.ndarray
    blade_amplitude: np.ndarray
    beta: float
    engine_order: int
    n_blades: int


def standing_wave_forced_response(mass, damping, stiffness, A_plus, A_minus, *, n_blades, nodal_diameter,
                                  engine_order, rotation_speed, f_cm=1.0, f_sm=0.0):
    """Response of one nodal diameter to a stationary disturbance, report 001, eqs. (39)-(41).

    The disturbance f^D(theta-bar) = f_cm cos m theta-bar + f_sm sin m theta-bar
    (40) reaches blade j as f_j^D = f_cm cos m(theta_j - Omega t) +
    f_sm sin m(theta_j - Omega t) (41), theta_j = 2 pi j / N, i.e. the complex
    amplitude (f_cm + i f_sm) exp(-i m theta_j) of exp(i m Omega t). Its
    projections on cos beta j and sin beta j drive the pair (39)

        M_c q_c'' + C_c q_c' + K_c q_c = sum_j (f_j^aero + f_j^D) cos beta j
        M_s q_s'' + C_s q_s' + K_s q_s = sum_j (f_j^aero + f_j^D) sin beta j,

    with M = m N / 2 etc. and the airforces (25) at omega = m Omega. Only engine
    orders m = +-n (mod N) reach the nodal diameter n.

    Parameters
    ----------
    mass, damping, stiffness : float or pair
        Per-blade m, c, k of the cos and sin modes (pairs: split modes).
    A_plus, A_minus : array_like of complex
        Airforce coefficients at +beta, -beta and frequency m Omega, broadcasting
        with ``rotation_speed``.
    n_blades : int
    nodal_diameter : int
        n, with 0 < n < N/2 (beta = 2 pi n / N).
    engine_order : int
        m >= 1.
    rotation_speed : array_like
        Omega (rad/s) > 0.
    f_cm, f_sm : float
        Disturbance amplitudes of eq. (40).

    Returns
    -------
    StandingWaveForcedResponse
    """
    N = integer("n_blades", n_blades, minimum=3)
    n = integer("nodal_diameter", nodal_diameter, minimum=1)
    if 2 * n >= N:
        raise ValueError(f"nodal_diameter must satisfy 0 < n < N/2 = {N / 2:g} for a cos/sin pair; got {n}")
    m_eo = integer("engine_order", engine_order, minimum=1)
    Omega = real_array("rotation_speed", rotation_speed, minimum=0.0, strict=True,
                       allowed="finite rotation speeds > 0 (rad/s)")
    fc, fs = finite_scalar("f_cm", f_cm), finite_scalar("f_sm", f_sm)
    mm = scalar_or_pair("mass", mass, positive_scalar)
    cc = scalar_or_pair("damping", damping, nonnegative_scalar)
    kk = scalar_or_pair("stiffness", stiffness, positive_scalar)
    Ap, Am = complex_array("A_plus", A_plus), complex_array("A_minus", A_minus)
    Ap, Am, Omega = np.broadcast_arrays(Ap, Am, Omega)
    beta = TWO_PI * n / N
    omega = m_eo * Omega
    j = np.arange(1, N + 1)
    F = (fc + 1j * fs) * np.exp(-1j * m_eo * TWO_PI * j / N)       # eq. (41) as exp(i omega t) amplitudes
    Qc = np.sum(F * np.cos(beta * j))
    Qs = np.sum(F * np.sin(beta * j))
    half = N / 2.0
    bar, dbar = 0.5 * (Ap + Am), 0.5 * (Ap - Am)
    Z = [half * (-omega**2 * mm[i] + 1j * omega * cc[i] + kk[i]) for i in range(2)]   # M = m N / 2, eq. (8)
    a11 = Z[0] - half * bar
    a22 = Z[1] - half * bar
    a12 = half * 1j * dbar          # row c: -(N/2)(A4 - i A3) q_s = (N/2) i A-double-bar q_s, eq. (25)
    a21 = -half * 1j * dbar
    det = a11 * a22 - a12 * a21
    q_c = (a22 * Qc - a12 * Qs) / det
    q_s = (a11 * Qs - a21 * Qc) / det
    w = q_c[..., None] * np.cos(beta * j) + q_s[..., None] * np.sin(beta * j)
    return StandingWaveForcedResponse(omega=omega, q_c=q_c, q_s=q_s, Q_c=np.broadcast_to(Qc, q_c.shape),
                                      Q_s=np.broadcast_to(Qs, q_c.shape), blade_amplitude=w, beta=beta,
                                      engine_order=m_eo, n_blades=N)
