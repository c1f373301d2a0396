// PointCloud: the contract between the generator and the solver. A structure of arrays,
// numbered as in the paper: control points first, then boundary nodes, then interior nodes.
#pragma once

#include "mfp/core/metric.hpp"
#include "mfp/core/types.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace mfp::core {

enum class NodeKind : std::uint8_t { Control = 0, Boundary = 1, Interior = 2 };

const char* to_string(NodeKind kind);

struct PointCloud {
  std::vector<Vec2> uv;   // parametric coordinates (pu, pv)
  std::vector<Vec3> xyz;  // position on the support surface (x, y, z)
  std::vector<NodeKind> kind;
  std::vector<int> curve;       // boundary curve index (into curve_names), -1 for interior
  std::vector<int> curve_prev;  // at a joint of two curves, the curve before the node (else == curve)
  std::vector<Vec2> normal;     // outward unit normal in parametric space, zero for interior
  std::vector<Metric2> metric;  // metric at the node, in parametric space
  std::vector<std::string> curve_names;
  // On surface models: the patch of each node (index into patch_names); empty for a flat domain.
  std::vector<int> patch;
  std::vector<std::string> patch_names;
  // The discretised boundary: segments between node ids, domain on the left.
  std::vector<std::array<int, 2>> segments;
  // On surface models (empty for a flat domain), per node: the unit normal of the support
  // surface (r_u x r_v normalised; at a pole its limit) and the 3D metric whose restriction to
  // the tangent plane is the node's surface metric (the solver works in tangent planes);
  // per curve: 1 when the curve is a model edge inside the surface (shared by two patches,
  // or a seam a patch uses twice), which is no boundary of the surface.
  std::vector<Vec3> surface_normal;
  // On surface models, per node on a model edge where two patches meet at an angle (a fold):
  // the unit normal there of the other patch, and that patch (the first other one where more
  // than two meet); zero and -1 elsewhere. May be empty (no folds known).
  std::vector<Vec3> fold_normal;
  std::vector<int> fold_patch;
  std::vector<Eigen::Matrix3d> metric3;
  std::vector<char> curve_inside;

  std::size_t size() const { return uv.size(); }
  std::size_t count(NodeKind k) const;
  void reserve(std::size_t n);
  // Appends a node and returns its id.
  int add(const Vec2& p, const Vec3& x, NodeKind k, int curve_index, const Vec2& n, const Metric2& m);
};

}  // namespace mfp::core
