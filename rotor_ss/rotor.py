"""Structural description of a blade row: per-blade inertia, frequency, damping; mistuning patterns.

Thesis Chapter 3. Each blade is a typical section with a torsional spring
(and, for bending-torsion blades, a bending spring) on a rigid disk:

    I_j alpha_j'' + 2 zeta_j omega_j I_j alpha_j' + omega_j^2 I_j alpha_j = m_j + m_j^D      (3-10)

made nondimensional with the reference frequency omega_0 (the mean blade
frequency, (3-23)), tau = omega_0 t and pi rho b^4 omega_0^2 (3-6), (3-11):

    nu_j alpha_j'' + 2 zeta_j gamma_j nu_j alpha_j' + nu_j gamma_j^2 alpha_j = m_j* + m_j^D*

with the inertia ratio nu_j = I_j / (pi rho b^4), the frequency ratio
gamma_j = omega_j / omega_0 and the structural damping ratio zeta_j (written
rho in Chapter 3 of the thesis, the same letter as the air density).

Bending-torsion blades (report 001, (58); thesis (2-28)-(2-33)) add the
plunge h_j of the elastic axis, positive UP, with alpha positive nose up.
With the centre of gravity x_alpha semichords AFT of the elastic axis its
displacement is h - x_alpha b alpha, so the kinetic energy
(m/2)(h' - x_alpha b alpha')^2 + (I_cg/2) alpha'^2 gives the inertial coupling
-S = -m x_alpha b:

    m h'' - S alpha'' + 2 zeta_h omega_h m h' + m omega_h^2 h = l + l^D
    -S h'' + I alpha'' + 2 zeta omega_alpha I alpha' + I omega_alpha^2 alpha = m + m^D

Divided by pi rho b^3 omega_0^2 (first, in h/b) and pi rho b^4 omega_0^2
(second): mass ratio mu = m / (pi rho b^2), static unbalance mu x_alpha,
inertia ratio nu = mu r_alpha^2 (radius of gyration r_alpha about the elastic
axis, semichords).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from ._frozen import freeze
from ._validate import check_axis, check_unit, check_work, choice, flag, integer, real_array
from ._validate import _show as _show_value
from ._validate import seed as check_seed

__all__ = [
    "Rotor",
    "one_blade_frequencies",
    "alternate_frequencies",
    "random_frequencies",
    "average_inertia",
]

_BLADE_FIELDS = ("inertia_ratio", "frequency_ratio", "damping_ratio", "mass_ratio", "static_unbalance",
                 "bending_frequency_ratio", "bending_damping_ratio")


#: Ranges of the per-blade data. Blade rows have inertia and mass ratios of about 1 (in water) to 1e5 and blade
#: frequencies near the reference omega_0 (the mean blade frequency, (3-23)); far outside these ranges the
#: products in (3-29) overflow or lose every digit, so such values are refused as mistakes.
RATIO_RANGE = (1e-12, 1e12)
FREQUENCY_RANGE = (1e-3, 1e3)
MAX_DAMPING_RATIO = 10.0
#: Largest |x_alpha| (c.g. offset in semichords); the positive definite mass matrix bounds it by r_alpha anyway.
MAX_UNBALANCE = 1e6

_ALLOWED = {
    "inertia_ratio": f"finite and within {RATIO_RANGE[0]:g}..{RATIO_RANGE[1]:g} (nu = I_alpha / (pi rho b^4))",
    "mass_ratio": f"finite and within {RATIO_RANGE[0]:g}..{RATIO_RANGE[1]:g} (mu = m / (pi rho b^2))",
    "frequency_ratio": (f"finite and within {FREQUENCY_RANGE[0]:g}..{FREQUENCY_RANGE[1]:g} (gamma = omega_alpha / "
                        "omega_0, near 1: omega_0 is the mean blade frequency, (3-23))"),
    "bending_frequency_ratio": (f"finite and within {FREQUENCY_RANGE[0]:g}..{FREQUENCY_RANGE[1]:g} "
                                "(omega_h / omega_alpha)"),
    "damping_ratio": f"finite and within 0..{MAX_DAMPING_RATIO:g} (structural damping ratio; 1 is critical)",
    "bending_damping_ratio": f"finite and within 0..{MAX_DAMPING_RATIO:g} (structural damping ratio; 1 is critical)",
    "static_unbalance": f"finite, |x_alpha| <= {MAX_UNBALANCE:g} (c.g. aft of the elastic axis, semichords)",
    "radius_of_gyration": "finite and > 0 (r_alpha about the elastic axis, semichords)",
}
_BOUNDS = {
    "inertia_ratio": dict(minimum=RATIO_RANGE[0], maximum=RATIO_RANGE[1]),
    "mass_ratio": dict(minimum=RATIO_RANGE[0], maximum=RATIO_RANGE[1]),
    "frequency_ratio": dict(minimum=FREQUENCY_RANGE[0], maximum=FREQUENCY_RANGE[1]),
    "bending_frequency_ratio": dict(minimum=FREQUENCY_RANGE[0], maximum=FREQUENCY_RANGE[1]),
    "damping_ratio": dict(minimum=0.0, maximum=MAX_DAMPING_RATIO),
    "bending_damping_ratio": dict(minimum=0.0, maximum=MAX_DAMPING_RATIO),
    "static_unbalance": dict(minimum=-MAX_UNBALANCE, maximum=MAX_UNBALANCE),
    "radius_of_gyration": dict(minimum=0.0, strict=True),
}


def _per_blade(name, value, n, **bounds):
    """One value per blade (a scalar broadcasts), checked against the range of the field ``name``."""
    key = name.split("[")[0]
    bounds = {**_BOUNDS.get(key, {}), "allowed": _ALLOWED.get(key), **bounds}
    arr = real_array(name, value, ndim=(0, 1), **bounds)
    if arr.ndim == 0:
        return np.full(n, float(arr))
    if arr.shape != (n,):
        raise ValueError(f"{name} must be a scalar or have one value per blade, shape ({n},); got shape {arr.shape}")
    return arr.copy()


@dataclass(frozen=True, eq=False)
class Rotor:
    """Per-blade structural data of an N-bladed row on a rigid disk (thesis (3-6), (3-10), (3-22)-(3-25)).

    Parameters
    ----------
    n_blades : int
        Number of blades N >= 1 (N = 1 with an isolated-airfoil fit is the
        typical section of thesis Section 3.1).
    inertia_ratio : float or array_like (N,)
        nu_j = I_alpha_j / (pi rho b^4), about the elastic axis, > 0.
    frequency_ratio : float or array_like (N,)
        gamma_j = omega_alpha_j / omega_0, > 0 (torsion).
    damping_ratio : float or array_like (N,)
        Structural torsional damping ratio zeta_j >= 0 (the thesis's rho_j).
    mass_ratio : float or array_like (N,), optional
        mu_j = m_j / (pi rho b^2); giving it makes the blades bending-torsion
        blades (two degrees of freedom, h_j / b and alpha_j). Then
        ``inertia_ratio`` is mu r_alpha^2 (see :meth:`bending_torsion`).
    static_unbalance : float or array_like (N,)
        x_alpha_j, distance of the centre of gravity AFT of the elastic axis in
        semichords (bending-torsion blades only).
    bending_frequency_ratio : float or array_like (N,), optional
        omega_h / omega_alpha of each blade (required with ``mass_ratio``).
        The bending frequency relative to omega_0 is
        ``bending_frequency_ratio * frequency_ratio``, so a blade mistuned
        through its mass keeps its bending-to-torsion ratio.
    bending_damping_ratio : float or array_like (N,)
        Structural bending damping ratio zeta_h >= 0.
    elastic_axis : float, optional
        eta, the elastic axis as a fraction of chord aft of the leading edge
        (0.5 = midchord, a = 2 eta - 1 semichords aft of midchord): the axis
        the blade pitches about and its moments are taken about. It has one
        owner, the rotor: transient fits and tables are moved to it exactly
        (formulas after thesis (2-33), ``TransientAero.transfer_axis``), and the
        analyses that evaluate a model computing any axis (Whitehead,
        Theodorsen) use it. None (the default) means "the axis the coefficient
        set is given about" (a fit's or table's ``.axis``); an analysis that
        needs an axis no coefficient set gives then asks for it.

    Scalars broadcast to all blades. The reference frequency omega_0 is by
    definition the mean blade frequency (3-23); the mistuning helpers keep
    mean(gamma) = 1.

    Examples
    --------
    >>> tuned = Rotor(9, 86.2)
    >>> one = Rotor.one_blade_mistuned(9, 86.2, ratio=1.05)       # (3-23), (3-24)
    >>> alt = Rotor.alternate_mistuned(9, 86.2, ratio=1.05)       # (3-25)
    """

    n_blades: int
    inertia_ratio: np.ndarray
    frequency_ratio: np.ndarray = 1.0
    damping_ratio: np.ndarray = 0.0
    mass_ratio: np.ndarray | None = None
    static_unbalance: np.ndarray = 0.0
    bending_frequency_ratio: np.ndarray | None = None
    bending_damping_ratio: np.ndarray = 0.0
    elastic_axis: float | None = None

    def __post_init__(self):
        self._check_fields()
        freeze(self)                          # the arrays of a frozen rotor are read-only

    def _check_fields(self):
        n = _n_blades(self.n_blades)
        object.__setattr__(self, "n_blades", n)
        put = lambda name, arr: object.__setattr__(self, name, arr)  # noqa: E731
        put("elastic_axis", None if self.elastic_axis is None else check_axis(self.elastic_axis))
        put("inertia_ratio", _per_blade("inertia_ratio", self.inertia_ratio, n))
        put("frequency_ratio", _per_blade("frequency_ratio", self.frequency_ratio, n))
        put("damping_ratio", _per_blade("damping_ratio", self.damping_ratio, n))
        if self.mass_ratio is None:
            if self.bending_frequency_ratio is not None:
                raise ValueError("bending_frequency_ratio given without mass_ratio: bending-torsion blades need "
                                 "the mass ratio mu = m / (pi rho b^2)")
            put("static_unbalance", _per_blade("static_unbalance", self.static_unbalance, n))
            if np.any(self.static_unbalance != 0):
                raise ValueError("static_unbalance given without mass_ratio: a torsion-only rotor has no "
                                 "bending degree of freedom")
            put("bending_damping_ratio", _per_blade("bending_damping_ratio", self.bending_damping_ratio, n))
            if np.any(self.bending_damping_ratio != 0):
                raise ValueError("bending_damping_ratio given without mass_ratio: a torsion-only rotor has no "
                                 "bending degree of freedom")
            return
        put("mass_ratio", _per_blade("mass_ratio", self.mass_ratio, n))
        put("static_unbalance", _per_blade("static_unbalance", self.static_unbalance, n))
        if self.bending_frequency_ratio is None:
            raise ValueError("bending-torsion blades (mass_ratio given) need bending_frequency_ratio "
                             "omega_h / omega_alpha")
        put("bending_frequency_ratio", _per_blade("bending_frequency_ratio", self.bending_frequency_ratio, n))
        put("bending_damping_ratio", _per_blade("bending_damping_ratio", self.bending_damping_ratio, n))
        r2 = self.inertia_ratio / self.mass_ratio
        bad = r2 <= self.static_unbalance**2
        if np.any(bad):
            raise ValueError("the blade mass matrix must be positive definite: radius of gyration squared "
                             f"nu / mu = {r2[bad]!r} must exceed x_alpha^2 = {self.static_unbalance[bad]**2!r}")

    # ----------------------------------------------------------- construction
    @classmethod
    def bending_torsion(cls, n_blades, mass_ratio, radius_of_gyration, bending_frequency_ratio,
                        static_unbalance=0.0, frequency_ratio=1.0, damping_ratio=0.0,
                        bending_damping_ratio=0.0, elastic_axis=None):
        """Bending-torsion blades from mu, r_alpha, omega_h / omega_alpha and x_alpha (report 001, (57), (58)).

        nu = mu r_alpha^2; r_alpha is the radius of gyration about the elastic
        axis in semichords, x_alpha the c.g. distance aft of it.
        """
        n = _n_blades(n_blades)
        mu = _per_blade("mass_ratio", mass_ratio, n)
        r = _per_blade("radius_of_gyration", radius_of_gyration, n)
        return cls(n, mu * r**2, frequency_ratio, damping_ratio, mass_ratio=mu,
                   static_unbalance=static_unbalance, bending_frequency_ratio=bending_frequency_ratio,
                   bending_damping_ratio=bending_damping_ratio, elastic_axis=elastic_axis)

    @classmethod
    def one_blade_mistuned(cls, n_blades, inertia_ratio, ratio=1.05, blade=0, through="inertia", **kwargs):
        """One blade with its frequency ``ratio`` times the others', mean frequency 1 (thesis (3-23), (3-24)).

        ``inertia_ratio`` is the reference (tuned) nu_0; with
        ``through="inertia"`` (constant stiffness) nu_j = nu_0 / gamma_j^2,
        with ``through="stiffness"`` nu_j = nu_0. Other keywords go to
        :class:`Rotor` (damping, bending-torsion data).
        """
        n = _n_blades(n_blades)
        return cls(n, inertia_ratio, **kwargs).mistune(one_blade_frequencies(n, ratio, blade), through)

    @classmethod
    def alternate_mistuned(cls, n_blades, inertia_ratio, ratio=1.05, through="inertia", **kwargs):
        """Alternate high/low blades, high/low = ``ratio``, mean frequency 1 (thesis (3-25))."""
        n = _n_blades(n_blades)
        return cls(n, inertia_ratio, **kwargs).mistune(alternate_frequencies(n, ratio), through)

    @classmethod
    def random_mistuned(cls, n_blades, inertia_ratio, std, seed=None, distribution="normal",
                        keep_mean=True, through="inertia", **kwargs):
        """Randomly mistuned blade frequencies (see :func:`random_frequencies`)."""
        n = _n_blades(n_blades)
        freq = random_frequencies(n, std, seed=seed, distribution=distribution, keep_mean=keep_mean)
        return cls(n, inertia_ratio, **kwargs).mistune(freq, through)

    def mistune(self, frequency_ratio, through="inertia"):
        """This rotor with new blade frequencies gamma_j (thesis (3-22)-(3-24)).

        Parameters
        ----------
        frequency_ratio : array_like (N,) or float
            New omega_j / omega_0.
        through : {"inertia", "stiffness"}
            "inertia": the springs stay, the inertias change,
            I_j / I_old = (omega_old / omega_j)^2 (3-24), so nu_j (and, for
            bending-torsion blades, mu_j with r_alpha and x_alpha kept) change;
            "stiffness": the inertias stay and the springs change.
        """
        choice("through", through, ("inertia", "stiffness"))
        gamma = _per_blade("frequency_ratio", frequency_ratio, self.n_blades)
        changes = {"frequency_ratio": gamma}
        if through == "inertia":
            scale = (self.frequency_ratio / gamma) ** 2
            changes["inertia_ratio"] = self.inertia_ratio * scale
            if self.mass_ratio is not None:
                changes["mass_ratio"] = self.mass_ratio * scale
            lo, hi = RATIO_RANGE
            for name in ("inertia_ratio", "mass_ratio"):
                if name in changes and np.any((changes[name] < lo) | (changes[name] > hi)):
                    raise ValueError(f"frequency_ratio = {_show_value(frequency_ratio)} changes the inertias by "
                                     f"(gamma_old / gamma)^2 (3-24) to {name} outside {lo:g}..{hi:g}; give "
                                     "frequencies near the reference 1 (or through='stiffness')")
        return dataclasses.replace(self, **changes)

    def cyclic_shift(self, shift=1):
        """The same rotor with blade j relabelled j + shift (mod N)."""
        shift = integer("shift", shift, minimum=-self.n_blades, maximum=self.n_blades)
        changes = {name: np.roll(getattr(self, name), shift) for name in _BLADE_FIELDS
                   if getattr(self, name) is not None}
        return dataclasses.replace(self, **changes)

    def replace(self, **changes):
        """A copy with some fields replaced."""
        return dataclasses.replace(self, **changes)

    # ------------------------------------------------------------- properties
    @property
    def n_dof(self):
        """Degrees of freedom per blade: 1 (torsion) or 2 (bending and torsion)."""
        return 1 if self.mass_ratio is None else 2

    @property
    def dof_names(self):
        """('alpha',) or ('h', 'alpha')."""
        return ("alpha",) if self.mass_ratio is None else ("h", "alpha")

    @property
    def radius_of_gyration(self):
        """r_alpha = sqrt(nu / mu) (bending-torsion blades), else None."""
        return None if self.mass_ratio is None else np.sqrt(self.inertia_ratio / self.mass_ratio)

    @property
    def bending_frequency(self):
        """omega_h / omega_0 = (omega_h / omega_alpha) gamma (bending-torsion blades), else None."""
        if self.mass_ratio is None:
            return None
        return self.bending_frequency_ratio * self.frequency_ratio

    @property
    def is_tuned(self):
        """True when all blades are identical."""
        return all(np.ptp(getattr(self, name)) == 0 for name in _BLADE_FIELDS if getattr(self, name) is not None)

    @property
    def mean_frequency(self):
        """mean(gamma_j); 1 when omega_0 is the mean blade frequency (3-23)."""
        return float(np.mean(self.frequency_ratio))

    # ------------------------------------------------ second-order matrices
    def structural_matrices(self):
        """Per-blade nondimensional mass, damping and stiffness blocks, each (N, d, d).

        Torsion: [nu], [2 zeta gamma nu], [nu gamma^2] (thesis (3-11), (3-29)).
        Bending-torsion, blade vector (h/b, alpha):
        mass [[mu, -mu x_alpha], [-mu x_alpha, nu]],
        damping diag(2 zeta_h gamma_h mu, 2 zeta gamma nu),
        stiffness diag(mu gamma_h^2, nu gamma^2), gamma_h = omega_h / omega_0.
        """
        nu, g, z = self.inertia_ratio, self.frequency_ratio, self.damping_ratio
        if self.mass_ratio is None:
            return (nu[:, None, None].copy(), (2 * z * g * nu)[:, None, None], (nu * g**2)[:, None, None])
        mu, x = self.mass_ratio, self.static_unbalance
        gh, zh = self.bending_frequency, self.bending_damping_ratio
        n = self.n_blades
        M = np.zeros((n, 2, 2))
        C = np.zeros((n, 2, 2))
        K = np.zeros((n, 2, 2))
        M[:, 0, 0], M[:, 0, 1], M[:, 1, 0], M[:, 1, 1] = mu, -mu * x, -mu * x, nu
        C[:, 0, 0], C[:, 1, 1] = 2 * zh * gh * mu, 2 * z * g * nu
        K[:, 0, 0], K[:, 1, 1] = mu * gh**2, nu * g**2
        return M, C, K

    def __repr__(self):
        def show(a):
            return f"{a[0]:g}" if np.ptp(a) == 0 else np.array2string(a, precision=4)
        text = (f"Rotor(n_blades={self.n_blades}, inertia_ratio={show(self.inertia_ratio)}, "
                f"frequency_ratio={show(self.frequency_ratio)}, damping_ratio={show(self.damping_ratio)}")
        if self.mass_ratio is not None:
            text += (f", mass_ratio={show(self.mass_ratio)}, static_unbalance={show(self.static_unbalance)}, "
                     f"bending_frequency_ratio={show(self.bending_frequency_ratio)}")
        if self.elastic_axis is not None:
            text += f", elastic_axis={self.elastic_axis:g}"
        return text + ")"


# ------------------------------------------------------------------ patterns
def _n_blades(n_blades):
    """N >= 1; a rotor's per-blade arrays must fit in memory (the analyses estimate their own work)."""
    n = integer("n_blades", n_blades, minimum=1)
    check_work(f"a rotor of {n} blades", memory=8.0 * len(_BLADE_FIELDS) * n,
               advice="no blade row has that many blades")
    return n




def _ratio(ratio):
    r = float(real_array("ratio", ratio, minimum=FREQUENCY_RANGE[0], maximum=FREQUENCY_RANGE[1], ndim=0,
                         allowed=f"finite and within {FREQUENCY_RANGE[0]:g}..{FREQUENCY_RANGE[1]:g} (frequency of "
                                 "the high blade(s) over the low, 1.05 for 5 % mistuning)"))
    check_unit("ratio", r, "fraction", level=abs(r - 1.0))
    return r


def one_blade_frequencies(n_blades, ratio=1.05, blade=0):
    """Frequencies with one blade ``ratio`` times higher than the rest, mean 1 (thesis (3-23), (3-24)).

    omega_high = ratio N / (N - 1 + ratio), omega_low = N / (N - 1 + ratio)
    (for ratio 1.05: 1.05 N / (N + .05) and N / (N + .05); 1.044 and 0.994 for N = 9).
    """
    n = _n_blades(n_blades)
    ratio = _ratio(ratio)
    blade = integer("blade", blade, minimum=0, maximum=n - 1)
    low = n / (n - 1 + ratio)
    out = np.full(n, low)
    out[blade] = ratio * low
    return out


def alternate_frequencies(n_blades, ratio=1.05):
    """Alternate high (even j) and low (odd j) blades, high/low = ``ratio``, mean 1 (thesis (3-25)).

    For odd N there are (N + 1)/2 high blades: omega_high = 2 ratio N / ((N + 1) ratio + N - 1),
    for ratio 1.05 that is 2.1 N / (2.05 N + .05) (1.022 for N = 9) and
    omega_low = 2 N / (2.05 N + .05) (0.973).
    """
    n = _n_blades(n_blades)
    ratio = _ratio(ratio)
    high = np.arange(n) % 2 == 0
    low = n / (ratio * high.sum() + (~high).sum())
    return np.where(high, ratio * low, low)


def random_frequencies(n_blades, std, seed=None, distribution="normal", keep_mean=True):
    """Random blade frequencies 1 + delta_j (seeded).

    Parameters
    ----------
    std : float
        Standard deviation of the deviations delta_j (for "uniform", the
        half-width is sqrt(3) std).
    seed : int or numpy.random.Generator, optional
    distribution : {"normal", "uniform"}
    keep_mean : bool
        Rescale so that the mean frequency is exactly 1 (omega_0 stays the
        mean blade frequency, (3-23)).
    """
    n = _n_blades(n_blades)
    std = check_std(std)
    choice("distribution", distribution, ("normal", "uniform"))
    keep_mean = flag("keep_mean", keep_mean)
    rng = np.random.default_rng(check_seed(seed))
    if distribution == "normal":
        delta = rng.normal(0.0, std, n)
    else:
        delta = rng.uniform(-np.sqrt(3) * std, np.sqrt(3) * std, n)
    freq = 1.0 + delta
    if np.any(freq <= FREQUENCY_RANGE[0]):
        raise ValueError(f"std = {std:g} gives non-positive blade frequencies; use a smaller std (a fraction of "
                         "the mean frequency: 0.05 for 5 %)")
    return freq / freq.mean() if keep_mean else freq


def check_std(std, name="std"):
    """A mistuning level: the standard deviation of the blade frequencies over their mean, 0 <= std <= 1
    (a UnitWarning above 0.5, which looks like percent)."""
    value = float(real_array(name, std, minimum=0.0, maximum=1.0, ndim=0,
                             allowed="finite and within 0..1 (a fraction of the mean frequency: 0.05 for 5 %)"))
    check_unit(name, value, "fraction")
    return value


def average_inertia(frequency_ratio):
    """I_ave / I_0 of a rotor mistuned through its inertias at constant stiffness (thesis (3-24)).

    I_j / I_0 = (omega_0 / omega_j)^2, so I_ave / I_0 = mean(gamma_j^-2).
    """
    gamma = real_array("frequency_ratio", frequency_ratio, ndim=1, **_BOUNDS["frequency_ratio"],
                       allowed=_ALLOWED["frequency_ratio"])
    if gamma.size == 0:
        raise ValueError("frequency_ratio must hold at least one blade frequency")
    return float(np.mean(gamma**-2.0))
