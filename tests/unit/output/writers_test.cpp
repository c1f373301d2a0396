#include "mfp/io/writers.hpp"
#include "mfp/io/adapt_output.hpp"
#include "mfp/io/plot.hpp"

#include "support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace mfp::io {
namespace {

TEST(Writers, FormatDoubleRoundTrips) {
  for (double v : {0.1, 1.0 / 3.0, -2.5e-300, 6.02214076e23, 0.0}) EXPECT_EQ(std::stod(format_double(v)), v);
}

TEST(Writers, CloudCsvHasTheDocumentedColumns) {
  core::PointCloud c;
  c.curve_names = {"outer"};
  c.add({0.5, 0.25}, {0.5, 0.25, 0}, core::NodeKind::Control, 0, {0, -1}, core::Metric2(4, 0, 4));
  c.add({0.1, 0.2}, {0.1, 0.2, 0}, core::NodeKind::Interior, -1, {0, 0}, core::Metric2(100, 1, 100));
  generator::NodeQuality q;
  q.alpha = {0.01, 0.9};
  q.nc = {0, 4};
  const std::string csv = cloud_csv(c, q);
  std::istringstream in(csv);
  std::string header, row0, row1;
  std::getline(in, header);
  std::getline(in, row0);
  std::getline(in, row1);
  EXPECT_EQ(header, "id,kind,x,y,z,pu,pv,m11,m12,m22,curve,nx,ny,alpha,nc,patch");
  EXPECT_EQ(row0, "0,control,0.5,0.25,0,0.5,0.25,4,0,4,outer,0,-1,0.01,0,");
  EXPECT_EQ(row1, "1,interior,0.1,0.2,0,0.1,0.2,100,1,100,,0,0,0.9,4,");
}

TEST(Writers, OutputSetWritesNothingUntilCommitted) {
  const auto dir = test::temp_dir("outset");
  {
    OutputSet out(dir / "run");
    out.add("a.txt", "hello");
    EXPECT_FALSE(std::filesystem::exists(dir / "run" / "a.txt"));
  }  // dropped without commit: the temporary is removed
  EXPECT_FALSE(std::filesystem::exists(dir / "run" / "a.txt"));
  EXPECT_TRUE(std::filesystem::is_empty(dir / "run"));
  OutputSet out(dir / "run");
  out.add("a.txt", "hello");
  out.commit();
  std::ifstream in(dir / "run" / "a.txt");
  std::string s;
  in >> s;
  EXPECT_EQ(s, "hello");
}

}  // namespace
}  // namespace mfp::io

namespace mfp::io {
namespace {

// Error at equal points: log-log interpolation inside the curve, the fitted rate beyond it.
TEST(Plot, LogLogAtInterpolatesAndExtrapolatesAlongTheRate) {
  // err = 10 N^-1 at N = 10, 100, 1000.
  const std::vector<std::pair<double, double>> curve{{10, 1.0}, {100, 0.1}, {1000, 0.01}};
  bool extrapolated = true;
  EXPECT_NEAR(loglog_at(curve, 100, 4, &extrapolated), 0.1, 1e-12);
  EXPECT_FALSE(extrapolated);
  EXPECT_NEAR(loglog_at(curve, std::sqrt(10.0 * 100.0), 4, &extrapolated), std::sqrt(0.1), 1e-12);
  EXPECT_FALSE(extrapolated);
  EXPECT_NEAR(loglog_at(curve, 1e4, 4, &extrapolated), 1e-3, 1e-12);
  EXPECT_TRUE(extrapolated);
  EXPECT_NEAR(loglog_at(curve, 1.0, 4, &extrapolated), 10.0, 1e-9);
  EXPECT_TRUE(extrapolated);
  EXPECT_TRUE(std::isnan(loglog_at({{10, 1.0}}, 100, 4)));
}

// level.json says whether the next metric needed a fit (an isotropic metric sized by the
// defect does not), and reads back what it wrote; files of earlier versions read as a fit.
TEST(LevelJson, RecordsWhetherTheFitRanAndReadsItBack) {
  LevelRecord r;
  r.points = 10;
  r.has_next = true;
  r.fit_ran = false;
  const nlohmann::json j = to_json(r);
  EXPECT_FALSE(j.at("fit").at("ran").get<bool>());
  EXPECT_FALSE(level_record_from_json(j).fit_ran);
  r.fit_ran = true;
  nlohmann::json old = to_json(r);
  EXPECT_TRUE(level_record_from_json(old).fit_ran);
  old["fit"].erase("ran");
  EXPECT_TRUE(level_record_from_json(old).fit_ran);
  // The report shows no fit cost or iterations for a level whose fit did not run.
  r.fit_ran = false;
  r.fit_final_cost = 12.5;
  ReportRun run;
  run.levels = {r};
  EXPECT_EQ(adapt_report_html("c", {run}).find("1.250e+01"), std::string::npos);
}

// level.json records the level's linear solve (solver, iterations, residual, processes) and
// reads it back; a record of an earlier version without it reads as one process.
TEST(LevelJson, RecordsTheLinearSolveAndItsProcesses) {
  LevelRecord r;
  r.points = 10;
  r.linear_solver = "PETSc bcgs + hypre boomeramg";
  r.iterations = 7;
  r.residual = 3e-11;
  r.ranks = 2;
  nlohmann::json j = to_json(r);
  EXPECT_EQ(j.at("solve").at("ranks").get<int>(), 2);
  const LevelRecord back = level_record_from_json(j);
  EXPECT_EQ(back.linear_solver, r.linear_solver);
  EXPECT_EQ(back.iterations, 7);
  EXPECT_EQ(back.residual, 3e-11);
  EXPECT_EQ(back.ranks, 2);
  j.erase("solve");
  EXPECT_EQ(level_record_from_json(j).ranks, 1);
  EXPECT_EQ(level_record_from_json(j).linear_solver, "");
}

}  // namespace
}  // namespace mfp::io
