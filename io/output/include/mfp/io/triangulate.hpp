// A triangulation of a flat cloud for the files that want cells (VTU's triangles, Medit's
// .mesh): CGAL's constrained Delaunay triangulation of the nodes with the boundary segments
// as constraints, keeping the triangles inside the domain (odd nesting across constrained
// edges, so holes stay empty and a crack's two faces stay apart).
#pragma once

#include "mfp/core/point_cloud.hpp"
#include "mfp/core/segment_index.hpp"

#include <array>
#include <vector>

namespace mfp::io {

// Counter-clockwise triangles of node ids; empty for a surface model's cloud (patch set) or
// fewer than three nodes.
std::vector<std::array<int, 3>> triangulate_cloud(const core::PointCloud& cloud, const std::vector<core::BoundarySegment>& boundary);

}  // namespace mfp::io
