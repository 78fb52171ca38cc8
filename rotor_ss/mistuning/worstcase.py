"""The most amplifying mistuning pattern within bounds (a worst-case search against Whitehead's bound)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._frozen import ReadOnly
from .._validate import check_u_bar, frequency_grid, integer, positive_scalar
from .bounds import DampingRegime, regime_of, whitehead_bound
from .forced import default_omega, forced_chunk, tuned_peak
from .model import as_model

__all__ = ["WorstCaseResult", "worst_case_mistuning"]


@dataclass(frozen=True, eq=False)
class WorstCaseResult(ReadOnly):
    """The most amplifying mistuning pattern found within +-max_deviation.

    Attributes
    ----------
    frequency_ratios : ndarray (N,)
        Blade frequencies of the worst pattern.
    deviation : ndarray (N,)
        gamma_j / gamma_tuned - 1, within +-max_deviation.
    amplification : float
        Its largest blade peak over the tuned peak.
    peak_frequency : float
    peak_blade : int
    bound : float
        Whitehead's (1 + sqrt N) / 2.
    fraction_of_bound : float
        amplification / bound.
    regime : DampingRegime
    max_deviation : float
    start_amplification, final_amplification : ndarray (n_starts,)
        Each local search's starting and final value.
    n_evaluations : int
        Forced-response evaluations used (screening included).
    """

    frequency_ratios: np.ndarray
    deviation: np.ndarray
    amplification: float
    peak_frequency: float
    peak_blade: int
    bound: float
    fraction_of_bound: float
    regime: DampingRegime
    max_deviation: float
    start_amplification: np.ndarray
    final_amplification: np.ndarray
    n_evaluations: int


def worst_case_mistuning(rotor, fit, u_bar, engine_order, max_deviation, *, n_starts=6, n_screen=256, seed=0,
                         through="inertia", omega=None, n_omega=400, maxiter=150):
    """Search the blade frequency deviations within +-max_deviation for the largest forced-response amplification.

    1. Screening: ``n_screen`` random patterns (half uniform in the box, half
       on its corners, seeded) evaluated in one batched call.
    2. Local searches from the ``n_starts`` best: L-BFGS-B (``scipy.optimize``)
       on the deviations, bounded to the box. The gradient of the peak comes
       from the envelope theorem: at the peak (blade k, frequency w) the
       derivative of max |alpha| is that of |alpha_k(i w)| at fixed w, taken
       by central differences of direct complex solves (all 2N perturbed
       rotors in one batched solve).

    In the uniform-damping regime the result stays below Whitehead's bound
    (1 + sqrt N) / 2; :attr:`WorstCaseResult.fraction_of_bound` says how close
    it gets. With non-uniform aerodynamic damping it can exceed it.

    Parameters
    ----------
    rotor : Rotor or MistuningModel
    fit : TransientAero or None
    u_bar : float
    engine_order : int
    max_deviation : float
        delta: gamma_j = gamma_tuned (1 + d_j), |d_j| <= delta.
    n_starts, n_screen : int
    seed : int
    omega : array_like, optional
        Frequency grid for the peaks (default: the band of :func:`forced_response_sweep`
        for deviations of +-max_deviation).
    maxiter : int
        Iterations per local search.

    Returns
    -------
    WorstCaseResult
    """
    from scipy.optimize import minimize
    model = as_model(rotor, fit, through)
    u = float(check_u_bar(u_bar))
    n = integer("engine_order", engine_order, minimum=0)
    delta = positive_scalar("max_deviation", max_deviation, allowed="finite and > 0 (e.g. 0.02 for +-2 %)")
    if delta >= 1:
        raise ValueError(f"max_deviation must be < 1; got {delta!r}")
    n_starts = integer("n_starts", n_starts, minimum=1)
    n_screen = max(integer("n_screen", n_screen, minimum=1), n_starts)
    N = model.n_blades
    g0 = model.tuned_frequencies
    regime = regime_of(model, u, n)
    w = default_omega(model, regime, g0 * np.array([[1 - delta], [1 + delta]]), n_omega) if omega is None \
        else frequency_grid(omega)
    tuned, _ = tuned_peak(model, u, n, w, regime)
    rng = np.random.default_rng(seed)
    half = n_screen // 2
    screen = np.vstack([rng.uniform(-delta, delta, (n_screen - half, N)),
                        delta * rng.choice([-1.0, 1.0], (half, N))])
    res = forced_chunk(g0 * (1 + screen), model, u, n, w, True)
    count = n_screen
    order = np.argsort(res["peak"])[::-1][:n_starts]
    starts = screen[order]
    start_values = res["peak"][order] / tuned
    h = 1e-6 * max(delta, 1e-3)

    def evaluate(d):
        nonlocal count
        out = forced_chunk((g0 * (1 + d))[None], model, u, n, w, True)
        count += 1
        k, wk = int(out["peak_blade"][0]), float(out["peak_frequency"][0])
        pert = np.repeat(d[None], 2 * N, axis=0)
        pert[np.arange(N), np.arange(N)] += h
        pert[N + np.arange(N), np.arange(N)] -= h
        x = np.abs(model.direct_response(g0 * (1 + pert), u, n, wk)[:, k])
        grad = (x[:N] - x[N:]) / (2 * h)
        return -out["peak"][0] / tuned, -grad / tuned, wk, k

    finals, patterns, info = [], [], []
    for d0 in starts:
        opt = minimize(lambda d: evaluate(d)[:2], d0, jac=True, method="L-BFGS-B",
                       bounds=[(-delta, delta)] * N, options={"maxiter": maxiter})
        d_best = np.clip(opt.x, -delta, delta)
        val, _, wk, k = evaluate(d_best)
        finals.append(-val)
        patterns.append(d_best)
        info.append((wk, k))
    finals = np.array(finals)
    best = int(np.argmax(finals))
    if finals[best] < start_values.max():          # a local search never loses the screened best
        best_d, best_val = starts[0], start_values[0]
        wk, k = float(res["peak_frequency"][order[0]]), int(res["peak_blade"][order[0]])
    else:
        best_d, best_val = patterns[best], finals[best]
        wk, k = info[best]
    bound = whitehead_bound(N)
    return WorstCaseResult(frequency_ratios=g0 * (1 + best_d), deviation=best_d, amplification=float(best_val),
                           peak_frequency=float(wk), peak_blade=int(k), bound=bound,
                           fraction_of_bound=float(best_val / bound), regime=regime, max_deviation=delta,
                           start_amplification=start_values, final_amplification=finals, n_evaluations=count)
