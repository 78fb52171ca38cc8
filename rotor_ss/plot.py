"""Figures of the two source documents, drawn from the toolkit's result objects.

Every function returns a :class:`control.ControlPlot` (``.figure``, ``.axes``,
``.lines``, ``.legend``): python-control draws the figures it has a plot for
(stability loci and eigenvalues through :func:`control.pole_zero_plot` on a
:class:`control.PoleZeroData`, Bode plots through :func:`control.bode_plot`,
time responses through :func:`control.time_response_plot`) and the others are
plain matplotlib axes wrapped in the same container, so that a caller treats
them alike (``cplt.figure.savefig(...)``, ``cplt.axes[0, 0].set_xlim(...)``).

Analyses do not draw; this module takes what they return:

================================  ==========================================  ============================
function                          figure                                      takes
================================  ==========================================  ============================
:func:`stability_locus_plot`      thesis Figures 7, 9, 10                     ``stability_locus`` result
:func:`eigenvalue_plot`           thesis Figures 11, 17                       StateSpace models
:func:`flutter_sweep_plot`        thesis Figure 12                            ``flutter_sweep``
:func:`flutter_mode_plot`         thesis Figure 13                            ``FlutterResult`` objects
:func:`coefficient_plot`          thesis Figures 2, 4-6                       :func:`coefficient_comparison`
:func:`damping_sweep_plot`        report 001 Figures 5, 7                     ``damping_sweep`` results
:func:`damping_vs_phase_plot`     zeta_A against the interblade phase angle   a ``damping_sweep`` result
:func:`decay_rate_plot`           thesis Figure 8 (Appendix B)                arrays
:func:`static_unbalance_plot`     report 001 Figure 8                         ``static_unbalance_sweep``
:func:`flutter_points_plot`       u_bar of every interblade phase angle       ``FlutterPoints``
:func:`monte_carlo_plot`          random mistuning statistics                 ``monte_carlo_*`` results
:func:`kussner_plot`              thesis Figure 15                            ``step_gust_response``
:func:`indicial_plot`             cascade Kussner / Wagner functions          ``IndicialResponse``
:func:`frequency_response_plot`   thesis Figures 16, 18, 19 (blades)          ``FrequencyResponseData``
:func:`modal_response_plot`       thesis Figures 20-22 (modal amplitudes)     ``FrequencyResponseData``
:func:`impulse_plot`              thesis Figure 23                            ``TimeResponseData``
================================  ==========================================  ============================

Compressible flow (issue 11): :func:`damping_against_phase_plot` (zeta_A against the interblade phase
angle at several Mach numbers with the acoustic resonances marked, from ``damping_against_phase``) and
:func:`mach_flutter_plot` (flutter speed against Mach number, from ``mach_sweep``).

matplotlib is imported when a function is called, not with the module.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from ._frozen import ReadOnly

__all__ = [
    "stability_locus_plot", "eigenvalue_plot", "flutter_sweep_plot", "flutter_mode_plot",
    "CoefficientComparison", "coefficient_comparison", "coefficient_plot",
    "damping_sweep_plot", "damping_vs_phase_plot", "decay_rate_plot", "static_unbalance_plot", "flutter_points_plot",
    "monte_carlo_plot", "use_agg",
    "kussner_plot", "indicial_plot", "frequency_response_plot", "modal_response_plot", "impulse_plot", "save",
    "quasi_steady_map_plot", "damping_against_phase_plot", "mach_flutter_plot",
]

TYPE_NAMES = {(0, 0): "A_A", (0, 1): "A_B", (1, 0): "A_C", (1, 1): "A_D"}
RE_LABEL = "Re p = a / omega_0  (growth rate per unit tau = omega_0 t; > 0: flutter)"
IM_LABEL = "Im p = gamma = omega / omega_0"


# ------------------------------------------------------------------------ helpers
def _plt():
    import matplotlib.pyplot as plt
    return plt


def _control_plot(fig, axes, lines=None, legend=None):
    """Wrap matplotlib axes in a ``control.ControlPlot`` (2-d array of axes, lines per axes)."""
    from control import ControlPlot
    axes = np.atleast_2d(np.asarray(axes, dtype=object))
    if lines is None:
        lines = np.empty(axes.shape, dtype=object)
        for idx in np.ndindex(axes.shape):
            lines[idx] = list(axes[idx].get_lines())
    return ControlPlot(lines, axes, fig, legend)


def _axes(ax, nrows=1, ncols=1, figsize=None, **kwargs):
    """Existing axes (one or an array) or a new figure with nrows x ncols axes; returns (fig, 2-d axes)."""
    plt = _plt()
    if ax is None:
        fig, axes = plt.subplots(nrows, ncols, figsize=figsize, squeeze=False, **kwargs)
        return fig, axes
    axes = np.atleast_2d(np.asarray(ax, dtype=object))
    if axes.size != nrows * ncols:
        raise ValueError(f"ax must hold {nrows * ncols} axes for this figure; got {axes.size}")
    return axes.flat[0].figure, axes.reshape(nrows, ncols)


def use_agg():
    """Select matplotlib's non-interactive Agg backend unless pyplot is already in use (scripts, the CLI)."""
    import sys
    import matplotlib
    if "matplotlib.pyplot" not in sys.modules:
        matplotlib.use("Agg")


def _tight_bbox(fig, dpi):
    """The extent ``bbox_inches="tight"`` crops to (padded as savefig pads it), from the figure's layout alone.

    savefig's "tight" first draws the whole figure (drawing disabled) to find it, then draws it again; the
    extent needs the layout of the artists, not their drawing, so here it comes from ``get_tightbbox`` and
    the figure is drawn once (the same pixels; a fifth less time). A layout engine needs the draw: "tight".
    """
    renderer = getattr(fig.canvas, "get_renderer", None)
    if fig.get_layout_engine() is not None or renderer is None:
        return "tight"
    import matplotlib
    old = fig.dpi
    fig.dpi = dpi                   # the extent of text at the dpi it is saved with
    try:
        return fig.get_tightbbox(renderer()).padded(matplotlib.rcParams["savefig.pad_inches"])
    finally:
        fig.dpi = old


def save(cplt, path, dpi=110, tight=True):
    """Save the figure of a ControlPlot (or a matplotlib figure) as PNG and close it; returns the path.

    ``tight`` crops to the drawn extent (legends outside the axes included), as savefig's
    ``bbox_inches="tight"`` does.
    """
    plt = _plt()
    fig = getattr(cplt, "figure", cplt)
    fig.savefig(path, dpi=dpi, bbox_inches=_tight_bbox(fig, dpi) if tight else None)
    plt.close(fig)
    return path


def show(cplt, path, dpi=90):
    """Save a figure into ``path`` and, in a notebook (ipykernel), display it; elsewhere close it.

    The teaching labs run as scripts and as notebooks alike through this one call.
    """
    import sys
    plt = _plt()
    fig = getattr(cplt, "figure", cplt)
    fig.savefig(path, dpi=dpi, bbox_inches=_tight_bbox(fig, dpi))
    if "ipykernel" in sys.modules:
        plt.show()
    else:
        plt.close(fig)
    return path


def _wave_label(nd, direction, n_blades):
    if direction == "lag":
        return "lag"
    beta = 360.0 * nd / n_blades
    if direction == "standing":
        return f"{nd} ND, beta = {beta:.0f} deg (standing)"
    return f"{nd} ND {direction}, beta = {'+' if direction == 'forward' else '-'}{beta:.0f} deg"


# ---------------------------------------------------------------- stability loci
def stability_locus_plot(locus, reference=None, isolated=None, ax=None, u_marks=None, title=None,
                         xlim=None, ylim=None, upper=True, legend=True):
    """Eigenvalues against reduced velocity in the complex plane (thesis Figures 7, 9, 10).

    The branches of ``locus`` (a :class:`~rotor_ss.flutter.StabilityLocus`,
    a ``control.PoleZeroData``) are grouped by their dominant nodal diameter and
    wave direction and drawn with :func:`control.pole_zero_plot` (an ``x`` at
    the first u_bar, the zero-speed frequencies +-i gamma_j, explained in the
    legend); the aerodynamic lag poles, on the negative real axis, are left out
    as in the thesis. Dots mark the u_bar values ``u_marks`` along every
    branch, labelled along the branch that goes furthest right (labels that
    would overlap are left out). Flutter is the crossing of a branch into
    Re p > 0: the first crossing is starred and its u_bar (interpolated between
    the locus points) is given in the legend.

    Parameters
    ----------
    locus : StabilityLocus
        From :func:`rotor_ss.stability_locus`.
    reference : StabilityLocus, optional
        Drawn as thin grey dashed lines, e.g. the tuned rotor's loci beside a
        mistuned one (Figures 9, 10: the mistuned loci approach them at large u_bar).
    isolated : StabilityLocus, optional
        The isolated airfoil's locus (Figure 7, dashed black).
    ax : matplotlib Axes, optional
    u_marks : sequence of float, optional
        Reduced velocities to mark (default the integers inside the range).
    title : str, optional
    xlim, ylim : (float, float), optional
        Default: the structural branches, upper half-plane only (``upper``).
    upper : bool
        Show only Im p >= 0 (the thesis shows the upper half-plane).
    legend : bool

    Returns
    -------
    control.ControlPlot
    """
    import control
    fig, axes = _axes(ax, figsize=(9.5, 6))
    a = axes[0, 0]
    u = np.asarray(locus.u_bar)
    keep = ~np.asarray(locus.lag_branch)
    loci = locus.loci[:, keep]
    nd = np.asarray(locus.nodal_diameter)[keep]
    direction = np.asarray(locus.direction)[keep]
    n_blades = _n_blades_of(locus)
    if upper:
        up = np.mean(loci.imag, axis=0) >= 0
        loci, nd, direction = loci[:, up], nd[up], direction[up]
    order = {"forward": 0, "standing": 1, "backward": 2}
    groups = sorted({(int(n), str(d)) for n, d in zip(nd, direction)}, key=lambda g: (g[0], order.get(g[1], 3)))
    data, labels = [], []
    for g in groups:
        sel = (nd == g[0]) & (direction == g[1])
        data.append(control.PoleZeroData(loci[0, sel], np.array([], dtype=complex), gains=u, loci=loci[:, sel],
                                         dt=0, sort_loci=False))
        labels.append(_wave_label(g[0], g[1], n_blades))
    if reference is not None:
        ref = reference.loci[:, ~np.asarray(reference.lag_branch)]
        if upper:
            ref = ref[:, np.mean(ref.imag, axis=0) >= 0]
        for i, b in enumerate(ref.T):
            a.plot(b.real, b.imag, color="0.55", lw=0.9, ls="--", label="tuned rotor" if i == 0 else None,
                   zorder=1)
    if isolated is not None:
        iso = isolated.loci[:, ~np.asarray(isolated.lag_branch)]
        if upper:
            iso = iso[:, np.mean(iso.imag, axis=0) >= 0]
        for i, b in enumerate(iso.T):
            a.plot(b.real, b.imag, color="k", lw=1.4, ls="--", label="isolated airfoil" if i == 0 else None)
    if xlim is None or ylim is None:
        pts = loci.ravel()
        if reference is not None:
            pts = np.concatenate([pts, ref.ravel()])
        if isolated is not None:
            pts = np.concatenate([pts, iso[np.abs(iso.imag) > 0.05].ravel()])
        lo_x, hi_x = pts.real.min(), pts.real.max()
        lo_y, hi_y = pts.imag.min(), pts.imag.max()
        pad_x, pad_y = 0.06 * (hi_x - lo_x + 1e-9), 0.06 * (hi_y - lo_y + 1e-9)
        xlim = xlim or (lo_x - pad_x, max(hi_x, 0.0) + pad_x)
        ylim = ylim or ((0.0 if upper and lo_y < 0.05 else lo_y - pad_y), hi_y + pad_y)
    control.pole_zero_plot(data, ax=a, label=labels, xlim=xlim, ylim=ylim, title=title or "",
                           legend_loc=False)
    if u_marks is None:
        u_marks = np.arange(np.ceil(max(u[0], 1.0)), np.floor(u[-1]) + 0.5)
    for um in u_marks:
        i = int(np.argmin(np.abs(u - um)))
        if abs(u[i] - um) <= 0.5 * np.max(np.diff(u), initial=1.0):
            a.plot(loci[i].real, loci[i].imag, ".", color="k", ms=4, zorder=5)
    if len(u_marks):
        # label the u_bar marks along the branch that goes furthest right, skipping labels that would overlap
        b = int(np.argmax(loci[-1].real))
        placed = []
        for um in u_marks:
            i = int(np.argmin(np.abs(u - um)))
            xy = a.transData.transform((loci[i, b].real, loci[i, b].imag))
            if any(np.hypot(*(xy - q)) < 14.0 for q in placed):          # display pixels
                continue
            placed.append(xy)
            a.annotate(f"{um:g}", (loci[i, b].real, loci[i, b].imag), textcoords="offset points", xytext=(4, 3),
                       fontsize=7)
    crossing = _first_crossing(u, loci)
    star = None
    if crossing is not None:
        u_c, p_c = crossing
        (star,) = a.plot(p_c.real, p_c.imag, "*", color="r", ms=13, mec="k", mew=0.6, zorder=6,
                         label=f"flutter: Re p = 0 at u_bar = {u_c:.4g}")
    a.axvline(0.0, color="k", lw=0.8)
    a.set_xlabel(RE_LABEL)
    a.set_ylabel(IM_LABEL)
    a.set_title(title or "")
    leg = None
    if legend:
        from matplotlib.lines import Line2D
        handles, names = [], []
        for h, name in zip(*a.get_legend_handles_labels()):
            if name and not name.startswith("_") and name not in names and h.get_linestyle() not in ("None", ""):
                handles.append(h)
                names.append(name)
        handles.append(Line2D([], [], marker="x", ls="none", color="k"))
        names.append(f"x: poles at the first u_bar = {u[0]:.3g} (+-i gamma_j at u_bar = 0)")
        if len(u_marks):
            handles.append(Line2D([], [], marker=".", ls="none", color="k", ms=4))
            names.append("dots: the u_bar values labelled beside them")
        if star is not None:
            handles.append(star)
            names.append(star.get_label())
        leg = a.legend(handles, names, fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0),
                       title=f"u_bar = {u[0]:.3g}..{u[-1]:.3g}\ndots at u_bar = "
                             + ", ".join(f"{v:g}" for v in u_marks),
                       title_fontsize=7)
    return _control_plot(fig, axes, legend=leg)


def _first_crossing(u, loci):
    """(u_bar, p) where a branch first crosses into Re p > 0 (linear interpolation between locus points), or
    None (a branch already unstable at the first u_bar is not a crossing within the locus)."""
    re = loci.real
    tol = 1e-9 * max(1.0, float(np.abs(loci).max()))
    best = None
    for b in range(loci.shape[1]):
        up = np.flatnonzero((re[1:, b] > tol) & (re[:-1, b] <= tol)) + 1
        if not up.size:
            continue
        i = int(up[0])
        r0, r1 = re[i - 1, b], re[i, b]
        t = 0.0 if r1 == r0 else float(np.clip(-r0 / (r1 - r0), 0.0, 1.0))
        u_c = u[i - 1] + t * (u[i] - u[i - 1])
        if best is None or u_c < best[0]:
            best = (float(u_c), complex(loci[i - 1, b] + t * (loci[i, b] - loci[i - 1, b])))
    return best


def _n_blades_of(locus):
    sys = getattr(locus, "sys", None)
    if sys is not None and hasattr(sys, "ninputs"):
        return sys.ninputs
    n_struct = int(np.sum(~np.asarray(locus.lag_branch)))
    return max(1, n_struct // 2)


def eigenvalue_plot(systems, ax=None, title=None, xlim=None, ylim=None, upper=True):
    """Eigenvalues of several models at one reduced velocity (thesis Figures 11 and 17).

    Each entry is drawn with :func:`control.pole_zero_plot` from
    :func:`control.pole_zero_map`; the aerodynamic lag poles (on or near the
    negative real axis, |Im p| below a fifth of the largest) are left out.

    Parameters
    ----------
    systems : dict
        ``{label: control.StateSpace}`` (e.g. from :func:`rotor_ss.cascade_ss`).
    ax : matplotlib Axes, optional
    upper : bool
        Only Im p > 0.

    Returns
    -------
    control.ControlPlot
    """
    import control
    fig, axes = _axes(ax, figsize=(7, 5))
    a = axes[0, 0]
    data, labels = [], []
    for label, sys in systems.items():
        p = control.pole_zero_map(sys).poles
        # structural poles only: the lag poles lie on (or, in coalescing pairs, just off) the negative real axis
        vib = np.abs(p.imag) > 0.2 * np.abs(p.imag).max()
        p = p[vib & (p.imag > 0)] if upper else p[vib]
        data.append(control.PoleZeroData(p, np.array([], dtype=complex), dt=0, sysname=str(label)))
        labels.append(str(label))
    cplt = control.pole_zero_plot(data, ax=a, label=labels, xlim=xlim, ylim=ylim, legend_loc=False)
    if xlim is None and ylim is None:
        pts = np.concatenate([d.poles for d in data])
        a.set_xlim(min(pts.real.min(), 0.0) * 1.1 - 1e-3, max(pts.real.max(), 0.0) * 1.1 + 1e-3)
        a.set_ylim(pts.imag.min() - 0.02, pts.imag.max() + 0.02)
    a.axvline(0.0, color="k", lw=0.8)
    a.set_xlabel(RE_LABEL)
    a.set_ylabel(IM_LABEL)
    a.set_title(title or "")
    leg = a.legend(fontsize=8)
    return _control_plot(cplt.figure, axes, legend=leg)


# ------------------------------------------------------------ flutter and mistuning
def flutter_sweep_plot(sweep, levels=None, ax=None, title=None, marks=None, xlabel=None):
    """Flutter reduced velocity and frequency against mistuning level (thesis Figure 12).

    Parameters
    ----------
    sweep : FlutterSweep or sequence of FlutterResult
        From :func:`rotor_ss.flutter_sweep` (one member per level), or one flutter point per level.
    levels : array_like, optional
        Mistuning levels (fractions: 0.05 = 5 %); default, for a FlutterSweep, each member's highest
        over lowest blade frequency minus 1 (the level of the thesis's alternate and one-blade patterns).
    marks : dict, optional
        ``{label: (level, u_bar)}`` points to mark, e.g. a document's value.
    ax : array of two matplotlib Axes, optional

    Returns
    -------
    control.ControlPlot
        Two axes: u_bar (top) and k = gamma / u_bar (bottom) at flutter.
    """
    if hasattr(sweep, "frequency_ratios"):                     # a FlutterSweep
        u, k = np.asarray(sweep.u_bar), np.asarray(sweep.k)
        if levels is None:
            g = np.asarray(sweep.frequency_ratios)
            levels = g.max(axis=1) / g.min(axis=1) - 1.0
    else:
        u = np.array([r.u_bar for r in sweep])
        k = np.array([r.k for r in sweep])
        if levels is None:
            raise ValueError("levels must be given with a sequence of flutter results")
    lv = 100 * np.asarray(levels, dtype=float)
    if lv.shape != u.shape:
        raise ValueError(f"levels must hold one level per flutter point ({u.size}); got shape {lv.shape}")
    fig, axes = _axes(ax, 2, 1, figsize=(6.5, 6), sharex=True) if ax is None else _axes(ax, 2, 1)
    top, bottom = axes[0, 0], axes[1, 0]
    top.plot(lv, u, "o-", label="flutter u_bar (toolkit)")
    bottom.plot(lv, k, "s-", color="C1", label="flutter k (toolkit)")
    if marks:
        for label, (level, value) in marks.items():
            top.plot(100 * level, value, "k*", ms=10, label=label)
    top.set_ylabel("flutter reduced velocity u_bar")
    bottom.set_ylabel("flutter reduced frequency k")
    bottom.set_xlabel(xlabel or "alternate mistuning (frequency of high over low blades - 1), %")
    top.set_title(title or "")
    for a in (top, bottom):
        a.grid(True, alpha=0.3)
    leg = top.legend(fontsize=8)
    bottom.legend(fontsize=8)
    return _control_plot(fig, axes, legend=leg)


def flutter_mode_plot(results, ax=None, title=None, reference_phases_deg=None):
    """Blade amplitudes and phases of flutter modes (thesis Figure 13, (3-36)-(3-40)).

    Phases are relative to blade 0 and unwrapped so that a pure traveling wave
    of interblade phase angle beta is the straight line beta j (rising for a
    forward wave, falling for a backward one); with a positive frequency the
    blade of larger phase leads.

    Parameters
    ----------
    results : dict
        ``{label: FlutterResult}`` (e.g. tuned, one blade, alternate).
    ax : array of 2 x len(results) matplotlib Axes, optional
    reference_phases_deg : sequence of float, optional
        Pure waves beta j to draw for comparison; default the dominant
        interblade phase angles of ``results`` (40 and 80 deg for the thesis's
        nine-blade rotors).

    Returns
    -------
    control.ControlPlot
        Row 0 amplitudes |alpha_j| (largest 1), row 1 phases phi_j in degrees.
    """
    n = len(results)
    fig, axes = _axes(ax, 2, n, figsize=(4.2 * n, 6), sharex=True) if ax is None else _axes(ax, 2, n)
    if reference_phases_deg is None:
        reference_phases_deg = sorted({round(r.interblade_phase_deg, 6) for r in results.values()
                                       if r.interblade_phase_deg is not None})
    for c, (label, res) in enumerate(results.items()):
        amp = np.asarray(res.blade_amplitude)
        nb = amp.size
        j = np.arange(nb)
        phase = np.rad2deg(np.unwrap(np.asarray(res.blade_phase) - res.blade_phase[0]))
        top, bottom = axes[0, c], axes[1, c]
        top.bar(j, amp, color="C0")
        top.set_ylim(0, 1.1)
        top.set_title(f"{label}: {res.nodal_diameter} ND {res.direction}, u_bar = {res.u_bar:.3f}, k = {res.k:.3f}",
                      fontsize=9)
        bottom.plot(j, phase, "o", color="C3", label="blade phase")
        for i, b in enumerate(reference_phases_deg):
            bottom.plot(j, b * j, ls="--", lw=0.9, color=f"C{4 + i}", label=f"pure {b:g} deg wave")
        top.set_ylabel("amplitude |alpha_j| (largest = 1)" if c == 0 else "")
        bottom.set_ylabel("phase phi_j relative to blade 0, deg" if c == 0 else "")
        bottom.set_xlabel("blade j")
        bottom.set_xticks(j)
        bottom.legend(fontsize=7)
    if title:
        fig.suptitle(title)
    return _control_plot(fig, axes)


# ------------------------------------------------------------ coefficient fits
@dataclass(frozen=True, eq=False)
class CoefficientComparison(ReadOnly):
    """Exact and fitted aerodynamic coefficients on a k grid (thesis Figures 2, 4-6).

    Attributes
    ----------
    k : ndarray (n_k,)
    beta : ndarray (n_beta,)
        Interblade phase angles (radians).
    exact : ndarray of complex (n_beta, n_k)
    approx : dict
        ``{label: ndarray (n_beta, n_k)}`` one entry per fit.
    name : str
        The coefficient, e.g. "A-bar_D".
    """

    k: np.ndarray
    beta: np.ndarray
    exact: np.ndarray
    approx: dict
    name: str


def coefficient_comparison(aero, fits, beta, entry=(1, 1), part="bar", k=None, axis=0.0):
    """Exact coefficients of ``aero`` beside those rebuilt from transient fits (Figures 2, 4-6).

    Parameters
    ----------
    aero : AeroModel
        ``coefficients(k, beta, axis)`` (Whitehead, Theodorsen).
    fits : dict
        ``{label: TransientAero}`` holding the angles ``beta`` (about ``axis``).
    beta : array_like
        Angles (radians), each in [0, pi].
    entry : (int, int)
        (0, 0) A_A, (0, 1) A_B, (1, 0) A_C, (1, 1) A_D.
    part : {"bar", "dbar", "plus"}
        A-bar = (A+ + A-)/2, A-double-bar = (A+ - A-)/2 (2-10), or A+ itself.
    k : array_like, optional
        Default 0..1 in 51 points (the fitted range).
    axis : float

    Returns
    -------
    CoefficientComparison
    """
    from .aero.base import standing_wave
    k = np.linspace(0.0, 1.0, 51) if k is None else np.asarray(k, dtype=float)
    beta = np.atleast_1d(np.asarray(beta, dtype=float))
    i, j = entry
    kk = np.where(k == 0, 1e-9, k)
    if part == "plus":
        exact = np.asarray(aero.coefficients(kk[None, :], beta[:, None], axis=axis))[..., i, j]
    else:
        A_bar, A_dbar = standing_wave(aero, kk[None, :], beta[:, None], axis=axis)
        exact = (A_bar if part == "bar" else A_dbar)[..., i, j]
    approx = {}
    for label, fit in fits.items():
        sel = fit.transfer_axis(axis).select(beta)
        if part == "plus":
            value = sel.approximate(k, warn=False)[0]
        else:
            A_bar, A_dbar = sel.standing_wave(k, warn=False)
            value = A_bar if part == "bar" else A_dbar
        approx[label] = value[..., i, j]
    bars = {"bar": "-bar", "dbar": "-double-bar", "plus": ""}
    name = f"{TYPE_NAMES[entry][:1]}{bars[part]}_{TYPE_NAMES[entry][2:]}"
    return CoefficientComparison(k=k, beta=beta, exact=exact, approx=approx, name=name)


def coefficient_plot(comparison, ax=None, title=None):
    """Real and imaginary parts of exact (solid) and fitted (dashed, dotted) coefficients against k.

    Thesis Figures 2 (simple fit (2-13) against (2-19)), 4a-4d (stagger 0),
    5a-5h (stagger 45 deg) and 6a-6d (Theodorsen).

    Parameters
    ----------
    comparison : CoefficientComparison
    ax : array of two matplotlib Axes, optional

    Returns
    -------
    control.ControlPlot
        Two axes: real part (left), imaginary part (right).
    """
    fig, axes = _axes(ax, 1, 2, figsize=(10, 4.2))
    styles = [("--", "o"), (":", "s"), ("-.", "^")]
    c = comparison
    for part, a in zip(("real", "imag"), axes[0]):
        for b, beta in enumerate(c.beta):
            color = f"C{b % 10}"
            a.plot(c.k, getattr(c.exact[b], part), color=color, lw=1.6,
                   label=f"beta = {np.rad2deg(beta):.0f} deg exact")
            for s, (label, values) in enumerate(c.approx.items()):
                ls, marker = styles[s % 3]
                a.plot(c.k, getattr(values[b], part), color=color, ls=ls, lw=1.1, marker=marker, ms=3.5,
                       markevery=(2 * s, 6), mfc="none", label=f"  {label}" if b == 0 else None)
        a.set_xlabel("reduced frequency k = omega b / U")
        a.set_ylabel(f"{'Re' if part == 'real' else 'Im'} {c.name}")
        a.grid(True, alpha=0.3)
    leg = axes[0, 0].legend(fontsize=7, ncol=1)
    if title:
        fig.suptitle(title, fontsize=10)
    return _control_plot(fig, axes, legend=leg)


# ------------------------------------------------------------------- damping
def damping_sweep_plot(sweeps, ax=None, title=None, beta_deg=None):
    """Aerodynamic damping zeta_A against V / (omega b), one line per interblade phase angle.

    Report 001 Figures 5 (pure bending, (49)) and 7 (pure torsion, (57)); one
    panel per sweep (e.g. stagger 0 and 45 deg). zeta_A < 0 (below the black
    line) is flutter without structural damping (48).

    Parameters
    ----------
    sweeps : dict
        ``{panel title: DampingSweep}`` from :func:`rotor_ss.damping_sweep`.
    beta_deg : sequence of float, optional
        Phase angles to draw (default all of each sweep).

    Returns
    -------
    control.ControlPlot
    """
    n = len(sweeps)
    fig, axes = _axes(ax, 1, n, figsize=(5.2 * n, 4.5))
    for a, (label, sw) in zip(axes[0], sweeps.items()):
        idx = range(sw.beta.size)
        if beta_deg is not None:
            deg = np.mod(np.rad2deg(sw.beta), 360.0)
            idx = [int(np.argmin(np.abs(deg - np.mod(b, 360.0)))) for b in beta_deg]
        order = np.argsort(sw.reduced_velocity)
        for c, i in enumerate(idx):
            deg = np.rad2deg(np.angle(np.exp(1j * sw.beta[i])))
            a.plot(sw.reduced_velocity[order], sw.zeta[i, order], color=f"C{c % 10}",
                   ls="-" if deg >= 0 else "--", label=f"beta = {deg:.0f} deg")
        a.axhline(0.0, color="k", lw=0.8)
        a.set_xlabel("reduced velocity V / (omega b) = 1 / k")
        what = ("mu zeta_A" if sw.dof == "bending" else "mu r_alpha^2 zeta_A") if sw.ratio == 1 else "zeta_A"
        eq = "(49)" if sw.dof == "bending" else "(57)"
        ratio = f", mu = {sw.ratio:g}" if sw.dof == "bending" else f", mu r_alpha^2 = {sw.ratio:g}"
        a.set_ylabel(f"aerodynamic damping {what}, {sw.dof} {eq}")
        a.set_title(f"{label}{ratio}", fontsize=9)
        a.grid(True, alpha=0.3)
    legends = np.empty(axes.shape, dtype=object)
    for idx in np.ndindex(axes.shape):
        legends[idx] = axes[idx].legend(fontsize=7, ncol=2)
    if title:
        fig.suptitle(title, fontsize=10)
    return _control_plot(fig, axes, legend=legends)


def damping_vs_phase_plot(sweep, reduced_velocities=None, ax=None, title=None):
    """Aerodynamic damping zeta_A against interblade phase angle at fixed reduced velocities.

    The view that shows which traveling wave the aerodynamic coupling picks
    (report 001 Section 2: the most negative zeta_A flutters first; thesis
    (B8)); forward waves 0 < beta < 180 deg, backward waves beyond.

    Parameters
    ----------
    sweep : DampingSweep
        From :func:`rotor_ss.damping_sweep` on a fine beta grid.
    reduced_velocities : sequence of float, optional
        V / (omega b) values to draw (nearest sweep points; default five spread over the sweep).

    Returns
    -------
    control.ControlPlot
    """
    fig, axes = _axes(ax, figsize=(7, 4.5))
    a = axes[0, 0]
    v = sweep.reduced_velocity
    if reduced_velocities is None:
        reduced_velocities = np.quantile(v, [0.1, 0.3, 0.5, 0.7, 0.95])
    deg = np.mod(np.rad2deg(sweep.beta), 360.0)
    order = np.argsort(deg)
    if np.any(np.isclose(deg, 0.0)) and not np.any(np.isclose(deg, 360.0)):
        order = np.append(order, order[0])              # close the periodic curve at 360 deg
    x = np.where(np.arange(order.size) == order.size - 1, np.where(deg[order] == 0, 360.0, deg[order]), deg[order])
    for c, rv in enumerate(reduced_velocities):
        i = int(np.argmin(np.abs(v - rv)))
        a.plot(x, sweep.zeta[order, i], color=f"C{c}", label=f"V / (omega b) = {v[i]:.3g} (k = {1 / v[i]:.3g})")
    a.axhline(0.0, color="k", lw=0.8)
    a.axvline(180.0, color="0.6", lw=0.8, ls=":")
    a.set_xlabel("interblade phase angle beta, deg (0-180 forward, 180-360 backward)")
    what = "zeta_A per unit ratio" if sweep.ratio == 1 else "zeta_A"
    a.set_ylabel(f"aerodynamic damping {what} ({sweep.dof})")
    a.set_xlim(0, 360)
    a.set_xticks(np.arange(0, 361, 45))
    a.grid(True, alpha=0.3)
    a.set_title(title or "", fontsize=9)
    leg = a.legend(fontsize=7)
    return _control_plot(fig, axes, legend=leg)


def decay_rate_plot(u_bar, required, decay, labels, ax=None, title=None):
    """Damping required for flutter against the transient decay rate (thesis Figure 8, Appendix B).

    Parameters
    ----------
    u_bar : array_like (n_u,)
    required : array_like (n_wave, n_u)
        zeta_A from the exact coefficients (B8) at k = gamma / u_bar: the
        structural damping a wave needs to be neutrally stable is -zeta_A.
    decay : array_like (n_wave, n_u)
        -Re p of the transient (StateSpace) model's eigenvalue of that wave.
    labels : sequence of str

    Returns
    -------
    control.ControlPlot
    """
    fig, axes = _axes(ax, figsize=(7, 4.5))
    a = axes[0, 0]
    for c, (req, dec, lab) in enumerate(zip(np.atleast_2d(required), np.atleast_2d(decay), labels)):
        a.plot(u_bar, req, color=f"C{c}", lw=1.8, label=f"{lab}: exact zeta_A (B8)")
        a.plot(u_bar, dec, color=f"C{c}", ls="--", marker=".", ms=3, label=f"{lab}: decay rate -Re p")
    a.axhline(0.0, color="k", lw=0.8)
    a.set_xlabel("reduced velocity u_bar = U / (omega_0 b)")
    a.set_ylabel("aerodynamic damping ratio zeta_A")
    a.grid(True, alpha=0.3)
    a.set_title(title or "", fontsize=9)
    leg = a.legend(fontsize=7)
    return _control_plot(fig, axes, legend=leg)


def static_unbalance_plot(sweep, ax=None, title=None):
    """Bending-torsion flutter speed against static unbalance (report 001 Figure 8).

    Parameters
    ----------
    sweep : UnbalanceSweep
        From :func:`rotor_ss.static_unbalance_sweep`.

    Returns
    -------
    control.ControlPlot
    """
    fig, axes = _axes(ax, figsize=(6.5, 4.5))
    a = axes[0, 0]
    a.plot(sweep.static_unbalance, sweep.u_bar, "o-", label="bending-torsion (minimum over beta)")
    if np.isfinite(sweep.torsion_u_bar):
        a.axhline(sweep.torsion_u_bar, color="k", ls="--", label="pure torsion")
    for x, v, b in zip(sweep.static_unbalance, sweep.u_bar, sweep.interblade_phase):
        if np.isfinite(v):
            a.annotate(f"{np.rad2deg(b):.0f} deg", (x, v), textcoords="offset points", xytext=(3, 4), fontsize=7)
    a.set_xlabel("static unbalance x_alpha = S / (m b), c.g. aft of the elastic axis")
    a.set_ylabel("flutter speed u_bar = V / (b omega_alpha)")
    a.set_title(title or sweep.parameters.get("rotor", ""), fontsize=9)
    a.grid(True, alpha=0.3)
    leg = a.legend(fontsize=8)
    return _control_plot(fig, axes, legend=leg)


def monte_carlo_plot(result, ax=None, bins="auto", title=None, **kwargs):
    """Histogram of a Monte Carlo of random mistuning, with the tuned value, the mean and (forced-response
    amplification) Whitehead's bound (1 + sqrt N) / 2.

    Parameters
    ----------
    result : MonteCarloResult
        From :func:`rotor_ss.monte_carlo_forced_response` or :func:`rotor_ss.monte_carlo_flutter`.
    bins : int or str
    kwargs
        Passed to ``Axes.hist`` (default colour C0, alpha 0.75).

    Returns
    -------
    control.ControlPlot
    """
    fig, axes = _axes(ax, figsize=(6.5, 4.2))
    a = axes[0, 0]
    v = result.values[np.isfinite(result.values)]
    kwargs.setdefault("color", "C0")
    kwargs.setdefault("alpha", 0.75)
    a.hist(v, bins=bins, **kwargs)
    a.axvline(result.tuned, color="k", ls="--", label=f"tuned ({result.tuned:.4g})")
    a.axvline(result.statistics.mean, color="C1", label=f"mean ({result.statistics.mean:.4g})")
    if result.bound is not None:
        a.axvline(result.bound, color="C3", ls=":", label=f"Whitehead (1 + sqrt N)/2 = {result.bound:.3g}")
    label = {"amplification": "amplification (largest blade peak / tuned peak)",
             "flutter u_bar": "flutter reduced velocity u_bar"}[result.quantity]
    a.set_xlabel(label)
    a.set_ylabel("samples")
    a.set_title(title or f"{result.n_samples} rotors, {result.distribution} mistuning, std {result.std:g}")
    leg = a.legend(fontsize="small")
    return _control_plot(fig, axes, legend=leg)


def flutter_points_plot(points, ax=None, title=None):
    """Flutter speed of every interblade phase angle (the per-wave analyses: report 001; thesis (B4)).

    Parameters
    ----------
    points : FlutterPoints
        From :func:`rotor_ss.traveling_wave_flutter`, :func:`rotor_ss.standing_wave_flutter` or
        :func:`rotor_ss.disk_mode_flutter`.

    Returns
    -------
    control.ControlPlot
        One axes: u_bar against beta in degrees (-180..180, negative backward), the critical wave starred,
        waves unstable at the start of the scan marked on the axis.
    """
    fig, axes = _axes(ax, figsize=(6.5, 4.2))
    a = axes[0, 0]
    deg = np.asarray(points.interblade_phase_deg)
    order = np.argsort(deg)
    a.plot(deg[order], points.u_bar[order], "o-", label="flutter onset of each wave")
    c = points.critical
    if c.found:
        a.plot(c.interblade_phase_deg, c.u_bar, "r*", ms=12, label=f"critical: u_bar = {c.u_bar:.4g}")
    start = np.flatnonzero(points.unstable_at_start)
    if start.size:
        a.plot(deg[start], np.zeros(start.size), "kv", label="unstable at the lowest speed of the scan")
    a.set_xlabel("interblade phase angle beta, deg (> 0 forward)")
    a.set_ylabel("flutter speed u_bar = V / (b omega_0)")
    a.set_title(title or "", fontsize=9)
    a.grid(True, alpha=0.3)
    leg = a.legend(fontsize=8)
    return _control_plot(fig, axes, legend=leg)


def kussner_plot(responses, ax=None, title=None):
    """Kussner's function and the moment after a step in angle of attack (thesis Figure 15, (4-1)).

    Parameters
    ----------
    responses : dict or StepGustResponse
        ``{label: StepGustResponse}`` from :func:`rotor_ss.step_gust_response`.

    Returns
    -------
    control.ControlPlot
    """
    if not isinstance(responses, dict):
        responses = {responses.method: responses}
    fig, axes = _axes(ax, figsize=(7, 4.5))
    a = axes[0, 0]
    for c, (label, r) in enumerate(responses.items()):
        a.plot(r.s, r.psi, color=f"C{c}", label=f"psi(s), {label}")
    first = next(iter(responses.values()))
    a.axvline(20.0, color="0.5", ls=":", lw=1)
    a.axhline(1.0, color="k", lw=0.8)
    i = int(np.argmin(np.abs(first.s - 20.0)))
    a.annotate(f"s = 20: psi = {first.psi[i]:.3f}", (first.s[i], first.psi[i]), textcoords="offset points",
               xytext=(6, -18), fontsize=8)
    a.set_xlabel("s = U t / b, semichords travelled")
    a.set_ylabel("psi(s) = moment / quasi-steady moment")
    a.set_ylim(0, 1.1)
    a.grid(True, alpha=0.3)
    a.set_title(title or "", fontsize=9)
    leg = a.legend(fontsize=8)
    return _control_plot(fig, axes, legend=leg)


def indicial_plot(response, ax=None, title=None):
    """Lift and moment after a sharp-edged gust or a step of incidence against s = U t / b (docs/theory.md,
    the indicial responses of :mod:`rotor_ss.aero.indicial`; thesis Figure 15 for the isolated airfoil's gust).

    Parameters
    ----------
    response : IndicialResponse
        From :func:`rotor_ss.aero.indicial.indicial_gust_response` or its incidence twin.
    ax : array of two matplotlib Axes, optional
        (lift, moment).

    Returns
    -------
    control.ControlPlot
        Two axes: lift (top) and moment (bottom); the real part solid, the imaginary part (an interblade
        phase angle other than 0 or pi) dashed, the final value s -> infinity dotted.
    """
    fig, axes = _axes(ax, 2, 1, figsize=(7, 6), sharex=True) if ax is None else _axes(ax, 2, 1)
    r = response
    s_ = np.asarray(r.s, dtype=float)
    order = np.argsort(s_)
    per = "2 pi rho U b w0" if r.kind == "gust" else "2 pi rho U^2 b alpha0"
    for a, values, final, name in ((axes[0, 0], r.lift, r.final[0], "lift"),
                                   (axes[1, 0], r.moment, r.final[1], f"moment about eta = {r.axis:g}")):
        v = np.asarray(values)[order]
        a.plot(s_[order], v.real, color="C0", label=f"{name}" + (" (real part)" if np.iscomplexobj(v) else ""))
        if np.iscomplexobj(v) and np.any(v.imag != 0):
            a.plot(s_[order], v.imag, color="C1", ls="--", label=f"{name} (imaginary part)")
        a.axhline(np.real(final), color="k", ls=":", lw=1, label=f"s -> infinity: {np.real(final):.4g}")
        a.set_ylabel(f"{name} per {per}")
        a.grid(True, alpha=0.3)
        a.legend(fontsize=8)
    axes[1, 0].set_xlabel("s = U t / b, semichords travelled")
    beta = np.rad2deg(r.beta)
    axes[0, 0].set_title(title or f"{'sharp-edged gust' if r.kind == 'gust' else 'step of incidence'}, "
                         f"beta = {beta:.0f} deg", fontsize=9)
    return _control_plot(fig, axes)


# ------------------------------------------------------------ responses (control)
def _frd_curves(responses, outputs, kind):
    """SISO FrequencyResponseData curves (one per output) and their labels."""
    import control
    if not isinstance(responses, dict):
        responses = {None: responses}
    data, labels = [], []
    for label, resp in responses.items():
        if hasattr(resp, "to_frd"):                       # rotor_ss.response.EngineOrderResponse
            resp = resp.to_frd(kind)
        values = resp.frdata if hasattr(resp, "frdata") else resp.fresp
        names = list(resp.output_labels)
        for name in (outputs or names):
            if name not in names:
                continue
            i = names.index(name)
            w = np.asarray(resp.omega)
            pos = w > 0
            data.append(control.FrequencyResponseData(values[i:i + 1, 0:1, pos], w[pos], outputs=[name],
                                                      inputs=[resp.input_labels[0]]))
            labels.append(name if label is None else f"{label}: {name}")
    if not data:
        raise ValueError(f"none of the outputs {outputs!r} is in the responses")
    return data, labels


def _scale(name, value):
    if value not in ("linear", "log"):
        raise ValueError(f"{name} must be 'linear' or 'log'; got {value!r}")
    return value


def frequency_response_plot(responses, outputs=None, title=None, ax=None, kind="blade", xscale="linear",
                            yscale="linear", **kwargs):
    """Bode amplitude and phase of blade responses (thesis Figures 16, 18, 19), by :func:`control.bode_plot`.

    Parameters
    ----------
    responses : FrequencyResponseData, EngineOrderResponse or dict
        ``control.frequency_response`` results (the first input is used),
        :func:`rotor_ss.engine_order_response` results, or ``{label: response}``;
        labels go to the legend. All curves are overlaid on one amplitude and one
        phase axes, linear in frequency and amplitude as in the thesis (``xscale``,
        ``yscale``). The frequency axis is omega / omega_0 (the models are
        nondimensional; python-control's "rad/s" label is replaced).
    outputs : sequence of str, optional
        Output names to keep (e.g. ``["alpha[0]", "alpha[1]", "alpha[8]"]``); default all.
    kind : {"blade", "modal", "traveling"}
        Which outputs of an ``EngineOrderResponse`` (``to_frd(kind)``).
    ax : array of matplotlib Axes, optional
        Two (amplitude, phase), or one with ``plot_phase=False``.
    xscale, yscale : {"linear", "log"}
        Frequency and amplitude axes (log: a wide frequency range, resonances of very different size).
    kwargs
        Passed to :func:`control.bode_plot` (default ``dB=False``, ``Hz=False``, ``deg=True``).

    Returns
    -------
    control.ControlPlot
    """
    import control
    xscale, yscale = _scale("xscale", xscale), _scale("yscale", yscale)
    data, labels = _frd_curves(responses, outputs, kind)
    kwargs.setdefault("dB", False)
    kwargs.setdefault("Hz", False)
    kwargs.setdefault("deg", True)
    kwargs.setdefault("initial_phase", 0.0)       # each curve within 180 deg of 0 at the lowest frequency
    kwargs.setdefault("grid", False)
    phase = kwargs.get("plot_phase", True)
    rows = 2 if phase else 1
    if ax is None:
        plt = _plt()
        _, ax = plt.subplots(rows, 1, figsize=(7.5, 7 if phase else 4.5), sharex=True, squeeze=False)
    ax = np.atleast_2d(np.asarray(ax, dtype=object)).reshape(rows, 1)
    if not phase:
        kwargs.pop("initial_phase")
    cplt = control.bode_plot(data, label=labels, ax=ax, title=title or "", **kwargs)
    for a in cplt.axes.flat:
        a.set_xscale(xscale)
        a.set_xlabel("")
        a.grid(True, alpha=0.3)
    if not kwargs["dB"]:
        cplt.axes[0, 0].set_yscale(yscale)             # the thesis plots amplitudes on a linear scale
        if yscale == "linear":
            cplt.axes[0, 0].set_ylim(bottom=0)
    if title:
        cplt.figure.suptitle(title, fontsize=10)
    cplt.axes[0, 0].set_ylabel("amplitude per unit forcing" + (" |alpha_j|" if kind == "blade" else " |q|"))
    if phase:
        cplt.axes[-1, 0].set_ylabel("phase, deg")
    cplt.axes[-1, 0].set_xlabel("forcing frequency omega / omega_0")
    return cplt


def modal_response_plot(responses, outputs=None, title=None, ax=None, xscale="linear", yscale="linear", **kwargs):
    """Amplitudes of the multiblade coordinates (thesis Figures 20-22), by :func:`control.bode_plot`.

    One panel per response; the coordinates of nodal diameter r share a colour
    (q_c[r] solid, q_s[r] dashed), so that a tuned rotor shows the forced pair
    alone and a mistuned one shows every mode responding.

    Parameters
    ----------
    responses : FrequencyResponseData, EngineOrderResponse or dict
        With modal outputs ('q_c[r]', 'q_s[r]'); an ``EngineOrderResponse`` gives
        its ``to_frd("modal")``; ``{label: response}`` for several panels.
    outputs : sequence of str, optional
    ax : array of matplotlib Axes, optional
        One per response.
    xscale, yscale : {"linear", "log"}

    Returns
    -------
    control.ControlPlot
        Magnitude only, one row of axes per response.
    """
    import re

    import control
    xscale, yscale = _scale("xscale", xscale), _scale("yscale", yscale)
    if not isinstance(responses, dict):
        responses = {None: responses}
    n = len(responses)
    fig, axes = _axes(ax, n, 1, figsize=(7.5, 3.3 * n + 0.6), sharex=True) if ax is None else _axes(ax, n, 1)
    kwargs.setdefault("dB", False)
    kwargs.setdefault("Hz", False)
    kwargs.setdefault("grid", False)
    kwargs["plot_phase"] = False
    lines = np.empty(axes.shape, dtype=object)
    for row, (label, resp) in enumerate(responses.items()):
        data, names = _frd_curves({None: resp}, outputs, "modal")
        a = axes[row, 0]
        cp = control.bode_plot(data, label=names, ax=np.array([[a]], dtype=object), **kwargs)
        for line in a.get_lines():
            m = re.match(r"(q|h|alpha)_([cs])\[(\d+)\]", line.get_label() or "")
            if m:
                line.set_color(f"C{int(m.group(3)) % 10}")
                line.set_linestyle("-" if m.group(2) == "c" else "--")
        a.legend(fontsize=7, ncol=2, loc="upper right")
        a.set_xscale(xscale)
        if not kwargs["dB"]:
            a.set_yscale(yscale)
            if yscale == "linear":
                a.set_ylim(bottom=0)
        a.grid(True, alpha=0.3)
        a.set_ylabel("modal amplitude |q|")
        a.set_xlabel("")
        a.set_title("" if label is None else str(label), fontsize=9)
        lines[row, 0] = cp.lines.flat[0] if cp.lines.size else []
    axes[-1, 0].set_xlabel("forcing frequency omega / omega_0")
    if title:
        fig.suptitle(title, fontsize=10)
    return _control_plot(fig, axes, lines=lines)


def impulse_plot(response, envelope=True, title=None, ax=None, highlight=None):
    """Ring-down of a blade row after an impulse on one blade (thesis Figure 23).

    The upper axes hold every blade's response (drawn by
    :func:`control.time_response_plot`, overlaid); the lower axes their
    envelopes (the modulus of the analytic signal), as in the lower half of
    Figure 23. One blade is drawn in colour and the others thin and grey, so
    that the ring-down stays readable for any number of blades.

    Parameters
    ----------
    response : control.TimeResponseData
        From :func:`control.impulse_response` (one input) or
        :func:`rotor_ss.blade_impulse_response`.
    envelope : bool
        Draw the envelopes below.
    highlight : int, optional
        The output (blade) drawn in colour: default the struck blade of a
        :func:`rotor_ss.blade_impulse_response`, else the output of the largest response.

    Returns
    -------
    control.ControlPlot
    """
    import control
    from scipy.signal import hilbert
    nrows = 2 if envelope else 1
    fig, axes = _axes(ax, nrows, 1, figsize=(8, 6.5 if envelope else 4), sharex=True) if ax is None \
        else _axes(ax, nrows, 1)
    resp = response
    y = np.asarray(resp.outputs)
    if y.ndim == 3:                      # (n_out, n_in, n_t): keep the first input
        y = y[:, 0, :]
        resp = control.TimeResponseData(resp.time, y, output_labels=resp.output_labels, sysname=resp.sysname,
                                        issiso=False)
    elif y.ndim == 1:
        y = y[None, :]
    control.time_response_plot(resp, ax=np.array([[axes[0, 0]]], dtype=object), overlay_signals=True,
                               plot_inputs=False, title=title or "")
    names = list(resp.output_labels)
    if highlight is None:
        highlight = getattr(response, "blade", None)
        highlight = int(np.argmax(np.abs(y).max(axis=-1))) if highlight is None else int(highlight)
    if not 0 <= int(highlight) < len(names):
        raise ValueError(f"highlight must be an output index 0..{len(names) - 1}; got {highlight!r}")

    def style(line, j):
        if j == highlight:
            line.set(color="C3", linewidth=1.5, alpha=1.0, zorder=4, label=names[j] + " (struck)"
                     if getattr(response, "blade", None) == j else names[j])
        else:
            line.set(color="0.55", linewidth=0.6, alpha=0.6, zorder=2,
                     label="other blades" if j == (1 if highlight == 0 else 0) else "_" + names[j])
    for j, line in enumerate(axes[0, 0].get_lines()[:len(names)]):
        style(line, j)
    if axes[0, 0].get_legend() is not None:
        axes[0, 0].get_legend().remove()
    def legend(a):                                   # the highlighted blade first
        handles, labels = a.get_legend_handles_labels()
        order = sorted(range(len(labels)), key=lambda i: labels[i] == "other blades")
        a.legend([handles[i] for i in order], [labels[i] for i in order], fontsize=7, loc="upper right")
    if not envelope:
        legend(axes[0, 0])
    axes[0, 0].set_ylabel("blade angle alpha_j (per unit impulse)")
    axes[0, 0].grid(True, alpha=0.3)
    axes[0, 0].set_xlabel("" if envelope else "nondimensional time tau = omega_0 t")
    if envelope:
        env = getattr(response, "envelope", None)
        env = np.abs(hilbert(y, axis=-1)) if env is None else np.atleast_2d(np.asarray(env))
        for j, e in enumerate(env):
            (line,) = axes[1, 0].plot(resp.time, e)
            style(line, j)
        axes[1, 0].set_ylabel("envelope |alpha_j|")
        axes[1, 0].set_xlabel("nondimensional time tau = omega_0 t")
        legend(axes[1, 0])
        axes[1, 0].grid(True, alpha=0.3)
    return _control_plot(fig, axes)


# ------------------------------------------------------------------ design at scale (issue 15)
# flutter_map_plot: a FlutterMap's contour chart; pareto_plot: an intentional-mistuning search
__all__ += ["flutter_map_plot", "pareto_plot"]

_MAP_LABELS = {
    "gap_chord": "gap-to-chord ratio s/c", "stagger_deg": "stagger angle xi, deg", "mach": "Mach number M",
    "elastic_axis": "elastic axis eta (fraction of chord aft of the LE)", "inertia_ratio": "inertia ratio nu",
    "frequency_ratio": "frequency ratio gamma", "damping_ratio": "structural damping ratio zeta",
    "u_bar": "flutter reduced velocity u_bar = U / (omega_0 b)", "k": "flutter reduced frequency k",
    "frequency": "flutter frequency gamma = omega / omega_0", "nodal_diameter": "flutter nodal diameter",
    "least_stable_damping": "least-stable damping ratio at u_bar_design (zeta_A without structural damping)",
    "fit_error": "max error of the transient fit",
}


def flutter_map_plot(fmap, field="u_bar", ax=None, title=None, select=None, annotate=True):
    """Contour chart of a flutter map with its flutter boundary (:func:`rotor_ss.flutter_map`).

    Two axes of the map span the chart (the first on x); a map with more axes is cut by
    ``select``. Filled contours of ``field``; the flutter boundary drawn over them is the contour
    u_bar = u_bar_design of the flutter speed when the map has a design speed (the row flutters
    below the design speed on the side of smaller u_bar), and always the edge of the region where
    no flutter lies in the searched range (hatched). With ``annotate`` each grid point carries the
    nodal diameter and direction (F forward, B backward, S standing) of its flutter mode. A map
    with one axis is drawn as curves.

    Parameters
    ----------
    fmap : FlutterMap
    field : str
        "u_bar", "k", "frequency", "nodal_diameter", "least_stable_damping" or "fit_error".
    select : dict, optional
        {axis name: value} for the axes beyond two.
    annotate : bool

    Returns
    -------
    control.ControlPlot
    """
    allowed = ("u_bar", "k", "frequency", "nodal_diameter", "least_stable_damping", "fit_error")
    if field not in allowed:
        raise ValueError(f"field must be one of {', '.join(map(repr, allowed))}; got {field!r}")
    select = dict(select or {})
    names = list(fmap.names)
    index = []
    for name in names:
        if name in select:
            index.append(int(np.argmin(np.abs(fmap.coordinates[name] - select.pop(name)))))
        else:
            index.append(slice(None))
    if select:
        raise ValueError(f"select: {', '.join(select)} is not an axis of the map ({', '.join(names)})")
    free = [n for n, i in zip(names, index) if isinstance(i, slice)]
    if len(free) > 2:
        raise ValueError(f"the map has {len(free)} free axes ({', '.join(free)}); give select={{name: value}} for all "
                         "but two")
    idx = tuple(index)
    data = np.asarray(getattr(fmap, field), dtype=float)[idx]
    found = np.asarray(fmap.found)[idx]
    nd = np.asarray(fmap.nodal_diameter)[idx]
    direction = np.asarray(fmap.direction)[idx]
    fig, axes = _axes(ax, 1, 1, figsize=(7.5, 5.5))
    a = axes[0, 0]
    cut = ", ".join(f"{n} = {fmap.coordinates[n][i]:g}" for n, i in zip(names, index) if not isinstance(i, slice))
    legend = None
    if len(free) == 1:
        x = fmap.coordinates[free[0]]
        a.plot(x, data, "o-", label=_MAP_LABELS.get(field, field))
        if field == "u_bar" and fmap.u_bar_design is not None:
            a.axhline(fmap.u_bar_design, color="k", lw=1.5, ls="--", label=f"design u_bar = {fmap.u_bar_design:g}")
        if annotate:
            for xi, yi, n_, d_ in zip(x, data, nd, direction):
                if n_ >= 0 and np.isfinite(yi):
                    a.annotate(f"{n_}{d_[:1].upper()}", (xi, yi), textcoords="offset points", xytext=(3, 4),
                               fontsize=7)
        a.set_xlabel(_MAP_LABELS.get(free[0], free[0]))
        a.set_ylabel(_MAP_LABELS.get(field, field))
        a.grid(True, alpha=0.3)
        legend = a.legend(fontsize=8)
    else:
        x, y = fmap.coordinates[free[0]], fmap.coordinates[free[1]]
        Z = data.T                                   # rows: y (second axis), columns: x (first axis)
        X, Y = np.meshgrid(x, y)
        masked = np.ma.masked_invalid(Z)
        if masked.count() >= 1 and x.size > 1 and y.size > 1:
            cs = a.contourf(X, Y, masked, levels=12, cmap="viridis")
            fig.colorbar(cs, ax=a, label=_MAP_LABELS.get(field, field))
        else:
            cs = a.pcolormesh(X, Y, masked, cmap="viridis", shading="nearest")
            fig.colorbar(cs, ax=a, label=_MAP_LABELS.get(field, field))
        none = (~found).T.astype(float)
        if none.any() and x.size > 1 and y.size > 1:
            a.contourf(X, Y, none, levels=[0.5, 1.5], colors="none", hatches=["//"])
            a.contour(X, Y, none, levels=[0.5], colors="0.3", linewidths=1.0)
        if fmap.u_bar_design is not None and x.size > 1 and y.size > 1:
            u = np.ma.masked_invalid(np.asarray(fmap.u_bar, dtype=float)[idx].T)
            if u.count() and u.min() < fmap.u_bar_design < u.max():
                a.contour(X, Y, u, levels=[fmap.u_bar_design], colors="k", linewidths=2.0)
        if annotate and x.size * y.size <= 900:
            from matplotlib import patheffects
            halo = [patheffects.withStroke(linewidth=1.5, foreground="w")]
            for i, xi in enumerate(x):
                for j, yj in enumerate(y):
                    if nd[i, j] >= 0:
                        a.text(xi, yj, f"{nd[i, j]}{direction[i, j][:1].upper()}", fontsize=6, ha="center",
                               va="center", color="k", path_effects=halo, clip_on=True)
        a.set_xlabel(_MAP_LABELS.get(free[0], free[0]))
        a.set_ylabel(_MAP_LABELS.get(free[1], free[1]))
    boundary = ("; black line: flutter boundary u_bar = " f"{fmap.u_bar_design:g}" if fmap.u_bar_design is not None
                and len(free) == 2 else "")
    hatch = "; hatched: no flutter in the range" if len(free) == 2 and not np.all(found) else ""
    a.set_title(title or f"flutter map ({fmap.route}, N = {fmap.n_blades}{', ' + cut if cut else ''})"
                + boundary + hatch, fontsize=9)
    return _control_plot(fig, axes, legend=legend)


def pareto_plot(search, ax=None, title=None):
    """Flutter margin against forced-response amplification of intentional mistuning patterns.

    Every pattern :func:`rotor_ss.intentional_mistuning` evaluated, coloured by family; the Pareto
    front (no other pattern has both a larger margin and a smaller amplification) joined; the
    amplification cap and Whitehead's bound as vertical lines; the best pattern within the cap
    starred.

    Parameters
    ----------
    search : IntentionalMistuning

    Returns
    -------
    control.ControlPlot
    """
    fig, axes = _axes(ax, 1, 1, figsize=(7, 5))
    a = axes[0, 0]
    amp, margin = np.asarray(search.amplification), 100 * np.asarray(search.margin)
    families = np.asarray(search.family)
    for i, fam in enumerate(dict.fromkeys(families.tolist())):
        sel = families == fam
        a.plot(amp[sel], margin[sel], "o", ms=4, alpha=0.7, color=f"C{i % 10}", label=fam)
    front = np.asarray(search.pareto)
    order = np.argsort(amp[front])
    a.plot(amp[front][order], margin[front][order], "k-", lw=1.2, label="Pareto front")
    if search.amplification_cap is not None and np.isfinite(search.amplification_cap):
        a.axvline(search.amplification_cap, color="r", ls="--", lw=1, label=f"cap {search.amplification_cap:g}")
    a.axvline(search.whitehead_bound, color="0.4", ls=":", lw=1, label=f"Whitehead (1 + sqrt N)/2")
    if search.best is not None:
        a.plot(amp[search.best], margin[search.best], "*", ms=14, color="gold", mec="k", label="best within cap")
    a.set_xlabel("forced-response amplification (largest blade peak / tuned peak, worst engine order)")
    a.set_ylabel("flutter margin u_bar / u_bar_tuned - 1, %")
    a.set_title(title or f"intentional mistuning, strength {100 * search.strength:g} % (N = {search.n_blades})",
                fontsize=9)
    a.grid(True, alpha=0.3)
    leg = a.legend(fontsize=7)
    return _control_plot(fig, axes, legend=leg)


# ------------------------------------------------------------------ gust forcing (issue 12)
def quasi_steady_map_plot(qs_map, ax=None, title=None, levels=None):
    """The quasi-steady assumption as a map (docs/theory.md (W5)): |unsteady / quasi-steady moment| and its phase
    against R / b and engine order, with the line R / b = 20 n / pi of thesis (4-2).

    Parameters
    ----------
    qs_map : QuasiSteadyMap
        From :func:`rotor_ss.quasi_steady_map`.
    ax : two axes, optional
        (magnitude, phase).
    levels : sequence of float, optional
        Contour levels of the magnitude (default 0.5, 0.7, 0.8, 0.9, 0.95, 0.99).

    Returns
    -------
    control.ControlPlot
    """
    fig, axes = _axes(ax, 1, 2, figsize=(11, 4.5))
    rb = np.asarray(qs_map.radius_over_semichord, dtype=float)
    n = np.asarray(qs_map.engine_order, dtype=float)
    levels = [0.5, 0.7, 0.8, 0.9, 0.95, 0.99] if levels is None else list(levels)
    panels = ((qs_map.magnitude, "|M_gust / M_quasi-steady|", "viridis", levels),
              (qs_map.phase_deg, "phase of M_gust / M_quasi-steady (deg)", "RdBu_r", None))
    for a, (data, label, cmap, lev) in zip(axes[0], panels):
        if rb.size > 1 and n.size > 1:
            mesh = a.pcolormesh(rb, n, data, shading="nearest", cmap=cmap)
            fig.colorbar(mesh, ax=a, label=label)
            if lev is not None:
                cs = a.contour(rb, n, data, levels=lev, colors="w", linewidths=0.8)
                a.clabel(cs, fontsize=7, fmt="%.2f")
        else:                                   # one row or column: curves
            x, ys = (rb, data) if n.size == 1 else (n, data.T)
            for i, y in enumerate(np.atleast_2d(ys)):
                a.plot(x, y, color=f"C{i}")
            a.set_ylabel(label)
        line = 20.0 * n / np.pi
        if n.size > 1:
            a.plot(line, n, "r--", lw=1.5, label="(4-2): R / b = 20 n / pi")
            a.set_ylabel("engine order n")
            a.legend(fontsize=8, loc="lower right")
        a.set_xscale("log")
        a.set_xlabel("R / b (radius over semichord)")
        a.grid(True, alpha=0.3)
    axes[0, 0].set_title(title or f"N = {qs_map.n_blades}, axis {qs_map.axis:g}: {qs_map.model}", fontsize=9)
    return _control_plot(fig, axes)


# ---------------------------------------------------------------- compressible flow (issue 11)
def damping_against_phase_plot(result, ax=None, title=None):
    """Aerodynamic damping against interblade phase angle at several Mach numbers, resonances marked.

    The field's standard picture of single-degree-of-freedom flutter of a compressible row: one
    curve zeta_A(beta) per Mach number at one reduced frequency, and at each Mach number the two
    phase angles where that frequency is an acoustic resonance (docs/theory.md (C21)) as dotted
    lines in the curve's colour; between them one acoustic mode is cut on (radiates). zeta_A < 0
    is flutter without structural damping (thesis (B7)).

    Parameters
    ----------
    result : PhaseDamping
        From :func:`rotor_ss.damping_against_phase`.

    Returns
    -------
    control.ControlPlot
    """
    fig, axes = _axes(ax, figsize=(7.5, 4.6))
    a = axes[0, 0]
    for c, (m, b, z, marks) in enumerate(zip(result.mach, np.atleast_2d(result.beta), result.zeta,
                                             result.resonant_beta)):
        order = np.argsort(b)
        a.plot(np.rad2deg(b[order]), z[order], color=f"C{c % 10}", label=f"M = {m:g}")
        for b in np.rad2deg(marks):
            a.axvline(b, color=f"C{c % 10}", lw=0.9, ls=":")
    a.axhline(0.0, color="k", lw=0.8)
    a.axvline(0.0, color="0.6", lw=0.6)
    a.set_xlabel("interblade phase angle beta, deg (> 0 forward, < 0 backward)")
    a.set_ylabel(f"aerodynamic damping zeta_A ({result.dof})")
    a.set_xlim(-180, 180)
    a.set_xticks(np.arange(-180, 181, 45))
    a.grid(True, alpha=0.3)
    a.set_title(title or f"k = {result.k:g}; dotted: acoustic resonances (one mode cut on between them)",
                fontsize=9)
    leg = a.legend(fontsize=8)
    return _control_plot(fig, axes, legend=leg)


def mach_flutter_plot(sweep, ax=None, title=None):
    """Flutter speed u_bar against Mach number, one curve per rotor (docs/theory.md section 7).

    The line is the persistent flutter speed at each Mach number (above it the rotor stays unstable);
    where the lowest onset lies below it (a narrow instability next to an acoustic resonance that
    restabilizes, a "bubble") the unstable range is drawn as a bar and the onset as an open marker.
    Points whose flutter is not a bubble are labelled (first rotor) with the dominant interblade
    phase angle of the mode (the critical wave changes with Mach number).

    Parameters
    ----------
    sweep : MachSweep
        From :func:`rotor_ss.mach_sweep`.

    Returns
    -------
    control.ControlPlot
    """
    fig, axes = _axes(ax, figsize=(7, 4.6))
    a = axes[0, 0]
    u = sweep.u_bar
    up = sweep.persistent_u_bar
    phase = sweep.interblade_phase_deg
    styles = ["o-", "s--", "^-."]
    for i, name in enumerate(sweep.names):
        color = f"C{i % 10}"
        a.plot(sweep.mach, up[i], styles[i % 3], color=color, label=f"{name} (persistent)", ms=5)
        for j, (m, res) in enumerate(zip(sweep.mach, sweep.results[i])):
            for lo_, hi_ in getattr(res, "bubbles", []):
                a.plot([m, m], [lo_, hi_], color=color, lw=4, alpha=0.5, solid_capstyle="butt")
            if np.isfinite(u[i, j]) and not np.isclose(u[i, j], up[i, j]):
                a.plot([m], [u[i, j]], styles[i % 3][0], color=color, mfc="none", ms=7)
            elif i == 0 and np.isfinite(u[i, j]):
                a.annotate(f"{phase[i, j]:.0f}", (m, u[i, j]), textcoords="offset points", xytext=(4, 4), fontsize=7)
    a.set_xlabel("Mach number M")
    a.set_ylabel("flutter speed u_bar = U / (omega_0 b)")
    a.grid(True, alpha=0.3)
    a.set_title(title or f"flutter speed against Mach number ({sweep.method}); open markers: onsets of bubbles "
                "next to acoustic resonances", fontsize=8)
    leg = a.legend(fontsize=8)
    return _control_plot(fig, axes, legend=leg)
