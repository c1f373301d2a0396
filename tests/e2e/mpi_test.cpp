// Runs across processes: `mpirun -np 2 mfp solve|adapt` gives the single-process results
// within the solver's tolerance, says it ran on two processes, and only rank 0 writes.
#include "cli_support.hpp"
#include "mfp/solver/options.hpp"
#include "support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>

namespace mfp {
namespace {

using test::CliRun;
using test::csv_rows;
using test::run_mfp;
using test::slurp;

// mpirun -np 2 mfp ARGS (Open MPI; allowed as root, more processes than cores allowed).
CliRun run_mpi(const std::string& args, const std::filesystem::path& dir) {
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  return run_mfp(args, dir, "mpirun -np 2 --oversubscribe");
}

// The column `name` of cloud.csv as numbers.
std::vector<double> column(const std::filesystem::path& csv, const std::string& name) {
  std::string header;
  const auto rows = csv_rows(csv, &header);
  std::vector<std::string> names;
  std::stringstream h(header);
  for (std::string v; std::getline(h, v, ',');) names.push_back(v);
  const auto at = std::find(names.begin(), names.end(), name) - names.begin();
  std::vector<double> out;
  for (const auto& r : rows) out.push_back(std::stod(r.at(static_cast<std::size_t>(at))));
  return out;
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class Mpi : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!solver::kPetscBuilt) GTEST_SKIP() << "built without PETSc";
    if (std::system("command -v mpirun >/dev/null 2>&1") != 0) GTEST_SKIP() << "mpirun is not installed (scripts/install-deps.sh)";
  }
};

TEST_F(Mpi, SolveOnTwoProcessesMatchesOneProcess) {
  const auto dir = test::temp_dir("mpi-solve");
  std::string t = slurp(test::source_path("cases/solver/poisson-holes.yaml"));
  t.replace(t.find("\noutput:"), 8, "\nsolver: {linear_solver: petsc}\noutput:");
  const std::string path = test::write_file(dir / "case.yaml", t);
  const CliRun one = run_mfp("solve " + path + " -o " + (dir / "one").string(), dir);
  ASSERT_EQ(one.code, 0) << one.err;
  const CliRun two = run_mpi("solve " + path + " -o " + (dir / "two").string(), dir);
  ASSERT_EQ(two.code, 0) << two.err;
  // Rank 0 alone prints (one result line) and writes.
  EXPECT_EQ(count_of(two.out, "solve: "), 1u) << two.out;
  EXPECT_NE(two.out.find("on 2 processes"), std::string::npos) << two.out;
  const auto summary = nlohmann::json::parse(slurp(dir / "two" / "summary.json"));
  EXPECT_EQ(summary.at("solve").at("ranks").get<int>(), 2);
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "one" / "summary.json")).at("solve").at("ranks").get<int>(), 1);
  // The same cloud (replicated), the same solution within the solver's tolerance.
  EXPECT_EQ(column(dir / "one" / "cloud.csv", "x"), column(dir / "two" / "cloud.csv", "x"));
  const std::vector<double> u1 = column(dir / "one" / "cloud.csv", "uh"), u2 = column(dir / "two" / "cloud.csv", "uh");
  ASSERT_EQ(u1.size(), u2.size());
  double diff = 0;
  for (std::size_t i = 0; i < u1.size(); ++i) diff = std::max(diff, std::abs(u1[i] - u2[i]));
  EXPECT_LT(diff, 1e-7);
  EXPECT_GT(summary.at("solve").at("linear_solver").at("iterations").get<int>(), 0);
}

// A direct solve across processes is PETSc's LU through MUMPS; Eigen's iterative solver,
// which runs in one process, is refused on one line (rank 0's) with exit code 2.
TEST_F(Mpi, DirectSolvesThroughMumpsAndEigensIterativeIsRefused) {
  const auto dir = test::temp_dir("mpi-direct");
  std::string t = slurp(test::source_path("cases/solver/poisson-holes.yaml"));
  const std::string path = test::write_file(dir / "case.yaml", t);
  const CliRun direct = run_mpi("solve " + path + " -o " + (dir / "direct").string(), dir);
  ASSERT_EQ(direct.code, 0) << direct.err;
  EXPECT_NE(direct.out.find("PETSc preonly + lu (mumps)"), std::string::npos) << direct.out;
  t.replace(t.find("\noutput:"), 8, "\nsolver: {linear_solver: iterative}\noutput:");
  const std::string bad = test::write_file(dir / "iterative.yaml", t);
  const CliRun refused = run_mpi("solve " + bad + " -o " + (dir / "bad").string(), dir);
  EXPECT_NE(refused.code, 0);
  EXPECT_EQ(count_of(refused.err, "mfp: "), 1u) << refused.err;
  EXPECT_NE(refused.err.find("iterative.yaml:"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("solver.linear_solver: iterative (Eigen's BiCGSTAB) runs in one process"), std::string::npos) << refused.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad"));
}

// An adaptive run on two processes: level 0 as in one process (to the solver's rounding),
// the later levels close (their clouds follow metrics that differ by that rounding), one
// convergence table, each level recording its two processes. With the square scheme on
// both (one process takes least squares on anisotropic levels by default, several cannot).
TEST_F(Mpi, AdaptOnTwoProcessesFollowsTheSingleProcessRun) {
  const auto dir = test::temp_dir("mpi-adapt");
  std::string text = test::small_lshape(3);
  text.replace(text.find("\nadapt:"), 7, "\nsolver: {collocation: square}\nadapt:");
  const std::string path = test::write_file(dir / "lshape.yaml", text);
  const CliRun one = run_mfp("adapt " + path + " --no-progress -o " + (dir / "one").string(), dir);
  ASSERT_EQ(one.code, 0) << one.err;
  const CliRun two = run_mpi("adapt " + path + " --no-progress -o " + (dir / "two").string(), dir);
  ASSERT_EQ(two.code, 0) << two.err;
  EXPECT_EQ(count_of(two.out, "stopped: "), 1u) << two.out;
  const auto a = csv_rows(dir / "one" / "convergence.csv"), b = csv_rows(dir / "two" / "convergence.csv");
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(a[0][1], b[0][1]);  // level 0: the same cloud
  EXPECT_NEAR(std::stod(b[0][2]), std::stod(a[0][2]), 1e-9 * std::stod(a[0][2]));
  for (std::size_t k = 1; k < 3; ++k) {
    EXPECT_NEAR(std::stod(b[k][1]), std::stod(a[k][1]), 0.05 * std::stod(a[k][1])) << "level " << k;
    EXPECT_NEAR(std::stod(b[k][2]), std::stod(a[k][2]), 0.25 * std::stod(a[k][2])) << "level " << k;
  }
  for (int k = 0; k < 3; ++k) {
    const auto level = nlohmann::json::parse(slurp(dir / "two" / ("level-0" + std::to_string(k)) / "level.json"));
    EXPECT_EQ(level.at("solve").at("ranks").get<int>(), 2) << "level " << k;
  }
}

}  // namespace
}  // namespace mfp
