// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Loader of the WBC QP benchmark sequences (format `WBCQP001`, bench/qp/data/FORMAT.md) and of
// their reference solutions (`WBCREF01`). Throws sinew::Error naming the file and the problem.
#include <string>
#include <vector>

#include "sinew/qp/problem.hpp"

namespace sinew::qp::bench {

struct Sequence {
  std::string path, description;
  int n = 0, m_eq = 0, m_in = 0, n_ticks = 0, kind = 0;
  double dt = 0, mu = 0;
  /// Fills p (sized on the first call) with tick k's data; returns the constant c0 of the cost.
  double tick(int k, Problem& p) const;
  std::vector<int> Hp, Hi, Ap, Ai, Cp, Ci;  // CSC patterns (H: upper triangle)
  std::vector<double> data;                 // n_ticks records
  std::size_t record_size = 0;
};
Sequence load_sequence(const std::string& path);

/// Per tick: the best objective the anchor solvers reached (inf when none met 1e-6) and its x.
struct Reference {
  std::vector<double> f_best;
  std::vector<Vector> x;
};
Reference load_reference(const std::string& path, int n);

}  // namespace sinew::qp::bench
