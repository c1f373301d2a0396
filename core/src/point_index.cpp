#include "mfp/core/point_index.hpp"

#include "mfp/core/error.hpp"

#include <algorithm>
#include <limits>

namespace mfp::core {

PointIndex::PointIndex(const Box2& bounds, int bucket_size) : bucket_size_(bucket_size) {
  MFP_CHECK(!bounds.empty(), "PointIndex needs a non-empty box");
  Node root;
  // Make the root square so that cells stay square at every depth.
  const Vec2 center = 0.5 * (bounds.lo + bounds.hi);
  const double half = 0.5 * std::max(bounds.size().x(), bounds.size().y()) * (1.0 + 1e-9) + 1e-300;
  root.box = Box2::around(center, half, half);
  nodes_.push_back(std::move(root));
}

int PointIndex::quadrant(const Box2& box, const Vec2& p) {
  const Vec2 mid = 0.5 * (box.lo + box.hi);
  return (p.x() >= mid.x() ? 1 : 0) + (p.y() >= mid.y() ? 2 : 0);
}

int PointIndex::leaf_for(const Vec2& p) const {
  int index = 0;
  while (nodes_[index].first_child >= 0) index = nodes_[index].first_child + quadrant(nodes_[index].box, p);
  return index;
}

void PointIndex::mark_changed(const Vec2& p) {
  int index = 0;
  nodes_[0].changed = version_;
  while (nodes_[index].first_child >= 0) {
    index = nodes_[index].first_child + quadrant(nodes_[index].box, p);
    nodes_[index].changed = version_;
  }
}

bool PointIndex::changed_since(const Box2& box, std::uint64_t v) const {
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (node.changed <= v || !node.box.overlaps(box)) continue;
    if (node.first_child < 0) return true;
    for (int k = 0; k < 4; ++k) stack[top++] = node.first_child + k;
  }
  return false;
}

void PointIndex::split(int node_index) {
  const Box2 box = nodes_[node_index].box;
  const Vec2 mid = 0.5 * (box.lo + box.hi);
  const int first = static_cast<int>(nodes_.size());
  for (int k = 0; k < 4; ++k) {
    Node child;
    child.box.lo = Vec2((k & 1) ? mid.x() : box.lo.x(), (k & 2) ? mid.y() : box.lo.y());
    child.box.hi = Vec2((k & 1) ? box.hi.x() : mid.x(), (k & 2) ? box.hi.y() : mid.y());
    child.depth = nodes_[node_index].depth + 1;
    child.changed = version_;
    nodes_.push_back(std::move(child));
  }
  Node& node = nodes_[node_index];
  node.first_child = first;
  std::vector<Entry> entries = std::move(node.entries);
  node.entries.clear();
  node.entries.shrink_to_fit();
  for (const Entry& e : entries) nodes_[first + quadrant(box, e.p)].entries.push_back(e);
}

void PointIndex::insert(int id, const Vec2& p) {
  ++version_;
  int leaf = leaf_for(p);
  nodes_[leaf].entries.push_back({p, id});
  ++size_;
  while (static_cast<int>(nodes_[leaf].entries.size()) > bucket_size_ && nodes_[leaf].depth < kMaxDepth) {
    split(leaf);
    leaf = leaf_for(p);
  }
  mark_changed(p);
}

void PointIndex::remove(int id, const Vec2& p) {
  Node& leaf = nodes_[leaf_for(p)];
  for (std::size_t i = 0; i < leaf.entries.size(); ++i) {
    if (leaf.entries[i].id == id) {
      leaf.entries[i] = leaf.entries.back();
      leaf.entries.pop_back();
      --size_;
      ++version_;
      mark_changed(p);
      return;
    }
  }
  MFP_CHECK(false, "PointIndex::remove: id not stored at the given position");
}

double PointIndex::min_over_box(const Metric2& m, const Vec2& c, const Box2& box) {
  if (box.contains(c)) return 0.0;
  const double lx = box.lo.x() - c.x(), hx = box.hi.x() - c.x(), ly = box.lo.y() - c.y(), hy = box.hi.y() - c.y();
  const double a = m.a(), b = m.b(), cc = m.c();
  double best = std::numeric_limits<double>::infinity();
  // Side x = dx fixed: a dx^2 + 2 b dx dy + c dy^2 is least at dy = -b dx / c, clamped.
  for (const double dx : {lx, hx}) {
    const double dy = std::clamp(-b * dx / cc, ly, hy);
    best = std::min(best, a * dx * dx + 2.0 * b * dx * dy + cc * dy * dy);
  }
  for (const double dy : {ly, hy}) {
    const double dx = std::clamp(-b * dy / a, lx, hx);
    best = std::min(best, a * dx * dx + 2.0 * b * dx * dy + cc * dy * dy);
  }
  return best;
}

}  // namespace mfp::core
