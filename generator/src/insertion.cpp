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
#include "phases.hpp"

#include <array>

namespace mfp::generator::detail {

std::size_t insert_nodes(WorkCloud& cloud, double min_distance, double stop_fraction, int max_passes, std::size_t& passes) {
  std::vector<int> visit, created;
  for (int id = 0; id < static_cast<int>(cloud.size()); ++id)
    if (cloud.interior(id) && cloud.alive(id)) visit.push_back(id);
  std::size_t inserted = 0;
  passes = 0;
  // The four candidates of a node and whether each passed its tests when its chunk began.
  struct Candidate {
    Vec2 q;
    Metric2 m;
    bool passed = false;
  };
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
            // A candidate across the boundary is refused before the metric is asked there:
            // a metric need only be defined on the domain (h = sqrt(x) on x >= 0).
            if (!cloud.can_reach(p, c.q)) continue;
            c.m = cloud.field().at(c.q);
            c.passed = cloud.clear_of_nodes(c.q, c.m, min_distance) && cloud.clear_of_boundary(c.q, c.m, 0.5);
          }
        },
        [&](std::size_t, std::size_t slot) {
          for (const Candidate& c : look[slot])
            if (c.passed && cloud.clear_of_nodes(c.q, c.m, min_distance)) created.push_back(cloud.add(c.q, c.m));
        });
    inserted += created.size();
    const double existing = static_cast<double>(cloud.alive_interior() + cloud.boundary_count());
    if (created.empty() || static_cast<double>(created.size()) < stop_fraction * existing) break;
    visit.swap(created);
  }
  return inserted;
}

}  // namespace mfp::generator::detail
