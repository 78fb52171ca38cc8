"""Intentional mistuning: the blade-frequency pattern of a given strength that buys the most flutter margin
without raising the forced response beyond a cap (issue 15; thesis Section 3.3, Figure 12, Chapter 4).

Alternate mistuning raises the flutter speed of the thesis's rotor (Section 3.3): detuning neighbouring
blades decouples the traveling waves that the airloads drive unstable. The same detuning spreads an
engine-order excitation over several waves and can raise the largest blade response (Chapter 4;
Whitehead's bound (1 + sqrt N) / 2 and its refinement :func:`~rotor_ss.martel_bound`). A designer
wants the pattern with the best trade: :func:`intentional_mistuning`

1. builds the candidate patterns of one strength delta = max_j |gamma_j / gamma_0 - 1| (mean blade
   frequency kept, thesis (3-23)): alternate (3-25), the harmonic families
   cos(2 pi h j / N + phase), seeded random families, and the user's own;
2. evaluates their flutter points (:func:`~rotor_ss.flutter_sweep`) and their forced-response
   amplification at every chosen engine order (:func:`~rotor_ss.forced_response_sweep`), all
   patterns of a family in one batched call;
3. refines the best admissible pattern by a compass (pattern) search inside the strength box: moves
   of +-step between neighbouring blades (which keep the mean frequency), every move of a sweep
   evaluated in one batched call, the step halved when no move improves the flutter margin within
   the cap;
4. reports every pattern it evaluated with its margin and amplification (per engine order and the
   worst), the Pareto front of margin against amplification, and the best pattern within the cap.

Everything is deterministic (the random families are drawn from one seeded generator).
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from .._frozen import ReadOnly
from .._validate import check_u_bar, check_work, choice, integer, positive_scalar, real_array
from .bounds import whitehead_bound
from .flutter import flutter_sweep
from .forced import forced_response_sweep
from .model import as_model

__all__ = ["mistuning_patterns", "IntentionalMistuning", "intentional_mistuning"]

_FAMILIES = ("alternate", "harmonic", "random")


def _number(name, value, check, **kw):
    """A number checked by a _validate helper; True / False are refused (they are not numbers here)."""
    if isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} must be a number; got {value!r}")
    return check(name, value, **kw)


def _normalized(shapes, strength, norm):
    """Deviation patterns of the given strength: mean removed, scaled so that max |d| (or rms d) = strength."""
    p = shapes - shapes.mean(axis=1, keepdims=True)
    scale = np.abs(p).max(axis=1) if norm == "peak" else np.sqrt(np.mean(p**2, axis=1))
    keep = scale > 1e-12
    return strength * p[keep] / scale[keep, None], keep


def mistuning_patterns(n_blades, strength, families=_FAMILIES, *, harmonics=None, phases=4, n_random=16, seed=0,
                       norm="peak"):
    """Candidate mistuning patterns of one strength: relative blade frequency deviations d_j, mean zero.

    Blade j has gamma_j = gamma_0 (1 + d_j) (the mean blade frequency stays omega_0, thesis (3-23)).

    Parameters
    ----------
    n_blades : int
    strength : float
        max_j |d_j| (``norm="peak"``, a manufacturing tolerance) or the rms of d (``norm="rms"``).
    families : sequence of str
        "alternate" (even blades high, odd low, thesis (3-25); for odd N the high blades are
        (N + 1) / 2, as Rotor.alternate_mistuned), "harmonic" (cos(2 pi h j / N + phase) for
        h = 1..N/2 and ``phases`` phases in [0, pi / h)), "random" (uniform in [-1, 1], seeded).
    harmonics : sequence of int, optional
        The h of the harmonic family (default 1..floor(N/2)).
    phases : int
        Phases per harmonic.
    n_random : int
    seed : int
    norm : {"peak", "rms"}

    Returns
    -------
    deviations : ndarray (P, N)
    labels : list of str
    """
    n = integer("n_blades", n_blades, minimum=2)
    delta = _number("strength", strength, positive_scalar,
                    allowed="finite and > 0 (relative frequency deviation, e.g. 0.02)")
    if delta >= 1:
        raise ValueError(f"strength must be < 1 (a relative frequency deviation); got {strength!r}")
    choice("norm", norm, ("peak", "rms"))
    if isinstance(families, str):
        families = (families,)
    for fam in families:
        choice("families", fam, _FAMILIES)
    phases = integer("phases", phases, minimum=1)
    n_random = integer("n_random", n_random, minimum=0)
    n_harmonic = (n // 2 if harmonics is None else len(harmonics)) * phases
    count = 1.0 + n_harmonic + n_random
    check_work(f"{count:.0f} mistuning patterns of {n} blades", memory=count * (24.0 * n + 80.0),
               advice="ask for fewer patterns (n_random, phases, harmonics)")
    j = np.arange(n)
    shapes, labels = [], []
    if "alternate" in families:
        shapes.append(np.where(j % 2 == 0, 1.0, -1.0)[None])
        labels.append(["alternate"])
    if "harmonic" in families:
        hs = range(1, n // 2 + 1) if harmonics is None else [integer("harmonics", h, minimum=1, maximum=n - 1)
                                                              for h in harmonics]
        rows, names = [], []
        for h in hs:
            for q in range(phases):
                phi = np.pi * q / (phases * h)
                rows.append(np.cos(2 * np.pi * h * j / n + phi))
                names.append(f"harmonic h={h} phase={np.rad2deg(phi):.0f}deg")
        shapes.append(np.array(rows).reshape(-1, n))
        labels.append(names)
    if "random" in families and n_random:
        rng = np.random.default_rng(seed)
        shapes.append(rng.uniform(-1.0, 1.0, (n_random, n)))
        labels.append([f"random #{i}" for i in range(n_random)])
    if not shapes:
        raise ValueError("families selects no pattern (give at least one of 'alternate', 'harmonic', 'random' with "
                         "a positive n_random)")
    dev, keep = _normalized(np.vstack(shapes), delta, norm)
    flat = [name for group in labels for name in group]
    return dev, [name for name, k in zip(flat, keep) if k]


@dataclass(frozen=True, eq=False)
class IntentionalMistuning(ReadOnly):
    """Every mistuning pattern an :func:`intentional_mistuning` search evaluated, and the choice.

    Attributes
    ----------
    deviations : ndarray (P, N)
        d_j = gamma_j / gamma_0 - 1 of each pattern.
    frequency_ratios : ndarray (P, N)
    family : ndarray of str (P,)
        "alternate", "harmonic h=.. phase=..", "random #..", "user #..", "refined".
    u_bar : ndarray (P,)
        Flutter reduced velocity (nan where none in range).
    margin : ndarray (P,)
        u_bar / tuned u_bar - 1 (the flutter margin the pattern buys).
    amplification_by_order : ndarray (P, n_orders)
        Largest blade peak over the tuned peak at each engine order (forced response at ``u_bar_forced``).
    amplification : ndarray (P,)
        The worst over the engine orders.
    feasible : ndarray of bool (P,)
        Amplification within the cap (and the pattern stable at ``u_bar_forced``).
    pareto : ndarray of bool (P,)
        No other pattern has a margin at least as large and an amplification at least as small, one of
        them strictly.
    best : int or None
        Index of the largest margin among the feasible patterns.
    tuned_u_bar : float
    strength : float
    engine_orders : tuple of int
    u_bar_forced : float
    amplification_cap : float or None
    whitehead_bound : float
    n_blades : int
    """

    deviations: np.ndarray
    frequency_ratios: np.ndarray
    family: np.ndarray
    u_bar: np.ndarray
    margin: np.ndarray
    amplification_by_order: np.ndarray
    amplification: np.ndarray
    feasible: np.ndarray
    pareto: np.ndarray
    best: int | None
    tuned_u_bar: float
    strength: float
    engine_orders: tuple
    u_bar_forced: float
    amplification_cap: float | None
    whitehead_bound: float
    n_blades: int

    @property
    def best_pattern(self):
        """d_j of the best feasible pattern (None if no pattern meets the cap)."""
        return None if self.best is None else self.deviations[self.best]

    def front(self):
        """Indices of the Pareto front, by increasing amplification."""
        idx = np.flatnonzero(self.pareto)
        return idx[np.argsort(self.amplification[idx])]

    def summary(self, rows=None):
        """Text table of the Pareto front (and the best), every row with its amplification at each engine order."""
        head = (f"{'pattern':<30} {'margin %':>9} {'u_bar':>8} " + " ".join(f"{'EO ' + str(n):>8}"
                                                                       for n in self.engine_orders) + "  worst")
        lines = [f"intentional mistuning, strength {100 * self.strength:g} %: tuned flutter u_bar = "
                 f"{self.tuned_u_bar:.5g}; forced response at u_bar = {self.u_bar_forced:g}"
                 + ("" if self.amplification_cap is None else f", cap {self.amplification_cap:g}")
                 + f"; Whitehead's bound {self.whitehead_bound:.3f}", head]
        idx = list(self.front()) if rows is None else list(rows)
        if self.best is not None and self.best not in idx:
            idx.append(self.best)
        for i in idx:
            mark = " *" if i == self.best else ""
            lines.append(f"{self.family[i]:<30} {100 * self.margin[i]:9.3f} {self.u_bar[i]:8.4f} "
                         + " ".join(f"{a:8.4f}" for a in self.amplification_by_order[i])
                         + f" {self.amplification[i]:7.4f}{mark}")
        return "\n".join(lines)

    def plot(self, ax=None, title=None):
        """Flutter margin against amplification with the Pareto front: :func:`rotor_ss.plot.pareto_plot`."""
        from ..plot import pareto_plot
        return pareto_plot(self, ax=ax, title=title)


def _pareto(margin, amplification):
    """Non-dominated: maximize margin, minimize amplification (nan margins never on the front)."""
    m = np.where(np.isfinite(margin), margin, -np.inf)
    a = np.where(np.isfinite(amplification), amplification, np.inf)
    ge = (m[None, :] >= m[:, None]) & (a[None, :] <= a[:, None])
    strict = (m[None, :] > m[:, None]) | (a[None, :] < a[:, None])
    dominated = np.any(ge & strict, axis=1)
    return ~dominated & np.isfinite(m) & np.isfinite(a)


def intentional_mistuning(rotor, fit, strength, *, u_bar_forced, engine_orders, amplification_cap=None,
                          families=_FAMILIES, patterns=None, harmonics=None, phases=4, n_random=16, seed=0,
                          norm="peak", refine=True, max_sweeps=12, through="inertia",
                          u_bar_range=(0.0, 10.0), n_scan=41, n_omega=400, executor=None, progress=False):
    """Search mistuning patterns of one strength for the largest flutter margin within a forced-response cap.

    See the module docstring for the method. The flutter margin of a pattern is u_bar / u_bar_tuned - 1
    (thesis Section 3.3, Figure 12); its amplification is the largest blade peak over the tuned peak,
    the worst of the engine orders (thesis (4-6)-(4-14); Whitehead's bound (1 + sqrt N) / 2 and
    :func:`~rotor_ss.martel_bound` say how large it can get).

    Parameters
    ----------
    rotor : Rotor or MistuningModel
        The tuned reference rotor.
    fit : TransientAero
    strength : float
        delta: max_j |d_j| of every pattern (``norm="peak"``) or its rms.
    u_bar_forced : float
        Reduced velocity of the forced response (the operating point, below flutter).
    engine_orders : int or sequence of int
    amplification_cap : float, optional
        Largest admissible amplification (e.g. 1.2); default none.
    families, harmonics, phases, n_random, seed, norm
        The candidate patterns (:func:`mistuning_patterns`).
    patterns : array_like (P, N), optional
        Your own deviation patterns d_j (used as given; a pattern beyond the strength raises).
    refine : bool
        Compass search from the best feasible candidate.
    max_sweeps : int
        Sweeps of the compass search at most (each: 2N moves in one batched evaluation).
    through
        See :class:`MistuningModel`.
    u_bar_range, n_scan
        The flutter search (:func:`~rotor_ss.flutter_sweep`).
    n_omega : int
        Frequencies of the forced-response grid.
    executor, progress
        Run the batched evaluations on an executor (:func:`~rotor_ss.flutter_sweep`).

    Returns
    -------
    IntentionalMistuning
    """
    model = as_model(rotor, fit, through)
    if model.fit is None:
        raise ValueError("intentional_mistuning needs aerodynamics (fit): without airloads there is no flutter")
    n = model.n_blades
    delta = _number("strength", strength, positive_scalar, allowed="finite and > 0 (relative frequency deviation)")
    if delta >= 1:
        raise ValueError(f"strength must be < 1 (a relative frequency deviation); got {strength!r}")
    u_forced = float(_number("u_bar_forced", u_bar_forced, lambda n, v: check_u_bar(v, name=n)))
    orders = np.atleast_1d(np.asarray(engine_orders))
    if orders.ndim != 1 or orders.size == 0:
        raise ValueError(f"engine_orders must be an integer or a non-empty list of integers; got {engine_orders!r}")
    orders = tuple(integer("engine_orders", int(o) if isinstance(o, np.integer) else o, minimum=0) for o in orders)
    cap = None if amplification_cap is None else _number(
        "amplification_cap", amplification_cap, positive_scalar,
        allowed="finite and > 0 (largest blade peak over the tuned peak)")
    max_sweeps = integer("max_sweeps", max_sweeps, minimum=0)
    choice("norm", norm, ("peak", "rms"))
    dev, labels = mistuning_patterns(n, delta, families, harmonics=harmonics, phases=phases, n_random=n_random,
                                     seed=seed, norm=norm) if families else (np.zeros((0, n)), [])
    if patterns is not None:
        user = real_array("patterns", patterns, ndim=(1, 2), allowed="relative blade frequency deviations d_j")
        user = np.atleast_2d(user)
        if user.shape[1] != n:
            raise ValueError(f"patterns must have one column per blade, shape (P, {n}); got shape {user.shape}")
        size = np.abs(user).max(axis=1) if norm == "peak" else np.sqrt(np.mean(user**2, axis=1))
        if np.any(size > delta * (1 + 1e-9)) or np.any(user <= -1):
            raise ValueError(f"patterns beyond the strength {delta:g} ({norm}): {size.max():.4g}; scale them or raise "
                             "strength")
        dev = np.vstack([dev, user])
        labels += [f"user #{i}" for i in range(user.shape[0])]
    if dev.shape[0] == 0:
        raise ValueError("no candidate pattern: give families or patterns")
    g0 = model.tuned_frequencies

    def evaluate(d):
        gamma = g0[None] * (1.0 + d)
        fl = flutter_sweep(model, None, gamma, u_bar_range, n_scan=n_scan, executor=executor, progress=progress)
        amp = np.empty((d.shape[0], len(orders)))
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)       # unstable members are marked below
            for c, eo in enumerate(orders):
                fr = forced_response_sweep(model, None, u_forced, eo, gamma, n_omega=n_omega, executor=executor,
                                           progress=progress)
                amp[:, c] = np.where(fr.unstable, np.inf, fr.amplification)
        return fl.u_bar, amp, fl.tuned_u_bar

    u, amp, tuned = evaluate(dev)
    if not np.isfinite(tuned):
        raise ValueError(f"the tuned rotor has no flutter point in u_bar_range = {u_bar_range}: no margin to buy")
    if tuned <= u_forced:
        raise ValueError(f"u_bar_forced = {u_forced:g} is not below the tuned flutter speed {tuned:.4g}: the forced "
                         "response there is no steady state")
    family = list(labels)

    def feasible_of(u_, a_):
        worst = a_.max(axis=1)
        return np.isfinite(u_) & np.isfinite(worst) & (worst <= (np.inf if cap is None else cap))

    if refine and max_sweeps:
        ok = feasible_of(u, amp)
        if ok.any():
            start = int(np.flatnonzero(ok)[np.argmax(u[ok])])
            d, best_u = dev[start].copy(), u[start]
            step = delta / 4
            moves = []
            for jj in range(n):                              # +-step between neighbours keeps the mean
                e = np.zeros(n)
                e[jj], e[(jj + 1) % n] = 1.0, -1.0
                moves += [e, -e]
            moves = np.array(moves)
            for _ in range(max_sweeps):
                trial = d[None] + step * moves
                size = np.abs(trial).max(axis=1) if norm == "peak" else np.sqrt(np.mean(trial**2, axis=1))
                inside = size <= delta * (1 + 1e-12)
                if not inside.any():
                    step /= 2
                    continue
                tu, ta, _ = evaluate(trial[inside])
                dev, u, amp = np.vstack([dev, trial[inside]]), np.concatenate([u, tu]), np.vstack([amp, ta])
                family += ["refined"] * int(inside.sum())
                good = feasible_of(tu, ta) & (tu > best_u * (1 + 1e-9))
                if good.any():
                    k = int(np.flatnonzero(good)[np.argmax(tu[good])])
                    d, best_u = trial[inside][k], tu[k]
                else:
                    step /= 2
                    if step < delta / 64:
                        break
    worst = amp.max(axis=1)
    margin = u / tuned - 1.0
    ok = feasible_of(u, amp)
    best = int(np.flatnonzero(ok)[np.argmax(u[ok])]) if ok.any() else None
    arrays = [np.array(a) for a in (dev, g0[None] * (1.0 + dev), family, u, margin, amp, worst, ok,
                                    _pareto(margin, worst))]
    return IntentionalMistuning(*arrays, best=best, tuned_u_bar=float(tuned), strength=delta, engine_orders=orders,
                                u_bar_forced=u_forced, amplification_cap=cap, whitehead_bound=whitehead_bound(n),
                                n_blades=n)
