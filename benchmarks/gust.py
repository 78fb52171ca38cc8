"""Benchmark: Kussner's function vectorized, the cascade's indicial (sharp-edged gust) response, and a
high-resolution Whitehead solve.

Prints ``RESULT kussner_seconds_per_value=... kussner_max_error=... indicial_seconds=...
indicial_change_k60=... high_k_seconds_per_point=...``: the time per value of rs.kussner_function over 1e5
distinct s and its largest difference from the sine transform by adaptive quadrature (20 values, s >= 5); the time of one
rs.indicial_gust_response (s/c 1, stagger 45, beta = 1 rad, 200 values of s, k_max 30) and its largest change
with k_max 60; the time per frequency of WhiteheadCascade at k = 200 (232 Glauert modes).
``kussner_speedup=`` is the time per value of the adaptive quadrature (the former way, one pair of QUADPACK
calls per value) over that of the vectorized function.

Run: ``.venv/bin/python benchmarks/gust.py`` (``--quick``: 1e3 values of s, a coarser indicial response, k = 50;
seconds, for the test that checks the RESULT line; its timings mean little).
"""

import sys
import time

import numpy as np

import rotor_ss as rs
from rotor_ss.aero.kussner import _psi_quad
from _timing import best_of


def main(quick=False):
    n_s = 1000 if quick else 100000
    s = np.linspace(1e-6, 200.0, n_s)
    t_psi, psi = best_of(lambda: rs.kussner_function(s))
    pick = slice(n_s // 40, None, n_s // 20)    # s from 5 on: the quadrature itself is 3e-7 off at s = 1e-6
    t0 = time.perf_counter()
    quad = np.array([_psi_quad(v) for v in s[pick]])
    t_quad = (time.perf_counter() - t0) / quad.size
    err_psi = np.abs(psi[pick] - quad).max()
    cas = rs.WhiteheadCascade(1.0, 45.0)
    s_ind = np.linspace(0.0, 40.0, 50 if quick else 200)
    k_lo, k_hi = (10.0, 20.0) if quick else (30.0, 60.0)
    t_ind, r30 = best_of(lambda: rs.indicial_gust_response(cas, s_ind, beta=1.0, k_max=k_lo), repeat=1)
    r60 = rs.indicial_gust_response(cas, s_ind, beta=1.0, k_max=k_hi)
    change = max(np.abs(r30.lift - r60.lift).max(), np.abs(r30.moment - r60.moment).max())
    k = (50.0 if quick else 200.0) + 1e-3 * np.arange(4)
    t_high, _ = best_of(lambda: cas.coefficients(k * (1 + 1e-12 * np.random.rand()), 0.3), repeat=2)
    print(f"kussner_function: {t_psi / s.size * 1e6:.1f} us per value, max |error| {err_psi:.1e}; "
          f"adaptive quadrature: {t_quad * 1e6:.0f} us per value")
    print(f"indicial_gust_response: {t_ind:.2f} s, estimated error {r30.max_error:.1e}, change with k_max {k_hi:g} "
          f"{change:.1e}")
    print(f"WhiteheadCascade at k = {k[0]:g}: {t_high / k.size:.3f} s per frequency")
    print(f"RESULT kussner_seconds_per_value={t_psi / s.size:.3e} kussner_max_error={err_psi:.2e} "
          f"kussner_speedup={t_quad / (t_psi / s.size):.0f} "
          f"indicial_seconds={t_ind:.3f} indicial_change_k60={change:.2e} "
          f"high_k_seconds_per_point={t_high / k.size:.3e}")


if __name__ == "__main__":
    main(quick="--quick" in sys.argv[1:])
