// The adaptive loop's options: plain structs with in-class defaults and validate(), header
// only, so that a case reader can fill and check them without linking Ceres or the solver.
#pragma once

#include "mfp/solver/options.hpp"

#include <cstddef>
#include <optional>
#include <sstream>
#include <string>

namespace mfp::adapt {

struct FitOptions {
  double coupling = 0.05;   // weight of ||S_i - S_j||^2 (>= 0)
  double huber = 1.0;       // Huber loss scale of the log residuals (> 0)
  int max_iterations = 50;  // Levenberg-Marquardt iterations (>= 1)
  bool anisotropic = true;  // false: M_i = exp(s_i) I
};

enum class Estimator { Recovery, Exact };
enum class Norm { Max, Rms };
enum class Mode { Adaptive, Uniform };
// Where the next metric's size comes from: the defect of the solve (the scheme's truncation
// error at uh, equidistributed) or the recovered derivatives' error model (Lp-optimal).
enum class Size { Defect, Model };

struct AdaptOptions {
  int levels = 8;                    // levels to run at most (>= 1)
  double target_error = 0.0;         // stop when the estimate (or the true error with estimator exact) is below; 0: off
  std::size_t max_points = 200'000;  // stop before a level would exceed this many points
  Estimator estimator = Estimator::Recovery;
  Norm norm = Norm::Max;     // the norm of the stopping test and of the report's headline error
  Size size = Size::Defect;  // docs/adapt.md, "The size of the next metric"
  double lp = 4.0;           // p of the Lp-optimal normalisation with size model (> 0, or infinity)
  // Derivatives that drive the metric's shape (and with size model its size): 2 (Hessian) or
  // 3 (third derivatives); 0: 3 with size defect, 2 with size model.
  int metric_order = 0;
  // The operator of the defect-correction estimate: its basis (of a higher degree than the
  // solve's) and stencil size (docs/adapt.md, "The error estimate").
  // Unset: quartic on 50 nodes for a quadratic or cubic solve (session 19; before, cubic on
  // 30 for anisotropic metrics, which overestimated 2-12x on smooth problems:
  // docs/adapt.md), sextic on 60 for a quartic or quintic solve.
  std::optional<solver::Basis> estimate_basis;
  int estimate_stencil = 0;  // in [basis size + 2, 60]; 0: 60 for sextic, 50 for quartic and quintic, 30 for cubic
  // Its fit weighs each stencil node by its area on rows without convection (weights: area,
  // the default) or not (plain); docs/adapt.md, "The estimate's weights".
  bool estimate_area_weights = true;
  double h_min = 0.0;             // smallest spacing (0: 1e-9 x model size)
  double h_max = 0.0;             // largest spacing (0: 0.1 x model size)
  double max_anisotropy = 100.0;  // largest h1 / h2 (>= 1)
  double gradation = 1.3;         // growth factor beta per unit metric length (>= 1)
  double max_refinement = 4.0;    // no node's spacing more than this many times finer than at the level before (>= 1)
  double growth = 2.0;            // target point count of level k+1 = growth x points of level k (> 1)
  Mode mode = Mode::Adaptive;     // uniform: the case's spacing halved at every level
  // true: the shape (and with size model the size) from the recovered derivatives. Unset:
  // true on a flat domain, false on a surface (anisotropic_on).
  std::optional<bool> anisotropic;
  double time_limit = 0.0;  // seconds; 0: none. No level starts that would end past it
  FitOptions fit;

  bool anisotropic_on(bool surface) const { return anisotropic.value_or(!surface); }
  int metric_order_resolved() const { return metric_order != 0 ? metric_order : size == Size::Defect ? 3 : 2; }
  // The estimate's operator as resolved from the two above, for a solve with basis `solve`.
  solver::Basis estimate_operator_basis(solver::Basis solve = solver::Basis::Quadratic) const {
    if (estimate_basis) return *estimate_basis;
    return solver::basis_degree(solve) >= 4 ? solver::Basis::Sextic : solver::Basis::Quartic;
  }
  int estimate_operator_stencil(solver::Basis solve = solver::Basis::Quadratic) const {
    if (estimate_stencil > 0) return estimate_stencil;
    const solver::Basis b = estimate_operator_basis(solve);
    return b == solver::Basis::Cubic ? 30 : b == solver::Basis::Sextic ? 60 : 50;
  }

  // "" when valid with a solve of basis `solve`, else what is wrong (the field, its value,
  // the constraint).
  std::string validate(solver::Basis solve = solver::Basis::Quadratic) const;
};

inline std::string AdaptOptions::validate(solver::Basis solve) const {
  std::ostringstream out;
  const solver::Basis estimate = estimate_operator_basis(solve);
  if (levels < 1) out << "levels = " << levels << " must be >= 1";
  else if (!(target_error >= 0.0)) out << "target_error = " << target_error << " must be >= 0";
  else if (max_points < 1) out << "max_points must be >= 1";
  else if (!(lp > 0.0)) out << "lp = " << lp << " must be > 0";
  else if (metric_order != 0 && metric_order != 2 && metric_order != 3) out << "metric_order = " << metric_order << " must be 2 or 3";
  else if (solver::basis_degree(estimate) <= solver::basis_degree(solve))
    out << "estimate_basis = " << solver::basis_name(estimate) << " must be of a higher degree than the solve's "
        << solver::basis_name(solve) << " basis"
        << (solve == solver::Basis::Sextic ? " (there is none: the adaptive loop needs a solve of degree 5 or less)" : "");
  else if (const int m = solver::basis_size(estimate), st = estimate_operator_stencil(solve); st < m + 2 || st > 60)
    out << "estimate_stencil = " << st << " must be in [" << m + 2 << ", 60] for the " << solver::basis_name(estimate) << " estimate";
  else if (!(h_min >= 0.0)) out << "h_min = " << h_min << " must be >= 0";
  else if (!(h_max >= 0.0)) out << "h_max = " << h_max << " must be >= 0";
  else if (h_min > 0.0 && h_max > 0.0 && h_min > h_max) out << "h_min = " << h_min << " must not exceed h_max = " << h_max;
  else if (!(max_anisotropy >= 1.0)) out << "max_anisotropy = " << max_anisotropy << " must be >= 1";
  else if (!(gradation >= 1.0)) out << "gradation = " << gradation << " must be >= 1";
  else if (!(max_refinement >= 1.0)) out << "max_refinement = " << max_refinement << " must be >= 1";
  else if (!(growth > 1.0)) out << "growth = " << growth << " must be > 1";
  else if (!(time_limit >= 0.0)) out << "time_limit = " << time_limit << " must be >= 0";
  return out.str();
}

}  // namespace mfp::adapt
