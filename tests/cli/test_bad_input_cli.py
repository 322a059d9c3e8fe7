# SPDX-License-Identifier: BSD-3-Clause
"""Bad input to the `sinew` command, as a hostile user types it (issue 23's reproducers): each
row asserts the exit code (1 error, 2 usage error) and the one line on stderr that names the
option or the element."""
import os
import subprocess

import pytest

CLI = os.environ["SINEW_CLI"]
MASSLESS = ('<robot name="m"><link name="base"/><link name="b"/><joint name="j" type="revolute">'
            '<parent link="base"/><child link="b"/><axis xyz="0 0 1"/>'
            '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>')

ROWS = [
    (["demo", "--seed", "-1"], 2, "--seed: Value -1 not in range 0 to inf"),
    (["demo", "--hole", "nan,0", "--no-outputs"], 1, "--hole must be x,y on the table"),
    (["demo", "--hole", "1e308,1e308", "--no-outputs"], 1, "--hole must be x,y on the table"),
    (["dyn", "ur5", "--tau", "1e308", "1e308", "1e308", "1e308", "1e308", "1e308"], 1, "qdd is not finite"),
    (["dyn", "{massless}", "--tau", "1"], 1, "the mass matrix is singular"),
    (["ik", "ur5", "--tip", "tool0", "--target", "0.4", "0.2", "0.5", "0", "1", "0", "0", "--seed", "1", "2"], 1,
     "--seed has 2 entries"),
    (["ik", "ur5", "--tip", "tool0", "--target", "0.4", "0.2", "0.5", "0", "1", "0", "0", "--seed", "nan", "0", "0", "0",
      "0", "0"], 1, "--seed entry 0 is not a finite number"),
    (["nosuchcmd"], 2, "unknown subcommand 'nosuchcmd'"),
    (["walk", "--speed", "0.9,0,0"], 1, "--speed: v_x 0.9"),
    (["info", "{deep}"], 1, "nested more than 64 levels deep"),
    # 26 bytes of process data per drive; a 1514-byte frame less 94 of headers and the DC, AL
    # status and one slave's diagnosis datagrams holds 54 drives: refused before any scan
    (["bus", "--drives", "55", "--duration", "20ms"], 1, "bus --drives must be between 1 and 54"),
    (["bus", "--drives", "5000", "--duration", "20ms"], 1, "bus --drives must be between 1 and 54"),
]


@pytest.mark.parametrize("args,code,part", ROWS, ids=[" ".join(r[0])[:40] for r in ROWS])
def test_bad_input_is_one_line(tmp_path, args, code, part):
    (tmp_path / "massless.urdf").write_text(MASSLESS)
    (tmp_path / "deep.urdf").write_text('<robot name="r"><link name="a"/>' + "<x>" * 100000 + "</x>" * 100000 + "</robot>")
    args = [a.format(massless=tmp_path / "massless.urdf", deep=tmp_path / "deep.urdf") for a in args]
    p = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=120)
    assert p.returncode == code, p.stderr + p.stdout
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1, p.stderr
    assert part in lines[0], lines[0]


def test_the_largest_bus_that_fits_runs():
    p = subprocess.run([CLI, "bus", "--drives", "54", "--duration", "20ms", "--json"], capture_output=True, text=True,
                       timeout=120)
    assert p.returncode == 0, p.stderr
    assert '"wkc_errors": 0' in p.stdout
