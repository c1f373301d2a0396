#include "mfp/io/writers.hpp"

#include "mfp/core/error.hpp"
#include "mfp/io/triangulate.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>

#include <zlib.h>

namespace mfp::io {

namespace fs = std::filesystem;

namespace {
bool g_process_writes = true;
}  // namespace

void set_process_writes(bool writes) { g_process_writes = writes; }
bool process_writes() { return g_process_writes; }

OutputSet::OutputSet(fs::path dir) : dir_(std::move(dir)) {}

OutputSet::~OutputSet() {
  if (committed_) return;
  std::error_code ec;
  for (const auto& [tmp, final_path] : pending_) fs::remove(tmp, ec);
}

void OutputSet::add(const std::string& name, const std::string& content) {
  if (!g_process_writes) return;
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw core::InputError({dir_.string(), 0, 0, "output.dir"}, "cannot create the output folder: " + ec.message());
  const fs::path final_path = dir_ / name;
  const fs::path tmp = dir_ / ("." + name + ".tmp");
  bool written = false;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (out) {
      out.write(content.data(), static_cast<std::streamsize>(content.size()));
      out.close();
      written = !out.fail();
    }
  }
  if (!written) {
    // A full disk (or a file-size limit): no temporary is left behind, and the others of
    // this set go with its destructor.
    fs::remove(tmp, ec);
    throw core::InputError({final_path.string(), 0, 0, "output.dir"}, "writing the output file failed (disk full or not writable?)");
  }
  pending_.emplace_back(tmp, final_path);
}

void OutputSet::commit() {
  for (const auto& [tmp, final_path] : pending_) {
    std::error_code ec;
    fs::rename(tmp, final_path, ec);
    if (ec) throw core::InputError({final_path.string(), 0, 0, "output.dir"}, "cannot rename the output file: " + ec.message());
  }
  committed_ = true;
}

bool OutputSet::has(const std::string& name) const {
  for (const auto& [tmp, final_path] : pending_)
    if (final_path == dir_ / name) return true;
  return false;
}

std::string format_double(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string cloud_csv(const core::PointCloud& c, const generator::NodeQuality& q, const NodeColumns& extra) {
  std::string out = "id,kind,x,y,z,pu,pv,m11,m12,m22,curve,nx,ny,alpha,nc";
  for (const auto& [name, values] : extra) out += "," + name;
  out += ",patch\n";
  // Blocks of rows formatted in parallel, joined in order (the same bytes on any number of
  // threads).
  constexpr std::size_t kRows = 8192;
  const std::size_t blocks = (c.size() + kRows - 1) / kRows;
  std::vector<std::string> text(blocks);
#if defined(_OPENMP)
#pragma omp parallel for schedule(dynamic, 1)
#endif
  for (std::size_t b = 0; b < blocks; ++b) {
    std::string& t = text[b];
    const std::size_t end = std::min(c.size(), (b + 1) * kRows);
    t.reserve((end - b * kRows) * 160);
    for (std::size_t i = b * kRows; i < end; ++i) {
      const auto& m = c.metric[i];
      t += std::to_string(i);
      t += ',';
      t += core::to_string(c.kind[i]);
      for (double v : {c.xyz[i].x(), c.xyz[i].y(), c.xyz[i].z(), c.uv[i].x(), c.uv[i].y(), m.a(), m.b(), m.c()}) {
        t += ',';
        t += format_double(v);
      }
      t += ',';
      if (c.curve[i] >= 0) t += c.curve_names[c.curve[i]];
      t += ',';
      t += format_double(c.normal[i].x());
      t += ',';
      t += format_double(c.normal[i].y());
      t += ',';
      t += format_double(q.alpha[i]);
      t += ',';
      t += std::to_string(q.nc[i]);
      for (const auto& [name, values] : extra) {
        t += ',';
        t += format_double((*values)[i]);
      }
      t += ',';
      if (!c.patch.empty()) t += c.patch_names[c.patch[i]];
      t += '\n';
    }
  }
  std::size_t size = out.size();
  for (const std::string& t : text) size += t.size();
  out.reserve(size);
  for (std::string& t : text) {
    out += t;
    std::string().swap(t);
  }
  return out;
}

namespace {

// A VTK XML file's data arrays in raw appended form, zlib-compressed as VTK's
// vtkZLibDataCompressor reads them: each array's XML element names its offset into the
// appended block, which holds, per array, a header of UInt64s (the number of blocks, the
// block size, the size of a last partial block or 0, each block's compressed size) and the
// compressed blocks.
class AppendedArrays {
 public:
  static constexpr std::size_t kBlock = 1 << 20;  // uncompressed bytes per block
  static constexpr int kLevel = 1;                // zlib's fastest: 4% larger than its default, half the time

  template <typename T>
  void add(std::ostringstream& xml, const char* type, const std::string& name, int components, const std::vector<T>& values) {
    xml << "<DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\"" << components
        << "\" format=\"appended\" offset=\"" << data_.size() << "\"/>\n";
    const std::size_t bytes = values.size() * sizeof(T);
    const char* raw = reinterpret_cast<const char*>(values.data());
    const std::size_t blocks = (bytes + kBlock - 1) / kBlock;
    std::vector<std::uint64_t> header{blocks, kBlock, bytes % kBlock};
    // The blocks are independent streams: compressed in parallel, concatenated in order
    // (the same bytes on any number of threads).
    std::vector<std::string> compressed(blocks);
    bool failed = false;
#if defined(_OPENMP)
#pragma omp parallel for schedule(dynamic, 1) reduction(|| : failed)
#endif
    for (std::size_t b = 0; b < blocks; ++b) {
      const std::size_t size = std::min(kBlock, bytes - b * kBlock);
      uLongf out_size = compressBound(static_cast<uLong>(size));
      std::string& block = compressed[b];
      block.assign(out_size, '\0');
      const int rc = compress2(reinterpret_cast<Bytef*>(block.data()), &out_size, reinterpret_cast<const Bytef*>(raw + b * kBlock),
                               static_cast<uLong>(size), kLevel);
      failed = failed || rc != Z_OK;
      block.resize(out_size);
    }
    MFP_CHECK(!failed, "zlib could not compress a VTU array");
    for (const std::string& block : compressed) header.push_back(block.size());
    data_.append(reinterpret_cast<const char*>(header.data()), header.size() * sizeof(std::uint64_t));
    for (const std::string& block : compressed) data_ += block;
  }
  const std::string& data() const { return data_; }

 private:
  std::string data_;
};

}  // namespace

std::string cloud_vtu(const core::PointCloud& c, const generator::NodeQuality& q, const NodeColumns& extra,
                      const std::vector<core::BoundarySegment>& boundary, const std::vector<std::array<int, 3>>& triangles) {
  static_assert(std::endian::native == std::endian::little, "the VTU writer writes the machine's bytes as little-endian");
  const std::size_t n = c.size(), lines = boundary.size(), cells = n + lines + triangles.size();
  std::ostringstream xml;
  AppendedArrays arrays;
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\" "
         "compressor=\"vtkZLibDataCompressor\">\n"
      << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << cells << "\">\n<Points>\n";
  std::vector<double> xyz;
  xyz.reserve(3 * n);
  for (const auto& p : c.xyz) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
  arrays.add(xml, "Float64", "Points", 3, xyz);
  // Cells: a vertex per node, a line per boundary segment (so that the boundary, holes and
  // cracks included, shows as curves), then the triangles of the cloud's triangulation (so
  // that ParaView's contours and colour maps fill the domain and respect its holes).
  std::vector<std::int64_t> connectivity, offsets;
  std::vector<std::uint8_t> types;
  for (std::size_t i = 0; i < n; ++i) {
    connectivity.push_back(static_cast<std::int64_t>(i));
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    types.push_back(1);  // VTK_VERTEX
  }
  for (const core::BoundarySegment& sgm : boundary) {
    connectivity.insert(connectivity.end(), {sgm.node0, sgm.node1});
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    types.push_back(3);  // VTK_LINE
  }
  for (const auto& t : triangles) {
    connectivity.insert(connectivity.end(), {t[0], t[1], t[2]});
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    types.push_back(5);  // VTK_TRIANGLE
  }
  xml << "</Points>\n<Cells>\n";
  arrays.add(xml, "Int64", "connectivity", 1, connectivity);
  arrays.add(xml, "Int64", "offsets", 1, offsets);
  arrays.add(xml, "UInt8", "types", 1, types);
  xml << "</Cells>\n<PointData Scalars=\"alpha\" Tensors=\"metric_tensor\">\n";
  std::vector<std::int32_t> ints(n);
  for (std::size_t i = 0; i < n; ++i) ints[i] = static_cast<std::int32_t>(c.kind[i]);
  arrays.add(xml, "Int32", "kind", 1, ints);
  std::vector<double> metric, tensor;
  metric.reserve(3 * n);
  tensor.reserve(9 * n);
  for (const core::Metric2& m : c.metric) {
    metric.insert(metric.end(), {m.a(), m.b(), m.c()});
    tensor.insert(tensor.end(), {m.a(), m.b(), 0.0, m.b(), m.c(), 0.0, 0.0, 0.0, 0.0});
  }
  arrays.add(xml, "Float64", "metric", 3, metric);
  // The same metric as the 3 x 3 tensor VTK's tensor filters take (the third row and
  // column zero: the metric of the parametric plane).
  arrays.add(xml, "Float64", "metric_tensor", 9, tensor);
  arrays.add(xml, "Float64", "alpha", 1, q.alpha);
  for (std::size_t i = 0; i < n; ++i) ints[i] = q.nc[i];
  arrays.add(xml, "Int32", "NC", 1, ints);
  if (!c.patch.empty()) {
    for (std::size_t i = 0; i < n; ++i) ints[i] = c.patch[i];
    arrays.add(xml, "Int32", "patch", 1, ints);
  }
  for (const auto& [name, values] : extra) arrays.add(xml, "Float64", name, 1, *values);
  xml << "</PointData>\n";
  if (cells > n) {
    // Which cells are which: the node's kind for vertex cells, 3 for boundary lines, 4 for triangles.
    std::vector<std::int32_t> cell_kind(cells, 4);
    for (std::size_t i = 0; i < n; ++i) cell_kind[i] = static_cast<std::int32_t>(c.kind[i]);
    for (std::size_t i = n; i < n + lines; ++i) cell_kind[i] = 3;
    xml << "<CellData>\n";
    arrays.add(xml, "Int32", "cell_kind", 1, cell_kind);
    xml << "</CellData>\n";
  }
  xml << "</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_";
  std::string out = xml.str();
  out += arrays.data();
  out += "\n</AppendedData>\n</VTKFile>\n";
  return out;
}

std::string pvd_series(const std::vector<std::pair<double, std::string>>& files) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n<Collection>\n";
  for (const auto& [time, file] : files)
    out << "<DataSet timestep=\"" << format_double(time) << "\" part=\"0\" file=\"" << file << "\"/>\n";
  out << "</Collection>\n</VTKFile>\n";
  return out.str();
}

namespace {
// alpha in [0, 1] to a colour from red (poor) through yellow to green (ideal).
std::string alpha_colour(double a) {
  a = std::clamp((a - 0.4) / 0.6, 0.0, 1.0);
  const int r = static_cast<int>(std::lround(a < 0.5 ? 215 : 215 - (a - 0.5) * 2 * 189));
  const int g = static_cast<int>(std::lround(a < 0.5 ? 48 + a * 2 * 150 : 198 - (a - 0.5) * 2 * 46));
  const int b = static_cast<int>(std::lround(a < 0.5 ? 39 + a * 2 * 30 : 69 + (a - 0.5) * 2 * 15));
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", r, g, b);
  return buf;
}
}  // namespace

namespace {

// A colour bar: `stops` colours from low to high, labelled with `low` and `high` at its ends
// and `label` beside it, at (x, y), 200 px wide.
void colour_bar(std::ostringstream& out, double x, double y, const std::vector<std::string>& stops, const std::string& low,
                const std::string& high, const std::string& label) {
  const double w = 200.0, h = 10.0;
  out << "<defs><linearGradient id=\"bar\">";
  for (std::size_t k = 0; k < stops.size(); ++k)
    out << "<stop offset=\"" << static_cast<double>(k) / static_cast<double>(stops.size() - 1) << "\" stop-color=\"" << stops[k] << "\"/>";
  out << "</linearGradient></defs>\n<rect x=\"" << x << "\" y=\"" << y << "\" width=\"" << w << "\" height=\"" << h
      << "\" fill=\"url(#bar)\" stroke=\"#444\" stroke-width=\"0.5\"/>\n"
      << "<g font-family=\"sans-serif\" font-size=\"11\">"
      << "<text x=\"" << x << "\" y=\"" << y + h + 12 << "\">" << low << "</text>"
      << "<text x=\"" << x + w << "\" y=\"" << y + h + 12 << "\" text-anchor=\"end\">" << high << "</text>"
      << "<text x=\"" << x + w + 8 << "\" y=\"" << y + h - 1 << "\">" << label << "</text></g>\n";
}

// The drawing of a cloud shared by cloud.svg and error.svg: a flat cloud in its plane, a
// surface cloud in an orthographic view from (azimuth 35 degrees, elevation 25 degrees),
// nodes painted far to near; the boundary segments as lines; each node a dot of `colour(i)`
// whose radius follows the node's own spacing (a flat cloud: 0.28 det(M)^(-1/4), so that a
// graded cloud's fine region stays readable; a surface cloud: the mean spacing), and a
// colour bar below the title. A cloud of more than kDrawAll nodes is thinned to one node per
// square cell of the picture, the cells sized so that there are about kDrawAll of them (a
// 900 x 900 picture: 2 x 2 pixels): in each cell the node of the largest `priority(i)` (ties:
// the first), on a surface the one nearest the eye, drawn large enough to cover its cell; the
// title says how many were drawn.
constexpr std::size_t kDrawAll = 200'000;
template <class Colour, class Priority, class Bar>
std::string draw_cloud(const core::PointCloud& c, const std::vector<core::BoundarySegment>& boundary, std::string title, Colour&& colour,
                       Priority&& priority, Bar&& bar) {
  bool flat = true;
  for (const auto& p : c.xyz) flat = flat && p.z() == 0.0;
  const double az = 35.0 * 3.14159265358979323846 / 180.0, el = 25.0 * 3.14159265358979323846 / 180.0;
  const core::Vec3 eye(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const core::Vec3 right = core::Vec3::UnitZ().cross(eye).normalized();
  const core::Vec3 up = eye.cross(right);
  const core::Vec3 toward = eye;
  std::vector<core::Vec2> view(c.size());
  for (std::size_t i = 0; i < c.size(); ++i)
    view[i] = flat ? core::Vec2(c.xyz[i].x(), c.xyz[i].y()) : core::Vec2(c.xyz[i].dot(right), c.xyz[i].dot(up));
  std::vector<std::size_t> order(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) order[i] = i;
  if (!flat)
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return c.xyz[a].dot(toward) < c.xyz[b].dot(toward); });
  core::Box2 box;
  for (const auto& p : view) box.extend(p);
  const double width = 900.0, margin = 20.0, top = 48.0;
  const double extent = std::max(box.size().x(), box.size().y() * 1e-9);
  const double scale = (width - 2 * margin) / std::max(extent, 1e-300);
  const double height = std::max(100.0, box.size().y() * scale + margin + top);
  auto X = [&](double x) { return margin + (x - box.lo.x()) * scale; };
  auto Y = [&](double y) { return height - margin - (y - box.lo.y()) * scale; };
  double least_radius = 0.0;
  if (c.size() > kDrawAll) {
    // The winner of each cell, then the winners in the painting order.
    const double cell = std::max(1.0, std::sqrt(width * height / static_cast<double>(kDrawAll)));
    const auto columns = static_cast<std::size_t>(std::ceil(width / cell));
    std::vector<std::pair<std::size_t, std::size_t>> cell_node;  // (cell, node)
    cell_node.reserve(c.size());
    for (std::size_t i : order) {
      const double px = std::clamp(X(view[i].x()), 0.0, width - 1.0) / cell, py = std::clamp(Y(view[i].y()), 0.0, height - 1.0) / cell;
      cell_node.emplace_back(static_cast<std::size_t>(py) * columns + static_cast<std::size_t>(px), i);
    }
    least_radius = std::sqrt(0.5) * cell;  // the dot covers its cell
    auto better = [&](std::size_t a, std::size_t b) {
      const double pa = flat ? priority(a) : c.xyz[a].dot(toward), pb = flat ? priority(b) : c.xyz[b].dot(toward);
      return pa > pb || (pa == pb && a < b);
    };
    std::sort(cell_node.begin(), cell_node.end(),
              [&](const auto& u, const auto& v) { return u.first < v.first || (u.first == v.first && better(u.second, v.second)); });
    std::vector<char> drawn(c.size(), 0);
    for (std::size_t k = 0; k < cell_node.size(); ++k)
      if (k == 0 || cell_node[k].first != cell_node[k - 1].first) drawn[cell_node[k].second] = 1;
    std::vector<std::size_t> kept;
    for (std::size_t i : order)
      if (drawn[i]) kept.push_back(i);
    title += " (" + std::to_string(kept.size()) + " of " + std::to_string(c.size()) + " nodes drawn, one per " +
             std::to_string(static_cast<int>(std::lround(cell))) + " x " + std::to_string(static_cast<int>(std::lround(cell))) + " pixels)";
    order.swap(kept);
  }
  const double area = box.size().x() * box.size().y() * scale * scale;
  const double mean_radius = std::clamp(0.28 * std::sqrt(area / static_cast<double>(std::max<std::size_t>(1, c.size()))), 0.25, 4.0);
  auto radius = [&](std::size_t i) {
    if (!flat || i >= c.metric.size()) return std::max(least_radius, mean_radius);
    const double h = std::pow(c.metric[i].det(), -0.25) * scale;
    return std::max(least_radius, std::isfinite(h) ? std::clamp(0.28 * h, 0.15, 4.0) : mean_radius);
  };
  std::ostringstream out;
  out.precision(6);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height << "\" viewBox=\"0 0 " << width << ' '
      << height << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << margin << "\" y=\"16\" font-family=\"sans-serif\" font-size=\"13\">" << title << "</text>\n";
  bar(out, margin, 24.0);
  out << "<g stroke=\"#222\" stroke-width=\"1\" fill=\"none\">\n";
  for (const auto& s : boundary) {
    const auto& a = view[s.node0];
    const auto& b = view[s.node1];
    out << "<line x1=\"" << X(a.x()) << "\" y1=\"" << Y(a.y()) << "\" x2=\"" << X(b.x()) << "\" y2=\"" << Y(b.y()) << "\"/>\n";
  }
  out << "</g>\n<g stroke=\"none\">\n";
  for (std::size_t i : order)
    out << "<circle cx=\"" << X(view[i].x()) << "\" cy=\"" << Y(view[i].y()) << "\" r=\"" << radius(i) << "\" fill=\"" << colour(i)
        << "\"/>\n";
  out << "</g>\n</svg>\n";
  return out.str();
}

std::string hex_colour(double r, double g, double b) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", static_cast<int>(std::lround(std::clamp(r, 0.0, 255.0))),
                static_cast<int>(std::lround(std::clamp(g, 0.0, 255.0))), static_cast<int>(std::lround(std::clamp(b, 0.0, 255.0))));
  return buf;
}

// t in [0, 1] along five stops from dark blue (small) through teal and yellow-green to yellow
// (large), a perceptually ordered map in the manner of viridis.
constexpr double kErrorStops[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
std::string error_colour(double t) {
  t = std::clamp(t, 0.0, 1.0) * 4.0;
  const int k = std::min(3, static_cast<int>(t));
  const double f = t - k;
  const auto& a = kErrorStops[k];
  const auto& b = kErrorStops[k + 1];
  return hex_colour(a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2]));
}

std::string decade(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0e", v);
  return buf;
}

}  // namespace

std::string cloud_svg(const core::PointCloud& c, const generator::NodeQuality& q, const std::vector<core::BoundarySegment>& boundary,
                      const std::string& title) {
  return draw_cloud(
      c, boundary, title,
      [&](std::size_t i) { return c.kind[i] == core::NodeKind::Interior ? alpha_colour(q.alpha[i]) : std::string("#1f3b99"); },
      // A pixel shows its worst node; boundary nodes before all.
      [&](std::size_t i) { return c.kind[i] == core::NodeKind::Interior && i < q.alpha.size() ? 1.0 - q.alpha[i] : 2.0; },
      [](std::ostringstream& out, double x, double y) {
        colour_bar(out, x, y, {alpha_colour(0.4), alpha_colour(0.7), alpha_colour(1.0)}, "0.4", "1",
                   "alpha_1.1 of interior nodes (boundary nodes dark blue)");
      });
}

std::string error_svg(const core::PointCloud& c, const std::vector<core::BoundarySegment>& boundary, const std::string& title,
                      const std::vector<double>& values, const std::string& label) {
  // log10 |v| from the decade of the smallest non-zero |v| (at most three decades below the
  // largest) to the decade above the largest.
  double largest = 0.0;
  for (double v : values)
    if (std::isfinite(v)) largest = std::max(largest, std::abs(v));
  double smallest = largest;
  for (double v : values)
    if (std::isfinite(v) && v != 0.0) smallest = std::min(smallest, std::abs(v));
  const double hi = largest > 0.0 ? std::pow(10.0, std::ceil(std::log10(largest))) : 1.0;
  const double lo = std::max(hi * 1e-3, smallest > 0.0 ? std::pow(10.0, std::floor(std::log10(smallest))) : hi * 1e-3);
  auto t_of = [&](double v) { return std::isfinite(v) && v != 0.0 ? std::log10(std::abs(v) / lo) / std::log10(hi / lo) : 0.0; };
  std::vector<std::string> stops;
  for (int k = 0; k <= 4; ++k) stops.push_back(error_colour(k / 4.0));
  return draw_cloud(
      c, boundary, title, [&](std::size_t i) { return i < values.size() ? error_colour(t_of(values[i])) : std::string("#999999"); },
      // A pixel shows its largest value.
      [&](std::size_t i) { return i < values.size() && std::isfinite(values[i]) ? std::abs(values[i]) : -1.0; },
      [&](std::ostringstream& out, double x, double y) { colour_bar(out, x, y, stops, decade(lo), decade(hi), label + " (log scale)"); });
}

namespace {
nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json quality_json(const generator::QualityStats& s) {
  nlohmann::json j;
  j["r"] = s.r;
  j["interior_nodes"] = s.interior;
  j["alpha"] = s.alpha_r;
  j["nc_mean"] = s.nc_mean;
  j["fraction_nc_2_6"] = s.fraction_nc_2_6;
  j["fraction_alpha_ge_0.6"] = s.fraction_alpha_06;
  j["nc_histogram"] = s.nc_histogram;
  j["alpha_histogram_bins_0.1"] = s.alpha_histogram;
  // Separation in metric units (docs/generator.md): null when not measured.
  j["closest_pair"] = number_or_null(s.closest_pair);
  j["nearest_mean"] = number_or_null(s.nearest_mean);
  j["nearest_p01"] = number_or_null(s.nearest_p01);
  return j;
}
}  // namespace

void add_cloud_files(OutputSet& out, const core::PointCloud& cloud, const generator::NodeQuality& quality,
                     const std::vector<core::BoundarySegment>& boundary, const std::string& title, const NodeColumns& extra,
                     const std::string& vtu_name, const std::vector<std::array<int, 3>>* triangles) {
  out.add("cloud.csv", cloud_csv(cloud, quality, extra));
  out.add(vtu_name, cloud_vtu(cloud, quality, extra, boundary, triangles ? *triangles : triangulate_cloud(cloud, boundary)));
  out.add("cloud.svg", cloud_svg(cloud, quality, boundary, title));
  // error.svg: the nodal error where it is known (column err), else the estimate (est).
  for (const char* name : {"err", "est"}) {
    const auto column = std::find_if(extra.begin(), extra.end(), [&](const auto& e) { return e.first == name; });
    if (column == extra.end()) continue;
    const std::string what = std::string(name) == "err" ? "|uh - u|" : "|estimated error|";
    out.add("error.svg", error_svg(cloud, boundary, title + ": " + what, *column->second, what));
    break;
  }
}

nlohmann::json generator_summary_json(const generator::GeneratedCloud& r, const std::string& case_name,
                                      const std::vector<generator::PatchReport>& patch_reports,
                                      const std::vector<std::array<int, 3>>* triangles) {
  const generator::GeneratorSummary& s = r.summary;
  const generator::GeneratorPass& last = s.final_pass();
  nlohmann::json j;
  j["case"] = case_name;
  j["points"] = r.cloud.size();
  j["counts"] = {{"control", last.control}, {"boundary", last.boundary}, {"interior", last.interior}};
  j["quality"] = quality_json(last.quality);
  {
    // The covering radius and the mesh ratio (covering radius over the closest pair), in
    // metric units, on the cloud's triangulation; null on a surface model.
    const double covering = covering_radius(r.cloud, r.boundary, triangles ? *triangles : triangulate_cloud(r.cloud, r.boundary));
    const double closest = last.quality.closest_pair;
    j["quality"]["covering_radius"] = number_or_null(covering);
    j["quality"]["mesh_ratio"] = number_or_null(closest > 0.0 ? covering / closest : std::numeric_limits<double>::quiet_NaN());
  }
  j["ideal_count"] = s.ideal_count;
  j["interior_to_ideal_ratio"] = s.ideal_count > 0 ? static_cast<double>(last.interior) / s.ideal_count : 0.0;
  j["seconds"] = s.seconds;
  nlohmann::json passes = nlohmann::json::array();
  for (std::size_t k = 0; k < s.passes.size(); ++k) {
    const auto& p = s.passes[k];
    nlohmann::json pj;
    pj["pass"] = k + 1;
    pj["counts"] = {{"control", p.control}, {"boundary", p.boundary}, {"interior", p.interior}};
    pj["offset_created"] = p.offset_created;
    pj["deleted"] = p.deleted;
    pj["inserted"] = p.inserted;
    pj["separated"] = p.separated;
    pj["gap_filled"] = p.gap_filled;
    pj["insertion_passes"] = p.insertion_passes;
    pj["smoothing_moves"] = p.smoothing_moves;
    pj["quality"] = quality_json(p.quality);
    nlohmann::json times = nlohmann::json::object();
    for (const auto& [name, sec] : p.times.phases) times[name] = sec;
    pj["seconds"] = times;
    passes.push_back(pj);
  }
  j["passes"] = passes;
  if (!patch_reports.empty()) {
    nlohmann::json patches = nlohmann::json::array();
    for (const auto& p : patch_reports) {
      nlohmann::json pj;
      pj["id"] = p.id;
      pj["nodes"] = p.nodes;
      pj["interior"] = p.interior;
      pj["quality"] = quality_json(p.quality);
      pj["seconds"] = p.seconds;
      patches.push_back(pj);
    }
    j["patches"] = patches;
  }
  return j;
}

nlohmann::json solve_summary_json(const solver::SolveSummary& s, const solver::ErrorNorms* errors) {
  nlohmann::json j;
  j["nodes"] = s.nodes;
  j["threads"] = s.threads;
  j["ranks"] = s.ranks;
  j["huge_pages"] = s.huge_pages;
  j["stencils"] = {{"min", s.stencil_min},
                   {"max", s.stencil_max},
                   {"mean", s.stencil_mean},
                   {"enlarged", s.stencils_enlarged},
                   {"failed", s.stencils_failed},
                   {"max_condition", s.max_condition},
                   {"reweighted", s.stencils_reweighted},
                   {"nonpositive", s.stencils_nonpositive}};
  j["stabilization"] = {{"nodes", s.stabilized_nodes}, {"max_peclet", s.max_peclet}};
  j["source"] = s.source == solver::SourceRule::Mean ? "mean" : "point";
  j["source_means"] = s.source_means;
  if (s.mean_fixed) j["mean_fixed"] = s.mean_value;
  // Least-squares collocation only (the square scheme's files are unchanged).
  if (s.collocation_rows > 0) j["collocation"] = {{"scheme", "least_squares"}, {"rows", s.collocation_rows}};
  if (s.enriched_rows > 0) j["corner_singularities"] = {{"corners", s.singular_corners}, {"rows", s.enriched_rows}};
  j["linear_solver"] = {{"name", s.linear_solver}, {"nonzeros", s.nonzeros},   {"iterations", s.iterations},
                        {"residual", s.residual},  {"converged", s.converged}, {"message", s.message}};
  nlohmann::json times = nlohmann::json::object();
  for (const auto& [name, sec] : s.times.phases) times[name] = sec;
  j["seconds"] = times;
  if (errors) {
    j["errors"] = {{"max_abs", errors->max_abs}, {"rms_abs", errors->rms_abs}, {"max_rel", errors->max_rel}, {"rms_rel", errors->rms_rel}};
  }
  return j;
}

}  // namespace mfp::io
