"""A rotor and its aerodynamics described in a TOML file (``rotor-ss --config FILE``).

The file has up to eight tables; every key is optional and defaults to the
thesis's nine-blade case (N = 9, stagger 45 deg, s/c = 1, elastic axis at
midchord, nu = 86.2, no structural damping, thesis Section 3.2). ``rotor-ss
config`` prints the documented file below; ``rotor-ss config --check FILE``
validates one.

.. code-block:: toml

    [rotor]                      # the blades (thesis (3-6), (3-10), (3-11))
    blades = 9                   # N, number of blades
    inertia_ratio = 86.2         # nu = I_alpha / (pi rho b^4) (NASA Test Rotor 12)
    frequency_ratio = 1.0        # gamma_j = omega_j / omega_0: one number or a list of N
    damping_ratio = 0.0          # structural damping ratio zeta (written rho in Ch. 3)
    # mass_ratio = 50.0          # mu = m / (pi rho b^2): makes them bending-torsion blades
    # static_unbalance = 0.0     # x_alpha, c.g. aft of the elastic axis, semichords
    # bending_frequency_ratio = 0.5   # omega_h / omega_alpha (needed with mass_ratio)
    # bending_damping_ratio = 0.0

    [mistuning]                  # thesis Section 3.3, (3-22)-(3-25)
    pattern = "none"             # none | one | alternate | random
    level = 0.05                 # one, alternate: high/low frequency ratio minus 1; random: std
    blade = 0                    # the mistuned blade (pattern "one")
    through = "inertia"          # inertia (constant stiffness, (3-24)) | stiffness
    seed = 0                     # random pattern

    [aero]                       # Chapter 2
    model = "whitehead"          # whitehead (cascade) | theodorsen (isolated airfoil, (2-48)) | table
    # file = "cfd.npz"           # model "table": k, beta_deg, A (n_k, n_beta, 2, 2) [, axis, periodic]
    gap_chord = 1.0              # s/c
    stagger_deg = 45.0           # stagger angle xi, degrees
    axis = 0.5                   # the rotor's elastic axis eta, fraction of chord aft of the leading edge

    [fit]                        # transient (Pade) airloads (2-15)-(2-24), Appendix A
    method = "least-squares"     # least-squares | three-point
    lags = 3                     # lag states per coordinate (least squares, 1..6)
    k_max = 1.0                  # fitted range 0 <= k <= k_max

    [flutter]                    # search range of the reduced velocity u_bar = U / (omega_0 b)
    u_bar_min = 0.5
    u_bar_max = 10.0

    [forced]                     # engine-order forced response (Chapter 4)
    engine_order = 1             # n, cycles per revolution
    u_bar = 2.0                  # reduced velocity of the forced response
    omega_min = 0.9              # forcing frequency range, omega / omega_0
    omega_max = 1.1
    points = 400
    forcing = "quasi-steady"     # quasi-steady (thesis (4-3)-(4-9)) | gust (exact gust loads of [aero])
    flow_angle_deg = 1.0         # gust amplitude: flow-angle fluctuation w0 / U, degrees (forcing "gust")

    [impulse]                    # impulse on one blade (Section 4.2, Figure 23)
    blade = 0
    u_bar = 2.0
    tau_max = 600.0              # nondimensional time omega_0 t
    points = 3000

    [map]                        # a flutter map (rotor-ss map): ranges "start:stop:step", lists or values
    gap_chord = "0.5:2:0.1"      # axes of the map; keys not given stay at [aero] / [rotor]
    stagger_deg = "0:60:5"       # also mach, axis, inertia_ratio, frequency_ratio, damping_ratio
    route = "state-space"        # state-space | exact
    # u_bar_design = 2.5         # the flutter boundary u_bar = u_bar_design
    workers = 1                  # worker processes

Errors name the file, the line and the key, e.g.
``rotor.toml:7: key 'rotor.inertia_ratio' must be > 0; got -3``; they are
raised as :class:`ConfigError` (the command prints the one line and exits
with status 2).
"""

from __future__ import annotations

import dataclasses
import functools
import pathlib
import re
import tomllib
from dataclasses import dataclass

import numpy as np

__all__ = ["ConfigError", "Case", "load_case", "parse_case", "default_case", "example_toml", "load_table",
           "SCHEMA"]


class ConfigError(ValueError):
    """A configuration problem, with the file and line where it is (``str()`` is the one-line message)."""

    def __init__(self, message, path=None, line=None, key=None):
        self.path, self.line, self.key, self.message = path, line, key, message
        where = "" if path is None else (f"{path}:{line}: " if line else f"{path}: ")
        super().__init__(where + message)


# ----------------------------------------------------------------------------- schema
@dataclass(frozen=True)
class Key:
    """One configuration key: kind, default, bounds and the line of documentation."""

    kind: str                   # "int", "float", "str", "floats" (a number or a list of numbers)
    default: object
    doc: str
    minimum: float | None = None
    strict: bool = False        # minimum exclusive
    maximum: float | None = None
    choices: tuple = ()
    optional: bool = False      # default None means "not given"
    example: object = None      # a value to show for an optional key (the printed file, error messages)


SCHEMA = {
    "rotor": {
        "blades": Key("int", 9, "N, number of blades", minimum=1),
        "inertia_ratio": Key("floats", 86.2, "nu = I_alpha / (pi rho b^4); mu r_alpha^2 for bending-torsion blades",
                             minimum=0.0, strict=True),
        "frequency_ratio": Key("floats", 1.0, "gamma_j = omega_alpha_j / omega_0, one number or a list of N",
                               minimum=0.0, strict=True),
        "damping_ratio": Key("floats", 0.0, "structural damping ratio zeta (the thesis's rho in Ch. 3)",
                             minimum=0.0),
        "mass_ratio": Key("floats", None, "mu = m / (pi rho b^2): makes the blades bending-torsion blades",
                          minimum=0.0, strict=True, optional=True, example=50.0),
        "static_unbalance": Key("floats", 0.0, "x_alpha, centre of gravity aft of the elastic axis (semichords)"),
        "bending_frequency_ratio": Key("floats", None, "omega_h / omega_alpha (bending-torsion blades)",
                                       minimum=0.0, strict=True, optional=True, example=0.5),
        "bending_damping_ratio": Key("floats", 0.0, "structural bending damping ratio", minimum=0.0),
    },
    "mistuning": {
        "pattern": Key("str", "none", "none | one | alternate | random (thesis (3-22)-(3-25))",
                       choices=("none", "one", "alternate", "random")),
        "level": Key("float", 0.05, "one, alternate: high/low frequency ratio minus 1; random: standard deviation",
                     minimum=-1.0, strict=True),
        "blade": Key("int", 0, "the mistuned blade of pattern 'one'", minimum=0),
        "through": Key("str", "inertia", "inertia (constant stiffness, (3-24)) | stiffness",
                       choices=("inertia", "stiffness")),
        "seed": Key("int", 0, "seed of the random pattern", minimum=0),
    },
    "aero": {
        "model": Key("str", "whitehead", "whitehead (cascade) | theodorsen (isolated airfoil, (2-48)) | table",
                     choices=("whitehead", "theodorsen", "table")),
        "file": Key("str", None, "model 'table': .npz with k, beta_deg, A (n_k, n_beta, 2, 2), optional "
                    "axis, periodic (your CFD or test data; path relative to this file)", optional=True,
                    example="cfd.npz"),
        "gap_chord": Key("float", 1.0, "gap-to-chord ratio s/c", minimum=0.0, strict=True),
        "stagger_deg": Key("float", 45.0, "stagger angle xi in degrees, |xi| < 90", minimum=-90.0, strict=True,
                           maximum=90.0),
        "axis": Key("float", 0.5, "the blades' elastic axis eta, fraction of chord aft of the leading edge"),
    },
    "fit": {
        "method": Key("str", "least-squares", "least-squares | three-point (Appendix A)",
                      choices=("least-squares", "three-point")),
        "lags": Key("int", 3, "lag states per coordinate (least squares), 1..6", minimum=1, maximum=6),
        "k_max": Key("float", 1.0, "fitted range 0 <= k <= k_max", minimum=0.0, strict=True),
    },
    "flutter": {
        "u_bar_min": Key("float", 0.5, "lower end of the u_bar search", minimum=0.0),
        "u_bar_max": Key("float", 10.0, "upper end of the u_bar search", minimum=0.0, strict=True),
    },
    "forced": {
        "engine_order": Key("int", 1, "engine order n (cycles per revolution, (4-3))", minimum=0),
        "u_bar": Key("float", 2.0, "reduced velocity of the forced response", minimum=0.0),
        "omega_min": Key("float", 0.9, "lowest forcing frequency omega / omega_0", minimum=0.0, strict=True),
        "omega_max": Key("float", 1.1, "highest forcing frequency omega / omega_0", minimum=0.0, strict=True),
        "points": Key("int", 400, "number of forcing frequencies", minimum=2),
        "forcing": Key("str", "quasi-steady", "quasi-steady (thesis (4-3)-(4-9), f_bar = 1) | gust (the wake or "
                       "distortion of this engine order, exact gust loads of the [aero] model, docs/theory.md (W4))",
                       choices=("quasi-steady", "gust")),
        "flow_angle_deg": Key("float", 1.0, "gust amplitude: flow-angle fluctuation w0 / U at midchord, degrees "
                              "(forcing 'gust')", minimum=0.0, strict=True),
    },
    "impulse": {
        "blade": Key("int", 0, "the blade that is struck", minimum=0),
        "u_bar": Key("float", 2.0, "reduced velocity", minimum=0.0),
        "tau_max": Key("float", 600.0, "end of the simulation, nondimensional time omega_0 t",
                       minimum=0.0, strict=True),
        "points": Key("int", 3000, "number of time points", minimum=2),
    },
}

# [map]: a flutter map (rotor-ss map, rotor_ss.flutter_map): each geometry or structural key is a range
# "start:stop:step" (stop included), a list of values or one value; keys not given stay at the [aero] / [rotor]
# values of the case.
SCHEMA["map"] = {
    "gap_chord": Key("range", None, "s/c: 'start:stop:step', a list, or one value (default aero.gap_chord)",
                     minimum=0.0, strict=True, optional=True, example="0.5:2:0.1"),
    "stagger_deg": Key("range", None, "stagger in degrees (default aero.stagger_deg)", minimum=-90.0, strict=True,
                       maximum=90.0, optional=True, example="0:60:5"),
    "mach": Key("range", None, "Mach number 0 <= M < 1 (0: incompressible; default 0)", minimum=0.0, maximum=1.0,
                optional=True, example="0:0.6:0.2"),
    "axis": Key("range", None, "elastic axis eta (default aero.axis)", optional=True, example="0.3:0.6:0.1"),
    "inertia_ratio": Key("range", None, "nu (default rotor.inertia_ratio)", minimum=0.0, strict=True,
                         optional=True, example="50:150:25"),
    "frequency_ratio": Key("range", None, "gamma, the mean blade frequency (default rotor.frequency_ratio)",
                           minimum=0.0, strict=True, optional=True, example="0.8:1.2:0.1"),
    "damping_ratio": Key("range", None, "structural damping zeta (default rotor.damping_ratio)", minimum=0.0,
                         optional=True, example="0:0.01:0.005"),
    "route": Key("str", "state-space", "state-space (fit + poles) | exact (frequency domain, no fit)",
                 choices=("state-space", "exact")),
    "u_bar_design": Key("float", None, "design reduced velocity: the flutter boundary u_bar = u_bar_design",
                        minimum=0.0, strict=True, optional=True, example=2.5),
    "workers": Key("int", 1, "worker processes (1: this process)", minimum=1),
    "field": Key("str", "u_bar", "quantity of the contour chart",
                 choices=("u_bar", "k", "frequency", "nodal_diameter", "least_stable_damping", "fit_error")),
}
#: the [map] keys that are axes of the map, and the flutter_map grid names they stand for
MAP_AXES = {"gap_chord": "gap_chord", "stagger_deg": "stagger_deg", "mach": "mach", "axis": "elastic_axis",
            "inertia_ratio": "inertia_ratio", "frequency_ratio": "frequency_ratio", "damping_ratio": "damping_ratio"}
MAX_RANGE_VALUES = 100_000

_TABLE_DOCS = {
    "rotor": "the blades (thesis (3-6), (3-10), (3-11))",
    "mistuning": "thesis Section 3.3, (3-22)-(3-25)",
    "aero": "Chapter 2: Whitehead's cascade or Theodorsen's isolated airfoil",
    "fit": "transient (Pade) airloads (2-15)-(2-24), Appendix A",
    "flutter": "search range of the reduced velocity u_bar = U / (omega_0 b)",
    "forced": "engine-order forced response (Chapter 4)",
    "impulse": "impulse on one blade (Section 4.2, Figure 23)",
    "map": "flutter map over ranges of these keys (rotor-ss map)",
}


def example_toml():
    """The documented configuration file with every key at its default (``rotor-ss config``)."""
    lines = ["# rotor-ss configuration: every key is optional; the defaults are the thesis's nine-blade",
             "# rotor (N = 9, stagger 45 deg, s/c = 1, midchord, nu = 86.2, zeta = 0)."]
    for table, keys in SCHEMA.items():
        lines += ["", f"[{table}]".ljust(29) + f" # {_TABLE_DOCS[table]}"]
        for name, spec in keys.items():
            text = f"{name} = {_toml_value(_shown_value(spec))}"
            if spec.default is None:                 # optional: shown commented out, with an example value
                text = "# " + text
            lines.append(text.ljust(29) + f" # {spec.doc}")
    return "\n".join(lines) + "\n"


def _shown_value(spec):
    """The value the documentation shows for a key: its default, or its example if it has none."""
    return spec.example if spec.default is None else spec.default


def _toml_value(v):
    if isinstance(v, str):
        return f'"{v}"'
    if isinstance(v, float):
        return repr(v)
    return str(v)


# ------------------------------------------------------------------ line numbers
_HEADER = re.compile(r"^\s*\[\[?\s*([^\]]+?)\s*\]\]?\s*(#.*)?$")
_KEY = re.compile(r"""^\s*((?:[A-Za-z0-9_-]+|"[^"]*"|'[^']*')(?:\s*\.\s*(?:[A-Za-z0-9_-]+|"[^"]*"|'[^']*'))*)\s*=""")


def _split_key(text):
    parts = [p.strip() for p in re.findall(r"""[A-Za-z0-9_-]+|"[^"]*"|'[^']*'""", text)]
    return tuple(p[1:-1] if p[:1] in "\"'" else p for p in parts)


def _strip_strings(line):
    """The line with string contents blanked (so brackets and '#' in strings are ignored)."""
    return re.sub(r'"(?:[^"\\]|\\.)*"|\'[^\']*\'', '""', line)


def key_lines(text):
    """Line number (1-based) of every table header and key of a TOML text.

    Returns
    -------
    dict
        ``{("rotor",): 3, ("rotor", "blades"): 4, ...}``; a key continued over
        several lines (a multi-line array) has the line where it starts.
    """
    lines = {}
    table = ()
    depth = 0
    for number, raw in enumerate(text.splitlines(), start=1):
        line = _strip_strings(raw)
        code = line.split("#", 1)[0]
        if depth > 0:
            depth += code.count("[") + code.count("{") - code.count("]") - code.count("}")
            continue
        m = _HEADER.match(line)
        if m and not _KEY.match(line):
            table = _split_key(m.group(1))
            lines.setdefault(table, number)
            continue
        m = _KEY.match(raw)
        if m:
            key = table + _split_key(m.group(1))
            lines.setdefault(key, number)
            rest = code[code.index("=") + 1:] if "=" in code else ""
            depth = max(0, rest.count("[") + rest.count("{") - rest.count("]") - rest.count("}"))
    return lines


# ------------------------------------------------------------------------- the case
@dataclass(frozen=True)
class Case:
    """A validated rotor, mistuning, aerodynamic model, fit and analysis options.

    Build it with :func:`load_case` (a TOML file), :func:`parse_case` (a TOML
    text) or :func:`default_case` (the thesis's nine-blade rotor); change
    fields with :meth:`replace`. The objects of the toolkit come from
    :meth:`rotor`, :meth:`aero` and :meth:`fit`.
    """

    values: dict
    source: str = "defaults"
    raw: dict = dataclasses.field(default_factory=dict, repr=False)
    lines: dict = dataclasses.field(default_factory=dict, repr=False)

    def __getitem__(self, dotted):
        table, key = dotted.split(".")
        return self.values[table][key]

    def replace(self, changes, labels=None):
        """A new case with ``{"table.key": value}`` changes (None: leave as is), validated like the file.

        ``labels`` maps a dotted key to the name the user gave it (a command-line option such as
        ``--level``): errors about that key name the option instead of a line of the file.
        """
        raw = {t: dict(v) for t, v in self.raw.items()}
        overrides = {}
        for dotted, value in changes.items():
            if value is None:
                continue
            table, key = dotted.split(".")
            if isinstance(value, np.ndarray):
                value = value.tolist()
            raw.setdefault(table, {})[key] = value
            overrides[dotted] = (labels or {}).get(dotted, f"'{dotted}'")
        return _build(raw, self.source, lines=self.lines, path=None if self.source == "defaults" else self.source,
                      overrides=overrides)

    # ---------------------------------------------------------------- objects
    def rotor(self):
        """The :class:`~rotor_ss.Rotor` of ``[rotor]`` with the ``[mistuning]`` pattern applied; its elastic axis
        is ``aero.axis``."""
        from ..rotor import Rotor
        r, m = self.values["rotor"], self.values["mistuning"]
        kwargs = {"damping_ratio": r["damping_ratio"], "elastic_axis": self.values["aero"]["axis"]}
        if r["mass_ratio"] is not None:
            kwargs.update(mass_ratio=r["mass_ratio"], static_unbalance=r["static_unbalance"],
                          bending_frequency_ratio=r["bending_frequency_ratio"],
                          bending_damping_ratio=r["bending_damping_ratio"])
        base = Rotor(r["blades"], r["inertia_ratio"], r["frequency_ratio"], **kwargs)
        pattern = m["pattern"]
        if pattern == "none":
            return base
        from ..rotor import alternate_frequencies, one_blade_frequencies, random_frequencies
        n = r["blades"]
        if pattern == "one":
            gamma = one_blade_frequencies(n, 1.0 + m["level"], m["blade"])
        elif pattern == "alternate":
            gamma = alternate_frequencies(n, 1.0 + m["level"])
        else:
            gamma = random_frequencies(n, m["level"], seed=m["seed"])
        return base.mistune(gamma, through=m["through"])

    def tuned_rotor(self):
        """The same rotor without the mistuning pattern."""
        return self.replace({"mistuning.pattern": "none"}).rotor()

    def aero(self):
        """The aerodynamic model of ``[aero]`` (``WhiteheadCascade``, ``IsolatedAirfoil`` or ``TabulatedAero``)."""
        a = self.values["aero"]
        return _aero(a["model"], a["gap_chord"], a["stagger_deg"], _table_key(a["file"]))

    def fit(self):
        """The transient fit at the rotor's angles 2 pi r / N, about the elastic axis (cached in memory)."""
        a, f = self.values["aero"], self.values["fit"]
        return _fit(a["model"], a["gap_chord"], a["stagger_deg"], a["axis"], self.values["rotor"]["blades"],
                    f["method"], f["lags"], f["k_max"], _table_key(a["file"]))

    @property
    def u_bar_range(self):
        """(u_bar_min, u_bar_max) of ``[flutter]``."""
        return self["flutter.u_bar_min"], self["flutter.u_bar_max"]

    def describe_aero(self):
        """The aerodynamic model in a few words (its geometry only where it has one)."""
        a = self.values["aero"]
        return {"whitehead": f"Whitehead cascade s/c = {a['gap_chord']:g}, stagger {a['stagger_deg']:g} deg",
                "theodorsen": "Theodorsen isolated airfoil",
                "table": f"tabulated coefficients {pathlib.Path(a['file'] or '').name}"}[a["model"]]

    def describe(self):
        """One line describing the case in the documents' terms."""
        r, a, m = self.values["rotor"], self.values["aero"], self.values["mistuning"]
        nu = r["inertia_ratio"]
        nu_text = f"{nu:g}" if np.ndim(nu) == 0 else "per blade"
        aero = self.describe_aero()
        level = 100 * m["level"]
        mist = {"none": "tuned",
                "one": f"blade {m['blade']} mistuned {abs(level):g} % {'high' if level >= 0 else 'low'}",
                "alternate": f"alternate mistuning {level:g} %",
                "random": f"random mistuning, std {m['level']:g}, seed {m['seed']}"}[m["pattern"]]
        zeta = r["damping_ratio"]
        zeta_text = f"{zeta:g}" if np.ndim(zeta) == 0 else "per blade"
        return f"N = {r['blades']}, {aero}, axis eta = {a['axis']:g}, nu = {nu_text}, zeta = {zeta_text}, {mist}"

    def as_dict(self):
        """Plain JSON-ready values (lists for arrays)."""
        def plain(v):
            return v.tolist() if isinstance(v, np.ndarray) else v
        return {t: {k: plain(v) for k, v in keys.items()} for t, keys in self.values.items()}


def _table_key(path):
    """(path, modification time) of a table file: the in-memory caches notice a changed file."""
    if path is None:
        return None
    p = pathlib.Path(path)
    return (str(p), p.stat().st_mtime_ns if p.exists() else None)


def load_table(path):
    """A ``TabulatedAero`` from an .npz file: k (n_k,), beta_deg (n_beta,), A complex (n_k, n_beta, 2, 2),
    optional axis (default 0, the leading edge) and periodic (default False).

    Raises
    ------
    ValueError
        Naming what is missing or misshapen.
    """
    from ..aero import TabulatedAero
    p = pathlib.Path(path)
    if not p.exists():
        raise ValueError(f"no such file {str(p)!r}")
    try:
        with np.load(p, allow_pickle=False) as data:
            arrays = {name: data[name] for name in data.files}
    except Exception as exc:
        raise ValueError(f"cannot read {str(p)!r} as .npz ({exc})") from None
    missing = [name for name in ("k", "beta_deg", "A") if name not in arrays]
    if missing:
        raise ValueError(f"{p.name} lacks the array(s) {', '.join(missing)} (needs k, beta_deg, A)")
    axis = float(arrays["axis"]) if "axis" in arrays else 0.0
    periodic = bool(arrays["periodic"]) if "periodic" in arrays else False
    return TabulatedAero(arrays["k"], np.deg2rad(arrays["beta_deg"]), arrays["A"], axis=axis, periodic=periodic)


@functools.lru_cache(maxsize=8)
def _aero(model, gap_chord, stagger_deg, table=None):
    from ..aero import IsolatedAirfoil, WhiteheadCascade
    if model == "theodorsen":
        return IsolatedAirfoil()
    if model == "table":
        return load_table(table[0])
    return WhiteheadCascade(gap_chord=gap_chord, stagger_deg=stagger_deg)


@functools.lru_cache(maxsize=16)
def _fit(model, gap_chord, stagger_deg, axis, n_blades, method, lags, k_max, table=None):
    from ..multiblade import interblade_phase_angles
    from ..transient import fit_transient
    aero = _aero(model, gap_chord, stagger_deg, table)
    beta = interblade_phase_angles(n_blades)      # the isolated airfoil gives the same fit at every angle
    if method == "least-squares":
        return fit_transient(aero, beta, axis=axis, method="least-squares", lags=lags, k_max=k_max)
    return fit_transient(aero, beta, axis=axis, method="three-point", k_max=k_max)


def default_case():
    """The thesis's nine-blade rotor (all defaults)."""
    return _build({}, "defaults", lines={}, path=None)


def parse_case(text, path="<string>"):
    """Validate a TOML text and return the :class:`Case`; raises :class:`ConfigError`."""
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise _decode_error(exc, text, path) from None
    return _build(raw, str(path), lines=key_lines(text), path=str(path))


def load_case(path):
    """Read and validate a TOML file (``--config FILE``); raises :class:`ConfigError`."""
    p = pathlib.Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ConfigError("no such file", path=str(path)) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError(f"cannot read the file ({exc})", path=str(path)) from None
    return parse_case(text, path=str(path))


def _decode_error(exc, text, path):
    msg = str(exc)
    m = re.search(r"\(at line (\d+), column (\d+)\)", msg)
    line = int(m.group(1)) if m else None
    if line is None and "end of document" in msg:
        lines = text.splitlines()
        line = max((i + 1 for i, l in enumerate(lines) if l.strip()), default=1)
    reason = re.sub(r"\s*\(at (line \d+, column \d+|end of document)\)", "", msg).strip()
    key_text = ""
    if line is not None:
        raw = text.splitlines()[line - 1] if line - 1 < len(text.splitlines()) else ""
        km = _KEY.match(raw)
        if km:
            header = ()                      # the last table header before the line
            for number, l in enumerate(text.splitlines()[:line - 1], start=1):
                hm = _HEADER.match(_strip_strings(l))
                if hm and not _KEY.match(l):
                    header = _split_key(hm.group(1))
            key = ".".join(header + _split_key(km.group(1)))
            after = raw[km.end():].split("#", 1)[0].strip()
            if not after:
                table, _, name = key.rpartition(".")
                spec = SCHEMA.get(table, {}).get(name)
                example = "1.0" if spec is None else _toml_value(_shown_value(spec))
                return ConfigError(f"key '{key}' has no value (write e.g. {name} = {example})",
                                   path=path, line=line, key=key)
            key_text = f"key '{key}': "
    return ConfigError(f"{key_text}not valid TOML: {reason}", path=path, line=line)


def _check_value(spec, dotted, value, where):
    """Type and bounds of one value; returns it normalized (float, int, str or ndarray)."""
    def fail(what):
        raise ConfigError(f"key '{dotted}' {what}; got {_show(value)}", **where)

    if spec.kind == "range":
        return _check_range(spec, dotted, value, where)
    if spec.kind == "str":
        if not isinstance(value, str):
            fail("must be a string" + (f" ({' | '.join(spec.choices)})" if spec.choices else ""))
        if spec.choices and value not in spec.choices:
            fail("must be one of " + ", ".join(repr(c) for c in spec.choices))
        return value
    if spec.kind == "int":
        if isinstance(value, bool) or not isinstance(value, int):
            fail("must be an integer")
        out = value
    elif spec.kind == "float":
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            fail("must be a number")
        out = float(value)
    else:  # floats: a number or a list of numbers
        if isinstance(value, list):
            if not value or any(isinstance(v, bool) or not isinstance(v, (int, float)) for v in value):
                fail("must be a number or a non-empty list of numbers")
            out = np.array(value, dtype=float)
        elif isinstance(value, bool) or not isinstance(value, (int, float)):
            fail("must be a number or a list of numbers")
        else:
            out = float(value)
    arr = np.asarray(out, dtype=float)
    if not np.all(np.isfinite(arr)):
        fail("must be finite")
    if spec.minimum is not None:
        bad = arr <= spec.minimum if spec.strict else arr < spec.minimum
        if np.any(bad):
            fail(f"must be {'>' if spec.strict else '>='} {spec.minimum:g}")
    if spec.maximum is not None:
        bad = arr >= spec.maximum if spec.strict else arr > spec.maximum
        if np.any(bad):
            fail(f"must be {'<' if spec.strict else '<='} {spec.maximum:g}")
    return out


def _show(value):
    if isinstance(value, str):
        return repr(value)
    if isinstance(value, dict):
        return "a table"
    if isinstance(value, bool):
        return "true" if value else "false"
    return repr(value)


def _build(raw, source, lines, path, overrides=None):
    """Validate the raw TOML dict against SCHEMA and the cross-key rules; return a Case.

    ``overrides`` maps dotted keys set outside the file (command-line options) to their labels;
    errors about them name the option, not a line of the file.
    """
    overrides = overrides or {}
    try:
        return _build_checked(raw, source, lines, path, overrides)
    except ConfigError as exc:
        if exc.key in overrides:
            label = overrides[exc.key]
            message = exc.message.replace(f"key '{exc.key}'", f"{label} (key '{exc.key}')")
            raise ConfigError(message, key=exc.key) from None
        raise


def _build_checked(raw, source, lines, path, overrides):
    def where(*key):
        if path is None:
            return {"path": None, "line": None, "key": ".".join(key)}
        line = lines.get(key)
        if line is None and len(key) > 1:
            line = lines.get(key[:1])
        return {"path": path, "line": line, "key": ".".join(key)}

    values = {}
    for table, value in raw.items():
        if table not in SCHEMA and not isinstance(value, dict):      # a key above the first [table]
            homes = [t for t, keys in SCHEMA.items() if table in keys]
            raise ConfigError(f"key '{table}' stands outside any table" + (
                "; it belongs under " + " or ".join(f"[{t}]" for t in homes) if homes else
                f"; the tables are {', '.join('[' + t + ']' for t in SCHEMA)}"), **where(table))
        if table not in SCHEMA:
            near = _near(table, SCHEMA)
            raise ConfigError(f"unknown table '[{table}]'" + (f" (did you mean '[{near}]'?)" if near else "")
                              + f"; the tables are {', '.join('[' + t + ']' for t in SCHEMA)}", **where(table))
        if not isinstance(value, dict):
            raise ConfigError(f"'{table}' must be a table [{table}]; got {_show(value)}", **where(table))
        for key in value:
            if key not in SCHEMA[table]:
                near = _near(key, SCHEMA[table])
                raise ConfigError(f"unknown key '{table}.{key}'" + (f" (did you mean '{table}.{near}'?)" if near
                                                                   else "")
                                  + f"; [{table}] takes {', '.join(SCHEMA[table])}", **where(table, key))
    for table, keys in SCHEMA.items():
        given = raw.get(table, {})
        values[table] = {}
        for key, spec in keys.items():
            if key in given:
                values[table][key] = _check_value(spec, f"{table}.{key}", given[key], where(table, key))
            else:
                values[table][key] = spec.default
    # ------------------------------------------------------------ cross-key rules
    r, m, a, fl, fo, im = (values[t] for t in ("rotor", "mistuning", "aero", "flutter", "forced", "impulse"))
    n = r["blades"]
    for key in ("inertia_ratio", "frequency_ratio", "damping_ratio", "mass_ratio", "static_unbalance",
                "bending_frequency_ratio", "bending_damping_ratio"):
        v = r[key]
        if isinstance(v, np.ndarray) and v.shape != (n,):
            raise ConfigError(f"key 'rotor.{key}' must be one number or a list of rotor.blades = {n} numbers; "
                              f"got {v.size} numbers", **where("rotor", key))
    bending = r["mass_ratio"] is not None
    if bending and r["bending_frequency_ratio"] is None:
        raise ConfigError("key 'rotor.bending_frequency_ratio' is missing: bending-torsion blades (rotor.mass_ratio "
                          "given) need omega_h / omega_alpha", **where("rotor", "mass_ratio"))
    if not bending:
        for key in ("bending_frequency_ratio", "static_unbalance", "bending_damping_ratio"):
            if key in raw.get("rotor", {}) and np.any(np.asarray(r[key]) != 0):
                raise ConfigError(f"key 'rotor.{key}' needs rotor.mass_ratio (bending-torsion blades); a torsion "
                                  "blade has no bending degree of freedom", **where("rotor", key))
    else:
        x2 = np.asarray(r["static_unbalance"]) ** 2
        if np.any(np.asarray(r["inertia_ratio"]) / np.asarray(r["mass_ratio"]) <= x2):
            raise ConfigError("key 'rotor.static_unbalance' must satisfy x_alpha^2 < r_alpha^2 = inertia_ratio / "
                              f"mass_ratio; got {_show(r['static_unbalance'])}", **where("rotor", "static_unbalance"))
    if m["pattern"] != "none":
        if "frequency_ratio" in raw.get("rotor", {}) and np.any(np.asarray(r["frequency_ratio"]) != 1.0):
            raise ConfigError(f"key 'rotor.frequency_ratio' cannot be combined with mistuning.pattern = "
                              f"'{m['pattern']}' (the pattern sets the blade frequencies); give per-blade "
                              "frequencies with pattern = 'none'", **where("rotor", "frequency_ratio"))
        if m["pattern"] == "random" and m["level"] < 0:
            raise ConfigError(f"key 'mistuning.level' is the standard deviation of the random pattern and must "
                              f"be >= 0; got {m['level']!r}", **where("mistuning", "level"))
        if m["pattern"] == "random" and m["level"] >= 0.3:
            raise ConfigError(f"key 'mistuning.level' = {m['level']!r} is too large a standard deviation "
                              "(blade frequencies would turn negative); use < 0.3", **where("mistuning", "level"))
    if m["blade"] >= n:
        raise ConfigError(f"key 'mistuning.blade' must be a blade 0..{n - 1}; got {m['blade']}",
                          **where("mistuning", "blade"))
    if im["blade"] >= n:
        raise ConfigError(f"key 'impulse.blade' must be a blade 0..{n - 1}; got {im['blade']}",
                          **where("impulse", "blade"))
    if a["model"] == "table":
        if a["file"] is None:
            raise ConfigError("key 'aero.file' is missing: aero.model = 'table' reads its coefficients from an "
                              ".npz file (k, beta_deg, A)", **where("aero", "model"))
        base = pathlib.Path(path).parent if path else pathlib.Path(".")
        resolved = pathlib.Path(a["file"]) if pathlib.Path(a["file"]).is_absolute() else base / a["file"]
        try:
            _aero("table", a["gap_chord"], a["stagger_deg"], _table_key(resolved))
        except (ValueError, TypeError) as exc:
            raise ConfigError(f"key 'aero.file': {exc}", **where("aero", "file")) from None
        a["file"] = str(resolved)
    elif a["file"] is not None:
        raise ConfigError(f"key 'aero.file' is used only with aero.model = 'table'; got model '{a['model']}'",
                          **where("aero", "file"))
    if fl["u_bar_max"] <= fl["u_bar_min"]:
        raise ConfigError(f"key 'flutter.u_bar_max' must exceed flutter.u_bar_min = {fl['u_bar_min']:g}; got "
                          f"{fl['u_bar_max']:g}", **where("flutter", "u_bar_max"))
    if fo["omega_max"] <= fo["omega_min"]:
        raise ConfigError(f"key 'forced.omega_max' must exceed forced.omega_min = {fo['omega_min']:g}; got "
                          f"{fo['omega_max']:g}", **where("forced", "omega_max"))
    if fo["forcing"] == "gust" and a["model"] == "table":
        raise ConfigError("key 'forced.forcing' = 'gust' needs gust loads, which a coefficient table (aero.model = "
                          "'table') does not carry; use aero.model 'whitehead' or 'theodorsen' (Sears)",
                          **where("forced", "forcing"))
    return Case(values=values, source=source, raw={t: dict(v) for t, v in raw.items()}, lines=dict(lines))


def _near(word, options):
    import difflib
    got = difflib.get_close_matches(word, list(options), n=1, cutoff=0.6)
    return got[0] if got else None


# ----------------------------------------------------------------------------- flutter maps
def parse_range(text, name="range"):
    """Values of a range 'start:stop:step' (stop included when it falls on the grid), 'a,b,c' or one number.

    Raises ValueError naming ``name`` (a key or an option) for anything else: a step <= 0, a stop below the
    start, more than MAX_RANGE_VALUES values, or a token that is not a finite number.
    """
    if isinstance(text, bool):
        raise ValueError(f"{name} must be a range 'start:stop:step', a list or a number; got {text!r}")
    if isinstance(text, (int, float)):
        values = np.array([float(text)])
    elif isinstance(text, (list, tuple)):
        if not text or any(isinstance(v, bool) or not isinstance(v, (int, float)) for v in text):
            raise ValueError(f"{name} must be a non-empty list of numbers; got {text!r}")
        values = np.array(text, dtype=float)
    elif isinstance(text, str):
        def number(token):
            try:
                v = float(token)
            except ValueError:
                raise ValueError(f"{name}: {token.strip()!r} is not a number (write 'start:stop:step', e.g. "
                                 f"'0.5:2:0.1', or 'a,b,c', or one number); got {text!r}") from None
            if not np.isfinite(v):
                raise ValueError(f"{name}: values must be finite; got {text!r}")
            return v
        if ":" in text:
            parts = text.split(":")
            if len(parts) != 3:
                raise ValueError(f"{name} must be 'start:stop:step' (three numbers); got {text!r}")
            start, stop, step = (number(t) for t in parts)
            if step <= 0:
                raise ValueError(f"{name}: the step of '{text}' must be > 0")
            if stop < start:
                raise ValueError(f"{name}: the range '{text}' runs backwards (stop < start); write it "
                                 f"'{parts[1]}:{parts[0]}:{parts[2]}'")
            count = int(np.floor((stop - start) / step * (1 + 1e-12) + 1e-9)) + 1
            if count > MAX_RANGE_VALUES:
                raise ValueError(f"{name}: '{text}' has {count} values, more than {MAX_RANGE_VALUES}")
            values = np.array([float(f"{v:.12g}") for v in start + step * np.arange(count)])   # 0.6, not 0.6000000000000001
        else:
            values = np.array([number(t) for t in text.split(",")])
    else:
        raise ValueError(f"{name} must be a range 'start:stop:step', a list or a number; got {text!r}")
    return values


def _check_range(spec, dotted, value, where):
    """A [map] key: its values (1-d array), or a float when it is one number."""
    try:
        values = parse_range(value, f"key '{dotted}'")
    except ValueError as exc:
        raise ConfigError(str(exc), **where) from None
    if spec.minimum is not None:
        bad = values <= spec.minimum if spec.strict else values < spec.minimum
        if np.any(bad):
            raise ConfigError(f"key '{dotted}' values must be {'>' if spec.strict else '>='} {spec.minimum:g}; got "
                              f"{_show(value)}", **where)
    if spec.maximum is not None and np.any(values >= spec.maximum):
        raise ConfigError(f"key '{dotted}' values must be < {spec.maximum:g}; got {_show(value)}", **where)
    return float(values[0]) if isinstance(value, (int, float)) else values


def map_grid(case):
    """The ``rotor_ss.flutter_map`` grid of a case's [map] table: its ranges as axes, the rest fixed at the case's values.

    Returns
    -------
    dict
        grid name -> 1-d array (an axis) or float (fixed), with at least the geometry and the elastic axis.
    """
    m, a = case.values["map"], case.values["aero"]
    grid = {}
    if a["model"] == "whitehead":
        grid.update(gap_chord=a["gap_chord"], stagger_deg=a["stagger_deg"])
    grid["elastic_axis"] = a["axis"]
    for key, name in MAP_AXES.items():
        value = m.get(key)
        if value is None:
            continue
        if name in ("gap_chord", "stagger_deg", "mach") and a["model"] != "whitehead":
            raise ConfigError(f"key 'map.{key}' needs a geometry: aero.model = '{a['model']}' has no {key}", key=f"map.{key}")
        if isinstance(value, np.ndarray) and value.size > 1:
            grid[name] = value
        else:
            grid[name] = float(np.atleast_1d(value)[0])
    return grid
