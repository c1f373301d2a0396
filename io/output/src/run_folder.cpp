#include "mfp/io/run_folder.hpp"

#include "mfp/core/background_csv.hpp"
#include "mfp/core/error.hpp"
#include "mfp/core/medit.hpp"
#include "mfp/io/triangulate.hpp"

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace mfp::io {

namespace fs = std::filesystem;
using core::InputError;

namespace {

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::string RunFolder::fingerprint(const std::string& case_file) {
  std::ifstream in(case_file, std::ios::binary);
  std::uint64_t h = 1469598103934665603ull;
  char ch;
  while (in.get(ch)) {
    h ^= static_cast<unsigned char>(ch);
    h *= 1099511628211ull;
  }
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

namespace {

// The files mfp generate and solve write at the top of a folder, and those of an adaptive run.
constexpr const char* kCloudOutputs[] = {"cloud.csv", "cloud.vtu", "cloud.svg", "error.svg", "solution.vtu", "summary.json"};
constexpr const char* kRunOutputs[] = {"run.json", "convergence.csv", "report.html", "levels.pvd"};

bool is_level_folder(const std::string& name) {
  return name.rfind("level-", 0) == 0 && name.size() > 6 && std::all_of(name.begin() + 6, name.end(), ::isdigit);
}

std::string canonical(const std::string& file) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(file, ec), ec);
  return ec ? file : p.string();
}

}  // namespace

FolderLock::FolderLock(fs::path dir, const std::string& case_file) : dir_(std::move(dir)), case_file_(canonical(case_file)) {
  if (!process_writes()) return;
  std::error_code ec;
  created_ = !fs::exists(dir_, ec);
  fs::create_directories(dir_, ec);
  if (ec) throw InputError({dir_.string(), 0, 0, "--output"}, "cannot create the output folder: " + ec.message());
  fd_ = ::open(dir_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) throw InputError({dir_.string(), 0, 0, "--output"}, "cannot open the output folder");
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    fd_ = -1;
    throw InputError({dir_.string(), 0, 0, "--output"}, "another mfp run is writing into this folder; wait for it or choose another -o");
  }
  // The case whose results the folder holds (none: a new folder, or one from before the record).
  std::ifstream marker(dir_ / kCaseMarker, std::ios::binary);
  std::string owner;
  if (marker && std::getline(marker, owner) && !owner.empty() && owner != case_file_) {
    ::close(fd_);
    fd_ = -1;
    throw InputError({dir_.string(), 0, 0, "--output"}, "this folder holds the results of another case file (" + core::printable(owner) +
                                                            "); choose another -o, or remove the folder");
  }
  marked_ = !owner.empty();
}

void FolderLock::commit(OutputSet& results) const {
  results.add(kCaseMarker, case_file_ + "\n");
  results.commit();
  if (!process_writes()) return;
  std::error_code ec;
  for (const char* name : kCloudOutputs)
    if (!results.has(name)) fs::remove(dir_ / name, ec);
  for (const char* name : kRunOutputs) fs::remove(dir_ / name, ec);
  fs::remove_all(dir_ / "uniform", ec);
  for (const auto& e : fs::directory_iterator(dir_, ec))
    if (is_level_folder(e.path().filename().string())) fs::remove_all(e.path(), ec);
}

void FolderLock::mark(OutputSet& results) const { results.add(kCaseMarker, case_file_ + "\n"); }

void FolderLock::remove_cloud_outputs() const {
  if (!process_writes()) return;
  std::error_code ec;
  for (const char* name : kCloudOutputs) fs::remove(dir_ / name, ec);
}

void FolderLock::unmark() const {
  if (!process_writes() || marked_) return;
  std::error_code ec;
  fs::remove(dir_ / kCaseMarker, ec);
}

FolderLock::~FolderLock() {
  if (fd_ < 0) return;
  std::error_code ec;
  if (created_ && fs::is_empty(dir_, ec)) fs::remove(dir_, ec);
  ::close(fd_);  // releases the lock
}

RunFolder::RunFolder(fs::path dir, std::string case_file, std::string case_name, std::string mode)
    : dir_(std::move(dir)),
      case_file_(std::move(case_file)),
      case_name_(std::move(case_name)),
      mode_(std::move(mode)),
      lock_(std::make_unique<FolderLock>(dir_, case_file_)) {}

RunFolder::~RunFolder() = default;

std::vector<LevelRecord> RunFolder::resumable_levels() const {
  std::vector<LevelRecord> out;
  std::error_code ec;
  const fs::path run_json = dir_ / "run.json";
  if (!fs::exists(run_json, ec)) return out;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file(run_json));
  } catch (const std::exception&) {
    throw InputError({run_json.string(), 0, 0, "--resume"}, "unreadable run record; run without --resume");
  }
  if (j.value("case_fingerprint", "") != fingerprint(case_file_) || j.value("mode", "") != mode_)
    throw InputError({run_json.string(), 0, 0, "--resume"},
                     "this folder holds a run of another case file (or mode); run without --resume or choose another -o");
  for (int k = 0;; ++k) {
    const fs::path folder = dir_ / level_folder(k);
    if (!fs::exists(folder / "level.json", ec) || !fs::exists(folder / "cloud.csv", ec)) break;
    try {
      LevelRecord r = level_record_from_json(nlohmann::json::parse(read_file(folder / "level.json")));
      if (r.level != k) break;
      out.push_back(std::move(r));
    } catch (const std::exception&) {
      break;
    }
  }
  return out;
}

namespace {
// A level's background.csv, which --resume needs.
fs::path background_of(const fs::path& dir, const LevelRecord& last) {
  const fs::path bg = dir / level_folder(last.level) / "background.csv";
  std::error_code ec;
  if (!last.has_next || !fs::exists(bg, ec))
    throw InputError({bg.string(), 0, 0, "--resume"}, "the last complete level has no background.csv; run without --resume");
  return bg;
}
}  // namespace

std::shared_ptr<const core::MetricField> RunFolder::next_background(const LevelRecord& last) const {
  std::vector<core::Vec2> pts;
  std::vector<core::Metric2> ms;
  core::read_background_points(background_of(dir_, last).string(), "--resume", pts, ms);
  return std::make_shared<core::SmoothBackgroundMesh>(std::move(pts), std::move(ms));
}

std::shared_ptr<const core::MetricField3> RunFolder::next_background3(const LevelRecord& last) const {
  std::vector<core::Vec3> pts;
  std::vector<core::Matrix3> ms;
  core::read_background3_points(background_of(dir_, last).string(), "--resume", pts, ms);
  return std::make_shared<core::SmoothBackgroundMesh3>(std::move(pts), std::move(ms));
}

void RunFolder::start(int first_level) {
  if (!process_writes()) return;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir_, ec)) {
    const std::string name = e.path().filename().string();
    if (is_level_folder(name) && std::stoi(name.substr(6)) >= first_level) fs::remove_all(e.path(), ec);
    else if (name.size() > 5 && name.front() == '.' && name.ends_with(".tmp") && e.is_regular_file(ec)) fs::remove(e.path(), ec);
  }
  OutputSet run(dir_);
  lock_->mark(run);
  nlohmann::json j;
  j["case"] = case_name_;
  j["case_file"] = case_file_;
  j["case_fingerprint"] = fingerprint(case_file_);
  j["mode"] = mode_;
  run.add("run.json", j.dump(2) + "\n");
  run.commit();
}

void RunFolder::forget_empty_run() {
  if (!process_writes()) return;
  std::error_code ec;
  fs::remove(dir_ / "run.json", ec);  // the folder itself, when this run made it, goes with the lock
  lock_->unmark();
}

void RunFolder::write_level(const adapt::LevelResult& r, const LevelRecord& record, const std::string& title, const NodeColumns& columns) {
  OutputSet level(dir_ / level_folder(r.level));
  const std::vector<std::array<int, 3>> triangles = triangulate_cloud(r.cloud, r.boundary);
  add_cloud_files(level, r.cloud, r.quality, r.boundary, title, columns, "cloud.vtu", &triangles);
  if (!r.next3.empty()) {
    // A surface model's next metrics in space (the format of metric.background on surfaces).
    level.add("background.csv", background3_csv(r.cloud.xyz, r.next3));
  } else if (!r.next.empty()) {
    level.add("background.csv", background_csv(r.cloud.uv, r.next));
    // The same metrics for MMG, BAMG and FreeFEM: on the cloud's triangulation, with the
    // boundary segments as edges.
    std::vector<std::array<int, 2>> edges;
    for (const core::BoundarySegment& s : r.boundary) edges.push_back({s.node0, s.node1});
    level.add("next.mesh", core::medit_mesh_text(r.cloud.uv, triangles, edges));
    level.add("next.sol", core::medit_sol_text(r.next));
  }
  level.add("level.json", to_json(record).dump(2) + "\n");  // last: it marks the level complete
  level.commit();
  if (!cloud_outputs_removed_) {
    lock_->remove_cloud_outputs();  // an earlier generate's or solve's files of this case
    cloud_outputs_removed_ = true;
  }
}

void RunFolder::write_tables(const std::vector<LevelRecord>& levels, const std::vector<ReportRun>& report) const {
  OutputSet table(dir_);
  table.add("convergence.csv", convergence_csv(levels));
  table.add("report.html", adapt_report_html(case_name_, report));
  // The levels as a time series for ParaView (the level number as its time).
  std::vector<std::pair<double, std::string>> series;
  for (const LevelRecord& r : levels) series.emplace_back(r.level, level_folder(r.level) + "/cloud.vtu");
  table.add("levels.pvd", pvd_series(series));
  table.commit();
}

std::vector<LevelRecord> read_convergence_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError({path, 0, 0, ""}, "cannot open the convergence table (run mfp adapt first)");
  std::string line;
  std::getline(in, line);
  if (line.rfind("level,points,err_max,err_rms,est_max", 0) != 0)
    throw InputError({path, 1, 1, ""}, "not an mfp convergence.csv (unexpected header)");
  std::vector<LevelRecord> out;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    std::vector<std::string> f;
    std::stringstream row(line);
    for (std::string v; std::getline(row, v, ',');) f.push_back(v);
    if (f.size() < 5) throw InputError({path, line_no, 1, ""}, "a row needs at least 5 fields");
    f.resize(14);
    LevelRecord r;
    try {
      auto number = [](const std::string& s) { return s.empty() ? 0.0 : std::stod(s); };
      r.level = std::stoi(f[0]);
      r.points = static_cast<std::size_t>(std::stod(f[1]));
      r.exact = !f[2].empty();
      r.err_max = number(f[2]);
      r.err_rms = number(f[3]);
      r.est_max = number(f[4]);  // empty for a peer without an estimate
      r.effectivity = number(f[5]);
      r.alpha = number(f[6]);
      r.nc_mean = number(f[7]);
      r.timed = !f[12].empty();
      r.t_generate = number(f[8]);
      r.t_solve = number(f[9]);
      r.t_estimate = number(f[10]);
      r.t_fit = number(f[11]);
      r.t_total = number(f[12]);
      r.est_rms = number(f[13]);
    } catch (const std::exception&) {
      throw InputError({path, line_no, 1, ""}, "a field is not a number");
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace mfp::io
