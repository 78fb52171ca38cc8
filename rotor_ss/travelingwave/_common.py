"""Pieces shared by the traveling-wave analyses of report 001 (private to ``rotor_ss.travelingwave``).

Dugundji's coefficients l_h, l_alpha, m_h, m_alpha (report 001, eqs. (61)-(62)) are (2 / k^2) times the
toolkit's [[A_A, A_B], [A_C, A_D]] about the elastic axis (thesis (2-26)). The blade structure comes from a
:class:`rotor_ss.Rotor` (blade 0 stands for all: the traveling-wave analyses are of tuned rotors), in its
nondimensional form (thesis (3-11); report 001 (58) divided by pi rho b^4 l omega_0^2), so that every
result is in the toolkit's vocabulary: u_bar = V / (b omega_0), frequency = omega / omega_0.
"""

from __future__ import annotations

import numpy as np

from .._validate import check_rotor, choice

#: report 001's names of the blade degrees of freedom and the toolkit's
DOF_NAMES = {"bending": "h", "torsion": "alpha"}


def tuned_rotor(rotor, what):
    """A tuned :class:`Rotor` (its blade 0 stands for every blade of a traveling wave)."""
    check_rotor(rotor)
    if not rotor.is_tuned:
        raise ValueError(f"{what} is a traveling-wave analysis of a tuned rotor (a mistuned rotor couples the "
                         "waves): use frequency_domain_flutter or find_flutter for a mistuned one")
    return rotor


def blade_dofs(rotor, dofs):
    """Indices, into the rotor's degrees of freedom, of the ones a wave analysis keeps.

    ``dofs`` None keeps all ('alpha', or 'h' and 'alpha'); otherwise a name or a sequence of names from
    the rotor's ``dof_names``, or report 001's "torsion" / "bending".
    """
    if dofs is None:
        return list(range(rotor.n_dof))
    names = [dofs] if isinstance(dofs, str) else list(dofs)
    names = [DOF_NAMES.get(n, n) for n in names]
    for n in names:
        choice("dofs", n, rotor.dof_names)
    if len(set(names)) != len(names) or not names:
        raise ValueError(f"dofs must name distinct degrees of freedom of the rotor {rotor.dof_names}; got {dofs!r}")
    return sorted(rotor.dof_names.index(n) for n in names)


def blade_structure(rotor, keep):
    """Mass, damping and stiffness of blade 0 (thesis (3-11), report 001 (58)) in the kept dofs, each (d, d)."""
    return tuple(X[0][np.ix_(keep, keep)] for X in rotor.structural_matrices())


def selection(rotor, keep):
    """The matrix (n_dof, d) putting the kept dofs' amplitudes into the rotor's (h, alpha) (zeros elsewhere)."""
    W = np.zeros((rotor.n_dof, len(keep)))
    W[keep, np.arange(len(keep))] = 1.0
    return W


def aero_entries(rotor, keep):
    """Rows and columns of the aerodynamic matrix [[A_A, A_B], [A_C, A_D]] of the kept dofs (h: 0, alpha: 1)."""
    return [0 if rotor.dof_names[i] == "h" else 1 for i in keep]
