"""Batched numerical kernels for many rotors at once (issue 8); private.

Everything here works on stacks: the leading axis runs over rotors (or over
rotors and reduced velocities), and one numpy call does the work of a Python
loop over them.

* :func:`blade_blocks` - per-blade mass, damping and stiffness blocks of many
  mistuned copies of a rotor, from their blade frequencies (thesis (3-22)-(3-24)).
* :func:`modal_stack` - the same in the multiblade coordinates, P^T [x_j] P (3-29).
* :class:`ModalResponse` - the eigendecomposition A = V diag(lambda) V^-1 of
  every state matrix, kept so that the frequency response
  H(i w) = C V diag(1 / (i w - lambda)) V^-1 b is evaluated at any number of
  frequencies without solving anything again (thesis (4-13), (4-14)).
* :func:`golden_maximum` - vectorized golden-section search (one interval per rotor).
"""

from __future__ import annotations

import numpy as np

GOLDEN = (np.sqrt(5.0) - 1.0) / 2.0


def blade_blocks(rotor, gamma, through="inertia"):
    """Per-blade structural blocks of mistuned copies of ``rotor`` (vectorized :meth:`Rotor.mistune`).

    Parameters
    ----------
    rotor : Rotor
        Reference rotor; its blade frequencies gamma_0j are replaced.
    gamma : ndarray (R, N)
        New blade frequencies omega_j / omega_0 of each of R rotors.
    through : {"inertia", "stiffness"}
        "inertia": nu_j = nu_0j (gamma_0j / gamma_j)^2 (and mu_j likewise), the
        springs stay (3-24); "stiffness": the inertias stay.

    Returns
    -------
    Ms, Cs, Ks : ndarray (R, N, d, d)
        The blocks of :meth:`Rotor.structural_matrices` for every rotor.
    """
    g = np.asarray(gamma, dtype=float)
    nu = np.broadcast_to(rotor.inertia_ratio, g.shape)
    scale = (rotor.frequency_ratio / g) ** 2 if through == "inertia" else np.ones_like(g)
    nu = nu * scale
    z = rotor.damping_ratio
    R, n = g.shape
    if rotor.mass_ratio is None:
        return (nu[..., None, None], (2 * z * g * nu)[..., None, None], (nu * g**2)[..., None, None])
    mu = rotor.mass_ratio * scale
    x = rotor.static_unbalance
    gh = rotor.bending_frequency_ratio * g
    zh = rotor.bending_damping_ratio
    M = np.zeros((R, n, 2, 2))
    C = np.zeros((R, n, 2, 2))
    K = np.zeros((R, n, 2, 2))
    M[..., 0, 0], M[..., 0, 1], M[..., 1, 0], M[..., 1, 1] = mu, -mu * x, -mu * x, nu
    C[..., 0, 0], C[..., 1, 1] = 2 * zh * gh * mu, 2 * z * g * nu
    K[..., 0, 0], K[..., 1, 1] = mu * gh**2, nu * g**2
    return M, C, K


def modal_stack(P, blocks):
    """P^T [X_j] P for a stack of per-blade blocks (thesis (3-29)).

    Parameters
    ----------
    P : ndarray (N, n_cols)
        Standing-wave basis columns (2-39).
    blocks : ndarray (R, N, d, d)

    Returns
    -------
    ndarray (R, n_cols d, n_cols d)
        In the coordinate order of :class:`~rotor_ss.model.CascadeMatrices`
        (degree of freedom fastest).
    """
    R, n, d, _ = blocks.shape
    nc = P.shape[1]
    if d == 1:
        return np.einsum("jc,rj,je->rce", P, blocks[..., 0, 0], P, optimize=True)
    out = np.einsum("jc,rjab,je->rcaeb", P, blocks, P, optimize=True)
    return out.reshape(R, nc * d, nc * d)


class ModalResponse:
    """Eigendecompositions of a stack of state-space models, reused at every frequency.

    For each model A = V diag(lambda) V^-1 (one ``numpy.linalg.eig`` call on
    the whole stack), W = V^-1 b by one batched ``numpy.linalg.solve`` (no
    inverse is formed) and the residues X[p, k] = (C V)[p, k] W[k]. Then

        H(i w) = C (i w I - A)^-1 b = sum_k X[:, k] / (i w - lambda_k)

    at any frequency, the steady state of thesis (4-13)-(4-14).

    Parameters
    ----------
    A : ndarray (R, n_x, n_x)
    b : ndarray (R, n_x) or (n_x,), complex allowed
        Input vector (one input, e.g. the engine-order pattern T (1, -i) (4-9)).
    C : ndarray (n_out, n_x) or (R, n_out, n_x)
    """

    def __init__(self, A, b, C):
        lam, V = np.linalg.eig(A)
        R, nx = lam.shape
        b = np.broadcast_to(np.asarray(b), (R, nx))
        W = np.linalg.solve(V, b[..., None])[..., 0]                    # V^-1 b, (R, n_x)
        C = np.asarray(C)
        CV = (C @ V.real + 1j * (C @ V.imag)) if not np.iscomplexobj(C) else C @ V   # real C: two real products
        self.eigenvalues = lam
        self.residues = CV * W[:, None, :]                               # (R, n_out, n_x)

    def response(self, omega, block=None):
        """H(i w) for every model and frequency, shape (R, n_w, n_out), complex.

        Parameters
        ----------
        omega : ndarray (n_w,)
            Frequencies (same time unit as A).
        block : int, optional
            Models per batched matrix product; default: as many as keep the
            temporary 1 / (i w - lambda) array near 4 MB (in cache: larger
            blocks are slower).
        """
        w = np.asarray(omega, dtype=float)
        R, nx = self.eigenvalues.shape
        if block is None:
            block = max(1, int(2.5e5 // max(1, nx * w.size)))
        out = np.empty((R, w.size, self.residues.shape[1]), dtype=complex)
        iw = 1j * w
        for s in range(0, R, block):
            sl = slice(s, s + block)
            kernel = np.subtract(iw[None, :, None], self.eigenvalues[sl, None, :])   # (r, n_w, n_x)
            np.reciprocal(kernel, out=kernel)                                        # 1 / (i w - lambda)
            np.matmul(kernel, np.swapaxes(self.residues[sl], 1, 2), out=out[sl])
        return out

    def response_at(self, omega):
        """H(i w_r) at one frequency per model, shape (R, n_out); ``omega`` (R,)."""
        kernel = 1.0 / (1j * np.asarray(omega, dtype=float)[:, None] - self.eigenvalues)   # (R, n_x)
        return np.einsum("rpk,rk->rp", self.residues, kernel)


def golden_maximum(fun, a, b, iterations=40):
    """Maximize ``fun`` on one interval per model, all at once (golden-section search).

    Parameters
    ----------
    fun : callable
        ``fun(x)`` with x of shape (R,) returns (R,) values.
    a, b : ndarray (R,)
        Interval ends.
    iterations : int
        Each shrinks the intervals by 0.618.

    Returns
    -------
    x, f : ndarray (R,)
        Best point found and its value.
    """
    a = np.array(a, dtype=float)
    b = np.array(b, dtype=float)
    c = b - GOLDEN * (b - a)
    d = a + GOLDEN * (b - a)
    fc, fd = fun(c), fun(d)
    for _ in range(iterations):
        left = fc >= fd                    # maximum in [a, d]
        b = np.where(left, d, b)
        a = np.where(left, a, c)
        new_c = np.where(left, b - GOLDEN * (b - a), d)
        new_d = np.where(left, c, a + GOLDEN * (b - a))
        x_new = np.where(left, new_c, new_d)
        f_new = fun(x_new)
        fc, fd = np.where(left, f_new, fd), np.where(left, fc, f_new)
        c = new_c
        d = new_d
    x = np.where(fc >= fd, c, d)
    return x, np.maximum(fc, fd)
