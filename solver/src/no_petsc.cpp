// A build without PETSc (MFP_PETSC=OFF): one process, no PETSc solver, collectives that have
// nothing to collect.
#include "linear_solver.hpp"

#include "mfp/solver/processes.hpp"

namespace mfp::solver {

Processes processes() { return {}; }
void start_processes() {}
bool any_process(bool v) { return v; }

namespace detail {

std::unique_ptr<LinearSolver> make_petsc_solver(bool) { return nullptr; }
void sum_across(std::vector<double>&) {}
double max_across(double v) { return v; }
long long sum_across(long long v) { return v; }
long long min_across(long long v) { return v; }

}  // namespace detail

}  // namespace mfp::solver
