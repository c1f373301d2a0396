// r-connectivity and point quality: C. K. Lee (2000), section 4, Eq. 15-18;
// docs/algorithm.md, section 7.
#include "mfp/generator/connectivity.hpp"

#include "mfp/core/point_index.hpp"
#include "phases.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mfp::generator {

double alpha_from_lengths(const std::vector<double>& lengths) {
  if (lengths.empty()) return 0.01;
  double log_sum = 0.0;
  for (double l : lengths) log_sum += std::log(std::min(l, 1.0 / l));
  return std::exp(log_sum / static_cast<double>(lengths.size()));
}

namespace detail {

LocalQuality local_quality(const WorkCloud& cloud, const Vec2& p, const Metric2& m, double r, int self) {
  thread_local std::vector<double> lengths;
  lengths.clear();
  cloud.for_each_in_ellipse(p, m, r, self, [&](int q) {
    if (!cloud.segments().crosses(p, cloud.pos(q), -1, cloud.boundary_id(q))) lengths.push_back(m.distance(p, cloud.pos(q)));
  });
  return {alpha_from_lengths(lengths), static_cast<int>(lengths.size())};
}

}  // namespace detail

NodeQuality measure_quality(const core::PointCloud& cloud, const std::vector<core::BoundarySegment>& boundary, double r) {
  NodeQuality out;
  out.r = r;
  out.alpha.assign(cloud.size(), 0.01);
  out.nc.assign(cloud.size(), 0);
  out.nearest.assign(cloud.size(), std::numeric_limits<double>::infinity());
  if (cloud.size() == 0) return out;
  core::Box2 bounds;
  for (const auto& p : cloud.uv) bounds.extend(p);
  const core::PointIndex index(bounds.inflated(1e-9 * (1.0 + bounds.diagonal())), cloud.uv);
  const core::SegmentIndex segments(boundary);
  // Each node's measure reads the cloud only: in parallel, the same numbers on any thread count.
  const long n = static_cast<long>(cloud.size());
#pragma omp parallel for schedule(dynamic, 1024)
  for (long ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    thread_local std::vector<double> lengths;
    const core::Vec2& p = cloud.uv[i];
    const core::Metric2& m = cloud.metric[i];
    const int p_node = cloud.kind[i] == core::NodeKind::Interior ? -1 : static_cast<int>(i);
    lengths.clear();
    double nearest = std::numeric_limits<double>::infinity();
    index.query_ellipse(p, m, r, [&](int j, const core::Vec2& q) {
      if (j == static_cast<int>(i)) return;
      const double l = m.distance(p, q);
      if (l > r) return;
      const int q_node = cloud.kind[j] == core::NodeKind::Interior ? -1 : j;
      if (!segments.crosses(p, q, p_node, q_node)) {
        lengths.push_back(l);
        nearest = std::min(nearest, detail::pair_distance(p, m, q, cloud.metric[static_cast<std::size_t>(j)]));
      }
    });
    out.nearest[i] = nearest;
    out.alpha[i] = alpha_from_lengths(lengths);
    out.nc[i] = static_cast<int>(lengths.size());
  }
  return out;
}

QualityStats summarize_quality(const core::PointCloud& cloud, const NodeQuality& quality) {
  QualityStats s;
  s.r = quality.r;
  s.alpha_histogram.assign(10, 0);
  double log_alpha = 0.0, nc_sum = 0.0;
  std::size_t nc_ok = 0, alpha_ok = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (cloud.kind[i] != core::NodeKind::Interior) continue;
    ++s.interior;
    const double a = quality.alpha[i];
    const int nc = quality.nc[i];
    log_alpha += std::log(a);
    nc_sum += nc;
    if (nc >= 2 && nc <= 6) ++nc_ok;
    if (a >= 0.6) ++alpha_ok;
    if (static_cast<std::size_t>(nc) >= s.nc_histogram.size()) s.nc_histogram.resize(nc + 1, 0);
    ++s.nc_histogram[nc];
    ++s.alpha_histogram[std::min<std::size_t>(9, static_cast<std::size_t>(a * 10.0))];
  }
  if (quality.nearest.size() == cloud.size()) {
    std::vector<double> interior;
    double closest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const double d = quality.nearest[i];
      if (!std::isfinite(d) || cloud.kind[i] != core::NodeKind::Interior) continue;
      closest = std::min(closest, d);
      interior.push_back(d);
    }
    if (std::isfinite(closest)) s.closest_pair = closest;
    if (!interior.empty()) {
      double sum = 0.0;
      for (double d : interior) sum += d;
      s.nearest_mean = sum / static_cast<double>(interior.size());
      // The 1st percentile: the value at rank floor(0.01 (n - 1)) of the sorted distances.
      const auto k = static_cast<std::ptrdiff_t>(0.01 * static_cast<double>(interior.size() - 1));
      std::nth_element(interior.begin(), interior.begin() + k, interior.end());
      s.nearest_p01 = interior[static_cast<std::size_t>(k)];
    }
  }
  if (s.interior > 0) {
    const double n = static_cast<double>(s.interior);
    s.alpha_r = std::exp(log_alpha / n);
    s.nc_mean = nc_sum / n;
    s.fraction_nc_2_6 = static_cast<double>(nc_ok) / n;
    s.fraction_alpha_06 = static_cast<double>(alpha_ok) / n;
  }
  return s;
}

}  // namespace mfp::generator
