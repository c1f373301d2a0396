// Medit meshes and solutions (.mesh, .sol; ASCII, "MeshVersionFormatted 1|2"), the metric
// format of MMG, BAMG and FreeFEM: a 2D triangulation with a metric at every vertex
// (SolAtVertices of type 3, the symmetric tensor m11 m12 m22, or of type 1, a size h).
// Errors are InputErrors naming the file, its line and `key`.
#pragma once

#include "mfp/core/metric.hpp"
#include "mfp/core/types.hpp"

#include <array>
#include <string>
#include <vector>

namespace mfp::core {

struct MeditMesh {
  std::vector<Vec2> vertices;
  std::vector<std::array<int, 3>> triangles;  // 0-based vertex indices
  std::vector<std::array<int, 2>> edges;      // 0-based (boundary edges, when given)
};

// The vertices (Dimension 2, or 3 with every z = 0), triangles and edges of a .mesh; other
// sections of a 2D mesh (Corners, Ridges, RequiredVertices, RequiredEdges, Quadrilaterals)
// are skipped.
MeditMesh read_medit_mesh(const std::string& path, const std::string& key);
// The metric at each of `vertices` vertices from a .sol.
std::vector<Metric2> read_medit_sol(const std::string& path, const std::string& key, std::size_t vertices);

// The text of a .mesh (version 2, Dimension 2; references 0, edges with reference 1) and of
// its .sol (SolAtVertices, one symmetric tensor per vertex), numbers in shortest round-trip form.
std::string medit_mesh_text(const std::vector<Vec2>& vertices, const std::vector<std::array<int, 3>>& triangles,
                            const std::vector<std::array<int, 2>>& edges = {});
std::string medit_sol_text(const std::vector<Metric2>& metrics);

}  // namespace mfp::core
