"""Flexible-disk rotors in normal coordinates, thesis Section 5.1, (5-1)-(5-7), and the same system joined from
a blade-row StateSpace and a disk StateSpace by signal names (control.interconnect)."""

import pathlib
import sys

import control
import numpy as np
import pytest

import rotor_ss as rs

from . import background
from .data.thesis_tables import NU, TABLE_2, table_11_arrays, transient_arrays
from .test_model import assert_same_set

FIT_11 = rs.TransientAero.from_table(**table_11_arrays(), axis=0.5)
U = 1.5
DISK = {"disk_inertia": 200.0, "disk_stiffness": 300.0, "coupling_stiffness": 100.0}   # per pi rho b^4 (omega_0^2)


@pytest.fixture(params=["tuned", "one_blade"])
def rotor(request):
    return rs.Rotor(9, NU) if request.param == "tuned" else rs.Rotor.one_blade_mistuned(9, NU, 1.05)


def test_rigid_disk_modes_give_the_rigid_disk_model(rotor):
    """(5-1)-(5-7) with Phi = I, M_k = nu_j, gamma_k = gamma_j: the flexible-disk formulation is the rigid-disk
    model of Chapter 3 (3-26)-(3-34), poles and frequency response."""
    modes = rs.BladeDiskModes.rigid_disk(rotor.replace(damping_ratio=0.01))
    flex = rs.flexible_disk_ss(modes, FIT_11, U, engine_order=1)
    rigid = rs.cascade_ss(rotor.replace(damping_ratio=0.01), FIT_11, U, engine_order=1)
    assert_same_set(flex.poles(), rigid.poles(), 1e-12)
    w = [0.9, 1.0, 1.1]
    np.testing.assert_allclose(control.frequency_response(flex, w).complex,
                               control.frequency_response(rigid, w).complex, rtol=1e-9, atol=1e-12)
    assert flex.input_labels[:2] == ["m[0]", "m[1]"] and flex.input_labels[-2:] == ["eo_cos", "eo_sin"]
    assert flex.output_labels[0] == "alpha[0]" and "xi_dot[3]" in flex.state_labels


def test_rigid_disk_modes_of_damped_bending_torsion_blades():
    """Bending-torsion blades with static unbalance and structural damping: the damping is not proportional to
    the blade's mass and stiffness, so the modal damping matrix is not diagonal; kept whole, (5-1)-(5-7) is still
    exactly the rigid-disk model (dropping its off-diagonal terms moved the poles by about 1e-3)."""
    fit = rs.TransientAero.from_table(**transient_arrays(TABLE_2)).transfer_axis(0.5).interpolate(
        rs.interblade_phase_angles(5))
    rotor = rs.Rotor.bending_torsion(5, 40.0, 0.5, 0.6, static_unbalance=0.2, damping_ratio=0.02,
                                     bending_damping_ratio=0.05).mistune([1.04, 0.99, 0.98, 1.0, 0.99])
    modes = rs.BladeDiskModes.rigid_disk(rotor)
    assert modes.modal_damping is not None and modes.modal_damping.shape == (10, 10)
    np.testing.assert_allclose(np.diag(modes.damping_matrix),
                               2 * modes.damping_ratio * modes.frequency_ratio * modes.modal_mass, rtol=1e-12)
    flex = rs.flexible_disk_ss(modes, fit, 1.0, engine_order=1)
    rigid = rs.cascade_ss(rotor, fit, 1.0, engine_order=1)
    assert_same_set(flex.poles(), rigid.poles(), 1e-12)
    w = [0.5, 0.9, 1.3]
    np.testing.assert_allclose(control.frequency_response(flex, w).complex,
                               control.frequency_response(rigid, w).complex, rtol=1e-9, atol=1e-12)
    # undamped blades: nothing to couple, the uncoupled normal form (5-2)
    assert rs.BladeDiskModes.rigid_disk(rotor.replace(damping_ratio=0.0, bending_damping_ratio=0.0)).modal_damping \
        is None


def test_damped_blade_roots_on_an_undamped_disk():
    """Blade root dampers and no disk damping: not proportional damping. The normal-coordinate model keeps the
    whole modal damping matrix and has the poles of the interconnected model."""
    rotor = rs.Rotor.one_blade_mistuned(9, NU, 1.05, damping_ratio=0.01)
    modes = rs.blade_disk_modes(rotor, **DISK)
    assert modes.modal_damping is not None
    assert_same_set(rs.blades_on_disk(rotor, FIT_11, U, rs.torsional_disk_ss(rotor, **DISK)).poles(),
                    rs.flexible_disk_ss(modes, FIT_11, U).poles(), 1e-8)


def test_interconnected_blades_and_disk_equal_the_flexible_disk_formulation(rotor):
    """Blade row (outputs alpha, alpha_dot; inputs root moments m) joined with a torsionally flexible disk
    StateSpace by signal names has the poles, within 1e-8, of the same blade-disk system assembled directly in
    normal coordinates (5-1)-(5-7) from its 2N vibration modes."""
    disk = rs.torsional_disk_ss(rotor, **DISK)
    joined = rs.blades_on_disk(rotor, FIT_11, U, disk)
    modes = rs.blade_disk_modes(rotor, **DISK)
    direct = rs.flexible_disk_ss(modes, FIT_11, U)
    assert modes.n_modes == 18 and joined.nstates == direct.nstates
    assert_same_set(joined.poles(), direct.poles(), 1e-8)
    # the disk matters: the blade modes move away from the rigid-disk ones
    rigid = rs.cascade_ss(rotor, FIT_11, U).poles()
    far = np.abs(rigid[:, None] - joined.poles()[None, :]).min(axis=1)
    assert far.max() > 1e-2


def test_engine_order_forcing_through_both_paths():
    """The engine-order inputs (4-6) stay external inputs of the joined model; its frequency response equals
    the flexible-disk model's."""
    rotor = rs.Rotor.alternate_mistuned(9, NU, 1.05)
    disk = rs.torsional_disk_ss(rotor, **DISK)
    joined = rs.blades_on_disk(rotor, FIT_11, U, disk, engine_order=1)
    assert joined.input_labels == ["eo_cos", "eo_sin"]
    direct = rs.flexible_disk_ss(rs.blade_disk_modes(rotor, **DISK), FIT_11, U, engine_order=1)
    w = np.linspace(0.8, 1.2, 7)
    Hj = control.frequency_response(joined[[f"alpha[{j}]" for j in range(9)], :], w).complex
    Hd = control.frequency_response(direct[:, ["eo_cos", "eo_sin"]], w).complex
    np.testing.assert_allclose(Hj, Hd, rtol=1e-8, atol=1e-10)


def test_stiff_disk_falls_back_to_the_rigid_disk_model(rotor):
    """A disk whose sectors are held very stiffly: the joined model's blade poles tend to the rigid-disk
    model's, the error falling like 1 / stiffness; the disk modes go to high frequency."""
    rigid = rs.cascade_ss(rotor, FIT_11, U).poles()
    errors = []
    for kg in (1e6, 1e8):
        joined = rs.blades_on_disk(rotor, FIT_11, U, rs.torsional_disk_ss(rotor, 200.0, kg, 100.0)).poles()
        errors.append(np.abs(rigid[:, None] - joined[None, :]).min(axis=1).max())
        assert np.sort(np.abs(joined.imag))[-1] > 0.9 * np.sqrt(kg / 200.0)
    print(f"\nstiff disk: largest rigid-disk pole error {errors[0]:.2e} (k_g = 1e6), {errors[1]:.2e} (k_g = 1e8)")
    assert errors[1] < 1e-6
    assert errors[0] / errors[1] == pytest.approx(100.0, rel=0.05)


def test_physical_time_and_structural_damping():
    """With omega_0 both models run in seconds (poles scale by omega_0); with proportional structural damping
    (blade roots damped, none in the disk, so C proportional to K when the blade and disk springs scale alike)
    the modal form stays exact."""
    rotor = rs.Rotor(9, NU)
    w0 = 250.0
    joined = rs.blades_on_disk(rotor, FIT_11, U, rs.torsional_disk_ss(rotor, omega_0=w0, **DISK), omega_0=w0)
    direct = rs.flexible_disk_ss(rs.blade_disk_modes(rotor, **DISK), FIT_11, U, omega_0=w0)
    assert_same_set(joined.poles() / w0, direct.poles() / w0, 1e-8)
    # stiffness-proportional damping: c = eta k everywhere
    eta = 0.004
    damped = rotor.replace(damping_ratio=eta / 2 * rotor.frequency_ratio)   # 2 zeta gamma nu = eta nu gamma^2
    disk = rs.torsional_disk_ss(damped, 200.0, 300.0, 0.0, disk_damping=eta * 300.0)
    modes = rs.blade_disk_modes(damped, 200.0, 300.0, 0.0, disk_damping=eta * 300.0)
    assert modes.modal_damping is None                          # proportional: uncoupled (5-2)
    np.testing.assert_allclose(modes.damping_ratio, eta / 2 * modes.frequency_ratio, rtol=1e-9)
    assert_same_set(rs.blades_on_disk(damped, FIT_11, U, disk).poles(),
                    rs.flexible_disk_ss(modes, FIT_11, U).poles(), 1e-8)


def test_truncated_modal_basis_and_matrices():
    """(5-1) with k < N d modes: a smaller model (2k + n_y states) whose matrices follow (5-7)."""
    rotor = rs.Rotor(9, NU)
    modes = rs.blade_disk_modes(rotor, n_modes=9, **DISK)
    fm = rs.flexible_disk_matrices(modes, FIT_11)
    cm = rs.cascade_matrices(rotor, FIT_11)
    P, D = cm.basis, np.diag(cm.norms)
    Phi = modes.Phi
    np.testing.assert_allclose(fm.E0, Phi.T @ P @ cm.B0 @ np.linalg.inv(D) @ P.T @ Phi, atol=1e-13)
    np.testing.assert_allclose(fm.J1, Phi.T @ P @ cm.G, atol=1e-13)
    sys = rs.flexible_disk_ss(modes, FIT_11, U, outputs=("blade", "modal"))
    assert sys.nstates == 2 * 9 + fm.n_lag_states
    assert np.all(sys.poles().real < 0)
    eig = fm.eigenvalues(np.array([1.0, U]))
    assert eig.shape == (2, sys.nstates)


def test_bad_input():
    with pytest.raises(ValueError, match="Phi must have 2 dimension"):
        rs.BladeDiskModes(np.ones(9), 1.0, 1.0)
    with pytest.raises(ValueError, match=r"Phi must have N d rows \(d = 2"):
        rs.BladeDiskModes(np.ones((9, 3)), 1.0, 1.0, dof_names=("h", "alpha"), n_blades=9)
    with pytest.raises(ValueError, match="Phi must have N d = 27 rows"):
        rs.BladeDiskModes(np.eye(9), 1.0, 1.0, n_blades=27)
    with pytest.raises(ValueError, match="modal_mass must be a scalar or have one value per mode"):
        rs.BladeDiskModes(np.eye(9), np.ones(8), 1.0)
    with pytest.raises(ValueError, match="frequency_ratio must be finite and > 0"):
        rs.BladeDiskModes(np.eye(9), 1.0, 0.0)
    with pytest.raises(ValueError, match="no interblade phase angle"):
        rs.flexible_disk_ss(rs.BladeDiskModes(np.eye(8), NU, 1.0), FIT_11, U)       # Table 11 is for N = 9
    with pytest.raises(TypeError, match="modes must be"):
        rs.flexible_disk_ss(np.eye(9), FIT_11, U)
    with pytest.raises(ValueError, match="disk must output the root moments"):
        rs.blades_on_disk(rs.Rotor(9, NU), FIT_11, U, control.ss([], [], [], np.zeros((1, 1)), outputs=["x"]))
    with pytest.raises(ValueError, match="disk_inertia must be finite and > 0"):
        rs.torsional_disk_ss(rs.Rotor(9, NU), 0.0, 1.0)
    with pytest.raises(ValueError, match=r"disk_stiffness must be a scalar or have one value per blade, shape "
                                         r"\(9,\); got shape \(8,\)"):
        rs.torsional_disk_ss(rs.Rotor(9, NU), 1.0, np.ones(8))
    with pytest.raises(TypeError, match="rotor must be a rotor_ss.Rotor"):
        rs.blades_on_disk("rotor", FIT_11, U, rs.torsional_disk_ss(rs.Rotor(9, NU), **DISK))
    with pytest.raises(ValueError, match=r"modal_damping must be a \(9, 9\) matrix"):
        rs.BladeDiskModes(np.eye(9), 1.0, 1.0, modal_damping=np.eye(8))
    with pytest.raises(ValueError, match="either as damping_ratio"):
        rs.BladeDiskModes(np.eye(9), 1.0, 1.0, 0.01, modal_damping=np.eye(9))
    with pytest.raises(ValueError, match="mass must be symmetric"):
        rs.BladeDiskModes.from_structure(np.triu(np.ones((3, 3))) + np.eye(3), np.eye(3), [0, 1, 2])
    with pytest.raises(ValueError, match="mass must be positive definite"):
        rs.BladeDiskModes.from_structure(np.diag([1.0, -1.0]), np.eye(2), [0, 1])
    with pytest.raises(ValueError, match="blade_dofs must be distinct integer rows"):
        rs.BladeDiskModes.from_structure(np.eye(3), np.eye(3), [0, 0, 1])


EXAMPLE = pathlib.Path(__file__).resolve().parents[1] / "examples" / "blade_row_on_flexible_disk.py"
EXAMPLE_JOB = background.Job((sys.executable, str(EXAMPLE)), timeout=120, script=True)


def background_jobs(items):
    """The example run as a script (as `python example.py` runs it), beside the other tests (tests/background.py)."""
    if any(item.originalname == "test_example_blade_row_on_flexible_disk_runs" for item in items):
        return {"example blade_row_on_flexible_disk": EXAMPLE_JOB}
    return {}


def test_example_blade_row_on_flexible_disk_runs():
    """examples/blade_row_on_flexible_disk.py: both paths (control.interconnect and (5-1)-(5-7)) give the same
    poles, and the softer the disk the lower the flutter speed."""
    res = background.result("example blade_row_on_flexible_disk", EXAMPLE_JOB).process
    assert res.returncode == 0, res.stderr[-2000:]
    text = res.stdout
    diff = float(text.split("interconnection vs (5-1)-(5-7): ")[1].split()[0])
    assert diff < 1e-8
    flutter = [float(line.split("flutter at u_bar = ")[1].split(",")[0]) for line in text.splitlines()
               if line.startswith("disk held by")]
    assert len(flutter) == 4 and all(np.diff(flutter) < 0)
