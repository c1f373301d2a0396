// mfp bench: the paper's Table 2 for generator cases, and the adaptive-against-uniform
// table for cases with a problem and an adapt section.
#include "adapt_run.hpp"
#include "commands.hpp"

#include "mfp/core/error.hpp"
#include "mfp/io/plot.hpp"
#include "mfp/io/run_folder.hpp"
#include "mfp/io/writers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace mfp::app {

namespace fs = std::filesystem;
using core::InputError;

namespace {

// The paper's Table 2 for every case: nodes, alpha_1.1, mean NC_1.1, % of interior nodes
// with alpha >= 0.6 and with NC_1.1 in [2, 6], generation time.
int run_table2(const std::vector<std::string>& files, const std::string& root) {
  std::printf("%-14s %7s %8s %9s %11s %13s %18s %9s\n", "case", "patches", "nodes", "alpha_1.1", "mean NC_1.1", "alpha>=0.6 [%]",
              "NC_1.1 in [2,6] [%]", "time [s]");
  int failures = 0;
  for (const std::string& f : files) {
    try {
      const io::Case c = io::read_case(f);
      const Generated g = generate_and_write(c, (std::filesystem::path(root) / c.name).string());
      std::printf("%-14s %7zu %8zu %9.3f %11.2f %13.1f %18.1f %9.2f\n", c.name.c_str(), g.patches, g.points, g.quality.alpha_r,
                  g.quality.nc_mean, 100.0 * g.quality.fraction_alpha_06, 100.0 * g.quality.fraction_nc_2_6, g.seconds);
      std::fflush(stdout);
    } catch (const InputError& e) {
      std::fprintf(stderr, "mfp: %s\n", e.what());
      ++failures;
    }
  }
  std::printf("(interior nodes; measured with r = 1.1 in each case's metric; clouds in %s/<case>/)\n", root.c_str());
  return failures > 0 ? 2 : 0;
}

// Every adaptive case adaptively and uniformly: levels, final points, final max error (the
// estimate without an exact solution), rate over the last four levels, the effectivity
// over the last four levels (mean, min-max), the wall time, and, on the adaptive row, the
// uniform run's and the peer's error at the adaptive run's final points (log-log
// interpolation; ~ marks an extrapolation along the fitted rate of the last four levels).
int run_adaptive_table(const std::vector<std::string>& files, const std::string& root, const std::string& peer_dir) {
  std::printf("%-22s %-9s %6s %12s %14s %6s %11s %13s %8s %14s %14s\n", "case", "mode", "levels", "final points", "final err_max", "rate",
              "effectivity", "eff. range", "time [s]", "uniform at N", "peer at N");
  int failures = 0;
  // log(adaptive err_max / the other's err_max at the adaptive run's final points), per case
  // with an exact solution: the summary lines after the table.
  std::vector<double> vs_uniform, vs_peer;
  // Issue 13's targets over the adaptive runs with an exact solution: the rate over the last
  // four levels >= 0.9, the effectivity within [0.5, 2] on them, no level's err_max above
  // 1.5x the previous one's.
  int exact_runs = 0, rate_met = 0, effectivity_met = 0, jumps_met = 0;
  // The curve's error at n points, printed into `column` ("~" when extrapolated, "-" when
  // unknown); returned for the summary.
  auto equal_points = [](const std::vector<std::pair<double, double>>& curve, double n, std::string& column) {
    bool extrapolated = false;
    const double v = io::loglog_at(curve, n, 4, &extrapolated);
    char buf[32] = "-";
    if (std::isfinite(v)) std::snprintf(buf, sizeof buf, "%s%.3e", extrapolated ? "~" : "", v);
    column = buf;
    return v;
  };
  for (const std::string& f : files) {
    try {
      const io::Case c = io::read_case(f);
      const fs::path dir = fs::path(root) / c.name;
      std::vector<io::ReportRun> report;
      RunOutcome runs[2];
      for (int m = 0; m < 2; ++m) {
        adapt::AdaptOptions o = c.adapt;
        const bool uniform = m == 1;
        o.mode = uniform ? adapt::Mode::Uniform : adapt::Mode::Adaptive;
        const std::string label = uniform ? "uniform" : "adaptive";
        runs[m] = io::located(c, [&] {
          return adapt_run(c, io::make_problem(c), o, uniform ? dir / "uniform" : dir,
                           AdaptFlags{.resume = false, .baseline = false, .progress = false}, c.name + " " + label, false);
        });
        report.push_back({label, uniform ? "uniform" : "", runs[m].levels});
      }
      std::vector<std::pair<double, double>> peer;
      if (!peer_dir.empty()) {
        const fs::path table = fs::path(peer_dir) / c.name / "convergence.csv";
        std::error_code ec;
        if (fs::exists(table, ec)) peer = points_error(io::read_convergence_csv(table.string()));
      }
      for (int m = 0; m < 2; ++m) {
        const RunOutcome& run = runs[m];
        const std::string label = m == 1 ? "uniform" : "adaptive";
        if (run.levels.empty()) {
          // Level 0 failed: nothing to tabulate but the failure.
          std::printf("%-22s %-9s %6d %12s %14s %6s %11s %13s %8.1f  FAILED\n", c.name.c_str(), label.c_str(), 0, "-", "-", "-", "-", "-",
                      run.seconds);
          std::fprintf(stderr, "mfp: %s: %s\n", f.c_str(), run.stop_reason.c_str());
          ++failures;
          continue;
        }
        const auto& last = run.levels.back();
        double mean = 0.0, lo = INFINITY, hi = 0.0;
        const std::size_t k0 = run.levels.size() - std::min<std::size_t>(4, run.levels.size());
        for (std::size_t k = k0; k < run.levels.size(); ++k) {
          mean += run.levels[k].effectivity;
          lo = std::min(lo, run.levels[k].effectivity);
          hi = std::max(hi, run.levels[k].effectivity);
        }
        mean /= static_cast<double>(run.levels.size() - k0);
        char range[40] = "-", mean_s[16] = "-";
        if (last.exact) {
          std::snprintf(range, sizeof range, "%.2f-%.2f", lo, hi);
          std::snprintf(mean_s, sizeof mean_s, "%.2f", mean);
        }
        const double n = static_cast<double>(last.points);
        std::string uniform_at, peer_at;
        auto compare = [&](const std::vector<std::pair<double, double>>& other, std::string& column, std::vector<double>& logs) {
          const double v = equal_points(other, n, column);
          if (last.exact && last.err_max > 0.0 && std::isfinite(v) && v > 0.0) logs.push_back(std::log(last.err_max / v));
        };
        const double rate = -io::loglog_slope(points_error(run.levels), 4);
        if (m == 0 && last.exact) {
          ++exact_runs;
          rate_met += rate >= 0.9;
          effectivity_met += lo >= 0.5 && hi <= 2.0;
          bool jumps = true;
          for (std::size_t k = 1; k < run.levels.size(); ++k) jumps = jumps && run.levels[k].err_max <= 1.5 * run.levels[k - 1].err_max;
          jumps_met += jumps;
        }
        if (m == 0 && !runs[1].levels.empty()) compare(points_error(runs[1].levels), uniform_at, vs_uniform);
        if (m == 0 && !peer.empty()) compare(peer, peer_at, vs_peer);
        std::printf("%-22s %-9s %6zu %12zu %14.3e %6.2f %11s %13s %8.1f %14s %14s%s\n", c.name.c_str(), label.c_str(), run.levels.size(),
                    last.points, last.exact ? last.err_max : last.est_max, rate, mean_s, range, run.seconds, uniform_at.c_str(),
                    peer_at.c_str(), run.failed ? "  FAILED" : "");
        std::fflush(stdout);
        if (run.failed) {
          std::fprintf(stderr, "mfp: %s: %s\n", f.c_str(), run.stop_reason.c_str());
          ++failures;
        }
      }
      io::OutputSet out(dir);
      out.add("report.html", io::adapt_report_html(c.name, report));
      out.commit();
    } catch (const InputError& e) {
      std::fprintf(stderr, "mfp: %s\n", e.what());
      ++failures;
    }
  }
  // Lower on K of M, within 2x on J, and the geometric mean of the ratios.
  auto summary = [](const char* what, const std::vector<double>& logs) {
    if (logs.empty()) return;
    double sum = 0.0;
    int lower = 0, within2 = 0;
    for (double l : logs) {
      sum += l;
      lower += l < 0.0;
      within2 += l <= std::log(2.0);
    }
    std::printf("against %s: adaptive err_max lower on %d of %zu cases, within 2x on %d; geometric mean of the ratio %.2f\n", what, lower,
                logs.size(), within2, std::exp(sum / static_cast<double>(logs.size())));
  };
  summary("uniform", vs_uniform);
  summary("the peer", vs_peer);
  if (exact_runs > 0)
    std::printf(
        "targets (adaptive runs with an exact solution): rate >= 0.9 on %d of %d cases, effectivity within [0.5, 2] on %d, no level "
        "above 1.5x the previous on %d\n",
        rate_met, exact_runs, effectivity_met, jumps_met);
  std::printf(
      "(error ~ points^-rate over the last 4 levels; effectivity = est_max / err_max over the last 4 levels; at N: the run's "
      "err_max at the adaptive run's final points, ~ extrapolated; against: the adaptive err_max over the other's at N, cases with "
      "an exact solution; runs and reports in %s/<case>/)\n",
      root.c_str());
  return failures > 0 ? 3 : 0;
}

}  // namespace

int run_bench(const std::vector<std::string>& paths, const std::string& out_dir, const std::string& peer_dir) {
  const std::vector<std::string> files = case_files(paths);
  const std::string root = out_dir.empty() ? std::string("out/bench") : out_dir;
  std::vector<std::string> generation, adaptive;
  for (const std::string& f : files) {
    // A case with a problem and an adapt section is an adaptive benchmark.
    bool is_adaptive = false;
    try {
      const io::Case c = io::read_case(f);
      is_adaptive = c.problem && c.has_adapt;
    } catch (const InputError&) {
      // Reported by the table that loads it.
    }
    (is_adaptive ? adaptive : generation).push_back(f);
  }
  int code = 0;
  if (!generation.empty()) code = std::max(code, run_table2(generation, root));
  if (!adaptive.empty()) {
    if (!generation.empty()) std::printf("\n");
    code = std::max(code, run_adaptive_table(adaptive, root, peer_dir));
  }
  return code;
}

}  // namespace mfp::app
