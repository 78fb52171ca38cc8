"""Validation of user input at the public boundary.

One helper per kind of parameter; each raises ``ValueError`` or ``TypeError``
naming the parameter, the offending value and what is allowed. Inner
functions trust their inputs.
"""

from __future__ import annotations

import contextlib
import contextvars
import math
import numbers
import sys
import warnings

import numpy as np

from ._warnings import UnitWarning

__all__ = [
    "WorkLimitError",
    "work_limits",
    "check_work",
    "check_eig_work",
    "user_stacklevel",
    "check_unit",
    "flag",
    "text",
    "seed",
    "complex_scalar",
    "tolerance",
    "check_timepts",
    "check_beta",
    "real_array",
    "positive_scalar",
    "nonnegative_scalar",
    "finite_scalar",
    "integer",
    "choice",
    "scalar_or_pair",
    "complex_array",
    "aero_model",
    "k_grid",
    "n_blades_of_wave_analysis",
    "interblade_phases",
    "check_u_bar",
    "check_axis",
    "axis_of",
    "check_u_bar_range",
    "check_omega_0",
    "frequency_grid",
    "check_rotor",
    "check_fit",
]


def user_stacklevel():
    """The ``stacklevel`` of ``warnings.warn`` that points at the first frame outside rotor_ss (the user's call)."""
    frame, level = sys._getframe(1), 1
    while frame is not None and frame.f_globals.get("__name__", "").startswith("rotor_ss"):
        frame, level = frame.f_back, level + 1
    return level


def _has_bool(value, depth=0, budget=None):
    """True when a (nested) list or tuple holds a bool: numpy would turn [1.0, True] into floats silently."""
    if isinstance(value, (bool, np.bool_)):
        return True
    if depth < 4 and isinstance(value, (list, tuple)):
        return any(_has_bool(v, depth + 1) for v in value[:10000])
    return False


def _show(value, limit=6):
    """Short text of a value for an error message."""
    arr = np.asarray(value)
    if arr.ndim == 0:
        item = arr.item() if isinstance(value, (np.ndarray, np.generic)) else value
        return f"{item:.6g}" if isinstance(item, float) else repr(item)
    if arr.size <= limit:
        return np.array2string(arr, precision=6)
    return f"array of shape {arr.shape}"


def _numeric(name, value, kinds, plural, single):
    """``value`` as an ndarray, refusing what is no number: strings, classes, None, booleans (also inside a list
    that numpy would turn into floats: True hides a mistaken argument) and ragged lists. The three phrases name
    what is allowed in the messages of :func:`real_array` and :func:`complex_array`."""
    if isinstance(value, (str, bytes, type)) or value is None:
        raise TypeError(f"{name} must be {kinds}; got {value!r}")
    if _has_bool(value):
        raise TypeError(f"{name} must be {plural}, not booleans; got {_show(value)}")
    try:
        arr = np.asarray(value)
    except Exception as exc:  # ragged lists and similar
        raise ValueError(f"{name} must be {single}; got {value!r}") from exc
    if arr.dtype == bool:
        raise TypeError(f"{name} must be {plural}, not booleans; got {_show(value)}")
    return arr


def real_array(name, value, *, minimum=None, strict=False, maximum=None,
               finite=True, ndim=None, allowed=None, unit=None):
    """Return ``value`` as a float ndarray, checked.

    Parameters
    ----------
    name : str
        Parameter name used in the error message.
    value : array_like
        Value to check.
    minimum, maximum : float, optional
        Bounds; ``strict`` makes the lower bound exclusive.
    finite : bool
        Reject NaN and infinities.
    ndim : int or tuple of int, optional
        Allowed numbers of dimensions.
    allowed : str, optional
        Text describing what is allowed, for the message.
    unit : {"deg", "rad"}, optional
        Warn (:class:`~rotor_ss.UnitWarning`) when the values look like the other unit
        (:func:`check_unit`). By the package's naming rule (angles are radians unless the name
        ends in ``_deg``) a name ending in ``_deg`` means degrees and the interblade phase angle
        ``beta`` radians, so those need no ``unit``.

    Booleans are refused (``True`` is not a number: it hides a mistaken argument), also inside
    a list such as ``[1.0, True]`` that numpy would turn into floats.
    """
    if type(value) is float or (type(value) is np.ndarray and value.dtype.kind in "fiu"):
        arr = np.array(value, dtype=float)              # the common cases: no booleans, objects or complex here
    else:
        arr = _numeric(name, value, "a real number or array of real numbers", "real numbers",
                       "a real number or array")
        if arr.dtype == object or not np.issubdtype(arr.dtype, np.number):
            raise TypeError(f"{name} must be real-valued numbers; got {_show(value)} of type {arr.dtype}")
        if np.iscomplexobj(arr):
            if np.any(np.imag(arr) != 0):
                raise ValueError(f"{name} must be real; got complex {_show(value)}")
            arr = np.real(arr)
        arr = arr.astype(float)
    if ndim is not None:
        dims = (ndim,) if np.isscalar(ndim) else tuple(ndim)
        if arr.ndim not in dims:
            raise ValueError(
                f"{name} must have {' or '.join(str(d) for d in dims)} dimension(s); "
                f"got shape {arr.shape}")
    if finite and not np.isfinite(arr).all():
        raise ValueError(f"{name} must be finite ({allowed or _bounds_text(minimum, strict, maximum, finite)}); "
                         f"got {_show(value)}")
    if minimum is not None:
        if (arr <= minimum if strict else arr < minimum).any():
            raise ValueError(f"{name} must be {allowed or _bounds_text(minimum, strict, maximum, finite)}; "
                             f"got {_show(value)}")
        if minimum >= 0:
            arr = arr + 0.0             # -0.0 -> +0.0: numpy refuses a negative-signed scale (normal(0, -0.0))
    if maximum is not None and (arr > maximum).any():
        raise ValueError(f"{name} must be {allowed or _bounds_text(minimum, strict, maximum, finite)}; "
                         f"got {_show(value)}")
    unit = unit or _unit_of_name(name)
    if unit is not None:
        check_unit(name, arr, unit)
    return arr


def _unit_of_name(name):
    """The unit the package's naming rule gives a parameter: degrees for ``*_deg``, radians for ``beta``."""
    if name.endswith("_deg"):
        return "deg"
    if name == "beta" or name.startswith("beta["):
        return "rad"
    return None


#: Largest |value| of a ``*_deg`` parameter that still looks like radians (pi / 2 and a little).
_RADIAN_LOOKING = 1.6
#: ... and at least this large (a stagger of 1e-40 is zero in either unit).
_RADIAN_LOOKING_MIN = 0.01
#: A mistuning level (a standard deviation or largest deviation of the blade frequencies, a fraction of the
#: mean) above this looks like percent.
_PERCENT_LOOKING = 0.5


def check_unit(name, value, unit, *, level=None):
    """Warn (:class:`~rotor_ss.UnitWarning`, naming the unit) when a legal value looks like a unit mistake.

    Parameters
    ----------
    name : str
        The parameter.
    value : array_like
        Its (already validated) values.
    unit : {"deg", "rad", "fraction"}
        * "deg": a parameter in degrees whose values all lie within +-1.6, the largest at least 0.01 in size (below pi / 2 and a
          little) looks like radians (stagger 0.785 for 45 deg).
        * "rad": an angle in radians whose values are all whole numbers and some beyond 2 pi looks like
          degrees (beta = 36 for 36 deg).
        * "fraction": a mistuning level (fraction of the mean blade frequency) above 0.5 looks like percent
          (5 for 5 %).
    level : float, optional
        For "fraction": the level the value stands for, if not the value itself (e.g. ``ratio - 1`` of a
        frequency ratio).
    """
    arr = np.asarray(value, dtype=float)
    fin = arr[np.isfinite(arr)]
    if fin.size == 0:
        return
    big = float(np.abs(fin).max())
    if unit == "deg":
        if _RADIAN_LOOKING_MIN <= big <= _RADIAN_LOOKING:
            warnings.warn(f"{name} = {_show(value)} is in degrees but looks like radians ({_show(value)} rad = "
                          f"{_show(np.rad2deg(value))} deg); give degrees (numpy.rad2deg)", UnitWarning,
                          stacklevel=user_stacklevel())
    elif unit == "rad":
        if big > 2.0 * np.pi and np.all(fin == np.round(fin)):
            warnings.warn(f"{name} = {_show(value)} is in radians but looks like degrees ({_show(value)} deg = "
                          f"{_show(np.deg2rad(value))} rad); give radians (numpy.deg2rad)", UnitWarning,
                          stacklevel=user_stacklevel())
    elif unit == "fraction":
        lv = big if level is None else float(level)
        if lv > _PERCENT_LOOKING:
            warnings.warn(f"{name} = {_show(value)} means {100 * lv:.4g} % mistuning of the blade frequencies; a "
                          f"mistuning level is a fraction of the mean frequency (0.05 for 5 %), did you give "
                          f"percent?", UnitWarning, stacklevel=user_stacklevel())
    else:
        raise ValueError(f"unit must be 'deg', 'rad' or 'fraction'; got {unit!r}")


def _bounds_text(minimum, strict, maximum, finite):
    parts = []
    if minimum is not None:
        parts.append(f"{'>' if strict else '>='} {minimum:g}")
    if maximum is not None:
        parts.append(f"<= {maximum:g}")
    if not parts:
        return "finite real numbers" if finite else "real numbers"
    return "finite and " + " and ".join(parts) if finite else " and ".join(parts)


def finite_scalar(name, value, *, allowed=None):
    """Return a finite float."""
    arr = real_array(name, value, ndim=0, allowed=allowed)
    return float(arr)


def positive_scalar(name, value, *, allowed=None):
    """Return a finite float > 0."""
    return float(real_array(name, value, minimum=0.0, strict=True, ndim=0, allowed=allowed))


def nonnegative_scalar(name, value, *, allowed=None):
    """Return a finite float >= 0."""
    return float(real_array(name, value, minimum=0.0, ndim=0, allowed=allowed))


def integer(name, value, *, minimum=None, maximum=None):
    """Return an int; floats with integral values are refused (they hide mistakes), and so are booleans."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (numbers.Integral, np.integer)):
        shown = repr(value) if not isinstance(value, numbers.Integral) or abs(value) < 10**30 else "a huge integer"
        raise TypeError(f"{name} must be an integer; got {shown} of type {type(value).__name__}")
    value = int(value)
    low = minimum is not None and value < minimum
    if low or (maximum is not None and value > maximum):
        bounds = f">= {minimum}" if low else f"<= {maximum}"
        if minimum is not None and maximum is not None:
            bounds += f" (allowed {minimum}..{maximum})"
        shown = str(value) if abs(value) < 10**30 else f"about {float(value):.3g}"
        raise ValueError(f"{name} must be an integer {bounds}; got {shown}")
    return value


def choice(name, value, options):
    """Return ``value`` if it is one of ``options``."""
    if all(isinstance(o, str) for o in options):
        ok = isinstance(value, str) and value in options
    else:
        try:
            ok = not isinstance(value, (bool, np.bool_, np.ndarray)) and value in options
        except (TypeError, ValueError):
            ok = False
    if not ok:
        raise ValueError(f"{name} must be one of {', '.join(repr(o) for o in options)}; got {value!r}")
    return value


def flag(name, value):
    """A yes/no option: ``True`` or ``False`` (numpy booleans too); anything else is a TypeError."""
    if not isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} must be True or False; got {value!r} of type {type(value).__name__}")
    return bool(value)


def text(name, value, *, optional=True):
    """A name (str), or None when ``optional``."""
    if value is None and optional:
        return None
    if not isinstance(value, str):
        raise TypeError(f"{name} must be a string{' or None' if optional else ''}; got {value!r} of type "
                        f"{type(value).__name__}")
    return value


def seed(value, name="seed"):
    """A random seed: None, an integer >= 0, a numpy ``SeedSequence`` or ``Generator`` (returned as given)."""
    if value is None or isinstance(value, (np.random.Generator, np.random.SeedSequence)):
        return value
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (numbers.Integral, np.integer)):
        raise TypeError(f"{name} must be None, an integer >= 0 or a numpy.random.Generator; got {value!r} of "
                        f"type {type(value).__name__}")
    return integer(name, value, minimum=0)


def complex_scalar(name, value, *, nonzero=False, allowed=None):
    """A finite complex number (not a bool, a string or an array)."""
    what = allowed or ("a finite, nonzero complex number" if nonzero else "a finite complex number")
    if isinstance(value, (bool, np.bool_, str, bytes)) or not isinstance(value, (numbers.Number, np.number)):
        raise TypeError(f"{name} must be {what}; got {value!r} of type {type(value).__name__}")
    z = complex(value)
    if not np.isfinite(z) or (nonzero and z == 0):
        raise ValueError(f"{name} must be {what}; got {value!r}")
    return z


#: Smallest and largest relative tolerance of the root refinements: below 1e-15 the iteration only meets the
#: round-off of double precision (and spins to its iteration limit), above 0.1 the answer is a guess.
TOLERANCE_RANGE = (1e-15, 0.1)


def tolerance(name, value):
    """A (relative) tolerance of an iterative refinement, within :data:`TOLERANCE_RANGE`."""
    lo, hi = TOLERANCE_RANGE
    return float(real_array(name, value, minimum=lo, maximum=hi, ndim=0,
                            allowed=f"a tolerance within {lo:g}..{hi:g} (below {lo:g} is round-off of double "
                                    "precision, above it a guess)"))


def scalar_or_pair(name, value, check):
    """A parameter given once (both modes alike) or as a pair (first, second), each checked by ``check``.

    Used for the structural parameters of the cos and sin modes of split modes (report 001,
    eq. (37)) or of a bending and a torsion mode.
    """
    if np.ndim(value) == 0:
        v = check(name, value)
        return np.array([v, v])
    if np.shape(value) != (2,):
        raise ValueError(f"{name} must be a scalar or a pair (first, second) -- for the cos and sin modes of "
                         f"split modes, report 001 eq. (37), or two modes; got shape {np.shape(value)}")
    return np.array([check(f"{name}[{i}]", value[i]) for i in range(2)])


def complex_array(name, value):
    """Return ``value`` as a finite complex ndarray (airforce coefficients A_R + i A_I, ...)."""
    arr = _numeric(name, value, "(complex) numbers", "(complex) numbers", "a (complex) number or array")
    if arr.dtype == object or not np.issubdtype(arr.dtype, np.number):
        raise TypeError(f"{name} must be (complex) numbers; got {value!r}")
    arr = arr.astype(complex)
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite; got {_show(value)}")
    return arr


def _what(value):
    """'the class X', 'None', or 'a X' for an error message about a wrong kind of object."""
    if isinstance(value, type):
        return f"the class {value.__name__} itself (create an instance)"
    if value is None:
        return "None"
    return f"{value!r} of type {type(value).__name__}" if len(repr(value)) < 80 else f"a {type(value).__name__}"


def aero_model(aero, name="aero"):
    """An aerodynamic model: an instance with ``coefficients(k, beta, axis)`` (not the class itself)."""
    if isinstance(aero, type):
        raise TypeError(f"{name} must be an aerodynamic model instance, e.g. {aero.__name__}(...) "
                        f"(WhiteheadCascade(gap_chord=1.0, stagger_deg=45.0), IsolatedAirfoil()); got the class "
                        f"{aero.__name__} itself")
    if not callable(getattr(aero, "coefficients", None)):
        raise TypeError(f"{name} must be an aerodynamic model with a coefficients(k, beta, axis) method "
                        f"(WhiteheadCascade, IsolatedAirfoil, TabulatedAero, ...); got {aero!r}")
    return aero


#: The reduced-frequency grid of the traveling-wave flutter scans when none is given (above the low-frequency tail).
DEFAULT_K = np.geomspace(0.02, 3.0, 100)
#: Most points of a scan grid (k, or n_scan speeds): the crossings are refined between grid points.
MAX_GRID_POINTS = 100_000
#: Every k scan reaches down to K_FLOOR on a sparse logarithmic tail below its grid (TAIL_PER_DECADE points per
#: decade): a wave whose steady loads are out of phase with its motion (A(0+, beta) complex) can flutter at a
#: frequency far below any grid a user has in mind, next to its zero-frequency limit (docs/theory.md (K2)).
K_FLOOR = 1e-8
TAIL_PER_DECADE = 2


def low_frequency_tail(k_min, aero=None):
    """The points of the low-frequency tail below ``k_min`` (sorted; empty when k_min <= K_FLOOR or when ``aero``
    gives no finite coefficients at K_FLOOR, e.g. a table that starts above it: a RuntimeWarning says so)."""
    if not k_min > K_FLOOR * 1.5:
        return np.empty(0)
    if aero is not None:
        try:
            with np.errstate(all="ignore"):
                ok = np.all(np.isfinite(aero.coefficients(np.array([K_FLOOR]), 0.0)))
        except (ValueError, ArithmeticError):
            ok = False
        if not ok:
            warnings.warn(f"flutter below k = {k_min:.4g} not checked: {aero!r} gives no coefficients at "
                          f"k = {K_FLOOR:g} (the scans follow every wave down to k -> 0, where a wave whose steady "
                          "loads lag its motion can flutter)", RuntimeWarning, stacklevel=user_stacklevel())
            return np.empty(0)
    n = max(2, math.ceil(TAIL_PER_DECADE * math.log10(k_min / K_FLOOR)) + 1)
    return np.geomspace(K_FLOOR, k_min, n)[:-1]


def k_grid(k, name="k", aero=None, beta=None, tail=True):
    """A 1-d grid of reduced frequencies > 0 with at least two points, returned sorted, and below its lowest point
    (``tail``) the low-frequency tail down to K_FLOOR (:func:`low_frequency_tail`). None: DEFAULT_K.

    With ``aero`` and ``beta`` the default grid closes in on every acoustic resonance of the waves
    ``beta`` that the model reports (``aero.acoustic_resonances``; a compressible row): narrow bands of
    negative aerodynamic damping live next to them, narrower than DEFAULT_K's step
    (``rotor_ss.resonance.resonance_refined_grid``, docs/theory.md section 7, "Through the chain").
    """
    if k is None:
        if aero is not None and beta is not None and getattr(aero, "acoustic_resonances", None) is not None:
            from .resonance import resonance_refined_grid
            k = resonance_refined_grid(aero, beta, (DEFAULT_K[0], DEFAULT_K[-1]), DEFAULT_K.size)
        else:
            k = DEFAULT_K.copy()
    else:
        k = real_array(name, k, minimum=K_FLOOR, ndim=1,
                       allowed=f"a 1-d grid of finite reduced frequencies omega b / V >= {K_FLOOR:g} (the scans "
                               "reach down to it anyway)")
        k = np.unique(k)
        if k.size > MAX_GRID_POINTS:
            raise WorkLimitError(f"{name} holds {k.size} reduced frequencies, more than {MAX_GRID_POINTS} (each is "
                                 "a coefficient evaluation and an eigenvalue problem per wave); the crossings are "
                                 "refined between grid points, so a grid of about 100 points is enough")
        if k.size < 2:
            raise ValueError(f"{name} must hold at least two distinct reduced frequencies to bracket a flutter "
                             f"point; got {k!r}")
    return np.concatenate([low_frequency_tail(k[0], aero), k]) if tail else k


def n_blades_of_wave_analysis(n_blades):
    """N >= 3 for the traveling-wave analyses of report 001 (None allowed)."""
    return None if n_blades is None else integer("n_blades", n_blades, minimum=3)


def interblade_phases(beta, n_blades=None, name="beta"):
    """Interblade phase angles (radians) as a 1-d array, or 2 pi r / N for r = 0..N-1 when ``beta`` is None."""
    if beta is None:
        if n_blades is None:
            raise ValueError(f"give {name} (interblade phase angles, radians) or n_blades")
        n = integer("n_blades", n_blades, minimum=3)
        return 2.0 * np.pi * np.arange(n) / n
    beta = real_array(name, beta, ndim=(0, 1), allowed="finite interblade phase angles (radians)")
    return np.atleast_1d(beta)


#: Largest reduced velocity U / (omega_0 b) accepted. Real blade rows have u_bar of order 1 to 100; beyond 1e6
#: the airloads (~u_bar^2) would overflow or swamp the structure by more than the round-off of the eigenvalues.
MAX_U_BAR = 1e6
#: Smallest upper end of a u_bar search range: below it the airloads are below the round-off of the structure
#: and the scan would meet the transient fit only far beyond its range (k = gamma / u_bar > 1e6).
MIN_U_BAR_MAX = 1e-6
#: Range of the reference frequency omega_0 in rad/s (blade frequencies lie between about 1 and 1e5 rad/s).
OMEGA_0_RANGE = (1e-6, 1e9)


def check_u_bar(value, name="u_bar"):
    """Reduced velocities 0 <= u_bar = U / (omega_0 b) <= MAX_U_BAR (array or scalar), as a float ndarray."""
    return real_array(name, value, minimum=0.0, maximum=MAX_U_BAR,
                      allowed=f"finite, >= 0 and <= {MAX_U_BAR:g} (reduced velocity U / (omega_0 b), of order "
                              "1-100 for blade rows)")


def frequency_grid(omega, name="omega", allowed="finite and >= 0 (forcing frequencies omega / omega_0)",
                   positive=False):
    """A strictly increasing 1-d grid of forcing frequencies >= 0 with at least one point (a frequency response
    whose peaks are read between neighbours; ``positive``: > 0): an unsorted grid is refused, not sorted, so that
    the result's rows stay in the order the caller gave."""
    w = np.atleast_1d(real_array(name, omega, minimum=0.0, strict=positive, ndim=(0, 1), allowed=allowed))
    if w.size == 0:
        raise ValueError(f"{name} must hold at least one forcing frequency; got an empty array")
    bad = np.flatnonzero(np.diff(w) <= 0)
    if bad.size:
        raise ValueError(f"{name} must be a strictly increasing frequency grid (the peaks are found between "
                         f"neighbours); {name}[{bad[0] + 1}] = {w[bad[0] + 1]:g} does not exceed {name}[{bad[0]}] = "
                         f"{w[bad[0]]:g}: give numpy.unique({name})")
    return w


def check_omega_0(omega_0):
    """The reference frequency omega_0 (rad/s) of a model in physical time, within OMEGA_0_RANGE."""
    lo, hi = OMEGA_0_RANGE
    return float(real_array("omega_0", omega_0, minimum=lo, maximum=hi, ndim=0,
                            allowed=f"a reference frequency in rad/s within {lo:g}..{hi:g}"))


def check_rotor(value, name="rotor"):
    """A :class:`rotor_ss.Rotor`."""
    from .rotor import Rotor
    if not isinstance(value, Rotor):
        raise TypeError(f"{name} must be a rotor_ss.Rotor (e.g. Rotor(9, inertia_ratio=86.2, elastic_axis=0.5)); "
                        f"got {_what(value)}")
    return value


def check_fit(value, name="fit"):
    """A :class:`rotor_ss.TransientAero` (transient coefficients)."""
    from .transient import TransientAero
    if not isinstance(value, TransientAero):
        hint = ""
        if not isinstance(value, type) and callable(getattr(value, "coefficients", None)):
            hint = (" -- an aerodynamic model gives exact coefficients; make its transient fit first, "
                    "rotor_ss.fit_transient(aero, rotor_ss.interblade_phase_angles(N), axis=...)")
        raise TypeError(f"{name} must be a rotor_ss.TransientAero (transient coefficients, e.g. from fit_transient "
                        f"or TransientAero.from_table); got {_what(value)}{hint}")
    return value

def check_u_bar_range(u_bar_range, infinite_max=False):
    """(u_min, u_max) with MIN_U_BAR_MAX <= u_max > u_min >= 0, u_max <= MAX_U_BAR; ``infinite_max`` lets
    u_max be inf (no upper limit: the neutral points of a k scan)."""
    top = "inf" if infinite_max else f"{MAX_U_BAR:g}"
    allowed = (f"(u_min, u_max) with {MIN_U_BAR_MAX:g} <= u_max <= {top} and 0 <= u_min < u_max (reduced "
               "velocities U / (omega_0 b))")
    rng = real_array("u_bar_range", u_bar_range, minimum=0.0, ndim=1, finite=not infinite_max, allowed=allowed)
    if rng.size != 2 or not np.isfinite(rng[0]) or not rng[1] > rng[0] or rng[0] > MAX_U_BAR:
        raise ValueError(f"u_bar_range must be {allowed}; got {u_bar_range!r}")
    if rng[1] < MIN_U_BAR_MAX:
        raise ValueError(f"u_bar_range must be {allowed}; got {u_bar_range!r}: below u_bar = {MIN_U_BAR_MAX:g} the "
                         "airloads (~u_bar^2) are below the round-off of the structure's, nothing can be decided")
    if not infinite_max and rng[1] > MAX_U_BAR:
        raise ValueError(f"u_bar_range must be {allowed}; got {u_bar_range!r}")
    return float(rng[0]), float(rng[1])


#: The elastic axis eta (fraction of chord aft of the leading edge) accepted: one chord beyond either edge.
#: The transfer formulas after thesis (2-33) hold for any eta, but a typical section pitches about a point of
#: its chord (0 <= eta <= 1); more than a quarter chord off it (AXIS_WARN) is warned (likely a unit or reference
#: mistake), farther out than a chord it is no blade section.
AXIS_RANGE = (-1.0, 2.0)
AXIS_WARN = (-0.25, 1.25)


def check_axis(value, name="elastic_axis"):
    """An elastic-axis location eta (fraction of chord aft of the leading edge), within AXIS_RANGE.

    0 <= eta <= 1 (on the chord) is the usual place; a little off the chord is accepted silently, more than a
    quarter chord off it with a :class:`~rotor_ss.UnitWarning`; beyond one chord refused (50 looks like percent:
    give 0.5).
    """
    lo, hi = AXIS_RANGE
    allowed = (f"a fraction of chord aft of the leading edge within {lo:g}..{hi:g} (0 = leading edge, 0.5 = "
               "midchord, 1 = trailing edge; an elastic axis lies on or near the chord)")
    arr = real_array(name, value, ndim=0, allowed=allowed)
    eta = float(arr)
    if not lo <= eta <= hi:
        hint = f"; {eta:g} looks like percent of chord: give {eta / 100:g}" if 1.0 < eta <= 100.0 else ""
        raise ValueError(f"{name} must be {allowed}; got {value!r}{hint}")
    if not AXIS_WARN[0] <= eta <= AXIS_WARN[1]:
        where = "ahead of the leading edge" if eta < 0 else "behind the trailing edge"
        warnings.warn(f"{name} = {eta:g} lies far off the chord ({where}): eta is a fraction of chord aft of the "
                      "leading edge, 0..1 on the blade (0.5 = midchord); is that the axis you meant?", UnitWarning,
                      stacklevel=user_stacklevel())
    return eta


def axis_of(rotor, aero):
    """The axis eta an analysis of ``rotor`` evaluates an aerodynamic model about: one owner, the rotor.

    ``rotor.elastic_axis`` when the rotor gives one; otherwise the axis the coefficient set is given about
    (a ``TransientAero`` fit's or a ``TabulatedAero`` table's ``.axis``). A model that computes any axis
    (Whitehead, Theodorsen, a subsonic cascade) has no axis of its own: then the rotor must give it.

    Raises
    ------
    ValueError
        If neither gives an axis (naming ``Rotor(..., elastic_axis=...)``).
    """
    if rotor.elastic_axis is not None:
        return rotor.elastic_axis
    from .aero import TabulatedAero
    from .transient import TransientAero
    if isinstance(aero, (TransientAero, TabulatedAero)):
        return aero.axis
    raise ValueError(f"the elastic axis is not given: {type(aero).__name__} computes coefficients about any axis, "
                     "so give it with the structure, Rotor(..., elastic_axis=eta) (eta = fraction of chord aft of "
                     "the leading edge, 0.5 = midchord)")


def check_beta(value, name="beta", ndim=None):
    """Interblade phase angles in radians, finite (a float ndarray); degree-looking values warn (UnitWarning)."""
    return real_array(name, value, ndim=ndim, unit="rad",
                      allowed="finite interblade phase angles in radians (2 pi r / N)")


def check_timepts(timepts, name="timepts"):
    """Times of a simulation: a 1-d array of at least two finite times, strictly increasing, from t >= 0.

    python-control starts the response at ``timepts[0]``: an impulse or an initial state is applied there,
    so a negative first time would put it before t = 0.
    """
    t = real_array(name, timepts, ndim=1, allowed="a 1-d array of finite, increasing times >= 0")
    if t.size < 2:
        raise ValueError(f"{name} must hold at least 2 times; got {t.size}")
    if t[0] < 0:
        raise ValueError(f"{name} must start at a time >= 0 (the impulse or initial state is applied at "
                         f"timepts[0]); got timepts[0] = {t[0]:g}")
    bad = np.flatnonzero(np.diff(t) <= 0)
    if bad.size:
        raise ValueError(f"{name} must be strictly increasing; timepts[{bad[0] + 1}] = {t[bad[0] + 1]:g} does not "
                         f"exceed timepts[{bad[0]}] = {t[bad[0]]:g}")
    return t


# ------------------------------------------------------------------ work estimates
class WorkLimitError(ValueError):
    """An analysis would take longer or need more memory than the limits of :func:`work_limits` allow.

    The message gives the estimate and how to proceed (a smaller problem, another route, or raising the
    limits with ``rotor_ss.work_limits``). A ``ValueError``: the input asked for too much.
    """


#: Default limits: estimated seconds of computation and bytes of memory of one call.
DEFAULT_SECONDS = 120.0
DEFAULT_MEMORY = 4e9
#: Floating-point operations per second assumed by the estimates (one core of numpy's LAPACK) and the cost of
#: one small batched eigenvalue or linear problem beyond its flops (the loop overhead), in seconds.
FLOP_RATE = 1e9
CALL_OVERHEAD = 2e-5

_LIMITS = contextvars.ContextVar("rotor_ss_work_limits", default=(DEFAULT_SECONDS, DEFAULT_MEMORY))


@contextlib.contextmanager
def work_limits(seconds=None, memory_gb=None):
    """Change the work limits beyond which the analyses refuse to start (a context manager).

    Every analysis that can grow without bound (many blades, long grids of u_bar, k, frequencies or
    times, many Monte Carlo samples) estimates its work first -- floating-point operations (e.g. the state
    dimension cubed times the number of eigenvalue problems) and memory -- and raises
    :class:`WorkLimitError` beyond the limits, by default about 2 minutes and 4 GB.

    Parameters
    ----------
    seconds : float, optional
        Largest estimated computing time of one call (at ``FLOP_RATE`` operations per second).
    memory_gb : float, optional
        Largest estimated memory of one call, in GB (1e9 bytes).

    Examples
    --------
    >>> import rotor_ss as rs
    >>> with rs.work_limits(seconds=3600, memory_gb=16):        # doctest: +SKIP
    ...     res = rs.find_flutter(big_rotor, fit)
    """
    old_s, old_m = _LIMITS.get()
    new_s = old_s if seconds is None else positive_scalar("seconds", seconds)
    new_m = old_m if memory_gb is None else 1e9 * positive_scalar("memory_gb", memory_gb)
    token = _LIMITS.set((new_s, new_m))
    try:
        yield
    finally:
        _LIMITS.reset(token)


def check_work(what, *, flops=0.0, memory=0.0, calls=0.0, advice=""):
    """Refuse (WorkLimitError) a computation whose estimate exceeds the limits of :func:`work_limits`.

    Parameters
    ----------
    what : str
        The computation, for the message (e.g. "find_flutter: 41 eigenvalue problems of 45 states").
    flops : float
        Estimated floating-point operations.
    memory : float
        Estimated peak memory in bytes.
    calls : float
        Number of small problems solved (each costs ``CALL_OVERHEAD`` seconds beyond its flops).
    advice : str
        How to proceed with less work.

    Returns
    -------
    float
        The estimated seconds.
    """
    seconds = float(flops) / FLOP_RATE + float(calls) * CALL_OVERHEAD
    max_s, max_m = _LIMITS.get()
    if seconds > max_s or memory > max_m:
        parts = []
        if seconds > max_s:
            parts.append(f"about {_duration(seconds)} of computing (limit {_duration(max_s)})")
        if memory > max_m:
            parts.append(f"about {memory / 1e9:.3g} GB of memory (limit {max_m / 1e9:.3g} GB)")
        raise WorkLimitError(f"{what} needs {' and '.join(parts)}; {advice + '; ' if advice else ''}or raise the "
                             "limits: with rotor_ss.work_limits(seconds=..., memory_gb=...): ...")
    return seconds


def _duration(seconds):
    if seconds < 120:
        return f"{seconds:.3g} s"
    if seconds < 7200:
        return f"{seconds / 60:.3g} min"
    if seconds < 3e7:
        return f"{seconds / 3600:.3g} h"
    return f"{seconds / 3.15e7:.3g} years"


def check_eig_work(what, n, count=1, *, complex_values=False, vectors=False, extra_memory=0.0, advice=""):
    """:func:`check_work` for ``count`` dense eigenvalue problems of size ``n`` (batched).

    About 10 n^3 operations each (25 n^3 with eigenvectors), and the stacked matrices, their copies and the
    results in memory.
    """
    n = float(n)
    count = float(count)
    flops = count * (25.0 if vectors else 10.0) * n ** 3 * (4.0 if complex_values else 1.0)
    item = 16.0 if complex_values else 8.0
    memory = count * n * n * (item * 2 + (32.0 if vectors else 0.0)) + extra_memory
    return check_work(what, flops=flops, memory=memory, calls=count, advice=advice)


#: Most (k, beta) points of exact coefficients one analysis evaluates: a cascade's coefficients cost about
#: 0.5 ms per point (Whitehead, s/c = 1), so 200000 points are about two minutes.
MAX_COEFFICIENT_POINTS = 200_000


def check_coefficient_points(what, n_k, n_beta=1):
    """Refuse (WorkLimitError) an analysis needing more than MAX_COEFFICIENT_POINTS exact coefficients."""
    count = float(n_k) * float(n_beta)
    if count > MAX_COEFFICIENT_POINTS:
        raise WorkLimitError(f"{what} needs the aerodynamic coefficients at {count:.4g} (k, beta) points "
                             f"({n_k:.0f} k x {n_beta:.0f} beta), more than {MAX_COEFFICIENT_POINTS} (a cascade's cost "
                             "about 0.5 ms each); use a coarser grid (crossings are refined between grid points) or "
                             "fewer interblade phase angles")
