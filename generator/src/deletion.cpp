// Node deletion: C. K. Lee (2000), section "Node Deletion", Fig. 9; docs/algorithm.md, section 5.
// One pass over all nodes p in id order (boundary nodes first): every alive interior node q
// closer than 0.5 to p is deleted when p and q see each other (pq crosses no boundary
// segment; for a boundary p it may touch the boundary at p only).
// Reading: "closer than 0.5" uses the pair distance (mean of l(M_p) and l(M_q)), the same
// measure as every other proximity test of the generator, so the result does not depend on
// which of the two nodes is asked.
// Reading: the close nodes of a chunk of nodes are found in parallel, then deleted in order
// (phases.hpp, look_then_act): the same deletions as one thread in id order.
#include "phases.hpp"

#include <algorithm>

namespace mfp::generator::detail {

std::size_t delete_close_nodes(WorkCloud& cloud, double min_distance) {
  std::size_t deleted = 0;
  // Deletion only removes nodes and moves none: the close nodes of p found when its chunk
  // began hold those of the sequential order, and the alive test drops the ones removed
  // since; visibility does not change. The look reads no metric field, so it runs in
  // parallel whatever the field.
  std::vector<std::vector<int>> close(kLookChunk);
  look_then_act(
      cloud.size(), true,
      [&](std::size_t k, std::size_t slot) {
        const int p = static_cast<int>(k);
        std::vector<int>& mine = close[slot];
        mine.clear();
        if (!cloud.alive(p)) return;
        const Vec2& pp = cloud.pos(p);
        const Metric2& mp = cloud.metric(p);
        // A pair distance below min_distance needs l(M_p) < 2 min_distance.
        cloud.for_each_in_ellipse(pp, mp, 2.0 * min_distance, p, [&](int q) {
          if (cloud.interior(q) && pair_distance(pp, mp, cloud.pos(q), cloud.metric(q)) < min_distance && cloud.visible(p, q))
            mine.push_back(q);
        });
        std::sort(mine.begin(), mine.end());
      },
      [&](std::size_t k, std::size_t slot) {
        if (!cloud.alive(static_cast<int>(k))) return;
        for (int q : close[slot])
          if (cloud.alive(q)) {
            cloud.remove(q);
            ++deleted;
          }
      });
  return deleted;
}

}  // namespace mfp::generator::detail
