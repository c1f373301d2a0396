// The FPM solver end to end: convergence on manufactured solutions, stability of
// convection-dominated flow, stencils that respect cracks, bad problem input.
#include "mfp/solver/solver.hpp"
#include "mfp/io/case.hpp"
#include "mfp/io/generate.hpp"
#include "mfp/solver/stencil.hpp"
#include "support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace mfp {
namespace {

struct SolveRun {
  std::size_t nodes = 0;
  solver::ErrorNorms errors;
  solver::SolveSummary summary;
  std::vector<double> uh, exact, truncation;
  std::vector<core::NodeKind> kind;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

SolveRun run_text(const std::string& text, const std::string& name) {
  const auto dir = test::temp_dir("solver-" + name);
  const io::Case c = io::read_case(test::write_file(dir / "case.yaml", text));
  const generator::Domain domain = c.flat().domain;
  const generator::GeneratedCloud g = generator::generate(domain, *c.flat().metric.field, c.generator);
  const solver::Solution s = solver::solve(g.cloud, io::make_problem(c), c.solver);
  SolveRun r;
  r.nodes = g.cloud.size();
  r.summary = s.summary;
  r.uh = s.u;
  r.truncation = s.truncation;
  r.kind = g.cloud.kind;
  r.exact = io::exact_at(c, g.cloud);
  r.errors = solver::error_norms(s.u, r.exact);
  return r;
}

// Observed order in h: the least-squares slope of log(error) against log(h), h = N^(-1/2).
double fitted_order(const std::vector<SolveRun>& runs) {
  std::vector<std::pair<std::size_t, double>> points;
  for (const SolveRun& r : runs) points.emplace_back(r.nodes, r.errors.max_abs);
  return test::order_in_h(points);
}

std::vector<SolveRun> refine(const std::string& case_file, const std::string& from, const std::vector<std::string>& to) {
  const std::string text = slurp(test::source_path(case_file));
  std::vector<SolveRun> runs;
  for (const std::string& replacement : to) {
    std::string t = text;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    t.replace(at, from.size(), replacement);
    runs.push_back(run_text(t, "refine"));
    EXPECT_TRUE(runs.back().summary.converged) << runs.back().summary.message;
  }
  return runs;
}

// Problem::thread_safe: the problem is sampled in parallel (the coefficients, the conditions,
// the source's means where it is not resolved, the exact solution for the truncation) with
// the same values, bit for bit, and the same refusal, the first node's in order.
TEST(SolverSampling, InParallelGivesTheSequentialSolutionAndRefusal) {
  const auto dir = test::temp_dir("solver-parallel-sampling");
  const std::string text = R"yaml(geometry:
  curves:
    - {id: outer, type: polyline, points: [[0, 0], [1, 0], [1, 1], [0, 1]], closed: true}
    - {id: hole, type: circle, center: [0.5, 0.5], radius: 0.15}
  loops:
    - [outer]
    - [hole]
metric:
  h: 0.03
problem:
  pde: convection_diffusion
  diffusion: "1 + 0.5*x"
  velocity: [5, "2*y"]
  source: "1/(0.00001 + (x - 0.3)^2 + (y - 0.2)^2)"
  exact: "x*y + x"
  boundary:
    - {curves: [outer], type: dirichlet, value: exact}
    - {curves: [hole], type: robin, alpha: "2", value: "1"}
)yaml";
  const io::Case c = io::read_case(test::write_file(dir / "case.yaml", text));
  const generator::GeneratedCloud g = generator::generate(c.flat().domain, *c.flat().metric.field, c.generator);
  solver::Problem problem = io::make_problem(c);
  ASSERT_TRUE(problem.thread_safe);
  const solver::Solution parallel = solver::solve(g.cloud, problem, c.solver);
  problem.thread_safe = false;
  const solver::Solution sequential = solver::solve(g.cloud, problem, c.solver);
  ASSERT_TRUE(parallel.summary.converged && sequential.summary.converged);
  EXPECT_GT(sequential.summary.source_means, 0u);  // the peak of f is integrated somewhere
  EXPECT_EQ(parallel.summary.source_means, sequential.summary.source_means);
  ASSERT_EQ(parallel.u.size(), sequential.u.size());
  for (std::size_t i = 0; i < parallel.u.size(); ++i) ASSERT_EQ(parallel.u[i], sequential.u[i]) << i;
  ASSERT_EQ(parallel.truncation.size(), sequential.truncation.size());
  for (std::size_t i = 0; i < parallel.truncation.size(); ++i) {
    if (!std::isnan(sequential.truncation[i])) {
      ASSERT_EQ(parallel.truncation[i], sequential.truncation[i]) << i;
    }
  }

  // k <= 0 on x > 0.5 (many nodes): both refuse naming the same, first, node.
  std::string bad = text;
  bad.replace(bad.find("\"1 + 0.5*x\""), 11, "\"0.5 - x\"");
  const io::Case cb = io::read_case(test::write_file(dir / "bad.yaml", bad));
  solver::Problem pb = io::make_problem(cb);
  auto message = [&](bool thread_safe) {
    pb.thread_safe = thread_safe;
    try {
      (void)solver::solve(g.cloud, pb, cb.solver);
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string first = message(false);
  EXPECT_NE(first.find("diffusion k = "), std::string::npos) << first;
  EXPECT_EQ(message(true), first);
}

// Solution::truncation, the rows' residual at the exact solution: zero (to rounding) where
// the solution is a quadratic, which every row reproduces; nan where no PDE is collocated
// (the Dirichlet nodes); and falling with the spacing for a smooth solution.
TEST(SolverTruncation, IsZeroForAQuadraticNanAtDirichletNodesAndFallsWithTheSpacing) {
  const std::string text = slurp(test::source_path("cases/solver/poisson-square.yaml"));
  auto run = [&](const std::string& h, const std::string& source, const std::string& exact) {
    std::string t = text;
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"h: 0.02", "h: " + h},
                                   {"\"2*pi^2*sin(pi*x)*sin(pi*y)\"", source},
                                   {"\"sin(pi*x)*sin(pi*y)\"", exact}}) {
      const auto at = t.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      if (at != std::string::npos) t.replace(at, from.size(), to);
    }
    const SolveRun s = run_text(t, "truncation");
    EXPECT_TRUE(s.summary.converged) << s.summary.message;
    EXPECT_EQ(s.truncation.size(), s.nodes);
    double largest = 0.0;
    for (std::size_t i = 0; i < std::min(s.truncation.size(), s.nodes); ++i) {
      if (s.kind[i] == core::NodeKind::Interior) {
        EXPECT_TRUE(std::isfinite(s.truncation[i])) << i;
        largest = std::max(largest, std::abs(s.truncation[i]));
      } else {
        EXPECT_TRUE(std::isnan(s.truncation[i])) << i;
      }
    }
    return largest;
  };
  // u = x^2 + 2 y^2 - x y, -Laplace(u) = -6.
  EXPECT_LT(run("0.05", "\"-6\"", "\"x^2 + 2*y^2 - x*y\""), 1e-9);
  const double coarse = run("0.05", "\"2*pi^2*sin(pi*x)*sin(pi*y)\"", "\"sin(pi*x)*sin(pi*y)\"");
  const double fine = run("0.025", "\"2*pi^2*sin(pi*x)*sin(pi*y)\"", "\"sin(pi*x)*sin(pi*y)\"");
  EXPECT_GT(coarse, 1e-4);
  EXPECT_LT(fine, 0.7 * coarse) << coarse << " " << fine;  // first order at worst (irregular stencils)
}

TEST(SolverConvergence, PoissonOnTheUnitSquareIsSecondOrder) {
  const auto runs = refine("cases/solver/poisson-square.yaml", "h: 0.02", {"h: 0.04", "h: 0.02", "h: 0.01", "h: 0.005"});
  const double order = fitted_order(runs);
  RecordProperty("order", std::to_string(order));
  EXPECT_GE(order, 1.8);
  EXPECT_LT(runs.back().errors.max_abs, 1e-4);
}

TEST(SolverConvergence, PoissonWithHolesAndMixedConditionsIsSecondOrder) {
  const auto runs = refine("cases/solver/poisson-holes.yaml", "h: 0.02", {"h: 0.04", "h: 0.02", "h: 0.01", "h: 0.005"});
  EXPECT_GE(fitted_order(runs), 1.8);
  EXPECT_GT(runs.back().summary.ghost_nodes, 0u);  // the Neumann holes
}

TEST(SolverConvergence, ConvectionDiffusionLayerOnAnisotropicCloudsConverges) {
  const std::string text = slurp(test::source_path("cases/solver/convection-layer.yaml"));
  std::vector<SolveRun> runs;
  for (double scale : {2.0, 1.0, 0.5, 0.25}) {
    std::string t = text;
    for (const char* v : {"x", "y"}) {
      const std::string from = std::string("1/min(0.05, 0.002 + 0.15*(1-") + v + "))^2";
      const std::string to = "1/(" + std::to_string(scale) + "*min(0.05, 0.002 + 0.15*(1-" + v + ")))^2";
      t.replace(t.find(from), from.size(), to);
    }
    runs.push_back(run_text(t, "layer"));
    // No oscillation: every value within the exact solution's range (to 2% of it).
    const double lo = *std::min_element(runs.back().exact.begin(), runs.back().exact.end());
    const double hi = *std::max_element(runs.back().exact.begin(), runs.back().exact.end());
    for (double u : runs.back().uh) {
      EXPECT_GE(u, lo - 0.02 * (hi - lo));
      EXPECT_LE(u, hi + 0.02 * (hi - lo));
    }
  }
  EXPECT_GE(fitted_order(runs), 1.5);
}

TEST(SolverConvergence, PoissonOnTheGradedPlateCloudConverges) {
  // The graded metric of cases/generator/plate-with-holes.yaml (spacing 0.012 at the holes
  // to 0.06 away), scaled by 1, 1/2, 1/4.
  const std::string text = slurp(test::source_path("cases/solver/poisson-holes.yaml"));
  const std::string graded = "min(0.06, 0.012 + 0.12*min(abs(sqrt((x-0.5)^2+(y-0.5)^2)-0.2), abs(sqrt((x-1.4)^2+(y-0.5)^2)-0.25)))";
  std::vector<SolveRun> runs;
  for (const char* scale : {"1", "0.5", "0.25"}) {
    std::string t = text;
    t.replace(t.find("h: 0.02"), 7, std::string("h: \"") + scale + "*" + graded + "\"");
    runs.push_back(run_text(t, "graded"));
    EXPECT_TRUE(runs.back().summary.converged);
  }
  EXPECT_GE(fitted_order(runs), 1.8);
}

class Unresolved : public ::testing::TestWithParam<double> {};

TEST_P(Unresolved, ConvectionDominatedLayersDoNotOscillate) {
  const double eps = GetParam();  // global Peclet |a| L / eps up to 1.4e4
  std::string t = slurp(test::source_path("cases/solver/convection-layer.yaml"));
  const std::string e = std::to_string(eps);
  auto replace_all = [&t](const std::string& from, const std::string& to) {
    for (std::size_t at = t.find(from); at != std::string::npos; at = t.find(from, at + to.size())) t.replace(at, from.size(), to);
  };
  replace_all("0.01)", e + ")");
  replace_all("diffusion: 0.01", "diffusion: " + e);
  replace_all("exp(-100)", "exp(-1/" + e + ")");
  // The anisotropic tensor metric becomes a uniform h = 0.05 (a cloud that does not resolve the layers).
  const std::size_t begin = t.find("  tensor:\n"), end = t.find("problem:");
  t.replace(begin, end - begin, "  h: 0.05\n");
  const SolveRun r = run_text(t, "unresolved");
  ASSERT_TRUE(r.summary.converged);
  EXPECT_GT(r.summary.max_peclet, 1.0);
  const double lo = *std::min_element(r.exact.begin(), r.exact.end());
  const double hi = *std::max_element(r.exact.begin(), r.exact.end());
  const double over = *std::max_element(r.uh.begin(), r.uh.end()) - hi;
  const double under = lo - *std::min_element(r.uh.begin(), r.uh.end());
  EXPECT_LT(over, 0.03 * (hi - lo));
  EXPECT_LT(under, 0.03 * (hi - lo));
}

INSTANTIATE_TEST_SUITE_P(Peclet, Unresolved, ::testing::Values(1e-2, 1e-3, 1e-4));

std::string with_solver(std::string t, const std::string& solver_map);

// Least-squares collocation (a second row per node on larger stencils, weight 0.1) keeps the
// square scheme's accuracy where that is sound: second order on the unit square and with
// Neumann holes (ghost nodes), errors within 2% of the square solve's.
TEST(SolverLeastSquares, KeepsSecondOrderAndTheSquareSchemesErrors) {
  for (const char* file : {"cases/solver/poisson-square.yaml", "cases/solver/poisson-holes.yaml"}) {
    const std::string text = slurp(test::source_path(file));
    std::vector<SolveRun> runs;
    for (const char* h : {"h: 0.04", "h: 0.02", "h: 0.01"}) {
      std::string t = text;
      t.replace(t.find("h: 0.02"), 7, h);
      const SolveRun square = run_text(t, "ls-square");
      const auto section = t.find("\nsolver:\n");
      runs.push_back(run_text(section != std::string::npos ? t.replace(section, 9, "\nsolver:\n  collocation: least_squares\n")
                                                           : with_solver(t, "{collocation: least_squares}"),
                              "ls"));
      ASSERT_TRUE(runs.back().summary.converged) << file << ": " << runs.back().summary.message;
      EXPECT_GT(runs.back().summary.collocation_rows, runs.back().nodes) << file;  // more rows than nodes
      EXPECT_NEAR(runs.back().errors.max_abs, square.errors.max_abs, 0.02 * square.errors.max_abs) << file << " " << h;
    }
    EXPECT_GE(fitted_order(runs), 1.8) << file;
  }
}

// A closed surface without reaction fixes its mean through a multiplier, which least squares
// does not: the solve says so instead of solving something else.
// collocation: auto (the default) takes least squares where some PDE row has convection and
// the system is solved directly in one process; square on a Poisson problem, with PETSc, or
// when asked.
TEST(SolverLeastSquares, AutoChoosesLeastSquaresWhereThereIsConvection) {
  const std::string layer = slurp(test::source_path("cases/solver/convection-layer.yaml"));
  const std::string poisson = slurp(test::source_path("cases/solver/poisson-holes.yaml"));
  const SolveRun chosen = run_text(layer, "auto-layer");
  ASSERT_TRUE(chosen.summary.converged) << chosen.summary.message;
  EXPECT_GT(chosen.summary.collocation_rows, chosen.uh.size());
  const SolveRun asked = run_text(with_solver(layer, "{collocation: least_squares}"), "ls-layer");
  EXPECT_EQ(asked.uh, chosen.uh);
  EXPECT_EQ(run_text(with_solver(layer, "{collocation: square}"), "square-layer").summary.collocation_rows, 0u);
  EXPECT_EQ(run_text(poisson, "auto-poisson").summary.collocation_rows, 0u);
  if (solver::kPetscBuilt) {
    EXPECT_EQ(run_text(with_solver(layer, "{linear_solver: petsc}"), "petsc-layer").summary.collocation_rows, 0u);
  }
}

// Corner enrichment (the default) on the slit (u = r^(1/2) sin(theta / 2), exactly the tip's
// singular function): the rows near the tip fit it, and the max error falls from the
// tip's O(h^(1/2)) (corner_singularities: none) to that of the smooth part.
TEST(SolverCorners, EnrichingTheRowsAtTheSlitsTipRemovesItsError) {
  const std::string slit = slurp(test::source_path("cases/benchmarks/slit.yaml"));
  const SolveRun plain = run_text(with_solver(slit, "{corner_singularities: none}"), "slit-plain");
  const SolveRun enriched = run_text(slit, "slit-enriched");
  ASSERT_TRUE(enriched.summary.converged) << enriched.summary.message;
  EXPECT_EQ(plain.summary.singular_corners, 0u);
  EXPECT_EQ(enriched.summary.singular_corners, 1u);
  EXPECT_GT(enriched.summary.enriched_rows, enriched.nodes / 10);
  EXPECT_GT(plain.errors.max_abs, 1e-2);
  EXPECT_LT(enriched.errors.max_abs, 1e-2 * plain.errors.max_abs);
}

// The case `text` (its metric `h: 0.1`) solved at h = 0.1, 0.05 and 0.025, each converged.
void halving_runs(const std::string& text, const std::string& name, std::vector<SolveRun>& runs) {
  for (const char* h : {"h: 0.1", "h: 0.05", "h: 0.025"}) {
    std::string u = text;
    u.replace(u.find("h: 0.1"), 6, h);
    runs.push_back(run_text(u, name));
    ASSERT_TRUE(runs.back().summary.converged) << runs.back().summary.message;
  }
}

// A singular solution with a smooth part, u = r^(2/3) sin(2 theta / 3) + exp(x + y) on the
// L-shape: the enriched rows must stay consistent for the smooth part too (the fit is exact
// for the corner's function, not for u), so the max error falls at second order on uniform
// clouds (without enrichment: about h^(2/3)).
TEST(SolverCorners, ASingularSolutionWithASmoothPartConvergesAtSecondOrder) {
  std::string t = slurp(test::source_path("cases/benchmarks/lshape.yaml"));
  t.replace(t.find("source: \"0\""), 11, "source: \"-2*exp(x+y)\"");
  const std::string angle = "atan2(y, x) + 2*pi : atan2(y, x)))";
  t.insert(t.find(angle) + angle.size(), " + exp(x+y)");
  std::vector<SolveRun> runs;
  ASSERT_NO_FATAL_FAILURE(halving_runs(t, "lshape-smooth", runs));
  for (const SolveRun& r : runs) EXPECT_GT(r.summary.enriched_rows, 0u);
  EXPECT_GE(fitted_order(runs), 1.8);
  EXPECT_LT(runs.back().errors.max_abs, 3e-5);
}

// Flux conditions on both edges of the L-shape's re-entrant corner (u = r^(2/3)
// cos(2 theta / 3) + x y, its flux data from u) and on one of them (Dirichlet on the other,
// lambda = 1/3, u = r^(1/3) cos(theta / 3) + x y): the corner's own node has neither a PDE
// nor a normal derivative, and its row is the enriched fit's value over its neighbours.
// Second order on uniform clouds; without enrichment the corner's flux row is inconsistent
// and the error does not fall (measured 1.5e-3 and 2.4e-2 at every adaptive level from 3 on).
TEST(SolverCorners, AFluxCornersNodeTakesItsFitsValueAndConvergesAtSecondOrder) {
  const std::string ell = R"(geometry:
  curves:
    - {id: a, type: polyline, points: [CURVE_A]}
    - {id: b, type: polyline, points: [CURVE_B]}
  loops:
    - [a, b]
metric:
  h: 0.1
problem:
  pde: poisson
  source: "0"
  exact: "(x^2 + y^2)^(POWER) * cos(LAMBDA * (atan2(y, x) < 0 ? atan2(y, x) + 2*pi : atan2(y, x))) + x*y"
  boundary:
    - {curves: [b], type: dirichlet, value: exact}
    - {curves: [a], type: neumann, value: exact}
output:
  dir: out/flux-corner
)";
  struct Variant {
    const char *a, *b, *power, *lambda;
  };
  for (const Variant& v : {Variant{"[-1, -1], [0, -1], [0, 0], [1, 0]", "[1, 0], [1, 1], [-1, 1], [-1, -1]", "1/3", "2/3"},
                           Variant{"[0, 0], [1, 0]", "[1, 0], [1, 1], [-1, 1], [-1, -1], [0, -1], [0, 0]", "1/6", "1/3"}}) {
    std::string t = ell;
    for (const auto& [key, value] :
         std::vector<std::pair<std::string, std::string>>{{"CURVE_A", v.a}, {"CURVE_B", v.b}, {"POWER", v.power}, {"LAMBDA", v.lambda}})
      t.replace(t.find(key), key.size(), value);
    std::vector<SolveRun> runs;
    ASSERT_NO_FATAL_FAILURE(halving_runs(t, "flux-corner", runs));
    for (const SolveRun& r : runs) EXPECT_EQ(r.summary.singular_corners, 1u) << v.lambda;
    EXPECT_GE(fitted_order(runs), 1.8) << v.lambda;
    const SolveRun plain = run_text(with_solver(t.replace(t.find("h: 0.1"), 6, "h: 0.025"), "{corner_singularities: none}"), "flux-plain");
    EXPECT_GT(plain.errors.max_abs, 100 * runs.back().errors.max_abs) << v.lambda;
  }
}

TEST(SolverLeastSquares, RefusesAClosedSurfaceWhoseMeanIsFixed) {
  const std::string t = slurp(test::source_path("cases/surfaces/sphere.yaml")) + "solver: {collocation: least_squares}\n";
  const auto dir = test::temp_dir("solver-ls-sphere");
  const io::Case c = io::read_case(test::write_file(dir / "case.yaml", t));
  const solver::Solution s = solver::solve(io::generate(c).result.cloud, io::make_problem(c), c.solver);
  EXPECT_FALSE(s.summary.converged);
  EXPECT_NE(s.summary.message.find("least-squares collocation does not fix a mean"), std::string::npos) << s.summary.message;
}

TEST(SolverLinear, IterativeSolverAgreesWithDirect) {
  std::string t = slurp(test::source_path("cases/solver/poisson-holes.yaml"));
  const SolveRun direct = run_text(t, "direct");
  t.replace(t.find("output:"), 7, "solver: {linear_solver: iterative}\noutput:");
  const SolveRun iterative = run_text(t, "iterative");
  ASSERT_TRUE(iterative.summary.converged) << iterative.summary.message;
  EXPECT_GT(iterative.summary.iterations, 0);
  double diff = 0;
  for (std::size_t i = 0; i < direct.uh.size(); ++i) diff = std::max(diff, std::abs(direct.uh[i] - iterative.uh[i]));
  EXPECT_LT(diff, 1e-7);
}

// PETSc (BiCGSTAB + BoomerAMG by default) gives the direct solution within its tolerance, on
// a Poisson problem with holes and on a convection-dominated (non-symmetric) one.
std::string with_solver(std::string t, const std::string& solver_map) {
  t.replace(t.find("\noutput:"), 8, "\nsolver: " + solver_map + "\noutput:");
  return t;
}

TEST(SolverPetsc, AgreesWithTheDirectSolverOnPoissonAndConvectionDiffusion) {
  if (!solver::kPetscBuilt) GTEST_SKIP() << "built without PETSc";
  for (const char* file : {"cases/solver/poisson-holes.yaml", "cases/solver/convection-layer.yaml"}) {
    const std::string t = slurp(test::source_path(file));
    // Square collocation for both (auto takes least squares for convection with the direct
    // solver only).
    const SolveRun direct = run_text(with_solver(t, "{collocation: square}"), "petsc-direct");
    const SolveRun petsc = run_text(with_solver(t, "{linear_solver: petsc, collocation: square}"), "petsc");
    ASSERT_TRUE(petsc.summary.converged) << file << ": " << petsc.summary.message;
    EXPECT_EQ(petsc.summary.linear_solver, "PETSc bcgs + hypre boomeramg");
    EXPECT_GT(petsc.summary.iterations, 0);
    EXPECT_LT(petsc.summary.residual, 1e-9);
    double diff = 0, scale = 0;
    for (std::size_t i = 0; i < direct.uh.size(); ++i) {
      diff = std::max(diff, std::abs(direct.uh[i] - petsc.uh[i]));
      scale = std::max(scale, std::abs(direct.uh[i]));
    }
    EXPECT_LT(diff, 1e-7 * scale) << file;
  }
}

// The multigrid's iteration count does not grow with the system: 16x the nodes, at most
// twice the iterations (bench/solver_bench measures 1e4 to 1e6).
TEST(SolverPetsc, IterationsStayBoundedAsTheCloudGrows) {
  if (!solver::kPetscBuilt) GTEST_SKIP() << "built without PETSc";
  std::string t = slurp(test::source_path("cases/solver/poisson-square.yaml"));
  t.replace(t.find("linear_solver: auto"), 19, "linear_solver: petsc");
  const SolveRun coarse = run_text(t, "petsc-coarse");
  t.replace(t.find("h: 0.02"), 7, "h: 0.005");
  const SolveRun fine = run_text(t, "petsc-fine");
  ASSERT_TRUE(coarse.summary.converged && fine.summary.converged);
  EXPECT_GT(fine.nodes, 15 * coarse.nodes);
  EXPECT_LE(fine.summary.iterations, 2 * coarse.summary.iterations) << coarse.summary.iterations << " -> " << fine.summary.iterations;
  EXPECT_LT(fine.errors.max_abs, coarse.errors.max_abs / 10.0);
}

// The case's petsc_options are PETSc's own, and the PETSC_OPTIONS environment variable
// overrides them.
TEST(SolverPetsc, TakesTheCasesOptionsAndThenTheEnvironments) {
  if (!solver::kPetscBuilt) GTEST_SKIP() << "built without PETSc";
  const std::string t = with_solver(slurp(test::source_path("cases/solver/poisson-holes.yaml")),
                                    "{linear_solver: petsc, petsc_options: \"-ksp_type gmres -pc_type jacobi\"}");
  const SolveRun given = run_text(t, "petsc-options");
  ASSERT_TRUE(given.summary.converged) << given.summary.message;
  EXPECT_EQ(given.summary.linear_solver, "PETSc gmres + jacobi");
  ::setenv("PETSC_OPTIONS", "-ksp_type fgmres", 1);
  const SolveRun env = run_text(t, "petsc-env");
  ::unsetenv("PETSC_OPTIONS");
  ASSERT_TRUE(env.summary.converged) << env.summary.message;
  EXPECT_EQ(env.summary.linear_solver, "PETSc fgmres + jacobi");
  // Neither leaks into the next solve.
  const SolveRun plain =
      run_text(with_solver(slurp(test::source_path("cases/solver/poisson-holes.yaml")), "{linear_solver: petsc}"), "petsc-plain");
  EXPECT_EQ(plain.summary.linear_solver, "PETSc bcgs + hypre boomeramg");
}

TEST(SolverLinear, NonConvergenceIsReportedNotSilent) {
  std::string t = slurp(test::source_path("cases/solver/poisson-holes.yaml"));
  t.replace(t.find("output:"), 7, "solver: {linear_solver: iterative, max_iterations: 1}\noutput:");
  const SolveRun r = run_text(t, "noconv");
  EXPECT_FALSE(r.summary.converged);
  EXPECT_NE(r.summary.message.find("did not converge"), std::string::npos) << r.summary.message;
}

TEST(Stencils, NeverReachAcrossACrack) {
  const io::Case c = io::read_case(test::source_path("cases/generator/cracked-plate.yaml"));
  const generator::Domain domain = c.flat().domain;
  const generator::GeneratedCloud g = generator::generate(domain, *c.flat().metric.field, c.generator);
  const solver::StencilBuilder builder(g.cloud);
  std::size_t near_crack = 0;
  for (std::size_t i = 0; i < g.cloud.size(); ++i) {
    const auto& p = g.cloud.uv[i];
    if (g.cloud.kind[i] != core::NodeKind::Interior || p.x() > 0.45 || std::abs(p.y() - 0.5) > 0.05) continue;
    ++near_crack;
    const auto st = builder.build(static_cast<int>(i), 12);
    EXPECT_EQ(st.size(), 12u);
    for (int j : st) {
      const auto& q = g.cloud.uv[j];
      // Crack faces sit 1e-4 metric units off y = 0.5: a node on a face counts as its side.
      EXPECT_GE((p.y() - 0.5) * (q.y() - 0.5), 0.0) << "node " << i << " reaches across the crack to " << j;
    }
  }
  EXPECT_GT(near_crack, 10u);
}

TEST(Stencils, BalanceSurroundsInteriorNodes) {
  const io::Case c = io::read_case(test::source_path("cases/generator/plate-with-holes.yaml"));
  const generator::Domain domain = c.flat().domain;
  const generator::GeneratedCloud g = generator::generate(domain, *c.flat().metric.field, c.generator);
  const solver::StencilBuilder builder(g.cloud);
  for (std::size_t i = 0; i < g.cloud.size(); i += 7) {
    if (g.cloud.kind[i] != core::NodeKind::Interior) continue;
    const auto st = builder.build(static_cast<int>(i), 12);
    int quadrants[4] = {0, 0, 0, 0};
    for (int j : st) {
      const auto d = g.cloud.uv[j] - g.cloud.uv[i];
      if (j != static_cast<int>(i)) ++quadrants[(d.x() >= 0 ? 0 : 1) + (d.y() >= 0 ? 0 : 2)];
    }
    for (int q : quadrants) EXPECT_GT(q, 0) << "interior node " << i;
  }
}

}  // namespace
}  // namespace mfp
