// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The solvers' scratch space, sized by SolverWorkspace's constructor (one struct per solver).
// Private to the contact layer.
#include <vector>

#include "sinew/contact/problem.hpp"

namespace sinew::contact::detail {

struct ConvexScratch {
  MatrixX H;                 ///< nv x nv Newton matrix M + J^T D J, factorised in place
  Eigen::Matrix<double, 3, Eigen::Dynamic> HJ;  ///< 3 x 2 nv: Hy_k J_k of one contact
  VectorX v, g, dir, Mdir, y, dy, tmp;  ///< nv or 3 max_contacts
  VectorX lambda;            ///< 3 max_contacts
  VectorX R, c_ref;          ///< 3 max_contacts: regulariser and reference velocity per row
  VectorX S;                 ///< 3 max_contacts: R_n^-1/2, R_t^-1/2, mu sqrt(R_t / R_n) per contact
  VectorX mu;                ///< max_contacts: friction coefficient used this step
  VectorX fR, fF, fref, fy, fdy, flambda, fH;  ///< joint friction rows: R, impulse bound f dt, reference, y, dy, impulse, curvature
  bool rows_friction = false;          ///< this solve has joint friction rows
  std::vector<Matrix3> Hy;   ///< max_contacts: cone Hessians in contact velocity space
  /// max_contacts: the line search's coefficients of each contact (solver_convex.cpp)
  struct Line {
    double zn, dzn, uu, uv, vv, mut;
  };
  std::vector<Line> line;
  int facets = 0;            ///< 0: elliptic cone; else the pyramid's edges
  /// Block structure of H over the kinematic trees (M is block diagonal over them): tree t has
  /// the dofs [block_begin[t], block_begin[t + 1]); pattern (nb x nb) marks the blocks of the
  /// Cholesky factor that can be nonzero (contacts between trees, and their fill-in).
  std::vector<int> block_begin;
  std::vector<char> pattern;
};
struct PgsScratch {
  VectorX target;            ///< 3 max_contacts: normal velocity target per contact (row 3k)
  VectorX c;                 ///< 3 max_contacts: c_free + A lambda during the sweeps
  VectorX mu_s, mu_k;        ///< max_contacts
  std::vector<int> nbr, nbr_begin;  ///< per contact k: the contacts sharing a tree with it, nbr[nbr_begin[k] ...)
};
struct LemkeScratch {
  int max_vars = 0;          ///< LCP size capacity: 6 per contact (Pyramid4) for up to 48 contacts
  MatrixX M;                 ///< the LCP matrix (w = M z + q)
  VectorX q, z, shift;
  LemkeWorkspace lcp;
  /// islands (solver_lemke.cpp): union-find over the joints, contacts in island order
  std::vector<int> tree_root, key, placed, perm, island_begin;
};

struct SolverScratch {
  ConvexScratch convex;
  PgsScratch pgs;
  LemkeScratch lemke;
};

}  // namespace sinew::contact::detail

namespace sinew::contact {
using detail::ConvexScratch;
using detail::LemkeScratch;
using detail::PgsScratch;
}  // namespace sinew::contact
