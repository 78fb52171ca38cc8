"""Mistuning at scale: Monte Carlo statistics, Whitehead's bound, batched analyses, a distributed path.

Real rotors are randomly mistuned: the blade frequencies gamma_j = omega_j /
omega_0 scatter about their mean (thesis (3-22)-(3-25)). This module runs
many mistuned copies of one rotor at once.

=====================  ==================================================================
module                 holds
=====================  ==================================================================
:mod:`.model`          :class:`MistuningModel`, :func:`coupled_blade_ring`
:mod:`.bounds`         :func:`whitehead_bound`, :func:`damping_regime`
:mod:`.forced`         :func:`batched_frequency_response`, :func:`forced_response_sweep`
:mod:`.flutter`        :func:`flutter_sweep`
:mod:`.montecarlo`     :func:`mistuning_samples`, :func:`monte_carlo_forced_response`,
                       :func:`monte_carlo_flutter`
:mod:`.worstcase`      :func:`worst_case_mistuning`
:mod:`.intentional`    :func:`intentional_mistuning`, :func:`mistuning_patterns` (issue 15)
``._kernels``          batched numerical kernels (private)
``._chunks``           chunked runs on an executor (private)
=====================  ==================================================================

* :class:`MistuningModel` - a tuned reference rotor, its aerodynamics (a
  :class:`~rotor_ss.TransientAero` fit, or none) and what varies from one
  member to the next (the blade frequencies, through inertia or stiffness).
  Only the structural matrices depend on the member, P^T [nu_j] P and so on
  in (3-29); the aerodynamic blocks of :class:`~rotor_ss.CascadeMatrices` are
  built once, and the state matrices (3-32)-(3-34) of hundreds of members
  are one array. It can also hold a blade ring coupled by springs (a shroud
  or disk) with the same damping in every mode, Whitehead's setting
  (:func:`coupled_blade_ring`).
* Batched kernels: eigenvalues of the whole stack in one
  ``numpy.linalg.eig`` call; engine-order forced response (4-6)-(4-14) from
  each member's eigendecomposition, reused at every frequency
  (:func:`batched_frequency_response`); flutter of every member by a batched
  scan and a vectorized bracketing refinement (:func:`flutter_sweep`).
* Monte Carlo of the flutter reduced velocity (:func:`monte_carlo_flutter`)
  and of the forced-response amplification, the largest blade peak over the
  tuned peak (:func:`monte_carlo_forced_response`), with statistics and a
  histogram (:class:`MonteCarloResult`).
* Whitehead's bound (1 + sqrt N) / 2 (Whitehead 1966) on that amplification,
  a worst-case search over bounded mistuning (:func:`worst_case_mistuning`)
  and the damping regime of a rotor (:func:`damping_regime`): the bound
  assumes the same damping in every nodal-diameter mode (structural damping,
  mechanical coupling); with aerodynamic damping, which differs between
  nodal diameters, mistuning that feeds a well-damped forced wave into a
  lightly damped one can exceed it (Martel and Sanchez-Alvarez, JSV 397, 2017).
* ``executor=``: the Monte Carlo and sweep functions split the members into
  chunks and run them on any ``concurrent.futures.Executor`` (a process
  pool, or ``dask.distributed``'s ``Client.get_executor()``). All random
  samples are drawn up front from one seeded generator, so the results do
  not depend on the executor or on the chunk size.

Frequencies are those of nondimensional time tau = omega_0 t (gamma =
omega / omega_0), as in :func:`~rotor_ss.cascade_ss`.
"""

from __future__ import annotations


from . import bounds, flutter, forced, model, montecarlo, worstcase
from .bounds import *  # noqa: F401,F403
from .flutter import *  # noqa: F401,F403
from .forced import *  # noqa: F401,F403
from .model import *  # noqa: F401,F403
from .montecarlo import *  # noqa: F401,F403
from .worstcase import *  # noqa: F401,F403
from . import intentional
from .intentional import *  # noqa: F401,F403

__all__ = (bounds.__all__[:1] + model.__all__ + montecarlo.__all__[:1] + bounds.__all__[1:] + forced.__all__
           + flutter.__all__ + montecarlo.__all__[1:] + worstcase.__all__ + intentional.__all__)
