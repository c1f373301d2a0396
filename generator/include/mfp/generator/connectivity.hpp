// r-connectivity and point quality (docs/algorithm.md, section 7, the paper's Eq. 15-18):
// E_r(p) = {q : l(M_p, p, q) <= r}; NC_r(p) = number of other nodes in E_r(p) that p sees
// (the segment pq crosses no boundary); alpha(r, p) = geometric mean over them of
// min(l, 1/l), l = l(M_p, p, q), and 0.01 when NC_r = 0; alpha_r = geometric mean of
// alpha(r, p) over the interior nodes.
#pragma once

#include "mfp/core/point_cloud.hpp"
#include "mfp/core/segment_index.hpp"

#include <limits>
#include <vector>

namespace mfp::generator {

struct NodeQuality {
  double r = 1.1;
  std::vector<double> alpha;  // per node (boundary nodes too; statistics use interior nodes)
  std::vector<int> nc;
  // Per node, the pair distance (l(M_p, p, q) + l(M_q, p, q)) / 2 to the nearest node q of
  // E_r(p) that p sees; +infinity when there is none.
  std::vector<double> nearest;
};

struct QualityStats {
  double r = 1.1;
  std::size_t interior = 0;
  double alpha_r = 0.0;                      // geometric mean of alpha(r, p) over interior nodes
  double nc_mean = 0.0;                      // mean NC_r over interior nodes
  double fraction_nc_2_6 = 0.0;              // interior nodes with 2 <= NC_r <= 6
  double fraction_alpha_06 = 0.0;            // interior nodes with alpha(r, p) >= 0.6
  std::vector<std::size_t> nc_histogram;     // count of interior nodes with NC_r = k
  std::vector<std::size_t> alpha_histogram;  // 10 bins of width 0.1 over [0, 1]
  // Separation, in metric units (NaN when the quality holds no nearest distances), over the
  // interior nodes (boundary nodes are placed by the curves: the two faces of a crack stand
  // 2e-4 apart): the closest pair with an interior node (the smallest `nearest`), and the
  // mean and the 1st percentile of `nearest`.
  double closest_pair = std::numeric_limits<double>::quiet_NaN();
  double nearest_mean = std::numeric_limits<double>::quiet_NaN();
  double nearest_p01 = std::numeric_limits<double>::quiet_NaN();
};

// Quality of every node of a finished cloud, against its boundary segments.
NodeQuality measure_quality(const core::PointCloud& cloud, const std::vector<core::BoundarySegment>& boundary, double r);
QualityStats summarize_quality(const core::PointCloud& cloud, const NodeQuality& quality);

// alpha(r, p) from the metric lengths of the neighbours (Eq. 17a).
double alpha_from_lengths(const std::vector<double>& lengths);

}  // namespace mfp::generator
