"""Warning categories of rotor_ss, so that users can filter them."""


class RotorSSWarning(UserWarning):
    """Base class of the warnings rotor_ss issues."""


class FitRangeWarning(RotorSSWarning):
    """A model is used outside the reduced-frequency range its fit covers."""


class QuasiSteadyWarning(RotorSSWarning):
    """The quasi-steady forcing assumption of thesis Section 4.1, (4-2), does not hold."""


class AcousticResonanceWarning(RotorSSWarning):
    """Coefficients asked for within a relative 1e-3 of an acoustic resonance of a compressible row
    (a mode exactly cut off: the loads are finite there, with a square-root cusp in k)."""


class ConvergenceWarning(RotorSSWarning, RuntimeWarning):
    """A numerical result did not reach its accuracy target (its estimated error is given)."""


class UnitWarning(RotorSSWarning):
    """A legal value that looks like a unit mistake: radians given to a ``*_deg`` parameter, degrees to a
    radian one, percent to a fraction (a mistuning level of 5 for 5 %), or an elastic axis outside the chord
    (the message names the unit and the range expected)."""
