// solve(): the finite point method on a point cloud. Point collocation of the PDE at
// interior nodes and of the boundary conditions at boundary nodes, with derivatives from
// fixed weighted least-squares shape functions (shape_functions.hpp) on metric stencils
// (stencil.hpp); assembly in parallel over nodes (OpenMP) into an Eigen sparse matrix, each
// process its block of rows (processes.hpp); a direct (UMFPACK) solve, or PETSc's Krylov
// solvers with algebraic multigrid (or Eigen's BiCGSTAB + ILUT in a build without PETSc).
#pragma once

#include "mfp/core/point_cloud.hpp"
#include "mfp/core/timer.hpp"
#include "mfp/solver/problem.hpp"

#include <string>
#include <vector>

namespace mfp::solver {

struct ErrorNorms {
  double max_abs = 0.0, rms_abs = 0.0;  // max and root-mean-square nodal |uh - u|
  double max_rel = 0.0, rms_rel = 0.0;  // divided by max |u| and rms |u|
};

ErrorNorms error_norms(const std::vector<double>& uh, const std::vector<double>& exact);

struct SolveSummary {
  std::size_t nodes = 0;
  // Stencils.
  int stencil_min = 0, stencil_max = 0;
  double stencil_mean = 0.0;
  std::size_t stencils_enlarged = 0;     // ill-conditioned at first, enlarged
  std::size_t stencils_failed = 0;       // still rank deficient after enlargement
  std::size_t stencils_reweighted = 0;   // needed a wider weight for a positive Laplace centre
  std::size_t stencils_nonpositive = 0;  // no positive Laplace centre found (kept the best)
  double max_condition = 0.0;
  std::size_t stabilized_nodes = 0;  // nodes where the FIC term is active (Peclet > 0.01)
  double max_peclet = 0.0;
  std::size_t ghost_nodes = 0;           // one per node with a Neumann or Robin condition
  SourceRule source = SourceRule::Mean;  // what the PDE rows collocate (SolverOptions::source)
  std::size_t source_means = 0;          // interior nodes where f is not resolved at their scale (adaptive means)
  // A surface without Dirichlet or Robin conditions and without reaction: u is defined up to
  // a constant, and its area-weighted mean over the nodes is fixed to mean_value (the exact
  // solution's when given, else 0; docs/surfaces.md).
  bool mean_fixed = false;
  double mean_value = 0.0;
  // Least-squares collocation: the rows of the overdetermined system (0 with square collocation).
  std::size_t collocation_rows = 0;
  // Corner singularities (docs/solver.md): the corners whose leading singular function the
  // fits near them add to their basis, and the rows so enriched (this process's).
  std::size_t singular_corners = 0;
  std::size_t enriched_rows = 0;
  // Linear solve.
  std::string linear_solver;
  std::size_t nonzeros = 0;
  int iterations = 0;
  double residual = 0.0;  // ||A u - b|| / ||b||
  bool converged = false;
  std::string message;     // why the solve failed, when it did
  core::PhaseTimes times;  // stencils, shape_functions, assembly, solve
  int threads = 1;
  bool huge_pages = false;  // the allocator asked for transparent huge pages (core::huge_pages_requested)
  int ranks = 1;            // processes that assembled and solved (mpirun -np K)

  std::string brief_report() const;
};

struct Solution {
  std::vector<double> u;
  SolveSummary summary;
  // With an exact solution (flat domains): each collocated PDE row's residual at it, (A u -
  // b)_i in the units of f, the scheme's truncation error at node i (NaN where no PDE is
  // collocated: Dirichlet nodes, rows left empty, flux corners' value rows, and rows that
  // read a flux condition's ghost unknown, which has no exact value). Empty without one and
  // on surfaces. Least-squares collocation: the rows of the solve's own stencils
  // (docs/outputs.md, cloud.csv's `tau`).
  std::vector<double> truncation;
};

// Throws core::InputError for bad problem data (k <= 0 at a node, a boundary curve with no
// condition, a Neumann-only problem without reaction); numerical trouble (rank-deficient
// stencils, a singular or non-converging system) is reported in the summary
// (converged = false, message), never silent.
Solution solve(const core::PointCloud& cloud, const Problem& problem, const SolverOptions& options);

// A solution with an estimate of its nodal error by defect correction: the operator of the
// `higher` options (a cubic basis on larger stencils, without stabilisation) applied to uh
// gives the defect d = f - L3 uh, and the error estimate e solves A e = d with the
// factorised matrix A of the solve itself (so uh + e is a higher-order solution, obtained
// without inverting the less stable higher-order matrix).
struct EstimatedSolution {
  Solution solution;
  std::vector<double> error;  // estimated u - uh at every node (empty unless estimated)
  // f - L3 uh at every node where the PDE is collocated (the scheme's truncation error at uh,
  // in the units of f); NaN at Dirichlet nodes and rows skipped. Empty unless estimated.
  std::vector<double> defect;
  bool estimated = false;
  std::string message;           // why there is no estimate, when there is none
  std::size_t rows_skipped = 0;  // rows whose higher-order stencil stayed rank deficient (defect 0)
  double seconds = 0.0;          // the estimate's time (assembly of L3 and the second solve)
};

EstimatedSolution solve_and_estimate(const core::PointCloud& cloud, const Problem& problem, const SolverOptions& options,
                                     const SolverOptions& higher);

}  // namespace mfp::solver
