"""Engine-order forced response and transient response of blade rows (thesis Chapter 4, Figures 16-23).

Forced response is the frequency response of the same ``control.StateSpace``
whose poles give flutter (:func:`~rotor_ss.model.cascade_ss`); the transient
(Pade) airloads hold for any motion, so nothing is recomputed per frequency
(thesis, end of Chapter 1 and Section 4.1).

Engine-order forcing (4-3)-(4-9). A steady inflow distortion of n cycles per
revolution gives blade j, at theta_j = 2 pi j / N on the disk and
theta_bar_j = theta_j - Omega t in space (4-4), the moment (nondimensional,
per pi rho b^4 omega_0^2, (3-11))

    m_j* = f_cn cos n theta_bar_j + f_sn sin n theta_bar_j                       (4-3)
         = T_j {f_cn cos n Omega t - f_sn sin n Omega t, f_cn sin n Omega t + f_sn cos n Omega t}   (4-5), (4-6)
         = Re[T_j {1, -i} f_bar exp(i n Omega t)],   f_bar = f_cn + i f_sn           (4-8), (4-9)

with T (N x 2) of (4-7). The model's inputs 'eo_cos', 'eo_sin' are the two
entries of the braces of (4-6); a harmonic forcing of complex amplitude
f_bar at the excitation frequency omega = n Omega / omega_0 (in tau = omega_0 t)
drives them with {1, -i} f_bar, and the steady state (4-13), (4-14) is

    X_bar = (i omega I - A)^-1 B_eo {1, -i} f_bar,     alpha_bar = P q_bar          (3-26)

Blade j sees exp(i(omega t - n theta_j)): an interblade phase angle
beta = -2 pi n / N, a backward traveling wave (thesis: "the backward traveling
wave is being forced"); aliasing (4-12) folds n into a nodal diameter
0..N/2 (:func:`~rotor_ss.multiblade.aliased_nodal_diameter`, Table 8). In a
tuned rotor P^T T has nonzero rows only for that nodal diameter (4-11), so only
that standing-wave pair responds; mistuning couples all of them.

Damping from the half-power points (4-15): (Delta omega)_half-power = 2 zeta
omega_n, beside the eigenvalue damping zeta = -Re p / |p| of the forced mode
(a / omega_0 = -zeta omega_n / omega_0).

Gust forcing (issue 12, docs/theory.md (W1)-(W5)): with ``forcing_model="gust"``
the engine order is a wake or distortion of upwash w_hat = w0 / U met with
the same phase pattern (beta = -2 pi n / N), and the loads at each frequency
come from the EXACT gust coefficients at k = omega / u_bar:
m_j* = 2 u_bar^2 w_hat G_M(k, beta) e^{i j beta} (and the lift f_j* with G_L
on bending-torsion blades). Since the pattern is that of (4-9), they enter
the same StateSpace through the engine-order inputs (and a lift pair
'eo_f_cos', 'eo_f_sin' for bending-torsion blades), scaled per frequency.

Transient response (Section 4.2, Figure 23): :func:`blade_impulse_response`
(``control.impulse_response``) with the envelope of the ring-down from the
analytic signal (``scipy.signal.hilbert``), and :func:`blade_forced_response`
(``control.forced_response``) for any user signal, e.g. an engine-order
start-up from :func:`engine_order_signal`.

Phases are radians in (-pi, pi] (``numpy.angle``, as python-control's
``FrequencyResponseData.phase``), relative to the forcing f_bar exp(i omega t)
on blade 0; ``*_deg`` properties give degrees. Nothing here imports
matplotlib at module level.
"""

from __future__ import annotations

import dataclasses
import warnings
from dataclasses import dataclass

import control
import numpy as np
from scipy import optimize, signal

from ._crossings import round_off
from ._validate import (check_fit, check_rotor, check_timepts, check_u_bar, check_work, choice, complex_scalar,
                        frequency_grid, integer, positive_scalar, real_array)
from .model import cascade_matrices, cascade_ss, default_name
from .multiblade import aliased_nodal_diameter, engine_order_matrix, traveling_wave_basis
from .rotor import Rotor
from .wake import check_forcing_model, check_gust
from ._frozen import ReadOnly

__all__ = [
    "engine_order_ss",
    "engine_order_response",
    "EngineOrderResponse",
    "ResonancePeaks",
    "ForcedMode",
    "HalfPowerDamping",
    "Amplification",
    "amplification_factor",
    "tuned_twin",
    "engine_order_signal",
    "blade_forced_response",
    "blade_impulse_response",
    "BladeImpulseResponse",
    "response_envelope",
]

TWO_PI = 2.0 * np.pi


# -------------------------------------------------------------------- validation
def _check_omega(omega, grid=False):
    """Excitation frequencies >= 0; a ``grid`` (of a frequency response, whose peaks and half-power points are
    read between neighbours) must be strictly increasing (:func:`rotor_ss._validate.frequency_grid`)."""
    allowed = "finite and >= 0 (excitation frequencies n Omega / omega_0, or rad/s with omega_0)"
    if grid:
        return frequency_grid(omega, allowed=allowed)
    w = np.atleast_1d(real_array("omega", omega, minimum=0.0, ndim=(0, 1), allowed=allowed))
    if w.size == 0:
        raise ValueError("omega must hold at least one excitation frequency")
    return w


def _check_response_work(sys, n_points, what, advice):
    """Refuse (WorkLimitError) a response of ``sys`` at ``n_points`` frequencies or times beyond the limits of
    :func:`rotor_ss.work_limits`: states, inputs and outputs stored per point, a Hessenberg solve per point."""
    n_x, n_io = sys.nstates, sys.ninputs + sys.noutputs
    check_work(f"{what} at {n_points} points of a {n_x}-state system",
               memory=float(n_points) * 16.0 * (n_x + 2 * n_io * max(sys.ninputs, 1)),
               flops=float(n_points) * 8.0 * n_x ** 2, advice=advice)


def _check_forcing(forcing):
    return complex_scalar("forcing", forcing, nonzero=True,
                          allowed="a complex number f_bar = f_cn + i f_sn (4-8), finite and nonzero")


def _check_blade(blade, n_blades):
    return integer("blade", blade, minimum=0, maximum=n_blades - 1)


def _direction(sign):
    return {1: "backward", -1: "forward", 0: "standing"}[sign]


# ------------------------------------------------------------------ the system
def engine_order_ss(rotor, fit, u_bar, engine_order, outputs=("blade", "modal"), omega_0=None,
                    name=None):
    """The blade row driven by one engine order, as a ``control.StateSpace`` (thesis (4-6)-(4-10), (3-32)).

    The model of :func:`~rotor_ss.model.cascade_ss` with only the two
    engine-order inputs 'eo_cos' and 'eo_sin' (the braces of (4-6)), so that
    its frequency response is the engine-order response; the state names are
    kept.

    Parameters
    ----------
    rotor : Rotor
    fit : TransientAero
    u_bar : float
        Reduced velocity U / (omega_0 b).
    engine_order : int
        n >= 0 (aliased as (4-12) for n > N / 2).
    outputs : str or sequence of str
        As :func:`~rotor_ss.model.cascade_ss` (default blade angles and modal coordinates).
    omega_0 : float, optional
        Reference frequency (rad/s) for a model in physical time.
    name : str, optional
        System name (default "blade_row_eo<n>").

    Returns
    -------
    control.StateSpace
        Inputs (eo_cos, eo_sin): blade j feels the moment eo_cos(t) cos n theta_j + eo_sin(t) sin n theta_j;
        a forcing of complex amplitude f_bar (4-8) drives them with eo_cos = Re[f_bar e^{i omega t}],
        eo_sin = Re[-i f_bar e^{i omega t}] (:func:`engine_order_signal`).
    """
    check_rotor(rotor)
    check_fit(fit)
    n = integer("engine_order", engine_order, minimum=0)
    cm = cascade_matrices(rotor, fit)
    full = cm.state_space(u_bar, outputs=outputs, omega_0=omega_0, engine_order=n)
    return control.ss(full.A, full.B[:, -2:], full.C, full.D[:, -2:], states=full.state_labels,
                      inputs=["eo_cos", "eo_sin"], outputs=full.output_labels,
                      name=default_name(f"blade_row_eo{n}", name))


# ------------------------------------------------------------------- results
@dataclass(frozen=True)
class ResonancePeaks(ReadOnly):
    """Resonance peaks of a forced response (local maxima of the largest blade amplitude).

    Attributes
    ----------
    omega : ndarray (n_peaks,)
        Peak frequencies, largest peak first.
    amplitude : ndarray (n_peaks,)
        Peak blade amplitudes |alpha_j|.
    blade : ndarray of int (n_peaks,)
        The blade that has the peak.
    """

    omega: np.ndarray
    amplitude: np.ndarray
    blade: np.ndarray


@dataclass(frozen=True)
class ForcedMode(ReadOnly):
    """The eigenvalue of the mode that dominates a forced response at a frequency (thesis Section 4.1).

    Attributes
    ----------
    eigenvalue : complex
        p = a / omega_0 + i gamma (Im p > 0).
    damping_ratio : float
        zeta = -Re p / |p| (4-15).
    natural_frequency : float
        |p|.
    share : float
        |contribution| of this mode to the blade response at ``omega`` over
        the sum of all modes' |contributions| (modal expansion of the
        frequency response).
    omega : float
        Frequency at which the mode was identified.
    nodal_diameter : int
        Dominant nodal diameter of the mode's blade motion.
    direction : str
        "forward", "backward" or "standing" (interblade phase angle of its
        largest traveling wave, beta in (0, pi) forward).
    interblade_phase : float
        That angle in (-pi, pi] (radians).
    """

    eigenvalue: complex
    damping_ratio: float
    natural_frequency: float
    share: float
    omega: float
    nodal_diameter: int
    direction: str
    interblade_phase: float


@dataclass(frozen=True)
class HalfPowerDamping(ReadOnly):
    """Damping ratio from the half-power points of a resonance, thesis (4-15), Section 4.1.

    zeta = (omega_high - omega_low) / (2 omega_peak), where the amplitude is
    the peak over sqrt(2).

    Attributes
    ----------
    damping_ratio : float
    omega_peak, omega_low, omega_high : float
    peak_amplitude : float
    blade : int
    forced_mode : ForcedMode
        The eigenvalue of the mode forced at the peak, with its damping
        ``forced_mode.damping_ratio`` to compare (thesis: 0.0086 half-power
        against 0.0079 eigenvalue for the tuned n = 1 case).
    """

    damping_ratio: float
    omega_peak: float
    omega_low: float
    omega_high: float
    peak_amplitude: float
    blade: int
    forced_mode: ForcedMode

    @property
    def eigenvalue_damping_ratio(self):
        """Damping ratio -Re p / |p| of the forced mode."""
        return self.forced_mode.damping_ratio

    @property
    def ratio(self):
        """Half-power damping over eigenvalue damping."""
        return self.damping_ratio / self.forced_mode.damping_ratio


@dataclass(frozen=True, eq=False)
class EngineOrderResponse(ReadOnly):
    """Steady response of a blade row to one engine order, thesis (4-13), (4-14), Figures 16-22.

    Attributes
    ----------
    omega : ndarray (n_w,)
        Excitation frequencies n Omega / omega_0 (rad/s when ``omega_0`` is given).
    blade_response : ndarray of complex (n_w, N)
        Torsion amplitudes alpha_bar_j (radians) per the forcing ``forcing``.
    bending_response : ndarray of complex (n_w, N) or None
        h_bar_j / b for bending-torsion blades.
    modal_response : ndarray of complex (n_w, n_q)
        Multiblade coordinates q_bar (3-26) (Figures 20-22).
    coordinate_names : tuple of str
        'q_c[r]', 'q_s[r]', ... of ``modal_response``'s columns.
    engine_order : int
    nodal_diameter : int
        The nodal diameter the engine order excites in a tuned rotor (4-11), (4-12).
    direction : str
        Direction of the forcing wave: "backward" (beta = -2 pi n / N for
        n mod N < N / 2), "forward" (aliased) or "standing".
    forcing : complex
        f_bar = f_cn + i f_sn (4-8) (quasi-steady); the gust's w0 / U (gust).
    u_bar : float
    omega_0 : float or None
    poles : ndarray of complex
        Eigenvalues of the system (the flutter eigenvalues (3-21)).
    system : control.StateSpace
        The engine-order system of :func:`engine_order_ss` (with the lift pair
        'eo_f_cos', 'eo_f_sin' for a gust on bending-torsion blades).
    frequency_response : control.FrequencyResponseData
        Its raw frequency response (inputs 'eo_cos', 'eo_sin', ...).
    rotor : Rotor
    forcing_model : str
        "quasi-steady" (thesis (4-3)-(4-9)) or "gust" (docs/theory.md (W4)).
    gust : GustForcing or None
        The gust (its exact model and amplitude) for ``forcing_model="gust"``.
    moment_axis : float or None
        The axis eta the gust moments are taken about (the blade row's elastic axis).
    """

    omega: np.ndarray
    blade_response: np.ndarray
    bending_response: np.ndarray | None
    modal_response: np.ndarray
    coordinate_names: tuple
    engine_order: int
    nodal_diameter: int
    direction: str
    forcing: complex
    u_bar: float
    omega_0: float | None
    poles: np.ndarray
    system: control.StateSpace
    frequency_response: control.FrequencyResponseData
    rotor: Rotor
    forcing_model: str = "quasi-steady"
    gust: object = None
    moment_axis: float | None = None

    # ------------------------------------------------------------ arrays
    @property
    def n_blades(self):
        return self.blade_response.shape[1]

    @property
    def blade_amplitude(self):
        """|alpha_bar_j|, shape (n_w, N)."""
        return np.abs(self.blade_response)

    @property
    def blade_phase(self):
        """Phase of alpha_bar_j relative to the forcing on blade 0, radians in (-pi, pi], shape (n_w, N)."""
        return np.angle(self.blade_response)

    @property
    def blade_phase_deg(self):
        """:attr:`blade_phase` in degrees."""
        return np.rad2deg(self.blade_phase)

    @property
    def modal_amplitude(self):
        """|q_bar| of each multiblade coordinate, shape (n_w, n_q) (Figures 20-22)."""
        return np.abs(self.modal_response)

    @property
    def traveling_wave_response(self):
        """Traveling-wave amplitudes a_r, alpha_j = sum_r a_r exp(i j beta_r), r = 0..N-1, (n_w, N) (2-3).

        The engine-order wave is r = (-n) mod N (beta = -2 pi n / N).
        """
        F = traveling_wave_basis(self.n_blades)
        return self.blade_response @ F.conj() / self.n_blades

    @property
    def max_amplitude(self):
        """Largest |alpha_j| over the frequencies and blades of the grid."""
        return float(self.blade_amplitude.max())

    # ------------------------------------------------------- evaluation
    def pattern_amplitudes(self, omega):
        """Amplitudes of the engine-order input pairs at each frequency, shape (n_w, n_pairs).

        Quasi-steady: f_bar (one pair, the moments). Gust: 2 u_bar^2 w_hat G_M(k, beta) for the moment
        pair and, on bending-torsion blades, 2 u_bar^2 w_hat G_L(k, beta) for the lift pair, from the exact
        gust coefficients at k = omega / u_bar (docs/theory.md (W4)).
        """
        w = np.atleast_1d(np.asarray(omega, dtype=float))
        if self.forcing_model != "gust":
            return np.full((w.size, 1), self.forcing, dtype=complex)
        return _gust_amplitudes(self.gust, w, self.u_bar, self.rotor, self.engine_order, self.moment_axis,
                                self.omega_0)

    def _input_vectors(self, omega):
        """B {1, -i} times the pattern amplitudes: the state-space forcing vector at each frequency (n_w, n_x)."""
        sys = self.system
        amp = self.pattern_amplitudes(omega)
        pairs = sys.B.reshape(sys.nstates, -1, 2) @ np.array([1.0, -1j])      # (n_x, n_pairs)
        return amp @ pairs.T

    def _parts(self):
        sys = self.system
        labels = sys.output_labels
        rows = [labels.index(f"alpha[{j}]") for j in range(self.n_blades)]
        return sys.A, sys.C[rows]

    def evaluate(self, omega):
        """Blade responses alpha_bar_j at other frequencies, by one batched solve (n_w', N)."""
        w = _check_omega(omega)
        A, C = self._parts()
        b = self._input_vectors(w)
        Z = 1j * w[:, None, None] * np.eye(A.shape[0]) - A
        x = np.linalg.solve(Z, b[..., None])[..., 0]
        return x @ C.T

    def _peak_index(self, blade):
        amp = self.blade_amplitude
        if blade is None:
            i, j = np.unravel_index(np.argmax(amp), amp.shape)
        else:
            j = _check_blade(blade, self.n_blades)
            i = int(np.argmax(amp[:, j]))
        return int(i), int(j)

    def _refine_peak(self, i, j):
        w = self.omega
        if w.size < 3 or i == 0 or i == w.size - 1:
            return float(w[i]), float(self.blade_amplitude[i, j])
        lo, hi = w[i - 1], w[i + 1]
        res = optimize.minimize_scalar(lambda x: -abs(self.evaluate(x)[0, j]), bounds=(lo, hi),
                                       method="bounded", options={"xatol": 1e-12 * max(1.0, hi)})
        a = -float(res.fun)
        if a < self.blade_amplitude[i, j]:
            return float(w[i]), float(self.blade_amplitude[i, j])
        return float(res.x), a

    def peak(self, blade=None, refine=True):
        """The largest resonance peak: (omega_peak, amplitude, blade).

        Parameters
        ----------
        blade : int, optional
            Look at this blade only (default: the blade with the largest response).
        refine : bool
            Locate the maximum between the grid points next to the largest
            grid value by a bounded scalar search on the exact response.
        """
        i, j = self._peak_index(blade)
        if refine:
            w, a = self._refine_peak(i, j)
        else:
            w, a = float(self.omega[i]), float(self.blade_amplitude[i, j])
        return w, a, j

    def peaks(self, refine=True, min_prominence=0.05):
        """Resonance peaks: the local maxima of max_j |alpha_j(omega)| on the grid (``scipy.signal.find_peaks``).

        Parameters
        ----------
        refine : bool
            Refine each peak as :meth:`peak`.
        min_prominence : float
            Keep peaks whose prominence is at least this fraction of the
            largest amplitude.

        Returns
        -------
        ResonancePeaks
        """
        frac = float(real_array("min_prominence", min_prominence, minimum=0.0, maximum=1.0, ndim=0,
                                allowed="a fraction of the largest amplitude, 0..1"))
        top = self.blade_amplitude.max(axis=1)
        found, _ = signal.find_peaks(top, prominence=frac * top.max())
        order = found[np.argsort(-top[found])]
        om, am, bl = [], [], []
        for i in order:
            j = int(np.argmax(self.blade_amplitude[i]))
            w, a = self._refine_peak(int(i), j) if refine else (float(self.omega[i]), float(top[i]))
            om.append(w)
            am.append(a)
            bl.append(j)
        return ResonancePeaks(np.array(om), np.array(am), np.array(bl, dtype=int))

    def forced_mode(self, omega=None, blade=None):
        """The eigenvalue that dominates the response at ``omega`` (default: the largest peak).

        Modal expansion of the frequency response, alpha_bar(omega) =
        sum_k (C v_k)(w_k^T b) / (i omega - p_k) (right and left eigenvectors
        of the state matrix): the mode with the largest term at ``omega``.

        Returns
        -------
        ForcedMode
        """
        if omega is None:
            omega, _, j = self.peak(blade)
        else:
            omega = float(real_array("omega", omega, minimum=0.0, ndim=0,
                                     allowed="one finite frequency >= 0 (n Omega / omega_0)"))
            j = self._peak_index(blade)[1]
        A, C = self._parts()
        b = self._input_vectors(omega)[0]
        lam, V = np.linalg.eig(A)
        terms = (C[j] @ V) * np.linalg.solve(V, b) / (1j * omega - lam)
        mag = np.abs(terms)
        k = int(np.argmax(mag))
        p = lam[k]
        mode = C @ V[:, k]
        if p.imag < 0:
            p, mode = np.conj(p), np.conj(mode)
        n = self.n_blades
        F = traveling_wave_basis(n)
        content = np.abs(F.conj().T @ mode)
        r = int(np.argmax(content))
        beta = TWO_PI * r / n
        beta = beta - TWO_PI if beta > np.pi + 1e-12 else beta
        direction = "standing" if r == 0 or 2 * r == n else ("forward" if 2 * r < n else "backward")
        return ForcedMode(eigenvalue=complex(p), damping_ratio=float(-p.real / abs(p)),
                          natural_frequency=float(abs(p)), share=float(mag[k] / mag.sum()), omega=float(omega),
                          nodal_diameter=min(r, n - r), direction=direction, interblade_phase=float(beta))

    def half_power_damping(self, blade=None):
        """Damping ratio from the half-power points of the largest peak, thesis (4-15).

        The peak is refined as :meth:`peak`; the nearest frequencies on either
        side where the amplitude falls to peak / sqrt(2) are bracketed on the
        grid and found by ``scipy.optimize.brentq`` on the exact response. The
        grid must reach beyond both half-power points. zeta = Delta omega /
        (2 omega_peak), the peak frequency standing for omega_n of (4-15).

        Parameters
        ----------
        blade : int, optional
            Blade whose response is used (default: the one with the largest peak).

        Returns
        -------
        HalfPowerDamping
        """
        w_p, a_p, j = self.peak(blade)
        level = a_p / np.sqrt(2.0)
        amp = self.blade_amplitude[:, j]
        w = self.omega
        f = lambda x: abs(self.evaluate(x)[0, j]) - level  # noqa: E731
        below = np.flatnonzero((w < w_p) & (amp < level))
        above = np.flatnonzero((w > w_p) & (amp < level))
        if below.size == 0 or above.size == 0:
            raise ValueError(f"the frequency grid omega = {w.min():.6g}..{w.max():.6g} does not reach both "
                             f"half-power points of the peak at {w_p:.6g}; widen it")
        lo_i, hi_i = below[-1], above[0]
        # amplitude below the level at w[lo_i] and w[hi_i], at or above it up to the peak
        w_lo = optimize.brentq(f, w[lo_i], min(w[lo_i + 1], w_p), xtol=1e-14)
        w_hi = optimize.brentq(f, max(w[hi_i - 1], w_p), w[hi_i], xtol=1e-14)
        return HalfPowerDamping(damping_ratio=float((w_hi - w_lo) / (2.0 * w_p)), omega_peak=w_p,
                                omega_low=float(w_lo), omega_high=float(w_hi), peak_amplitude=a_p, blade=j,
                                forced_mode=self.forced_mode(w_p, j))

    def amplification(self, reference, refine=True):
        """Largest blade peak over the largest blade peak of ``reference`` (e.g. the tuned twin)."""
        if not isinstance(reference, EngineOrderResponse):
            raise TypeError(f"reference must be an EngineOrderResponse; got {type(reference).__name__}")
        return self.peak(refine=refine)[1] / reference.peak(refine=refine)[1]

    # ---------------------------------------------------------- figures
    def to_frd(self, kind="blade"):
        """The response as a ``control.FrequencyResponseData`` with one input 'f_bar'.

        Parameters
        ----------
        kind : {"blade", "modal", "traveling"}
            Outputs 'alpha[j]', the multiblade coordinates, or the
            traveling-wave amplitudes 'a[r]'.
        """
        choice("kind", kind, ("blade", "modal", "traveling"))
        if kind == "blade":
            data, names = self.blade_response, [f"alpha[{j}]" for j in range(self.n_blades)]
        elif kind == "modal":
            data, names = self.modal_response, list(self.coordinate_names)
        else:
            data, names = self.traveling_wave_response, [f"a[{r}]" for r in range(self.n_blades)]
        return control.FrequencyResponseData(data.T[:, None, :], self.omega, outputs=names, inputs=["f_bar"],
                                             name=f"engine order {self.engine_order}")

    def plot(self, kind="blade", outputs=None, **kwargs):
        """Bode plot of the blade (Figures 16, 18, 19) or modal (Figures 20-22) responses.

        Each output is drawn as its own SISO curve on one magnitude/phase pair
        (``control.bode_plot``); returns python-control's ``ControlPlot``.

        Parameters
        ----------
        kind : {"blade", "modal", "traveling"}
        outputs : sequence of int, optional
            Which outputs to draw (default all).
        **kwargs
            Passed to ``control.bode_plot`` (e.g. ``plot_phase=False``).
        """
        frd = self.to_frd(kind)
        names = list(frd.output_labels)
        data = np.asarray(frd.complex)[:, 0, :]                  # (n_out, n_w)
        pick = range(len(names)) if outputs is None else [integer("outputs", i, minimum=0, maximum=len(names) - 1)
                                                          for i in outputs]
        pos = self.omega > 0
        curves = [control.FrequencyResponseData(data[i, pos], self.omega[pos], outputs=[names[i]], inputs=["f_bar"],
                                                name=names[i]) for i in pick]
        names = [names[i] for i in pick]
        kwargs.setdefault("label", names)
        return control.bode_plot(curves, **kwargs)

    def __repr__(self):
        return (f"EngineOrderResponse(engine_order={self.engine_order}, nodal_diameter={self.nodal_diameter}, "
                f"direction={self.direction!r}, forcing_model={self.forcing_model!r}, u_bar={self.u_bar:g}, "
                f"n_omega={self.omega.size}, "
                f"max_amplitude={self.max_amplitude:.6g})")


# -------------------------------------------------------------- the analysis
def _gust_amplitudes(gust, w, u_bar, rotor, engine_order, axis, omega_0):
    """Per-frequency amplitudes of the moment (and lift) engine-order pairs for a gust (W4), (n_w, n_dof)."""
    blade0 = gust.pattern_loads(w, u_bar, rotor.n_blades, engine_order, axis, omega_0)   # blade 0: [f_0*, m_0*]
    return blade0[:, ::-1] if rotor.n_dof == 2 else blade0[:, 1:]


def _gust_system(rotor, fit, u_bar, engine_order, omega_0):
    """engine_order_ss with, for bending-torsion blades, the lift pattern pair 'eo_f_cos', 'eo_f_sin'."""
    cm = cascade_matrices(rotor, fit)
    full = cm.state_space(u_bar, outputs=("blade", "modal"), omega_0=omega_0, engine_order=engine_order)
    B, inputs = full.B[:, -2:], ["eo_cos", "eo_sin"]
    if rotor.n_dof == 2:
        T = np.zeros((2 * rotor.n_blades, 2))
        T[0::2] = engine_order_matrix(rotor.n_blades, engine_order)          # lifts on the h dof (4-6)
        B = np.hstack([B, cm.input_matrix(omega_0) @ T])
        inputs += ["eo_f_cos", "eo_f_sin"]
    sys = control.ss(full.A, B, full.C, np.zeros((full.C.shape[0], B.shape[1])), states=full.state_labels,
                     inputs=inputs, outputs=full.output_labels)
    return sys, cm.axis


def engine_order_response(rotor, fit, u_bar, engine_order, omega, forcing=1.0, omega_0=None,
                          radius_over_semichord=None, forcing_model="quasi-steady", gust=None):
    """Steady response of a tuned or mistuned blade row to engine-order forcing, thesis (4-3)-(4-14).

    One ``control.frequency_response`` of :func:`engine_order_ss` at all
    frequencies; the aerodynamics (transient coefficients) are not recomputed
    per frequency. With ``forcing_model="gust"`` the forcing is a wake or
    distortion of the same engine order (docs/theory.md (W1)-(W4)): the loads
    at each frequency come from the exact gust coefficients at
    k = omega / u_bar (``gust.aero``), not from a fit, and drive the same
    StateSpace through its engine-order inputs.

    Parameters
    ----------
    rotor : Rotor
    fit : TransientAero
        At the rotor's angles 2 pi r / N.
    u_bar : float
        Reduced velocity U / (omega_0 b) >= 0.
    engine_order : int
        n >= 0 (forcing with n cycles per revolution, (4-3)).
    omega : array_like (n_w,)
        Excitation frequencies n Omega / omega_0 (in rad/s when ``omega_0`` is given), finite, >= 0.
    forcing : complex
        f_bar = f_cn + i f_sn (4-8), nondimensional moment per pi rho b^4 omega_0^2.
    omega_0 : float, optional
        Reference frequency (rad/s): the model runs in physical time.
    radius_over_semichord : float, optional
        R / b of the reference section: checks the quasi-steady forcing
        assumption R / b >= 20 n / pi (4-2) and warns
        (:class:`~rotor_ss.QuasiSteadyWarning`) when it fails (quasi-steady forcing only).
    forcing_model : {"quasi-steady", "gust"}
        The thesis's quasi-steady moment f_bar (default), or the gust ``gust``.
    gust : GustForcing, optional
        For ``forcing_model="gust"``: ``rs.gust_forcing(aero, flow_angle_deg=...)`` (its exact model and
        amplitude w0 / U at blade 0's midchord). Moments about the blade row's elastic axis.

    Returns
    -------
    EngineOrderResponse
        ``.blade_amplitude`` and ``.blade_phase`` of shape (len(omega), N); ``.forcing_model``.

    Examples
    --------
    >>> fr = engine_order_response(Rotor(9, 86.2), fit, 2.0, 1, np.linspace(0.9, 1.1, 401))  # doctest: +SKIP
    >>> fr.half_power_damping().damping_ratio                                              # doctest: +SKIP
    """
    check_rotor(rotor)
    check_fit(fit)
    n = integer("engine_order", engine_order, minimum=0)
    w = _check_omega(omega, grid=True)
    f = _check_forcing(forcing)
    u = float(check_u_bar(u_bar))
    model = check_forcing_model(forcing_model)
    scale = 1.0 if omega_0 is None else positive_scalar("omega_0", omega_0,
                                                         allowed="finite and > 0 (reference frequency, rad/s)")
    if model == "gust":
        if gust is None:
            raise ValueError("forcing_model='gust' needs gust=rs.gust_forcing(aero, flow_angle_deg=...) (the exact "
                             "gust model and the gust's amplitude)")
        check_gust(gust)
        if f != 1.0:
            raise ValueError(f"forcing is the quasi-steady moment f_bar (4-8); with forcing_model='gust' the amplitude "
                             f"is the gust's (gust_forcing(aero, upwash=...)); got forcing={forcing!r}")
        if u <= 0:
            raise ValueError(f"u_bar must be > 0 for a gust forcing (k = omega / u_bar); got {u_bar!r}")
    elif gust is not None:
        raise ValueError("gust is given but forcing_model is 'quasi-steady'; pass forcing_model='gust' to use it")
    if radius_over_semichord is not None and model == "quasi-steady":
        from .aero.kussner import quasi_steady_check
        quasi_steady_check(radius_over_semichord, n)
    if u > 0:
        fit.check_k(w / scale / u, what="excitation reduced frequency omega b / U")
    if model == "gust":
        sys, axis = _gust_system(rotor, fit, u, n, omega_0)
        amp = _gust_amplitudes(gust, w, u, rotor, n, axis, omega_0)          # (n_w, n_pairs)
        f = gust.upwash
    else:
        sys, axis = engine_order_ss(rotor, fit, u, n, outputs=("blade", "modal"), omega_0=omega_0), None
        amp = np.full((w.size, 1), f)
    _check_response_work(sys, w.size, "engine_order_response", "use fewer frequencies omega")
    frd = control.frequency_response(sys, w, squeeze=False)
    H = np.asarray(frd.complex)                               # (n_out, 2 n_pairs, n_w)
    pairs = H[:, 0::2] - 1j * H[:, 1::2]                      # (n_out, n_pairs, n_w): the patterns T {1, -i}
    resp = np.einsum("opw,wp->wo", pairs, amp)                # (n_w, n_out)
    labels = sys.output_labels
    N = rotor.n_blades
    alpha = resp[:, [labels.index(f"alpha[{j}]") for j in range(N)]]
    bending = resp[:, [labels.index(f"h[{j}]") for j in range(N)]] if rotor.n_dof == 2 else None
    modal_names = tuple(labels[rotor.n_dof * N:])
    modal = resp[:, rotor.n_dof * N:]
    r, sign = aliased_nodal_diameter(N, n)
    poles = sys.poles()
    growth = float(poles.real.max())
    if np.any(poles.real > scale * round_off(poles / scale)):
        warnings.warn(f"the blade row is unstable (flutter) at u_bar = {u:g}, largest Re p = {growth:.3g} > 0: its "
                      "harmonic response (4-13), (4-14) is no steady state; lower u_bar", RuntimeWarning,
                      stacklevel=2)
    return EngineOrderResponse(omega=w, blade_response=alpha, bending_response=bending, modal_response=modal,
                               coordinate_names=modal_names, engine_order=n, nodal_diameter=r,
                               direction=_direction(sign), forcing=f, u_bar=u, omega_0=omega_0,
                               poles=poles, system=sys, frequency_response=frd, rotor=rotor, forcing_model=model,
                               gust=gust, moment_axis=axis)


# ------------------------------------------------------------ amplification
def tuned_twin(rotor, keep="stiffness"):
    """The tuned rotor a mistuned one is compared with: mean frequency, same mean stiffness or inertia.

    Every blade gets gamma = mean(gamma_j) (1 by the definition of omega_0,
    (3-23)), the mean damping ratios, static unbalance and bending-to-torsion
    frequency ratio, and

    * ``keep="stiffness"`` (default): nu = mean(nu_j gamma_j^2) / mean(gamma)^2
      (and mu likewise): for mistuning through the inertias (3-24), constant
      springs, this gives back the reference nu_0 (the thesis's tuned rotor,
      nu = 86.2, Section 3.3);
    * ``keep="inertia"``: nu = mean(nu_j) (and mu = mean(mu_j)).

    Parameters
    ----------
    rotor : Rotor
    keep : {"stiffness", "inertia"}

    Returns
    -------
    Rotor
    """
    if not isinstance(rotor, Rotor):
        raise TypeError(f"rotor must be a rotor_ss.Rotor; got {type(rotor).__name__}")
    choice("keep", keep, ("stiffness", "inertia"))
    g = rotor.frequency_ratio
    gm = float(np.mean(g))
    if keep == "stiffness":
        scale = lambda x: float(np.mean(x * g**2)) / gm**2  # noqa: E731
    else:
        scale = lambda x: float(np.mean(x))  # noqa: E731
    changes = {"frequency_ratio": gm, "inertia_ratio": scale(rotor.inertia_ratio),
               "damping_ratio": float(np.mean(rotor.damping_ratio)),
               "static_unbalance": float(np.mean(rotor.static_unbalance)),
               "bending_damping_ratio": float(np.mean(rotor.bending_damping_ratio))}
    if rotor.mass_ratio is not None:
        changes["mass_ratio"] = scale(rotor.mass_ratio)
        changes["bending_frequency_ratio"] = float(np.mean(rotor.bending_frequency_ratio))
    return dataclasses.replace(rotor, **changes)


@dataclass(frozen=True, eq=False)
class Amplification(ReadOnly):
    """Amplification of the largest blade response by mistuning (thesis Section 4.1, Figures 16-19).

    Attributes
    ----------
    factor : float
        Largest blade peak of the mistuned rotor over the tuned rotor's peak.
    blade : int
        The blade with the largest peak.
    omega_peak, tuned_omega_peak : float
    mistuned, tuned : EngineOrderResponse
    """

    factor: float
    blade: int
    omega_peak: float
    tuned_omega_peak: float
    mistuned: EngineOrderResponse
    tuned: EngineOrderResponse

    def __repr__(self):
        return (f"Amplification(factor={self.factor:.6g}, blade={self.blade}, omega_peak={self.omega_peak:.6g}, "
                f"tuned_omega_peak={self.tuned_omega_peak:.6g})")


def amplification_factor(rotor, fit, u_bar, engine_order, omega, tuned=None, keep="stiffness", refine=True,
                         **kwargs):
    """Largest blade response of a (mistuned) rotor over that of its tuned twin (Section 4.1).

    Parameters
    ----------
    rotor : Rotor
        The mistuned rotor.
    tuned : Rotor, optional
        The reference; default :func:`tuned_twin` (rotor, keep).
    refine : bool
        Refine both peaks between grid points (:meth:`EngineOrderResponse.peak`).
    **kwargs
        Passed to :func:`engine_order_response` (forcing, omega_0, ...).

    Returns
    -------
    Amplification
    """
    tuned = tuned_twin(rotor, keep) if tuned is None else tuned
    mis = engine_order_response(rotor, fit, u_bar, engine_order, omega, **kwargs)
    ref = engine_order_response(tuned, fit, u_bar, engine_order, omega, **kwargs)
    w, a, j = mis.peak(refine=refine)
    wt, at, _ = ref.peak(refine=refine)
    return Amplification(factor=a / at, blade=j, omega_peak=w, tuned_omega_peak=wt, mistuned=mis, tuned=ref)


# -------------------------------------------------------------- transients
def _check_timepts(timepts, name="timepts"):
    # from t >= 0: python-control applies the impulse or the initial state at timepts[0]
    return check_timepts(timepts, name)


def engine_order_signal(timepts, omega, forcing=1.0):
    """The engine-order inputs (eo_cos, eo_sin) of (4-6) for a harmonic forcing, shape (2, n_t).

    eo_cos = Re[f_bar exp(i omega t)], eo_sin = Re[-i f_bar exp(i omega t)]
    (4-8), f_bar = f_cn + i f_sn, omega = n Omega / omega_0 in the model's time.
    """
    t = _check_timepts(timepts)
    w = float(real_array("omega", omega, minimum=0.0, ndim=0))
    z = _check_forcing(forcing) * np.exp(1j * w * t)
    return np.vstack([z.real, (-1j * z).real])


def blade_forced_response(rotor, fit, u_bar, timepts, inputs, engine_order=None, initial_state=0.0,
                          outputs="blade", omega_0=None):
    """Transient response of the blade row to a user signal (thesis Section 4.2), through ``control.forced_response``.

    Parameters
    ----------
    rotor, fit, u_bar :
        As :func:`~rotor_ss.model.cascade_ss`.
    timepts : array_like (n_t,)
        Increasing times (tau, or seconds with ``omega_0``).
    inputs : array_like
        Blade loads 'm[j]' (and 'f[j]'), shape (N d, n_t) in the model's input
        order; or, with ``engine_order``, the two engine-order signals
        (eo_cos, eo_sin) of (4-6), shape (2, n_t) (see :func:`engine_order_signal`).
    engine_order : int, optional
    initial_state : array_like or float
    outputs : str or sequence of str
        As :func:`~rotor_ss.model.cascade_ss`.

    Returns
    -------
    control.TimeResponseData
    """
    t = _check_timepts(timepts)
    if engine_order is None:
        sys = cascade_ss(rotor, fit, u_bar, outputs=outputs, omega_0=omega_0)
    else:
        sys = engine_order_ss(rotor, fit, u_bar, engine_order, outputs=outputs, omega_0=omega_0)
    u = real_array("inputs", inputs)
    want = (sys.ninputs, t.size)
    if u.shape != want:
        raise ValueError(f"inputs must have shape (n_inputs, n_t) = {want} (inputs {sys.input_labels[:3]}...); "
                         f"got {u.shape}")
    _check_response_work(sys, t.size, "blade_forced_response", "use fewer times timepts")
    return control.forced_response(sys, t, u, initial_state=initial_state)


def response_envelope(y, axis=-1):
    """Envelope of an oscillating signal on a uniform time grid: |analytic signal| (``scipy.signal.hilbert``).

    Accurate away from the ends of the record (a few periods), where the
    finite record distorts the Hilbert transform, and over a dynamic range of
    a few decades (the abrupt start of a ring-down leaks into the whole record).
    """
    y = real_array("y", y)
    axis = integer("axis", axis, minimum=-max(y.ndim, 1), maximum=max(y.ndim, 1) - 1)
    if y.ndim == 0 or y.shape[axis] < 2:
        raise ValueError(f"y must hold a signal of at least 2 samples along axis {axis}; got shape {y.shape}")
    return np.abs(signal.hilbert(y, axis=axis))


class BladeImpulseResponse(control.TimeResponseData):
    """``control.TimeResponseData`` of a blade impulse, with the envelope of the ring-down (Figure 23).

    The impulse response of an LTI model is a sum of modes,
    y(t) = C exp(A t) b = sum_k (C v_k)(w_k^T b) exp(p_k t); its analytic
    signal keeps the modes of positive frequency, doubled (and the real ones),
    so the envelope |z(t)| is known exactly at every time, without the edge
    effects of a Hilbert transform of the samples (:attr:`hilbert_envelope`).

    Extra attributes: ``blade`` (the impulsed blade), ``input_index``,
    ``system`` (the StateSpace), ``poles``; properties :attr:`envelope`,
    :attr:`hilbert_envelope`, :attr:`least_damped_rate`; method :meth:`decay_rate`.
    """

    @classmethod
    def _from(cls, response, blade, system, input_index):
        obj = cls.__new__(cls)
        obj.__dict__.update(response.__dict__)
        obj.blade = blade
        obj.system = system
        obj.input_index = input_index
        obj.poles = system.poles()
        return obj

    def _signals(self):
        y = np.asarray(self.y)
        return y.reshape(y.shape[0], -1, y.shape[-1])[:, 0, :]       # (n_out, n_t), the single trace

    def analytic_signal(self, timepts=None):
        """z(t) = sum_k weight_k (C v_k)(w_k^T b) exp(p_k t), weight 2 for Im p > 0, 1 for real p, 0 otherwise.

        Re z(t) is the impulse response; |z(t)| its envelope. Shape (n_outputs, n_t).
        """
        t = np.asarray(self.t) if timepts is None else real_array("timepts", timepts, ndim=1)
        A, C = self.system.A, self.system.C
        b = self.system.B[:, self.input_index]
        lam, V = np.linalg.eig(A)
        coef = (C @ V) * np.linalg.solve(V, b.astype(complex))[None, :]
        scale = np.abs(lam).max() if lam.size else 1.0
        weight = np.where(lam.imag > 1e-9 * scale, 2.0, np.where(lam.imag < -1e-9 * scale, 0.0, 1.0))
        return (coef * weight) @ np.exp(np.outer(lam, t - np.asarray(self.t)[0]))

    @property
    def envelope(self):
        """Envelope |z(t)| of every output from the modal expansion (:meth:`analytic_signal`), (n_outputs, n_t)."""
        return np.abs(self.analytic_signal())

    @property
    def hilbert_envelope(self):
        """Envelope from the samples, ``scipy.signal.hilbert`` (uniform time grid), (n_outputs, n_t)."""
        t = np.asarray(self.t)
        dt = np.diff(t)
        if not np.allclose(dt, dt[0], rtol=1e-6, atol=0):
            raise ValueError("the Hilbert envelope needs a uniform time grid (timepts = numpy.linspace(...))")
        return response_envelope(self._signals(), axis=-1)

    @property
    def least_damped_rate(self):
        """-max Re p over the oscillatory poles: the slowest decay rate of the ring-down."""
        p = self.poles[np.abs(self.poles.imag) > 1e-9]
        if p.size == 0:
            raise ValueError("the system has no oscillatory poles, so the ring-down has no envelope decay rate")
        return float(-p.real.max())

    def decay_rate(self, output=None, window=(0.5, 1.0)):
        """Decay rate sigma of the envelope, log |z| ~ c - sigma t, by least squares over a window.

        Parameters
        ----------
        output : int or str, optional
            Output index or name (default: the impulsed blade's angle).
        window : (float, float)
            Fractions of the record used (early on, the faster modes still contribute).
        """
        if output is None:
            output = f"alpha[{self.blade}]"
        names = list(self.output_labels)
        if isinstance(output, str):
            if output not in names:
                raise ValueError(f"output must be one of the outputs {', '.join(names)}; got {output!r}")
            i = names.index(output)
        else:
            i = integer("output", output, minimum=0, maximum=len(names) - 1)
        t = np.asarray(self.t)
        allowed = "two fractions (start, end) of the record, 0 <= start < end <= 1"
        frac = real_array("window", window, minimum=0.0, maximum=1.0, ndim=1, allowed=allowed)
        if frac.size != 2 or not frac[0] < frac[1]:
            raise ValueError(f"window must be {allowed}; got {window!r}")
        lo, hi = frac
        sel = (t >= t[0] + lo * (t[-1] - t[0])) & (t <= t[0] + hi * (t[-1] - t[0]))
        if np.count_nonzero(sel) < 2:
            raise ValueError(f"window {window!r} holds fewer than 2 of the {t.size} time points; widen it")
        env = np.abs(self.analytic_signal(t[sel])[i])
        return float(-np.polyfit(t[sel], np.log(env), 1)[0])


def blade_impulse_response(rotor, fit, u_bar, blade=0, timepts=None, outputs="blade", omega_0=None,
                           dof="alpha"):
    """Ring-down of the blade row after an impulsive moment on one blade (thesis Section 4.2, Figure 23).

    ``control.impulse_response`` of :func:`~rotor_ss.model.cascade_ss` from
    the input 'm[blade]' (or 'f[blade]' with ``dof="h"``). On a rigid disk
    (tuned or mistuned) the blades are coupled only through the airloads,
    (2-40), (2-42).

    Parameters
    ----------
    rotor, fit, u_bar :
        As :func:`~rotor_ss.model.cascade_ss`.
    blade : int
        The impulsed blade, 0..N-1.
    timepts : array_like, optional
        Uniform times (tau, or seconds with ``omega_0``) for the envelope;
        default chosen by python-control.
    outputs : str or sequence of str
        As :func:`~rotor_ss.model.cascade_ss` (default blade angles 'alpha[j]').
    dof : {"alpha", "h"}
        Impulse of moment (torsion) or of lift (bending-torsion blades).

    Returns
    -------
    BladeImpulseResponse
        A ``control.TimeResponseData`` (``.outputs`` of shape (n_outputs, n_t)) with
        ``.envelope`` (exact, from the modes), ``.hilbert_envelope`` and ``.decay_rate()``.
    """
    check_rotor(rotor)
    check_fit(fit)
    j = _check_blade(blade, rotor.n_blades)
    choice("dof", dof, ("alpha", "h"))
    if dof == "h" and rotor.n_dof == 1:
        raise ValueError("dof='h' needs bending-torsion blades (a Rotor with mass_ratio)")
    t = None if timepts is None else _check_timepts(timepts)
    sys = cascade_ss(rotor, fit, u_bar, outputs=outputs, omega_0=omega_0)
    name = f"{'m' if dof == 'alpha' else 'f'}[{j}]"
    index = sys.input_labels.index(name)
    if t is not None:
        _check_response_work(sys, t.size, "blade_impulse_response", "use fewer times timepts")
    resp = control.impulse_response(sys, t, input_indices=[index], squeeze=True)
    return BladeImpulseResponse._from(resp, j, sys, index)

