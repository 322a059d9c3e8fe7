// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The acceptance walk of the ZMP preview controller (locomotion/preview_control.hpp), shared by
// `sinew zmp-preview` and sinew.locomotion.zmp_preview: the cart-table model walks the ZMP
// reference of a straight walk (locomotion::walk_zmp_reference) from rest, one preview step per
// tick. Verdict: |p - p_ref| < 0.1 m at every tick, and at the end the ZMP, the CoM and the CoM
// velocity within 1e-2 (m, m/s) of the final reference point (at rest there).
#include <string>
#include <vector>

#include "sinew/locomotion/preview_control.hpp"

namespace sinew::tools {

struct ZmpPreviewConfig {
  locomotion::PreviewParameters preview;  ///< T, z_c, g, Q_e, Q_x, R, preview time
  locomotion::WalkParameters walk;        ///< start_hold is raised to the preview time when shorter
};

struct ZmpPreviewResult {
  bool success = false;
  std::string message;                     ///< the verdict in words
  double max_zmp_error = 0;                ///< max over ticks of |p - p_ref| (m)
  double final_zmp_error = 0, final_com_error = 0, final_com_velocity_error = 0;  ///< at the end
  int preview_steps = 0, ticks = 0;
  locomotion::PreviewGains gains;
  Eigen::Vector2d final_point = Eigen::Vector2d::Zero();
  std::vector<double> t;                   ///< per tick when recording
  std::vector<Eigen::Vector2d> zmp_ref, zmp, com;
};

constexpr double kZmpErrorBound = 0.1, kFinalErrorBound = 1e-2;

/// Runs the walk; throws ArgumentError for bad parameters (naming them).
ZmpPreviewResult run_zmp_preview(const ZmpPreviewConfig& c, bool record = false);

}  // namespace sinew::tools
