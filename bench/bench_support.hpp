// Shared set-up of the benchmarks.
#pragma once

#include "mfp/generator/geometry/geometry.hpp"

namespace mfp::bench {

// The unit square as a validated domain (one polyline of four corners).
inline generator::Domain unit_square() {
  generator::Geometry g;
  generator::Curve c;
  c.id = "outer";
  const std::vector<core::Vec2> p{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
  for (int i = 0; i < 4; ++i) c.pieces.push_back(generator::NurbsCurve::line(p[i], p[i + 1]));
  g.curves.push_back(c);
  g.loops.push_back({{0, false, {}}});
  return generator::Domain::build(g);
}

// The unit disc (one circle).
inline generator::Domain unit_disc() {
  generator::Geometry g;
  generator::Curve c;
  c.id = "circle";
  c.pieces.push_back(generator::NurbsCurve::circle({0, 0}, 1.0));
  g.curves.push_back(c);
  g.loops.push_back({{0, false, {}}});
  return generator::Domain::build(g);
}

}  // namespace mfp::bench
