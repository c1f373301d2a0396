#include "mfp/adapt/estimate.hpp"

#include "mfp/adapt/metric_ops.hpp"
#include "mfp/solver/shape_functions.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mfp::adapt {

namespace {

// For every node (in parallel): the stencil of stencil_size nodes, grown by half twice when
// the fit is rank deficient; fit(i, stencil, points) returns whether it succeeded.
template <class Fit>
void fit_at_every_node(const core::PointCloud& cloud, const solver::StencilBuilder& builder, int stencil_size, Fit&& fit) {
  const int n = static_cast<int>(cloud.size());
#pragma omp parallel for schedule(dynamic, 256)
  for (int i = 0; i < n; ++i) {
    int size = stencil_size;
    for (int attempt = 0; attempt < 3; ++attempt, size = size * 3 / 2) {
      const std::vector<int> st = builder.build(i, size);
      std::vector<core::Vec2> pts;
      for (int j : st) pts.push_back(builder.local(i, j));
      if (fit(i, st, pts)) break;
    }
  }
}

}  // namespace

std::vector<Eigen::Matrix2d> recover_hessians(const core::PointCloud& cloud, const solver::StencilBuilder& builder,
                                              const std::vector<double>& u, int stencil_size) {
  std::vector<Eigen::Matrix2d> out(cloud.size(), Eigen::Matrix2d::Zero());
  fit_at_every_node(cloud, builder, stencil_size, [&](int i, const std::vector<int>& st, const std::vector<core::Vec2>& pts) {
    const solver::ShapeWeights w = solver::wls_weights(pts, builder.metric(i), 10, 0.5, INFINITY);  // only full rank matters
    if (!w.full_rank) return false;
    double hxx = 0, hxy = 0, hyy = 0;
    for (std::size_t j = 0; j < st.size(); ++j) {
      hxx += w.weights(solver::kDxx, static_cast<int>(j)) * u[st[j]];
      hxy += w.weights(solver::kDxy, static_cast<int>(j)) * u[st[j]];
      hyy += w.weights(solver::kDyy, static_cast<int>(j)) * u[st[j]];
    }
    out[i] << hxx, hxy, hxy, hyy;
    return true;
  });
  return out;
}

std::vector<std::vector<std::pair<int, double>>> directional_errors(const core::PointCloud& cloud, const solver::StencilBuilder& builder,
                                                                    const std::vector<Eigen::Matrix2d>& hessians, bool anisotropic,
                                                                    int stencil_size) {
  const int n = static_cast<int>(cloud.size());
  double scale = 0.0;
  for (const auto& h : hessians) scale = std::max(scale, h.norm());
  const double floor = 1e-8 * (scale > 0.0 ? scale : 1.0);
  std::vector<std::vector<std::pair<int, double>>> out(n);
#pragma omp parallel for schedule(dynamic, 256)
  for (int i = 0; i < n; ++i) {
    core::Metric2 h = absolute(hessians[i], floor);
    if (!anisotropic) {
      const double lmax = 0.5 * (h.a() + h.c()) + std::hypot(0.5 * (h.a() - h.c()), h.b());
      h = core::Metric2(lmax, 0.0, lmax);
    }
    const std::vector<int> st = builder.build(i, stencil_size);
    for (std::size_t k = 1; k < st.size(); ++k) {
      const core::Vec2 d = builder.local(i, st[k]) - builder.local(i, i);
      out[i].emplace_back(st[k], 0.5 * h.length_squared(d));
    }
  }
  return out;
}

std::vector<CubicForm> recover_cubic_forms(const core::PointCloud& cloud, const solver::StencilBuilder& builder,
                                           const std::vector<double>& u, int stencil_size) {
  std::vector<CubicForm> out(cloud.size());
  fit_at_every_node(cloud, builder, stencil_size, [&](int i, const std::vector<int>& st, const std::vector<core::Vec2>& pts) {
    const solver::WlsFit fit = solver::wls_fit(pts, builder.metric(i), 15, 0.5, INFINITY);  // only full rank matters
    if (!fit.full_rank) return false;
    out[i].L = fit.L;
    for (int k = 0; k < 9; ++k) {
      double a = 0.0;
      for (std::size_t j = 0; j < st.size(); ++j) a += fit.coefficients(6 + k, static_cast<int>(j)) * u[st[j]];
      out[i].a[k] = a;
    }
    return true;
  });
  return out;
}

std::vector<std::vector<std::pair<int, double>>> cubic_directional_errors(const core::PointCloud& cloud,
                                                                          const solver::StencilBuilder& builder,
                                                                          const std::vector<CubicForm>& forms, bool anisotropic,
                                                                          int stencil_size) {
  const int n = static_cast<int>(cloud.size());
  // |T| along unit directions, sampled: its maximum per node and over the cloud.
  constexpr int kDirections = 180;
  std::vector<core::Vec2> directions(kDirections);
  for (int k = 0; k < kDirections; ++k) {
    const double angle = std::numbers::pi * k / kDirections;
    directions[static_cast<std::size_t>(k)] = core::Vec2(std::cos(angle), std::sin(angle));
  }
  std::vector<double> t_max(n, 0.0);
#pragma omp parallel for schedule(dynamic, 256)
  for (int i = 0; i < n; ++i)
    for (const core::Vec2& d : directions) t_max[i] = std::max(t_max[i], std::abs(forms[i](d)));
  double scale = 0.0;
  for (double t : t_max) scale = std::max(scale, t);
  const double floor = 1e-8 * (scale > 0.0 ? scale : 1.0);
  std::vector<std::vector<std::pair<int, double>>> out(n);
#pragma omp parallel for schedule(dynamic, 256)
  for (int i = 0; i < n; ++i) {
    const std::vector<int> st = builder.build(i, stencil_size);
    for (std::size_t k = 1; k < st.size(); ++k) {
      const core::Vec2 d = builder.local(i, st[k]) - builder.local(i, i);
      const double len3 = std::pow(d.norm(), 3.0);
      const double t = anisotropic ? std::abs(forms[i](d)) : t_max[i] * len3;
      out[i].emplace_back(st[k], std::pow(std::max(t, floor * len3), 2.0 / 3.0));
    }
  }
  return out;
}

}  // namespace mfp::adapt
