"""Frequency-domain aerodynamics: Theodorsen and Possio (isolated airfoil), Whitehead's cascade, the
subsonic compressible cascade, tabulated data."""

from .base import (AeroModel, GustModel, has_gust_coefficients, require_gust_model, standing_wave,
                   transfer_gust_axis)
from . import kussner as _kussner, indicial as _indicial
from .kussner import *  # noqa: F401,F403
from .indicial import *  # noqa: F401,F403
from .notation import (coefficient_matrix, from_dugundji, from_whitehead, standing_wave_parts,
                       to_dugundji, to_whitehead, transfer_axis, traveling_from_standing)
from .tabulated import TabulatedAero
from .theodorsen import IsolatedAirfoil, theodorsen, theodorsen_laplace
from .whitehead import WhiteheadCascade
from .subsonic import SubsonicCascade

__all__ = [
    "AeroModel", "GustModel", "has_gust_coefficients", "require_gust_model", "transfer_gust_axis",
    "standing_wave", "coefficient_matrix", "from_dugundji", "from_whitehead",
    "standing_wave_parts", "to_dugundji", "to_whitehead", "transfer_axis", "traveling_from_standing",
    "TabulatedAero", "IsolatedAirfoil", "theodorsen", "theodorsen_laplace", "WhiteheadCascade",
    "SubsonicCascade",
] + list(_kussner.__all__) + list(_indicial.__all__)
