// The generator's phases, one file each (see generator.hpp for the map to the paper).
#pragma once

#include "mfp/core/parallel.hpp"
#include "mfp/generator/generator.hpp"
#include "work_cloud.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace mfp::generator::detail {

// The parallel pattern of the phases that add or remove nodes: the items [0, n) in chunks
// of a fixed size; for each chunk, look(k) for every item (in parallel when `parallel`; it
// may only read the cloud), then act(k) in order (it may change the cloud). A phase keeps
// the result of its sequential version exactly when look's answers stay valid for act,
// which re-checks what nodes changed since the chunk began could have changed (see
// insertion.cpp and deletion.cpp). look's second argument is the item's place in its
// chunk (below kLookChunk), for scratch space. The chunk size does not depend on the thread count, so
// neither does the result.
inline constexpr std::size_t kLookChunk = 8192;
template <class Look, class Act>
void look_then_act(std::size_t n, bool parallel, Look&& look, Act&& act) {
  constexpr std::size_t kChunk = kLookChunk;
  for (std::size_t begin = 0; begin < n; begin += kChunk) {
    const std::size_t end = std::min(n, begin + kChunk);
    // A look's exceptions come from the metric field at points that depend on its own node
    // only, so the first item's (in order) is the one the sequential order would throw.
    core::parallel_for(begin, end, parallel, [&](std::size_t k) { look(k, k - begin); });
    for (std::size_t k = begin; k < end; ++k) act(k, k - begin);
  }
}

// Metric boundary offsetting (offsetting.cpp). Returns the number of nodes created.
std::size_t offset_boundary(WorkCloud& cloud, const std::vector<std::vector<int>>& loops, int stop_after, double min_distance);
// Offset angles (radians, from the segment towards the next node, counter-clockwise in the
// metric) for a boundary node of interior metric angle theta (Table 1).
std::vector<double> offset_angles(double theta);

// Node deletion (deletion.cpp). Returns the number of nodes deleted.
std::size_t delete_close_nodes(WorkCloud& cloud, double min_distance);

// Node insertion (insertion.cpp). Returns the number of nodes inserted; `passes` receives
// the number of passes run.
std::size_t insert_nodes(WorkCloud& cloud, double min_distance, double stop_fraction, int max_passes, std::size_t& passes);

// Gap filling (insertion.cpp): nodes at the centres of the empty circles through a node and
// two angularly consecutive neighbours, where farther than min_distance from every node.
// Returns the number of nodes inserted.
// `visit`, when given, lists the nodes of the first pass (else every interior node).
std::size_t fill_gaps(WorkCloud& cloud, double min_distance, int max_passes, const std::vector<int>* visit = nullptr);

// Point smoothing (smoothing.cpp). Returns the number of accepted moves.
// With `changed_after` (an index version), the nodes that existed then are tested only once
// their r-neighbourhood has changed since (the first sweep tests the nodes near the ones
// added or moved after that version).
// `moved`, when given, receives the ids of the nodes that moved (each once, in id order).
std::size_t smooth_points(WorkCloud& cloud, double r, int sweeps, double min_distance, std::uint64_t changed_after = ~std::uint64_t{0},
                          std::vector<int>* moved = nullptr);

// alpha(r, p) and NC_r(p) of a (possibly hypothetical) node at p with metric m, among the
// alive nodes of the work cloud that it sees (connectivity.cpp).
struct LocalQuality {
  double alpha = 0.01;
  int nc = 0;
};
LocalQuality local_quality(const WorkCloud& cloud, const Vec2& p, const Metric2& m, double r, int self);

// Offsetting, deletion, insertion, smoothing and quality on discretised boundary nodes
// (generator.cpp): the part of a pass after the boundary, shared by flat domains and
// surface patches.
struct PassResult {
  core::PointCloud cloud;
  std::vector<core::BoundarySegment> boundary;
  NodeQuality quality;
  GeneratorPass pass;
};
PassResult fill_domain(BoundaryNodes boundary, const core::Box2& domain_bounds, double domain_size, const core::MetricField& field,
                       const GeneratorOptions& options);

}  // namespace mfp::generator::detail
