// Robust geometric predicates. orient2d returns the exact sign of the determinant
// | ax - cx  ay - cy |
// | bx - cx  by - cy |
// (positive when a, b, c turn counter-clockwise): a floating-point filter with a static
// error bound, and an exact expansion-arithmetic fallback (error-free products via fma,
// error-free sums) in the manner of J. R. Shewchuk, "Adaptive precision floating-point
// arithmetic and fast robust geometric predicates", DCG 18 (1997).
#pragma once

#include "mfp/core/types.hpp"

namespace mfp::core {

// -1, 0 or +1, exact for every finite input.
int orient2d(const Vec2& a, const Vec2& b, const Vec2& c);

// True when the closed segments [p0, p1] and [q0, q1] share at least one point (exact).
bool segments_intersect(const Vec2& p0, const Vec2& p1, const Vec2& q0, const Vec2& q1);

// True when the closed segments intersect anywhere except at a shared end point: the
// segments share the end point `common` (p0 == q0 bitwise, the caller guarantees it) and
// otherwise meet only there.
bool segments_intersect_beyond_common_end(const Vec2& common, const Vec2& p1, const Vec2& q1);

}  // namespace mfp::core
