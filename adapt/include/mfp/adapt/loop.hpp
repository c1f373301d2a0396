// The adaptive loop the paper proposes in its conclusions: generate, solve, estimate, fit,
// regenerate. Level 0 uses the case's metric; level k+1 regenerates the cloud with the
// cloud of level k and its new metrics as the background mesh (nearest node, Eq. 6).
#pragma once

#include "mfp/adapt/metric_fit.hpp"
#include "mfp/adapt/options.hpp"
#include "mfp/core/metric_field.hpp"
#include "mfp/generator/generator.hpp"
#include "mfp/generator/surface_model.hpp"
#include "mfp/solver/solver.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace mfp::adapt {

// One completed level.
struct LevelResult {
  int level = 0;
  core::PointCloud cloud;
  generator::NodeQuality quality;
  std::vector<core::BoundarySegment> boundary;
  generator::GeneratorSummary generator;
  solver::SolveSummary solve;
  std::vector<double> uh;            // the solution (quadratic basis)
  std::vector<double> uh_corrected;  // uh + the defect-correction error estimate (higher order)
  std::vector<double> estimate;      // |uh_corrected - uh|, the nodal error estimate
  std::vector<double> defect;        // f - L3 uh where the PDE is collocated, NaN elsewhere
  std::vector<double> truncation;    // the rows' residual at the exact solution (solver::Solution::truncation)
  std::size_t defect_rows_skipped = 0;
  std::vector<double> exact;            // empty without an exact solution
  double err_max = 0.0, err_rms = 0.0;  // true errors (exact known)
  double est_max = 0.0, est_rms = 0.0;
  double effectivity = 0.0;  // est / err in the chosen norm
  // When the square scheme's estimate said the level's solve broke down (est_max more than
  // kBreakdown times the range of uh) and least-squares collocation re-solved it (its
  // solution, estimate and summary are the level's): the square solve's est_max, else 0
  // (docs/adapt.md, "Broken levels").
  double square_est_max = 0.0;
  bool rescued() const { return square_est_max > 0.0; }
  double t_generate = 0.0, t_solve = 0.0, t_estimate = 0.0, t_fit = 0.0, t_total = 0.0;
  FitSummary fit;
  std::vector<core::Metric2> next;    // the next level's metrics at the nodes (empty at the last level); tangent planes on a surface
  std::vector<core::Matrix3> next3;   // surface models: the same as 3D tensors
  std::size_t anisotropic_nodes = 0;  // next-level metrics with h1/h2 >= 10
  double max_stretch = 1.0;           // largest h1/h2 of the next-level metrics
};

struct AdaptInputs {
  const generator::Domain* domain = nullptr;
  std::shared_ptr<const core::MetricField> initial;  // level 0's metric
  // A surface model instead of a domain (docs/surfaces.md): its 3D metric of level 0, and
  // when resuming the 3D background of the last completed level.
  const generator::SurfaceModel* model = nullptr;
  std::shared_ptr<const core::MetricField3> initial3, first_field3;
  generator::GeneratorOptions generator;
  solver::Problem problem;
  solver::SolverOptions solver;
  AdaptOptions adapt;
  // Resuming: the first level to run and its metric (the background of the last completed
  // level); first_field may be empty in uniform mode and at level 0.
  int first_level = 0;
  std::shared_ptr<const core::MetricField> first_field;
  // Called as each phase starts ("generate", "solve", "estimate", "fit"), for progress display.
  std::function<void(int level, const char* phase)> on_phase;
};

// A level's solve has broken down when its estimated error (the defect correction, per node)
// is more than kBreakdown times the range of its solution uh: the correction says uh is no
// solution at all (a grid-scale near-null mode of the square system on that cloud). The
// loop then solves the level again by least-squares collocation (docs/adapt.md, "Broken
// levels").
constexpr double kBreakdown = 10.0;
bool solve_broke_down(const std::vector<double>& uh, const std::vector<double>& error);

// The error the stopping test and the headline use: the estimate in the chosen norm, or
// the true error with estimator exact.
double headline_error(const AdaptOptions& o, bool exact_known, double err_max, double err_rms, double est_max, double est_rms);

// Why the run stops after a completed level, or "" to go on: "target error reached",
// "maximum levels", "point budget (...)". The same test decides where --resume continues.
std::string stop_after(const AdaptOptions& o, int level, std::size_t points, double headline);

struct AdaptResult {
  int levels = 0;
  std::string stop_reason;  // "target error reached", "maximum levels", "point budget", or a failure
  bool failed = false;

  // One line: "8 levels; stopped: maximum levels" (or "...; FAILED: level 3 failed: ...").
  std::string brief_report() const;
};

// Runs the loop; on_level is called after each completed level (it writes the level's
// files) before the next starts; log receives one line per level.
AdaptResult run_adaptive(const AdaptInputs& in, const std::function<void(const LevelResult&)>& on_level,
                         const std::function<void(const std::string&)>& log);

}  // namespace mfp::adapt
