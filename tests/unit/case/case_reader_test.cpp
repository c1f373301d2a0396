// Reading case files: defaults, every form of the metric, and errors with file:line:column.
#include "mfp/io/case.hpp"

#include "mfp/io/metric_spec.hpp"
#include "support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mfp::io {
namespace {

const char* kSquare = R"(geometry:
  curves:
    - {id: outer, type: polyline, points: [[0,0],[1,0],[1,1],[0,1]], closed: true}
    - {id: n1, type: nurbs, degree: 2, points: [[0.3,0.3],[0.5,0.6],[0.7,0.3]]}
    - {id: back, type: line, from: [0.7,0.3], to: [0.3,0.3]}
  loops:
    - [outer]
    - [n1, back]
)";

std::string write_case(const std::string& name, const std::string& text) {
  const auto dir = test::temp_dir("case-" + name);
  return test::write_file(dir / (name + ".yaml"), text);
}

TEST(CaseReader, ReadsDefaultsAndTheIsotropicForm) {
  const Case c = read_case(write_case("defaults", std::string(kSquare) + "metric:\n  h: \"0.05 + 0.01*x\"\n"));
  EXPECT_EQ(c.name, "defaults");
  EXPECT_EQ(c.output_dir, "out/defaults");
  EXPECT_EQ(c.generator.refinements, 1);
  EXPECT_EQ(c.flat().geometry.curves.size(), 3u);
  EXPECT_EQ(c.flat().geometry.loops.size(), 2u);
  EXPECT_EQ(c.flat().metric.form, MetricSpec::Form::Isotropic);
  EXPECT_NEAR(c.flat().metric.field->at({1, 0}).a(), 1.0 / (0.06 * 0.06), 1e-9);
  EXPECT_EQ(c.ref("metric.h").line, 10);
  // The NURBS has default clamped knots and unit weights: it starts and ends at its end points.
  EXPECT_EQ(c.flat().geometry.curves[1].pieces[0].start(), core::Vec2(0.3, 0.3));
  EXPECT_NO_THROW(c.flat().domain);
}

TEST(CaseReader, ReadsSpacingAndTensorForms) {
  const Case s = read_case(write_case("spacing", std::string(kSquare) + "metric:\n  spacing: {h1: 0.2, h2: \"0.01\", angle: \"pi/2\"}\n"));
  const core::Principal p = s.flat().metric.field->at({0.5, 0.5}).principal();
  EXPECT_NEAR(p.h1, 0.2, 1e-12);
  EXPECT_NEAR(std::abs(p.e1.y()), 1.0, 1e-12);
  const Case t = read_case(write_case("tensor", std::string(kSquare) + "metric:\n  tensor: {m11: 100, m12: 10, m22: \"400\"}\n"));
  EXPECT_EQ(t.flat().metric.field->at({0, 0}), core::Metric2(100, 10, 400));
}

TEST(CaseReader, ReadsABackgroundMeshRelativeToTheCase) {
  const auto dir = test::temp_dir("bg");
  test::write_file(dir / "bg.csv", "x,y,m11,m12,m22\n0,0,100,0,100\n1,1,400,0,400\n");
  const Case c = read_case(test::write_file(dir / "c.yaml", std::string(kSquare) + "metric:\n  background: bg.csv\n"));
  EXPECT_EQ(c.flat().metric.form, MetricSpec::Form::Background);
  EXPECT_EQ(c.flat().metric.field->at({0.9, 0.9}).a(), 400.0);
  EXPECT_EQ(c.flat().metric.field->at({0.1, 0.2}).a(), 100.0);
}

void expect_error(const std::string& text, int line, const std::string& key, const std::string& fragment) {
  const std::string path = write_case("bad", text);
  try {
    const Case c = read_case(path);
    const generator::Domain d = c.flat().domain;
    (void)generator::estimate_ideal_count(d, *c.flat().metric.field);
    FAIL() << "no error for: " << text;
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where().file, path) << e.what();
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_NE(e.where().key.find(key), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line: " << e.what();
  }
}

TEST(CaseReader, ErrorsNameFileLineAndKey) {
  const std::string sq(kSquare);
  expect_error(sq + "metric:\n  h: 0.1\nsolve: {}\n", 11, "solve", "unknown key 'solve'");
  expect_error(sq + "metric:\n  h: 0.1\ngenerator:\n  refinements: many\n", 12, "generator.refinements", "expected a finite number");
  expect_error(sq + "metric:\n  h: 0.1\ngenerator:\n  refinements: 0\n", 12, "generator.refinements", "out of range");
  expect_error(sq + "metric:\n  h: 0.1\ngenerator:\n  separation: 0.5\n", 12, "generator.separation", "must be 0 or in [0.75, 1)");
  expect_error("metric:\n  h: 0.1\n", 1, "geometry", "required key 'geometry' is missing");
  expect_error(sq + "metric:\n  h: -0.1\n", 10, "metric.h", "must be > 0");
  expect_error(sq + "metric:\n  h: 0.1\n  tensor: {m11: 1, m22: 1}\n", 10, "metric", "exactly one");
  expect_error(sq + "metric:\n  tensor: {m11: 1, m12: 2, m22: 1}\n", 10, "metric.tensor", "not positive definite");
  expect_error(sq + "metric:\n  h: \"0.1 + * x\"\n", 10, "metric.h", "cannot parse");
  expect_error(sq + "metric:\n  h: \"sqrt(x - 0.5)\"\n", 10, "metric.h", "not finite");
  expect_error(sq + "metric:\n  tensor: {m11: 1, m12: \"2*x\", m22: 1}\n", 10, "metric.tensor", "not positive definite");
  expect_error(sq + "metric:\n  h: \"0.1 + z\"\n", 10, "metric.h", "cannot parse");
  expect_error(sq + "metric:\n  background: missing.csv\n", 10, "metric.background", "cannot open");
  expect_error("geometry:\n  curves:\n    - {id: a, type: spline}\n  loops: [[a]]\nmetric: {h: 0.1}\n", 3, "geometry.curves[0].type",
               "unknown curve type");
  expect_error("geometry:\n  curves:\n    - {id: a, type: circle, center: [0,0], radius: 1}\n  loops: [[b]]\nmetric: {h: 0.1}\n", 4,
               "geometry.loops[0][0]", "no curve has the id 'b'");
  expect_error("geometry:\n  curves:\n    - {id: a, type: circle, center: [0,0], radius: 0}\n  loops: [[a]]\nmetric: {h: 0.1}\n", 3,
               "radius", "must be > 0");
  expect_error(
      "geometry:\n  curves:\n    - {id: a, type: circle, center: [0,0], radius: 1}\n    - {id: a, type: circle, center: [5,0], radius: "
      "1}\n  loops: [[a]]\nmetric: {h: 0.1}\n",
      4, "geometry.curves[1].id", "used twice");
  expect_error(
      "geometry: {curves: [{id: a, type: circle, center: [0,0], radius: 1}], loops: [[a]]}\nmetric: {h: 0.1}\n"
      "name: [1, 2]\n",
      3, "name", "expected a string");
}

TEST(CaseReader, GeometryErrorsNameTheLoopOrCurve) {
  const std::string metric = "metric: {h: 0.1}\n";
  expect_error("geometry:\n  curves:\n    - {id: a, type: polyline, points: [[0,0],[1,0],[1,1]]}\n  loops:\n    - [a]\n" + metric, 5,
               "geometry.loops[0]", "not closed");
  expect_error(
      "geometry:\n  curves:\n    - {id: a, type: polyline, points: [[0,0],[1,1],[1,0],[0,1]], closed: true}\n  loops:\n    - [a]\n" +
          metric,
      5, "geometry.loops[0]", "intersects itself");
  expect_error(
      "geometry:\n  curves:\n    - {id: a, type: polyline, points: [[0,0],[1,0],[1,1],[0,1]], closed: true}\n"
      "    - {id: h, type: circle, center: [3,3], radius: 0.2}\n  loops:\n    - [a]\n    - [h]\n" +
          metric,
      7, "geometry.loops[1]", "outside the outer loop");
  expect_error(
      "geometry:\n  curves:\n    - {id: a, type: polyline, points: [[0,0],[1,0],[1,1],[0,1]], closed: true}\n"
      "    - {id: h, type: circle, center: [1,0.5], radius: 0.2}\n  loops:\n    - [a]\n    - [h]\n" +
          metric,
      7, "geometry.loops[1]", "crosses the outer loop");
  expect_error(
      "geometry:\n  curves:\n    - {id: a, type: polyline, points: [[0,0],[1,0],[1,0],[0,1]], closed: true}\n  loops:\n    - [a]\n" +
          metric,
      3, "geometry.curves[0].points", "zero-length");
  expect_error("geometry:\n  curves:\n    - {id: s, type: line, from: [0,0], to: [0,0]}\n  loops:\n    - [s]\n" + metric, 3,
               "geometry.curves[0]", "zero-length");
  expect_error(
      "geometry:\n  curves:\n    - {id: n, type: nurbs, degree: 2, points: [[0,0],[1,1],[2,0]], knots: [0,0,1,1,1]}\n  loops:\n    - "
      "[n]\n" +
          metric,
      3, "geometry.curves[0].knots", "inconsistent NURBS");
  expect_error(
      "geometry:\n  curves:\n    - {id: n, type: nurbs, degree: 2, points: [[0,0],[1,1],[2,0]], weights: [1, 0, 1]}\n  loops:\n    - "
      "[n]\n" +
          metric,
      3, "geometry.curves[0].weights", "weight 1");
  expect_error("geometry:\n  curves:\n    - {id: n, type: nurbs, degree: 3, points: [[0,0],[1,1],[2,0]]}\n  loops:\n    - [n]\n" + metric,
               3, "geometry.curves[0].points", "at least 4 points");
}

TEST(BackgroundCsv, MalformedRowsNameTheCsvLine) {
  const auto dir = test::temp_dir("bgbad");
  auto expect_csv_error = [&](const std::string& text, int line, const std::string& fragment) {
    const std::string path = test::write_file(dir / "bg.csv", text);
    try {
      read_background_csv(path, "metric.background");
      FAIL() << text;
    } catch (const core::InputError& e) {
      EXPECT_EQ(e.where().file, path);
      EXPECT_EQ(e.where().line, line) << e.what();
      EXPECT_EQ(e.where().key, "metric.background");
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expect_csv_error("x,y,m11,m12\n", 1, "no column 'm22'");
  expect_csv_error("x,y,m11,m12,m22\n0,0,1,0,1\n0,1,1,0\n", 3, "4 fields");
  expect_csv_error("x,y,m11,m12,m22\n0,0,1,0,abc\n", 2, "not a finite number");
  expect_csv_error("x,y,m11,m12,m22\n0,0,1,2,1\n", 2, "not positive definite");
  expect_csv_error("", 0, "empty");
  expect_csv_error("x,y,m11,m12,m22\n", 1, "no nodes");
}

}  // namespace
TEST(CaseReader, ReadsAdaptLpIncludingInfinity) {
  const std::string base = std::string(kSquare) + "metric:\n  h: 0.1\nproblem:\n  pde: poisson\n  source: \"1\"\n" +
                           "  boundary:\n    - {curves: [outer, n1, back], type: dirichlet, value: \"0\"}\n";
  EXPECT_EQ(read_case(write_case("lp-default", base + "adapt: {levels: 2}\n")).adapt.lp, 4.0);
  EXPECT_EQ(read_case(write_case("lp-two", base + "adapt: {lp: 2}\n")).adapt.lp, 2.0);
  for (const char* inf : {"inf", ".inf", "infinity"})
    EXPECT_TRUE(std::isinf(read_case(write_case("lp-inf", base + "adapt: {lp: " + inf + "}\n")).adapt.lp)) << inf;
  try {
    read_case(write_case("lp-word", base + "adapt: {lp: large}\n"));
    ADD_FAILURE() << "lp: large was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("adapt.lp"), std::string::npos) << e.what();
  }
}

}  // namespace mfp::io

namespace mfp::io {
namespace {

// A basis given alone gets the stencil of twice its size; a size given stays.
TEST(CaseReader, TheStencilSizeFollowsTheBasisUnlessGiven) {
  const std::string base = std::string(kSquare) + "metric:\n  h: 0.1\nproblem:\n  pde: poisson\n  source: \"1\"\n" +
                           "  boundary:\n    - {curves: [outer, n1, back], type: dirichlet, value: \"0\"}\n";
  const std::pair<const char*, int> expected[] = {{"quadratic", 12}, {"cubic", 20}, {"quartic", 30}, {"quintic", 42}, {"sextic", 56}};
  for (const auto& [basis, size] : expected)
    EXPECT_EQ(read_case(write_case("basis", base + "solver: {basis: " + basis + "}\n")).solver.stencil(), size) << basis;
  EXPECT_EQ(read_case(write_case("none", base)).solver.stencil(), 12);
  EXPECT_EQ(read_case(write_case("given", base + "solver: {basis: quartic, stencil_size: 40}\n")).solver.stencil(), 40);
}

}  // namespace
}  // namespace mfp::io
