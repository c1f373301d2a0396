#include "mfp/io/writers.hpp"
#include "mfp/io/adapt_output.hpp"
#include "mfp/io/plot.hpp"

#include "support.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <cstring>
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

// The appended array `name` of a VTU written by cloud_vtu: its declared components, and its
// values read back from the raw block (the UInt64 header of zlib blocks, then the blocks).
template <typename T>
std::vector<T> vtu_array(const std::string& vtu, const std::string& name, int* components = nullptr) {
  const std::size_t at = vtu.find("Name=\"" + name + "\"");
  if (at == std::string::npos) return {};
  const std::size_t comp = vtu.find("NumberOfComponents=\"", at) + 20;
  if (components) *components = std::stoi(vtu.substr(comp));
  const std::size_t off = vtu.find("offset=\"", at) + 8;
  const char* p = vtu.data() + vtu.find("<AppendedData encoding=\"raw\">\n_") + 31 + std::stoul(vtu.substr(off));
  std::uint64_t head[3];
  std::memcpy(head, p, sizeof head);
  const std::uint64_t blocks = head[0], block = head[1], last = head[2];
  std::vector<std::uint64_t> sizes(blocks);
  std::memcpy(sizes.data(), p + sizeof head, blocks * sizeof(std::uint64_t));
  const char* data = p + sizeof head + blocks * sizeof(std::uint64_t);
  std::string raw;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    uLongf size = static_cast<uLongf>(b + 1 == blocks && last > 0 ? last : block);
    std::string out(size, '\0');
    EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(data), static_cast<uLong>(sizes[b])),
              Z_OK);
    raw += out.substr(0, size);
    data += sizes[b];
  }
  std::vector<T> values(raw.size() / sizeof(T));
  std::memcpy(values.data(), raw.data(), values.size() * sizeof(T));
  return values;
}

// cloud.vtu: binary appended, compressed arrays holding the cloud's values exactly, a vertex cell per
// node and a line cell per boundary segment, the metric also as a 3 x 3 tensor.
TEST(Writers, CloudVtuIsBinaryWithTheCloudsValuesBoundaryLinesAndTheMetricTensor) {
  core::PointCloud c;
  c.curve_names = {"outer"};
  c.add({0.5, 0.25}, {0.5, 0.25, 0}, core::NodeKind::Control, 0, {0, -1}, core::Metric2(4, 0, 4));
  c.add({1.0, 0.25}, {1.0, 0.25, 0}, core::NodeKind::Boundary, 0, {0, -1}, core::Metric2(4, 0.5, 9));
  c.add({0.1, 0.2}, {0.1, 0.2, 0}, core::NodeKind::Interior, -1, {0, 0}, core::Metric2(100, 1, 100));
  generator::NodeQuality q;
  q.alpha = {0.01, 0.5, 0.9};
  q.nc = {0, 2, 4};
  const std::vector<double> uh{1.5, -2.0, 1.0 / 3.0};
  const std::vector<core::BoundarySegment> boundary{{0, 1, {0.5, 0.25}, {1.0, 0.25}}};
  const std::string vtu = cloud_vtu(c, q, {{"uh", &uh}}, boundary);
  EXPECT_NE(vtu.find("header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\""), std::string::npos);
  EXPECT_NE(vtu.find("NumberOfPoints=\"3\" NumberOfCells=\"4\""), std::string::npos);
  EXPECT_NE(vtu.find("Tensors=\"metric_tensor\""), std::string::npos);
  EXPECT_EQ(vtu.find("format=\"ascii\""), std::string::npos);
  EXPECT_EQ(vtu_array<double>(vtu, "Points"), (std::vector<double>{0.5, 0.25, 0, 1.0, 0.25, 0, 0.1, 0.2, 0}));
  EXPECT_EQ(vtu_array<std::int64_t>(vtu, "connectivity"), (std::vector<std::int64_t>{0, 1, 2, 0, 1}));
  EXPECT_EQ(vtu_array<std::int64_t>(vtu, "offsets"), (std::vector<std::int64_t>{1, 2, 3, 5}));
  EXPECT_EQ(vtu_array<std::uint8_t>(vtu, "types"), (std::vector<std::uint8_t>{1, 1, 1, 3}));
  EXPECT_EQ(vtu_array<std::int32_t>(vtu, "kind"), (std::vector<std::int32_t>{0, 1, 2}));
  int components = 0;
  EXPECT_EQ(vtu_array<double>(vtu, "metric", &components), (std::vector<double>{4, 0, 4, 4, 0.5, 9, 100, 1, 100}));
  EXPECT_EQ(components, 3);
  const std::vector<double> tensor = vtu_array<double>(vtu, "metric_tensor", &components);
  EXPECT_EQ(components, 9);
  ASSERT_EQ(tensor.size(), 27u);
  EXPECT_EQ(std::vector<double>(tensor.begin() + 9, tensor.begin() + 18), (std::vector<double>{4, 0.5, 0, 0.5, 9, 0, 0, 0, 0}));
  EXPECT_EQ(vtu_array<double>(vtu, "alpha"), q.alpha);
  EXPECT_EQ(vtu_array<std::int32_t>(vtu, "NC"), (std::vector<std::int32_t>{0, 2, 4}));
  EXPECT_EQ(vtu_array<double>(vtu, "uh"), uh);
  EXPECT_EQ(vtu_array<std::int32_t>(vtu, "cell_kind"), (std::vector<std::int32_t>{0, 1, 2, 3}));
  EXPECT_TRUE(vtu.ends_with("\n</AppendedData>\n</VTKFile>\n"));
}

TEST(Writers, PvdListsTheLevelsAsATimeSeries) {
  const std::string pvd = pvd_series({{0, "level-00/cloud.vtu"}, {1, "level-01/cloud.vtu"}});
  EXPECT_NE(pvd.find("type=\"Collection\""), std::string::npos);
  EXPECT_NE(pvd.find("<DataSet timestep=\"1\" part=\"0\" file=\"level-01/cloud.vtu\"/>"), std::string::npos);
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

// report.html's convergence plot carries the err_rms curve and the reference slopes N^-1 and
// N^-1.5 through the last level, and its tables scroll instead of being cut off.
// The radius of every dot in an SVG, in document order.
std::vector<double> dot_radii(const std::string& svg) {
  std::vector<double> out;
  for (std::size_t at = svg.find("<circle"); at != std::string::npos; at = svg.find("<circle", at + 1)) {
    const std::size_t r = svg.find(" r=\"", at) + 4;
    out.push_back(std::stod(svg.substr(r, svg.find('"', r) - r)));
  }
  return out;
}

// cloud.svg sizes each dot from its node's spacing (a graded cloud stays readable) and draws
// the colour bar of alpha; error.svg colours by log10 |value|, with its own colour bar.
TEST(Writers, CloudSvgDotsFollowTheSpacingAndBothDrawingsHaveAColourBar) {
  core::PointCloud c;
  c.curve_names = {"outer"};
  c.add({0, 0}, {0, 0, 0}, core::NodeKind::Control, 0, {0, -1}, core::Metric2::isotropic(0.1));
  c.add({1, 0}, {1, 0, 0}, core::NodeKind::Control, 0, {0, -1}, core::Metric2::isotropic(0.1));
  c.add({1, 1}, {1, 1, 0}, core::NodeKind::Control, 0, {0, 1}, core::Metric2::isotropic(0.1));
  c.add({0.2, 0.2}, {0.2, 0.2, 0}, core::NodeKind::Interior, -1, {0, 0}, core::Metric2::isotropic(0.002));
  c.add({0.8, 0.5}, {0.8, 0.5, 0}, core::NodeKind::Interior, -1, {0, 0}, core::Metric2::isotropic(0.01));
  generator::NodeQuality q;
  q.alpha = {0, 0, 0, 0.5, 0.95};
  const std::vector<core::BoundarySegment> boundary{{0, 1, {0, 0}, {1, 0}}};
  const std::string svg = cloud_svg(c, q, boundary, "graded");
  const std::vector<double> r = dot_radii(svg);
  ASSERT_EQ(r.size(), 5u);
  EXPECT_LT(r[3], r[4]);                // the finer node's dot is smaller
  EXPECT_NEAR(r[4] / r[3], 5.0, 1e-9);  // in proportion to the spacing
  EXPECT_NE(svg.find("linearGradient"), std::string::npos);
  EXPECT_NE(svg.find("alpha_1.1 of interior nodes"), std::string::npos);
  const std::vector<double> err{0, 0, 0, 2e-4, 3e-2};
  const std::string e = error_svg(c, boundary, "graded", err, "|uh - u|");
  EXPECT_NE(e.find(">1e-04<"), std::string::npos) << "the low end: the smallest error's decade";
  EXPECT_NE(e.find(">1e-01<"), std::string::npos) << "the high end: the decade above the largest";
  EXPECT_NE(e.find("|uh - u| (log scale)"), std::string::npos);
  // The two interior nodes' colours differ (two decades apart).
  const std::size_t a = e.find("fill=\"#", e.find("<circle", e.find("<circle", e.find("<circle", e.find("<circle") + 1) + 1) + 1));
  const std::size_t b = e.find("fill=\"#", a + 1);
  EXPECT_NE(e.substr(a, 14), e.substr(b, 14));
}

// A cloud of more than 200000 nodes is thinned for the picture: one node per cell of about
// 2 x 2 pixels, the largest value of each cell shown (a single large error survives), the
// title says so; a smaller cloud is drawn whole.
TEST(Writers, ALargeCloudIsDrawnOneNodePerCellKeepingEachCellsLargestValue) {
  const int n = 500;  // 250000 nodes
  core::PointCloud c;
  c.curve_names = {"outer"};
  std::vector<double> err;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = i / (n - 1.0), y = j / (n - 1.0);
      c.add({x, y}, {x, y, 0}, core::NodeKind::Interior, -1, {0, 0}, core::Metric2::isotropic(1.0 / n));
      err.push_back(1e-6 * (1.0 + x));
    }
  err[static_cast<std::size_t>(250 * n + 251)] = 1.0;  // one node far above the rest
  const std::vector<core::BoundarySegment> boundary;
  const std::string e = error_svg(c, boundary, "big", err, "|uh - u|");
  const std::size_t drawn = dot_radii(e).size();
  EXPECT_LT(drawn, 210000u);
  EXPECT_GT(drawn, 150000u);
  EXPECT_NE(e.find("of 250000 nodes drawn, one per 2 x 2 pixels"), std::string::npos);
  // The largest value's colour (the top of the map, yellow) is drawn.
  EXPECT_NE(e.find("fill=\"#fde725\""), std::string::npos);
  generator::NodeQuality q;
  q.alpha.assign(c.size(), 1.0);
  q.alpha[static_cast<std::size_t>(100 * n + 100)] = 0.3;  // the worst node shows
  const std::string svg = cloud_svg(c, q, boundary, "big");
  EXPECT_NE(svg.find("fill=\"#d73027\""), std::string::npos);  // alpha 0.4 and below: red
  core::PointCloud small;
  for (int k = 0; k < 1000; ++k)
    small.add({k * 1e-3, 0.5}, {k * 1e-3, 0.5, 0}, core::NodeKind::Interior, -1, {0, 0}, core::Metric2::isotropic(1e-3));
  generator::NodeQuality qs;
  qs.alpha.assign(small.size(), 1.0);
  EXPECT_EQ(dot_radii(cloud_svg(small, qs, boundary, "small")).size(), 1000u);
}

TEST(Report, PlotsErrRmsAndReferenceSlopesAndTablesScroll) {
  ReportRun run;
  run.label = "adaptive";
  for (int k = 0; k < 3; ++k) {
    LevelRecord r;
    r.level = k;
    r.exact = true;
    r.points = static_cast<std::size_t>(100 * (k + 1) * (k + 1));
    r.err_max = 1e-2 / (k + 1);
    r.err_rms = 1e-3 / (k + 1);
    r.est_max = r.err_max;
    run.levels.push_back(r);
  }
  const std::string html = adapt_report_html("c", {run});
  EXPECT_NE(html.find("adaptive err_rms"), std::string::npos);
  EXPECT_NE(html.find("reference N^-1<"), std::string::npos);
  EXPECT_NE(html.find("reference N^-1.5"), std::string::npos);
  EXPECT_NE(html.find("<div style=\"overflow-x:auto\"><table>"), std::string::npos);
  EXPECT_NE(html.find("level-02/error.svg"), std::string::npos);  // each level's error field beside its cloud
  // Without a second level there is no slope to draw.
  run.levels.resize(1);
  EXPECT_EQ(adapt_report_html("c", {run}).find("reference N^-1"), std::string::npos);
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
  r.source_means = 17;
  r.stencils_nonpositive = 3;
  r.max_condition = 1234.5;
  nlohmann::json j = to_json(r);
  EXPECT_EQ(j.at("solve").at("ranks").get<int>(), 2);
  EXPECT_EQ(j.at("solve").at("source_means").get<std::size_t>(), 17u);
  const LevelRecord back = level_record_from_json(j);
  EXPECT_EQ(back.linear_solver, r.linear_solver);
  EXPECT_EQ(back.iterations, 7);
  EXPECT_EQ(back.residual, 3e-11);
  EXPECT_EQ(back.ranks, 2);
  EXPECT_EQ(back.source_means, 17u);
  EXPECT_EQ(back.stencils_nonpositive, 3u);
  EXPECT_EQ(back.max_condition, 1234.5);
  j.erase("solve");
  EXPECT_EQ(level_record_from_json(j).ranks, 1);
  EXPECT_EQ(level_record_from_json(j).linear_solver, "");
}

}  // namespace
}  // namespace mfp::io
