# SPDX-License-Identifier: BSD-3-Clause
"""sinew.locomotion: the LIP and its DCM tracking, footsteps, the walking pattern, step adjustment and
the DCM push scenarios (acceptance 2 and 3 of issue 16)."""
import math

import numpy as np
import pytest

import sinew

L = sinew.locomotion


def test_standing_push_settles():
    r = L.dcm_push()
    assert r["success"] and not r["fell"]
    assert r["dcm_error_final"] < 0.005 and r["settle_time"] <= 3.0 and r["overshoots"] <= 1
    assert 0.5 <= r["max_zmp_fraction"] <= 0.9


def test_walking_push_with_and_without_step_adjustment():
    r = L.dcm_push(walking=True)
    assert not r["fell"] and r["steps_adjusted"] >= 1 and r["force"] == 150.0
    r = L.dcm_push(walking=True, step_adjustment=False)
    assert r["fell"] and r["steps_adjusted"] == 0
    r = L.dcm_push(walking=True, direction=[1.0, 0.0], phase=0.8)
    assert not r["fell"]


def test_bad_input_raises_naming_the_argument():
    with pytest.raises(ValueError, match="force"):
        L.dcm_push(force=-1.0)
    with pytest.raises(ValueError, match="duration"):
        L.dcm_push(duration=float("nan"))
    with pytest.raises(ValueError, match="height"):
        L.dcm_push(height=0.0)
    with pytest.raises(ValueError, match="time"):
        L.dcm_push(walking=True, time=1e3)


def test_tracked_lip_follows_a_planned_reference():
    w = L.lip_omega(0.78)
    assert w == pytest.approx(math.sqrt(9.81 / 0.78))
    plan = L.DcmPlanner(omega=w, capacity=8)
    plan.reset(t0=0.0, p0=[0.0, 0.0])
    plan.append(duration=1.0, p_end=[0.1, 0.0])
    plan.append(duration=1.0, p_end=[0.1, 0.0])
    plan.plan()
    tracker = L.DcmTracker(omega=w, gains=L.DcmGains(kp=5.0, ki=10.0))
    s = L.LipState(x=plan.sample(0.0).dcm)
    for k in range(3000):
        ref = plan.sample(k * 1e-3)
        p = tracker.compute(dcm=s.dcm(w), dcm_ref=ref.dcm, zmp_ref=ref.zmp, dt=1e-3)
        s = L.lip_step(state=s, zmp=p, omega=w, dt=1e-3)
    assert np.allclose(s.x, [0.1, 0.0], atol=1e-3) and np.linalg.norm(s.v) < 1e-3


def test_footsteps_pattern_and_adjustment():
    steps = L.plan_footsteps(left=[0, 0.1, 0], right=[0, -0.1, 0], command=[0.28, 0, 0], steps=6)
    assert len(steps) == 6 and steps[0].side == L.Side.Left
    assert steps[0].pose[0] == pytest.approx(0.196)
    left, right = sinew.SE3(), sinew.SE3()
    left.translation = np.array([0, 0.1, 0.0])
    right.translation = np.array([0, -0.1, 0.0])
    walk = L.WalkingPattern(left=left, right=right, p_start=[0, 0], steps=steps, omega=L.lip_omega(0.78))
    t = walk.lift_time(1) + 0.1
    sample = walk.sample(t)
    assert sample.swinging and sample.step == 1 and sample.contact == (True, False)
    # a DCM 5 cm off the reference toward the right step, the ZMP 2 cm off (saturated): the error
    # grows and the swinging step moves that way
    dcm = sample.ref.dcm + np.array([0.0, -0.05])
    zmp = sample.ref.zmp + np.array([0.0, -0.02])
    before = walk.steps[1].pose.copy()
    a = L.adjust_footstep(pattern=walk, t=t, dcm=dcm, zmp=zmp)
    assert a["moved"] and a["step"] == 1 and a["shift"][1] < -0.01
    assert walk.steps[1].pose[1] < before[1] - 0.01
    assert walk.steps[2].pose[1] == pytest.approx(steps[2].pose[1] + a["shift"][1])  # the later steps follow
