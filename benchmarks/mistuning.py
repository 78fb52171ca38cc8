"""Benchmark: engine-order forced response of 200 randomly mistuned rotors, batched against a loop.

N = 24 torsion blades (nu = 86.2, no structural damping, midchord, Whitehead cascade s/c = 1,
stagger 45 deg, least-squares fit with one lag), 2 % normal mistuning through the inertias,
u_bar = 0.8 of the tuned flutter point, engine order 1, 400 frequencies over the resonance band.

* batched: :func:`rotor_ss.batched_frequency_response` - all 200 state matrices in one array, one
  ``numpy.linalg.eig`` call, V^-1 b by one batched solve, the response at all frequencies by
  batched matrix products (thesis (4-13)-(4-14)).
* loop (the straightforward way): per rotor ``cascade_ss(rotor, fit, u_bar, engine_order=1)``
  (a ``control.ss``) and ``control.frequency_response``, engine-order columns 'eo_cos' - i 'eo_sin'.
* lean loop: per rotor ``control.ss(A, B_eo, C, 0)`` with only the two engine-order inputs (the
  matrices taken from the batched builder) and ``control.frequency_response`` - what a careful user
  would write.
* floor: bare ``numpy.linalg.eig`` of the same stacked state matrices.
* for information, the batched path on two threads (two chunks; numpy's eig releases the GIL).

Timings are measured within this one run (others may share the cores): the fast paths are the best of
several repeats, the straightforward loop (some minutes) is run once. BLAS threads matter: on a machine whose cores are
busy, multithreaded OpenBLAS slows the loop's many small products far more than the batched path (which
flatters the speedup), so the script pins BLAS to one thread (``OPENBLAS_NUM_THREADS=1`` unless set
otherwise in the environment): figures that depend less on the load.
Prints ``RESULT speedup=... floor_ratio=... max_rel_diff=... speedup_lean=... speedup_lean_two_threads=...``.

Run: ``.venv/bin/python benchmarks/mistuning.py`` (``--quick``: N = 9, 8 rotors, 60 frequencies, seconds, for
the test that runs every benchmark; its timings mean little).
"""

import os
import sys

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")     # before numpy loads: see the docstring

import concurrent.futures as cf  # noqa: E402
import control  # noqa: E402
import numpy as np  # noqa: E402

import rotor_ss as rs  # noqa: E402
from _timing import best_of  # noqa: E402

QUICK = "--quick" in sys.argv[1:]
N = 9 if QUICK else 24
N_ROTORS = 8 if QUICK else 200
N_OMEGA = 60 if QUICK else 400


def main():
    cascade = rs.WhiteheadCascade(gap_chord=1.0, stagger_deg=45.0)
    fit = rs.fit_transient(cascade, rs.interblade_phase_angles(N), axis=0.5, method="least-squares", lags=1)
    rotor = rs.Rotor(N, 86.2)
    flutter = rs.find_flutter(rotor, fit, (0.5, 10.0))
    u_bar = 0.8 * flutter.u_bar
    model = rs.MistuningModel(rotor, fit)
    gamma = rs.mistuning_samples(N, 0.02, N_ROTORS, seed=0)
    regime = rs.damping_regime(model, None, u_bar, 1)
    f = regime.eigenvalues.imag
    omega = np.linspace(0.97 * f.min() * gamma.min(), 1.03 * f.max() * gamma.max(), N_OMEGA)
    A = model.state_matrices(gamma, u_bar)
    print(f"N = {N}, {model.n_states} states per rotor ({model.matrices.n_lag_states} lag states), "
          f"{N_ROTORS} rotors, {N_OMEGA} frequencies {omega[0]:.3f}..{omega[-1]:.3f}; tuned flutter "
          f"u_bar = {flutter.u_bar:.4f}, forced at u_bar = {u_bar:.4f}")
    print(regime.description)

    # batched path and its floor, interleaved so that both see the same load
    t_eig, t_batch = [], []
    for _ in range(2 if QUICK else 5):
        t, _ = best_of(lambda: np.linalg.eig(A), 1)
        t_eig.append(t)
        t, H = best_of(lambda: rs.batched_frequency_response(model, None, u_bar, 1, gamma, omega), 1)
        t_batch.append(t)
    t_eig, t_batch = min(t_eig), min(t_batch)

    def loop():
        out = np.empty_like(H)
        for i in range(N_ROTORS):
            sys = rs.cascade_ss(rotor.mistune(gamma[i]), fit, u_bar, engine_order=1)
            fr = control.frequency_response(sys, omega).complex          # (outputs, inputs, n_w)
            out[i] = (fr[:, -2] - 1j * fr[:, -1]).T
        return out

    structure = model.structure(gamma)
    B_eo = model.matrices.input_matrix(structure=structure) @ np.column_stack(
        [model.load_pattern(1).real, -model.load_pattern(1).imag])          # 'eo_cos', 'eo_sin' columns
    C = model.output_matrix()

    def lean_loop():
        out = np.empty_like(H)
        for i in range(N_ROTORS):
            sys = control.ss(A[i], B_eo[i], C, 0)
            fr = control.frequency_response(sys, omega).complex
            out[i] = (fr[:, 0] - 1j * fr[:, 1]).T
        return out

    # the same on two threads (numpy's eig releases the GIL): what executor=ThreadPoolExecutor(2) gives
    halves = np.array_split(gamma, 2)
    with cf.ThreadPoolExecutor(2) as pool:
        t_threads, H2 = best_of(lambda: np.concatenate(list(pool.map(
            lambda g: rs.batched_frequency_response(model, None, u_bar, 1, g, omega), halves))), 2 if QUICK else 5)
    assert np.all(np.abs(H2 - H) <= 1e-12 * np.abs(H))

    t_loop, ref = best_of(loop, 1)
    t_lean, ref_lean = best_of(lean_loop, 2)
    rel = np.abs(H - ref) / np.abs(ref)
    max_rel_diff = max(rel.max(), (np.abs(H - ref_lean) / np.abs(ref_lean)).max())
    speedup, lean, floor = t_loop / t_batch, t_lean / t_batch, t_batch / t_eig
    amp = np.abs(H).max(axis=(1, 2))
    print(f"batched: {t_batch:.3f} s ({1e3 * t_batch / N_ROTORS:.2f} ms per rotor); bare numpy.linalg.eig of the "
          f"stack: {t_eig:.3f} s; ratio {floor:.2f} (goal <= 2)")
    print(f"loop (cascade_ss + control.frequency_response): {t_loop:.2f} s ({1e3 * t_loop / N_ROTORS:.1f} ms per "
          f"rotor), speedup {speedup:.1f} (goal >= 20)")
    print(f"lean loop (control.ss with the 2 engine-order inputs + frequency_response): {t_lean:.2f} s "
          f"({1e3 * t_lean / N_ROTORS:.1f} ms per rotor), speedup {lean:.1f}")
    print(f"batched on two threads (two chunks, ThreadPoolExecutor): {t_threads:.3f} s, speedup over the loop "
          f"{t_loop / t_threads:.1f}, over the lean loop {t_lean / t_threads:.1f}")
    print(f"largest relative difference |H_batched - H_loop| / |H_loop| over all rotors, frequencies, blades: "
          f"{max_rel_diff:.2e} (goal <= 1e-9)")
    print(f"largest blade peak on the grid over the tuned rotor's: mean "
          f"{amp.mean() / np.abs(model.frequency_response(np.ones((1, N)), u_bar, 1, omega)).max():.3f}")
    print(f"RESULT speedup={speedup:.1f} floor_ratio={floor:.2f} max_rel_diff={max_rel_diff:.2e} "
          f"speedup_lean={lean:.1f} speedup_lean_two_threads={t_lean / t_threads:.1f}")


if __name__ == "__main__":
    main()
