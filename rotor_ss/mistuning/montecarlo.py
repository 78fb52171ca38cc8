"""Monte Carlo of random mistuning: seeded samples, the forced-response amplification and the flutter u_bar."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._frozen import ReadOnly
from .._validate import check_work, choice, flag, integer, real_array
from .bounds import DampingRegime, whitehead_bound
from .flutter import flutter_sweep
from .forced import forced_response_sweep
from .model import as_model

__all__ = ["mistuning_samples", "MonteCarloStatistics", "MonteCarloResult", "monte_carlo_forced_response",
           "monte_carlo_flutter"]


def mistuning_samples(n_blades, std, n_samples, seed=None, distribution="normal", keep_mean=True):
    """Random blade frequencies of many rotors, (n_samples, N), drawn at once from one generator.

    gamma_ij = 1 + delta_ij with delta normal (standard deviation ``std``) or
    uniform (half-width sqrt(3) std, the same standard deviation), rescaled
    so that each rotor's mean frequency is 1 when ``keep_mean`` (omega_0 stays
    the mean blade frequency, (3-23)). Row i does not depend on n_samples, so
    a larger run extends a smaller one.

    Parameters
    ----------
    n_blades : int
    std : float
        Standard deviation of the deviations (e.g. 0.02 for 2 %).
    n_samples : int
    seed : int, numpy.random.SeedSequence or numpy.random.Generator, optional
    distribution : {"normal", "uniform"}
    keep_mean : bool

    Returns
    -------
    ndarray (n_samples, N)
    """
    n = integer("n_blades", n_blades, minimum=1)
    m = integer("n_samples", n_samples, minimum=1)
    check_work(f"{m} samples of {n} blade frequencies", memory=32.0 * m * n,
               advice="draw fewer samples at once (rows do not depend on n_samples: a larger run extends a smaller one)")
    std = float(real_array("std", std, minimum=0.0, ndim=0, allowed="finite and >= 0 (standard deviation)"))
    choice("distribution", distribution, ("normal", "uniform"))
    keep_mean = flag("keep_mean", keep_mean)
    rng = seed if isinstance(seed, np.random.Generator) else np.random.default_rng(seed)
    if distribution == "normal":
        delta = rng.normal(0.0, std, (m, n))
    else:
        delta = rng.uniform(-np.sqrt(3.0) * std, np.sqrt(3.0) * std, (m, n))
    gamma = 1.0 + delta
    if np.any(gamma <= 0):
        raise ValueError(f"std = {std:g} gives non-positive blade frequencies; use a smaller std")
    return gamma / gamma.mean(axis=1, keepdims=True) if keep_mean else gamma


@dataclass(frozen=True)
class MonteCarloStatistics(ReadOnly):
    """Summary of Monte Carlo samples (nan samples, e.g. no flutter in range, left out and counted)."""

    n: int
    n_missing: int
    mean: float
    std: float
    minimum: float
    maximum: float
    percentiles: dict

    @classmethod
    def of(cls, values, percentiles=(5, 50, 95, 99)):
        v = np.asarray(values, dtype=float)
        ok = v[np.isfinite(v)]
        if ok.size == 0:
            nan = float("nan")
            return cls(v.size, v.size, nan, nan, nan, nan, {float(q): nan for q in percentiles})
        return cls(n=int(v.size), n_missing=int(v.size - ok.size), mean=float(ok.mean()),
                   std=float(ok.std(ddof=1)) if ok.size > 1 else 0.0, minimum=float(ok.min()),
                   maximum=float(ok.max()),
                   percentiles={float(q): float(x) for q, x in zip(percentiles, np.percentile(ok, percentiles))})

    def __str__(self):
        pct = ", ".join(f"p{q:g} {x:.4g}" for q, x in self.percentiles.items())
        miss = f" ({self.n_missing} missing)" if self.n_missing else ""
        return (f"n = {self.n}{miss}: mean {self.mean:.4g}, std {self.std:.3g}, min {self.minimum:.4g}, "
                f"max {self.maximum:.4g}, {pct}")


@dataclass(frozen=True, eq=False)
class MonteCarloResult(ReadOnly):
    """Random-mistuning Monte Carlo of one quantity (forced-response amplification or flutter u_bar).

    Attributes
    ----------
    quantity : str
        "amplification" (largest blade peak over the tuned peak) or "flutter u_bar".
    values : ndarray (n_samples,)
        The quantity for every sample (nan: no flutter in range).
    tuned : float
        Its tuned value (1 for the amplification; the tuned flutter u_bar).
    frequency_ratios : ndarray (n_samples, N)
        The samples' blade frequencies.
    std, distribution, seed, through :
        How they were drawn (:func:`mistuning_samples`).
    statistics : MonteCarloStatistics
        Mean, std, extremes, percentiles of ``values``.
    bound : float or None
        Whitehead's (1 + sqrt N) / 2 (amplification only).
    regime : DampingRegime or None
    sweep : ForcedResponseSweep or FlutterSweep
        The per-sample details (peak frequency and blade; flutter frequency, kind).
    """

    quantity: str
    values: np.ndarray
    tuned: float
    frequency_ratios: np.ndarray
    std: float
    distribution: str
    seed: object
    through: str
    statistics: MonteCarloStatistics
    bound: float | None
    regime: DampingRegime | None
    sweep: object

    @property
    def n_samples(self):
        return self.values.size

    @property
    def fraction_of_bound(self):
        """Largest sample over Whitehead's bound (amplification only)."""
        return None if self.bound is None else float(np.nanmax(self.values) / self.bound)

    def exceedance(self, level):
        """Fraction of the samples above ``level``."""
        v = self.values[np.isfinite(self.values)]
        return float(np.mean(v > level)) if v.size else float("nan")

    def plot(self, ax=None, bins="auto", title=None, **kwargs):
        """Histogram of the samples with the tuned value, the mean and (amplification) Whitehead's bound:
        :func:`rotor_ss.plot.monte_carlo_plot` (a ``control.ControlPlot``)."""
        from ..plot import monte_carlo_plot
        return monte_carlo_plot(self, ax=ax, bins=bins, title=title, **kwargs)


def _mc_frequencies(model, std, n_samples, seed, distribution, keep_mean):
    return model.tuned_frequencies[None, :] * mistuning_samples(model.n_blades, std, n_samples, seed,
                                                                distribution, keep_mean)


def monte_carlo_forced_response(rotor, fit, u_bar, engine_order, std, n_samples=200, seed=None, *,
                                distribution="normal", keep_mean=True, through="inertia", omega=None,
                                n_omega=400, executor=None, chunk_size=32, progress=None):
    """Monte Carlo of the engine-order forced-response amplification of randomly mistuned rotors.

    Draws ``n_samples`` blade-frequency patterns at once (:func:`mistuning_samples`,
    one seeded generator: the result does not depend on ``executor`` or
    ``chunk_size``), and for each the largest blade peak of the engine-order
    response (4-6)-(4-14) over the tuned peak (:func:`forced_response_sweep`).
    Thesis Section 4.1: mistuning generally worsens the forced response.

    Parameters
    ----------
    rotor : Rotor or MistuningModel
        Tuned reference rotor.
    fit : TransientAero or None
    u_bar : float
    engine_order : int
    std : float
        Standard deviation of the blade frequency deviations.
    n_samples : int
    seed : int, SeedSequence or Generator, optional
    distribution : {"normal", "uniform"}
    keep_mean, through, omega, n_omega, executor, chunk_size, progress
        See :func:`mistuning_samples` and :func:`forced_response_sweep`.

    Returns
    -------
    MonteCarloResult
        ``values`` = amplification; ``bound`` = Whitehead's; ``regime`` says
        whether the bound applies.
    """
    model = as_model(rotor, fit, through)
    g = _mc_frequencies(model, std, n_samples, seed, distribution, keep_mean)
    sweep = forced_response_sweep(model, None, u_bar, engine_order, g, omega, n_omega=n_omega, executor=executor,
                                  chunk_size=chunk_size, progress=progress)
    amp = sweep.amplification
    return MonteCarloResult(quantity="amplification", values=amp, tuned=1.0, frequency_ratios=g, std=float(std),
                            distribution=distribution, seed=seed, through=model.through,
                            statistics=MonteCarloStatistics.of(amp), bound=whitehead_bound(model.n_blades),
                            regime=sweep.regime, sweep=sweep)


def monte_carlo_flutter(rotor, fit, std, n_samples=200, seed=None, *, distribution="normal", keep_mean=True,
                        through="inertia", u_bar_range=(0.0, 10.0), n_scan=41, xtol=1e-10,
                        executor=None, chunk_size=32, progress=None):
    """Monte Carlo of the flutter reduced velocity of randomly mistuned rotors (thesis Section 3.3).

    Mistuning generally raises the flutter speed (Section 3.3, Figures 9-12);
    this gives its distribution for random blade frequencies, batched
    (:func:`flutter_sweep`). Samples are drawn up front from one seeded
    generator (:func:`mistuning_samples`).

    Returns
    -------
    MonteCarloResult
        ``values`` = flutter u_bar (nan where none in range), ``tuned`` = the
        tuned rotor's; ``sweep.relative`` = values / tuned.
    """
    model = as_model(rotor, fit, through)
    g = _mc_frequencies(model, std, n_samples, seed, distribution, keep_mean)
    sweep = flutter_sweep(model, None, g, u_bar_range, n_scan=n_scan, xtol=xtol, executor=executor,
                          chunk_size=chunk_size, progress=progress)
    return MonteCarloResult(quantity="flutter u_bar", values=sweep.u_bar, tuned=sweep.tuned_u_bar,
                            frequency_ratios=g, std=float(std), distribution=distribution, seed=seed,
                            through=model.through, statistics=MonteCarloStatistics.of(sweep.u_bar), bound=None,
                            regime=None, sweep=sweep)
