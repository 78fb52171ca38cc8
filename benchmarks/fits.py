"""Transient-fit benchmark: the thesis's cascade (s/c = 1, stagger 45 deg, midchord, N = 9, 0 <= k <= 1).

Prints the largest absolute error (over the four types, A+ and A-, on the 41-point grid of
0 <= k <= 1) of the thesis's three-point fit (Appendix A) and of least-squares fits with 1..6
lags, the time each fit takes (the cascade is solved once beforehand and its solution kept, so this
is the fit's own work), and the ratio three-point / best least-squares fit with at most
three lags. Ends with one line ``RESULT name=value ...``.

Run: ``.venv/bin/python benchmarks/fits.py`` (``--quick``: 1-3 lags, 3 angles, a 21-point grid, a few seconds,
for the test that runs every benchmark).
"""

import sys
import time

import numpy as np

import rotor_ss as rs


def main(quick=False):
    cascade = rs.WhiteheadCascade(gap_chord=1.0, stagger_deg=45.0)
    beta = 2 * np.pi * np.arange(5 if not quick else 3) / 9
    grid = np.linspace(0.0, 1.0, 21 if quick else 41)
    max_lags = 3 if quick else 6
    cascade.coefficients(grid[None, :], np.r_[beta, -beta][:, None], axis=0.5)   # solved once; the fits reuse it
    results = {}
    for b2_from in ("A13", "A7"):
        t0 = time.perf_counter()
        fit = rs.fit_transient(cascade, beta, axis=0.5, method="three-point", b2_from=b2_from, k_check=grid)
        dt = time.perf_counter() - t0
        results[f"three_point_{b2_from}"] = fit.max_error
        print(f"three-point (B2 from {b2_from}): max error {fit.max_error:.3e}, rms {fit.rms_error:.3e}, "
              f"g0 = {np.round(fit.g[:, 0], 4)}, {dt:.2f} s")
    for lags in range(1, max_lags + 1):
        t0 = time.perf_counter()
        fit = rs.fit_transient(cascade, beta, axis=0.5, method="least-squares", lags=lags, k=grid)
        dt = time.perf_counter() - t0
        results[f"lsq{lags}"] = fit.max_error
        results[f"lsq{lags}_seconds"] = dt
        print(f"least squares, {lags} lag(s): max error {fit.max_error:.3e}, rms {fit.rms_error:.3e}, "
              f"per beta {np.array2string(fit.info['max_error_per_beta'], precision=1)}, {dt:.2f} s")
    three = min(results["three_point_A13"], results["three_point_A7"])
    best3 = min(results[f"lsq{n}"] for n in (1, 2, 3))
    ratio = three / best3
    print(f"goal: max error < 1e-3 with <= 3 lags: {best3 < 1e-3}; >= 3x better than three-point: {ratio >= 3}")
    print("RESULT " + " ".join([f"three_point_max_error={results['three_point_A13']:.3e}",
                                f"three_point_A7_max_error={results['three_point_A7']:.3e}"]
                               + [f"lsq{n}_max_error={results[f'lsq{n}']:.3e}" for n in range(1, max_lags + 1)]
                               + [f"lsq3_seconds={results['lsq3_seconds']:.3f}", f"ratio={ratio:.1f}"]))


if __name__ == "__main__":
    main(quick="--quick" in sys.argv[1:])
