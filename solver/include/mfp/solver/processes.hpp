// The processes of a run: one, or K started by `mpirun -np K` (MPI, through PETSc when mfp
// is built with it). The cloud is replicated: every process generates the same one; each
// assembles its block of rows of the collocation system and PETSc solves across them
// (docs/solver.md, "Runs across processes").
#pragma once

namespace mfp::solver {

struct Processes {
  int rank = 0;  // this process, in [0, size)
  int size = 1;
};

// This process's place in MPI_COMM_WORLD ({0, 1} when MPI is not running).
Processes processes();

// Starts MPI and PETSc when the program was launched by mpirun (the launcher's environment
// says so), so that processes() is known before anything runs; in a program started on its
// own PETSc starts on first use instead. PETSc, once started, is finalised at exit.
void start_processes();

// True when `v` is true on any process (collective: every process must call it). Decisions
// taken on one process's clock (adapt.time_limit) go through it, so all take the same.
bool any_process(bool v);

}  // namespace mfp::solver
