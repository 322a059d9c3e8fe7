// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Shared declarations of the Python bindings. Arrays: vector inputs are VecIn
// (Eigen::Ref<const VectorX>), which pybind11 maps onto the numpy buffer itself when it is a
// contiguous float64 array, and converts (a copy) otherwise; every array a binding returns is a
// copy (column-major Eigen data arrive as ordinary numpy arrays, indexing as in the C++ API).
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <variant>

#include "sinew/model/data.hpp"

namespace sinew::python {
namespace py = pybind11;

/// A vector argument: read in place when contiguous float64 (see above).
using VecIn = Eigen::Ref<const VectorX>;

/// A frame given as its index or its name.
using FrameArg = std::variant<int, std::string>;
int frame_index(const Model& m, const FrameArg& f);
int joint_index(const Model& m, const FrameArg& j);
/// Throws ArgumentError unless d was made for m.
void check_data(const Model& m, const Data& d);

void bind_spatial(py::module_& m);
void bind_model(py::module_& m);
void bind_kinematics(py::module_& m);
void bind_dynamics(py::module_& m);
void bind_ik(py::module_& m);
void bind_qp(py::module_& m);

}  // namespace sinew::python
