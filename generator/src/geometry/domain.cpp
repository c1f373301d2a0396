#include "mfp/generator/geometry/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace mfp::generator {

using core::InputError;
using core::SourceRef;

int Geometry::find_curve(const std::string& id) const {
  for (std::size_t i = 0; i < curves.size(); ++i)
    if (curves[i].id == id) return static_cast<int>(i);
  return -1;
}

std::vector<Vec2> sample_piece(const NurbsCurve& curve) {
  const std::vector<double> br = curve.breaks();
  std::vector<Vec2> pts;
  if (curve.degree() == 1) return curve.points();  // a line or a polyline: exact
  const int per_span = std::clamp(16 * curve.degree(), 16, 64);
  for (std::size_t s = 0; s + 1 < br.size(); ++s)
    for (int k = 0; k < per_span; ++k) pts.push_back(curve.point(br[s] + (br[s + 1] - br[s]) * k / per_span));
  pts.push_back(curve.end());
  return pts;
}

Vec2 Domain::start_of(const PieceUse& u) const {
  const NurbsCurve& c = curve_of(u);
  return u.reversed ? c.end() : c.start();
}

Vec2 Domain::end_of(const PieceUse& u) const {
  const NurbsCurve& c = curve_of(u);
  return u.reversed ? c.start() : c.end();
}

namespace {

std::string fmt_point(const Vec2& p) {
  std::ostringstream out;
  out.precision(10);
  out << '(' << p.x() << ", " << p.y() << ')';
  return out.str();
}

std::vector<PieceUse> pieces_of(const Geometry& g, const CurveUse& use) {
  std::vector<PieceUse> out;
  const int n = static_cast<int>(g.curves[use.curve].pieces.size());
  for (int k = 0; k < n; ++k) out.push_back({use.curve, use.reversed ? n - 1 - k : k, use.reversed});
  return out;
}

double signed_area(const std::vector<Vec2>& polygon) {
  double a = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) a += core::cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  return 0.5 * a;
}

// A sampled polyline of a chain with its joints shared by id.
struct Sampled {
  std::vector<Vec2> points;  // polygon (closed loop: last point not repeated)
  std::vector<int> ids;
  std::vector<int> curve_of;  // curve of the segment starting at each point
};

}  // namespace

bool Domain::contains(const Vec2& p) const { return sampled_loops_.contains(p); }

// Domain::build() as steps on one working state: the curves (used once, not of zero
// length), the loops (closed chains), their samples, their orientation, the boundary's
// segments, the cracks, then the checks (no crossings, holes inside the outer loop and
// not inside one another, cracks inside the domain).
class DomainBuilder {
 public:
  explicit DomainBuilder(Geometry geometry) {
    d.geometry_ = std::move(geometry);
    if (g().loops.empty()) throw InputError(g().where.child("loops"), "at least one loop (the outer boundary) is required");
  }

  Domain build() {
    check_curves();
    build_loops();
    sample_loops();
    orient_loops();
    collect_loop_segments();
    add_cracks();
    check_crossings();
    check_holes();
    check_cracks_inside();
    return std::move(d);
  }

 private:
  const Geometry& g() const { return d.geometry_; }

  void check_curves() {
    const Geometry& g = this->g();
    // Curves used at most once, and not of zero length.
    auto mark_used = [&](const CurveUse& u) {
      if (used.count(u.curve) != 0)
        throw InputError(u.where, "curve '" + g.curves[u.curve].id + "' is used more than once in loops and cracks");
      used[u.curve] = &u.where;
    };
    for (const auto& loop : g.loops)
      for (const auto& u : loop) mark_used(u);
    for (const auto& u : g.cracks) mark_used(u);

    // Coordinates beyond 1e150 in magnitude overflow the squared distances (norms, metric
    // lengths), which would make every length infinite.
    constexpr double kLargest = 1e150;
    for (const auto& [ci, where] : used) {
      for (const auto& piece : g.curves[ci].pieces)
        for (const Vec2& p : sample_piece(piece)) {
          if (!(std::abs(p.x()) <= kLargest && std::abs(p.y()) <= kLargest)) {
            std::ostringstream msg;
            msg << "curve '" << g.curves[ci].id << "' reaches (" << p.x() << ", " << p.y()
                << "): coordinates beyond 1e150 in magnitude are not supported (squared distances overflow); scale the geometry";
            throw InputError(g.curves[ci].where, msg.str());
          }
          d.bounds_.extend(p);
        }
    }
    tol = d.tolerance();
    for (const auto& [ci, where] : used) {
      const Curve& c = g.curves[ci];
      for (std::size_t k = 0; k < c.pieces.size(); ++k) {
        const auto pts = sample_piece(c.pieces[k]);
        double len = 0.0;
        for (std::size_t i = 0; i + 1 < pts.size(); ++i) len += (pts[i + 1] - pts[i]).norm();
        if (!(len > tol) || !(d.size() > 0.0))
          throw InputError(c.where, "curve '" + c.id + "' has zero length" +
                                        (c.pieces.size() > 1 ? " (piece " + std::to_string(k) + ")" : std::string()));
      }
    }
  }

  void build_loops() {
    const Geometry& g = this->g();
    // Loops: closed chains.
    for (std::size_t li = 0; li < g.loops.size(); ++li) {
      const SourceRef& where = li < g.loop_refs.size() ? g.loop_refs[li] : g.where;
      if (g.loops[li].empty()) throw InputError(where, "a loop needs at least one curve");
      DomainLoop loop;
      for (const auto& u : g.loops[li]) {
        const auto ps = pieces_of(g, u);
        loop.pieces.insert(loop.pieces.end(), ps.begin(), ps.end());
      }
      for (std::size_t k = 0; k < loop.pieces.size(); ++k) {
        const PieceUse& a = loop.pieces[k];
        const PieceUse& b = loop.pieces[(k + 1) % loop.pieces.size()];
        const Vec2 pa = d.end_of(a), pb = d.start_of(b);
        const double gap = (pa - pb).norm();
        if (gap > tol) {
          std::ostringstream msg;
          msg << "loop is not closed: curve '" << g.curves[a.curve].id << "' ends at " << fmt_point(pa) << " but ";
          if (loop.pieces.size() == 1 || (a.curve == b.curve && k + 1 == loop.pieces.size() && g.loops[li].size() == 1))
            msg << "the loop returns to its start " << fmt_point(pb);
          else msg << "curve '" << g.curves[b.curve].id << "' starts at " << fmt_point(pb);
          msg << " (gap " << gap << ")";
          throw InputError(where, msg.str());
        }
      }
      d.loops_.push_back(std::move(loop));
    }
  }

  void sample_loops() {
    // Sample every loop and crack; joints share one id so that touching there is allowed.
    for (const DomainLoop& loop : d.loops_) {
      Sampled s;
      const int first_joint = next_id;
      for (std::size_t k = 0; k < loop.pieces.size(); ++k) {
        auto pts = sample_piece(d.curve_of(loop.pieces[k]));
        if (loop.pieces[k].reversed) std::reverse(pts.begin(), pts.end());
        for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
          s.points.push_back(pts[i]);
          s.ids.push_back(next_id++);
          s.curve_of.push_back(loop.pieces[k].curve);
        }
      }
      (void)first_joint;
      loop_samples.push_back(std::move(s));
    }
  }

  void orient_loops() {
    // Orientation: outer counter-clockwise, holes clockwise.
    for (std::size_t li = 0; li < d.loops_.size(); ++li) {
      const double area = signed_area(loop_samples[li].points);
      const bool want_ccw = li == 0;
      if ((area > 0.0) != want_ccw) {
        auto& pieces = d.loops_[li].pieces;
        std::reverse(pieces.begin(), pieces.end());
        for (auto& p : pieces) p.reversed = !p.reversed;
        Sampled& s = loop_samples[li];
        // Reverse the polygon, keeping each segment's curve.
        std::vector<int> reversed_curves(s.curve_of.rbegin(), s.curve_of.rend());
        std::reverse(s.points.begin(), s.points.end());
        std::reverse(s.ids.begin(), s.ids.end());
        // After reversal, the segment starting at point i was the segment ending there.
        std::rotate(s.points.begin(), s.points.end() - 1, s.points.end());
        std::rotate(s.ids.begin(), s.ids.end() - 1, s.ids.end());
        s.curve_of = reversed_curves;
      }
      d.area_ += (li == 0 ? 1.0 : -1.0) * std::abs(area);
    }
  }

  void collect_loop_segments() {
    // Segments of every loop, then intersections.
    for (std::size_t li = 0; li < loop_samples.size(); ++li) {
      const Sampled& s = loop_samples[li];
      for (std::size_t i = 0; i < s.points.size(); ++i) {
        const std::size_t j = (i + 1) % s.points.size();
        segs.push_back({s.ids[i], s.ids[j], s.points[i], s.points[j]});
        seg_curve.push_back(s.curve_of[i]);
        seg_loop.push_back(static_cast<int>(li));
      }
    }
    loop_segment_count = segs.size();
  }

  void add_cracks() {
    const Geometry& g = this->g();
    // Cracks: oriented to start at a loop control point when they touch one.
    for (const CurveUse& u : g.cracks) {
      DomainCrack crack;
      crack.curve = u.curve;
      crack.pieces = pieces_of(g, u);
      auto find_joint = [&](const Vec2& p, int& loop_index, int& piece_index) {
        for (std::size_t li = 0; li < d.loops_.size(); ++li)
          for (std::size_t k = 0; k < d.loops_[li].pieces.size(); ++k)
            if ((d.start_of(d.loops_[li].pieces[k]) - p).norm() <= tol) {
              loop_index = static_cast<int>(li);
              piece_index = static_cast<int>(k);
              return true;
            }
        return false;
      };
      int l0 = -1, k0 = -1, l1 = -1, k1 = -1;
      const bool at_start = find_joint(d.start_of(crack.pieces.front()), l0, k0);
      const bool at_end = find_joint(d.end_of(crack.pieces.back()), l1, k1);
      if (at_start && at_end)
        throw InputError(u.where,
                         "crack '" + g.curves[u.curve].id + "' touches the boundary at both ends; split the domain with loops instead");
      if (at_end) {
        std::reverse(crack.pieces.begin(), crack.pieces.end());
        for (auto& p : crack.pieces) p.reversed = !p.reversed;
        l0 = l1;
        k0 = k1;
      }
      if (at_start || at_end) {
        crack.attach_loop = l0;
        crack.attach_piece = k0;
      }
      // Sample the crack; its attached end shares the loop's joint id.
      int joint_id = -1;
      Vec2 joint_point = Vec2::Zero();
      if (crack.attach_loop >= 0) {
        // The loop's joint sample: the first sample of that piece.
        const Sampled& s = loop_samples[crack.attach_loop];
        const Vec2 target = d.start_of(d.loops_[crack.attach_loop].pieces[crack.attach_piece]);
        for (std::size_t i = 0; i < s.points.size(); ++i)
          if (s.points[i] == target) {
            joint_id = s.ids[i];
            joint_point = s.points[i];
          }
      }
      std::vector<Vec2> pts;
      for (const PieceUse& p : crack.pieces) {
        auto ps = sample_piece(d.curve_of(p));
        if (p.reversed) std::reverse(ps.begin(), ps.end());
        if (!pts.empty()) ps.erase(ps.begin());
        pts.insert(pts.end(), ps.begin(), ps.end());
      }
      std::vector<int> ids(pts.size());
      for (auto& id : ids) id = next_id++;
      if (joint_id >= 0) {
        ids.front() = joint_id;
        pts.front() = joint_point;
      }
      for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        segs.push_back({ids[i], ids[i + 1], pts[i], pts[i + 1]});
        seg_curve.push_back(u.curve);
        seg_loop.push_back(-1);
      }
      d.cracks_.push_back(std::move(crack));
    }
  }

  void check_crossings() {
    const Geometry& g = this->g();
    d.sampled_ = core::SegmentIndex(segs);
    for (std::size_t i = 0; i < segs.size(); ++i) {
      const auto& s = segs[i];
      const int hit = d.sampled_.find_crossing(s.p0, s.p1, s.node0, s.node1);
      if (hit < 0 || hit == static_cast<int>(i)) continue;
      const std::string a = g.curves[seg_curve[i]].id, b = g.curves[seg_curve[hit]].id;
      const std::string where_text = " near " + fmt_point(0.5 * (s.p0 + s.p1));
      const int la = seg_loop[i], lb = seg_loop[hit];
      auto loop_ref = [&](int l) -> const SourceRef& {
        return l >= 0 && l < static_cast<int>(g.loop_refs.size()) ? g.loop_refs[l] : g.where;
      };
      if (la >= 0 && la == lb)
        throw InputError(loop_ref(la), "loop intersects itself: curve '" + a + "' meets curve '" + b + "'" + where_text);
      if (la >= 0 && lb >= 0) {
        const int hole = std::max(la, lb), other = std::min(la, lb);
        const std::string what = other == 0 ? "the outer loop" : "the hole loops[" + std::to_string(other) + "]";
        throw InputError(loop_ref(hole), "hole crosses " + what + ": curve '" + a + "' meets curve '" + b + "'" + where_text);
      }
      const std::string crack = la < 0 ? a : b, other = la < 0 ? b : a;
      throw InputError(g.curves[la < 0 ? seg_curve[i] : seg_curve[hit]].where,
                       "crack '" + crack + "' meets curve '" + other + "'" + where_text);
    }
    d.sampled_loops_ = core::SegmentIndex(std::vector<core::BoundarySegment>(segs.begin(), segs.begin() + loop_segment_count));
  }

  void check_holes() {
    const Geometry& g = this->g();
    // Holes inside the outer loop, and not inside one another.
    std::vector<core::BoundarySegment> outer_segs;
    for (std::size_t i = 0; i < loop_segment_count; ++i)
      if (seg_loop[i] == 0) outer_segs.push_back(segs[i]);
    const core::SegmentIndex outer(outer_segs);
    for (std::size_t li = 1; li < loop_samples.size(); ++li) {
      const SourceRef& where = li < g.loop_refs.size() ? g.loop_refs[li] : g.where;
      const Sampled& s = loop_samples[li];
      const Vec2 probe = 0.5 * (s.points[0] + s.points[1]);
      if (!outer.contains(probe)) throw InputError(where, "hole lies outside the outer loop");
      for (std::size_t lj = 1; lj < loop_samples.size(); ++lj) {
        if (lj == li) continue;
        std::vector<core::BoundarySegment> other;
        for (std::size_t i = 0; i < loop_segment_count; ++i)
          if (seg_loop[i] == static_cast<int>(lj)) other.push_back(segs[i]);
        if (core::SegmentIndex(other).contains(probe))
          throw InputError(where, "hole lies inside another hole (loop " + std::to_string(lj) + ")");
      }
    }
  }

  void check_cracks_inside() {
    const Geometry& g = this->g();
    // Cracks inside the domain.
    for (std::size_t ci = 0; ci < d.cracks_.size(); ++ci) {
      const DomainCrack& c = d.cracks_[ci];
      const PieceUse& p = c.pieces.back();
      const NurbsCurve& curve = d.curve_of(p);
      const Vec2 probe = curve.point(0.5 * (curve.t_min() + curve.t_max()));
      if (!d.contains(probe)) throw InputError(g.cracks[ci].where, "crack '" + g.curves[c.curve].id + "' lies outside the domain");
    }
  }

  Domain d;
  double tol = 0.0;
  std::map<int, const SourceRef*> used;  // curve -> where it is used
  int next_id = 0;                       // sample ids; joints share one
  std::vector<Sampled> loop_samples;
  std::vector<core::BoundarySegment> segs;  // loops' segments, then cracks'
  std::vector<int> seg_curve, seg_loop;     // per segment: its curve, its loop (-1 for a crack)
  std::size_t loop_segment_count = 0;
};

Domain Domain::build(Geometry geometry) { return DomainBuilder(std::move(geometry)).build(); }

}  // namespace mfp::generator
