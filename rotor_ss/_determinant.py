"""The flutter determinant of report 001, solved in both parts for speed and frequency.

Every traveling-wave flutter problem of report 001 -- one blade degree of
freedom (Sections 2, 6, 7), the standing-wave pair of one nodal diameter
(Section 5), bending-torsion on a rigid disk (Section 8), one or two
flexible-disk modes (Sections 10, 11) -- reduces, after dividing by
pi rho omega^2 b^4 l (or b^2, b^3, as the section does), to

    [lam^2 K + i lam C - M - A(k)] q = 0,     lam = omega_ref / omega,

with M, C, K real (mass, damping and stiffness, nondimensional, per
reference frequency omega_ref) and A(k) the complex aerodynamic matrix in
Dugundji's normalization (report 001, eq. (61)-(62)). For a given reduced
frequency k = omega b / V the determinant is a polynomial in lam; a root with
lam real and positive satisfies the real and the imaginary part of the
determinant at once (report 001, text after (62)), and gives the flutter
frequency ratio omega / omega_ref = 1 / lam and the reduced velocity
V / (b omega_ref) = 1 / (k lam).

A root lam = lam_R + i lam_I with lam_I > 0 is unstable: near lam = 1 the
imaginary part is the shortfall of damping, lam_I ~ -(zeta_S + zeta_A)
(report 001, eq. (48)). The scan sorts the roots of each case into continuous
branches over a grid of k (as nu = k lam, which stay finite as k -> 0:
docs/theory.md (K2)), follows every physical branch (lam_R > 0) and refines
every sign change of its lam_I in k by a vectorized Illinois (regula falsi)
iteration.

The exact frequency-domain flutter solution of the thesis's blade equations
(``rotor_ss.flutter.frequency_domain_flutter``, the mistuned form of thesis
(B4)) is the same problem with lam = 1 / gamma and A = 2 E(k) / k^2.

This module is private: ``rotor_ss.travelingwave`` and ``rotor_ss.flutter`` build M, C, K, A
and call it.
"""

from __future__ import annotations

import warnings

import numpy as np

from ._crossings import scan_crossings
from ._warnings import AcousticResonanceWarning

__all__ = ["quadratic_roots", "critical_root", "scan_flutter", "dugundji_matrix", "static_divergence",
           "static_coefficients"]


def quadratic_roots(M, C, K, A):
    """Roots lam of det(lam^2 K + i lam C - M - A) = 0, batched.

    Linearized as the standard eigenproblem of the 2n x 2n companion matrix
    [[0, I], [K^-1 (M + A), -i K^-1 C]] acting on [q, lam q].

    Parameters
    ----------
    M, C, K : ndarray, shape (..., n, n)
        Real mass, damping and stiffness matrices (K invertible).
    A : ndarray of complex, shape (..., n, n)

    Returns
    -------
    lam : ndarray of complex, shape (..., 2 n)
    q : ndarray of complex, shape (..., n, 2 n)
        Right null vectors (columns), in the order of ``lam``.
    """
    n = A.shape[-1]
    shape = np.broadcast_shapes(M.shape, C.shape, K.shape, A.shape)
    M, C, K, A = (np.broadcast_to(x, shape) for x in (M, C, K, A))
    k_inv = np.linalg.inv(K)
    comp = np.zeros(shape[:-2] + (2 * n, 2 * n), dtype=complex)
    comp[..., :n, n:] = np.eye(n)
    comp[..., n:, :n] = k_inv @ (M + A)
    comp[..., n:, n:] = -1j * (k_inv @ C)
    lam, vec = np.linalg.eig(comp)
    return lam, vec[..., :n, :]


def critical_root(lam, q):
    """The physical root (Re lam > 0) with the largest imaginary part.

    Returns
    -------
    lam_c : ndarray of complex, shape (...)
        NaN where no root has Re lam > 0.
    q_c : ndarray of complex, shape (..., n)
    """
    physical = lam.real > 0
    im = np.where(physical, lam.imag, -np.inf)
    idx = np.argmax(im, axis=-1)
    lam_c = np.take_along_axis(lam, idx[..., None], axis=-1)[..., 0]
    lam_c = np.where(np.any(physical, axis=-1), lam_c, np.nan + 0j)
    q_c = np.take_along_axis(q, idx[..., None, None], axis=-1)[..., 0]
    return lam_c, q_c


def _normalize(q):
    """Scale mode vectors so that their largest component is 1."""
    big = np.argmax(np.abs(q), axis=-1)
    ref = np.take_along_axis(q, big[..., None], axis=-1)
    ref = np.where(ref == 0, 1.0, ref)
    return q / ref


def scan_flutter(aero, beta, k, M, C, K, *, grid=None, tol=1e-12):
    """Flutter crossings of every case over a reduced-frequency grid, on every branch of roots.

    The roots lam of each case (an (x, beta) pair) on the k grid go to the crossing kernel
    (:func:`rotor_ss._crossings.scan_crossings`, the rule of docs/theory.md (K1)): the growth rate of a
    root is lam_I (unstable > 0, report 001 (48)), the physical roots are those with lam_R > 0, and
    the speed of a root is u = 1 / (k lam_R), lowest at the largest k. Every zero of lam_I on every
    branch is refined; an *onset* is a crossing unstable on its higher-speed side. A root unstable
    already at the largest k is reported (``unstable_at_start``) and hides no later onset.

    Parameters
    ----------
    aero : callable
        ``aero(beta, k)`` with broadcasting float arrays, returning the complex
        matrix A of shape ``broadcast(beta, k).shape + (n, n)``.
    beta : ndarray, shape (n_beta,)
        Interblade phase angles (radians).
    k : ndarray, shape (n_k,)
        Strictly increasing reduced frequencies > 0.
    M, C, K : ndarray, shape (n_x, n_beta, n, n) or broadcastable
        Structural matrices per case; cases are (x, beta) pairs.
    grid : ndarray, optional
        ``aero(beta[:, None], k[None, :])`` if already computed.
    tol : float
        Relative tolerance on k of the crossings.

    Returns
    -------
    dict with
        ``lam`` (n_x, n_beta, n_k, 2n) all roots on the grid, sorted into branches,
        ``lam_c`` (n_x, n_beta, n_k) critical root on the grid (the physical root of largest lam_I),
        ``crossings``: dict of 1-d arrays ``x``, ``beta_index``, ``branch``, ``k``, ``lam`` (real, at
        the crossing), ``mode`` (n_cross, n), ``onset`` (bool), ``resolved``;
        ``unstable_at_start`` (n_x, n_beta) bool: some physical root is unstable at the largest k;
        ``start_lam`` (n_x, n_beta) the least stable physical root there.
    """
    with warnings.catch_warnings():
        # the grid and its refinement sample next to acoustic resonances on purpose (issue 11)
        warnings.simplefilter("ignore", AcousticResonanceWarning)
        return _scan_flutter(aero, beta, k, M, C, K, grid=grid, tol=tol)


def _scan_flutter(aero, beta, k, M, C, K, *, grid=None, tol=1e-12):
    n_beta = beta.size
    A_grid = aero(beta[:, None], k[None, :]) if grid is None else grid       # (n_beta, n_k, n, n)
    n = A_grid.shape[-1]
    M, C, K = (np.asarray(x, dtype=float) for x in (M, C, K))
    lead = np.broadcast_shapes(M.shape[:-2], C.shape[:-2], K.shape[:-2], (1, n_beta))
    M, C, K = (np.broadcast_to(x, lead + (n, n)) for x in (M, C, K))
    n_x = lead[0]
    lam, q = quadratic_roots(M[:, :, None], C[:, :, None], K[:, :, None], A_grid[None])
    lam_c, _ = critical_root(lam, q)
    cases = n_x * n_beta
    Mf, Cf, Kf = (x.reshape(cases, n, n) for x in (M, C, K))
    beta_of = np.tile(np.arange(n_beta), n_x)

    # The kernel follows nu = k lam (= 1 / u_bar + i growth): lam grows like 1 / k as k -> 0 where the
    # aerodynamic stiffness (2 / k^2) E dominates, and nu tends to the wave's zero-frequency limit
    # sqrt(eig(K^-1 2 E(0+))); the roots of a degree of freedom the stiffness does not reach (bending) keep lam
    # finite, nu ~ k. Both are close to linear in k, so the branches stay sorted down the low-frequency tail.
    # The growth rate Im nu, the validity Re nu > 0 and the speed u = 1 / Re nu are those of lam.
    def full(kq, case):
        lam_q, q_q = quadratic_roots(Mf[case], Cf[case], Kf[case], aero(beta[beta_of[case]], kq))
        return kq[:, None] * lam_q, q_q

    def evaluate(kq, case):
        return full(kq, case)[0]

    def growth(v, kq):
        return v.imag

    def valid(v, kq):
        return v.real > 0

    def speed(v, kq):
        with np.errstate(divide="ignore", invalid="ignore"):
            return 1.0 / v.real

    nu = (k[:, None] * lam).reshape(cases, k.size, 2 * n)
    scan = scan_crossings(k, nu, evaluate, growth, valid=valid, speed=speed,
                          lowest_speed_at="last", xtol=tol, vectors=full)
    scan["crossings"]["value"] = scan["crossings"]["value"] / scan["crossings"]["x"]
    scan["branches"] = scan["branches"] / k[:, None]
    cr = scan["crossings"]
    q_r = cr["extra"] if cr["case"].size else np.zeros((0, n), complex)       # the refined roots' null vectors
    # keep real roots only (not a jump between roots)
    lam_r = cr["value"]
    keep = (np.abs(lam_r.imag) <= 1e-7 * np.maximum(1.0, np.abs(lam_r.real))) & np.isfinite(lam_r) & (lam_r.real > 0)
    ix, ib = np.divmod(cr["case"][keep], n_beta)
    crossings = {"x": ix, "beta_index": ib, "branch": cr["branch"][keep], "k": cr["x"][keep],
                 "lam": lam_r[keep].real, "mode": _normalize(q_r[keep]), "onset": cr["onset"][keep],
                 "resolved": cr["resolved"][keep]}
    tracked = scan["branches"].reshape(lam.shape)
    start = scan["unstable_at_start"].reshape(n_x, n_beta, 2 * n)
    last = tracked[..., -1, :]
    start_lam = np.take_along_axis(last, np.argmax(np.where(last.real > 0, last.imag, -np.inf), axis=-1)[..., None],
                                   axis=-1)[..., 0]
    return {"lam": tracked, "lam_c": lam_c, "crossings": crossings, "unstable_at_start": start.any(axis=-1),
            "start_lam": start_lam}


def dugundji_matrix(aero, beta, k, axis):
    """Dugundji's [[l_h, l_alpha], [m_h, m_alpha]] = (2 / k^2) A about ``axis`` (report 001, eq. (62)).

    One ``coefficients`` call for the whole broadcast (beta, k) grid.
    """
    k = np.asarray(k, dtype=float)
    A = aero.coefficients(k, beta, axis=axis)
    return (2.0 / k**2)[..., None, None] * A


#: A root mu of the static problem counts as real (a divergence) when |Im mu| <= REAL_ROOT_RTOL |mu|: the accuracy
#: of the coefficients at k = 0 (the cascade's solver gives them to about 1e-8).
REAL_ROOT_RTOL = 1e-6


def static_divergence(K, A0):
    """Static divergence: the speeds u_bar > 0 at which K - u_bar^2 A0 is singular (docs/theory.md (D1)).

    Divergence is the zero-frequency end of the harmonic problem: with p = 0 the lag states vanish and the
    blade equations reduce to the quasi-steady stiffness K_s - 2 u_bar^2 A(0+, beta). With A0 = 2 A(0+)
    (in the coordinates of K), K - u^2 A0 = K (I - u^2 K^-1 A0), so its zeros are u^2 = 1 / mu for the
    real, positive eigenvalues mu of K^-1 A0; past each one an eigenvalue 1 - u^2 mu of the static stiffness
    (relative to K) turns negative: a static instability sets in.

    Parameters
    ----------
    K : ndarray, shape (..., n, n)
        Real structural stiffness (invertible: every blade has a spring).
    A0 : ndarray, shape (..., n, n)
        The quasi-steady aerodynamic stiffness 2 A(0+) (complex for a traveling wave; real in blade space).

    Returns
    -------
    u : ndarray, shape (..., n)
        Divergence speeds, nan where a root mu is not real and positive, sorted (nan last).
    x : ndarray of complex, shape (..., n, n)
        The static mode of each (columns), largest component 1.
    """
    mu, x = np.linalg.eig(np.linalg.solve(K, A0))
    real = (np.abs(mu.imag) <= REAL_ROOT_RTOL * np.abs(mu)) & (mu.real > 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        u = np.where(real, 1.0 / np.sqrt(np.where(real, mu.real, 1.0)), np.nan)
    order = np.argsort(np.where(np.isnan(u), np.inf, u), axis=-1)
    u = np.take_along_axis(u, order, axis=-1)
    x = np.take_along_axis(x, order[..., None, :], axis=-1)
    x = np.swapaxes(_normalize(np.swapaxes(x, -1, -2)), -1, -2)
    return u, x


def static_coefficients(aero, beta, axis):
    """A(0+, beta) of a model, shape beta.shape + (2, 2), or None (with the reason) when the model gives none at
    k = 0 (a table that starts above k = 0): then divergence cannot be checked."""
    try:
        return np.asarray(aero.coefficients(np.zeros(np.shape(beta)), beta, axis=axis)), ""
    except ValueError as exc:
        return None, str(exc)
