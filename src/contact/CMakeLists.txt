# SPDX-License-Identifier: BSD-3-Clause
# Collision geometry and detection, friction cones, the contact problem and its solvers.
sinew_add_layer(contact
  SOURCES geometry.cpp collision_world.cpp primitives.cpp box_box.cpp manifold.cpp convex_pairs.cpp gjk_epa.cpp
          friction_cone.cpp problem.cpp solver_convex.cpp tree_cholesky.cpp solver_pgs.cpp solver_lemke.cpp lcp.cpp
          softness.cpp
  DEPS dynamics)
