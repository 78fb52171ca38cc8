"""Traveling-wave flutter analyses of report 001 (Dugundji): rigid disk (Part A) and flexible disks (Part B).

Report 001 (*Flutter analysis of a tuned rotor with rigid and flexible
disks*, shared/seeds/001_*) reviews the classical traveling-wave analyses
beside the standing-wave ones the rest of the toolkit is built on:

- the single-degree-of-freedom traveling-wave criterion, eq. (4), (4a)-(4e):
  :func:`single_dof_criterion`;
- aerodynamic damping against reduced velocity V / (omega b) for every
  interblade phase angle, pure bending eq. (49) and pure torsion eq. (57)
  (Figures 5 and 7): :func:`damping_sweep`;
- the flutter point of every traveling wave, both parts of the determinant
  solved exactly (one dof, eqs. (4), (46)-(57), or bending and torsion,
  (58)-(62)): :func:`traveling_wave_flutter`, a :class:`FlutterPoints` whose
  ``.critical`` is the rotor's :class:`~rotor_ss.FlutterResult`;
- the standing-wave form of one nodal diameter, eqs. (17), (26)-(30), its
  flutter check (31)-(36), split modes (37)-(38) and forced disturbances
  (39)-(41): :func:`standing_wave_coefficients`, :func:`standing_wave_roots`,
  :func:`standing_wave_flutter`, :func:`standing_wave_forced_response`;
- the effect of static unbalance on bending-torsion flutter (Figure 8):
  :func:`bending_torsion_determinant`, :func:`static_unbalance_sweep`.

Part B, flexible disks (Sections 9-11): structural coupling angle, disk-mode
damping and one- and two-mode flutter (:mod:`.flexible_disk`).

==========================  ===============================================================
module                      report 001
==========================  ===============================================================
:mod:`.criterion`           Section 2, eq. (4): the single-degree-of-freedom criterion
:mod:`.damping`             Sections 6, 7: aerodynamic damping sweeps (Figures 5, 7)
:mod:`.flutter`             eqs. (4), (46)-(62): per-wave flutter points, static unbalance (Figure 8)
:mod:`.points`              the result of every per-wave analysis, :class:`FlutterPoints`
:mod:`.standing_wave`       Sections 4, 5: standing-wave form of one nodal diameter
:mod:`.flexible_disk`       Sections 9-11: flexible disks
==========================  ===============================================================

Notation. Dugundji's coefficients l_h, l_alpha, m_h, m_alpha (eq. (61)-(62))
are (2 / k^2) times the toolkit's [[A_A, A_B], [A_C, A_D]] about the elastic
axis (thesis (2-26)); h = w / b is positive up, alpha nose up, lift up, moment
nose up, and blade j moves as exp(i(omega t + j beta)). Report 001 Tables 2
and 4 (Theodorsen: l_h = 1 - 2 i C / k, m_alpha = 1/8 + i (C - 1) / (2 k) +
C / k^2 at midchord) follow from :class:`rotor_ss.IsolatedAirfoil` in this
way. The structure comes from a tuned :class:`rotor_ss.Rotor` (its elastic axis
included), so every flutter speed is u_bar = V / (b omega_0) and every frequency
omega / omega_0, as the StateSpace analyses'; the damping sweeps' abscissa is
report 001's reduced velocity V / (omega b) = 1 / k. Nothing here imports
matplotlib (``plot`` methods hand over to :mod:`rotor_ss.plot`).
"""

from . import criterion, damping, flexible_disk, flutter, points, standing_wave
from .criterion import *  # noqa: F401,F403
from .damping import *  # noqa: F401,F403
from .flexible_disk import *  # noqa: F401,F403
from .flutter import *  # noqa: F401,F403
from .points import *  # noqa: F401,F403
from .standing_wave import *  # noqa: F401,F403

__all__ = (points.__all__ + criterion.__all__ + damping.__all__ + flutter.__all__ + standing_wave.__all__
           + flexible_disk.__all__)
