// The files of an adaptive run (docs/outputs.md): per level, level-NN/ with cloud.csv,
// cloud.vtu, cloud.svg, level.json (the level's figures) and background.csv (the metrics
// that drive the next level); for the run, convergence.csv and report.html. The run can be
// resumed from these files alone (mfp adapt --resume).
#pragma once

#include "mfp/adapt/loop.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace mfp::io {

// What a completed level leaves for the convergence table, the report and --resume.
struct LevelRecord {
  int level = 0;
  std::size_t points = 0;
  bool exact = false;  // err_* and effectivity are known
  double err_max = 0, err_rms = 0, est_max = 0, est_rms = 0, effectivity = 0;
  double alpha = 0, nc_mean = 0;  // alpha_1.1 and mean NC_1.1 of the interior nodes
  double t_generate = 0, t_solve = 0, t_estimate = 0, t_fit = 0, t_total = 0;
  bool timed = true;                                       // false: the times were left out (mfp adapt --no-timings; all zero)
  std::vector<std::size_t> alpha_histogram, nc_histogram;  // interior nodes (connectivity.hpp)
  double fit_initial_cost = 0, fit_final_cost = 0, fit_seconds = 0;
  int fit_iterations = 0;
  int fit_restarted = 0;              // node fits not finite, kept at their starting metric
  bool fit_ran = true;                // false: the next metric needed no fit (an isotropic metric sized by the defect)
  std::size_t anisotropic_nodes = 0;  // next-level metrics with h1/h2 >= 10
  double max_stretch = 1.0;           // largest h1/h2 of the next-level metrics
  bool has_next = false;              // background.csv holds the next level's metrics
  // The level's linear solve: the solver, its iterations (0 for a direct one), the true
  // relative residual, and the processes that ran it (mpirun -np K); and the interior nodes
  // where the source is not resolved at their scale (docs/solver.md, "The source at the nodes").
  std::string linear_solver;
  int iterations = 0;
  double residual = 0.0;
  int ranks = 1;
  std::size_t source_means = 0;
  // Its stencils: enlarged (ill-conditioned at first), reweighted (a wider weight for a
  // positive Laplace centre), nonpositive (none found: the best kept), and the largest
  // condition number (docs/solver.md, "Shape functions").
  std::size_t stencils_enlarged = 0, stencils_reweighted = 0, stencils_nonpositive = 0;
  double max_condition = 0.0;
  // Least-squares collocation: its rows (0 for the square scheme), and when it re-solved a
  // broken square solve the square solve's est_max (else 0).
  std::size_t collocation_rows = 0;
  double square_est_max = 0.0;
};

LevelRecord level_record(const adapt::LevelResult& r, bool exact);
// The record without its wall-clock times (t_*, the fit's seconds): a run's files are then
// the same bit for bit from one run to the next (mfp adapt --no-timings).
LevelRecord without_timings(LevelRecord r);
nlohmann::json to_json(const LevelRecord& r);
// Throws std::exception on a malformed record.
LevelRecord level_record_from_json(const nlohmann::json& j);

// convergence.csv: level,points,err_max,err_rms,est_max,effectivity,alpha_1.1,nc_mean,
// t_generate,t_solve,t_estimate,t_fit,t_total (err_* and effectivity empty without an exact
// solution, t_* empty without timings), then est_rms.
std::string convergence_csv(const std::vector<LevelRecord>& rows);

// background.csv: x,y,m11,m12,m22 in shortest round-trip decimals (read back bit for bit).
std::string background_csv(const std::vector<core::Vec2>& x, const std::vector<core::Metric2>& m);
// A surface model's: x,y,z,m11,m12,m13,m22,m23,m33 (the format of metric.background on surfaces).
std::string background3_csv(const std::vector<core::Vec3>& x, const std::vector<core::Matrix3>& m);

// The folder name of level k: level-00, level-01, ...
std::string level_folder(int level);

// One run of the report: its label, its folder relative to the report, its levels.
struct ReportRun {
  std::string label;
  std::string folder;  // "" for the report's own folder
  std::vector<LevelRecord> levels;
};

// report.html: the convergence table and the error-against-points plot (log-log, fitted
// slope over the last four levels) of every run, the cloud of each level (the level's
// cloud.svg), and the alpha and NC distributions per level.
std::string adapt_report_html(const std::string& case_name, const std::vector<ReportRun>& runs);

}  // namespace mfp::io
