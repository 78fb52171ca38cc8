"""The aerodynamic-model interface shared by Theodorsen, Whitehead and tabulated data.

Every model returns the complex 2x2 matrix of traveling-wave coefficients
[[A_A, A_B], [A_C, A_D]] of thesis (2-26)/(2-46):

    l   = 2 pi rho U^2 b (A_A h/b + A_B alpha)
    m/b = 2 pi rho U^2 b (A_C h/b + A_D alpha)

for blade motion h_j/b, alpha_j proportional to exp(i(omega t + j beta)),
h positive up, alpha positive nose up, moments about the axis eta (fraction of
chord aft of the leading edge).

A model that also answers a gust (:class:`GustModel`) returns from
``gust_coefficients(k, beta, axis)`` the pair [G_L, G_M] of a transverse gust
convected with the flow, upwash w0 exp(i(omega t - k x / b) + i j beta) on
blade j with x from midchord:

    l   = 2 pi rho U b w0 G_L
    m/b = 2 pi rho U b w0 G_M

lift up, moment nose up about eta (G_M moves as G_M + 2 eta G_L,
:func:`transfer_gust_axis`); the isolated airfoil's G_L is Sears' function.
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

import numpy as np

from .._validate import real_array
from .notation import standing_wave_parts

__all__ = ["AeroModel", "GustModel", "has_gust_coefficients", "require_gust_model", "transfer_gust_axis",
           "prepare_arguments", "check_axis", "standing_wave"]


@runtime_checkable
class AeroModel(Protocol):
    """Anything with a ``coefficients(k, beta, axis)`` method.

    ``coefficients`` broadcasts ``k`` and ``beta`` (radians) and returns a
    complex array of shape ``broadcast(k, beta).shape + (2, 2)``.
    """

    def coefficients(self, k, beta=0.0, axis=0.0):  # pragma: no cover - protocol
        ...


@runtime_checkable
class GustModel(Protocol):
    """An aerodynamic model that also has ``gust_coefficients(k, beta, axis)``.

    ``gust_coefficients`` broadcasts ``k`` and ``beta`` like ``coefficients``
    and returns a complex array of shape ``broadcast(k, beta).shape + (2,)``,
    [G_L, G_M] (module docstring). A model whose gust data may be missing
    (``TabulatedAero`` without a ``G`` table) says so by ``has_gust_data``;
    use :func:`has_gust_coefficients` rather than this protocol to ask.
    """

    def coefficients(self, k, beta=0.0, axis=0.0):  # pragma: no cover - protocol
        ...

    def gust_coefficients(self, k, beta=0.0, axis=0.0):  # pragma: no cover - protocol
        ...


def has_gust_coefficients(aero):
    """Whether ``aero`` answers ``gust_coefficients`` (a gust model with its data).

    True for ``WhiteheadCascade``, ``IsolatedAirfoil`` and a ``TabulatedAero``
    built with a ``G`` table; False for a table without one, or anything
    without a ``gust_coefficients`` method.
    """
    if isinstance(aero, type):                          # a class, not a model
        return False
    return callable(getattr(aero, "gust_coefficients", None)) and bool(getattr(aero, "has_gust_data", True))


def require_gust_model(aero, name="aero"):
    """Return ``aero`` if it answers gusts, else raise a TypeError naming ``name`` and what is missing."""
    if has_gust_coefficients(aero):
        return aero
    if isinstance(aero, type):
        raise TypeError(f"{name} must be an aerodynamic model instance, e.g. {aero.__name__}(...); got the class "
                        f"{aero.__name__} itself")
    if callable(getattr(aero, "gust_coefficients", None)):
        raise TypeError(f"{name} = {aero!r} carries no gust data; build it with a G table "
                        "(TabulatedAero(k, beta, A, G=...)) or use a model that computes gusts "
                        "(WhiteheadCascade, IsolatedAirfoil)")
    raise TypeError(f"{name} must be an aerodynamic model with gust_coefficients(k, beta, axis) "
                    f"(WhiteheadCascade, IsolatedAirfoil, TabulatedAero with a G table); got {aero!r} "
                    f"of type {type(aero).__name__}")


def transfer_gust_axis(G, to_axis, from_axis=0.0):
    """Move gust loads [G_L, G_M] from one moment axis to another: G_M + 2 (to - from) G_L.

    The moment about eta of a lift l acting with moment m about eta0 is
    m + 2 (eta - eta0) b l (thesis Figure 3, the same rule as the A_C row of
    :func:`~rotor_ss.aero.notation.transfer_axis`).

    Parameters
    ----------
    G : array_like, shape (..., 2)
        [G_L, G_M] about ``from_axis``.
    to_axis, from_axis : float
        Axes eta, fractions of chord aft of the leading edge.

    Returns
    -------
    ndarray, shape (..., 2)
    """
    G = np.asarray(G)
    if G.shape[-1:] != (2,):
        raise ValueError(f"G must have trailing shape (2,) ([G_L, G_M]); got shape {G.shape}")
    e = float(real_array("to_axis", to_axis, ndim=0)) - float(real_array("from_axis", from_axis, ndim=0))
    out = np.array(G, dtype=np.result_type(G, float), copy=True)
    if e != 0.0:
        out[..., 1] = G[..., 1] + 2.0 * e * G[..., 0]
    return out


#: Largest |eta| accepted for an axis (in chords from the leading edge; anything near it is surely a mistake).
MAX_AXIS = 100.0


def check_axis(axis):
    """Validate an axis location eta (fraction of chord aft of the leading edge), |eta| <= ``MAX_AXIS``."""
    return float(real_array("axis", axis, ndim=0, minimum=-MAX_AXIS, maximum=MAX_AXIS,
                            allowed=f"a fraction of chord aft of the leading edge (0 = leading edge, 0.5 = "
                                    f"midchord), at most {MAX_AXIS:g} chords either way"))


def prepare_arguments(k, beta, axis):
    """Validate and broadcast the arguments of ``coefficients``.

    Returns
    -------
    k, beta : ndarray
        Broadcast float arrays, ``k >= 0`` finite, ``beta`` finite (radians).
    axis : float
    """
    k = real_array("k", k, minimum=0.0,
                   allowed="finite and >= 0 (reduced frequency omega b / U)")
    beta = real_array("beta", beta, unit="rad", allowed="finite (interblade phase angle in radians)")
    try:
        k, beta = np.broadcast_arrays(k, beta)
    except ValueError:
        raise ValueError(f"k and beta must broadcast together; got shapes {k.shape} and {beta.shape}") from None
    return k.astype(float), beta.astype(float), check_axis(axis)


def standing_wave(aero, k, beta, axis=0.0):
    """Standing-wave parts of a model's coefficients, thesis (2-10).

    A_bar = (A+ + A-)/2 and A_dbar = (A+ - A-)/2 with A+ at +beta and A- at -beta,
    from one ``coefficients`` call for both angles (a model that solves once per
    distinct angle, as Whitehead's, shares the solves of beta = 0 and pi).

    Returns
    -------
    A_bar, A_dbar : ndarray of complex, shape broadcast(k, beta).shape + (2, 2)
    """
    k, beta, axis = prepare_arguments(k, beta, axis)
    A = np.asarray(aero.coefficients(np.stack([k, k]), np.stack([beta, -beta]), axis=axis))
    return standing_wave_parts(A[0], A[1])
