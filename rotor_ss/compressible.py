"""Flutter of a compressible blade row at a constant Mach number and along an operating line.

A rotor's relative Mach number is M = U / a and its reduced velocity u_bar = U / (omega_0 b), so at a
given speed of sound and blade frequency the two move together (docs/theory.md (C24)):

    M = u_bar * (omega_0 b / a) = u_bar * frequency_mach.

The flutter speed at constant Mach number, u_f(M), is what a cascade table gives; the rotor flutters
where its operating line first enters the unstable region of the (u_bar, M) plane (the matched
point). Two routes, which must agree (``tests/test_operating_line.py``):

* **frequency domain** (exact coefficients, no fit): at each Mach number the harmonic blade
  equations are solved by the k method (:func:`rotor_ss.frequency_domain_flutter`), which gives
  every neutral point u_c(M) and whether the branch turns unstable there. A point (u, M(u)) of the
  line is unstable when some branch's last neutral point below u is an onset (C25). The line is
  scanned, the first unstable scan point bracketed, and the crossing u = u_c(M(u)) of the onset
  curve responsible solved with ``brentq`` (bisection on stability if that curve is born inside the
  bracket).
* **state space** (a fit per Mach number): at each point of the line the row is fitted on a
  resonance-free window around the critical reduced frequency (:func:`rotor_ss.fit_near`), the
  StateSpace model built, and the growth rate max Re p of its structural poles followed along the
  line; its zero is the matched point (C26).

:func:`mach_flutter` is the constant-Mach problem by either route; :func:`mach_sweep` the flutter
speed against Mach number of several rotors (the thesis's tuned, one-blade and alternately mistuned
rotors, docs/theory.md section 7, "Through the chain"); :func:`damping_against_phase` the aerodynamic
damping of every traveling wave at several Mach numbers with the acoustic resonances marked.
"""

from __future__ import annotations

import dataclasses
import math
import warnings
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import brentq

from ._validate import axis_of, check_rotor, choice, integer, positive_scalar, real_array, tolerance
from ._warnings import AcousticResonanceWarning, FitRangeWarning
from .aero.possio import check_mach
from .flutter import FlutterResult, aerodynamic_damping, find_flutter, frequency_domain_flutter
from .model import cascade_matrices
from .multiblade import fold_beta, traveling_wave_angles
from .resonance import (AcousticResonance, fit_near, nearest_resonance, resonance_refined_grid,
                        resonance_window, resonant_phase_angles)

__all__ = ["aero_at_mach", "MachFlutterResult", "unstable_ranges", "mach_flutter", "operating_line_flutter",
           "MachSweep", "mach_sweep", "PhaseDamping", "damping_against_phase"]

#: Largest Mach number an operating line is followed to by default.
MACH_MAX = 0.95


def _not_bool(name, value):
    """Refuse True/False where a number is meant (numpy would read them as 1 and 0)."""
    if isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} must be a real number, not a bool; got {value!r}")
    return value


def aero_at_mach(aero, mach):
    """The aerodynamic model of the same row at another Mach number.

    Parameters
    ----------
    aero : SubsonicCascade, WhiteheadCascade, IsolatedAirfoil or callable
        A cascade gives ``SubsonicCascade(gap_chord, stagger_deg, mach)`` (Whitehead's is its
        M = 0); the isolated airfoil ``IsolatedAirfoil(mach=mach)`` (Possio; Theodorsen at 0); a
        callable ``aero(mach)`` returning a model is called.
    mach : float
        0 <= mach < 1.
    """
    from .aero.subsonic import SubsonicCascade
    from .aero.theodorsen import IsolatedAirfoil
    from .aero.whitehead import WhiteheadCascade
    mach = check_mach(mach)
    if isinstance(aero, (SubsonicCascade, WhiteheadCascade)):
        return SubsonicCascade(aero.gap_chord, aero.stagger_deg, mach)
    if isinstance(aero, IsolatedAirfoil):
        return IsolatedAirfoil(mach=mach)
    if isinstance(aero, type) or (callable(aero) and not callable(getattr(aero, "coefficients", None))):
        model = aero(mach)
        if not callable(getattr(model, "coefficients", None)):
            raise TypeError(f"aero(mach) must return an aerodynamic model with coefficients(k, beta, axis); "
                            f"aero({mach:g}) returned {model!r}")
        return model
    raise TypeError(f"aero must be a SubsonicCascade, WhiteheadCascade or IsolatedAirfoil (their Mach number is "
                    f"changed) or a callable mach -> model; got {aero!r}")


@dataclass(frozen=True, eq=False)
class MachFlutterResult(FlutterResult):
    """A :class:`~rotor_ss.FlutterResult` of a compressible row, with its Mach number.

    Extra attributes
    ----------------
    mach : float
        Mach number at the flutter point (the line's M = u_bar * frequency_mach, or the constant one).
    frequency_mach : float or None
        omega_0 b / a of the operating line; None at constant Mach number.
    resonance : AcousticResonance or None
        The acoustic resonance of the flutter mode's traveling wave nearest its reduced frequency.
    resonance_side : {"below", "above", None}
        Whether the flutter frequency is below (the resonant mode still cut off) or above it.
    fit : TransientAero or None
        State-space route: the fit the flutter point was found with (``fit.k_range`` its window).
    fit_error : float or None
        That fit's largest error over its window (all fitted phase angles, all four types).
    limit : {None, "mach", "u_bar"}
        Why a search without flutter stopped: the line reached ``mach_max`` (M -> 1; supersonic
        rows are not covered) or the end of ``u_bar_range``.
    line : tuple of dict
        The scan of the operating line: u_bar, mach, unstable (bool) at each scan point.
    notes : tuple of str
        Anything the user must know about this result (resonances, limits).
    """

    mach: float = float("nan")
    frequency_mach: float | None = None
    resonance: AcousticResonance | None = None
    resonance_side: str | None = None
    fit: object = None
    fit_error: float | None = None
    limit: str | None = None
    line: tuple = ()
    notes: tuple = ()

    @property
    def persistent_u_bar(self):
        """Start of the unstable range that lasts to the end of the search: the speed above which the rotor
        stays unstable (nan if none). Below it only bubbles (:attr:`bubbles`) can be unstable."""
        spans = self.unstable_ranges
        return spans[-1][0] if spans and np.isinf(spans[-1][1]) else float("nan")

    @property
    def bubbles(self):
        """The finite unstable ranges (u_on, u_off): narrow instabilities that restabilize (next to
        acoustic resonances; a structural damping ratio of a few 1e-4 removes them, docs/theory.md
        section 7, "Through the chain")."""
        return [r for r in self.unstable_ranges if np.isfinite(r[1])]

    @property
    def unstable_ranges(self):
        """Reduced-velocity intervals (u_on, u_off) where some branch is unstable, from the neutral
        points of the frequency-domain route (u_off = inf: unstable to the end of the search). A
        finite interval below the last onset is a bubble: a narrow instability that restabilizes
        (in compressible rows, next to acoustic resonances)."""
        return unstable_ranges(self.neutral_points)

    def as_dict(self):
        """:meth:`FlutterResult.as_dict` plus mach, frequency_mach, the nearest resonance and its side,
        fit_error, limit, notes and the unstable ranges."""
        out = super().as_dict()
        out.update({"mach": None if math.isnan(self.mach) else float(self.mach),
                    "frequency_mach": self.frequency_mach,
                    "resonance": None if self.resonance is None else self.resonance.as_dict(),
                    "resonance_side": self.resonance_side,
                    "fit_error": self.fit_error, "limit": self.limit, "notes": list(self.notes),
                    "unstable_ranges": [[a, None if np.isinf(b) else b] for a, b in self.unstable_ranges],
                    "persistent_u_bar": None if math.isnan(self.persistent_u_bar) else self.persistent_u_bar})
        return out

    def __repr__(self):
        base = super().__repr__()[:-1]
        res = "" if self.resonance is None else f", {self.resonance_side} resonance k = {self.resonance.k:.6g}"
        return f"{base}, mach={self.mach:.6g}{res})" if self.found else f"{base}, limit={self.limit!r})"


def unstable_ranges(neutral_points):
    """Union of the reduced-velocity intervals in which a branch is unstable, from neutral points.

    Each branch is unstable from an onset to its next restabilization (or to the end); a branch
    whose first neutral point restabilizes was unstable from the start (u = 0).

    Parameters
    ----------
    neutral_points : list of dict
        ``u_bar``, ``onset``, ``branch`` (as :attr:`FlutterResult.neutral_points`).

    Returns
    -------
    list of (float, float)
        Sorted, disjoint; inf for an open end.
    """
    spans = []
    for pts in _branches(neutral_points):
        start = 0.0 if not pts[0]["onset"] else None
        for p in pts:
            if p["onset"] and start is None:
                start = p["u_bar"]
            elif not p["onset"] and start is not None:
                spans.append((start, p["u_bar"]))
                start = None
        if start is not None:
            spans.append((start, np.inf))
    spans.sort()
    merged = []
    for a, b in spans:
        if merged and a <= merged[-1][1]:
            merged[-1] = (merged[-1][0], max(merged[-1][1], b))
        else:
            merged.append((a, b))
    return [(float(a), float(b)) for a, b in merged]


def _branches(neutral_points):
    """The neutral points of each branch, in order of u_bar (branches in order of first appearance)."""
    by_branch = {}
    for p in neutral_points:
        by_branch.setdefault(p["branch"], []).append(p)
    return [sorted(pts, key=lambda p: p["u_bar"]) for pts in by_branch.values()]


def _promote(res, mach, aero, frequency_mach=None, **extra):
    """MachFlutterResult from a FlutterResult, with the nearest resonance of the flutter wave."""
    fields = {f.name: getattr(res, f.name) for f in dataclasses.fields(FlutterResult)}
    resonance = side = None
    notes = list(extra.pop("notes", ()))
    if res.found and res.k > 0 and res.interblade_phase is not None:
        resonance, side = nearest_resonance(aero, res.k, res.interblade_phase)
        if resonance is not None:
            notes.append(f"flutter at k = {res.k:.6g} lies {side} the acoustic resonance {resonance.describe()} "
                         f"(relative distance {abs(res.k / resonance.k - 1):.3g})")
    if not res.unstable_at_start:
        notes.extend(_unpaired_restabilizations(res.neutral_points))
    return MachFlutterResult(**fields, mach=float(mach), frequency_mach=frequency_mach, resonance=resonance,
                             resonance_side=side, notes=tuple(notes), **extra)


def _unpaired_restabilizations(neutral_points):
    """Notes for branches whose first neutral point restabilizes although the scan started stable: the k
    method found no onset before it (u(k) can fold next to a cusp). unstable_ranges then counts the branch
    unstable from u_bar = 0, the conservative reading; the notes say where to look."""
    notes = []
    for pts in _branches(neutral_points):
        first = pts[0]
        if not first["onset"]:
            notes.append(f"a branch restabilizes at u_bar = {first['u_bar']:.6g} (k = {first['k']:.6g}) with no onset "
                         f"found below it although the scan starts stable (an onset the k method missed at an "
                         f"acoustic cusp?); unstable_ranges counts it unstable from u_bar = 0: check the range with a "
                         f"finer k grid there")
    return notes


def _fit_angles(rotor):
    return fold_beta(traveling_wave_angles(rotor.n_blades))


# ------------------------------------------------------------------ constant Mach number
def mach_flutter(rotor, aero, mach=None, method="frequency-domain", u_bar_range=(0.0, np.inf),
                 k_range=None, n_k=None, k_guess=None, lags=3, ratio=1.3, margin=0.25, n_k_fit=21,
                 seed=None, k=None):
    """Flutter of a rotor at a constant Mach number, from exact coefficients or from a StateSpace fit.

    Parameters
    ----------
    rotor : Rotor
        Its ``elastic_axis`` is the axis the coefficients are evaluated about.
    aero : model
        The row (see :func:`aero_at_mach`); ``mach`` sets its Mach number (default: the model's own).
    mach : float, optional
    method : {"frequency-domain", "state-space"}
        "frequency-domain": :func:`rotor_ss.frequency_domain_flutter` with the exact coefficients.
        "state-space": a least-squares fit on the resonance-free window around ``k_guess``
        (:func:`rotor_ss.fit_near`; default: the frequency-domain flutter frequency, i.e. where to
        look), then :func:`rotor_ss.find_flutter` over the reduced velocities whose frequencies the
        window covers; re-centred until the flutter frequency lies in the window (docs/theory.md
        (C23)). The fit's error over the window is ``result.fit_error``.
    u_bar_range, k_range, n_k
        Frequency-domain search (as :func:`rotor_ss.frequency_domain_flutter`): its k grid is ``n_k``
        log-spaced points over ``k_range`` closing in on every acoustic resonance of the rotor's waves
        (:func:`rotor_ss.resonance_refined_grid`), where narrow bands of negative damping live; default
        (0.02, 2.0) and 120.
    k : array_like, optional
        The frequency-domain search's grid itself, increasing reduced frequencies > 0, used as given
        (the ``k`` of :func:`rotor_ss.frequency_domain_flutter` and :func:`rotor_ss.flutter_map`);
        instead of ``k_range`` and ``n_k``, so giving both is a TypeError. A grid that does not close in
        on the resonances can step over a narrow bubble.
    k_guess : float, optional
        State space: the reduced frequency to fit around (default: that of the lowest onset of the
        frequency-domain route that lies at least ``margin`` from every acoustic resonance; lower
        onsets, narrow bubbles next to a cusp that no lag fit follows, are named in ``notes``).
    seed : MachFlutterResult, optional
        State space: the frequency-domain result of the same rotor and Mach number, if already at hand.
    lags, ratio, margin, n_k_fit
        State space: lags per coordinate, window half-width ratio, relative margin kept from each
        acoustic resonance, fitted grid points.

    Returns
    -------
    MachFlutterResult
    """
    check_rotor(rotor)
    method = choice("method", method, ("frequency-domain", "state-space"))
    if mach is None:
        mach = getattr(aero, "mach", 0.0)
    model = aero_at_mach(aero, mach)
    mach = check_mach(mach)
    if seed is not None and not (isinstance(seed, FlutterResult) and seed.method == "frequency-domain"):
        raise TypeError(f"seed must be a frequency-domain FlutterResult of the same rotor and Mach number (from "
                        f"mach_flutter(..., method='frequency-domain')); got {type(seed).__name__}")
    if k is not None and (k_range is not None or n_k is not None):
        raise TypeError("mach_flutter: give the k grid either as k or as k_range and n_k, not both; got "
                        f"k and k_range={k_range!r}, n_k={n_k!r}")
    if method == "frequency-domain" or k_guess is None:
        grid = (_grid(rotor, model, (0.02, 2.0) if k_range is None else k_range, 120 if n_k is None else n_k)
                if k is None else k)                                       # frequency_domain_flutter checks k
        exact = seed if seed is not None else frequency_domain_flutter(rotor, model, u_bar_range=u_bar_range,
                                                                       k=grid)
        if method == "frequency-domain":
            return _promote(exact, mach, model)
        if not exact.found:
            return _promote(exact, mach, model, notes=("the frequency-domain route finds no flutter to fit "
                                                       "around; give k_guess",))
        # the lowest onset a lag fit can represent: one within `margin` of a resonance (a bubble next to a
        # cusp) cannot be, and is named
        skipped = []
        beta = _fit_angles(rotor)
        for p in (p for p in exact.neutral_points if p["onset"]):
            try:
                resonance_window(model, beta, p["k"], ratio=ratio, margin=margin)
            except ValueError:
                skipped.append(p)
                continue
            k_guess = p["k"]
            break
        else:
            return _promote(exact, mach, model, notes=("every flutter onset of the frequency-domain route lies "
                                                       f"within a relative {margin:g} of an acoustic resonance, "
                                                       "where no lag fit is accurate",))
        notes = tuple(f"the frequency-domain route has an onset at u_bar = {p['u_bar']:.6g} (k = {p['k']:.6g}) "
                      f"within {margin:g} of an acoustic resonance, which no lag fit can follow; the state-space "
                      "route looks above it" for p in skipped)
        res = _state_space_at(rotor, model, mach, k_guess, lags, ratio, margin, n_k_fit, u_bar_range)
        return dataclasses.replace(res, notes=notes + res.notes)
    k_guess = positive_scalar("k_guess", k_guess, allowed="finite and > 0 (reduced frequency to fit around)")
    return _state_space_at(rotor, model, mach, k_guess, lags, ratio, margin, n_k_fit, u_bar_range)


def _grid(rotor, model, k_range, n_k):
    """The frequency-domain route's k grid: log-spaced over k_range, refined onto every resonance."""
    kr = real_array("k_range", k_range, minimum=0.0, strict=True, ndim=1, allowed="(k_min, k_max), k > 0")
    if kr.size != 2 or not kr[1] > kr[0]:
        raise ValueError(f"k_range must be (k_min, k_max) with k_max > k_min > 0; got {k_range!r}")
    return resonance_refined_grid(model, traveling_wave_angles(rotor.n_blades), (float(kr[0]), float(kr[1])),
                                  integer("n_k", n_k, minimum=4))


def _state_space_at(rotor, model, mach, k_c, lags, ratio, margin, n_k_fit, u_bar_range, g_init=None):
    """State-space flutter near k_c at one Mach number: windowed fit, find_flutter in the window's speeds."""
    beta = _fit_angles(rotor)
    g_lo, g_hi = _lowest_frequency(rotor), _highest_frequency(rotor)
    lo_u, hi_u = float(u_bar_range[0]), float(u_bar_range[1])
    res = None
    for _ in range(4):
        fit = fit_near(model, beta, k_c, axis=axis_of(rotor, model), lags=lags, ratio=ratio, margin=margin,
                       n_k=n_k_fit, **({} if g_init is None else {"g_init": g_init}))
        k_lo, k_hi = fit.k_range
        # the speeds whose frequencies (about gamma / u_bar, within the aerodynamic shift) the window holds
        u_a = max(lo_u, 0.9 * g_lo / k_hi)
        u_b = min(hi_u, 1.1 * g_hi / k_lo) if k_lo > 0 else hi_u
        if not np.isfinite(u_b):
            u_b = 20.0 * u_a
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", FitRangeWarning)
            res = find_flutter(rotor, fit, (u_a, u_b), n_scan=41, warn=False)
        if not res.found or k_lo * 1.02 <= res.k <= k_hi / 1.02:
            break
        k_c = res.k                       # the flutter frequency left the window: fit around it
    notes = ()
    if res.found and not k_lo <= res.k <= k_hi:
        notes = (f"the state-space flutter frequency k = {res.k:.6g} lies outside the fitted window "
                 f"[{k_lo:.6g}, {k_hi:.6g}]",)
    return _promote(res, mach, model, fit=fit, fit_error=fit.max_error, notes=notes)


# ------------------------------------------------------------------ operating line
def _line_state_exact(rotor, model, u, k_range, n_k):
    """Stability of the point u of the line from the neutral points of the constant-M k method (C25).

    Returns (unstable, onsets, all_onsets, result): the onset points (dicts) of the branches unstable
    at u, every onset point at this Mach number (to follow an onset curve from either side of the
    line), and the frequency-domain result.
    """
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)     # "unstable at the lowest speed": the flag is used
        res = frequency_domain_flutter(rotor, model, u_bar_range=(0.0, np.inf), k=_grid(rotor, model, k_range, n_k))
    every = [p for p in res.neutral_points if p["onset"]]
    branches = _branches(res.neutral_points)
    onsets = []
    for pts in branches:
        below = [p for p in pts if p["u_bar"] <= u]
        if below:
            if below[-1]["onset"]:
                onsets.append(below[-1])
        elif not pts[0]["onset"]:                  # the branch restabilizes later: unstable from the start
            onsets.append({"u_bar": 0.0, "k": np.inf, "frequency": np.nan, "onset": True, "branch": pts[0]["branch"]})
    if res.unstable_at_start and not any(not pts[0]["onset"] for pts in branches):
        # a branch unstable at the lowest speed of the scan that never restabilizes in it: unstable here too
        onsets.append({"u_bar": 0.0, "k": np.inf, "frequency": np.nan, "onset": True, "branch": -1})
    return bool(onsets), onsets, every, res


def operating_line_flutter(rotor, aero, frequency_mach, method="frequency-domain",
                           u_bar_range=(0.05, 20.0), mach_max=MACH_MAX, n_scan=8, xtol=1e-6,
                           k_range=(0.02, 2.0), n_k=100, lags=3, ratio=1.3, margin=0.25, n_k_fit=21):
    """The matched-point flutter of a rotor whose Mach number follows its speed, M = u_bar * frequency_mach.

    Parameters
    ----------
    rotor : Rotor
        Its ``elastic_axis`` is the axis the coefficients are evaluated about.
    aero : model
        The row at any Mach number (see :func:`aero_at_mach`).
    frequency_mach : float
        omega_0 b / a > 0: the Mach number per unit reduced velocity (docs/theory.md (C24)).
    method : {"frequency-domain", "state-space"}
        Exact coefficients (C25) or a fit per Mach number (C26); see the module docstring.
    u_bar_range : (float, float)
        Reduced velocities searched; the line is followed up to min(u_max, mach_max / frequency_mach).
    mach_max : float
        Largest Mach number followed (< 1: supersonic rows are not covered).
    n_scan : int
        Scan points along the line before the crossing is refined (an instability entered and left
        between two of them is missed).
    xtol : float
        Tolerance on u_bar of the crossing.
    k_range, n_k
        Frequency-domain route: the k method's range and grid at each Mach number (refined onto every
        resonance, as :func:`mach_flutter`). There is no fixed ``k`` grid here, unlike
        :func:`mach_flutter`: the resonances move with the Mach number along the line, so the grid is
        made anew at every point.
    lags, ratio, margin, n_k_fit
        State-space route: the windowed fit at each point (:func:`rotor_ss.fit_near`).

    Returns
    -------
    MachFlutterResult
        ``kind`` "flutter" at the lowest crossing (the first on the line), with ``mach`` =
        u_bar * frequency_mach there; "stable" when the line stays stable, ``limit`` saying whether
        it stopped at ``mach_max`` or at the end of ``u_bar_range``; "unstable" when it is unstable
        at its first point. ``line`` holds the scan.
    """
    check_rotor(rotor)
    fm = positive_scalar("frequency_mach", _not_bool("frequency_mach", frequency_mach),
                         allowed="finite and > 0 (omega_0 b / a, the Mach number per unit reduced velocity)")
    method = choice("method", method, ("frequency-domain", "state-space"))
    rng = real_array("u_bar_range", u_bar_range, minimum=0.0, strict=True, ndim=1,
                     allowed="(u_min, u_max), finite reduced velocities > 0")
    if rng.size != 2 or not rng[1] > rng[0]:
        raise ValueError(f"u_bar_range must be (u_min, u_max) with u_max > u_min > 0; got {u_bar_range!r}")
    mach_max = float(real_array("mach_max", mach_max, ndim=0, minimum=0.0, strict=True, maximum=0.999,
                                allowed="a Mach number in (0, 0.999] (supersonic rows are not covered)"))
    n_scan = integer("n_scan", n_scan, minimum=2, maximum=200)
    xtol = tolerance("xtol", xtol)
    u_lo = float(rng[0])
    u_sonic = mach_max / fm
    u_hi = min(float(rng[1]), u_sonic)
    limit = "mach" if u_sonic < rng[1] else "u_bar"
    if u_hi <= u_lo:
        raise ValueError(f"the operating line M = {fm:g} u_bar reaches mach_max = {mach_max:g} at u_bar = "
                         f"{u_sonic:.4g}, below u_bar_range[0] = {u_lo:g}: nothing subsonic to search")
    aero_at_mach(aero, 0.0)                        # refuse an unusable model before any work
    if method == "frequency-domain":
        return _line_exact(rotor, aero, fm, u_lo, u_hi, limit, mach_max, n_scan, xtol, k_range, n_k)
    return _line_state_space(rotor, aero, fm, u_lo, u_hi, limit, mach_max, n_scan, xtol, lags, ratio,
                             margin, n_k_fit)


def _limit_note(limit, fm, u_hi, mach_max):
    if limit == "mach":
        return (f"the operating line reaches M = {mach_max:g} at u_bar = {u_hi:.6g} before any flutter "
                f"(M -> 1 at u_bar = {1 / fm:.6g}; supersonic rows are not covered)")
    return f"no flutter on the operating line up to u_bar = {u_hi:.6g} (M = {u_hi * fm:.4g})"


def _line_exact(rotor, aero, fm, u_lo, u_hi, limit, mach_max, n_scan, xtol, k_range, n_k):
    kr = real_array("k_range", k_range, minimum=0.0, strict=True, ndim=1, allowed="(k_min, k_max) > 0")
    if kr.size != 2 or not kr[1] > kr[0]:
        raise ValueError(f"k_range must be (k_min, k_max) with k_max > k_min > 0; got {k_range!r}")
    # the line's frequencies are about gamma / u_bar (the lowest structural frequency, shifted by the
    # airloads by less than a half): below that the k method need not look
    k_min = max(float(kr[0]), 0.5 * _lowest_frequency(rotor) / u_hi)
    k_rng = (min(k_min, 0.5 * float(kr[1])), float(kr[1]))
    cache = {}

    def state(u):
        if u not in cache:
            cache[u] = _line_state_exact(rotor, aero_at_mach(aero, u * fm), u, k_rng, n_k)
        return cache[u]

    grid = np.linspace(u_lo, u_hi, n_scan)
    line = []
    first = None
    for u in grid:
        unstable = state(float(u))[0]
        line.append({"u_bar": float(u), "mach": float(u * fm), "unstable": unstable})
        if unstable:
            first = len(line) - 1
            break
    line = tuple(line)
    if first is None or first == 0:
        u_end = u_hi if first is None else u_lo
        res = state(float(grid[-1] if first is None else grid[0]))[3]
        end = _stable_result(res, u_lo, u_hi)
        if first is None:
            return _promote(end, u_end * fm, aero_at_mach(aero, u_end * fm), fm, limit=limit, line=line,
                            notes=(_limit_note(limit, fm, u_hi, mach_max),))
        return _promote(dataclasses.replace(end, kind="unstable"), u_end * fm, aero_at_mach(aero, u_end * fm), fm,
                        line=line, notes=(f"the operating line is unstable already at u_bar = {u_lo:g}; "
                                          "lower u_bar_range[0]",))
    a, b = float(grid[first - 1]), float(grid[first])
    onsets = state(b)[1]
    roots = []
    for target in onsets:
        root = _refine_onset(lambda u: state(u), a, b, target, xtol)
        if root is not None:
            roots.append(root)
    if not roots:                                   # the onset curve is born inside the bracket: bisect on stability
        lo_, hi_ = a, b
        while hi_ - lo_ > xtol * max(1.0, hi_):
            mid = 0.5 * (lo_ + hi_)
            lo_, hi_ = (mid, hi_) if not state(mid)[0] else (lo_, mid)
        roots.append(hi_)
    u_f = min(roots)
    model = aero_at_mach(aero, u_f * fm)
    tol = max(1e-4, 10 * xtol)
    grid = _grid(rotor, model, k_rng, n_k)
    res = frequency_domain_flutter(rotor, model, u_bar_range=(u_f * (1 - tol), u_f * (1 + tol)), k=grid)
    notes = ()
    if not res.found:                              # the crossing lies on a branch born in the bracket
        res = frequency_domain_flutter(rotor, model, u_bar_range=(0.0, np.inf), k=grid)
        notes = (f"the line enters the unstable region at u_bar = {u_f:.6g} where an unstable region of the "
                 f"(u_bar, M) plane begins; the point reported is the constant-M onset there",)
    return _promote(res, res.u_bar * fm if res.found else u_f * fm, model, fm, line=line, notes=notes)


def _refine_onset(state, a, b, target, xtol):
    """brentq on h(u) = u - u_c(M(u)), u_c the onset curve through ``target`` (tracked by frequency)."""
    last = dict(target)

    def onset_speed(u):
        """The onset point at M(u) nearest the last one followed (relative distance in k and u_bar)."""
        cand = state(u)[2]
        if not cand:
            return None
        return min(cand, key=lambda p: abs(p["k"] / last["k"] - 1) + abs(p["u_bar"] / last["u_bar"] - 1))

    if not np.isfinite(target["k"]):
        return None

    def h(u):
        p = onset_speed(u)
        if p is None:
            raise _CurveLost
        last.update(p)
        return u - p["u_bar"]

    try:
        fb = h(b)
        fa = h(a)
        if not (fa < 0 < fb):
            return None                            # the curve does not cross the line in this bracket
        last.update(target)
        return brentq(h, a, b, xtol=xtol * max(1.0, b), rtol=1e-12)
    except _CurveLost:                             # the onset curve ends inside the bracket
        return None


class _CurveLost(Exception):
    """An onset curve followed along the operating line has no point at some Mach number."""


def _frequencies(rotor):
    """The uncoupled structural frequencies gamma of the rotor's blades (torsion, and bending if any)."""
    gamma = rotor.frequency_ratio
    if rotor.mass_ratio is not None:
        gamma = np.concatenate([gamma, rotor.bending_frequency_ratio * rotor.frequency_ratio])
    return gamma


def _lowest_frequency(rotor):
    return float(np.min(_frequencies(rotor)))


def _highest_frequency(rotor):
    return float(np.max(_frequencies(rotor)))


def _stable_result(res, u_lo, u_hi):
    """A "stable" FlutterResult over (u_lo, u_hi) with the constant-M neutral points kept."""
    nan = float("nan")
    return FlutterResult(kind="stable", u_bar=nan, k=nan, frequency=nan, eigenvalue=complex(nan, nan), mode=None,
                         blade_motion=None, traveling_wave_content=None, standing_wave_content=None,
                         coordinate_names=None, method=res.method, u_bar_range=(u_lo, u_hi),
                         neutral_points=tuple(res.neutral_points), unstable_at_start=res.unstable_at_start)


def _line_state_space(rotor, aero, fm, u_lo, u_hi, limit, mach_max, n_scan, xtol, lags, ratio, margin,
                      n_k_fit):
    beta = _fit_angles(rotor)
    gamma_0 = float(np.mean(rotor.frequency_ratio))
    fits = {}

    def growth(u):
        """max Re p of the structural poles at (u, M(u)) with a fit around their frequency (C26).

        A function of u alone (the window starts from the structural frequency at every u, whatever was
        evaluated before): the root finder needs a continuous function, and a window carried over from the
        previous point once put a jump at a scan point, where the crossing was then reported."""
        if u in fits:
            return fits[u][0]
        model = aero_at_mach(aero, u * fm)
        k_c = gamma_0 / u
        for _ in range(3):
            try:
                fit = fit_near(model, beta, k_c, axis=axis_of(rotor, model), lags=lags, ratio=ratio, margin=margin,
                               n_k=n_k_fit)
            except ValueError as exc:
                if "acoustic resonance" not in str(exc):
                    raise
                k_c *= 1.0 + 1.2 * margin           # k_c sits on a resonance: step off it
                continue
            lam = np.linalg.eigvals(cascade_matrices(rotor, fit).state_matrix(u))
            lam = lam[lam.imag > 1e-9]
            p = lam[np.argmax(lam.real)]
            k_p = p.imag / u
            lo, hi = fit.k_range
            if lo <= k_p <= hi:
                break
            k_c = k_p
        fits[u] = (float(p.real), p, fit, model)
        return fits[u][0]

    grid = np.linspace(u_lo, u_hi, n_scan)
    line = []
    first = None
    for u in grid:
        g = growth(float(u))
        line.append({"u_bar": float(u), "mach": float(u * fm), "unstable": g > 0})
        if g > 0:
            first = len(line) - 1
            break
    line = tuple(line)
    if first is None or first == 0:
        u_end = u_hi if first is None else u_lo
        _, p, fit, model = fits[float(grid[-1] if first is None else grid[0])]
        nan = float("nan")
        empty = FlutterResult(kind="stable" if first is None else "unstable", u_bar=nan, k=nan, frequency=nan,
                              eigenvalue=complex(nan, nan), mode=None, blade_motion=None,
                              traveling_wave_content=None, standing_wave_content=None, coordinate_names=None,
                              method="state-space", u_bar_range=(u_lo, u_hi))
        note = (_limit_note(limit, fm, u_hi, mach_max) if first is None else
                f"the operating line is unstable already at u_bar = {u_lo:g}; lower u_bar_range[0]")
        return _promote(empty, u_end * fm, model, fm, fit=fit, fit_error=fit.max_error,
                        limit=limit if first is None else None, line=line, notes=(note,))
    a, b = float(grid[first - 1]), float(grid[first])
    u_f = brentq(growth, a, b, xtol=xtol * max(1.0, b), rtol=1e-12)
    _, p, fit, model = fits[u_f]
    notes = ()
    if abs(p.real) > 1e-6 * abs(p):
        # brentq closed in on a jump, not a zero: the window of the fit moved (across a resonance, or to
        # another pole's frequency) and the growth rate changed sign there without passing through zero
        u_up = min(b, u_f + 10.0 * xtol * max(1.0, u_f))
        text = (f"operating_line_flutter(method='state-space'): the growth rate of the fitted poles jumps at u_bar = "
                f"{u_f:.6g} (Re p = {p.real:.3g} below, {growth(u_up):.3g} above) instead of passing through zero: "
                "the fitted window moved there (next to an acoustic resonance, or to another pole's frequency), so "
                "this point is no flutter crossing of any fitted model; use method='frequency-domain'")
        warnings.warn(text, RuntimeWarning, stacklevel=3)
        notes = (text,)
    from .flutter import flutter_mode
    res = flutter_mode(cascade_matrices(rotor, fit), u_f, eigenvalue=p)
    res = dataclasses.replace(res, u_bar_range=(u_lo, u_hi))
    return _promote(res, u_f * fm, model, fm, fit=fit, fit_error=fit.max_error, line=line, notes=notes)


# ------------------------------------------------------------------ flutter speed against Mach number
@dataclass(frozen=True, eq=False)
class MachSweep:
    """Flutter speed of several rotors against Mach number (docs/theory.md section 7, "Through the chain").

    Attributes
    ----------
    mach : ndarray (n_mach,)
    names : tuple of str
        One per rotor.
    results : tuple of tuple of MachFlutterResult
        ``results[i][j]``: rotor i at ``mach[j]``.
    method : str
    """

    mach: np.ndarray
    names: tuple
    results: tuple
    method: str = "frequency-domain"
    parameters: dict = field(default_factory=dict)

    def _take(self, name):
        return np.array([[getattr(r, name) if r.found else np.nan for r in row] for row in self.results], float)

    @property
    def u_bar(self):
        """(n_rotor, n_mach) flutter speeds, the lowest onset (nan where none)."""
        return self._take("u_bar")

    @property
    def persistent_u_bar(self):
        """(n_rotor, n_mach) speeds above which each rotor stays unstable
        (:attr:`MachFlutterResult.persistent_u_bar`)."""
        return np.array([[r.persistent_u_bar for r in row] for row in self.results], float)

    @property
    def k(self):
        """(n_rotor, n_mach) flutter reduced frequencies."""
        return self._take("k")

    @property
    def interblade_phase_deg(self):
        """(n_rotor, n_mach) dominant interblade phase angle of each flutter mode, degrees."""
        return np.array([[r.interblade_phase_deg if r.found else np.nan for r in row] for row in self.results],
                        float)

    def as_dict(self):
        return {"mach": self.mach.tolist(), "method": self.method,
                "rotors": {n: [r.as_dict() for r in row] for n, row in zip(self.names, self.results)}}

    def plot(self, **kwargs):
        """Flutter speed against Mach number: :func:`rotor_ss.plot.mach_flutter_plot`."""
        from .plot import mach_flutter_plot
        return mach_flutter_plot(self, **kwargs)


def mach_sweep(rotors, aero, mach, method="frequency-domain", **options):
    """Flutter speed against Mach number for several rotors (each by :func:`mach_flutter`).

    Parameters
    ----------
    rotors : dict of {str: Rotor} or Rotor
        E.g. ``{"tuned": ..., "one blade": ..., "alternate": ...}`` (thesis Section 3.3).
    aero : model
        The row (see :func:`aero_at_mach`).
    mach : array_like
        Mach numbers, each 0 <= M < 1.
    method, **options
        As :func:`mach_flutter` (each rotor's ``elastic_axis`` is its axis).

    Returns
    -------
    MachSweep
    """
    if not isinstance(rotors, dict):
        rotors = {"rotor": rotors}
    if not rotors:
        raise ValueError("rotors must hold at least one Rotor")
    for name, r in rotors.items():
        check_rotor(r, name=f"rotors[{name!r}]")
    machs = np.atleast_1d(real_array("mach", mach, ndim=(0, 1), minimum=0.0,
                                     allowed="Mach numbers 0 <= M < 1 (supersonic rows are not covered)"))
    for m in machs:
        check_mach(m)
    results = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", AcousticResonanceWarning)      # a flutter solve may step next to a cusp
        for r in rotors.values():
            results.append(tuple(mach_flutter(r, aero, float(m), method=method, **options) for m in machs))
    return MachSweep(mach=machs, names=tuple(rotors), results=tuple(results), method=method,
                     parameters={"aero": repr(aero), **options})


# ------------------------------------------------------------------ damping against phase angle
@dataclass(frozen=True, eq=False)
class PhaseDamping:
    """Aerodynamic damping zeta_A against interblade phase angle at several Mach numbers.

    Attributes
    ----------
    beta : ndarray (n_mach, n_beta)
        Interblade phase angles per Mach number, radians in [-pi, pi] (negative: backward waves),
        sorted; by default a uniform grid with points closing in on that Mach number's resonances.
    mach : ndarray (n_mach,)
    k : float
        Reduced frequency of the vibration.
    zeta : ndarray (n_mach, n_beta)
        zeta_A (thesis (B8), report 001 (49), (57)); negative: the wave draws energy from the flow.
    resonant_beta : tuple of ndarray
        Per Mach number, the phase angles where k is an acoustic resonance (docs/theory.md (C21)).
    dof : str
    """

    beta: np.ndarray
    mach: np.ndarray
    k: float
    zeta: np.ndarray
    resonant_beta: tuple
    dof: str = "torsion"
    parameters: dict = field(default_factory=dict)

    def plot(self, **kwargs):
        """:func:`rotor_ss.plot.damping_against_phase_plot`."""
        from .plot import damping_against_phase_plot
        return damping_against_phase_plot(self, **kwargs)


def damping_against_phase(aero, mach, k, beta=None, dof="torsion", inertia_ratio=None, mass_ratio=None, axis=0.5):
    """Aerodynamic damping of every traveling wave at several Mach numbers, resonances marked.

    zeta_A(beta) at one reduced frequency for each Mach number (:func:`rotor_ss.aerodynamic_damping`
    with the row at that Mach number, :func:`aero_at_mach`), and the two phase angles at which k is
    an acoustic resonance (:func:`rotor_ss.resonant_phase_angles`): the field's standard picture
    of single-degree-of-freedom flutter in compressible flow. The damping is finite at a resonance
    and has a cusp there; the resonant angles are sampled exactly as well (warnings about their
    nearness are silenced).

    Parameters
    ----------
    aero : model
        The row (see :func:`aero_at_mach`).
    mach : array_like
        Mach numbers, 0 <= M < 1.
    k : float
        Reduced frequency > 0.
    beta : array_like, optional
        Phase angles, radians (default: 121 from -180 to 180 degrees, and per Mach number the
        resonant angles with 8 points on either side from 1e-3 to 4 degrees off).
    dof, inertia_ratio, mass_ratio, axis
        As :func:`rotor_ss.aerodynamic_damping`.

    Returns
    -------
    PhaseDamping
    """
    machs = np.atleast_1d(real_array("mach", mach, ndim=(0, 1), minimum=0.0,
                                     allowed="Mach numbers 0 <= M < 1 (supersonic rows are not covered)"))
    for m in machs:
        check_mach(m)
    k = positive_scalar("k", k, allowed="finite and > 0 (reduced frequency)")
    given = beta is not None
    if given:
        beta = np.atleast_1d(real_array("beta", beta, ndim=(0, 1), allowed="finite phase angles (radians)"))
    base = np.deg2rad(np.linspace(-180.0, 180.0, 121))
    # per Mach number the resonant angles and points closing in on them from both sides (the cusps)
    near = np.deg2rad(np.concatenate([[0.0], np.geomspace(1e-3, 4.0, 8), -np.geomspace(1e-3, 4.0, 8)]))
    marks = [resonant_phase_angles(aero_at_mach(aero, float(m)), k) for m in machs]
    n_extra = 2 * near.size
    grids = []
    for mk in marks:
        if given:
            grids.append(np.sort(beta))
            continue
        extra = (mk[:, None] + near[None, :]).ravel() if mk.size else np.zeros(0)
        extra = np.angle(np.exp(1j * extra))
        pad = np.linspace(-np.pi, np.pi, n_extra - extra.size + 2)[1:-1]       # same length for every M
        grids.append(np.sort(np.concatenate([base, extra, pad])))
    beta_grid = np.array(grids)
    zeta = np.empty(beta_grid.shape)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", AcousticResonanceWarning)
        for i, m in enumerate(machs):
            model = aero_at_mach(aero, float(m))
            zeta[i] = aerodynamic_damping(model, k, beta_grid[i], dof=dof, inertia_ratio=inertia_ratio,
                                          mass_ratio=mass_ratio, axis=axis)
    return PhaseDamping(beta=beta_grid, mach=machs, k=k, zeta=zeta, resonant_beta=tuple(marks), dof=dof,
                        parameters={"aero": repr(aero), "axis": axis, "inertia_ratio": inertia_ratio,
                                    "mass_ratio": mass_ratio})
