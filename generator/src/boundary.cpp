#include "mfp/generator/boundary.hpp"

#include "mfp/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace mfp::generator {

using core::Metric2;
using core::NodeKind;

namespace {
constexpr double kGauss = 0.57735026918962576451;  // 1/sqrt(3)
constexpr double kCrackOffset = 1e-4;              // metric units off the crack line
constexpr int kMaxSplits = 256;                    // bisections of one sub-interval of a length table

double integrand(const NurbsCurve& curve, const core::MetricField& field, double t) {
  Vec2 c, d1;
  curve.evaluate(t, c, d1);
  return field.at(c).length(d1);
}

double gauss2(const NurbsCurve& curve, const core::MetricField& field, double a, double b) {
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  return half * (integrand(curve, field, mid - half * kGauss) + integrand(curve, field, mid + half * kGauss));
}
}  // namespace

double metric_length(const NurbsCurve& curve, const core::MetricField& field, double t0, double t1, int n) {
  double s = 0.0;
  for (int k = 0; k < n; ++k) s += gauss2(curve, field, t0 + (t1 - t0) * k / n, t0 + (t1 - t0) * (k + 1) / n);
  return s;
}

MetricLengthTable::MetricLengthTable(const NurbsCurve& curve, const core::MetricField& field, double samples_per_unit) {
  const std::vector<double> br = curve.breaks();
  t_.push_back(br.front());
  s_.push_back(0.0);
  for (std::size_t k = 0; k + 1 < br.size(); ++k) {
    const double a = br[k], b = br[k + 1];
    const double rough = metric_length(curve, field, a, b, 8);
    const int n = static_cast<int>(std::clamp(std::ceil(rough * samples_per_unit), 8.0, 2.0e5));
    for (int i = 0; i < n; ++i) {
      const double t0 = a + (b - a) * i / n, t1 = a + (b - a) * (i + 1) / n;
      int budget = kMaxSplits;
      append(curve, field, t0, i + 1 == n ? b : t1, gauss2(curve, field, t0, t1), 0, budget);
    }
  }
}

// The sub-interval [t0, t1] whose two-point Gauss length is `whole`: kept when the rule on
// its two halves agrees within kTolerance metric units, else bisected. A metric that varies on a
// scale far below the sampling (the fine spacing next to a refined corner, which the uniform
// sub-intervals and their Gauss points straddle) then gets its length, and so its boundary
// nodes; where the metric is resolved the table is the uniform one.
// Each uniform sub-interval is split at most `budget` (kMaxSplits) times, so that a metric
// that never settles (noise at every scale) costs a bounded multiple of the uniform table;
// a refined corner takes about two splits per halving of the scale. A non-finite length is
// kept as it is (the caller refuses it).
void MetricLengthTable::append(const NurbsCurve& curve, const core::MetricField& field, double t0, double t1, double whole, int depth,
                               int& budget) {
  constexpr double kTolerance = 0.01;
  constexpr int kMaxDepth = 48;
  const double mid = 0.5 * (t0 + t1);
  const double left = gauss2(curve, field, t0, mid), right = gauss2(curve, field, mid, t1);
  const double change = std::abs(left + right - whole);
  if (depth >= kMaxDepth || budget <= 0 || !(mid > t0 && mid < t1) || !std::isfinite(change) || change <= kTolerance) {
    s_.push_back(s_.back() + whole);
    t_.push_back(t1);
    return;
  }
  --budget;
  append(curve, field, t0, mid, left, depth + 1, budget);
  append(curve, field, mid, t1, right, depth + 1, budget);
}

double MetricLengthTable::parameter_at(double s) const {
  if (s <= 0.0) return t_.front();
  if (s >= s_.back()) return t_.back();
  const auto it = std::upper_bound(s_.begin(), s_.end(), s);
  const std::size_t i = static_cast<std::size_t>(it - s_.begin());  // s_[i-1] <= s < s_[i]
  const double f = (s - s_[i - 1]) / (s_[i] - s_[i - 1]);
  return t_[i - 1] + f * (t_[i] - t_[i - 1]);
}

namespace {

Vec2 right_normal(const Vec2& d) {
  const Vec2 n(d.y(), -d.x());
  const double len = n.norm();
  return len > 0.0 ? Vec2(n / len) : Vec2::Zero();
}

struct Node {
  Vec2 p;
  NodeKind kind;
  int curve;
  Vec2 tangent;  // traversal tangent for boundary nodes (zero for control nodes)
};

}  // namespace

std::vector<double> cut_by_metric_length(const NurbsCurve& c, const core::MetricField& field, int min_segments,
                                         const core::SourceRef& where, const std::string& name, std::size_t max_segments) {
  const MetricLengthTable table(c, field);
  const double total = table.total();
  if (!std::isfinite(total)) throw core::InputError(where, "the metric length of curve '" + name + "' is not finite");
  if (total > static_cast<double>(max_segments)) {
    std::ostringstream msg;
    msg << "curve '" << name << "' alone needs about " << std::llround(total)
        << " boundary nodes (its metric length), more than generator.max_points = " << max_segments;
    throw core::InputError({"", 0, 0, "generator.max_points"}, msg.str());
  }
  const long n = std::max<long>(min_segments, std::lround(total));
  std::vector<double> t;
  for (long k = 1; k < n; ++k) t.push_back(table.parameter_at(total * static_cast<double>(k) / static_cast<double>(n)));
  return t;
}

BoundaryNodes discretize_boundary(const Domain& domain, const core::MetricField& field, const FixedCuts* fixed, std::size_t max_nodes) {
  const Geometry& g = domain.geometry();
  BoundaryNodes out;
  out.cloud.curve_names.reserve(g.curves.size());
  for (const auto& c : g.curves) out.cloud.curve_names.push_back(c.id);

  // 1. Node counts and parameters for every piece, discretised once in its own direction.
  struct Cut {
    std::vector<double> t;  // interior parameters, increasing
  };
  std::map<std::pair<int, int>, Cut> cuts;
  auto cut_piece = [&](const PieceUse& u, int min_segments) {
    const NurbsCurve& c = domain.curve_of(u);
    Cut cut;
    const auto given = fixed != nullptr ? fixed->find({u.curve, u.piece}) : FixedCuts::const_iterator();
    if (fixed != nullptr && given != fixed->end()) cut.t = given->second;
    else cut.t = cut_by_metric_length(c, field, min_segments, g.curves[u.curve].where, g.curves[u.curve].id, max_nodes);
    BoundaryNodes::PieceCut pc{u.curve, u.piece, {c.t_min()}};
    pc.t.insert(pc.t.end(), cut.t.begin(), cut.t.end());
    pc.t.push_back(c.t_max());
    out.cuts.push_back(std::move(pc));
    cuts[{u.curve, u.piece}] = std::move(cut);
  };
  for (const DomainLoop& loop : domain.loops()) {
    // A loop needs three segments at least.
    const bool single = loop.pieces.size() == 1;
    const int min_each = single ? 3 : (loop.pieces.size() == 2 ? 2 : 1);
    for (const PieceUse& u : loop.pieces) cut_piece(u, min_each);
  }
  for (const DomainCrack& crack : domain.cracks())
    for (const PieceUse& u : crack.pieces) cut_piece(u, crack.pieces.size() == 1 ? 2 : 1);

  // 2. Nodes: control nodes first, then boundary nodes.
  std::vector<Node> control, boundary;
  std::map<std::pair<int, int>, int> joint_node;  // (loop, piece) -> control index
  for (std::size_t li = 0; li < domain.loops().size(); ++li) {
    const DomainLoop& loop = domain.loops()[li];
    for (std::size_t k = 0; k < loop.pieces.size(); ++k) {
      joint_node[{static_cast<int>(li), static_cast<int>(k)}] = static_cast<int>(control.size());
      control.push_back({domain.start_of(loop.pieces[k]), NodeKind::Control, loop.pieces[k].curve, Vec2::Zero()});
    }
  }
  // Sequences are built with control indices encoded as -(index + 1), boundary as index.
  auto emit_piece = [&](const PieceUse& u, std::vector<int>& seq, bool perturb) {
    const NurbsCurve& c = domain.curve_of(u);
    std::vector<double> ts = cuts.at({u.curve, u.piece}).t;
    if (u.reversed) std::reverse(ts.begin(), ts.end());
    for (double t : ts) {
      Vec2 p, d1;
      c.evaluate(t, p, d1);
      const Vec2 tangent = u.reversed ? Vec2(-d1) : d1;
      if (perturb) {
        const Vec2 left(-tangent.y(), tangent.x());
        p += kCrackOffset / field.at(p).length(left) * left;
      }
      seq.push_back(static_cast<int>(boundary.size()));
      boundary.push_back({p, NodeKind::Boundary, u.curve, tangent});
    }
  };
  auto encode_control = [](int index) { return -(index + 1); };

  std::vector<std::vector<int>> crack_seq(domain.cracks().size());
  for (std::size_t ci = 0; ci < domain.cracks().size(); ++ci) {
    const DomainCrack& crack = domain.cracks()[ci];
    const int n = static_cast<int>(crack.pieces.size());
    // Joints: 0 = first end, n = last end, 1..n-1 kinks (one node per side).
    int first_end;
    if (crack.attach_loop >= 0) {
      first_end = joint_node.at({crack.attach_loop, crack.attach_piece});
    } else {
      first_end = static_cast<int>(control.size());
      control.push_back({domain.start_of(crack.pieces.front()), NodeKind::Control, crack.curve, Vec2::Zero()});
    }
    const int last_end = static_cast<int>(control.size());
    control.push_back({domain.end_of(crack.pieces.back()), NodeKind::Control, crack.curve, Vec2::Zero()});
    std::vector<int> kink_a(n, -1), kink_b(n, -1);
    for (int k = 1; k < n; ++k) {
      const Vec2 p = domain.start_of(crack.pieces[k]);
      Vec2 c0, d0, c1, d1;
      const NurbsCurve& before = domain.curve_of(crack.pieces[k - 1]);
      const NurbsCurve& after = domain.curve_of(crack.pieces[k]);
      before.evaluate(crack.pieces[k - 1].reversed ? before.t_min() : before.t_max(), c0, d0);
      after.evaluate(crack.pieces[k].reversed ? after.t_max() : after.t_min(), c1, d1);
      if (crack.pieces[k - 1].reversed) d0 = -d0;
      if (crack.pieces[k].reversed) d1 = -d1;
      const Vec2 t = d0.normalized() + d1.normalized();
      const Vec2 left(-t.y(), t.x());
      const Metric2 m = field.at(p);
      kink_a[k] = static_cast<int>(control.size());
      control.push_back({p + kCrackOffset / m.length(left) * left, NodeKind::Control, crack.curve, Vec2::Zero()});
      kink_b[k] = static_cast<int>(control.size());
      control.push_back({p - kCrackOffset / m.length(left) * left, NodeKind::Control, crack.curve, Vec2::Zero()});
    }
    std::vector<int>& seq = crack_seq[ci];
    // Side A, first end to last end.
    for (int k = 0; k < n; ++k) {
      if (k > 0) seq.push_back(encode_control(kink_a[k]));
      emit_piece(crack.pieces[k], seq, true);
    }
    seq.push_back(encode_control(last_end));
    // Side B, back again.
    for (int k = n - 1; k >= 0; --k) {
      PieceUse back = crack.pieces[k];
      back.reversed = !back.reversed;
      emit_piece(back, seq, true);
      if (k > 0) seq.push_back(encode_control(kink_b[k]));
    }
    seq.push_back(encode_control(first_end));  // closes the sliver (attached: returns to the joint)
    if (crack.attach_loop < 0) {
      // An interior crack is its own loop starting at its first end.
      seq.insert(seq.begin(), encode_control(first_end));
      seq.pop_back();
    }
  }

  std::vector<std::vector<int>> loops_encoded;
  for (std::size_t li = 0; li < domain.loops().size(); ++li) {
    const DomainLoop& loop = domain.loops()[li];
    std::vector<int> seq;
    for (std::size_t k = 0; k < loop.pieces.size(); ++k) {
      seq.push_back(encode_control(joint_node.at({static_cast<int>(li), static_cast<int>(k)})));
      for (std::size_t ci = 0; ci < domain.cracks().size(); ++ci) {
        const DomainCrack& crack = domain.cracks()[ci];
        if (crack.attach_loop == static_cast<int>(li) && crack.attach_piece == static_cast<int>(k))
          seq.insert(seq.end(), crack_seq[ci].begin(), crack_seq[ci].end());
      }
      emit_piece(loop.pieces[k], seq, false);
    }
    loops_encoded.push_back(std::move(seq));
  }
  for (std::size_t ci = 0; ci < domain.cracks().size(); ++ci)
    if (domain.cracks()[ci].attach_loop < 0) loops_encoded.push_back(crack_seq[ci]);

  // 3. The cloud, numbered control first.
  const int nc = static_cast<int>(control.size());
  core::PointCloud& cloud = out.cloud;
  cloud.reserve(control.size() + boundary.size());
  auto decode = [&](int e) { return e < 0 ? -e - 1 : nc + e; };
  for (const Node& n : control) cloud.add(n.p, core::Vec3(n.p.x(), n.p.y(), 0.0), n.kind, n.curve, Vec2::Zero(), field.at(n.p));
  for (const Node& n : boundary) cloud.add(n.p, core::Vec3(n.p.x(), n.p.y(), 0.0), n.kind, n.curve, right_normal(n.tangent), field.at(n.p));

  std::vector<bool> has_normal(cloud.size(), false);
  for (const auto& enc : loops_encoded) {
    std::vector<int> ids;
    ids.reserve(enc.size());
    for (int e : enc) ids.push_back(decode(e));
    const std::size_t m = ids.size();
    for (std::size_t i = 0; i < m; ++i) {
      const int a = ids[i], b = ids[(i + 1) % m];
      out.segments.push_back({a, b, cloud.uv[a], cloud.uv[b]});
      cloud.segments.push_back({a, b});
      if (cloud.kind[a] == NodeKind::Control && !has_normal[a]) {
        const int p = ids[(i + m - 1) % m];
        // The segment p -> a belongs to p's curve (a boundary node's own curve, or, for a
        // control point, the curve that starts there).
        cloud.curve_prev[a] = cloud.curve[p];
        const Vec2& prev = cloud.uv[p];
        const Vec2& next = cloud.uv[b];
        Vec2 n = right_normal(cloud.uv[a] - prev) + right_normal(next - cloud.uv[a]);
        if (n.norm() < 1e-6) n = cloud.uv[a] - 0.5 * (prev + next);
        cloud.normal[a] = n.norm() > 0.0 ? Vec2(n.normalized()) : Vec2::Zero();
        has_normal[a] = true;
      }
    }
    out.loops.push_back(std::move(ids));
  }
  return out;
}

}  // namespace mfp::generator
