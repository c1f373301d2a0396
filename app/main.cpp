// mfp: the command line. Sample runs:
//   mfp check cases/generator/plate-with-holes.yaml
//   mfp generate cases/generator/plate-with-holes.yaml -o out/plate
//   mfp solve cases/solver/poisson-square.yaml
// Exit codes: 0 success, 2 bad input (one line on stderr naming file:line:column and the
// key), 3 a numerical failure (reported, nothing written), 1 an internal error.
#include "mfp/adapt/loop.hpp"
#include "mfp/core/error.hpp"
#include "mfp/generator/generator.hpp"
#include "mfp/io/case.hpp"
#include "mfp/io/writers.hpp"
#include "mfp/solver/solver.hpp"

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <iostream>

namespace {

using mfp::core::InputError;

struct Loaded {
  mfp::io::Case c;
  mfp::generator::Domain domain;
};

Loaded load(const std::string& path) {
  mfp::io::Case c = mfp::io::read_case(path);
  if (c.model) return {std::move(c), {}};
  mfp::generator::Domain d = mfp::generator::Domain::build(c.geometry);
  return {std::move(c), std::move(d)};
}

// `mfp check`: the estimated point count must stay within generator.max_points.
void refuse_if_too_many(const Loaded& l, double ideal) {
  if (ideal > static_cast<double>(l.c.generator.max_points))
    throw InputError(l.c.ref("generator.max_points"),
                     "the metric asks for about " + std::to_string(std::llround(ideal)) +
                         " points, more than generator.max_points = " + std::to_string(l.c.generator.max_points));
}

int run_check_model(const Loaded& l, const std::string& path) {
  try {
    mfp::generator::validate_model(*l.c.model);
    double ideal = 0.0;
    for (const auto& patch : l.c.model->patches) {
      const auto gs = mfp::generator::generation_surface(patch);
      const auto domain = mfp::generator::Domain::build(patch.trim);
      ideal += mfp::generator::estimate_ideal_count(domain, mfp::generator::SurfaceMetricField(gs, l.c.metric3));
    }
    std::printf("check: %s is valid: %zu patches, model size %.6g; about %.0f points (integral of sqrt(det M))\n", path.c_str(),
                l.c.model->patches.size(), mfp::generator::model_size(*l.c.model), ideal);
    refuse_if_too_many(l, ideal);
  } catch (const InputError& e) {
    throw l.c.locate(e);
  }
  return 0;
}

int run_check(const std::string& path) {
  Loaded l = load(path);
  if (l.c.model) return run_check_model(l, path);
  try {
    const double ideal = mfp::generator::estimate_ideal_count(l.domain, *l.c.metric.field);
    std::printf("check: %s is valid: %zu curves, %zu loops, %zu cracks, area %.6g; about %.0f points (integral of sqrt(det M))\n",
                path.c_str(), l.c.geometry.curves.size(), l.c.geometry.loops.size(), l.c.geometry.cracks.size(),
                l.domain.area(), ideal);
    refuse_if_too_many(l, ideal);
  } catch (const InputError& e) {
    throw l.c.locate(e);
  }
  return 0;
}

mfp::generator::GeneratedCloud generate_cloud(const Loaded& l) {
  spdlog::info("generator: refinements {}, smoothing_sweeps {}, max_points {}, measure_r {}, smoothing_r {}",
               l.c.generator.refinements, l.c.generator.smoothing_sweeps, l.c.generator.max_points,
               l.c.generator.measure_r, l.c.generator.smoothing_r);
  try {
    return mfp::generator::generate(l.domain, *l.c.metric.field, l.c.generator);
  } catch (const InputError& e) {
    throw l.c.locate(e);
  }
}

int run_solve(const std::string& path, const std::string& out_dir) {
  Loaded l = load(path);
  if (!l.c.problem) throw InputError(l.c.ref("problem"), "mfp solve needs a problem section (see docs/case-files.md)");
  const mfp::generator::GeneratedCloud result = generate_cloud(l);
  std::printf("%s\n", result.summary.brief_report().c_str());
  mfp::solver::Solution sol;
  try {
    const mfp::solver::Problem problem = mfp::io::make_problem(l.c, l.domain.size());
    spdlog::info("solver: stencil_size {}, basis {}, linear_solver {}", l.c.solver.stencil_size,
                 l.c.solver.basis_size() == 6 ? "quadratic" : "cubic", static_cast<int>(l.c.solver.linear_solver));
    sol = mfp::solver::solve(result.cloud, problem, l.c.solver);
  } catch (const InputError& e) {
    throw l.c.locate(e);
  }
  std::printf("%s\n", sol.summary.brief_report().c_str());
  if (!sol.summary.converged) {
    std::fprintf(stderr, "mfp: %s: the solve failed: %s\n", path.c_str(), sol.summary.message.c_str());
    return 3;
  }
  std::vector<double> exact, err;
  mfp::solver::ErrorNorms norms;
  mfp::io::NodeColumns columns{{"uh", &sol.u}};
  if (l.c.problem->exact) {
    exact = mfp::io::exact_at(l.c, result.cloud);
    err.resize(exact.size());
    for (std::size_t i = 0; i < exact.size(); ++i) err[i] = sol.u[i] - exact[i];
    norms = mfp::solver::error_norms(sol.u, exact);
    columns.push_back({"uexact", &exact});
    columns.push_back({"err", &err});
    std::printf("errors: max %.3e (relative %.3e), rms %.3e (relative %.3e)\n", norms.max_abs, norms.max_rel,
                norms.rms_abs, norms.rms_rel);
  }
  const std::string dir = out_dir.empty() ? l.c.output_dir : out_dir;
  mfp::io::OutputSet out(dir);
  out.add("cloud.csv", mfp::io::cloud_csv(result.cloud, result.quality, columns));
  out.add("solution.vtu", mfp::io::cloud_vtu(result.cloud, result.quality, columns));
  out.add("cloud.svg", mfp::io::cloud_svg(result.cloud, result.quality, result.boundary,
                                          l.c.name + ": " + std::to_string(result.cloud.size()) + " points"));
  nlohmann::json summary;
  summary["case"] = l.c.name;
  summary["generator"] = mfp::io::generator_summary_json(result, l.c.name);
  summary["solve"] = mfp::io::solve_summary_json(sol.summary, exact.empty() ? nullptr : &norms);
  out.add("summary.json", summary.dump(2) + "\n");
  out.commit();
  return 0;
}

// convergence.csv of the completed levels (rewritten, atomically, after every level).
std::string convergence_csv(const std::vector<std::vector<std::string>>& rows) {
  std::string out = "level,points,err_max,err_rms,est_max,effectivity,alpha_1.1,nc_mean,t_generate,t_solve,t_estimate,t_fit,t_total\n";
  for (const auto& r : rows) {
    for (std::size_t k = 0; k < r.size(); ++k) out += (k ? "," : "") + r[k];
    out += '\n';
  }
  return out;
}

// Least-squares slope of log(err) against log(points) over the last `count` rows.
double fitted_rate(const std::vector<std::pair<double, double>>& points_err, std::size_t count) {
  const std::size_t n = std::min(count, points_err.size());
  if (n < 2) return 0.0;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = points_err.size() - n; k < points_err.size(); ++k) {
    const double x = std::log(points_err[k].first), y = std::log(points_err[k].second);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double dn = static_cast<double>(n);
  return (dn * sxy - sx * sy) / (dn * sxx - sx * sx);
}

int run_adapt(const std::string& path, const std::string& out_dir) {
  Loaded l = load(path);
  if (!l.c.problem) throw InputError(l.c.ref("problem"), "mfp adapt needs a problem section (see docs/case-files.md)");
  mfp::adapt::AdaptInputs in;
  in.domain = &l.domain;
  in.initial = l.c.metric.field;
  in.generator = l.c.generator;
  in.solver = l.c.solver;
  in.adapt = l.c.adapt;
  const std::string dir = out_dir.empty() ? l.c.output_dir : out_dir;
  const bool exact = static_cast<bool>(l.c.problem->exact);
  std::vector<std::vector<std::string>> rows;
  std::vector<std::pair<double, double>> history;
  auto fmt = [](double v) { return mfp::io::format_double(v); };
  mfp::adapt::AdaptResult result;
  try {
    in.problem = mfp::io::make_problem(l.c, l.domain.size());
    result = mfp::adapt::run_adaptive(
        in,
        [&](const mfp::adapt::LevelResult& r) {
          char name[32];
          std::snprintf(name, sizeof name, "level-%02d", r.level);
          std::vector<double> err;
          mfp::io::NodeColumns columns{{"uh", &r.uh}};
          if (exact) {
            err.resize(r.uh.size());
            for (std::size_t i = 0; i < err.size(); ++i) err[i] = r.uh[i] - r.exact[i];
            columns.push_back({"uexact", &r.exact});
            columns.push_back({"err", &err});
          }
          columns.push_back({"est", &r.estimate});
          mfp::io::OutputSet level(std::filesystem::path(dir) / name);
          level.add("cloud.csv", mfp::io::cloud_csv(r.cloud, r.quality, columns));
          level.add("cloud.vtu", mfp::io::cloud_vtu(r.cloud, r.quality, columns));
          level.add("cloud.svg", mfp::io::cloud_svg(r.cloud, r.quality, r.boundary,
                                                    l.c.name + " level " + std::to_string(r.level) + ": " +
                                                        std::to_string(r.cloud.size()) + " points"));
          level.commit();
          const auto& q = r.generator.final_pass().quality;
          rows.push_back({std::to_string(r.level), std::to_string(r.cloud.size()), exact ? fmt(r.err_max) : "",
                          exact ? fmt(r.err_rms) : "", fmt(r.est_max), exact ? fmt(r.effectivity) : "", fmt(q.alpha_r),
                          fmt(q.nc_mean), fmt(r.t_generate), fmt(r.t_solve), fmt(r.t_estimate), fmt(r.t_fit), fmt(r.t_total)});
          history.emplace_back(static_cast<double>(r.cloud.size()), exact ? r.err_max : r.est_max);
          mfp::io::OutputSet table(dir);
          table.add("convergence.csv", convergence_csv(rows));
          table.commit();
        },
        [](const std::string& line) { std::printf("adapt: %s\n", line.c_str()); });
  } catch (const InputError& e) {
    throw l.c.locate(e);
  }
  std::printf("\n%6s %10s %12s %12s %12s %12s\n", "level", "points", "err_max", "err_rms", "est_max", "effectivity");
  auto cell = [](const std::string& v, const char* format) {
    if (v.empty()) return std::string("-");
    char buf[32];
    std::snprintf(buf, sizeof buf, format, std::stod(v));
    return std::string(buf);
  };
  for (const auto& r : rows)
    std::printf("%6s %10s %12s %12s %12s %12s\n", r[0].c_str(), r[1].c_str(), cell(r[2], "%.3e").c_str(),
                cell(r[3], "%.3e").c_str(), cell(r[4], "%.3e").c_str(), cell(r[5], "%.2f").c_str());
  std::printf("stopped: %s; rate over the last %zu levels: %.2f (error ~ points^-rate, least squares in log-log of %s)\n",
              result.stop_reason.c_str(), std::min<std::size_t>(4, history.size()), -fitted_rate(history, 4),
              exact ? "err_max" : "est_max");
  if (result.failed) {
    std::fprintf(stderr, "mfp: %s: %s\n", path.c_str(), result.stop_reason.c_str());
    return 3;
  }
  return 0;
}

// mfp compare: the convergence tables of several runs side by side, with fitted rates.
int run_compare(const std::vector<std::string>& dirs) {
  struct Run {
    std::string dir;
    std::vector<std::pair<double, double>> points_err;
    bool exact = true;
  };
  std::vector<Run> runs;
  for (const std::string& dir : dirs) {
    const std::string path = (std::filesystem::path(dir) / "convergence.csv").string();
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
  std::size_t rows = 0;
  std::printf("%6s", "level");
  for (const Run& r : runs) {
    std::printf(" | %-26s", std::filesystem::path(r.dir).filename().string().substr(0, 26).c_str());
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
  for (const Run& r : runs) std::printf(" | %26.2f", -fitted_rate(r.points_err, 4));
  std::printf("\n(rate: error ~ points^-rate, least squares in log-log over the last 4 levels)\n");
  return 0;
}

// One generated case, written to its folder: what `generate` prints and `bench` tabulates.
struct Generated {
  std::string brief;  // the generator's one-line report
  std::size_t points = 0, patches = 1;
  mfp::generator::QualityStats quality;
  double seconds = 0.0;
};

Generated generate_and_write(const Loaded& l, const std::string& dir) {
  Generated g;
  mfp::io::OutputSet out(dir);
  if (l.c.model) {
    mfp::generator::GeneratedModel result;
    try {
      result = mfp::generator::generate_model(*l.c.model, l.c.metric3, l.c.generator);
    } catch (const InputError& e) {
      throw l.c.locate(e);
    }
    out.add("cloud.csv", mfp::io::cloud_csv(result.cloud, result.quality));
    out.add("cloud.vtu", mfp::io::cloud_vtu(result.cloud, result.quality));
    out.add("cloud.svg", mfp::io::cloud_svg(result.cloud, result.quality, mfp::io::model_segments(result),
                                            l.c.name + ": " + std::to_string(result.cloud.size()) + " points, " +
                                                std::to_string(result.patches.size()) + " patches"));
    out.add("summary.json", mfp::io::model_summary_json(result, l.c.name).dump(2) + "\n");
    for (const auto& p : result.patches)
      spdlog::info("patch {}: {} nodes ({} interior), alpha_1.1 {:.3f}, NC in [2,6] {:.1f}%, {:.2f} s", p.id, p.nodes, p.interior,
                   p.quality.alpha_r, 100.0 * p.quality.fraction_nc_2_6, p.seconds);
    g = {result.summary.brief_report(), result.cloud.size(), result.patches.size(), result.summary.final_pass().quality,
         result.summary.seconds};
  } else {
    const mfp::generator::GeneratedCloud result = generate_cloud(l);
    out.add("cloud.csv", mfp::io::cloud_csv(result.cloud, result.quality));
    out.add("cloud.vtu", mfp::io::cloud_vtu(result.cloud, result.quality));
    out.add("cloud.svg", mfp::io::cloud_svg(result.cloud, result.quality, result.boundary,
                                            l.c.name + ": " + std::to_string(result.cloud.size()) + " points"));
    out.add("summary.json", mfp::io::generator_summary_json(result, l.c.name).dump(2) + "\n");
    g = {result.summary.brief_report(), result.cloud.size(), 1, result.summary.final_pass().quality, result.summary.seconds};
  }
  out.commit();
  spdlog::info("wrote {}/cloud.csv, cloud.vtu, cloud.svg, summary.json", dir);
  return g;
}

int run_generate(const std::string& path, const std::string& out_dir) {
  Loaded l = load(path);
  const std::string dir = out_dir.empty() ? l.c.output_dir : out_dir;
  const Generated g = generate_and_write(l, dir);
  std::printf("%s\n", g.brief.c_str());
  return 0;
}

// The case files named on the command line: files as given, folders by their *.yaml
// entries in name order.
std::vector<std::string> case_files(const std::vector<std::string>& paths) {
  std::vector<std::string> out;
  for (const std::string& p : paths) {
    std::error_code ec;
    if (std::filesystem::is_directory(p, ec)) {
      std::vector<std::string> found;
      for (const auto& e : std::filesystem::directory_iterator(p, ec))
        if (e.path().extension() == ".yaml") found.push_back(e.path().string());
      std::sort(found.begin(), found.end());
      if (found.empty()) throw InputError({p, 0, 0, "bench"}, "the folder holds no case files (*.yaml)");
      out.insert(out.end(), found.begin(), found.end());
    } else if (std::filesystem::exists(p, ec)) {
      out.push_back(p);
    } else {
      throw InputError({p, 0, 0, "bench"}, "no such case file or folder");
    }
  }
  return out;
}

// The paper's Table 2 for every case: nodes, alpha_1.1, mean NC_1.1, % of interior nodes
// with alpha >= 0.6 and with NC_1.1 in [2, 6], generation time.
int run_bench(const std::vector<std::string>& paths, const std::string& out_dir) {
  const std::vector<std::string> files = case_files(paths);
  const std::string root = out_dir.empty() ? std::string("out/bench") : out_dir;
  std::printf("%-14s %7s %8s %9s %11s %13s %18s %9s\n", "case", "patches", "nodes", "alpha_1.1", "mean NC_1.1", "alpha>=0.6 [%]",
              "NC_1.1 in [2,6] [%]", "time [s]");
  int failures = 0;
  for (const std::string& f : files) {
    try {
      Loaded l = load(f);
      const Generated g = generate_and_write(l, (std::filesystem::path(root) / l.c.name).string());
      std::printf("%-14s %7zu %8zu %9.3f %11.2f %13.1f %18.1f %9.2f\n", l.c.name.c_str(), g.patches, g.points, g.quality.alpha_r,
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

}  // namespace

int main(int argc, char** argv) {
  auto logger = spdlog::stderr_color_mt("mfp");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("%^%l%$: %v");
  spdlog::set_level(spdlog::level::warn);

  CLI::App app{"mfp: metric finite points (adaptive meshless computation)"};
  app.require_subcommand(1);
  app.fallthrough();  // global options (-v, -j) may follow the subcommand
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose, "log progress to stderr");
  std::string case_path, out_dir;

  CLI::App* gen = app.add_subcommand("generate", "generate the point cloud of a case");
  gen->add_option("case", case_path, "case file (YAML)")->required();
  gen->add_option("-o,--output", out_dir, "output folder (overrides output.dir)");
  CLI::App* solve = app.add_subcommand("solve", "generate the cloud of a case and solve its problem");
  solve->add_option("case", case_path, "case file (YAML)")->required();
  solve->add_option("-o,--output", out_dir, "output folder (overrides output.dir)");
  int threads = 0;
  app.add_option("-j,--threads", threads, "threads for parallel phases (default: OMP_NUM_THREADS or all cores)")
      ->check(CLI::Range(1, 1024));
  CLI::App* adapt = app.add_subcommand("adapt", "run the adaptive loop: generate, solve, estimate, fit, regenerate");
  adapt->add_option("case", case_path, "case file (YAML)")->required();
  adapt->add_option("-o,--output", out_dir, "output folder (overrides output.dir)");
  std::vector<std::string> compare_dirs;
  CLI::App* compare = app.add_subcommand("compare", "convergence tables of mfp adapt runs side by side, with fitted rates");
  compare->add_option("dirs", compare_dirs, "output folders of mfp adapt")->required();
  std::vector<std::string> bench_paths;
  CLI::App* bench = app.add_subcommand("bench", "generate every case of the given folders or files and print the paper's Table 2");
  bench->add_option("cases", bench_paths, "case files or folders of case files")->required();
  bench->add_option("-o,--output", out_dir, "output folder (default out/bench); each case goes to a subfolder");
  CLI::App* check = app.add_subcommand("check", "validate a case and estimate its point count");
  check->add_option("case", case_path, "case file (YAML)")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "mfp: %s (see mfp --help)\n", e.what());
    return 2;
  }
  if (verbose) spdlog::set_level(spdlog::level::info);

  try {
    if (threads > 0) omp_set_num_threads(threads);
    if (*gen) return run_generate(case_path, out_dir);
    if (*solve) return run_solve(case_path, out_dir);
    if (*adapt) return run_adapt(case_path, out_dir);
    if (*compare) return run_compare(compare_dirs);
    if (*check) return run_check(case_path);
    if (*bench) return run_bench(bench_paths, out_dir);
  } catch (const InputError& e) {
    std::fprintf(stderr, "mfp: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mfp: internal error: %s\n", e.what());
    return 1;
  }
  return 0;
}
