"""Benchmark: eigenvalues of a tuned 72-blade rotor, per nodal diameter against the full model.

A tuned rotor's state matrix is block diagonal by nodal diameter (thesis (3-15)-(3-21)): each pair
(q_c[r], q_s[r]) with its rates and lag states is a 6 x 6 block (one lag), r = 0 and r = N/2 smaller.
:func:`rotor_ss.nodal_diameter_eigenvalues` stacks the blocks of equal size over r and u_bar and
solves them in one ``numpy.linalg.eigvals`` call per size; the full model
(``cascade_matrices(...).eigenvalues``) solves the 2 N + n_lag state problem (3-34) at each u_bar.
Both start from (rotor, fit) and build their matrices inside the timing.

Rotor: N = 72 torsion blades, nu = 86.2, midchord, Whitehead cascade s/c = 1, stagger 45 deg,
least-squares fit with one lag; 36 reduced velocities 0.5..4. Also the StateSpace path at one u_bar:
``nodal_diameter_ss(..., r).poles()`` for every r against ``cascade_ss(...).poles()``.

Prints ``RESULT speedup=... max_abs_diff=...`` (speedup of the per-nodal-diameter path on the u_bar
grid; largest distance between matched eigenvalues).

Run: ``.venv/bin/python benchmarks/tuned.py`` (``--quick``: N = 8, 6 reduced velocities, seconds, for the
test that runs every benchmark).
"""

import sys

import numpy as np
from scipy.optimize import linear_sum_assignment

import rotor_ss as rs
from _timing import best_of

N = 8 if "--quick" in sys.argv[1:] else 72


def matched_distance(a, b):
    """Largest |a_i - b_j| over the optimal one-to-one matching of two eigenvalue sets."""
    rows, cols = linear_sum_assignment(np.abs(a[:, None] - b[None, :]))
    return float(np.abs(a[rows] - b[cols]).max())


def main():
    cascade = rs.WhiteheadCascade(gap_chord=1.0, stagger_deg=45.0)
    fit = rs.fit_transient(cascade, rs.interblade_phase_angles(N), axis=0.5, method="least-squares", lags=1)
    rotor = rs.Rotor(N, 86.2)
    u = np.linspace(0.5, 4.0, 6 if N < 72 else 36)
    cm = rs.cascade_matrices(rotor, fit)
    print(f"N = {N}: {cm.n_states} states ({cm.n_lag_states} lag states), {u.size} values of u_bar")

    t_full, full = best_of(lambda: rs.cascade_matrices(rotor, fit).eigenvalues(u))
    t_per_r, per_r = best_of(lambda: rs.nodal_diameter_eigenvalues(rotor, fit, u), 5)
    joined = np.concatenate(list(per_r.values()), axis=1)
    assert joined.shape == full.shape
    max_abs_diff = max(matched_distance(joined[i], full[i]) for i in range(u.size))

    u0 = 2.0
    t_ss_full, poles = best_of(lambda: rs.cascade_ss(rotor, fit, u0).poles())
    t_ss_r, poles_r = best_of(lambda: np.concatenate([rs.nodal_diameter_ss(rotor, fit, u0, r).poles()
                                                      for r in range(N // 2 + 1)]), 1)
    ss_diff = matched_distance(poles_r, poles)
    t_one_full, _ = best_of(lambda: rs.cascade_matrices(rotor, fit).eigenvalues(u0))
    t_one_r, _ = best_of(lambda: rs.nodal_diameter_eigenvalues(rotor, fit, u0), 5)

    speedup = t_full / t_per_r
    print(f"u_bar grid: full model {t_full:.3f} s, per nodal diameter {t_per_r * 1e3:.1f} ms: speedup {speedup:.1f} "
          f"(goal >= 10); largest matched |difference| {max_abs_diff:.2e} (goal <= 1e-9)")
    print(f"one u_bar: full {t_one_full * 1e3:.1f} ms, per nodal diameter {t_one_r * 1e3:.1f} ms "
          f"(speedup {t_one_full / t_one_r:.1f}); the per-r StateSpace models nodal_diameter_ss(...).poles() "
          f"{t_ss_r * 1e3:.0f} ms for all r against cascade_ss(...).poles() {t_ss_full * 1e3:.0f} ms, "
          f"same poles to {ss_diff:.1e}")
    print(f"RESULT speedup={speedup:.1f} max_abs_diff={max(max_abs_diff, ss_diff):.2e}")


if __name__ == "__main__":
    main()
