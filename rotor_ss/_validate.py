"""Validation of user input at the public boundary.

One helper per kind of parameter; each raises ``ValueError`` or ``TypeError``
naming the parameter, the offending value and what is allowed. Inner
functions trust their inputs.
"""

from __future__ import annotations

import numbers

import numpy as np

__all__ = [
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
    "check_rotor",
    "check_fit",
]


def _show(value, limit=6):
    """Short text of a value for an error message."""
    arr = np.asarray(value)
    if arr.ndim == 0 or arr.size <= limit:
        return repr(value) if arr.ndim == 0 else np.array2string(arr, precision=6)
    return f"array of shape {arr.shape}"


def real_array(name, value, *, minimum=None, strict=False, maximum=None,
               finite=True, ndim=None, allowed=None):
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
    """
    if isinstance(value, (str, bytes)):
        raise TypeError(f"{name} must be a real number or array of real numbers; got {value!r}")
    try:
        arr = np.asarray(value)
    except Exception as exc:  # ragged lists and similar
        raise ValueError(f"{name} must be a real number or array; got {value!r}") from exc
    if arr.dtype == bool:                 # True is not a number (it hides a mistaken argument)
        raise TypeError(f"{name} must be real numbers, not booleans; got {_show(value)}")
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
    what = allowed or _bounds_text(minimum, strict, maximum, finite)
    if finite and not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite ({what}); got {_show(value)}")
    if minimum is not None:
        bad = arr <= minimum if strict else arr < minimum
        if np.any(bad):
            raise ValueError(f"{name} must be {what}; got {_show(value)}")
    if maximum is not None and np.any(arr > maximum):
        raise ValueError(f"{name} must be {what}; got {_show(value)}")
    return arr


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
    """Return an int; floats with integral values are refused (they hide mistakes)."""
    if isinstance(value, bool) or not isinstance(value, (numbers.Integral, np.integer)):
        raise TypeError(f"{name} must be an integer; got {value!r} of type {type(value).__name__}")
    value = int(value)
    if minimum is not None and value < minimum:
        raise ValueError(f"{name} must be an integer >= {minimum}; got {value}")
    if maximum is not None and value > maximum:
        raise ValueError(f"{name} must be an integer <= {maximum}; got {value}")
    return value


def choice(name, value, options):
    """Return ``value`` if it is one of ``options``."""
    if value not in options:
        raise ValueError(f"{name} must be one of {', '.join(repr(o) for o in options)}; got {value!r}")
    return value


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
    if isinstance(value, (str, bytes)):
        raise TypeError(f"{name} must be (complex) numbers; got {value!r}")
    arr = np.asarray(value)
    if arr.dtype == object or not np.issubdtype(arr.dtype, np.number):
        raise TypeError(f"{name} must be (complex) numbers; got {value!r}")
    arr = arr.astype(complex)
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite; got {_show(value)}")
    return arr


def aero_model(aero, name="aero"):
    """An aerodynamic model: anything with ``coefficients(k, beta, axis)``."""
    if not callable(getattr(aero, "coefficients", None)):
        raise TypeError(f"{name} must be an aerodynamic model with a coefficients(k, beta, axis) method "
                        f"(WhiteheadCascade, IsolatedAirfoil, TabulatedAero, ...); got {aero!r}")
    return aero


#: The reduced-frequency grid of the traveling-wave flutter scans when none is given.
DEFAULT_K = np.geomspace(0.02, 3.0, 100)


def k_grid(k, name="k", aero=None, beta=None):
    """A 1-d grid of reduced frequencies > 0 with at least two points, returned sorted (None: DEFAULT_K).

    With ``aero`` and ``beta`` the default grid closes in on every acoustic resonance of the waves
    ``beta`` that the model reports (``aero.acoustic_resonances``; a compressible row): narrow bands of
    negative aerodynamic damping live next to them, narrower than DEFAULT_K's step
    (``rotor_ss.resonance.resonance_refined_grid``, docs/theory.md section 7, "Through the chain").
    """
    if k is None:
        if aero is not None and beta is not None and getattr(aero, "acoustic_resonances", None) is not None:
            from .resonance import resonance_refined_grid
            return resonance_refined_grid(aero, beta, (DEFAULT_K[0], DEFAULT_K[-1]), DEFAULT_K.size)
        return DEFAULT_K.copy()
    k = real_array(name, k, minimum=0.0, strict=True, ndim=1,
                   allowed="a 1-d grid of finite reduced frequencies omega b / V > 0")
    k = np.unique(k)
    if k.size < 2:
        raise ValueError(f"{name} must hold at least two distinct reduced frequencies to bracket a flutter "
                         f"point; got {k!r}")
    return k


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


def check_u_bar(value, name="u_bar"):
    """Reduced velocities u_bar = U / (omega_0 b) >= 0 (array or scalar), as a float ndarray."""
    return real_array(name, value, minimum=0.0, allowed="finite and >= 0 (reduced velocity U / (omega_0 b))")


def check_omega_0(omega_0):
    """The reference frequency omega_0 (rad/s) of a model in physical time, a finite float > 0."""
    return positive_scalar("omega_0", omega_0, allowed="finite and > 0 (reference frequency, rad/s)")


def check_rotor(value, name="rotor"):
    """A :class:`rotor_ss.Rotor`."""
    from .rotor import Rotor
    if not isinstance(value, Rotor):
        raise TypeError(f"{name} must be a rotor_ss.Rotor; got {type(value).__name__}")
    return value


def check_fit(value, name="fit"):
    """A :class:`rotor_ss.TransientAero` (transient coefficients)."""
    from .transient import TransientAero
    if not isinstance(value, TransientAero):
        raise TypeError(f"{name} must be a rotor_ss.TransientAero (transient coefficients, e.g. from fit_transient "
                        f"or TransientAero.from_table); got {type(value).__name__}")
    return value

def check_u_bar_range(u_bar_range, infinite_max=False):
    """(u_min, u_max) with u_max > u_min >= 0; ``infinite_max`` lets u_max be inf (no upper limit)."""
    allowed = "(u_min, u_max), reduced velocities >= 0" + (" (u_max may be inf)" if infinite_max else ", finite")
    rng = real_array("u_bar_range", u_bar_range, minimum=0.0, ndim=1, finite=not infinite_max, allowed=allowed)
    if rng.size != 2 or not np.isfinite(rng[0]) or not rng[1] > rng[0]:
        raise ValueError(f"u_bar_range must be (u_min, u_max) with u_max > u_min >= 0, u_min finite; "
                         f"got {u_bar_range!r}")
    return float(rng[0]), float(rng[1])


def check_axis(value, name="elastic_axis"):
    """An elastic-axis location eta (fraction of chord aft of the leading edge), a finite float."""
    return float(real_array(name, value, ndim=0, allowed="a finite fraction of chord aft of the leading edge "
                                                         "(0 = leading edge, 0.5 = midchord)"))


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
