"""Rational (lag) approximation of the gust loads, so that a gust enters a StateSpace as an input signal.

The exact gust loads [G_L, G_M](k, beta) (``gust_coefficients``; upwash w0 exp(i(omega t - k x / b)) on blade 0,
x from midchord, blade j meeting it with phase exp(i j beta)) are fitted per interblade phase angle, in the
nondimensional Laplace variable s = s' b / U, like the motion coefficients of thesis (2-18), (2-19)
(:func:`~rotor_ss.fit_transient`), with two differences (docs/theory.md (W6)-(W8)):

* *Phase reference at the leading edge.* Referred to midchord, G carries the advance exp(+ik) of the gust
  reaching midchord one semichord after the leading edge: Sears' S(k) ~ exp(i(k - pi/4)) / sqrt(2 pi k)
  winds its phase without bound, and no stable rational function does that (a delay exp(-ik) needs
  ever more poles). Referred to the leading edge, G_LE(k, beta) = G(k, beta) exp(-ik) is the frequency
  response of a causal system (the loads start when the gust front reaches the leading edge; Kussner's
  function psi(0) = 0) and is smooth: it is what is fitted. The input signal w_g[j] is therefore the upwash
  (over U) at blade j's leading edge; a harmonic gust of midchord amplitude w0 has the leading-edge
  amplitude w0 exp(ik).
* *Real patterns.* As for the motion, blade j's e^{i j beta} is split into the real patterns cos j beta and
  sin j beta (docs/theory.md (I4), thesis (2-10), Appendix C): the mean part G-bar = (G+ + G-) / 2 and the
  half difference G-dbar = (G+ - G-) / 2 (G+ at +beta, G- at -beta) are

      G-bar_LE(k) = Q(ik),   G-dbar_LE(k) = -i Q~(ik),
      Q(s) = D + sum_l C_l g_l / (s + g_l),   Q~(s) = D~ + sum_l C~_l g_l / (s + g_l)           (W6)

  with real C, D per load (lift, moment) and real lag roots g_l > 0 shared by the four functions of one
  beta. Q(0) = D + sum C_l is held at the exact quasi-steady value G_LE(0) (a frozen gust is an incidence
  change), and D = 0 by default (no load jumps at the gust front, as psi(0) = 0). The roots are optimized by
  variable projection (the C's follow by linear least squares) or taken from a motion fit (``roots=fit``).

State space (W7): per standing-wave coordinate of the gust input, w_q = P^-1 w_g (P of thesis (2-39)), one
lag state per root, Z' = u_bar g_l (w_q - Z) in tau = omega_0 t; the loads of the pair (cos, sin) of nodal
diameter r are, like the moments of thesis (2-23),

    cos part: sum_l C_l Z_c - C~_l Z_s (+ D w_c - D~ w_s),    sin part: sum_l C_l Z_s + C~_l Z_c (+ D w_s + D~ w_c)

and the blade loads are 2 u_bar^2 P (parts) (nondimensional as (3-11), (W4) of :mod:`rotor_ss.wake`).

Nothing here imports matplotlib.
"""

from __future__ import annotations

import dataclasses
import warnings
from dataclasses import dataclass, field

import control
import numpy as np
from scipy import optimize

from ._frozen import freeze
from ._validate import check_fit, check_omega_0, check_rotor, check_u_bar, choice, integer, positive_scalar, \
    real_array
from ._warnings import ConvergenceWarning, FitRangeWarning
from .aero.base import check_axis, require_gust_model, transfer_gust_axis
from .multiblade import StandingWaveBasis, engine_order_matrix, fold_beta, wrap_beta

__all__ = ["GustTransient", "fit_gust", "gust_cascade_ss"]

TWO_PI = 2.0 * np.pi
_ROOT_RATIO = 1.2            # neighbouring roots at least this factor apart (as fit_transient)
_MAX_LAGS = 8
#: fit_gust warns (ConvergenceWarning) when its error at an angle exceeds this fraction of max |G| there.
MAX_RELATIVE_ERROR = 0.05


# ----------------------------------------------------------------------------------------- result
@dataclass(frozen=True, eq=False)
class GustTransient:
    """Rational approximation (W6) of the gust loads, per interblade phase angle, referred to the leading edge.

    Attributes
    ----------
    beta : ndarray (n_beta,)
        Interblade phase angles in [0, pi] (an angle beta in (pi, 2 pi) is found as 2 pi - beta with the
        tilde terms negated, as :meth:`rotor_ss.TransientAero.select`).
    C, C_tilde : ndarray (n_beta, n_lag, 2)
        Residues of Q and Q~ for [lift, moment].
    D, D_tilde : ndarray (n_beta, 2)
        Feedthrough (zero unless fitted with ``feedthrough=True``).
    g : ndarray (n_beta, n_lag)
        Lag roots > 0.
    axis : float
        Moment axis eta of the moment row.
    k_range : tuple
        Reduced frequencies the fit covers.
    max_error : float
        Largest |G+- fitted - G+- exact| over the fit grid, both loads and all angles (the traveling-wave
        gust coefficients, either reference: |exp(ik)| = 1).
    max_error_per_beta : ndarray (n_beta,)
    info : dict
        The k grid, the exact and fitted data, the optimizer's reports.
    """

    beta: np.ndarray
    C: np.ndarray
    C_tilde: np.ndarray
    D: np.ndarray
    D_tilde: np.ndarray
    g: np.ndarray
    axis: float
    k_range: tuple
    max_error: float
    max_error_per_beta: np.ndarray
    info: dict = field(default_factory=dict)

    def __post_init__(self):
        for name in ("beta", "C", "C_tilde", "D", "D_tilde", "g", "max_error_per_beta"):
            object.__setattr__(self, name, np.array(getattr(self, name), dtype=float))   # own copies
        freeze(self)                                  # read-only arrays, info a read-only mapping

    @property
    def n_beta(self):
        return self.beta.size

    @property
    def n_lag(self):
        return self.g.shape[1]

    # ------------------------------------------------------------------- evaluation
    def laplace(self, s):
        """Q(s), Q~(s) of (W6) at complex s (leading-edge reference): each (n_beta, n_s, 2)."""
        s = np.atleast_1d(np.asarray(s, dtype=complex))
        lag = self.g[:, None, :] / (s[None, :, None] + self.g[:, None, :])      # (n_beta, n_s, n_lag)
        Q = self.D[:, None, :] + np.einsum("bsl,blc->bsc", lag, self.C)
        Qt = self.D_tilde[:, None, :] + np.einsum("bsl,blc->bsc", lag, self.C_tilde)
        return Q, Qt

    def approximate(self, k, reference="midchord"):
        """Fitted traveling-wave gust loads (G+, G-) at +-beta, each (n_beta, n_k, 2) [G_L, G_M].

        ``reference="midchord"`` (default) is the convention of ``gust_coefficients`` (multiplied by
        exp(ik)); ``"leading edge"`` gives the fitted G_LE itself.
        """
        choice("reference", reference, ("midchord", "leading edge"))
        k = real_array("k", k, minimum=0.0, ndim=(0, 1), allowed="finite and >= 0 (reduced frequency)")
        k = np.atleast_1d(k)
        Q, Qt = self.laplace(1j * k)
        shift = np.exp(1j * k)[None, :, None] if reference == "midchord" else 1.0
        return (Q - 1j * Qt) * shift, (Q + 1j * Qt) * shift

    def check_k(self, k, what="reduced frequency"):
        """Warn (FitRangeWarning) if any k lies outside ``k_range``."""
        k = np.asarray(k, dtype=float)
        lo, hi = self.k_range
        outside = (k < lo - 1e-9 * max(1.0, hi)) | (k > hi * (1 + 1e-9))
        if np.any(outside):
            warnings.warn(f"{what} k up to {k[outside].max():.4g} lies outside the range [{lo:g}, {hi:g}] the gust "
                          "loads were fitted over", FitRangeWarning, stacklevel=3)
            return False
        return True

    # ---------------------------------------------------------------- manipulation
    def transfer_axis(self, axis):
        """The same fit about another moment axis: the moment row moves as G_M + 2 (eta - eta0) G_L (exact)."""
        axis = check_axis(axis)
        if axis == self.axis:
            return self
        changes = {name: transfer_gust_axis(getattr(self, name), axis, self.axis)
                   for name in ("C", "C_tilde", "D", "D_tilde")}
        return dataclasses.replace(self, axis=axis, **changes)

    def index_of(self, beta, atol=1e-6):
        """Indices and tilde signs (+1 as stored, -1 for 2 pi - beta) of the stored angles matching ``beta``."""
        flat = np.atleast_1d(wrap_beta(real_array("beta", beta))).ravel()
        folded = np.where(flat > np.pi, TWO_PI - flat, flat)
        diff = np.abs(folded[:, None] - self.beta[None, :])
        idx = np.argmin(diff, axis=1)
        if np.any(diff[np.arange(flat.size), idx] > atol):
            have = ", ".join(f"{d:g}" for d in np.rad2deg(self.beta))
            raise ValueError(f"the gust fit has no interblade phase angle {np.rad2deg(flat).round(6).tolist()} "
                             f"deg (it holds {have} deg); fit at the rotor's angles 2 pi r / N")
        sign = np.where((flat > np.pi + 1e-12) & (folded < np.pi - 1e-12), -1.0, 1.0)
        return idx, sign

    def __repr__(self):
        deg = ", ".join(f"{d:g}" for d in np.round(np.rad2deg(self.beta), 4))
        return (f"GustTransient(beta=[{deg}] deg, n_lag={self.n_lag}, axis={self.axis:g}, k_range={self.k_range}, "
                f"max_error={self.max_error:.3g})")

    # ------------------------------------------------------------------ state space
    def _realization(self, n_blades, u_bar, n_dof):
        """A, B (per blade input), C, D of the load model in tau (W7); loads interleaved as cascade_ss's."""
        basis = StandingWaveBasis(n_blades)
        P, Pinv = basis.P, basis.P_inv
        r_of, kind = basis.nodal_diameter, basis.kind
        idx, sign = self.index_of(basis.beta)
        n_lag = self.n_lag
        n = n_blades
        nz = n * n_lag
        g_col = self.g[idx][r_of]                                   # (n_cols, n_lag)
        A = -u_bar * np.diag(g_col.ravel())
        B = u_bar * (g_col[:, :, None] * Pinv[:, None, :]).reshape(nz, n)
        # standing-wave parts of each load: parts[load] = Cz @ Z + Dw @ w_q
        Cz = np.zeros((2, n, nz))
        Dw = np.zeros((2, n, n))
        partner = {}
        for c in range(n):
            partner[(r_of[c], kind[c])] = c
        for c in range(n):
            r, kd = r_of[c], kind[c]
            b = r                                                   # index into the selected angles
            C, Ct = self.C[idx[b]], self.C_tilde[idx[b]] * sign[b]  # (n_lag, 2)
            Dm, Dt = self.D[idx[b]], self.D_tilde[idx[b]] * sign[b]
            for load in range(2):
                Cz[load, c, c * n_lag:(c + 1) * n_lag] += C[:, load]
                Dw[load, c, c] += Dm[load]
            other = partner.get((r, "s" if kd == "c" else "c"))
            if other is None:
                continue                                            # r = 0 or N/2: no tilde part
            s = -1.0 if kd == "c" else 1.0                          # cos part: - C~ Z_s; sin part: + C~ Z_c
            for load in range(2):
                Cz[load, c, other * n_lag:(other + 1) * n_lag] += s * Ct[:, load]
                Dw[load, c, other] += s * Dt[load]
        scale = 2.0 * u_bar ** 2
        Cb = scale * np.einsum("jc,lcz->jlz", P, Cz)                # (N, 2, nz): blade j, [lift, moment]
        Db = scale * np.einsum("jc,lcd,dk->jlk", P, Dw, Pinv)       # (N, 2, N)
        if n_dof == 1:
            return A, B, Cb[:, 1], Db[:, 1]
        return A, B, Cb.reshape(2 * n, nz), Db.reshape(2 * n, n)

    def load_ss(self, n_blades, u_bar, omega_0=None, engine_order=None, dofs=("h", "alpha"), name=None):
        """The gust loads alone as a ``control.StateSpace`` (W7): inputs 'w_g[j]', outputs 'f_g[j]', 'm_g[j]'.

        Parameters
        ----------
        n_blades : int
            N; the fit must hold the angles 2 pi r / N.
        u_bar : float
            Reduced velocity U / (omega_0 b) > 0. With ``u_bar = 1`` and no ``omega_0`` the time is
            s = U t / b and the outputs are twice the loads per 2 pi rho U b w0 (step response: the cascade
            Kussner function of :func:`~rotor_ss.indicial_gust_response`, times 2).
        omega_0 : float, optional
            Physical time t in seconds.
        engine_order : int, optional
            Add the inputs 'wg_cos', 'wg_sin': w_g = T (wg_cos, wg_sin), T of thesis (4-7).
        dofs : tuple
            ("h", "alpha") for lift and moment outputs (interleaved per blade), ("alpha",) for moments only.

        Returns
        -------
        control.StateSpace
            Inputs: the upwash over U at each blade's leading edge; outputs: nondimensional loads (3-11).
        """
        N = integer("n_blades", n_blades, minimum=1)
        u = positive_scalar("u_bar", u_bar, allowed="finite and > 0 (reduced velocity U / (omega_0 b))")
        dofs = tuple(dofs)
        if dofs not in (("alpha",), ("h", "alpha")):
            raise ValueError(f"dofs must be ('alpha',) or ('h', 'alpha'); got {dofs!r}")
        A, B, C, D = self._realization(N, u, len(dofs))
        inputs = [f"w_g[{j}]" for j in range(N)]
        if engine_order is not None:
            T = engine_order_matrix(N, engine_order)
            B = np.hstack([B, B @ T])
            D = np.hstack([D, D @ T])
            inputs += ["wg_cos", "wg_sin"]
        if omega_0 is not None:
            w0 = check_omega_0(omega_0)
            A, B = w0 * A, w0 * B
        loads = {"h": "f_g", "alpha": "m_g"}
        outputs = [f"{loads[d]}[{j}]" for j in range(N) for d in dofs]
        kwargs = {} if name is None else {"name": name}
        states = [f"Z{l}_w[{c}]" for c in range(N) for l in range(self.n_lag)]
        return control.ss(A, B, C, D, states=states, inputs=inputs, outputs=outputs, **kwargs)


# ---------------------------------------------------------------------------------------- fitting
def _roots_from(roots, beta, n_lag_default):
    """Lag roots per angle from a TransientAero, an array (n_lag,) or (n_beta, n_lag), or None (fit)."""
    from .transient import TransientAero
    if roots is None:
        return None
    if isinstance(roots, TransientAero):
        idx, _ = roots.index_of(beta)
        g = roots.g[np.atleast_1d(idx)]
        return np.where(g > 0, g, np.nan)
    g = real_array("roots", roots, minimum=0.0, strict=True, ndim=(1, 2),
                   allowed="lag roots > 0, shape (n_lag,) or (n_beta, n_lag), or a TransientAero")
    if g.ndim == 1:
        g = np.broadcast_to(g, (beta.size, g.size)).copy()
    if g.shape[0] != beta.size:
        raise ValueError(f"roots must have shape (n_lag,) or (n_beta, n_lag) with n_beta = {beta.size}; got {g.shape}")
    return g


class _Projection:
    """Variable projection for one angle: Q(ik) = D + sum C_l g_l / (ik + g_l), Q(0) held exact (W6)."""

    def __init__(self, k, data, feedthrough, log_hi=np.inf, penalty=10.0):
        self.s = 1j * k
        self.log_hi = log_hi                                   # roots beyond e^log_hi are penalized (stiff states)
        self.penalty = penalty
        self.data = data                                       # (n_k, 4): Q_L, Q_M, Q~_L, Q~_M
        self.static = data[0].real                             # k[0] = 0
        self.feedthrough = feedthrough
        self.scale = max(float(np.sqrt(np.sum(np.abs(data) ** 2))), 1e-300)

    def _design(self, g):
        b = g[None, :] / (self.s[:, None] + g[None, :])        # (n_k, n_lag)
        if self.feedthrough:
            b = np.concatenate([b, np.ones((self.s.size, 1))], axis=1)
        # sum of all coefficients = Q(0): eliminate the last one
        Phi = b[:, :-1] - b[:, -1:]
        A = np.concatenate([Phi.real, Phi.imag])
        return A, b[:, -1]

    def solve(self, g):
        A, base = self._design(g)
        y = self.data - self.static[None, :] * base[:, None]
        Y = np.concatenate([y.real, y.imag])                  # (2 n_k, 4)
        coef = np.linalg.lstsq(A, Y, rcond=None)[0] if A.shape[1] else np.zeros((0, 4))
        full = np.vstack([coef, self.static[None, :] - coef.sum(axis=0)])
        return full, Y - A @ coef

    def residual(self, x):
        u = np.cumsum(x)
        excess = max(0.0, u[-1] - self.log_hi)
        return np.append(self.solve(np.exp(u))[1].ravel() / self.scale, self.penalty * excess)


def fit_gust(aero, beta, axis=0.0, lags=4, k_max=1.0, n_k=48, roots=None, feedthrough=False):
    """Rational approximation (W6) of a model's gust loads for time simulation (docs/theory.md (W6)-(W8)).

    Parameters
    ----------
    aero : gust model
        ``WhiteheadCascade``, ``SubsonicCascade``, ``IsolatedAirfoil``, ``TabulatedAero`` with a G table.
    beta : array_like
        Interblade phase angles (radians); folded into [0, pi] (for a rotor: 2 pi r / N, r = 0..N/2).
    axis : float
        Moment axis eta.
    lags : int
        Number of lag roots per angle (1..8) when they are fitted. For Whitehead's cascade at s/c 1,
        stagger 45, midchord, k_max = 1: 3 lags 6e-3, 4 lags 1e-3, 5 lags 4e-4 (largest absolute error).
    k_max : float
        Highest reduced frequency fitted (> 0).
    n_k : int
        Number of fit frequencies (uniform on [0, k_max] with a refined start; >= 2 lags + 4).
    roots : TransientAero or array_like, optional
        Share these lag roots (a motion fit's ``g`` at the same angles, or an array) instead of fitting
        them: only the residues are fitted.
    feedthrough : bool
        Also fit a constant D (a load jump at the gust front); default False (psi(0) = 0).

    Returns
    -------
    GustTransient
    """
    require_gust_model(aero, "aero")
    folded = fold_beta(beta)
    eta = check_axis(axis)
    kmax = positive_scalar("k_max", k_max, allowed="finite and > 0 (highest fitted reduced frequency)")
    if kmax > 50:
        raise ValueError(f"k_max must be <= 50 (a rational gust fit over more is not meant); got {k_max!r}")
    if not isinstance(feedthrough, (bool, np.bool_)):
        raise TypeError(f"feedthrough must be True or False; got {feedthrough!r}")
    given = _roots_from(roots, folded, lags)
    if given is None:
        n_lag = integer("lags", lags, minimum=1, maximum=_MAX_LAGS)
    else:
        n_lag = given.shape[1]
    npts = integer("n_k", n_k, minimum=2 * n_lag + 4, maximum=2000)
    n_low = max(4, npts // 6)
    k = np.unique(np.concatenate([np.linspace(0.0, 0.1 * kmax, n_low), np.linspace(0.1 * kmax, kmax,
                                                                                     npts - n_low + 1)]))
    both = np.concatenate([folded, -folded])
    G = np.asarray(aero.gust_coefficients(k[None, :], both[:, None], axis=eta), dtype=complex)
    if G.shape != (2 * folded.size, k.size, 2) or not np.all(np.isfinite(G)):
        raise ValueError(f"aero.gust_coefficients returned shape {G.shape} or non-finite values on the fit grid")
    G = G * np.exp(-1j * k)[None, :, None]                     # leading-edge reference
    Gp, Gm = G[:folded.size], G[folded.size:]
    data = np.concatenate([(Gp + Gm) / 2, 1j * (Gp - Gm) / 2], axis=-1)   # Q(ik), Q~(ik)
    C = np.zeros((folded.size, n_lag, 4))
    D = np.zeros((folded.size, 4))
    g_all = np.zeros((folded.size, n_lag))
    reports = []
    lo, hi = 1e-3 * kmax, 50.0 * kmax
    dx = np.log(_ROOT_RATIO)
    for b in range(folded.size):
        vp = _Projection(k, data[b], feedthrough, np.log(hi))
        if given is not None:
            g = given[b]
            if np.any(~np.isfinite(g)):
                raise ValueError(f"roots: the motion fit has no active lag root at beta = "
                                 f"{np.rad2deg(folded[b]):g} deg for every lag; give roots explicitly")
            reports.append({"fitted_roots": False})
        else:
            lower = np.r_[np.log(lo), np.full(n_lag - 1, dx)]
            upper = np.r_[np.log(hi), np.full(n_lag - 1, np.log(hi / lo))]
            best = None
            starts = [np.geomspace(a * kmax, c * kmax, n_lag) if n_lag > 1 else np.array([np.sqrt(a * c) * kmax])
                      for a, c in ((0.3, 3.0), (0.1, 1.0))]
            if b > 0:
                starts.insert(0, g_all[b - 1])                 # the neighbouring angle's roots (usually the best)
            for g0 in starts:
                u0 = np.log(g0)
                x0 = np.clip(np.r_[u0[0], np.diff(u0)], lower + 1e-9, upper - 1e-9)
                sol = optimize.least_squares(vp.residual, x0, bounds=(lower, upper), method="trf",
                                             xtol=1e-10, ftol=1e-12, gtol=1e-12, max_nfev=60)
                if best is None or sol.cost < best.cost:
                    best = sol
            g = np.exp(np.cumsum(best.x))
            reports.append({"fitted_roots": True, "cost": float(best.cost), "nfev": int(best.nfev)})
        coef, _ = vp.solve(g)
        C[b] = coef[:n_lag]
        if feedthrough:
            D[b] = coef[n_lag]
        g_all[b] = g
    result = GustTransient(beta=folded, C=C[..., :2], C_tilde=C[..., 2:], D=D[:, :2], D_tilde=D[:, 2:], g=g_all,
                           axis=eta, k_range=(0.0, kmax), max_error=0.0, max_error_per_beta=np.zeros(folded.size),
                           info={})
    fp, fm = result.approximate(k, reference="leading edge")
    err = np.maximum(np.abs(fp - Gp), np.abs(fm - Gm)).max(axis=(1, 2))
    info = {"k": k, "exact_plus": Gp * np.exp(1j * k)[None, :, None], "exact_minus": Gm * np.exp(1j * k)[None, :, None],
            "reports": reports, "roots": "shared" if given is not None else "fitted"}
    size = np.maximum(np.abs(Gp).max(axis=(1, 2)), np.abs(Gm).max(axis=(1, 2)))
    bad = err > MAX_RELATIVE_ERROR * size
    if np.any(bad):
        worst = int(np.argmax(err / size))
        warnings.warn(f"the rational gust fit is {err[worst]:.3g} off ({100 * err[worst] / size[worst]:.3g} % of |G|) at "
                      f"beta = {np.rad2deg(folded[worst]):.6g} deg over 0 <= k <= {kmax:g} (more than "
                      f"{100 * MAX_RELATIVE_ERROR:g} %); use more lags, a smaller k_max or roots fitted anew (a compressible row's "
                      "acoustic resonances in the range put square-root cusps no rational fit follows)",
                      ConvergenceWarning, stacklevel=2)
    return dataclasses.replace(result, max_error=float(err.max()), max_error_per_beta=err, info=info)


# ------------------------------------------------------------------------------ blade row + gust
def _check_gust_fit(value, name="gust_fit"):
    if not isinstance(value, GustTransient):
        raise TypeError(f"{name} must be a rotor_ss.GustTransient (from rotor_ss.fit_gust); got "
                        f"{type(value).__name__}")
    return value


def gust_cascade_ss(rotor, fit, gust_fit, u_bar, outputs="blade", omega_0=None, engine_order=None, name=None):
    """The blade row of :func:`~rotor_ss.cascade_ss` with gust input signals, for ``control.forced_response``.

    The gust load model (W7) in series with the blade row: the loads of :meth:`GustTransient.load_ss` drive
    the inputs 'm[j]' (and 'f[j]'), which stay as inputs beside the gust inputs 'w_g[j]' (the upwash over U
    at blade j's leading edge) and, with ``engine_order``, 'eo_cos', 'eo_sin' and 'wg_cos', 'wg_sin'
    (w_g = T (wg_cos, wg_sin), T of (4-7)). The gust fit is moved to the blade row's axis (exact).

    Parameters
    ----------
    rotor : Rotor
    fit : TransientAero
    gust_fit : GustTransient
        At the rotor's angles 2 pi r / N.
    u_bar : float
        > 0.
    outputs : str or sequence of str
        As :func:`~rotor_ss.cascade_ss`, and "gust_load" for the gust loads 'm_g[j]' (and 'f_g[j]').
    omega_0 : float, optional
    engine_order : int, optional

    Returns
    -------
    control.StateSpace
    """
    from .model import cascade_matrices, default_name
    check_rotor(rotor)
    check_fit(fit)
    _check_gust_fit(gust_fit)
    u = float(check_u_bar(u_bar))
    if u <= 0:
        raise ValueError("u_bar must be > 0 for a gust (no flow, no gust)")
    kinds = [outputs] if isinstance(outputs, str) else list(outputs)
    want_gust = "gust_load" in kinds
    kinds = [kd for kd in kinds if kd != "gust_load"]
    cm = cascade_matrices(rotor, fit)
    base = cm.state_space(u, outputs=kinds or "blade", omega_0=omega_0, engine_order=engine_order)
    N, d = rotor.n_blades, rotor.n_dof
    dofs = ("alpha",) if d == 1 else ("h", "alpha")
    gsys = gust_fit.transfer_axis(cm.axis).load_ss(N, u, omega_0=omega_0, engine_order=engine_order, dofs=dofs)
    Bl = cm.input_matrix(omega_0)                              # (n_x, N d), interleaved load order
    nx, nz = base.nstates, gsys.nstates
    A = np.block([[base.A, Bl @ gsys.C], [np.zeros((nz, nx)), gsys.A]])
    Bw = np.vstack([Bl @ gsys.D, gsys.B])
    B = np.hstack([np.vstack([base.B, np.zeros((nz, base.ninputs))]), Bw])
    C = np.hstack([base.C, np.zeros((base.noutputs, nz))])
    Dm = np.hstack([base.D, np.zeros((base.noutputs, gsys.ninputs))])
    out_names = list(base.output_labels) if kinds else []
    if not kinds:
        C, Dm = C[:0], Dm[:0]
    if want_gust:
        C = np.vstack([C, np.hstack([np.zeros((gsys.noutputs, nx)), gsys.C])])
        Dm = np.vstack([Dm, np.hstack([np.zeros((gsys.noutputs, base.ninputs)), gsys.D])])
        out_names += list(gsys.output_labels)
    name = default_name("blade_row_gust" if engine_order is None else f"blade_row_gust_eo{engine_order}", name)
    return control.ss(A, B, C, Dm, states=list(base.state_labels) + list(gsys.state_labels),
                      inputs=list(base.input_labels) + list(gsys.input_labels), outputs=out_names, name=name)
