"""Work estimates of ``rotor-ss`` jobs: refuse, before any work, a job beyond sane limits.

A blade row of N blades with ``n_dof`` degrees of freedom per blade and L lag states per coordinate is a
StateSpace model of n = N n_dof (2 + L) states (thesis (3-26)); its eigenvalues cost about n^3
operations, a frequency response point about n^3 / 3, a time step about n^2. The estimates below turn
these counts into seconds (calibrated on this toolkit's default jobs: the thesis's nine-blade rotor, 45
states, flutter search about 0.1 s, the transient fit about 0.5 s per interblade phase angle) and bytes
(the arrays the job holds). They are coarse (a factor of a few), which is all a limit needs.

* Beyond ``SOFT_SECONDS`` or ``SOFT_BYTES`` a job is refused unless ``--force`` is given.
* Beyond ``hard_bytes()`` (half the machine's memory) it is refused even with ``--force``: it cannot run.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass

__all__ = ["Work", "estimate", "check", "SOFT_SECONDS", "SOFT_BYTES", "hard_bytes"]

SOFT_SECONDS = 120.0
SOFT_BYTES = 2e9
EIG_SECONDS_PER_N3 = 1.5e-8        # one eigenvalue problem of n states (measured: 45 states, ~1.4 ms)
SOLVE_SECONDS_PER_N3 = 2e-9        # one frequency point of the forced response
STEP_SECONDS = 2e-5                # one time step of the impulse response (python-control's loop)
FIT_SECONDS_PER_ANGLE = 0.5        # the transient fit at one interblade phase angle (Whitehead)
COEFF_SECONDS = 2e-3               # one Whitehead coefficient evaluation (k, beta) at k <= 1
FLUTTER_EIGS = 200                 # eigenvalue problems of one flutter search (scan and refinement)


class WorkError(ValueError):
    """A job refused before it starts (the command prints one line and exits with status 2)."""


@dataclass(frozen=True)
class Work:
    """Estimated cost of a job: ``seconds``, ``bytes`` and what drives them (for the message)."""

    seconds: float
    bytes: float
    what: str


def hard_bytes():
    """Half the physical memory of this machine (8 GB if it cannot be read)."""
    try:
        return 0.5 * os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    except (ValueError, OSError, AttributeError):
        return 8e9


def _states(case):
    n_dof = 1 if case["rotor.mass_ratio"] is None else 2
    lags = case["fit.lags"] if case["fit.method"] == "least-squares" else 1
    return case["rotor.blades"] * n_dof * (2 + lags)


def _fit_seconds(case):
    if case["aero.model"] == "theodorsen":
        return FIT_SECONDS_PER_ANGLE                      # one angle: the isolated airfoil has no coupling
    return FIT_SECONDS_PER_ANGLE * (case["rotor.blades"] // 2 + 1)


def estimate(command, case, args):
    """The :class:`Work` of ``rotor-ss COMMAND`` with this case and these options (None: nothing to judge)."""
    if case is None:
        return None
    n = _states(case)
    N = case["rotor.blades"]
    eig = EIG_SECONDS_PER_N3 * n ** 3
    model_bytes = 16.0 * n * n * 20                       # a few complex n x n matrices and their copies
    what = f"N = {N} blades, {n} states"
    if command == "coefficients":
        k = getattr(args, "k", None) or [0.0]
        evaluations = 2 * len(k) * (N // 2 + 1)
        return Work(COEFF_SECONDS * evaluations, 16.0 * 4 * evaluations * 4,
                    f"{len(k)} reduced frequencies x {N // 2 + 1} interblade phase angles x 2 waves")
    if command == "fit":
        return Work(_fit_seconds(case), model_bytes, what)
    if command == "flutter":
        rotors = 1 if case["mistuning.pattern"] == "none" else 2        # the tuned reference of the figure
        eigs = FLUTTER_EIGS + (241 * rotors if getattr(args, "figure", None) else 0)
        extra = 2 * FLUTTER_EIGS * eig if getattr(args, "exact", False) else 0.0
        return Work(_fit_seconds(case) + eigs * eig + extra, model_bytes, what)
    if command == "demo":
        eigs = 6 * FLUTTER_EIGS + (0 if getattr(args, "no_figures", False) else 11 * FLUTTER_EIGS + 3 * 261)
        return Work(_fit_seconds(case) + eigs * eig, model_bytes, what)
    if command == "forced":
        points = case["forced.points"]
        rotors = 1 if case["mistuning.pattern"] == "none" else 2
        outputs = N * (3 if case["rotor.mass_ratio"] is None else 6)
        seconds = _fit_seconds(case) + rotors * (points * SOLVE_SECONDS_PER_N3 * n ** 3 + FLUTTER_EIGS * eig / 20)
        if case["forced.forcing"] == "gust":             # the exact gust loads at every frequency
            seconds += rotors * points * COEFF_SECONDS * (1 if case["aero.model"] == "theodorsen" else 10)
        nbytes = model_bytes + rotors * points * (16.0 * outputs * 2 * 4 + 8.0 * n * 4)
        return Work(seconds, nbytes, f"{what}, --points {points}")
    if command == "impulse":
        points = case["impulse.points"]
        seconds = _fit_seconds(case) + points * (STEP_SECONDS + 1e-9 * n * n) + eig
        nbytes = model_bytes + points * 8.0 * (n + 3 * N) * 3
        return Work(seconds, nbytes, f"{what}, --points {points}")
    return None


def _size(nbytes):
    for unit, scale in (("TB", 1e12), ("GB", 1e9), ("MB", 1e6)):
        if nbytes >= scale:
            return f"{nbytes / scale:.3g} {unit}"
    return f"{nbytes / 1e3:.3g} kB"


def _time(seconds):
    if seconds >= 86400 * 365:
        return f"{seconds / (86400 * 365):.2g} years"
    if seconds >= 3600:
        return f"{seconds / 3600:.2g} h"
    if seconds >= 60:
        return f"{seconds / 60:.2g} min"
    return f"{seconds:.2g} s"


def check(work, force=False):
    """Raise :class:`WorkError` for a job beyond the limits (the soft ones unless ``force``)."""
    if work is None:
        return
    if not (math.isfinite(work.seconds) and math.isfinite(work.bytes)):
        raise WorkError(f"the job ({work.what}) is too large to estimate")
    cost = f"about {_time(work.seconds)} and {_size(work.bytes)} of memory ({work.what})"
    if work.bytes > hard_bytes():
        raise WorkError(f"the job needs {cost}, more than this machine can hold ({_size(hard_bytes())}); "
                        "make it smaller (fewer blades, points or frequencies)")
    if not force and (work.seconds > SOFT_SECONDS or work.bytes > SOFT_BYTES):
        raise WorkError(f"the job needs {cost}, beyond the limits of {_time(SOFT_SECONDS)} and "
                        f"{_size(SOFT_BYTES)}; make it smaller, or pass --force to run it anyway")
