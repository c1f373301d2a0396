#include "mfp/core/point_index.hpp"

#include "mfp/core/error.hpp"

#include <algorithm>
#include <bit>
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

PointIndex::PointIndex(const Box2& bounds, const std::vector<Vec2>& points, int bucket_size) : PointIndex(bounds, bucket_size) {
  const std::size_t n = points.size();
  if (n == 0) return;
  std::vector<int> ids(n), scratch(n);
  for (std::size_t i = 0; i < n; ++i) ids[i] = static_cast<int>(i);
  // The cells down to depth 3 (at most 64 subtrees) in order, then their subtrees in
  // parallel, each into its own nodes, appended in the subtrees' order (not the threads').
  constexpr int kSplitDepth = 3;
  std::vector<Pending> pending;
  build(nodes_, 0, points, ids, scratch, 0, n, 0, kSplitDepth, &pending);
  std::vector<std::vector<Node>> parts(pending.size());
  const long count = static_cast<long>(pending.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (long k = 0; k < count; ++k) {
    const Pending& job = pending[static_cast<std::size_t>(k)];
    std::vector<Node>& part = parts[static_cast<std::size_t>(k)];
    part.push_back(Node{nodes_[job.node].box, -1, nodes_[job.node].depth, 0, {}});
    // ids and scratch are shared, but each job touches only its own range [begin, end).
    build(part, 0, points, ids, scratch, job.begin, job.end, job.created, kMaxDepth + 1, nullptr);
  }
  std::size_t total = nodes_.size();
  for (const auto& part : parts) total += part.size() - 1;
  nodes_.reserve(total);
  for (std::size_t k = 0; k < pending.size(); ++k) {
    std::vector<Node>& part = parts[k];
    // part[0] takes the pending slot; part[j > 0] goes to base + j - 1.
    const int base = static_cast<int>(nodes_.size());
    for (Node& node : part)
      if (node.first_child >= 0) node.first_child += base - 1;
    nodes_[pending[k].node] = std::move(part[0]);
    for (std::size_t j = 1; j < part.size(); ++j) nodes_.push_back(std::move(part[j]));
  }
  size_ = n;
  version_ = n;
}

void PointIndex::build(std::vector<Node>& nodes, int index, const std::vector<Vec2>& points, std::vector<int>& ids,
                       std::vector<int>& scratch, std::size_t begin, std::size_t end, std::uint64_t created, int stop,
                       std::vector<Pending>* pending) const {
  // Inserted in id order, the cell's stamp is the version of its last point's insertion
  // (its id + 1), or of its creation when later.
  const std::size_t count = end - begin;
  nodes[index].changed = count > 0 ? std::max<std::uint64_t>(created, static_cast<std::uint64_t>(ids[end - 1]) + 1) : created;
  const int depth = nodes[index].depth;
  if (static_cast<int>(count) <= bucket_size_ || depth >= kMaxDepth) {
    // The capacity that insertions one by one would have left (growth by doubling), so that
    // later insertions into the leaf cost what they would there.
    nodes[index].entries.reserve(std::bit_ceil(count));
    for (std::size_t k = begin; k < end; ++k) nodes[index].entries.push_back({points[static_cast<std::size_t>(ids[k])], ids[k]});
    return;
  }
  if (depth >= stop) {
    pending->push_back({index, begin, end, created});
    return;
  }
  // The cell split when its (bucket_size + 1)-th point arrived: its children date from then.
  const std::uint64_t split_version = static_cast<std::uint64_t>(ids[begin + static_cast<std::size_t>(bucket_size_)]) + 1;
  const Box2 box = nodes[index].box;
  const Vec2 mid = 0.5 * (box.lo + box.hi);
  // A stable partition of the ids by quadrant (each child's ids stay increasing).
  std::size_t start[5] = {0, 0, 0, 0, 0};
  for (std::size_t k = begin; k < end; ++k) ++start[quadrant(box, points[static_cast<std::size_t>(ids[k])]) + 1];
  for (int q = 0; q < 4; ++q) start[q + 1] += start[q];
  std::size_t fill[4] = {start[0], start[1], start[2], start[3]};
  for (std::size_t k = begin; k < end; ++k) scratch[begin + fill[quadrant(box, points[static_cast<std::size_t>(ids[k])])]++] = ids[k];
  std::copy(scratch.begin() + static_cast<std::ptrdiff_t>(begin), scratch.begin() + static_cast<std::ptrdiff_t>(end),
            ids.begin() + static_cast<std::ptrdiff_t>(begin));
  const int first = static_cast<int>(nodes.size());
  for (int k = 0; k < 4; ++k) {
    Node child;
    child.box.lo = Vec2((k & 1) ? mid.x() : box.lo.x(), (k & 2) ? mid.y() : box.lo.y());
    child.box.hi = Vec2((k & 1) ? box.hi.x() : mid.x(), (k & 2) ? box.hi.y() : mid.y());
    child.depth = depth + 1;
    nodes.push_back(std::move(child));
  }
  nodes[index].first_child = first;
  for (int k = 0; k < 4; ++k)
    build(nodes, first + k, points, ids, scratch, begin + start[k], begin + start[k + 1], split_version, stop, pending);
}

int PointIndex::quadrant(const Box2& box, const Vec2& p) {
  const Vec2 mid = 0.5 * (box.lo + box.hi);
  return (p.x() >= mid.x() ? 1 : 0) + (p.y() >= mid.y() ? 2 : 0);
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
  // One descent, stamping the path with the new version (a split's children carry it from
  // their creation, so the path to the leaf that finally takes p is stamped as well).
  int index = 0;
  nodes_[0].changed = version_;
  while (nodes_[index].first_child >= 0) {
    index = nodes_[index].first_child + quadrant(nodes_[index].box, p);
    nodes_[index].changed = version_;
  }
  nodes_[index].entries.push_back({p, id});
  ++size_;
  while (static_cast<int>(nodes_[index].entries.size()) > bucket_size_ && nodes_[index].depth < kMaxDepth) {
    split(index);
    index = nodes_[index].first_child + quadrant(nodes_[index].box, p);
  }
}

void PointIndex::remove(int id, const Vec2& p) {
  // The path to p's leaf, kept for the stamp (depth <= kMaxDepth).
  int path[kMaxDepth + 1];
  int depth = 0;
  int index = 0;
  path[depth++] = 0;
  while (nodes_[index].first_child >= 0) {
    index = nodes_[index].first_child + quadrant(nodes_[index].box, p);
    path[depth++] = index;
  }
  std::vector<Entry>& entries = nodes_[index].entries;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (entries[i].id == id) {
      entries[i] = entries.back();
      entries.pop_back();
      --size_;
      ++version_;
      for (int k = 0; k < depth; ++k) nodes_[path[k]].changed = version_;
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
