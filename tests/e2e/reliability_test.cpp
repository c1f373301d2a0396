// Reliability of `mfp adapt` (issue 6): a run's files are the same bit for bit on every run
// and thread count (with --no-timings), and a run killed at any moment keeps every complete
// level intact and readable, and --resume finishes it with the files of an uninterrupted run.
#include "cli_support.hpp"
#include "mfp/io/adapt_output.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <spawn.h>
#include <algorithm>
#include <chrono>
#include <csignal>
#include <map>
#include <thread>

extern char** environ;

namespace mfp {
namespace {

namespace fs = std::filesystem;
using test::csv_rows;
using test::run_mfp;
using test::slurp;

// Every regular file under dir, by relative path, with its bytes.
std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = slurp(e.path());
  return out;
}

void expect_same_tree(const fs::path& a, const fs::path& b) {
  const auto ta = tree(a), tb = tree(b);
  std::vector<std::string> na, nb;
  for (const auto& [k, v] : ta) na.push_back(k);
  for (const auto& [k, v] : tb) nb.push_back(k);
  ASSERT_EQ(na, nb) << a << " and " << b << " hold different files";
  for (const auto& [name, bytes] : ta) EXPECT_TRUE(bytes == tb.at(name)) << name << " differs between " << a << " and " << b;
}

TEST(Reliability, AdaptWritesTheSameBytesOnEveryRunAndThreadCount) {
  const auto dir = test::temp_dir("rel-determinism");
  const std::string path = test::write_file(dir / "lshape.yaml", test::small_lshape(4));
  for (const char* run : {"j1", "j2", "j2-again"}) {
    const std::string threads = std::string(run).substr(1, 1);
    const auto r = run_mfp("-j " + threads + " adapt " + path + " -o " + (dir / run).string() + " --no-timings --baseline", dir);
    ASSERT_EQ(r.code, 0) << r.err;
  }
  expect_same_tree(dir / "j1", dir / "j2");
  expect_same_tree(dir / "j2", dir / "j2-again");
  // The table holds the four levels and no times.
  const auto rows = csv_rows(dir / "j1" / "convergence.csv");
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& row : rows)
    for (std::size_t c = 8; c <= 12; ++c) EXPECT_EQ(row[c], "") << "column " << c;
}

// The generator's parallel phases (insertion, deletion, quality) test in parallel and act in
// order: the cloud is the same bytes on one and two threads, with a metric given by an
// expression (a parser per thread) and with the paper's refinement sequence (a background
// mesh), on clouds of several chunks of the parallel phases (kLookChunk = 8192 nodes).
TEST(Reliability, GenerateWritesTheSameCloudOnOneAndTwoThreads) {
  const auto dir = test::temp_dir("rel-generate-threads");
  const char* kCase = R"yaml(name: threads
geometry:
  curves:
    - {id: outer, type: polyline, points: [[0,0],[1,0],[1,1],[0,1]], closed: true}
    - {id: hole, type: circle, center: [0.6, 0.45], radius: 0.15}
  loops:
    - [outer]
    - [hole]
metric:
  spacing: {h1: "0.006 + 0.02 * abs(x - 0.3)", h2: "0.002 + 0.006 * abs(x - 0.3)", angle: "0.4 + y"}
)yaml";
  for (const char* variant : {"expression", "refined", "separated"}) {
    std::string text = kCase;
    if (std::string(variant) == "refined") text += "generator:\n  refinements: 2\n";
    if (std::string(variant) == "separated") text += "generator:\n  separation: 0.85\n";
    const std::string path = test::write_file(dir / (std::string(variant) + ".yaml"), text);
    for (const char* threads : {"1", "2"}) {
      const auto r = run_mfp(std::string("-j ") + threads + " generate " + path + " -o " + (dir / variant / threads).string(), dir);
      ASSERT_EQ(r.code, 0) << r.err;
    }
    const std::string one = slurp(dir / variant / "1" / "cloud.csv");
    EXPECT_GT(std::count(one.begin(), one.end(), '\n'), 20000) << variant << ": the cloud spans several chunks";
    EXPECT_TRUE(one == slurp(dir / variant / "2" / "cloud.csv")) << variant;
  }
}

// Starts mfp with the arguments, output to files in dir; returns the process id.
pid_t spawn_mfp(const std::vector<std::string>& args) {
  std::vector<std::string> all{MFP_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

// The moments of the kills are set by what the run has written, not by the clock, so that
// they land inside the run on a loaded or sanitized machine too: as soon as a level's folder
// appears (its files are being written), and as soon as a level is complete (the next one is
// being computed).
struct KillPoint {
  const char* file;  // relative to the output folder; kill as soon as it exists
  const char* name;
};

TEST(Reliability, AKilledRunKeepsItsCompleteLevelsAndResumesToTheSameBytes) {
  const auto dir = test::temp_dir("rel-kill");
  const std::string path = test::write_file(dir / "lshape.yaml", test::small_lshape(5));
  ASSERT_EQ(run_mfp("adapt " + path + " -o " + (dir / "full").string() + " --no-timings", dir).code, 0);

  for (const KillPoint& at : {KillPoint{"level-00", "writing-level-0"}, KillPoint{"level-01/level.json", "computing-level-2"},
                              KillPoint{"level-03", "writing-level-3"}, KillPoint{"level-03/level.json", "computing-level-4"}}) {
    const fs::path out = dir / (std::string("cut-") + at.name);
    const pid_t pid = spawn_mfp({"adapt", path, "-o", out.string(), "--no-timings"});
    ASSERT_GT(pid, 0);
    int status = 0;
    bool exited = false;
    while (!fs::exists(out / at.file)) {
      if (::waitpid(pid, &status, WNOHANG) == pid) {
        exited = true;
        break;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    ASSERT_FALSE(exited) << "mfp ended before " << at.file << " appeared";
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
    // Every kill point comes before the last level, so mfp was still running.
    EXPECT_TRUE(WIFSIGNALED(status)) << at.name;

    // Every level with its level.json is complete: the record reads back and its files are
    // those of the uninterrupted run.
    int complete = 0;
    if (fs::exists(out))
      for (const auto& e : fs::directory_iterator(out)) {
        if (!e.is_directory() || !fs::exists(e.path() / "level.json")) continue;
        ++complete;
        const auto record = io::level_record_from_json(nlohmann::json::parse(slurp(e.path() / "level.json")));
        EXPECT_EQ(csv_rows(e.path() / "cloud.csv").size(), record.points) << e.path();
        for (const char* f : {"cloud.csv", "cloud.vtu", "cloud.svg", "level.json"})
          EXPECT_TRUE(slurp(e.path() / f) == slurp(dir / "full" / e.path().filename() / f)) << e.path() / f;
      }
    SCOPED_TRACE(std::string("killed ") + at.name + ", " + std::to_string(complete) + " complete levels");
    const auto r = run_mfp("adapt " + path + " -o " + out.string() + " --no-timings --resume", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    expect_same_tree(dir / "full", out);
  }
}

}  // namespace
}  // namespace mfp
