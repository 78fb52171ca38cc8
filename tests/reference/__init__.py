"""An independent reference solver for the flat-plate cascade and the isolated airfoil (tests only).

It is the oracle against which the tests compare the production aerodynamics of ``rotor_ss``
(``WhiteheadCascade``, ``SubsonicCascade``, ``IsolatedAirfoil``), so it shares nothing with them but
the conventions of ``shared/DESIGN.md``: it imports numpy and scipy only, never ``rotor_ss``.

Formulation (derived in the module docstrings, equations (R1)..(R20)):

* :mod:`.possio` -- the own blade's kernel: upwash per unit concentrated lift of the isolated blade,
  from the pressure dipole of the convected wave equation (Lorentz transform to the Helmholtz
  equation) integrated upstream along the chord line; singular parts in closed form, the rest by
  Chebyshev panels, a Taylor product rule for the logarithm and a contour rotation for the tail.
* :mod:`.ewald` -- the neighbours: the quasi-periodic Helmholtz Green's function of the row in the
  Lorentz frame by Ewald's method (Linton 1998), its second normal derivative on the chord line,
  and its acoustic-mode form far upstream (used only there, where it converges exponentially).
* :mod:`.lattice` -- the discretization: the classical doublet-lattice rule (point lifts at the
  1/4 points of N equal panels, upwash collocated at the 3/4 points) and generalized Richardson
  extrapolation in N with the measured error expansion h, h^2, h^3 ln h, h^3, h^4 ln h, h^4.
* :mod:`.cascade` -- the public entry points :class:`CascadeReference` and
  :class:`IsolatedReference`.

Production (rotor_ss.aero) uses a Glauert pressure series with collocation and a kernel from
acoustic-mode sums with the large-|m| asymptotics summed in closed form (compressible) or the
closed-form row kernel with wake integrals (incompressible); none of that is used here.
"""

from .cascade import CascadeReference, IsolatedReference, ReferenceResult

__all__ = ["CascadeReference", "IsolatedReference", "ReferenceResult"]
