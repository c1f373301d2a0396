#include "mfp/core/metric_field.hpp"

#include "mfp/core/error.hpp"

#include <nanoflann.hpp>

namespace mfp::core {

namespace {
struct PointsAdaptor {
  const std::vector<Vec2>* points;
  std::size_t kdtree_get_point_count() const { return points->size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return (*points)[i][static_cast<int>(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointsAdaptor>,
                                                   PointsAdaptor, 2, std::size_t>;
}  // namespace

struct BackgroundMesh::Tree {
  PointsAdaptor adaptor;
  KdTree index;
  explicit Tree(const std::vector<Vec2>* pts)
      : adaptor{pts}, index(2, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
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

}  // namespace mfp::core
