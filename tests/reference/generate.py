"""Generate the stored reference values ``tests/data/reference_*.json``.

Run from the repository root::

    python -m tests.reference.generate

Every point is solved twice, at the default resolution (R20) and with every lattice level doubled;
every level is doubled (up to twice) until the extrapolation's error estimate is below
2e-9 max(1, |A|); the stored value is the last, and ``self_convergence`` records the largest change
in the last doubling (beside the extrapolation's own ``error_estimate``). ``reference_points.json`` holds points that no
document tabulates (geometries, Mach numbers, k, beta, axes; cut-on and cut-off acoustic modes, at
least 2e-2 relative from any acoustic resonance); ``reference_thesis.json`` holds the points of the
thesis's Tables 3d and 4 (s/c = 1, stagger 0 and 45, leading edge).
"""

from __future__ import annotations

import json
import math
import pathlib
import platform
import time

import numpy as np

from .cascade import CascadeReference, IsolatedReference, _levels

DATA = pathlib.Path(__file__).resolve().parents[1] / "data"
RESONANCE_MARGIN = 2e-2
TARGET = 2e-9          # stored values: extrapolation error estimate below TARGET * max(1, |A|) ...
MAX_REFINE = 2         # ... or two doublings of every level

# (name, gap_chord, stagger_deg); gap_chord None is the isolated airfoil
GEOMETRIES = {
    "G1": (0.75, 30.0), "G2": (1.3, -50.0), "G3": (0.6, 60.0), "G4": (2.0, 10.0), "G5": (1.0, -15.0),
    "thesis": (1.0, 45.0),
}

# (geometry, mach, k, beta_deg, axis)
INCOMPRESSIBLE = [
    ("G1", 0.0, 0.05, 110.0, 0.0), ("G1", 0.0, 0.7, -70.0, 0.37), ("G1", 0.0, 3.0, 180.0, 0.5),
    ("G2", 0.0, 0.2, 25.0, 0.6), ("G2", 0.0, 1.5, -150.0, 0.25), ("G2", 0.0, 0.7, 0.0, 0.0),
    ("G3", 0.0, 0.05, -37.5, 0.37), ("G3", 0.0, 1.5, 80.0, 0.0), ("G3", 0.0, 0.2, 180.0, 0.5),
    ("G4", 0.0, 3.0, -110.0, 0.4), ("G4", 0.0, 0.7, 60.0, 0.0),
    ("G5", 0.0, 0.2, -25.0, 0.3), ("G5", 0.0, 1.5, 145.0, 0.6), ("G5", 0.0, 0.05, 0.0, 0.5),
]
COMPRESSIBLE = [
    ("G1", 0.3, 0.05, 110.0, 0.0), ("G1", 0.55, 0.7, -70.0, 0.37), ("G1", 0.8, 0.2, 25.0, 0.5),
    ("G1", 0.3, 1.5, -150.0, 0.25), ("G1", 0.55, 3.0, 180.0, 0.0),
    ("G2", 0.3, 0.7, 0.0, 0.0), ("G2", 0.55, 0.2, 140.0, 0.6), ("G2", 0.8, 1.5, -40.0, 0.37),
    ("G2", 0.55, 0.05, -110.0, 0.5), ("G2", 0.3, 3.0, 60.0, 0.3),
    ("G3", 0.3, 0.2, -37.5, 0.37), ("G3", 0.55, 1.5, 80.0, 0.0), ("G3", 0.8, 0.7, 180.0, 0.5),
    ("G3", 0.55, 0.05, 10.0, 0.25),
    ("G4", 0.3, 3.0, -110.0, 0.4), ("G4", 0.8, 0.05, 60.0, 0.0), ("G4", 0.55, 0.7, -160.0, 0.6),
    ("G4", 0.8, 1.35, 0.0, 0.37),
    ("G5", 0.3, 0.7, 145.0, 0.6), ("G5", 0.55, 1.5, -25.0, 0.3), ("G5", 0.8, 0.2, 100.0, 0.0),
    ("G5", 0.8, 3.0, -75.0, 0.5),
    # the thesis's rotor at M = 0.5 near its flutter frequency, between the resonances of 40 and 80 deg
    ("thesis", 0.5, 0.39, 40.0, 0.5), ("thesis", 0.5, 0.39, -40.0, 0.5), ("thesis", 0.5, 0.39, 160.0, 0.5),
]
ISOLATED = [(0.3, 0.2, 0.0), (0.55, 0.7, 0.37), (0.8, 1.5, 0.5), (0.5, 3.0, 0.25), (0.7, 0.05, 0.0),
            (0.55, 1.0, 0.0)]
THESIS_K = (0.0, 0.1, 0.25, 0.5, 1.0)
THESIS_BETA = (0.0, 36.0, 72.0, 108.0, 144.0, 180.0, -36.0, -72.0, -108.0, -144.0)


def resonances(gap_chord, stagger_deg, mach, beta, k_max):
    """Cut-off frequencies of DESIGN.md: k = (sigma / 2 M s)(-M sin xi +- sqrt(1 - M^2 cos^2 xi)) > 0."""
    if mach == 0.0:
        return []
    xi = math.radians(stagger_deg)
    root = math.sqrt(1.0 - mach ** 2 * math.cos(xi) ** 2)
    out = []
    for m in range(-400, 401):
        sigma = beta + 2 * math.pi * m
        for sign in (1.0, -1.0):
            kr = sigma / (2 * mach * gap_chord) * (-mach * math.sin(xi) + sign * root)
            if 0.0 < kr <= k_max:
                out.append(kr)
    return sorted(out)


def _pack(z):
    z = np.asarray(z)
    return np.stack([z.real, z.imag], axis=-1).tolist()


def _solve(solver, k, beta, axis):
    """Solve at the (R20) levels, then with every level doubled until the estimate is below TARGET
    (relative to max(1, |A|)) or MAX_REFINE doublings; the change in the last doubling is returned."""
    t0 = time.perf_counter()
    base = solver.solve(k, beta, axis)
    seconds = time.perf_counter() - t0
    coarse, fine = base, None
    for i in range(1, MAX_REFINE + 1):
        fine = solver.solve(k, beta, axis, levels=tuple(2 ** i * n for n in base.levels))
        scale = max(1.0, float(np.max(np.abs(fine.coefficients))))
        if fine.error < TARGET * scale:
            break
        coarse = fine
    change = float(max(np.max(np.abs(fine.coefficients - coarse.coefficients)),
                       np.max(np.abs(fine.gust - coarse.gust))))
    return fine, base, change, seconds


def _cut_on(solver, k, beta):
    """Acoustic modes m (phase beta + 2 pi m per blade) that propagate at (k, beta)."""
    green = solver.row_green(k, beta)
    m_linton = np.rint((green.beta_m * green.d - green.theta) / (2 * math.pi)).astype(int)
    return sorted(int(-m) for m, g in zip(m_linton, green.gamma_m) if g.imag != 0.0)


def point_record(name, geometry, mach, k, beta_deg, axis):
    beta = math.radians(beta_deg)
    if geometry is None:
        solver = IsolatedReference(mach)
        cut_on, distance = [], None
    else:
        solver = CascadeReference(*geometry, mach)
        cut_on = _cut_on(solver, k, beta)
        res = resonances(*geometry, mach, beta, 10 * k + 10)
        distance = min((abs(k - r) / r for r in res), default=None)
        if distance is not None and distance < RESONANCE_MARGIN:
            raise ValueError(f"{name}: k = {k} is {distance:.1e} (relative) from an acoustic resonance")
    fine, base, change, seconds = _solve(solver, k, beta, axis)
    return {
        "name": name, "gap_chord": None if geometry is None else geometry[0],
        "stagger_deg": None if geometry is None else geometry[1],
        "mach": mach, "k": k, "beta_deg": beta_deg, "axis": axis,
        "A": _pack(fine.coefficients), "G": _pack(fine.gust),
        "error_estimate": fine.error, "self_convergence": change, "levels": list(fine.levels),
        "cut_on_modes": cut_on, "resonance_distance": distance, "seconds_default_resolution": seconds,
    }


def main():
    header = {
        "generator": "python -m tests.reference.generate (tests/reference/generate.py)",
        "method": "doublet lattice (1/4-3/4 rule) + Richardson (R11); own kernel (R5)-(R8), "
                  "row by Ewald (R13)-(R17), upstream modal tail (R19)",
        "resolution": "levels of (R20) doubled; self_convergence = max change from the (R20) levels",
        "numpy": np.__version__, "python": platform.python_version(),
    }
    points = []
    for group, rows in (("incompressible", INCOMPRESSIBLE), ("compressible", COMPRESSIBLE)):
        for i, (geo, mach, k, beta_deg, axis) in enumerate(rows):
            rec = point_record(f"{group}-{i}", GEOMETRIES[geo], mach, k, beta_deg, axis)
            rec["geometry"] = geo
            points.append(rec)
            print(f"{rec['name']:18s} {geo:6s} M={mach:4.2f} k={k:4.2f} beta={beta_deg:7.1f} "
                  f"err={rec['error_estimate']:.1e} conv={rec['self_convergence']:.1e} "
                  f"cut_on={rec['cut_on_modes']} t={rec['seconds_default_resolution']:.2f}s")
    for i, (mach, k, axis) in enumerate(ISOLATED):
        rec = point_record(f"isolated-{i}", None, mach, k, 0.0, axis)
        rec["geometry"] = "isolated"
        points.append(rec)
        print(f"{rec['name']:18s} M={mach:4.2f} k={k:4.2f} err={rec['error_estimate']:.1e} "
              f"conv={rec['self_convergence']:.1e}")
    summary = {
        "max_error_estimate": max(p["error_estimate"] for p in points),
        "max_self_convergence": max(p["self_convergence"] for p in points),
        "max_seconds_default_resolution": max(p["seconds_default_resolution"] for p in points),
    }
    (DATA / "reference_points.json").write_text(json.dumps({**header, **summary, "points": points}, indent=1))

    thesis = []
    for stagger in (0.0, 45.0):
        solver = CascadeReference(1.0, stagger, 0.0)
        for beta_deg in THESIS_BETA:
            for k in THESIS_K:
                if k == 0.0 and beta_deg == 0.0:
                    continue
                fine, base, change, _ = _solve(solver, k, math.radians(beta_deg), 0.0)
                thesis.append({"stagger_deg": stagger, "beta_deg": beta_deg, "k": k, "A": _pack(fine.coefficients),
                               "G": _pack(fine.gust), "error_estimate": fine.error, "self_convergence": change})
    summary = {"max_error_estimate": max(p["error_estimate"] for p in thesis),
               "max_self_convergence": max(p["self_convergence"] for p in thesis)}
    (DATA / "reference_thesis.json").write_text(json.dumps(
        {**header, "geometry": "s/c = 1, leading edge (eta = 0), M = 0", **summary, "points": thesis}, indent=1))
    print("thesis points:", len(thesis), summary)


if __name__ == "__main__":
    main()
