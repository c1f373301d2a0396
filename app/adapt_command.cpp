// mfp adapt (with --resume and the uniform baseline) and mfp compare.
#include "adapt_run.hpp"
#include "commands.hpp"

#include "mfp/core/error.hpp"
#include "mfp/core/timer.hpp"
#include "mfp/io/adapt_output.hpp"
#include "mfp/io/plot.hpp"
#include "mfp/io/run_folder.hpp"
#include "mfp/io/writers.hpp"
#include "mfp/solver/processes.hpp"

#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace mfp::app {

namespace fs = std::filesystem;
using core::InputError;

Progress::Progress(bool enabled, std::string label, int levels)
    : enabled_(enabled && ::isatty(2) == 1), label_(std::move(label)), levels_(levels) {}

void Progress::phase(int level, const char* name) {
  if (!enabled_) return;
  static const char* phases[] = {"generate", "solve", "estimate", "fit"};
  int step = 0;
  for (int k = 0; k < 4; ++k)
    if (std::string(name) == phases[k]) step = k;
  const int width = 24;
  const int done = static_cast<int>(std::lround(width * (level + step / 4.0) / std::max(1, levels_)));
  std::string bar(static_cast<std::size_t>(std::clamp(done, 0, width)), '#');
  bar.resize(width, '.');
  std::fprintf(stderr, "\r\033[K%s [%s] level %d/%d: %s ...", label_.c_str(), bar.c_str(), level, levels_ - 1, name);
  std::fflush(stderr);
  drawn_ = true;
}

void Progress::clear() {
  if (!drawn_) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  drawn_ = false;
}

RunOutcome adapt_run(const io::Case& c, const solver::Problem& problem, adapt::AdaptOptions options, const fs::path& dir,
                     const AdaptFlags& flags, const std::string& label, bool level_lines) {
  // Options that are valid for a solve but not for the loop (a solve's basis that leaves no
  // higher one for the estimate), refused before anything is written.
  if (const std::string why = options.validate(c.solver.basis); !why.empty())
    throw InputError(c.ref(c.keys.count("adapt.estimate_basis") ? "adapt.estimate_basis" : "solver.basis"), "mfp adapt: " + why);
  RunOutcome out;
  core::Stopwatch clock;
  const bool exact = c.surface() ? static_cast<bool>(problem.surface.exact) : static_cast<bool>(problem.exact);
  const std::string mode = options.mode == adapt::Mode::Uniform ? "uniform" : "adaptive";
  io::RunFolder folder(dir, c.file, c.name, mode);
  adapt::AdaptInputs in;
  if (const io::SurfaceGeometry* sg = c.surface()) {
    in.model = &sg->model;
    in.initial3 = sg->metric;
  } else {
    in.domain = &c.flat().domain;
    in.initial = c.flat().metric.field;
  }
  in.generator = c.generator;
  in.solver = c.solver;
  in.adapt = options;
  in.problem = problem;

  if (flags.resume) {
    out.levels = folder.resumable_levels();
    if (!out.levels.empty()) {
      const io::LevelRecord& last = out.levels.back();
      const std::string stop = adapt::stop_after(
          options, last.level, last.points, adapt::headline_error(options, exact, last.err_max, last.err_rms, last.est_max, last.est_rms));
      out.resumed_levels = out.levels.size();
      if (!stop.empty()) {
        out.stop_reason = stop;
        out.seconds = clock.seconds();
        return out;
      }
      in.first_level = last.level + 1;
      if (options.mode == adapt::Mode::Adaptive) {
        if (in.model) in.first_field3 = folder.next_background3(last);
        else in.first_field = folder.next_background(last);
      }
      std::printf("%s: resuming after level %d (%s)\n", label.c_str(), last.level, dir.string().c_str());
    }
  }
  // Across processes every one has read the folder (the same levels) before rank 0 starts
  // rewriting it.
  solver::any_process(false);
  folder.start(in.first_level);

  Progress progress(flags.progress, label, options.levels);
  in.on_phase = [&](int level, const char* name) {
    activity() = label + " level " + std::to_string(level) + ": " + name;
    progress.phase(level, name);
  };
  auto write_tables = [&] { folder.write_tables(out.levels, {{label, "", out.levels}}); };
  bool ran_a_level = false;
  auto on_level = [&](const adapt::LevelResult& r) {
    std::vector<double> err;
    io::NodeColumns columns{{"uh", &r.uh}};
    if (exact) {
      err.resize(r.uh.size());
      for (std::size_t i = 0; i < err.size(); ++i) err[i] = r.uh[i] - r.exact[i];
      columns.push_back({"uexact", &r.exact});
      columns.push_back({"err", &err});
    }
    columns.push_back({"est", &r.estimate});
    if (exact && !r.truncation.empty()) columns.push_back({"tau", &r.truncation});
    const io::LevelRecord record = flags.timings ? io::level_record(r, exact) : io::without_timings(io::level_record(r, exact));
    folder.write_level(
        r, record, c.name + " " + mode + " level " + std::to_string(r.level) + ": " + std::to_string(r.cloud.size()) + " points", columns);
    if (!r.next.empty()) spdlog::info("{} level {}: {}", label, r.level, r.fit.brief_report());
    out.levels.push_back(record);
    write_tables();
    ran_a_level = true;
  };
  adapt::AdaptResult result = adapt::run_adaptive(in, on_level, [&](const std::string& line) {
    if (!level_lines) return;
    progress.clear();
    std::printf("%s: %s\n", label.c_str(), line.c_str());
    std::fflush(stdout);
  });
  progress.clear();
  spdlog::info("{}: {}", label, result.brief_report());
  out.stop_reason = result.stop_reason;
  out.failed = result.failed;
  out.seconds = clock.seconds();
  // A resumed run that ran no new level (its first stopped at once) still gets its tables;
  // a run whose level 0 failed leaves no run record behind.
  if (!ran_a_level && !out.levels.empty()) write_tables();
  if (out.levels.empty()) folder.forget_empty_run();
  return out;
}

std::vector<std::pair<double, double>> points_error(const std::vector<io::LevelRecord>& levels) {
  std::vector<std::pair<double, double>> out;
  for (const auto& r : levels) out.emplace_back(static_cast<double>(r.points), r.exact ? r.err_max : r.est_max);
  return out;
}

void print_table(const std::string& label, const RunOutcome& run) {
  std::printf("\n%s\n%6s %10s %12s %12s %12s %12s %9s %9s\n", label.c_str(), "level", "points", "err_max", "err_rms", "est_max",
              "effectivity", "alpha_1.1", "time [s]");
  for (const auto& r : run.levels) {
    char err_max[16] = "-", err_rms[16] = "-", eff[16] = "-";
    if (r.exact) {
      std::snprintf(err_max, sizeof err_max, "%.3e", r.err_max);
      std::snprintf(err_rms, sizeof err_rms, "%.3e", r.err_rms);
      std::snprintf(eff, sizeof eff, "%.2f", r.effectivity);
    }
    std::printf("%6d %10zu %12s %12s %12.3e %12s %9.3f %9.2f\n", r.level, r.points, err_max, err_rms, r.est_max, eff, r.alpha, r.t_total);
  }
  const bool exact = !run.levels.empty() && run.levels.back().exact;
  std::printf("stopped: %s; rate over the last %zu levels: %.2f (error ~ points^-rate, least squares in log-log of %s)\n",
              run.stop_reason.c_str(), std::min<std::size_t>(4, run.levels.size()), -io::loglog_slope(points_error(run.levels), 4),
              exact ? "err_max" : "est_max");
}

int run_adapt(const std::string& path, const std::string& out_dir, const AdaptFlags& flags) {
  const io::Case c = io::read_case(path);
  if (!c.problem) throw InputError(c.ref("problem"), "mfp adapt needs a problem section (see docs/case-files.md)");
  check_processes(c);
  const fs::path dir = out_dir.empty() ? c.output_dir : out_dir;
  const bool baseline = flags.baseline || c.adapt_baseline;
  if (baseline && c.adapt.mode == adapt::Mode::Uniform)
    throw InputError(c.ref("adapt.mode"), "--baseline runs the uniform baseline next to an adaptive run; mode is uniform already");
  return io::located(c, [&] {
    const solver::Problem problem = io::make_problem(c);
    const std::string label = c.adapt.mode == adapt::Mode::Uniform ? "uniform" : "adaptive";
    const RunOutcome main_run = adapt_run(c, problem, c.adapt, dir, flags, label);
    std::vector<io::ReportRun> report{{label, "", main_run.levels}};
    RunOutcome uniform;
    if (baseline && !main_run.failed) {
      adapt::AdaptOptions u = c.adapt;
      u.mode = adapt::Mode::Uniform;
      uniform = adapt_run(c, problem, u, dir / "uniform", flags, "uniform");
      report.push_back({"uniform", "uniform", uniform.levels});
      io::OutputSet table(dir);
      table.add("report.html", io::adapt_report_html(c.name, report));
      table.commit();
    }
    print_table(label, main_run);
    if (baseline && !main_run.failed) print_table("uniform", uniform);
    std::printf("wrote %s/convergence.csv, report.html, level-NN/%s\n", dir.string().c_str(), baseline ? ", uniform/" : "");
    for (const RunOutcome* run : {&main_run, static_cast<const RunOutcome*>(&uniform)})
      if (run->failed) {
        std::fprintf(stderr, "mfp: %s: %s (the completed levels are kept)\n", path.c_str(), run->stop_reason.c_str());
        return 3;
      }
    return 0;
  });
}

// mfp compare: the convergence tables of several runs side by side, with fitted rates and
// one log-log plot.
int run_compare(const std::vector<std::string>& dirs, const std::string& plot_path) {
  struct Run {
    std::string dir;
    std::vector<std::pair<double, double>> points_err;
    bool exact = true;
  };
  std::vector<Run> runs;
  for (const std::string& dir : dirs) {
    const std::vector<io::LevelRecord> levels = io::read_convergence_csv((fs::path(dir) / "convergence.csv").string());
    Run run{dir, points_error(levels), true};
    for (const io::LevelRecord& r : levels) run.exact = run.exact && r.exact;
    runs.push_back(std::move(run));
  }
  auto name_of = [](const std::string& dir) {
    const fs::path p = fs::path(dir).lexically_normal();
    const std::string leaf = (p.has_filename() ? p.filename() : p.parent_path().filename()).string();
    if (leaf == "uniform") return p.parent_path().filename().string() + "/uniform";
    return leaf;
  };
  std::size_t rows = 0;
  std::printf("%6s", "level");
  for (const Run& r : runs) {
    std::printf(" | %-26s", name_of(r.dir).substr(0, 26).c_str());
    rows = std::max(rows, r.points_err.size());
  }
  std::printf("\n%6s", "");
  for (const Run& r : runs) std::printf(" | %10s %15s", "points", r.exact ? "err_max" : "est_max");
  std::printf("\n");
  for (std::size_t k = 0; k < rows; ++k) {
    std::printf("%6zu", k);
    for (const Run& r : runs) {
      if (k < r.points_err.size()) std::printf(" | %10.0f %15.3e", r.points_err[k].first, r.points_err[k].second);
      else std::printf(" | %10s %15s", "", "");
    }
    std::printf("\n");
  }
  std::printf("%6s", "rate");
  for (const Run& r : runs) std::printf(" | %26.2f", -io::loglog_slope(r.points_err, 4));
  std::printf("\n(rate: error ~ points^-rate, least squares in log-log over the last 4 levels)\n");
  if (!plot_path.empty()) {
    std::vector<io::PlotSeries> series;
    bool exact = true;
    for (const Run& r : runs) {
      series.push_back({name_of(r.dir), r.points_err, name_of(r.dir).find("uniform") != std::string::npos, 4});
      exact = exact && r.exact;
    }
    const std::string what = exact ? "max nodal error" : "estimated max nodal error";
    // -o names a folder, as for every other command (the plot is FOLDER/compare.svg); a name
    // ending in .svg is the plot file itself.
    fs::path p(plot_path);
    if (p.extension() != ".svg") p /= "compare.svg";
    io::OutputSet plot(p.has_parent_path() ? p.parent_path() : fs::path("."));
    plot.add(p.filename().string(), io::loglog_svg("mfp compare: " + what + " against points", "points N", what, series));
    plot.commit();
    std::printf("plot: %s\n", p.string().c_str());
  }
  return 0;
}

}  // namespace mfp::app
