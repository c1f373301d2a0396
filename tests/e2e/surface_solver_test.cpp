// The finite point method on surface models (docs/surfaces.md): the Laplace-Beltrami
// operator on closed, trimmed and multi-patch surfaces, refined four times; no loss of
// accuracy next to shared model edges, seams and poles; stencils that cross shared edges
// but not a hole; the mean of a closed surface's solution.
#include "mfp/io/case.hpp"
#include "mfp/io/generate.hpp"
#include "mfp/solver/solver.hpp"
#include "mfp/solver/stencil.hpp"
#include "support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace mfp {
namespace {

struct SurfaceRun {
  io::GeneratedCase g;
  solver::Solution s;
  std::vector<double> exact;
  solver::ErrorNorms errors;
  // The largest nodal error within two spacings of a node on a model edge inside the surface
  // (a shared edge, a seam) or at a pole, and elsewhere.
  double near_edges = 0.0, elsewhere = 0.0;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

SurfaceRun run_surface(const std::string& text) {
  const auto dir = test::temp_dir("surface-solver");
  const io::Case c = io::read_case(test::write_file(dir / "case.yaml", text));
  SurfaceRun r;
  r.g = io::generate(c);
  const core::PointCloud& cloud = r.g.result.cloud;
  r.s = solver::solve(cloud, io::make_problem(c), c.solver);
  EXPECT_TRUE(r.s.summary.converged) << r.s.summary.message;
  r.exact = io::exact_at(c, cloud);
  r.errors = solver::error_norms(r.s.u, r.exact);
  const solver::StencilBuilder frames(cloud);
  std::vector<int> edge_nodes;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (cloud.kind[i] != core::NodeKind::Interior && !frames.on_boundary(static_cast<int>(i))) edge_nodes.push_back(static_cast<int>(i));
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const double h = 1.0 / std::sqrt(cloud.metric3[i](0, 0));  // isotropic metrics
    bool near = false;
    for (int e : edge_nodes)
      if ((cloud.xyz[e] - cloud.xyz[i]).norm() < 2.0 * h) {
        near = true;
        break;
      }
    const double err = std::abs(r.s.u[i] - r.exact[i]);
    (near ? r.near_edges : r.elsewhere) = std::max(near ? r.near_edges : r.elsewhere, err);
  }
  return r;
}

// The least-squares slope of log(max error) against log(h), h = N^(-1/2).
double fitted_order(const std::vector<SurfaceRun>& runs) {
  std::vector<std::pair<std::size_t, double>> points;
  for (const SurfaceRun& r : runs) points.emplace_back(r.g.result.cloud.size(), r.errors.max_abs);
  return test::order_in_h(points);
}

std::vector<SurfaceRun> refine(const std::string& case_file, const std::string& from, const std::vector<std::string>& to) {
  const std::string text = slurp(test::source_path(case_file));
  std::vector<SurfaceRun> runs;
  for (const std::string& t : to) runs.push_back(run_surface(replaced(text, from, t)));
  return runs;
}

void expect_second_order(const std::vector<SurfaceRun>& runs, bool has_edges) {
  const double order = fitted_order(runs);
  ::testing::Test::RecordProperty("order", std::to_string(order));
  EXPECT_GE(order, 1.8);
  for (const SurfaceRun& r : runs) {
    EXPECT_EQ(r.s.summary.stencils_failed, 0u);
    if (has_edges) {
      ASSERT_GT(r.near_edges, 0.0);
      EXPECT_LE(r.near_edges, 3.0 * r.elsewhere) << r.g.result.cloud.size() << " nodes";
    }
  }
}

TEST(SurfaceSolver, LaplaceBeltramiOnTheSphereOfTwoPatchesIsSecondOrder) {
  expect_second_order(refine("cases/surfaces/sphere.yaml", "h: 0.1", {"h: 0.2", "h: 0.1", "h: 0.05", "h: 0.025"}), true);
}

TEST(SurfaceSolver, LaplaceBeltramiOnTheTorusIsSecondOrder) {
  expect_second_order(refine("cases/surfaces/torus.yaml", "h: 0.08", {"h: 0.16", "h: 0.08", "h: 0.04", "h: 0.02"}), true);
}

TEST(SurfaceSolver, ATrimmedNurbsPatchWithAHoleIsSecondOrder) {
  const auto runs = refine("cases/surfaces/trimmed-panel.yaml", "h: 0.05", {"h: 0.1", "h: 0.05", "h: 0.025", "h: 0.0125"});
  expect_second_order(runs, false);
  EXPECT_LT(runs.back().errors.max_abs, 1e-5);
  EXPECT_FALSE(runs.back().s.summary.mean_fixed);  // Dirichlet data fix u
}

// Neumann and Robin conditions along the conormal (a ghost node in the tangent plane), on
// the hole and on one side of the trimmed panel.
TEST(SurfaceSolver, FluxConditionsOnATrimmedPatchAreSecondOrder) {
  const auto runs = refine("cases/surfaces/panel-flux.yaml", "h: 0.05", {"h: 0.1", "h: 0.05", "h: 0.025", "h: 0.0125"});
  expect_second_order(runs, false);
  EXPECT_GT(runs.back().s.summary.ghost_nodes, 100u);
  EXPECT_LT(runs.back().errors.max_abs, 5e-5);
}

// A surface with a boundary but only a flux condition on it (a hemisphere, Neumann on the
// rim) is, like a closed one, solved with the mean of u fixed.
TEST(SurfaceSolver, AFluxOnlyBoundaryTakesTheMeanOfTheExactSolution) {
  const std::string text = slurp(test::source_path("cases/surfaces/sphere.yaml"));
  std::string hemi =
      replaced(text, "    - {id: s, surface: south, pole: v_min, sides: {u_min: seam_s, u_max: seam_s, v_max: equator}}\n", "");
  hemi = replaced(hemi, "exact: x * y * z + 2 * x + 1",
                  "exact: x * y * z + 2 * x + 1\n  boundary:\n    - {curves: [equator], type: neumann, value: exact}");
  std::vector<SurfaceRun> runs;
  for (const char* h : {"h: 0.1", "h: 0.05", "h: 0.025"}) runs.push_back(run_surface(replaced(hemi, "h: 0.1", h)));
  EXPECT_GE(fitted_order(runs), 1.8);
  EXPECT_GT(runs.back().s.summary.ghost_nodes, 200u);
  EXPECT_LT(runs.back().errors.max_abs, 1e-3);
}

TEST(SurfaceSolver, AMultiPatchModelWithTwelveSharedEdgesIsSecondOrder) {
  const std::string h = "h: 0.07 + 0.03 * x";
  expect_second_order(refine("cases/surfaces/sphere-patches.yaml", h,
                             {"h: 2 * (0.07 + 0.03 * x)", h, "h: (0.07 + 0.03 * x) / 2", "h: (0.07 + 0.03 * x) / 4"}),
                      true);
}

// Folds: plane patches meeting at sharp model edges. The stepped plate's folds of 60 degrees,
// and the same plate with folds of 10 degrees (which the projection onto a tangent plane
// would foreshorten by the cosine of the angle, an error no refinement removes), are the
// rectangle of arc lengths unfolded: second order, no loss along the folds.
TEST(SurfaceSolver, APlateFoldedTwiceIsSecondOrderAcrossItsFolds) {
  expect_second_order(refine("cases/surfaces/folded-plate.yaml", "h: 0.05", {"h: 0.1", "h: 0.05", "h: 0.025", "h: 0.0125"}), true);
  // Folds of 10 degrees: the ramp's top at (1 + cos 10, sin 10), s = x + tan(5 deg) z.
  std::string text = slurp(test::source_path("cases/surfaces/folded-plate.yaml"));
  for (const auto& [from, to] :
       std::vector<std::pair<std::string, std::string>>{{"1.5, 1, 0.8660254037844386", "1.984807753012208, 1, 0.17364817766693033"},
                                                        {"1.5, 0, 0.8660254037844386", "1.984807753012208, 0, 0.17364817766693033"},
                                                        {"2.5, 0, 0.8660254037844386", "2.984807753012208, 0, 0.17364817766693033"},
                                                        {"2.5, 1, 0.8660254037844386", "2.984807753012208, 1, 0.17364817766693033"}})
    for (std::size_t at; (at = text.find(from)) != std::string::npos;) text.replace(at, from.size(), to);
  for (std::size_t at; (at = text.find("0.5773502691896258")) != std::string::npos;) text.replace(at, 18, "0.08748866352592401");
  std::vector<SurfaceRun> runs;
  for (const char* h : {"h: 0.1", "h: 0.05", "h: 0.025", "h: 0.0125"}) runs.push_back(run_surface(replaced(text, "h: 0.05", h)));
  expect_second_order(runs, true);
}

// A curved fold that meets seams (cases/surfaces/curved-fold.yaml: a cylinder and a cone
// along the circle z = 1 at 45 degrees, u smooth across the fold): second order, no loss
// next to the fold or the seams.
TEST(SurfaceSolver, ACurvedFoldAcrossTwoSeamsIsSecondOrder) {
  expect_second_order(refine("cases/surfaces/curved-fold.yaml", "h: 0.05", {"h: 0.1", "h: 0.05", "h: 0.025", "h: 0.0125"}), true);
}

// Where a seam meets a fold: with a flux across the fold (u = z x on the cylinder, its C1
// continuation on the cone; u'' jumps there, so the scheme is first order across the fold,
// docs/surfaces.md), the error at the seam's end on the fold is that of the rest of the fold.
// A node on the seam took its side of the fold from its patch's neighbours, which lie on both
// sides of the seam, and was unfolded onto the wrong side: 0.13 there against 3e-3 elsewhere.
TEST(SurfaceSolver, WhereASeamMeetsAFoldTheErrorIsThatOfTheRestOfTheFold) {
  const std::string a = "0.35355339059327373", t = "(sqrt(2) * (z - 1))";
  std::string text = slurp(test::source_path("cases/surfaces/curved-fold.yaml"));
  text = replaced(text, text.substr(text.find("  source:"), text.find("  boundary:") - text.find("  source:")),
                  "  source: \"z < 1 ? z * x : -(2 * " + a + " - (1 + 2 * " + a + " * " + t + ") / (sqrt(2) * (2 - z)) - (1 + " + t +
                      " + " + a + " * " + t + "^2) / (2 - z)^2) * x / (2 - z)\"\n  exact: \"z < 1 ? z * x : (1 + " + t + " + " + a + " * " +
                      t + "^2) * x / (2 - z)\"\n");
  for (const char* h : {"h: 0.05", "h: 0.025"}) {
    const SurfaceRun r = run_surface(replaced(text, "h: 0.05", h));
    const core::PointCloud& cloud = r.g.result.cloud;
    double junction = 0.0, fold = 0.0;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const core::Vec3& x = cloud.xyz[i];
      const double err = std::abs(r.s.u[i] - r.exact[i]);
      if ((x - core::Vec3(1, 0, 1)).norm() < 0.15) junction = std::max(junction, err);
      if (std::abs(x.z() - 1.0) < 0.1 && x.x() < 0.0) fold = std::max(fold, err);
    }
    ASSERT_GT(fold, 0.0);
    EXPECT_LE(junction, 1.5 * fold) << h << ": " << junction << " at the seam's end, " << fold << " on the fold's far side";
  }
}

// The unfolding itself, on a plate folded at a right angle along x = 1 (the floor z = 0,
// the wall x = 1): the generator marks exactly the fold's nodes; a stencil's node across the
// fold sits where the flattened plate has it (at arc length 1 + z along x), and the frames'
// transport takes the wall's upward direction to the floor's +x.
TEST(SurfaceSolver, NodesAcrossAFoldAreUnfoldedIntoTheCentresPlane) {
  const std::string text =
      "name: fold\n"
      "geometry:\n"
      "  surfaces:\n"
      "    - {id: floor, type: bilinear, corners: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]}\n"
      "    - {id: wall, type: bilinear, corners: [[1, 0, 0], [1, 0, 1], [1, 1, 1], [1, 1, 0]]}\n"
      "  patches:\n"
      "    - {id: floor, surface: floor, sides: {u_max: fold}}\n"
      "    - {id: wall, surface: wall, sides: {u_min: fold}}\n"
      "metric:\n"
      "  h: 0.1\n";
  const auto dir = test::temp_dir("surface-unfold");
  const io::Case c = io::read_case(test::write_file(dir / "case.yaml", text));
  const io::GeneratedCase g = io::generate(c);
  const core::PointCloud& cloud = g.result.cloud;
  ASSERT_EQ(cloud.fold_normal.size(), cloud.size());
  std::size_t folds = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const bool on_fold = std::abs(cloud.xyz[i].x() - 1.0) < 1e-12 && std::abs(cloud.xyz[i].z()) < 1e-12;
    EXPECT_EQ(!cloud.fold_normal[i].isZero(), on_fold) << "node " << i;
    if (on_fold) {
      ++folds;
      EXPECT_NEAR(std::abs(cloud.fold_normal[i].dot(cloud.surface_normal[i])), 0.0, 1e-12);
    }
  }
  EXPECT_EQ(folds, 11u);
  // Arc-length coordinates of the flattened plate: (x + z, y).
  auto flat = [&](int i) { return core::Vec2(cloud.xyz[i].x() + cloud.xyz[i].z(), cloud.xyz[i].y()); };
  const solver::StencilBuilder builder(cloud);
  std::size_t across = 0;
  for (std::size_t ii = 0; ii < cloud.size(); ++ii) {
    const int i = static_cast<int>(ii);
    for (int j : builder.build(i, 12)) {
      const core::Vec2 d = builder.local(i, j);
      EXPECT_NEAR(d.norm(), (flat(j) - flat(i)).norm(), 1e-12) << i << " -> " << j;
      if (cloud.patch[i] == cloud.patch[j] || !cloud.fold_normal[i].isZero() || !cloud.fold_normal[j].isZero()) continue;
      ++across;
      // The direction along the fold stays; the far face's direction away from the fold is
      // the near face's direction towards it, continued.
      const bool i_on_floor = cloud.xyz[ii].z() < 1e-12;
      const core::Vec3 up_i = i_on_floor ? core::Vec3::UnitX() : core::Vec3::UnitZ();
      const core::Vec3 up_j = i_on_floor ? core::Vec3::UnitZ() : core::Vec3::UnitX();
      const Eigen::Matrix2d r = builder.to_frame_of(i, j);
      EXPECT_LT((r * builder.tangent_components(j, core::Vec3::UnitY()) - builder.tangent_components(i, core::Vec3::UnitY())).norm(),
                1e-12);
      EXPECT_LT((r * builder.tangent_components(j, up_j) - builder.tangent_components(i, up_i)).norm(), 1e-12);
    }
  }
  EXPECT_GT(across, 10u);
}

// The paper's own corner: four bilinear (curved) patches whose straight ridges are folds of
// 33 degrees at the apex to 11 at the eaves. No closed-form solution: f = 1, u = 0 on the
// eaves, and the apex's value over four spacings converges at second order (the increments
// fall by 4 or more; unfolded about each pair of tangent planes instead of the faces' planes
// at the fold they fell by 1.4 and 2.7).
TEST(SurfaceSolver, TheApexOfThePapersCurvedCornerConvergesAtSecondOrder) {
  std::string text = slurp(test::source_path("cases/paper/corner.yaml"));
  text = replaced(text, "  h: 0.025 + 0.1 * sqrt(x^2 + y^2 + (z - 0.4)^2)\n",
                  "  h: 0.1\nproblem:\n  source: 1\n  boundary:\n    - {curves: [p0.u_max, p0.v_max, p1.u_max, p1.v_max, "
                  "p2.u_max, p2.v_max, p3.u_max, p3.v_max], type: dirichlet, value: 0}\n");
  std::vector<double> apex;
  for (const char* h : {"h: 0.1", "h: 0.05", "h: 0.025", "h: 0.0125"}) {
    const auto dir = test::temp_dir("surface-corner");
    const io::Case c = io::read_case(test::write_file(dir / "case.yaml", replaced(text, "h: 0.1", h)));
    const io::GeneratedCase g = io::generate(c);
    const core::PointCloud& cloud = g.result.cloud;
    const solver::Solution s = solver::solve(cloud, io::make_problem(c), c.solver);
    ASSERT_TRUE(s.summary.converged) << s.summary.message;
    EXPECT_EQ(s.summary.stencils_failed, 0u);
    for (std::size_t i = 0; i < cloud.size(); ++i)
      if ((cloud.xyz[i] - core::Vec3(0.0, 0.0, 0.4)).norm() < 1e-12) apex.push_back(s.u[i]);
  }
  ASSERT_EQ(apex.size(), 4u);
  const double d1 = apex[1] - apex[0], d2 = apex[2] - apex[1], d3 = apex[3] - apex[2];
  RecordProperty("increments", std::to_string(d1) + " " + std::to_string(d2) + " " + std::to_string(d3));
  EXPECT_GT(std::abs(d1), 4.0 * std::abs(d2));
  EXPECT_GT(std::abs(d2), 3.0 * std::abs(d3));
  EXPECT_NEAR(apex[3], 0.32199, 1e-4);
}

// The paper's corner with plane faces: four folds of 32 degrees and a cone point at the apex.
TEST(SurfaceSolver, ARoofOfFourFoldsAndAConePointIsSecondOrder) {
  expect_second_order(refine("cases/surfaces/folded-roof.yaml", "h: 0.05", {"h: 0.1", "h: 0.05", "h: 0.025", "h: 0.0125"}), true);
}

// Convection-diffusion with the streamline stabilisation active (cell Peclet 5 to 1.25): the
// velocity's tangential part and the FIC terms in the tangent planes.
TEST(SurfaceSolver, ConvectionDiffusionOnTheSphereConverges) {
  const auto runs = refine("cases/surfaces/sphere-transport.yaml", "h: 0.05", {"h: 0.1", "h: 0.05", "h: 0.025"});
  const double order = fitted_order(runs);
  RecordProperty("order", std::to_string(order));
  EXPECT_GE(order, 1.7);
  EXPECT_GT(runs.front().s.summary.stabilized_nodes, runs.front().s.summary.nodes / 2);
  EXPECT_GT(runs.front().s.summary.max_peclet, 4.0);
  EXPECT_LT(runs.back().errors.max_abs, 5e-3);
}

// The stencils of nodes next to a meridian take nodes of both sectors; on the panel, no
// stencil's chord (in the patch's parameters) passes through the hole.
TEST(SurfaceSolver, StencilsCrossSharedEdgesButNotAHole) {
  {
    const std::string text = slurp(test::source_path("cases/surfaces/sphere-patches.yaml"));
    const auto dir = test::temp_dir("surface-stencils");
    const io::Case c = io::read_case(test::write_file(dir / "case.yaml", text));
    const io::GeneratedCase g = io::generate(c);
    const core::PointCloud& cloud = g.result.cloud;
    const solver::StencilBuilder builder(cloud);
    std::size_t crossing = 0, interior = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      if (cloud.kind[i] != core::NodeKind::Interior) continue;
      ++interior;
      std::set<int> patches;
      for (int j : builder.build(static_cast<int>(i), 12)) patches.insert(cloud.patch[j]);
      crossing += patches.size() > 1;
    }
    // The nodes within about a stencil's reach of the twelve edges: a tenth of the sphere.
    EXPECT_GT(crossing, interior / 20);
  }
  const std::string text = slurp(test::source_path("cases/surfaces/trimmed-panel.yaml"));
  const auto dir = test::temp_dir("surface-stencils-hole");
  const io::Case c = io::read_case(test::write_file(dir / "case.yaml", text));
  const io::GeneratedCase g = io::generate(c);
  const core::PointCloud& cloud = g.result.cloud;
  const solver::StencilBuilder builder(cloud);
  const core::Vec2 centre(0.5, 0.5);
  std::size_t near_hole = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (cloud.kind[i] != core::NodeKind::Interior || (cloud.uv[i] - centre).norm() > 0.3) continue;
    ++near_hole;
    for (int j : builder.build(static_cast<int>(i), 12)) {
      // The closest point of the chord to the hole's centre stays outside the hole.
      const core::Vec2 a = cloud.uv[i], d = cloud.uv[j] - a;
      const double t = std::clamp((centre - a).dot(d) / std::max(1e-300, d.squaredNorm()), 0.0, 1.0);
      EXPECT_GT((a + t * d - centre).norm(), 0.2 - 1e-3) << "node " << i << " sees " << j << " through the hole";
    }
  }
  EXPECT_GT(near_hole, 20u);
}

// A closed surface without reaction: u is fixed by its mean, so the same source with an
// exact solution shifted by a constant gives the solution shifted by that constant.
TEST(SurfaceSolver, AClosedSurfaceTakesTheMeanOfTheExactSolution) {
  const std::string text = slurp(test::source_path("cases/surfaces/sphere.yaml"));
  const SurfaceRun a = run_surface(replaced(text, "h: 0.1", "h: 0.2"));
  const SurfaceRun b =
      run_surface(replaced(replaced(text, "h: 0.1", "h: 0.2"), "exact: x * y * z + 2 * x + 1", "exact: x * y * z + 2 * x + 6"));
  ASSERT_EQ(a.s.u.size(), b.s.u.size());
  for (std::size_t i = 0; i < a.s.u.size(); ++i) EXPECT_NEAR(b.s.u[i] - a.s.u[i], 5.0, 1e-9);
  // The solve says so: the mean it fixed, the nodes' area-weighted mean of the exact solution
  // (whose mean over the sphere is 1).
  EXPECT_TRUE(a.s.summary.mean_fixed);
  EXPECT_NEAR(a.s.summary.mean_value, 1.0, 0.05);
  EXPECT_NEAR(b.s.summary.mean_value - a.s.summary.mean_value, 5.0, 1e-12);
  EXPECT_NE(a.s.summary.brief_report().find("its mean is fixed to"), std::string::npos);
  EXPECT_LT(a.errors.max_abs, 0.05);
}

// Above direct_limit `auto` still solves a closed surface's bordered system directly
// (BoomerAMG does not converge on its dense mean row): the same solution.
TEST(SurfaceSolver, AClosedSurfaceAboveTheDirectLimitIsSolvedDirectly) {
  const std::string text = replaced(slurp(test::source_path("cases/surfaces/sphere.yaml")), "h: 0.1", "h: 0.2");
  const SurfaceRun a = run_surface(text);
  const SurfaceRun b = run_surface(replaced(text, "problem:", "solver:\n  direct_limit: 100\nproblem:"));
  EXPECT_TRUE(b.s.summary.converged);
  EXPECT_NE(b.s.summary.linear_solver.find("direct"), std::string::npos) << b.s.summary.linear_solver;
  ASSERT_EQ(a.s.u.size(), b.s.u.size());
  for (std::size_t i = 0; i < a.s.u.size(); ++i) EXPECT_EQ(a.s.u[i], b.s.u[i]);
}

}  // namespace
}  // namespace mfp
