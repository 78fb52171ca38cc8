"""Benchmark: the least-squares fit's root optimizer, batched Levenberg-Marquardt against scipy per problem.

The transient fit (thesis (2-18), ``fit_transient``'s default) optimizes the lag roots of a variable
projection for every phase angle from four starting points. Both ways below solve the same problems on the
same sampled data (Whitehead cascades at a few geometries, midchord, N = 9, 3 lags, 0 <= k <= 1):

* batched: ``rotor_ss._fitting.least_squares_fit``: every geometry, angle and start in one bounded
  Levenberg-Marquardt run, the Gauss-Newton products of Golub and Pereyra's Jacobian formed without it;
* scipy: ``scipy.optimize.least_squares`` (trust region, bounds, its finite-difference Jacobian) on the same
  projected residual, one problem at a time, the best start kept per angle (what the toolkit did before).

Prints ``RESULT speedup=... cost_ratio_max=... cost_ratio_min=...``: scipy time over batched time, and the
largest and smallest ratio batched cost / scipy cost of the best start per angle (< 1: the batched optimizer
finds a lower residual; costs below 1e-20 on both sides, data fitted to round-off, count as equal). Measured
on this project's 2-core machine (6 geometries): speedup 11, ratios 2e-9..1.07: where scipy stops early the
batched optimizer goes on (2e-9), and at one angle of thirty (s/c 1.5, stagger 15 deg) the two end in
different local minima, 7 % apart in cost (3.5 % in the residual).

Run: ``.venv/bin/python benchmarks/optimizer.py`` (``--quick``: two geometries, seconds).
"""

import sys
import time

import numpy as np
from scipy import optimize

import rotor_ss as rs
from rotor_ss import _fitting

GEOMETRIES = [(1.0, 45.0), (0.5, 0.0), (2.0, 60.0), (0.7, 30.0), (1.5, 15.0), (0.8, -40.0)]


def scipy_fit(k, data, lags, g_bounds, ratio=1.2):
    """The best cost per angle of scipy's trust-region least squares from the toolkit's starting points."""
    lo, hi = g_bounds
    dx = np.log(ratio)
    lower = np.r_[np.log(lo), np.full(lags - 1, dx)]
    upper = np.r_[np.log(hi), np.full(lags - 1, np.log(hi) - np.log(lo))]
    vp = _fitting._VarPro(k, data, np.ones((k.size, 8)), True, True, np.log(hi))
    best = []
    for b in range(data.shape[0]):
        costs = []
        for g0 in _fitting._starts(lags, lo, hi, float(k.max())):
            u0 = np.log(g0)
            x0 = np.minimum(np.maximum(np.r_[u0[0], np.diff(u0)], lower + 1e-9), upper - 1e-9)
            sol = optimize.least_squares(lambda x: vp.residual(x[None], np.array([b]))[0], x0,
                                         bounds=(lower, upper), method="trf", xtol=1e-10, ftol=1e-12, gtol=1e-12,
                                         max_nfev=200)
            costs.append(sol.cost)
        best.append(min(costs))
    return np.array(best)


def main(quick=False):
    geometries = GEOMETRIES[:2] if quick else GEOMETRIES
    k = np.linspace(0.0, 1.0, 41)
    beta = rs.interblade_phase_angles(9)
    data = np.concatenate([_fitting.flatten_parts(*_fitting.sample_standing_wave(
        rs.WhiteheadCascade(s, x), k, beta, 0.5)) for s, x in geometries])
    bounds = (0.01, 10.0)
    t0 = time.perf_counter()
    flat = _fitting.least_squares_fit(k, data, 3, np.ones((k.size, 8)), True, True, bounds)
    t_batched = time.perf_counter() - t0
    t0 = time.perf_counter()
    ref = scipy_fit(k, data, 3, bounds)
    t_scipy = time.perf_counter() - t0
    cost = np.array([r["cost"] for r in flat["reports"]])
    floor = 1e-20                               # both at round-off: a ratio of noise
    ratio = np.where((cost < floor) & (ref < floor), 1.0, (cost + 1e-30) / (ref + 1e-30))
    print(f"{len(geometries)} geometries x {beta.size} angles x 4 starts: batched {t_batched:.2f} s, "
          f"scipy {t_scipy:.2f} s; best cost batched / scipy per angle {ratio.min():.3g}..{ratio.max():.3g}")
    print(f"RESULT speedup={t_scipy / t_batched:.3g} cost_ratio_max={ratio.max():.3g} "
          f"cost_ratio_min={ratio.min():.3g} seconds_batched={t_batched:.3g} seconds_scipy={t_scipy:.3g}")


if __name__ == "__main__":
    main(quick="--quick" in sys.argv[1:])
