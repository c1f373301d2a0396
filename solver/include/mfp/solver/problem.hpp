// The boundary value problem on a point cloud:
//   -div(k grad u) + a . grad u + c u = f   in the domain,
// with, per boundary curve, u = g (Dirichlet), k du/dn = g (Neumann, n the outward normal)
// or k du/dn + alpha u = g (Robin). Coefficients are functions of the position; the solver
// samples them at the nodes, one node after another, before any parallel work, unless the
// problem says its functions may be called from several threads at once (thread_safe).
// On a surface cloud (PointCloud::patch not empty) the operator is the surface one,
// -div_S(k grad_S u) + a . grad_S u + c u = f, its data are functions of the position in
// space (Problem::surface), the velocity is projected onto the tangent planes, boundary
// conditions hold on the curves that bound the surface (n the outward conormal), and a
// closed surface without reaction is solved with the mean of u fixed (docs/surfaces.md).
#pragma once

#include "mfp/core/error.hpp"
#include "mfp/core/types.hpp"
#include "mfp/solver/options.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace mfp::solver {

using core::Vec2;
using core::Vec3;
using ScalarFunction = std::function<double(const Vec2&)>;
// A function of the position in space (data on surface models).
using SpaceFunction = std::function<double(const Vec3&)>;
// A boundary datum on a surface: of the position and the outward unit conormal (the unit
// vector tangent to the surface, normal to the boundary curve, pointing out of the surface).
using SpaceBoundaryFunction = std::function<double(const Vec3& x, const Vec3& conormal)>;
// A boundary datum may depend on the outward normal (k du/dn of an exact solution).
using BoundaryFunction = std::function<double(const Vec2& p, const Vec2& normal)>;

enum class BcType { Dirichlet, Neumann, Robin };
constexpr const char* to_string(BcType t) { return t == BcType::Dirichlet ? "dirichlet" : t == BcType::Neumann ? "neumann" : "robin"; }

struct CurveCondition {
  BcType type = BcType::Dirichlet;
  BoundaryFunction value;                // g
  ScalarFunction alpha;                  // Robin coefficient (Robin only)
  SpaceBoundaryFunction value_in_space;  // g on a surface model
  SpaceFunction alpha_in_space;          // Robin coefficient on a surface model
  core::SourceRef where;
};

// The data of a problem on a surface model, as functions of (x, y, z); empty functions are
// k = 1 and a, c, f = 0.
struct SurfaceData {
  SpaceFunction diffusion, velocity_x, velocity_y, velocity_z, reaction, source, exact;
};

struct Problem {
  ScalarFunction diffusion;   // k > 0
  ScalarFunction velocity_x;  // a (empty: zero)
  ScalarFunction velocity_y;
  ScalarFunction reaction;  // c (empty: zero)
  ScalarFunction source;    // f (empty: zero)
  ScalarFunction exact;     // optional: enables error norms
  SurfaceData surface;      // the data on a surface cloud (the flat functions above are then unused)
  // One condition per curve index of the cloud (curve_names); every boundary curve needs one.
  // On a surface model the conditions are matched by name instead: conditions[k] holds on the
  // curve named condition_names[k] (the clouds of a model's levels number curves as they meet them).
  std::vector<std::optional<CurveCondition>> conditions;
  std::vector<std::string> condition_names;
  // Every function above may be called from several threads at once (io::make_problem's
  // expressions may: a parser per thread); the solver then samples them in parallel, with the
  // same values and the same refusals.
  bool thread_safe = false;
  core::SourceRef where;            // the problem section
  core::SourceRef diffusion_where;  // for "k <= 0 at a node"
  core::SourceRef source_where;     // for "the source is not finite at a Dirichlet node next to ..."
};

}  // namespace mfp::solver
