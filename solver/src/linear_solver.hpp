// The linear solvers behind solve() (private to the solver): UMFPACK's LU and Eigen's
// BiCGSTAB + ILUT in one process, PETSc (petsc_solver.cpp) in one or several, and the few
// collective operations the assembly needs across processes.
#pragma once

#include "mfp/solver/options.hpp"
#include "mfp/solver/solver.hpp"

#include <Eigen/Sparse>

#include <memory>
#include <vector>

namespace mfp::solver::detail {

// Which process assembles and owns each unknown's row: rank_of[r] in [0, size). With one
// process every row is its own.
struct Partition {
  int rank = 0, size = 1;
  std::vector<int> rank_of;
  bool owns(int r) const { return size == 1 || rank_of[static_cast<std::size_t>(r)] == rank; }
};

// A factorised (or preconditioned) system, built once and used for any number of
// right-hand sides.
class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  // A holds the rows this process owns (the others empty). False, with s.message, when the
  // factorisation or the preconditioner's set-up fails. A solver that works on a copy of its
  // own (reads_matrix() false) releases A once it holds the copy, before its set-up.
  virtual bool factorize(Eigen::SparseMatrix<double>& A, const Partition& part, const SolverOptions& options, SolveSummary& s) = 0;
  // Solves A x = b, b given in the rows this process owns; x is every unknown, on every
  // process. False, with s.message, when the solve fails or its relative residual
  // ||A x - b|| / ||b|| (recorded in s.residual, the largest over the calls) is above 1e-6.
  virtual bool solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, SolveSummary& s) = 0;
  // Whether solve() still reads the matrix given to factorize() (Eigen's solvers do; PETSc
  // works on its own copy, so the caller may release its matrix once factorize() is done).
  virtual bool reads_matrix() const { return true; }
};

// The solver that options.linear_solver picks for `unknowns` unknowns in `processes`
// processes (docs/solver.md, "Linear solvers"). A choice this build or run cannot make
// (petsc without PETSc, iterative across processes) is refused by the case reader and the
// command line before; here it is an internal error.
std::unique_ptr<LinearSolver> make_linear_solver(const SolverOptions& options, std::size_t unknowns, int processes, bool bordered = false);
// The solver of the normal equations of least-squares collocation (one process, symmetric
// positive definite): CHOLMOD's Cholesky where make_linear_solver would factorise directly,
// else what it makes.
std::unique_ptr<LinearSolver> make_normal_equations_solver(const SolverOptions& options, std::size_t unknowns);
// The kind make_linear_solver takes: options.linear_solver, or auto's choice for the size.
LinearSolverKind linear_solver_kind(const SolverOptions& options, std::size_t unknowns, bool bordered);

// PETSc's solver (petsc_solver.cpp); null when mfp is built without PETSc.
std::unique_ptr<LinearSolver> make_petsc_solver(bool direct);

// Collective over the run's processes (no-ops in one process).
void sum_across(std::vector<double>& values);
double max_across(double v);
long long sum_across(long long v);
long long min_across(long long v);

}  // namespace mfp::solver::detail
