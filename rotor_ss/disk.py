"""Blade rows on flexible disks: normal-coordinate models (thesis Section 5.1, (5-1)-(5-7)) and LTI interconnection.

On a flexible disk the blades are coupled structurally as well as through the
air. From a vibration analysis of the blade-disk assembly (Rayleigh-Ritz or
finite elements) the torsion angles at the reference section are written in
k normal coordinates xi (5-1),

    alpha = Phi xi          (Phi: N x k; N d x k for bending-torsion blades, rows interleaved)

and the structure is uncoupled in them (5-2),

    M_k xi_k'' + 2 zeta_k gamma_k M_k xi_k' + M_k gamma_k^2 xi_k = Xi_k,    Xi = Phi^T m,

nondimensional as Chapter 3: masses per pi rho b^4 (the inertia ratio nu of a
blade, (3-11)), frequencies gamma_k = omega_k / omega_0, tau = omega_0 t. With
alpha = P q = Phi xi, q = D^-1 P^T Phi xi (5-3), (5-4), the standing-wave
airloads (2-40)-(2-42) give the generalized forces (5-5), (5-6)

    Xi = 2 (E2 xi'' + u E1 xi' + u^2 E0 xi + u^2 J1 Y) + Phi^T m^D,     Y' + u g Y = J2 xi'

    E2 = Phi^T P B2 D^-1 P^T Phi,  E1, E0 likewise,  J1 = Phi^T P G,  J2 = L D^-1 P^T Phi      (5-7)

(u = u_bar; L picks the coordinate whose rate drives each lag state, the
"D^-1 P^T Phi" of the printed (5-7)). These are the blade-space influence
coefficients of Section 5.2 ((5-9), (5-10), :func:`~rotor_ss.influence_coefficients`,
"(5-7) without the Phi's") projected on the modes: E = Phi^T E_blade Phi,
J1 = Phi^T J1_blade, J2 = J2_blade Phi. :func:`flexible_disk_ss` assembles
this as a ``control.StateSpace`` in (xi, xi', Y). With Phi = I (blade-alone
modes, M_k = nu_j, gamma_k = gamma_j) it is the rigid-disk model of Chapter 3
(:meth:`BladeDiskModes.rigid_disk`).

Damping that is not proportional to the mass and stiffness (a damped blade
root on an undamped disk; bending-torsion blades with static unbalance) does
not uncouple in the normal coordinates: the modal damping matrix
Phi_s^T C Phi_s then has off-diagonal terms, which (5-2) leaves out.
:meth:`BladeDiskModes.from_structure` keeps the whole matrix
(``modal_damping``), so the model stays exact.

The other path joins separate models by signal names with
``control.interconnect``: the blade row of :func:`~rotor_ss.model.cascade_ss`
with outputs ("blade", "blade_rate") ('alpha[j]', 'alpha_dot[j]') and inputs
'm[j]' (root moments), and a disk or shaft model that reads the blade angles
and returns the root moments, e.g. :func:`torsional_disk_ss`.
:func:`blades_on_disk` does the join; :func:`blade_disk_modes` gives the
normal modes of the same assembly, so that both paths can be compared
(``examples/blade_row_on_flexible_disk.py``).
"""

from __future__ import annotations

from dataclasses import dataclass

import control
import numpy as np
from scipy import linalg

from ._validate import check_axis, check_fit, check_rotor, integer, positive_scalar, real_array
from .influence import influence_coefficients
from .model import BladeRowModel, cascade_matrices
from .multiblade import ring_laplacian
from .rotor import Rotor
from ._frozen import ReadOnly, freeze

__all__ = [
    "BladeDiskModes",
    "FlexibleDiskMatrices",
    "flexible_disk_matrices",
    "flexible_disk_ss",
    "blade_disk_modes",
    "torsional_disk_ss",
    "blades_on_disk",
]

_DOFS = {1: ("alpha",), 2: ("h", "alpha")}
_DOF_KIND = {1: "torsion", 2: "bending-torsion"}          # influence_coefficients' dof


def _per_mode(name, value, k, **bounds):
    arr = real_array(name, value, ndim=(0, 1), **bounds)
    if arr.ndim == 0:
        return np.full(k, float(arr))
    if arr.shape != (k,):
        raise ValueError(f"{name} must be a scalar or have one value per mode, shape ({k},) (Phi has {k} "
                         f"columns); got shape {arr.shape}")
    return arr.copy()


@dataclass(frozen=True, eq=False)
class BladeDiskModes:
    """k normal modes of a blade-disk assembly, seen at the blades (thesis (5-1), (5-2)).

    Parameters
    ----------
    Phi : array_like (N d, k)
        Blade displacements of each mode: torsion angles alpha_j (d = 1), or
        interleaved (h_j / b, alpha_j) for bending-torsion blades (d = 2).
    modal_mass : float or array_like (k,)
        Generalized masses M_k = phi_k^T M phi_k per pi rho b^4 (> 0).
    frequency_ratio : float or array_like (k,)
        gamma_k = omega_k / omega_0 (> 0).
    damping_ratio : float or array_like (k,)
        Modal structural damping ratios zeta_k (>= 0): modal damping
        2 zeta_k gamma_k M_k, uncoupled as in (5-2).
    dof_names : tuple of str
        ('alpha',) (default) or ('h', 'alpha').
    n_blades : int, optional
        N; checked against the rows of Phi when given.
    modal_damping : array_like (k, k), optional
        The whole modal damping matrix Phi_s^T C Phi_s (per pi rho b^4 omega_0),
        for damping that the normal modes do not uncouple (not proportional);
        it replaces the diagonal of (5-2). Give it instead of ``damping_ratio``,
        which is then its diagonal, C_kk / (2 gamma_k M_k).
    elastic_axis : float, optional
        eta of the blade sections (as :class:`~rotor_ss.Rotor`'s): a transient fit is moved there
        exactly; None keeps the fit's axis.
    """

    Phi: np.ndarray
    modal_mass: np.ndarray
    frequency_ratio: np.ndarray
    damping_ratio: np.ndarray = 0.0
    dof_names: tuple = ("alpha",)
    n_blades: int | None = None
    modal_damping: np.ndarray | None = None
    elastic_axis: float | None = None

    def __post_init__(self):
        Phi = real_array("Phi", self.Phi, ndim=2, allowed="a finite 2-d array (N d rows, one column per mode)")
        dofs = tuple(self.dof_names)
        if dofs not in _DOFS.values():
            raise ValueError(f"dof_names must be ('alpha',) or ('h', 'alpha'); got {self.dof_names!r}")
        d = len(dofs)
        rows, k = Phi.shape
        if k == 0 or rows == 0:
            raise ValueError(f"Phi must have at least one row and one mode column; got shape {Phi.shape}")
        if rows % d:
            raise ValueError(f"Phi must have N d rows (d = {d} degrees of freedom per blade, interleaved); "
                             f"got shape {Phi.shape}")
        n = rows // d
        if self.n_blades is not None:
            n_given = integer("n_blades", self.n_blades, minimum=1)
            if n_given != n:
                raise ValueError(f"Phi must have N d = {n_given * d} rows for n_blades = {n_given}; got shape "
                                 f"{Phi.shape}")
        put = lambda name, value: object.__setattr__(self, name, value)  # noqa: E731
        put("elastic_axis", None if self.elastic_axis is None else check_axis(self.elastic_axis))
        put("Phi", Phi)
        put("dof_names", dofs)
        put("n_blades", n)
        put("modal_mass", _per_mode("modal_mass", self.modal_mass, k, minimum=0.0, strict=True,
                                    allowed="finite and > 0 (generalized mass per pi rho b^4)"))
        put("frequency_ratio", _per_mode("frequency_ratio", self.frequency_ratio, k, minimum=0.0, strict=True,
                                         allowed="finite and > 0 (omega_k / omega_0)"))
        zeta = _per_mode("damping_ratio", self.damping_ratio, k, minimum=0.0,
                         allowed="finite and >= 0 (modal damping ratio)")
        if self.modal_damping is not None:
            C = real_array("modal_damping", self.modal_damping, ndim=2,
                           allowed="a finite (k, k) matrix Phi_s^T C Phi_s")
            if C.shape != (k, k):
                raise ValueError(f"modal_damping must be a ({k}, {k}) matrix (Phi has {k} columns); got shape "
                                 f"{C.shape}")
            if np.any(zeta != 0):
                raise ValueError("give the modal damping either as damping_ratio (uncoupled, (5-2)) or as the "
                                 "matrix modal_damping, not both")
            put("modal_damping", C.copy())
            zeta = np.diag(C) / (2.0 * self.frequency_ratio * self.modal_mass)
        put("damping_ratio", zeta)
        freeze(self)

    @property
    def n_modes(self):
        return self.Phi.shape[1]

    @property
    def n_dof(self):
        return len(self.dof_names)

    @property
    def damping_matrix(self):
        """The modal damping matrix (k, k): ``modal_damping``, or diag(2 zeta_k gamma_k M_k) of (5-2)."""
        if self.modal_damping is not None:
            return self.modal_damping
        return np.diag(2 * self.damping_ratio * self.frequency_ratio * self.modal_mass)

    @classmethod
    def rigid_disk(cls, rotor):
        """The blade-alone modes of a rotor on a rigid disk.

        Torsion blades: Phi = I, M_k = nu_j, gamma_k = gamma_j, zeta_k = zeta_j.
        Bending-torsion blades: the normal modes of each blade's (h/b, alpha)
        structure (:meth:`from_structure`), with the whole modal damping matrix
        when the damping is not proportional. Either way :func:`flexible_disk_ss`
        of these modes is the rigid-disk model of :func:`~rotor_ss.model.cascade_ss`.
        """
        if not isinstance(rotor, Rotor):
            raise TypeError(f"rotor must be a rotor_ss.Rotor; got {type(rotor).__name__}")
        if rotor.n_dof != 1:
            Ms, Cs, Ks = rotor.structural_matrices()
            return cls.from_structure(linalg.block_diag(*Ms), linalg.block_diag(*Ks), np.arange(2 * rotor.n_blades),
                                      damping=linalg.block_diag(*Cs), dof_names=rotor.dof_names,
                                      elastic_axis=rotor.elastic_axis)
        return cls(np.eye(rotor.n_blades), rotor.inertia_ratio, rotor.frequency_ratio, rotor.damping_ratio,
                   elastic_axis=rotor.elastic_axis)

    @classmethod
    def from_structure(cls, mass, stiffness, blade_dofs, damping=None, n_modes=None, dof_names=("alpha",),
                       elastic_axis=None):
        """Normal modes of a structural model M x'' + C x' + K x = f (``scipy.linalg.eigh``).

        Parameters
        ----------
        mass, stiffness : array_like (n_s, n_s)
            Symmetric, nondimensional (per pi rho b^4 and pi rho b^4 omega_0^2);
            mass positive definite.
        blade_dofs : array_like of int (N d,)
            Rows of x that are the blade degrees of freedom, in the interleaved
            blade order (h_0/b, alpha_0, ...) or alpha_0..alpha_{N-1}.
        damping : array_like (n_s, n_s), optional
            Symmetric. Its modal matrix phi_k^T C phi_l: zeta_k from the diagonal
            when it is diagonal (proportional damping, (5-2)), else kept whole
            (``modal_damping``) so that nothing is dropped.
        n_modes : int, optional
            Keep the lowest n_modes (default all).
        elastic_axis : float, optional
            eta of the blade sections.

        Returns
        -------
        BladeDiskModes
            Phi scaled so that each column's largest blade entry is 1 in magnitude
            (positive).
        """
        M = _symmetric("mass", mass)
        K = _symmetric("stiffness", stiffness)
        if K.shape != M.shape:
            raise ValueError(f"mass and stiffness must have the same shape; got {M.shape}, {K.shape}")
        rows = np.asarray(blade_dofs)
        if (rows.ndim != 1 or rows.dtype.kind not in "iu" or np.any(rows < 0) or np.any(rows >= M.shape[0])
                or np.unique(rows).size != rows.size):
            raise ValueError(f"blade_dofs must be distinct integer rows 0..{M.shape[0] - 1} of the structural "
                             f"model; got {blade_dofs!r}")
        try:
            w2, V = linalg.eigh(K, M)
        except linalg.LinAlgError as exc:
            raise ValueError("mass must be positive definite (every degree of freedom needs inertia)") from exc
        if np.any(w2 <= 0):
            raise ValueError("the structural model has a rigid-body or unstable mode (omega^2 <= 0); every mode "
                             "needs a positive frequency")
        if n_modes is not None:
            n_modes = integer("n_modes", n_modes, minimum=1, maximum=M.shape[0])
            w2, V = w2[:n_modes], V[:, :n_modes]
        Phi = V[rows]
        big = np.argmax(np.abs(Phi), axis=0)
        scale = Phi[big, np.arange(Phi.shape[1])]
        if np.any(np.abs(scale) < 1e-300):
            raise ValueError("a mode does not move the blades (its blade entries are all zero)")
        V = V / scale
        Phi = V[rows]
        modal_mass = np.einsum("ik,ij,jk->k", V, M, V)
        gamma = np.sqrt(w2)
        if damping is None:
            return cls(Phi, modal_mass, gamma, 0.0, dof_names=dof_names, elastic_axis=elastic_axis)
        C = _symmetric("damping", damping)
        if C.shape != M.shape:
            raise ValueError(f"damping must have the shape of mass {M.shape}; got {C.shape}")
        Cm = V.T @ C @ V
        diag = np.diag(Cm)
        if np.abs(Cm - np.diag(diag)).max() <= 1e-12 * max(np.abs(diag).max(), 1e-300):
            return cls(Phi, modal_mass, gamma, diag / (2 * gamma * modal_mass), dof_names=dof_names,
                       elastic_axis=elastic_axis)
        return cls(Phi, modal_mass, gamma, dof_names=dof_names, modal_damping=0.5 * (Cm + Cm.T),
                   elastic_axis=elastic_axis)

    def __repr__(self):
        return (f"BladeDiskModes(n_blades={self.n_blades}, n_modes={self.n_modes}, dofs={self.dof_names}, "
                f"frequency_ratio={np.array2string(self.frequency_ratio, precision=4)})")


def _symmetric(name, value):
    """A finite, square, symmetric structural matrix (``scipy.linalg.eigh`` would read one triangle only)."""
    X = real_array(name, value, ndim=2, allowed="a finite square symmetric matrix")
    if X.shape[0] != X.shape[1]:
        raise ValueError(f"{name} must be a square matrix; got shape {X.shape}")
    if np.abs(X - X.T).max(initial=0.0) > 1e-12 * np.abs(X).max(initial=0.0):
        raise ValueError(f"{name} must be symmetric (structural matrices are); largest |X - X^T| is "
                         f"{np.abs(X - X.T).max():.3g}")
    return X


@dataclass(frozen=True, eq=False)
class FlexibleDiskMatrices(ReadOnly, BladeRowModel):
    """Second-order pieces of a flexible-disk blade row in normal coordinates, thesis (5-2), (5-5)-(5-7).

        (M - 2 E2) xi'' + (C - 2 u E1) xi' + (K - 2 u^2 E0) xi - 2 u^2 J1 Y = Phi^T m^D
        Y' + u diag(lag_roots) Y = J2 xi'

    with M, C, K the modal matrices diag(M_k), diag(2 zeta_k gamma_k M_k) (or the whole
    ``modes.modal_damping``), diag(M_k gamma_k^2).

    Attributes
    ----------
    modes : BladeDiskModes
    E2, E1, E0 : ndarray (k, k)
    J1 : ndarray (k, n_y)
    J2 : ndarray (n_y, k)
    lag_roots : ndarray (n_y,)
    lag_names : tuple of str
        Names of the lag states (they belong to the standing-wave coordinates).
    axis : float
    k_range : tuple
    """

    modes: BladeDiskModes
    E2: np.ndarray
    E1: np.ndarray
    E0: np.ndarray
    J1: np.ndarray
    J2: np.ndarray
    lag_roots: np.ndarray
    lag_names: tuple
    axis: float
    k_range: tuple

    @property
    def n_modes(self):
        """Number of normal coordinates k."""
        return self.modes.n_modes

    # --------------------------------------------------- BladeRowModel hooks
    @property
    def n_blades(self):
        return self.modes.n_blades

    @property
    def dof_names(self):
        return self.modes.dof_names

    @property
    def coordinate_names(self):
        """'xi[k]', the normal coordinates (5-1)."""
        return tuple(f"xi[{k}]" for k in range(self.n_modes))

    @property
    def blade_basis(self):
        """Phi: blade degrees of freedom = Phi xi (5-1)."""
        return self.modes.Phi

    @property
    def structural(self):
        """Modal mass, damping and stiffness matrices (5-2), each (k, k); diagonal but for non-proportional damping."""
        m = self.modes
        return np.diag(m.modal_mass), m.damping_matrix, np.diag(m.modal_mass * m.frequency_ratio**2)

    @property
    def aerodynamic(self):
        """Generalized airloads (5-5) moved to the left-hand side: -2 E2, -2 E1, -2 E0, -2 J1."""
        return -2.0 * self.E2, -2.0 * self.E1, -2.0 * self.E0, -2.0 * self.J1

    @property
    def lag_input(self):
        """J2 of (5-6): Y' + u g Y = J2 xi'."""
        return self.J2

    def __repr__(self):
        return (f"FlexibleDiskMatrices(n_blades={self.modes.n_blades}, n_modes={self.n_modes}, "
                f"n_lag_states={self.n_lag_states}, axis={self.axis:g})")


def flexible_disk_matrices(modes, fit):
    """The pieces (5-2), (5-5)-(5-7) of a flexible-disk blade row (:class:`FlexibleDiskMatrices`).

    Parameters
    ----------
    modes : BladeDiskModes
        Phi, modal masses, frequencies and damping of the blade-disk assembly.
    fit : TransientAero
        Transient coefficients at the angles 2 pi r / N, r = 0..floor(N/2).
    """
    if not isinstance(modes, BladeDiskModes):
        raise TypeError(f"modes must be a rotor_ss.BladeDiskModes (Phi, modal mass, frequencies, damping); got "
                        f"{type(modes).__name__}")
    ic = influence_coefficients(fit, modes.n_blades, axis=modes.elastic_axis, dof=_DOF_KIND[modes.n_dof])
    Phi = modes.Phi                 # E = Phi^T P B D^-1 P^T Phi = Phi^T E_blade Phi, q = D^-1 P^T Phi xi (5-4)
    return FlexibleDiskMatrices(modes=modes, E2=Phi.T @ ic.E2 @ Phi, E1=Phi.T @ ic.E1 @ Phi,
                                E0=Phi.T @ ic.E0 @ Phi, J1=Phi.T @ ic.J1, J2=ic.J2 @ Phi,
                                lag_roots=ic.lag_roots.copy(), lag_names=ic.lag_names, axis=ic.axis,
                                k_range=ic.fit.k_range)


def flexible_disk_ss(modes, fit, u_bar, outputs="blade", omega_0=None, engine_order=None, name=None):
    """A blade row on a flexible disk as a ``control.StateSpace`` in normal coordinates, thesis (5-1)-(5-7).

    States: the normal coordinates 'xi[k]', their rates 'xi_dot[k]' and the
    active aerodynamic lag states; inputs the blade loads 'm[j]' (generalized
    forces Phi^T m) and, with ``engine_order``, 'eo_cos', 'eo_sin' (4-6);
    outputs as requested: "blade" ('alpha[j]' = Phi xi), "blade_rate",
    "modal" ('xi[k]'), "modal_rate", "lag".

    Parameters
    ----------
    modes : BladeDiskModes
    fit : TransientAero
    u_bar : float
    outputs, omega_0, engine_order, name :
        As :func:`~rotor_ss.model.cascade_ss`.

    Returns
    -------
    control.StateSpace
    """
    return flexible_disk_matrices(modes, fit).state_space(u_bar, outputs=outputs, omega_0=omega_0,
                                                                      engine_order=engine_order, name=name)


# --------------------------------------------------------- disk / shaft model


def _per_sector(name, value, n, allowed, strict):
    arr = real_array(name, value, ndim=(0, 1), minimum=0.0, strict=strict, allowed=allowed)
    if arr.shape not in ((), (n,)):
        raise ValueError(f"{name} must be a scalar or have one value per blade, shape ({n},); got shape "
                         f"{arr.shape}")
    return np.broadcast_to(arr, (n,)).astype(float)


def _disk_matrices(rotor, disk_inertia, disk_stiffness, coupling_stiffness, disk_damping):
    n = rotor.n_blades
    Id = _per_sector("disk_inertia", disk_inertia, n, "finite and > 0 (inertia of a disk sector per pi rho b^4)",
                     strict=True)
    kg = _per_sector("disk_stiffness", disk_stiffness, n, "finite and >= 0 (torsional stiffness of a sector to "
                     "ground, per pi rho b^4 omega_0^2)", strict=False)
    kc = real_array("coupling_stiffness", coupling_stiffness, ndim=0, minimum=0.0,
                    allowed="finite and >= 0 (spring between neighbouring sectors)")
    cd = real_array("disk_damping", disk_damping, ndim=0, minimum=0.0,
                    allowed="finite and >= 0 (damping coefficient of a sector to ground)")
    Kd = np.diag(kg) + float(kc) * ring_laplacian(n)
    return np.diag(Id), Kd, float(cd) * np.eye(n)


def _root_blocks(rotor):
    if not isinstance(rotor, Rotor):
        raise TypeError(f"rotor must be a rotor_ss.Rotor; got {type(rotor).__name__}")
    if rotor.n_dof != 1:
        raise ValueError("the torsional disk model couples torsion blades (a Rotor without mass_ratio)")
    Ms, Cs, Ks = rotor.structural_matrices()
    return Ms[:, 0, 0], Cs[:, 0, 0], Ks[:, 0, 0]


def torsional_disk_ss(rotor, disk_inertia, disk_stiffness, coupling_stiffness=0.0, disk_damping=0.0,
                      omega_0=None, name="disk"):
    """A torsionally flexible disk under the blade roots, with named signals for ``control.interconnect``.

    Sector j of the disk (where blade j is attached) turns by theta_j about the
    blade's pitch axis. The blade's torsional spring nu_j gamma_j^2 and damper
    2 zeta_j gamma_j nu_j of (3-11) now act between alpha_j and theta_j; the
    sectors have inertia I_d, a spring k_g to ground (the hub), springs k_c
    to their neighbours (a ring) and dampers c_d to ground (nondimensional as
    (3-11): per pi rho b^4 and pi rho b^4 omega_0^2):

        I_d theta'' + c_d theta' + K_d theta = k_b (alpha - theta) + c_b (alpha' - theta'),
        K_d = k_g I + k_c (2 I - S - S^T)   (S the cyclic shift)

    The blade row of :func:`~rotor_ss.model.cascade_ss` grounds the blade
    spring; this model returns the missing root moment m_j = k_b theta_j +
    c_b theta_j', so that the blade feels k_b (alpha_j - theta_j).

    Parameters
    ----------
    rotor : Rotor
        Torsion blades (their springs and dampers are the roots).
    disk_inertia : float or array_like (N,)
    disk_stiffness : float or array_like (N,)
        k_g, per sector.
    coupling_stiffness : float
        k_c.
    disk_damping : float
        c_d.
    omega_0 : float, optional
        Reference frequency (rad/s) for physical time, as the blade model's.
    name : str

    Returns
    -------
    control.StateSpace
        States 'theta[j]', 'theta_dot[j]'; inputs 'alpha[j]', 'alpha_dot[j]';
        outputs 'm[j]' (root moments on the blades) and 'theta[j]'.
    """
    nu, cb, kb = _root_blocks(rotor)
    n = rotor.n_blades
    Id, Kd, Cd = _disk_matrices(rotor, disk_inertia, disk_stiffness, coupling_stiffness, disk_damping)
    Iinv = np.linalg.inv(Id)
    Z, E = np.zeros((n, n)), np.eye(n)
    A = np.block([[Z, E], [-Iinv @ (Kd + np.diag(kb)), -Iinv @ (Cd + np.diag(cb))]])
    B = np.block([[Z, Z], [Iinv @ np.diag(kb), Iinv @ np.diag(cb)]])
    C = np.block([[np.diag(kb), np.diag(cb)], [E, Z]])
    if omega_0 is not None:
        w = positive_scalar("omega_0", omega_0, allowed="finite and > 0 (reference frequency, rad/s)")
        t = np.r_[np.ones(n), np.full(n, w)]          # rates in d/dt
        s_in = np.r_[np.ones(n), np.full(n, w)]       # the blade model's alpha_dot is d/dt
        A = w * (t[:, None] * A / t[None, :])
        B = w * (t[:, None] * B / s_in[None, :])
        C = C / t[None, :]
    D = np.zeros((2 * n, 2 * n))
    return control.ss(A, B, C, D, name=name,
                      states=[f"theta[{j}]" for j in range(n)] + [f"theta_dot[{j}]" for j in range(n)],
                      inputs=[f"alpha[{j}]" for j in range(n)] + [f"alpha_dot[{j}]" for j in range(n)],
                      outputs=[f"m[{j}]" for j in range(n)] + [f"theta[{j}]" for j in range(n)])


def blade_disk_modes(rotor, disk_inertia, disk_stiffness, coupling_stiffness=0.0, disk_damping=0.0, n_modes=None):
    """Normal modes of the blades on the disk of :func:`torsional_disk_ss` (for (5-1), (5-2)).

    The 2N-degree-of-freedom structure x = (alpha, theta),

        M = diag(nu, I_d),  K = [[K_b, -K_b], [-K_b, K_b + K_d]],  C likewise with c_b, c_d,

    solved by :meth:`BladeDiskModes.from_structure`; Phi holds the blade rows.
    With all 2N modes and zero (or proportional) damping, :func:`flexible_disk_ss`
    of these modes has the poles of :func:`blades_on_disk`.
    """
    nu, cb, kb = _root_blocks(rotor)
    Id, Kd, Cd = _disk_matrices(rotor, disk_inertia, disk_stiffness, coupling_stiffness, disk_damping)
    Kb, Cb = np.diag(kb), np.diag(cb)
    M = linalg.block_diag(np.diag(nu), Id)
    K = np.block([[Kb, -Kb], [-Kb, Kb + Kd]])
    C = np.block([[Cb, -Cb], [-Cb, Cb + Cd]])
    return BladeDiskModes.from_structure(M, K, np.arange(rotor.n_blades), damping=C, n_modes=n_modes,
                                         elastic_axis=rotor.elastic_axis)


def blades_on_disk(rotor, fit, u_bar, disk, engine_order=None, outputs=None, omega_0=None,
                   name="blades_on_disk"):
    """Join the blade row and a disk or shaft StateSpace by signal names (``control.interconnect``).

    The blade row of :func:`~rotor_ss.model.cascade_ss` with outputs
    'alpha[j]', 'alpha_dot[j]' and inputs 'm[j]' (and, with ``engine_order``,
    'eo_cos', 'eo_sin', which stay external inputs); ``disk`` must take
    'alpha[j]' and/or 'alpha_dot[j]' and return 'm[j]' (e.g.
    :func:`torsional_disk_ss`); any other disk outputs are kept.

    Parameters
    ----------
    rotor, fit, u_bar :
        As :func:`~rotor_ss.model.cascade_ss`.
    disk : control.StateSpace (or any python-control I/O system)
    engine_order : int, optional
    outputs : list of str, optional
        Outputs of the joined system (default: the blade angles and the
        disk's outputs other than 'm[j]').

    Returns
    -------
    control.StateSpace
    """
    check_rotor(rotor)
    check_fit(fit)
    if not isinstance(disk, control.InputOutputSystem):
        raise TypeError(f"disk must be a python-control system with inputs 'alpha[j]' and outputs 'm[j]'; got "
                        f"{type(disk).__name__}")
    n = rotor.n_blades
    moments = [f"m[{j}]" for j in range(n)]
    missing = [m for m in moments if m not in disk.output_labels]
    if missing:
        raise ValueError(f"disk must output the root moments m[0]..m[{n - 1}]; missing {missing[:3]}...")
    blades = cascade_matrices(rotor, fit).state_space(
        u_bar, outputs=("blade", "blade_rate"), omega_0=omega_0, engine_order=engine_order, name="blades")
    if outputs is None:
        outputs = [f"alpha[{j}]" for j in range(n)] + [y for y in disk.output_labels if y not in moments]
    inputs = ["eo_cos", "eo_sin"] if engine_order is not None else []
    return control.interconnect([blades, disk], inputs=inputs, outputs=outputs, name=name, check_unused=False)
