"""rotor_ss: flutter and forced response of tuned and mistuned blade rows on python-control.

Every blade row is a ``control.StateSpace`` whose extra states are the
aerodynamic lag states of the transient (Pade) standing-wave airloads of the
thesis report *Flutter and forced response of mistuned rotors using standing
wave analysis*; flutter is pole analysis, forced response is frequency
response. Report 001 (Dugundji, *Flutter analysis of a tuned rotor with rigid
and flexible disks*) supplies the traveling-wave analyses beside them.

Data flow (one way): geometry -> aerodynamic coefficients (``aero``) ->
transient fit (``transient``) -> standing-wave matrices (``multiblade``) ->
StateSpace (``model``) -> analyses (``flutter``, ``response``,
``travelingwave``, ``mistuning``) -> figures and the command line (``plot``,
``cli``).
"""

from ._warnings import (AcousticResonanceWarning, ConvergenceWarning, FitRangeWarning, QuasiSteadyWarning,
                        RotorSSWarning, UnitWarning)
from ._validate import WorkLimitError, work_limits
from .aero import *  # noqa: F401,F403
from .aero import __all__ as _aero_all
from .transient import (JONES_THEODORSEN, THESIS_THEODORSEN, TransientAero, fit_transient, fit_transient_many,
                        transient_from_rational_theodorsen)
from . import multiblade, rotor, model, flutter, response, travelingwave, mistuning
from .multiblade import *  # noqa: F401,F403
from .rotor import *  # noqa: F401,F403
from .model import *  # noqa: F401,F403
from .flutter import *  # noqa: F401,F403
from .response import *  # noqa: F401,F403
from .travelingwave import *  # noqa: F401,F403
from .mistuning import *  # noqa: F401,F403
from . import influence, disk
from .influence import *  # noqa: F401,F403
from .disk import *  # noqa: F401,F403
from . import resonance, compressible
from .resonance import *  # noqa: F401,F403
from .compressible import *  # noqa: F401,F403
from . import maps
from .maps import *  # noqa: F401,F403
from . import wake, gust_transient
from .wake import *  # noqa: F401,F403
from .gust_transient import *  # noqa: F401,F403

__version__ = "0.1.0"

__all__ = (["AcousticResonanceWarning", "ConvergenceWarning", "FitRangeWarning", "QuasiSteadyWarning",
            "RotorSSWarning", "UnitWarning", "WorkLimitError", "work_limits", "TransientAero", "fit_transient",
            "fit_transient_many", "transient_from_rational_theodorsen", "JONES_THEODORSEN", "THESIS_THEODORSEN"]
           + list(_aero_all) + multiblade.__all__ + rotor.__all__ + model.__all__ + flutter.__all__
           + response.__all__ + travelingwave.__all__ + mistuning.__all__ + influence.__all__ + disk.__all__
           + resonance.__all__ + compressible.__all__ + maps.__all__ + wake.__all__ + gust_transient.__all__)
