"""Whitehead's bound (1 + sqrt N) / 2 on the mistuned forced-response amplification and the damping regime
of a rotor that decides whether it applies."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._frozen import ReadOnly
from .._validate import check_u_bar, frequency_grid, integer, nonnegative_scalar
from ..multiblade import traveling_wave_basis
from .model import as_model

__all__ = ["whitehead_bound", "DampingRegime", "damping_regime"]


def whitehead_bound(n_blades):
    """Whitehead's bound on the mistuned forced-response amplification, (1 + sqrt N) / 2.

    Whitehead (1966), "Effect of mistuning on the vibration of turbomachine
    blades induced by wakes": with the same damping in every mode, no blade of
    a mistuned row responds more than (1 + sqrt N) / 2 times the tuned
    resonant amplitude. Energy argument: with the dynamic stiffness
    Z = R + i c I (R real symmetric, any coupling and stiffness mistuning) and
    an engine-order force of modulus F on each blade, c |x|^2 = -Im(f^H x)
    <= F sum_j |x_j|, and the largest |x_k| that allows, given
    sum_{j != k} |x_j|^2 >= (sum_{j != k} |x_j|)^2 / (N - 1), is
    (F / c)(1 + sqrt N) / 2, while the tuned resonant amplitude is F / c.

    The blades of this toolkit carry viscous dashpots, 2 zeta gamma nu (3-11),
    so c is omega c_v: the argument bounds max_j |alpha_j(omega)| by
    (1 + sqrt N) / 2 F / (omega c_v) at every frequency, and the amplification
    over the tuned peak by (1 + sqrt N) / 2 omega_tuned / omega_peak, a factor
    within the frequency scatter of the mistuning (a few per cent) of the bound.

    Parameters
    ----------
    n_blades : int
        Number of blades N >= 1.

    Returns
    -------
    float
    """
    n = integer("n_blades", n_blades, minimum=1)
    return 0.5 * (1.0 + np.sqrt(n))


# ---------------------------------------------------------- damping regime
@dataclass(frozen=True, eq=False)
class DampingRegime(ReadOnly):
    """Modal damping of the tuned rotor's traveling waves and which side of Whitehead's assumption it is on.

    Attributes
    ----------
    n_blades, engine_order : int
    forced_wave : int
        Traveling wave m = -n mod N that the engine order excites (beta_m = 2 pi m / N).
    beta : ndarray (N,)
        beta_r = 2 pi r / N.
    eigenvalues : ndarray of complex (N,)
        Tuned eigenvalue of each traveling wave (Im > 0).
    damping_ratio : ndarray (N,)
        -Re p / |p|.
    decay_rate : ndarray (N,)
        sigma_r = -Re p (the c of Whitehead's argument, per unit inertia).
    spread : float
        sigma_forced / min sigma: 1 when no wave is less damped than the forced one.
    regime : str
        "uniform" (all waves decay alike: Whitehead's bound holds), "forced least
        damped" (non-uniform, but the forced wave is the least damped: the bound
        still holds and mistuning may even lower the response), "non-uniform"
        (a wave is less damped than the forced one: the bound can be exceeded,
        Martel and Sanchez-Alvarez 2017) or "unstable" (the tuned rotor flutters).
    bound : float
        Whitehead's (1 + sqrt N) / 2.
    energy_bound : float
        The energy argument of :func:`whitehead_bound` with the least dissipation
        in place of the forced wave's: bound * spread (inf if unstable). An
        estimate (it treats the dissipation as unchanged by mistuning), not the
        sharper asymptotic bound of Martel and Sanchez-Alvarez.
    """

    n_blades: int
    engine_order: int
    forced_wave: int
    beta: np.ndarray
    eigenvalues: np.ndarray
    damping_ratio: np.ndarray
    decay_rate: np.ndarray
    spread: float
    regime: str
    bound: float
    energy_bound: float

    @property
    def description(self):
        """One sentence for reports."""
        z = self.damping_ratio
        text = {"uniform": "same damping in every nodal-diameter mode: Whitehead's bound applies",
                "forced least damped": "non-uniform damping, but the forced wave is the least damped one: "
                                       "Whitehead's bound still applies",
                "non-uniform": "non-uniform (aerodynamic) damping: a wave is less damped than the forced one, "
                               "mistuning can feed it and exceed Whitehead's bound (Martel & Sanchez-Alvarez 2017)",
                "unstable": "the tuned rotor is unstable at this u_bar: no bound"}[self.regime]
        return (f"{text}; forced wave beta = {np.rad2deg(self.beta[self.forced_wave]):.0f} deg, zeta_forced = "
                f"{z[self.forced_wave]:.4g}, zeta min/max = {z.min():.4g}/{z.max():.4g}, "
                f"bound {self.bound:.3f}, energy estimate {self.energy_bound:.3g}")


def regime_of(model, u_bar, engine_order, rtol=0.02):
    cm = model.matrices
    n, d = model.n_blades, cm.n_dof
    A = model.state_matrices(model.tuned_frequencies[None], u_bar)[0]
    lam, vec = np.linalg.eig(A)
    keep = lam.imag > 1e-8
    lam, vec = lam[keep], vec[:, keep]
    blade = (cm.basis @ vec[:cm.n_coordinates]).reshape(n, d, -1)          # (N, d, n_modes)
    alpha = blade[:, d - 1]
    torsion = np.sum(np.abs(alpha) ** 2, axis=0) / np.sum(np.abs(blade) ** 2, axis=(0, 1))
    nq2 = 2 * cm.n_coordinates                                            # lag modes live in the Y states
    structural = np.sum(np.abs(vec[:nq2]) ** 2, axis=0) / np.sum(np.abs(vec) ** 2, axis=0)
    F = traveling_wave_basis(n)
    a = (F.conj().T / n) @ alpha                                          # (N waves, n_modes)
    content = np.abs(a) ** 2 / np.sum(np.abs(a) ** 2, axis=0)
    pick = np.argmax(content * (torsion * structural)[None, :], axis=1)   # one mode per wave
    p = lam[pick]
    sigma = -p.real
    m = (-integer("engine_order", engine_order, minimum=0)) % n
    bound = whitehead_bound(n)
    if sigma.min() <= 0:
        regime, spread, energy = "unstable", np.inf, np.inf
    else:
        spread = float(sigma[m] / sigma.min())
        if sigma.max() / sigma.min() <= 1 + rtol:
            regime = "uniform"
        elif spread <= 1 + rtol:
            regime = "forced least damped"
        else:
            regime = "non-uniform"
        energy = bound * max(spread, 1.0)
    return DampingRegime(n_blades=n, engine_order=int(engine_order), forced_wave=int(m),
                         beta=2 * np.pi * np.arange(n) / n, eigenvalues=p, damping_ratio=-p.real / np.abs(p),
                         decay_rate=sigma, spread=spread, regime=regime, bound=bound, energy_bound=energy)


def damping_regime(rotor, fit, u_bar, engine_order, *, through="inertia", rtol=0.02):
    """Which damping regime a tuned rotor is in for an engine-order forcing (Whitehead vs Martel & Sanchez-Alvarez).

    Compares the decay rates -Re p of the tuned rotor's traveling waves
    (eigenvectors sorted by traveling-wave content, thesis (2-3)): Whitehead's
    bound (1 + sqrt N)/2 assumes they are all equal; aerodynamic damping makes
    them differ, and a wave less damped than the forced one lets mistuning
    exceed the bound (Martel and Sanchez-Alvarez, JSV 397, 2017).

    Parameters
    ----------
    rotor : Rotor or MistuningModel
    fit : TransientAero or None
    u_bar : float
    engine_order : int
    rtol : float
        Relative spread of decay rates still called uniform.

    Returns
    -------
    DampingRegime
    """
    model = as_model(rotor, fit, through)
    rtol = nonnegative_scalar("rtol", rtol, allowed="finite and >= 0 (relative spread of decay rates)")
    return regime_of(model, float(check_u_bar(u_bar)), engine_order, rtol)


# ------------------------------------------------- Martel & Sanchez-Alvarez refinement (issue 15)
__all__ += ["AmplificationBound", "martel_bound"]

@dataclass(frozen=True, eq=False)
class AmplificationBound(ReadOnly):
    """Whitehead's bound and its refinement for non-uniform (aerodynamic) damping (:func:`martel_bound`).

    Attributes
    ----------
    n_blades, engine_order, forced_wave : int
        forced_wave m = -n mod N, beta_m = 2 pi m / N.
    frequency : float
        The tuned forced wave's resonance frequency omega_m = Im p_m, where the dissipation is taken.
    dissipation : ndarray (N,)
        d_k = Im z_k(omega_m) of each traveling wave k: the dissipative part of its dynamic stiffness
        z_k (docs/theory.md (M1)), per unit blade inertia and force scale of the model; the tuned resonant
        amplitude is 1 / d_m.
    ratio : ndarray (N,)
        d_m / d_k (1 for the forced wave).
    wave_frequency : ndarray (N,)
        Tuned frequency Im p_k of each wave: their splitting |omega_k - omega_m| is the interblade coupling's
        part; mistuning of relative size delta mixes the waves within about 2 delta omega_m of the forced one.
    bound : float
        (1 + sqrt(1 + sum_{k != m} d_m / d_k)) / 2 (docs/theory.md (M5)), the largest amplification any
        conservative mistuning can give near the tuned resonance; Whitehead's (1 + sqrt N) / 2 when
        every wave is damped alike.
    band_bound : float
        The same argument frequency by frequency over ``omega`` (M6): max_w B(w) / tuned peak, a bound on
        the amplification whatever the frequency of the mistuned peak in the band (it carries the
        frequency factor omega_m / omega of viscous damping, a few per cent of the bound).
    whitehead : float
        (1 + sqrt N) / 2.
    omega : ndarray
        The band of ``band_bound``.
    band_amplitude : ndarray
        B(omega) on that band: the bound on max_j |alpha_j(omega)| per unit blade force at each frequency.
    tuned_peak : float
        max_w 1 / |z_m(w)| over the band (the tuned resonant amplitude per unit blade force).
    regime : str
        "uniform" (bound = Whitehead), "forced least damped" (bound <= Whitehead: mistuning can feed
        only better-damped waves; it may even lower the response), "non-uniform" (bound > Whitehead:
        a wave less damped than the forced one can be fed) or "unstable" (a wave has d_k <= 0: no bound).
    """

    n_blades: int
    engine_order: int
    forced_wave: int
    frequency: float
    dissipation: np.ndarray
    ratio: np.ndarray
    wave_frequency: np.ndarray
    bound: float
    band_bound: float
    whitehead: float
    omega: np.ndarray
    band_amplitude: np.ndarray
    tuned_peak: float
    regime: str

    @property
    def description(self):
        """One sentence for reports: the two bounds and which waves set them."""
        weakest = int(np.argmin(self.dissipation))
        return (f"{self.regime} damping: Whitehead {self.whitehead:.3f}, refined bound {self.bound:.3f} "
                f"(band {self.band_bound:.3f}); forced wave beta = {360.0 * self.forced_wave / self.n_blades:.0f} deg, "
                f"least dissipative wave beta = {360.0 * weakest / self.n_blades:.0f} deg with "
                f"d_m / d_k = {self.ratio[weakest]:.3g}")


def _bound_of(ratios):
    """(1 + sqrt(1 + sum_{k != m} d_m / d_k)) / 2 over the last axis (the forced wave's own ratio 1 excluded)."""
    return 0.5 * (1.0 + np.sqrt(1.0 + ratios.sum(axis=-1) - 1.0))


def martel_bound(rotor, fit, u_bar, engine_order, *, through="inertia", omega=None, max_deviation=None,
                 n_omega=400, rtol=0.02):
    """Largest mistuned forced-response amplification with non-uniform modal damping (Martel & Sanchez-Alvarez).

    C. Martel, J. J. Sanchez-Alvarez, "Maximum mistuning amplification of the forced response vibration of
    turbomachinery rotors in the presence of aerodynamic damping", J. Sound Vib. 397 (2017) 108-122,
    extend Whitehead's (1 + sqrt N) / 2 (:func:`whitehead_bound`) to traveling waves that are damped
    differently, as aerodynamic damping makes them. In this toolkit's notation (docs/theory.md (M1)-(M6)):
    the tuned rotor's dynamic stiffness is diagonal in the traveling waves, z_k(omega) (the forced
    response of wave k is 1 / z_k, thesis (4-13)), with dissipation d_k = Im z_k > 0; mistuning of the
    blade stiffnesses or inertias adds a real diagonal matrix in blade coordinates, which stores but never
    dissipates energy. The energy balance sum_k d_k |a_k|^2 = Im(conj(a_m) f_m) of the traveling-wave
    amplitudes a_k under the engine-order force f_m (wave m = -n mod N), with Cauchy-Schwarz over the
    other waves, bounds every blade's amplitude by

        max_j |alpha_j| <= (1 / d_m) (1 + sqrt(1 + sum_{k != m} d_m / d_k)) / 2,

    i.e. the amplification over the tuned resonant amplitude 1 / d_m by the bracket (M5). With the same
    damping in every wave (d_k = d_m) it is Whitehead's bound; a forced wave that is the least damped
    gives less; waves damped less than the forced one (the aerodynamically weakly damped waves near
    flutter) raise it: the bound depends on the damping of every wave through d_m / d_k. The interblade
    coupling (aerodynamic and structural) enters through the tuned waves' frequencies: the bound is
    reached only when the mistuning can mix the waves, i.e. when it is large against the splitting of
    their frequencies (weak coupling) and small against their spacing from other mode families; strong
    coupling (widely split waves) leaves the mistuned response near the tuned one whatever the bound.

    Parameters
    ----------
    rotor : Rotor or MistuningModel
        Tuned torsion blades (a :class:`MistuningModel` keeps its coupling and damping model).
    fit : TransientAero or None
    u_bar : float
        Reduced velocity (below flutter).
    engine_order : int
    omega : array_like, optional
        Band for ``band_bound``; default the forced wave's resonance omega_m scaled by (1 +- max_deviation)
        (+-0 without it) plus four of its decay rates on either side: where a mistuned peak can lie.
    max_deviation : float, optional
        Largest blade frequency deviation. Needed when the blades' own dashpots change with their
        frequencies (structural damping of each blade, ``damping="blade"`` with zeta > 0): the bound then
        lowers every d_k by the largest loss of dashpot the mistuning can make.
    rtol : float
        Relative spread of the dissipations still called uniform.

    Returns
    -------
    AmplificationBound
    """
    for name, value in (("u_bar", u_bar), ("max_deviation", max_deviation), ("rtol", rtol)):
        if isinstance(value, (bool, np.bool_)):
            raise TypeError(f"{name} must be a number; got {value!r}")
    model = as_model(rotor, fit, through)
    if model.rotor.n_dof != 1:
        raise ValueError("martel_bound: torsion blades only (the bound is derived for one degree of freedom per "
                         "blade); got bending-torsion blades")
    u = float(check_u_bar(u_bar))
    n_eo = integer("engine_order", engine_order, minimum=0)
    rtol = nonnegative_scalar("rtol", rtol, allowed="finite and >= 0 (relative spread of dissipations)")
    delta = None if max_deviation is None else nonnegative_scalar(
        "max_deviation", max_deviation, allowed="finite and >= 0 (largest blade frequency deviation, e.g. 0.02)")
    if delta is not None and delta >= 1:
        raise ValueError(f"max_deviation must be < 1; got {max_deviation!r}")
    n = model.n_blades
    regime = regime_of(model, u, n_eo)
    m = regime.forced_wave
    w_m = float(regime.eigenvalues[m].imag)
    if omega is None:
        d = 0.0 if delta is None else delta
        width = 4.0 * max(regime.decay_rate[m], 1e-4)
        w = np.linspace(max(w_m * (1 - d) - width, 1e-3), w_m * (1 + d) + width, integer("n_omega", n_omega, minimum=3))
    else:
        w = frequency_grid(omega, allowed="finite frequencies > 0 (omega / omega_0)", positive=True)
    grid = np.concatenate([[w_m], w])
    g0 = np.repeat(model.tuned_frequencies[None], grid.size, axis=0)
    z = np.empty((n, grid.size), dtype=complex)
    for k in range(n):                       # engine order (-k) mod N forces wave k; blade 0 sees force 1
        z[k] = 1.0 / model.direct_response(g0, u, (-k) % n, grid)[:, 0]
    diss = z.imag
    zeta = model.rotor.damping_ratio[0]
    if zeta > 0 and model.damping == "blade":
        if delta is None:
            raise ValueError("martel_bound: the blades' dashpots 2 zeta gamma_j nu_j change with their frequencies "
                             "(damping='blade', zeta > 0): give max_deviation, or use a MistuningModel with "
                             "damping='uniform'")
        c0 = 2 * zeta * model.rotor.frequency_ratio[0] * model.rotor.inertia_ratio[0]
        loss = c0 * (delta / (1 + delta) if model.through == "inertia" else delta)
        diss = diss - grid[None, :] * loss
    d_m = diss[:, 0]
    whitehead = whitehead_bound(n)
    if np.any(diss <= 0):
        return AmplificationBound(n_blades=n, engine_order=n_eo, forced_wave=m, frequency=w_m, dissipation=d_m,
                                  ratio=d_m[m] / d_m, wave_frequency=regime.eigenvalues.imag, bound=np.inf, band_bound=np.inf, whitehead=whitehead, omega=w,
                                  band_amplitude=np.full(w.size, np.inf), tuned_peak=float(np.max(1 / np.abs(z[m, 1:]))), regime="unstable")
    ratio = d_m[m] / d_m
    bound = float(_bound_of(ratio))
    tuned = float(np.max(1.0 / np.abs(z[m, 1:])))
    band = diss[:, 1:]
    per_w = _bound_of((band[m][None, :] / band).T) / band[m]          # (n_w,) bound on max_j |alpha_j(w)|
    spread = d_m.max() / d_m.min() - 1
    if spread <= rtol:
        kind = "uniform"
    elif ratio.max() <= 1 + rtol:
        kind = "forced least damped"
    else:
        kind = "non-uniform"
    return AmplificationBound(n_blades=n, engine_order=n_eo, forced_wave=m, frequency=w_m, dissipation=d_m,
                              ratio=ratio, wave_frequency=regime.eigenvalues.imag, bound=bound, band_bound=float(per_w.max() / tuned), whitehead=whitehead,
                              omega=w, band_amplitude=per_w, tuned_peak=tuned, regime=kind)
