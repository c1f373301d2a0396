// The folder of one adaptive (or uniform) run (docs/outputs.md): run.json (the case, its
// fingerprint and the mode), level-NN/ per completed level (cloud files, background.csv,
// level.json), convergence.csv and report.html. A RunFolder holds the folder locked while
// it lives, so two runs never write into one folder at once; --resume continues after the
// last complete level of an earlier run of the same case file and mode.
#pragma once

#include "mfp/adapt/loop.hpp"
#include "mfp/io/adapt_output.hpp"
#include "mfp/io/writers.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace mfp::io {

// An output folder held by one run while it lives (flock on the folder): created when
// missing, and a folder that another live run holds is refused (core::InputError at
// --output: exit 2, one line, nothing touched). A folder this lock created and that is
// still empty when it ends (the run failed before writing) is removed. Every command that
// writes a folder holds one (mfp generate, solve, adapt).
//
// A folder belongs to one case file: the results record it in `.mfp-case` (the canonical
// path of the case file), and a run of another case file into it is refused the same way,
// so the results of two cases never mix. A run of the same case file replaces the earlier
// results: commit() removes the files of mfp's other commands that it does not write
// (a solve's solution.vtu after a generate, an adaptive run's levels after a solve).
class FolderLock {
 public:
  FolderLock(std::filesystem::path dir, const std::string& case_file);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  bool created() const { return created_; }

  // Adds `.mfp-case` to the results, commits them, and removes the other commands' files
  // (mfp generate and solve: every known output not in `results`).
  void commit(OutputSet& results) const;
  // For an adaptive run: adds `.mfp-case` to `results` (its run.json), ...
  void mark(OutputSet& results) const;
  // ... and, once its first level is written, removes the files that mfp generate and solve
  // write (cloud.csv, cloud.vtu, cloud.svg, error.svg, solution.vtu, summary.json).
  void remove_cloud_outputs() const;
  // Removes `.mfp-case` when the folder had none before this run (a run that wrote nothing).
  void unmark() const;

  static constexpr const char* kCaseMarker = ".mfp-case";

 private:
  std::filesystem::path dir_;
  std::string case_file_;  // canonical
  int fd_ = -1;
  bool created_ = false;  // the folder did not exist before
  bool marked_ = false;   // the folder held this case's .mfp-case before the run
};

class RunFolder {
 public:
  // Creates dir when missing and locks it; a folder another live run holds is refused
  // (core::InputError at `key`, the command's output option).
  RunFolder(std::filesystem::path dir, std::string case_file, std::string case_name, std::string mode);
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  const std::filesystem::path& dir() const { return dir_; }

  // The complete levels of an earlier run here (level.json and cloud.csv, in order from
  // level 0), refusing a folder written from another case file or mode; empty when the
  // folder holds no run.
  std::vector<LevelRecord> resumable_levels() const;
  // The metrics that level `last` wrote for the next one (its background.csv).
  std::shared_ptr<const core::MetricField> next_background(const LevelRecord& last) const;
  // The same for a surface model's run (its background.csv holds 3D tensors).
  std::shared_ptr<const core::MetricField3> next_background3(const LevelRecord& last) const;

  // Starts writing at first_level: removes the level folders from first_level on and the
  // temporaries a killed run leaves, then writes run.json.
  void start(int first_level);
  // A completed level's folder: cloud.csv, cloud.vtu, cloud.svg (titled `title`), the
  // next metrics (background.csv) and, last, level.json, which marks the level complete.
  void write_level(const adapt::LevelResult& r, const LevelRecord& record, const std::string& title, const NodeColumns& columns);
  // convergence.csv, report.html of the given runs (this one first) and levels.pvd (the
  // levels' cloud.vtu as a series for ParaView).
  void write_tables(const std::vector<LevelRecord>& levels, const std::vector<ReportRun>& report) const;
  // A run that completed no level leaves nothing behind: its run.json is removed, and the
  // folder too when this run created it and it is empty.
  void forget_empty_run();

  // FNV-1a of the case file's bytes, as recorded in run.json.
  static std::string fingerprint(const std::string& case_file);

 private:
  std::filesystem::path dir_;
  std::string case_file_, case_name_, mode_;
  std::unique_ptr<FolderLock> lock_;
  bool cloud_outputs_removed_ = false;
};

// convergence.csv read back (mfp compare): level, points, err_max, err_rms, est_max,
// effectivity, alpha_1.1, nc_mean, the times and est_rms where given; `exact` is true where
// err_max is. Errors name the file and line.
std::vector<LevelRecord> read_convergence_csv(const std::string& path);

}  // namespace mfp::io
