// The adaptive benchmarks' acceptance figures (issue 5) that the loop reaches; see
// docs/adapt.md "Where it stands" for those it does not reach yet.
#include "cli_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace mfp {
namespace {

namespace fs = std::filesystem;
using test::csv_rows;
using test::run_mfp;
using test::slurp;

struct Level {
  double points, err_max;
};

std::vector<Level> table(const fs::path& dir) {
  std::vector<Level> out;
  for (const auto& row : csv_rows(dir / "convergence.csv")) out.push_back({std::stod(row[1]), std::stod(row[2])});
  return out;
}

// Points the run needs for the error e: log-log interpolation between the levels that
// bracket it (infinity when the run never reaches e).
double points_for(const std::vector<Level>& run, double e) {
  for (std::size_t k = 1; k < run.size(); ++k)
    if (run[k].err_max <= e) {
      if (run[k - 1].err_max <= e) return run[k - 1].points;
      const double t = std::log(run[k - 1].err_max / e) / std::log(run[k - 1].err_max / run[k].err_max);
      return std::exp(std::log(run[k - 1].points) + t * std::log(run[k].points / run[k - 1].points));
    }
  return INFINITY;
}

// h1 / h2 of the metric in cloud.csv's m11, m12, m22 columns (7, 8, 9).
double stretch(const std::vector<std::string>& row) {
  const double a = std::stod(row[7]), b = std::stod(row[8]), c = std::stod(row[9]);
  const double mean = 0.5 * (a + c), dev = std::hypot(0.5 * (a - c), b);
  return std::sqrt((mean + dev) / (mean - dev));
}

// Boundary layer, eps = 0.01: anisotropic adaptation reaches the error of isotropic
// adaptation with at least 2x fewer points, and its cloud is stretched (h1/h2 >= 10) in
// the layers along x = 1 and y = 1.
TEST(Benchmarks, BoundaryLayerAnisotropicNeedsHalfThePointsOfIsotropic) {
  const auto dir = test::temp_dir("bench-bl");
  std::string text = slurp(test::source_path("cases/benchmarks/boundary-layer-001.yaml"));
  text.replace(text.find("levels: 8"), 9, "levels: 5");
  const std::string aniso = test::write_file(dir / "aniso.yaml", text);
  text.replace(text.find("levels: 5"), 9, "levels: 6\n  anisotropic: false");
  const std::string iso = test::write_file(dir / "iso.yaml", text);
  ASSERT_EQ(run_mfp("adapt " + aniso + " -o " + (dir / "aniso").string() + " --no-progress", dir).code, 0);
  ASSERT_EQ(run_mfp("adapt " + iso + " -o " + (dir / "iso").string() + " --no-progress", dir).code, 0);
  const auto a = table(dir / "aniso"), i = table(dir / "iso");
  ASSERT_EQ(a.size(), 5u);
  ASSERT_EQ(i.size(), 6u);
  const double target = i.back().err_max;
  const double ratio = i.back().points / points_for(a, target);
  RecordProperty("iso_points", static_cast<int>(i.back().points));
  RecordProperty("points_ratio", std::to_string(ratio));
  EXPECT_GE(ratio, 2.0) << "isotropic: " << i.back().points << " points for " << target;

  std::vector<double> layer;
  for (const auto& row : csv_rows(dir / "aniso" / "level-04" / "cloud.csv")) {
    if (row[1] != "interior") continue;
    const double dx = 1.0 - std::stod(row[2]), dy = 1.0 - std::stod(row[3]);
    if ((dx < 0.05) != (dy < 0.05)) layer.push_back(stretch(row));  // in one layer, off the corner
  }
  ASSERT_GT(layer.size(), 1000u);
  std::nth_element(layer.begin(), layer.begin() + layer.size() / 2, layer.end());
  EXPECT_GE(layer[layer.size() / 2], 10.0) << "median h1/h2 in the layers";
}

// Peak: the adaptive run (cases/benchmarks/peak.yaml: isotropic, third-derivative metric,
// lp 1) reaches a max error of 1e-3 with at most a quarter of the points the uniform run
// needs. The uniform run still has more than 1e-3 at 103173 points, so it needs more than
// that; the adaptive run must reach 1e-3 below a quarter of it.
TEST(Benchmarks, PeakReachesOneThousandthWithAQuarterOfTheUniformPoints) {
  const auto dir = test::temp_dir("bench-peak");
  std::string text = slurp(test::source_path("cases/benchmarks/peak.yaml"));
  text.replace(text.find("levels: 8"), 9, "levels: 5");
  const std::string adaptive = test::write_file(dir / "adaptive.yaml", text);
  text.replace(text.find("max_points: 60000"), 17, "max_points: 150000\n  mode: uniform");
  const std::string uniform = test::write_file(dir / "uniform.yaml", text);
  ASSERT_EQ(run_mfp("adapt " + adaptive + " -o " + (dir / "adaptive").string() + " --no-progress", dir).code, 0);
  ASSERT_EQ(run_mfp("adapt " + uniform + " -o " + (dir / "uniform").string() + " --no-progress", dir).code, 0);
  const auto a = table(dir / "adaptive"), u = table(dir / "uniform");
  ASSERT_EQ(u.size(), 5u);
  EXPECT_GT(u.back().err_max, 1e-3) << "the uniform run reached 1e-3 at " << u.back().points << " points";
  const double needed = points_for(a, 1e-3);
  RecordProperty("adaptive_points_for_1e-3", std::to_string(needed));
  EXPECT_LE(needed, u.back().points / 4.0) << "adaptive: " << needed << " points for 1e-3; uniform: more than " << u.back().points;
  // The adaptive error falls level after level from level 2 on.
  for (std::size_t k = 3; k < a.size(); ++k) EXPECT_LT(a[k].err_max, a[k - 1].err_max) << "level " << k;
}

}  // namespace
}  // namespace mfp
