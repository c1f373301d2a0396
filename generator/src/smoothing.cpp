// Point smoothing: C. K. Lee (2000), section "Point mesh smoothing", Eq. 19, Fig. 12;
// docs/algorithm.md, section 8. For an interior node p with r-neighbours q_i (r = 1.25), the ideal
// position seen from q_i is p_i = q_i + (p - q_i) / l(M_p, p, q_i) (reading: the point at
// metric length 1 from q_i towards p). The candidate is the centroid of the p_i; it is
// accepted only when the move crosses no boundary and alpha(r, p) grows.
// Reading: an accepted position must also keep the generator's invariants (metric distance
// >= 0.5 from the boundary and pair distance >= 0.5 from every node), and a move shorter
// than 1e-3 metric units is not made. Sweeps visit nodes in
// id order and move them at once (Gauss-Seidel), so the result is deterministic; the tests
// of a chunk of nodes run in parallel against the cloud as the chunk found it and are taken
// in order where nothing they read has changed since (phases.hpp, look_then_act), else made
// again: the sequential sweep's result on any thread count.
// A node's test reads only the boundary (fixed), the metric field, and the nodes that the
// node index returns for the query boxes around p and its candidate; when no node inside
// those boxes moved since the node was last tested (the index says so), the test would
// repeat its outcome, not to move, and is skipped: the same clouds, and the later sweeps
// test only the nodes near the ones that moved.
#include "mfp/generator/connectivity.hpp"
#include "phases.hpp"

namespace mfp::generator::detail {

namespace {

// One node's smoothing test against the cloud as it stands: the boxes of the index it read
// and, when the move is accepted, where to.
struct SmoothTest {
  bool made = false;  // made at the chunk's start (the node was alive and not skipped then)
  core::Box2 read;
  bool move = false;
  Vec2 target = Vec2::Zero();
  Metric2 mt;
};

void test_smoothing(const WorkCloud& cloud, int p, double r, double min_distance, SmoothTest& out) {
  thread_local std::vector<int> neighbours;
  thread_local std::vector<double> lengths;
  out.move = false;
  const Vec2 pp = cloud.pos(p);
  const Metric2 mp = cloud.metric(p);
  out.read = core::PointIndex::ellipse_box(pp, mp, r);
  neighbours.clear();
  cloud.for_each_in_ellipse(pp, mp, r, p, [&](int q) {
    if (cloud.visible(p, q)) neighbours.push_back(q);
  });
  if (neighbours.empty()) return;
  Vec2 target = Vec2::Zero();
  for (int q : neighbours) {
    const Vec2& pq = cloud.pos(q);
    target += pq + (pp - pq) / mp.distance(pp, pq);
  }
  target /= static_cast<double>(neighbours.size());
  // A node already at its ideal place stays (moves under 1e-3 metric units are skipped).
  if (mp.distance(pp, target) < 1e-3 || !cloud.can_reach(p, target)) return;
  const Metric2 mt = cloud.field().at(target);
  if (!cloud.clear_of_boundary(target, mt, 0.5)) return;
  out.read.extend(core::PointIndex::ellipse_box(target, mt, 2.0 * min_distance));  // clear_of_nodes' query
  out.read.extend(core::PointIndex::ellipse_box(target, mt, r));                   // local_quality's
  if (!cloud.clear_of_nodes(target, mt, min_distance, p)) return;
  // alpha(r, p) where p stands: its neighbours above are exactly the nodes that
  // local_quality would find (the same query, the same visibility test, in the same order).
  lengths.clear();
  for (int q : neighbours) lengths.push_back(mp.distance(pp, cloud.pos(q)));
  const double before = alpha_from_lengths(lengths);
  const double after = local_quality(cloud, target, mt, r, p).alpha;
  if (after > before) {
    out.move = true;
    out.target = target;
    out.mt = mt;
  }
}

}  // namespace

std::size_t smooth_points(WorkCloud& cloud, double r, int sweeps, double min_distance, std::uint64_t changed_after,
                          std::vector<int>* moved) {
  std::size_t moves = 0;
  const int n = static_cast<int>(cloud.size());
  const int first = static_cast<int>(cloud.boundary_count());
  const std::size_t count = static_cast<std::size_t>(std::max(0, n - first));
  // Per interior node: the index's version when it was last tested (none yet) and the
  // boxes that test read.
  constexpr std::uint64_t kNever = ~std::uint64_t{0};
  std::vector<std::uint64_t> tested(count, kNever);
  std::vector<core::Box2> read(count);
  std::vector<char> has_moved(moved != nullptr ? count : 0, 0);
  if (changed_after != kNever)
    for (int p = first; p < n; ++p) {
      const auto k = static_cast<std::size_t>(p - first);
      tested[k] = changed_after;
      read[k] = core::PointIndex::ellipse_box(cloud.pos(p), cloud.metric(p), r);
    }
  // A node is skipped when nothing it read has changed since its last test.
  auto skipped = [&](std::size_t k) { return tested[k] != kNever && !cloud.index_changed_since(read[k], tested[k]); };
  // Each chunk's tests against the cloud as the chunk found it (in parallel), then taken in
  // id order where nothing they read has changed since, else made again: the sweep's
  // Gauss-Seidel result on any thread count.
  std::vector<SmoothTest> look(kLookChunk);
  const bool parallel = cloud.field().thread_safe();
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    std::size_t sweep_moves = 0;
    std::uint64_t chunk_version = 0;
    look_then_act(
        count, parallel,
        [&](std::size_t k, std::size_t slot) {
          const int p = first + static_cast<int>(k);
          SmoothTest& t = look[slot];
          t.made = cloud.alive(p) && !skipped(k);
          // A test that throws here is made again in order, where the sequential sweep
          // would make it (its target depends on the neighbours' places).
          if (t.made) try {
              test_smoothing(cloud, p, r, min_distance, t);
            } catch (...) {
              t.made = false;
            }
        },
        [&](std::size_t k, std::size_t slot) {
          if (slot == 0) chunk_version = cloud.index_version();  // the looks saw this version
          const int p = first + static_cast<int>(k);
          SmoothTest& t = look[slot];
          // A node tested at the chunk's start is not skipped now either (what it read can
          // only have changed more since); the others are asked again.
          if (!t.made && (!cloud.alive(p) || skipped(k))) return;
          if (!t.made || cloud.index_changed_since(t.read, chunk_version)) test_smoothing(cloud, p, r, min_distance, t);
          tested[k] = cloud.index_version();
          read[k] = t.read;
          if (!t.move) return;
          cloud.move(p, t.target, t.mt);
          ++sweep_moves;
          if (moved != nullptr) has_moved[k] = 1;
        });
    moves += sweep_moves;
    if (sweep_moves == 0) break;
  }
  if (moved != nullptr) {
    moved->clear();
    for (std::size_t k = 0; k < has_moved.size(); ++k)
      if (has_moved[k]) moved->push_back(first + static_cast<int>(k));
  }
  return moves;
}

}  // namespace mfp::generator::detail
