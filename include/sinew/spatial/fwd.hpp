// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Basic Eigen types used throughout sinew. Storage is Eigen's default (column-major).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sinew {

using Vector3 = Eigen::Vector3d;
using Vector4 = Eigen::Vector4d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix3 = Eigen::Matrix3d;
using Matrix4 = Eigen::Matrix4d;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
using VectorX = Eigen::VectorXd;
using MatrixX = Eigen::MatrixXd;
using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Matrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;
using Quaternion = Eigen::Quaterniond;

}  // namespace sinew
