"""Benchmark: Kussner's function vectorized, the cascade's indicial (sharp-edged gust) response, and a
high-resolution Whitehead solve.

Prints ``RESULT kussner_seconds_per_value=... kussner_max_error=... indicial_seconds=...
indicial_change_k60=... high_k_seconds_per_point=...``: the time per value of rs.kussner_function over 1e5
distinct s and its largest difference from the sine transform by adaptive quadrature (20 values, s >= 5); the time of one
rs.indicial_gust_response (s/c 1, stagger 45, beta = 1 rad, 200 values of s, k_max 30) and its largest change
with k_max 60; the time per frequency of WhiteheadCascade at k = 200 (232 Glauert modes).
"""

import numpy as np

import rotor_ss as rs
from rotor_ss.aero.kussner import _psi_quad
from _timing import best_of


def main():
    s = np.linspace(1e-6, 200.0, 100000)
    t_psi, psi = best_of(lambda: rs.kussner_function(s))
    pick = slice(2500, None, 5000)              # s from 5 on: the quadrature itself is 3e-7 off at s = 1e-6
    err_psi = np.abs(psi[pick] - np.array([_psi_quad(v) for v in s[pick]])).max()
    cas = rs.WhiteheadCascade(1.0, 45.0)
    s_ind = np.linspace(0.0, 40.0, 200)
    t_ind, r30 = best_of(lambda: rs.indicial_gust_response(cas, s_ind, beta=1.0, k_max=30.0), repeat=1)
    r60 = rs.indicial_gust_response(cas, s_ind, beta=1.0, k_max=60.0)
    change = max(np.abs(r30.lift - r60.lift).max(), np.abs(r30.moment - r60.moment).max())
    k = 200.0 + 1e-3 * np.arange(4)
    t_high, _ = best_of(lambda: cas.coefficients(k * (1 + 1e-12 * np.random.rand()), 0.3), repeat=2)
    print(f"kussner_function: {t_psi / s.size * 1e6:.1f} us per value, max |error| {err_psi:.1e}")
    print(f"indicial_gust_response: {t_ind:.2f} s, estimated error {r30.max_error:.1e}, change with k_max 60 "
          f"{change:.1e}")
    print(f"WhiteheadCascade at k = 200: {t_high / k.size:.3f} s per frequency")
    print(f"RESULT kussner_seconds_per_value={t_psi / s.size:.3e} kussner_max_error={err_psi:.2e} "
          f"indicial_seconds={t_ind:.3f} indicial_change_k60={change:.2e} "
          f"high_k_seconds_per_point={t_high / k.size:.3e}")


if __name__ == "__main__":
    main()
