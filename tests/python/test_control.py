# SPDX-License-Identifier: BSD-3-Clause
"""sinew.control from Python: the worked single-joint example, PID, tuning, trajectories, FOC."""
import math
import os as _os

import numpy as np
import pytest

import sinew

ctl = sinew.control


def test_worked_example_numbers():
    cfg = ctl.JointExampleConfig()
    s = ctl.joint_summary(cfg)
    assert s["J_total"] == pytest.approx(1.0, abs=1e-12)
    assert s["Kp"] == pytest.approx(900.0) and s["Kd"] == pytest.approx(53.9)
    assert s["step_torque"] == pytest.approx(900.0)
    assert s["step_motor_torque"] == pytest.approx(9.0)
    assert s["step_current"] == pytest.approx(90.0)
    assert ctl.pd_pole_placement(1.0, 0.1, 30.0, 0.9) == pytest.approx((900.0, 53.9))
    cfg.shape = ctl.Shape.STEP
    step = ctl.run_joint(cfg)
    assert step["peak_command"] == pytest.approx(90.0) and step["peak_current"] == pytest.approx(10.0)
    cfg.shape = ctl.Shape.SCURVE
    shaped = ctl.run_joint(cfg)
    assert shaped["peak_current"] < 10.0 and shaped["time_saturated"] == 0.0
    assert np.abs(shaped["i"]).max() == pytest.approx(shaped["peak_current"])
    assert shaped["q"][-1] == pytest.approx(1.0, abs=1e-3)


def test_pid_limits_and_bad_gains():
    g = ctl.PidGains()
    g.Kp, g.u_max, g.u_min = 10.0, 2.0, -1.0
    pid = ctl.Pid(g, 1e-3)
    assert pid.tick(1.0, 0.0) == 2.0 and pid.saturation == ctl.Saturation.UPPER and pid.saturated
    assert pid.unsaturated == 10.0
    inc = ctl.Pid(g, 1e-3, ctl.PidForm.INCREMENTAL)
    assert inc.tick(0.05, 0.0) == pytest.approx(0.5)
    g.u_min = 5.0
    with pytest.raises(ValueError, match="u_min <= u_max"):
        ctl.Pid(g, 1e-3)


def test_tuning_rules():
    pid = ctl.ziegler_nichols(8.0, 2.0, ctl.ZnRule.PID)
    assert (pid.Kp, pid.Ki, pid.Kd) == pytest.approx((4.8, 4.8, 1.2))
    assert ctl.relay_ultimate_gain(1.0, 0.5) == pytest.approx(8.0 / math.pi)
    with pytest.raises(ValueError):
        ctl.pd_pole_placement(1.0, 10.0, 1.0, 0.5)


def test_joint_plant_with_current_limit():
    plant = ctl.JointPlant(ctl.JointParams())
    for _ in range(1000):
        plant.step_current(50.0, 1e-4)  # clamped to I_max = 10 A: 100 Nm on J_total = 1
    assert plant.v == pytest.approx(0.1 * (100.0 - 0.1 * plant.v) / 1.0, rel=1e-2)


def test_trajectories_honour_limits():
    p = ctl.Profile.scurve(0.0, 1.0, 3.0, 50.0, 2000.0)
    ts = np.linspace(0.0, p.duration, 20001)
    pts = [p.sample(t) for t in ts]
    assert max(abs(s.v) for s in pts) <= 3.0 * (1 + 1e-12)
    assert max(abs(s.a) for s in pts) <= 50.0 * (1 + 1e-12)
    assert max(abs(s.j) for s in pts) <= 2000.0 * (1 + 1e-12)
    assert pts[-1].q == pytest.approx(1.0)
    axes = ctl.synchronize([0.0, 0.0], [1.0, 0.2], [3.0, 3.0], [50.0, 50.0])
    assert axes[0].duration == pytest.approx(axes[1].duration)
    q = ctl.Polynomial.quintic(0, 0, 0, 1, 0, 0, ctl.min_duration_quintic(1.0, 2.0, 5.0, 40.0))
    assert q.sample(q.duration).q == pytest.approx(1.0)
    with pytest.raises(ValueError):
        ctl.Profile.trapezoid(0.0, 1.0, -1.0, 1.0)


def test_foc_and_cascade():
    al, be = ctl.clarke(1.0, -0.5, -0.5)
    assert (al, be) == pytest.approx((1.0, 0.0))
    assert ctl.park(0.0, 2.0, math.pi / 2) == pytest.approx((2.0, 0.0))
    duty, limited = ctl.svpwm(100.0, 0.0, 60.0)
    assert limited and all(0.0 <= d <= 1.0 for d in duty)
    sep = ctl.loop_separation(2000.0, 200.0, 30.0)
    assert sep.separated and sep.in_band
    r = ctl.run_cascade(ctl.CascadeConfig(), ctl.Profile.scurve(0.0, 1.0, 3.0, 50.0, 2000.0), 0.8)
    assert r["peak_current"] < 10.0 and r["max_tracking_error"] < 0.01
    assert len(r["t"]) == len(r["iq"]) > 100


def test_joint_space_controller_gravity_compensation():
    import os as _os
    m = sinew.load_urdf(_os.path.join(_os.environ.get("SINEW_MODELS_DIR", "models"), "ur5_robot.urdf"))
    d = sinew.Data(m)
    q = sinew.random_configuration(m, 3)
    z = np.zeros(m.nv)
    JS = sinew.control.JointSpaceController
    g = JS(m, JS.Law.GRAVITY_COMPENSATION, z, z)
    np.testing.assert_allclose(g.tick(m, q, z, q, z, z), sinew.generalized_gravity(m, d, q), atol=1e-12)
    K = np.full(m.nv, 100.0)
    imp = JS(m, JS.Law.IMPEDANCE, K, JS.critical_damping(m, q, K))
    q_d = q + 0.01
    np.testing.assert_allclose(imp.tick(m, q, z, q_d, z, z), sinew.generalized_gravity(m, d, q) + K * 0.01, atol=1e-9)


def test_operational_space_controller_decouples():
    import os as _os
    m = sinew.load_urdf(_os.path.join(_os.environ.get("SINEW_MODELS_DIR", "models"), "ur5_robot.urdf"))
    d = sinew.Data(m)
    q = np.array([0.1, -1.0, 1.2, -0.4, 1.0, 0.3])
    z = np.zeros(6)
    sinew.forward_kinematics(m, d, q)
    goal = sinew.frame_placement(m, d, "tool0")
    osc = sinew.control.OperationalSpaceController(m, "tool0", np.full(6, 100.0), np.full(6, 20.0))
    tau = osc.tick(m, q, z, goal, z, np.array([0.5, 0, 0, 0, 0, 0]))
    qdd = sinew.aba(m, d, q, z, tau)
    sinew.forward_kinematics(m, d, q, z, qdd)
    a = sinew.frame_classical_acceleration(m, d, "tool0", sinew.ReferenceFrame.LOCAL_WORLD_ALIGNED)
    np.testing.assert_allclose(a, [0.5, 0, 0, 0, 0, 0], atol=1e-8)


def test_task_impedance_deflects_by_force_over_stiffness_in_the_arm_simulator():
    m = sinew.load_urdf(_os.path.join(_os.environ.get("SINEW_MODELS_DIR", "models"), "ur5_robot.urdf"))
    q0 = np.array([0.1, -1.0, 1.2, -0.4, 1.0, 0.3])
    d = sinew.Data(m)
    sinew.forward_kinematics(m, d, q0)
    goal = sinew.frame_placement(m, d, "tool0")
    K = np.array([500.0, 800, 1000, 40, 50, 60])
    ctl = sinew.control.TaskImpedanceController(
        m, "tool0", sinew.control.TaskImpedanceController.Form.JACOBIAN_TRANSPOSE, sinew.control.Impedance(K, critical=True))
    sim = sinew.control.ArmSimulator(m, 1e-3)
    sim.reset(q0, np.zeros(6))
    F = np.array([10.0, -5, 8, 0.5, -0.3, 0.2])
    sim.set_external_wrench(m, "tool0", F)
    ref = sinew.control.TaskReference(goal)
    for _ in range(3000):
        sim.step(ctl.tick(m, sim.q, sim.v, ref))
    assert ctl.saturated == 0
    # the controller's error is p_d - p (and log3(R_d R^T)): minus the deflection F / K
    np.testing.assert_allclose(-ctl.error, F / K, rtol=0.01)
    with pytest.raises(ValueError):
        ctl.set_gains(sinew.control.Impedance(-K))


def test_critical_damping_matrix_and_admittance_and_hand_guiding():
    D = sinew.control.critical_damping(np.diag([2.0, 3.0]), np.diag([50.0, 12.0]))
    np.testing.assert_allclose(D, np.diag([2 * np.sqrt(100.0), 2 * np.sqrt(36.0)]), rtol=1e-12)
    adm = sinew.control.Admittance(sinew.control.AdmittanceParams(np.ones(6), np.full(6, 20.0), np.full(6, 100.0)), 1e-3)
    for _ in range(5000):
        adm.tick(np.full(6, 2.0))
    np.testing.assert_allclose(adm.offset, np.full(6, 0.02), rtol=1e-6)
    h = sinew.control.HandGuiding()
    assert h.tick(5.0, 1e-3).K[0] == 0.0
    assert h.state == sinew.control.HandGuiding.State.GUIDING
    for _ in range(500):
        h.tick(0.0, 1e-3)
    assert h.state == sinew.control.HandGuiding.State.RETURNING
    s = sinew.control.ImpedanceSchedule.peg_in_hole()
    s.set_phase(sinew.control.TaskPhase.STEADY_CONTACT)
    for _ in range(300):
        g = s.tick(1e-3)
    np.testing.assert_array_equal(g.K, [1500, 1500, 30, 5, 5, 5])
