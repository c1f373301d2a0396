#include "mfp/generator/geometry/nurbs_curve.hpp"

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
  } else if (knots.size() != n + degree + 1) {
    out << "needs points + degree + 1 = " << n + degree + 1 << " knots (got " << knots.size() << ")";
  } else {
    for (std::size_t i = 0; i < n && out.tellp() == 0; ++i) {
      if (!std::isfinite(points[i].x()) || !std::isfinite(points[i].y())) out << "point " << i << " is not finite";
      else if (!(weights[i] > 0.0) || !std::isfinite(weights[i]))
        out << "weight " << i << " must be finite and > 0 (got " << weights[i] << ")";
    }
    for (std::size_t i = 0; i + 1 < knots.size() && out.tellp() == 0; ++i) {
      if (!std::isfinite(knots[i]) || !std::isfinite(knots[i + 1])) out << "knot " << i << " is not finite";
      else if (knots[i + 1] < knots[i]) out << "knots must be non-decreasing (knot " << i + 1 << " < knot " << i << ")";
    }
    if (out.tellp() == 0) {
      if (!(knots[n] > knots[degree])) out << "the curve's parameter range [knot p, knot n] is empty";
      // Inside the parameter range a knot may repeat at most `degree` times (continuity).
      const double t0 = knots[degree], t1 = knots[n];
      for (std::size_t i = 0; i < knots.size() && out.tellp() == 0;) {
        std::size_t j = i;
        while (j < knots.size() && knots[j] == knots[i]) ++j;
        if (knots[i] > t0 && knots[i] < t1 && j - i > static_cast<std::size_t>(degree))
          out << "inner knot " << knots[i] << " repeats " << j - i << " times, more than the degree " << degree;
        i = j;
      }
    }
  }
  return out.str();
}

NurbsCurve::NurbsCurve(int degree, std::vector<Vec2> points, std::vector<double> weights, std::vector<double> knots)
    : degree_(degree), points_(std::move(points)), weights_(std::move(weights)), knots_(std::move(knots)) {
  const std::string why = check(degree_, points_, weights_, knots_);
  if (!why.empty()) throw std::invalid_argument(why);
}

NurbsCurve NurbsCurve::line(const Vec2& from, const Vec2& to) {
  return NurbsCurve(1, {from, to}, {1.0, 1.0}, {0.0, 0.0, 1.0, 1.0});
}

NurbsCurve NurbsCurve::circle(const Vec2& center, double radius) {
  return arc(center, radius, 0.0, 2.0 * std::numbers::pi);
}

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

int NurbsCurve::find_span(double t) const {
  const int n = static_cast<int>(points_.size());
  if (t >= knots_[n]) {
    // The last non-empty span.
    int k = n - 1;
    while (k > degree_ && knots_[k] == knots_[k + 1]) --k;
    return k;
  }
  if (t <= knots_[degree_]) {
    int k = degree_;
    while (k < n - 1 && knots_[k] == knots_[k + 1]) ++k;
    return k;
  }
  const auto it = std::upper_bound(knots_.begin() + degree_, knots_.begin() + n + 1, t);
  return static_cast<int>(it - knots_.begin()) - 1;
}

void NurbsCurve::evaluate(double t, Vec2& c, Vec2& d1, Vec2* d2) const {
  t = std::clamp(t, t_min(), t_max());
  const int p = degree_;
  const int span = find_span(t);
  constexpr int kMaxOrder = 3;  // value, first, second derivative
  const int nd = std::min(2, p);
  // A2.3: ders[k][j] = k-th derivative of N_{span-p+j, p}.
  std::vector<double> left(p + 1), right(p + 1);
  std::vector<std::vector<double>> ndu(p + 1, std::vector<double>(p + 1));
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = t - knots_[span + 1 - j];
    right[j] = knots_[span + j] - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];
      const double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  std::array<std::vector<double>, kMaxOrder> ders;
  for (auto& d : ders) d.assign(p + 1, 0.0);
  for (int j = 0; j <= p; ++j) ders[0][j] = ndu[j][p];
  std::vector<std::vector<double>> a(2, std::vector<double>(p + 1));
  for (int r = 0; r <= p; ++r) {
    int s1 = 0, s2 = 1;
    a[0][0] = 1.0;
    for (int k = 1; k <= nd; ++k) {
      double d = 0.0;
      const int rk = r - k, pk = p - k;
      if (r >= k) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
        d += a[s2][k] * ndu[r][pk];
      }
      ders[k][r] = d;
      std::swap(s1, s2);
    }
  }
  for (int k = 1; k <= nd; ++k) {
    double factor = p;
    for (int i = 1; i < k; ++i) factor *= (p - i);
    for (int j = 0; j <= p; ++j) ders[k][j] *= factor;
  }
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
