// mfp check, generate and solve.
#include "commands.hpp"

#include "mfp/core/error.hpp"
#include "mfp/io/run_folder.hpp"
#include "mfp/io/triangulate.hpp"
#include "mfp/io/writers.hpp"
#include "mfp/solver/processes.hpp"
#include "mfp/solver/solver.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace mfp::app {

using core::InputError;

namespace {

void log_generator_options(const io::Case& c) {
  spdlog::info("generator: refinements {}, smoothing_sweeps {}, max_points {}, measure_r {}, smoothing_r {}", c.generator.refinements,
               c.generator.smoothing_sweeps, c.generator.max_points, c.generator.measure_r, c.generator.smoothing_r);
}

}  // namespace

std::string& activity() {
  static std::string now = "reading the case";
  return now;
}

void check_processes(const io::Case& c) {
  const int ranks = solver::processes().size;
  if (ranks > 1 && c.solver.linear_solver == solver::LinearSolverKind::Iterative)
    throw InputError(c.ref("solver.linear_solver"), "iterative (Eigen's BiCGSTAB) runs in one process, and this run has " +
                                                        std::to_string(ranks) + "; use petsc, direct or auto under mpirun");
}

int run_check(const std::string& path) {
  const io::Case c = io::read_case(path);
  const double ideal = io::ideal_count(c);
  if (const io::SurfaceGeometry* s = c.surface()) {
    std::printf("check: %s is valid: %zu patches, model size %.6g; about %.0f points (integral of sqrt(det M))\n", path.c_str(),
                s->model.patches.size(), generator::model_size(s->model), ideal);
  } else {
    const io::FlatGeometry& f = c.flat();
    std::printf("check: %s is valid: %zu curves, %zu loops, %zu cracks, area %.6g; about %.0f points (integral of sqrt(det M))\n",
                path.c_str(), f.geometry.curves.size(), f.geometry.loops.size(), f.geometry.cracks.size(), f.domain.area(), ideal);
  }
  return 0;
}

int run_solve(const std::string& path, const std::string& out_dir) {
  const io::Case c = io::read_case(path);
  if (!c.problem) throw InputError(c.ref("problem"), "mfp solve needs a problem section (see docs/case-files.md)");
  check_processes(c);
  const std::string dir = out_dir.empty() ? c.output_dir : out_dir;
  const io::FolderLock lock(dir, c.file);  // refuses a folder another run is writing into, or another case's
  return io::located(c, [&] {
    log_generator_options(c);
    activity() = "generating the cloud";
    const io::GeneratedCase g = io::generate(c);
    const generator::GeneratedCloud& result = g.result;
    std::printf("%s\n", result.summary.brief_report().c_str());
    activity() = "solving (" + std::to_string(result.cloud.size()) + " nodes)";
    const solver::Problem problem = io::make_problem(c);
    spdlog::info("solver: stencil_size {}, basis {}", c.solver.stencil(), solver::basis_name(c.solver.basis));
    const solver::Solution sol = solver::solve(result.cloud, problem, c.solver);
    std::printf("%s\n", sol.summary.brief_report().c_str());
    if (!sol.summary.converged) {
      std::fprintf(stderr, "mfp: %s: the solve failed: %s\n", path.c_str(), sol.summary.message.c_str());
      return 3;
    }
    std::vector<double> exact, err;
    solver::ErrorNorms norms;
    io::NodeColumns columns{{"uh", &sol.u}};
    if (c.problem->exact) {
      exact = io::exact_at(c, result.cloud);
      err.resize(exact.size());
      for (std::size_t i = 0; i < exact.size(); ++i) err[i] = sol.u[i] - exact[i];
      norms = solver::error_norms(sol.u, exact);
      columns.push_back({"uexact", &exact});
      columns.push_back({"err", &err});
      if (!sol.truncation.empty()) columns.push_back({"tau", &sol.truncation});
      std::printf("errors: max %.3e (relative %.3e), rms %.3e (relative %.3e)\n", norms.max_abs, norms.max_rel, norms.rms_abs,
                  norms.rms_rel);
    }
    io::OutputSet out(dir);
    const std::vector<std::array<int, 3>> triangles = io::triangulate_cloud(result.cloud, result.boundary);
    io::add_cloud_files(out, result, c.name + ": " + std::to_string(result.cloud.size()) + " points", columns, "solution.vtu", &triangles);
    nlohmann::json summary;
    summary["case"] = c.name;
    summary["generator"] = io::generator_summary_json(result, c.name, {}, &triangles);
    summary["solve"] = io::solve_summary_json(sol.summary, exact.empty() ? nullptr : &norms);
    out.add("summary.json", summary.dump(2) + "\n");
    lock.commit(out);
    return 0;
  });
}

Generated generate_and_write(const io::Case& c, const std::string& dir) {
  const io::FolderLock lock(dir, c.file);  // refuses a folder another run is writing into, or another case's
  log_generator_options(c);
  activity() = "generating the cloud";
  const io::GeneratedCase g = io::generate(c);
  const generator::GeneratedCloud& r = g.result;
  std::string title = c.name + ": " + std::to_string(r.cloud.size()) + " points";
  if (g.surface) title += ", " + std::to_string(g.patches.size()) + " patches";
  io::OutputSet out(dir);
  const std::vector<std::array<int, 3>> triangles = io::triangulate_cloud(r.cloud, r.boundary);
  io::add_cloud_files(out, r, title, {}, "cloud.vtu", &triangles);
  out.add("summary.json", io::generator_summary_json(r, c.name, g.patches, &triangles).dump(2) + "\n");
  lock.commit(out);
  for (const auto& p : g.patches)
    spdlog::info("patch {}: {} nodes ({} interior), alpha_1.1 {:.3f}, NC in [2,6] {:.1f}%, {:.2f} s", p.id, p.nodes, p.interior,
                 p.quality.alpha_r, 100.0 * p.quality.fraction_nc_2_6, p.seconds);
  spdlog::info("wrote {}/cloud.csv, cloud.vtu, cloud.svg, summary.json", dir);
  return {r.summary.brief_report(), r.cloud.size(), g.surface ? g.patches.size() : 1, r.summary.final_pass().quality, r.summary.seconds};
}

int run_generate(const std::string& path, const std::string& out_dir) {
  const io::Case c = io::read_case(path);
  const std::string dir = out_dir.empty() ? c.output_dir : out_dir;
  const Generated g = generate_and_write(c, dir);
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
