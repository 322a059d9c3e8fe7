// SPDX-License-Identifier: BSD-3-Clause
// Monte-Carlo workspace; see include/sinew/ik/workspace.hpp.
#include "sinew/ik/workspace.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "sinew/detail/atomic_write.hpp"
#include "sinew/error.hpp"
#include "sinew/kinematics/forward.hpp"

namespace sinew {
namespace {

// Nearest of the 26 directions (-1, 0, 1)^3 \ 0, as an index 0..25.
int direction_bin(const Vector3& z) {
  int best = 0;
  double best_dot = -2;
  int k = 0;
  for (int a = -1; a <= 1; ++a)
    for (int b = -1; b <= 1; ++b)
      for (int c = -1; c <= 1; ++c) {
        if (a == 0 && b == 0 && c == 0) continue;
        const double d = Vector3(a, b, c).normalized().dot(z);
        if (d > best_dot) {
          best_dot = d;
          best = k;
        }
        ++k;
      }
  return best;
}

std::int64_t voxel_key(const Vector3& p, double h) {
  const auto ix = static_cast<std::int64_t>(std::floor(p.x() / h)) & 0x1FFFFF;
  const auto iy = static_cast<std::int64_t>(std::floor(p.y() / h)) & 0x1FFFFF;
  const auto iz = static_cast<std::int64_t>(std::floor(p.z() / h)) & 0x1FFFFF;
  return (ix << 42) | (iy << 21) | iz;
}

}  // namespace

WorkspaceResult sample_workspace(const Model& model, int frame, const WorkspaceOptions& o,
                                 const std::function<void(double)>& progress) {
  if (frame < 0 || frame >= model.nframes()) throw ArgumentError("workspace: frame index out of range");
  if (!(o.voxel > 0) || o.samples < 1) throw ArgumentError("workspace: voxel must be > 0 and samples >= 1");
  WorkspaceResult w;
  w.voxel = o.voxel;
  w.samples = o.samples;
  Data d(model);
  VectorX q(model.nq);
  std::uint64_t rng = o.seed;
  std::unordered_map<std::int64_t, std::uint32_t> cells;  // voxel -> bitmask of directions
  cells.reserve(static_cast<std::size_t>(std::min(o.samples, 4000000)));
  const int keep_every = std::max(1, o.samples / std::max(1, o.max_points));
  const int record_every = std::max(1, o.samples / std::max(1, o.convergence_steps));
  const int progress_every = std::max(1, o.samples / 100);
  const double h3 = o.voxel * o.voxel * o.voxel;
  w.lower = Vector3::Constant(INFINITY);
  w.upper = Vector3::Constant(-INFINITY);
  for (int s = 0; s < o.samples; ++s) {
    random_configuration(model, rng, q);
    forward_kinematics(model, d, q);
    const SE3& M = update_frame_placement(model, d, frame);
    const Vector3& p = M.translation;
    cells[voxel_key(p, o.voxel)] |= 1u << direction_bin(M.rotation.col(2));
    w.lower = w.lower.cwiseMin(p);
    w.upper = w.upper.cwiseMax(p);
    if (s % keep_every == 0) w.points.push_back(p);
    if ((s + 1) % record_every == 0 || s + 1 == o.samples)
      w.convergence.emplace_back(s + 1, static_cast<double>(cells.size()) * h3);
    if (progress && (s + 1) % progress_every == 0) progress(static_cast<double>(s + 1) / o.samples);
  }
  const int need = static_cast<int>(std::ceil(o.dexterous_fraction * 26));
  w.voxels = static_cast<long>(cells.size());
  for (const auto& [key, mask] : cells)
    if (__builtin_popcount(mask) >= need) ++w.dexterous_voxels;
  w.volume = static_cast<double>(w.voxels) * h3;
  w.dexterous_volume = static_cast<double>(w.dexterous_voxels) * h3;
  return w;
}

void write_workspace_ply(const std::string& path, const WorkspaceResult& w) {
  std::ostringstream f;
  f << "ply\nformat ascii 1.0\ncomment sinew workspace, voxel " << w.voxel << " m, volume " << w.volume << " m^3\n"
    << "element vertex " << w.points.size() << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  for (const Vector3& p : w.points) f << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  detail::write_file_atomically(path, f.str());
}

void write_workspace_csv(const std::string& path, const WorkspaceResult& w) {
  std::ostringstream f;
  f << "x,y,z\n";
  for (const Vector3& p : w.points) f << p.x() << ',' << p.y() << ',' << p.z() << '\n';
  detail::write_file_atomically(path, f.str());
}

}  // namespace sinew
