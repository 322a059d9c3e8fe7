# SPDX-License-Identifier: BSD-3-Clause
# Vector arguments are read in place when they are contiguous float64 arrays (Eigen::Ref), and
# converted otherwise; and no binding declares a vector parameter that pybind11 would copy.
import pathlib
import re

import numpy as np
import sinew


def test_contiguous_float64_is_read_in_place():
    x = np.arange(7.0)
    assert sinew._buffer_address(x) == x.ctypes.data
    view = np.arange(20.0)[3:10]  # a contiguous slice of a larger buffer
    assert sinew._buffer_address(view) == view.ctypes.data


def test_other_arrays_are_converted_not_refused():
    x32 = np.arange(7, dtype=np.float32)
    assert sinew._buffer_address(x32) != x32.ctypes.data
    strided = np.arange(14.0)[::2]
    assert sinew._buffer_address(strided) != strided.ctypes.data
    assert sinew._buffer_address([1.0, 2.0]) != 0


def test_no_binding_takes_a_copied_vector():
    src = pathlib.Path(__file__).resolve().parents[2] / "python"
    offenders = []
    for f in sorted(src.glob("*.cpp")):
        for n, line in enumerate(f.read_text().splitlines(), 1):
            if re.search(r"\bconst VectorX\s*&", line):
                offenders.append(f"{f.name}:{n}: {line.strip()}")
    assert not offenders, "vector parameters that pybind11 copies (use VecIn):\n" + "\n".join(offenders)


def test_results_are_unchanged_by_the_reference_inputs():
    m = sinew.load_urdf(str(pathlib.Path(__file__).resolve().parents[2] / "models" / "ur5_robot.urdf"))
    d = sinew.Data(m)
    q = np.linspace(-1.0, 1.0, m.nq)
    v = np.linspace(0.5, -0.5, m.nv)
    a = np.zeros(m.nv)
    tau_contig = sinew.rnea(m, d, q, v, a).copy()
    big = np.zeros(3 * m.nq)
    big[::3] = q  # the same q, strided: converted, same answer
    tau_strided = sinew.rnea(m, d, big[::3], v, a)
    np.testing.assert_allclose(tau_contig, tau_strided, rtol=0, atol=0)
    assert np.all(q == np.linspace(-1.0, 1.0, m.nq))  # inputs are never written
