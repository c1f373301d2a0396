// generate_model(): the hierarchy over a model of surface patches (surface_model.hpp).
#include "mfp/generator/surface_model.hpp"

#include "mfp/core/timer.hpp"
#include "mfp/generator/boundary.hpp"
#include "phases.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <unordered_map>

namespace mfp::generator {

using core::InputError;
using core::NodeKind;

std::shared_ptr<const Surface> generation_surface(const Patch& patch) {
  if (patch.pole) return std::make_shared<PoleMap>(patch.surface, *patch.pole);
  return patch.surface;
}

namespace {

// Parameters spread along a piece (ends included) for 3D sampling.
std::vector<double> sample_parameters(const NurbsCurve& c, int per_span) {
  const std::vector<double> br = c.breaks();
  std::vector<double> t;
  for (std::size_t s = 0; s + 1 < br.size(); ++s)
    for (int k = 0; k < per_span; ++k) t.push_back(br[s] + (br[s + 1] - br[s]) * k / per_span);
  t.push_back(c.t_max());
  return t;
}

std::string fmt(double v) {
  std::ostringstream out;
  out.precision(6);
  out << v;
  return out.str();
}

// The side of the parameter box a curve runs along, if any.
std::optional<Side> side_of(const NurbsCurve& c, const core::Box2& box) {
  const double tol = 1e-9 * (1.0 + box.diagonal());
  bool umin = true, umax = true, vmin = true, vmax = true;
  for (double t : sample_parameters(c, 8)) {
    const Vec2 p = c.point(t);
    umin = umin && std::abs(p.x() - box.lo.x()) <= tol;
    umax = umax && std::abs(p.x() - box.hi.x()) <= tol;
    vmin = vmin && std::abs(p.y() - box.lo.y()) <= tol;
    vmax = vmax && std::abs(p.y() - box.hi.y()) <= tol;
  }
  if (umin) return Side::UMin;
  if (umax) return Side::UMax;
  if (vmin) return Side::VMin;
  if (vmax) return Side::VMax;
  return std::nullopt;
}

// Nodes already placed on the model's boundaries, found again by their 3D position.
class NodeRegistry {
 public:
  explicit NodeRegistry(double tolerance) : tol_(tolerance), cell_(4.0 * tolerance) {}
  int find(const Vec3& x) const {
    const Key k = key(x);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = grid_.find(Key{k.i + dx, k.j + dy, k.k + dz});
          if (it == grid_.end()) continue;
          for (const auto& [id, p] : it->second)
            if ((p - x).norm() <= tol_) return id;
        }
    return -1;
  }
  void add(const Vec3& x, int id) { grid_[key(x)].emplace_back(id, x); }

 private:
  struct Key {
    long long i, j, k;
    bool operator==(const Key& o) const { return i == o.i && j == o.j && k == o.k; }
  };
  struct Hash {
    std::size_t operator()(const Key& k) const { return std::hash<long long>()(k.i * 73856093LL ^ k.j * 19349663LL ^ k.k * 83492791LL); }
  };
  Key key(const Vec3& x) const {
    return {static_cast<long long>(std::floor(x.x() / cell_)), static_cast<long long>(std::floor(x.y() / cell_)),
            static_cast<long long>(std::floor(x.z() / cell_))};
  }
  double tol_, cell_;
  std::unordered_map<Key, std::vector<std::pair<int, Vec3>>, Hash> grid_;
};

struct EdgeRecord {
  std::vector<Vec3> nodes;  // ends included, in the direction of the owner's curve
  std::string owner;        // "curve 'c' of patch 'P'"
};

// Parameters on curve c (surface gs) of the interior nodes of an edge discretised elsewhere.
std::vector<double> project_edge(const NurbsCurve& c, const Surface& gs, const EdgeRecord& edge, double tol, const std::string& edge_name,
                                 const std::string& user, const core::SourceRef& where) {
  const std::vector<Vec3>& X = edge.nodes;
  auto r_of = [&](double t) { return gs.point(c.point(t)); };
  const double gap_same = std::max((r_of(c.t_min()) - X.front()).norm(), (r_of(c.t_max()) - X.back()).norm());
  const double gap_reversed = std::max((r_of(c.t_min()) - X.back()).norm(), (r_of(c.t_max()) - X.front()).norm());
  const std::vector<double> ts = sample_parameters(c, std::max(64, static_cast<int>(8 * X.size())));
  std::vector<Vec3> samples;
  samples.reserve(ts.size());
  for (double t : ts) samples.push_back(r_of(t));
  auto nearest_sample = [&](const Vec3& x, std::size_t from) {
    std::size_t best = from;
    double best_d = (samples[from] - x).squaredNorm();
    for (std::size_t j = from + 1; j < samples.size(); ++j) {
      const double d = (samples[j] - x).squaredNorm();
      if (d < best_d) best_d = d, best = j;
    }
    return best;
  };
  bool reversed;
  if (gap_same <= tol && gap_reversed <= tol) {
    // A closed edge: the direction of its second node tells.
    reversed = X.size() > 2 && nearest_sample(X[1], 0) > samples.size() / 2;
  } else if (gap_same <= tol || gap_reversed <= tol) {
    reversed = gap_reversed <= tol && gap_same > tol;
  } else {
    throw InputError(where, "shared edge '" + edge_name + "': " + user + " does not meet " + edge.owner + " at its ends (gap " +
                                fmt(std::min(gap_same, gap_reversed)) + ")");
  }
  std::vector<Vec3> interior(X.begin() + 1, X.end() - 1);
  if (reversed) std::reverse(interior.begin(), interior.end());
  std::vector<double> out;
  std::size_t from = 0;
  for (std::size_t k = 0; k < interior.size(); ++k) {
    const Vec3& x = interior[k];
    const std::size_t j = nearest_sample(x, from);
    from = j;
    double lo = ts[j > 0 ? j - 1 : 0], hi = ts[std::min(j + 1, ts.size() - 1)];
    double t = ts[j];
    // Gauss-Newton on |r(c(t)) - x|^2 inside the bracket.
    for (int it = 0; it < 60; ++it) {
      Vec2 p, dp;
      c.evaluate(t, p, dp);
      const SurfaceFrame f = gs.frame(p);
      const Vec3 dr = f.ru * dp.x() + f.rv * dp.y();
      const double g = (f.r - x).dot(dr), h = dr.squaredNorm();
      if (!(h > 0.0)) break;
      const double next = std::clamp(t - g / h, lo, hi);
      const bool done = std::abs(next - t) <= 1e-15 * (1.0 + std::abs(t));
      t = next;
      if (done) break;
    }
    const double miss = (r_of(t) - x).norm();
    if (!(miss <= tol))
      throw InputError(where, "shared edge '" + edge_name + "': " + user + " does not follow " + edge.owner + " (node " +
                                  std::to_string(k + 1) + " is " + fmt(miss) + " away from it)");
    if (!out.empty() && !(t > out.back()))
      throw InputError(where, "shared edge '" + edge_name + "': " + user + " runs back and forth along " + edge.owner);
    out.push_back(t);
  }
  if (!out.empty() && !(out.front() > c.t_min() && out.back() < c.t_max()))
    throw InputError(where, "shared edge '" + edge_name + "': " + user + " does not cover " + edge.owner);
  return out;
}

// The loop-based minimum segment count of discretize_boundary, for an edge curve.
int min_segments_of(const Domain& domain, int curve) {
  for (const DomainLoop& loop : domain.loops())
    for (const PieceUse& u : loop.pieces)
      if (u.curve == curve) return loop.pieces.size() == 1 ? 3 : (loop.pieces.size() == 2 ? 2 : 1);
  return 2;
}

void check_patch(const Patch& patch, const Surface& gs, double size) {
  const core::Box2 box = gs.parameter_box();
  const double slack = 1e-9 * (1.0 + box.diagonal());
  const auto inside = [&](const Vec2& p) {
    if (!patch.pole) return box.inflated(slack).contains(p);
    // The triangle of the secondary map.
    return p.y() >= -slack && p.y() <= 1.0 + slack && std::abs(p.x() - 0.5) <= 0.5 * (1.0 - p.y()) + slack;
  };
  for (const Curve& c : patch.trim.curves) {
    for (const NurbsCurve& piece : c.pieces) {
      double len3 = 0.0;
      Vec3 prev = Vec3::Zero();
      bool first = true;
      for (double t : sample_parameters(piece, 32)) {
        const Vec2 p = piece.point(t);
        if (!inside(p)) {
          std::ostringstream msg;
          msg.precision(10);
          msg << "patch '" << patch.id << "': curve '" << c.id << "' leaves the parameter domain of its surface at (u, v) = (" << p.x()
              << ", " << p.y() << ")";
          if (patch.pole) msg << " (a patch with a pole is the triangle (0,0), (1,0), (0.5,1) of the secondary map)";
          else msg << " [" << box.lo.x() << ", " << box.hi.x() << "] x [" << box.lo.y() << ", " << box.hi.y() << "]";
          throw InputError(c.where, msg.str());
        }
        const Vec3 x = gs.point(p);
        if (!x.allFinite()) throw InputError(c.where, "patch '" + patch.id + "': the surface is not finite on curve '" + c.id + "'");
        if (!first) len3 += (x - prev).norm();
        prev = x;
        first = false;
      }
      if (!(len3 > 1e-9 * size)) {
        const std::optional<Side> side = side_of(piece, box);
        std::string msg = "patch '" + patch.id + "': curve '" + c.id + "' collapses to one point in 3D (a degenerate side";
        msg += side ? std::string(" of the parameter box); declare it with `pole: ") + to_string(*side) + "`"
                    : std::string("); trim it away or declare the side as a pole");
        throw InputError(c.where, msg);
      }
    }
  }
}

}  // namespace

double validate_model(const SurfaceModel& model) {
  const double size = model_size(model);
  if (!(size > 0.0) || !std::isfinite(size)) throw InputError(model.where, "the model has no extent in 3D");
  const double tol = 1e-8 * size;
  struct Use {
    Vec3 a, b;
    std::string who;
  };
  std::map<std::string, Use> first_use;
  for (const Patch& patch : model.patches) {
    const std::shared_ptr<const Surface> gs = generation_surface(patch);
    check_patch(patch, *gs, size);
    (void)Domain::build(patch.trim);
    for (std::size_t ci = 0; ci < patch.trim.curves.size(); ++ci) {
      const std::string& edge = patch.curve_edge[ci];
      if (edge.empty()) continue;
      const Curve& c = patch.trim.curves[ci];
      const Vec3 a = gs->point(c.pieces.front().start()), b = gs->point(c.pieces.back().end());
      const std::string who = "curve '" + c.id + "' of patch '" + patch.id + "'";
      const auto it = first_use.find(edge);
      if (it == first_use.end()) {
        first_use.emplace(edge, Use{a, b, who});
        continue;
      }
      const double gap = std::min(std::max((a - it->second.a).norm(), (b - it->second.b).norm()),
                                  std::max((a - it->second.b).norm(), (b - it->second.a).norm()));
      if (!(gap <= tol))
        throw InputError(c.where,
                         "shared edge '" + edge + "': " + who + " does not meet " + it->second.who + " at its ends (gap " + fmt(gap) + ")");
    }
  }
  return size;
}

double model_size(const SurfaceModel& model) {
  Eigen::AlignedBox3d box;
  for (const Patch& patch : model.patches) {
    const std::shared_ptr<const Surface> gs = generation_surface(patch);
    for (const Curve& c : patch.trim.curves)
      for (const NurbsCurve& piece : c.pieces)
        for (double t : sample_parameters(piece, 16)) box.extend(gs->point(piece.point(t)));
    // The interior too (a patch may bulge beyond its boundary).
    const core::Box2 pb = gs->parameter_box();
    for (int i = 0; i <= 8; ++i)
      for (int j = 0; j <= 8; ++j) {
        const Vec2 p(pb.lo.x() + pb.size().x() * i / 8.0, pb.lo.y() + pb.size().y() * j / 8.0);
        const Vec3 x = gs->point(p);
        if (x.allFinite()) box.extend(x);
      }
  }
  return box.isEmpty() ? 0.0 : box.diagonal().norm();
}

namespace {
// Two patches meet at a fold where their normals at a shared node are further apart than
// this (the sine of the angle between the lines, about 0.006 degrees; a pole's normal is a
// limit to about 1e-6).
constexpr double kFoldSine = 1e-4;

// The unit normal r_u x r_v at (u, v); where the surface degenerates (a pole, a collapsed
// side) the normal a millionth of the parameter box towards its centre, which is the limit
// to that precision.
Vec3 unit_normal(const Surface& surface, const Vec2& uv) {
  const SurfaceFrame f = surface.frame(uv);
  Vec3 n = f.ru.cross(f.rv);
  if (n.norm() > 1e-10 * f.ru.norm() * f.rv.norm() && n.norm() > 0.0) return n.normalized();
  const core::Box2 box = surface.parameter_box();
  const Vec2 centre = 0.5 * (box.lo + box.hi);
  const SurfaceFrame g = surface.frame(uv + 1e-6 * (centre - uv));
  n = g.ru.cross(g.rv);
  return n.norm() > 0.0 ? Vec3(n.normalized()) : Vec3::UnitZ();
}
}  // namespace

GeneratedModel generate_model(const SurfaceModel& model, std::shared_ptr<const core::MetricField3> metric,
                              const GeneratorOptions& options) {
  const std::string invalid = options.validate();
  MFP_CHECK(invalid.empty(), "GeneratorOptions: " + invalid);
  MFP_CHECK(!model.patches.empty(), "a surface model needs at least one patch");
  core::Stopwatch total;
  const double size = validate_model(model);
  const double tol = 1e-8 * size;

  // 1. Check every patch and estimate the point count before placing any node.
  struct PatchWork {
    std::shared_ptr<const Surface> gs;
    std::shared_ptr<SurfaceMetricField> field;
    Domain domain;
  };
  std::vector<PatchWork> work;
  GeneratedModel out;
  core::Stopwatch clock;
  double ideal = 0.0;
  for (const Patch& patch : model.patches) {
    std::shared_ptr<const Surface> gs = generation_surface(patch);
    Domain domain = Domain::build(patch.trim);
    auto field = std::make_shared<SurfaceMetricField>(gs, metric);
    ideal += estimate_ideal_count(domain, *field);
    work.push_back({gs, field, std::move(domain)});
  }
  out.summary.ideal_count = ideal;
  check_point_budget(ideal, options.max_points, "the patches");
  GeneratorPass pass;
  pass.times.add("estimate", clock.seconds());

  // 2. Patch by patch: model edges, boundary, interior.
  struct GlobalNode {
    NodeKind kind;
    Vec2 uv;
    Vec3 x;
    int patch;
    int curve;
    std::string curve_prev_name;
    Vec2 normal;
    core::Metric2 metric;
    Vec3 surface_normal;
    Vec3 fold_normal = Vec3::Zero();
    int fold_patch = -1;
    core::Matrix3 metric3;
    double alpha;
    int nc;
    double nearest;
  };
  std::vector<GlobalNode> nodes;
  std::vector<std::string> curve_names;
  std::map<std::string, int> curve_index;
  NodeRegistry registry(tol);
  std::map<std::string, EdgeRecord> edges;
  std::vector<std::array<int, 2>> segments;
  // A model edge used twice (by two patches, or by one patch as a seam) lies inside the surface.
  std::map<std::string, int> edge_uses;
  for (const Patch& patch : model.patches)
    for (const std::string& edge : patch.curve_edge)
      if (!edge.empty()) ++edge_uses[edge];

  for (std::size_t pi = 0; pi < model.patches.size(); ++pi) {
    const Patch& patch = model.patches[pi];
    PatchWork& w = work[pi];
    core::Stopwatch patch_clock;
    clock.restart();
    const Geometry& g = w.domain.geometry();
    FixedCuts fixed;
    for (std::size_t ci = 0; ci < g.curves.size(); ++ci) {
      const std::string& edge = patch.curve_edge[ci];
      if (edge.empty()) continue;
      const Curve& c = g.curves[ci];
      if (c.pieces.size() != 1)
        throw InputError(c.where, "shared edge '" + edge + "': curve '" + c.id + "' has " + std::to_string(c.pieces.size()) +
                                      " pieces; a model edge is one piece (line, arc, circle or nurbs)");
      const NurbsCurve& piece = c.pieces[0];
      const std::string user = "curve '" + c.id + "' of patch '" + patch.id + "'";
      const auto it = edges.find(edge);
      if (it == edges.end()) {
        std::vector<double> t =
            cut_by_metric_length(piece, *w.field, min_segments_of(w.domain, static_cast<int>(ci)), c.where, c.id, options.max_points);
        EdgeRecord rec;
        rec.owner = user;
        rec.nodes.push_back(w.gs->point(piece.start()));
        for (double tk : t) rec.nodes.push_back(w.gs->point(piece.point(tk)));
        rec.nodes.push_back(w.gs->point(piece.end()));
        edges.emplace(edge, std::move(rec));
        fixed[{static_cast<int>(ci), 0}] = std::move(t);
      } else {
        fixed[{static_cast<int>(ci), 0}] = project_edge(piece, *w.gs, it->second, tol, edge, user, c.where);
      }
    }
    BoundaryNodes boundary = discretize_boundary(w.domain, *w.field, &fixed, options.max_points);
    pass.times.add("boundary", clock.seconds());
    std::vector<bool> crack_curve(g.curves.size(), false);
    for (const CurveUse& u : g.cracks) crack_curve[u.curve] = true;

    detail::PassResult r = detail::fill_domain(std::move(boundary), w.domain.bounds(), w.domain.size(), *w.field, options);
    for (const auto& [name, sec] : r.pass.times.phases) pass.times.add(name, sec);
    pass.offset_created += r.pass.offset_created;
    pass.deleted += r.pass.deleted;
    pass.inserted += r.pass.inserted;
    pass.insertion_passes = std::max(pass.insertion_passes, r.pass.insertion_passes);
    pass.smoothing_moves += r.pass.smoothing_moves;

    // Into the model: shared boundary nodes found again by position, the rest appended.
    const core::PointCloud& local = r.cloud;
    std::vector<int> global(local.size(), -1);
    const PoleMap* pole = patch.pole ? static_cast<const PoleMap*>(w.gs.get()) : nullptr;
    for (std::size_t i = 0; i < local.size(); ++i) {
      const Vec2 uv = pole ? pole->to_base(local.uv[i]) : local.uv[i];
      const Vec3 x = patch.surface->point(uv);
      const int lc = local.curve[i];
      const bool shareable = local.kind[i] != NodeKind::Interior && !(lc >= 0 && crack_curve[lc]);
      if (shareable) {
        const int found = registry.find(x);
        if (found >= 0) {
          global[i] = found;
          // A node of an earlier patch: where this patch's normal is not the same line, the
          // model edge is a fold there (PointCloud::fold_normal).
          GlobalNode& shared = nodes[static_cast<std::size_t>(found)];
          const Vec3 here = unit_normal(*patch.surface, uv);
          if (shared.patch != static_cast<int>(pi) && shared.fold_normal.isZero() && shared.surface_normal.cross(here).norm() > kFoldSine) {
            shared.fold_normal = here;
            shared.fold_patch = static_cast<int>(pi);
          }
          continue;
        }
      }
      GlobalNode n;
      n.kind = local.kind[i];
      n.uv = uv;
      n.x = x;
      n.patch = static_cast<int>(pi);
      auto model_curve = [&](int local_curve) {
        if (local_curve < 0) return std::string();
        const std::string& edge = patch.curve_edge[local_curve];
        return edge.empty() ? patch.id + "." + g.curves[local_curve].id : edge;
      };
      n.curve = -1;
      if (lc >= 0) {
        auto [it, added] = curve_index.emplace(model_curve(lc), static_cast<int>(curve_names.size()));
        if (added) curve_names.push_back(it->first);
        n.curve = it->second;
      }
      // Named once every node's own curve is (a joint's earlier curve, resolved below).
      n.curve_prev_name = model_curve(local.curve_prev[i]);
      n.normal = local.normal[i];
      n.metric = local.metric[i];
      if (pole) {
        const SurfaceFrame f = patch.surface->frame(uv);
        n.metric = pull_back(metric->at(f.r), f);
        const Eigen::Matrix2d j = pole->jacobian(local.uv[i]);
        if (std::abs(j.determinant()) > 1e-12 * j.squaredNorm()) {
          const Vec2 nu = j.inverse().transpose() * local.normal[i];
          n.normal = nu.norm() > 0.0 ? Vec2(nu.normalized()) : Vec2::Zero();
        } else {
          n.normal = Vec2::Zero();
        }
      }
      n.surface_normal = unit_normal(*patch.surface, uv);
      n.metric3 = metric->at(x);
      n.alpha = r.quality.alpha[i];
      n.nc = r.quality.nc[i];
      n.nearest = r.quality.nearest[i];
      global[i] = static_cast<int>(nodes.size());
      if (shareable) registry.add(x, global[i]);
      nodes.push_back(n);
    }
    for (const auto& s : r.boundary) segments.push_back({global[s.node0], global[s.node1]});

    PatchReport report;
    report.id = patch.id;
    report.nodes = local.size();
    report.interior = local.count(NodeKind::Interior);
    report.quality = r.pass.quality;
    report.seconds = patch_clock.seconds();
    out.patches.push_back(std::move(report));
    clock.restart();
  }

  // 3. Numbered control, boundary, interior (stable within each kind).
  std::vector<int> order(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return static_cast<int>(nodes[a].kind) < static_cast<int>(nodes[b].kind); });
  std::vector<int> new_id(nodes.size());
  core::PointCloud& cloud = out.cloud;
  cloud.reserve(nodes.size());
  cloud.curve_names = curve_names;
  for (const Patch& p : model.patches) cloud.patch_names.push_back(p.id);
  out.quality.r = options.measure_r;
  for (int id : order) {
    const GlobalNode& n = nodes[id];
    new_id[id] = cloud.add(n.uv, n.x, n.kind, n.curve, n.normal, n.metric);
    if (!n.curve_prev_name.empty()) {
      auto [it, added] = curve_index.emplace(n.curve_prev_name, static_cast<int>(cloud.curve_names.size()));
      if (added) cloud.curve_names.push_back(it->first);
      cloud.curve_prev[new_id[id]] = it->second;
    }
    cloud.patch.push_back(n.patch);
    cloud.surface_normal.push_back(n.surface_normal);
    cloud.fold_normal.push_back(n.fold_normal);
    cloud.fold_patch.push_back(n.fold_patch);
    cloud.metric3.push_back(n.metric3);
    out.quality.alpha.push_back(n.alpha);
    out.quality.nc.push_back(n.nc);
    out.quality.nearest.push_back(n.nearest);
  }
  for (const std::string& name : cloud.curve_names) {
    const auto it = edge_uses.find(name);
    cloud.curve_inside.push_back(it != edge_uses.end() && it->second >= 2 ? 1 : 0);
  }
  for (auto& s : segments) {
    s = {new_id[s[0]], new_id[s[1]]};
    cloud.segments.push_back(s);
  }
  out.edges3d = std::move(segments);

  pass.control = cloud.count(NodeKind::Control);
  pass.boundary = cloud.count(NodeKind::Boundary);
  pass.interior = cloud.count(NodeKind::Interior);
  pass.quality = summarize_quality(cloud, out.quality);
  out.summary.passes.push_back(std::move(pass));
  out.summary.seconds = total.seconds();
  return out;
}

}  // namespace mfp::generator
