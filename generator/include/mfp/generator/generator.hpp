// The metric finite point generator of C. K. Lee (IJNME 48, 2000): Generate() runs the
// paper's hierarchy on a validated Domain in a metric field:
//   boundary.cpp      control points and boundary segments (section 3)
//   offsetting.cpp    metric boundary offsetting (section 4, Table 1)
//   deletion.cpp      node deletion (section 5)
//   insertion.cpp     node insertion (section 6)
//   smoothing.cpp     point smoothing (section 8)
//   connectivity.cpp  r-connectivity, alpha(r, p), alpha_r and NC_r (section 7)
// and, with refinements K > 1, the paper's sequence of background meshes.
#pragma once

#include "mfp/core/metric_field.hpp"
#include "mfp/core/point_cloud.hpp"
#include "mfp/core/timer.hpp"
#include "mfp/generator/connectivity.hpp"
#include "mfp/generator/geometry/geometry.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace mfp::generator {

struct GeneratorOptions {
  // Passes of the paper's refinement sequence; 1 evaluates the metric spec directly.
  int refinements = 1;  // >= 1
  // Sweeps of point smoothing (Eq. 19).
  int smoothing_sweeps = 4;  // >= 0
  // Refuse a case whose estimated point count (integral of sqrt(det M)) exceeds this.
  std::size_t max_points = 5'000'000;  // >= 1
  // Connectivity factor r for quality measurement and for smoothing.
  double measure_r = 1.1;     // > 0
  double smoothing_r = 1.25;  // > 0
  // Node insertion stops when a pass adds fewer than this fraction of the existing nodes
  // (the paper: 0.01); 0 runs it until a pass adds no node (see insertion.cpp).
  double insertion_stop_fraction = 0.0;  // in [0, 1)
  int max_insertion_passes = 1000;       // >= 1
  // An offset line stops after this many consecutive points that fall within 0.5 of an
  // existing node (the line has entered a filled region); 0 walks every line to the
  // boundary, as the paper does.
  int offset_stop_after = 3;  // >= 0
  // Node deletion removes interior nodes closer than this to another node (paper: 0.5).
  double deletion_distance = 0.5;  // in (0, 1)
  // Node insertion accepts a candidate only farther than this from every node (paper: 0.5;
  // see insertion.cpp for why the default is larger).
  double insertion_distance = 0.75;  // in [deletion_distance, 1)
  // The smallest pair distance of the finished cloud's interior nodes (mfp's addition to the
  // paper, docs/generator.md "Separation"): after insertion the nodes closer than this are
  // deleted and the gaps filled at the centres of empty circles, smoothing keeps it, and the
  // gaps smoothing opens are filled again. 0 (the default) runs the paper's pipeline alone;
  // 0.85 is the value measured in the docs.
  double separation = 0.0;  // 0 or in [insertion_distance, 1)

  // Empty when valid; otherwise names the field, its value and the violated constraint.
  std::string validate() const;
};

struct GeneratorPass {
  std::size_t control = 0, boundary = 0, interior = 0;
  std::size_t offset_created = 0, deleted = 0, inserted = 0, insertion_passes = 0;
  std::size_t smoothing_moves = 0;
  // Separation: interior nodes deleted for being closer than `separation`, and nodes placed
  // at the centres of gaps (before smoothing and after it).
  std::size_t separated = 0, gap_filled = 0;
  QualityStats quality;  // measured with measure_r in this pass's metric field
  core::PhaseTimes times;
};

struct GeneratorSummary {
  std::vector<GeneratorPass> passes;
  double ideal_count = 0.0;  // integral of sqrt(det M) over the domain, for the final metric
  double seconds = 0.0;
  const GeneratorPass& final_pass() const { return passes.back(); }
  // One line: "generate: 10234 points (204 boundary, 10030 interior) in 0.12 s, alpha_1.1 0.87, ..."
  std::string brief_report() const;
};

struct GeneratedCloud {
  core::PointCloud cloud;
  NodeQuality quality;                          // per node, measured with measure_r
  std::vector<core::BoundarySegment> boundary;  // the discretised boundary (node ids into cloud)
  GeneratorSummary summary;
};

// Integral of sqrt(det M) over the domain (adaptive quadrature on a quadtree of cells, at
// most about 400000 evaluations of the metric; `evaluations`, when given, receives the count).
double estimate_ideal_count(const Domain& domain, const core::MetricField& field, long* evaluations = nullptr);

// The point budget, checked before any node is made: throws core::InputError at
// generator.max_points when `ideal` (the integral of sqrt(det M) over `over`: "the domain",
// "the patches") exceeds max_points.
void check_point_budget(double ideal, std::size_t max_points, const char* over);

// Runs the generator. Throws core::InputError when the metric asks for more than
// options.max_points points or is invalid somewhere it is evaluated.
GeneratedCloud generate(const Domain& domain, const core::MetricField& spec, const GeneratorOptions& options);

}  // namespace mfp::generator
