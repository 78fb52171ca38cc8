"""Numerics of the transient (Pade) fits; the public entry point is :func:`rotor_ss.fit_transient`.

Everything here works on folded phase angles (each in [0, pi]) and on
standing-wave data already sampled from an aerodynamic model; it returns plain
dictionaries of arrays that :mod:`rotor_ss.transient` turns into a
:class:`~rotor_ss.transient.TransientAero`. Inputs are validated by the
public functions; these helpers trust them.

The fitted form is that of thesis (2-18)/(2-19): per phase angle beta and per
type (entry of [[A, B], [C, D]])

    P(s)  = B2 s^2 + B1 s + B0 + sum_l G_l s / (s + g_l),       A-bar(k)  = P(ik)
    P~(s) = B2~ s^2 + B1~ s + B0~ + sum_l G~_l s / (s + g_l),   A-dbar(k) = -i P~(ik)

so the data the tilde part is fitted to is P~(ik) = i A-dbar(k): its real part
is -A-dbar_I and its imaginary part A-dbar_R, the substitution that Appendix A
prescribes ("replace A-bar_R by -A-dbar_I and A-bar_I by A-dbar_R").
"""

from __future__ import annotations

import numpy as np

from .aero.notation import standing_wave_parts

# Order of the four types in the flattened data: [[A, B], [C, D]].
TYPE_ENTRIES = ((0, 0), (0, 1), (1, 0), (1, 1))


# ---------------------------------------------------------------------------- sampling
def sample_standing_wave(aero, k, beta, axis):
    """A-bar and A-double-bar of a model on a (beta, k) grid, thesis (2-10).

    A+ is the model's coefficient at +beta, A- at -beta; both are requested in
    one call so that a model which solves once per distinct angle (Whitehead)
    shares the solves of beta = 0 and pi.

    Returns
    -------
    A_bar, A_dbar : ndarray of complex, shape (n_beta, n_k, 2, 2)
    """
    coefficients = getattr(aero, "coefficients", None)
    if not callable(coefficients):
        raise TypeError(f"aero must be an aerodynamic model with a method coefficients(k, beta, axis) "
                        f"(WhiteheadCascade, IsolatedAirfoil, TabulatedAero, ...); got {aero!r}")
    n = beta.size
    both = np.concatenate([beta, -beta])
    A = np.asarray(coefficients(k[None, :], both[:, None], axis=axis))
    expected = (2 * n, k.size, 2, 2)
    if A.shape != expected:
        raise ValueError(f"aero.coefficients(k, beta, axis) must return shape broadcast(k, beta) + (2, 2) = "
                         f"{expected}; {aero!r} returned shape {A.shape}")
    if not np.issubdtype(A.dtype, np.number):
        raise TypeError(f"aero.coefficients must return numbers; {aero!r} returned dtype {A.dtype}")
    A = A.astype(complex)
    if not np.all(np.isfinite(A)):
        bad = np.argwhere(~np.all(np.isfinite(A), axis=(2, 3)))[0]
        raise ValueError(f"aero.coefficients returned non-finite coefficients (first at beta = "
                         f"{both[bad[0]]:.6g} rad, k = {k[bad[1]]:.6g}); the fit needs finite data")
    return standing_wave_parts(A[:n], A[n:])


def flatten_parts(A_bar, A_dbar):
    """Data of the eight fitted functions: P(ik) = A-bar, P~(ik) = i A-dbar.

    Returns
    -------
    ndarray of complex, shape (n_beta, n_k, 8)
        Columns 0-3: the mean part of types A, B, C, D; 4-7: the tilde part.
    """
    mean = np.stack([A_bar[..., i, j] for i, j in TYPE_ENTRIES], axis=-1)
    tilde = np.stack([1j * A_dbar[..., i, j] for i, j in TYPE_ENTRIES], axis=-1)
    return np.concatenate([mean, tilde], axis=-1)


def unflatten(values):
    """(..., 8) -> mean (..., 2, 2), tilde (..., 2, 2), inverse of the column order of :func:`flatten_parts`."""
    values = np.asarray(values)
    mean = np.zeros(values.shape[:-1] + (2, 2), dtype=values.dtype)
    tilde = np.zeros_like(mean)
    for c, (i, j) in enumerate(TYPE_ENTRIES):
        mean[..., i, j] = values[..., c]
        tilde[..., i, j] = values[..., 4 + c]
    return mean, tilde


def evaluate(k, B2, B1, B0, G, g):
    """P(ik) for flattened coefficients, thesis (2-18) at s = ik.

    B2, B1, B0 : (n_beta, 8); G : (n_beta, n_lag, 8); g : (n_beta, n_lag).
    Returns (n_beta, n_k, 8) complex.
    """
    s = 1j * np.asarray(k, dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        lag = s[None, :, None] / (s[None, :, None] + g[:, None, :])              # (n_beta, n_k, n_lag)
    lag = np.where(g[:, None, :] == 0, 0.0, lag)    # a lag with g = 0 carries no residue
    return (B2[:, None] * s[None, :, None] ** 2 + B1[:, None] * s[None, :, None] + B0[:, None]
            + np.einsum("bkl,blc->bkc", lag, G))


def fit_errors(k, data, fitted):
    """Absolute errors of the traveling-wave coefficients A+ and A- and of A-bar, A-dbar.

    ``data`` and ``fitted`` are flattened (n_beta, n_k, 8) as from :func:`flatten_parts`.
    With A-bar = P(ik) and A-dbar = -i P~(ik), A+- = A-bar +- A-dbar (2-10).
    """
    err = fitted - data
    e_bar, e_tilde = err[..., :4], err[..., 4:]
    e_dbar = -1j * e_tilde
    e_plus, e_minus = e_bar + e_dbar, e_bar - e_dbar
    trav = np.maximum(np.abs(e_plus), np.abs(e_minus))                        # (n_beta, n_k, 4)
    per_type = trav.max(axis=1)                                               # (n_beta, 4)
    max_per_beta = per_type.max(axis=1)
    rms_per_beta = np.sqrt(0.5 * np.mean(np.abs(e_plus) ** 2 + np.abs(e_minus) ** 2, axis=(1, 2)))
    to_matrix = lambda a: np.stack([np.stack([a[..., 0], a[..., 1]], -1),  # noqa: E731
                                    np.stack([a[..., 2], a[..., 3]], -1)], -2)
    return {
        "max_error": float(max_per_beta.max()),
        "rms_error": float(np.sqrt(np.mean(rms_per_beta ** 2))),
        "max_error_per_beta": max_per_beta,
        "rms_error_per_beta": rms_per_beta,
        "max_error_per_type": to_matrix(per_type),
        "max_error_bar": to_matrix(np.abs(e_bar).max(axis=1)),
        "max_error_dbar": to_matrix(np.abs(e_dbar).max(axis=1)),
    }


# ------------------------------------------------------------------ least squares (Roger)
class _VarPro:
    """Variable projection for a batch of fits (one per phase angle and starting point), thesis (2-18).

    For given lag roots the B's and G's of all eight fitted functions follow from linear least squares
    (Golub & Pereyra 1973); what is left to optimize is the weighted residual of the projection as a
    function of the roots alone, whose Jacobian is Golub and Pereyra's

        d r / d g_l = -(P_perp dA_l) c - (A^+)^T dA_l^T r,     dA_l = d/dg_l of the lag column s / (s + g_l),

    with P_perp = I - A A^+ (from one QR of A) and c = A^+ y.

    The roots are parametrized as u_1 = log g_1, u_i = u_(i-1) + x_i (x_i >= log ratio), so they stay sorted
    and at least ``ratio`` apart: two coalescing roots would fit a double pole with huge residues of opposite
    sign, useless (and badly conditioned) in a state-space model. A root above ``log_hi`` is penalized.
    """

    def __init__(self, k, data, weights, tilde_mass, static, log_hi, penalty=10.0):
        # data (n_beta, n_k, 8) complex, weights (n_k, 8) real > 0
        self.k = k
        self.static = static
        self.log_hi = log_hi
        self.penalty = penalty
        if static:
            i0 = int(np.flatnonzero(k == 0)[0])
            self.B0 = data[:, i0].real.copy()                                    # (n_beta, 8)
            data = data - self.B0[:, None, :]
        else:
            self.B0 = None
        w = np.concatenate([weights, weights], axis=0)                          # (2 n_k, 8): Re rows, Im rows
        wy = w[None] * np.concatenate([data.real, data.imag], axis=1)          # (n_beta, 2 n_k, 8)
        self.scale = np.maximum(np.sqrt(np.sum(wy ** 2, axis=(1, 2))), 1e-300)
        # one system per group of fitted functions sharing a design: all eight when every weight agrees and
        # the tilde part has its mass term (the default), else the mean and the tilde part, each one system
        # when its four types have the same weights, else one per type
        self.groups = []
        parts = ((slice(0, 4), True), (slice(4, 8), tilde_mass))
        if tilde_mass and np.all(w == w[:, :1]):
            parts = ((slice(0, 8), True),)           # the default: one design, one QR for all eight functions
        for cols, mass in parts:
            wg, yg = w[:, cols], wy[:, :, cols]
            if np.all(wg == wg[:, :1]):
                self.groups.append((cols, mass, wg[None, :, :1], yg[:, None]))      # (1, M, 1), (n_beta, 1, M, r)
            else:
                self.groups.append((cols, mass, wg.T[:, :, None], yg.transpose(0, 2, 1)[..., None]))  # (r, M, 1)

    def _columns(self, g):
        """Real design columns for roots g (n, L): the polynomial ones (M, 3) and the lag ones with their
        g-derivatives (n, M, L)."""
        s = 1j * self.k
        poly = [s ** 2, s] + ([] if self.static else [np.ones_like(s)])
        lag = s[None, :, None] / (s[None, :, None] + g[:, None, :])
        dlag = -lag / (s[None, :, None] + g[:, None, :])
        stack = lambda z: np.concatenate([z.real, z.imag], axis=-2)             # noqa: E731
        return stack(np.stack(poly, axis=-1)), stack(lag), stack(dlag)

    def _solve(self, g, beta_rows, derivatives):
        """Per group: the coefficients and residuals of the projection for roots g (n, L); with
        ``derivatives`` also the Gauss-Newton products of Golub and Pereyra's Jacobian in g.

        Column l of the Jacobian over the residual entries (M rows, r right-hand sides) is
        -(a_l (x) b_l + c_l (x) d_l), with a = P_perp dA (orthogonal to range A), b the lag coefficients,
        c = (A^+)^T e_l (in range A) and d = dA^T r. Since a is orthogonal to c and the residual r to c,
        J^T J = (a.a)(b.b) + (c.c)(d.d) and J^T r = -a^T r b: products of (L x L) size, never the
        (M r x L) Jacobian itself.
        """
        poly, lag, dlag = self._columns(g)
        n, L = g.shape
        out = []
        for cols, mass, wg, yg in self.groups:
            base = poly if mass else poly[:, 1:]
            Phi = np.concatenate([np.broadcast_to(base, (n,) + base.shape), lag], axis=-1)   # (n, M, nb)
            A = wg[None] * Phi[:, None]                                          # (n, m, M, nb)
            Y = yg[beta_rows]                                                    # (n, m, M, r)
            Q, R = np.linalg.qr(A)
            QtY = np.swapaxes(Q, -1, -2) @ Y
            coef = np.linalg.solve(R, QtY)                                       # (n, m, nb, r)
            res = Y - Q @ QtY
            products = None
            if derivatives:
                D = wg[None] * dlag[:, None]                                     # (n, m, M, L)
                a = D - Q @ (np.swapaxes(Q, -1, -2) @ D)                         # P_perp dA
                c = (Q @ np.swapaxes(np.linalg.inv(R), -1, -2))[..., -L:]        # (A^+)^T e_l
                b = coef[:, :, -L:, :]                                           # (n, m, L, r)
                d = np.swapaxes(D, -1, -2) @ res                                 # (n, m, L, r)
                at = np.swapaxes(a, -1, -2)
                hess = ((at @ a) * (b @ np.swapaxes(b, -1, -2))
                        + (np.swapaxes(c, -1, -2) @ c) * (d @ np.swapaxes(d, -1, -2))).sum(axis=1)
                grad = -((at @ res) * b).sum(axis=(1, 3))
                products = (grad, hess)
            out.append((cols, mass, coef, res, products))
        return out

    def residual(self, x, beta_rows):
        """Scaled residuals (n, n_res) of the projection for parameters x (n, L) of the angles ``beta_rows``
        (the last entry the penalty of a root above ``log_hi``)."""
        u = np.cumsum(x, axis=1)
        parts = self._solve(np.exp(u), beta_rows, False)
        n = x.shape[0]
        r = np.concatenate([res.reshape(n, -1) for *_, res, _ in parts], axis=1) / self.scale[beta_rows, None]
        return np.concatenate([r, self.penalty * np.maximum(u[:, -1:] - self.log_hi, 0.0)], axis=1)

    def gauss_newton(self, x, beta_rows):
        """Cost 0.5 |r|^2 (n,), gradient J^T r (n, L) and Gauss-Newton Hessian J^T J (n, L, L) in x."""
        u = np.cumsum(x, axis=1)
        g = np.exp(u)
        parts = self._solve(g, beta_rows, True)
        n, L = g.shape
        s2 = self.scale[beta_rows] ** 2
        cost = 0.5 * sum(np.einsum("nmMr,nmMr->n", res, res) for *_, res, _ in parts) / s2
        grad = sum(p[0] for *_, p in parts) / s2[:, None]
        hess = sum(p[1] for *_, p in parts) / s2[:, None, None]
        # x -> g: d g_l / d x_i = g_l for i <= l, so J_x = J_g T with T[l, i] = g_l [i <= l]
        T = g[:, :, None] * np.tril(np.ones((L, L)))[None]
        grad = np.einsum("nli,nl->ni", T, grad)
        hess = np.einsum("nli,nlj,njk->nik", T, hess, T)
        excess = np.maximum(u[:, -1] - self.log_hi, 0.0)                 # the penalty term, d/dx_i = 1
        cost = cost + 0.5 * (self.penalty * excess) ** 2
        grad = grad + (self.penalty ** 2 * excess)[:, None]
        hess = hess + np.where(excess > 0, self.penalty ** 2, 0.0)[:, None, None]
        return cost, grad, hess

    def coefficients(self, g, beta_rows):
        """Flattened B2, B1, B0 (n, 8), G (n, L, 8) for roots g (n, L) of the phase angles ``beta_rows``."""
        n, L = g.shape
        B2, B1 = np.zeros((n, 8)), np.zeros((n, 8))
        B0 = np.zeros((n, 8)) if self.B0 is None else self.B0[beta_rows].copy()
        G = np.zeros((n, L, 8))
        for cols, mass, coef, *_ in self._solve(g, beta_rows, False):
            c = coef[:, 0] if coef.shape[1] == 1 else coef[..., 0].transpose(0, 2, 1)      # (n, nb, r)
            i = 0
            if mass:
                B2[:, cols] = c[:, 0]
                i = 1
            B1[:, cols] = c[:, i]
            i += 1
            if not self.static:
                B0[:, cols] = c[:, i]
                i += 1
            G[:, :, cols] = c[:, i:]
        return B2, B1, B0, G


# ------------------------------------------------------------------ batched variable projection
def bounded_levenberg_marquardt(fun, x0, lower, upper, max_iter=200, xtol=1e-10, ftol=1e-12, fatol=1e-20):
    """Minimize a least-squares cost 0.5 |r(x)|^2 for a batch of small independent problems at once.

    ``fun(x, rows)`` takes the parameters ``x`` (n, p) of the problems ``rows`` and returns their costs
    (n,), gradients J^T r (n, p) and Gauss-Newton Hessians J^T J (n, p, p). Levenberg-Marquardt with
    Marquardt's diagonal scaling and Nielsen's damping update (Madsen, Nielsen & Tingleff 2004); a bound is
    kept by fixing a variable that sits on it while the gradient pushes it out (projected Newton). One call
    of ``fun`` per iteration serves every problem still iterating, which is what makes a batch of fits cost
    about what one does. A problem stops when an accepted step gains less than ``ftol`` of its cost (and
    the model predicted the gain), when its step is below ``xtol``, or when its cost is below ``fatol`` (a
    residual at round-off: the data are those of a rational function).

    Returns
    -------
    x (P, p), cost (P,), iterations (P,), converged (P,) of bool.
    """
    x = np.clip(np.array(x0, dtype=float), lower, upper)
    P, p = x.shape
    cost, G, H = fun(x, np.arange(P))
    lam = np.full(P, 1e-3)
    nu = np.full(P, 2.0)
    iterations = np.zeros(P, dtype=int)
    done = np.zeros(P, dtype=bool)
    eye = np.eye(p)
    for _ in range(max_iter):
        rows = np.flatnonzero(~done)
        if rows.size == 0:
            break
        grad, Hr, xr = G[rows], H[rows], x[rows]
        # fixed: on a bound with the descent direction leading out of the box
        fixed = ((xr <= lower) & (grad > 0)) | ((xr >= upper) & (grad < 0))
        free = ~fixed
        diag = np.maximum(np.einsum("npp->np", Hr), 1e-12 * np.maximum(np.einsum("npp->n", Hr), 1e-300)[:, None])
        M = (Hr * (free[:, :, None] & free[:, None, :]) + eye * (lam[rows, None] * diag)[:, :, None]
             + eye * fixed[:, :, None])
        step = np.clip(xr - np.linalg.solve(M, (grad * free)[..., None])[..., 0], lower, upper) - xr
        predicted = -(np.einsum("np,np->n", grad, step) + 0.5 * np.einsum("np,npq,nq->n", step, Hr, step))
        cost_new, G_new, H_new = fun(xr + step, rows)
        iterations[rows] += 1
        actual = cost[rows] - cost_new
        ratio = actual / np.maximum(predicted, 1e-300)
        better = actual > 0
        take = rows[better]
        x[take], cost[take], G[take], H[take] = (xr + step)[better], cost_new[better], G_new[better], H_new[better]
        # Nielsen's update of the damping (Madsen, Nielsen & Tingleff 2004, section 3.2)
        lam[rows] = np.where(better, lam[rows] * np.maximum(1.0 / 3.0, 1.0 - (2.0 * np.clip(ratio, 0, 1) - 1.0) ** 3),
                             lam[rows] * nu[rows])
        nu[rows] = np.where(better, 2.0, 2.0 * nu[rows])
        small_gain = better & (actual <= ftol * cost[rows] + 1e-300) & (ratio > 0.25)
        small_step = np.abs(step).max(axis=1) <= xtol * (xtol + np.abs(xr).max(axis=1))
        done[rows] = small_gain | (small_step & better) | (cost[rows] <= fatol) | (lam[rows] > 1e16)
    return x, cost, iterations, done


def _starts(n, lo, hi, k_max):
    """Initial lag roots: a few geometric spreads inside the band [lo, hi]."""
    spreads = [(0.1, 1.0), (0.03, 0.5), (0.3, 3.0), (0.05, 2.0)]
    out = []
    for a, b in spreads:
        g = np.geomspace(a * k_max, b * k_max, n) if n > 1 else np.array([np.sqrt(a * b) * k_max])
        out.append(np.clip(g, lo * 1.0001, hi / 1.0001))
    return out


def least_squares_fit(k, data, lags, weights, tilde_mass, static, g_bounds, g_init=None, ratio=1.2):
    """Roger-type least-squares fit with ``lags`` shared roots per phase angle.

    Variable projection: for given roots the B's and G's of all eight fitted
    functions (four types, mean and tilde part) follow from linear least
    squares; the roots, optimized in log g within ``g_bounds`` (a bounded
    Levenberg-Marquardt run on all phase angles and starting points at once,
    with Golub and Pereyra's Jacobian), minimize the weighted residual of the
    projection; per phase angle the best start is kept.

    Parameters
    ----------
    k : (n_k,) grid; data : (n_beta, n_k, 8) complex; weights : (n_k, 8) real.

    Returns
    -------
    dict with flattened B2, B1, B0 (n_beta, 8), G (n_beta, lags, 8), g (n_beta, lags), and per-beta
    optimizer reports.
    """
    n_beta = data.shape[0]
    lo, hi = g_bounds
    xl, xh = np.log(lo), np.log(hi)
    dx = np.log(ratio)
    lower = np.r_[xl, np.full(lags - 1, dx)]
    upper = np.r_[xh, np.full(lags - 1, max(xh - xl, dx * 1.0001))]
    if xl + (lags - 1) * dx >= xh:
        raise ValueError(f"g_bounds {tuple(g_bounds)} cannot hold {lags} lag roots at least a factor "
                         f"{ratio:g} apart; widen g_bounds or lower root_ratio")
    # every phase angle from every start in one batch
    starts = _starts(lags, lo, hi, float(k.max()))
    beta_of, x0 = [], []
    for b in range(n_beta):
        for g0 in (starts if g_init is None else [g_init[b]] + starts):
            u0 = np.log(np.sort(g0))
            beta_of.append(b)
            x0.append(np.minimum(np.maximum(np.r_[u0[0], np.diff(u0)], lower + 1e-9), upper - 1e-9))
    beta_of = np.array(beta_of)
    vp = _VarPro(k, data, weights, tilde_mass, static, xh)
    x, cost, nit, converged = bounded_levenberg_marquardt(lambda x, rows: vp.gauss_newton(x, beta_of[rows]),
                                                          np.array(x0), lower, upper)
    best = np.array([np.flatnonzero(beta_of == b)[np.argmin(cost[beta_of == b])] for b in range(n_beta)])
    g = np.exp(np.cumsum(x[best], axis=1))
    B2, B1, B0, G = vp.coefficients(g, np.arange(n_beta))
    u = np.log(g)
    reports = [{"cost": float(cost[i]), "iterations": int(nit[i]), "converged": bool(converged[i]),
                "root_at_bound": bool(u[b, 0] <= xl + 1e-6 or u[b, -1] >= xh - 1e-6),
                "roots_at_min_ratio": bool(np.any(np.diff(u[b]) <= dx + 1e-6))} for b, i in enumerate(best)]
    return {"B2": B2, "B1": B1, "B0": B0, "G": G, "g": g, "reports": reports}


# ------------------------------------------------------------------ three-point (Appendix A)
def a12_roots(data, k1, k2):
    """Lag root of each fitted function by (A12), scanning error corrected.

    g0 = (I1 - I2) / (R1 - R2) with R1 = [A_R(k1) - A_R(0)] / k1^2, R2 = [A_R(k2) - A_R(0)] / k2^2,
    I1 = A_I(k1) / k1, I2 = A_I(k2) / k2: the left-hand sides of (A6)-(A9). For k1 = .1, k2 = 1
    the denominator is 100 A_R(.1) - 99 A_R(0) - A_R(1) (the thesis prints A_R(.1) for the last
    term, a scanning error: (A12) follows from setting (A10) equal to (A11)).

    data : (..., 3, 8) complex at k = 0, k1, k2. Returns (..., 8), NaN where undefined.
    """
    R1, R2, I1, I2 = _a6_a9_lhs(data, k1, k2)
    with np.errstate(divide="ignore", invalid="ignore"):
        return (I1 - I2) / (R1 - R2)


def _a6_a9_lhs(data, k1, k2):
    R, I = data.real, data.imag
    R0 = R[..., 0, :]
    return (R[..., 1, :] - R0) / k1 ** 2, (R[..., 2, :] - R0) / k2 ** 2, I[..., 1, :] / k1, I[..., 2, :] / k2


def choose_g0(roots, g0_from, g0_max):
    """One lag root per phase angle from the (A12) roots of the mean part.

    ``g0_from="mean"``: the average of the (A12) roots of the four types of
    A-bar that are finite and in (0, g0_max]; a type letter: that type's root.
    No admissible root gives g0 = 0 (no lag, as the thesis's beta = 0 rows).

    roots : (n_beta, 8). Returns (n_beta,).
    """
    mean_roots = roots[:, :4]
    ok = np.isfinite(mean_roots) & (mean_roots > 0) & (mean_roots <= g0_max)
    if g0_from == "mean":
        count = ok.sum(axis=1)
        total = np.where(ok, mean_roots, 0.0).sum(axis=1)
        return np.where(count > 0, total / np.maximum(count, 1), 0.0)
    c = "ABCD".index(g0_from)
    return np.where(ok[:, c], mean_roots[:, c], 0.0)


def three_point_fit(data, k1, k2, g0, tilde_mass, b2_from="A7"):
    """Appendix A with the lag root g0 given per phase angle.

    The formulas as printed, scanning errors corrected: B0 = A_R(0) (A5);
    G = (I1 - I2) / (g0 (D1 - D2)) (A11); B2 = -(R1 + R2 - G (D1 + D2)) / 2 (A13);
    B1 = (I1 + I2 - g0 G (D1 + D2)) / 2 (A14, its "10 A_I(1)" read as 10 A_I(.1)), with
    D = 1 / (g0^2 + k^2) and R1, R2, I1, I2 the left-hand sides of (A6)-(A9). These satisfy (A5),
    (A8) and (A9) exactly and (A6), (A7) in their sum; both singly when g0 is the (A12) root of
    that function. ``b2_from="A7"`` takes B2 from (A7) alone instead, B2 = -R2 + G D2: then
    (A5), (A7), (A8), (A9) hold exactly and only (A6) is left over; this is what reproduces the
    printed Tables 1, 2 and 5 (see the tests). Without a lag (g0 = 0) G = 0 and the same
    equations give B2 and B1.

    Tilde part (columns 4-7; its data is i A-dbar, i.e. A_R -> -A-dbar_I, A_I -> A-dbar_R): with
    ``tilde_mass`` the same equations as the mean part. Without (the default; the thesis's
    Tables 2 and 11 print B2~ = 0 throughout), three unknowns remain for the five equations:
    B0~ from (A5), B1~ and G~ by least squares on (A6)-(A9) written as errors of the fitted
    function at k1 and k2 (rows k1^2 (A6), k2^2 (A7), k1 (A8), k2 (A9)).

    data : (n_beta, 3, 8) complex at k = 0, k1, k2; g0 : (n_beta,). Returns flattened coefficients.
    """
    R1, R2, I1, I2 = _a6_a9_lhs(data, k1, k2)
    B0 = data[:, 0, :].real
    g = g0[:, None]
    lag = g > 0
    with np.errstate(divide="ignore", invalid="ignore"):
        D1 = np.where(lag, 1.0 / (g ** 2 + k1 ** 2), 0.0)
        D2 = np.where(lag, 1.0 / (g ** 2 + k2 ** 2), 0.0)
        G = np.where(lag, (I1 - I2) / (g * (D1 - D2)), 0.0)
    if b2_from == "A13":
        B2 = -0.5 * (R1 + R2 - G * (D1 + D2))
    else:
        B2 = -R2 + G * D2
    B1 = 0.5 * (I1 + I2 - g * G * (D1 + D2))
    if not tilde_mass:
        s = 1j * np.array([k1, k2])
        y = data[:, 1:, 4:] - B0[:, None, 4:]                                 # (n_beta, 2, 4)
        for b in range(data.shape[0]):
            Phi = np.stack([s] + ([s / (s + g0[b])] if g0[b] > 0 else []), axis=-1)
            M = np.concatenate([Phi.real, Phi.imag])
            coef = np.linalg.lstsq(M, np.concatenate([y[b].real, y[b].imag]), rcond=None)[0]
            B2[b, 4:] = 0.0
            B1[b, 4:] = coef[0]
            G[b, 4:] = coef[1] if g0[b] > 0 else 0.0
    return {"B2": B2, "B1": B1, "B0": B0, "G": G[:, None, :], "g": g0[:, None].copy()}


# ------------------------------------------------------------ rational Theodorsen function
def rational_lags(numerator, denominator):
    """C(p) = N(p)/D(p) written as C(0) + sum_l c_l p / (p + g_l) (partial fractions).

    N, D are polynomial coefficients, highest power first (``numpy.polyval``);
    deg N <= deg D, the roots of D real, negative and simple (p = -g_l, g_l > 0).
    With C(p) = c_inf + sum r_l / (p + g_l), r_l = N(-g_l) / D'(-g_l), and
    r / (p + g) = r/g - (r/g) p/(p + g): C(0) = c_inf + sum r_l / g_l, c_l = -r_l / g_l.

    Returns
    -------
    C0 : float
    c, g : ndarray, shape (n_lag,)
    """
    num = np.trim_zeros(np.asarray(numerator, dtype=float), "f")
    den = np.trim_zeros(np.asarray(denominator, dtype=float), "f")
    poles = np.roots(den)
    g = -poles.real
    if np.any(np.abs(poles.imag) > 1e-12 * np.maximum(1.0, np.abs(poles))) or np.any(g <= 0):
        raise ValueError(f"denominator must have real negative simple roots p = -g, g > 0 (one lag state "
                         f"each); its roots are {poles!r}")
    g = np.sort(g)
    if np.any(np.diff(g) <= 1e-9 * g[1:]):
        raise ValueError(f"denominator must have simple roots (a repeated root is not a lag term "
                         f"G s/(s + g)); its roots are p = {-g!r}")
    c_inf = num[0] / den[0] if num.size == den.size else 0.0
    dden = np.polyder(den)
    r = np.polyval(num, -g) / np.polyval(dden, -g)
    C0 = float(c_inf + np.sum(r / g))
    return C0, -r / g, g


def rational_theodorsen_coefficients(C0, c, g, eta):
    """Transient coefficients of thesis (2-48) with C(ik) -> C(p) = C0 + sum c_l p/(p + g_l), exactly.

    In the Laplace variable p = s b / U (ik -> p), with a = 2 eta - 1, (2-48) reads

        A_A = -p^2/2 - p C
        A_B = -a p^2/2 + p/2 + C [1 + (1/2 - a) p]
        A_C = -a p^2/2 - (a + 1/2) p C
        A_D = -(1/8 + a^2) p^2/2 - (1/2 - a) p/2 + (a + 1/2) C [1 + (1/2 - a) p]

    each Q(p) + C(p) (u + v p) with Q quadratic. With p^2/(p + g) = p - g p/(p + g),
    C (u + v p) = C0 u + (C0 + sum c_l) v p + sum c_l (u - v g_l) p/(p + g_l), so

        B2 = Q2,  B1 = Q1 + v (C0 + sum c_l),  B0 = Q0 + u C0,  G_l = c_l (u - v g_l).

    E.g. C = 1 - .45 p/(p + .15) about the leading edge (a = -1): type A has
    B2 = -.5, B1 = -.55, G = -.0675, g = .15 (thesis Table 5, second half).

    Returns
    -------
    B2, B1, B0 : ndarray (2, 2); G : ndarray (n_lag, 2, 2)
    """
    a = 2.0 * eta - 1.0
    #        Q2                    Q1                 Q0   u          v
    rows = {(0, 0): (-0.5,                 0.0,               0.0, 0.0,       -1.0),
            (0, 1): (-0.5 * a,             0.5,               0.0, 1.0,       0.5 - a),
            (1, 0): (-0.5 * a,             0.0,               0.0, 0.0,       -(a + 0.5)),
            (1, 1): (-0.5 * (0.125 + a * a), -0.5 * (0.5 - a), 0.0, a + 0.5, (a + 0.5) * (0.5 - a))}
    c = np.asarray(c, dtype=float)
    g = np.asarray(g, dtype=float)
    B2, B1, B0 = np.zeros((2, 2)), np.zeros((2, 2)), np.zeros((2, 2))
    G = np.zeros((g.size, 2, 2))
    C_inf = C0 + c.sum()
    for (i, j), (q2, q1, q0, u, v) in rows.items():
        B2[i, j] = q2
        B1[i, j] = q1 + v * C_inf
        B0[i, j] = q0 + u * C0
        G[:, i, j] = c * (u - v * g)
    return B2, B1, B0, G
