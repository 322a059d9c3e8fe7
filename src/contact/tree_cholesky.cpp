// SPDX-License-Identifier: BSD-3-Clause
// Block Cholesky over the kinematic trees; see tree_cholesky.hpp.
#include "tree_cholesky.hpp"

#include <Eigen/Cholesky>
#include <algorithm>

namespace sinew::contact::detail {

// The blocks of the Cholesky factor of H over the trees that can be nonzero (s.pattern, lower
// triangle): M couples no two trees, a contact couples the two it touches, and elimination fills
// in L_li when L_lj and L_ij are nonzero. Fixed for a solve (the contacts do not change).
void factor_pattern(ConvexScratch& s, const SolverWorkspace& ws) {
  const int nb = static_cast<int>(s.block_begin.size()) - 1;
  const auto P = [&](int i, int j) -> char& { return s.pattern[static_cast<std::size_t>(i * nb + j)]; };
  std::fill(s.pattern.begin(), s.pattern.end(), 0);
  for (int t = 0; t < nb; ++t) P(t, t) = 1;
  for (int k = 0; k < ws.nc; ++k) {
    const int a = ws.block_a[k], b = ws.block_b[k];
    if (a >= 0 && b >= 0 && a != b) P(std::max(a, b), std::min(a, b)) = 1;
  }
  for (int j = 0; j < nb; ++j)
    for (int i = j + 1; i < nb; ++i)
      if (P(i, j))
        for (int l = i + 1; l < nb; ++l)
          if (P(l, j)) P(l, i) = 1;
}

// Cholesky factor of s.H in place over the tree blocks of the pattern (the lower blocks receive
// L). One tree: a dense LLT.
bool block_cholesky(ConvexScratch& s) {
  const int nb = static_cast<int>(s.block_begin.size()) - 1;
  const auto P = [&](int i, int j) { return s.pattern[static_cast<std::size_t>(i * nb + j)] != 0; };
  const auto blk = [&](int i, int j) {
    const int bi = s.block_begin[i], bj = s.block_begin[j];
    return s.H.block(bi, bj, s.block_begin[i + 1] - bi, s.block_begin[j + 1] - bj);
  };
  for (int j = 0; j < nb; ++j) {
    auto Hjj = blk(j, j);
    for (int k = 0; k < j; ++k)
      if (P(j, k)) Hjj.noalias() -= blk(j, k).lazyProduct(blk(j, k).transpose());
    Eigen::LLT<Eigen::Ref<MatrixX>> llt(Hjj);
    if (llt.info() != Eigen::Success) return false;
    for (int i = j + 1; i < nb; ++i) {
      if (!P(i, j)) continue;
      auto Hij = blk(i, j);
      for (int k = 0; k < j; ++k)
        if (P(i, k) && P(j, k)) Hij.noalias() -= blk(i, k).lazyProduct(blk(j, k).transpose());
      blk(j, j).triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(Hij);
    }
  }
  return true;
}

// x = H^-1 x with the factor of block_cholesky.
void block_solve(ConvexScratch& s, VectorX& x) {
  const int nb = static_cast<int>(s.block_begin.size()) - 1;
  const auto P = [&](int i, int j) { return s.pattern[static_cast<std::size_t>(i * nb + j)] != 0; };
  const auto blk = [&](int i, int j) {
    const int bi = s.block_begin[i], bj = s.block_begin[j];
    return s.H.block(bi, bj, s.block_begin[i + 1] - bi, s.block_begin[j + 1] - bj);
  };
  const auto seg = [&](int i) { return x.segment(s.block_begin[i], s.block_begin[i + 1] - s.block_begin[i]); };
  for (int j = 0; j < nb; ++j) {
    for (int k = 0; k < j; ++k)
      if (P(j, k)) seg(j).noalias() -= blk(j, k).lazyProduct(seg(k));
    blk(j, j).triangularView<Eigen::Lower>().solveInPlace(seg(j));
  }
  for (int j = nb - 1; j >= 0; --j) {
    for (int i = j + 1; i < nb; ++i)
      if (P(i, j)) seg(j).noalias() -= blk(i, j).transpose().lazyProduct(seg(i));
    blk(j, j).triangularView<Eigen::Lower>().transpose().solveInPlace(seg(j));
  }
}

}  // namespace sinew::contact::detail
