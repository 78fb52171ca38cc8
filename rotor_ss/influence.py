"""Transient aerodynamic influence coefficients of a cascade, thesis Section 5.2, (5-8)-(5-14), Table 12.

Inverting alpha = P q (2-39), q = D^-1 P^T alpha (5-8), and putting it into
the standing-wave airloads (2-40), (2-41) gives the moment on every blade due
to the motion of every blade (5-9), (5-10):

    m = 2 pi rho U^2 b^2 {E2 (b^2/U^2) alpha'' + E1 (b/U) alpha' + E0 alpha + J1 Y}
    (b/U) Y' + g Y = J2 (b/U) alpha'

    E2 = P B2 D^-1 P^T,  E1 = P B1 D^-1 P^T,  E0 = P B0 D^-1 P^T,  J1 = P G,  J2 = L D^-1 P^T      (5-7)

(the flexible-disk matrices of (5-7) without the Phi's; B2, B1, B0, G the
standing-wave blocks of (2-42), L the selection of the coordinate whose rate
drives each lag state). Eliminating the lag states (5-13), the moment on blade
i due to blade j alone is

    m_i = 2 pi rho U^2 b^2 {(E2)_ij (b^2/U^2) alpha_j'' + (E1)_ij (b/U) alpha_j' + (E0)_ij alpha_j
                            + sum_m (H_m)_ij int_0^t exp(-g_m (U/b)(t - t')) alpha_j'(t') dt'}     (5-14)

with H_m = sum of (J1)_ik (J2)_kj over the lag states k of root g_m (the
scan prints b/U in the exponent; the lag equation (5-12),
(b/U) Y' + g Y = J2 (b/U) alpha', gives U/b, g being a root in s = U t / b). The
matrices are circulant (cyclic symmetry: m_1 due to alpha_0 equals m_2 due to
alpha_1, ..., m_0 due to alpha_8 for N = 9), so Table 12 lists column j = 0
only: the moment on blade i due to blade 0. For the isolated airfoil
(Theodorsen) only i = j exists (N = 1).

Summed over the blades with the phase of a traveling wave alpha_j = exp(i j beta),
the coefficients give back the traveling-wave airload of the fit,
sum_j E_0j(k) exp(i j beta_r) = A+(k, beta_r) of ``fit.approximate``
(A- at -beta_r), with E(k) = -k^2 E2 + i k E1 + E0 + sum_m H_m i k / (i k + g_m).

Units: E's multiply alpha (radians) and h/b; for bending-torsion blades the
blade vector is interleaved (h_0/b, alpha_0, h_1/b, ...) and the load vector
(l_0 b, m_0, ...), both per 2 pi rho U^2 b^2 (lift per 2 pi rho U^2 b, moment per
2 pi rho U^2 b^2, as l = 2 pi rho U^2 b (A_A h/b + A_B alpha) and
m = 2 pi rho U^2 b^2 (A_C h/b + A_D alpha), thesis (A2)).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._validate import choice, integer, real_array
from .model import cascade_matrices
from .rotor import Rotor
from .transient import TransientAero
from ._frozen import ReadOnly

__all__ = ["InfluenceCoefficients", "InfluenceTable", "influence_coefficients", "isolated_influence_coefficients"]


@dataclass(frozen=True)
class InfluenceTable(ReadOnly):
    """Moment on blade i due to the motion of blade j (thesis Table 12 layout, j = 0), (5-14).

    Attributes
    ----------
    blade : ndarray of int (N,)
        i = 0..N-1.
    source : int
        j, the moving blade.
    E2, E1, E0 : ndarray (N,) or (N, d, d)
        (E2)_ij, (E1)_ij, (E0)_ij.
    H : ndarray (N, n_roots) or (N, n_roots, d, d)
        (H_m)_ij of each distinct lag root.
    g : ndarray (n_roots,)
        The lag roots g_m (in s = U t / b).
    """

    blade: np.ndarray
    source: int
    E2: np.ndarray
    E1: np.ndarray
    E0: np.ndarray
    H: np.ndarray
    g: np.ndarray

    def to_text(self, digits=4):
        """The table as plain text, one row per blade i (torsion only)."""
        if self.E2.ndim != 1:
            raise ValueError("to_text prints torsion-only tables (one coefficient per entry)")
        head = ["i", "E2", "E1", "E0"] + [f"H (g={g:.3f})" for g in self.g]
        rows = [head]
        for n, i in enumerate(self.blade):
            vals = [self.E2[n], self.E1[n], self.E0[n], *self.H[n]]
            rows.append([str(i)] + [f"{v:.{digits}f}" for v in vals])
        width = [max(len(r[c]) for r in rows) for c in range(len(head))]
        return "\n".join("  ".join(v.rjust(w) for v, w in zip(r, width)) for r in rows)

    def __str__(self):
        try:
            return self.to_text()
        except ValueError:
            return repr(self)


@dataclass(frozen=True, eq=False)
class InfluenceCoefficients(ReadOnly):
    """Transient aerodynamic influence coefficients of an N-bladed row, thesis (5-7)-(5-14).

    Attributes
    ----------
    n_blades : int
    dof_names : tuple of str
        ('alpha',) or ('h', 'alpha').
    E2, E1, E0 : ndarray (N d, N d)
        Apparent mass, damping and stiffness influence matrices (5-7) without Phi.
    J1 : ndarray (N d, n_y)
    J2 : ndarray (n_y, N d)
    lag_roots : ndarray (n_y,)
        g of each lag state.
    axis : float
        Axis of the moments (fraction of chord aft of the leading edge).
    fit : TransientAero
        The transient coefficients they come from (about ``axis``).
    lag_names : tuple of str
        Name of each lag state, after the standing-wave coordinate whose rate
        drives it ('Y0_q_c[1]': lag 0 of q_c[1]).
    """

    n_blades: int
    dof_names: tuple
    E2: np.ndarray
    E1: np.ndarray
    E0: np.ndarray
    J1: np.ndarray
    J2: np.ndarray
    lag_roots: np.ndarray
    axis: float
    fit: TransientAero
    lag_names: tuple = ()

    @property
    def n_dof(self):
        return len(self.dof_names)

    @property
    def roots(self):
        """The distinct lag roots g_m, ascending (5-14)."""
        return _distinct(self.lag_roots)[0]

    @property
    def H(self):
        """H_m = sum over the lag states of root g_m of J1[:, k] J2[k, :], shape (n_roots, N d, N d) (5-14)."""
        roots, label = _distinct(self.lag_roots)
        n = self.E0.shape[0]
        H = np.zeros((roots.size, n, n))
        for m in range(roots.size):
            sel = label == m
            H[m] = self.J1[:, sel] @ self.J2[sel, :]
        return H

    def harmonic(self, k):
        """Blade-to-blade airload matrix for harmonic motion exp(i omega t), k = omega b / U.

        E(k) = -k^2 E2 + i k E1 + E0 + sum_m H_m i k / (i k + g_m); shape
        (len(k), N d, N d). m = 2 pi rho U^2 b^2 E(k) alpha.
        """
        k = np.atleast_1d(real_array("k", k, minimum=0.0, ndim=(0, 1),
                                     allowed="finite and >= 0 (reduced frequency)"))
        s = 1j * k
        E = (-k[:, None, None] ** 2 * self.E2 + s[:, None, None] * self.E1 + self.E0).astype(complex)
        roots = self.roots
        if roots.size:
            E += np.einsum("km,mij->kij", s[:, None] / (s[:, None] + roots[None, :]), self.H)
        return E

    def traveling_wave(self, k, beta):
        """Traveling-wave coefficient sum_j E_0j(k) exp(i j beta) (row 0 of :meth:`harmonic`), (2-4).

        For beta = +beta_r this is A+(k, beta_r), for -beta_r A-(k, beta_r), of
        the fit (``fit.approximate``).

        Parameters
        ----------
        k : array_like (n_k,)
        beta : array_like (n_beta,)
            Interblade phase angles (radians).

        Returns
        -------
        ndarray of complex (n_beta, n_k) or (n_beta, n_k, d, d)
        """
        beta = np.atleast_1d(real_array("beta", beta, ndim=(0, 1)))
        E = self.harmonic(k)
        d, n = self.n_dof, self.n_blades
        row = E[:, :d, :].reshape(E.shape[0], d, n, d)            # (n_k, a, j, b)
        phase = np.exp(1j * np.outer(beta, np.arange(n)))           # (n_beta, j)
        A = np.einsum("bj,kajc->bkac", phase, row)
        return A[..., 0, 0] if d == 1 else A

    def table(self, source=0):
        """Influence coefficients on every blade i due to blade ``source`` (Table 12 layout: source = 0)."""
        j = integer("source", source, minimum=0, maximum=self.n_blades - 1)
        d = self.n_dof
        H = self.H

        def col(X):
            blocks = X.reshape(self.n_blades, d, self.n_blades, d)[:, :, j, :]    # (i, a, b)
            return blocks[:, 0, 0] if d == 1 else blocks

        Hc = np.stack([col(h) for h in H], axis=1) if H.shape[0] else (
            np.zeros((self.n_blades, 0)) if d == 1 else np.zeros((self.n_blades, 0, d, d)))
        return InfluenceTable(blade=np.arange(self.n_blades), source=j, E2=col(self.E2), E1=col(self.E1),
                              E0=col(self.E0), H=Hc, g=self.roots)

    def __repr__(self):
        return (f"InfluenceCoefficients(n_blades={self.n_blades}, dofs={self.dof_names}, "
                f"n_lag_states={self.lag_roots.size}, axis={self.axis:g})")


def _distinct(values, rtol=1e-12):
    """Distinct values (ascending) and the label of each entry."""
    v = np.asarray(values, dtype=float)
    if v.size == 0:
        return v, np.zeros(0, dtype=int)
    order = np.argsort(v)
    sv = v[order]
    new = np.r_[True, np.diff(sv) > rtol * np.maximum(1.0, np.abs(sv[1:]))]
    groups = np.cumsum(new) - 1
    label = np.empty(v.size, dtype=int)
    label[order] = groups
    return sv[new], label


def _template_rotor(n_blades, dof, axis):
    """A rotor with the right blade count, degrees of freedom and axis: the airloads do not depend on its
    structure."""
    if dof == "torsion":
        return Rotor(n_blades, 1.0, elastic_axis=axis)
    return Rotor.bending_torsion(n_blades, mass_ratio=1.0, radius_of_gyration=1.0, bending_frequency_ratio=1.0,
                                 elastic_axis=axis)


def influence_coefficients(fit, n_blades, axis=None, dof="torsion"):
    """Aerodynamic influence coefficients E2, E1, E0, J1, J2 of a cascade, thesis (5-7)-(5-13).

    Parameters
    ----------
    fit : TransientAero
        Transient coefficients at the angles 2 pi r / N, r = 0..floor(N/2)
        (thesis: Table 11 for N = 9, s/c = 1, stagger 45 deg, midchord).
    n_blades : int
        N (1 with an isolated-airfoil fit at beta = 0: the Theodorsen
        self-influence of Table 12).
    axis : float, optional
        Move the fit to this axis first.
    dof : {"torsion", "bending-torsion"}
        Torsion reads type D alone; bending-torsion all four types.

    Returns
    -------
    InfluenceCoefficients
    """
    if not isinstance(fit, TransientAero):
        raise TypeError(f"fit must be a rotor_ss.TransientAero; got {type(fit).__name__}")
    n = integer("n_blades", n_blades, minimum=1)
    choice("dof", dof, ("torsion", "bending-torsion"))
    cm = cascade_matrices(_template_rotor(n, dof, axis), fit)
    aero = cm.blade_space_aero()          # P X D^-1 P^T, P G, L D^-1 P^T of (5-7)
    return InfluenceCoefficients(n_blades=n, dof_names=cm.dof_names, E2=aero["E2"], E1=aero["E1"], E0=aero["E0"],
                                 J1=aero["J"], J2=aero["L_x"], lag_roots=aero["lag_roots"], axis=cm.axis,
                                 fit=fit.transfer_axis(cm.axis), lag_names=cm.lag_names)


def isolated_influence_coefficients(fit=None, axis=0.5, dof="torsion"):
    """Self-influence of the isolated airfoil (Theodorsen), the comparison column of Table 12.

    Parameters
    ----------
    fit : TransientAero, optional
        Isolated-airfoil coefficients at beta = 0 (default: the thesis's
        rational C(p) = (.55 p + .15)/(p + .15), Table 5,
        :func:`~rotor_ss.transient.transient_from_rational_theodorsen`).
    axis : float
        Axis of the moments (default midchord, as Table 12).
    dof : {"torsion", "bending-torsion"}

    Returns
    -------
    InfluenceCoefficients
        With n_blades = 1.
    """
    if fit is None:
        from .transient import transient_from_rational_theodorsen
        fit = transient_from_rational_theodorsen(axis=axis)
    if not isinstance(fit, TransientAero):
        raise TypeError(f"fit must be a rotor_ss.TransientAero; got {type(fit).__name__}")
    if not np.any(np.isclose(fit.beta, 0.0)):
        raise ValueError("an isolated-airfoil fit must hold beta = 0")
    return influence_coefficients(fit.select([0.0]), 1, axis=axis, dof=dof)
