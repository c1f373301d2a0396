#include "mfp/adapt/metric_ops.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace mfp::adapt {

Metric2 absolute(const Eigen::Matrix2d& h, double floor) {
  const Eigen::Matrix2d sym = 0.5 * (h + h.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(sym);
  const Eigen::Vector2d l = es.eigenvalues().cwiseAbs().cwiseMax(floor);
  return Metric2::from_matrix(es.eigenvectors() * l.asDiagonal() * es.eigenvectors().transpose());
}

std::vector<Metric2> lp_normalize(const std::vector<Metric2>& m, const std::vector<double>& area, double target, double p, int order) {
  // p = inf is the limit: integrand det^(1/2), no local det factor (M = c |H|).
  const bool inf = std::isinf(p);
  const double mp = order * p;
  const double e_int = inf ? 0.5 : mp / (2.0 * (mp + 2.0)), e_loc = inf ? 0.0 : -1.0 / (mp + 2.0);
  double integral = 0.0;
  for (std::size_t i = 0; i < m.size(); ++i) integral += std::pow(m[i].det(), e_int) * area[i];
  std::vector<Metric2> out(m.size());
  for (std::size_t i = 0; i < m.size(); ++i) out[i] = m[i].scaled(target / integral * std::pow(m[i].det(), e_loc));
  return out;
}

Metric2 clip(const Metric2& m, double h_min, double h_max, double max_anisotropy) {
  core::Principal p = m.principal();
  double h1 = std::clamp(p.h1, h_min, h_max), h2 = std::clamp(p.h2, h_min, h_max);
  if (h1 > max_anisotropy * h2) h1 = max_anisotropy * h2;
  const double angle = std::atan2(p.e1.y(), p.e1.x());
  return Metric2::from_spacing(h1, h2, angle);
}

Metric2 intersect(const Metric2& a, const Metric2& b) {
  // Generalised eigenvectors of (b, a): a^-1 b P = P Lambda; in that basis both are diagonal.
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> es(b.matrix(), a.matrix());
  const Eigen::Matrix2d P = es.eigenvectors();
  Eigen::Vector2d d;
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector2d v = P.col(k);
    d(k) = std::max(v.dot(a.matrix() * v), v.dot(b.matrix() * v));
  }
  const Eigen::Matrix2d Pinv = P.inverse();
  return Metric2::from_matrix(Pinv.transpose() * d.asDiagonal() * Pinv);
}

int gradate(const std::vector<Vec2>& x, std::vector<Metric2>& m, const std::vector<std::pair<int, int>>& edges, double beta,
            int max_passes) {
  return gradate(EdgeFrames{[&x](int i, int j) { return Vec2(x[j] - x[i]); }, {}}, m, edges, beta, max_passes);
}

int gradate(const EdgeFrames& frames, std::vector<Metric2>& m, const std::vector<std::pair<int, int>>& edges, double beta, int max_passes) {
  int pass = 0;
  for (; pass < max_passes; ++pass) {
    bool changed = false;
    for (const auto& [i, j] : edges) {
      for (int dir = 0; dir < 2; ++dir) {
        const int a = dir == 0 ? i : j, b = dir == 0 ? j : i;
        const double l = m[a].length(frames.edge(a, b));
        const double eta = 1.0 / (1.0 + (beta - 1.0) * l);
        const Metric2 bound = frames.in_frame_of(b, a, m[a].scaled(eta * eta));
        // m[b] already at least the bound (their difference positive semi-definite): the
        // intersection is m[b] itself, and most edges are like that after the first pass.
        const double da = m[b].a() - bound.a(), db = m[b].b() - bound.b(), dc = m[b].c() - bound.c();
        if (da >= 0.0 && dc >= 0.0 && da * dc >= db * db) continue;
        const Metric2 next = intersect(m[b], bound);
        const double change = std::abs(next.a() - m[b].a()) + std::abs(next.b() - m[b].b()) + std::abs(next.c() - m[b].c());
        if (change > 1e-6 * (std::abs(m[b].a()) + std::abs(m[b].c()))) {
          m[b] = next;
          changed = true;
        }
      }
    }
    if (!changed) break;
  }
  return pass;
}

}  // namespace mfp::adapt
