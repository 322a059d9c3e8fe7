// SPDX-License-Identifier: BSD-3-Clause
// Every tick of every WBC benchmark sequence (bench/qp/data), warm-started tick after tick and
// cold, solved to the KKT tolerance 1e-9, never worse than the best anchor solver's objective
// (where that solution itself is feasible to 1e-9).
#include "qp_test_util.hpp"
#include "tools/wbcqp.hpp"

using namespace sinew::qp;

class Sequences : public ::testing::TestWithParam<const char*> {};

TEST_P(Sequences, EveryTickSolvedWarmAndCold) {
  const std::string name = GetParam();
  const bench::Sequence seq = bench::load_sequence(std::string(SINEW_QP_DATA_DIR) + "/" + name + ".wbcqp");
  const bench::Reference ref = bench::load_reference(std::string(SINEW_QP_DATA_DIR) + "/ref/" + name + ".ref", seq.n);
  ASSERT_EQ(static_cast<int>(ref.f_best.size()), seq.n_ticks);
  Solver warm(seq.n, seq.m_eq, seq.m_in), cold(seq.n, seq.m_eq, seq.m_in);
  cold.settings.warm_start = false;
  Result rw(seq.n, seq.m_eq, seq.m_in), rc(seq.n, seq.m_eq, seq.m_in);
  Problem p;
  int warm_changes = 0, over3 = 0, exact_ticks = 0, hot = 0;
  for (int k = 0; k < seq.n_ticks; ++k) {
    const double c0 = seq.tick(k, p);
    warm.solve(p, rw);
    cold.solve(p, rc);
    SCOPED_TRACE(name + " tick " + std::to_string(k));
    // the anchors' best x meets 1e-9 on most ticks; on 283 ticks of D only 1e-6, and its lower
    // objective there comes from that slack in the equalities: compare only where it is exact
    Result rr = rc;
    rr.x = ref.x[static_cast<std::size_t>(k)];
    Vector work(std::max({seq.n, seq.m_eq, seq.m_in}));
    kkt_residuals(p, rr, work);
    const bool ref_exact = std::isfinite(ref.f_best[static_cast<std::size_t>(k)]) && rr.primal_residual <= 1e-9;
    exact_ticks += ref_exact;
    for (const Result* r : {&rw, &rc}) {
      ASSERT_EQ(r->status, SolveStatus::Solved);
      ASSERT_LE(r->primal_residual, 1e-9);
      ASSERT_LE(r->dual_residual, 1e-9);
      if (ref_exact) {
        const double f = r->objective + c0, fb = ref.f_best[static_cast<std::size_t>(k)];
        // lower is allowed; 1e-8 because a 1e-9 slack in D's equalities, times multipliers up to 1e3,
        // moves f (about 300) by up to 3e-9 relative
        EXPECT_LE((f - fb) / std::max(1.0, std::abs(fb)), 1e-8);
      }
    }
    EXPECT_NEAR(rw.objective, rc.objective, 1e-9 * std::max(1.0, std::abs(rc.objective)));
    if (k > 0) warm_changes += rw.iterations, over3 += rw.iterations > 3, hot += rw.refinements >= 0;
    EXPECT_EQ(rc.refinements, -1);  // a cold solve always factors
  }
  EXPECT_LE(over3, seq.n_ticks / 20);
  EXPECT_GE(exact_ticks, 200);
  EXPECT_GE(hot, seq.n_ticks / 2);  // most warm ticks reuse the previous factor (hot start)  // most warm ticks need 0 to 3 active-set changes
  RecordProperty("warm_active_set_changes", warm_changes);
}

INSTANTIATE_TEST_SUITE_P(Wbc, Sequences, ::testing::Values("A_double", "B_single", "C_arm", "D_double_pt"));
