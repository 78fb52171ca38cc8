"""Transient fits of a compressible row across and away from an acoustic resonance (docs/theory.md (C22), (C23)).

The thesis's row (s/c = 1, stagger 45 deg, midchord) at M = 0.5; the 40 deg standing-wave pair
(A+ at +40 deg resonates at k = 0.406, A- at -40 deg at 0.900). Prints the largest error, against
the exact coefficients on a fine grid, of

* least-squares fits over 0 <= k <= 1 (both cusps inside) with 1..6 lags: more lags do not help;
* fits on the window about k = 0.3 (ratio 1.5) that keeps a relative margin of 0.05..0.25 from
  the cusp, with 2, 3 and 4 lags: the error falls steeply with the margin;
* the thesis's rotor at M = 0.5 by both routes (frequency domain and StateSpace on the window),
  with the time of each.

Ends with one line ``RESULT name=value ...``.

Run: ``.venv/bin/python benchmarks/compressible_fits.py`` (``--quick``: 1, 3 and 6 lags across, margins 0.05
and 0.25 with 3 lags, the rotor's k method on 0.15..0.6; seconds, for the test that checks the RESULT line)
"""

import sys
import time
import warnings

import numpy as np

import rotor_ss as rs

DEG = np.pi / 180


def error(sub, fit, k):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rs.AcousticResonanceWarning)
        exact = sub.coefficients(k[None, :], np.concatenate([fit.beta, -fit.beta])[:, None], axis=fit.axis)
    A_plus, A_minus = fit.approximate(k, warn=False)
    n = fit.beta.size
    return max(np.abs(A_plus - exact[:n]).max(), np.abs(A_minus - exact[n:]).max())


def main(quick=False):
    warnings.simplefilter("ignore", rs.AcousticResonanceWarning)
    sub = rs.SubsonicCascade(1.0, 45.0, 0.5)
    pair = [40 * DEG]
    out = {}
    fine = np.linspace(0.0, 1.0, 401)
    for lags in ((1, 3, 6) if quick else range(1, 7)):
        fit = rs.fit_transient(sub, pair, axis=0.5, method="least-squares", lags=lags, n_k=21 if quick else 41)
        out[f"across_lags{lags}"] = error(sub, fit, fine)
        print(f"0 <= k <= 1 across both cusps, {lags} lag(s): max error {out[f'across_lags{lags}']:.3e}")
    for margin in ((0.05, 0.25) if quick else (0.05, 0.1, 0.15, 0.2, 0.25)):
        for lags in ((3,) if quick else (2, 3, 4)):
            fit = rs.fit_near(sub, pair, 0.3, axis=0.5, lags=lags, ratio=1.5, margin=margin)
            e = error(sub, fit, np.linspace(*fit.k_range, 101))
            out[f"window_m{margin:g}_lags{lags}"] = e
            print(f"window {np.round(fit.k_range, 4)} (margin {margin:g}), {lags} lags: max error {e:.3e}")
    rotor = rs.Rotor(9, inertia_ratio=86.2, elastic_axis=0.5)
    t0 = time.perf_counter()
    exact = rs.mach_flutter(rotor, sub, 0.5, **(dict(k_range=(0.15, 0.6), n_k=24) if quick else {}))
    t1 = time.perf_counter()
    ss = rs.mach_flutter(rotor, sub, 0.5, method="state-space", seed=exact)
    t2 = time.perf_counter()
    persistent = exact.persistent_u_bar
    window_error = error(sub, ss.fit, np.linspace(*ss.fit.k_range, 101))
    print(f"thesis rotor at M = 0.5: frequency domain lowest onset u_bar {exact.u_bar:.6f} (k {exact.k:.5f}, "
          f"{exact.interblade_phase_deg:.0f} deg), persistent flutter {persistent:.6f}, bubbles "
          f"{[tuple(round(x, 4) for x in b) for b in exact.bubbles]} in {t1 - t0:.2f} s; state space {ss.u_bar:.6f} "
          f"in {t2 - t1:.2f} s "
          f"(window {np.round(ss.fit.k_range, 4)}, fit error {window_error:.2e})")
    print("RESULT " + " ".join([f"across_lags3_max_error={out['across_lags3']:.3e}",
                                f"across_lags6_max_error={out['across_lags6']:.3e}",
                                f"window_margin0.25_lags3_max_error={out['window_m0.25_lags3']:.3e}",
                                f"thesis_mach05_u_bar={persistent:.6f}",
                                f"window_margin0.05_lags3_max_error={out['window_m0.05_lags3']:.3e}",
                                f"thesis_mach05_rel_diff={abs(ss.u_bar / persistent - 1):.2e}",
                                f"thesis_mach05_window_error={window_error:.2e}",
                                f"frequency_domain_seconds={t1 - t0:.2f}", f"state_space_seconds={t2 - t1:.2f}"]))


if __name__ == "__main__":
    main(quick="--quick" in sys.argv[1:])
