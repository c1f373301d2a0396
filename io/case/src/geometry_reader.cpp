// Reading of geometry: sections (geometry_reader.hpp).
#include "geometry_reader.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <stdexcept>

namespace mfp::io::detail {

using core::InputError;
using core::Vec2;
using core::Vec3;
using generator::Curve;
using generator::CurveUse;
using generator::Geometry;
using generator::NurbsCurve;
using generator::Side;

CurveUse curve_use(const YamlReader& y, const YAML::Node& n, const std::string& key, const Geometry& g) {
  std::string id = y.string(n, key);
  CurveUse u;
  u.where = y.ref(n, key);
  if (!id.empty() && id[0] == '-') {
    u.reversed = true;
    id = id.substr(1);
  }
  u.curve = g.find_curve(id);
  if (u.curve < 0) y.fail(n, key, "no curve has the id '" + id + "'");
  return u;
}

void read_curve(const YamlReader& y, const YAML::Node& n, const std::string& key, Geometry& g, std::string* edge, int* polyline) {
  if (polyline != nullptr) *polyline = -1;
  if (!n.IsMap()) y.fail(n, key, "expected a curve {id: ..., type: ...}");
  const std::string type = y.string(y.require(n, key, "type"), key + ".type");
  Curve c;
  c.where = y.ref(n, key);
  c.id = y.string(y.require(n, key, "id"), key + ".id");
  if (c.id.empty() || c.id[0] == '-') y.fail(n["id"], key + ".id", "a curve id must not be empty or start with '-'");
  if (g.find_curve(c.id) >= 0) y.fail(n["id"], key + ".id", "the curve id '" + c.id + "' is used twice");
  if (n["edge"]) {
    if (edge == nullptr) y.fail(n["edge"], key + ".edge", "edge: names a model edge shared by surface patches; a flat domain has none");
    *edge = y.string(n["edge"], key + ".edge");
    if (edge->empty()) y.fail(n["edge"], key + ".edge", "an edge name must not be empty");
  }
  auto positive = [&](const char* k) {
    const double v = y.number(y.require(n, key, k), key + "." + k);
    if (!(v > 0.0)) y.fail(n[k], key + "." + k, std::string(k) + " must be > 0");
    return v;
  };
  try {
    if (type == "polyline") {
      y.expect_map(n, key, {"id", "type", "edge", "points", "closed"});
      auto pts = y.vec2_list(y.require(n, key, "points"), key + ".points");
      const bool closed = n["closed"] ? y.boolean(n["closed"], key + ".closed") : false;
      if (pts.size() < 2) y.fail(n["points"], key + ".points", "a polyline needs at least 2 points");
      if (closed) pts.push_back(pts.front());
      for (std::size_t i = 0; i + 1 < pts.size(); ++i)
        if (pts[i] == pts[i + 1])
          y.fail(n["points"], key + ".points",
                 "zero-length curve: points " + std::to_string(i) + " and " +
                     std::to_string((i + 1) % (closed ? pts.size() - 1 : pts.size())) + " coincide");
      if (polyline != nullptr) {
        // One line per segment for now; read_trim joins them between corners once it knows
        // every curve (a vertex where another curve ends stays a corner).
        for (std::size_t i = 0; i + 1 < pts.size(); ++i) c.pieces.push_back(NurbsCurve::line(pts[i], pts[i + 1]));
        *polyline = closed ? 1 : 0;
      } else {
        c.pieces = generator::polyline_pieces(pts, closed);
      }
    } else if (type == "line") {
      y.expect_map(n, key, {"id", "type", "edge", "from", "to"});
      const Vec2 a = y.vec2(y.require(n, key, "from"), key + ".from");
      const Vec2 b = y.vec2(y.require(n, key, "to"), key + ".to");
      if (a == b) y.fail(n, key, "zero-length curve: from and to coincide");
      c.pieces.push_back(NurbsCurve::line(a, b));
    } else if (type == "circle") {
      y.expect_map(n, key, {"id", "type", "edge", "center", "radius"});
      const Vec2 center = y.vec2(y.require(n, key, "center"), key + ".center");
      c.pieces.push_back(NurbsCurve::circle(center, positive("radius")));
    } else if (type == "arc") {
      y.expect_map(n, key, {"id", "type", "edge", "center", "radius", "start_angle", "end_angle"});
      const Vec2 center = y.vec2(y.require(n, key, "center"), key + ".center");
      const double r = positive("radius");
      const double a0 = y.number(y.require(n, key, "start_angle"), key + ".start_angle");
      const double a1 = y.number(y.require(n, key, "end_angle"), key + ".end_angle");
      if (!(a1 > a0) || a1 - a0 > 360.0)
        y.fail(n["end_angle"], key + ".end_angle", "end_angle must be greater than start_angle, by at most 360 degrees");
      c.pieces.push_back(NurbsCurve::arc(center, r, a0 * std::numbers::pi / 180.0, a1 * std::numbers::pi / 180.0));
    } else if (type == "nurbs") {
      y.expect_map(n, key, {"id", "type", "edge", "degree", "points", "weights", "knots"});
      const long long degree = y.integer(y.require(n, key, "degree"), key + ".degree");
      if (degree < 1 || degree > 20) y.fail(n["degree"], key + ".degree", "degree must be in [1, 20]");
      const int p = static_cast<int>(degree);
      auto pts = y.vec2_list(y.require(n, key, "points"), key + ".points");
      std::vector<double> w = n["weights"] ? y.number_list(n["weights"], key + ".weights") : std::vector<double>(pts.size(), 1.0);
      std::vector<double> knots;
      if (n["knots"]) {
        knots = y.number_list(n["knots"], key + ".knots");
      } else {
        // Clamped uniform knots.
        const int inner = static_cast<int>(pts.size()) - p - 1;
        for (int i = 0; i <= p; ++i) knots.push_back(0.0);
        for (int i = 1; i <= inner; ++i) knots.push_back(static_cast<double>(i) / (inner + 1));
        for (int i = 0; i <= p; ++i) knots.push_back(1.0);
      }
      const std::string why = NurbsCurve::check(p, pts, w, knots);
      if (!why.empty()) {
        const char* k = why.find("weight") != std::string::npos  ? "weights"
                        : why.find("knot") != std::string::npos  ? "knots"
                        : why.find("point") != std::string::npos ? "points"
                                                                 : "degree";
        y.fail(n[k] ? n[k] : n, key + "." + k, "inconsistent NURBS: " + why);
      }
      c.pieces.push_back(NurbsCurve(p, pts, w, knots));
    } else {
      y.fail(n["type"], key + ".type", "unknown curve type '" + type + "'; one of polyline, line, circle, arc, nurbs");
    }
  } catch (const std::invalid_argument& e) {
    y.fail(n, key, e.what());
  }
  g.curves.push_back(std::move(c));
}

void read_trim(const YamlReader& y, const YAML::Node& g, const std::string& key, Geometry& geom, std::vector<std::string>* edges,
               bool outer_given) {
  std::vector<std::pair<int, bool>> polylines;  // (curve, closed)
  if (g["curves"]) {
    const YAML::Node curves = g["curves"];
    y.expect_sequence(curves, key + ".curves");
    for (std::size_t i = 0; i < curves.size(); ++i) {
      std::string edge;
      int polyline = -1;
      read_curve(y, curves[i], YamlReader::index(key + ".curves", i), geom, edges != nullptr ? &edge : nullptr, &polyline);
      if (edges != nullptr) edges->push_back(edge);
      if (polyline >= 0) polylines.emplace_back(static_cast<int>(geom.curves.size()) - 1, polyline == 1);
    }
  } else if (!outer_given) {
    y.require(g, key, "curves");
  }
  const YAML::Node loops = g["loops"];
  if (!loops && !outer_given) y.require(g, key, "loops");
  if (loops) {
    y.expect_sequence(loops, key + ".loops");
    if (loops.size() == 0 && !outer_given) y.fail(loops, key + ".loops", "at least one loop (the outer boundary) is required");
    for (std::size_t i = 0; i < loops.size(); ++i) {
      const std::string lkey = YamlReader::index(key + ".loops", i);
      y.expect_sequence(loops[i], lkey);
      if (loops[i].size() == 0) y.fail(loops[i], lkey, "a loop needs at least one curve");
      std::vector<CurveUse> loop;
      for (std::size_t j = 0; j < loops[i].size(); ++j) loop.push_back(curve_use(y, loops[i][j], YamlReader::index(lkey, j), geom));
      geom.loops.push_back(std::move(loop));
      geom.loop_refs.push_back(y.ref(loops[i], lkey));
    }
  }
  if (g["cracks"]) {
    const YAML::Node cracks = g["cracks"];
    y.expect_sequence(cracks, key + ".cracks");
    for (std::size_t j = 0; j < cracks.size(); ++j) {
      CurveUse u = curve_use(y, cracks[j], YamlReader::index(key + ".cracks", j), geom);
      if (edges != nullptr && !(*edges)[u.curve].empty())
        y.fail(cracks[j], YamlReader::index(key + ".cracks", j), "a crack cannot be a shared edge");
      geom.cracks.push_back(u);
    }
  }
  // Polylines become pieces between their corners; a vertex where another curve ends (an
  // edge crack's foot, say) is kept as a corner.
  for (const auto& [ci, closed] : polylines) {
    std::vector<Vec2> pinned;
    for (std::size_t other = 0; other < geom.curves.size(); ++other)
      if (static_cast<int>(other) != ci && !geom.curves[other].pieces.empty())
        pinned.insert(pinned.end(), {geom.curves[other].pieces.front().start(), geom.curves[other].pieces.back().end()});
    std::vector<NurbsCurve>& pieces = geom.curves[ci].pieces;
    std::vector<Vec2> vertices{pieces.front().start()};
    for (const NurbsCurve& piece : pieces) vertices.push_back(piece.end());
    pieces = generator::polyline_pieces(std::move(vertices), closed, pinned);
  }
}

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Vec3 vec3(const YamlReader& y, const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence() || n.size() != 3) y.fail(n, key, "expected a point or vector [x, y, z]");
  return {y.number(n[0], key + "[0]"), y.number(n[1], key + "[1]"), y.number(n[2], key + "[2]")};
}

std::pair<double, double> range(const YamlReader& y, const YAML::Node& map, const std::string& key, const char* name,
                                std::pair<double, double> fallback, bool required) {
  const std::string k = key + "." + name;
  if (!map[name]) {
    if (required) y.require(map, key, name);
    return fallback;
  }
  const YAML::Node n = map[name];
  if (!n.IsSequence() || n.size() != 2) y.fail(n, k, "expected a range [from, to]");
  const double a = y.number(n[0], k + "[0]"), b = y.number(n[1], k + "[1]");
  if (!(b != a)) y.fail(n, k, "the range is empty");
  return {a, b};
}

std::vector<double> clamped_uniform_knots(int p, std::size_t n) {
  std::vector<double> knots;
  const int inner = static_cast<int>(n) - p - 1;
  for (int i = 0; i <= p; ++i) knots.push_back(0.0);
  for (int i = 1; i <= inner; ++i) knots.push_back(static_cast<double>(i) / (inner + 1));
  for (int i = 0; i <= p; ++i) knots.push_back(1.0);
  return knots;
}

generator::AxisFrame axis_frame(const YamlReader& y, const YAML::Node& n, const std::string& key) {
  const Vec3 center = n["center"] ? vec3(y, n["center"], key + ".center") : Vec3::Zero();
  const Vec3 axis = n["axis"] ? vec3(y, n["axis"], key + ".axis") : Vec3::UnitZ();
  Vec3 reference = n["reference"] ? vec3(y, n["reference"], key + ".reference") : Vec3::UnitX();
  if (!n["reference"] && std::abs(axis.normalized().dot(reference)) > 0.9) reference = Vec3::UnitY();
  try {
    return generator::AxisFrame::make(center, axis, reference);
  } catch (const std::invalid_argument& e) {
    y.fail(n["axis"] ? n["axis"] : n, key + (n["axis"] ? ".axis" : ""), e.what());
  }
}

std::shared_ptr<const generator::Surface> read_surface(const YamlReader& y, const YAML::Node& n, const std::string& key) {
  const std::string type = y.string(y.require(n, key, "type"), key + ".type");
  auto positive = [&](const char* k) {
    const double v = y.number(y.require(n, key, k), key + "." + k);
    if (!(v > 0.0) || !std::isfinite(v)) y.fail(n[k], key + "." + k, std::string(k) + " must be > 0");
    return v;
  };
  if (type == "plane") {
    y.expect_map(n, key, {"id", "type", "origin", "u_axis", "v_axis"});
    const Vec3 o = vec3(y, y.require(n, key, "origin"), key + ".origin");
    const Vec3 a = vec3(y, y.require(n, key, "u_axis"), key + ".u_axis");
    const Vec3 b = vec3(y, y.require(n, key, "v_axis"), key + ".v_axis");
    if (!(a.cross(b).norm() > 1e-12 * a.norm() * b.norm()) || !(a.norm() > 0.0))
      y.fail(n["v_axis"], key + ".v_axis", "u_axis and v_axis must be non-zero and not parallel");
    return std::make_shared<generator::PlaneSurface>(o, a, b);
  }
  if (type == "bilinear") {
    y.expect_map(n, key, {"id", "type", "corners"});
    const YAML::Node c = y.require(n, key, "corners");
    if (!c.IsSequence() || c.size() != 4) y.fail(c, key + ".corners", "expected four corners [p00, p10, p11, p01]");
    std::array<Vec3, 4> p;
    for (std::size_t i = 0; i < 4; ++i) p[i] = vec3(y, c[i], YamlReader::index(key + ".corners", i));
    return std::make_shared<generator::BilinearSurface>(p[0], p[1], p[2], p[3]);
  }
  if (type == "cylinder") {
    y.expect_map(n, key, {"id", "type", "center", "axis", "reference", "radius", "angles", "heights"});
    const generator::AxisFrame f = axis_frame(y, n, key);
    const double r = positive("radius");
    const auto [a0, a1] = range(y, n, key, "angles", {0.0, 360.0}, false);
    const auto [h0, h1] = range(y, n, key, "heights", {0.0, 1.0}, true);
    return std::make_shared<generator::CylinderSurface>(f, r, a0 * kDeg, a1 * kDeg, h0, h1);
  }
  if (type == "sphere") {
    y.expect_map(n, key, {"id", "type", "center", "axis", "reference", "radius", "longitudes", "latitudes"});
    const generator::AxisFrame f = axis_frame(y, n, key);
    const double r = positive("radius");
    const auto [l0, l1] = range(y, n, key, "longitudes", {0.0, 360.0}, false);
    const auto [b0, b1] = range(y, n, key, "latitudes", {-90.0, 90.0}, true);
    for (double b : {b0, b1})
      if (b < -90.0 || b > 90.0) y.fail(n["latitudes"], key + ".latitudes", "latitudes must lie in [-90, 90]");
    return std::make_shared<generator::SphereSurface>(f, r, l0 * kDeg, l1 * kDeg, b0 * kDeg, b1 * kDeg);
  }
  if (type == "revolution") {
    y.expect_map(n, key, {"id", "type", "center", "axis", "reference", "angles", "profile"});
    const generator::AxisFrame f = axis_frame(y, n, key);
    const auto [a0, a1] = range(y, n, key, "angles", {0.0, 360.0}, false);
    Geometry scratch;
    YAML::Node profile = y.require(n, key, "profile");
    if (profile.IsMap() && !profile["id"]) {
      profile = YAML::Clone(profile);
      profile["id"] = "profile";
    }
    read_curve(y, profile, key + ".profile", scratch, nullptr);
    if (scratch.curves[0].pieces.size() != 1)
      y.fail(n["profile"], key + ".profile", "the profile must be one piece (line, arc or nurbs), not a polyline");
    return std::make_shared<generator::RevolutionSurface>(f, scratch.curves[0].pieces[0], a0 * kDeg, a1 * kDeg);
  }
  if (type == "nurbs") {
    y.expect_map(n, key, {"id", "type", "degree", "points", "weights", "knots_u", "knots_v"});
    const YAML::Node d = y.require(n, key, "degree");
    if (!d.IsSequence() || d.size() != 2) y.fail(d, key + ".degree", "expected the degrees [p_u, p_v]");
    const long long pu = y.integer(d[0], key + ".degree[0]"), pv = y.integer(d[1], key + ".degree[1]");
    if (pu < 1 || pu > 20 || pv < 1 || pv > 20) y.fail(d, key + ".degree", "degrees must be in [1, 20]");
    const YAML::Node pts = y.require(n, key, "points");
    y.expect_sequence(pts, key + ".points");
    std::vector<std::vector<Vec3>> net;
    for (std::size_t j = 0; j < pts.size(); ++j) {
      const std::string rk = YamlReader::index(key + ".points", j);
      y.expect_sequence(pts[j], rk);
      std::vector<Vec3> row;
      for (std::size_t i = 0; i < pts[j].size(); ++i) row.push_back(vec3(y, pts[j][i], YamlReader::index(rk, i)));
      net.push_back(std::move(row));
    }
    std::vector<std::vector<double>> w;
    if (n["weights"]) {
      const YAML::Node wn = n["weights"];
      y.expect_sequence(wn, key + ".weights");
      for (std::size_t j = 0; j < wn.size(); ++j) w.push_back(y.number_list(wn[j], YamlReader::index(key + ".weights", j)));
    } else {
      for (const auto& row : net) w.emplace_back(row.size(), 1.0);
    }
    const std::size_t nu = net.empty() ? 0 : net[0].size(), nv = net.size();
    const int ipu = static_cast<int>(pu), ipv = static_cast<int>(pv);
    const std::vector<double> ku = n["knots_u"] ? y.number_list(n["knots_u"], key + ".knots_u") : clamped_uniform_knots(ipu, nu);
    const std::vector<double> kv = n["knots_v"] ? y.number_list(n["knots_v"], key + ".knots_v") : clamped_uniform_knots(ipv, nv);
    const std::string why = generator::NurbsSurface::check(ipu, ipv, net, w, ku, kv);
    if (!why.empty()) {
      const char* k = why.rfind("knots_u", 0) == 0   ? "knots_u"
                      : why.rfind("knots_v", 0) == 0 ? "knots_v"
                      : why.rfind("weights", 0) == 0 ? "weights"
                      : why.rfind("points", 0) == 0  ? "points"
                                                     : "degree";
      y.fail(n[k] ? n[k] : n, key + "." + k, "inconsistent NURBS surface: " + why);
    }
    return std::make_shared<generator::NurbsSurface>(ipu, ipv, std::move(net), std::move(w), ku, kv);
  }
  y.fail(n["type"], key + ".type", "unknown surface type '" + type + "'; one of plane, bilinear, cylinder, sphere, revolution, nurbs");
}

std::optional<Side> side_named(const std::string& s) {
  if (s == "u_min") return Side::UMin;
  if (s == "u_max") return Side::UMax;
  if (s == "v_min") return Side::VMin;
  if (s == "v_max") return Side::VMax;
  return std::nullopt;
}

// The outer loop of an untrimmed patch: the sides of its parameter box, or of the
// triangle of the secondary map, as line curves named after the sides.
void add_sides(const YamlReader& y, const YAML::Node& sides, const std::string& key, generator::Patch& patch) {
  std::map<Side, std::string> edge_of;
  if (sides) {
    if (!sides.IsMap()) y.fail(sides, key, "expected a map of sides to edge names {u_min: e1, ...}");
    for (const auto& kv : sides) {
      if (!kv.first.IsScalar()) y.fail(kv.first, key, "expected a side name (u_min, u_max, v_min, v_max)");
      const std::string name = kv.first.Scalar();
      const std::optional<Side> side = side_named(name);
      if (!side) y.fail(kv.first, key + "." + name, "unknown side '" + name + "'; one of u_min, u_max, v_min, v_max");
      if (patch.pole && *side == *patch.pole)
        y.fail(kv.first, key + "." + name, "side " + name + " is the pole: it collapses to a point and has no edge");
      edge_of[*side] = y.string(kv.second, key + "." + name);
    }
  }
  const core::Box2 box = patch.surface->parameter_box();
  const Vec2 c00 = box.lo, c10(box.hi.x(), box.lo.y()), c11 = box.hi, c01(box.lo.x(), box.hi.y());
  const std::pair<Side, std::pair<Vec2, Vec2>> square[4] = {
      {Side::VMin, {c00, c10}}, {Side::UMax, {c10, c11}}, {Side::VMax, {c11, c01}}, {Side::UMin, {c01, c00}}};
  std::vector<CurveUse> loop;
  const generator::PoleMap* pole = nullptr;
  std::shared_ptr<generator::PoleMap> map;
  if (patch.pole) map = std::make_shared<generator::PoleMap>(patch.surface, *patch.pole);
  pole = map.get();
  // In counter-clockwise order of the generation coordinates.
  std::vector<std::pair<Side, std::pair<Vec2, Vec2>>> order;
  if (pole) {
    std::vector<std::pair<Side, std::pair<Vec2, Vec2>>> tri;
    for (const auto& [side, ends] : square)
      if (side != *patch.pole) tri.push_back({side, pole->side_in_triangle(side)});
    // Base first (starts at (0,0)), then the right side (starts at (1,0)), then the left.
    std::sort(tri.begin(), tri.end(), [](const auto& a, const auto& b) {
      auto rank = [](const Vec2& p) { return p.y() == 0.0 && p.x() == 0.0 ? 0 : (p.y() == 0.0 ? 1 : 2); };
      return rank(a.second.first) < rank(b.second.first);
    });
    order = tri;
  } else {
    order.assign(std::begin(square), std::end(square));
  }
  for (const auto& [side, ends] : order) {
    Curve c;
    c.id = to_string(side);
    c.where = sides ? y.ref(sides, key) : patch.where;
    c.pieces.push_back(NurbsCurve::line(ends.first, ends.second));
    patch.trim.curves.push_back(std::move(c));
    patch.curve_edge.push_back(edge_of.count(side) ? edge_of[side] : std::string());
    loop.push_back({static_cast<int>(patch.trim.curves.size()) - 1, false, patch.trim.curves.back().where});
  }
  patch.trim.loops.push_back(std::move(loop));
  patch.trim.loop_refs.push_back(sides ? y.ref(sides, key) : patch.where);
}

}  // namespace

generator::SurfaceModel read_model(const YamlReader& y, const YAML::Node& g) {
  generator::SurfaceModel model;
  model.where = y.ref(g, "geometry");
  const YAML::Node surfaces = y.require(g, "geometry", "surfaces");
  y.expect_sequence(surfaces, "geometry.surfaces");
  std::map<std::string, std::shared_ptr<const generator::Surface>> by_id;
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    const std::string key = YamlReader::index("geometry.surfaces", i);
    const YAML::Node n = surfaces[i];
    if (!n.IsMap()) y.fail(n, key, "expected a surface {id: ..., type: ...}");
    const std::string id = y.string(y.require(n, key, "id"), key + ".id");
    if (id.empty()) y.fail(n["id"], key + ".id", "a surface id must not be empty");
    if (by_id.count(id)) y.fail(n["id"], key + ".id", "the surface id '" + id + "' is used twice");
    by_id[id] = read_surface(y, n, key);
  }
  const YAML::Node patches = y.require(g, "geometry", "patches");
  y.expect_sequence(patches, "geometry.patches");
  if (patches.size() == 0) y.fail(patches, "geometry.patches", "at least one patch is required");
  std::set<std::string> patch_ids;
  for (std::size_t i = 0; i < patches.size(); ++i) {
    const std::string key = YamlReader::index("geometry.patches", i);
    const YAML::Node n = patches[i];
    y.expect_map(n, key, {"id", "surface", "pole", "sides", "curves", "loops", "cracks"});
    generator::Patch patch;
    patch.where = y.ref(n, key);
    patch.trim.where = patch.where;
    patch.id = y.string(y.require(n, key, "id"), key + ".id");
    if (patch.id.empty() || !patch_ids.insert(patch.id).second)
      y.fail(n["id"], key + ".id", "patch ids must be unique and not empty ('" + patch.id + "')");
    const std::string sid = y.string(y.require(n, key, "surface"), key + ".surface");
    if (!by_id.count(sid)) y.fail(n["surface"], key + ".surface", "no surface has the id '" + sid + "'");
    patch.surface = by_id[sid];
    if (n["pole"]) {
      const std::string side = y.string(n["pole"], key + ".pole");
      patch.pole = side_named(side);
      if (!patch.pole) y.fail(n["pole"], key + ".pole", "unknown side '" + side + "'; one of u_min, u_max, v_min, v_max");
    }
    const bool untrimmed = n["sides"] || patch.pole;
    if (untrimmed) add_sides(y, n["sides"], key + ".sides", patch);
    const std::size_t sides_count = patch.trim.curves.size();
    read_trim(y, n, key, patch.trim, &patch.curve_edge, untrimmed);
    if (patch.pole) {
      // Holes and cracks are given in (u, v); lines map exactly into the triangle (s, t).
      const generator::PoleMap map(patch.surface, *patch.pole);
      for (std::size_t ci = sides_count; ci < patch.trim.curves.size(); ++ci) {
        Curve& c = patch.trim.curves[ci];
        std::vector<NurbsCurve> mapped;
        for (const NurbsCurve& piece : c.pieces) {
          if (piece.degree() != 1)
            throw InputError(c.where,
                             "patch '" + patch.id + "' has a pole: its curves must be lines or polylines in (u, v) (curve '" + c.id + "')");
          for (std::size_t k = 0; k + 1 < piece.points().size(); ++k)
            mapped.push_back(map.line_image(piece.points()[k], piece.points()[k + 1]));
        }
        c.pieces = std::move(mapped);
      }
    }
    model.patches.push_back(std::move(patch));
  }
  return model;
}

}  // namespace mfp::io::detail
