"""Traveling-wave analyses of report 001 (Dugundji), Sections 2-11.

Each test names the section, equation or table of report 001 it checks.
"""

import functools

import numpy as np
import pytest
from scipy.optimize import fsolve

import rotor_ss as rs
from rotor_ss.aero.notation import to_dugundji

from .data.thesis_tables import REPORT_001_TABLE_2, REPORT_001_TABLE_4, c
from .shared import CASCADE45

DEG = np.pi / 180.0
EVERY_BETA = np.arange(0, 360, 10) * DEG          # every interblade phase angle, 10 deg apart
V_UP_TO_10 = np.linspace(0.5, 10.0, 20)           # V / (omega b)
THESIS_BLADE = rs.Rotor(9, 86.2, elastic_axis=0.5)  # nu = 86.2, midchord (report 001 Section 7, thesis 3.2)


@functools.lru_cache(maxsize=None)
def section_8_rotor_points():
    """Section 8's bending-torsion rotor (N = 8, mu = 100, r_alpha = 0.5, omega_h / omega_alpha = 0.5,
    x_alpha = 0.1, midchord) on the thesis's cascade, solved once for the three tests that read it (read-only)."""
    rotor = rs.Rotor.bending_torsion(8, 100.0, 0.5, 0.5, static_unbalance=0.1, elastic_axis=0.5)
    return rs.traveling_wave_flutter(rotor, CASCADE45, k=np.geomspace(0.1, 1.5, 30))


def bending_blade(mass_ratio, n_blades=9, **kwargs):
    """A bending-torsion blade whose bending dof alone is used (pure bending, report 001 Section 6)."""
    kwargs.setdefault("elastic_axis", 0.5)
    return rs.Rotor.bending_torsion(n_blades, mass_ratio, radius_of_gyration=0.5, bending_frequency_ratio=1.0,
                                    **kwargs)


def torsion_blade(inertia_ratio, n_blades=9, **kwargs):
    kwargs.setdefault("elastic_axis", 0.5)
    return rs.Rotor(n_blades, inertia_ratio, **kwargs)


class CountingAero:
    """Wraps a model and counts its coefficients calls."""

    def __init__(self, aero):
        self.aero, self.calls = aero, 0

    def coefficients(self, k, beta=0.0, axis=0.0):
        self.calls += 1
        return self.aero.coefficients(k, beta, axis=axis)


# ------------------------------------------------------------------------------ Section 2, eq. (4)
def test_single_dof_criterion_section_2_eq_4():
    """Eq. (4): real -omega^2 m + k - A_R, imag omega c - A_I; (4a) frequency; (4b)-(4d) sign; (4e) n."""
    N, m, k, c_ = 8, 2.0, 50.0, 0.1
    beta = 2 * np.pi * np.arange(N) / N
    omega = 5.0
    A_I = np.array([-1.0, 0.6, 0.9, 0.7, omega * c_, -0.3, -0.4, -0.6])    # n = 2 most unstable
    A = 0.7 + 1j * A_I
    crit = rs.single_dof_criterion(A, omega, m, c_, k, beta=beta, n_blades=N, tol=1e-12)
    assert np.allclose(crit.real, -omega**2 * m + k - 0.7)
    assert np.allclose(crit.imag, omega * c_ - A_I)
    assert np.allclose(crit.frequency, np.sqrt((k - 0.7) / m))                # (4a)
    assert crit.status[4] == 0                                                # (4b) flutter boundary
    assert list(crit.status[[0, 5]]) == [1, 1]                                # (4c) stable
    assert list(crit.status[[1, 2, 3]]) == [-1, -1, -1]                       # (4d) unstable
    assert crit.most_unstable == 2 and crit.wave_index == 2                   # (4e) n = N beta / 2 pi
    assert crit.nodal_diameter == 2 and crit.direction == "forward"
    assert crit.unstable.sum() == 3 and crit.stable.sum() == 4
    A_back = A.copy()
    A_back[[2, 6]] = A[[6, 2]]                                                # the backward 2-diameter wave worst
    back = rs.single_dof_criterion(A_back, omega, m, c_, k, beta=beta, n_blades=N)
    assert back.wave_index == 6 and back.nodal_diameter == 2 and back.direction == "backward"


def test_wave_index_eq_4e_and_nodal_diameter():
    """Eq. (4e): n = N beta / (2 pi) mod N, integers only (the wave index); the nodal diameter is min(n, N - n)
    (thesis (2-39)), with the wave's direction."""
    beta = 2 * np.pi * np.arange(23) / 23
    assert list(rs.wave_index(beta, 23)) == list(range(23))
    assert list(rs.nodal_diameter(beta, 23)) == [min(r, 23 - r) for r in range(23)]
    assert list(rs.wave_direction(beta)) == ["standing"] + ["forward"] * 11 + ["backward"] * 11
    assert rs.nodal_diameter(-2 * np.pi / 23, 23) == 1 and rs.wave_index(-2 * np.pi / 23, 23) == 22
    assert rs.wave_direction(np.pi) == "standing" and rs.nodal_diameter(np.pi, 8) == 4
    for f in (rs.wave_index, rs.nodal_diameter):
        with pytest.raises(ValueError, match="multiples of 2 pi / N"):
            f(0.1, 23)


# ---------------------------------------------------------------------- Section 6, eq. (49): bending
@pytest.mark.parametrize("stagger", [0.0, 45.0])
def test_no_pure_bending_flutter_whitehead_section_6(stagger, cascade0, cascade45):
    """Section 6, eq. (49), Figure 5: zeta_A = -l_hI / (2 mu) > 0 for every beta, s/c 1, V/(omega b) <= 10."""
    aero = cascade0 if stagger == 0.0 else cascade45
    sweep = rs.damping_sweep(bending_blade(1.0), aero, V_UP_TO_10, EVERY_BETA, dof="bending")
    assert sweep.zeta.shape == (EVERY_BETA.size, V_UP_TO_10.size)
    assert np.all(sweep.zeta > 0)
    assert np.all(sweep.stable) and np.all(np.isnan(sweep.onset()))


def test_no_pure_bending_flutter_theodorsen_section_6():
    """Section 6, Table 2: with Theodorsen's l_h = 1 - 2iC/k, zeta_A = C_R / (mu k) > 0."""
    sweep = rs.damping_sweep(bending_blade(3.0), rs.IsolatedAirfoil(), np.linspace(0.1, 10, 50), [0.0],
                             dof="bending")
    assert np.all(sweep.zeta > 0)
    C = rs.theodorsen(sweep.k)
    assert np.allclose(sweep.zeta[0], C.real / (3.0 * sweep.k))


# ---------------------------------------------------------------------- Section 7, eq. (57): torsion
def test_pure_torsion_flutter_stagger_45_near_beta_90_above_3_section_7(cascade45):
    """Section 7, Figure 7: midchord, stagger 45 deg, s/c 1: flutter near beta = 90 deg above V/(omega b) ~ 3.

    Measured onsets (zeta_A = 0): 2.81 at beta = 90 deg; the band of unstable phase angles is forward
    waves only (0 < beta < 180 deg) and the lowest onset, 2.40, is at beta = 60 deg.
    """
    sweep = rs.damping_sweep(THESIS_BLADE, cascade45, np.linspace(0.5, 10, 39), EVERY_BETA, dof="torsion")
    onset = sweep.onset()
    deg = np.rad2deg(EVERY_BETA)
    unstable = np.isfinite(onset)
    assert unstable[deg == 90][0]
    assert 2.5 < onset[deg == 90][0] < 3.2
    # only forward traveling waves flutter; the unstable band contains 90 deg
    assert np.all((deg[unstable] > 0) & (deg[unstable] < 180))
    assert np.all(np.isnan(onset[(deg == 0) | (deg >= 180)]))
    assert 2.0 < np.nanmin(onset) < 3.0
    # above the onset, beta = 90 deg stays unstable up to V/(omega b) = 10
    i90 = np.nonzero(deg == 90)[0][0]
    assert np.all(sweep.zeta[i90, sweep.reduced_velocity > 3.2] < 0)


def test_no_pure_torsion_flutter_stagger_0_section_7(cascade0):
    """Section 7: the unstaggered cascade does not flutter in torsion (zeta_A > 0, every beta, V <= 10)."""
    sweep = rs.damping_sweep(THESIS_BLADE, cascade0, V_UP_TO_10, EVERY_BETA, dof="torsion")
    assert np.all(sweep.zeta > 0)


def test_no_pure_torsion_flutter_theodorsen_section_7():
    """Section 7, Table 4: with Theodorsen's m_alpha no torsion flutter about midchord."""
    sweep = rs.damping_sweep(THESIS_BLADE, rs.IsolatedAirfoil(), np.linspace(0.1, 10, 60), [0.0], dof="torsion")
    assert np.all(sweep.zeta > 0)
    sol = rs.traveling_wave_flutter(rs.Rotor(1, 86.2, elastic_axis=0.5), rs.IsolatedAirfoil(),
                                    k=np.geomspace(0.05, 3, 40))
    # no flutter; the one onset is the static divergence of a midchord axis, classically u_D^2 = nu / (1 + 2 a)
    # (lift 2 pi alpha at the quarter chord, a = 0): u_D = sqrt(86.2)
    assert sol.critical.kind == "divergence" and sol.divergence.all() and not sol.unstable_at_start.any()
    assert sol.critical.u_bar == pytest.approx(np.sqrt(86.2), rel=1e-6) and sol.critical.frequency == 0.0


# ---------------------------------------------------------------------- Tables 2 and 4
def test_theodorsen_tables_2_and_4_feed_the_damping_sweeps_unchanged():
    """Report 001 Tables 2 (l_h) and 4 (m_alpha, midchord) at V/(omega b) = 1, 2, 4, 10.

    The tables print about three significant digits: compared relatively to 1 %. Table 2's k = .25
    row is lost in the scan. zeta_A of (49) and (57) follows from the printed values.
    """
    iso = rs.IsolatedAirfoil()
    mu, nu = 7.0, 11.0
    bend = rs.damping_sweep(bending_blade(mu), iso, [1.0, 2.0, 4.0, 10.0], [0.0], dof="bending")
    tors = rs.damping_sweep(torsion_blade(nu), iso, [1.0, 2.0, 4.0, 10.0], [0.0], dof="torsion")
    for table, sweep, ratio in ((REPORT_001_TABLE_2, bend, mu), (REPORT_001_TABLE_4, tors, nu)):
        for k, (_, printed) in table.items():
            i = int(np.argmin(np.abs(sweep.k - k)))
            value = c(printed)
            assert abs(sweep.coefficient[0, i] - value) <= 0.01 * abs(value), (k, sweep.dof)
            assert abs(sweep.zeta[0, i] - (-value.imag / (2 * ratio))) <= 0.01 * abs(value) / (2 * ratio)
    assert 0.25 not in REPORT_001_TABLE_2


def test_damping_sweep_is_one_coefficients_call(cascade45):
    """The (beta, k) grid of Figures 5 and 7 takes a single coefficients call, and the sweep holds
    Dugundji's m_alpha of eq. (52) from the aero core's coefficients (2 A_D / k^2 about midchord)."""
    aero = CountingAero(cascade45)
    beta = np.arange(0, 360, 60) * DEG
    sweep = rs.damping_sweep(THESIS_BLADE, aero, V_UP_TO_10, beta, dof="torsion")
    assert aero.calls == 1
    k = 1 / V_UP_TO_10[None, :]
    m_a = to_dugundji(cascade45.coefficients(k, beta[:, None], axis=0.5), k)[3]
    assert np.allclose(sweep.coefficient, m_a)
    assert np.allclose(sweep.zeta, -m_a.imag / (2 * 86.2))
    direct = rs.aerodynamic_damping(cascade45, k, beta[:, None], dof="torsion", inertia_ratio=86.2, axis=0.5)
    assert np.allclose(sweep.zeta, direct, rtol=1e-12)


def test_single_dof_flutter_solves_both_parts_of_eq_4(cascade45):
    """Eq. (4) solved exactly: the flutter point satisfies the real and imaginary equation together.

    With zeta_S = 0 the onset k is where m_alphaI = 0, the same as the damping sweep's (57).
    Thesis Chapter 3 (N = 9, nu = 86.2): the tuned rotor flutters first at beta = 40 deg.
    """
    nu = 86.2
    sol = rs.traveling_wave_flutter(THESIS_BLADE, cascade45, k=np.geomspace(0.1, 1.5, 30))
    assert sol.critical.interblade_phase_deg == pytest.approx(40.0)
    assert sol.nodal_diameter[sol.critical_index] == 1 and sol.critical.nodal_diameter == 1
    assert sol.critical.direction == "forward" and sol.critical.method == "traveling-wave"
    fl = np.isfinite(sol.u_bar) & ~sol.divergence           # beta = 0 diverges (k = 0) far above, at 13.3
    # four forward waves flutter below it; the 160 deg wave at k = 0.081, below this grid's lowest k (the scan's
    # low-frequency tail reaches it; the default grid, 0.02..3, gives the same point)
    assert list(np.round(np.rad2deg(sol.beta[fl]))) == [40.0, 80.0, 120.0, 160.0]
    default = rs.traveling_wave_flutter(THESIS_BLADE, cascade45)
    assert sol.u_bar[4] == pytest.approx(default.u_bar[4], rel=1e-9) and sol.k[4] < 0.1
    m_a = to_dugundji(cascade45.coefficients(sol.k[fl], sol.beta[fl], axis=0.5), sol.k[fl])[3]
    assert np.allclose(m_a.imag, 0.0, atol=1e-9)
    lam = 1 / sol.frequency[fl]                               # omega_n / omega
    assert np.allclose(nu * (lam**2 - 1) - m_a.real, 0.0, atol=1e-8)      # real equation (4a)
    assert np.allclose(sol.u_bar[fl], sol.frequency[fl] / sol.k[fl])


# ---------------------------------------------------------------------- Section 5, eqs. (17), (26)-(41)
def test_standing_wave_coefficients_eq_17():
    """Eq. (17): A1, A2 = mean of real, imaginary parts; A3, A4 = half differences."""
    A1, A2, A3, A4 = rs.standing_wave_coefficients(3 + 4j, 1 - 2j)
    assert (A1, A2, A3, A4) == (2.0, 1.0, 1.0, 3.0)


def test_standing_wave_roots_eq_27_to_30():
    """Eqs. (27)-(29): the quartic (28) and its roots; for tuned modes q_s = +-i at every root (pure
    traveling waves, growing or decaying), the forward ones being the roots of the +beta wave."""
    m, cdamp, kst, omega = 1.3, 0.02, 4.0, 1.9
    Ap, Am = 0.3 + 0.05j, -0.2 - 0.07j
    r = rs.standing_wave_roots(m, cdamp, kst, Ap, Am, omega, beta=0.6)
    A1, A2, A3, A4 = r.A1, r.A2, r.A3, r.A4
    d = cdamp - A2 / omega
    printed_28 = [m**2, 2 * m * d, d**2 + 2 * m * (kst - A1) + (A3 / omega) ** 2,
                  2 * d * (kst - A1) - 2 * (A3 / omega) * A4, (kst - A1) ** 2 + A4**2]
    assert np.allclose(r.polynomial, printed_28)
    assert np.allclose(np.polyval(printed_28, r.p), 0.0, atol=1e-10)
    assert np.allclose(np.abs(r.q_s), 1.0) and np.allclose(r.q_s.real, 0.0, atol=1e-10)
    fwd = np.isclose(r.q_s, 1j)
    assert fwd.sum() == 2
    # forward roots: m p^2 + (c - Im A+ / omega) p + k - Re A+ ... = the traveling-wave equation at +beta
    p = r.p[fwd]
    assert np.allclose(m * p**2 + (cdamp - A2 / omega) * p + kst - A1 + 1j * (A3 / omega * p - A4), 0, atol=1e-10)
    # (30): the deflection of a forward root is a traveling wave e^{a t} cos(omega t + beta j)
    i = int(np.nonzero(fwd)[0][0])
    t, j = np.linspace(0, 3, 7), np.arange(1, 6)
    w = r.deflection(t, j, root=i)
    pp = r.p[i]
    assert np.allclose(w, np.exp(pp.real * t)[:, None] * np.cos(pp.imag * t[:, None] + 0.6 * j[None, :]))


def test_standing_wave_flutter_point_is_the_traveling_wave_one_eqs_31_to_36():
    """Eqs. (31)-(36): at the traveling-wave flutter point (4) the standing-wave pair (26) has the root
    p = i omega with q_s = i q_c, the pure traveling wave (36)."""
    m, omega = 2.0, 3.0
    Ap, Am = 0.4 + 0.15j, 0.1 - 0.3j
    cdamp = Ap.imag / omega                      # imaginary equation (4b): omega c = A_I+
    kst = omega**2 * m + Ap.real                 # real equation: -omega^2 m + k - A_R+ = 0
    crit = rs.single_dof_criterion(Ap, omega, m, cdamp, kst, tol=1e-12)
    assert crit.status == 0
    r = rs.standing_wave_roots(m, cdamp, kst, Ap, Am, omega)
    i = int(np.argmin(np.abs(r.p - 1j * omega)))
    assert abs(r.p[i] - 1j * omega) < 1e-10
    assert abs(r.q_s[i] - 1j) < 1e-10
    assert abs(r.forward_amplitude[i] - 1) < 1e-10 and abs(r.backward_amplitude[i]) < 1e-10


def test_standing_wave_flutter_equals_traveling_wave_section_5(cascade45):
    """Section 5: the standing-wave analysis of a nodal diameter gives the traveling-wave flutter point
    of its more unstable direction (+beta here: forward waves flutter), mode q_s = i q_c (35)-(36)."""
    beta = np.array([40.0, 80.0, 120.0]) * DEG
    kk = np.geomspace(0.15, 1.0, 25)
    sw = rs.standing_wave_flutter(THESIS_BLADE, cascade45, beta, dof="torsion", k=kk)
    tw = rs.traveling_wave_flutter(THESIS_BLADE, cascade45, np.concatenate([beta, -beta]), k=kk)
    tw_min = np.fmin(tw.u_bar[:3], tw.u_bar[3:])
    assert np.allclose(sw.u_bar, tw_min, rtol=1e-9)
    assert np.all(np.isnan(tw.u_bar[3:]))                       # backward waves stable
    assert np.allclose(sw.frequency, tw.frequency[:3], rtol=1e-9)
    assert np.allclose(sw.mode[:, 1], 1j, atol=1e-8)             # q_s = i q_c: pure traveling wave
    # the two analyses' flutter points are the same FlutterResult: fields, values, wave, blade motion
    a, b = sw.critical, tw.critical
    assert (a.kind, a.nodal_diameter, a.direction, a.wave_index) == (b.kind, b.nodal_diameter, b.direction, 1)
    for name in ("u_bar", "k", "frequency", "interblade_phase"):
        assert getattr(a, name) == pytest.approx(getattr(b, name), rel=1e-9), name
    np.testing.assert_allclose(a.blade_motion, b.blade_motion, atol=1e-7)


def test_split_modes_give_combined_traveling_and_standing_waves_eqs_37_38(cascade45):
    """Eqs. (37)-(38): with split modes (omega_c != omega_s) flutter remains, but q_s != +-i q_c: the
    flutter mode carries a forward and a backward traveling wave (a standing-wave part)."""
    beta = [40 * DEG]
    kk = np.geomspace(0.15, 1.0, 25)
    tuned = rs.standing_wave_flutter(THESIS_BLADE, cascade45, beta, dof="torsion", k=kk)
    split = rs.standing_wave_flutter((THESIS_BLADE, THESIS_BLADE.replace(frequency_ratio=1.02)), cascade45, beta,
                                     dof="torsion", k=kk)
    assert np.isfinite(split.critical.u_bar)
    q_s = split.critical.mode[1]
    assert abs(q_s - 1j) > 0.05 and abs(q_s + 1j) > 0.05
    forward, backward = 0.5 * (1 - 1j * q_s), 0.5 * (1 + 1j * q_s)
    assert abs(backward) > 0.05 * abs(forward)
    assert split.critical.u_bar > tuned.critical.u_bar          # splitting the pair stabilizes (mistuning)
    content = split.critical.traveling_wave_content               # both waves of the pair in the blade motion
    assert content[1] > 0.5 and content[8] > 0.01


def test_standing_wave_forced_response_eqs_39_to_41():
    """Eqs. (39)-(41): the stationary disturbance f_cm cos m theta + f_sm sin m theta reaches nodal diameter
    n only for engine orders m = +-n (mod N); the standing-wave response equals the direct traveling-wave
    solve of every blade, w_j = F_j / (-omega^2 m + i omega c + k - A(beta_e))."""
    N, n = 8, 3
    m_, c_, k_ = 1.0, 0.05, 10.0
    Omega = np.array([0.7, 1.0, 1.1])
    Ap = 0.3 + 0.2j + 0.1 * Omega
    Am = -0.1 + 0.1j - 0.05 * Omega
    j = np.arange(1, N + 1)
    fc, fs = 0.8, -0.3
    for m_eo, A_wave in ((3, Am), (5, Ap), (11, Am)):     # beta_e = -2 pi m / N: -beta, +beta, -beta
        res = rs.standing_wave_forced_response(m_, c_, k_, Ap, Am, n_blades=N, nodal_diameter=n,
                                               engine_order=m_eo, rotation_speed=Omega, f_cm=fc, f_sm=fs)
        omega = m_eo * Omega
        F = (fc + 1j * fs) * np.exp(-1j * m_eo * 2 * np.pi * j / N)
        direct = F[None, :] / (-omega**2 * m_ + 1j * omega * c_ + k_ - A_wave)[:, None]
        assert np.allclose(res.blade_amplitude, direct, rtol=1e-12)
        # real-time check of (41): Re{F_j e^{i omega t}} is the printed disturbance
        t = 0.37
        th = 2 * np.pi * j / N
        printed = fc * np.cos(m_eo * (th - Omega[0] * t)) + fs * np.sin(m_eo * (th - Omega[0] * t))
        assert np.allclose(np.real(F * np.exp(1j * omega[0] * t)), printed)
    other = rs.standing_wave_forced_response(m_, c_, k_, Ap, Am, n_blades=N, nodal_diameter=n, engine_order=2,
                                             rotation_speed=Omega)
    assert np.allclose(other.blade_amplitude, 0.0, atol=1e-12)


# ---------------------------------------------------------------------- Section 8, eqs. (58)-(62)
def _classical_theodorsen_determinant(k, w, mu, a, x, r2, sigma):
    """Bending-torsion determinant written independently from Theodorsen's lift and moment (h positive
    down, the classical form of (58) with +S), per pi rho b^4 omega_alpha^2."""
    C = rs.theodorsen(k)
    s, U = 1j * w, w / k                 # s = i omega / omega_alpha, U = V / (b omega_alpha)
    Lh = s**2 + 2 * C * U * s
    La = U * s - a * s**2 + 2 * C * U * (U + (0.5 - a) * s)
    Mh = a * s**2 + 2 * (a + 0.5) * C * U * s
    Ma = -U * (0.5 - a) * s - (1 / 8 + a * a) * s**2 + 2 * (a + 0.5) * C * U * (U + (0.5 - a) * s)
    D = np.array([[mu * (s**2 + sigma**2) + Lh, mu * x * s**2 + La],
                  [mu * x * s**2 - Mh, mu * r2 * (s**2 + 1) - Ma]])
    return np.linalg.det(D)


def test_bending_torsion_flutter_theodorsen_section_8():
    """Section 8, last paragraph: with Theodorsen's aerodynamics coupled bending-torsion flutter occurs
    (while pure bending and pure torsion do not). The flutter point zeroes both parts of the determinant of
    (58)-(62) and of the classical Theodorsen determinant coded independently here (h down, +S)."""
    mu, a, x, r2, sigma = 20.0, -0.2, 0.1, 6 / 25, 0.4        # axis eta = (1 + a) / 2 = 0.4
    iso = rs.IsolatedAirfoil()
    blade = rs.Rotor.bending_torsion(1, mu, np.sqrt(r2), sigma, static_unbalance=x, elastic_axis=0.4)
    sol = rs.traveling_wave_flutter(blade, iso, [0.0], k=np.geomspace(0.05, 3, 60)).critical
    assert sol.kind == "flutter"
    assert sol.u_bar == pytest.approx(2.18391, rel=1e-4)
    assert sol.frequency == pytest.approx(0.64898, rel=1e-4)
    d = rs.bending_torsion_determinant(blade, iso, sol.k, 0.0, sol.frequency)
    assert abs(d) < 1e-9 * mu**2
    ref = fsolve(lambda z: [f(_classical_theodorsen_determinant(z[0], z[1], mu, a, x, r2, sigma))
                            for f in (np.real, np.imag)], [0.3, 0.6], xtol=1e-13)
    assert sol.k == pytest.approx(ref[0], rel=1e-7)
    assert sol.frequency == pytest.approx(ref[1], rel=1e-7)
    # the same blade in pure torsion does not flutter with Theodorsen
    tors = rs.traveling_wave_flutter(blade, iso, [0.0], dofs="alpha", k=np.geomspace(0.05, 3, 60))
    # (no flutter: its only onset is the static divergence u_D^2 = nu / (1 + 2 a), nu = mu r_alpha^2)
    assert tors.critical.kind == "divergence"
    assert tors.critical.u_bar == pytest.approx(np.sqrt(mu * r2 / (1 + 2 * a)), rel=1e-6)


def test_bending_torsion_determinant_both_parts_zero_every_beta(cascade45):
    """Section 8: for every interblade phase angle that flutters, the complex determinant vanishes in both
    parts at the solved (V / (b omega_alpha), omega / omega_alpha)."""
    rotor = rs.Rotor.bending_torsion(8, 100.0, 0.5, 0.5, static_unbalance=0.1, elastic_axis=0.5)
    sol = section_8_rotor_points()
    fl = np.isfinite(sol.u_bar)
    assert fl.sum() >= 2
    d = rs.bending_torsion_determinant(rotor, cascade45, sol.k[fl], sol.beta[fl], sol.frequency[fl])
    assert np.all(np.abs(d) < 1e-8 * 100.0**2)
    assert sol.critical.u_bar == np.nanmin(sol.u_bar)


def test_bending_torsion_flutter_equals_the_mistuned_form_exact_solution_section_8(cascade45):
    """Section 8 against rotor_ss.frequency_domain_flutter (the mistuned form of thesis (B4), blade space,
    2 x 2 blocks with bending): the same exact (unfitted) problem, in blade coordinates instead of one wave at a
    time, gives the same flutter point, wave and blade motion."""
    N, mu, r, sigma, x = 8, 100.0, 0.5, 0.5, 0.1
    rotor = rs.Rotor.bending_torsion(N, mu, r, sigma, static_unbalance=x, elastic_axis=0.5)
    kk = np.geomspace(0.1, 1.5, 30)
    tw = section_8_rotor_points().critical                  # traveling_wave_flutter(rotor, cascade45, k=kk)
    exact = rs.frequency_domain_flutter(rotor, cascade45, k=kk)
    for name in ("u_bar", "k", "frequency", "interblade_phase"):
        assert getattr(exact, name) == pytest.approx(getattr(tw, name), rel=1e-6), name
    assert (exact.nodal_diameter, exact.direction) == (tw.nodal_diameter, tw.direction) == (1, "forward")
    np.testing.assert_allclose(np.abs(exact.blade_motion), np.abs(tw.blade_motion), atol=1e-6)


class UncoupledAero:
    """A user aerodynamic model with Dugundji l_h = m_alpha = 1 + 2 i (0.5 - k) and no cross terms: both
    blade degrees of freedom go unstable below k = 0.5 (l_hI, m_alphaI > 0, eqs. (49), (57))."""

    def coefficients(self, k, beta=0.0, axis=0.0):
        k, beta = np.broadcast_arrays(np.asarray(k, float), np.asarray(beta, float))
        A = np.zeros(k.shape + (2, 2), complex)
        A[..., 0, 0] = A[..., 1, 1] = 0.5 * k**2 * (1 + 2j * (0.5 - k))     # A = k^2 / 2 times (62)
        return A


def test_bending_torsion_flutter_follows_every_branch_eqs_58_to_62():
    """Eqs. (58)-(62) with x_alpha = 0 and no aerodynamic cross terms: the determinant factors into the
    bending equation (46) and the torsion equation (56). Undamped torsion flutters first in k (k = 0.5,
    V / (b omega_alpha) = 1.69); damped bending goes unstable at the lower k = 0.40 but, with
    omega_h / omega_alpha = 0.5, at the LOWER speed 1.19 -- while the torsion branch is already unstable
    at that k. The rotor's flutter speed is the bending one (regression: tracking only the least stable
    root missed it and reported 1.69)."""
    aero, kk = UncoupledAero(), np.geomspace(0.05, 3, 80)
    zeta_h = 0.2 / 21
    blade = rs.Rotor.bending_torsion(1, 10.0, 0.5, 0.5, bending_damping_ratio=zeta_h, elastic_axis=0.5)
    pts = rs.traveling_wave_flutter(blade, aero, [0.0], k=kk)
    sol = pts.critical
    bend = rs.traveling_wave_flutter(blade, aero, [0.0], dofs="h", k=kk).critical       # u_bar = V / (b omega_alpha)
    tors = rs.traveling_wave_flutter(blade, aero, [0.0], dofs="alpha", k=kk).critical
    assert bend.u_bar < tors.u_bar
    assert sol.u_bar == pytest.approx(bend.u_bar, rel=1e-9)
    assert sol.k == pytest.approx(bend.k, rel=1e-9)
    assert sorted(pts.crossings["u_bar"]) == pytest.approx([bend.u_bar, tors.u_bar], rel=1e-9)
    assert np.allclose(np.abs(sol.mode), [1.0, 0.0], atol=1e-9)          # the bending branch
    np.testing.assert_allclose(sol.blade_motion, [[1.0, 0.0]], atol=1e-9)


def test_static_unbalance_lowers_the_flutter_speed_figure_8(cascade45):
    """Section 8, Figure 8 (lost; its trend): the bending-torsion flutter speed falls as the centre of
    gravity moves aft of the elastic axis, considerably below the pure torsion flutter speed; a forward
    centre of gravity raises it. Whitehead, stagger 45 deg, s/c 1, midchord, mu = 100, r_alpha = 0.5,
    omega_h / omega_alpha = 0.5, N = 12."""
    x = np.array([-0.1, 0.0, 0.1, 0.2, 0.3])
    aero = CountingAero(cascade45)
    kk = np.geomspace(0.1, 1.5, 30)
    rotor = rs.Rotor.bending_torsion(12, 100.0, 0.5, 0.5, elastic_axis=0.5)
    sweep = rs.static_unbalance_sweep(rotor, aero, x, k=kk)
    v = sweep.u_bar
    assert np.all(np.isfinite(v)) and np.all(np.diff(v) < 0)
    assert sweep.speed_ratio[-1] < 0.7                       # considerable reduction below pure torsion
    assert sweep.speed_ratio[0] > 1.0
    assert 2.0 < sweep.torsion_u_bar < 2.5
    tors = rs.traveling_wave_flutter(rs.Rotor(12, 100.0 * 0.25, elastic_axis=0.5), cascade45, k=kk)   # (57)
    assert sweep.torsion_u_bar == pytest.approx(tors.critical.u_bar, rel=1e-9)
    assert aero.calls < 200                                  # one grid call + refinement, not a loop over k
    # each x_alpha equals its own traveling_wave_flutter
    one = rs.traveling_wave_flutter(rotor.replace(static_unbalance=0.2), cascade45, [sweep.interblade_phase[3]], k=kk)
    assert one.critical.u_bar == pytest.approx(v[3], rel=1e-9)


def test_bending_torsion_flutter_agrees_with_cascade_ss_poles_section_8(cascade45):
    """Section 8 against the state-space model: the traveling-wave bending-torsion flutter speed of a tuned
    rotor equals the pole-analysis flutter speed of the same rotor built by cascade_ss (bending-torsion,
    least-squares transient fit with two lags), same nodal diameter and frequency. Issue 6 asks for 2 %;
    the fit's error gives 0.15 % in speed and 0.015 % in frequency, so the test holds 0.5 % and 0.1 %.
    Whitehead, stagger 45 deg, s/c 1, midchord, N = 8, mu = 100, r_alpha = 0.5, omega_h / omega_alpha = 0.5,
    x_alpha = 0.1."""
    N, mu, r, sigma, x = 8, 100.0, 0.5, 0.5, 0.1
    rotor = rs.Rotor.bending_torsion(N, mu, r, sigma, static_unbalance=x, elastic_axis=0.5)   # omega_0 = omega_alpha
    tw = section_8_rotor_points().critical                  # traveling_wave_flutter(rotor, cascade45, k=30 points)
    fit = rs.fit_transient(cascade45, 2 * np.pi * np.arange(N // 2 + 1) / N, axis=0.5, method="least-squares",
                           lags=2)
    ss = rs.find_flutter(rotor, fit, (0.5, 4.0))
    assert ss.kind == "flutter"
    assert ss.u_bar == pytest.approx(tw.u_bar, rel=0.005)
    assert ss.frequency == pytest.approx(tw.frequency, rel=0.001)
    # the nodal diameter that goes unstable is the traveling wave's (forward, beta = 45 deg: r = 1)
    assert tw.nodal_diameter == 1 and tw.direction == "forward"
    assert ss.nodal_diameter == 1 and ss.direction == "forward"
    unstable = [rr for rr in range(N // 2 + 1)
                if rs.nodal_diameter_ss(rotor, fit, 1.01 * ss.u_bar, rr).poles().real.max() > 0]
    assert unstable == [1]


# ---------------------------------------------------------------------- Part B, Sections 9-11
def test_structural_coupling_angle_quadrants_eq_77a():
    """Eqs. (75)-(77a): alpha_0 = sqrt(alpha_c^2 + alpha_s^2); phi by quadrant (arctan2)."""
    cases = {(+1, +1): (0, 90), (-1, +1): (90, 180), (+1, -1): (-90, 0), (-1, -1): (-180, -90)}
    for (sc, ss), (lo, hi) in cases.items():
        a0, phi = rs.structural_coupling_angle(0.3 * sc, 0.4 * ss)
        assert a0 == pytest.approx(0.5)
        assert lo < np.rad2deg(phi) < hi
        assert np.allclose([a0 * np.cos(phi), a0 * np.sin(phi)], [0.3 * sc, 0.4 * ss])     # (75)


def test_disk_mode_shapes_and_traveling_wave_eqs_64_to_76():
    """Eqs. (64)-(68): q_2 is q_1 turned by 90 deg; with q_1 = q_0, q_2 = i q_0 (73) the blades move as
    w = b h0 q_0 e^{i beta j} (74) and alpha = alpha_0 q_0 e^{i(beta j - phi)} (76)."""
    mode = rs.DiskMode(0.8, 0.3, -0.5)
    N, beta = 12, 2 * np.pi * 3 / 12
    w, alpha = rs.disk_mode_shapes(mode, beta, N)
    j = np.arange(1, N + 1)
    assert np.allclose(w[1], 0.8 * np.cos(beta * j - np.pi / 2))                              # (67)
    assert np.allclose(alpha[1], 0.3 * np.cos(beta * j - np.pi / 2) - 0.5 * np.sin(beta * j - np.pi / 2))
    w_tw, a_tw = w[0] + 1j * w[1], alpha[0] + 1j * alpha[1]
    assert np.allclose(w_tw, 0.8 * np.exp(1j * beta * j))                                     # (74)
    assert np.allclose(a_tw, mode.alpha_0 * np.exp(1j * (beta * j - mode.phi)))               # (76)
    assert np.allclose(mode.vector, [0.8, mode.alpha_0 * np.exp(-1j * mode.phi)])             # (78)


def test_a_bar_eq_89_is_the_imaginary_part_of_eq_84(cascade45):
    """Eq. (89) equals Im of eq. (84), checked numerically; (84) reduces to l_h and m_alpha for pure
    bending and pure torsion modes, so (88) gives (49) and (57)."""
    k = np.array([0.1, 0.3, 1.0])
    L = np.stack(to_dugundji(cascade45.coefficients(k, 1.1, axis=0.5), k), -1).reshape(3, 2, 2)
    for mode in (rs.DiskMode(1.0, 0.2, 0.7), rs.DiskMode(-0.4, -0.9, 0.1), rs.DiskMode.from_polar(1, 0.3, -2.0)):
        assert np.allclose(rs.disk_mode_coefficient_imag(L, mode), rs.disk_mode_coefficient(L, mode).imag)
    assert np.allclose(rs.disk_mode_coefficient(L, (1.0, 0.0, 0.0)), L[:, 0, 0])
    assert np.allclose(rs.disk_mode_coefficient(L, (0.0, 1.0, 0.0)), L[:, 1, 1])
    zeta = rs.disk_mode_damping(cascade45, k, 1.1, (1.0, 0.0, 0.0), mass_ratio=5.0, axis=0.5)
    assert np.allclose(zeta, -L[:, 0, 0].imag / 10.0)
    mode = rs.DiskMode(0.4, -0.3, 0.6)                                     # (88) = aerodynamic_damping of its u
    np.testing.assert_allclose(rs.disk_mode_damping(cascade45, k, 1.1, mode, mass_ratio=5.0, axis=0.5),
                               -rs.disk_mode_coefficient(L, mode).imag / 10.0, rtol=1e-12)


def test_flexible_disk_phi_90_flutters_with_theodorsen_at_beta_0_section_10():
    """Section 10: with single-airfoil (Theodorsen) aerodynamics a structural coupling angle near +-90 deg
    makes A-bar_I positive -- flutter at beta = 0, a standing-wave flutter -- while phi = 0 (or 180) does not.
    Which of +-90 deg flutters depends on the sign of h0: flutter needs h0 sin phi < 0 here (twist
    nose up while the blade moves up: alpha leads w by 90 deg)."""
    iso = rs.IsolatedAirfoil()
    kk = np.geomspace(0.03, 3, 50)
    speeds = {}
    for phi in (-90, -80, 0, 80, 90, 180):
        for h0 in (1.0, -1.0):
            mode = rs.DiskMode.from_polar(h0, 0.3, np.deg2rad(phi))
            sol = rs.disk_mode_flutter(iso, mode, beta=[0.0], mass_ratio=50.0, elastic_axis=0.5, k=kk)
            speeds[phi, h0] = sol.critical.u_bar
            assert not sol.unstable_at_start[0]
    for phi, h0 in ((-90, 1.0), (-80, 1.0), (90, -1.0), (80, -1.0)):
        assert np.isfinite(speeds[phi, h0]), (phi, h0)
    for phi, h0 in ((-90, -1.0), (90, 1.0), (0, 1.0), (0, -1.0), (180, 1.0), (180, -1.0)):
        assert np.isnan(speeds[phi, h0]), (phi, h0)
    # zeta_A < 0 at the flutter side: the criterion (48) with zeta_S = 0
    zeta = rs.disk_mode_damping(iso, 0.05, 0.0, rs.DiskMode.from_polar(1.0, 0.3, -np.pi / 2), mass_ratio=50.0,
                                axis=0.5)
    assert zeta < 0


def test_two_mode_analysis_reproduces_the_rigid_disk_section_11(cascade45):
    """Section 11 (90)-(94): the two-mode traveling-wave analysis with the blade's own two vacuum modes
    (alpha_s = 0, rigid disk) reproduces the bending-torsion flutter of Section 8."""
    mu, x, r, sigma = 100.0, 0.15, 0.5, 0.5
    beta = 2 * np.pi * np.arange(4) / 8
    kk = np.geomspace(0.1, 1.5, 30)
    bt = rs.traveling_wave_flutter(rs.Rotor.bending_torsion(8, mu, r, sigma, static_unbalance=x, elastic_axis=0.5),
                                   cascade45, beta, k=kk)
    Mb = mu * np.array([[1.0, -x], [-x, r * r]])
    Kb = mu * np.diag([sigma**2, r * r])
    w2, V = np.linalg.eig(np.linalg.solve(Mb, Kb))
    modes = [rs.DiskMode(V[0, i], V[1, i], 0.0) for i in range(2)]
    mus = [V[:, i] @ Mb @ V[:, i] for i in range(2)]
    tm = rs.disk_mode_flutter(cascade45, modes, beta=beta, n_blades=8, mass_ratio=mus, frequency_ratio=np.sqrt(w2),
                              elastic_axis=0.5, k=kk)
    assert np.allclose(tm.u_bar, bt.u_bar, rtol=1e-8, equal_nan=True)
    assert np.allclose(tm.frequency, bt.frequency, rtol=1e-8, equal_nan=True)
    a, b = tm.critical, bt.critical                          # the same blade motion (the modes map to h, alpha)
    assert (a.nodal_diameter, a.direction) == (b.nodal_diameter, b.direction)
    np.testing.assert_allclose(a.blade_motion, b.blade_motion, atol=1e-7)


# ---------------------------------------------------------------------- input checking and plots
def test_bad_input_raises_clear_errors(cascade45):
    iso = rs.IsolatedAirfoil()
    blade = THESIS_BLADE
    with pytest.raises(TypeError, match="coefficients"):
        rs.damping_sweep(blade, object(), [1.0], [0.0])
    with pytest.raises(ValueError, match="dof"):
        rs.damping_sweep(blade, iso, [1.0], [0.0], dof="twist")
    with pytest.raises(ValueError, match="reduced_velocity"):
        rs.damping_sweep(blade, iso, [0.0, 1.0], [0.0])
    with pytest.raises(ValueError, match="bending-torsion blades"):
        rs.damping_sweep(blade, iso, [1.0], [0.0], dof="bending")           # a torsion blade has no mu
    with pytest.raises(TypeError, match="rotor must be a rotor_ss.Rotor"):
        rs.traveling_wave_flutter(86.2, iso, [0.0])
    with pytest.raises(ValueError, match="inertia_ratio"):
        rs.Rotor(1, -1.0, elastic_axis=0.5)
    with pytest.raises(ValueError, match=r"Rotor\(\.\.\., elastic_axis=eta\)"):
        rs.traveling_wave_flutter(rs.Rotor(9, 86.2), cascade45)              # no hidden default axis
    with pytest.raises(ValueError, match="tuned rotor"):
        rs.traveling_wave_flutter(rs.Rotor.one_blade_mistuned(9, 86.2, elastic_axis=0.5), iso)
    with pytest.raises(ValueError, match="dofs"):
        rs.traveling_wave_flutter(blade, iso, [0.0], dofs="h")                # torsion blades: no h
    with pytest.raises(ValueError, match="give beta"):
        rs.disk_mode_flutter(iso, rs.DiskMode(1.0), mass_ratio=1.0, elastic_axis=0.5)
    with pytest.raises(ValueError, match="n_blades"):
        rs.disk_mode_flutter(iso, rs.DiskMode(1.0), mass_ratio=1.0, elastic_axis=0.5, n_blades=2)
    with pytest.raises(TypeError, match="n_blades"):
        rs.disk_mode_flutter(iso, rs.DiskMode(1.0), mass_ratio=1.0, elastic_axis=0.5, n_blades=9.0)
    with pytest.raises(ValueError, match="at least two"):
        rs.traveling_wave_flutter(blade, iso, [0.0], k=[0.5])
    with pytest.raises(ValueError, match="k must be"):
        rs.traveling_wave_flutter(blade, iso, [0.0], k=[0.0, 0.5])
    with pytest.raises(ValueError, match="x_alpha"):
        rs.Rotor.bending_torsion(1, 10, 0.5, 0.5, static_unbalance=0.6, elastic_axis=0.5)
    with pytest.raises(ValueError, match="radius_of_gyration"):
        rs.Rotor.bending_torsion(1, 10, 0.0, 0.5, elastic_axis=0.5)
    with pytest.raises(ValueError, match="elastic_axis"):
        rs.Rotor.bending_torsion(1, 10, 0.5, 0.5, elastic_axis=np.nan)
    with pytest.raises(ValueError, match="bending-torsion blades"):
        rs.static_unbalance_sweep(blade, iso, [0.1])
    with pytest.raises(ValueError, match="x_alpha"):                            # each x_alpha checked by the Rotor
        rs.static_unbalance_sweep(rs.Rotor.bending_torsion(1, 10, 0.5, 0.5, elastic_axis=0.5), iso, [0.1, 0.6])
    with pytest.raises(ValueError, match="strictly between 0 and pi"):
        rs.standing_wave_flutter(blade, iso, [0.0])
    with pytest.raises(TypeError, match="pair"):
        rs.standing_wave_flutter((blade, blade, blade), iso, [1.0])
    with pytest.raises(ValueError, match="same elastic_axis"):
        rs.standing_wave_flutter((blade, blade.replace(elastic_axis=0.4)), iso, [1.0])
    with pytest.raises(ValueError, match="mass"):
        rs.standing_wave_roots(0.0, 0.0, 1.0, 0.1j, 0.1j, 1.0)
    with pytest.raises(TypeError, match="A_plus"):
        rs.standing_wave_roots(1.0, 0.0, 1.0, "x", 0.1j, 1.0)
    with pytest.raises(ValueError, match="nodal_diameter"):
        rs.standing_wave_forced_response(1, 0, 1, 0j, 0j, n_blades=8, nodal_diameter=4, engine_order=4,
                                         rotation_speed=1.0)
    with pytest.raises(TypeError, match="DiskMode"):
        rs.disk_mode_flutter(iso, (1.0, 0.2), beta=[0.0], mass_ratio=5.0, elastic_axis=0.5)
    with pytest.raises(ValueError, match="nonzero"):
        rs.DiskMode(0.0, 0.0, 0.0)
    for f in (rs.disk_mode_coefficient, rs.disk_mode_coefficient_imag):    # (89) took any shape and failed later
        with pytest.raises(ValueError, match=r"trailing shape \(2, 2\)"):
            f(np.ones(3, complex), rs.DiskMode(1.0, 0.2, 0.1))
    with pytest.raises(TypeError, match="pair of them"):
        rs.disk_mode_flutter(iso, [rs.DiskMode(1.0)] * 3, beta=[0.0], mass_ratio=1.0, elastic_axis=0.5)
    with pytest.raises(ValueError, match="omega"):
        rs.single_dof_criterion(1j, -1.0, 1.0, 0.0, 1.0)
    with pytest.raises(TypeError, match="A must be"):
        rs.single_dof_criterion("0.1j", 1.0, 1.0, 0.0, 1.0)
    with pytest.raises(ValueError, match="A must be finite"):
        rs.single_dof_criterion(np.nan, 1.0, 1.0, 0.0, 1.0)
    with pytest.raises(ValueError, match="last axis of A"):
        rs.single_dof_criterion(np.ones(3) * 1j, 1.0, 1.0, 0.0, 1.0, beta=[0.0, 1.0])
    # without n_blades a phase angle is no wave of a rotor: no nodal diameter (it raised an error before)
    pts = rs.disk_mode_flutter(iso, rs.DiskMode.from_polar(1.0, 0.3, -np.pi / 2), beta=[1.0], mass_ratio=50.0,
                               elastic_axis=0.5)
    assert pts.nodal_diameter[0] == -1 and pts.wave_index[0] == -1 and pts.critical.nodal_diameter is None
    assert pts.direction[0] == "forward"


def test_results_plot_through_the_figures_module(cascade45):
    """The result objects hand over to rotor_ss.plot and return a control.ControlPlot (no module of the
    analyses imports matplotlib; tests/test_plot.py checks that in a fresh interpreter)."""
    import control
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    iso = rs.IsolatedAirfoil()
    cplt = rs.damping_sweep(bending_blade(1.0), iso, [1.0, 2.0, 4.0], [0.0, 1.0], dof="bending").plot(beta=[1.0])
    assert isinstance(cplt, control.ControlPlot) and len(cplt.axes[0, 0].lines) == 2     # one beta and zero
    blade = rs.Rotor.bending_torsion(1, 20.0, 0.49, 0.4, static_unbalance=0.1, elastic_axis=0.4)
    sol = rs.traveling_wave_flutter(blade, iso, [0.0, 1.0], k=np.geomspace(0.1, 2, 20))
    assert isinstance(sol.plot(), control.ControlPlot)
    sweep = rs.static_unbalance_sweep(blade, iso, [0.05, 0.1], [0.0], k=np.geomspace(0.1, 2, 20))
    assert isinstance(sweep.plot(), control.ControlPlot)
    plt.close("all")


def test_standing_wave_roots_uncoupled_split_modes_eq_37():
    """Eqs. (26), (37): with A+ = A- (A3 = A4 = 0) the pair uncouples; split cos and sin modes then have
    their own roots, the cos-mode roots with q_s = 0 and the sin-mode roots with q_c = 0 (q_s = inf)."""
    r = rs.standing_wave_roots((1.0, 1.0), 0.0, (4.0, 9.0), 0.1 - 0.02j, 0.1 - 0.02j, 2.0)
    a_cos = 1.0 * r.p**2 + (0.02 / 2.0) * r.p + 3.9
    cos_roots = np.isclose(a_cos, 0.0, atol=1e-9)
    assert cos_roots.sum() == 2
    assert np.all(r.q_s[cos_roots] == 0) and np.all(np.isinf(r.q_s[~cos_roots]))
    assert np.allclose(np.sort(np.abs(r.p.imag)), np.sqrt([3.9, 3.9, 8.9, 8.9]), rtol=1e-3)
