// Background meshes in CSV files: a metric.background file of a case, and the
// background.csv that an adaptive level writes for the next (and that --resume reads back).
// Errors are InputErrors naming the CSV file, its line (and column) and `key`.
#pragma once

#include "mfp/core/metric.hpp"
#include "mfp/core/types.hpp"

#include <functional>
#include <string>
#include <vector>

namespace mfp::core {

// Reads the named columns of a CSV file (any order, more columns allowed; blank lines and
// lines starting with # skipped) and hands each row to `row` with its line number. Every
// field must be a finite number; a file without rows is refused.
void read_csv_columns(const std::string& path, const std::string& key, const std::vector<std::string>& names,
                      const std::function<void(const std::vector<double>&, int)>& row);

// The nodes and metrics of a 2D background CSV with the header x,y,m11,m12,m22 (any column
// order, more columns allowed), each metric checked SPD.
void read_background_points(const std::string& path, const std::string& key, std::vector<Vec2>& points, std::vector<Metric2>& metrics);

// The same for a 3D background (surface models): x,y,z,m11,m12,m13,m22,m23,m33, each tensor
// checked symmetric positive definite.
void read_background3_points(const std::string& path, const std::string& key, std::vector<Vec3>& points,
                             std::vector<Eigen::Matrix3d>& metrics);

}  // namespace mfp::core
