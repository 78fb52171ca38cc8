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
"""

from __future__ import annotations

import argparse
import json
import math
import pathlib
import sys
import time
import warnings

import numpy as np

from .output import AtomicDirectory, check_writable

__all__ = ["main", "build_parser"]

DEFAULT_OUTPUT = "rotor_ss_output"


class CommandError(Exception):
    """An error to report in one line (exit status 2)."""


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
    """Print one JSON object; strict JSON (a NaN becomes null, never the invalid token NaN)."""
    print(json.dumps(_plain(obj), allow_nan=False))


def _use_agg():
    from ..plot import use_agg
    use_agg()


def _write_figure(path, make):
    """Draw a figure (``make()`` returns a ControlPlot) and write it to ``path`` atomically."""
    from ..plot import save
    path = pathlib.Path(path)
    _use_agg()
    with AtomicDirectory(path.parent) as out:
        save(make(), out.path(path.name))
    return path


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
    return case.replace(changes, labels) if changes else case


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
    g.add_argument("--aero", choices=("whitehead", "theodorsen"),
                   help="aerodynamics: Whitehead's incompressible cascade (default) or Theodorsen's isolated "
                        "airfoil (2-48); your own tabulated (CFD, test) coefficients through a --config file "
                        "([aero] model = 'table', file = 'coefficients.npz')")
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
    thesis_case = (case["rotor.blades"] == 9 and case["aero.model"] == "whitehead" and case["aero.stagger_deg"] == 45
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
        _emit_json({"model": case["aero.model"], "gap_chord": case["aero.gap_chord"],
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
               "rms_error": fit.rms_error}
        for name in names:
            arr = getattr(fit, name)
            out[name] = arr.tolist()
        _emit_json(out)
        return 0
    print(f"Transient standing-wave coefficients (thesis (2-15)-(2-24)) at the interblade phase angles "
          f"beta_r = 2 pi r / N of N = {case['rotor.blades']} blades")
    print(f"  {case.describe_aero()}, axis eta = {fit.axis:g}; {_fit_text(fit)}")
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
            print(f"  exact coefficients (frequency domain, no fit): u_bar = {exact.u_bar:.5f}, k = {exact.k:.5f} "
                  f"({100 * (res.u_bar / exact.u_bar - 1):+.2f} %, {100 * (res.k / exact.k - 1):+.2f} %)")
        else:
            print(f"  exact coefficients (frequency domain): {exact.kind}")
    if args.figure:
        print(f"  stability locus written to {args.figure}")
    return 0


# ------------------------------------------------------------------------------ forced
def _forced(args):
    import rotor_ss as rs
    case = _case(args, {"engine_order": ("forced.engine_order", "--engine-order"),
                        "u_bar": ("forced.u_bar", "--u-bar"),
                        "omega_min": ("forced.omega_min", "--omega-min"),
                        "omega_max": ("forced.omega_max", "--omega-max"),
                        "points": ("forced.points", "--points"),
                        "forcing": ("forced.forcing", "--forcing"),
                        "flow_angle_deg": ("forced.flow_angle_deg", "--flow-angle-deg")})
    rotor, fit = case.rotor(), case.fit()
    n, u = case["forced.engine_order"], case["forced.u_bar"]
    omega = np.linspace(case["forced.omega_min"], case["forced.omega_max"], case["forced.points"])
    model = case["forced.forcing"]
    forcing = {"forcing_model": model}
    if model == "gust":
        forcing["gust"] = rs.gust_forcing(case.aero(), flow_angle_deg=case["forced.flow_angle_deg"])
    resp = rs.engine_order_response(rotor, fit, u, n, omega, **forcing)
    w_p, a_p, j_p = resp.peak()
    try:
        hp = resp.half_power_damping()
    except ValueError as exc:
        hp, hp_error = None, str(exc)
    else:
        hp_error = None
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
               "amplification": amp, "fit": _fit_info(fit), "forcing_model": model}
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
    rotor, fit = case.rotor(), case.fit()
    blade, u = case["impulse.blade"], case["impulse.u_bar"]
    tau = np.linspace(0.0, case["impulse.tau_max"], case["impulse.points"])
    resp = rs.blade_impulse_response(rotor, fit, u, blade=blade, timepts=tau)
    y = np.atleast_2d(np.asarray(resp.outputs))
    env = np.atleast_2d(np.asarray(resp.envelope))
    peak = env.max(axis=1)
    when = tau[np.argmax(env, axis=1)]
    decay = float(resp.least_damped_rate)
    if args.figure:
        from .. import plot
        _write_figure(args.figure, lambda: plot.impulse_plot(resp, title=f"impulse on blade {blade}, u_bar = {u:g}"))
    if args.json:
        out = {"case": case.describe(), "blade": blade, "u_bar": u, "tau": tau, "outputs": list(resp.output_labels),
               "alpha": y, "envelope_peak": peak, "envelope_peak_time": when, "decay_rate": decay,
               "fit": _fit_info(fit)}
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
        path = pathlib.Path(args.csv)
        with AtomicDirectory(path.parent) as out:
            fmap.to_csv(out.path(path.name))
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
    parser = argparse.ArgumentParser(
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


def main(argv=None):
    """Run ``rotor-ss``; returns the exit status (0 success, 2 any error)."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return 2
    from .._warnings import FitRangeWarning
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always", FitRangeWarning)
            status = args.func(args)
        seen = set()
        for w in caught:
            text = str(w.message)
            if issubclass(w.category, FitRangeWarning) and text not in seen:
                seen.add(text)
                print(f"rotor-ss {args.command}: warning: {text}", file=sys.stderr)
        return status
    except BrokenPipeError:  # e.g. 'rotor-ss config | head'
        return 0
    except (CommandError, ValueError, TypeError, OSError) as exc:   # ConfigError is a ValueError
        print(f"rotor-ss {args.command}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
