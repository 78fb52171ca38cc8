"""Blade rows as python-control StateSpace models (thesis Chapter 3, (3-1)-(3-34); (2-28)-(2-42)).

A tuned or mistuned row of N blades on a rigid disk, each a typical section in
torsion (or in bending and torsion), with the transient standing-wave airloads
of a :class:`~rotor_ss.transient.TransientAero` fit, becomes

    M q'' + C q' + K q + G Y = P^T u        (3-27), (3-29)
    Y' + H Y = L q'                          (3-28), one row per active lag state

in the multiblade coordinates q of (3-26) (alpha = P q, P of (2-39)/(2-42),
:mod:`rotor_ss.multiblade`), with

    M = P^T [nu_j] P - 2 D B2            C = P^T [2 zeta_j gamma_j nu_j] P - 2 u_bar D B1
    K = P^T [nu_j gamma_j^2] P - 2 u_bar^2 D B0      G = -2 u_bar^2 D G_lag      H = u_bar g

D = P^T P (3-31). Each block of B2, B1, B0, G for a pair of standing waves
(q_cr, q_sr) is [[X, -X~], [X~, X]] (thesis (2-23), (2-33), (2-38)): the
moment on blade j is [X q_c - X~ q_s] cos j beta_r + [X q_s + X~ q_c] sin j beta_r.
The r = 0 and (even N) r = N/2 modes have a cosine column only, and their
tilde terms are ignored (A+ = A- there). Time is tau = omega_0 t, u_bar =
U / (omega_0 b) (3-6), so that the airload of (2-18) in s = s' b / U becomes
2 u_bar^2 P(p / u_bar) for the nondimensional Laplace variable p of tau.

Lags: each lag l of the fit is one augmented state per coordinate (and per
degree of freedom) that it acts on, (b/U) Y' + g_l Y = (b/U) q' (2-16),
(2-24), (2-30): Y' + u_bar g_l Y = q'. A lag whose residues G_l and G~_l
vanish in the entries the model uses adds no state (Table 11 at beta = 0), so
any number of lags is allowed and only the active ones make states.

The torsion model reads entry [1, 1] (type D) of the fit alone; the
bending-torsion model all four types (h/b first, alpha second). The moments
are about the rotor's elastic axis ``rotor.elastic_axis`` (the fit is moved
there exactly, formulas after (2-33)), or about the fit's axis ``fit.axis``
when the rotor gives none.

Nothing here imports matplotlib.
"""

from __future__ import annotations

from dataclasses import dataclass

import control
import numpy as np

from ._frozen import ReadOnly
from ._validate import (check_fit, check_omega_0, check_rotor, check_u_bar, check_work, choice, integer, text)
from .multiblade import StandingWaveBasis, engine_order_matrix
from .rotor import Rotor

__all__ = [
    "BladeRowModel",
    "CascadeMatrices",
    "cascade_matrices",
    "batch_state_matrices",
    "cascade_ss",
    "nodal_diameter_ss",
    "traveling_wave_matrices",
]

_OUTPUT_KINDS = ("blade", "blade_rate", "modal", "modal_rate", "lag")


def _dot(name):
    """'q_c[1]' -> 'q_c_dot[1]'."""
    i = name.find("[")
    return name + "_dot" if i < 0 else name[:i] + "_dot" + name[i:]



def _check_inputs(rotor, fit):
    check_rotor(rotor)
    check_fit(fit)


def state_count(rotor, fit):
    """The state dimension 2 N d + n_y of the rotor's blade-row model (at most, all lags active)."""
    n_q = rotor.n_blades * rotor.n_dof
    return 2 * n_q + fit.n_lag * n_q


def _check_model_size(rotor, fit):
    """Refuse a blade-row model whose matrices would not fit the memory limit (WorkLimitError)."""
    n_q = rotor.n_blades * rotor.n_dof
    n_x = state_count(rotor, fit)
    check_work(f"the blade-row model of {rotor.n_blades} blades ({n_x} states)",
               memory=8.0 * (8 * n_q ** 2 + n_x ** 2), flops=4.0 * rotor.n_blades ** 3 * rotor.n_dof ** 3,
               advice="a tuned rotor's nodal diameters decouple: use nodal_diameter_ss, nodal_diameter_eigenvalues "
                      "or traveling_wave_flutter (per wave)")


def default_name(base, name):
    """The system name: the caller's, or a descriptive default (python-control would say 'sys[3]')."""
    return base if name is None else text("name", name)


def _first_order(M, C, K, G, H, L):
    """State matrix of M x'' + C x' + K x + G Y = 0, Y' + H Y = L x' for X = (x, x', Y), (3-32)-(3-34).

    Leading axes broadcast (M is inverted once per its own leading shape); complex inputs give a
    complex matrix (the traveling waves of Appendix C).
    """
    n, ny = K.shape[-1], H.shape[-1]
    Minv = np.linalg.inv(M)
    shape = np.broadcast_shapes(M.shape[:-2], K.shape[:-2], C.shape[:-2], G.shape[:-2], H.shape[:-2])
    A = np.zeros(shape + (2 * n + ny, 2 * n + ny), dtype=np.result_type(M, C, K, G, H))
    A[..., :n, n:2 * n] = np.eye(n)
    A[..., n:2 * n, :n] = -Minv @ K
    A[..., n:2 * n, n:2 * n] = -Minv @ C
    if ny:
        A[..., n:2 * n, 2 * n:] = -Minv @ G
        A[..., 2 * n:, n:2 * n] = L
        A[..., 2 * n:, 2 * n:] = -H
    return A


class BladeRowModel:
    """First-order form (3-32)-(3-34) and StateSpace export shared by the blade-row models.

    A blade row in some coordinates x (the multiblade coordinates q of (3-26), or
    the normal coordinates xi of a flexible disk, (5-1)) with blade degrees of
    freedom W x:

        (M_s + M_a) x'' + (C_s + u C_a) x' + (K_s + u^2 K_a) x + u^2 G_a Y = W^T u_blade
        Y' + u diag(lag_roots) Y = L x'

    Subclasses give ``n_blades``, ``dof_names``, ``coordinate_names``, ``lag_names``,
    ``lag_roots``, ``blade_basis`` (W, rows interleaved h_0/b, alpha_0, h_1/b, ...),
    ``lag_input`` (L), ``structural`` (M_s, C_s, K_s) and ``aerodynamic``
    (M_a, C_a, K_a, G_a): the airloads 2 (B2 x'' + u B1 x' + u^2 B0 x + u^2 G Y)
    moved to the left-hand side.
    """

    # ------------------------------------------------------------- sizes
    @property
    def n_dof(self):
        """Degrees of freedom per blade."""
        return len(self.dof_names)

    @property
    def n_coordinates(self):
        """Number of coordinates (multiblade or normal)."""
        return len(self.coordinate_names)

    @property
    def n_lag_states(self):
        """Number of active lag states n_y."""
        return self.lag_roots.size

    @property
    def n_states(self):
        """2 n_x + n_y."""
        return 2 * self.n_coordinates + self.n_lag_states

    @property
    def blade_names(self):
        """Blade degrees of freedom in the interleaved order of the basis rows, e.g. 'h[0]', 'alpha[0]', ..."""
        return tuple(f"{d}[{j}]" for j in range(self.n_blades) for d in self.dof_names)

    @property
    def load_names(self):
        """Blade loads in the interleaved order: 'f[j]' (lift) and/or 'm[j]' (moment)."""
        loads = {"h": "f", "alpha": "m"}
        return tuple(f"{loads[d]}[{j}]" for j in range(self.n_blades) for d in self.dof_names)

    @property
    def state_names(self):
        """Coordinates, their rates and the lag states: 'q_c[1]', 'q_c_dot[1]', 'Y0_q_c[1]', ..."""
        return (tuple(self.coordinate_names) + tuple(_dot(n) for n in self.coordinate_names)
                + tuple(self.lag_names))

    def _grouped(self):
        """Permutation from interleaved blade order to grouped-by-dof order (all h, then all alpha)."""
        d = self.n_dof
        return np.array([j * d + a for a in range(d) for j in range(self.n_blades)], dtype=int)

    def _time_scaling(self, omega_0):
        n = self.n_coordinates
        return np.concatenate([np.ones(n), np.full(n, omega_0), np.ones(self.n_lag_states)])

    # ------------------------------------------------------- u-dependent parts
    def second_order(self, u_bar, structure=None):
        """M, C, K, G, H of (3-29) (or (5-2), (5-5)) at the given reduced velocities.

        Parameters
        ----------
        u_bar : float or array_like
            Reduced velocities >= 0; any shape S.
        structure : (mass, damping, stiffness), optional
            Structural matrices in these coordinates, each of shape R + (n_x, n_x)
            (e.g. ``CascadeMatrices.structure_of`` many rotors), replacing the
            model's own; R and S broadcast.

        Returns
        -------
        M : ndarray R + (n_x, n_x)
        C, K : ndarray broadcast(R, S) + (n_x, n_x)
        G : ndarray S + (n_x, n_y)
        H : ndarray S + (n_y, n_y)
        """
        u = check_u_bar(u_bar)[..., None, None]
        n_x = self.n_states
        count = float(np.prod(np.broadcast_shapes(u.shape[:-2], np.shape(structure[0])[:-2]) if structure is not None
                              else u.shape[:-2]))
        check_work(f"{count:.0f} state matrices of {n_x} states", memory=count * 8.0 * (3 * n_x ** 2),
                   flops=count * 2.0 * self.n_coordinates ** 3, calls=count,
                   advice="ask for fewer u_bar values at once")
        Ms, Cs, Ks = self.structural if structure is None else (np.asarray(x, dtype=float) for x in structure)
        Ma, Ca, Ka, Ga = self.aerodynamic
        return (Ms + Ma, Cs + u * Ca, Ks + u**2 * Ka, u**2 * Ga, u * np.diag(self.lag_roots))

    def state_matrix(self, u_bar, omega_0=None, structure=None):
        """First-order state matrix A (3-32)-(3-34) for the state X = (x, x', Y).

        Built for all u_bar values at once (array arithmetic; M is inverted
        once per structure), so ``numpy.linalg.eig(state_matrix(u_values))`` is
        the batched eigenvalue problem of a stability locus.

        Parameters
        ----------
        u_bar : float or array_like, shape S
        omega_0 : float, optional
            Reference frequency (rad/s): time t instead of tau = omega_0 t, and
            the rate states are d/dt.
        structure : (mass, damping, stiffness), optional
            See :meth:`second_order`; pass ``u_bar[None, :]`` with R = (n_rotors, 1)
            for every rotor at every u_bar.

        Returns
        -------
        ndarray, shape broadcast(R, S) + (n_states, n_states)
        """
        A = _first_order(*self.second_order(u_bar, structure), self.lag_input)
        if omega_0 is not None:
            w = check_omega_0(omega_0)
            t = self._time_scaling(w)
            A = w * (t[:, None] * A / t[None, :])
        return A

    def input_matrix(self, omega_0=None, structure=None):
        """B (n_states, N d) for the nondimensional blade loads in interleaved order (:attr:`load_names`).

        Loads: m_j^D* = m_j^D / (pi rho b^4 omega_0^2) (3-11), and for bending
        f_j^D* = l_j^D / (pi rho b^3 omega_0^2); they enter as generalized
        forces W^T u_blade. With ``structure`` (see :meth:`second_order`) the
        shape is R + (n_x, N d).
        """
        mass = self.structural[0] if structure is None else np.asarray(structure[0], dtype=float)
        M = mass + self.aerodynamic[0]
        W = self.blade_basis
        n = self.n_coordinates
        B = np.zeros(M.shape[:-2] + (self.n_states, W.shape[0]))
        B[..., n:2 * n, :] = np.linalg.solve(M, np.broadcast_to(W.T, M.shape[:-2] + W.T.shape))
        if omega_0 is not None:
            w = check_omega_0(omega_0)
            B = w * self._time_scaling(w)[:, None] * B
        return B

    def eigenvalues(self, u_bar, omega_0=None, structure=None):
        """Eigenvalues of :meth:`state_matrix` (one batched ``numpy.linalg.eigvals`` call)."""
        return np.linalg.eigvals(self.state_matrix(u_bar, omega_0, structure))

    def output_matrix(self, outputs="blade"):
        """Output matrix and names for the requested outputs.

        Parameters
        ----------
        outputs : str or sequence of str
            Any of "blade" (blade displacements 'alpha[j]', and 'h[j]' = h_j/b
            for bending-torsion blades, grouped by degree of freedom), "blade_rate"
            ('alpha_dot[j]', ...), "modal" (the coordinates: 'q_c[r]', 'q_s[r]', ...
            or 'xi[k]'), "modal_rate", "lag" (lag states).

        Returns
        -------
        C : ndarray (n_out, n_states)
        names : list of str
        """
        if isinstance(outputs, str):
            kinds = [outputs]
        elif isinstance(outputs, (list, tuple)) and all(isinstance(k, str) for k in outputs):
            kinds = list(outputs)
        else:
            raise TypeError("outputs must be one of " + ", ".join(repr(k) for k in _OUTPUT_KINDS)
                            + f" or a list of them; got {outputs!r}")
        if not kinds:
            raise ValueError("outputs must name at least one of " + ", ".join(repr(k) for k in _OUTPUT_KINDS))
        n, nx = self.n_coordinates, self.n_states
        rows, names = [], []
        order = self._grouped()
        blade_names = [self.blade_names[i] for i in order]
        W = self.blade_basis[order]
        for kind in kinds:
            choice("outputs", kind, _OUTPUT_KINDS)
            if kind in ("blade", "blade_rate"):
                block = np.zeros((W.shape[0], nx))
                off = 0 if kind == "blade" else n
                block[:, off:off + n] = W
                rows.append(block)
                names += blade_names if kind == "blade" else [_dot(b) for b in blade_names]
            elif kind in ("modal", "modal_rate"):
                off = 0 if kind == "modal" else n
                rows.append(np.eye(nx)[off:off + n])
                names += list(self.coordinate_names) if kind == "modal" else \
                    [_dot(c) for c in self.coordinate_names]
            else:
                rows.append(np.eye(nx)[2 * n:])
                names += list(self.lag_names)
        return np.vstack(rows), names

    def state_space(self, u_bar, outputs="blade", omega_0=None, engine_order=None, name=None, structure=None):
        """The model at one reduced velocity as a ``control.StateSpace`` (see :func:`cascade_ss`).

        ``structure`` (see :meth:`second_order`) replaces the structural matrices by those of one
        other rotor in the same coordinates (leading shape () or (1,)). ``name`` defaults to
        "blade_row" ("blade_row_eo<n>" with ``engine_order``).
        """
        name = default_name("blade_row" if engine_order is None else f"blade_row_eo{engine_order}", name)
        u = check_u_bar(u_bar)
        if u.ndim != 0:
            raise ValueError(f"u_bar must be a scalar for a StateSpace model; got shape {u.shape} "
                             "(use state_matrix or eigenvalues for many values)")
        A = self.state_matrix(float(u), omega_0, structure)
        B_loads = self.input_matrix(omega_0, structure)
        if A.ndim != 2:
            if A.shape[:-2] != (1,):
                raise ValueError(f"structure must describe one rotor for a StateSpace model; got leading "
                                 f"shape {A.shape[:-2]}")
            A, B_loads = A[0], B_loads[0]
        order = self._grouped()
        B = B_loads[:, order]
        inputs = [self.load_names[i] for i in order]
        if engine_order is not None:
            T = engine_order_matrix(self.n_blades, engine_order)
            d = self.n_dof
            Tb = np.zeros((self.n_blades * d, 2))
            Tb[d - 1::d] = T                       # moments on the torsion dof (4-6)
            B = np.hstack([B, B_loads @ Tb])
            inputs += ["eo_cos", "eo_sin"]
        C, outnames = self.output_matrix(outputs)
        D = np.zeros((C.shape[0], B.shape[1]))
        return control.ss(A, B, C, D, states=list(self.state_names), inputs=inputs, outputs=outnames, name=name)


@dataclass(frozen=True, eq=False)
class CascadeMatrices(ReadOnly, BladeRowModel):
    """Second-order pieces of a blade-row model, thesis (3-27)-(3-29), for any u_bar.

    The generalized equations in the multiblade coordinates q are

        (mass - 2 D B2) q'' + (damping - 2 u D B1) q' + (stiffness - 2 u^2 D B0) q - 2 u^2 D G Y = basis^T u_blade
        Y' + u diag(lag_roots) Y = L q',      L[y, lag_driver[y]] = 1

    with u = u_bar and D = diag(norms). Everything that depends on u_bar is a
    polynomial in it, so the matrices of many u_bar values (or, stacked by the
    caller, of many rotors) are built with array arithmetic
    (:meth:`second_order`, :meth:`state_matrix`).

    Attributes
    ----------
    n_blades : int
    dof_names : tuple of str
        ('alpha',) or ('h', 'alpha'); blade vectors are ordered blade by blade,
        [h_0/b, alpha_0, h_1/b, alpha_1, ...] (interleaved).
    basis : ndarray (N d, n_q)
        Blade degrees of freedom = basis @ q (P of (2-39), or kron(P, I_2) for
        bending-torsion, or some of its columns for one nodal diameter).
    norms : ndarray (n_q,)
        Diagonal of basis^T basis (D of (3-31)).
    coordinate_names : tuple of str
        'q_c[r]', 'q_s[r]' (torsion) or 'h_c[r]', 'alpha_c[r]', 'h_s[r]', 'alpha_s[r]'.
    nodal_diameter : ndarray of int (n_q,)
        r of each coordinate.
    mass, damping, stiffness : ndarray (n_q, n_q)
        Structural parts basis^T [blade matrix] basis.
    B2, B1, B0 : ndarray (n_q, n_q)
        Standing-wave aerodynamic coefficient blocks (2-42) (without D and the
        factor 2 u_bar^k): the nondimensional airload on the blades is
        basis @ 2 (B2 q'' + u B1 q' + u^2 B0 q + u^2 G Y).
    G : ndarray (n_q, n_y)
        Lag residue columns, one per lag state.
    lag_roots : ndarray (n_y,)
        g of each lag state (H = u_bar diag(lag_roots)).
    lag_driver : ndarray of int (n_y,)
        Coordinate whose rate drives each lag state.
    lag_index : ndarray of int (n_y,)
        Lag l of the fit each state belongs to.
    lag_names : tuple of str
        'Y0_q_c[1]' = lag 0 of coordinate q_c[1].
    axis : float
        The axis the moments are about (the rotor's elastic axis, or the fit's when the rotor gives none),
        fraction of chord aft of the leading edge.
    k_range : tuple
        The fit's reduced-frequency range.
    """

    n_blades: int
    dof_names: tuple
    basis: np.ndarray
    norms: np.ndarray
    coordinate_names: tuple
    nodal_diameter: np.ndarray
    mass: np.ndarray
    damping: np.ndarray
    stiffness: np.ndarray
    B2: np.ndarray
    B1: np.ndarray
    B0: np.ndarray
    G: np.ndarray
    lag_roots: np.ndarray
    lag_driver: np.ndarray
    lag_index: np.ndarray
    lag_names: tuple
    axis: float
    k_range: tuple

    # --------------------------------------------------- BladeRowModel hooks
    @property
    def blade_basis(self):
        """Blade degrees of freedom = basis @ q (P of (2-39))."""
        return self.basis

    @property
    def structural(self):
        """Structural mass, damping and stiffness in q."""
        return self.mass, self.damping, self.stiffness

    @property
    def aerodynamic(self):
        """Airload parts moved to the left-hand side, (3-29): -2 D B2, -2 D B1, -2 D B0, -2 D G."""
        D = self.norms[:, None]
        return -2.0 * D * self.B2, -2.0 * D * self.B1, -2.0 * D * self.B0, -2.0 * D * self.G

    @property
    def basis_inverse(self):
        """D^-1 basis^T: q = basis_inverse @ blade vector (exact for the full basis)."""
        return self.basis.T / self.norms[:, None]

    @property
    def lag_input(self):
        """L (n_y, n_q): Y' + H Y = L q'."""
        L = np.zeros((self.n_lag_states, self.n_coordinates))
        L[np.arange(self.n_lag_states), self.lag_driver] = 1.0
        return L

    def nodal_diameter_states(self):
        """State indices of each nodal diameter: {r: indices into (q, q', Y)}.

        For a tuned rotor the state matrix is block diagonal in these groups
        (3-15)-(3-21), so ``A[..., idx[:, None], idx]`` is the model of nodal
        diameter r alone.
        """
        n = self.n_coordinates
        lag_r = self.nodal_diameter[self.lag_driver] if self.n_lag_states else np.zeros(0, dtype=int)
        out = {}
        for r in np.unique(self.nodal_diameter):
            q = np.flatnonzero(self.nodal_diameter == r)
            y = np.flatnonzero(lag_r == r)
            out[int(r)] = np.concatenate([q, n + q, 2 * n + y])
        return out

    def structure_of(self, rotors):
        """Structural matrices (mass, damping, stiffness) of many rotors in these coordinates.

        Parameters
        ----------
        rotors : sequence of Rotor
            Same number of blades and degrees of freedom as this model.

        Returns
        -------
        tuple of three ndarrays, each (n_rotors, n_q, n_q)
            For :meth:`state_matrix` and :meth:`input_matrix` (``structure=``),
            so that the state matrices of hundreds of rotors are one array and
            one ``numpy.linalg.eig`` call.
        """
        blocks = []
        for rotor in rotors:
            if not isinstance(rotor, Rotor):
                raise TypeError(f"rotors must be rotor_ss.Rotor objects; got {type(rotor).__name__}")
            if rotor.n_blades != self.n_blades or rotor.dof_names != self.dof_names:
                raise ValueError(f"every rotor must have N = {self.n_blades} blades with degrees of freedom "
                                 f"{self.dof_names}; got {rotor!r}")
            blocks.append(rotor.structural_matrices())
        d = self.n_dof
        return _project(self.basis[::d, ::d], blocks)                  # basis = kron(P, I_d)

    def blade_space_aero(self):
        """The airload operators in blade coordinates (aerodynamic influence coefficients, thesis (5-7)-(5-14)).

        With x the blade vector (interleaved) and q = basis_inverse x, the
        nondimensional airloads are

            2 (E2 x'' + u E1 x' + u^2 E0 x + u^2 J Y),   Y' + u diag(lag_roots) Y = L_x x'

        Returns
        -------
        dict
            ``E2``, ``E1``, ``E0`` (N d, N d), ``J`` (N d, n_y), ``L_x`` (n_y, N d),
            ``lag_roots`` (n_y,). Exact for the full basis (all nodal diameters).
        """
        Pi = self.basis_inverse
        return {"E2": self.basis @ self.B2 @ Pi, "E1": self.basis @ self.B1 @ Pi,
                "E0": self.basis @ self.B0 @ Pi, "J": self.basis @ self.G, "L_x": self.lag_input @ Pi,
                "lag_roots": self.lag_roots.copy()}

    def __repr__(self):
        return (f"CascadeMatrices(n_blades={self.n_blades}, dofs={self.dof_names}, n_q={self.n_coordinates}, "
                f"n_lag_states={self.n_lag_states}, axis={self.axis:g})")


# ---------------------------------------------------------------- assembly
def _project(P, blocks):
    """P^T [X_j] P of per-blade d x d blocks in the coordinates of kron(P, I_d), for many rotors.

    Parameters
    ----------
    P : ndarray (N, n_cols)
        Standing-wave columns (2-39).
    blocks : sequence of (mass, damping, stiffness)
        Per rotor, each (N, d, d) (:meth:`Rotor.structural_matrices`).

    Returns
    -------
    tuple of three ndarrays, each (n_rotors, n_cols d, n_cols d)
    """
    n_q = P.shape[1] * blocks[0][0].shape[-1]
    return tuple(np.einsum("jc,rjab,je->rcaeb", P, np.stack([b[i] for b in blocks]), P)
                 .reshape(len(blocks), n_q, n_q) for i in range(3))


def _fit_at(fit, rotor, nodal_diameters):
    """Fit moved to the rotor's elastic axis and selected at the rotor's angles; also the basis and its columns."""
    if rotor.elastic_axis is not None:
        fit = fit.transfer_axis(rotor.elastic_axis)      # the fit itself when already there
    basis = StandingWaveBasis(rotor.n_blades)
    if nodal_diameters is None:
        rs = np.arange(rotor.n_blades // 2 + 1)
    else:
        basis.columns(nodal_diameters)           # ValueError unless integers 0..floor(N/2)
        rs = np.unique(np.atleast_1d(np.asarray(nodal_diameters)))
    sel = fit.select(basis.beta[rs])          # ValueError naming any missing angle
    return fit, basis, rs, sel


def cascade_matrices(rotor, fit, nodal_diameters=None):
    """Second-order pieces (3-27)-(3-29) of a blade row (:class:`CascadeMatrices`).

    Parameters
    ----------
    rotor : Rotor
        Per-blade structure (torsion, or bending-torsion when it has a mass ratio).
    fit : TransientAero
        Transient coefficients holding the rotor's interblade phase angles
        beta_r = 2 pi r / N, r = 0..floor(N/2) (``fit.index_of`` names any
        missing angle). N = 1 with an isolated-airfoil fit at beta = 0 is the
        typical section of Section 3.1.
    nodal_diameters : int or sequence of int, optional
        Keep only these nodal diameters (tuned rotors only: their modes
        decouple, (3-15)-(3-21)).

    Returns
    -------
    CascadeMatrices
    """
    _check_inputs(rotor, fit)
    _check_model_size(rotor, fit)
    if nodal_diameters is not None and not rotor.is_tuned:
        raise ValueError("nodal_diameters: a mistuned rotor couples all nodal diameters (3-29); "
                         "per-nodal-diameter models need a tuned rotor")
    fit, basis, rs, sel = _fit_at(fit, rotor, nodal_diameters)
    d = rotor.n_dof
    dofs = [1] if d == 1 else [0, 1]
    ix = np.ix_(dofs, dofs)
    cols = basis.columns(rs)
    P = basis.P[:, cols]
    kinds = [basis.kind[c] for c in cols]
    rvals = basis.nodal_diameter[cols]
    n_cols = cols.size
    nq = n_cols * d
    big = np.kron(P, np.eye(d))                                  # (N d, n_q)
    norms = np.repeat(basis.norms[cols], d)
    struct = [X[0] for X in _project(P, [rotor.structural_matrices()])]   # basis^T [blade blocks] basis
    # coordinate names
    if d == 1:
        cnames = [f"q_{k}[{r}]" for r, k in zip(rvals, kinds)]
    else:
        cnames = [f"{dof}_{k}[{r}]" for r, k in zip(rvals, kinds) for dof in ("h", "alpha")]
    # aerodynamic blocks
    B = {name: np.zeros((nq, nq)) for name in ("B2", "B1", "B0")}
    n_lag = sel.n_lag
    Glag = np.zeros((n_lag, nq, nq))
    r_index = {r: i for i, r in enumerate(rs)}
    c_of = {(r, k): pos for pos, (r, k) in enumerate(zip(rvals, kinds))}   # (r, kind) -> kept column

    def put(target, r, X, Xt):
        c = c_of[(r, "c")]
        sc = slice(c * d, (c + 1) * d)
        target[..., sc, sc] = X
        if (r, "s") in c_of:
            s = c_of[(r, "s")]
            ss = slice(s * d, (s + 1) * d)
            target[..., ss, ss] = X
            target[..., sc, ss] = -Xt
            target[..., ss, sc] = Xt

    for r in rs:
        i = r_index[r]
        for name in ("B2", "B1", "B0"):
            put(B[name], r, getattr(sel, name)[i][ix], getattr(sel, name + "_tilde")[i][ix])
        for l in range(n_lag):
            put(Glag[l], r, sel.G[i, l][ix], sel.G_tilde[i, l][ix])
    # lag states: one per (lag, coordinate) whose residue column is nonzero
    G_cols, roots, driver, index, lnames = [], [], [], [], []
    for l in range(n_lag):
        for q in range(nq):
            col = Glag[l][:, q]
            if np.any(col != 0):
                r = rvals[q // d]
                G_cols.append(col)
                roots.append(sel.g[r_index[r], l])
                driver.append(q)
                index.append(l)
                lnames.append(f"Y{l}_{cnames[q]}")
    G = np.array(G_cols).T if G_cols else np.zeros((nq, 0))
    roots = np.array(roots, dtype=float)
    if np.any(roots <= 0):
        raise ValueError("an active lag has a root g <= 0 (the model would hold a pure integrator or an "
                         "unstable lag); check the fit's g")
    return CascadeMatrices(
        n_blades=rotor.n_blades, dof_names=rotor.dof_names, basis=big, norms=norms,
        coordinate_names=tuple(cnames), nodal_diameter=np.repeat(rvals, d),
        mass=struct[0], damping=struct[1], stiffness=struct[2],
        B2=B["B2"], B1=B["B1"], B0=B["B0"], G=G, lag_roots=roots,
        lag_driver=np.array(driver, dtype=int), lag_index=np.array(index, dtype=int),
        lag_names=tuple(lnames), axis=fit.axis, k_range=fit.k_range)


def batch_state_matrices(rotors, fit, u_bar, omega_0=None):
    """State matrices of many rotors (same N) at one or many u_bar, stacked for one eig call.

    Parameters
    ----------
    rotors : sequence of Rotor
        n_r rotors with the same number of blades and degrees of freedom
        (e.g. randomly mistuned samples).
    fit : TransientAero
    u_bar : float or array_like (n_u,)

    Returns
    -------
    A : ndarray, shape (n_r, n_x, n_x) or (n_r, n_u, n_x, n_x)
    cm : CascadeMatrices
        The shared model pieces (state names, input and output maps).

    Examples
    --------
    >>> A, cm = batch_state_matrices(rotors, fit, 3.0)          # doctest: +SKIP
    >>> p = numpy.linalg.eigvals(A)                              # doctest: +SKIP
    """
    if isinstance(rotors, Rotor):
        rotors = [rotors]
    if not isinstance(rotors, (list, tuple)):
        raise TypeError(f"rotors must be a list of rotor_ss.Rotor objects; got {type(rotors).__name__}")
    rotors = list(rotors)
    if not rotors:
        raise ValueError("rotors must hold at least one Rotor")
    for i, rotor in enumerate(rotors):
        check_rotor(rotor, f"rotors[{i}]")
    _check_inputs(rotors[0], fit)
    cm = cascade_matrices(rotors[0], fit)
    structure = cm.structure_of(rotors)
    u = check_u_bar(u_bar)
    if u.ndim == 0:
        return cm.state_matrix(u, omega_0, structure), cm
    if u.ndim != 1:
        raise ValueError(f"u_bar must be a scalar or a 1-d array; got shape {u.shape}")
    structure = tuple(x[:, None] for x in structure)
    return cm.state_matrix(u[None, :], omega_0, structure), cm


def cascade_ss(rotor, fit, u_bar, outputs="blade", omega_0=None, engine_order=None, name=None, gust=None):
    """A tuned or mistuned blade row as a ``control.StateSpace``, thesis (3-26)-(3-34).

    States: the multiblade coordinates q (3-26) ('q_c[0]', 'q_c[1]', 'q_s[1]',
    ...; with even N a last 'q_c[N/2]'), their rates ('q_c_dot[1]', ...) and
    the active lag states ('Y0_q_c[1]': lag 0 of q_c[1]); real matrices, dt = 0.

    Parameters
    ----------
    rotor : Rotor
        N >= 1 blades, torsion or bending-torsion.
    fit : TransientAero
        Transient coefficients at the rotor's angles 2 pi r / N, r = 0..floor(N/2),
        (any number of lags), moved to ``rotor.elastic_axis`` when the rotor gives one (else
        the moments are about ``fit.axis``).
    u_bar : float
        Reduced velocity U / (omega_0 b) >= 0.
    outputs : str or sequence of str
        "blade" (default: 'alpha[j]', and 'h[j]' = h_j / b for bending-torsion),
        "blade_rate" ('alpha_dot[j]'), "modal" ('q_c[r]', 'q_s[r]'), "modal_rate",
        "lag"; several may be combined, e.g. ("blade", "blade_rate") for
        joining a disk or shaft model with ``control.interconnect``.
    omega_0 : float, optional
        Reference frequency in rad/s: the model runs in physical time t (and
        rates are d/dt). Default: nondimensional time tau = omega_0 t.
    engine_order : int, optional
        Add two inputs 'eo_cos', 'eo_sin', the coefficients of cos n theta_j and
        sin n theta_j of an engine-order moment pattern, m_j* = eo_cos(t) cos n theta_j
        + eo_sin(t) sin n theta_j, theta_j = 2 pi j / N (thesis (4-6), (4-7)). Phase
        convention: a forcing of complex amplitude f_bar = f_cn + i f_sn (4-8) at the
        excitation frequency omega drives them with eo_cos(t) = Re[f_bar e^{i omega t}],
        eo_sin(t) = Re[-i f_bar e^{i omega t}] (:func:`~rotor_ss.engine_order_signal` gives
        these signals; their complex amplitudes are (f_bar, -i f_bar), as
        :func:`~rotor_ss.engine_order_response` combines them); with f_bar = 1 blade j feels
        cos(omega t - n theta_j), a backward traveling wave (beta = -2 pi n / N).
    name : str, optional
        System name (default "blade_row", or "blade_row_eo<n>" with ``engine_order``).
    gust : GustTransient, optional
        A rational gust fit (:func:`~rotor_ss.fit_gust`): add the gust input signals 'w_g[j]' (upwash over
        U at blade j's leading edge; with ``engine_order`` also 'wg_cos', 'wg_sin') through the gust's lag
        states, docs/theory.md (W7) (:func:`~rotor_ss.gust_cascade_ss`); outputs may then include
        "gust_load" ('m_g[j]', 'f_g[j]').

    Returns
    -------
    control.StateSpace
        Inputs 'm[j]' = m_j^D / (pi rho b^4 omega_0^2) (3-11) (and 'f[j]' =
        l_j^D / (pi rho b^3 omega_0^2) for bending-torsion blades).

    Notes
    -----
    Signal names survive ``control.interconnect`` (connect by name, e.g.
    ``control.interconnect([sys, disk], inputs=[...], outputs=[...])``, as
    :func:`~rotor_ss.blades_on_disk` does), but ``control.feedback``, ``control.minreal``,
    ``control.append`` and the ``*``/``+`` operators return systems with generic names
    ('u[0]', 'y[0]', 'x[0]'); to keep the names, build the connection with
    ``control.interconnect`` (or ``control.summing_junction`` plus ``interconnect``).

    Examples
    --------
    >>> fit = TransientAero.from_table(**table_11_arrays(), axis=0.5)   # doctest: +SKIP
    >>> sys = cascade_ss(Rotor(9, 86.2), fit, u_bar=4.0)                 # doctest: +SKIP
    >>> sys.poles()                                                      # doctest: +SKIP
    """
    if gust is not None:
        from .gust_transient import gust_cascade_ss
        return gust_cascade_ss(rotor, fit, gust, u_bar, outputs=outputs, omega_0=omega_0, engine_order=engine_order,
                               name=name)
    return cascade_matrices(rotor, fit).state_space(u_bar, outputs=outputs, omega_0=omega_0,
                                                                engine_order=engine_order, name=name)


def nodal_diameter_ss(rotor, fit, u_bar, r, outputs="modal", omega_0=None, name=None):
    """One nodal diameter of a tuned rotor as a ``control.StateSpace``, thesis (3-15)-(3-21).

    For a tuned rotor the standing-wave pair (q_cr, q_sr) decouples from the
    other nodal diameters: states q_c[r], q_s[r], their rates and their lag
    states (one coordinate for r = 0 and r = N/2). Its poles are those of the
    full model (:func:`cascade_ss`) that belong to nodal diameter r.

    Parameters
    ----------
    r : int
        Nodal diameter 0..floor(N/2).
    outputs : str or sequence of str
        Default "modal" (q_c[r], q_s[r]); "blade" gives the blade motion of this
        mode alone. Inputs are the blade loads 'm[j]' (projected by P_r^T, (3-15)).
    name : str, optional
        System name (default "blade_row_nd<r>").

    Other parameters as :func:`cascade_ss`.
    """
    _check_inputs(rotor, fit)
    r = integer("r", r, minimum=0, maximum=rotor.n_blades // 2)
    cm = cascade_matrices(rotor, fit, nodal_diameters=[r])
    return cm.state_space(u_bar, outputs=outputs, omega_0=omega_0, name=default_name(f"blade_row_nd{r}", name))


def traveling_wave_matrices(rotor, fit, u_bar, r, direction=1):
    """Complex state matrix of one traveling wave of a tuned rotor (thesis Appendix C).

    A tuned rotor moving as alpha_j = a e^{i j beta} (beta = +beta_r forward,
    direction = +1; -beta_r backward, direction = -1) feels the airload
    2 u_bar^2 [P(p/u_bar) - i direction P~(p/u_bar)] a (Appendix C, (C-5)-(C-12):
    q_c = a, q_s = i direction a), so the blade equation becomes a complex
    system with states (a, a', Y_l) whose harmonic response reproduces A+ (or
    A-) of :meth:`TransientAero.approximate`. The eigenvalues of the forward and
    backward systems together are those of :func:`nodal_diameter_ss` for r.

    Returns
    -------
    A : ndarray of complex, shape S + (n, n)
        For u_bar of shape S; states (a [d], a' [d], lags [d each]).
    """
    _check_inputs(rotor, fit)
    if not rotor.is_tuned:
        raise ValueError("traveling-wave matrices need a tuned rotor (a mistuned rotor couples the waves)")
    direction = integer("direction", direction)
    if direction not in (1, -1):
        raise ValueError(f"direction must be +1 (forward) or -1 (backward); got {direction}")
    r = integer("r", r, minimum=0, maximum=rotor.n_blades // 2)
    fit, basis, rs, sel = _fit_at(fit, rotor, [r])
    sgn = 0.0 if (r == 0 or 2 * r == rotor.n_blades) else float(direction)
    d = rotor.n_dof
    dofs = [1] if d == 1 else [0, 1]
    ix = np.ix_(dofs, dofs)
    X = {name: getattr(sel, name)[0][ix] - 1j * sgn * getattr(sel, name + "_tilde")[0][ix]
         for name in ("B2", "B1", "B0")}
    Gl = sel.G[0][:, dofs][:, :, dofs] - 1j * sgn * sel.G_tilde[0][:, dofs][:, :, dofs]   # (n_lag, d, d)
    active = [(l, b) for l in range(sel.n_lag) for b in range(d) if np.any(Gl[l, :, b] != 0)]
    Ms, Cs, Ks = (X_[0] for X_ in rotor.structural_matrices())
    u = check_u_bar(u_bar)[..., None, None]
    ny = len(active)
    G = np.zeros((d, ny), dtype=complex)
    L = np.zeros((ny, d))
    g = np.zeros(ny)
    for y, (l, b) in enumerate(active):
        G[:, y] = Gl[l, :, b]
        L[y, b] = 1.0
        g[y] = sel.g[0, l]
    # the airload 2 (X2 a'' + u X1 a' + u^2 X0 a + u^2 G Y) moved to the left-hand side, as (3-29)
    return _first_order(Ms - 2 * X["B2"], Cs - 2 * u * X["B1"], Ks - 2 * u**2 * X["B0"], -2 * u**2 * G,
                        u * np.diag(g), L)
