#include "mfp/io/triangulate.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <deque>

namespace mfp::io {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
struct VertexInfo {
  int id = -1;  // the node; -1 for a vertex CGAL made where two constraints cross
};
struct FaceInfo {
  int nesting = -1;  // constrained edges crossed from outside; odd: inside the domain
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, Kernel>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>;
using Fb = CGAL::Constrained_triangulation_face_base_2<Kernel, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;

// Nesting levels: the faces reachable from the infinite face without crossing a constraint
// are level 0; the faces reachable from those across one constraint (and not before) level
// 1; and so on. Each level is flooded whole before the next starts.
void mark_nesting(Cdt& cdt) {
  std::vector<Cdt::Edge> border;
  auto flood = [&](Cdt::Face_handle start, int level) {
    if (start->info().nesting >= 0) return;
    std::deque<Cdt::Face_handle> queue{start};
    start->info().nesting = level;
    while (!queue.empty()) {
      const Cdt::Face_handle f = queue.front();
      queue.pop_front();
      for (int i = 0; i < 3; ++i) {
        const Cdt::Face_handle n = f->neighbor(i);
        if (n->info().nesting >= 0) continue;
        if (cdt.is_constrained(Cdt::Edge(f, i))) {
          border.emplace_back(f, i);
        } else {
          n->info().nesting = level;
          queue.push_back(n);
        }
      }
    }
  };
  flood(cdt.infinite_face(), 0);
  while (!border.empty()) {
    std::vector<Cdt::Edge> edges;
    edges.swap(border);
    for (const Cdt::Edge& e : edges) flood(e.first->neighbor(e.second), e.first->info().nesting + 1);
  }
}

}  // namespace

std::vector<std::array<int, 3>> triangulate_cloud(const core::PointCloud& cloud, const std::vector<core::BoundarySegment>& boundary) {
  std::vector<std::array<int, 3>> out;
  if (!cloud.patch.empty() || cloud.size() < 3) return out;
  std::vector<std::pair<Cdt::Point, VertexInfo>> points;
  points.reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i)
    points.emplace_back(Cdt::Point(cloud.uv[i].x(), cloud.uv[i].y()), VertexInfo{static_cast<int>(i)});
  Cdt cdt;
  cdt.insert(points.begin(), points.end());
  std::vector<Cdt::Vertex_handle> handle(cloud.size());
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
    if (v->info().id >= 0) handle[static_cast<std::size_t>(v->info().id)] = v;
  for (const core::BoundarySegment& s : boundary) {
    if (s.node0 < 0 || s.node1 < 0) continue;
    const Cdt::Vertex_handle a = handle[static_cast<std::size_t>(s.node0)], b = handle[static_cast<std::size_t>(s.node1)];
    if (a != Cdt::Vertex_handle() && b != Cdt::Vertex_handle() && a != b) cdt.insert_constraint(a, b);
  }
  mark_nesting(cdt);
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().nesting % 2 != 1) continue;
    const int a = f->vertex(0)->info().id, b = f->vertex(1)->info().id, c = f->vertex(2)->info().id;
    if (a < 0 || b < 0 || c < 0) continue;  // a vertex made at a crossing of constraints
    out.push_back({a, b, c});               // CGAL's faces are counter-clockwise
  }
  return out;
}

}  // namespace mfp::io
