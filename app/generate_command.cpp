// mfp check, generate and solve; the shared loading and generation helpers.
#include "commands.hpp"

#include "mfp/core/error.hpp"
#include "mfp/io/writers.hpp"
#include "mfp/solver/solver.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace mfp::app {

using core::InputError;

Loaded load(const std::string& path) {
  mfp::io::Case c = mfp::io::read_case(path);
  if (c.model) return {std::move(c), {}};
  mfp::generator::Domain d = mfp::generator::Domain::build(c.geometry);
  return {std::move(c), std::move(d)};
}

namespace {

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

}  // namespace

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
                 mfp::solver::basis_name(l.c.solver.basis), static_cast<int>(l.c.solver.linear_solver));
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

}  // namespace mfp::app
