"""Engine-order forced response of many mistuned rotors at once (thesis (4-6)-(4-14), Section 4.1)."""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from .._crossings import round_off
from .._frozen import ReadOnly
from .._validate import check_u_bar, frequency_grid, integer
from ._chunks import run_chunks
from ._kernels import golden_maximum
from .bounds import DampingRegime, regime_of
from .model import as_model

__all__ = ["batched_frequency_response", "ForcedResponseSweep", "forced_response_sweep"]


def batched_frequency_response(rotor, fit, u_bar, engine_order, frequency_ratios, omega, *, through="inertia"):
    """Engine-order frequency response of many mistuned rotors at once (thesis (4-6)-(4-14)).

    Every member's state matrix is decomposed once (one ``numpy.linalg.eig``
    call on the stack, V^-1 b by one batched solve), and

        alpha(i w) = C V diag(1 / (i w - lambda)) V^-1 b

    is evaluated at all frequencies by batched matrix products. b is the
    engine-order input T (1, -i) of (4-9) ('eo_cos' - i 'eo_sin' of
    :func:`~rotor_ss.cascade_ss` with ``engine_order``); the result equals
    ``control.frequency_response`` of each member's StateSpace model.

    Parameters
    ----------
    rotor : Rotor or MistuningModel
        Tuned reference rotor.
    fit : TransientAero or None
    u_bar : float
    engine_order : int
    frequency_ratios : array_like (R, N)
        Blade frequencies of the members.
    omega : array_like (n_w,)
        Forcing frequencies n Omega / omega_0 (tau time).

    Returns
    -------
    ndarray of complex, shape (R, n_w, N)
        Blade torsion amplitudes alpha_j per unit force amplitude f_n.
    """
    model = as_model(rotor, fit, through)
    return model.frequency_response(frequency_ratios, u_bar, engine_order, omega)


def _peaks(mr, omega, refine=True):
    """Largest blade amplitude of each model over the grid, refined by golden section between grid neighbours."""
    H = np.abs(mr.response(omega))                                      # (R, n_w, N)
    R, nw, n = H.shape
    flat = H.reshape(R, -1).argmax(axis=1)
    iw, blade = np.divmod(flat, n)
    peak = H[np.arange(R), iw, blade]
    where = omega[iw]
    if refine and nw >= 3:
        lo = omega[np.maximum(iw - 1, 0)]
        hi = omega[np.minimum(iw + 1, nw - 1)]
        x, f = golden_maximum(lambda w: np.abs(mr.response_at(w)).max(axis=1), lo, hi)
        better = f > peak
        peak = np.where(better, f, peak)
        where = np.where(better, x, where)
        blade = np.where(better, np.abs(mr.response_at(x)).argmax(axis=1), blade)
    return peak, where, blade


def forced_chunk(gamma, model, u_bar, engine_order, omega, refine):
    mr = model.modal_response(gamma, u_bar, engine_order)
    peak, where, blade = _peaks(mr, omega, refine)
    unstable = np.any(mr.eigenvalues.real > round_off(mr.eigenvalues), axis=1)
    return {"peak": peak, "peak_frequency": where, "peak_blade": blade, "unstable": unstable}


def default_omega(model, regime, frequency_ratios, n_omega):
    """Frequency band holding every member's resonances: the tuned modes scaled by the extreme blade frequencies."""
    f = regime.eigenvalues.imag
    ref = model.tuned_frequencies.mean()
    g = np.asarray(frequency_ratios) / ref
    width = 10.0 * max(regime.decay_rate.max(), 1e-4)
    lo = f.min() * min(g.min(), 1.0) - width
    hi = f.max() * max(g.max(), 1.0) + width
    return np.linspace(max(lo, 1e-3), hi, n_omega)


def tuned_peak(model, u_bar, engine_order, omega, regime):
    mr = model.modal_response(model.tuned_frequencies[None], u_bar, engine_order)
    peak, where, _ = _peaks(mr, omega)
    p = regime.eigenvalues[regime.forced_wave]
    if p.real < 0:                               # and right at the forced wave's resonance
        x, f = golden_maximum(lambda w: np.abs(mr.response_at(w)).max(axis=1),
                              np.array([p.imag + 4 * p.real]), np.array([p.imag - 4 * p.real]), iterations=60)
        if f[0] > peak[0]:
            peak, where = f, x
    return float(peak[0]), float(where[0])


@dataclass(frozen=True, eq=False)
class ForcedResponseSweep(ReadOnly):
    """Engine-order forced-response peaks of many mistuned rotors (thesis Section 4.1, Figures 16-19).

    Attributes
    ----------
    frequency_ratios : ndarray (R, N)
        Blade frequencies of the members.
    peak : ndarray (R,)
        Largest blade torsion amplitude max_j max_w |alpha_j| of each member.
    peak_frequency : ndarray (R,)
        Forcing frequency of that peak (omega / omega_0).
    peak_blade : ndarray of int (R,)
        Blade that has it.
    unstable : ndarray of bool (R,)
        Members with an eigenvalue in the right half-plane (flutter): their
        harmonic response is not a steady state (a warning is issued).
    tuned_peak, tuned_peak_frequency : float
        The tuned rotor's resonant amplitude (every blade the same) and frequency.
    amplification : ndarray (R,)
        peak / tuned_peak.
    omega : ndarray
        The frequency grid searched (peaks refined between grid points).
    u_bar : float
    engine_order : int
    regime : DampingRegime
    """

    frequency_ratios: np.ndarray
    peak: np.ndarray
    peak_frequency: np.ndarray
    peak_blade: np.ndarray
    unstable: np.ndarray
    tuned_peak: float
    tuned_peak_frequency: float
    omega: np.ndarray
    u_bar: float
    engine_order: int
    regime: DampingRegime

    @property
    def amplification(self):
        return self.peak / self.tuned_peak


def forced_response_sweep(rotor, fit, u_bar, engine_order, frequency_ratios, omega=None, *, through="inertia",
                          n_omega=400, refine=True, executor=None, chunk_size=32, progress=None):
    """Forced-response peaks and amplification of given mistuning patterns (thesis (4-6)-(4-14), Section 4.1).

    Each member's engine-order response alpha_j(i w) is evaluated on the
    frequency grid from its eigendecomposition (:func:`batched_frequency_response`),
    the largest |alpha_j| is refined between grid points by a vectorized
    golden-section search, and divided by the tuned rotor's resonant
    amplitude: the amplification factor that Whitehead's bound limits.

    Parameters
    ----------
    rotor : Rotor or MistuningModel
        Tuned reference rotor.
    fit : TransientAero or None
    u_bar : float
        Reduced velocity (below flutter).
    engine_order : int
        n of (4-3); the tuned rotor responds in traveling wave -n mod N.
    frequency_ratios : array_like (R, N)
    omega : array_like, optional
        Frequency grid; default ``n_omega`` points over the band of the tuned
        modes scaled by the extreme blade frequencies, plus 10 decay rates.
    through
        See :class:`MistuningModel` (ignored for a MistuningModel).
    refine : bool
        Refine each peak between grid points.
    executor : concurrent.futures.Executor, optional
        Run the chunks there (process pool, ``dask.distributed`` client executor).
    chunk_size : int
        Members per chunk (each chunk is one batched eigenvalue call).
    progress : None, bool or callable
        None: a tqdm bar if tqdm is installed and the output is a terminal;
        True: always show; False: never; a callable is called as
        ``progress(done, total)`` after each chunk.

    Returns
    -------
    ForcedResponseSweep
    """
    model = as_model(rotor, fit, through)
    g = model.check_frequencies(frequency_ratios)
    u = float(check_u_bar(u_bar))
    n = integer("engine_order", engine_order, minimum=0)
    regime = regime_of(model, u, n)
    if omega is None:
        w = default_omega(model, regime, g, integer("n_omega", n_omega, minimum=3))
    else:
        w = frequency_grid(omega)
    tuned, tuned_w = tuned_peak(model, u, n, w, regime)
    out = run_chunks(forced_chunk, g, (model, u, n, w, bool(refine)), chunk_size, executor, progress,
                      "forced response")
    n_bad = int(out["unstable"].sum())
    if regime.regime == "unstable" or n_bad:
        who = f"{n_bad} of {g.shape[0]} members" + (" and the tuned rotor" if regime.regime == "unstable" else "")
        warnings.warn(f"{who} are unstable (flutter) at u_bar = {u:g}: their harmonic response is no steady "
                      "state; lower u_bar", RuntimeWarning, stacklevel=2)
    return ForcedResponseSweep(frequency_ratios=g, peak=out["peak"], peak_frequency=out["peak_frequency"],
                               peak_blade=out["peak_blade"], unstable=out["unstable"], tuned_peak=tuned,
                               tuned_peak_frequency=tuned_w,
                               omega=w, u_bar=u, engine_order=n, regime=regime)
