"""Wake and inlet-distortion forcing of a blade row: engine order -> (beta, k), gust loads, the quasi-steady map.

n upstream obstructions (stator vanes, struts) or an inlet distortion of n cycles per revolution, fixed in
space, are met by the rotating blades n times per revolution. Blade j, at theta_j = 2 pi j / N on the disk
and theta_bar_j = theta_j - Omega t in space (thesis (4-4)), meets the pattern w(theta_bar) =
Re[w0 exp(-i n theta_bar)] (any real pattern of n cycles, its phase in w0) as

    w_j(t) = Re[w0 exp(i (n Omega t - n theta_j))]                                        (docs/theory.md (W1))

(every harmonic is written exp(+i omega t)), i.e. the forcing frequency and interblade phase angle

    omega = n Omega,    beta = -2 pi n / N  (mod 2 pi, taken in (-pi, pi])               (W2)

exactly as the quasi-steady engine-order moment of thesis (4-3)-(4-9): T_j {1, -i} f_bar =
f_bar exp(-i n theta_j) (:func:`~rotor_ss.multiblade.engine_order_matrix`), a backward traveling wave for
n mod N < N / 2, aliased to the nodal diameter of (4-11), (4-12) and Table 8
(:func:`~rotor_ss.multiblade.aliased_nodal_diameter`), forward when aliasing reverses it. In the gust
convention of the aerodynamic models (upwash w0 exp(i(omega t - k x / b)) on blade 0, x from midchord, blade j
meeting it with phase exp(i j beta)) the wake is the gust of that beta at

    k = omega b / U = n Omega b / U = n / (v (R / b)),    v = U / (Omega R)               (W3)

U the speed of the flow relative to the blade section at radius R. The thesis's (4-2) takes U = Omega R
(v = 1): then a blade travels pi / k = pi R / (n b) semichords per half-cycle and (4-2), R / b >= 20 n / pi,
is k <= pi / 20. In the nondimensional time tau = omega_0 t of the blade models, omega / omega_0 = k u_bar.

Loads (nondimensional as the blade equations (3-11): moment per pi rho b^4 omega_0^2, lift per
pi rho b^3 omega_0^2) of an upwash w0 = U w_hat at midchord of blade 0:

    m_j* = 2 u_bar^2 w_hat G_M(k, beta) exp(i j beta),   f_j* = 2 u_bar^2 w_hat G_L(k, beta) exp(i j beta)   (W4)

(l = 2 pi rho U b w0 G_L, m / b = 2 pi rho U b w0 G_M, DESIGN.md). w_hat = w0 / U is the flow-angle
fluctuation in radians (small angles). The quasi-steady forcing is the same gust frozen, k -> 0 at the same
beta: f_bar = 2 u_bar^2 w_hat G_M(0, beta) in (4-8), the steady moment of an incidence change w_hat with the
blade-to-blade phase beta (G(0, beta) = [A_B, A_D](0, beta)). The unsteady-to-quasi-steady ratio

    rho(n, R / b) = G_M(k, beta) / G_M(0, beta),    k and beta from (W2), (W3)             (W5)

is the quasi-steady assumption as a number: for torsion blades the gust-forced response is exactly rho times
the quasi-steady one at every frequency (the forcing vectors differ by that factor only), tuned or mistuned.

Nothing here imports matplotlib.
"""

from __future__ import annotations

import numbers
import warnings
from dataclasses import dataclass

import numpy as np

from ._frozen import freeze
from ._validate import choice, integer, positive_scalar, real_array, user_stacklevel
from ._warnings import UnitWarning
from .aero.base import check_axis, require_gust_model
from .multiblade import aliased_nodal_diameter

__all__ = [
    "FORCING_MODELS",
    "WakeExcitation",
    "wake_excitation",
    "GustForcing",
    "gust_forcing",
    "QuasiSteadyMap",
    "quasi_steady_map",
]

TWO_PI = 2.0 * np.pi

#: The forcing models of :func:`~rotor_ss.engine_order_response` and the ``forced`` command.
FORCING_MODELS = ("quasi-steady", "gust")

#: Most frequencies x phase angles one gust-load evaluation may ask of an exact model (a few seconds).
MAX_GUST_POINTS = 200_000


def _direction(sign):
    return {1: "backward", -1: "forward", 0: "standing"}[sign]


def _signed_beta(n_blades, engine_order):
    """beta = -2 pi n / N reduced to (-pi, pi] (W2)."""
    m = (-engine_order) % n_blades
    beta = TWO_PI * m / n_blades
    return beta - TWO_PI if 2 * m > n_blades else beta


def check_forcing_model(forcing_model):
    """Validate the name of a forcing model ("quasi-steady" or "gust")."""
    if not isinstance(forcing_model, str):
        raise TypeError(f"forcing_model must be one of {', '.join(repr(m) for m in FORCING_MODELS)}; got "
                        f"{forcing_model!r} of type {type(forcing_model).__name__}")
    return choice("forcing_model", forcing_model, FORCING_MODELS)


def _check_amplitude(name, value, allowed):
    """A finite real or complex number (booleans and strings refused), as a complex."""
    if isinstance(value, (bool, np.bool_, str, bytes)) or not isinstance(value, (numbers.Number, np.number)):
        if not (isinstance(value, np.ndarray) and value.ndim == 0 and value.dtype.kind in "iufc"):
            raise TypeError(f"{name} must be one number ({allowed}); got {value!r} of type {type(value).__name__}")
    z = complex(value)
    if not (np.isfinite(z.real) and np.isfinite(z.imag)):
        raise ValueError(f"{name} must be finite ({allowed}); got {value!r}")
    return z


# ------------------------------------------------------------------------------------ excitation
@dataclass(frozen=True)
class WakeExcitation:
    """Interblade phase angle and reduced frequency of an engine-order wake or distortion, (W1)-(W3).

    Attributes
    ----------
    n_blades : int
        N.
    engine_order : int
        n: the number of upstream obstructions, or the cycles per revolution of a distortion.
    interblade_phase : float
        beta = -2 pi n / N in (-pi, pi] (W2): the phase of blade j's forcing is j beta, as the quasi-steady
        engine-order pattern T {1, -i} of thesis (4-9).
    nodal_diameter : int
        The nodal diameter the engine order excites in a tuned rotor, (4-11), (4-12), Table 8.
    direction : str
        "backward" (0 < n mod N < N / 2, beta < 0), "forward" (aliased, beta > 0) or "standing".
    k : float or None
        Reduced frequency omega b / U of the passing (W3); None when no speed was given.
    radius_over_semichord : float or None
        R / b of the section.
    velocity_ratio : float
        v = U / (Omega R) of (W3) (1 in the thesis's (4-2)).
    """

    n_blades: int
    engine_order: int
    interblade_phase: float
    nodal_diameter: int
    direction: str
    k: float | None
    radius_over_semichord: float | None
    velocity_ratio: float

    @property
    def beta(self):
        """Alias of :attr:`interblade_phase` (radians), the argument of ``gust_coefficients``."""
        return self.interblade_phase

    @property
    def interblade_phase_deg(self):
        return float(np.rad2deg(self.interblade_phase))

    @property
    def wave_index(self):
        """r in 0..N-1 with beta = 2 pi r / N (mod 2 pi): the traveling wave of thesis (2-3)."""
        return (-self.engine_order) % self.n_blades

    @property
    def semichords_per_half_cycle(self):
        """pi / k: semichords the flow travels past a blade per half-cycle of the forcing (inf for k = 0)."""
        if self.k is None:
            return None
        return np.inf if self.k == 0 else float(np.pi / self.k)

    @property
    def quasi_steady_valid(self):
        """Whether (4-2) holds: at least 20 semichords per half-cycle (k <= pi / 20); None without a speed."""
        if self.k is None:
            return None
        return bool(self.k <= np.pi / 20.0 * (1 + 1e-12))

    def frequency(self, u_bar):
        """Forcing frequency omega / omega_0 = k u_bar of the passing at reduced velocity u_bar (W3)."""
        if self.k is None:
            raise ValueError("this excitation has no reduced frequency: give radius_over_semichord or "
                             "reduced_frequency to wake_excitation")
        u = float(real_array("u_bar", u_bar, minimum=0.0, ndim=0,
                             allowed="finite and >= 0 (reduced velocity U / (omega_0 b))"))
        return self.k * u


def wake_excitation(n_blades, engine_order, radius_over_semichord=None, reduced_frequency=None, velocity_ratio=1.0):
    """Interblade phase angle and reduced frequency of n upstream obstructions or an n-per-rev distortion, (W1)-(W3).

    omega = n Omega, beta = -2 pi n / N (the sign of the toolkit's engine-order matrix T of thesis (4-7),
    aliased as (4-12), Table 8), k = n / (v R / b) (docs/theory.md (W3); v = U / (Omega R) = 1 is the
    thesis's (4-2)).

    Parameters
    ----------
    n_blades : int
        N >= 1.
    engine_order : int
        n >= 0: the number of obstructions (vanes, struts) or the cycles per revolution of the distortion.
    radius_over_semichord : float, optional
        R / b of the section (> 0): gives k = n / (v R / b).
    reduced_frequency : float, optional
        k = n Omega b / U directly (>= 0), instead of R / b.
    velocity_ratio : float
        v = U / (Omega R) > 0, the relative flow speed over the blade speed (1 as in (4-2); a flow along the
        chord of a blade staggered xi from axial with axial inflow has v = 1 / sin xi).

    Returns
    -------
    WakeExcitation
    """
    N = integer("n_blades", n_blades, minimum=1)
    n = integer("engine_order", engine_order, minimum=0)
    v = positive_scalar("velocity_ratio", velocity_ratio,
                        allowed="finite and > 0 (U / (Omega R), relative flow speed over blade speed)")
    if radius_over_semichord is not None and reduced_frequency is not None:
        raise ValueError("give radius_over_semichord or reduced_frequency, not both")
    rb = None
    k = None
    if radius_over_semichord is not None:
        rb = positive_scalar("radius_over_semichord", radius_over_semichord,
                             allowed="finite and > 0 (radius of the section over its semichord)")
        k = n / (v * rb)
    elif reduced_frequency is not None:
        k = float(real_array("reduced_frequency", reduced_frequency, minimum=0.0, ndim=0,
                             allowed="finite and >= 0 (n Omega b / U)"))
    r, sign = aliased_nodal_diameter(N, n)
    return WakeExcitation(n_blades=N, engine_order=n, interblade_phase=_signed_beta(N, n), nodal_diameter=r,
                          direction=_direction(sign), k=k, radius_over_semichord=rb, velocity_ratio=v)


# --------------------------------------------------------------------------------------- forcing
@dataclass(frozen=True, eq=False)
class GustForcing:
    """A transverse gust (wake, distortion) of given amplitude and its exact aerodynamic model, (W4).

    Attributes
    ----------
    aero : gust model
        Anything with ``gust_coefficients(k, beta, axis)`` and its data (``WhiteheadCascade``,
        ``SubsonicCascade``, ``IsolatedAirfoil`` (Sears), ``TabulatedAero`` with a G table).
    upwash : complex
        w_hat = w0 / U, the upwash at blade 0's midchord over the flow speed (the flow-angle fluctuation in
        radians); complex for a phase relative to the forcing reference exp(i omega t).
    """

    aero: object
    upwash: complex

    @property
    def flow_angle_deg(self):
        """|w_hat| in degrees (the flow-angle fluctuation)."""
        return float(np.rad2deg(abs(self.upwash)))

    def coefficients(self, k, beta, axis):
        """w_hat [G_L, G_M](k, beta) about ``axis``: shape broadcast(k, beta) + (2,)."""
        return self.upwash * np.asarray(self.aero.gust_coefficients(k, beta, axis=axis), dtype=complex)

    def blade_loads(self, omega, u_bar, n_blades, engine_order, axis, n_dof=1, omega_0=None):
        """Nondimensional blade loads of (W4) at each forcing frequency, from the exact gust coefficients.

        Parameters
        ----------
        omega : ndarray (n_w,)
            Forcing frequencies n Omega / omega_0 (rad/s with ``omega_0``); k = omega / u_bar (/ omega_0).
        u_bar : float
            > 0.
        n_blades, engine_order : int
        axis : float
            Moment axis eta.
        n_dof : int
            1 (torsion: the moments m_j*) or 2 (bending-torsion: f_j*, m_j* interleaved per blade, the
            load order of :func:`~rotor_ss.cascade_ss`).

        Returns
        -------
        ndarray of complex (n_w, N n_dof)
        """
        w = np.asarray(omega, dtype=float)
        beta = _signed_beta(n_blades, engine_order)
        phase = np.exp(1j * beta * np.arange(n_blades))
        loads = self.pattern_loads(w, u_bar, n_blades, engine_order, axis, omega_0)[:, None, :] \
            * phase[None, :, None]                                                # (n_w, N, [L, M])
        if n_dof == 1:
            return loads[..., 1]
        return loads.reshape(w.size, 2 * n_blades)

    def pattern_loads(self, omega, u_bar, n_blades, engine_order, axis, omega_0=None):
        """Blade 0's loads [f_0*, m_0*] = 2 u_bar^2 w_hat [G_L, G_M](k, beta) at each frequency (n_w, 2), (W4);
        blade j carries them times exp(i j beta)."""
        w = np.atleast_1d(np.asarray(omega, dtype=float))
        if w.size > MAX_GUST_POINTS:
            raise ValueError(f"omega has {w.size} frequencies; the gust forcing evaluates the exact model at each "
                             f"and allows at most {MAX_GUST_POINTS}")
        scale = 1.0 if omega_0 is None else float(omega_0)
        k = w / (scale * u_bar)
        G = self.coefficients(k, _signed_beta(n_blades, engine_order), axis)     # (n_w, 2)
        if not np.all(np.isfinite(G)):
            raise ValueError(f"the gust model {self.aero!r} returned non-finite loads at some k in "
                             f"{k.min():.6g}..{k.max():.6g}")
        return 2.0 * u_bar ** 2 * G

    def quasi_steady_forcing(self, u_bar, n_blades, engine_order, axis):
        """f_bar of (4-8) that the same gust gives when frozen: 2 u_bar^2 w_hat G_M(0, beta) (W4)."""
        beta = _signed_beta(n_blades, engine_order)
        return complex(2.0 * u_bar ** 2 * self.coefficients(0.0, beta, axis)[1])

    def __repr__(self):
        return f"GustForcing(aero={self.aero!r}, upwash={self.upwash:.6g})"


#: A flow-angle fluctuation beyond this (radians, about 20 deg) is no small perturbation: likely degrees.
_LARGE_FLOW_ANGLE = 0.35


def gust_forcing(aero, upwash=None, flow_angle=None, flow_angle_deg=None):
    """A gust forcing: its exact aerodynamic model and its amplitude, given once as an upwash or a flow angle.

    Parameters
    ----------
    aero : gust model
        ``WhiteheadCascade``, ``SubsonicCascade``, ``IsolatedAirfoil`` (Sears), ``TabulatedAero`` with a G
        table; a transient fit or a table without gust data is refused (TypeError naming ``aero``).
    upwash : complex, optional
        w0 / U at blade 0's midchord (W4).
    flow_angle : float, optional
        The flow-angle fluctuation in radians (= w0 / U for small angles).
    flow_angle_deg : float, optional
        The same in degrees.

    Returns
    -------
    GustForcing
    """
    require_gust_model(aero, "aero")
    given = [(name, v) for name, v in (("upwash", upwash), ("flow_angle", flow_angle),
                                       ("flow_angle_deg", flow_angle_deg)) if v is not None]
    if len(given) != 1:
        raise ValueError("give the gust amplitude once: upwash (w0 / U), flow_angle (radians) or flow_angle_deg; "
                         f"got {', '.join(n for n, _ in given) or 'none'}")
    name, value = given[0]
    if name == "upwash":
        w = _check_amplitude("upwash", value, "w0 / U, finite, real or complex")
    else:
        real = "deg" not in name
        w = _check_amplitude(name, value, "a finite flow-angle fluctuation in " + ("radians" if real else "degrees"))
        if w.imag != 0:
            raise TypeError(f"{name} must be a real angle; got {value!r} (give a complex upwash for a phase)")
        if real and abs(w.real) > _LARGE_FLOW_ANGLE:         # linear gust theory: a few degrees at most
            warnings.warn(f"flow_angle = {w.real:g} is in radians ({np.rad2deg(w.real):g} deg) but looks like "
                          f"degrees: give radians (numpy.deg2rad) or flow_angle_deg", UnitWarning,
                          stacklevel=user_stacklevel())
        w = complex(w.real if real else np.deg2rad(w.real))
    if w == 0:
        raise ValueError(f"{name} must be nonzero (the gust amplitude); got {value!r}")
    return GustForcing(aero=aero, upwash=w)


def check_gust(gust, name="gust"):
    """A :class:`GustForcing` (from :func:`gust_forcing`)."""
    if not isinstance(gust, GustForcing):
        raise TypeError(f"{name} must be a rotor_ss.GustForcing (rotor_ss.gust_forcing(aero, upwash=...)); got "
                        f"{gust!r} of type {type(gust).__name__}")
    return gust


# --------------------------------------------------------------------------------- the (4-2) map
@dataclass(frozen=True, eq=False)
class QuasiSteadyMap:
    """Unsteady (gust) over quasi-steady blade moment against engine order and R / b, (W5) with (4-2).

    Attributes
    ----------
    engine_order : ndarray of int (n_n,)
    radius_over_semichord : ndarray (n_r,)
    ratio : ndarray of complex (n_n, n_r)
        G_M(k, beta) / G_M(0, beta), k = n / (v R / b), beta = -2 pi n / N.
    k : ndarray (n_n, n_r)
        Reduced frequencies of the passing (W3).
    interblade_phase : ndarray (n_n,)
        beta of each engine order, (-pi, pi].
    nodal_diameter : ndarray of int (n_n,)
    n_blades : int
    axis : float
    velocity_ratio : float
    model : str
        repr of the aerodynamic model.
    """

    engine_order: np.ndarray
    radius_over_semichord: np.ndarray
    ratio: np.ndarray
    k: np.ndarray
    interblade_phase: np.ndarray
    nodal_diameter: np.ndarray
    n_blades: int
    axis: float
    velocity_ratio: float
    model: str

    def __post_init__(self):
        for name in ("engine_order", "radius_over_semichord", "ratio", "k", "interblade_phase", "nodal_diameter"):
            object.__setattr__(self, name, np.array(getattr(self, name)))   # own copies
        freeze(self)                                                          # read-only

    @property
    def magnitude(self):
        """|ratio| (n_n, n_r)."""
        return np.abs(self.ratio)

    @property
    def phase(self):
        """Phase of the unsteady moment relative to the quasi-steady one, radians in (-pi, pi] (n_n, n_r)."""
        return np.angle(self.ratio)

    @property
    def phase_deg(self):
        return np.rad2deg(self.phase)

    @property
    def kussner_line(self):
        """R / b = 20 n / pi of (4-2) at each engine order (the quasi-steady limit the thesis draws)."""
        return 20.0 * self.engine_order / np.pi

    @property
    def quasi_steady_valid(self):
        """(n_n, n_r) booleans: R / b >= 20 n / pi (4-2)."""
        return self.radius_over_semichord[None, :] >= self.kussner_line[:, None] * (1 - 1e-12)

    def error(self):
        """|ratio - 1|: the relative error of the quasi-steady moment (n_n, n_r)."""
        return np.abs(self.ratio - 1.0)

    def plot(self, **kwargs):
        """Magnitude and phase maps with the (4-2) line (:func:`rotor_ss.plot.quasi_steady_map_plot`)."""
        from . import plot
        return plot.quasi_steady_map_plot(self, **kwargs)

    def __repr__(self):
        return (f"QuasiSteadyMap(n_blades={self.n_blades}, engine_order={self.engine_order.tolist()}, "
                f"n_radius={self.radius_over_semichord.size}, axis={self.axis:g}, model={self.model})")


def quasi_steady_map(aero, n_blades, engine_order, radius_over_semichord, axis=0.5, velocity_ratio=1.0):
    """The quasi-steady assumption as a map: G_M(k, beta) / G_M(0, beta) over engine order and R / b, (W5).

    For the thesis's rotor (N = 9, ``WhiteheadCascade(1.0, 45.0)``, midchord) the thesis takes the forcing
    as quasi-steady where R / b >= 20 n / pi (4-2); this gives the number behind it. One
    ``gust_coefficients`` call per engine order.

    Parameters
    ----------
    aero : gust model
    n_blades : int
    engine_order : int or array_like of int
        Engine orders n >= 1 (n = 0 is steady: the ratio is 1).
    radius_over_semichord : array_like
        R / b > 0 values.
    axis : float
        Moment axis eta (default midchord, the thesis's elastic axis).
    velocity_ratio : float
        v = U / (Omega R) of (W3).

    Returns
    -------
    QuasiSteadyMap
    """
    require_gust_model(aero, "aero")
    N = integer("n_blades", n_blades, minimum=1)
    orders = np.atleast_1d(np.asarray(engine_order))
    if orders.ndim != 1 or orders.size == 0 or orders.dtype.kind not in "iu" or np.any(orders < 0):
        raise ValueError(f"engine_order must be integers >= 0 (one or a 1-d array); got {engine_order!r}")
    rb = real_array("radius_over_semichord", radius_over_semichord, minimum=0.0, strict=True, ndim=(0, 1),
                    allowed="finite R / b > 0")
    rb = np.atleast_1d(rb)
    eta = check_axis(axis)
    v = positive_scalar("velocity_ratio", velocity_ratio, allowed="finite and > 0 (U / (Omega R))")
    if orders.size * (rb.size + 1) > MAX_GUST_POINTS:
        raise ValueError(f"{orders.size} engine orders x {rb.size} radii is more than {MAX_GUST_POINTS} gust "
                         "solutions; use a coarser map")
    k = orders[:, None] / (v * rb[None, :])
    betas = np.array([_signed_beta(N, int(n)) for n in orders])
    ratio = np.empty(k.shape, dtype=complex)
    for i, b in enumerate(betas):
        G = np.asarray(aero.gust_coefficients(np.concatenate([[0.0], k[i]]), b, axis=eta))[:, 1]
        ratio[i] = G[1:] / G[0]
    return QuasiSteadyMap(engine_order=orders.astype(int), radius_over_semichord=rb, ratio=ratio, k=k,
                          interblade_phase=betas,
                          nodal_diameter=np.array([aliased_nodal_diameter(N, int(n))[0] for n in orders]),
                          n_blades=N, axis=eta, velocity_ratio=v, model=repr(aero))
