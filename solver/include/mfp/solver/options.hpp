// The solver's options: plain structs with in-class defaults and validate(), header only,
// so that a case reader can fill and check them without linking the solver.
#pragma once

#include "mfp/core/error.hpp"

#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

namespace mfp::solver {

enum class Basis { Quadratic, Cubic, Quartic, Quintic, Sextic };
// The basis's polynomial degree (2 to 6), its number of monomials (6, 10, 15, 21, 28) and its name.
constexpr int basis_degree(Basis b) { return static_cast<int>(b) + 2; }
constexpr int basis_size(Basis b) { return (basis_degree(b) + 1) * (basis_degree(b) + 2) / 2; }
constexpr const char* basis_name(Basis b) {
  constexpr const char* kNames[] = {"quadratic", "cubic", "quartic", "quintic", "sextic"};
  return kNames[static_cast<int>(b)];
}
// The names of the bases from `from` to the sextic, in order (as case files write them).
inline std::vector<std::string> basis_names(Basis from = Basis::Quadratic) {
  std::vector<std::string> out;
  for (int b = static_cast<int>(from); b <= static_cast<int>(Basis::Sextic); ++b) out.emplace_back(basis_name(static_cast<Basis>(b)));
  return out;
}
// The most monomials of any basis (the sextic's).
inline constexpr int kMaxBasisSize = 28;
// Auto: Direct up to direct_limit unknowns, then Petsc (Iterative when built without PETSc);
// Direct at any size for a closed surface's bordered system (its mean row).
// Direct: UMFPACK (in one process; across processes PETSc's LU through MUMPS). Iterative:
// Eigen's BiCGSTAB + ILUT, one process only. Petsc: a PETSc Krylov solver, by default
// BiCGSTAB preconditioned by hypre's BoomerAMG, configured further by petsc_options and
// the PETSC_OPTIONS environment variable.
enum class LinearSolverKind { Auto, Direct, Iterative, Petsc };
enum class Stabilization { Fic, None };
// Square: one collocation row per node, solved exactly. LeastSquares: a second row per PDE
// node (the same operator on stencils of 4/3 the size, weight 0.1) and the system solved in
// least squares, which removes the grid-scale modes that one row per node can leave on
// strongly stretched clouds (docs/solver.md, "Least-squares collocation"). Auto: least
// squares where a PDE row has convection and the system is solved directly in one process
// (no mean fixed), square otherwise: on the convection-diffusion benchmarks least squares
// removed the estimate's spikes at stabilised rows and lowered the errors (docs/adapt.md,
// "Least squares where there is convection").
enum class Collocation { Auto, Square, LeastSquares };
// The source a PDE row collocates (docs/solver.md, "The source at the nodes"): Mean, the
// hat-weighted mean of f over the node's metric disc (the load of a linear finite element
// per unit hat); Point, f at the node (where f is resolved at the node's scale).
enum class SourceRule { Mean, Point };

// Whether this mfp is built with PETSc (CMake option MFP_PETSC; set for every module that
// links the solver's types).
#ifdef MFP_HAVE_PETSC
inline constexpr bool kPetscBuilt = true;
#else
inline constexpr bool kPetscBuilt = false;
#endif

struct SolverOptions {
  // Nodes per stencil (the node itself included); at least basis size + 2. 0: the basis's
  // default, twice its size (12 quadratic, 20 cubic, 30 quartic, 42 quintic, 56 sextic);
  // stencil() is the size used.
  int stencil_size = 0;  // 0 or in [basis size + 2, 60]
  Basis basis = Basis::Quadratic;
  LinearSolverKind linear_solver = LinearSolverKind::Auto;
  // Auto picks the direct solver up to this many unknowns, PETSc (or the iterative one) above.
  std::size_t direct_limit = 250'000;
  // PETSc's own options ("-ksp_type gmres -pc_type gamg"), applied after mfp's defaults;
  // the PETSC_OPTIONS environment variable is applied after these, so it wins.
  std::string petsc_options;
  core::SourceRef petsc_options_where;  // where they were given, for PETSc's refusal of them
  Stabilization stabilization = Stabilization::Fic;
  Collocation collocation = Collocation::Auto;
  SourceRule source = SourceRule::Point;
  // Crosswind diffusion, as a fraction of the streamline one (FIC only).
  double crosswind = 0.25;  // in [0, 1]
  // A stencil whose scaled least-squares matrix has a larger condition number is enlarged
  // (by half its size, at most three times).
  double max_condition = 1e6;
  // Width of the WLS weight (c / dm, shape_functions.hpp). 0: for each PDE row, the width of
  // 0.15, 0.3 and 0.5 with a positive -Laplace centre and the smallest Taylor-remainder bound.
  double weight_width = 0.0;  // 0 or in (0, 1]
  // Each stencil node's weight in the fit times its area (det(M_j)^(-1/2)) over the
  // centre's, on rows without convection: the fit then approximates the continuous weighted
  // projection however the cloud is graded. The error estimate's operator sets it
  // (adapt.estimate_weights, docs/adapt.md "The estimate's weights"); the solve does not.
  bool area_weights = false;
  // At the corners of a flat domain whose leading singular exponent is below 2 and not an
  // integer (re-entrant corners, cracks, obtuse corners between Dirichlet edges, ...), the
  // rows whose stencils reach the corner fit the singular function r^lambda sin/cos(lambda
  // theta) besides the polynomial basis (docs/solver.md, "Corner singularities"); the default
  // (`solver.corner_singularities: none` turns it off).
  bool corner_singularities = true;
  // With collocation auto: least squares on every system it can solve (one process, direct,
  // no fixed mean), not only where there is convection. Set by the adaptive loop for
  // anisotropic levels (docs/adapt.md); not a case key.
  bool least_squares_preferred = false;
  // Iterative solvers (Eigen's and PETSc's): relative residual and iteration cap.
  double tolerance = 1e-10;
  int max_iterations = 5000;
  // ILUT preconditioner: drop tolerance and fill factor.
  double ilut_drop = 1e-4;
  int ilut_fill = 10;

  int basis_size() const { return solver::basis_size(basis); }
  static int default_stencil_size(Basis b) { return 2 * solver::basis_size(b); }
  int stencil() const { return stencil_size > 0 ? stencil_size : default_stencil_size(basis); }
  // "" when valid, else what is wrong (the field, its value, the constraint).
  std::string validate() const;
};

inline std::string SolverOptions::validate() const {
  std::ostringstream out;
  if (stencil_size != 0 && (stencil_size < basis_size() + 2 || stencil_size > 60))
    out << "stencil_size = " << stencil_size << " must be in [" << basis_size() + 2 << ", 60] for this basis";
  else if (!(crosswind >= 0.0 && crosswind <= 1.0)) out << "crosswind = " << crosswind << " must be in [0, 1]";
  else if (!(max_condition > 1.0)) out << "max_condition = " << max_condition << " must be > 1";
  else if (!(weight_width >= 0.0 && weight_width <= 1.0)) out << "weight_width = " << weight_width << " must be in [0, 1]";
  else if (!(tolerance > 0.0 && tolerance < 1.0)) out << "tolerance = " << tolerance << " must be in (0, 1)";
  else if (max_iterations < 1) out << "max_iterations = " << max_iterations << " must be >= 1";
  else if (!(ilut_drop >= 0.0)) out << "ilut_drop = " << ilut_drop << " must be >= 0";
  else if (ilut_fill < 1) out << "ilut_fill = " << ilut_fill << " must be >= 1";
  else if (linear_solver == LinearSolverKind::Petsc && !kPetscBuilt)
    out << "linear_solver = petsc: this mfp is built without PETSc (configure with -DMFP_PETSC=ON, petsc-dev installed)";
  else if (!petsc_options.empty() && !kPetscBuilt) out << "petsc_options need PETSc, and this mfp is built without it";
  return out.str();
}

}  // namespace mfp::solver
