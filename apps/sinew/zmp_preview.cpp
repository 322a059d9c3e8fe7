// SPDX-License-Identifier: BSD-3-Clause
// `sinew zmp-preview [--dt S] [--zc M] [--preview S] [--qe X] [--r X] [--stride M] [--ssp S]
//  [--dsp S] [--steps N] [--json]`: Kajita's ZMP preview control of the cart-table model walking
// a straight line (tools/zmp_preview.hpp). Prints the tracking errors and the gains; exit code 0
// when the verdict holds, 3 when it does not, 1 for a bad value (one line naming the option).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "cli.hpp"
#include "sinew/error.hpp"
#include "tools/zmp_preview.hpp"

namespace sinew::cli {
namespace {

struct ZmpPreviewArgs {
  double dt = 0.005, zc = 0.814, preview = 1.6, qe = 1.0, r = 1e-6, stride = 0.3, ssp = 1.0, dsp = 0.2;
  int steps = 5;
  bool json = false;
};

void require(bool ok, const char* option, const char* range, double value) {
  if (ok) return;
  std::ostringstream os;
  os << option << " must be " << range << ", not " << value;
  throw ArgumentError(os.str());
}

int run(const ZmpPreviewArgs& a) {
  require(a.dt > 0 && std::isfinite(a.dt), "--dt", "> 0 and finite (s)", a.dt);
  require(a.zc > 0 && std::isfinite(a.zc), "--zc", "> 0 and finite (m)", a.zc);
  require(a.preview >= a.dt && std::isfinite(a.preview), "--preview", ">= --dt and finite (s)", a.preview);
  require(a.qe > 0 && std::isfinite(a.qe), "--qe", "> 0 and finite", a.qe);
  require(a.r > 0 && std::isfinite(a.r), "--r", "> 0 and finite", a.r);
  require(std::isfinite(a.stride) && std::abs(a.stride) <= 10, "--stride", "in [-10, 10] (m)", a.stride);
  require(a.ssp >= a.dt && std::isfinite(a.ssp), "--ssp", ">= --dt and finite (s)", a.ssp);
  require(a.dsp >= 0 && std::isfinite(a.dsp), "--dsp", ">= 0 and finite (s)", a.dsp);
  require(a.steps >= 1 && a.steps <= 10000, "--steps", "in [1, 10000]", a.steps);
  tools::ZmpPreviewConfig c;
  c.preview.dt = a.dt, c.preview.com_height = a.zc, c.preview.preview_time = a.preview, c.preview.qe = a.qe, c.preview.r = a.r;
  c.walk.stride = a.stride, c.walk.ssp = a.ssp, c.walk.dsp = a.dsp, c.walk.steps = a.steps;
  const tools::ZmpPreviewResult r = tools::run_zmp_preview(c);
  const locomotion::PreviewGains& g = r.gains;
  if (a.json) {
    std::cout << nlohmann::json{{"success", r.success},
                                {"message", r.message},
                                {"max_zmp_error", r.max_zmp_error},
                                {"final_zmp_error", r.final_zmp_error},
                                {"final_com_error", r.final_com_error},
                                {"final_com_velocity_error", r.final_com_velocity_error},
                                {"preview_steps", r.preview_steps},
                                {"ticks", r.ticks},
                                {"riccati_residual", g.residual},
                                {"spectral_radius", g.spectral_radius},
                                {"gains", {{"gi", g.gi}, {"gx", {g.gx[0], g.gx[1], g.gx[2]}}, {"gp", vector_json(g.gp)}}}}
                     .dump(2)
              << "\n";
  } else {
    std::printf("sinew zmp-preview: T %g s, z_c %g m, preview %g s (N %d), Q_e %g, R %g; %d steps of %g m\n", a.dt, a.zc,
                a.preview, r.preview_steps, a.qe, a.r, a.steps, a.stride);
    std::printf("  %s: %s\n", r.success ? "SUCCESS" : "FAILURE", r.message.c_str());
    std::printf("  ZMP error         largest %.2f mm over %d ticks, final %.2e m\n", 1e3 * r.max_zmp_error, r.ticks, r.final_zmp_error);
    std::printf("  final CoM error   %.2e m, velocity %.2e m/s\n", r.final_com_error, r.final_com_velocity_error);
    std::printf("  gains             G_i %.6g, G_x [%.6g %.6g %.6g], G_p(1) %.6g, G_p(N) %.6g\n", g.gi, g.gx[0], g.gx[1],
                g.gx[2], g.gp[0], g.gp[g.gp.size() - 1]);
    std::printf("  Riccati           residual %.1e, closed-loop spectral radius %.6f\n", g.residual, g.spectral_radius);
  }
  return r.success ? 0 : 3;
}

}  // namespace

void setup_zmp_preview(CLI::App& app) {
  auto a = std::make_shared<ZmpPreviewArgs>();
  CLI::App* cmd = app.add_subcommand("zmp-preview", "Kajita's ZMP preview control of the cart-table model on a straight walk");
  cmd->add_option("--dt", a->dt, "control period T (s)")->capture_default_str();
  cmd->add_option("--zc", a->zc, "CoM height z_c (m)")->capture_default_str();
  cmd->add_option("--preview", a->preview, "preview time (s); N = round(preview / dt)")->capture_default_str();
  cmd->add_option("--qe", a->qe, "weight Q_e of the ZMP error")->capture_default_str();
  cmd->add_option("--r", a->r, "weight R of the jerk increment")->capture_default_str();
  cmd->add_option("--stride", a->stride, "x distance between consecutive support feet (m)")->capture_default_str();
  cmd->add_option("--ssp", a->ssp, "single support time (s)")->capture_default_str();
  cmd->add_option("--dsp", a->dsp, "double support time (s)")->capture_default_str();
  cmd->add_option("--steps", a->steps, "number of single supports")->capture_default_str();
  cmd->add_flag("--json", a->json, "the summary and the gains as JSON");
  cmd->callback([a] {
    const int code = run(*a);
    if (code != 0) {
      std::cout.flush();
      std::exit(code);
    }
  });
}

}  // namespace sinew::cli
