#include "mfp/generator/geometry/nurbs_curve.hpp"

#include "geometry/bspline_basis.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace mfp::generator {

std::string NurbsCurve::check(int degree, const std::vector<Vec2>& points, const std::vector<double>& weights,
                              const std::vector<double>& knots) {
  std::ostringstream out;
  const std::size_t n = points.size();
  if (degree < 1) {
    out << "degree must be >= 1 (got " << degree << ")";
  } else if (n < static_cast<std::size_t>(degree) + 1) {
    out << "a degree-" << degree << " curve needs at least " << degree + 1 << " points (got " << n << ")";
  } else if (weights.size() != n) {
    out << "needs one weight per point (" << n << " points, " << weights.size() << " weights)";
  } else {
    for (std::size_t i = 0; i < n && out.tellp() == 0; ++i) {
      if (!std::isfinite(points[i].x()) || !std::isfinite(points[i].y())) out << "point " << i << " is not finite";
      else if (!(weights[i] > 0.0) || !std::isfinite(weights[i]))
        out << "weight " << i << " must be finite and > 0 (got " << weights[i] << ")";
    }
    if (out.tellp() == 0) out << detail::check_knots(degree, n, knots);
  }
  return out.str();
}

NurbsCurve::NurbsCurve(int degree, std::vector<Vec2> points, std::vector<double> weights, std::vector<double> knots)
    : degree_(degree), points_(std::move(points)), weights_(std::move(weights)), knots_(std::move(knots)) {
  const std::string why = check(degree_, points_, weights_, knots_);
  if (!why.empty()) throw std::invalid_argument(why);
}

NurbsCurve NurbsCurve::line(const Vec2& from, const Vec2& to) { return NurbsCurve(1, {from, to}, {1.0, 1.0}, {0.0, 0.0, 1.0, 1.0}); }

NurbsCurve NurbsCurve::polyline(const std::vector<Vec2>& points) {
  if (points.size() < 2) throw std::invalid_argument("a polyline needs two points at least");
  if (points.size() == 2) return line(points[0], points[1]);
  std::vector<double> length{0.0};
  for (std::size_t i = 0; i + 1 < points.size(); ++i) length.push_back(length.back() + (points[i + 1] - points[i]).norm());
  std::vector<double> knots{0.0};
  for (double l : length) knots.push_back(l / length.back());
  knots.back() = 1.0;
  knots.push_back(1.0);
  return NurbsCurve(1, points, std::vector<double>(points.size(), 1.0), std::move(knots));
}

std::vector<NurbsCurve> polyline_pieces(std::vector<Vec2> points, bool closed, const std::vector<Vec2>& pinned) {
  const std::size_t m = points.size() - 1;  // segments
  const double threshold = kPolylineCornerDegrees * std::numbers::pi / 180.0 + 1e-9;
  auto turn = [&](std::size_t in, std::size_t out) {
    const Vec2 a = points[in + 1] - points[in], b = points[out + 1] - points[out];
    return std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)));
  };
  // corner[i]: vertex i ends a piece (the ends of an open polyline always do).
  std::vector<char> corner(m + 1, 0);
  corner[0] = corner[m] = 1;
  auto is_pinned = [&](const Vec2& v) {
    for (const Vec2& p : pinned)
      if ((v - p).norm() <= 1e-12 * std::max(1.0, p.norm())) return true;
    return false;
  };
  for (std::size_t i = 1; i < m; ++i) corner[i] = turn(i - 1, i) > threshold || is_pinned(points[i]);
  if (closed) {
    corner[0] = corner[m] = turn(m - 1, 0) > threshold || is_pinned(points[0]);
    const auto first = std::find(corner.begin(), corner.end(), 1);
    if (first == corner.end()) return {NurbsCurve::polyline(points)};  // smooth all round
    // Start at the first corner.
    const std::size_t k = static_cast<std::size_t>(first - corner.begin());
    if (k != 0) {
      std::vector<Vec2> rotated(points.begin() + static_cast<std::ptrdiff_t>(k), points.end() - 1);
      rotated.insert(rotated.end(), points.begin(), points.begin() + static_cast<std::ptrdiff_t>(k) + 1);
      std::vector<char> rc(corner.begin() + static_cast<std::ptrdiff_t>(k), corner.end() - 1);
      rc.insert(rc.end(), corner.begin(), corner.begin() + static_cast<std::ptrdiff_t>(k) + 1);
      points = std::move(rotated);
      corner = std::move(rc);
    }
  }
  std::vector<NurbsCurve> pieces;
  std::size_t start = 0;
  for (std::size_t i = 1; i <= m; ++i)
    if (corner[i]) {
      pieces.push_back(
          NurbsCurve::polyline({points.begin() + static_cast<std::ptrdiff_t>(start), points.begin() + static_cast<std::ptrdiff_t>(i) + 1}));
      start = i;
    }
  return pieces;
}

NurbsCurve NurbsCurve::circle(const Vec2& center, double radius) { return arc(center, radius, 0.0, 2.0 * std::numbers::pi); }

NurbsCurve NurbsCurve::arc(const Vec2& center, double radius, double start_angle, double end_angle) {
  const double sweep = end_angle - start_angle;
  if (!(sweep > 0.0) || !(radius > 0.0)) throw std::invalid_argument("an arc needs radius > 0 and end > start");
  // One rational quadratic span per quarter turn at most (The NURBS Book, A7.1).
  const int spans = std::max(1, static_cast<int>(std::ceil(sweep / (0.5 * std::numbers::pi) - 1e-12)));
  const double step = sweep / spans;
  const double w_mid = std::cos(0.5 * step);
  std::vector<Vec2> pts;
  std::vector<double> w;
  std::vector<double> knots{0.0, 0.0, 0.0};
  auto on_circle = [&](double a) { return Vec2(center.x() + radius * std::cos(a), center.y() + radius * std::sin(a)); };
  pts.push_back(on_circle(start_angle));
  w.push_back(1.0);
  for (int s = 0; s < spans; ++s) {
    const double a0 = start_angle + s * step;
    const double a1 = a0 + step;
    const double am = 0.5 * (a0 + a1);
    const double r_mid = radius / w_mid;
    pts.emplace_back(center.x() + r_mid * std::cos(am), center.y() + r_mid * std::sin(am));
    w.push_back(w_mid);
    pts.push_back(on_circle(a1));
    w.push_back(1.0);
    if (s + 1 < spans) {
      const double k = static_cast<double>(s + 1) / spans;
      knots.push_back(k);
      knots.push_back(k);
    }
  }
  // Close exactly: a full circle ends where it starts.
  if (std::abs(sweep - 2.0 * std::numbers::pi) < 1e-14) pts.back() = pts.front();
  knots.insert(knots.end(), {1.0, 1.0, 1.0});
  return NurbsCurve(2, std::move(pts), std::move(w), std::move(knots));
}

std::vector<double> NurbsCurve::breaks() const {
  std::vector<double> b;
  for (std::size_t i = degree_; i <= points_.size(); ++i)
    if (b.empty() || knots_[i] > b.back()) b.push_back(knots_[i]);
  return b;
}

int NurbsCurve::find_span(double t) const { return detail::find_span(knots_, static_cast<int>(points_.size()), degree_, t); }

void NurbsCurve::evaluate(double t, Vec2& c, Vec2& d1, Vec2* d2) const {
  t = std::clamp(t, t_min(), t_max());
  const int p = degree_;
  const int span = find_span(t);
  constexpr int kMaxOrder = 3;  // value, first, second derivative
  const int nd = std::min(2, p);
  std::vector<std::vector<double>> ders;
  detail::basis_derivatives(knots_, span, p, t, nd, ders);
  // Homogeneous sums A^(k) = sum N^(k) w P, w^(k) = sum N^(k) w.
  std::array<Vec2, kMaxOrder> A{Vec2::Zero(), Vec2::Zero(), Vec2::Zero()};
  std::array<double, kMaxOrder> W{0.0, 0.0, 0.0};
  for (int k = 0; k <= nd; ++k) {
    for (int j = 0; j <= p; ++j) {
      const int i = span - p + j;
      A[k] += ders[k][j] * weights_[i] * points_[i];
      W[k] += ders[k][j] * weights_[i];
    }
  }
  c = A[0] / W[0];
  d1 = (A[1] - W[1] * c) / W[0];
  if (d2 != nullptr) *d2 = (A[2] - 2.0 * W[1] * d1 - W[2] * c) / W[0];
}

Vec2 NurbsCurve::point(double t) const {
  Vec2 c, d1;
  evaluate(t, c, d1);
  return c;
}

}  // namespace mfp::generator
