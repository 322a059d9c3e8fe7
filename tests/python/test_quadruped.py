# SPDX-License-Identifier: BSD-3-Clause
"""sinew.locomotion's quadruped: the gait scheduler's duty factors and offsets measured by stepping,
Raibert's foothold against its closed form, the stance of go2 checked by forward kinematics, the
controller (one tick at rest against the weight, then trotting in sinew's simulator), the trot
scenario's dict and bad input naming the argument."""
import math
import os

import numpy as np
import pytest

import sinew

L = sinew.locomotion
MODELS = os.environ.get("SINEW_MODELS_DIR", "models")
GO2 = os.path.join(MODELS, "go2.urdf")
FEET = ["FL_foot", "FR_foot", "RL_foot", "RR_foot"]
RADIUS = 0.022
G = 9.81


@pytest.fixture(scope="module")
def go2():
    return sinew.load_urdf(GO2, free_flyer=True)


# --- gait scheduler


@pytest.mark.parametrize("name", ["trot", "pace", "bound", "pronk", "walk"])
def test_duty_factors_and_offsets_measured_by_stepping(name):
    g = L.gait_by_name(name)
    s = L.GaitScheduler(g)
    dt, periods = 1e-4, 3
    n = int(round(periods * g.period / dt))
    stance = np.zeros((n, 4), bool)
    phase = np.zeros(n)
    for k in range(n):
        phase[k] = s.phase
        stance[k] = [s.stance(i) for i in range(4)]
        s.advance(dt)
    # the fraction of the time each leg is down is its duty factor
    np.testing.assert_allclose(stance.mean(axis=0), g.duty, atol=2 * dt / g.period)
    for i in range(4):
        # each stance begins at the leg's offset: the phase of the samples where it touches down
        down = np.nonzero(stance[1:, i] & ~stance[:-1, i])[0] + 1
        assert len(down) >= periods - 1
        for k in down:
            d = (phase[k] - g.offset[i]) % 1.0
            assert min(d, 1.0 - d) < 2 * dt / g.period, (name, i, phase[k])
        assert s.stance_time(i) == pytest.approx(g.duty[i] * g.period)
        assert s.swing_time(i) == pytest.approx((1 - g.duty[i]) * g.period)


def test_stance_at_and_time_left_agree_with_stepping():
    g = L.gait_by_name("walk")
    a, b = L.GaitScheduler(g), L.GaitScheduler(g)
    a.advance(0.123), b.advance(0.123)
    dt, ahead, checked = 1e-4, 0.0, 0
    for t in np.arange(0.0, 1.2, 0.0371):
        while ahead < t:
            b.advance(dt)
            ahead += dt
        for i in range(4):
            if 1e-3 < b.progress(i) < 1 - 1e-3:  # away from a touch-down or a lift-off
                assert a.stance_at(i, ahead) == b.stance(i), (t, i)
                checked += 1
    assert checked > 100
    # time_left: stepping that long ends the current stance or swing (and a bit less does not)
    for i in range(4):
        c = L.GaitScheduler(g)
        c.advance(0.123)
        now, left = c.stance(i), c.time_left(i)
        assert 0 < left <= (c.stance_time(i) if now else c.swing_time(i)) + 1e-12
        c.advance(left - 1e-6)
        assert c.stance(i) == now
        c.advance(2e-6)
        assert c.stance(i) != now


def test_a_requested_gait_starts_at_the_wrap():
    s = L.GaitScheduler("trot")
    s.advance(0.1)
    s.request("pace")
    assert s.switch_pending and s.gait.name == "trot"
    s.advance(0.3 - 0.1 - 1e-3)
    assert s.gait.name == "trot"
    s.advance(2e-3)
    assert s.gait.name == "pace" and not s.switch_pending and s.phase < 0.01
    # from stand, at once; standing: every leg down, time_left infinite
    st = L.GaitScheduler(L.gait_by_name("stand"))
    assert st.gait.standing() and all(st.stance(i) for i in range(4)) and math.isinf(st.time_left(0))
    st.request("trot")
    st.advance(1e-3)
    assert st.gait.name == "trot"


def test_custom_gait_and_bad_gaits():
    g = L.Gait(name="limp", period=0.4, offset=[0, 0.5, 0.5, 0], duty=[0.7, 0.5, 0.5, 0.7])
    s = L.GaitScheduler(g)
    assert s.stance_time(0) == pytest.approx(0.28) and s.swing_time(1) == pytest.approx(0.2)
    with pytest.raises(ValueError, match="gait 'gallop' is unknown"):
        L.gait_by_name("gallop")
    with pytest.raises(ValueError, match="period"):
        L.Gait(period=0.0)
    with pytest.raises(ValueError, match=r"duty\[2\]"):
        L.Gait(duty=[1, 1, 0, 1])
    with pytest.raises(ValueError, match=r"offset\[1\]"):
        L.Gait(offset=[0, 1.0, 0, 0], duty=[0.5] * 4)
    with pytest.raises(ValueError, match="leg"):
        s.stance(4)
    assert L.gait_names() == "stand, trot, pace, bound, pronk, walk"


# --- footholds


def raibert(hip, v, v_cmd, wz, T, h, g=G, k=None):
    k = math.sqrt(h / g) if k is None else k
    p = np.array(hip[:2]) + np.array(v[:2]) * T / 2 + k * (np.array(v[:2]) - np.array(v_cmd[:2]))
    vxw = np.cross([v[0], v[1], 0.0], [0.0, 0.0, wz])
    return p + (h / g) * vxw[:2]


def test_raibert_foothold_is_its_closed_form():
    rng = np.random.default_rng(7)
    for _ in range(50):
        hip, v, v_cmd = rng.uniform(-1, 1, 3), rng.uniform(-0.5, 0.5, 3), rng.uniform(-0.5, 0.5, 3)
        wz, T, h = rng.uniform(-1, 1), rng.uniform(0.1, 0.3), rng.uniform(0.2, 0.4)
        o = L.FootholdOptions(height=h, max_offset=10.0)
        np.testing.assert_allclose(L.raibert_foothold(hip, v, v_cmd, wz, T, o), raibert(hip, v, v_cmd, wz, T, h), atol=1e-12)
        o.gain = 0.05
        np.testing.assert_allclose(L.raibert_foothold(hip, v, v_cmd, wz, T, o), raibert(hip, v, v_cmd, wz, T, h, k=0.05),
                                   atol=1e-12)


def test_raibert_foothold_is_clipped_to_the_reach():
    hip, v, v_cmd = np.array([0.2, 0.1, 0.0]), np.array([2.0, 1.0, 0.0]), np.zeros(3)
    o = L.FootholdOptions(height=0.3, max_offset=0.15)
    p = L.raibert_foothold(hip, v, v_cmd, 0.0, 0.2, o)
    free = raibert(hip, v, v_cmd, 0.0, 0.2, 0.3) - hip[:2]
    assert np.linalg.norm(p - hip[:2]) == pytest.approx(0.15)
    np.testing.assert_allclose((p - hip[:2]) / 0.15, free / np.linalg.norm(free), atol=1e-12)


# --- stance and torques


def test_go2_stance_puts_the_feet_on_the_ground(go2):
    h = 0.28
    q = L.quadruped_stance(go2, FEET, h, RADIUS)
    assert q.shape == (go2.nq,)
    d = sinew.Data(go2)
    sinew.forward_kinematics(go2, d, q)
    feet = np.array([sinew.frame_placement(go2, d, f).translation for f in FEET])
    np.testing.assert_allclose(feet[:, 2], RADIUS, atol=1e-3)  # the foot centres one radius above z = 0
    assert q[2] == pytest.approx(h) and abs(q[0]) < 1e-12 and abs(q[1]) < 1e-12
    np.testing.assert_allclose(q[3:7], [0, 0, 0, 1], atol=1e-12)  # level base
    com = sinew.center_of_mass(go2, d, q)
    np.testing.assert_allclose(com[:2], feet[:, :2].mean(axis=0), atol=2e-3)  # the CoM over the feet's centre
    assert feet[0, 0] > 0 and feet[2, 0] < 0 and feet[0, 1] > 0 and feet[1, 1] < 0  # FL FR RL RR where they belong
    j = slice(7, go2.nq)
    assert np.all(q[j] >= go2.lower_position_limit[j] - 1e-9) and np.all(q[j] <= go2.upper_position_limit[j] + 1e-9)
    L.check_quadruped_torques(go2, q, FEET)  # go2 holds its weight
    with pytest.raises(ValueError, match="height"):
        L.quadruped_stance(go2, FEET, 2.0, RADIUS)


def test_weak_joints_are_refused(go2):
    q = L.quadruped_stance(go2, FEET, 0.28, RADIUS)
    urdf = open(GO2).read().replace('effort="23.7"', 'effort="0.5"').replace('effort="45.43"', 'effort="0.5"')
    if urdf == open(GO2).read():
        pytest.skip("go2.urdf's effort limits are not the ones this test rewrites")
    weak = sinew.load_urdf_string(urdf, free_flyer=True)
    with pytest.raises(ValueError, match="joint '.*' needs"):
        L.check_quadruped_torques(weak, q, FEET)


# --- controller


def controller(model, gait="stand", h=0.30, **opts):
    q0 = L.quadruped_stance(model, FEET, h, RADIUS)
    o = L.QuadrupedOptions()
    o.feet, o.foot_radius = FEET, RADIUS
    for k, v in opts.items():
        setattr(o, k, v)
    return q0, L.QuadrupedController(model, q0, 0.0, gait, o)


def test_one_tick_at_rest_carries_the_weight(go2):
    q0, c = controller(go2)
    assert c.mass == pytest.approx(go2.total_mass())
    w = c.mass * G
    status = c.compute(q0, np.zeros(go2.nv), [w / 4] * 4)
    assert status == sinew.wbc.Status.Optimal
    tau = c.tau
    assert tau.shape == (go2.nv - 6,) and np.all(np.isfinite(tau)) and np.abs(tau).max() > 0.1
    assert c.diagnostics.mpc_solved and c.diagnostics.mpc_solves == 1
    assert all(s == L.LegState.Stance for s in c.leg_states)
    # the MPC's forces are those of a ConvexMpc solved independently on the same rigid body: the
    # composite mass and inertia, the CoM held where it is, the four contact points (one foot
    # radius below the foot frames) relative to the CoM over the whole horizon
    d = sinew.Data(go2)
    com = sinew.center_of_mass(go2, d, q0)
    sinew.forward_kinematics(go2, d, q0)
    o = L.QuadrupedOptions().mpc
    mpc = L.ConvexMpc(c.mass, c.body_inertia, 4, o)
    x0 = L.SrbState(position=com)
    for k in range(o.horizon):
        mpc.set_reference(k, x0.vector())
        for i, f in enumerate(FEET):
            p = sinew.frame_placement(go2, d, f).translation - [0, 0, RADIUS]
            mpc.set_contact(k, i, True), mpc.set_foot(k, i, p - com)
    assert mpc.solve(x0) == L.MpcStatus.Optimal
    np.testing.assert_allclose(c.mpc_forces, [mpc.force(0, i) for i in range(4)], atol=1e-6 * w)
    # (with the published weights the plan lets the body sag over the horizon: its first force is
    # above the weight, docs/mpc.md) and the WBC follows it, every foot pushing
    assert c.mpc_forces[:, 2].sum() > 0.9 * w
    assert c.wbc_forces[:, 2].sum() == pytest.approx(c.mpc_forces[:, 2].sum(), rel=0.05)
    assert np.all(c.wbc_forces[:, 2] > 0.15 * w)
    # a stance leg's foothold is its contact point: the foot on the ground
    for i, f in enumerate(FEET):
        np.testing.assert_allclose(c.foothold(i)[:2], sinew.frame_placement(go2, d, f).translation[:2], atol=1e-6)
        assert c.foothold(i)[2] == pytest.approx(0.0, abs=1e-9)
    np.testing.assert_allclose(c.body_inertia, c.body_inertia.T, atol=1e-12)
    assert np.all(np.linalg.eigvalsh(c.body_inertia) > 0)
    assert 0.1 < c.reach < 0.6
    # max_speed: the stance foot travel v T_st within 1.2 reach
    trot = L.gait_by_name("trot")
    assert c.max_speed("trot") == pytest.approx(1.2 * c.reach / (trot.duty[0] * trot.period), rel=1e-9)
    with pytest.raises(ValueError, match="q must have"):
        c.compute(q0[:-1], np.zeros(go2.nv), [w / 4] * 4)
    with pytest.raises(ValueError, match="leg"):
        c.mpc_force(-1)


def test_options_reach_the_controller_and_bad_options_are_named(go2):
    o = L.QuadrupedOptions()
    o.mpc.horizon = 7
    assert o.mpc.horizon == 7  # the nested ConvexMpcOptions is the one the options hold
    o.feet = FEET
    assert o.feet == FEET
    q0 = L.quadruped_stance(go2, FEET, 0.3, RADIUS)
    c = L.QuadrupedController(go2, q0, 0.0, "stand", o)
    c.compute(q0, np.zeros(go2.nv), [40.0] * 4)
    assert c.diagnostics.mpc_solved
    o.mpc_every = 0
    with pytest.raises(ValueError, match="mpc_every"):
        L.QuadrupedController(go2, q0, 0.0, "stand", o)
    o.mpc_every, o.mu = 10, 3.0
    with pytest.raises(ValueError, match="mu"):
        L.QuadrupedController(go2, q0, 0.0, "stand", o)
    o.mu = 0.6
    o.feet = ["FL_foot", "FR_foot", "RL_foot", "FL_foot"]
    with pytest.raises(ValueError, match="named twice"):
        L.QuadrupedController(go2, q0, 0.0, "stand", o)


def test_the_controller_keeps_its_model_alive():
    m = sinew.load_urdf(GO2, free_flyer=True)
    q0, c = controller(m)
    del m
    import gc
    gc.collect()
    c.compute(q0, np.zeros(q0.size - 1), [40.0] * 4)
    assert np.all(np.isfinite(c.tau))


def foot_forces(sim, leg_geoms):
    f = [0.0] * 4
    for ct in sim.contacts:
        for g in (ct["geom_a"], ct["geom_b"]):
            if g in leg_geoms:
                f[leg_geoms[g]] += abs(ct["force"][2])
    return f


def test_trots_in_sinews_simulator(go2):
    """The controller in the Python simulator: the sensed forces are the contacts on each lower leg
    (its calf and foot collision geoms), the torques go to the joints. It stands, then trots at
    0.3 m/s; the measured speed over the last half second is the command's."""
    h = 0.30
    q0, c = controller(go2, h=h)
    scene = sinew.sim.scene_from_urdf(GO2, free_flyer=True)
    assert scene.nq == go2.nq and scene.nv == go2.nv
    scene.q0, scene.v0 = q0, np.zeros(go2.nv)
    sim = sinew.sim.Simulator(scene)
    names = scene.geom_names
    legs = {g: i for g, n in enumerate(names) for i, f in enumerate(FEET) if n.startswith(f[:2] + "_calf") or n.startswith(f)}
    assert sorted(set(legs.values())) == [0, 1, 2, 3]
    speed, x = 0.3, []
    for k in range(2000):
        if k == 300:
            c.request_gait("trot")
        c.set_command([speed * min(1.0, max(0, k - 300) / 500), 0.0, 0.0])
        c.compute(sim.q, sim.v, foot_forces(sim, legs))
        sim.joint_torque = np.concatenate([np.zeros(6), c.tau])
        assert sim.step() == "running"
        assert sim.q[2] > 0.8 * h  # never sags or falls
        x.append(sim.q[0])
    v = (x[-1] - x[-501]) / 0.5
    assert v == pytest.approx(speed, abs=0.05)
    assert abs(sim.q[1]) < 0.05
    assert c.diagnostics.touchdowns >= 15 and c.gait.gait.name == "trot"


# --- the trot scenario


@pytest.fixture(scope="module")
def trotted():
    return L.trot(robot="go2", speed=(0.5, 0, 0), duration=3)


def test_trot_tracks_the_command(trotted):
    r = trotted
    keys = {"robot", "success", "fell", "gait", "mean_velocity", "velocity_error", "commanded", "distance", "mpc_us_p50",
            "mpc_us_p99", "wbc_us_p50", "wbc_us_p99", "horizon_shortened", "mpc_fallbacks", "wbc_fallbacks", "touchdowns",
            "early_contacts", "late_contacts", "torque_ratio_max", "mass", "height", "max_speed", "duration", "message",
            "outputs"}
    assert keys <= set(r)
    assert r["success"] and not r["fell"], r["message"]
    assert r["velocity_error"] < 0.1 and r["gait"] == "trot"
    np.testing.assert_allclose(r["commanded"], [0.5, 0, 0])
    # velocity_error is the largest component of mean_velocity - commanded
    assert r["velocity_error"] == pytest.approx(np.abs(r["mean_velocity"] - r["commanded"]).max())
    # 0.5 s standing, the 1 s ramp to 0.5 m/s, then 2 s at it: 0.25 + 1.0 m, give or take the gait's sway
    assert r["distance"][0] == pytest.approx(1.25, abs=0.15)
    assert r["duration"] == pytest.approx(3.5)
    assert r["mass"] == pytest.approx(sinew.load_urdf(GO2, free_flyer=True).total_mass())
    assert 0 < r["mpc_us_p50"] <= r["mpc_us_p99"] and 0 < r["wbc_us_p50"] <= r["wbc_us_p99"]
    assert r["touchdowns"] > 0 and 0 < r["torque_ratio_max"] < 1
    assert r["outputs"] == [] and len(r["t"]) == 0  # nothing recorded without out=


def test_trot_tolerance_and_progress():
    seen = []
    r = L.trot(speed=(0.3, 0, 0), duration=1.5, tolerance=0.0, progress=seen.append)
    assert not r["fell"] and not r["success"]  # a zero tolerance is never met
    assert r["message"].startswith("missed the command") and r["velocity_error"] > 0
    assert seen == sorted(seen) and seen[-1] == pytest.approx(1.0) and len(seen) > 10

    def stop(f):
        if f > 0.2:
            raise KeyboardInterrupt("stopped")

    with pytest.raises(KeyboardInterrupt, match="stopped"):
        L.trot(speed=(0.3, 0, 0), duration=1.5, progress=stop)


def test_trot_segments_and_outputs(tmp_path):
    r = L.trot(segments=[{"gait": "trot", "speed": (0.3, 0, 0), "duration": 1.5}, ("pace", (0.3, 0, 0), 1.5)],
               out=str(tmp_path))
    assert not r["fell"] and r["gait"] == "pace", r["message"]
    n = len(r["t"])
    assert n == pytest.approx(350, abs=2)  # every 10 ms of 3.5 s
    assert r["com"].shape == (n, 3) and r["stance"].shape == (n, 4) and r["footholds"].shape == (n, 4, 3)
    assert r["stance"].dtype == bool and r["stance"].any() and not r["stance"].all()
    for name in ("report.html", "replay.html"):
        p = tmp_path / name
        assert p.exists() and p.stat().st_size > 1000
    assert len(r["outputs"]) == 2


@pytest.mark.parametrize("kwargs, name", [
    (dict(gait="gallop"), "gait"),
    (dict(feet=["FL_foot", "FR_foot", "RL_foot", "XX_foot"]), "feet"),
    (dict(feet=["FL_foot", "FR_foot", "RL_foot"]), "feet"),
    (dict(height=2.0), "height"),
    (dict(speed=(5.0, 0, 0)), "speed"),
    (dict(speed=(1.0, 2.0)), "speed"),
    (dict(duration=0.0), "duration"),
    (dict(use_mpc=False, use_wbc=False), "use_mpc"),
    (dict(horizon=1), "horizon"),
    (dict(segments=[("trot", (0.3, 0, 0), 1.0)], gait="pace"), "segments"),
])
def test_trot_bad_input_names_the_argument(kwargs, name):
    with pytest.raises(ValueError) as e:
        L.trot(**{**({"duration": 0.5} if "segments" not in kwargs else {}), **kwargs})
    msg = str(e.value)
    assert name in msg and "--" not in msg, msg


def test_trot_releases_the_gil():
    """Another Python thread runs while the scenario does (it would wait out the whole run if the GIL
    were held)."""
    import threading
    import time

    done = []
    th = threading.Thread(target=lambda: done.append(L.trot(speed=(0.3, 0, 0), duration=2.0)))
    ticks = 0
    th.start()
    while th.is_alive():
        ticks += 1
        time.sleep(1e-3)
    th.join()
    assert done and not done[0]["fell"]
    assert ticks > 10
