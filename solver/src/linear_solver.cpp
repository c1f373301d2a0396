#include "linear_solver.hpp"

#include "mfp/core/error.hpp"
#include "mfp/core/timer.hpp"
#include "mfp/solver/processes.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/UmfPackSupport>

#include <string>

namespace mfp::solver::detail {

namespace {

using core::Stopwatch;

// The end of a solve: the true relative residual ||A x - b|| / ||b|| into s.residual (the
// largest so far), the time, and the first failure (the solver's `message`, else a
// non-finite solution or a residual above 1e-6) into s.message. True when there is none.
bool finish(std::string message, const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& b, const Eigen::VectorXd& x,
            const Stopwatch& clock, SolveSummary& s) {
  if (x.size() != b.size() || !x.allFinite()) {
    if (message.empty()) message = "the linear solve produced no finite solution";
  } else {
    const double bnorm = b.norm();
    s.residual = std::max(s.residual, (A * x - b).norm() / (bnorm > 0.0 ? bnorm : 1.0));
    if (message.empty() && !(s.residual < 1e-6)) message = "the solution's residual " + std::to_string(s.residual) + " is too large";
  }
  s.times.add("solve", clock.seconds());
  if (!message.empty() && s.message.empty()) s.message = message;
  return message.empty();
}

// A SuiteSparse factorisation through Eigen: UMFPACK's LU, or CHOLMOD's supernodal Cholesky
// for a symmetric positive definite matrix (the normal equations of least-squares
// collocation: it reads the lower triangle and stores one factor, where LU keeps two and
// pivots).
template <class Factorization>
class SuiteSparseSolver final : public LinearSolver {
 public:
  SuiteSparseSolver(std::string name, std::string not_factorised) : name_(std::move(name)), not_factorised_(std::move(not_factorised)) {}
  bool factorize(Eigen::SparseMatrix<double>& A, const Partition&, const SolverOptions&, SolveSummary& s) override {
    Stopwatch clock;
    s.linear_solver = "direct (" + name_ + ")";
    A_ = &A;
    factor_.compute(A);
    if (factor_.info() != Eigen::Success) s.message = not_factorised_ + " (" + name_ + " could not factorise it)";
    s.times.add("factorize", clock.seconds());
    return s.message.empty();
  }
  bool solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, SolveSummary& s) override {
    Stopwatch clock;
    x = factor_.solve(b);
    return finish(factor_.info() != Eigen::Success ? name_ + " could not solve the system" : "", *A_, b, x, clock, s);
  }

 private:
  std::string name_, not_factorised_;
  const Eigen::SparseMatrix<double>* A_ = nullptr;
  Factorization factor_;
};
using UmfpackSolver = SuiteSparseSolver<Eigen::UmfPackLU<Eigen::SparseMatrix<double>>>;
using CholmodSolver = SuiteSparseSolver<Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower>>;

// Eigen's BiCGSTAB with an ILUT preconditioner.
class EigenIterativeSolver final : public LinearSolver {
 public:
  bool factorize(Eigen::SparseMatrix<double>& A, const Partition&, const SolverOptions& options, SolveSummary& s) override {
    Stopwatch clock;
    s.linear_solver = "BiCGSTAB + ILUT";
    A_ = &A;
    Ar_ = A;
    it_.preconditioner().setDroptol(options.ilut_drop);
    it_.preconditioner().setFillfactor(options.ilut_fill);
    it_.setTolerance(options.tolerance);
    it_.setMaxIterations(options.max_iterations);
    it_.compute(Ar_);
    if (it_.info() != Eigen::Success) s.message = "the ILUT preconditioner failed (the system matrix may be singular)";
    s.times.add("factorize", clock.seconds());
    return s.message.empty();
  }
  bool solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, SolveSummary& s) override {
    Stopwatch clock;
    x = it_.solve(b);
    s.iterations += static_cast<int>(it_.iterations());
    std::string message;
    if (it_.info() != Eigen::Success)
      message = "BiCGSTAB did not converge in " + std::to_string(it_.iterations()) + " iterations (estimated error " +
                std::to_string(it_.error()) + ")";
    return finish(message, *A_, b, x, clock, s);
  }

 private:
  const Eigen::SparseMatrix<double>* A_ = nullptr;
  Eigen::SparseMatrix<double, Eigen::RowMajor> Ar_;
  Eigen::BiCGSTAB<Eigen::SparseMatrix<double, Eigen::RowMajor>, Eigen::IncompleteLUT<double>> it_;
};

}  // namespace

LinearSolverKind linear_solver_kind(const SolverOptions& options, std::size_t unknowns, bool bordered) {
  if (options.linear_solver != LinearSolverKind::Auto) return options.linear_solver;
  // A bordered system (a closed surface's mean row and multiplier, one dense row and column)
  // is solved directly at any size: BoomerAMG does not converge on it (sphere.yaml at 5100
  // nodes: 5000 iterations, residual 1.0), and the direct solvers order the dense row last.
  if (unknowns <= options.direct_limit || bordered) return LinearSolverKind::Direct;
  return kPetscBuilt ? LinearSolverKind::Petsc : LinearSolverKind::Iterative;
}

std::unique_ptr<LinearSolver> make_linear_solver(const SolverOptions& options, std::size_t unknowns, int processes, bool bordered) {
  const LinearSolverKind kind = linear_solver_kind(options, unknowns, bordered);
  MFP_CHECK(processes == 1 || kind != LinearSolverKind::Iterative, "Eigen's iterative solver runs in one process only");
  if (kind == LinearSolverKind::Iterative) return std::make_unique<EigenIterativeSolver>();
  if (kind == LinearSolverKind::Direct && processes == 1)
    return std::make_unique<UmfpackSolver>("UMFPACK", "the system matrix is singular");
  std::unique_ptr<LinearSolver> petsc = make_petsc_solver(kind == LinearSolverKind::Direct);
  MFP_CHECK(petsc != nullptr, "this mfp is built without PETSc");
  return petsc;
}

std::unique_ptr<LinearSolver> make_normal_equations_solver(const SolverOptions& options, std::size_t unknowns) {
  if (linear_solver_kind(options, unknowns, false) == LinearSolverKind::Direct)
    return std::make_unique<CholmodSolver>("CHOLMOD", "the normal matrix is not positive definite");
  return make_linear_solver(options, unknowns, 1);
}

}  // namespace mfp::solver::detail
