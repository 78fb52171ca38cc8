"""Multiblade (standing-wave) coordinates of an N-bladed row, thesis (2-39)-(2-42), (3-26)-(3-31).

Blade j of N sits at theta_j = 2 pi j / N. A nodal-diameter mode r has the
interblade phase angle beta_r = 2 pi r / N (thesis, after (2-1)); the motion of
the blades is written as a sum of standing waves (2-22), (3-26)::

    alpha_j = q_c0 + sum_r [q_cr cos j beta_r + q_sr sin j beta_r]  (+ q_c,N/2 cos j pi)

so that alpha = P q with the N x N basis P of (2-39)/(2-42), whose columns are
1, cos j beta_1, sin j beta_1, ..., cos j beta_R, sin j beta_R, R = (N - 1) // 2
(Table 10 for N = 9). For even N the thesis leaves the r = N/2 mode out
(its sine column vanishes); here it is included as a last cosine column,
cos j pi = (-1)^j, so that P is square and invertible for every N >= 1.

The columns are orthogonal (3-30), P^T P = D = diag(N, N/2, N/2, ..., N) (3-31)
(the r = 0 and r = N/2 columns have norm N), so P^-1 = D^-1 P^T.

The traveling-wave basis F_jr = exp(i j beta_r), r = 0..N-1 (thesis (2-3)),
diagonalizes any cyclically symmetric blade-to-blade operator; r > N/2 are
the backward waves beta_r - 2 pi. Engine-order excitation (4-3)-(4-12) is
described by the N x 2 matrix T of (4-7) and by the aliasing rule of (4-12)
(thesis Table 8 for N = 9; the text of Section 4.1 cites it as "Table 9").
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ._frozen import freeze
from ._validate import check_beta, check_work, complex_array, flag, integer, real_array

__all__ = [
    "wrap_beta",
    "phase_angles",
    "fold_beta",
    "signed_beta",
    "wave_index",
    "nodal_diameter",
    "wave_direction",
    "interblade_phase_angles",
    "traveling_wave_angles",
    "standing_wave_basis",
    "standing_wave_norms",
    "traveling_wave_basis",
    "StandingWaveBasis",
    "blade_operator",
    "ring_laplacian",
    "engine_order_matrix",
    "aliased_nodal_diameter",
    "engine_order_table",
]

TWO_PI = 2.0 * np.pi


def _n_blades(n_blades, bytes_per=8.0, square=False):
    """N >= 1, refused when the arrays of the call (``bytes_per`` per blade, or per pair of blades when
    ``square``) would not fit the memory limit (:func:`rotor_ss.work_limits`)."""
    n = integer("n_blades", n_blades, minimum=1)
    size = float(n) ** 2 if square else float(n)
    check_work(f"an {n} x {n} blade-row matrix" if square else f"{n} blade angles", memory=bytes_per * size,
               advice="no blade row has that many blades")
    return n


def wrap_beta(beta):
    """Reduce phase angles to [0, 2 pi)."""
    out = np.mod(check_beta(beta), TWO_PI)
    return np.where(np.isclose(out, TWO_PI, rtol=0, atol=1e-12), 0.0, out)


def phase_angles(beta):
    """Validate interblade phase angles (radians) and reduce them to [0, 2 pi), keeping their order.

    Returns
    -------
    ndarray, shape (n,)
    """
    beta = np.atleast_1d(check_beta(beta, ndim=(0, 1)))
    if beta.size == 0:
        raise ValueError("beta must hold at least one interblade phase angle (radians); got an empty array")
    return wrap_beta(beta)


def fold_beta(beta):
    """Validate phase angles and fold them into [0, pi], thesis (2-10) and Appendix A.

    An angle beta in (pi, 2 pi) (modulo 2 pi) is the backward wave of 2 pi - beta: its A-bar is that
    of 2 pi - beta and its A-double-bar the negative, so one set of coefficients at 2 pi - beta
    describes both (``TransientAero.select`` negates the tilde terms when asked for beta > pi).
    Duplicates after folding are kept once, in the order of first appearance.

    Returns
    -------
    ndarray, shape (n,)
        Distinct folded angles in [0, pi].
    """
    w = phase_angles(beta)
    folded = np.where(w > np.pi, TWO_PI - w, w)
    folded = np.where(np.isclose(folded, np.pi, rtol=0, atol=1e-12), np.pi, folded)
    _, first = np.unique(np.round(folded, 10), return_index=True)
    return folded[np.sort(first)]


def signed_beta(beta):
    """Interblade phase angles in (-pi, pi] (radians): negative for backward waves.

    The vocabulary of every result: ``interblade_phase`` is this angle; 0 < beta < pi is a forward
    wave (in the direction of rotation), -pi < beta < 0 a backward one (thesis, after (2-1)).
    """
    w = wrap_beta(beta)
    out = np.where(w > np.pi + 1e-12, w - TWO_PI, w)
    return float(out) if np.ndim(out) == 0 else out


def _index(beta, n):
    """r = N beta / (2 pi) mod N and whether beta is (within 1e-6) a multiple of 2 pi / N."""
    x = np.asarray(beta, dtype=float) * n / TWO_PI
    r = np.round(x)
    return np.mod(r, n).astype(int), np.abs(x - r) < 1e-6


def wave_index(beta, n_blades):
    """The traveling-wave index r = N beta / (2 pi) mod N, in 0..N-1 (report 001, eq. (4e); thesis (2-3)).

    r > N/2 is the backward wave of N - r nodal diameters. This is the column of the traveling-wave
    basis F (:func:`traveling_wave_basis`), not the nodal diameter (:func:`nodal_diameter`).

    Raises
    ------
    ValueError
        If an angle is not a multiple of 2 pi / N (within 1e-6).
    """
    n = _n_blades(n_blades)
    b = check_beta(beta)
    r, whole = _index(b, n)
    if not np.all(whole):
        raise ValueError(f"beta must be multiples of 2 pi / N = {TWO_PI / n:.6g} rad (N = {n}) to be a wave of the "
                         f"rotor (report 001, eq. (4e)); got {beta!r}")
    return int(r) if r.ndim == 0 else r


def nodal_diameter(beta, n_blades):
    """Nodal diameters min(r, N - r) of interblade phase angles beta = 2 pi r / N (thesis (2-39), Table 8).

    The number of nodal diameters of the standing-wave pair a traveling wave belongs to; its
    direction is :func:`wave_direction`. (The raw index r is :func:`wave_index`.)

    Raises
    ------
    ValueError
        If an angle is not a multiple of 2 pi / N (within 1e-6).
    """
    n = _n_blades(n_blades)
    r = np.asarray(wave_index(beta, n))
    out = np.minimum(r, n - r) % n if n > 1 else np.zeros_like(r)
    return int(out) if out.ndim == 0 else out


def wave_direction(beta):
    """"forward" (0 < beta < pi, the direction of rotation), "backward" (pi < beta < 2 pi) or "standing"
    (beta = 0 or pi), modulo 2 pi (thesis, after (2-1))."""
    w = np.atleast_1d(signed_beta(beta))
    out = np.where(np.isclose(w, 0.0, atol=1e-9) | np.isclose(np.abs(w), np.pi, atol=1e-9), "standing",
                   np.where(w > 0, "forward", "backward"))
    return str(out[0]) if np.ndim(beta) == 0 else out.astype(object)


def interblade_phase_angles(n_blades):
    """Interblade phase angles beta_r = 2 pi r / N of the standing-wave pairs, r = 0..floor(N/2).

    Thesis, definition after (2-1). These are the angles at which a transient
    fit must hold coefficients for an N-bladed rotor (the backward waves
    -beta_r are carried by the tilde terms).

    Parameters
    ----------
    n_blades : int
        Number of blades N >= 1.

    Returns
    -------
    ndarray, shape (floor(N/2) + 1,)
        Angles in radians, in [0, pi].
    """
    n = _n_blades(n_blades)
    return TWO_PI * np.arange(n // 2 + 1) / n


def traveling_wave_angles(n_blades):
    """Traveling-wave phase angles beta_r = 2 pi r / N, r = 0..N-1 (thesis (2-3)).

    Angles above pi are backward waves (beta_r - 2 pi in (-pi, 0)).
    """
    n = _n_blades(n_blades)
    return TWO_PI * np.arange(n) / n


def _columns(n):
    """Per column of P: (nodal diameter r, kind 'c' or 's')."""
    cols = [(0, "c")]
    for r in range(1, (n - 1) // 2 + 1):
        cols += [(r, "c"), (r, "s")]
    if n % 2 == 0 and n > 1:
        cols.append((n // 2, "c"))
    return cols


def standing_wave_basis(n_blades):
    """The standing-wave basis P (N x N), thesis (2-39), (2-42), Table 10.

    Row j (blade j), columns 1, cos j beta_1, sin j beta_1, ..., and for even N
    a last column cos j pi (the r = N/2 mode that the thesis leaves out).

    Parameters
    ----------
    n_blades : int
        Number of blades N >= 1.

    Returns
    -------
    ndarray, shape (N, N)
    """
    n = _n_blades(n_blades, bytes_per=24.0, square=True)
    j = np.arange(n)[:, None]
    cols = _columns(n)
    r = np.array([c[0] for c in cols])[None, :]
    is_sin = np.array([c[1] == "s" for c in cols])[None, :]
    angle = j * r * TWO_PI / n
    P = np.where(is_sin, np.sin(angle), np.cos(angle))
    # exact zeros and ones where they belong (e.g. cos(j pi), sin(j pi / 3 * 3))
    P[np.abs(P) < 1e-15] = 0.0
    return P


def standing_wave_norms(n_blades):
    """Diagonal of D = P^T P, thesis (3-30), (3-31): N for r = 0 and r = N/2, N/2 otherwise."""
    n = _n_blades(n_blades)
    norms = np.full(n, n / 2.0)
    norms[0] = n
    if n % 2 == 0 and n > 1:
        norms[-1] = n
    return norms


def traveling_wave_basis(n_blades):
    """Traveling-wave basis F, F[j, r] = exp(i j beta_r), r = 0..N-1 (thesis (2-3)).

    F is N times unitary: F^-1 = F^H / N.
    """
    n = _n_blades(n_blades, bytes_per=32.0, square=True)
    j = np.arange(n)
    return np.exp(1j * TWO_PI * np.outer(j, j) / n)


def blade_operator(coefficients, matrix=None):
    """Blade-to-blade matrix E = F diag(A_r) F^-1 of a cyclically symmetric operator (thesis (2-4)).

    With blade motion alpha = F a (traveling-wave amplitudes a_r, thesis (2-3)),
    the loads are m_j = sum_r A_r a_r e^{i j beta_r}, so m = E alpha.

    Parameters
    ----------
    coefficients : array_like, shape (..., N) or (..., N, d, d)
        Traveling-wave coefficients A(beta_r) for r = 0..N-1 (scalars for one
        degree of freedom per blade, d x d matrices for d of them).
    matrix : bool, optional
        Whether the last two axes are d x d matrices; by default they are
        when ``coefficients`` has at least 3 dimensions and square last axes.

    Returns
    -------
    ndarray of complex, shape (..., N, N) or (..., N d, N d)
        Blade-space operator; for d > 1 the blade vector is ordered blade by
        blade, [x_0 (d values), x_1, ...].
    """
    A = complex_array("coefficients", coefficients)
    if matrix is None:
        matrix = A.ndim >= 3 and A.shape[-1] == A.shape[-2]
    matrix = flag("matrix", matrix)
    if A.ndim < (3 if matrix else 1) or (matrix and A.shape[-1] != A.shape[-2]):
        raise ValueError(f"coefficients must have shape (..., N) (one degree of freedom) or (..., N, d, d) with "
                         f"matrix=True; got shape {A.shape}")
    n = A.shape[-3] if matrix else A.shape[-1]
    if n == 0:
        raise ValueError("coefficients must hold one coefficient per traveling wave, N >= 1; got none")
    F = traveling_wave_basis(n)
    Fi = F.conj().T / n
    if not matrix:
        return np.einsum("jr,...r,rk->...jk", F, A, Fi)
    d = A.shape[-1]
    E = np.einsum("jr,...rab,rk->...jakb", F, A, Fi)
    return E.reshape(E.shape[:-4] + (n * d, n * d))

def ring_laplacian(n_blades):
    """2 I - S - S^T (S the cyclic shift, N x N): unit springs from every blade or sector to its two neighbours.

    Circulant, so the standing-wave basis diagonalizes it: 2 (1 - cos beta_r) on
    nodal diameter r. Zero for N = 1; for N = 2 the two neighbours are the same
    blade, [[2, -2], [-2, 2]] (a spring on either side).
    """
    n_blades = _n_blades(n_blades, bytes_per=32.0, square=True)
    S = np.roll(np.eye(n_blades), 1, axis=0)
    return 2.0 * np.eye(n_blades) - S - S.T


@dataclass(frozen=True, eq=False)
class StandingWaveBasis:
    """The standing-wave coordinates of an N-bladed row (thesis (2-39)-(2-42), (3-31)).

    Attributes
    ----------
    n_blades : int
    P : ndarray (N, N)
        Basis, alpha = P q (Table 10 for N = 9).
    norms : ndarray (N,)
        Diagonal of D = P^T P (3-31).
    P_inv : ndarray (N, N)
        D^-1 P^T.
    beta : ndarray (floor(N/2) + 1,)
        Interblade phase angles of the nodal diameters r = 0..floor(N/2).
    nodal_diameter : ndarray of int (N,)
        r of each column.
    kind : tuple of str (N,)
        'c' (cos j beta_r) or 's' (sin j beta_r) for each column.
    """

    n_blades: int
    P: np.ndarray = field(init=False)
    norms: np.ndarray = field(init=False)
    P_inv: np.ndarray = field(init=False)
    beta: np.ndarray = field(init=False)
    nodal_diameter: np.ndarray = field(init=False)
    kind: tuple = field(init=False)

    def __post_init__(self):
        n = _n_blades(self.n_blades, bytes_per=40.0, square=True)
        cols = _columns(n)
        P = standing_wave_basis(n)
        norms = standing_wave_norms(n)
        object.__setattr__(self, "n_blades", n)
        object.__setattr__(self, "P", P)
        object.__setattr__(self, "norms", norms)
        object.__setattr__(self, "P_inv", P.T / norms[:, None])
        object.__setattr__(self, "beta", interblade_phase_angles(n))
        object.__setattr__(self, "nodal_diameter", np.array([c[0] for c in cols], dtype=int))
        object.__setattr__(self, "kind", tuple(c[1] for c in cols))
        freeze(self)

    @property
    def D(self):
        """D = P^T P as a matrix (3-31)."""
        return np.diag(self.norms)

    def columns(self, nodal_diameters=None):
        """Indices of the columns of the given nodal diameters (all by default)."""
        if nodal_diameters is None:
            return np.arange(self.n_blades)
        want = np.atleast_1d(nodal_diameters)
        top = self.n_blades // 2
        if want.dtype.kind not in "iu" or np.any(want < 0) or np.any(want > top):
            raise ValueError(f"nodal_diameters must be integers 0..{top} for N = {self.n_blades}; "
                             f"got {nodal_diameters!r}")
        return np.flatnonzero(np.isin(self.nodal_diameter, want))

    def labels(self, prefix="q"):
        """Column names such as 'q_c[0]', 'q_c[1]', 'q_s[1]', ... (python-control vector signals)."""
        return [f"{prefix}_{k}[{r}]" for r, k in zip(self.nodal_diameter, self.kind)]

    def __repr__(self):
        return f"StandingWaveBasis(n_blades={self.n_blades})"


def engine_order_matrix(n_blades, engine_order):
    """Engine-order forcing matrix T (N x 2), thesis (4-7).

    T[j] = [cos n theta_j, sin n theta_j], theta_j = 2 pi j / N; the blade
    moments of engine order n are m* = T {f_cn cos n Omega t - f_sn sin n Omega t,
    f_cn sin n Omega t + f_sn cos n Omega t} (4-6).
    """
    n = _n_blades(n_blades)
    order = integer("engine_order", engine_order, minimum=0)
    theta = TWO_PI * np.arange(n) / n
    return np.column_stack([np.cos(order * theta), np.sin(order * theta)])


def aliased_nodal_diameter(n_blades, engine_order):
    """The nodal diameter r an engine order n excites in a tuned rotor, thesis (4-11), (4-12).

    r = n mod N folded into 0..floor(N/2): an engine order excites a structural
    mode whenever n + r or n - r is a multiple of N (Table 8 for N = 9).

    Returns
    -------
    r : int
        Nodal diameter.
    sign : int
        +1 if the forcing pattern turns in the sense of the engine order
        (n mod N < N/2), -1 if aliasing reverses it (the sine part of the
        pattern changes sign), 0 for r = 0 or r = N/2 (standing patterns).
    """
    n = _n_blades(n_blades)
    order = integer("engine_order", engine_order, minimum=0)
    m = order % n
    if m == 0 or 2 * m == n:
        return m, 0
    if 2 * m < n:
        return m, 1
    return n - m, -1


def engine_order_table(n_blades, max_order):
    """Engine orders 0..max_order grouped by the nodal diameter they excite (thesis Table 8).

    Returns
    -------
    dict
        {r: [n, ...]} for r = 0..floor(N/2).
    """
    n = _n_blades(n_blades)
    top = integer("max_order", max_order, minimum=0)
    check_work(f"engine_order_table({n}, {top}), a table of {top + 1} engine orders",
               memory=40.0 * (top + 1) + 8.0 * (n // 2 + 1),
               advice="list fewer orders (aliased_nodal_diameter(N, n) answers one order)")
    orders = np.arange(top + 1)
    m = orders % n
    r = np.minimum(m, n - m)                        # (4-12): the nodal diameter of each order
    return {int(nd): orders[r == nd].tolist() for nd in range(n // 2 + 1)}
