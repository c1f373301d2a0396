#include "mfp/core/metric_field.hpp"

#include "mfp/core/error.hpp"

#include <nanoflann.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mfp::core {

namespace {
template <class Point>
struct PointsAdaptor {
  const std::vector<Point>* points;
  std::size_t kdtree_get_point_count() const { return points->size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return (*points)[i][static_cast<int>(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
template <class Point, int Dim>
using KdTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointsAdaptor<Point>>, PointsAdaptor<Point>, Dim, std::size_t>;
}  // namespace

struct BackgroundMesh::Tree {
  PointsAdaptor<Vec2> adaptor;
  KdTree<Vec2, 2> index;
  explicit Tree(const std::vector<Vec2>* pts) : adaptor{pts}, index(2, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
    index.buildIndex();
  }
};

BackgroundMesh::BackgroundMesh(std::vector<Vec2> points, std::vector<Metric2> metrics)
    : points_(std::move(points)), metrics_(std::move(metrics)) {
  MFP_CHECK(!points_.empty(), "a background mesh needs at least one node");
  MFP_CHECK(points_.size() == metrics_.size(), "one metric per background node");
  tree_ = std::make_unique<Tree>(&points_);
}

BackgroundMesh::~BackgroundMesh() = default;

std::size_t BackgroundMesh::nearest(const Vec2& uv) const {
  std::size_t index = 0;
  double dist2 = 0.0;
  const double query[2] = {uv.x(), uv.y()};
  tree_->index.knnSearch(query, 1, &index, &dist2);
  return index;
}

Metric2 BackgroundMesh::at(const Vec2& uv) const { return metrics_[nearest(uv)]; }

void BackgroundMesh::nearest_k(const Vec2& uv, std::size_t k, std::vector<std::size_t>& index, std::vector<double>& dist2) const {
  k = std::min(k, points_.size());
  index.resize(k);
  dist2.resize(k);
  const double query[2] = {uv.x(), uv.y()};
  const std::size_t found = tree_->index.knnSearch(query, k, index.data(), dist2.data());
  index.resize(found);
  dist2.resize(found);
}

struct BackgroundMesh3::Tree {
  PointsAdaptor<Vec3> adaptor;
  KdTree<Vec3, 3> index;
  explicit Tree(const std::vector<Vec3>* pts) : adaptor{pts}, index(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
    index.buildIndex();
  }
};

BackgroundMesh3::BackgroundMesh3(std::vector<Vec3> points, std::vector<Matrix3> metrics)
    : points_(std::move(points)), metrics_(std::move(metrics)) {
  MFP_CHECK(!points_.empty(), "a background mesh needs at least one node");
  MFP_CHECK(points_.size() == metrics_.size(), "one metric per background node");
  tree_ = std::make_unique<Tree>(&points_);
}

BackgroundMesh3::~BackgroundMesh3() = default;

std::size_t BackgroundMesh3::nearest(const Vec3& x) const {
  std::size_t index = 0;
  double dist2 = 0.0;
  const double query[3] = {x.x(), x.y(), x.z()};
  tree_->index.knnSearch(query, 1, &index, &dist2);
  return index;
}

Matrix3 BackgroundMesh3::at(const Vec3& x) const { return metrics_[nearest(x)]; }

void BackgroundMesh3::nearest_k(const Vec3& x, std::size_t k, std::vector<std::size_t>& index, std::vector<double>& dist2) const {
  k = std::min(k, points_.size());
  index.resize(k);
  dist2.resize(k);
  const double query[3] = {x.x(), x.y(), x.z()};
  const std::size_t found = tree_->index.knnSearch(query, k, index.data(), dist2.data());
  index.resize(found);
  dist2.resize(found);
}

SmoothBackgroundMesh3::SmoothBackgroundMesh3(std::vector<Vec3> points, std::vector<Matrix3> metrics, std::size_t k)
    : mesh_(std::move(points), std::move(metrics)), k_(k) {
  logs_.reserve(mesh_.metrics().size());
  for (const Matrix3& m : mesh_.metrics()) {
    const Eigen::SelfAdjointEigenSolver<Matrix3> es(0.5 * (m + m.transpose()));
    logs_.push_back(es.eigenvectors() * es.eigenvalues().array().max(1e-300).log().matrix().asDiagonal() * es.eigenvectors().transpose());
  }
}

Matrix3 SmoothBackgroundMesh3::at(const Vec3& x) const {
  thread_local std::vector<std::size_t> index;
  thread_local std::vector<double> dist2;
  mesh_.nearest_k(x, k_, index, dist2);
  const double d1 = dist2.empty() ? 0.0 : dist2[0];
  Matrix3 sum = Matrix3::Zero();
  double wsum = 0.0;
  for (std::size_t j = 0; j < index.size(); ++j) {
    const double w = 1.0 / (dist2[j] + 0.0625 * d1 + 1e-300);
    sum += w * logs_[index[j]];
    wsum += w;
  }
  const Eigen::SelfAdjointEigenSolver<Matrix3> es(sum / wsum);
  return es.eigenvectors() * es.eigenvalues().array().exp().matrix().asDiagonal() * es.eigenvectors().transpose();
}

std::string why_not_spd3(const Matrix3& m) {
  if (!m.allFinite()) return "the 3D metric has a non-finite component";
  if ((m - m.transpose()).cwiseAbs().maxCoeff() > 1e-12 * m.cwiseAbs().maxCoeff()) return "the 3D metric is not symmetric";
  const Eigen::SelfAdjointEigenSolver<Matrix3> es(m, Eigen::EigenvaluesOnly);
  if (!(es.eigenvalues()(0) > 0.0)) {
    std::ostringstream out;
    out << "the 3D metric is not positive definite (smallest eigenvalue " << es.eigenvalues()(0) << ")";
    return out.str();
  }
  return {};
}

Eigen::Matrix2d log_spd(const Metric2& m) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(m.matrix());
  const Eigen::Vector2d l = es.eigenvalues().array().log();
  return es.eigenvectors() * l.asDiagonal() * es.eigenvectors().transpose();
}

Metric2 exp_symmetric(const Eigen::Matrix2d& s) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(0.5 * (s + s.transpose()));
  const Eigen::Vector2d l = es.eigenvalues().array().exp();
  return Metric2::from_matrix(es.eigenvectors() * l.asDiagonal() * es.eigenvectors().transpose());
}

SmoothBackgroundMesh::SmoothBackgroundMesh(std::vector<Vec2> points, std::vector<Metric2> metrics, std::size_t k)
    : mesh_(std::move(points), std::move(metrics)), k_(k) {
  logs_.reserve(mesh_.metrics().size());
  for (const Metric2& m : mesh_.metrics()) logs_.push_back(log_spd(m));
}

Metric2 SmoothBackgroundMesh::at(const Vec2& uv) const {
  thread_local std::vector<std::size_t> index;
  thread_local std::vector<double> dist2;
  mesh_.nearest_k(uv, k_, index, dist2);
  const double d1 = dist2.empty() ? 0.0 : dist2[0];
  Eigen::Matrix2d sum = Eigen::Matrix2d::Zero();
  double wsum = 0.0;
  for (std::size_t j = 0; j < index.size(); ++j) {
    const double w = 1.0 / (dist2[j] + 0.0625 * d1 + 1e-300);
    sum += w * logs_[index[j]];
    wsum += w;
  }
  return exp_symmetric(sum / wsum);
}

TriangleMetricField::TriangleMetricField(std::vector<Vec2> vertices, std::vector<std::array<int, 3>> triangles,
                                         std::vector<Metric2> metrics)
    : vertices_(std::move(vertices)), triangles_(std::move(triangles)), nearest_(vertices_, metrics) {
  MFP_CHECK(vertices_.size() == metrics.size() && !vertices_.empty(), "a metric per vertex");
  logs_.reserve(metrics.size());
  for (const Metric2& m : metrics) logs_.push_back(log_spd(m));
  for (const Vec2& v : vertices_) bounds_.extend(v);
  const double area = std::max(bounds_.size().x() * bounds_.size().y(), 1e-300);
  cell_ = std::max({std::sqrt(area / static_cast<double>(std::max<std::size_t>(1, triangles_.size()))),
                    std::max(bounds_.size().x(), bounds_.size().y()) / 4096.0, 1e-300});
  nx_ = std::max(1, static_cast<int>(std::ceil(bounds_.size().x() / cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(bounds_.size().y() / cell_)));
  auto cells_of = [&](const std::array<int, 3>& t, auto&& f) {
    Box2 b;
    for (int k : t) b.extend(vertices_[static_cast<std::size_t>(k)]);
    const int c0 = std::clamp(static_cast<int>((b.lo.x() - bounds_.lo.x()) / cell_), 0, nx_ - 1);
    const int c1 = std::clamp(static_cast<int>((b.hi.x() - bounds_.lo.x()) / cell_), 0, nx_ - 1);
    const int r0 = std::clamp(static_cast<int>((b.lo.y() - bounds_.lo.y()) / cell_), 0, ny_ - 1);
    const int r1 = std::clamp(static_cast<int>((b.hi.y() - bounds_.lo.y()) / cell_), 0, ny_ - 1);
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) f(r * nx_ + c);
  };
  std::vector<int> count(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  for (const auto& t : triangles_) cells_of(t, [&](int k) { ++count[static_cast<std::size_t>(k) + 1]; });
  cell_start_.assign(count.size(), 0);
  for (std::size_t k = 1; k < count.size(); ++k) cell_start_[k] = cell_start_[k - 1] + count[k];
  items_.resize(static_cast<std::size_t>(cell_start_.back()));
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (int i = 0; i < static_cast<int>(triangles_.size()); ++i)
    cells_of(triangles_[static_cast<std::size_t>(i)],
             [&](int k) { items_[static_cast<std::size_t>(fill[static_cast<std::size_t>(k)]++)] = i; });
}

TriangleMetricField::~TriangleMetricField() = default;

Metric2 TriangleMetricField::at(const Vec2& uv) const {
  if (bounds_.contains(uv)) {
    const int c = std::clamp(static_cast<int>((uv.x() - bounds_.lo.x()) / cell_), 0, nx_ - 1);
    const int r = std::clamp(static_cast<int>((uv.y() - bounds_.lo.y()) / cell_), 0, ny_ - 1);
    const int k = r * nx_ + c;
    for (int j = cell_start_[static_cast<std::size_t>(k)]; j < cell_start_[static_cast<std::size_t>(k) + 1]; ++j) {
      const std::array<int, 3>& t = triangles_[static_cast<std::size_t>(items_[static_cast<std::size_t>(j)])];
      const Vec2 &a = vertices_[static_cast<std::size_t>(t[0])], &b = vertices_[static_cast<std::size_t>(t[1])],
                 &d = vertices_[static_cast<std::size_t>(t[2])];
      const double det = (b - a).x() * (d - a).y() - (b - a).y() * (d - a).x();
      if (det == 0.0) continue;
      const double l1 = ((uv - a).x() * (d - a).y() - (uv - a).y() * (d - a).x()) / det;
      const double l2 = ((b - a).x() * (uv - a).y() - (b - a).y() * (uv - a).x()) / det;
      const double l0 = 1.0 - l1 - l2;
      constexpr double kEps = -1e-12;
      if (l0 >= kEps && l1 >= kEps && l2 >= kEps)
        return exp_symmetric(l0 * logs_[static_cast<std::size_t>(t[0])] + l1 * logs_[static_cast<std::size_t>(t[1])] +
                             l2 * logs_[static_cast<std::size_t>(t[2])]);
    }
  }
  return nearest_.at(uv);
}

}  // namespace mfp::core
