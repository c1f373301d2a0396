// PointIndex: a dynamic bucket quadtree over points of parametric space, for the box
// queries of the generator (nodes inside a metric ellipse, stretched and graded).
// Insertion, removal and queries cost O(depth + reported); the tree adapts to grading,
// unlike a uniform grid. The ellipse query prunes every cell the ellipse misses, so a thin
// rotated ellipse (anisotropy 1e4 at 45 degrees) visits the cells along it, not its
// bounding box. Not thread-safe for concurrent writes.
#pragma once

#include "mfp/core/metric.hpp"
#include "mfp/core/types.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace mfp::core {

class PointIndex {
 public:
  // bounds: a box that holds every point ever inserted (points outside are clamped into
  // the root cell, which stays correct but slower).
  explicit PointIndex(const Box2& bounds, int bucket_size = 12);
  // The index of points[i] with id i, for every i: the same index as inserting them one by
  // one in id order into PointIndex(bounds, bucket_size) (the same cells, each leaf's ids in
  // increasing order, the same versions and change stamps, so every query and changed_since
  // answers alike), built top-down with its subtrees in parallel (OpenMP): a cell splits
  // when it holds more than bucket_size points, whatever their order of arrival.
  PointIndex(const Box2& bounds, const std::vector<Vec2>& points, int bucket_size = 12);

  void insert(int id, const Vec2& p);
  // Removes id, which must be stored at p (the position given at insertion).
  void remove(int id, const Vec2& p);
  std::size_t size() const { return size_; }

  // The count of changes so far: every insert and remove is one.
  std::uint64_t version() const { return version_; }
  // Whether some leaf that overlaps `box` has changed (an entry added or removed, or the
  // leaf split) after version v. When it has not, every query whose box lies within `box`
  // visits the same points in the same order as it did at version v.
  bool changed_since(const Box2& box, std::uint64_t v) const;

  // Calls visit(id, position) for every stored point inside the closed box.
  template <class Visit>
  void query_box(const Box2& box, Visit&& visit) const {
    query_box_until(box, [&](int id, const Vec2& p) {
      visit(id, p);
      return true;
    });
  }

  // As query_box, but stops as soon as visit returns false; returns false when it stopped.
  template <class Visit>
  bool query_box_until(const Box2& box, Visit&& visit) const {
    return traverse(
        box, [](const Box2&) { return true; }, [&](const Vec2& p) { return box.contains(p); }, visit);
  }

  // Calls visit(id, position) for every stored point q with (q - c)^T M (q - c) <= r^2, in
  // the same order as query_box over the ellipse's bounding box would, and stops as soon as
  // visit returns false (returns false then).
  // The bounding box of the ellipse (q - c)^T M (q - c) <= r^2: the box an ellipse query
  // traverses (changed_since over it tells whether that query's answer can have changed).
  static Box2 ellipse_box(const Vec2& c, const Metric2& m, double r) {
    const Vec2 half = m.ellipse_half_widths(r);
    return Box2::around(c, half.x(), half.y());
  }

  template <class Visit>
  bool query_ellipse_until(const Vec2& c, const Metric2& m, double r, Visit&& visit) const {
    const double r2 = r * r;
    const Vec2 half = m.ellipse_half_widths(r);
    // The exact cell test pays where the ellipse fills little of its bounding box (stretched
    // and rotated: box / ellipse area = 4 hx hy sqrt(det M) / (pi r^2) > 2); elsewhere the
    // box test is as selective and cheaper.
    const bool thin = 4.0 * half.x() * half.y() * std::sqrt(m.det()) > 2.0 * std::numbers::pi * r2;
    return traverse(
        ellipse_box(c, m, r),
        // The slack keeps a point on the ellipse itself despite rounding in the cell's bound.
        [&](const Box2& cell) { return !thin || min_over_box(m, c, cell) <= r2 * (1.0 + 1e-9); },
        [&](const Vec2& p) { return m.length_squared(p - c) <= r2; }, visit);
  }
  template <class Visit>
  void query_ellipse(const Vec2& c, const Metric2& m, double r, Visit&& visit) const {
    query_ellipse_until(c, m, r, [&](int id, const Vec2& p) {
      visit(id, p);
      return true;
    });
  }

  // min over q in the box of (q - c)^T M (q - c), M positive definite: 0 with c inside the
  // box, else the smallest of the minima along its four sides (one clamped parabola each).
  static double min_over_box(const Metric2& m, const Vec2& c, const Box2& box);

 private:
  // Depth-first over the cells that overlap `box` and pass keep_cell, visiting the points of
  // their leaves that pass keep_point; stops when visit returns false (and returns false).
  template <class KeepCell, class KeepPoint, class Visit>
  bool traverse(const Box2& box, KeepCell&& keep_cell, KeepPoint&& keep_point, Visit&& visit) const {
    if (nodes_.empty()) return true;
    int stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& node = nodes_[stack[--top]];
      if (!node.box.overlaps(box) || !keep_cell(node.box)) continue;
      if (node.first_child < 0) {
        for (const Entry& e : node.entries)
          if (keep_point(e.p) && !visit(e.id, e.p)) return false;
      } else {
        for (int k = 0; k < 4; ++k) stack[top++] = node.first_child + k;
      }
    }
    return true;
  }

  struct Entry {
    Vec2 p;
    int id;
  };
  struct Node {
    Box2 box;
    int first_child = -1;  // four children stored consecutively, or -1 for a leaf
    int depth = 0;
    std::uint64_t changed = 0;  // the last version that changed this node's subtree
    std::vector<Entry> entries;
  };
  void split(int node_index);
  // Fills nodes[index] (its box and depth set) and its subtree with the points ids[begin,
  // end) (increasing), the cell created at version `created`; below depth `stop` the
  // subtrees are left as leaves listed in `pending` (node index, begin, end, created).
  struct Pending {
    int node;
    std::size_t begin, end;
    std::uint64_t created;
  };
  void build(std::vector<Node>& nodes, int index, const std::vector<Vec2>& points, std::vector<int>& ids, std::vector<int>& scratch,
             std::size_t begin, std::size_t end, std::uint64_t created, int stop, std::vector<Pending>* pending) const;
  static int quadrant(const Box2& box, const Vec2& p);

  std::vector<Node> nodes_;
  int bucket_size_;
  std::size_t size_ = 0;
  std::uint64_t version_ = 0;
  static constexpr int kMaxDepth = 40;
};

}  // namespace mfp::core
