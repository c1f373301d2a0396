// SegmentIndex: a static uniform grid over the boundary segments of a domain, answering
// the generator's boundary questions through exact predicates:
//  - does a segment [p, q] cross the boundary?
//  - what is the metric distance from a point to the nearest boundary segment?
//  - is a point strictly inside the domain (ray casting)?
// Queries visit only the grid cells along the query segment, or inside the query ellipse
// (row by row), not their bounding boxes: a long diagonal edge or a thin rotated ellipse
// (anisotropy 1e4) costs its length in cells, not its box's area. Every query is const and
// thread-safe.
#pragma once

#include "mfp/core/metric.hpp"
#include "mfp/core/types.hpp"

#include <cstdint>
#include <limits>
#include <vector>

namespace mfp::core {

struct BoundarySegment {
  int node0 = -1;  // node ids of the end points (for skipping incident segments)
  int node1 = -1;
  Vec2 p0;
  Vec2 p1;
};

class SegmentIndex {
 public:
  SegmentIndex() = default;
  explicit SegmentIndex(std::vector<BoundarySegment> segments);

  const std::vector<BoundarySegment>& segments() const { return segments_; }
  const Box2& bounds() const { return bounds_; }

  // True when [p, q] meets a boundary segment. A segment incident to node `p_node` (the
  // node at p, or -1) or `q_node` is ignored where it only touches that end point.
  bool crosses(const Vec2& p, const Vec2& q, int p_node = -1, int q_node = -1) const { return find_crossing(p, q, p_node, q_node) >= 0; }
  // The index of a segment that [p, q] meets (as in crosses()), or -1.
  int find_crossing(const Vec2& p, const Vec2& q, int p_node = -1, int q_node = -1) const;

  // Smallest metric distance (in m) from p to a boundary segment, or +infinity when none is
  // within `radius` (metric units).
  double metric_distance(const Vec2& p, const Metric2& m, double radius) const;

  // True when p is strictly inside the region bounded by the segments (even-odd rule);
  // points on a segment are not inside.
  bool contains(const Vec2& p) const;

  // Cells of the grid (about one segment per cell, at most about 64 per segment plus 4096).
  std::size_t cell_count() const { return static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_); }

 private:
  // Calls visit(segment) for the segments of the cells in columns [c0, c1] of row r; false
  // from visit stops and returns false.
  template <class Visit>
  bool visit_row(int r, int c0, int c1, Visit&& visit) const;
  // The cells that [p, q] passes through (with one cell of margin), row by row.
  template <class Visit>
  void visit_along(const Vec2& p, const Vec2& q, Visit&& visit) const;
  // The cells that the ellipse (d^T M d <= radius^2 around p) overlaps (one cell of margin).
  template <class Visit>
  void visit_ellipse(const Vec2& p, const Metric2& m, double radius, Visit&& visit) const;
  int column(double x) const;
  int row(double y) const;

  std::vector<BoundarySegment> segments_;
  Box2 bounds_;
  double cell_ = 1.0;
  int nx_ = 0;
  int ny_ = 0;
  std::vector<int> cell_start_;  // CSR: segments of cell k are items_[cell_start_[k] .. cell_start_[k+1])
  std::vector<int> items_;
  // The non-empty cells of each row, by column: row r's are occupied_[row_start_[r] ..
  // row_start_[r+1]). contains() walks these, not every cell left of the point.
  std::vector<int> row_start_;
  std::vector<int> occupied_;
  // Per cell, the Chebyshev distance (in cells, at most 255) to the nearest cell that holds
  // a segment: a query whose cells all lie closer to its first cell than that meets no
  // segment and returns at once (most queries of a cloud's interior nodes).
  std::vector<std::uint8_t> clearance_;
  // True when no segment lies in a cell within Chebyshev distance `reach` of p's cell (the
  // index holds segments).
  bool clear_within(const Vec2& p, int reach) const {
    return reach < clearance_[static_cast<std::size_t>(row(p.y())) * nx_ + column(p.x())];
  }
};

}  // namespace mfp::core
