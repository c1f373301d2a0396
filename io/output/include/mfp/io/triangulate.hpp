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

// The covering radius of the cloud in metric units: the largest distance from a point of the
// domain to its nearest node. Measured per triangle in the mean of its three nodes' metrics:
// at the points where the largest gap to the triangle's vertices can be (its circumcentre,
// kept when it lies in the domain, and, for a circumcentre outside the triangle, the points
// of its edges on the perpendicular bisectors), the distance to the nearest node of the
// whole cloud. Every such value is a gap that exists, so the result is at most the true
// radius, and equal to it for an isotropic metric. NaN without triangles.
// docs/generator.md, "The numbers mfp reports".
double covering_radius(const core::PointCloud& cloud, const std::vector<core::BoundarySegment>& boundary,
                       const std::vector<std::array<int, 3>>& triangles);

}  // namespace mfp::io
