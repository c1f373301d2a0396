#include "mfp/adapt/next_metrics.hpp"

#include "mfp/adapt/estimate.hpp"
#include "mfp/adapt/metric_ops.hpp"
#include "mfp/core/error.hpp"
#include "mfp/core/timer.hpp"
#include "mfp/solver/stencil.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace mfp::adapt {

std::vector<double> defect_densities(const core::PointCloud& cloud, const std::vector<double>& defect,
                                     const std::vector<std::vector<int>>& neighbours, int solve_degree) {
  return defect_densities(cloud.metric, defect, neighbours, solve_degree);
}

std::vector<double> defect_densities(const std::vector<core::Metric2>& metrics, const std::vector<double>& defect,
                                     const std::vector<std::vector<int>>& neighbours, int solve_degree) {
  const std::size_t n = metrics.size();
  // eta_i = |d_i| h_i^2: the local error the row's truncation error contributes.
  std::vector<double> eta(n, std::numeric_limits<double>::quiet_NaN());
  std::vector<double> finite;
  for (std::size_t i = 0; i < n; ++i)
    if (std::isfinite(defect[i])) finite.push_back(eta[i] = std::abs(defect[i]) / std::sqrt(metrics[i].det()));
  double median = 1.0, largest = 0.0;
  for (double e : finite) largest = std::max(largest, e);
  if (!finite.empty()) {
    std::nth_element(finite.begin(), finite.begin() + static_cast<std::ptrdiff_t>(finite.size() / 2), finite.end());
    if (finite[finite.size() / 2] > 0.0) median = finite[finite.size() / 2];
  }
  const double floor = 1e-8 * (largest > 0.0 ? largest : 1.0);
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    // The root mean square over the node and its neighbours that collocate the PDE (the
    // defect of one row fluctuates with how its stencil falls; Dirichlet nodes have none).
    double sum = 0.0;
    int count = 0;
    auto add = [&](std::size_t j) {
      if (!std::isfinite(eta[j])) return;
      sum += eta[j] * eta[j];
      ++count;
    };
    add(i);
    for (int j : neighbours[i]) add(static_cast<std::size_t>(j));
    const double e = std::max(count > 0 ? std::sqrt(sum / count) : median, floor);
    // eta ~ K h^(p+1) (a truncation error of order p - 1 in h on irregular stencils, p the
    // solve's degree; K h^3 for the quadratic basis): equidistributing eta asks
    // h_new ~ h eta^(-1/(p+1)), density h_new^-2.
    out[i] = std::sqrt(metrics[i].det()) * std::pow(e, 2.0 / (solve_degree + 1));
  }
  return out;
}

namespace {

// The metric of unit determinant with the principal directions of m and its stretch,
// bounded by max_anisotropy. A fitted metric stretched so far that its determinant cancels
// in the components' rounding (det <= 0, h1 not finite) takes the largest stretch.
core::Metric2 shape_of(const core::Metric2& m, double max_anisotropy) {
  const core::Principal p = m.principal();
  const double ratio = p.h1 / p.h2;
  const double stretch = std::isfinite(ratio) ? std::min(ratio, max_anisotropy) : max_anisotropy;
  return core::Metric2::from_spacing(std::sqrt(stretch), 1.0 / std::sqrt(stretch), std::atan2(p.e1.y(), p.e1.x()));
}

}  // namespace

core::Metric2 minimax_shape(const CubicForm& form, const core::Metric2& shape, double r) {
  const core::Principal p = shape.principal();
  const double s0 = p.h1 / p.h2;
  if (!(s0 > 1.0 + 1e-9) || !(r > 0.0)) return shape;
  // The directions sampled, every 2.5 degrees of the half turn (the form's absolute value is even).
  static const std::array<std::pair<double, double>, 72> kDirections = [] {
    std::array<std::pair<double, double>, 72> t;
    for (int k = 0; k < 72; ++k) {
      const double phi = std::numbers::pi * k / 72;
      t[static_cast<std::size_t>(k)] = {std::cos(phi), std::sin(phi)};
    }
    return t;
  }();
  auto worst = [&](double s) {
    const double a = r * std::sqrt(s), b = r / std::sqrt(s);
    double e = 0.0;
    for (const auto& [c, sn] : kDirections) e = std::max(e, form(a * c * p.e1 + b * sn * p.e2));
    return e;
  };
  constexpr int kSteps = 24;
  double best_s = s0, best = worst(s0);
  for (int k = 1; k <= kSteps; ++k) {
    const double s = std::pow(s0, 1.0 - static_cast<double>(k) / kSteps);
    const double e = worst(s);
    if (e < best * (1.0 - 1e-9)) {
      best = e;
      best_s = s;
    }
  }
  if (best_s == s0) return shape;
  return core::Metric2::from_spacing(std::sqrt(best_s), 1.0 / std::sqrt(best_s), std::atan2(p.e1.y(), p.e1.x()));
}

NextMetrics next_metrics(const core::PointCloud& cloud, const std::vector<double>& values, const std::vector<double>& defect,
                         const AdaptOptions& o, double domain_area, double h_min, double h_max, int solve_degree,
                         const std::function<void(const char*)>& on_phase) {
  NextMetrics out;
  core::Stopwatch clock;
  const std::size_t n = cloud.size();
  const solver::StencilBuilder stencils(cloud);
  // Each node's metric and edges in its frame: the parameters of a flat domain, the tangent
  // plane of a surface (solver::StencilBuilder).
  const bool surface = stencils.on_surface();
  const bool anisotropic = o.anisotropic_on(surface);
  std::vector<core::Metric2> now(n);
  for (std::size_t i = 0; i < n; ++i) now[i] = stencils.metric(static_cast<int>(i));
  EdgeFrames frames{[&](int i, int j) { return Vec2(stencils.local(i, j) - stencils.local(i, i)); }, {}};
  if (surface) frames.to_frame_of = [&](int i, int j) { return stencils.to_frame_of(i, j); };
  const bool by_defect = o.size == Size::Defect;
  MFP_CHECK(!by_defect || defect.size() == n,
            "next_metrics: the defect has " + std::to_string(defect.size()) + " values for " + std::to_string(n) + " nodes");
  // 1. Directional errors along the stencil edges (the shape, and with size model the size);
  // an isotropic metric sized by the defect needs only the stencils' neighbours, which the
  // defect's mean and the gradation use in either case.
  std::vector<std::vector<std::pair<int, double>>> edges;
  std::vector<std::vector<int>> neighbours(n);
  const bool needs_model = !by_defect || anisotropic;
  std::vector<CubicForm> forms;
  if (needs_model) {
    if (o.metric_order_resolved() == 3) forms = recover_cubic_forms(cloud, stencils, values);
    edges = o.metric_order_resolved() == 3 ? cubic_directional_errors(cloud, stencils, forms, anisotropic)
                                           : directional_errors(cloud, stencils, recover_hessians(cloud, stencils, values), anisotropic);
    for (std::size_t i = 0; i < n; ++i)
      for (const auto& [j, t] : edges[i]) neighbours[i].push_back(j);
  } else {
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i) {
      const std::vector<int> st = stencils.build(static_cast<int>(i), 12);
      neighbours[i].assign(st.begin() + 1, st.end());
    }
  }
  out.seconds_recovery = clock.seconds();
  if (on_phase) on_phase("fit");
  clock.restart();
  // 2-3. Targets of O(1) (divided by the median directional error) and the least-squares fit.
  std::vector<core::Metric2> fitted(n, core::Metric2(1.0, 0.0, 1.0));
  if (needs_model) {
    std::vector<double> all;
    for (const auto& e : edges)
      for (const auto& [j, t] : e) all.push_back(t);
    std::nth_element(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(all.size() / 2), all.end());
    const double tau = all.empty() || all[all.size() / 2] <= 0.0 ? 1.0 : all[all.size() / 2];
    auto targets = edges;
    for (auto& e : targets)
      for (auto& [j, t] : e) t = std::max(t / tau, 1e-12);
    FitOptions fo = o.fit;
    fo.anisotropic = anisotropic;
    fitted = fit_metrics(static_cast<int>(n), frames, targets, fo, out.fit);
    if (!out.fit.usable) {
      out.seconds_fit = clock.seconds();
      return out;
    }
  } else {
    out.fit.usable = true;
    out.fit.ran = false;
    out.fit.message = "not run: an isotropic metric sized by the defect";
  }
  // 4. The size, normalised to growth x the level's points, each node weighted by the area it
  // stands for (1 / sqrt(det M) of its own metric, scaled to the domain's area): from the
  // defect (each metric's shape, det 1, times the density that equidistributes the local
  // error contributions) or from the model (Lp-optimal scaling of the fitted metrics).
  std::vector<double> area(n);
  double area_sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) area_sum += area[i] = 1.0 / std::sqrt(now[i].det());
  if (domain_area > 0.0)
    for (double& a : area) a *= domain_area / area_sum;
  const double target = o.growth * static_cast<double>(n);
  if (by_defect) {
    const std::vector<double> density = defect_densities(now, defect, neighbours, solve_degree);
    // With the third-derivative forms, each shape's stretch is the minimax one (minimax_shape).
    const bool minimax = anisotropic && !forms.empty();
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i) {
      core::Metric2 shape = shape_of(fitted[i], o.max_anisotropy);
      if (minimax) shape = minimax_shape(forms[i], shape, std::pow(now[i].det(), -0.25));
      fitted[i] = shape.scaled(density[i]);
    }
    out.metrics = lp_normalize(fitted, area, target, std::numeric_limits<double>::infinity(), 2);
  } else {
    out.metrics = lp_normalize(fitted, area, target, o.lp, o.metric_order_resolved());
  }
  // 5. Clipping (and no spacing more than max_refinement times finer than now: a singularity's
  // defect asks for ever finer spacing, and a jump of scales in one level leaves lopsided
  // stencils where the fine cloud meets the coarse one); 6. gradation along the stencil
  // edges. Both add points (or remove them), so the scale is corrected until the count is
  // within 10% of the target (at most 8 passes).
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i < n; ++i)
    for (int j : neighbours[i])
      if (static_cast<std::size_t>(j) > i) pairs.emplace_back(static_cast<int>(i), j);
  const std::vector<core::Metric2> normalised = out.metrics;
  // On a surface the spacing also resolves the geometry: at most an eighth of the radius of
  // curvature (the normal turns by about 7 degrees from node to node, and by about 20 over
  // the estimate's stencil of three spacings' reach), with the curvature estimated from the
  // normals of the node's neighbours, max |n_j - n_i| / |x_j - x_i| (n_j turned to n_i's side
  // of the surface where two patches are oriented apart); not across a fold, which no spacing
  // resolves and the unfolded stencils need not (docs/surfaces.md, "Folds"). The
  // tangent-plane operators' error terms grow with curvature times spacing.
  std::vector<double> h_geometry(n, std::numeric_limits<double>::infinity());
  if (surface)
    for (std::size_t i = 0; i < n; ++i) {
      double kappa = 0.0;
      const core::Vec3& ni = cloud.surface_normal[i];
      for (int j : neighbours[i]) {
        const double d = (cloud.xyz[j] - cloud.xyz[i]).norm();
        if (!(d > 0.0) || stencils.across_fold(static_cast<int>(i), j)) continue;
        const core::Vec3& nj = cloud.surface_normal[j];
        kappa = std::max(kappa, (ni.dot(nj) < 0.0 ? core::Vec3(nj + ni) : core::Vec3(nj - ni)).norm() / d);
      }
      if (kappa > 0.0) h_geometry[i] = 0.125 / kappa;
    }
  double factor = 1.0;
  // Spacing at most max_refinement times finer: density sqrt(det M) at most its square times now.
  const double density_cap = o.max_refinement * o.max_refinement;
  for (int pass = 0; pass < 8; ++pass) {
    for (std::size_t i = 0; i < n; ++i) {
      out.metrics[i] = clip(normalised[i].scaled(factor), h_min, std::min(h_max, h_geometry[i]), o.max_anisotropy);
      const double density = std::sqrt(now[i].det()), next = std::sqrt(out.metrics[i].det());
      if (next > density_cap * density) out.metrics[i] = out.metrics[i].scaled(density_cap * density / next);
    }
    gradate(frames, out.metrics, pairs, o.gradation);
    double count = 0.0;
    for (std::size_t i = 0; i < n; ++i) count += std::sqrt(out.metrics[i].det()) * area[i];
    if (!std::isfinite(count) || !(count > 0.0)) {
      out.metrics.clear();
      out.fit.usable = false;
      out.fit.message = "the next metrics are not finite (their point count is " + std::to_string(count) + ")";
      out.seconds_fit = clock.seconds();
      return out;
    }
    if (std::abs(std::log(count / target)) < std::log(1.1)) break;
    factor *= target / count;
  }
  if (surface)
    for (std::size_t i = 0; i < n; ++i) out.metrics3.push_back(stencils.lifted(static_cast<int>(i), out.metrics[i]));
  for (const auto& m : out.metrics) {
    const core::Principal p = m.principal();
    if (p.h1 >= 10.0 * p.h2) ++out.anisotropic_nodes;
    out.max_stretch = std::max(out.max_stretch, p.h1 / p.h2);
  }
  out.seconds_fit = clock.seconds();
  return out;
}

}  // namespace mfp::adapt
