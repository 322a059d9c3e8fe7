// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The main() both benchmark binaries share (bench_kinematics, bench_dynamics): arguments, model
// preparation (bench_models(), fingers removed from panda7), then either Google Benchmark (median of
// 21 repetitions of 10 ms) or the --table protocol (time_case_ns), and the binary's own tables.
//
//   <binary> [GB flags]                                Google Benchmark, then the tables
//   <binary> --table [--seconds=S] [--models=a,b]      the anchors' protocol, no GB
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bench_models.hpp"
#include "kin_cases.hpp"
#include "sinew/error.hpp"
#include "urdf_edit.hpp"

namespace sinew::bench {

/// A table cell: "-" when absent or NaN.
inline std::string fmt(const std::optional<double>& x, const char* f = "%.0f") {
  if (!x || std::isnan(*x)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, *x);
  return buf;
}

/// a / b, absent when b is absent or not positive.
inline std::optional<double> ratio(double a, const std::optional<double>& b) {
  if (!b || !(*b > 0) || std::isnan(a)) return std::nullopt;
  return a / *b;
}

/// One model of the run: the URDF all libraries load, its cases and, after timing, its rows.
template <class Cases, class Row>
struct Prepared {
  BenchModel model;
  std::string urdf;
  bool temporary = false;
  Cases cases;
  std::vector<Row> rows;
};

/// make(urdf, free_flyer, seconds) builds a model's cases; assemble(cases, ns) its rows from the
/// median ns of every case (nullopt where not timed); print(all, protocol) the tables.
template <class Cases, class Row>
int run_bench_main(int argc, char** argv, const char* prefix, const char* table_protocol,
                   const std::function<Cases(const std::string&, bool, double)>& make,
                   const std::function<std::vector<Row>(const Cases&, const std::vector<std::optional<double>>&)>& assemble,
                   const std::function<void(const std::vector<Prepared<Cases, Row>>&, const char*)>& print,
                   int samples) {
  auto starts_with = [](const char* s, const char* p) { return std::strncmp(s, p, std::strlen(p)) == 0; };
  benchmark::Initialize(&argc, argv);
  bool table_only = false;
  double seconds = 0.2;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--table") == 0) table_only = true;
    else if (starts_with(argv[i], "--seconds=")) seconds = std::atof(argv[i] + 10);
    else if (starts_with(argv[i], "--models=")) only = std::string(",") + (argv[i] + 9) + ",";
    else {
      std::fprintf(stderr, "unknown argument %s\nusage: %s [--table [--seconds=S]] [--models=a,b] [GB flags]\n", argv[i], argv[0]);
      return 2;
    }
  }
  std::vector<Prepared<Cases, Row>> all;
  try {
    for (const BenchModel& m : bench_models()) {
      if (!only.empty() && only.find("," + m.name + ",") == std::string::npos) continue;
      Prepared<Cases, Row> p{m, std::string(SINEW_MODELS_DIR) + "/" + m.file, false, {}, {}};
      if (!m.remove.empty()) {
        p.urdf = write_urdf_without(p.urdf, m.remove);
        p.temporary = true;
      }
      p.cases = make(p.urdf, m.free_flyer, seconds);
      all.push_back(std::move(p));
    }
  } catch (const sinew::Error& e) {
    std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
    return 1;
  }
  auto case_name = [&](const Prepared<Cases, Row>& p, const TimedCase& c) {
    return std::string(prefix) + "/" + p.model.name + "/" + c.algorithm + "/" + library_name(c.library);
  };
  if (table_only) {
    for (auto& p : all) {
      std::vector<std::optional<double>> ns;
      for (const TimedCase& c : p.cases.cases) ns.push_back(time_case_ns(c, samples, seconds));
      p.rows = assemble(p.cases, ns);
    }
    print(all, table_protocol);
  } else {
    constexpr benchmark::IterationCount kBatch = 100;
    for (const auto& p : all)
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
    for (auto& p : all) {
      std::vector<std::optional<double>> ns;
      for (const TimedCase& c : p.cases.cases) {
        const auto it = reporter.median_ns.find(case_name(p, c));
        ns.push_back(it == reporter.median_ns.end() ? std::nullopt : std::optional<double>(it->second));
      }
      p.rows = assemble(p.cases, ns);
    }
    print(all, "Google Benchmark, median of 21 repetitions of 10 ms, 1000 samples cycled");
  }
  for (const auto& p : all)
    if (p.temporary) std::remove(p.urdf.c_str());
  benchmark::Shutdown();
  return 0;
}

}  // namespace sinew::bench
