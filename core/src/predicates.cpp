#include "mfp/core/predicates.hpp"

#include <array>
#include <cmath>
#include <limits>

namespace mfp::core {
namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon() * 0.5;  // 2^-53
// Shewchuk's ccwerrboundA: |det - computed| <= bound * (|detleft| + |detright|).
constexpr double kOrientBound = (3.0 + 16.0 * kEpsilon) * kEpsilon;

// a * b = hi + lo exactly.
inline void two_product(double a, double b, double& hi, double& lo) {
  hi = a * b;
  lo = std::fma(a, b, -hi);
}

// a + b = hi + lo exactly.
inline void two_sum(double a, double b, double& hi, double& lo) {
  hi = a + b;
  const double bv = hi - a;
  const double av = hi - bv;
  lo = (a - av) + (b - bv);
}

// Sign of the exact sum of the terms, by accumulating them into a non-overlapping
// expansion (Shewchuk's Grow-Expansion), whose largest non-zero component carries the sign.
template <std::size_t N>
int exact_sign_of_sum(const std::array<double, N>& terms) {
  std::array<double, N> expansion{};
  std::size_t length = 0;
  for (double t : terms) {
    double q = t;
    std::size_t out = 0;
    for (std::size_t i = 0; i < length; ++i) {
      double hi, lo;
      two_sum(q, expansion[i], hi, lo);
      q = hi;
      if (lo != 0.0) expansion[out++] = lo;
    }
    if (q != 0.0) expansion[out++] = q;
    length = out;
  }
  for (std::size_t i = length; i-- > 0;) {
    if (expansion[i] > 0.0) return 1;
    if (expansion[i] < 0.0) return -1;
  }
  return 0;
}

int orient2d_exact(const Vec2& a, const Vec2& b, const Vec2& c) {
  // det = ax*by - ax*cy - cx*by - ay*bx + ay*cx + cy*bx, every product split exactly.
  std::array<double, 12> t{};
  two_product(a.x(), b.y(), t[0], t[1]);
  two_product(-a.x(), c.y(), t[2], t[3]);
  two_product(-c.x(), b.y(), t[4], t[5]);
  two_product(-a.y(), b.x(), t[6], t[7]);
  two_product(a.y(), c.x(), t[8], t[9]);
  two_product(c.y(), b.x(), t[10], t[11]);
  return exact_sign_of_sum(t);
}

}  // namespace

int orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double ax = a.x() - c.x(), by = b.y() - c.y(), ay = a.y() - c.y(), bx = b.x() - c.x();
  // A difference of two doubles is zero only when they are equal, so with a zero factor in
  // each product the determinant is exactly zero: the common case of points on one
  // horizontal or vertical edge, which would otherwise take the exact path below.
  if ((ax == 0.0 || by == 0.0) && (ay == 0.0 || bx == 0.0)) return 0;
  const double detleft = ax * by;
  const double detright = ay * bx;
  const double det = detleft - detright;
  const double bound = kOrientBound * (std::abs(detleft) + std::abs(detright));
  if (det > bound) return 1;
  if (-det > bound) return -1;
  return orient2d_exact(a, b, c);
}

namespace {
// c lies on the closed segment [a, b], given orient2d(a, b, c) == 0.
bool on_segment(const Vec2& a, const Vec2& b, const Vec2& c) {
  return std::min(a.x(), b.x()) <= c.x() && c.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= c.y() &&
         c.y() <= std::max(a.y(), b.y());
}
}  // namespace

bool segments_intersect(const Vec2& p0, const Vec2& p1, const Vec2& q0, const Vec2& q1) {
  const int o1 = orient2d(p0, p1, q0);
  const int o2 = orient2d(p0, p1, q1);
  const int o3 = orient2d(q0, q1, p0);
  const int o4 = orient2d(q0, q1, p1);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  if (o1 == 0 && on_segment(p0, p1, q0)) return true;
  if (o2 == 0 && on_segment(p0, p1, q1)) return true;
  if (o3 == 0 && on_segment(q0, q1, p0)) return true;
  if (o4 == 0 && on_segment(q0, q1, p1)) return true;
  return false;
}

bool segments_intersect_beyond_common_end(const Vec2& common, const Vec2& p1, const Vec2& q1) {
  // Two segments from one point meet elsewhere only when they are collinear and overlap in
  // the same direction.
  if (orient2d(common, p1, q1) != 0) return false;
  const Vec2 dp = p1 - common;
  const Vec2 dq = q1 - common;
  return dp.dot(dq) > 0.0;
}

}  // namespace mfp::core
