// Metric fields: the metric tensor as a function of the parametric position. The
// generator asks a MetricField for M(uv); implementations are a uniform metric, a
// background point mesh (the paper's Eq. 6: the metric of the nearest background node in
// the Euclidean distance, found with a nanoflann kd-tree), and, in io/, analytic
// expressions of x and y.
#pragma once

#include "mfp/core/metric.hpp"
#include "mfp/core/types.hpp"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace mfp::core {

class MetricField {
 public:
  virtual ~MetricField() = default;
  virtual Metric2 at(const Vec2& uv) const = 0;
  // True when at() may be called from several threads at once. The generator's parallel
  // phases run on one thread for a field that says false (the default, so that a user's
  // own field need not be thread-safe); its output is the same either way.
  virtual bool thread_safe() const { return false; }
};

class UniformMetricField final : public MetricField {
 public:
  explicit UniformMetricField(const Metric2& m) : m_(m) {}
  Metric2 at(const Vec2&) const override { return m_; }
  bool thread_safe() const override { return true; }

 private:
  Metric2 m_;
};

// Nearest-node (Voronoi, piecewise constant) metric field over a background point mesh.
class BackgroundMesh final : public MetricField {
 public:
  BackgroundMesh(std::vector<Vec2> points, std::vector<Metric2> metrics);
  ~BackgroundMesh() override;
  BackgroundMesh(const BackgroundMesh&) = delete;
  BackgroundMesh& operator=(const BackgroundMesh&) = delete;

  Metric2 at(const Vec2& uv) const override;
  bool thread_safe() const override { return true; }
  // Index of the background node nearest to uv (deterministic for a given mesh).
  std::size_t nearest(const Vec2& uv) const;
  // The k nearest background nodes, nearest first.
  void nearest_k(const Vec2& uv, std::size_t k, std::vector<std::size_t>& index, std::vector<double>& dist2) const;

  const std::vector<Vec2>& points() const { return points_; }
  const std::vector<Metric2>& metrics() const { return metrics_; }

 private:
  struct Tree;
  std::vector<Vec2> points_;
  std::vector<Metric2> metrics_;
  std::unique_ptr<Tree> tree_;
};

// A continuous alternative to the nearest-node field (the paper mentions interpolation as
// the smoother choice): the log-Euclidean weighted mean of the metrics of the k nearest
// background nodes, exp(sum_j w_j log M_j / sum_j w_j), w_j = 1 / (d_j^2 + (0.25 d_1)^2 + tiny),
// d_1 the distance to the nearest. The adaptive loop uses it so that the metric of the
// next level varies smoothly between the background nodes.
class SmoothBackgroundMesh final : public MetricField {
 public:
  SmoothBackgroundMesh(std::vector<Vec2> points, std::vector<Metric2> metrics, std::size_t k = 6);
  Metric2 at(const Vec2& uv) const override;
  bool thread_safe() const override { return true; }

 private:
  BackgroundMesh mesh_;
  std::vector<Eigen::Matrix2d> logs_;
  std::size_t k_;
};

// A metric given at the vertices of a triangulation (a Medit .mesh with its .sol, the
// format of MMG, BAMG and FreeFEM): inside a triangle, the log-Euclidean interpolation of
// its vertices' metrics with the barycentric weights, exp(sum_k l_k log M_k); outside every
// triangle, the metric of the nearest vertex.
class TriangleMetricField final : public MetricField {
 public:
  TriangleMetricField(std::vector<Vec2> vertices, std::vector<std::array<int, 3>> triangles, std::vector<Metric2> metrics);
  ~TriangleMetricField() override;
  TriangleMetricField(const TriangleMetricField&) = delete;
  TriangleMetricField& operator=(const TriangleMetricField&) = delete;
  Metric2 at(const Vec2& uv) const override;
  bool thread_safe() const override { return true; }

 private:
  std::vector<Vec2> vertices_;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<Eigen::Matrix2d> logs_;
  BackgroundMesh nearest_;
  // A uniform grid over the triangles' bounds: each cell lists the triangles whose box meets it.
  Box2 bounds_;
  double cell_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<int> cell_start_, items_;
};

// 3D metric fields, for surfaces (docs/algorithm.md, section 1: the surface metric is
// M = J^T M3D J). A 3D metric is a symmetric positive definite 3x3 matrix of x, y, z.
using Matrix3 = Eigen::Matrix3d;

class MetricField3 {
 public:
  virtual ~MetricField3() = default;
  virtual Matrix3 at(const Vec3& x) const = 0;
  // As MetricField::thread_safe().
  virtual bool thread_safe() const { return false; }
};

class UniformMetricField3 final : public MetricField3 {
 public:
  explicit UniformMetricField3(const Matrix3& m) : m_(m) {}
  Matrix3 at(const Vec3&) const override { return m_; }
  bool thread_safe() const override { return true; }

 private:
  Matrix3 m_;
};

// Nearest-node field over a 3D background point mesh (Euclidean distance in space).
class BackgroundMesh3 final : public MetricField3 {
 public:
  BackgroundMesh3(std::vector<Vec3> points, std::vector<Matrix3> metrics);
  ~BackgroundMesh3() override;
  BackgroundMesh3(const BackgroundMesh3&) = delete;
  BackgroundMesh3& operator=(const BackgroundMesh3&) = delete;
  Matrix3 at(const Vec3& x) const override;
  bool thread_safe() const override { return true; }
  std::size_t nearest(const Vec3& x) const;
  // The k nearest nodes (fewer when the mesh has fewer), nearest first, with squared distances.
  void nearest_k(const Vec3& x, std::size_t k, std::vector<std::size_t>& index, std::vector<double>& dist2) const;
  const std::vector<Matrix3>& metrics() const { return metrics_; }

 private:
  struct Tree;
  std::vector<Vec3> points_;
  std::vector<Matrix3> metrics_;
  std::unique_ptr<Tree> tree_;
};

// The 3D analogue of SmoothBackgroundMesh: the log-Euclidean mean of the k nearest nodes'
// tensors, weighted by 1 / (d^2 + d_1^2 / 16) (d_1 the nearest node's distance).
class SmoothBackgroundMesh3 final : public MetricField3 {
 public:
  SmoothBackgroundMesh3(std::vector<Vec3> points, std::vector<Matrix3> metrics, std::size_t k = 6);
  Matrix3 at(const Vec3& x) const override;
  bool thread_safe() const override { return true; }

 private:
  BackgroundMesh3 mesh_;
  std::vector<Matrix3> logs_;
  std::size_t k_;
};

// Empty when m is finite, symmetric and positive definite; otherwise why not.
std::string why_not_spd3(const Matrix3& m);

// log and exp of SPD / symmetric 2x2 matrices.
Eigen::Matrix2d log_spd(const Metric2& m);
Metric2 exp_symmetric(const Eigen::Matrix2d& s);

}  // namespace mfp::core
