#include <cstdio>
#include "run.hpp"
using namespace sinew::qp::bench;
int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    Sequence s = load_sequence(argv[i]);
    std::string rp = std::string(argv[i]); rp = rp.substr(0, rp.rfind('/')) + "/ref/" + rp.substr(rp.rfind('/') + 1); rp = rp.substr(0, rp.size() - 6) + ".ref";
    Reference ref = load_reference(rp, s.n);
    for (bool warm : {true, false}) {
      RunStats st = run_sequence(s, warm, 3, &ref);
      std::printf("%s %s median %.1f p99 %.1f max %.1f iter %.2f/%d fail %d prim %.2e dual %.2e gap %.2e\n", argv[i], warm ? "warm" : "cold", st.median_us, st.p99_us, st.max_us, st.mean_iterations, st.max_iterations, st.failures, st.max_primal_residual, st.max_dual_residual, st.max_rel_gap);
    }
  }
}
