# SPDX-License-Identifier: BSD-3-Clause
"""sinew.demo from Python: the peg-in-hole insertion succeeds, its series are consistent, and a
hole out of reach is reported as a failure."""
import os

import numpy as np

import sinew

MODEL = os.path.join(os.environ.get("SINEW_MODELS_DIR", "models"), "panda_peg.urdf")


def config(**kw):
    c = sinew.demo.PegInHoleConfig()
    c.model_path = MODEL
    for k, v in kw.items():
        setattr(c, k, v)
    return c


def test_insertion_succeeds_and_series_are_consistent(tmp_path):
    r = sinew.demo.run_peg_in_hole(config(seed=3, record_every=10), str(tmp_path))
    assert r["success"], r["message"]
    assert r["insertion_depth"] >= 0.025
    n = len(r["t"])
    assert r["q"].shape == (n, 7) and r["tip"].shape == (n, 3) and r["force"].shape == (n, 3)
    # the depth is the top face (40 mm) minus the last tip height
    assert abs(r["insertion_depth"] - (0.04 - r["tip"][-1, 2])) < 1e-4  # last sample: up to 10 ticks before the end
    assert [p[0] for p in r["phases"]][0] == "approach"
    assert sorted(os.path.basename(p) for p in r["outputs"]) == ["replay.html", "report.html", "trajectory.csv"]


def test_out_of_reach_is_a_failure():
    r = sinew.demo.run_peg_in_hole(config(hole=np.array([1.2, 0.0, 0.0])))
    assert not r["success"] and "out of reach" in r["message"]
