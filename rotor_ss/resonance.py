"""Acoustic resonances of a compressible row, seen from the rest of the chain.

docs/theory.md section 7, "Through the chain", (C21)-(C23).

An aerodynamic model of a compressible row (:class:`rotor_ss.SubsonicCascade`, or a
:class:`rotor_ss.TabulatedAero` made from one) says where a mode of the row is exactly cut off
(``acoustic_resonances(beta, k_max)``, docs/theory.md (C16)). There the coefficients are finite
with a square-root cusp in k, and a rational (lag) function of s = ik cannot follow them: a
transient fit whose k range holds a cusp is poor near it and, through the least-squares
compromise, everywhere (docs/theory.md (C22)). This module answers, for any model (models without
``acoustic_resonances`` have none):

* :func:`resonant_phase_angles` - the two phase angles at which a given k is a resonance;
* :func:`resonances_in_range` - the resonances of the traveling waves +beta and -beta of
  standing-wave pairs in a k range (both waves enter a standing-wave fit, (2-10));
* :func:`nearest_resonance` - the resonance of one traveling wave nearest a reduced frequency,
  and on which side of it the frequency lies;
* :func:`resonance_window` - a k window around a frequency of interest that keeps a margin from
  every resonance of the fitted waves (docs/theory.md (C23)), so that a least-squares fit on it is
  accurate where it matters;
* :func:`fit_near` - that fit;
* :func:`resonance_refined_grid` - a k grid for flutter scans that closes in on every resonance, where
  narrow bands of negative aerodynamic damping live;
* :func:`fit_resonance_check` - which resonances a finished fit crossed, and its error there,
  with an :class:`~rotor_ss.AcousticResonanceWarning` when it exceeds a threshold (1e-3).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np

from ._validate import aero_model, check_fit, nonnegative_scalar, positive_scalar, real_array
from ._warnings import AcousticResonanceWarning
from .multiblade import phase_angles

__all__ = ["AcousticResonance", "resonant_phase_angles", "resonances_in_range", "nearest_resonance", "resonance_window",
           "resonance_refined_grid", "fit_near",
           "fit_resonance_check", "FIT_RESONANCE_TOLERANCE"]

TWO_PI = 2.0 * np.pi
#: Fit error above which crossing an acoustic resonance is reported (issue 11).
FIT_RESONANCE_TOLERANCE = 1e-3


def _signed(beta):
    """beta reduced to (-pi, pi]."""
    b = math.remainder(float(beta), TWO_PI)
    return math.pi if b <= -math.pi + 1e-15 else b


@dataclass(frozen=True)
class AcousticResonance:
    """One acoustic resonance: mode ``mode`` of the traveling wave ``beta`` is exactly cut off at ``k``.

    Attributes
    ----------
    beta : float
        Interblade phase angle of the traveling wave, radians in (-pi, pi] (negative: backward).
    k : float
        Reduced frequency of the resonance, docs/theory.md (C16).
    mode : int
        m, the mode's phase per blade being sigma_m = beta + 2 pi m.
    """

    beta: float
    k: float
    mode: int

    @property
    def beta_deg(self):
        """beta in degrees, (-180, 180]."""
        return float(np.rad2deg(self.beta))

    @property
    def phase_deg(self):
        """sigma_m = beta + 2 pi m in degrees: the phase per blade of the resonant mode."""
        return self.beta_deg + 360.0 * self.mode

    def describe(self):
        """One line naming the wave, the mode and the frequency."""
        return (f"beta = {self.beta_deg:.6g} deg, mode m = {self.mode} (phase {self.phase_deg:.6g} deg per blade) "
                f"at k = {self.k:.6g}")

    def as_dict(self):
        """JSON-friendly: beta_deg, k, mode, phase_deg."""
        return {"beta_deg": self.beta_deg, "k": float(self.k), "mode": int(self.mode), "phase_deg": self.phase_deg}


def _wave_resonances(aero, beta, k_max):
    """Resonances in (0, k_max] of the traveling wave beta (any real), from the model; () without any."""
    finder = getattr(aero, "acoustic_resonances", None)
    if finder is None or k_max <= 0.0:
        return ()
    b = _signed(beta)
    try:
        k_res, m = finder(b, k_max, modes=True)
    except TypeError:                       # a model that lists frequencies only
        k_res, m = np.asarray(finder(b, k_max), dtype=float), None
    k_res = np.atleast_1d(np.asarray(k_res, dtype=float))
    modes = [None] * k_res.size if m is None else [int(v) for v in np.atleast_1d(m)]
    return tuple(AcousticResonance(beta=b, k=float(kr), mode=mm) for kr, mm in zip(k_res, modes))


def resonant_phase_angles(aero, k):
    """The interblade phase angles at which reduced frequency ``k`` is an acoustic resonance.

    Inverting (C16) for the phase per blade at fixed k: Delta = 0 in (C14) is a quadratic in
    sigma = sigma_m / (2 s/c) with the roots

        sigma = M k (M sin xi +- sqrt(1 - M^2 cos^2 xi)) / (1 - M^2),

    and beta = 2 (s/c) sigma reduced to (-pi, pi] (docs/theory.md (C21)). Between the two angles
    (on the arc through beta = 2 (s/c) M^2 k sin xi / (1 - M^2)) one mode is cut on; elsewhere none.
    The standard picture of aerodynamic damping against phase angle marks them.

    Parameters
    ----------
    aero : SubsonicCascade (or a model with ``gap_chord``, ``stagger_deg``, ``mach``)
    k : float
        Reduced frequency > 0.

    Returns
    -------
    ndarray, shape (2,)
        The two angles in (-pi, pi], radians, sorted (empty at mach = 0: no resonance).
    """
    k = positive_scalar("k", k, allowed="finite and > 0 (reduced frequency)")
    mach = float(getattr(aero, "mach", 0.0) or 0.0)
    if mach == 0.0 or not hasattr(aero, "gap_chord"):
        return np.empty(0)
    xi = np.deg2rad(float(aero.stagger_deg))
    root = math.sqrt(1.0 - mach ** 2 * math.cos(xi) ** 2)
    sigma = mach * k * (mach * math.sin(xi) + np.array([root, -root])) / (1.0 - mach ** 2)
    return np.sort([_signed(2.0 * aero.gap_chord * s) for s in sigma])


def resonances_in_range(aero, beta, k_range):
    """Acoustic resonances of the traveling waves +beta and -beta with k in ``k_range``.

    A standing-wave fit at beta (thesis (2-10)) holds both waves, A+ at +beta and A- at -beta,
    so both waves' cusps lie in its data.

    Parameters
    ----------
    aero : AeroModel
        A model; one without ``acoustic_resonances`` (incompressible, Theodorsen) has none.
    beta : float or array_like
        Interblade phase angles, radians.
    k_range : (float, float)
        (k_min, k_max), 0 <= k_min <= k_max; resonances with k_min <= k_res <= k_max are listed.

    Returns
    -------
    list of list of AcousticResonance
        Per phase angle (in the order given), sorted by k; a wave beta = 0 or pi is listed once.
    """
    aero = aero_model(aero)
    beta = phase_angles(beta)
    lo, hi = _k_range(k_range)
    out = []
    for b in beta:
        waves = {_signed(b), _signed(-b)}
        found = [r for w in sorted(waves) for r in _wave_resonances(aero, w, hi) if r.k >= lo]
        out.append(sorted(found, key=lambda r: (r.k, r.beta)))
    return out


def nearest_resonance(aero, k, beta, k_max=None):
    """The acoustic resonance of the traveling wave ``beta`` nearest the reduced frequency ``k``.

    Parameters
    ----------
    aero : AeroModel
    k : float
        Reduced frequency > 0 (a flutter frequency, for example).
    beta : float
        Interblade phase angle of the traveling wave, radians (the sign matters: forward and
        backward waves resonate at different k).
    k_max : float, optional
        Search resonances up to this k (default: up to the wave's first resonance above k).

    Returns
    -------
    resonance : AcousticResonance or None
        None when the wave has no resonance up to ``k_max`` (incompressible models: never).
    side : {"below", "above", None}
        Whether k lies below (the mode is still cut off, decaying away from the row) or above
        (cut on, radiating) the resonance.
    """
    aero = aero_model(aero)
    k = positive_scalar("k", k, allowed="finite and > 0 (reduced frequency)")
    beta = float(real_array("beta", beta, ndim=0, allowed="a finite interblade phase angle (radians)"))
    if k_max is None:
        # widen the search until the wave's first resonance above k is found (or none up to 1e4 k)
        k_max = 4.0 * k
        found = _wave_resonances(aero, beta, k_max)
        while getattr(aero, "acoustic_resonances", None) is not None and not [r for r in found if r.k >= k] \
                and k_max < 1e4 * k:
            k_max *= 8.0
            found = _wave_resonances(aero, beta, k_max)
    else:
        found = _wave_resonances(aero, beta, max(positive_scalar("k_max", k_max), k))
    if not found:
        return None, None
    best = min(found, key=lambda r: abs(r.k - k))
    return best, ("below" if k < best.k else "above")


def resonance_window(aero, beta, k, ratio=1.3, margin=0.25, k_bounds=(0.0, np.inf)):
    """A reduced-frequency window around ``k`` that keeps away from the resonances of the fitted waves.

    The window starts as [k / ratio, k ratio] (from 0 when k / ratio is below 0.05 k ratio, so that
    the static end is kept) and is cut back so that every resonance k_r of the waves +-beta lies
    outside it by a relative ``margin``: k_r (1 - margin) above it or k_r (1 + margin) below it
    (docs/theory.md (C23)). Rational lags follow the coefficients well on such a window, not across
    a cusp.

    Parameters
    ----------
    aero : AeroModel
    beta : array_like
        The phase angles the fit will hold (radians).
    k : float
        Frequency of interest (> 0), e.g. a flutter frequency.
    ratio : float
        Half-width of the window as a ratio, > 1.
    margin : float
        Relative distance kept from each resonance, in (0, 0.5).
    k_bounds : (float, float)
        Limits the window may not leave.

    Returns
    -------
    (float, float)
        (k_lo, k_hi) with k_lo <= k <= k_hi.

    Raises
    ------
    ValueError
        If ``k`` itself lies within ``margin`` of a resonance (no rational fit is accurate there; the
        frequency-domain route, :func:`rotor_ss.frequency_domain_flutter`, is).
    """
    aero = aero_model(aero)
    k = positive_scalar("k", k, allowed="finite and > 0 (reduced frequency of interest)")
    ratio = float(real_array("ratio", ratio, ndim=0, minimum=1.0, strict=True, allowed="a finite number > 1"))
    margin = float(real_array("margin", margin, ndim=0, minimum=0.0, strict=True, maximum=0.5,
                              allowed="a relative distance in (0, 0.5]"))
    bounds = _k_range(k_bounds, finite=False)
    lo, hi = max(k / ratio, bounds[0]), min(k * ratio, bounds[1])
    if lo < 0.05 * hi:
        lo = bounds[0]
    for res in (r for rr in resonances_in_range(aero, beta, (0.0, hi * (1.0 + margin) + 1e-12)) for r in rr):
        if abs(res.k - k) <= margin * res.k:
            raise ValueError(f"k = {k:.6g} lies within a relative {margin:g} of the acoustic resonance "
                             f"{res.describe()}: a rational (lag) fit cannot follow the cusp there; use the "
                             f"frequency-domain route (rs.frequency_domain_flutter) or a smaller margin")
        if res.k > k:
            hi = min(hi, res.k * (1.0 - margin))
        else:
            lo = max(lo, res.k * (1.0 + margin))
    return float(lo), float(hi)


def resonance_refined_grid(aero, beta, k_range, n_k, n_refine=8, width=0.05):
    """A log-spaced reduced-frequency grid with points closing in on every resonance of the waves ``beta``.

    Next to an acoustic resonance a wave's aerodynamic damping can change sign within a band of a few
    per cent in k (docs/theory.md (C21), section 7 "Through the chain"), narrower than the step of a
    log-spaced grid: a flutter scan on such a grid can step over it. The grid gets, for every resonance
    k_r of every wave in ``beta`` inside ``k_range``, the points k_r (1 +- d) for ``n_refine`` relative
    distances d from 1e-4 to ``width`` (geometric); k_r itself is left out (the coefficients are finite
    there, but a scan gains nothing from it).

    Parameters
    ----------
    aero : AeroModel
    beta : array_like
        Traveling-wave phase angles (radians), e.g. 2 pi r / N for r = 0..N-1 (both directions).
    k_range : (float, float)
        0 < k_min < k_max.
    n_k : int
        Points of the log-spaced base grid (>= 2).

    Returns
    -------
    ndarray
        Sorted, distinct.
    """
    from ._validate import integer
    lo, hi = _k_range(k_range)
    if not lo > 0:
        raise ValueError(f"k_range must start above 0 for a log-spaced grid; got {k_range!r}")
    n_k = integer("n_k", n_k, minimum=2)
    n_refine = integer("n_refine", n_refine, minimum=1, maximum=40)
    width = float(real_array("width", width, ndim=0, minimum=0.0, strict=True, maximum=0.5,
                             allowed="a relative distance in (0, 0.5]"))
    grid = [np.geomspace(lo, hi, n_k)]
    d = np.geomspace(1e-4, width, n_refine)
    beta = np.atleast_1d(real_array("beta", beta, ndim=(0, 1), allowed="finite phase angles (radians)"))
    for b in beta:
        for r in _wave_resonances(aero, b, hi * (1.0 + width)):
            pts = r.k * np.concatenate([1.0 - d, 1.0 + d])
            grid.append(pts[(pts >= lo) & (pts <= hi)])
    return np.unique(np.concatenate(grid))


def fit_near(aero, beta, k, axis=0.0, lags=3, ratio=1.3, margin=0.25, n_k=21, **options):
    """A least-squares transient fit on the resonance-free window around ``k`` (:func:`resonance_window`).

    This is how to get an accurate StateSpace model of a compressible row near a frequency of
    interest when the full range 0..k_max holds acoustic resonances (docs/theory.md (C23)). A window
    that starts at k > 0 is fitted without exact statics (B0 is fitted too); one that starts at 0
    keeps them.

    Parameters
    ----------
    aero, beta, k, ratio, margin
        As :func:`resonance_window`.
    axis : float
        Axis eta of the moments.
    lags : int
        Lag states per coordinate (1..6).
    n_k : int
        Points of the fitted grid.
    **options
        Passed on to :func:`rotor_ss.fit_transient` (``weights``, ``g_init``, ...).

    Returns
    -------
    TransientAero
        ``k_range`` the window; ``info["window"]`` = (k_lo, k_hi), ``info["window_center"]`` = k.
    """
    from .transient import fit_transient
    lo, hi = resonance_window(aero, beta, k, ratio=ratio, margin=margin)
    if "g_init" not in options:
        # a start spread about the window, tried first beside fit_transient's multi-start (which is
        # laid out for a whole 0..k_max range)
        options["g_init"] = np.geomspace(0.3 * k, 3.0 * k, lags) if lags > 1 else np.array([k])
    fit = fit_transient(aero, beta, axis=axis, method="least-squares", lags=lags, k_min=lo, k_max=hi, n_k=n_k,
                        exact_static=(lo == 0.0), **options)
    return fit.replace(info={**fit.info, "window": (lo, hi), "window_center": float(k)})


def fit_resonance_check(aero, fit, tolerance=FIT_RESONANCE_TOLERANCE, warn=True):
    """The acoustic resonances inside a fit's k range and the fit's error at each of them.

    For every fitted phase angle the resonances of the waves +-beta within ``fit.k_range`` are
    found; at each the exact coefficients are compared with the fit's A+ (or A-) there, all four
    types. Where the fit's error, on its grid or at the resonance, exceeds ``tolerance`` an
    :class:`~rotor_ss.AcousticResonanceWarning` names the resonance and the error, with what to do
    instead (docs/theory.md (C22), (C23)). :func:`rotor_ss.fit_transient` runs this check on every
    fit of a model with ``acoustic_resonances`` and keeps its answer in ``fit.info["resonances"]``.

    Parameters
    ----------
    aero : AeroModel
        The model the fit was made from.
    fit : TransientAero
    tolerance : float
        Error above which a crossed resonance is reported (default 1e-3).
    warn : bool

    Returns
    -------
    tuple of dict
        One per crossed resonance whose error exceeds ``tolerance``: ``beta_index``, ``beta_deg``
        (of the wave), ``k``, ``mode``, ``phase_deg``, ``fit_error`` (the fit's largest error at that
        phase angle over its grid), ``error_at_resonance``.
    """
    found = crossed_resonances(aero, fit, tolerance)
    if warn:
        warn_crossed(fit, found, stacklevel=2)
    return found


def crossed_resonances(aero, fit, tolerance=FIT_RESONANCE_TOLERANCE):
    """:func:`fit_resonance_check` without the warning."""
    aero = aero_model(aero)
    check_fit(fit)
    tolerance = nonnegative_scalar("tolerance", tolerance)
    lo, hi = fit.k_range
    crossed = resonances_in_range(aero, fit.beta, (lo, hi))
    per_beta = np.asarray(fit.info.get("max_error_per_beta", np.full(fit.n_beta, np.nan)), dtype=float)
    points = [(b, r) for b, rr in enumerate(crossed) for r in rr]
    if not points:
        return ()
    k = np.array([r.k for _, r in points])
    wave = np.array([r.beta for _, r in points])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", AcousticResonanceWarning)      # asked for exactly at the resonance
        exact = np.asarray(aero.coefficients(k, wave, axis=fit.axis))
    found = []
    for i, (b, r) in enumerate(points):
        A_plus, A_minus = fit.select([fit.beta[b]]).approximate([r.k], warn=False)
        forward = abs(_signed(fit.beta[b]) - r.beta) < 1e-9
        approx = (A_plus if forward else A_minus)[0, 0]
        err_res = float(np.max(np.abs(approx - exact[i])))
        err_grid = float(per_beta[b]) if b < per_beta.size else float("nan")
        worst = np.nanmax([err_res, err_grid])
        if worst > tolerance:
            found.append({"beta_index": int(b), "beta_deg": r.beta_deg, "k": r.k, "mode": r.mode,
                          "phase_deg": r.phase_deg if r.mode is not None else None,
                          "fit_error": err_grid, "error_at_resonance": err_res})
    return tuple(found)


def warn_crossed(fit, found, stacklevel=1):
    """The AcousticResonanceWarning of :func:`fit_resonance_check` for the records ``found`` (none: silent);
    ``stacklevel`` 1 points at the caller of this function, 2 at its caller's caller, ..."""
    if not found:
        return
    lo, hi = fit.k_range
    text = "; ".join(f"beta = {f['beta_deg']:.6g} deg, mode m = {f['mode']} resonates at k = {f['k']:.6g} "
                     f"(fit error {f['fit_error']:.2g} over the grid, {f['error_at_resonance']:.2g} at the "
                     f"resonance)" for f in found[:4])
    more = f" (and {len(found) - 4} more)" if len(found) > 4 else ""
    warnings.warn(f"the transient fit over k = [{lo:g}, {hi:g}] crosses acoustic resonances: {text}{more}. "
                  f"Rational lags cannot follow the square-root cusp; for an accurate StateSpace model fit "
                  f"a window that excludes it (rs.fit_near(aero, beta, k_flutter), or k_min/k_max with "
                  f"exact_static=False), weight the fit near the frequency of interest, or check the "
                  f"result with rs.frequency_domain_flutter", AcousticResonanceWarning, stacklevel=stacklevel + 1)


def _k_range(k_range, finite=True):
    rng = real_array("k_range", k_range, minimum=0.0, ndim=1, finite=False,
                     allowed="(k_min, k_max), reduced frequencies >= 0")
    if rng.size != 2 or not rng[1] >= rng[0] or not np.isfinite(rng[0]) or (finite and not np.isfinite(rng[1])):
        raise ValueError(f"k_range must be (k_min, k_max) with 0 <= k_min <= k_max{', finite' if finite else ''}; "
                         f"got {k_range!r}")
    return float(rng[0]), float(rng[1])
