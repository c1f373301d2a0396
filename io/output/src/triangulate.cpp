#include "mfp/io/triangulate.hpp"

#include "mfp/core/point_index.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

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

namespace {

// Candidate points of the largest gap in the triangle abc (plane, Euclidean): the nearest
// of a, b, c is the least of three convex distances, so the largest distance from a point
// of the triangle to its nearest vertex is where two or three of them are equal: at the
// circumcentre when it lies in the triangle, else at a point of an edge on a perpendicular
// bisector. The circumcentre comes first, also when it lies outside (a Voronoi vertex of
// the whole cloud is the circumcentre of an obtuse triangle beyond its longest edge).
int gap_candidates(const core::Vec2& a, const core::Vec2& b, const core::Vec2& c, core::Vec2 out[10], bool& centre_inside) {
  const core::Vec2 v[3] = {a, b, c};
  const core::Vec2 ab = b - a, ac = c - a;
  const double cross = ab.x() * ac.y() - ab.y() * ac.x();
  int n = 0;
  centre_inside = false;
  if (cross != 0.0) {
    const core::Vec2 o = a + core::circumcentre_offset(ab, ac);
    out[n++] = o;
    centre_inside = true;
    for (int k = 0; k < 3; ++k) {
      const core::Vec2 &p = v[k], &q = v[(k + 1) % 3];
      if (((q - p).x() * (o - p).y() - (q - p).y() * (o - p).x()) * cross < 0.0) centre_inside = false;
    }
    if (centre_inside) return n;
  }
  // On edge pq, the point equidistant from u and w: p + t (q - p) with
  // t = ((u + w) / 2 - p) . (w - u) / ((q - p) . (w - u)).
  for (int k = 0; k < 3; ++k) {
    const core::Vec2 &p = v[k], &q = v[(k + 1) % 3];
    for (int m = 0; m < 3; ++m) {
      const core::Vec2 &u = v[m], &w = v[(m + 1) % 3];
      const double den = (q - p).dot(w - u);
      if (den == 0.0) continue;
      const double t = (0.5 * (u + w) - p).dot(w - u) / den;
      if (t >= 0.0 && t <= 1.0) out[n++] = p + t * (q - p);
    }
  }
  return n;
}

}  // namespace

double covering_radius(const core::PointCloud& cloud, const std::vector<core::BoundarySegment>& boundary,
                       const std::vector<std::array<int, 3>>& triangles) {
  if (triangles.empty()) return std::numeric_limits<double>::quiet_NaN();
  core::Box2 bounds;
  for (const core::Vec2& p : cloud.uv) bounds.extend(p);
  core::PointIndex index(bounds);
  for (std::size_t i = 0; i < cloud.size(); ++i) index.insert(static_cast<int>(i), cloud.uv[i]);
  const core::SegmentIndex walls(boundary);
  double best = 0.0;
#pragma omp parallel for schedule(dynamic, 1024) reduction(max : best)
  for (std::size_t k = 0; k < triangles.size(); ++k) {
    const auto& t = triangles[k];
    const core::Metric2& m0 = cloud.metric[t[0]];
    const core::Metric2& m1 = cloud.metric[t[1]];
    const core::Metric2& m2 = cloud.metric[t[2]];
    const core::Metric2 mean((m0.a() + m1.a() + m2.a()) / 3.0, (m0.b() + m1.b() + m2.b()) / 3.0, (m0.c() + m1.c() + m2.c()) / 3.0);
    // In the mean metric's unit space, x -> M^(1/2) x, metric lengths are Euclidean ones.
    const Eigen::Matrix2d root = mean.sqrt().matrix();
    const Eigen::Matrix2d back = root.inverse();
    core::Vec2 unit[3], candidates[10];
    for (int v = 0; v < 3; ++v) unit[v] = root * cloud.uv[t[v]];
    bool centre_inside = false;
    const int n = gap_candidates(unit[0], unit[1], unit[2], candidates, centre_inside);
    const core::Vec2 centroid = (cloud.uv[t[0]] + cloud.uv[t[1]] + cloud.uv[t[2]]) / 3.0;
    for (int c = 0; c < n; ++c) {
      const core::Vec2 x = back * candidates[c];
      // A circumcentre outside its triangle counts where it lies in the domain (reached from
      // the triangle without crossing the boundary).
      // A sliver's circumcentre lies far off; it is kept when the triangle's largest angle
      // is at most 150 degrees (circumradius at most the longest edge).
      if (c == 0 && !centre_inside) {
        const double longest = std::max({(unit[1] - unit[0]).norm(), (unit[2] - unit[1]).norm(), (unit[0] - unit[2]).norm()});
        if ((candidates[0] - unit[0]).norm() > longest || walls.crosses(centroid, x)) continue;
      }
      // The distance from x to its nearest node in the triangle's metric: at most the
      // distance to the nearest vertex, and the nodes within that are found by the index.
      double nearest = std::min({(candidates[c] - unit[0]).norm(), (candidates[c] - unit[1]).norm(), (candidates[c] - unit[2]).norm()});
      if (!(nearest > best)) continue;
      index.query_ellipse(x, mean, nearest, [&](int, const core::Vec2& q) { nearest = std::min(nearest, mean.length(q - x)); });
      best = std::max(best, nearest);
    }
  }
  return best;
}

}  // namespace mfp::io
