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

}  // namespace mfp::generator
