// bench_dynamics: the dynamics rows of dyn_bench.hpp for sinew, KDL and MuJoCo on ur5, panda7
// (panda without its fingers), solo12 and talos_reduced (free flyers), as Google Benchmark cases,
// then a table of ns per call, the ratios and the targets of issue 3 (from dynamics-anchors.md).
//
//   bench_dynamics [GB flags]           Google Benchmark (median of repetitions), then the table
//   bench_dynamics --table [--seconds=S] [--models=ur5,panda7,...]
//                                       run_dyn_bench's own protocol (anchors section 4), no GB
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "bench_models.hpp"
#include "dyn_cases.hpp"
#include "sinew/error.hpp"
#include "urdf_edit.hpp"

#ifndef SINEW_MODELS_DIR
#error "SINEW_MODELS_DIR must name the models directory"
#endif

namespace {

using namespace sinew::bench;

enum class Versus { Kdl, Mujoco, OwnRnea, OwnAba };
struct Target {
  const char* model;
  const char* algorithm;
  Versus versus;
  double limit;  ///< sinew / reference must not exceed this
};
// Issue 3, "Performance": 1.25x faster than Pinocchio 3.7, translated through dynamics-anchors.md
// into ratios against KDL (panda7) and MuJoCo (talos_reduced) timed in the same run; for M^-1 and
// the centroidal matrix and the derivatives, Pinocchio's ratio to its own RNEA (ABA derivatives: to
// its own ABA); sinew's ratio to its own RNEA (ABA) must not be larger.
const Target kTargets[] = {
    {"panda7", "rnea", Versus::Kdl, 0.50},
    {"panda7", "nle", Versus::Kdl, 0.26},
    {"panda7", "gravity", Versus::Kdl, 0.32},
    {"panda7", "crba", Versus::Kdl, 0.21},
    {"panda7", "aba", Versus::Kdl, 0.44},
    {"talos_reduced", "rnea", Versus::Mujoco, 0.57},
    {"talos_reduced", "nle", Versus::Mujoco, 0.61},
    {"talos_reduced", "crba", Versus::Mujoco, 0.38},
    {"talos_reduced", "aba", Versus::Mujoco, 0.78},
    {"panda7", "minverse", Versus::OwnRnea, 1.5},
    {"talos_reduced", "minverse", Versus::OwnRnea, 2.0},
    {"panda7", "centroidal", Versus::OwnRnea, 0.69},
    {"talos_reduced", "centroidal", Versus::OwnRnea, 0.66},
    {"panda7", "rnea_derivatives", Versus::OwnRnea, 3.5},
    {"talos_reduced", "rnea_derivatives", Versus::OwnRnea, 3.8},
    {"panda7", "aba_derivatives", Versus::OwnAba, 2.3},
    {"talos_reduced", "aba_derivatives", Versus::OwnAba, 2.9},
};

struct Prepared {
  BenchModel model;
  std::string urdf;  ///< the file all three libraries load
  bool temporary = false;
  DynCases cases;
  std::vector<DynBenchRow> rows;
};

std::string fmt(const std::optional<double>& x, const char* f = "%.0f") {
  if (!x || std::isnan(*x)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, *x);
  return buf;
}

std::optional<double> ratio(double a, const std::optional<double>& b) {
  if (!b || !(*b > 0) || std::isnan(a)) return std::nullopt;
  return a / *b;
}

const char* versus_name(Versus v) {
  return v == Versus::Kdl ? "KDL" : v == Versus::Mujoco ? "MuJoCo" : v == Versus::OwnRnea ? "own RNEA" : "own ABA";
}

void print_tables(const std::vector<Prepared>& all, const char* how) {
  std::printf("\n# Dynamics: ns per call (median; %s)\n", how);
  for (const Prepared& p : all) {
    std::printf("\n## %s (nq %d, nv %d%s%s)\n\n", p.model.name.c_str(), p.cases.nq, p.cases.nv,
                p.model.free_flyer ? ", free flyer" : "", p.model.free_flyer ? "" : (", KDL chain to " + p.cases.tip).c_str());
    std::optional<double> own_rnea;
    for (const DynBenchRow& r : p.rows)
      if (r.algorithm == "rnea") own_rnea = r.sinew_ns;
    std::printf("| row | sinew | KDL | MuJoCo | sinew/KDL | sinew/MuJoCo | sinew/own RNEA |\n"
                "|---|---:|---:|---:|---:|---:|---:|\n");
    for (const DynBenchRow& r : p.rows)
      std::printf("| %s | %s | %s | %s | %s | %s | %s |\n", r.algorithm.c_str(), fmt(r.sinew_ns).c_str(),
                  fmt(r.kdl_ns).c_str(), fmt(r.mujoco_ns).c_str(), fmt(ratio(r.sinew_ns, r.kdl_ns), "%.2f").c_str(),
                  fmt(ratio(r.sinew_ns, r.mujoco_ns), "%.2f").c_str(), fmt(ratio(r.sinew_ns, own_rnea), "%.2f").c_str());
    for (const std::string& n : p.cases.notes) std::printf("\n- %s", n.c_str());
    std::printf("\n");
  }
  std::printf("\n## Targets (issue 3; dynamics-anchors.md)\n\n| model | row | ratio | value | target | status |\n"
              "|---|---|---|---:|---:|---|\n");
  for (const Target& t : kTargets) {
    std::optional<double> value;
    for (const Prepared& p : all) {
      if (p.model.name != t.model) continue;
      std::optional<double> own_rnea, own_aba;
      for (const DynBenchRow& r : p.rows) {
        if (r.algorithm == "rnea") own_rnea = r.sinew_ns;
        if (r.algorithm == "aba") own_aba = r.sinew_ns;
      }
      for (const DynBenchRow& r : p.rows)
        if (r.algorithm == t.algorithm)
          value = ratio(r.sinew_ns, t.versus == Versus::Kdl       ? r.kdl_ns
                                    : t.versus == Versus::Mujoco  ? r.mujoco_ns
                                    : t.versus == Versus::OwnRnea ? own_rnea
                                                                  : own_aba);
    }
    std::printf("| %s | %s | sinew/%s | %s | <= %.2f | %s |\n", t.model, t.algorithm, versus_name(t.versus),
                fmt(value, "%.3f").c_str(), t.limit, !value ? "not measured" : *value <= t.limit ? "met" : "NOT met");
  }
  std::fflush(stdout);
}

std::string case_name(const Prepared& p, const TimedCase& c) {
  return "dyn/" + p.model.name + "/" + c.algorithm + "/" + library_name(c.library);
}

bool starts_with(const char* s, const char* prefix) { return std::strncmp(s, prefix, std::strlen(prefix)) == 0; }

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  bool table_only = false;
  double seconds = 0.2;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--table") == 0) table_only = true;
    else if (starts_with(argv[i], "--seconds=")) seconds = std::atof(argv[i] + 10);
    else if (starts_with(argv[i], "--models=")) only = std::string(",") + (argv[i] + 9) + ",";
    else {
      std::fprintf(stderr, "unknown argument %s\nusage: %s [--table [--seconds=S]] [--models=a,b] [GB flags]\n",
                   argv[i], argv[0]);
      return 2;
    }
  }

  std::vector<Prepared> all;
  try {
    for (const BenchModel& m : bench_models()) {
      if (!only.empty() && only.find("," + m.name + ",") == std::string::npos) continue;
      Prepared p{m, std::string(SINEW_MODELS_DIR) + "/" + m.file, false, {}, {}};
      if (!m.remove.empty()) {
        p.urdf = write_urdf_without(p.urdf, m.remove);
        p.temporary = true;
      }
      DynBenchOptions o;
      o.urdf_path = p.urdf;
      o.free_flyer = m.free_flyer;
      o.seconds_per_case = seconds;
      p.cases = make_dyn_cases(o);
      all.push_back(std::move(p));
    }
  } catch (const sinew::Error& e) {
    std::fprintf(stderr, "bench_dynamics: %s\n", e.what());
    return 1;
  }

  if (table_only) {
    for (Prepared& p : all) {
      std::vector<std::optional<double>> ns;
      for (const TimedCase& c : p.cases.cases) ns.push_back(time_case_ns(c, kKinSamples, seconds));
      p.rows = assemble_dyn_rows(p.cases, ns);
    }
    print_tables(all, "run_dyn_bench protocol: 1000 samples, warm-up, ~1 ms repeats, median of repeats");
  } else {
    constexpr benchmark::IterationCount kBatch = 100;
    for (const Prepared& p : all)
      for (const TimedCase& c : p.cases.cases)
        benchmark::RegisterBenchmark(case_name(p, c).c_str(),
                                     [&c](benchmark::State& st) {
                                       while (st.KeepRunningBatch(kBatch)) c.run(kBatch);
                                     })
            ->Unit(benchmark::kNanosecond)
            ->MinWarmUpTime(0.05)
            ->MinTime(0.01)
            ->Repetitions(21)
            ->ReportAggregatesOnly(true);
    MedianCollector reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    for (Prepared& p : all) {
      std::vector<std::optional<double>> ns;
      for (const TimedCase& c : p.cases.cases) {
        const auto it = reporter.median_ns.find(case_name(p, c));
        ns.push_back(it == reporter.median_ns.end() ? std::nullopt : std::optional<double>(it->second));
      }
      p.rows = assemble_dyn_rows(p.cases, ns);
    }
    print_tables(all, "Google Benchmark, median of 21 repetitions of 10 ms, 1000 samples cycled");
  }
  for (const Prepared& p : all)
    if (p.temporary) std::remove(p.urdf.c_str());
  benchmark::Shutdown();
  return 0;
}
