// mfp adapt (with --resume and the uniform baseline) and mfp compare.
#include "adapt_run.hpp"
#include "commands.hpp"

#include "mfp/core/error.hpp"
#include "mfp/core/timer.hpp"
#include "mfp/io/adapt_output.hpp"
#include "mfp/io/metric_spec.hpp"
#include "mfp/io/plot.hpp"
#include "mfp/io/writers.hpp"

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

namespace {

// FNV-1a of the case file's bytes: --resume refuses a folder written from another case.
std::string case_fingerprint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::uint64_t h = 1469598103934665603ull;
  char ch;
  while (in.get(ch)) {
    h ^= static_cast<unsigned char>(ch);
    h *= 1099511628211ull;
  }
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The completed levels in dir: level-00, level-01, ... while each has its level.json (the
// last file a level writes) and cloud.csv.
std::vector<io::LevelRecord> completed_levels(const fs::path& dir) {
  std::vector<io::LevelRecord> out;
  for (int k = 0;; ++k) {
    const fs::path folder = dir / io::level_folder(k);
    std::error_code ec;
    if (!fs::exists(folder / "level.json", ec) || !fs::exists(folder / "cloud.csv", ec)) break;
    try {
      io::LevelRecord r = io::level_record_from_json(nlohmann::json::parse(read_file(folder / "level.json")));
      if (r.level != k) break;
      out.push_back(std::move(r));
    } catch (const std::exception&) {
      break;
    }
  }
  return out;
}

// Removes the level folders from `first` on, and the temporaries (.NAME.tmp) that a killed
// run leaves, so that a new or resumed run never mixes with stale files.
void remove_levels_from(const fs::path& dir, int first) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("level-", 0) == 0 && name.size() > 6 && std::all_of(name.begin() + 6, name.end(), ::isdigit) &&
        std::stoi(name.substr(6)) >= first)
      fs::remove_all(e.path(), ec);
    else if (name.size() > 5 && name.front() == '.' && name.ends_with(".tmp") && e.is_regular_file(ec))
      fs::remove(e.path(), ec);
  }
}

}  // namespace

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

RunOutcome adapt_run(const Loaded& l, const solver::Problem& problem, adapt::AdaptOptions options, const fs::path& dir,
                     const AdaptFlags& flags, const std::string& label, bool level_lines) {
  const bool resume = flags.resume, progress_bar = flags.progress;
  RunOutcome out;
  core::Stopwatch clock;
  const bool exact = static_cast<bool>(problem.exact);
  const std::string fingerprint = case_fingerprint(l.c.file);
  const std::string mode = options.mode == adapt::Mode::Uniform ? "uniform" : "adaptive";
  adapt::AdaptInputs in;
  in.domain = &l.domain;
  in.initial = l.c.metric.field;
  in.generator = l.c.generator;
  in.solver = l.c.solver;
  in.adapt = options;
  in.problem = problem;

  if (resume) {
    std::error_code ec;
    const fs::path run_json = dir / "run.json";
    if (fs::exists(run_json, ec)) {
      nlohmann::json j;
      try {
        j = nlohmann::json::parse(read_file(run_json));
      } catch (const std::exception&) {
        throw InputError({run_json.string(), 0, 0, "--resume"}, "unreadable run record; run without --resume");
      }
      if (j.value("case_fingerprint", "") != fingerprint || j.value("mode", "") != mode)
        throw InputError({run_json.string(), 0, 0, "--resume"},
                         "this folder holds a run of another case file (or mode); run without --resume or choose another -o");
      out.levels = completed_levels(dir);
    }
    if (!out.levels.empty()) {
      const io::LevelRecord& last = out.levels.back();
      const std::string stop = adapt::stop_after(
          options, last.level, last.points, adapt::headline_error(options, exact, last.err_max, last.err_rms, last.est_max, last.est_rms));
      if (!stop.empty()) {
        out.stop_reason = stop;
        out.resumed_levels = out.levels.size();
        out.seconds = clock.seconds();
        return out;
      }
      in.first_level = last.level + 1;
      if (options.mode == adapt::Mode::Adaptive) {
        const fs::path bg = dir / io::level_folder(last.level) / "background.csv";
        if (!last.has_next || !fs::exists(bg, ec))
          throw InputError({bg.string(), 0, 0, "--resume"}, "the last complete level has no background.csv; run without --resume");
        std::vector<core::Vec2> pts;
        std::vector<core::Metric2> ms;
        io::read_background_points(bg.string(), "--resume", pts, ms);
        in.first_field = std::make_shared<core::SmoothBackgroundMesh>(std::move(pts), std::move(ms));
      }
      out.resumed_levels = out.levels.size();
      std::printf("%s: resuming after level %d (%s)\n", label.c_str(), last.level, dir.string().c_str());
    }
  }
  remove_levels_from(dir, in.first_level);
  {
    io::OutputSet run(dir);
    nlohmann::json j;
    j["case"] = l.c.name;
    j["case_file"] = l.c.file;
    j["case_fingerprint"] = fingerprint;
    j["mode"] = mode;
    run.add("run.json", j.dump(2) + "\n");
    run.commit();
  }

  Progress progress(progress_bar, label, options.levels);
  in.on_phase = [&](int level, const char* name) { progress.phase(level, name); };
  auto write_tables = [&] {
    io::OutputSet table(dir);
    table.add("convergence.csv", io::convergence_csv(out.levels));
    table.add("report.html", io::adapt_report_html(l.c.name, {{label, "", out.levels}}));
    table.commit();
  };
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
    const io::LevelRecord record = flags.timings ? io::level_record(r, exact) : io::without_timings(io::level_record(r, exact));
    io::OutputSet level(dir / io::level_folder(r.level));
    level.add("cloud.csv", io::cloud_csv(r.cloud, r.quality, columns));
    level.add("cloud.vtu", io::cloud_vtu(r.cloud, r.quality, columns));
    level.add("cloud.svg", io::cloud_svg(r.cloud, r.quality, r.boundary,
                                         l.c.name + " " + mode + " level " + std::to_string(r.level) + ": " +
                                             std::to_string(r.cloud.size()) + " points"));
    if (!r.next.empty()) level.add("background.csv", io::background_csv(r.cloud.uv, r.next));
    level.add("level.json", io::to_json(record).dump(2) + "\n");  // last: it marks the level complete
    level.commit();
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
  out.stop_reason = result.stop_reason;
  out.failed = result.failed;
  out.seconds = clock.seconds();
  // A resumed run that ran no new level (its first stopped at once) still gets its tables.
  if (!ran_a_level && !out.levels.empty()) write_tables();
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
  Loaded l = load(path);
  if (l.c.model) throw InputError(l.c.ref("adapt"), "mfp adapt works on flat domains; surface models take mfp generate");
  if (!l.c.problem) throw InputError(l.c.ref("problem"), "mfp adapt needs a problem section (see docs/case-files.md)");
  const fs::path dir = out_dir.empty() ? l.c.output_dir : out_dir;
  const bool baseline = flags.baseline || l.c.adapt_baseline;
  if (baseline && l.c.adapt.mode == adapt::Mode::Uniform)
    throw InputError(l.c.ref("adapt.mode"), "--baseline runs the uniform baseline next to an adaptive run; mode is uniform already");
  try {
    const solver::Problem problem = io::make_problem(l.c, l.domain.size());
    const std::string label = l.c.adapt.mode == adapt::Mode::Uniform ? "uniform" : "adaptive";
    const RunOutcome main_run = adapt_run(l, problem, l.c.adapt, dir, flags, label);
    std::vector<io::ReportRun> report{{label, "", main_run.levels}};
    RunOutcome uniform;
    if (baseline && !main_run.failed) {
      adapt::AdaptOptions u = l.c.adapt;
      u.mode = adapt::Mode::Uniform;
      uniform = adapt_run(l, problem, u, dir / "uniform", flags, "uniform");
      report.push_back({"uniform", "uniform", uniform.levels});
      io::OutputSet table(dir);
      table.add("report.html", io::adapt_report_html(l.c.name, report));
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
  } catch (const InputError& e) {
    throw l.c.locate(e);
  }
  return 0;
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
    const std::string path = (fs::path(dir) / "convergence.csv").string();
    std::ifstream in(path);
    if (!in) throw InputError({path, 0, 0, ""}, "cannot open the convergence table (run mfp adapt first)");
    std::string line;
    std::getline(in, line);
    if (line.rfind("level,points,err_max,err_rms,est_max", 0) != 0)
      throw InputError({path, 1, 1, ""}, "not an mfp convergence.csv (unexpected header)");
    Run run{dir, {}, true};
    int line_no = 1;
    while (std::getline(in, line)) {
      ++line_no;
      std::vector<std::string> f;
      std::stringstream row(line);
      for (std::string v; std::getline(row, v, ',');) f.push_back(v);
      if (f.size() < 5) throw InputError({path, line_no, 1, ""}, "a row needs at least 5 fields");
      try {
        const double points = std::stod(f[1]);
        const bool has_err = !f[2].empty();
        run.exact = run.exact && has_err;
        run.points_err.emplace_back(points, std::stod(has_err ? f[2] : f[4]));
      } catch (const std::exception&) {
        throw InputError({path, line_no, 1, ""}, "a field is not a number");
      }
    }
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
      if (k < r.points_err.size())
        std::printf(" | %10.0f %15.3e", r.points_err[k].first, r.points_err[k].second);
      else
        std::printf(" | %10s %15s", "", "");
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
    const fs::path p(plot_path);
    io::OutputSet plot(p.has_parent_path() ? p.parent_path() : fs::path("."));
    plot.add(p.filename().string(), io::loglog_svg("mfp compare: " + what + " against points", "points N", what, series));
    plot.commit();
    std::printf("plot: %s\n", plot_path.c_str());
  }
  return 0;
}

}  // namespace mfp::app
