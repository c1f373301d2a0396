// Node insertion: C. K. Lee (2000), section "Node Insertion", Fig. 10, Eq. 12-13;
// docs/algorithm.md, section 6. For an interior node p with principal directions e1, e2 and
// spacings h1, h2, the candidates q1 = p - h2 e2, q2 = p + h1 e1, q3 = p + h2 e2,
// q4 = p - h1 e1 are accepted when q p crosses no boundary segment and q is farther than 0.5
// from every existing node. Accepted nodes join the search structure at once. Pass 1 visits
// every interior node, later passes the nodes created by the pass before; insertion stops
// when a pass adds fewer than stop_fraction of the existing nodes.
// Reading: the default stop_fraction is 0 (run until a pass adds nothing). The paper's 1%
// is relative to the whole cloud, so a local gap whose first pass adds fewer nodes than 1%
// of the cloud is never filled: on an adapted cloud of the peak benchmark (18248 points)
// it left two empty islands inside the fine cluster. Later passes visit only the nodes
// made by the pass before, so running on costs about as much as the nodes it inserts.
// Reading: the distance to existing nodes is the pair distance (see deletion.cpp), and a
// candidate must also keep metric distance 0.5 from the boundary, the rule of offsetting.
// Reading: the candidates of a chunk of nodes are tested in parallel against the cloud as
// the chunk found it, then accepted in order (phases.hpp, look_then_act): the same nodes as
// one thread visiting them in order.
// Gap filling (mfp's addition, generator.separation, docs/generator.md step 5b): for every
// interior node p, the neighbours within metric radius 2 sorted by angle in p's unit frame;
// the circumcentre of p and two consecutive ones (less than half a turn apart, radius
// between min_distance and 2) is a candidate with the tests above at min_distance.
#include "phases.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace mfp::generator::detail {

namespace {

// A candidate node and whether it passed its tests when its chunk began.
struct Candidate {
  Vec2 q;
  Metric2 m;
  bool passed = false;
};

// Insertion's tests of a candidate near node p (both phases below): reachable from p
// without crossing the boundary (asked before the metric, which need only be defined on the
// domain: h = sqrt(x) on x >= 0), farther than min_distance from every node and at metric
// distance >= 0.5 from the boundary.
void test_candidate(const WorkCloud& cloud, int p, Candidate& c, double min_distance) {
  c.passed = false;
  if (!cloud.can_reach(p, c.q)) return;
  c.m = cloud.field().at(c.q);
  c.passed = cloud.clear_of_nodes(c.q, c.m, min_distance) && cloud.clear_of_boundary(c.q, c.m, 0.5);
}

// The act side of both phases: the candidates that passed when the chunk began are added in
// order when they are still clear of the nodes (only their distance to the nodes can have
// changed: nodes are only added and the boundary does not change).
template <class Range>
void add_passed(WorkCloud& cloud, const Range& candidates, double min_distance, std::vector<int>& created) {
  for (const Candidate& c : candidates)
    if (c.passed && cloud.clear_of_nodes(c.q, c.m, min_distance)) created.push_back(cloud.add(c.q, c.m));
}

}  // namespace

std::size_t insert_nodes(WorkCloud& cloud, double min_distance, double stop_fraction, int max_passes, std::size_t& passes) {
  std::vector<int> visit, created;
  for (int id = 0; id < static_cast<int>(cloud.size()); ++id)
    if (cloud.interior(id) && cloud.alive(id)) visit.push_back(id);
  std::size_t inserted = 0;
  passes = 0;
  // The four candidates of each node of a chunk.
  std::vector<std::array<Candidate, 4>> look(kLookChunk);
  const bool parallel = cloud.field().thread_safe();
  while (!visit.empty() && static_cast<int>(passes) < max_passes) {
    ++passes;
    created.clear();
    // Insertion only adds nodes and the boundary does not change: a candidate that failed
    // when the chunk began fails in the sequential order too, and one that passed still
    // passes the boundary tests, so only its distance to the nodes is asked again.
    look_then_act(
        visit.size(), parallel,
        [&](std::size_t k, std::size_t slot) {
          const int p = visit[k];
          for (Candidate& c : look[slot]) c.passed = false;
          if (!cloud.alive(p)) return;
          const Vec2 pp = cloud.pos(p);
          const core::Principal pr = cloud.metric(p).principal();
          const Vec2 candidates[4] = {pp - pr.h2 * pr.e2, pp + pr.h1 * pr.e1, pp + pr.h2 * pr.e2, pp - pr.h1 * pr.e1};
          for (int j = 0; j < 4; ++j) {
            Candidate& c = look[slot][static_cast<std::size_t>(j)];
            c.q = candidates[j];
            test_candidate(cloud, p, c, min_distance);
          }
        },
        [&](std::size_t, std::size_t slot) { add_passed(cloud, look[slot], min_distance, created); });
    inserted += created.size();
    const double existing = static_cast<double>(cloud.alive_interior() + cloud.boundary_count());
    if (created.empty() || static_cast<double>(created.size()) < stop_fraction * existing) break;
    visit.swap(created);
  }
  return inserted;
}

namespace {
// A monotone stand-in for the angle of u in [0, 4) (quarter turns; the "diamond angle"): the
// same order as atan2 without its cost; half a turn is 2.
double pseudo_angle(const Vec2& u) {
  const double s = std::abs(u.x()) + std::abs(u.y());
  if (s == 0.0) return 0.0;
  const double t = u.y() / s;  // in [-1, 1]
  return u.x() >= 0.0 ? (u.y() >= 0.0 ? t : 4.0 + t) : 2.0 - t;
}
}  // namespace

std::size_t fill_gaps(WorkCloud& cloud, double min_distance, int max_passes, const std::vector<int>* first_visit) {
  std::vector<int> visit, created;
  if (first_visit != nullptr) {
    visit = *first_visit;
  } else {
    for (int id = 0; id < static_cast<int>(cloud.size()); ++id)
      if (cloud.interior(id) && cloud.alive(id)) visit.push_back(id);
  }
  constexpr int kMax = 24;
  std::vector<std::array<Candidate, kMax>> look(kLookChunk);
  const bool parallel = cloud.field().thread_safe();
  std::size_t inserted = 0;
  for (int pass = 0; pass < max_passes && !visit.empty(); ++pass) {
    created.clear();
    look_then_act(
        visit.size(), parallel,
        [&](std::size_t k, std::size_t slot) {
          for (Candidate& c : look[slot]) c.passed = false;
          const int p = visit[k];
          if (!cloud.alive(p)) return;
          const Vec2 pp = cloud.pos(p);
          const Metric2& mp = cloud.metric(p);
          const Eigen::Matrix2d root = mp.sqrt().matrix(), back = root.inverse();
          // The neighbours within metric radius 2 in p's unit frame, by angle.
          std::array<std::pair<double, Vec2>, 64> around;
          int n = 0;
          cloud.for_each_in_ellipse(pp, mp, 2.0, p, [&](int q) {
            if (n == 64 || !cloud.alive(q)) return;
            const Vec2 u = root * (cloud.pos(q) - pp);
            around[static_cast<std::size_t>(n++)] = {pseudo_angle(u), u};
          });
          if (n < 2) return;
          std::sort(around.begin(), around.begin() + n, [](const auto& a, const auto& b) { return a.first < b.first; });
          int made = 0;
          for (int i = 0; i < n && made < kMax; ++i) {
            const auto& [ta, a] = around[static_cast<std::size_t>(i)];
            const auto& [tb, b] = around[static_cast<std::size_t>((i + 1) % n)];
            double gap = tb - ta;
            if (gap <= 0.0) gap += 4.0;
            if (gap >= 2.0) continue;  // an open side (half a turn or more): the front's, not a gap
            // The circumcentre of p (the origin), a and b.
            const double cross = a.x() * b.y() - a.y() * b.x();
            if (!(cross > 0.0)) continue;
            const Vec2 o = core::circumcentre_offset(a, b);
            if (!(o.norm() > min_distance) || o.norm() > 2.0) continue;
            // Most such centres lie near another neighbour (a and b are consecutive but
            // not a Delaunay pair): refused here in p's frame before the field is asked.
            bool near = false;
            for (int j = 0; j < n && !near; ++j)
              near = (around[static_cast<std::size_t>(j)].second - o).squaredNorm() < 0.64 * min_distance * min_distance;
            if (near) continue;
            Candidate& c = look[slot][static_cast<std::size_t>(made++)];
            c.q = pp + back * o;
            test_candidate(cloud, p, c, min_distance);
          }
        },
        [&](std::size_t, std::size_t slot) { add_passed(cloud, look[slot], min_distance, created); });
    inserted += created.size();
    visit.swap(created);
  }
  return inserted;
}

}  // namespace mfp::generator::detail
