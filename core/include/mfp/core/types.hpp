// Basic geometric value types shared by every module.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products of Vec3

#include <algorithm>
#include <limits>

namespace mfp::core {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

// 2D cross product (the z component of a x b).
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Axis-aligned box in parametric space.
struct Box2 {
  Vec2 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Vec2 hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};

  static Box2 around(const Vec2& center, double half_x, double half_y) {
    Box2 b;
    b.lo = Vec2(center.x() - half_x, center.y() - half_y);
    b.hi = Vec2(center.x() + half_x, center.y() + half_y);
    return b;
  }
  void extend(const Vec2& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void extend(const Box2& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  bool empty() const { return !(lo.x() <= hi.x() && lo.y() <= hi.y()); }
  bool contains(const Vec2& p) const { return p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y(); }
  bool overlaps(const Box2& b) const { return !(b.lo.x() > hi.x() || b.hi.x() < lo.x() || b.lo.y() > hi.y() || b.hi.y() < lo.y()); }
  Vec2 size() const { return hi - lo; }
  double diagonal() const { return empty() ? 0.0 : (hi - lo).norm(); }
  Box2 inflated(double margin) const {
    Box2 b = *this;
    b.lo.array() -= margin;
    b.hi.array() += margin;
    return b;
  }
};

// The circumcentre of the triangle (0, u, v), i.e. of a triangle relative to its first
// vertex; not finite when u and v are collinear.
inline Vec2 circumcentre_offset(const Vec2& u, const Vec2& v) {
  const double cross = u.x() * v.y() - u.y() * v.x();
  return Vec2(v.y() * u.squaredNorm() - u.y() * v.squaredNorm(), u.x() * v.squaredNorm() - v.x() * u.squaredNorm()) / (2.0 * cross);
}

}  // namespace mfp::core
