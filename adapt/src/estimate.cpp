#include "mfp/adapt/estimate.hpp"

#include "mfp/adapt/metric_ops.hpp"
#include "mfp/solver/shape_functions.hpp"

#include <cmath>

namespace mfp::adapt {

std::vector<Eigen::Matrix2d> recover_hessians(const core::PointCloud& cloud, const solver::StencilBuilder& builder,
                                              const std::vector<double>& u, int stencil_size) {
  const int n = static_cast<int>(cloud.size());
  std::vector<Eigen::Matrix2d> out(n, Eigen::Matrix2d::Zero());
#pragma omp parallel for schedule(dynamic, 256)
  for (int i = 0; i < n; ++i) {
    int size = stencil_size;
    for (int attempt = 0; attempt < 3; ++attempt, size = size * 3 / 2) {
      const std::vector<int> st = builder.build(i, size);
      std::vector<core::Vec2> pts;
      for (int j : st) pts.push_back(cloud.uv[j]);
      const solver::ShapeWeights w = solver::wls_weights(pts, cloud.metric[i], 10, 0.5);
      if (!w.full_rank) continue;
      double hxx = 0, hxy = 0, hyy = 0;
      for (std::size_t j = 0; j < st.size(); ++j) {
        hxx += w.weights(solver::kDxx, static_cast<int>(j)) * u[st[j]];
        hxy += w.weights(solver::kDxy, static_cast<int>(j)) * u[st[j]];
        hyy += w.weights(solver::kDyy, static_cast<int>(j)) * u[st[j]];
      }
      out[i] << hxx, hxy, hxy, hyy;
      break;
    }
  }
  return out;
}

std::vector<std::vector<std::pair<int, double>>> directional_errors(const core::PointCloud& cloud,
                                                                    const solver::StencilBuilder& builder,
                                                                    const std::vector<Eigen::Matrix2d>& hessians,
                                                                    bool anisotropic, int stencil_size) {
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
      const core::Vec2 d = cloud.uv[st[k]] - cloud.uv[i];
      out[i].emplace_back(st[k], 0.5 * h.length_squared(d));
    }
  }
  return out;
}

}  // namespace mfp::adapt
