"""The mistuned copies of one rotor: :class:`MistuningModel` (thesis (3-22)-(3-29)) and a spring-coupled
blade ring with uniform damping (Whitehead's setting)."""

from __future__ import annotations

from dataclasses import dataclass, field

import control
import numpy as np

from .._frozen import freeze
from .._validate import check_eig_work, check_u_bar, choice, integer, nonnegative_scalar, positive_scalar, real_array
from ..model import CascadeMatrices, cascade_matrices
from ..multiblade import StandingWaveBasis, engine_order_matrix, interblade_phase_angles, ring_laplacian
from ..rotor import Rotor
from ..transient import TransientAero
from ._kernels import ModalResponse, blade_blocks, modal_stack

__all__ = ["MistuningModel", "coupled_blade_ring"]


def _zero_fit(n_blades):
    """A fit with no airloads at all, at the rotor's angles (structure only)."""
    beta = interblade_phase_angles(n_blades)
    z = np.zeros(beta.size)
    return TransientAero.from_table(beta, B2=z, B1=z, B0=z, axis=0.5, k_range=(0.0, 1e6),
                                    method="no aerodynamics")


@dataclass(frozen=True, eq=False)
class MistuningModel:
    """A tuned reference rotor and the mistuned copies of it that differ in blade frequencies.

    Member i of a batch has blade frequencies ``gamma[i]`` (omega_j / omega_0);
    its structural matrices are those of ``rotor.mistune(gamma[i], through)``
    (thesis (3-22)-(3-24)), in the multiblade coordinates of (3-26) with the
    tuned rotor's aerodynamic blocks (3-29): M = P^T [nu_j] P - 2 D B2,
    C = P^T [2 zeta_j gamma_j nu_j] P - 2 u D B1, K = P^T [nu_j gamma_j^2] P
    - 2 u^2 D B0, G = -2 u^2 D G_lag.

    Parameters
    ----------
    rotor : Rotor
        Tuned reference rotor (torsion or bending-torsion blades).
    fit : TransientAero or None
        Transient airloads at the rotor's angles (:func:`~rotor_ss.cascade_matrices`);
        None for a blade row without aerodynamics (then u_bar plays no role).
    through : {"inertia", "stiffness"}
        How a blade's frequency is changed (:meth:`Rotor.mistune`).
    coupling : float
        Blade-to-blade torsion springs of a shroud or disk ring, as a fraction
        kappa of the reference blade's torsion stiffness nu gamma^2: each
        blade is tied to its two neighbours, K += kappa nu gamma^2 (2 I - S - S^T)
        in blade coordinates, that is kappa nu gamma^2 D_r 2 (1 - cos beta_r)
        on nodal diameter r (the tuned modal frequencies become
        gamma^2 (1 + 2 kappa (1 - cos beta_r))).
    damping : {"blade", "uniform"}
        "blade": each blade's own structural damping 2 zeta_j gamma_j nu_j,
        which moves with its frequency; "uniform": the same dashpot
        2 zeta gamma nu of the reference blade on every blade, unchanged by
        mistuning, so that every mode decays at the same rate (Whitehead's
        assumption; with ``through="stiffness"`` and no aerodynamics the
        dynamic stiffness is exactly R + i omega c I).

    Attributes
    ----------
    matrices : CascadeMatrices
        The tuned reference model (aerodynamic blocks, basis, lag states).
    """

    rotor: Rotor
    fit: TransientAero | None = None
    through: str = "inertia"
    coupling: float = 0.0
    damping: str = "blade"
    matrices: CascadeMatrices = field(init=False, repr=False)
    _P: np.ndarray = field(init=False, repr=False)
    _extra_K: np.ndarray | None = field(init=False, repr=False)
    _uniform_C: np.ndarray | None = field(init=False, repr=False)

    def __post_init__(self):
        if not isinstance(self.rotor, Rotor):
            raise TypeError(f"rotor must be a rotor_ss.Rotor; got {type(self.rotor).__name__}")
        if not self.rotor.is_tuned:
            raise ValueError("the reference rotor of a MistuningModel must be tuned (its members replace the "
                             "blade frequencies); got a mistuned rotor")
        choice("through", self.through, ("inertia", "stiffness"))
        choice("damping", self.damping, ("blade", "uniform"))
        kappa = nonnegative_scalar("coupling", self.coupling,
                                   allowed="finite and >= 0 (ring spring / blade torsion spring)")
        object.__setattr__(self, "coupling", kappa)
        fit = _zero_fit(self.rotor.n_blades) if self.fit is None else self.fit
        cm = cascade_matrices(self.rotor, fit)
        object.__setattr__(self, "matrices", cm)
        n, d = self.rotor.n_blades, self.rotor.n_dof
        P = StandingWaveBasis(n).P
        object.__setattr__(self, "_P", P)
        nq = cm.n_coordinates
        a = d - 1                                               # torsion dof within a coordinate
        extra = None
        if kappa > 0:
            ring = P.T @ ring_laplacian(n) @ P                  # diagonal, D_r 2 (1 - cos beta_r)
            extra = np.zeros((nq, nq))
            extra[a::d, a::d] = kappa * self.rotor.inertia_ratio[0] * self.rotor.frequency_ratio[0] ** 2 * ring
        object.__setattr__(self, "_extra_K", extra)
        uniform = None
        if self.damping == "uniform":
            Ms, Cs, Ks = self.rotor.structural_matrices()          # tuned: the same block on every blade
            uniform = np.kron(np.diag(cm.norms[::d]), Cs[0])
        object.__setattr__(self, "_uniform_C", uniform)
        freeze(self)

    # ------------------------------------------------------------ sizes
    @property
    def n_blades(self):
        return self.rotor.n_blades

    @property
    def n_states(self):
        return self.matrices.n_states

    @property
    def tuned_frequencies(self):
        """Blade frequencies of the tuned reference, (N,)."""
        return self.rotor.frequency_ratio.copy()

    def check_frequencies(self, frequency_ratios):
        """Validate a batch of blade frequencies: shape (R, N), > 0 (a single (N,) row is allowed)."""
        try:
            shape = np.shape(frequency_ratios)
        except (ValueError, TypeError):      # ragged: real_array names it
            shape = ()
        if len(shape) == 2:                  # the work first: checking 1e7 rows element by element takes seconds
            self._check_work(shape[0])
        g = real_array("frequency_ratios", frequency_ratios, minimum=0.0, strict=True, ndim=(1, 2),
                       allowed="finite and > 0 (blade frequencies omega_j / omega_0)")
        g = np.atleast_2d(g)
        if g.shape[1] != self.n_blades:
            raise ValueError(f"frequency_ratios must have one column per blade, shape (n_rotors, "
                             f"{self.n_blades}); got shape {g.shape}")
        if len(shape) != 2:                  # a single row (checked above otherwise)
            self._check_work(g.shape[0])
        return g

    def _check_work(self, n_rotors):
        """Refuse a batch of ``n_rotors`` members beyond the eigenvalue work and memory limits."""
        n_q = self.n_blades * self.rotor.n_dof
        # each member: structural matrices (n_q x n_q), and at least one state matrix and its eigenvalues
        n_x = 2 * n_q + (0 if self.fit is None else self.fit.n_lag * n_q)
        check_eig_work(f"{n_rotors} mistuned rotors of {self.n_blades} blades ({n_x} states)", n_x, n_rotors,
                       extra_memory=8.0 * n_rotors * 3 * n_q ** 2,
                       advice="use fewer rotors (frequency_ratios rows, n_samples) per call")

    def member(self, frequency_ratio):
        """The Rotor of one member (coupling and uniform damping are not part of a Rotor)."""
        return self.rotor.mistune(frequency_ratio, self.through)

    # ------------------------------------------------------- matrices
    def structure(self, frequency_ratios):
        """Structural mass, damping and stiffness of every member, each (R, n_q, n_q) (thesis (3-29)).

        P^T [X_j] P of the per-blade blocks (vectorized :meth:`Rotor.mistune`
        and :meth:`Rotor.structural_matrices`), plus the ring springs and the
        uniform damping of the model.
        """
        g = np.atleast_2d(np.asarray(frequency_ratios, dtype=float))
        Ms, Cs, Ks = blade_blocks(self.rotor, g, self.through)
        M = modal_stack(self._P, Ms)
        C = modal_stack(self._P, Cs) if self._uniform_C is None else \
            np.broadcast_to(self._uniform_C, M.shape).copy()
        K = modal_stack(self._P, Ks)
        if self._extra_K is not None:
            K = K + self._extra_K
        return M, C, K

    def state_matrices(self, frequency_ratios, u_bar):
        """State matrices (3-32)-(3-34) of every member, stacked.

        Parameters
        ----------
        frequency_ratios : array_like (R, N)
        u_bar : float or array_like (n_u,)

        Returns
        -------
        ndarray (R, n_x, n_x), or (R, n_u, n_x, n_x) for an array of u_bar
        """
        g = self.check_frequencies(frequency_ratios)
        u = check_u_bar(u_bar)
        structure = self.structure(g)
        if u.ndim == 0:
            return self.matrices.state_matrix(u, structure=structure)
        if u.ndim != 1:
            raise ValueError(f"u_bar must be a scalar or a 1-d array; got shape {u.shape}")
        return self.matrices.state_matrix(u[None, :], structure=tuple(x[:, None] for x in structure))

    def eigenvalues(self, frequency_ratios, u_bar):
        """Eigenvalues of every member (one batched ``numpy.linalg.eigvals`` call)."""
        return np.linalg.eigvals(self.state_matrices(frequency_ratios, u_bar))

    def load_pattern(self, engine_order):
        """Blade loads of engine order n, T (1, -i) of (4-7), (4-9): moment exp(-i n theta_j) on blade j.

        Interleaved blade order (``matrices.load_names``); a complex vector of
        length N d. Blade j then moves as exp(i (omega t + j beta)) with
        beta = -2 pi n / N: n = 1 forces the backward one-nodal-diameter wave
        (thesis Section 4.1, Figure 16).
        """
        n = integer("engine_order", engine_order, minimum=0)
        d = self.rotor.n_dof
        f = np.zeros(self.n_blades * d, dtype=complex)
        f[d - 1::d] = engine_order_matrix(self.n_blades, n) @ np.array([1.0, -1.0j])
        return f

    def forcing(self, frequency_ratios, engine_order, structure=None):
        """Input vector b (R, n_x) of the engine-order pattern (4-9) for every member (complex)."""
        if structure is None:
            structure = self.structure(self.check_frequencies(frequency_ratios))
        B = self.matrices.input_matrix(structure=structure)            # (R, n_x, N d)
        return B @ self.load_pattern(engine_order)

    def output_matrix(self):
        """C (N, n_x): the torsion angles alpha_j of the blades (3-26)."""
        cm = self.matrices
        d = cm.n_dof
        C = np.zeros((self.n_blades, cm.n_states))
        C[:, :cm.n_coordinates] = cm.basis[d - 1::d]
        return C

    def modal_response(self, frequency_ratios, u_bar, engine_order):
        """Eigendecompositions of every member with the engine-order input (``_kernels.ModalResponse``)."""
        g = self.check_frequencies(frequency_ratios)
        u = check_u_bar(u_bar)
        if u.ndim != 0:
            raise ValueError("u_bar must be a scalar for a forced response")
        structure = self.structure(g)
        A = self.matrices.state_matrix(u, structure=structure)
        b = self.forcing(g, engine_order, structure=structure)
        return ModalResponse(A, b, self.output_matrix())

    def frequency_response(self, frequency_ratios, u_bar, engine_order, omega):
        """Complex blade torsion response to the engine-order pattern, (R, n_w, N) (4-13), (4-14)."""
        w = real_array("omega", omega, ndim=1, allowed="finite (forcing frequencies, omega / omega_0)")
        return self.modal_response(frequency_ratios, u_bar, engine_order).response(w)

    def direct_response(self, frequency_ratios, u_bar, engine_order, omega):
        """The same response by a direct complex solve of the second-order equations, one omega per member.

        Z(i w) q = P^T f with Z = -w^2 M + i w C + K + G (i w I + H)^-1 L i w
        ((3-27), (3-28) at X = X e^{i w tau}); returns alpha = P q, (R, N).
        """
        g = self.check_frequencies(frequency_ratios)
        w = real_array("omega", omega, ndim=(0, 1), allowed="finite (one forcing frequency omega / omega_0 per "
                                                            "member, or one for all)")
        if w.ndim == 1 and w.shape != (g.shape[0],):
            raise ValueError(f"omega must be one frequency or one per member, shape ({g.shape[0]},); got shape "
                             f"{w.shape}")
        w = np.broadcast_to(w, (g.shape[0],))
        u = float(check_u_bar(u_bar))
        cm = self.matrices
        Ms, Cs, Ks = self.structure(g)
        D = cm.norms[:, None]
        iw = (1j * w)[:, None, None]
        Z = iw**2 * (Ms - 2 * D * cm.B2) + iw * (Cs - 2 * u * D * cm.B1) + (Ks - 2 * u**2 * D * cm.B0)
        if cm.n_lag_states:
            lag = iw / (iw + u * cm.lag_roots[None, None, :])                          # (R, 1, n_y)
            Z = Z + (-2 * u**2 * D * cm.G)[None] * lag @ cm.lag_input
        rhs = cm.basis.T @ self.load_pattern(engine_order)
        q = np.linalg.solve(Z, np.broadcast_to(rhs, (g.shape[0], rhs.size))[..., None])[..., 0]
        return q @ cm.basis[cm.n_dof - 1::cm.n_dof].T

    def state_space(self, frequency_ratio, u_bar, engine_order=None, name=None):
        """One member as a ``control.StateSpace`` (inputs 'm[j]' (and 'f[j]'), 'eo_cos', 'eo_sin'; outputs 'alpha[j]').

        Without coupling and with blade damping this is
        ``cascade_ss(self.member(frequency_ratio), fit, u_bar, engine_order=...)``.
        """
        g = self.check_frequencies(frequency_ratio)
        if g.shape[0] != 1:
            raise ValueError("state_space takes the blade frequencies of one member, shape (N,)")
        sys = self.matrices.state_space(u_bar, outputs="blade", engine_order=engine_order,
                                        structure=self.structure(g))
        keep = [i for i, label in enumerate(sys.output_labels) if label.startswith("alpha[")]
        kwargs = {} if name is None else {"name": name}
        return control.ss(sys.A, sys.B, sys.C[keep], sys.D[keep], states=sys.state_labels,
                          inputs=sys.input_labels, outputs=[sys.output_labels[i] for i in keep], **kwargs)

    def __repr__(self):
        aero = "none" if self.fit is None else repr(self.fit)
        return (f"MistuningModel(rotor={self.rotor!r}, aerodynamics={aero}, through={self.through!r}, "
                f"coupling={self.coupling:g}, damping={self.damping!r})")


def coupled_blade_ring(n_blades, coupling, damping_ratio, inertia_ratio=1.0):
    """A ring of torsion blades coupled by springs, with the same damping in every mode (Whitehead's setting).

    No aerodynamics (u_bar plays no role); the blades are mistuned through
    their stiffness and every blade carries the same dashpot 2 zeta nu, so
    that the dynamic stiffness is R(omega) + i omega 2 zeta nu I with R real
    symmetric, the assumption under which Whitehead's bound
    (:func:`whitehead_bound`) holds at every frequency. The tuned modes are
    gamma_r^2 = 1 + 2 kappa (1 - cos beta_r), all decaying at the rate zeta.

    Parameters
    ----------
    n_blades : int
    coupling : float
        kappa, ring spring over blade spring (see :class:`MistuningModel`).
    damping_ratio : float
        zeta of an isolated blade (> 0).
    inertia_ratio : float
        nu (only scales the equations).

    Returns
    -------
    MistuningModel
    """
    zeta = positive_scalar("damping_ratio", damping_ratio, allowed="finite and > 0 (structural damping ratio)")
    rotor = Rotor(n_blades, inertia_ratio, 1.0, zeta)
    return MistuningModel(rotor, None, through="stiffness", coupling=coupling, damping="uniform")


def as_model(rotor, fit, through="inertia"):
    if isinstance(rotor, MistuningModel):
        if fit is not None and fit is not rotor.fit:
            raise ValueError("give the fit either in the MistuningModel or as fit=, not both")
        return rotor
    if not isinstance(rotor, Rotor):
        raise TypeError(f"rotor must be a rotor_ss.Rotor or a MistuningModel; got {type(rotor).__name__}")
    if fit is not None and not isinstance(fit, TransientAero):
        raise TypeError(f"fit must be a rotor_ss.TransientAero or None; got {type(fit).__name__}")
    return MistuningModel(rotor, fit, through=through)
