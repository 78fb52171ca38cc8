"""Report 001, Sections 6 and 7: aerodynamic damping of pure bending, eq. (49), and pure torsion, eq. (57)
(Figures 5 and 7)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._frozen import ReadOnly
from .._validate import aero_model, axis_of, check_coefficient_points, choice, interblade_phases, nonnegative_scalar, real_array
from ..flutter import aerodynamic_damping
from ..multiblade import traveling_wave_angles
from ._common import tuned_rotor

__all__ = ["DampingSweep", "damping_sweep"]


@dataclass(frozen=True, eq=False)
class DampingSweep(ReadOnly):
    """Aerodynamic damping against reduced velocity for every interblade phase angle.

    Report 001, Figures 5 (pure bending, eq. (49)) and 7 (pure torsion,
    eq. (57)).

    Attributes
    ----------
    reduced_velocity : ndarray, shape (n_v,)
        V / (omega b) = 1 / k.
    k : ndarray, shape (n_v,)
    beta : ndarray, shape (n_beta,)
        Interblade phase angles (radians).
    coefficient : ndarray of complex, shape (n_beta, n_v)
        Dugundji's l_h (bending) or m_alpha about ``axis`` (torsion), eqs. (44), (52).
    zeta : ndarray, shape (n_beta, n_v)
        zeta_A = -l_hI / (2 mu) or -m_alphaI / (2 mu r_alpha^2).
    dof : str
    ratio : float
        mu (bending) or mu r_alpha^2 (torsion); a rotor with ratio 1 gives mu zeta_A.
    axis : float
        Elastic axis eta (fraction of chord aft of the leading edge).
    aero : str
        Description of the aerodynamic model.
    n_blades : int or None
    """

    reduced_velocity: np.ndarray
    k: np.ndarray
    beta: np.ndarray
    coefficient: np.ndarray
    zeta: np.ndarray
    dof: str
    ratio: float
    axis: float
    aero: str
    n_blades: int | None = None

    def onset(self, structural_damping=0.0):
        """Lowest reduced velocity V / (omega b) with zeta_S + zeta_A < 0, per phase angle (eq. (48)).

        Linear interpolation between the sweep's points; NaN where the phase
        angle stays stable over the sweep; the sweep's lowest reduced velocity
        where it is unstable already there.

        Parameters
        ----------
        structural_damping : float
            zeta_S >= 0 (same normalization as ``zeta``).

        Returns
        -------
        ndarray, shape (n_beta,)
        """
        zs = nonnegative_scalar("structural_damping", structural_damping)
        order = np.argsort(self.reduced_velocity)
        v = self.reduced_velocity[order]
        total = zs + self.zeta[:, order]
        bad = total < 0
        j = np.argmax(bad, axis=1)                       # first unstable point per phase angle
        jm = np.maximum(j - 1, 0)
        rows = np.arange(self.beta.size)
        z0, z1 = total[rows, jm], total[rows, j]
        with np.errstate(divide="ignore", invalid="ignore"):
            between = v[jm] + (v[j] - v[jm]) * z0 / (z0 - z1)
        out = np.where(j == 0, v[0], between)
        return np.where(bad.any(axis=1), out, np.nan)

    @property
    def stable(self):
        """True where zeta_A > 0 at every point of the sweep, per phase angle."""
        return np.all(self.zeta > 0, axis=1)

    def plot(self, ax=None, beta=None, title=None):
        """zeta_A against V / (omega b), one line per phase angle (report 001, Figures 5 and 7):
        :func:`rotor_ss.plot.damping_sweep_plot` (``beta`` in radians: a subset of the angles)."""
        from ..plot import damping_sweep_plot
        beta_deg = None if beta is None else np.rad2deg(np.atleast_1d(real_array("beta", beta)))
        return damping_sweep_plot({self.aero: self}, ax=ax, title=title, beta_deg=beta_deg)


def damping_sweep(rotor, aero, reduced_velocity, beta=None, *, dof="torsion"):
    """Aerodynamic damping zeta_A against V / (omega b) for every interblade phase angle.

    Pure bending (report 001, Section 6, eq. (49)): zeta_A = -l_hI / (2 mu),
    l_h = 2 i C_Fq / k (44). Pure torsion (Section 7, eq. (57)):
    zeta_A = -m_alphaI / (2 mu r_alpha^2), m_alpha of eq. (52) about the elastic
    axis. Flutter needs zeta_S + zeta_A < 0 (48); both use omega ~ omega_n
    (text after (47)). This is Figures 5 and 7 of report 001; with
    :class:`rotor_ss.IsolatedAirfoil` the coefficients are those of Tables 2
    and 4. zeta_A is :func:`rotor_ss.aerodynamic_damping` of the rotor's blade
    (one ``coefficients`` call for the whole (beta, k) grid).

    Parameters
    ----------
    rotor : Rotor
        The tuned blade row: its inertia ratio nu = mu r_alpha^2 (torsion) or mass ratio mu (bending,
        a bending-torsion rotor), its elastic axis (required for a model that computes any axis) and N.
    aero : AeroModel
        WhiteheadCascade, IsolatedAirfoil, TabulatedAero, ...
    reduced_velocity : array_like
        V / (omega b) = 1 / k, each > 0 (1-d). (Not u_bar = V / (b omega_0): the abscissa of report 001's
        Figures 5 and 7; near omega ~ omega_n the two are the same number.)
    beta : array_like, optional
        Interblade phase angles (radians); default the rotor's 2 pi r / N, r = 0..N-1.
    dof : {"torsion", "bending"}

    Returns
    -------
    DampingSweep
    """
    rotor = tuned_rotor(rotor, "damping_sweep")
    aero = aero_model(aero)
    choice("dof", dof, ("torsion", "bending"))
    axis = axis_of(rotor, aero)
    v = real_array("reduced_velocity", reduced_velocity, minimum=0.0, strict=True, ndim=(0, 1),
                   allowed="finite reduced velocities V / (omega b) > 0")
    v = np.atleast_1d(v)
    beta = traveling_wave_angles(rotor.n_blades) if beta is None else interblade_phases(beta)
    if dof == "bending":
        if rotor.mass_ratio is None:
            raise ValueError("damping_sweep(dof='bending') needs bending-torsion blades: a Rotor with mass_ratio "
                             "mu = m / (pi rho b^2 l), eq. (49)")
        ratio, kw = float(rotor.mass_ratio[0]), {"mass_ratio": float(rotor.mass_ratio[0])}
    else:
        ratio, kw = float(rotor.inertia_ratio[0]), {"inertia_ratio": float(rotor.inertia_ratio[0])}
    k = 1.0 / v
    check_coefficient_points("damping_sweep", k.size, beta.size)
    kb, bb = np.broadcast_arrays(k[None, :], beta[:, None])
    zeta, A = aerodynamic_damping(aero, kb, bb, dof=dof, axis=axis, full_output=True, **kw)    # eq. (49), (57)
    return DampingSweep(reduced_velocity=v, k=k, beta=beta, coefficient=2.0 * A / kb**2, zeta=zeta, dof=dof,
                        ratio=ratio, axis=axis, aero=repr(aero), n_blades=rotor.n_blades)
