"""Benchmark: cascade coefficients for a 64 x 10 (k, beta) table, incompressible and compressible.

Incompressible (Whitehead, s/c = 1, stagger 45 deg): the batched call (one ``coefficients`` call
for the whole table) against the straightforward way (one call per point), and the accuracy
reached against a solution with twice the Glauert modes.

Compressible (``SubsonicCascade``, the same row at M = 0.5, k in [0, 1.5] as above): the batched
call, and its largest difference from a solve with every resolution doubled (Glauert modes and
Chebyshev nodes; the acoustic mode sums already run to 6e-16 at every node). Goal of issue 11:
within 10x of the incompressible time per point, at <= 1e-6.

BLAS threads are pinned to one (``OPENBLAS_NUM_THREADS=1`` unless set otherwise): on a machine whose
cores are busy, multithreaded OpenBLAS slows the many small products of both solvers by large and
erratic factors.

Prints ``RESULT seconds_per_point=... max_error=... speedup=... compressible_seconds_per_point=...
compressible_max_error=... compressible_ratio=...``.

Run: ``.venv/bin/python benchmarks/aero.py`` (``--quick``: a 16 x 4 table, seconds, for the test that checks
the RESULT line; its timings mean little).
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")     # before numpy loads: see the docstring

import sys  # noqa: E402
import warnings  # noqa: E402

import numpy as np  # noqa: E402

import rotor_ss as rs  # noqa: E402
from rotor_ss.aero import whitehead  # noqa: E402
from _timing import best_of  # noqa: E402


def main(quick=False):
    cas = rs.WhiteheadCascade(gap_chord=1.0, stagger_deg=45.0)
    k = np.linspace(0.0, 1.5, 16 if quick else 64)
    beta = 2 * np.pi * np.arange(4 if quick else 10) / (4 if quick else 10)

    def batch():
        whitehead._SOLVES.clear()          # time the solve, not the kept answer (grids and blade matrices stay warm)
        return cas.coefficients(k[:, None], beta[None, :], axis=0.5)

    t_batch, table = best_of(batch)
    sub_k = k[::8]
    t_loop, loop = best_of(lambda: np.array([[cas.coefficients(kv, bv, axis=0.5) for bv in beta]
                                             for kv in sub_k]), repeat=1)
    assert np.allclose(loop, table[::8], atol=1e-12)
    per_point_loop = t_loop / loop[..., 0, 0].size
    fine = rs.WhiteheadCascade(1.0, 45.0, n_modes=2 * cas.n_modes)
    ref = fine.coefficients(k[:, None], beta[None, :], axis=0.5)
    max_error = np.abs(table - ref).max()
    per_point = t_batch / table[..., 0, 0].size
    print(f"{k.size} x {beta.size} table: {t_batch * 1e3:.1f} ms ({per_point * 1e6:.1f} us per point); "
          f"one call per point: {per_point_loop * 1e6:.1f} us per point")
    print(f"max |error| against {fine.n_modes} Glauert modes: {max_error:.2e}")

    # compressible: a fresh model per repeat (no cached solve), resonances in the table are expected
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rs.AcousticResonanceWarning)

        def compressible():
            return rs.SubsonicCascade(1.0, 45.0, 0.5).coefficients(k[:, None], beta[None, :], axis=0.5)

        t_sub, sub_table = best_of(compressible)
        doubled = rs.SubsonicCascade(1.0, 45.0, 0.5)
        doubled._scale = 2
        sub_ref = doubled.coefficients(k[:, None], beta[None, :], axis=0.5)
    sub_error = np.abs(sub_table - sub_ref).max()
    sub_per_point = t_sub / sub_table[..., 0, 0].size
    ratio = sub_per_point / per_point
    print(f"compressible M = 0.5, {k.size} x {beta.size} table: {t_sub * 1e3:.1f} ms ({sub_per_point * 1e6:.1f} us per point, "
          f"{ratio:.1f} x the incompressible); max |change| with every resolution doubled: {sub_error:.2e}")
    print(f"RESULT seconds_per_point={per_point:.3e} max_error={max_error:.2e} "
          f"speedup={per_point_loop / per_point:.1f} compressible_seconds_per_point={sub_per_point:.3e} "
          f"compressible_max_error={sub_error:.2e} compressible_ratio={ratio:.1f}")


if __name__ == "__main__":
    main(quick="--quick" in sys.argv[1:])
