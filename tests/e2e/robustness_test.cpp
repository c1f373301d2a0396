// Geometry robustness (issue 6): near-degenerate inputs either give a valid cloud (every
// interior node inside, no two nodes closer than half the metric spacing, the metric's
// point count met where it asks for enough points) or are refused with a one-line
// InputError. Each case states which, so a change of behaviour shows.
#include "mfp/core/error.hpp"
#include "mfp/generator/generator.hpp"
#include "mfp/io/case.hpp"
#include "support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace mfp {
namespace {

struct Degenerate {
  const char* name;
  std::string curves, loops, rest;  // rest: metric (and generator) sections
  const char* refusal;              // nullptr: a valid cloud is expected; else a message fragment
};

void PrintTo(const Degenerate& d, std::ostream* os) { *os << d.name; }

const std::string kSquare = "    - {id: outer, type: polyline, points: [[0,0],[1,0],[1,1],[0,1]], closed: true}\n";
const std::string kOuter = "    - [outer]\n";

class Robustness : public ::testing::TestWithParam<Degenerate> {};

TEST_P(Robustness, ValidCloudOrOneLineRefusal) {
  const Degenerate& d = GetParam();
  const auto dir = test::temp_dir(std::string("robust-") + d.name);
  const std::string text = "name: " + std::string(d.name) + "\ngeometry:\n  curves:\n" + d.curves + "  loops:\n" + d.loops + d.rest;
  const std::string path = test::write_file(dir / "case.yaml", text);
  try {
    const io::Case c = io::read_case(path);
    const generator::Domain domain = c.flat().domain;
    const generator::GeneratedCloud g = generator::generate(domain, *c.flat().metric.field, c.generator);
    ASSERT_EQ(d.refusal, nullptr) << "expected a refusal containing '" << d.refusal << "', got a cloud of " << g.cloud.size();
    RecordProperty("points", static_cast<int>(g.cloud.size()));
    for (const auto& p : g.cloud.uv) ASSERT_TRUE(p.allFinite());
    EXPECT_EQ(test::count_outside(g.cloud, domain), 0u);
    EXPECT_EQ(test::count_close_pairs(g.cloud, g.boundary, 0.5), 0u);
    const auto& q = g.summary.final_pass().quality;
    if (g.summary.ideal_count > 200.0) {
      const double ratio = static_cast<double>(q.interior) / g.summary.ideal_count;
      EXPECT_GT(ratio, 0.5) << "interior " << q.interior << ", ideal " << g.summary.ideal_count;
      EXPECT_LT(ratio, 1.5) << "interior " << q.interior << ", ideal " << g.summary.ideal_count;
      EXPECT_GE(q.alpha_r, 0.8);
    }
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    ASSERT_NE(d.refusal, nullptr) << "refused: " << what;
    EXPECT_NE(what.find(d.refusal), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_EQ(what.rfind(path, 0), 0u) << "the message names the file: " << what;
  }
}

std::string name_of(const ::testing::TestParamInfo<Degenerate>& info) {
  std::string n = info.param.name;
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
}

INSTANTIATE_TEST_SUITE_P(
    NearDegenerate, Robustness,
    ::testing::Values(
        // Two polygon corners 1e-13 apart: a zero-length side for the geometry's tolerance.
        Degenerate{"points-1e-13-apart",
                   "    - {id: outer, type: polyline, points: [[0,0],[1,0],[1,1],[0,1],[1e-13,1e-13]], closed: true}\n", kOuter,
                   "metric: {h: 0.05}\n", "zero length"},
        // A vertex 1e-13 from a corner on a straight side is no corner: the side is one piece.
        Degenerate{"collinear-vertex-1e-13-from-a-corner",
                   "    - {id: outer, type: polyline, points: [[0,0],[1,0],[1,1],[0,1],[0,1e-13]], closed: true}\n", kOuter,
                   "metric: {h: 0.05}\n", nullptr},
        // A hole 1e-9 from the outer boundary, and two holes 1e-9 apart.
        Degenerate{"hole-1e-9-from-the-boundary", kSquare + "    - {id: hole, type: circle, center: [0.5, 0.3], radius: 0.299999999}\n",
                   kOuter + "    - [hole]\n", "metric: {h: 0.05}\n", nullptr},
        Degenerate{"holes-1e-9-apart",
                   kSquare + "    - {id: h1, type: circle, center: [0.3, 0.5], radius: 0.15}\n"
                             "    - {id: h2, type: circle, center: [0.600000001, 0.5], radius: 0.15}\n",
                   kOuter + "    - [h1]\n    - [h2]\n", "metric: {h: 0.05}\n", nullptr},
        // Overlapping holes (by 1e-9) are refused.
        Degenerate{"holes-overlapping-by-1e-9",
                   kSquare + "    - {id: h1, type: circle, center: [0.3, 0.5], radius: 0.15}\n"
                             "    - {id: h2, type: circle, center: [0.599999999, 0.5], radius: 0.15}\n",
                   kOuter + "    - [h1]\n    - [h2]\n", "metric: {h: 0.05}\n", "cross"},
        // A crack ending 1e-9 from the boundary (not on a control point).
        Degenerate{"crack-ending-1e-9-from-the-boundary", kSquare + "    - {id: c, type: line, from: [0.5, 0.5], to: [0.5, 1e-9]}\n",
                   kOuter + "  cracks: [c]\n", "metric: {h: 0.05}\n", nullptr},
        // Slivers: a triangle 1e-6 high (no room for interior nodes at h = 0.05), a strip 1e-3 wide.
        Degenerate{"sliver-triangle", "    - {id: outer, type: polyline, points: [[0,0],[1,0],[0.5,1e-6]], closed: true}\n", kOuter,
                   "metric: {h: 0.05}\n", nullptr},
        Degenerate{"thin-strip", "    - {id: outer, type: polyline, points: [[0,0],[1,0],[1,1e-3],[0,1e-3]], closed: true}\n", kOuter,
                   "metric: {h: 2.5e-4}\n", nullptr},
        // Huge and tiny coordinates: the same plate with a hole at scale 1e6 (offset 1e6) and 1e-6.
        Degenerate{"scale-1e6",
                   "    - {id: outer, type: polyline, points: [[1e6,1e6],[2e6,1e6],[2e6,2e6],[1e6,2e6]], closed: true}\n"
                   "    - {id: hole, type: circle, center: [1.5e6, 1.5e6], radius: 2e5}\n",
                   kOuter + "    - [hole]\n", "metric: {h: 3e4}\n", nullptr},
        Degenerate{"scale-1e-6",
                   "    - {id: outer, type: polyline, points: [[0,0],[1e-6,0],[1e-6,1e-6],[0,1e-6]], closed: true}\n"
                   "    - {id: hole, type: circle, center: [5e-7, 5e-7], radius: 2e-7}\n",
                   kOuter + "    - [hole]\n", "metric: {h: 3e-8}\n", nullptr},
        // Anisotropy 1e4: a strip 1 x 0.01 at 0.3 rad with spacings 0.1 along it and 1e-5
        // across (10 x 1000 metric units); and 1e4 along the axes in the unit square.
        Degenerate{"anisotropy-1e4-rotated",
                   "    - {id: outer, type: polyline, closed: true, points: [[0, 0], [0.955336489, 0.295520207], "
                   "[0.952381287, 0.305073572], [-0.00295520207, 0.00955336489]]}\n",
                   kOuter, "metric:\n  spacing: {h1: 0.1, h2: 1e-5, angle: 0.3}\n", nullptr},
        Degenerate{"anisotropy-1e4-aligned", kSquare, kOuter, "metric:\n  spacing: {h1: 10, h2: 1e-3, angle: 0}\n", nullptr},
        // Anisotropy 1e12 rotated: the tensor is not positive definite in double precision.
        Degenerate{"anisotropy-1e12", kSquare, kOuter, "metric:\n  spacing: {h1: 1, h2: 1e-12, angle: 0.3}\n", "degenerate metric"}),
    name_of);

}  // namespace
}  // namespace mfp
