"""The ``rotor-ss`` command: flutter, forced response and the reproduction of the source documents.

Subcommands (``rotor-ss SUBCOMMAND --help`` explains each option):

``demo``
    The main job: the thesis's nine-blade rotor, tuned, one blade 5 % high and
    alternate 5 % mistuning; prints the flutter table and writes its figures.
``coefficients``
    Whitehead's (or Theodorsen's) coefficients A(k, beta) (thesis Tables 3-4).
``fit``
    The transient (Pade) standing-wave coefficients (thesis Tables 1, 2, 5, 11).
``flutter``
    The flutter point of one rotor (thesis Chapter 3).
``forced``
    Engine-order forced response (thesis Chapter 4, Figures 16-22).
``impulse``
    Ring-down after an impulse on one blade (thesis Figure 23).
``map``
    A flutter map over ranges of s/c, stagger, Mach, axis, inertia, frequency, damping.
``reproduce``
    Every table and figure of both documents, with deviations (REPORT.md).
``config``
    Print the documented configuration file, or check one.

Every subcommand takes ``--json`` (one JSON object on stdout) and most take
``--config FILE`` (a TOML description of the rotor and its aerodynamics,
:mod:`rotor_ss.config`); command-line options override the file. Errors print
one line and exit with status 2; figures and reports are written only when
the whole job succeeded.

Exit status
-----------
0
    The job succeeded (warnings, if any, qualify the result: one line each on stderr,
    ``rotor-ss SUBCOMMAND: warning: MESSAGE [Category]``, and in the ``warnings`` list of ``--json`` output).
1
    The job ran and printed its result, but a warning says the result is not a valid answer: a forced
    response above the flutter speed (no steady state; ``"stable": false`` and the reason in ``--json``)
    or a number that did not converge (a :class:`~rotor_ss.ConvergenceWarning`).
2
    An error (a bad option value, a bad rotor file, a job beyond the sane limits of time and memory
    without ``--force``, an output that cannot be written): one line on stderr, nothing written.
128 + signal
    Interrupted: 130 (Ctrl-C, SIGINT), 143 (SIGTERM), 129 (SIGHUP); one line on stderr, nothing written.
"""

from __future__ import annotations

import argparse
import contextlib
import functools
import json
import math
import os
import pathlib
import signal
import sys
import threading
import time
import warnings

import numpy as np

from . import limits
from .output import AtomicDirectory, atomic_file, check_writable

__all__ = ["main", "build_parser"]

DEFAULT_OUTPUT = "rotor_ss_output"


class CommandError(Exception):
    """An error to report in one line (exit status 2)."""


class UsageError(Exception):
    """A bad option or option value found by argparse (one line, exit status 2)."""

    def __init__(self, prog, message):
        self.prog, self.message = prog, " ".join(str(message).split())
        super().__init__(f"{prog}: error: {self.message}")


class Interrupted(KeyboardInterrupt):
    """SIGTERM or SIGHUP, raised where the job is so that its output is cleaned up like after Ctrl-C."""

    def __init__(self, signum):
        super().__init__(signum)
        self.signum = signum


class _Parser(argparse.ArgumentParser):
    """argparse whose errors are one line (no usage block): raised as :class:`UsageError`."""

    def error(self, message):
        raise UsageError(self.prog, message)


class _Run:
    """What one run of a subcommand collects: its warnings, and the reason its result is not a valid answer."""

    def __init__(self):
        self.caught = []
        self.invalid = None

    def warnings(self):
        """The distinct warnings, in order: [{"category": name, "message": one line}]."""
        seen, out = set(), []
        for w in self.caught:
            if issubclass(w.category, _SILENT):
                continue
            item = (w.category.__name__, " ".join(str(w.message).split()))
            if item not in seen:
                seen.add(item)
                out.append({"category": item[0], "message": item[1]})
        return out

    def status(self):
        """0, or 1 when a warning says the result is not a valid answer (module docstring)."""
        from .._warnings import ConvergenceWarning
        if self.invalid or any(issubclass(w.category, ConvergenceWarning) for w in self.caught):
            return 1
        return 0


_SILENT = (DeprecationWarning, PendingDeprecationWarning, ImportWarning, ResourceWarning)   # for developers
_RUN = None                      # the run in progress (main sets it), read by _emit_json


# ------------------------------------------------------------------------------ helpers
def _plain(o):
    """``o`` as JSON values: arrays as (nested) lists, complex numbers as [re, im], NaN and inf as null."""
    if isinstance(o, dict):
        return {str(k): _plain(v) for k, v in o.items()}
    if isinstance(o, np.ndarray):
        if np.iscomplexobj(o):
            o = np.stack([o.real, o.imag], axis=-1)
        return _plain(o.tolist())
    if isinstance(o, (list, tuple)):
        return [_plain(v) for v in o]
    if isinstance(o, np.generic):
        o = o.item()
    if isinstance(o, complex):
        return [_plain(o.real), _plain(o.imag)]
    if isinstance(o, float) and not math.isfinite(o):
        return None
    return o


def _emit_json(obj):
    """Print one JSON object; strict JSON (a NaN becomes null, never the invalid token NaN). It carries the
    run's ``warnings`` (category and message; also printed on stderr)."""
    obj = dict(obj)
    if _RUN is not None:
        obj["warnings"] = _RUN.warnings()
    print(json.dumps(_plain(obj), allow_nan=False))


def _stability(poles, u_bar):
    """(stable, reason): whether every pole of the blade row at ``u_bar`` decays (Re p < 0)."""
    p = np.asarray(poles)
    growth = float(p.real.max())
    if growth > 1e-9 * max(1.0, float(np.abs(p).max())):
        return False, (f"the blade row flutters at u_bar = {u_bar:g} (largest Re p = {growth:.3g} > 0): "
                       "lower u_bar below the flutter speed")
    return True, None


def _use_agg():
    from ..plot import use_agg
    use_agg()


def _figure_formats():
    from matplotlib.backend_bases import FigureCanvasBase
    return sorted(FigureCanvasBase.get_supported_filetypes())


def _figure_path(text, option="--figure"):
    """The file a figure option will write: its format checked before any work, '.png' added to a name
    without one (what matplotlib writes; the command prints the path actually written)."""
    path = pathlib.Path(text)
    if text.endswith(("/", os.sep)) or path.is_dir() or path.name in ("", ".", ".."):
        raise CommandError(f"{option} {text!r} is a directory; give a file name, e.g. {path / 'figure.png'}")
    suffix = path.suffix.lower().lstrip(".")
    if not suffix:
        return str(path.with_name(path.name + ".png"))
    formats = _figure_formats()
    if suffix not in formats:
        raise CommandError(f"{option} {text!r}: '.{suffix}' is not a figure format; use one of "
                           + ", ".join("." + f for f in formats))
    return str(path)


def _write_figure(path, make):
    """Draw a figure (``make()`` returns a ControlPlot) and write it to ``path`` atomically (its folders are
    made only when it is written)."""
    from ..plot import save
    _use_agg()
    with atomic_file(path) as tmp:
        save(make(), tmp)
    return pathlib.Path(path)


# ------------------------------------------------------------------------------ the case
_CASE_OPTIONS = {  # argparse dest -> (dotted config key, option text)
    "blades": ("rotor.blades", "--blades"),
    "inertia_ratio": ("rotor.inertia_ratio", "--inertia-ratio"),
    "damping_ratio": ("rotor.damping_ratio", "--damping-ratio"),
    "mistuning": ("mistuning.pattern", "--mistuning"),
    "level": ("mistuning.level", "--level"),
    "mistuned_blade": ("mistuning.blade", "--mistuned-blade"),
    "through": ("mistuning.through", "--through"),
    "seed": ("mistuning.seed", "--seed"),
    "aero": ("aero.model", "--aero"),
    "mach": ("aero.mach", "--mach"),
    "gap_chord": ("aero.gap_chord", "--gap-chord"),
    "stagger": ("aero.stagger_deg", "--stagger"),
    "axis": ("aero.axis", "--axis"),
    "fit_method": ("fit.method", "--fit"),
    "lags": ("fit.lags", "--lags"),
    "k_max": ("fit.k_max", "--k-max"),
    "u_bar_min": ("flutter.u_bar_min", "--u-min"),
    "u_bar_max": ("flutter.u_bar_max", "--u-max"),
}


def _case(args, extra=None):
    """The validated case: defaults, then ``--config FILE``, then the command-line options (and a figure's
    folder checked writable before any work)."""
    figure = getattr(args, "figure", None)
    if figure:
        check_writable(pathlib.Path(figure).parent)
    from .config import default_case, load_case
    case = load_case(args.config) if getattr(args, "config", None) else default_case()
    changes, labels = {}, {}
    options = dict(_CASE_OPTIONS, **(extra or {}))
    for dest, (key, label) in options.items():
        value = getattr(args, dest, None)
        if value is not None:
            changes[key] = value
            labels[key] = label
    case = case.replace(changes, labels) if changes else case
    limits.check(limits.estimate(getattr(args, "command", None), case, args), getattr(args, "force", False))
    return case


def _add_case_options(p, structure=True, pattern=True, fit=True, flutter_range=True,
                      axis_default="0.5, midchord"):
    """The options of the case that this subcommand uses (the others stay at their file or default values).

    ``structure``: the blades' inertia, damping and mistuning level; ``pattern``: --mistuning and --seed
    (the demo runs every pattern); ``fit``: the transient fit; ``flutter_range``: the u_bar search.
    """
    g = p.add_argument_group("rotor and aerodynamics (defaults: the thesis's nine-blade rotor; "
                             "--config FILE, then these options)")
    g.add_argument("--config", metavar="FILE",
                   help="TOML file describing the rotor and its aerodynamics (see 'rotor-ss config'); "
                        "options given here override it")
    g.add_argument("--blades", type=int, metavar="N",
                   help="number of blades N (thesis: 9; interblade phase angles beta_r = 2 pi r / N)")
    if structure:
        g.add_argument("--inertia-ratio", type=float, metavar="NU",
                       help="inertia ratio nu = I_alpha / (pi rho b^4) (thesis (3-6): 86.2, NASA Test Rotor 12)")
        g.add_argument("--damping-ratio", type=float, metavar="ZETA",
                       help="structural damping ratio zeta of each blade (the thesis's rho in Ch. 3; default 0)")
        if pattern:
            g.add_argument("--mistuning", choices=("none", "one", "alternate", "random"),
                           help="mistuning pattern (Section 3.3): none (tuned), one (blade --mistuned-blade "
                                "high, (3-23)), alternate (even blades high, odd low, (3-25)), random (normal, "
                                "seeded)")
        g.add_argument("--level", type=float, metavar="X",
                       help="mistuning level: frequency of the high blade(s) over the low ones minus 1 "
                            "(0.05 = the thesis's 5 %%)" + ("; for 'random' the standard deviation of the "
                                                             "frequencies" if pattern else ""))
        g.add_argument("--mistuned-blade", type=int, metavar="J",
                       help="the mistuned blade of pattern 'one' (default 0)")
        g.add_argument("--through", choices=("inertia", "stiffness"),
                       help="mistune through the inertias at constant stiffness (thesis (3-24), default) or "
                            "the springs")
        if pattern:
            g.add_argument("--seed", type=int, help="seed of the random mistuning pattern")
    g.add_argument("--aero", choices=("whitehead", "subsonic", "theodorsen"),
                   help="aerodynamics: Whitehead's incompressible cascade (default), the subsonic compressible "
                        "cascade (at --mach) or Theodorsen's isolated airfoil (2-48; Possio's at --mach > 0); "
                        "your own tabulated (CFD, test) coefficients through a --config file ([aero] model = "
                        "'table', file = 'coefficients.npz')")
    g.add_argument("--mach", type=float, metavar="M",
                   help="free-stream (relative) Mach number M = U / a, 0 <= M < 1 (default 0, incompressible): "
                        "> 0 makes the cascade the subsonic compressible one and the isolated airfoil Possio's "
                        "(docs/theory.md section 7); supersonic rows are not covered")
    g.add_argument("--gap-chord", type=float, metavar="S_C", help="gap-to-chord ratio s/c (default 1)")
    g.add_argument("--stagger", type=float, metavar="DEG", help="stagger angle xi in degrees (default 45)")
    g.add_argument("--axis", type=float, metavar="ETA",
                   help=f"elastic axis eta, fraction of chord aft of the leading edge (default {axis_default})")
    if fit:
        g.add_argument("--fit", dest="fit_method", choices=("least-squares", "three-point"),
                       help="transient (Pade) fit of the airloads, (2-15)-(2-24): least-squares with --lags lag "
                            "states (default, 3) or the thesis's three-point fit (Appendix A, one lag)")
        g.add_argument("--lags", type=int, metavar="L",
                       help="lag states per coordinate of the least-squares fit (1..6)")
        g.add_argument("--k-max", type=float, metavar="K",
                       help="fitted range 0 <= k <= K of the reduced frequency k = omega b / U (default 1)")
    if flutter_range:
        g.add_argument("--u-min", dest="u_bar_min", type=float, metavar="U",
                       help="lower end of the flutter search in u_bar = U / (omega_0 b) (default 0.5)")
        g.add_argument("--u-max", dest="u_bar_max", type=float, metavar="U",
                       help="upper end of the flutter search (default 10)")


def _fit_info(fit):
    return {"method": fit.method, "lags": int(fit.n_lag), "k_range": list(fit.k_range), "axis": fit.axis,
            "max_error": fit.max_error}


def _fit_text(fit):
    err = "" if fit.max_error is None else f", max error {fit.max_error:.1e}"
    lags = f"{fit.n_lag} lag{'s' if fit.n_lag != 1 else ''}"
    return f"{fit.method} transient fit, {lags}{err} over {fit.k_range[0]:g} <= k <= {fit.k_range[1]:g}"


def _mode_text(res):
    if not res.found:
        return {"stable": "no instability in the search range", "unstable": "already unstable at the lower end"}.get(
            res.kind, res.kind)
    if res.kind == "divergence":
        return f"divergence (frequency zero) at u_bar = {res.u_bar:.5f}"
    return (f"{res.nodal_diameter} nodal diameter {res.direction} wave (beta = {res.interblade_phase_deg:+.0f} deg)")


# ------------------------------------------------------------------------------ demo
def _demo(args):
    import rotor_ss as rs
    from .. import plot
    from ..data.thesis_tables import SECTION_3_3, table_11_arrays
    t0 = time.perf_counter()
    if not args.no_figures:
        check_writable(args.out)                      # before the work, not after it
    case = _case(args)
    if case.compressible and case["aero.model"] != "table":
        return _demo_compressible(args, case, t0)
    level = case["mistuning.level"]
    fit = case.fit()
    cases = {"tuned": case.replace({"mistuning.pattern": "none"}),
             "one blade": case.replace({"mistuning.pattern": "one"}),
             "alternate": case.replace({"mistuning.pattern": "alternate"})}
    rotors = {name: c.rotor() for name, c in cases.items()}
    rng = case.u_bar_range
    results = {name: rs.find_flutter(r, fit, rng) for name, r in rotors.items()}
    if not all(r.found for r in results.values()):
        bad = [n for n, r in results.items() if not r.found]
        raise CommandError(f"no flutter of the {', '.join(bad)} rotor in u_bar = {rng[0]:g}..{rng[1]:g}; "
                           "widen --u-min/--u-max")
    # the thesis's Section 3.3 case (torsion blades), for which its Table 11 coefficients hold
    thesis_case = (case["rotor.blades"] == 9 and case["aero.model"] == "whitehead" and case.mach == 0
                   and case["aero.stagger_deg"] == 45
                   and case["aero.gap_chord"] == 1.0 and case["aero.axis"] == 0.5 and np.all(
                       case["rotor.inertia_ratio"] == 86.2) and abs(level - 0.05) < 1e-12
                   and case["mistuning.through"] == "inertia" and np.all(case["rotor.damping_ratio"] == 0)
                   and case["rotor.mass_ratio"] is None)
    t11 = {}
    if thesis_case:
        fit11 = rs.TransientAero.from_table(**table_11_arrays(), axis=0.5)
        t11 = {name: rs.find_flutter(r, fit11, rng) for name, r in rotors.items()}
    tuned = results["tuned"]

    def change(a, b):
        """Relative change a / b - 1; None where it is undefined (k = 0 at divergence)."""
        return None if a is None or b is None or b == 0 else a / b - 1.0
    rows = []
    for name, res in results.items():
        row = {"case": name, "kind": res.kind, "u_bar": res.u_bar, "k": res.k, "frequency": res.frequency,
               "nodal_diameter": res.nodal_diameter, "direction": res.direction,
               "interblade_phase_deg": res.interblade_phase_deg,
               "u_bar_change": change(res.u_bar, tuned.u_bar), "k_change": change(res.k, tuned.k)}
        if t11:
            row["table_11_u_bar_change"] = change(t11[name].u_bar, t11["tuned"].u_bar)
            row["table_11_k_change"] = change(t11[name].k, t11["tuned"].k)
            key = {"one blade": "one_blade_N9", "alternate": "alternate_N9"}.get(name)
            if key:
                row["thesis_u_bar_change"] = SECTION_3_3[key]["flutter_u_bar_change"]
                row["thesis_k_change"] = SECTION_3_3[key]["flutter_k_change"]
        rows.append(row)
    # figures
    figures = {}
    if not args.no_figures:
        _use_agg()
        u = np.linspace(0.0, max(5.0, 1.3 * max(r.u_bar for r in results.values())), 261)
        loci = {name: rs.stability_locus(r, fit, u) for name, r in rotors.items()}
        out_dir = pathlib.Path(args.out)
        with AtomicDirectory(out_dir) as out:
            def fig(name, cplt, caption):
                plot.save(cplt, out.path(name))
                figures[name] = caption
            fig("flutter_locus_tuned.png", plot.stability_locus_plot(
                loci["tuned"], title=f"Tuned rotor: flutter at u_bar = {tuned.u_bar:.3f} ({_mode_text(tuned)})"),
                "stability locus of the tuned rotor (thesis Figure 7)")
            fig("flutter_locus_one_blade.png", plot.stability_locus_plot(
                loci["one blade"], reference=loci["tuned"],
                title=f"Blade {case['mistuning.blade']} mistuned {100 * level:g} % (solid), tuned (dashed): "
                      f"flutter at u_bar = "
                      f"{results['one blade'].u_bar:.3f}"), "stability locus, one blade mistuned (thesis Figure 9)")
            fig("flutter_locus_alternate.png", plot.stability_locus_plot(
                loci["alternate"], reference=loci["tuned"],
                title=f"Alternately mistuned {100 * level:g} % (solid), tuned (dashed): flutter at u_bar = "
                      f"{results['alternate'].u_bar:.3f}"), "stability locus, alternate mistuning (thesis Figure 10)")
            fig("flutter_modes.png", plot.flutter_mode_plot(results, title="Flutter modes"),
                "flutter modes (thesis Figure 13)")
            levels = np.linspace(0.0, 2 * abs(level) if level else 0.1, 11)
            patterns = np.stack([rs.alternate_frequencies(rotors["tuned"].n_blades, 1.0 + lv) for lv in levels])
            sweep = rs.flutter_sweep(rotors["tuned"], fit, patterns, (rng[0], max(rng[1], 12.0)),
                                     through=case["mistuning.through"], progress=False)   # one batched sweep
            fig("flutter_vs_alternate_mistuning.png",
                plot.flutter_sweep_plot(sweep, levels=levels,
                                        title="Flutter against alternate mistuning (thesis Figure 12)"),
                "flutter speed against alternate mistuning (thesis Figure 12)")
    seconds = time.perf_counter() - t0
    if args.json:
        _emit_json({"case": case.describe(), "fit": _fit_info(fit), "flutter": rows,
                    "figures": {str(pathlib.Path(args.out) / n): c for n, c in figures.items()},
                    "seconds": seconds})
        return 0
    print("rotor-ss demo: flutter of the thesis's nine-blade rotor, tuned and mistuned (thesis Chapter 3)")
    print(f"  rotor: {case.describe().rsplit(', ', 1)[0]}")
    print(f"  aerodynamics: {case.describe_aero()}, {_fit_text(fit)}")
    print(f"  mistuning {100 * level:g} % through the {case['mistuning.through']}: one blade = blade "
          f"{case['mistuning.blade']} high, alternate = even blades high\n")
    head = (f"{'rotor':<11} {'u_bar':>8} {'k':>8} {'gamma':>7}  {'ND':>2} {'direction':<9} {'beta':>5}  "
            f"{'u_bar vs tuned':>14} {'k vs tuned':>10}")
    if t11:
        head += f"  {'thesis 3.3':>10}  {'Table 11 here':>13}"
    print(head)
    print("-" * len(head))
    def percent(x, width):
        return f"{'-':>{width + 1}}" if x is None else f"{100 * x:+{width}.1f}%"
    for row in rows:
        line = f"{row['case']:<11} {row['u_bar']:8.4f} {row['k']:8.4f} {row['frequency']:7.4f}  "
        if row["kind"] == "divergence":             # frequency zero: no wave, no k to compare
            line += f"{'divergence':<18}  "
        else:
            line += (f"{row['nodal_diameter']:>2} {row['direction']:<9} "
                     f"{row['interblade_phase_deg']:+5.0f}  ")
        if row["case"] == "tuned":
            line += f"{'-':>14} {'-':>10}"
        else:
            line += f"{percent(row['u_bar_change'], 13)} {percent(row['k_change'], 9)}"
        if t11 and row["case"] != "tuned":
            thesis = f"{100 * row['thesis_u_bar_change']:+.0f}%/{100 * row['thesis_k_change']:+.0f}%"
            here = f"{100 * row['table_11_u_bar_change']:+.1f}%/{100 * row['table_11_k_change']:+.1f}%"
            line += f"  {thesis:>10}  {here:>13}"
        print(line)
    print("\n  u_bar = U / (omega_0 b) reduced velocity, k = omega b / U = gamma / u_bar (3-35), "
          "gamma = omega / omega_0;")
    print("  beta: dominant interblade phase angle of the flutter mode (> 0: forward, in the direction of rotation).")
    if t11:
        print("  thesis 3.3: the changes printed in the thesis (u_bar/k); Table 11 here: the same StateSpace model "
              "with the thesis's own")
        print("  one-lag coefficients (Table 11), which reproduces them; the converged fit gives the smaller changes "
              "beside.")
    if figures:
        print(f"\n  figures in {args.out}/: " + ", ".join(figures))
    print(f"  ({seconds:.1f} s)")
    return 0


def _demo_compressible(args, case, t0):
    """rotor-ss demo --mach M: the three rotors at Mach number M by both routes (docs/theory.md section 7)."""
    import rotor_ss as rs
    from .. import plot
    mach, aero, rng = case.mach, case.aero(), case.u_bar_range
    level = case["mistuning.level"]
    names = {"tuned": "none", "one blade": "one", "alternate": "alternate"}
    rotors = {name: case.replace({"mistuning.pattern": p}).rotor() for name, p in names.items()}
    exact = {name: rs.mach_flutter(r, aero, mach, u_bar_range=rng, k_range=(0.02, 3.0), n_k=100)
             for name, r in rotors.items()}
    ss = {name: rs.mach_flutter(r, aero, mach, method="state-space", seed=exact[name], u_bar_range=rng)
          for name, r in rotors.items()}
    rows = []
    for name in rotors:
        e, s = exact[name], ss[name]
        rows.append({"case": name, "kind": e.kind, "u_bar": e.u_bar, "k": e.k, "frequency": e.frequency,
                     "nodal_diameter": e.nodal_diameter, "direction": e.direction,
                     "interblade_phase_deg": e.interblade_phase_deg, "mach": mach,
                     "persistent_u_bar": None if math.isnan(e.persistent_u_bar) else e.persistent_u_bar,
                     "resonance": None if e.resonance is None else e.resonance.as_dict(),
                     "resonance_side": e.resonance_side,
                     "state_space_u_bar": s.u_bar if s.found else None,
                     "state_space_interblade_phase_deg": s.interblade_phase_deg if s.found else None,
                     "state_space_fit_error": s.fit_error})
    figures = {}
    if not args.no_figures:
        _use_agg()
        k_ref = ss["tuned"].k if ss["tuned"].found else 0.3
        with AtomicDirectory(pathlib.Path(args.out)) as out:
            pd = rs.damping_against_phase(aero, sorted({0.0, mach}), k_ref, inertia_ratio=float(
                np.mean(rotors["tuned"].inertia_ratio)), axis=rotors["tuned"].elastic_axis)
            plot.save(pd.plot(), out.path("damping_against_phase.png"))
            figures["damping_against_phase.png"] = (f"aerodynamic damping against interblade phase angle at "
                                                    f"k = {k_ref:.3g}, M = 0 and {mach:g}, resonances marked")
            found = {n: s for n, s in ss.items() if s.found}
            if found:
                plot.save(plot.flutter_mode_plot(found, title=f"Flutter modes at M = {mach:g} (state space)"),
                          out.path("flutter_modes.png"))
                figures["flutter_modes.png"] = "flutter modes (thesis Figure 13) at the Mach number"
    seconds = time.perf_counter() - t0
    if args.json:
        _emit_json({"case": case.describe(), "mach": mach, "flutter": rows,
                    "figures": {str(pathlib.Path(args.out) / n): c for n, c in figures.items()}, "seconds": seconds})
        return 0
    print(f"rotor-ss demo at M = {mach:g}: flutter of the thesis's rotor, tuned and mistuned (thesis Chapter 3, "
          f"docs/theory.md section 7)")
    print(f"  rotor: {case.describe().rsplit(', ', 1)[0]}")
    print(f"  mistuning {100 * level:g} %: one blade = blade {case['mistuning.blade']} high, alternate = even "
          f"blades high")
    print(f"  frequency domain (exact coefficients; lowest onset, and where the rotor stays unstable) and state space "
          f"(3-lag fit on a resonance-free window)\n")
    head = (f"{'rotor':<11} {'u_bar':>8} {'k':>8} {'beta':>5} {'resonance':>16}  {'persistent':>10} "
            f"{'state space':>11} {'beta':>5}")
    print(head)
    print("-" * len(head))
    for row in rows:
        if row["kind"] != "flutter":
            print(f"{row['case']:<11} {row['kind']}")
            continue
        res = "-" if row["resonance"] is None else f"{row['resonance_side']} {row['resonance']['k']:.4f}"
        pers = "-" if row["persistent_u_bar"] is None else f"{row['persistent_u_bar']:.4f}"
        ssu = "-" if row["state_space_u_bar"] is None else f"{row['state_space_u_bar']:.4f}"
        ssb = row["state_space_interblade_phase_deg"]
        ssb = "-" if ssb is None else f"{ssb:+.0f}"
        print(f"{row['case']:<11} {row['u_bar']:8.4f} {row['k']:8.4f} {row['interblade_phase_deg']:+5.0f} "
              f"{res:>16}  {pers:>10} {ssu:>11} {ssb:>5}")
    print("\n  u_bar: the lowest flutter onset; a narrow bubble next to an acoustic resonance restabilizes, the rotor "
          "stays unstable above 'persistent'.")
    if figures:
        print(f"\n  figures in {args.out}/: " + ", ".join(figures))
    print(f"  ({seconds:.1f} s)")
    return 0


# ------------------------------------------------------------------------------ coefficients
def _coefficients(args):
    from ..multiblade import interblade_phase_angles
    case = _case(args)
    k = np.array(args.k, dtype=float)
    n = case["rotor.blades"]
    beta = interblade_phase_angles(n)
    aero = case.aero()
    # the thesis's tables are about the leading edge: that is the default here, unless --axis or the file says
    axis = case["aero.axis"] if "axis" in case.raw.get("aero", {}) else 0.0
    A_plus = aero.coefficients(k[:, None], beta[None, :], axis=axis)
    A_minus = aero.coefficients(k[:, None], -beta[None, :], axis=axis)
    if args.json:
        model = "subsonic" if case.compressible and case["aero.model"] == "whitehead" else case["aero.model"]
        _emit_json({"model": model, "mach": case.mach, "gap_chord": case["aero.gap_chord"],
                    "stagger_deg": case["aero.stagger_deg"], "axis": axis, "k": k.tolist(),
                    "beta_deg": np.rad2deg(beta).tolist(), "A_plus": A_plus,
                    "A_minus": A_minus})
        return 0
    what = " (2-48)" if case["aero.model"] == "theodorsen" else ""
    print(f"Coefficients of the {case.describe_aero()}{what}, axis eta = {axis:g}, N = {n}")
    print("A = [[A_A, A_B], [A_C, A_D]] for blade motion exp(i(omega t + j beta)) (thesis (2-26)); "
          "+beta forward, -beta backward wave")
    names = ("A_A", "A_B", "A_C", "A_D")
    for b_i, b in enumerate(beta):
        for sign, table in (("+", A_plus), ("-", A_minus)):
            if sign == "-" and (b_i == 0 or np.isclose(b, np.pi)):
                continue
            print(f"\nbeta = {sign}{np.rad2deg(b):.1f} deg")
            print(f"{'k':>6} " + " ".join(f"{nm:>17}" for nm in names))
            for k_i, kv in enumerate(k):
                vals = table[k_i, b_i].ravel()
                print(f"{kv:6.3f} " + " ".join(f"{v.real:8.4f}{v.imag:+8.4f}i" for v in vals))
    return 0


# ------------------------------------------------------------------------------ fit
def _fit(args):
    case = _case(args)
    fit = case.fit()
    names = ("B2", "B1", "B0", "G", "g", "B2_tilde", "B1_tilde", "B0_tilde", "G_tilde")
    types = {"A": (0, 0), "B": (0, 1), "C": (1, 0), "D": (1, 1)}
    chosen = [t for t in args.types.upper()] if args.types else (["D"] if case["rotor.mass_ratio"] is None
                                                                 else list(types))
    for t in chosen:
        if t not in types:
            raise CommandError(f"--types must be letters from ABCD (A_A lift/plunge ... A_D moment/pitch); got "
                               f"{args.types!r}")
    if args.json:
        out = {"fit": _fit_info(fit), "beta_deg": np.rad2deg(fit.beta).tolist(), "types": chosen,
               "rms_error": fit.rms_error, "mach": case.mach,
               "resonances": [dict(r) for r in fit.info.get("resonances", ())]}
        for name in names:
            arr = getattr(fit, name)
            out[name] = arr.tolist()
        _emit_json(out)
        return 0
    print(f"Transient standing-wave coefficients (thesis (2-15)-(2-24)) at the interblade phase angles "
          f"beta_r = 2 pi r / N of N = {case['rotor.blades']} blades")
    print(f"  {case.describe_aero()}, axis eta = {fit.axis:g}; {_fit_text(fit)}")
    for r in fit.info.get("resonances", ()):
        print(f"  crosses the acoustic resonance of beta = {r['beta_deg']:+.0f} deg (mode {r['mode']}) at "
              f"k = {r['k']:.5f}: fit error {max(r['fit_error'], r['error_at_resonance']):.2g} (docs/theory.md (C22))")
    print("  A-bar(k) = B2 (ik)^2 + B1 ik + B0 + sum_l G_l ik / (ik + g_l);  "
          "A-double-bar(k) = -i [the same with the tilde terms]")
    for t in chosen:
        i, j = types[t]
        print(f"\ntype {t} (A_{t})")
        head = f"{'beta':>6} {'B2':>8} {'B1':>8} {'B0':>8}"
        for l in range(fit.n_lag):
            head += f" {'G' + str(l + 1):>8} {'g' + str(l + 1):>8}"
        head += f" {'B2~':>8} {'B1~':>8} {'B0~':>8}" + "".join(f" {'G' + str(l + 1) + '~':>8}" for l in range(fit.n_lag))
        print(head)
        def cell(x):                                  # 0.0000, not -0.0000, for what rounds to zero
            return f" {0.0 if abs(x) < 5e-5 else x:8.4f}"
        for b in range(fit.n_beta):
            line = f"{np.rad2deg(fit.beta[b]):6.1f}" + "".join(cell(X[b, i, j]) for X in (fit.B2, fit.B1, fit.B0))
            for l in range(fit.n_lag):
                line += cell(fit.G[b, l, i, j]) + cell(fit.g[b, l])
            line += "".join(cell(X[b, i, j]) for X in (fit.B2_tilde, fit.B1_tilde, fit.B0_tilde))
            line += "".join(cell(fit.G_tilde[b, l, i, j]) for l in range(fit.n_lag))
            print(line)
    return 0


# ------------------------------------------------------------------------------ flutter
def _flutter(args):
    import rotor_ss as rs
    case = _case(args)
    if case.compressible and case["aero.model"] != "table":
        return _flutter_compressible(args, case)
    rotor = case.rotor()
    fit = case.fit()
    res = rs.find_flutter(rotor, fit, case.u_bar_range)
    exact = None
    if args.exact:
        exact = rs.frequency_domain_flutter(rotor, case.aero(), u_bar_range=case.u_bar_range)
    if args.figure:
        from .. import plot
        hi = max(case.u_bar_range[1] if not res.found else 1.3 * res.u_bar, 1.0)
        u = np.linspace(0.0, hi, 241)
        locus = rs.stability_locus(rotor, fit, u)
        reference = None if rotor.is_tuned else rs.stability_locus(case.tuned_rotor(), fit, u)
        title = (f"{case.describe()}: " + (f"flutter at u_bar = {res.u_bar:.4f}" if res.found else res.kind))
        _write_figure(args.figure, lambda: plot.stability_locus_plot(locus, reference=reference, title=title))
    if args.json:
        out = res.as_dict()
        out.update({"case": case.describe(), "config": case.as_dict(), "fit": _fit_info(fit)})
        if exact is not None:
            out["exact"] = exact.as_dict()
        if args.figure:
            out["figure"] = str(args.figure)
        _emit_json(out)
        return 0
    print(f"Flutter of the blade row (thesis Chapter 3): {case.describe()}")
    print(f"  aerodynamics: {_fit_text(fit)}")
    print(f"  search: u_bar = U / (omega_0 b) in {case.u_bar_range[0]:g}..{case.u_bar_range[1]:g}")
    if not res.found:
        print(f"  result: {_mode_text(res)}")
    else:
        print(f"  {res.kind} at u_bar = {res.u_bar:.5f}, k = omega b / U = {res.k:.5f}, "
              f"gamma = omega / omega_0 = {res.frequency:.5f}")
        print(f"  mode: {_mode_text(res)}")
        print(f"  {'blade':>6} " + " ".join(f"{j:>6}" for j in range(res.blade_amplitude.size)))
        print(f"  {'|a_j|':>6} " + " ".join(f"{a:6.3f}" for a in res.blade_amplitude))
        print(f"  {'phase':>6} " + " ".join(f"{p:6.0f}" for p in np.rad2deg(res.blade_phase)))
    if exact is not None:
        if exact.found:
            def change(a, b):              # the fitted route against the exact one; '-' where undefined (k = 0)
                return "-" if a is None or b is None or b == 0 else f"{100 * (a / b - 1):+.2f} %"
            print(f"  exact coefficients (frequency domain, no fit): {exact.kind} at u_bar = {exact.u_bar:.5f}, "
                  f"k = {exact.k:.5f} ({change(res.u_bar, exact.u_bar)}, {change(res.k, exact.k)})")
        else:
            print(f"  exact coefficients (frequency domain): {exact.kind}")
    if args.figure:
        print(f"  stability locus written to {args.figure}")
    return 0


def _resonance_text(res):
    if res.resonance is None:
        return "no acoustic resonance of the flutter wave nearby"
    return (f"{res.resonance_side} the acoustic resonance {res.resonance.describe()} "
            f"(relative distance {abs(res.k / res.resonance.k - 1):.3g})")


def _flutter_compressible(args, case):
    """rotor-ss flutter at aero.mach > 0: the frequency-domain route (exact coefficients on a k grid closing in
    on every acoustic resonance) gives the flutter point, the StateSpace route (a fit on the resonance-free
    window about the persistent flutter frequency, docs/theory.md (C23)) checks it and gives the model."""
    import rotor_ss as rs
    rotor, aero, mach = case.rotor(), case.aero(), case.mach
    rng = case.u_bar_range
    exact = rs.mach_flutter(rotor, aero, mach, u_bar_range=rng, k_range=(0.02, 3.0), n_k=100)
    ss = rs.mach_flutter(rotor, aero, mach, method="state-space", seed=exact, u_bar_range=rng)
    persistent = exact.persistent_u_bar
    agreement = (None if not (ss.found and np.isfinite(persistent)) else float(ss.u_bar / persistent - 1.0))
    if args.figure:
        from .. import plot
        fit = ss.fit
        lo, hi = fit.k_range
        u = np.linspace(0.9 / hi, 1.1 / lo if lo > 0 else 1.5 * ss.u_bar, 201)
        locus = rs.stability_locus(rotor, fit, u)
        title = (f"{case.describe()}: state space on k = {lo:.3g}..{hi:.3g}, " +
                 (f"flutter at u_bar = {ss.u_bar:.4f}" if ss.found else ss.kind))
        _write_figure(args.figure, lambda: plot.stability_locus_plot(locus, title=title))
    if args.json:
        out = exact.as_dict()
        out.update({"case": case.describe(), "config": case.as_dict(), "state_space": ss.as_dict(),
                    "state_space_fit": None if ss.fit is None else _fit_info(ss.fit),
                    "state_space_vs_persistent": agreement})
        out["state_space"].pop("blade_amplitude", None)
        out["state_space"].pop("blade_phase_deg", None)
        if args.figure:
            out["figure"] = str(args.figure)
        _emit_json(out)
        return 0
    print(f"Flutter of the blade row in compressible flow (thesis Chapter 3; docs/theory.md section 7): "
          f"{case.describe()}")
    print(f"  search: u_bar = U / (omega_0 b) in {rng[0]:g}..{rng[1]:g} at M = {mach:g}")
    if not exact.found:
        print(f"  frequency domain (exact coefficients): {exact.kind}")
    else:
        print(f"  frequency domain (exact coefficients): flutter at u_bar = {exact.u_bar:.5f}, k = {exact.k:.5f}, "
              f"gamma = {exact.frequency:.5f}; mode: {_mode_text(exact)}")
        print(f"    the flutter frequency lies {_resonance_text(exact)}")
        for lo_, hi_ in exact.bubbles:
            print(f"    unstable only in u_bar = {lo_:.5f}..{hi_:.5f} (a bubble next to an acoustic resonance; "
                  "a little structural damping removes it)")
        if np.isfinite(persistent) and persistent != exact.u_bar:
            print(f"    stays unstable above u_bar = {persistent:.5f}")
    if ss.found:
        lo, hi = ss.fit.k_range
        print(f"  state space (3-lag fit on k = {lo:.4g}..{hi:.4g}, error {ss.fit_error:.1e}): flutter at u_bar = "
              f"{ss.u_bar:.5f}, k = {ss.k:.5f}; mode: {_mode_text(ss)}"
              + ("" if agreement is None else f" ({100 * agreement:+.2g} % from the frequency domain)"))
    else:
        print(f"  state space: {ss.kind}")
    for note in ss.notes:
        print(f"  note: {note}")
    if args.figure:
        print(f"  stability locus written to {args.figure}")
    return 0


# ------------------------------------------------------------------------------ forced
def _windowed_fit(case, u, omega, what):
    """The case's fit for a response at u_bar = u and frequency omega / omega_0 = omega: the fit of [fit] in
    incompressible flow; in compressible flow the fit on the resonance-free window about k = omega / u
    (docs/theory.md (C23)). Where k lies too close to an acoustic resonance for any lag fit the error says
    so and names the nearest --u-bar that works."""
    if not case.compressible or case["aero.model"] == "table" or u <= 0:
        return case.fit()
    from ..multiblade import fold_beta, interblade_phase_angles
    from ..resonance import resonance_window
    k = omega / u
    try:
        return case.fit(k=k)
    except ValueError as exc:
        if "acoustic resonance" not in str(exc):
            raise
        aero, beta = case.aero(), fold_beta(interblade_phase_angles(case["rotor.blades"]))
        hint = ""
        for cand in sorted(np.geomspace(u / 4, 4 * u, 241), key=lambda c: abs(math.log(c / u))):
            try:
                resonance_window(aero, beta, omega / cand)
            except ValueError:
                continue
            hint = f"; the nearest --u-bar that keeps clear is about {cand:.3g}"
            break
        raise CommandError(f"at --mach {case.mach:g} the {what} frequency k = omega b / U = {k:.4g} (--u-bar {u:g}) "
                           f"lies too close to an acoustic resonance for a StateSpace (lag) fit: {exc}{hint}") from None


def _forced(args):
    import rotor_ss as rs
    case = _case(args, {"engine_order": ("forced.engine_order", "--engine-order"),
                        "u_bar": ("forced.u_bar", "--u-bar"),
                        "omega_min": ("forced.omega_min", "--omega-min"),
                        "omega_max": ("forced.omega_max", "--omega-max"),
                        "points": ("forced.points", "--points"),
                        "forcing": ("forced.forcing", "--forcing"),
                        "flow_angle_deg": ("forced.flow_angle_deg", "--flow-angle-deg")})
    n, u = case["forced.engine_order"], case["forced.u_bar"]
    omega = np.linspace(case["forced.omega_min"], case["forced.omega_max"], case["forced.points"])
    # compressible: fitted on the resonance-free window about the forcing frequency k = omega / u_bar
    rotor, fit = case.rotor(), _windowed_fit(case, u, float(np.mean(omega)), "forcing")
    model = case["forced.forcing"]
    forcing = {"forcing_model": model}
    if model == "gust":
        forcing["gust"] = rs.gust_forcing(case.aero(), flow_angle_deg=case["forced.flow_angle_deg"])
    resp = rs.engine_order_response(rotor, fit, u, n, omega, **forcing)
    stable, unstable_reason = _stability(resp.poles, u)
    w_p, a_p, j_p = resp.peak()
    hp, hp_error = None, None
    if not stable:                  # above the flutter speed the harmonic response is no steady state
        _RUN.invalid = unstable_reason
        hp_error = "no steady state: " + unstable_reason
    else:
        try:
            hp = resp.half_power_damping()
        except ValueError as exc:
            hp_error = str(exc)
    amp = None
    if not rotor.is_tuned:
        tuned = rs.engine_order_response(case.tuned_rotor(), fit, u, n, omega, **forcing)
        amp = a_p / tuned.peak()[1]
    if args.figure:
        from .. import plot
        data = {"this rotor": resp} if rotor.is_tuned else {"tuned": tuned, "mistuned": resp}
        blades = [f"alpha[{j}]" for j in sorted({0, 1, rotor.n_blades - 1, j_p})]
        _write_figure(args.figure, lambda: plot.frequency_response_plot(
            data, outputs=blades, title=f"engine order {n}, u_bar = {u:g}: {case.describe()}"))
    if args.json:
        out = {"case": case.describe(), "engine_order": n, "u_bar": u, "nodal_diameter": resp.nodal_diameter,
               "direction": resp.direction, "omega": omega, "blade_amplitude": resp.blade_amplitude,
               "blade_phase_deg": np.rad2deg(resp.blade_phase),
               "peak": {"omega": w_p, "amplitude": a_p, "blade": int(j_p)},
               "amplification": amp, "fit": _fit_info(fit), "forcing_model": model, "mach": case.mach,
               "stable": stable, "unstable_reason": unstable_reason}
        if model == "gust":
            out["flow_angle_deg"] = case["forced.flow_angle_deg"]
        if hp is not None:
            out["half_power_damping"] = hp.damping_ratio
            out["eigenvalue_damping"] = hp.eigenvalue_damping_ratio
        if args.figure:
            out["figure"] = str(args.figure)
        _emit_json(out)
        return 0
    print(f"Engine-order forced response (thesis Chapter 4): {case.describe()}")
    print(f"  engine order n = {n} excites nodal diameter {resp.nodal_diameter} ({resp.direction} wave) of a tuned "
          f"rotor (4-11), (4-12); u_bar = {u:g}; {_fit_text(fit)}")
    if model == "gust":
        k_p = w_p / u
        print(f"  forcing: the wake / distortion of engine order {n} with the exact gust loads of the {case.describe_aero()}"
              f" (docs/theory.md (W4)), flow-angle fluctuation {case['forced.flow_angle_deg']:g} deg; k = omega / u_bar "
              f"= {k_p:.4g} at the peak (R / b = {n / k_p if k_p > 0 else float('inf'):.3g} with U = Omega R)")
        unit = "for that gust"
    else:
        print("  forcing: quasi-steady engine-order moment f_bar = 1 (thesis (4-3)-(4-9))")
        unit = "per unit forcing"
    if not stable:
        print(f"  NOT A STEADY STATE: {unstable_reason}; the numbers below are the formal harmonic solution")
    print(f"  largest response: |alpha| = {a_p:.5g} {unit} on blade {j_p} at omega / omega_0 = {w_p:.5f}")
    if hp is not None:
        print(f"  damping from the half-power points (4-15): {hp.damping_ratio:.5f}; eigenvalue damping of the "
              f"forced mode: {hp.eigenvalue_damping_ratio:.5f}")
    else:
        print(f"  half-power damping: not available ({hp_error})")
    if amp is not None:
        print(f"  amplification by mistuning (largest blade peak over the tuned rotor's): {amp:.4f}")
    if args.figure:
        print(f"  Bode plot written to {args.figure}")
    return 0


# ------------------------------------------------------------------------------ impulse
def _impulse(args):
    import rotor_ss as rs
    case = _case(args, {"impulse_blade": ("impulse.blade", "--blade"), "u_bar": ("impulse.u_bar", "--u-bar"),
                        "tau_max": ("impulse.tau_max", "--tau-max"), "points": ("impulse.points", "--points")})
    blade, u = case["impulse.blade"], case["impulse.u_bar"]
    # compressible: fitted on the resonance-free window about the blades' frequency, k = 1 / u_bar
    rotor, fit = case.rotor(), _windowed_fit(case, u, 1.0, "blades'")
    tau = np.linspace(0.0, case["impulse.tau_max"], case["impulse.points"])
    resp = rs.blade_impulse_response(rotor, fit, u, blade=blade, timepts=tau)
    y = np.atleast_2d(np.asarray(resp.outputs))
    env = np.atleast_2d(np.asarray(resp.envelope))
    peak = env.max(axis=1)
    when = tau[np.argmax(env, axis=1)]
    decay = float(resp.least_damped_rate)
    stable = decay > 0
    unstable_reason = None if stable else (f"the blade row flutters at u_bar = {u:g}: the response grows "
                                           f"(slowest decay rate {decay:.3g} <= 0)")
    if not stable:
        warnings.warn(unstable_reason, RuntimeWarning, stacklevel=1)
    if args.figure:
        from .. import plot
        _write_figure(args.figure, lambda: plot.impulse_plot(resp, title=f"impulse on blade {blade}, u_bar = {u:g}"))
    if args.json:
        out = {"case": case.describe(), "blade": blade, "u_bar": u, "tau": tau, "outputs": list(resp.output_labels),
               "alpha": y, "envelope_peak": peak, "envelope_peak_time": when, "decay_rate": decay,
               "fit": _fit_info(fit), "mach": case.mach, "stable": stable, "unstable_reason": unstable_reason}
        if args.figure:
            out["figure"] = str(args.figure)
        _emit_json(out)
        return 0
    print(f"Ring-down after an impulsive moment on blade {blade} (thesis Section 4.2, Figure 23): {case.describe()}")
    print(f"  u_bar = {u:g}, tau = omega_0 t = 0..{tau[-1]:g}; blades are coupled only through the airloads")
    print(f"  {'blade':>9} {'peak envelope':>14} {'at tau':>8}")
    for j in range(y.shape[0]):
        print(f"  {resp.output_labels[j]:>9} {peak[j]:14.5g} {when[j]:8.1f}")
    print(f"  slowest decay rate of the ring-down, -max Re p: {decay:.5g} (per unit tau)")
    if args.figure:
        print(f"  figure written to {args.figure}")
    return 0


# ------------------------------------------------------------------------------ reproduce
def _reproduce(args):
    from .reproduce import reproduce
    check_writable(args.out)
    rep = reproduce(args.out, show_progress=None if not args.json else False, quick=args.quick)
    summary = rep.summary()
    if args.json:
        _emit_json({"report": str(rep.report), "figures": list(rep.figures), "seconds": rep.seconds,
                    "compared": rep.compared,
                    "summary": {k: {"compared": n, "largest_deviation": d} for k, (n, d) in summary.items()}})
        return 0
    print(f"rotor-ss reproduce: {rep.compared} printed numbers compared, {len(rep.figures)} figures, "
          f"{rep.seconds:.0f} s")
    print(f"  report: {rep.report}")
    for source, (n, d) in summary.items():
        print(f"  {source:<36} {n:5d} numbers, largest deviation {d:.4g}")
    return 0


# ------------------------------------------------------------------------------ config
def _config(args):
    from .config import example_toml, load_case
    if args.check:
        case = load_case(args.check)
        if args.json:
            _emit_json({"file": args.check, "valid": True, "case": case.describe(), "config": case.as_dict()})
        else:
            print(f"{args.check}: valid: {case.describe()}")
        return 0
    text = example_toml()
    if args.json:
        from .config import default_case
        _emit_json(default_case().as_dict())
    else:
        sys.stdout.write(text)
    return 0


# ------------------------------------------------------------------------------ map
_MAP_OPTIONS = {  # argparse dest -> [map] key
    "map_gap_chord": "gap_chord", "map_stagger": "stagger_deg", "map_mach": "mach", "map_axis": "axis",
    "map_inertia_ratio": "inertia_ratio", "map_frequency_ratio": "frequency_ratio",
    "map_damping_ratio": "damping_ratio", "map_route": "route", "map_u_design": "u_bar_design",
    "map_workers": "workers", "map_field": "field",
}
_MAP_LABELS = {"map_gap_chord": "--gap-chord", "map_stagger": "--stagger", "map_mach": "--mach", "map_axis": "--axis",
               "map_inertia_ratio": "--inertia-ratio", "map_frequency_ratio": "--frequency-ratio",
               "map_damping_ratio": "--damping-ratio", "map_route": "--route", "map_u_design": "--u-design",
               "map_workers": "--workers", "map_field": "--field"}


def _map_case(args):
    """The case with the map's options: --config, the case options, then the ranges of [map]."""
    from .config import parse_range
    case = _case(args)
    changes, labels = {}, {}
    for dest, key in _MAP_OPTIONS.items():
        value = getattr(args, dest, None)
        if value is None:
            continue
        if isinstance(value, str) and dest not in ("map_route", "map_field"):
            value = parse_range(value, _MAP_LABELS[dest]).tolist()
            value = value[0] if len(value) == 1 else value
        changes[f"map.{key}"] = value
        labels[f"map.{key}"] = _MAP_LABELS[dest]
    return case.replace(changes, labels) if changes else case


def _map(args):
    import concurrent.futures as cf

    import rotor_ss as rs
    from .config import map_grid
    case = _map_case(args)
    grid = map_grid(case)
    if not any(np.ndim(v) == 1 for v in grid.values()):
        raise CommandError("give at least one range, e.g. --gap-chord 0.5:2:0.1 --stagger 0:60:5 (or [map] keys in "
                           "--config FILE)")
    m, f = case.values["map"], case.values["fit"]
    route = m["route"]
    aero = None if case["aero.model"] == "whitehead" else case.aero()
    fit_options = None
    if route == "state-space":
        fit_options = {"method": f["method"], "k_max": f["k_max"]}
        if f["method"] == "least-squares":
            fit_options["lags"] = f["lags"]
    kwargs = dict(aero=aero, route=route, fit_options=fit_options, u_bar_design=m["u_bar_design"],
                  u_bar_range=case.u_bar_range)
    t0 = time.perf_counter()
    if m["workers"] > 1:
        with cf.ProcessPoolExecutor(max_workers=m["workers"]) as pool:
            fmap = rs.flutter_map(case.rotor(), grid, executor=pool, **kwargs)
    else:
        fmap = rs.flutter_map(case.rotor(), grid, **kwargs)
    seconds = time.perf_counter() - t0
    if args.figure:
        title = f"{case.describe()}: flutter map ({route})"
        _write_figure(args.figure, lambda: fmap.plot(field=m["field"], title=title))
    if args.csv:
        with atomic_file(args.csv) as tmp:
            fmap.to_csv(tmp)
    if args.json:
        out = fmap.to_dict()
        out.update({"case": case.describe(), "seconds": seconds})
        if args.figure:
            out["figure"] = str(args.figure)
        if args.csv:
            out["csv"] = str(args.csv)
        _emit_json(out)
        return 0
    print(f"Flutter map ({route}): {case.describe()}")
    print("  axes: " + ", ".join(f"{n} {fmap.coordinates[n][0]:g}..{fmap.coordinates[n][-1]:g} "
                                 f"({fmap.coordinates[n].size})" for n in fmap.names)
          + f"; {fmap.u_bar.size} points in {seconds:.1f} s")
    print("  flutter u_bar (nodal diameter and direction: F forward, B backward, S standing; - no flutter in "
          f"{case.u_bar_range[0]:g}..{case.u_bar_range[1]:g}, d divergence)")
    if len(fmap.names) <= 2:
        first = fmap.names[0]
        second = fmap.names[1] if len(fmap.names) == 2 else None
        cols = fmap.coordinates[second] if second else [None]
        corner = first + (" \\ " + second if second else "")
        print(f"  {corner:>22} " + " ".join(
            f"{c:>10g}" if c is not None else f"{'u_bar':>10}" for c in cols))
        for i, x in enumerate(fmap.coordinates[first]):
            cells = []
            for j in range(len(cols)):
                idx = (i, j) if second else (i,)
                kind = fmap.kind[idx]
                if kind == "flutter":
                    cells.append(f"{fmap.u_bar[idx]:6.3f} {fmap.nodal_diameter[idx]}{fmap.direction[idx][:1].upper()}")
                elif kind == "divergence":
                    cells.append(f"{fmap.u_bar[idx]:6.3f} d")
                else:
                    cells.append("-")
            print(f"  {x:>22g} " + " ".join(f"{c:>10}" for c in cells))
    else:
        for rec in fmap.records():
            print("  " + ", ".join(f"{n} = {rec[n]:g}" for n in fmap.names) + f": {rec['kind']}"
                  + (f" at u_bar = {rec['u_bar']:.4f} ({rec['nodal_diameter']} ND {rec['direction']})"
                     if rec["u_bar"] is not None else ""))
    for note in fmap.warnings:
        print(f"  note: {note}")
    if args.figure:
        print(f"  contour chart written to {args.figure}")
    if args.csv:
        print(f"  table written to {args.csv}")
    return 0


# ------------------------------------------------------------------------------ parser
_EPILOG = """\
Terms (thesis report): u_bar = U / (omega_0 b) reduced velocity, k = omega b / U reduced frequency,
gamma = omega / omega_0 frequency ratio, nu = I_alpha / (pi rho b^4) inertia ratio, beta_r = 2 pi r / N
interblade phase angle (0 < beta < 180 deg: forward wave, in the direction of rotation), eta elastic
axis as a fraction of the chord aft of the leading edge. Exit status 2 on any error (one line on stderr).
"""


def build_parser():
    """The argparse parser of ``rotor-ss`` (every subcommand and option)."""
    fmt = argparse.RawDescriptionHelpFormatter
    parser = _Parser(
        prog="rotor-ss", formatter_class=fmt, epilog=_EPILOG,
        description="Flutter and forced response of tuned and mistuned blade rows: the standing-wave method of the "
                    "thesis report 'Flutter and forced response of mistuned rotors using standing wave analysis' "
                    "on python-control state-space models.")
    from .. import __version__
    parser.add_argument("--version", action="version", version=f"rotor-ss {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="SUBCOMMAND")

    def add(name, func, help_, description):
        p = sub.add_parser(name, help=help_, description=description, formatter_class=fmt, epilog=_EPILOG)
        p.add_argument("--json", action="store_true", help="print one JSON object (machine-readable) instead of text")
        if name not in ("config", "reproduce", "map"):
            p.add_argument("--force", action="store_true",
                           help=f"run a job estimated beyond {limits.SOFT_SECONDS:g} s or "
                                f"{limits.SOFT_BYTES / 1e9:g} GB (refused otherwise; one that cannot fit in memory "
                                "is refused anyway)")
        p.set_defaults(func=func)
        return p

    p = add("demo", _demo, "the main job: flutter of the thesis's rotor, tuned and mistuned, with figures",
            "Flutter of the thesis's nine-blade rotor (N = 9, stagger 45 deg, s/c = 1, midchord, nu = 86.2, no "
            "structural damping): tuned, one blade 5 % high and alternate 5 % mistuning (Section 3.3). Prints the "
            "flutter reduced velocity u_bar and frequency k of each, the nodal diameter and direction of the "
            "flutter mode and the change against the tuned rotor, beside the thesis's numbers; writes the "
            "stability loci (Figures 7, 9, 10), the flutter modes (Figure 13) and the flutter speed against "
            "alternate mistuning (Figure 12) into --out.")
    p.add_argument("--out", default=DEFAULT_OUTPUT, metavar="DIR",
                   help=f"directory for the figures (default ./{DEFAULT_OUTPUT}; created)")
    p.add_argument("--no-figures", action="store_true", help="print the table only")
    _add_case_options(p, pattern=False)

    p = add("coefficients", _coefficients, "aerodynamic coefficients A(k, beta) (thesis Tables 3-4)",
            "Print Whitehead's incompressible cascade coefficients (or Theodorsen's, --aero theodorsen) "
            "A = [[A_A, A_B], [A_C, A_D]] for the interblade phase angles +-2 pi r / N of an N-bladed rotor "
            "(thesis (2-26), Tables 3-4). Moments about the leading edge (as the tables) unless --axis (or the "
            "--config file's aero.axis) is given.")
    p.add_argument("--k", type=float, nargs="+", default=[0.0, 0.1, 0.25, 0.5, 1.0], metavar="K",
                   help="reduced frequencies k = omega b / U (default 0 .1 .25 .5 1, as the thesis's tables)")
    _add_case_options(p, structure=False, fit=False, flutter_range=False,
                      axis_default="0, the leading edge, as the tables")

    p = add("fit", _fit, "transient (Pade) coefficients B2, B1, B0, G, g (thesis Tables 1, 2, 11)",
            "Fit the transient standing-wave airloads (2-15)-(2-24) to the aerodynamic coefficients at the "
            "rotor's interblade phase angles and print them as the thesis's Tables 1, 2 and 11 (type D, the "
            "moment due to pitch, for torsion blades; all four types for bending-torsion blades).")
    p.add_argument("--types", metavar="ABCD",
                   help="coefficient types to print: letters from ABCD (A_A lift/plunge, A_B lift/pitch, "
                        "A_C moment/plunge, A_D moment/pitch)")
    _add_case_options(p, structure=False, flutter_range=False)

    p = add("flutter", _flutter, "flutter point of one rotor (thesis Chapter 3)",
            "Flutter (or divergence) of a tuned or mistuned blade row as pole analysis of its StateSpace model "
            "(thesis (3-26)-(3-35)): the reduced velocity u_bar where an eigenvalue crosses into the right "
            "half-plane, the reduced frequency k = gamma / u_bar, and the flutter mode (blade amplitudes and "
            "phases (3-36)-(3-40), dominant nodal diameter and direction).")
    p.add_argument("--exact", action="store_true",
                   help="also solve with the exact (unfitted) coefficients in the frequency domain (thesis (B4), "
                        "its mistuned form): the reference no fit can bias")
    p.add_argument("--figure", metavar="PNG", help="write the stability locus (thesis Figures 7, 9, 10) to this file")
    _add_case_options(p)

    p = add("forced", _forced, "engine-order forced response (thesis Chapter 4, Figures 16-22)",
            "Steady response to an engine-order excitation (4-3)-(4-14): the blade amplitudes against forcing "
            "frequency, the largest resonance, the damping from the half-power points (4-15) beside the "
            "eigenvalue damping of the forced mode, and for a mistuned rotor the amplification of the largest "
            "blade response over the tuned rotor's.")
    p.add_argument("--engine-order", type=int, metavar="N_EO",
                   help="engine order n, cycles of inflow distortion per revolution (default 1)")
    p.add_argument("--u-bar", type=float, metavar="U", help="reduced velocity u_bar (default 2)")
    p.add_argument("--omega-min", type=float, metavar="W", help="lowest forcing frequency omega / omega_0 (default .9)")
    p.add_argument("--omega-max", type=float, metavar="W", help="highest forcing frequency (default 1.1)")
    p.add_argument("--points", type=int, metavar="M", help="number of forcing frequencies (default 400)")
    p.add_argument("--forcing", choices=("quasi-steady", "gust"),
                   help="quasi-steady engine-order moment f_bar = 1 (thesis (4-3)-(4-9), the default) or the wake / "
                        "distortion of that engine order with the exact gust loads of the aero model at each "
                        "frequency (docs/theory.md (W4))")
    p.add_argument("--flow-angle-deg", type=float, metavar="DEG",
                   help="gust amplitude for --forcing gust: flow-angle fluctuation w0 / U, degrees (default 1)")
    p.add_argument("--figure", metavar="PNG", help="write the Bode plot (Figures 16, 18) to this file")
    _add_case_options(p, flutter_range=False)

    p = add("impulse", _impulse, "ring-down after an impulse on one blade (thesis Figure 23)",
            "Transient response of the blade row to an impulsive moment on one blade (thesis Section 4.2, "
            "Figure 23) through control.impulse_response: every blade's angle and its envelope; on a rigid disk "
            "the blades are coupled only through the airloads.")
    p.add_argument("--blade", dest="impulse_blade", type=int, metavar="J", help="the blade struck (default 0)")
    p.add_argument("--u-bar", type=float, metavar="U", help="reduced velocity u_bar (default 2)")
    p.add_argument("--tau-max", type=float, metavar="T", help="end time in tau = omega_0 t (default 600)")
    p.add_argument("--points", type=int, metavar="M", help="number of time points (default 3000)")
    p.add_argument("--figure", metavar="PNG", help="write the ring-down figure to this file")
    _add_case_options(p, flutter_range=False)

    _add_map_parser(add)

    p = add("reproduce", _reproduce, "every table and figure of both documents, with deviations",
            "Regenerate every table and figure of the thesis and of report 001 that the toolkit computes, each "
            "beside the document's printed numbers with the deviation, as a Markdown report (REPORT.md), "
            "comparisons.json and PNG figures in --out. Takes about a minute.")
    p.add_argument("--out", default="rotor_ss_reproduction", metavar="DIR",
                   help="output directory (default ./rotor_ss_reproduction; created)")
    p.add_argument("--quick", action="store_true",
                   help="draw the figures' curves on coarser grids (the same tables, compared numbers and "
                        "figures, in about half the time)")

    p = add("config", _config, "print the documented configuration file, or check one",
            "Without options: print a TOML file with every key at its default and a comment in the documents' "
            "terms (rotor-ss config > rotor.toml). With --check FILE: validate a file.")
    p.add_argument("--check", metavar="FILE", help="validate this TOML file and describe the rotor")
    return parser


def _add_map_parser(add):
    p = add("map", _map, "flutter map over ranges of s/c, stagger, Mach, axis, inertia, frequency, damping",
            "Flutter point (u_bar, k, nodal diameter and direction) at every point of a grid of design parameters "
            "(rotor_ss.flutter_map): each RANGE is 'start:stop:step' (stop included), 'a,b,c' or one value; "
            "parameters not given stay at the case's values (--config FILE, defaults: the thesis's rotor). The "
            "cascade is solved once per geometry and moved exactly to every elastic axis. Example: rotor-ss map "
            "--gap-chord 0.5:2:0.1 --stagger 0:60:5 --figure map.png --json")
    g = p.add_argument_group("map axes (RANGE: start:stop:step, a,b,c or a value)")
    g.add_argument("--gap-chord", dest="map_gap_chord", metavar="RANGE", help="gap-to-chord ratio s/c")
    g.add_argument("--stagger", dest="map_stagger", metavar="RANGE", help="stagger angle xi, degrees")
    g.add_argument("--mach", dest="map_mach", metavar="RANGE", help="Mach number (0: incompressible)")
    g.add_argument("--axis", dest="map_axis", metavar="RANGE", help="elastic axis eta (fraction of chord aft of the LE)")
    g.add_argument("--inertia-ratio", dest="map_inertia_ratio", metavar="RANGE", help="inertia ratio nu")
    g.add_argument("--frequency-ratio", dest="map_frequency_ratio", metavar="RANGE",
                   help="mean blade frequency ratio gamma")
    g.add_argument("--damping-ratio", dest="map_damping_ratio", metavar="RANGE", help="structural damping ratio zeta")
    g = p.add_argument_group("map options")
    g.add_argument("--route", dest="map_route", choices=("state-space", "exact"),
                   help="state-space (transient fit and poles, default) or exact (frequency domain, no fit)")
    g.add_argument("--u-design", dest="map_u_design", type=float, metavar="U",
                   help="design reduced velocity: draw the flutter boundary u_bar = U and map the least-stable "
                        "aerodynamic damping there")
    g.add_argument("--workers", dest="map_workers", type=int, metavar="W", help="worker processes (default 1)")
    g.add_argument("--field", dest="map_field",
                   choices=("u_bar", "k", "frequency", "nodal_diameter", "least_stable_damping", "fit_error"),
                   help="quantity of the contour chart (default u_bar)")
    g.add_argument("--figure", metavar="PNG", help="write the contour chart with the flutter boundary to this file")
    g.add_argument("--csv", metavar="FILE", help="write one row per grid point to this CSV file")
    g = p.add_argument_group("rotor and aerodynamics (defaults: the thesis's nine-blade rotor; --config FILE, then "
                             "these options)")
    g.add_argument("--config", metavar="FILE", help="TOML file (see 'rotor-ss config'); its [map] table gives ranges")
    g.add_argument("--blades", type=int, metavar="N", help="number of blades N")
    g.add_argument("--mistuning", choices=("none", "one", "alternate", "random"),
                   help="mistuning pattern kept at every point (Section 3.3)")
    g.add_argument("--level", type=float, metavar="X", help="mistuning level (0.05 = 5 %%)")
    g.add_argument("--aero", choices=("whitehead", "theodorsen"), help="aerodynamics (default whitehead)")
    g.add_argument("--fit", dest="fit_method", choices=("least-squares", "three-point"),
                   help="transient fit of the StateSpace route (default least-squares, 3 lags)")
    g.add_argument("--lags", type=int, metavar="L", help="lag states of the least-squares fit")
    g.add_argument("--k-max", type=float, metavar="K", help="fitted range 0 <= k <= K")
    g.add_argument("--u-min", dest="u_bar_min", type=float, metavar="U", help="lower end of the u_bar search")
    g.add_argument("--u-max", dest="u_bar_max", type=float, metavar="U", help="upper end of the u_bar search")


@contextlib.contextmanager
def _signals_as_exceptions():
    """SIGTERM and SIGHUP raise :class:`Interrupted` (and SIGINT KeyboardInterrupt) where the job is, once:
    the output's ``with`` blocks then remove what they had written, and a second signal does not cut that
    cleanup short. The previous handlers come back afterwards (main may run inside another program)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    fired = []

    def handler(signum, frame):
        if fired:                       # already stopping: let the cleanup finish
            return
        fired.append(signum)
        if signum == signal.SIGINT:
            raise KeyboardInterrupt
        raise Interrupted(signum)
    previous = {}
    for name in ("SIGTERM", "SIGHUP", "SIGINT"):
        sig = getattr(signal, name, None)
        if sig is None:
            continue
        current = signal.getsignal(sig)
        if sig == signal.SIGINT and current is not signal.default_int_handler:
            continue                    # someone else (a debugger, a test runner) handles Ctrl-C
        previous[sig] = signal.signal(sig, handler)
    try:
        yield
    finally:
        for sig, old in previous.items():
            signal.signal(sig, old)


def _prepare_outputs(args):
    """Check the output options before any work: a figure's format and folder, a table's folder."""
    if getattr(args, "figure", None):
        args.figure = _figure_path(args.figure)
        check_writable(pathlib.Path(args.figure).parent)
    if getattr(args, "csv", None):
        if pathlib.Path(args.csv).is_dir():
            raise CommandError(f"--csv {args.csv!r} is a directory; give a file name")
        check_writable(pathlib.Path(args.csv).parent)


@functools.lru_cache(maxsize=1)
def _parser():
    """The parser main uses, built once per process (its ~160 options cost 5 ms; parsing does not change it)."""
    return build_parser()


def main(argv=None):
    """Run ``rotor-ss``; returns the exit status (module docstring: 0 success, 1 an invalid result that
    was printed, 2 any error, 128 + signal number when interrupted)."""
    global _RUN
    parser = _parser()
    try:
        args = parser.parse_args(argv)
    except UsageError as exc:
        print(f"{exc.prog}: error: {exc.message} (see '{exc.prog} --help')", file=sys.stderr)
        return 2
    if args.command is None:
        parser.print_help()
        return 2
    name = f"rotor-ss {args.command}"
    run, _RUN = _RUN, _Run()
    try:
        with _signals_as_exceptions():
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                _RUN.caught = caught
                _prepare_outputs(args)
                status = args.func(args)
        for w in _RUN.warnings():
            print(f"{name}: warning: {w['message']} [{w['category']}]", file=sys.stderr)
        return max(status or 0, _RUN.status())
    except BrokenPipeError:  # e.g. 'rotor-ss config | head'
        with contextlib.suppress(OSError):
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())   # no second error at exit
        return 0
    except KeyboardInterrupt as exc:                   # Ctrl-C, or SIGTERM / SIGHUP (Interrupted)
        signum = getattr(exc, "signum", signal.SIGINT)
        print(f"{name}: interrupted ({signal.Signals(signum).name}); no output written", file=sys.stderr)
        return 128 + int(signum)
    except (CommandError, ValueError, TypeError, OSError, ArithmeticError) as exc:   # ConfigError is a ValueError
        print(f"{name}: error: {' '.join(str(exc).split())}", file=sys.stderr)
        return 2
    except (RecursionError, MemoryError) as exc:
        print(f"{name}: error: the job is too large ({type(exc).__name__}); make it smaller", file=sys.stderr)
        return 2
    except Exception as exc:                           # a bug: still one line (ROTOR_SS_TRACEBACK=1 shows it)
        if os.environ.get("ROTOR_SS_TRACEBACK"):
            raise
        print(f"{name}: internal error: {type(exc).__name__}: {' '.join(str(exc).split())} (please report it; "
              "ROTOR_SS_TRACEBACK=1 shows the traceback)", file=sys.stderr)
        return 2
    finally:
        _RUN = run


if __name__ == "__main__":
    sys.exit(main())
