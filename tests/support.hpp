// Shared helpers for the tests: cloud properties that every generated cloud must have.
#pragma once

#include "mfp/core/metric_field.hpp"
#include "mfp/core/point_cloud.hpp"
#include "mfp/core/point_index.hpp"
#include "mfp/core/segment_index.hpp"
#include "mfp/generator/boundary.hpp"
#include "mfp/generator/generator.hpp"
#include "temp_dir.hpp"

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace mfp::test {

inline std::string source_path(const std::string& rel) { return std::string(MFP_SOURCE_DIR) + "/" + rel; }

// Interior nodes outside the exact domain.
inline std::size_t count_outside(const core::PointCloud& c, const generator::Domain& d) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c.kind[i] == core::NodeKind::Interior && !d.contains(c.uv[i])) ++n;
  return n;
}

// Pairs (p, q), q interior, that see each other and are closer than `limit` in the pair
// distance 0.5 (l(M_p, p, q) + l(M_q, p, q)).
inline std::size_t count_close_pairs(const core::PointCloud& c, const std::vector<core::BoundarySegment>& boundary, double limit) {
  core::Box2 b;
  for (const auto& p : c.uv) b.extend(p);
  core::PointIndex index(b.inflated(1e-9 + 1e-9 * b.diagonal()));
  for (std::size_t i = 0; i < c.size(); ++i) index.insert(static_cast<int>(i), c.uv[i]);
  const core::SegmentIndex segs(boundary);
  std::size_t n = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const auto& p = c.uv[i];
    const auto& m = c.metric[i];
    const core::Vec2 half = m.ellipse_half_widths(2.0 * limit);
    index.query_box(core::Box2::around(p, half.x(), half.y()), [&](int j, const core::Vec2& q) {
      if (j <= static_cast<int>(i)) return;
      if (c.kind[i] != core::NodeKind::Interior && c.kind[j] != core::NodeKind::Interior) return;
      const double d = 0.5 * (m.distance(p, q) + c.metric[j].distance(p, q));
      if (d >= limit) return;
      const int pi = c.kind[i] == core::NodeKind::Interior ? -1 : static_cast<int>(i);
      const int qj = c.kind[j] == core::NodeKind::Interior ? -1 : j;
      if (!segs.crosses(p, q, pi, qj)) ++n;
    });
  }
  return n;
}

// Largest relative deviation of the segment metric lengths of a curve from their mean, over
// all curves between control points (every NURBS piece; a polyline is a chain of such
// curves), lengths integrated along the curve in the given field.
inline double worst_segment_deviation(const generator::Domain& domain, const core::MetricField& field) {
  const generator::BoundaryNodes b = generator::discretize_boundary(domain, field);
  std::map<std::size_t, std::vector<double>> per_curve;
  for (std::size_t ci = 0; ci < b.cuts.size(); ++ci) {
    const auto& cut = b.cuts[ci];
    const auto& curve = domain.geometry().curves[cut.curve].pieces[cut.piece];
    for (std::size_t k = 0; k + 1 < cut.t.size(); ++k)
      per_curve[ci].push_back(generator::metric_length(curve, field, cut.t[k], cut.t[k + 1], 64));
  }
  double worst = 0.0;
  for (const auto& [curve, lengths] : per_curve) {
    double mean = 0.0;
    for (double l : lengths) mean += l;
    mean /= static_cast<double>(lengths.size());
    for (double l : lengths) worst = std::max(worst, std::abs(l - mean) / mean);
  }
  return worst;
}

// Observed order in h of a refinement study: the least-squares slope of log(max error)
// against log(h), h = N^(-1/2), over (node count, max error) pairs.
inline double order_in_h(const std::vector<std::pair<std::size_t, double>>& nodes_and_errors) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(nodes_and_errors.size());
  for (const auto& [nodes, error] : nodes_and_errors) {
    const double x = -0.5 * std::log(static_cast<double>(nodes)), y = std::log(error);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace mfp::test
