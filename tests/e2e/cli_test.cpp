// The mfp command line: good runs write the documented files; every bad input gets one
// line on stderr naming the file, line and key, exit code 2, and no output.
#include "cli_support.hpp"
#include "mfp/core/allocator.hpp"
#include "mfp/io/adapt_output.hpp"
#include "mfp/io/plot.hpp"
#include "mfp/io/run_folder.hpp"
#include "mfp/solver/options.hpp"
#include "mfp/version.hpp"
#include "support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <set>

#include <sys/wait.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace mfp {
using solver::kPetscBuilt;
using test::CliRun;
using test::csv_rows;
using test::run_mfp;
using test::slurp;
using test::small_lshape;
namespace {

// A number printed as %.3e: d.ddde+XX (std::regex is avoided here: GCC 12 warns inside it
// under the sanitizers).
bool is_sci3(const std::string& t) {
  auto digit = [](char ch) { return ch >= '0' && ch <= '9'; };
  if (t.size() < 8 || !digit(t[0]) || t[1] != '.' || !digit(t[2]) || !digit(t[3]) || !digit(t[4]) || t[5] != 'e') return false;
  if (t[6] != '-' && t[6] != '+') return false;
  for (std::size_t k = 7; k < t.size(); ++k)
    if (!digit(t[k])) return false;
  return true;
}

// The number after `label` in `text` (up to the next space or comma), or "" when absent.
std::string field_after(const std::string& text, const std::string& label) {
  const auto at = text.find(label);
  if (at == std::string::npos) return "";
  const auto start = at + label.size();
  return text.substr(start, text.find_first_of(" ,(\n", start) - start);
}

const char* kGood = R"(name: tiny
geometry:
  curves:
    - {id: outer, type: polyline, points: [[0,0],[1,0],[1,1],[0,1]], closed: true}
    - {id: hole, type: circle, center: [0.5, 0.5], radius: 0.2}
  loops:
    - [outer]
    - [hole]
metric:
  h: 0.05
)";

TEST(Cli, GenerateWritesTheDocumentedFiles) {
  const auto dir = test::temp_dir("cli-good");
  const std::string path = test::write_file(dir / "tiny.yaml", kGood);
  const CliRun r = run_mfp("generate " + path + " -o " + (dir / "out").string(), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("generate: ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("interior) in "), std::string::npos) << r.out;
  for (const char* f : {"cloud.csv", "cloud.vtu", "cloud.svg", "summary.json"}) EXPECT_TRUE(std::filesystem::exists(dir / "out" / f)) << f;
  std::ifstream csv(dir / "out" / "cloud.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("id,kind,x,y,z,pu,pv,m11,m12,m22", 0), 0u);
  std::size_t rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_GT(rows, 300u);
  // Nothing temporary is left behind.
  for (const auto& e : std::filesystem::directory_iterator(dir / "out")) EXPECT_NE(e.path().extension(), ".tmp") << e.path();
  // The separation in metric units: deletion keeps interior pairs at >= 0.5.
  const auto summary = nlohmann::json::parse(slurp(dir / "out" / "summary.json"));
  const double closest = summary.at("quality").at("closest_pair").get<double>();
  const double mean = summary.at("quality").at("nearest_mean").get<double>();
  EXPECT_GT(closest, 0.4);
  EXPECT_LE(closest, summary.at("quality").at("nearest_p01").get<double>());
  EXPECT_GT(mean, 0.8);
  EXPECT_LT(mean, 1.1);
  // The covering radius: no point of the domain farther than about one spacing from a node,
  // and never less than half the closest pair; the mesh ratio is their quotient.
  const double covering = summary.at("quality").at("covering_radius").get<double>();
  EXPECT_GT(covering, 0.5 * closest);
  EXPECT_LT(covering, 1.2);
  EXPECT_NEAR(summary.at("quality").at("mesh_ratio").get<double>(), covering / closest, 1e-12);
}

// A metric need only be defined on the domain: h = 0.02 + 0.05 sqrt(x) on the unit square
// is not finite left of it, where insertion's candidates next to x = 0 fall (they are refused
// there before the metric is asked; this used to stop with "not finite at (-0.0028, ...)").
TEST(Cli, AMetricDefinedOnTheDomainOnlyGenerates) {
  const auto dir = test::temp_dir("cli-sqrt-metric");
  const std::string path = test::write_file(dir / "sqrt.yaml", R"(name: sqrtx
geometry:
  curves:
    - {id: outer, type: polyline, points: [[0,0],[1,0],[1,1],[0,1]], closed: true}
  loops:
    - [outer]
metric:
  h: 0.02 + 0.05*sqrt(x)
)");
  for (const char* threads : {"1", "2"}) {
    const CliRun r = run_mfp(std::string("-j ") + threads + " generate " + path + " -o " + (dir / threads).string(), dir);
    ASSERT_EQ(r.code, 0) << r.err;
  }
  EXPECT_TRUE(slurp(dir / "1" / "cloud.csv") == slurp(dir / "2" / "cloud.csv"));
}

// The cloud-building commands start once more with glibc's huge pages asked for where the
// kernel gives them on request (mfp::core::restart_with_huge_pages): summary.json says so,
// MFP_HUGE_PAGES=0 or a user's own GLIBC_TUNABLES setting keeps them off, and the results are
// the same bytes either way.
TEST(Cli, HugePagesAreAskedForUnlessTurnedOffAndChangeNoResult) {
  std::ifstream mode_file("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string mode;
  std::getline(mode_file, mode);
  bool restarts = mode.find("[madvise]") != std::string::npos && !mfp::core::kSanitizerAllocator;
#if !defined(__GLIBC__) || !defined(__linux__)
  restarts = false;
#endif
  const auto dir = test::temp_dir("cli-huge-pages");
  const std::string square = test::source_path("cases/solver/poisson-square.yaml");
  const std::pair<const char*, bool> runs[] = {
      {"", restarts}, {"env MFP_HUGE_PAGES=0", false}, {"env GLIBC_TUNABLES=glibc.malloc.hugetlb=0", false}};
  std::string first_cloud;
  int k = 0;
  for (const auto& [launcher, expected] : runs) {
    const auto out = dir / ("run" + std::to_string(k++));
    const CliRun r = run_mfp("solve " + square + " -o " + out.string(), dir, launcher);
    ASSERT_EQ(r.code, 0) << launcher << ": " << r.err;
    const std::string summary = slurp(out / "summary.json");
    EXPECT_NE(summary.find(std::string("\"huge_pages\": ") + (expected ? "true" : "false")), std::string::npos) << launcher;
    const std::string cloud = slurp(out / "cloud.csv");
    if (first_cloud.empty()) first_cloud = cloud;
    EXPECT_EQ(cloud, first_cloud) << launcher;
  }
}

TEST(Cli, CheckPrintsTheEstimate) {
  const auto dir = test::temp_dir("cli-check");
  const std::string path = test::write_file(dir / "tiny.yaml", kGood);
  const CliRun r = run_mfp("check " + path, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("about "), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(Cli, SameCaseGivesByteIdenticalCloudCsv) {
  const auto dir = test::temp_dir("cli-det");
  const std::string path = test::write_file(dir / "tiny.yaml", kGood);
  ASSERT_EQ(run_mfp("generate " + path + " -o " + (dir / "a").string(), dir).code, 0);
  ASSERT_EQ(run_mfp("generate " + path + " -o " + (dir / "b").string(), dir).code, 0);
  EXPECT_EQ(slurp(dir / "a" / "cloud.csv"), slurp(dir / "b" / "cloud.csv"));
}

struct BadCase {
  const char* name;
  std::string yaml;
  int line;          // the line the error must name
  const char* key;   // the key the error must name
  const char* text;  // a fragment of the message
};

const std::string kOuter = "    - {id: outer, type: polyline, points: [[0,0],[1,0],[1,1],[0,1]], closed: true}\n";
std::string with_metric(const std::string& metric) { return "geometry:\n  curves:\n" + kOuter + "  loops:\n    - [outer]\n" + metric; }
std::string with_curves(const std::string& curves, const std::string& loops) {
  return "geometry:\n  curves:\n" + curves + "  loops:\n" + loops + "metric: {h: 0.1}\n";
}

void PrintTo(const BadCase& bc, std::ostream* os) { *os << bc.name; }

std::string bad_case_name(const ::testing::TestParamInfo<BadCase>& param_info) {
  std::string n = param_info.param.name;
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
}

// A metric that is fine over the area but asks for a billion nodes on one boundary curve:
// the area estimate cannot see it, the boundary discretisation refuses before making them.
// Two runs into one folder: while one holds it (an adaptive run, here the test itself through
// the same lock), mfp generate and mfp solve are refused on one line with exit code 2 and the
// folder's files are left as they were; once it is released they write.
TEST(Cli, AFolderAnotherRunIsWritingIntoIsRefused) {
  const auto dir = test::temp_dir("cli-folder-in-use");
  const auto out = dir / "out";
  std::filesystem::create_directories(out);
  test::write_file(out / "cloud.csv", "the other run's file\n");
  const std::string path = test::source_path("cases/solver/poisson-square.yaml");
  {
    const io::FolderLock held(out, path);
    for (const char* command : {"generate", "solve"}) {
      const CliRun r = run_mfp(std::string(command) + " " + path + " -o " + out.string(), dir);
      EXPECT_EQ(r.code, 2) << command << ": " << r.err;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
      EXPECT_NE(r.err.find("--output: another mfp run is writing into this folder"), std::string::npos) << r.err;
      EXPECT_EQ(slurp(out / "cloud.csv"), "the other run's file\n");
      EXPECT_FALSE(std::filesystem::exists(out / "summary.json"));
    }
  }
  const CliRun r = run_mfp("generate " + path + " -o " + out.string(), dir);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(out / "summary.json"));
}

// Two runs of different case files into one folder, one after the other: the second is
// refused on one line (exit 2) and the first's files are intact; a run of the same case file
// replaces them, and removes what its command does not write (no solution.vtu of a solve
// beside a later generate's cloud; no cloud.csv of a solve beside an adaptive run).
TEST(Cli, AFolderHoldingAnotherCasesResultsIsRefused) {
  const auto dir = test::temp_dir("cli-folder-other-case");
  const auto out = dir / "out";
  const std::string square = test::source_path("cases/solver/poisson-square.yaml");
  const std::string lshape = test::write_file(dir / "lshape.yaml", small_lshape(2));
  ASSERT_EQ(run_mfp("solve " + square + " -o " + out.string(), dir).code, 0);
  const std::string cloud = slurp(out / "cloud.csv"), summary = slurp(out / "summary.json");
  for (const char* command : {"generate", "solve", "adapt"}) {
    const CliRun r = run_mfp(std::string(command) + " " + lshape + " -o " + out.string(), dir);
    EXPECT_EQ(r.code, 2) << command << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("--output: this folder holds the results of another case file ("), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("poisson-square.yaml)"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(out / "cloud.csv"), cloud);
    EXPECT_EQ(slurp(out / "summary.json"), summary);
    EXPECT_FALSE(std::filesystem::exists(out / "run.json"));
  }
  // The same case file: generate replaces the solve's files and leaves no solution.vtu.
  ASSERT_TRUE(std::filesystem::exists(out / "solution.vtu"));
  ASSERT_EQ(run_mfp("generate " + square + " -o " + out.string(), dir).code, 0);
  EXPECT_FALSE(std::filesystem::exists(out / "solution.vtu"));
  EXPECT_TRUE(std::filesystem::exists(out / "cloud.vtu"));
  EXPECT_EQ(slurp(out / "summary.json").find("\"solve\""), std::string::npos);
  // Another folder: the adaptive run of the L-shape, then a solve of it there.
  const auto run = dir / "run";
  ASSERT_EQ(run_mfp("solve " + lshape + " -o " + run.string(), dir).code, 0);
  ASSERT_EQ(run_mfp("adapt " + lshape + " -o " + run.string(), dir).code, 0);
  EXPECT_FALSE(std::filesystem::exists(run / "cloud.csv"));
  EXPECT_FALSE(std::filesystem::exists(run / "summary.json"));
  EXPECT_TRUE(std::filesystem::exists(run / "level-01" / "cloud.csv"));
  ASSERT_EQ(run_mfp("solve " + lshape + " -o " + run.string(), dir).code, 0);
  EXPECT_FALSE(std::filesystem::exists(run / "run.json"));
  EXPECT_FALSE(std::filesystem::exists(run / "level-00"));
  EXPECT_FALSE(std::filesystem::exists(run / "convergence.csv"));
}

// mfp `args` run by bash after `limits` (ulimit and trap commands): its exit code (-1 when
// a signal ended it) and its stderr.
std::pair<int, std::string> run_limited(const std::string& limits, const std::string& args, const std::filesystem::path& dir) {
  const std::string err = (dir / "stderr.txt").string();
  const std::string cmd = "bash -c \"" + limits + "; exec " + std::string(MFP_BINARY) + " " + args + "\" >/dev/null 2>" + err;
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(err)};
}

// A write that fails (here a file-size limit of 50 KB, as a full disk would): one line naming
// the file, exit 2, and nothing left in the folder: no result, no temporary.
TEST(Cli, AFailedWriteLeavesNoTemporaryAndNoResult) {
  const auto dir = test::temp_dir("cli-write-fails");
  const std::string path = test::source_path("cases/solver/poisson-square.yaml");
  const auto out = dir / "out";
  std::filesystem::create_directories(out);
  const auto [code, message] = run_limited("trap '' XFSZ; ulimit -f 50", "generate " + path + " -o " + out.string(), dir);
  EXPECT_EQ(code, 2);
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
  EXPECT_NE(message.find("output.dir: writing the output file failed"), std::string::npos) << message;
  EXPECT_TRUE(std::filesystem::is_empty(out)) << "the folder holds " << std::distance(std::filesystem::directory_iterator(out), {})
                                              << " entries";
}

// A case that asks for more memory than there is (11 million points under a 1.5 GB address
// space limit): one line naming the case and what was being built, exit 2, nothing written.
TEST(Cli, RunningOutOfMemoryIsOneLineNamingWhatWasBeingBuilt) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer reserves its shadow memory beyond any address-space limit";
#else
  const auto dir = test::temp_dir("cli-out-of-memory");
  std::string t = slurp(test::source_path("cases/solver/poisson-square.yaml"));
  t.replace(t.find("h: 0.02"), 7, "h: 0.0003");
  t.replace(t.find("\noutput:"), 8, "\ngenerator: {max_points: 50000000}\noutput:");
  const std::string path = test::write_file(dir / "huge.yaml", t);
  const auto [code, message] = run_limited("ulimit -v 1500000", "generate " + path + " -o " + (dir / "out").string(), dir);
  EXPECT_EQ(code, 2);
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
  EXPECT_NE(message.find("huge.yaml: out of memory while generating the cloud"), std::string::npos) << message;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
#endif
}

TEST(Cli, RefusesABoundaryThatNeedsTooManyNodes) {
  const auto dir = test::temp_dir("cli-boundary-budget");
  const std::string path = test::write_file(dir / "case.yaml", with_metric("metric: {h: \"x == 0 ? 1e-9 : 0.1\"}\n"));
  const CliRun r = run_mfp("generate " + path + " -o " + (dir / "out").string(), dir);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("curve 'outer' alone needs about 1000000000 boundary nodes"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("generator.max_points"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

// The answer to bad input: exit code 2, one printable line on stderr naming the file, the
// line (when bc.line > 0) and the key, and no output folder. The message is recorded in the
// test report (--gtest_output=json), from which docs/reliability.md's table is made.
void expect_refused(const std::string& command, const BadCase& bc) {
  const auto dir = test::temp_dir("cli-" + command + "-bad-" + bc.name);
  const std::string path = test::write_file(dir / "case.yaml", bc.yaml);
  test::write_file(dir / "bad.csv", "x,y,m11,m12,m22\n0,0,1,0\n");
  test::write_file(dir / "twice.csv", "x,y,m11,x,m12,m22\n0,0,1,5,0,1\n");
  const std::string mesh = "MeshVersionFormatted 2\nDimension 2\nVertices\n3\n0 0 0\n1 0 0\n0 1 0\nTriangles\n1\n1 2 3 0\nEnd\n";
  test::write_file(dir / "nosol.mesh", mesh);
  test::write_file(dir / "vector.mesh", mesh);
  test::write_file(dir / "vector.sol", "MeshVersionFormatted 2\nDimension 2\nSolAtVertices\n3\n1 2\n1 0\n1 0\n1 0\nEnd\n");
  const std::string out_flag = command == "check" ? "" : " -o " + (dir / "out").string();
  const CliRun r = run_mfp(command + " " + path + out_flag, dir);
  ::testing::Test::RecordProperty("message_" + command, r.err.substr(0, r.err.find('\n')));
  EXPECT_EQ(r.code, 2) << command << ": " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_TRUE(std::all_of(r.err.begin(), r.err.end(), [](char ch) { return ch == '\n' || (ch >= 0x20 && ch < 0x7f); })) << r.err;
  const std::string where = bc.line > 0 ? ":" + std::to_string(bc.line) + ":" : std::string(":");
  EXPECT_NE(r.err.find(where), std::string::npos) << "line " << bc.line << " in: " << r.err;
  EXPECT_NE(r.err.find(bc.key), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(bc.text), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out")) << "output written for a bad case";
}

class CliBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(CliBadInput, OneLineExitTwoNoOutput) {
  for (const char* command : {"generate", "check"}) expect_refused(command, GetParam());
}

const std::string kCurveAB = "    - {id: a, type: polyline, points: [[0,0],[1,0],[1,1],[0,1]], closed: true}\n";

INSTANTIATE_TEST_SUITE_P(
    Inputs, CliBadInput,
    ::testing::Values(
        BadCase{"unknown-key", with_metric("metric: {h: 0.1}\nsmoothing: 3\n"), 7, "smoothing", "unknown key"},
        BadCase{"wrong-type", with_metric("metric: {h: 0.1}\ngenerator: {smoothing_sweeps: [1]}\n"), 7, "generator.smoothing_sweeps",
                "expected a number"},
        BadCase{"missing-key", "geometry:\n  curves:\n" + kOuter + "metric: {h: 0.1}\n", 2, "geometry.loops", "missing"},
        BadCase{"open-loop", with_curves("    - {id: a, type: polyline, points: [[0,0],[1,0],[1,1]]}\n", "    - [a]\n"), 5,
                "geometry.loops[0]", "not closed"},
        BadCase{"self-intersecting",
                with_curves("    - {id: a, type: polyline, points: [[0,0],[1,1],[1,0],[0,1]], closed: true}\n", "    - [a]\n"), 5,
                "geometry.loops[0]", "intersects itself"},
        BadCase{"control-character-in-an-id", with_curves(kCurveAB, "    - [\"a\\x02c\"]\n"), 5, "geometry.loops[0][0]",
                "no curve has the id 'a\\x02c'"},
        BadCase{
            "coordinates-beyond-1e150",
            with_curves("    - {id: a, type: polyline, points: [[0,0],[1e200,0],[1e200,1e200],[0,1e200]], closed: true}\n", "    - [a]\n"),
            3, "geometry.curves[0]", "coordinates beyond 1e150 in magnitude are not supported"},
        BadCase{"hole-outside",
                with_curves(kCurveAB + "    - {id: h, type: circle, center: [3,3], radius: 0.2}\n", "    - [a]\n    - [h]\n"), 7,
                "geometry.loops[1]", "outside"},
        BadCase{"hole-crossing",
                with_curves(kCurveAB + "    - {id: h, type: circle, center: [0,0.5], radius: 0.2}\n", "    - [a]\n    - [h]\n"), 7,
                "geometry.loops[1]", "crosses"},
        BadCase{"zero-length",
                with_curves("    - {id: a, type: polyline, points: [[0,0],[1,0],[1,0],[0,1]], closed: true}\n", "    - [a]\n"), 3,
                "geometry.curves[0].points", "zero-length"},
        BadCase{"nurbs-knots",
                with_curves("    - {id: n, type: nurbs, degree: 2, points: [[0,0],[1,1],[2,0]], knots: [0,0,0,1,1]}\n", "    - [n]\n"), 3,
                "geometry.curves[0].knots", "knots"},
        BadCase{"nurbs-weights",
                with_curves("    - {id: n, type: nurbs, degree: 2, points: [[0,0],[1,1],[2,0]], weights: [1,1]}\n", "    - [n]\n"), 3,
                "geometry.curves[0].weights", "weight"},
        BadCase{"nurbs-points", with_curves("    - {id: n, type: nurbs, degree: 2, points: [[0,0],[1,1]]}\n", "    - [n]\n"), 3,
                "geometry.curves[0].points", "points"},
        BadCase{"h-not-positive", with_metric("metric: {h: 0}\n"), 6, "metric.h", "> 0"},
        BadCase{"h-negative-somewhere", with_metric("metric: {h: \"0.05 - 0.1*x\"}\n"), 6, "metric.h", "> 0"},
        BadCase{"non-spd", with_metric("metric: {tensor: {m11: 1, m12: 3, m22: 1}}\n"), 6, "metric.tensor", "positive definite"},
        BadCase{"not-finite", with_metric("metric: {h: \"0.1*log(x - 0.3)\"}\n"), 6, "metric.h", "not finite"},
        BadCase{"unparseable", with_metric("metric: {h: \"0.1*(x\"}\n"), 6, "metric.h", "cannot parse"},
        BadCase{"unknown-variable", with_metric("metric: {h: \"0.1 + t\"}\n"), 6, "metric.h", "cannot parse"},
        BadCase{"missing-background", with_metric("metric: {background: nowhere.csv}\n"), 6, "metric.background", "cannot open"},
        BadCase{"malformed-background", with_metric("metric: {background: bad.csv}\n"), 2, "metric.background", "fields"},
        BadCase{"medit-mesh-without-its-sol", with_metric("metric: {background: nosol.mesh}\n"), 6, "metric.background", "nosol.sol"},
        BadCase{"medit-sol-not-a-metric", with_metric("metric: {background: vector.mesh}\n"), 5, "metric.background",
                "a vector field is not a metric"},
        BadCase{"background-column-twice", with_metric("metric: {background: twice.csv}\n"), 1, "metric.background",
                "the column 'x' twice (columns 1 and 4"},
        BadCase{"too-many-points", with_metric("metric: {h: 0.001}\ngenerator: {max_points: 1000}\n"), 7, "generator.max_points",
                "more than generator.max_points"},
        BadCase{"a-billion-points", with_metric("metric: {h: 3e-5}\n"), 0, "generator.max_points", "about 1"},
        BadCase{"duplicate-key", with_metric("metric: {h: 0.1}\nmetric: {h: 0.2}\n"), 7, "metric",
                "duplicate key 'metric' (first given on line 6)"},
        BadCase{"duplicate-nested-key", with_metric("metric: {h: 0.1}\ngenerator: {max_points: 100, max_points: 200}\n"), 7,
                "generator.max_points", "duplicate key"},
        BadCase{"non-scalar-key", with_metric("metric: {h: 0.1}\n? [a, b]\n: 1\n"), 7, "", "expected a key name"},
        BadCase{"yaml-syntax", with_metric("metric: {h: 0.1\n"), 7, "", "YAML syntax error"},
        BadCase{"empty-file", "", 1, "", "a case file is a map of sections"},
        BadCase{"not-a-map", "- geometry\n- metric\n", 1, "", "a case file is a map of sections"},
        BadCase{"binary-garbage",
                std::string("\x7f"
                            "ELF\x02\x01\x01\0\0\0",
                            10),
                1, "", "YAML syntax error: unknown escape character: \\x00"}),
    bad_case_name);

TEST(Cli, VersionPrintsTheProjectVersion) {
  const auto dir = test::temp_dir("cli-version");
  const CliRun r = run_mfp("--version", dir);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, std::string("mfp ") + mfp::version() + "\n");
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '.'), 2) << r.out;
}

TEST(Cli, BadFlagsAndMissingFilesExitTwo) {
  const auto dir = test::temp_dir("cli-flags");
  for (const std::string args : {"generate", "generate --no-such-flag x.yaml", "frobnicate", "generate /no/such/case.yaml"}) {
    const CliRun r = run_mfp(args, dir);
    EXPECT_EQ(r.code, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
  EXPECT_NE(run_mfp("generate /no/such/case.yaml", dir).err.find("/no/such/case.yaml"), std::string::npos);
}

}  // namespace
}  // namespace mfp

namespace mfp {
namespace {

std::string solve_case(const std::string& problem, const std::string& extra = "") {
  return "geometry:\n  curves:\n" + kOuter +
         "    - {id: hole, type: circle, center: [0.5, 0.5], radius: 0.2}\n"
         "  loops:\n    - [outer]\n    - [hole]\n"
         "metric: {h: 0.05}\n" +
         problem + extra;
}

const std::string kGoodProblem =
    "problem:\n  source: \"1\"\n  exact: \"x*y\"\n  boundary:\n"
    "    - {curves: [outer], type: dirichlet, value: exact}\n"
    "    - {curves: [hole], type: neumann, value: \"0\"}\n";

// Surface models: the same one-line errors with file, line and key.
int line_of(const std::string& text, const std::string& fragment) {
  const auto at = text.find(fragment);
  return at == std::string::npos ? -1 : 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}
std::string surface_case(const std::string& surfaces, const std::string& patches, const std::string& rest = "metric: {h: 0.1}\n") {
  return "geometry:\n  surfaces:\n" + surfaces + "  patches:\n" + patches + rest;
}
BadCase surface_bad(const char* name, const std::string& yaml, const std::string& at, const char* key, const char* text) {
  return BadCase{name, yaml, line_of(yaml, at), key, text};
}
const std::string kPlane = "    - {id: s, type: plane, origin: [0, 0, 0], u_axis: [1, 0, 0], v_axis: [0, 1, 0]}\n";
const std::string kShifted = "    - {id: t, type: plane, origin: [1, 0, 0.1], u_axis: [1, 0, 0], v_axis: [0, 1, 0]}\n";
const std::string kCap = "    - {id: s, type: sphere, radius: 1, latitudes: [0, 90]}\n";

INSTANTIATE_TEST_SUITE_P(
    Surfaces, CliBadInput,
    ::testing::Values(
        surface_bad("surface-net",
                    surface_case("    - {id: s, type: nurbs, degree: [2, 1], points: [[[0,0,0],[1,0,0]],[[0,1,0],[1,1,0]]]}\n",
                                 "    - {id: p, surface: s, sides: {}}\n"),
                    "type: nurbs", "geometry.surfaces[0].points", "needs at least"),
        surface_bad(
            "surface-knots",
            surface_case("    - {id: s, type: nurbs, degree: [1, 1], points: [[[0,0,0],[1,0,0]],[[0,1,0],[1,1,0]]], knots_u: [0, 0, 1]}\n",
                         "    - {id: p, surface: s, sides: {}}\n"),
            "type: nurbs", "geometry.surfaces[0].knots_u", "knots"),
        surface_bad("unknown-surface-type", surface_case("    - {id: s, type: torus}\n", "    - {id: p, surface: s, sides: {}}\n"), "torus",
                    "geometry.surfaces[0].type", "unknown surface type"),
        surface_bad("unknown-surface-id", surface_case(kPlane, "    - {id: p, surface: nope, sides: {}}\n"), "nope",
                    "geometry.patches[0].surface", "no surface"),
        surface_bad("trim-outside",
                    surface_case(kPlane,
                                 "    - id: p\n      surface: s\n      curves:\n        - {id: o, type: polyline, points: "
                                 "[[0,0],[1.5,0],[1.5,1],[0,1]], closed: true}\n      loops: [[o]]\n"),
                    "{id: o", "geometry.patches[0].curves[0]", "leaves the parameter domain"),
        surface_bad("degenerate-no-pole", surface_case(kCap, "    - {id: p, surface: s, sides: {}}\n"), "sides",
                    "geometry.patches[0].sides",
                    "collapses to one point in 3D (a degenerate side of the parameter box); declare it with `pole: v_max`"),
        surface_bad("edge-ends-apart",
                    surface_case(kPlane + kShifted,
                                 "    - {id: p, surface: s, sides: {u_max: e}}\n    - {id: q, surface: t, sides: {u_min: e}}\n"),
                    "id: q", "geometry.patches[1].sides", "does not meet"),
        surface_bad("edge-on-the-pole", surface_case(kCap, "    - {id: p, surface: s, pole: v_max, sides: {v_max: e}}\n"), "pole: v_max",
                    "geometry.patches[0].sides.v_max", "is the pole"),
        surface_bad("pole-curve-not-a-line",
                    surface_case(kCap,
                                 "    - id: p\n      surface: s\n      pole: v_max\n      curves:\n        - {id: c, type: circle, center: "
                                 "[0.5, 0.4], radius: 0.1}\n      loops: [[c]]\n"),
                    "{id: c", "geometry.patches[0].curves[0]", "must be lines"),
        surface_bad("surface-curve-without-condition",
                    surface_case(kPlane, "    - {id: p, surface: s, sides: {}}\n",
                                 "metric: {h: 0.1}\nproblem: {source: 1, boundary: []}\n"),
                    "problem:", "problem.boundary", "boundary curve 'p.u_max' of the surface has no condition"),
        surface_bad("surface-unknown-curve",
                    surface_case(kPlane, "    - {id: p, surface: s, sides: {}}\n",
                                 "metric: {h: 0.1}\nproblem:\n  boundary:\n    - {curves: [u_min], type: dirichlet, value: 0}\n"),
                    "curves: [u_min]", "problem.boundary[0].curves[0]",
                    "no curve of the surface is named 'u_min' (its boundary curves: p.u_max, p.u_min, p.v_max, p.v_min)"),
        surface_bad("surface-robin-without-alpha",
                    surface_case(kPlane, "    - {id: p, surface: s, sides: {}}\n",
                                 "metric: {h: 0.1}\nproblem:\n  boundary:\n    - {curves: [p.u_min], type: robin, value: 0}\n"),
                    "type: robin", "problem.boundary[0].alpha", "required key 'alpha' is missing"),
        surface_bad("surface-condition-on-a-seam",
                    surface_case(kCap, "    - {id: p, surface: s, pole: v_max, sides: {u_min: m, u_max: m}}\n",
                                 "metric: {h: 0.2}\nproblem:\n  boundary:\n    - {curves: [m, p.v_min], type: dirichlet, value: 0}\n"),
                    "curves: [m", "problem.boundary[0].curves[0]", "'m' is a model edge inside the surface"),
        surface_bad("surface-velocity-in-the-plane",
                    surface_case(kCap, "    - {id: p, surface: s, pole: v_max, sides: {u_min: m, u_max: m}}\n",
                                 "metric: {h: 0.2}\nproblem:\n  pde: convection_diffusion\n  velocity: [1, 0]\n"),
                    "velocity:", "problem.velocity", "expected [a_x, a_y, a_z] on a surface model"),
        surface_bad("surface-mean-source",
                    surface_case(kCap, "    - {id: p, surface: s, pole: v_max, sides: {u_min: m, u_max: m, v_min: rim}}\n",
                                 "metric: {h: 0.2}\nproblem:\n  boundary:\n    - {curves: [rim], type: dirichlet, value: 0}\n"
                                 "solver: {source: mean}\n"),
                    "source: mean", "solver.source", "source: mean is for flat domains"),
        surface_bad("spacing-on-surface",
                    surface_case(kPlane, "    - {id: p, surface: s, sides: {}}\n", "metric: {spacing: {h1: 0.1, h2: 0.1}}\n"), "spacing",
                    "metric.spacing", "flat domains"),
        surface_bad("tensor3-not-spd",
                    surface_case(kPlane, "    - {id: p, surface: s, sides: {}}\n", "metric: {tensor: {m11: 1, m12: 2, m22: 1, m33: 1}}\n"),
                    "tensor", "metric.tensor", "positive definite"),
        surface_bad("h3-negative-somewhere",
                    surface_case(kCap, "    - {id: p, surface: s, pole: v_max, sides: {u_min: m, u_max: m}}\n",
                                 "metric: {h: \"0.2 - 0.3 * z\"}\n"),
                    "metric:", "metric.h", "> 0"),
        surface_bad("edge-on-a-flat-curve",
                    "geometry:\n  curves:\n    - {id: o, type: polyline, points: [[0,0],[1,0],[1,1],[0,1]], closed: true, edge: e}\n  "
                    "loops: [[o]]\nmetric: {h: 0.1}\n",
                    "edge: e", "geometry.curves[0].edge", "flat domain")),
    bad_case_name);

// `mfp COMMAND case`: exit 2, one line naming file:line, the key and the reason, no output.

class CliSolveBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(CliSolveBadInput, OneLineExitTwoNoOutput) { expect_refused("solve", GetParam()); }

INSTANTIATE_TEST_SUITE_P(
    Problems, CliSolveBadInput,
    ::testing::Values(
        BadCase{"no-problem", solve_case(""), 1, "problem", "needs a problem section"},
        BadCase{"curve-without-condition",
                solve_case("problem:\n  source: \"1\"\n  boundary:\n    - {curves: [outer], type: dirichlet, value: \"0\"}\n"), 12,
                "problem.boundary", "'hole' has no condition"},
        BadCase{"unknown-curve", solve_case("problem:\n  boundary:\n    - {curves: [outer, rim], type: dirichlet, value: \"0\"}\n"), 11,
                "problem.boundary[0].curves[1]", "no curve has the id 'rim'"},
        BadCase{"unknown-variable",
                solve_case("problem:\n  source: \"t*x\"\n  boundary:\n    - {curves: [outer, hole], type: dirichlet, value: \"0\"}\n"), 10,
                "problem.source", "cannot parse"},
        BadCase{
            "k-not-positive-somewhere",
            solve_case("problem:\n  diffusion: \"x - 0.5\"\n  boundary:\n    - {curves: [outer, hole], type: dirichlet, value: \"0\"}\n"),
            10, "problem.diffusion", "must be > 0 at node"},
        BadCase{"neumann-only", solve_case("problem:\n  boundary:\n    - {curves: [outer, hole], type: neumann, value: \"0\"}\n"), 10,
                "problem.boundary", "defined up to a constant"},
        BadCase{"exact-without-exact", solve_case("problem:\n  boundary:\n    - {curves: [outer, hole], type: dirichlet, value: exact}\n"),
                11, "problem.boundary[0].value", "needs problem.exact"},
        BadCase{"velocity-for-poisson",
                solve_case("problem:\n  velocity: [1, 0]\n  boundary:\n    - {curves: [outer, hole], type: dirichlet, value: \"0\"}\n"), 10,
                "problem.velocity", "needs pde: convection_diffusion"},
        BadCase{"unknown-condition", solve_case("problem:\n  boundary:\n    - {curves: [outer, hole], type: periodic, value: \"0\"}\n"), 11,
                "problem.boundary[0].type", "unknown condition"},
        BadCase{
            "source-not-finite-where-collocated",
            solve_case("problem:\n  source: \"1/(x - x)\"\n  boundary:\n    - {curves: [outer, hole], type: dirichlet, value: \"0\"}\n"),
            10, "problem.source", "not finite"},
        // Singular on the Dirichlet side x = 0, where Poisson never collocates it (accepted, CliSolve below), but the
        // streamline term of the nodes next to it needs its gradient there.
        BadCase{"source-singular-on-the-boundary-under-stabilisation",
                solve_case("problem:\n  pde: convection_diffusion\n  velocity: [1, 0]\n  source: \"1/x\"\n  boundary:\n"
                           "    - {curves: [outer, hole], type: dirichlet, value: \"0\"}\n"),
                12, "problem.source", "not finite at a Dirichlet node in the stencil of the PDE row at node"},
        BadCase{"stencil-too-small", solve_case(kGoodProblem, "solver: {stencil_size: 5}\n"), 15, "solver.stencil_size", "must be in"},
        BadCase{"unknown-basis", solve_case(kGoodProblem, "solver: {basis: septic}\n"), 15, "solver.basis",
                "unknown basis 'septic'; one of quadratic, cubic, quartic, quintic, sextic"},
        BadCase{"quartic-basis-on-a-small-stencil", solve_case(kGoodProblem, "solver: {basis: quartic, stencil_size: 12}\n"), 15,
                "solver.stencil_size", "must be in [17, 60] for this basis"},
        BadCase{"unknown-collocation", solve_case(kGoodProblem, "solver: {collocation: lsq}\n"), 15, "solver.collocation",
                "unknown collocation 'lsq'; one of auto, square, least_squares"},
        BadCase{"unknown-corner-singularities", solve_case(kGoodProblem, "solver: {corner_singularities: yes}\n"), 15,
                "solver.corner_singularities", "unknown corner_singularities 'yes'; one of enrich, none"},
        BadCase{"unknown-linear-solver", solve_case(kGoodProblem, "solver: {linear_solver: cg}\n"), 15, "solver.linear_solver",
                "one of auto, direct, iterative, petsc"},
        BadCase{"unknown-source-rule", solve_case(kGoodProblem, "solver: {source: average}\n"), 15, "solver.source",
                "unknown source 'average'; one of mean, point"},
        // PETSc reads its options when the solver is set up: an option it refuses is bad input too.
        kPetscBuilt ? BadCase{"petsc-option-refused",
                              solve_case(kGoodProblem, "solver: {linear_solver: petsc, petsc_options: \"-ksp_type nonsense\"}\n"), 15,
                              "solver.petsc_options", "PETSc refuses the options '-ksp_type nonsense'"}
                    : BadCase{"petsc-not-built", solve_case(kGoodProblem, "solver: {linear_solver: petsc}\n"), 15, "solver.linear_solver",
                              "built without PETSc"}),
    bad_case_name);

class CliAdaptBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(CliAdaptBadInput, OneLineExitTwoNoOutput) { expect_refused("adapt", GetParam()); }

INSTANTIATE_TEST_SUITE_P(
    Adapt, CliAdaptBadInput,
    ::testing::Values(
        BadCase{"levels-zero", solve_case(kGoodProblem, "adapt: {levels: 0}\n"), 15, "adapt.levels", "must be >= 1"},
        BadCase{"h-min-above-h-max", solve_case(kGoodProblem, "adapt: {h_min: 0.2, h_max: 0.1}\n"), 15, "adapt.h_min",
                "must not exceed h_max"},
        BadCase{"unknown-estimator", solve_case(kGoodProblem, "adapt: {estimator: residual}\n"), 15, "adapt.estimator",
                "unknown estimator 'residual'"},
        BadCase{"unknown-mode", solve_case(kGoodProblem, "adapt: {mode: random}\n"), 15, "adapt.mode", "unknown mode"},
        BadCase{"lp-zero", solve_case(kGoodProblem, "adapt: {lp: 0}\n"), 15, "adapt.lp", "must be > 0"},
        BadCase{"levels-beyond-int", solve_case(kGoodProblem, "adapt: {levels: 1e12}\n"), 15, "adapt.levels", "at most 1e9"},
        BadCase{"metric-order-zero", solve_case(kGoodProblem, "adapt: {metric_order: 0}\n"), 15, "adapt.metric_order", "must be 2 or 3"},
        BadCase{"metric-order-four", solve_case(kGoodProblem, "adapt: {metric_order: 4}\n"), 15, "adapt.metric_order", "must be 2 or 3"},
        BadCase{"estimate-basis-not-above-the-solve",
                solve_case(kGoodProblem, "solver: {basis: quartic, stencil_size: 30}\nadapt: {estimate_basis: quartic}\n"), 16,
                "adapt.estimate_basis", "estimate_basis = quartic must be of a higher degree than the solve's quartic basis"},
        // A solve's basis that leaves none above it for the estimate: refused by mfp adapt
        // before anything is written, though mfp solve runs it.
        BadCase{"solve-basis-with-none-above", solve_case(kGoodProblem, "solver: {basis: sextic, stencil_size: 40}\n"), 15, "solver.basis",
                "there is none: the adaptive loop needs a solve of degree 5 or less"},
        BadCase{"estimate-basis-quadratic", solve_case(kGoodProblem, "adapt: {estimate_basis: quadratic}\n"), 15, "adapt.estimate_basis",
                "unknown estimate_basis 'quadratic'; one of cubic, quartic, quintic, sextic"},
        BadCase{"estimate-stencil-too-small-for-quartic",
                solve_case(kGoodProblem, "adapt: {estimate_basis: quartic, estimate_stencil: 16}\n"), 15, "adapt.estimate_stencil",
                "must be in [17, 60] for the quartic estimate"},
        BadCase{"estimate-weights-unknown", solve_case(kGoodProblem, "adapt: {estimate_weights: heavy}\n"), 15, "adapt.estimate_weights",
                "unknown estimate_weights 'heavy'; one of area, plain"},
        BadCase{"estimate-stencil-too-large", solve_case(kGoodProblem, "adapt: {estimate_stencil: 61}\n"), 15, "adapt.estimate_stencil",
                "must be in [17, 60] for the quartic estimate"},
        BadCase{"gradation-below-one", solve_case(kGoodProblem, "adapt: {gradation: 0.9}\n"), 15, "adapt.gradation", "must be >= 1"},
        BadCase{"anisotropy-below-one", solve_case(kGoodProblem, "adapt: {max_anisotropy: 0.5}\n"), 15, "adapt.max_anisotropy",
                "must be >= 1"},
        BadCase{"size-unknown", solve_case(kGoodProblem, "adapt: {size: hessian}\n"), 15, "adapt.size",
                "unknown size 'hessian'; one of defect, model"},
        BadCase{"max-refinement-below-one", solve_case(kGoodProblem, "adapt: {max_refinement: 0.5}\n"), 15, "adapt.max_refinement",
                "must be >= 1"},
        BadCase{"negative-time-limit", solve_case(kGoodProblem, "adapt: {time_limit: -1}\n"), 15, "adapt.time_limit", "must be >= 0"},
        BadCase{"unknown-key", solve_case(kGoodProblem, "adapt: {level: 3}\n"), 15, "adapt.level", "unknown key"},
        BadCase{"baseline-of-uniform", solve_case(kGoodProblem, "adapt: {mode: uniform, baseline: true}\n"), 15, "adapt.baseline",
                "mode is uniform already"},
        BadCase{"no-problem", solve_case("", "adapt: {levels: 2}\n"), 1, "problem", "needs a problem section"}),
    bad_case_name);

TEST(CliSolve, WritesSolutionColumnsAndErrors) {
  const auto dir = test::temp_dir("cli-solve-good");
  const std::string path = test::write_file(dir / "case.yaml", solve_case(kGoodProblem));
  const CliRun r = run_mfp("solve " + path + " -o " + (dir / "out").string(), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("errors: max "), std::string::npos) << r.out;
  for (const char* f : {"cloud.csv", "solution.vtu", "summary.json"}) EXPECT_TRUE(std::filesystem::exists(dir / "out" / f));
  std::string header;
  const auto rows = test::csv_rows(dir / "out" / "cloud.csv", &header);
  EXPECT_EQ(header, "id,kind,x,y,z,pu,pv,m11,m12,m22,curve,nx,ny,alpha,nc,uh,uexact,err,tau,patch");
  // tau: nan at the Dirichlet nodes (the outer curve), a number at most interior ones
  // (nan only where a row reads the hole's ghost nodes).
  int interior = 0, finite = 0, dirichlet = 0;
  for (const auto& f : rows) {
    ASSERT_GE(f.size(), 19u);
    if (f[1] == "interior") {
      ++interior;
      if (f[18] != "nan" && std::isfinite(std::stod(f[18]))) ++finite;
    } else if (f[10] == "outer") {
      ++dirichlet;
      EXPECT_EQ(f[18], "nan") << f[0];
    }
  }
  EXPECT_GT(dirichlet, 0);
  EXPECT_GT(finite, interior * 9 / 10);
}

TEST(CliSolve, NumericalFailureExitsThreeAndWritesNothing) {
  const auto dir = test::temp_dir("cli-solve-fail");
  const std::string path =
      test::write_file(dir / "case.yaml", solve_case(kGoodProblem, "solver: {linear_solver: iterative, max_iterations: 1}\n"));
  const CliRun r = run_mfp("solve " + path + " -o " + (dir / "out").string(), dir);
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("did not converge"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

// A source that is infinite on a Dirichlet boundary (Mitchell's boundary line singularity,
// f = 0.24 x^-1.4): the PDE is not collocated there, so the case runs.
TEST(CliSolve, ASourceSingularOnTheDirichletBoundaryIsSolved) {
  const auto dir = test::temp_dir("cli-solve-boundary-line");
  const CliRun r = run_mfp("solve " + test::source_path("cases/benchmarks/boundary-line.yaml") + " -o " + (dir / "out").string(), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string err = field_after(r.out, "errors: max ");
  ASSERT_FALSE(err.empty()) << r.out;
  EXPECT_LT(std::stod(err), 0.1) << r.out;
}

// The interior line singularity (f ~ d^-1/2 next to a line through the domain): the
// uniform runs converge, monotonically (the point value of f at a node near the line gave
// a max error of 3e5 at h = 0.1); the nodes whose source is its disc mean are reported.
// (docs/solver.md, "The source at the nodes".)
TEST(CliSolve, AnInteriorLineSingularityConvergesUniformly) {
  const auto dir = test::temp_dir("cli-solve-interior-line");
  const std::string text = slurp(test::source_path("cases/benchmarks/interior-line.yaml"));
  std::vector<double> errs;
  for (const char* h : {"0.1", "0.05", "0.025"}) {
    std::string t = text;
    t.replace(t.find("h: 0.1"), 6, std::string("h: ") + h);
    const std::string path = test::write_file(dir / (std::string("case-") + h + ".yaml"), t);
    const CliRun r = run_mfp("solve " + path + " -o " + (dir / h).string(), dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string err = field_after(r.out, "errors: max ");
    ASSERT_FALSE(err.empty()) << r.out;
    errs.push_back(std::stod(err));
    EXPECT_NE(slurp(dir / h / "summary.json").find("\"source_means\""), std::string::npos);
  }
  EXPECT_LT(errs[0], 0.05);
  EXPECT_LT(errs[1], errs[0]);
  EXPECT_LT(errs[2], errs[1]);
}

// Solves `case_name` of cases/benchmarks at spacing h with solver.source `rule`; returns the
// max error and summary.json.
std::pair<double, std::string> benchmark_solve(const std::string& case_name, const std::string& h, const std::string& rule,
                                               const std::filesystem::path& dir) {
  std::string t = slurp(test::source_path("cases/benchmarks/" + case_name + ".yaml"));
  const auto at = t.find("\n  h: ");
  t.replace(at + 6, t.find('\n', at + 1) - at - 6, h);
  t += "solver:\n  source: " + rule + "\n";
  const std::string path = test::write_file(dir / (case_name + "-" + rule + ".yaml"), t);
  const auto out = dir / (case_name + "-" + rule);
  const CliRun r = run_mfp("solve " + path + " -o " + out.string(), dir);
  EXPECT_EQ(r.code, 0) << r.err;
  const std::string err = field_after(r.out, "errors: max ");
  EXPECT_FALSE(err.empty()) << r.out;
  return {err.empty() ? INFINITY : std::stod(err), slurp(out / "summary.json")};
}

// A wave front of width 1e-3 on a cloud of spacing 0.05: the point values of its source (up
// to 1e6 at the nodes that fall inside it) gave a max error of 38.9 for a solution within
// [-pi/2, pi/2]; the nodes where the source is not resolved take its hat mean.
TEST(CliSolve, AnUnresolvedSourceIsFilteredAtTheNodesScale) {
  const auto dir = test::temp_dir("cli-solve-steep-front");
  const auto [err, summary] = benchmark_solve("wave-front-steep", "0.05", "point", dir);
  EXPECT_LT(err, 5.0);
  EXPECT_NE(summary.find("\"source\": \"point\""), std::string::npos) << summary;
  EXPECT_EQ(summary.find("\"source_means\": 0,"), std::string::npos) << summary;
}

// solver.source: mean (the hat mean at every interior node) is the more accurate scheme on a
// uniform cloud: on the analytic benchmark at h = 0.0125 it measured 1.44e-3 with point values
// and 4.7e-4 with means.
TEST(CliSolve, TheHatMeanSourceIsMoreAccurateOnAUniformCloud) {
  const auto dir = test::temp_dir("cli-solve-source-mean");
  const auto [point, point_summary] = benchmark_solve("analytic", "0.0125", "point", dir);
  const auto [mean, mean_summary] = benchmark_solve("analytic", "0.0125", "mean", dir);
  EXPECT_LT(mean, 0.5 * point);
  EXPECT_NE(mean_summary.find("\"source\": \"mean\""), std::string::npos) << mean_summary;
}

TEST(CliSolve, SameResultsOnOneAndTwoThreads) {
  const auto dir = test::temp_dir("cli-solve-threads");
  const std::string path = test::write_file(dir / "case.yaml", solve_case(kGoodProblem));
  ASSERT_EQ(run_mfp("solve " + path + " -o " + (dir / "a").string() + " -j 1", dir).code, 0);
  ASSERT_EQ(run_mfp("solve " + path + " -o " + (dir / "b").string() + " -j 2", dir).code, 0);
  EXPECT_EQ(slurp(dir / "a" / "cloud.csv"), slurp(dir / "b" / "cloud.csv"));
}

}  // namespace
}  // namespace mfp

namespace mfp {
namespace {

// `mfp compare RUN RUN/uniform -o DIR/compare.svg`: a fitted rate, the final level's points
// (final_points), one plot.
void expect_compare_reads(const std::filesystem::path& run, const std::string& final_points, const std::filesystem::path& dir) {
  const CliRun c = run_mfp("compare " + run.string() + " " + (run / "uniform").string() + " -o " + (dir / "compare.svg").string(), dir);
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_NE(c.out.find("rate"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find(final_points), std::string::npos) << c.out;
  EXPECT_NE(slurp(dir / "compare.svg").find("<polyline"), std::string::npos);
}

TEST(CliAdapt, SmallAdaptiveRunWritesLevelsAndAFallingConvergenceTable) {
  const auto dir = test::temp_dir("cli-adapt");
  const std::string path = test::write_file(dir / "lshape.yaml", small_lshape(4));
  const CliRun r = run_mfp("adapt " + path + " -o " + (dir / "out").string() + " --baseline", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("stopped: maximum levels"), std::string::npos) << r.out;
  for (const auto& run : {dir / "out", dir / "out" / "uniform"})
    for (int level = 0; level < 4; ++level) {
      const auto d = run / ("level-0" + std::to_string(level));
      for (const char* f : {"cloud.csv", "cloud.vtu", "cloud.svg", "level.json"}) EXPECT_TRUE(std::filesystem::exists(d / f)) << d / f;
      // The adaptive levels but the last carry the next level's metrics.
      EXPECT_EQ(std::filesystem::exists(d / "background.csv"), run == dir / "out" && level < 3) << d;
    }
  // The next metrics also as Medit .mesh/.sol (MMG, BAMG, FreeFEM), which a case reads back
  // as its background and which holds the same metrics as background.csv.
  {
    const auto level0 = dir / "out" / "level-00";
    ASSERT_TRUE(std::filesystem::exists(level0 / "next.mesh"));
    ASSERT_TRUE(std::filesystem::exists(level0 / "next.sol"));
    const std::string mesh = slurp(level0 / "next.mesh");
    EXPECT_EQ(mesh.rfind("MeshVersionFormatted 2\nDimension 2\nVertices\n", 0), 0u);
    EXPECT_NE(mesh.find("\nTriangles\n"), std::string::npos);
    // One line per node in both: background.csv has a header; next.sol five lines around its values.
    const std::string sol = slurp(level0 / "next.sol"), csv = slurp(level0 / "background.csv");
    EXPECT_EQ(std::count(sol.begin(), sol.end(), '\n') - 6, std::count(csv.begin(), csv.end(), '\n') - 1);
    std::string text = small_lshape(1);
    const auto metric = text.find("metric:");
    text.replace(metric, text.find("\n", text.find("h:", metric)) - metric, "metric:\n  background: " + (level0 / "next.mesh").string());
    const std::string from_mesh = test::write_file(dir / "from-mesh.yaml", text);
    const CliRun g = run_mfp("generate " + from_mesh + " -o " + (dir / "from-mesh").string(), dir);
    EXPECT_EQ(g.code, 0) << g.err;
    // The same metrics read back from the Medit files give a cloud like level 1's, which the
    // run generated from background.csv: the point count within 10%, alpha_1.1 within 0.02.
    const std::string summary = slurp(dir / "from-mesh" / "summary.json");
    const double points_mesh = std::stod(summary.substr(summary.find("\"points\": ") + 10));
    const auto q = summary.find("\"alpha\": ", summary.find("\"quality\""));
    const double alpha_mesh = std::stod(summary.substr(q + 9));
    const std::string level1 = slurp(dir / "out" / "level-01" / "level.json");
    const double points_csv = std::stod(level1.substr(level1.find("\"points\": ") + 10));
    const double alpha_csv = std::stod(level1.substr(level1.find("\"alpha_1.1\": ") + 13));
    EXPECT_NEAR(points_mesh / points_csv, 1.0, 0.1) << points_mesh << " against " << points_csv;
    EXPECT_NEAR(alpha_mesh, alpha_csv, 0.02);
  }
  // levels.pvd: every level's cloud.vtu, in order, for ParaView.
  const std::string pvd = slurp(dir / "out" / "levels.pvd");
  for (int level = 0; level < 4; ++level)
    EXPECT_NE(pvd.find("timestep=\"" + std::to_string(level) + "\" part=\"0\" file=\"level-0" + std::to_string(level) + "/cloud.vtu\""),
              std::string::npos)
        << pvd;
  std::string header;
  const auto rows = csv_rows(dir / "out" / "convergence.csv", &header);
  const std::string documented =
      "level,points,err_max,err_rms,est_max,effectivity,alpha_1.1,nc_mean,t_generate,t_solve,t_estimate,t_fit,t_total";
  EXPECT_EQ(header.substr(0, documented.size()), documented);
  std::vector<double> points, err;
  for (const auto& f : rows) {
    ASSERT_GE(f.size(), 13u);
    points.push_back(std::stod(f[1]));
    err.push_back(std::stod(f[2]));
    const double effectivity = std::stod(f[5]);
    EXPECT_NEAR(effectivity, std::stod(f[4]) / std::stod(f[2]), 1e-12 * effectivity);
  }
  ASSERT_EQ(points.size(), 4u);
  for (std::size_t k = 1; k < points.size(); ++k) EXPECT_GT(points[k], points[k - 1]);
  EXPECT_LT(err.back(), 0.5 * err.front());
  // The cloud of a level has the solution columns and as many rows as its points.
  std::string cloud_header;
  const auto cloud = csv_rows(dir / "out" / "level-02" / "cloud.csv", &cloud_header);
  EXPECT_EQ(cloud.size(), static_cast<std::size_t>(points[2]));
  EXPECT_NE(cloud_header.find(",uh,uexact,err,est,"), std::string::npos) << cloud_header;
  // The report: both runs, the log-log plot, a cloud per level, the distributions.
  const std::string report = slurp(dir / "out" / "report.html");
  EXPECT_NE(report.find("adaptive (rate"), std::string::npos);
  EXPECT_NE(report.find("uniform (rate"), std::string::npos);
  EXPECT_NE(report.find("uniform/level-03/cloud.svg"), std::string::npos);
  EXPECT_NE(report.find("\"level-03/cloud.svg"), std::string::npos);
  EXPECT_NE(report.find("NC_1.1 of interior nodes"), std::string::npos);
  EXPECT_NE(report.find("alpha_1.1 of interior nodes"), std::string::npos);

  // mfp compare reads the tables back: one row per level, a fitted rate, one plot.
  expect_compare_reads(dir / "out", std::to_string(static_cast<long>(points.back())), dir);
  // -o as a folder, like every other command's: FOLDER/compare.svg.
  const CliRun to_folder =
      run_mfp("compare " + (dir / "out").string() + " " + (dir / "out" / "uniform").string() + " -o " + (dir / "plots").string(), dir);
  EXPECT_EQ(to_folder.code, 0) << to_folder.err;
  EXPECT_NE(slurp(dir / "plots" / "compare.svg").find("<polyline"), std::string::npos);
  const CliRun missing = run_mfp("compare " + (dir / "nowhere").string(), dir);
  EXPECT_EQ(missing.code, 2);
  EXPECT_EQ(std::count(missing.err.begin(), missing.err.end(), '\n'), 1) << missing.err;
  EXPECT_NE(missing.err.find("convergence.csv"), std::string::npos) << missing.err;
}

// The adaptive loop on a surface model (docs/surfaces.md): a peak on the sphere of two
// patches, its metrics fitted in the tangent planes and written in space (background.csv of
// 3D tensors), the levels regenerated on the model; a cut run resumes to the same clouds.
// Issue 16's measures of an adaptive surface run with a baseline in `out`: the effectivity
// within [0.5, 2] and a rate of at least 0.9 on the last four levels, and the uniform run's
// last error reached with less than a third of its points. Returns convergence.csv's rows.
std::vector<std::vector<std::string>> expect_adaptive_surface_measures(const std::filesystem::path& out, const std::string& log) {
  const auto rows = csv_rows(out / "convergence.csv");
  EXPECT_GE(rows.size(), 6u) << log;
  if (rows.size() < 6) return rows;
  std::vector<std::pair<double, double>> last4;
  for (std::size_t k = rows.size() - 4; k < rows.size(); ++k) {
    last4.emplace_back(std::stod(rows[k][1]), std::stod(rows[k][2]));
    const double effectivity = std::stod(rows[k][5]);
    EXPECT_GE(effectivity, 0.5) << "level " << k;
    EXPECT_LE(effectivity, 2.0) << "level " << k;
  }
  EXPECT_GE(-io::loglog_slope(last4, 4), 0.9) << log;
  const auto uniform = csv_rows(out / "uniform" / "convergence.csv");
  EXPECT_GE(uniform.size(), 3u);
  if (uniform.empty()) return rows;
  const double u_points = std::stod(uniform.back()[1]), u_err = std::stod(uniform.back()[2]);
  std::size_t k = 0;
  while (k < rows.size() && std::stod(rows[k][2]) > u_err) ++k;
  EXPECT_LT(k, rows.size());
  if (k < rows.size()) {
    EXPECT_LT(3.0 * std::stod(rows[k][1]), u_points);
  }
  return rows;
}

// A shipped case file's text with its `max_points: 100000` replaced by a smaller budget.
std::string with_point_budget(const std::string& case_file, const std::string& budget) {
  std::string text = slurp(test::source_path(case_file));
  const auto at = text.find("  max_points: 100000");
  EXPECT_NE(at, std::string::npos) << case_file;
  if (at != std::string::npos) text.replace(at, 20, "  max_points: " + budget);
  return text;
}

// `mfp adapt CASE -o OUT --baseline`, run in dir, and issue 16's measures on its table (empty
// when the run failed).
std::vector<std::vector<std::string>> adapt_with_baseline(const std::string& case_file, const std::filesystem::path& out,
                                                          const std::filesystem::path& dir) {
  const CliRun run = run_mfp("adapt " + case_file + " -o " + out.string() + " --baseline", dir);
  EXPECT_EQ(run.code, 0) << run.err;
  if (run.code != 0) return {};
  return expect_adaptive_surface_measures(out, run.out);
}

// Across folds (cases/surfaces/folded-peak.yaml with a budget of 12000 points): the loop
// refines the peak that straddles the lower fold and leaves the far face alone (the geometry
// bound took a fold for curvature and refined both folds without end), with the rate, the
// effectivity and the 3x of issue 16 on its last four levels.
TEST(CliAdapt, AcrossFoldsTheLoopRefinesThePeakAndNotTheFolds) {
  const auto dir = test::temp_dir("cli-adapt-fold");
  const std::string path = test::write_file(dir / "peak.yaml", with_point_budget("cases/surfaces/folded-peak.yaml", "12000"));
  const auto rows = adapt_with_baseline(path, dir / "out", dir);
  ASSERT_GE(rows.size(), 6u);
  // The high face, a fold away from the peak, keeps about its first level's nodes.
  const auto cloud = csv_rows(dir / "out" / io::level_folder(static_cast<int>(rows.size()) - 1) / "cloud.csv");
  std::size_t high = 0;
  for (const auto& row : cloud) high += row.back() == "high";
  EXPECT_LT(high * 100, cloud.size()) << high << " of " << cloud.size();
  EXPECT_GT(high, 5u);
}

// The surface front (cases/surfaces/sphere-front.yaml as shipped, eight levels to 64929
// points: its first levels do not resolve the front of width 1/50, so no smaller budget has
// four resolved levels): the rate, the effectivity within [0.5, 2] and the 3x of issue 16
// on its last four levels (docs/surfaces.md's table).
TEST(CliAdapt, OnTheSphereTheFrontsLastLevelsMeetTheRateEffectivityAndPointTargets) {
  const auto dir = test::temp_dir("cli-adapt-front");
  const auto rows = adapt_with_baseline(test::source_path("cases/surfaces/sphere-front.yaml"), dir / "out", dir);
  ASSERT_EQ(rows.size(), 8u);
  // The report and mfp compare as for flat runs: both runs, their rates, the plot.
  const std::string report = slurp(dir / "out" / "report.html");
  EXPECT_NE(report.find("adaptive (rate"), std::string::npos);
  EXPECT_NE(report.find("uniform (rate"), std::string::npos);
  expect_compare_reads(dir / "out", rows.back()[1], dir);
}

TEST(CliAdapt, OnASurfaceModelTheErrorFallsAndTheRunResumes) {
  const auto dir = test::temp_dir("cli-adapt-surface");
  // The shipped case with its defaults but a point budget of 30000 (the CI's time; the full
  // case is docs/surfaces.md's table): rate, effectivity and the uniform run at equal points
  // (issue 16's measures) on its last four levels.
  const std::string path = test::write_file(dir / "peak.yaml", with_point_budget("cases/surfaces/sphere-peak.yaml", "30000"));
  const auto rows = adapt_with_baseline(path, dir / "full", dir);
  ASSERT_GE(rows.size(), 6u);
  EXPECT_EQ(slurp(dir / "full" / "level-02" / "background.csv").rfind("x,y,z,m11,m12,m13,m22,m23,m33\n", 0), 0u);
  // A run cut during its level 4 resumes to the same clouds (from level 3's background.csv).
  std::filesystem::create_directories(dir / "cut");
  std::filesystem::copy(dir / "full", dir / "cut", std::filesystem::copy_options::recursive);
  std::filesystem::remove_all(dir / "cut" / "uniform");
  std::filesystem::remove(dir / "cut" / "level-04" / "level.json");
  for (std::size_t l = 5; l < rows.size(); ++l) std::filesystem::remove_all(dir / "cut" / io::level_folder(static_cast<int>(l)));
  const CliRun r = run_mfp("adapt " + path + " -o " + (dir / "cut").string() + " --resume", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("resuming after level 3"), std::string::npos) << r.out;
  for (std::size_t l = 4; l < rows.size(); ++l) {
    const std::string level = io::level_folder(static_cast<int>(l));
    EXPECT_EQ(slurp(dir / "cut" / level / "cloud.csv"), slurp(dir / "full" / level / "cloud.csv")) << level;
  }
}

TEST(CliAdapt, ResumeAfterAnIncompleteLevelGivesTheUninterruptedResults) {
  const auto dir = test::temp_dir("cli-adapt-resume");
  const std::string path = test::write_file(dir / "lshape.yaml", small_lshape(4));
  ASSERT_EQ(run_mfp("adapt " + path + " -o " + (dir / "full").string(), dir).code, 0);
  ASSERT_EQ(run_mfp("adapt " + path + " -o " + (dir / "cut").string(), dir).code, 0);
  // A run cut during level 2: its level.json (written last) and everything after are missing.
  std::filesystem::remove(dir / "cut" / "level-02" / "level.json");
  std::filesystem::remove_all(dir / "cut" / "level-03");
  const CliRun r = run_mfp("adapt " + path + " -o " + (dir / "cut").string() + " --resume", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("resuming after level 1"), std::string::npos) << r.out;
  for (const char* level : {"level-00", "level-01", "level-02", "level-03"})
    EXPECT_EQ(slurp(dir / "cut" / level / "cloud.csv"), slurp(dir / "full" / level / "cloud.csv")) << level;
  // The tables agree but for the timings (columns 8 to 12).
  const auto a = csv_rows(dir / "full" / "convergence.csv"), b = csv_rows(dir / "cut" / "convergence.csv");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k)
    for (std::size_t c = 0; c < 8; ++c) EXPECT_EQ(a[k][c], b[k][c]) << "row " << k << " column " << c;
  // Resuming a finished run runs nothing; resuming with another case is refused.
  const CliRun again = run_mfp("adapt " + path + " -o " + (dir / "cut").string() + " --resume", dir);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(again.out.find("adaptive: level"), std::string::npos) << again.out;
  const std::string other = test::write_file(dir / "other.yaml", small_lshape(5));
  const CliRun refused = run_mfp("adapt " + other + " -o " + (dir / "cut").string() + " --resume", dir);
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.err.find("another case file"), std::string::npos) << refused.err;
  EXPECT_EQ(std::count(refused.err.begin(), refused.err.end(), '\n'), 1) << refused.err;
}

TEST(CliAdapt, TimeLimitStopsBeforeALevelThatWouldPassIt) {
  const auto dir = test::temp_dir("cli-adapt-time");
  std::string text = small_lshape(4);
  text.replace(text.find("max_points: 60000"), 17, "max_points: 60000\n  time_limit: 0.001");
  const std::string path = test::write_file(dir / "lshape.yaml", text);
  const CliRun r = run_mfp("adapt " + path + " -o " + (dir / "out").string(), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("stopped: time limit"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "level-00" / "level.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "level-01"));
  EXPECT_EQ(csv_rows(dir / "out" / "convergence.csv").size(), 1u);
}

TEST(CliAdapt, PointBudgetStopsBeforeALevelThatWouldPassIt) {
  const auto dir = test::temp_dir("cli-adapt-budget");
  std::string text = small_lshape(6);
  text.replace(text.find("max_points: 60000"), 17, "max_points: 1000");
  const std::string path = test::write_file(dir / "lshape.yaml", text);
  const CliRun r = run_mfp("adapt " + path + " -o " + (dir / "out").string(), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  // Level 0 has 345 points and aims at 690; level 1 (about 700) would aim at about 1400.
  EXPECT_NE(r.out.find("stopped: point budget (the next level would aim at"), std::string::npos) << r.out;
  EXPECT_EQ(csv_rows(dir / "out" / "convergence.csv").size(), 2u);
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "level-02"));
}

TEST(CliBench, AdaptiveCasesGetTheAdaptiveAgainstUniformTable) {
  const auto dir = test::temp_dir("cli-bench-adapt");
  const std::string path = test::write_file(dir / "lshape.yaml", small_lshape(3));
  const CliRun r = run_mfp("bench " + path + " -o " + (dir / "out").string(), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream in(r.out);
  std::string line;
  std::set<std::string> modes;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string name, mode, eff, range;
    double levels = 0, points = 0, err = 0, rate = 0, t = -1;
    if (!(row >> name >> mode >> levels >> points >> err >> rate >> eff >> range >> t)) continue;
    modes.insert(mode);
    EXPECT_EQ(name, "lshape");
    EXPECT_EQ(levels, 3);
    EXPECT_GT(points, 345);
    EXPECT_LT(err, 1.6e-2);
    EXPECT_GT(rate, 0.0);
  }
  EXPECT_EQ(modes, (std::set<std::string>{"adaptive", "uniform"})) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "lshape" / "report.html"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "lshape" / "uniform" / "convergence.csv"));
  EXPECT_NE(r.out.find("against uniform: adaptive err_max lower on "), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("against the peer"), std::string::npos) << r.out;
  // The targets line, recomputed from the adaptive run's convergence.csv.
  {
    const auto rows = csv_rows(dir / "out" / "lshape" / "convergence.csv");
    ASSERT_EQ(rows.size(), 3u);
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    bool effective = true, jumps = true;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const double x = std::log(std::stod(rows[k][1])), y = std::log(std::stod(rows[k][2])), eff = std::stod(rows[k][5]);
      sx += x, sy += y, sxx += x * x, sxy += x * y;
      effective = effective && eff >= 0.5 && eff <= 2.0;
      if (k > 0) jumps = jumps && std::stod(rows[k][2]) <= 1.5 * std::stod(rows[k - 1][2]);
    }
    const double n = static_cast<double>(rows.size());
    const double rate = -(n * sxy - sx * sy) / (n * sxx - sx * sx);
    const std::string expected = "targets (adaptive runs with an exact solution): rate >= 0.9 on " + std::to_string(rate >= 0.9 ? 1 : 0) +
                                 " of 1 cases, effectivity within [0.5, 2] on " + std::to_string(effective ? 1 : 0) +
                                 ", no level above 1.5x the previous on " + std::to_string(jumps ? 1 : 0);
    EXPECT_NE(r.out.find(expected), std::string::npos) << expected << "\n" << r.out;
  }

  // With a peer's tables: the summary counts the cases where mfp is lower and within 2x.
  const std::string header =
      "level,points,err_max,err_rms,est_max,effectivity,alpha_1.1,nc_mean,t_generate,t_solve,t_estimate,t_fit,t_total,est_rms\n";
  std::filesystem::create_directories(dir / "weak" / "lshape");
  test::write_file(dir / "weak" / "lshape" / "convergence.csv", header + "0,100,1,,,,,,,,,,,\n1,100000,0.5,,,,,,,,,,,\n");
  const CliRun weak = run_mfp("bench " + path + " -o " + (dir / "out2").string() + " --peer " + (dir / "weak").string(), dir);
  ASSERT_EQ(weak.code, 0) << weak.err;
  EXPECT_NE(weak.out.find("against the peer: adaptive err_max lower on 1 of 1 cases, within 2x on 1;"), std::string::npos) << weak.out;
  std::filesystem::create_directories(dir / "strong" / "lshape");
  test::write_file(dir / "strong" / "lshape" / "convergence.csv", header + "0,100,1e-9,,,,,,,,,,,\n1,100000,1e-10,,,,,,,,,,,\n");
  const CliRun strong = run_mfp("bench " + path + " -o " + (dir / "out3").string() + " --peer " + (dir / "strong").string(), dir);
  ASSERT_EQ(strong.code, 0) << strong.err;
  EXPECT_NE(strong.out.find("against the peer: adaptive err_max lower on 0 of 1 cases, within 2x on 0;"), std::string::npos) << strong.out;
}

// A case whose level 0 fails (the iterative solver gets one iteration): bench reports the
// failure and goes on (it read the last level of an empty run before).
// A surface model's adaptive case is a benchmark like a flat one: the adaptive and the
// uniform row, its error lower than the uniform run's at its points.
TEST(CliBench, ASurfaceCaseGetsTheAdaptiveAgainstUniformRows) {
  const auto dir = test::temp_dir("cli-bench-surface");
  std::string text = slurp(test::source_path("cases/surfaces/sphere-peak.yaml"));
  const auto at = text.find("  levels: 7");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 11, "  levels: 4");
  const std::string path = test::write_file(dir / "sphere-peak.yaml", text);
  const CliRun r = run_mfp("bench " + path + " -o " + (dir / "out").string(), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream in(r.out);
  std::string line;
  std::map<std::string, double> err_of;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string name, mode, eff, range;
    double levels = 0, points = 0, err = 0, rate = 0, t = -1;
    if (!(row >> name >> mode >> levels >> points >> err >> rate >> eff >> range >> t)) continue;
    EXPECT_EQ(name, "sphere-peak");
    err_of[mode] = err;
  }
  ASSERT_EQ(err_of.size(), 2u) << r.out;
  EXPECT_LT(err_of["adaptive"], err_of["uniform"]) << r.out;
  EXPECT_NE(r.out.find("against uniform: adaptive err_max lower on 1 of 1"), std::string::npos) << r.out;
}

TEST(CliBench, ALevelZeroFailureIsReportedNotACrash) {
  const auto dir = test::temp_dir("cli-bench-fail");
  const std::string path =
      test::write_file(dir / "lshape.yaml", small_lshape(2) + "solver: {linear_solver: iterative, max_iterations: 1}\n");
  const CliRun r = run_mfp("bench " + path + " -o " + (dir / "out").string(), dir);
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.out.find("FAILED"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("level 0 failed"), std::string::npos) << r.err;
}

// A run whose level 0 fails (exit 3) leaves no run record: the folder it created is gone,
// and a folder that was there keeps only what it held.
TEST(CliAdapt, ALevelZeroFailureLeavesNoRunRecord) {
  const auto dir = test::temp_dir("cli-adapt-fail0");
  const std::string path =
      test::write_file(dir / "lshape.yaml", small_lshape(2) + "solver: {linear_solver: iterative, max_iterations: 1}\n");
  const CliRun r = run_mfp("adapt " + path + " -o " + (dir / "new").string() + " --no-progress", dir);
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("level 0 failed"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "new")) << "the run left its folder";
  std::filesystem::create_directories(dir / "old");
  test::write_file(dir / "old" / "notes.txt", "mine\n");
  EXPECT_EQ(run_mfp("adapt " + path + " -o " + (dir / "old").string() + " --no-progress", dir).code, 3);
  EXPECT_FALSE(std::filesystem::exists(dir / "old" / "run.json"));
  EXPECT_EQ(slurp(dir / "old" / "notes.txt"), "mine\n");
}

// The level lines print err_max as est_max is printed (%.3e); with std::to_string an error
// below 5e-7 printed as 0.000000.
TEST(CliAdapt, LevelLinesPrintErrMaxInScientificNotation) {
  const auto dir = test::temp_dir("cli-adapt-line");
  const std::string path = test::write_file(dir / "lshape.yaml", small_lshape(1));
  const CliRun r = run_mfp("adapt " + path + " -o " + (dir / "out").string() + " --no-progress", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string line = r.out.substr(0, r.out.find('\n'));
  ASSERT_NE(line.find("level 0: "), std::string::npos) << r.out;
  EXPECT_TRUE(is_sci3(field_after(line, "est_max "))) << line;
  EXPECT_TRUE(is_sci3(field_after(line, "err_max "))) << line;
}

// -q: nothing on stdout, the files all the same; errors still on stderr; not with -v.
TEST(CliQuiet, PrintsNothingButErrors) {
  const auto dir = test::temp_dir("cli-quiet");
  const std::string path = test::write_file(dir / "lshape.yaml", small_lshape(2));
  const CliRun loud = run_mfp("generate " + path + " -o " + (dir / "loud").string(), dir);
  ASSERT_EQ(loud.code, 0) << loud.err;
  EXPECT_FALSE(loud.out.empty());
  const CliRun q = run_mfp("-q generate " + path + " -o " + (dir / "quiet").string(), dir);
  EXPECT_EQ(q.code, 0) << q.err;
  EXPECT_TRUE(q.out.empty()) << q.out;
  EXPECT_TRUE(q.err.empty()) << q.err;
  EXPECT_EQ(slurp(dir / "quiet" / "cloud.csv"), slurp(dir / "loud" / "cloud.csv"));
  const CliRun a = run_mfp("adapt " + path + " -o " + (dir / "adapt").string() + " -q", dir);
  EXPECT_EQ(a.code, 0) << a.err;
  EXPECT_TRUE(a.out.empty()) << a.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "adapt" / "convergence.csv"));
  const CliRun bad = run_mfp("-q check " + (dir / "nowhere.yaml").string(), dir);
  EXPECT_EQ(bad.code, 2);
  EXPECT_TRUE(bad.out.empty()) << bad.out;
  EXPECT_NE(bad.err.find("nowhere.yaml"), std::string::npos) << bad.err;
  EXPECT_EQ(run_mfp("-q -v check " + path, dir).code, 2);
}

TEST(CliBench, PrintsTheTable2RowOfEveryCaseAndWritesTheirClouds) {
  const auto dir = test::temp_dir("cli-bench");
  const CliRun r = run_mfp("bench " + test::source_path("cases/paper/hemisphere.yaml") + " " +
                               test::source_path("cases/paper/corner.yaml") + " -o " + (dir / "out").string(),
                           dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("alpha_1.1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("NC_1.1 in [2,6] [%]"), std::string::npos) << r.out;
  // One row per case: name, patches, nodes, alpha, mean NC, two percentages, time.
  std::istringstream in(r.out);
  std::string line;
  int rows = 0;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string name;
    double patches = 0, nodes = 0, alpha = 0, nc = 0, pa = 0, pn = 0, t = -1;
    if (!(row >> name >> patches >> nodes >> alpha >> nc >> pa >> pn >> t)) continue;
    ++rows;
    EXPECT_TRUE(name == "hemisphere" || name == "corner") << line;
    EXPECT_EQ(patches, name == "corner" ? 4 : 1);
    EXPECT_GT(nodes, 100);
    EXPECT_GE(alpha, 0.8);
    EXPECT_GE(pn, 80.0);
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / name / "cloud.csv")) << name;
  }
  EXPECT_EQ(rows, 2) << r.out;
  const CliRun bad = run_mfp("bench " + (dir / "nowhere").string(), dir);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("no such case file or folder"), std::string::npos) << bad.err;
}

TEST(CliSurface, GenerateWritesA3DCloudWithPatchColumn) {
  const auto dir = test::temp_dir("cli-surface");
  const CliRun r = run_mfp("generate " + test::source_path("cases/paper/beam.yaml") + " -o " + (dir / "out").string(), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(dir / "out" / "cloud.csv");
  std::string header, row;
  std::getline(in, header);
  EXPECT_EQ(header, "id,kind,x,y,z,pu,pv,m11,m12,m22,curve,nx,ny,alpha,nc,patch");
  std::set<std::string> patches;
  double zmin = 1e300;
  while (std::getline(in, row)) {
    patches.insert(row.substr(row.rfind(',') + 1));
    std::istringstream f(row);
    std::string cell;
    for (int k = 0; k < 5 && std::getline(f, cell, ','); ++k)
      if (k == 4) zmin = std::min(zmin, std::stod(cell));
  }
  EXPECT_EQ(patches, (std::set<std::string>{"left", "right", "web"}));
  EXPECT_NEAR(zmin, -1.2, 1e-12);  // the web hangs below the flange
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "cloud.vtu"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "summary.json"));
}

}  // namespace
}  // namespace mfp
