// The boundary value problem on a point cloud:
//   -div(k grad u) + a . grad u + c u = f   in the domain,
// with, per boundary curve, u = g (Dirichlet), k du/dn = g (Neumann, n the outward normal)
// or k du/dn + alpha u = g (Robin). Coefficients are functions of the position; the solver
// samples them at the nodes, one node after another, before any parallel work.
#pragma once

#include "mfp/core/error.hpp"
#include "mfp/core/types.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace mfp::solver {

using core::Vec2;
using ScalarFunction = std::function<double(const Vec2&)>;
// A boundary datum may depend on the outward normal (k du/dn of an exact solution).
using BoundaryFunction = std::function<double(const Vec2& p, const Vec2& normal)>;

enum class BcType { Dirichlet, Neumann, Robin };
const char* to_string(BcType t);

struct CurveCondition {
  BcType type = BcType::Dirichlet;
  BoundaryFunction value;  // g
  ScalarFunction alpha;    // Robin coefficient (Robin only)
  core::SourceRef where;
};

struct Problem {
  ScalarFunction diffusion;   // k > 0
  ScalarFunction velocity_x;  // a (empty: zero)
  ScalarFunction velocity_y;
  ScalarFunction reaction;    // c (empty: zero)
  ScalarFunction source;      // f (empty: zero)
  ScalarFunction exact;       // optional: enables error norms
  // One condition per curve index of the cloud (curve_names); every boundary curve needs one.
  std::vector<std::optional<CurveCondition>> conditions;
  core::SourceRef where;            // the problem section
  core::SourceRef diffusion_where;  // for "k <= 0 at a node"
};

enum class Basis { Quadratic, Cubic, Quartic };
// The basis's polynomial degree (2, 3, 4), its number of monomials (6, 10, 15) and its name.
constexpr int basis_degree(Basis b) { return b == Basis::Quadratic ? 2 : b == Basis::Cubic ? 3 : 4; }
constexpr int basis_size(Basis b) { return (basis_degree(b) + 1) * (basis_degree(b) + 2) / 2; }
constexpr const char* basis_name(Basis b) { return b == Basis::Quadratic ? "quadratic" : b == Basis::Cubic ? "cubic" : "quartic"; }
enum class LinearSolverKind { Auto, Direct, Iterative };
enum class Stabilization { Fic, None };

struct SolverOptions {
  // Nodes per stencil (the node itself included); at least basis size + 2.
  int stencil_size = 12;  // in [8, 60]
  Basis basis = Basis::Quadratic;
  LinearSolverKind linear_solver = LinearSolverKind::Auto;
  // Auto picks the direct solver up to this many unknowns, the iterative one above.
  std::size_t direct_limit = 250'000;
  Stabilization stabilization = Stabilization::Fic;
  // Crosswind diffusion, as a fraction of the streamline one (FIC only).
  double crosswind = 0.25;  // in [0, 1]
  // A stencil whose scaled least-squares matrix has a larger condition number is enlarged
  // (by half its size, at most three times).
  double max_condition = 1e6;
  // Width of the WLS weight (c / dm, shape_functions.hpp). 0: for each PDE row, the width of
  // 0.15, 0.3 and 0.5 with a positive -Laplace centre and the smallest Taylor-remainder bound.
  double weight_width = 0.0;  // 0 or in (0, 1]
  // Iterative solver: relative residual and iteration cap.
  double tolerance = 1e-10;
  int max_iterations = 5000;
  // ILUT preconditioner: drop tolerance and fill factor.
  double ilut_drop = 1e-4;
  int ilut_fill = 10;

  int basis_size() const { return solver::basis_size(basis); }
  std::string validate() const;
};

}  // namespace mfp::solver
