"""Rotor structure and the mistuning patterns of thesis Section 3.3, (3-22)-(3-25)."""

import numpy as np
import pytest

import rotor_ss as rs

from .data.thesis_tables import NU, SECTION_3_3


def test_scalars_broadcast_per_blade():
    """(3-10): per-blade nu_j, gamma_j, zeta_j; scalars stand for every blade."""
    rotor = rs.Rotor(9, NU)
    assert rotor.inertia_ratio.shape == (9,) and rotor.is_tuned and rotor.n_dof == 1
    np.testing.assert_allclose(rotor.frequency_ratio, 1.0)
    rotor = rs.Rotor(3, [80, 90, 100], damping_ratio=0.01)
    assert not rotor.is_tuned
    np.testing.assert_allclose(rotor.damping_ratio, 0.01)


def test_one_blade_high_frequencies_of_section_3_3():
    """(3-23), (3-24): omega_high = 1.05 N / (N + .05) = 1.044, omega_low = N / (N + .05) = 0.994 for N = 9."""
    ref = SECTION_3_3["one_blade_N9"]
    f = rs.one_blade_frequencies(9, 1.05)
    assert round(f[0], 3) == ref["omega_high"] and round(f[1], 3) == ref["omega_low"]
    np.testing.assert_allclose(f[0], 1.05 * 9 / 9.05)
    np.testing.assert_allclose(f.mean(), 1.0)
    np.testing.assert_allclose(f[0] / f[1], 1.05)
    assert np.argmax(rs.one_blade_frequencies(9, 1.05, blade=4)) == 4


def test_alternate_frequencies_of_section_3_3():
    """(3-25): omega_high = 2.1 N / (2.05 N + .05) = 1.022, omega_low = 2 N / (2.05 N + .05) = 0.973."""
    ref = SECTION_3_3["alternate_N9"]
    f = rs.alternate_frequencies(9, 1.05)
    assert round(f[0], 3) == ref["omega_high"] and round(f[1], 3) == ref["omega_low"]
    np.testing.assert_allclose(f[0], 2.1 * 9 / (2.05 * 9 + 0.05))
    np.testing.assert_allclose(f[1], 2 * 9 / (2.05 * 9 + 0.05))
    np.testing.assert_allclose(f.mean(), 1.0)
    f6 = rs.alternate_frequencies(6, 1.1)
    np.testing.assert_allclose(f6.mean(), 1.0)
    np.testing.assert_allclose(f6[::2] / f6[1::2], 1.1)


def test_average_inertia_of_section_3_3():
    """Section 3.3: I_ave / I_0 = 1.0016 (one blade) and 1.0013 (alternate). Those follow from the ROUNDED
    frequencies 1.044/0.994 and 1.022/0.973 (seeds/README); the unrounded ones give 1.0007 and 1.0018."""
    one, alt = SECTION_3_3["one_blade_N9"], SECTION_3_3["alternate_N9"]
    rounded_one = [one["omega_high"]] + [one["omega_low"]] * 8
    rounded_alt = [alt["omega_high"], alt["omega_low"]] * 4 + [alt["omega_high"]]
    assert round(rs.average_inertia(rounded_one), 4) == one["I_ave"]
    assert round(rs.average_inertia(rounded_alt), 4) == alt["I_ave"]
    exact_one = rs.average_inertia(rs.one_blade_frequencies(9))
    exact_alt = rs.average_inertia(rs.alternate_frequencies(9))
    print(f"I_ave/I_0: one blade {exact_one:.4f} (thesis {one['I_ave']}), "
          f"alternate {exact_alt:.4f} (thesis {alt['I_ave']})")
    assert round(exact_one, 4) == 1.0007 and round(exact_alt, 4) == 1.0018


def test_mistuning_through_inertia_or_stiffness():
    """(3-24): at constant stiffness I_j / I_0 = (omega_0 / omega_j)^2; through stiffness nu stays."""
    rotor = rs.Rotor.one_blade_mistuned(9, NU, 1.05)
    gamma = rs.one_blade_frequencies(9, 1.05)
    np.testing.assert_allclose(rotor.frequency_ratio, gamma)
    np.testing.assert_allclose(rotor.inertia_ratio, NU / gamma**2)
    np.testing.assert_allclose(rotor.inertia_ratio * rotor.frequency_ratio**2, NU)   # springs unchanged
    stiff = rs.Rotor.alternate_mistuned(9, NU, 1.05, through="stiffness")
    np.testing.assert_allclose(stiff.inertia_ratio, NU)
    arbitrary = rs.Rotor(5, NU).mistune([1.0, 1.02, 0.98, 1.01, 0.99], through="stiffness")
    np.testing.assert_allclose(arbitrary.frequency_ratio, [1.0, 1.02, 0.98, 1.01, 0.99])


def test_random_mistuning_is_seeded_and_keeps_the_mean():
    """Seeded random blade frequencies, mean 1 so that omega_0 stays the mean blade frequency (3-23)."""
    a = rs.Rotor.random_mistuned(24, NU, std=0.02, seed=7)
    b = rs.Rotor.random_mistuned(24, NU, std=0.02, seed=7)
    c = rs.Rotor.random_mistuned(24, NU, std=0.02, seed=8)
    np.testing.assert_array_equal(a.frequency_ratio, b.frequency_ratio)
    assert not np.allclose(a.frequency_ratio, c.frequency_ratio)
    np.testing.assert_allclose(a.mean_frequency, 1.0)
    u = rs.random_frequencies(1000, 0.03, seed=1, distribution="uniform", keep_mean=False)
    assert abs(u.std() - 0.03) < 0.003 and np.all(np.abs(u - 1) <= np.sqrt(3) * 0.03 + 1e-12)


def test_cyclic_shift():
    """Blade j relabelled j + s (mod N), the relabeling under which the eigenvalues stay (test_model)."""
    rotor = rs.Rotor.one_blade_mistuned(9, NU)
    shifted = rotor.cyclic_shift(2)
    assert np.argmax(shifted.frequency_ratio) == 2
    np.testing.assert_allclose(np.roll(shifted.inertia_ratio, -2), rotor.inertia_ratio)


def test_bending_torsion_blades():
    """nu = mu r_alpha^2; mass matrix [[mu, -mu x], [-mu x, nu]] (h up, c.g. x_alpha aft: c.g. moves
    h - x_alpha b alpha)."""
    rotor = rs.Rotor.bending_torsion(3, mass_ratio=50.0, radius_of_gyration=0.5, bending_frequency_ratio=0.6,
                                     static_unbalance=0.2, damping_ratio=0.01, bending_damping_ratio=0.02)
    assert rotor.n_dof == 2 and rotor.dof_names == ("h", "alpha")
    np.testing.assert_allclose(rotor.inertia_ratio, 12.5)
    M, C, K = rotor.structural_matrices()
    np.testing.assert_allclose(M[0], [[50.0, -10.0], [-10.0, 12.5]])
    np.testing.assert_allclose(K[0], np.diag([50 * 0.36, 12.5]))
    np.testing.assert_allclose(C[0], np.diag([2 * 0.02 * 0.6 * 50, 2 * 0.01 * 12.5]))
    mistuned = rotor.mistune([1.05, 1.0, 0.95])
    np.testing.assert_allclose(mistuned.mass_ratio * mistuned.frequency_ratio**2, 50.0)
    np.testing.assert_allclose(mistuned.radius_of_gyration, 0.5)
    np.testing.assert_allclose(mistuned.bending_frequency, 0.6 * np.array([1.05, 1.0, 0.95]))


@pytest.mark.parametrize("kwargs, match", [
    ({"n_blades": 0, "inertia_ratio": NU}, "n_blades"),
    ({"n_blades": 9, "inertia_ratio": -1.0}, "inertia_ratio"),
    ({"n_blades": 9, "inertia_ratio": NU, "frequency_ratio": 0.0}, "frequency_ratio"),
    ({"n_blades": 9, "inertia_ratio": NU, "frequency_ratio": [1.0, 1.0]}, "frequency_ratio"),
    ({"n_blades": 9, "inertia_ratio": NU, "damping_ratio": -0.1}, "damping_ratio"),
    ({"n_blades": 2, "inertia_ratio": 1.0, "mass_ratio": 10.0, "bending_frequency_ratio": 0.5,
      "static_unbalance": 0.5}, "positive definite"),
    ({"n_blades": 2, "inertia_ratio": 1.0, "mass_ratio": 10.0}, "bending_frequency_ratio"),
    ({"n_blades": 2, "inertia_ratio": 1.0, "bending_frequency_ratio": 0.5}, "without mass_ratio"),
    ({"n_blades": 2, "inertia_ratio": 1.0, "static_unbalance": 0.1}, "without mass_ratio"),
    ({"n_blades": 2, "inertia_ratio": 1.0, "bending_damping_ratio": 0.05}, "without mass_ratio"),   # was accepted
])
def test_bad_input_raises_clear_errors(kwargs, match):
    with pytest.raises(ValueError, match=match):
        rs.Rotor(**kwargs)


def test_bad_mistuning_input():
    with pytest.raises(ValueError, match="through"):
        rs.Rotor(3, NU).mistune([1, 1, 1], through="mass")
    with pytest.raises(ValueError, match="frequency_ratio"):
        rs.Rotor(3, NU).mistune([1, -1, 1])
    with pytest.raises(ValueError, match="ratio"):
        rs.one_blade_frequencies(9, 0.0)
    with pytest.raises(ValueError, match="blade"):
        rs.one_blade_frequencies(9, 1.05, blade=9)


def test_frozen_objects_have_read_only_arrays():
    """Issue 13/14: a frozen Rotor, TransientAero or result cannot be changed through its arrays or dicts
    either; the cached fit of the default case (Case.fit()) is shared by every caller, so writing to it must
    fail rather than change every later fit."""
    import pickle

    from rotor_ss.app.config import default_case
    rotor = rs.Rotor.alternate_mistuned(9, 86.2, 1.05, elastic_axis=0.5)
    for name in ("inertia_ratio", "frequency_ratio", "damping_ratio"):
        with pytest.raises(ValueError, match="read-only"):
            getattr(rotor, name)[0] = 1.0
    M, C, K = rotor.structural_matrices()
    M[0] = 2.0                                                    # the matrices it hands out are the caller's
    assert rotor.inertia_ratio[0] != 2.0
    fit = default_case().fit()
    assert fit is default_case().fit()                            # cached: one object for every caller
    B0 = fit.B0.copy()
    for name in ("B0", "G", "g", "beta", "B1_tilde"):
        with pytest.raises(ValueError, match="read-only"):
            getattr(fit, name)[...] = 0.0
    with pytest.raises(TypeError, match="read-only"):
        fit.info["k"] = None
    with pytest.raises(ValueError, match="read-only"):
        fit.info["k"][0] = 5.0
    np.testing.assert_array_equal(default_case().fit().B0, B0)
    assert pickle.loads(pickle.dumps(fit)).info["lags"] == 3      # still goes to a process pool
    res = rs.find_flutter(rs.Rotor(9, 86.2), fit, (0.5, 10.0))
    pts = rs.traveling_wave_flutter(rs.Rotor(5, 86.2, elastic_axis=0.5), rs.IsolatedAirfoil(), [0.0],
                                    k=np.geomspace(0.1, 1.0, 8))
    sweep = rs.flutter_sweep(rs.Rotor(9, 86.2), fit, np.ones((1, 9)), (0.5, 10.0))
    for arr in (res.blade_motion, res.mode, res.traveling_wave_content, pts.u_bar, pts.crossings["k"], sweep.u_bar,
                rs.StandingWaveBasis(9).P):
        with pytest.raises(ValueError, match="read-only"):
            arr[0] = 0.0
    with pytest.raises(TypeError, match="read-only"):
        res.neutral_points[0]["u_bar"] = 0.0
