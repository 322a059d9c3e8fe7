# SPDX-License-Identifier: BSD-3-Clause
"""The `sinew` command: JSON fields scripts rely on, human output, one-line errors."""
import glob
import json
import os
import subprocess

import numpy as np
import pytest

CLI = os.environ["SINEW_CLI"]
MODELS = os.environ["SINEW_MODELS_DIR"]
BUNDLED = sorted(glob.glob(os.path.join(MODELS, "*.urdf")))


def run(*args, check=True):
    p = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=120)
    if check:
        assert p.returncode == 0, p.stderr
    return p


@pytest.mark.parametrize("path", BUNDLED, ids=os.path.basename)
@pytest.mark.parametrize("ff", [False, True])
def test_info_json_every_model(path, ff):
    args = ["info", path, "--json"] + (["--free-flyer"] if ff else [])
    info = json.loads(run(*args).stdout)
    assert info["nq"] == sum(j["nq"] for j in info["joints"])
    assert info["nv"] == sum(j["nv"] for j in info["joints"])
    assert info["mass"] > 0
    names = [j["name"] for j in info["joints"]]
    for j in info["joints"]:
        assert set(j) >= {"name", "type", "parent", "nq", "nv", "lower", "upper"}
        assert len(j["lower"]) == j["nq"] and len(j["upper"]) == j["nq"]
        assert j["parent"] == "universe" or j["parent"] in names
    # joints are in q order
    assert [j["idx_q"] for j in info["joints"]] == list(np.cumsum([0] + [j["nq"] for j in info["joints"]])[:-1])
    assert "universe" in info["frames"]
    if ff:
        assert info["joints"][0]["type"] == "free_flyer" and info["joints"][0]["nq"] == 7


@pytest.mark.parametrize("path", BUNDLED, ids=os.path.basename)
def test_fk_json_every_model(path):
    info = json.loads(run("info", path, "--json", "--free-flyer").stdout)
    q = np.zeros(info["nq"])
    q[6] = 1.0  # identity quaternion (x, y, z, w)
    out = json.loads(run("fk", path, "--free-flyer", "--json", "--q", *map(str, q)).stdout)
    assert len(out["frames"]) == len(info["frames"])
    for f in out["frames"]:
        R = np.array(f["rotation"])
        np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
        x, y, z, w = f["quaternion"]
        assert abs(x * x + y * y + z * z + w * w - 1) < 1e-12
        assert len(f["translation"]) == 3


def test_fk_matches_python_module():
    import sinew
    path = os.path.join(MODELS, "ur5_robot.urdf")
    q = [0.1, -0.5, 0.7, -1.1, 0.3, 0.9]
    out = json.loads(run("fk", path, "--q", ",".join(map(str, q)), "--frame", "tool0", "--json").stdout)
    assert [f["name"] for f in out["frames"]] == ["tool0"]
    m = sinew.load_urdf(path)
    d = sinew.Data(m)
    sinew.forward_kinematics(m, d, np.array(q))
    M = sinew.frame_placement(m, d, "tool0")
    np.testing.assert_allclose(out["frames"][0]["translation"], M.translation, atol=1e-12)
    np.testing.assert_allclose(out["frames"][0]["rotation"], M.rotation, atol=1e-12)
    R = sinew.matrix_from_quaternion(np.array(out["frames"][0]["quaternion"]))
    np.testing.assert_allclose(R, M.rotation, atol=1e-12)


def test_bundled_names_and_human_output():
    p = run("info", "ur5")
    assert "shoulder_pan_joint" in p.stdout and "nq = 6" in p.stdout and "total mass" in p.stdout
    p = run("fk", "panda", "--frame", "panda_hand")
    assert "panda_hand" in p.stdout and "neutral" in p.stdout


@pytest.mark.parametrize("args,needle", [
    (["fk", "ur5", "--q", "0", "1"], "nq = 6"),
    (["fk", "ur5", "--frame", "nope"], "unknown frame 'nope'"),
    (["info", "/nonexistent.urdf"], "neither a file nor a bundled model"),
    (["fk", "ur5", "--q", "0", "0", "0", "0", "0", "nan"], "not a finite number"),
    (["fk", "solo12", "--free-flyer", "--q"] + ["0"] * 19, "quaternion"),
    (["dyn", "ur5", "--v", "1", "2"], "nv = 6"),
    (["dyn", "panda", "--tau", "0", "0", "0", "0", "0", "0", "0", "0", "inf"], "not a finite number"),
])
def test_errors_are_one_line_and_nonzero(args, needle):
    p = run(*args, check=False)
    assert p.returncode != 0
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1, p.stderr
    assert needle in lines[0]


def test_bad_file_names_the_element(tmp_path):
    bad = tmp_path / "bad.urdf"
    bad.write_text('<robot name="r"><link name="a"/><link name="b"><inertial><mass value="-2"/>'
                   '<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>'
                   '<joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint></robot>')
    p = run("info", str(bad), check=False)
    assert p.returncode == 1
    assert str(bad) in p.stderr and "link 'b' <inertial>" in p.stderr and "negative" in p.stderr


def test_strict_refuses_talos_inertia():
    assert run("info", "talos_reduced", "--json").returncode == 0
    p = run("info", "talos_reduced", "--strict", check=False)
    assert p.returncode == 1 and "triangle inequality" in p.stderr


def test_bench_dyn_json():
    # tiny run time; only the fields and the rows are checked, never the timings
    p = run("bench", "dyn", "ur5", "--json", "--seconds", "0.005", check=False)
    if p.returncode != 0 and "built without the benchmarks" in p.stderr:
        pytest.skip("built without benchmarks")
    assert p.returncode == 0, p.stderr
    out = json.loads(p.stdout)
    assert out["free_flyer"] is False
    rows = {r["algorithm"]: r for r in out["rows"]}
    assert {"rnea", "nle", "gravity", "crba", "cholesky_solve", "minverse", "aba", "centroidal",
            "rnea_derivatives", "aba_derivatives"} <= set(rows)
    for r in rows.values():
        assert set(r) >= {"algorithm", "sinew_ns", "kdl_ns", "mujoco_ns"}
        assert r["sinew_ns"] > 0
    # KDL and MuJoCo run where they have the call, null elsewhere
    assert rows["rnea"]["kdl_ns"] > 0 and rows["rnea"]["mujoco_ns"] > 0
    assert rows["aba"]["kdl_ns"] > 0 and rows["aba"]["mujoco_ns"] > 0
    assert rows["gravity"]["mujoco_ns"] is None
    assert rows["minverse"]["kdl_ns"] is None and rows["minverse"]["mujoco_ns"] is None


def test_bench_dyn_free_flyer_json_has_no_kdl():
    p = run("bench", "dyn", "solo12", "--free-flyer", "--json", "--seconds", "0.005", check=False)
    if p.returncode != 0 and "built without the benchmarks" in p.stderr:
        pytest.skip("built without benchmarks")
    assert p.returncode == 0, p.stderr
    out = json.loads(p.stdout)
    assert out["free_flyer"] is True
    for r in out["rows"]:
        assert r["kdl_ns"] is None and r["sinew_ns"] > 0
    assert {r["algorithm"] for r in out["rows"] if r["mujoco_ns"] is not None} == {"rnea", "nle", "crba", "cholesky_solve", "aba"}


def test_bench_dyn_rejects_bad_seconds():
    p = run("bench", "dyn", "ur5", "--seconds", "0", check=False)
    assert p.returncode != 0


def test_bench_kin_json():
    p = run("bench", "kin", "ur5", "--json", "--seconds", "0.02", check=False)
    if p.returncode != 0 and "built without the benchmarks" in p.stderr:
        pytest.skip("built without benchmarks")
    assert p.returncode == 0, p.stderr
    rows = json.loads(p.stdout)["rows"]
    assert {"fk_placements", "frame_jacobian"} <= {r["algorithm"] for r in rows}
    for r in rows:
        assert set(r) >= {"algorithm", "sinew_ns", "kdl_ns", "mujoco_ns"}
        assert r["sinew_ns"] > 0


@pytest.mark.parametrize("name,ff", [("ur5", False), ("solo12", True)])
def test_dyn_json_matches_python_module(name, ff):
    import sinew
    extra = ["--free-flyer"] if ff else []
    info = json.loads(run("info", name, "--json", *extra).stdout)
    nq, nv = info["nq"], info["nv"]
    rng = np.random.default_rng(4)
    m = sinew.load_urdf(os.path.join(MODELS, {"ur5": "ur5_robot.urdf", "solo12": "solo12.urdf"}[name]), free_flyer=ff)
    q = sinew.random_configuration(m, 9)
    v, a, tau = (rng.uniform(-1, 1, nv) for _ in range(3))
    fmt = lambda x: [repr(float(t)) for t in x]
    out = json.loads(run("dyn", name, *extra, "--json", "--q", *fmt(q), "--v", *fmt(v), "--a", *fmt(a),
                         "--tau", *fmt(tau)).stdout)
    d = sinew.Data(m)
    np.testing.assert_allclose(out["tau"], sinew.rnea(m, d, q, v, a), atol=1e-12)
    M = np.array(out["M"])
    assert M.shape == (nv, nv)
    np.testing.assert_allclose(M, sinew.crba(m, d, q), atol=1e-12)
    np.testing.assert_allclose(out["h"], sinew.nonlinear_effects(m, d, q, v), atol=1e-12)
    np.testing.assert_allclose(out["g"], sinew.generalized_gravity(m, d, q), atol=1e-12)
    np.testing.assert_allclose(out["qdd"], sinew.aba(m, d, q, v, tau), atol=1e-10)
    assert "qdd" not in json.loads(run("dyn", name, *extra, "--json").stdout)
    human = run("dyn", name, *extra).stdout
    assert "M(q) qdd + h(q, v) = tau" in human and "tau" in human


def test_joint_example_json_and_csv(tmp_path):
    csv = tmp_path / "joint.csv"
    out = json.loads(run("joint", "--example", "--json", "--csv", str(csv)).stdout)
    assert out["J_total"] == pytest.approx(1.0, abs=1e-12)
    assert out["Kp"] == pytest.approx(900.0, abs=1e-9) and out["Kd"] == pytest.approx(53.9, abs=1e-9)
    assert out["omega_n"] == 30 and out["zeta"] == 0.9
    assert out["step_torque"] == pytest.approx(900.0) and out["step_motor_torque"] == pytest.approx(9.0)
    assert out["step_current"] == pytest.approx(90.0) and out["step_current"] > out["I_max"] == 10
    shaped = out["shaped"]
    for k in ("peak_current", "rise_time", "overshoot", "settling_time", "time_saturated"):
        assert k in shaped
    assert shaped["peak_current"] < out["I_max"] and shaped["time_saturated"] == 0
    assert out["step"]["time_saturated"] > 0 and out["step"]["peak_current"] == pytest.approx(10.0)
    rows = np.loadtxt(csv, delimiter=",", skiprows=1)
    assert rows.shape[1] == 6 and rows.shape[0] > 400
    assert np.abs(rows[:, 5]).max() == pytest.approx(shaped["peak_current"])
    assert rows[-1, 2] == pytest.approx(1.0, abs=1e-3)
    cas = out["cascade"]  # the same reference through PMSM + FOC current PI, velocity PI, position P
    assert cas["peak_current"] < out["I_max"] and cas["time_current_limited"] == 0
    assert cas["max_tracking_error"] < 0.01 and abs(cas["final_error"]) < 1e-3
    assert cas["rates_hz"] == [20000, 2000, 200] and cas["separation_in_5_to_10"]
    human = run("joint", "--example").stdout
    assert "cascade (PMSM + FOC" in human
    assert "Kp = J w_n^2 = 900" in human and "90 A (over I_max = 10 A)" in human


def test_joint_options_change_the_example():
    out = json.loads(run("joint", "--json", "--gear", "50", "--shape", "trapezoid", "--wn", "20").stdout)
    assert out["J_total"] == pytest.approx(0.5 + 50 ** 2 * 5e-5)
    assert out["Kp"] == pytest.approx(out["J_total"] * 400)
    assert out["shaped"]["shape"] == "trapezoid" and out["params"]["N"] == 50
    p = run("joint", "--velocity-bw", "900", check=False)  # current loop only 2.2x the velocity loop
    assert p.returncode == 1 and "5 times" in p.stderr
    p = run("joint", "--shape", "sine", check=False)
    assert p.returncode == 1 and p.stderr.count("\n") == 1 and "sine" in p.stderr


def test_ik_json_round_trip():
    q = [0.3, -1.2, 1.4, -0.5, 1.2, 0.2]
    f = json.loads(run("fk", "ur5", "--frame", "tool0", "--json", "--q", *map(str, q)).stdout)["frames"][0]
    out = json.loads(run("ik", "ur5", "--tip", "tool0", "--json", "--budget-ms", "10000", "--target",
                         *map(repr, f["translation"] + f["quaternion"])).stdout)
    assert out["converged"] and out["status"] == "converged" and out["error"] < 1e-5
    back = json.loads(run("fk", "ur5", "--frame", "tool0", "--json", "--q", *map(repr, out["q"])).stdout)["frames"][0]
    np.testing.assert_allclose(back["translation"], f["translation"], atol=1e-5)
    far = run("ik", "ur5", "--tip", "tool0", "--mode", "position", "--target", "3", "0", "0", "--budget-ms", "2", check=False)
    assert far.returncode != 0 and "not converged" in far.stderr


def test_bench_ik_json():
    p = run("bench", "ik", "ur5", "--base", "base_link", "--tip", "tool0", "--n", "20", "--timeout-ms", "1", "--json",
            check=False)
    if "built without the benchmarks" in p.stderr:
        pytest.skip("benchmarks not built")
    assert p.returncode == 0, p.stderr
    out = json.loads(p.stdout)
    names = [s["name"] for s in out["solvers"]]
    assert names == ["sinew_lm", "sinew_dls", "sinew_sqp", "sinew_race", "sinew_race_1t", "sinew_analytic", "kdl_nr_jl", "kdl_lma"]
    for s in out["solvers"]:
        assert set(s) >= {"name", "success_rate", "mean_us", "median_us", "p99_us", "max_error"}
        assert 0.0 <= s["success_rate"] <= 1.0


def test_workspace_json_and_files(tmp_path):
    ply, csv = tmp_path / "w.ply", tmp_path / "w.csv"
    out = json.loads(run("workspace", "ur5", "--tip", "tool0", "--samples", "20000", "--voxel", "0.1", "--json",
                         "--ply", str(ply), "--csv", str(csv)).stdout)
    assert out["volume"] > 0 and out["dexterous_volume"] <= out["volume"]
    assert out["convergence"][-1]["samples"] == 20000
    assert ply.read_text().startswith("ply") and csv.read_text().startswith("x,y,z")
    # UR5 reach is about 0.95 m from the shoulder: the box stays within about a metre
    assert max(abs(x) for x in out["lower"] + out["upper"]) < 1.2


def test_singularity_path_json():
    q0 = ["0", "-1.2", "1.4", "-0.5", "1.2", "0.2"]
    q1 = ["0", "-1.2", "0", "-0.5", "1.2", "0.2"]
    out = json.loads(run("singularity", "ur5", "--tip", "tool0", "--from", *q0, "--to", *q1, "--steps", "10",
                         "--json").stdout)
    pts = out["points"]
    assert len(pts) == 11 and pts[0]["type"] == "regular" and pts[-1]["type"] == "boundary"
    assert pts[-1]["manipulability"] < 1e-6 and len(pts[0]["lost_direction"]) == 6


def test_impedance_deflection_matches_force_over_stiffness(tmp_path):
    csv = tmp_path / "x.csv"
    out = json.loads(run("impedance", "ur5", "--tip", "tool0", "--form", "os", "--K", "400,600,800,40,40,40",
                         "--force", "8,-6,4,0.4,0,-0.2", "--csv", str(csv), "--json").stdout)
    expect = [8 / 400, -6 / 600, 4 / 800, 0.4 / 40, 0, -0.2 / 40]
    for got, want in zip(out["deflection"], expect):
        assert abs(got - want) <= 0.01 * abs(want) + 1e-6
    assert out["saturated_ticks"] == 0 and out["settling_time"] > 0
    assert len(csv.read_text().splitlines()) == 3001
    bad = run("impedance", "ur5", "--tip", "tool0", "--form", "nope", check=False)
    assert bad.returncode == 1 and "--form must be jt, jinv or os" in bad.stderr
