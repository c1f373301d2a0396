// Output files of a generated cloud: cloud.csv, cloud.vtu (ParaView), cloud.svg and
// summary.json. Every file is written under a temporary name; OutputSet::commit() renames
// them all once every one is complete, so a failure leaves nothing half-written.
#pragma once

#include "mfp/core/point_cloud.hpp"
#include "mfp/core/segment_index.hpp"
#include "mfp/generator/generator.hpp"
#include "mfp/generator/surface_model.hpp"
#include "mfp/solver/solver.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace mfp::io {

// Whether this process writes files (default true). In a run across K processes only rank 0
// writes: on the others OutputSet and RunFolder do everything but touch the disk.
void set_process_writes(bool writes);
bool process_writes();

class OutputSet {
 public:
  explicit OutputSet(std::filesystem::path dir);
  ~OutputSet();  // removes uncommitted temporaries
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // Writes `content` to a temporary file standing for dir/name.
  void add(const std::string& name, const std::string& content);
  // Renames every temporary to its final name.
  void commit();
  // Whether `name` is one of the files added.
  bool has(const std::string& name) const;
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> pending_;
  bool committed_ = false;
};

// Shortest decimal text that reads back to the same double (std::to_chars).
std::string format_double(double v);

// Extra per-node columns (name, values), appended after the standard ones.
using NodeColumns = std::vector<std::pair<std::string, const std::vector<double>*>>;

// cloud.csv: id,kind,x,y,z,pu,pv,m11,m12,m22,curve,nx,ny,alpha,nc, the extra columns, then
// patch (the patch id on surface models, empty on a flat domain).
std::string cloud_csv(const core::PointCloud& cloud, const generator::NodeQuality& quality, const NodeColumns& extra = {});
// VTK XML unstructured grid of vertex cells with point data kind, metric, alpha, NC and the
// extra columns.
// A VTK XML unstructured grid with raw appended (binary, compressed) arrays: a vertex cell per
// node, a line cell per boundary segment and the given triangles (triangulate.hpp); point data
// kind, metric (3 components), metric_tensor (3 x 3, the active tensors), alpha, NC, patch
// (surface models) and the extra columns.
std::string cloud_vtu(const core::PointCloud& cloud, const generator::NodeQuality& quality, const NodeColumns& extra = {},
                      const std::vector<core::BoundarySegment>& boundary = {}, const std::vector<std::array<int, 3>>& triangles = {});
// A ParaView collection (.pvd) of (time, file) datasets: the levels of an adaptive run.
std::string pvd_series(const std::vector<std::pair<double, std::string>>& files);
// cloud.svg: the boundary segments and the nodes, coloured by alpha (with its colour bar);
// a flat cloud's dots sized from each node's own spacing.
std::string cloud_svg(const core::PointCloud& cloud, const generator::NodeQuality& quality,
                      const std::vector<core::BoundarySegment>& boundary, const std::string& title);
// error.svg: the same drawing coloured by log10 |value| (a nodal error or its estimate),
// with its colour bar labelled `label`.
std::string error_svg(const core::PointCloud& cloud, const std::vector<core::BoundarySegment>& boundary, const std::string& title,
                      const std::vector<double>& values, const std::string& label);
// The files of one cloud, added to `out`: cloud.csv, the VTU (`vtu_name`: cloud.vtu, or
// solution.vtu for a solve) and cloud.svg titled `title`, with the extra columns in the
// first two; error.svg when the columns hold `err` (else `est`). Every command and every adaptive level writes its cloud through this.
// `triangles`: the cloud's triangulation when the caller has it (else it is made here).
void add_cloud_files(OutputSet& out, const core::PointCloud& cloud, const generator::NodeQuality& quality,
                     const std::vector<core::BoundarySegment>& boundary, const std::string& title, const NodeColumns& extra = {},
                     const std::string& vtu_name = "cloud.vtu", const std::vector<std::array<int, 3>>* triangles = nullptr);
inline void add_cloud_files(OutputSet& out, const generator::GeneratedCloud& g, const std::string& title, const NodeColumns& extra = {},
                            const std::string& vtu_name = "cloud.vtu", const std::vector<std::array<int, 3>>* triangles = nullptr) {
  add_cloud_files(out, g.cloud, g.quality, g.boundary, title, extra, vtu_name, triangles);
}
// summary.json of a generator run; for a surface model, `patches` adds one entry per patch.
// `triangles`: the cloud's triangulation for the covering radius when the caller has it
// (else it is made here).
nlohmann::json generator_summary_json(const generator::GeneratedCloud& result, const std::string& case_name,
                                      const std::vector<generator::PatchReport>& patches = {},
                                      const std::vector<std::array<int, 3>>* triangles = nullptr);
// The solve part of summary.json; errors only when an exact solution is known.
nlohmann::json solve_summary_json(const solver::SolveSummary& s, const solver::ErrorNorms* errors);

}  // namespace mfp::io
