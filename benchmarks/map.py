"""Benchmark: flutter maps (issue 15) - a plain loop of find_flutter calls, the toolkit's map, two workers.

The thesis's rotor (N = 9, nu = 86.2, midchord, no structural damping), Whitehead cascade, the toolkit's default
transient fit, u_bar in 0..10.

* Map A, the 20 x 20 geometry map: s/c 0.5..2.0 x stagger 0..60 deg, 400 geometries.
  - loop: what a user writes without the map: per point ``WhiteheadCascade(s/c, xi)``, ``fit_transient(cascade,
    beta_r, axis=0.5)``, ``find_flutter(rotor, fit)``;
  - batched: ``rs.flutter_map(rotor, grid)`` in this process;
  - two workers: the same map on a ``concurrent.futures.ProcessPoolExecutor(2)``.
  Every point is a new geometry, so both paths solve 400 cascades and make 400 fits: the map cannot share
  aerodynamics here, and the cascade and the fit are nearly all of the time (``aero_fraction``).
* Map B, geometry with an axis: stagger 0..60 deg x elastic axis 0.3..0.7 (20 x 20): the map solves 20 cascades and
  fits each once (``fit_axis=0.5``), moving the fit exactly to the 20 axes; the loop makes 400 of each.
* Map C, structure: inertia ratio 40..200 x frequency ratio 0.8..1.2 (20 x 20) on the thesis's cascade: the map
  solves one cascade and one fit for 400 points; the loop makes 400 of each.
  For B and C the loop's time is measured on a sample of its points (every 10th) and scaled to 400: their points
  cost the same, one cascade, fit and flutter search each. Since the cascade keeps its solutions for every
  cascade of the same geometry (0732f16), the loop's repeated geometries of B and C are solved once as well:
  the loop then pays for the fits and searches, and the two speedups measured before read lower (not yet
  measured again).

``max_rel_diff`` is the largest relative difference of u_bar between the loop and the map over map A (and B's and
C's sampled points): the same fit and the same solver, so it should be round-off. BLAS is pinned to one thread
(``OPENBLAS_NUM_THREADS=1`` unless set otherwise) so that the worker scaling measures the workers, not
oversubscribed BLAS threads. On a machine shared with others the worker scaling reads low; it says so with the
load average.

Prints ``RESULT speedup_batched=... worker_scaling=... max_rel_diff=... aero_fraction=... speedup_axis_map=...
speedup_structural_map=... seconds_loop=... seconds_batched=... seconds_two_workers=...``.

Run: ``.venv/bin/python benchmarks/map.py`` (about 7 minutes on this project's 2-core machine: map A's loop and
map are 400 cascade solutions and fits each) or ``--quick`` (seconds: 2 x 2 maps with the cheap three-point fit).

Measured on this project's 2-core machine, whose speed varies by up to 2x from minute to minute: loop 152.8 s,
map 103.5 s, two workers 48.6 s (``speedup_batched=1.48 worker_scaling=2.13 max_rel_diff=6e-14
speedup_axis_map=4.42 speedup_structural_map=7.68``); after the Whitehead solver kept its phase factors with
the blade matrix (about twice as fast per call), loop 134.9 s, map 92.5 s, two workers 37.3 s
(``speedup_batched=1.46 worker_scaling=2.48 max_rel_diff=9.8e-14 speedup_axis_map=4.25
speedup_structural_map=7.23``; the tests ran beside the loop's first minute). The goal of 5 for map A is out
of reach by construction: each point is a new cascade whose solution and sampling are the same work in the
loop and in the map (no two geometries share them); what can be shared is (the blade's own matrix and phase
factors, the batched fit, the block eigenvalues).
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")     # before numpy loads: see the docstring

import argparse  # noqa: E402
import concurrent.futures as cf  # noqa: E402
import time  # noqa: E402
import warnings  # noqa: E402

import numpy as np  # noqa: E402

import rotor_ss as rs  # noqa: E402

N = 9
NU = 86.2
AXIS = 0.5
U_RANGE = (0.0, 10.0)


def loop_point(rotor, beta, fit_options, gap_chord, stagger_deg, axis):
    """One point the plain way: cascade, fit, find_flutter."""
    cascade = rs.WhiteheadCascade(gap_chord, stagger_deg)
    fit = rs.fit_transient(cascade, beta, axis=axis, **fit_options)
    return rs.find_flutter(rotor, fit, U_RANGE, warn=False)


def timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def rel_diff(a, b):
    both = np.isfinite(a) & np.isfinite(b)
    same_kind = np.isfinite(a) == np.isfinite(b)
    if not np.all(same_kind):
        return np.inf
    return float(np.max(np.abs(a[both] / b[both] - 1))) if both.any() else 0.0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="small grids and the cheap three-point fit (seconds)")
    args = parser.parse_args()
    quick = args.quick
    warnings.simplefilter("ignore")          # fit-range and unstable-at-start notes of single points: not timed here
    n_a = n_b = n_c = (2, 2) if quick else (20, 20)
    fit_options = {"method": "three-point", "k_check": [0.0, 0.1, 1.0]} if quick else {}
    sample = 1 if quick else 10
    rotor = rs.Rotor(N, NU)
    beta = rs.interblade_phase_angles(N)
    print(f"N = {N}, nu = {NU}, axis {AXIS}, fit: {fit_options or 'fit_transient defaults'}; load average "
          f"{os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")

    # ------------------------------------------------------------- map A: 20 x 20 geometries
    sc = np.linspace(0.5, 2.0, n_a[0])
    st = np.linspace(0.0, 60.0, n_a[1])
    grid = {"gap_chord": sc, "stagger_deg": st, "elastic_axis": AXIS}
    t_aero = 0.0

    def loop_a():
        nonlocal t_aero
        u = np.full(n_a, np.nan)
        for i, s in enumerate(sc):
            for j, x in enumerate(st):
                t0 = time.perf_counter()
                cascade = rs.WhiteheadCascade(s, x)
                fit = rs.fit_transient(cascade, beta, axis=AXIS, **fit_options)
                t_aero += time.perf_counter() - t0
                res = rs.find_flutter(rotor, fit, U_RANGE, warn=False)
                u[i, j] = res.u_bar if res.found else np.nan
        return u

    t_loop, u_loop = timed(loop_a)
    print(f"map A loop: {t_loop:.1f} s ({t_aero / t_loop:.1%} in cascades and fits)")
    t_map, fmap = timed(lambda: rs.flutter_map(rotor, grid, fit_options=fit_options, u_bar_range=U_RANGE,
                                              progress=False))
    print(f"map A batched, one process: {t_map:.1f} s")
    with cf.ProcessPoolExecutor(max_workers=2) as pool:
        pool.submit(int, 0).result()                           # workers started before the clock
        t_two, fmap2 = timed(lambda: rs.flutter_map(rotor, grid, fit_options=fit_options, u_bar_range=U_RANGE,
                                                   executor=pool, progress=False))
    print(f"map A two workers: {t_two:.1f} s; load average now {os.getloadavg()[0]:.2f}")
    u_map = np.where(fmap.found, fmap.u_bar, np.nan)
    diff = [rel_diff(u_map, u_loop)]
    identical = np.array_equal(fmap.u_bar, fmap2.u_bar, equal_nan=True)
    print(f"map A: flutter at {int(fmap.found.sum())} of {fmap.u_bar.size} points; two workers identical: {identical}")

    # ------------------------------------------------------------- map B: stagger x axis, one fit per geometry
    st_b = np.linspace(0.0, 60.0, n_b[0])
    ax_b = np.linspace(0.3, 0.7, n_b[1])
    t_b, map_b = timed(lambda: rs.flutter_map(rotor, {"gap_chord": 1.0, "stagger_deg": st_b, "elastic_axis": ax_b},
                                             fit_options=fit_options, fit_axis=AXIS, u_bar_range=U_RANGE,
                                             progress=False))
    points = [(i, j) for i in range(n_b[0]) for j in range(n_b[1])][::sample]

    def loop_b():
        out = []
        for i, j in points:
            cascade = rs.WhiteheadCascade(1.0, st_b[i])
            fit = rs.fit_transient(cascade, beta, axis=AXIS, **fit_options).transfer_axis(ax_b[j])
            res = rs.find_flutter(rotor, fit, U_RANGE, warn=False)
            out.append(res.u_bar if res.found else np.nan)
        return np.array(out)

    t_loop_b, u_b = timed(loop_b)
    t_loop_b *= n_b[0] * n_b[1] / len(points)
    diff.append(rel_diff(np.array([map_b.u_bar[p] if map_b.found[p] else np.nan for p in points]), u_b))
    print(f"map B (stagger x axis, one fit per stagger): map {t_b:.1f} s, loop {t_loop_b:.1f} s "
          f"(from {len(points)} points)")

    # ------------------------------------------------------------- map C: inertia x frequency ratio
    nu_c = np.linspace(40.0, 200.0, n_c[0])
    g_c = np.linspace(0.8, 1.2, n_c[1])
    t_c, map_c = timed(lambda: rs.flutter_map(rotor, {"gap_chord": 1.0, "stagger_deg": 45.0, "elastic_axis": AXIS,
                                                     "inertia_ratio": nu_c, "frequency_ratio": g_c},
                                             fit_options=fit_options, u_bar_range=U_RANGE, progress=False))
    points = [(i, j) for i in range(n_c[0]) for j in range(n_c[1])][::sample]

    def loop_c():
        out = []
        for i, j in points:
            res = loop_point(rs.Rotor(N, nu_c[i], g_c[j]), beta, fit_options, 1.0, 45.0, AXIS)
            out.append(res.u_bar if res.found else np.nan)
        return np.array(out)

    t_loop_c, u_c = timed(loop_c)
    t_loop_c *= n_c[0] * n_c[1] / len(points)
    diff.append(rel_diff(np.array([map_c.u_bar[p] if map_c.found[p] else np.nan for p in points]), u_c))
    print(f"map C (inertia x frequency ratio): map {t_c:.1f} s, loop {t_loop_c:.1f} s (from {len(points)} points)")

    print(f"RESULT speedup_batched={t_loop / t_map:.3g} worker_scaling={t_map / t_two:.3g} "
          f"max_rel_diff={max(diff):.3g} aero_fraction={t_aero / t_loop:.3g} speedup_axis_map={t_loop_b / t_b:.3g} "
          f"speedup_structural_map={t_loop_c / t_c:.3g} seconds_loop={t_loop:.4g} seconds_batched={t_map:.4g} "
          f"seconds_two_workers={t_two:.4g} identical_two_workers={int(identical)}")


if __name__ == "__main__":
    main()
