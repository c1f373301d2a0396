// Background meshes in CSV: named numeric columns, each row checked (docs/case-files.md,
// metric.background; docs/outputs.md, background.csv).
#include "mfp/core/background_csv.hpp"

#include "mfp/core/metric_field.hpp"

#include "mfp/core/error.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace mfp::core {

// Reads the named columns of a CSV file (any order, more columns allowed) and hands each
// row to `row` with its line number.
void read_csv_columns(const std::string& path, const std::string& key, const std::vector<std::string>& names,
                      const std::function<void(const std::vector<double>&, int)>& row) {
  std::ifstream in(path);
  if (!in) throw InputError({path, 0, 0, key}, "cannot open the background mesh file");
  std::string expected;
  for (const auto& n : names) expected += (expected.empty() ? "" : ",") + n;
  std::string line;
  int line_no = 0;
  auto split = [](const std::string& s) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string f;
    while (std::getline(ss, f, ',')) {
      const auto b = f.find_first_not_of(" \t\r");
      const auto e = f.find_last_not_of(" \t\r");
      out.push_back(b == std::string::npos ? std::string() : f.substr(b, e - b + 1));
    }
    if (!s.empty() && s.back() == ',') out.emplace_back();
    return out;
  };
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    header = split(line);
    break;
  }
  if (header.empty()) throw InputError({path, line_no, 0, key}, "the background mesh file is empty (expected the header " + expected + ")");
  std::vector<int> col(names.size(), -1);
  for (std::size_t k = 0; k < names.size(); ++k) {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == names[k]) {
        if (col[k] >= 0)
          throw InputError({path, line_no, 0, key}, "the header has the column '" + names[k] + "' twice (columns " +
                                                        std::to_string(col[k] + 1) + " and " + std::to_string(i + 1) + "; expected " +
                                                        expected + ")");
        col[k] = static_cast<int>(i);
      }
    if (col[k] < 0) throw InputError({path, line_no, 0, key}, "the header has no column '" + names[k] + "' (expected " + expected + ")");
  }
  std::vector<double> v(names.size());
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const auto fields = split(line);
    if (fields.size() != header.size()) {
      std::ostringstream msg;
      msg << "row has " << fields.size() << " fields, the header has " << header.size();
      throw InputError({path, line_no, 0, key}, msg.str());
    }
    for (std::size_t k = 0; k < names.size(); ++k) {
      const std::string& f = fields[col[k]];
      std::size_t used = 0;
      try {
        v[k] = std::stod(f, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != f.size() || !std::isfinite(v[k]))
        throw InputError({path, line_no, col[k] + 1, key}, "column " + names[k] + ": '" + f + "' is not a finite number");
    }
    row(v, line_no);
    ++rows;
  }
  if (rows == 0) throw InputError({path, line_no, 0, key}, "the background mesh has no nodes");
}

void read_background_points(const std::string& path, const std::string& key, std::vector<core::Vec2>& points,
                            std::vector<Metric2>& metrics) {
  points.clear();
  metrics.clear();
  read_csv_columns(path, key, {"x", "y", "m11", "m12", "m22"}, [&](const std::vector<double>& v, int line) {
    const std::string why = Metric2::why_not_spd(v[2], v[3], v[4]);
    if (!why.empty()) throw InputError({path, line, 0, key}, why);
    points.emplace_back(v[0], v[1]);
    metrics.emplace_back(v[2], v[3], v[4]);
  });
}

void read_background3_points(const std::string& path, const std::string& key, std::vector<Vec3>& points, std::vector<Matrix3>& metrics) {
  points.clear();
  metrics.clear();
  read_csv_columns(path, key, {"x", "y", "z", "m11", "m12", "m13", "m22", "m23", "m33"}, [&](const std::vector<double>& v, int line) {
    Matrix3 m;
    m << v[3], v[4], v[5], v[4], v[6], v[7], v[5], v[7], v[8];
    const std::string why = why_not_spd3(m);
    if (!why.empty()) throw InputError({path, line, 0, key}, why);
    points.emplace_back(v[0], v[1], v[2]);
    metrics.push_back(m);
  });
}

}  // namespace mfp::core
