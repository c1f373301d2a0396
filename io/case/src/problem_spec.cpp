// make_problem(): the case's `problem:` section as the solver's Problem.
#include "mfp/io/case.hpp"

#include "mfp/core/parallel.hpp"

#include <array>
#include <cmath>

namespace mfp::io {

namespace {
solver::ScalarFunction wrap(const std::shared_ptr<Expression>& e) {
  if (!e) return {};
  return [e](const core::Vec2& p) { return (*e)(p.x(), p.y()); };
}
}  // namespace

namespace {
// f'(0) from f on t >= 0: fourth-order one-sided differences at the steps h0 2^-k,
// k = 0..24, and of those the one that agrees best with the next (the step then resolves f,
// whose scale near a singular point can be far below h0, and is above the round-off's
// growth).
template <class F>
double one_sided_derivative(const F& f, double h0) {
  const double f0 = f(0.0);
  auto difference = [&](double h) { return (-25 * f0 + 48 * f(h) - 36 * f(2 * h) + 16 * f(3 * h) - 3 * f(4 * h)) / (12 * h); };
  double previous = difference(h0), best = previous, best_gap = INFINITY;
  for (int k = 1; k <= 24; ++k) {
    const double next = difference(std::ldexp(h0, -k));
    const double gap = std::abs(next - previous);
    if (gap < best_gap) {
      best_gap = gap;
      best = next;
    }
    previous = next;
  }
  return best;
}

solver::SpaceFunction wrap3(const std::shared_ptr<Expression>& e) {
  if (!e) return {};
  return [e](const core::Vec3& x) { return (*e)(x.x(), x.y(), x.z()); };
}

// The datum g of a boundary condition, a function of the position and the outward normal (P:
// Vec2 on a flat domain, Vec3 on a surface): its value, or u, k du/dn or k du/dn + alpha u of
// the exact solution (`flux` gives k du/dn); `wrap` makes an expression a function of P.
template <class P, class Wrap, class Flux>
std::function<double(const P&, const P&)> condition_value(const ProblemSpec::Boundary& bc, const std::shared_ptr<Expression>& exact,
                                                          Wrap wrap, Flux flux) {
  if (bc.value) {
    const auto v = wrap(bc.value);
    return [v](const P& x, const P&) { return v(x); };
  }
  const auto u = wrap(exact);
  if (bc.type == solver::BcType::Dirichlet) return [u](const P& x, const P&) { return u(x); };
  if (bc.type == solver::BcType::Neumann) return flux;
  const auto alpha = wrap(bc.alpha);
  return [flux, alpha, u](const P& x, const P& n) { return flux(x, n) + alpha(x) * u(x); };
}

// A surface model's problem: its data in space, its conditions by curve name.
void make_surface_problem(const ProblemSpec& spec, double c_size, solver::Problem& p) {
  solver::SurfaceData& s = p.surface;
  s.diffusion = wrap3(spec.diffusion);
  s.velocity_x = wrap3(spec.velocity_x);
  s.velocity_y = wrap3(spec.velocity_y);
  s.velocity_z = wrap3(spec.velocity_z);
  s.reaction = wrap3(spec.reaction);
  s.source = wrap3(spec.source);
  s.exact = wrap3(spec.exact);
  const auto exact = spec.exact;
  const solver::SpaceFunction k = s.diffusion ? s.diffusion : solver::SpaceFunction([](const core::Vec3&) { return 1.0; });
  const double step = 1e-3 * c_size;
  // k du/dn of the exact solution along the conormal, by fourth-order central differences of
  // the expression in space (the conormal is tangent, so the derivative of any extension of
  // u off the surface along it is the surface derivative).
  auto flux = [exact, k, step](const core::Vec3& x, const core::Vec3& n) {
    auto u = [&](double t) {
      const core::Vec3 y = x + t * n;
      return (*exact)(y.x(), y.y(), y.z());
    };
    return k(x) * (-u(2 * step) + 8 * u(step) - 8 * u(-step) + u(-2 * step)) / (12 * step);
  };
  for (const auto& bc : spec.boundary) {
    solver::CurveCondition cond;
    cond.type = bc.type;
    cond.where = bc.where;
    if (bc.type == solver::BcType::Robin) cond.alpha_in_space = wrap3(bc.alpha);
    cond.value_in_space = condition_value<core::Vec3>(bc, exact, wrap3, flux);
    for (const std::string& name : bc.curve_names) {
      p.conditions.push_back(cond);
      p.condition_names.push_back(name);
    }
  }
}
}  // namespace

solver::Problem make_problem(const Case& c) {
  MFP_CHECK(c.problem.has_value(), "make_problem needs a problem section");
  const ProblemSpec& spec = *c.problem;
  solver::Problem p;
  p.where = spec.where;
  p.diffusion_where = spec.diffusion_where;
  p.source_where = spec.source ? spec.source->where() : spec.where;
  p.thread_safe = true;  // expressions keep a parser per thread
  if (c.surface()) {
    make_surface_problem(spec, c.size(), p);
    return p;
  }
  p.diffusion = spec.diffusion ? wrap(spec.diffusion) : solver::ScalarFunction([](const core::Vec2&) { return 1.0; });
  p.velocity_x = wrap(spec.velocity_x);
  p.velocity_y = wrap(spec.velocity_y);
  p.reaction = wrap(spec.reaction);
  p.source = wrap(spec.source);
  p.exact = wrap(spec.exact);
  p.conditions.resize(c.flat().geometry.curves.size());
  const double step = 1e-3 * c.size();
  const auto exact = spec.exact;
  const solver::ScalarFunction k = p.diffusion;
  // k du/dn of the exact solution, by one-sided differences along the inward normal
  // (one_sided_derivative): the expression is only evaluated inside the domain (an exact
  // solution may be undefined outside it, x^0.6 beyond x = 0, or have its branch cut on the
  // boundary, as the angle of a re-entrant corner's function does), and next to a corner
  // singularity the step shrinks to the distance from it.
  auto flux = [exact, k, step](const core::Vec2& x, const core::Vec2& n) {
    auto u = [&](double t) { return (*exact)(x.x() - t * n.x(), x.y() - t * n.y()); };
    return -k(x) * one_sided_derivative(u, step);
  };
  for (const auto& bc : spec.boundary) {
    solver::CurveCondition cond;
    cond.type = bc.type;
    cond.where = bc.where;
    if (bc.type == solver::BcType::Robin) cond.alpha = wrap(bc.alpha);
    cond.value = condition_value<core::Vec2>(bc, exact, wrap, flux);
    for (int curve : bc.curves) p.conditions[curve] = cond;
  }
  return p;
}

std::vector<double> exact_at(const Case& c, const core::PointCloud& cloud) {
  MFP_CHECK(c.problem && c.problem->exact, "exact_at needs problem.exact");
  std::vector<double> out(cloud.size());
  const Expression& u = *c.problem->exact;
  core::parallel_for(0, cloud.size(), true, [&](std::size_t i) {
    out[i] = c.surface() ? u(cloud.xyz[i].x(), cloud.xyz[i].y(), cloud.xyz[i].z()) : u(cloud.uv[i].x(), cloud.uv[i].y());
  });
  return out;
}

}  // namespace mfp::io
