#include "mfp/solver/stencil.hpp"

#include "mfp/core/error.hpp"
#include "mfp/core/point_index.hpp"
#include "mfp/core/segment_index.hpp"

#include <nanoflann.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>

namespace mfp::solver {

using core::Vec2;
using core::Vec3;

namespace {
struct SpaceAdaptor {
  const std::vector<Vec3>* points;
  std::size_t kdtree_get_point_count() const { return points->size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return (*points)[i][static_cast<int>(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using SpaceTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, SpaceAdaptor>, SpaceAdaptor, 3, std::size_t>;

// A node of another patch is projected onto the centre's tangent plane, as the nodes of the
// centre's own patch are, where the patches meet smoothly: across a model edge a smooth
// surface turns little over a stencil. Where they meet at a fold (the generator records the
// other patch and its normal at the fold's nodes, PointCloud::fold_patch, fold_normal) it is
// unfolded instead: rotated about the fold's line into the centre's plane, beyond that line
// (unfolding() below). For plane faces this is the isometry that flattens the fold, so the flat rows in
// the plane are the surface's across the fold too; projecting would foreshorten the other
// face by the cosine of the fold's angle, which no refinement removes. A node of another
// patch whose normal turns more than about 25 degrees and that is not across a known fold is
// not taken. Within a patch (smooth) any node within 60 degrees of the plane counts, however
// coarse the cloud is against the curvature.
constexpr double kLikeNormal = 0.9;

// A stencil candidate: its metric distance from the centre, its node and its quadrant.
struct Candidate {
  double d;
  int id;
  int quadrant;
};

// Sorts the candidates (nearest first, ties by id), keeps the `want` nearest and scans them
// for visible ones into `out`; true when the scan stopped with n - 1 of them and one in every
// quadrant (the selection is then the same as from a longer list).
template <class Visible>
bool scan_candidates(std::vector<Candidate>& cand, std::size_t want, int n, Visible visible, std::vector<Candidate>& out) {
  // The nearest `want` in order (distance, then id: a total order, so the same as sorting all).
  const auto nearer = [](const Candidate& a, const Candidate& b) { return a.d < b.d || (a.d == b.d && a.id < b.id); };
  if (cand.size() > want) {
    std::partial_sort(cand.begin(), cand.begin() + static_cast<std::ptrdiff_t>(want), cand.end(), nearer);
    cand.resize(want);
  } else {
    std::sort(cand.begin(), cand.end(), nearer);
  }
  out.clear();
  bool seen[4] = {false, false, false, false};
  int quadrants_seen = 0;
  for (const Candidate& c : cand) {
    if (quadrants_seen == 4 && static_cast<int>(out.size()) >= n - 1) return true;
    if (!visible(c)) continue;
    out.push_back(c);
    if (!seen[c.quadrant]) {
      seen[c.quadrant] = true;
      ++quadrants_seen;
    }
  }
  return quadrants_seen == 4 && static_cast<int>(out.size()) >= n - 1;
}

// The stencil of node i from its visible candidates: the nearest of every quadrant first,
// then the rest by distance, up to n nodes; centre first, the rest by id.
std::vector<int> balanced_stencil(int i, int n, const std::vector<Candidate>& visible) {
  std::vector<int> stencil{i};
  std::vector<char> taken(visible.size(), 0);
  for (int quadrant = 0; quadrant < 4 && static_cast<int>(stencil.size()) < n; ++quadrant) {
    for (std::size_t k = 0; k < visible.size(); ++k)
      if (visible[k].quadrant == quadrant) {
        stencil.push_back(visible[k].id);
        taken[k] = 1;
        break;
      }
  }
  for (std::size_t k = 0; k < visible.size() && static_cast<int>(stencil.size()) < n; ++k)
    if (!taken[k]) stencil.push_back(visible[k].id);
  // Centre first, the rest by id for a canonical order.
  std::sort(stencil.begin() + 1, stencil.end());
  return stencil;
}

// Proper crossing of the segments [p0, p1] and [q0, q1] in the plane.
bool segments_cross(const Vec2& p0, const Vec2& p1, const Vec2& q0, const Vec2& q1) {
  auto orient = [](const Vec2& a, const Vec2& b, const Vec2& c) {
    return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  };
  const double d1 = orient(p0, p1, q0), d2 = orient(p0, p1, q1), d3 = orient(q0, q1, p0), d4 = orient(q0, q1, p1);
  return ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0));
}
}  // namespace

// The tangent plane of a node on a surface: the orthonormal basis (t1, t2) of the plane
// normal to n (t1 = e x n for the coordinate axis e least aligned with n, t2 = n x t1) and the
// node's metric in it, T^T M3 T.
struct TangentPlane {
  Vec3 t1, t2, n;
  core::Metric2 metric;
};

// What the unfolding across folds needs of a surface cloud: the tangent planes, the nodes on
// model edges inside the surface (shared by two patches, or a seam) and, for each of them,
// the direction into its own patch in space (zero elsewhere): the side of a fold it is on.
// The nodes on folds (PointCloud::fold_normal) and the k-d tree of all positions find where
// a path between two patches crosses a fold.
struct SurfaceSides {
  std::vector<TangentPlane> planes;
  std::vector<char> edge_node;
  std::vector<Vec3> inward;
  std::vector<char> fold_node;
  bool folds = false;
  std::unique_ptr<SpaceAdaptor> adaptor;
  std::unique_ptr<SpaceTree> tree;
  // The fold nodes' positions, ids and k-d tree.
  std::vector<Vec3> fold_points;
  std::vector<int> fold_ids;
  std::unique_ptr<SpaceAdaptor> fold_adaptor;
  std::unique_ptr<SpaceTree> fold_tree;
  // The nodes that bound the surface: positions, ids, k-d tree (none without a boundary).
  std::vector<Vec3> boundary_points;
  std::vector<int> boundary_ids;
  std::unique_ptr<SpaceAdaptor> boundary_adaptor;
  std::unique_ptr<SpaceTree> boundary_tree;
  // A number of its own for every builder (the per-thread cache of unfolding() is keyed by it).
  std::uint64_t serial = 0;
};

struct StencilBuilder::Impl : SurfaceSides {
  core::PointIndex index;
  core::SegmentIndex segments;
  // Surface clouds: the tangent planes, a k-d tree of the positions, the blocking boundary
  // segments incident to each node, the longest of them, and which nodes bound the surface.
  bool surface = false;
  std::vector<std::vector<int>> incident;  // per node: the other ends of its blocking segments
  double longest_segment = 0.0;
  std::vector<char> boundary_node;
  std::vector<Vec2> conormal;  // per node, in its tangent basis (zero off the boundary)
  Impl(const core::Box2& b, std::vector<core::BoundarySegment> segs) : index(b), segments(std::move(segs)) {}
};

namespace {
core::Box2 bounds_of(const core::PointCloud& c) {
  core::Box2 b;
  for (const auto& p : c.uv) b.extend(p);
  return b.inflated(1e-9 * (1.0 + b.diagonal()));
}
}  // namespace

namespace {
std::vector<core::BoundarySegment> segments_of(const core::PointCloud& c) {
  std::vector<core::BoundarySegment> out;
  out.reserve(c.segments.size());
  for (const auto& s : c.segments) out.push_back({s[0], s[1], c.uv[s[0]], c.uv[s[1]]});
  return out;
}
}  // namespace

namespace {
TangentPlane tangent_plane(const Vec3& normal, const Eigen::Matrix3d& m3) {
  TangentPlane t;
  t.n = normal.normalized();
  const Vec3 a = t.n.cwiseAbs();
  const Vec3 e = a.x() <= a.y() && a.x() <= a.z() ? Vec3::UnitX() : a.y() <= a.z() ? Vec3::UnitY() : Vec3::UnitZ();
  t.t1 = e.cross(t.n).normalized();
  t.t2 = t.n.cross(t.t1);
  Eigen::Matrix<double, 3, 2> T;
  T << t.t1, t.t2;
  t.metric = core::Metric2::from_matrix(T.transpose() * m3 * T);
  return t;
}
}  // namespace

namespace {
// The unfolding of node j's face onto node i's across a fold: p and e, a point and the
// direction of the fold's line; w_i = e x n_i and w_j = e x n_j, normal to it in the two
// faces' planes there; vectors map as v -> (v.e) e + k (v.w_j) w_i (the component along n_j
// dropped), the rotation about the line that puts j's side of it (its own patch's) beyond it
// in i's plane, opposite i's. A node on a fold itself takes its side from its patch's nodes
// (inward): it lies on the line, or off the tangent line of a curved fold by a second-order
// amount of either sign. Every other node, on a seam or another model edge too, by where it
// is: the mean of a seam node's neighbours (its patch lies on both sides of the seam) points
// anywhere, and took a seam node next to a fold for the far side of it.
struct Fold {
  Vec3 p, e, wi, wj;
  double k = 1.0;
  Vec3 map(const Vec3& v) const { return v.dot(e) * e + k * v.dot(wj) * wi; }
  Vec3 unfolded(const Vec3& x) const { return p + map(x - p); }
};

double side_sign(double v) { return v < 0.0 ? -1.0 : 1.0; }

// The rotation's sense: j's side of the line goes opposite i's.
void orient(Fold& f, const SurfaceSides& m, const core::PointCloud& c, int i, int j) {
  const double side_i = m.fold_node[i] ? side_sign(m.inward[i].dot(f.wi)) : side_sign(f.wi.dot(c.xyz[i] - f.p));
  const double side_j = m.fold_node[j] ? side_sign(m.inward[j].dot(f.wj)) : side_sign(f.wj.dot(c.xyz[j] - f.p));
  f.k = -side_i * side_j;
}

// Node j is unfolded into node i's plane (kLikeNormal) when the two lie on different patches
// of a model with folds and
// - a node of the fold between the two patches is nearer to i than j is: then about the
//   fold's line at the one nearest to i, with the two patches' normals there (exact for
//   plane faces and straight folds; one line for all of i's stencil, so one chart), j's
//   face taken in its tangent plane there;
// - else (where more than two patches meet: the fold nodes record one other patch each),
//   when their planes meet at an angle and the path from i to j unfolded about that line
//   crosses it next to a fold node (one of the four nodes nearest to the crossing is one).
// Otherwise (a smooth shared edge, two sheets of a thin part) j is projected.
std::optional<Fold> unfolding(const SurfaceSides& m, const core::PointCloud& c, int i, int j) {
  if (!m.folds || c.patch[i] == c.patch[j]) return std::nullopt;
  const int pa = c.patch[i], pb = c.patch[j];
  Fold f;
  if (c.fold_patch.size() == c.size()) {
    // The fold line towards patch pb, once per centre and patch (a centre's stencil and its
    // visibility tests ask for many nodes of the same few patches): per thread, the last
    // centre's lines, with the squared distance of their fold node (infinite: none).
    struct Line {
      int patch;
      double d2;
      Fold fold;
    };
    thread_local std::uint64_t cached_serial = 0;
    thread_local int cached_centre = -1;
    thread_local std::vector<Line> lines;
    if (cached_serial != m.serial || cached_centre != i) {
      cached_serial = m.serial;
      cached_centre = i;
      lines.clear();
    }
    auto line = std::find_if(lines.begin(), lines.end(), [&](const Line& l) { return l.patch == pb; });
    if (line == lines.end()) {
      Line l{pb, std::numeric_limits<double>::infinity(), {}};
      const double query[3] = {c.xyz[i].x(), c.xyz[i].y(), c.xyz[i].z()};
      std::size_t near[8];
      double near_d2[8];
      const std::size_t found = m.fold_tree->knnSearch(query, std::min<std::size_t>(8, m.fold_ids.size()), near, near_d2);
      for (std::size_t k = 0; k < found; ++k) {
        const int e = m.fold_ids[near[k]];
        const int other = c.fold_patch[e];
        if (!((c.patch[e] == pa && other == pb) || (c.patch[e] == pb && other == pa))) continue;
        const Vec3& na = c.patch[e] == pa ? c.surface_normal[e] : c.fold_normal[e];
        const Vec3& nb = c.patch[e] == pa ? c.fold_normal[e] : c.surface_normal[e];
        l.d2 = near_d2[k];
        l.fold.e = na.cross(nb).normalized();
        l.fold.p = c.xyz[e];
        l.fold.wi = l.fold.e.cross(na);
        l.fold.wj = l.fold.e.cross(nb);
        break;
      }
      lines.push_back(l);
      line = lines.end() - 1;
    }
    if (line->d2 <= (c.xyz[j] - c.xyz[i]).squaredNorm() * (1.0 + 1e-9)) {
      f = line->fold;
      orient(f, m, c, i, j);
      return f;
    }
  }
  const Vec3 &ni = m.planes[i].n, &nj = m.planes[j].n;
  f.e = ni.cross(nj);
  const double s = f.e.norm();
  if (!(s > 1e-6)) return std::nullopt;
  f.e /= s;
  f.wi = f.e.cross(ni);
  f.wj = f.e.cross(nj);
  // p = x_i + a w_i lies in j's plane: n_j . w_i = e . (n_i x n_j) = s.
  f.p = c.xyz[i] + nj.dot(c.xyz[j] - c.xyz[i]) / s * f.wi;
  orient(f, m, c, i, j);
  const Vec3 y = f.unfolded(c.xyz[j]);
  const double si = f.wi.dot(c.xyz[i] - f.p), sj = f.wi.dot(y - f.p);
  const double tau = si == sj ? 0.0 : std::clamp(si / (si - sj), 0.0, 1.0);
  const Vec3 at = c.xyz[i] + tau * (y - c.xyz[i]);
  const double query[3] = {at.x(), at.y(), at.z()};
  std::size_t nearest[4];
  double nearest_d2[4];
  const std::size_t found = m.tree->knnSearch(query, 4, nearest, nearest_d2);
  if (std::none_of(nearest, nearest + found, [&](std::size_t q) { return m.fold_node[q] != 0; })) return std::nullopt;
  return f;
}
}  // namespace

StencilBuilder::StencilBuilder(const core::PointCloud& cloud)
    : cloud_(cloud),
      impl_(std::make_unique<Impl>(cloud.patch.empty() ? bounds_of(cloud) : core::Box2::around(Vec2::Zero(), 1.0, 1.0),
                                   cloud.patch.empty() ? segments_of(cloud) : std::vector<core::BoundarySegment>{})) {
  Impl& m = *impl_;
  const std::size_t n = cloud.size();
  if (cloud.patch.empty()) {
    for (std::size_t i = 0; i < n; ++i) m.index.insert(static_cast<int>(i), cloud.uv[i]);
    return;
  }
  MFP_CHECK(cloud.surface_normal.size() == n && cloud.metric3.size() == n && cloud.curve_inside.size() == cloud.curve_names.size(),
            "a surface cloud needs normals, 3D metrics and the curves' inside flags");
  m.surface = true;
  m.planes.reserve(n);
  for (std::size_t i = 0; i < n; ++i) m.planes.push_back(tangent_plane(cloud.surface_normal[i], cloud.metric3[i]));
  m.adaptor = std::make_unique<SpaceAdaptor>(SpaceAdaptor{&cloud.xyz});
  m.tree = std::make_unique<SpaceTree>(3, *m.adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  m.tree->buildIndex();
  // A node bounds the surface when one of its curves is no model edge inside it; a segment
  // between two such nodes blocks stencils.
  m.boundary_node.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (cloud.kind[i] == core::NodeKind::Interior) continue;
    for (int c : {cloud.curve[i], cloud.curve_prev[i]})
      if (c >= 0 && !cloud.curve_inside[static_cast<std::size_t>(c)]) m.boundary_node[i] = 1;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (m.boundary_node[i]) {
      m.boundary_ids.push_back(static_cast<int>(i));
      m.boundary_points.push_back(cloud.xyz[i]);
    }
  if (!m.boundary_ids.empty()) {
    m.boundary_adaptor = std::make_unique<SpaceAdaptor>(SpaceAdaptor{&m.boundary_points});
    m.boundary_tree = std::make_unique<SpaceTree>(3, *m.boundary_adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    m.boundary_tree->buildIndex();
  }
  m.incident.assign(n, {});
  for (const auto& seg : cloud.segments) {
    if (!m.boundary_node[seg[0]] || !m.boundary_node[seg[1]]) continue;
    m.incident[seg[0]].push_back(seg[1]);
    m.incident[seg[1]].push_back(seg[0]);
    m.longest_segment = std::max(m.longest_segment, (cloud.xyz[seg[0]] - cloud.xyz[seg[1]]).norm());
  }
  m.fold_node.assign(n, 0);
  for (std::size_t i = 0; i < cloud.fold_normal.size() && i < n; ++i) m.fold_node[i] = !cloud.fold_normal[i].isZero();
  m.folds = std::any_of(m.fold_node.begin(), m.fold_node.end(), [](char f) { return f != 0; });
  static std::atomic<std::uint64_t> builders{0};
  m.serial = ++builders;
  if (m.folds) {
    for (std::size_t i = 0; i < n; ++i)
      if (m.fold_node[i]) {
        m.fold_ids.push_back(static_cast<int>(i));
        m.fold_points.push_back(cloud.xyz[i]);
      }
    m.fold_adaptor = std::make_unique<SpaceAdaptor>(SpaceAdaptor{&m.fold_points});
    m.fold_tree = std::make_unique<SpaceTree>(3, *m.fold_adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    m.fold_tree->buildIndex();
  }
  // The nodes on model edges inside the surface and, for those on a fold (the only ones
  // orient() asks), the side of the fold their patch is on: the mean offset of the nearest
  // nodes of the same patch off the edges.
  m.edge_node.assign(n, 0);
  m.inward.assign(n, Vec3::Zero());
  std::vector<std::size_t> near(16);
  std::vector<double> dist2(16);
  for (std::size_t i = 0; i < n; ++i) {
    if (cloud.kind[i] == core::NodeKind::Interior) continue;
    for (int c : {cloud.curve[i], cloud.curve_prev[i]})
      if (c >= 0 && cloud.curve_inside[static_cast<std::size_t>(c)]) m.edge_node[i] = 1;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!m.fold_node[i]) continue;
    const double query[3] = {cloud.xyz[i].x(), cloud.xyz[i].y(), cloud.xyz[i].z()};
    const std::size_t found = m.tree->knnSearch(query, std::min<std::size_t>(16, n), near.data(), dist2.data());
    Vec3 inside = Vec3::Zero();
    for (std::size_t k = 0; k < found; ++k)
      if (cloud.patch[near[k]] == cloud.patch[i] && !m.edge_node[near[k]]) inside += cloud.xyz[near[k]] - cloud.xyz[i];
    m.inward[i] = inside - m.planes[i].n.dot(inside) * m.planes[i].n;
  }
  // The conormal of a boundary node: normal in its plane to the chord between its two
  // boundary neighbours (to the one segment at an end), turned away from the nearest nodes
  // that are not on the boundary.
  m.conormal.assign(n, Vec2::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    const auto& nb = m.incident[i];
    if (!m.boundary_node[i] || nb.empty()) continue;
    const int ii = static_cast<int>(i);
    const Vec2 t = nb.size() >= 2 ? Vec2(local(ii, nb[1]) - local(ii, nb[0])) : local(ii, nb[0]);
    Vec2 c(t.y(), -t.x());
    const double query[3] = {cloud.xyz[i].x(), cloud.xyz[i].y(), cloud.xyz[i].z()};
    const std::size_t found = m.tree->knnSearch(query, std::min<std::size_t>(16, n), near.data(), dist2.data());
    Vec2 inside = Vec2::Zero();
    for (std::size_t k = 0; k < found; ++k)
      if (!m.boundary_node[near[k]]) inside += local(ii, static_cast<int>(near[k]));
    if (c.dot(inside) > 0.0) c = -c;
    if (c.norm() > 0.0) m.conormal[i] = c.normalized();
  }
}

Vec2 StencilBuilder::conormal(int i) const { return impl_->surface ? impl_->conormal[i] : Vec2::Zero(); }

bool StencilBuilder::across_fold(int i, int j) const { return impl_->surface && unfolding(*impl_, cloud_, i, j).has_value(); }

Eigen::Matrix2d StencilBuilder::to_frame_of(int i, int j) const {
  if (!impl_->surface) return Eigen::Matrix2d::Identity();
  const TangentPlane &a = impl_->planes[i], &b = impl_->planes[j];
  Eigen::Matrix2d r;
  if (const auto f = unfolding(*impl_, cloud_, i, j)) {
    const Vec3 b1 = f->map(b.t1), b2 = f->map(b.t2);
    r << a.t1.dot(b1), a.t1.dot(b2), a.t2.dot(b1), a.t2.dot(b2);
    return r;
  }
  r << a.t1.dot(b.t1), a.t1.dot(b.t2), a.t2.dot(b.t1), a.t2.dot(b.t2);
  return r;
}

Eigen::Matrix3d StencilBuilder::lifted(int i, const core::Metric2& m) const {
  MFP_CHECK(impl_->surface, "lifted on a flat cloud");
  const TangentPlane& t = impl_->planes[i];
  Eigen::Matrix<double, 3, 2> T;
  T << t.t1, t.t2;
  const Eigen::Matrix3d a = T * m.matrix() * T.transpose() + t.n * t.n.transpose() * std::sqrt(m.det());
  return 0.5 * (a + a.transpose());  // exactly symmetric, as background.csv stores it
}

Vec3 StencilBuilder::in_space(int i, const Vec2& v) const {
  MFP_CHECK(impl_->surface, "in_space on a flat cloud");
  return v.x() * impl_->planes[i].t1 + v.y() * impl_->planes[i].t2;
}

bool StencilBuilder::on_surface() const { return impl_->surface; }

const core::Metric2& StencilBuilder::metric(int i) const { return impl_->surface ? impl_->planes[i].metric : cloud_.metric[i]; }

Vec2 StencilBuilder::local(int i, int j) const {
  if (!impl_->surface) return cloud_.uv[j];
  const TangentPlane& t = impl_->planes[i];
  const auto f = unfolding(*impl_, cloud_, i, j);
  const Vec3 d = (f ? f->unfolded(cloud_.xyz[j]) : cloud_.xyz[j]) - cloud_.xyz[i];
  return Vec2(t.t1.dot(d), t.t2.dot(d));
}

Vec2 StencilBuilder::tangent_components(int i, const Vec3& v) const {
  MFP_CHECK(impl_->surface, "tangent components on a flat cloud");
  return Vec2(impl_->planes[i].t1.dot(v), impl_->planes[i].t2.dot(v));
}

bool StencilBuilder::on_boundary(int i) const {
  return impl_->surface ? impl_->boundary_node[i] != 0 : cloud_.kind[i] != core::NodeKind::Interior;
}

StencilBuilder::~StencilBuilder() = default;

double StencilBuilder::boundary_distance(const Vec2& p, const core::Metric2& m, double radius) const {
  return impl_->segments.metric_distance(p, m, radius);
}

std::vector<int> StencilBuilder::build(int i, int n, const core::Metric2& m) const {
  if (impl_->surface) return build_on_surface(i, n, m);
  const Vec2 p = cloud_.uv[i];
  const Eigen::Matrix2d L = m.sqrt().matrix();
  const int p_node = cloud_.kind[i] == core::NodeKind::Interior ? -1 : i;
  // Quadrant frame: the coordinate axes inside, the tangent and inward normal at the boundary.
  Vec2 axis_a(1.0, 0.0), axis_b(0.0, 1.0);
  if (p_node >= 0 && cloud_.normal[i].squaredNorm() > 0.0) {
    axis_b = -cloud_.normal[i];
    axis_a = Vec2(axis_b.y(), -axis_b.x());
  }
  // An interior node's metric distance to the boundary (within kClearReach): a candidate
  // nearer than that sees the node (its segment lies inside a disc the boundary does not
  // enter), without the crossing test. The margin keeps rounding on the safe side.
  constexpr double kClearReach = 6.0;
  const double clear = p_node >= 0 ? 0.0 : std::min(kClearReach, impl_->segments.metric_distance(p, m, kClearReach)) * (1.0 - 1e-9);
  const double clear2 = clear * clear;
  std::vector<Candidate> cand, visible;
  // Collects the `want` nearest candidates and scans them, nearest first, for visible ones;
  // the scan stops as soon as it holds n - 1 of them and one in every quadrant (the
  // selection below is then the same as from a longer list). Returns whether it stopped so.
  auto collect = [&](std::size_t want, int attempts) {
    // Unit spacing in the metric: a disc of radius R holds about pi R^2 nodes.
    double radius = std::sqrt(static_cast<double>(want) / std::numbers::pi) + 1.0;
    for (int attempt = 0; attempt < attempts; ++attempt, radius *= 2.0) {
      cand.clear();
      const double r2 = radius * radius;
      impl_->index.query_ellipse(p, m, radius, [&](int j, const Vec2& q) {
        if (j == i) return;
        const Vec2 xi = L * (q - p);
        const double d2 = xi.squaredNorm();
        if (d2 > r2) return;
        const Vec2 dq = q - p;
        cand.push_back({d2, j, (dq.dot(axis_a) >= 0 ? 0 : 1) + (dq.dot(axis_b) >= 0 ? 0 : 2)});
      });
      if (cand.size() >= want || cand.size() + 1 >= cloud_.size()) break;
    }
    return scan_candidates(
        cand, want, n,
        [&](const Candidate& c) {
          if (c.d < clear2) return true;  // c.d: the squared metric distance
          const int q_node = cloud_.kind[c.id] == core::NodeKind::Interior ? -1 : c.id;
          return !impl_->segments.crosses(p, cloud_.uv[c.id], p_node, q_node);
        },
        visible);
  };
  // The 3n nearest suffice for most nodes; the 8n nearest where a quadrant is still empty
  // (at the boundary, and next to abrupt changes of spacing). First one disc of about 1.5 n
  // nodes: the candidates within a disc are the nearest ones, in the same order, so a scan
  // that stops inside it selects what the longer lists would (most interior nodes stop
  // after n - 1 candidates); otherwise the longer lists.
  if (collect(static_cast<std::size_t>((3 * n + 1) / 2), 1)) return balanced_stencil(i, n, visible);
  if (!collect(static_cast<std::size_t>(3 * n), 12)) collect(static_cast<std::size_t>(8 * n), 12);
  return balanced_stencil(i, n, visible);
}

// The surface version of build(): candidates within a ball in space that covers the metric
// disc, projected onto node i's tangent plane, the same nearest-per-quadrant selection.
std::vector<int> StencilBuilder::build_on_surface(int i, int n, const core::Metric2& m) const {
  const Impl& im = *impl_;
  const TangentPlane& plane = im.planes[i];
  const Vec3& x0 = cloud_.xyz[i];
  const Eigen::Matrix2d L = m.sqrt().matrix();
  // The largest spacing of m: a metric radius R is at most R h_max in space.
  const double h_max =
      1.0 / std::sqrt(std::max(1e-300, 0.5 * (m.a() + m.c()) - std::sqrt(0.25 * (m.a() - m.c()) * (m.a() - m.c()) + m.b() * m.b())));
  std::vector<Candidate> cand;
  std::vector<std::pair<std::size_t, double>> found;
  std::vector<int> walls;  // boundary nodes near the centre, whose segments may block
  auto visible = [&](int j, const Vec2& q) {
    // No boundary segment of the surface crosses the segment from the centre (0) to q.
    for (int a : walls)
      for (int b : im.incident[a]) {
        if (a == i || b == i || a == j || b == j) continue;
        if (segments_cross(Vec2::Zero(), q, local(i, a), local(i, b))) return false;
      }
    return true;
  };
  std::vector<Candidate> seen_ok;
  // Collects at least `want` candidates and scans them, nearest first, for visible ones;
  // true when that gives n - 1 of them and one in every quadrant.
  auto collect = [&](std::size_t want) {
    double radius = std::sqrt(static_cast<double>(want) / std::numbers::pi) + 1.0;
    for (int attempt = 0; attempt < 12; ++attempt, radius *= 1.5) {
      cand.clear();
      walls.clear();
      // The walls: the boundary nodes within the metric disc's reach (radius h_max) plus the
      // longest segment, whose segments may cross a chord to a candidate. The candidates:
      // the nodes within that reach plus the longest segment, but at most twice the reach (a
      // projected candidate is within 60 degrees of the plane, at most 1.16 times further in
      // space than in the plane; an unfolded one is no nearer in the plane than in space).
      const double disc = radius * h_max;
      const double reach = disc + im.longest_segment;
      const double query[3] = {x0.x(), x0.y(), x0.z()};
      nanoflann::SearchParams params;
      params.sorted = false;
      if (im.boundary_tree) {
        found.clear();
        im.boundary_tree->radiusSearch(query, reach * reach, found, params);
        for (const auto& [k, dist2] : found) walls.push_back(im.boundary_ids[k]);
      }
      const double ball = disc + std::min(im.longest_segment, disc);
      found.clear();
      im.tree->radiusSearch(query, ball * ball, found, params);
      for (const auto& [jj, dist2] : found) {
        const int j = static_cast<int>(jj);
        if (j == i) continue;
        Vec3 d = cloud_.xyz[j] - x0;
        if (const auto f = unfolding(im, cloud_, i, j)) {
          d = f->unfolded(cloud_.xyz[j]) - x0;
        } else {
          // Not from across a thin part (within 60 degrees of the plane), nor from across a
          // turn of more than about 25 degrees between patches that is no known fold.
          if (std::abs(plane.n.dot(d)) > 0.5 * d.norm()) continue;
          if (cloud_.patch[j] != cloud_.patch[i] && std::abs(plane.n.dot(cloud_.surface_normal[j])) < kLikeNormal) continue;
        }
        const Vec2 q(plane.t1.dot(d), plane.t2.dot(d));
        const double dm = (L * q).norm();
        if (dm > radius) continue;
        cand.push_back({dm, j, (q.x() >= 0 ? 0 : 1) + (q.y() >= 0 ? 0 : 2)});
      }
      if (cand.size() >= want || cand.size() + 1 >= cloud_.size()) break;
    }
    std::sort(walls.begin(), walls.end());
    return scan_candidates(
        cand, want, n, [&](const Candidate& c) { return walls.empty() || visible(c.id, local(i, c.id)); }, seen_ok);
  };
  if (!collect(static_cast<std::size_t>(3 * n))) collect(static_cast<std::size_t>(8 * n));
  return balanced_stencil(i, n, seen_ok);
}

}  // namespace mfp::solver
