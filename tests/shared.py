"""Objects several test modules use, built once per session (fits are read-only, so sharing them is safe)."""

import functools

import rotor_ss as rs

#: The thesis's cascade: s/c = 1, stagger 45 deg (Tables 2, 4, 11; the nine-blade rotor).
CASCADE45 = rs.WhiteheadCascade(gap_chord=1.0, stagger_deg=45.0)


@functools.lru_cache(maxsize=None)
def thesis_fit(lags=3):
    """The least-squares fit of the thesis's case: CASCADE45 at the nine-blade rotor's angles, midchord,
    0 <= k <= 1, ``lags`` lag roots."""
    return rs.fit_transient(CASCADE45, rs.interblade_phase_angles(9), axis=0.5, method="least-squares", lags=lags)
