"""Flutter points of many mistuned rotors at once (thesis Sections 3.2-3.3)."""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from .._frozen import ReadOnly
from .._validate import MAX_GRID_POINTS, check_u_bar_range, integer, tolerance
from ..flutter import state_space_crossings, u_bar_scan
from ._chunks import run_chunks
from .model import as_model

__all__ = ["FlutterSweep", "flutter_sweep"]


def _flutter_chunk(gamma, model, grid, xtol):
    """Lowest onset of every member by the crossing kernel (the rule of find_flutter, docs/theory.md (K1))."""
    cm = model.matrices
    structure = model.structure(gamma)
    R = gamma.shape[0]
    scan = state_space_crossings(cm, grid, structure=structure, xtol=xtol)
    cr = scan["crossings"]
    start = scan["unstable_at_start"].any(axis=1)
    u_f = np.full(R, np.nan)
    p = np.full(R, np.nan + 1j * np.nan)
    kind = np.where(start, 3, 0)                       # 0 stable, 1 flutter, 2 divergence, 3 unstable
    on = np.flatnonzero(cr["onset"])
    # crossings are sorted by case, then u_bar: the first onset of each case is its lowest
    cases, first = np.unique(cr["case"][on], return_index=True)
    pick = on[first]
    u_f[cases] = cr["x"][pick]
    pc = cr["value"][pick]
    p[cases] = pc
    kind[cases] = np.where(np.abs(pc.imag) < 1e-7, 2, 1)
    return {"u_bar": u_f, "eigenvalue": p, "kind": kind, "unstable_at_start": start}


_KINDS = np.array(["stable", "flutter", "divergence", "unstable"])


@dataclass(frozen=True, eq=False)
class FlutterSweep(ReadOnly):
    """Flutter points of many mistuned rotors (thesis Sections 3.2-3.3; batched :func:`~rotor_ss.find_flutter`).

    Attributes
    ----------
    frequency_ratios : ndarray (R, N)
    u_bar : ndarray (R,)
        Flutter (or divergence) reduced velocity; nan where none in range.
    eigenvalue : ndarray of complex (R,)
        Critical eigenvalue there (Im >= 0).
    kind : ndarray of str (R,)
        "flutter", "divergence", "stable" (no onset in range) or "unstable" (at the
        lower end already, and no onset in range).
    tuned_u_bar : float
        The tuned reference rotor's flutter point (nan if none).
    u_bar_range : tuple
    unstable_at_start : ndarray of bool (R,)
        Members with a branch unstable already at the lower end of the range
        (their later onsets are kept, as :func:`~rotor_ss.find_flutter`'s).
    """

    frequency_ratios: np.ndarray
    u_bar: np.ndarray
    eigenvalue: np.ndarray
    kind: np.ndarray
    tuned_u_bar: float
    u_bar_range: tuple
    unstable_at_start: np.ndarray = None

    @property
    def frequency(self):
        """gamma = Im p of the critical eigenvalue."""
        return np.abs(self.eigenvalue.imag)

    @property
    def k(self):
        """Flutter reduced frequency gamma / u_bar (3-35)."""
        return self.frequency / self.u_bar

    @property
    def relative(self):
        """u_bar / tuned u_bar (the flutter margin mistuning buys)."""
        return self.u_bar / self.tuned_u_bar


def flutter_sweep(rotor, fit, frequency_ratios, u_bar_range=(0.0, 10.0), *, through="inertia",
                  n_scan=41, xtol=1e-10, executor=None, chunk_size=32, progress=None):
    """Flutter points of given mistuning patterns, batched (thesis Sections 3.2-3.3).

    The rule of :func:`~rotor_ss.find_flutter` (the crossing kernel, docs/theory.md (K1)), member by
    member but all at once: the eigenvalues on the same ``n_scan`` points of ``u_bar_range`` (one
    ``numpy.linalg.eigvals`` call for every member and grid point) are sorted into branches, the
    intervals that need it refined adaptively and every crossing followed along its branch to
    ``xtol`` (one batched eigenvalue call per step); each member's flutter point is its lowest onset.

    Parameters
    ----------
    rotor : Rotor or MistuningModel
    fit : TransientAero
    frequency_ratios : array_like (R, N)
    u_bar_range : (float, float)
        Scanned as in find_flutter (:func:`rotor_ss.flutter.u_bar_scan`).
    n_scan : int
    xtol : float
    executor, chunk_size, progress
        See :func:`forced_response_sweep`.

    Returns
    -------
    FlutterSweep
    """
    model = as_model(rotor, fit, through)
    g = model.check_frequencies(frequency_ratios)
    lo, hi = check_u_bar_range(u_bar_range)
    n_scan = integer("n_scan", n_scan, minimum=3, maximum=MAX_GRID_POINTS)
    xtol = tolerance("xtol", xtol)
    grid = u_bar_scan(lo, hi, n_scan)
    tuned = _flutter_chunk(model.tuned_frequencies[None], model, grid, xtol)
    out = run_chunks(_flutter_chunk, g, (model, grid, xtol), chunk_size, executor, progress, "flutter")
    start = out["unstable_at_start"]
    if start.any() or tuned["unstable_at_start"][0]:
        who = f"{int(start.sum())} of {g.shape[0]} members" + (" and the tuned rotor" if tuned["unstable_at_start"][0]
                                                               else "")
        warnings.warn(f"{who} are unstable already at u_bar = {grid[0]:g}, the lower end of the search; their "
                      "later onsets are kept (the flutter point is the lowest onset, unstable_at_start flags "
                      "them): lower u_bar_range[0] to see below", RuntimeWarning, stacklevel=2)
    return FlutterSweep(frequency_ratios=g, u_bar=out["u_bar"], eigenvalue=out["eigenvalue"],
                        kind=_KINDS[out["kind"]], tuned_u_bar=float(tuned["u_bar"][0]), u_bar_range=(lo, hi),
                        unstable_at_start=start)
