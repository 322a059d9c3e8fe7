// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Internal to the benchmark binaries: the models of benchmark protocol (bench/README.md), prepared the
// same way for every benchmark, and the Google Benchmark reporter that keeps the medians.
#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

namespace sinew::bench {

struct BenchModel {
  std::string name, file;
  bool free_flyer;
  std::vector<std::string> remove;  ///< links and joints removed before loading (urdf_edit.hpp)
};

/// ur5, panda7 (panda without its fingers: the 7-DoF arm + hand all three libraries model),
/// solo12 and talos_reduced with a free-flyer root.
inline const std::vector<BenchModel>& bench_models() {
  static const std::vector<BenchModel> models = {
      {"ur5", "ur5_robot.urdf", false, {}},
      {"panda7",
       "panda.urdf",
       false,
       {"panda_finger_joint1", "panda_finger_joint2", "panda_leftfinger", "panda_rightfinger"}},
      {"solo12", "solo12.urdf", true, {}},
      {"talos_reduced", "talos_reduced.urdf", true, {}},
  };
  return models;
}

/// Collects the median aggregate of every benchmark while printing as usual.
class MedianCollector : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> median_ns;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median")
        median_ns[r.run_name.function_name] = r.GetAdjustedRealTime();  // unit: ns (set by the caller)
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace sinew::bench
