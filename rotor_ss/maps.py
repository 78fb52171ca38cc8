"""Flutter maps: the flutter point of a blade row over a grid of design parameters (issue 15).

(The module is ``rotor_ss.maps``, so that ``rs.flutter_map`` stays the function.)

A designer asks where in the space of gap-to-chord ratio, stagger, Mach number, elastic axis,
inertia ratio and frequency ratio the row is free of flutter. :func:`flutter_map` answers on a
grid of any of them, for any aerodynamic model (a factory of the geometry), tuned or with a given
mistuning pattern, by the StateSpace route (transient fit and pole analysis,
:func:`~rotor_ss.find_flutter`) or the exact frequency-domain route (the singular harmonic blade
equations, :func:`~rotor_ss.frequency_domain_flutter`).

Cost. The aerodynamics dominate: one geometry's cascade solution takes seconds, one flutter point
a few hundredths of that. So the grid is split into geometries (the aerodynamic parameters
``gap_chord``, ``stagger_deg``, ``mach``) and, for each geometry, everything else:

* the coefficients of a geometry are computed once, about the leading edge, and moved exactly to
  every elastic axis of the grid (thesis, formulas after (2-33); ``rotor_ss.transfer_axis``): an
  axis grid costs no further cascade solution, and the fits at each axis are the fits
  ``fit_transient(aero, beta, axis=eta)`` would make, number for number;
* the structural parameters (inertia ratio, frequency ratio, damping) reuse the geometry's fit, and
  all the rotors of one fit go through the crossing kernel of ``find_flutter`` together (their state
  matrices stacked, one batched eigenvalue problem per block of rotors; a tuned rotor's matrix is
  block diagonal in its nodal diameters, (3-15)-(3-21), and is solved block by block);
* independent geometries run in chunks on an executor: ``concurrent.futures`` locally, or
  ``dask.distributed`` (a ``Client`` or its ``get_executor()``), with a progress bar. Every
  number depends only on its own geometry, so the map is the same whatever executor, chunk
  size or worker count ran it.

The least-stable damping at a design speed (when ``u_bar_design`` is given) is the damping ratio of the
least-stable mode there, from the same aerodynamics the route uses (the model's eigenvalues, or the p-k
iteration on the exact coefficients); without structural damping it is the aerodynamic damping zeta_A
of thesis Appendix B. Its zero contour and the contour u_bar = u_bar_design of the flutter speed are the
same flutter boundary seen two ways.
"""

from __future__ import annotations

import concurrent.futures as cf
import dataclasses
import io
import json
import math
import warnings
from dataclasses import dataclass

import numpy as np

from ._chunks import run_chunks
from ._frozen import ReadOnly
from ._validate import (aero_model, check_rotor, check_u_bar_range, integer, k_grid, positive_scalar, real_array,
                        tolerance)
from ._warnings import RotorSSWarning
from .aero.notation import transfer_axis
from .flutter import block_eigenvalues, flutter_mode, frequency_domain_flutter, state_space_crossings, u_bar_scan
from .model import cascade_matrices
from .multiblade import interblade_phase_angles, traveling_wave_angles
from .rotor import Rotor
from .transient import fit_transient, fit_transient_many

__all__ = ["FlutterMap", "flutter_map", "MAP_PARAMETERS", "FlutterMapWarning"]


class FlutterMapWarning(RotorSSWarning):
    """Warnings raised at some points of a flutter map, gathered into one message per kind."""


# name -> (group, lower bound, strict lower, upper bound, strict upper, meaning)
MAP_PARAMETERS = {
    "gap_chord": ("aero", 0.0, True, None, False, "gap-to-chord ratio s/c, > 0"),
    "stagger_deg": ("aero", -90.0, True, 90.0, True, "stagger angle in degrees, strictly between -90 and 90"),
    "mach": ("aero", 0.0, False, 1.0, True, "Mach number, 0 <= M < 1 (0: incompressible)"),
    "elastic_axis": ("axis", None, False, None, False, "elastic axis eta, fraction of chord aft of the "
                                                       "leading edge (0.5 = midchord)"),
    "inertia_ratio": ("structure", 0.0, True, None, False, "inertia ratio nu = I_alpha / (pi rho b^4), > 0"),
    "frequency_ratio": ("structure", 0.0, True, None, False, "frequency ratio gamma = omega_alpha / omega_0, > 0"),
    "damping_ratio": ("structure", 0.0, False, None, False, "structural damping ratio zeta, >= 0"),
}
_AERO = tuple(n for n, v in MAP_PARAMETERS.items() if v[0] == "aero")
_ROUTES = ("state-space", "exact")
_KINDS = np.array(["stable", "flutter", "divergence", "unstable"])
_DIRECTIONS = np.array(["", "forward", "backward", "standing"])

#: default refusal limits (``flutter_map(max_geometries=..., max_points=...)`` raises them)
MAX_GEOMETRIES = 20_000
MAX_POINTS = 2_000_000
_SECONDS_PER_GEOMETRY = 2.0       # a cascade solution and fit of N = 9 on one core (benchmarks/map.py)


# ---------------------------------------------------------------------- grid
def _grid_values(name, value):
    """One grid entry: a scalar (fixed) or a non-empty, strictly increasing 1-d axis, within bounds."""
    if name not in MAP_PARAMETERS:
        raise ValueError(f"flutter_map: unknown grid parameter {name!r}; allowed: {', '.join(MAP_PARAMETERS)}")
    group, lo, lo_strict, hi, hi_strict, meaning = MAP_PARAMETERS[name]
    arr = np.asarray(value) if not isinstance(value, (str, bytes)) else None
    if arr is None or isinstance(value, (bool, np.bool_)) or (arr.dtype == bool):
        raise TypeError(f"grid[{name!r}] must be a number or a 1-d array of numbers ({meaning}); got {value!r}")
    arr = real_array(f"grid[{name!r}]", value, ndim=(0, 1), allowed=meaning)
    if arr.ndim == 1 and arr.size == 0:
        raise ValueError(f"grid[{name!r}] is empty: give at least one value ({meaning})")
    bad = np.zeros(arr.shape, dtype=bool)
    if lo is not None:
        bad |= arr <= lo if lo_strict else arr < lo
    if hi is not None:
        bad |= arr >= hi if hi_strict else arr > hi
    if np.any(bad):
        raise ValueError(f"grid[{name!r}] must hold values of the {meaning}; got {np.atleast_1d(arr)[np.atleast_1d(bad)]}")
    if arr.ndim == 1 and arr.size > 1 and np.any(np.diff(arr) <= 0):
        raise ValueError(f"grid[{name!r}] must be strictly increasing (no repeated or reversed values); got "
                         f"{np.array2string(arr, precision=6, threshold=12)}")
    return arr


def _parse_grid(grid):
    if not isinstance(grid, dict):
        raise TypeError(f"grid must be a dict of parameter name -> value or 1-d array (allowed names: "
                        f"{', '.join(MAP_PARAMETERS)}); got {type(grid).__name__}")
    axes, fixed = {}, {}
    for name, value in grid.items():
        if not isinstance(name, str):
            raise TypeError(f"grid keys must be parameter names (str); got {name!r}")
        arr = _grid_values(name, value)
        if arr.ndim == 1:
            axes[name] = arr
        else:
            fixed[name] = float(arr)
    if not axes:
        raise ValueError("grid holds no axis: give at least one parameter as a 1-d array of values "
                         f"(allowed names: {', '.join(MAP_PARAMETERS)})")
    return axes, fixed


# ---------------------------------------------------------------------- aerodynamics
def default_aero(gap_chord, stagger_deg, mach=0.0):
    """The default aerodynamic factory: Whitehead's cascade at mach = 0, the subsonic cascade above.

    Parameters
    ----------
    gap_chord, stagger_deg : float
    mach : float
        0 (incompressible, :class:`~rotor_ss.WhiteheadCascade`) or 0 < M < 1
        (``rotor_ss.SubsonicCascade`` where this version has it).
    """
    from . import aero
    if mach == 0.0:
        return aero.WhiteheadCascade(gap_chord=gap_chord, stagger_deg=stagger_deg)
    subsonic = getattr(aero, "SubsonicCascade", None)
    if subsonic is None:
        raise ValueError(f"mach = {mach:g} needs a compressible cascade (rotor_ss.SubsonicCascade), which this "
                         "version does not have; use mach = 0 or pass aero= a factory that accepts mach")
    return subsonic(gap_chord=gap_chord, stagger_deg=stagger_deg, mach=mach)


class _SharedCoefficients:
    """One geometry's coefficients computed once about the leading edge and moved to any axis.

    ``coefficients(k, beta, axis)`` looks its (k, beta) arrays up, solving the model about the
    leading edge only the first time, and returns ``transfer_axis(A_LE, axis, 0)`` (thesis,
    formulas after (2-33)): exactly what the cascade itself returns for that axis (it solves about
    the leading edge and transfers the same way), so the fits it feeds are those of the model.
    """

    def __init__(self, model):
        self.model = model
        self._cache = {}

    def coefficients(self, k, beta=0.0, axis=0.0):
        k_arr, b_arr = np.asarray(k, dtype=float), np.asarray(beta, dtype=float)
        key = (k_arr.shape, k_arr.tobytes(), b_arr.shape, b_arr.tobytes())
        A = self._cache.get(key)
        if A is None:
            A = np.asarray(self.model.coefficients(k_arr, b_arr, axis=0.0))
            if len(self._cache) < 64:
                self._cache[key] = A
        return transfer_axis(A, float(axis), 0.0)

    def __repr__(self):
        return repr(self.model)


def _describe(factory):
    if isinstance(factory, _Constant):
        return repr(factory.model)
    return getattr(factory, "__qualname__", None) or getattr(factory, "__name__", None) or repr(factory)


def _make_aero(factory, kwargs):
    """Call the factory for one geometry; its failures name the geometry."""
    where = ", ".join(f"{k}={v:g}" for k, v in kwargs.items()) or "no geometry parameters"
    try:
        model = factory(**kwargs)
    except Exception as exc:
        raise ValueError(f"flutter_map: the aero factory {_describe(factory)} failed at {where}: "
                         f"{type(exc).__name__}: {exc}") from exc
    if not callable(getattr(model, "coefficients", None)):
        raise TypeError(f"flutter_map: the aero factory {_describe(factory)} returned {model!r} at {where}, which "
                        "has no coefficients(k, beta, axis) method")
    return model


# ---------------------------------------------------------------------- structure
def _structure_variant(rotor, values):
    """The reference rotor with inertia ratio, frequency ratio or damping set to grid values.

    A mistuned reference keeps its pattern: nu_j and gamma_j are scaled so that their means are
    the grid values; the damping ratio is set on every blade.
    """
    changes = {}
    if "inertia_ratio" in values:
        nu = rotor.inertia_ratio
        changes["inertia_ratio"] = values["inertia_ratio"] * nu / nu.mean()
        if rotor.mass_ratio is not None:          # keep r_alpha: nu = mu r_alpha^2
            changes["mass_ratio"] = rotor.mass_ratio * values["inertia_ratio"] / nu.mean()
    if "frequency_ratio" in values:
        g = rotor.frequency_ratio
        changes["frequency_ratio"] = values["frequency_ratio"] * g / g.mean()
    if "damping_ratio" in values:
        changes["damping_ratio"] = np.full(rotor.n_blades, values["damping_ratio"])
    return dataclasses.replace(rotor, **changes) if changes else rotor




@dataclass(frozen=True)
class _Spec:
    """Everything a worker needs besides its geometries (pickled once per chunk)."""

    factory: object
    aero_names: tuple
    rest_names: tuple
    rest_points: np.ndarray          # (n_rest, len(rest_names))
    fixed: dict
    rotor: Rotor
    route: str
    fit_options: dict
    fit_axis: float | None
    u_bar_range: tuple
    n_scan: int
    xtol: float
    k: np.ndarray | None
    u_bar_design: float | None


def _least_stable_exact(rotor, aero, eta, u_design, iterations=60):
    """min over the traveling waves and modes of Im(gamma) / |gamma| by the p-k iteration on the exact coefficients.

    Per wave beta_r of a tuned rotor (blade blocks M, C, K of :meth:`Rotor.structural_matrices`, motion
    exp(i gamma tau)): [-gamma^2 M + i gamma C + K - 2 u^2 A(k, beta_r)] x = 0 (thesis (B4), its bending-torsion
    form) with k = Re(gamma) / u for each mode, iterated to a fixed point (docs/theory.md (MAP2)); at the flutter
    point of the k method gamma is real, so the damping changes sign where the exact map's flutter speed crosses
    u_design. nan for a mistuned rotor (its modes mix the waves).
    """
    if not rotor.is_tuned:
        return np.nan
    n, d = rotor.n_blades, rotor.n_dof
    M, C, K = (X[0] for X in rotor.structural_matrices())
    dofs = [1] if d == 1 else [0, 1]
    beta = traveling_wave_angles(n)
    Minv = np.linalg.inv(M)
    u2 = 2.0 * u_design**2

    def roots(A):
        """The d physical roots gamma (Re gamma > 0) of each wave, by the companion matrix, (n, d)."""
        top = np.concatenate([np.zeros((n, d, d)), np.broadcast_to(np.eye(d), (n, d, d))], axis=2)
        bottom = np.concatenate([-Minv @ (K - u2 * A), np.broadcast_to(-Minv @ C, (n, d, d))], axis=2)
        lam = np.linalg.eigvals(np.concatenate([top, bottom], axis=1))          # lambda = i gamma
        gam = -1j * lam
        order = np.argsort(np.where(gam.real > 0, gam.real, np.inf), axis=1)[:, :d]
        return np.take_along_axis(gam, order, axis=1)

    gamma = roots(np.zeros((n, d, d), dtype=complex))                           # the structure's own modes
    for _ in range(iterations):
        new = np.empty_like(gamma)
        for i in range(d):                              # each mode at its own k
            k = np.maximum(gamma[:, i].real, 1e-6) / u_design
            A = np.asarray(aero.coefficients(k, beta, axis=eta))[:, dofs][:, :, dofs]
            cand = roots(A)
            pick = np.argmin(np.abs(cand - gamma[:, i:i + 1]), axis=1)          # the same mode as before
            new[:, i] = cand[np.arange(n), pick]
        done = np.max(np.abs(new - gamma)) < 1e-12
        gamma = new
        if done:
            break
    return float(np.min(gamma.imag / np.abs(gamma)))


_BLOCK = 32          # rotors per batched crossing search (keeps the stacked state matrices near 20 MB for N = 9)


def _crossings(cm, grid, structure, xtol, tuned):
    """The crossing kernel (docs/theory.md (K1)) on the eigenvalues of many rotors sharing one fit:
    :func:`rotor_ss.flutter.state_space_crossings`, tuned rotors solved nodal diameter by nodal diameter."""
    return state_space_crossings(cm, grid, structure=structure, xtol=xtol,
                                 eigenvalues=block_eigenvalues(cm) if tuned else None)


def _state_space_points(rotors, fit, spec):
    """find_flutter of every rotor with one fit, batched: the crossing kernel on the stacked models.

    The rule and the numbers of :func:`~rotor_ss.find_flutter`: the same scan grid, the crossing kernel of
    docs/theory.md (K1) on the eigenvalues of (3-32)-(3-34), the lowest onset, its mode by
    :func:`~rotor_ss.flutter_mode`; the structures of many rotors in one stack
    (``CascadeMatrices.structure_of``, one batched eigenvalue problem per block of rotors), tuned rotors
    solved nodal diameter by nodal diameter. Returns, per rotor, (FlutterResult or None, kind,
    unstable_at_start).
    """
    lo, hi = spec.u_bar_range
    grid = u_bar_scan(lo, hi, spec.n_scan)
    cm = cascade_matrices(rotors[0], fit)
    out = []
    for s in range(0, len(rotors), _BLOCK):
        block = rotors[s:s + _BLOCK]
        structure = cm.structure_of(block)
        scan = _crossings(cm, grid, structure, spec.xtol, all(r.is_tuned for r in block))
        cr = scan["crossings"]
        for c, rotor in enumerate(block):
            start = bool(scan["unstable_at_start"][c].any())
            onsets = np.flatnonzero((cr["case"] == c) & cr["onset"])
            if not onsets.size:
                out.append((None, "unstable" if start else "stable", start))
                continue
            i = onsets[np.argmin(cr["x"][onsets])]
            own = dataclasses.replace(cm, mass=structure[0][c], damping=structure[1][c], stiffness=structure[2][c])
            res = flutter_mode(own, float(cr["x"][i]), eigenvalue=cr["value"][i])   # = cascade_matrices(rotor, fit)
            out.append((res, res.kind, start))
    return out


def _geometry_chunk(items, spec):
    """Flutter points of a chunk of geometries: for each, every point of the rest of the grid."""
    n_geo, n_rest = len(items), spec.rest_points.shape[0]
    out = {
        "u_bar": np.full((n_geo, n_rest), np.nan), "k": np.full((n_geo, n_rest), np.nan),
        "frequency": np.full((n_geo, n_rest), np.nan), "kind": np.zeros((n_geo, n_rest), dtype=int),
        "nodal_diameter": np.full((n_geo, n_rest), -1), "direction": np.zeros((n_geo, n_rest), dtype=int),
        "interblade_phase": np.full((n_geo, n_rest), np.nan),
        "least_stable_damping": np.full((n_geo, n_rest), np.nan), "fit_error": np.full((n_geo, n_rest), np.nan),
        "outside_fit": np.zeros((n_geo, n_rest), dtype=bool),
        "unstable_at_start": np.zeros((n_geo, n_rest), dtype=bool),
        "warnings": np.empty(n_geo, dtype=object),
    }
    rest = [dict(zip(spec.rest_names, row)) for row in spec.rest_points]
    models, said = [], []
    for geometry in items:
        kwargs = {name: float(geometry[name]) for name in spec.aero_names}
        kwargs.update({name: spec.fixed[name] for name in _AERO if name in spec.fixed})
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            models.append(_SharedCoefficients(_make_aero(spec.factory, kwargs)))
        said.append({f"{w.category.__name__}: {w.message}" for w in caught})
    fits, fit_warnings = _batched_fits(models, spec, rest)
    for i in range(len(items)):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            _one_geometry(models[i], spec, rest, out, i, fits[i])
        out["warnings"][i] = tuple(sorted({f"{w.category.__name__}: {w.message}" for w in caught}
                                          | said[i] | fit_warnings[i]))
    return out


_FIT_BATCH = 16     # geometries per batched fit: larger batches lose more to memory traffic than they gain
                    # (48 geometries: 9.8 s in batches of 16, 13.7 s in one of 48); also the executor's chunk


def _batched_fits(models, spec, rest):
    """The least-squares fits of every geometry of a chunk, one :func:`rotor_ss.fit_transient_many` call per
    axis and batch (bit for bit the fits one geometry at a time); ({axis: fit} per geometry, their warnings).
    Other fits (the three-point method) are made per geometry in :func:`_one_geometry`."""
    fits = [{} for _ in models]
    said = [set() for _ in models]
    if spec.route != "state-space" or spec.fit_options.get("method", "least-squares") != "least-squares":
        return fits, said
    options = {n: v for n, v in spec.fit_options.items() if n != "method"}
    axes = [spec.fit_axis] if spec.fit_axis is not None else list(dict.fromkeys(_rest_axes(spec, rest)))
    beta = interblade_phase_angles(spec.rotor.n_blades)
    for eta in axes:
        for s in range(0, len(models), _FIT_BATCH):
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")                  # each fit keeps its own in info["warnings"]
                batch = fit_transient_many(models[s:s + _FIT_BATCH], beta, axis=eta, **options)
            for i, fit in enumerate(batch, start=s):
                fits[i][eta] = fit
                said[i].update(fit.info["warnings"])
    return fits, said


def _rest_axes(spec, rest):
    """The elastic axis of each structural point of the grid (its own, else the fixed one)."""
    return [values.get("elastic_axis", spec.fixed.get("elastic_axis")) for values in rest]


def _one_geometry(shared, spec, rest, out, i, fits):
    beta = interblade_phase_angles(spec.rotor.n_blades)
    etas = _rest_axes(spec, rest)
    rotors = [dataclasses.replace(_structure_variant(spec.rotor, {**spec.fixed, **values}), elastic_axis=eta)
              for values, eta in zip(rest, etas)]
    results = [None] * len(rest)
    if spec.route == "state-space":
        reference = None
        for eta in dict.fromkeys(etas):                  # the axes of the grid, in order
            if spec.fit_axis is None:
                fit = fits[eta] if eta in fits else fit_transient(shared, beta, axis=eta, **spec.fit_options)
            else:                        # one fit per geometry, moved exactly (after (2-33)) to every axis
                if reference is None:
                    reference = (fits[spec.fit_axis] if spec.fit_axis in fits
                                 else fit_transient(shared, beta, axis=spec.fit_axis, **spec.fit_options))
                fit = reference.transfer_axis(eta)
            idx = [j for j, e in enumerate(etas) if e == eta]
            points = _state_space_points([rotors[j] for j in idx], fit, spec)
            lo, hi = fit.k_range
            damping = None
            if spec.u_bar_design is not None:
                cm = cascade_matrices(rotors[idx[0]], fit)
                lam = cm.eigenvalues(spec.u_bar_design, structure=cm.structure_of([rotors[j] for j in idx]))
                lam = np.where(np.abs(lam) > 1e-12, lam, np.nan)
                damping = np.nanmin(-lam.real / np.abs(lam), axis=-1)
            for c, j in enumerate(idx):
                results[j] = points[c]
                out["fit_error"][i, j] = np.nan if fit.max_error is None else fit.max_error
                res = points[c][0]
                out["outside_fit"][i, j] = bool(res is not None and not (lo - 1e-9 <= res.k <= hi * (1 + 1e-9) + 1e-9))
                if damping is not None:
                    out["least_stable_damping"][i, j] = damping[c]
    else:
        for j, rotor in enumerate(rotors):
            res = frequency_domain_flutter(rotor, shared, u_bar_range=spec.u_bar_range, k=spec.k,
                                           xtol=min(spec.xtol, 1e-12))
            results[j] = (res if res.found else None, res.kind, bool(res.unstable_at_start))
            if spec.u_bar_design is not None:
                out["least_stable_damping"][i, j] = _least_stable_exact(rotor, shared, etas[j], spec.u_bar_design)
    for j, (res, kind, start) in enumerate(results):
        out["kind"][i, j] = int(np.flatnonzero(_KINDS == kind)[0])
        out["unstable_at_start"][i, j] = start
        if res is not None:
            out["u_bar"][i, j], out["k"][i, j], out["frequency"][i, j] = res.u_bar, res.k, res.frequency
            if res.nodal_diameter is not None:
                out["nodal_diameter"][i, j] = res.nodal_diameter
                out["direction"][i, j] = int(np.flatnonzero(_DIRECTIONS == res.direction)[0])
                out["interblade_phase"][i, j] = res.interblade_phase


# ---------------------------------------------------------------------- result
def _frozen(arr):
    return np.array(arr, copy=True)                # a copy; FlutterMap (ReadOnly) makes it read-only


_FIELDS = ("kind", "u_bar", "k", "frequency", "nodal_diameter", "direction", "interblade_phase",
           "least_stable_damping", "fit_error", "outside_fit", "unstable_at_start")


@dataclass(frozen=True, eq=False)
class FlutterMap(ReadOnly):
    """Flutter points over a grid of design parameters (:func:`flutter_map`).

    Every array has the grid's shape, one axis per entry of :attr:`names`, in that order
    (``coordinates[name]`` holds its values).

    Attributes
    ----------
    names : tuple of str
        The grid's axes.
    coordinates : mapping
        name -> 1-d array of its values (read-only).
    fixed : mapping
        The parameters held fixed (name -> value).
    kind : ndarray of str
        "flutter", "divergence", "stable" (no onset in ``u_bar_range``) or "unstable"
        (unstable at the lower end of the range and no onset in it).
    u_bar, k, frequency : ndarray
        Flutter reduced velocity U / (omega_0 b), reduced frequency gamma / u_bar (3-35) and
        frequency gamma = omega / omega_0 (nan where none).
    nodal_diameter : ndarray of int
        min(r, N - r) of the flutter mode's dominant traveling wave (-1 where none).
    direction : ndarray of str
        "forward", "backward", "standing" ("" where none).
    interblade_phase : ndarray
        Dominant interblade phase angle in (-pi, pi] (radians; nan where none).
    least_stable_damping : ndarray
        Damping ratio of the least-stable mode at ``u_bar_design`` (nan without it): StateSpace
        route, min -Re p / |p| over the eigenvalues of the model (3-32)-(3-34); exact route, min
        Im gamma / |gamma| over the traveling waves and modes by the p-k iteration on the exact
        coefficients (tuned rotors; nan for a mistuned one). Without structural damping it is the aerodynamic
        damping zeta_A of the least-stable wave (thesis Appendix B, (B7)); negative where the row
        flutters at the design speed.
    fit_error : ndarray
        Largest error of the transient fit used (StateSpace route; nan on the exact route).
    outside_fit : ndarray of bool
        The flutter k lies outside the fit's k range (the fit extrapolates there).
    unstable_at_start : ndarray of bool
        Some mode is unstable already at the lowest speed searched.
    route : str
        "state-space" or "exact".
    u_bar_range : tuple
    u_bar_design : float or None
    n_blades : int
    aero : str
        The aerodynamic factory.
    warnings : tuple of str
        Warnings raised at some points, with how many geometries raised them.
    """

    names: tuple
    coordinates: dict
    fixed: dict
    kind: np.ndarray
    u_bar: np.ndarray
    k: np.ndarray
    frequency: np.ndarray
    nodal_diameter: np.ndarray
    direction: np.ndarray
    interblade_phase: np.ndarray
    least_stable_damping: np.ndarray
    fit_error: np.ndarray
    outside_fit: np.ndarray
    unstable_at_start: np.ndarray
    route: str
    u_bar_range: tuple
    u_bar_design: float | None
    n_blades: int
    aero: str
    warnings: tuple = ()

    @property
    def shape(self):
        """The grid's shape, one entry per axis of :attr:`names`."""
        return self.u_bar.shape

    @property
    def found(self):
        """True where the map found a flutter or divergence point."""
        return (self.kind == "flutter") | (self.kind == "divergence")

    @property
    def margin(self):
        """u_bar / u_bar_design - 1 (negative: the row flutters below the design speed); needs u_bar_design."""
        if self.u_bar_design is None:
            raise ValueError("margin needs the design speed: flutter_map(..., u_bar_design=...)")
        return np.where(self.found, self.u_bar / self.u_bar_design - 1.0, np.inf)

    def index(self, **coordinates):
        """The grid index of the point with these coordinates (each must be a value of its axis)."""
        idx = []
        for name in self.names:
            if name not in coordinates:
                raise ValueError(f"index: give a value for every axis ({', '.join(self.names)}); {name!r} is missing")
            values = self.coordinates[name]
            hit = np.flatnonzero(np.isclose(values, coordinates[name], rtol=1e-12, atol=1e-12))
            if hit.size != 1:
                raise ValueError(f"index: {name} = {coordinates[name]!r} is not a value of the axis {values}")
            idx.append(int(hit[0]))
        unknown = set(coordinates) - set(self.names)
        if unknown:
            raise ValueError(f"index: {', '.join(sorted(unknown))} is not an axis of this map ({', '.join(self.names)})")
        return tuple(idx)

    def point(self, **coordinates):
        """The fields of one grid point as a dict (coordinates included)."""
        i = self.index(**coordinates)
        return self._record(i)

    def _record(self, i):
        rec = {name: float(self.coordinates[name][j]) for name, j in zip(self.names, i)}
        for name in _FIELDS:
            v = getattr(self, name)[i]
            if isinstance(v, (np.floating, float)):
                rec[name] = None if np.isnan(v) else float(v)
            elif isinstance(v, (np.bool_, bool)):
                rec[name] = bool(v)
            elif isinstance(v, (np.integer, int)):
                rec[name] = int(v)
            else:
                rec[name] = str(v)
        return rec

    def records(self):
        """One dict per grid point (C order), coordinates and fields."""
        return [self._record(i) for i in np.ndindex(*self.shape)]

    def to_dict(self):
        """JSON-friendly: the grid (names, coordinates, fixed), the settings and every field as nested lists."""
        def values(arr):
            if arr.dtype.kind == "f":
                return np.where(np.isnan(arr), None, arr).tolist()
            return arr.tolist()
        return {"names": list(self.names), "coordinates": {n: self.coordinates[n].tolist() for n in self.names},
                "fixed": dict(self.fixed), "route": self.route, "u_bar_range": list(self.u_bar_range),
                "u_bar_design": self.u_bar_design, "n_blades": self.n_blades, "aero": self.aero,
                "warnings": list(self.warnings), **{name: values(getattr(self, name)) for name in _FIELDS}}

    def to_json(self, path=None, indent=None):
        """The map as JSON (:meth:`to_dict`); written to ``path`` when given. Returns the text."""
        text = json.dumps(self.to_dict(), indent=indent)
        if path is not None:
            with open(path, "w", encoding="utf-8") as fh:
                fh.write(text)
        return text

    def to_csv(self, path=None):
        """One row per grid point: the coordinates, then the fields (empty where none). Returns the text."""
        buf = io.StringIO()
        columns = list(self.names) + list(_FIELDS)
        buf.write(",".join(columns) + "\n")
        for rec in self.records():
            buf.write(",".join("" if rec[c] is None else (repr(rec[c]) if isinstance(rec[c], float) else str(rec[c]))
                               for c in columns) + "\n")
        text = buf.getvalue()
        if path is not None:
            with open(path, "w", encoding="utf-8", newline="") as fh:
                fh.write(text)
        return text

    def to_dataframe(self):
        """A ``pandas.DataFrame``, one row per grid point (pandas is optional: ImportError if absent)."""
        try:
            import pandas as pd
        except ImportError:
            raise ImportError("FlutterMap.to_dataframe needs pandas, which rotor_ss does not install; "
                              "`pip install pandas`, or use to_csv() / to_json() / records()") from None
        return pd.DataFrame.from_records(self.records(), columns=list(self.names) + list(_FIELDS))

    def plot(self, field="u_bar", ax=None, title=None, **kwargs):
        """Contour chart with the flutter boundary: :func:`rotor_ss.plot.flutter_map_plot`."""
        from .plot import flutter_map_plot
        return flutter_map_plot(self, field=field, ax=ax, title=title, **kwargs)

    def __repr__(self):
        grid = " x ".join(f"{n}[{self.coordinates[n].size}]" for n in self.names)
        return (f"FlutterMap({grid}, route={self.route!r}, N={self.n_blades}, flutter at "
                f"{int(self.found.sum())} of {self.u_bar.size} points)")


# ---------------------------------------------------------------------- entry point
def _resolve_executor(executor):
    if executor is None or isinstance(executor, cf.Executor):
        return executor
    if callable(getattr(executor, "get_executor", None)):          # a dask.distributed Client
        return executor.get_executor()
    return executor


def flutter_map(rotor, grid, *, aero=None, route="state-space", fit_options=None, fit_axis=None, u_bar_range=(0.0, 10.0),
                u_bar_design=None, n_scan=41, xtol=1e-10, k=None, executor=None,
                chunk_size=None, progress=None, max_geometries=MAX_GEOMETRIES, max_points=MAX_POINTS):
    """Flutter speed, frequency, nodal diameter and direction over a grid of design parameters.

    Each grid point is the flutter point :func:`~rotor_ss.find_flutter` gives (StateSpace route:
    the transient fit ``fit_transient(aero, beta_r, axis=eta, **fit_options)`` at the rotor's
    angles beta_r = 2 pi r / N, r = 0..N/2, and the pole analysis (3-26)-(3-35)) or that
    :func:`~rotor_ss.frequency_domain_flutter` gives (exact route: the singular harmonic blade
    equations (B4) with the unfitted coefficients), for the rotor with that point's parameters.
    Cost and determinism: see the module docstring.

    Parameters
    ----------
    rotor : Rotor
        The reference blade row (tuned, or mistuned: a given pattern of blade frequencies is kept
        at every point, scaled to the grid's mean frequency ratio and inertia ratio).
    grid : dict
        Parameter name -> a 1-d array (an axis of the map, strictly increasing) or a scalar (held
        fixed). Names (:data:`MAP_PARAMETERS`): ``gap_chord``, ``stagger_deg``, ``mach`` (passed
        to the aero factory), ``elastic_axis`` (eta; required, here or on the rotor),
        ``inertia_ratio``, ``frequency_ratio``, ``damping_ratio`` (replace the rotor's).
    aero : callable or AeroModel, optional
        Factory of the aerodynamic model, called once per geometry with the aero parameters of the
        grid as keywords (``aero(gap_chord=..., stagger_deg=..., mach=...)``; only those the grid
        gives). Default :func:`default_aero` (Whitehead's cascade, the subsonic cascade for
        mach > 0). A model itself (anything with ``coefficients``) serves a grid without aero
        parameters. Must be picklable to run on a process pool.
    route : {"state-space", "exact"}
    fit_options : dict, optional
        Keywords of :func:`~rotor_ss.fit_transient` (StateSpace route), e.g.
        ``{"method": "least-squares", "lags": 3}``; default its defaults.
    fit_axis : float, optional
        StateSpace route: fit each geometry once about this axis and move the fit exactly to every
        elastic axis of the grid (``TransientAero.transfer_axis``, formulas after (2-33)) instead of
        fitting at every axis (the default, None). Cheaper by the number of axes; the fit's errors
        move with it (``fit_error`` is the error about ``fit_axis``).
    u_bar_range : (float, float)
        Speeds searched (the exact route allows u_max = inf).
    u_bar_design : float, optional
        Design (operating) reduced velocity: the map then holds the least-stable aerodynamic
        damping there and :attr:`FlutterMap.margin`.
    n_scan, xtol
        :func:`~rotor_ss.find_flutter`'s scan points and tolerance on u_bar.
    k : array_like, optional
        :func:`~rotor_ss.frequency_domain_flutter`'s k grid (exact route; default its own).
    executor : concurrent.futures.Executor or dask.distributed.Client, optional
        Runs the geometries in chunks (a process pool, or a dask client); default in this process.
        Worker processes inherit the BLAS threads of this one: with as many workers as cores, set
        ``OPENBLAS_NUM_THREADS=1`` (or the MKL / OMP equivalent) before numpy loads, or the threads
        oversubscribe the cores (dask's workers do this themselves).
    chunk_size : int, optional
        Geometries per chunk (default: all at once without an executor; with one, chunks of up to 16
        geometries, at least 16 chunks: a chunk fits its cascades in one batched call, and the chunks
        keep the workers evenly loaded). The map is the same whatever the chunking.
    progress : None, bool or callable
        Progress bar over the geometries (see :func:`~rotor_ss.forced_response_sweep`).
    max_geometries, max_points : int
        Refuse grids beyond these (the error gives the work estimate).

    Returns
    -------
    FlutterMap

    Examples
    --------
    >>> rotor = rs.Rotor(9, 86.2)
    >>> m = rs.flutter_map(rotor, {"gap_chord": [0.75, 1.0, 1.25], "stagger_deg": [30.0, 45.0],
    ...                            "elastic_axis": 0.5})                                  # doctest: +SKIP
    >>> m.u_bar.shape                                                                      # doctest: +SKIP
    (3, 2)
    """
    check_rotor(rotor)
    axes, fixed = _parse_grid(grid)
    if route not in _ROUTES:
        raise ValueError(f"route must be one of {', '.join(map(repr, _ROUTES))}; got {route!r}")
    if "elastic_axis" not in axes and "elastic_axis" not in fixed:
        eta = getattr(rotor, "elastic_axis", None)
        if eta is None:
            raise ValueError("flutter_map needs the elastic axis: give grid['elastic_axis'] (a value or an axis), "
                             "e.g. 0.5 for midchord, or Rotor(..., elastic_axis=...)")
        fixed["elastic_axis"] = float(eta)
    if aero is None:
        factory = default_aero
        missing = [n for n in ("gap_chord", "stagger_deg") if n not in axes and n not in fixed]
        if missing:
            raise ValueError(f"the default aero factory (Whitehead's cascade) needs {' and '.join(missing)} in the "
                             "grid (a value or an axis)")
    elif callable(getattr(aero, "coefficients", None)):
        given = [n for n in _AERO if n in axes or n in fixed]
        if given:
            raise ValueError(f"aero is a model ({aero!r}), not a factory, but the grid gives {', '.join(given)}: "
                             "pass a factory aero(gap_chord=..., ...) for a geometry grid")
        model = aero_model(aero)
        factory = _Constant(model)
    elif callable(aero):
        factory = aero
    else:
        raise TypeError(f"aero must be a factory aero(gap_chord=..., stagger_deg=..., mach=...) or an aerodynamic "
                        f"model with coefficients(k, beta, axis); got {aero!r}")
    if fit_options is None:
        fit_options = {}
    if not isinstance(fit_options, dict):
        raise TypeError(f"fit_options must be a dict of fit_transient keywords; got {fit_options!r}")
    if route == "exact" and (fit_options or fit_axis is not None):
        raise ValueError("fit_options and fit_axis apply to the StateSpace route only (the exact route fits nothing)")
    if fit_axis is not None:
        if isinstance(fit_axis, (bool, np.bool_)):
            raise TypeError(f"fit_axis must be a number (an elastic axis eta); got {fit_axis!r}")
        fit_axis = float(real_array("fit_axis", fit_axis, ndim=0,
                                    allowed="a finite elastic axis eta (fraction of chord aft of the leading edge)"))
    for bad in ("aero", "beta", "axis"):
        if bad in fit_options:
            raise ValueError(f"fit_options may not set {bad!r}: the map gives the aero model, the rotor's angles "
                             "and the grid's elastic axis")
    lo, hi = check_u_bar_range(u_bar_range, infinite_max=route == "exact")
    for name, value in (("u_bar_design", u_bar_design), ("xtol", xtol)):
        if isinstance(value, (bool, np.bool_)):
            raise TypeError(f"{name} must be a number; got {value!r}")
    if u_bar_design is not None:
        u_bar_design = positive_scalar("u_bar_design", u_bar_design,
                                       allowed="finite and > 0 (design reduced velocity U / (omega_0 b))")
    n_scan = integer("n_scan", n_scan, minimum=3)
    xtol = tolerance("xtol", xtol)
    if k is not None:
        k = k_grid(k, tail=False)             # each point's scan adds the low-frequency tail (its model known)
    max_geometries = integer("max_geometries", max_geometries, minimum=1)
    max_points = integer("max_points", max_points, minimum=1)

    names = tuple(axes)
    aero_names = tuple(n for n in names if MAP_PARAMETERS[n][0] == "aero")
    rest_names = tuple(n for n in names if MAP_PARAMETERS[n][0] != "aero")
    aero_shape = tuple(axes[n].size for n in aero_names)
    rest_shape = tuple(axes[n].size for n in rest_names)
    n_geo = math.prod(aero_shape)
    n_rest = math.prod(rest_shape)
    if n_geo > max_geometries or n_geo * n_rest > max_points:
        hours = n_geo * _SECONDS_PER_GEOMETRY / 3600
        raise ValueError(f"flutter_map: the grid asks for {n_geo} geometries (aerodynamic solutions, about "
                         f"{hours:.3g} CPU-hours at ~{_SECONDS_PER_GEOMETRY:g} s each) and {n_geo * n_rest} flutter "
                         f"points; the limits are max_geometries={max_geometries}, max_points={max_points}. Coarsen "
                         "the grid, or raise the limits if you mean it")

    geometries = np.empty(n_geo, dtype=object)
    for i, idx in enumerate(np.ndindex(*aero_shape)):
        geometries[i] = {n: float(axes[n][j]) for n, j in zip(aero_names, idx)}
    rest_points = np.array([[axes[n][j] for n, j in zip(rest_names, idx)] for idx in np.ndindex(*rest_shape)],
                           dtype=float).reshape(n_rest, len(rest_names))
    spec = _Spec(factory=factory, aero_names=aero_names, rest_names=rest_names, rest_points=rest_points,
                 fixed=dict(fixed), rotor=rotor, route=route, fit_options=dict(fit_options), fit_axis=fit_axis,
                 u_bar_range=(lo, hi),
                 n_scan=n_scan, xtol=xtol, k=k, u_bar_design=u_bar_design)
    executor = _resolve_executor(executor)
    if chunk_size is None:
        chunk_size = max(1, min(_FIT_BATCH, n_geo // 16)) if executor is not None else n_geo
    out = run_chunks(_geometry_chunk, geometries, (spec,), chunk_size, executor, progress, "flutter map",
                     unit="geometry")

    # (n_geo, n_rest) -> the grid's shape in the order of `names`
    order = aero_names + rest_names
    perm = [order.index(n) for n in names]

    def shaped(arr):
        return _frozen(np.transpose(arr.reshape(aero_shape + rest_shape), perm))

    counts = {}
    for messages in out["warnings"]:
        for text in messages:
            counts[text] = counts.get(text, 0) + 1
    notes = tuple(f"{text} ({c} of {n_geo} geometries)" for text, c in sorted(counts.items()))
    result = FlutterMap(
        names=names, coordinates={n: _frozen(axes[n]) for n in names},
        fixed=dict(fixed), kind=shaped(_KINDS[out["kind"]]), u_bar=shaped(out["u_bar"]),
        k=shaped(out["k"]), frequency=shaped(out["frequency"]), nodal_diameter=shaped(out["nodal_diameter"]),
        direction=shaped(_DIRECTIONS[out["direction"]]), interblade_phase=shaped(out["interblade_phase"]),
        least_stable_damping=shaped(out["least_stable_damping"]), fit_error=shaped(out["fit_error"]),
        outside_fit=shaped(out["outside_fit"]), unstable_at_start=shaped(out["unstable_at_start"]),
        route=route, u_bar_range=(lo, hi), u_bar_design=u_bar_design, n_blades=rotor.n_blades,
        aero=_describe(factory), warnings=notes)
    if notes:
        warnings.warn("flutter_map: " + "; ".join(notes), FlutterMapWarning, stacklevel=2)
    if result.outside_fit.any():
        warnings.warn(f"flutter_map: at {int(result.outside_fit.sum())} of {result.u_bar.size} points the flutter k "
                      "lies outside the range the transient fit covers (see FlutterMap.outside_fit)",
                      FlutterMapWarning, stacklevel=2)
    return result


@dataclass(frozen=True)
class _Constant:
    """A factory that returns one model (an aero model given for a grid without geometry)."""

    model: object

    def __call__(self):
        return self.model
