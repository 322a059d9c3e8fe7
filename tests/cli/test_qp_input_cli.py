# SPDX-License-Identifier: BSD-3-Clause
"""`sinew qp FILE`: exit 0 solved, 3 a valid problem that does not solve, 1 bad input (a defect of
the problem or of the .wbcqp file), each failure one line on stderr naming the problem and the
status or the field. The files are small crafted WBCQP001 sequences (bench/qp/data/FORMAT.md)."""
import math
import os
import struct
import subprocess

import pytest

CLI = os.environ["SINEW_CLI"]
INF = math.inf


def run(*args):
    return subprocess.run([CLI, *args], capture_output=True, text=True, timeout=60)


def wbcqp(n=2, H=None, g=None, A=(), b=(), C=(), l=(), u=(), lb=None, ub=None, ticks=1, patch=None):
    """A WBCQP001 file with dense patterns (H: upper triangle). A, C: lists of rows."""
    H = H if H is not None else [[1.0 if i == j else 0.0 for j in range(n)] for i in range(n)]
    g = list(g) if g is not None else [0.0] * n
    lb = list(lb) if lb is not None else [-INF] * n
    ub = list(ub) if ub is not None else [INF] * n
    m_eq, m_in = len(A), len(C)

    def csc(rows, nrows, upper):
        p, i, x = [0], [], []
        for c in range(n):
            for r in range(c + 1 if upper else nrows):
                i.append(r)
                x.append(rows[r][c])
            p.append(len(i))
        return p, i, x

    Hp, Hi, Hx = csc(H, n, True)
    Ap, Ai, Ax = csc(A, m_eq, False)
    Cp, Ci, Cx = csc(C, m_in, False)
    hdr = dict(version=1, n=n, m_eq=m_eq, m_in=m_in, n_ticks=ticks, nnzH=len(Hi), nnzA=len(Ai), nnzC=len(Ci))
    hdr.update(patch or {})
    head = struct.pack("<8s16i4d", b"WBCQP001", hdr["version"], hdr["n"], hdr["m_eq"], hdr["m_in"], hdr["n_ticks"],
                       hdr["nnzH"], hdr["nnzA"], hdr["nnzC"], n, 0, 0, 0, 0, 2, 0, 0, 1e-3, 0.0, 0.0, 0.0)
    head += b"crafted".ljust(152, b"\0")
    ints = Hp + Hi + Ap + Ai + Cp + Ci
    ints = hdr.get("ints", ints)
    body = struct.pack(f"<{len(ints)}i", *ints)
    if len(ints) % 2:
        body += b"\0" * 4
    rec = [0.0, 0.0] + Hx + g + Ax + list(b) + Cx + list(l) + list(u) + lb + ub
    return head + body + struct.pack(f"<{len(rec)}d", *rec) * ticks


def check(tmp_path, data, code, *needles, json=False):
    f = tmp_path / "q.wbcqp"
    f.write_bytes(data)
    p = run("qp", str(f), *(["--json"] if json else []))
    assert p.returncode == code, (p.returncode, p.stdout, p.stderr)
    if code:
        assert p.stderr.count("\n") == 1, p.stderr
        for s in needles:
            assert s in p.stderr, p.stderr
    return p


def test_a_crafted_file_solves(tmp_path):
    p = check(tmp_path, wbcqp(g=[-1.0, 2.0], C=[[1.0, 1.0]], l=[-INF], u=[5.0]), 0, json=True)
    assert '"status": "solved"' in p.stdout and p.stderr == ""


def test_infeasible_exits_3_naming_tick_and_status(tmp_path):
    # x0 + x1 = 3 with both variables in [0, 1]
    p = check(tmp_path, wbcqp(A=[[1.0, 1.0]], b=[3.0], lb=[0.0, 0.0], ub=[1.0, 1.0]), 3, "q.wbcqp tick 0: infeasible")
    assert "status           infeasible" in p.stdout  # the report is still printed
    check(tmp_path, wbcqp(A=[[1.0, 1.0]], b=[3.0], lb=[0.0, 0.0], ub=[1.0, 1.0]), 3, "tick 0: infeasible", json=True)


def test_unbounded_exits_3(tmp_path):
    zero = [[0.0, 0.0], [0.0, 0.0]]
    check(tmp_path, wbcqp(H=zero, g=[1.0, -1.0]), 3, "q.wbcqp tick 0: unbounded")


@pytest.mark.parametrize("kw,needle", [
    (dict(C=[[1.0, 0.0]], l=[2.0], u=[1.0]), "invalid_input: l > u (index 0)"),
    (dict(C=[[1.0, 0.0]], l=[math.nan], u=[1.0]), "invalid_input: l is not finite"),
    (dict(C=[[1.0, 0.0]], l=[-INF], u=[-INF]), "invalid_input: u is not finite"),
    (dict(lb=[0.0, 2.0], ub=[1.0, 1.0]), "invalid_input: x_min > x_max (index 1)"),
    (dict(g=[math.nan, 0.0]), "invalid_input: g has a NaN or infinite entry (index 0)"),
    (dict(A=[[1.0, 1.0]], b=[INF]), "invalid_input: b has a NaN or infinite entry"),
    (dict(H=[[1.0, math.inf], [0.0, 1.0]]), "invalid_input: H has a NaN or infinite entry"),
    (dict(C=[[math.nan, 1.0]], l=[0.0], u=[1.0]), "invalid_input: C has a NaN or infinite entry"),
])
def test_bad_problem_exits_1(tmp_path, kw, needle):
    check(tmp_path, wbcqp(**kw), 1, "sinew: error:", "q.wbcqp tick 0: " + needle)


def test_infinite_sides_are_no_sides(tmp_path):
    check(tmp_path, wbcqp(g=[1.0, 1.0], C=[[1.0, 0.0]], l=[-INF], u=[INF], lb=[-INF, 0.0], ub=[INF, INF]), 0)


# the int32 patterns of the 2-variable file with one row of C: Hp Hi, Ap (no Ai), Cp Ci
GOOD_INTS = [0, 1, 3, 0, 0, 1] + [0, 0, 0] + [0, 1, 2, 0, 0]


def test_file_defects_name_the_field(tmp_path):
    base = dict(C=[[1.0, 1.0]], l=[0.0], u=[1.0])
    good = GOOD_INTS
    cases = [
        (dict(ints=[0, 2, 1, 0, 0, 1] + good[6:]), "pattern of H: column pointers decrease at column 1"),
        (dict(ints=[0, 1, 2, 0, 0, 1] + good[6:]), "pattern of H: colptr[n] is 2, nnz is 3"),
        (dict(ints=[0, 1, 3, 0, 0, 2] + good[6:]), "pattern of H: row index 2 (entry 2) out of range [0, 2)"),
        (dict(ints=[0, 1, 3, 0, 1, 1] + good[6:]), "pattern of H: row indices not strictly ascending in column 1"),
        (dict(ints=[0, 2, 3, 0, 1, 1] + good[6:]), "pattern of H: row index 1 below the diagonal in column 0"),
        (dict(ints=good[:9] + [0, 1, 2, 0, 1]), "pattern of C: row index 1 (entry 1) out of range [0, 1)"),
        (dict(n=0), "header: n is 0, out of range [1, 65536]"),
        (dict(m_in=-1), "header: m_in is -1, out of range [0, 65536]"),
        (dict(nnzH=4), "header: nnzH is 4, out of range [0, 3]"),
        (dict(nnzC=3), "header: nnzC is 3, out of range [0, 2]"),
        (dict(n_ticks=0), "header: n_ticks is 0"),
        (dict(n=2000000000), "header: n is 2000000000"),
    ]
    for patch, needle in cases:
        check(tmp_path, wbcqp(**base, patch=patch), 1, "sinew: error:", needle)


def test_truncated_files_name_the_field(tmp_path):
    data = wbcqp(C=[[1.0, 1.0]], l=[0.0], u=[1.0], ticks=2)
    check(tmp_path, data[:100], 1, "truncated: the file ends at byte 100 inside the header")
    check(tmp_path, data[:262], 1, "truncated: the file ends at byte 262 inside colptr of H")
    check(tmp_path, data[:256 + 4 * 5], 1, "inside rowind of H")
    check(tmp_path, data[:-8], 1, "truncated", "inside the records (2 ticks of")
    check(tmp_path, data + b"\0" * 8, 1, "8 bytes after the last record")
    # a header announcing more ticks than the file holds
    check(tmp_path, wbcqp(C=[[1.0, 1.0]], l=[0.0], u=[1.0], patch=dict(n_ticks=2147483647)), 1, "inside the records")
    check(tmp_path, data[:4], 1, "not a WBCQP001 file (bad magic)")


def test_bench_qp_exits_3_when_a_tick_does_not_solve(tmp_path):
    f = tmp_path / "q.wbcqp"
    f.write_bytes(wbcqp(A=[[1.0, 1.0]], b=[3.0], lb=[0.0, 0.0], ub=[1.0, 1.0]))
    p = subprocess.run([CLI, "bench", "qp", str(f), "--passes", "1"], capture_output=True, text=True, timeout=120)
    assert p.returncode == 3, p.stderr
    assert p.stderr.strip().splitlines()[-1] == "sinew: bench qp: " + str(f) + ": 1 warm and 1 cold ticks did not solve"
    ok = tmp_path / "ok.wbcqp"
    ok.write_bytes(wbcqp(g=[-1.0, 2.0], C=[[1.0, 1.0]], l=[-INF], u=[5.0]))
    assert subprocess.run([CLI, "bench", "qp", str(ok), "--passes", "1"], capture_output=True, timeout=120).returncode == 0
