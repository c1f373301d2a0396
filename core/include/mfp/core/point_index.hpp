// PointIndex: a dynamic bucket quadtree over points of parametric space, for the box
// queries of the generator (nodes inside a metric ellipse, whose bounding box can be
// stretched and graded). Insertion, removal and queries cost O(depth + reported); the
// tree adapts to grading, unlike a uniform grid. Not thread-safe for concurrent writes.
#pragma once

#include "mfp/core/types.hpp"

#include <cstdint>
#include <vector>

namespace mfp::core {

class PointIndex {
 public:
  // bounds: a box that holds every point ever inserted (points outside are clamped into
  // the root cell, which stays correct but slower).
  explicit PointIndex(const Box2& bounds, int bucket_size = 12);

  void insert(int id, const Vec2& p);
  // Removes id, which must be stored at p (the position given at insertion).
  void remove(int id, const Vec2& p);
  std::size_t size() const { return size_; }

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
    if (nodes_.empty()) return true;
    int stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& node = nodes_[stack[--top]];
      if (!node.box.overlaps(box)) continue;
      if (node.first_child < 0) {
        for (const Entry& e : node.entries)
          if (box.contains(e.p) && !visit(e.id, e.p)) return false;
      } else {
        for (int k = 0; k < 4; ++k) stack[top++] = node.first_child + k;
      }
    }
    return true;
  }

 private:
  struct Entry {
    Vec2 p;
    int id;
  };
  struct Node {
    Box2 box;
    int first_child = -1;  // four children stored consecutively, or -1 for a leaf
    int depth = 0;
    std::vector<Entry> entries;
  };
  int leaf_for(const Vec2& p) const;
  void split(int node_index);
  static int quadrant(const Box2& box, const Vec2& p);

  std::vector<Node> nodes_;
  int bucket_size_;
  std::size_t size_ = 0;
  static constexpr int kMaxDepth = 40;
};

}  // namespace mfp::core
