// Control points and boundary segments (the first two stages of the paper's hierarchy,
// docs/algorithm.md, section 3): every curve end and polyline corner is a control point; every
// NURBS piece is cut into segments of metric length ~1, by integrating l(M, .) along it and
// placing nodes at equal fractions of the rounded total. Cracks are discretised once and
// seen from both sides: each side's nodes are moved 1e-4 metric units off the line towards
// its own side, so the crack becomes a thin loop that the rest of the generator treats like
// any other boundary.
#pragma once

#include "mfp/core/metric_field.hpp"
#include "mfp/core/point_cloud.hpp"
#include "mfp/core/segment_index.hpp"
#include "mfp/generator/geometry/geometry.hpp"

#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace mfp::generator {

// Cumulative metric length along a NURBS piece, and its inverse.
class MetricLengthTable {
 public:
  // samples_per_unit: quadrature sub-intervals per unit of metric length (at least 4 per span).
  MetricLengthTable(const NurbsCurve& curve, const core::MetricField& field, double samples_per_unit = 8.0);
  double total() const { return s_.back(); }
  // Parameter t at which the metric length from t_min reaches s (linear within a sub-interval).
  double parameter_at(double s) const;

 private:
  void append(const NurbsCurve& curve, const core::MetricField& field, double t0, double t1, double whole, int depth, int& budget);
  std::vector<double> t_;
  std::vector<double> s_;
};

// Metric length of the curve between parameters t0 < t1 (composite Gauss, n sub-intervals).
double metric_length(const NurbsCurve& curve, const core::MetricField& field, double t0, double t1, int n);

struct BoundaryNodes {
  core::PointCloud cloud;               // control nodes, then boundary nodes
  std::vector<std::vector<int>> loops;  // node ids in order, domain on the left (cracks spliced in)
  std::vector<core::BoundarySegment> segments;
  // Where each piece was cut: its curve, piece, and node parameters (ends included, increasing).
  struct PieceCut {
    int curve = -1;
    int piece = -1;
    std::vector<double> t;
  };
  std::vector<PieceCut> cuts;
};

// Node parameters fixed in advance for some pieces: (curve, piece) -> the interior node
// parameters, increasing (a model edge discretised on another patch, or a seam).
using FixedCuts = std::map<std::pair<int, int>, std::vector<double>>;

// Interior node parameters of a piece cut into max(min_segments, round(metric length))
// segments of equal metric length. A piece that would need more than max_segments
// segments is refused (InputError at generator.max_points) before any node is made.
std::vector<double> cut_by_metric_length(const NurbsCurve& curve, const core::MetricField& field, int min_segments,
                                         const core::SourceRef& where, const std::string& name,
                                         std::size_t max_segments = std::numeric_limits<std::size_t>::max());

// Discretises every loop and crack of the domain in the given metric field; no piece may
// need more than max_nodes nodes (generate() passes generator.max_points).
BoundaryNodes discretize_boundary(const Domain& domain, const core::MetricField& field, const FixedCuts* fixed = nullptr,
                                  std::size_t max_nodes = std::numeric_limits<std::size_t>::max());

}  // namespace mfp::generator
