// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Workspace of a frame by Monte-Carlo sampling of the joint space (uniform within the limits):
// the reachable point cloud, voxel occupancy, a volume estimate (occupied voxels x voxel volume)
// with its convergence over the samples, and a dexterous-workspace estimate: the voxels reached
// with at least `dexterous_fraction` of 26 tool-axis directions (the frame's z axis binned to the
// nearest of the 26 face, edge and corner directions of a cube). The estimate is biased up by about
// half a voxel layer on the boundary and down where the sampling is too sparse: the convergence
// series shows both (refine the voxel while the volume still grows with the samples).
// Reference: Rastegar and Fardanesh 1990; Cao et al. 2011 (Monte-Carlo workspace volume).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sinew/model/configuration.hpp"

namespace sinew {

struct WorkspaceOptions {
  int samples = 100000;
  double voxel = 0.02;              ///< voxel edge (m)
  std::uint64_t seed = 1;
  int max_points = 200000;          ///< points kept for export (every k-th sample beyond)
  double dexterous_fraction = 0.5;  ///< of the 26 directions
  int convergence_steps = 10;       ///< volume recorded this many times along the run
};

struct WorkspaceResult {
  std::vector<Vector3> points;  ///< reached positions of the frame origin (world), subsampled
  int samples = 0;
  long voxels = 0, dexterous_voxels = 0;
  double voxel = 0.0, volume = 0.0, dexterous_volume = 0.0;
  Vector3 lower = Vector3::Zero(), upper = Vector3::Zero();     ///< bounding box of the reached points
  std::vector<std::pair<int, double>> convergence;              ///< (samples so far, volume)
};

/// progress (optional) is called with the fraction done, at most 100 times.
WorkspaceResult sample_workspace(const Model& model, int frame, const WorkspaceOptions& options,
                                 const std::function<void(double)>& progress = {});

/// The point cloud as ASCII PLY (vertices only) or CSV (x,y,z). Throw sinew::Error if the file cannot be written.
void write_workspace_ply(const std::string& path, const WorkspaceResult& w);
void write_workspace_csv(const std::string& path, const WorkspaceResult& w);

}  // namespace sinew
