// SPDX-License-Identifier: BSD-3-Clause
// The acceptance walk of the ZMP preview controller (tools/zmp_preview.hpp).
#include "tools/zmp_preview.hpp"

#include <algorithm>
#include <cstdio>

namespace sinew::tools {

ZmpPreviewResult run_zmp_preview(const ZmpPreviewConfig& c, bool record) {
  locomotion::PreviewController ctl(c.preview);
  locomotion::WalkParameters walk = c.walk;
  walk.start_hold = std::max(walk.start_hold, c.preview.preview_time);
  const locomotion::ZmpReference ref = locomotion::walk_zmp_reference(walk, c.preview.dt, ctl.preview_steps());
  ZmpPreviewResult r;
  r.preview_steps = ctl.preview_steps(), r.ticks = ref.ticks, r.gains = ctl.gains(), r.final_point = ref.final_point;
  if (record) {
    for (auto* v : {&r.zmp_ref, &r.zmp, &r.com}) v->reserve(static_cast<std::size_t>(ref.ticks));
    r.t.reserve(static_cast<std::size_t>(ref.ticks));
  }
  ctl.reset(Eigen::Vector2d::Zero());
  const int count = static_cast<int>(ref.samples.size());
  for (int k = 0; k < ref.ticks; ++k) {
    const Eigen::Vector2d p = ctl.zmp();
    r.max_zmp_error = std::max(r.max_zmp_error, (p - ref.samples[k]).norm());
    if (record) r.t.push_back(k * c.preview.dt), r.zmp_ref.push_back(ref.samples[k]), r.zmp.push_back(p), r.com.push_back(ctl.com());
    ctl.step(&ref.samples[k], count - k);
  }
  r.final_zmp_error = (ctl.zmp() - ref.final_point).norm();
  r.final_com_error = (ctl.com() - ref.final_point).norm();
  r.final_com_velocity_error = ctl.com_velocity().norm();
  const bool tracked = r.max_zmp_error < kZmpErrorBound;
  const bool settled = r.final_zmp_error < kFinalErrorBound && r.final_com_error < kFinalErrorBound &&
                       r.final_com_velocity_error < kFinalErrorBound;
  r.success = tracked && settled;
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s; %s", tracked ? "the ZMP stayed within 0.1 m of its reference" : "the ZMP left the 0.1 m band",
                settled ? "at rest over the final point within 1e-2" : "not settled within 1e-2 at the end");
  r.message = buf;
  return r;
}

}  // namespace sinew::tools
