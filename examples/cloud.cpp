// A point cloud from a domain and a metric function: the unit square with a circular hole,
// spacing 0.01 across circles around the hole (three times that along them) near it,
// growing to 0.04 away from it.
// Prints the generator's line and the first nodes.
#include <mfp/core/metric.hpp>
#include <mfp/core/metric_field.hpp>
#include <mfp/generator/generator.hpp>
#include <mfp/generator/geometry/geometry.hpp>
#include <mfp/version.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gen = mfp::generator;
using mfp::core::Metric2;
using mfp::core::Vec2;

// Any metric function is a MetricField: M(x) at every point asked.
class AroundTheHole final : public mfp::core::MetricField {
 public:
  Metric2 at(const Vec2& p) const override {
    const Vec2 r = p - Vec2(0.5, 0.5);
    const double d = std::max(r.norm() - 0.15, 0.0);       // distance from the hole
    const double across = std::min(0.01 + 0.1 * d, 0.04);  // radial spacing
    const double along = std::min(3.0 * across, 0.04);     // along circles around the hole
    return Metric2::from_spacing(along, across, std::atan2(r.y(), r.x()) + M_PI / 2);
  }
};

int main() {
  gen::Geometry g;
  gen::Curve outer{.id = "outer"};
  const Vec2 corners[5] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
  for (int i = 0; i < 4; ++i) outer.pieces.push_back(gen::NurbsCurve::line(corners[i], corners[i + 1]));
  gen::Curve hole{.id = "hole"};
  hole.pieces.push_back(gen::NurbsCurve::circle({0.5, 0.5}, 0.15));
  g.curves = {outer, hole};
  // Loops name curves by index (the first is the outer boundary; mfp orients them).
  g.loops = {{{0, false, {}}}, {{1, false, {}}}};
  const gen::Domain domain = gen::Domain::build(g);

  const gen::GeneratedCloud result = gen::generate(domain, AroundTheHole(), gen::GeneratorOptions{});
  std::printf("mfp %s\n%s\n", mfp::version(), result.summary.brief_report().c_str());
  for (std::size_t i = 0; i < 3; ++i)
    std::printf("node %zu: (%.4f, %.4f) %s\n", i, result.cloud.uv[i].x(), result.cloud.uv[i].y(),
                mfp::core::to_string(result.cloud.kind[i]));
  return 0;
}
