// Medit .mesh/.sol (the metric format of MMG, BAMG, FreeFEM): read, written, round-tripped,
// interpolated on the triangles; malformed files name their line.
#include "mfp/core/medit.hpp"

#include "mfp/core/error.hpp"
#include "mfp/core/metric_field.hpp"

#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace mfp::core {
namespace {

using mfp::test::temp_dir;
using mfp::test::write_file;

// The unit square as two triangles, the metric isotropic with h = 0.1 at x = 0 and 0.4 at x = 1.
const char* kSquareMesh =
    "MeshVersionFormatted 2\n# the unit square\nDimension 2\nVertices\n4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
    "Triangles\n2\n1 2 3 0\n1 3 4 0\nEdges\n4\n1 2 1\n2 3 1\n3 4 1\n4 1 1\nCorners\n1\n1\nEnd\n";
const char* kSquareSol =
    "MeshVersionFormatted 2\nDimension 2\nSolAtVertices\n4\n1 3\n100 0 100\n6.25 0 6.25\n6.25 0 6.25\n100 0 100\nEnd\n";

TEST(Medit, ReadsAMeshAndItsTensorsAndInterpolatesOnTheTriangles) {
  const auto dir = temp_dir("medit");
  const MeditMesh mesh = read_medit_mesh(write_file(dir / "sq.mesh", kSquareMesh), "metric.background");
  ASSERT_EQ(mesh.vertices.size(), 4u);
  ASSERT_EQ(mesh.triangles.size(), 2u);
  EXPECT_EQ(mesh.triangles[1], (std::array<int, 3>{0, 2, 3}));
  EXPECT_EQ(mesh.edges.size(), 4u);
  std::vector<Metric2> ms = read_medit_sol(write_file(dir / "sq.sol", kSquareSol), "metric.background", 4);
  ASSERT_EQ(ms.size(), 4u);
  EXPECT_EQ(ms[1].a(), 6.25);
  const TriangleMetricField field(mesh.vertices, mesh.triangles, ms);
  // At a vertex its own metric; between them the log-Euclidean mean: h = sqrt(0.1 * 0.4) = 0.2 at x = 1/2.
  EXPECT_NEAR(field.at({0, 0}).a(), 100.0, 1e-9);
  EXPECT_NEAR(field.at({0.5, 0.25}).a(), 25.0, 1e-9);
  EXPECT_NEAR(field.at({0.5, 0.75}).a(), 25.0, 1e-9);
  // Outside every triangle: the nearest vertex's.
  EXPECT_NEAR(field.at({1.5, 0.5}).a(), 6.25, 1e-12);
}

TEST(Medit, WritesWhatItReadsBitForBit) {
  const auto dir = temp_dir("medit-write");
  const std::vector<Vec2> v{{0, 0}, {1.0 / 3.0, 0}, {0, 0.1}};
  const std::vector<std::array<int, 3>> t{{0, 1, 2}};
  const std::vector<Metric2> m{Metric2(1e4, 1.0 / 7.0, 3e2), Metric2(4, 0, 4), Metric2(9, -1, 9)};
  const MeditMesh back = read_medit_mesh(write_file(dir / "a.mesh", medit_mesh_text(v, t, {{0, 1}})), "k");
  EXPECT_EQ(back.vertices, v);
  EXPECT_EQ(back.triangles, t);
  EXPECT_EQ(back.edges.size(), 1u);
  const std::vector<Metric2> mb = read_medit_sol(write_file(dir / "a.sol", medit_sol_text(m)), "k", 3);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(mb[i].b(), m[i].b());
}

TEST(Medit, MalformedFilesAreRefusedAtTheirLine) {
  const auto dir = temp_dir("medit-bad");
  auto refused = [&](const std::string& text, bool sol, int line, const std::string& fragment) {
    const std::string path = write_file(dir / (sol ? "b.sol" : "b.mesh"), text);
    try {
      if (sol) read_medit_sol(path, "metric.background", 4);
      else read_medit_mesh(path, "metric.background");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().file, path);
      EXPECT_EQ(e.where().line, line) << e.what();
      EXPECT_EQ(e.where().key, "metric.background");
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  refused("Dimension 2\n", false, 1, "starts with MeshVersionFormatted");
  refused("MeshVersionFormatted 2\nDimension 2\nVertices\n2\n0 0 0\n1 x 0\n", false, 6, "expected a number, got 'x'");
  refused("MeshVersionFormatted 2\nDimension 2\nVertices\n3\n0 0 0\n1 0 0\n0 1 0\nTriangles\n1\n1 2 4 0\nEnd\n", false, 10,
          "a vertex number must be an integer in [1, 3]");
  refused("MeshVersionFormatted 2\nDimension 2\nVertices\n3\n0 0 0\n1 0 0\n", false, 6, "the file ends early");
  refused("MeshVersionFormatted 2\nDimension 2\nTetrahedra\n0\n", false, 3, "unknown section 'Tetrahedra'");
  refused("MeshVersionFormatted 2\nDimension 3\nVertices\n1\n0 0 1 0\nEnd\n", false, 5, "z != 0");
  refused("MeshVersionFormatted 2\nDimension 2\nVertices\n1\n0 0 0\nEnd\n", false, 0, "no Triangles");
  refused("MeshVersionFormatted 2\nDimension 2\nSolAtVertices\n3\n1 3\n", true, 4, "3 solutions for a mesh of 4 vertices");
  refused("MeshVersionFormatted 2\nDimension 2\nSolAtVertices\n4\n1 3\n1 0 1\n1 2 1\n", true, 7, "positive definite");
  refused("MeshVersionFormatted 2\nDimension 2\nSolAtVertices\n4\n1 1\n0.1\n-0.1\n", true, 7, "must be > 0");
  refused("MeshVersionFormatted 2\nDimension 2\nSolAtVertices\n4\n1 2\n", true, 5, "not a metric");
}

}  // namespace
}  // namespace mfp::core
