// NURBS curves in parametric space: rational B-splines of any degree with an arbitrary
// (non-decreasing) knot vector, evaluated with the basis-function derivative recurrence of
// Piegl & Tiller, "The NURBS Book", algorithms A2.1 and A2.3.
#pragma once

#include "mfp/core/types.hpp"

#include <string>
#include <vector>

namespace mfp::generator {

using core::Vec2;

class NurbsCurve {
 public:
  // Checks the definition; throws std::invalid_argument with a one-line reason.
  NurbsCurve(int degree, std::vector<Vec2> points, std::vector<double> weights, std::vector<double> knots);

  // Empty string when the data define a valid curve, else why not.
  static std::string check(int degree, const std::vector<Vec2>& points, const std::vector<double>& weights,
                           const std::vector<double>& knots);

  // Exact constructions (rational quadratic where curved).
  static NurbsCurve line(const Vec2& from, const Vec2& to);
  // Degree 1 through the points (at least two), the parameter in [0, 1] proportional to the
  // chord length; two points give line(from, to).
  static NurbsCurve polyline(const std::vector<Vec2>& points);
  static NurbsCurve circle(const Vec2& center, double radius);  // counter-clockwise, from angle 0
  // Arc counter-clockwise from start_angle to end_angle (radians, end > start).
  static NurbsCurve arc(const Vec2& center, double radius, double start_angle, double end_angle);

  int degree() const { return degree_; }
  const std::vector<Vec2>& points() const { return points_; }
  const std::vector<double>& weights() const { return weights_; }
  const std::vector<double>& knots() const { return knots_; }
  double t_min() const { return knots_[degree_]; }
  double t_max() const { return knots_[points_.size()]; }
  // Distinct knot values inside [t_min, t_max], both ends included.
  std::vector<double> breaks() const;

  Vec2 point(double t) const;
  // Position and first (and, when d2 != nullptr, second) derivative with respect to t.
  void evaluate(double t, Vec2& c, Vec2& d1, Vec2* d2 = nullptr) const;
  Vec2 start() const { return point(t_min()); }
  Vec2 end() const { return point(t_max()); }

 private:
  int find_span(double t) const;
  int degree_;
  std::vector<Vec2> points_;
  std::vector<double> weights_;
  std::vector<double> knots_;
};

// A polyline's vertices are geometry, not nodes: the polyline is cut into pieces only at
// its corners, the vertices where the direction turns by more than kPolylineCornerDegrees
// (and, open, at its ends); each piece is one degree-1 curve, along which the metric spaces
// the nodes. `points` has no two equal neighbours; closed: points.back() == points.front(),
// and the pieces then start at a corner when there is one. A vertex at one of the `pinned`
// points (where another curve ends) is a corner too.
inline constexpr double kPolylineCornerDegrees = 30.0;
std::vector<NurbsCurve> polyline_pieces(std::vector<Vec2> points, bool closed, const std::vector<Vec2>& pinned = {});

}  // namespace mfp::generator
