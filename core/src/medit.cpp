#include "mfp/core/medit.hpp"

#include "mfp/core/error.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace mfp::core {

namespace {

// The file's whitespace-separated words with their line numbers ('#' starts a comment).
class Words {
 public:
  Words(const std::string& path, const std::string& key) : path_(path), key_(key) {
    std::ifstream in(path);
    if (!in) throw InputError({path, 0, 0, key}, "cannot open " + path);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
      const auto hash = line.find('#');
      if (hash != std::string::npos) line.resize(hash);
      std::istringstream words(line);
      for (std::string w; words >> w;) words_.push_back({w, number});
    }
  }
  bool done() const { return next_ >= words_.size(); }
  std::string word() {
    if (done()) fail("the file ends early");
    return words_[next_++].text;
  }
  double number() {
    const std::string w = word();
    double v = 0.0;
    const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec != std::errc() || end != w.data() + w.size() || !std::isfinite(v)) fail("expected a number, got '" + printable(w) + "'");
    return v;
  }
  long long integer(long long lo, long long hi, const std::string& what) {
    const double v = number();
    if (v != std::floor(v) || v < static_cast<double>(lo) || v > static_cast<double>(hi))
      fail(what + " must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return static_cast<long long>(v);
  }
  // Refuses at the line of the last word read.
  [[noreturn]] void fail(const std::string& why) const {
    const int line = words_.empty() ? 0 : words_[next_ == 0 ? 0 : std::min(next_, words_.size()) - 1].line;
    throw InputError({path_, line, 0, key_}, why);
  }

 private:
  struct Word {
    std::string text;
    int line;
  };
  std::string path_, key_;
  std::vector<Word> words_;
  std::size_t next_ = 0;
};

void read_header(Words& w) {
  if (w.word() != "MeshVersionFormatted") w.fail("a Medit file starts with MeshVersionFormatted");
  w.integer(1, 3, "MeshVersionFormatted");
}

constexpr long long kMaxCount = 100'000'000;

std::string number_text(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

MeditMesh read_medit_mesh(const std::string& path, const std::string& key) {
  Words w(path, key);
  read_header(w);
  MeditMesh mesh;
  int dimension = 0;
  // Sections skipped in a 2D mesh: their number of integers per record.
  const std::map<std::string, int> skipped{
      {"Corners", 1}, {"RequiredVertices", 1}, {"Ridges", 1}, {"RequiredEdges", 1}, {"Quadrilaterals", 5}};
  while (!w.done()) {
    const std::string section = w.word();
    if (section == "End") break;
    if (section == "Dimension") {
      dimension = static_cast<int>(w.integer(2, 3, "Dimension"));
    } else if (section == "Vertices") {
      if (dimension == 0) w.fail("Vertices before Dimension");
      const long long n = w.integer(1, kMaxCount, "the number of vertices");
      mesh.vertices.reserve(static_cast<std::size_t>(n));
      for (long long i = 0; i < n; ++i) {
        const double x = w.number(), y = w.number();
        if (dimension == 3 && w.number() != 0.0) w.fail("a 3D vertex with z != 0: mfp reads flat (2D) metrics");
        w.number();  // reference
        mesh.vertices.emplace_back(x, y);
      }
    } else if (section == "Triangles" || section == "Edges") {
      const bool triangles = section == "Triangles";
      const long long n = w.integer(0, kMaxCount, "the number of " + section);
      const long long nv = static_cast<long long>(mesh.vertices.size());
      if (nv == 0) w.fail(section + " before Vertices");
      for (long long i = 0; i < n; ++i) {
        std::array<int, 3> t{};
        for (int k = 0; k < (triangles ? 3 : 2); ++k)
          t[static_cast<std::size_t>(k)] = static_cast<int>(w.integer(1, nv, "a vertex number") - 1);
        w.number();  // reference
        if (triangles) mesh.triangles.push_back(t);
        else mesh.edges.push_back({t[0], t[1]});
      }
    } else if (const auto it = skipped.find(section); it != skipped.end()) {
      const long long n = w.integer(0, kMaxCount, "the number of " + section);
      for (long long i = 0; i < n * it->second; ++i) w.number();
    } else {
      w.fail("unknown section '" + printable(section) + "' (mfp reads Dimension, Vertices, Triangles, Edges, End)");
    }
  }
  if (mesh.vertices.empty()) throw InputError({path, 0, 0, key}, "the mesh has no Vertices");
  if (mesh.triangles.empty()) throw InputError({path, 0, 0, key}, "the mesh has no Triangles");
  return mesh;
}

std::vector<Metric2> read_medit_sol(const std::string& path, const std::string& key, std::size_t vertices) {
  Words w(path, key);
  read_header(w);
  std::vector<Metric2> out;
  while (!w.done()) {
    const std::string section = w.word();
    if (section == "End") break;
    if (section == "Dimension") {
      w.integer(2, 2, "Dimension");
    } else if (section == "SolAtVertices") {
      const long long n = w.integer(0, kMaxCount, "the number of solutions");
      if (static_cast<std::size_t>(n) != vertices)
        w.fail(std::to_string(n) + " solutions for a mesh of " + std::to_string(vertices) + " vertices");
      if (w.integer(1, 1, "the number of fields") != 1) w.fail("one field per vertex (a metric)");
      const long long type = w.integer(1, 3, "the field type");
      if (type == 2) w.fail("a vector field is not a metric (type 1: a size, type 3: a symmetric tensor)");
      for (long long i = 0; i < n; ++i) {
        if (type == 1) {
          const double h = w.number();
          if (!(h > 0.0)) w.fail("size h = " + number_text(h) + " at vertex " + std::to_string(i + 1) + " must be > 0");
          out.push_back(Metric2::isotropic(h));
        } else {
          const double a = w.number(), b = w.number(), c = w.number();
          const std::string why = Metric2::why_not_spd(a, b, c);
          if (!why.empty()) w.fail(why + " at vertex " + std::to_string(i + 1));
          out.emplace_back(a, b, c);
        }
      }
    } else {
      w.fail("unknown section '" + printable(section) + "' (mfp reads Dimension, SolAtVertices, End)");
    }
  }
  if (out.empty()) throw InputError({path, 0, 0, key}, "the solution file has no SolAtVertices");
  return out;
}

std::string medit_mesh_text(const std::vector<Vec2>& vertices, const std::vector<std::array<int, 3>>& triangles,
                            const std::vector<std::array<int, 2>>& edges) {
  std::string out = "MeshVersionFormatted 2\nDimension 2\nVertices\n" + std::to_string(vertices.size()) + "\n";
  for (const Vec2& v : vertices) out += number_text(v.x()) + " " + number_text(v.y()) + " 0\n";
  out += "Triangles\n" + std::to_string(triangles.size()) + "\n";
  for (const auto& t : triangles)
    out += std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) + " 0\n";
  if (!edges.empty()) {
    out += "Edges\n" + std::to_string(edges.size()) + "\n";
    for (const auto& e : edges) out += std::to_string(e[0] + 1) + " " + std::to_string(e[1] + 1) + " 1\n";
  }
  return out + "End\n";
}

std::string medit_sol_text(const std::vector<Metric2>& metrics) {
  std::string out = "MeshVersionFormatted 2\nDimension 2\nSolAtVertices\n" + std::to_string(metrics.size()) + "\n1 3\n";
  for (const Metric2& m : metrics) out += number_text(m.a()) + " " + number_text(m.b()) + " " + number_text(m.c()) + "\n";
  return out + "End\n";
}

}  // namespace mfp::core
