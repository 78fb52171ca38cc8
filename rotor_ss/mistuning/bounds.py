"""Whitehead's bound (1 + sqrt N) / 2 on the mistuned forced-response amplification and the damping regime
of a rotor that decides whether it applies."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._frozen import ReadOnly
from .._validate import check_u_bar, integer, nonnegative_scalar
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
