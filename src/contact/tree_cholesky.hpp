// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Cholesky factorisation of the convex solver's Newton matrix H = M + J^T D J over the blocks of
// the kinematic trees (ConvexScratch::block_begin): M couples no two trees and a contact couples
// only the two it touches, so most off-diagonal blocks of H, and of its factor, are zero.
//   factor_pattern   which blocks of L can be nonzero (contacts, then elimination fill-in)
//   block_cholesky   L L^T = H in place on those blocks (lower triangle of s.H)
//   block_solve      x = H^-1 x with that factor
// One tree (an arm, a humanoid) is a dense LLT; ten free boxes are ten small ones.
#include "scratch.hpp"

namespace sinew::contact::detail {

void factor_pattern(ConvexScratch& s, const SolverWorkspace& ws);
bool block_cholesky(ConvexScratch& s);
void block_solve(ConvexScratch& s, VectorX& x);

}  // namespace sinew::contact::detail
