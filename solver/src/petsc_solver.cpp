// PETSc behind solve(): the collocation system as a distributed AIJ matrix whose rows each
// process assembled, a Krylov solver with an algebraic multigrid preconditioner (BiCGSTAB
// and hypre's BoomerAMG unless PETSc's options say otherwise), or LU through MUMPS for a
// direct solve across processes. Also MPI's start and the collectives of linear_solver.hpp.
#include "linear_solver.hpp"

#include "mfp/core/error.hpp"
#include "mfp/core/timer.hpp"
#include "mfp/solver/processes.hpp"

#include <petscksp.h>

#include <cstdlib>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <string>

namespace mfp::solver {

namespace {

bool g_started_here = false;

void finalize_petsc() {
  PetscBool finalized = PETSC_FALSE;
  PetscFinalized(&finalized);
  if (g_started_here && !finalized) PetscFinalize();
}

// Starts PETSc (and MPI) once, without its signal handlers (a crash stays a crash), with
// errors returned as codes instead of printed.
void ensure_petsc() {
  PetscBool started = PETSC_FALSE;
  PetscInitialized(&started);
  if (started) return;
  PetscOptionsSetValue(nullptr, "-no_signal_handler", nullptr);
  MFP_CHECK(PetscInitializeNoArguments() == 0, "PETSc could not start");
  g_started_here = true;
  PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
  std::atexit(finalize_petsc);
}

bool running() {
  PetscBool started = PETSC_FALSE, finalized = PETSC_FALSE;
  PetscInitialized(&started);
  PetscFinalized(&finalized);
  return started && !finalized;
}

}  // namespace

}  // namespace mfp::solver

#if defined(__SANITIZE_ADDRESS__)
// LeakSanitizer's hook, asked at exit: Open MPI's start-up (its plugins, hwloc, PMIx) leaves
// allocations that it never frees, reached through libraries without frame pointers, so no
// suppression can name them. A sanitizer build checks leaks at exit only in processes that
// did not start PETSc (every test that does not solve with it).
extern "C" int __lsan_is_turned_off() { return mfp::solver::g_started_here ? 1 : 0; }
#endif

namespace mfp::solver {

Processes processes() {
  Processes p;
  if (!running()) return p;
  MPI_Comm_rank(PETSC_COMM_WORLD, &p.rank);
  MPI_Comm_size(PETSC_COMM_WORLD, &p.size);
  return p;
}

void start_processes() {
  // Open MPI's and MPICH's launchers set these in every process they start.
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(var) != nullptr) {
      ensure_petsc();
      return;
    }
}

bool any_process(bool v) {
  int flag = v ? 1 : 0;
  if (processes().size > 1) MPI_Allreduce(MPI_IN_PLACE, &flag, 1, MPI_INT, MPI_MAX, PETSC_COMM_WORLD);
  return flag != 0;
}

namespace detail {

namespace {

using core::Stopwatch;

// PETSc's error code as a sentence (its own message, without the traceback).
std::string petsc_message(PetscErrorCode code) {
  const char* text = nullptr;
  PetscErrorMessage(code, &text, nullptr);
  return text ? text : "PETSc error " + std::to_string(code);
}

class PetscSolver final : public LinearSolver {
 public:
  bool reads_matrix() const override { return false; }
  explicit PetscSolver(bool direct) : direct_(direct) {}
  ~PetscSolver() override {
    if (!running()) return;
    if (ksp_) KSPDestroy(&ksp_);
    if (A_) MatDestroy(&A_);
    if (options_) PetscOptionsDestroy(&options_);
  }

  bool factorize(Eigen::SparseMatrix<double>& A, const Partition& part, const SolverOptions& options, SolveSummary& s) override {
    ensure_petsc();
    Stopwatch clock;
    s.linear_solver = "PETSc";
    const PetscErrorCode code = set_up(A, part, options, s);
    if (code != 0 && reading_options_) {
      // PETSc refused an option (an unknown type, a value out of range): bad input. Every
      // process reads the same options and refuses them alike.
      std::string given = "'" + options.petsc_options + "'";
      if (const char* env = std::getenv("PETSC_OPTIONS")) given += " (and PETSC_OPTIONS '" + std::string(env) + "')";
      throw core::InputError(options.petsc_options_where, "PETSc refuses the options " + given + ": " + petsc_message(code));
    }
    if (code != 0) s.message = "PETSc could not set up the solver: " + petsc_message(code);
    s.times.add("factorize", clock.seconds());
    return s.message.empty();
  }

  bool solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, SolveSummary& s) override {
    Stopwatch clock;
    std::string message;
    const PetscErrorCode code = run(b, x, s, message);
    if (code != 0) message = "PETSc's solve failed: " + petsc_message(code);
    s.times.add("solve", clock.seconds());
    if (!message.empty() && s.message.empty()) s.message = message;
    return message.empty();
  }

 private:
  // Rows this process owns become one contiguous range of PETSc's numbering, in the order of
  // the unknowns; index_[r] is unknown r's PETSc row.
  PetscErrorCode set_up(Eigen::SparseMatrix<double>& A, const Partition& part, const SolverOptions& options, SolveSummary& s) {
    const int n = static_cast<int>(A.rows());
    std::vector<int> count(static_cast<std::size_t>(part.size), 0);
    for (int r = 0; r < n; ++r) ++count[static_cast<std::size_t>(part.size == 1 ? 0 : part.rank_of[static_cast<std::size_t>(r)])];
    std::vector<int> next(static_cast<std::size_t>(part.size), 0);
    for (int k = 1; k < part.size; ++k) next[k] = next[k - 1] + count[k - 1];
    const PetscInt first = next[static_cast<std::size_t>(part.rank)];
    index_.assign(static_cast<std::size_t>(n), 0);
    local_.clear();
    for (int r = 0; r < n; ++r) {
      const int owner = part.size == 1 ? 0 : part.rank_of[static_cast<std::size_t>(r)];
      index_[static_cast<std::size_t>(r)] = next[static_cast<std::size_t>(owner)]++;
      if (owner == part.rank) local_.push_back(r);
    }
    const PetscInt nlocal = static_cast<PetscInt>(local_.size());
    {
      // The rows in row order, then the caller's matrix released: the copies do not all stand
      // in memory while hypre sets up (reads_matrix() is false).
      Eigen::SparseMatrix<double, Eigen::RowMajor> R = A;
      Eigen::SparseMatrix<double>().swap(A);  // assigning an empty matrix would keep A's storage
      std::vector<PetscInt> diagonal(local_.size(), 0), off(local_.size(), 0);
      for (std::size_t k = 0; k < local_.size(); ++k)
        for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(R, local_[k]); it; ++it) {
          const int col = index_[static_cast<std::size_t>(it.col())];
          (col >= first && col < first + nlocal ? diagonal : off)[k]++;
        }
      PetscCall(MatCreate(PETSC_COMM_WORLD, &A_));
      PetscCall(MatSetSizes(A_, nlocal, nlocal, n, n));
      PetscCall(MatSetType(A_, MATAIJ));
      PetscCall(MatSeqAIJSetPreallocation(A_, 0, diagonal.data()));
      PetscCall(MatMPIAIJSetPreallocation(A_, 0, diagonal.data(), 0, off.data()));
      std::vector<PetscInt> cols;
      std::vector<PetscScalar> values;
      for (int r : local_) {
        cols.clear();
        values.clear();
        for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(R, r); it; ++it) {
          cols.push_back(index_[static_cast<std::size_t>(it.col())]);
          values.push_back(it.value());
        }
        const PetscInt row = index_[static_cast<std::size_t>(r)];
        PetscCall(MatSetValues(A_, 1, &row, static_cast<PetscInt>(cols.size()), cols.data(), values.data(), INSERT_VALUES));
      }
      PetscCall(MatAssemblyBegin(A_, MAT_FINAL_ASSEMBLY));
      PetscCall(MatAssemblyEnd(A_, MAT_FINAL_ASSEMBLY));
    }

    PetscCall(KSPCreate(PETSC_COMM_WORLD, &ksp_));
    PetscCall(KSPSetOperators(ksp_, A_, A_));
    // mfp's defaults, then the case's petsc_options, then PETSC_OPTIONS (which wins), in an
    // options database of this solver's own, so that one case's options never leak into the
    // next solve of the process.
    PetscCall(PetscOptionsCreate(&options_));
    PetscCall(PetscOptionsInsertString(options_, options.petsc_options.c_str()));
    if (const char* env = std::getenv("PETSC_OPTIONS")) PetscCall(PetscOptionsInsertString(options_, env));
    PetscCall(PetscObjectSetOptions(reinterpret_cast<PetscObject>(ksp_), options_));
    PC pc = nullptr;
    PetscCall(KSPGetPC(ksp_, &pc));
    PetscCall(PetscObjectSetOptions(reinterpret_cast<PetscObject>(pc), options_));
    if (direct_) {
      PetscCall(KSPSetType(ksp_, KSPPREONLY));
      PetscCall(PCSetType(pc, PCLU));
      PetscCall(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
    } else {
      PetscCall(KSPSetType(ksp_, KSPBCGS));
      PetscCall(PCSetType(pc, PCHYPRE));
      PetscCall(PCHYPRESetType(pc, "boomeramg"));
      // Right preconditioning, so that `tolerance` bounds the true relative residual.
      PetscCall(KSPSetPCSide(ksp_, PC_RIGHT));
      PetscCall(KSPSetNormType(ksp_, KSP_NORM_UNPRECONDITIONED));
      PetscCall(KSPSetTolerances(ksp_, options.tolerance, PETSC_DEFAULT, PETSC_DEFAULT, options.max_iterations));
    }
    reading_options_ = true;
    PetscCall(KSPSetFromOptions(ksp_));
    reading_options_ = false;
#if defined(__GLIBC__)
    // The assembly's and the row copy's freed memory back to the system before hypre sets up
    // its hierarchy, the peak of the solve (glibc keeps freed small blocks otherwise): 1.05 ->
    // 0.99 GB at 1e6 nodes (docs/solver.md, "Memory at 1e6 nodes").
    malloc_trim(0);
#endif
    PetscCall(KSPSetUp(ksp_));
    KSPType ksp_type = nullptr;
    PCType pc_type = nullptr;
    PetscCall(KSPGetType(ksp_, &ksp_type));
    PetscCall(PCGetType(pc, &pc_type));
    std::string pc_name = pc_type ? pc_type : "?";
    if (pc_name == PCHYPRE) {
      const char* hypre = nullptr;
      PetscCall(PCHYPREGetType(pc, &hypre));
      if (hypre) pc_name += std::string(" ") + hypre;
    } else if (pc_name == PCLU || pc_name == PCILU || pc_name == PCCHOLESKY) {
      MatSolverType package = nullptr;
      PetscCall(PCFactorGetMatSolverType(pc, &package));
      if (package) pc_name += std::string(" (") + package + ")";
    }
    s.linear_solver = std::string("PETSc ") + (ksp_type ? ksp_type : "?") + " + " + pc_name;
    return 0;
  }

  PetscErrorCode run(const Eigen::VectorXd& b, Eigen::VectorXd& x, SolveSummary& s, std::string& message) {
    Vec pb = nullptr, px = nullptr, pr = nullptr, all = nullptr;
    VecScatter gather = nullptr;
    PetscCall(MatCreateVecs(A_, &px, &pb));
    for (int r : local_) PetscCall(VecSetValue(pb, index_[static_cast<std::size_t>(r)], b(r), INSERT_VALUES));
    PetscCall(VecAssemblyBegin(pb));
    PetscCall(VecAssemblyEnd(pb));
    PetscCall(KSPSolve(ksp_, pb, px));
    KSPConvergedReason reason;
    PetscInt its = 0;
    PetscCall(KSPGetConvergedReason(ksp_, &reason));
    PetscCall(KSPGetIterationNumber(ksp_, &its));
    if (!direct_) s.iterations += static_cast<int>(its);
    if (reason < 0)
      message =
          std::string("PETSc's solver did not converge (") + KSPConvergedReasons[reason] + ") in " + std::to_string(its) + " iterations";
    // The true relative residual, over every process's rows.
    PetscReal bnorm = 0.0, rnorm = 0.0;
    PetscCall(VecDuplicate(pb, &pr));
    PetscCall(MatMult(A_, px, pr));
    PetscCall(VecAXPY(pr, -1.0, pb));
    PetscCall(VecNorm(pr, NORM_2, &rnorm));
    PetscCall(VecNorm(pb, NORM_2, &bnorm));
    const double residual = rnorm / (bnorm > 0.0 ? bnorm : 1.0);
    // Every unknown on every process.
    PetscCall(VecScatterCreateToAll(px, &gather, &all));
    PetscCall(VecScatterBegin(gather, px, all, INSERT_VALUES, SCATTER_FORWARD));
    PetscCall(VecScatterEnd(gather, px, all, INSERT_VALUES, SCATTER_FORWARD));
    const PetscScalar* values = nullptr;
    PetscCall(VecGetArrayRead(all, &values));
    x.resize(b.size());
    for (Eigen::Index r = 0; r < b.size(); ++r) x(r) = values[index_[static_cast<std::size_t>(r)]];
    PetscCall(VecRestoreArrayRead(all, &values));
    PetscCall(VecScatterDestroy(&gather));
    PetscCall(VecDestroy(&all));
    PetscCall(VecDestroy(&pr));
    PetscCall(VecDestroy(&px));
    PetscCall(VecDestroy(&pb));
    if (!x.allFinite()) {
      if (message.empty()) message = "the linear solve produced no finite solution";
      return 0;
    }
    s.residual = std::max(s.residual, residual);
    if (message.empty() && !(residual < 1e-6)) message = "the solution's residual " + std::to_string(residual) + " is too large";
    return 0;
  }

  bool direct_;
  bool reading_options_ = false;  // inside KSPSetFromOptions
  Mat A_ = nullptr;
  KSP ksp_ = nullptr;
  PetscOptions options_ = nullptr;
  std::vector<PetscInt> index_;
  std::vector<int> local_;
};

}  // namespace

std::unique_ptr<LinearSolver> make_petsc_solver(bool direct) { return std::make_unique<PetscSolver>(direct); }

void sum_across(std::vector<double>& values) {
  if (processes().size > 1)
    MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD);
}
double max_across(double v) {
  if (processes().size > 1) MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  return v;
}
long long sum_across(long long v) {
  if (processes().size > 1) MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_LONG_LONG, MPI_SUM, PETSC_COMM_WORLD);
  return v;
}
long long min_across(long long v) {
  if (processes().size > 1) MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_LONG_LONG, MPI_MIN, PETSC_COMM_WORLD);
  return v;
}

}  // namespace detail

}  // namespace mfp::solver
